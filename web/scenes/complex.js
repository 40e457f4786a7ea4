// Complex numbers: z = a + bi as a 2D vector; the four operations of the lecture as arrows on
// the complex plane, and multiplication as rotation (the angles add, the lengths multiply).
// Every number comes from the core's ComplexScene.
import { defineScene, param, control } from '../lib/scene-kit.js';
import { el, errorText, isFocused } from '../lib/dom.js';
import { numberField, button } from '../lib/fields.js';
import { onDrag } from '../lib/canvas.js';
import { renderFormula } from '../lib/formula.js';
import { polar, anglesAdd, timesIText, NUMBER_SETS, unitTex, operationsTex, polarTex } from './complex.parts.js';

/** The results that can be shown or hidden, in the lecture's order (names as in the state). */
const RESULTS = [
  { name: 'sum', label: 'z1 + z2', note: 'with the parallelogram' },
  { name: 'difference', label: 'z1 − z2', note: '' },
  { name: 'product', label: 'z1 z2', note: 'with the angle arcs' },
  { name: 'quotient', label: 'z1 / z2', note: '' },
  { name: 'conjugate', label: 'z1*', note: 'the mirror image' },
];
const shownOnly = (names) => Object.fromEntries(RESULTS.map(({ name }) => [name, names.includes(name)]));
const ALL = RESULTS.map(({ name }) => name);
const KEYS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
/** Any finite part is accepted by the link; the core refuses what overflows (|z1|^2 > 1e308). */
const ANY_FINITE = { min: -Number.MAX_VALUE, max: Number.MAX_VALUE };

/** Runs `fn` (a change of the scene); its error goes to the scene's message. Then refreshes. */
function guarded({ showMessage, refresh }, fn) {
  try {
    fn();
    showMessage('');
  } catch (err) {
    showMessage(errorText(err));
  }
  refresh();
}

/** The four typed parts of z1 and z2 in one row: a bad value keeps the last good point. */
const partFields = control.custom((kit) => {
  const fields = ['z1', 'z2'].flatMap((point) =>
    [0, 1].map((i) => ({
      point,
      i,
      field: numberField({
        label: `${i ? 'Im' : 'Re'} ${point}`,
        name: `${point}-${i ? 'im' : 're'}`,
        onValue: (v) => {
          const z = Array.from(kit.scene.state()[point]);
          z[i] = v;
          kit.change({ [point]: z });
        },
      }),
    })),
  );
  const element = el('div', { class: 'field-row complex-fields' }, fields.map((p) => p.field.element));
  // Never rewrite the field being typed in ("1." would become "1").
  const show = (s) => fields.forEach(({ point, i, field }) => isFocused(field.input) || field.set(s[point][i], 6));
  return { element, show, before: true };
});

/** A fieldset of options, each with the swatch of its colour on the canvas. */
const option = (cls, input, text, note) => el('label', { class: `complex-option ${cls}` }, input, el('span', { class: 'complex-swatch', 'aria-hidden': 'true' }), ` ${text}`, note ? el('span', { class: 'complex-note' }, ` (${note})`) : null);
const group = (cls, legend, options) => el('fieldset', { class: `complex-choice ${cls}`.trim() }, el('legend', {}, legend), options);

const selectedRadios = control.custom((kit) => {
  const radios = ['z1', 'z2'].map((point) => el('input', { type: 'radio', name: `complex-selected-${Math.random().toString(36).slice(2, 8)}`, value: point.slice(1), 'data-field': `select-${point}`, onchange: () => guarded(kit, () => kit.change({ selected: point })) }));
  const element = group('', 'Arrow keys on the picture move', radios.map((r, i) => option(`complex-z${i + 1}`, r, `z${i + 1}`)));
  return { element, show: (s) => radios.forEach((r, i) => (r.checked = s.selected === `z${i + 1}`)) };
});

