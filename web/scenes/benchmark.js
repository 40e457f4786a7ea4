// The benchmark: "why WebAssembly?", measured in the student's own browser. Runs the Hamilton
// product of N pairs and the rotation of N vectors through the core's batch kernels (views into
// WASM memory, and copied slices) and through gl-matrix, three.js, Quaternion.js and a plain JS
// loop, on the same data, and draws the bars (BenchmarkScene). The peer libraries are loaded
// with import() on the first run, so the playground does not load them otherwise. `make bench`
// runs the full version of the same comparison (bench/run.mjs). The N chosen is the core's
// state; the measurements are shown, not kept in links.
import { coreOf } from '../lib/scene-modules.js';
import { defineScene, param } from '../lib/scene-kit.js';
import { el, errorText, setText } from '../lib/dom.js';
import { button } from '../lib/fields.js';
import { readoutRow } from '../lib/layout.js';
import { renderFormula } from '../lib/formula.js';

/** This scene's WebAssembly module (started by the shell before it mounts the scene). */
const core = coreOf('benchmark');

const SIZES = ['64', '4096', '65536'];
const WORKLOADS = [
  { kind: 'product', title: 'Hamilton product of N pairs' },
  { kind: 'rotate', title: 'Rotate N vectors by one quaternion' },
];
const PEERS = [
  ['WASM views', true],
  ['WASM views (SoA)', true],
  ['WASM slices', true],
  ['plain JS loop', false],
  ['gl-matrix', false],
  ['three.js objects', false],
  ['three.js flat arrays', false],
  ['Quaternion.js', false],
];
/** A quick run: the student waits a few seconds, not a minute. */
const QUICK = { warmMs: 60, rounds: 5, sampleMs: 4 };
const pause = () => new Promise((resolve) => setTimeout(resolve, 0));
const label = (n) => Number(n).toLocaleString('en');

/** The N picker, the Run button, its status, and the run itself. */
function setup(kit) {
  const { ui, scene, apply } = kit;
  renderFormula(ui.formula, String.raw`\text{speed-up} = \frac{t_{\text{fastest JS}}}{t}, \qquad pq:\ 16\times,\ 12+`);
  let running = false;
  let cancelled = false;
  let views = null;
  let shownN = null;
  let lastResults = null;
  const radios = SIZES.map((n) =>
    el('input', {
      type: 'radio',
      name: 'bench-n',
      value: n,
      dataset: { field: `bench-n-${n}` },
      onchange: () => {
        if (running) return;
        apply({ n });
        kit.refresh();
      },
    }),
  );
  const sizeGroup = el('fieldset', { class: 'bench-sizes' }, el('legend', {}, 'N, items per call'), radios.map((r) => el('label', { class: 'bench-size' }, r, ` ${label(r.value)}`)));
  const runButton = button('Run the comparison', () => run(), { dataset: { action: 'run-benchmark' }, class: 'bench-run' });
  const status = el('p', { class: 'bench-status', role: 'status', dataset: { readout: 'benchmark status' } }, 'Not run yet. A run takes a few seconds.');
  ui.controls.append(sizeGroup, el('div', { class: 'buttons' }, runButton), status);
  const out = Object.fromEntries(WORKLOADS.map((w) => [w.kind, readoutRow(ui.readout, w.title)]));

  /** The empty chart for N: every peer's track, not measured yet. */
  function pending(n) {
    scene.clear();
    for (const w of WORKLOADS) {
      scene.addGroup(`${w.title}, N = ${label(n)}`);
      for (const [name, wasm] of PEERS) scene.addPending(name, wasm);
    }
    scene.draw();
  }

  async function run() {
    if (running) return;
    running = true;
    runButton.disabled = true;
    status.dataset.state = 'running';
    const size = Number(scene.state().n);
    try {
      setText(status, 'Loading gl-matrix, three.js and Quaternion.js …');
      const suite = await import('../lib/bench-suite.js');
      const libs = await suite.loadPeers();
      if (cancelled) return;
      if (!views || views.capacity < size) {
        views?.free();
        views = new suite.BatchViews(core, size);
      }
      const results = [];
      for (const w of WORKLOADS) {
        setText(status, `Measuring: ${w.title.toLowerCase()}, N = ${label(size)} …`);
        await pause(); // let the page paint the status between workloads
        if (cancelled) return;
        results.push({ ...w, ...suite.runWorkload({ core, libs, views, kind: w.kind, n: size, ...QUICK }) });
      }
      if (cancelled) return;
      scene.clear();
      for (const w of results) {
        scene.addGroup(`${w.title}, N = ${label(size)}`);
        for (const r of w.results) scene.addBar(r.label, r.ns_per_item.median, r.family === 'wasm', r.check.ok);
        const best = suite.fastest(w);
        const speedup = best.js && best.wasm ? best.js.ns_per_item.median / best.wasm.ns_per_item.median : NaN;
        setText(out[w.kind], `${speedup.toFixed(1)}x: ${best.wasm?.label} ${best.wasm?.ns_per_item.median.toFixed(2)} ns per item, ${best.js?.label} ${best.js?.ns_per_item.median.toFixed(2)} ns`);
      }
      scene.draw();
      lastResults = results;
      const failed = results.flatMap((w) => w.results.filter((r) => !r.check.ok).map((r) => r.label));
      setText(status, failed.length ? `Done, but these gave wrong results: ${failed.join(', ')}.` : 'Done: every result matched the f64 reference. Run again to see the noise.');
      status.dataset.state = 'done';
    } catch (err) {
      setText(status, `The comparison stopped: ${errorText(err)}`);
      status.dataset.state = 'failed';
    } finally {
      running = false;
      runButton.disabled = false;
    }
  }

  return {
    show(state) {
      for (const r of radios) r.checked = r.value === state.n;
      // A new N clears the chart (a link never starts a run); a run keeps its N.
      if (state.n !== shownN && !running) {
        shownN = state.n;
        pending(state.n);
      }
    },
    /** The last run's workloads (for the end-to-end test), or null. */
    expose: {
      get results() {
        return lastResults;
      },
    },
    destroy() {
      cancelled = true;
      views?.free();
      views = null;
    },
  };
}

export default defineScene({
  id: 'benchmark',
  title: 'Benchmark',
  heading: 'Benchmark: WebAssembly against the JS libraries',
  summary: 'WASM batch kernels against gl-matrix, three.js and plain JS, in this browser',
  intro:
    'Why WebAssembly? Measure it here. Each bar is one way to compute the same N products or rotations: the core’s f32 batch kernels (amber; SIMD, data in WASM memory) or a JavaScript library (blue). Longer is faster; the number is the time per item and the speed-up against the fastest JS library. Every result is checked against the exact f64 formulas; a wrong one would be red.',
  canvasLabel:
    'Horizontal bar chart: for each workload, one bar per implementation, as long as its speed relative to the fastest, with its time per item in nanoseconds and its speed-up against the fastest JavaScript library.',
  coreClass: 'BenchmarkScene',
  /** The N chosen. A link never starts a run by itself. */
  params: { n: param.choice(SIZES, { label: 'N, items per call' }) },
  drag: false,
  setup,
});
