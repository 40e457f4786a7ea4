// Scene 8, the calculator: type expressions (several lines, with variables) and see the result in
// both component orders, as axis-angle for a unit quaternion, and the working shown: products
// by the distributive law and formula (5.10) with the matrix form, complex products and
// quotients, inverses as q*/|q|^2. The scene's p and q (the canvas shows them and their products
// as the algebra scene's bar chart) are known by name. Every number comes from the WASM core
// (`evaluate`); bad input is underlined where it is wrong and the last good result stays.
import { el, errorText, setText } from '../lib/dom.js';
import { button } from '../lib/fields.js';
import { attachScene } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { createFormat } from '../lib/format.js';
import { renderFormula, texMatrix, texNumber, texSigned } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';
import { choice, text } from '../lib/state.js';

const START = 'p q\n(1 + 2i)/(3 + 4i)\ninv(1 + 2i + 3j + 4k)\n(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)';

const PRESETS = [
  ['worked-example', 'Product (5.10)', '(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)'],
  ['scene-pq', 'p q and q p', 'a = p q\nb = q p\na - b'],
  ['complex', 'Complex quotient', '(1 + 2i)/(3 + 4i)'],
  ['inverse', 'Inverse', 'inv(1 + 2i + 3j + 4k)'],
  ['rotation', 'Rotate a point', 'r = rot(0, 0, 1, rad(90))\nrotate(r, 1, 0, 0)'],
  ['slerp', 'Halfway slerp', 'slerp(1, rot(0, 0, 1, pi/2), 0.5)'],
  ['euler', 'e^(iπ)', 'exp(i pi)'],
  ['bad-input', 'Bad input', '1 + * 2'],
];

const DEFAULT_PQ = { p: '1 + i + 2j', q: '2 + j + k' };

const DIGIT_CHOICES = ['0', '1', '2', '3', '4', '5', '6', '8', '10', '12'];

