// Interpolation: lerp, nlerp and slerp between two orientations, traced on a sphere, with the
// angular speed over t (flat only for slerp) and the lecture's two forms of slerp.
import { defineScene, param, control } from '../lib/scene-kit.js';
import { codeBesideBox } from '../lib/conventions-lab.js';

const TURN_PER_PIXEL = 0.01;
const DEG = Math.PI / 180;
const METHODS = [
  ['lerp', 'lerp (raw)'],
  ['nlerp', 'nlerp'],
  ['slerp', 'slerp (sin formula)'],
  ['slerp-power', 'slerp, q_i (q_i⁻¹ q_f)^t'],
];
const AXIS_ANGLE = [
  ['x', 'axis x'],
  ['y', 'axis y'],
  ['z', 'axis z'],
  ['angle', 'angle'],
];

/** The dot product's sign, in words. */
function dotText(r, f) {
  const d = Math.abs(r.dot) < 1e-4 && r.dot !== 0 ? f.scientific(r.dot, 1) : f.number(r.dot);
  if (r.dot < 0) return `${d} (negative *: −q1 is nearer)`;
  return r.dot > 0 ? `${d} (positive: q1 is nearer)` : `${d} (zero: q1 and −q1 equally far)`;
}

function lerpNormText(r, f) {
  if (r.lerpNorm === 0) return `${f.number(0)} * (lerp passes through the zero quaternion: no rotation)`;
  return r.lerpNorm < 1 - 5e-13 ? `${f.number(r.lerpNorm)} < 1 * (not a unit quaternion)` : `${f.number(r.lerpNorm)} (= 1 at the ends)`;
}

const speed = (v, f) => (v === null ? 'undefined (|q| ≈ 0: no direction)' : `${f.angle(v)} per unit t`);

/** Slerp(q0, q1, t) with its dot-product check, as a library writes it, with this scene's q0, q1 and t. */
function setup({ ui }) {
  const code = codeBesideBox(ui.stage, { functions: ['slerp'], inputs: (fn, r) => ({ p: Array.from(r.q0), q: Array.from(r.q1), t: r.t }) });
  return { show: (state, r) => code.show(r) };
}

