// A scene on the slides of a real reveal.js deck (the npm package, web/node_modules/reveal.js):
// the deck (tests/e2e/fixtures/deck.html) on one origin, dist/ on another, as a course would
// host them. Checked: the playing scene draws no frame while its slide is away (reveal.js
// posts slide:stop) and goes on when it is back (slide:start), with its state and link
// unchanged; PageDown and PageUp in the focused frame page the deck and do not scroll the
// frame, while an arrow key stays with the picture; after reveal.js unloads a lazy frame
// (data-src) and loads it again, its state is its link's; a frame without the deck's origin on
// its allow-list posts nothing (PageDown scrolls the frame); a <quat-playground> element on a
// slide draws nothing while reveal.js hides its slide, and keeps the keys its controls use
// (arrows on the picture, letters in a text box) from reveal.js. One browser, one page.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { launchBrowser, repoDir, webDir } from './server.mjs';
import { startStaticServer } from './static-server.mjs';
import { screenshot } from './harness.mjs';

const DIST = path.join(repoDir, 'dist');
const PREFIX = '/courses/vgp334/playground/';
const REVEAL = path.join(webDir, 'node_modules', 'reveal.js', 'dist');
const FIXTURE = path.join(repoDir, 'tests', 'e2e', 'fixtures', 'deck.html');

let browser;
let site; // dist/ under PREFIX on 127.0.0.1
let deckHost; // the deck and reveal.js, on localhost (another origin)
let page;
const problems = [];

