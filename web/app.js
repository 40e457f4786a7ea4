// Quaternion Playground: the shell. Loads the WASM core, lists the scenes in the lecture's
// order, mounts the one named in the address (index.html#slerp, or with its state,
// index.html#slerp?v=1&t=0.3&...: see lib/state.js), keeps the address in step with the
// scene's state, keeps each scene's state while you page away and back, and steps through the
// scenes like slides (the presenter's keys: lib/presenter.js). Each scene's WebAssembly module is
// fetched when the scene is first shown.
import { loadSceneCore, sceneCore, sceneMemoryBytes } from './lib/scene-modules.js';
import { el, errorText } from './lib/dom.js';
import { loadFailure } from './lib/load-core.js';
import { quote, describeParams, SETTING_PARAMS } from './lib/state.js';
import { presenter } from './lib/presenter.js';
import { createSettings } from './lib/settings.js';
import { hostScene } from './lib/host.js';
import { SCENES } from './scenes/index.js';
import { formulasTypeset } from './lib/formula.js';
import { startOffline } from './lib/offline.js';
import { createTourPlayer, parseTourHash } from './lib/tour-player.js';

const nav = document.getElementById('scene-nav');
const root = document.getElementById('scene-root');
const status = document.getElementById('app-status');

const settings = createSettings({ persist: true });
let current = null; // { scene, host, instance }
/** Each scene's own link parameters when it was left (not the settings): shown again on return. */
const left = new Map();

