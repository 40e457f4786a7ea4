// The parts of the quaternion-algebra scene (algebra.js) that are more than a declaration: the
// editors of p and q (a slider and a typed field per component, listed in the chosen order) and
// the panels under the picture (p + q, pq and qp side by side; the table of 1, i, j, k; the
// conjugate, norm and inverse; real numbers and vectors). Everything shown comes from the
// core's state and readouts; formatting goes through the kit's `f`.
import { el, errorText, setText, isFocused } from '../lib/dom.js';
import { numberField, button } from '../lib/fields.js';
import { renderFormula } from '../lib/formula.js';
import { realMinus } from '../lib/format.js';
import { codeBesideBox } from '../lib/conventions-lab.js';

const NAMES = ['w', 'x', 'y', 'z'];
const SLIDER = { min: -3, max: 3, step: 0.1 };

/** The editors of p and q, a `control.custom` build: `{ element, show(state), before }`. */
export function editors(kit) {
  const boxes = ['p', 'q'].map((which) => {
    const rows = NAMES.map((name, i) => {
      /** Sets one component; a refusal throws, so the field shows the core's message. */
      const set = (v) => {
        const value = Array.from(kit.scene.state()[which]);
        value[i] = v;
        kit.change({ [which]: value });
      };
      const field = numberField({ label: `${which}.${name}`, name: `${which}-${name}`, value: 0, onValue: set });
      const range = el('input', {
        type: 'range',
        ...SLIDER,
        value: 0,
        'aria-label': `${which}.${name} slider, from ${SLIDER.min} to ${SLIDER.max}`,
        dataset: { field: `${which}-${name}-slider` },
      });
      range.addEventListener('input', () => {
        try {
          set(range.valueAsNumber);
        } catch (err) {
          field.error(errorText(err));
        }
      });
      field.element.classList.add('alg-component', `alg-${name}`);
      field.element.insertBefore(range, field.input);
      return { field, range };
    });
    const legend = el('legend', {}, which === 'p' ? 'p = (s, v)' : 'q = (s′, v′)');
    return { which, rows, box: el('fieldset', { class: 'alg-editor' }, legend, rows.map((r) => r.field.element)) };
  });
  let order = '';
  return {
    before: true,
    element: el('div', { class: 'alg-editors' }, boxes.map((b) => b.box)),
    show(state) {
      const names = kit.f.componentNames();
      const reorder = names.join() !== order;
      order = names.join();
      for (const { which, rows, box } of boxes) {
        if (reorder) for (const n of names) box.append(rows[NAMES.indexOf(n)].field.element);
        rows.forEach(({ field, range }, i) => {
          const v = state[which][i];
          // The field being typed in keeps the text as typed.
          if (!isFocused(field.input)) field.set(v, 12);
          range.value = String(v);
        });
      }
    },
  };
}

