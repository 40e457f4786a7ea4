// Unit tests of web/lib/format.js, the one formatting module of the readouts (text) and the
// formulas (TeX). No browser, no WASM: the module is pure. Every expected string is worked out
// by hand from the rules in the module's header (the decimals of π, π/6 and 1/√2 are from
// their known expansions), not produced by running the code.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import * as format from '../../web/lib/format.js';
import * as formula from '../../web/lib/formula.js';

const { createFormat, fixed, texFixed, scientific, texScientific, signed, realMinus, digitsFor, rowsOf, texNumber, texSigned, texMatrix, MINUS } = format;

/** A settings object as settings.js gives one: only `get()` is read. */
function settingsOf(values = {}) {
  let current = { order: 'wxyz', angleUnit: 'rad', digits: 4, lecture: false, ...values };
  return {
    get: () => Object.freeze({ ...current }),
    set: (changes) => {
      current = { ...current, ...changes };
    },
  };
}
const formatOf = (values) => createFormat(settingsOf(values));

const RAD = formatOf({ angleUnit: 'rad' });
const DEG = formatOf({ angleUnit: 'deg' });

/** |actual - expected| <= tolerance, with the numbers in the message. */
function near(actual, expected, tolerance, what) {
  assert.ok(Math.abs(actual - expected) <= tolerance, `${what}: ${actual} is not within ${tolerance} of ${expected}`);
}

test('the minus between terms is U+2212', () => {
  assert.equal(MINUS, '\u2212');
});

test('fixed rounds to the decimals, never writes -0, and spells out values that are not finite', () => {
  assert.equal(fixed(Math.PI, 4), '3.1416'); // 3.14159 -> 3.1416
  assert.equal(fixed(-0, 4), '0.0000');
  assert.equal(fixed(-0.00004, 4), '0.0000'); // toFixed gives "-0.0000"
  assert.equal(fixed(-0.4, 0), '0'); // toFixed gives "-0"
  assert.equal(fixed(2.5, 0), '3'); // ties go away from zero
  assert.equal(fixed(-2.5, 0), '-3');
  assert.equal(fixed(1 / 3, 10), '0.3333333333');
  assert.equal(fixed(NaN, 4), 'NaN');
  assert.equal(fixed(Infinity, 4), 'Infinity');
  assert.equal(fixed(-Infinity, 4), '-Infinity');
});

test('texFixed has the digits of fixed and writes \\text{?} for values that are not finite', () => {
  assert.equal(texFixed(-0.5, 2), '-0.50');
  assert.equal(texFixed(-0, 3), '0.000');
  assert.equal(texFixed(NaN, 3), '\\text{?}');
  assert.equal(texFixed(Infinity, 3), '\\text{?}');
  assert.equal(texFixed(-Infinity, 3), '\\text{?}');
});

test('f.number uses the settings digits (4, 0 and 10) unless a call gives its own', () => {
  assert.equal(formatOf({ digits: 4 }).number(Math.PI), '3.1416');
  assert.equal(formatOf({ digits: 0 }).number(Math.PI), '3');
  assert.equal(formatOf({ digits: 10 }).number(Math.PI), '3.1415926536'); // 3.14159265358979 -> ...536
  assert.equal(formatOf({ digits: 10 }).number(Math.PI, 2), '3.14');
  assert.equal(formatOf({ digits: 4 }).number(-0), '0.0000');
  assert.equal(formatOf({ digits: 4 }).number(-0.00001), '0.0000');
  assert.equal(formatOf({ digits: 4 }).number(-0.5), '-0.5000'); // ASCII hyphen-minus: it can be typed back
  assert.equal(formatOf({ digits: 4 }).number(NaN), 'NaN');
  assert.equal(formatOf({ digits: 4 }).number(-Infinity), '-Infinity');
});

