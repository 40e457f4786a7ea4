// End-to-end test of the minimal page (web/index.html) in headless Chromium.
//
//   node --test tests/e2e/        (from the repository root; Node 20+)
//
// Starts Vite's dev server on a free port, loads the page with playwright-core and
// /usr/bin/chromium, and checks: no console errors, warnings, page errors or CSP violations;
// the canvas shows the red, green and blue body axes and the yellow rotation axis; the picture
// turns, and stops when paused; the canvas backing store is CSS size x devicePixelRatio (also at
// 2x); a zero or missing axis is reported in the status line while the cube keeps turning.
// Then builds the page (vite build, into a temporary folder) and checks the built page too.
// Screenshots for a human: /tmp/qp-page.png, /tmp/qp-page-2x.png.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { buildDist, checkPackage, launchBrowser, startDevServer, startPreview } from './server.mjs';

const VIEWPORT = { width: 1280, height: 720 };
const SCREENSHOT_1X = '/tmp/qp-page.png';
const SCREENSHOT_2X = '/tmp/qp-page-2x.png';

/** The colours the Rust renderer uses (crate/scene.rs), and how close a pixel must be. */
const COLORS = {
  red: [230, 57, 70],
  green: [42, 157, 80],
  blue: [40, 110, 230],
  yellow: [245, 190, 40],
};
const COLOR_TOLERANCE = 40; // Euclidean distance in RGB
const MIN_COLOR_PIXELS = 15; // per colour, in CSS-pixel units (scaled by dpr^2)
const BACKGROUND = [18, 22, 33];

let browser;
let server;

before(async () => {
  checkPackage();
  server = await startDevServer();
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close().catch(() => {});
  await server?.close().catch(() => {});
});

/**
 * A new context and page that records every console error or warning, page error, failed
 * request, HTTP error and CSP violation in `problems`.
 */
async function openPage(url, contextOptions = {}) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, ...contextOptions });
  const page = await context.newPage();
  page.setDefaultTimeout(10_000);
  const problems = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') {
      const where = msg.location()?.url ? ` (${msg.location().url}:${msg.location().lineNumber})` : '';
      problems.push(`console.${msg.type()}: ${msg.text()}${where}`);
    }
  });
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.stack ?? err.message}`));
  page.on('requestfailed', (req) => problems.push(`request failed: ${req.url()} ${req.failure()?.errorText}`));
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()}: ${res.url()}`);
  });
  // Runs before the page's own scripts and is not subject to its CSP.
  await page.addInitScript(() => {
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => {
      window.__cspViolations.push(`${e.violatedDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile}:${e.lineNumber}`);
    });
  });
  await page.goto(url, { waitUntil: 'load' });
  try {
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, { timeout: 10_000 });
  } catch (err) {
    const status = await page.locator('#message').textContent().catch(() => '?');
    throw new Error(
      `the page did not start within 10 s (status line: ${JSON.stringify(status)}); problems:\n  ${problems.join('\n  ') || '(none)'}\n${err.message}`,
    );
  }
  return { context, page, problems };
}

async function assertNoProblems(page, problems, when) {
  const csp = await page.evaluate(() => window.__cspViolations ?? []);
  const all = [...problems, ...csp.map((v) => `CSP violation: ${v}`)];
  assert.deepEqual(all, [], `${when}: expected no console errors/warnings, page errors or CSP violations, got:\n  ${all.join('\n  ')}`);
}

