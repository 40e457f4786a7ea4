// Replaced by lib/format.js (`f = createFormat(settings)`); delete this file when the complex
// scene is converted:
//   texShort(v, d)           -> f.tex.number(v, d) (keeps trailing zeros: "1.500", as the readout)
//   texTerm(v, d)            -> f.tex.signed(v, d) ("+ 1.500", "- 0.500") in place of "(-0.5)"
//   texComplex(re, im, d)    -> f.tex.complex(re, im, d) ("1.500 + 1.000i", the twin of f.complex)
//   texParenComplex(re, im)  -> `(${f.tex.complex(re, im)})`
//   formatPair([re, im], fmt) -> f.vector([re, im]) ("(-1.0000, 0.0000)")
// Number formatting for the complex-numbers scene's formulas and readouts (the numbers come
// from the WASM core; these only turn them into text).
import { texNumber } from './formula.js';

/** A number for a formula with at most `digits` decimals and no trailing zeros: 1.5, -0.25, 2. */
export function texShort(v, digits = 3) {
  let s = texNumber(v, digits);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  // In braces, so MathML renders the minus as a sign, not as a binary operator with spaces.
  return s.startsWith('-') ? `{${s}}` : s;
}

/** `texShort`, in parentheses when negative, for a term inside a sum: (-0.5). */
export const texTerm = (v, digits = 3) => {
  const s = texShort(v, digits);
  return s.startsWith('{-') ? `(${s})` : s;
};

/** `a + bi` in TeX: "1.5 + 0.5i", "2 - i"... with `texShort` numbers. */
export function texComplex(re, im, digits = 3) {
  const b = texShort(Math.abs(im), digits);
  // texShort(|im|) is never negative, so b has no braces.
  const sign = im < 0 && b !== '0' ? '-' : '+';
  return `${texShort(re, digits)} ${sign} ${b === '1' ? '' : b}i`;
}

/** `texComplex` in parentheses: "(1.5 + 0.5i)". */
export const texParenComplex = (re, im, digits = 3) => `(${texComplex(re, im, digits)})`;

/** A complex number as the lecture's ordered pair, "(-1.0000, 0.0000)". */
export const formatPair = ([re, im], fmt) => `(${fmt(re)}, ${fmt(im)})`;
