// What the layout suite measures, as functions that run in the page (page.evaluate), so that the
// same measurements serve Chromium (playwright-core) and Firefox (puppeteer-core).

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
