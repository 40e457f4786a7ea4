// The frame benchmark: shown frames of every scene of the built page, in headless Chromium.
//
// Each scene is loaded as index.html#<scene> with reduced motion emulated (so the scene kit's
// own animation loop stays paused and only this driver draws), put in its moving state
// (MOVING below: the gimbal shows its interpolation, as while it plays), and then driven by
// requestAnimationFrame: in each animation frame the driver calls the scene's `frame()` (the
// update of 1/60 s and the draw, as the kit's loop does while playing) and then reads one pixel
// of the scene's canvas, which makes the browser rasterize the drawing queued on the canvas
// there and then. So each frame's time runs from the start of the frame's callback to the end
// of its drawing, rasterization included (calling `frame()` back to back, as the benchmark did
// before, lets the canvas queue the drawing of many frames and rasterize it in stalls of
// 100-300 ms that land on whichever call happens to fill the queue). The interval from one
// frame's start to the next's (the requestAnimationFrame timestamps) is recorded too: at 60 Hz
// it is 16.7 ms, and a longer one is a frame that was not shown in time. The main thread's own
// time in each frame comes from a DevTools trace (the thread duration of the frame's callback):
// on a shared machine the wall time also counts the time other processes held the core.
//
// As a script: node bench/frames.mjs [--build DIR] [--frames N] [scene ...] builds the page
// (or takes a built DIR) and prints each scene's figures.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

/**
 * What each scene shows while it moves, where its defaults stand still: a patch for its
 * `setState` before the frames are measured (the others are measured in their defaults).
 */
export const MOVING = { gimbal: { interpolate: true, t: 0.35 }, hypersphere: { play: true, t: 0.3 } };

const percentile = (values, p) => {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
};

/** Runs in the page: `frames` animation frames after `warm` unmeasured ones. */
function driveFrames({ frames, warm }) {
  return new Promise((resolve, reject) => {
    const instance = window.__qp.instance;
    const canvas = document.querySelector('#scene-root canvas');
    // The same context the scene draws on (getContext returns it again).
    const ctx = canvas.getContext('2d');
    const work = [];
    const script = [];
    const interval = [];
    let previous = null;
    let n = 0;
    function tick(timestamp) {
      const start = performance.now();
      try {
        if (previous !== null && n > warm) interval.push(timestamp - previous);
        previous = timestamp;
        instance.frame();
        const drawn = performance.now();
        ctx.getImageData(0, 0, 1, 1);
        const end = performance.now();
        if (n >= warm) {
          script.push(drawn - start);
          work.push(end - start);
        }
      } catch (err) {
        reject(err);
        return;
      }
      if (++n < warm + frames) requestAnimationFrame(tick);
      else resolve({ work, script, interval, canvas: [canvas.width, canvas.height] });
    }
    requestAnimationFrame(tick);
  });
}

/** The figures of one scene's frames (ms). */
function figures(r) {
  return {
    frame_median_ms: percentile(r.work, 0.5),
    frame_p95_ms: percentile(r.work, 0.95),
    frame_max_ms: Math.max(...r.work),
    cpu_median_ms: r.cpu.length ? percentile(r.cpu, 0.5) : null,
    cpu_p95_ms: r.cpu.length ? percentile(r.cpu, 0.95) : null,
    script_median_ms: percentile(r.script, 0.5),
    script_p95_ms: percentile(r.script, 0.95),
    interval_median_ms: percentile(r.interval, 0.5),
    interval_p95_ms: percentile(r.interval, 0.95),
    late_frames: r.interval.filter((x) => x > 1.5 * percentile(r.interval, 0.5)).length,
    frames: r.work.length,
    canvas_px: r.canvas,
  };
}

/**
 * Each scene's shown frames, from loads of `url` (a served build) in `browser`: an object
 * scene id -> figures (frame_median_ms, frame_p95_ms, ..., see figures()).
 */
export async function measureFrames(browser, url, { scenes, frames = 600, warm = 60, say = () => {} } = {}) {
  const out = {};
  for (const id of scenes) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, reducedMotion: 'reduce' });
    const page = await context.newPage();
    const problems = [];
    page.on('pageerror', (err) => problems.push(err.message));
    page.on('console', (msg) => msg.type() === 'error' && problems.push(msg.text()));
    await page.goto(`${url}#${id}`, { waitUntil: 'load' });
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, { timeout: 60_000 });
    if (MOVING[id]) {
      const refused = await page.evaluate((patch) => window.__qp.instance.setState(patch), MOVING[id]);
      if (refused.length) throw new Error(`#${id}: the moving state was refused: ${refused.join('; ')}`);
    }
    page.setDefaultTimeout(0);
    // The main thread's own time in each frame (the trace's thread duration of the frame's
    // callback), which the other work on a shared machine does not lengthen.
    await browser.startTracing(page, { categories: ['devtools.timeline'] });
    const r = await page.evaluate(driveFrames, { frames, warm });
    const trace = JSON.parse((await browser.stopTracing()).toString()).traceEvents;
    r.cpu = trace
      .filter((e) => e.name === 'FireAnimationFrame' && e.ph === 'X' && typeof e.tdur === 'number')
      .sort((a, b) => a.ts - b.ts)
      .map((e) => e.tdur / 1000)
      .slice(-frames);
    if (problems.length) throw new Error(`#${id}: ${problems.join('; ')}`);
    await context.close();
    out[id] = figures(r);
    const f = out[id];
    say(`scene ${id}: frame median ${f.frame_median_ms.toFixed(2)} ms, p95 ${f.frame_p95_ms.toFixed(2)} ms (main-thread time median ${f.cpu_median_ms?.toFixed(2)}, p95 ${f.cpu_p95_ms?.toFixed(2)}; drawing calls alone p95 ${f.script_p95_ms.toFixed(2)}); interval median ${f.interval_median_ms.toFixed(1)} ms, p95 ${f.interval_p95_ms.toFixed(1)} ms, ${f.late_frames} late of ${f.frames}`);
  }
  return out;
}

async function main() {
  const { buildDist, launchBrowser, startPreview } = await import('../tests/e2e/server.mjs');
  const args = process.argv.slice(2);
  const opt = (name) => {
    const i = args.indexOf(name);
    return i >= 0 ? args.splice(i, 2)[1] : null;
  };
  const given = opt('--build');
  const frames = Number(opt('--frames') ?? 600);
  const dir = given ?? fs.mkdtempSync(path.join(os.tmpdir(), 'qp-frames-'));
  if (!given) await buildDist(dir);
  const preview = await startPreview(dir);
  const browser = await launchBrowser();
  try {
    let scenes = args;
    if (!scenes.length) {
      const page = await browser.newPage();
      await page.goto(preview.url);
      await page.waitForFunction(() => window.__qp?.scenes);
      scenes = await page.evaluate(() => window.__qp.scenes);
      await page.close();
    }
    await measureFrames(browser, preview.url, { scenes, frames, say: (t) => console.log(`frames: ${t}`) });
  } finally {
    await browser.close().catch(() => {});
    await preview.close().catch(() => {});
    if (!given) fs.rmSync(dir, { recursive: true, force: true });
  }
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  main().catch((err) => {
    console.error(err);
    process.exit(1);
  });
}
