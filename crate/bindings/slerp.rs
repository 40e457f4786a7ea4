//! The interpolation scene (`slerp`) for JavaScript: the shared scene class, plus the one verb
//! that is not state, turning an orientation by a drag.

use wasm_bindgen::prelude::*;

use super::js_error;
use super::scene_class::scene_class;
use crate::scenes::slerp::{self as scene, SlerpReadouts, SlerpState, Which};

scene_class! {
    /// The interpolation scene: a start and an end orientation (axis and angle), the paths that
    /// lerp, nlerp and slerp (sin formula and power form) trace on a unit sphere, a cube at the
    /// current `t`, and a plot of the angular speed over `t`.
    ///
    /// Conventions: radians; quaternions as `[w, x, y, z]`; `t` in [0, 1].
    /// Example: `s.setState({ start: [1, 0, 0, 0], end: [1, 0, 0, Math.PI / 2], t: 0.5 });
    /// s.readouts().slerp` is `[cos(pi/8), sin(pi/8), 0, 0]`, 45 degrees about x.
    SlerpScene(scene::SlerpScene) {
        state: SlerpStateJs = "SlerpState",
        patch: SlerpPatchJs = "Partial<SlerpState>",
        readouts: SlerpReadoutsJs = "SlerpReadouts",
        records: [SlerpState, SlerpReadouts],
    }
}

#[wasm_bindgen]
impl SlerpScene {
    /// Turns `"start"` or `"end"` by `right` radians about the screen's up axis and `down`
    /// radians about its right axis (world frame, `q' = d q`; the sign of `q` is kept). The
    /// state's `start` or `end` becomes the new unit axis and angle.
    pub fn turn(&mut self, which: &str, right: f64, down: f64) -> Result<(), JsError> {
        let w = match which {
            "start" => Which::Start,
            "end" => Which::End,
            _ => {
                return Err(JsError::new(
                    "only the \"start\" or the \"end\" orientation can be turned",
                ))
            }
        };
        self.scene.turn(w, right, down).map_err(js_error)
    }
}
