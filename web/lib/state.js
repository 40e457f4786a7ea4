// A scene's full state as text: the link format of the playground (README, "Links").
//
// A link is a list of `name=value` parameters, the same in the three places that carry one:
//   index.html#slerp?v=1&t=0.3&...           the full page (after the scene's id in the hash)
//   embed.html?scene=slerp&v=1&t=0.3&...     one scene in an iframe
//   <quat-playground scene="slerp" t="0.3">  the custom element's attributes
// `v` is the format's version (1). Numbers are JavaScript's shortest exact form, so a value
// comes back bit for bit; angles are always radians, whatever unit the readouts use; a vector
// or quaternion is its components joined by commas (quaternions w,x,y,z).
//
// Everything read is checked against the scene's parameter list: a bad value gives a message
// (plain text, shown in the widget) and that parameter's default, never an exception. Only the
// names in the list are ever looked up, so `__proto__` or `constructor` cannot reach an object.

import { errorText } from './dom.js';

/** The version this code writes; links without `v` are read as version 1. */
export const LINK_VERSION = 1;
/** Longest value read, in characters (a quaternion with 17 digits per component needs ~90). */
export const MAX_VALUE_LENGTH = 200;
/** Most parameters read from one link. */
export const MAX_PARAMETERS = 64;

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** A short, printable quotation of untrusted text for a message (shown as text, never HTML). */
export function quote(text) {
  const clean = String(text).replace(/[\u0000-\u001f\u007f-\u009f]/g, '?');
  return `"${clean.length > 24 ? `${clean.slice(0, 24)}…` : clean}"`;
}

/** A number in JavaScript's shortest exact form; -0 as "-0" (String(-0) is "0"), so it comes back too. */
const writeNumber = (v) => (Object.is(v, -0) ? '-0' : String(v));

function parseNumber(text, name) {
  const t = text.trim();
  if (t === '') return { error: `${name}: the value is missing` };
  if (!NUMBER.test(t)) return { error: `${name}: ${quote(t)} is not a number` };
  const n = Number(t);
  if (!Number.isFinite(n)) return { error: `${name}: ${quote(t)} is too large` };
  return { value: n };
}

/**
 * A number parameter. `min`/`max` bound it; `integer` asks for a whole number.
 * Example: `number(0.3, { min: 0, max: 1 })`.
 * @param {any} fallback
 * @param {{ min?: number, max?: number, integer?: boolean, label?: string }} [options]
 */
export function number(fallback, { min = -Infinity, max = Infinity, integer = false, label } = {}) {
  return {
    kind: 'number',
    fallback,
    label,
    min,
    max,
    integer,
    read(text, name) {
      const { value, error } = parseNumber(text, name);
      if (error) return { error };
      if (integer && !Number.isInteger(value)) return { error: `${name}: ${quote(text)} is not a whole number` };
      if (value < min || value > max) return { error: `${name}: ${value} is outside ${min} to ${max}` };
      return { value };
    },
    write: writeNumber,
    equal: (a, b) => Object.is(a, b) || a === b,
  };
}

/**
 * `n` numbers joined by commas: a vector, an axis and angle, a quaternion (w,x,y,z).
 * `nonzero` refuses all zeros (a zero axis or quaternion has no direction), `nonzeroFirst: 3`
 * only the first three (an axis followed by an angle). A `fallback` of null means "the
 * scene's own default" (a camera), and is left out of links.
 * Example: `numbers(4, [1, 0, 0, 0], { nonzero: true })`.
 * @param {number} n
 * @param {any} fallback
 * @param {{ min?: number, max?: number, nonzero?: boolean, nonzeroFirst?: number, label?: string }} [options]
 */
export function numbers(n, fallback, { min = -1e6, max = 1e6, nonzero = false, nonzeroFirst, label } = {}) {
  return {
    kind: 'numbers',
    n,
    fallback,
    label,
    min,
    max,
    nonzero: nonzero || !!nonzeroFirst,
    read(text, name) {
      const parts = text.split(',');
      if (parts.length !== n) return { error: `${name}: expected ${n} numbers separated by commas, got ${parts.length}` };
      const value = [];
      for (const [i, part] of parts.entries()) {
        const r = parseNumber(part, `${name} (number ${i + 1})`);
        if (r.error) return r;
        if (r.value < min || r.value > max) return { error: `${name} (number ${i + 1}): ${r.value} is outside ${min} to ${max}` };
        value.push(r.value);
      }
      const checked = nonzeroFirst ? value.slice(0, nonzeroFirst) : value;
      if ((nonzero || nonzeroFirst) && checked.every((v) => v === 0)) {
        return { error: `${name}: ${nonzeroFirst ? 'the axis' : 'the value'} is zero, which has no direction` };
      }
      return { value };
    },
    write: (v) => Array.from(v, writeNumber).join(','),
    equal: (a, b) => a === b || (!!a && !!b && a.length === b.length && a.every((x, i) => Object.is(x, b[i]) || x === b[i])),
  };
}

