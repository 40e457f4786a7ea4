// Every number the playground shows, formatted in one place: the readouts' text and the
// formulas' TeX are twins, so one value reads the same in both (the same digits, the same
// unit, the same switch to scientific notation). Each scene gets its own formatter bound to its
// own settings (`createFormat(settings)`, see settings.js), so two embedded scenes with
// different settings on one page never share state.
//
// The rules, for every scene:
// - numbers have the chosen decimals (settings `digits`, 0 to 10) unless a call says otherwise,
//   and never read "-0.0000"; text keeps the ASCII hyphen-minus ("-0.5000", so a readout can
//   be typed back into a field), while the sign *between* terms is a real minus, U+2212
//   ("2.0000 − 1.0000i"). TeX writes "-", which TeX typesets as the minus sign;
// - a value that is not finite reads "NaN", "Infinity" or "-Infinity" in text, `\text{?}` in TeX;
// - angles are given in radians and shown in the chosen unit: degrees with 2 decimals
//   ("30.00°"), radians with the chosen decimals ("0.5236 rad"); a value with
//   0 < |value| < 1e-3 in the shown unit is written in scientific notation with 3 decimals
//   ("1.000e-8 rad", TeX `1.000 \times 10^{-8}\ \text{rad}`);
// - quaternions are given as [w, x, y, z] and listed in the chosen component order.

/** The minus sign between terms of a sum in text (U+2212). */
export const MINUS = '\u2212';

/** The KaTeX colour name of a highlighted part of a formula (`f.tex.highlight`). */
export const HIGHLIGHT = 'orange';

/** Values with 0 < |v| < SMALL_ANGLE, in the shown unit, are written in scientific notation. */
export const SMALL_ANGLE = 1e-3;

/** Decimals of the mantissa of a small angle in scientific notation. */
export const SMALL_ANGLE_DECIMALS = 3;

/** `v` with `digits` decimals, without a confusing "-0.0000"; "NaN", "Infinity" when not finite. */
export function fixed(v, digits) {
  if (!Number.isFinite(v)) return String(v);
  const s = v.toFixed(digits);
  return Number(s) === 0 ? (0).toFixed(digits) : s;
}

/** `fixed` for TeX: the same digits; `\text{?}` when not finite. */
export const texFixed = (v, digits) => (Number.isFinite(v) ? fixed(v, digits) : '\\text{?}');

/** `v` in scientific notation with `decimals` in the mantissa: "1.2e-5"; 0 is "0". */
export function scientific(v, decimals = 1) {
  if (v === 0) return '0';
  if (!Number.isFinite(v)) return String(v);
  return v.toExponential(decimals);
}

/** `scientific` for TeX: "1.2 \times 10^{-5}"; 0 is "0"; `\text{?}` when not finite. */
export function texScientific(v, decimals = 1) {
  if (v === 0) return '0';
  if (!Number.isFinite(v)) return '\\text{?}';
  const [mantissa, exponent] = v.toExponential(decimals).split('e');
  return `${mantissa} \\times 10^{${Number(exponent)}}`;
}

/** A term of a sum with its sign: "+ 2.00", "− 2.00" (U+2212); a value that rounds to 0 is "+ 0.00". */
export const signed = (v, digits) => `${v < 0 && fixed(v, digits) !== fixed(0, digits) ? MINUS : '+'} ${fixed(Math.abs(v), digits)}`;

/** "-" in text from the core ("-k") replaced by the real minus sign, for display only. */
export const realMinus = (text) => String(text).replace(/-/g, MINUS);

/** 0 decimals when every value is an integer (up to 1e-9), else `digits`: a basis quaternion reads "(0, 1, 0, 0)". */
export const digitsFor = (values, digits) => (Array.from(values).every((v) => Math.abs(v - Math.round(v)) < 1e-9) ? 0 : digits);

/** A flat row-major list of n×n numbers (as the core returns matrices) as n rows. */
export const rowsOf = (values, n = 4) => Array.from({ length: n }, (_, r) => Array.from(values).slice(n * r, n * r + n));

// The TeX helpers with a fixed default of 3 decimals, as scenes imported them from formula.js
// (which re-exports these). New code uses `f.tex.*`, whose default is the settings' digits.

/** A number for a TeX formula: fixed decimals, no "-0"; `\text{?}` when not finite. */
export const texNumber = (v, digits = 3) => texFixed(v, digits);

/** `a + b` with the sign folded in: `texSigned(-2)` is "- 2.000" (for sums in formulas). */
export const texSigned = (v, digits = 3) => (v < 0 && texFixed(v, digits) !== texFixed(0, digits) ? `- ${texFixed(-v, digits)}` : `+ ${texFixed(v, digits)}`);

/** A TeX matrix from rows of numbers. */
export const texMatrix = (rows, digits = 3, kind = 'bmatrix') =>
  `\\begin{${kind}} ${Array.from(rows, (r) => Array.from(r, (v) => texFixed(v, digits)).join(' & ')).join(' \\\\ ')} \\end{${kind}}`;

