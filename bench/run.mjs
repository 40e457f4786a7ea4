// `make bench`: the batch kernels against the JS libraries in headless Chromium, native glam,
// the playground's scenes (one frame each), start-up, and the budgets of issue 5.
// Writes bench/results.json (full data plus a `summary`) and bench/results.md (the table).
//
// Steps: production builds of the page, alone and with the benchmark page (vite build to
// temporary folders, served by vite preview); bench.html, which loads one WASM module and runs each
// workload of web/lib/bench-suite.js on request; each scene of index.html for its shown frames
// (bench/frames.mjs: driven by requestAnimationFrame, each frame timed to the end of its drawing);
// cold loads of the built page as a visitor meets them (bench/load.mjs: every scene as
// index.html and as embed.html, served with gzip, unthrottled and with Lighthouse's mobile
// throttling; first frame, bytes before it, the request waterfall); the sizes of the .wasm and
// the JS; bench/native.json from `cargo bench --bench native` (run by the Makefile first).
// `node bench/run.mjs --quick` runs a much smaller version (for trying the script out);
// `--readme-only` re-renders the tables from the last bench/results.json.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { execSync } from 'node:child_process';

import { buildDist, launchBrowser, repoDir, startPreview, webDir, checkPackage } from '../tests/e2e/server.mjs';
import { PAGES, SLOW4G, loadTable, measureBuilds, waterfallTable } from './load.mjs';
import { MOVING, measureFrames } from './frames.mjs';

const quick = process.argv.includes('--quick');
const benchDir = path.join(repoDir, 'bench');
const say = (text) => console.log(`bench: ${text}`);

const SIZES = quick ? [64, 4096] : [64, 4096, 1_000_000];
const KINDS = ['product', 'rotate', 'slerp', 'nlerp', 'matrix'];
const CROSSOVER_SIZES = [1, 2, 4, 8, 16, 32, 64, 128, 256, 1024];
const CROSSOVER_PEERS = ['wasm-views', 'wasm-views-soa', 'js-plain', 'js-plain-soa', 'three-flat', 'three-objects', 'gl-matrix'];
const BUDGET = { speedup: 5, overNative: 2, wasmGzip: 65_536, firstFrameMs: 200, firstFrameSlow4gMs: 1500, wasmFirstGzip: 65_536, frameP95Ms: 4 };
// Cold loads per scene and page: the median of 3 unthrottled loads, and 1 throttled load (each
// takes about 3 s, and the network part of it varies little), to keep `make bench` near 6 min.
const LOAD_REPS = quick ? { unthrottled: 1, slow4g: 1 } : { unthrottled: 3, slow4g: 1 };
// What the loads were before issue 12 (the same bench/load.mjs on the build before it): the
// bytes before the first frame must go down for every scene.
// Frame p95 of each scene before issue 12 (ms; `frame()` called 50 times back to back per
// sample, as the benchmark measured then: bench/results.json of 2026-12-18T14:12).
const FRAMES_BEFORE = { complex: 2.93, algebra: 2.88, 'axis-angle': 3.04, conventions: 2.58, slerp: 5.32, gimbal: 4.15, 'pros-cons': 2.22, calculator: 2.88, benchmark: 1.3 };
const LOAD_BASELINE = JSON.parse(fs.readFileSync(path.join(repoDir, 'bench', 'load-baseline.json'), 'utf8'));

const gzip = (buf) => zlib.gzipSync(buf, { level: 9 }).length;
const fileSize = (file) => {
  const buf = fs.readFileSync(file);
  return { bytes: buf.length, gzip_bytes: gzip(buf) };
};
const median = (values) => {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
};
const percentile = (values, p) => {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
};

