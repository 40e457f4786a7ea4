//! The hypersphere scene (`hypersphere`) for JavaScript: the shared scene class, plus the verbs
//! that are not state: picking and dragging q (through the inverse stereographic projection)
//! and nudging it with the arrow keys.

use js_sys::Array;
use wasm_bindgen::prelude::*;

use super::scene_class::scene_class;
use super::{array, js};
use crate::scenes::hypersphere::{self as scene, HypersphereReadouts, HypersphereState};

scene_class! {
    /// The hypersphere scene: the unit quaternions seen in 3D by the stereographic projection
    /// from −1, `s(q) = (x, y, z)/(1 + w)`: the point q and −q, the reference spheres and the
    /// circle 1, i, −1, −i, moved by a multiplier m on the left, on the right or as the
    /// rotation m p m*, the interpolation paths and the Hopf fibres.
    ///
    /// Conventions: components (w, x, y, z); radians. Example:
    /// `s.setState({ q: [0, 1, 0, 0] }); s.readouts().s` is `[1, 0, 0]`.
    HypersphereScene(scene::HypersphereScene) {
        state: HypersphereStateJs = "HypersphereState",
        patch: HyperspherePatchJs = "Partial<HypersphereState>",
        readouts: HypersphereReadoutsJs = "HypersphereReadouts",
        records: [HypersphereState, HypersphereReadouts],
    }
}

#[wasm_bindgen]
impl HypersphereScene {
    /// q's dot on the canvas, `[x, y]` in CSS pixels, or `[]` when its image is off the picture
    /// (q near −1).
    #[wasm_bindgen(js_name = qOnScreen)]
    pub fn q_on_screen(&self) -> Array {
        let v = self.surface.view;
        match self.scene.q_on_screen(v.width, v.height) {
            Some([x, y, _]) => array(&[x, y]),
            None => Array::new(),
        }
    }

    /// `true` if the canvas point `(x, y)` (CSS pixels from the top left) is on q's dot.
    pub fn pick(&self, x: f64, y: f64) -> bool {
        let v = self.surface.view;
        self.scene.pick(x, y, v.width, v.height, v.emphasis)
    }

    /// Drags q to the canvas point `(x, y)` (CSS pixels): the 3D point under it, in the plane
    /// through q's image facing the camera, back on the hypersphere by the inverse projection.
    /// Returns `false`, changing nothing, when q's image is off the picture. Throws for NaN or
    /// infinite coordinates.
    #[wasm_bindgen(js_name = dragTo)]
    pub fn drag_to(&mut self, x: f64, y: f64) -> Result<bool, JsError> {
        let v = self.surface.view;
        self.scene.drag_to(x, y, v.width, v.height).map_err(js)
    }

    /// Moves q's image by `(dx, dy)` CSS pixels on screen, as a drag does (the arrow keys).
    pub fn nudge(&mut self, dx: f64, dy: f64) -> Result<bool, JsError> {
        let v = self.surface.view;
        self.scene.nudge(dx, dy, v.width, v.height).map_err(js)
    }
}
