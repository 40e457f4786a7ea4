// End-to-end tests of embedding that fails loudly and fits (item 7 of issue 11), on dist/ served
// by tests/e2e/static-server.mjs, with host pages on a second origin (http://localhost:...):
// - each way loading can fail (no Access-Control-Allow-Origin, a wrong Content-Type for the
//   .js or the .wasm, a missing .wasm, an HTML page instead of it) gives a visible message in
//   the frame and in the element naming the cause and the fix, never a blank or 0x0 box;
// - the frame posts its content height to an allowed host (never to another), and a host that
//   uses it has a frame without a scroll bar of its own, also after the content changes;
// - compact=1 shows the picture, the formula and the controls, and nothing else;
// - the calculator in a 400 px column stacks its panels, at a sane height;
// - "Copy embed code" leaves out the copier's display settings unless asked.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { launchBrowser, repoDir } from './server.mjs';
import { startStaticServer } from './static-server.mjs';
import { drawnFraction } from './layout-probe.mjs';
import { VIEWPORT, screenshot } from './harness.mjs';

const DIST = path.join(repoDir, 'dist');
const PREFIX = '/courses/vgp334/playground/';

let browser;
let site; // dist/ as a good host serves it (Access-Control-Allow-Origin: *, application/wasm)
const servers = [];

before(async () => {
  assert.ok(fs.existsSync(path.join(DIST, 'embed-check.js')), `${DIST} is missing or old: run \`make build\` first`);
  site = await startStaticServer(DIST, { prefix: PREFIX });
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close().catch(() => {});
  await site?.close();
  for (const s of servers) await s.close();
});

