// End-to-end tests of the playground shell in headless Chromium: every scene loads at its own
// address with no console errors and a drawn canvas; a frame of each scene is timed and WASM
// memory does not grow while it animates; PageUp/PageDown and the arrow keys step through the
// scenes; the static build runs under its Content-Security-Policy.
// Screenshots for a human: test-results/screenshots/<scene>.png.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { assertNoProblems, canvasStats, openPage, screenshot, sleep, startSuite } from './harness.mjs';
import { buildDist, repoDir, startPreview } from './server.mjs';

let suite;
let scenes = [];

before(async () => {
  suite = await startSuite();
  const { context, page } = await openPage(suite.browser, suite.server.url);
  scenes = await page.evaluate(() => window.__qp.scenes);
  await context.close();
});

after(async () => {
  await suite?.stop();
});

/**
 * Runs `batches` batches of `perBatch` frames (update + draw) of the mounted scene; returns the
 * mean time of a frame in each batch, in ms. Batches, because the page's clock ticks in 0.1 ms.
 */
async function timeFrames(page, batches, perBatch = 50) {
  return page.evaluate(
    ({ batches, perBatch }) => {
      const instance = window.__qp.instance;
      const times = [];
      for (let b = 0; b < batches; b++) {
        const t0 = performance.now();
        for (let i = 0; i < perBatch; i++) instance.frame();
        times.push((performance.now() - t0) / perBatch);
      }
      return times;
    },
    { batches, perBatch },
  );
}

const percentile = (values, p) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
};

describe('every scene', () => {
  test('the scene list is in the lecture order and has its own address per scene', () => {
    assert.deepEqual(scenes, ['complex', 'algebra', 'axis-angle', 'hypersphere', 'conventions', 'slerp', 'gimbal', 'pros-cons', 'calculator', 'benchmark'], 'the seven scenes of the lecture, in its order (the hypersphere after axis-angle), then the calculator and the benchmark');
    assert.equal(new Set(scenes).size, scenes.length, `scene ids must be unique: ${scenes}`);
  });

  test('loads at its address with no problems, draws its canvas, and keeps memory flat while animating', async () => {
    const report = {};
    for (const id of scenes) {
      const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#${id}`);
      try {
        assert.equal(await page.evaluate(() => window.__qp.scene), id, `#${id} mounts scene ${id}`);
        await sleep(300);
        const stats = await canvasStats(page);
        assert.ok(stats.drawnFraction > 0.01, `${id}: the canvas looks blank (${(stats.drawnFraction * 100).toFixed(2)}% drawn)`);
        assert.equal(stats.width, Math.round(stats.cssWidth * stats.dpr), `${id}: canvas backing width`);
        const file = await screenshot(page, id);
        // Warm up past the JIT's tiering and one full cycle of every animation (axis-angle's θ
        // runs 0 to 4π in about 760 frames), then time frames (update + draw) of this scene.
        await timeFrames(page, 20);
        const before = await page.evaluate(() => window.__qp.memoryBytes());
        const times = await timeFrames(page, 60); // 3000 frames
        const middle = await page.evaluate(() => window.__qp.memoryBytes());
        await timeFrames(page, 60); // 3000 more
        const afterBytes = await page.evaluate(() => window.__qp.memoryBytes());
        // The allocator may reach its high-water mark once, a page (64 KiB) more, at a moment
        // that depends on the page's own loop; a leak grows on: flat over the second 3000.
        assert.ok(middle - before <= 65_536, `${id}: WASM memory grew from ${before} to ${middle} bytes over 3000 frames`);
        assert.equal(afterBytes, middle, `${id}: WASM memory grew from ${middle} to ${afterBytes} bytes over 3000 more frames (a leak)`);
        report[id] = { median_ms: percentile(times, 0.5), p95_ms: percentile(times, 0.95), screenshot: path.relative(repoDir, file) };
        await assertNoProblems(page, problems, `#${id}`);
      } finally {
        await context.close();
      }
    }
    fs.mkdirSync(path.join(repoDir, 'test-results'), { recursive: true });
    fs.writeFileSync(path.join(repoDir, 'test-results', 'frame-times.json'), `${JSON.stringify(report, null, 2)}\n`);
    for (const [id, r] of Object.entries(report)) {
      console.log(`frame time ${id}: median ${r.median_ms.toFixed(3)} ms, p95 ${r.p95_ms.toFixed(3)} ms`);
    }
  });
});

