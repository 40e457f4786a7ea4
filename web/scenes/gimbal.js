// Scene 6, gimbal lock: three rings driven by Euler angles in a chosen order; at a middle angle
// of ±90° the first and third rings turn about the same axis and one degree of freedom is lost.
// The same orientation as a quaternion, a quaternion turn the locked gimbal cannot make, and
// Euler-angle interpolation beside slerp. All arithmetic comes from the WASM core.
import { el, errorText, setText, isFocused } from '../lib/dom.js';
import { numberField, slider, button } from '../lib/fields.js';
import { attachScene, animationLoop, onDrag, prefersReducedMotion } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { createFormat } from '../lib/format.js';
import { renderFormula, texNumber } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';
import { number, numbers, choice, flag, refusals } from '../lib/state.js';
import { ORDER_GROUPS, ANGLE_NAMES, AXIS_NAMES, RING_NAMES, LOCK_MESSAGE, degrees, radians, texAngle, texTuple, describeOrder } from '../lib/gimbal-format.js';

const ORBIT_PER_PIXEL = 0.01;
const TURN = radians(10);

/** Reset's state (the core's default): order YXZ, the pose (30°, 25°, 15°), the interpolation
 * from (−90°, 80°, 90°) to (90°, 80°, −90°) at t = 0, not shown on the rings. */
const DEFAULTS = Object.freeze({
  euler: 'YXZ',
  angles: [30, 25, 15].map(radians),
  start: [-90, 80, 90].map(radians),
  end: [90, 80, -90].map(radians),
  t: 0,
});

