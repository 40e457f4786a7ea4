// The postMessage API of an embedded scene (embed.js): which origins may drive it, and what
// their messages do. Everything in a message is checked; anything else is ignored.
import { quote } from './state.js';

const ORIGIN = /^https?:\/\/[a-z0-9.-]+(:\d{1,5})?$/i;
/** Most origins in an allow-list. */
export const MAX_ORIGINS = 8;

/**
 * The allow-list from `origins=https://a.example,http://localhost:8000` (null: none).
 * Only http(s) origins without a path count; "*" and "null" are refused (they would let any
 * page, or any sandboxed frame, drive the scene). Returns `{ origins, messages }`.
 */
export function parseOrigins(text) {
  const origins = [];
  const messages = [];
  if (text === null || text === undefined || text === '') return { origins, messages };
  if (text.length > 1000) return { origins, messages: ['origins: the list is too long; no page may control this scene'] };
  for (const part of text.split(',').slice(0, MAX_ORIGINS)) {
    const o = part.trim();
    if (ORIGIN.test(o)) origins.push(new URL(o).origin);
    else messages.push(`origins: ${quote(o)} is not an origin like https://example.org; ignored`);
  }
  return { origins, messages };
}

/** The `[name, value]` pairs of a message's `state` object, own keys only, values as text. */
export function statePairs(state) {
  if (!state || typeof state !== 'object' || Array.isArray(state)) return null;
  const pairs = [];
  for (const name of Object.keys(state).slice(0, 64)) {
    const v = state[name];
    if (Array.isArray(v)) pairs.push([name, v.map(String).join(',')]);
    else if (typeof v === 'number' || typeof v === 'string') pairs.push([name, String(v)]);
    else if (typeof v === 'boolean') pairs.push([name, v ? '1' : '0']);
    else pairs.push([name, '']); // refused by the parameter's check, with a message
  }
  return pairs;
}

/**
 * Handles one `message` event; returns the reply to post back to its source, or null (a
 * message from an origin not on the list, or not one of ours, gets no reply at all).
 */
export function controlMessage(event, { origins, scene, host }) {
  if (!origins.includes(event.origin)) return null;
  const data = event.data;
  if (!data || typeof data !== 'object' || typeof data.type !== 'string') return null;
  const id = typeof data.id === 'string' || typeof data.id === 'number' ? data.id : null;
  const answer = (messages) => ({ type: 'quat-playground:state', id, scene: scene.id, state: host.state(), link: host.link(), messages });
  if (data.type === 'quat-playground:get-state') return answer([]);
  if (data.type === 'quat-playground:set-state') {
    const pairs = statePairs(data.state);
    if (!pairs) return answer(['set-state: "state" must be an object of parameters']);
    return answer(host.update(pairs));
  }
  return null;
}

/**
 * The message of a graded exercise attempt (the `quat-playground:attempt` event of
 * scenes/exercise.js) for the host: `{ type: 'quat-playground:attempt', scene, attempt: { type,
 * seed, verdict, score, misconception, answer } }`, only these fields, or null if `detail` is not
 * one. embed.js posts it to the allow-listed origins only, as every other message.
 */
export function attemptMessage(detail, scene) {
  if (!detail || typeof detail !== 'object') return null;
  const { type, seed, verdict, score, misconception, answer } = detail;
  if (typeof type !== 'string' || typeof seed !== 'number' || typeof verdict !== 'string' || typeof score !== 'number') return null;
  return { type: 'quat-playground:attempt', scene, attempt: { type, seed, verdict, score, misconception: typeof misconception === 'string' ? misconception : null, answer: String(answer ?? '').slice(0, 2000) } };
}
