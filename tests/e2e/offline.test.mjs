// Offline after one visit, on the output of `make build` (dist/) served from a sub-folder like a
// course site: the Workbox service worker (sw.js) precaches the build, so once a page of the
// playground has been visited it opens with no network. The network is cut by the DevTools
// protocol's offline mode (Playwright's context.setOffline sends
// Network.emulateNetworkConditions { offline: true } to the page, its frames and the worker).
// Checked here:
// - the full page: visit, wait until the worker controls it, go offline, reload: the scene
//   draws, its formula is typeset, and the page says it is offline;
// - the custom element on the course page, opened offline after that visit;
// - an embed.html frame (not sandboxed: a sandboxed frame has the origin "null" and may not use
//   a service worker, see the README) in a host page of another origin;
// - the update path: a second build with a change; the open page says a new version is ready,
//   keeps running the old one until Reload, then runs the new one, and the cache holds only the
//   new build's files.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';

import { buildDist, launchBrowser, repoDir, webDir } from './server.mjs';
import { startStaticServer } from './static-server.mjs';
import { VIEWPORT, canvasStats } from './harness.mjs';

const DIST = path.join(repoDir, 'dist');
const PREFIX = '/courses/vgp334/playground/';

let browser;
let siteDir; // a copy of dist/, so the update test can put a second build in its place
let site; // siteDir under PREFIX on 127.0.0.1 (Cache-Control: no-store, like the other tests)
let host; // a host page on another port (another origin, the same site), cacheable

/** A plain server for the host page of the frame test: cacheable, so it opens offline too. */
async function startHostServer(frameUrl) {
  const body = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A host page with a frame</title><link rel="icon" href="data:,"></head><body><main><h1>A host page with a frame</h1><iframe id="f" title="Slerp" width="1000" height="700" src="${frameUrl}"></iframe></main></body></html>`;
  const server = http.createServer((req, res) => {
    if (new URL(req.url, 'http://x').pathname !== '/host.html') {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8', 'Cache-Control': 'max-age=3600' });
    res.end(body);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return { url: `http://127.0.0.1:${server.address().port}/host.html`, close: () => new Promise((resolve) => server.close(resolve)) };
}

before(async () => {
  assert.ok(fs.existsSync(path.join(DIST, 'sw.js')), `${DIST}/sw.js is missing: run \`make build\` first`);
  siteDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qp-offline-'));
  fs.cpSync(DIST, siteDir, { recursive: true });
  site = await startStaticServer(siteDir, { prefix: PREFIX });
  host = await startHostServer(`${site.url}embed.html?scene=slerp&v=1&t=0.6&play=0`);
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close().catch(() => {});
  await site?.close();
  await host?.close();
  if (siteDir) fs.rmSync(siteDir, { recursive: true, force: true });
});

/** A new context and page that record page errors, console errors and failed requests. */
async function newPage() {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  const page = await context.newPage();
  page.setDefaultTimeout(20_000);
  const problems = [];
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  page.on('console', (msg) => msg.type() === 'error' && problems.push(`console.error: ${msg.text()}`));
  page.on('requestfailed', (req) => problems.push(`request failed: ${req.url()} ${req.failure()?.errorText}`));
  return { context, page, problems };
}

const waitReady = (target) => target.waitForFunction(() => document.documentElement.dataset.ready === 'true');
const waitControlled = (target) => target.waitForFunction(() => document.documentElement.dataset.offlineReady === 'true' && !!navigator.serviceWorker.controller);

/** The scene in `target` (a page or a frame) has drawn its canvas and typeset its formula. */
async function assertSceneShown(target, what) {
  const stats = await canvasStats(target);
  assert.ok(stats.drawnFraction > 0.01, `${what}: the canvas is blank (${stats.drawnFraction})`);
  const formulas = await target.locator('#scene-root .formula math').count();
  assert.ok(formulas > 0, `${what}: no typeset formula`);
}