test('f.tex.number has the same digits as f.number and \\text{?} for NaN and Infinity', () => {
  assert.equal(formatOf({ digits: 4 }).tex.number(Math.PI), '3.1416');
  assert.equal(formatOf({ digits: 0 }).tex.number(Math.PI), '3');
  assert.equal(formatOf({ digits: 10 }).tex.number(-Math.PI), '-3.1415926536');
  assert.equal(formatOf({ digits: 4 }).tex.number(-0), '0.0000');
  assert.equal(formatOf({ digits: 4 }).tex.number(NaN), '\\text{?}');
  assert.equal(formatOf({ digits: 4 }).tex.number(Infinity), '\\text{?}');
});

test('the settings are read at every call, not when the formatter is made', () => {
  const settings = settingsOf({ digits: 4, order: 'wxyz', angleUnit: 'rad' });
  const f = createFormat(settings);
  assert.equal(f.number(0.5), '0.5000');
  settings.set({ digits: 1, order: 'xyzw', angleUnit: 'deg' });
  assert.equal(f.number(0.5), '0.5');
  assert.equal(f.quaternion([1, 2, 3, 4]), '(2.0, 3.0, 4.0, 1.0)');
  assert.equal(f.angle(Math.PI / 2), '90.00°');
});

test('f.signed puts a U+2212 minus or a plus before the magnitude; a value that rounds to 0 is "+ 0"', () => {
  const f = formatOf({ digits: 4 });
  assert.equal(f.signed(2), '+ 2.0000');
  assert.equal(f.signed(-2), '\u2212 2.0000');
  assert.equal(f.signed(-0), '+ 0.0000');
  assert.equal(f.signed(-0.00001), '+ 0.0000');
  assert.equal(f.signed(-2.4, 0), '\u2212 2');
  assert.equal(formatOf({ digits: 0 }).signed(-0.4), '+ 0');
  assert.equal(formatOf({ digits: 10 }).signed(-1 / 3), '\u2212 0.3333333333');
  assert.equal(signed(-1.25, 1), '\u2212 1.3'); // 1.25 is exact in binary: the tie goes up
});

test('f.tex.signed writes the sign as TeX "-" (typeset as a minus) with the same digits', () => {
  const f = formatOf({ digits: 4 });
  assert.equal(f.tex.signed(2), '+ 2.0000');
  assert.equal(f.tex.signed(-2), '- 2.0000');
  assert.equal(f.tex.signed(-0.00001), '+ 0.0000');
  assert.equal(f.tex.signed(2, 1), '+ 2.0');
  assert.equal(formatOf({ digits: 0 }).tex.signed(-2.4), '- 2');
  assert.equal(formatOf({ digits: 10 }).tex.signed(-1 / 3), '- 0.3333333333');
});

test('f.scientific writes a mantissa with 1 decimal (or the given decimals) and the exponent; 0 and -0 are "0"', () => {
  const f = formatOf({ digits: 4 });
  assert.equal(f.scientific(0.000012), '1.2e-5');
  assert.equal(f.scientific(-0.000012), '-1.2e-5');
  assert.equal(f.scientific(123456, 2), '1.23e+5');
  assert.equal(f.scientific(9.96e-6), '1.0e-5'); // 9.96 rounds up to 10.0, the exponent carries
  assert.equal(f.scientific(0), '0');
  assert.equal(f.scientific(-0), '0');
  assert.equal(f.scientific(NaN), 'NaN');
  assert.equal(f.scientific(Infinity), 'Infinity');
  assert.equal(scientific(1.1e-16), '1.1e-16');
});

test('f.tex.scientific is "m \\times 10^{e}" with the same mantissa as the text', () => {
  const f = formatOf({ digits: 4 });
  assert.equal(f.tex.scientific(0.000012), '1.2 \\times 10^{-5}');
  assert.equal(f.tex.scientific(-0.000012), '-1.2 \\times 10^{-5}');
  assert.equal(f.tex.scientific(123456, 2), '1.23 \\times 10^{5}');
  assert.equal(f.tex.scientific(9.96e-6), '1.0 \\times 10^{-5}');
  assert.equal(f.tex.scientific(0), '0');
  assert.equal(f.tex.scientific(NaN), '\\text{?}');
  assert.equal(texScientific(1.1e-16), '1.1 \\times 10^{-16}');
});

