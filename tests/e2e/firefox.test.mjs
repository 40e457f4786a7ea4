// The playground in Firefox (Debian's firefox-esr, over WebDriver BiDi: tests/e2e/firefox.mjs),
// on the output of `make build` (dist/) served by tests/e2e/static-server.mjs, as students on
// Firefox get it. Checked: every scene loads and draws (its canvas has pixels other than the
// background, read back in the page) with no console error; a control changed by typing,
// sliding, choosing or clicking updates a readout to the value worked out by hand; the
// sandboxed frame and the custom element, from another origin, draw, answer their host and
// follow their attributes; and a host without Access-Control-Allow-Origin gets the message
// that names it. Skipped, with the reason, only where Firefox is not installed.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { repoDir, webDir } from './server.mjs';
import { startStaticServer } from './static-server.mjs';
import { canvasDrawn, firefoxUnavailable, launchFirefox, openFirefoxPage } from './firefox.mjs';

const DIST = path.join(repoDir, 'dist');
const PREFIX = '/courses/vgp334/playground/';
const { SCENES } = await import(pathToFileURL(path.join(webDir, 'scenes', 'index.js')).href);
const unavailable = firefoxUnavailable();

let browser;
let site;
let hosts;
let bare; // the playground on a host that sends no Access-Control-Allow-Origin

const page = (title, body, head = '') => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>${title}</title><link rel="icon" href="data:,">${head}</head><body><main><h1>${title}</h1>${body}</main></body></html>`;

before(async () => {
  if (unavailable) return;
  assert.ok(fs.existsSync(path.join(DIST, 'index.html')), `${DIST} is missing: run \`make build\` first`);
  site = await startStaticServer(DIST, { prefix: PREFIX });
  bare = await startStaticServer(DIST, { prefix: PREFIX, cors: false });
  const pages = {};
  hosts = await startStaticServer(DIST, { host: 'localhost', prefix: '/nothing/', extra: pages });
  const frame = (base) => `<iframe id="f" title="Slerp" sandbox="allow-scripts" width="900" height="640" src="${base}embed.html?scene=slerp&amp;v=1&amp;t=0.6&amp;play=0&amp;origins=${encodeURIComponent(hosts.origin)}"></iframe>`;
  Object.assign(pages, {
    '/host.js': {
      type: 'text/javascript',
      body: `window.__messages = [];
addEventListener('message', (e) => { if (e.source === document.getElementById('f').contentWindow) window.__messages.push(e.data); });
window.ask = (message) => new Promise((resolve) => {
  const id = Math.random().toString(36).slice(2);
  const done = (e) => { if (e.data && e.data.id === id) { removeEventListener('message', done); resolve(e.data); } };
  addEventListener('message', done);
  document.getElementById('f').contentWindow.postMessage({ ...message, id }, '*');
});`,
    },
    '/frame.html': { body: page('A sandboxed frame', frame(site.url), '<script src="/host.js"></script>') },
    '/bare-frame.html': { body: page('A frame from a host without CORS', frame(bare.url)) },
    '/element.html': { body: page('Two elements', '<quat-playground id="a" scene="slerp" t="0.25" play="0"></quat-playground><quat-playground id="b" scene="gimbal" unit="deg"></quat-playground>', `<script type="module" src="${site.url}quat-playground.js"></script>`) },
  });
  browser = await launchFirefox();
});

after(async () => {
  await browser?.close().catch(() => {});
  for (const s of [site, bare, hosts]) await s?.close();
});

/** The text of readout `name` in `scope` (a page, or a frame). */
const readout = (scope, name) => scope.$eval(`[data-readout="${name}"]`, (e) => e.textContent);

/** Types `value` into text field `name` as a person does (select, type, Tab to commit). */
async function typeInto(p, name, value) {
  await p.$eval(`[data-field="${name}"]`, (e) => {
    e.focus();
    e.select();
  });
  await p.keyboard.type(String(value));
  await p.keyboard.press('Tab');
}

/** Moves slider `name` to `value` (what a drag ends with: the value, then input and change). */
function slide(p, name, value) {
  return p.$eval(
    `[data-field="${name}"]`,
    (e, value) => {
      e.value = String(value);
      e.dispatchEvent(new Event('input', { bubbles: true }));
      e.dispatchEvent(new Event('change', { bubbles: true }));
    },
    value,
  );
}

