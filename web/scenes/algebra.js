// Quaternion algebra: edit p and q and see p + q, pq and qp side by side (where the two products
// differ), the matrix P with pq = P q, the basis table ij = k, ji = -k, the conjugate, norm and
// inverse of q, and real numbers and vectors as quaternions. The canvas is a bar chart of the
// components of p, q, pq and qp. Every number comes from the core (AlgebraScene's readouts);
// the editors and the panels under the picture are in algebra.parts.js.
import { defineScene, param, control } from '../lib/scene-kit.js';
import { rowsOf } from '../lib/format.js';
import { editors, panels } from './algebra.parts.js';

/** Any finite component is accepted by the link; the core refuses a product that overflows. */
const ANY_FINITE = { min: -Number.MAX_VALUE, max: Number.MAX_VALUE };

/**
 * A preset's state comes from the core (some are relative: q = p, q to -q).
 * @type {(name: string, label: string) => [string, (kit: any) => any, object]}
 */
const preset = (name, label) => [label, ({ scene }) => scene.presetState(name), { 'data-preset': name }];

export default defineScene({
  id: 'algebra',
  title: 'Quaternion algebra',
  summary: 'p + q, pq \u2260 qp, the matrix P, conjugate, norm and inverse',
  intro:
    'A quaternion q = (s, v) = s + ix + jy + kz. Sums go component by component; the Hamilton product follows from i² = j² = k² = ijk = −1, so pq and qp differ by 2 v × v′. Edit p and q with the sliders or type exact values.',
  canvasLabel:
    'Bar chart of the four components w (grey), x (red), y (green) and z (blue) of p, q, pq and qp, in four labelled groups with a number on each bar; a star and a dashed outline mark the components where pq and qp differ.',
  coreClass: 'AlgebraScene',
  /** The link parameters (README, "Links"): p and q as w,x,y,z (either may be 0). */
  params: {
    p: param.numbers(4, ANY_FINITE),
    q: param.numbers(4, ANY_FINITE),
  },
  controls: [control.custom(editors)],
  presets: [
    preset('ij', 'ij = k'),
    preset('ji', 'ji = \u2212k'),
    preset('commute', 'p = q (commute)'),
    preset('worked-example', '(1, 2, 3, 4)(5, 6, 7, 8)'),
    preset('negate-q', 'q \u2192 \u2212q'),
    preset('zero-q', 'q = 0'),
    preset('unit-q', 'unit q: q\u207b\u00b9 = q*'),
    preset('quarter-turns-x', '90\u00b0 about x, twice'),
  ],
  /** A bar chart: nothing to orbit. */
  drag: false,
  setup: panels,
  readouts: [
    ['p', (r, f) => `${f.orderLabel()} = ${f.quaternion(r.p)}`],
    ['q', (r, f) => f.labeledQuaternion(r.q)],
    ['p + q', (r, f) => f.labeledQuaternion(r.sum)],
    ['pq', (r, f) => f.labeledQuaternion(r.pq)],
    ['qp', (r, f) => f.labeledQuaternion(r.qp)],
    ['pq − qp', (r, f) => f.labeledQuaternion(r.commutator)],
    ['q*', (r, f) => f.labeledQuaternion(r.conjugate)],
    ['|q|', (r, f) => f.number(r.norm)],
    ['q⁻¹', (r, f) => (r.inverse ? f.labeledQuaternion(r.inverse) : `none: ${r.inverseMessage}`)],
    ['q q⁻¹', (r, f) => (r.inverseCheck ? f.labeledQuaternion(r.inverseCheck) : 'none (q = 0)')],
    ['u u′', (r, f) => f.labeledQuaternion(r.pureProduct)],
    ['s q', (r, f) => `${f.quaternion(r.scalarProduct)} = q s = ${f.labeledQuaternion(r.scalarProductReversed)}`],
  ],
  /**
   * The lecture's matrix form of the product with the live entries, pq = P q. P, q and pq are in
   * the lecture's order (w, x, y, z) whatever the component-order setting (P is defined in it):
   * the rows are labelled, and the line says so.
   */
  formula(r, f) {
    const d = f.digitsFor([...r.leftMatrix, ...r.q, ...r.pq], 2);
    const column = (v) => f.tex.matrix(v.map((c) => [c]), d);
    const rows = '{\\scriptstyle\\begin{matrix} w \\\\ x \\\\ y \\\\ z \\end{matrix}}';
    return [
      `${rows}\\underset{P}{${f.tex.matrix(rowsOf(r.leftMatrix), d)}}\\underset{q}{${column(r.q)}} = \\underset{pq}{${column(r.pq)}}`,
      '\\scriptstyle \\text{rows and columns in the lecture\'s order } (w,\\ x,\\ y,\\ z)',
    ];
  },
});
