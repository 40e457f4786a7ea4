// The gimbal-lock scene in Chromium: typing an angle, the lock preset, a quaternion turn, the
// interpolation preset and the t slider give the numbers the core computes (checked here against
// the built web/pkg in node and by hand); bad typed values are refused beside the field.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import { assertNoProblems, canvasStats, changed, openPage, quat, readout, screenshot, startSuite, typeInto } from './harness.mjs';
import { initSync, Quaternion, slerp } from '../../web/pkg/quaternion_playground.js';

initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

const deg = (d) => (d * Math.PI) / 180;

let suite;
before(async () => {
  suite = await startSuite();
});
after(async () => {
  await suite?.stop();
});

async function open() {
  const opened = await openPage(suite.browser, `${suite.server.url}#gimbal`);
  assert.equal(await opened.page.evaluate(() => window.__qp.scene), 'gimbal');
  return opened;
}

const fieldMessage = async (page, name) => {
  const input = page.locator(`[data-field="${name}"]`).first();
  const id = await input.getAttribute('aria-describedby');
  return page.locator(`#${id}`).textContent();
};

const setRange = (page, name, value) =>
  page.locator(`[data-field="${name}"]`).first().evaluate((el, v) => {
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, value);

test('typing an angle shows q = fromEuler of the pose, and bad values are refused beside the field', async () => {
  const { context, page, problems } = await open();
  try {
    const before = await canvasStats(page);
    assert.ok(before.drawnFraction > 0.02, `canvas drawn: ${before.drawnFraction}`);
    // Default pose (30, 25, 15) degrees in YXZ; type b = 0.9 rad.
    await typeInto(page, 'angle-b', '0.9');
    const expected = quat(Quaternion.fromEuler('YXZ', deg(30), 0.9, deg(15)));
    assert.equal(await readout(page, 'q = fromEuler'), `(w, x, y, z) = ${expected}`);
    assert.match(await readout(page, 'toEuler(q)'), /^\(0\.5236 rad, 0\.9000 rad, 0\.2618 rad\)$/);
    const after = await canvasStats(page);
    assert.ok((await changed(page, before, after)) > 0.005, 'the rings moved');

    for (const bad of ['', 'abc', '1e400']) {
      await typeInto(page, 'angle-a', bad);
      const message = await fieldMessage(page, 'angle-a');
      assert.ok(message.length > 0, `a message for ${JSON.stringify(bad)}`);
      assert.equal(await readout(page, 'q = fromEuler'), `(w, x, y, z) = ${expected}`, `pose kept after ${JSON.stringify(bad)}`);
    }
    // The scene's singular input: b = pi/2 typed exactly is the gimbal lock.
    await typeInto(page, 'angle-b', String(Math.PI / 2));
    assert.equal(await fieldMessage(page, 'angle-b'), '');
    assert.match(await readout(page, 'gimbal lock'), /^Gimbal lock: the first and third rings turn about the same axis; one degree of freedom is lost/);
    await assertNoProblems(page, problems, 'typing angles');
  } finally {
    await context.close();
  }
});

test('the gimbal-lock preset gives a and c one axis, and a 10° quaternion turn makes them jump 90°', async () => {
  const { context, page, problems } = await open();
  try {
    await page.getByRole('button', { name: 'Gimbal lock (pitch b = 90°)' }).click();
    assert.match(await readout(page, 'gimbal lock'), /one degree of freedom is lost/);
    // YXZ at (30, 90, 0): a turns about y; c about Ry(30) Rx(90) z = (0, -1, 0), by hand.
    assert.equal(await readout(page, 'a turns about'), '(0.0000, 1.0000, 0.0000) * same axis as c');
    assert.equal(await readout(page, 'c turns about'), '(0.0000, -1.0000, 0.0000) * same axis as a');
    const locked = await canvasStats(page);
    // The lost axis n = y x (cos 30, 0, -sin 30) = (-1/2, 0, -cos 30); turning 10° about it with a
    // quaternion needs the angles (-60, 80, -90): jumps of -90, -10, -90 degrees (derived in
    // tests/scene_gimbal.rs).
    await page.click('[data-action="turn-plus"]');
    assert.equal(
      await readout(page, 'quaternion turn'),
      '0.1745 rad about n = (-0.5000, 0.0000, -0.8660); the angles had to jump by Δa = -1.5708 rad, Δb = -0.1745 rad, Δc = -1.5708 rad',
    );
    const expected = quat(Quaternion.fromEuler('YXZ', deg(-60), deg(80), deg(-90)));
    assert.equal(await readout(page, 'q = fromEuler'), `(w, x, y, z) = ${expected}`);
    assert.match(await readout(page, 'gimbal lock'), /^No lock/);
    assert.ok((await changed(page, locked, await canvasStats(page))) > 0.005, 'the rings swung');
    await assertNoProblems(page, problems, 'lock and turn');
  } finally {
    await context.close();
  }
});

test('the interpolation preset and the t slider show the Euler lerp beside the core slerp; drag orbits', async () => {
  const { context, page, problems } = await open();
  try {
    await page.getByRole('button', { name: 'Interpolation near the lock' }).click();
    const q0 = Quaternion.fromEuler('YXZ', deg(-90), deg(80), deg(90));
    const q1 = Quaternion.fromEuler('YXZ', deg(90), deg(80), deg(-90));
    try {
      // t = 1/4: each angle lerped, (-90, 80, 90) + (180, 0, -180) / 4 = (-45, 80, 45).
      assert.equal(await readout(page, 'Euler lerp at t'), `t = 0.25: ${quat(Quaternion.fromEuler('YXZ', deg(-45), deg(80), deg(45)))}`);
      assert.equal(await readout(page, 'slerp at t'), `t = 0.25: ${quat(slerp(q0, q1, 0.25))}`);
      const quarter = await canvasStats(page);
      await setRange(page, 't', 0.5);
      assert.equal(await readout(page, 'Euler lerp at t'), `t = 0.50: ${quat(Quaternion.fromEuler('YXZ', 0, deg(80), 0))}`);
      const half = slerp(q0, q1, 0.5);
      const euler = Quaternion.fromEuler('YXZ', 0, deg(80), 0);
      const gap = 2 * Math.acos(Math.min(1, Math.abs(euler.dot(half))));
      half.free();
      euler.free();
      const shown = Number((await readout(page, 'Euler vs slerp')).match(/([\d.]+) rad/)[1]);
      assert.ok(Math.abs(shown - gap) < 1e-4, `gap ${shown} vs ${gap}`);
      assert.ok(gap > deg(170), 'the Euler path strays half a turn from slerp');
      const halfStats = await canvasStats(page);
      assert.ok((await changed(page, quarter, halfStats)) > 0.005, 'the picture follows t');

      await page.locator('.scene-canvas').scrollIntoViewIfNeeded();
      const box = await page.locator('.scene-canvas').boundingBox();
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 + 20, { steps: 4 });
      await page.mouse.up();
      assert.ok((await changed(page, halfStats, await canvasStats(page))) > 0.01, 'dragging orbits the camera');
      assert.equal(await readout(page, 'Euler lerp at t'), `t = 0.50: ${quat(Quaternion.fromEuler('YXZ', 0, deg(80), 0))}`, 'orbiting changes no numbers');
    } finally {
      q0.free();
      q1.free();
    }
    await screenshot(page, 'gimbal');
    await assertNoProblems(page, problems, 'interpolation');
  } finally {
    await context.close();
  }
});
