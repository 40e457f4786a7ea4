// The load benchmark: what a visitor meets. Each built dist/ is served with gzip like a static
// host (bench/gzip-server.mjs) and loaded cold (a fresh browser context: empty HTTP cache, no
// service worker) in headless Chromium, for every scene, as the full page
// (index.html#<scene>) and as the frame page (embed.html?scene=<scene>), without throttling
// and with Lighthouse's mobile throttling through the DevTools protocol (150 ms round trip,
// 1.6 Mbps down, 750 kbps up: Network.emulateNetworkConditions; 4x CPU slowdown:
// Emulation.setCPUThrottlingRate).
//
// First frame: navigation start (the page's time origin) to the first animation frame at which
// the scene's canvas (#scene-root canvas) holds drawn pixels. An init script polls it once per
// animation frame (requestAnimationFrame), copying its centre pixel into a 1x1 canvas of its
// own (drawImage, so it never creates a context on the scene's canvas): the renderer paints an
// opaque background first, so alpha > 0 means the scene has drawn. The resolution is one frame
// (16.7 ms); nothing in the page has to cooperate. The same poll records when the first
// typeset formula (a <math> element in the scene) appears.
//
// Bytes before the first frame: the Resource Timing API's transferSize (headers and the
// gzipped body as sent) of the document and of every request that ended before the first
// frame. The waterfall (every request with its start, first byte, end, size and initiator: the
// request that waits on which) comes from the DevTools protocol's Network events of the same
// load.
//
// As a script: node bench/load.mjs --build before=/tmp/distA --build after=dist [--reps 3,1]
// [--out file.json] measures several builds, interleaved load by load, and prints a table.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { startGzipServer } from './gzip-server.mjs';

/** Lighthouse's mobile profile ("slow 4G"), applied by the DevTools protocol. */
export const SLOW4G = { rttMs: 150, downloadKbps: 1638.4, uploadKbps: 750, cpuSlowdown: 4 };
export const PROFILES = ['unthrottled', 'slow4g'];
export const PAGES = ['index', 'embed'];

const median = (values) => {
  const s = values.filter((v) => v !== null && v !== undefined).sort((a, b) => a - b);
  return s.length ? s[Math.floor((s.length - 1) / 2)] : null;
};

