// "Copy link" and "Copy embed code": the current state as a link to the full page, and as the
// two embed snippets (a sandboxed iframe and the custom element), shown in read-only fields
// and copied to the clipboard where the browser allows it (a sandboxed frame may not).
// The embed code leaves out the copier's display settings (lecture-hall mode, component order,
// angle unit, decimals) unless "Include my display settings" is ticked: an embed should open
// as the lecture writes it, not as one person set up their laptop.
import { el } from './dom.js';
import { SETTING_PARAMS } from './state.js';

let nextId = 0;

/** Escapes text for an HTML attribute value in double quotes (for the snippets only). */
const attr = (text) => String(text).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** Link parameters `query` without the display settings (order, unit, digits, lecture). */
export function withoutSettings(query) {
  return query
    .split('&')
    .filter((part) => !Object.hasOwn(SETTING_PARAMS, decodeURIComponent(part.split('=')[0])))
    .join('&');
}

/**
 * The texts for scene `id` and link parameters `query` (from writeState), with `base` the
 * folder the playground is served from (a URL ending in "/"): `page` (the link), `embed` (the
 * frame's address), and the two snippets. With `settings: false` the snippets leave the
 * display settings out (the link keeps them). The frame takes the width of its column; the
 * element holds a link to the scene, which shows only if its module cannot load.
 */
export function shareTexts(id, query, base, title, { settings = true } = {}) {
  const embedQuery = settings ? query : withoutSettings(query);
  const params = new URLSearchParams(embedQuery);
  const page = new URL(`index.html#${id}?${query}`, base).href;
  const embed = new URL(`embed.html?scene=${encodeURIComponent(id)}&${embedQuery}`, base).href;
  const iframe = `<iframe src="${attr(embed)}" title="${attr(`Quaternion Playground: ${title}`)}" width="100%" height="640" sandbox="allow-scripts" loading="lazy"></iframe>`;
  const attrs = [`scene="${attr(id)}"`, ...Array.from(params, ([n, v]) => `${n}="${attr(v)}"`)].join(' ');
  const fallback = `<a href="${attr(new URL(`index.html#${id}?${embedQuery}`, base).href)}">Quaternion Playground: ${attr(title)}</a>`;
  const element = `<script type="module" src="${attr(new URL('quat-playground.js', base).href)}"></script>\n<quat-playground ${attrs}>${fallback}</quat-playground>`;
  return { page, embed, iframe, element };
}

async function copy(text) {
  // A frame whose host does not allow clipboard-write (a sandboxed or cross-origin frame): the
  // browser would refuse, with an error in the console; the text is there to copy by hand.
  const doc = /** @type {any} */ (document);
  const policy = doc.permissionsPolicy ?? doc.featurePolicy;
  if (policy && !policy.allowsFeature('clipboard-write')) return false;
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

/**
 * The share controls for the scene header: `{ element, destroy() }`.
 * `link()` gives the current link parameters; `base` the playground's folder.
 */
export function shareBar({ scene, link, base }) {
  const id = `share-${++nextId}`;
  const status = el('p', { class: 'share-status', role: 'status' });
  const panel = el('div', { class: 'share-panel', id, hidden: true });
  const field = (label, value, name) => {
    const fieldId = `${id}-${name}`;
    const area = el('textarea', { id: fieldId, readonly: true, rows: name === 'element' ? 3 : 2, spellcheck: 'false', dataset: { share: name } });
    area.value = value;
    return el('div', { class: 'field share-field' }, el('label', { for: fieldId }, label), area);
  };
  // Whether the embed code carries the copier's display settings (off until they ask).
  let withSettings = false;
  const settingsBox = () => {
    const boxId = `${id}-settings`;
    const box = el('input', {
      id: boxId,
      type: 'checkbox',
      dataset: { share: 'settings' },
      onchange: () => {
        withSettings = box.checked;
        open('embed', { focus: box });
      },
    });
    box.checked = withSettings;
    return el('div', { class: 'field share-settings' }, el('label', { for: boxId }, box, ' Include my display settings (lecture-hall mode, component order, angle unit, decimals)'));
  };
  async function open(kind, { focus = null } = {}) {
    const texts = shareTexts(scene.id, link(), base, scene.title, { settings: kind === 'link' || withSettings });
    panel.replaceChildren(
      ...(kind === 'link'
        ? [field('Link to this state', texts.page, 'link')]
        : [field('iframe (sandboxed: allow-scripts)', texts.iframe, 'iframe'), field('Custom element (one script, then the tag)', texts.element, 'element'), settingsBox()]),
      el('button', { type: 'button', class: 'share-close', onclick: close }, 'Close'),
    );
    panel.hidden = false;
    linkButton.setAttribute('aria-expanded', String(kind === 'link'));
    embedButton.setAttribute('aria-expanded', String(kind === 'embed'));
    const text = kind === 'link' ? texts.page : `${texts.iframe}\n\n${texts.element}`;
    const area = panel.querySelector('textarea');
    if (focus) /** @type {HTMLElement} */ (panel.querySelector(`#${focus.id}`))?.focus();
    else {
      area.focus();
      area.select();
    }
    const what = kind === 'link' ? 'link' : withSettings ? 'embed code, with your display settings,' : 'embed code';
    status.textContent = (await copy(text)) ? `Copied the ${what} to the clipboard.` : 'Select the text below and copy it (Ctrl+C).';
  }
  function close() {
    panel.hidden = true;
    status.textContent = '';
    linkButton.setAttribute('aria-expanded', 'false');
    embedButton.setAttribute('aria-expanded', 'false');
    linkButton.focus();
  }
  const linkButton = el('button', { type: 'button', 'aria-controls': id, 'aria-expanded': 'false', dataset: { action: 'copy-link' }, onclick: () => open('link') }, 'Copy link');
  const embedButton = el('button', { type: 'button', 'aria-controls': id, 'aria-expanded': 'false', dataset: { action: 'copy-embed' }, onclick: () => open('embed') }, 'Copy embed code');
  const element = el('div', { class: 'share' }, el('div', { class: 'share-buttons' }, linkButton, embedButton), status, panel);
  return { element, destroy: () => element.remove() };
}