/** Everything the tests want to know about the canvas, computed in the page. */
async function canvasInfo(page) {
  return page.evaluate(
    ({ colors, tolerance, background }) => {
      const canvas = document.getElementById('scene');
      const rect = canvas.getBoundingClientRect();
      const { width, height } = canvas;
      const data = canvas.getContext('2d').getImageData(0, 0, width, height).data;
      const counts = Object.fromEntries(Object.keys(colors).map((k) => [k, 0]));
      const entries = Object.entries(colors);
      const t2 = tolerance * tolerance;
      let drawn = 0;
      let sumX = 0;
      let sumY = 0;
      let minX = width;
      let minY = height;
      let maxX = -1;
      let maxY = -1;
      let hash = 2166136261;
      for (let i = 0, p = 0; i < data.length; i += 4, p++) {
        const r = data[i];
        const g = data[i + 1];
        const b = data[i + 2];
        hash = Math.imul(hash ^ (r | (g << 8) | (b << 16)), 16777619) >>> 0;
        for (const [name, [cr, cg, cb]] of entries) {
          const d = (r - cr) ** 2 + (g - cg) ** 2 + (b - cb) ** 2;
          if (d <= t2) counts[name]++;
        }
        const dbg = Math.abs(r - background[0]) + Math.abs(g - background[1]) + Math.abs(b - background[2]);
        if (dbg > 24) {
          const x = p % width;
          const y = (p - x) / width;
          drawn++;
          sumX += x;
          sumY += y;
          if (x < minX) minX = x;
          if (x > maxX) maxX = x;
          if (y < minY) minY = y;
          if (y > maxY) maxY = y;
        }
      }
      return {
        width,
        height,
        cssWidth: rect.width,
        cssHeight: rect.height,
        dpr: window.devicePixelRatio,
        counts,
        drawn,
        centroid: drawn ? [sumX / drawn / width, sumY / drawn / height] : null,
        bbox: drawn ? [minX, minY, maxX, maxY] : null,
        hash,
        pixels: Array.from(data), // for diffs between two moments
      };
    },
    { colors: COLORS, tolerance: COLOR_TOLERANCE, background: BACKGROUND },
  );
}

/** Fraction of pixels that differ between two `canvasInfo` results of the same size. */
function changedFraction(a, b) {
  assert.equal(a.pixels.length, b.pixels.length, `canvas size changed between samples: ${a.width}x${a.height} -> ${b.width}x${b.height}`);
  let changed = 0;
  for (let i = 0; i < a.pixels.length; i += 4) {
    if (
      Math.abs(a.pixels[i] - b.pixels[i]) + Math.abs(a.pixels[i + 1] - b.pixels[i + 1]) + Math.abs(a.pixels[i + 2] - b.pixels[i + 2]) >
      6
    ) {
      changed++;
    }
  }
  return changed / (a.pixels.length / 4);
}

function summary(info) {
  return `backing ${info.width}x${info.height}, CSS ${info.cssWidth}x${info.cssHeight}, dpr ${info.dpr}, colour pixels ${JSON.stringify(info.counts)}, drawn ${info.drawn}, centroid ${info.centroid?.map((v) => v.toFixed(3))}, bbox ${info.bbox}`;
}

function assertSharp(info, dpr) {
  assert.equal(info.dpr, dpr, `devicePixelRatio is ${info.dpr}, expected ${dpr}`);
  for (const [backing, css, name] of [
    [info.width, info.cssWidth, 'width'],
    [info.height, info.cssHeight, 'height'],
  ]) {
    assert.ok(
      Math.abs(backing - css * dpr) <= 1,
      `canvas ${name}: backing store ${backing} px, but CSS size ${css} x dpr ${dpr} = ${css * dpr} (${summary(info)})`,
    );
  }
  assert.ok(info.cssWidth >= 300 && info.cssHeight >= 250, `the canvas is too small to read: ${summary(info)}`);
}

