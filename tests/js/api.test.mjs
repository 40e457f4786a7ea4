// The JS API of the WASM package, tested from Node's built-in runner: `node --test tests/js/`.
//
// Part 1 runs every case of tests/vectors/worked-examples.json (shared with the Rust tests)
// through the JS API. Part 2 tests the documented contract of crate/bindings.rs; the expected
// values there are derived by hand in the comments, not taken from the code.
import fs from 'node:fs';
import test from 'node:test';
import assert from 'node:assert/strict';

import init, {
  initSync,
  Complex,
  Quaternion,
  Matrix4,
  lerp,
  nlerp,
  slerp,
  slerpPower,
} from '../../web/pkg/quaternion_playground.js';

import {
  PI,
  HALF_PI,
  loadWorkedExamples,
  mulberry32,
  randomUnitArray,
  plain,
  assertClose,
  assertRefused,
  matMul,
} from './helpers.mjs';

initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

const S = Math.SQRT1_2; // 1/sqrt 2 = cos(pi/4) = sin(pi/4)

const quat = (a) => new Quaternion(a[0], a[1], a[2], a[3]);
const complex = (a) => new Complex(a[0], a[1]);
const matrix = (m) => Matrix4.fromArray(m);

/** Exact component-wise equality that does not tell 0 from -0 (unlike deepStrictEqual). */
const assertExact = (actual, expected, label = 'exact') => assertClose(actual, expected, 0, label);

const TAIT_BRYAN = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
const PROPER_EULER = ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const ALL_ORDERS = [...TAIT_BRYAN, ...PROPER_EULER].flatMap((o) => [o, `${o}Ex`]);
const isTaitBryan = (order) => TAIT_BRYAN.includes(order.replace(/Ex$/, ''));

const AXIS = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

// ---------------------------------------------------------------------------------------------
// Part 1: the shared table of worked examples
// ---------------------------------------------------------------------------------------------

/** op name -> function from the case's `args` to the API's result (converted by `plain`). */
const DISPATCH = {
  complex_add: ([a, b]) => complex(a).add(complex(b)),
  complex_sub: ([a, b]) => complex(a).sub(complex(b)),
  complex_mul: ([a, b]) => complex(a).mul(complex(b)),
  complex_div: ([a, b]) => complex(a).div(complex(b)),
  complex_conj: ([a]) => complex(a).conj(),
  complex_abs: ([a]) => complex(a).abs(),
  complex_arg: ([a]) => complex(a).arg(),
  complex_from_polar: ([r, theta]) => Complex.fromPolar(r, theta),

  quat_add: ([p, q]) => quat(p).add(quat(q)),
  quat_sub: ([p, q]) => quat(p).sub(quat(q)),
  quat_mul: ([p, q]) => quat(p).mul(quat(q)),
  quat_scale: ([q, s]) => quat(q).scale(s),
  quat_conj: ([q]) => quat(q).conj(),
  quat_norm: ([q]) => quat(q).norm(),
  quat_norm_squared: ([q]) => quat(q).normSquared(),
  quat_inverse: ([q]) => quat(q).inverse(),
  quat_normalize: ([q]) => quat(q).normalize(),
  quat_dot: ([p, q]) => quat(p).dot(quat(q)),
  quat_rotate: ([q, v]) => quat(q).rotate(v[0], v[1], v[2]),
  quat_left_matrix: ([q]) => quat(q).leftMatrix(),
  quat_exp: ([q]) => quat(q).exp(),
  quat_log: ([q]) => quat(q).log(),
  quat_pow: ([q, t]) => quat(q).pow(t),
  quat_to_axis_angle: ([q]) => quat(q).toAxisAngle(),
  quat_to_euler: ([q, order]) => quat(q).toEuler(order),
  quat_is_gimbal_lock: ([q, order]) => quat(q).isGimbalLock(order),

  rotation_axis: ([axis, angle]) => Quaternion.rotationAxis(axis[0], axis[1], axis[2], angle),
  from_euler: ([order, a, b, c]) => Quaternion.fromEuler(order, a, b, c),
  from_matrix: ([m]) => Quaternion.fromMatrix(matrix(m)),

  matrix_rotation_axis: ([axis, angle]) => Matrix4.rotationAxis(axis[0], axis[1], axis[2], angle),
  matrix_rotation_quaternion: ([q]) => Matrix4.rotationQuaternion(quat(q)),
  matrix_transform_point: ([m, p]) => matrix(m).transformPoint(p[0], p[1], p[2]),

  lerp: ([q0, q1, t]) => lerp(quat(q0), quat(q1), t),
  nlerp: ([q0, q1, t]) => nlerp(quat(q0), quat(q1), t),
  slerp: ([q0, q1, t, shortest]) => slerp(quat(q0), quat(q1), t, shortest),
  slerp_power: ([q0, q1, t, shortest]) => slerpPower(quat(q0), quat(q1), t, shortest),

  equals: ([p, q, eps]) => quat(p).equals(quat(q), eps),
  same_rotation: ([p, q, eps]) => quat(p).sameRotation(quat(q), eps),
};

const table = loadWorkedExamples();

test('the worked-examples table has at least 80 cases with unique names', () => {
  assert.ok(Array.isArray(table.cases), 'the table has a `cases` array');
  assert.ok(table.cases.length >= 80, `only ${table.cases.length} cases`);
  const names = table.cases.map((c) => c.name);
  const duplicates = names.filter((n, i) => names.indexOf(n) !== i);
  assert.deepEqual(duplicates, [], 'case names are unique (one test per name)');
});

test('every op of the worked-examples table has a JS dispatcher', () => {
  const missing = [...new Set(table.cases.map((c) => c.op))].filter((op) => !(op in DISPATCH));
  assert.deepEqual(missing, [], 'ops without a dispatcher');
});

