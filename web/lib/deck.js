// An embedded frame on a reveal.js slide (README, "In a reveal.js deck"). reveal.js posts the
// strings 'slide:start' and 'slide:stop' (to '*') to every iframe of a slide it shows or
// leaves (its slidecontent.js, "Generic postMessage API"); its own postMessage API runs the
// method named in a JSON string, `'{"method":"next"}'`, posted to the deck's window.
// - 'slide:stop' holds the page's animation loops (no frame is drawn while the slide is away)
//   and 'slide:start' releases them; nothing else changes (the scene's state, Play, its link).
//   Only from `window.parent`: the one window that can hide the frame anyway.
// - PageUp/PageDown (a clicker's keys) in the focused frame page the deck, and its "black
//   screen" key ('.' or 'b') blacks it out: reveal.js's API call, posted to the parent at an
//   exact origin of the allow-list (`origins=`, lib/messages.js); the frame then does not also
//   page itself. Arrow keys stay with the scene's controls.
// - A <quat-playground> element on a slide is in the deck's own page, where reveal.js posts
//   nothing: it holds its animation while it is inside an element with the `hidden` attribute,
//   which reveal.js sets on every slide but the current one; and the keys its controls use do
//   not reach the page's shortcuts (reveal.js's), which cannot see into its shadow root.
import { holdFrames } from './canvas.js';

/**
 * A clicker's keys, and reveal.js's method for each (its keyboard.js): PageDown and PageUp page,
 * the "black screen" button ('.', or 'b' on some clickers) blacks the deck out and back.
 */
export const DECK_KEYS = { PageDown: 'next', PageUp: 'prev', '.': 'togglePause', b: 'togglePause' };

/** Text boxes keep every key (reveal.js leaves focused inputs alone too). */
const TEXT = 'input:not([type="range"]):not([type="checkbox"]):not([type="radio"]):not([type="button"]), textarea, select, [contenteditable]';

/**
 * What a `message` event means to a frame on a slide: 'start', 'stop', or null (anything
 * else, or sent by any window other than the frame's parent, or when not framed at all).
 * @param {{ source: any, data: any }} event
 * @param {Window} win the frame's own window
 */
export function deckMessage(event, win = window) {
  if (win.parent === win || event.source !== win.parent) return null;
  if (event.data === 'slide:start') return 'start';
  if (event.data === 'slide:stop') return 'stop';
  return null;
}

/**
 * Where to post the deck's keys: the parent's origin if the browser tells it
 * (`location.ancestorOrigins`) and it is on the allow-list, else every origin of the list (the
 * browser delivers to the one that matches the parent, if any). None when not framed or when
 * the list is empty or does not hold the parent's origin: the keys then stay with the frame.
 * @param {string[]} origins
 * @param {Window} win
 */
export function deckTargets(origins, win = window) {
  if (win.parent === win || !origins.length) return [];
  const parent = win.location.ancestorOrigins?.[0];
  if (parent === undefined) return [...origins];
  return origins.includes(parent) ? [parent] : [];
}

/**
 * The reveal.js API call (a JSON string) for a key event in the frame, or null for a key that
 * is not a deck's, has Ctrl or Meta held, was already handled, or is typed in a text box.
 * Alt pages past the fragments, as in reveal.js.
 * @param {KeyboardEvent} event
 */
export function deckCall(event) {
  const method = Object.hasOwn(DECK_KEYS, event.key) ? DECK_KEYS[event.key] : null;
  if (!method || event.defaultPrevented || event.ctrlKey || event.metaKey) return null;
  if (event.target instanceof Element && event.target.closest(TEXT)) return null;
  if (method === 'togglePause' && (event.altKey || event.shiftKey)) return null;
  return JSON.stringify(event.altKey ? { method, args: [{ skipFragments: true }] } : { method });
}

/**
 * Makes this page follow a reveal.js deck it is framed in. Call before anything awaits, so that
 * a 'slide:stop' posted while the page starts is not missed. Returns a remover.
 * @param {string[]} origins the allow-list of `origins=` (parseOrigins)
 * @param {Window} [win]
 */
export function followDeck(origins, win = window) {
  const onMessage = (event) => {
    const what = deckMessage(event, win);
    if (what) holdFrames(what === 'stop');
  };
  // Bubbling, on the window: a handler of the page that takes a key first (preventDefault) keeps it.
  const onKey = (event) => {
    const call = deckCall(event);
    const targets = call ? deckTargets(origins, win) : [];
    if (!targets.length) return;
    event.preventDefault();
    for (const origin of targets) win.parent.postMessage(call, origin);
  };
  win.addEventListener('message', onMessage);
  win.addEventListener('keydown', onKey);
  return () => {
    win.removeEventListener('message', onMessage);
    win.removeEventListener('keydown', onKey);
  };
}

/**
 * Calls `hold(true)` while `element` is inside an element with the `hidden` attribute (reveal.js
 * sets it on every slide but the current one, and keeps the next ones displayed), and
 * `hold(false)` when it is not any more; once now. Returns a remover.
 * @param {Element} element
 * @param {(on: boolean) => void} hold
 */
export function followHidden(element, hold) {
  let last = null;
  const check = () => {
    const on = element.closest('[hidden]') !== null;
    if (on === last) return;
    last = on;
    hold(on);
  };
  const observer = new MutationObserver(check);
  observer.observe(element.ownerDocument.documentElement, { attributes: true, attributeFilter: ['hidden'], subtree: true });
  check();
  return () => observer.disconnect();
}

/** Keys a focused native control uses (a slider, a select, a checkbox, a button). */
const CONTROL_KEYS = new Set(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End', ' ', 'Enter']);
const NATIVE_CONTROLS = 'input, select, button, summary, [role="slider"]';

/**
 * Keeps inside `root` (a shadow root) the keys its controls use: everything typed in a text
 * box, a key a control inside handled (preventDefault: the picture's arrows), and the arrows,
 * Home, End, Space and Enter on a native control. The page's own shortcuts (reveal.js's on the
 * document: arrows page, 'n', 'f', 'b') then do not act on them too: from outside, the focus
 * is the host element, not a text box, so reveal.js cannot tell. PageUp and PageDown go on to
 * the page (a clicker pages the deck). Returns a remover.
 * @param {ShadowRoot} root
 */
export function keepControlKeys(root) {
  const onKey = (event) => {
    const target = event.composedPath()[0];
    if (!(target instanceof Element)) return;
    if (target.closest(TEXT) && event.key !== 'PageUp' && event.key !== 'PageDown') event.stopPropagation();
    else if (event.defaultPrevented || (CONTROL_KEYS.has(event.key) && target.closest(NATIVE_CONTROLS))) event.stopPropagation();
  };
  root.addEventListener('keydown', onKey);
  return () => root.removeEventListener('keydown', onKey);
}