const shownBoxes = control.custom((kit) => {
  const boxes = RESULTS.map(({ name }) => el('input', { type: 'checkbox', 'data-field': `show-${name}`, onchange: (e) => guarded(kit, () => kit.change({ [name]: e.target.checked })) }));
  const element = group('complex-show', 'Show on the plane', RESULTS.map(({ name, label, note }, i) => option(`complex-${name}`, boxes[i], label, note)));
  return { element, show: (s) => RESULTS.forEach(({ name }, i) => (boxes[i].checked = s[name])) };
});

const timesI = control.custom((kit) => ({
  element: el('div', { class: 'buttons' }, button('Multiply z1 by i', () => guarded(kit, () => kit.scene.multiplyZ1ByI()), { class: 'primary', 'data-action': 'times-i' })),
  show() {},
}));

/** Dragging z1 or z2, the hover cursor, the keys, the readouts under the picture, the formulas. */
function setup(kit) {
  const { scene, ui, apply } = kit;
  ui.canvas.classList.add('complex-canvas');
  ui.stage.append(ui.readout.closest('.readout-box'));
  // Focusable: a formula wider than the panel scrolls, and the keyboard must reach it.
  /** @type {[(r: any, f: any) => string, string][]} */
  const blocks = [
    [unitTex, 'The imaginary unit'],
    [operationsTex, 'The four operations'],
    [polarTex, 'Scalar multiplication, the product and the quotient in polar form'],
  ];
  const formulas = blocks.map(([tex, label]) => ({ tex, element: el('div', { class: 'complex-formula', tabindex: '0', role: 'group', 'aria-label': label }) }));
  // The lecture's Number Sets: where the complex numbers sit.
  const numberSets = el('p', { class: 'formula-note', dataset: { formula: 'number sets' } }, NUMBER_SETS);
  ui.formula.append(numberSets, ...formulas.map((x) => x.element));
  const local = (e) => {
    const box = ui.canvas.getBoundingClientRect();
    return [e.clientX - box.left, e.clientY - box.top];
  };
  let dragging = 0;
  let pending = 0;
  const stopDrag = onDrag(
    ui.canvas,
    (dx, dy, e) => {
      if (!dragging) return;
      try {
        scene.dragTo(dragging, ...local(e));
        scene.draw();
        // The picture at once, the numbers once per animation frame.
        pending ||= requestAnimationFrame(() => ((pending = 0), kit.refresh()));
      } catch (err) {
        kit.showMessage(errorText(err));
      }
    },
    {
      onStart: (e) => {
        dragging = scene.pick(...local(e));
        if (dragging) guarded(kit, () => apply({ selected: `z${dragging}` }));
      },
      onEnd: () => dragging && ((dragging = 0), scene.fitView(), kit.refresh()),
    },
  );
  const hover = (e) => dragging || ui.canvas.classList.toggle('complex-over-point', scene.pick(...local(e)) !== 0);
  const keydown = (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const k = KEYS[e.key];
    const n = e.shiftKey ? 10 : 1;
    if (k) e.preventDefault();
    if (k) guarded(kit, () => scene.nudge(k[0] * n, k[1] * n));
    else if (e.key === '1' || e.key === '2') guarded(kit, () => apply({ selected: `z${e.key}` }));
    else if (e.key === 'i' || e.key === 'I') guarded(kit, () => scene.multiplyZ1ByI());
  };
  ui.canvas.addEventListener('pointermove', hover);
  ui.canvas.addEventListener('keydown', keydown);
  return {
    show: (state, r) => formulas.forEach(({ tex, element }) => renderFormula(element, tex(r, kit.f))),
    destroy() {
      if (pending) cancelAnimationFrame(pending);
      stopDrag();
      ui.canvas.removeEventListener('pointermove', hover);
      ui.canvas.removeEventListener('keydown', keydown);
    },
  };
}

