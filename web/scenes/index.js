// The scenes in the lecture's order. Each module's default export is
// `{ id, title, mount(root, { core, settings }) }`; `mount` returns `{ unmount(), frame() }`
// (`frame` runs one update and draw, for measuring the frame time).
import complex from './complex.js';
import algebra from './algebra.js';
import axisAngle from './axis-angle.js';
import hypersphere from './hypersphere.js';
import conventions from './conventions.js';
import slerp from './slerp.js';
import gimbal from './gimbal.js';
import prosCons from './pros-cons.js';
import calculator from './calculator.js';
import benchmark from './benchmark.js';

// After the lecture's seven: the calculator, a tool for every part of it, then the benchmark.
// The hypersphere comes right after axis-angle: its picture reads q = (cos θ/2, a sin θ/2) as the
// point tan(θ/4)·a, and multiplication as motion, so it is where "a quaternion is a rotation"
// is seen; the interpolation paths it can show look ahead to the slerp scene.
export const SCENES = [complex, algebra, axisAngle, hypersphere, conventions, slerp, gimbal, prosCons, calculator, benchmark];
