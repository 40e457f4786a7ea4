// End-to-end tests of the quaternion-algebra scene (#algebra), in headless Chromium: presets, the
// basis table, typed values, the sliders and bad input change (or keep) the readouts to the
// values the lecture's formulas give. Expected numbers are derived by hand or computed by the
// built WASM package in node (web/pkg), independently of the page.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import { assertNoProblems, canvasStats, changed, formulaTexts, openPage, readout, screenshot, sleep, startSuite, tuple, typeInto } from './harness.mjs';

const pkgUrl = new URL('../../web/pkg/quaternion_playground.js', import.meta.url);
const wasmUrl = new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url);

let suite;
let core;

before(async () => {
  suite = await startSuite();
  core = await import(pkgUrl.href);
  core.initSync({ module: fs.readFileSync(wasmUrl) });
});

after(async () => {
  await suite?.stop();
});

/** pq computed by the core in node, for p and q as [w, x, y, z]. */
function product(p, q) {
  const a = new core.Quaternion(...p);
  const b = new core.Quaternion(...q);
  const c = a.mul(b);
  try {
    return c.toArray();
  } finally {
    a.free();
    b.free();
    c.free();
  }
}

const message = (page, field) => page.locator(`[data-field="${field}"]`).locator('xpath=following-sibling::span[contains(@class,"field-message")]').textContent();

