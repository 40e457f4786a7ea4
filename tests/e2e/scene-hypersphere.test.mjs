// End-to-end tests of the hypersphere scene (#hypersphere), in headless Chromium, one browser
// and few pages: it loads with no problems and plays (the picture moves as t sweeps); the
// presets give 3Blue1Brown's cases (the numbers derived by hand from s(q) = (x, y, z)/(1 + w)
// and the products of i, j, k); dragging q's dot moves q through the inverse projection (the
// dot follows the pointer) and dragging elsewhere orbits; the arrow keys nudge q; a link with
// every parameter comes back as given, and a bad value takes its default with a message.
// Screenshots for a human: test-results/screenshots/hypersphere*.png.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';

import { assertNoProblems, canvasStats, changed, openPage, readout, screenshot, sleep, startSuite, tuple } from './harness.mjs';

let suite;
let url;

before(async () => {
  suite = await startSuite();
  url = `${suite.server.url}#hypersphere`;
});

after(async () => {
  await suite?.stop();
});

const preset = (page, name) => page.click(`[data-preset="${name}"]`);
const qDot = (page) => page.evaluate(() => window.__qp.instance.qOnScreen());
const setState = (page, patch) => page.evaluate((p) => window.__qp.instance.setState(p), patch);

describe('hypersphere scene', () => {
  test('loads, plays, and its presets give s(1) = 0, s(i) = (1, 0, 0), i j = k and i j = k from the right', async () => {
    const { context, page, problems } = await openPage(suite.browser, url, { colorScheme: 'dark' });
    try {
      assert.equal(await page.evaluate(() => window.__qp.scene), 'hypersphere');
      // The default q = (1/2, 1/2, 1/2, 1/2): s = (1/2, 1/2, 1/2)/(3/2); −q at −s/|s|² = −(1, 1, 1).
      assert.equal(await readout(page, 's(q)'), tuple([1 / 3, 1 / 3, 1 / 3]));
      assert.equal(await readout(page, 's(−q) = −s/|s|²'), tuple([-1, -1, -1]));
      assert.equal(await readout(page, 'tan(θ/4) = |s(q)|'), (1 / Math.sqrt(3)).toFixed(4));
      const a = await canvasStats(page);
      await sleep(400);
      const b = await canvasStats(page);
      assert.ok((await changed(page, a, b)) > 0.002, 'the picture moves while t plays');
      await page.click('[data-action="play"]');

      await preset(page, 'one');
      assert.equal(await readout(page, 's(q)'), tuple([0, 0, 0]));
      assert.match(await readout(page, 's(−q) = −s/|s|²'), /∞/, '−1 is at infinity');
      await preset(page, 'i');
      assert.equal(await readout(page, 's(q)'), tuple([1, 0, 0]));
      assert.equal(await readout(page, 'tan(θ/4) = |s(q)|'), '1.0000', 'a half-turn lies on the unit sphere');

      // Multiply by i on the left (3Blue1Brown's RuleOfQuaternionMultiplication): q = j, and at
      // t = 1 the product i j = k; half-way, m^(1/2) j = (cos 45° + i sin 45°) j = (j + k)/√2.
      await preset(page, 'left-i');
      assert.equal(await page.locator('[data-action="play"]').textContent(), 'Pause', 'the preset plays');
      await setState(page, { t: 1, play: false });
      assert.equal(await readout(page, 'product'), `mᵗ q = ${tuple([0, 0, 0, 1])}`);
      await setState(page, { t: 0.5 });
      assert.equal(await readout(page, 'product'), `mᵗ q = ${tuple([0, 0, Math.SQRT1_2, Math.SQRT1_2])}`);
      await screenshot(page, 'hypersphere-left-i');

      // Multiply by j on the right (MultiplicationByJFromRight): q = i, i j = k.
      await preset(page, 'right-j');
      await setState(page, { t: 1, play: false });
      assert.equal(await readout(page, 'product'), `q mᵗ = ${tuple([0, 0, 0, 1])}`);
      // The rotation m p m* by 90° about z keeps 1 and takes i to j.
      await preset(page, 'rotation');
      await setState(page, { t: 1, play: false });
      assert.equal(await readout(page, 'product'), `mᵗ q (mᵗ)* = ${tuple([0, 0, 1, 0])}`);

      for (const name of ['spheres', 'paths', 'fibres']) {
        const before = await canvasStats(page);
        await preset(page, name);
        await setState(page, { play: false });
        assert.ok((await changed(page, before, await canvasStats(page))) > 0.002, `the preset ${name} redraws`);
      }
      await assertNoProblems(page, problems, 'presets');
    } finally {
      await context.close();
    }
  });

  test("dragging q's dot moves q through the inverse projection; elsewhere it orbits; the arrow keys nudge q", async () => {
    const { context, page, problems } = await openPage(suite.browser, `${url}?v=1&play=0`, { reducedMotion: 'reduce' });
    try {
      const box = await page.locator('.scene-canvas').boundingBox();
      const [x, y] = await qDot(page);
      const q0 = await readout(page, 'q');
      await page.mouse.move(box.x + x, box.y + y);
      await page.mouse.down();
      await page.mouse.move(box.x + x + 40, box.y + y - 20, { steps: 5 });
      await page.mouse.up();
      const [x1, y1] = await qDot(page);
      assert.ok(Math.abs(x1 - (x + 40)) < 1.5 && Math.abs(y1 - (y - 20)) < 1.5, `the dot follows the pointer: (${x1}, ${y1}) for (${x + 40}, ${y - 20})`);
      assert.notEqual(await readout(page, 'q'), q0, 'q changed');
      const state = await page.evaluate(() => window.__qp.instance.getState());
      const norm = Math.hypot(...state.q);
      assert.ok(Math.abs(norm - 1) < 1e-12, `q is a unit quaternion: |q| = ${norm}`);
      assert.deepEqual(state.camera, [0.5, 0.35], 'dragging q does not orbit');

      // Elsewhere (the top left corner is far from q): the camera turns, q stays.
      await page.mouse.move(box.x + 30, box.y + 30);
      await page.mouse.down();
      await page.mouse.move(box.x + 90, box.y + 50, { steps: 4 });
      await page.mouse.up();
      const orbited = await page.evaluate(() => window.__qp.instance.getState());
      assert.notDeepEqual(orbited.camera, [0.5, 0.35], 'the camera orbited');
      assert.deepEqual(orbited.q, state.q, 'q stayed');

      // The arrow keys on the focused picture move q's dot 6 px; Shift+arrows orbit.
      await page.locator('.scene-canvas').focus();
      const [kx, ky] = await qDot(page);
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowUp');
      const [kx1, ky1] = await qDot(page);
      assert.ok(Math.abs(kx1 - kx - 6) < 0.5 && Math.abs(ky1 - ky + 6) < 0.5, `arrow keys: (${kx}, ${ky}) to (${kx1}, ${ky1})`);
      const cam = (await page.evaluate(() => window.__qp.instance.getState())).camera;
      await page.keyboard.press('Shift+ArrowLeft');
      assert.notDeepEqual((await page.evaluate(() => window.__qp.instance.getState())).camera, cam, 'Shift+ArrowLeft orbits');
      await assertNoProblems(page, problems, 'dragging');
    } finally {
      await context.close();
    }
  });

  test('a link with every parameter comes back as given; a bad value takes its default with a message', async () => {
    const link = 'v=1&q=1,2,-3,0.5&m=0,0,3,0&mode=right&t=0.25&ijk=0&1ij=1&1ik=1&1jk=0&circle=0&paths=1&fibres=1&start=0,1,0,0.5&end=0,0,2,7&camera=1,-0.3&play=0';
    const { context, page, problems } = await openPage(suite.browser, `${url}?${link}`, { reducedMotion: 'reduce' });
    try {
      const state = await page.evaluate(() => window.__qp.instance.getState());
      assert.deepEqual(state, {
        q: [1, 2, -3, 0.5], m: [0, 0, 3, 0], mode: 'right', t: 0.25, ijk: false, '1ij': true, '1ik': true, '1jk': false,
        circle: false, paths: true, fibres: true, start: [0, 1, 0, 0.5], end: [0, 0, 2, 7], camera: [1, -0.3], play: false,
      });
      const again = await page.evaluate(() => window.__qp.host.link());
      for (const pair of link.split('&')) assert.ok(again.split('&').includes(pair), `${pair} in the link ${again}`);
      await assertNoProblems(page, problems, 'the link');

      await page.goto(`${url}?v=1&q=0,0,0,0&mode=sideways&t=2`);
      await page.waitForFunction(() => window.__qp.scene === 'hypersphere' && window.__qp.instance);
      const fixed = await page.evaluate(() => window.__qp.instance.getState());
      const defaults = await page.evaluate(() => window.__qp.defaults('hypersphere'));
      assert.deepEqual([fixed.q, fixed.mode, fixed.t], [defaults.q, defaults.mode, defaults.t], 'the bad values took their defaults');
      assert.match(await page.locator('#scene-root').textContent(), /q|mode|t/, 'a message says so');
    } finally {
      await context.close();
    }
  });
});
