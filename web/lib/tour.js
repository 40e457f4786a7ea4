// Tours (README, "Tours"): a lecture as an ordered list of steps on the live scenes. A tour is a
// JSON file in web/tours/ (shipped: bundled, so it works offline) or tours/NAME.json next to the
// page (a course author's own, fetched). This module reads and checks one; it has no DOM, so
// the tests run it in node. lib/tour-player.js plays a checked tour.
//
//   const { tour, errors } = validateTour(json, catalogOf(SCENES));
//   // errors: ['step 3, field "state.t": 1.5 is outside 0 to 1', ...]; tour is null then
//
// A step's state is checked with the scene's own link readers (the scene kit's `params`
// declarations, the same code that reads a link), so a tour accepts exactly what a link does;
// the parameter names are the scene's, which the kit checks against the core's
// `XScene.defaults()` when it mounts (and tests/js/tour.test.mjs for every scene).
import { SETTING_PARAMS, MAX_VALUE_LENGTH, quote } from './state.js';

/** What a tour file says it is (`format`) and the version of the format this code reads. */
export const TOUR_FORMAT = 'quat-playground-tour';
export const TOUR_VERSION = 1;
/** A tour's name, in its address (`#tour/NAME/STEP`) and its file name (`NAME.json`). */
export const TOUR_NAME = /^[a-z0-9][a-z0-9-]{0,39}$/;
/** Limits, so that a broken or hostile file cannot flood the slide. */
export const LIMITS = Object.freeze({ steps: 200, title: 120, caption: 600, notes: 4000, question: 300, choice: 160, choices: [2, 6], errors: 20 });
/** What a prediction can hide until Reveal: the picture, the formula, the readouts. */
export const HIDE_PARTS = Object.freeze(['picture', 'formula', 'readouts']);
/** What a step can lock besides the controls of the scene's parameters: Play, Reset, the
 *  presets, and the picture (dragging it and its arrow keys). */
export const LOCK_EXTRAS = Object.freeze(['play', 'reset', 'presets', 'picture']);

const TOP_FIELDS = ['format', 'version', 'title', 'description', 'steps'];
const STEP_FIELDS = ['scene', 'title', 'section', 'state', 'caption', 'notes', 'highlight', 'lock', 'prediction'];
const PREDICTION_FIELDS = ['question', 'choices', 'answer', 'explain', 'hide'];

/**
 * What validation needs of each scene, by id: `{ title, readers, names, readouts, hasPlay }`.
 * `scenes` are the scene modules (scenes/index.js); `names(scene)`, if given, gives the
 * parameter names from the core (`XScene.defaults()`), otherwise the declaration's are used.
 * @param {any[]} scenes
 * @param {{ names?: (scene: any) => string[] }} [options]
 */
export function catalogOf(scenes, { names } = {}) {
  const catalog = new Map();
  for (const scene of scenes) {
    const list = names ? names(scene) : scene.paramNames;
    catalog.set(scene.id, {
      id: scene.id,
      title: scene.title,
      readers: scene.readers ?? {},
      names: new Set(list),
      readouts: new Set(scene.readoutLabels ?? []),
      hasPlay: list.includes('play'),
    });
  }
  return catalog;
}

const isObject = (v) => typeof v === 'object' && v !== null && !Array.isArray(v);
const kindOf = (v) => (v === null ? 'null' : Array.isArray(v) ? 'a list' : typeof v === 'object' ? 'an object' : `a ${typeof v}`);

/**
 * A step's value for parameter `name` as link text: a number, a list of numbers (joined by
 * commas), true/false (1/0) or the link text itself. Returns `{ text }` or `{ error }`.
 */
