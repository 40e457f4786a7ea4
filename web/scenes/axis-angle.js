// Scene 3, axis-angle rotation: a cube with labelled body axes turning about a chosen axis,
// with q = (cos(theta/2), v sin(theta/2)) and its numbers.
import { el, errorText, setText } from '../lib/dom.js';
import { numberField, slider, button } from '../lib/fields.js';
import { fitCanvas, animationLoop, onDrag } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { fmt, formatAngle, formatQuaternion, formatVector, orderLabel } from '../lib/format.js';
import { renderFormula, texNumber } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';

const ORBIT_PER_PIXEL = 0.01;

export default {
  id: 'axis-angle',
  title: 'Axis-angle rotation',
  summary: 'q = (cos θ/2, v sin θ/2) turns a cube about an axis',
  mount(root, { core, settings }) {
    const ui = sceneLayout(root, {
      title: 'Axis-angle rotation',
      intro: 'A rotation by the angle θ about the unit axis v is the unit quaternion q = (cos θ/2, v sin θ/2). Drag the picture to orbit the camera.',
      canvasLabel: 'A cube with its body axes x (red), y (green) and z (blue), turning about the rotation axis (yellow).',
    });
    const scene = new core.SpinScene(ui.ctx, 1, 1, 1);
    const fit = fitCanvas(ui.canvasBox, ui.canvas, (w, h, dpr) => {
      scene.resize(w, h, dpr);
      scene.draw();
    });
    scene.resize(fit.size.width, fit.size.height, fit.size.pixelRatio);
    scene.setEmphasis(emphasis());

    const axis = [1, 1, 0];
    const showMessage = (text) => setText(ui.message, text);
    const applyAxis = () => {
      scene.setAxis(axis[0], axis[1], axis[2]);
      showMessage('');
      refresh();
    };
    const fields = ['x', 'y', 'z'].map((name, i) =>
      numberField({
        label: `axis ${name}`,
        name: `axis-${name}`,
        value: axis[i],
        onValue: (v) => {
          const before = axis[i];
          axis[i] = v;
          try {
            applyAxis();
          } catch (err) {
            axis[i] = before; // keep the last good axis
            throw err;
          }
        },
      }),
    );
    const speed = slider({
      label: 'Angular speed (rad/s)',
      name: 'speed',
      min: -3,
      max: 3,
      step: 0.1,
      value: 0.8,
      format: (v) => `${fmt(v, 1)} rad/s`,
      onValue: (v) => scene.setSpeed(v),
    });
    const play = button('Pause', () => loop.toggle(), { class: 'primary', 'aria-pressed': 'false' });
    const reset = button('Reset', () => {
      scene.setAngle(0);
      scene.resetCamera();
      refresh();
    });
    ui.controls.append(el('div', { class: 'field-row' }, fields.map((f) => f.element)), speed.element, el('div', { class: 'buttons' }, play, reset));

    const preset = (label, a, angle) =>
      button(label, () => {
        a.forEach((v, i) => {
          axis[i] = v;
          fields[i].set(v);
        });
        try {
          applyAxis();
          scene.setAngle(angle);
          loop.pause();
          refresh();
        } catch (err) {
          showMessage(errorText(err));
        }
      });
    ui.presets.append(preset('90° about x', [1, 0, 0], Math.PI / 2), preset('120° about (1, 1, 1)', [1, 1, 1], (2 * Math.PI) / 3), preset('180° about y', [0, 1, 0], Math.PI));

    const out = {
      angle: readoutRow(ui.readout, 'angle θ'),
      q: readoutRow(ui.readout, 'q'),
      axisAngle: readoutRow(ui.readout, 'axis, angle'),
    };

    let lastReadout = -Infinity;
    function refresh({ draw = true } = {}) {
      if (draw) scene.draw();
      const q = scene.orientation();
      try {
        const parts = q.toArray();
        const [ax, ay, az, a] = q.toAxisAngle();
        const theta = scene.angle;
        setText(out.angle, formatAngle(theta));
        setText(out.q, `${orderLabel()} = ${formatQuaternion(parts)}`);
        setText(out.axisAngle, `${formatVector([ax, ay, az])}, ${formatAngle(a)}`);
        renderFormula(
          ui.formula,
          `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\mathbf{v}\\sin\\tfrac{\\theta}{2}\\right) = (${parts.map((v) => texNumber(v)).join(',\\ ')})`,
        );
      } finally {
        q.free();
      }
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
      scene.setEmphasis(emphasis());
      refresh();
    });
    refresh();

    return {
      /** One update and draw, for measuring the frame time. */
      frame: () => scene.frame(1 / 60),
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
