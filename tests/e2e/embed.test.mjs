// End-to-end tests of sharing and embedding, on the output of `make build` (dist/) served by a
// plain static server from a sub-folder, as a course site would host it. Host pages come from
// a second origin (http://localhost:...), so the custom element's module is a cross-origin
// script and the iframe is sandboxed with `allow-scripts` only (origin "null").
// Checked here: links round-trip every scene's state exactly; the address follows the page;
// the sandboxed iframe and the custom element render and respond (postMessage, attributes);
// two elements on one page are independent; every bad input of the list below gives a visible
// plain-text message and a working scene; no CSP violation anywhere; axe-core finds no serious
// accessibility violation; keyboard focus is visible; reduced motion and colour scheme.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

import { launchBrowser, repoDir, webDir } from './server.mjs';
import { startStaticServer } from './static-server.mjs';
import { drawnFraction as drawnPixels } from './layout-probe.mjs';
import { VIEWPORT, screenshot, sleep } from './harness.mjs';

const DIST = path.join(repoDir, 'dist');
const PREFIX = '/courses/vgp334/playground/';
// Every scene of the playground, from its list (the module loads in node: no DOM at import).
const { SCENES } = await import(pathToFileURL(path.join(webDir, 'scenes', 'index.js')).href);
const SCENE_IDS = SCENES.map((s) => s.id);

let browser;
let site; // dist/ under PREFIX, on 127.0.0.1, with Access-Control-Allow-Origin: * (like GitHub Pages)
let hosts; // the host pages, on localhost (another origin)

/** The host pages, built around the site's address. */
function hostPages(siteUrl, hostOrigin) {
  const page = (title, body, script = '') =>
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>${title}</title><link rel="icon" href="data:,">${script}</head><body><main><h1>${title}</h1>${body}</main></body></html>`;
  const frameSrc = (origins) => `${siteUrl}embed.html?scene=slerp&amp;v=1&amp;t=0.6&amp;play=0&amp;origins=${encodeURIComponent(origins)}`;
  return {
    '/iframe.html': { body: page('A host page with a sandboxed frame', `<iframe id="f" title="Slerp" sandbox="allow-scripts" width="1000" height="700" src="${frameSrc(hostOrigin)}"></iframe>`, '<script src="/host.js"></script>') },
    // A page whose origin is NOT on the frame's allow-list.
    '/other.html': { body: page('A page not on the allow-list', `<iframe id="f" title="Slerp" sandbox="allow-scripts" width="1000" height="700" src="${frameSrc('https://course.example')}"></iframe>`, '<script src="/host.js"></script>') },
    '/element.html': {
      body: page(
        'A host page with two custom elements',
        '<quat-playground id="a" scene="slerp" t="0.25" play="0"></quat-playground><quat-playground id="b" scene="slerp" t="0.75" play="0"></quat-playground>',
        `<script type="module" src="${siteUrl}quat-playground.js"></script>`,
      ),
    },
    '/bad-element.html': { body: page('Custom elements with bad attributes', '<div id="slot"></div>', `<script type="module" src="${siteUrl}quat-playground.js"></script>`) },
    '/host.js': {
      type: 'text/javascript',
      body: `window.__answers = [];
window.addEventListener('message', (e) => { if (e.data && e.data.type) window.__answers.push(e.data); });
window.ask = (message, wait = 1500) => new Promise((resolve) => {
  const id = Math.random().toString(36).slice(2);
  const frame = document.getElementById('f');
  const done = (e) => { if (e.data && e.data.id === id) { removeEventListener('message', done); resolve(e.data); } };
  addEventListener('message', done);
  frame.contentWindow.postMessage({ ...message, id }, '*');
  setTimeout(() => { removeEventListener('message', done); resolve(null); }, wait);
});`,
    },
  };
}

before(async () => {
  assert.ok(fs.existsSync(path.join(DIST, 'index.html')), `${DIST} is missing: run \`make build\` first`);
  site = await startStaticServer(DIST, { prefix: PREFIX });
  // The host pages need the second origin's port, known once it listens: filled in after.
  const pages = {};
  hosts = await startStaticServer(DIST, { host: 'localhost', prefix: '/nothing/', extra: pages });
  Object.assign(pages, hostPages(site.url, hosts.origin));
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close().catch(() => {});
  await site?.close();
  await hosts?.close();
});

