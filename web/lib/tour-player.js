// Playing a tour (README, "Tours"): index.html#tour/NAME/STEP (steps from 1) on the full page,
// embed.html?tour=NAME&step=STEP in a frame, and the presenter view (#tour/NAME/STEP?presenter=1,
// or the P key), which stays on the same step as the slide through a BroadcastChannel.
//
// A step shows its scene with all of the scene's state: the core's defaults, then the step's
// partial state, through the same `host.load` as a link (so what the audience changed is reset,
// and step k's link is the same however it was reached). Between two steps of one scene the
// numbers that change tween for the eye (not with prefers-reduced-motion); the last frame is
// the exact state. The step's caption, and its prediction, sit in a panel at the top of the
// scene's right column (the slide's, in lecture-hall mode: style.css, "tour"), above the formula.
import { el, errorText } from './dom.js';
import { catalogOf, validateTour, loadTourData } from './tour.js';
import { readState, settingsState, SETTING_PARAMS, SETTING_NAMES, quote } from './state.js';
import { prefersReducedMotion } from './canvas.js';
import { SHIPPED_TOURS } from '../tours/index.js';

/** How long a tween between two steps of one scene lasts, ms. */
export const TWEEN_MS = 450;
/** The channel both windows of a tour listen on. */
const CHANNEL = 'quat-playground-tour';

/**
 * Loads and checks tour `name` against `scenes`. Resolves to `{ tour }` or `{ errors }`.
 * @param {string} name
 * @param {any[]} scenes
 */
export async function resolveTour(name, scenes) {
  const { data, error } = await loadTourData(name, SHIPPED_TOURS);
  if (error) return { errors: [error] };
  const { tour, errors } = validateTour(data, catalogOf(scenes));
  return tour ? { tour: { ...tour, name } } : { errors };
}

/** The block that says why a tour did not start, in place of the scene. */
export function tourFailure(name, errors) {
  return el(
    'div',
    { class: 'load-failure tour-failure', role: 'alert', 'data-tour-error': '' },
    el('p', { class: 'load-failure-title' }, `The tour ${quote(name)} could not start:`),
    el('ul', {}, errors.map((m) => el('li', {}, m))),
    el('p', {}, 'Fix the tour file (the README\'s "Tours" section has its format), then reload.'),
  );
}

/**
 * A tour run's store: which predictions were revealed, the show-of-hands counts, when the run
 * started. Kept in localStorage (shared by the slide and the presenter window), in memory where
 * storage is refused (a sandboxed frame).
 * @param {string} name
 */
export function runStore(name) {
  const key = `qp-tour-run:${name}`;
  let memory = null;
  const fresh = () => ({ started: Date.now(), revealed: {}, counts: {} });
  const read = () => {
    try {
      const text = globalThis.localStorage?.getItem(key);
      if (text) {
        const data = JSON.parse(text);
        if (data && typeof data === 'object' && data.revealed && data.counts) return data;
      }
    } catch {
      // refused or broken: the memory copy
    }
    return (memory ??= fresh());
  };
  const write = (data) => {
    memory = data;
    try {
      globalThis.localStorage?.setItem(key, JSON.stringify(data));
    } catch {
      // kept in memory only
    }
  };
  return {
    get: read,
    update(change) {
      const data = read();
      change(data);
      write(data);
      return data;
    },
    restart: () => write(fresh()),
    /** Takes the run another window sent (its localStorage copy may reach this one later). */
    set(data) {
      if (data && typeof data === 'object' && data.revealed && data.counts) write(data);
    },
  };
}

/** The settings of the page as link pairs (a step leaves them to the presenter). */
function settingsPairs(settings) {
  const s = settingsState(settings.get());
  return Object.entries(SETTING_PARAMS).map(([name, spec]) => [name, spec.write(s[name])]);
}

/**
 * The panel of one step on a mounted scene: caption (an aria-live region), progress, the
 * prediction with Reveal, the covers, the locks and the highlights. `decorate(host, step)`
 * puts it on the scene; `nav` buttons call `onNav(delta)`.
 * @param {{ tour: any, store: ReturnType<typeof runStore>, onNav?: (delta: number) => void, onPresenter?: () => void, onRun?: () => void, onExit?: () => void }} options
 */