export function valueText(value, name) {
  if (typeof value === 'string') return { text: value };
  if (typeof value === 'boolean') return { text: value ? '1' : '0' };
  if (typeof value === 'number') return Number.isFinite(value) ? { text: Object.is(value, -0) ? '-0' : String(value) } : { error: `${value} is not a finite number` };
  if (Array.isArray(value)) {
    if (!value.every((v) => typeof v === 'number' && Number.isFinite(v))) return { error: 'a list must hold finite numbers only' };
    return { text: value.map((v) => (Object.is(v, -0) ? '-0' : String(v))).join(',') };
  }
  return { error: `${kindOf(value)} is not a value (write a number, a list of numbers, true/false or the link's text)` };
}

/**
 * Checks a parsed tour file against the scenes. Returns `{ tour, errors }`: the tour (steps
 * with their state as link pairs, `pairs`) when there is no error, else `tour: null` and the
 * messages, each naming the step (from 1) and the field. At most LIMITS.errors messages.
 * @param {any} data
 * @param {Map<string, any>} catalog
 */
export function validateTour(data, catalog) {
  const errors = [];
  const fail = (where, field, message) => errors.push(`${where}${field ? `, field "${field}"` : ''}: ${message}`);
  const text = (where, field, value, { required = false, max }) => {
    if (value === undefined) {
      if (required) fail(where, field, 'is missing');
      return;
    }
    if (typeof value !== 'string') return fail(where, field, `must be text, not ${kindOf(value)}`);
    if (required && !value.trim()) return fail(where, field, 'is empty');
    if (value.length > max) fail(where, field, `is too long (${value.length} characters, at most ${max})`);
  };
  if (!isObject(data)) return { tour: null, errors: [`the tour file: must be a JSON object, not ${kindOf(data)}`] };
  const file = 'the tour file';
  for (const key of Object.keys(data)) if (!TOP_FIELDS.includes(key)) fail(file, key, `is not a field of a tour (known: ${TOP_FIELDS.join(', ')})`);
  if (data.format !== TOUR_FORMAT) fail(file, 'format', `must be "${TOUR_FORMAT}"${data.format === undefined ? ' (it is missing)' : `, not ${quote(String(data.format))}`}`);
  if (data.version !== TOUR_VERSION) fail(file, 'version', `must be ${TOUR_VERSION}${typeof data.version === 'number' && data.version > TOUR_VERSION ? ' (this tour was written for a newer playground)' : ''}`);
  text(file, 'title', data.title, { required: true, max: LIMITS.title });
  text(file, 'description', data.description, { max: LIMITS.notes });
  if (!Array.isArray(data.steps)) {
    fail(file, 'steps', data.steps === undefined ? 'is missing' : `must be a list of steps, not ${kindOf(data.steps)}`);
    return { tour: null, errors: errors.slice(0, LIMITS.errors) };
  }
  if (data.steps.length === 0) fail(file, 'steps', 'is empty: a tour needs at least one step');
  if (data.steps.length > LIMITS.steps) fail(file, 'steps', `has ${data.steps.length} steps, at most ${LIMITS.steps}`);
  const steps = [];
  data.steps.slice(0, LIMITS.steps).forEach((step, i) => {
    const where = `step ${i + 1}`;
    if (!isObject(step)) return fail(where, '', `must be an object, not ${kindOf(step)}`);
    for (const key of Object.keys(step)) if (!STEP_FIELDS.includes(key)) fail(where, key, `is not a field of a step (known: ${STEP_FIELDS.join(', ')})`);
    text(where, 'caption', step.caption, { required: true, max: LIMITS.caption });
    text(where, 'notes', step.notes, { max: LIMITS.notes });
    text(where, 'title', step.title, { max: LIMITS.title });
    text(where, 'section', step.section, { max: LIMITS.title });
    const scene = typeof step.scene === 'string' ? catalog.get(step.scene) : undefined;
    if (step.scene === undefined) fail(where, 'scene', 'is missing');
    else if (typeof step.scene !== 'string') fail(where, 'scene', `must be a scene id, not ${kindOf(step.scene)}`);
    else if (!scene) fail(where, 'scene', `there is no scene ${quote(step.scene)} (the scenes: ${[...catalog.keys()].join(', ')})`);
    const pairs = [];
    if (step.state !== undefined && !isObject(step.state)) fail(where, 'state', `must be an object of link parameters, not ${kindOf(step.state)}`);
    else if (scene && step.state) {
      for (const [name, value] of Object.entries(step.state)) {
        const field = `state.${name}`;
        if (Object.hasOwn(SETTING_PARAMS, name)) {
          fail(where, field, 'is a display setting, not part of a scene’s state (a tour leaves the settings to the presenter)');
          continue;
        }
        if (!scene.names.has(name) || !Object.hasOwn(scene.readers, name)) {
          fail(where, field, `the scene ${scene.id} has no parameter ${quote(name)} (its parameters: ${[...scene.names].join(', ')})`);
          continue;
        }
        const { text: t, error } = valueText(value, name);
        if (error) {
          fail(where, field, error);
          continue;
        }
        const reader = scene.readers[name];
        const limit = reader.maxLength ?? MAX_VALUE_LENGTH;
        if (t.length > limit) {
          fail(where, field, `the value is too long (${t.length} characters, at most ${limit})`);
          continue;
        }
        const read = reader.read(t, name);
        if (read.error) fail(where, field, read.error.replace(new RegExp(`^${name.replace(/[-]/g, '\\-')}( \\(number \\d+\\))?: `), (m, part) => (part ? `${part.trim().slice(1, -1)}: ` : '')));
        else pairs.push([name, t]);
      }
    }
    const list = (field, value, check) => {
      if (value === undefined) return [];
      if (!Array.isArray(value)) {
        fail(where, field, `must be a list, not ${kindOf(value)}`);
        return [];
      }
      const seen = new Set();
      value.forEach((item, j) => {
        const f = `${field}[${j + 1}]`;
        if (typeof item !== 'string') return fail(where, f, `must be text, not ${kindOf(item)}`);
        if (seen.has(item)) return fail(where, f, `${quote(item)} is listed twice`);
        seen.add(item);
        check(item, f);
      });
      return value;
    };
    const lock = list('lock', step.lock, (name, f) => {
      if (!scene) return;
      const lockable = [...[...scene.names].filter((n) => n !== 'play'), ...LOCK_EXTRAS.filter((x) => x !== 'play' || scene.hasPlay)];
      if (!lockable.includes(name)) fail(where, f, `the scene ${scene.id} has no control ${quote(name)} to lock (it has: ${lockable.join(', ')})`);
    });
    const highlight = list('highlight', step.highlight, (item, f) => {
      const m = /^formula(?::(\d{1,2}))?$/.exec(item);
      if (m) {
        if (m[1] !== undefined && Number(m[1]) < 1) fail(where, f, 'formula lines count from 1');
        return;
      }
      if (!item.startsWith('readout:')) return fail(where, f, `${quote(item)} is not "formula", "formula:N" or "readout:LABEL"`);
      const label = item.slice('readout:'.length);
      if (scene && !scene.readouts.has(label)) fail(where, f, `the scene ${scene.id} has no readout ${quote(label)} (it has: ${[...scene.readouts].join(' | ')})`);
    });
    let prediction = null;
    if (step.prediction !== undefined) {
      const p = step.prediction;
      if (!isObject(p)) fail(where, 'prediction', `must be an object, not ${kindOf(p)}`);
      else {
        for (const key of Object.keys(p)) if (!PREDICTION_FIELDS.includes(key)) fail(where, `prediction.${key}`, `is not a field of a prediction (known: ${PREDICTION_FIELDS.join(', ')})`);
        text(where, 'prediction.question', p.question, { required: true, max: LIMITS.question });
        text(where, 'prediction.explain', p.explain, { max: LIMITS.caption });
        const [least, most] = LIMITS.choices;
        if (!Array.isArray(p.choices)) fail(where, 'prediction.choices', p.choices === undefined ? 'is missing' : `must be a list, not ${kindOf(p.choices)}`);
        else {
          if (p.choices.length < least || p.choices.length > most) fail(where, 'prediction.choices', `has ${p.choices.length} choices; a prediction has ${least} to ${most}`);
          p.choices.forEach((c, j) => text(where, `prediction.choices[${j + 1}]`, c, { required: true, max: LIMITS.choice }));
        }
        const n = Array.isArray(p.choices) ? p.choices.length : 0;
        if (p.answer === undefined) fail(where, 'prediction.answer', 'is missing (the number of the right choice, from 1)');
        else if (!Number.isInteger(p.answer) || p.answer < 1 || (n && p.answer > n)) fail(where, 'prediction.answer', `${JSON.stringify(p.answer)} is not the number of a choice (1 to ${n || '?'})`);
        const hide = list('prediction.hide', p.hide, (part, f) => {
          if (!HIDE_PARTS.includes(part)) fail(where, f, `${quote(part)} is not one of ${HIDE_PARTS.join(', ')}`);
        });
        prediction = { question: p.question, choices: p.choices, answer: p.answer, explain: p.explain ?? '', hide: p.hide === undefined ? [...HIDE_PARTS] : hide };
      }
    }
    steps.push({
      number: i + 1,
      scene: step.scene,
      title: step.title ?? '',
      section: step.section ?? '',
      caption: step.caption,
      notes: step.notes ?? '',
      pairs,
      lock,
      highlight,
      prediction,
    });
  });
  if (errors.length) {
    const shown = errors.slice(0, LIMITS.errors);
    if (errors.length > LIMITS.errors) shown.push(`… and ${errors.length - LIMITS.errors} more`);
    return { tour: null, errors: shown };
  }
  return { tour: { title: data.title, description: data.description ?? '', steps }, errors: [] };
}

