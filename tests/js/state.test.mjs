// Unit tests of web/lib/state.js, the link format (README, "Links"), without a browser: the
// readers of each kind of parameter, readState, versionMessage and writeState, on a small
// hand-written scene. The expected values and messages are worked out from the README's rules
// and the readers' documented messages, not by running the code.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { number, numbers, choice, text, flag, quote, readState, versionMessage, writeState, defaultState, sameState, settingsOf, settingsState, LINK_VERSION, MAX_PARAMETERS, MAX_VALUE_LENGTH } from '../../web/lib/state.js';

/** A scene as the scenes declare one: only `params` is read. */
const SCENE = {
  params: {
    t: number(0.3, { min: 0, max: 1 }),
    steps: number(10, { min: 1, max: 1000, integer: true }),
    axis: numbers(3, [1, 0, 0], { nonzero: true }),
    start: numbers(4, [0, 0, 1, 0.5], { nonzeroFirst: 3 }),
    camera: numbers(2, null),
    mode: choice(['lerp', 'slerp'], 'slerp'),
    play: flag(true),
    source: text('p q', { maxLength: 10, multiline: true }),
    name: text('z1'),
  },
};

/** The settings every scene carries, at their defaults. */
const SETTINGS_DEFAULTS = { order: 'wxyz', unit: 'rad', digits: 4, lecture: false, theme: 'system' };

/** The scene's defaults as a plain object (readState's state has no prototype). */
const DEFAULTS = { t: 0.3, steps: 10, axis: [1, 0, 0], start: [0, 0, 1, 0.5], camera: null, mode: 'slerp', play: true, source: 'p q', name: 'z1', ...SETTINGS_DEFAULTS };

const read = (link, base) => readState(SCENE, new URLSearchParams(link), base);
const plainState = (state) => ({ ...state });

test('the format is version 1, reads at most 64 parameters and values of at most 200 characters', () => {
  assert.equal(LINK_VERSION, 1);
  assert.equal(MAX_PARAMETERS, 64);
  assert.equal(MAX_VALUE_LENGTH, 200);
});

test('quote puts untrusted text in quotes, cuts it after 24 characters and hides control characters', () => {
  assert.equal(quote('abc'), '"abc"');
  assert.equal(quote('a'.repeat(24)), `"${'a'.repeat(24)}"`);
  assert.equal(quote('a'.repeat(25)), `"${'a'.repeat(24)}…"`);
  assert.equal(quote('a\u0000b\nc\u007f\u009fd'), '"a?b?c??d"');
});

test('number reads decimal and exponent forms, with spaces around them', () => {
  const t = number(0.3);
  assert.deepEqual(t.read('0.5', 't'), { value: 0.5 });
  assert.deepEqual(t.read(' 0.5 ', 't'), { value: 0.5 });
  assert.deepEqual(t.read('.5', 't'), { value: 0.5 });
  assert.deepEqual(t.read('5.', 't'), { value: 5 });
  assert.deepEqual(t.read('+2', 't'), { value: 2 });
  assert.deepEqual(t.read('-1.5E3', 't'), { value: -1500 });
  assert.deepEqual(t.read('1e-300', 't'), { value: 1e-300 });
  assert.ok(Object.is(t.read('-0', 't').value, -0), '-0 is read as negative zero');
});

test('number refuses a missing value, words, hex, NaN, Infinity and values too large for a double, with a message each', () => {
  const t = number(0.3);
  assert.deepEqual(t.read('', 't'), { error: 't: the value is missing' });
  assert.deepEqual(t.read('   ', 't'), { error: 't: the value is missing' });
  assert.deepEqual(t.read('abc', 't'), { error: 't: "abc" is not a number' });
  assert.deepEqual(t.read('0x10', 't'), { error: 't: "0x10" is not a number' });
  assert.deepEqual(t.read('1_000', 't'), { error: 't: "1_000" is not a number' });
  assert.deepEqual(t.read('1,5', 't'), { error: 't: "1,5" is not a number' });
  assert.deepEqual(t.read('NaN', 't'), { error: 't: "NaN" is not a number' });
  assert.deepEqual(t.read('Infinity', 't'), { error: 't: "Infinity" is not a number' });
  assert.deepEqual(t.read('1e400', 't'), { error: 't: "1e400" is too large' });
  assert.deepEqual(t.read('-1e309', 't'), { error: 't: "-1e309" is too large' });
});

