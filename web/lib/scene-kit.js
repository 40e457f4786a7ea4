// The scene kit: what every scene repeats, written once. A scene file is a declaration,
//
//   export default defineScene({
//     id: 'slerp', title, summary, intro, canvasLabel,   // heading: the h2, if not the title
//     coreClass: 'SlerpScene',                      // the core's scene class (crate/bindings)
//     params: { t: param.number({ min: 0, max: 1 }), ... },   // how each link value is read
//     controls: [control.slider('t', { label, min, max, step }), ...],
//     presets: [['90° about x', { start: [1, 0, 0, 0], ... }, { 'data-preset': '...' }], ...],
//     readouts: [['Ω', (r, f) => f.angle(r.omega)], ...],
//     formula: (r, f, state) => ['\\Omega = ...', ...],
//     playLabels: ['Play interpolation', 'Pause interpolation'],   // optional; default Play, Pause
//   });
//
// and the kit owns the rest: the layout, the canvas and its scene class, the animation loop
// with the readout throttle, drag and arrow-key orbit, the settings, presets and Reset, field
// validation with the message beside the field, getState/setState for links, and unmount.
//
// The core owns the state: every default comes from `XScene.defaults()`, every value shown
// from `scene.state()` and `scene.readouts()`. Nothing here keeps a copy of it. The class comes
// from the scene's own WebAssembly module (lib/scene-modules.js), which the shell starts before
// it mounts the scene.
import { sceneCore } from './scene-modules.js';
import { el, errorText, setText, isFocused } from './dom.js';
import { numberField, slider, button } from './fields.js';
import { attachScene, animationLoop, onDrag, prefersReducedMotion } from './canvas.js';
import { sceneLayout, readoutRow, fitFormulas as fitBoxes } from './layout.js';
import { createFormat } from './format.js';
import { renderFormula, formulasTypeset } from './formula.js';
import { emphasis } from './settings.js';
import { number, numbers, choice, flag, text } from './state.js';

/** Radians of camera orbit per CSS pixel dragged (and 10 px per arrow key). */
export const ORBIT_PER_PIXEL = 0.01;
/** How often the readouts follow a playing animation, ms. */
export const READOUT_INTERVAL = 250;
/** The playback speeds of the speed control (and the + and − keys), times real time. */
export const SPEEDS = [0.25, 0.5, 1, 2, 4];
const KEYS = { ArrowLeft: [-10, 0], ArrowRight: [10, 0], ArrowUp: [0, -10], ArrowDown: [0, 10] };

/**
 * How each link parameter is read (lib/state.js), without its default: the kit takes the
 * default from the core. `param.numbers(4, { nonzeroFirst: 3 })`, `param.number({ min, max })`,
 * `param.choice(['x', 'y'])`, `param.flag()`, `param.text({ maxLength })`.
 */
export const param = {
  number: (opts) => number(undefined, opts),
  numbers: (n, opts) => numbers(n, undefined, opts),
  choice: (values, opts) => choice(values, undefined, opts),
  flag: (opts) => flag(undefined, opts),
  text: (opts) => text(undefined, opts),
};

/**
 * The scene's link parameters with the core's defaults as their fallbacks. Throws if the JS
 * declaration and the core's state name different parameters (so the two cannot drift).
 */
function paramsWithDefaults(spec) {
  const SceneClass = sceneCore(spec.id)[spec.coreClass];
  if (!SceneClass) throw new Error(`the core has no scene class ${spec.coreClass}`);
  const defaults = SceneClass.defaults();
  const declared = Object.keys(spec.params);
  const given = Object.keys(defaults);
  const missing = given.filter((n) => !declared.includes(n));
  const extra = declared.filter((n) => !given.includes(n));
  if (missing.length || extra.length) {
    throw new Error(`scene ${spec.id}: the JS params and ${spec.coreClass}'s state differ (not declared: ${missing.join(', ') || '-'}; not in the core: ${extra.join(', ') || '-'})`);
  }
  return Object.fromEntries(declared.map((name) => [name, { ...spec.params[name], fallback: defaults[name] }]));
}