export function stepView({ tour, store, onNav, onPresenter, onRun, onExit }) {
  const caption = el('p', { class: 'tour-caption', 'aria-live': 'polite', 'aria-atomic': 'true' });
  const progress = el('p', { class: 'tour-progress' });
  const question = el('p', { class: 'tour-question' });
  const choices = el('ol', { class: 'tour-choices' });
  // The answer, once revealed, goes under the caption: the prediction's box leaves the formula's column.
  const answer = el('p', { class: 'tour-answer', role: 'status' });
  const revealButton = el('button', { type: 'button', class: 'primary', 'data-action': 'reveal', onclick: () => reveal() }, 'Reveal (V)');
  const prediction = el('section', { class: 'tour-prediction', 'aria-label': 'Prediction', hidden: true }, question, choices, el('div', { class: 'tour-reveal-row' }, revealButton));
  const messages = el('p', { class: 'tour-messages', role: 'alert', hidden: true });
  const navButton = (label, delta, action) => el('button', { type: 'button', 'data-action': action, onclick: () => onNav?.(delta) }, label);
  const back = navButton('‹ Back', -1, 'tour-back');
  const next = navButton('Next ›', 1, 'tour-next');
  const nav = el(
    'div',
    { class: 'tour-nav', role: 'group', 'aria-label': 'Tour' },
    onNav ? [back, next] : null,
    onPresenter ? el('button', { type: 'button', 'data-action': 'tour-presenter', onclick: () => onPresenter() }, 'Presenter (P)') : null,
    onExit ? el('button', { type: 'button', 'data-action': 'tour-exit', onclick: () => onExit() }, 'End tour') : null,
  );
  // The caption under the picture (its stage bar), the prediction at the top of the panel.
  const panel = el('section', { class: 'tour-panel', 'aria-label': `Tour: ${tour.title}` }, el('div', { class: 'tour-head' }, progress, nav), caption, answer, messages);
  /** What the last decoration changed, undone by the next. */
  let undo = [];
  let current = null; // { host, step }

  const isRevealed = (step) => !!store.get().revealed[step.number];

  function cover(host, step) {
    const root = host.root;
    const parts = step.prediction.hide;
    const add = (target, text) => {
      if (!target) return;
      const c = el('div', { class: 'tour-cover', 'data-tour-cover': '' }, el('span', {}, text));
      target.setAttribute('data-tour-covered', '');
      target.append(c);
      undo.push(() => {
        c.remove();
        target.removeAttribute('data-tour-covered');
      });
    };
    if (parts.includes('picture')) {
      const canvas = root.querySelector('.scene-canvas');
      add(root.querySelector('.canvas-box'), 'Predict first: the picture is hidden until Reveal.');
      if (canvas) {
        canvas.inert = true;
        undo.push(() => (canvas.inert = false));
      }
    }
    if (parts.includes('formula')) for (const f of root.querySelectorAll('.formula')) add(f, 'The formula’s numbers are hidden until Reveal.');
    if (parts.includes('readouts')) add(root.querySelector('.readout-box'), 'The readouts are hidden until Reveal.');
  }

  function lock(host, step) {
    const root = host.root;
    const targets = new Set();
    for (const name of step.lock) {
      if (name === 'reset') root.querySelectorAll('[data-action="reset"]').forEach((e) => targets.add(e));
      else if (name === 'play') root.querySelectorAll('[data-action="play"]').forEach((e) => targets.add(e));
      else if (name === 'presets') root.querySelectorAll('.presets button').forEach((e) => targets.add(e));
      else if (name === 'picture') {
        const canvas = root.querySelector('.scene-canvas');
        if (canvas && !canvas.inert) {
          canvas.inert = true;
          canvas.setAttribute('data-tour-locked', '');
          undo.push(() => {
            canvas.inert = false;
            canvas.removeAttribute('data-tour-locked');
          });
        }
      } else {
        const css = `[data-control="${name}"], [data-field="${name}"], [data-field^="${name}-"]`;
        for (const e of root.querySelectorAll(css)) {
          if (e.matches('input, select, textarea, button')) targets.add(e);
          e.querySelectorAll('input, select, textarea, button').forEach((x) => targets.add(x));
        }
      }
    }
    for (const t of targets) {
      if (t.disabled) continue;
      t.disabled = true;
      t.setAttribute('data-tour-locked', '');
      undo.push(() => {
        t.disabled = false;
        t.removeAttribute('data-tour-locked');
      });
    }
  }

  function highlight(host, step) {
    const root = host.root;
    const mark = (e) => {
      if (!e || e.classList.contains('tour-highlight')) return;
      e.classList.add('tour-highlight');
      undo.push(() => e.classList.remove('tour-highlight'));
    };
    for (const item of step.highlight) {
      if (item === 'formula') root.querySelectorAll('.formula').forEach(mark);
      else if (item.startsWith('formula:')) mark(root.querySelectorAll('.formula .formula-line')[Number(item.slice(8)) - 1]);
      else {
        const dd = Array.from(root.querySelectorAll('[data-readout]')).find((e) => e.getAttribute('data-readout') === item.slice(8));
        if (dd) {
          mark(dd);
          mark(dd.previousElementSibling);
        }
      }
    }
  }

  function showPrediction(step) {
    const p = step.prediction;
    const run = store.get();
    const revealed = !!p && !!run.revealed[step.number];
    prediction.hidden = !p || revealed;
    answer.hidden = !revealed;
    if (!p) return;
    const counts = run.counts[step.number] ?? [];
    question.replaceChildren(el('strong', {}, 'Predict: '), p.question);
    choices.replaceChildren(
      ...p.choices.map((text, i) =>
        el(
          'li',
          { class: revealed && i + 1 === p.answer ? 'tour-right' : null, 'data-choice': String(i + 1) },
          el('span', { class: 'tour-choice-text' }, text),
          revealed && i + 1 === p.answer ? el('span', { class: 'tour-mark' }, ' ✓ right') : null,
          counts[i] !== undefined && counts[i] !== null ? el('span', { class: 'tour-count' }, ` · ${counts[i]} hands`) : null,
        ),
      ),
    );
    revealButton.hidden = revealed;
    // Once revealed only the answer stays (with the hands counted), so the formula has room again.
    choices.hidden = revealed;
    const hands = counts.some((c) => typeof c === 'number') ? ` Hands: ${p.choices.map((_, i) => `${i + 1}: ${counts[i] ?? '–'}`).join(', ')}.` : '';
    answer.replaceChildren(...(revealed ? [el('strong', {}, `Answer ${p.answer}: ${p.choices[p.answer - 1]}.`), `${p.explain ? ` ${p.explain}` : ''}${hands}`] : []));
  }

  /** Shows the scene again as it is (the kit then fits the formulas to the room left). */
  const fit = (host) => {
    try {
      host.update([]);
    } catch {
      // the scene keeps what it shows
    }
  };

  /** Puts the panel on `host`'s scene for `step` (after its state is applied). */
  function decorate(host, step) {
    for (const f of undo.reverse()) f();
    undo = [];
    current = { host, step };
    const picture = host.root.querySelector('.picture');
    if (picture && panel.parentElement !== picture) picture.append(panel);
    const side = host.root.querySelector('.panel');
    if (side && prediction.parentElement !== side) side.prepend(prediction);
    progress.textContent = `Step ${step.number} of ${tour.steps.length}${step.section ? ` · ${step.section}` : ''}${step.title ? `: ${step.title}` : ''}`;
    back.disabled = step.number <= 1;
    next.disabled = step.number >= tour.steps.length;
    showPrediction(step);
    // Set last, once the panel is in place, so that a screen reader announces the change.
    const text = step.caption;
    if (caption.textContent !== text) caption.textContent = text;
    host.root.dataset.tourStep = String(step.number);
    lock(host, step);
    highlight(host, step);
    if (step.prediction && !isRevealed(step)) {
      cover(host, step);
      host.root.setAttribute('data-tour-hidden', '');
      undo.push(() => host.root.removeAttribute('data-tour-hidden'));
    }
  }

  function reveal() {
    const c = current;
    if (!c?.step.prediction || isRevealed(c.step)) return false;
    store.update((run) => (run.revealed[c.step.number] = true));
    decorate(c.host, c.step);
    fit(c.host);
    onRun?.();
    return true;
  }

  function showMessages(list) {
    messages.hidden = list.length === 0;
    messages.textContent = list.length ? `This step's state could not be shown exactly: ${list.join('; ')}` : '';
  }

  return {
    panel,
    decorate,
    reveal,
    showMessages,
    /** After another window revealed or counted: show the run's state again. */
    refresh() {
      if (!current) return;
      decorate(current.host, current.step);
      fit(current.host);
    },
    get current() {
      return current;
    },
    remove() {
      for (const f of undo.reverse()) f();
      undo = [];
      panel.remove();
      prediction.remove();
      current = null;
    },
  };
}