const page = (title, body, head = '') => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>${title}</title><link rel="icon" href="data:,">${head}</head><body><main><h1>${title}</h1>${body}</main></body></html>`;

/**
 * A host page server on localhost (another origin than the playground's 127.0.0.1), whose
 * pages are made by `make(hostOrigin)`: `{ '/path': { body, type? } }`.
 */
async function hostServer(make) {
  const pages = {};
  const server = await startStaticServer(DIST, { host: 'localhost', prefix: '/nothing/', extra: pages });
  Object.assign(pages, make(server.origin));
  servers.push(server);
  return server;
}

/** A playground host configured as in `options` (static-server.mjs's misconfigurations). */
async function playgroundHost(options) {
  const server = await startStaticServer(DIST, { prefix: PREFIX, ...options });
  servers.push(server);
  return server;
}

/** A new page recording console errors, page errors and CSP violations. */
async function open(url, { viewport = VIEWPORT, wait = null } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const p = await context.newPage();
  p.setDefaultTimeout(10_000);
  const problems = [];
  p.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') problems.push(`console.${msg.type()}: ${msg.text()}`);
  });
  p.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  await context.addInitScript(() => {
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__cspViolations.push(`${e.violatedDirective} blocked ${e.blockedURI || '(inline)'}`));
  });
  await p.goto(url);
  if (wait) await p.waitForFunction(wait);
  return { context, page: p, problems };
}

async function noCsp(p) {
  const found = [];
  for (const frame of p.frames()) found.push(...(await frame.evaluate(() => window.__cspViolations ?? []).catch(() => [])));
  assert.deepEqual(found, [], 'no CSP violation');
}

/** The frame of `p` showing embed.html. */
const embedFrame = (p) => p.frames().find((f) => f.url().includes('embed.html'));

/** The fraction of non-background pixels of the scene canvas in `scope` (a page or frame). */
const drawn = (scope, host = null) => scope.evaluate(drawnFraction, { host });

/** The failure box in `scope` (inside the shadow root of `host` when given), once shown. */
async function failureIn(scope, host = null) {
  await scope.waitForFunction((host) => (host ? document.querySelector(host)?.shadowRoot : document)?.querySelector('.load-failure'), host, { timeout: 10_000 });
  return scope.evaluate((host) => {
    const box = (host ? document.querySelector(host).shadowRoot : document).querySelector('.load-failure');
    const r = box.getBoundingClientRect();
    const style = getComputedStyle(box);
    return { kind: box.dataset.loadFailure, role: box.getAttribute('role'), text: box.textContent, width: r.width, height: r.height, visible: style.display !== 'none' && style.visibility !== 'hidden' };
  }, host);
}

/** A host page with a sandboxed frame and an element, both from `playground`. */
const failurePages = (playground) => (origin) => ({
  '/frame.html': { body: page('A frame', `<iframe id="f" title="Slerp" sandbox="allow-scripts" width="800" height="500" src="${playground.url}embed.html?scene=slerp&amp;origins=${encodeURIComponent(origin)}"></iframe>`) },
  '/element.html': { body: page('An element', '<div class="col"><quat-playground id="e" scene="slerp"></quat-playground></div>', `<script type="module" src="${playground.url}quat-playground.js"></script>`) },
});

/** The messages of each way loading fails: what the frame and the element must say. */
const FIX_CORS = /Fix: The host of the playground must send the header "Access-Control-Allow-Origin: \*" with the files of its folder/;
const FIX_COPY = /Fix: Copy the whole dist\/ folder of `make build` to the host, assets\/ included/;

describe('when loading fails, the frame and the element say why and how to fix it', () => {
  test('a host without Access-Control-Allow-Origin: the sandboxed frame names CORS and the header to send', async () => {
    const playground = await playgroundHost({ cors: false });
    const hosts = await hostServer(failurePages(playground));
    const { context, page: p } = await open(`${hosts.origin}/frame.html`);
    await p.waitForFunction(() => document.getElementById('f').contentWindow);
    const frame = embedFrame(p);
    const box = await failureIn(frame);
    assert.equal(box.kind, 'cors', `the kind of failure: ${box.text}`);
    assert.equal(box.role, 'alert');
    // Hand-written: the file that failed, the cause, and why the frame needs the header.
    assert.match(box.text, /The playground's script http:\/\/127\.0\.0\.1:\d+\/courses\/vgp334\/playground\/assets\/embed-[\w-]+\.js was blocked by CORS: the server did not send Access-Control-Allow-Origin/);
    assert.match(box.text, /sandboxed, so its origin is "null"/);
    assert.match(box.text, FIX_CORS);
    assert.ok(box.visible && box.width > 300 && box.height > 60, `the message is a visible box: ${box.width} x ${box.height}`);
    await screenshot(p, 'embed-fail-cors-frame');
    await noCsp(p);
    await context.close();
  });

  test('a host without Access-Control-Allow-Origin: the element is never upgraded, and the link of the copied snippet shows instead of a 0x0 box', async () => {
    const playground = await playgroundHost({ cors: false });
    // The snippet as "Copy embed code" gives it, on the playground's own page (same origin: it works there).
    const { context: c0, page: own } = await open(`${playground.url}index.html#slerp?v=1&t=0.4&play=0`, { wait: () => document.documentElement.dataset.ready === 'true' });
    await own.locator('[data-action="copy-embed"]').click();
    const snippet = await own.locator('[data-share="element"]').inputValue();
    await c0.close();
    const hosts = await hostServer(() => ({ '/pasted.html': { body: page('A pasted snippet', snippet) } }));
    const { context, page: p, problems } = await open(`${hosts.origin}/pasted.html`);
    await p.waitForLoadState('load');
    await p.waitForTimeout(500);
    const seen = await p.evaluate(() => {
      const e = document.querySelector('quat-playground');
      const link = e.querySelector('a');
      const r = e.getBoundingClientRect();
      return { defined: !!customElements.get('quat-playground'), width: r.width, height: r.height, link: link?.textContent, href: link?.href };
    });
    assert.equal(seen.defined, false, 'no code of the playground ran');
    assert.ok(seen.width > 50 && seen.height > 10, `the element is not 0x0: ${seen.width} x ${seen.height}`);
    assert.equal(seen.link, 'Quaternion Playground: Interpolation: lerp, nlerp, slerp', 'the link names the scene (its title in scenes/slerp.js)');
    assert.ok(seen.href.startsWith(`${playground.url}index.html#slerp?v=1&`) && seen.href.includes('&t=0.4&'), `the link opens the scene, with its state, on the playground itself: ${seen.href}`);
    assert.ok(problems.some((m) => /blocked by CORS policy/.test(m)), `the browser console says CORS: ${problems.join(' | ')}`);
    await context.close();
  });

  test('a .wasm without Access-Control-Allow-Origin (the scripts have it): frame and element name the .wasm and CORS', async () => {
    const playground = await playgroundHost({ cors: (rel) => !rel.endsWith('.wasm') });
    const hosts = await hostServer(failurePages(playground));
    for (const [where, url, host] of [
      ['frame', '/frame.html', null],
      ['element', '/element.html', '#e'],
    ]) {
      const { context, page: p } = await open(`${hosts.origin}${url}`);
      const scope = host ? p : (await p.waitForFunction(() => document.getElementById('f').contentWindow), embedFrame(p));
      const box = await failureIn(scope, host);
      assert.equal(box.kind, 'cors', `${where}: ${box.text}`);
      assert.match(box.text, /The WebAssembly file http:\/\/127\.0\.0\.1:\d+\/courses\/vgp334\/playground\/assets\/slerp_bg-[\w-]+\.wasm was blocked by CORS/, where);
      assert.match(box.text, host ? /which this page \(origin http:\/\/localhost:\d+\) needs/ : /sandboxed, so its origin is "null"/, where);
      assert.match(box.text, FIX_CORS, where);
      assert.ok(box.width > 300 && box.height > 60, `${where}: a visible box, ${box.width} x ${box.height}`);
      if (host) {
        const size = await p.evaluate(() => document.getElementById('e').getBoundingClientRect().height);
        assert.ok(size > 60, `the element is not 0 high: ${size}`);
      }
      await noCsp(p);
      await context.close();
    }
  });

  test('a .js sent as text/plain: the frame names the Content-Type and the one to send', async () => {
    const playground = await playgroundHost({ types: { '.js': 'text/plain' } });
    const hosts = await hostServer(failurePages(playground));
    const { context, page: p } = await open(`${hosts.origin}/frame.html`);
    await p.waitForFunction(() => document.getElementById('f').contentWindow);
    const box = await failureIn(embedFrame(p));
    assert.equal(box.kind, 'mime', box.text);
    assert.match(box.text, /embed-[\w-]+\.js could not be loaded: the server sent Content-Type text\/plain; a module script must be sent as text\/javascript/);
    assert.match(box.text, /Fix: The host must send \.js files with "Content-Type: text\/javascript"/);
    await context.close();
  });

  test('a missing .wasm (404), and an HTML page in its place: frame and element say the file is missing', async () => {
    const cases = [
      ['404', { hide: (rel) => rel.endsWith('.wasm') }, 'http', /\.wasm could not be loaded: the server answered 404 Not Found\./],
      ['an HTML page', { hide: (rel) => rel.endsWith('.wasm'), fallback: 'html' }, 'html', /\.wasm could not be loaded: the server sent an HTML page \(Content-Type text\/html\) instead, so the file is probably missing there/],
    ];
    for (const [what, options, kind, cause] of cases) {
      const playground = await playgroundHost(options);
      const hosts = await hostServer(failurePages(playground));
      for (const [where, url, host] of [
        ['frame', '/frame.html', null],
        ['element', '/element.html', '#e'],
      ]) {
        const { context, page: p } = await open(`${hosts.origin}${url}`);
        const scope = host ? p : (await p.waitForFunction(() => document.getElementById('f').contentWindow), embedFrame(p));
        const box = await failureIn(scope, host);
        assert.equal(box.kind, kind, `${what}, ${where}: ${box.text}`);
        assert.match(box.text, cause, `${what}, ${where}`);
        assert.match(box.text, FIX_COPY, `${what}, ${where}`);
        assert.ok(box.width > 300 && box.height > 60, `${what}, ${where}: a visible box, ${box.width} x ${box.height}`);
        await context.close();
      }
    }
  });

  test('a .wasm sent as text/plain still runs (compiled from its bytes), and frame and element say which Content-Type to send', async () => {
    const playground = await playgroundHost({ types: { '.wasm': 'text/plain' } });
    const hosts = await hostServer(failurePages(playground));
    const notice = 'The server sent the WebAssembly file as text/plain; it must send Content-Type application/wasm. The scene works, but it starts more slowly.';
    const { context, page: p } = await open(`${hosts.origin}/frame.html`);
    await p.frameLocator('#f').locator('html[data-ready="true"]').waitFor();
    const frame = embedFrame(p);
    assert.ok((await drawn(frame)) > 0.05, 'the frame draws');
    assert.equal(await frame.evaluate(() => document.getElementById('app-status').textContent), notice);
    const status = await frame.evaluate(() => document.getElementById('app-status').getBoundingClientRect());
    assert.ok(status.width > 200 && status.height > 20, `the notice is visible: ${status.width} x ${status.height}`);
    await context.close();
    const el = await open(`${hosts.origin}/element.html`, { wait: () => document.getElementById('e').dataset.ready === 'true' });
    assert.ok((await drawn(el.page, '#e')) > 0.05, 'the element draws');
    assert.equal(await el.page.evaluate(() => document.getElementById('e').shadowRoot.querySelector('.app-status').textContent), notice);
    await el.context.close();
  });
});

