// End-to-end tests of the axis-angle rotation scene (#axis-angle), in headless Chromium:
// it loads with no problems and plays; Pause stops the picture; Reset gives angle 0 where the
// red, green, blue and yellow axes all show; the presets give the lecture's classic cases (the
// numbers derived by hand here, and checked against the core loaded in node); typed values in
// degrees and xyzw order follow the settings; bad values (empty, letters, 1e400, the zero axis)
// get a message beside their field and the scene keeps its last good state; dragging on the
// sphere gizmo aims the axis and dragging elsewhere orbits; the canvas is sharp at
// devicePixelRatio 2; prefers-reduced-motion starts paused.
// Screenshots for a human: test-results/screenshots/axis-angle*.png.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import { assertNoProblems, canvasStats, changed, formulaMatching, matrixCells, openPage, readout, screenshot, sleep, startSuite, tuple, typeInto } from './harness.mjs';

/** The colours of crate/scene.rs: body axes x, y, z and the rotation axis. */
const COLORS = { red: [230, 57, 70], green: [42, 157, 80], blue: [40, 110, 230], yellow: [245, 190, 40] };
const MIN_COLOR_PIXELS = 15; // per colour, in CSS-pixel units (times dpr^2)
const SETTINGS_KEY = 'quaternion-playground.settings.v1';

let suite;
let core;
let url;

before(async () => {
  suite = await startSuite(); // checks that web/pkg exists and parses
  core = await import('../../web/pkg/quaternion_playground.js');
  core.initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });
  url = `${suite.server.url}#axis-angle`;
});

after(async () => {
  await suite?.stop();
});

/** The core's quaternion for an axis and an angle, as the readout prints it. */
function coreQ(axis, angle, order = 'wxyz') {
  const q = core.Quaternion.rotationAxis(axis[0], axis[1], axis[2], angle);
  try {
    const [w, x, y, z] = q.toArray();
    return order === 'xyzw' ? `(x, y, z, w) = ${tuple([x, y, z, w])}` : `(w, x, y, z) = ${tuple([w, x, y, z])}`;
  } finally {
    q.free();
  }
}

const playButton = '[data-action="play"]';
const text = (page, selector) => page.locator(selector).first().textContent();
const fieldMessage = (page, name) => page.locator(`.field:has([data-field="${name}"]) .field-message`).first().textContent();
const invalid = (page, name) => page.locator(`[data-field="${name}"]`).first().getAttribute('aria-invalid');
const preset = (page, name) => page.click(`[data-preset="${name}"]`);
async function typePoint(page, p) {
  for (const [i, c] of ['x', 'y', 'z'].entries()) await typeInto(page, `point-${c}`, p[i]);
}

function assertAxesDrawn(stats, when) {
  const scale = stats.dpr * stats.dpr;
  for (const [name, count] of Object.entries(stats.counts)) {
    assert.ok(count >= MIN_COLOR_PIXELS * scale, `${when}: only ${count} ${name} pixels (want >= ${MIN_COLOR_PIXELS * scale})`);
  }
}

function assertSharp(stats, dpr) {
  assert.equal(stats.dpr, dpr);
  assert.equal(stats.width, Math.round(stats.cssWidth * dpr), `backing width ${stats.width} for ${stats.cssWidth} CSS px at ${dpr}x`);
  assert.equal(stats.height, Math.round(stats.cssHeight * dpr), `backing height ${stats.height} for ${stats.cssHeight} CSS px at ${dpr}x`);
}

