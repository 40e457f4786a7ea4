// Helpers for the end-to-end test: Vite (dev server, build, preview) and playwright-core, both
// loaded from web/node_modules so the test needs no install of its own.
import { createRequire } from 'node:module';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const repoDir = path.resolve(here, '../..');
/** The page's folder; QP_WEB_DIR points the test at another copy (e.g. a patched pkg). */
export const webDir = path.resolve(process.env.QP_WEB_DIR ?? path.join(repoDir, 'web'));

const requireFromWeb = createRequire(path.join(webDir, 'package.json'));

function resolveFromWeb(specifier) {
  try {
    return requireFromWeb.resolve(specifier);
  } catch (err) {
    throw new Error(
      `cannot find ${specifier} in ${path.join(webDir, 'node_modules')}: run \`npm ci\` in web/ (${err.message})`,
    );
  }
}

/** Vite's Node API (ESM only), from web/node_modules/vite. */
export async function loadVite() {
  return import(pathToFileURL(resolveFromWeb('vite')).href);
}

/** playwright-core's `chromium`, from web/node_modules/playwright-core. */
export async function loadChromium() {
  const dir = path.dirname(resolveFromWeb('playwright-core/package.json'));
  const module = await import(pathToFileURL(path.join(dir, 'index.mjs')).href);
  return module.chromium ?? module.default.chromium;
}

export const CHROMIUM_PATH = process.env.QP_CHROMIUM ?? '/usr/bin/chromium';
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

export async function launchBrowser() {
  if (!fs.existsSync(CHROMIUM_PATH)) {
    throw new Error(`${CHROMIUM_PATH} is missing: apt-get install -y chromium chromium-driver`);
  }
  const chromium = await loadChromium();
  return chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS, headless: true });
}

/**
 * Fails early, with the reason, when web/pkg is missing or its JavaScript does not parse
 * (for instance a Rust doc comment containing the two characters `*` `/`, which wasm-bindgen
 * copies into a JSDoc block and so ends it early).
 */
export function checkPackage() {
  const js = path.join(webDir, 'pkg', 'quaternion_playground.js');
  const wasm = path.join(webDir, 'pkg', 'quaternion_playground_bg.wasm');
  for (const file of [js, wasm]) {
    if (!fs.existsSync(file)) {
      throw new Error(
        `${file} is missing: build it with \`wasm-pack build --target web --out-dir web/pkg --release\``,
      );
    }
  }
  const check = spawnSync(process.execPath, ['--check', js], { encoding: 'utf8' });
  if (check.status !== 0) {
    throw new Error(`${js} is not valid JavaScript, so the page cannot load it:\n${check.stderr.trim()}`);
  }
}

function listeningUrl(httpServer) {
  const address = httpServer?.address();
  if (!address || typeof address === 'string') throw new Error(`unexpected server address ${address}`);
  return `http://127.0.0.1:${address.port}/`;
}

/** `vite` (the dev server) on a free port of 127.0.0.1, rooted at web/. */
export async function startDevServer() {
  const vite = await loadVite();
  const server = await vite.createServer({
    root: webDir,
    configFile: path.join(webDir, 'vite.config.js'),
    logLevel: 'warn',
    clearScreen: false,
    server: { host: '127.0.0.1', port: 0, strictPort: true, open: false },
  });
  await server.listen();
  return { url: listeningUrl(server.httpServer), close: () => server.close() };
}

/**
 * `vite build` into `outDir` (outside the repository, so the test leaves web/dist alone), with
 * `build` options and `plugins` merged into vite.config.js's (the bench page, a changed build).
 */
export async function buildDist(outDir, { build = {}, plugins = [] } = {}) {
  const vite = await loadVite();
  await vite.build({
    root: webDir,
    configFile: path.join(webDir, 'vite.config.js'),
    logLevel: 'warn',
    clearScreen: false,
    build: { outDir, emptyOutDir: true, ...build },
    plugins,
  });
}

/** `vite preview` of a built `outDir` on a free port of 127.0.0.1. */
export async function startPreview(outDir) {
  const vite = await loadVite();
  const server = await vite.preview({
    root: webDir,
    configFile: path.join(webDir, 'vite.config.js'),
    logLevel: 'warn',
    clearScreen: false,
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: true, open: false },
  });
  return {
    url: listeningUrl(server.httpServer),
    close: () => new Promise((resolve) => server.httpServer.close(() => resolve())),
  };
}
