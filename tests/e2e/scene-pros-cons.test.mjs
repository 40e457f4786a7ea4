// End-to-end test of the pros-and-cons scene (#pros-cons): the memory table reads the real types' sizes, the
// drift readouts follow an independent f32 simulation and drop when renormalizing is switched
// on, the presets and a typed quaternion decode to the hand-derived axis and angle, bad input
// gets a message beside its field while the scene keeps its last good state, and the canvas
// changes with every interaction.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import { assertNoProblems, canvasStats, changed, openPage, readout, screenshot, startSuite, typeInto } from './harness.mjs';

const pkg = new URL('../../web/pkg/', import.meta.url);
const { initSync, Quaternion } = await import(new URL('quaternion_playground.js', pkg));
initSync({ module: fs.readFileSync(new URL('quaternion_playground_bg.wasm', pkg)) });

let suite;
before(async () => {
  suite = await startSuite();
});
after(async () => {
  await suite?.stop();
});

/** The first number of a readout such as "2.29e-8 (renormalized, k = 1; 1.73e-3 without)". */
const leading = (text) => Number.parseFloat(text);

/** The message beside the field named `name`. */
const fieldMessage = (page, name) => page.locator(`[data-field="${name}"] + .field-message`).first().textContent();

/** Clicks the preset button labelled `label`. */
const preset = (page, label) => page.locator(`.presets button[data-preset="${label}"]`).click();

/**
 * An independent f32 simulation of the drift experiment in plain JS: the step
 * (cos(a/2), v sin(a/2)) rounded once to f32, then N Hamilton products q <- q s with every
 * operation rounded to f32 (Math.fround), and ||q| - 1| measured in f64.
 */
function f32NormDrift(steps, angle, axis) {
  const f = Math.fround;
  const len = Math.hypot(...axis);
  const [s, c] = [Math.sin(angle / 2), Math.cos(angle / 2)];
  const step = [c, (axis[0] / len) * s, (axis[1] / len) * s, (axis[2] / len) * s].map(f);
  let q = [1, 0, 0, 0];
  const [q0, q1, q2, q3] = step;
  for (let i = 0; i < steps; i++) {
    const [p0, p1, p2, p3] = q;
    q = [
      f(f(f(f(p0 * q0) - f(p1 * q1)) - f(p2 * q2)) - f(p3 * q3)),
      f(f(f(f(p0 * q1) + f(p1 * q0)) + f(p2 * q3)) - f(p3 * q2)),
      f(f(f(f(p0 * q2) - f(p1 * q3)) + f(p2 * q0)) + f(p3 * q1)),
      f(f(f(f(p0 * q3) + f(p1 * q2)) - f(p2 * q1)) + f(p3 * q0)),
    ];
  }
  return Math.abs(Math.hypot(...q) - 1);
}

