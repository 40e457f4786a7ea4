// The axis-angle scene's own pieces (axis-angle.js is its declaration): the lecture's two
// matrices, symbolic, for the formula beside their live numbers.

/**
 * The lecture's two matrices, symbolic, entry by entry (row by row, 4×4). The signs inside an
 * entry are set tight (`{-}`: no space around them), so the entries stay narrow.
 */
const tight = (entry) => entry.replace(/ ?([+-]) ?/g, '{$1}');
export const AXIS_ANGLE_ENTRIES = [
  ['x^2(1-c) + c', 'xy(1-c) - zs', 'xz(1-c) + ys', '0'],
  ['xy(1-c) + zs', 'y^2(1-c) + c', 'yz(1-c) - xs', '0'],
  ['xz(1-c) - ys', 'yz(1-c) + xs', 'z^2(1-c) + c', '0'],
  ['0', '0', '0', '1'],
]
  .flat()
  .map(tight);
export const ROTATION_ENTRIES = [
  ['1 - 2y^2 - 2z^2', '2xy - 2wz', '2xz + 2wy', '0'],
  ['2xy + 2wz', '1 - 2x^2 - 2z^2', '2yz - 2wx', '0'],
  ['2xz - 2wy', '2yz + 2wx', '1 - 2x^2 - 2y^2', '0'],
  ['0', '0', '0', '1'],
]
  .flat()
  .map(tight);