test('f.angle shows radians with the settings digits and degrees with 2 decimals', () => {
  // π/6 = 0.52359877559829887 rad = 30°.
  assert.equal(RAD.angle(Math.PI / 6), '0.5236 rad');
  assert.equal(DEG.angle(Math.PI / 6), '30.00°');
  assert.equal(formatOf({ angleUnit: 'rad', digits: 0 }).angle(Math.PI / 6), '1 rad');
  assert.equal(formatOf({ angleUnit: 'rad', digits: 10 }).angle(Math.PI / 6), '0.5235987756 rad');
  assert.equal(formatOf({ angleUnit: 'deg', digits: 0 }).angle(Math.PI / 6), '30.00°');
  assert.equal(formatOf({ angleUnit: 'deg', digits: 10 }).angle(Math.PI / 6), '30.00°');
  assert.equal(DEG.angle(Math.PI / 6, 1), '30.0°');
  assert.equal(RAD.angle(Math.PI / 6, 2), '0.52 rad');
  assert.equal(DEG.angle(-Math.PI / 2), '-90.00°');
  assert.equal(RAD.angle(0), '0.0000 rad');
  assert.equal(RAD.angle(-0), '0.0000 rad');
  assert.equal(DEG.angle(0), '0.00°');
});

test('f.tex.angle is 30.00^\\circ or 0.5236\\ \\text{rad}: the digits of f.angle', () => {
  assert.equal(RAD.tex.angle(Math.PI / 6), '0.5236\\ \\text{rad}');
  assert.equal(DEG.tex.angle(Math.PI / 6), '30.00^\\circ');
  assert.equal(formatOf({ angleUnit: 'rad', digits: 0 }).tex.angle(Math.PI / 6), '1\\ \\text{rad}');
  assert.equal(formatOf({ angleUnit: 'rad', digits: 10 }).tex.angle(Math.PI / 6), '0.5235987756\\ \\text{rad}');
  assert.equal(formatOf({ angleUnit: 'deg', digits: 10 }).tex.angle(Math.PI / 6), '30.00^\\circ');
  assert.equal(DEG.tex.angle(-Math.PI / 2), '-90.00^\\circ');
  assert.equal(DEG.tex.angle(Math.PI / 6, 1), '30.0^\\circ');
});

test('an angle with 0 < |value| < 1e-3 in the shown unit goes to scientific notation with 3 decimals', () => {
  assert.equal(RAD.angle(1e-8), '1.000e-8 rad');
  assert.equal(RAD.angle(-1e-8), '-1.000e-8 rad');
  // 1e-8 rad = 1e-8 · 57.29577951° = 5.729577951e-7°.
  assert.equal(DEG.angle(1e-8), '5.730e-7°');
  // 5e-4 rad is small in radians, but 0.028648° is not small in degrees.
  assert.equal(RAD.angle(5e-4), '5.000e-4 rad');
  assert.equal(DEG.angle(5e-4), '0.03°');
  // 1e-3 itself is not below the threshold; 9.999e-4 is.
  assert.equal(RAD.angle(1e-3), '0.0010 rad');
  assert.equal(RAD.angle(9.999e-4), '9.999e-4 rad');
  // The switch does not depend on the digits.
  assert.equal(formatOf({ angleUnit: 'rad', digits: 10 }).angle(1e-8), '1.000e-8 rad');
  assert.equal(formatOf({ angleUnit: 'rad', digits: 0 }).angle(1e-8), '1.000e-8 rad');
});

