//! The complex-numbers scene (`complex`) for JavaScript: the shared scene class, plus the verbs
//! that are not state: picking and dragging `z1` or `z2`, the arrow keys' nudge, "multiply `z1`
//! by `i`" and fitting the view after a drag.

use wasm_bindgen::prelude::*;

use super::js_error;
use super::scene_class::scene_class;
use crate::scenes::complex::{self as scene, ComplexReadouts, ComplexState, ComplexTerms, Point};

scene_class! {
    /// The complex plane of the lecture's first part: `z1` and `z2` as 2D vectors, their sum,
    /// difference, product, quotient and the conjugate `z1*` as arrows from the origin, and
    /// multiplication as rotation (the angles add, the lengths multiply).
    ///
    /// Points are numbered `1` (`z1`) and `2` (`z2`). Screen positions are CSS pixels from the
    /// canvas's top-left corner, y down; plane angles are radians, counter-clockwise from the
    /// positive real axis.
    /// Example: `s.setState({ z1: [1, 2], z2: [3, 4] }); s.readouts().product` is `[-5, 10]`.
    ComplexScene(scene::ComplexScene) {
        state: ComplexStateJs = "ComplexState",
        patch: ComplexPatchJs = "Partial<ComplexState>",
        readouts: ComplexReadoutsJs = "ComplexReadouts",
        records: [ComplexState, ComplexTerms, ComplexReadouts],
    }
}

fn point(which: u32) -> Result<Point, JsError> {
    Point::from_number(which)
        .ok_or_else(|| JsError::new("the point must be 1 (for z1) or 2 (for z2)"))
}

#[wasm_bindgen]
impl ComplexScene {
    /// Which point is within reach of the pointer at `(x, y)` (CSS pixels): `1` for `z1`, `2`
    /// for `z2`, `0` for none. The nearer one wins; at equal distance the selected one.
    pub fn pick(&self, x: f64, y: f64) -> u32 {
        let v = self.surface.view;
        if !(x.is_finite() && y.is_finite()) {
            return 0;
        }
        self.scene
            .pick(x, y, v.width, v.height, v.emphasis)
            .map_or(0, Point::number)
    }

    /// Moves point `which` (1 or 2) under the pointer at `(x, y)` (CSS pixels, clamped to the
    /// canvas, snapped to a tenth of the grid step) and selects it. The view stays put during a
    /// drag: call `fitView()` when it ends. Throws for another `which` or non-finite
    /// coordinates; the old state stays.
    #[wasm_bindgen(js_name = dragTo)]
    pub fn drag_to(&mut self, which: u32, x: f64, y: f64) -> Result<(), JsError> {
        let v = self.surface.view;
        self.scene
            .drag_to(point(which)?, x, y, v.width, v.height)
            .map_err(js_error)
    }

    /// Zooms so that `z1`, `z2` and every shown result are in view.
    #[wasm_bindgen(js_name = fitView)]
    pub fn fit_view(&mut self) {
        self.scene.fit_view();
    }

    /// Moves the selected point by `(dx, dy)` steps of a tenth of the grid step (right and up
    /// are positive). Throws for non-finite steps; the old state stays.
    pub fn nudge(&mut self, dx: f64, dy: f64) -> Result<(), JsError> {
        self.scene.nudge(dx, dy).map_err(js_error)
    }

    /// `z1 <- z1 i`: turns `z1` a quarter turn counter-clockwise and counts it in the state's
    /// `turns`. Twice: `i^2 = -1`, a half turn.
    #[wasm_bindgen(js_name = multiplyZ1ByI)]
    pub fn multiply_z1_by_i(&mut self) -> Result<(), JsError> {
        self.scene.multiply_z1_by_i().map_err(js_error)
    }
}