function assertAxesDrawn(info, label) {
  const min = MIN_COLOR_PIXELS * info.dpr * info.dpr;
  for (const name of Object.keys(COLORS)) {
    assert.ok(info.counts[name] >= min, `${label}: only ${info.counts[name]} ${name} pixels (need ${min}); ${summary(info)}`);
  }
  // The renderer scales by devicePixelRatio, so the picture is centred on the whole backing
  // store (drawing at 1x into a 2x canvas would crowd it into the top-left quarter).
  assert.ok(info.centroid, `${label}: the canvas is blank (${summary(info)})`);
  const [cx, cy] = info.centroid;
  assert.ok(Math.abs(cx - 0.5) < 0.15 && Math.abs(cy - 0.5) < 0.15, `${label}: picture not centred, centroid (${cx}, ${cy}); ${summary(info)}`);
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const text = (page, selector) => page.locator(selector).textContent();
/** Moves a range input as a user would: new value, then an input event. */
const setRange = (page, selector, value) =>
  page.locator(selector).evaluate((input, v) => {
    input.value = v;
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.dispatchEvent(new Event('change', { bubbles: true }));
  }, value);

describe('dev server (vite)', () => {
  test('loads without errors, draws the axes, turns, pauses, keeps the canvas sharp (1x)', async () => {
    const { context, page, problems } = await openPage(server.url);
    try {
      assert.equal(await page.title(), 'Quaternion Playground');
      assert.equal((await text(page, 'h1')).trim(), 'Quaternion Playground');
      assert.match(await text(page, '.subtitle'), /VGP334 Quaternions/);
      assert.equal(await text(page, '#play'), 'Pause', 'starts playing (no reduced motion)');

      await sleep(300);
      const a = await canvasInfo(page);
      assertSharp(a, 1);
      assertAxesDrawn(a, 'playing, 1x');

      await sleep(300);
      const b = await canvasInfo(page);
      const turned = changedFraction(a, b);
      assert.ok(turned > 0.002, `the picture should change while playing: ${(turned * 100).toFixed(3)}% of pixels changed in ~300 ms`);

      // The readout: a few times a second, q with 4 decimals, the angle in rad and degrees.
      const angle1 = await text(page, '#out-angle');
      await sleep(400);
      const angle2 = await text(page, '#out-angle');
      assert.match(angle1, /^\d+\.\d{4} rad \(\d+\.\d{2}°\)$/, `angle readout ${JSON.stringify(angle1)}`);
      assert.notEqual(angle1, angle2, `the angle readout should move: ${angle1} then ${angle2}`);
      const q = await text(page, '#out-quaternion');
      assert.match(q, /^\((-?\d\.\d{4}, ){3}-?\d\.\d{4}\)$/, `quaternion readout ${JSON.stringify(q)}`);
      const [w, x, y, z] = q.slice(1, -1).split(', ').map(Number);
      const norm = Math.hypot(w, x, y, z);
      assert.ok(Math.abs(norm - 1) < 1e-3, `q should be a unit quaternion: |${q}| = ${norm}`);
      assert.ok(Math.abs(x - y) < 2e-4 && Math.abs(z) < 1e-4, `axis (1, 1, 0): q = ${q} should have x = y, z = 0`);
      assert.match(await text(page, '#out-axis-angle'), /^axis \(-?\d\.\d{4}, -?\d\.\d{4}, -?\d\.\d{4}\), angle \d\.\d{4} rad \(\d+\.\d{2}°\)$/);
      assert.equal(await page.getAttribute('#readout', 'aria-live'), 'polite');

      // Pause: nothing changes any more.
      await page.click('#play');
      assert.equal(await text(page, '#play'), 'Play');
      await sleep(100);
      const p1 = await canvasInfo(page);
      const angleP1 = await text(page, '#out-angle');
      await sleep(350);
      const p2 = await canvasInfo(page);
      const angleP2 = await text(page, '#out-angle');
      const still = changedFraction(p1, p2);
      assert.equal(still, 0, `paused, yet ${(still * 100).toFixed(3)}% of pixels changed`);
      assert.equal(angleP1, angleP2, 'paused, yet the angle readout moved');
      assertAxesDrawn(p2, 'paused, 1x');

      // Orbit while paused: drag, and arrow keys on the focused canvas.
      const box = await page.locator('#scene').boundingBox();
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 5 });
      await page.mouse.up();
      const dragged = await canvasInfo(page);
      const dragChange = changedFraction(p2, dragged);
      assert.ok(dragChange > 0.002, `dragging should orbit the camera: ${(dragChange * 100).toFixed(3)}% changed`);
      await page.focus('#scene');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowUp');
      const keyed = await canvasInfo(page);
      const keyChange = changedFraction(dragged, keyed);
      assert.ok(keyChange > 0.002, `arrow keys should orbit the camera: ${(keyChange * 100).toFixed(3)}% changed`);
      const scrollY = await page.evaluate(() => window.scrollY);
      assert.equal(scrollY, 0, 'arrow keys on the canvas must not scroll the page');

      // Reset: angle 0, q = 1.
      await page.click('#reset');
      assert.equal(await text(page, '#out-angle'), '0.0000 rad (0.00°)');
      assert.equal(await text(page, '#out-quaternion'), '(1.0000, 0.0000, 0.0000, 0.0000)');

      // Speed slider shows its value.
      await setRange(page, '#speed', '-2.5');
      assert.equal(await text(page, '#speed-value'), '-2.5 rad/s');

      // Play again, let it turn, and keep a picture for a human.
      await page.click('#play');
      await setRange(page, '#speed', '0.8');
      await sleep(700);
      await page.locator('#play').blur();
      await page.screenshot({ path: SCREENSHOT_1X });

      // The canvas follows its box: a smaller window gives a smaller, still sharp, canvas.
      await page.setViewportSize({ width: 900, height: 640 });
      await sleep(200);
      const resized = await canvasInfo(page);
      assertSharp(resized, 1);
      assert.ok(resized.cssWidth < a.cssWidth, `the canvas should shrink with the window: ${a.cssWidth} -> ${resized.cssWidth}`);
      assertAxesDrawn(resized, 'after resize');

      await assertNoProblems(page, problems, 'dev, 1x');
    } finally {
      await context.close();
    }
  });

  test('is sharp at devicePixelRatio 2', async () => {
    const { context, page, problems } = await openPage(server.url, { deviceScaleFactor: 2 });
    try {
      await sleep(300);
      const a = await canvasInfo(page);
      assertSharp(a, 2);
      assertAxesDrawn(a, 'playing, 2x');
      await sleep(300);
      const b = await canvasInfo(page);
      const turned = changedFraction(a, b);
      assert.ok(turned > 0.002, `2x: the picture should change while playing: ${(turned * 100).toFixed(3)}% changed`);

      // What the screen shows is the backing store pixel for pixel (no scaling blur): compare a
      // screenshot of the paused canvas with its own pixels.
      await page.click('#play');
      await sleep(100);
      const still = await canvasInfo(page);
      const shot = await page.locator('#scene').screenshot({ scale: 'device' });
      const diff = await page.evaluate(async (base64) => {
        const img = new Image();
        img.src = `data:image/png;base64,${base64}`;
        await img.decode();
        const canvas = document.getElementById('scene');
        const copy = document.createElement('canvas');
        copy.width = img.naturalWidth;
        copy.height = img.naturalHeight;
        const cctx = copy.getContext('2d');
        cctx.drawImage(img, 0, 0);
        const w = Math.min(copy.width, canvas.width);
        const h = Math.min(copy.height, canvas.height);
        const shown = cctx.getImageData(0, 0, w, h).data;
        const own = canvas.getContext('2d').getImageData(0, 0, w, h).data;
        let sum = 0;
        for (let i = 0; i < shown.length; i += 4) {
          sum += Math.abs(shown[i] - own[i]) + Math.abs(shown[i + 1] - own[i + 1]) + Math.abs(shown[i + 2] - own[i + 2]);
        }
        return { shot: [img.naturalWidth, img.naturalHeight], mean: sum / (w * h * 3) };
      }, shot.toString('base64'));
      assert.ok(
        Math.abs(diff.shot[0] - still.width) <= 1 && Math.abs(diff.shot[1] - still.height) <= 1,
        `screenshot of the canvas is ${diff.shot}, backing store ${still.width}x${still.height}`,
      );
      assert.ok(diff.mean < 2, `the canvas on screen differs from its backing store by ${diff.mean.toFixed(2)} per channel on average (blurry?)`);

      await page.click('#play');
      await sleep(500);
      await page.locator('#play').blur();
      await page.screenshot({ path: SCREENSHOT_2X });
      await assertNoProblems(page, problems, 'dev, 2x');
    } finally {
      await context.close();
    }
  });

  test('a zero or non-number axis is reported, and the cube keeps turning', async () => {
    const { context, page, problems } = await openPage(server.url);
    try {
      assert.equal(await text(page, '#message'), '', 'no message at start');
      for (const id of ['#axis-x', '#axis-y', '#axis-z']) {
        await page.fill(id, '0');
        await page.dispatchEvent(id, 'change');
      }
      const message = await text(page, '#message');
      assert.match(message, /axis/i, `status line after axis 0,0,0: ${JSON.stringify(message)}`);
      assert.equal(await page.getAttribute('#message', 'role'), 'status');
      for (const id of ['#axis-x', '#axis-y', '#axis-z']) {
        assert.equal(await page.getAttribute(id, 'aria-invalid'), 'true', `${id} should be aria-invalid after 0,0,0`);
      }
      // The message is text, not markup.
      assert.equal(await page.locator('#message *').count(), 0, 'the status line should hold plain text only');

      const a = await canvasInfo(page);
      await sleep(300);
      const b = await canvasInfo(page);
      const turned = changedFraction(a, b);
      assert.ok(turned > 0.002, `after the bad axis the cube should keep turning: ${(turned * 100).toFixed(3)}% changed`);
      assertAxesDrawn(b, 'after the bad axis');
      // Still the last good axis (1, 1, 0): x = y, z = 0 in q.
      await sleep(300);
      const q = await text(page, '#out-quaternion');
      const [, x, y, z] = q.slice(1, -1).split(', ').map(Number);
      assert.ok(Math.abs(x - y) < 2e-4 && Math.abs(z) < 1e-4, `the old axis (1, 1, 0) should stay, but q = ${q}`);

      // An empty field (not a number): the message names the axis; only that field is invalid.
      await page.fill('#axis-x', '1');
      await page.fill('#axis-y', '');
      await page.dispatchEvent('#axis-y', 'change');
      const nanMessage = await text(page, '#message');
      assert.match(nanMessage, /axis/i, `status line after an empty y: ${JSON.stringify(nanMessage)}`);
      assert.equal(await page.getAttribute('#axis-y', 'aria-invalid'), 'true');
      assert.equal(await page.getAttribute('#axis-x', 'aria-invalid'), null);

      // A good axis clears the message and the marks, and is used.
      await page.fill('#axis-y', '0');
      await page.fill('#axis-x', '0');
      await page.fill('#axis-z', '2');
      await page.dispatchEvent('#axis-z', 'change');
      assert.equal(await text(page, '#message'), '', 'a good axis should clear the message');
      for (const id of ['#axis-x', '#axis-y', '#axis-z']) {
        assert.equal(await page.getAttribute(id, 'aria-invalid'), null, `${id} should no longer be aria-invalid`);
      }
      await sleep(400);
      const axisAngle = await text(page, '#out-axis-angle');
      assert.match(axisAngle, /^axis \(0\.0000, 0\.0000, -?1\.0000\)/, `after axis (0, 0, 2): ${axisAngle}`);

      await assertNoProblems(page, problems, 'dev, bad axis');
    } finally {
      await context.close();
    }
  });

  test('prefers-reduced-motion starts paused', async () => {
    const { context, page, problems } = await openPage(server.url, { reducedMotion: 'reduce' });
    try {
      assert.equal(await text(page, '#play'), 'Play');
      const a = await canvasInfo(page);
      assertAxesDrawn(a, 'reduced motion');
      await sleep(300);
      const b = await canvasInfo(page);
      assert.equal(changedFraction(a, b), 0, 'reduced motion: the picture should not move until Play');
      assert.equal(await text(page, '#out-angle'), '0.0000 rad (0.00°)');
      await assertNoProblems(page, problems, 'dev, reduced motion');
    } finally {
      await context.close();
    }
  });
});

