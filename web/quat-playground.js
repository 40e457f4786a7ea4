// The custom element <quat-playground>: one scene of the playground in any page, from one
// module (README, "Embedding"):
//
//   <script type="module" src="https://course.example/playground/quat-playground.js"></script>
//   <quat-playground scene="slerp" t="0.3" unit="deg"></quat-playground>
//
// The attributes are the link parameters of the scene (lib/state.js); changing one at run time
// changes that part of the scene. Several elements on a page are independent: each has its own
// shadow root, canvas, scene object in the WASM core and settings; they share only the loaded
// WASM module of their scene. Scripts may also use `element.state` (read) and `element.setState({ t: 0.5 })`.
// The attribute `compact` (or compact="1") shows the picture, the formula and the controls only.
// If the core cannot load, the element says why and how to fix it (lib/load-core.js). If this
// module itself cannot load (no CORS header on another origin), no code of ours runs: the
// element is never upgraded, and shows only what the host put inside it (README, "Embedding").
import { loadSceneCore, sceneLoadNotice } from './lib/scene-modules.js';
import { el, errorText } from './lib/dom.js';
import { createSettings } from './lib/settings.js';
import { hostScene, attributePairs, takeCompact } from './lib/host.js';
import { loadFailure } from './lib/load-core.js';
import { quote, SETTING_PARAMS } from './lib/state.js';
import { statePairs } from './lib/messages.js';
import { SCENES } from './scenes/index.js';
import { formulasTypeset } from './lib/formula.js';
import { followHidden, keepControlKeys } from './lib/deck.js';

const STYLE_URL = new URL('./style.css', import.meta.url).href;
const BASE = new URL(/* @vite-ignore */ './', import.meta.url).href;


/** Attributes that are the host page's, not link parameters. */
const HOST_ATTRIBUTE = (n) => n === 'class' || n === 'id' || n === 'style' || n === 'hidden' || n === 'slot' || n === 'part' || n === 'title' || n === 'lang' || n === 'tabindex' || n.startsWith('aria-') || n.startsWith('data-');

/** Every attribute name an element reacts to: the scene, compact and every scene's parameters. */
const OBSERVED = [...new Set(['scene', 'v', 'compact', ...Object.keys(SETTING_PARAMS), ...SCENES.flatMap((s) => s.paramNames ?? Object.keys(s.params))])];

export class QuatPlayground extends HTMLElement {
  static observedAttributes = OBSERVED;

  #host = null;
  #scene = null;
  #root = null;
  #frame = null;
  #status = null;
  #pending = null;
  #generation = 0;
  #stopFollowing = null;

