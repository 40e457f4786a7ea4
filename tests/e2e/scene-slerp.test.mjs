// End-to-end tests of the interpolation scene (#slerp), in headless Chromium: presets, the t
// slider, typed orientations, the shortest-path checkbox and dragging change the readouts to
// the values worked by hand from the lecture's formulas (or computed by the core's own free
// functions, imported here in node); bad typed values get a message beside the field and the
// scene keeps its last good state.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import { assertNoProblems, canvasStats, changed, f4, formulaMatching, openPage, readout, screenshot, sleep, startSuite, tuple, typeInto } from './harness.mjs';

let suite;
let core;

before(async () => {
  suite = await startSuite();
  core = await import('../../web/pkg/quaternion_playground.js');
  core.initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });
});

after(async () => {
  await suite?.stop();
});

async function open(options) {
  const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#slerp`, options);
  assert.equal(await page.evaluate(() => window.__qp.scene), 'slerp');
  // Stop Play so the readouts hold still.
  const play = page.getByRole('button', { name: /^(Play|Pause)$/ });
  if ((await play.textContent()) === 'Pause') await play.click();
  // The click scrolled Play (under the picture) into view: back to the top, picture in view.
  await page.evaluate(() => window.scrollTo(0, 0));
  return { context, page, problems };
}

const preset = (page, name) => page.locator('.presets button', { hasText: name }).click();
const fieldMessage = (page, name) => page.locator(`[data-field="${name}"] ~ .field-message`).textContent();