export default defineScene({
  id: 'complex',
  title: 'Complex numbers',
  summary: 'z = a + bi is a 2D vector; multiplying turns it',
  intro:
    'A complex number z = a + bi is the 2D vector (a, b). Adding is adding vectors; multiplying adds the angles and multiplies the lengths, so a unit complex number rotates. Drag z1 and z2, or type their parts.',
  canvasLabel:
    'The complex plane: real axis Re to the right, imaginary axis Im up, the unit circle, and arrows from the origin to z1 and z2 and to their sum, difference, product, quotient and the conjugate of z1, each labelled. Drag a point to move it; with the picture focused, the arrow keys move the selected point (Shift: ten times further), 1 and 2 select z1 or z2, and i multiplies z1 by i.',
  coreClass: 'ComplexScene',
  /**
   * The link parameters (README, "Links"): z1 and z2 as re,im (z1 as shown, after its turns);
   * `turns`, how often "Multiply z1 by i" was pressed since z1 was last set (the core keeps at
   * most 10000); the point the arrow keys move; whether each result is drawn.
   */
  params: {
    z1: param.numbers(2, ANY_FINITE),
    z2: param.numbers(2, ANY_FINITE),
    turns: param.number({ min: 0, integer: true }),
    selected: param.choice(['z1', 'z2']),
    sum: param.flag(),
    difference: param.flag(),
    product: param.flag(),
    quotient: param.flag(),
    conjugate: param.flag(),
  },
  controls: [partFields, selectedRadios, shownBoxes, timesI],
  presets: [
    ['i × i = −1', { z1: [0, 1], z2: [0, 1], ...shownOnly(['product']) }, { 'data-preset': 'i-times-i' }],
    ['(1 + 2i)(3 + 4i)', { z1: [1, 2], z2: [3, 4], ...shownOnly(ALL) }, { 'data-preset': 'textbook-product' }],
    ['Unit z2 turns z1', { z1: [2, 0.5], z2: [Math.cos(Math.PI / 3), Math.sin(Math.PI / 3)], ...shownOnly(['product']) }, { 'data-preset': 'unit-rotation' }],
    ['z2 = 0', { z2: [0, 0], ...shownOnly(ALL) }, { 'data-preset': 'zero-divisor' }],
  ],
  drag: false,
  setup,
  readouts: [
    ['z1', (r, f) => f.complex(...r.z1)],
    ['polar z1', (r, f) => polar(f, { r: 'r1', t: 'θ1' }, r.polar1)],
    ['z2', (r, f) => f.complex(...r.z2)],
    ['polar z2', (r, f) => polar(f, { r: 'r2', t: 'θ2' }, r.polar2)],
    ['z1 + z2', (r, f) => f.complex(...r.sum)],
    ['z1 - z2', (r, f) => f.complex(...r.difference)],
    ['z1 z2', (r, f) => f.complex(...r.product)],
    ['polar z1 z2', (r, f) => polar(f, { r: 'r', t: 'θ' }, r.polarProduct)],
    ['lengths multiply', (r, f) => `r1 r2 = ${f.number(r.polar1[0])} × ${f.number(r.polar2[0])} = ${f.number(r.r1r2)} = |z1 z2| = ${f.number(r.polarProduct[0])}`],
    ['angles add', anglesAdd],
    ['z1 / z2', (r, f) => (r.quotient ? f.complex(...r.quotient) : `undefined: ${r.quotientError}`)],
    ['z1*', (r, f) => `${f.complex(...r.conjugate)} (z1 mirrored in the real axis)`],
    ['z1 z1*', (r, f) => `(${f.complex(...r.z1)})(${f.complex(...r.conjugate)}) = ${f.complex(...r.z1z1Conjugate)} = |z1|² = ${f.number(r.abs1Squared)}, a real number`],
    ['i²', (r, f) => `i² = (0, 1)(0, 1) = ${f.vector(r.iSquared)} = ${f.number(r.iSquared[0])}`],
    ['times i', timesIText],
    ['arrow keys move', (r, f, state) => state.selected],
  ],
});
