// Vite serves web/ in development (`npx vite`) and bundles it into ../dist (`make build`).
// The WebAssembly comes from ./pkg-scenes/<id> (one module per scene, wasm-pack --target web;
// the bench page: ./pkg); each loader finds its .wasm with `new URL('<id>_bg.wasm',
// import.meta.url)`, which Vite copies as a hashed asset.
import { defineConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { fileURLToPath } from 'node:url';
import fs from 'node:fs';
import path from 'node:path';

const here = (file) => fileURLToPath(new URL(file, import.meta.url));

/** The scene ids in the lecture's order, as lib/scene-modules.js lists their modules. */
const SCENE_IDS = [...fs.readFileSync(here('./lib/scene-modules.js'), 'utf8').matchAll(/^\s+'?([a-z-]+)'?: \[?\(\) => import\('\.\.\/pkg-scenes\//gm)].map((m) => m[1]);

/**
 * Starts the .wasm download with the page. Each scene has a module of its own
 * (lib/scene-modules.js: `assets/<id>_bg-HASH.wasm`), and a page preloads only the one of the
 * scene it shows:
 * - index.html and embed.html name the scene in their address, known only at run time: a tiny
 *   classic script (lib/wasm-preload.js, emitted as a hashed asset; no inline script, so the
 *   CSP holds) is put right after the CSP, `async`, with the scene-to-file table in its
 *   data-wasm attribute; it adds the `<link rel="preload" as="fetch" type="application/wasm"
 *   crossorigin>` for the scene in the address (the first scene if it names none it knows).
 * - A page with `<quat-playground scene="...">` elements (course.html) gets a static preload
 *   link for each scene named there.
 * - A .wasm that is no scene's (the bench page's web/pkg) is preloaded statically, as before.
 * The loader's own fetch (wasm-bindgen's init(): `fetch(new URL(...wasm, import.meta.url))`,
 * CORS mode, same-origin credentials) matches the preload's URL, mode and credentials, so
 * Chromium hands it the preloaded response: one request, compiled while it streams in.
 */
function preloadWasm() {
  let script = null;
  return {
    name: 'qp-preload-wasm',
    apply: 'build',
    buildStart() {
      script = this.emitFile({ type: 'asset', name: 'wasm-preload.js', source: fs.readFileSync(here('./lib/wasm-preload.js'), 'utf8') });
    },
    transformIndexHtml: {
      order: 'post',
      handler(html, ctx) {
        const wasm = Object.values(ctx.bundle ?? {}).filter((file) => file.type === 'asset' && file.fileName.endsWith('.wasm'));
        if (!wasm.length) return html;
        const sceneOf = (file) => SCENE_IDS.find((id) => file.fileName.startsWith(`assets/${id}_bg-`)) ?? null;
        const scenes = new Map(SCENE_IDS.map((id) => [id, wasm.find((file) => sceneOf(file) === id)]).filter(([, file]) => file));
        const link = (file) => `<link rel="preload" href="./${file.fileName}" as="fetch" type="application/wasm" crossorigin />`;
        const tags = wasm.filter((file) => !sceneOf(file)).map(link);
        const page = path.basename(ctx.filename);
        if (scenes.size && (page === 'index.html' || page === 'embed.html')) {
          const table = [...scenes].map(([id, file]) => `${id}=./${file.fileName}`).join(' ');
          tags.push(`<script async src="./${this.getFileName(script)}" data-from="${page === 'embed.html' ? 'query' : 'hash'}" data-wasm="${table}"></script>`);
        } else {
          const named = [...html.matchAll(/<quat-playground\b[^>]*\bscene="([a-z-]+)"/g)].map((m) => m[1]);
          for (const id of new Set(named)) if (scenes.has(id)) tags.push(link(scenes.get(id)));
        }
        if (!tags.length) return html;
        const links = tags.join('\n    ');
        const csp = html.match(/<meta\s+http-equiv="Content-Security-Policy"[^>]*>/);
        if (!csp) return html.replace('</head>', `    ${links}\n  </head>`);
        const at = csp.index + csp[0].length;
        return `${html.slice(0, at)}\n    ${links}${html.slice(at)}`;
      },
    },
  };
}

export default defineConfig({
  // Relative asset URLs, so dist/ works from any folder (a course site, GitHub Pages, a USB stick).
  base: './',
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    // Browsers with WebAssembly and ES modules; no legacy transforms needed.
    target: 'es2022',
    // Never inline the .wasm (or anything else) as a data: URL.
    assetsInlineLimit: 0,
    rolldownOptions: {
      // The full page, one scene for an iframe, the example course page, and the module of the
      // custom element, which keeps its name (quat-playground.js) so course pages can link it;
      // everything else gets a hashed name under assets/.
      input: {
        index: here('./index.html'),
        embed: here('./embed.html'),
        course: here('./course.html'),
        'quat-playground': here('./quat-playground.js'),
      },
      // Keep the element module's exports (an entry module's exports are its public API).
      preserveEntrySignatures: 'exports-only',
      output: {
        entryFileNames: (chunk) => (chunk.name === 'quat-playground' ? '[name].js' : 'assets/[name]-[hash].js'),
      },
    },
  },
  plugins: [
    preloadWasm(),
    // Offline after one visit: a Workbox service worker (dist/sw.js) that precaches every built
    // file (lib/offline.js registers it from the playground's pages only). A new build gets a
    // new sw.js; it waits until the reader chooses Reload, then replaces the old cache as a whole.
    VitePWA({
      strategies: 'generateSW',
      injectRegister: false,
      registerType: 'prompt',
      manifest: false,
      filename: 'sw.js',
      workbox: {
        cacheId: 'quaternion-playground',
        globPatterns: ['**/*.{html,js,css,wasm}'],
        // embed.html?scene=slerp&t=0.3 is embed.html: the query is for the page's script.
        ignoreURLParametersMatching: [/.*/],
        // The hashed assets are their own revision; the rest get a content hash in sw.js.
        dontCacheBustURLsMatching: /^assets\//,
        maximumFileSizeToCacheInBytes: 4 * 1024 * 1024,
        cleanupOutdatedCaches: true,
        clientsClaim: true,
        skipWaiting: false,
        navigateFallback: null,
        inlineWorkboxRuntime: true,
        sourcemap: false,
      },
    }),
  ],
  // The benchmark's JS peer libraries are imported lazily (import() in lib/bench-suite.js).
  // Listing them here makes the dev server pre-bundle them at start-up, instead of discovering
  // them at the first import() and reloading the page to re-optimize.
  // KaTeX and workbox-window are imported lazily too (lib/formula.js, lib/offline.js).
  optimizeDeps: {
    include: ['katex', 'workbox-window', 'gl-matrix', 'quaternion', 'three/src/math/Quaternion.js', 'three/src/math/Vector3.js', 'three/src/math/Matrix4.js'],
  },
  // The pages' Content-Security-Policy meta tags hold in dev too: Vite's dev client is a 'self'
  // script, and its HMR WebSocket to the same host and port is 'self' under CSP level 3
  // (default-src), so no connect-src ws: is needed. The CSS is a <link>, not a JS-imported
  // module, because Vite injects those as inline <style> in dev (style-src 'self').
});