/** Reads `#tour/NAME/STEP?query`: `{ name, step, presenter, pairs }` (step NaN if not a number). */
export function parseTourHash(id, query) {
  const [, name = '', step = '1'] = id.split('/');
  const pairs = [...new URLSearchParams(query ?? '')];
  const presenter = pairs.some(([n, v]) => n === 'presenter' && v !== '0');
  return { name, step: /^\d{1,4}$/.test(step) ? Number(step) : NaN, presenter, pairs: pairs.filter(([n]) => n !== 'presenter') };
}

/** Keys of the tour (V reveals, P opens the presenter view), outside text boxes. */
function tourKeys(handlers) {
  const onKey = (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey || e.defaultPrevented) return;
    const t = e.target;
    if (t instanceof Element && t.closest('input:not([type="range"]):not([type="checkbox"]):not([type="radio"]), textarea, select, [contenteditable], dialog')) return;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    const handler = handlers[key];
    if (handler) {
      e.preventDefault();
      handler();
    }
  };
  document.addEventListener('keydown', onKey);
  return () => document.removeEventListener('keydown', onKey);
}

/**
 * The full page's tour player. `showScene(id)` mounts a scene (app.js) and resolves to its host
 * (`{ root, instance, load, state, link, ... }`); `scenes` are the scene modules.
 * (`release()`, before the tour puts something else in `root`: its messages or the presenter
 * view, unmounts the scene shown there).
 * @param {{ scenes: any[], settings: any, showScene: (id: string) => Promise<any>, release?: () => void, root: HTMLElement, status: HTMLElement }} options
 */