/** A host page that sizes its frame from the frame's resize messages (the README's lines). */
const RESIZE_HOST = `window.__heights = [];
const frame = document.getElementById('f');
addEventListener('message', (e) => {
  if (e.source !== frame.contentWindow || !e.data || e.data.type !== 'quat-playground:resize') return;
  window.__heights.push(e.data.height);
  if (frame.dataset.follow === '1') frame.style.height = e.data.height + 'px';
});
window.__all = [];
addEventListener('message', (e) => window.__all.push(e.data));`;

describe('the frame fits its host', () => {
  const pages = (origin) => {
    const frame = (origins, follow, scene = 'slerp') => `<iframe id="f" data-follow="${follow}" title="Scene" sandbox="allow-scripts" src="${site.url}embed.html?scene=${scene}&amp;v=1&amp;play=0&amp;origins=${encodeURIComponent(origins)}"></iframe>`;
    const css = '<link rel="stylesheet" href="/host.css">';
    return {
      '/host.css': { type: 'text/css', body: 'iframe { display: block; width: 100%; height: 640px; border: 0; } main { max-width: 960px; }' },
      '/host.js': { type: 'text/javascript', body: RESIZE_HOST },
      '/follow.html': { body: page('A host that follows the height', frame(origin, 1), `${css}<script src="/host.js" defer></script>`) },
      '/narrow.html': { body: page('A narrow host', `<div style="width:400px">${frame(origin, 1, 'calculator')}</div>`, `${css}<script src="/host.js" defer></script>`) },
      '/other.html': { body: page('A host not on the list', frame('https://course.example', 1), `${css}<script src="/host.js" defer></script>`) },
    };
  };
  let hosts;
  before(async () => {
    hosts = await hostServer(pages);
  });

  /** Waits until the frame's last reported height is its height and nothing scrolls in it. */
  async function settled(p) {
    let last = null;
    for (let i = 0; i < 40; i++) {
      await p.waitForTimeout(150);
      const now = await p.evaluate(() => ({ n: window.__heights.length, h: window.__heights.at(-1), frame: document.getElementById('f').getBoundingClientRect().height }));
      if (last && now.n === last.n && now.h === now.frame) return now;
      last = now;
    }
    throw new Error(`the frame's height did not settle: ${JSON.stringify(last)}`);
  }

  /** The frame document's own heights: its content, its viewport, what scrolls. */
  const inner = (frame) =>
    frame.evaluate(() => ({
      content: Math.ceil(document.documentElement.getBoundingClientRect().height),
      viewport: window.innerHeight,
      scroll: document.scrollingElement.scrollHeight,
      bottom: Math.max(...[...document.querySelectorAll('.scene-body, .calc-panels, .scene-header')].map((e) => e.getBoundingClientRect().bottom)),
    }));

  test('an allowed host gets the content height, and a frame sized by it has no scroll bar of its own, also after the content grows and shrinks', async () => {
    const { context, page: p, problems } = await open(`${hosts.origin}/follow.html`);
    await p.frameLocator('#f').locator('html[data-ready="true"]').waitFor();
    const first = await settled(p);
    const frame = embedFrame(p);
    let seen = await inner(frame);
    // The slerp scene is about 1,700 px tall at this width: far more than the 640 px it started with.
    assert.ok(first.h > 1000, `the reported height: ${first.h}`);
    assert.ok(Math.abs(first.h - seen.content) <= 1, `the height posted (${first.h}) is the content's (${seen.content})`);
    assert.equal(seen.viewport, first.h, 'the host gave the frame that height');
    assert.ok(seen.scroll <= seen.viewport + 1, `nothing scrolls inside the frame: scrollHeight ${seen.scroll}, viewport ${seen.viewport}`);
    assert.ok(seen.bottom <= seen.viewport + 1, `the content's bottom (${seen.bottom}) is inside the frame`);
    // More content: the share panel opens in the header; the frame grows with it.
    await p.frameLocator('#f').locator('[data-action="copy-embed"]').click();
    const grown = await settled(p);
    assert.ok(grown.h > first.h + 50, `opening the embed code grows the frame: ${first.h} -> ${grown.h}`);
    seen = await inner(frame);
    assert.ok(seen.scroll <= seen.viewport + 1, `still nothing scrolls inside: ${seen.scroll} vs ${seen.viewport}`);
    // Less content again: the frame shrinks back.
    await p.frameLocator('#f').locator('.share-close').click();
    const shrunk = await settled(p);
    assert.ok(Math.abs(shrunk.h - first.h) <= 1, `closing it gives the first height back: ${shrunk.h} vs ${first.h}`);
    assert.ok(shrunk.n < 30, `the heights settle after a few messages, not a feedback loop: ${shrunk.n}`);
    assert.deepEqual(problems, []);
    await noCsp(p);
    await context.close();
  });

  test('in a 400 px column the frame follows the calculator and nothing scrolls inside it', async () => {
    const { context, page: p } = await open(`${hosts.origin}/narrow.html`);
    await p.frameLocator('#f').locator('html[data-ready="true"]').waitFor();
    const end = await settled(p);
    const seen = await inner(embedFrame(p));
    assert.ok(seen.scroll <= seen.viewport + 1 && end.h === seen.viewport, `frame ${end.h}, inner viewport ${seen.viewport}, scroll ${seen.scroll}`);
    assert.ok(end.h < 4500, `the calculator at 400 px is ${end.h} px tall (8,000 before its panels stacked)`);
    await context.close();
  });

  test('a host not on the allow-list gets no resize message (nor any other)', async () => {
    const { context, page: p } = await open(`${hosts.origin}/other.html`);
    await p.frameLocator('#f').locator('html[data-ready="true"]').waitFor();
    await p.frameLocator('#f').locator('[data-action="copy-embed"]').click();
    await p.waitForTimeout(600);
    assert.deepEqual(await p.evaluate(() => window.__all), [], 'no message reached this page');
    assert.equal(await p.evaluate(() => document.getElementById('f').getBoundingClientRect().height), 640, 'the frame keeps the host height');
    await context.close();
  });
});

