// Starting a WebAssembly module (each scene's: lib/scene-modules.js), and saying in plain words
// why it failed when it does (README, "Embedding", "When loading fails").
//
// The loader fetches the .wasm itself, with the same URL, CORS mode and credentials as the
// page's <link rel="preload" as="fetch" crossorigin> (so the preloaded response is used: still
// one request), looks at the answer, and hands the response to wasm-bindgen's init(). What it
// tells apart:
// - the fetch itself fails: a CORS refusal (a second, no-cors request to the same address gets
//   an answer) or no answer at all;
// - an HTTP error (404: the file is missing);
// - an HTML page instead of the file (a host that answers every address with a page);
// - bytes that are not WebAssembly;
// - a wrong Content-Type with the right bytes: wasm-bindgen then compiles from the downloaded
//   bytes instead of while streaming, which works, so this is a notice, not a failure.
import { el, errorText } from './dom.js';

/** What the host must send, said once for every message. */
const CORS_FIX = 'The host of the playground must send the header "Access-Control-Allow-Origin: *" with the files of its folder (GitHub Pages does), or this page must come from the same origin as the playground.';
const MISSING_FIX = 'Copy the whole dist/ folder of `make build` to the host, assets/ included, and keep its files together.';
const TYPE_FIX = 'The host must send .wasm files with "Content-Type: application/wasm".';

/** A load failure: `reason` and `fix` are sentences for the page; `kind` for scripts and tests. */
export class LoadError extends Error {
  constructor(kind, reason, fix) {
    super(`${reason} ${fix}`);
    this.name = 'LoadError';
    this.kind = kind;
    this.reason = reason;
    this.fix = fix;
  }
}

/** The media type of a response, without its parameters, in lower case ('' if none). */
const mediaType = (response) => (response.headers.get('Content-Type') ?? '').split(';')[0].trim().toLowerCase();

/** Why a fetch of `url` threw: CORS (the server answers a no-cors request) or no answer. */
async function fetchFailure(url, what) {
  let answered = false;
  try {
    await fetch(url, { mode: 'no-cors', cache: 'no-store' });
    answered = true;
  } catch {
    // no answer at all
  }
  const where = globalThis.origin === 'null' ? 'this frame (sandboxed, so its origin is "null" and every file is a cross-origin fetch)' : `this page (origin ${globalThis.origin})`;
  if (answered) {
    return new LoadError('cors', `${what} ${url} was blocked by CORS: the server did not send Access-Control-Allow-Origin, which ${where} needs.`, CORS_FIX);
  }
  return new LoadError('network', `${what} ${url} could not be fetched: the server did not answer (offline, or a wrong address).`, 'Check the connection, and that the playground is served at that address.');
}

/**
 * Fetches the .wasm at `url` and starts it with `init` (a wasm-bindgen module's default export).
 * Resolves with `{ exports, notice }` (`notice`: a sentence, or '' when all is well); rejects with
 * a LoadError saying what went wrong and how to fix it.
 * @param {(options: { module_or_path: Response }) => Promise<any>} init
 * @param {string} url
 * @returns {Promise<{ exports: any, notice: string }>}
 */
export async function startWasm(init, url) {
  const what = 'The WebAssembly file';
  let response;
  try {
    response = await fetch(url);
  } catch {
    throw await fetchFailure(url, what);
  }
  if (!response.ok) {
    throw new LoadError('http', `${what} ${url} could not be loaded: the server answered ${response.status} ${response.statusText}`.trim() + '.', MISSING_FIX);
  }
  const type = mediaType(response);
  if (type === 'text/html') {
    throw new LoadError('html', `${what} ${url} could not be loaded: the server sent an HTML page (Content-Type text/html) instead, so the file is probably missing there.`, `${MISSING_FIX} ${TYPE_FIX}`);
  }
  let exports;
  try {
    // wasm-bindgen compiles while the file streams in when the type is application/wasm, and
    // from the downloaded bytes otherwise.
    exports = await init({ module_or_path: response });
  } catch (err) {
    if (err instanceof WebAssembly.CompileError) {
      throw new LoadError('not-wasm', `${what} ${url} could not be loaded: it is not WebAssembly (the server sent Content-Type ${type || 'none'}): ${errorText(err)}`, `${MISSING_FIX} ${TYPE_FIX}`);
    }
    throw new LoadError('start', `The WebAssembly core could not start: ${errorText(err)}`, 'Use a browser with WebAssembly (any current one), and keep the files of one build together.');
  }
  const notice = type === 'application/wasm' ? '' : `The server sent the WebAssembly file as ${type || 'a file with no Content-Type'}; it must send Content-Type application/wasm. The scene works, but it starts more slowly.`;
  if (notice) console.warn(notice);
  return { exports, notice };
}

/** A scene's script (a chunk of the build) could not be imported. */
export function scriptFailure(err) {
  return new LoadError('script', `The scene's script could not be loaded: ${errorText(err)}.`, `${CORS_FIX} ${MISSING_FIX}`);
}

/**
 * The plain message shown in place of the scene when loading failed: what happened, and the
 * fix. `error` is a LoadError or anything thrown.
 */
export function loadFailure(error) {
  const cause = error instanceof LoadError ? error.reason : `The playground could not start: ${errorText(error)}`;
  const fix = error instanceof LoadError ? error.fix : 'Reload the page; if this stays, see the browser console.';
  return el(
    'div',
    { class: 'load-failure', role: 'alert', dataset: { loadFailure: error instanceof LoadError ? error.kind : 'start' } },
    el('p', { class: 'load-failure-title' }, 'This scene of Quaternion Playground could not start.'),
    el('p', { class: 'load-failure-cause' }, cause),
    el('p', { class: 'load-failure-fix' }, el('strong', {}, 'Fix: '), fix),
  );
}
