// The Conventions scene's panels below the picture (web/scenes/conventions.js), not a scene
// declaration, so it lives here with the kit:
//  - the conventions lab: the scene's rotation as each library holds it (core.conventionsLab),
//    each card citing its documentation, and a basis change to any of the 48 signed axis
//    permutations (core.changeBasis);
//  - test files for a student's own library: language, framework, convention and seed, and a
//    download of core.exportTests' text (README, "Test files for your own library");
//  - the code beside the math: the lecture's functions in a target library, with the scene's
//    values, and the core's Rust source (core.codeBeside).
// Every number and every text comes from the core; this file only lays them out. The panels
// start closed: opening one loads their WebAssembly module, 'conventions-lab' (Cargo feature
// scene-conventions-lab), so the Conventions scene's own module stays light.
import { el, setText } from './dom.js';
import { coreOf, loadSceneCore } from './scene-modules.js';

const core = coreOf('conventions-lab');
let nextId = 0;

const LANGUAGE_NAMES = { cpp: 'C++', csharp: 'C#', hlsl: 'HLSL', glsl: 'GLSL' };
const FRAMEWORK_NAMES = { doctest: 'doctest', catch2: 'Catch2', gtest: 'GoogleTest', nunit: 'NUnit', unity: 'Unity Test Framework', function: 'a function (no framework)' };
const CONVENTION_NAMES = { vgp334: 'VGP334 course library (row vectors)', glm: 'GLM', 'system-numerics': 'System.Numerics', unity: 'UnityEngine' };

/** A labelled <select> whose options are `[value, text]`. */
function select(label, field, onchange) {
  const id = `lab-${field}-${++nextId}`;
  const element = el('select', { id, dataset: { field }, onchange });
  return { element, wrap: el('label', { for: id, class: 'export-field' }, el('span', {}, label), element) };
}

function fillOptions(selectElement, values, names) {
  const keep = selectElement.value;
  selectElement.replaceChildren(...values.map((v) => el('option', { value: v }, names[v] ?? v)));
  if (values.includes(keep)) selectElement.value = keep;
}

/** The export panel: choices from exportTargets(), a preview and a download. */
function exportPanel() {
  const targets = core.exportTargets();
  const status = el('p', { class: 'export-status', role: 'status' });
  const preview = el('pre', { class: 'export-preview', tabindex: '0', 'aria-label': 'Preview of the test file' });
  const language = select('Language', 'export-language', () => { syncChoices(); update(); });
  const framework = select('Test framework', 'export-framework', () => update());
  const convention = select('Convention', 'export-convention', () => update());
  const seedId = `lab-export-seed-${++nextId}`;
  const seed = el('input', { id: seedId, type: 'number', min: '0', max: '4294967295', step: '1', value: '1', inputmode: 'numeric', dataset: { field: 'export-seed' }, oninput: () => update() });
  fillOptions(language.element, targets.map((t) => t.language), LANGUAGE_NAMES);
  function syncChoices() {
    const t = targets.find((x) => x.language === language.element.value) ?? targets[0];
    fillOptions(framework.element, t.frameworks, FRAMEWORK_NAMES);
    fillOptions(convention.element, t.conventions, CONVENTION_NAMES);
  }
  syncChoices();
  let current = null;
  function options() {
    return { language: language.element.value, framework: framework.element.value, convention: convention.element.value, seed: Number(seed.value) };
  }
  function update() {
    try {
      current = core.exportTests(options());
      setText(preview, current.text);
      const cases = (current.text.match(/, (\d+) cases\./) ?? [])[1];
      setText(status, `${current.filename}: ${cases} cases`);
      download.disabled = false;
    } catch (e) {
      // The last good file stays in the preview; the message says what was wrong.
      setText(status, e.message);
      download.disabled = current === null;
    }
  }
  const download = el('button', { type: 'button', class: 'primary', dataset: { action: 'export-download' }, onclick: () => {
    if (!current) return;
    const url = URL.createObjectURL(new Blob([current.text], { type: 'text/plain' }));
    const a = el('a', { href: url, download: current.filename });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  } }, 'Download the test file');
  update();
  return el(
    'section',
    { class: 'export-panel', 'aria-label': 'Test files for your own library' },
    el('p', { class: 'lab-note' }, 'Pick your language, test framework and convention: the core writes a test file whose cases come from the lecture’s formulas (the i, j, k table, pq and qp, the inverse of a non-unit q, RotationAxis at 0, π and 2π, R_q or its transpose, slerp with its direction check, Euler angles). Edit the adapter at the top of the file to reach your own class; a failing case prints the formula it checks. The seed picks the random cases.'),
    el('div', { class: 'export-choices' }, language.wrap, framework.wrap, convention.wrap, el('label', { for: seedId, class: 'export-field' }, el('span', {}, 'Seed'), seed)),
    el('div', { class: 'export-actions' }, download, status),
    el('details', { class: 'export-details' }, el('summary', {}, 'Preview the file'), preview),
  );
}