test('number keeps min and max (inclusive) and, with integer, whole numbers only', () => {
  const t = number(0.3, { min: 0, max: 1 });
  assert.deepEqual(t.read('0', 't'), { value: 0 });
  assert.deepEqual(t.read('1', 't'), { value: 1 });
  assert.deepEqual(t.read('1.5', 't'), { error: 't: 1.5 is outside 0 to 1' });
  assert.deepEqual(t.read('-0.01', 't'), { error: 't: -0.01 is outside 0 to 1' });
  const steps = number(10, { min: 1, max: 1000, integer: true });
  assert.deepEqual(steps.read('2.5', 'steps'), { error: 'steps: "2.5" is not a whole number' });
  assert.deepEqual(steps.read('3.0', 'steps'), { value: 3 });
  assert.deepEqual(steps.read('1e3', 'steps'), { value: 1000 });
  assert.deepEqual(steps.read('1e4', 'steps'), { error: 'steps: 10000 is outside 1 to 1000' });
});

test('numbers reads exactly n comma-separated numbers, each with the number rules', () => {
  const axis = numbers(3, [1, 0, 0]);
  assert.deepEqual(axis.read('1,2,3', 'axis'), { value: [1, 2, 3] });
  assert.deepEqual(axis.read(' 1 , -2.5 , 3e-3 ', 'axis'), { value: [1, -2.5, 0.003] });
  assert.deepEqual(axis.read('1,2', 'axis'), { error: 'axis: expected 3 numbers separated by commas, got 2' });
  assert.deepEqual(axis.read('1,2,3,4', 'axis'), { error: 'axis: expected 3 numbers separated by commas, got 4' });
  assert.deepEqual(axis.read('', 'axis'), { error: 'axis: expected 3 numbers separated by commas, got 1' });
  assert.deepEqual(axis.read('1,,3', 'axis'), { error: 'axis (number 2): the value is missing' });
  assert.deepEqual(axis.read('1,x,3', 'axis'), { error: 'axis (number 2): "x" is not a number' });
  assert.deepEqual(axis.read('1,2,1e400', 'axis'), { error: 'axis (number 3): "1e400" is too large' });
});

test('numbers keeps its components between -1e6 and 1e6 by default, or its own min and max', () => {
  const axis = numbers(3, [1, 0, 0]);
  assert.deepEqual(axis.read('1e6,-1e6,0', 'axis'), { value: [1e6, -1e6, 0] });
  assert.deepEqual(axis.read('1,2,2e6', 'axis'), { error: 'axis (number 3): 2000000 is outside -1000000 to 1000000' });
  const unit = numbers(2, [0, 0], { min: -1, max: 1 });
  assert.deepEqual(unit.read('-1,1', 'p'), { value: [-1, 1] });
  assert.deepEqual(unit.read('0,1.5', 'p'), { error: 'p (number 2): 1.5 is outside -1 to 1' });
});

test('numbers with nonzero refuses all zeros (also -0); with nonzeroFirst only the axis before the angle', () => {
  const axis = numbers(3, [1, 0, 0], { nonzero: true });
  assert.deepEqual(axis.read('0,0,0', 'axis'), { error: 'axis: the value is zero, which has no direction' });
  assert.deepEqual(axis.read('-0,0,0', 'axis'), { error: 'axis: the value is zero, which has no direction' });
  assert.deepEqual(axis.read('0,0,1e-300', 'axis'), { value: [0, 0, 1e-300] });
  const start = numbers(4, [0, 0, 1, 0.5], { nonzeroFirst: 3 });
  assert.deepEqual(start.read('0,0,0,1', 'start'), { error: 'start: the axis is zero, which has no direction' });
  assert.deepEqual(start.read('0,0,1,0', 'start'), { value: [0, 0, 1, 0] }, 'a zero angle is fine');
  assert.equal(start.nonzero, true);
  assert.deepEqual(numbers(2, [0, 0]).read('0,0', 'p'), { value: [0, 0] }, 'without nonzero, zeros are fine');
});