/** A new page that records every problem, including CSP violations in frames. */
async function open(url, { ready = 'app', contextOptions = {} } = {}) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, ...contextOptions });
  const page = await context.newPage();
  page.setDefaultTimeout(10_000);
  const problems = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') problems.push(`console.${msg.type()}: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  page.on('dialog', (dialog) => {
    problems.push(`a dialog opened: ${dialog.message()}`);
    dialog.dismiss().catch(() => {});
  });
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()}: ${res.url()}`);
  });
  await context.addInitScript(() => {
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__cspViolations.push(`${e.violatedDirective} blocked ${e.blockedURI || '(inline)'}`));
  });
  await page.goto(url);
  if (ready === 'app') await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  if (ready === 'elements') await page.waitForFunction(() => [...document.querySelectorAll('quat-playground')].every((e) => e.dataset.ready === 'true'));
  return { context, page, problems };
}

/** No console problems and no CSP violation in the page or any of its frames. */
async function assertClean(page, problems, when) {
  const csp = [];
  for (const frame of page.frames()) csp.push(...(await frame.evaluate(() => window.__cspViolations ?? []).catch(() => [])));
  const all = [...problems, ...csp.map((v) => `CSP violation: ${v}`)];
  assert.deepEqual(all, [], `${when}: expected no problems, got:\n  ${all.join('\n  ')}`);
}

/** The fraction of a scene canvas's pixels that are not the background, in `scope` (a page or frame). */
const drawnFraction = (scope, host = null) => scope.evaluate(drawnPixels, { host });

/** A link value as state.js writes it: %-escaped, commas kept. */
const encode = (v) => encodeURIComponent(Array.isArray(v) ? v.join(',') : typeof v === 'boolean' ? (v ? '1' : '0') : String(v)).replace(/%2C/gi, ',');
const query = (state) => ['v=1', ...Object.entries(state).map(([k, v]) => `${k}=${encode(v)}`)].join('&');

/**
 * A state that differs from the defaults in every parameter, within each parameter's limits:
 * numbers moved by odd amounts (so a lost digit shows), the next word of a choice, a flipped
 * flag (animation stays off, so t cannot move), and the other settings.
 */
function perturbed(params) {
  const state = {};
  const inRange = (v, min, max) => Math.min(max, Math.max(min, v));
  for (const p of params) {
    if (p.name === 'order') state.order = 'xyzw';
    else if (p.name === 'unit') state.unit = 'deg';
    else if (p.name === 'digits') state.digits = 6;
    else if (p.name === 'play') state.play = false;
    // Gimbal: while interpolating, the angles follow start, end and t, so they are not free.
    else if (p.name === 'interpolate') state.interpolate = false;
    else if (p.kind === 'flag') state[p.name] = !p.fallback;
    else if (p.kind === 'choice') state[p.name] = p.values[(p.values.indexOf(p.fallback) + 1) % p.values.length];
    else if (p.kind === 'number') {
      if (p.integer) state[p.name] = p.fallback + 1 <= p.max ? p.fallback + 1 : p.fallback - 1;
      else if (p.max - p.min <= 1e6) state[p.name] = p.min + (p.max - p.min) * 0.3712345678901234;
      else state[p.name] = p.fallback + 0.3712345678901234;
    } else if (p.example !== undefined) {
      state[p.name] = p.example;
    } else if (p.kind === 'text') {
      state[p.name] = p.multiline ? `${p.fallback}\n(1 + 2i) * 3` : `(${p.fallback}) * 2`;
    } else if (p.kind === 'numbers') {
      const base = p.fallback ?? Array(p.n).fill(0.2);
      state[p.name] = base.map((v, i) => inRange(v + 0.2718281828459045 + 0.0123456789 * i, p.min, p.max));
    }
  }
  return state;
}

describe('the core owns the state', () => {
  for (const id of SCENE_IDS) {
    test(`a new ${id} scene shows the core's defaults, and Reset brings them back after a link`, async () => {
      // With reduced motion nothing plays, so the state stands still: only `play` is off.
      const { context, page, problems } = await open(`${site.url}index.html#${id}`, { contextOptions: { reducedMotion: 'reduce' } });
      const defaults = await page.evaluate((id) => window.__qp.defaults(id), id);
      const still = 'play' in defaults ? { ...defaults, play: false } : defaults;
      const shown = await page.evaluate(() => window.__qp.instance.getState());
      assert.deepEqual(shown, still, `${id}: the page shows exactly the core's defaults`);
      const params = await page.evaluate((id) => window.__qp.describe(id), id);
      for (const p of params.filter((p) => !['order', 'unit', 'digits', 'lecture', 'theme'].includes(p.name))) {
        assert.deepEqual(p.fallback, defaults[p.name], `${id}: the link's default of ${p.name} is the core's`);
      }
      // A link that changes every parameter, then Reset: the core's defaults again (paused).
      const wanted = perturbed(params);
      await page.goto(`${site.url}index.html#${id}?${query(wanted)}`);
      await page.reload();
      await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
      assert.notDeepEqual(await page.evaluate(() => window.__qp.instance.getState()), defaults, `${id}: the link changed the state`);
      await page.locator('[data-action="reset"]').first().click();
      const reset = await page.evaluate(() => window.__qp.instance.getState());
      assert.deepEqual(reset, still, `${id}: Reset gives the core's defaults`);
      await assertClean(page, problems, `${id}: defaults and Reset`);
      await context.close();
    });
  }
});

