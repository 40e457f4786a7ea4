// The lecture tour in one browser (README, "Tours"): the whole VGP334 tour walked forward and
// back with the clicker's keys, every step's link compared byte for byte (and what the audience
// changed is reset); each prediction hides its outcome (the DOM, and the canvas region is
// covered) until V reveals it; the presenter window and the slide follow each other over a
// BroadcastChannel; broken tour files show their messages and start nothing; axe-core on a step
// and a prediction; the lecture-hall slide at 1280x720 has caption, picture and formula on one
// screen, not overlapping. Screenshots for a human go to test-results/tour/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

import { startSuite, openPage, assertNoProblems, typeInto } from './harness.mjs';
import { measureScene, slideMisses, assertNoOverlapOrSideScroll, PX } from './layout-probe.mjs';
import { repoDir, webDir } from './server.mjs';

const TOUR = JSON.parse(fs.readFileSync(path.join(webDir, 'tours', 'vgp334.json'), 'utf8'));
const N = TOUR.steps.length;
const SLIDE = { width: 1280, height: 720 };
const SHOTS = path.join(repoDir, 'test-results', 'tour');

let suite;
before(async () => {
  suite = await startSuite();
  fs.mkdirSync(SHOTS, { recursive: true });
});
after(async () => suite?.stop());

/** Waits until step `k` of tour `name` is shown exactly (the player's `data-tour-settled`). */
async function settled(page, k, name = 'vgp334') {
  try {
    await page.waitForFunction(([k, name]) => location.hash.split('?')[0] === `#tour/${name}/${k}` && document.documentElement.dataset.tourSettled === 'true', [k, name]);
  } catch (err) {
    const now = await page.evaluate(() => `${location.hash}, settled ${document.documentElement.dataset.tourSettled}, focus ${document.activeElement?.tagName}.${document.activeElement?.className}`);
    throw new Error(`step ${k} of ${name} was not shown (the page: ${now}): ${err.message}`);
  }
}

/** What a step shows: the address, the scene's full link, the caption, the messages. */
const snapshot = (page) =>
  page.evaluate(() => ({
    hash: location.hash,
    scene: window.__qp.scene,
    link: window.__qp.host?.link() ?? null,
    caption: document.querySelector('.tour-caption')?.textContent ?? null,
    linkMessages: Array.from(document.querySelectorAll('.link-messages:not([hidden]) li, .tour-messages:not([hidden])'), (e) => e.textContent),
  }));

/** Whether the outcome is hidden: the covers, what is under them, and what is at the canvas's centre. */
const hiddenState = (page) =>
  page.evaluate(() => {
    const box = document.querySelector('.canvas-box');
    const r = box.getBoundingClientRect();
    const top = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
    const readout = document.querySelector('.readout');
    const line = document.querySelector('.formula .formula-line');
    return {
      pictureCovered: !!top?.closest('.tour-cover'),
      // The canvas, or its box where a locked (inert) canvas is not hit-tested: no cover on top.
      canvasAtCentre: !!top?.closest('.canvas-box') && !top.closest('.tour-cover'),
      readoutsVisible: getComputedStyle(readout).visibility === 'visible',
      formulaVisible: line ? getComputedStyle(line).visibility === 'visible' : null,
      revealButton: !!document.querySelector('[data-action="reveal"]:not([hidden])'),
      answer: document.querySelector('.tour-answer')?.textContent ?? '',
    };
  });

/** The slide's boxes at 1280x720: picture and formulas (layout-probe) and the caption panel. */
async function slideProblems(page, where) {
  const m = await page.evaluate(measureScene);
  const caption = await page.evaluate(() => {
    const r = document.querySelector('.tour-panel').getBoundingClientRect();
    return { left: r.left, top: r.top + window.scrollY, right: r.right, bottom: r.bottom + window.scrollY };
  });
  const misses = slideMisses(m, where);
  const inside = caption.left >= -PX && caption.top >= -PX && caption.right <= m.viewport.width + PX && caption.bottom <= m.viewport.height + PX;
  if (!inside) misses.push(`${where}: the caption [${caption.left}, ${caption.top}]–[${caption.right}, ${caption.bottom}] is not wholly in the viewport`);
  const overlap = (a, b) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > PX && Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > PX;
  if (overlap(caption, m.picture)) misses.push(`${where}: the caption overlaps the picture`);
  for (const f of m.formulas) if (overlap(caption, f)) misses.push(`${where}: the caption overlaps a formula`);
  if (m.scroll.height > m.viewport.height + PX && m.formulas.some((f) => f.bottom > m.viewport.height + PX)) misses.push(`${where}: the formula needs a scroll`);
  assertNoOverlapOrSideScroll(m, where);
  return misses;
}