export default {
  id: 'calculator',
  title: 'Calculator',
  summary: 'typed expressions with the working shown',
  /** The link parameters (README, "Links"): the typed text, p, q and the decimals shown. */
  params: {
    source: text(START, { maxLength: 2000, multiline: true }),
    p: text(DEFAULT_PQ.p),
    q: text(DEFAULT_PQ.q),
    decimals: choice(DIGIT_CHOICES, '4'),
  },
  mount(root, { core, settings }) {
    const { fmt, formatAngle } = createFormat(settings);
    const ui = sceneLayout(root, {
      title: 'Quaternion calculator',
      intro:
        'Type expressions with i, j, k: one per line, and name = expression lines that later lines use. p / q means p q⁻¹ (the inverse on the right). The working shows each product, quotient and inverse with the lecture’s formulas.',
      canvasLabel: 'Bar chart of the components w (grey), x (red), y (green) and z (blue) of the scene’s p and q and of pq and qp, which the calculator knows as p and q.',
    });
    const { scene, fit } = attachScene(ui, core.AlgebraScene, settings);
    scene.setComponentOrder(settings.get().order);

    // ---- state: the source text lives in this one variable ----
    let source = START;
    let digits = 4;
    let lastGood = null; // the last successful result of `evaluate`
    const vars = { p: [1, 1, 2, 0], q: [2, 0, 1, 1] };

    // ---- controls: the source, p and q, the precision ----
    const input = el('textarea', {
      id: 'calc-source',
      class: 'calc-source',
      rows: 6,
      spellcheck: 'false',
      autocomplete: 'off',
      autocapitalize: 'off',
      'aria-describedby': 'calc-source-message',
      dataset: { field: 'calc-source' },
    });
    input.value = source;
    input.addEventListener('input', () => setSource(input.value));

    const echo = el('pre', { class: 'calc-echo', role: 'group', 'aria-label': 'Where the input is wrong', dataset: { readout: 'error echo' } });
    const sourceMessage = el('p', { id: 'calc-source-message', class: 'calc-message', role: 'status', dataset: { readout: 'calc message' } });

    const pqFields = {};
    const goodText = { ...DEFAULT_PQ }; // the last p and q texts that evaluated
    function pqField(name) {
      const id = `calc-${name}`;
      const field = el('input', { id, type: 'text', class: 'calc-pq-input', value: DEFAULT_PQ[name], spellcheck: 'false', autocomplete: 'off', 'aria-describedby': `${id}-message`, dataset: { field: id } });
      const message = el('span', { id: `${id}-message`, class: 'field-message', role: 'status' });
      field.addEventListener('input', () => setVariable(name, field.value, message, field));
      pqFields[name] = field;
      return el('div', { class: 'field calc-pq' }, el('label', { for: id }, `${name} =`), field, message);
    }

    const digitsPicker = el(
      'select',
      { id: 'calc-digits', dataset: { field: 'calc-digits' } },
      DIGIT_CHOICES.map((d) => el('option', { value: d }, d)),
    );
    digitsPicker.value = String(digits);
    digitsPicker.addEventListener('change', () => {
      digits = Number(digitsPicker.value);
      run();
    });

    ui.controls.append(
      el('label', { for: 'calc-source', class: 'calc-label' }, 'Expressions (one per line; # starts a comment)'),
      input,
      echo,
      sourceMessage,
      el('div', { class: 'calc-pqs' }, pqField('p'), pqField('q')),
      el('div', { class: 'field calc-digits' }, el('label', { for: 'calc-digits' }, 'Decimals shown'), digitsPicker),
    );
    ui.presets.append(
      ...PRESETS.map(([name, label, text]) =>
        button(
          label,
          () => {
            input.value = text;
            setSource(text);
          },
          { dataset: { preset: name } },
        ),
      ),
    );

    // ---- the result and the working, under the picture ----
    const out = {};
    for (const name of ['result', 'kind', '(w, x, y, z)', '(x, y, z, w)', 'axis-angle', 'p', 'q']) out[name] = readoutRow(ui.readout, name);
    const linesList = el('ol', { class: 'calc-lines', dataset: { readout: 'lines' } });
    const stepsBox = el('div', { class: 'calc-steps', dataset: { readout: 'steps' } });
    const stepsNote = el('p', { class: 'calc-note' });
    const resultPanel = el('section', { class: 'calc-panel', 'aria-label': 'Every line' }, el('h3', {}, 'Every line'), linesList);
    const stepsPanel = el('section', { class: 'calc-panel calc-wide', 'aria-label': 'Working shown' }, el('h3', {}, 'Working shown'), stepsBox, stepsNote);
    // Under the whole scene, full width: the working needs the room.
    const panels = el('div', { class: 'calc-panels' }, stepsPanel, resultPanel);
    root.append(panels);

    /** The text with the range [start, end) underlined (plain text nodes only). */
    function showRange(text, start, end) {
      const a = Math.max(0, Math.min(start, text.length));
      const b = Math.max(a, Math.min(end, text.length));
      const marked = b > a ? text.slice(a, b) : ' ';
      echo.replaceChildren(text.slice(0, a), el('span', { class: `calc-error-range${b > a ? '' : ' calc-error-empty'}`, dataset: { readout: 'error range' } }, marked), text.slice(b));
      echo.hidden = false;
    }

    function setVariable(name, text, message, field) {
      try {
        const r = core.evaluate(text, undefined, 4);
        if (r.kind === 'vector') throw new Error(`${name} must be a number, a complex number or a quaternion, not a vector`);
        const q = [0, 0, 0, 0];
        r.value.forEach((v, i) => (q[i] = v));
        const refused = scene.setState({ [name]: q }); // AlgebraScene's state: p and q
        if (refused.length) throw new Error(refused[0].message);
        vars[name] = q;
        goodText[name] = text;
        message.textContent = '';
        field.removeAttribute('aria-invalid');
        run();
      } catch (err) {
        message.textContent = `${name}: ${errorText(err)}`;
        field.setAttribute('aria-invalid', 'true');
      }
    }

    /** Sets the source (from the text box, a preset, or later the address) and evaluates it. */
    function setSource(text) {
      source = text;
      run();
    }

    const tuple = (values) => `(${values.map((v) => fmt(v, digits)).join(', ')})`;

    function showResult(r) {
      const [w, x, y, z] = r.kind === 'quaternion' ? r.value : r.kind === 'complex' ? [r.value[0], r.value[1], 0, 0] : r.kind === 'real' ? [r.value[0], 0, 0, 0] : [0, ...r.value];
      setText(out.kind, r.kind);
      setText(out.result, valueText(r.kind, r.value));
      if (r.kind === 'vector') {
        setText(out['(w, x, y, z)'], `pure quaternion ${tuple([0, x, y, z])}`);
        setText(out['(x, y, z, w)'], `pure quaternion ${tuple([x, y, z, 0])}`);
      } else {
        setText(out['(w, x, y, z)'], tuple([w, x, y, z]));
        setText(out['(x, y, z, w)'], tuple([x, y, z, w]));
      }
      renderFormula(ui.formula, resultTex(r, [w, x, y, z]));
      const norm = Math.hypot(w, x, y, z);
      if (r.kind !== 'vector' && Math.abs(norm - 1) <= 1e-9) {
        const q = new core.Quaternion(w, x, y, z);
        try {
          const [ax, ay, az, angle] = q.toAxisAngle();
          setText(out['axis-angle'], angle === 0 ? 'the identity: no rotation (angle 0)' : `axis ${tuple([ax, ay, az])}, angle ${formatAngle(angle, 'rad')} = ${formatAngle(angle, 'deg')}`);
        } finally {
          q.free();
        }
      } else {
        setText(out['axis-angle'], r.kind === 'vector' ? 'a vector, not a rotation' : `not a unit quaternion (|q| = ${fmt(norm, digits)}): no rotation`);
      }

      linesList.replaceChildren(
        ...r.lines.map((l) =>
          el('li', { dataset: { line: l.line } }, el('span', { class: 'calc-line-no' }, `line ${l.line}`), ' ', l.name ? `${l.name} = ` : '', el('span', { class: 'calc-line-value' }, valueText(l.kind, l.value)), el('span', { class: 'calc-line-kind' }, ` (${l.kind})`)),
        ),
      );
      stepsBox.replaceChildren(...r.steps.map(stepElement));
      setText(stepsNote, r.steps.length === 0 ? 'No product, quotient or inverse to work out here.' : r.stepsOmitted > 0 ? `${r.stepsOmitted} more not shown.` : '');
    }

    /** The result as a formula at the top of the panel. */
    function resultTex(r, [w, x, y, z]) {
      const d = digits;
      const last = r.lines[r.lines.length - 1];
      const lhs = last?.name ? `${last.name} = ` : '';
      if (r.kind === 'real') return `${lhs}${texNumber(w, d)}`;
      if (r.kind === 'complex') return `${lhs}${texNumber(w, d)} ${texSigned(x, d)}\\,i`;
      if (r.kind === 'vector') return `${lhs}(${[x, y, z].map((v) => texNumber(v, d)).join(",\\ ")})`;
      return `${lhs}${texNumber(w, d)} ${texSigned(x, d)}\\,i ${texSigned(y, d)}\\,j ${texSigned(z, d)}\\,k`;
    }

    const signed = (v, unit) => `${v < 0 && fmt(v, digits) !== fmt(0, digits) ? ' − ' : ' + '}${fmt(Math.abs(v), digits)}${unit}`;
    /** A value as text with the chosen decimals: "1.0000 − 2.0000i", "(1.0000, 2.0000, 3.0000)". */
    function valueText(kind, value) {
      if (kind === 'real') return fmt(value[0], digits);
      if (kind === 'vector') return tuple(value);
      if (kind === 'complex') return `${fmt(value[0], digits)}${signed(value[1], 'i')}`;
      const [w, x, y, z] = value;
      return `${fmt(w, digits)}${signed(x, 'i')}${signed(y, 'j')}${signed(z, 'k')}`;
    }

    function stepElement(step) {
      const lines = el('ul', { class: 'calc-step-lines' }, step.lines.map((line) => el('li', {}, line)));
      const box = el('section', { class: 'calc-step' }, el('h4', {}, step.title), lines);
      if (step.matrix) {
        const { left, right, result } = step.matrix;
        const rows = [0, 1, 2, 3].map((r) => left.slice(4 * r, 4 * r + 4));
        const d = Math.min(digits, 4);
        const formula = el('div', { class: 'calc-matrix', role: 'group', 'aria-label': 'The product as the matrix P of the left factor times the right factor' });
        renderFormula(formula, `\\underset{P}{${texMatrix(rows, d)}}\\underset{q}{${texMatrix(right.map((v) => [v]), d)}} = \\underset{pq}{${texMatrix(result.map((v) => [v]), d)}}`);
        box.append(formula);
      }
      return box;
    }

    function run() {
      try {
        const r = core.evaluate(source, vars, digits);
        lastGood = r;
        echo.hidden = true;
        echo.replaceChildren();
        setText(sourceMessage, '');
        input.removeAttribute('aria-invalid');
        for (const e of [panels, ui.formula, ui.readout]) e.classList.remove('calc-stale');
        showResult(r);
      } catch (err) {
        const start = Number.isInteger(err?.start) ? err.start : 0;
        const end = Number.isInteger(err?.end) ? err.end : start;
        setText(sourceMessage, errorText(err));
        input.setAttribute('aria-invalid', 'true');
        showRange(source, start, end);
        // The last good result stays, marked as not matching the text any more.
        if (lastGood) {
          for (const e of [panels, ui.formula, ui.readout]) e.classList.add('calc-stale');
          setText(stepsNote, 'The working above is for the last input that worked.');
        }
      }
      setText(out.p, tuple(vars.p));
      setText(out.q, tuple(vars.q));
      scene.draw();
    }

    const unsubscribe = settings.subscribe((s) => {
      scene.setEmphasis(emphasis(settings.get()));
      scene.setComponentOrder(s.order);
      run();
    });
    run();

    return {
      /** One draw of the chart, for measuring the frame time (the scene has no animation). */
      frame: () => scene.frame(0),
      /** The state for a link (see `params`): the text as typed, p and q as last accepted. */
      getState: () => ({ source, p: goodText.p, q: goodText.q, decimals: digitsPicker.value }),
      /** Shows a state read from a link; returns messages for p or q the core refused. */
      setState(state) {
        const messages = [];
        digitsPicker.value = state.decimals;
        digits = Number(state.decimals);
        for (const name of ['p', 'q']) {
          const field = pqFields[name];
          const message = field.parentElement.querySelector('.field-message');
          field.value = state[name];
          setVariable(name, state[name], message, field);
          if (field.getAttribute('aria-invalid') === 'true') {
            messages.push(`${message.textContent}; the default is used`);
            field.value = DEFAULT_PQ[name];
            setVariable(name, DEFAULT_PQ[name], message, field);
          }
        }
        input.value = state.source;
        setSource(state.source);
        return messages;
      },
      unmount() {
        unsubscribe();
        fit.destroy();
        scene.free();
      },
    };
  },
};
