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

/** The lecture's four operations with the numbers substituted (TeX). */
export function operationsTex(r, f) {
  const t = f.tex;
  const [a, b] = r.z1;
  const [c, d] = r.z2;
  const { ac, bd, ad, bc, denominator, realTop, imagTop } = r.terms;
  const frac = (top, bottom) => `\\frac{${t.number(top)}}{${bottom}}`;
  const quotient = r.quotient
    ? `= ${frac(realTop, t.number(denominator))} + ${frac(imagTop, t.number(denominator))}i \\\\ &\\quad = ${t.complex(...r.quotient)}`
    : `= ${frac(realTop, 0)} + ${frac(imagTop, 0)}i:\\ \\text{undefined, } c^2 + d^2 = 0`;
  return [
    '\\begin{aligned}',
    `&z_1 = a + bi = ${t.complex(a, b)}, \\quad z_2 = c + di = ${t.complex(c, d)} \\\\[6pt]`,
    '&(a + bi) + (c + di) = (a + c) + (b + d)i \\\\',
    `&\\quad = (${t.number(a)} ${t.signed(c)}) + (${t.number(b)} ${t.signed(d)})i = ${t.complex(...r.sum)} \\\\[6pt]`,
    '&(a + bi) - (c + di) = (a - c) + (b - d)i \\\\',
    `&\\quad = (${t.number(a)} ${t.signed(-c)}) + (${t.number(b)} ${t.signed(-d)})i = ${t.complex(...r.difference)} \\\\[6pt]`,
    '&(a + bi) * (c + di) = (ac - bd) + (ad + bc)i \\\\',
    `&\\quad = (${t.number(ac)} ${t.signed(-bd)}) + (${t.number(ad)} ${t.signed(bc)})i \\\\ &\\quad = ${t.complex(...r.product)} \\\\[6pt]`,
    '&(a + bi) \\div (c + di) = \\frac{ac + bd}{c^2 + d^2} + \\frac{bc - ad}{c^2 + d^2}i \\\\',
    `&\\quad ${quotient}`,
    '\\end{aligned}',
  ].join('\n');
}

/** The product in polar form: the lengths multiply, the angles add (TeX). */
export function polarTex(r, f) {
  const t = f.tex;
  const t2 = t.angle(r.polar2[1]);
  const sum = `${t.angle(r.polar1[1])} ${t2.startsWith('-') ? `- ${t2.slice(1)}` : `+ ${t2}`}`;
  const theta = t.angle(r.thetaSum);
  return [
    '\\begin{aligned}',
    '&z_1 z_2 = r_1 r_2 [\\cos(\\theta_1 + \\theta_2) + i\\sin(\\theta_1 + \\theta_2)] \\\\',
    `&\\quad r_1 r_2 = ${t.number(r.polar1[0])} \\cdot ${t.number(r.polar2[0])} = ${t.number(r.r1r2)} \\\\`,
    `&\\quad \\theta_1 + \\theta_2 = ${sum} = ${theta} \\\\`,
    `&\\quad z_1 z_2 = ${t.number(r.r1r2)}\\,[\\cos(${theta}) + i\\sin(${theta})] \\\\ &\\quad = ${t.complex(...r.product)}`,
    '\\end{aligned}',
  ].join('\n');
}
