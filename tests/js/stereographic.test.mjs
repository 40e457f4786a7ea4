// The stereographic projection in the JS API (README, "The JavaScript API"): q.stereographic()
// and Quaternion.fromStereographic(x, y, z), from Node's test runner. Expected values by hand:
// s(q) = (x, y, z)/(1 + w) for the unit q, and s⁻¹(p) = ((1 - |p|²), 2p)/(1 + |p|²).
import fs from 'node:fs';
import test from 'node:test';
import assert from 'node:assert/strict';

import { initSync, Quaternion } from '../../web/pkg/quaternion_playground.js';
import { mulberry32, randomUnitArray, assertClose, assertRefused } from './helpers.mjs';

initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

test('stereographic: 1 goes to [0, 0, 0], i to [1, 0, 0], and 2j (normalized first) to [0, 1, 0]', () => {
  assertClose(Quaternion.identity().stereographic(), [0, 0, 0], 1e-15, 's(1)');
  assertClose(new Quaternion(0, 1, 0, 0).stereographic(), [1, 0, 0], 1e-15, 's(i)');
  assertClose(new Quaternion(0, 0, 2, 0).stereographic(), [0, 1, 0], 1e-15, 's(2j)');
  assert.ok(Array.isArray(Quaternion.identity().stereographic()), 'a real JS Array');
});

test('stereographic: the rotation by 90° about z lands at tan(22.5°) on the z axis', () => {
  // (cos 45°, 0, 0, sin 45°)/(1 + cos 45°) = tan(22.5°) (0, 0, 1).
  const q = Quaternion.rotationAxis(0, 0, 1, Math.PI / 2);
  assertClose(q.stereographic(), [0, 0, Math.tan(Math.PI / 8)], 1e-15, 's(90° about z)');
});

test('stereographic: q = -1, the projection point, throws an Error that says so; so does 0', () => {
  assertRefused(() => new Quaternion(-1, 0, 0, 0).stereographic(), 'projection point', '-1');
  assertRefused(() => new Quaternion(-2, 0, 0, 0).stereographic(), 'projection point', '-2');
  assertRefused(() => new Quaternion(0, 0, 0, 0).stereographic(), 'zero quaternion', '0');
  // The module keeps working.
  assertClose(new Quaternion(0, 0, 0, 1).stereographic(), [0, 0, 1], 1e-15, 's(k) after the errors');
});

test('fromStereographic: [1, 0, 0] gives i, [0, 0, 0] gives 1, and it inverts stereographic', () => {
  assertClose(Quaternion.fromStereographic(1, 0, 0), [0, 1, 0, 0], 1e-15, 's⁻¹(1, 0, 0)');
  assertClose(Quaternion.fromStereographic(0, 0, 0), [1, 0, 0, 0], 1e-15, 's⁻¹(0)');
  // s⁻¹(0, 2, 0) = (1 - 4, 0, 4, 0)/5 = (-0.6, 0, 0.8, 0).
  assertClose(Quaternion.fromStereographic(0, 2, 0), [-0.6, 0, 0.8, 0], 1e-15, 's⁻¹(0, 2, 0)');
  const rand = mulberry32(14);
  for (let i = 0; i < 200; i++) {
    const a = randomUnitArray(rand);
    const q = new Quaternion(...a);
    assertClose(Quaternion.fromStereographic(...q.stereographic()), a, 1e-12, `s⁻¹(s(${a}))`);
  }
  assertRefused(() => Quaternion.fromStereographic(NaN, 0, 0), 'finite', 'NaN');
});
