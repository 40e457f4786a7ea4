// The .wasm preload of the built pages: a classic script, not a module, that web/vite.config.js
// puts in the <head> of index.html and embed.html as
//   <script async src="./assets/wasm-preload-HASH.js" data-from="hash"
//           data-wasm="complex=./assets/complex_bg-HASH.wasm slerp=./assets/slerp_bg-HASH.wasm ...">
// The scene a page shows is in its address, known only at run time (index.html#slerp:
// data-from="hash"; embed.html?scene=slerp: "query"), so this script reads it the way the page
// does (app.js, embed.js; an unknown scene is the first one, the first pair) and adds a
// <link rel="preload" as="fetch" crossorigin> for that scene's module only. Its download then
// starts as soon as this tiny file has arrived, not after the page's scripts have run; the
// loader's own fetch (same URL, CORS mode, credentials) is handed the preloaded response.
(() => {
  const script = document.currentScript;
  if (!(script instanceof HTMLScriptElement) || !script.dataset.wasm) return;
  const files = new Map(script.dataset.wasm.split(' ').map((pair) => /** @type {[string, string]} */ (pair.split('='))));
  let id = null;
  if (script.dataset.from === 'query') {
    id = new URLSearchParams(location.search).get('scene');
  } else {
    const hash = location.hash.replace(/^#/, '');
    const at = hash.indexOf('?');
    id = at < 0 ? hash : hash.slice(0, at);
    try {
      id = decodeURIComponent(id);
    } catch {
      // a broken %-escape: no such scene
    }
  }
  const href = files.get(id) ?? files.values().next().value;
  if (!href) return;
  const link = document.createElement('link');
  link.rel = 'preload';
  link.as = 'fetch';
  link.type = 'application/wasm';
  link.crossOrigin = 'anonymous';
  link.href = href;
  document.head.append(link);
})();
