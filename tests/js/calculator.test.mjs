// The calculator's JS API, `evaluate(source, variables?, digits?)`, from Node's test runner.
// Part 1 runs tests/vectors/calculator-examples.json (shared with tests/calculator.rs; expected
// values derived by hand there). Part 2 checks the contract of the JS boundary: the result's
// shape, the thrown Error's start/end, variables, digits.
import fs from 'node:fs';
import test from 'node:test';
import assert from 'node:assert/strict';

import { initSync, evaluate, calculatorFunctions } from '../../web/pkg/quaternion_playground.js';
import { assertClose, assertRefused } from './helpers.mjs';

initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

const table = JSON.parse(fs.readFileSync(new URL('../vectors/calculator-examples.json', import.meta.url), 'utf8'));

test('every worked example of the shared table gives its hand-derived kind and value', () => {
  assert.ok(table.examples.length >= 60);
  for (const c of table.examples) {
    const r = evaluate(c.source, c.variables);
    assert.equal(r.kind, c.kind, `${JSON.stringify(c.source)}: kind (${c.why})`);
    assertClose(r.value, c.value, c.tol, `${JSON.stringify(c.source)} (${c.why})`);
  }
});

test('every bad input of the shared table throws an Error naming the column, with start and end', () => {
  assert.ok(table.errors.length >= 30);
  for (const c of table.errors) {
    const error = assertRefused(() => evaluate(c.source), c.message, JSON.stringify(c.source));
    assert.deepEqual([error.start, error.end], [c.start, c.end], `${JSON.stringify(c.source)}: range of ${JSON.stringify(error.message)}`);
  }
});

test('1 + * 2 throws "expected a number or \'(\' at column 5" with start 4 and end 5', () => {
  const error = assertRefused(() => evaluate('1 + * 2'), "expected a number or '(' at column 5");
  assert.equal(error.start, 4);
  assert.equal(error.end, 5);
  assert.equal('1 + * 2'.slice(error.start, error.end), '*');
});

test('a result has kind, value, text, steps and lines as plain data', () => {
  const r = evaluate('a = 1 + 2i\na (3 + 4i)');
  assert.equal(r.kind, 'complex');
  assert.deepEqual(r.value, [-5, 10]); // (3 - 8) + (4 + 6)i
  assert.equal(r.text, '-5 + 10i');
  assert.equal(r.steps.length, 1);
  assert.equal(r.steps[0].lines.at(-1), '= -5 + 10i');
  assert.equal(r.steps[0].matrix, undefined, 'a complex product has no 4x4 matrix');
  assert.deepEqual(
    r.lines.map((l) => [l.line, l.name, l.kind, l.value]),
    [
      [1, 'a', 'complex', [1, 2]],
      [2, null, 'complex', [-5, 10]],
    ],
  );
  assert.equal(r.stepsOmitted, 0);
});

test('a quaternion product carries its matrix form P q = pq, P row by row', () => {
  const r = evaluate('(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)');
  const { left, right, result } = r.steps[0].matrix;
  // P of p = (1, 2, 3, 4) from the lecture: rows (p0 -p1 -p2 -p3), (p1 p0 -p3 p2), (p2 p3 p0 -p1), (p3 -p2 p1 p0).
  assert.deepEqual(left, [1, -2, -3, -4, 2, 1, -4, 3, 3, 4, 1, -2, 4, -3, 2, 1]);
  assert.deepEqual(right, [5, 6, 7, 8]);
  assert.deepEqual(result, [-60, 12, 30, 24]);
  // P q by hand equals the result.
  const pq = [0, 1, 2, 3].map((row) => [0, 1, 2, 3].reduce((s, col) => s + left[4 * row + col] * right[col], 0));
  assert.deepEqual(pq, result);
});

test('the scene p and q are known by name; a number is real, 2/3/4 numbers complex/vector/quaternion', () => {
  const vars = { p: [1, 1, 2, 0], q: [2, 0, 1, 1], t: 0.5, z: [3, 4], v: [1, 2, 3] };
  assertClose(evaluate('p q', vars).value, [0, 4, 4, 2], 0, 'pq by (5.10)');
  assertClose(evaluate('t', vars).value, [0.5], 0, 't');
  assert.equal(evaluate('z', vars).kind, 'complex');
  assertClose(evaluate('norm(z)', vars).value, [5], 0, '|3 + 4i|');
  assert.equal(evaluate('v', vars).kind, 'vector');
  assertClose(evaluate('v + v', vars).value, [2, 4, 6], 0, 'v + v');
  assertRefused(() => evaluate('1', { p: [1, 2, 3, 4, 5] }), 'array of 2');
  assertRefused(() => evaluate('1', { p: 'one' }), 'must be a number');
  assertRefused(() => evaluate('1', { p: [1, Number.NaN, 0, 0] }), 'not finite');
  assertRefused(() => evaluate('1', { i: 2 }), 'cannot assign to i');
  assertRefused(() => evaluate('1', [1, 2]), 'variables must be an object');
  assertRefused(() => evaluate('x', { p: [1, 0, 0, 0] }), "unknown name 'x'");
});

test('digits sets the decimals of the working; a bad digits value throws', () => {
  assert.equal(evaluate('inv(3k)', undefined, 2).steps[0].lines.at(-1), 'q^-1 = (-3k) / 9 = -0.33k');
  assert.equal(evaluate('inv(3k)', undefined, 6).steps[0].lines.at(-1), 'q^-1 = (-3k) / 9 = -0.333333k');
  assertRefused(() => evaluate('1', undefined, 13), 'digits');
  assertRefused(() => evaluate('1', undefined, 1.5), 'digits');
});

test('start and end are string indices, also after characters outside the BMP', () => {
  // '𝑥' (U+1D465) is one character but two UTF-16 code units: the range covers both.
  const source = '𝑥 $';
  const error = assertRefused(() => evaluate(source), 'is not part');
  assert.equal(source.slice(error.start, error.end), '𝑥');
  const later = '1 + 𝑥';
  const e2 = assertRefused(() => evaluate(later), 'is not part');
  assert.equal(later.slice(e2.start, e2.end), '𝑥');
});

test('the module keeps working after thousands of bad inputs', () => {
  for (let n = 0; n < 2000; n++) {
    assert.throws(() => evaluate(`${'('.repeat(n % 90)}1 + * ${n}`));
  }
  assert.deepEqual(evaluate('ij').value, [0, 0, 0, 1]);
});

test('calculatorFunctions lists every function with its parameters', () => {
  const names = calculatorFunctions().map((f) => f.name);
  for (const name of ['conj', 'norm', 'inv', 'normalize', 'dot', 'exp', 'log', 'pow', 're', 'scalar', 'vec', 'axis', 'angle', 'rot', 'rotate', 'slerp', 'deg', 'rad']) {
    assert.ok(names.includes(name), `${name} is listed`);
  }
  assert.equal(calculatorFunctions().find((f) => f.name === 'rot').parameters, 'axis x, axis y, axis z, angle');
});
