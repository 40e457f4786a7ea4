//! The axis-angle scene (`axis-angle`) for JavaScript: the shared scene class, plus the verbs
//! that are not state, aiming the axis with the sphere gizmo.

use js_sys::Array;
use wasm_bindgen::prelude::*;

use super::scene_class::scene_class;
use super::{array, js};
use crate::scenes::axis_angle::{self as scene, gizmo, AxisAngleReadouts, AxisAngleState};

scene_class! {
    /// The axis-angle scene: a cube with labelled body axes turned by
    /// `q = (cos(theta/2), v sin(theta/2))`, a point `p` and its image `q p q^-1` with the arc
    /// it sweeps, and a sphere gizmo (bottom right) that sets the axis `v`.
    ///
    /// Conventions: radians; components (w, x, y, z); matrices row by row as the lecture
    /// prints them. Example: `s.setState({ axis: [0, 0, 2], angle: Math.PI / 2 });
    /// s.readouts().q` is `[cos(pi/4), 0, 0, sin(pi/4)]`.
    AxisAngleScene(scene::AxisAngleScene) {
        state: AxisAngleStateJs = "AxisAngleState",
        patch: AxisAnglePatchJs = "Partial<AxisAngleState>",
        readouts: AxisAngleReadoutsJs = "AxisAngleReadouts",
        records: [AxisAngleState, AxisAngleReadouts],
    }
}

#[wasm_bindgen]
impl AxisAngleScene {
    /// The sphere gizmo on the canvas, `[centerX, centerY, radius]` in CSS pixels.
    pub fn gizmo(&self) -> Array {
        let g = gizmo(self.surface.view.width, self.surface.view.height);
        array(&[g.center[0], g.center[1], g.radius])
    }

    /// `true` if the canvas point `(x, y)` (CSS pixels from the top left) is on the gizmo.
    #[wasm_bindgen(js_name = gizmoContains)]
    pub fn gizmo_contains(&self, x: f64, y: f64) -> bool {
        gizmo(self.surface.view.width, self.surface.view.height).contains(x, y)
    }

    /// Points the axis at the gizmo's sphere point under the canvas point `(x, y)` (CSS
    /// pixels), seen through the camera (the state's `axis` becomes that unit vector); returns
    /// `false`, changing nothing, off the gizmo. Throws for NaN or infinite coordinates.
    #[wasm_bindgen(js_name = pointAxisAt)]
    pub fn point_axis_at(&mut self, x: f64, y: f64) -> Result<bool, JsError> {
        let v = self.surface.view;
        self.scene
            .point_axis_at(x, y, v.width, v.height)
            .map_err(js)
    }
}
