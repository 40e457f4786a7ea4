// The WebAssembly of each scene: a module of its own (web/pkg-scenes/<id>/, which `make pkg`
// builds with only that scene's class and what its page uses: README, "Loading"). A page
// fetches and starts the module of the scene it shows, and another scene's module only when
// that scene is shown. web/pkg, the whole JS API, is for scripts and tests; the pages do not
// load it.
//
//   await loadSceneCore('slerp');   // fetches, compiles and starts slerp's module once
//   sceneCore('slerp').SlerpScene   // the started module (throws if it is not started yet)

import { startWasm, scriptFailure } from './load-core.js';

/**
 * The modules by scene id: the script (a dynamic import each, so each is a chunk) and its .wasm
 * (its hashed name in the build), fetched by load-core.js, which says why when it fails.
 */
const MODULES = {
  complex: [() => import('../pkg-scenes/complex/complex.js'), new URL('../pkg-scenes/complex/complex_bg.wasm', import.meta.url).href],
  algebra: [() => import('../pkg-scenes/algebra/algebra.js'), new URL('../pkg-scenes/algebra/algebra_bg.wasm', import.meta.url).href],
  'axis-angle': [() => import('../pkg-scenes/axis-angle/axis-angle.js'), new URL('../pkg-scenes/axis-angle/axis-angle_bg.wasm', import.meta.url).href],
  conventions: [() => import('../pkg-scenes/conventions/conventions.js'), new URL('../pkg-scenes/conventions/conventions_bg.wasm', import.meta.url).href],
  slerp: [() => import('../pkg-scenes/slerp/slerp.js'), new URL('../pkg-scenes/slerp/slerp_bg.wasm', import.meta.url).href],
  gimbal: [() => import('../pkg-scenes/gimbal/gimbal.js'), new URL('../pkg-scenes/gimbal/gimbal_bg.wasm', import.meta.url).href],
  'pros-cons': [() => import('../pkg-scenes/pros-cons/pros-cons.js'), new URL('../pkg-scenes/pros-cons/pros-cons_bg.wasm', import.meta.url).href],
  calculator: [() => import('../pkg-scenes/calculator/calculator.js'), new URL('../pkg-scenes/calculator/calculator_bg.wasm', import.meta.url).href],
  exercise: [() => import('../pkg-scenes/exercise/exercise.js'), new URL('../pkg-scenes/exercise/exercise_bg.wasm', import.meta.url).href],
  benchmark: [() => import('../pkg-scenes/benchmark/benchmark.js'), new URL('../pkg-scenes/benchmark/benchmark_bg.wasm', import.meta.url).href],
  hypersphere: [() => import('../pkg-scenes/hypersphere/hypersphere.js'), new URL('../pkg-scenes/hypersphere/hypersphere_bg.wasm', import.meta.url).href],
  // Not a scene: the Conventions page's lab and test-file export, loaded when a panel opens.
  'conventions-lab': [() => import('../pkg-scenes/conventions-lab/conventions-lab.js'), new URL('../pkg-scenes/conventions-lab/conventions-lab_bg.wasm', import.meta.url).href],
};

/** @type {Map<string, Promise<any>>} */
const starting = new Map();
/** @type {Map<string, { core: any, exports: any, notice: string }>} */
const started = new Map();

/**
 * Fetches and starts the module of scene `id` (once per page; several callers share it).
 * Resolves to the module (its classes and functions); rejects with a LoadError (load-core.js)
 * that says why and how to fix it. A failed load (offline, say) is forgotten, so the next call
 * tries again.
 * @param {string} id
 */
export function loadSceneCore(id) {
  let promise = starting.get(id);
  if (!promise) {
    const entry = MODULES[id];
    if (!entry) return Promise.reject(new Error(`there is no WebAssembly module for the scene ${JSON.stringify(id)}`));
    const [load, wasm] = entry;
    promise = load()
      .catch((err) => {
        throw scriptFailure(err);
      })
      .then(async (core) => {
        const { exports, notice } = await startWasm(core.default, wasm);
        started.set(id, { core, exports, notice });
        return core;
      });
    promise.catch(() => starting.delete(id));
    starting.set(id, promise);
  }
  return promise;
}

/**
 * The started module of scene `id`; throws if `loadSceneCore(id)` has not finished.
 * @param {string} id
 */
export function sceneCore(id) {
  const entry = started.get(id);
  if (!entry) throw new Error(`the WebAssembly module of the scene ${JSON.stringify(id)} has not started yet`);
  return entry.core;
}

/** What the server did that works but should be fixed (a wrong Content-Type), or ''. */
export const sceneLoadNotice = (id) => started.get(id)?.notice ?? '';

/** The bytes of WebAssembly memory the started module of scene `id` uses. */
export function sceneMemoryBytes(id) {
  const entry = started.get(id);
  return entry ? entry.exports.memory.buffer.byteLength : 0;
}

/**
 * The module of scene `id` as an object whose properties are read when used, for a scene file
 * that calls its module's functions (`core.evaluate(...)`) after the scene is mounted. A static
 * import of the module would put it into the first chunk of every page.
 * @param {string} id
 * @returns {any}
 */
export const coreOf = (id) => new Proxy({}, { get: (_, name) => sceneCore(id)[name] });