before(async () => {
  assert.ok(fs.existsSync(path.join(DIST, 'embed.html')), `${DIST} is missing: run \`make build\` first`);
  assert.ok(fs.existsSync(path.join(REVEAL, 'reveal.js')), 'reveal.js is missing: run `npm ci` in web/');
  site = await startStaticServer(DIST, { prefix: PREFIX });
  const pages = {};
  deckHost = await startStaticServer(DIST, { host: 'localhost', prefix: '/nothing/', extra: pages });
  const file = (name, type) => ({ type, body: fs.readFileSync(path.join(REVEAL, name)) });
  Object.assign(pages, {
    '/deck.html': { body: fs.readFileSync(FIXTURE, 'utf8').replaceAll('{{site}}', site.url).replaceAll('{{origins}}', encodeURIComponent(deckHost.origin)) },
    '/reveal/reveal.js': file('reveal.js', 'text/javascript'),
    '/reveal/reveal.css': file('reveal.css', 'text/css'),
    '/reveal/theme/black.css': file('theme/black.css', 'text/css'),
  });
  browser = await launchBrowser();
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  // In every frame of the playground: count the canvas fills (the renderer fills the
  // background first in every draw) and, independently, the animation frames the browser runs.
  await context.addInitScript(() => {
    if (!location.pathname.endsWith('/embed.html') && !location.pathname.endsWith('/deck.html')) return;
    window.__fills = 0;
    window.__ticks = 0;
    // What reveal.js posts to the frame (registered before the page's own listener, so a message
    // seen here has been handled by the page too once the test reads it).
    window.__slideMessages = [];
    window.addEventListener('message', (e) => typeof e.data === 'string' && e.data.startsWith('slide:') && window.__slideMessages.push(e.data));
    const fill = CanvasRenderingContext2D.prototype.fillRect;
    CanvasRenderingContext2D.prototype.fillRect = function (...args) {
      window.__fills++;
      return fill.apply(this, args);
    };
    const tick = () => {
      window.__ticks++;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  page = await context.newPage();
  page.setDefaultTimeout(10_000);
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') problems.push(`console.${msg.type()}: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()}: ${res.url()}`);
  });
  await page.goto(`${deckHost.origin}/deck.html`);
  await page.evaluate(() => window.deckReady);
});

after(async () => {
  await browser?.close().catch(() => {});
  await site?.close();
  await deckHost?.close();
});

/** The frame of the iframe `id`, once its scene has started. */
async function sceneFrame(id) {
  const handle = await page.waitForSelector(`#${id}[src]`, { state: 'attached' });
  const frame = await handle.contentFrame();
  assert.ok(frame, `#${id} has no frame`);
  await frame.waitForFunction(() => document.documentElement.dataset.ready === 'true' && window.__qp);
  return frame;
}

const slideIndex = () => page.evaluate(() => Reveal.getIndices().h);
/** Waits (2 s at most) for the deck to show slide `h` (from 0); fails saying where it is. */
async function waitForSlide(h, why) {
  try {
    await page.waitForFunction((h) => Reveal.getIndices().h === h, h, { timeout: 2000 });
  } catch {
    assert.fail(`${why}: the deck should be on slide index ${h}, it is on ${await slideIndex()}`);
  }
}
const goTo = (h) => page.evaluate((h) => Reveal.slide(h), h);
/** Waits until the frame's browser-side animation frames counter has moved by `n`; returns the fills meanwhile. */
async function fillsOver(frame, n) {
  const start = await frame.evaluate(() => ({ fills: window.__fills, ticks: window.__ticks }));
  await frame.waitForFunction((t) => window.__ticks >= t, start.ticks + n);
  return (await frame.evaluate(() => window.__fills)) - start.fills;
}

test('a playing scene draws no frame while reveal.js has left its slide, and goes on (same state, same link) when it is back', async () => {
  await goTo(1);
  const frame = await sceneFrame('playing-frame');
  assert.equal(await frame.evaluate(() => self.origin), 'null', 'the frame is sandboxed with allow-scripts only (origin "null")');
  assert.equal(await frame.evaluate(() => window.__qp.host.state().play), true, 'the link says play=1: the scene plays');
  const drawnPlaying = await fillsOver(frame, 10);
  assert.ok(drawnPlaying >= 5, `while its slide is shown the scene should draw (about one fill per frame), drew ${drawnPlaying} in 10 frames`);
  // 'slide:stop' from any window but the parent (here the frame's own) is ignored.
  await frame.evaluate(() => window.postMessage('slide:stop', '*'));
  const drawnNotParent = await fillsOver(frame, 10);
  assert.ok(drawnNotParent >= 5, `a slide:stop that is not the parent's should change nothing, but the scene drew ${drawnNotParent} fills in 10 frames`);

  const seen = await frame.evaluate(() => window.__slideMessages.length);
  await goTo(2); // reveal.js posts 'slide:stop' to the frame
  await frame.waitForFunction((n) => window.__slideMessages.slice(n).includes('slide:stop'), seen);
  await fillsOver(frame, 2); // a frame requested before the message runs, and draws nothing
  const before = await frame.evaluate(() => ({ state: window.__qp.host.state(), link: window.__qp.host.link() }));
  const drawnAway = await fillsOver(frame, 20);
  const afterAway = await frame.evaluate(() => ({ state: window.__qp.host.state(), link: window.__qp.host.link() }));
  assert.equal(drawnAway, 0, `with its slide away the scene should draw nothing over 20 animation frames, drew ${drawnAway}`);
  assert.equal(afterAway.state.play, true, 'pausing for the deck does not turn Play off');
  assert.equal(afterAway.link, before.link, 'the link does not change while the slide is away (t stands still)');
  assert.equal(await frame.locator('[data-action="play"]').getAttribute('aria-pressed'), 'false', 'the Play button still says playing (Pause shown)');

  const seenAway = await frame.evaluate(() => window.__slideMessages.length);
  await goTo(1); // 'slide:start'
  await frame.waitForFunction((n) => window.__slideMessages.slice(n).includes('slide:start'), seenAway);
  const drawnBack = await fillsOver(frame, 10);
  assert.ok(drawnBack >= 5, `back on its slide the scene should draw again, drew ${drawnBack} in 10 frames`);
  const tBack = await frame.evaluate(() => window.__qp.host.state().t);
  assert.notEqual(tBack, afterAway.state.t, `t should move again after slide:start (it stayed ${tBack})`);
});

test('PageDown, PageUp and the black-screen key in the focused frame reach the deck and do not scroll the frame; an arrow key stays with the picture', async () => {
  await goTo(1);
  const frame = await sceneFrame('playing-frame');
  await frame.locator('.scene-canvas').focus();
  const scrollable = await frame.evaluate(() => document.documentElement.scrollHeight - innerHeight);
  assert.ok(scrollable > 0, `the frame should have content below its fold for this check (it overflows by ${scrollable} px)`);

  await page.keyboard.press('ArrowRight');
  assert.equal(await slideIndex(), 1, 'ArrowRight on the focused picture orbits the camera; the deck stays on slide 2');

  await page.keyboard.press('PageDown');
  await waitForSlide(2, 'PageDown in the focused frame');
  assert.equal(await frame.evaluate(() => scrollY), 0, 'PageDown did not also scroll the frame');

  // The clicker's "black screen" key ('.'): reveal.js's pause, and back.
  await goTo(1);
  await frame.locator('.scene-canvas').focus();
  await page.keyboard.press('.');
  await page.waitForFunction(() => Reveal.isPaused(), null, { timeout: 2000 }).catch(() => {});
  assert.equal(await page.evaluate(() => Reveal.isPaused()), true, "'.' in the focused frame blacks the deck out (reveal.js's togglePause)");
  await page.keyboard.press('.');
  await page.waitForFunction(() => !Reveal.isPaused(), null, { timeout: 2000 }).catch(() => {});
  assert.equal(await page.evaluate(() => Reveal.isPaused()), false, "'.' again brings the deck back");

  // Back on the playing slide, from inside its frame again: PageUp goes to the title.
  await goTo(1);
  await frame.locator('.scene-canvas').focus();
  await page.keyboard.press('PageUp');
  await waitForSlide(0, 'PageUp in the focused frame');
  assert.equal(await frame.evaluate(() => scrollY), 0, 'PageUp did not scroll the frame');
});

test('a frame whose allow-list does not hold the deck\'s origin keeps PageDown: it scrolls itself, the deck stays', async () => {
  await goTo(3);
  const frame = await sceneFrame('unlisted-frame');
  await frame.locator('.scene-canvas').focus();
  await page.keyboard.press('PageDown');
  await frame.waitForFunction(() => scrollY > 0, null, { timeout: 2000 }).catch(() => {});
  const scrolled = await frame.evaluate(() => scrollY);
  assert.ok(scrolled > 0, `PageDown should scroll the frame itself (as in any page), scrollY is ${scrolled}`);
  assert.equal(await slideIndex(), 3, 'the deck stays on the slide: nothing was posted to it');
});

test('a <quat-playground> element on a slide draws nothing while its slide is hidden and goes on when shown; its controls keep their keys, PageDown reaches the deck', async () => {
  // The deck page counts the element's fills (reveal.js itself draws on no canvas).
  await goTo(1);
  await page.waitForFunction(() => document.getElementById('qp').dataset.ready === 'true');
  const element = () => page.evaluate(() => ({ state: document.getElementById('qp').state, link: document.getElementById('qp').link }));
  const hidden = await fillsOver(page, 20);
  assert.equal(hidden, 0, `on a slide not yet shown (hidden) the element should draw nothing, drew ${hidden} in 20 frames`);
  await goTo(4);
  const shown = await fillsOver(page, 10);
  assert.ok(shown >= 5, `on the current slide the element should draw, drew ${shown} in 10 frames`);
  await goTo(5);
  await fillsOver(page, 2);
  const before = await element();
  const away = await fillsOver(page, 20);
  const afterAway = await element();
  assert.equal(away, 0, `with its slide left the element should draw nothing, drew ${away} in 20 frames`);
  assert.equal(afterAway.state.play, true, 'holding does not turn Play off');
  assert.equal(afterAway.link, before.link, 'the link does not change while the slide is hidden');
  await goTo(4);
  const back = await fillsOver(page, 10);
  assert.ok(back >= 5, `back on its slide the element should draw again, drew ${back} in 10 frames`);
  await screenshot(page, 'deck-element-1280x720');
  // Keys used inside the element stay there: an arrow on its picture orbits, a letter typed in
  // one of its text boxes is text (reveal.js would page on 'n' and go fullscreen on 'f').
  await page.locator('#qp .scene-canvas').focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await slideIndex(), 4, 'ArrowRight on the element\'s focused picture stays with the picture; the deck stays');
  const box = page.locator('#qp input[type="text"], #qp input:not([type])').first();
  await box.focus();
  await page.keyboard.press('n');
  assert.equal(await slideIndex(), 4, "'n' typed in a text box of the element is text; the deck stays");
  await page.keyboard.press('Backspace');
  // PageDown from the element's picture goes on to the deck (reveal.js's own keys).
  await page.locator('#qp .scene-canvas').focus();
  await page.keyboard.press('PageDown');
  await waitForSlide(5, 'PageDown on the element\'s picture');
});

