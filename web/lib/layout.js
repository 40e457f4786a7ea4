// The common layout of a scene: a canvas stage on the left; formula, controls, presets and
// readouts on the right. Every scene uses it, so all of them look and behave alike.
import { el } from './dom.js';

/**
 * Builds the layout inside `root` and returns its parts:
 * `{ canvas, ctx, canvasBox, formula, controls, presets, readout, message }`.
 * - `canvasLabel`: what the picture shows, for screen readers.
 * - `readout` is a live region: put the numbers a screen reader should follow there.
 */
export function sceneLayout(root, { title, intro, canvasLabel }) {
  const canvas = el('canvas', { class: 'scene-canvas', tabindex: '0', role: 'img', 'aria-label': canvasLabel });
  const canvasBox = el('div', { class: 'canvas-box' }, canvas);
  const formula = el('div', { class: 'formula', role: 'group', 'aria-label': 'Formula with the current numbers' });
  const controls = el('form', { class: 'controls', novalidate: true, onsubmit: (e) => e.preventDefault() });
  const presets = el('div', { class: 'presets', role: 'group', 'aria-label': 'Presets' });
  const message = el('p', { class: 'message', role: 'status' });
  const readout = el('dl', { class: 'readout', 'aria-live': 'polite' });
  root.replaceChildren(
    el('header', { class: 'scene-header' }, el('h2', { class: 'scene-title', tabindex: '-1' }, title), intro ? el('p', { class: 'scene-intro' }, intro) : null),
    el(
      'div',
      { class: 'scene-body' },
      el('section', { class: 'stage', 'aria-label': 'Picture' }, canvasBox),
      el('aside', { class: 'panel' }, formula, controls, presets, message, el('section', { class: 'readout-box', 'aria-label': 'Readout' }, readout)),
    ),
  );
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('this browser cannot draw on a 2D canvas');
  return { canvas, ctx, canvasBox, formula, controls, presets, readout, message };
}

/** Adds a `<dt>name</dt><dd></dd>` pair to a readout and returns the `<dd>`. */
export function readoutRow(readout, name) {
  const value = el('dd', { dataset: { readout: name } });
  readout.append(el('dt', {}, name), value);
  return value;
}
