// Scene 4, conventions: the playground's settings (component order, angle unit, decimals),
// which apply to every scene; the lecture's R_q for column vectors (v' = R_q v) next to its
// transpose for a row-vector library (v' = v R_q^T), giving the same v'; and a right-hand-rule
// picture of the axes, a positive angle, v and v'.
import { el, errorText, setText } from '../lib/dom.js';
import { numberField, slider, button } from '../lib/fields.js';
import { attachScene, onDrag } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { createFormat } from '../lib/format.js';
import { renderFormula, texMatrix, texNumber } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';
import { choiceGroup } from '../lib/conventions-choice.js';
import { number, numbers, refusals } from '../lib/state.js';

const ORBIT_PER_PIXEL = 0.01;
/** Reset's state (the core's default). The angle is π/3 correctly rounded (Rust's FRAC_PI_3),
 * one ulp above `Math.PI / 3`. */
const DEFAULT = { axis: [1, 2, 2], angle: 1.0471975511965979, vector: [1, 0, 0] };
const ORDERS = {
  wxyz: { label: '(w, x, y, z)', hint: 'the lecture: real part first' },
  xyzw: { label: '(x, y, z, w)', hint: 'glam, three.js, Unity: real part last' },
};
const UNITS = {
  rad: { label: 'radians', hint: 'the core API, Math.sin' },
  deg: { label: 'degrees', hint: 'most editors and inspectors' },
};

/** The upper-left 3x3 block of 16 numbers given row by row. */
const block3 = (m) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[4 * r + c]));