test('f.tex.angle switches to scientific at the same values, with {}^\\circ so there is no double superscript', () => {
  assert.equal(RAD.tex.angle(1e-8), '1.000 \\times 10^{-8}\\ \\text{rad}');
  assert.equal(DEG.tex.angle(1e-8), '5.730 \\times 10^{-7}{}^\\circ');
  assert.equal(RAD.tex.angle(5e-4), '5.000 \\times 10^{-4}\\ \\text{rad}');
  assert.equal(DEG.tex.angle(5e-4), '0.03^\\circ');
  assert.equal(RAD.tex.angle(1e-3), '0.0010\\ \\text{rad}');
});

test('angles that are not finite read NaN or Infinity in text and \\text{?} in TeX', () => {
  assert.equal(RAD.angle(NaN), 'NaN rad');
  assert.equal(DEG.angle(Infinity), 'Infinity°');
  assert.equal(RAD.tex.angle(NaN), '\\text{?}\\ \\text{rad}');
  assert.equal(DEG.tex.angle(-Infinity), '\\text{?}^\\circ');
});

test('toUnit and fromUnit convert between radians and the chosen unit; unitLabel names it', () => {
  near(DEG.toUnit(Math.PI), 180, 1e-12, 'π rad in degrees');
  near(DEG.toUnit(Math.PI / 6), 30, 1e-12, 'π/6 rad in degrees');
  near(DEG.fromUnit(90), Math.PI / 2, 1e-15, '90° in radians');
  assert.equal(RAD.toUnit(0.25), 0.25);
  assert.equal(RAD.fromUnit(0.25), 0.25);
  assert.equal(RAD.unitLabel(), 'rad');
  assert.equal(DEG.unitLabel(), '°');
  assert.equal(RAD.tex.unitLabel(), '\\text{rad}');
  assert.equal(DEG.tex.unitLabel(), '{}^\\circ');
});

test('f.quaternion lists [w, x, y, z] in the chosen order, with the settings digits', () => {
  const q = [1, 2, 3, 4];
  assert.equal(formatOf({ order: 'wxyz' }).quaternion(q), '(1.0000, 2.0000, 3.0000, 4.0000)');
  assert.equal(formatOf({ order: 'xyzw' }).quaternion(q), '(2.0000, 3.0000, 4.0000, 1.0000)');
  assert.equal(formatOf({ order: 'xyzw', digits: 0 }).quaternion(q), '(2, 3, 4, 1)');
  assert.equal(formatOf({ order: 'wxyz' }).quaternion(q, 1), '(1.0, 2.0, 3.0, 4.0)');
  // 1/√2 = 0.70710678118654752.
  assert.equal(formatOf({ order: 'xyzw', digits: 10 }).quaternion([Math.SQRT1_2, 0, 0, Math.SQRT1_2]), '(0.0000000000, 0.0000000000, 0.7071067812, 0.7071067812)');
  assert.equal(formatOf({ order: 'wxyz' }).quaternion([-0, -0.00001, 0.5, -0.5]), '(0.0000, 0.0000, 0.5000, -0.5000)');
  assert.equal(formatOf({ order: 'wxyz' }).quaternion(new Float64Array([1, 0, 0, NaN])), '(1.0000, 0.0000, 0.0000, NaN)');
});

test('f.tex.quaternion is the same tuple in TeX', () => {
  const q = [1, 2, 3, -4];
  assert.equal(formatOf({ order: 'wxyz' }).tex.quaternion(q), '(1.0000,\\ 2.0000,\\ 3.0000,\\ -4.0000)');
  assert.equal(formatOf({ order: 'xyzw' }).tex.quaternion(q), '(2.0000,\\ 3.0000,\\ -4.0000,\\ 1.0000)');
  assert.equal(formatOf({ order: 'xyzw', digits: 0 }).tex.quaternion(q), '(2,\\ 3,\\ -4,\\ 1)');
  assert.equal(formatOf({ order: 'wxyz' }).tex.quaternion([NaN, 0, 0, 0], 1), '(\\text{?},\\ 0.0,\\ 0.0,\\ 0.0)');
});