describe('axis-angle scene', () => {
  test('loads with no problems, plays, pauses, and Reset shows all four axis colours at angle 0', async () => {
    const { context, page, problems } = await openPage(suite.browser, url, { colorScheme: 'dark' });
    try {
      assert.equal(await page.evaluate(() => window.__qp.scene), 'axis-angle');
      assert.equal(await text(page, playButton), 'Pause', 'starts playing (no reduced motion)');
      await sleep(250);
      const a = await canvasStats(page);
      assertSharp(a, 1);
      await sleep(300);
      const b = await canvasStats(page);
      const turned = await changed(page, a, b);
      assert.ok(turned > 0.002, `the picture should change while playing: ${(turned * 100).toFixed(3)}% changed`);

      await page.click(playButton);
      assert.equal(await text(page, playButton), 'Play');
      await sleep(100);
      const p1 = await canvasStats(page);
      const angle1 = await readout(page, 'angle θ');
      await sleep(350);
      const p2 = await canvasStats(page);
      assert.equal(await changed(page, p1, p2), 0, 'paused, yet the picture changed');
      assert.equal(await readout(page, 'angle θ'), angle1, 'paused, yet the angle moved');

      await page.click('[data-action="reset"]');
      assert.equal(await readout(page, 'angle θ'), '0.0000 rad');
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (1.0000, 0.0000, 0.0000, 0.0000)');
      // The default axis (1, 1, 0) / sqrt 2.
      assert.equal(await readout(page, 'axis v'), '(0.7071, 0.7071, 0.0000)');
      const zero = await canvasStats(page, { colors: COLORS });
      assertAxesDrawn(zero, 'paused at angle 0');
      assert.ok((await changed(page, p2, zero)) > 0.002, 'Reset while paused redraws');
      assert.equal(await page.getAttribute('.readout', 'aria-live'), 'polite');
      assert.match(await page.getAttribute('.scene-canvas', 'aria-label'), /rotation axis v/);
      await assertNoProblems(page, problems, 'play, pause, reset');
    } finally {
      await context.close();
    }
  });

  test('the presets give the classic cases, and q to -q is the same rotation', async () => {
    const { context, page, problems } = await openPage(suite.browser, url, { reducedMotion: 'reduce', colorScheme: 'dark' });
    try {
      const start = await canvasStats(page);
      // 90 degrees about x: q = (cos 45°, sin 45°, 0, 0); R_x(90°) takes y to z.
      await preset(page, 'x90');
      assert.equal(await readout(page, 'q'), `(w, x, y, z) = ${tuple([Math.SQRT1_2, Math.SQRT1_2, 0, 0])}`);
      assert.equal(await readout(page, 'q'), coreQ([1, 0, 0], Math.PI / 2), 'as the core computes it');
      assert.equal(await readout(page, 'angle θ'), '1.5708 rad');
      const x90 = await canvasStats(page);
      assert.ok((await changed(page, start, x90)) > 0.002, 'the preset redraws the cube');
      await typePoint(page, [0, 1, 0]);
      assert.equal(await readout(page, 'image q p q⁻¹'), '(0.0000, 0.0000, 1.0000)');
      const difference = Number(await readout(page, 'max |M − R_q|'));
      assert.ok(difference >= 0 && difference < 1e-15, `max |M - R_q| = ${difference}`);
      assert.ok((await changed(page, x90, await canvasStats(page))) > 0.0005, 'the new point is drawn');

      // 120 degrees about (1, 1, 1): q = (1/2, 1/2, 1/2, 1/2), x -> y -> z.
      await preset(page, 'diag120');
      await typePoint(page, [1, 0, 0]);
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.5000, 0.5000, 0.5000, 0.5000)');
      assert.equal(await readout(page, 'image q p q⁻¹'), '(0.0000, 1.0000, 0.0000)');
      assert.equal(await readout(page, 'axis v'), tuple([1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)]));

      // 180 degrees about y: q = j = (0, 0, 1, 0), x -> -x.
      await preset(page, 'y180');
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.0000, 0.0000, 1.0000, 0.0000)');
      assert.equal(await readout(page, 'image q p q⁻¹'), '(-1.0000, 0.0000, 0.0000)');
      const half = await canvasStats(page);

      // q to -q: theta + 2 pi gives -j, the same rotation, the same picture.
      await preset(page, 'negate');
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.0000, 0.0000, -1.0000, 0.0000)');
      assert.equal(await readout(page, 'q'), coreQ([0, 1, 0], 3 * Math.PI));
      assert.match(await readout(page, '−q = q(θ ± 2π)'), /^\(0\.0000, 0\.0000, 1\.0000, 0\.0000\), the same rotation$/);
      assert.match(await readout(page, 'angle θ'), /^9\.4248 rad = 3\.1416 rad \+ one full turn/);
      assert.equal(await readout(page, 'image q p q⁻¹'), '(-1.0000, 0.0000, 0.0000)');
      const negated = await canvasStats(page);
      assert.ok((await changed(page, half, negated)) < 0.001, 'q and -q draw the same picture');
      await preset(page, 'negate');
      assert.equal(await readout(page, 'q'), '(w, x, y, z) = (0.0000, 0.0000, 1.0000, 0.0000)', 'and back');

      // The slider: one turn, in the chosen unit.
      await page.locator('[data-field="angle-slider"]').evaluate((input) => {
        input.value = String(Math.PI / 3);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      });
      assert.equal(await readout(page, 'angle θ'), '1.0472 rad');
      assert.equal(await page.inputValue('[data-field="angle"]'), '1.0472');
      assert.equal(await readout(page, 'q'), coreQ([0, 1, 0], Math.PI / 3));
      await assertNoProblems(page, problems, 'presets');
    } finally {
      await context.close();
    }
  });

  test('typed values follow the settings (degrees, xyzw); bad values get a message beside the field and change nothing', async () => {
    const { context, page, problems } = await openPage(suite.browser, url, { reducedMotion: 'reduce', colorScheme: 'dark' });
    try {
      await page.evaluate((key) => localStorage.setItem(key, JSON.stringify({ angleUnit: 'deg', order: 'xyzw' })), SETTINGS_KEY);
      await page.reload({ waitUntil: 'load' });
      await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
      assert.equal((await text(page, '.field:has([data-field="angle"]) .unit')).trim(), '(deg)');

      // Axis (0, 0, 2) typed in an order that never passes through (0, 0, 0); angle 90 (degrees).
      await typeInto(page, 'axis-z', '2');
      await typeInto(page, 'axis-x', '0');
      await typeInto(page, 'axis-y', '0');
      await typeInto(page, 'angle', '90');
      assert.equal(await readout(page, 'axis v'), '(0.0000, 0.0000, 1.0000)');
      assert.equal(await readout(page, 'angle θ'), '90.00°');
      // q = (cos 45°, (0, 0, 1) sin 45°), listed x, y, z, w.
      assert.equal(await readout(page, 'q'), `(x, y, z, w) = ${tuple([0, 0, Math.SQRT1_2, Math.SQRT1_2])}`);
      assert.equal(await readout(page, 'q'), coreQ([0, 0, 2], Math.PI / 2, 'xyzw'));
      assert.equal(await readout(page, 'image q p q⁻¹'), '(0.0000, 1.0000, 0.0000)', '90° about z takes x to y');
      const good = await canvasStats(page);
      const goodReadouts = await page.locator('.readout').textContent();

      const cases = [
        ['axis-x', '', /type a number/],
        ['axis-y', 'abc', /"abc" is not a number/],
        ['axis-z', '1e400', /too large/],
        ['axis-z', '0', /no direction/], // x and y are 0 in use: the zero axis
        ['angle', 'pi', /not a number/],
        ['angle', '', /type a number/],
        ['point-x', '1e400', /too large/],
        ['point-y', 'one', /not a number/],
      ];
      for (const [name, value, message] of cases) {
        await typeInto(page, name, value);
        assert.match(await fieldMessage(page, name), message, `${name} = ${JSON.stringify(value)}: message beside the field`);
        assert.equal(await invalid(page, name), 'true', `${name} = ${JSON.stringify(value)} is marked invalid`);
        assert.equal(await page.locator('.readout').textContent(), goodReadouts, `${name} = ${JSON.stringify(value)}: the readouts keep the last good state`);
      }
      assert.equal(await changed(page, good, await canvasStats(page)), 0, 'bad values leave the picture as it was');

      // A good value clears the message, and the other axis fields show the values in use.
      await typeInto(page, 'axis-z', '1');
      assert.equal(await fieldMessage(page, 'axis-z'), '');
      assert.equal(await invalid(page, 'axis-x'), null);
      assert.equal(await page.inputValue('[data-field="axis-x"]'), '0');
      assert.equal(await readout(page, 'axis v'), '(0.0000, 0.0000, 1.0000)');
      await typeInto(page, 'angle', '-90');
      // -90° is kept as 630° (theta mod 4 pi): the same quaternion (cos(-45°), (0, 0, 1) sin(-45°)).
      assert.equal(await readout(page, 'q'), `(x, y, z, w) = ${tuple([0, 0, -Math.SQRT1_2, Math.SQRT1_2])}`);
      assert.match(await readout(page, 'angle θ'), /^630\.00° = 270\.00° \+ one full turn/);
      await assertNoProblems(page, problems, 'typed values');
    } finally {
      await context.close();
    }
  });

  test('dragging on the sphere aims the axis; dragging elsewhere orbits the camera', async () => {
    const { context, page, problems } = await openPage(suite.browser, url, { reducedMotion: 'reduce', colorScheme: 'dark' });
    try {
      const box = await page.locator('.scene-canvas').boundingBox();
      const [cx, cy, r] = await page.evaluate(() => window.__qp.instance.gizmo());
      assert.ok(r > 20 && cx + r <= box.width && cy + r <= box.height, `gizmo ${[cx, cy, r]} inside ${box.width}x${box.height}`);
      const before = await canvasStats(page);
      const axisBefore = await readout(page, 'axis v');

      // Dragging on the canvas away from the gizmo orbits the camera; the axis stays.
      await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.5);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width * 0.4 + 60, box.y + box.height * 0.5 + 20, { steps: 5 });
      await page.mouse.up();
      const orbited = await canvasStats(page);
      assert.ok((await changed(page, before, orbited)) > 0.002, 'dragging orbits the camera');
      assert.equal(await readout(page, 'axis v'), axisBefore, 'orbiting leaves the axis alone');

      // Arrow keys on the focused canvas orbit too, without scrolling the page.
      await page.focus('.scene-canvas');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowUp');
      assert.ok((await changed(page, orbited, await canvasStats(page))) > 0.002, 'arrow keys orbit');
      assert.equal(await page.evaluate(() => window.scrollY), 0);

      // Reset puts the camera back (yaw 0.6, pitch 0.45). Pressing the gizmo's centre points the
      // axis at the camera: (sin yaw cos pitch, sin pitch, cos yaw cos pitch), derived in
      // tests/scene_axis_angle.rs.
      await page.click('[data-action="reset"]');
      // Reaching Reset may have scrolled the page: the picture back in view first.
      await page.evaluate(() => window.scrollTo(0, 0));
      const reset = await canvasStats(page);
      await page.mouse.click(box.x + cx, box.y + cy);
      const [yaw, pitch] = [0.6, 0.45];
      const eye = [Math.sin(yaw) * Math.cos(pitch), Math.sin(pitch), Math.cos(yaw) * Math.cos(pitch)];
      assert.equal(await readout(page, 'axis v'), tuple(eye));
      assert.equal(await page.inputValue('[data-field="axis-x"]'), String(Number(eye[0].toFixed(4))), 'the axis fields follow');
      assert.ok((await changed(page, reset, await canvasStats(page))) > 0.0005, 'the new axis is drawn');

      // Dragging from the centre to the right rim: the axis turns to the screen's right,
      // (cos yaw, 0, -sin yaw).
      await page.mouse.move(box.x + cx, box.y + cy);
      await page.mouse.down();
      await page.mouse.move(box.x + cx + r, box.y + cy, { steps: 4 });
      await page.mouse.up();
      assert.equal(await readout(page, 'axis v'), tuple([Math.cos(yaw), 0, -Math.sin(yaw)]));
      await assertNoProblems(page, problems, 'dragging');
    } finally {
      await context.close();
    }
  });

  test('is sharp at devicePixelRatio 2', async () => {
    const { context, page, problems } = await openPage(suite.browser, url, { deviceScaleFactor: 2, colorScheme: 'dark' });
    try {
      await sleep(250);
      const a = await canvasStats(page);
      assertSharp(a, 2);
      await sleep(300);
      assert.ok((await changed(page, a, await canvasStats(page))) > 0.002, '2x: the picture turns while playing');
      await page.click(playButton);
      await page.click('[data-action="reset"]');
      await page.mouse.move(0, 0);
      const still = await canvasStats(page, { colors: COLORS });
      assertAxesDrawn(still, 'paused at angle 0, 2x');
      // What the screen shows is the backing store pixel for pixel (no scaling blur).
      const shot = await page.locator('.scene-canvas').screenshot({ scale: 'device' });
      const diff = await page.evaluate(
        async ({ base64, key, width, height }) => {
          const img = new Image();
          img.src = `data:image/png;base64,${base64}`;
          await img.decode();
          const copy = document.createElement('canvas');
          copy.width = img.naturalWidth;
          copy.height = img.naturalHeight;
          const c = copy.getContext('2d', { willReadFrequently: true });
          c.drawImage(img, 0, 0);
          const shown = c.getImageData(0, 0, copy.width, copy.height).data;
          const own = window.__qpPixels.get(key);
          // The element screenshot covers whole CSS pixels around a fractional box, so the
          // canvas can sit up to 2 device pixels in: compare at each offset, keep the best.
          const w = Math.min(copy.width - 2, width);
          const h = Math.min(copy.height - 2, height);
          let best = Infinity;
          for (let oy = 0; oy <= 2; oy++) {
            for (let ox = 0; ox <= 2; ox++) {
              let sum = 0;
              for (let y = 0; y < h; y++) {
                for (let x = 0; x < w; x++) {
                  const i = 4 * ((y + oy) * copy.width + x + ox);
                  const j = 4 * (y * width + x);
                  sum += Math.abs(shown[i] - own[j]) + Math.abs(shown[i + 1] - own[j + 1]) + Math.abs(shown[i + 2] - own[j + 2]);
                }
              }
              best = Math.min(best, sum / (w * h * 3));
            }
          }
          return { shot: [img.naturalWidth, img.naturalHeight], mean: best };
        },
        { base64: shot.toString('base64'), key: still.key, width: still.width, height: still.height },
      );
      assert.ok(
        diff.shot.every((v, i) => v >= [still.width, still.height][i] - 1 && v <= [still.width, still.height][i] + 4),
        `screenshot ${diff.shot} device px vs backing store ${still.width}x${still.height}`,
      );
      assert.ok(diff.mean < 2, `the canvas on screen differs from its backing store by ${diff.mean.toFixed(2)} per channel (blurry?)`);
      await assertNoProblems(page, problems, '2x');
    } finally {
      await context.close();
    }
  });

  test('prefers-reduced-motion starts paused; screenshots in light, dark and lecture-hall mode', async () => {
    const { context, page, problems } = await openPage(suite.browser, url, { reducedMotion: 'reduce', colorScheme: 'light' });
    try {
      assert.equal(await text(page, playButton), 'Play');
      assert.equal(await readout(page, 'angle θ'), '0.0000 rad');
      const a = await canvasStats(page, { colors: COLORS });
      assertAxesDrawn(a, 'reduced motion');
      await sleep(300);
      assert.equal(await changed(page, a, await canvasStats(page)), 0, 'reduced motion: nothing moves until Play');
      await preset(page, 'diag120');
      await typePoint(page, [1, 0.5, -0.5]);
      await page.evaluate(() => {
        document.activeElement?.blur();
        window.scrollTo(0, 0);
      });
      await screenshot(page, 'axis-angle-light');
      await page.emulateMedia({ colorScheme: 'dark' });
      await screenshot(page, 'axis-angle');
      await page.click('#lecture-toggle');
      await page.evaluate(() => {
        document.activeElement?.blur();
        window.scrollTo(0, 0);
      });
      await sleep(100);
      await screenshot(page, 'axis-angle-lecture');
      await page.click('#lecture-exit');
      await assertNoProblems(page, problems, 'reduced motion and screenshots');
    } finally {
      await context.close();
    }
  });
});

