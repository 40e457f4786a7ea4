// The exercises' JS API: exerciseTypes(), createExercise(type, seed), checkAnswer(type, seed,
// answer, hintsUsed?) and studentSeed(student, seed), from Node's test runner. The pinned
// statements and answers of tests/golden/exercises.tsv (written natively, checked in Chromium by
// tests/exercise.rs) must come out the same here; expected values are worked in the test.
import fs from 'node:fs';
import test from 'node:test';
import assert from 'node:assert/strict';

import { initSync, exerciseTypes, createExercise, checkAnswer, studentSeed } from '../../web/pkg/quaternion_playground.js';

initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

const TYPES = ['product', 'axis-angle', 'rotate', 'between-vectors', 'matrix', 'slerp', 'euler', 'gimbal'];
const golden = fs
  .readFileSync(new URL('../golden/exercises.tsv', import.meta.url), 'utf8')
  .split('\n')
  .filter((l) => l && !l.startsWith('#'))
  .map((l) => {
    const [type, seed, statement, answer] = l.split('\t');
    return { type, seed: Number(seed), statement, answer: answer.split(',').map(Number) };
  });

/** The Hamilton product of [w, x, y, z] arrays, formula (5.10) written out. */
function mul([a1, b1, c1, d1], [a2, b2, c2, d2]) {
  return [
    a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
    a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
    a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
    a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2,
  ];
}
const tuple = (n) => `(${n.join(', ')})`;

test('exerciseTypes lists the eight types in the lecture order with titles', () => {
  const list = exerciseTypes();
  assert.deepEqual(list.map((t) => t.type), TYPES);
  for (const t of list) assert.ok(t.title.length > 5 && t.misconceptions.length >= 3, JSON.stringify(t));
});

test('createExercise gives the given numbers by name, answerKind and sign as the issue states', () => {
  const keys = {
    product: ['p', 'q', 'form'], 'axis-angle': ['axis', 'angle'], rotate: ['q', 'v'], 'between-vectors': ['u', 'v'],
    matrix: ['q', 'layout'], slerp: ['q0', 'q1', 't'], euler: ['order', 'angles'], gimbal: ['order', 'angles'],
  };
  const kinds = { rotate: 'vector', matrix: 'matrix', gimbal: 'yes-no' };
  const either = ['axis-angle', 'between-vectors', 'euler', 'slerp'];
  for (const type of TYPES) {
    const e = createExercise(type, 42);
    assert.equal(e.type, type);
    assert.equal(e.seed, 42);
    assert.equal(typeof e.statement, 'string');
    assert.deepEqual(Object.keys(e.given).sort(), [...keys[type]].sort(), type);
    assert.equal(e.answerKind, kinds[type] ?? 'quaternion', type);
    assert.equal(e.sign, either.includes(type) ? 'either' : 'exact', type);
    assert.ok(e.hints.length <= 3 && e.hints.every((h) => h.penalty > 0 && h.penalty < 1), type);
    assert.ok(e.solution.length >= 2, type);
  }
  for (let seed = 0; seed < 50; seed++) {
    assert.ok(['pq', 'qp', 'pq*', 'p^-1'].includes(createExercise('product', seed).given.form));
    // The statement shows degrees; given.angle is radians.
    const a = createExercise('axis-angle', seed);
    const degrees = Number(a.statement.match(/θ = (-?\d+)°/)[1]);
    assert.ok(Math.abs(a.given.angle - (degrees * Math.PI) / 180) < 1e-12, `${a.statement}: ${a.given.angle}`);
  }
});

test('the pinned statements and answers come out the same in Node, and the pinned answer scores 1', () => {
  assert.equal(golden.length, 160);
  for (const g of golden) {
    const e = createExercise(g.type, g.seed);
    assert.equal(e.statement, g.statement, `${g.type} ${g.seed}`);
    const answer = g.type === 'gimbal' ? (g.answer[0] === 1 ? 'yes' : 'no')
      : g.type === 'matrix' ? [0, 3, 6].map((r) => g.answer.slice(r, r + 3).join(', ')).join('; ')
      : tuple(g.answer);
    const c = checkAnswer(g.type, g.seed, answer);
    assert.deepEqual([c.verdict, c.score, c.misconception], ['correct', 1, null], `${g.type} ${g.seed}: ${answer}: ${c.message}`);
  }
});