test('orderLabel, componentNames and ordered follow the chosen order', () => {
  const wxyz = formatOf({ order: 'wxyz' });
  const xyzw = formatOf({ order: 'xyzw' });
  assert.equal(wxyz.orderLabel(), '(w, x, y, z)');
  assert.equal(xyzw.orderLabel(), '(x, y, z, w)');
  assert.equal(wxyz.tex.orderLabel(), '(w,\\ x,\\ y,\\ z)');
  assert.equal(xyzw.tex.orderLabel(), '(x,\\ y,\\ z,\\ w)');
  assert.deepEqual(wxyz.componentNames(), ['w', 'x', 'y', 'z']);
  assert.deepEqual(xyzw.componentNames(), ['x', 'y', 'z', 'w']);
  const q = [1, 2, 3, 4];
  assert.deepEqual(xyzw.ordered(q), [2, 3, 4, 1]);
  assert.deepEqual(wxyz.ordered(q), [1, 2, 3, 4]);
  assert.notEqual(wxyz.ordered(q), q, 'a new array, so the caller may change it');
  assert.deepEqual(xyzw.ordered(new Float64Array([1, 2, 3, 4])), [2, 3, 4, 1]);
});

test('f.vector lists any number of components; f.tex.vector is its twin', () => {
  const f = formatOf({ digits: 4 });
  assert.equal(f.vector([1, -2, 0.5]), '(1.0000, -2.0000, 0.5000)');
  assert.equal(f.vector(new Float64Array([-0, 0.25])), '(0.0000, 0.2500)');
  assert.equal(f.vector([1, -2, 0.5], 0), '(1, -2, 1)'); // 0.5 -> 1: the tie goes away from zero
  assert.equal(f.tex.vector([1, -2, 0.5]), '(1.0000,\\ -2.0000,\\ 0.5000)');
  assert.equal(formatOf({ digits: 10 }).tex.vector([1 / 3]), '(0.3333333333)');
});

test('f.complex writes "a + bi" or "a − bi" (U+2212); f.tex.complex writes "a - bi"', () => {
  const f = formatOf({ digits: 4 });
  assert.equal(f.complex(2, 1), '2.0000 + 1.0000i');
  assert.equal(f.complex(2, -1), '2.0000 \u2212 1.0000i');
  assert.equal(f.complex(-2, -0), '-2.0000 + 0.0000i');
  assert.equal(f.complex(-0.00001, -0.00001), '0.0000 + 0.0000i');
  assert.equal(f.complex(2.4, -1.6, 0), '2 \u2212 2i');
  assert.equal(formatOf({ digits: 10 }).complex(1 / 3, -1 / 3), '0.3333333333 \u2212 0.3333333333i');
  assert.equal(f.tex.complex(2, 1), '2.0000 + 1.0000i');
  assert.equal(f.tex.complex(2, -1), '2.0000 - 1.0000i');
  assert.equal(f.tex.complex(2.4, -1.6, 0), '2 - 2i');
  assert.equal(f.tex.complex(NaN, 1, 1), '\\text{?} + 1.0i');
});

test('f.tex.matrix writes rows with the settings digits (or its own) in a bmatrix (or another kind)', () => {
  const rows = [
    [1, 0],
    [-0, -1],
  ];
  assert.equal(formatOf({ digits: 1 }).tex.matrix(rows), '\\begin{bmatrix} 1.0 & 0.0 \\\\ 0.0 & -1.0 \\end{bmatrix}');
  assert.equal(formatOf({ digits: 4 }).tex.matrix(rows, 0, 'pmatrix'), '\\begin{pmatrix} 1 & 0 \\\\ 0 & -1 \\end{pmatrix}');
  assert.equal(formatOf({ digits: 4 }).tex.matrix([new Float64Array([0.5])]), '\\begin{bmatrix} 0.5000 \\end{bmatrix}');
});