  constructor() {
    super();
    const shadow = this.attachShadow({ mode: 'open' });
    this.#root = el('main', { class: 'scene-root', part: 'scene' });
    this.#status = el('p', { class: 'app-status', role: 'alert' });
    this.#frame = el('div', { class: 'qp-embed' }, this.#root, this.#status);
    shadow.append(el('link', { rel: 'stylesheet', href: STYLE_URL }), this.#frame);
    // The keys its controls use stay inside (a deck's shortcuts would act on them too: lib/deck.js).
    keepControlKeys(shadow);
  }

  connectedCallback() {
    this.#mount();
  }

  disconnectedCallback() {
    this.#generation += 1;
    this.#unmount();
  }

  attributeChangedCallback(name, before, after) {
    if (!this.isConnected || before === after) return;
    if (name === 'scene') {
      this.#mount();
      return;
    }
    if (name === 'compact') {
      const messages = this.#applyCompact();
      if (messages.length) this.#show(messages);
      return;
    }
    // Several attributes set in a row are applied together.
    this.#pending ??= new Map();
    this.#pending.set(name, after);
    queueMicrotask(() => this.#applyPending());
  }

  /** The scene's state as link parameters' values (a fresh object). */
  get state() {
    return this.#host ? this.#host.state() : null;
  }

  /** The state as link parameters: "v=1&t=0.3&...". */
  get link() {
    return this.#host ? this.#host.link() : null;
  }

  /** Changes the parameters given (`{ t: 0.5, start: [0, 0, 1, 1] }`); returns the messages. */
  setState(state) {
    const pairs = statePairs(state);
    if (!this.#host) return ['the scene has not started yet'];
    if (!pairs) return this.#show(['setState needs an object of parameters']);
    return this.#host.update(pairs);
  }

  #show(messages) {
    this.#status.textContent = messages.length ? `${messages.map((m) => m.replace(/\.$/, '')).join('; ')}.` : '';
    return messages;
  }

  /** `compact` (or compact="1") on; absent or "0" off. Returns the message for a bad value. */
  #applyCompact() {
    const value = this.getAttribute('compact');
    const { compact, messages } = takeCompact(value === null ? [] : [['compact', value]]);
    this.#frame.classList.toggle('compact', compact === true);
    return messages;
  }

  #applyPending() {
    const pending = this.#pending;
    this.#pending = null;
    if (!pending || !this.#host) return;
    const pairs = [...pending].filter(([, v]) => v !== null);
    if (pairs.length) this.#host.update(pairs);
  }

  async #mount() {
    const generation = ++this.#generation;
    this.#unmount();
    const messages = this.#applyCompact();
    const id = this.getAttribute('scene');
    let scene = SCENES.find((s) => s.id === id);
    if (!scene) {
      messages.push(id === null ? 'no scene was named (scene="..."); showing the first one' : `there is no scene ${quote(id)}; showing the first one`);
      scene = SCENES[0];
    }
    // The scene's own WebAssembly module, started once for every element of that scene.
    let coreModule;
    try {
      coreModule = await loadSceneCore(scene.id);
    } catch (err) {
      if (generation !== this.#generation || !this.isConnected) return;
      // In place of the scene: what failed, and the fix (a LoadError says both).
      this.#root.replaceChildren(loadFailure(err));
      this.dataset.failed = 'true';
      console.error(err);
      return;
    }
    if (generation !== this.#generation || !this.isConnected) return;
    const notice = sceneLoadNotice(scene.id);
    if (notice) messages.push(notice);
    this.#scene = scene;
    this.#root.dataset.scene = scene.id;
    try {
      const settings = createSettings({ persist: false });
      // Lecture-hall mode (lecture="1"): large text and thick lines inside this element only.
      // theme="light" or "dark": the element's colours, whatever the host's system says.
      settings.subscribe((s) => {
        this.#frame.classList.toggle('lecture', s.lecture);
        if (s.theme === 'system') delete this.#frame.dataset.theme;
        else this.#frame.dataset.theme = s.theme;
      });
      this.#host = hostScene(this.#root, scene, { core: coreModule, settings, share: { base: BASE } });
      this.#host.load(attributePairs(this).filter(([n]) => !HOST_ATTRIBUTE(n) && n !== 'compact'));
      // On a reveal.js slide that is not shown (hidden): no frames drawn (lib/deck.js).
      const host = this.#host;
      this.#stopFollowing = followHidden(this, (on) => host.instance.hold?.(on));
    } catch (err) {
      messages.push(`This scene could not start: ${errorText(err)}`);
      console.error(err);
    }
    this.#show(messages);
    // Ready once the formulas (KaTeX, loaded after the first frame) are typeset too.
    await formulasTypeset();
    if (generation !== this.#generation || !this.isConnected) return;
    this.dataset.ready = 'true';
    this.dispatchEvent(new CustomEvent('quat-playground-ready', { detail: { scene: scene.id } }));
  }

  #unmount() {
    delete this.dataset.failed;
    this.#stopFollowing?.();
    this.#stopFollowing = null;
    if (!this.#host) return;
    try {
      this.#host.unmount();
    } catch (err) {
      console.error(err);
    }
    this.#host = null;
    this.#root.replaceChildren();
    delete this.dataset.ready;
  }
}

if (!customElements.get('quat-playground')) customElements.define('quat-playground', QuatPlayground);
