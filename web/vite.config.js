// Vite serves web/ in development (`npx vite`) and bundles it into web/dist (`npx vite build`).
// The WebAssembly core comes from ./pkg (wasm-pack --target web); its loader finds the .wasm
// with `new URL('quaternion_playground_bg.wasm', import.meta.url)`, which Vite copies as an asset.
import { defineConfig } from 'vite';

export default defineConfig({
  // Relative asset URLs, so dist/ works from any folder (a course site, GitHub Pages, a USB stick).
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    // Top-level await in main.js and the wasm-bindgen loader.
    target: 'es2022',
    // Never inline the .wasm (or anything else) as a data: URL.
    assetsInlineLimit: 0,
  },
  server: {
    // The page has a Content-Security-Policy meta tag; Vite's dev client needs only
    // 'self' scripts and a ws: connection (allowed there by connect-src).
    strictPort: false,
  },
});