/** What compact=1 keeps and what it hides, from element boxes: `{ name: shown }`. */
async function parts(scope, host = null) {
  return scope.evaluate((host) => {
    const root = host ? document.querySelector(host).shadowRoot : document;
    const shown = (sel) => [...root.querySelectorAll(sel)].some((e) => {
      const r = e.getBoundingClientRect();
      return r.width > 2 && r.height > 2;
    });
    const title = root.querySelector('.scene-title');
    return {
      picture: shown('.scene-canvas'),
      formula: shown('.formula'),
      controls: shown('.controls'),
      play: shown('[data-action="play"], [data-action="reset"]'),
      title: shown('.scene-title'),
      titleForScreenReaders: !!title && title.textContent.length > 3,
      intro: shown('.scene-intro'),
      share: shown('.share'),
      presets: shown('.presets'),
      readouts: shown('.readout-box'),
      calcPanels: shown('.calc-panels'),
      height: Math.round((host ? document.querySelector(host) : document.documentElement).getBoundingClientRect().height),
    };
  }, host);
}

const COMPACT = { picture: true, formula: true, controls: true, play: true, title: false, titleForScreenReaders: true, intro: false, share: false, presets: false, readouts: false, calcPanels: false };

describe('compact=1', () => {
  test('the frame shows the picture, the formula and the controls only, in every kind of scene, and is much shorter', async () => {
    for (const scene of ['slerp', 'complex', 'pros-cons', 'calculator']) {
      const full = await open(`${site.url}embed.html?scene=${scene}&play=0`, { viewport: { width: 960, height: 640 }, wait: () => document.documentElement.dataset.ready === 'true' });
      const before = await parts(full.page);
      await full.context.close();
      const { context, page: p, problems } = await open(`${site.url}embed.html?scene=${scene}&play=0&compact=1`, { viewport: { width: 960, height: 640 }, wait: () => document.documentElement.dataset.ready === 'true' });
      const got = await parts(p);
      const { height, ...shown } = got;
      // The calculator has no play button but a Reset; its canvas is its chart.
      assert.deepEqual(shown, COMPACT, `${scene}: what compact=1 shows`);
      assert.equal(before.readouts && before.share && before.intro, true, `${scene}: the full frame has readouts, share buttons and intro`);
      assert.ok(height < before.height * 0.8, `${scene}: compact is shorter, ${height} px against ${before.height}`);
      assert.ok((await drawn(p)) > 0.02, `${scene}: the picture draws`);
      assert.deepEqual(problems, [], scene);
      if (scene === 'slerp') await screenshot(p, 'embed-compact-slerp');
      await context.close();
    }
  });

  test('the frame keeps compact=1 in its address when the state changes, and a bad value says so', async () => {
    const { context, page: p } = await open(`${site.url}embed.html?scene=slerp&play=0&compact=1`, { wait: () => document.documentElement.dataset.ready === 'true' });
    await p.locator('[data-field="t"]').fill('0.7');
    await p.waitForFunction(() => location.search.includes('t=0.7'));
    assert.match(await p.evaluate(() => location.search), /&compact=1(&|$)/);
    await context.close();
    const bad = await open(`${site.url}embed.html?scene=slerp&play=0&compact=maybe`, { wait: () => document.documentElement.dataset.ready === 'true' });
    assert.match(await bad.page.locator('#app-status').textContent(), /compact: "maybe" is not 1 or 0; the full layout is shown/);
    assert.equal((await parts(bad.page)).readouts, true, 'the full layout');
    await bad.context.close();
  });

  test('the element takes compact as an attribute, also changed at run time', async () => {
    const hosts = await hostServer(() => ({
      '/compact.html': { body: page('Compact elements', '<quat-playground id="c" scene="axis-angle" compact play="0"></quat-playground>', `<script type="module" src="${site.url}quat-playground.js"></script>`) },
    }));
    const { context, page: p, problems } = await open(`${hosts.origin}/compact.html`, { wait: () => document.getElementById('c').dataset.ready === 'true' });
    const { height: compactHeight, ...shown } = await parts(p, '#c');
    assert.deepEqual(shown, COMPACT, 'compact (no value) on the element');
    assert.equal(await p.evaluate(() => document.getElementById('c').shadowRoot.querySelector('.link-messages').textContent), '', 'compact is not reported as an unknown parameter');
    await p.evaluate(() => document.getElementById('c').setAttribute('compact', '0'));
    const full = await parts(p, '#c');
    assert.deepEqual([full.readouts, full.share, full.presets, full.intro], [true, true, true, true], 'compact="0": the full layout');
    assert.ok(full.height > compactHeight, `${full.height} > ${compactHeight}`);
    await p.evaluate(() => document.getElementById('c').removeAttribute('compact'));
    assert.equal((await parts(p, '#c')).readouts, true, 'no attribute: the full layout');
    await p.evaluate(() => document.getElementById('c').setAttribute('compact', '1'));
    assert.equal((await parts(p, '#c')).readouts, false, 'compact="1" again');
    await p.evaluate(() => document.getElementById('c').setAttribute('compact', 'yes'));
    assert.equal(await p.evaluate(() => document.getElementById('c').shadowRoot.querySelector('.app-status').textContent), 'compact: "yes" is not 1 or 0; the full layout is shown.');
    assert.equal((await parts(p, '#c')).readouts, true, 'a bad value: the full layout');
    assert.deepEqual(problems, []);
    await context.close();
  });
});

