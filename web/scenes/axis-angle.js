// Scene 3, axis-angle rotation: q = (cos θ/2, v sin θ/2) turns a cube with labelled body axes
// about the axis v; a point p goes to its image q p q⁻¹ along an arc about the axis; the
// lecture's axis-angle matrix and R_q are shown side by side (they are equal). The axis is set
// by dragging on the sphere gizmo (bottom right of the canvas) or by typing; dragging elsewhere
// orbits the camera. All the numbers come from the WASM core (AxisAngleScene).
import { el, errorText, setText, isFocused } from '../lib/dom.js';
import { numberField, slider, button } from '../lib/fields.js';
import { attachScene, animationLoop, onDrag, prefersReducedMotion } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { createFormat } from '../lib/format.js';
import { renderFormula, texNumber, texMatrix } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';
import { texAngle, texScientific, rowsOf, scientific } from '../lib/axis-angle-tex.js';
import { number, numbers, flag, refusals } from '../lib/state.js';

const ORBIT_PER_PIXEL = 0.01;
const TAU = 2 * Math.PI;
const DEFAULT_AXIS = [1, 1, 0];
const DEFAULT_POINT = [1, 0, 0];
const READOUT_INTERVAL_MS = 250;
/** Any finite value is accepted by the link; the core refuses what it cannot use. */
const ANY_FINITE = { min: -Number.MAX_VALUE, max: Number.MAX_VALUE };

