// The calculator: expressions (several lines, with variables) evaluated by the core, the result in
// both component orders and as axis-angle, and the working shown (products by (5.10) with the
// matrix form, complex products and quotients, inverses as q*/|q|^2). The source, p, q and the
// decimals are the core's state (CalculatorScene); bad input is underlined and the last good
// result stays, marked as stale.
import { coreOf } from '../lib/scene-modules.js';
import { defineScene, param } from '../lib/scene-kit.js';
import { el, errorText, setText, isFocused } from '../lib/dom.js';
import { readoutRow } from '../lib/layout.js';
import { renderFormula } from '../lib/formula.js';
import { PRESETS, DECIMALS, ROWS } from './calculator.parts.js';

/** This scene's WebAssembly module (started by the shell before it mounts the scene). */
const core = coreOf('calculator');

/** A value as [w, x, y, z] (a vector as the pure quaternion). */
const asQuaternion = ({ kind, value: v }) => (kind === 'quaternion' ? v : kind === 'complex' ? [v[0], v[1], 0, 0] : kind === 'real' ? [v[0], 0, 0, 0] : [0, ...v]);

/** A value as text: "1.0000 − 2.0000i", "(1.0000, 2.0000, 3.0000)". */
function valueText(f, d, { kind, value }) {
  if (kind === 'real') return f.number(value[0], d);
  if (kind === 'vector') return f.vector(value, d);
  const units = ['', 'i', 'j', 'k'];
  return value.map((v, i) => (i === 0 ? f.number(v, d) : ` ${f.signed(v, d)}${units[i]}`)).join('');
}

/** The result as the formula at the top of the panel. */
function resultTex(f, d, r) {
  const last = r.lines[r.lines.length - 1];
  const lhs = last?.name ? `${last.name} = ` : '';
  if (r.kind === 'vector') return `${lhs}${f.tex.vector(r.value, d)}`;
  const units = ['', '\\,i', '\\,j', '\\,k'];
  return lhs + r.value.map((v, i) => (i === 0 ? f.tex.number(v, d) : ` ${f.tex.signed(v, d)}${units[i]}`)).join('');
}

function axisAngleText(f, d, r, q) {
  const norm = Math.hypot(q[0], q[1], q[2], q[3]);
  if (r.kind === 'vector') return 'a vector, not a rotation';
  if (Math.abs(norm - 1) > 1e-9) return `not a unit quaternion (|q| = ${f.number(norm, d)}): no rotation`;
  const quaternion = new core.Quaternion(q[0], q[1], q[2], q[3]);
  try {
    const [ax, ay, az, angle] = quaternion.toAxisAngle();
    if (angle === 0) return 'the identity: no rotation (angle 0)';
    return `axis ${f.vector([ax, ay, az], d)}, angle ${f.with({ angleUnit: 'rad' }).angle(angle)} = ${f.with({ angleUnit: 'deg' }).angle(angle)}`;
  } finally {
    quaternion.free();
  }
}

function stepElement(f, d, step) {
  const box = el('section', { class: 'calc-step' }, el('h4', {}, step.title), el('ul', { class: 'calc-step-lines' }, step.lines.map((line) => el('li', {}, line))));
  if (step.matrix) {
    const { left, right, result } = step.matrix;
    const m = Math.min(d, 4);
    const rows = [0, 1, 2, 3].map((r) => left.slice(4 * r, 4 * r + 4));
    const formula = el('div', { class: 'calc-matrix', role: 'group', 'aria-label': 'The product as the matrix P of the left factor times the right factor' });
    // P, q and pq in the lecture's order (w, x, y, z), whatever the setting: the rows say so.
    const names = '{\\scriptstyle\\begin{matrix} w \\\\ x \\\\ y \\\\ z \\end{matrix}}';
    renderFormula(formula, `${names}\\underset{P}{${f.tex.matrix(rows, m)}}\\underset{q}{${f.tex.matrix(right.map((v) => [v]), m)}} = \\underset{pq}{${f.tex.matrix(result.map((v) => [v]), m)}}\\quad {\\scriptstyle (w,\\ x,\\ y,\\ z)}`);
    box.append(formula);
  }
  return box;
}

