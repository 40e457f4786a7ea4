// End-to-end tests of the complex-numbers scene (`complex`) in headless Chromium: it loads with no problems
// and shows the lecture's numbers; typing, dragging, the keyboard, "multiply z1 by i" and the
// presets change the readouts to what the core computes (checked against the lecture's formulas
// by hand and against the built WASM core loaded in node); bad typed values get a message beside
// the field and keep the last good state; z2 = 0 makes only the quotient undefined.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import { assertNoProblems, canvasStats, changed, f4, openPage, readout, screenshot, startSuite, typeInto } from './harness.mjs';

let suite;
let core;

before(async () => {
  suite = await startSuite(); // checks web/pkg first
  core = await import('../../web/pkg/quaternion_playground.js');
  core.initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });
});

after(async () => {
  await suite?.stop();
});

/** "a + bi" as the readouts print it (lib/format.js `f.complex`: 4 decimals, no "-0.0000", U+2212 between the terms). */
function fc(re, im) {
  return `${f4(re)} ${im < 0 && f4(im) !== '0.0000' ? '\u2212' : '+'} ${f4(Math.abs(im))}i`;
}

/** The core's product and quotient of a + bi and c + di, computed in node. */
function coreResults(a, b, c, d) {
  const z1 = new core.Complex(a, b);
  const z2 = new core.Complex(c, d);
  const p = z1.mul(z2);
  const q = z1.div(z2);
  try {
    return { product: [p.re, p.im], quotient: [q.re, q.im], r: p.abs() };
  } finally {
    [z1, z2, p, q].forEach((o) => o.free());
  }
}

/** The formula block of the four operations. */
const OPERATIONS = '.complex-formula[aria-label="The four operations"]';
const POLAR = '.complex-formula[aria-label^="Scalar multiplication"]';
const fieldMessage = (page, name) => page.locator(`.field:has([data-field="${name}"]) .field-message`).textContent();

/** The canvas, its CSS box, and the screen point of the plane point re + im i at `extent`. */
async function plane(page, extent) {
  const box = await page.locator('.scene-canvas').boundingBox();
  const s = (0.5 * Math.min(box.width, box.height)) / extent;
  return (re, im) => [box.x + box.width / 2 + s * re, box.y + box.height / 2 - s * im];
}

