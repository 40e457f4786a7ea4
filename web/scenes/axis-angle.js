// Axis-angle rotation: q = (cos θ/2, v sin θ/2) turns a cube with labelled body axes about the
// axis v; a point p goes to its image q p q⁻¹ along an arc about the axis; the lecture's
// axis-angle matrix and R_q are shown in the formula, symbolic beside their numbers (they are
// equal), the entries that just changed highlighted. The axis is set by
// dragging on the sphere gizmo (bottom right of the canvas) or by typing; dragging elsewhere
// orbits the camera. All the numbers come from the WASM core (AxisAngleScene).
import { defineScene, param, control, ORBIT_PER_PIXEL } from '../lib/scene-kit.js';
import { errorText, isFocused } from '../lib/dom.js';
import { slider } from '../lib/fields.js';
import { AXIS_ANGLE_ENTRIES, ROTATION_ENTRIES } from './axis-angle.parts.js';
import { codeBesideBox } from '../lib/conventions-lab.js';

const TAU = 2 * Math.PI;
/** Any finite value is accepted by the link; the core refuses what it cannot use. */
const ANY_FINITE = { min: -Number.MAX_VALUE, max: Number.MAX_VALUE };
const XYZ = (what) => ['x', 'y', 'z'].map((c) => [c, `${what} ${c}`]);
/** Per mounted scene: whether the press began on the gizmo (so the drag aims the axis). */
const aiming = new WeakMap();

/** The canvas point (CSS pixels from the top left) of a pointer event. */
function local(kit, e) {
  const rect = kit.ui.canvas.getBoundingClientRect();
  return [e.clientX - rect.left, e.clientY - rect.top];
}

/** Points the axis at the gizmo under the pointer; 'state' when it moved. */
function aim(kit, e) {
  const [x, y] = local(kit, e);
  if (!kit.scene.pointAxisAt(x, y)) return undefined;
  kit.showMessage('');
  return 'state';
}

/** The angle slider: one turn, θ mod 2π (the field beside it types θ as given). */
function angleSlider(kit) {
  const s = slider({
    label: 'Angle θ (slider: one turn, 0 to 2π)',
    name: 'angle-slider',
    min: 0,
    max: TAU,
    step: 'any',
    value: 0,
    format: (v) => kit.f.angle(v),
    onValue: (v) => {
      try {
        kit.change({ angle: v }, { pause: true });
      } catch (err) {
        kit.showMessage(errorText(err));
      }
    },
  });
  return {
    element: s.element,
    show: (state, r) => isFocused(s.input) || s.set(r.turnAngle),
  };
}

/** Decimals of the matrices' entries (at most; fewer when the settings say so). */
const MATRIX_DIGITS = 3;
/** An entry counts as changed when it moved by more than this (rounding noise stays quiet). */
const CHANGED = 1e-12;

/**
 * What each mounted scene (keyed by its formatter `f`, one per mount) last showed in each
 * matrix, and which entries changed at the last change: a memory of the picture on screen, not
 * of the state. An entry that just changed is highlighted in the symbolic matrix and in the
 * numbers beside it; it stays highlighted until the next change of the numbers.
 */
const shown = new WeakMap();
function changedEntries(f, name, values) {
  const memo = shown.get(f) ?? {};
  shown.set(f, memo);
  const now = Array.from(values);
  const before = memo[name];
  if (!before) memo[name] = { values: now, changed: now.map(() => false) };
  else if (now.some((v, i) => Math.abs(v - before.values[i]) > CHANGED)) memo[name] = { values: now, changed: now.map((v, i) => Math.abs(v - before.values[i]) > CHANGED) };
  return memo[name].changed;
}

/**
 * The lecture's 4×4 matrix `name`, each entry symbolic with its live number under it; the
 * entries that changed with the last change are highlighted (the formula and its number). Rows
 * and columns are x, y, z, w of the homogeneous point (x, y, z, 1), as in the lecture; the last
 * row and column are the lecture's 0 0 0 1, with no number under them.
 */
function matrixTex(f, name, symbolic, values) {
  const changed = changedEntries(f, name, values);
  const digits = Math.min(MATRIX_DIGITS, f.digits());
  const cell = (t, i) => {
    const entry = i % 4 === 3 || i >= 12 ? t : `\\genfrac{}{}{0pt}{0}{${t}}{\\scriptstyle ${f.tex.number(values[i], digits)}}`;
    return changed[i] ? f.tex.highlight(entry) : entry;
  };
  const cells = symbolic.map(cell);
  return `\\small ${name} = \\begin{pmatrix} ${[0, 1, 2, 3].map((r) => cells.slice(4 * r, 4 * r + 4).join(' & ')).join(' \\\\ ')} \\end{pmatrix}`;
}

/** The gizmo hover, and `gizmo()` for tests. */
function setup(kit) {
  const { ui, scene } = kit;
  const root = ui.canvasBox.closest('.scene-body')?.parentElement;
  root?.classList.add('aa-scene');
  const hover = (e) => {
    const [x, y] = local(kit, e);
    ui.canvas.classList.toggle('aa-on-gizmo', scene.gizmoContains(x, y));
  };
  ui.canvas.addEventListener('pointermove', hover);
  // RotationAxis(v, θ) and RotationQuaternion(q) with this scene's axis, angle, q and point p.
  const code = codeBesideBox(ui.stage, { functions: ['rotation-axis', 'rotation-quaternion'], inputs: (fn, r) => ({ axis: Array.from(r.axis), angle: r.angle, p: Array.from(r.q), q: [0, ...r.point] }) });
  return {
    show: (state, r) => code.show(r),
    destroy() {
      ui.canvas.removeEventListener('pointermove', hover);
      root?.classList.remove('aa-scene');
    },
    expose: {
      /** For the tests: the sphere gizmo on the canvas, [centerX, centerY, radius] in CSS px. */
      gizmo: () => Array.from(scene.gizmo()),
    },
  };
}

