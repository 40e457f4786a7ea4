// Scene 2, quaternion algebra: edit p and q and see p + q, pq and qp side by side (where the two
// products differ), the matrix P with pq = P q, the basis table ij = k, ji = -k, the conjugate,
// norm and inverse of q, and real numbers and vectors as quaternions. The canvas is a bar chart
// of the components of p, q, pq and qp. Every number comes from the WASM core (AlgebraScene).
import { el, errorText, setText } from '../lib/dom.js';
import { numberField, button } from '../lib/fields.js';
import { attachScene } from '../lib/canvas.js';
import { sceneLayout, readoutRow } from '../lib/layout.js';
import { createFormat } from '../lib/format.js';
import { renderFormula, texNumber, texMatrix } from '../lib/formula.js';
import { emphasis } from '../lib/settings.js';
import { componentNames, componentOrder, digitsFor, minusSign, texQuaternion } from '../lib/algebra-tex.js';
import { numbers } from '../lib/state.js';

const NAMES = ['w', 'x', 'y', 'z'];
const BASIS = ['1', 'i', 'j', 'k'];
const SLIDER = { min: -3, max: 3, step: 0.1 };

/** What Reset shows (the Rust default). */
const DEFAULTS = { p: [1, 1, 2, 0], q: [2, 0, 1, 1] };
/** Any finite component is accepted by the link; the core refuses a product that overflows. */
const ANY_FINITE = { min: -Number.MAX_VALUE, max: Number.MAX_VALUE };

const PRESETS = [
  ['ij', 'ij = k'],
  ['ji', 'ji = \u2212k'],
  ['commute', 'p = q (commute)'],
  ['worked-example', '(1, 2, 3, 4)(5, 6, 7, 8)'],
  ['negate-q', 'q \u2192 \u2212q'],
  ['zero-q', 'q = 0'],
  ['quarter-turns-x', '90\u00b0 about x, twice'],
];

