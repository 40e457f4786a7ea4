// The parts of the Conventions scene (web/scenes/conventions.js) that are not declarations:
// the settings box with its segmented toggles, and the cards that show the same rotation in
// both component orders and both angle units.
import { el, setText } from '../lib/dom.js';
import { slider, button } from '../lib/fields.js';

let nextId = 0;

/**
 * A labelled group of radio buttons drawn as a segmented toggle. Native radios: Tab reaches
 * the group, the arrow keys move the choice, and a screen reader announces the legend, each
 * option and its hint.
 *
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

export const ORDERS = {
  wxyz: { label: '(w, x, y, z)', hint: 'the lecture: real part first' },
  xyzw: { label: '(x, y, z, w)', hint: 'glam, three.js, Unity: real part last' },
};
const UNITS = {
  rad: { label: 'radians', hint: 'the core API, Math.sin' },
  deg: { label: 'degrees', hint: 'most editors and inspectors' },
};

/**
 * The playground's settings (component order, angle unit, decimals: lib/settings.js, not this
 * scene's state), chosen here for every scene, and beside them the current q and θ in both
 * orders and both units. A control of the kit: `{ element, show(state, readouts) }`.
 */
export function settingsControl({ settings, f }) {
  const s0 = settings.get();
  const options = (table) => Object.entries(table).map(([value, o]) => ({ value, ...o }));
  const order = choiceGroup({ legend: 'Quaternion component order', name: 'order', value: s0.order, options: options(ORDERS), onChange: (value) => settings.set({ order: value }) });
  const unit = choiceGroup({ legend: 'Angle unit', name: 'angle-unit', value: s0.angleUnit, options: options(UNITS), onChange: (value) => settings.set({ angleUnit: value }) });
  const digits = slider({
    label: 'Decimals in readouts',
    name: 'digits',
    min: 0,
    max: 10,
    step: 1,
    value: s0.digits,
    format: (v) => `${v} decimal${v === 1 ? '' : 's'}`,
    onValue: (v) => settings.set({ digits: v }),
  });
  const resetSettings = button('Reset settings to defaults', () => {
    const { order: o, angleUnit, digits: d } = settings.DEFAULTS;
    settings.set({ order: o, angleUnit, digits: d });
  });
  const box = el(
    'fieldset',
    { class: 'conventions-group conventions-settings' },
    el('legend', {}, 'Settings for every scene'),
    el('p', { class: 'conventions-note' }, 'These apply to the readouts of every scene, and this browser remembers them.'),
    order.element,
    unit.element,
    digits.element,
    el('div', { class: 'buttons' }, resetSettings),
  );
  const cards = {
    wxyz: card('wxyz', `q as ${ORDERS.wxyz.label}`),
    xyzw: card('xyzw', `q as ${ORDERS.xyzw.label}`),
    deg: card('deg', 'θ in degrees'),
    rad: card('rad', 'θ in radians'),
  };
  const compare = el(
    'div',
    { class: 'conventions-compare', role: 'group', 'aria-label': 'The same rotation in both component orders and both angle units' },
    Object.values(cards).map((c) => c.element),
  );
  const element = document.createDocumentFragment();
  element.append(box, compare);
  return {
    element,
    show(state, r) {
      const s = settings.get();
      order.set(s.order);
      unit.set(s.angleUnit);
      digits.set(s.digits);
      for (const o of Object.keys(ORDERS)) cards[o].show(f.with({ order: o }).quaternion(r.q), s.order === o);
      for (const u of Object.keys(UNITS)) cards[u].show(f.with({ angleUnit: u }).angle(r.angle), s.angleUnit === u);
    },
  };
}

/** A card of the comparison: a title, the value, and "✓ chosen" on the chosen one. */
function card(key, title) {
  const value = el('span', { class: 'conventions-card-value' });
  const mark = el('span', { class: 'conventions-card-mark' });
  const element = el('div', { class: 'conventions-card', dataset: { compare: key } }, el('span', { class: 'conventions-card-title' }, title), value, mark);
  return {
    element,
    show(text, chosen) {
      setText(value, text);
      setText(mark, chosen ? '✓ chosen' : '');
      element.classList.toggle('chosen', chosen);
    },
  };
}
