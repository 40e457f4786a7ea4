// Mounting one scene with its link state: the part the full page (app.js), the iframe page
// (embed.js) and the custom element (quat-playground.js) share.
import { el, errorText } from './dom.js';
import { readState, versionMessage, writeState, settingsOf, settingsState, defaultState, quote } from './state.js';
import { shareBar } from './share.js';

/** Events after which a scene's state may have changed (they bubble up to the scene's root). */
const CHANGE_EVENTS = ['input', 'change', 'click', 'pointerup', 'keyup'];

/**
 * Mounts `scene` in `root` with its own `settings`, and returns
 * `{ instance, load(pairs), update(pairs), state(), link(), unmount() }`.
 * - `load(pairs)` shows the state given by link parameters (defaults for the rest);
 *   `update(pairs)` changes only the parameters given. Both return the messages for bad
 *   values, which are also shown, as plain text, at the top of the scene.
 * - `onChange(link)` runs (debounced) after the state changed, e.g. to update the address.
 * - `share`: `{ base }` (the playground's folder URL), to add "Copy link" and "Copy embed code".
 * @param {HTMLElement} root
 * @param {any} scene
 * @param {{ core?: any, settings: any, onChange?: (link: string) => void, share?: { base: string } | null }} options
 */
export function hostScene(root, scene, { core, settings, onChange = () => {}, share = null }) {
  const instance = scene.mount(root, { core, settings });
  const notice = el('div', { class: 'link-messages', role: 'alert', hidden: true });
  const header = root.querySelector('.scene-header');
  (header ?? root).after(notice);

  const state = () => ({ ...defaultState(scene), ...(instance.getState?.() ?? {}), ...settingsState(settings.get()) });
  const link = () => writeState(scene, state());

  function show(messages) {
    notice.replaceChildren();
    notice.hidden = messages.length === 0;
    if (!messages.length) return;
    const list = el('ul', {}, messages.slice(0, 12).map((m) => el('li', {}, m)));
    if (messages.length > 12) list.append(el('li', {}, `… and ${messages.length - 12} more`));
    notice.append(
      el('p', { class: 'link-messages-title' }, 'Some values in this link could not be used:'),
      list,
      el('button', { type: 'button', class: 'link-messages-close', onclick: () => show([]) }, 'Dismiss'),
    );
  }

  function apply(pairs, base) {
    const list = [...pairs];
    const messages = [];
    const version = versionMessage(list);
    if (version) messages.push(version);
    const read = readState(scene, list, base);
    messages.push(...read.messages);
    settings.set(settingsOf(read.state));
    try {
      messages.push(...(instance.setState?.(read.state) ?? []));
    } catch (err) {
      messages.push(`the scene could not show this state: ${errorText(err)}`);
      try {
        instance.setState?.(defaultState(scene));
      } catch {
        // the scene keeps what it shows
      }
    }
    show(messages);
    last = link();
    return messages;
  }

  let last = link();
  let timer = 0;
  const check = () => {
    clearTimeout(timer);
    timer = setTimeout(() => {
      timer = 0;
      const now = link();
      if (now !== last) {
        last = now;
        onChange(now);
      }
    }, 150);
  };
  for (const type of CHANGE_EVENTS) root.addEventListener(type, check);
  const unsubscribe = settings.subscribe(check);
  const bar = share && header ? shareBar({ scene, link, base: share.base }) : null;
  if (bar) header.append(bar.element);

  return {
    instance,
    load: (pairs) => apply(pairs, undefined),
    update: (pairs) => apply(pairs, state()),
    state,
    link,
    unmount() {
      clearTimeout(timer);
      for (const type of CHANGE_EVENTS) root.removeEventListener(type, check);
      unsubscribe();
      bar?.destroy();
      instance.unmount?.();
    },
  };
}

/**
 * Takes the `compact` parameter out of link pairs (it says how an embed looks, not what the
 * scene shows, so it is not part of the scene's state or its link). `compact=1` shows the
 * picture, the formula and the controls only (README, "Embedding"). Returns
 * `{ pairs (the others), compact (true, false, or null when not given), messages }`.
 * @param {Iterable<[string, string]>} pairs
 */
export function takeCompact(pairs) {
  const rest = [];
  const messages = [];
  let compact = null;
  for (const [name, value] of pairs) {
    if (name !== 'compact') {
      rest.push([name, value]);
      continue;
    }
    const t = String(value).trim().toLowerCase();
    if (t === '1' || t === 'true' || t === '') compact = true;
    else if (t === '0' || t === 'false') compact = false;
    else messages.push(`compact: ${quote(value)} is not 1 or 0; the full layout is shown`);
  }
  return { pairs: rest, compact, messages };
}

/** `[name, value]` pairs of an element's attributes (for the custom element). */
export const attributePairs = (element) => Array.from(element.attributes, (a) => [a.name, a.value]);

export { quote };
