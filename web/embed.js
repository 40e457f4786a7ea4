// One scene in a frame: embed.html?scene=slerp&v=1&t=0.3&... (README, "Embedding").
// Works in a frame sandboxed with `allow-scripts` only: its origin is then "null", so this
// module and the .wasm are cross-origin fetches, which load where the host sends
// Access-Control-Allow-Origin (GitHub Pages does); localStorage and the clipboard may be
// refused, and nothing here needs them.
//
// Host control (optional): with `origins=https://course.example` in the address (a comma-
// separated allow-list), the page answers window.postMessage messages from those origins only:
//   { type: 'quat-playground:set-state', state: { t: 0.5, ... } }  changes the parameters given
//   { type: 'quat-playground:get-state', id }                      answers with
//   { type: 'quat-playground:state', id, scene, state, link, messages }
// and posts { type: 'quat-playground:ready', scene } to them when it has started, and
// { type: 'quat-playground:resize', height } (CSS pixels) whenever the height of its content
// changes, so that the host can size the frame. Every other message is ignored, except
// reveal.js's 'slide:start' and 'slide:stop' from the parent window (lib/deck.js).
//
// `compact=1` shows the picture, the formula and the controls only (no intro, share buttons,
// presets or readout list). If the core cannot load, the frame says why and how to fix it
// (lib/load-core.js; public/embed-check.js when this module itself cannot load). Only this
// scene's WebAssembly module is loaded (lib/scene-modules.js).
import { loadSceneCore, sceneLoadNotice } from './lib/scene-modules.js';
import { createSettings } from './lib/settings.js';
import { hostScene, takeCompact } from './lib/host.js';
import { loadFailure } from './lib/load-core.js';
import { quote } from './lib/state.js';
import { parseOrigins, controlMessage, statePairs } from './lib/messages.js';
import { SCENES } from './scenes/index.js';
import { formulasTypeset } from './lib/formula.js';
import { startOffline } from './lib/offline.js';
import { embedTourStep, tourFailure } from './lib/tour-player.js';
import { followDeck } from './lib/deck.js';

// On a reveal.js slide: pause while the slide is away, PageUp/PageDown page the deck
// (lib/deck.js; README, "In a reveal.js deck"). Before anything awaits, so no message is missed.
followDeck(parseOrigins(new URLSearchParams(location.search).get('origins')).origins);

const root = document.getElementById('scene-root');
const status = document.getElementById('app-status');

/**
 * Posts the height of the page's content to the host's allowed origins, now and whenever it
 * changes (only to those origins, as every other message; none without `origins=`).
 */
function postHeight(origins) {
  if (!origins.length || typeof ResizeObserver !== 'function') return;
  let last = -1;
  const send = () => {
    // The content's height, not the frame's: the page's own box has no minimum height.
    const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    for (const origin of origins) {
      try {
        window.parent.postMessage({ type: 'quat-playground:resize', height }, origin);
      } catch {
        // not framed by that origin: the message is dropped
      }
    }
  };
  new ResizeObserver(send).observe(document.documentElement);
  send();
}

async function main() {
  const { pairs, compact, messages } = takeCompact(new URLSearchParams(location.search));
  let params = new URLSearchParams(pairs);
  // A tour's step (embed.html?tour=NAME&step=STEP): its scene and state, with its caption.
  const tour = params.has('tour') ? await embedTourStep(params, SCENES) : null;
  if (tour?.errors) {
    root.replaceChildren(tourFailure(tour.name, tour.errors));
    document.documentElement.dataset.ready = 'true';
    return;
  }
  if (tour) {
    params = tour.params;
    messages.push(...tour.messages);
  }
  document.documentElement.classList.toggle('compact', compact === true);
  const id = params.get('scene');
  let scene = SCENES.find((s) => s.id === id);
  if (!scene) {
    messages.push(id === null ? 'no scene was named (scene=...); showing the first one' : `there is no scene ${quote(id)}; showing the first one`);
    scene = SCENES[0];
  }
  // Only this scene's WebAssembly module (lib/scene-modules.js).
  const core = await loadSceneCore(scene.id);
  const notice = sceneLoadNotice(scene.id);
  const { origins, messages: originMessages } = parseOrigins(params.get('origins'));
  messages.push(...originMessages);
  // Each embed has its own settings, not saved (a link says everything).
  const settings = createSettings({ persist: false });
  // Lecture-hall mode (lecture=1): large text and thick lines, as on the full page.
  // theme=light or dark: the colours, whatever the host's system says.
  settings.subscribe((s) => {
    document.documentElement.classList.toggle('lecture', s.lecture);
    if (s.theme === 'system') delete document.documentElement.dataset.theme;
    else document.documentElement.dataset.theme = s.theme;
  });
  document.title = `${scene.title} · Quaternion Playground`;
  root.dataset.scene = scene.id;
  const base = new URL('.', location.href).href;
  const host = hostScene(root, scene, {
    core,
    settings,
    share: { base },
    onChange: (link) => {
      try {
        const keep = `${compact === null ? '' : `&compact=${compact ? 1 : 0}`}${params.has('origins') ? `&origins=${encodeURIComponent(params.get('origins'))}` : ''}${tour ? `&tour=${tour.name}&step=${tour.number}` : ''}`;
        history.replaceState(null, '', `?scene=${encodeURIComponent(scene.id)}&${link}${keep}`);
      } catch {
        // a sandboxed frame (origin "null") may not change its address; the link still copies
      }
    },
  });
  const shown = host.load(params);
  tour?.show(Object.assign(host, { root }));
  status.textContent = [messages.length ? `${messages.join('; ')}.` : '', notice].filter(Boolean).join(' ');

  window.addEventListener('message', (event) => {
    const reply = controlMessage(event, { origins, scene, host });
    // The source of a message to this page is a window (the host).
    if (reply) /** @type {Window} */ (event.source)?.postMessage(reply, event.origin);
  });
  for (const origin of origins) {
    try {
      window.parent.postMessage({ type: 'quat-playground:ready', scene: scene.id }, origin);
    } catch {
      // not framed by that origin: the message is dropped
    }
  }
  postHeight(origins);
  window.__qp = { scene: scene.id, host, messages: [...messages, ...shown], notice };
  // Ready once the formulas (KaTeX, loaded after the first frame) are typeset too.
  await formulasTypeset();
  document.documentElement.dataset.ready = 'true';
  // The offline copy (not in a sandboxed frame, where service workers are not available).
  startOffline();
}

main().catch((err) => {
  // In place of the scene: what failed, and the fix (a LoadError says both).
  root.replaceChildren(loadFailure(err));
  console.error(err);
});