function machine() {
  let model = 'unknown';
  let mhz = null;
  try {
    const lscpu = execSync('lscpu', { encoding: 'utf8' });
    model = lscpu.match(/Model name:\s*(.+)/)?.[1]?.trim() ?? model;
  } catch {
    /* no lscpu */
  }
  try {
    const info = fs.readFileSync('/proc/cpuinfo', 'utf8');
    mhz = Number(info.match(/cpu MHz\s*:\s*([\d.]+)/)?.[1]) || null;
  } catch {
    /* not Linux */
  }
  return { cpu: model, cores: os.cpus().length, mhz, memory_gib: Math.round(os.totalmem() / 2 ** 30), platform: `${os.type()} ${os.release()}`, node: process.version, load_average: os.loadavg() };
}

async function buildWithBenchPage(outDir) {
  // Added to the inputs of vite.config.js (merged).
  await buildDist(outDir, { build: { rolldownOptions: { input: { bench: path.join(webDir, 'bench.html') } } } });
}

/** The JS a visitor of index.html loads before the first frame: the entry and its preloads. */
function startupJs(outDir) {
  const html = fs.readFileSync(path.join(outDir, 'index.html'), 'utf8');
  const files = [...html.matchAll(/(?:src|href)="\.\/(assets\/[^"]+\.js)"/g)].map((m) => m[1]);
  const all = fs.readdirSync(path.join(outDir, 'assets')).filter((f) => f.endsWith('.js'));
  const sizes = files.map((f) => ({ file: f, ...fileSize(path.join(outDir, f)) }));
  const lazy = all.filter((f) => !files.includes(`assets/${f}`)).map((f) => ({ file: `assets/${f}`, ...fileSize(path.join(outDir, 'assets', f)) }));
  const sum = (list, key) => list.reduce((s, x) => s + x[key], 0);
  return { files: sizes, bytes: sum(sizes, 'bytes'), gzip_bytes: sum(sizes, 'gzip_bytes'), lazy_chunks: lazy };
}

async function openReady(browser, url, initScript) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (err) => problems.push(err.message));
  page.on('console', (msg) => msg.type() === 'error' && problems.push(msg.text()));
  if (initScript) await page.addInitScript(initScript);
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, { timeout: 60_000 });
  return { context, page, problems };
}

/** Each scene's shown frames (bench/frames.mjs), from loads of index.html#<scene>. */
async function sceneMeasurements(browser, url) {
  const { context, page } = await openReady(browser, url);
  const ids = await page.evaluate(() => window.__qp.scenes);
  await context.close();
  return measureFrames(browser, url, { scenes: ids, frames: quick ? 120 : 600, warm: quick ? 20 : 60, say });
}

function nativeResults() {
  const file = path.join(benchDir, 'native.json');
  if (!fs.existsSync(file)) throw new Error(`${file} is missing: run \`cargo bench --bench native -- --json bench/native.json\` first (make bench does)`);
  return JSON.parse(fs.readFileSync(file, 'utf8'));
}

const NATIVE_OF = { 'wasm-views': 'native-batch', 'wasm-views-soa': 'native-batch-soa' };

/** The headline figures of one workload. */
function headline(workload, native) {
  const ok = workload.results.filter((r) => r.check.ok);
  const best = (family) => ok.filter((r) => r.family === family).reduce((b, r) => (!b || r.ns_per_item.median < b.ns_per_item.median ? r : b), null);
  const js = best('js');
  const wasm = best('wasm');
  const nativeId = NATIVE_OF[wasm?.id];
  const nat = native.results.find((r) => r.kind === workload.kind && r.n === workload.n && r.id === nativeId);
  return {
    fastest_js: js && { id: js.id, label: js.label, ns: js.ns_per_item.median },
    fastest_wasm: wasm && { id: wasm.id, label: wasm.label, ns: wasm.ns_per_item.median },
    speedup_vs_fastest_js: js && wasm ? js.ns_per_item.median / wasm.ns_per_item.median : null,
    native: nat && { id: nat.id, ns: nat.ns_per_item.median },
    wasm_over_native: nat && wasm ? wasm.ns_per_item.median / nat.ns_per_item.median : null,
  };
}

function budgetLine(name, value, limit, better) {
  const pass = better === 'higher' ? value >= limit : value <= limit;
  const factor = better === 'higher' ? value / limit : limit / value;
  const margin = pass ? `meets it with ${((factor - 1) * 100).toFixed(0)} % to spare` : `misses by ${(1 / factor).toFixed(2)}x`;
  return { name, value, limit, better, pass, margin };
}

