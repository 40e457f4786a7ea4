// Shared helpers of the end-to-end tests: one Vite dev server and one Chromium per test file,
// pages that record every problem (console errors and warnings, page errors, failed requests,
// HTTP errors, CSP violations), and canvas statistics computed in the page.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { checkPackage, launchBrowser, repoDir, startDevServer } from './server.mjs';
import { fixed } from '../../web/lib/format.js';

export const VIEWPORT = { width: 1280, height: 800 };
/** The background the Rust renderer paints (crate/picture.rs). */
export const BACKGROUND = [18, 22, 33];
/** Screenshots for a human, one per scene (an ignored folder). */
export const SCREENSHOT_DIR = path.join(repoDir, 'test-results', 'screenshots');

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/** Starts the dev server and the browser; call from `before`, and `stop` from `after`. */
export async function startSuite() {
  checkPackage();
  const server = await startDevServer();
  const browser = await launchBrowser();
  return {
    server,
    browser,
    async stop() {
      await browser.close().catch(() => {});
      await server.close().catch(() => {});
    },
  };
}

/**
 * Opens `url` (e.g. `${server.url}#slerp`) in a new context and waits until the app says it is
 * ready. Returns `{ context, page, problems }`; `problems` collects everything that went wrong.
 */
export async function openPage(browser, url, contextOptions = {}) {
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
  await page.addInitScript(() => {
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => {
      window.__cspViolations.push(`${e.violatedDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile}:${e.lineNumber}`);
    });
  });
  await page.goto(url, { waitUntil: 'load' });
  try {
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, { timeout: 15_000 });
  } catch (err) {
    const status = await page.locator('#app-status').textContent().catch(() => '?');
    throw new Error(`the page did not start within 15 s (status: ${JSON.stringify(status)}); problems:\n  ${problems.join('\n  ') || '(none)'}\n${err.message}`);
  }
  return { context, page, problems };
}

/** Asserts that nothing went wrong on the page so far. */
export async function assertNoProblems(page, problems, when) {
  const csp = await page.evaluate(() => window.__cspViolations ?? []);
  const all = [...problems, ...csp.map((v) => `CSP violation: ${v}`)];
  assert.deepEqual(all, [], `${when}: expected no console errors or warnings, page errors or CSP violations, got:\n  ${all.join('\n  ')}`);
}

/**
 * Statistics of the scene's canvas (`.scene-canvas`, or `selector`): its backing and CSS size,
 * the fraction of pixels that differ from the background, and how many pixels are near each of
 * `colors` (RGB, within `tolerance`). The pixels are kept in the page under `key` for `changed`.
 */
let counter = 0;
export async function canvasStats(page, { colors = {}, tolerance = 40, selector = '.scene-canvas' } = {}) {
  const key = `k${++counter}`;
  const stats = await page.evaluate(
    ({ colors, tolerance, background, key, selector }) => {
      const canvas = document.querySelector(selector);
      if (!canvas) return { missing: true };
      const rect = canvas.getBoundingClientRect();
      const { width, height } = canvas;
      const copy = document.createElement('canvas');
      copy.width = width;
      copy.height = height;
      const c = copy.getContext('2d', { willReadFrequently: true });
      c.drawImage(canvas, 0, 0);
      const data = c.getImageData(0, 0, width, height).data;
      window.__qpPixels ??= new Map();
      window.__qpPixels.set(key, data);
      const counts = Object.fromEntries(Object.keys(colors).map((k) => [k, 0]));
      const t2 = tolerance * tolerance;
      let drawn = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
        for (const [name, [cr, cg, cb]] of Object.entries(colors)) {
          if ((r - cr) ** 2 + (g - cg) ** 2 + (b - cb) ** 2 <= t2) counts[name]++;
        }
        if (Math.abs(r - background[0]) + Math.abs(g - background[1]) + Math.abs(b - background[2]) > 24) drawn++;
      }
      return { key, width, height, cssWidth: rect.width, cssHeight: rect.height, dpr: window.devicePixelRatio, drawnFraction: drawn / (width * height), counts };
    },
    { colors, tolerance, background: BACKGROUND, key, selector },
  );
  assert.ok(!stats.missing, `no canvas matches ${selector}`);
  return stats;
}