describe('complex numbers', () => {
  test('loads with no problems and shows the lecture operations on z1 = 2 + i, z2 = -1 + i', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#complex`);
    try {
      assert.equal(await page.evaluate(() => window.__qp.scene), 'complex');
      const stats = await canvasStats(page);
      assert.ok(stats.drawnFraction > 0.05, `the plane looks blank (${(stats.drawnFraction * 100).toFixed(2)}% drawn)`);
      // By hand: (a + c) + (b + d)i = 1 + 2i; (a - c) + (b - d)i = 3 + 0i;
      // (ac - bd) + (ad + bc)i = (-2 - 1) + (2 - 1)i = -3 + i;
      // (ac + bd)/(c^2 + d^2) + (bc - ad)/(c^2 + d^2) i = -1/2 - 3/2 i; z1* = 2 - i.
      assert.equal(await readout(page, 'z1 + z2'), fc(1, 2));
      assert.equal(await readout(page, 'z1 - z2'), fc(3, 0));
      assert.equal(await readout(page, 'z1 z2'), fc(-3, 1));
      assert.equal(await readout(page, 'z1 / z2'), fc(-0.5, -1.5));
      assert.match(await readout(page, 'z1*'), new RegExp(`^${fc(2, -1)}`));
      // (2 + i)(2 - i) = 4 + 1 = 5 = |z1|^2; i^2 = (0, 1)(0, 1) = (-1, 0).
      assert.match(await readout(page, 'z1 z1*'), /= 5\.0000 \+ 0\.0000i = \|z1\|² = 5\.0000/);
      assert.match(await readout(page, 'i²'), /= \(-1\.0000, 0\.0000\) = -1\.0000$/);
      // |z1| |z2| = sqrt 5 sqrt 2 = sqrt 10 = 3.1623 = |-3 + i|.
      assert.match(await readout(page, 'lengths multiply'), /= 3\.1623 = \|z1 z2\| = 3\.1623$/);
      const tex = await page.locator(OPERATIONS).getAttribute('data-tex');
      assert.match(tex, /\(ac - bd\) \+ \(ad \+ bc\)i/, 'the lecture formula');
      assert.match(tex, /= \(-2 - 1\) \+ \(2 - 1\)i = -3 \+ 1i/, 'with the numbers substituted (whole numbers without decimals)');
      assert.equal(await page.locator('.scene-canvas').getAttribute('aria-label').then((l) => l.includes('complex plane')), true);
      await assertNoProblems(page, problems, '#complex');
    } finally {
      await context.close();
    }
  });

  test('typing z1 = 1 + 2i and z2 = 3 + 4i gives the product the core computes, -5 + 10i', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#complex`);
    try {
      const before = await canvasStats(page);
      await typeInto(page, 'z1-re', 1);
      await typeInto(page, 'z1-im', 2);
      await typeInto(page, 'z2-re', 3);
      await typeInto(page, 'z2-im', 4);
      const expected = coreResults(1, 2, 3, 4);
      // By hand: (1 + 2i)(3 + 4i) = (3 - 8) + (4 + 6)i = -5 + 10i.
      assert.deepEqual(expected.product, [-5, 10]);
      assert.equal(await readout(page, 'z1 z2'), fc(...expected.product));
      assert.equal(await readout(page, 'z1 / z2'), fc(...expected.quotient));
      assert.equal(await readout(page, 'z1 / z2'), fc(0.44, 0.08));
      assert.match(await readout(page, 'lengths multiply'), new RegExp(`= \\|z1 z2\\| = ${expected.r.toFixed(4)}$`));
      const after = await canvasStats(page);
      assert.ok((await changed(page, before, after)) > 0.01, 'the picture changed');
      await assertNoProblems(page, problems, 'typing');
    } finally {
      await context.close();
    }
  });

  test('bad typed values get a message beside the field and keep the last good state; z2 = 0 leaves only the quotient undefined', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#complex`);
    try {
      for (const [value, message] of [
        ['', /type a number/],
        ['abc', /is not a number/],
        ['1e400', /too large/],
        // |z1|^2 = 1e400 overflows: the core refuses it.
        ['1e200', /must be a finite number/],
      ]) {
        await typeInto(page, 'z1-re', value);
        assert.match(await fieldMessage(page, 'z1-re'), message, `Re z1 = ${JSON.stringify(value)}`);
        assert.equal(await readout(page, 'z1'), fc(2, 1), `z1 kept after ${JSON.stringify(value)}`);
        assert.equal(await readout(page, 'z1 z2'), fc(-3, 1));
      }
      await typeInto(page, 'z1-re', 2);
      assert.equal(await fieldMessage(page, 'z1-re'), '', 'a good value clears the message');
      // The singular input: z2 = 0.
      const before = await canvasStats(page);
      await typeInto(page, 'z2-re', 0);
      await typeInto(page, 'z2-im', 0);
      assert.match(await readout(page, 'z1 / z2'), /^undefined: cannot divide by the complex number 0/);
      assert.equal(await readout(page, 'z1 + z2'), fc(2, 1));
      assert.equal(await readout(page, 'z1 - z2'), fc(2, 1));
      assert.equal(await readout(page, 'z1 z2'), fc(0, 0));
      assert.match(await readout(page, 'polar z2'), /θ2 undefined/);
      assert.match(await page.locator(OPERATIONS).getAttribute('data-tex'), /undefined/);
      const after = await canvasStats(page);
      assert.ok((await changed(page, before, after)) > 0.005, 'the picture changed');
      await assertNoProblems(page, problems, 'bad input');
    } finally {
      await context.close();
    }
  });

  test('dragging z1, the arrow keys and "multiply z1 by i" move the points as the core computes', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#complex`);
    try {
      // The start fits 4 units from the centre to the nearer edge (1.25 x the farthest, 3).
      const at = await plane(page, 4);
      const before = await canvasStats(page);
      const [x0, y0] = at(2, 1);
      const [x1, y1] = at(1, -1);
      await page.mouse.move(x0, y0);
      await page.mouse.down();
      await page.mouse.move((x0 + x1) / 2, (y0 + y1) / 2, { steps: 3 });
      await page.mouse.move(x1, y1, { steps: 3 });
      await page.mouse.up();
      assert.equal(await readout(page, 'z1'), fc(1, -1), 'z1 is under the pointer');
      // (1 - i)(-1 + i) = (-1 + 1) + (1 + 1)i = 2i.
      const dragged = coreResults(1, -1, -1, 1);
      assert.equal(await readout(page, 'z1 z2'), fc(...dragged.product));
      assert.equal(await readout(page, 'z1 z2'), fc(0, 2));
      const afterDrag = await canvasStats(page);
      assert.ok((await changed(page, before, afterDrag)) > 0.01, 'the picture changed');

      // Twice times i: (1 - i) i^2 = -(1 - i) = -1 + i, a half turn.
      await page.click('[data-action="times-i"]');
      assert.equal(await readout(page, 'z1'), fc(1, 1), '(1 - i) i = i + 1');
      await page.click('[data-action="times-i"]');
      assert.equal(await readout(page, 'z1'), fc(-1, 1));
      const times = await readout(page, 'times i');
      assert.match(times, /i² = -1\.0000 \+ 0\.0000i/);
      assert.match(times, /turned by 3\.1416 rad/);

      // Arrow keys on the focused picture: a tenth of the grid step (1) per press.
      await page.locator('.scene-canvas').focus();
      await page.keyboard.press('ArrowRight');
      assert.equal(await readout(page, 'z1'), fc(-0.9, 1));
      await page.keyboard.press('2');
      assert.equal(await readout(page, 'arrow keys move'), 'z2');
      await page.keyboard.press('Shift+ArrowDown');
      assert.equal(await readout(page, 'z2'), fc(-1, 0));
      assert.equal(await page.evaluate(() => window.__qp.scene), 'complex', 'the arrow keys did not change the scene');
      await assertNoProblems(page, problems, 'drag and keys');
    } finally {
      await context.close();
    }
  });

  test('the presets show the classic cases, checkboxes hide results, angles follow the settings', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#complex`);
    try {
      await page.click('[data-preset="textbook-product"]');
      assert.equal(await readout(page, 'z1 z2'), fc(-5, 10));
      await page.click('[data-preset="i-times-i"]');
      // i i = (0 - 1) + (0 + 0)i = -1; the angles pi/2 + pi/2 = pi.
      assert.equal(await readout(page, 'z1 z2'), fc(-1, 0));
      assert.match(await readout(page, 'angles add'), /= 3\.1416 rad; arg\(z1 z2\) = 3\.1416 rad$/);
      assert.equal(await page.isChecked('[data-field="show-sum"]'), false, 'the preset shows only the product');
      const only = await canvasStats(page);
      await page.click('[data-field="show-sum"]');
      const withSum = await canvasStats(page);
      assert.ok((await changed(page, only, withSum)) > 0.001, 'the sum appeared');
      await page.click('[data-preset="unit-rotation"]');
      // |z2| = |cos 60deg + i sin 60deg| = 1, so |z1 z2| = |z1| = |2 + 0.5i| = sqrt(4.25).
      assert.match(await readout(page, 'polar z2'), /^r2 = 1\.0000, θ2 = 1\.0472 rad$/);
      assert.match(await readout(page, 'polar z1 z2'), new RegExp(`^r = ${Math.sqrt(4.25).toFixed(4)}`));
      await page.click('[data-preset="zero-divisor"]');
      assert.match(await readout(page, 'z1 / z2'), /^undefined/);
      await page.click('[data-action="reset"]');
      assert.equal(await readout(page, 'z1 z2'), fc(-3, 1));
      assert.equal(await page.isChecked('[data-field="show-sum"]'), true);
      // Degrees, as chosen in the Conventions scene: theta1 = atan2(1, 2) = 26.57 degrees.
      // (The link parameter unit=deg sets it for this scene, as the Conventions scene would.)
      await page.evaluate(() => window.__qp.host.update([['unit', 'deg']]));
      assert.match(await readout(page, 'polar z1'), /θ1 = 26\.57°/);
      await page.evaluate(() => window.__qp.host.update([['unit', 'rad']]));
      await screenshot(page, 'complex');
      await assertNoProblems(page, problems, 'presets');
    } finally {
      await context.close();
    }
  });
});

