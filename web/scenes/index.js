// The scenes in the lecture's order. Each module's default export is
// `{ id, title, mount(root, { core, settings }) }`; `mount` returns `{ unmount(), frame() }`
// (`frame` runs one update and draw, for measuring the frame time).
import axisAngle from './axis-angle.js';
import slerp from './slerp.js';

export const SCENES = [axisAngle, slerp];
