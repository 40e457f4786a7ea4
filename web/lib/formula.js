// Formulas typeset by KaTeX, as MathML (which Chromium renders natively and which needs no
// inline styles, so the Content-Security-Policy can forbid them).
import katex from 'katex';

/** Renders the TeX source `tex` into `element`. Build `tex` from numbers with `texNumber`. */
export function renderFormula(element, tex, { display = true } = {}) {
  if (element.dataset.tex === tex) return;
  element.dataset.tex = tex;
  katex.render(tex, element, { output: 'mathml', displayMode: display, throwOnError: false, strict: 'ignore' });
}

/** A number for a TeX formula: fixed decimals, no "-0", and a real minus sign. */
export function texNumber(v, digits = 3) {
  if (!Number.isFinite(v)) return '\\text{?}';
  let s = v.toFixed(digits);
  if (Number(s) === 0) s = (0).toFixed(digits);
  return s.startsWith('-') ? `-${s.slice(1)}` : s;
}

/** `a + b` with the sign folded in: `texSigned(-2)` is "- 2.000" (for sums in formulas). */
export const texSigned = (v, digits = 3) => (v < 0 && texNumber(v, digits) !== texNumber(0, digits) ? `- ${texNumber(-v, digits)}` : `+ ${texNumber(v, digits)}`);

/** A TeX matrix from rows of numbers. */
export const texMatrix = (rows, digits = 3, kind = 'bmatrix') =>
  `\\begin{${kind}} ${rows.map((r) => r.map((v) => texNumber(v, digits)).join(' & ')).join(' \\\\ ')} \\end{${kind}}`;