describe('offline after one visit', () => {
  test('the full page and the custom element open with no network after one visit', async () => {
    const { context, page, problems } = await newPage();
    try {
      await page.goto(`${site.url}index.html#slerp?v=1&t=0.3&play=0`);
      await waitReady(page);
      await waitControlled(page);
      assert.equal(await page.locator('.offline-notice').isVisible(), false, 'no notice while online');

      await context.setOffline(true);
      assert.equal(await page.evaluate(() => navigator.onLine), false, 'the browser knows it is offline');
      await page.reload();
      await waitReady(page);
      assert.equal(await page.evaluate(() => window.__qp.scene), 'slerp');
      await assertSceneShown(page, 'index.html#slerp offline');
      assert.match(await page.locator('.offline-notice').textContent(), /offline: the playground runs from the copy saved on this device/);
      assert.ok(await page.locator('.offline-notice').isVisible(), 'the offline notice is shown');
      // Every request of the reload came from the worker: none reached the (cut) network.
      assert.deepEqual(problems, [], 'nothing failed offline');

      // Another scene, and the course page with its custom elements, also offline.
      await page.evaluate(() => {
        location.hash = 'gimbal';
      });
      await page.waitForFunction(() => window.__qp.scene === 'gimbal');
      await assertSceneShown(page, 'index.html#gimbal offline');

      await page.goto(`${site.url}course.html`);
      await page.waitForFunction(() => [...document.querySelectorAll('quat-playground')].length === 3 && [...document.querySelectorAll('quat-playground')].every((e) => e.dataset.ready === 'true'));
      const drawn = await page.evaluate(() =>
        [...document.querySelectorAll('quat-playground')].map((e) => {
          const canvas = e.shadowRoot.querySelector('canvas');
          const copy = document.createElement('canvas');
          copy.width = canvas.width;
          copy.height = canvas.height;
          const c = copy.getContext('2d');
          c.drawImage(canvas, 0, 0);
          const { data } = c.getImageData(0, 0, copy.width, copy.height);
          let opaque = 0;
          for (let i = 3; i < data.length; i += 4) if (data[i] > 0) opaque++;
          return { id: e.id, opaque: opaque / (copy.width * copy.height), formulas: e.shadowRoot.querySelectorAll('.formula math').length };
        }),
      );
      for (const d of drawn) {
        assert.ok(d.opaque > 0.9, `course.html offline: element ${d.id} has not drawn (${d.opaque})`);
        assert.ok(d.formulas > 0, `course.html offline: element ${d.id} has no typeset formula`);
      }
    } finally {
      await context.close();
    }
  });

  test('an embed.html frame in a host page of another origin opens with no network after one visit', async () => {
    const { context, page, problems } = await newPage();
    try {
      await page.goto(host.url);
      const frame = page.frameLocator('#f');
      await frame.locator('html[data-ready="true"]').waitFor();
      // The frame registers the worker itself (it is not sandboxed, so it has its own origin).
      const inFrame = () => page.frames().find((f) => f.url().includes('embed.html'));
      await waitControlled(inFrame());

      await page.goto('about:blank');
      await context.setOffline(true);
      // The host page comes from the HTTP cache (its own server says max-age), the frame and
      // everything it loads from the playground's service worker.
      await page.goto(host.url);
      await frame.locator('html[data-ready="true"]').waitFor();
      await assertSceneShown(inFrame(), 'embed.html frame offline');
      assert.equal(await inFrame().evaluate(() => window.__qp.scene), 'slerp');
      // And a reload of the frame alone.
      await inFrame().evaluate(() => {
        window.__beforeReload = true;
        location.reload();
      });
      await inFrame().waitForFunction(() => !window.__beforeReload && document.documentElement.dataset.ready === 'true');
      await assertSceneShown(inFrame(), 'embed.html frame reloaded offline');
      assert.deepEqual(problems, [], 'nothing failed offline');
    } finally {
      await context.close();
    }
  });

  test('a new build: the page says a new version is ready, and Reload switches to it as a whole', async () => {
    // The second build: the same sources with one change in the page's script and its HTML.
    const secondDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qp-second-build-'));
    const { context, page, problems } = await newPage();
    try {
      await buildDist(secondDir, {
        plugins: [
          {
            name: 'second-build',
            transform(code, id) {
              if (id.endsWith(`${path.sep}web${path.sep}app.js`) || id.endsWith('/web/app.js')) return `${code}\nglobalThis.__qpBuild = 'second';\n`;
              return null;
            },
            transformIndexHtml: (html) => html.replace('</head>', '<meta name="qp-build" content="second" />\n  </head>'),
          },
        ],
      });
      const firstAssets = new Set(fs.readdirSync(path.join(siteDir, 'assets')));
      const secondAssets = new Set(fs.readdirSync(path.join(secondDir, 'assets')));
      const onlyFirst = [...firstAssets].filter((f) => !secondAssets.has(f));
      assert.ok(onlyFirst.some((f) => f.startsWith('index-')), `the second build changes the page's script: ${onlyFirst}`);

      await page.goto(`${site.url}index.html#complex`);
      await waitReady(page);
      await waitControlled(page);
      const build = () => page.evaluate(() => ({ meta: document.querySelector('meta[name="qp-build"]')?.content ?? 'first', script: globalThis.__qpBuild ?? 'first' }));
      assert.deepEqual(await build(), { meta: 'first', script: 'first' });

      // Deploy the second build over the first (as a static host does), then load the page again.
      fs.rmSync(siteDir, { recursive: true, force: true });
      fs.cpSync(secondDir, siteDir, { recursive: true });
      await page.reload();
      await waitReady(page);
      const notice = page.locator('.offline-notice');
      await page.waitForFunction(() => /A new version of the playground is ready/.test(document.querySelector('.offline-notice')?.textContent ?? ''), null, { timeout: 30_000 });
      // Until the reader chooses, the page runs the first build, whole.
      assert.deepEqual(await build(), { meta: 'first', script: 'first' }, 'the old version keeps running until Reload');
      await assertSceneShown(page, 'the first build while the second waits');
      const button = notice.getByRole('button', { name: 'Reload' });
      assert.ok(await button.isVisible(), 'a Reload button');

      await Promise.all([page.waitForEvent('load'), button.click()]);
      await waitReady(page);
      assert.deepEqual(await build(), { meta: 'second', script: 'second' }, 'after Reload, the page and its script are the second build');
      await assertSceneShown(page, 'the second build');
      assert.equal(await notice.isVisible(), false, 'the notice is gone');

      // The cache holds the second build's files only (the first build's are deleted).
      const cached = await page.evaluate(async () => {
        const names = [];
        for (const key of await caches.keys()) for (const request of await (await caches.open(key)).keys()) names.push(new URL(request.url).pathname.split('/').pop());
        return names;
      });
      for (const file of onlyFirst) assert.ok(!cached.includes(file), `the first build's ${file} is still cached`);
      for (const file of secondAssets) assert.ok(cached.includes(file), `the second build's ${file} is not cached`);

      // And the second build works offline.
      await context.setOffline(true);
      await page.reload();
      await waitReady(page);
      assert.deepEqual(await build(), { meta: 'second', script: 'second' });
      await assertSceneShown(page, 'the second build offline');
      assert.deepEqual(problems, [], 'no errors');
    } finally {
      await context.close();
      fs.rmSync(secondDir, { recursive: true, force: true });
    }
  });
});
