//! Scene 5, interpolation (lerp, nlerp, slerp), as a scene class for JavaScript.

use js_sys::Array;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::surface::Surface;
use super::{array, finite_all, js, vector};
use crate::quaternion::components;
use crate::scenes::slerp::{Interpolation, Method, Which};

fn method(name: &str) -> Result<Method, JsError> {
    Method::parse(name).ok_or_else(|| {
        JsError::new(&format!(
            "unknown interpolation method \"{}\": use \"lerp\", \"nlerp\", \"slerp\" or \"slerp-power\"",
            name.chars().take(20).collect::<String>()
        ))
    })
}

fn which(name: &str) -> Result<Which, JsError> {
    match name {
        "start" => Ok(Which::Start),
        "end" => Ok(Which::End),
        _ => Err(JsError::new(
            "only the \"start\" or the \"end\" orientation can be turned",
        )),
    }
}

/// The interpolation scene: a start and an end orientation (axis and angle), the paths that
/// lerp, nlerp and slerp (sin formula and power form) trace on a unit sphere, a cube at the
/// current `t`, and a plot of the angular speed over `t`; drawn on the 2D context the page
/// passes in.
///
/// Conventions: radians; quaternions as `[w, x, y, z]` arrays; `t` in [0, 1].
/// Example: `s.setStart(1, 0, 0, 0); s.setEnd(1, 0, 0, Math.PI / 2); s.setT(0.5);
/// s.at("slerp")` is `[cos(pi/8), sin(pi/8), 0, 0]`, 45 degrees about x.
#[wasm_bindgen]
pub struct SlerpScene {
    surface: Surface,
    state: Interpolation,
}

