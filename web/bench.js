// The benchmark page (bench.html), driven by bench/run.mjs: it compiles and instantiates the
// WASM core once (timing both), loads the JS peer libraries, and exposes
// `window.__bench.run({ kind, n, ... })`, which runs one workload of lib/bench-suite.js.
import { initSync } from './pkg/quaternion_playground.js';
import * as core from './pkg/quaternion_playground.js';
import { BatchViews, fastest, loadPeers, runWorkload } from './lib/bench-suite.js';

const log = document.getElementById('log');
const say = (text) => {
  log.textContent += `${text}\n`;
};

async function main() {
  const url = new URL('./pkg/quaternion_playground_bg.wasm', import.meta.url);
  const bytes = await (await fetch(url)).arrayBuffer();
  const t0 = performance.now();
  const module = await WebAssembly.compile(bytes);
  const t1 = performance.now();
  initSync({ module });
  const t2 = performance.now();
  const libs = await loadPeers();
  const capacity = Number(new URLSearchParams(location.search).get('capacity') ?? 1_000_000);
  const views = new BatchViews(core, capacity);
  const startup = { wasm_bytes: bytes.byteLength, compile_ms: t1 - t0, instantiate_ms: t2 - t1 };
  say(`compiled ${bytes.byteLength} bytes in ${startup.compile_ms.toFixed(2)} ms, instantiated in ${startup.instantiate_ms.toFixed(2)} ms`);
  window.__bench = {
    startup,
    userAgent: navigator.userAgent,
    run(options) {
      const workload = runWorkload({ core, libs, views, ...options });
      const best = fastest(workload);
      say(`${options.kind} n=${options.n}: fastest JS ${best.js?.label} ${best.js?.ns_per_item.median.toFixed(2)} ns, fastest WASM ${best.wasm?.label} ${best.wasm?.ns_per_item.median.toFixed(2)} ns`);
      return workload;
    },
  };
  document.documentElement.dataset.ready = 'true';
}

main().catch((err) => {
  say(`the benchmark page could not start: ${err?.stack ?? err}`);
  console.error(err);
});
