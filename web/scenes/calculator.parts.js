// The calculator scene's own pieces (calculator.js is its declaration): its presets, the
// decimals it offers and the rows of its result table.

/** The presets: [label, source]. */
export const PRESETS = [
  ['Product (5.10)', '(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)'],
  ['p q and q p', 'a = p q\nb = q p\na - b'],
  ['Complex quotient', '(1 + 2i)/(3 + 4i)'],
  ['Inverse', 'inv(1 + 2i + 3j + 4k)'],
  ['Rotate a point', 'r = rot(0, 0, 1, rad(90))\nrotate(r, 1, 0, 0)'],
  ['Halfway slerp', 'slerp(1, rot(0, 0, 1, pi/2), 0.5)'],
  ['e^(iπ)', 'exp(i pi)'],
  ['Bad input', '1 + * 2'],
];
export const DECIMALS = ['0', '1', '2', '3', '4', '5', '6', '8', '10', '12'];
export const ROWS = ['result', 'kind', '(w, x, y, z)', '(x, y, z, w)', 'axis-angle', 'p', 'q'];

