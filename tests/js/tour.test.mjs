// Unit tests of web/lib/tour.js, the tour format (README, "Tours"), in node: every kind of broken
// file gets a message that names the step (from 1) and the field, and the shipped VGP334 tour
// validates against the scenes' own link readers, with the parameter names the core's
// `XScene.defaults()` gives (web/pkg, started here). The expected messages follow the README's
// rules and the link readers' documented messages (lib/state.js), written by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import * as pkg from '../../web/pkg/quaternion_playground.js';
import { SCENES } from '../../web/scenes/index.js';
import { validateTour, catalogOf, parseTourText, valueText, TOUR_FORMAT, LIMITS } from '../../web/lib/tour.js';

pkg.initSync({ module: fs.readFileSync(new URL('../../web/pkg/quaternion_playground_bg.wasm', import.meta.url)) });

/** The catalog with the names from the core (each scene class's defaults()), not the JS declarations. */
const CATALOG = catalogOf(SCENES, { names: (scene) => Object.keys(pkg[scene.coreClass].defaults()) });
const SHIPPED = JSON.parse(fs.readFileSync(new URL('../../web/tours/vgp334.json', import.meta.url), 'utf8'));

/** A small valid tour; `change(tour)` breaks it. */
function tourWith(change) {
  const tour = {
    format: TOUR_FORMAT,
    version: 1,
    title: 'Test tour',
    steps: [
      { scene: 'complex', caption: 'One', state: { z1: [1, 2] } },
      { scene: 'slerp', caption: 'Two', state: { t: 0.5, follow: 'nlerp', play: false }, lock: ['t'], highlight: ['formula:2', 'readout:Ω'] },
      { scene: 'algebra', caption: 'Three', prediction: { question: 'Which?', choices: ['a', 'b'], answer: 2 } },
    ],
  };
  change?.(tour);
  return tour;
}

/** Asserts that validation fails with exactly the given messages (in order). */
function assertErrors(data, expected, label) {
  const { tour, errors } = validateTour(data, CATALOG);
  assert.equal(tour, null, `${label}: a broken tour must not be returned`);
  assert.deepEqual(errors, expected, `${label}: the messages\n  actual:   ${JSON.stringify(errors)}\n  expected: ${JSON.stringify(expected)}`);
}

test('every scene declaration names the same parameters as its core class defaults()', () => {
  for (const scene of SCENES) {
    const core = Object.keys(pkg[scene.coreClass].defaults()).sort();
    assert.deepEqual([...scene.paramNames].sort(), core, `scene ${scene.id}`);
  }
});

test('the shipped VGP334 tour validates: at least 20 steps, at least 4 predictions, only the lecture scenes', () => {
  const { tour, errors } = validateTour(SHIPPED, CATALOG);
  assert.deepEqual(errors, []);
  assert.ok(tour.steps.length >= 20, `${tour.steps.length} steps`);
  assert.ok(tour.steps.filter((s) => s.prediction).length >= 4, 'predictions');
  const allowed = ['complex', 'algebra', 'axis-angle', 'conventions', 'slerp', 'gimbal', 'pros-cons', 'calculator'];
  for (const step of tour.steps) assert.ok(allowed.includes(step.scene), `step ${step.number}: scene ${step.scene}`);
});

test('the VGP334 tour follows the lecture: every section appears, in the lecture’s order', () => {
  // The lecture's headings in its order (VGP334 Quaternions; the gimbal lock is the first point
  // of its pros and cons).
  const sections = ['Number Sets', 'Complex Numbers', 'Imaginary Unit', 'Complex Conjugate', 'Geometric Interpretation', 'Polar Representation', 'Rotation', 'Quaternions', 'Special Products', 'Hamilton Product', 'Relation with Scalar and Vector', 'Conjugate and Norm', 'Inverse', 'Axis-Angle Rotation', 'Axis-Angle Quaternion', 'Quaternion Rotation Matrix', 'Quaternion Slerp', 'Quaternion Pros and Cons: Gimbal Lock', 'Quaternion Pros and Cons'];
  const order = SHIPPED.steps.map((s) => s.section);
  let last = -1;
  for (const section of sections) {
    const at = order.indexOf(section);
    assert.ok(at >= 0, `no step teaches "${section}"`);
    assert.ok(at > last, `"${section}" (step ${at + 1}) comes before the section before it (step ${last + 1})`);
    last = at;
  }
});

test('a step state becomes link pairs in the link format: lists joined by commas, flags as 1/0, numbers exact', () => {
  const { tour } = validateTour(tourWith(), CATALOG);
  assert.deepEqual(tour.steps[0].pairs, [['z1', '1,2']]);
  assert.deepEqual(tour.steps[1].pairs, [['t', '0.5'], ['follow', 'nlerp'], ['play', '0']]);
  assert.deepEqual(valueText(0.1 + 0.2, 't'), { text: '0.30000000000000004' });
  assert.deepEqual(valueText(-0, 't'), { text: '-0' });
  assert.deepEqual(valueText(true, 'play'), { text: '1' });
  assert.deepEqual(valueText('0,0,1,0.5', 'start'), { text: '0,0,1,0.5' });
});

