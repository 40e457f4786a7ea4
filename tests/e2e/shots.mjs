// Screenshots of scenes at the sizes users have (not a test; `node tests/e2e/shots.mjs slerp algebra`):
// normal 1280x720, lecture-hall 1920x1080 and 1280x720, phone 390x844, a 400 px embed. Writes
// test-results/screenshots/size-<scene>-<size>.png.
import path from 'node:path';
import fs from 'node:fs';
import { startSuite, SCREENSHOT_DIR } from './harness.mjs';

const SIZES = [
  ['normal-1280', { width: 1280, height: 720 }, ''],
  ['lecture-1920', { width: 1920, height: 1080 }, '&lecture=1'],
  ['lecture-1280', { width: 1280, height: 720 }, '&lecture=1'],
  ['phone-390', { width: 390, height: 844 }, ''],
];
const scenes = process.argv.slice(2);
const suite = await startSuite();
fs.mkdirSync(SCREENSHOT_DIR, { recursive: true });
try {
  for (const id of scenes) {
    for (const [name, viewport, extra] of SIZES) {
      const context = await suite.browser.newContext({ viewport, reducedMotion: 'reduce' });
      const page = await context.newPage();
      await page.goto(`${suite.server.url}#${id}?v=1${extra}`);
      await page.waitForSelector('.scene-canvas');
      await page.waitForTimeout(600);
      await page.screenshot({ path: path.join(SCREENSHOT_DIR, `size-${id}-${name}.png`) });
      await context.close();
    }
    const context = await suite.browser.newContext({ viewport: { width: 400, height: 700 }, reducedMotion: 'reduce' });
    const page = await context.newPage();
    await page.goto(`${suite.server.url.replace(/index\.html$/, '')}embed.html?scene=${id}`);
    await page.waitForSelector('.scene-canvas');
    await page.waitForTimeout(600);
    await page.screenshot({ path: path.join(SCREENSHOT_DIR, `size-${id}-embed-400.png`) });
    await context.close();
  }
} finally {
  await suite.stop();
}
process.exit(0);
