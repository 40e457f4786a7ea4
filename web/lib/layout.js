// The layout of a scene, written once for every scene: a stage (the picture, with the play bar
// under it, then whatever a scene shows below its picture) and a panel (formula, controls,
// presets, readouts). How it is arranged in each mode (normal, lecture-hall slide, phone,
// compact embed) is style.css's "layout" section; nothing else places the parts.
import { el } from './dom.js';

/**
 * Builds the layout inside `root` and returns its parts:
 * `{ canvas, ctx, canvasBox, picture, stageBar, stage, formula, controls, presets, readout, message }`.
 * - `picture` holds the canvas box and the stage bar (Play, speed, the main slider): in
 *   lecture-hall mode it is the slide's left half, kept in view.
 * - `stage`: append what a scene shows below its picture there (`stage.append(...)`).
 * - `canvasLabel`: what the picture shows, for screen readers.
 * - `readout` is a live region: put the numbers a screen reader should follow there.
 */
export function sceneLayout(root, { title, intro, canvasLabel }) {
  const canvas = el('canvas', { class: 'scene-canvas', tabindex: '0', role: 'img', 'aria-label': canvasLabel });
  const canvasBox = el('div', { class: 'canvas-box' }, canvas);
  const stageBar = el('div', { class: 'stage-bar', role: 'group', 'aria-label': 'Playback' });
  const picture = el('div', { class: 'picture' }, canvasBox, stageBar);
  const stage = el('section', { class: 'stage', 'aria-label': 'Picture' }, picture);
  const formula = el('div', { class: 'formula', role: 'group', 'aria-label': 'Formula with the current numbers' });
  const controls = el('form', { class: 'controls', novalidate: true, onsubmit: (e) => e.preventDefault() });
  const presets = el('div', { class: 'presets', role: 'group', 'aria-label': 'Presets' });
  const message = el('p', { class: 'message', role: 'status' });
  const readout = el('dl', { class: 'readout', 'aria-live': 'polite' });
  // On a phone the intro shows three lines; More shows the rest (style.css, layout).
  const introText = intro ? el('p', { class: 'scene-intro clamped' }, intro) : null;
  const more = intro
    ? el('button', { type: 'button', class: 'intro-more', 'aria-expanded': 'false', onclick: () => {
        const open = introText.classList.toggle('clamped') === false;
        more.setAttribute('aria-expanded', String(open));
        more.textContent = open ? 'Less' : 'More';
      } }, 'More')
    : null;
  root.replaceChildren(
    el('header', { class: 'scene-header' }, el('h2', { class: 'scene-title', tabindex: '-1' }, title), introText, more),
    el('div', { class: 'scene-body' }, stage, el('aside', { class: 'panel' }, formula, controls, presets, message, el('section', { class: 'readout-box', 'aria-label': 'Readout' }, readout))),
  );
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('this browser cannot draw on a 2D canvas');
  return { canvas, ctx, canvasBox, picture, stageBar, stage, formula, controls, presets, readout, message };
}

/** Adds a `<dt>name</dt><dd></dd>` pair to a readout and returns the `<dd>`. */
export function readoutRow(readout, name) {
  const value = el('dd', { dataset: { readout: name } });
  readout.append(el('dt', {}, name), value);
  return value;
}

/** How much wider than its box a formula's content is, px (its own or an inner scroller's). */
function overflowWidth(box) {
  let extra = box.scrollWidth - box.clientWidth;
  for (const inner of box.querySelectorAll('*')) {
    const x = getComputedStyle(inner).overflowX;
    if (x === 'auto' || x === 'scroll') extra = Math.max(extra, inner.scrollWidth - inner.clientWidth);
  }
  return Math.max(0, extra);
}

/**
 * Makes a scene's formula boxes fit: a formula wider than its box is scaled down, and on a
 * lecture-hall slide (`slide`) the formulas together are scaled to fit between their top and
 * the bottom of the screen, so that the picture and its formula need no scroll. Never below
 * `min` of the size; a formula that still does not fit scrolls, and its box says so
 * (`data-overflow`: a fade at the right edge is the cue).
 * @param {HTMLElement[]} boxes
 */
export function fitFormulas(boxes, { slide = false, min = 0.5 } = {}) {
  const shown = boxes.filter((box) => box.isConnected && box.clientWidth > 0);
  for (const box of shown) box.style.removeProperty('--formula-scale');
  const scales = shown.map((box) => {
    const style = getComputedStyle(box);
    const available = box.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
    const extra = overflowWidth(box);
    // 3 % to spare: the numbers of a playing scene change without a new fit.
    return extra > 1 ? (0.97 * available) / (available + extra) : 1;
  });
  if (slide && shown.length) {
    const top = shown[0].getBoundingClientRect().top + window.scrollY;
    const bottom = Math.max(...shown.map((box) => box.getBoundingClientRect().bottom + window.scrollY));
    // What does not scale: each box's padding and borders, and the gaps between the boxes.
    const fixed = shown.reduce((sum, box) => {
      const style = getComputedStyle(box);
      return sum + parseFloat(style.paddingTop) + parseFloat(style.paddingBottom) + parseFloat(style.borderTopWidth) + parseFloat(style.borderBottomWidth);
    }, 0) + 12 * (shown.length - 1);
    const room = window.innerHeight - top - 8;
    const height = bottom - top;
    if (height > room) {
      const fit = Math.max(0.1, (room - fixed) / (height - fixed));
      scales.forEach((s, i) => (scales[i] = Math.min(s, fit)));
    }
  }
  const apply = () =>
    shown.forEach((box, i) => {
      scales[i] = Math.max(min, scales[i]);
      if (scales[i] < 1) box.style.setProperty('--formula-scale', scales[i].toFixed(3));
      else box.style.removeProperty('--formula-scale');
    });
  apply();
  // What does not scale (a note, margins, spacing in px) can still leave a formula too wide or
  // the formulas too tall: shrink them a little more, three times at most.
  for (let round = 0; shown.length && round < 3; round++) {
    let changed = false;
    shown.forEach((box, i) => {
      const extra = overflowWidth(box);
      if (extra > 1 && scales[i] > min) {
        scales[i] *= (0.97 * box.clientWidth) / (box.clientWidth + extra);
        changed = true;
      }
    });
    if (slide) {
      const top = shown[0].getBoundingClientRect().top;
      const bottom = Math.max(...shown.map((box) => box.getBoundingClientRect().bottom));
      const room = window.innerHeight - 8 - top;
      if (bottom - top > room && scales.some((s) => s > min)) {
        const shrink = (0.98 * room) / (bottom - top);
        scales.forEach((s, i) => (scales[i] = s * shrink));
        changed = true;
      }
    }
    if (!changed) break;
    apply();
  }
  for (const box of shown) box.toggleAttribute('data-overflow', overflowWidth(box) > 1);
}
