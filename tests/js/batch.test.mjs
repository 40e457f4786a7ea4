// The batch API from JavaScript: QuaternionBatch with Float32Array views (web/lib/batch.js),
// the slice functions, their layouts, memory growth, errors and NaN. Expected values are the
// lecture's worked examples (derived by hand in the comments) or the f64 scalar API of the core,
// which is a separate code path (f64, no SIMD) from the f32 kernels under test.
import fs from 'node:fs';
import test from 'node:test';
import assert from 'node:assert/strict';

import * as core from '../../web/pkg/quaternion_playground.js';
import { BatchViews } from '../../web/lib/batch.js';
import { mulberry32, randomUnitArray } from './helpers.mjs';

core.initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

const { Quaternion, Matrix4, QuaternionBatch } = core;
const S = Math.SQRT1_2;

/** Asserts |actual_i - expected_i| <= tol for all i, printing the worst difference. */
function assertAllClose(actual, expected, tol, what) {
  assert.equal(actual.length, expected.length, `${what}: length`);
  let worst = 0;
  let at = -1;
  for (let i = 0; i < expected.length; i++) {
    const d = Math.abs(actual[i] - expected[i]);
    if (!(d <= worst)) {
      worst = d;
      at = i;
    }
  }
  assert.ok(worst <= tol, `${what}: entry ${at} is ${actual[at]}, expected ${expected[at]}, difference ${worst} > ${tol}`);
}

const f32 = (x) => Math.fround(x);
const units = (rand, n) => Array.from({ length: n }, () => randomUnitArray(rand).map(f32));

test('the worked example (1,2,3,4)(5,6,7,8) = (-60,12,30,24) and ij = k through the views', () => {
  const views = new BatchViews(core, 2);
  views.a.set([1, 2, 3, 4, 0, 1, 0, 0]);
  views.b.set([5, 6, 7, 8, 0, 0, 1, 0]);
  views.batch.hamiltonProduct(2);
  assert.deepEqual(Array.from(views.out.subarray(0, 8)), [-60, 12, 30, 24, 0, 0, 0, 1]);
  views.free();
});

test('view products, SoA products and slice products all match the f64 scalar API', () => {
  const rand = mulberry32(11);
  const n = 37; // not a multiple of 4: the SIMD remainder is covered
  const views = new BatchViews(core, 64);
  const a = units(rand, n);
  const b = units(rand, n);
  a.forEach((q, i) => views.a.set(q, 4 * i));
  b.forEach((q, i) => views.b.set(q, 4 * i));
  views.batch.hamiltonProduct(n);
  const interleaved = Array.from(views.out.subarray(0, 4 * n));
  // The same buffers hold the SoA planes (plane k at float k * capacity): overwrite them.
  for (let i = 0; i < n; i++) for (let k = 0; k < 4; k++) {
    views.aPlanes[k][i] = a[i][k];
    views.bPlanes[k][i] = b[i][k];
  }
  views.batch.hamiltonProductSoa(n);
  const soa = [];
  for (let i = 0; i < n; i++) for (let k = 0; k < 4; k++) soa.push(views.outPlanes[k][i]);
  const sliced = Array.from(core.batchHamiltonProduct(new Float32Array(a.flat()), new Float32Array(b.flat())));
  const expected = a.flatMap((p, i) => new Quaternion(...p).mul(new Quaternion(...b[i])).toArray());
  // Unit inputs: 4 f32 products summed per component, error a few times 6e-8.
  assertAllClose(interleaved, expected, 5e-7, 'views, interleaved');
  assertAllClose(soa, expected, 5e-7, 'views, SoA');
  assertAllClose(sliced, expected, 5e-7, 'slices');
  views.free();
});

test('rotating by 90 degrees about z takes x to y, in both layouts and as slices', () => {
  const views = new BatchViews(core, 4);
  views.vectors.set([1, 0, 0, 0, 0, 2, 3, 0, 0]);
  views.batch.rotate(3, S, 0, 0, S);
  // (1,0,0) -> (0,1,0); (0,0,2) stays; (3,0,0) -> (0,3,0). R_q entries are off by ~1e-7.
  const expected = [0, 1, 0, 0, 0, 2, 0, 3, 0];
  assertAllClose(Array.from(views.rotated.subarray(0, 9)), expected, 1e-6, 'interleaved');
  const [x, y, z] = views.vectorPlanes;
  x.set([1, 0, 3]);
  y.set([0, 0, 0]);
  z.set([0, 2, 0]);
  views.batch.rotateSoa(3, S, 0, 0, S);
  const [rx, ry, rz] = views.rotatedPlanes;
  const soa = [0, 1, 2].flatMap((i) => [rx[i], ry[i], rz[i]]);
  assertAllClose(soa, expected, 1e-6, 'SoA');
  // A non-unit q rotates as q/|q|.
  assertAllClose(Array.from(core.batchRotate(2 * S, 0, 0, 2 * S, new Float32Array([1, 0, 0, 0, 0, 2, 3, 0, 0]))), expected, 1e-6, 'slices, |q| = 2');
  views.free();
});