describe('links', () => {
  for (const id of SCENE_IDS) {
    test(`a link reproduces every parameter of the ${id} scene exactly, and the page's own link does too`, async () => {
      const first = await open(`${site.url}index.html#${id}`);
      const params = await first.page.evaluate((id) => window.__qp.describe(id), id);
      await first.context.close();
      assert.ok(params.length > 3, `${id}: expected its own parameters besides the settings, got ${params.map((p) => p.name)}`);
      const wanted = perturbed(params);
      const { context, page, problems } = await open(`${site.url}index.html#${id}?${query(wanted)}`);
      const state = await page.evaluate(() => window.__qp.host.state());
      for (const [name, value] of Object.entries(wanted)) assert.deepEqual(state[name], value, `${id}: parameter ${name} after loading the link`);
      const messages = await page.locator('.link-messages').textContent();
      assert.equal(messages, '', `${id}: a valid link gives no message`);
      // The link the page writes, opened again, gives the same state.
      const link = await page.evaluate(() => window.__qp.host.link());
      await page.goto(`${site.url}index.html#${id}?${link}`);
      await page.reload();
      await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
      assert.deepEqual(await page.evaluate(() => window.__qp.host.state()), state, `${id}: the page's own link round-trips`);
      // "Copy link" shows the same link in full.
      await page.locator('[data-action="copy-link"]').click();
      const shown = await page.locator('[data-share="link"]').inputValue();
      assert.equal(shown, `${site.url}index.html#${id}?${link}`, `${id}: the Copy link field`);
      await page.locator('[data-action="copy-embed"]').click();
      const iframe = await page.locator('[data-share="iframe"]').inputValue();
      const element = await page.locator('[data-share="element"]').inputValue();
      assert.match(iframe, new RegExp(`^<iframe src="${site.url}embed\\.html\\?scene=${id}&amp;v=1&amp;[^"]+" title="[^"]+" width="100%" height="\\d+" sandbox="allow-scripts"`), `${id}: the iframe snippet`);
      assert.match(element, new RegExp(`^<script type="module" src="${site.url}quat-playground\\.js"></script>\\n<quat-playground scene="${id}" v="1" `), `${id}: the element snippet`);
      await assertClean(page, problems, `${id} from a link`);
      await context.close();
    });
  }

  test('the gimbal scene interpolating between two poses round-trips through its own link', async () => {
    const given = 'euler=ZXY&start=0.1,0.2,0.3&end=1.1,-0.4,2.5&t=0.4&interpolate=1&play=0';
    const { context, page, problems } = await open(`${site.url}index.html#gimbal?v=1&${given}`);
    const state = await page.evaluate(() => window.__qp.host.state());
    assert.deepEqual([state.euler, state.start, state.end, state.t, state.interpolate], ['ZXY', [0.1, 0.2, 0.3], [1.1, -0.4, 2.5], 0.4, true]);
    const link = await page.evaluate(() => window.__qp.host.link());
    await page.goto(`${site.url}index.html#gimbal?${link}`);
    await page.reload();
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    assert.deepEqual(await page.evaluate(() => window.__qp.host.state()), state);
    await assertClean(page, problems, 'gimbal interpolating');
    await context.close();
  });

  test('changing the scene updates the address, and reloading it restores the change', async () => {
    const { context, page, problems } = await open(`${site.url}index.html#slerp?v=1&play=0`);
    const slider = page.locator('[data-field="t"]');
    await slider.fill('0.42');
    await page.waitForFunction(() => location.hash.includes('t=0.42&'));
    await page.reload();
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    const state = await page.evaluate(() => window.__qp.host.state());
    assert.equal(state.t, 0.42, 'the slider value survived the reload');
    assert.equal(await page.locator('[data-readout="t"]').textContent(), '0.4200', 'and the readout shows it');
    await assertClean(page, problems, 'reloading');
    await context.close();
  });

  test('a link of a newer format version opens with a message, showing what this version knows', async () => {
    const { context, page, problems } = await open(`${site.url}index.html#slerp?v=7&t=0.5&play=0&futureThing=3`);
    const text = await page.locator('.link-messages').textContent();
    assert.match(text, /made by a newer version \(7\)/);
    assert.match(text, /unknown parameter "futureThing" ignored/);
    assert.equal((await page.evaluate(() => window.__qp.host.state())).t, 0.5);
    await assertClean(page, problems, 'a newer link');
    await context.close();
  });
});

