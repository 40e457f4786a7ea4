// What the page tests measure in the page, as functions that run there (page.evaluate), so that
// the same measurements serve Chromium (playwright-core) and Firefox (puppeteer-core): the
// layout's boxes, a screenshot's edge pixels, how much of a canvas is drawn; and the claims of
// the layout suite on those boxes (layout.test.mjs, layout-firefox.test.mjs).
import assert from 'node:assert/strict';

/** Half a pixel: boxes are compared in CSS px, rounded by the layout to device pixels. */
export const PX = 0.5;
const inside = (box, m) => box.left >= -PX && box.top >= -PX && box.right <= m.viewport.width + PX && box.bottom <= m.viewport.height + PX;
const describeBox = (b) => `[${b.left.toFixed(0)}, ${b.top.toFixed(0)}]–[${b.right.toFixed(0)}, ${b.bottom.toFixed(0)}]`;

/** No text is drawn over other text, and the page does not scroll sideways. */
export function assertNoOverlapOrSideScroll(m, where) {
  assert.deepEqual(m.overlaps, [], `${where}: text drawn over text`);
  assert.ok(m.scroll.width <= m.viewport.width + PX, `${where}: the page scrolls sideways (${m.scroll.width} px wide in a ${m.viewport.width} px viewport)`);
}

/**
 * What a lecture-hall slide misses (an empty list when it is right): the picture and every
 * formula wholly in the viewport at the top of the page, the formulas beside the picture and
 * not wider than their boxes, the picture at least 45 % of the width.
 */
export function slideMisses(m, where) {
  const misses = [];
  if (!inside(m.picture, m)) misses.push(`${where}: the picture ${describeBox(m.picture)} is not wholly in the ${m.viewport.width}×${m.viewport.height} viewport`);
  if (m.picture.width < 0.45 * m.viewport.width) misses.push(`${where}: the picture is only ${m.picture.width.toFixed(0)} px wide`);
  for (const f of m.formulas) {
    if (!inside(f, m)) misses.push(`${where}: a formula ${describeBox(f)} is not wholly in the viewport`);
    if (f.overflow) misses.push(`${where}: a formula is wider than its box`);
    if (f.left < m.picture.right - PX) misses.push(`${where}: a formula is not beside the picture (left ${f.left.toFixed(0)} < picture right ${m.picture.right.toFixed(0)})`);
  }
  return misses;
}

/** A phone's scene header: title and intro the full width, the share buttons below the title. */
export function assertStackedHeader(m, where) {
  const { box, title, intro, share } = m.header;
  assert.ok(title.width >= 0.8 * box.width, `${where}: the title is ${title.width.toFixed(0)} px of the header's ${box.width.toFixed(0)}`);
  if (intro) assert.ok(intro.width >= 0.8 * box.width, `${where}: the intro is ${intro.width.toFixed(0)} px of the header's ${box.width.toFixed(0)}`);
  if (share) assert.ok(share.top >= title.bottom - PX, `${where}: the share buttons (top ${share.top.toFixed(0)}) are not below the title (bottom ${title.bottom.toFixed(0)})`);
}

/** The picture starts on the first screen. */
export function assertPictureOnFirstScreen(m, where) {
  assert.ok(m.picture.top < m.viewport.height, `${where}: the picture starts at ${m.picture.top.toFixed(0)} px, below the first screen (${m.viewport.height} px)`);
}

/**
 * The boxes of a mounted scene, in CSS px of the viewport: the viewport, the page's scroll size,
 * the canvas box, every formula box (with whether its content overflows), the scene header's
 * parts, and every pair of overlapping text boxes (text that is drawn over other text).
 */