/**
 * One of a few words. Example: `choice(['wxyz', 'xyzw'], 'wxyz')`.
 * @param {string[]} values
 * @param {any} fallback
 * @param {{ label?: string }} [options]
 */
export function choice(values, fallback, { label } = {}) {
  return {
    kind: 'choice',
    fallback,
    label,
    values,
    read(text, name) {
      const t = text.trim();
      if (!values.includes(t)) return { error: `${name}: ${quote(t)} is not one of ${values.slice(0, 8).join(', ')}${values.length > 8 ? ', …' : ''}` };
      return { value: t };
    },
    write: (v) => v,
    equal: (a, b) => a === b,
  };
}

/**
 * Free text (a typed expression), at most `maxLength` characters, one line unless `multiline`;
 * control characters other than line breaks and tabs are refused. Shown only as text, never as
 * HTML. Example: `text('p * q\\n2i', { maxLength: 2000, multiline: true })`.
 * @param {any} fallback
 * @param {{ maxLength?: number, multiline?: boolean, label?: string, example?: string }} [options]
 */
export function text(fallback, { maxLength = MAX_VALUE_LENGTH, multiline = false, label, example } = {}) {
  return {
    kind: 'text',
    fallback,
    label,
    // A valid value other than the default, for the link tests (a text the core checks).
    example,
    maxLength,
    multiline,
    read(value, name) {
      if (/[\u0000-\u0008\u000b\u000c\u000e-\u001f\u007f]/.test(value)) return { error: `${name}: the text has control characters` };
      if (!multiline && /[\r\n]/.test(value)) return { error: `${name}: the text must be one line` };
      return { value };
    },
    write: (v) => v,
    equal: (a, b) => a === b,
  };
}

/**
 * On or off: `1`/`0` (also `true`/`false`).
 * @param {any} fallback
 * @param {{ label?: string }} [options]
 */
export function flag(fallback, { label } = {}) {
  return {
    kind: 'flag',
    fallback,
    label,
    read(text, name) {
      const t = text.trim().toLowerCase();
      if (t === '1' || t === 'true') return { value: true };
      if (t === '0' || t === 'false') return { value: false };
      return { error: `${name}: ${quote(text)} is not 1 or 0` };
    },
    write: (v) => (v ? '1' : '0'),
    equal: (a, b) => a === b,
  };
}

/**
 * For a scene's `setState`: `attempt(what, fn, fallback)` runs `fn`; if the core refuses (throws),
 * it adds "what: reason; the default is used" to `messages` and runs `fallback`.
 * Returns `{ messages, attempt }`.
 */
export function refusals() {
  const messages = [];
  const attempt = (what, fn, fallback) => {
    try {
      fn();
    } catch (err) {
      messages.push(`${what}: ${errorText(err)}; the default is used`);
      fallback?.();
    }
  };
  return { messages, attempt };
}

/** The settings every scene carries in its link (they change how its numbers are shown). */
export const SETTING_PARAMS = Object.freeze({
  order: choice(['wxyz', 'xyzw'], 'wxyz', { label: 'component order' }),
  unit: choice(['rad', 'deg'], 'rad', { label: 'angle unit' }),
  digits: number(4, { min: 0, max: 10, integer: true, label: 'decimals' }),
  lecture: flag(false, { label: 'lecture-hall mode' }),
  theme: choice(['system', 'light', 'dark'], 'system', { label: 'colour theme' }),
});

/** Link names of the settings and the names in settings.js. */
export const SETTING_NAMES = Object.freeze({ order: 'order', unit: 'angleUnit', digits: 'digits', lecture: 'lecture', theme: 'theme' });

/** Parameters that say where a state goes rather than what it is. */
const ROUTING = new Set(['v', 'scene', 'origins']);

/** A scene's parameters: its own (`scene.params`) and the settings. */
export function paramsOf(scene) {
  return { ...(scene.params ?? {}), ...SETTING_PARAMS };
}

/** The defaults of a scene's parameters, as a fresh state object. */
export function defaultState(scene) {
  const state = Object.create(null);
  for (const [name, spec] of Object.entries(paramsOf(scene))) state[name] = structuredClone(spec.fallback);
  return state;
}

