// Replaced by lib/format.js (`f = createFormat(settings)`); delete this file when the algebra
// scene is converted:
//   componentOrder(order)           -> f.ordered(q) (the components themselves, reordered)
//   componentNames(order)           -> f.componentNames()
//   digitsFor(values, d)            -> f.digitsFor(values, d) (or the pure digitsFor)
//   texQuaternion(q, d, order)      -> f.tex.quaternion(q, d) (order from the settings, or f.with({ order }))
//   minusSign(text)                 -> realMinus(text)
// Helpers of the quaternion-algebra scene (scene 2): component order and TeX tuples that follow
// the playground's settings. Formatting only; every number comes from the WASM core.
import { texNumber } from './formula.js';

/** Component indices of [w, x, y, z] in the chosen display order. */
export const componentOrder = (order) => (order === 'xyzw' ? [1, 2, 3, 0] : [0, 1, 2, 3]);

/** The component names in the chosen display order, e.g. ['w', 'x', 'y', 'z']. */
export const componentNames = (order) => componentOrder(order).map((i) => 'wxyz'[i]);

/** 0 decimals when every value is an integer (up to rounding), else `digits`. */
export function digitsFor(values, digits = 3) {
  return values.every((v) => Math.abs(v - Math.round(v)) < 1e-9) ? 0 : digits;
}

/** A quaternion [w, x, y, z] as a TeX tuple in the chosen display order. */
export function texQuaternion(wxyz, digits, order) {
  return `(${componentOrder(order)
    .map((i) => texNumber(wxyz[i], digits))
    .join(',\\ ')})`;
}

/** "-k" from the core, with a real minus sign for display. */
export const minusSign = (text) => String(text).replace(/-/g, '\u2212');