describe('quaternion algebra', () => {
  test('loads with no problems, shows the starting pair and draws the chart', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#algebra`);
    try {
      assert.equal(await page.evaluate(() => window.__qp.scene), 'algebra');
      await sleep(200);
      // p = (1, 1, 2, 0), q = (2, 0, 1, 1): pq = (0, 4, 4, 2) and qp = (0, 0, 6, 0) by (5.10).
      assert.equal(await readout(page, 'p'), '(w, x, y, z) = (1.0000, 1.0000, 2.0000, 0.0000)');
      assert.equal(await readout(page, 'pq'), '(0.0000, 4.0000, 4.0000, 2.0000)');
      assert.equal(await readout(page, 'qp'), '(0.0000, 0.0000, 6.0000, 0.0000)');
      const stats = await canvasStats(page);
      assert.ok(stats.drawnFraction > 0.05, `the chart looks blank (${(stats.drawnFraction * 100).toFixed(1)}% drawn)`);
      assert.ok(await page.locator('.scene-canvas').getAttribute('aria-label'), 'the canvas is described');
      assert.match(await page.locator('.formula').textContent(), /pq/, 'the matrix formula is shown');
      await screenshot(page, 'algebra');
      await assertNoProblems(page, problems, '#algebra');
    } finally {
      await context.close();
    }
  });

  test('the worked example preset gives (-60, 12, 30, 24) and (-60, 20, 14, 32), marks x, y, z and redraws', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#algebra`);
    try {
      const before = await canvasStats(page);
      await page.click('[data-preset="worked-example"]');
      // By hand (lecture, formula 5.10): (1,2,3,4)(5,6,7,8) = (-60, 12, 30, 24); the other way
      // round (-60, 20, 14, 32); pq - qp = (0, 2 v x v') = (0, -8, 16, -8).
      assert.equal(await readout(page, 'pq'), '(-60.0000, 12.0000, 30.0000, 24.0000)');
      assert.equal(await readout(page, 'qp'), '(-60.0000, 20.0000, 14.0000, 32.0000)');
      assert.equal(await readout(page, 'pq − qp'), '(0.0000, -8.0000, 16.0000, -8.0000)');
      const marked = await page.locator('.alg-compare td.mark-diff').evaluateAll((cells) => cells.map((c) => c.dataset.component));
      assert.deepEqual(marked, ['x', 'y', 'z', 'x', 'y', 'z'], 'the x, y, z cells of pq and qp are marked');
      const sentence = await page.locator('[data-readout="commutator sentence"]').textContent();
      assert.match(sentence, /v × v′ = \(-4\.0000, 8\.0000, -4\.0000\)/, sentence);
      // q* = (5, -6, -7, -8), |q|^2 = 174, q^-1 = q* / 174.
      assert.equal(await readout(page, 'q⁻¹'), tuple([5 / 174, -6 / 174, -7 / 174, -8 / 174]));
      assert.equal(await readout(page, 'q q⁻¹'), '(1.0000, 0.0000, 0.0000, 0.0000)');
      const formula = await page.locator('.formula').textContent();
      assert.match(formula, /−60/, 'the product column of P q shows -60');
      const after = await canvasStats(page);
      assert.ok((await changed(page, before, after)) > 0.01, 'the chart changed');

      await page.click('[data-preset="negate-q"]');
      assert.equal(await readout(page, 'pq'), '(60.0000, -12.0000, -30.0000, -24.0000)', 'q -> -q flips pq');
      await page.click('[data-preset="commute"]');
      assert.equal(await page.locator('.alg-compare td.mark-diff').count(), 0, 'p = q: nothing differs');
      await assertNoProblems(page, problems, 'presets');
    } finally {
      await context.close();
    }
  });

  test('the multiplication table sets p and q to basis quaternions: ij = k, ji = -k, i^2 = -1', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#algebra`);
    try {
      await page.click('[data-basis="12"]');
      assert.equal(await readout(page, 'pq'), '(0.0000, 0.0000, 0.0000, 1.0000)', 'ij = k');
      assert.equal(await readout(page, 'qp'), '(0.0000, 0.0000, 0.0000, -1.0000)', 'ji = -k');
      assert.equal(await page.getAttribute('[data-basis="12"]', 'aria-pressed'), 'true');
      assert.match(await page.locator('[data-readout="basis sentence"]').textContent(), /ij = k, but ji = −k/);
      assert.equal(await page.locator('[data-field="p-x"]').inputValue(), '1', 'the field shows p = i');
      await page.click('[data-basis="11"]');
      assert.equal(await readout(page, 'pq'), '(-1.0000, 0.0000, 0.0000, 0.0000)', 'i^2 = -1');
      assert.equal((await page.locator('[data-basis="21"]').textContent()).trim(), '−k', 'the cell for ji reads -k');
      await assertNoProblems(page, problems, 'basis table');
    } finally {
      await context.close();
    }
  });

  test('typing a component and moving a slider change pq to what the core computes', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#algebra`);
    try {
      const before = await canvasStats(page);
      await typeInto(page, 'q-x', '2.5');
      // p = (1, 1, 2, 0), q = (2, 2.5, 1, 1).
      assert.equal(await readout(page, 'pq'), tuple(product([1, 1, 2, 0], [2, 2.5, 1, 1])));
      assert.equal(await readout(page, 'qp'), tuple(product([2, 2.5, 1, 1], [1, 1, 2, 0])));
      // By hand too: pq.w = 1*2 - 1*2.5 - 2*1 - 0*1 = -2.5.
      assert.match(await readout(page, 'pq'), /^\(-2\.5000, /);
      assert.equal(await page.locator('[data-field="q-x-slider"]').inputValue(), '2.5', 'the slider follows the field');

      // The slider of p.w, by keyboard: one step of 0.1 up, so p = (1.1, 1, 2, 0).
      await page.locator('[data-field="p-w-slider"]').focus();
      await page.keyboard.press('ArrowRight');
      assert.equal(await page.locator('[data-field="p-w"]').inputValue(), '1.1');
      assert.equal(await readout(page, 'pq'), tuple(product([1.1, 1, 2, 0], [2, 2.5, 1, 1])));
      const after = await canvasStats(page);
      assert.ok((await changed(page, before, after)) > 0.005, 'the chart changed');
      await assertNoProblems(page, problems, 'typing and sliding');
    } finally {
      await context.close();
    }
  });

  test('bad typed values show a message beside the field and keep the last good state; q = 0 has no inverse', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#algebra`);
    try {
      const good = await readout(page, 'p');
      for (const [bad, pattern] of [
        ['', /type a number/],
        ['abc', /is not a number/],
        ['1e400', /too large/],
      ]) {
        await typeInto(page, 'p-w', bad);
        assert.match(await message(page, 'p-w'), pattern, `p.w = ${JSON.stringify(bad)}`);
        assert.equal(await page.getAttribute('[data-field="p-w"]', 'aria-invalid'), 'true');
        assert.equal(await readout(page, 'p'), good, `p keeps its last good value after ${JSON.stringify(bad)}`);
      }
      // Finite, but the products overflow: the core refuses, the field says why.
      await typeInto(page, 'p-w', '1e200');
      assert.equal(await message(page, 'p-w'), '', 'p.w = 1e200 alone is fine');
      const pqBefore = await readout(page, 'pq');
      await typeInto(page, 'q-w', '1e200');
      assert.match(await message(page, 'q-w'), /must be a finite number/);
      assert.equal(await readout(page, 'pq'), pqBefore, 'pq keeps its last good value');
      await typeInto(page, 'q-w', '2');
      assert.equal(await message(page, 'q-w'), '', 'a good value clears the message');
      await typeInto(page, 'p-w', '1');

      // The singular input: q = 0. The inverse shows the core's message; everything else shows.
      await page.click('[data-preset="zero-q"]');
      assert.match(await readout(page, 'q⁻¹'), /cannot invert the zero quaternion/);
      assert.match(await page.locator('[data-readout="inverse message"]').textContent(), /cannot invert the zero quaternion \(0, 0, 0, 0\)/);
      assert.equal(await readout(page, 'p + q'), '(1.0000, 1.0000, 2.0000, 0.0000)');
      assert.equal(await readout(page, 'pq'), '(0.0000, 0.0000, 0.0000, 0.0000)');
      assert.equal(await readout(page, '|q|'), '0.0000');
      const stats = await canvasStats(page);
      assert.ok(stats.drawnFraction > 0.05, 'the chart still draws');
      await page.getByRole('button', { name: 'Reset' }).click();
      assert.equal(await readout(page, 'q'), '(2.0000, 0.0000, 1.0000, 1.0000)');
      assert.equal(await page.locator('[data-readout="inverse message"]').textContent(), '');
      await assertNoProblems(page, problems, 'bad input');
    } finally {
      await context.close();
    }
  });

  test('readouts follow the (x, y, z, w) setting and lecture-hall mode', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#algebra`);
    try {
      await page.evaluate(() => localStorage.setItem('quaternion-playground.settings.v1', JSON.stringify({ order: 'xyzw' })));
      await page.reload();
      await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
      assert.equal(await readout(page, 'p'), '(x, y, z, w) = (1.0000, 2.0000, 0.0000, 1.0000)');
      const heads = await page.locator('.alg-compare thead th').allTextContents();
      assert.deepEqual(heads.slice(1), ['x', 'y', 'z', 'w']);
      const fields = await page.locator('.alg-editor').first().locator('input[type="text"]').evaluateAll((inputs) => inputs.map((i) => i.dataset.field));
      assert.deepEqual(fields, ['p-x', 'p-y', 'p-z', 'p-w'], 'the editor lists w last');
      const normal = await canvasStats(page);
      await page.click('#lecture-toggle');
      await sleep(150);
      const lecture = await canvasStats(page);
      assert.ok((await changed(page, normal, lecture)) > 0.01, 'lecture-hall mode redraws the chart larger');
      await screenshot(page, 'algebra-lecture-xyzw');
      await page.evaluate(() => localStorage.clear());
      await assertNoProblems(page, problems, 'settings');
    } finally {
      await context.close();
    }
  });
});