const fmt = (x, digits = 2) => (x === null || x === undefined || Number.isNaN(x) ? 'n/a' : Number(x).toFixed(digits));

function markdown(results) {
  const { summary, budgets, machine: m, ceiling } = results;
  const lines = [];
  lines.push(`# Benchmark: batch kernels against the JS libraries`, '');
  lines.push(`Run ${results.date} on ${m.cpu}, ${m.cores} cores at ${m.mhz ?? '?'} MHz, ${m.memory_gib} GiB, ${m.platform}; ${results.browser}; load average at the start ${m.load_average.map((x) => x.toFixed(1)).join(' ')} (the machine is shared, so absolute times are noisy: read the ratios, which come from one run with the peers interleaved).`, '');
  lines.push('## Headline (summary)', '');
  lines.push('| key | value |', '|---|---|');
  for (const [k, v] of Object.entries(summary)) lines.push(`| \`${k}\` | ${typeof v === 'number' ? fmt(v, k.endsWith('bytes') ? 0 : 2) : v} |`);
  lines.push('', '## Budgets', '');
  lines.push('| budget | value | limit | result |', '|---|---|---|---|');
  for (const b of budgets) lines.push(`| ${b.name} | ${fmt(b.value, b.name.includes('bytes') ? 0 : 2)} | ${b.better === 'higher' ? '>=' : '<='} ${b.limit} | ${b.pass ? 'PASS' : 'FAIL'}: ${b.margin} |`);
  lines.push('', `Arithmetic ceiling (computed, not measured): ${ceiling.note}`, '');
  lines.push('| workload | flops per item | ceiling ns per item |', '|---|---|---|');
  for (const [k, c] of Object.entries(ceiling.per_item)) lines.push(`| ${k} | ${c.flops} | ${fmt(c.ns, 3)} |`);
  lines.push('', '## Workloads', '');
  lines.push('Speed-up = time of the fastest JS peer / time of this peer (higher is faster); ns per item is the median over rounds, spread p25-p75. "check" is the largest difference from the f64 reference.', '');
  for (const w of results.workloads) {
    const h = w.headline;
    lines.push(`### ${w.kind}, N = ${w.n.toLocaleString('en')}`, '');
    lines.push(`Fastest JS: ${h.fastest_js?.label ?? 'n/a'}; fastest WASM: ${h.fastest_wasm?.label ?? 'n/a'}, ${fmt(h.speedup_vs_fastest_js)}x the fastest JS${h.native ? `; native ${h.native.id} ${fmt(h.native.ns, 3)} ns, WASM/native ${fmt(h.wasm_over_native)}` : ''}.`, '');
    lines.push('| peer | speed-up vs fastest JS | ns per item | spread | check |', '|---|---|---|---|---|');
    const jsBest = h.fastest_js?.ns;
    for (const r of [...w.results].sort((a, b) => a.ns_per_item.median - b.ns_per_item.median)) {
      const s = r.ns_per_item;
      lines.push(`| ${r.label} (${r.family}) | ${jsBest ? fmt(jsBest / s.median) : 'n/a'}x | ${fmt(s.median, 3)} | ${fmt(s.p25, 3)}-${fmt(s.p75, 3)} | ${r.check.ok ? 'ok' : 'FAILED'} ${r.check.max_diff.toExponential(1)} |`);
    }
    lines.push('');
  }
  lines.push('## One product per call, and where batching wins', '');
  lines.push(`The smallest N at which one batch call through the views beats the fastest JS peer per item: **${results.crossover.batching_wins_from_n ?? 'not within the sizes tried'}**.`, '');
  lines.push('| N | fastest WASM batch ns/item | fastest JS ns/item | WASM / JS |', '|---|---|---|---|');
  for (const c of results.crossover.points) lines.push(`| ${c.n} | ${fmt(c.wasm_ns, 3)} (${c.wasm_id}) | ${fmt(c.js_ns, 3)} (${c.js_id}) | ${fmt(c.wasm_ns / c.js_ns)} |`);
  lines.push('', '## Native (Rust, glam on SSE2)', '');
  lines.push('| workload | N | variant | ns per item |', '|---|---|---|---|');
  for (const r of results.native.results) lines.push(`| ${r.kind} | ${r.n.toLocaleString('en')} | ${r.id} | ${fmt(r.ns_per_item.median, 3)} |`);
  lines.push('', '## Frames: shown frames of each scene', '');
  lines.push(results.frames_method, '');
  lines.push('| scene | frame median ms | frame p95 ms | main thread median ms | main thread p95 ms | drawing calls p95 ms | interval median ms | interval p95 ms | late frames | frame p95 before (back-to-back `frame()`) ms |', '|---|---|---|---|---|---|---|---|---|---|');
  for (const [id, s] of Object.entries(results.scenes)) lines.push(`| ${id}${MOVING[id] ? ' (moving)' : ''} | ${fmt(s.frame_median_ms)} | ${fmt(s.frame_p95_ms)} | ${fmt(s.cpu_median_ms)} | ${fmt(s.cpu_p95_ms)} | ${fmt(s.script_p95_ms)} | ${fmt(s.interval_median_ms, 1)} | ${fmt(s.interval_p95_ms, 1)} | ${s.late_frames} of ${s.frames} | ${fmt(FRAMES_BEFORE[id])} |`);
  lines.push('', '## Start-up', '');
  lines.push('| scene | first frame ms after navigation (index.html, cold, unthrottled) |', '|---|---|');
  for (const id of Object.keys(results.scenes)) lines.push(`| ${id} | ${fmt(results.loading.loads.unthrottled.index[id]?.first_frame_ms, 1)} |`);
  const st = results.startup;
  lines.push('', `- .wasm: ${st.wasm.bytes} bytes, ${st.wasm.gzip_bytes} gzipped; wasm-bindgen JS glue ${st.glue.bytes} bytes, ${st.glue.gzip_bytes} gzipped.`);
  lines.push(`- JS loaded before the first frame (built page): ${st.page_js.bytes} bytes, ${st.page_js.gzip_bytes} gzipped; the benchmark's peer libraries are lazy chunks (${st.page_js.lazy_chunks.length}), loaded only by the Benchmark scene.`);
  lines.push(`- Compile ${fmt(st.compile_ms)} ms, instantiate ${fmt(st.instantiate_ms)} ms (bench page, WebAssembly.compile of the fetched bytes, then initSync).`);
  lines.push(...loadingMarkdown(results.loading));
  return `${lines.join('\n')}\n`;
}