/** The source box, p and q, the decimals, and the panels with the result and the working. */
function setup(kit) {
  const { ui, f, scene, apply, showMessage } = kit;
  const source = el('textarea', { id: 'calc-source', class: 'calc-source', rows: 6, spellcheck: 'false', autocomplete: 'off', autocapitalize: 'off', 'aria-describedby': 'calc-source-message', dataset: { field: 'calc-source' } });
  source.addEventListener('input', () => {
    showMessage(apply({ source: source.value }).map((r) => r.message).join('; '));
    kit.refresh();
  });
  const echo = el('pre', { class: 'calc-echo', role: 'group', 'aria-label': 'Where the input is wrong', hidden: true, dataset: { readout: 'error echo' } });
  const sourceMessage = el('p', { id: 'calc-source-message', class: 'calc-message', role: 'status', dataset: { readout: 'calc message' } });
  const factors = Object.fromEntries(
    ['p', 'q'].map((name) => {
      const id = `calc-${name}`;
      const input = el('input', { id, type: 'text', class: 'calc-pq-input', spellcheck: 'false', autocomplete: 'off', 'aria-describedby': `${id}-message`, dataset: { field: id } });
      const message = el('span', { id: `${id}-message`, class: 'field-message', role: 'status' });
      input.addEventListener('input', () => {
        const refused = apply({ [name]: input.value });
        message.textContent = refused.map((r) => `${name}: ${r.message}`).join('; ');
        if (refused.length) input.setAttribute('aria-invalid', 'true');
        else input.removeAttribute('aria-invalid');
        kit.refresh();
      });
      return [name, { input, message, element: el('div', { class: 'field calc-pq' }, el('label', { for: id }, `${name} =`), input, message) }];
    }),
  );
  const digits = el('select', { id: 'calc-digits', dataset: { field: 'calc-digits' } }, DECIMALS.map((d) => el('option', { value: d }, d)));
  digits.addEventListener('change', () => {
    apply({ decimals: digits.value });
    kit.refresh();
  });
  ui.controls.append(
    el('label', { for: 'calc-source', class: 'calc-label' }, 'Expressions (one per line; # starts a comment)'),
    source,
    echo,
    sourceMessage,
    el('div', { class: 'calc-pqs' }, factors.p.element, factors.q.element),
    el('div', { class: 'field calc-digits' }, el('label', { for: 'calc-digits' }, 'Decimals shown'), digits),
  );
  const out = Object.fromEntries(ROWS.map((name) => [name, readoutRow(ui.readout, name)]));
  const linesList = el('ol', { class: 'calc-lines', dataset: { readout: 'lines' } });
  const stepsBox = el('div', { class: 'calc-steps', dataset: { readout: 'steps' } });
  const stepsNote = el('p', { class: 'calc-note' });
  const panels = el(
    'div',
    { class: 'calc-panels' },
    el('section', { class: 'calc-panel calc-wide', 'aria-label': 'Working shown' }, el('h3', {}, 'Working shown'), stepsBox, stepsNote),
    el('section', { class: 'calc-panel', 'aria-label': 'Every line' }, el('h3', {}, 'Every line'), linesList),
  );
  ui.canvas.closest('.scene-body').after(panels);
  let shown = null; // the evaluation on screen: { text, result } (the last good one stays)

  function showResult(r, d) {
    const q = asQuaternion(r);
    setText(out.kind, r.kind);
    setText(out.result, valueText(f, d, r));
    const pure = r.kind === 'vector' ? 'pure quaternion ' : '';
    setText(out['(w, x, y, z)'], pure + f.vector(q, d));
    setText(out['(x, y, z, w)'], pure + f.vector([q[1], q[2], q[3], q[0]], d));
    renderFormula(ui.formula, resultTex(f, d, r));
    setText(out['axis-angle'], axisAngleText(f, d, r, q));
    linesList.replaceChildren(
      ...r.lines.map((l) =>
        el('li', { dataset: { line: l.line } }, el('span', { class: 'calc-line-no' }, `line ${l.line}`), ' ', l.name ? `${l.name} = ` : '', el('span', { class: 'calc-line-value' }, valueText(f, d, l)), el('span', { class: 'calc-line-kind' }, ` (${l.kind})`)),
      ),
    );
    stepsBox.replaceChildren(...r.steps.map((s) => stepElement(f, d, s)));
    setText(stepsNote, r.steps.length === 0 ? 'No product, quotient or inverse to work out here.' : r.stepsOmitted > 0 ? `${r.stepsOmitted} more not shown.` : '');
  }

  return {
    show(state, readouts) {
      const d = readouts.digits;
      if (source.value !== state.source) source.value = state.source;
      for (const name of ['p', 'q']) if (!isFocused(factors[name].input)) factors[name].input.value = state[name];
      digits.value = state.decimals;
      // p and q come as [w, x, y, z]: listed in the chosen order, which they name if not the lecture's.
      setText(out.p, f.labeledQuaternion(readouts.p, d));
      setText(out.q, f.labeledQuaternion(readouts.q, d));
      const key = JSON.stringify([state.source, readouts.p, readouts.q, d, state.decimals, f.orderLabel()]);
      if (shown?.key === key) return;
      try {
        const r = core.evaluate(state.source, { p: readouts.p, q: readouts.q }, d);
        shown = { key };
        echo.hidden = true;
        echo.replaceChildren();
        setText(sourceMessage, '');
        source.removeAttribute('aria-invalid');
        for (const e of [panels, ui.formula, ui.readout]) e.classList.remove('calc-stale');
        showResult(r, d);
      } catch (err) {
        const text = state.source;
        const a = Math.max(0, Math.min(Number.isInteger(err?.start) ? err.start : 0, text.length));
        const b = Math.max(a, Math.min(Number.isInteger(err?.end) ? err.end : a, text.length));
        setText(sourceMessage, errorText(err));
        source.setAttribute('aria-invalid', 'true');
        echo.replaceChildren(text.slice(0, a), el('span', { class: `calc-error-range${b > a ? '' : ' calc-error-empty'}`, dataset: { readout: 'error range' } }, b > a ? text.slice(a, b) : ' '), text.slice(b));
        echo.hidden = false;
        if (shown) {
          // The last good result stays, marked as not matching the text any more.
          for (const e of [panels, ui.formula, ui.readout]) e.classList.add('calc-stale');
          setText(stepsNote, 'The working above is for the last input that worked.');
        }
        shown = shown && { key: null };
      }
    },
    destroy: () => panels.remove(),
  };
}

export default defineScene({
  id: 'calculator',
  title: 'Calculator',
  heading: 'Quaternion calculator',
  summary: 'typed expressions with the working shown',
  intro:
    'Type expressions with i, j, k: one per line, and name = expression lines that later lines use. p / q means p q⁻¹ (the inverse on the right). The working shows each product, quotient and inverse with the lecture’s formulas.',
  canvasLabel: 'Bar chart of the components w (grey), x (red), y (green) and z (blue) of the scene’s p and q and of pq and qp, which the calculator knows as p and q.',
  coreClass: 'CalculatorScene',
  /** The typed text, p and q (expressions), the decimals shown. */
  params: {
    source: param.text({ maxLength: 2000, multiline: true }),
    p: param.text(),
    q: param.text(),
    decimals: param.choice(DECIMALS),
  },
  presets: PRESETS.map(([label, source]) => [label, { source }]),
  drag: false,
  setup,
});
