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
const SCREENSHOT_LIGHT = '/tmp/qp-page-light.png';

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
  const logs = [];
  page.on('console', (msg) => {
    logs.push(`${msg.type()}: ${msg.text()}`);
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
  return { context, page, problems, logs };
}

async function assertNoProblems(page, problems, when) {
  const csp = await page.evaluate(() => window.__cspViolations ?? []);
  const all = [...problems, ...csp.map((v) => `CSP violation: ${v}`)];
  assert.deepEqual(all, [], `${when}: expected no console errors/warnings, page errors or CSP violations, got:\n  ${all.join('\n  ')}`);
}

/**
 * Everything the tests want to know about the canvas, computed in the page. The pixels are kept
 * in the page (window.__qpSnapshots) for `changedFraction`, and read from a copy of the canvas so
 * the page's own context is never read back (Chromium warns about repeated getImageData).
 */
let snapshotCounter = 0;
async function canvasInfo(page) {
  const key = `s${++snapshotCounter}`;
  return page.evaluate(
    ({ colors, tolerance, background, key }) => {
      const canvas = document.getElementById('scene');
      const rect = canvas.getBoundingClientRect();
      const { width, height } = canvas;
      const copy = document.createElement('canvas');
      copy.width = width;
      copy.height = height;
      const copyCtx = copy.getContext('2d', { willReadFrequently: true });
      copyCtx.drawImage(canvas, 0, 0);
      const data = copyCtx.getImageData(0, 0, width, height).data;
      window.__qpSnapshots ??= new Map();
      window.__qpSnapshots.set(key, data);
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
      for (let i = 0, p = 0; i < data.length; i += 4, p++) {
        const r = data[i];
        const g = data[i + 1];
        const b = data[i + 2];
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
        key,
      };
    },
    { colors: COLORS, tolerance: COLOR_TOLERANCE, background: BACKGROUND, key },
  );
}

/** Fraction of pixels that differ between two `canvasInfo` snapshots (computed in the page). */
async function changedFraction(page, a, b) {
  assert.ok(
    a.width === b.width && a.height === b.height,
    `canvas size changed between samples: ${a.width}x${a.height} -> ${b.width}x${b.height}`,
  );
  return page.evaluate(
    ([ka, kb]) => {
      const pa = window.__qpSnapshots.get(ka);
      const pb = window.__qpSnapshots.get(kb);
      let changed = 0;
      for (let i = 0; i < pa.length; i += 4) {
        if (Math.abs(pa[i] - pb[i]) + Math.abs(pa[i + 1] - pb[i + 1]) + Math.abs(pa[i + 2] - pb[i + 2]) > 6) changed++;
      }
      return changed / (pa.length / 4);
    },
    [a.key, b.key],
  );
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

/**
 * The picture is there: with `all`, every axis colour (use it at a known pose, angle 0 and the
 * default camera, where no body axis hides behind the cube); otherwise the yellow rotation
 * axis, which is always partly in front (a body axis can point away, behind the faces).
 */
function assertAxesDrawn(info, label, { all = false } = {}) {
  const min = MIN_COLOR_PIXELS * info.dpr * info.dpr;
  for (const name of all ? Object.keys(COLORS) : ['yellow']) {
    assert.ok(info.counts[name] >= min, `${label}: only ${info.counts[name]} ${name} pixels (need ${min}); ${summary(info)}`);
  }
  // The renderer scales by devicePixelRatio, so the picture is centred on the whole backing
  // store (drawing at 1x into a 2x canvas would crowd it into the top-left quarter).
  assert.ok(info.centroid, `${label}: the canvas is blank (${summary(info)})`);
  const [cx, cy] = info.centroid;
  assert.ok(Math.abs(cx - 0.5) < 0.15 && Math.abs(cy - 0.5) < 0.15, `${label}: picture not centred, centroid (${cx}, ${cy}); ${summary(info)}`);
}

/** Pauses (if playing) and turns back to angle 0: a pose where all axes show. */
async function pauseAtZero(page) {
  if ((await page.locator('#play').textContent()) === 'Pause') await page.click('#play');
  await page.click('#reset');
  assert.equal(await page.locator('#out-angle').textContent(), '0.0000 rad (0.00°)', 'Reset should give angle 0');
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
    const { context, page, problems, logs } = await openPage(server.url, { colorScheme: 'dark' });
    try {
      // Vite's dev client got its HMR WebSocket through the page's CSP.
      for (let i = 0; i < 30 && !logs.some((l) => l.includes('[vite] connected')); i++) await sleep(100);
      const connected = logs.some((l) => l.includes('[vite] connected'));
      assert.ok(connected, `Vite's dev client did not report "[vite] connected" (CSP connect-src?); console:\n  ${logs.join('\n  ')}`);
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
      const turned = await changedFraction(page, a, b);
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
      const still = await changedFraction(page, p1, p2);
      assert.equal(still, 0, `paused, yet ${(still * 100).toFixed(3)}% of pixels changed`);
      assert.equal(angleP1, angleP2, 'paused, yet the angle readout moved');
      assertAxesDrawn(p2, 'paused, 1x');

      // Reset: angle 0, q = 1, and there all four axis colours show.
      await page.click('#reset');
      assert.equal(await text(page, '#out-angle'), '0.0000 rad (0.00°)');
      assert.equal(await text(page, '#out-quaternion'), '(1.0000, 0.0000, 0.0000, 0.0000)');
      assert.equal(await text(page, '#out-axis-angle'), 'axis (1.0000, 0.0000, 0.0000), angle 0.0000 rad (0.00°)');
      const zero = await canvasInfo(page);
      assertAxesDrawn(zero, 'paused at angle 0, 1x', { all: true });
      const resetChange = await changedFraction(page, p2, zero);
      assert.ok(resetChange > 0.002, `Reset while paused should redraw: ${(resetChange * 100).toFixed(3)}% changed`);

      // Orbit while paused: drag, and arrow keys on the focused canvas.
      const box = await page.locator('#scene').boundingBox();
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 5 });
      await page.mouse.up();
      const dragged = await canvasInfo(page);
      const dragChange = await changedFraction(page, zero, dragged);
      assert.ok(dragChange > 0.002, `dragging should orbit the camera: ${(dragChange * 100).toFixed(3)}% changed`);
      await page.focus('#scene');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowUp');
      const keyed = await canvasInfo(page);
      const keyChange = await changedFraction(page, dragged, keyed);
      assert.ok(keyChange > 0.002, `arrow keys should orbit the camera: ${(keyChange * 100).toFixed(3)}% changed`);
      const scrollY = await page.evaluate(() => window.scrollY);
      assert.equal(scrollY, 0, 'arrow keys on the canvas must not scroll the page');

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
    const { context, page, problems } = await openPage(server.url, { deviceScaleFactor: 2, colorScheme: 'dark' });
    try {
      await sleep(300);
      const a = await canvasInfo(page);
      assertSharp(a, 2);
      assertAxesDrawn(a, 'playing, 2x');
      await sleep(300);
      const b = await canvasInfo(page);
      const turned = await changedFraction(page, a, b);
      assert.ok(turned > 0.002, `2x: the picture should change while playing: ${(turned * 100).toFixed(3)}% changed`);

      // What the screen shows is the backing store pixel for pixel (no scaling blur): compare a
      // screenshot of the paused canvas with its own pixels.
      await pauseAtZero(page);
      const still = await canvasInfo(page);
      assertAxesDrawn(still, 'paused at angle 0, 2x', { all: true });
      const shot = await page.locator('#scene').screenshot({ scale: 'device' });
      const diff = await page.evaluate(async ({ base64, key, width, height }) => {
        const img = new Image();
        img.src = `data:image/png;base64,${base64}`;
        await img.decode();
        const copy = document.createElement('canvas');
        copy.width = img.naturalWidth;
        copy.height = img.naturalHeight;
        const cctx = copy.getContext('2d', { willReadFrequently: true });
        cctx.drawImage(img, 0, 0);
        const w = Math.min(copy.width, width);
        const h = Math.min(copy.height, height);
        const shown = cctx.getImageData(0, 0, w, h).data;
        const own = window.__qpSnapshots.get(key);
        let sum = 0;
        for (let y = 0; y < h; y++) {
          for (let x = 0; x < w; x++) {
            const i = 4 * (y * w + x);
            const j = 4 * (y * width + x);
            sum += Math.abs(shown[i] - own[j]) + Math.abs(shown[i + 1] - own[j + 1]) + Math.abs(shown[i + 2] - own[j + 2]);
          }
        }
        return { shot: [img.naturalWidth, img.naturalHeight], mean: sum / (w * h * 3) };
      }, { base64: shot.toString('base64'), key: still.key, width: still.width, height: still.height });
      // An element screenshot covers whole CSS pixels around the (fractional) box: up to 2
      // CSS px = 4 device px more than the backing store.
      assert.ok(
        diff.shot.every((v, i) => v >= [still.width, still.height][i] - 1 && v <= [still.width, still.height][i] + 4),
        `screenshot of the canvas is ${diff.shot} device px, backing store ${still.width}x${still.height}: not one backing pixel per device pixel`,
      );
      console.log(`2x: canvas ${still.width}x${still.height} backing for ${still.cssWidth}x${still.cssHeight} CSS px; screenshot ${diff.shot}, mean difference ${diff.mean.toFixed(3)}`);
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
      const turned = await changedFraction(page, a, b);
      assert.ok(turned > 0.002, `after the bad axis the cube should keep turning: ${(turned * 100).toFixed(3)}% changed`);
      assertAxesDrawn(b, 'after the bad axis');
      // Still the last good axis: (0, 1, 0), from x = 0 typed before y = 0 (fields apply as
      // they are typed). So q = (cos, 0, sin, 0) up to sign.
      await sleep(300);
      const q = await text(page, '#out-quaternion');
      const [, x, y, z] = q.slice(1, -1).split(', ').map(Number);
      assert.ok(Math.abs(x) < 1e-4 && Math.abs(z) < 1e-4 && Math.abs(y) > 1e-3, `the last good axis (0, 1, 0) should stay, but q = ${q}`);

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
    const { context, page, problems } = await openPage(server.url, { reducedMotion: 'reduce', colorScheme: 'light' });
    try {
      assert.equal(await text(page, '#play'), 'Play');
      const a = await canvasInfo(page);
      assertAxesDrawn(a, 'reduced motion', { all: true });
      await sleep(300);
      const b = await canvasInfo(page);
      assert.equal(await changedFraction(page, a, b), 0, 'reduced motion: the picture should not move until Play');
      assert.equal(await text(page, '#out-angle'), '0.0000 rad (0.00°)');
      await page.screenshot({ path: SCREENSHOT_LIGHT });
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
      const turned = await changedFraction(page, a, b);
      assert.ok(turned > 0.002, `built page: the picture should change: ${(turned * 100).toFixed(3)}% changed`);
      await pauseAtZero(page);
      assertAxesDrawn(await canvasInfo(page), 'built page at angle 0', { all: true });
      await assertNoProblems(page, problems, 'built page');
    } finally {
      await context.close();
    }
  });
});
