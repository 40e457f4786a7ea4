// The loading order of the built pages (dist/, served from a sub-folder by a static server):
// - the .wasm download starts with the page (the <link rel="preload" as="fetch"> that
//   web/vite.config.js writes into each page) and the loader reuses that response: one request
//   for the .wasm, not two, and no console warning about an unused or mismatched preload;
// - KaTeX is a chunk of its own, fetched only after the scene's first frame is shown;
// - the same holds in a frame sandboxed with allow-scripts only (origin "null"), where the
//   service worker is silently left out.
// The figures (first frame, bytes, waterfall) are `make bench`'s (bench/load.mjs).
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { launchBrowser, repoDir } from './server.mjs';
import { startStaticServer } from './static-server.mjs';
import { VIEWPORT } from './harness.mjs';

const DIST = path.join(repoDir, 'dist');
const PREFIX = '/courses/vgp334/playground/';

let browser;
let site;
let hosts;

before(async () => {
  assert.ok(fs.existsSync(path.join(DIST, 'index.html')), `${DIST} is missing: run \`make build\` first`);
  site = await startStaticServer(DIST, { prefix: PREFIX });
  const pages = {};
  hosts = await startStaticServer(DIST, { host: 'localhost', prefix: '/nothing/', extra: pages });
  pages['/sandboxed.html'] = {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A sandboxed frame</title><link rel="icon" href="data:,"></head><body><iframe id="f" title="Slerp" sandbox="allow-scripts" width="1000" height="700" src="${site.url}embed.html?scene=slerp&amp;play=0"></iframe></body></html>`,
  };
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close().catch(() => {});
  await site?.close();
  await hosts?.close();
});

/** In every document: the time of the first animation frame with a drawn scene canvas. */
function firstFrameProbe() {
  window.__firstFrame = null;
  const probe = document.createElement('canvas');
  probe.width = 1;
  probe.height = 1;
  const tick = () => {
    const canvas = document.querySelector('#scene-root canvas');
    if (canvas && canvas.width > 0 && canvas.height > 0) {
      const c = probe.getContext('2d', { willReadFrequently: true });
      c.drawImage(canvas, canvas.width >> 1, canvas.height >> 1, 1, 1, 0, 0, 1, 1);
      if (c.getImageData(0, 0, 1, 1).data[3] > 0) {
        window.__firstFrame = performance.now();
        return;
      }
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

/** The requests of the document in `target`, from its Resource Timing entries. */
const resources = (target) =>
  target.evaluate(() => ({
    firstFrame: window.__firstFrame,
    entries: performance.getEntriesByType('resource').map((r) => ({ file: new URL(r.name).pathname.split('/').pop(), initiator: r.initiatorType, start: r.startTime, end: r.responseEnd })),
  }));

function assertOrder({ firstFrame, entries }, what) {
  const wasm = entries.filter((e) => e.file.endsWith('.wasm'));
  assert.equal(wasm.length, 1, `${what}: one request for the .wasm, not ${wasm.length}: ${JSON.stringify(wasm)}`);
  assert.equal(wasm[0].initiator, 'link', `${what}: the .wasm comes from the preload`);
  assert.ok(firstFrame > 0, `${what}: no drawn first frame`);
  const katex = entries.filter((e) => /^katex-.*\.js$/.test(e.file));
  assert.equal(katex.length, 1, `${what}: KaTeX is loaded (once): ${entries.map((e) => e.file)}`);
  assert.ok(katex[0].start > firstFrame, `${what}: KaTeX is requested after the first frame (${katex[0].start.toFixed(0)} ms, first frame ${firstFrame.toFixed(0)} ms)`);
}

async function open(url) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  const page = await context.newPage();
  page.setDefaultTimeout(20_000);
  const problems = [];
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  page.on('console', (msg) => ['error', 'warning'].includes(msg.type()) && problems.push(`console.${msg.type()}: ${msg.text()}`));
  await page.addInitScript(firstFrameProbe);
  await page.goto(url);
  return { context, page, problems };
}

describe('loading order of the built pages', () => {
  for (const [name, address] of [
    ['index.html', 'index.html#slerp?play=0'],
    ['embed.html', 'embed.html?scene=gimbal'],
  ]) {
    test(`${name}: one .wasm request from the preload, KaTeX after the first frame`, async () => {
      const { context, page, problems } = await open(`${site.url}${address}`);
      try {
        await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
        assertOrder(await resources(page), name);
        const html = fs.readFileSync(path.join(DIST, name), 'utf8');
        assert.match(html, /<link rel="preload" href="\.\/assets\/[^"]+\.wasm" as="fetch" type="application\/wasm" crossorigin/, `${name}: the .wasm preload`);
        // Chromium warns here when a preload is not used (or its credentials mode differs).
        await page.waitForTimeout(3500);
        assert.deepEqual(problems, [], `${name}: no errors or warnings`);
      } finally {
        await context.close();
      }
    });
  }

  test('a sandboxed frame (origin "null"): the same order, no service worker, no error', async () => {
    const { context, page, problems } = await open(`${hosts.origin}/sandboxed.html`);
    try {
      const frame = () => page.frames().find((f) => f.url().includes('embed.html'));
      await page.frameLocator('#f').locator('html[data-ready="true"]').waitFor();
      assertOrder(await resources(frame()), 'sandboxed frame');
      assert.equal(await frame().evaluate(() => window.origin), 'null');
      await page.waitForTimeout(3500);
      assert.equal(await frame().evaluate(() => document.documentElement.dataset.offlineReady ?? null), null, 'no service worker in the sandbox');
      assert.deepEqual(problems, [], 'no errors or warnings');
    } finally {
      await context.close();
    }
  });
});
