// Gimbal lock: three rings driven by Euler angles in a chosen order; at a middle angle of ±90°
// the first and third rings turn about the same axis and one degree of freedom is lost. The
// same orientation as a quaternion, a quaternion turn the locked gimbal cannot make, and
// Euler-angle interpolation beside slerp. All arithmetic comes from the WASM core.
import { defineScene, param, control } from '../lib/scene-kit.js';
import { el, errorText, setText, isFocused } from '../lib/dom.js';
import { numberField, slider, button } from '../lib/fields.js';

const deg = (d) => (d * Math.PI) / 180;
/** The size of a turn by a quaternion (the buttons' 10°). */
const TURN = deg(10);

/** The Euler orders of the select, grouped as glam names them ("...Ex" = extrinsic). */
/** @type {[string, string[]][]} */
const ORDER_GROUPS = [
  ['Tait-Bryan, intrinsic', ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']],
  ['Tait-Bryan, extrinsic', ['XYZEx', 'XZYEx', 'YXZEx', 'YZXEx', 'ZXYEx', 'ZYXEx']],
  ['Proper Euler, intrinsic', ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ']],
  ['Proper Euler, extrinsic', ['XYXEx', 'XZXEx', 'YXYEx', 'YZYEx', 'ZXZEx', 'ZYZEx']],
];
const ANGLE_NAMES = ['a', 'b', 'c'];
const AXES = ['axisA', 'axisB', 'axisC'];

/** One sentence on what the order means, from the core's rings (outer to inner). */
function describeOrder(order, rings) {
  const ring = (k) => `${rings[k].name} ${rings[k].angle} about ${rings[k].axis}`;
  const kind = order.endsWith('Ex')
    ? `Extrinsic: a, b, c turn about the fixed world axes ${order.slice(0, 3).split('').join(', ')} in that order, the same as intrinsic ${[...order.slice(0, 3)].reverse().join('')} with the angles reversed.`
    : `Intrinsic: each turn is about the axes already turned by the ones before.`;
  return `${kind} Rings: ${ring(0)}, ${ring(1)}, ${ring(2)}.`;
}

/** The Euler order: a select grouped by kind, and a note on what the order means. */
function orderControl(kit) {
  const select = el(
    'select',
    { id: 'gimbal-order', name: 'order', dataset: { field: 'order' }, 'aria-describedby': 'gimbal-order-note' },
    ORDER_GROUPS.map(([group, names]) => el('optgroup', { label: group }, names.map((n) => el('option', { value: n }, n)))),
  );
  select.addEventListener('change', () => guard(kit, () => kit.change({ euler: select.value })));
  const note = el('p', { id: 'gimbal-order-note', class: 'gimbal-note' });
  return {
    element: el('div', { class: 'field' }, el('label', { for: 'gimbal-order' }, 'Euler order'), select, note),
    show(s, r) {
      if (select.value !== s.euler) select.value = s.euler;
      setText(note, describeOrder(s.euler, r.rings));
    },
  };
}

/** The three angles: a slider (whole degrees) and a typed field (the settings' unit) each. */
function angleControls(kit) {
  const { f } = kit;
  const unit = () => kit.settings.get().angleUnit;
  const inDegrees = f.with({ angleUnit: 'deg' });
  /** The pose with angle `i` changed: the angles as given, or the interpolated pose shown. */
  const setAngle = (i, value) => {
    const s = kit.scene.state();
    const angles = Array.from(s.interpolate ? kit.scene.readouts().angles : s.angles);
    angles[i] = value;
    kit.change({ angles }, { pause: true });
  };
  const parts = ANGLE_NAMES.map((name, i) => {
    const range = slider({ label: `angle ${name}`, name: `slider-${name}`, min: -180, max: 180, step: 1, value: 0, format: (v) => f.angle(inDegrees.fromUnit(v)), onValue: (v) => guard(kit, () => setAngle(i, inDegrees.fromUnit(v))) });
    const field = numberField({ label: `angle ${name}`, name: `angle-${name}`, value: 0, unit: unit(), onValue: (v) => setAngle(i, f.fromUnit(v)) });
    return { range, field, label: range.element.querySelector('label'), output: range.element.querySelector('output'), unit: field.element.querySelector('.unit') };
  });
  return {
    element: el('div', {}, ...parts.map((p) => el('div', { class: 'gimbal-angle' }, p.range.element, p.field.element))),
    show(s, r) {
      parts.forEach((p, i) => {
        const ring = r.rings.find((g) => g.angle === ANGLE_NAMES[i]);
        const angle = r.angles[i];
        setText(p.label, `Angle ${ANGLE_NAMES[i]}: ${ring.name} ring, about ${ring.axis}`);
        p.range.set(Math.round(inDegrees.toUnit(angle)));
        setText(p.output, f.angle(angle));
        setText(p.unit, ` (${unit()})`);
        if (!isFocused(p.field.input)) p.field.set(f.toUnit(angle), 6);
      });
    },
  };
}

/** Turning the cube by a quaternion about the lost axis (a verb, not state). */
function turnControl(kit) {
  const turn = (angle) => () => {
    kit.loop.pause();
    guard(kit, () => kit.scene.turnByQuaternion(angle));
    kit.refresh();
  };
  const element = el(
    'div',
    { class: 'gimbal-group', role: 'group', 'aria-label': 'Turn by a quaternion about the lost axis n' },
    el('p', { class: 'gimbal-note' }, 'Turn the cube by a quaternion about the lost axis n (the yellow dashed line near the lock):'),
    el('div', { class: 'buttons' }, button('+10° by a quaternion', turn(TURN), { 'data-action': 'turn-plus' }), button('−10° by a quaternion', turn(-TURN), { 'data-action': 'turn-minus' })),
  );
  return { element, show() {} };
}

/** The interpolation: t, and the pose captured as its start or end. */
function interpolationControl(kit) {
  const t = slider({ label: 't: Euler-angle lerp (rings) beside slerp (dashed cube)', name: 't', min: 0, max: 1, step: 0.01, value: 0, format: (v) => kit.f.number(v, 2), onValue: (v) => guard(kit, () => kit.change({ t: v }, { pause: true })) });
  const capture = (which) => () => guard(kit, () => kit.change({ [which]: Array.from(kit.scene.readouts().angles) }));
  const element = el(
    'div',
    { class: 'gimbal-group', role: 'group', 'aria-label': 'Interpolation' },
    t.element,
    el('div', { class: 'buttons' }, button('Start = this pose', capture('start')), button('End = this pose', capture('end'))),
  );
  return { element, show: (s) => t.set(s.t) };
}

function guard(kit, fn) {
  try {
    fn();
  } catch (err) {
    kit.showMessage(errorText(err));
  }
}

const before = (build) => ({ ...control.custom(build), before: true });
const triple = (v, f) => `(${Array.from(v, (x) => f.angle(x)).join(', ')})`;

function lockText(r, f) {
  const [first, third] = [r.rings[0].angle, r.rings[2].angle];
  if (r.lock === 'locked') return `Gimbal lock: the first and third rings turn about the same axis; one degree of freedom is lost (${first} and ${third} now give the same motion).`;
  if (r.lock === 'near') return `Near gimbal lock, ${f.angle(r.lockDistance)} away: the first and third rings turn about almost the same axis.`;
  return `No lock: the three rings turn about three independent axes (${f.angle(r.lockDistance)} from the lock).`;
}

const backText = (r, f) => `${triple(r.back, f)}${r.backLocked ? ` * locked: only the combined turn of ${r.rings[0].angle} and ${r.rings[2].angle} is determined, so the core sets one of them to 0` : ''}`;

const turnText = ({ turn }, f) =>
  turn ? `${f.angle(turn.angle)} about n = ${f.vector(turn.axis)}; the angles had to jump by Δa = ${f.angle(turn.jumps[0])}, Δb = ${f.angle(turn.jumps[1])}, Δc = ${f.angle(turn.jumps[2])}` : 'none yet';

/** The world axis an angle's slider turns about; at the lock a and c share one. */
const axisText = (i) => (r, f) => `${f.vector(r[AXES[i]])}${r.lock === 'locked' && i !== 1 ? ` * same axis as ${i === 0 ? 'c' : 'a'}` : ''}`;

export default defineScene({
  id: 'gimbal',
  title: 'Gimbal lock',
  summary: 'Euler angles lose a degree of freedom at ±90°; quaternions do not',
  intro:
    'Three Euler angles turn three nested rings: for the intrinsic order "ABC" the outer ring turns about A, the middle ring about B (carried by the outer one), the inner ring about C (carried by both). When the middle angle reaches ±90°, the outer and inner rings turn about the same axis: one degree of freedom is lost. A quaternion has no such pose. Drag the picture to orbit the camera.',
  canvasLabel:
    'Three nested gimbal rings holding a cube with its body axes x (red), y (green) and z (blue). Each ring is coloured by the axis it turns about and labelled with its angle a, b or c. Near gimbal lock a yellow dashed line marks the lost axis and the locked rings glow; while interpolating, the path of a body axis tip is drawn solid orange for Euler angles and dashed cyan for slerp.',
  coreClass: 'GimbalScene',
  /**
   * Angles in radians as typed (the rings use them wrapped into (−π, π]). `euler` is the Euler
   * order (`order` is the component-order setting). `interpolate`: the rings show the
   * Euler-angle interpolation at t, start + t (end − start), and `angles` waits.
   */
  params: {
    euler: param.choice(ORDER_GROUPS.flatMap(([, names]) => names)),
    angles: param.numbers(3),
    start: param.numbers(3),
    end: param.numbers(3),
    t: param.number({ min: 0, max: 1 }),
    interpolate: param.flag(),
    camera: param.numbers(2, { min: -100, max: 100 }),
    play: param.flag(),
  },
  playLabels: ['Play interpolation', 'Pause interpolation'],
  controls: [before(orderControl), before(angleControls), before(turnControl), before(interpolationControl)],
  presets: [
    ['Gimbal lock (pitch b = 90°)', { angles: [deg(30), deg(90), 0] }],
    [
      '90° about x',
      ({ scene }) => {
        scene.setAxisAngle(1, 0, 0, Math.PI / 2);
        return {};
      },
    ],
    ['Interpolation near the lock', { euler: 'YXZ', start: [deg(-90), deg(80), deg(90)], end: [deg(90), deg(80), deg(-90)], t: 0.25 }],
  ],
  readouts: [
    ['gimbal lock', lockText],
    ['q = fromEuler', (r, f) => `${f.orderLabel()} = ${f.quaternion(r.q)}`],
    ['toEuler(q)', backText],
    ...ANGLE_NAMES.map((n, i) => /** @type {[string, (r: any, f: any) => string]} */ ([`${n} turns about`, axisText(i)])),
    ['lost axis n', (r, f) => f.vector(r.lostAxis)],
    ['quaternion turn', turnText],
    ['start (a, b, c)', (r, f) => triple(r.start, f)],
    ['end (a, b, c)', (r, f) => triple(r.end, f)],
    ['Euler lerp at t', (r, f, s) => `t = ${f.number(s.t, 2)}: ${f.labeledQuaternion(r.eulerLerp)}`],
    ['slerp at t', (r, f, s) => `t = ${f.number(s.t, 2)}: ${f.labeledQuaternion(r.slerp)}`],
    ['Euler vs slerp', (r, f) => `the two orientations differ by ${f.angle(r.gap)}`],
  ],
  /** The order's product with the live numbers: each ring's factor, q, and the lock test. */
  formula: (r, f) => {
    const name = (g) => `q_{${g.axis.toLowerCase()}}`;
    return [
      `q = ${r.rings.map((g) => `${name(g)}(${g.angle})`).join('\\,')}`,
      ...r.rings.map((g) => `${name(g)}(${f.tex.angle(g.value)}) = ${f.tex.labeledQuaternion(g.factor)}`),
      `q = ${f.tex.labeledQuaternion(r.q)}`,
      `\\text{lock test: } ${r.proper ? '\\sin' : '\\cos'} b = ${f.tex.number(r.lockTest)}${r.lock === 'locked' ? '\\;\\Rightarrow\\;\\text{gimbal lock}' : ''}`,
    ];
  },
});
