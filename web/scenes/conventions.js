// Conventions: the playground's settings (component order, angle unit, decimals), which apply
// to every scene; the lecture's R_q for column vectors (v' = R_q v) next to its transpose for
// a row-vector library (v' = v R_q^T), giving the same v'; and a right-hand-rule picture of
// the axes, a positive angle, v and v'. All the numbers come from the WASM core
// (ConventionsScene); the settings box and the comparison cards are in conventions.parts.js.
import { defineScene, param, control } from '../lib/scene-kit.js';
import { el } from '../lib/dom.js';
import { renderFormula } from '../lib/formula.js';
import { settingsControl } from './conventions.parts.js';
import { conventionsPanels } from '../lib/conventions-lab.js';

/** The upper-left 3x3 block of 16 numbers given row by row. */
const block3 = (m) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[4 * r + c]));
const XYZ = (what) => ['x', 'y', 'z'].map((c) => [c, `${what} ${c}`]);

/** Below the picture: the handedness in words and the (wide) formulas with captions. */
function setup({ ui, settings, f }) {
  const caption = (text) => el('p', { class: 'conventions-formula-caption' }, text);
  const formulas = {
    qCaption: caption('q = (cos θ/2, a sin θ/2), in the chosen component order'),
    q: el('div', { class: 'conventions-formula' }),
    columnCaption: caption('Column vectors (the lecture, glam): v′ = R_q v'),
    column: el('div', { class: 'conventions-formula' }),
    rowCaption: caption('Row vectors (the course library): v′ = v R_qᵀ, “we need to transpose this for our math library”'),
    row: el('div', { class: 'conventions-formula' }),
    note: caption('The upper-left 3×3 blocks of the 4×4 matrices, rows and columns in the order x, y, z; their last row and column are 0 0 0 1.'),
  };
  ui.formula.append(...Object.values(formulas));
  const handedness = el(
    'p',
    { class: 'conventions-handedness' },
    el('strong', {}, 'Right-handed: x × y = z. '),
    'A positive angle turns counter-clockwise seen from the tip of the axis: point your right thumb along the axis a, and your fingers curl the positive way (the curled arrow +θ). At the starting camera x points right, y up and z towards you.',
  );
  ui.stage.append(handedness, ui.formula);
  // The conventions lab and the test-file export (lib/conventions-lab.js).
  const panels = conventionsPanels(ui.stage);
  return {
    show(state, r) {
      const d = Math.min(3, settings.get().digits);
      const column = (v) => Array.from(v, (c) => [c]);
      renderFormula(formulas.q, `q = ${f.tex.orderLabel()} = ${f.tex.quaternion(r.q, d)}`);
      renderFormula(formulas.column, `R_q\\,v = ${f.tex.matrix(block3(r.columnMatrix), d)}\\, ${f.tex.matrix(column(r.vector), d)} = ${f.tex.matrix(column(r.columnImage), d)}`);
      renderFormula(
        formulas.row,
        `\\begin{gathered} v\\,R_q^{\\mathsf T} = ${f.tex.matrix([r.vector], d)}\\, ${f.tex.matrix(block3(r.rowMatrix), d)} \\\\ = ${f.tex.matrix([r.rowImage], d)} \\end{gathered}`,
      );
      panels.show({ q: Array.from(r.q), axis: Array.from(r.axis), angle: r.angle, vector: Array.from(r.vector), digits: Math.min(4, settings.get().digits) });
    },
  };
}

export default defineScene({
  id: 'conventions',
  title: 'Conventions',
  summary: 'wxyz or xyzw, radians or degrees, R_q or its transpose, right-handed',
  intro:
    'The same rotation, written the ways libraries write it. The settings chosen here apply to every scene. The lecture multiplies column vectors (v′ = R_q v); a row-vector library uses the transpose (v′ = v R_qᵀ): both give the same v′. Drag the picture to orbit the camera.',
  canvasLabel:
    'A right-hand-rule picture: the axes x (red, to the right), y (green, up) and z (blue, towards you), the rotation axis a (yellow) with a curled arrow showing the direction of a positive angle, counter-clockwise seen from the tip of the axis, and the vector v (white) turned into v′ (violet) along a dashed path. Drag or use the arrow keys to orbit.',
  coreClass: 'ConventionsScene',
  /**
   * The link parameters (README, "Links"): the axis as typed (any nonzero length), the angle in
   * radians as given, the vector v and the camera. This scene's own choices (component order,
   * angle unit, decimals) are the shared settings, which every scene's link carries already.
   */
  params: {
    axis: param.numbers(3, { nonzero: true }),
    angle: param.number(),
    vector: param.numbers(3),
    camera: param.numbers(2, { min: -100, max: 100 }),
  },
  controls: [
    { ...control.custom(settingsControl), before: true },
    { ...control.numbers('axis', { legend: 'Rotation q: axis a and angle θ', parts: XYZ('axis'), class: 'conventions-group', digits: 4 }), before: true },
    { ...control.number('angle', { label: 'angle θ', angle: true }), before: true },
    { ...control.numbers('vector', { legend: 'Vector v', parts: XYZ('v'), prefix: 'v', class: 'conventions-group', digits: 4 }), before: true },
  ],
  presets: [
    ['90° about x (y → z)', { axis: [1, 0, 0], angle: Math.PI / 2, vector: [0, 1, 0] }],
    ['90° about z (x → y)', { axis: [0, 0, 1], angle: Math.PI / 2, vector: [1, 0, 0] }],
    ['120° about (1, 1, 1)', { axis: [1, 1, 1], angle: (2 * Math.PI) / 3, vector: [1, 0, 0] }],
    ['q → −q (θ + 360°)', ({ scene }) => ({ angle: scene.state().angle + 2 * Math.PI })],
  ],
  setup,
  readouts: [
    ['q', (r, f) => `${f.orderLabel()} = ${f.quaternion(r.q)}`],
    ['angle θ', (r, f) => f.angle(r.angle)],
    ['axis a', (r, f) => f.vector(r.axis)],
    ['v′ = R_q v', (r, f) => f.vector(r.columnImage)],
    ['v′ = v R_qᵀ', (r, f) => f.vector(r.rowImage)],
    ['v′ = q v q⁻¹', (r, f) => f.vector(r.quaternionImage)],
    ['difference', (r, f) => `${f.scientific(r.difference, 1)}${r.difference < 1e-9 ? ': the same v′ up to rounding' : ''}`],
  ],
});
