// The layout suite: every scene at the sizes its users have, in headless Chromium, measured from
// element boxes (tests/e2e/layout-probe.mjs): a phone in portrait and landscape (touch), and a
// projector (1280×720, 1366×768, 1920×1080) in normal and lecture-hall mode. In lecture-hall
// mode the picture and the formulas are wholly on the first screen, side by side; nowhere does
// text overlap text or the page scroll sideways; on a phone the header stacks and the picture
// starts on the first screen. Then the presenter's keys: Space, R, paging with state kept and
// the top shown, the help. The screenshots are saved to test-results/layout/ (build output).
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { openPage, startSuite, sleep } from './harness.mjs';
import { repoDir } from './server.mjs';
import { measureScene, edgePixels, assertNoOverlapOrSideScroll, slideMisses, assertStackedHeader, assertPictureOnFirstScreen } from './layout-probe.mjs';

export const LAYOUT_DIR = path.join(repoDir, 'test-results', 'layout');
export const PHONES = [
  ['phone-390x844', { width: 390, height: 844 }],
  ['phone-844x390', { width: 844, height: 390 }],
];
export const PROJECTORS = [
  ['1280x720', { width: 1280, height: 720 }],
  ['1366x768', { width: 1366, height: 768 }],
  ['1920x1080', { width: 1920, height: 1080 }],
];

let suite;
let scenes;
const report = [];

before(async () => {
  suite = await startSuite();
  fs.mkdirSync(LAYOUT_DIR, { recursive: true });
  const { context, page } = await openPage(suite.browser, suite.server.url);
  scenes = await page.evaluate(() => window.__qp.scenes);
  await context.close();
});

after(async () => {
  if (report.length) fs.writeFileSync(path.join(LAYOUT_DIR, 'report.json'), JSON.stringify(report, null, 1));
  await suite?.stop();
});

/** Mounts scene `id` in the open page (paused where it plays) and waits for its formulas. */
async function show(page, id, extra = '') {
  await page.evaluate(([id, extra]) => {
    location.hash = `${id}?v=1${extra}`;
  }, [id, extra]);
  await page.waitForFunction((id) => window.__qp.scene === id && document.querySelector('.scene-canvas'), id);
  await page.evaluate(() => {
    const i = window.__qp.instance;
    if (i?.hasPlay && document.querySelector('[data-action="play"]')?.getAttribute('aria-pressed') === 'false') i.togglePlay();
    window.scrollTo(0, 0);
  });
  await page.evaluate(() => document.fonts.ready);
  await sleep(250); // the formulas' fit follows their typesetting
}

describe('the layout at every size', () => {
  for (const [size, viewport] of PROJECTORS) {
    test(`lecture-hall mode at ${size}: every scene's picture and formulas are on the first screen, side by side, with no overlap or sideways scroll`, async () => {
      const { context, page } = await openPage(suite.browser, `${suite.server.url}#complex?v=1&lecture=1`, { viewport, reducedMotion: 'reduce' });
      try {
        const misses = [];
        for (const id of scenes) {
          await show(page, id, '&lecture=1');
          const m = await page.evaluate(measureScene);
          await page.screenshot({ path: path.join(LAYOUT_DIR, `${id}-lecture-${size}.png`) });
          const where = `${id}, lecture-hall mode at ${size}`;
          assertNoOverlapOrSideScroll(m, where);
          const missed = slideMisses(m, where);
          report.push({ scene: id, mode: 'lecture', size, pageHeight: m.scroll.height, pictureAndFormulaFit: missed.length === 0, picture: m.picture, formulas: m.formulas });
          misses.push(...missed);
          assert.ok(m.formulas.length > 0 || id === 'benchmark' || id === 'calculator', `${where}: no formula on the slide`);
        }
        assert.deepEqual(misses, []);
      } finally {
        await context.close();
      }
    });

    test(`normal mode at ${size}: no scene has overlapping text or a sideways scroll`, async () => {
      const { context, page } = await openPage(suite.browser, suite.server.url, { viewport, reducedMotion: 'reduce' });
      try {
        for (const id of scenes) {
          await show(page, id);
          const m = await page.evaluate(measureScene);
          report.push({ scene: id, mode: 'normal', size, pageHeight: m.scroll.height });
          if (size === '1280x720') await page.screenshot({ path: path.join(LAYOUT_DIR, `${id}-normal-${size}.png`) });
          assertNoOverlapOrSideScroll(m, `${id}, normal mode at ${size}`);
        }
      } finally {
        await context.close();
      }
    });
  }

  for (const [size, viewport] of PHONES) {
    test(`a phone at ${size}: the header stacks, the picture starts on the first screen, no overlap or sideways scroll`, async () => {
      const { context, page } = await openPage(suite.browser, suite.server.url, { viewport, hasTouch: true, isMobile: true, reducedMotion: 'reduce' });
      try {
        for (const id of scenes) {
          await show(page, id);
          const m = await page.evaluate(measureScene);
          await page.screenshot({ path: path.join(LAYOUT_DIR, `${id}-${size}.png`) });
          const where = `${id} on a phone at ${size}`;
          report.push({ scene: id, mode: 'phone', size, pageHeight: m.scroll.height, pictureTop: m.picture.top });
          assertNoOverlapOrSideScroll(m, where);
          assertPictureOnFirstScreen(m, where);
          if (viewport.width < 600) assertStackedHeader(m, where);
        }
      } finally {
        await context.close();
      }
    });
  }
});