export default {
  id: 'gimbal',
  title: 'Gimbal lock',
  summary: 'Euler angles lose a degree of freedom at ±90°; quaternions do not',
  /**
   * The link parameters (README, "Links"), angles in radians as typed (the core wraps them into
   * (−π, π], the same pose). `euler` is the Euler order (`order` is the component-order setting).
   * `interpolate`: the rings show the Euler-angle interpolation at t, so the pose `angles` is
   * start + t (end − start), computed by the core, and the `angles` given are not used
   * (playing implies it).
   */
  params: {
    euler: choice(ORDER_GROUPS.flatMap(([, names]) => names), DEFAULTS.euler),
    angles: numbers(3, DEFAULTS.angles),
    start: numbers(3, DEFAULTS.start),
    end: numbers(3, DEFAULTS.end),
    t: number(DEFAULTS.t, { min: 0, max: 1 }),
    interpolate: flag(false),
    camera: numbers(2, null, { min: -100, max: 100 }),
    play: flag(false),
  },
  mount(root, { core, settings }) {
    const { fmt, formatAngle, formatQuaternion, formatVector, orderLabel, toUnit, fromUnit } = createFormat(settings);
    const ui = sceneLayout(root, {
      title: 'Gimbal lock',
      intro:
        'Three Euler angles turn three nested rings: for the intrinsic order "ABC" the outer ring turns about A, the middle ring about B (carried by the outer one), the inner ring about C (carried by both). When the middle angle reaches ±90°, the outer and inner rings turn about the same axis: one degree of freedom is lost. A quaternion has no such pose. Drag the picture to orbit the camera.',
      canvasLabel:
        'Three nested gimbal rings holding a cube with its body axes x (red), y (green) and z (blue). Each ring is coloured by the axis it turns about and labelled with its angle a, b or c. Near gimbal lock a yellow dashed line marks the lost axis and the locked rings glow; while interpolating, the path of a body axis tip is drawn solid orange for Euler angles and dashed cyan for slerp.',
    });
    const { scene, fit } = attachScene(ui, core.GimbalScene, settings);

    const showMessage = (text) => setText(ui.message, text);
    const unit = () => settings.get().angleUnit;
    const unitLabel = () => (unit() === 'deg' ? 'deg' : 'rad');

    // ---- the Euler order
    const orderId = 'gimbal-order';
    const orderSelect = el(
      'select',
      { id: orderId, name: 'order', dataset: { field: 'order' }, 'aria-describedby': 'gimbal-order-note' },
      ORDER_GROUPS.map(([group, names]) => el('optgroup', { label: group }, names.map((n) => el('option', { value: n }, n)))),
    );
    orderSelect.value = scene.order;
    const orderNote = el('p', { id: 'gimbal-order-note', class: 'gimbal-note' });
    orderSelect.addEventListener('change', () => {
      try {
        scene.setOrder(orderSelect.value);
        showMessage('');
      } catch (err) {
        orderSelect.value = scene.order;
        showMessage(errorText(err));
      }
      refresh();
    });

    // ---- the three angles: a slider (whole degrees) and a typed field (the settings' unit)
    // The triples as last typed (a field, a link), while the core still holds what they gave:
    // the core wraps angles into (−π, π] (and `rem_euclid` moves a negative one by an ulp), so
    // a link keeps the typed numbers, which give the same pose again.
    const typed = { angles: null, start: null, end: null };
    const held = (which) => Array.from(which === 'angles' ? scene.angles() : which === 'start' ? scene.start() : scene.end());
    const remember = (which, values) => {
      typed[which] = { given: [...values], held: held(which) };
    };
    const sameNumbers = (a, b) => a.length === b.length && a.every((v, i) => Object.is(v, b[i]));
    /** The triple `which` for a link: as typed if the core still holds what it gave. */
    const shown = (which) => {
      const now = held(which);
      const t = typed[which];
      return t && sameNumbers(t.held, now) ? [...t.given] : now;
    };

    const setAngle = (index, value) => {
      const angles = shown('angles');
      angles[index] = value;
      scene.setAngles(angles[0], angles[1], angles[2]); // throws on bad input; the pose stays
      remember('angles', angles);
      showMessage('');
      stopPlaying();
      refresh();
    };
    const angleControls = ANGLE_NAMES.map((name, i) => {
      const range = slider({
        label: `angle ${name}`,
        name: `slider-${name}`,
        min: -180,
        max: 180,
        step: 1,
        value: 0,
        format: (v) => formatAngle(radians(v)),
        onValue: (v) => setAngle(i, radians(v)),
      });
      const field = numberField({
        label: `angle ${name}`,
        name: `angle-${name}`,
        value: 0,
        unit: unit(),
        onValue: (v) => setAngle(i, fromUnit(v)),
      });
      return { range, field, label: range.element.querySelector('label'), output: range.element.querySelector('output'), unitSpan: field.element.querySelector('.unit') };
    });

    // ---- turning by a quaternion about the lost axis
    const turn = (angle) => {
      try {
        scene.turnByQuaternion(angle);
        showMessage('');
        stopPlaying();
      } catch (err) {
        showMessage(errorText(err));
      }
      refresh();
    };
    const turnPlus = button('+10° by a quaternion', () => turn(TURN), { 'data-action': 'turn-plus' });
    const turnMinus = button('−10° by a quaternion', () => turn(-TURN), { 'data-action': 'turn-minus' });

    // ---- interpolation
    const tSlider = slider({
      label: 't: Euler-angle lerp (rings) beside slerp (dashed cube)',
      name: 't',
      min: 0,
      max: 1,
      step: 0.01,
      value: 0,
      format: (v) => fmt(v, 2),
      onValue: (v) => {
        scene.setT(v);
        showMessage('');
        refresh();
      },
    });
    const play = button('Play interpolation', () => loop.toggle(), { class: 'primary', 'aria-pressed': 'false', 'data-action': 'play' });
    const captureStart = button('Start = this pose', () => {
      const [a, b, c] = scene.angles();
      scene.setStart(a, b, c);
      refresh();
    });
    const captureEnd = button('End = this pose', () => {
      const [a, b, c] = scene.angles();
      scene.setEnd(a, b, c);
      refresh();
    });
    ui.controls.append(
      el('div', { class: 'field' }, el('label', { for: orderId }, 'Euler order'), orderSelect, orderNote),
      ...angleControls.map((c) => el('div', { class: 'gimbal-angle' }, c.range.element, c.field.element)),
      el('div', { class: 'gimbal-group', role: 'group', 'aria-label': 'Turn by a quaternion about the lost axis n' }, el('p', { class: 'gimbal-note' }, 'Turn the cube by a quaternion about the lost axis n (the yellow dashed line near the lock):'), el('div', { class: 'buttons' }, turnPlus, turnMinus)),
      el('div', { class: 'gimbal-group', role: 'group', 'aria-label': 'Interpolation' }, tSlider.element, el('div', { class: 'buttons' }, play, captureStart, captureEnd)),
    );

    const preset = (label, action) =>
      button(label, () => {
        try {
          stopPlaying();
          action();
          showMessage('');
        } catch (err) {
          showMessage(errorText(err));
        }
        refresh();
      });
    ui.presets.append(
      preset('Gimbal lock (pitch b = 90°)', () => scene.setAngles(radians(30), radians(90), 0)),
      preset('90° about x', () => scene.setAxisAngle(1, 0, 0, Math.PI / 2)),
      preset('Interpolation near the lock', () => {
        scene.setOrder('YXZ');
        scene.setStart(radians(-90), radians(80), radians(90));
        scene.setEnd(radians(90), radians(80), radians(-90));
        scene.setT(0.25);
      }),
      preset('Reset', () => {
        scene.reset();
        tSlider.set(0);
      }),
    );

    const out = {
      lock: readoutRow(ui.readout, 'gimbal lock'),
      q: readoutRow(ui.readout, 'q = fromEuler'),
      back: readoutRow(ui.readout, 'toEuler(q)'),
      axes: ANGLE_NAMES.map((n) => readoutRow(ui.readout, `${n} turns about`)),
      lost: readoutRow(ui.readout, 'lost axis n'),
      turn: readoutRow(ui.readout, 'quaternion turn'),
      start: readoutRow(ui.readout, 'start (a, b, c)'),
      end: readoutRow(ui.readout, 'end (a, b, c)'),
      qEuler: readoutRow(ui.readout, 'Euler lerp at t'),
      qSlerp: readoutRow(ui.readout, 'slerp at t'),
      gap: readoutRow(ui.readout, 'Euler vs slerp'),
    };

    const triple = (v) => `(${Array.from(v, (x) => formatAngle(x)).join(', ')})`;

    let lastReadout = -Infinity;
    function refresh({ draw = true } = {}) {
      if (draw) scene.draw();
      const order = scene.order;
      const angles = Array.from(scene.angles());
      const rings = Array.from(scene.rings());
      const ringOf = [0, 1, 2].map((n) => [0, 1, 2].find((k) => rings[2 * k + 1] === n));
      const lock = scene.lock;
      const q = Array.from(scene.orientation());

      if (orderSelect.value !== order) orderSelect.value = order;
      setText(orderNote, describeOrder(order, rings));

      angleControls.forEach((c, i) => {
        const k = ringOf[i];
        setText(c.label, `Angle ${ANGLE_NAMES[i]}: ${RING_NAMES[k]} ring, about ${AXIS_NAMES[rings[2 * k]]}`);
        c.range.set(Math.round(degrees(angles[i])));
        setText(c.output, formatAngle(angles[i]));
        setText(c.unitSpan, ` (${unitLabel()})`);
        if (!isFocused(c.field.input)) c.field.set(toUnit(angles[i]), 6);
      });

      // Lock status, the message the live region announces.
      const distance = scene.lockDistance;
      const first = ANGLE_NAMES[rings[1]];
      const third = ANGLE_NAMES[rings[5]];
      if (lock === 'locked') setText(out.lock, `${LOCK_MESSAGE} (${first} and ${third} now give the same motion).`);
      else if (lock === 'near') setText(out.lock, `Near gimbal lock, ${formatAngle(distance)} away: the first and third rings turn about almost the same axis.`);
      else setText(out.lock, `No lock: the three rings turn about three independent axes (${formatAngle(distance)} from the lock).`);

      setText(out.q, `${orderLabel()} = ${formatQuaternion(q)}`);
      const back = Array.from(scene.anglesBack());
      setText(out.back, `${triple(back.slice(0, 3))}${back[3] ? ` * locked: only the combined turn of ${first} and ${third} is determined, so the core sets one of them to 0` : ''}`);

      const axes = Array.from(scene.sliderAxes());
      const same = lock === 'locked';
      ANGLE_NAMES.forEach((name, i) => {
        const mark = same && i !== 1 ? ` * same axis as ${i === 0 ? 'c' : 'a'}` : '';
        setText(out.axes[i], `${formatVector(axes.slice(3 * i, 3 * i + 3))}${mark}`);
      });
      setText(out.lost, formatVector(Array.from(scene.lostAxis())));
      const last = Array.from(scene.lastTurn());
      setText(
        out.turn,
        last.length
          ? `${formatAngle(last[3])} about n = ${formatVector(last.slice(0, 3))}; the angles had to jump by Δa = ${formatAngle(last[4])}, Δb = ${formatAngle(last[5])}, Δc = ${formatAngle(last[6])}`
          : 'none yet',
      );

      setText(out.start, triple(scene.start()));
      setText(out.end, triple(scene.end()));
      const interp = Array.from(scene.interpolation());
      const t = scene.t;
      tSlider.set(t);
      setText(out.qEuler, `t = ${fmt(t, 2)}: ${formatQuaternion(interp.slice(0, 4))}`);
      setText(out.qSlerp, `t = ${fmt(t, 2)}: ${formatQuaternion(interp.slice(4, 8))}`);
      setText(out.gap, `the two orientations differ by ${formatAngle(interp[8])}`);

      // The formula: the order's product with the live numbers.
      const factors = Array.from(scene.factors());
      const names = [0, 1, 2].map((k) => `q_{${AXIS_NAMES[rings[2 * k]].toLowerCase()}}`);
      const letters = [0, 1, 2].map((k) => ANGLE_NAMES[rings[2 * k + 1]]);
      const proper = order[0] === order[2];
      const lockTex = `${proper ? '\\sin' : '\\cos'} b = ${texNumber(scene.lockTest)}`;
      const order4 = settings.get().order;
      const lines = [0, 1, 2].map((k) => `${names[k]}(${texAngle(angles[rings[2 * k + 1]], unit())}) = ${texTuple(factors.slice(4 * k, 4 * k + 4), order4)}`);
      renderFormula(
        ui.formula,
        `\\begin{gathered} q = ${names.map((n, k) => `${n}(${letters[k]})`).join('\\,')} \\\\[0.3em] ` +
          `${lines.join(' \\\\ ')} \\\\[0.3em] ` +
          `q = ${texTuple(q, order4)} \\\\[0.3em] ` +
          `\\text{lock test: } ${lockTex}${lock === 'locked' ? '\\;\\Rightarrow\\;\\text{gimbal lock}' : ''} \\end{gathered}`,
      );
    }

    function stopPlaying() {
      if (loop.playing) loop.pause();
    }

    const loop = animationLoop(
      (dt) => {
        scene.frame(dt);
        const now = performance.now();
        if (now - lastReadout > 250) {
          lastReadout = now;
          refresh({ draw: false });
        }
      },
      {
        autoplay: false,
        onError: showMessage,
        onChange: (playing) => {
          scene.setPlaying(playing);
          play.textContent = playing ? 'Pause interpolation' : 'Play interpolation';
          play.setAttribute('aria-pressed', String(playing));
          refresh();
        },
      },
    );

    const stopDrag = onDrag(ui.canvas, (dx, dy) => {
      scene.orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL);
      if (!loop.playing) scene.draw();
    });
    const KEYS = { ArrowLeft: [1, 0], ArrowRight: [-1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    ui.canvas.addEventListener('keydown', (e) => {
      const k = KEYS[e.key];
      if (!k) return;
      e.preventDefault();
      scene.orbit(k[0] * 0.1, k[1] * 0.1);
      if (!loop.playing) scene.draw();
    });
    const unsubscribe = settings.subscribe(() => {
      scene.setEmphasis(emphasis(settings.get()));
      refresh();
    });
    refresh();

    return {
      /** One update and draw, for measuring the frame time. */
      frame: () => scene.frame(1 / 60),
      /** The state for a link (see `params`). */
      getState: () => ({
        euler: scene.order,
        angles: shown('angles'),
        start: shown('start'),
        end: shown('end'),
        t: scene.t,
        interpolate: scene.interpolating,
        camera: Array.from(scene.camera()),
        play: loop.playing,
      }),
      /** Shows a state read from a link; returns messages for the parts the core refused. */
      setState(state) {
        const { messages, attempt } = refusals();
        stopPlaying();
        // The order first: changing it re-expresses the pose, start and end, set next.
        attempt('euler', () => scene.setOrder(state.euler), () => scene.setOrder(DEFAULTS.euler));
        const setTriple = (which, v) => {
          if (which === 'start') scene.setStart(v[0], v[1], v[2]);
          else if (which === 'end') scene.setEnd(v[0], v[1], v[2]);
          else scene.setAngles(v[0], v[1], v[2]);
          remember(which, v);
        };
        for (const which of ['start', 'end']) {
          attempt(which, () => setTriple(which, state[which]), () => setTriple(which, DEFAULTS[which]));
        }
        // setT puts the rings at the interpolation; setAngles then sets the pose and stops
        // showing it, keeping t.
        attempt('t', () => scene.setT(state.t), () => scene.setT(DEFAULTS.t));
        if (!state.interpolate) attempt('angles', () => setTriple('angles', state.angles), () => setTriple('angles', DEFAULTS.angles));
        if (state.camera) attempt('camera', () => scene.setCamera(state.camera[0], state.camera[1]), () => scene.resetCamera());
        else scene.resetCamera();
        for (const c of angleControls) c.field.error('');
        showMessage('');
        if (state.play && !prefersReducedMotion()) loop.play();
        refresh();
        return messages;
      },
      unmount() {
        loop.destroy();
        stopDrag();
        unsubscribe();
        fit.destroy();
        scene.free();
      },
    };
  },
};