#[wasm_bindgen]
impl SlerpScene {
    /// `new SlerpScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS pixels.
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<SlerpScene, JsError> {
        Ok(SlerpScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            state: Interpolation::default(),
        })
    }

    /// Puts every setting back (orientations, `t`, path, method, traced axis, camera).
    pub fn reset(&mut self) {
        self.state = Interpolation::default();
    }

    /// Sets the start orientation `q0 = (cos(angle/2), v sin(angle/2))`, angle in radians, the
    /// axis normalized. Throws for the zero axis or NaN; the old start stays.
    #[wasm_bindgen(js_name = setStart)]
    pub fn set_start(&mut self, x: f64, y: f64, z: f64, angle: f64) -> Result<(), JsError> {
        finite_all("the start", &["angle"], &[angle])?;
        self.state
            .set_start(vector("the start axis", x, y, z)?, angle)
            .map_err(js)
    }

    /// Sets the end orientation `q1`, as `setStart`. An angle 360 degrees more gives `-q1`.
    #[wasm_bindgen(js_name = setEnd)]
    pub fn set_end(&mut self, x: f64, y: f64, z: f64, angle: f64) -> Result<(), JsError> {
        finite_all("the end", &["angle"], &[angle])?;
        self.state
            .set_end(vector("the end axis", x, y, z)?, angle)
            .map_err(js)
    }

    /// The start as `[ax, ay, az, angle]`: the unit axis and the angle in radians.
    #[wasm_bindgen(js_name = startAxisAngle)]
    pub fn start_axis_angle(&self) -> Array {
        let s = self.state.start();
        array(&[s.axis.x, s.axis.y, s.axis.z, s.angle])
    }

    /// The end as `[ax, ay, az, angle]`.
    #[wasm_bindgen(js_name = endAxisAngle)]
    pub fn end_axis_angle(&self) -> Array {
        let s = self.state.end();
        array(&[s.axis.x, s.axis.y, s.axis.z, s.angle])
    }

    /// `q0` as `[w, x, y, z]`.
    #[wasm_bindgen(js_name = startQuaternion)]
    pub fn start_quaternion(&self) -> Array {
        array(&components(self.state.q0()))
    }

    /// `q1` as `[w, x, y, z]` (as typed, before any sign flip).
    #[wasm_bindgen(js_name = endQuaternion)]
    pub fn end_quaternion(&self) -> Array {
        array(&components(self.state.q1()))
    }

    /// The end `p1` the slerps use, `q1` or `-q1`, as `[w, x, y, z]`.
    #[wasm_bindgen(js_name = chosenEnd)]
    pub fn chosen_end(&self) -> Array {
        array(&components(self.state.chosen_end()))
    }

    /// Sets `t` (clamped to [0, 1]); throws for NaN or Infinity.
    #[wasm_bindgen(js_name = setT)]
    pub fn set_t(&mut self, t: f64) -> Result<(), JsError> {
        self.state.set_t(t).map_err(js)
    }

    /// The interpolation parameter `t` in [0, 1].
    #[wasm_bindgen(getter)]
    pub fn t(&self) -> f64 {
        self.state.t()
    }

    /// `true`: both slerps take the shortest path (flip `q1` when `q0 . q1 < 0`); `false`: the
    /// long way (flip when `q0 . q1 > 0`).
    #[wasm_bindgen(js_name = setShortest)]
    pub fn set_shortest(&mut self, shortest: bool) {
        self.state.set_shortest(shortest);
    }

    /// Which method turns the cube: `"lerp"`, `"nlerp"`, `"slerp"` or `"slerp-power"`.
    #[wasm_bindgen(js_name = setFollow)]
    pub fn set_follow(&mut self, name: &str) -> Result<(), JsError> {
        self.state.set_follow(method(name)?);
        Ok(())
    }

    /// Which body axis tip is traced on the sphere: 0 (x), 1 (y) or 2 (z).
    #[wasm_bindgen(js_name = setTraced)]
    pub fn set_traced(&mut self, axis: f64) -> Result<(), JsError> {
        if axis.fract() != 0.0
            || !(0.0..=2.0).contains(&axis)
            || !self.state.set_traced(axis as usize)
        {
            return Err(JsError::new(
                "the traced axis must be 0 (x), 1 (y) or 2 (z)",
            ));
        }
        Ok(())
    }

    /// Labels the speed plot in degrees (`true`) or radians.
    #[wasm_bindgen(js_name = setDegrees)]
    pub fn set_degrees(&mut self, degrees: bool) {
        self.state.set_degrees(degrees);
    }

    /// Orbits the camera by `d_yaw` and `d_pitch` radians (pitch kept within +-1.5).
    pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) -> Result<(), JsError> {
        self.state.orbit(d_yaw, d_pitch).map_err(js)
    }

    /// Puts the camera back where it started.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        self.state.reset_camera();
    }

    /// Turns `"start"` or `"end"` by `right` radians about the screen's up axis and `down`
    /// radians about its right axis (world frame, `q' = d q`; the sign of `q` is kept).
    pub fn turn(&mut self, which_one: &str, right: f64, down: f64) -> Result<(), JsError> {
        let w = which(which_one)?;
        self.state.turn(w, right, down).map_err(js)
    }

    /// The dot product `q0 . q1` (negative: `-q1` is nearer).
    #[wasm_bindgen(getter)]
    pub fn dot(&self) -> f64 {
        self.state.dot()
    }

    /// Whether the slerps use `-q1` in place of `q1`.
    #[wasm_bindgen(getter)]
    pub fn flipped(&self) -> bool {
        self.state.flipped()
    }

    /// `Omega = arccos(p0 . p1)` in radians, between `q0` and the chosen end; the rotation
    /// swept is `2 Omega`.
    #[wasm_bindgen(getter)]
    pub fn omega(&self) -> f64 {
        self.state.omega()
    }

    /// The weights `[sin((1-t) Omega) / sin Omega, sin(t Omega) / sin Omega]` at the current `t`.
    pub fn weights(&self) -> Array {
        let (a, b) = self.state.weights(self.state.t());
        array(&[a, b])
    }

    /// `q(t)` of the method named `name` at the current `t`, as `[w, x, y, z]`.
    pub fn at(&self, name: &str) -> Result<Array, JsError> {
        let q = self.state.at(method(name)?, self.state.t()).map_err(js)?;
        Ok(array(&components(q)))
    }

    /// `|lerp(t)|` at the current `t` (below 1 between the ends).
    #[wasm_bindgen(js_name = lerpNorm)]
    pub fn lerp_norm(&self) -> Result<f64, JsError> {
        self.state.lerp_norm(self.state.t()).map_err(js)
    }

    /// The largest component difference between slerp and `q_i (q_i^-1 q_f)^t` at the current
    /// `t` (about 1e-16).
    #[wasm_bindgen(js_name = slerpDifference)]
    pub fn slerp_difference(&self) -> Result<f64, JsError> {
        self.state.slerp_difference(self.state.t()).map_err(js)
    }

    /// The angular speed of the method `name` at the current `t`, radians of rotation per unit
    /// of `t` (finite differences); `undefined` where `q(t)` is zero.
    #[wasm_bindgen(js_name = angularSpeed)]
    pub fn angular_speed(&self, name: &str) -> Result<Option<f64>, JsError> {
        Ok(self.state.angular_speed(method(name)?, self.state.t()))
    }

    /// Advances Play by `dt` seconds (`t` sweeps back and forth, 4 s per sweep) and draws.
    pub fn frame(&mut self, dt: f64) -> Result<(), JsError> {
        self.state.advance(dt).map_err(js)?;
        self.draw()
    }

    /// Draws the current state without advancing.
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        let drawn = self.state.frame(v.width, v.height, v.emphasis);
        self.surface.paint(&drawn)
    }
}

super::surface::surface_methods!(SlerpScene);
super::surface::camera_methods!(SlerpScene, |this| this.state.camera_mut());