/** The scene id and the link parameters of the address: `#slerp?v=1&t=0.3`. */
function parseHash() {
  const hash = location.hash.replace(/^#/, '');
  const at = hash.indexOf('?');
  let id = at < 0 ? hash : hash.slice(0, at);
  try {
    id = decodeURIComponent(id);
  } catch {
    // a broken %-escape: shown as typed
  }
  return { id, query: at < 0 ? null : hash.slice(at + 1) };
}

let wanted = null; // the scene asked for last (its module may still be loading)

/** Starts the scene's WebAssembly module (once), then shows the scene, unless another was asked for meanwhile. */
async function mount(scene, query) {
  wanted = scene;
  try {
    await loadSceneCore(scene.id);
  } catch (err) {
    if (wanted !== scene) return;
    // What failed and the fix (a LoadError says both: lib/load-core.js).
    root.replaceChildren(loadFailure(err));
    console.error(err);
    return;
  }
  if (wanted === scene) show(scene, query);
}

function show(scene, query) {
  if (current?.scene === scene) {
    // The same scene with another state (a pasted link, Back): show it.
    if (query !== null && current.host && query !== current.host.link()) current.host.load(new URLSearchParams(query));
    return;
  }
  if (current) {
    try {
      if (current.host) left.set(current.scene.id, ownParams(current.host.link()));
      current.host?.unmount();
    } catch (err) {
      console.error(err);
    }
  }
  current = { scene, host: null, instance: null };
  for (const link of nav.querySelectorAll('a')) {
    if (link.dataset.scene === scene.id) link.setAttribute('aria-current', 'page');
    else link.removeAttribute('aria-current');
  }
  document.title = `${scene.title} · Quaternion Playground`;
  root.dataset.scene = scene.id;
  try {
    const host = hostScene(root, scene, {
      core: sceneCore(scene.id),
      settings,
      share: { base: new URL('.', location.href).href },
      // In a tour the address stays the step's (#tour/NAME/STEP): the tour resets what the audience changed.
      onChange: (link) => tour.active || history.replaceState(null, '', `#${scene.id}?${link}`),
    });
    window.scrollTo(0, 0); // every scene opens at its top
    current.host = host;
    current.instance = host.instance;
    if (query !== null) host.load(new URLSearchParams(query));
    else if (left.has(scene.id)) {
      // Back to a scene left earlier: its state then (until Reset or a new link).
      host.update(new URLSearchParams(left.get(scene.id)));
      if (!tour.active) history.replaceState(null, '', `#${scene.id}?${host.link()}`);
    }
  } catch (err) {
    root.replaceChildren(el('p', { class: 'message has-message', role: 'alert' }, `This scene could not start: ${errorText(err)}`));
    console.error(err);
  }
}

/** The tour player (lib/tour-player.js): `#tour/NAME/STEP` shows a step of a tour. */
const tour = createTourPlayer({
  scenes: SCENES,
  settings,
  root,
  status,
  /** Mounts scene `id` for a tour step; resolves to its host (null if another was asked for meanwhile). */
  showScene: async (id) => {
    const scene = SCENES.find((s) => s.id === id);
    await mount(scene, null);
    if (current?.scene !== scene || !current.host) return null;
    current.host.root ??= root;
    return current.host;
  },
  /** The tour shows its messages or the presenter view in place of the scene: unmount it. */
  release: () => {
    try {
      current?.host?.unmount();
    } catch (err) {
      console.error(err);
    }
    current = null;
    wanted = null;
  },
});

function route() {
  const { id, query } = parseHash();
  if (id === 'tour' || id.startsWith('tour/')) {
    const t = parseTourHash(id, query);
    return tour.open(t.name, t.step, { presenter: t.presenter, pairs: t.pairs });
  }
  if (tour.active) tour.stop();
  const scene = SCENES.find((s) => s.id === id) ?? null;
  if (scene) {
    status.textContent = '';
    return mount(scene, query);
  }
  if (id) status.textContent = `There is no scene ${quote(id)}; showing the first one.`;
  return mount(SCENES[0], null);
}

/** A link without the settings (they belong to the page, not to the scene left). */
function ownParams(link) {
  const params = new URLSearchParams(link);
  for (const name of Object.keys(SETTING_PARAMS)) params.delete(name);
  return params.toString();
}

function step(delta) {
  // In a tour the keys (PageDown/PageUp, the arrows, a clicker) step the tour instead.
  if (tour.step(delta)) return;
  const index = SCENES.indexOf(current?.scene ?? SCENES[0]);
  const next = SCENES[Math.min(SCENES.length - 1, Math.max(0, index + delta))];
  if (next && next !== current?.scene) {
    location.hash = next.id;
    // At once, not on the later hashchange event (which then finds the scene mounted).
    route().then(() => /** @type {HTMLElement | null} */ (root.querySelector('.scene-title'))?.focus({ preventScroll: true }));
  }
}

async function main() {
  nav.replaceChildren(
    el(
      'ol',
      {},
      SCENES.map((scene, i) => el('li', {}, el('a', { href: `#${scene.id}`, dataset: { scene: scene.id } }, el('span', { class: 'nav-number' }, `${i + 1}`), el('span', { class: 'nav-title' }, scene.title)))),
    ),
  );
  presenter({ settings, step, scene: () => current?.instance ?? null });
  window.addEventListener('hashchange', route);
  await route();
  // For the end-to-end tests: which scene is mounted, and how much memory the WASM core uses.
  window.__qp = {
    scenes: SCENES.map((s) => s.id),
    get scene() {
      return current?.scene.id ?? null;
    },
    get instance() {
      return current?.instance ?? null;
    },
    get host() {
      return current?.host ?? null;
    },
    memoryBytes: () => sceneMemoryBytes(current?.scene.id),
    /** The link parameters of scene `id`, as plain data. */
    describe: (id) => describeParams(SCENES.find((s) => s.id === id)),
    /** The core's defaults of a scene (its class's `defaults()`), as the kit reads them. */
    defaults: (id) => SCENES.find((s) => s.id === id)?.defaults(),
    /** The tour shown (`{ name, step, steps, presenter, settled }`), or null. */
    get tour() {
      return tour.info;
    },
  };
  // Ready once the formulas (KaTeX, loaded after the first frame) are typeset too.
  await formulasTypeset();
  document.documentElement.dataset.ready = 'true';
  startOffline();
}

main().catch((err) => {
  status.textContent = `The WebAssembly core could not start: ${errorText(err)}`;
  console.error(err);
});
