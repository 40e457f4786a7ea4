// The hypersphere: the unit quaternions, a 3-sphere in 4D, seen in 3D by the stereographic
// projection from −1, s(q) = (x, y, z)/(1 + w), as 3Blue1Brown and Ben Eater show them
// (3b1b/videos, _2018/quaternions.py). A multiplier m moves every sphere and circle on the
// left, on the right or as the rotation m p m*; the slerp scene's q0 → q1 and the Hopf fibres
// are options. Drag q's dot to set q (through the inverse projection), drag elsewhere to orbit;
// with the picture focused the arrow keys move q (Shift+arrows orbit). All the numbers and the
// picture come from the WASM core (HypersphereScene).
import { defineScene, param, control, ORBIT_PER_PIXEL } from '../lib/scene-kit.js';
import { errorText } from '../lib/dom.js';

const DEG = Math.PI / 180;
const H = Math.SQRT1_2;
/** Any finite value is accepted by the link; the core refuses what it cannot use. */
const ANY_FINITE = { min: -Number.MAX_VALUE, max: Number.MAX_VALUE };
const WXYZ = (what) => ['w', 'x', 'y', 'z'].map((c) => [c, `${what} ${c}`]);
const AXIS_ANGLE = [
  ['x', 'axis x'],
  ['y', 'axis y'],
  ['z', 'axis z'],
  ['angle', 'angle'],
];
const MODES = [
  ['left', 'm p, on the left (right-hand rule)'],
  ['right', 'p m, on the right (left-hand rule)'],
  ['rotation', 'm p m*, the rotation'],
];
/** Per mounted scene: whether the press began on q's dot (so the drag moves q). */
const moving = new WeakMap();
/** CSS pixels per arrow key press (Shift: the kit's orbit instead). */
const NUDGE = 6;
const KEYS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
/** A preset that plays t from 0 (the kit pauses before a preset; this plays once it is applied). */
const playing = (patch) => (kit) => (queueMicrotask(() => kit.loop.play()), { ...patch, t: 0 });

function local(kit, e) {
  const rect = kit.ui.canvas.getBoundingClientRect();
  return [e.clientX - rect.left, e.clientY - rect.top];
}