test('after reveal.js unloads a lazy frame and loads it again, its state is its link', async () => {
  await goTo(2);
  let frame = await sceneFrame('lazy-frame');
  const link = await frame.evaluate(() => window.__qp.host.link());
  // The link's values (from data-src in the fixture), not the code's: t = 0.3, the cube follows nlerp.
  const first = await frame.evaluate(() => window.__qp.host.state());
  assert.equal(first.t, 0.3);
  assert.equal(first.follow, 'nlerp');
  // The audience changes the scene: t to 0.8, the cube follows slerp.
  await frame.evaluate(() => window.__qp.host.update([['t', '0.8'], ['follow', 'slerp']]));
  assert.equal(await frame.evaluate(() => window.__qp.host.state().t), 0.8);

  await goTo(5);
  await page.waitForFunction(() => !document.getElementById('lazy-frame').hasAttribute('src'));
  await screenshot(page, 'deck-away');
  await goTo(2);
  frame = await sceneFrame('lazy-frame');
  const again = await frame.evaluate(() => ({ state: window.__qp.host.state(), link: window.__qp.host.link() }));
  assert.equal(again.state.t, 0.3, 'reloaded, t is the link\'s 0.3 again');
  assert.equal(again.state.follow, 'nlerp', 'reloaded, the cube follows nlerp again');
  assert.equal(again.link, link, 'reloaded, the frame\'s link is byte-identical to the first load\'s');
  await screenshot(page, 'deck-scene-1280x720');
  assert.deepEqual(problems, [], `no console errors or warnings:\n  ${problems.join('\n  ')}`);
});
