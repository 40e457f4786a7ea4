// The example course page's own script: it points the iframe at embed.html with this page's
// origin on the allow-list, drives it with the playground's postMessage API, and gives the
// frame the height of its content (the frame's `quat-playground:resize` messages).
const frame = /** @type {HTMLIFrameElement} */ (document.getElementById('axis-angle-frame'));
const output = document.getElementById('frame-state');
const src = new URL(frame.dataset.src, location.href);
src.searchParams.set('origins', location.origin);
frame.src = src.href;

let nextId = 1;
const waiting = new Map();
// The sandboxed frame's origin is "null": check the source window instead of the origin.
window.addEventListener('message', (event) => {
  if (event.source !== frame.contentWindow) return;
  const data = event.data;
  if (!data || typeof data !== 'object') return;
  if (data.type === 'quat-playground:ready') document.documentElement.dataset.frameReady = 'true';
  // The frame's content height: the frame takes it, so it never scrolls inside.
  if (data.type === 'quat-playground:resize' && Number.isFinite(data.height) && data.height > 0) frame.style.height = `${Math.min(data.height, 20000)}px`;
  if (data.type === 'quat-playground:state') {
    waiting.get(data.id)?.(data);
    waiting.delete(data.id);
  }
});

/** Sends one message to the frame and resolves with its answer. */
function ask(message) {
  const id = nextId++;
  return new Promise((resolve) => {
    waiting.set(id, resolve);
    frame.contentWindow.postMessage({ ...message, id }, '*');
  });
}

for (const button of /** @type {NodeListOf<HTMLButtonElement>} */ (document.querySelectorAll('button[data-angle]'))) {
  button.addEventListener('click', async () => {
    const answer = await ask({ type: 'quat-playground:set-state', state: { angle: Number(button.dataset.angle) } });
    output.textContent = `angle = ${answer.state.angle.toFixed(4)} rad`;
  });
}
document.getElementById('read-state').addEventListener('click', async () => {
  const answer = await ask({ type: 'quat-playground:get-state' });
  output.textContent = `angle = ${answer.state.angle.toFixed(4)} rad, axis = (${answer.state.axis.join(', ')})`;
});
window.__course = { ask };