test('slerp, nlerp and the rotation matrices match the f64 scalar API', () => {
  const rand = mulberry32(12);
  const n = 21;
  const views = new BatchViews(core, n);
  const a = units(rand, n);
  const b = units(rand, n);
  a.forEach((q, i) => views.a.set(q, 4 * i));
  b.forEach((q, i) => views.b.set(q, 4 * i));
  for (const t of [0, 0.3, 1, 1.25]) {
    views.batch.slerp(n, t);
    const expected = a.flatMap((p, i) => core.slerp(new Quaternion(...p), new Quaternion(...b[i]), t).toArray());
    // f32 slerp with glam's polynomial acos: 2e-6.
    assertAllClose(Array.from(views.out.subarray(0, 4 * n)), expected, 2e-6, `slerp at t = ${t}`);
    views.batch.nlerp(n, t);
    const expectedN = a.flatMap((p, i) => core.nlerp(new Quaternion(...p), new Quaternion(...b[i]), t).toArray());
    assertAllClose(Array.from(views.out.subarray(0, 4 * n)), expectedN, 1e-6, `nlerp at t = ${t}`);
  }
  views.batch.rotationMatrices(n);
  const expectedM = a.flatMap((p) => Matrix4.rotationQuaternion(new Quaternion(...p)).toArray());
  assertAllClose(Array.from(views.out.subarray(0, 16 * n)), expectedM, 1e-6, 'R_q row by row');
  assertAllClose(Array.from(core.batchRotationMatrices(new Float32Array(a.flat()))), expectedM, 1e-6, 'R_q as slices');
  views.free();
});

test('after the WASM memory grows, the old views are detached and BatchViews rebuilds them with the data intact', () => {
  const views = new BatchViews(core, 8);
  views.a.set([1, 2, 3, 4]);
  const stale = views.a;
  const before = core.wasmMemory().buffer.byteLength;
  const big = new QuaternionBatch(1 << 20); // 30 MiB of buffers: the memory must grow
  const afterBytes = core.wasmMemory().buffer.byteLength;
  assert.ok(afterBytes > before, `memory grew from ${before} to ${afterBytes} bytes`);
  assert.equal(stale.length, 0, 'a view kept across the growth is detached (length 0)');
  assert.equal(views.builds, 1);
  assert.deepEqual(Array.from(views.a.subarray(0, 4)), [1, 2, 3, 4], 'the getter rebuilt the view; the data is still there');
  assert.equal(views.builds, 2, 'rebuilt exactly once');
  views.b.set([5, 6, 7, 8]);
  views.batch.hamiltonProduct(1);
  assert.deepEqual(Array.from(views.out.subarray(0, 4)), [-60, 12, 30, 24]);
  big.free();
  views.free();
});

test('bad input throws a clear Error, writes nothing, and the module keeps working', () => {
  for (const capacity of [0, -1, 1.5, NaN, 2 ** 23]) {
    assert.throws(() => new QuaternionBatch(capacity), /capacity must be a whole number from 1 to 4194304/, `capacity ${capacity}`);
  }
  const views = new BatchViews(core, 4);
  views.out.fill(7);
  for (const n of [5, -1, 2.5, NaN]) {
    assert.throws(() => views.batch.hamiltonProduct(n), /n = .* must be a whole number from 0 to this batch's capacity, 4/, `n = ${n}`);
  }
  assert.throws(() => views.batch.rotate(1, 0, 0, 0, 0), /cannot rotate by the zero quaternion/);
  assert.throws(() => views.batch.rotate(1, NaN, 0, 0, 1), /must be finite/);
  assert.throws(() => views.batch.slerp(1, NaN), /t must be a finite number/);
  assert.ok(views.out.every((v) => v === 7), 'refused calls wrote nothing');
  const four = new Float32Array(4);
  assert.throws(() => core.batchHamiltonProduct(four, new Float32Array(8)), /needs exactly 4 numbers, but 8 were given/);
  assert.throws(() => core.batchHamiltonProduct(new Float32Array(3), new Float32Array(3)), /multiple of 4 numbers long, but 3/);
  assert.throws(() => core.batchRotate(1, 0, 0, 0, new Float32Array(4)), /multiple of 3/);
  assert.throws(() => core.batchSlerp(four, four, Infinity), /t must be a finite number/);
  // Still alive: the worked example again.
  views.a.set([1, 2, 3, 4]);
  views.b.set([5, 6, 7, 8]);
  views.batch.hamiltonProduct(1);
  assert.deepEqual(Array.from(views.out.subarray(0, 4)), [-60, 12, 30, 24]);
  views.free();
});

test('NaN in the data propagates to its own pair only (documented, not checked)', () => {
  const out = core.batchHamiltonProduct(new Float32Array([NaN, 0, 0, 0, 1, 0, 0, 0]), new Float32Array([1, 0, 0, 0, 0, 1, 0, 0]));
  assert.ok(Number.isNaN(out[0]), `NaN pair: ${Array.from(out)}`);
  assert.deepEqual(Array.from(out.subarray(4)), [0, 1, 0, 0], '1 * i = i next to it');
});