/** The controls a declaration lists, each `{ element, show(state) }`, built by the kit. */
export const control = {
  /** A range slider for a number parameter; `digits` decimals shown; dragging pauses Play. */
  slider: (name, opts) => ({ type: 'slider', name, ...opts }),
  /** A checkbox for a flag parameter. */
  checkbox: (name, opts) => ({ type: 'checkbox', name, ...opts }),
  /** A select for a choice parameter: `options: [[value, text], ...]`. */
  select: (name, opts) => ({ type: 'select', name, ...opts }),
  /**
   * Number fields for a numbers parameter: `parts: [['x', 'axis x'], ..., ['angle', 'angle']]`
   * (each field's name is `name-part`), `angles: [3]` the indices typed in the angle unit,
   * `digits` the decimals shown (12 unless given), `prefix` the fields' name before `-part`
   * (the parameter's name unless given).
   */
  numbers: (name, opts) => ({ type: 'numbers', name, ...opts }),
  /**
   * A number field for a number parameter: `angle: true` typed in the angle unit, `digits` the
   * decimals shown (4 unless given), `pause: true` pauses Play when typed in.
   */
  number: (name, opts) => ({ type: 'number', name, ...opts }),
  /** Anything else: `build(kit)` returns `{ element, show(state, readouts) }`. */
  custom: (build) => ({ type: 'custom', build }),
};

/** @typedef {typeof import('../pkg/quaternion_playground.js')} Core */
/**
 * The names of the core's scene classes (those with a static `defaults()`).
 * @typedef {{ [K in keyof Core]: Core[K] extends { defaults(): any } ? K : never }[keyof Core]} SceneClassName
 */
/**
 * @template {SceneClassName} C
 * @typedef {InstanceType<Core[C]>} SceneOf
 */
/**
 * A scene's declaration, typed by its core class: `state` and `r` (the readouts) in the
 * callbacks have the types the core's records generate (web/pkg/quaternion_playground.d.ts).
 * @template {SceneClassName} C
 * @typedef {{
 *   id: string, title: string, heading?: string, summary?: string, intro?: string, canvasLabel?: string,
 *   coreClass: C,
 *   params: { [name in keyof ReturnType<SceneOf<C>['state']>]: any },
 *   controls?: any[],
 *   presets?: [string, Partial<ReturnType<SceneOf<C>['state']>> | ((kit: any) => Partial<ReturnType<SceneOf<C>['state']>>), any?][],
 *   readouts?: [string, (r: ReturnType<SceneOf<C>['readouts']>, f: ReturnType<typeof createFormat>, state: ReturnType<SceneOf<C>['state']>) => string][],
 *   formula?: (r: ReturnType<SceneOf<C>['readouts']>, f: ReturnType<typeof createFormat>, state: ReturnType<SceneOf<C>['state']>) => string[],
 *   drag?: false | ((kit: any, dx: number, dy: number, event?: PointerEvent) => any),
 *   dragStart?: (kit: any, event: PointerEvent) => any,
 *   setup?: (kit: any) => any,
 *   playLabels?: [string, string],
 * }} SceneSpec
 */

/**
 * Turns a declaration into the scene module the shell mounts (see scenes/index.js).
 * @template {SceneClassName} C
 * @param {SceneSpec<C>} spec
 */
export function defineScene(spec) {
  let params = null;
  return {
    id: spec.id,
    title: spec.title,
    summary: spec.summary,
    /** The names of the link parameters (known before the core is loaded). */
    paramNames: Object.keys(spec.params),
    /** For tours (lib/tour.js): the core's class name, the link readers (no defaults: those are
     *  the core's) and the readout labels. */
    coreClass: spec.coreClass,
    readers: spec.params,
    readoutLabels: (spec.readouts ?? []).map(([label]) => label),
    /** The core's defaults, the state of a new scene (`XScene.defaults()`). */
    defaults: () => sceneCore(spec.id)[spec.coreClass].defaults(),
    /** The link parameters with the core's defaults (read once, after the core is loaded). */
    get params() {
      params ??= paramsWithDefaults(spec);
      return params;
    },
    mount: (root, { settings }) => mountScene(spec, root, settings),
  };
}

