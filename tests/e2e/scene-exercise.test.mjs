// End-to-end tests of the exercise scene (#exercise), in headless Chromium, one browser: a
// problem from a link, the preview while typing, a right answer (the rotation drawn) and a
// recognised wrong one (screenshots in test-results/exercise/), an unreadable one, hints, the
// solution and "another one"; an embedded set; and the attempt message reaching an allow-listed
// host and not another. Expected values are worked by hand or come from the JS API in Node.
import fs from 'node:fs';
import path from 'node:path';
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';

import { assertNoProblems, canvasStats, changed, openPage, readout, startSuite } from './harness.mjs';
import { startStaticServer } from './static-server.mjs';
import { repoDir } from './server.mjs';
import { initSync, createExercise } from '../../web/pkg/quaternion_playground.js';

initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

const SHOTS = path.join(repoDir, 'test-results', 'exercise');
let suite;

before(async () => {
  suite = await startSuite();
  fs.mkdirSync(SHOTS, { recursive: true });
});

after(async () => {
  await suite?.stop();
});

/** Types `text` into the answer box (one input event, as a paste) and presses Check. */
async function answer(scope, text) {
  await scope.locator('[data-field="exercise-answer"]').fill(text);
  await scope.locator('[data-action="check"]').click();
}

describe('the exercise scene', () => {
  test('a right answer is read back, graded and drawn; a wrong one names its mistake; garbage is unreadable', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#exercise?type=axis-angle&seed=1`);
    try {
      // axis-angle seed 1 (tests/golden): 90° about (-1, 0, 0), so q = (cos 45°, -sin 45°, 0, 0).
      assert.match(await readout(page, 'statement'), /θ = 90° about the axis n = \(-1, 0, 0\)/);
      const before = await canvasStats(page);
      assert.ok(before.drawnFraction > 0.05, `the cube looks blank (${before.drawnFraction})`);
      await page.locator('[data-field="exercise-answer"]').fill('cos(pi/4) - sin(pi/4) i');
      assert.match(await readout(page, 'read'), /Read as .*\(w, x, y, z\) = \(0\.7071, -0\.7071, 0, 0\), real part first; angles in cos/);
      assert.equal(await readout(page, 'verdict'), '', 'no verdict before Check');
      await page.locator('[data-action="check"]').click();
      assert.match(await readout(page, 'verdict'), /^Correct \(score 100 %\)/);
      const moved = await changed(page, before, await canvasStats(page));
      assert.ok(moved > 0.005, `the rotation is drawn once the answer is right (${moved} of the pixels changed)`);
      await page.screenshot({ path: path.join(SHOTS, 'correct.png') });
      // θ where the formula has θ/2: (cos 90°, -sin 90°, 0, 0) = -i.
      await answer(page, '-i');
      assert.match(await readout(page, 'verdict'), /^Not right \(score 0 %\)\. half-angle: This uses θ where the formula has θ\/2/);
      await page.screenshot({ path: path.join(SHOTS, 'wrong-half-angle.png') });
      await answer(page, '1 + * 2');
      assert.match(await readout(page, 'read'), /Cannot read this yet: expected a number or '\(' at column 5/);
      assert.equal(await page.locator('.exercise-echo .calc-error-range').textContent(), '*');
      // Two hints (10 % and 20 %), then the solution, then the next seed starts afresh.
      await page.locator('[data-action="hint"]').click();
      await page.locator('[data-action="hint"]').click();
      assert.equal(await page.locator('.exercise-hints li').count(), 2);
      assert.equal(await page.locator('[data-action="hint"]').textContent(), 'Hint (costs 30 %)');
      await answer(page, '(sqrt(2)/2, -sqrt(2)/2, 0, 0)');
      assert.match(await readout(page, 'verdict'), /^Correct \(score 72 %\)/, '0.9 × 0.8 = 0.72');
      await page.locator('[data-action="solution"]').click();
      assert.match(await page.locator('.exercise-solution').textContent(), /n̂ = n \/ \|n\| = \(-1, 0, 0\)/);
      await page.locator('[data-action="another"]').click();
      assert.equal(await readout(page, 'statement'), createExercise('axis-angle', 2).statement);
      assert.equal(await page.locator('[data-field="exercise-answer"]').inputValue(), '');
      const kept = await page.evaluate(() => JSON.parse(localStorage.getItem('quat-playground:attempts')));
      assert.deepEqual(kept.map((a) => [a.type, a.seed, a.verdict, a.misconception]), [['axis-angle', 1, 'correct', null], ['axis-angle', 1, 'wrong', 'half-angle'], ['axis-angle', 1, 'correct', null]], 'the unreadable answer is not an attempt');
      await assertNoProblems(page, problems, 'answering');
    } finally {
      await context.close();
    }
  });

  test('an embedded set shows the same problems as the API, and the attempt reaches an allow-listed host only', async () => {
    // The host page on another origin (localhost) frames two embeds from the dev server
    // (127.0.0.1): one allows the host's origin, the other only https://other.example.
    const pages = {};
    const hosts = await startStaticServer(repoDir, { host: 'localhost', prefix: '/nothing/', extra: pages });
    const hostOrigin = hosts.origin;
    const src = (origins) => `${suite.server.url}embed.html?scene=exercise&amp;set=product,slerp&amp;seed=42&amp;origins=${encodeURIComponent(origins)}`;
    pages['/host.html'] = { body: `<!doctype html><title>Host</title><iframe id="a" title="allowed" width="400" height="900" src="${src(hostOrigin)}"></iframe><iframe id="b" title="other" width="400" height="900" src="${src('https://other.example')}"></iframe><script src="/host.js"></script>` };
    pages['/host.js'] = { type: 'text/javascript', body: "window.got = []; addEventListener('message', (e) => { if (e.data?.type === 'quat-playground:attempt') window.got.push({ from: e.source === document.getElementById('a').contentWindow ? 'a' : 'b', data: e.data }); });" };
    const context = await suite.browser.newContext({ viewport: { width: 900, height: 950 } });
    try {
      const page = await context.newPage();
      await page.goto(`${hosts.origin}/host.html`);
      const [a, b] = ['#a', '#b'].map((id) => page.frameLocator(id));
      for (const frame of [a, b]) await frame.locator('[data-readout="statement"]').filter({ hasText: /\S/ }).waitFor();
      const product = createExercise('product', 42);
      assert.equal(await a.locator('[data-readout="statement"]').textContent(), product.statement);
      assert.deepEqual(await a.locator('[data-field="exercise-type"] option').allTextContents(), ['product', 'slerp']);
      // The answer worked from the given numbers: pq, qp, pq* or p⁻¹ by (5.10) in the test.
      const [p, q] = [product.given.p, product.given.q];
      const mul = ([a1, b1, c1, d1], [a2, b2, c2, d2]) => [a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2, a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2, a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2, a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2];
      const conj = ([w, x, y, z]) => [w, -x, -y, -z];
      const n2 = p.reduce((s, v) => s + v * v, 0);
      const right = { pq: mul(p, q), qp: mul(q, p), 'pq*': mul(p, conj(q)), 'p^-1': conj(p).map((v) => v / n2) }[product.given.form];
      const typed = `(${right.join(', ')})`;
      await answer(b, typed);
      await answer(a, typed);
      assert.match(await a.locator('[data-readout="verdict"]').textContent(), /^Correct/);
      assert.match(await b.locator('[data-readout="verdict"]').textContent(), /^Correct/);
      await page.waitForFunction(() => window.got.length > 0);
      const got = await page.evaluate(() => window.got);
      assert.deepEqual(got, [{ from: 'a', data: { type: 'quat-playground:attempt', scene: 'exercise', attempt: { type: 'product', seed: 42, verdict: 'correct', score: 1, misconception: null, answer: typed } } }]);
      // The next type of the set in the frame: the API's slerp problem of the same seed.
      await a.locator('[data-action="next-type"]').click();
      assert.equal(await a.locator('[data-readout="statement"]').textContent(), createExercise('slerp', 42).statement);
      await page.screenshot({ path: path.join(SHOTS, 'embedded-set.png') });
    } finally {
      await context.close();
      await hosts.close();
    }
  });
});