export default defineScene({
  id: 'axis-angle',
  title: 'Axis-angle rotation',
  summary: 'q = (cos θ/2, v sin θ/2) turns a cube about an axis',
  intro:
    'A rotation by the angle θ about the unit axis v is the unit quaternion q = (cos θ/2, v sin θ/2); it takes a point p to q p q⁻¹. Drag the sphere (bottom right) to aim the axis, drag elsewhere to orbit the camera.',
  canvasLabel:
    'A cube with its body axes x (red), y (green) and z (blue), turned about the rotation axis v (yellow, arrow at +v). The point p (magenta dot, labelled p) and its image q p q⁻¹ (cyan dot, labelled) lie on a circle about the axis; the cyan arc with an arrow is the path swept as θ grows from 0. Bottom right: a sphere gizmo showing the axis v as a yellow handle; drag on it to aim the axis.',
  coreClass: 'AxisAngleScene',
  /**
   * The link parameters (README, "Links"): the axis as typed (any nonzero length), the angle θ
   * in radians as given (read mod 4π, the same quaternion), the point p, the camera
   * [yaw, pitch] and whether the angle plays.
   */
  params: {
    axis: param.numbers(3, { ...ANY_FINITE, nonzero: true }),
    angle: param.number(ANY_FINITE),
    point: param.numbers(3, ANY_FINITE),
    camera: param.numbers(2, { min: -100, max: 100 }),
    play: param.flag(),
  },
  controls: [
    { ...control.numbers('axis', { legend: 'Rotation axis v (any length, normalized)', parts: XYZ('axis'), class: 'aa-group', digits: 4 }), before: true },
    { ...control.custom(angleSlider), main: true },
    { ...control.number('angle', { label: 'angle θ typed', angle: true, pause: true }), before: true },
    { ...control.numbers('point', { legend: 'Point p (rotated to q p q⁻¹)', parts: XYZ('point'), class: 'aa-group', digits: 4 }), before: true },
  ],
  presets: [
    ['90° about x', { axis: [1, 0, 0], angle: Math.PI / 2 }, 'x90'],
    ['120° about (1, 1, 1)', { axis: [1, 1, 1], angle: TAU / 3 }, 'diag120'],
    ['180° about y', { axis: [0, 1, 0], angle: Math.PI }, 'y180'],
    ['q → −q (θ + 2π)', ({ scene }) => ({ angle: scene.state().angle + TAU }), 'negate'],
  ],
  /** A press on the gizmo aims the axis (and the drag goes on aiming); elsewhere it orbits. */
  dragStart(kit, e) {
    const [x, y] = local(kit, e);
    aiming.set(kit, kit.scene.gizmoContains(x, y));
    return aiming.get(kit) ? aim(kit, e) : undefined;
  },
  drag(kit, dx, dy, e) {
    if (e && aiming.get(kit)) return aim(kit, e);
    return kit.scene.orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL);
  },
  setup,
  readouts: [
    ['angle θ', (r, f) => (r.secondTurn ? `${f.angle(r.angle)} = ${f.angle(r.turnAngle)} + one full turn (second turn: q is negated)` : f.angle(r.angle))],
    ['axis v', (r, f) => f.vector(r.axis)],
    ['q', (r, f) => `${f.orderLabel()} = ${f.quaternion(r.q)}`],
    ['−q = q(θ ± 2π)', (r, f) => `${f.labeledQuaternion(r.opposite)}, the same rotation`],
    ['point p', (r, f) => f.vector(r.point)],
    ['image q p q⁻¹', (r, f) => f.vector(r.image)],
    ['max |M − R_q|', (r, f) => f.scientific(r.largestDifference)],
    ['axis, angle from q', (r, f) => `${f.vector(r.backAxis)}, ${f.angle(r.backAngle)}`],
  ],
  /**
   * The lecture's three formulas with the live numbers: q from the axis and the angle (and the
   * image of p), the axis-angle matrix M(v, θ) with c = cos θ, s = sin θ, and R_q with the
   * components of q; both matrices symbolic with their numbers, the entries that just changed
   * highlighted (M = R_q: their largest difference is a readout).
   */
  formula: (r, f) => [
    `\\mathbf{v} = (x, y, z) = ${f.tex.vector(r.axis, f.digitsFor(r.axis, 3))},\\quad \\theta = ${f.tex.angle(r.angle)}`,
    `c = \\cos\\theta = ${f.tex.number(r.cosAngle, 3)},\\quad s = \\sin\\theta = ${f.tex.number(r.sinAngle, 3)}`,
    `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\mathbf{v}\\sin\\tfrac{\\theta}{2}\\right) = ${f.tex.labeledQuaternion(r.q, f.digitsFor(r.q, 3))}`,
    matrixTex(f, 'M', AXIS_ANGLE_ENTRIES, r.axisAngleMatrix),
    matrixTex(f, 'R_q', ROTATION_ENTRIES, r.rotationMatrix),
    `q\\,p\\,q^{-1} = R_q\\,p = ${f.tex.vector(r.image, 3)}`,
  ],
});