describe('the lecture formulas on the slide', () => {
  test('the Number Sets, i² = −1, scalar multiplication and the polar quotient with z1 = 2 + i, z2 = −1 + i', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#complex`);
    try {
      assert.equal(await page.locator('[data-formula="number sets"]').textContent(), 'ℕ ⊂ ℤ ⊂ ℚ ⊂ ℝ ⊂ ℂ, then the quaternions ℍ');
      // i^2 = (0, 1)(0, 1) = (0 - 1, 0 + 0) = (-1, 0) = -1.
      const unit = await page.locator('.complex-formula[aria-label="The imaginary unit"]').getAttribute('data-tex');
      assert.match(unit, /i\^2 = \(0, 1\)\(0, 1\) = \(-1,\\ 0\) = -1$/, unit);
      const polar = await page.locator(POLAR).getAttribute('data-tex');
      // By hand: r1 = |2 + i| = sqrt 5 = 2.236, theta1 = atan(1/2) = 0.4636 rad, so
      // cos theta1 + i sin theta1 = (2 + i)/sqrt 5 = 0.894 + 0.447i, and r1 times it is z1.
      assert.match(polar, /k\(a \+ bi\) = ka \+ kbi/, 'the lecture\'s scalar multiplication');
      assert.match(polar, /= 2\.236 \\cdot \(0\.894 \+ 0\.447i\) = 2 \+ 1i/, polar);
      // The quotient in polar form: r1/r2 = sqrt 5 / sqrt 2 = 1.581; theta2 = 3 pi/4 = 2.3562,
      // theta1 - theta2 = 0.4636 - 2.3562 = -1.8925 rad; z1/z2 = -1/2 - 3/2 i.
      assert.match(polar, /\\tfrac\{r_1\}\{r_2\} \[\\cos\(\\theta_1 - \\theta_2\) \+ i\\sin\(\\theta_1 - \\theta_2\)\]/, 'the lecture\'s polar quotient');
      assert.match(polar, /r_1 \/ r_2 = 2\.236 \/ 1\.414 = 1\.581/, polar);
      assert.match(polar, /\\theta_1 - \\theta_2 = -1\.893\\ \\text\{rad\}/, polar);
      assert.match(polar, /z_1 \/ z_2 = -0\.500 - 1\.500i/, polar);
      // The product: r1 r2 = sqrt 10 = 3.162, theta1 + theta2 = 2.8198 rad, z1 z2 = -3 + i.
      assert.match(polar, /r_1 r_2 = 2\.236 \\cdot 1\.414 = 3\.162/, polar);
      assert.match(polar, /\\theta_1 \+ \\theta_2 = 2\.820\\ \\text\{rad\}:\\ z_1 z_2 = -3 \+ 1i/, polar);
      await assertNoProblems(page, problems, 'the formulas');
    } finally {
      await context.close();
    }
  });

  test('in degrees the polar angles read in degrees; with z2 = 0 the polar quotient is undefined', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#complex?unit=deg`);
    try {
      // theta1 - theta2 = 26.565° - 135° = -108.435°.
      assert.match(await page.locator(POLAR).getAttribute('data-tex'), /\\theta_1 - \\theta_2 = -108\.43\^\\circ/);
      await typeInto(page, 'z2-re', 0);
      await typeInto(page, 'z2-im', 0);
      assert.match(await page.locator(POLAR).getAttribute('data-tex'), /r_2 = 0:\\ \\text\{undefined\}/);
      await assertNoProblems(page, problems, 'degrees, z2 = 0');
    } finally {
      await context.close();
    }
  });
});