/** The fraction of pixels that differ between two `canvasStats` snapshots of the same canvas. */
export async function changed(page, a, b) {
  return page.evaluate(
    ({ ka, kb }) => {
      const x = window.__qpPixels.get(ka);
      const y = window.__qpPixels.get(kb);
      if (!x || !y || x.length !== y.length) return 1;
      let n = 0;
      for (let i = 0; i < x.length; i += 4) {
        if (Math.abs(x[i] - y[i]) + Math.abs(x[i + 1] - y[i + 1]) + Math.abs(x[i + 2] - y[i + 2]) > 24) n++;
      }
      return n / (x.length / 4);
    },
    { ka: a.key, kb: b.key },
  );
}

/** The text of the readout row named `name` (`<dd data-readout="name">`). */
export const readout = (page, name) => page.locator(`[data-readout="${name}"]`).first().textContent();

/** Types `value` into the field named `name` (`data-field`) and commits it (change event). */
export async function typeInto(page, name, value) {
  const input = page.locator(`[data-field="${name}"]`).first();
  await input.fill(String(value));
  await input.dispatchEvent('change');
}

/** Saves a screenshot of the whole page for a human to look at. */
export async function screenshot(page, name) {
  fs.mkdirSync(SCREENSHOT_DIR, { recursive: true });
  const file = path.join(SCREENSHOT_DIR, `${name}.png`);
  await page.screenshot({ path: file });
  return file;
}

// The readouts' number format, for exact-string expectations. `fixed` is the page's own
// (web/lib/format.js, unit-tested with hand-derived values in tests/js/format.test.mjs), so
// these expectations and the page cannot drift apart.
export { fixed };

/** A number as the readouts show it with the default settings: 4 decimals, no "-0.0000". */
export const f4 = (v) => fixed(v, 4);

/** Numbers (an array or a typed array) as a readout lists them: "(a, b, c)", 4 decimals by default. */
export const tuple = (values, digits = 4) => `(${Array.from(values, (v) => fixed(v, digits)).join(', ')})`;

/** A core Quaternion as the readout lists it in (w, x, y, z) order, 4 decimals; frees it. */
export const quat = (q) => {
  try {
    return tuple(q.toArray());
  } finally {
    q.free();
  }
};

/** The TeX of every formula in the scene (`data-tex` of each typeset element), in page order. */
export const formulaTexts = (page) => page.locator('#scene-root [data-tex]').evaluateAll((elements) => elements.map((e) => e.dataset.tex));

/** The one formula whose TeX matches `pattern` (a RegExp); fails if none or several do. */
export async function formulaMatching(page, pattern) {
  const all = (await formulaTexts(page)).filter((t) => pattern.test(t));
  assert.equal(all.length, 1, `expected one formula matching ${pattern}, got ${all.length}:\n  ${all.join('\n  ')}`);
  return all[0];
}

/**
 * The cells of the first `\begin{pmatrix} ... \end{pmatrix}` in `tex`, row by row, each
 * `{ tex, highlighted }`: `highlighted` when the cell is wrapped in `\textcolor{orange}{...}`
 * (web/lib/format.js, `f.tex.highlight`), `tex` without that wrapper.
 */
export function matrixCells(tex) {
  const body = tex.match(/\\begin\{pmatrix\}(.*?)\\end\{pmatrix\}/s)?.[1];
  assert.ok(body !== undefined, `no pmatrix in ${tex}`);
  return body.split('\\\\').flatMap((row) =>
    row.split('&').map((cell) => {
      const c = cell.trim();
      const m = c.match(/^\\textcolor\{orange\}\{(.*)\}$/s);
      return { tex: m ? m[1] : c, highlighted: Boolean(m) };
    }),
  );
}
