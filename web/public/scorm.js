// The SCO of `make scorm` (scripts/scorm.sh): the exercise scene of a fixed set as a
// <quat-playground> element, reporting to the LMS through the SCORM 2004 API (API_1484_11 in a
// parent or opener window). Each graded attempt (the element's `quat-playground:attempt` event)
// keeps the best score per type; cmi.score.scaled is their mean over the set, cmi.success_status
// "passed" at cmi.scaled_passing_score (0.8 when the LMS gives none), cmi.completion_status
// "completed" once every type was answered right. The seed and the best scores are kept in
// cmi.suspend_data, so a learner who comes back gets the same problems. The set and the seed
// come from this page's address (scorm.html?set=product,slerp&seed=42, written by make scorm);
// `student=1` gives each learner their own problems (cmi.learner_id hashed with the seed).
import './quat-playground.js';

const params = new URLSearchParams(location.search);
const status = /** @type {HTMLElement} */ (document.getElementById('scorm-status'));

/** The SCORM 2004 API of the LMS: in this window, a parent (up to 10 levels) or the opener's. */
function findApi(/** @type {any} */ start) {
  let win = start;
  for (let depth = 0; win && depth < 10; depth++) {
    if (win.API_1484_11) return win.API_1484_11;
    if (win.parent === win) break;
    win = win.parent;
  }
  return null;
}
const api = findApi(window) ?? (window.opener ? findApi(window.opener) : null);
const ok = api ? api.Initialize('') === 'true' : false;
status.textContent = api ? (ok ? '' : `The LMS refused to start: ${api.GetLastError()}`) : 'No LMS found (SCORM 2004 API_1484_11): the scores are not recorded.';

/** @type {{ seed?: number, best?: Record<string, number> }} */
let saved = {};
try {
  saved = (ok && JSON.parse(api.GetValue('cmi.suspend_data') || '{}')) || {};
} catch {
  saved = {};
}
const set = (params.get('set') ?? 'product,axis-angle,slerp').split(',').map((s) => s.trim()).filter(Boolean);
const seed = Number.isSafeInteger(saved.seed) ? Number(saved.seed) : Number(params.get('seed') ?? 1);
const best = new Map(Object.entries(saved.best ?? {}));
const passing = Number(ok && api.GetValue('cmi.scaled_passing_score')) || 0.8;

const element = document.createElement('quat-playground');
element.setAttribute('scene', 'exercise');
element.setAttribute('set', set.join(','));
element.setAttribute('seed', String(seed));
if (ok && params.get('student') === '1') element.setAttribute('student', api.GetValue('cmi.learner_id').slice(0, 100));
/** @type {HTMLElement} */ (document.getElementById('sco')).append(element);

element.addEventListener('quat-playground:attempt', (event) => {
  const attempt = /** @type {CustomEvent} */ (event).detail;
  if (!set.includes(attempt.type)) return;
  best.set(attempt.type, Math.max(best.get(attempt.type) ?? 0, attempt.score));
  if (!ok) return;
  const scaled = set.reduce((sum, type) => sum + (best.get(type) ?? 0), 0) / set.length;
  api.SetValue('cmi.score.min', '0');
  api.SetValue('cmi.score.max', '100');
  api.SetValue('cmi.score.raw', String(Math.round(scaled * 1000) / 10));
  api.SetValue('cmi.score.scaled', String(Math.round(scaled * 10000) / 10000));
  api.SetValue('cmi.success_status', scaled >= passing ? 'passed' : 'failed');
  api.SetValue('cmi.completion_status', set.every((type) => best.get(type) === 1) ? 'completed' : 'incomplete');
  api.SetValue('cmi.suspend_data', JSON.stringify({ seed, best: Object.fromEntries(best) }));
  api.Commit('');
});

let ended = false;
addEventListener('pagehide', () => {
  if (!ok || ended) return;
  ended = true;
  api.SetValue('cmi.exit', 'suspend');
  api.Terminate('');
});