describe('the shell', () => {
  test('PageDown, PageUp and the arrow keys step through the scenes like slides', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#${scenes[0]}`);
    try {
      // The scene after a key press: waits until the mounted scene is `expected` (or 2 s).
      const current = async (expected) => {
        await page.waitForFunction((id) => window.__qp.scene === id, expected, { timeout: 2000 }).catch(() => {});
        return page.evaluate(() => window.__qp.scene);
      };
      await page.locator('.scene-title').focus();
      await page.keyboard.press('PageDown');
      assert.equal(await current(scenes[1]), scenes[1], 'PageDown goes to the next scene');
      await page.keyboard.press('PageUp');
      assert.equal(await current(scenes[0]), scenes[0], 'PageUp goes back');
      await page.keyboard.press('PageUp');
      assert.equal(await current(scenes[0]), scenes[0], 'PageUp on the first scene stays there');
      await page.locator('.scene-title').focus();
      await page.keyboard.press('ArrowRight');
      assert.equal(await current(scenes[1]), scenes[1], 'ArrowRight outside a control goes to the next scene');
      await page.locator('.scene-title').focus();
      await page.keyboard.press('ArrowLeft');
      assert.equal(await current(scenes[0]), scenes[0], 'ArrowLeft goes back');
      await assertNoProblems(page, problems, 'keyboard navigation');
    } finally {
      await context.close();
    }
  });

  test('the sidebar lists every scene and marks the current one', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#${scenes[scenes.length - 1]}`);
    try {
      const links = await page.locator('#scene-nav a').evaluateAll((as) => as.map((a) => [a.getAttribute('href'), a.getAttribute('aria-current')]));
      assert.deepEqual(
        links.map((l) => l[0]),
        scenes.map((id) => `#${id}`),
      );
      assert.deepEqual(
        links.filter((l) => l[1] === 'page').map((l) => l[0]),
        [`#${scenes[scenes.length - 1]}`],
      );
      await assertNoProblems(page, problems, 'sidebar');
    } finally {
      await context.close();
    }
  });

  test('an unknown scene address says so in plain text and shows the first scene', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#<b>nope</b>`);
    try {
      assert.equal(await page.evaluate(() => window.__qp.scene), scenes[0]);
      const status = await page.locator('#app-status').textContent();
      assert.match(status, /There is no scene "<b>nope<\/b>"/, `status: ${status}`);
      assert.equal(await page.locator('#app-status b').count(), 0, 'the address is never inserted as HTML');
      await assertNoProblems(page, problems, 'unknown scene');
    } finally {
      await context.close();
    }
  });

  test('lecture-hall mode makes the text larger', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#${scenes[0]}`);
    try {
      const size = () => page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
      const normal = await size();
      await page.click('#lecture-toggle');
      assert.equal(await page.getAttribute('#lecture-toggle', 'aria-pressed'), 'true');
      const large = await size();
      assert.ok(large > normal * 1.2, `font size ${normal}px -> ${large}px`);
      await screenshot(page, `${scenes[0]}-lecture`);
      await page.click('#lecture-exit');
      await assertNoProblems(page, problems, 'lecture mode');
    } finally {
      await context.close();
    }
  });
});

describe('built page (vite build + vite preview)', () => {
  let outDir;
  let preview;

  before(async () => {
    outDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qp-dist-'));
    await buildDist(outDir);
    preview = await startPreview(outDir);
  });

  after(async () => {
    await preview?.close().catch(() => {});
    if (outDir) fs.rmSync(outDir, { recursive: true, force: true });
  });

  test('the build has the .wasm, no inline script or style, and every scene runs under the CSP', async () => {
    const files = fs.readdirSync(path.join(outDir, 'assets'));
    assert.ok(files.some((f) => f.endsWith('.wasm')), `no .wasm in the build: ${files}`);
    const html = fs.readFileSync(path.join(outDir, 'index.html'), 'utf8');
    assert.match(html, /Content-Security-Policy/);
    assert.doesNotMatch(html, /<script(?![^>]*\bsrc=)[^>]*>/, 'no inline scripts');
    assert.doesNotMatch(html, /<style/, 'no inline styles');
    for (const id of scenes) {
      const { context, page, problems } = await openPage(suite.browser, `${preview.url}#${id}`);
      try {
        await sleep(200);
        const stats = await canvasStats(page);
        assert.ok(stats.drawnFraction > 0.01, `built #${id}: blank canvas`);
        await assertNoProblems(page, problems, `built #${id}`);
      } finally {
        await context.close();
      }
    }
  });
});
