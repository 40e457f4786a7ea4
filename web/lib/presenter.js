// The presenter's controls of the full page: the keys (PageUp/PageDown from a clicker, Space,
// R, + and −, L, F, M, ?), the help dialog that lists them, fullscreen, the lecture-hall
// slide tools, the theme, and the notice that says when a setting differs from the lecture's.
import { el } from './dom.js';
import { changedSettings } from './settings.js';

/** Elements that use Space and letter keys themselves (a focused one keeps its keys). */
const OWN_KEYS = 'input:not([type="range"]), textarea, select, button, a[href], summary, [contenteditable], dialog';
/** Elements where PageUp/PageDown and the arrows have a meaning (outside lecture-hall mode). */
const CONTROLS = 'input, textarea, select, button, canvas, [contenteditable], [role="slider"], .formula';
/** Text boxes: no shortcut acts there. */
const TEXT = 'input:not([type="range"]):not([type="checkbox"]):not([type="radio"]):not([type="button"]), textarea, [contenteditable]';

const within = (target, selector) => target instanceof Element && !!target.closest(selector);

/**
 * Wires the presenter's controls. `scene()` is the mounted scene's instance (the kit's:
 * `togglePlay`, `reset`, `faster`, `hasPlay`), `step(delta)` pages through the scenes.
 * @param {{ settings: any, step: (delta: number) => void, scene: () => any }} options
 */
export function presenter({ settings, step, scene }) {
  const root = document.documentElement;
  const help = /** @type {HTMLDialogElement} */ (document.getElementById('keys-help'));
  const chromeToggle = document.getElementById('chrome-toggle');
  const lectureToggle = document.getElementById('lecture-toggle');
  const theme = /** @type {HTMLSelectElement} */ (document.getElementById('theme-select'));

  const toggleLecture = () => settings.set({ lecture: !settings.get().lecture });
  function toggleChrome(open = !root.classList.contains('chrome-open')) {
    root.classList.toggle('chrome-open', open);
    chromeToggle?.setAttribute('aria-expanded', String(open));
  }
  async function toggleFullscreen() {
    try {
      if (document.fullscreenElement) await document.exitFullscreen();
      else await root.requestFullscreen();
    } catch {
      // refused (no user gesture, or a frame without allowfullscreen): nothing to do
    }
  }
  const openHelp = () => {
    if (!help.open) help.showModal();
  };

  for (const button of document.querySelectorAll('[data-open-keys]')) button.addEventListener('click', openHelp);
  lectureToggle?.addEventListener('click', toggleLecture);
  document.getElementById('lecture-exit')?.addEventListener('click', () => settings.set({ lecture: false }));
  chromeToggle?.addEventListener('click', () => toggleChrome());
  document.getElementById('fullscreen-toggle')?.addEventListener('click', toggleFullscreen);
  theme?.addEventListener('change', () => settings.set({ theme: theme.value }));

  /** The header's notice: which settings differ from the lecture's, with one click back. */
  function showNotice(s) {
    const changed = changedSettings(s);
    for (const notice of /** @type {NodeListOf<HTMLElement>} */ (document.querySelectorAll('[data-settings-notice]'))) {
      notice.hidden = changed.length === 0;
      notice.replaceChildren();
      if (!changed.length) continue;
      notice.append(
        el('span', {}, `Showing ${changed.map(([, text]) => text).join(', ')}`),
        ' ',
        el('button', { type: 'button', 'data-action': 'lecture-settings', onclick: () => settings.set(Object.fromEntries(changed.map(([name]) => [name, settings.DEFAULTS[name]]))) }, 'Back to the lecture’s'),
      );
    }
  }
  function apply(s) {
    root.classList.toggle('lecture', s.lecture);
    if (!s.lecture) toggleChrome(false);
    lectureToggle?.setAttribute('aria-pressed', String(s.lecture));
    if (s.theme === 'system') delete root.dataset.theme;
    else root.dataset.theme = s.theme;
    if (theme) theme.value = s.theme;
    showNotice(s);
  }
  settings.subscribe(apply);
  apply(settings.get());
  // The slide's title row leaves room for the slide tools (fixed in its right corner).
  const tools = document.querySelector('.slide-tools');
  if (tools) {
    new ResizeObserver(() => root.style.setProperty('--slide-tools-width', `${Math.ceil(tools.getBoundingClientRect().width)}px`)).observe(tools);
  }

  document.addEventListener('keydown', (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey || e.defaultPrevented) return;
    const target = e.target;
    const lecture = settings.get().lecture;
    if (help.open && e.key !== 'Escape') return;
    if (e.key === 'PageDown' || e.key === 'PageUp') {
      // A clicker: in lecture-hall mode whatever has the focus; otherwise a control keeps them.
      if (!lecture && within(target, CONTROLS)) return;
      e.preventDefault();
      step(e.key === 'PageDown' ? 1 : -1);
      return;
    }
    if (within(target, TEXT)) return;
    if ((e.key === 'ArrowRight' || e.key === 'ArrowLeft') && !within(target, CONTROLS)) {
      e.preventDefault();
      step(e.key === 'ArrowRight' ? 1 : -1);
      return;
    }
    if (e.key === '?') {
      e.preventDefault();
      openHelp();
      return;
    }
    if (within(target, OWN_KEYS)) return;
    const current = scene();
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (key === ' ' && current?.hasPlay) {
      e.preventDefault();
      current.togglePlay();
    } else if (key === 'r' && current?.reset) {
      e.preventDefault();
      current.reset();
    } else if ((key === '+' || key === '=') && current?.faster) {
      e.preventDefault();
      current.faster(1);
    } else if ((key === '-' || key === '−' || key === '_') && current?.faster) {
      e.preventDefault();
      current.faster(-1);
    } else if (key === 'l') {
      e.preventDefault();
      toggleLecture();
    } else if (key === 'f') {
      e.preventDefault();
      toggleFullscreen();
    } else if (key === 'm' && lecture) {
      e.preventDefault();
      toggleChrome();
    }
  });
}