describe('the interpolation scene', () => {
  test('loads with no problems and draws the sphere and the speed plot', async () => {
    const { context, page, problems } = await open();
    try {
      await sleep(200);
      const stats = await canvasStats(page, { colors: { slerp: [60, 210, 230], nlerp: [165, 135, 255] }, tolerance: 30 });
      assert.ok(stats.drawnFraction > 0.05, `drawn ${stats.drawnFraction}`);
      assert.ok(stats.counts.slerp > 100, `slerp's cyan path: ${stats.counts.slerp} px`);
      assert.ok(stats.counts.nlerp > 50, `nlerp's violet: ${stats.counts.nlerp} px`);
      assert.match(await page.locator('.scene-canvas').getAttribute('aria-label'), /sphere/);
      assert.match(await page.locator('.formula').textContent(), /Slerp/);
      await assertNoProblems(page, problems, 'load');
    } finally {
      await context.close();
    }
  });

  test('the 90-degrees-about-x preset and the t slider give the values worked by hand', async () => {
    const { context, page, problems } = await open();
    try {
      const before = await canvasStats(page);
      await preset(page, '90° about x');
      // t = 1/2: Omega = 45 degrees, slerp = 45 degrees about x = (cos 22.5, sin 22.5, 0, 0);
      // |lerp| = cos(Omega/2) = cos 22.5 = 0.92388 < 1.
      const half = [Math.cos(Math.PI / 8), Math.sin(Math.PI / 8), 0, 0];
      assert.equal(await readout(page, 'slerp(t)'), tuple(half));
      assert.equal(await readout(page, 'q_i(q_i⁻¹q_f)^t'), tuple(half));
      assert.equal(await readout(page, '|lerp(t)|'), `${f4(Math.cos(Math.PI / 8))} < 1 * (not a unit quaternion)`);
      assert.match(await readout(page, 'Ω'), /^0\.7854 rad; rotation swept 2Ω = 1\.5708 rad$/);
      assert.match(await readout(page, 'slerp − power form'), /^max \|component\| = (\d\.\de-1[5-7]|0\.0e\+0)$/);
      assert.equal(await readout(page, 'slerp speed'), '1.5708 rad per unit t');
      // nlerp's speed at t = 1/2 is 4 tan(Omega/2) = 4 (sqrt 2 - 1) = 1.65685, faster than slerp.
      assert.equal(await readout(page, 'nlerp speed'), `${f4(4 * (Math.SQRT2 - 1))} rad per unit t`);
      const after = await canvasStats(page);
      assert.ok((await changed(page, before, after)) > 0.01, 'the preset changes the picture');

      // The slider: t = 0.25, checked against the core's free function slerp.
      await page.locator('[data-field="t"]').fill('0.25');
      const q0 = core.Quaternion.identity();
      const q1 = core.Quaternion.rotationAxis(1, 0, 0, Math.PI / 2);
      const expected = core.slerp(q0, q1, 0.25);
      try {
        assert.equal(await readout(page, 't'), '0.2500');
        assert.equal(await readout(page, 'slerp(t)'), tuple(expected.toArray()));
        // By hand too: 22.5 degrees about x.
        assert.equal(await readout(page, 'slerp(t)'), tuple([Math.cos(Math.PI / 16), Math.sin(Math.PI / 16), 0, 0]));
      } finally {
        for (const q of [q0, q1, expected]) q.free();
      }
      assert.ok((await changed(page, after, await canvasStats(page))) > 0.001, 'moving t moves the dots');
      await assertNoProblems(page, problems, 'preset and slider');
    } finally {
      await context.close();
    }
  });

  test('typing an end orientation updates Omega; bad values get a message and change nothing', async () => {
    const { context, page, problems } = await open();
    try {
      await preset(page, '90° about x');
      await typeInto(page, 'end-angle', '2');
      // q0 = 1, q1 = (cos 1, sin 1, 0, 0): Omega = arccos(cos 1) = 1 rad, swept 2 rad.
      assert.equal(await readout(page, 'Ω'), '1.0000 rad; rotation swept 2Ω = 2.0000 rad');
      const good = await readout(page, 'slerp(t)');
      const picture = await canvasStats(page);
      for (const [value, message] of [
        ['', /type a number/],
        ['abc', /is not a number/],
        ['1e400', /too large/],
      ]) {
        await typeInto(page, 'end-angle', value);
        assert.match(await fieldMessage(page, 'end-angle'), message, `message for ${JSON.stringify(value)}`);
        assert.equal(await page.locator('[data-field="end-angle"]').getAttribute('aria-invalid'), 'true');
        assert.equal(await readout(page, 'slerp(t)'), good, `${JSON.stringify(value)} keeps the last good state`);
      }
      // The singular input: the zero axis (end-z is 0 already).
      await typeInto(page, 'end-x', '0');
      assert.match(await fieldMessage(page, 'end-x'), /rotation axis \(0, 0, 0\) has no direction/);
      assert.equal(await readout(page, 'slerp(t)'), good, 'the zero axis keeps the last good state');
      assert.equal(await readout(page, 'Ω'), '1.0000 rad; rotation swept 2Ω = 2.0000 rad');
      assert.ok((await changed(page, picture, await canvasStats(page))) < 0.001, 'the picture did not change');
      await typeInto(page, 'end-x', '1');
      assert.equal(await fieldMessage(page, 'end-x'), '');
      await assertNoProblems(page, problems, 'typing');
    } finally {
      await context.close();
    }
  });

  test('a negative dot product: the shortest path flips q1, unchecked it goes the long way', async () => {
    const { context, page, problems } = await open();
    try {
      await preset(page, 'q0 · q1 < 0');
      // q1 = 270 degrees about z: q0 . q1 = cos 135 = -0.70711; Omega 45 degrees, or 135 the long way.
      assert.equal(await readout(page, 'q0 · q1'), '-0.7071 (negative *: −q1 is nearer)');
      assert.equal(await readout(page, 'path'), 'shortest: p1 = −q1 (flipped because q0 · q1 < 0)');
      assert.match(await readout(page, 'Ω'), /^0\.7854 rad/);
      const before = await canvasStats(page);
      await page.locator('[data-field="shortest"]').uncheck();
      assert.equal(await readout(page, 'path'), 'long way: p1 = q1');
      assert.match(await readout(page, 'Ω'), /^2\.3562 rad; rotation swept 2Ω = 4\.7124 rad$/);
      // Halfway the long way: 135 degrees about z = (cos 67.5, 0, 0, sin 67.5).
      assert.equal(await readout(page, 'slerp(t)'), tuple([Math.cos((3 * Math.PI) / 8), 0, 0, Math.sin((3 * Math.PI) / 8)]));
      assert.ok((await changed(page, before, await canvasStats(page))) > 0.005, 'the long path is drawn');
      await assertNoProblems(page, problems, 'shortest path');
    } finally {
      await context.close();
    }
  });

  test('q to -q: lerp passes through 0, shortest stands still, the long way turns once', async () => {
    const { context, page, problems } = await open();
    try {
      await preset(page, 'q to −q');
      const q0 = tuple([Math.SQRT1_2, Math.SQRT1_2, 0, 0]);
      assert.equal(await readout(page, 'lerp(t)'), '(0.0000, 0.0000, 0.0000, 0.0000)');
      assert.match(await readout(page, '|lerp(t)|'), /^0\.0000 \* \(lerp passes through the zero quaternion/);
      assert.match(await readout(page, 'lerp speed'), /undefined/);
      assert.equal(await readout(page, 'slerp(t)'), q0, 'shortest path: slerp stays at q0');
      assert.equal(await readout(page, 'slerp speed'), '0.0000 rad per unit t');
      await page.locator('[data-field="shortest"]').uncheck();
      // The long way: half way round a full turn about body x, q0 i = (-1/sqrt 2, 1/sqrt 2, 0, 0).
      assert.equal(await readout(page, 'slerp(t)'), tuple([-Math.SQRT1_2, Math.SQRT1_2, 0, 0]));
      assert.equal(await readout(page, 'slerp speed'), `${f4(2 * Math.PI)} rad per unit t`);
      await page.locator('[data-field="follow"]').selectOption('lerp');
      await assertNoProblems(page, problems, 'q to -q');
    } finally {
      await context.close();
    }
  });

  test('dragging orbits the camera, or turns the end orientation and updates its fields', async () => {
    const { context, page, problems } = await open();
    try {
      // The Play button may have scrolled the page: the picture back in view first.
      await page.evaluate(() => window.scrollTo(0, 0));
      const box = await page.locator('.scene-canvas').boundingBox();
      const drag = async (dx, dy) => {
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 3);
        await page.mouse.down();
        await page.mouse.move(box.x + box.width / 2 + dx, box.y + box.height / 3 + dy, { steps: 5 });
        await page.mouse.up();
      };
      const a = await canvasStats(page);
      const dot = await readout(page, 'q0 · q1');
      await drag(80, 30);
      const b = await canvasStats(page);
      assert.ok((await changed(page, a, b)) > 0.01, 'orbiting changes the picture');
      assert.equal(await readout(page, 'q0 · q1'), dot, 'orbiting does not change the orientations');
      await page.locator('[data-field="drag"]').selectOption('end');
      const angle = await page.locator('[data-field="end-angle"]').inputValue();
      await drag(60, 0);
      assert.notEqual(await page.locator('[data-field="end-angle"]').inputValue(), angle, 'the end fields follow the drag');
      assert.notEqual(await readout(page, 'q0 · q1'), dot, 'the dot product changed');
      assert.ok((await changed(page, b, await canvasStats(page))) > 0.005);
      await assertNoProblems(page, problems, 'dragging');
    } finally {
      await context.close();
    }
  });

  test('nearly equal orientations, in degrees: Omega in scientific notation, no NaN', async () => {
    const { context, page, problems } = await open();
    try {
      await page.evaluate(() => localStorage.setItem('quaternion-playground.settings.v1', JSON.stringify({ angleUnit: 'deg' })));
      await page.reload({ waitUntil: 'load' });
      await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
      const play = page.getByRole('button', { name: /^(Play|Pause)$/ });
      if ((await play.textContent()) === 'Pause') await play.click();
      await preset(page, 'Nearly equal');
      // 1e-8 rad apart: Omega = 5e-9 rad = 2.865e-7 degrees; swept 1e-8 rad = 5.730e-7 degrees.
      assert.equal(await readout(page, 'Ω'), '2.865e-7°; rotation swept 2Ω = 5.730e-7°');
      assert.doesNotMatch(await page.locator('.readout').textContent(), /NaN/);
      assert.match(await page.locator('label[for]', { hasText: 'angle' }).first().textContent(), /\(deg\)/);
      await preset(page, '90° about x');
      assert.match(await readout(page, 'Ω'), /^45\.00°/);
      await page.evaluate(() => window.scrollTo(0, 0));
      await screenshot(page, 'slerp');
      await assertNoProblems(page, problems, 'degrees');
    } finally {
      await context.close();
    }
  });
});