function mountScene(spec, root, settings) {
  const f = createFormat(settings);
  const ui = sceneLayout(root, { title: spec.heading ?? spec.title, intro: spec.intro, canvasLabel: spec.canvasLabel });
  const SceneClass = sceneCore(spec.id)[spec.coreClass];
  const { scene, fit } = attachScene(ui, SceneClass, settings);
  const unit = () => settings.get().angleUnit;
  const followSettings = () => {
    scene.setReading(unit(), settings.get().order);
  };
  followSettings();
  const showMessage = (message) => setText(ui.message, message);
  const hasPlay = Object.hasOwn(spec.params, 'play');
  // Optional `playLabels: [play, pause]` (the gimbal scene: "Play interpolation").
  const [playText, pauseText] = spec.playLabels ?? ['Play', 'Pause'];
  const cleanups = [];
  let isPlaying = false;

  /** Applies `patch` in the core; returns the refusals (`{ name, message }`). */
  const apply = (patch) => Array.from(scene.setState(patch));
  /** A change from a control: refused values throw, so the field shows the message. */
  function change(patch, { pause = false } = {}) {
    if (pause) loop.pause();
    const refused = apply(patch);
    refresh();
    if (refused.length) throw new Error(refused.map((r) => r.message).join('; '));
    showMessage('');
  }

  const kit = { scene, settings, f, ui, change, apply, showMessage, refresh: () => refresh(), get loop() { return loop; } };
  // `before: true` puts a control above Play and Reset (a custom control may say so itself).
  const controls = (spec.controls ?? []).map((c) => ({ before: c.before, main: c.main, ...buildControl(c, kit) }));
  // `data-control`: which parameter a control sets (a tour's `lock` disables it: lib/tour-player.js).
  (spec.controls ?? []).forEach((c, i) => c.name && controls[i].element?.setAttribute('data-control', c.name));
  const extra = spec.setup?.(kit) ?? {};

  const play = hasPlay ? button(pauseText, () => loop.toggle(), { class: 'primary', 'aria-pressed': 'false', 'data-action': 'play' }) : null;
  const resetScene = () => {
    loop.pause();
    apply(SceneClass.defaults());
    if (hasPlay) apply({ play: false });
    showMessage('');
    refresh();
  };
  const reset = button('Reset', resetScene, { 'data-action': 'reset' });
  // The speed of Play (a property of the playback, not of the scene's state): 1 = real time.
  let speed = 1;
  const speedId = `kit-speed-${++nextId}`;
  const speedSelect = hasPlay
    ? el(
        'select',
        { id: speedId, dataset: { field: 'speed' }, onchange: () => setSpeed(Number(speedSelect.value)) },
        SPEEDS.map((v) => el('option', { value: String(v) }, `${v}×`)),
      )
    : null;
  if (speedSelect) speedSelect.value = '1';
  function setSpeed(value) {
    speed = SPEEDS.includes(value) ? value : 1;
    if (speedSelect) speedSelect.value = String(speed);
  }
  // On the picture (the slide): Play/Pause, the speed and the main control (`main: true`).
  const mainControls = controls.filter((c) => c.main);
  if (play) ui.stageBar.append(play, el('label', { class: 'speed', for: speedId }, 'Speed ', speedSelect));
  ui.stageBar.append(...mainControls.map((c) => c.element));
  const rest = controls.filter((c) => !c.main);
  ui.controls.append(...rest.filter((c) => c.before).map((c) => c.element), el('div', { class: 'buttons' }, reset), ...rest.filter((c) => !c.before).map((c) => c.element));
  // A preset is [label, patch (or kit => patch)], optionally with its button's data-preset
  // name or attributes as a third element (by default data-preset is the label).
  for (const [label, patch, third] of spec.presets ?? []) {
    const attrs = typeof third === 'string' ? { 'data-preset': third } : (third ?? { dataset: { preset: label } });
    ui.presets.append(
      button(
        label,
        () => {
          loop.pause();
          const refused = apply(typeof patch === 'function' ? patch(kit) : patch);
          showMessage(refused.map((r) => `${r.name}: ${r.message}`).join('; '));
          refresh();
        },
        attrs, // data-preset: how tests and tours find a preset
      ),
    );
  }

  const rows = (spec.readouts ?? []).map(([label]) => readoutRow(ui.readout, label));
  const formulaLines = [];
  let lastReadout = -Infinity;
  function refresh({ draw = true } = {}) {
    if (draw) scene.draw();
    const state = scene.state();
    const r = scene.readouts();
    for (const c of controls) c.show(state, r);
    extra.show?.(state, r);
    (spec.readouts ?? []).forEach(([, text], i) => setText(rows[i], text(r, f, state)));
    const lines = spec.formula?.(r, f, state) ?? [];
    while (formulaLines.length < lines.length) {
      const line = el('div', { class: 'formula-line' });
      ui.formula.append(line);
      formulaLines.push(line);
    }
    lines.forEach((tex, i) => renderFormula(formulaLines[i], tex));
    // While playing the numbers change 4 times a second: the fit follows when it stops.
    if (!isPlaying) fitFormulas();
  }
  /** Every formula box of the scene fits its width (layout.js). */
  const fitFormulas = () => {
    const body = ui.stage.closest('.scene-body');
    if (!body) return;
    // The slide layout (style.css) lends the stage's and the panel's parts to one grid.
    fitBoxes(Array.from(body.querySelectorAll('.formula')), { slide: getComputedStyle(ui.stage).display === 'contents' });
  };
  const formulaObserver = new ResizeObserver(() => fitFormulas());
  // A font that arrives late (KaTeX's, the math font) widens the formulas inside their boxes
  // without resizing the boxes: fit again then.
  const refit = () => fitFormulas();
  document.fonts?.addEventListener('loadingdone', refit);
  cleanups.push(() => document.fonts?.removeEventListener('loadingdone', refit));
  cleanups.push(() => formulaObserver.disconnect());

  const loop = animationLoop(
    (dt) => {
      scene.frame(dt * speed);
      const now = performance.now();
      if (now - lastReadout > READOUT_INTERVAL) {
        lastReadout = now;
        refresh({ draw: false });
      }
    },
    {
      autoplay: false,
      onError: showMessage,
      onChange: (playing) => {
        isPlaying = playing;
        if (hasPlay) {
          apply({ play: playing });
          play.textContent = playing ? pauseText : playText;
          play.setAttribute('aria-pressed', String(!playing));
        }
        if (!playing) refresh();
      },
    },
  );
  /** Plays if the core's state says so and the user allows motion. */
  function follow() {
    if (!hasPlay) return;
    const wanted = scene.state().play && !prefersReducedMotion();
    if (wanted) loop.play();
    else {
      loop.pause();
      apply({ play: false });
      play.textContent = playText;
      play.setAttribute('aria-pressed', 'true');
    }
  }

  // `drag(kit, dx, dy, event)` (the event is undefined for arrow keys); `dragStart(kit, event)`
  // on a press, returning 'state' when it changed the state.
  const move = (dx, dy, e) => (spec.drag ? spec.drag(kit, dx, dy, e) : scene.orbit(-dx * ORBIT_PER_PIXEL, dy * ORBIT_PER_PIXEL));
  const moved = (dx, dy, e) => {
    try {
      // A drag that changes the state (not only the camera) refreshes the readouts too.
      if (move(dx, dy, e) === 'state') refresh();
      else if (!loop.playing) scene.draw();
    } catch (err) {
      showMessage(errorText(err));
    }
  };
  // A picture that cannot be dragged lets a swipe scroll the page (a phone).
  ui.canvas.classList.toggle('no-drag', spec.drag === false && !spec.touch);
  if (spec.drag !== false) {
    const pressed = (e) => {
      try {
        if (spec.dragStart?.(kit, e) === 'state') refresh();
      } catch (err) {
        showMessage(errorText(err));
      }
    };
    cleanups.push(onDrag(ui.canvas, moved, { onStart: pressed }));
    const onKey = (e) => {
      const k = KEYS[e.key];
      if (!k) return;
      e.preventDefault();
      moved(k[0], k[1]);
    };
    ui.canvas.addEventListener('keydown', onKey);
    cleanups.push(() => ui.canvas.removeEventListener('keydown', onKey));
  }
  cleanups.push(
    settings.subscribe(() => {
      scene.setEmphasis(emphasis(settings.get(), fit.size.width));
      followSettings();
      refresh();
    }),
  );
  refresh();
  follow();
  for (const box of root.querySelectorAll('.formula')) formulaObserver.observe(box);
  // KaTeX loads after the first frame: fit again once it has typeset the formulas.
  formulasTypeset().then(refit, () => {});

  const instance = {
    /** One update and draw, for measuring the frame time. */
    frame: () => scene.frame(1 / 60),
    /** Whether the scene has Play; `togglePlay()` plays or pauses it (the Space key). */
    hasPlay,
    togglePlay: () => hasPlay && loop.toggle(),
    /** Holds the animation (true) without pausing it, or releases it (false): lib/deck.js. */
    hold: (on) => loop.hold(on),
    /** Reset: the core's defaults (the R key). */
    reset: resetScene,
    /** The playback speed, one of SPEEDS; `faster(±1)` steps through them (the + and − keys). */
    get speed() {
      return speed;
    },
    faster(steps) {
      setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, Math.max(0, SPEEDS.indexOf(speed) + steps))]);
      return speed;
    },
    /** The state for a link: the core's, as given. */
    getState: () => scene.state(),
    /**
     * Shows a state read from a link. A value the core refuses takes its default; returns a
     * message for each.
     */
    setState(state) {
      loop.pause();
      const refused = apply(state);
      if (refused.length) {
        const defaults = SceneClass.defaults();
        apply(Object.fromEntries(refused.map((r) => [r.name, defaults[r.name]])));
      }
      showMessage('');
      refresh();
      follow();
      return refused.map((r) => `${r.name}: ${r.message}; the default is used`);
    },
    unmount() {
      loop.destroy();
      for (const cleanup of cleanups) cleanup();
      extra.destroy?.();
      fit.destroy();
      scene.free();
    },
  };
  // What a scene's setup exposes to scripts and tests (e.g. the benchmark's last results).
  return Object.defineProperties(instance, Object.getOwnPropertyDescriptors(extra.expose ?? {}));
}