/** Runs in every page before its scripts: polls the scene's canvas once per animation frame. */
function loadProbe() {
  if (window !== window.top) return;
  const out = (window.__qpLoad = { first_frame_ms: null, formula_ms: null });
  const probe = document.createElement('canvas');
  probe.width = 1;
  probe.height = 1;
  let ctx = null;
  const tick = () => {
    const now = performance.now();
    if (out.first_frame_ms === null) {
      const canvas = document.querySelector('#scene-root canvas');
      if (canvas && canvas.width > 0 && canvas.height > 0) {
        ctx ??= probe.getContext('2d', { willReadFrequently: true });
        ctx.clearRect(0, 0, 1, 1);
        ctx.drawImage(canvas, canvas.width >> 1, canvas.height >> 1, 1, 1, 0, 0, 1, 1);
        if (ctx.getImageData(0, 0, 1, 1).data[3] > 0) out.first_frame_ms = now;
      }
    }
    if (out.formula_ms === null && document.querySelector('#scene-root math')) out.formula_ms = now;
    if (out.first_frame_ms === null || out.formula_ms === null) requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

/** What the page itself knows after its first frame: bytes and wasm fetches (Resource Timing). */
function pageFigures() {
  const { first_frame_ms: ff, formula_ms } = window.__qpLoad;
  const nav = performance.getEntriesByType('navigation')[0];
  const resources = performance.getEntriesByType('resource');
  const before = resources.filter((r) => r.responseEnd <= ff);
  const wasm = resources.filter((r) => new URL(r.name).pathname.endsWith('.wasm'));
  return {
    first_frame_ms: ff,
    formula_ms,
    dom_content_loaded_ms: nav.domContentLoadedEventEnd,
    bytes_before_first_frame: nav.transferSize + before.reduce((s, r) => s + r.transferSize, 0),
    requests_before_first_frame: 1 + before.length,
    wasm_requests: wasm.length,
    wasm_before_first_frame_gzip_bytes: wasm.filter((r) => r.responseEnd <= ff).reduce((s, r) => s + r.encodedBodySize, 0),
    wasm_fetch_start_ms: wasm.length ? Math.min(...wasm.map((r) => r.startTime)) : null,
    wasm_fetch_end_ms: wasm.length ? Math.max(...wasm.map((r) => r.responseEnd)) : null,
  };
}

/** One cold load of `url` under `profile`; returns the figures and the request waterfall. */
export async function measureLoad(browser, url, profile, { base }) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  try {
    const page = await context.newPage();
    const problems = [];
    page.on('pageerror', (err) => problems.push(err.message));
    page.on('console', (msg) => msg.type() === 'error' && problems.push(msg.text()));
    const cdp = await context.newCDPSession(page);
    const requests = new Map();
    cdp.on('Network.requestWillBeSent', (e) => {
      const stack = e.initiator?.stack?.callFrames?.[0]?.url ?? e.initiator?.stack?.parent?.callFrames?.[0]?.url;
      requests.set(e.requestId, { url: e.request.url, type: e.type, t0: e.timestamp, initiator: e.initiator?.url ?? stack ?? e.initiator?.type, end: null, bytes: 0 });
    });
    cdp.on('Network.responseReceived', (e) => {
      const r = requests.get(e.requestId);
      // First byte: the end of the response headers, on the same clock as the timestamps.
      const t = e.response.timing;
      if (r) Object.assign(r, { status: e.response.status, ttfb: t ? t.requestTime + t.receiveHeadersEnd / 1000 : e.timestamp, fromServiceWorker: !!e.response.fromServiceWorker });
    });
    cdp.on('Network.loadingFinished', (e) => {
      const r = requests.get(e.requestId);
      if (r) Object.assign(r, { end: e.timestamp, bytes: e.encodedDataLength });
    });
    await cdp.send('Network.enable');
    if (profile === 'slow4g') {
      await cdp.send('Network.emulateNetworkConditions', {
        offline: false,
        latency: SLOW4G.rttMs,
        downloadThroughput: (SLOW4G.downloadKbps * 1024) / 8,
        uploadThroughput: (SLOW4G.uploadKbps * 1024) / 8,
      });
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: SLOW4G.cpuSlowdown });
    }
    await page.addInitScript(loadProbe);
    await page.goto(url, { waitUntil: 'commit', timeout: 60_000 });
    const slow = profile === 'slow4g';
    try {
      await page.waitForFunction(() => window.__qpLoad?.first_frame_ms != null, null, { polling: 100, timeout: slow ? 60_000 : 20_000 });
    } catch (err) {
      throw new Error(`${url} (${profile}): no drawn scene canvas within ${slow ? 60 : 20} s; page errors: ${problems.join('; ') || 'none'} (${err.message.split('\n')[0]})`);
    }
    // The formula follows the first frame (KaTeX is loaded after it); a scene without one gives null.
    await page.waitForFunction(() => window.__qpLoad.formula_ms != null, null, { polling: 100, timeout: slow ? 30_000 : 10_000 }).catch(() => {});
    const figures = await page.evaluate(pageFigures);
    if (problems.length) figures.problems = problems;
    const doc = [...requests.values()].find((r) => r.type === 'Document');
    const rel = (u) => (u && u.startsWith(base) ? u.slice(base.length) : u);
    const ms = (t) => (t === null || t === undefined || !doc ? null : Math.round((t - doc.t0) * 10000) / 10);
    figures.waterfall = [...requests.values()]
      .sort((a, b) => a.t0 - b.t0)
      .map((r) => ({
        url: rel(r.url).replace(/\?.*$/, ''),
        type: r.type,
        // A <link rel=modulepreload> reports its initiator as "about:client": the document.
        initiator: (r.initiator === 'about:client' ? `${rel(doc?.url ?? '').replace(/[?#].*$/, '')} (modulepreload)` : rel(r.initiator)?.replace(/\?.*$/, '')) ?? null,
        start_ms: ms(r.t0),
        first_byte_ms: ms(r.ttfb),
        end_ms: ms(r.end),
        bytes: r.bytes,
        ...(r.fromServiceWorker ? { from_service_worker: true } : {}),
      }));
    return figures;
  } finally {
    await context.close().catch(() => {});
  }
}

