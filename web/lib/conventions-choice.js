// No format.js replacement: choiceGroup is a control, not a number format (it belongs with
// lib/fields.js, or in the Conventions scene).
// A labelled group of radio buttons drawn as a segmented toggle (used by the Conventions
// scene). Native radios: Tab reaches the group, the arrow keys move the choice, and a screen
// reader announces the legend, each option and its hint.
import { el } from './dom.js';

let nextId = 0;

/**
 * `choiceGroup({ legend, name, options: [{ value, label, hint }], value, onChange })`.
 * `onChange(value)` runs when the user picks another option.
 * Returns `{ element, set(value) }`; `set` shows a value without calling `onChange`.
 */
export function choiceGroup({ legend, name, options, value, onChange }) {
  const group = `choice-${name}-${++nextId}`;
  const inputs = options.map((option) => {
    const id = `${group}-${option.value}`;
    const input = el('input', { type: 'radio', id, name: group, value: option.value, dataset: { choice: name } });
    input.checked = option.value === value;
    input.addEventListener('change', () => {
      if (input.checked) onChange?.(option.value);
    });
    const label = el(
      'label',
      { for: id, class: 'conventions-option' },
      el('span', { class: 'conventions-option-label' }, option.label),
      option.hint ? el('span', { class: 'conventions-option-hint' }, option.hint) : null,
    );
    return { input, label, value: option.value };
  });
  const element = el(
    'fieldset',
    { class: 'conventions-choice' },
    el('legend', {}, legend),
    el(
      'div',
      { class: 'conventions-segments' },
      inputs.map((i) => [i.input, i.label]),
    ),
  );
  return {
    element,
    set(v) {
      for (const i of inputs) i.input.checked = i.value === v;
    },
  };
}
