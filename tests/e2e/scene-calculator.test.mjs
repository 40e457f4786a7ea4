// End-to-end tests of the calculator scene (#calculator), in headless Chromium: typing an
// expression shows its result in both component orders and its working; bad input is underlined
// where it is wrong and the last good result stays; the scene's p and q are known by name.
// Expected numbers are derived by hand (formula 5.10 of the lecture, the complex quotient).
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';

import { assertNoProblems, canvasStats, openPage, readout, screenshot, sleep, startSuite } from './harness.mjs';

let suite;

before(async () => {
  suite = await startSuite();
});

after(async () => {
  await suite?.stop();
});

/** Replaces the calculator's text with `text` at once (one input event, as a paste). */
const pasteSource = (page, text) => page.locator('[data-field="calc-source"]').fill(text);

/** Replaces the calculator's text with `text` as a user types it, key by key. */
async function typeSource(page, text) {
  const box = page.locator('[data-field="calc-source"]');
  await box.fill('');
  await box.pressSequentially(text, { delay: 5 });
}

describe('the calculator scene', () => {
  test('typing the worked example shows (-60, 12, 30, 24) in both orders and the working by (5.10)', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#calculator`);
    try {
      assert.equal(await page.evaluate(() => window.__qp.scene), 'calculator');
      const stats = await canvasStats(page);
      assert.ok(stats.drawnFraction > 0.05, `the chart looks blank (${(stats.drawnFraction * 100).toFixed(1)}% drawn)`);
      await typeSource(page, '(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)');
      // By hand, (5.10): w = 5 - 12 - 21 - 32, x = 6 + 10 + 24 - 28, y = 7 - 16 + 15 + 24, z = 8 + 14 - 18 + 20.
      assert.equal(await readout(page, '(w, x, y, z)'), '(-60.0000, 12.0000, 30.0000, 24.0000)');
      assert.equal(await readout(page, '(x, y, z, w)'), '(12.0000, 30.0000, 24.0000, -60.0000)');
      assert.equal(await readout(page, 'kind'), 'quaternion');
      assert.match(await readout(page, 'axis-angle'), /not a unit quaternion/);
      const steps = await page.locator('.calc-step').count();
      assert.equal(steps, 1, 'one product worked out');
      const lines = await page.locator('.calc-step-lines li').allTextContents();
      assert.ok(lines.includes('2i·(5 + 6i + 7j + 8k) = 10i + 12i² + 14ij + 16ik = 10i - 12 + 14k - 16j'), `the distributive law, term by term:\n${lines.join('\n')}`);
      assert.ok(lines.includes('w = p0q0 - p1q1 - p2q2 - p3q3 = 1·5 - 2·6 - 3·7 - 4·8 = -60'), `formula (5.10) with the numbers:\n${lines.join('\n')}`);
      assert.equal(await page.locator('.calc-step .calc-matrix math').count(), 1, 'the matrix form is typeset');
      assert.equal(await page.locator('[data-readout="error range"]').count(), 0, 'nothing underlined');
      await screenshot(page, 'calculator');
      await assertNoProblems(page, problems, 'typing the worked example');
    } finally {
      await context.close();
    }
  });

  test('bad input is underlined where it is wrong, named in a message, and the last result stays', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#calculator`);
    try {
      await typeSource(page, '(1 + 2i)/(3 + 4i)');
      // (ac + bd)/(c^2 + d^2) = 11/25 = 0.44 and (bc - ad)/(c^2 + d^2) = 2/25 = 0.08.
      assert.equal(await readout(page, 'result'), '0.4400 + 0.0800i');
      assert.ok((await page.locator('.calc-step-lines li').allTextContents()).includes('= 11/25 + 2/25 i'), 'the quotient formula with the numbers');
      // Pasted at once, so that the quotient is the last input that worked.
      await pasteSource(page, '1 + * 2');
      assert.equal(await readout(page, 'calc message'), "expected a number or '(' at column 5: found '*'");
      const range = page.locator('[data-readout="error range"]');
      assert.equal(await range.count(), 1);
      assert.equal(await range.textContent(), '*', 'the * is underlined');
      assert.equal(await page.locator('[data-readout="error echo"]').textContent(), '1 + * 2', 'the whole line is echoed');
      const decoration = await range.evaluate((e) => getComputedStyle(e).textDecorationLine);
      assert.match(decoration, /underline/, 'the range is drawn underlined');
      assert.equal(await readout(page, 'result'), '0.4400 + 0.0800i', 'the last good result stays');
      assert.ok(await page.locator('.calc-panels').evaluate((e) => e.classList.contains('calc-stale')), 'and is marked as stale');
      assert.equal(await page.locator('[data-field="calc-source"]').getAttribute('aria-invalid'), 'true');
      await screenshot(page, 'calculator-error');
      // An error on the second line: the message names the line and the range is there.
      await typeSource(page, 'a = 2\na / (i - i)');
      assert.match(await readout(page, 'calc message'), /^division by zero at line 2, column 5/);
      assert.equal(await range.textContent(), '(i - i)');
      // Fixing the input clears the underline.
      await typeSource(page, 'a = 2\na / (i + i)');
      assert.equal(await page.locator('[data-readout="error range"]').count(), 0);
      assert.equal(await readout(page, 'result'), '0.0000 − 1.0000i', '2 / 2i = -i');
      assert.ok(!(await page.locator('.calc-panels').evaluate((e) => e.classList.contains('calc-stale'))), 'no longer stale');
      await assertNoProblems(page, problems, 'bad input');
    } finally {
      await context.close();
    }
  });

  test('user text with markup stays plain text', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#calculator`);
    try {
      await typeSource(page, '<b>x</b>');
      assert.equal(await page.locator('.calc-echo b').count(), 0, 'no element made from the input');
      assert.equal(await page.locator('[data-readout="error range"]').textContent(), '<');
      await assertNoProblems(page, problems, 'markup');
    } finally {
      await context.close();
    }
  });

  test('the scene p and q are known by name, follow their fields, and the precision picker applies', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#calculator`);
    try {
      await typeSource(page, 'p q');
      // p = (1, 1, 2, 0), q = (2, 0, 1, 1): (5.10) gives (2 - 0 - 2 - 0, 0 + 2 + 2 - 0, 1 - 1 + 4 + 0, 1 + 0 - 0 + 1).
      assert.equal(await readout(page, '(w, x, y, z)'), '(0.0000, 4.0000, 4.0000, 2.0000)');
      const before = await canvasStats(page);
      await page.locator('[data-field="calc-q"]').fill('k');
      await page.locator('[data-field="calc-q"]').dispatchEvent('input');
      // (1 + i + 2j) k = k + ik + 2jk = k - j + 2i.
      assert.equal(await readout(page, '(w, x, y, z)'), '(0.0000, 2.0000, -1.0000, 1.0000)');
      const afterStats = await canvasStats(page);
      assert.notEqual(before.drawnFraction, afterStats.drawnFraction, 'the chart follows q');
      await page.locator('[data-field="calc-q"]').fill('1 +');
      await page.locator('[data-field="calc-q"]').dispatchEvent('input');
      assert.match(await page.locator('#calc-q-message').textContent(), /^q: expected a number or '\(' at column 4/);
      assert.equal(await readout(page, 'q'), '(0.0000, 0.0000, 0.0000, 1.0000)', 'q keeps its last good value');
      await page.selectOption('[data-field="calc-digits"]', '2');
      assert.equal(await readout(page, '(w, x, y, z)'), '(0.00, 2.00, -1.00, 1.00)');
      // A unit quaternion: 90 degrees about z.
      await typeSource(page, 'rot(0, 0, 1, pi/2)');
      assert.equal(await readout(page, 'axis-angle'), 'axis (0.00, 0.00, 1.00), angle 1.5708 rad = 90.00°');
      await sleep(50);
      await assertNoProblems(page, problems, 'p, q and digits');
    } finally {
      await context.close();
    }
  });
});
