// The playground's settings: chosen in the Conventions scene (and the header), applied to every
// scene's readouts. The full page keeps one set, in memory and, where allowed, in localStorage;
// every embedded scene gets a set of its own (`createSettings()`), so embeds never share state.

const DEFAULTS = Object.freeze({
  order: 'wxyz', // or 'xyzw': how quaternion components are listed in readouts
  angleUnit: 'rad', // or 'deg': how angles are shown and typed
  digits: 4, // decimals in readouts
  lecture: false, // lecture-hall mode: large text and thick lines
  theme: 'system', // or 'light', 'dark': the page's colours ('system' follows the OS)
});

const VALID = {
  order: (v) => v === 'wxyz' || v === 'xyzw',
  angleUnit: (v) => v === 'rad' || v === 'deg',
  digits: (v) => Number.isInteger(v) && v >= 0 && v <= 10,
  lecture: (v) => typeof v === 'boolean',
  theme: (v) => v === 'system' || v === 'light' || v === 'dark',
};

const KEY = 'quaternion-playground.settings.v1';

function load(persist) {
  const state = { ...DEFAULTS };
  if (!persist) return state;
  try {
    const saved = JSON.parse(globalThis.localStorage?.getItem(KEY) ?? 'null');
    if (saved && typeof saved === 'object') {
      for (const name of Object.keys(DEFAULTS)) {
        if (Object.hasOwn(saved, name) && VALID[name](saved[name])) state[name] = saved[name];
      }
    }
  } catch {
    // storage blocked (e.g. a sandboxed frame) or damaged: the defaults serve
  }
  return state;
}

/**
 * A set of settings: `{ get, set, subscribe, reset, DEFAULTS }`. With `persist`, the values are
 * read from and saved to localStorage (where the browser allows it; a sandboxed frame does not).
 */
export function createSettings({ persist = false, initial = {} } = {}) {
  let state = load(persist);
  for (const [name, value] of Object.entries(initial)) {
    if (Object.hasOwn(DEFAULTS, name) && VALID[name](value)) state[name] = value;
  }
  const listeners = new Set();
  const settings = {
    /** The current settings (a frozen copy). */
    get: () => Object.freeze({ ...state }),
    /** Changes some settings; unknown names and invalid values are ignored. */
    set(changes) {
      const next = { ...state };
      for (const [name, value] of Object.entries(changes)) {
        if (Object.hasOwn(DEFAULTS, name) && VALID[name](value)) next[name] = value;
      }
      if (Object.keys(DEFAULTS).every((n) => next[n] === state[n])) return;
      state = next;
      if (persist) {
        try {
          globalThis.localStorage?.setItem(KEY, JSON.stringify(state));
        } catch {
          // not persisted; still applied
        }
      }
      for (const listener of listeners) listener(settings.get());
    },
    /** Calls `listener(settings)` after every change; returns the function that unsubscribes. */
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    reset() {
      settings.set({ ...DEFAULTS });
    },
    DEFAULTS,
  };
  return settings;
}

export const SETTINGS_DEFAULTS = DEFAULTS;
export const SETTINGS_VALID = VALID;

/**
 * The line and text scale of the canvas renderers for the current mode: in lecture-hall mode
 * the canvas labels and lines grow with the text around them, as far as the canvas is wide
 * enough (1.4 times on a 670 px canvas, 2.1 from 1,000 px: a 1280 and a 1920 px slide).
 */
export const emphasis = (s, canvasWidth = 1000) => (s.lecture ? Math.min(2.1, Math.max(1.4, canvasWidth / 480)) : 1);

/** The settings that differ from the lecture's defaults, as `[name, text]` (the header says so). */
export function changedSettings(s) {
  const changed = [];
  if (s.order !== DEFAULTS.order) changed.push(['order', 'order x, y, z, w']);
  if (s.angleUnit !== DEFAULTS.angleUnit) changed.push(['angleUnit', 'angles in degrees']);
  if (s.digits !== DEFAULTS.digits) changed.push(['digits', `${s.digits} decimals`]);
  return changed;
}
