// Pros and cons: the lecture's list, measured: memory of the real types (4 floats against 9 and
// 16), drift when many small rotations are composed in f32 (quaternion and matrix, with and
// without renormalizing), and why a quaternion is harder to read, with its axis-angle and
// Euler decoding beside it. All numbers come from the core (ProsConsScene).
import { defineScene, param, control } from '../lib/scene-kit.js';
import { el, errorText, isFocused } from '../lib/dom.js';
import { numberField, button } from '../lib/fields.js';
import { renderFormula } from '../lib/formula.js';

const STEPS = [
  ['1000', '1000 (10³)'],
  ['10000', '10 000 (10⁴)'],
  ['100000', '100 000 (10⁵)'],
  ['1000000', '1 000 000 (10⁶)'],
];
const INTERVALS = ['1', '10', '100', '1000'].map((k) => [k, `every ${k === '1' ? 'step' : `${k} steps`}`]);
const TYPES = { 'Euler angles': 'Euler angles', quaternion: 'quaternion', '3x3 matrix': '3×3 matrix', '4x4 matrix': '4×4 matrix' };

/** The step angle, typed in the page's angle unit with 6 decimals. */
function stepAngleField({ f, change, settings }) {
  const field = numberField({ label: 'Step angle', name: 'step-angle', onValue: (v) => change({ 'step-angle': f.fromUnit(v) }) });
  const label = field.element.querySelector('label');
  return {
    element: field.element,
    show(s) {
      label.textContent = `Step angle (${settings.get().angleUnit === 'deg' ? 'degrees' : 'radians'})`;
      if (!isFocused(field.input)) field.set(f.toUnit(s['step-angle']), 6);
    },
  };
}

/** "Random q": the next seed and the quaternion the core makes from it. */
function randomButton({ scene, change, showMessage }) {
  const random = button('Random q', () => {
    try {
      change({ seed: scene.state().seed + 1, q: scene.readouts().nextRandom });
    } catch (err) {
      showMessage(errorText(err));
    }
  });
  return { element: el('div', { class: 'buttons' }, random), show() {} };
}

/** The lecture's verdict above the picture (beside it on a slide), and the memory table below the readouts. */
function setup({ ui, scene, f }) {
  const li = (text) => el('li', {}, text);
  ui.stage.prepend(
    el(
      'div',
      { class: 'pc-verdict' },
      el('div', { class: 'pc-pros' }, el('h3', {}, 'Pros'), el('ul', {}, li('✓ Does not suffer from gimbal lock'), li('✓ Memory efficient: 4 floats against 9 for a rotation matrix'), li('✓ Can smoothly interpolate via slerp'))),
      el('div', { class: 'pc-cons' }, el('h3', {}, 'Cons'), el('ul', {}, li('✗ Harder to comprehend and debug'))),
    ),
  );
  const col = (text) => el('th', { scope: 'col' }, text);
  const rows = scene.readouts().memory.map((m, i) =>
    el(
      'tr',
      { class: i === 1 ? 'pc-quaternion-row' : null },
      el('th', { scope: 'row' }, `${TYPES[m.name] ?? m.name}${i === 1 ? ' *' : ''}`, el('span', { class: 'pc-types' }, m.types)),
      el('td', { dataset: { readout: `${m.name} floats` } }, String(m.floats)),
      el('td', { dataset: { readout: `${m.name} bytes` } }, String(m.bytesF32)),
      el('td', { dataset: { readout: `${m.name} bytes f64` } }, String(m.bytesF64)),
    ),
  );
  const table = el(
    'table',
    { class: 'grid pc-memory' },
    el('caption', {}, "Memory per rotation: std::mem::size_of of glam's types"),
    el('thead', {}, el('tr', {}, col('stored as'), col('floats'), col('bytes f32'), col('bytes f64'))),
    el('tbody', {}, rows),
  );
  ui.readout.parentElement.after(el('section', { class: 'readout-box pc-memory-box', 'aria-label': 'Memory table' }, table));
  return { show: (s, r) => renderFormula(ui.formula, formula(r, f)) };
}

/** q in the lecture's form, its numbers, its axis and angle, and the memory inequality. */
function formula(r, f) {
  const { q, norm, unit, axis, angle } = r.reading;
  const [, quat, mat3, mat4] = r.memory;
  const unitNorm = Math.abs(norm - 1) <= 1e-9;
  return (
    '\\begin{gathered}' +
    `${unitNorm ? 'q' : '\\frac{q}{|q|}'} = ${q[0] < 0 ? '-' : ''}\\left(\\cos\\tfrac{\\theta}{2},\\ \\mathbf{v}\\sin\\tfrac{\\theta}{2}\\right) \\\\ = ${f.tex.labeledQuaternion(unit)}` +
    ` \\\\ \\theta = ${f.tex.angle(angle)},\\quad \\mathbf{v} = ${f.tex.vector(axis)}` +
    `\\\\[0.5em] \\underset{q}{${quat.floats}} < \\underset{R_{3\\times3}}{${mat3.floats}} < \\underset{M_{4\\times4}}{${mat4.floats}}\\ \\text{floats} = ${quat.bytesF32} < ${mat3.bytesF32} < ${mat4.bytesF32}\\ \\text{bytes}` +
    '\\end{gathered}'
  );
}

