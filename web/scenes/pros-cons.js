// Scene 7, the lecture's pros and cons of quaternions: memory of the real types (4 floats
// against 9 and 16), drift when many small rotations are composed in f32 (quaternion and
// matrix, with and without renormalizing), and why a quaternion is harder to read, with its
// axis-angle and Euler decoding beside it. All numbers come from the WASM core.
import { el, errorText, setText } from '../lib/dom.js';
import { numberField, button } from '../lib/fields.js';
import { attachScene, onDrag } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { createFormat } from '../lib/format.js';
import { renderFormula, texNumber } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';
import { number, numbers, choice, flag, refusals } from '../lib/state.js';
import { selectField, checkboxField, sci, sciAngle } from '../lib/pros-cons-fields.js';

const ORBIT_PER_PIXEL = 0.01;
const DEFAULT_DRIFT = Object.freeze({ steps: 100000, stepAngle: 0.01, axis: [1, 2, 3], interval: 1 });
const H = Math.SQRT1_2;
const FIRST_Q = [H, H, 0, 0];
/** N and k as the selects offer them. */
const STEP_CHOICES = [1000, 10000, 100000, 1000000];
const INTERVAL_CHOICES = [1, 10, 100, 1000];
/** The largest seed of "Random q" (the core takes a u32). */
const MAX_SEED = 4294967295;
const sameNumbers = (a, b) => a.length === b.length && a.every((v, i) => Object.is(v, b[i]));