export function createTourPlayer({ scenes, settings, showScene, release = () => {}, root, status }) {
  let tour = null;
  let name = '';
  let number = 0;
  let presenter = false;
  let view = null;
  let store = null;
  let seq = 0;
  let tweening = null;
  let channel = null;
  let stopKeys = null;
  let presenterUi = null;
  const windowId = Math.random().toString(36).slice(2);
  let settled = Promise.resolve();
  let lastScene = null; // the scene of the step shown last (a tween only within one scene)
  let stepStarted = Date.now();

  const address = () => `#tour/${name}/${number}${presenter ? '?presenter=1' : ''}`;
  const post = (message) => {
    try {
      // The run goes with every message: another window's localStorage copy may arrive later.
      channel?.postMessage({ ...message, tour: name, from: windowId, run: store?.get() });
    } catch {
      // the other window is gone
    }
  };

  function stop() {
    seq++;
    tweening?.cancel();
    view?.remove();
    presenterUi?.destroy();
    presenterUi = null;
    channel?.close();
    channel = null;
    stopKeys?.();
    stopKeys = null;
    tour = null;
    view = null;
    lastScene = null;
    delete document.documentElement.dataset.tour;
    delete document.documentElement.dataset.tourPresenter;
  }

  /** Opens tour `tourName` at step `k` (the route `#tour/NAME/K`). */
  async function open(tourName, k, { presenter: asPresenter = false, pairs = [] } = {}) {
    const token = ++seq;
    if (tour && name === tourName && presenter === asPresenter) return go(k);
    stop();
    seq = token;
    // Settings given in the address (lecture=1, theme=dark): the page's, as in a scene link.
    const read = readState({ params: {} }, pairs);
    const given = Object.fromEntries([...read.given].map((n) => [SETTING_NAMES[n], read.state[n]]));
    if (Object.keys(given).length) settings.set(given);
    const result = await resolveTour(tourName, scenes);
    if (token !== seq) return;
    if (!result.tour) {
      release();
      root.replaceChildren(tourFailure(tourName, result.errors));
      root.dataset.scene = '';
      status.textContent = `The tour ${quote(tourName)} could not start (see the messages).`;
      document.title = 'Tour not started · Quaternion Playground';
      return;
    }
    tour = result.tour;
    name = tourName;
    presenter = asPresenter;
    store = runStore(name);
    document.documentElement.dataset.tour = name;
    channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(CHANNEL) : null;
    channel?.addEventListener('message', onMessage);
    stopKeys = tourKeys({ v: () => reveal(), p: () => openPresenter() });
    if (presenter) {
      document.documentElement.dataset.tourPresenter = '';
      release();
      presenterUi = presenterView();
    }
    else
      view = stepView({
        tour,
        store,
        onNav: (d) => step(d),
        onPresenter: () => openPresenter(),
        onRun: () => post({ kind: 'run' }),
        onExit: () => {
          const id = tour?.steps[number - 1]?.scene;
          stop();
          location.hash = id ?? '';
        },
      });
    if (presenter) post({ kind: 'hello' });
    return go(k);
  }

  function onMessage(event) {
    const m = event.data;
    if (!m || m.tour !== name || m.from === windowId) return;
    if (m.kind === 'step' && Number.isInteger(m.step) && m.step !== number) go(m.step, { echo: false });
    else if (m.kind === 'run') {
      store.set(m.run);
      view?.refresh();
      presenterUi?.show();
    } else if (m.kind === 'hello' && !presenter) post({ kind: 'step', step: number });
  }

  /** Goes to step `k` (clamped to the tour); resolves once the step is shown exactly. */
  function go(k, { echo = true } = {}) {
    if (!tour) return Promise.resolve();
    const wanted = Number.isFinite(k) ? Math.min(tour.steps.length, Math.max(1, Math.trunc(k))) : 1;
    if (!Number.isFinite(k) || k !== wanted) status.textContent = `The tour ${quote(name)} has steps 1 to ${tour.steps.length}; showing step ${wanted}.`;
    else status.textContent = '';
    const previous = number;
    number = wanted;
    // When this window came to the step (its own clock: both windows writing the run at once
    // could undo each other's changes, as localStorage reaches the other window later).
    if (previous !== number) stepStarted = Date.now();
    const token = ++seq;
    history.replaceState(null, '', address());
    if (echo) post({ kind: 'step', step: number });
    settled = presenter ? Promise.resolve(presenterUi?.show()) : showStep(tour.steps[number - 1], token);
    return settled;
  }

  async function showStep(step, token) {
    tweening?.cancel();
    const same = lastScene === step.scene;
    lastScene = null;
    document.documentElement.dataset.tourSettled = 'false';
    // A field being typed in keeps its text as typed (the kit): leave it, so it shows the step's value.
    const focused = document.activeElement;
    if (focused instanceof HTMLElement && root.contains(focused) && focused.matches('input, select, textarea')) focused.blur();
    const host = await showScene(step.scene);
    if (token !== seq || !host) return;
    window.scrollTo(0, 0); // every step opens at the slide's top
    const scene = scenes.find((s) => s.id === step.scene);
    const pairs = [...step.pairs, ...settingsPairs(settings)];
    // The panel first, so that the formulas fit below it when the state is applied.
    view.decorate(host, step);
    const from = host.state();
    const target = readState(scene, pairs).state;
    if (same && !prefersReducedMotion()) {
      tweening = tween(host, scene, from, target);
      await tweening.done;
      if (token !== seq) return;
    }
    const messages = host.load(pairs);
    view.decorate(host, step);
    view.showMessages(messages);
    lastScene = step.scene;
    document.title = `${step.title || scene.title} · Tour ${tour.title} · Quaternion Playground`;
    document.documentElement.dataset.tourSettled = 'true';
  }

  function step(delta) {
    if (!tour) return false;
    go(number + delta);
    return true;
  }

  function reveal() {
    if (!tour) return;
    if (presenter) {
      const s = tour.steps[number - 1];
      if (!s.prediction) return;
      store.update((run) => (run.revealed[s.number] = true));
      presenterUi?.show();
      post({ kind: 'run' });
    } else if (view?.reveal()) post({ kind: 'run' });
  }

  function openPresenter() {
    if (!tour || presenter) return;
    window.open(`${location.pathname}${location.search}#tour/${name}/${number}?presenter=1`, `qp-presenter-${name}`, 'popup,width=900,height=700');
  }

  /** The presenter's window: notes, the current and next step, answer, counts, timer. */
  function presenterView() {
    const time = el('p', { class: 'presenter-timer', role: 'timer', 'aria-label': 'Time' });
    const body = el('div', { class: 'presenter-body' });
    const restart = el('button', { type: 'button', 'data-action': 'tour-restart', onclick: () => {
      store.restart();
      show();
      post({ kind: 'run' });
    } }, 'Restart run');
    const nav = el(
      'div',
      { class: 'tour-nav', role: 'group', 'aria-label': 'Tour' },
      el('button', { type: 'button', 'data-action': 'tour-back', onclick: () => step(-1) }, '‹ Back'),
      el('button', { type: 'button', 'data-action': 'tour-next', onclick: () => step(1) }, 'Next ›'),
      restart,
    );
    root.replaceChildren(el('section', { class: 'presenter-view', 'aria-label': 'Presenter view' }, el('header', { class: 'presenter-head' }, el('h2', { class: 'scene-title', tabindex: '-1' }, `Presenter: ${tour.title}`), time, nav), body));
    root.dataset.scene = '';
    const mmss = (ms) => {
      const s = Math.max(0, Math.floor(ms / 1000));
      return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
    };
    const tick = () => {
      const run = store.get();
      time.textContent = `Run ${mmss(Date.now() - run.started)} · this step ${mmss(Date.now() - stepStarted)}`;
    };
    const timer = setInterval(tick, 1000);
    function stepBlock(s, label) {
      if (!s) return el('section', { class: 'presenter-step presenter-next' }, el('h3', {}, label), el('p', {}, 'The end of the tour.'));
      return el(
        'section',
        { class: `presenter-step ${label === 'Now' ? 'presenter-now' : 'presenter-next'}`, 'data-presenter': label === 'Now' ? 'now' : 'next' },
        el('h3', {}, `${label}: step ${s.number} of ${tour.steps.length}`, s.title ? ` · ${s.title}` : ''),
        el('p', { class: 'presenter-meta' }, `${scenes.find((x) => x.id === s.scene)?.title ?? s.scene}${s.section ? ` · lecture: ${s.section}` : ''}`),
        el('p', { class: 'presenter-caption' }, s.caption),
      );
    }
    function predictionBlock(s) {
      const p = s.prediction;
      if (!p) return null;
      const run = store.get();
      const counts = run.counts[s.number] ?? [];
      const revealed = !!run.revealed[s.number];
      return el(
        'section',
        { class: 'presenter-prediction' },
        el('h3', {}, `Prediction: ${p.question}`),
        el(
          'ol',
          {},
          p.choices.map((c, i) =>
            el(
              'li',
              { class: i + 1 === p.answer ? 'tour-right' : null },
              el('label', {}, `${c}${i + 1 === p.answer ? ' ✓ (the answer)' : ''} `,
                el('input', {
                  type: 'number',
                  min: '0',
                  step: '1',
                  inputmode: 'numeric',
                  class: 'presenter-count',
                  'data-count': String(i + 1),
                  value: counts[i] ?? '',
                  'aria-label': `Hands for choice ${i + 1}`,
                  onchange: (e) => {
                    const v = e.target.value.trim();
                    const n = v === '' ? null : Math.max(0, Math.min(100000, Math.trunc(Number(v))));
                    store.update((r) => {
                      const list = r.counts[s.number] ?? [];
                      list[i] = Number.isFinite(n) ? n : null;
                      r.counts[s.number] = list;
                    });
                    post({ kind: 'run' });
                  },
                }),
              ),
            ),
          ),
        ),
        p.explain ? el('p', {}, p.explain) : null,
        revealed ? el('p', { class: 'presenter-revealed' }, 'Revealed on the slide.') : el('button', { type: 'button', class: 'primary', 'data-action': 'reveal', onclick: () => reveal() }, 'Reveal on the slide (V)'),
      );
    }
    function show() {
      const s = tour.steps[number - 1];
      body.replaceChildren(
        stepBlock(s, 'Now'),
        el('section', { class: 'presenter-notes' }, el('h3', {}, 'Notes'), el('p', {}, s.notes || '(no notes)')),
        predictionBlock(s),
        stepBlock(tour.steps[number], 'Next'),
      );
      document.title = `Presenter · step ${number} · ${tour.title}`;
      root.dataset.tourStep = String(number);
      document.documentElement.dataset.tourSettled = 'true';
      tick();
    }
    return { show, destroy: () => clearInterval(timer) };
  }

  return {
    open,
    go,
    step,
    reveal,
    stop,
    get active() {
      return !!tour;
    },
    get presenter() {
      return presenter;
    },
    /** For the tests: the tour, the step shown, and a promise of the step being settled. */
    get info() {
      return tour ? { name, step: number, steps: tour.steps.length, presenter, settled } : null;
    },
  };
}

