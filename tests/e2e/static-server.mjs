// A plain static file server that behaves like GitHub Pages for the files of dist/: no
// server-side code, the right Content-Type (application/wasm for .wasm), and
// `Access-Control-Allow-Origin: *`, which a frame sandboxed with `allow-scripts` only (origin
// "null") needs to load its module scripts and .wasm. The files are served from a sub-folder
// (`prefix`), as on a course site. Misconfigured hosts, for the tests of load failures:
// `cors: false` leaves that header out (or `cors: (rel) => bool`, file by file), `types`
// overrides the Content-Type of some extensions, `hide: (rel) => bool` answers 404 for some
// files, and `fallback: 'html'` answers every missing file with index.html (200, text/html), as
// a host set up for a single-page app does.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

/** The Content-Type of each kind of file dist/ holds (also bench/gzip-server.mjs's). */
export const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.webmanifest': 'application/manifest+json',
};

/**
 * Serves `dir` under `prefix` (e.g. "/courses/vgp334/playground/") on a free port of `host`.
 * `extra` maps further paths to `{ type, body }` (a host page of another origin, for tests).
 * Returns `{ url (of the prefix), origin, close() }`.
 */
export async function startStaticServer(dir, { prefix = '/', cors = true, host = '127.0.0.1', extra = {}, types = {}, hide = () => false, fallback = null } = {}) {
  const root = path.resolve(dir);
  const typeOf = { ...TYPES, ...types };
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://localhost');
    const headers = { 'Cache-Control': 'no-store' };
    const rel0 = url.pathname.startsWith(prefix) ? url.pathname.slice(prefix.length) : url.pathname;
    if (typeof cors === 'function' ? cors(rel0) : cors) headers['Access-Control-Allow-Origin'] = '*';
    if (Object.hasOwn(extra, url.pathname)) {
      const page = extra[url.pathname];
      res.writeHead(200, { ...headers, 'Content-Type': page.type ?? 'text/html; charset=utf-8' });
      res.end(page.body);
      return;
    }
    if (!url.pathname.startsWith(prefix)) {
      res.writeHead(404, headers);
      res.end('not found');
      return;
    }
    let rel = decodeURIComponent(url.pathname.slice(prefix.length));
    if (rel === '' || rel.endsWith('/')) rel += 'index.html';
    const file = path.resolve(root, rel);
    if (!file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile() || hide(rel)) {
      if (fallback === 'html') {
        res.writeHead(200, { ...headers, 'Content-Type': TYPES['.html'] });
        fs.createReadStream(path.join(root, 'index.html')).pipe(res);
        return;
      }
      res.writeHead(404, headers);
      res.end('not found');
      return;
    }
    res.writeHead(200, { ...headers, 'Content-Type': typeOf[path.extname(file)] ?? 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((resolve) => server.listen(0, host, resolve));
  const origin = `http://${host}:${server.address().port}`;
  return { url: `${origin}${prefix}`, origin, close: () => new Promise((resolve) => server.close(resolve)) };
}
