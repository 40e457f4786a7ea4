// Replaced by lib/format.js (`f = createFormat(settings)`); delete this file when the
// axis-angle scene is converted:
//   texAngle(radians, unit)  -> f.tex.angle(radians) (radians now with the settings' digits and a
//                               "\ \text{rad}" suffix, the twin of f.angle)
//   scientific(v)            -> f.scientific(v) (1 decimal by default, as here)
//   texScientific(v)         -> f.tex.scientific(v)
//   rowsOf(values)           -> rowsOf(values) (pure export of format.js)
// Small formatting helpers of the axis-angle scene (scene 3): angles and tiny numbers in TeX,
// and a row-major matrix as rows.
import { texNumber } from './formula.js';

/** An angle given in radians, for TeX in the chosen unit: "0.785" or "45.00^\circ". */
export function texAngle(radians, unit) {
  return unit === 'deg' ? `${texNumber((radians * 180) / Math.PI, 2)}^\\circ` : texNumber(radians, 3);
}

/** A small non-negative number as "1.1e-16" (exactly 0 as "0"). */
export function scientific(v) {
  if (v === 0) return '0';
  if (!Number.isFinite(v)) return String(v);
  return v.toExponential(1);
}

/** The same in TeX: "1.1 \times 10^{-16}". */
export function texScientific(v) {
  if (v === 0) return '0';
  if (!Number.isFinite(v)) return '\\text{?}';
  const [mantissa, exponent] = v.toExponential(1).split('e');
  return `${mantissa} \\times 10^{${Number(exponent)}}`;
}

/** 16 numbers row by row (as the core returns matrices) as 4 rows of 4. */
export const rowsOf = (values) => [0, 1, 2, 3].map((r) => Array.from(values).slice(4 * r, 4 * r + 4));