export default {
  id: 'algebra',
  title: 'Quaternion algebra',
  summary: 'p + q, pq \u2260 qp, the matrix P, conjugate, norm and inverse',
  /** The link parameters (README, "Links"): p and q as w,x,y,z (either may be 0). */
  params: {
    p: numbers(4, DEFAULTS.p, ANY_FINITE),
    q: numbers(4, DEFAULTS.q, ANY_FINITE),
  },
  mount(root, { core, settings }) {
    const { fmt, formatQuaternion, formatVector, orderLabel } = createFormat(settings);
    const ui = sceneLayout(root, {
      title: 'Quaternion algebra',
      intro:
        'A quaternion q = (s, v) = s + ix + jy + kz. Sums go component by component; the Hamilton product follows from i² = j² = k² = ijk = −1, so pq and qp differ by 2 v × v′. Edit p and q with the sliders or type exact values.',
      canvasLabel:
        'Bar chart of the four components w (grey), x (red), y (green) and z (blue) of p, q, pq and qp, in four labelled groups with a number on each bar; a star and a dashed outline mark the components where pq and qp differ.',
    });
    const stage = ui.canvasBox.parentElement;
    const { scene, fit } = attachScene(ui, core.AlgebraScene, settings);
    scene.setComponentOrder(settings.get().order);
    const showMessage = (text) => setText(ui.message, text);

    // ---- editors for p and q: a slider and a typed field per component ----
    const editors = {};
    function editor(which) {
      const rows = NAMES.map((name, i) => {
        const field = numberField({
          label: `${which}.${name}`,
          name: `${which}-${name}`,
          value: 0,
          onValue: (v) => {
            scene.setComponent(which, i, v); // throws (message beside the field) and keeps the last good state
            range.value = String(v);
            showMessage('');
            refresh();
          },
        });
        const range = el('input', {
          type: 'range',
          min: SLIDER.min,
          max: SLIDER.max,
          step: SLIDER.step,
          value: 0,
          'aria-label': `${which}.${name} slider, from ${SLIDER.min} to ${SLIDER.max}`,
          dataset: { field: `${which}-${name}-slider` },
        });
        range.addEventListener('input', () => {
          const v = range.valueAsNumber;
          try {
            scene.setComponent(which, i, v);
            field.set(v);
            showMessage('');
          } catch (err) {
            field.error(errorText(err));
          }
          refresh();
        });
        field.element.classList.add('alg-component', `alg-${name}`);
        field.element.insertBefore(range, field.input);
        return { field, range, element: field.element };
      });
      const box = el('fieldset', { class: 'alg-editor' }, el('legend', {}, which === 'p' ? 'p = (s, v)' : 'q = (s′, v′)'), rows.map((r) => r.element));
      editors[which] = { rows, box };
      return box;
    }
    ui.controls.append(
      el('div', { class: 'alg-editors' }, editor('p'), editor('q')),
      el(
        'div',
        { class: 'buttons' },
        button('Reset', () => {
          scene.reset();
          afterStateChange();
        }),
      ),
    );

    /** Puts the scene's p and q into every field and slider (after a preset or the table). */
    function syncEditors() {
      for (const [which, values] of [
        ['p', scene.p()],
        ['q', scene.q()],
      ]) {
        editors[which].rows.forEach((row, i) => {
          row.field.set(values[i]);
          row.range.value = String(values[i]);
        });
      }
    }

    /** Lists each editor's rows in the chosen component order. */
    function orderEditors() {
      for (const which of ['p', 'q']) {
        const { rows, box } = editors[which];
        for (const i of componentOrder(settings.get().order)) box.append(rows[i].element);
      }
    }

    function afterStateChange() {
      syncEditors();
      showMessage('');
      refresh();
    }

    // ---- presets ----
    ui.presets.append(
      ...PRESETS.map(([name, label]) =>
        button(
          label,
          () => {
            try {
              scene.preset(name);
              afterStateChange();
            } catch (err) {
              showMessage(errorText(err));
            }
          },
          { dataset: { preset: name } },
        ),
      ),
    );

    // ---- panels under the picture ----
    const compare = el('table', { class: 'grid alg-compare' });
    const commutatorText = el('p', { class: 'alg-sentence', dataset: { readout: 'commutator sentence' } });
    const comparePanel = el('section', { class: 'alg-panel alg-wide', 'aria-label': 'p + q, pq and qp side by side' }, el('h3', {}, 'p + q, pq and qp side by side'), compare, commutatorText);

    const table = el('table', { class: 'grid alg-basis' });
    const tableCells = [];
    {
      const head = el('tr', {}, el('th', { scope: 'col' }, el('span', { class: 'alg-corner' }, 'p \\ q')), BASIS.map((b) => el('th', { scope: 'col' }, b)));
      const body = BASIS.map((a, r) =>
        el(
          'tr',
          {},
          el('th', { scope: 'row' }, a),
          BASIS.map((b, c) => {
            const product = minusSign(core.AlgebraScene.basisProduct(r, c));
            const cell = button(
              product,
              () => {
                try {
                  scene.setBasis(r, c);
                  afterStateChange();
                } catch (err) {
                  showMessage(errorText(err));
                }
              },
              { class: 'alg-cell', 'aria-label': `p = ${a}, q = ${b}: ${a === b ? `${a}²` : `${a}${b}`} = ${product}`, 'aria-pressed': 'false', dataset: { basis: `${r}${c}` } },
            );
            tableCells.push({ cell, r, c });
            return el('td', {}, cell);
          }),
        ),
      );
      table.append(el('caption', {}, 'Click a product: p = row, q = column'), el('thead', {}, head), el('tbody', {}, body));
    }
    const basisText = el('p', { class: 'alg-sentence', dataset: { readout: 'basis sentence' } });
    const basisPanel = el(
      'section',
      { class: 'alg-panel', 'aria-label': 'Multiplication table of 1, i, j, k' },
      el('h3', {}, 'Special products'),
      el('p', { class: 'alg-rule' }, 'i² = j² = k² = ijk = −1'),
      table,
      basisText,
    );

    const inverseFormula = el('div', { class: 'alg-formula', role: 'group', 'aria-label': 'Conjugate, norm and inverse of q with the current numbers' });
    const inverseNote = el('p', { class: 'alg-note', role: 'status', dataset: { readout: 'inverse message' } });
    const inversePanel = el('section', { class: 'alg-panel', 'aria-label': 'Conjugate, norm and inverse of q' }, el('h3', {}, 'Conjugate, norm and inverse of q'), inverseFormula, inverseNote);

    const realFormula = el('div', { class: 'alg-formula', role: 'group', 'aria-label': 'Real numbers and vectors as quaternions with the current numbers' });
    const realPanel = el(
      'section',
      { class: 'alg-panel alg-wide', 'aria-label': 'Real numbers and vectors as quaternions' },
      el('h3', {}, 'Real numbers and vectors as quaternions'),
      el('p', { class: 'alg-rule' }, 's = (s, 0, 0, 0) and u = (0, x, y, z): here s is the real part of p, u and u′ are the vector parts of p and q.'),
      realFormula,
    );
    stage.append(el('div', { class: 'alg-panels' }, comparePanel, basisPanel, inversePanel, realPanel));

    // ---- the live readout ----
    const out = {};
    for (const name of ['p', 'q', 'p + q', 'pq', 'qp', 'pq − qp', 'q*', '|q|', 'q⁻¹', 'q q⁻¹', 'u u′', 's q']) out[name] = readoutRow(ui.readout, name);

    function compareRow(name, values, differs) {
      return el(
        'tr',
        {},
        el('th', { scope: 'row' }, name),
        componentOrder(settings.get().order).map((i) => el('td', { class: differs?.[i] ? 'mark-diff' : null, dataset: { component: NAMES[i] } }, fmt(values[i]))),
      );
    }

    function refresh() {
      scene.draw();
      const p = scene.p();
      const q = scene.q();
      const sum = scene.sum();
      const pq = scene.pq();
      const qp = scene.qp();
      const diff = scene.commutator();
      const cross = scene.cross();
      const differs = scene.differs();
      const commute = scene.commute();
      const P = scene.leftMatrix();
      const conj = scene.conjugate();
      const norm = scene.norm();
      const norm2 = scene.normSquared();
      const pure = scene.pureProduct();
      const sq = scene.scalarProduct();
      const qs = scene.scalarProductReversed();
      let inverse = null;
      let check = null;
      let inverseError = '';
      try {
        inverse = scene.inverse();
        check = scene.inverseCheck();
      } catch (err) {
        inverseError = errorText(err);
      }

      // The lecture's matrix form of the product, with the live entries: pq = P q.
      const rows = [0, 1, 2, 3].map((r) => P.slice(4 * r, 4 * r + 4));
      const d = digitsFor([...P, ...q, ...pq], 2);
      renderFormula(
        ui.formula,
        `\\underset{P}{${texMatrix(rows, d)}}\\underset{q}{${texMatrix(
          q.map((v) => [v]),
          d,
        )}} = \\underset{pq}{${texMatrix(
          pq.map((v) => [v]),
          d,
        )}}`,
      );

      // Side by side.
      const names = componentNames(settings.get().order);
      compare.replaceChildren(
        el('caption', {}, `Components in the order ${orderLabel()}; * marks where pq and qp differ`),
        el('thead', {}, el('tr', {}, el('th', { scope: 'col' }, ''), names.map((n) => el('th', { scope: 'col' }, n)))),
        el('tbody', {}, compareRow('p + q', sum), compareRow('pq', pq, differs), compareRow('qp', qp, differs)),
      );
      setText(
        commutatorText,
        commute
          ? `pq = qp: v × v′ = ${formatVector(cross)}, so p and q commute (their vector parts are parallel, or one of them is 0).`
          : `pq − qp = (0, 2 v × v′) with v × v′ = ${formatVector(cross)}: pq − qp = ${formatQuaternion(diff)}.`,
      );

      // The basis table: which cell (if any) is the current p, q.
      const basisOf = (values) => {
        const nonzero = values.map((v, i) => [v, i]).filter(([v]) => v !== 0);
        return nonzero.length === 1 && nonzero[0][0] === 1 ? nonzero[0][1] : -1;
      };
      const [a, b] = [basisOf(p), basisOf(q)];
      for (const { cell, r, c } of tableCells) cell.setAttribute('aria-pressed', String(r === a && c === b));
      if (a >= 0 && b >= 0) {
        const ab = minusSign(core.AlgebraScene.basisProduct(a, b));
        const ba = minusSign(core.AlgebraScene.basisProduct(b, a));
        const [na, nb] = [BASIS[a], BASIS[b]];
        setText(basisText, a === b ? `${na}${na} = ${ab}: p = q, so pq = qp.` : `${na}${nb} = ${ab}, but ${nb}${na} = ${ba}${ab === ba ? '' : ': the order matters'}.`);
      } else {
        setText(basisText, 'p and q are not basis quaternions now: click a cell to multiply two of 1, i, j, k.');
      }

      // Conjugate, norm, inverse.
      const dq = digitsFor([...conj, norm2]);
      const lines = [
        `q^* = ${texQuaternion(conj, dq, settings.get().order)}`,
        `|q| = \\sqrt{q_0^2 + q_1^2 + q_2^2 + q_3^2} = ${texNumber(norm, digitsFor([norm]))}`,
        `q^{-1} = \\frac{q^*}{|q|^2} = \\frac{${texQuaternion(conj, dq, settings.get().order)}}{${texNumber(norm2, dq)}}`,
      ];
      if (inverse) {
        lines.push(`q^{-1} = ${texQuaternion(inverse, digitsFor(inverse), settings.get().order)}`, `q\\,q^{-1} = ${texQuaternion(check, digitsFor(check), settings.get().order)} = 1`);
      } else {
        lines.push(`\\text{has no value: } |q|^2 = 0`);
      }
      renderFormula(inverseFormula, `\\begin{gathered} ${lines.join(' \\\\ ')} \\end{gathered}`);
      setText(inverseNote, inverseError);
      inverseNote.classList.toggle('alg-error', Boolean(inverseError));

      // Real numbers and vectors.
      const dr = digitsFor([...p, ...q, ...pure, ...sq]);
      renderFormula(
        realFormula,
        `\\begin{gathered} u\\,u' = (0, ${texVector(p, dr)})\\,(0, ${texVector(q, dr)}) = (-u \\cdot u',\\ u \\times u') \\\\ u\\,u' = ${texQuaternion(pure, dr, settings.get().order)} \\\\ s\\,q = (${texNumber(p[0], dr)}, 0, 0, 0)\\,q = ${texQuaternion(sq, dr, settings.get().order)} = q\\,s \\end{gathered}`,
      );

      // The live readout.
      setText(out.p, `${orderLabel()} = ${formatQuaternion(p)}`);
      setText(out.q, formatQuaternion(q));
      setText(out['p + q'], formatQuaternion(sum));
      setText(out.pq, formatQuaternion(pq));
      setText(out.qp, formatQuaternion(qp));
      setText(out['pq − qp'], formatQuaternion(diff));
      setText(out['q*'], formatQuaternion(conj));
      setText(out['|q|'], fmt(norm));
      setText(out['q⁻¹'], inverse ? formatQuaternion(inverse) : `none: ${inverseError}`);
      setText(out['q q⁻¹'], check ? formatQuaternion(check) : 'none (q = 0)');
      setText(out['u u′'], formatQuaternion(pure));
      setText(out['s q'], `${formatQuaternion(sq)} = q s = ${formatQuaternion(qs)}`);
    }

    const texVector = (wxyz, digits) => `(${wxyz
      .slice(1)
      .map((v) => texNumber(v, digits))
      .join(', ')})`;

    const unsubscribe = settings.subscribe((s) => {
      scene.setEmphasis(emphasis(settings.get()));
      scene.setComponentOrder(s.order);
      orderEditors();
      refresh();
    });
    syncEditors();
    orderEditors();
    refresh();

    return {
      /** One draw of the chart, for measuring the frame time (the scene has no animation). */
      frame: () => scene.frame(),
      /** The state for a link (see `params`): the numbers exactly as the core holds them. */
      getState: () => ({ p: Array.from(scene.p()), q: Array.from(scene.q()) }),
      /** Shows a state read from a link; returns messages for the parts the core refused. */
      setState(state) {
        const messages = [];
        scene.reset(); // the defaults first, so that the same state always gives the same result
        for (const [which, set] of [
          ['p', (v) => scene.setP(v[0], v[1], v[2], v[3])],
          ['q', (v) => scene.setQ(v[0], v[1], v[2], v[3])],
        ]) {
          try {
            set(state[which]);
          } catch (err) {
            messages.push(`${which}: ${errorText(err)}; the default is used`);
            set(DEFAULTS[which]);
          }
        }
        afterStateChange(); // fields and sliders show p and q, messages cleared, redrawn
        // The fields show a link's values with all their digits (presets are short anyway).
        for (const [which, values] of [
          ['p', scene.p()],
          ['q', scene.q()],
        ]) {
          editors[which].rows.forEach((row, i) => row.field.set(values[i], 12));
        }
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