const toDegrees = (radians) => (radians * 180) / Math.PI;
const toRadians = (degrees) => (degrees * Math.PI) / 180;
const isSmall = (v) => v !== 0 && Math.abs(v) < SMALL_ANGLE;
/** [w, x, y, z] in the component order `order`, as a new plain array. */
const orderedBy = (q, order) => (order === 'xyzw' ? [q[1], q[2], q[3], q[0]] : [q[0], q[1], q[2], q[3]]);
const namesOf = (order) => (order === 'xyzw' ? ['x', 'y', 'z', 'w'] : ['w', 'x', 'y', 'z']);

/**
 * The formatter of one scene: `f = createFormat(settings)` reads `settings.get()` (`order`,
 * `angleUnit`, `digits`) at each call. `f.with({ order: 'xyzw' })` is the same formatter with
 * some settings fixed (e.g. a card that always shows degrees). Text functions are on `f`, their
 * TeX twins with the same names on `f.tex`. `digits` arguments default to the settings' digits.
 */
export function createFormat(settings, overrides = {}) {
  const get = () => ({ ...settings.get(), ...overrides });
  const deg = () => get().angleUnit === 'deg';
  const defaultDigits = () => get().digits;

  /** The angle in the shown unit, and whether it goes to scientific notation, with its digits. */
  const angleValue = (radians, digits) => {
    const value = deg() ? toDegrees(radians) : radians;
    return { value, small: isSmall(value), digits: digits ?? (deg() ? 2 : defaultDigits()) };
  };
  /** [w, x, y, z] in the chosen order, as a new plain array. */
  const ordered = (q) => orderedBy(q, get().order);
  const names = () => namesOf(get().order);

  const tex = {
    /** `v` with the chosen decimals: "-0.5000"; `\text{?}` when not finite. */
    number: (v, digits = defaultDigits()) => texFixed(v, digits),
    /** A term of a sum: "+ 2.0000", "- 2.0000". */
    signed: (v, digits = defaultDigits()) => texSigned(v, digits),
    /** "1.2 \times 10^{-5}". */
    scientific: (v, decimals = 1) => texScientific(v, decimals),
    /** An angle in the chosen unit: "30.00^\circ", "0.5236\ \text{rad}", "1.000 \times 10^{-8}\ \text{rad}". */
    angle(radians, digits) {
      const a = angleValue(radians, digits);
      const n = a.small ? texScientific(a.value, SMALL_ANGLE_DECIMALS) : texFixed(a.value, a.digits);
      // `{}^\circ` after a power of ten: "10^{-8}^\circ" would be a double superscript.
      if (deg()) return `${n}${a.small ? '{}' : ''}^\\circ`;
      return `${n}\\ \\text{rad}`;
    },
    /** The unit after an angle: "\text{rad}" or "{}^\circ". */
    unitLabel: () => (deg() ? '{}^\\circ' : '\\text{rad}'),
    /** A quaternion [w, x, y, z] as a tuple in the chosen order: "(1.0000,\ 0.0000,\ 0.0000,\ 0.0000)". */
    quaternion: (q, digits = defaultDigits()) => `(${ordered(q).map((c) => texFixed(c, digits)).join(',\\ ')})`,
    /** The chosen component order: "(w,\ x,\ y,\ z)" or "(x,\ y,\ z,\ w)". */
    orderLabel: () => `(${names().join(',\\ ')})`,
    /**
     * A quaternion [w, x, y, z] for an equation: the tuple in the chosen order, which names that
     * order when it is not the lecture's (w, x, y, z), so the equation reads right either way:
     * "(1,\ 0,\ 0,\ 0)" or "(0,\ 0,\ 0,\ 1)_{xyzw}".
     */
    labeledQuaternion: (q, digits = defaultDigits()) => `${tex.quaternion(q, digits)}${get().order === 'wxyz' ? '' : `_{${names().join('')}}`}`,
    /**
     * A part of a formula marked as highlighted (e.g. a matrix entry that just changed):
     * `\textcolor{orange}{...}`, which KaTeX writes as `mathcolor="orange"`. The stylesheet gives
     * it the highlight colour and an underline (`.formula [mathcolor='orange']` in web/style.css),
     * so colour is not the only mark.
     */
    highlight: (t) => `\\textcolor{${HIGHLIGHT}}{${t}}`,
    /** A vector (any length) as a tuple: "(1.0000,\ -2.0000,\ 0.0000)". */
    vector: (v, digits = defaultDigits()) => `(${Array.from(v, (c) => texFixed(c, digits)).join(',\\ ')})`,
    /** "2.0000 + 1.0000i", "2.0000 - 1.0000i". */
    complex: (re, im, digits = defaultDigits()) => `${texFixed(re, digits)} ${texSigned(im, digits)}i`,
    /** A matrix from rows of numbers: "\begin{bmatrix} 1.0000 & 0.0000 \\ ... \end{bmatrix}". */
    matrix: (rows, digits = defaultDigits(), kind = 'bmatrix') => texMatrix(rows, digits, kind),
  };

  const f = {
    /** `v` with the chosen decimals (or `digits`): "-0.5000", never "-0.0000"; "NaN" when not a number. */
    number: (v, digits = defaultDigits()) => fixed(v, digits),
    /** A term of a sum: "+ 2.0000", "− 2.0000" (U+2212). */
    signed: (v, digits = defaultDigits()) => signed(v, digits),
    /** Scientific notation with `decimals` in the mantissa: "1.2e-5"; 0 is "0". */
    scientific: (v, decimals = 1) => scientific(v, decimals),
    /** An angle given in radians, in the chosen unit: "30.00°", "0.5236 rad", "1.000e-8 rad". */
    angle(radians, digits) {
      const a = angleValue(radians, digits);
      const n = a.small ? scientific(a.value, SMALL_ANGLE_DECIMALS) : fixed(a.value, a.digits);
      return deg() ? `${n}°` : `${n} rad`;
    },
    /** Radians as a number in the chosen unit (for fields). */
    toUnit: (radians) => (deg() ? toDegrees(radians) : radians),
    /** A number in the chosen unit (typed in a field) as radians. */
    fromUnit: (value) => (deg() ? toRadians(value) : value),
    /** The chosen unit: "rad" or "°". */
    unitLabel: () => (deg() ? '°' : 'rad'),
    /** A quaternion [w, x, y, z] listed in the chosen order: "(1.0000, 0.0000, 0.0000, 0.0000)". */
    quaternion: (q, digits = defaultDigits()) => `(${ordered(q).map((c) => fixed(c, digits)).join(', ')})`,
    /** The chosen component order: "(w, x, y, z)" or "(x, y, z, w)". */
    orderLabel: () => `(${names().join(', ')})`,
    /**
     * A quaternion [w, x, y, z] in the chosen order, which it names when that is not the
     * lecture's (w, x, y, z): "(1.0000, 0.0000, 0.0000, 0.0000)" or "(0, 0, 0, 1) as (x, y, z, w)".
     */
    labeledQuaternion: (q, digits = defaultDigits()) => `(${ordered(q).map((c) => fixed(c, digits)).join(', ')})${get().order === 'wxyz' ? '' : ` as (${names().join(', ')})`}`,
    /** The component names in the chosen order: ['w', 'x', 'y', 'z'] or ['x', 'y', 'z', 'w']. */
    componentNames: names,
    /** [w, x, y, z] reordered to the chosen order (a new array). */
    ordered,
    /** A vector (any length): "(1.0000, -2.0000, 0.0000)". */
    vector: (v, digits = defaultDigits()) => `(${Array.from(v, (c) => fixed(c, digits)).join(', ')})`,
    /** "2.0000 + 1.0000i", "2.0000 − 1.0000i" (U+2212). */
    complex: (re, im, digits = defaultDigits()) => `${fixed(re, digits)} ${signed(im, digits)}i`,
    /** The chosen decimals (settings `digits`, 0 to 10). */
    digits: defaultDigits,
    /** 0 decimals when every value is an integer, else `digits`. */
    digitsFor: (values, digits = defaultDigits()) => digitsFor(values, digits),
    /** The same formatter with some settings fixed: `f.with({ angleUnit: 'deg' }).angle(x)`. */
    with: (changes) => createFormat(settings, { ...overrides, ...changes }),
    tex,
  };

  // The names the scenes use today (kept until every scene uses the names above).
  const legacy = {
    /** @deprecated `f.number`. */
    fmt: f.number,
    /** @deprecated `f.angle` (or `f.with({ angleUnit }).angle`), which also writes tiny angles in scientific notation. */
    formatAngle: (radians, unit = get().angleUnit) => (unit === 'deg' ? `${fixed(toDegrees(radians), 2)}°` : `${fixed(radians, defaultDigits())} rad`),
    /** @deprecated `f.toUnit`. */
    toUnit: (radians, unit = get().angleUnit) => (unit === 'deg' ? toDegrees(radians) : radians),
    /** @deprecated `f.fromUnit`. */
    fromUnit: (value, unit = get().angleUnit) => (unit === 'deg' ? toRadians(value) : value),
    /** @deprecated `f.quaternion` (or `f.with({ order }).quaternion`). */
    formatQuaternion: (wxyz, order = get().order) => `(${orderedBy(wxyz, order).map((c) => fixed(c, defaultDigits())).join(', ')})`,
    /** @deprecated `f.orderLabel`. */
    orderLabel: (order = get().order) => `(${namesOf(order).join(', ')})`,
    /** @deprecated `f.vector`. */
    formatVector: (v) => f.vector(v),
    /** @deprecated `f.complex`, which writes the minus between the terms as U+2212. */
    formatComplex: (re, im) => `${fixed(re, defaultDigits())} ${im < 0 && fixed(im, defaultDigits()) !== fixed(0, defaultDigits()) ? '-' : '+'} ${fixed(Math.abs(im), defaultDigits())}i`,
  };
  return { ...f, ...legacy };
}