/** Numbers the ids of the kit's labelled inputs (unique on a page with several scenes). */
let nextId = 0;

/** One control of a declaration, bound to the kit: `{ element, show(state, readouts) }`. */
function buildControl(c, kit) {
  const { f, change, settings } = kit;
  const id = (name) => `kit-${name}-${++nextId}`;
  if (c.type === 'custom') return c.build(kit);
  if (c.type === 'slider') {
    const s = slider({
      label: c.label,
      name: c.name,
      min: c.min,
      max: c.max,
      step: c.step,
      value: c.min,
      format: (v) => f.number(v, c.digits ?? 2),
      onValue: (v) => {
        try {
          change({ [c.name]: v }, { pause: true });
        } catch (err) {
          kit.showMessage(errorText(err));
        }
      },
    });
    return { element: s.element, show: (state) => s.set(state[c.name]) };
  }
  if (c.type === 'checkbox') {
    const inputId = id(c.name);
    const input = el('input', { id: inputId, type: 'checkbox', dataset: { field: c.name }, onchange: () => guarded(() => change({ [c.name]: input.checked })) });
    const element = el('div', { class: `field ${c.class ?? ''}`.trim() }, el('label', { for: inputId }, input, ` ${c.label}`));
    return { element, show: (state) => (input.checked = state[c.name]) };
  }
  if (c.type === 'select') {
    const inputId = id(c.name);
    const input = el(
      'select',
      { id: inputId, dataset: { field: c.name }, onchange: () => guarded(() => change({ [c.name]: input.value })) },
      c.options.map(([v, label]) => el('option', { value: v }, label)),
    );
    const element = el('div', { class: 'field' }, el('label', { for: inputId }, c.label), input);
    return { element, show: (state) => (input.value = state[c.name]) };
  }
  if (c.type === 'numbers') {
    const angles = new Set(c.angles ?? []);
    const fields = c.parts.map(([part, label], i) =>
      numberField({
        label,
        name: `${c.prefix ?? c.name}-${part}`,
        value: 0,
        unit: angles.has(i) ? settings.get().angleUnit : '',
        onValue: (v) => {
          const value = Array.from(kit.scene.state()[c.name]);
          value[i] = angles.has(i) ? f.fromUnit(v) : v;
          change({ [c.name]: value }, { pause: c.pause });
        },
      }),
    );
    const element = el('fieldset', { class: c.class ?? 'numbers' }, el('legend', {}, c.legend), el('div', { class: 'field-row' }, fields.map((x) => x.element)));
    return {
      element,
      show(state) {
        state[c.name].forEach((v, i) => {
          const field = fields[i];
          if (angles.has(i)) {
            const unitLabel = field.element.querySelector('.unit');
            if (unitLabel) unitLabel.textContent = ` (${settings.get().angleUnit})`;
          }
          // The field being typed in keeps the text as typed.
          if (!isFocused(field.input)) field.set(angles.has(i) ? f.toUnit(v) : v, c.digits ?? 12);
        });
      },
    };
  }
  if (c.type === 'number') {
    const field = numberField({
      label: c.label,
      name: c.name,
      value: 0,
      unit: c.angle ? settings.get().angleUnit : '',
      onValue: (v) => change({ [c.name]: c.angle ? f.fromUnit(v) : v }, { pause: c.pause }),
    });
    const unitLabel = field.element.querySelector('.unit');
    return {
      element: field.element,
      show(state) {
        if (c.angle && unitLabel) unitLabel.textContent = ` (${settings.get().angleUnit})`;
        // The field being typed in keeps the text as typed.
        if (!isFocused(field.input)) field.set(c.angle ? f.toUnit(state[c.name]) : state[c.name], c.digits ?? 4);
      },
    };
  }
  throw new Error(`unknown control type ${c.type}`);

  function guarded(fn) {
    try {
      fn();
    } catch (err) {
      kit.showMessage(errorText(err));
    }
  }
}
