//! Scene 3, axis-angle rotation, as a scene class: [`crate::scenes::axis_angle`] drawn on a
//! [`Surface`]. Getters return plain numbers and arrays, so the page's frame path creates no
//! wasm-bindgen objects.

use js_sys::Array;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::surface::Surface;
use super::{array, js, vector};
use crate::matrix::to_row_major;
use crate::quaternion::components;
use crate::scenes::axis_angle::{gizmo, AxisAngle};

/// The axis-angle scene: a cube with labelled body axes turned by
/// `q = (cos(theta/2), v sin(theta/2))`, a point `p` and its image `q p q^-1` with the arc it
/// sweeps, and a sphere gizmo (bottom right) that sets the axis `v`. Radians; components
/// (w, x, y, z); matrices row by row as the lecture prints them.
#[wasm_bindgen]
pub struct AxisAngleScene {
    surface: Surface,
    state: AxisAngle,
}

#[wasm_bindgen]
impl AxisAngleScene {
    /// `new AxisAngleScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS
    /// pixels. Starts with the axis `(1, 1, 0) / sqrt 2`, angle 0 and the point `(1, 0, 0)`.
    /// Throws for a size that is not positive.
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<AxisAngleScene, JsError> {
        Ok(AxisAngleScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            state: AxisAngle::default(),
        })
    }

    /// Sets the rotation axis `v` (any nonzero length; normalized). Throws for the zero axis or
    /// a non-finite component; the last good axis stays.
    #[wasm_bindgen(js_name = setAxis)]
    pub fn set_axis(&mut self, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        self.state
            .set_axis(vector("the axis", x, y, z)?)
            .map_err(js)
    }

    /// The unit axis `[x, y, z]`.
    pub fn axis(&self) -> Array {
        array(&self.state.axis().to_array())
    }

    /// Sets the angle theta in radians (kept in `[0, 4 pi)`: `theta + 2 pi` gives `-q`).
    /// Throws for NaN or infinity; the last good angle stays.
    #[wasm_bindgen(js_name = setAngle)]
    pub fn set_angle(&mut self, radians: f64) -> Result<(), JsError> {
        self.state.set_angle(radians).map_err(js)
    }

    /// The angle theta in radians, in `[0, 4 pi)`.
    #[wasm_bindgen(getter)]
    pub fn angle(&self) -> f64 {
        self.state.angle()
    }

    /// The angle within the current turn, `theta mod 2 pi`, radians in `[0, 2 pi)`: the same
    /// rotation as theta (and the span of the arc the point's image has swept).
    #[wasm_bindgen(getter, js_name = turnAngle)]
    pub fn turn_angle(&self) -> f64 {
        self.state.turn_angle()
    }

    /// `true` when `2 pi <= theta < 4 pi`, where `q(theta) = -q(theta - 2 pi)`.
    #[wasm_bindgen(getter, js_name = secondTurn)]
    pub fn second_turn(&self) -> bool {
        self.state.second_turn()
    }

    /// Sets the point `p` that is rotated. Throws for a non-finite component; the last good
    /// point stays.
    #[wasm_bindgen(js_name = setPoint)]
    pub fn set_point(&mut self, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        self.state
            .set_point(vector("the point", x, y, z)?)
            .map_err(js)
    }

    /// The point `p`, `[x, y, z]`.
    pub fn point(&self) -> Array {
        array(&self.state.point().to_array())
    }

    /// Sets the angular speed of Play in radians per second. Throws for NaN or infinity.
    #[wasm_bindgen(js_name = setSpeed)]
    pub fn set_speed(&mut self, radians_per_second: f64) -> Result<(), JsError> {
        self.state.set_speed(radians_per_second).map_err(js)
    }

    /// `q = (cos(theta/2), v sin(theta/2))` as `[w, x, y, z]`.
    pub fn quaternion(&self) -> Array {
        array(&components(self.state.quaternion()))
    }

    /// `q(theta + 2 pi) = -q` as `[w, x, y, z]`: the opposite quaternion, the same rotation.
    pub fn opposite(&self) -> Array {
        array(&components(self.state.opposite()))
    }

    /// The image `q p q^-1` of the point, `[x, y, z]`.
    pub fn image(&self) -> Array {
        array(&self.state.image().to_array())
    }

    /// The lecture's axis-angle matrix for `v` and theta: 16 numbers row by row.
    #[wasm_bindgen(js_name = axisAngleMatrix)]
    pub fn axis_angle_matrix(&self) -> Array {
        array(&to_row_major(self.state.axis_angle_matrix()))
    }

    /// The quaternion rotation matrix `R_q`: 16 numbers row by row.
    #[wasm_bindgen(js_name = rotationQuaternionMatrix)]
    pub fn rotation_quaternion_matrix(&self) -> Array {
        array(&to_row_major(self.state.rotation_quaternion_matrix()))
    }

    /// The largest entry of `|M(v, theta) - R_q|` (about 1e-16).
    #[wasm_bindgen(getter, js_name = largestDifference)]
    pub fn largest_difference(&self) -> f64 {
        self.state.largest_difference()
    }

    /// The axis and angle read back from `q`: `[x, y, z, theta]` with theta in `[0, pi]`.
    #[wasm_bindgen(js_name = axisAngleBack)]
    pub fn axis_angle_back(&self) -> Array {
        let (axis, angle) = self.state.axis_angle_back();
        array(&[axis.x, axis.y, axis.z, angle])
    }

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
    /// pixels), seen through the camera; returns `false`, changing nothing, off the gizmo.
    /// Throws for NaN or infinite coordinates.
    #[wasm_bindgen(js_name = pointAxisAt)]
    pub fn point_axis_at(&mut self, x: f64, y: f64) -> Result<bool, JsError> {
        let v = self.surface.view;
        self.state
            .point_axis_at(x, y, v.width, v.height)
            .map_err(js)
    }

    /// Orbits the camera by `d_yaw` and `d_pitch` radians (pitch kept within +-1.5).
    pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) -> Result<(), JsError> {
        self.state.orbit(d_yaw, d_pitch).map_err(js)
    }

    /// Reset: angle 0 and the default camera (the axis and the point stay).
    pub fn reset(&mut self) {
        self.state.reset();
    }

    /// Advances the angle by `speed * dt` (`dt` in seconds) and draws one frame.
    pub fn frame(&mut self, dt: f64) -> Result<(), JsError> {
        self.state.advance(dt).map_err(js)?;
        self.draw()
    }

    /// Draws the current state without advancing.
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        let drawn = self
            .state
            .frame(v.width, v.height, v.emphasis)
            .map_err(js)?;
        self.surface.paint(&drawn)
    }
}

super::surface::surface_methods!(AxisAngleScene);
super::surface::camera_methods!(AxisAngleScene, |this| &mut this.state.camera);