describe('the sandboxed iframe', () => {
  test('renders on another origin, answers its host page, and changes state on request', async () => {
    const { context, page, problems } = await open(`${hosts.origin}/iframe.html`, { ready: 'none' });
    const frame = page.frameLocator('#f');
    await frame.locator('html[data-ready="true"]').waitFor();
    const inner = page.frames().find((f) => f.url().includes('embed.html'));
    assert.equal(await inner.evaluate(() => self.origin), 'null', 'the sandboxed frame has the opaque origin "null"');
    assert.ok((await drawnFraction(inner)) > 0.05, 'the frame draws its scene');
    const ready = await page.evaluate(() => window.__answers.find((a) => a.type === 'quat-playground:ready'));
    assert.deepEqual(ready, { type: 'quat-playground:ready', scene: 'slerp' }, 'the frame tells its host it started');
    const read = await page.evaluate(() => window.ask({ type: 'quat-playground:get-state' }));
    assert.equal(read.state.t, 0.6, 'get-state returns the t of the frame address');
    const changed = await page.evaluate(() => window.ask({ type: 'quat-playground:set-state', state: { t: 0.9, unit: 'deg' } }));
    assert.deepEqual([changed.state.t, changed.state.unit, changed.messages], [0.9, 'deg', []], 'set-state changes t and the unit');
    assert.equal(await frame.locator('[data-readout="t"]').textContent(), '0.9000', 'and the frame shows it');
    const bad = await page.evaluate(() => window.ask({ type: 'quat-playground:set-state', state: { t: 'abc', __proto__: null, follow: '<img src=x onerror=alert(1)>' } }));
    assert.equal(bad.state.t, 0.9, 'a bad t keeps the t before');
    assert.ok(bad.messages.some((m) => m.includes('"abc" is not a number')), `messages: ${bad.messages}`);
    assert.ok(bad.messages.some((m) => m.includes('is not one of')), `messages: ${bad.messages}`);
    assert.match(await frame.locator('.link-messages').textContent(), /"abc" is not a number/, 'the message is shown in the frame');
    const notState = await page.evaluate(() => window.ask({ type: 'quat-playground:set-state', state: 'lots' }));
    assert.deepEqual(notState.messages, ['set-state: "state" must be an object of parameters']);
    const unknown = await page.evaluate(() => window.ask({ type: 'quat-playground:launch' }, 500));
    assert.equal(unknown, null, 'an unknown message type gets no answer');
    await screenshot(page, 'embed-iframe');
    await assertClean(page, problems, 'the sandboxed frame');
    await context.close();
  });

  test('ignores every message from an origin that is not on its allow-list', async () => {
    const { context, page, problems } = await open(`${hosts.origin}/other.html`, { ready: 'none' });
    const frame = page.frameLocator('#f');
    await frame.locator('html[data-ready="true"]').waitFor();
    const answer = await page.evaluate(() => window.ask({ type: 'quat-playground:set-state', state: { t: 0.1 } }, 800));
    assert.equal(answer, null, 'no answer');
    assert.equal(await frame.locator('[data-readout="t"]').textContent(), '0.6000', 't is unchanged');
    assert.deepEqual(await page.evaluate(() => window.__answers), [], 'not even the ready message reaches this page');
    await assertClean(page, problems, 'a page not on the list');
    await context.close();
  });
});

