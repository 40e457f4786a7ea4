// Building the page from JS without ever parsing text as HTML: every string becomes a text node.

/**
 * `el('div', { class: 'x', 'aria-label': 'y', onclick: fn }, child, 'text', ...)`.
 * Attributes starting with "on" are event listeners; `null`/`false` attributes are skipped;
 * strings and numbers among the children become text nodes (never HTML).
 */
export function el(tag, attrs = {}, ...children) {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === null || value === undefined || value === false) continue;
    if (name.startsWith('on') && typeof value === 'function') {
      element.addEventListener(name.slice(2), value);
    } else if (name === 'dataset') {
      Object.assign(element.dataset, value);
    } else {
      element.setAttribute(name, value === true ? '' : String(value));
    }
  }
  append(element, children);
  return element;
}

function append(parent, children) {
  for (const child of children.flat(Infinity)) {
    if (child === null || child === undefined || child === false) continue;
    parent.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
}

/** Replaces the text of `element` only when it changed (no layout work, no screen-reader noise). */
export function setText(element, text) {
  if (element.textContent !== text) element.textContent = text;
}

/** The message of a thrown value, for showing to the user as plain text. */
export const errorText = (err) => (err instanceof Error ? err.message : String(err));

/** Whether `element` has the focus, also inside a shadow root (an embedded scene). */
export const isFocused = (element) => element.getRootNode().activeElement === element;