test('every TeX twin carries the same digits as its text, for digits 0 to 10 and both units', () => {
  const values = [0, -0, 1, -1, Math.PI, -Math.PI / 7, 1 / 3, 2 ** 20 + 0.5, -0.00004];
  for (let digits = 0; digits <= 10; digits += 1) {
    for (const angleUnit of ['rad', 'deg']) {
      const f = formatOf({ digits, angleUnit, order: 'xyzw' });
      for (const v of values) {
        assert.equal(f.tex.number(v), f.number(v), `number ${v}, ${digits} digits`);
        assert.equal(f.tex.signed(v), f.signed(v).replace(MINUS, '-'), `signed ${v}, ${digits} digits`);
        const textAngle = f.angle(v).replace(/( rad|°)$/, '');
        const texAngle = f.tex.angle(v).replace(/(\\ \\text\{rad\}|\^\\circ|\{\}\^\\circ)$/, '');
        if (textAngle.includes('e')) {
          const [m, e] = textAngle.split('e');
          assert.equal(texAngle, `${m} \\times 10^{${Number(e)}}`, `angle ${v}, ${angleUnit}, ${digits} digits`);
        } else {
          assert.equal(texAngle, textAngle, `angle ${v}, ${angleUnit}, ${digits} digits`);
        }
      }
      const q = [values[4], values[5], values[6], values[8]];
      assert.equal(f.tex.quaternion(q).replace(/,\\ /g, ', '), f.quaternion(q), `quaternion, ${digits} digits`);
      assert.equal(f.tex.vector(q).replace(/,\\ /g, ', '), f.vector(q), `vector, ${digits} digits`);
      assert.equal(f.tex.complex(values[4], values[5]), f.complex(values[4], values[5]).replace(MINUS, '-'), `complex, ${digits} digits`);
    }
  }
});

test('f.with fixes some settings for one formatter and leaves the original as it was', () => {
  const f = formatOf({ angleUnit: 'rad', order: 'wxyz', digits: 4 });
  const card = f.with({ angleUnit: 'deg' });
  assert.equal(card.angle(Math.PI / 2), '90.00°');
  assert.equal(f.angle(Math.PI / 2), '1.5708 rad'); // π/2 = 1.57079...
  assert.equal(card.with({ order: 'xyzw' }).quaternion([1, 2, 3, 4], 0), '(2, 3, 4, 1)');
  assert.equal(card.with({ order: 'xyzw' }).angle(Math.PI), '180.00°', 'a second with keeps the first one’s unit');
});

test('digitsFor gives 0 decimals when every value is an integer, else the digits', () => {
  assert.equal(digitsFor([0, 1, -2, 3], 4), 0);
  assert.equal(digitsFor([0, 1, -2, 3 + 1e-12], 4), 0);
  assert.equal(digitsFor([0, 1, 0.5], 4), 4);
  assert.equal(formatOf({ digits: 3 }).digitsFor([0.5]), 3);
});

test('rowsOf cuts a flat row-major list into rows', () => {
  assert.deepEqual(rowsOf([1, 2, 3, 4], 2), [
    [1, 2],
    [3, 4],
  ]);
  assert.deepEqual(rowsOf(new Float64Array(16).map((_, i) => i))[3], [12, 13, 14, 15]);
});

test('realMinus turns every hyphen into U+2212', () => {
  assert.equal(realMinus('-k'), '\u2212k');
  assert.equal(realMinus('-1-i'), '\u22121\u2212i');
  assert.equal(realMinus('j'), 'j');
});

