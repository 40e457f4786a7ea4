// Scene 1, complex numbers: z = a + bi as a 2D vector; the four operations of the lecture as
// arrows on the complex plane, and multiplication as rotation (the angles add, the lengths
// multiply). Every number comes from the WASM core's ComplexPlaneScene.
import { el, errorText, setText, isFocused } from '../lib/dom.js';
import { numberField, button } from '../lib/fields.js';
import { attachScene, onDrag } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { createFormat } from '../lib/format.js';
import { renderFormula } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';
import { formatPair, texComplex, texParenComplex, texShort, texTerm } from '../lib/complex-format.js';
import { number, numbers, choice, flag, refusals } from '../lib/state.js';

/** The results that can be shown or hidden, in the lecture's order (names as in setShown). */
const RESULTS = [
  { name: 'sum', label: 'z1 + z2', note: 'with the parallelogram' },
  { name: 'difference', label: 'z1 − z2', note: '' },
  { name: 'product', label: 'z1 z2', note: 'with the angle arcs' },
  { name: 'quotient', label: 'z1 / z2', note: '' },
  { name: 'conjugate', label: 'z1*', note: 'the mirror image' },
];

const PRESETS = [
  ['i × i = −1', 'i-times-i'],
  ['(1 + 2i)(3 + 4i)', 'textbook-product'],
  ['Unit z2 turns z1', 'unit-rotation'],
  ['z2 = 0', 'zero-divisor'],
  ['Reset', 'reset'],
];

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const superscript = (n) => String(n).replace(/\d/g, (d) => SUPERSCRIPT[d]);

const KEYS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

/** What Reset shows (the Rust default): z1 = 2 + i, z2 = -1 + i, every result shown, z1 selected. */
const DEFAULTS = { z1: [2, 1], z2: [-1, 1] };
/** Any finite part is accepted by the link; the core refuses what overflows (|z1|^2 > 1e308). */
const ANY_FINITE = { min: -Number.MAX_VALUE, max: Number.MAX_VALUE };
/** Most presses of "Multiply z1 by i" a link replays. */
const MAX_TURNS = 10000;

/** `z (-i)^turns`: the point that `turns` quarter turns take to z (exact: swaps and signs). */
function turnBack([re, im], turns) {
  let z = [re, im];
  for (let k = 0; k < turns % 4; k += 1) z = [z[1], -z[0]];
  return z;
}

