// End-to-end tests of the conventions scene, in headless Chromium: the settings chosen here
// change the readouts of every scene (checked on the axis-angle scene); R_q v and v R_q^T give
// the same v' as the core computes it independently in node; bad input shows a message beside
// its field and keeps the last good state; presets; orbiting the picture by dragging.
// Screenshot for a human: test-results/screenshots/conventions.png (and -light, -lecture).
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import { assertNoProblems, canvasStats, changed, f4, openPage, readout, screenshot, sleep, startSuite, tuple, typeInto } from './harness.mjs';

let suite;
let core;

before(async () => {
  suite = await startSuite(); // checks web/pkg first, with a clear message when it is missing
  core = await import('../../web/pkg/quaternion_playground.js');
  core.initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });
});

after(async () => {
  await suite?.stop();
});

/** The message shown beside the field named `name`. */
async function fieldMessage(page, name) {
  const id = await page.locator(`[data-field="${name}"]`).getAttribute('aria-describedby');
  return (await page.locator(`#${id}`).textContent()) ?? '';
}

async function open(hash = '#conventions', options) {
  const opened = await openPage(suite.browser, `${suite.server.url}${hash}`, options);
  await opened.page.waitForFunction(() => window.__qp.scene === 'conventions');
  return opened;
}

describe('the Conventions scene', () => {
  test('loads with no problems and shows 60 degrees about (1, 2, 2) in both conventions', async () => {
    const { context, page, problems } = await open();
    try {
      await sleep(200);
      const stats = await canvasStats(page, { colors: { x: [230, 57, 70], y: [42, 157, 80], z: [40, 110, 230] } });
      assert.ok(stats.drawnFraction > 0.01, `blank canvas (${stats.drawnFraction})`);
      for (const [name, n] of Object.entries(stats.counts)) assert.ok(n > 50, `the ${name} axis is drawn in its colour (${n} pixels)`);
      // By hand: q = (cos 30, sin 30 (1, 2, 2) / 3) = (0.8660, 0.1667, 0.3333, 0.3333).
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.8660, 0.1667, 0.3333, 0.3333)');
      assert.equal(await readout(page, 'angle θ'), '1.0472 rad');
      // v' = R_q (1, 0, 0), from the core loaded in node (not from the page).
      const q = core.Quaternion.rotationAxis(1, 2, 2, Math.PI / 3);
      const R = core.Matrix4.rotationQuaternion(q);
      const expected = R.transformPoint(1, 0, 0);
      q.free();
      R.free();
      assert.equal(await readout(page, 'v′ = R_q v'), tuple(expected));
      assert.equal(await readout(page, 'v′ = v R_qᵀ'), tuple(expected));
      assert.equal(await readout(page, 'v′ = q v q⁻¹'), tuple(expected));
      assert.match(await readout(page, 'difference'), /the same v′ up to rounding/);
      assert.match(await page.locator('[data-compare="wxyz"]').textContent(), /✓ chosen/);
      assert.doesNotMatch(await page.locator('[data-compare="xyzw"]').textContent(), /✓ chosen/);
      assert.match(await page.locator('.formula').textContent(), /0\.556/, 'the formula shows the live numbers');
      assert.ok((await page.getAttribute('.scene-canvas', 'aria-label')).includes('counter-clockwise'));
      await screenshot(page, 'conventions');
      await assertNoProblems(page, problems, '#conventions');
    } finally {
      await context.close();
    }
  });

  test('typing an axis, an angle and a vector gives the v′ of the lecture’s formula in both forms', async () => {
    const { context, page, problems } = await open();
    try {
      const before = await canvasStats(page);
      for (const [name, value] of [['axis-x', 0], ['axis-y', 0], ['axis-z', 1], ['angle', 0.5], ['v-x', 2], ['v-y', 1]]) await typeInto(page, name, value);
      // About z by theta: (x, y, 0) -> (x cos - y sin, x sin + y cos, 0), here (2, 1, 0), theta = 0.5.
      const [c, s] = [Math.cos(0.5), Math.sin(0.5)];
      const expected = [2 * c - s, 2 * s + c, 0];
      assert.equal(await readout(page, 'v′ = R_q v'), tuple(expected));
      assert.equal(await readout(page, 'v′ = v R_qᵀ'), tuple(expected));
      // q = (cos 0.25, 0, 0, sin 0.25).
      assert.equal(await readout(page, 'q'), `(w, x, y, z) = ${tuple([Math.cos(0.25), 0, 0, Math.sin(0.25)])}`);
      const afterStats = await canvasStats(page);
      assert.ok((await changed(page, before, afterStats)) > 0.005, 'the picture changed');
      await assertNoProblems(page, problems, 'typing');
    } finally {
      await context.close();
    }
  });

  test('bad values show a message beside the field and keep the last good state', async () => {
    const { context, page, problems } = await open();
    try {
      const state = async () => Promise.all(['q', 'angle θ', 'axis a', 'v′ = R_q v'].map((n) => readout(page, n)));
      const good = await state();
      for (const [text, message] of [
        ['', /type a number/],
        ['abc', /is not a number/],
        ['1e400', /too large/],
      ]) {
        await typeInto(page, 'angle', text);
        assert.match(await fieldMessage(page, 'angle'), message, `angle ${JSON.stringify(text)}`);
        assert.equal(await page.getAttribute('[data-field="angle"]', 'aria-invalid'), 'true');
        assert.deepEqual(await state(), good, `angle ${JSON.stringify(text)} keeps the state`);
      }
      // The scene's singular input: the zero axis. (1, 2, 2) -> (0, 2, 2) -> (0, 0, 2) -> (0, 0, 0).
      await typeInto(page, 'axis-x', 0);
      await typeInto(page, 'axis-y', 0);
      const lastGood = await state();
      assert.equal(lastGood[2], '(0.0000, 0.0000, 1.0000)');
      await typeInto(page, 'axis-z', 0);
      assert.match(await fieldMessage(page, 'axis-z'), /no direction/);
      assert.deepEqual(await state(), lastGood, 'the zero axis keeps the last good axis');
      // A vector so large that v' overflows: (1.7e308, 1.7e308, 0) turned 60 degrees about z has
      // y' = (sin 60 + cos 60) 1.7e308 = 2.3e308, beyond the largest double (1.8e308).
      await typeInto(page, 'v-x', '1.7e308');
      const large = await state();
      await typeInto(page, 'v-y', '1.7e308');
      assert.match(await fieldMessage(page, 'v-y'), /too large/);
      assert.deepEqual(await state(), large, 'the overflowing v keeps the last good v');
      await assertNoProblems(page, problems, 'bad input');
    } finally {
      await context.close();
    }
  });

  test('presets: 90° about z takes x to y, 90° about x takes y to z, q → −q keeps R_q and v′', async () => {
    const { context, page, problems } = await open();
    try {
      const h = f4(Math.SQRT1_2);
      await page.getByRole('button', { name: '90° about z (x → y)' }).click();
      assert.equal(await readout(page, 'q'), `(w, x, y, z) = (${h}, 0.0000, 0.0000, ${h})`);
      assert.equal(await readout(page, 'v′ = R_q v'), '(0.0000, 1.0000, 0.0000)');
      assert.equal(await readout(page, 'v′ = v R_qᵀ'), '(0.0000, 1.0000, 0.0000)');
      const formula = await page.locator('.formula').textContent();
      await page.getByRole('button', { name: 'q → −q (θ + 360°)' }).click();
      assert.equal(await readout(page, 'q'), `(w, x, y, z) = (-${h}, 0.0000, 0.0000, -${h})`);
      assert.equal(await readout(page, 'v′ = v R_qᵀ'), '(0.0000, 1.0000, 0.0000)');
      assert.equal(await readout(page, 'angle θ'), f4(Math.PI / 2 + 2 * Math.PI) + ' rad');
      const after = await page.locator('.formula').textContent();
      assert.equal(after.replace(/^.*?Column/s, ''), formula.replace(/^.*?Column/s, ''), 'R_q and R_qᵀ do not change from q to −q');
      await page.getByRole('button', { name: '90° about x (y → z)' }).click();
      assert.equal(await readout(page, 'v′ = R_q v'), '(0.0000, 0.0000, 1.0000)');
      assert.equal(await page.inputValue('[data-field="v-y"]'), '1', 'the preset shows its v in the fields');
      await page.getByRole('button', { name: 'Reset', exact: true }).click();
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.8660, 0.1667, 0.3333, 0.3333)');
      await assertNoProblems(page, problems, 'presets');
    } finally {
      await context.close();
    }
  });

  test('dragging the picture orbits the camera and leaves the numbers alone', async () => {
    const { context, page, problems } = await open();
    try {
      const before = await canvasStats(page);
      const numbers = await readout(page, 'v′ = R_q v');
      const box = await page.locator('.scene-canvas').boundingBox();
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 40, { steps: 6 });
      await page.mouse.up();
      const afterStats = await canvasStats(page);
      assert.ok((await changed(page, before, afterStats)) > 0.01, 'the picture turned');
      assert.equal(await readout(page, 'v′ = R_q v'), numbers);
      await page.locator('.scene-canvas').focus();
      await page.keyboard.press('ArrowLeft');
      const keyed = await canvasStats(page);
      assert.ok((await changed(page, afterStats, keyed)) > 0.005, 'the arrow keys orbit too');
      await assertNoProblems(page, problems, 'drag');
    } finally {
      await context.close();
    }
  });

  test('choosing (x, y, z, w), degrees and 2 decimals here changes the readouts of another scene', async () => {
    const { context, page, problems } = await open();
    try {
      // Keyboard: the order group is a radio group; the right arrow picks the next option.
      await page.locator('[data-choice="order"][value="wxyz"]').focus();
      await page.keyboard.press('ArrowRight');
      assert.ok(await page.locator('[data-choice="order"][value="xyzw"]').isChecked());
      // Mouse: click the label of the degrees option.
      await page.locator('label', { hasText: 'degrees' }).first().click();
      assert.ok(await page.locator('[data-choice="angle-unit"][value="deg"]').isChecked());
      assert.equal(await readout(page, 'q'), '(x, y, z, w) = (0.1667, 0.3333, 0.3333, 0.8660)');
      assert.equal(await readout(page, 'angle θ'), '60.00°');
      assert.match(await page.locator('[data-compare="xyzw"]').textContent(), /✓ chosen/);
      assert.match(await page.locator('[data-compare="deg"]').textContent(), /✓ chosen/);
      assert.equal(await page.inputValue('[data-field="angle"]'), '60', 'the angle field is in degrees now');
      // Typing 90 (degrees) about z takes x to y.
      for (const [name, value] of [['axis-x', 0], ['axis-y', 0], ['axis-z', 1], ['angle', 90]]) await typeInto(page, name, value);
      assert.equal(await readout(page, 'v′ = R_q v'), '(0.0000, 1.0000, 0.0000)');
      await page.locator('[data-field="digits"]').fill('2');
      assert.equal(await readout(page, 'v′ = R_q v'), '(0.00, 1.00, 0.00)');

      await page.evaluate(() => {
        location.hash = 'axis-angle';
      });
      await page.waitForFunction(() => window.__qp.scene === 'axis-angle');
      await page.getByRole('button', { name: '90° about x' }).click();
      // By hand: 90 degrees about x is (cos 45, sin 45, 0, 0), shown as (x, y, z, w), 2 decimals.
      assert.equal(await readout(page, 'q'), '(x, y, z, w) = (0.71, 0.00, 0.00, 0.71)');
      assert.equal(await readout(page, 'angle θ'), '90.00°');

      await page.evaluate(() => {
        location.hash = 'conventions';
      });
      await page.waitForFunction(() => window.__qp.scene === 'conventions');
      assert.ok(await page.locator('[data-choice="order"][value="xyzw"]').isChecked(), 'the choice is shown on return');
      await page.getByRole('button', { name: 'Reset settings to defaults' }).click();
      assert.ok(await page.locator('[data-choice="order"][value="wxyz"]').isChecked());
      // The scene kept the state it was left with (90° about z): by hand (cos 45°, 0, 0, sin 45°).
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.7071, 0.0000, 0.0000, 0.7071)');
      assert.equal(await readout(page, 'angle θ'), '1.5708 rad');
      await assertNoProblems(page, problems, 'settings');
    } finally {
      await context.close();
    }
  });

  test('looks right in light mode and in lecture-hall mode', async () => {
    const { context, page, problems } = await open('#conventions', { colorScheme: 'light' });
    try {
      await screenshot(page, 'conventions-light');
      await page.click('#lecture-toggle');
      await sleep(200);
      const stats = await canvasStats(page);
      assert.ok(stats.drawnFraction > 0.01);
      await screenshot(page, 'conventions-lecture');
      await assertNoProblems(page, problems, 'light and lecture');
    } finally {
      await context.close();
    }
  });
});