test('choice reads one of its words (trimmed, case-sensitive) and lists at most 8 of them when refusing', () => {
  const order = choice(['wxyz', 'xyzw'], 'wxyz');
  assert.deepEqual(order.read(' xyzw ', 'order'), { value: 'xyzw' });
  assert.deepEqual(order.read('WXYZ', 'order'), { error: 'order: "WXYZ" is not one of wxyz, xyzw' });
  const nine = choice(['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h', 'i'], 'a');
  assert.deepEqual(nine.read('z', 'x'), { error: 'x: "z" is not one of a, b, c, d, e, f, g, h, …' });
  const eight = choice(['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h'], 'a');
  assert.deepEqual(eight.read('z', 'x'), { error: 'x: "z" is not one of a, b, c, d, e, f, g, h' });
});

test('text keeps the text as given, refuses control characters, and line breaks unless multiline', () => {
  const line = text('z1');
  assert.deepEqual(line.read(' a <b> & "c" ', 'name'), { value: ' a <b> & "c" ' });
  assert.deepEqual(line.read('a\tb', 'name'), { value: 'a\tb' });
  assert.deepEqual(line.read('a\nb', 'name'), { error: 'name: the text must be one line' });
  assert.deepEqual(line.read('a\rb', 'name'), { error: 'name: the text must be one line' });
  assert.deepEqual(line.read('a\u0000b', 'name'), { error: 'name: the text has control characters' });
  assert.deepEqual(line.read('a\u001bb', 'name'), { error: 'name: the text has control characters' });
  assert.deepEqual(line.read('a\u007fb', 'name'), { error: 'name: the text has control characters' });
  const source = text('p q', { multiline: true, maxLength: 2000 });
  assert.deepEqual(source.read('p q\r\n2i\n\tk', 'source'), { value: 'p q\r\n2i\n\tk' });
  assert.deepEqual(source.read('p\u0007', 'source'), { error: 'source: the text has control characters' });
  assert.equal(source.maxLength, 2000);
  assert.equal(line.maxLength, MAX_VALUE_LENGTH);
});

test('flag reads 1, 0, true and false (any case, trimmed) and refuses other words', () => {
  const play = flag(true);
  assert.deepEqual(play.read('1', 'play'), { value: true });
  assert.deepEqual(play.read('0', 'play'), { value: false });
  assert.deepEqual(play.read(' TRUE ', 'play'), { value: true });
  assert.deepEqual(play.read('False', 'play'), { value: false });
  assert.deepEqual(play.read('yes', 'play'), { error: 'play: "yes" is not 1 or 0' });
  assert.deepEqual(play.read('', 'play'), { error: 'play: "" is not 1 or 0' });
  assert.equal(play.write(true), '1');
  assert.equal(play.write(false), '0');
});

test('readState of an empty link is the defaults of the scene and of the settings, with no message', () => {
  const { state, messages, given } = read('');
  assert.deepEqual(plainState(state), DEFAULTS);
  assert.deepEqual(messages, []);
  assert.deepEqual([...given], []);
  assert.equal(Object.getPrototypeOf(state), null, 'a state without a prototype');
});

test('readState gives fresh copies of the defaults, so changing a state does not change the scene', () => {
  const first = read('').state;
  first.axis[0] = 99;
  assert.deepEqual(SCENE.params.axis.fallback, [1, 0, 0]);
  assert.deepEqual(read('').state.axis, [1, 0, 0]);
});

