// Formulas typeset by KaTeX, as MathML (which Chromium renders natively and which needs no
// inline styles, so the Content-Security-Policy can forbid them).
import katex from 'katex';

/** Renders the TeX source `tex` into `element`. Build `tex` from numbers with `f.tex` (format.js). */
export function renderFormula(element, tex, { display = true } = {}) {
  if (element.dataset.tex === tex) return;
  element.dataset.tex = tex;
  katex.render(tex, element, { output: 'mathml', displayMode: display, throwOnError: false, strict: 'ignore' });
}

// The TeX numbers live in format.js (one implementation for text and TeX); re-exported here for
// the scenes that still import them from this module. New code: `createFormat(settings).tex`.
export { texNumber, texSigned, texMatrix } from './format.js';