function numbers(values, digits) {
  return values.map((v) => (Math.abs(v) < 0.5 * 10 ** -digits ? 0 : v).toFixed(digits)).join(', ');
}

/** The lab: one card per library for the current rotation, and the basis-change converter. */
function labPanel() {
  const cards = el('div', { class: 'lab-cards' });
  const frame = select('New frame: new x, new y, new z in the playground’s axes', 'lab-frame', () => convert());
  fillOptions(frame.element, Array.from(core.basisChanges()), {});
  frame.element.value = 'z,-x,y';
  const converted = el('p', { class: 'lab-converted', dataset: { readout: 'basis-change' } });
  let last = { q: [1, 0, 0, 0], digits: 3 };
  function convert() {
    const { q, digits } = last;
    try {
      const r = core.changeBasis(q[0], q[1], q[2], q[3], frame.element.value);
      const m = r.matrix;
      setText(
        converted,
        `M = [${numbers(m.slice(0, 3), 0)}; ${numbers(m.slice(3, 6), 0)}; ${numbers(m.slice(6, 9), 0)}], det M = ${r.determinant}${r.determinant < 0 ? ' (the handedness flips, so the vector part changes sign)' : ''}. q = (${numbers(q, digits)}) in the playground’s frame is q′ = (w, det(M) M v) = (${numbers(r.quaternion, digits)}) in the new one: q′ turns M u to M R u.`,
      );
    } catch (e) {
      setText(converted, e.message);
    }
  }
  function show(q, digits) {
    last = { q, digits };
    const rows = core.conventionsLab(q[0], q[1], q[2], q[3], digits);
    cards.replaceChildren(
      ...rows.map((row) =>
        el(
          'article',
          { class: 'lab-card', dataset: { target: row.target } },
          el('h4', {}, row.target),
          el(
            'dl',
            {},
            el('dt', {}, 'Construct'),
            el('dd', {}, el('code', {}, row.constructor)),
            el('dt', {}, 'In memory'),
            el('dd', {}, `${row.memoryOrder}: ${numbers(row.memory, digits)}`),
            el('dt', {}, 'Euler'),
            el('dd', {}, el('code', {}, row.euler)),
            el('dt', {}, 'Matrix'),
            el('dd', {}, `${row.matrixLayout}: ${numbers(row.matrix, Math.min(digits, 3))}`),
            el('dt', {}, 'Frame'),
            el('dd', {}, `${row.handedness}; axes ${row.frame} of the playground’s`),
            el('dt', {}, 'Source'),
            el('dd', { class: 'lab-source', dataset: { source: row.target } }, row.source.startsWith('https://') ? linkify(row.source) : row.source),
            row.ambiguity ? el('dt', {}, 'Unclear') : null,
            row.ambiguity ? el('dd', { class: 'lab-ambiguity' }, row.ambiguity) : null,
          ),
        ),
      ),
    );
    convert();
  }
  const element = el(
    'section',
    { class: 'lab-panel', 'aria-label': 'Conventions lab' },
    el('p', { class: 'lab-note' }, 'The playground’s frame is glTF’s: right-handed, +Y up, +Z forward. Each card converts the rotation above into that library’s frame and writes it the way the library does, with the documentation it follows; where that documentation is unclear, the card says so.'),
    cards,
    el('div', { class: 'lab-basis' }, el('h4', {}, 'Basis change (48 signed axis permutations)'), frame.wrap, converted),
  );
  return { element, show };
}

const TARGET_NAMES = { vgp334: 'VGP334 course library (C++)', glm: 'GLM (C++)', unity: 'Unity (C#)', hlsl: 'HLSL' };
const FUNCTION_NAMES = { 'rotation-axis': 'Quaternion::RotationAxis', 'rotation-quaternion': 'Matrix4::RotationQuaternion', 'hamilton-product': 'the Hamilton product', slerp: 'Slerp' };

/**
 * The code beside the math: the lecture's function in the chosen target, called with the
 * scene's values (the axis and angle, q, and v as the pure quaternion (0, v)), its result, and
 * the core's Rust source one click away.
 */
/** The Conventions scene's values as codeBeside's inputs: q as p, and v as the pure quaternion (0, v). */
const conventionsInputs = (fn, { q, axis, angle, vector }) => (fn === 'slerp' ? { axis, angle, p: [1, 0, 0, 0], q, t: 0.5 } : { axis, angle, p: q, q: [0, ...vector], t: 0.5 });

/**
 * The code beside the math, for `functions` (keys of FUNCTION_NAMES); `inputs(fn, values)` gives
 * codeBeside's `{ axis, angle, p, q, t }` from what the scene shows.
 */
