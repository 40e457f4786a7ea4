// A static host for the load benchmark (bench/load.mjs): serves a built dist/ from a sub-folder
// as GitHub Pages or any static host does, with gzip (level 9, computed once per file) for the
// browsers that accept it, the right Content-Type (application/wasm for the .wasm, which
// streaming compilation needs), `Access-Control-Allow-Origin: *` (for the sandboxed frame) and
// `Cache-Control: no-cache`. Each load of the benchmark runs in a fresh browser context, so
// every load is cold anyway.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { TYPES } from '../tests/e2e/static-server.mjs';

const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.wasm', '.json', '.svg', '.webmanifest']);

/**
 * Serves `dir` under `prefix` on a free port of 127.0.0.1. Returns `{ url (of the prefix),
 * origin, close() }`.
 */
export async function startGzipServer(dir, { prefix = '/playground/' } = {}) {
  const root = path.resolve(dir);
  const cache = new Map(); // file -> { mtime, raw, gz }
  const read = (file) => {
    const mtime = fs.statSync(file).mtimeMs;
    let entry = cache.get(file);
    if (!entry || entry.mtime !== mtime) {
      const raw = fs.readFileSync(file);
      entry = { mtime, raw, gz: COMPRESSIBLE.has(path.extname(file)) ? zlib.gzipSync(raw, { level: 9 }) : null };
      cache.set(file, entry);
    }
    return entry;
  };
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://localhost');
    const headers = { 'Cache-Control': 'no-cache', 'Access-Control-Allow-Origin': '*', Vary: 'Accept-Encoding' };
    let rel = url.pathname.startsWith(prefix) ? decodeURIComponent(url.pathname.slice(prefix.length)) : null;
    if (rel !== null && (rel === '' || rel.endsWith('/'))) rel += 'index.html';
    const file = rel === null ? null : path.resolve(root, rel);
    if (!file || !file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404, { ...headers, 'Content-Type': 'text/plain' });
      res.end('not found');
      return;
    }
    const { raw, gz } = read(file);
    headers['Content-Type'] = TYPES[path.extname(file)] ?? 'application/octet-stream';
    const body = gz && /\bgzip\b/.test(req.headers['accept-encoding'] ?? '') ? gz : raw;
    if (body === gz) headers['Content-Encoding'] = 'gzip';
    headers['Content-Length'] = body.length;
    res.writeHead(200, headers);
    res.end(req.method === 'HEAD' ? undefined : body);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const origin = `http://127.0.0.1:${server.address().port}`;
  return {
    url: `${origin}${prefix}`,
    origin,
    close: () =>
      new Promise((resolve) => {
        server.closeAllConnections?.();
        server.close(resolve);
      }),
  };
}