/** Waits until readout `name` reads `want`; fails with what it read. */
async function readoutBecomes(p, name, want, timeout = 5000) {
  try {
    await p.waitForFunction((name, want) => document.querySelector(`[data-readout="${name}"]`)?.textContent === want, { timeout }, name, want);
  } catch {
    assert.equal(await readout(p, name), want, `readout ${name}`);
  }
}

/**
 * One control per scene and the readout it changes, with the value worked out by hand from the
 * lecture's formulas (README, "Conventions": (w, x, y, z), radians, 4 decimals).
 */
const CHANGES = {
  // z1 = 3 + i, z2 = -1 + i (default): z1 + z2 = 2 + 2i.
  complex: [(p) => typeInto(p, 'z1-re', '3'), 'z1 + z2', '2.0000 + 2.0000i'],
  // p = (0, 1, 2, 0), q = (2, 0, 1, 1) (default): p + q = (2, 1, 3, 1).
  algebra: [(p) => typeInto(p, 'p-w', '0'), 'p + q', '(2.0000, 1.0000, 3.0000, 1.0000)'],
  // 90 degrees about (1, 1, 0)/sqrt 2: q = (cos 45°, sin 45°/sqrt 2, sin 45°/sqrt 2, 0) = (0.7071, 0.5, 0.5, 0).
  'axis-angle': [(p) => typeInto(p, 'angle', String(Math.PI / 2)), 'q', '(w, x, y, z) = (0.7071, 0.5000, 0.5000, 0.0000)'],
  // q = (1/2, 1/2, 1/2, 1/2) by default; w = 0 gives (0, 1, 1, 1)/√3, projected to
  // (x, y, z)/(1 + w) = (1/√3, 1/√3, 1/√3) = (0.5774, 0.5774, 0.5774).
  hypersphere: [(p) => typeInto(p, 'q-w', '0'), 's(q)', '(0.5774, 0.5774, 0.5774)'],
  // "Another one": seed 1 (the default) becomes 2. (The cube shows the answer only once it is
  // right, so the picture may stay.)
  exercise: [(p) => p.click('[data-action="another"]'), 'seed', '2', false],
  // Angle 0: q = 1, and R_q v = v = (1, 0, 0).
  conventions: [(p) => typeInto(p, 'angle', '0'), 'v′ = R_q v', '(1.0000, 0.0000, 0.0000)'],
  // The t slider.
  slerp: [(p) => slide(p, 't', 0.7), 't', '0.7000'],
  // b = 0.2 (a = 30°, c = 15° by default): out of lock, toEuler(fromEuler(a, b, c)) gives a, b, c back.
  gimbal: [(p) => typeInto(p, 'angle-b', '0.2'), 'toEuler(q)', `(${(Math.PI / 6).toFixed(4)} rad, 0.2000 rad, ${(Math.PI / 12).toFixed(4)} rad)`],
  // N = 1000 steps.
  'pros-cons': [(p) => p.select('[data-field="steps"]', '1000'), 'N', '1000 steps of 0.0100 rad about (1.0000, 2.0000, 3.0000)'],
  // (1 + 2i)/(3 + 4i) = (1 + 2i)(3 − 4i)/25 = (11 + 2i)/25. (Its chart shows p and q, which
  // stay: the picture does not change.)
  calculator: [
    async (p) => {
      await p.$eval('[data-field="calc-source"]', (e) => {
        e.focus();
        e.select();
      });
      await p.keyboard.type('(1 + 2i)/(3 + 4i)');
    },
    'result',
    '0.4400 + 0.0800i',
    false,
  ],
};