export default {
  id: 'pros-cons',
  title: 'Pros and cons',
  summary: 'memory 4 vs 9 vs 16 floats, f32 drift, and why q is hard to read',
  /**
   * The link parameters (README, "Links"): the drift experiment (N and k as the selects offer
   * them, the step angle in radians, the axis as typed), whether the renormalized curves are
   * shown, the quaternion being read (w,x,y,z as the core holds it, any nonzero length), the
   * seed of the last "Random q" (0: none yet; the next press uses seed + 1) and the camera.
   */
  params: {
    steps: choice(STEP_CHOICES.map(String), String(DEFAULT_DRIFT.steps)),
    'step-angle': number(DEFAULT_DRIFT.stepAngle),
    axis: numbers(3, DEFAULT_DRIFT.axis, { nonzero: true }),
    renormalize: flag(false),
    interval: choice(INTERVAL_CHOICES.map(String), String(DEFAULT_DRIFT.interval)),
    q: numbers(4, FIRST_Q, { nonzero: true }),
    seed: number(0, { min: 0, max: MAX_SEED, integer: true }),
    camera: numbers(2, null, { min: -100, max: 100 }),
  },
  mount(root, { core, settings }) {
    const { fmt, formatAngle, formatQuaternion, formatVector, orderLabel, toUnit, fromUnit } = createFormat(settings);
    const ui = sceneLayout(root, {
      title: 'Pros and cons: memory, drift, readability',
      intro: 'The lecture\'s list, measured: the memory of the real types, the drift of many small f32 rotations, and a quaternion beside its meaning. Drag the picture to turn the cube.',
      canvasLabel:
        'Top left: memory per rotation as bars with one cell per float (Euler angles 3, quaternion 4, 3 by 3 matrix 9, 4 by 4 matrix 16). Top right: a cube turned by the quaternion being read. Bottom: log-log plot of the drift error against the number of composed rotations; each curve has its own line style and marker, listed in the legend.',
    });
    const header = root.querySelector('.scene-header');
    header.append(
      el(
        'div',
        { class: 'pc-verdict' },
        el('div', { class: 'pc-pros' }, el('h3', {}, 'Pros'), el('ul', {}, el('li', {}, '✓ Does not suffer from gimbal lock'), el('li', {}, '✓ Memory efficient: 4 floats against 9 for a rotation matrix'), el('li', {}, '✓ Can smoothly interpolate via slerp'))),
        el('div', { class: 'pc-cons' }, el('h3', {}, 'Cons'), el('ul', {}, el('li', {}, '✗ Harder to comprehend and debug'))),
      ),
    );

    const { scene, fit } = attachScene(ui, core.ProsConsScene, settings);

    const showMessage = (text) => setText(ui.message, text);

    // ---------- the drift experiment ----------
    const drift = { ...DEFAULT_DRIFT, axis: [...DEFAULT_DRIFT.axis] };
    /** Applies `change` to the experiment; on error nothing changes and the error is thrown. */
    function setDrift(change) {
      const next = { ...drift, ...change, axis: change.axis ?? drift.axis };
      scene.setDrift(next.steps, next.stepAngle, next.axis[0], next.axis[1], next.axis[2], next.interval);
      Object.assign(drift, next);
      showMessage('');
      refresh();
    }
    const steps = selectField({
      label: 'Steps N',
      name: 'steps',
      value: drift.steps,
      options: [
        [1000, '1000 (10³)'],
        [10000, '10 000 (10⁴)'],
        [100000, '100 000 (10⁵)'],
        [1000000, '1 000 000 (10⁶)'],
      ],
      onValue: (v) => guarded(() => setDrift({ steps: Number(v) })),
    });
    const angleLabel = () => `Step angle (${settings.get().angleUnit === 'deg' ? 'degrees' : 'radians'})`;
    const stepAngle = numberField({
      label: 'Step angle',
      name: 'step-angle',
      value: Number(toUnit(drift.stepAngle).toFixed(6)),
      onValue: (v) => setDrift({ stepAngle: fromUnit(v) }),
    });
    const stepAngleLabel = stepAngle.element.querySelector('label');
    const axisFields = ['x', 'y', 'z'].map((name, i) =>
      numberField({
        label: `axis ${name}`,
        name: `axis-${name}`,
        value: drift.axis[i],
        onValue: (v) => {
          const axis = [...drift.axis];
          axis[i] = v;
          setDrift({ axis });
        },
      }),
    );
    const renormalize = checkboxField({
      label: 'Renormalize every k steps',
      name: 'renormalize',
      onValue: (on) => {
        scene.setRenormalize(on);
        refresh();
      },
    });
    const interval = selectField({
      label: 'k =',
      name: 'interval',
      value: drift.interval,
      options: INTERVAL_CHOICES.map((k) => [k, `every ${k === 1 ? 'step' : `${k} steps`}`]),
      onValue: (v) => guarded(() => setDrift({ interval: Number(v) })),
    });

    // ---------- the quaternion being read ----------
    let source = 'preset: 90° about x';
    let seed = 0;
    let currentQ = [...FIRST_Q]; // [w, x, y, z] as the core last read it
    const qFields = ['w', 'x', 'y', 'z'].map((name, i) =>
      numberField({
        label: name,
        name: `q-${name}`,
        value: Number(FIRST_Q[i].toFixed(4)),
        onValue: (v) => {
          const q = qFields.map((f, j) => (j === i ? v : currentQ[j]));
          scene.setQuaternion(q[0], q[1], q[2], q[3]);
          source = 'typed';
          showMessage('');
          refresh({ fields: false });
        },
      }),
    );
    const random = button('Random q', () =>
      guarded(() => {
        seed += 1;
        scene.random(seed);
        source = `random, seed ${seed}`;
        refresh();
      }),
    );
    const reset = button('Reset', () =>
      guarded(() => {
        Object.assign(drift, { ...DEFAULT_DRIFT, axis: [...DEFAULT_DRIFT.axis] });
        scene.setDrift(drift.steps, drift.stepAngle, drift.axis[0], drift.axis[1], drift.axis[2], drift.interval);
        scene.setRenormalize(false);
        scene.setQuaternion(...FIRST_Q);
        scene.resetCamera();
        source = 'preset: 90° about x';
        seed = 0;
        for (const f of [stepAngle, ...axisFields, ...qFields]) f.error('');
        axisFields.forEach((f, i) => f.set(drift.axis[i]));
        refreshUnits();
        showMessage('');
        refresh();
      }),
    );

    ui.controls.append(
      el(
        'fieldset',
        { class: 'pc-group' },
        el('legend', {}, 'Drift: N small rotations in f32'),
        el('div', { class: 'field-row' }, steps.element, stepAngle.element),
        el('div', { class: 'field-row' }, axisFields.map((f) => f.element)),
        el('div', { class: 'pc-renorm' }, renormalize.element, interval.element),
      ),
      el(
        'fieldset',
        { class: 'pc-group' },
        el('legend', {}, 'Reading a quaternion (w, x, y, z)'),
        el('div', { class: 'field-row' }, qFields.map((f) => f.element)),
      ),
      el('div', { class: 'buttons' }, random, reset),
    );

    /** Runs `action`; a thrown error goes to the message line (the scene keeps its state). */
    function guarded(action) {
      try {
        action();
      } catch (err) {
        showMessage(errorText(err));
        refresh();
      }
    }
    /** A preset button; `name` (if given) says where the quaternion being read came from. */
    const preset = (label, action, name = null) =>
      button(
        label,
        () =>
          guarded(() => {
            action();
            if (name) source = name;
            refresh();
          }),
        { dataset: { preset: label } },
      );
    ui.presets.append(
      preset('90° about x', () => scene.setAxisAngle(1, 0, 0, Math.PI / 2), 'preset: 90° about x'),
      preset('180° about y', () => scene.setAxisAngle(0, 1, 0, Math.PI), 'preset: 180° about y'),
      preset('q vs −q', () => scene.negate(), 'preset: −q of the previous q (same rotation)'),
      preset('Gimbal lock (pitch 90°)', () => scene.setEuler((30 * Math.PI) / 180, Math.PI / 2, 0), 'preset: ZYX yaw 30°, pitch 90°, roll 0'),
      preset(
        '10⁶ steps, renormalized',
        () => {
          setDrift({ steps: 1000000 });
          scene.setRenormalize(true);
        },
      ),
    );

    // ---------- readouts ----------
    const out = {
      q: readoutRow(ui.readout, 'q'),
      source: readoutRow(ui.readout, 'from'),
      norm: readoutRow(ui.readout, '|q|'),
      axis: readoutRow(ui.readout, 'axis'),
      angle: readoutRow(ui.readout, 'angle θ'),
      euler: readoutRow(ui.readout, 'Euler ZYX'),
      why: readoutRow(ui.readout, 'why hard to read'),
      steps: readoutRow(ui.readout, 'N'),
      quaternionDrift: readoutRow(ui.readout, 'quaternion drift'),
      matrixDrift: readoutRow(ui.readout, 'matrix drift'),
      reference: readoutRow(ui.readout, 'f64 reference'),
      angleError: readoutRow(ui.readout, 'angle error'),
    };

    // ---------- the memory table ----------
    const memory = scene.memoryTable();
    const names = [
      ['Euler angles', 'Vec3 / DVec3'],
      ['quaternion', 'Quat / DQuat'],
      ['3×3 matrix', 'Mat3 / DMat3'],
      ['4×4 matrix', 'Mat4 / DMat4'],
    ];
    const table = el(
      'table',
      { class: 'grid pc-memory' },
      el('caption', {}, 'Memory per rotation: std::mem::size_of of glam\'s types'),
      el('thead', {}, el('tr', {}, el('th', { scope: 'col' }, 'stored as'), el('th', { scope: 'col' }, 'floats'), el('th', { scope: 'col' }, 'bytes f32'), el('th', { scope: 'col' }, 'bytes f64'))),
      el(
        'tbody',
        {},
        names.map(([name, types], i) => {
          const [floats, b32, b64] = memory.slice(3 * i, 3 * i + 3);
          const key = name.replace('×', 'x');
          return el(
            'tr',
            { class: i === 1 ? 'pc-quaternion-row' : null },
            el('th', { scope: 'row' }, i === 1 ? `${name} *` : name, el('span', { class: 'pc-types' }, types)),
            el('td', { dataset: { readout: `${key} floats` } }, String(floats)),
            el('td', { dataset: { readout: `${key} bytes` } }, String(b32)),
            el('td', { dataset: { readout: `${key} bytes f64` } }, String(b64)),
          );
        }),
      ),
    );
    ui.readout.parentElement.after(el('section', { class: 'readout-box pc-memory-box', 'aria-label': 'Memory table' }, table));

    // ---------- refresh ----------
    function refresh({ fields = true, draw = true } = {}) {
      if (draw) scene.draw();
      const r = scene.reading();
      const [w, x, y, z, norm, ax, ay, az, angle, cosHalf, sinHalf, yaw, pitch, roll, lock, ...unit] = r;
      currentQ = [w, x, y, z];
      if (fields) qFields.forEach((f, i) => f.set(currentQ[i]));
      setText(out.q, `${orderLabel()} = ${formatQuaternion(currentQ)}`);
      setText(out.source, source);
      setText(out.norm, fmt(norm));
      setText(out.axis, formatVector([ax, ay, az]));
      setText(out.angle, formatAngle(angle));
      setText(out.euler, `yaw ${formatAngle(yaw)}, pitch ${formatAngle(pitch)}, roll ${formatAngle(roll)}${lock ? ` * gimbal lock: only yaw ${pitch > 0 ? '−' : '+'} roll is fixed` : ''}`);
      const notes = [`|w| = cos(θ/2) = ${fmt(cosHalf)} hides θ = ${formatAngle(angle)}; (x, y, z) is the axis times sin(θ/2) = ${fmt(sinHalf)}, not the axis.`];
      const unitNorm = Math.abs(norm - 1) <= 1e-9;
      if (!unitNorm) notes.push(`|q| = ${fmt(norm)} ≠ 1: read as q / |q|.`);
      notes.push(w < 0 ? 'w < 0: this is −q of the q with w > 0, the same rotation.' : '−q: four other numbers, the same rotation.');
      setText(out.why, notes.join(' '));

      const [n, qDrift, mDrift, qAngle, mAngle, ref, qRaw, mRaw, on] = scene.finalErrors();
      const k = drift.interval;
      setText(out.steps, `${n} steps of ${formatAngle(drift.stepAngle)} about ${formatVector(drift.axis)}`);
      setText(out.quaternionDrift, on ? `${sci(qDrift)} (renormalized, k = ${k}; ${sci(qRaw)} without)` : `${sci(qDrift)}`);
      setText(out.matrixDrift, on ? `${sci(mDrift)} (Gram-Schmidt, k = ${k}; ${sci(mRaw)} without)` : `${sci(mDrift)}`);
      setText(out.reference, sci(ref));
      setText(out.angleError, `quaternion ${sciAngle(qAngle, settings.get().angleUnit)}, matrix ${sciAngle(mAngle, settings.get().angleUnit)}`);
      renormalize.set(on === 1);
      steps.set(drift.steps);
      interval.set(drift.interval);

      const unitDeg = settings.get().angleUnit === 'deg';
      const thetaTex = unitDeg ? `${texNumber(toUnit(angle, 'deg'), 2)}^\\circ` : `${texNumber(angle)}\\ \\text{rad}`;
      renderFormula(
        ui.formula,
        '\\begin{gathered}' +
          `${unitNorm ? 'q' : '\\frac{q}{|q|}'} = ${w < 0 ? '-' : ''}\\left(\\cos\\tfrac{\\theta}{2},\\ \\mathbf{v}\\sin\\tfrac{\\theta}{2}\\right) \\\\ = (${unit.map((v) => texNumber(v)).join(',\\ ')})` +
          ` \\\\ \\theta = ${thetaTex},\\quad \\mathbf{v} = (${[ax, ay, az].map((v) => texNumber(v)).join(',\\ ')})` +
          `\\\\[0.5em] \\underset{q}{${memory[3]}} < \\underset{R_{3\\times3}}{${memory[6]}} < \\underset{M_{4\\times4}}{${memory[9]}}\\ \\text{floats} = ${memory[4]} < ${memory[7]} < ${memory[10]}\\ \\text{bytes}` +
          '\\end{gathered}',
      );
    }

    function refreshUnits() {
      stepAngleLabel.textContent = angleLabel();
      stepAngle.set(Number(toUnit(drift.stepAngle).toFixed(6)), 6);
    }

    const stopDrag = onDrag(ui.canvas, (dx, dy) => {
      scene.orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL);
      scene.draw();
    });
    const KEYS = { ArrowLeft: [1, 0], ArrowRight: [-1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    const onKey = (e) => {
      const k = KEYS[e.key];
      if (!k) return;
      e.preventDefault();
      scene.orbit(k[0] * 0.1, k[1] * 0.1);
      scene.draw();
    };
    ui.canvas.addEventListener('keydown', onKey);
    const unsubscribe = settings.subscribe(() => {
      scene.setEmphasis(emphasis(settings.get()));
      refreshUnits();
      refresh();
    });
    refreshUnits();
    refresh();

    /** Runs the experiment `next` (all of it or nothing) and keeps it. */
    const runDrift = (next) => {
      scene.setDrift(next.steps, next.stepAngle, next.axis[0], next.axis[1], next.axis[2], next.interval);
      Object.assign(drift, next, { axis: [...next.axis] });
    };
    /**
     * Runs the experiment of a link; if the core refuses it, finds the refused parts (each tried
     * with the defaults for the rest, with N = 1 where N is not the part tried, so it is quick),
     * says so, and runs the defaults for those.
     */
    function applyDrift(next, messages) {
      let refusal;
      try {
        runDrift(next);
        return;
      } catch (err) {
        refusal = err;
      }
      const good = { ...DEFAULT_DRIFT, axis: [...DEFAULT_DRIFT.axis] };
      const before = messages.length;
      for (const [key, what] of [
        ['steps', 'steps'],
        ['stepAngle', 'step-angle'],
        ['axis', 'axis'],
        ['interval', 'interval'],
      ]) {
        try {
          runDrift({ ...good, steps: key === 'steps' ? next.steps : 1, [key]: next[key] });
          good[key] = next[key];
        } catch (err) {
          messages.push(`${what}: ${errorText(err)}; the default is used`);
        }
      }
      try {
        runDrift(good);
        if (messages.length === before) messages.push(`the drift experiment: ${errorText(refusal)}; the value before stays`);
      } catch (err) {
        messages.push(`the drift experiment: ${errorText(err)}; the defaults are used`);
        runDrift({ ...DEFAULT_DRIFT, axis: [...DEFAULT_DRIFT.axis] });
      }
    }

    return {
      /** One draw of the cached experiment, for measuring the frame time (nothing recomputed). */
      frame: () => scene.draw(),
      /** The state for a link (see `params`). */
      getState: () => ({
        steps: String(drift.steps),
        'step-angle': drift.stepAngle,
        axis: [...drift.axis],
        renormalize: scene.renormalize,
        interval: String(drift.interval),
        q: [...currentQ],
        seed,
        camera: Array.from(scene.camera()),
      }),
      /** Shows a state read from a link; returns messages for the parts the core refused. */
      setState(state) {
        const { messages, attempt } = refusals();
        applyDrift({ steps: Number(state.steps), stepAngle: state['step-angle'], axis: [...state.axis], interval: Number(state.interval) }, messages);
        scene.setRenormalize(state.renormalize);
        // Where the quaternion came from: the first preset, the last "Random q", or the link.
        seed = state.seed;
        source = 'from the link';
        if (sameNumbers(state.q, FIRST_Q)) source = 'preset: 90° about x';
        else if (seed > 0) {
          try {
            scene.random(seed);
            if (sameNumbers(Array.from(scene.reading()).slice(0, 4), state.q)) source = `random, seed ${seed}`;
          } catch {
            // the quaternion is set from the link just below
          }
        }
        attempt(
          'q',
          () => scene.setQuaternion(state.q[0], state.q[1], state.q[2], state.q[3]),
          () => {
            scene.setQuaternion(...FIRST_Q);
            source = 'preset: 90° about x';
          },
        );
        if (state.camera) attempt('camera', () => scene.setCamera(state.camera[0], state.camera[1]), () => scene.resetCamera());
        else scene.resetCamera();
        for (const f of [stepAngle, ...axisFields, ...qFields]) f.error('');
        axisFields.forEach((f, i) => f.set(drift.axis[i]));
        refreshUnits();
        showMessage('');
        refresh();
        return messages;
      },
      unmount() {
        stopDrag();
        ui.canvas.removeEventListener('keydown', onKey);
        unsubscribe();
        fit.destroy();
        scene.free();
      },
    };
  },
};