/** Steps forward and back: the links of both walks, by step (1-based). */
const forward = [];

test('the VGP334 tour walked forward then back with the clicker: each step’s link is byte-identical both ways, audience changes are reset, predictions hide their outcome until V', async () => {
  const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#tour/vgp334/1?lecture=1`, { viewport: SLIDE, reducedMotion: 'reduce' });
  const layout = [];
  const predictions = [];
  await settled(page, 1);
  for (let k = 1; k <= N; k++) {
    await settled(page, k);
    const s = await snapshot(page);
    assert.equal(s.hash, `#tour/vgp334/${k}`, `step ${k}: the address`);
    assert.equal(s.scene, TOUR.steps[k - 1].scene, `step ${k}: the scene`);
    assert.equal(s.caption, TOUR.steps[k - 1].caption, `step ${k}: the caption`);
    assert.deepEqual(s.linkMessages, [], `step ${k}: the step's state is shown without a message`);
    // `lock`: the named controls are disabled (and only while the step is shown); `highlight`: rung.
    const { lock = [], highlight = [] } = TOUR.steps[k - 1];
    const marks = await page.evaluate(() => ({
      locked: Array.from(document.querySelectorAll('[data-tour-locked]'), (e) => (e.matches('canvas') ? e.inert : e.disabled)),
      rung: document.querySelectorAll('.tour-highlight').length,
    }));
    if (lock.length) assert.ok(marks.locked.length >= lock.length && marks.locked.every(Boolean), `step ${k}: ${lock} locked (${marks.locked})`);
    else assert.equal(marks.locked.length, 0, `step ${k}: nothing stays locked from the step before`);
    if (highlight.length) assert.ok(marks.rung >= highlight.length, `step ${k}: ${highlight} highlighted (${marks.rung} marks)`);
    if (TOUR.steps[k - 1].prediction) {
      const p = TOUR.steps[k - 1].prediction;
      const hide = p.hide ?? ['picture', 'formula', 'readouts'];
      const h = await hiddenState(page);
      assert.equal(h.revealButton, true, `step ${k}: Reveal is offered`);
      assert.equal(h.pictureCovered, hide.includes('picture'), `step ${k}: the canvas region is covered (${hide})`);
      assert.equal(h.readoutsVisible, !hide.includes('readouts'), `step ${k}: the readouts are hidden`);
      if (h.formulaVisible !== null) assert.equal(h.formulaVisible, !hide.includes('formula'), `step ${k}: the formula's numbers are hidden`);
      assert.equal(h.answer, '', `step ${k}: no answer before Reveal`);
      const question = await page.locator('.tour-question').textContent();
      assert.ok(question.includes(p.question), `step ${k}: the question is on the slide`);
      assert.equal(await page.locator('.tour-choices li').count(), p.choices.length, `step ${k}: the choices are on the slide`);
      if (predictions.length === 0) await page.screenshot({ path: path.join(SHOTS, `step-${k}-prediction-before.png`) });
      await page.keyboard.press('v');
      const r = await hiddenState(page);
      assert.deepEqual([r.pictureCovered, r.readoutsVisible, r.revealButton], [false, true, false], `step ${k}: V reveals everything`);
      assert.equal(r.canvasAtCentre, true, `step ${k}: the canvas is on top again`);
      assert.ok(r.answer.includes(p.choices[p.answer - 1]), `step ${k}: the answer is said (${r.answer})`);
      if (predictions.length === 0) await page.screenshot({ path: path.join(SHOTS, `step-${k}-prediction-after.png`) });
      predictions.push(k);
      assert.equal((await snapshot(page)).link, s.link, `step ${k}: revealing does not change the state`);
    }
    // The slide's boxes on each scene's first step and on the first prediction (after Reveal).
    const scene = TOUR.steps[k - 1].scene;
    if (k === 1 || scene !== TOUR.steps[k - 2].scene || predictions.length === 1) layout.push(...(await slideProblems(page, `step ${k}`)));
    if ([1, 9, 16, 22].includes(k)) await page.screenshot({ path: path.join(SHOTS, `step-${k}-lecture.png`) });
    forward[k] = s.link;
    if (k === 2) {
      // The audience changes the scene; the tour's next visit resets it.
      await typeInto(page, 'z1-re', '5');
      await page.waitForFunction(() => window.__qp.host.link().includes('z1=5,1'));
    }
    if (k < N) await page.keyboard.press('PageDown');
  }
  assert.ok(predictions.length >= 4, `${predictions.length} predictions`);
  // PageDown at the last step stays there.
  await page.keyboard.press('PageDown');
  await settled(page, N);
  for (let k = N - 1; k >= 1; k--) {
    await page.keyboard.press('PageUp');
    await settled(page, k);
    const s = await snapshot(page);
    assert.equal(s.link, forward[k], `step ${k}: the link reached backward is byte-identical to the link reached forward`);
    assert.equal(s.caption, TOUR.steps[k - 1].caption, `step ${k}: the caption backward`);
  }
  assert.deepEqual(layout, [], `the lecture-hall slide at 1280x720:\n  ${layout.join('\n  ')}`);
  // The caption is announced: an aria-live region that holds the step's caption.
  assert.equal(await page.locator('.tour-caption').getAttribute('aria-live'), 'polite');
  await assertNoProblems(page, problems, 'the tour walk');
  await context.close();
});

