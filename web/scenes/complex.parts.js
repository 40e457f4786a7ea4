// The complex-numbers scene's texts and formulas (web/scenes/complex.js): the readouts that
// are sentences and the lecture's formulas with the numbers substituted, all formatted by the
// scene's `f` (lib/format.js) from the core's named readouts.

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** A whole number as superscript digits: 12 -> "¹²". */
const superscript = (n) => String(n).replace(/\d/g, (d) => SUPERSCRIPT[d]);

/** "r1 = 2.2361, θ1 = 0.4636 rad", or undefined for the zero vector. */
export const polar = (f, name, [r, theta]) => (r > 0 ? `${name.r} = ${f.number(r)}, ${name.t} = ${f.angle(theta)}` : `${name.r} = 0, ${name.t} undefined (the zero vector has no direction)`);

/** θ1 + θ2 against arg(z1 z2), which can differ by a whole turn. */
export function anglesAdd(r, f) {
  if (!(r.polar1[0] > 0 && r.polar2[0] > 0)) return 'undefined: z1 or z2 is 0, which has no angle (the product is 0)';
  const arg = r.polarProduct[1];
  const wrap = Math.abs(r.thetaSum - arg) > 1e-9 ? ` (= θ1 + θ2 ${r.thetaSum > arg ? '−' : '+'} 2π, the same direction)` : '';
  return `θ1 + θ2 = ${f.angle(r.polar1[1])} + ${f.angle(r.polar2[1])} = ${f.angle(r.thetaSum)}; arg(z1 z2) = ${f.angle(arg)}${wrap}`;
}

/** z1 before its turns by i, and i to the number of turns. */
export function timesIText(r, f) {
  if (!(r.turns > 0)) return 'press “Multiply z1 by i”: each press turns z1 by a quarter turn';
  const n = superscript(r.turns);
  return `z1 = (${f.complex(...r.before)}) × i${n}, and i${n} = ${f.complex(...r.iPower)}: turned by ${f.angle(r.turnAngle)}, length unchanged`;
}

/** Decimals of the formulas' numbers, at most (fewer when the settings say so): the lines stay short. */
const FORMULA_DIGITS = 3;
/**
 * The formulas' numbers: at most FORMULA_DIGITS decimals (fewer when the settings say so), and
 * none for a whole number ("2 + 1i"), so the lines stay short. `n(v)`, `c(re, im)`, `angle(a)`.
 */
function short(f) {
  const digits = (values) => f.digitsFor(values, Math.min(FORMULA_DIGITS, f.digits()));
  return {
    n: (v) => f.tex.number(v, digits([v])),
    c: (re, im) => f.tex.complex(re, im, digits([re, im])),
    signed: (v) => f.tex.signed(v, digits([v])),
    angle: (a) => f.tex.angle(a, f.unitLabel() === 'rad' ? Math.min(FORMULA_DIGITS, f.digits()) : undefined),
  };
}

/**
 * The lecture's Number Sets, as text (KaTeX's MathML writes \mathbb{N} as a plain N in
 * Chromium, so the double-struck letters are Unicode text).
 */
export const NUMBER_SETS = 'ℕ ⊂ ℤ ⊂ ℚ ⊂ ℝ ⊂ ℂ, then the quaternions ℍ';

/** The imaginary unit, i² = −1 from the core's product (0, 1)(0, 1) (TeX). */
export function unitTex(r, f) {
  const t = f.tex;
  const d = f.digitsFor(r.iSquared);
  return `i = (0, 1),\\quad i^2 = (0, 1)(0, 1) = ${t.vector(r.iSquared, d)} = ${t.number(r.iSquared[0], d)}`;
}

