// The number formats here are replaced by lib/format.js (`f = createFormat(settings)`):
//   sci(v, digits)           -> f.scientific(v, digits)
//   sciAngle(radians, unit)  -> f.angle(radians) (scientific below 1e-3 in the shown unit, with
//                               3 decimals, the rule of every scene)
// selectField and checkboxField are controls, not formats: no format.js replacement (they
// belong with lib/fields.js).
// Controls and number formats of the pros-and-cons scene that the shared libraries do not have:
// a labelled select, a labelled checkbox, and scientific notation for tiny errors.
import { el } from './dom.js';

let nextId = 0;

/**
 * A labelled `<select>`; `options` is a list of `[value, text]`; `onValue(value string)` on
 * every change. Returns `{ element, input, set(value) }`.
 */
export function selectField({ label, name, options, value, onValue }) {
  const id = `select-${name}-${++nextId}`;
  const input = el(
    'select',
    { id, dataset: { field: name } },
    options.map(([v, text]) => el('option', { value: String(v), selected: String(v) === String(value) }, text)),
  );
  input.addEventListener('change', () => onValue?.(input.value));
  const element = el('div', { class: 'field' }, el('label', { for: id }, label), input);
  return {
    element,
    input,
    set(v) {
      input.value = String(v);
    },
  };
}

/** A labelled checkbox; `onValue(checked)` on every change. Returns `{ element, input, set }`. */
export function checkboxField({ label, name, checked = false, onValue }) {
  const id = `check-${name}-${++nextId}`;
  const input = el('input', { id, type: 'checkbox', checked, dataset: { field: name } });
  input.addEventListener('change', () => onValue?.(input.checked));
  const element = el('div', { class: 'field pc-check' }, input, el('label', { for: id }, label));
  return {
    element,
    input,
    set(v) {
      input.checked = !!v;
    },
  };
}

/** A small error in scientific notation, "1.24e-5"; exactly 0 stays "0". */
export const sci = (v, digits = 2) => (v === 0 ? '0' : Number.isFinite(v) ? v.toExponential(digits) : String(v));

/** A small angle given in radians, in scientific notation in the chosen unit: "3.2e-5 rad". */
export const sciAngle = (radians, unit) => `${sci(unit === 'deg' ? (radians * 180) / Math.PI : radians)}${unit === 'deg' ? '°' : ' rad'}`;