test('between two steps of one scene the numbers tween, and the last frame is the exact state', async () => {
  // Steps 16 -> 17 (axis-angle: the angle moves). With motion allowed, the same link as without.
  const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}#tour/vgp334/16?lecture=1`, { viewport: SLIDE, reducedMotion: 'no-preference' });
  await settled(page, 16);
  // The angle at every frame from before the key until the step is settled.
  await page.evaluate(() => {
    window.__angles = [];
    const frame = () => {
      window.__angles.push(window.__qp.host.state().angle);
      if (document.documentElement.dataset.tourSettled !== 'true' || window.__angles.length < 3) requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  });
  await page.keyboard.press('PageDown');
  await settled(page, 17);
  const s = await snapshot(page);
  assert.equal(s.link, forward[17], 'step 17 after a tween: byte-identical to the step reached without motion');
  const [a, b] = [TOUR.steps[15].state.angle, TOUR.steps[16].state.angle];
  const angles = await page.evaluate(() => window.__angles);
  assert.ok(angles.some((v) => v > a && v < b), `some frame shows an angle strictly between step 16's ${a} and step 17's ${b}: ${angles.join(', ')}`);
  await assertNoProblems(page, problems, 'the tween');
  await context.close();
});

test('the presenter window and the slide stay on the same step whichever pages, with notes, next step, answer and counts', async () => {
  const context = await suite.browser.newContext({ viewport: SLIDE, reducedMotion: 'reduce' });
  const open = async (url) => {
    const page = await context.newPage();
    page.setDefaultTimeout(10_000);
    await page.goto(url);
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    return page;
  };
  const slide = await open(`${suite.server.url}#tour/vgp334/6?lecture=1`);
  const presenter = await open(`${suite.server.url}#tour/vgp334/6?presenter=1`);
  await settled(slide, 6);
  await settled(presenter, 6);
  // When the key went down in the presenter window, and when the slide changed its address and
  // had shown the step (in-page clocks of one browser): printed, not asserted (no timed claims).
  await presenter.evaluate(() => document.addEventListener('keydown', () => (window.__keyAt = Date.now()), { capture: true }));
  await slide.evaluate(() => {
    const replace = history.replaceState.bind(history);
    history.replaceState = (...args) => {
      if (String(args[2]).endsWith('/7')) window.__addressAt ??= Date.now();
      return replace(...args);
    };
    new MutationObserver(() => {
      if (location.hash.endsWith('/7') && document.documentElement.dataset.tourSettled === 'true') window.__shownAt ??= Date.now();
    }).observe(document.documentElement, { attributes: true, attributeFilter: ['data-tour-settled'] });
  });
  await presenter.keyboard.press('PageDown');
  await settled(slide, 7);
  const keyAt = await presenter.evaluate(() => window.__keyAt);
  const [addressAt, shownAt] = await slide.evaluate(() => [window.__addressAt, window.__shownAt]);
  console.log(`# the slide followed the presenter: its address ${addressAt - keyAt} ms and the step shown ${shownAt - keyAt} ms after the key (BroadcastChannel; printed, not asserted)`);
  assert.equal(await presenter.locator('[data-presenter="now"] h3').textContent(), `Now: step 7 of ${N} · ${TOUR.steps[6].title}`);
  assert.ok((await presenter.locator('.presenter-notes').textContent()).includes(TOUR.steps[6].notes), 'the notes of step 7');
  assert.ok((await presenter.locator('[data-presenter="next"]').textContent()).includes(TOUR.steps[7].caption), 'the next step');
  const p = TOUR.steps[6].prediction;
  assert.ok((await presenter.locator('.presenter-prediction .tour-right').textContent()).includes(p.choices[p.answer - 1]), 'the answer is marked for the presenter');
  assert.match(await presenter.locator('.presenter-timer').textContent(), /^Run \d+:\d\d · this step \d+:\d\d$/);
  // Counts typed in the presenter window appear on the slide; Reveal there uncovers the slide.
  await presenter.locator('[data-count="1"]').fill('12');
  await presenter.locator('[data-count="1"]').dispatchEvent('change');
  await slide.waitForFunction(() => document.querySelector('.tour-choices li[data-choice="1"]')?.textContent.includes('12 hands')).catch(async (err) => {
    throw new Error(`the slide does not show the count: ${await slide.locator('.tour-choices').textContent()} (${err.message})`);
  });
  assert.equal((await hiddenState(slide)).pictureCovered, true, 'covered before the presenter reveals');
  await presenter.locator('[data-action="reveal"]').click();
  await slide.waitForFunction(() => !document.querySelector('[data-tour-covered]')).catch(async (err) => {
    throw new Error(`the slide stays covered: ${await slide.evaluate(() => localStorage.getItem('qp-tour-run:vgp334'))} (${err.message})`);
  });
  assert.ok((await hiddenState(slide)).answer.includes('Hands: 1: 12'), 'the count stays with the run');
  // And back: the slide pages, the presenter follows.
  await slide.keyboard.press('PageUp');
  await settled(presenter, 6);
  await slide.keyboard.press('ArrowRight');
  await settled(presenter, 7);
  await settled(slide, 7);
  await presenter.screenshot({ path: path.join(SHOTS, 'presenter-step-7.png') });
  await context.close();
});