describe('the lecture formulas on the slide', () => {
  test('axis (0, 0, 1), 90°: c = 0, s = 1, the symbolic M and R_q with their entries, the ones that changed highlighted', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${url}?axis=0,0,1&angle=0&play=0`, { reducedMotion: 'reduce' });
    try {
      const m0 = matrixCells(await formulaMatching(page, /^\\small M = /));
      assert.deepEqual(m0.filter((c) => c.highlighted), [], 'nothing is highlighted before a change');
      await typeInto(page, 'angle', Math.PI / 2);
      // By hand, theta = 90 degrees: c = cos theta = 0, s = sin theta = 1.
      const cs = await formulaMatching(page, /^c = \\cos\\theta/);
      assert.match(cs, /c = \\cos\\theta = 0\.000,.*s = \\sin\\theta = 1\.000/, cs);
      // The axis-angle matrix with (x, y, z) = (0, 0, 1), c = 0, s = 1:
      // x^2(1-c)+c = 0, xy(1-c)-zs = -1, xz(1-c)+ys = 0; xy(1-c)+zs = 1, y^2(1-c)+c = 0,
      // yz(1-c)-xs = 0; xz(1-c)-ys = 0, yz(1-c)+xs = 0, z^2(1-c)+c = 1. From theta = 0 (the
      // identity) only the four entries of the x-y block changed.
      const expectM = [
        ['x^2(1{-}c){+}c', '0.000', true], ['xy(1{-}c){-}zs', '-1.000', true], ['xz(1{-}c){+}ys', '0.000', false],
        ['xy(1{-}c){+}zs', '1.000', true], ['y^2(1{-}c){+}c', '0.000', true], ['yz(1{-}c){-}xs', '0.000', false],
        ['xz(1{-}c){-}ys', '0.000', false], ['yz(1{-}c){+}xs', '0.000', false], ['z^2(1{-}c){+}c', '1.000', false],
      ];
      // R_q with q = (cos 45°, 0, 0, sin 45°), w = z = 0.7071: 1-2y^2-2z^2 = 0, 2xy-2wz = -1,
      // 2xz+2wy = 0; 2xy+2wz = 1, 1-2x^2-2z^2 = 0, 2yz-2wx = 0; 2xz-2wy = 0, 2yz+2wx = 0,
      // 1-2x^2-2y^2 = 1: the same four entries changed.
      const expectR = [
        ['1{-}2y^2{-}2z^2', '0.000', true], ['2xy{-}2wz', '-1.000', true], ['2xz{+}2wy', '0.000', false],
        ['2xy{+}2wz', '1.000', true], ['1{-}2x^2{-}2z^2', '0.000', true], ['2yz{-}2wx', '0.000', false],
        ['2xz{-}2wy', '0.000', false], ['2yz{+}2wx', '0.000', false], ['1{-}2x^2{-}2y^2', '1.000', false],
      ];
      for (const [name, pattern, expected] of [['M', /^\\small M = /, expectM], ['R_q', /^\\small R_q = /, expectR]]) {
        const cells = matrixCells(await formulaMatching(page, pattern));
        assert.equal(cells.length, 16, `${name} is the lecture's 4x4 matrix`);
        const block = [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => cells[i]);
        block.forEach((cell, k) => {
          const [symbolic, number, highlighted] = expected[k];
          assert.equal(cell.tex, `\\genfrac{}{}{0pt}{0}{${symbolic}}{\\scriptstyle ${number}}`, `${name} entry ${k}: the lecture's ${symbolic} over its number ${number}`);
          assert.equal(cell.highlighted, highlighted, `${name} entry ${k} (${symbolic}) ${highlighted ? 'changed' : 'did not change'} from 0° to 90°`);
        });
        assert.deepEqual([3, 7, 11, 12, 13, 14, 15].map((i) => cells[i].tex), ['0', '0', '0', '0', '0', '0', '1'], `${name}: the last row and column are 0 0 0 1`);
      }
      // Nothing changes: the highlight stays on the entries of the last change.
      await typeInto(page, 'angle', Math.PI / 2);
      assert.equal(matrixCells(await formulaMatching(page, /^\\small M = /)).filter((c) => c.highlighted).length, 4, 'the same value keeps the highlight');
      // The highlight is typeset as mathcolor, which the stylesheet underlines (not colour only).
      const border = await page.locator('.formula [mathcolor="orange"]').first().evaluate((e) => getComputedStyle(e).borderBottomStyle);
      assert.equal(border, 'solid', 'a highlighted entry is underlined');
      await assertNoProblems(page, problems, 'the matrices');
    } finally {
      await context.close();
    }
  });

  test('with (x, y, z, w) and degrees, q reads in the order it names', async () => {
    const { context, page, problems } = await openPage(suite.browser, `${url}?axis=0,0,1&angle=1.5707963267948966&play=0&order=xyzw&unit=deg`, { reducedMotion: 'reduce' });
    try {
      // q = (cos 45°, 0, 0, sin 45°) in the lecture's order: (0, 0, 0.707, 0.707) as x, y, z, w.
      const q = await formulaMatching(page, /^q = \\left\(\\cos/);
      assert.match(q, /= \(0\.000,\\ 0\.000,\\ 0\.707,\\ 0\.707\)_\{xyzw\}$/, q);
      assert.match(await formulaMatching(page, /^\\mathbf\{v\} = /), /\\theta = 90\.00\^\\circ/);
      assert.match(await readout(page, '−q = q(θ ± 2π)'), /^\(0\.0000, 0\.0000, -0\.7071, -0\.7071\) as \(x, y, z, w\), the same rotation$/);
      await assertNoProblems(page, problems, 'xyzw and degrees');
    } finally {
      await context.close();
    }
  });
});