export default {
  id: 'axis-angle',
  title: 'Axis-angle rotation',
  summary: 'q = (cos θ/2, v sin θ/2) turns a cube about an axis',
  /**
   * The link parameters (README, "Links"): the axis as typed (any nonzero length), the angle θ
   * in radians as given (the scene keeps it mod 4π, the same quaternion), the point p, the
   * camera [yaw, pitch] (null: the starting camera) and whether the angle plays.
   */
  params: {
    axis: numbers(3, DEFAULT_AXIS, { ...ANY_FINITE, nonzero: true }),
    angle: number(0, ANY_FINITE),
    point: numbers(3, DEFAULT_POINT, ANY_FINITE),
    camera: numbers(2, null, { min: -100, max: 100 }),
    play: flag(true),
  },
  mount(root, { core, settings }) {
    const { formatAngle, formatQuaternion, formatVector, orderLabel, toUnit, fromUnit } = createFormat(settings);
    const ui = sceneLayout(root, {
      title: 'Axis-angle rotation',
      intro:
        'A rotation by the angle θ about the unit axis v is the unit quaternion q = (cos θ/2, v sin θ/2); it takes a point p to q p q⁻¹. Drag the sphere (bottom right) to aim the axis, drag elsewhere to orbit the camera.',
      canvasLabel:
        'A cube with its body axes x (red), y (green) and z (blue), turned about the rotation axis v (yellow, arrow at +v). The point p (magenta dot, labelled p) and its image q p q⁻¹ (cyan dot, labelled) lie on a circle about the axis; the cyan arc with an arrow is the path swept as θ grows from 0. Bottom right: a sphere gizmo showing the axis v as a yellow handle; drag on it to aim the axis.',
    });
    const { scene, fit } = attachScene(ui, core.AxisAngleScene, settings);
    root.classList.add('aa-scene');

    // The two matrices side by side, under the picture (where there is room for them).
    const matrixM = el('div', { class: 'aa-matrix', role: 'group', 'aria-label': 'The axis-angle matrix M(v, θ)' });
    const matrixR = el('div', { class: 'aa-matrix', role: 'group', 'aria-label': 'The quaternion rotation matrix R_q' });
    const matrixDiff = el('div', { class: 'aa-matrix-diff', role: 'group', 'aria-label': 'The largest difference between them' });
    const matrices = el('div', { class: 'formula aa-matrices', role: 'group', 'aria-label': 'The axis-angle matrix and R_q side by side' }, matrixM, matrixR, matrixDiff);
    ui.canvasBox.after(matrices);

    const showMessage = (text) => setText(ui.message, text);

    // ---- the axis v and the point p: typed, last good values kept ----
    const typedAxis = [...DEFAULT_AXIS];
    const typedPoint = [...DEFAULT_POINT];
    const vectorFields = (what, name, typed, apply) =>
      ['x', 'y', 'z'].map((c, i) =>
        numberField({
          label: `${what} ${c}`,
          name: `${name}-${c}`,
          value: typed[i],
          onValue: (v) => {
            const before = typed[i];
            typed[i] = v;
            try {
              apply(typed);
            } catch (err) {
              typed[i] = before; // keep the last good vector
              throw err;
            }
            // The other fields show the values in use again (a refused entry there is dropped).
            fields[name].forEach((f, j) => {
              if (j !== i && f.input.getAttribute('aria-invalid') === 'true') f.set(typed[j]);
            });
            showMessage('');
            refresh();
          },
        }),
      );
    const fields = {};
    fields.axis = vectorFields('axis', 'axis', typedAxis, (a) => scene.setAxis(a[0], a[1], a[2]));
    fields.point = vectorFields('point', 'point', typedPoint, (p) => scene.setPoint(p[0], p[1], p[2]));
    const showAxisInFields = () => {
      const a = scene.axis();
      a.forEach((v, i) => {
        typedAxis[i] = v; // exact, for the link (the field shows 4 decimals)
        fields.axis[i].set(v);
      });
    };

    // The angle and the camera as last given (typed, or from a link): the scene keeps θ mod 4π
    // and the yaw mod 2π, but while it still holds what it made of them, the link says what was
    // given (the same picture), so that a link comes back as it was written.
    let angleGiven = null;
    let cameraGiven = null;
    const noteAngle = (given) => {
      angleGiven = { given, stored: scene.angle };
    };
    const currentAngle = () => (angleGiven && scene.angle === angleGiven.stored ? angleGiven.given : scene.angle);
    const currentCamera = () => {
      const c = Array.from(scene.camera());
      return cameraGiven && c[0] === cameraGiven.stored[0] && c[1] === cameraGiven.stored[1] ? [...cameraGiven.given] : c;
    };

    // ---- the angle θ: a slider over one turn and a field in the chosen unit ----
    const angleSlider = slider({
      label: 'Angle θ (slider: one turn, 0 to 2π)',
      name: 'angle-slider',
      min: 0,
      max: TAU,
      step: 'any',
      value: 0,
      format: (v) => formatAngle(v),
      onValue: (v) => {
        loop.pause();
        scene.setAngle(v);
        noteAngle(v);
        showAngleInField();
        showMessage('');
        refresh();
      },
    });
    const angleField = numberField({
      label: 'angle θ typed',
      name: 'angle',
      unit: settings.get().angleUnit,
      value: 0,
      onValue: (v) => {
        loop.pause();
        scene.setAngle(fromUnit(v));
        noteAngle(fromUnit(v));
        angleSlider.set(scene.turnAngle);
        showMessage('');
        refresh();
      },
    });
    const angleUnit = angleField.element.querySelector('.unit');
    const showAngleInField = () => {
      if (!isFocused(angleField.input)) angleField.set(toUnit(currentAngle()), 4);
    };
    const showAngle = () => {
      showAngleInField();
      if (!isFocused(angleSlider.input)) angleSlider.set(scene.turnAngle);
    };

    const play = button('Pause', () => loop.toggle(), { class: 'primary', 'data-action': 'play' });
    const reset = button(
      'Reset',
      () => {
        scene.reset();
        angleGiven = null;
        cameraGiven = null;
        showAngle();
        showMessage('');
        refresh();
      },
      { 'data-action': 'reset', title: 'Angle 0 and the starting camera' },
    );
    const group = (legend, ...children) => el('fieldset', { class: 'aa-group' }, el('legend', {}, legend), ...children);
    ui.controls.append(
      group('Rotation axis v (any length, normalized)', el('div', { class: 'field-row' }, fields.axis.map((f) => f.element))),
      angleSlider.element,
      angleField.element,
      group('Point p (rotated to q p q⁻¹)', el('div', { class: 'field-row' }, fields.point.map((f) => f.element))),
      el('div', { class: 'buttons' }, play, reset),
    );

    // ---- presets: the classic cases ----
    const preset = (label, name, run) =>
      button(
        label,
        () => {
          loop.pause();
          try {
            run();
            showMessage('');
          } catch (err) {
            showMessage(errorText(err));
          }
          showAngle();
          refresh();
        },
        { 'data-preset': name },
      );
    const aboutAxis = (axis, angle) => () => {
      scene.setAxis(axis[0], axis[1], axis[2]);
      axis.forEach((v, i) => {
        typedAxis[i] = v;
        fields.axis[i].set(v);
      });
      scene.setAngle(angle);
    };
    ui.presets.append(
      preset('90° about x', 'x90', aboutAxis([1, 0, 0], Math.PI / 2)),
      preset('120° about (1, 1, 1)', 'diag120', aboutAxis([1, 1, 1], TAU / 3)),
      preset('180° about y', 'y180', aboutAxis([0, 1, 0], Math.PI)),
      preset('q → −q (θ + 2π)', 'negate', () => scene.setAngle(scene.angle + TAU)),
    );

    // ---- readouts ----
    const out = {
      angle: readoutRow(ui.readout, 'angle θ'),
      axis: readoutRow(ui.readout, 'axis v'),
      q: readoutRow(ui.readout, 'q'),
      opposite: readoutRow(ui.readout, '−q = q(θ ± 2π)'),
      point: readoutRow(ui.readout, 'point p'),
      image: readoutRow(ui.readout, 'image q p q⁻¹'),
      difference: readoutRow(ui.readout, 'max |M − R_q|'),
      back: readoutRow(ui.readout, 'axis, angle from q'),
    };

    function refresh({ draw = true } = {}) {
      if (draw) scene.draw();
      const theta = scene.angle;
      const turn = scene.turnAngle;
      const q = scene.quaternion();
      const opposite = scene.opposite();
      const axis = scene.axis();
      const point = scene.point();
      const image = scene.image();
      const [bx, by, bz, backAngle] = scene.axisAngleBack();
      const difference = scene.largestDifference;
      const second = scene.secondTurn;

      setText(out.angle, second ? `${formatAngle(theta)} = ${formatAngle(turn)} + one full turn (second turn: q is negated)` : formatAngle(theta));
      setText(out.axis, formatVector(axis));
      setText(out.q, `${orderLabel()} = ${formatQuaternion(q)}`);
      setText(out.opposite, `${formatQuaternion(opposite)}, the same rotation`);
      setText(out.point, formatVector(point));
      setText(out.image, formatVector(image));
      setText(out.difference, scientific(difference));
      setText(out.back, `${formatVector([bx, by, bz])}, ${formatAngle(backAngle)}`);

      const unit = settings.get().angleUnit;
      const half = texAngle(theta / 2, unit);
      const list = (values) => `(${Array.from(values, (v) => texNumber(v)).join(',\\ ')})`;
      renderFormula(
        ui.formula,
        [
          '\\begin{gathered}',
          'q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\mathbf{v}\\sin\\tfrac{\\theta}{2}\\right)',
          `\\\\ \\tfrac{\\theta}{2} = ${half}`,
          `\\\\ \\mathbf{v} = ${list(axis)}`,
          `\\\\ q = ${list(q)}`,
          `\\\\ q\\,p\\,q^{-1} = ${list(image)}`,
          '\\end{gathered}',
        ].join(' '),
      );
      const captioned = (caption, values) => `\\begin{gathered} ${caption} \\\\ ${texMatrix(rowsOf(values), 3, 'pmatrix')} \\end{gathered}`;
      renderFormula(matrixM, captioned('\\text{axis-angle } M(\\mathbf{v}, \\theta)', scene.axisAngleMatrix()));
      renderFormula(matrixR, captioned('R_q', scene.rotationQuaternionMatrix()));
      renderFormula(matrixDiff, `\\max \\left|M - R_q\\right| = ${texScientific(difference)}`);
    }

    // ---- Play: the angle grows, the image sweeps its arc ----
    let lastReadout = -Infinity;
    const loop = animationLoop(
      (dt) => {
        scene.frame(dt);
        const now = performance.now();
        if (now - lastReadout > READOUT_INTERVAL_MS) {
          lastReadout = now;
          showAngle();
          refresh({ draw: false });
        }
      },
      {
        onError: showMessage,
        onChange: (playing) => {
          play.textContent = playing ? 'Pause' : 'Play';
          if (!playing) {
            showAngle();
            refresh();
          }
        },
      },
    );
    play.textContent = loop.playing ? 'Pause' : 'Play';

    // ---- dragging: on the gizmo it aims the axis, elsewhere it orbits the camera ----
    const local = (e) => {
      const rect = ui.canvas.getBoundingClientRect();
      return [e.clientX - rect.left, e.clientY - rect.top];
    };
    let dragMode = 'orbit';
    const aimAxis = (e) => {
      const [x, y] = local(e);
      if (scene.pointAxisAt(x, y)) {
        showAxisInFields();
        showMessage('');
        refresh();
      }
    };
    const stopDrag = onDrag(
      ui.canvas,
      (dx, dy, e) => {
        if (dragMode === 'axis') {
          aimAxis(e);
        } else {
          scene.orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL);
          if (!loop.playing) refresh();
        }
      },
      {
        onStart: (e) => {
          const [x, y] = local(e);
          dragMode = scene.gizmoContains(x, y) ? 'axis' : 'orbit';
          if (dragMode === 'axis') aimAxis(e);
        },
      },
    );
    const hover = (e) => {
      const [x, y] = local(e);
      ui.canvas.classList.toggle('aa-on-gizmo', scene.gizmoContains(x, y));
    };
    ui.canvas.addEventListener('pointermove', hover);
    const KEYS = { ArrowLeft: [1, 0], ArrowRight: [-1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    const onKey = (e) => {
      const k = KEYS[e.key];
      if (!k) return;
      e.preventDefault();
      scene.orbit(k[0] * 0.1, k[1] * 0.1);
      if (!loop.playing) refresh();
    };
    ui.canvas.addEventListener('keydown', onKey);

    const unsubscribe = settings.subscribe((s) => {
      scene.setEmphasis(emphasis(s));
      setText(angleUnit, ` (${s.angleUnit})`);
      angleField.set(toUnit(currentAngle()), 4);
      angleSlider.set(scene.turnAngle);
      refresh();
    });
    refresh();

    return {
      /** One update and draw, for measuring the frame time. */
      frame: () => scene.frame(1 / 60),
      /** For the tests: the sphere gizmo on the canvas, [centerX, centerY, radius] in CSS px. */
      gizmo: () => Array.from(scene.gizmo()),
      /** The state for a link (see `params`): the typed axis and point, exact numbers. */
      getState: () => ({
        axis: [...typedAxis],
        angle: currentAngle(),
        point: [...typedPoint],
        camera: currentCamera(),
        play: loop.playing,
      }),
      /** Shows a state read from a link; returns messages for the parts the core refused. */
      setState(state) {
        const { messages, attempt } = refusals();
        loop.pause();
        scene.reset(); // angle 0 and the starting camera
        angleGiven = null;
        cameraGiven = null;
        for (const [what, typed, fallback, set] of [
          ['axis', typedAxis, DEFAULT_AXIS, (v) => scene.setAxis(v[0], v[1], v[2])],
          ['point', typedPoint, DEFAULT_POINT, (v) => scene.setPoint(v[0], v[1], v[2])],
        ]) {
          typed.splice(0, 3, ...state[what]);
          attempt(what, () => set(typed), () => {
            typed.splice(0, 3, ...fallback);
            set(typed);
          });
          fields[what].forEach((f, i) => f.set(typed[i], 12));
        }
        attempt('angle', () => {
          scene.setAngle(state.angle);
          noteAngle(state.angle);
        });
        if (state.camera) {
          attempt('camera', () => {
            scene.setCamera(state.camera[0], state.camera[1]);
            cameraGiven = { given: [...state.camera], stored: Array.from(scene.camera()) };
          });
        }
        angleField.set(toUnit(currentAngle()), 12);
        angleField.error('');
        angleSlider.set(scene.turnAngle);
        showMessage('');
        if (state.play && !prefersReducedMotion()) loop.play();
        refresh();
        return messages;
      },
      unmount() {
        loop.destroy();
        stopDrag();
        ui.canvas.removeEventListener('pointermove', hover);
        ui.canvas.removeEventListener('keydown', onKey);
        unsubscribe();
        fit.destroy();
        scene.free();
        root.classList.remove('aa-scene');
      },
    };
  },
};