test('broken tour files show a message naming the step and the field, and no scene starts', async () => {
  const context = await suite.browser.newContext({ viewport: SLIDE });
  const valid = (steps) => JSON.stringify({ format: 'quat-playground-tour', version: 1, title: 'Broken', steps });
  const files = {
    'not-json': ['{"steps": [', /the tour file is not valid JSON/],
    'bad-scene': [valid([{ scene: 'complex', caption: 'a' }, { scene: 'quaternions', caption: 'b' }]), /step 2, field "scene": there is no scene "quaternions"/],
    'bad-value': [valid([{ scene: 'slerp', caption: 'a', state: { t: 1.5 } }]), /step 1, field "state\.t": 1\.5 is outside 0 to 1/],
    'bad-param': [valid([{ scene: 'gimbal', caption: 'a', state: { roll: 1 } }]), /step 1, field "state\.roll": the scene gimbal has no parameter "roll"/],
    'no-caption': [valid([{ scene: 'algebra' }]), /step 1, field "caption": is missing/],
  };
  await context.route('**/tours/*.json', (route) => {
    const name = new URL(route.request().url()).pathname.split('/').pop().replace(/\.json$/, '');
    const file = files[name];
    return file ? route.fulfill({ status: 200, contentType: 'application/json', body: file[0] }) : route.fulfill({ status: 404, contentType: 'text/plain', body: 'Not Found' });
  });
  const page = await context.newPage();
  for (const [name, [, message]] of Object.entries(files)) {
    // Every file on the full page; one of them in a frame too (the same loader and messages).
    for (const url of [`${suite.server.url}#tour/${name}/1`, ...(name === 'bad-value' ? [`${suite.server.url}embed.html?tour=${name}&step=1`] : [])]) {
      await page.goto('about:blank');
      await page.goto(url);
      await page.waitForSelector('[data-tour-error]');
      const text = await page.locator('[data-tour-error]').textContent();
      assert.match(text, message, `${url}: the message`);
      assert.equal(await page.locator('.scene-canvas').count(), 0, `${url}: no scene started`);
    }
  }
  await page.goto(`${suite.server.url}#tour/missing/1`);
  await page.waitForSelector('[data-tour-error]');
  assert.match(await page.locator('[data-tour-error]').textContent(), /there is no tour "missing": tours\/missing\.json answered 404/);
  await context.close();
});