test('readState reads what is given and says which names were given', () => {
  const { state, messages, given } = read('t=0.5&axis=0,1,0&mode=lerp&play=0&order=xyzw&unit=deg&digits=10&lecture=1&camera=0.1,-0.2');
  assert.deepEqual(plainState(state), { ...DEFAULTS, t: 0.5, axis: [0, 1, 0], mode: 'lerp', play: false, order: 'xyzw', unit: 'deg', digits: 10, lecture: true, camera: [0.1, -0.2] });
  assert.deepEqual(messages, []);
  assert.deepEqual([...given].sort(), ['axis', 'camera', 'digits', 'lecture', 'mode', 'order', 'play', 't', 'unit']);
});

test('readState replaces a bad value by the default and says so; with a base, the value before stays', () => {
  const bad = read('t=2&digits=11&axis=0,0,0');
  assert.equal(bad.state.t, 0.3);
  assert.equal(bad.state.digits, 4);
  assert.deepEqual(bad.state.axis, [1, 0, 0]);
  assert.deepEqual(bad.messages, ['t: 2 is outside 0 to 1; the default is used', 'digits: 11 is outside 0 to 10; the default is used', 'axis: the value is zero, which has no direction; the default is used']);
  assert.deepEqual([...bad.given], []);

  const base = { ...DEFAULTS, t: 0.7, mode: 'lerp' };
  const update = read('t=x&play=0', base);
  assert.equal(update.state.t, 0.7);
  assert.equal(update.state.mode, 'lerp', 'missing names keep the base value');
  assert.equal(update.state.play, false);
  assert.deepEqual(update.messages, ['t: "x" is not a number; the value before stays']);
});

test('readState with a base that lacks some names takes the defaults for those', () => {
  const { state } = read('', { t: 0.9 });
  assert.deepEqual(plainState(state), { ...DEFAULTS, t: 0.9 });
});

test('readState ignores unknown names, __proto__ and constructor included, and leaves Object.prototype untouched', () => {
  const before = Object.getOwnPropertyNames(Object.prototype).sort();
  const { state, messages } = read('__proto__=1&constructor=2&toString=3&hasOwnProperty=4&zzz=5&t=0.5&__proto__[polluted]=1');
  assert.equal(state.t, 0.5);
  assert.deepEqual(messages, ['unknown parameter "__proto__" ignored', 'unknown parameter "constructor" ignored', 'unknown parameter "toString" ignored', 'unknown parameter "hasOwnProperty" ignored', 'unknown parameter "zzz" ignored', 'unknown parameter "__proto__[polluted]" ignored']);
  assert.deepEqual(Object.getOwnPropertyNames(Object.prototype).sort(), before);
  assert.equal({}.polluted, undefined);
  assert.equal(Object.getPrototypeOf(state), null);
  assert.equal(Object.hasOwn(state, 'constructor'), false);
  assert.equal(Object.hasOwn(state, 'toString'), false);
});

test('readState skips v, scene and origins silently: they say where a state goes', () => {
  const { state, messages, given } = read('v=1&scene=slerp&origins=https://a.example&t=0.4');
  assert.equal(state.t, 0.4);
  assert.deepEqual(messages, []);
  assert.deepEqual([...given], ['t']);
});

test('readState: when a name comes twice, the last one wins, even a bad one', () => {
  assert.equal(read('t=0.1&t=0.2').state.t, 0.2);
  const lastBad = read('t=0.1&t=bad');
  assert.equal(lastBad.state.t, 0.3);
  assert.deepEqual(lastBad.messages, ['t: "bad" is not a number; the default is used']);
  assert.equal(read('t=bad&t=0.6').messages.length, 0);
});

test('readState reads the first 64 parameters and ignores the rest with one message', () => {
  const pairs = [...Array.from({ length: MAX_PARAMETERS - 1 }, () => ['v', '1']), ['t', '0.5'], ['t', '0.9'], ['mode', 'lerp']];
  const { state, messages } = readState(SCENE, pairs);
  assert.equal(state.t, 0.5, 'the 64th parameter is read, the 65th is not');
  assert.equal(state.mode, 'slerp');
  assert.deepEqual(messages, ['the link has more than 64 parameters; the rest were ignored']);
  const exactly = readState(SCENE, [...Array.from({ length: MAX_PARAMETERS - 1 }, () => ['v', '1']), ['t', '0.5']]);
  assert.deepEqual(exactly.messages, [], 'exactly 64 parameters is fine');
});