/**
 * Numbers that change between two steps of one scene move there in TWEEN_MS (ease in-out):
 * plain numbers and lists of numbers that have no "not zero" rule (an axis or a quaternion could
 * pass through zero on the way). Each frame sets the in-between values in the scene; the
 * caller applies the exact state after `done`.
 */
function tween(host, scene, from, to) {
  const params = scene.params;
  const moving = Object.entries(params).filter(([n, spec]) => {
    if (spec.kind === 'number' && !spec.integer) return typeof from[n] === 'number' && typeof to[n] === 'number' && from[n] !== to[n];
    if (spec.kind === 'numbers' && !spec.nonzero) return Array.isArray(from[n]) && Array.isArray(to[n]) && from[n].length === to[n].length && from[n].some((v, i) => v !== to[n][i]);
    return false;
  });
  let cancelled = false;
  let frame = 0;
  /** @type {(value?: any) => void} */
  let finish = () => {};
  const done = new Promise((resolve) => (finish = resolve));
  if (!moving.length) {
    finish();
    return { done, cancel() {} };
  }
  const start = performance.now();
  const mix = (a, b, s) => a + (b - a) * s;
  const tick = (now) => {
    if (cancelled) return;
    const u = Math.min(1, (now - start) / TWEEN_MS);
    const s = u < 0.5 ? 2 * u * u : 1 - 2 * (1 - u) * (1 - u);
    if (u >= 1) {
      finish();
      return;
    }
    const patch = Object.fromEntries(moving.map(([n]) => [n, typeof from[n] === 'number' ? mix(from[n], to[n], s) : from[n].map((v, i) => mix(v, to[n][i], s))]));
    try {
      host.instance.setState?.(patch);
    } catch (err) {
      console.warn(`tour tween: ${errorText(err)}`);
    }
    frame = requestAnimationFrame(tick);
  };
  frame = requestAnimationFrame(tick);
  return {
    done,
    cancel() {
      cancelled = true;
      cancelAnimationFrame(frame);
      finish();
    },
  };
}