/** The loading section of results.md (and of the README): the table, the waterfalls. */
function loadingMarkdown(loading) {
  const { loads, baseline } = loading;
  const lines = ['', '## Loading: cold loads of dist/ served with gzip', ''];
  lines.push(loading.method, '');
  lines.push(...loadTable(loads).map((l, i) => (i === 0 ? `${l} before issue 12: bytes | first frame ms | slow 4G first frame ms |` : i === 1 ? `${l}---|---|---|` : l)).map((l, i) => {
    if (i < 2) return l;
    const [, page, scene] = l.split('|').map((x) => x.trim());
    const b = baseline.loads[page === 'index.html' ? 'index' : 'embed']?.[scene];
    return `${l} ${b?.bytes_before_first_frame ?? 'n/a'} | ${fmt(b?.first_frame_ms, 0)} | ${fmt(b?.first_frame_slow4g_ms, 0)} |`;
  }));
  lines.push('', `Baseline: ${baseline.note}`);
  for (const kind of PAGES) {
    const w = loads.slow4g[kind].slerp?.waterfall;
    if (!w) continue;
    lines.push('', `### Waterfall: ${kind === 'index' ? 'index.html#slerp' : 'embed.html?scene=slerp'}, slow 4G (one load; ms from navigation start; "started by" is the request that asked for it)`, '');
    lines.push(...waterfallTable(w));
  }
  return lines;
}

