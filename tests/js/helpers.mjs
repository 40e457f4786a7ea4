// Shared helpers for the JS API tests (not a test file itself: the runner only picks *.test.mjs).
import fs from 'node:fs';
import assert from 'node:assert/strict';

import * as pkg from '../../web/pkg/quaternion_playground.js';
// The test file instantiates the module (initSync); these helpers only need the classes for
// `instanceof`, which are shared because both import the same module URL.

export const PI = Math.PI;
export const HALF_PI = Math.PI / 2;

/** The worked-examples table shared with the Rust tests. */
export function loadWorkedExamples() {
  const url = new URL('../vectors/worked-examples.json', import.meta.url);
  return JSON.parse(fs.readFileSync(url, 'utf8'));
}

/** A small deterministic PRNG (mulberry32): returns numbers in [0, 1). */
export function mulberry32(seed) {
  let a = seed | 0;
  return function next() {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A random unit quaternion as [w, x, y, z] (rejection sampling in the 4D ball). */
export function randomUnitArray(rand) {
  for (;;) {
    const v = [0, 0, 0, 0].map(() => 2 * rand() - 1);
    const n = Math.hypot(...v);
    if (n > 0.1 && n <= 1) return v.map((c) => c / n);
  }
}

/** Turns an API result into plain JS data for comparison and printing. */
export function plain(value) {
  if (value instanceof pkg.Quaternion) return value.toArray();
  if (value instanceof pkg.Complex) return [value.re, value.im];
  if (value instanceof pkg.Matrix4) return value.toArray();
  return value;
}

function show(value) {
  return JSON.stringify(value, (_, v) => (typeof v === 'number' && !Number.isFinite(v) ? String(v) : v));
}

/** The largest component-wise |actual - expected| (Infinity on a shape or NaN mismatch). */
export function largestDifference(actual, expected) {
  if (typeof expected === 'number') {
    if (typeof actual !== 'number') return Infinity;
    const d = Math.abs(actual - expected);
    return Number.isNaN(d) ? Infinity : d;
  }
  if (!Array.isArray(actual) || actual.length !== expected.length) return Infinity;
  let largest = 0;
  for (let i = 0; i < expected.length; i++) {
    largest = Math.max(largest, largestDifference(actual[i], expected[i]));
  }
  return largest;
}

/**
 * Asserts |actual - expected| <= tol component-wise (numbers or arrays of numbers; Quaternion,
 * Complex and Matrix4 results are converted first). Booleans and strings compare exactly.
 */
export function assertClose(actual, expected, tol, label = '') {
  const a = plain(actual);
  const e = plain(expected);
  if (typeof e === 'boolean' || typeof e === 'string') {
    assert.equal(a, e, `${label}: actual ${show(a)}, expected ${show(e)}`);
    return;
  }
  const diff = largestDifference(a, e);
  if (!(diff <= tol)) {
    assert.fail(
      `${label}\n  actual:   ${show(a)}\n  expected: ${show(e)}\n  largest difference: ${diff} (tolerance ${tol})`,
    );
  }
}

/**
 * Asserts that `fn` throws a JS `Error` (not a WASM trap such as a Rust panic) whose message
 * contains `keyword` (case-insensitive); a returned value, NaN or not, is a failure.
 */
export function assertRefused(fn, keyword, label = '') {
  let result;
  try {
    result = fn();
  } catch (error) {
    assert.ok(error instanceof Error, `${label}: threw a non-Error ${show(error)}`);
    assert.ok(
      !(error instanceof WebAssembly.RuntimeError),
      `${label}: the WASM module trapped (a Rust panic?): ${error.message}`,
    );
    assert.ok(
      error.message.toLowerCase().includes(keyword.toLowerCase()),
      `${label}: message ${show(error.message)} does not mention ${show(keyword)}`,
    );
    return error;
  }
  assert.fail(`${label}: returned ${show(plain(result))} instead of throwing an Error mentioning ${show(keyword)}`);
}

/** Row-major 4x4 product of plain arrays, for hand checks. */
export function matMul(a, b) {
  const out = new Array(16).fill(0);
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) {
      for (let k = 0; k < 4; k++) out[4 * r + c] += a[4 * r + k] * b[4 * k + c];
    }
  }
  return out;
}