test('a file that is not JSON, or not a tour object, is refused with a message', () => {
  assert.match(parseTourText('{"steps": [').error, /^the tour file is not valid JSON: /);
  assertErrors([1, 2], ['the tour file: must be a JSON object, not a list'], 'a list');
  assertErrors(null, ['the tour file: must be a JSON object, not null'], 'null');
});

test('the top fields are checked: format, version, title, steps, and no unknown field', () => {
  assertErrors(tourWith((t) => delete t.format), [`the tour file, field "format": must be "${TOUR_FORMAT}" (it is missing)`], 'no format');
  assertErrors(tourWith((t) => (t.version = 2)), ['the tour file, field "version": must be 1 (this tour was written for a newer playground)'], 'version 2');
  assertErrors(tourWith((t) => (t.title = '')), ['the tour file, field "title": is empty'], 'empty title');
  assertErrors(tourWith((t) => (t.stpes = [])), ['the tour file, field "stpes": is not a field of a tour (known: format, version, title, description, steps)'], 'a typo');
  assertErrors(tourWith((t) => (t.steps = {})), ['the tour file, field "steps": must be a list of steps, not an object'], 'steps an object');
  assertErrors(tourWith((t) => (t.steps = [])), ['the tour file, field "steps": is empty: a tour needs at least one step'], 'no steps');
});

test('a step that is not an object, or misses its scene or caption, names the step', () => {
  assertErrors(tourWith((t) => (t.steps[1] = 'slerp')), ['step 2: must be an object, not a string'], 'a string step');
  assertErrors(tourWith((t) => delete t.steps[2].scene), ['step 3, field "scene": is missing'], 'no scene');
  assertErrors(tourWith((t) => delete t.steps[0].caption), ['step 1, field "caption": is missing'], 'no caption');
  assertErrors(tourWith((t) => (t.steps[0].caption = 'x'.repeat(LIMITS.caption + 1))), [`step 1, field "caption": is too long (${LIMITS.caption + 1} characters, at most ${LIMITS.caption})`], 'a long caption');
  assertErrors(tourWith((t) => (t.steps[1].capton = 'x')), ['step 2, field "capton": is not a field of a step (known: scene, title, section, state, caption, notes, highlight, lock, prediction)'], 'a typo');
});

test('an unknown scene is refused, with the list of scenes', () => {
  assertErrors(tourWith((t) => (t.steps[1].scene = 'quaternions')), [`step 2, field "scene": there is no scene "quaternions" (the scenes: ${SCENES.map((s) => s.id).join(', ')})`], 'unknown scene');
});

test('an unknown parameter is refused, with the scene’s parameters; a display setting too', () => {
  assertErrors(tourWith((t) => (t.steps[1].state.speed = 2)), ['step 2, field "state.speed": the scene slerp has no parameter "speed" (its parameters: start, end, t, shortest, follow, traced, drag, camera, play)'], 'unknown parameter');
  assertErrors(tourWith((t) => (t.steps[0].state.__proto__x = 1)), ['step 1, field "state.__proto__x": the scene complex has no parameter "__proto__x" (its parameters: z1, z2, turns, selected, sum, difference, product, quotient, conjugate)'], 'an odd name');
  assertErrors(tourWith((t) => (t.steps[0].state.unit = 'deg')), ['step 1, field "state.unit": is a display setting, not part of a scene’s state (a tour leaves the settings to the presenter)'], 'a setting');
});

test('a bad value gets the link reader’s message: out of range, wrong count, not a choice, zero axis, not a value', () => {
  assertErrors(tourWith((t) => (t.steps[1].state.t = 1.5)), ['step 2, field "state.t": 1.5 is outside 0 to 1'], 't = 1.5');
  assertErrors(tourWith((t) => (t.steps[1].state.start = [1, 0, 0])), ['step 2, field "state.start": expected 4 numbers separated by commas, got 3'], 'three numbers');
  assertErrors(tourWith((t) => (t.steps[1].state.start = [0, 0, 0, 1])), ['step 2, field "state.start": the axis is zero, which has no direction'], 'zero axis');
  assertErrors(tourWith((t) => (t.steps[1].state.follow = 'squad')), ['step 2, field "state.follow": "squad" is not one of lerp, nlerp, slerp, slerp-power'], 'not a choice');
  assertErrors(tourWith((t) => (t.steps[1].state.t = 'half')), ['step 2, field "state.t": "half" is not a number'], 'a word');
  assertErrors(tourWith((t) => (t.steps[1].state.play = 'yes')), ['step 2, field "state.play": "yes" is not 1 or 0'], 'a flag');
  assertErrors(tourWith((t) => (t.steps[1].state.t = { v: 1 })), ['step 2, field "state.t": an object is not a value (write a number, a list of numbers, true/false or the link\'s text)'], 'an object');
  assertErrors(tourWith((t) => (t.steps[1].state.start = [1, 'a', 0, 0])), ['step 2, field "state.start": a list must hold finite numbers only'], 'a list with a word');
  assertErrors(tourWith((t) => (t.steps[1].state.start = [1, 0, 0, 1e9])), ['step 2, field "state.start": number 4: 1000000000 is outside -1000000 to 1000000'], 'a part out of range');
  assertErrors(tourWith((t) => (t.steps[0].state = [1])), ['step 1, field "state": must be an object of link parameters, not a list'], 'state a list');
});