export default defineScene({
  setup,
  id: 'slerp',
  title: 'Interpolation: lerp, nlerp, slerp',
  summary: 'Slerp(p0, p1, t) moves at constant speed; lerp and nlerp do not',
  intro:
    'From the start q0 to the end q1 as t goes from 0 to 1. The tip of one body axis is traced on the unit sphere by each method, with a mark every 0.1 of t: only slerp spaces them evenly. The plot below shows the angular speed. Drag the picture to orbit the camera (or to turn q0 or q1).',
  canvasLabel:
    'A unit sphere with the paths that lerp (pink, dashed, squares), nlerp (violet, triangles), slerp (cyan, dots) and slerp in the power form (white rings) trace from q0 to q1, a small cube with its body axes at the current t, and below a plot of the angular speed over t.',
  coreClass: 'SlerpScene',
  /** Orientations as axis x,y,z and angle (radians). */
  params: {
    start: param.numbers(4, { nonzeroFirst: 3 }),
    end: param.numbers(4, { nonzeroFirst: 3 }),
    t: param.number({ min: 0, max: 1 }),
    shortest: param.flag(),
    follow: param.choice(METHODS.map(([v]) => v)),
    traced: param.choice(['x', 'y', 'z']),
    drag: param.choice(['orbit', 'start', 'end']),
    camera: param.numbers(2, { min: -100, max: 100 }),
    play: param.flag(),
  },
  controls: [
    { ...control.numbers('start', { legend: 'Start q0 (axis, angle)', parts: AXIS_ANGLE, angles: [3], class: 'slerp-orientation', pause: true }), before: true },
    { ...control.numbers('end', { legend: 'End q1 (axis, angle)', parts: AXIS_ANGLE, angles: [3], class: 'slerp-orientation', pause: true }), before: true },
    { ...control.slider('t', { label: 'Interpolation parameter t', min: 0, max: 1, step: 0.01 }), main: true },
    control.checkbox('shortest', { label: 'Shortest path (unchecked: the long way round)', class: 'slerp-check' }),
    control.select('follow', { label: 'The cube follows', options: METHODS }),
    control.select('traced', {
      label: 'Traced point',
      options: [
        ['x', 'tip of body x'],
        ['y', 'tip of body y'],
        ['z', 'tip of body z'],
      ],
    }),
    control.select('drag', {
      label: 'Dragging the picture',
      options: [
        ['orbit', 'orbits the camera'],
        ['start', 'turns the start q0'],
        ['end', 'turns the end q1'],
      ],
    }),
  ],
  presets: [
    ['90° about x', { start: [1, 0, 0, 0], end: [1, 0, 0, 90 * DEG], t: 0.5, traced: 'y' }],
    ['180° apart', { start: [1, 0, 0, 0], end: [0, 0, 1, 180 * DEG], t: 0.5, traced: 'x' }],
    ['q to −q', { start: [1, 0, 0, 90 * DEG], end: [1, 0, 0, 450 * DEG], t: 0.5, traced: 'y' }],
    ['q0 · q1 < 0 (270° about z)', { start: [1, 0, 0, 0], end: [0, 0, 1, 270 * DEG], t: 0.5, traced: 'x' }],
    ['Nearly equal (1e-8 rad apart)', { start: [1, 0, 0, 90 * DEG], end: [1, 0, 0, 90 * DEG + 1e-8], t: 0.5, traced: 'y' }],
  ],
  /** A drag orbits the camera, or turns q0 or q1, as the drag mode says. */
  drag({ scene }, dx, dy) {
    const mode = scene.state().drag;
    if (mode === 'orbit') return scene.orbit(-dx * 0.01, dy * 0.01);
    scene.turn(mode, dx * TURN_PER_PIXEL, dy * TURN_PER_PIXEL);
    return 'state';
  },
  readouts: [
    ['t', (r, f) => f.number(r.t)],
    ['q0 · q1', dotText],
    ['path', (r, f, s) => `${s.shortest ? 'shortest' : 'long way'}: p1 = ${r.flipped ? `−q1 (flipped because q0 · q1 ${s.shortest ? '<' : '>'} 0)` : 'q1'}`],
    ['Ω', (r, f) => `${f.angle(r.omega)}; rotation swept 2Ω = ${f.angle(2 * r.omega)}`],
    ['components', (r, f) => f.orderLabel()],
    ['lerp(t)', (r, f) => f.quaternion(r.lerp)],
    ['nlerp(t)', (r, f) => f.quaternion(r.nlerp)],
    ['slerp(t)', (r, f) => f.quaternion(r.slerp)],
    ['q_i(q_i⁻¹q_f)^t', (r, f) => f.quaternion(r.slerpPower)],
    ['|lerp(t)|', lerpNormText],
    ['slerp − power form', (r, f) => `max |component| = ${f.scientific(r.slerpDifference, 1)}`],
    ['slerp speed', (r, f) => speed(r.speedSlerp, f)],
    ['nlerp speed', (r, f) => speed(r.speedNlerp, f)],
    ['lerp speed', (r, f) => speed(r.speedLerp, f)],
  ],
  /**
   * The lecture's three formulas: lerp for points, v0 + t(v1 − v0), applied to q0 and q1 as
   * points of 4D space (the raw lerp; its norm, below 1, is a readout); the sin form of slerp with Ω and the
   * numbers; the power form q_i (q_i⁻¹ q_f)^t. Quaternion tuples name their order when it is not
   * the lecture's (w, x, y, z).
   */
  formula: (r, f) => [
    '\\operatorname{Lerp}(v_0, v_1, t) = v_0 + t(v_1 - v_0)\\quad \\leftarrow \\text{(points)}',
    `v_0 = q_0 = ${f.tex.labeledQuaternion(r.q0)}`,
    `v_1 = q_1 = ${f.tex.labeledQuaternion(r.q1)}`,
    `t = ${f.tex.number(r.t, 2)}:\\ \\operatorname{Lerp} = ${f.tex.labeledQuaternion(r.lerp)}`,
    '\\operatorname{Slerp}(p_0, p_1, t) = \\frac{\\sin (1-t)\\Omega}{\\sin\\Omega}\\,p_0 + \\frac{\\sin t\\Omega}{\\sin\\Omega}\\,p_1',
    `\\Omega = \\arccos(p_0 \\cdot p_1) = \\arccos(${f.tex.number(r.flipped ? -r.dot : r.dot)}) = ${f.tex.angle(r.omega)}`,
    `t = ${f.tex.number(r.t, 2)}:\\quad \\operatorname{Slerp} = ${f.tex.number(r.weights[0])}\\,p_0 + ${f.tex.number(r.weights[1])}\\,p_1`,
    `= ${f.tex.labeledQuaternion(r.slerp)}`,
    `q_i\\,(q_i^{-1} q_f)^t = ${f.tex.labeledQuaternion(r.slerpPower)}`,
  ],
});
