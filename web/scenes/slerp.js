// Scene 5, interpolation: lerp, nlerp and slerp between two orientations, traced on a sphere,
// with the angular speed over t (flat only for slerp) and the lecture's two forms of slerp.
import { el, errorText, setText } from '../lib/dom.js';
import { numberField, slider, button } from '../lib/fields.js';
import { attachScene, animationLoop, onDrag, prefersReducedMotion } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { createFormat } from '../lib/format.js';
import { renderFormula, texNumber } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';
import { number, numbers, choice, flag, refusals } from '../lib/state.js';

const ORBIT_PER_PIXEL = 0.01;
const TURN_PER_PIXEL = 0.01;
const DEG = Math.PI / 180;

const METHODS = [
  ['lerp', 'lerp (raw)'],
  ['nlerp', 'nlerp'],
  ['slerp', 'slerp (sin formula)'],
  ['slerp-power', 'slerp, q_i (q_i⁻¹ q_f)^t'],
];

/** Start and end of Reset (the Rust default): 30° about z to 150° about (1, 1, 0). */
const DEFAULTS = { start: [0, 0, 1, 30 * DEG], end: [1, 1, 0, 150 * DEG], t: 0.3 };

/** An angle or angular speed in the chosen unit; tiny values in scientific notation. */
function formatSmallAngle(radians, unit, formatAngle) {
  const v = unit === 'deg' ? radians / DEG : radians;
  if (v !== 0 && Math.abs(v) < 1e-3) return unit === 'deg' ? `${v.toExponential(3)}°` : `${v.toExponential(3)} rad`;
  return formatAngle(radians, unit);
}

/** [w, x, y, z] in the chosen component order. */
const ordered = (q, order) => (order === 'xyzw' ? [q[1], q[2], q[3], q[0]] : q);