describe('the custom element', () => {
  test('two elements from a cross-origin module render, follow their attributes, and stay independent', async () => {
    const { context, page, problems } = await open(`${hosts.origin}/element.html`, { ready: 'elements' });
    const state = (id) => page.evaluate((id) => document.getElementById(id).state, id);
    assert.ok((await drawnFraction(page, '#a')) > 0.05, 'element a draws');
    assert.ok((await drawnFraction(page, '#b')) > 0.05, 'element b draws');
    assert.deepEqual([(await state('a')).t, (await state('b')).t], [0.25, 0.75], 'each element has its own t from its attribute');
    // An attribute changed at run time changes that element only.
    await page.evaluate(() => document.getElementById('a').setAttribute('t', '0.5'));
    await page.waitForFunction(() => document.getElementById('a').state.t === 0.5);
    assert.equal((await state('b')).t, 0.75, 'b keeps its t');
    // Settings are per element: degrees in b only.
    await page.evaluate(() => document.getElementById('b').setAttribute('unit', 'deg'));
    await page.waitForFunction(() => document.getElementById('b').state.unit === 'deg');
    const omegaA = await page.locator('#a [data-readout="Ω"]').textContent();
    const omegaB = await page.locator('#b [data-readout="Ω"]').textContent();
    assert.match(omegaA, / rad;/, `a still shows radians: ${omegaA}`);
    assert.match(omegaB, /°;/, `b shows degrees: ${omegaB}`);
    // Using the controls of one leaves the other alone.
    await page.locator('#a [data-field="t"]').fill('0.1');
    await page.waitForFunction(() => document.getElementById('a').state.t === 0.1);
    assert.equal((await state('b')).t, 0.75, 'b is untouched by a drag in a');
    // The script API.
    const messages = await page.evaluate(() => document.getElementById('b').setState({ t: 0.3, start: [0, 1, 0, 1] }));
    assert.deepEqual(messages, []);
    assert.deepEqual([(await state('b')).t, (await state('b')).start], [0.3, [0, 1, 0, 1]]);
    // Removing an element frees its scene; the other keeps working.
    await page.evaluate(() => document.getElementById('a').remove());
    await page.locator('#b [data-field="t"]').fill('0.2');
    await page.waitForFunction(() => document.getElementById('b').state.t === 0.2);
    await screenshot(page, 'embed-elements');
    await assertClean(page, problems, 'two custom elements');
    await context.close();
  });

  test('the example course page embeds three scenes two ways and drives its frame', async () => {
    const { context, page, problems } = await open(`${site.url}course.html`, { ready: 'elements' });
    await page.waitForFunction(() => document.documentElement.dataset.frameReady === 'true');
    assert.equal(await page.locator('quat-playground').count(), 3);
    for (const id of ['#slerp-early', '#slerp-late', '#gimbal']) assert.ok((await drawnFraction(page, id)) > 0.05, `${id} draws`);
    const inner = page.frames().find((f) => f.url().includes('embed.html'));
    assert.ok((await drawnFraction(inner)) > 0.05, 'the frame draws');
    await page.getByRole('button', { name: 'Angle 90°' }).click();
    await page.waitForFunction(() => document.getElementById('frame-state').textContent.includes('1.5708'));
    await page.getByRole('button', { name: "Read the frame's state" }).click();
    await page.waitForFunction(() => document.getElementById('frame-state').textContent.includes('axis'));
    await page.screenshot({ path: path.join(repoDir, 'test-results', 'screenshots', 'course.png'), fullPage: true });
    await assertClean(page, problems, 'the course page');
    await context.close();
  });
});