function codePanel({ functions = Object.keys(FUNCTION_NAMES), inputs = conventionsInputs } = {}) {
  const target = select('Target', 'code-target', () => render());
  const fn = select('Function', 'code-function', () => render());
  fillOptions(target.element, Object.keys(TARGET_NAMES), TARGET_NAMES);
  fillOptions(fn.element, functions, FUNCTION_NAMES);
  const code = el('pre', { class: 'export-preview code-view', tabindex: '0', 'aria-label': 'The function in the chosen target' });
  const call = el('p', { class: 'code-call', dataset: { readout: 'code-call' } });
  const rustSummary = el('summary', {}, 'The core’s Rust source');
  const rust = el('pre', { class: 'export-preview', tabindex: '0', 'aria-label': 'The core’s Rust source of the function' });
  let values = null;
  function render() {
    if (!values) return;
    try {
      const view = core.codeBeside({ function: fn.element.value, target: target.element.value, ...inputs(fn.element.value, values) });
      setText(code, view.code);
      setText(call, `${view.call} → ${view.result}`);
      setText(rustSummary, `The core’s Rust source (${view.rustPath})`);
      setText(rust, view.rust);
    } catch (e) {
      setText(call, e.message);
    }
  }
  const element = el(
    'section',
    { class: 'export-panel', 'aria-label': 'The code beside the math' },
    el('p', { class: 'lab-note' }, 'The lecture’s function as the chosen library writes it, called with this scene’s values, and what it returns in that library’s order.'),
    el('div', { class: 'export-choices' }, target.wrap, fn.wrap),
    code,
    call,
    el('details', { class: 'export-details' }, rustSummary, rust),
  );
  return {
    element,
    show(v) {
      values = v;
      render();
    },
  };
}

/** The addresses in a source text as links, the rest as text. */
function linkify(text) {
  const parts = text.split(/(https:\/\/\S+)/);
  return parts.map((part) => {
    if (!part.startsWith('https://')) return part;
    const url = part.replace(/[),.']+$/, '');
    return [el('a', { href: url, rel: 'noopener', target: '_blank' }, url), part.slice(url.length)];
  });
}

/**
 * The three panels, appended below the scene's picture, closed; `show(values)` follows the
 * scene. Opening any loads the module once and fills them all.
 */
export function conventionsPanels(parent) {
  const labBox = el('details', { class: 'lab-box', dataset: { panel: 'conventions-lab' } }, el('summary', {}, 'Conventions lab: this rotation in Unity, Unreal, DirectXMath, GLM, Eigen, glTF and the course library'));
  const exportBox = el('details', { class: 'lab-box', dataset: { panel: 'export-tests' } }, el('summary', {}, 'Test files for your own library (C++, C#, HLSL, GLSL)'));
  const codeBox = el('details', { class: 'lab-box', dataset: { panel: 'code-beside' } }, el('summary', {}, 'The code beside the math: RotationAxis, RotationQuaternion, the product and slerp in your library'));
  const status = el('p', { class: 'lab-load-status', role: 'status' });
  parent.append(labBox, exportBox, codeBox, status);
  let lab = null;
  let code = null;
  let last = null;
  let loading = null;
  function open() {
    loading ??= loadSceneCore('conventions-lab').then(
      () => {
        lab = labPanel();
        code = codePanel();
        labBox.append(lab.element);
        exportBox.append(exportPanel());
        codeBox.append(code.element);
        if (last) {
          lab.show(last.q, last.digits);
          code.show(last);
        }
        setText(status, '');
      },
      (e) => {
        loading = null;
        setText(status, `The conventions lab could not load: ${e.message}`);
      },
    );
    return loading;
  }
  for (const box of [labBox, exportBox, codeBox]) box.addEventListener('toggle', () => box.open && open());
  return {
    /** `{ q, axis, angle, vector, digits }`: the scene's rotation and vector. */
    show(values) {
      last = values;
      lab?.show(values.q, values.digits);
      code?.show(values);
    },
    /** Loads the module and fills the panels (for tests and scripts). */
    open,
  };
}

/**
 * The code beside the math under another scene's picture (axis-angle, algebra, slerp): a closed
 * panel for `functions`; opening it loads the module. `show(values)` follows the scene, and
 * `inputs(fn, values)` turns its values into codeBeside's inputs.
 * @param {HTMLElement} parent
 * @param {{ functions: string[], inputs: (fn: string, values: any) => object }} options
 */
export function codeBesideBox(parent, { functions, inputs }) {
  const box = el('details', { class: 'lab-box', dataset: { panel: 'code-beside' } }, el('summary', {}, 'The code beside the math, in your library'));
  const status = el('p', { class: 'lab-load-status', role: 'status' });
  parent.append(box, status);
  let code = null;
  let last = null;
  let loading = null;
  const open = () =>
    (loading ??= loadSceneCore('conventions-lab').then(
      () => {
        code = codePanel({ functions, inputs });
        box.append(code.element);
        if (last) code.show(last);
        setText(status, '');
      },
      (e) => {
        loading = null;
        setText(status, `The code view could not load: ${e.message}`);
      },
    ));
  box.addEventListener('toggle', () => box.open && open());
  return {
    show(values) {
      last = values;
      code?.show(values);
    },
    open,
  };
}