export default {
  id: 'slerp',
  title: 'Interpolation: lerp, nlerp, slerp',
  summary: 'Slerp(p0, p1, t) moves at constant speed; lerp and nlerp do not',
  /** The link parameters (README, "Links"): orientations as axis x,y,z and angle (radians). */
  params: {
    start: numbers(4, DEFAULTS.start, { nonzeroFirst: 3 }),
    end: numbers(4, DEFAULTS.end, { nonzeroFirst: 3 }),
    t: number(DEFAULTS.t, { min: 0, max: 1 }),
    shortest: flag(true),
    follow: choice(METHODS.map(([v]) => v), 'slerp'),
    traced: choice(['x', 'y', 'z'], 'y'),
    drag: choice(['orbit', 'start', 'end'], 'orbit'),
    camera: numbers(2, null, { min: -100, max: 100 }),
    play: flag(true),
  },
  mount(root, { core, settings }) {
    const { fmt, formatAngle, formatQuaternion, orderLabel, toUnit, fromUnit } = createFormat(settings);
    const ui = sceneLayout(root, {
      title: 'Interpolation: lerp, nlerp, slerp',
      intro:
        'From the start q0 to the end q1 as t goes from 0 to 1. The tip of one body axis is traced on the unit sphere by each method, with a mark every 0.1 of t: only slerp spaces them evenly. The plot below shows the angular speed. Drag the picture to orbit the camera (or to turn q0 or q1).',
      canvasLabel:
        'A unit sphere with the paths that lerp (pink, dashed, squares), nlerp (violet, triangles), slerp (cyan, dots) and slerp in the power form (white rings) trace from q0 to q1, a small cube with its body axes at the current t, and below a plot of the angular speed over t.',
    });
    const { scene, fit } = attachScene(ui, core.SlerpScene, settings);
    scene.setDegrees(settings.get().angleUnit === 'deg');

    const showMessage = (text) => setText(ui.message, text);
    // The formula in four short lines: the lecture's sin form, Omega, the numbers, the power form.
    const formula = Object.fromEntries(['sin', 'omega', 'numbers', 'result', 'power'].map((k) => [k, el('div', { class: 'slerp-formula-line' })]));
    ui.formula.append(...Object.values(formula));
    const unit = () => settings.get().angleUnit;

    // The typed orientations (axes as typed, angles in radians): the last good values.
    const typed = { start: [...DEFAULTS.start], end: [...DEFAULTS.end] };
    const apply = (which) => {
      const [x, y, z, a] = typed[which];
      if (which === 'start') scene.setStart(x, y, z, a);
      else scene.setEnd(x, y, z, a);
    };

    function orientationFields(which, legend) {
      const fields = ['x', 'y', 'z', 'angle'].map((name, i) =>
        numberField({
          label: name === 'angle' ? 'angle' : `axis ${name}`,
          name: `${which}-${name}`,
          value: i === 3 ? toUnit(typed[which][3]) : typed[which][i],
          unit: name === 'angle' ? unit() : '',
          onValue: (v) => {
            const before = typed[which][i];
            typed[which][i] = i === 3 ? fromUnit(v) : v;
            try {
              apply(which);
            } catch (err) {
              typed[which][i] = before; // keep the last good orientation
              throw err;
            }
            showMessage('');
            refresh();
          },
        }),
      );
      const element = el('fieldset', { class: 'slerp-orientation' }, el('legend', {}, legend), el('div', { class: 'field-row' }, fields.map((f) => f.element)));
      return { element, fields };
    }
    const start = orientationFields('start', 'Start q0 (axis, angle)');
    const end = orientationFields('end', 'End q1 (axis, angle)');

    /** Shows the typed values (after a preset, a drag or a change of unit). */
    function showTyped() {
      for (const [which, group] of [
        ['start', start],
        ['end', end],
      ]) {
        typed[which].forEach((v, i) => group.fields[i].set(i === 3 ? toUnit(v) : v, 12));
        const unitLabel = group.fields[3].element.querySelector('.unit');
        if (unitLabel) unitLabel.textContent = ` (${unit()})`;
      }
    }

    const tSlider = slider({
      label: 'Interpolation parameter t',
      name: 't',
      min: 0,
      max: 1,
      step: 0.01,
      value: DEFAULTS.t,
      format: (v) => fmt(v, 2),
      onValue: (v) => {
        loop.pause();
        scene.setT(v);
        refresh();
      },
    });
    const shortestId = 'slerp-shortest';
    const shortest = el('input', {
      id: shortestId,
      type: 'checkbox',
      checked: true,
      dataset: { field: 'shortest' },
      onchange: () => {
        scene.setShortest(shortest.checked);
        refresh();
      },
    });
    const select = (label, name, options, value, onChange) => {
      const id = `slerp-${name}`;
      const input = el(
        'select',
        { id, dataset: { field: name }, onchange: () => onChange(input.value) },
        options.map(([v, text]) => el('option', { value: v, selected: v === value }, text)),
      );
      return { input, element: el('div', { class: 'field' }, el('label', { for: id }, label), input) };
    };
    const follow = select('The cube follows', 'follow', METHODS, 'slerp', (v) => {
      scene.setFollow(v);
      refresh();
    });
    const traced = select(
      'Traced point',
      'traced',
      [
        ['0', 'tip of body x'],
        ['1', 'tip of body y'],
        ['2', 'tip of body z'],
      ],
      '1',
      (v) => {
        scene.setTraced(Number(v));
        refresh();
      },
    );
    const dragMode = select(
      'Dragging the picture',
      'drag',
      [
        ['orbit', 'orbits the camera'],
        ['start', 'turns the start q0'],
        ['end', 'turns the end q1'],
      ],
      'orbit',
      () => {},
    );

    const play = button('Pause', () => loop.toggle(), { class: 'primary', 'aria-pressed': 'false' });
    const reset = button('Reset', () => {
      loop.pause();
      scene.reset();
      scene.setDegrees(unit() === 'deg');
      typed.start = [...DEFAULTS.start];
      typed.end = [...DEFAULTS.end];
      shortest.checked = true;
      follow.input.value = 'slerp';
      traced.input.value = '1';
      dragMode.input.value = 'orbit';
      showTyped();
      showMessage('');
      refresh();
    });
    ui.controls.append(
      start.element,
      end.element,
      tSlider.element,
      el('div', { class: 'buttons' }, play, reset),
      el('div', { class: 'field slerp-check' }, el('label', { for: shortestId }, shortest, ' Shortest path (unchecked: the long way round)')),
      el('div', { class: 'field-row slerp-selects' }, follow.element, traced.element, dragMode.element),
    );

    const preset = (label, s, e, t, tracedAxis = 1) =>
      button(label, () => {
        loop.pause();
        typed.start = [...s];
        typed.end = [...e];
        try {
          apply('start');
          apply('end');
          scene.setT(t);
          scene.setTraced(tracedAxis);
          traced.input.value = String(tracedAxis);
          showTyped();
          showMessage('');
        } catch (err) {
          showMessage(errorText(err));
        }
        refresh();
      });
    ui.presets.append(
      preset('90° about x', [1, 0, 0, 0], [1, 0, 0, 90 * DEG], 0.5),
      preset('180° apart', [1, 0, 0, 0], [0, 0, 1, 180 * DEG], 0.5, 0),
      preset('q to −q', [1, 0, 0, 90 * DEG], [1, 0, 0, 450 * DEG], 0.5),
      preset('q0 · q1 < 0 (270° about z)', [1, 0, 0, 0], [0, 0, 1, 270 * DEG], 0.5, 0),
      preset('Nearly equal (1e-8 rad apart)', [1, 0, 0, 90 * DEG], [1, 0, 0, 90 * DEG + 1e-8], 0.5),
    );

    const out = {
      t: readoutRow(ui.readout, 't'),
      dot: readoutRow(ui.readout, 'q0 · q1'),
      path: readoutRow(ui.readout, 'path'),
      omega: readoutRow(ui.readout, 'Ω'),
      order: readoutRow(ui.readout, 'components'),
      lerp: readoutRow(ui.readout, 'lerp(t)'),
      nlerp: readoutRow(ui.readout, 'nlerp(t)'),
      slerp: readoutRow(ui.readout, 'slerp(t)'),
      power: readoutRow(ui.readout, 'q_i(q_i⁻¹q_f)^t'),
      lerpNorm: readoutRow(ui.readout, '|lerp(t)|'),
      difference: readoutRow(ui.readout, 'slerp − power form'),
      speedSlerp: readoutRow(ui.readout, 'slerp speed'),
      speedNlerp: readoutRow(ui.readout, 'nlerp speed'),
      speedLerp: readoutRow(ui.readout, 'lerp speed'),
    };

    let lastReadout = -Infinity;
    function refresh({ draw = true } = {}) {
      if (draw) scene.draw();
      const s = settings.get();
      const t = scene.t;
      tSlider.set(Number(t.toFixed(2)) === t ? t : Number(t.toFixed(4)));
      const dot = scene.dot;
      const omega = scene.omega;
      const flipped = scene.flipped;
      const shortestPath = shortest.checked;
      const q = Object.fromEntries(METHODS.map(([name]) => [name, scene.at(name)]));
      const [w0, w1] = scene.weights();
      const lerpNorm = scene.lerpNorm();
      const difference = scene.slerpDifference();

      setText(out.t, fmt(t, 4));
      const dotText = dot !== 0 && Math.abs(dot) < 1e-4 ? dot.toExponential(1) : fmt(dot);
      setText(out.dot, dot < 0 ? `${dotText} (negative *: −q1 is nearer)` : dot > 0 ? `${dotText} (positive: q1 is nearer)` : `${dotText} (zero: q1 and −q1 equally far)`);
      const why = shortestPath ? 'because q0 · q1 < 0' : 'because q0 · q1 > 0';
      setText(out.path, `${shortestPath ? 'shortest' : 'long way'}: p1 = ${flipped ? `−q1 (flipped ${why})` : 'q1'}`);
      setText(out.omega, `${formatSmallAngle(omega, s.angleUnit, formatAngle)}; rotation swept 2Ω = ${formatSmallAngle(2 * omega, s.angleUnit, formatAngle)}`);
      setText(out.order, orderLabel());
      setText(out.lerp, formatQuaternion(q.lerp));
      setText(out.nlerp, formatQuaternion(q.nlerp));
      setText(out.slerp, formatQuaternion(q.slerp));
      setText(out.power, formatQuaternion(q['slerp-power']));
      setText(out.lerpNorm, lerpNorm === 0 ? `${fmt(0)} * (lerp passes through the zero quaternion: no rotation)` : lerpNorm < 1 - 5e-13 ? `${fmt(lerpNorm)} < 1 * (not a unit quaternion)` : `${fmt(lerpNorm)} (= 1 at the ends)`);
      setText(out.difference, `max |component| = ${difference.toExponential(1)}`);
      const speed = (name) => {
        const v = scene.angularSpeed(name);
        return v === undefined ? 'undefined (|q| ≈ 0: no direction)' : `${formatSmallAngle(v, s.angleUnit, formatAngle)} per unit t`;
      };
      setText(out.speedSlerp, speed('slerp'));
      setText(out.speedNlerp, speed('nlerp'));
      setText(out.speedLerp, speed('lerp'));

      const deg = s.angleUnit === 'deg';
      const texAngle = (a) => {
        const v = deg ? a / DEG : a;
        const suffix = deg ? '{}^\\circ' : '\\ \\text{rad}';
        if (v !== 0 && Math.abs(v) < 1e-3) {
          const [m, x] = v.toExponential(3).split('e');
          return `${m} \\times 10^{${Number(x)}}${suffix}`;
        }
        return `${texNumber(v, deg ? 2 : 4)}${suffix}`;
      };
      const texQ = (v) => `(${ordered(v, s.order).map((c) => texNumber(c)).join(',\\ ')})`;
      const pDot = flipped ? -dot : dot;
      renderFormula(formula.sin, '\\operatorname{Slerp}(p_0, p_1, t) = \\frac{\\sin (1-t)\\Omega}{\\sin\\Omega}\\,p_0 + \\frac{\\sin t\\Omega}{\\sin\\Omega}\\,p_1');
      renderFormula(formula.omega, `\\Omega = \\arccos(p_0 \\cdot p_1) = \\arccos(${texNumber(pDot)}) = ${texAngle(omega)}`);
      renderFormula(formula.numbers, `t = ${texNumber(t, 2)}:\\quad \\operatorname{Slerp} = ${texNumber(w0)}\\,p_0 + ${texNumber(w1)}\\,p_1`);
      renderFormula(formula.result, `= ${texQ(q.slerp)}`);
      renderFormula(formula.power, `q_i\\,(q_i^{-1} q_f)^t = ${texQ(q['slerp-power'])}`);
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
        onError: showMessage,
        onChange: (playing) => {
          play.textContent = playing ? 'Pause' : 'Play';
          play.setAttribute('aria-pressed', String(!playing));
          if (!playing) refresh();
        },
      },
    );
    play.textContent = loop.playing ? 'Pause' : 'Play';

    /** After a drag turned q0 or q1: the fields show the new axis and angle. */
    function syncTurned(which) {
      typed[which] = Array.from(which === 'start' ? scene.startAxisAngle() : scene.endAxisAngle());
      const group = which === 'start' ? start : end;
      typed[which].forEach((v, i) => group.fields[i].set(i === 3 ? toUnit(v) : v, 12));
    }
    const move = (dx, dy) => {
      const mode = dragMode.input.value;
      if (mode === 'orbit') scene.orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL);
      else {
        scene.turn(mode, dx * TURN_PER_PIXEL, dy * TURN_PER_PIXEL);
        syncTurned(mode);
      }
    };
    const stopDrag = onDrag(ui.canvas, (dx, dy) => {
      try {
        move(dx, dy);
      } catch (err) {
        showMessage(errorText(err));
      }
      if (dragMode.input.value !== 'orbit') refresh();
      else if (!loop.playing) scene.draw();
    });
    const KEYS = { ArrowLeft: [-10, 0], ArrowRight: [10, 0], ArrowUp: [0, -10], ArrowDown: [0, 10] };
    ui.canvas.addEventListener('keydown', (e) => {
      const k = KEYS[e.key];
      if (!k) return;
      e.preventDefault();
      move(k[0], k[1]);
      if (dragMode.input.value !== 'orbit') refresh();
      else if (!loop.playing) scene.draw();
    });
    const unsubscribe = settings.subscribe(() => {
      scene.setEmphasis(emphasis(settings.get()));
      scene.setDegrees(unit() === 'deg');
      showTyped();
      refresh();
    });
    refresh();

    const AXES = ['x', 'y', 'z'];
    return {
      /** One update and draw, for measuring the frame time. */
      frame: () => scene.frame(1 / 60),
      /** The state for a link (see `params`). */
      getState: () => ({
        start: [...typed.start],
        end: [...typed.end],
        t: scene.t,
        shortest: shortest.checked,
        follow: follow.input.value,
        traced: AXES[Number(traced.input.value)],
        drag: dragMode.input.value,
        camera: Array.from(scene.camera()),
        play: loop.playing,
      }),
      /** Shows a state read from a link; returns messages for the parts the core refused. */
      setState(state) {
        const { messages, attempt } = refusals();
        loop.pause();
        for (const which of ['start', 'end']) {
          typed[which] = [...state[which]];
          attempt(which, () => apply(which), () => {
            typed[which] = [...DEFAULTS[which]];
            apply(which);
          });
        }
        attempt('t', () => scene.setT(state.t));
        shortest.checked = state.shortest;
        scene.setShortest(state.shortest);
        follow.input.value = state.follow;
        scene.setFollow(state.follow);
        traced.input.value = String(AXES.indexOf(state.traced));
        scene.setTraced(AXES.indexOf(state.traced));
        dragMode.input.value = state.drag;
        if (state.camera) attempt('camera', () => scene.setCamera(state.camera[0], state.camera[1]));
        else scene.resetCamera();
        showTyped();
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