/** The bad inputs tried, each with a part of the message it must give. */
const LONG = 'x'.repeat(100_000);
const BAD = [
  ['a word where a number goes', 't=abc', /t: "abc" is not a number/],
  ['NaN', 't=NaN', /t: "NaN" is not a number/],
  ['1e400', 't=1e400', /t: "1e400" is too large/],
  ['a zero axis', 'start=0,0,0,1', /start: the axis is zero/],
  ['a missing component', 'start=1,2', /start: expected 4 numbers separated by commas, got 2/],
  ['a missing value', 't=', /t: the value is missing/],
  ['a 100 kB parameter', `t=${LONG}`, /t: the value is too long \(100000 characters/],
  ['a script tag', `follow=${encodeURIComponent('<script>window.__xss=1</script>')}`, /follow: "<script>window.__xss=1<\/…" is not one of/],
  ['a javascript: URL', `t=${encodeURIComponent('javascript:alert(1)')}`, /t: "javascript:alert\(1\)" is not a number/],
  ['a __proto__ key', '__proto__=1&constructor=2', /unknown parameter "__proto__" ignored/],
];

describe('bad input', () => {
  test('every bad value in the full page address and the frame address gives a plain-text message and the default, and the scene keeps working', async () => {
    // (The frame's state is in its query, which goes to the server: a 100 kB address is refused
    // there, as by any server, before the page could say anything. The page's is in the hash.)
    const cases = BAD.flatMap(([what, bad, message]) => [
      [`${what} (page)`, `index.html#slerp?v=1&play=0&${bad}`, message],
      ...(bad.length > 10_000 ? [] : [[`${what} (frame)`, `embed.html?scene=slerp&v=1&play=0&${bad}`, message]]),
    ]);
    for (const [what, url, message] of cases) {
      const { context, page, problems } = await open(`${site.url}${url}`);
      const text = await page.locator('.link-messages').textContent();
      assert.match(text, message, `${what}: the message shown`);
      assert.equal(await page.locator('.link-messages script, .link-messages img').count(), 0, `${what}: no markup from the link`);
      const state = await page.evaluate(() => window.__qp.host.state());
      assert.deepEqual([state.t, state.start, state.follow], [0.3, [0, 0, 1, Math.PI / 6], 'slerp'], `${what}: the defaults`);
      assert.ok((await drawnFraction(page)) > 0.05, `${what}: the scene still draws`);
      assert.equal(await page.evaluate(() => window.__xss ?? Object.prototype.polluted ?? null), null, `${what}: nothing ran`);
      // And it still responds.
      await page.locator('[data-field="t"]').fill('0.8');
      await page.waitForFunction(() => window.__qp.host.state().t === 0.8);
      await assertClean(page, problems, what);
      await context.close();
    }
  });

  test('a zero quaternion in a link is refused with a message, and the scene shows its default', async () => {
    const { context, page, problems } = await open(`${site.url}index.html#pros-cons?v=1&q=0,0,0,0`);
    assert.match(await page.locator('.link-messages').textContent(), /q: the value is zero, which has no direction; the default is used/);
    const q = (await page.evaluate(() => window.__qp.host.state())).q;
    // The default: 90 degrees about x, (cos 45°, sin 45°, 0, 0).
    assert.ok(Math.abs(q[0] - Math.SQRT1_2) < 1e-15 && Math.abs(q[1] - Math.SQRT1_2) < 1e-15 && q[2] === 0 && q[3] === 0, `q = ${q}`);
    assert.ok((await drawnFraction(page)) > 0.05, 'the scene draws');
    await assertClean(page, problems, 'a zero quaternion');
    await context.close();
  });

  test('an unknown scene, in the page, the frame and the element, shows the first scene with a message', async () => {
    const app = await open(`${site.url}index.html#${encodeURIComponent('<b>nope</b>')}`);
    assert.match(await app.page.locator('#app-status').textContent(), /There is no scene "<b>nope<\/b>"; showing the first one/);
    assert.equal(await app.page.evaluate(() => window.__qp.scene), 'complex');
    await assertClean(app.page, app.problems, 'unknown scene in the page');
    await app.context.close();
    const embed = await open(`${site.url}embed.html?scene=nope&t=2`);
    assert.match(await embed.page.locator('#app-status').textContent(), /there is no scene "nope"; showing the first one/);
    assert.match(await embed.page.locator('.link-messages').textContent(), /unknown parameter "t" ignored/);
    assert.ok((await drawnFraction(embed.page)) > 0.05);
    await assertClean(embed.page, embed.problems, 'unknown scene in the frame');
    await embed.context.close();
  });

  test('bad attributes of the custom element give messages inside it, never a blank element', async () => {
    const { context, page, problems } = await open(`${hosts.origin}/bad-element.html`, { ready: 'none' });
    await page.waitForFunction(() => customElements.get('quat-playground'));
    const cases = BAD.filter(([what]) => what !== 'a __proto__ key').map(([what, bad, message]) => [what, bad.split('=')[0], decodeURIComponent(bad.slice(bad.indexOf('=') + 1)), message]);
    for (const [what, name, value, message] of cases) {
      await page.evaluate(
        ({ name, value }) => {
          const e = document.createElement('quat-playground');
          e.setAttribute('scene', 'slerp');
          e.setAttribute('play', '0');
          e.setAttribute(name, value);
          document.getElementById('slot').replaceChildren(e);
        },
        { name, value },
      );
      await page.waitForFunction(() => document.querySelector('quat-playground').dataset.ready === 'true');
      const text = await page.evaluate(() => document.querySelector('quat-playground').shadowRoot.querySelector('.link-messages').textContent);
      assert.match(text, message, `${what}: the element's message`);
      assert.ok((await drawnFraction(page, 'quat-playground')) > 0.05, `${what}: the element draws`);
    }
    // Changing an attribute to a bad value keeps the value before.
    await page.evaluate(() => document.querySelector('quat-playground').setAttribute('t', '0.4'));
    await page.waitForFunction(() => document.querySelector('quat-playground').state.t === 0.4);
    await page.evaluate(() => document.querySelector('quat-playground').setAttribute('t', 'NaN'));
    await sleep(100);
    assert.equal(await page.evaluate(() => document.querySelector('quat-playground').state.t), 0.4, 'a bad attribute keeps the t before');
    // An unknown scene.
    await page.evaluate(() => document.querySelector('quat-playground').setAttribute('scene', 'javascript:alert(1)'));
    await page.waitForFunction(() => document.querySelector('quat-playground').dataset.ready === 'true');
    assert.match(await page.evaluate(() => document.querySelector('quat-playground').shadowRoot.querySelector('.app-status').textContent), /there is no scene "javascript:alert\(1\)"/);
    assert.equal(await page.evaluate(() => window.__xss ?? null), null);
    await assertClean(page, problems, 'bad attributes');
    await context.close();
  });
});

describe('security and accessibility', () => {
  test('the built pages carry a Content-Security-Policy with no inline script or style', () => {
    for (const name of ['index.html', 'embed.html', 'course.html']) {
      const html = fs.readFileSync(path.join(DIST, name), 'utf8');
      const csp = html.match(/http-equiv="Content-Security-Policy"\s+content="([^"]+)"/)?.[1] ?? '';
      assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/, `${name}: script-src`);
      assert.match(csp, /default-src 'self'/, `${name}: default-src`);
      assert.doesNotMatch(csp, /'unsafe-inline'|'unsafe-eval'|\s\*[\s;]/, `${name}: nothing unsafe`);
      assert.doesNotMatch(html, /<script(?![^>]*\bsrc=)[^>]*>/, `${name}: no inline script`);
      assert.doesNotMatch(html, /<style|\sstyle="/, `${name}: no inline style`);
    }
  });

  test('axe-core finds no serious or critical violation on the page, in each scene, the frame page and the course page', async () => {
    const axe = createRequire(path.join(webDir, 'package.json'))('axe-core');
    const urls = [...SCENE_IDS.map((id) => `${site.url}index.html#${id}?v=1&play=0`), `${site.url}embed.html?scene=gimbal`, `${site.url}course.html`];
    const found = [];
    for (const colorScheme of ['dark', 'light']) {
      for (const url of urls) {
        const { context, page } = await open(url, { ready: url.includes('course') ? 'elements' : 'app', contextOptions: { colorScheme, reducedMotion: 'reduce' } });
        await page.evaluate(axe.source); // through the DevTools protocol, so the page's CSP does not apply
        const result = await page.evaluate(() => window.axe.run(document, { resultTypes: ['violations'] }));
        for (const v of result.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical')) {
          found.push(`${colorScheme} ${url.slice(site.url.length)}: ${v.id} (${v.impact}) ${v.help}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`);
        }
        await context.close();
      }
    }
    assert.deepEqual(found, [], `serious accessibility violations:\n  ${found.join('\n  ')}`);
  });

  test('the share controls work from the keyboard, with a visible focus ring', async () => {
    const { context, page, problems } = await open(`${site.url}index.html#algebra`);
    const button = page.locator('[data-action="copy-link"]');
    await button.focus();
    await page.keyboard.press('Shift+Tab');
    await page.keyboard.press('Tab');
    const ring = await button.evaluate((b) => {
      const s = getComputedStyle(b);
      return { focused: document.activeElement === b, width: parseFloat(s.outlineWidth), style: s.outlineStyle };
    });
    assert.deepEqual([ring.focused, ring.style], [true, 'solid'], 'Tab reaches "Copy link" and shows an outline');
    assert.ok(ring.width >= 2, `the focus ring is ${ring.width}px wide`);
    await page.keyboard.press('Enter');
    const field = page.locator('[data-share="link"]');
    assert.equal(await field.evaluate((f) => document.activeElement === f), true, 'Enter opens the link, focused and selected');
    assert.match(await field.inputValue(), /index\.html#algebra\?v=1&/);
    await assertClean(page, problems, 'keyboard');
    await context.close();
  });

  test('with reduced motion nothing plays by itself, even when the link says play', async () => {
    const { context, page, problems } = await open(`${site.url}index.html#slerp?v=1&play=1`, { contextOptions: { reducedMotion: 'reduce' } });
    assert.equal((await page.evaluate(() => window.__qp.host.state())).play, false);
    const t0 = await page.locator('[data-readout="t"]').textContent();
    await sleep(400);
    assert.equal(await page.locator('[data-readout="t"]').textContent(), t0, 't does not move');
    await assertClean(page, problems, 'reduced motion');
    await context.close();
  });

  test('the colours follow prefers-color-scheme, in the page and in the element', async () => {
    const colours = {};
    for (const colorScheme of ['dark', 'light']) {
      const { context, page } = await open(`${site.url}course.html`, { ready: 'elements', contextOptions: { colorScheme } });
      colours[colorScheme] = await page.evaluate(() => getComputedStyle(document.getElementById('gimbal')).backgroundColor);
      await context.close();
    }
    assert.notEqual(colours.dark, colours.light, `element background: ${JSON.stringify(colours)}`);
    assert.equal(colours.dark, 'rgb(11, 14, 21)', 'the dark background of style.css');
    assert.equal(colours.light, 'rgb(238, 241, 247)', 'the light background of style.css');
  });
});
