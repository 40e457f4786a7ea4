// The Conventions scene's lab, test-file export and code panels, in headless Chromium (one
// browser, one page): closed, they load nothing; opened, every library card cites its source and follows
// the scene's rotation; the downloaded file is byte for byte what exportTests gives in node
// (web/pkg, not the page's module); a bad seed shows a message and keeps the last good file;
// the code view shows the lecture function with the scene's values and the core's Rust source;
// axe-core finds nothing serious with the panels open. Screenshots at 1280x720 and 390x844:
// test-results/screenshots/conventions-lab-*.png.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

import { assertNoProblems, openPage, screenshot, startSuite } from './harness.mjs';

let suite;
let core;
const webDir = path.join(import.meta.dirname, '..', '..', 'web');

before(async () => {
  suite = await startSuite();
  core = await import('../../web/pkg/quaternion_playground.js');
  core.initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });
});

after(async () => {
  await suite?.stop();
});

test('the conventions lab and the export panel: sources, live values, the download, axe-core', async () => {
  const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#conventions`, { acceptDownloads: true, viewport: { width: 1280, height: 720 } });
  try {
    await page.waitForFunction(() => window.__qp.scene === 'conventions');
    const labRequests = [];
    page.on('request', (r) => r.url().includes('conventions-lab') && labRequests.push(r.url()));
    await page.waitForTimeout(0);
    assert.equal(await page.locator('.lab-card').count(), 0, 'closed: no cards yet');
    assert.deepEqual(labRequests, [], 'closed: the lab module is not fetched');

    await page.locator('[data-panel="conventions-lab"] > summary').click();
    await page.locator('.lab-card').first().waitFor();
    assert.ok(labRequests.some((u) => u.includes('conventions-lab_bg')), 'opening fetches the lab module');
    const cards = await page.locator('.lab-card').evaluateAll((cs) => cs.map((c) => ({ target: c.dataset.target, source: c.querySelector('.lab-source')?.textContent ?? '' })));
    assert.equal(cards.length, 9, cards.map((c) => c.target).join(', '));
    for (const c of cards) assert.ok(c.source.length > 20, `${c.target} has no source: ${JSON.stringify(c.source)}`);

    // The scene's default rotation is 60 degrees about (1, 2, 2): q = (cos 30, sin 30 (1, 2, 2)/3).
    const q = [Math.cos(Math.PI / 6), 1 / 6, 1 / 3, 1 / 3];
    const glm = await page.locator('[data-target="GLM (glm::quat)"] code').first().textContent();
    assert.equal(glm, 'glm::quat(0.8660, 0.1667, 0.3333, 0.3333)');
    // Unity's frame flips x (det -1): q' = (w, -(-x, y, z)) = (w, x, -y, -z), constructed x first.
    const unity = await page.locator('[data-target="Unity (Quaternion)"] code').first().textContent();
    assert.equal(unity, 'new Quaternion(0.1667, -0.3333, -0.3333, 0.8660)');
    // Follows the scene: the preset 90 degrees about z.
    await page.getByRole('button', { name: '90° about z (x → y)' }).click();
    await page.waitForFunction(() => document.querySelector('[data-target="GLM (glm::quat)"] code')?.textContent === 'glm::quat(0.7071, 0.0000, 0.0000, 0.7071)');
    // The basis change to Unreal's frame (z,-x,y, det -1): v = (0, 0, s) -> -(s, 0, 0).
    assert.match(await page.locator('[data-readout="basis-change"]').textContent(), /det M = -1.*q′ = \(w, det\(M\) M v\) = \(0\.7071, -0\.7071, 0\.0000, 0\.0000\)/);
    await screenshot(page, 'conventions-lab-1280');

    // The code beside the math, with the scene's values: by hand, RotationAxis(z, pi/2) =
    // (cos 45, 0, 0, sin 45), and Unity constructs it x first.
    await page.locator('[data-panel="code-beside"] > summary').click();
    await page.locator('[data-field="code-target"]').selectOption('vgp334');
    await page.locator('[data-field="code-function"]').selectOption('rotation-axis');
    assert.equal(await page.locator('[data-readout="code-call"]').textContent(), 'Quaternion::RotationAxis({0.0000, 0.0000, 1.0000}, 1.5708) → Quaternion(0.7071, 0.0000, 0.0000, 0.7071)');
    await page.locator('[data-field="code-target"]').selectOption('unity');
    assert.match(await page.locator('[data-readout="code-call"]').textContent(), /→ new Quaternion\(0\.0000, 0\.0000, 0\.7071, 0\.7071\)$/);
    assert.match(await page.locator('.code-view').textContent(), /Quaternion\.AngleAxis/);
    await page.locator('[data-panel="code-beside"] .export-details > summary').click();
    assert.match(await page.locator('[data-panel="code-beside"] .export-details pre').textContent(), /^\/\/\/ The axis-angle quaternion[\s\S]*pub fn rotation_axis\(/);

    await page.locator('[data-panel="export-tests"] > summary').click();
    const choose = async (field, value) => page.locator(`[data-field="${field}"]`).selectOption(value);
    for (const [language, framework, convention, seed] of [['cpp', 'doctest', 'vgp334', '1'], ['csharp', 'unity', 'unity', '42']]) {
      await choose('export-language', language);
      await choose('export-framework', framework);
      await choose('export-convention', convention);
      await page.locator('[data-field="export-seed"]').fill(seed);
      const expected = core.exportTests({ language, framework, convention, seed: Number(seed) });
      const [download] = await Promise.all([page.waitForEvent('download'), page.locator('[data-action="export-download"]').click()]);
      assert.equal(download.suggestedFilename(), expected.filename);
      const text = fs.readFileSync(await download.path(), 'utf8');
      assert.equal(text, expected.text, `${expected.filename}: the download differs from exportTests in node`);
    }
    // A bad seed: a message, and the last good file stays.
    await page.locator('[data-field="export-seed"]').fill('-3');
    assert.match(await page.locator('.export-status').textContent(), /must be an integer from 0 to 4294967295/);
    assert.equal(await page.locator('[data-action="export-download"]').isDisabled(), false, 'the last good file can still be downloaded');
    await page.locator('[data-field="export-seed"]').fill('1');

    const axe = createRequire(path.join(webDir, 'package.json'))('axe-core');
    await page.evaluate(axe.source);
    const result = await page.evaluate(() => window.axe.run(document, { resultTypes: ['violations'] }));
    const serious = result.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => `${v.id}: ${v.help} (${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')})`);
    assert.deepEqual(serious, [], 'axe-core with both panels open');

    await page.setViewportSize({ width: 390, height: 844 });
    await page.locator('[data-panel="conventions-lab"]').scrollIntoViewIfNeeded();
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.ok(overflow <= 0, `the page scrolls sideways by ${overflow} px at 390 px`);
    await screenshot(page, 'conventions-lab-390');
    await assertNoProblems(page, problems, 'after the lab and the export');
  } finally {
    await context.close();
  }
});

