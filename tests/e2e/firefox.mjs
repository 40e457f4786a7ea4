// Firefox for the end-to-end tests: Debian's firefox-esr (installed by scripts/setup.sh), driven
// through WebDriver BiDi with puppeteer-core (from web/node_modules, like playwright-core).
// Shared by every suite that runs in Firefox too (firefox.test.mjs, the layout suite):
//
//   const browser = await launchFirefox();
//   const { page, problems, close } = await openFirefoxPage(browser, url, { viewport: { width: 390, height: 844 } });
//   ...; assert.deepEqual(problems, []); await close();
//
// `firefoxUnavailable()` says why Firefox cannot run here (or null), for `test(name, { skip })`.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { webDir } from './server.mjs';
import { drawnFraction } from './layout-probe.mjs';

export const FIREFOX_PATH = process.env.QP_FIREFOX ?? '/usr/bin/firefox-esr';
/** The viewport of a page unless one is given (the Chromium harness's). */
export const FIREFOX_VIEWPORT = { width: 1280, height: 800 };

const requireFromWeb = createRequire(path.join(webDir, 'package.json'));

/** Why Firefox cannot be used here, as a sentence with the fix; null when it can. */
export function firefoxUnavailable() {
  if (!fs.existsSync(FIREFOX_PATH)) return `${FIREFOX_PATH} is missing: run scripts/setup.sh (apt-get install -y firefox-esr)`;
  try {
    requireFromWeb.resolve('puppeteer-core/package.json');
  } catch {
    return `puppeteer-core is missing from ${path.join(webDir, 'node_modules')}: run \`npm ci\` in web/`;
  }
  return null;
}

/** puppeteer-core's default export, from web/node_modules. */
export async function loadPuppeteer() {
  const reason = firefoxUnavailable();
  if (reason) throw new Error(reason);
  const dir = path.dirname(requireFromWeb.resolve('puppeteer-core/package.json'));
  const pkg = JSON.parse(fs.readFileSync(path.join(dir, 'package.json'), 'utf8'));
  const entry = pkg.exports?.['.']?.import ?? pkg.module ?? 'lib/esm/puppeteer/puppeteer-core.js';
  const module = await import(pathToFileURL(path.join(dir, typeof entry === 'string' ? entry : entry.default)).href);
  return module.default ?? module;
}

/**
 * Starts headless Firefox ESR over WebDriver BiDi. `options` are merged into puppeteer's launch
 * options (e.g. `{ args: [...] }`, `{ extraPrefsFirefox: {...} }`).
 */
export async function launchFirefox(options = {}) {
  const puppeteer = await loadPuppeteer();
  return puppeteer.launch({
    browser: 'firefox',
    protocol: 'webDriverBiDi',
    executablePath: FIREFOX_PATH,
    headless: true,
    ...options,
    extraPrefsFirefox: {
      // No first-run pages, no update or telemetry traffic (there is no network but loopback).
      'browser.shell.checkDefaultBrowser': false,
      'app.update.enabled': false,
      'datareporting.policy.dataSubmissionEnabled': false,
      'toolkit.telemetry.enabled': false,
      ...options.extraPrefsFirefox,
    },
  });
}

/**
 * Opens `url` in a new browser context (its own storage) at `viewport`, and waits until
 * `ready` (a function run in the page; by default `<html data-ready="true">`; null: the load
 * event only) holds. Returns `{ page, context, problems, warnings, close() }`: `problems` collects
 * console errors, uncaught page errors and HTTP errors (status >= 400); `warnings` console
 * warnings.
 */
export async function openFirefoxPage(browser, url, { viewport = FIREFOX_VIEWPORT, ready = () => document.documentElement.dataset.ready === 'true', timeout = 20_000 } = {}) {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  page.setDefaultTimeout(timeout);
  const problems = [];
  const warnings = [];
  page.on('console', (msg) => {
    const where = msg.location()?.url ? ` (${msg.location().url}:${msg.location().lineNumber})` : '';
    if (msg.type() === 'error') problems.push(`console.error: ${msg.text()}${where}`);
    else if (msg.type() === 'warn' || msg.type() === 'warning') warnings.push(`console.warn: ${msg.text()}${where}`);
  });
  page.on('pageerror', (err) => problems.push(`pageerror: ${err?.stack ?? err?.message ?? err}`));
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()}: ${res.url()}`);
  });
  await page.setViewport(viewport);
  await page.goto(url, { waitUntil: 'load' });
  if (ready) {
    try {
      await page.waitForFunction(ready, { timeout });
    } catch (err) {
      throw new Error(`${url} did not get ready in Firefox within ${timeout} ms; problems:\n  ${problems.join('\n  ') || '(none)'}\n${err.message}`);
    }
  }
  return { page, context, problems, warnings, close: () => context.close().catch(() => {}) };
}

/**
 * The fraction of a canvas's pixels that differ from `background` (RGB) by more than 24 in
 * sum, read back in the page (layout-probe.mjs). `selector` finds the canvas, inside the
 * shadow root of `host` when given.
 */
export function canvasDrawn(page, { selector = '.scene-canvas', host = null, background = [18, 22, 33] } = {}) {
  return page.evaluate(drawnFraction, { selector, host, background });
}
