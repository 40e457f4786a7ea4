// End-to-end test of the benchmark scene: before a run the chart shows the peers' empty
// tracks; a small run (N = 64) loads the JS peer libraries lazily, measures every peer, checks
// every result against the f64 reference, draws amber (WASM) and blue (JS) bars and reports the
// speed-up; the readout's speed-up equals the ratio of the measured times; the libraries are
// not loaded by the playground before the run. Screenshot: test-results/screenshots/benchmark-run.png.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';

import { assertNoProblems, canvasStats, changed, openPage, readout, screenshot, startSuite } from './harness.mjs';

let suite;
before(async () => {
  suite = await startSuite();
});
after(async () => {
  await suite?.stop();
});

/** The renderer's colours of WASM and JS bars (crate/scenes/benchmark.rs). */
const COLOURS = { wasm: [245, 190, 40], js: [90, 150, 230], failed: [230, 70, 70] };

const status = (page) => page.locator('[data-readout="benchmark status"]');

describe('benchmark scene', () => {
  test('a run of N = 64 draws checked bars for every peer and reports the speed-up it measured', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#benchmark`);
    const requested = [];
    page.on('request', (req) => requested.push(req.url()));
    try {
      assert.equal(await page.evaluate(() => window.__qp.scene), 'benchmark');
      const before = await canvasStats(page, { colors: COLOURS, tolerance: 30 });
      assert.ok(before.drawnFraction > 0.01, `the empty tracks are drawn before a run (${(before.drawnFraction * 100).toFixed(2)}%)`);
      assert.equal(before.counts.wasm, 0, 'no WASM bar before a run');
      assert.ok(!requested.some((u) => /gl-matrix|three|quaternion\.js|node_modules\/quaternion/.test(u)), `no peer library loaded before the run: ${requested.join(' ')}`);

      await page.click('[data-field="bench-n-64"]');
      await page.click('[data-action="run-benchmark"]');
      await page.waitForFunction(() => ['done', 'failed'].includes(document.querySelector('[data-readout="benchmark status"]').dataset.state), null, { timeout: 60_000 });
      const text = await status(page).textContent();
      assert.match(text, /every result matched the f64 reference/, `status: ${text}`);
      assert.ok(requested.some((u) => /gl-matrix/.test(u)), 'gl-matrix was loaded for the run');

      const results = await page.evaluate(() => window.__qp.instance.results);
      assert.deepEqual(results.map((w) => w.kind), ['product', 'rotate']);
      for (const w of results) {
        assert.equal(w.n, 64);
        const ids = w.results.map((r) => r.id);
        for (const id of ['wasm-views', 'wasm-views-soa', 'wasm-slices', 'js-plain', 'gl-matrix', 'three-objects', 'three-flat', 'quaternion-js']) {
          assert.ok(ids.includes(id), `${w.kind}: peer ${id} measured (${ids})`);
        }
        for (const r of w.results) {
          assert.ok(r.check.ok, `${w.kind} ${r.label}: off by ${r.check.max_diff} from the f64 reference (tolerance ${r.check.tolerance})`);
          assert.equal(r.check.checked, 64, `${w.kind} ${r.label}: all 64 items checked`);
          assert.ok(r.ns_per_item.median > 0 && Number.isFinite(r.ns_per_item.median), `${w.kind} ${r.label}: time ${r.ns_per_item.median}`);
        }
        // The readout's speed-up is the ratio of the fastest JS and fastest WASM times.
        const js = Math.min(...w.results.filter((r) => r.family === 'js').map((r) => r.ns_per_item.median));
        const wasm = Math.min(...w.results.filter((r) => r.family === 'wasm').map((r) => r.ns_per_item.median));
        const title = w.kind === 'product' ? 'Hamilton product of N pairs' : 'Rotate N vectors by one quaternion';
        const shown = Number.parseFloat(await readout(page, title));
        assert.ok(Math.abs(shown - js / wasm) <= 0.051, `${w.kind}: readout says ${shown}x, the times give ${(js / wasm).toFixed(3)}x`);
      }

      const after = await canvasStats(page, { colors: COLOURS, tolerance: 30 });
      assert.ok(after.counts.wasm > 200, `amber WASM bars drawn: ${after.counts.wasm} pixels`);
      assert.ok(after.counts.js > 200, `blue JS bars drawn: ${after.counts.js} pixels`);
      assert.equal(after.counts.failed, 0, 'no red (failed) bar');
      assert.ok((await changed(page, before, after)) > 0.01, 'the chart changed after the run');
      await screenshot(page, 'benchmark-run');
      await assertNoProblems(page, problems, 'benchmark run');
    } finally {
      await context.close();
    }
  });

  test('leaving the scene during a run stops it cleanly', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#benchmark`);
    try {
      await page.click('[data-field="bench-n-4096"]');
      await page.click('[data-action="run-benchmark"]');
      await page.evaluate(() => {
        location.hash = 'complex';
      });
      await page.waitForFunction(() => window.__qp.scene === 'complex');
      await page.waitForTimeout(3000);
      await assertNoProblems(page, problems, 'leaving during a run');
    } finally {
      await context.close();
    }
  });
});