/** The page address of `scene` for page kind `kind` under the server's `url`. */
const addressOf = (url, kind, scene) => (kind === 'index' ? `${url}index.html#${scene}` : `${url}embed.html?scene=${encodeURIComponent(scene)}`);

/**
 * Loads every scene of every build (`builds`: [{ label, dir }]) as both pages under both
 * profiles, `reps.unthrottled` and `reps.slow4g` times, the builds interleaved load by load.
 * Returns { [label]: { loads: { [profile]: { [page]: { [scene]: {...medians, waterfall} } } }, summary } }.
 */
export async function measureBuilds(browser, builds, { scenes, reps = { unthrottled: 3, slow4g: 1 }, say = () => {} }) {
  const servers = [];
  try {
    for (const b of builds) servers.push({ ...b, server: await startGzipServer(b.dir) });
    const raw = {}; // label -> profile -> page -> scene -> [figures]
    for (const profile of PROFILES) {
      for (let k = 0; k < reps[profile]; k++) {
        for (const kind of PAGES) {
          for (const scene of scenes) {
            for (const { label, server } of servers) {
              const figures = await measureLoad(browser, addressOf(server.url, kind, scene), profile, { base: server.url });
              ((((raw[label] ??= {})[profile] ??= {})[kind] ??= {})[scene] ??= []).push(figures);
            }
          }
          say(`load ${profile} ${kind} round ${k + 1}/${reps[profile]}: ${servers.map(({ label }) => `${label} ${scenes.map((s) => raw[label][profile][kind][s].at(-1).first_frame_ms.toFixed(0)).join('/')}`).join('; ')} ms`);
        }
      }
    }
    const out = {};
    for (const { label } of servers) {
      const loads = {};
      for (const profile of PROFILES) {
        for (const kind of PAGES) {
          for (const scene of scenes) {
            const list = raw[label][profile][kind][scene];
            const pick = (key) => median(list.map((f) => f[key]));
            ((loads[profile] ??= {})[kind] ??= {})[scene] = {
              loads: list.length,
              first_frame_ms: pick('first_frame_ms'),
              first_frame_ms_all: list.map((f) => f.first_frame_ms),
              formula_ms: pick('formula_ms'),
              bytes_before_first_frame: pick('bytes_before_first_frame'),
              requests_before_first_frame: pick('requests_before_first_frame'),
              wasm_requests: Math.max(...list.map((f) => f.wasm_requests)),
              wasm_before_first_frame_gzip_bytes: pick('wasm_before_first_frame_gzip_bytes'),
              wasm_fetch_start_ms: pick('wasm_fetch_start_ms'),
              wasm_fetch_end_ms: pick('wasm_fetch_end_ms'),
              problems: list.flatMap((f) => f.problems ?? []),
              waterfall: list[0].waterfall,
            };
          }
        }
      }
      out[label] = { loads, summary: summarize(loads) };
    }
    return out;
  } finally {
    for (const { server } of servers) await server.close().catch(() => {});
  }
}

/** The worst scene (over both pages) of each figure. */
export function summarize(loads) {
  const worst = (profile, key) => {
    let best = null;
    for (const [kind, byScene] of Object.entries(loads[profile])) {
      for (const [scene, f] of Object.entries(byScene)) if (f[key] !== null && (!best || f[key] > best.value)) best = { value: f[key], scene, page: kind };
    }
    return best;
  };
  return {
    first_frame_ms: worst('unthrottled', 'first_frame_ms'),
    first_frame_slow4g_ms: worst('slow4g', 'first_frame_ms'),
    formula_ms: worst('unthrottled', 'formula_ms'),
    formula_slow4g_ms: worst('slow4g', 'formula_ms'),
    bytes_before_first_frame_gz: worst('unthrottled', 'bytes_before_first_frame'),
    wasm_first_gzip_bytes: worst('unthrottled', 'wasm_before_first_frame_gzip_bytes'),
    wasm_requests_per_load: worst('unthrottled', 'wasm_requests'),
  };
}