/**
 * A tour step in a frame (`embed.html?tour=NAME&step=STEP`): resolves to `{ errors }`, or to
 * `{ params, show(host) }`: the link parameters to load (the step's scene and state, then the
 * address's own, which win: a frame reloaded after a change comes back as it was), and what
 * puts the step's caption and prediction on the mounted scene (V reveals). One step per frame;
 * the deck pages between frames.
 * @param {URLSearchParams} params
 * @param {any[]} scenes
 */
export async function embedTourStep(params, scenes) {
  const name = params.get('tour') ?? '';
  const result = await resolveTour(name, scenes);
  if (!result.tour) return { name, errors: result.errors };
  const tour = result.tour;
  const asked = params.get('step') ?? '1';
  const n = /^\d{1,4}$/.test(asked) ? Math.min(tour.steps.length, Math.max(1, Number(asked))) : 1;
  const notes = n === Number(asked) ? [] : [`the tour ${quote(name)} has steps 1 to ${tour.steps.length}; showing step ${n}`];
  const step = tour.steps[n - 1];
  const rest = [...params].filter(([k]) => !['tour', 'step', 'scene'].includes(k));
  const out = new URLSearchParams([['scene', step.scene], ...step.pairs, ...rest]);
  return {
    name,
    number: n,
    params: out,
    messages: notes,
    show(host) {
      const view = stepView({ tour, store: runStore(name) });
      view.decorate(host, step);
      host.update([]); // the formulas fit the room the caption leaves
      tourKeys({ v: () => view.reveal() });
      return view;
    },
  };
}