test('a tour step embeds: embed.html?tour=vgp334&step=3 shows the step, its caption and its covered prediction', async () => {
  const { context, page, problems } = await openPage(suite.browser, `${suite.server.url}embed.html?tour=vgp334&step=3`, { viewport: { width: 960, height: 700 }, reducedMotion: 'reduce' });
  assert.equal(await page.evaluate(() => window.__qp.scene), 'complex');
  assert.equal(await page.locator('.tour-caption').textContent(), TOUR.steps[2].caption);
  assert.equal((await hiddenState(page)).pictureCovered, true);
  assert.ok((await page.evaluate(() => window.__qp.host.link())).includes('z1=0,1&z2=0,1'), 'the step’s state');
  await page.keyboard.press('v');
  assert.equal((await hiddenState(page)).pictureCovered, false);
  await assertNoProblems(page, problems, 'the embedded step');
  await context.close();
});

test('axe-core finds no serious or critical violation that the tour adds, on a tour step and on a prediction step', async () => {
  // Compared with the same scene and state without the tour (a scene's own findings in
  // lecture-hall mode, e.g. the algebra panels' scrolling regions, are the scene's, and listed).
  const axe = createRequire(path.join(webDir, 'package.json'))('axe-core');
  const serious = async (url, k) => {
    const { context, page } = await openPage(suite.browser, url, { viewport: SLIDE, reducedMotion: 'reduce' });
    if (k) await settled(page, k);
    await page.evaluate(axe.source); // through the DevTools protocol, so the page's CSP does not apply
    const result = await page.evaluate(() => window.axe.run(document, { resultTypes: ['violations'] }));
    const link = k ? await page.evaluate(() => window.__qp.host.link()) : null;
    await context.close();
    return { link, violations: result.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical') };
  };
  const found = [];
  for (const k of [2, 10]) {
    const tour = await serious(`${suite.server.url}#tour/vgp334/${k}?lecture=1`, k);
    const plain = await serious(`${suite.server.url}#${TOUR.steps[k - 1].scene}?${tour.link}`);
    const own = new Set(plain.violations.map((v) => v.id));
    if (own.size) console.log(`# step ${k}: the scene alone has ${[...own].join(', ')} in lecture-hall mode (not the tour's)`);
    for (const v of tour.violations) {
      const inTour = v.nodes.filter((n) => n.target.join(' ').includes('tour'));
      if (!own.has(v.id) || inTour.length) found.push(`step ${k}: ${v.id} (${v.impact}) ${v.help}: ${(inTour.length ? inTour : v.nodes).slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`);
    }
  }
  assert.deepEqual(found, [], `serious accessibility violations:\n  ${found.join('\n  ')}`);
});

test('on a phone (390x844) a step shows the picture, then the caption', async () => {
  const { context, page } = await openPage(suite.browser, `${suite.server.url}#tour/vgp334/20`, { viewport: { width: 390, height: 844 }, reducedMotion: 'reduce', isMobile: true, hasTouch: true });
  await settled(page, 20);
  const boxes = await page.evaluate(() => ['.canvas-box', '.tour-panel'].map((s) => document.querySelector(s).getBoundingClientRect().toJSON()));
  assert.ok(boxes[1].top >= boxes[0].bottom - 1, 'the caption is below the picture');
  assert.ok(boxes[1].right <= 390 + PX && boxes[1].left >= -PX, 'the caption fits the width');
  await page.screenshot({ path: path.join(SHOTS, 'step-20-phone.png'), fullPage: false });
  await context.close();
});