/** The arrow keys move q's dot on screen; Shift+arrows go on to the kit's orbit. */
function setup(kit) {
  const { ui, scene } = kit;
  const keydown = (e) => {
    const k = KEYS[e.key];
    if (!k || e.shiftKey || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    try {
      kit.loop.pause();
      if (scene.nudge(k[0] * NUDGE, k[1] * NUDGE)) kit.refresh();
      else kit.showMessage('q is too near −1 to be moved on the picture: type it, or use a preset');
    } catch (err) {
      kit.showMessage(errorText(err));
    }
  };
  const hover = (e) => moving.get(kit) || ui.canvas.classList.toggle('hs-over-point', scene.pick(...local(kit, e)));
  ui.canvas.addEventListener('keydown', keydown);
  ui.canvas.addEventListener('pointermove', hover);
  return {
    destroy() {
      ui.canvas.removeEventListener('keydown', keydown);
      ui.canvas.removeEventListener('pointermove', hover);
    },
    expose: {
      /** For the tests: q's dot on the canvas, [x, y] in CSS px ([] when off the picture). */
      qOnScreen: () => Array.from(scene.qOnScreen()),
    },
  };
}

/** `s(q)` in TeX, or ∞ at −1. */
const point = (s, f) => (s ? f.tex.vector(s, 3) : '\\infty');
const sText = (s, f) => (s ? f.vector(s) : '∞ (q = −1 is the projection point)');
const PRODUCT_TEX = { left: 'm^t q', right: 'q\\,m^t', rotation: 'm^t q\\,(m^t)^*' };
const PRODUCT_TEXT = { left: 'mᵗ q', right: 'q mᵗ', rotation: 'mᵗ q (mᵗ)*' };

export default defineScene({
  id: 'hypersphere',
  title: 'The hypersphere',
  heading: 'The hypersphere: unit quaternions in 3D',
  summary: 'Unit quaternions seen in 3D; multiplication moves the whole sphere',
  intro:
    'The unit quaternions form a 3-sphere in 4D. Projected from −1, s(q) = (x, y, z)/(1 + w): 1 is the centre, i, j, k the unit points of the axes, every rotation lies in the unit ball (the rotation by θ about a at tan(θ/4)·a), and −q is q inverted in the unit sphere. A multiplier m (a fraction t of it) moves every sphere and circle. Drag q’s dot to set q, drag elsewhere to orbit; with the picture focused the arrow keys move q and Shift+arrows orbit.',
  canvasLabel:
    'A 3D view of the stereographic projection of the unit quaternions: faint axes with the labels 1 (centre), i, j, k; the ijk sphere (the unit sphere, grey-blue wireframe) and, if shown, the 1ij, 1ik and 1jk spheres (yellow, red, blue wireframes, planes before m acts); the circle 1, i, −1, −i (green); orange dashed circles with arrowheads showing the way the multiplier m turns them; the point q (pink dot, labelled q) with a line from the centre, −q (pink ring), and the moved point (yellow dot) with its trail; optionally the slerp (cyan, dots), nlerp (violet squares), raw lerp (pink dashed) and long (white dashed) paths from q0 to q1, and the Hopf fibres (coloured circles).',
  coreClass: 'HypersphereScene',
  /**
   * The link parameters (README, "Links"): q and m as [w, x, y, z] as typed (normalized when
   * read), how m acts, the fraction t of m applied, which spheres, circle, paths and fibres are
   * shown, the paths' start and end (axis and angle, as in the slerp scene), the camera and Play.
   */
  params: {
    q: param.numbers(4, { ...ANY_FINITE, nonzero: true }),
    m: param.numbers(4, { ...ANY_FINITE, nonzero: true }),
    mode: param.choice(MODES.map(([v]) => v)),
    t: param.number({ min: 0, max: 1 }),
    ijk: param.flag(),
    '1ij': param.flag(),
    '1ik': param.flag(),
    '1jk': param.flag(),
    circle: param.flag(),
    paths: param.flag(),
    fibres: param.flag(),
    start: param.numbers(4, { nonzeroFirst: 3 }),
    end: param.numbers(4, { nonzeroFirst: 3 }),
    camera: param.numbers(2, { min: -100, max: 100 }),
    play: param.flag(),
  },
  controls: [
    { ...control.numbers('q', { legend: 'Point q = (w, x, y, z) (any length, normalized)', parts: WXYZ('q'), class: 'hs-group', digits: 4, pause: true }), before: true },
    { ...control.numbers('m', { legend: 'Multiplier m = (w, x, y, z) (normalized)', parts: WXYZ('m'), class: 'hs-group', digits: 4, pause: true }), before: true },
    { ...control.select('mode', { label: 'm acts as', options: MODES }), before: true },
    { ...control.slider('t', { label: 'Part of m applied, t (mᵗ)', min: 0, max: 1, step: 0.01 }), main: true },
    control.checkbox('ijk', { label: 'ijk sphere (w = 0: the unit sphere)', class: 'hs-check' }),
    control.checkbox('1ij', { label: '1ij sphere (z = 0)', class: 'hs-check' }),
    control.checkbox('1ik', { label: '1ik sphere (y = 0)', class: 'hs-check' }),
    control.checkbox('1jk', { label: '1jk sphere (x = 0)', class: 'hs-check' }),
    control.checkbox('circle', { label: 'circle 1, i, −1, −i', class: 'hs-check' }),
    control.checkbox('fibres', { label: 'Hopf fibres (orbits of e^{su} p, u the axis of m)', class: 'hs-check' }),
    control.checkbox('paths', { label: 'paths q0 → q1: slerp, nlerp, raw lerp, the long path', class: 'hs-check' }),
    control.numbers('start', { legend: 'Start q0 (axis, angle)', parts: AXIS_ANGLE, angles: [3], class: 'hs-group', pause: true }),
    control.numbers('end', { legend: 'End q1 (axis, angle)', parts: AXIS_ANGLE, angles: [3], class: 'hs-group', pause: true }),
  ],
  presets: [
    ['q = 1 (the centre)', { q: [1, 0, 0, 0], t: 0 }, 'one'],
    ['q = i (on the unit sphere)', { q: [0, 1, 0, 0], t: 0 }, 'i'],
    ['q = j', { q: [0, 0, 1, 0], t: 0 }, 'j'],
    ['The reference spheres', { q: [0.5, 0.5, -0.5, 0.5], t: 0, ijk: true, '1ij': true, '1ik': true, '1jk': true, circle: false, fibres: false, paths: false }, 'spheres'],
    ['Multiply by i on the left', playing({ q: [0, 0, 1, 0], m: [0, 1, 0, 0], mode: 'left', ijk: true, '1ij': false, '1ik': false, '1jk': false, circle: true, fibres: false, paths: false }), 'left-i'],
    ['Multiply by j on the right', playing({ q: [0, 1, 0, 0], m: [0, 0, 1, 0], mode: 'right', ijk: true, '1ij': false, '1ik': false, '1jk': false, circle: true, fibres: false, paths: false }), 'right-j'],
    ['Rotation m p m*, 90° about z', playing({ q: [0, 1, 0, 0], m: [H, 0, 0, H], mode: 'rotation', ijk: true, '1ij': true, circle: true }), 'rotation'],
    ['slerp, nlerp, lerp', { paths: true, t: 0, start: [0, 0, 1, 30 * DEG], end: [1, 1, 0, 150 * DEG], '1ij': false, '1ik': false, '1jk': false }, 'paths'],
    ['Hopf fibres', playing({ fibres: true, m: [0, 1, 0, 0], mode: 'left', ijk: false, '1ij': false, '1ik': false, '1jk': false, circle: false, paths: false }), 'fibres'],
  ],
  /** A press on q's dot drags q (through the inverse projection); elsewhere it orbits. */
  dragStart(kit, e) {
    const on = kit.scene.pick(...local(kit, e));
    moving.set(kit, on);
    if (on) kit.loop.pause();
    return undefined;
  },
  drag(kit, dx, dy, e) {
    if (e && moving.get(kit)) return kit.scene.dragTo(...local(kit, e)) ? 'state' : undefined;
    return kit.scene.orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL);
  },
  setup,
  readouts: [
    ['q', (r, f) => `${f.orderLabel()} = ${f.quaternion(r.q)}`],
    ['s(q)', (r, f) => sText(r.s, f)],
    ['axis, angle of q', (r, f) => `${f.vector(r.axis)}, θ = ${f.angle(r.angle)}`],
    ['tan(θ/4) = |s(q)|', (r, f) => f.number(r.tanQuarter)],
    ['s(−q) = −s/|s|²', (r, f) => sText(r.sNeg, f)],
    ['m', (r, f) => f.labeledQuaternion(r.m)],
    ['mᵗ', (r, f) => `t = ${f.number(r.t, 2)}: ${f.labeledQuaternion(r.mt)}`],
    ['product', (r, f, s) => `${PRODUCT_TEXT[s.mode]} = ${f.labeledQuaternion(r.product)}`],
    ['1, i, j, k go to', (r, f) => [0, 1, 2, 3].map((k) => f.labeledQuaternion(r.images.slice(4 * k, 4 * k + 4))).join('; ')],
  ],
  /**
   * The projection with the live numbers: s(q) and its inverse, q's axis and angle with
   * tan(θ/4), −q as inversion, m, mᵗ and the product, projected.
   */
  formula: (r, f, s) => [
    `s(q) = \\frac{(x,\\ y,\\ z)}{1 + w}`,
    `q = ${f.tex.labeledQuaternion(r.q, 3)}`,
    `s(q) = ${point(r.s, f)}`,
    `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\mathbf{a}\\sin\\tfrac{\\theta}{2}\\right)`,
    `\\mathbf{a} = ${f.tex.vector(r.axis, 3)},\\ \\theta = ${f.tex.angle(r.angle)}`,
    `|s(q)| = \\tan\\tfrac{\\theta}{4} = ${f.tex.number(r.tanQuarter, 3)}`,
    `s(-q) = -\\frac{s}{|s|^2} = ${point(r.sNeg, f)}`,
    `m = ${f.tex.labeledQuaternion(r.m, 3)}`,
    `m^{${f.tex.number(r.t, 2)}} = ${f.tex.labeledQuaternion(r.mt, 3)}`,
    `${PRODUCT_TEX[s.mode]} = ${f.tex.labeledQuaternion(r.product, 3)}`,
    `s(${PRODUCT_TEX[s.mode]}) = ${point(r.productS, f)}`,
  ],
});
