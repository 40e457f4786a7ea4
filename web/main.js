// Quaternion Playground, the minimal page: owns the layout, the events and the animation loop.
// All math and drawing happen in the WebAssembly core (./pkg, built by wasm-pack).
import init, { SpinScene } from './pkg/quaternion_playground.js';

/** How often the text readout is refreshed while playing (ms): a few times a second. */
const READOUT_INTERVAL_MS = 250;
/** Longest time step the animation takes at once (s), e.g. after the tab was hidden. */
const MAX_DT = 0.1;
/** Camera orbit per CSS pixel dragged (radians). */
const ORBIT_PER_PIXEL = 0.01;
/** Camera orbit per arrow-key press (radians); Shift makes it three times larger. */
const ORBIT_PER_KEY = 0.1;

const $ = (id) => {
  const element = document.getElementById(id);
  if (!element) throw new Error(`the page is missing the element #${id}`);
  return element;
};

const ui = {
  box: $('canvas-box'),
  canvas: /** @type {HTMLCanvasElement} */ ($('scene')),
  axis: [$('axis-x'), $('axis-y'), $('axis-z')].map((e) => /** @type {HTMLInputElement} */ (e)),
  speed: /** @type {HTMLInputElement} */ ($('speed')),
  speedValue: /** @type {HTMLOutputElement} */ ($('speed-value')),
  play: /** @type {HTMLButtonElement} */ ($('play')),
  reset: /** @type {HTMLButtonElement} */ ($('reset')),
  message: $('message'),
  angle: $('out-angle'),
  quaternion: $('out-quaternion'),
  axisAngle: $('out-axis-angle'),
};

const errorText = (err) => (err instanceof Error ? err.message : String(err));

/** Plain text only: messages come from the core or the browser and are never parsed as HTML. */
function showMessage(text) {
  ui.message.textContent = text;
  ui.message.classList.toggle('has-message', text !== '');
}

/** `v` with `digits` decimals, without a confusing "-0.0000". */
function fmt(v, digits = 4) {
  const s = v.toFixed(digits);
  return Number(s) === 0 ? (0).toFixed(digits) : s;
}

const degrees = (rad) => `${fmt((rad * 180) / Math.PI, 2)}\u00b0`;

function setText(element, text) {
  if (element.textContent !== text) element.textContent = text;
}

