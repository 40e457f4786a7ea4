// Formatting here is replaced by lib/format.js (`f = createFormat(settings)`); when the gimbal
// scene is converted, the rest (ORDER_GROUPS, ANGLE_NAMES, AXIS_NAMES, RING_NAMES,
// LOCK_MESSAGE, describeOrder: words, not number formats) moves into the scene:
//   degrees(radians)         -> f.with({ angleUnit: 'deg' }).toUnit(radians)
//   radians(degrees)         -> f.with({ angleUnit: 'deg' }).fromUnit(degrees)
//   texAngle(radians, unit)  -> f.tex.angle(radians) ("30.00^\circ", the same 2 decimals as the
//                               readout's f.angle, where this file had 1)
//   texTuple(q, order)       -> f.tex.quaternion(q) (settings' digits; f.with({ order }) for another order)
// Text and TeX helpers of the gimbal-lock scene (scenes/gimbal.js): order names, ring names and
// angles for formulas. No arithmetic on rotations here; that is the WASM core's.
import { texNumber } from './formula.js';

/** The Euler orders of the select, grouped as glam names them ("...Ex" = extrinsic). */
export const ORDER_GROUPS = [
  ['Tait-Bryan, intrinsic', ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']],
  ['Tait-Bryan, extrinsic', ['XYZEx', 'XZYEx', 'YXZEx', 'YZXEx', 'ZXYEx', 'ZYXEx']],
  ['Proper Euler, intrinsic', ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ']],
  ['Proper Euler, extrinsic', ['XYXEx', 'XZXEx', 'YXYEx', 'YZYEx', 'ZXZEx', 'ZYZEx']],
];

export const ANGLE_NAMES = ['a', 'b', 'c'];
export const AXIS_NAMES = ['X', 'Y', 'Z'];
export const RING_NAMES = ['outer', 'middle', 'inner'];

/** The live-region message at gimbal lock. */
export const LOCK_MESSAGE = 'Gimbal lock: the first and third rings turn about the same axis; one degree of freedom is lost';

export const degrees = (radians) => (radians * 180) / Math.PI;
export const radians = (degrees) => (degrees * Math.PI) / 180;

/** An angle (radians) for a formula in the chosen unit: "90.0^\circ" or "1.571". */
export const texAngle = (radians, unit) => (unit === 'deg' ? `${texNumber(degrees(radians), 1)}^\\circ` : texNumber(radians, 3));

/** A quaternion [w, x, y, z] as a TeX tuple in the chosen component order. */
export function texTuple(wxyz, order) {
  const [w, x, y, z] = wxyz;
  const values = order === 'xyzw' ? [x, y, z, w] : [w, x, y, z];
  return `(${values.map((v) => texNumber(v)).join(',\\ ')})`;
}

/**
 * One sentence on what the order means, from the scene's rings() pairs
 * [axis, angle] for the outer, middle and inner ring.
 */
export function describeOrder(order, rings) {
  const extrinsic = order.endsWith('Ex');
  const ring = (k) => `${RING_NAMES[k]} ${ANGLE_NAMES[rings[2 * k + 1]]} about ${AXIS_NAMES[rings[2 * k]]}`;
  const kind = extrinsic
    ? `Extrinsic: a, b, c turn about the fixed world axes ${order.slice(0, 3).split('').join(', ')} in that order, the same as intrinsic ${[...order.slice(0, 3)].reverse().join('')} with the angles reversed.`
    : `Intrinsic: each turn is about the axes already turned by the ones before.`;
  return `${kind} Rings: ${ring(0)}, ${ring(1)}, ${ring(2)}.`;
}
