// Number formatting that follows the playground's conventions (see settings.js). Each scene
// gets its own formatter bound to its own settings (`createFormat(settings)`), so two embedded
// scenes with different settings on one page never share state.

/** `v` with `digits` decimals, without a confusing "-0.0000". */
export function fixed(v, digits) {
  if (!Number.isFinite(v)) return String(v);
  const s = v.toFixed(digits);
  return Number(s) === 0 ? (0).toFixed(digits) : s;
}

/**
 * The formatting functions, reading `settings.get()` at each call:
 * `{ fmt, formatAngle, toUnit, fromUnit, formatQuaternion, orderLabel, formatVector, formatComplex }`.
 */
export function createFormat(settings) {
  /** `v` with the chosen decimals (or `digits`). */
  const fmt = (v, digits = settings.get().digits) => fixed(v, digits);
  /** An angle given in radians, shown in the chosen unit, e.g. "1.5708 rad" or "90.00°". */
  const formatAngle = (radians, unit = settings.get().angleUnit) => (unit === 'deg' ? `${fmt((radians * 180) / Math.PI, 2)}°` : `${fmt(radians)} rad`);
  /** Radians to the chosen unit as a plain number (for fields). */
  const toUnit = (radians, unit = settings.get().angleUnit) => (unit === 'deg' ? (radians * 180) / Math.PI : radians);
  /** A number typed in the chosen unit back to radians. */
  const fromUnit = (value, unit = settings.get().angleUnit) => (unit === 'deg' ? (value * Math.PI) / 180 : value);
  /**
   * A quaternion given as [w, x, y, z] shown in the chosen component order:
   * "(1.0000, 0.0000, 0.0000, 0.0000)" as (w, x, y, z) or the same as (x, y, z, w).
   */
  const formatQuaternion = (wxyz, order = settings.get().order) => {
    const [w, x, y, z] = wxyz;
    const values = order === 'xyzw' ? [x, y, z, w] : [w, x, y, z];
    return `(${values.map((v) => fmt(v)).join(', ')})`;
  };
  /** The label of the chosen component order, "(w, x, y, z)" or "(x, y, z, w)". */
  const orderLabel = (order = settings.get().order) => (order === 'xyzw' ? '(x, y, z, w)' : '(w, x, y, z)');
  /** A 3-vector "(x, y, z)". */
  const formatVector = (v) => `(${Array.from(v, (c) => fmt(c)).join(', ')})`;
  /** "a + bi" with the chosen precision. */
  const formatComplex = (re, im) => `${fmt(re)} ${im < 0 && fmt(im) !== fmt(0) ? '-' : '+'} ${fmt(Math.abs(im))}i`;
  return { fmt, formatAngle, toUnit, fromUnit, formatQuaternion, orderLabel, formatVector, formatComplex };
}