async function main() {
  await init();

  const ctx = ui.canvas.getContext('2d');
  if (!ctx) throw new Error('this browser cannot draw on a 2D canvas');

  // --- size: the canvas fills its box; its backing store has one pixel per device pixel ---
  const size = { cssW: 1, cssH: 1, dpr: 1 };
  /** Sets the backing store to CSS size x devicePixelRatio; false for an empty box. */
  function applySize(cssW, cssH, dpr) {
    if (!(cssW > 0 && cssH > 0 && dpr > 0)) return false; // hidden or collapsed: keep the old size
    Object.assign(size, { cssW, cssH, dpr });
    const w = Math.max(1, Math.round(cssW * dpr));
    const h = Math.max(1, Math.round(cssH * dpr));
    // Assigning width/height clears the canvas even when unchanged, so only when needed.
    if (ui.canvas.width !== w) ui.canvas.width = w;
    if (ui.canvas.height !== h) ui.canvas.height = h;
    return true;
  }
  {
    const rect = ui.canvas.getBoundingClientRect();
    applySize(Math.max(1, rect.width), Math.max(1, rect.height), window.devicePixelRatio || 1);
  }

  const scene = new SpinScene(ctx, size.cssW, size.cssH, size.dpr);

  // --- state and loop ---
  const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)');
  let playing = !reducedMotion.matches;
  let rafId = 0;
  let lastTime = null;
  let lastReadout = -Infinity;

  // Axis and angle on lines of their own (CSS: display block); the text reads as one sentence.
  const axisAngleParts = [document.createElement('span'), document.createElement('span')];
  ui.axisAngle.replaceChildren(...axisAngleParts);

  function updateReadout() {
    const angle = scene.angle;
    const q = scene.orientation();
    let w, x, y, z, axisAngle;
    try {
      ({ w, x, y, z } = q);
      axisAngle = q.toAxisAngle();
    } finally {
      q.free();
    }
    const [ax, ay, az, a] = axisAngle;
    setText(ui.angle, `${fmt(angle)} rad (${degrees(angle)})`);
    setText(ui.quaternion, `(${fmt(w)}, ${fmt(x)}, ${fmt(y)}, ${fmt(z)})`);
    setText(axisAngleParts[0], `axis (${fmt(ax)}, ${fmt(ay)}, ${fmt(az)}),`);
    setText(axisAngleParts[1], ` angle ${fmt(a)} rad (${degrees(a)})`);
  }

  /** Something went wrong inside the loop: stop rather than throw 60 times a second. */
  function fail(err) {
    stop();
    playing = false;
    syncPlayButton();
    showMessage(`The animation stopped: ${errorText(err)}`);
    console.error(err);
  }

  /** Draws now when paused; while playing the next frame draws anyway. */
  function redraw({ force = false } = {}) {
    if (playing && !force) return;
    try {
      scene.draw();
    } catch (err) {
      fail(err);
    }
  }

  function tick(time) {
    rafId = 0;
    if (!playing) return;
    const dt = lastTime === null ? 0 : Math.min(Math.max((time - lastTime) / 1000, 0), MAX_DT);
    lastTime = time;
    try {
      scene.frame(dt);
    } catch (err) {
      fail(err);
      return;
    }
    if (time - lastReadout >= READOUT_INTERVAL_MS) {
      lastReadout = time;
      updateReadout();
    }
    rafId = requestAnimationFrame(tick);
  }

  function start() {
    if (rafId) return;
    lastTime = null;
    rafId = requestAnimationFrame(tick);
  }

  function stop() {
    if (rafId) cancelAnimationFrame(rafId);
    rafId = 0;
  }

  function syncPlayButton() {
    ui.play.textContent = playing ? 'Pause' : 'Play';
    ui.play.dataset.state = playing ? 'playing' : 'paused';
  }

  function setPlaying(value) {
    playing = value;
    syncPlayButton();
    if (playing) {
      start();
    } else {
      stop();
      redraw();
      updateReadout();
    }
  }

  // --- resize: a ResizeObserver on the box, and a watch on devicePixelRatio (browser zoom,
  // another monitor), which changes the backing size without changing the CSS size ---
  function resizeTo(cssW, cssH) {
    const dpr = window.devicePixelRatio || 1;
    if (!applySize(cssW, cssH, dpr)) return;
    try {
      scene.resize(cssW, cssH, dpr);
    } catch (err) {
      showMessage(errorText(err));
      return;
    }
    redraw({ force: true }); // the resized canvas is blank until drawn again
  }
  const resizeObserver = new ResizeObserver((entries) => {
    const entry = entries[entries.length - 1];
    const content = entry.contentBoxSize?.[0];
    resizeTo(
      content ? content.inlineSize : entry.contentRect.width,
      content ? content.blockSize : entry.contentRect.height,
    );
  });
  resizeObserver.observe(ui.box);
  (function watchPixelRatio() {
    const query = window.matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
    query.addEventListener(
      'change',
      () => {
        const rect = ui.canvas.getBoundingClientRect();
        resizeTo(rect.width, rect.height);
        watchPixelRatio();
      },
      { once: true },
    );
  })();

  // --- axis ---
  function applyAxis({ reportErrors }) {
    const values = ui.axis.map((input) => input.valueAsNumber); // NaN for empty or not a number
    try {
      scene.setAxis(values[0], values[1], values[2]);
    } catch (err) {
      const notNumbers = values.map((v) => !Number.isFinite(v));
      if (!reportErrors && notNumbers.some(Boolean)) return; // still typing, e.g. "-"
      const bad = notNumbers.some(Boolean) ? notNumbers : [true, true, true];
      ui.axis.forEach((input, i) => {
        if (bad[i]) input.setAttribute('aria-invalid', 'true');
        else input.removeAttribute('aria-invalid');
      });
      showMessage(errorText(err));
      return;
    }
    ui.axis.forEach((input) => input.removeAttribute('aria-invalid'));
    showMessage('');
    redraw();
    if (!playing) updateReadout();
  }
  for (const input of ui.axis) {
    input.addEventListener('input', () => applyAxis({ reportErrors: false }));
    input.addEventListener('change', () => applyAxis({ reportErrors: true }));
  }

  // --- speed ---
  function applySpeed() {
    const speed = ui.speed.valueAsNumber;
    ui.speedValue.textContent = `${fmt(speed, 1)} rad/s`;
    try {
      scene.setSpeed(speed);
    } catch (err) {
      showMessage(errorText(err));
    }
  }
  ui.speed.addEventListener('input', applySpeed);
  applySpeed();

  // --- buttons ---
  ui.play.addEventListener('click', () => setPlaying(!playing));
  ui.reset.addEventListener('click', () => {
    try {
      scene.setAngle(0);
      scene.resetCamera();
    } catch (err) {
      showMessage(errorText(err));
      return;
    }
    redraw();
    updateReadout();
  });
  document.getElementById('controls')?.addEventListener('submit', (e) => e.preventDefault());

  // --- camera: drag, or arrow keys on the focused canvas ---
  function orbit(dYaw, dPitch) {
    try {
      scene.orbit(dYaw, dPitch);
    } catch (err) {
      showMessage(errorText(err));
      return;
    }
    redraw();
  }
  let drag = null;
  ui.canvas.addEventListener('pointerdown', (e) => {
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
    ui.canvas.setPointerCapture(e.pointerId);
    ui.canvas.classList.add('dragging');
  });
  ui.canvas.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const dx = e.clientX - drag.x;
    const dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    // Grab and turn: dragging right swings the camera left, so the object follows the pointer.
    if (dx !== 0 || dy !== 0) orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL);
  });
  const endDrag = (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    drag = null;
    ui.canvas.classList.remove('dragging');
  };
  ui.canvas.addEventListener('pointerup', endDrag);
  ui.canvas.addEventListener('pointercancel', endDrag);
  ui.canvas.addEventListener('lostpointercapture', endDrag);

  const KEYS = { ArrowLeft: [1, 0], ArrowRight: [-1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
  ui.canvas.addEventListener('keydown', (e) => {
    const step = KEYS[e.key];
    if (!step || e.altKey || e.ctrlKey || e.metaKey) return;
    e.preventDefault(); // do not scroll the page
    const k = ORBIT_PER_KEY * (e.shiftKey ? 3 : 1);
    orbit(step[0] * k, step[1] * k);
  });

  // --- reduced motion: start paused, and pause if the setting is switched on ---
  reducedMotion.addEventListener('change', (e) => {
    if (e.matches && playing) setPlaying(false);
  });

  scene.draw();
  updateReadout();
  syncPlayButton();
  if (playing) start();
  document.documentElement.dataset.ready = 'true';
}

main().catch((err) => {
  showMessage(`The WebAssembly core could not start: ${errorText(err)}`);
  console.error(err);
});
