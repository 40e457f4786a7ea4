// The layout suite in Firefox (Debian's firefox-esr over WebDriver BiDi, tests/e2e/firefox.mjs),
// on dist/ as a static host serves it: the same measurements (layout-probe.mjs) and claims as
// layout.test.mjs in Chromium, for every scene, in lecture-hall mode at 1280×720 and 1920×1080,
// in normal mode at 1280×720 and at a phone's 390×844; and Space plays and pauses. Screenshots
// go to test-results/layout/firefox-*.png. Skipped, with the reason, only without Firefox.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { repoDir, webDir } from './server.mjs';
import { startStaticServer } from './static-server.mjs';
import { firefoxUnavailable, launchFirefox, openFirefoxPage } from './firefox.mjs';
import { measureScene, assertNoOverlapOrSideScroll, slideMisses, assertStackedHeader, assertPictureOnFirstScreen } from './layout-probe.mjs';

const DIST = path.join(repoDir, 'dist');
const LAYOUT_DIR = path.join(repoDir, 'test-results', 'layout');
const { SCENES } = await import(pathToFileURL(path.join(webDir, 'scenes', 'index.js')).href);
const unavailable = firefoxUnavailable();

let browser;
let site;

before(async () => {
  if (unavailable) return;
  assert.ok(fs.existsSync(path.join(DIST, 'index.html')), `${DIST} is missing: run \`make build\` first`);
  fs.mkdirSync(LAYOUT_DIR, { recursive: true });
  site = await startStaticServer(DIST, { prefix: '/courses/vgp334/playground/' });
  browser = await launchFirefox();
});

after(async () => {
  await browser?.close().catch(() => {});
  await site?.close();
});

/** Shows scene `id` in the open page, paused, at the top, once its formulas are set. */
async function show(page, id, extra = '') {
  await page.evaluate((hash) => {
    location.hash = hash;
  }, `${id}?v=1${extra}`);
  await page.waitForFunction((id) => window.__qp?.scene === id && document.querySelector('.scene-canvas'), {}, id);
  await page.evaluate(async () => {
    const i = window.__qp.instance;
    if (i?.hasPlay && i.getState().play) i.togglePlay();
    window.scrollTo(0, 0);
    await document.fonts.ready;
    await new Promise((resolve) => setTimeout(resolve, 300));
  });
}

const SIZES = [
  ['lecture', '1280x720', { width: 1280, height: 720 }, '&lecture=1'],
  ['lecture', '1920x1080', { width: 1920, height: 1080 }, '&lecture=1'],
  ['normal', '1280x720', { width: 1280, height: 720 }, '&lecture=0'],
  ['phone', '390x844', { width: 390, height: 844 }, '&lecture=0'],
];

describe('the layout in Firefox', { skip: unavailable ?? false }, () => {
  for (const [mode, size, viewport, extra] of SIZES) {
    test(`${mode} at ${size} in Firefox: ${mode === 'lecture' ? 'picture and formulas on the first screen, side by side' : mode === 'phone' ? 'the header stacks, the picture on the first screen' : 'every scene'}, with no overlap or sideways scroll`, async () => {
      const { page, problems, close } = await openFirefoxPage(browser, `${site.url}#complex?v=1${extra}`, { viewport });
      try {
        const misses = [];
        for (const { id } of SCENES) {
          await show(page, id, extra);
          const m = await page.evaluate(measureScene);
          const where = `${id}, ${mode} at ${size} in Firefox`;
          if (mode !== 'normal') await page.screenshot({ path: path.join(LAYOUT_DIR, `firefox-${id}-${mode}-${size}.png`) });
          assertNoOverlapOrSideScroll(m, where);
          if (mode === 'lecture') misses.push(...slideMisses(m, where));
          if (mode === 'phone') {
            assertPictureOnFirstScreen(m, where);
            assertStackedHeader(m, where);
          }
        }
        assert.deepEqual(misses, []);
        assert.deepEqual(problems, [], 'console errors in Firefox');
      } finally {
        await close();
      }
    });
  }

  test('Space plays and pauses in Firefox', async () => {
    const { page, close } = await openFirefoxPage(browser, `${site.url}#slerp?v=1&play=0`);
    try {
      const playing = () => page.evaluate(() => window.__qp.instance.getState().play);
      assert.equal(await playing(), false);
      await page.focus('.scene-title');
      await page.keyboard.press(' ');
      assert.equal(await playing(), true, 'Space did not start Play');
      await page.keyboard.press(' ');
      assert.equal(await playing(), false, 'Space did not pause');
    } finally {
      await close();
    }
  });
});