describe('the lecture formulas and the component order', () => {
  test('the unit-q preset: |q| = 1, so q⁻¹ = q* = (1/2, −1/2, −1/2, −1/2)', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#algebra`);
    try {
      const inverseTex = async () => (await formulaTexts(page)).find((t) => t.startsWith('\\begin{gathered} q^* ='));
      // The default q = (2, 0, 1, 1): |q|^2 = 6, not a unit quaternion.
      assert.match(await inverseTex(), /q\^\{-1\} = q\^\*\\ \\text\{for a unit \} q\\ \(\|q\| = 1\);\\ \\text\{here \} \|q\| \\ne 1/);
      await page.click('[data-preset="unit-q"]');
      // By hand: q = (1/2, 1/2, 1/2, 1/2), |q|^2 = 4/4 = 1, q* = (1/2, -1/2, -1/2, -1/2) and
      // q^-1 = q* / 1 = q*.
      assert.equal(await readout(page, 'q'), tuple([0.5, 0.5, 0.5, 0.5]));
      assert.equal(await readout(page, '|q|'), '1.0000');
      assert.equal(await readout(page, 'q⁻¹'), tuple([0.5, -0.5, -0.5, -0.5]));
      assert.equal(await readout(page, 'q*'), tuple([0.5, -0.5, -0.5, -0.5]));
      assert.match(await inverseTex(), /\|q\| = 1:\\ q\^\{-1\} = q\^\* = \(0\.500,\\ -0\.500,\\ -0\.500,\\ -0\.500\) \\end\{gathered\}$/);
      await assertNoProblems(page, problems, 'unit q');
    } finally {
      await context.close();
    }
  });

  test('with the order (x, y, z, w) every quaternion tuple in an equation names its order, and the matrix P says its own', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#algebra?order=xyzw`);
    try {
      const texts = await formulaTexts(page);
      // A 4-tuple of numbers, e.g. "(0,\ 0,\ 0,\ 1)", and what follows it.
      const tuples = texts.flatMap((t) => [...t.matchAll(/\((-?[\d.]+,\\ ){3}-?[\d.]+\)(_\{[a-z]+\})?/g)].map((m) => m[0]));
      assert.ok(tuples.length >= 6, `the algebra formulas show quaternions: ${tuples.join(' ')}`);
      for (const t of tuples) assert.ok(t.endsWith('_{xyzw}'), `${t} does not say its order (x, y, z, w)`);
      const all = texts.join('\n');
      // p = (1, 1, 2, 0), q = (2, 0, 1, 1). By hand: q q^-1 = 1 = (w = 1, 0, 0, 0), which in the
      // order x, y, z, w is (0, 0, 0, 1), and s = p.w = 1 is (0, 0, 0, 1) too.
      assert.match(all, /q\\,q\^\{-1\} = \(0,\\ 0,\\ 0,\\ 1\)_\{xyzw\} = \[1, \\mathbf\{0\}\] = 1/);
      assert.match(all, /s\\,q = \(0,\\ 0,\\ 0,\\ 1\)_\{xyzw\}\\,q = \(0,\\ 1,\\ 1,\\ 2\)_\{xyzw\} = q\\,s/);
      // u u' = [0, u][0, u'] with u = (1, 2, 0), u' = (0, 1, 1): -u.u' = -2, u x u' = (2, -1, 1).
      assert.match(all, /u\\,u' = \(2,\\ -1,\\ 1,\\ -2\)_\{xyzw\}/);
      // The matrix P is the lecture's, rows and columns w, x, y, z, and the line says so.
      assert.match(all, /\\begin\{matrix\} w \\\\ x \\\\ y \\\\ z \\end\{matrix\}\}\\underset\{P\}/);
      assert.ok(texts.includes("\\scriptstyle \\text{rows and columns in the lecture's order } (w,\\ x,\\ y,\\ z)"), 'the order of P is stated');
      // Readouts name the order too.
      assert.equal(await readout(page, 'q q⁻¹'), '(0.0000, 0.0000, 0.0000, 1.0000) as (x, y, z, w)');
      await assertNoProblems(page, problems, 'xyzw');
    } finally {
      await context.close();
    }
  });
});
