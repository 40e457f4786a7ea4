// Vite serves web/ in development (`npx vite`) and bundles it into ../dist (`make build`).
// The WebAssembly core comes from ./pkg (wasm-pack --target web); its loader finds the .wasm
// with `new URL('quaternion_playground_bg.wasm', import.meta.url)`, which Vite copies as an asset.
import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

const here = (file) => fileURLToPath(new URL(file, import.meta.url));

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
  // The benchmark's JS peer libraries are imported lazily (import() in lib/bench-suite.js).
  // Listing them here makes the dev server pre-bundle them at start-up, instead of discovering
  // them at the first import() and reloading the page to re-optimize.
  optimizeDeps: {
    include: ['gl-matrix', 'quaternion', 'three/src/math/Quaternion.js', 'three/src/math/Vector3.js', 'three/src/math/Matrix4.js'],
  },
  // The pages' Content-Security-Policy meta tags hold in dev too: Vite's dev client is a 'self'
  // script, and its HMR WebSocket to the same host and port is 'self' under CSP level 3
  // (default-src), so no connect-src ws: is needed. The CSS is a <link>, not a JS-imported
  // module, because Vite injects those as inline <style> in dev (style-src 'self').
});