describe('built page (vite build + vite preview)', () => {
  let outDir;
  let preview;

  before(async () => {
    outDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qp-dist-'));
    await buildDist(outDir);
    preview = await startPreview(outDir);
  });

  after(async () => {
    await preview?.close().catch(() => {});
    if (outDir) fs.rmSync(outDir, { recursive: true, force: true });
  });

  test('the build contains the .wasm and runs under the CSP without errors', async () => {
    const files = fs.readdirSync(path.join(outDir, 'assets'));
    assert.ok(files.some((f) => f.endsWith('.wasm')), `no .wasm in the build: ${files}`);
    const html = fs.readFileSync(path.join(outDir, 'index.html'), 'utf8');
    assert.match(html, /Content-Security-Policy/, 'the built index.html keeps the CSP meta tag');
    assert.doesNotMatch(html, /<script(?![^>]*\bsrc=)[^>]*>/, 'no inline scripts in the built index.html');
    assert.doesNotMatch(html, /<style/, 'no inline styles in the built index.html');

    const { context, page, problems } = await openPage(preview.url);
    try {
      await sleep(300);
      const a = await canvasInfo(page);
      assertSharp(a, 1);
      assertAxesDrawn(a, 'built page');
      await sleep(300);
      const b = await canvasInfo(page);
      const turned = changedFraction(a, b);
      assert.ok(turned > 0.002, `built page: the picture should change: ${(turned * 100).toFixed(3)}% changed`);
      await assertNoProblems(page, problems, 'built page');
    } finally {
      await context.close();
    }
  });
});
