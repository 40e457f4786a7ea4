// A canvas that fills its box, with one backing pixel per device pixel, and an animation loop.
import { errorText } from './dom.js';
import { emphasis } from './settings.js';

/**
 * Keeps `canvas` (inside `box`) sized to its box times devicePixelRatio and calls
 * `onResize(cssWidth, cssHeight, pixelRatio)` after each change. Returns `{ size, destroy }`.
 */
export function fitCanvas(box, canvas, onResize) {
  const size = { width: 1, height: 1, pixelRatio: 1 };
  let query = null;
  function apply(width, height) {
    const pixelRatio = window.devicePixelRatio || 1;
    if (!(width > 0 && height > 0)) return; // hidden or collapsed: keep the old size
    Object.assign(size, { width, height, pixelRatio });
    const w = Math.max(1, Math.round(width * pixelRatio));
    const h = Math.max(1, Math.round(height * pixelRatio));
    // Assigning width/height clears the canvas even when unchanged, so only when needed.
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
    onResize(width, height, pixelRatio);
  }
  const observer = new ResizeObserver((entries) => {
    const entry = entries[entries.length - 1];
    const content = entry.contentBoxSize?.[0];
    apply(content ? content.inlineSize : entry.contentRect.width, content ? content.blockSize : entry.contentRect.height);
  });
  observer.observe(box);
  const onRatio = () => {
    const rect = canvas.getBoundingClientRect();
    apply(rect.width, rect.height);
    watchRatio();
  };
  function watchRatio() {
    query = window.matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
    query.addEventListener('change', onRatio, { once: true });
  }
  watchRatio();
  const rect = canvas.getBoundingClientRect();
  Object.assign(size, { width: Math.max(1, rect.width), height: Math.max(1, rect.height), pixelRatio: window.devicePixelRatio || 1 });
  canvas.width = Math.max(1, Math.round(size.width * size.pixelRatio));
  canvas.height = Math.max(1, Math.round(size.height * size.pixelRatio));
  return {
    size,
    destroy() {
      observer.disconnect();
      query?.removeEventListener('change', onRatio);
    },
  };
}

/** Whether the user asked the system for reduced motion (then nothing plays by itself). */
export const prefersReducedMotion = () => window.matchMedia('(prefers-reduced-motion: reduce)').matches;

/** Every animation loop of the page, each as its `resume` (for `holdFrames`). */
const loops = new Set();
let held = false;

/**
 * Suspends (`true`) or resumes (`false`) every animation loop of the page without pausing it:
 * a playing loop stays playing (its Play button, the scene's `play` and its link do not change)
 * but draws no frame while held, and goes on from where it was when released (its first frame
 * after has dt = 0). For a frame whose slide a deck has left (lib/deck.js).
 * @param {boolean} on
 */
export function holdFrames(on) {
  if (held === on) return;
  held = on;
  if (!held) for (const resume of loops) resume();
}

/** Whether `holdFrames(true)` holds the page's animation loops. */
export const framesHeld = () => held;

/**
 * An animation loop: `step(dt)` once per frame while playing (dt in seconds, at most 0.1).
 * Starts paused when the user prefers reduced motion. `onError(message)` stops the loop.
 * @param {(dt: number) => void} step
 * @param {{ onError?: (message: string) => void, autoplay?: boolean, onChange?: (playing: boolean) => void }} [options]
 */
export function animationLoop(step, { onError = () => {}, autoplay = true, onChange = () => {} } = {}) {
  const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)');
  let playing = false;
  let rafId = 0;
  let last = null;
  // This loop's own hold (`loop.hold`), besides the page's (`holdFrames`).
  let holding = false;
  const stopped = () => held || holding;
  function tick(time) {
    rafId = 0;
    if (!playing || stopped()) return;
    const dt = last === null ? 0 : Math.min(Math.max((time - last) / 1000, 0), 0.1);
    last = time;
    try {
      step(dt);
    } catch (err) {
      loop.pause();
      onError(`The animation stopped: ${errorText(err)}`);
      return;
    }
    rafId = requestAnimationFrame(tick);
  }
  const resume = () => {
    if (!playing || rafId || stopped()) return;
    last = null;
    rafId = requestAnimationFrame(tick);
  };
  loops.add(resume);
  const onMotion = (e) => e.matches && loop.pause();
  reducedMotion.addEventListener('change', onMotion);
  const loop = {
    get playing() {
      return playing;
    },
    play() {
      if (playing) return;
      playing = true;
      last = null;
      if (!stopped()) rafId = requestAnimationFrame(tick);
      onChange(true);
    },
    pause() {
      if (!playing) return;
      playing = false;
      if (rafId) cancelAnimationFrame(rafId);
      rafId = 0;
      onChange(false);
    },
    toggle() {
      if (playing) loop.pause();
      else loop.play();
    },
    /**
     * Holds (`true`) or releases (`false`) this loop only, as `holdFrames` does the page's: it
     * stays playing, draws no frame while held, and goes on from where it was.
     * @param {boolean} on
     */
    hold(on) {
      holding = on;
      resume();
    },
    destroy() {
      loop.pause();
      loops.delete(resume);
      reducedMotion.removeEventListener('change', onMotion);
    },
  };
  if (autoplay && !reducedMotion.matches) loop.play();
  return loop;
}

/**
 * Pointer drags on `element`: `onDrag(dx, dy, event)` in CSS pixels; returns a remover.
 * @param {HTMLElement} element
 * @param {(dx: number, dy: number, event: PointerEvent) => void} onDragMove
 * @param {{ onStart?: (event: PointerEvent) => void, onEnd?: (event: PointerEvent) => void }} [options]
 */
export function onDrag(element, onDragMove, { onStart = () => {}, onEnd = () => {} } = {}) {
  let drag = null;
  const down = (e) => {
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
    element.setPointerCapture(e.pointerId);
    element.classList.add('dragging');
    onStart(e);
  };
  const move = (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const dx = e.clientX - drag.x;
    const dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (dx !== 0 || dy !== 0) onDragMove(dx, dy, e);
  };
  const up = (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    drag = null;
    element.classList.remove('dragging');
    onEnd(e);
  };
  element.addEventListener('pointerdown', down);
  element.addEventListener('pointermove', move);
  element.addEventListener('pointerup', up);
  element.addEventListener('pointercancel', up);
  element.addEventListener('lostpointercapture', up);
  return () => {
    element.removeEventListener('pointerdown', down);
    element.removeEventListener('pointermove', move);
    element.removeEventListener('pointerup', up);
    element.removeEventListener('pointercancel', up);
    element.removeEventListener('lostpointercapture', up);
  };
}

/**
 * Creates the scene class `SceneClass` (one of the core's scene classes) on the layout's canvas,
 * keeps it sized to its box (redrawing after every resize) and sets the lecture-hall emphasis
 * of the scene's `settings`.
 * Returns `{ scene, fit }`; call `fit.destroy()` and `scene.free()` when unmounting.
 */
export function attachScene(ui, SceneClass, settings) {
  const scene = new SceneClass(ui.ctx, 1, 1, 1);
  const fit = fitCanvas(ui.canvasBox, ui.canvas, (w, h, dpr) => {
    scene.resize(w, h, dpr);
    scene.setEmphasis(emphasis(settings.get(), w));
    scene.draw();
  });
  scene.resize(fit.size.width, fit.size.height, fit.size.pixelRatio);
  scene.setEmphasis(emphasis(settings.get(), fit.size.width));
  return { scene, fit };
}