/** Why the four numbers are hard to read. */
function whyHard({ reading: g }, f) {
  const notes = [`|w| = cos(θ/2) = ${f.number(g.cosHalf)} hides θ = ${f.angle(g.angle)}; (x, y, z) is the axis times sin(θ/2) = ${f.number(g.sinHalf)}, not the axis.`];
  if (Math.abs(g.norm - 1) > 1e-9) notes.push(`|q| = ${f.number(g.norm)} ≠ 1: read as q / |q|.`);
  notes.push(g.q[0] < 0 ? 'w < 0: this is −q of the q with w > 0, the same rotation.' : '−q: four other numbers, the same rotation.');
  return notes.join(' ');
}

function euler({ reading: g }, f) {
  const [yaw, pitch, roll] = g.euler;
  const lock = g.gimbalLock ? ` * gimbal lock: only yaw ${pitch > 0 ? '−' : '+'} roll is fixed` : '';
  return `yaw ${f.angle(yaw)}, pitch ${f.angle(pitch)}, roll ${f.angle(roll)}${lock}`;
}

/** A drift error, with the plain one beside it when renormalizing. */
const drift = (value, raw, how) => (r, f, s) => {
  const e = r.errors;
  return e.renormalized ? `${f.scientific(value(e), 2)} (${how}, k = ${s.interval}; ${f.scientific(raw(e), 2)} without)` : f.scientific(value(e), 2);
};

/** A preset that reads one of the core's named quaternions (see NAMED_QUATERNIONS). */
const named = (i) => ({ scene }) => ({ q: scene.readouts().named[i].q });

export default defineScene({
  id: 'pros-cons',
  title: 'Pros and cons',
  heading: 'Pros and cons: memory, drift, readability',
  summary: 'memory 4 vs 9 vs 16 floats, f32 drift, and why q is hard to read',
  intro: "The lecture's list, measured: the memory of the real types, the drift of many small f32 rotations, and a quaternion beside its meaning. Drag the picture to turn the cube.",
  canvasLabel:
    'Top left: memory per rotation as bars with one cell per float (Euler angles 3, quaternion 4, 3 by 3 matrix 9, 4 by 4 matrix 16). Top right: a cube turned by the quaternion being read. Bottom: log-log plot of the drift error against the number of composed rotations; each curve has its own line style and marker, listed in the legend.',
  coreClass: 'ProsConsScene',
  /**
   * The drift experiment (N and k as the selects offer them, the step angle in radians, the axis
   * as typed), whether the renormalized curves are shown, the quaternion being read (w,x,y,z as
   * given, any nonzero length), the seed of the last "Random q" (0: none yet) and the camera.
   */
  params: {
    steps: param.choice(STEPS.map(([v]) => v)),
    'step-angle': param.number(),
    axis: param.numbers(3, { nonzero: true }),
    renormalize: param.flag(),
    interval: param.choice(INTERVALS.map(([v]) => v)),
    q: param.numbers(4, { nonzero: true }),
    seed: param.number({ min: 0, max: 4294967295, integer: true }),
    camera: param.numbers(2, { min: -100, max: 100 }),
  },
  controls: [
    control.select('steps', { label: 'Steps N', options: STEPS }),
    control.custom(stepAngleField),
    control.numbers('axis', { legend: 'Drift: N small rotations in f32, about the axis', parts: ['x', 'y', 'z'].map((n) => [n, `axis ${n}`]), class: 'pc-group' }),
    control.checkbox('renormalize', { label: 'Renormalize every k steps', class: 'pc-check' }),
    control.select('interval', { label: 'k =', options: INTERVALS }),
    control.numbers('q', { legend: 'Reading a quaternion (w, x, y, z)', parts: ['w', 'x', 'y', 'z'].map((n) => [n, n]), class: 'pc-group' }),
    control.custom(randomButton),
  ],
  presets: [
    ['90° about x', named(0)],
    ['180° about y', named(1)],
    ['q vs −q', ({ scene }) => ({ q: scene.state().q.map((v) => -v) })],
    ['Gimbal lock (pitch 90°)', named(2)],
    ['10⁶ steps, renormalized', { steps: '1000000', renormalize: true }],
  ],
  readouts: [
    ['q', (r, f) => `${f.orderLabel()} = ${f.quaternion(r.reading.q)}`],
    ['from', (r) => r.source],
    ['|q|', (r, f) => f.number(r.reading.norm)],
    ['axis', (r, f) => f.vector(r.reading.axis)],
    ['angle θ', (r, f) => f.angle(r.reading.angle)],
    ['Euler ZYX', euler],
    ['why hard to read', whyHard],
    ['N', (r, f, s) => `${r.errors.steps} steps of ${f.angle(s['step-angle'])} about ${f.vector(s.axis)}`],
    ['quaternion drift', drift((e) => e.quaternion, (e) => e.quaternionRaw, 'renormalized')],
    ['matrix drift', drift((e) => e.matrix, (e) => e.matrixRaw, 'Gram-Schmidt')],
    ['f64 reference', (r, f) => f.scientific(r.errors.reference, 2)],
    ['angle error', (r, f) => `quaternion ${f.angle(r.errors.quaternionAngle)}, matrix ${f.angle(r.errors.matrixAngle)}`],
  ],
  setup,
});