describe('pros and cons', () => {
  test('loads with no problems, and the memory table reads 4 vs 9 vs 16 floats', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#pros-cons`);
    try {
      assert.equal(await page.evaluate(() => window.__qp.scene), 'pros-cons');
      const stats = await canvasStats(page);
      assert.ok(stats.drawnFraction > 0.05, `canvas drawn: ${stats.drawnFraction}`);
      // By hand: w, x, y, z is 4 floats; a 3x3 matrix 9 and a 4x4 matrix 16; an f32 is 4 bytes,
      // an f64 8; Euler angles are 3 floats.
      const expected = {
        'Euler angles': [3, 12, 24],
        quaternion: [4, 16, 32],
        '3x3 matrix': [9, 36, 72],
        '4x4 matrix': [16, 64, 128],
      };
      for (const [name, [floats, bytes, bytes64]] of Object.entries(expected)) {
        assert.equal(await readout(page, `${name} floats`), String(floats), `${name} floats`);
        assert.equal(await readout(page, `${name} bytes`), String(bytes), `${name} bytes (f32)`);
        assert.equal(await readout(page, `${name} bytes f64`), String(bytes64), `${name} bytes (f64)`);
      }
      const formula = await page.locator('.formula').getAttribute('data-tex');
      assert.match(formula, /\{4\}.*\{9\}.*\{16\}.*16 < 36 < 64/, `formula: ${formula}`);
      await assertNoProblems(page, problems, 'loading #pros-cons');
    } finally {
      await context.close();
    }
  });

  test('the drift follows an f32 simulation, and renormalizing lowers the final error', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#pros-cons`);
    try {
      await page.locator('[data-field="steps"]').selectOption('1000');
      assert.match(await readout(page, 'N'), /^1000 steps of 0\.0100 rad about \(1\.0000, 2\.0000, 3\.0000\)/);
      const raw = leading(await readout(page, 'quaternion drift'));
      const simulated = f32NormDrift(1000, 0.01, [1, 2, 3]);
      assert.ok(raw / simulated > 0.5 && raw / simulated < 2, `quaternion drift ${raw} vs JS f32 simulation ${simulated}`);
      const rawMatrix = leading(await readout(page, 'matrix drift'));
      assert.ok(rawMatrix > 1e-6, `matrix drift ${rawMatrix}`);

      const off = await canvasStats(page);
      await page.locator('[data-field="renormalize"]').check();
      const fixed = leading(await readout(page, 'quaternion drift'));
      const fixedMatrix = leading(await readout(page, 'matrix drift'));
      assert.ok(fixed < raw / 10, `renormalized ${fixed} vs ${raw}`);
      assert.ok(fixed <= 3e-7, `q / |q| in f32 is unit to a few ulps: ${fixed}`);
      assert.ok(fixedMatrix < rawMatrix / 10, `Gram-Schmidt ${fixedMatrix} vs ${rawMatrix}`);
      assert.match(await readout(page, 'quaternion drift'), /renormalized, k = 1; .* without/);
      const on = await canvasStats(page);
      assert.ok((await changed(page, off, on)) > 0.002, 'the renormalized curves appear');

      // The field notes' size: 1e5 steps; the default step count.
      await page.locator('[data-field="steps"]').selectOption('100000');
      assert.match(await readout(page, 'N'), /^100000 steps/);
      await page.locator('[data-field="renormalize"]').uncheck();
      const big = leading(await readout(page, 'quaternion drift'));
      assert.ok(big > raw, `1e5 steps drift more than 1e3: ${big} vs ${raw}`);
      await assertNoProblems(page, problems, 'drift');
    } finally {
      await context.close();
    }
  });

  test('presets and a typed quaternion decode to the axis and angle derived by hand', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#pros-cons`);
    try {
      await preset(page, '180° about y');
      // (cos 90°, sin 90° (0, 1, 0)) = (0, 0, 1, 0).
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.0000, 0.0000, 1.0000, 0.0000)');
      assert.equal(await readout(page, 'angle θ'), '3.1416 rad');
      const before = await canvasStats(page);
      await preset(page, 'q vs −q');
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.0000, 0.0000, -1.0000, 0.0000)');
      assert.equal(await readout(page, 'axis'), '(0.0000, 1.0000, 0.0000)', 'same axis');
      assert.equal(await readout(page, 'angle θ'), '3.1416 rad', 'same angle');
      assert.match(await readout(page, 'why hard to read'), /same rotation/);

      await preset(page, 'Gimbal lock (pitch 90°)');
      assert.match(await readout(page, 'Euler ZYX'), /pitch 1\.5708 rad.*\* gimbal lock/);

      await preset(page, '90° about x');
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.7071, 0.7071, 0.0000, 0.0000)');
      assert.equal(await readout(page, 'axis'), '(1.0000, 0.0000, 0.0000)');
      assert.equal(await readout(page, 'angle θ'), '1.5708 rad');
      assert.equal(await readout(page, 'Euler ZYX'), 'yaw 0.0000 rad, pitch 0.0000 rad, roll 1.5708 rad');

      // Typed (0.5, 0.5, 0.5, 0.5): cos(θ/2) = 0.5 gives θ = 120° = 2.0944 rad, and
      // sin(θ/2) = √3/2, so the axis is (0.5, 0.5, 0.5) / (√3/2) = (1, 1, 1)/√3 = 0.5774 each.
      for (const name of ['w', 'x', 'y', 'z']) await typeInto(page, `q-${name}`, '0.5');
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.5000, 0.5000, 0.5000, 0.5000)');
      assert.equal(await readout(page, 'axis'), '(0.5774, 0.5774, 0.5774)');
      assert.equal(await readout(page, 'angle θ'), '2.0944 rad');
      assert.equal(await readout(page, 'from'), 'typed');
      // The core's own decoding agrees.
      const q = new Quaternion(0.5, 0.5, 0.5, 0.5);
      try {
        const [, , , angle] = q.toAxisAngle();
        assert.equal(await readout(page, 'angle θ'), `${angle.toFixed(4)} rad`);
      } finally {
        q.free();
      }
      const afterTyping = await canvasStats(page);
      assert.ok((await changed(page, before, afterTyping)) > 0.002, 'the cube turned');

      // Drag on the canvas: the cube's camera orbits.
      await page.locator('.scene-canvas').scrollIntoViewIfNeeded();
      const box = await page.locator('.scene-canvas').boundingBox();
      await page.mouse.move(box.x + box.width * 0.8, box.y + box.height * 0.2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width * 0.8 + 60, box.y + box.height * 0.2 + 20, { steps: 5 });
      await page.mouse.up();
      const dragged = await canvasStats(page);
      const moved = await changed(page, afterTyping, dragged);
      assert.ok(moved > 0.001, `dragging orbits the cube: ${moved}`);
      await screenshot(page, 'pros-cons');
      await assertNoProblems(page, problems, 'presets and typing');
    } finally {
      await context.close();
    }
  });

  test('bad input gets a message beside the field, and the scene keeps its last good state', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#pros-cons`);
    try {
      const good = await readout(page, 'q');
      for (const [value, pattern] of [
        ['', /type a number/],
        ['abc', /is not a number/],
        ['1e400', /too large/],
      ]) {
        await typeInto(page, 'q-w', value);
        assert.match(await fieldMessage(page, 'q-w'), pattern, `w = ${JSON.stringify(value)}`);
        assert.equal(await readout(page, 'q'), good, `w = ${JSON.stringify(value)} keeps q`);
      }
      // The singular input: the zero quaternion has no axis and angle.
      await typeInto(page, 'q-w', '0');
      const kept = await readout(page, 'q');
      assert.equal(kept, '(w, x, y, z) = (0.0000, 0.7071, 0.0000, 0.0000)');
      await typeInto(page, 'q-x', '0');
      assert.match(await fieldMessage(page, 'q-x'), /zero quaternion/);
      assert.equal(await readout(page, 'q'), kept, 'the zero quaternion keeps the last good q');
      assert.equal(await page.getAttribute('[data-field="q-x"]', 'aria-invalid'), 'true');

      // The drift's singular input: the zero axis.
      await typeInto(page, 'axis-x', '0');
      await typeInto(page, 'axis-y', '0');
      const lastGood = await readout(page, 'quaternion drift');
      assert.match(await readout(page, 'N'), /about \(0\.0000, 0\.0000, 3\.0000\)/);
      await typeInto(page, 'axis-z', '0');
      assert.match(await fieldMessage(page, 'axis-z'), /rotation axis \(0, 0, 0\) has no direction/);
      assert.match(await readout(page, 'N'), /about \(0\.0000, 0\.0000, 3\.0000\)/, 'the last good axis stays');
      assert.equal(await readout(page, 'quaternion drift'), lastGood, 'the last good experiment stays');
      await typeInto(page, 'step-angle', '1e400');
      assert.match(await fieldMessage(page, 'step-angle'), /too large/);
      await typeInto(page, 'step-angle', 'x');
      assert.match(await fieldMessage(page, 'step-angle'), /not a number/);
      assert.match(await readout(page, 'N'), /steps of 0\.0100 rad/);

      // Reset brings everything back.
      await page.getByRole('button', { name: 'Reset' }).click();
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.7071, 0.7071, 0.0000, 0.0000)');
      assert.match(await readout(page, 'N'), /about \(1\.0000, 2\.0000, 3\.0000\)/);
      await assertNoProblems(page, problems, 'bad input');
    } finally {
      await context.close();
    }
  });

  test('readouts follow the settings: degrees and the (x, y, z, w) order', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#pros-cons`);
    try {
      // The Conventions scene stores these settings; the page reads them when it starts.
      await page.evaluate(() => localStorage.setItem('quaternion-playground.settings.v1', JSON.stringify({ angleUnit: 'deg', order: 'xyzw' })));
      await page.reload();
      await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
      assert.equal(await readout(page, 'q'), '(x, y, z, w) = (0.7071, 0.0000, 0.0000, 0.7071)');
      assert.equal(await readout(page, 'angle θ'), '90.00°');
      assert.match(await readout(page, 'angle error'), /°, matrix .*°$/);
      assert.equal(await page.inputValue('[data-field="step-angle"]'), '0.572958', 'the step angle field in degrees');
      await assertNoProblems(page, problems, 'settings');
    } finally {
      await context.close();
    }
  });
});