export default {
  id: 'complex',
  title: 'Complex numbers',
  summary: 'z = a + bi is a 2D vector; multiplying turns it',
  /**
   * The link parameters (README, "Links"): z1 and z2 as re,im (z1 as shown, after its turns);
   * `turns`, how often "Multiply z1 by i" was pressed since z1 was last set (the readout's i^n);
   * the point the arrow keys move; whether each result is drawn.
   */
  params: {
    z1: numbers(2, DEFAULTS.z1, ANY_FINITE),
    z2: numbers(2, DEFAULTS.z2, ANY_FINITE),
    turns: number(0, { min: 0, max: MAX_TURNS, integer: true }),
    selected: choice(['z1', 'z2'], 'z1'),
    ...Object.fromEntries(RESULTS.map(({ name }) => [name, flag(true)])),
  },
  mount(root, { core, settings }) {
    const { fmt, formatAngle, formatComplex, toUnit } = createFormat(settings);
    const ui = sceneLayout(root, {
      title: 'Complex numbers',
      intro:
        'A complex number z = a + bi is the 2D vector (a, b). Adding is adding vectors; multiplying adds the angles and multiplies the lengths, so a unit complex number rotates. Drag z1 and z2, or type their parts.',
      canvasLabel:
        'The complex plane: real axis Re to the right, imaginary axis Im up, the unit circle, and arrows from the origin to z1 and z2 and to their sum, difference, product, quotient and the conjugate of z1, each labelled. Drag a point to move it; with the picture focused, the arrow keys move the selected point (Shift: ten times further), 1 and 2 select z1 or z2, and i multiplies z1 by i.',
    });
    ui.canvas.classList.add('complex-canvas');
    const { scene, fit } = attachScene(ui, core.ComplexPlaneScene, settings);
    const showMessage = (text) => setText(ui.message, text);

    // Typed parts of z1 and z2: a bad value keeps the last good point (the core refuses it).
    const fields = {};
    const fieldFor = (point, part) =>
      numberField({
        label: `${part === 're' ? 'Re' : 'Im'} z${point}`,
        name: `z${point}-${part}`,
        value: 0,
        onValue: (v) => {
          const r = scene.readouts();
          const [re, im] = point === 1 ? r.z1 : r.z2;
          const next = part === 're' ? [v, im] : [re, v];
          if (point === 1) scene.setZ1(next[0], next[1]);
          else scene.setZ2(next[0], next[1]);
          showMessage('');
          refresh();
        },
      });
    for (const point of [1, 2]) for (const part of ['re', 'im']) fields[`z${point}-${part}`] = fieldFor(point, part);

    // Which point the arrow keys move.
    const radios = [1, 2].map((point) =>
      el('input', {
        type: 'radio',
        name: 'complex-selected',
        value: String(point),
        'data-field': `select-z${point}`,
        onchange: () => {
          scene.select(point);
          refresh();
        },
      }),
    );
    const selectGroup = el(
      'fieldset',
      { class: 'complex-choice' },
      el('legend', {}, 'Arrow keys on the picture move'),
      radios.map((radio, i) => el('label', { class: `complex-option complex-z${i + 1}` }, radio, el('span', { class: 'complex-swatch', 'aria-hidden': 'true' }), ` z${i + 1}`)),
    );

    // Show or hide each result.
    const boxes = RESULTS.map(({ name }) =>
      el('input', {
        type: 'checkbox',
        'data-field': `show-${name}`,
        onchange: (e) => {
          scene.setShown(name, e.target.checked);
          refresh();
        },
      }),
    );
    const showGroup = el(
      'fieldset',
      { class: 'complex-choice complex-show' },
      el('legend', {}, 'Show on the plane'),
      RESULTS.map(({ name, label, note }, i) =>
        el('label', { class: `complex-option complex-${name}` }, boxes[i], el('span', { class: 'complex-swatch', 'aria-hidden': 'true' }), ` ${label}`, note ? el('span', { class: 'complex-note' }, ` (${note})`) : null),
      ),
    );

    const timesI = button(
      'Multiply z1 by i',
      () => {
        try {
          scene.multiplyZ1ByI();
          showMessage('');
        } catch (err) {
          showMessage(errorText(err));
        }
        refresh();
      },
      { class: 'primary', 'data-action': 'times-i' },
    );
    ui.controls.append(
      el('div', { class: 'field-row complex-fields' }, Object.values(fields).map((f) => f.element)),
      selectGroup,
      showGroup,
      el('div', { class: 'buttons' }, timesI),
    );

    ui.presets.append(
      ...PRESETS.map(([label, name]) =>
        button(
          label,
          () => {
            try {
              scene.preset(name);
              showMessage('');
            } catch (err) {
              showMessage(errorText(err));
            }
            refresh();
          },
          { 'data-preset': name },
        ),
      ),
    );

    const formulaOps = el('div', { class: 'complex-formula' });
    const formulaPolar = el('div', { class: 'complex-formula' });
    ui.formula.append(formulaOps, formulaPolar);

    const rows = [
      'z1',
      'polar z1',
      'z2',
      'polar z2',
      'z1 + z2',
      'z1 - z2',
      'z1 z2',
      'polar z1 z2',
      'lengths multiply',
      'angles add',
      'z1 / z2',
      'z1*',
      'z1 z1*',
      'i²',
      'times i',
      'arrow keys move',
    ];
    const out = Object.fromEntries(rows.map((name) => [name, readoutRow(ui.readout, name)]));
    // The numbers go under the picture, where they are seen together with it.
    ui.canvasBox.after(ui.readout.closest('.readout-box'));

    const angle = (radians) => formatAngle(radians);
    const texAngle = (radians) => (settings.get().angleUnit === 'deg' ? `${texShort(toUnit(radians), 2)}^\\circ` : texShort(radians));
    const polar = (name, [r, theta]) => (r > 0 ? `${name.r} = ${fmt(r)}, ${name.t} = ${angle(theta)}` : `${name.r} = 0, ${name.t} undefined (the zero vector has no direction)`);

    function refreshReadouts(r) {
      const c = ([re, im]) => formatComplex(re, im);
      setText(out.z1, c(r.z1));
      setText(out.z2, c(r.z2));
      setText(out['polar z1'], polar({ r: 'r1', t: 'θ1' }, r.polar1));
      setText(out['polar z2'], polar({ r: 'r2', t: 'θ2' }, r.polar2));
      setText(out['z1 + z2'], c(r.sum));
      setText(out['z1 - z2'], c(r.difference));
      setText(out['z1 z2'], c(r.product));
      setText(out['polar z1 z2'], polar({ r: 'r', t: 'θ' }, r.polarProduct));
      setText(out['lengths multiply'], `r1 r2 = ${fmt(r.polar1[0])} × ${fmt(r.polar2[0])} = ${fmt(r.r1r2)} = |z1 z2| = ${fmt(r.polarProduct[0])}`);
      if (r.polar1[0] > 0 && r.polar2[0] > 0) {
        const arg = r.polarProduct[1];
        const wrap = Math.abs(r.thetaSum - arg) > 1e-9 ? ` (= θ1 + θ2 ${r.thetaSum > arg ? '−' : '+'} 2π, the same direction)` : '';
        setText(out['angles add'], `θ1 + θ2 = ${angle(r.polar1[1])} + ${angle(r.polar2[1])} = ${angle(r.thetaSum)}; arg(z1 z2) = ${angle(arg)}${wrap}`);
      } else {
        setText(out['angles add'], 'undefined: z1 or z2 is 0, which has no angle (the product is 0)');
      }
      setText(out['z1 / z2'], r.quotient ? c(r.quotient) : `undefined: ${r.quotientError}`);
      setText(out['z1*'], `${c(r.conjugate)} (z1 mirrored in the real axis)`);
      setText(out['z1 z1*'], `(${c(r.z1)})(${c(r.conjugate)}) = ${c(r.z1z1Conjugate)} = |z1|² = ${fmt(r.abs1Squared)}, a real number`);
      setText(out['i²'], `i² = (0, 1)(0, 1) = ${formatPair(r.iSquared, fmt)} = ${fmt(r.iSquared[0])}`);
      if (r.turns > 0) {
        const n = superscript(r.turns);
        setText(out['times i'], `z1 = (${c(r.before)}) × i${n}, and i${n} = ${c(r.iPower)}: turned by ${angle(r.turnAngle)}, length unchanged`);
      } else {
        setText(out['times i'], 'press “Multiply z1 by i”: each press turns z1 by a quarter turn');
      }
      setText(out['arrow keys move'], `z${r.selected}`);
    }

    function refreshFormula(r) {
      const [a, b] = r.z1;
      const [cc, d] = r.z2;
      const [ac, bd, ad, bc, denominator, realTop, imagTop] = r.terms;
      const quotient = r.quotient
        ? `= \\frac{${texShort(realTop)}}{${texShort(denominator)}} + \\frac{${texShort(imagTop)}}{${texShort(denominator)}}i \\\\ &\\quad = ${texComplex(...r.quotient)}`
        : `= \\frac{${texShort(realTop)}}{0} + \\frac{${texShort(imagTop)}}{0}i:\\ \\text{undefined, } c^2 + d^2 = 0`;
      renderFormula(
        formulaOps,
        [
          '\\begin{aligned}',
          `&z_1 = a + bi = ${texComplex(a, b)}, \\quad z_2 = c + di = ${texComplex(cc, d)} \\\\[6pt]`,
          '&(a + bi) + (c + di) = (a + c) + (b + d)i \\\\',
          `&\\quad = (${texShort(a)} + ${texTerm(cc)}) + (${texShort(b)} + ${texTerm(d)})i = ${texComplex(...r.sum)} \\\\[6pt]`,
          '&(a + bi) - (c + di) = (a - c) + (b - d)i \\\\',
          `&\\quad = (${texShort(a)} - ${texTerm(cc)}) + (${texShort(b)} - ${texTerm(d)})i = ${texComplex(...r.difference)} \\\\[6pt]`,
          '&(a + bi) * (c + di) = (ac - bd) + (ad + bc)i \\\\',
          `&\\quad = (${texShort(ac)} - ${texTerm(bd)}) + (${texShort(ad)} + ${texTerm(bc)})i \\\\ &\\quad = ${texComplex(...r.product)} \\\\[6pt]`,
          '&(a + bi) \\div (c + di) = \\frac{ac + bd}{c^2 + d^2} + \\frac{bc - ad}{c^2 + d^2}i \\\\',
          `&\\quad ${quotient}`,
          '\\end{aligned}',
        ].join('\n'),
      );
      const [r1, t1] = r.polar1;
      const [r2, t2] = r.polar2;
      const sum = `${texAngle(t1)} ${t2 < 0 && texShort(t2) !== '0' ? '-' : '+'} ${texAngle(Math.abs(t2))}`;
      const theta = texAngle(r.thetaSum);
      renderFormula(
        formulaPolar,
        [
          '\\begin{aligned}',
          '&z_1 z_2 = r_1 r_2 [\\cos(\\theta_1 + \\theta_2) + i\\sin(\\theta_1 + \\theta_2)] \\\\',
          `&\\quad r_1 r_2 = ${texShort(r1)} \\cdot ${texShort(r2)} = ${texShort(r.r1r2)} \\\\`,
          `&\\quad \\theta_1 + \\theta_2 = ${sum} = ${theta} \\\\`,
          `&\\quad z_1 z_2 = ${texShort(r.r1r2)}\\,[\\cos(${theta}) + i\\sin(${theta})] \\\\ &\\quad = ${texComplex(...r.product)}`,
          '\\end{aligned}',
        ].join('\n'),
      );
    }

    function refreshControls(r) {
      const values = { 'z1-re': r.z1[0], 'z1-im': r.z1[1], 'z2-re': r.z2[0], 'z2-im': r.z2[1] };
      for (const [name, field] of Object.entries(fields)) {
        // Never rewrite the field being typed in ("1." would become "1").
        if (!isFocused(field.input)) field.set(values[name], 6);
      }
      radios.forEach((radio, i) => {
        radio.checked = r.selected === i + 1;
      });
      RESULTS.forEach(({ name }, i) => {
        boxes[i].checked = r.shown[name];
      });
    }

    function refresh() {
      scene.draw();
      const r = scene.readouts();
      refreshReadouts(r);
      refreshFormula(r);
      refreshControls(r);
    }

    // Drawing the picture at once, the numbers once per animation frame while dragging.
    let pending = 0;
    const scheduleRefresh = () => {
      if (!pending) {
        pending = requestAnimationFrame(() => {
          pending = 0;
          refresh();
        });
      }
    };
    const local = (e) => {
      const rect = ui.canvas.getBoundingClientRect();
      return [e.clientX - rect.left, e.clientY - rect.top];
    };
    let dragging = 0;
    const stopDrag = onDrag(
      ui.canvas,
      (dx, dy, e) => {
        if (!dragging) return;
        const [x, y] = local(e);
        try {
          scene.dragTo(dragging, x, y);
          scene.draw();
          scheduleRefresh();
        } catch (err) {
          showMessage(errorText(err));
        }
      },
      {
        onStart: (e) => {
          const [x, y] = local(e);
          dragging = scene.pick(x, y);
          if (dragging) {
            scene.select(dragging);
            refresh();
          }
        },
        onEnd: () => {
          if (!dragging) return;
          dragging = 0;
          scene.fitView();
          refresh();
        },
      },
    );
    const hover = (e) => {
      if (dragging) return;
      const [x, y] = local(e);
      ui.canvas.classList.toggle('complex-over-point', scene.pick(x, y) !== 0);
    };
    ui.canvas.addEventListener('pointermove', hover);
    const keydown = (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      const k = KEYS[e.key];
      try {
        if (k) {
          e.preventDefault();
          const n = e.shiftKey ? 10 : 1;
          scene.nudge(k[0] * n, k[1] * n);
        } else if (e.key === '1' || e.key === '2') {
          scene.select(Number(e.key));
        } else if (e.key === 'i' || e.key === 'I') {
          scene.multiplyZ1ByI();
        } else {
          return;
        }
        showMessage('');
      } catch (err) {
        showMessage(errorText(err));
      }
      refresh();
    };
    ui.canvas.addEventListener('keydown', keydown);

    const unsubscribe = settings.subscribe(() => {
      scene.setEmphasis(emphasis(settings.get()));
      refresh();
    });
    refresh();

    return {
      /** One draw of the current state, for measuring the frame time (allocates nothing kept). */
      frame: () => scene.draw(),
      /** The state for a link (see `params`): the numbers exactly as the core holds them. */
      getState() {
        const r = scene.readouts();
        return {
          z1: Array.from(r.z1),
          z2: Array.from(r.z2),
          turns: r.turns,
          selected: `z${r.selected}`,
          ...Object.fromEntries(RESULTS.map(({ name }) => [name, Boolean(r.shown[name])])),
        };
      },
      /** Shows a state read from a link; returns messages for the parts the core refused. */
      setState(state) {
        const { messages, attempt } = refusals();
        if (pending) cancelAnimationFrame(pending);
        pending = 0;
        dragging = 0;
        scene.reset(); // the defaults, so that the same state always gives the same result
        for (const { name } of RESULTS) scene.setShown(name, state[name]);
        // z1 before its turns, then the turns replayed (each one exact: a swap and a sign).
        const before = turnBack(state.z1, state.turns);
        let z1Good = true;
        attempt(
          'z1',
          () => scene.setZ1(before[0], before[1]),
          () => {
            z1Good = false;
            scene.setZ1(DEFAULTS.z1[0], DEFAULTS.z1[1]);
          },
        );
        attempt('z2', () => scene.setZ2(state.z2[0], state.z2[1]), () => scene.setZ2(DEFAULTS.z2[0], DEFAULTS.z2[1]));
        if (z1Good) {
          attempt(
            'turns',
            () => {
              for (let k = 0; k < state.turns; k += 1) scene.multiplyZ1ByI();
            },
            () => scene.setZ1(before[0], before[1]),
          );
        }
        scene.select(state.selected === 'z2' ? 2 : 1);
        for (const field of Object.values(fields)) field.error('');
        showMessage('');
        refresh();
        return messages;
      },
      unmount() {
        if (pending) cancelAnimationFrame(pending);
        stopDrag();
        ui.canvas.removeEventListener('pointermove', hover);
        ui.canvas.removeEventListener('keydown', keydown);
        unsubscribe();
        fit.destroy();
        scene.free();
      },
    };
  },
};