describe('Firefox ESR', { skip: unavailable ? `Firefox cannot run here: ${unavailable}` : false }, () => {
  for (const scene of SCENES) {
    test(`the ${scene.id} scene loads and draws in Firefox with no console error, and a control updates its readout`, async () => {
      const { page: p, problems, close } = await openFirefoxPage(browser, `${site.url}index.html#${scene.id}?v=1&play=0`);
      const fraction = await canvasDrawn(p);
      assert.ok(fraction > 0.01, `${scene.id}: ${(fraction * 100).toFixed(2)} % of the canvas is drawn`);
      if (scene.id === 'benchmark') {
        // The control is Run (N = 64): peers load, and every result matches the f64 reference.
        await p.click('[data-field="bench-n-64"]');
        await p.click('[data-action="run-benchmark"]');
        await p.waitForFunction(() => ['done', 'failed'].includes(document.querySelector('[data-readout="benchmark status"]').dataset.state), { timeout: 60_000 });
        assert.equal(await readout(p, 'benchmark status'), 'Done: every result matched the f64 reference. Run again to see the noise.');
      } else {
        const [act, name, want, pictureChanges = true] = CHANGES[scene.id];
        assert.notEqual(await readout(p, name), want, `${scene.id}: ${name} starts elsewhere`);
        const before = await p.evaluate(() => document.querySelector('.scene-canvas').toDataURL());
        await act(p);
        await readoutBecomes(p, name, want);
        const after = await p.evaluate(() => document.querySelector('.scene-canvas').toDataURL());
        if (pictureChanges) assert.ok(after !== before, `${scene.id}: the picture changed with the control`);
      }
      assert.deepEqual(problems, [], `${scene.id}: no console error in Firefox`);
      await close();
    });
  }

  test('the sandboxed frame from another origin draws, answers its host, and posts its height', async () => {
    const { page: p, problems, close } = await openFirefoxPage(browser, `${hosts.origin}/frame.html`, { ready: () => window.__messages?.some((m) => m.type === 'quat-playground:ready') });
    const frame = p.frames().find((f) => f.url().includes('embed.html'));
    assert.ok(frame, 'the frame is there');
    await frame.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    assert.equal(await frame.evaluate(() => self.origin), 'null', 'the frame is sandboxed');
    assert.ok((await canvasDrawn(frame)) > 0.05, 'the frame draws');
    const answer = await p.evaluate(() => window.ask({ type: 'quat-playground:set-state', state: { t: 0.9 } }));
    assert.deepEqual([answer.state.t, answer.messages], [0.9, []]);
    await frame.waitForFunction(() => document.querySelector('[data-readout="t"]').textContent === '0.9000');
    await p.waitForFunction(() => window.__messages.some((m) => m.type === 'quat-playground:resize'));
    const heights = await p.evaluate(() => window.__messages.filter((m) => m.type === 'quat-playground:resize').map((m) => m.height));
    const content = await frame.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
    assert.ok(Math.abs(heights.at(-1) - content) <= 1, `the last height posted (${heights.at(-1)}) is the content's (${content})`);
    assert.deepEqual(problems, [], 'no console error');
    await close();
  });

  test('two custom elements from another origin draw and follow their own attributes', async () => {
    const { page: p, problems, close } = await openFirefoxPage(browser, `${hosts.origin}/element.html`, { ready: () => [...document.querySelectorAll('quat-playground')].every((e) => e.dataset.ready === 'true') });
    for (const id of ['#a', '#b']) assert.ok((await canvasDrawn(p, { host: id })) > 0.05, `${id} draws`);
    await p.evaluate(() => document.getElementById('a').setAttribute('t', '0.5'));
    await p.waitForFunction(() => document.getElementById('a').state.t === 0.5);
    await p.waitForFunction(() => document.getElementById('a').shadowRoot.querySelector('[data-readout="t"]').textContent === '0.5000');
    assert.equal(await p.evaluate(() => document.getElementById('b').state.unit), 'deg', 'b keeps its own settings');
    assert.match(await p.evaluate(() => document.getElementById('b').shadowRoot.querySelector('[data-readout="toEuler(q)"]').textContent), /°/, 'b shows degrees');
    assert.deepEqual(problems, [], 'no console error');
    await close();
  });

  test('a frame from a host without Access-Control-Allow-Origin says so, in Firefox too', async () => {
    const { page: p, close } = await openFirefoxPage(browser, `${hosts.origin}/bare-frame.html`, { ready: null });
    const frame = p.frames().find((f) => f.url().includes('embed.html'));
    await frame.waitForFunction(() => document.querySelector('.load-failure'));
    const box = await frame.evaluate(() => {
      const b = document.querySelector('.load-failure');
      return { kind: b.dataset.loadFailure, text: b.textContent, height: b.getBoundingClientRect().height };
    });
    assert.equal(box.kind, 'cors', box.text);
    assert.match(box.text, /was blocked by CORS: the server did not send Access-Control-Allow-Origin/);
    assert.ok(box.height > 60, `a visible message: ${box.height} px`);
    await close();
  });
});