/** Markdown: one row per scene and page, the figures of both profiles. */
export function loadTable(loads) {
  const f0 = (x) => (x === null || x === undefined ? 'n/a' : x.toFixed(0));
  const lines = ['| page | scene | first frame ms | slow 4G first frame ms | formula ms | slow 4G formula ms | bytes before first frame (gz) | .wasm fetches |', '|---|---|---|---|---|---|---|---|'];
  for (const kind of PAGES) {
    for (const [scene, u] of Object.entries(loads.unthrottled[kind])) {
      const s = loads.slow4g[kind][scene];
      lines.push(`| ${kind === 'index' ? 'index.html' : 'embed.html'} | ${scene} | ${f0(u.first_frame_ms)} | ${f0(s.first_frame_ms)} | ${f0(u.formula_ms)} | ${f0(s.formula_ms)} | ${u.bytes_before_first_frame} | ${u.wasm_requests} |`);
    }
  }
  return lines;
}

/** Markdown: one load's requests in the order they started. */
export function waterfallTable(waterfall) {
  const f0 = (x) => (x === null || x === undefined ? '-' : x.toFixed(0));
  const lines = ['| request | type | started by | start ms | first byte ms | end ms | bytes |', '|---|---|---|---|---|---|---|'];
  for (const r of waterfall) lines.push(`| ${r.url || '(document)'} | ${r.type} | ${r.initiator || '-'} | ${f0(r.start_ms)} | ${f0(r.first_byte_ms)} | ${f0(r.end_ms)} | ${r.bytes} |`);
  return lines;
}

async function cli() {
  const args = process.argv.slice(2);
  const builds = [];
  let reps = { unthrottled: 3, slow4g: 1 };
  let outFile = null;
  for (let i = 0; i < args.length; i++) {
    if (args[i] === '--build') {
      const [label, dir] = args[++i].split('=');
      if (!dir || !fs.existsSync(path.join(dir, 'index.html'))) throw new Error(`--build ${args[i]}: expected label=DIR with DIR/index.html`);
      builds.push({ label, dir });
    } else if (args[i] === '--reps') {
      const [u, s] = args[++i].split(',').map(Number);
      reps = { unthrottled: u, slow4g: s ?? u };
    } else if (args[i] === '--out') outFile = args[++i];
    else throw new Error(`unknown argument ${args[i]} (use --build label=DIR, --reps U,S, --out FILE)`);
  }
  if (!builds.length) throw new Error('usage: node bench/load.mjs --build label=DIR [--build label=DIR ...] [--reps 3,1] [--out file.json]');
  const { launchBrowser, webDir } = await import('../tests/e2e/server.mjs');
  const { SCENES } = await import(pathToFileURL(path.join(webDir, 'scenes', 'index.js')).href);
  const browser = await launchBrowser();
  try {
    const results = await measureBuilds(browser, builds, { scenes: SCENES.map((s) => s.id), reps, say: (t) => console.log(`load: ${t}`) });
    for (const [label, r] of Object.entries(results)) {
      console.log(`\n## ${label}\n`);
      console.log(loadTable(r.loads).join('\n'));
      console.log(`\n${JSON.stringify(r.summary)}`);
      console.log(`\nwaterfall (slow 4G, index.html#slerp):\n${waterfallTable(r.loads.slow4g.index.slerp?.waterfall ?? []).join('\n')}`);
    }
    if (outFile) fs.writeFileSync(outFile, `${JSON.stringify(results, null, 2)}\n`);
  } finally {
    await browser.close().catch(() => {});
  }
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  cli().catch((err) => {
    console.error(`load: ${err.message}`);
    process.exit(1);
  });
}