/** The panels under the picture, a `setup(kit)` hook (the kit sets the chart's component order). */
export function panels(kit) {
  const { scene, settings, f } = kit;

  const compare = el('table', { class: 'grid alg-compare' });
  const commutatorText = el('p', { class: 'alg-sentence', dataset: { readout: 'commutator sentence' } });
  const comparePanel = el('section', { class: 'alg-panel alg-wide', 'aria-label': 'p + q, pq and qp side by side' }, el('h3', {}, 'p + q, pq and qp side by side'), compare, commutatorText);

  // The table of 1, i, j, k: the same 16 cells in every state, row by row (p = row, q = column).
  const cells = scene.readouts().basisTable;
  const basis = cells.slice(0, 4).map((c) => c.column);
  const buttons = cells.map((c, n) => {
    const product = realMinus(c.product);
    const name = c.row === c.column ? `${c.row}²` : `${c.row}${c.column}`;
    const click = () => guarded(() => kit.change({ p: c.p, q: c.q }));
    return button(product, click, { class: 'alg-cell', 'aria-label': `p = ${c.row}, q = ${c.column}: ${name} = ${product}`, 'aria-pressed': 'false', dataset: { basis: `${Math.floor(n / 4)}${n % 4}` } });
  });
  const head = el('tr', {}, el('th', { scope: 'col' }, el('span', { class: 'alg-corner' }, 'p \\ q')), basis.map((b) => el('th', { scope: 'col' }, b)));
  const body = basis.map((a, r) => el('tr', {}, el('th', { scope: 'row' }, a), basis.map((_, c) => el('td', {}, buttons[4 * r + c]))));
  const table = el('table', { class: 'grid alg-basis' }, el('caption', {}, 'Click a product: p = row, q = column'), el('thead', {}, head), el('tbody', {}, body));
  const basisText = el('p', { class: 'alg-sentence', dataset: { readout: 'basis sentence' } });
  const basisPanel = el('section', { class: 'alg-panel', 'aria-label': 'Multiplication table of 1, i, j, k' }, el('h3', {}, 'Special products'), el('p', { class: 'alg-rule' }, 'i² = j² = k² = ijk = −1'), table, basisText);

  const inverseFormula = el('div', { class: 'alg-formula', role: 'group', 'aria-label': 'Conjugate, norm and inverse of q with the current numbers' });
  const inverseNote = el('p', { class: 'alg-note', role: 'status', dataset: { readout: 'inverse message' } });
  const inversePanel = el('section', { class: 'alg-panel', 'aria-label': 'Conjugate, norm and inverse of q' }, el('h3', {}, 'Conjugate, norm and inverse of q'), inverseFormula, inverseNote);

  const realFormula = el('div', { class: 'alg-formula', role: 'group', 'aria-label': 'Real numbers and vectors as quaternions with the current numbers' });
  const realRule = "In the lecture's order (w, x, y, z): s = (s, 0, 0, 0) and u = (0, x, y, z); here s is the real part of p, u and u′ are the vector parts of p and q.";
  const realPanel = el('section', { class: 'alg-panel alg-wide', 'aria-label': 'Real numbers and vectors as quaternions' }, el('h3', {}, 'Real numbers and vectors as quaternions'), el('p', { class: 'alg-rule' }, realRule), realFormula);
  kit.ui.stage.append(el('div', { class: 'alg-panels' }, comparePanel, basisPanel, inversePanel, realPanel));
  // The Hamilton product pq as a library writes it, with this scene's p and q.
  const code = codeBesideBox(kit.ui.stage, { functions: ['hamilton-product'], inputs: (fn, r) => ({ p: Array.from(r.p), q: Array.from(r.q) }) });

  function guarded(fn) {
    try {
      fn();
    } catch (err) {
      kit.showMessage(errorText(err));
    }
  }

  /** A row of the side-by-side table, in the chosen order; `differs` marks cells with `*`. */
  const compareRow = (name, values, differs) =>
    el('tr', {}, el('th', { scope: 'row' }, name), f.componentNames().map((n) => el('td', { class: differs?.[n] ? 'mark-diff' : null, dataset: { component: n } }, f.number(values[NAMES.indexOf(n)]))));

  function showBasis(r) {
    r.basisTable.forEach((c, n) => buttons[n].setAttribute('aria-pressed', String(c.current)));
    const b = r.basisPair;
    if (!b) return setText(basisText, 'p and q are not basis quaternions now: click a cell to multiply two of 1, i, j, k.');
    const [ab, ba] = [realMinus(b.pq), realMinus(b.qp)];
    setText(basisText, b.p === b.q ? `${b.p}${b.p} = ${ab}: p = q, so pq = qp.` : `${b.p}${b.q} = ${ab}, but ${b.q}${b.p} = ${ba}${ab === ba ? '' : ': the order matters'}.`);
  }

  function showInverse(r) {
    const dq = f.digitsFor([...r.conjugate, r.normSquared], 3);
    const conj = f.tex.labeledQuaternion(r.conjugate, dq);
    const lines = [`q^* = (q_0, -q_1, -q_2, -q_3) = ${conj}`, `|q| = \\sqrt{q_0^2 + q_1^2 + q_2^2 + q_3^2} = ${f.tex.number(r.norm, f.digitsFor([r.norm], 3))}`, `q^{-1} = \\frac{q^*}{|q|^2} = \\frac{${conj}}{${f.tex.number(r.normSquared, dq)}}`];
    if (r.inverse) lines.push(`q^{-1} = ${f.tex.labeledQuaternion(r.inverse, f.digitsFor(r.inverse, 3))}`, `q\\,q^{-1} = ${f.tex.labeledQuaternion(r.inverseCheck, f.digitsFor(r.inverseCheck, 3))} = [1, \\mathbf{0}] = 1`);
    else lines.push('\\text{has no value: } |q|^2 = 0');
    // The lecture: "for unit quaternions whose norm is 1, q^-1 = q*" (the core says whether |q| = 1).
    lines.push(r.unit ? `|q| = 1:\\ q^{-1} = q^* = ${conj}` : `q^{-1} = q^*\\ \\text{for a unit } q\\ (|q| = 1);\\ \\text{here } |q| \\ne 1`);
    renderFormula(inverseFormula, `\\begin{gathered} ${lines.join(' \\\\ ')} \\end{gathered}`);
    setText(inverseNote, r.inverseMessage ?? '');
    inverseNote.classList.toggle('alg-error', Boolean(r.inverseMessage));
  }

  function showReal(r) {
    const d = f.digitsFor([...r.p, ...r.q, ...r.pureProduct, ...r.scalarProduct], 3);
    const [u, u2] = [f.tex.vector(r.p.slice(1), d), f.tex.vector(r.q.slice(1), d)];
    // [s, v]: the lecture's pair of the real part and the vector part (no component order).
    const sq = `s\\,q = ${f.tex.labeledQuaternion([r.p[0], 0, 0, 0], d)}\\,q = ${f.tex.labeledQuaternion(r.scalarProduct, d)} = q\\,s`;
    renderFormula(realFormula, `\\begin{gathered} u\\,u' = [0, ${u}]\\,[0, ${u2}] = [-u \\cdot u',\\ u \\times u'] \\\\ u\\,u' = ${f.tex.labeledQuaternion(r.pureProduct, d)} \\\\ ${sq} \\end{gathered}`);
  }

  return {
    show(state, r) {
      code.show(r);
      compare.replaceChildren(
        el('caption', {}, `Components in the order ${f.orderLabel()}; * marks where pq and qp differ`),
        el('thead', {}, el('tr', {}, el('th', { scope: 'col' }, ''), f.componentNames().map((n) => el('th', { scope: 'col' }, n)))),
        el('tbody', {}, compareRow('p + q', r.sum), compareRow('pq', r.pq, r.differs), compareRow('qp', r.qp, r.differs)),
      );
      const cross = f.vector(r.cross);
      setText(
        commutatorText,
        r.commute
          ? `pq = qp: v × v′ = ${cross}, so p and q commute (their vector parts are parallel, or one of them is 0).`
          : `pq − qp = [0, 2 v × v′] with v × v′ = ${cross}: pq − qp = ${f.labeledQuaternion(r.commutator)}.`,
      );
      showBasis(r);
      showInverse(r);
      showReal(r);
    },
  };
}