/** Parses a tour file's text: `{ data }`, or `{ error }` with where JSON.parse stopped. */
export function parseTourText(text) {
  try {
    return { data: JSON.parse(text) };
  } catch (err) {
    return { error: `the tour file is not valid JSON: ${err instanceof Error ? err.message : String(err)}` };
  }
}

/**
 * Loads tour `name`: a shipped one (`shipped`: file name to loader, web/tours/index.js), else
 * `tours/NAME.json` next to the page (a course author's own file, fetched). Resolves to
 * `{ data }` or `{ error }` (never rejects).
 * @param {string} name
 * @param {Record<string, () => Promise<any>>} [shipped]
 */
export async function loadTourData(name, shipped = {}) {
  if (!TOUR_NAME.test(name)) return { error: `${quote(name)} is not a tour name (lower-case letters, digits and -, at most 40)` };
  const names = Object.keys(shipped).map((file) => file.replace(/^.*\/(.*)\.json$/, '$1'));
  const load = shipped[`./${name}.json`];
  if (load) {
    try {
      return { data: structuredClone(await load()) };
    } catch (err) {
      return { error: `the tour ${quote(name)} could not be loaded: ${err instanceof Error ? err.message : String(err)}` };
    }
  }
  let response;
  try {
    response = await fetch(new URL(`tours/${name}.json`, location.href), { cache: 'no-cache' });
  } catch (err) {
    return { error: `the tour file tours/${name}.json could not be fetched: ${err instanceof Error ? err.message : String(err)}` };
  }
  const known = `(the shipped tours: ${names.join(', ') || 'none'})`;
  if (!response.ok) return { error: `there is no tour ${quote(name)}: tours/${name}.json answered ${response.status}${response.status === 404 ? ' Not Found' : ''} ${known}` };
  // A host that answers every address with its index page.
  if (/text\/html/i.test(response.headers.get('content-type') ?? '')) return { error: `there is no tour ${quote(name)}: the server sent an HTML page for tours/${name}.json, so the file is probably missing ${known}` };
  return parseTourText(await response.text());
}