describe('touch, focus and the presenter keys', () => {
  test('a swipe on a chart that cannot be dragged scrolls the page (the algebra chart, on a phone)', async () => {
    const { context, page } = await openPage(suite.browser, `${suite.server.url}#algebra`, { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    try {
      const box = await page.locator('.scene-canvas').boundingBox();
      await page.evaluate((y) => window.scrollTo(0, y), box.y - 100);
      const before = await page.evaluate(() => window.scrollY);
      const session = await context.newCDPSession(page);
      const x = box.x + box.width / 2;
      const y0 = Math.min(box.y - before + box.height * 0.8, 800);
      await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y: y0 }] });
      for (let i = 1; i <= 10; i++) {
        await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: y0 - 25 * i }] });
        await sleep(16);
      }
      await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
      await sleep(400);
      const afterY = await page.evaluate(() => window.scrollY);
      assert.ok(afterY - before > 100, `a 250 px swipe up on the chart scrolled the page by ${afterY - before} px`);
    } finally {
      await context.close();
    }
  });

  test('the canvas shows a focus ring when it has the keyboard focus (its pixels are on screen)', async () => {
    const { context, page } = await openPage(suite.browser, `${suite.server.url}#axis-angle`, { viewport: { width: 1280, height: 800 }, colorScheme: 'dark' });
    try {
      // The focus colour as the page resolves it (light-dark(...) in the dark scheme).
      const focus = await page.evaluate(() => {
        const probe = document.createElement('div');
        probe.style.color = 'var(--focus)';
        document.body.append(probe);
        const color = getComputedStyle(probe).color;
        probe.remove();
        return color;
      });
      const rgb = focus.match(/\d+/g).slice(0, 3).map(Number);
      // The keyboard: Tab from an element put just before the canvas.
      await page.evaluate(() => {
        const canvas = document.querySelector('.scene-canvas');
        const before = document.createElement('button');
        before.textContent = 'before';
        canvas.parentElement.before(before);
        before.focus();
      });
      await sleep(100);
      const box = await page.locator('.canvas-box').boundingBox();
      const shot = async () => (await page.screenshot({ clip: box })).toString('base64');
      const unfocused = await page.evaluate(edgePixels, { png: await shot(), rgb });
      await page.keyboard.press('Tab');
      assert.equal(await page.evaluate(() => document.activeElement?.classList.contains('scene-canvas')), true, 'Tab did not reach the canvas');
      const focused = await page.evaluate(edgePixels, { png: await shot(), rgb });
      await page.screenshot({ path: path.join(LAYOUT_DIR, 'focus-ring-axis-angle.png'), clip: box });
      assert.ok(focused.fraction > 0.6, `with the focus, ${(100 * focused.fraction).toFixed(1)} % of the canvas edge has the focus colour ${focus}`);
      assert.ok(unfocused.fraction < 0.1, `without the focus, ${(100 * unfocused.fraction).toFixed(1)} % of the edge already has it`);
    } finally {
      await context.close();
    }
  });

  test('Space plays and pauses, R resets, + and − change the speed, whatever is not a button or a text box has the focus', async () => {
    const { context, page } = await openPage(suite.browser, `${suite.server.url}#slerp?v=1&t=0.3&play=0`);
    try {
      const playing = () => page.evaluate(() => window.__qp.instance.getState().play);
      assert.equal(await playing(), false);
      await page.locator('.scene-title').focus();
      await page.keyboard.press(' ');
      assert.equal(await playing(), true, 'Space on the title did not start Play');
      await page.locator('.scene-canvas').focus();
      await page.keyboard.press(' ');
      assert.equal(await playing(), false, 'Space on the canvas did not pause');
      await page.keyboard.press('+');
      await page.keyboard.press('+');
      assert.equal(await page.evaluate(() => window.__qp.instance.speed), 4, 'two + from 1× give 4×');
      await page.keyboard.press('-');
      assert.equal(await page.locator('[data-field="speed"]').inputValue(), '2', 'the speed control shows 2× after one −');
      await page.locator('[data-preset="right-angle"], .presets button').first().click();
      await page.locator('.scene-title').focus();
      await page.keyboard.press('r');
      const defaults = await page.evaluate(() => window.__qp.defaults('slerp'));
      const state = await page.evaluate(() => window.__qp.instance.getState());
      assert.deepEqual({ t: state.t, start: Array.from(state.start), end: Array.from(state.end) }, { t: defaults.t, start: Array.from(defaults.start), end: Array.from(defaults.end) }, 'R did not restore the defaults');
      // A focused button keeps Space for itself.
      await page.locator('[data-action="reset"]').focus();
      await page.keyboard.press(' ');
      assert.equal(await playing(), false, 'Space on Reset started Play');
    } finally {
      await context.close();
    }
  });

  test('paging away and back keeps a scene\u2019s state, and every scene opens at its top; in lecture-hall mode PageDown pages from a slider too', async () => {
    const { context, page } = await openPage(suite.browser, `${suite.server.url}#slerp?v=1&t=0.3&play=0`, { viewport: { width: 1280, height: 720 } });
    try {
      await page.locator('[data-field="t"], input[name="t"]').first().fill('0.85');
      await page.locator('.scene-title').focus();
      await page.evaluate(() => window.scrollTo(0, 400));
      await page.keyboard.press('PageDown');
      await page.waitForFunction(() => window.__qp.scene === 'gimbal');
      assert.equal(await page.evaluate(() => window.scrollY), 0, 'the next scene did not open at its top');
      await page.keyboard.press('PageUp');
      await page.waitForFunction(() => window.__qp.scene === 'slerp');
      assert.equal(await page.evaluate(() => window.__qp.instance.getState().t), 0.85, 'the slerp scene lost its t');
      assert.match(await page.evaluate(() => location.hash), /[?&]t=0\.85(&|$)/, 'the address shows the kept state');
      // Outside lecture-hall mode a focused slider keeps PageDown; in it, the clicker pages.
      const slider = page.locator('input[type="range"]').first();
      await slider.focus();
      await page.keyboard.press('PageDown');
      assert.equal(await page.evaluate(() => window.__qp.scene), 'slerp', 'PageDown on a slider changed the scene outside lecture-hall mode');
      await page.keyboard.press('l');
      await slider.focus();
      await page.keyboard.press('PageDown');
      await page.waitForFunction(() => window.__qp.scene === 'gimbal');
    } finally {
      await context.close();
    }
  });

  test('? opens the list of keys and Escape closes it; M shows the scene list on a slide', async () => {
    const { context, page } = await openPage(suite.browser, `${suite.server.url}#gimbal?v=1&lecture=1`, { viewport: { width: 1280, height: 720 } });
    try {
      assert.equal(await page.locator('.scene-nav').isVisible(), false, 'the scene list shows on the slide');
      await page.locator('.scene-title').focus();
      await page.keyboard.press('?');
      const help = page.locator('#keys-help');
      assert.equal(await help.isVisible(), true);
      assert.match(await help.textContent(), /Space[\s\S]*play/);
      await page.keyboard.press('Escape');
      assert.equal(await help.isVisible(), false);
      await page.keyboard.press('m');
      assert.equal(await page.locator('.scene-nav').isVisible(), true, 'M did not show the scene list');
    } finally {
      await context.close();
    }
  });

  test('a setting that differs from the lecture\u2019s is said in the header, with one click back', async () => {
    const { context, page } = await openPage(suite.browser, `${suite.server.url}#algebra?v=1&order=xyzw&unit=deg`);
    try {
      const notice = page.locator('.page-header [data-settings-notice]');
      assert.match(await notice.textContent(), /order x, y, z, w.*degrees/);
      await notice.getByRole('button').click();
      assert.equal(await notice.isVisible(), false);
      await page.waitForFunction(() => /order=wxyz&unit=rad/.test(location.hash), null, { timeout: 2000 }).catch(() => {});
      assert.match(await page.evaluate(() => location.hash), /order=wxyz&unit=rad/);
    } finally {
      await context.close();
    }
  });

  test('the theme setting overrides the system\u2019s scheme and is a link parameter', async () => {
    const { context, page } = await openPage(suite.browser, `${suite.server.url}#complex?v=1&theme=light`, { colorScheme: 'dark' });
    try {
      const bg = () => page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor);
      assert.equal(await bg(), 'rgb(238, 241, 247)', 'theme=light in a dark system');
      await page.locator('#theme-select').selectOption('dark');
      assert.equal(await bg(), 'rgb(11, 14, 21)');
      await page.waitForFunction(() => /theme=dark/.test(location.hash), null, { timeout: 2000 }).catch(() => {});
      assert.match(await page.evaluate(() => location.hash), /theme=dark/);
    } finally {
      await context.close();
    }
  });
});