export function measureScene() {
  const rect = (e) => {
    if (!e) return null;
    const r = e.getBoundingClientRect();
    return { left: r.left, top: r.top + window.scrollY, right: r.right, bottom: r.bottom + window.scrollY, width: r.width, height: r.height };
  };
  const root = document.getElementById('scene-root') ?? document.querySelector('.scene-root');
  const visible = (e) => {
    const s = getComputedStyle(e);
    return s.visibility !== 'hidden' && s.display !== 'none' && e.getClientRects().length > 0;
  };
  const clips = new Map();
  /** The part of the viewport where `e`'s content can be seen: its clipping ancestors' boxes. */
  function clipOf(e) {
    if (!e || e === document.documentElement) return { left: -Infinity, top: -Infinity, right: Infinity, bottom: Infinity };
    if (clips.has(e)) return clips.get(e);
    const outer = clipOf(e.parentElement);
    const s = getComputedStyle(e);
    let clip = outer;
    if (e !== document.body && (s.overflowX !== 'visible' || s.overflowY !== 'visible')) {
      const r = e.getBoundingClientRect();
      clip = { left: Math.max(outer.left, r.left), top: Math.max(outer.top, r.top), right: Math.min(outer.right, r.right), bottom: Math.min(outer.bottom, r.bottom) };
    }
    clips.set(e, clip);
    return clip;
  }
  // Text boxes: the rectangles of each text node's lines (not inside typeset math, whose glyphs
  // overlap by design, and not inside a scroller that clips them).
  const texts = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const parent = node.parentElement;
    if (!parent || !node.textContent.trim() || parent.closest('.katex, math, script, style, dialog:not([open]), [hidden], .visually-hidden, option')) continue;
    if (!visible(parent)) continue;
    const range = document.createRange();
    range.selectNodeContents(node);
    const clip = clipOf(parent);
    for (const r of range.getClientRects()) {
      // What is drawn: the line's box inside every ancestor that clips (a clamped intro, a scroller).
      const box = { left: Math.max(r.left, clip.left), top: Math.max(r.top, clip.top), right: Math.min(r.right, clip.right), bottom: Math.min(r.bottom, clip.bottom) };
      if (box.right - box.left < 1 || box.bottom - box.top < 1) continue;
      texts.push({ element: parent, text: node.textContent.trim().slice(0, 40), ...box });
    }
  }
  const overlaps = [];
  for (let i = 0; i < texts.length && overlaps.length < 10; i++) {
    for (let j = i + 1; j < texts.length; j++) {
      const a = texts[i];
      const b = texts[j];
      if (a.element === b.element) continue;
      const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
      const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
      // More than a few pixels each way: not just touching line boxes.
      if (w > 3 && h > 3) overlaps.push(`${JSON.stringify(a.text)} and ${JSON.stringify(b.text)} overlap by ${w.toFixed(0)}×${h.toFixed(0)} px`);
    }
  }
  const header = root?.querySelector('.scene-header');
  return {
    scene: root?.dataset.scene ?? null,
    viewport: { width: window.innerWidth, height: window.innerHeight },
    scroll: { width: document.documentElement.scrollWidth, height: document.documentElement.scrollHeight },
    picture: rect(root?.querySelector('.canvas-box')),
    formulas: Array.from(root?.querySelectorAll('.formula') ?? [])
      .filter(visible)
      .map((e) => ({ ...rect(e), overflow: e.hasAttribute('data-overflow') || e.scrollWidth > e.clientWidth + 1, scale: Number(e.style.getPropertyValue('--formula-scale') || 1) })),
    header: header && {
      box: rect(header),
      title: rect(header.querySelector('.scene-title')),
      intro: rect(header.querySelector('.scene-intro')),
      share: rect(header.querySelector('.share')),
    },
    overlaps,
  };
}

/** Statistics of a decoded screenshot (base64 PNG) of the canvas box: pixels near `rgb` on its edge. */
export async function edgePixels({ png, rgb, tolerance = 60, band = 4 }) {
  const image = new Image();
  image.src = `data:image/png;base64,${png}`;
  await image.decode();
  const canvas = document.createElement('canvas');
  canvas.width = image.width;
  canvas.height = image.height;
  const ctx = canvas.getContext('2d');
  ctx.drawImage(image, 0, 0);
  const { data, width, height } = ctx.getImageData(0, 0, image.width, image.height);
  let edge = 0;
  let near = 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const inBand = x < band || y < band || x >= width - band || y >= height - band;
      // Leave out the rounded corners.
      const corner = (x < 16 || x >= width - 16) && (y < 16 || y >= height - 16);
      if (!inBand || corner) continue;
      edge += 1;
      const i = 4 * (y * width + x);
      if (Math.abs(data[i] - rgb[0]) <= tolerance && Math.abs(data[i + 1] - rgb[1]) <= tolerance && Math.abs(data[i + 2] - rgb[2]) <= tolerance) near += 1;
    }
  }
  return { edge, near, fraction: near / Math.max(1, edge) };
}

/**
 * The fraction of a scene canvas's pixels that differ from `background` (RGB; by default the
 * canvas's first pixel) by more than 24 in sum, read back in the page. `selector` finds the
 * canvas, inside the shadow root of `host` when given (an element). Runs in the page:
 * `scope.evaluate(drawnFraction, { host })`, in Chromium (a page or a frame) and Firefox.
 */
export function drawnFraction({ selector = '.scene-canvas', host = null, background = null } = {}) {
  const root = host ? document.querySelector(host)?.shadowRoot : document;
  const canvas = root?.querySelector(selector);
  if (!canvas || !canvas.width || !canvas.height) return 0;
  const copy = document.createElement('canvas');
  copy.width = canvas.width;
  copy.height = canvas.height;
  const c = copy.getContext('2d');
  c.drawImage(canvas, 0, 0);
  const d = c.getImageData(0, 0, copy.width, copy.height).data;
  const [r0, g0, b0] = background ?? [d[0], d[1], d[2]];
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - r0) + Math.abs(d[i + 1] - g0) + Math.abs(d[i + 2] - b0) > 24) n++;
  return n / (d.length / 4);
}