test('qp for pq is wrong with the tag order and half credit (Re pq = Re qp); hints cost their penalty', () => {
  let seen = 0;
  for (let seed = 0; seed < 40; seed++) {
    const e = createExercise('product', seed);
    if (e.given.form !== 'pq') continue;
    const { p, q } = e.given;
    const right = checkAnswer('product', seed, tuple(mul(p, q)));
    assert.equal(right.verdict, 'correct', right.message);
    const c = checkAnswer('product', seed, tuple(mul(q, p)));
    assert.deepEqual([c.verdict, c.score, c.misconception], ['wrong', 0.5, 'order'], c.message);
    assert.match(c.message, /qp/);
    assert.equal(checkAnswer('product', seed, tuple(mul(p, q)), 2).score, 0.9 * 0.8);
    seen++;
  }
  assert.ok(seen >= 5, `${seen} pq seeds`);
});

test('-q is right where the sign is either; invalid answers carry the calculator message and range', () => {
  const e = createExercise('axis-angle', 5);
  const [ax, ay, az] = e.given.axis;
  const n = Math.hypot(ax, ay, az);
  const h = e.given.angle / 2;
  const q = [Math.cos(h), (Math.sin(h) * ax) / n, (Math.sin(h) * ay) / n, (Math.sin(h) * az) / n];
  assert.equal(checkAnswer('axis-angle', 5, tuple(q)).score, 1);
  assert.equal(checkAnswer('axis-angle', 5, tuple(q.map((x) => -x))).score, 1);
  const bad = checkAnswer('product', 1, '1 + * 2');
  assert.deepEqual([bad.verdict, bad.score, bad.start, bad.end], ['invalid', 0, 4, 5]);
  assert.match(bad.message, /column 5/);
  assert.equal(bad.read, '');
});

test('bad arguments throw an Error with a clear message', () => {
  assert.throws(() => createExercise('nope', 1), /unknown exercise type "nope": use one of product, axis-angle/);
  assert.throws(() => createExercise(3, 1), /type must be a string/);
  for (const seed of [-1, 1.5, NaN, Infinity, '7', undefined, 2 ** 53]) {
    assert.throws(() => createExercise('slerp', seed), /seed must be a whole number from 0/, String(seed));
    assert.throws(() => checkAnswer('slerp', seed, '1'), /seed must be a whole number/, String(seed));
  }
  assert.throws(() => checkAnswer('slerp', 7, 42), /answer must be a string/);
  assert.throws(() => checkAnswer('slerp', 7, '1', 4), /hintsUsed/);
  assert.equal(checkAnswer('slerp', 7, '(1, 0, 0, 0)').verdict, 'wrong');
});

test('studentSeed is the same for a name and differs between names', () => {
  assert.equal(studentSeed('ada', 42), studentSeed('ada', 42));
  assert.notEqual(studentSeed('ada', 42), studentSeed('bob', 42));
  assert.ok(Number.isSafeInteger(studentSeed('ada', 42)));
});

test('attemptMessage passes only the attempt fields on, and refuses what is not an attempt', async () => {
  const { attemptMessage } = await import('../../web/lib/messages.js');
  const detail = { type: 'slerp', seed: 7, verdict: 'wrong', score: 0.5, misconception: 'nlerp', answer: '(1, 0, 0, 0)', extra: 'dropped' };
  assert.deepEqual(attemptMessage(detail, 'exercise'), {
    type: 'quat-playground:attempt', scene: 'exercise',
    attempt: { type: 'slerp', seed: 7, verdict: 'wrong', score: 0.5, misconception: 'nlerp', answer: '(1, 0, 0, 0)' },
  });
  assert.equal(attemptMessage({ ...detail, misconception: 3 }, 'exercise').attempt.misconception, null);
  for (const bad of [null, 'x', {}, { ...detail, seed: '7' }, { ...detail, score: undefined }]) assert.equal(attemptMessage(bad, 'exercise'), null);
});