test('lock and highlight name what the scene has', () => {
  assertErrors(tourWith((t) => (t.steps[1].lock = ['t', 'speed'])), ['step 2, field "lock[2]": the scene slerp has no control "speed" to lock (it has: start, end, t, shortest, follow, traced, drag, camera, play, reset, presets, picture)'], 'lock');
  assertErrors(tourWith((t) => (t.steps[1].lock = ['t', 't'])), ['step 2, field "lock[2]": "t" is listed twice'], 'lock twice');
  assertErrors(tourWith((t) => (t.steps[0].lock = ['play'])), ['step 1, field "lock[1]": the scene complex has no control "play" to lock (it has: z1, z2, turns, selected, sum, difference, product, quotient, conjugate, reset, presets, picture)'], 'no Play in complex');
  assertErrors(tourWith((t) => (t.steps[1].highlight = ['readout:omega'])), [`step 2, field "highlight[1]": the scene slerp has no readout "omega" (it has: ${SCENES.find((s) => s.id === 'slerp').readoutLabels.join(' | ')})`], 'a readout');
  assertErrors(tourWith((t) => (t.steps[1].highlight = ['formula:0'])), ['step 2, field "highlight[1]": formula lines count from 1'], 'formula 0');
  assertErrors(tourWith((t) => (t.steps[1].highlight = ['picture'])), ['step 2, field "highlight[1]": "picture" is not "formula", "formula:N" or "readout:LABEL"'], 'a word');
  assertErrors(tourWith((t) => (t.steps[1].highlight = 'formula')), ['step 2, field "highlight": must be a list, not a string'], 'not a list');
});

test('a prediction needs a question, 2 to 6 choices and the number of the right one', () => {
  const p = (change) => tourWith((t) => change(t.steps[2].prediction));
  assertErrors(p((x) => delete x.question), ['step 3, field "prediction.question": is missing'], 'no question');
  assertErrors(p((x) => (x.choices = ['only'])), ['step 3, field "prediction.choices": has 1 choices; a prediction has 2 to 6', 'step 3, field "prediction.answer": 2 is not the number of a choice (1 to 1)'], 'one choice');
  assertErrors(p((x) => (x.answer = 3)), ['step 3, field "prediction.answer": 3 is not the number of a choice (1 to 2)'], 'answer 3 of 2');
  assertErrors(p((x) => (x.answer = 0)), ['step 3, field "prediction.answer": 0 is not the number of a choice (1 to 2)'], 'answer 0');
  assertErrors(p((x) => delete x.answer), ['step 3, field "prediction.answer": is missing (the number of the right choice, from 1)'], 'no answer');
  assertErrors(p((x) => (x.hide = ['canvas'])), ['step 3, field "prediction.hide[1]": "canvas" is not one of picture, formula, readouts'], 'hide');
  assertErrors(p((x) => (x.choices = ['a', ''])), ['step 3, field "prediction.choices[2]": is empty'], 'an empty choice');
  assertErrors(p((x) => (x.reveal = true)), ['step 3, field "prediction.reveal": is not a field of a prediction (known: question, choices, answer, explain, hide)'], 'a typo');
  const { tour } = validateTour(tourWith(), CATALOG);
  assert.deepEqual(tour.steps[2].prediction.hide, ['picture', 'formula', 'readouts'], 'a prediction hides all three unless told');
});

test('several mistakes are all reported, each with its step, at most 20 and a count of the rest', () => {
  assertErrors(
    tourWith((t) => {
      t.steps[0].scene = 'nope';
      t.steps[1].state.t = -1;
    }),
    [`step 1, field "scene": there is no scene "nope" (the scenes: ${SCENES.map((s) => s.id).join(', ')})`, 'step 2, field "state.t": -1 is outside 0 to 1'],
    'two steps',
  );
  const many = tourWith((t) => (t.steps = Array.from({ length: 30 }, () => ({ scene: 'slerp' }))));
  const { errors } = validateTour(many, CATALOG);
  assert.equal(errors.length, 21);
  assert.equal(errors[20], '… and 10 more');
});