describe('the calculator in a narrow container', () => {
  test('in a 400 px column the element stacks its panels at full width, under 4,500 px tall', async () => {
    const hosts = await hostServer(() => ({
      '/column.html': { body: page('A 400 px column', '<div style="width:400px"><quat-playground id="c" scene="calculator"></quat-playground></div>', `<script type="module" src="${site.url}quat-playground.js"></script>`) },
    }));
    const { context, page: p, problems } = await open(`${hosts.origin}/column.html`, { wait: () => document.getElementById('c').dataset.ready === 'true' });
    const boxes = await p.evaluate(() => {
      const e = document.getElementById('c');
      const s = e.shadowRoot;
      const box = (x) => {
        const r = x.getBoundingClientRect();
        return { left: r.left, top: r.top, width: r.width, bottom: r.bottom };
      };
      return { element: box(e), inner: s.querySelector('.scene-body').getBoundingClientRect().width, stage: box(s.querySelector('.stage')), panel: box(s.querySelector('.panel')), panels: [...s.querySelectorAll('.calc-panel')].map(box) };
    });
    const height = boxes.element.bottom - boxes.element.top;
    assert.equal(boxes.element.width, 400);
    assert.ok(height < 4500, `the element is ${height} px tall`);
    assert.ok(boxes.panel.top >= boxes.stage.bottom - 1, `the side panel is below the picture: ${boxes.panel.top} vs ${boxes.stage.bottom}`);
    assert.equal(boxes.panels.length, 2);
    for (const [i, b] of boxes.panels.entries()) assert.ok(b.width >= boxes.inner - 1, `calculator panel ${i} is ${b.width} px wide, the scene's body ${boxes.inner}`);
    assert.ok(boxes.panels[1].top >= boxes.panels[0].bottom, `the panels are stacked: ${boxes.panels[1].top} >= ${boxes.panels[0].bottom}`);
    assert.deepEqual(problems, []);
    await screenshot(p, 'embed-calculator-400');
    await context.close();
  });
});