test('readState refuses a value longer than 200 characters (or a text parameter’s own maximum)', () => {
  const ok = `0.${'1'.repeat(198)}`; // 200 characters
  assert.equal(read(`t=${ok}`).state.t, Number(ok));
  assert.deepEqual(read(`t=${ok}`).messages, []);
  const long = `${ok}1`; // 201 characters
  const { state, messages } = read(`t=${long}`);
  assert.equal(state.t, 0.3);
  assert.deepEqual(messages, ['t: the value is too long (201 characters, at most 200); the default is used']);
  const source = read(`source=${'a'.repeat(11)}`);
  assert.equal(source.state.source, 'p q');
  assert.deepEqual(source.messages, ['source: the value is too long (11 characters, at most 10); the default is used']);
  assert.equal(read(`source=${'a'.repeat(10)}`).state.source, 'aaaaaaaaaa');
  assert.deepEqual(read(`source=${'a'.repeat(11)}`, DEFAULTS).messages, ['source: the value is too long (11 characters, at most 10); the value before stays']);
});

test('readState reads an element’s attributes as well as URLSearchParams: any [name, value] pairs', () => {
  const { state } = readState(SCENE, [
    ['t', '0.25'],
    ['axis', '0,0,2'],
  ]);
  assert.equal(state.t, 0.25);
  assert.deepEqual(state.axis, [0, 0, 2]);
});

test('versionMessage: no v or v=1 is fine; a newer version and a bad one each have their message', () => {
  assert.equal(versionMessage([]), null);
  assert.equal(versionMessage([['t', '0.5']]), null);
  assert.equal(versionMessage([['v', '1']]), null);
  assert.equal(versionMessage([['v', ' 1 ']]), null);
  assert.equal(versionMessage([['v', '2']]), 'this link was made by a newer version (2) of the playground; what this version knows is shown');
  assert.equal(versionMessage([['v', '0002']]), 'this link was made by a newer version (2) of the playground; what this version knows is shown');
  assert.equal(versionMessage([['v', '0']]), 'v: 0 is not a link version; read as version 1');
  assert.equal(versionMessage([['v', 'abc']]), 'v: "abc" is not a link version; read as version 1');
  assert.equal(versionMessage([['v', '1.5']]), 'v: "1.5" is not a link version; read as version 1');
  assert.equal(versionMessage([['v', '12345']]), 'v: "12345" is not a link version; read as version 1');
  assert.equal(versionMessage([['v', '']]), 'v: "" is not a link version; read as version 1');
  assert.equal(versionMessage(new URLSearchParams('t=1&v=3')), 'this link was made by a newer version (3) of the playground; what this version knows is shown');
});

test('writeState writes v first, then the scene’s parameters in their order, then the settings; null is left out', () => {
  assert.equal(writeState(SCENE, defaultState(SCENE)), 'v=1&t=0.3&steps=10&axis=1,0,0&start=0,0,1,0.5&mode=slerp&play=1&source=p%20q&name=z1&order=wxyz&unit=rad&digits=4&lecture=0&theme=system');
  const withCamera = { ...DEFAULTS, camera: [0.5, -0.25], play: false, lecture: true };
  assert.equal(writeState(SCENE, withCamera), 'v=1&t=0.3&steps=10&axis=1,0,0&start=0,0,1,0.5&camera=0.5,-0.25&mode=slerp&play=0&source=p%20q&name=z1&order=wxyz&unit=rad&digits=4&lecture=1&theme=system');
  const { t, ...withoutT } = DEFAULTS;
  assert.ok(t === 0.3 && !/(^|&)t=/.test(writeState(SCENE, withoutT)), 'a missing value is left out');
});

