// "Copy link" and "Copy embed code": the current state as a link to the full page, and as the
// two embed snippets (a sandboxed iframe and the custom element), shown in read-only fields
// and copied to the clipboard where the browser allows it (a sandboxed frame may not).
import { el } from './dom.js';

let nextId = 0;

/** Escapes text for an HTML attribute value in double quotes (for the snippets only). */
const attr = (text) => String(text).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * The three texts for scene `id` and link parameters `query` (from writeState), with `base`
 * the folder the playground is served from (a URL ending in "/").
 */
export function shareTexts(id, query, base, title) {
  const params = new URLSearchParams(query);
  const page = new URL(`index.html#${id}?${query}`, base).href;
  const embed = new URL(`embed.html?scene=${encodeURIComponent(id)}&${query}`, base).href;
  const iframe = `<iframe src="${attr(embed)}" title="${attr(`Quaternion Playground: ${title}`)}" width="960" height="640" sandbox="allow-scripts" loading="lazy"></iframe>`;
  const attrs = [`scene="${attr(id)}"`, ...Array.from(params, ([n, v]) => `${n}="${attr(v)}"`)].join(' ');
  const element = `<script type="module" src="${attr(new URL('quat-playground.js', base).href)}"></script>\n<quat-playground ${attrs}></quat-playground>`;
  return { page, embed, iframe, element };
}

async function copy(text) {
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
  async function open(kind) {
    const texts = shareTexts(scene.id, link(), base, scene.title);
    panel.replaceChildren(
      ...(kind === 'link'
        ? [field('Link to this state', texts.page, 'link')]
        : [field('iframe (sandboxed: allow-scripts)', texts.iframe, 'iframe'), field('Custom element (one script, then the tag)', texts.element, 'element')]),
      el('button', { type: 'button', class: 'share-close', onclick: close }, 'Close'),
    );
    panel.hidden = false;
    linkButton.setAttribute('aria-expanded', String(kind === 'link'));
    embedButton.setAttribute('aria-expanded', String(kind === 'embed'));
    const text = kind === 'link' ? texts.page : `${texts.iframe}\n\n${texts.element}`;
    const area = panel.querySelector('textarea');
    area.focus();
    area.select();
    status.textContent = (await copy(text)) ? `Copied the ${kind === 'link' ? 'link' : 'embed code'} to the clipboard.` : 'Select the text below and copy it (Ctrl+C).';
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