describe('Copy embed code', () => {
  const SETTINGS = /[?&;](order|unit|digits|lecture)=/;
  test('leaves out the copier\'s display settings unless "Include my display settings" is ticked', async () => {
    const url = `${site.url}index.html#slerp?v=1&t=0.35&play=0&order=xyzw&unit=deg&digits=6&lecture=1`;
    const { context, page: p, problems } = await open(url, { wait: () => document.documentElement.dataset.ready === 'true' });
    await p.locator('[data-action="copy-embed"]').click();
    const box = p.locator('[data-share="settings"]');
    assert.equal(await box.isChecked(), false, 'the box starts unticked');
    let iframe = await p.locator('[data-share="iframe"]').inputValue();
    let element = await p.locator('[data-share="element"]').inputValue();
    for (const [what, text] of [
      ['iframe', iframe],
      ['element', element],
    ]) {
      assert.doesNotMatch(text.replace(/&amp;/g, '&').replace(/ (\w+)="/g, '&$1="'), SETTINGS, `${what}: no display setting in ${text}`);
      assert.match(text, /t(=|=")0\.35/, `${what}: the scene's own state stays`);
    }
    assert.match(iframe, /width="100%"/, 'the frame takes its column\'s width');
    // Ticked: all four, as the copier set them.
    await box.check();
    iframe = await p.locator('[data-share="iframe"]').inputValue();
    element = await p.locator('[data-share="element"]').inputValue();
    for (const setting of ['order=xyzw', 'unit=deg', 'digits=6', 'lecture=1']) {
      assert.ok(iframe.includes(`&amp;${setting}`), `iframe with settings has ${setting}: ${iframe}`);
      const [n, v] = setting.split('=');
      assert.ok(element.includes(` ${n}="${v}"`), `element with settings has ${setting}: ${element}`);
    }
    assert.match(await p.locator('.share-status').textContent(), /Copied the embed code, with your display settings,|Select the text below/);
    // "Copy link" keeps everything: it is the copier's own view.
    await p.locator('[data-action="copy-link"]').click();
    assert.match(await p.locator('[data-share="link"]').inputValue(), /order=xyzw&unit=deg&digits=6&lecture=1/);
    assert.deepEqual(problems, []);
    await context.close();
  });

  test('the snippet without settings, pasted in a host page, opens with the lecture\'s settings and the copied state', async () => {
    const { context: c0, page: own } = await open(`${site.url}index.html#slerp?v=1&t=0.35&play=0&order=xyzw&unit=deg&digits=6&lecture=1`, { wait: () => document.documentElement.dataset.ready === 'true' });
    await own.locator('[data-action="copy-embed"]').click();
    const iframe = await own.locator('[data-share="iframe"]').inputValue();
    const element = await own.locator('[data-share="element"]').inputValue();
    await c0.close();
    const hosts = await hostServer(() => ({ '/pasted.html': { body: page('Pasted', `${iframe}\n${element}`) } }));
    const { context, page: p, problems } = await open(`${hosts.origin}/pasted.html`, { wait: () => document.querySelector('quat-playground')?.dataset.ready === 'true' });
    await p.frameLocator('iframe').locator('html[data-ready="true"]').waitFor();
    const fromElement = await p.evaluate(() => document.querySelector('quat-playground').state);
    assert.deepEqual([fromElement.t, fromElement.order, fromElement.unit, fromElement.digits, fromElement.lecture], [0.35, 'wxyz', 'rad', 4, false], 'the element: the copied t, the default settings');
    const fromFrame = await embedFrame(p).evaluate(() => window.__qp.host.state());
    assert.deepEqual([fromFrame.t, fromFrame.order, fromFrame.unit, fromFrame.digits, fromFrame.lecture], [0.35, 'wxyz', 'rad', 4, false], 'the frame: the copied t, the default settings');
    const frameWidth = await p.evaluate(() => document.querySelector('iframe').getBoundingClientRect().width);
    const mainWidth = await p.evaluate(() => document.querySelector('main').getBoundingClientRect().width);
    // width="100%" and the frame's default 2 px border on each side.
    assert.ok(frameWidth >= mainWidth && frameWidth <= mainWidth + 4, `the frame is as wide as its column: ${frameWidth} vs ${mainWidth}`);
    assert.deepEqual(problems, []);
    await context.close();
  });
});
