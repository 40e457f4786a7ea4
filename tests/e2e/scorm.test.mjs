// The SCORM 2004 package of `make scorm` (scripts/scorm.sh, on dist/ of `make build`), run in
// headless Chromium under scorm-again's SCORM 2004 API (the LMS side, from npm): the manifest
// names a SCORM 2004 SCO; after a correct attempt the score and the success status are set, and
// the seed is kept in cmi.suspend_data. One browser, one page.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { launchBrowser, repoDir, webDir } from './server.mjs';
import { startStaticServer } from './static-server.mjs';
import { initSync, createExercise } from '../../web/pkg/quaternion_playground.js';

initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

let browser;
let lms;
let dir;

before(async () => {
  assert.ok(fs.existsSync(path.join(repoDir, 'dist', 'scorm.html')), 'dist/scorm.html is missing: run `make build` first');
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'qp-scorm-'));
  const zip = path.join(dir, 'package.zip');
  execFileSync('bash', [path.join(repoDir, 'scripts', 'scorm.sh'), 'axis-angle,product', '5', zip], { cwd: repoDir, stdio: 'pipe' });
  execFileSync('unzip', ['-q', zip, '-d', path.join(dir, 'course')]);
  const pages = {
    // The LMS: scorm-again's API in the window that frames the SCO (same origin, as SCORM asks).
    '/scorm-again.js': { type: 'text/javascript', body: fs.readFileSync(path.join(webDir, 'node_modules', 'scorm-again', 'dist', 'scorm2004.min.js')) },
    '/lms.js': { type: 'text/javascript', body: "window.API_1484_11 = new Scorm2004API({ autocommit: false, logLevel: 5 }); document.getElementById('sco').src = new URLSearchParams(location.search).get('launch');" },
    '/lms.html': { body: '<!doctype html><title>LMS</title><script src="/scorm-again.js"></script><iframe id="sco" title="SCO" width="1000" height="900"></iframe><script src="/lms.js"></script>' },
  };
  lms = await startStaticServer(dir, { prefix: '/', extra: pages });
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await lms?.close();
  if (dir) fs.rmSync(dir, { recursive: true, force: true });
});

test('the SCORM 2004 package reports the score and success after a correct attempt and keeps the seed', async () => {
  const manifest = fs.readFileSync(path.join(dir, 'course', 'imsmanifest.xml'), 'utf8');
  assert.match(manifest, /<schemaversion>2004 4th Edition<\/schemaversion>/);
  const launch = manifest.match(/adlcp:scormType="sco" href="([^"]+)"/)[1].replace(/&amp;/g, '&');
  assert.equal(launch, 'scorm.html?set=axis-angle,product&seed=5');
  assert.ok(fs.existsSync(path.join(dir, 'course', 'scorm.html')) && fs.existsSync(path.join(dir, 'course', 'quat-playground.js')));
  const context = await browser.newContext({ viewport: { width: 1100, height: 950 } });
  try {
    const page = await context.newPage();
    const problems = [];
    page.on('pageerror', (err) => problems.push(err.message));
    await page.goto(`${lms.origin}/lms.html?launch=${encodeURIComponent(`/course/${launch}`)}`);
    const sco = page.frameLocator('#sco');
    const statement = sco.locator('[data-readout="statement"]');
    await statement.filter({ hasText: /\S/ }).waitFor({ timeout: 20_000 });
    const e = createExercise('axis-angle', 5);
    assert.equal(await statement.textContent(), e.statement);
    const api = (expr) => page.evaluate((x) => window.API_1484_11.GetValue(x), expr);
    assert.equal(await page.evaluate(() => window.API_1484_11.isInitialized()), true, 'the SCO called Initialize');
    // The answer from the given numbers: (cos(θ/2), sin(θ/2) n/|n|).
    const [ax, ay, az] = e.given.axis;
    const n = Math.hypot(ax, ay, az);
    const h = e.given.angle / 2;
    const q = [Math.cos(h), (Math.sin(h) * ax) / n, (Math.sin(h) * ay) / n, (Math.sin(h) * az) / n];
    await sco.locator('[data-field="exercise-answer"]').fill(`(${q.join(', ')})`);
    await sco.locator('[data-action="check"]').click();
    await page.waitForFunction(() => window.API_1484_11.GetValue('cmi.score.scaled') !== '');
    // One of the two types right: scaled 0.5, below the 0.8 to pass.
    assert.equal(await api('cmi.score.scaled'), '0.5');
    assert.equal(await api('cmi.success_status'), 'failed');
    assert.equal(await api('cmi.completion_status'), 'incomplete');
    assert.deepEqual(JSON.parse(await api('cmi.suspend_data')), { seed: 5, best: { 'axis-angle': 1 } });
    assert.deepEqual(problems, []);
  } finally {
    await context.close();
  }
});