test('writeState %-escapes text as URLSearchParams reads it, and leaves commas readable', () => {
  const state = { ...DEFAULTS, source: 'a&b=c,\n+ %', name: 'é#?' };
  const written = writeState(SCENE, state);
  assert.ok(written.includes('&source=a%26b%3Dc,%0A%2B%20%25&'), written);
  assert.ok(written.includes('&name=%C3%A9%23%3F&'), written);
  const back = readState(SCENE, new URLSearchParams(written)).state;
  assert.equal(back.source, 'a&b=c,\n+ %');
  assert.equal(back.name, 'é#?');
});

test('numbers are written in the shortest exact form and come back bit for bit, -0 included', () => {
  const cases = [
    [0.1 + 0.2, '0.30000000000000004'],
    [1e-300, '1e-300'],
    [5e-324, '5e-324'],
    [-0, '-0'],
    [2 ** 53 + 2, '9007199254740994'],
    [1e21, '1e+21'],
    [-1.7976931348623157e308, '-1.7976931348623157e+308'],
    [Math.PI / 3, '1.0471975511965976'],
  ];
  const t = number(0);
  for (const [value, text] of cases) {
    assert.equal(t.write(value), text);
    const back = t.read(text, 't').value;
    assert.ok(Object.is(back, value), `${text} comes back as ${back}, not ${value}`);
  }
  const q = numbers(4, [1, 0, 0, 0], { min: -Infinity, max: Infinity });
  const values = cases.slice(0, 4).map(([v]) => v);
  assert.equal(q.write(values), '0.30000000000000004,1e-300,5e-324,-0');
  assert.ok(q.read(q.write(values), 'q').value.every((v, i) => Object.is(v, values[i])));
  assert.equal(q.write(new Float64Array([0.5, -0, 1e-300, 2])), '0.5,-0,1e-300,2', 'a Float64Array is written the same');
});

test('a state written and read back is the same state, every number bit for bit', () => {
  const state = { ...DEFAULTS, t: 0.1 + 0.2, axis: [1e-300, -0, 123456.789], start: [0, 1, 0, -0], camera: [Math.PI / 7, -Math.E], steps: 999, mode: 'lerp', play: false, source: 'p q\n2i', name: 'a,b', order: 'xyzw', unit: 'deg', digits: 0, lecture: true };
  const back = readState(SCENE, new URLSearchParams(writeState(SCENE, state)));
  assert.deepEqual(back.messages, []);
  assert.ok(sameState(SCENE, state, back.state));
  for (const name of ['t', 'steps']) assert.ok(Object.is(back.state[name], state[name]), name);
  for (const name of ['axis', 'start', 'camera']) assert.ok(back.state[name].every((v, i) => Object.is(v, state[name][i])), name);
  assert.deepEqual(plainState(back.state), state);
});

test('sameState compares parameter by parameter, treating a missing value like null', () => {
  assert.ok(sameState(SCENE, DEFAULTS, { ...DEFAULTS }));
  assert.ok(!sameState(SCENE, DEFAULTS, { ...DEFAULTS, axis: [1, 0, 1e-300] }));
  assert.ok(!sameState(SCENE, DEFAULTS, { ...DEFAULTS, digits: 5 }));
  const { camera, ...noCamera } = DEFAULTS;
  assert.ok(camera === null && sameState(SCENE, DEFAULTS, noCamera));
});

test('settingsOf and settingsState translate between link names (unit) and settings.js names (angleUnit)', () => {
  assert.deepEqual(settingsOf({ ...DEFAULTS, unit: 'deg', digits: 2 }), { order: 'wxyz', angleUnit: 'deg', digits: 2, lecture: false, theme: 'system' });
  assert.deepEqual(settingsState({ order: 'xyzw', angleUnit: 'deg', digits: 0, lecture: true, theme: 'dark' }), { order: 'xyzw', unit: 'deg', digits: 0, lecture: true, theme: 'dark' });
});