/** The lecture's four operations and the conjugate, with the numbers substituted (TeX). */
export function operationsTex(r, f) {
  const t = short(f);
  const [a, b] = r.z1;
  const [c, d] = r.z2;
  const { ac, bd, ad, bc, denominator, realTop, imagTop } = r.terms;
  const frac = (top, bottom) => `\\frac{${t.n(top)}}{${bottom}}`;
  const quotient = r.quotient
    ? `= ${frac(realTop, t.n(denominator))} + ${frac(imagTop, t.n(denominator))}i = ${t.c(...r.quotient)}`
    : `= ${frac(realTop, 0)} + ${frac(imagTop, 0)}i:\\ \\text{undefined, } c^2 + d^2 = 0`;
  return [
    '\\begin{aligned}',
    `&z_1 = a + bi = ${t.c(a, b)},\\ z_2 = c + di = ${t.c(c, d)} \\\\[2pt]`,
    `&z_1 + z_2 = (a + c) + (b + d)i = ${t.c(...r.sum)} \\\\`,
    `&z_1 - z_2 = (a - c) + (b - d)i = ${t.c(...r.difference)} \\\\`,
    '&z_1 z_2 = (ac - bd) + (ad + bc)i \\\\',
    `&\\quad = (${t.n(ac)} ${t.signed(-bd)}) + (${t.n(ad)} ${t.signed(bc)})i = ${t.c(...r.product)} \\\\`,
    '&z_1 \\div z_2 = \\frac{ac + bd}{c^2 + d^2} + \\frac{bc - ad}{c^2 + d^2}i \\\\',
    `&\\quad ${quotient} \\\\[2pt]`,
    `&z_1^* = a - bi = ${t.c(...r.conjugate)},\\ z_1 z_1^* = a^2 + b^2 = ${t.n(r.abs1Squared)}`,
    '\\end{aligned}',
  ].join('\n');
}

/**
 * The geometric view (TeX): scalar multiplication k(a + bi) = ka + kbi, with z1 as its length r1
 * times the unit complex number of its direction; the product in polar form (the lengths
 * multiply, the angles add) and the quotient (the lengths divide, the angles subtract).
 */
export function polarTex(r, f) {
  const t = short(f);
  const [r1] = r.polar1;
  const [r2] = r.polar2;
  const theta = t.angle(r.thetaSum);
  const difference = t.angle(r.thetaDifference);
  const quotient =
    r.r1OverR2 === null || !r.quotient
      ? ['&\\quad r_2 = 0:\\ \\text{undefined}']
      : [`&\\quad r_1 / r_2 = ${t.n(r1)} / ${t.n(r2)} = ${t.n(r.r1OverR2)} \\\\`, `&\\quad \\theta_1 - \\theta_2 = ${difference} \\\\`, `&\\quad z_1 / z_2 = ${t.c(...r.quotient)}`];
  return [
    '\\begin{aligned}',
    '&k(a + bi) = ka + kbi,\\quad |kz| = |k|\\,|z| \\\\',
    '&\\quad z_1 = r_1 \\cdot (\\cos\\theta_1 + i\\sin\\theta_1) \\\\',
    `&\\quad = ${t.n(r1)} \\cdot (${t.c(...r.unit1)}) = ${t.c(...r.z1)} \\\\[2pt]`,
    '&z_1 z_2 = r_1 r_2 [\\cos(\\theta_1 + \\theta_2) + i\\sin(\\theta_1 + \\theta_2)] \\\\',
    `&\\quad r_1 r_2 = ${t.n(r1)} \\cdot ${t.n(r2)} = ${t.n(r.r1r2)} \\\\`,
    `&\\quad \\theta_1 + \\theta_2 = ${theta}:\\ z_1 z_2 = ${t.c(...r.product)} \\\\[2pt]`,
    '&\\tfrac{z_1}{z_2} = \\tfrac{r_1}{r_2} [\\cos(\\theta_1 - \\theta_2) + i\\sin(\\theta_1 - \\theta_2)] \\\\',
    ...quotient,
    '\\end{aligned}',
  ].join('\n');
}