/**
 * Reads a state for `scene` from `pairs` (`[name, value]` pairs: URLSearchParams entries, or
 * an element's attributes). Returns `{ state, messages, given }`: the full state (the values of
 * `base`, by default the defaults, for what is missing or bad), a list of plain-text messages,
 * and the names that were given.
 */
export function readState(scene, pairs, base = undefined) {
  const params = paramsOf(scene);
  const state = defaultState(scene);
  if (base) for (const name of Object.keys(params)) if (base[name] !== undefined) state[name] = structuredClone(base[name]);
  const messages = [];
  const given = new Set();
  const seen = new Map();
  let count = 0;
  for (const [rawName, rawValue] of pairs) {
    count += 1;
    if (count > MAX_PARAMETERS) {
      messages.push(`the link has more than ${MAX_PARAMETERS} parameters; the rest were ignored`);
      break;
    }
    const name = String(rawName);
    const value = String(rawValue);
    if (ROUTING.has(name)) continue;
    if (!Object.hasOwn(params, name)) {
      messages.push(`unknown parameter ${quote(name)} ignored`);
      continue;
    }
    seen.set(name, value); // the last one wins
  }
  for (const [name, value] of seen) {
    const spec = params[name];
    const limit = spec.maxLength ?? MAX_VALUE_LENGTH;
    if (value.length > limit) {
      messages.push(`${name}: the value is too long (${value.length} characters, at most ${limit}); ${base ? 'the value before stays' : 'the default is used'}`);
      continue;
    }
    const { value: parsed, error } = spec.read(value, name);
    if (error) {
      messages.push(`${error}; ${base ? 'the value before stays' : 'the default is used'}`);
      continue;
    }
    state[name] = parsed;
    given.add(name);
  }
  return { state, messages, given };
}

/** Reads the link version from `pairs`: a message if it is not one this code knows. */
export function versionMessage(pairs) {
  for (const [name, value] of pairs) {
    if (name !== 'v') continue;
    const v = String(value).trim();
    if (!/^\d{1,4}$/.test(v)) return `v: ${quote(v)} is not a link version; read as version ${LINK_VERSION}`;
    if (Number(v) > LINK_VERSION) return `this link was made by a newer version (${Number(v)}) of the playground; what this version knows is shown`;
    if (Number(v) < 1) return `v: ${v} is not a link version; read as version ${LINK_VERSION}`;
  }
  return null;
}

/** The state as link parameters, `v` first, then every parameter in the scene's order. */
export function writeState(scene, state) {
  const parts = [`v=${LINK_VERSION}`];
  for (const [name, spec] of Object.entries(paramsOf(scene))) {
    if (state[name] !== undefined && state[name] !== null) parts.push(`${name}=${encodeValue(spec.write(state[name]))}`);
  }
  return parts.join('&');
}

/** A value for a link: %-escaped as URLSearchParams reads it, with the commas left readable. */
const encodeValue = (text) => encodeURIComponent(text).replace(/%2C/gi, ',');

/** Whether two states of `scene` are the same, parameter by parameter. */
export function sameState(scene, a, b) {
  return Object.entries(paramsOf(scene)).every(([name, spec]) => spec.equal(a[name] ?? null, b[name] ?? null));
}

/** The settings part of a state, as settings.js names them. */
export function settingsOf(state) {
  return { order: state.order, angleUnit: state.unit, digits: state.digits, lecture: state.lecture, theme: state.theme };
}

/** The settings in a state's link names. */
export function settingsState(s) {
  return { order: s.order, unit: s.angleUnit, digits: s.digits, lecture: s.lecture, theme: s.theme };
}

/** A scene's parameters as plain data (for the README's table and the tests). */
export function describeParams(scene) {
  return Object.entries(paramsOf(scene)).map(([name, spec]) => ({
    name,
    kind: spec.kind,
    fallback: spec.fallback,
    ...(spec.n !== undefined ? { n: spec.n } : {}),
    ...(spec.min !== undefined ? { min: spec.min, max: spec.max } : {}),
    ...(spec.values ? { values: [...spec.values] } : {}),
    ...(spec.integer ? { integer: true } : {}),
    ...(spec.nonzero ? { nonzero: true } : {}),
    ...(spec.kind === 'text' ? { maxLength: spec.maxLength, multiline: spec.multiline } : {}),
    ...(spec.example !== undefined ? { example: spec.example } : {}),
  }));
}