for (const c of table.cases) {
  test(c.name, () => {
    const run = DISPATCH[c.op];
    if (typeof run !== 'function') assert.fail(`${c.name}: no JS dispatcher for op "${c.op}"`);
    assert.ok(Array.isArray(c.args), `${c.name}: args is an array`);
    const hasExpected = 'expected' in c;
    const hasError = 'error' in c;
    assert.ok(hasExpected !== hasError, `${c.name}: a case has exactly one of expected / error`);

    if (hasError) {
      assertRefused(() => run(c.args), c.error, c.name);
      return;
    }
    assert.ok(typeof c.tol === 'number' && c.tol >= 0, `${c.name}: tol is a number >= 0`);
    const actual = plain(run(c.args));
    if (typeof c.expected === 'boolean') {
      assert.equal(actual, c.expected, `${c.name}: actual ${actual}, expected ${c.expected}`);
    } else {
      assertClose(actual, c.expected, c.tol, c.name);
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Part 2: the contract, tested from JS
// ---------------------------------------------------------------------------------------------

// --- arguments are borrowed, not consumed ----------------------------------------------------

test('p.mul(q) leaves p and q usable', () => {
  const p = new Quaternion(1, 2, 3, 4);
  const q = new Quaternion(5, 6, 7, 8);
  p.mul(q);
  assertExact(p.toArray(), [1, 2, 3, 4]);
  assertExact([q.w, q.x, q.y, q.z], [5, 6, 7, 8]);
});

test('slerp(p, q, 0.5) and slerpPower, lerp, nlerp leave p and q usable', () => {
  const p = Quaternion.identity();
  const q = new Quaternion(S, 0, 0, S);
  slerp(p, q, 0.5);
  slerpPower(p, q, 0.5);
  lerp(p, q, 0.5);
  nlerp(p, q, 0.5);
  assertExact(p.toArray(), [1, 0, 0, 0]);
  assertExact([q.w, q.x, q.y, q.z], [S, 0, 0, S]);
});

test('Matrix4.rotationQuaternion(q) leaves q usable', () => {
  const q = new Quaternion(0.5, 0.5, 0.5, 0.5);
  Matrix4.rotationQuaternion(q);
  assertExact(q.toArray(), [0.5, 0.5, 0.5, 0.5]);
  assert.equal(q.w, 0.5);
});

test('Quaternion.fromMatrix(m) and m.toQuaternion() leave m usable', () => {
  const entries = [0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1];
  const m = Matrix4.fromArray(entries);
  Quaternion.fromMatrix(m);
  m.toQuaternion();
  assertExact(m.toArray(), entries);
  assert.equal(m.get(1, 0), 1);
});

test('other binary operations leave both arguments usable', () => {
  const p = new Quaternion(1, 2, 3, 4);
  const q = new Quaternion(-1, 0.5, 2, 0);
  p.add(q);
  p.sub(q);
  p.dot(q);
  p.equals(q);
  p.sameRotation(q);
  const a = Matrix4.rotationAxis(0, 0, 1, 1);
  const b = Matrix4.identity();
  a.mul(b);
  const z = new Complex(1, 2);
  const w = new Complex(3, 4);
  z.add(w);
  z.sub(w);
  z.mul(w);
  z.div(w);
  assertExact(p.toArray(), [1, 2, 3, 4]);
  assertExact(q.toArray(), [-1, 0.5, 2, 0]);
  assert.equal(a.get(2, 2), 1);
  assertExact(b.toArray(), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  assertExact([z.re, z.im, w.re, w.im], [1, 2, 3, 4]);
});

test('an object can be passed as both operands (q.mul(q))', () => {
  // (1 + 2i + 3j + 4k)^2 = (1 - 4 - 9 - 16, 2*1*2, 2*1*3, 2*1*4): the vector part commutes with itself.
  const q = new Quaternion(1, 2, 3, 4);
  assertExact(q.mul(q).toArray(), [-28, 4, 6, 8]);
  assertExact(q.toArray(), [1, 2, 3, 4]);
});

// --- complex numbers ---------------------------------------------------------------------------

test('Complex arg is in (-pi, pi]: arg(-1) is pi, also for -1 - 0i (the conjugate of -1)', () => {
  // conj(-1 + 0i) = -1 - 0i, which is the number -1 again; its angle is pi, not -pi.
  assertClose(new Complex(-1, 0).arg(), PI, 0, 'arg(-1 + 0i)');
  assertClose(new Complex(-1, 0).conj().arg(), PI, 0, 'arg(conj(-1))');
  assertClose(new Complex(-1, -0).arg(), PI, 0, 'arg(-1 - 0i)');
});

test('Complex arg of 0 is 0; arg of -i is -pi/2', () => {
  assert.equal(new Complex(0, 0).arg(), 0);
  assertClose(new Complex(0, -1).arg(), -HALF_PI, 1e-15, 'arg(-i)');
});

test('Complex multiplication adds angles and multiplies lengths (polar form)', () => {
  // 2(cos 0.5 + i sin 0.5) * 3(cos 0.25 + i sin 0.25) = 6(cos 0.75 + i sin 0.75).
  const z = Complex.fromPolar(2, 0.5).mul(Complex.fromPolar(3, 0.25));
  assertClose(z.abs(), 6, 1e-14, '|z1 z2|');
  assertClose(z.arg(), 0.75, 1e-15, 'arg(z1 z2)');
  // Quotient: lengths divide, angles subtract: (2/3) at 0.25.
  const w = Complex.fromPolar(2, 0.5).div(Complex.fromPolar(3, 0.25));
  assertClose([w.abs(), w.arg()], [2 / 3, 0.25], 1e-15, 'z1 / z2');
});

// --- quaternion basics -----------------------------------------------------------------------

test('identity, fromScalar, fromVector and neg build the lecture quaternions', () => {
  assertExact(Quaternion.identity().toArray(), [1, 0, 0, 0]);
  assertExact(Quaternion.fromScalar(2.5).toArray(), [2.5, 0, 0, 0]);
  assertExact(Quaternion.fromVector(1, -2, 3).toArray(), [0, 1, -2, 3]);
  assertExact(new Quaternion(1, -2, 3, -4).neg().toArray(), [-1, 2, -3, 4]);
  assertRefused(() => Quaternion.fromScalar(NaN), 'finite', 'fromScalar(NaN)');
  assertRefused(() => Quaternion.fromVector(0, Infinity, 0), 'finite', 'fromVector(0, Infinity, 0)');
});

test('q times q.inverse() is 1 for a non-unit q', () => {
  const q = new Quaternion(1, 2, 3, 4);
  assertClose(q.mul(q.inverse()), [1, 0, 0, 0], 1e-15, 'q q^-1');
  assertClose(q.inverse().mul(q), [1, 0, 0, 0], 1e-15, 'q^-1 q');
});

test('leftMatrix P of p gives pq = P q (row-major, column vector q)', () => {
  const rand = mulberry32(3);
  for (let n = 0; n < 10; n++) {
    const p = quat([0, 1, 2, 3].map(() => 4 * rand() - 2));
    const qa = [0, 1, 2, 3].map(() => 4 * rand() - 2);
    const P = p.leftMatrix();
    const Pq = [0, 1, 2, 3].map((r) => qa.reduce((sum, qc, c) => sum + P[4 * r + c] * qc, 0));
    assertClose(Pq, p.mul(quat(qa)), 1e-14, `P q vs pq #${n}`);
  }
});

test('Matrix4.rotationAxis(axis, angle) is Matrix4.rotationQuaternion(Quaternion.rotationAxis(axis, angle))', () => {
  const rand = mulberry32(17);
  for (let n = 0; n < 20; n++) {
    const axis = [0, 1, 2].map(() => 4 * rand() - 2);
    const angle = 8 * rand() - 4;
    assertClose(
      Matrix4.rotationAxis(...axis, angle),
      Matrix4.rotationQuaternion(Quaternion.rotationAxis(...axis, angle)),
      1e-14,
      `axis ${axis}, angle ${angle}`,
    );
  }
});

test('toQuaternion of R_q gives q or -q, whichever has w >= 0', () => {
  const rand = mulberry32(23);
  for (let n = 0; n < 30; n++) {
    const a = randomUnitArray(rand);
    const expected = a[0] >= 0 ? a : a.map((c) => -c);
    const out = Matrix4.rotationQuaternion(quat(a)).toQuaternion();
    assert.ok(out.w >= 0, `w >= 0 for ${a}`);
    assertClose(out, expected, 1e-14, `R_q -> q for ${a}`);
    assertClose(Quaternion.fromMatrix(Matrix4.rotationQuaternion(quat(a))), expected, 1e-14, `fromMatrix for ${a}`);
  }
});

test('fromMatrix accepts rounding noise (1e-8) but refuses a matrix 1e-4 away from a rotation', () => {
  // Documented tolerance: within 1e-6.
  const noisy = Matrix4.fromArray([1, 1e-8, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  assertClose(Quaternion.fromMatrix(noisy), [1, 0, 0, 0], 1e-8, 'nearly the identity');
  const skewed = Matrix4.fromArray([1, 1e-4, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  assertRefused(() => Quaternion.fromMatrix(skewed), 'not a rotation', '1e-4 shear');
});

// --- the Hamilton product and its order as rotations ------------------------------------------

test('p.mul(q) is pq: i.mul(j) is k and j.mul(i) is -k', () => {
  const i = new Quaternion(0, 1, 0, 0);
  const j = new Quaternion(0, 0, 1, 0);
  assertExact(i.mul(j).toArray(), [0, 0, 0, 1]);
  assertExact(j.mul(i).toArray(), [0, 0, 0, -1]);
});

test('rotating by a.mul(b) applies b first, then a', () => {
  // a = 90 degrees about x, b = 90 degrees about z. On v = x: b takes x to y, then a takes y
  // to z, so (ab) x = z. The other order: a leaves x alone, b takes it to y, so (ba) x = y.
  const a = Quaternion.rotationAxis(1, 0, 0, HALF_PI);
  const b = Quaternion.rotationAxis(0, 0, 1, HALF_PI);
  assertClose(a.mul(b).rotate(1, 0, 0), [0, 0, 1], 1e-15, '(ab) x');
  assertClose(b.mul(a).rotate(1, 0, 0), [0, 1, 0], 1e-15, '(ba) x');
  const [x, y, z] = b.rotate(1, 0, 0);
  assertClose(a.rotate(x, y, z), a.mul(b).rotate(1, 0, 0), 1e-15, 'a(b x) = (ab) x');
  // v = y: b takes y to -x, a leaves -x alone.
  assertClose(a.mul(b).rotate(0, 1, 0), [-1, 0, 0], 1e-15, '(ab) y');
});

test('the rotation matrix of a.mul(b) is R_a R_b', () => {
  const a = Quaternion.rotationAxis(1, 0, 0, HALF_PI);
  const b = Quaternion.rotationAxis(0, 0, 1, HALF_PI);
  const product = Matrix4.rotationQuaternion(a).mul(Matrix4.rotationQuaternion(b));
  assertClose(Matrix4.rotationQuaternion(a.mul(b)), product, 1e-15, 'R_ab vs R_a R_b');
});

// --- matrices ----------------------------------------------------------------------------------

test('Matrix4 a.mul(b) is AB (translate after scale)', () => {
  // A = translation by (1, 2, 3), B = uniform scale 2. AB = [[2,0,0,1],[0,2,0,2],[0,0,2,3],[0,0,0,1]]
  // (B's columns mapped by A), BA = [[2,0,0,2],[0,2,0,4],[0,0,2,6],[0,0,0,1]].
  const A = Matrix4.fromArray([1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1]);
  const B = Matrix4.fromArray([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]);
  assertExact(A.mul(B).toArray(), [2, 0, 0, 1, 0, 2, 0, 2, 0, 0, 2, 3, 0, 0, 0, 1]);
  assertExact(B.mul(A).toArray(), [2, 0, 0, 2, 0, 2, 0, 4, 0, 0, 2, 6, 0, 0, 0, 1]);
  // (AB)(1, 1, 1): scale first to (2, 2, 2), then translate to (3, 4, 5).
  assertExact(A.mul(B).transformPoint(1, 1, 1), [3, 4, 5]);
});

test('Matrix4 a.mul(b) is AB (two shears)', () => {
  // Upper-left 2x2 blocks: A = [[1,2],[0,1]], B = [[1,0],[3,1]].
  // AB = [[1+6, 2], [3, 1]] = [[7,2],[3,1]]; BA = [[1, 2], [3, 6+1]] = [[1,2],[3,7]].
  const A = Matrix4.fromArray([1, 2, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  const B = Matrix4.fromArray([1, 0, 0, 0, 3, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  assertExact(A.mul(B).toArray(), [7, 2, 0, 0, 3, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  assertExact(B.mul(A).toArray(), [1, 2, 0, 0, 3, 7, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
});

test('Matrix4 a.mul(b) agrees with the row-major product computed in JS', () => {
  const a = Array.from({ length: 16 }, (_, k) => k + 1);
  const b = Array.from({ length: 16 }, (_, k) => (k % 5) - 2);
  assertExact(Matrix4.fromArray(a).mul(Matrix4.fromArray(b)).toArray(), matMul(a, b));
});

test('get(row, col) reads row-major as printed: rotationAxis(0,0,1,pi/2).get(0,1) is -1', () => {
  // Lecture: row 0, column 1 is xy(1-c) - zs = 0 - 1 = -1; row 1, column 0 is xy(1-c) + zs = 1.
  const m = Matrix4.rotationAxis(0, 0, 1, HALF_PI);
  assertClose(m.get(0, 1), -1, 1e-15, 'get(0, 1)');
  assertClose(m.get(1, 0), 1, 1e-15, 'get(1, 0)');
  assert.equal(m.get(3, 3), 1);
});

test('fromArray, get and toArray agree: values[4*row + col] is get(row, col)', () => {
  const values = Array.from({ length: 16 }, (_, k) => 10 * k + 1);
  const m = Matrix4.fromArray(values);
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) assert.equal(m.get(r, c), values[4 * r + c], `get(${r}, ${c})`);
  }
  assertExact(m.toArray(), values);
});

test('Matrix4.fromArray accepts a Float64Array', () => {
  const values = Float64Array.from({ length: 16 }, (_, k) => k);
  assertExact(Matrix4.fromArray(values).toArray(), Array.from(values));
});

test('transpose swaps rows and columns', () => {
  const values = Array.from({ length: 16 }, (_, k) => k);
  const t = Matrix4.fromArray(values).transpose();
  // Entry (r, c) of the transpose is entry (c, r) = 4c + r of the original.
  assertExact(t.toArray(), [0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15]);
  assert.equal(t.get(0, 3), 12);
});

test('row vector times R^T (read via get) equals R.transformPoint(v)', () => {
  // (v R^T)_j = sum_i v_i (R^T)_ij = sum_i R_ji v_i = (R v)_j, with v = (x, y, z, 1).
  const rand = mulberry32(7);
  for (let n = 0; n < 10; n++) {
    const R = Matrix4.rotationQuaternion(quat(randomUnitArray(rand)));
    const T = R.transpose();
    const v = [4 * rand() - 2, 4 * rand() - 2, 4 * rand() - 2, 1];
    const rowTimesT = [0, 1, 2].map((j) => v.reduce((sum, vi, i) => sum + vi * T.get(i, j), 0));
    assertClose(rowTimesT, R.transformPoint(v[0], v[1], v[2]), 1e-14, `v R^T, sample ${n}`);
  }
});

test('rotationQuaternion(q).transformPoint(v) equals q.rotate(v)', () => {
  const rand = mulberry32(11);
  for (let n = 0; n < 20; n++) {
    const q = quat(randomUnitArray(rand));
    const v = [4 * rand() - 2, 4 * rand() - 2, 4 * rand() - 2];
    assertClose(Matrix4.rotationQuaternion(q).transformPoint(...v), q.rotate(...v), 1e-14, `sample ${n}`);
  }
});

// --- bad input: a thrown Error with a useful message, never NaN, never a trap -----------------

const zero = () => new Quaternion(0, 0, 0, 0);

test('new Quaternion(NaN, 0, 0, 0) throws, naming finiteness', () => {
  assertRefused(() => new Quaternion(NaN, 0, 0, 0), 'finite', 'NaN w');
});

test('new Quaternion(Infinity, 0, 0, 0) throws, naming finiteness', () => {
  assertRefused(() => new Quaternion(Infinity, 0, 0, 0), 'finite', 'Infinity w');
  assertRefused(() => new Quaternion(0, 0, 0, -Infinity), 'finite', '-Infinity z');
});

test('new Complex(0, NaN) throws, naming the imaginary part', () => {
  const e = assertRefused(() => new Complex(0, NaN), 'finite', 'NaN im');
  assert.match(e.message, /imaginary/);
});

test('the zero quaternion is refused by inverse', () => {
  assertRefused(() => zero().inverse(), 'zero quaternion', 'inverse');
});

test('the zero quaternion is refused by normalize', () => {
  assertRefused(() => zero().normalize(), 'zero quaternion', 'normalize');
});

test('the zero quaternion is refused by log', () => {
  assertRefused(() => zero().log(), 'zero quaternion', 'log');
});

test('the zero quaternion is refused by pow', () => {
  assertRefused(() => zero().pow(0.5), 'zero quaternion', 'pow(0.5)');
  assertRefused(() => zero().pow(2), 'zero quaternion', 'pow(2)');
});

test('the zero quaternion is refused by rotate', () => {
  assertRefused(() => zero().rotate(1, 0, 0), 'zero quaternion', 'rotate');
});

test('the zero quaternion is refused by toAxisAngle', () => {
  assertRefused(() => zero().toAxisAngle(), 'zero quaternion', 'toAxisAngle');
});

test('the zero quaternion is refused by sameRotation (either side)', () => {
  assertRefused(() => zero().sameRotation(Quaternion.identity()), 'zero quaternion', 'zero.sameRotation(1)');
  assertRefused(() => Quaternion.identity().sameRotation(zero()), 'zero quaternion', '1.sameRotation(zero)');
});

test('the zero quaternion is refused by Matrix4.rotationQuaternion, toEuler and slerp', () => {
  assertRefused(() => Matrix4.rotationQuaternion(zero()), 'zero quaternion', 'rotationQuaternion');
  assertRefused(() => zero().toEuler('XYZ'), 'zero quaternion', 'toEuler');
  assertRefused(() => slerp(Quaternion.identity(), zero(), 0.5), 'zero quaternion', 'slerp to zero');
  assertRefused(() => slerpPower(zero(), Quaternion.identity(), 0.5), 'zero quaternion', 'slerpPower');
});

test('Quaternion.rotationAxis(0, 0, 0, 1) throws about the axis', () => {
  assertRefused(() => Quaternion.rotationAxis(0, 0, 0, 1), 'axis', 'zero axis');
  assertRefused(() => Matrix4.rotationAxis(0, 0, 0, 1), 'axis', 'zero axis (matrix)');
});

test('Quaternion.rotationAxis(1, 0, 0, NaN) throws, naming finiteness', () => {
  const e = assertRefused(() => Quaternion.rotationAxis(1, 0, 0, NaN), 'finite', 'NaN angle');
  assert.match(e.message, /angle/);
  assertRefused(() => Quaternion.rotationAxis(NaN, 0, 0, 1), 'finite', 'NaN axis');
  assertRefused(() => Matrix4.rotationAxis(1, 0, 0, Infinity), 'finite', 'Infinity angle (matrix)');
});

test('division by Complex(0, 0) throws', () => {
  assertRefused(() => new Complex(1, 2).div(new Complex(0, 0)), 'divide', '(1+2i)/0');
  assertRefused(() => new Complex(0, 0).div(new Complex(0, 0)), 'divide', '0/0');
});

test('Quaternion.fromEuler("xyz", ...) throws: lowercase is an unknown order', () => {
  const e = assertRefused(() => Quaternion.fromEuler('xyz', 0.1, 0.2, 0.3), 'unknown Euler order', 'xyz');
  assert.match(e.message, /XYZ/, 'the message lists the valid names');
});

test('q.toEuler("nope") and q.isGimbalLock("nope") throw: unknown order', () => {
  const q = Quaternion.rotationAxis(1, 2, 3, 0.5);
  assertRefused(() => q.toEuler('nope'), 'unknown Euler order', 'toEuler');
  assertRefused(() => q.isGimbalLock('nope'), 'unknown Euler order', 'isGimbalLock');
});

test('Quaternion.fromEuler with a NaN angle throws', () => {
  assertRefused(() => Quaternion.fromEuler('XYZ', 0, NaN, 0), 'finite', 'NaN angle');
});

test('Matrix4.fromArray with 15 numbers throws, naming 16', () => {
  const e = assertRefused(() => Matrix4.fromArray(new Array(15).fill(0)), '16', '15 numbers');
  assert.match(e.message, /15/);
  assertRefused(() => Matrix4.fromArray(new Array(17).fill(0)), '16', '17 numbers');
  assertRefused(() => Matrix4.fromArray([]), '16', 'empty');
});

test('Matrix4.fromArray with a string entry throws: not a number', () => {
  const values = Matrix4.identity().toArray();
  values[5] = '1';
  const e = assertRefused(() => Matrix4.fromArray(values), 'not a number', 'string entry');
  assert.match(e.message, /\(1, 1\)/, 'the message names the entry (row 1, column 1)');
});

test('Matrix4.fromArray with null throws (as the argument and as an entry)', () => {
  assertRefused(() => Matrix4.fromArray(null), 'array', 'null argument');
  assertRefused(() => Matrix4.fromArray(undefined), 'array', 'undefined argument');
  assertRefused(() => Matrix4.fromArray('0000000000000000'), 'array', 'string argument');
  const values = Matrix4.identity().toArray();
  values[0] = null;
  assertRefused(() => Matrix4.fromArray(values), 'not a number', 'null entry');
});

test('Matrix4.fromArray with NaN or Infinity throws, naming finiteness', () => {
  const values = Matrix4.identity().toArray();
  values[7] = NaN;
  const e = assertRefused(() => Matrix4.fromArray(values), 'finite', 'NaN entry');
  assert.match(e.message, /\(1, 3\)/, 'the message names the entry (row 1, column 3)');
  values[7] = Infinity;
  assertRefused(() => Matrix4.fromArray(values), 'finite', 'Infinity entry');
});

test('Matrix4.fromArray(a scale).toQuaternion() throws: not a rotation', () => {
  const scale = Matrix4.fromArray([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]);
  assertRefused(() => scale.toQuaternion(), 'not a rotation', 'scale');
});

test('Matrix4.fromArray(a reflection).toQuaternion() throws: not a rotation (determinant)', () => {
  const mirror = Matrix4.fromArray([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]);
  const e = assertRefused(() => mirror.toQuaternion(), 'not a rotation', 'reflection');
  assert.match(e.message, /determinant/);
});

test('a rotation matrix with a translation is refused by toQuaternion', () => {
  // The last column must be 0 0 0 1 for a pure rotation.
  const moved = Matrix4.fromArray([1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  assertRefused(() => moved.toQuaternion(), 'not a rotation', 'translation');
});

test('slerp(q0, q1, NaN) and slerp(q0, q1, Infinity) throw, naming finiteness', () => {
  const q0 = Quaternion.identity();
  const q1 = Quaternion.rotationAxis(0, 0, 1, 1);
  assertRefused(() => slerp(q0, q1, NaN), 'finite', 'slerp t = NaN');
  assertRefused(() => slerp(q0, q1, Infinity), 'finite', 'slerp t = Infinity');
  assertRefused(() => slerpPower(q0, q1, NaN), 'finite', 'slerpPower t = NaN');
  assertRefused(() => slerpPower(q0, q1, -Infinity), 'finite', 'slerpPower t = -Infinity');
  assertRefused(() => lerp(q0, q1, NaN), 'finite', 'lerp t = NaN');
  assertRefused(() => nlerp(q0, q1, Infinity), 'finite', 'nlerp t = Infinity');
});

test('q.pow(NaN) throws, naming finiteness', () => {
  const q = Quaternion.rotationAxis(0, 1, 0, 1);
  assertRefused(() => q.pow(NaN), 'finite', 'pow(NaN)');
  assertRefused(() => q.pow(Infinity), 'finite', 'pow(Infinity)');
});

test('q.scale(NaN) and q.rotate(NaN, 0, 0) throw, naming finiteness', () => {
  const q = Quaternion.identity();
  assertRefused(() => q.scale(NaN), 'finite', 'scale(NaN)');
  assertRefused(() => q.rotate(NaN, 0, 0), 'finite', 'rotate(NaN, 0, 0)');
  assertRefused(() => Matrix4.identity().transformPoint(0, Infinity, 0), 'finite', 'transformPoint');
});

test('exp of a huge quaternion throws instead of returning Infinity', () => {
  // e^1000 overflows a double.
  assertRefused(() => new Quaternion(1000, 0, 0, 0).exp(), 'finite', 'exp(1000)');
});

test('m.get(4, 0) throws: the entry does not exist', () => {
  const m = Matrix4.identity();
  const e = assertRefused(() => m.get(4, 0), 'does not exist', 'get(4, 0)');
  assert.match(e.message, /0 to 3/);
  assertRefused(() => m.get(0, 4), 'does not exist', 'get(0, 4)');
});

test('q.equals(p, -1) throws: the tolerance must be >= 0', () => {
  const p = Quaternion.identity();
  const q = Quaternion.identity();
  assertRefused(() => q.equals(p, -1), 'eps', 'equals eps = -1');
  assertRefused(() => q.equals(p, NaN), 'eps', 'equals eps = NaN');
  assertRefused(() => q.sameRotation(p, -1), 'eps', 'sameRotation eps = -1');
});

test('after thrown errors the module still works (no panic killed the WASM instance)', () => {
  const failing = [
    () => new Quaternion(NaN, 0, 0, 0),
    () => new Quaternion(0, 0, 0, 0).inverse(),
    () => new Complex(1, 0).div(new Complex(0, 0)),
    () => Quaternion.fromEuler('xyz', 0, 0, 0),
    () => Matrix4.fromArray([1, 2, 3]),
    () => Matrix4.identity().get(4, 0),
    () => Matrix4.fromArray([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]).toQuaternion(),
    () => slerp(Quaternion.identity(), Quaternion.identity(), NaN),
  ];
  for (let round = 0; round < 50; round++) {
    for (const f of failing) assert.throws(f, (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError));
  }
  assertExact(new Quaternion(0, 1, 0, 0).mul(new Quaternion(0, 0, 1, 0)).toArray(), [0, 0, 0, 1]);
  assert.equal(new Complex(1, 2).mul(new Complex(3, 4)).toString(), '-5 + 10i');
  assert.equal(Matrix4.identity().get(3, 3), 1);
});

test('m.get with a row or column that is not an integer 0 to 3 (NaN, 0.5, -1) throws', () => {
  // Documented: "Throws outside that range". NaN, 0.5 and -1 are not rows; reading entry (0, 0)
  // instead, or naming row 4294967295 in the message, would puzzle a student.
  const m = Matrix4.fromArray(Array.from({ length: 16 }, (_, k) => k + 1));
  assertRefused(() => m.get(NaN, 0), 'row', 'get(NaN, 0)');
  assertRefused(() => m.get(0.5, 0), 'row', 'get(0.5, 0)');
  const e = assertRefused(() => m.get(-1, 0), 'does not exist', 'get(-1, 0)');
  assert.ok(!e.message.includes('4294967295'), `get(-1, 0) message: ${e.message}`);
});

test('q.scale(s) that overflows throws instead of returning Infinity components', () => {
  // 1e300 * 1e300 = 1e600 is no double. A Quaternion is documented to hold finite components
  // (the constructor refuses Infinity, exp and pow check "too large"); an infinite one turns
  // into NaN later (normalize, rotate).
  assertRefused(() => new Quaternion(1e300, 1e300, 0, 0).scale(1e300), 'finite', 'scale overflow');
});

// --- equals and sameRotation ------------------------------------------------------------------

test('equals: the default eps is 1e-9 (a difference of 1e-10 is equal, 1e-8 is not)', () => {
  const p = new Quaternion(0.5, 0.5, 0.5, 0.5);
  assert.equal(p.equals(new Quaternion(0.5, 0.5 + 1e-10, 0.5, 0.5)), true);
  assert.equal(p.equals(new Quaternion(0.5, 0.5, 0.5, 0.5 - 1e-8)), false);
  assert.equal(p.equals(new Quaternion(0.5, 0.5 + 1e-10, 0.5, 0.5), undefined), true);
  assert.equal(p.equals(new Quaternion(0.5, 0.5, 0.5, 0.5 - 1e-8), null), false);
});

test('equals: an explicit eps is used', () => {
  const p = new Quaternion(1, 2, 3, 4);
  const q = new Quaternion(1, 2, 3, 4 + 1e-8);
  assert.equal(p.equals(q, 1e-7), true);
  assert.equal(p.equals(q, 1e-9), false);
  assert.equal(p.equals(new Quaternion(1.05, 2, 3, 4), 0.1), true);
  assert.equal(p.equals(new Quaternion(1, 2, 3, 4 + 1e-10), 1e-11), false);
  assert.equal(p.equals(p, 0), true, 'eps 0 accepts an exact match');
});

test('equals tells q from -q; sameRotation does not', () => {
  const q = Quaternion.rotationAxis(1, 2, 3, 0.7);
  assert.equal(q.equals(q.neg()), false);
  assert.equal(q.sameRotation(q.neg()), true);
  assert.equal(q.neg().sameRotation(q), true);
});

test('sameRotation: the default eps is 1e-9 (angles 2e-10 and 2e-8 about z vs identity)', () => {
  // rotationAxis(z, a) = (cos(a/2), 0, 0, sin(a/2)): z differs from the identity by about a/2.
  const one = Quaternion.identity();
  assert.equal(one.sameRotation(Quaternion.rotationAxis(0, 0, 1, 2e-10)), true);
  assert.equal(one.sameRotation(Quaternion.rotationAxis(0, 0, 1, 2e-8)), false);
  assert.equal(one.sameRotation(Quaternion.rotationAxis(0, 0, 1, 2e-8), 1e-7), true);
  assert.equal(one.sameRotation(Quaternion.rotationAxis(0, 0, 1, 2e-10), 1e-11), false);
});

test('sameRotation normalizes: q and 3q (and -0.5q) are the same rotation', () => {
  const q = new Quaternion(1, 2, 3, 4);
  assert.equal(q.sameRotation(q.scale(3)), true);
  assert.equal(q.sameRotation(q.scale(-0.5)), true);
  assert.equal(q.equals(q.scale(3)), false);
  assert.equal(q.sameRotation(new Quaternion(1, 2, 3, 5)), false);
});

// --- axis-angle and Euler angles ---------------------------------------------------------------

test('toAxisAngle of the identity is [1, 0, 0, 0]', () => {
  assertExact(Quaternion.identity().toAxisAngle(), [1, 0, 0, 0]);
  assertExact(new Quaternion(2, 0, 0, 0).toAxisAngle(), [1, 0, 0, 0]);
});

test('toAxisAngle returns a unit axis and an angle in [0, pi] that rebuild the rotation', () => {
  const rand = mulberry32(2024);
  const inputs = [[-1, 0, 0, 0], [0, 0, 1, 0], [-0.3, 0.1, -0.2, 0.9]];
  for (let n = 0; n < 40; n++) inputs.push(randomUnitArray(rand).map((c) => c * (0.5 + 2 * rand())));
  for (const a of inputs) {
    const q = quat(a);
    const [ax, ay, az, angle] = q.toAxisAngle();
    const label = `q = ${JSON.stringify(a)}: [${ax}, ${ay}, ${az}, ${angle}]`;
    assertClose(Math.hypot(ax, ay, az), 1, 1e-12, `${label}: |axis|`);
    assert.ok(angle >= 0 && angle <= PI, `${label}: angle in [0, pi]`);
    assert.ok(Quaternion.rotationAxis(ax, ay, az, angle).sameRotation(q, 1e-9), `${label}: rebuilds q`);
  }
});

test('fromEuler: intrinsic "ABC" is q_A(a) q_B(b) q_C(c), extrinsic "ABCEx" is q_C(c) q_B(b) q_A(a)', () => {
  // The documented XYZ / XYZEx convention, applied by glam's naming to all 24 orders.
  const rand = mulberry32(99);
  for (const order of ALL_ORDERS) {
    const axes = order.slice(0, 3).split('').map((letter) => AXIS[letter]);
    const angles = [0, 1, 2].map(() => 6 * rand() - 3);
    const parts = axes.map((axis, k) => Quaternion.rotationAxis(...axis, angles[k]));
    const expected = order.endsWith('Ex')
      ? parts[2].mul(parts[1]).mul(parts[0])
      : parts[0].mul(parts[1]).mul(parts[2]);
    const actual = Quaternion.fromEuler(order, ...angles);
    assert.ok(
      actual.sameRotation(expected, 1e-12),
      `${order} ${JSON.stringify(angles)}: ${actual.toArray()} vs hand product ${expected.toArray()}`,
    );
  }
});

test('toEuler: the middle angle is in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler)', () => {
  const rand = mulberry32(12345);
  for (let n = 0; n < 40; n++) {
    const q = quat(randomUnitArray(rand));
    for (const order of ALL_ORDERS) {
      const [, b] = q.toEuler(order);
      const [lo, hi] = isTaitBryan(order) ? [-HALF_PI, HALF_PI] : [0, PI];
      assert.ok(b >= lo && b <= hi, `${order} of ${q.toArray()}: middle angle ${b} outside [${lo}, ${hi}]`);
    }
  }
});

test('fromEuler(order, ...toEuler(order)) is the same rotation for all 24 orders', () => {
  const rand = mulberry32(4242);
  for (let n = 0; n < 40; n++) {
    const q = quat(randomUnitArray(rand));
    for (const order of ALL_ORDERS) {
      const angles = q.toEuler(order);
      const back = Quaternion.fromEuler(order, ...angles);
      assert.ok(
        back.sameRotation(q, 1e-9),
        `${order}: q = ${q.toArray()}, angles ${angles}, back ${back.toArray()}`,
      );
    }
  }
});

test('fromEuler(order, ...toEuler(order)) is the same rotation at gimbal lock, all 24 orders', () => {
  // Tait-Bryan orders lock at a middle angle of +-pi/2, proper Euler orders at 0 and pi.
  const rand = mulberry32(777);
  for (const order of ALL_ORDERS) {
    const locks = isTaitBryan(order) ? [HALF_PI, -HALF_PI] : [0, PI];
    for (const b of locks) {
      const a = 6 * rand() - 3;
      const c = 6 * rand() - 3;
      const q = Quaternion.fromEuler(order, a, b, c);
      const label = `${order} (${a}, ${b}, ${c})`;
      assert.equal(q.isGimbalLock(order), true, `${label}: isGimbalLock`);
      const angles = q.toEuler(order);
      const back = Quaternion.fromEuler(order, ...angles);
      assert.ok(back.sameRotation(q, 1e-9), `${label}: angles ${angles}, back ${back.toArray()} vs ${q.toArray()}`);
      // Documented: the angle applied first to a vector (last for intrinsic, first for
      // extrinsic orders) is 0 at gimbal lock.
      const first = order.endsWith('Ex') ? angles[0] : angles[2];
      assert.ok(first === 0, `${label}: the angle applied first is 0, got ${angles}`);
    }
  }
});

test('ZYX with pitch exactly pi/2 is gimbal lock, and toEuler gives (yaw - roll, pi/2, 0)', () => {
  // Rz(a) Ry(pi/2) Rx(c): Ry(pi/2) takes x to -z, so Ry(pi/2) Rx(c) = Rz(-c) Ry(pi/2) and the
  // whole is Rz(a - c) Ry(pi/2): with a = 0.7, c = 0.4 the angles are (0.3, pi/2, 0).
  const q = Quaternion.fromEuler('ZYX', 0.7, HALF_PI, 0.4);
  assert.equal(q.isGimbalLock('ZYX'), true);
  assertClose(q.toEuler('ZYX'), [0.3, HALF_PI, 0], 1e-9, 'ZYX angles at gimbal lock');
  assert.ok(Quaternion.fromEuler('ZYX', ...q.toEuler('ZYX')).sameRotation(q, 1e-9), 'round trip');
});

test('XYZEx with pitch exactly pi/2 gives (0, pi/2, yaw - roll): the first angle is 0', () => {
  // XYZEx (a, b, c) = Rz(c) Ry(b) Rx(a): the same rotation as ZYX (c, b, a) above.
  const q = Quaternion.fromEuler('XYZEx', 0.4, HALF_PI, 0.7);
  assert.equal(q.isGimbalLock('XYZEx'), true);
  assertClose(q.toEuler('XYZEx'), [0, HALF_PI, 0.3], 1e-9, 'XYZEx angles at gimbal lock');
});

test('ZYX with pitch 0.3 is not gimbal lock and toEuler returns the angles', () => {
  const q = Quaternion.fromEuler('ZYX', 0.7, 0.3, 0.4);
  assert.equal(q.isGimbalLock('ZYX'), false);
  assertClose(q.toEuler('ZYX'), [0.7, 0.3, 0.4], 1e-12, 'ZYX angles away from gimbal lock');
});

// --- exp, log and pow for non-unit quaternions ------------------------------------------------

test('q.log().exp() is q for q = (1, 2, 3, 4) and (-3, 0.1, 0, 0)', () => {
  for (const a of [[1, 2, 3, 4], [-3, 0.1, 0, 0]]) {
    const q = quat(a);
    assertClose(q.log().exp(), a, 1e-12, `exp(log ${a})`);
    assert.ok(q.log().exp().equals(q), `exp(log ${a}) equals q`);
  }
});

test('q.log() of (1, 2, 3, 4) is (ln sqrt 30, (v/|v|) acos(1/sqrt 30))', () => {
  const n = Math.sqrt(30);
  const theta = Math.acos(1 / n);
  const v = Math.sqrt(29);
  assertClose(new Quaternion(1, 2, 3, 4).log(), [Math.log(n), (2 / v) * theta, (3 / v) * theta, (4 / v) * theta], 1e-14, 'log');
});

test('q.pow(2) is q.mul(q) (hand: (1,2,3,4)^2 = (-28, 4, 6, 8), (-3,0.1,0,0)^2 = (8.99, -0.6, 0, 0))', () => {
  // (w, v)^2 = (w^2 - |v|^2, 2 w v).
  const cases = [
    [[1, 2, 3, 4], [-28, 4, 6, 8]],
    [[-3, 0.1, 0, 0], [8.99, -0.6, 0, 0]],
  ];
  for (const [a, squared] of cases) {
    const q = quat(a);
    assertClose(q.mul(q), squared, 1e-12, `${a} times itself`);
    assertClose(q.pow(2), squared, 1e-12, `${a}.pow(2)`);
  }
});

test('q.pow(0.5).pow(2) is q for non-unit q', () => {
  for (const a of [[1, 2, 3, 4], [-3, 0.1, 0, 0], [0.2, 0, 0, -0.1]]) {
    assertClose(quat(a).pow(0.5).pow(2), a, 1e-12, `(${a})^(1/2)^2`);
  }
});

test('q.pow(0) is 1 and q.pow(1) is q; q.pow(-1) is q.inverse()', () => {
  const q = new Quaternion(1, 2, 3, 4);
  assertClose(q.pow(0), [1, 0, 0, 0], 1e-15, 'q^0');
  assertClose(q.pow(1), [1, 2, 3, 4], 1e-12, 'q^1');
  // q^-1 = q*/|q|^2 = (1, -2, -3, -4)/30.
  assertClose(q.pow(-1), [1 / 30, -2 / 30, -3 / 30, -4 / 30], 1e-14, 'q^-1');
});

// --- interpolation ---------------------------------------------------------------------------

test('slerp at t = 0 gives q0 and at t = 1 gives q1, up to the sign the path chose', () => {
  const rand = mulberry32(31337);
  for (let n = 0; n < 50; n++) {
    const a0 = randomUnitArray(rand);
    const a1 = randomUnitArray(rand);
    const q0 = quat(a0);
    const q1 = quat(a1);
    const dot = q0.dot(q1);
    for (const shortest of [true, false]) {
      const flip = shortest ? dot < 0 : dot > 0;
      const end = flip ? a1.map((c) => -c) : a1;
      assertClose(slerp(q0, q1, 0, shortest), a0, 1e-12, `slerp t=0 shortest=${shortest} #${n}`);
      assertClose(slerp(q0, q1, 1, shortest), end, 1e-12, `slerp t=1 shortest=${shortest} #${n}`);
      assertClose(slerpPower(q0, q1, 0, shortest), a0, 1e-12, `slerpPower t=0 shortest=${shortest} #${n}`);
      assertClose(slerpPower(q0, q1, 1, shortest), end, 1e-12, `slerpPower t=1 shortest=${shortest} #${n}`);
    }
  }
});

test('slerp and slerpPower agree within 1e-12 over 200 seeded random pairs and t', () => {
  const rand = mulberry32(20240601);
  for (let n = 0; n < 200; n++) {
    const q0 = quat(randomUnitArray(rand));
    const q1 = quat(randomUnitArray(rand));
    const t = rand();
    const shortest = n % 4 !== 3; // mostly the short path, every fourth pair the long one
    assertClose(
      slerpPower(q0, q1, t, shortest),
      slerp(q0, q1, t, shortest),
      1e-12,
      `pair ${n}: q0 ${q0.toArray()}, q1 ${q1.toArray()}, t ${t}, shortest ${shortest}`,
    );
  }
});

test('slerp output has norm 1, also for non-unit inputs (which are normalized first)', () => {
  const rand = mulberry32(5);
  for (let n = 0; n < 50; n++) {
    const u0 = randomUnitArray(rand);
    const u1 = randomUnitArray(rand);
    const s0 = 0.2 + 3 * rand();
    const s1 = 0.2 + 3 * rand();
    const t = 1.4 * rand() - 0.2;
    const out = slerp(quat(u0.map((c) => c * s0)), quat(u1.map((c) => c * s1)), t);
    assertClose(out.norm(), 1, 1e-12, `|slerp| #${n}`);
    assertClose(out, slerp(quat(u0), quat(u1), t), 1e-12, `slerp of scaled inputs #${n}`);
  }
});

test('lerp of non-unit quaternions is raw: (1 - t) q0 + t q1, not normalized', () => {
  // t = 0.25: 0.75 (2, 0, 0, 0) + 0.25 (0, 0, 0, 4) = (1.5, 0, 0, 1), norm sqrt(3.25).
  assertExact(lerp(new Quaternion(2, 0, 0, 0), new Quaternion(0, 0, 0, 4), 0.25).toArray(), [1.5, 0, 0, 1]);
  // No sign flip for a negative dot: 0.5 (1, 0, 0, 0) + 0.5 (-2, 0, 2, 0) = (-0.5, 0, 1, 0).
  assertExact(lerp(new Quaternion(1, 0, 0, 0), new Quaternion(-2, 0, 2, 0), 0.5).toArray(), [-0.5, 0, 1, 0]);
});

test('nlerp refuses an extrapolation that passes through the zero quaternion', () => {
  // q0 + t (q1 - q0) with q0 = 1, q1 = 2, t = -1: 1 - 1 = 0, which has no direction.
  assertRefused(() => nlerp(new Quaternion(1, 0, 0, 0), new Quaternion(2, 0, 0, 0), -1), 'zero quaternion', 'nlerp to 0');
});

test('nlerp output has norm 1', () => {
  // (1.5, 0, 0, 1) / sqrt(3.25).
  const n = Math.sqrt(3.25);
  assertClose(nlerp(new Quaternion(2, 0, 0, 0), new Quaternion(0, 0, 0, 4), 0.25), [1.5 / n, 0, 0, 1 / n], 1e-15, 'nlerp');
});

test('slerp with shortest omitted (or null/undefined) equals shortest = true', () => {
  const q0 = Quaternion.rotationAxis(1, 0, 0, 0.3);
  const q1 = Quaternion.rotationAxis(0, 1, 0, 2).neg(); // negative dot: the path choice matters
  assert.ok(q0.dot(q1) < 0);
  for (const f of [slerp, slerpPower]) {
    const shortest = f(q0, q1, 0.4, true).toArray();
    assertExact(f(q0, q1, 0.4).toArray(), shortest, `${f.name} omitted`);
    assertExact(f(q0, q1, 0.4, undefined).toArray(), shortest, `${f.name} undefined`);
    assertExact(f(q0, q1, 0.4, null).toArray(), shortest, `${f.name} null`);
    assert.ok(!f(q0, q1, 0.4, false).equals(f(q0, q1, 0.4, true)), `${f.name}: false takes the other path`);
  }
});

test('slerp midpoint between 90 degrees about x and 90 degrees about y', () => {
  // q0 = (a, a, 0, 0), q1 = (a, 0, a, 0), a = 1/sqrt 2: dot 1/2, Omega = pi/3, sin Omega = sqrt3/2.
  // Midpoint weights sin(pi/6)/sin(pi/3) = 1/sqrt3 each: (2a, a, a, 0)/sqrt3.
  const out = slerp(new Quaternion(S, S, 0, 0), new Quaternion(S, 0, S, 0), 0.5);
  const k = S / Math.sqrt(3);
  assertClose(out, [2 * k, k, k, 0], 1e-15, 'slerp midpoint');
});

// --- extreme but finite magnitudes: the same rotation, never NaN ------------------------------

/** Asserts a / scale is close to b component-wise (a relative check for huge or tiny values). */
function assertScaled(actual, expected, scale, tol, label) {
  assertClose(plain(actual).map((c) => c / scale), expected, tol, label);
}

test('a tiny (subnormal) quaternion 1e-310 (1, 0, 0, 1) still has a norm and rotates 90 degrees about z', () => {
  // 1e-310 (1, 0, 0, 1) is a positive multiple of (a, 0, 0, a), a = 1/sqrt 2: 90 degrees about z.
  const q = new Quaternion(1e-310, 0, 0, 1e-310);
  assertClose(q.norm() / 1e-310, Math.SQRT2, 1e-9, 'norm / 1e-310');
  assertClose(q.normalize(), [S, 0, 0, S], 1e-9, 'normalize');
  assertClose(q.rotate(1, 0, 0), [0, 1, 0], 1e-9, 'rotate x');
  assertClose(q.toAxisAngle(), [0, 0, 1, HALF_PI], 1e-9, 'toAxisAngle');
  assert.equal(q.sameRotation(Quaternion.rotationAxis(0, 0, 1, HALF_PI)), true, 'sameRotation');
});

test('a huge quaternion 1.7e308 (1, 0, 0, 1) normalizes and rotates 90 degrees about z', () => {
  // Its norm 2.4e308 is no double, but q/|q| = (a, 0, 0, a) is.
  const q = new Quaternion(1.7e308, 0, 0, 1.7e308);
  assertClose(q.normalize(), [S, 0, 0, S], 1e-12, 'normalize');
  assertClose(q.rotate(1, 0, 0), [0, 1, 0], 1e-12, 'rotate x');
  assertClose(q.toAxisAngle(), [0, 0, 1, HALF_PI], 1e-12, 'toAxisAngle');
  assert.equal(q.sameRotation(Quaternion.rotationAxis(0, 0, 1, HALF_PI)), true, 'sameRotation');
});

test('log and pow keep the direction of the vector part for |q| near 1e200 and 1e-200', () => {
  // q = s (1, 0, 0, 1): |q| = s sqrt 2, angle acos(1/sqrt 2) = pi/4, direction z, so
  // log q = (ln(s sqrt 2), 0, 0, pi/4) and q^(1/2) = sqrt(s sqrt 2) (cos(pi/8), 0, 0, sin(pi/8)).
  for (const s of [1e200, 1e-200]) {
    const q = new Quaternion(s, 0, 0, s);
    assertClose(q.log(), [Math.log(s) + 0.5 * Math.LN2, 0, 0, PI / 4], 1e-12, `log, s = ${s}`);
    const root = Math.sqrt(s) * 2 ** 0.25;
    assertScaled(q.pow(0.5), [Math.cos(PI / 8), 0, 0, Math.sin(PI / 8)], root, 1e-12, `pow(0.5), s = ${s}`);
  }
});

test('rotationAxis normalizes very long and very short axes (0, 0, 1e200) and (0, 0, 1e-200)', () => {
  // (0, 0, s) / s = (0, 0, 1) for any s > 0: a quarter turn about z, (a, 0, 0, a).
  for (const s of [1e200, 1e-200]) {
    assertClose(Quaternion.rotationAxis(0, 0, s, HALF_PI), [S, 0, 0, S], 1e-15, `quaternion, axis z * ${s}`);
    assertClose(Matrix4.rotationAxis(0, 0, s, HALF_PI).get(0, 1), -1, 1e-15, `matrix (0, 1), axis z * ${s}`);
  }
});

// --- formatting and return types --------------------------------------------------------------

test('toString: new Quaternion(1, -2, 3, -4) is "1 - 2i + 3j - 4k"', () => {
  assert.equal(new Quaternion(1, -2, 3, -4).toString(), '1 - 2i + 3j - 4k');
  assert.equal(`${new Quaternion(1, -2, 3, -4)}`, '1 - 2i + 3j - 4k', 'template strings use it');
});

test('toString: new Complex(-5, 10) is "-5 + 10i"', () => {
  assert.equal(new Complex(-5, 10).toString(), '-5 + 10i');
  assert.equal(new Complex(3, -4).toString(), '3 - 4i');
});

test('toArray (and every array result) is a real JS Array', () => {
  const q = new Quaternion(0.5, 0.5, 0.5, 0.5);
  const m = Matrix4.rotationQuaternion(q);
  const results = {
    'Quaternion.toArray': q.toArray(),
    'Matrix4.toArray': m.toArray(),
    leftMatrix: q.leftMatrix(),
    rotate: q.rotate(1, 0, 0),
    toAxisAngle: q.toAxisAngle(),
    toEuler: q.toEuler('XYZ'),
    transformPoint: m.transformPoint(1, 0, 0),
  };
  const lengths = { 'Quaternion.toArray': 4, 'Matrix4.toArray': 16, leftMatrix: 16, rotate: 3, toAxisAngle: 4, toEuler: 3, transformPoint: 3 };
  for (const [name, value] of Object.entries(results)) {
    assert.ok(Array.isArray(value), `${name} is an Array`);
    assert.equal(value.length, lengths[name], `${name} length`);
    assert.ok(value.every((v) => typeof v === 'number'), `${name} holds numbers`);
  }
});

test('the default export init is a function (async loader for the browser)', () => {
  assert.equal(typeof init, 'function');
});