export default {
  id: 'conventions',
  title: 'Conventions',
  summary: 'wxyz or xyzw, radians or degrees, R_q or its transpose, right-handed',
  /**
   * The link parameters (README, "Links"): the axis as typed (any nonzero length), the angle in
   * radians, the vector v and the camera. This scene's own choices (component order, angle
   * unit, decimals) are the shared settings, which every scene's link carries already.
   */
  params: {
    axis: numbers(3, DEFAULT.axis, { nonzero: true }),
    angle: number(DEFAULT.angle),
    vector: numbers(3, DEFAULT.vector),
    camera: numbers(2, null, { min: -100, max: 100 }),
  },
  mount(root, { core, settings }) {
    const { formatAngle, formatQuaternion, formatVector, orderLabel, toUnit, fromUnit } = createFormat(settings);
    const ui = sceneLayout(root, {
      title: 'Conventions',
      intro:
        'The same rotation, written the ways libraries write it. The settings chosen here apply to every scene. The lecture multiplies column vectors (v′ = R_q v); a row-vector library uses the transpose (v′ = v R_qᵀ): both give the same v′. Drag the picture to orbit the camera.',
      canvasLabel:
        'A right-hand-rule picture: the axes x (red, to the right), y (green, up) and z (blue, towards you), the rotation axis a (yellow) with a curled arrow showing the direction of a positive angle, counter-clockwise seen from the tip of the axis, and the vector v (white) turned into v′ (violet) along a dashed path. Drag or use the arrow keys to orbit.',
    });
    const { scene, fit } = attachScene(ui, core.ConventionsScene, settings);
    const showMessage = (text) => setText(ui.message, text);

    // ---- the settings, for every scene ----
    const s0 = settings.get();
    const order = choiceGroup({
      legend: 'Quaternion component order',
      name: 'order',
      value: s0.order,
      options: Object.entries(ORDERS).map(([value, o]) => ({ value, ...o })),
      onChange: (value) => settings.set({ order: value }),
    });
    const unit = choiceGroup({
      legend: 'Angle unit',
      name: 'angle-unit',
      value: s0.angleUnit,
      options: Object.entries(UNITS).map(([value, u]) => ({ value, ...u })),
      onChange: (value) => settings.set({ angleUnit: value }),
    });
    const digits = slider({
      label: 'Decimals in readouts',
      name: 'digits',
      min: 0,
      max: 10,
      step: 1,
      value: s0.digits,
      format: (v) => `${v} decimal${v === 1 ? '' : 's'}`,
      onValue: (v) => settings.set({ digits: v }),
    });
    const resetSettings = button('Reset settings to defaults', () => {
      const { order: o, angleUnit, digits: d } = settings.DEFAULTS;
      settings.set({ order: o, angleUnit, digits: d });
    });
    const settingsBox = el(
      'fieldset',
      { class: 'conventions-group conventions-settings' },
      el('legend', {}, 'Settings for every scene'),
      el('p', { class: 'conventions-note' }, 'These apply to the readouts of every scene, and this browser remembers them.'),
      order.element,
      unit.element,
      digits.element,
      el('div', { class: 'buttons' }, resetSettings),
    );
    ui.controls.append(settingsBox);

    // ---- the rotation and the vector ----
    const axis = [...DEFAULT.axis];
    const vec = [...DEFAULT.vector];
    const keepOnError = (values, i, v, apply) => {
      const before = values[i];
      values[i] = v;
      try {
        apply();
      } catch (err) {
        values[i] = before; // keep the last good state
        throw err;
      }
      showMessage('');
      refresh();
    };
    const axisFields = ['x', 'y', 'z'].map((name, i) =>
      numberField({
        label: `axis ${name}`,
        name: `axis-${name}`,
        value: axis[i],
        onValue: (v) => keepOnError(axis, i, v, () => scene.setAxis(axis[0], axis[1], axis[2])),
      }),
    );
    const angleField = numberField({
      label: 'angle θ',
      name: 'angle',
      unit: settings.get().angleUnit,
      value: Number(toUnit(DEFAULT.angle).toFixed(4)),
      onValue: (v) => {
        scene.setAngle(fromUnit(v));
        showMessage('');
        refresh();
      },
    });
    const angleUnitText = angleField.element.querySelector('.unit');
    const vectorFields = ['x', 'y', 'z'].map((name, i) =>
      numberField({
        label: `v ${name}`,
        name: `v-${name}`,
        value: vec[i],
        onValue: (v) => keepOnError(vec, i, v, () => scene.setVector(vec[0], vec[1], vec[2])),
      }),
    );
    const showState = () => {
      axisFields.forEach((f, i) => f.set(axis[i]));
      vectorFields.forEach((f, i) => f.set(vec[i]));
      angleField.set(toUnit(scene.angle));
      setText(angleUnitText, ` (${settings.get().angleUnit})`);
    };
    const reset = button('Reset', () => {
      scene.reset();
      axis.splice(0, 3, ...DEFAULT.axis);
      vec.splice(0, 3, ...DEFAULT.vector);
      showState();
      showMessage('');
      refresh();
    });
    ui.controls.append(
      el(
        'fieldset',
        { class: 'conventions-group' },
        el('legend', {}, 'Rotation q: axis a and angle θ'),
        el('div', { class: 'field-row' }, axisFields.map((f) => f.element)),
        angleField.element,
      ),
      el('fieldset', { class: 'conventions-group' }, el('legend', {}, 'Vector v'), el('div', { class: 'field-row' }, vectorFields.map((f) => f.element))),
      el('div', { class: 'buttons' }, reset),
    );

    const preset = (label, apply) =>
      button(label, () => {
        try {
          apply();
          showState();
          showMessage('');
          refresh();
        } catch (err) {
          showMessage(errorText(err));
        }
      });
    const setRotation = (a, angle, v) => {
      scene.setAxis(a[0], a[1], a[2]);
      scene.setAngle(angle);
      scene.setVector(v[0], v[1], v[2]);
      axis.splice(0, 3, ...a);
      vec.splice(0, 3, ...v);
    };
    ui.presets.append(
      preset('90° about x (y → z)', () => setRotation([1, 0, 0], Math.PI / 2, [0, 1, 0])),
      preset('90° about z (x → y)', () => setRotation([0, 0, 1], Math.PI / 2, [1, 0, 0])),
      preset('120° about (1, 1, 1)', () => setRotation([1, 1, 1], (2 * Math.PI) / 3, [1, 0, 0])),
      preset('q → −q (θ + 360°)', () => scene.setAngle(scene.angle + 2 * Math.PI)),
    );

    // ---- below the picture: handedness, and both orders and both units side by side ----
    const card = (key, title) => {
      const value = el('span', { class: 'conventions-card-value' });
      const mark = el('span', { class: 'conventions-card-mark' });
      const element = el(
        'div',
        { class: 'conventions-card', dataset: { compare: key } },
        el('span', { class: 'conventions-card-title' }, title),
        value,
        mark,
      );
      return {
        element,
        show(text, chosen) {
          setText(value, text);
          setText(mark, chosen ? '✓ chosen' : '');
          element.classList.toggle('chosen', chosen);
        },
      };
    };
    const cards = {
      wxyz: card('wxyz', `q as ${ORDERS.wxyz.label}`),
      xyzw: card('xyzw', `q as ${ORDERS.xyzw.label}`),
      deg: card('deg', 'θ in degrees'),
      rad: card('rad', 'θ in radians'),
    };
    // The handedness in words and the (wide) formulas go below the picture; both orders and
    // both units, side by side, go next to the settings that choose between them.
    const stage = ui.canvasBox.parentElement;
    stage.append(
      el(
        'p',
        { class: 'conventions-handedness' },
        el('strong', {}, 'Right-handed: x × y = z. '),
        'A positive angle turns counter-clockwise seen from the tip of the axis: point your right thumb along the axis a, and your fingers curl the positive way (the curled arrow +θ). At the starting camera x points right, y up and z towards you.',
      ),
      ui.formula,
    );
    settingsBox.after(
      el(
        'div',
        { class: 'conventions-compare', role: 'group', 'aria-label': 'The same rotation in both component orders and both angle units' },
        cards.wxyz.element,
        cards.xyzw.element,
        cards.deg.element,
        cards.rad.element,
      ),
    );

    // ---- the formula with the live numbers ----
    const formulas = {
      qCaption: el('p', { class: 'conventions-formula-caption' }, 'q = (cos θ/2, a sin θ/2), in the chosen component order'),
      q: el('div', { class: 'conventions-formula' }),
      columnCaption: el('p', { class: 'conventions-formula-caption' }, 'Column vectors (the lecture, glam): v′ = R_q v'),
      column: el('div', { class: 'conventions-formula' }),
      rowCaption: el('p', { class: 'conventions-formula-caption' }, 'Row vectors (the course library): v′ = v R_qᵀ, “we need to transpose this for our math library”'),
      row: el('div', { class: 'conventions-formula' }),
      note: el('p', { class: 'conventions-formula-caption' }, 'The upper-left 3×3 blocks of the 4×4 matrices; their last row and column are 0 0 0 1.'),
    };
    ui.formula.append(...Object.values(formulas));

    const out = {
      q: readoutRow(ui.readout, 'q'),
      angle: readoutRow(ui.readout, 'angle θ'),
      axis: readoutRow(ui.readout, 'axis a'),
      column: readoutRow(ui.readout, 'v′ = R_q v'),
      row: readoutRow(ui.readout, 'v′ = v R_qᵀ'),
      quaternion: readoutRow(ui.readout, 'v′ = q v q⁻¹'),
      difference: readoutRow(ui.readout, 'difference'),
    };

    function refresh() {
      scene.draw();
      const s = settings.get();
      const parts = scene.quaternion();
      const theta = scene.angle;
      const v = scene.vector();
      const column = scene.columnImage();
      const row = scene.rowImage();
      const R = block3(scene.columnMatrix());
      const RT = block3(scene.rowMatrix());
      const difference = scene.difference;
      const d = Math.min(3, s.digits);

      setText(out.q, `${orderLabel()} = ${formatQuaternion(parts)}`);
      setText(out.angle, formatAngle(theta));
      setText(out.axis, formatVector(scene.axis()));
      setText(out.column, formatVector(column));
      setText(out.row, formatVector(row));
      setText(out.quaternion, formatVector(scene.quaternionImage()));
      setText(out.difference, `${difference === 0 ? '0' : difference.toExponential(1)}${difference < 1e-9 ? ': the same v′ up to rounding' : ''}`);

      cards.wxyz.show(formatQuaternion(parts, 'wxyz'), s.order === 'wxyz');
      cards.xyzw.show(formatQuaternion(parts, 'xyzw'), s.order === 'xyzw');
      cards.deg.show(formatAngle(theta, 'deg'), s.angleUnit === 'deg');
      cards.rad.show(formatAngle(theta, 'rad'), s.angleUnit === 'rad');

      const names = s.order === 'xyzw' ? 'x, y, z, w' : 'w, x, y, z';
      const shown = s.order === 'xyzw' ? [parts[1], parts[2], parts[3], parts[0]] : parts;
      renderFormula(formulas.q, `q = (${names}) = (${shown.map((c) => texNumber(c, d)).join(',\\ ')})`);
      renderFormula(formulas.column, `R_q\\,v = ${texMatrix(R, d)}\\, ${texMatrix(v.map((c) => [c]), d)} = ${texMatrix(column.map((c) => [c]), d)}`);
      renderFormula(formulas.row, `\\begin{gathered} v\\,R_q^{\\mathsf T} = ${texMatrix([v], d)}\\, ${texMatrix(RT, d)} \\\\ = ${texMatrix([row], d)} \\end{gathered}`);
    }

    const syncSettings = () => {
      const s = settings.get();
      order.set(s.order);
      unit.set(s.angleUnit);
      digits.set(s.digits);
      angleField.set(toUnit(scene.angle));
      setText(angleUnitText, ` (${s.angleUnit})`);
      scene.setEmphasis(emphasis(settings.get()));
      refresh();
    };

    const stopDrag = onDrag(ui.canvas, (dx, dy) => {
      scene.orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL);
      scene.draw();
    });
    const KEYS = { ArrowLeft: [1, 0], ArrowRight: [-1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    ui.canvas.addEventListener('keydown', (e) => {
      const k = KEYS[e.key];
      if (!k) return;
      e.preventDefault();
      scene.orbit(k[0] * 0.1, k[1] * 0.1);
      scene.draw();
    });
    const unsubscribe = settings.subscribe(syncSettings);
    refresh();

    return {
      /** One draw of the picture, for measuring the frame time (the scene does not animate). */
      frame: () => scene.draw(),
      /** The state for a link (see `params`): the typed axis and vector, the angle as set. */
      getState: () => ({
        axis: [...axis],
        angle: scene.angle,
        vector: [...vec],
        camera: Array.from(scene.camera()),
      }),
      /** Shows a state read from a link; returns messages for the parts the core refused. */
      setState(state) {
        const { messages, attempt } = refusals();
        axis.splice(0, 3, ...state.axis);
        attempt(
          'axis',
          () => scene.setAxis(axis[0], axis[1], axis[2]),
          () => {
            axis.splice(0, 3, ...DEFAULT.axis);
            scene.setAxis(axis[0], axis[1], axis[2]);
          },
        );
        attempt(
          'angle',
          () => scene.setAngle(state.angle),
          () => scene.setAngle(DEFAULT.angle),
        );
        vec.splice(0, 3, ...state.vector);
        attempt(
          'vector',
          () => scene.setVector(vec[0], vec[1], vec[2]),
          () => {
            vec.splice(0, 3, ...DEFAULT.vector);
            scene.setVector(vec[0], vec[1], vec[2]);
          },
        );
        if (state.camera) attempt('camera', () => scene.setCamera(state.camera[0], state.camera[1]), () => scene.resetCamera());
        else scene.resetCamera();
        showState();
        showMessage('');
        refresh();
        return messages;
      },
      unmount() {
        stopDrag();
        unsubscribe();
        fit.destroy();
        scene.free();
      },
    };
  },
};
