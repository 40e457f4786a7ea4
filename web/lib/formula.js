// Formulas typeset by KaTeX, as MathML (which Chromium renders natively and which needs no
// inline styles, so the Content-Security-Policy can forbid them).
//
// KaTeX (about 75 kB gzipped, most of the page's JavaScript) is not needed for the first
// picture, so it is loaded after it: the first renderFormula() call asks for it once the next
// animation frame has been shown (a dynamic import, its own chunk). Until it arrives, each
// formula element remembers its latest TeX (data-tex) and is typeset when KaTeX is there;
// after that, renderFormula typesets at once, as before. If KaTeX cannot be loaded (offline
// with no cached copy), the TeX source is shown as plain text, and the next call tries again.

/** @type {null | typeof import('katex').default} */
let katex = null;
/** @type {null | Promise<void>} */
let loading = null;
/** element -> { tex, display }: the latest formula of each element, waiting for KaTeX. */
const waiting = new Map();

function typeset(element, tex, display) {
  katex.render(tex, element, { output: 'mathml', displayMode: display, throwOnError: false, strict: 'ignore' });
}

/** After the frame being drawn now has been shown: the next animation frame, then a task. */
const afterNextFrame = () =>
  new Promise((resolve) => {
    // A hidden page gets no animation frames: the timer starts the load anyway.
    const timer = setTimeout(resolve, 1000);
    requestAnimationFrame(() => {
      clearTimeout(timer);
      setTimeout(resolve, 0);
    });
  });

function load() {
  loading ??= afterNextFrame()
    .then(() => import('katex'))
    .then(
      (module) => {
        katex = module.default;
        for (const [element, { tex, display }] of waiting) typeset(element, tex, display);
        waiting.clear();
      },
      (err) => {
        console.warn(`the formula typesetter (KaTeX) could not be loaded, so formulas show as TeX: ${err?.message ?? err}`);
        for (const [element, { tex }] of waiting) element.textContent = tex;
        waiting.clear();
        loading = null;
      },
    );
  return loading;
}

/**
 * Renders the TeX source `tex` into `element`. Build `tex` from numbers with `f.tex` (format.js).
 * Before KaTeX has loaded (the first frame of a page), the element is typeset when it arrives.
 */
export function renderFormula(element, tex, { display = true } = {}) {
  if (element.dataset.tex === tex) return;
  element.dataset.tex = tex;
  if (katex) {
    waiting.delete(element);
    typeset(element, tex, display);
    return;
  }
  waiting.set(element, { tex, display });
  load();
}

/**
 * Resolves when every formula asked for so far is typeset (at once if there is none waiting).
 * The shell marks itself ready (data-ready) after this, so what it shows is complete.
 */
export function formulasTypeset() {
  return waiting.size && !katex ? load() : Promise.resolve();
}

// The TeX numbers live in format.js (one implementation for text and TeX); re-exported here for
// the scenes that still import them from this module. New code: `createFormat(settings).tex`.
export { texNumber, texSigned, texMatrix } from './format.js';