// The code beside the math under the axis-angle, algebra and slerp scenes, with each scene's own
// values; the results by hand: RotationAxis(z, π/2) = (cos π/4, 0, 0, sin π/4); ij = k;
// slerp from 1 to the turn by 3 rad about z, at t = 1/2, is the turn by 1.5 rad:
// (cos 0.75, 0, 0, sin 0.75) = (0.7317, 0, 0, 0.6816).
test('the code beside the math in the axis-angle, algebra and slerp scenes follows their values', async () => {
  const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#axis-angle?axis=0,0,1&angle=1.5707963&play=0`, { viewport: { width: 1280, height: 720 } });
  try {
    const cases = [
      ['axis-angle', '#axis-angle?axis=0,0,1&angle=1.5707963&play=0', 'rotation-axis', /→ Quaternion\(0\.7071, 0\.0000, 0\.0000, 0\.7071\)$/],
      ['algebra', '#algebra?p=0,1,0,0&q=0,0,1,0', 'hamilton-product', /→ Quaternion\(0\.0000, 0\.0000, 0\.0000, 1\.0000\)$/],
      ['slerp', '#slerp?start=1,0,0,0&end=0,0,1,3&t=0.5&play=0', 'slerp', /→ Quaternion\(0\.7317, 0\.0000, 0\.0000, 0\.6816\)$/],
    ];
    for (const [scene, hash, fn, expected] of cases) {
      await page.goto(`${suite.server.url}${hash}`);
      await page.waitForFunction((id) => window.__qp?.scene === id, scene);
      const box = page.locator('[data-panel="code-beside"]');
      assert.equal(await box.locator('pre').count(), 0, `${scene}: closed, the code view is not built`);
      await box.locator('> summary').click();
      await page.locator('[data-field="code-target"]').selectOption('vgp334');
      assert.deepEqual(await page.locator('[data-field="code-function"] option').evaluateAll((o) => o.map((x) => x.value)), scene === 'axis-angle' ? ['rotation-axis', 'rotation-quaternion'] : [fn], `${scene}: the functions it offers`);
      await page.locator('[data-field="code-function"]').selectOption(fn);
      await page.waitForFunction(() => document.querySelector('[data-readout="code-call"]')?.textContent.includes('→'));
      const call = await page.locator('[data-readout="code-call"]').textContent();
      assert.match(call, expected, `${scene}: the call with the scene's values`);
    }
    await screenshot(page, 'code-beside-slerp-1280');
    await assertNoProblems(page, problems, 'the code views');
  } finally {
    await context.close();
  }
});
