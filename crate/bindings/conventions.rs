//! Scene 4, conventions, as a scene class: `R_q` for column vectors next to its transpose for
//! row vectors, and a right-hand-rule picture.

use js_sys::Array;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::surface::Surface;
use super::{array, finite_all, js, vector};
use crate::matrix::to_row_major;
use crate::quaternion::components;
use crate::scenes::conventions::{default_camera, Conventions};

/// The Conventions scene: a rotation (axis and angle) and a vector `v`, with `v'` computed the
/// lecture's way (`v' = R_q v`, column vectors) and a row-vector library's way
/// (`v' = v R_q^T`); drawn as a right-hand-rule picture on the 2D context the page passes in.
///
/// Conventions: radians; quaternions as `[w, x, y, z]` (the page shows them in either order);
/// matrices as 16 numbers row by row, as printed; right-handed.
/// Every getter returns plain numbers or arrays, so reading the state creates no objects to free.
#[wasm_bindgen]
pub struct ConventionsScene {
    surface: Surface,
    state: Conventions,
}

#[wasm_bindgen]
impl ConventionsScene {
    /// `new ConventionsScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS
    /// pixels. Starts at 60 degrees about (1, 2, 2) with `v = (1, 0, 0)`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<ConventionsScene, JsError> {
        Ok(ConventionsScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            state: Conventions::default(),
        })
    }

    /// Sets the rotation axis `(x, y, z)`, any nonzero length (normalized). Throws for the zero
    /// axis or a non-finite component; the old axis stays.
    #[wasm_bindgen(js_name = setAxis)]
    pub fn set_axis(&mut self, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        self.state
            .set_axis(vector("the axis", x, y, z)?)
            .map_err(js)
    }

    /// Sets the rotation angle theta in radians (positive: counter-clockwise seen from the tip
    /// of the axis). Throws for NaN or infinity; the old angle stays.
    #[wasm_bindgen(js_name = setAngle)]
    pub fn set_angle(&mut self, radians: f64) -> Result<(), JsError> {
        self.state.set_angle(radians).map_err(js)
    }

    /// Sets the vector `v = (x, y, z)`. Throws for NaN, infinity, or a vector so large that
    /// `v'` overflows; the old vector stays.
    #[wasm_bindgen(js_name = setVector)]
    pub fn set_vector(&mut self, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        self.state.set_vector(vector("v", x, y, z)?).map_err(js)
    }

    /// Back to 60 degrees about (1, 2, 2), `v = (1, 0, 0)`, and the starting camera.
    pub fn reset(&mut self) {
        self.state.reset();
    }

    /// Orbits the camera by `d_yaw` and `d_pitch` radians (pitch kept within +-1.5).
    pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) -> Result<(), JsError> {
        finite_all("the orbit", &["yaw", "pitch"], &[d_yaw, d_pitch])?;
        self.state.orbit(d_yaw, d_pitch).map_err(js)
    }

    /// Puts the camera back where it started (x right, y up, z towards the viewer).
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        self.state.camera = default_camera();
    }

    /// The rotation angle theta in radians, as set.
    #[wasm_bindgen(getter)]
    pub fn angle(&self) -> f64 {
        self.state.angle()
    }

    /// The unit rotation axis `[x, y, z]`.
    pub fn axis(&self) -> Array {
        let a = self.state.axis();
        array(&[a.x, a.y, a.z])
    }

    /// The vector `v` as `[x, y, z]`.
    pub fn vector(&self) -> Array {
        let v = self.state.vector();
        array(&[v.x, v.y, v.z])
    }

    /// `q = (cos(theta/2), a sin(theta/2))` as `[w, x, y, z]` (the lecture's order).
    pub fn quaternion(&self) -> Array {
        array(&components(self.state.quaternion()))
    }

    /// The lecture's `R_q` (column vectors, `v' = R_q v`): 16 numbers row by row.
    #[wasm_bindgen(js_name = columnMatrix)]
    pub fn column_matrix(&self) -> Array {
        array(&to_row_major(self.state.column_matrix()))
    }

    /// `R_q^T`, a row-vector library's matrix (`v' = v R_q^T`): 16 numbers row by row.
    #[wasm_bindgen(js_name = rowMatrix)]
    pub fn row_matrix(&self) -> Array {
        array(&to_row_major(self.state.row_matrix()))
    }

    /// `v' = R_q v` as `[x, y, z]`.
    #[wasm_bindgen(js_name = columnImage)]
    pub fn column_image(&self) -> Array {
        let v = self.state.column_image();
        array(&[v.x, v.y, v.z])
    }

    /// `v' = v R_q^T` as `[x, y, z]`.
    #[wasm_bindgen(js_name = rowImage)]
    pub fn row_image(&self) -> Array {
        let v = self.state.row_image();
        array(&[v.x, v.y, v.z])
    }

    /// `v' = q v q^-1` as `[x, y, z]`.
    #[wasm_bindgen(js_name = quaternionImage)]
    pub fn quaternion_image(&self) -> Array {
        let v = self.state.quaternion_image();
        array(&[v.x, v.y, v.z])
    }

    /// The largest component of `|R_q v - v R_q^T|` (0 up to rounding).
    #[wasm_bindgen(getter)]
    pub fn difference(&self) -> f64 {
        self.state.difference()
    }

    /// The factor `v` and `v'` are drawn at to fit the picture (1 when they fit as they are).
    #[wasm_bindgen(getter, js_name = drawnScale)]
    pub fn drawn_scale(&self) -> f64 {
        self.state.drawn_scale()
    }

    /// Draws the current state.
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        let drawn = self.state.frame(v.width, v.height, v.emphasis);
        self.surface.paint(&drawn)
    }
}

super::surface::surface_methods!(ConventionsScene);
super::surface::camera_methods!(ConventionsScene, |this| &mut this.state.camera);