test('the old names keep their old output: fmt, formatAngle (no scientific), formatQuaternion, orderLabel, formatVector, formatComplex (hyphen)', () => {
  const f = formatOf({ digits: 4, order: 'wxyz', angleUnit: 'rad' });
  assert.equal(f.fmt(Math.PI), '3.1416');
  assert.equal(f.fmt(Math.PI, 1), '3.1');
  assert.equal(f.formatAngle(Math.PI / 6), '0.5236 rad');
  assert.equal(f.formatAngle(Math.PI / 6, 'deg'), '30.00°');
  assert.equal(f.formatAngle(1e-8), '0.0000 rad');
  assert.equal(f.formatQuaternion([1, 2, 3, 4]), '(1.0000, 2.0000, 3.0000, 4.0000)');
  assert.equal(f.formatQuaternion([1, 2, 3, 4], 'xyzw'), '(2.0000, 3.0000, 4.0000, 1.0000)');
  assert.equal(f.orderLabel('xyzw'), '(x, y, z, w)');
  assert.equal(f.orderLabel(), '(w, x, y, z)');
  assert.equal(f.formatVector([1, -2, 0]), '(1.0000, -2.0000, 0.0000)');
  assert.equal(f.formatComplex(2, -1), '2.0000 - 1.0000i');
  assert.equal(f.formatComplex(2, -0.00001), '2.0000 + 0.0000i');
  near(f.toUnit(Math.PI, 'deg'), 180, 1e-12, 'toUnit(π, deg)');
  near(f.fromUnit(180, 'deg'), Math.PI, 1e-15, 'fromUnit(180, deg)');
  assert.equal(f.toUnit(0.25), 0.25);
});

test('texNumber, texSigned and texMatrix keep 3 decimals by default and are the functions formula.js exports', () => {
  assert.equal(texNumber(Math.PI), '3.142');
  assert.equal(texNumber(-0.0001), '0.000');
  assert.equal(texNumber(-0.5, 1), '-0.5');
  assert.equal(texNumber(NaN), '\\text{?}');
  assert.equal(texSigned(-2), '- 2.000');
  assert.equal(texSigned(2, 0), '+ 2');
  assert.equal(texSigned(-0.0001), '+ 0.000');
  assert.equal(texMatrix([[1, -1]]), '\\begin{bmatrix} 1.000 & -1.000 \\end{bmatrix}');
  assert.equal(formula.texNumber, texNumber);
  assert.equal(formula.texSigned, texSigned);
  assert.equal(formula.texMatrix, texMatrix);
});

test('labeledQuaternion names the order of a tuple when it is not the lecture\'s (w, x, y, z)', () => {
  // The identity 1 = (1, 0, 0, 0): w = 1 comes last in the order x, y, z, w.
  const one = [1, 0, 0, 0];
  assert.equal(formatOf({ order: 'wxyz', digits: 0 }).tex.labeledQuaternion(one), '(1,\\ 0,\\ 0,\\ 0)');
  assert.equal(formatOf({ order: 'xyzw', digits: 0 }).tex.labeledQuaternion(one), '(0,\\ 0,\\ 0,\\ 1)_{xyzw}');
  assert.equal(formatOf({ order: 'xyzw' }).tex.labeledQuaternion([0.5, 1, 2, 3], 1), '(1.0,\\ 2.0,\\ 3.0,\\ 0.5)_{xyzw}');
  assert.equal(formatOf({ order: 'wxyz' }).labeledQuaternion(one), '(1.0000, 0.0000, 0.0000, 0.0000)');
  assert.equal(formatOf({ order: 'xyzw', digits: 1 }).labeledQuaternion(one), '(0.0, 0.0, 0.0, 1.0) as (x, y, z, w)');
});

test('tex.highlight wraps a part in the highlight colour the stylesheet marks; digits() is the chosen decimals', () => {
  assert.equal(RAD.tex.highlight('x^2'), `\\textcolor{${format.HIGHLIGHT}}{x^2}`);
  assert.equal(format.HIGHLIGHT, 'orange');
  assert.equal(formatOf({ digits: 7 }).digits(), 7);
});
