// Labelled number fields with validation: a bad value gets a message beside the field, and
// the caller keeps its last good state.
import { el, errorText } from './dom.js';

let nextId = 0;

/**
 * A labelled number input.
 * - `onValue(number)` is called with every finite value typed; if it throws, the message is
 *   shown beside the field (the caller keeps its last good state).
 * - Empty, letters, NaN or a value that overflows (1e400) are refused with a message.
 * Returns `{ element, input, set(value), error(message) }`.
 * @param {{ label: string, value?: number, step?: number | 'any', min?: number, max?: number,
 *   unit?: string, onValue?: (v: number) => void, name?: string }} options
 */
export function numberField({ label, value = 0, step = 'any', min, max, unit = '', onValue, name }) {
  const id = `field-${name ?? 'n'}-${++nextId}`;
  const input = el('input', {
    id,
    type: 'text',
    inputmode: 'decimal',
    autocomplete: 'off',
    spellcheck: 'false',
    value: String(value),
    'aria-describedby': `${id}-message`,
    dataset: { field: name ?? '' },
  });
  const message = el('span', { id: `${id}-message`, class: 'field-message', role: 'status' });
  const element = el('div', { class: 'field' }, el('label', { for: id }, label, unit ? el('span', { class: 'unit' }, ` (${unit})`) : null), input, message);

  const showError = (text) => {
    message.textContent = text;
    if (text) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  };

  function parse(text) {
    const trimmed = text.trim();
    if (trimmed === '') return { error: `${label}: type a number` };
    if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(trimmed)) return { error: `${label}: "${trimmed.slice(0, 20)}" is not a number` };
    const number = Number(trimmed);
    if (!Number.isFinite(number)) return { error: `${label}: ${trimmed.slice(0, 20)} is too large` };
    if (min !== undefined && number < min) return { error: `${label}: must be at least ${min}` };
    if (max !== undefined && number > max) return { error: `${label}: must be at most ${max}` };
    return { number };
  }

  function apply({ final }) {
    const { number, error } = parse(input.value);
    if (error) {
      // While typing ("-", "1e") stay quiet; report on change (Enter, leaving the field).
      if (final) showError(error);
      return;
    }
    try {
      onValue?.(number);
      showError('');
    } catch (err) {
      showError(errorText(err));
    }
  }
  input.addEventListener('input', () => apply({ final: false }));
  input.addEventListener('change', () => apply({ final: true }));
  if (step !== 'any') input.dataset.step = String(step);

  return {
    element,
    input,
    /** Shows `value` without calling `onValue` (e.g. after a drag or a preset). */
    set(v, digits = 4) {
      input.value = Number.isInteger(v) ? String(v) : String(Number(v.toFixed(digits)));
      showError('');
    },
    error: showError,
  };
}

/** A labelled range slider with its value shown; `onValue(number)` on every input. */
export function slider({ label, min, max, step, value, format = (v) => String(v), onValue, name }) {
  const id = `slider-${name ?? 's'}-${++nextId}`;
  const input = el('input', { id, type: 'range', min, max, step, value, dataset: { field: name ?? '' } });
  const output = el('output', { for: id }, format(value));
  input.addEventListener('input', () => {
    output.textContent = format(input.valueAsNumber);
    onValue?.(input.valueAsNumber);
  });
  const element = el('div', { class: 'field slider' }, el('label', { for: id }, label), el('div', { class: 'slider-row' }, input, output));
  return {
    element,
    input,
    set(v) {
      input.value = String(v);
      output.textContent = format(input.valueAsNumber);
    },
  };
}

/** A button. */
export const button = (text, onClick, attrs = {}) => el('button', { type: 'button', onclick: onClick, ...attrs }, text);