describe('the lecture formulas on the slide', () => {
  test('lerp for points, v0 + t(v1 − v0), with q0 and q1 as the points, in the order it names', async () => {
    for (const order of ['wxyz', 'xyzw']) {
      const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#slerp?play=0&t=0.5&order=${order}`, { reducedMotion: 'reduce' });
      try {
        assert.match(await formulaMatching(page, /^\\operatorname\{Lerp\}\(v_0/), /= v_0 \+ t\(v_1 - v_0\)/, 'the lecture\'s lerp for points');
        // By hand, the defaults: q0 = 30° about z = (cos 15°, 0, 0, sin 15°); q1 = 150° about
        // (1, 1, 0)/sqrt 2 = (cos 75°, sin 75°/sqrt 2, sin 75°/sqrt 2, 0). Lerp at t = 1/2 is the
        // midpoint (q0 + q1)/2.
        const d = Math.PI / 180;
        const q0 = [Math.cos(15 * d), 0, 0, Math.sin(15 * d)];
        const q1 = [Math.cos(75 * d), Math.sin(75 * d) / Math.SQRT2, Math.sin(75 * d) / Math.SQRT2, 0];
        const mid = q0.map((c, i) => (c + q1[i]) / 2);
        const tex = (q) => {
          const [w, x, y, z] = q.map((c) => f4(c));
          return order === 'xyzw' ? `(${[x, y, z, w].join(',\\ ')})_{xyzw}` : `(${[w, x, y, z].join(',\\ ')})`;
        };
        assert.equal(await formulaMatching(page, /^v_0 = q_0/), `v_0 = q_0 = ${tex(q0)}`);
        assert.equal(await formulaMatching(page, /^v_1 = q_1/), `v_1 = q_1 = ${tex(q1)}`);
        assert.equal(await formulaMatching(page, /Lerp\} = /), `t = 0.50:\\ \\operatorname{Lerp} = ${tex(mid)}`);
        await assertNoProblems(page, problems, `lerp, ${order}`);
      } finally {
        await context.close();
      }
    }
  });
});
