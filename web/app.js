// Quaternion Playground: the shell. Loads the WASM core, lists the scenes in the lecture's
// order, mounts the one named in the address (index.html#slerp), and steps through them like
// slides (PageUp/PageDown, or the arrow keys outside a control).
import init, * as core from './pkg/quaternion_playground.js';
import { el, errorText } from './lib/dom.js';
import { settings } from './lib/settings.js';
import { SCENES } from './scenes/index.js';

const nav = document.getElementById('scene-nav');
const root = document.getElementById('scene-root');
const status = document.getElementById('app-status');
const lectureToggle = document.getElementById('lecture-toggle');

let current = null; // { scene, instance }

function sceneFromHash() {
  const id = decodeURIComponent(location.hash.replace(/^#/, ''));
  return SCENES.find((s) => s.id === id) ?? null;
}

function mount(scene) {
  if (current?.scene === scene) return;
  if (current) {
    try {
      current.instance?.unmount();
    } catch (err) {
      console.error(err);
    }
  }
  current = { scene, instance: null };
  for (const link of nav.querySelectorAll('a')) {
    if (link.dataset.scene === scene.id) link.setAttribute('aria-current', 'page');
    else link.removeAttribute('aria-current');
  }
  document.title = `${scene.title} · Quaternion Playground`;
  root.dataset.scene = scene.id;
  try {
    current.instance = scene.mount(root, { core, settings });
  } catch (err) {
    root.replaceChildren(el('p', { class: 'message has-message', role: 'alert' }, `This scene could not start: ${errorText(err)}`));
    console.error(err);
  }
}

function route() {
  const scene = sceneFromHash();
  if (scene) {
    status.textContent = '';
    mount(scene);
  } else {
    if (location.hash && location.hash !== '#') status.textContent = `There is no scene "${decodeURIComponent(location.hash.slice(1)).slice(0, 40)}"; showing the first one.`;
    mount(SCENES[0]);
  }
}

function step(delta) {
  const index = SCENES.indexOf(current?.scene ?? SCENES[0]);
  const next = SCENES[Math.min(SCENES.length - 1, Math.max(0, index + delta))];
  if (next && next !== current?.scene) {
    location.hash = next.id;
    route(); // at once, not on the later hashchange event (which then finds the scene mounted)
    root.querySelector('.scene-title')?.focus({ preventScroll: true });
  }
}

function isControl(target) {
  return target instanceof Element && !!target.closest('input, textarea, select, button, canvas, [contenteditable], [role="slider"]');
}

document.addEventListener('keydown', (e) => {
  if (e.altKey || e.ctrlKey || e.metaKey) return;
  if (e.key === 'PageDown' || (e.key === 'ArrowRight' && !isControl(e.target))) {
    e.preventDefault();
    step(1);
  } else if (e.key === 'PageUp' || (e.key === 'ArrowLeft' && !isControl(e.target))) {
    e.preventDefault();
    step(-1);
  }
});

function applyLecture(s) {
  document.documentElement.classList.toggle('lecture', s.lecture);
  lectureToggle.setAttribute('aria-pressed', String(s.lecture));
}

async function main() {
  const wasm = await init();
  nav.replaceChildren(
    el(
      'ol',
      {},
      SCENES.map((scene, i) => el('li', {}, el('a', { href: `#${scene.id}`, dataset: { scene: scene.id } }, el('span', { class: 'nav-number' }, `${i + 1}`), el('span', { class: 'nav-title' }, scene.title)))),
    ),
  );
  lectureToggle.addEventListener('click', () => settings.set({ lecture: !settings.get().lecture }));
  settings.subscribe(applyLecture);
  applyLecture(settings.get());
  window.addEventListener('hashchange', route);
  route();
  // For the end-to-end tests: which scene is mounted, and how much memory the WASM core uses.
  window.__qp = {
    scenes: SCENES.map((s) => s.id),
    get scene() {
      return current?.scene.id ?? null;
    },
    get instance() {
      return current?.instance ?? null;
    },
    memoryBytes: () => wasm.memory.buffer.byteLength,
  };
  document.documentElement.dataset.ready = 'true';
}

main().catch((err) => {
  status.textContent = `The WebAssembly core could not start: ${errorText(err)}`;
  console.error(err);
});