/**
 * Puts the latest headline tables between the README's `<!-- bench:begin -->` and
 * `<!-- bench:end -->` markers (the machine, the summary, the budgets, product and rotate at
 * N = 4096, and where batching wins); the full tables are in bench/results.md.
 */
function updateReadme(results) {
  const file = path.join(repoDir, 'README.md');
  const text = fs.readFileSync(file, 'utf8');
  const begin = '<!-- bench:begin -->';
  const end = '<!-- bench:end -->';
  if (!text.includes(begin) || !text.includes(end)) return;
  const md = markdown(results).split('\n');
  const section = (title) => {
    const start = md.findIndex((l) => l === title);
    if (start < 0) return [];
    const stop = md.findIndex((l, i) => i > start && /^#{2,3} /.test(l));
    return md.slice(start + 1, stop < 0 ? md.length : stop);
  };
  const body = [
    md[2],
    '',
    '#### Summary',
    ...section('## Headline (summary)'),
    '#### Budgets',
    ...section('## Budgets'),
    '#### Hamilton product, N = 4096',
    ...section('### product, N = 4,096'),
    '#### Rotate N vectors, N = 4096',
    ...section('### rotate, N = 4,096'),
    '#### One product per call, and where batching wins',
    ...section('## One product per call, and where batching wins'),
    '#### Frames: shown frames of each scene',
    ...section('## Frames: shown frames of each scene'),
    '#### Loading: cold loads of dist/ served with gzip',
    ...section('## Loading: cold loads of dist/ served with gzip'),
  ].join('\n');
  const out = `${text.slice(0, text.indexOf(begin) + begin.length)}\n${body.trim()}\n${text.slice(text.indexOf(end))}`;
  fs.writeFileSync(file, out);
  say('updated the latest results in README.md');
}

async function main() {
  checkPackage();
  // Two builds: the playground as `make build` makes it (for its sizes, first frames and
  // frames), and one with the benchmark page as a second entry (which changes the chunking).
  const outDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qp-bench-'));
  const pageDir = fs.mkdtempSync(path.join(os.tmpdir(), 'qp-page-'));
  say('building the page (vite build) and the page with the benchmark page');
  await buildDist(pageDir);
  await buildWithBenchPage(outDir);
  const preview = await startPreview(outDir);
  const pagePreview = await startPreview(pageDir);
  const browser = await launchBrowser();
  const m = machine();
  try {
    say(`benchmark page: ${preview.url}bench.html`);
    const capacity = Math.max(...SIZES, ...CROSSOVER_SIZES);
    const { context, page, problems } = await openReady(browser, `${preview.url}bench.html?capacity=${capacity}`);
    page.setDefaultTimeout(0);
    const startup = await page.evaluate(() => window.__bench.startup);
    const browserVersion = `Chromium ${browser.version()}`;
    const workloads = [];
    const options = quick ? { warmMs: 30, rounds: 3, sampleMs: 2 } : { warmMs: 150, rounds: 11, sampleMs: 8 };
    for (const n of SIZES) {
      for (const kind of KINDS) {
        const w = await page.evaluate((o) => window.__bench.run(o), { kind, n, ...options });
        workloads.push(w);
        const failed = w.results.filter((r) => !r.check.ok).map((r) => `${r.label} (off by ${r.check.max_diff})`);
        say(`${kind} n=${n}: ${w.results.map((r) => `${r.id} ${r.ns_per_item.median.toFixed(2)}`).join(', ')}${failed.length ? `; FAILED CHECK: ${failed.join(', ')}` : ''}`);
      }
      if (n <= 4096) {
        const w = await page.evaluate((o) => window.__bench.run(o), { kind: 'product-per-call', n, ...options });
        workloads.push(w);
        say(`product-per-call n=${n}: ${w.results.map((r) => `${r.id} ${r.ns_per_item.median.toFixed(1)}`).join(', ')}`);
      }
    }
    const points = [];
    for (const n of CROSSOVER_SIZES) {
      const w = await page.evaluate((o) => window.__bench.run(o), { kind: 'product', n, only: CROSSOVER_PEERS, ...options, warmMs: quick ? 20 : 80, rounds: quick ? 3 : 7 });
      const ok = w.results.filter((r) => r.check.ok);
      const best = (family) => ok.filter((r) => r.family === family).reduce((b, r) => (!b || r.ns_per_item.median < b.ns_per_item.median ? r : b), null);
      const [wasm, js] = [best('wasm'), best('js')];
      points.push({ n, wasm_id: wasm.id, wasm_ns: wasm.ns_per_item.median, js_id: js.id, js_ns: js.ns_per_item.median });
    }
    const wins = points.find((p, i) => points.slice(i).every((q) => q.wasm_ns < q.js_ns));
    if (problems.length) throw new Error(`the benchmark page reported errors: ${problems.join('; ')}`);
    await context.close();

    say('scenes: frame times');
    const scenes = await sceneMeasurements(browser, pagePreview.url);
    say('loading: cold loads of every scene, index.html and embed.html, unthrottled and slow 4G');
    const loading = (await measureBuilds(browser, [{ label: 'dist', dir: pageDir }], { scenes: Object.keys(scenes), reps: LOAD_REPS, say }))['dist'];
    loading.baseline = LOAD_BASELINE;
    loading.reps = LOAD_REPS;
    loading.method = `Each load in a fresh browser context (cold: empty HTTP cache, no service worker), the build served from a sub-folder with gzip -9 by bench/gzip-server.mjs. First frame: navigation start to the first animation frame at which the scene's canvas holds drawn pixels (an init script reads its centre pixel once per frame; resolution 16.7 ms); formula: the first typeset <math> in the scene. Bytes: Resource Timing transferSize (headers + gzipped body) of the document and every request that ended before the first frame. Slow 4G: Lighthouse's mobile profile through the DevTools protocol, ${SLOW4G.rttMs} ms round trip, ${SLOW4G.downloadKbps} kbps down, ${SLOW4G.uploadKbps} kbps up (Network.emulateNetworkConditions), ${SLOW4G.cpuSlowdown}x CPU slowdown (Emulation.setCPUThrottlingRate). Median of ${LOAD_REPS.unthrottled} unthrottled loads and ${LOAD_REPS.slow4g} throttled load(s) per scene and page.`;
    const native = nativeResults();
    for (const w of workloads) w.headline = headline(w, native);

    const wasmFile = path.join(webDir, 'pkg', 'quaternion_playground_bg.wasm');
    const start = {
      wasm: fileSize(wasmFile),
      glue: fileSize(path.join(webDir, 'pkg', 'quaternion_playground.js')),
      // One module per scene (make pkg: web/pkg-scenes/<id>), the .wasm the pages load.
      scene_modules: Object.fromEntries(
        fs.readdirSync(path.join(webDir, 'pkg-scenes')).map((id) => [id, fileSize(path.join(webDir, 'pkg-scenes', id, `${id}_bg.wasm`))]),
      ),
      page_js: startupJs(pageDir),
      compile_ms: startup.compile_ms,
      instantiate_ms: startup.instantiate_ms,
    };
    const largestScene = Object.entries(start.scene_modules).reduce((a, b) => (b[1].gzip_bytes > a[1].gzip_bytes ? b : a));
    const at = (kind, n) => workloads.find((w) => w.kind === kind && w.n === n)?.headline;
    const p4096 = at('product', 4096);
    const r4096 = at('rotate', 4096);
    const worstFrame = Object.entries(scenes).reduce((worst, [id, s]) => (!worst || s.frame_p95_ms > worst[1].frame_p95_ms ? [id, s] : worst), null);
    const L = loading.summary;
    // Bytes before the first frame against the baseline, scene by scene: the largest ratio.
    let bytesRatio = null;
    for (const kind of PAGES) {
      for (const [id, f] of Object.entries(loading.loads.unthrottled[kind])) {
        const before = LOAD_BASELINE.loads[kind]?.[id]?.bytes_before_first_frame;
        if (before && (!bytesRatio || f.bytes_before_first_frame / before > bytesRatio.value)) bytesRatio = { value: f.bytes_before_first_frame / before, scene: id, page: kind, before };
      }
    }
    const where = (x) => `${x.page === 'index' ? 'index.html' : 'embed.html'} ${x.scene}`;
    const summary = {
      product_4096_speedup_vs_fastest_js: p4096.speedup_vs_fastest_js,
      rotate_4096_speedup_vs_fastest_js: r4096.speedup_vs_fastest_js,
      product_4096_wasm_over_native: p4096.wasm_over_native,
      rotate_4096_wasm_over_native: r4096.wasm_over_native,
      wasm_gzip_bytes: start.wasm.gzip_bytes,
      first_frame_ms: L.first_frame_ms.value,
      first_frame_slow4g_ms: L.first_frame_slow4g_ms.value,
      bytes_before_first_frame_gz: L.bytes_before_first_frame_gz.value,
      wasm_first_gzip_bytes: L.wasm_first_gzip_bytes.value,
      frame_p95_ms_worst_scene: worstFrame[1].frame_p95_ms,
      frame_p95_worst_scene: worstFrame[0],
      ...Object.fromEntries(Object.entries(scenes).map(([id, s]) => [`frame_p95_ms_${id.replaceAll('-', '_')}`, s.frame_p95_ms])),
      frame_main_thread_p95_ms_worst_scene: Math.max(...Object.values(scenes).map((s) => s.cpu_p95_ms ?? 0)),
      fastest_js_peer: p4096.fastest_js.id,
    };
    const ghz = (m.mhz ?? 2600) / 1000;
    // Zen cores have 2 FP multiply and 2 FP add pipes, 128 bits (4 f32 lanes) each.
    const flopsPerNs = 4 * 4 * ghz;
    const ceiling = {
      note: `16 flops per cycle (4 SIMD instructions of 4 f32 lanes: the 2 multiply and 2 add pipes of a Zen core) at ${ghz.toFixed(2)} GHz = ${flopsPerNs.toFixed(1)} flops per ns, on one core; memory traffic ignored.`,
      per_item: {
        'product (16 mul + 12 add)': { flops: 28, ns: 28 / flopsPerNs },
        'rotate by R_q (9 mul + 6 add)': { flops: 15, ns: 15 / flopsPerNs },
      },
    };
    const budgets = [
      budgetLine('product N=4096: speed-up vs the fastest JS peer', summary.product_4096_speedup_vs_fastest_js, BUDGET.speedup, 'higher'),
      budgetLine('rotate N=4096: speed-up vs the fastest JS peer', summary.rotate_4096_speedup_vs_fastest_js, BUDGET.speedup, 'higher'),
      budgetLine('product N=4096: WASM time / native glam time', summary.product_4096_wasm_over_native, BUDGET.overNative, 'lower'),
      budgetLine('rotate N=4096: WASM time / native glam time', summary.rotate_4096_wasm_over_native, BUDGET.overNative, 'lower'),
      budgetLine(`largest scene module (.wasm) gzipped, bytes (${largestScene[0]}; the whole JS API, web/pkg, which no page loads: ${summary.wasm_gzip_bytes})`, largestScene[1].gzip_bytes, BUDGET.wasmGzip, 'lower'),
      budgetLine(`first frame after navigation, cold, unthrottled, ms (worst: ${where(L.first_frame_ms)})`, summary.first_frame_ms, BUDGET.firstFrameMs, 'lower'),
      budgetLine(`first frame after navigation, cold, slow 4G and 4x CPU, ms (worst: ${where(L.first_frame_slow4g_ms)})`, summary.first_frame_slow4g_ms, BUDGET.firstFrameSlow4gMs, 'lower'),
      budgetLine(`.wasm fetched before the first frame, gzipped bytes (worst: ${where(L.wasm_first_gzip_bytes)})`, summary.wasm_first_gzip_bytes, BUDGET.wasmFirstGzip, 'lower'),
      ...(bytesRatio ? [budgetLine(`bytes before the first frame (gz) / before issue 12, worst scene (${where(bytesRatio)}: ${summary.bytes_before_first_frame_gz} worst now, ${bytesRatio.before} before)`, bytesRatio.value, 1, 'lower')] : []),
      ...Object.entries(scenes).map(([id, s]) => budgetLine(`frame p95 of ${id}, ms`, s.frame_p95_ms, BUDGET.frameP95Ms, 'lower')),
    ];
    const results = {
      date: new Date().toISOString(),
      quick,
      machine: m,
      browser: browserVersion,
      method:
        'One WASM module per page (bench.html of a production build, served by vite preview). Every peer gets the same f32 data in its own format; warm-up of 150 ms per peer (past V8 tiering); 11 rounds with the peers in a shuffled order, each sample at least 8 ms of whole-batch runs; median and quartiles per item; each peer checked against the f64 scalar API afterwards (failed peers excluded from "fastest"). Native: bench/native.rs, the same method with std::time.',
      summary,
      budgets,
      ceiling,
      workloads,
      crossover: { peers: CROSSOVER_PEERS, points, batching_wins_from_n: wins?.n ?? null },
      native,
      frames_method: `Each scene loaded as index.html#<scene> (reduced motion emulated, so the scene kit's own loop stays paused), in its defaults or, marked "moving", in the state it shows while it plays (${Object.entries(MOVING).map(([id, p]) => `${id}: ${JSON.stringify(p)}`).join('; ')}); then driven by requestAnimationFrame: in each frame the scene's frame() (the update by 1/60 s and the draw) and a read of one canvas pixel, which makes the browser rasterize the queued drawing there and then. Frame: from the start of the frame's callback to the end of its drawing, rasterization included (wall time, performance.now at 0.1 ms); main thread: the same frame's thread time from a DevTools trace (FireAnimationFrame tdur), which the other work on a shared machine does not lengthen; drawing calls: the frame() call alone, before rasterization; interval: from one frame's start to the next (requestAnimationFrame timestamps; 16.7 ms at 60 Hz; late: over 1.5 times the median). ${quick ? 120 : 600} frames after ${quick ? 20 : 60} unmeasured ones per scene.`,
      scenes,
      startup: start,
      loading,
    };
    const failedChecks = workloads.flatMap((w) => w.results.filter((r) => !r.check.ok && r.family === 'wasm').map((r) => `${w.kind} n=${w.n} ${r.label}`));
    fs.writeFileSync(path.join(benchDir, 'results.json'), `${JSON.stringify(results, null, 2)}\n`);
    fs.writeFileSync(path.join(benchDir, 'results.md'), markdown(results));
    say('wrote bench/results.json and bench/results.md');
    if (!quick) updateReadme(results);
    for (const [k, v] of Object.entries(summary)) say(`summary ${k} = ${typeof v === 'number' ? v.toFixed(3) : v}`);
    for (const b of budgets) say(`budget ${b.pass ? 'PASS' : 'FAIL'} ${b.name}: ${typeof b.value === 'number' ? b.value.toFixed(2) : b.value} (limit ${b.limit}): ${b.margin}`);
    if (failedChecks.length) {
      console.error(`bench: a WASM kernel gave wrong results: ${failedChecks.join(', ')}`);
      process.exitCode = 1;
    }
  } finally {
    await browser.close().catch(() => {});
    await preview.close().catch(() => {});
    await pagePreview.close().catch(() => {});
    fs.rmSync(outDir, { recursive: true, force: true });
    fs.rmSync(pageDir, { recursive: true, force: true });
  }
}

if (process.argv.includes('--readme-only')) {
  // Re-render bench/results.md and the README's tables from the last bench/results.json.
  const results = JSON.parse(fs.readFileSync(path.join(benchDir, 'results.json'), 'utf8'));
  fs.writeFileSync(path.join(benchDir, 'results.md'), markdown(results));
  updateReadme(results);
} else main().catch((err) => {
  console.error(err);
  process.exit(1);
});
