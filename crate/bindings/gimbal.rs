//! Scene 6, gimbal lock, as a scene class: three rings driven by Euler angles, the lock, the same
//! orientation as a quaternion, and Euler-angle interpolation beside slerp.

use glam::DVec3;
use js_sys::Array;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::surface::Surface;
use super::{array, finite_all, js, vector};
use crate::quaternion::components;
use crate::rotation::elementary;
use crate::scenes::gimbal::{default_camera, Gimbal, Lock, QUATERNION_TURN};

/// The gimbal-lock scene: an outer, a middle and an inner ring turned by the Euler angles
/// `(a, b, c)` of an order, with a cube in the middle, drawn on the 2D context the page passes in.
///
/// Orders are glam's names: intrinsic `"XYZ"` is `q = q_x(a) q_y(b) q_z(c)` (outer ring `a` about
/// x, middle `b` about y carried by it, inner `c` about z carried by both); extrinsic `"XYZEx"` is
/// `q = q_z(c) q_y(b) q_x(a)` (outer ring `c` about z). Angles in radians, kept in (-pi, pi];
/// quaternions as `[w, x, y, z]`; right-handed, y up.
#[wasm_bindgen]
pub struct GimbalScene {
    surface: Surface,
    gimbal: Gimbal,
}

fn triple(what: &str, a: f64, b: f64, c: f64) -> Result<[f64; 3], JsError> {
    finite_all(what, &["angle a", "angle b", "angle c"], &[a, b, c])?;
    Ok([a, b, c])
}

#[wasm_bindgen]
impl GimbalScene {
    /// `new GimbalScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS pixels.
    /// Starts in the order `"YXZ"` (yaw about y, pitch about x, roll about z) at a general pose.
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<GimbalScene, JsError> {
        Ok(GimbalScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            gimbal: Gimbal::default(),
        })
    }

    /// Orbits the camera by `d_yaw` and `d_pitch` radians (pitch kept within +-1.5).
    pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) -> Result<(), JsError> {
        finite_all("the orbit", &["yaw", "pitch"], &[d_yaw, d_pitch])?;
        let camera = &mut self.gimbal.camera;
        camera.yaw = (camera.yaw + d_yaw).rem_euclid(std::f64::consts::TAU);
        camera.pitch = (camera.pitch + d_pitch).clamp(-1.5, 1.5);
        Ok(())
    }

    /// Puts the camera back where it started.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        self.gimbal.camera = default_camera();
    }

    /// Everything back to the start: order YXZ, the default pose and interpolation, the camera.
    pub fn reset(&mut self) {
        self.gimbal.reset();
    }

    /// The Euler order's name, e.g. `"YXZ"` or `"XYZEx"`.
    #[wasm_bindgen(getter)]
    pub fn order(&self) -> String {
        self.gimbal.order().name()
    }

    /// Changes the order and keeps the orientation (the angles are read back with `toEuler` in
    /// the new order, so the cube stays and the rings rearrange). Throws for an unknown name;
    /// the old order stays.
    #[wasm_bindgen(js_name = setOrder)]
    pub fn set_order(&mut self, name: &str) -> Result<(), JsError> {
        self.gimbal.set_order(name).map_err(js)
    }

    /// Sets the pose's Euler angles `(a, b, c)` in radians (wrapped into (-pi, pi]) and leaves
    /// the interpolation. Throws for NaN or infinity; the old pose stays.
    #[wasm_bindgen(js_name = setAngles)]
    pub fn set_angles(&mut self, a: f64, b: f64, c: f64) -> Result<(), JsError> {
        let angles = triple("the Euler", a, b, c)?;
        self.gimbal.set_angles(angles).map_err(js)
    }

    /// `[a, b, c]`, the pose's Euler angles in radians.
    pub fn angles(&self) -> Array {
        array(&self.gimbal.angles())
    }

    /// `[w, x, y, z]`, the pose's orientation `fromEuler(order, a, b, c)`.
    pub fn orientation(&self) -> Array {
        array(&components(self.gimbal.orientation()))
    }

    /// `[a, b, c, locked]`: `toEuler` of the pose's quaternion (radians) and its gimbal-lock flag
    /// (1 or 0). At the lock the core sets the angle applied first to 0 and puts the whole turn
    /// in the other one.
    #[wasm_bindgen(js_name = anglesBack)]
    pub fn angles_back(&self) -> Result<Array, JsError> {
        let back = self.gimbal.angles_back().map_err(js)?;
        let [a, b, c] = back.angles;
        Ok(array(&[a, b, c, f64::from(u8::from(back.gimbal_lock))]))
    }

    /// `"free"`, `"near"` (within 5 degrees of the lock) or `"locked"` (`|cos b| < 1e-7` for
    /// Tait-Bryan orders, `|sin b| < 1e-7` for proper Euler orders, the core's tolerance).
    #[wasm_bindgen(getter)]
    pub fn lock(&self) -> String {
        match self.gimbal.lock() {
            Lock::Free => "free",
            Lock::Near => "near",
            Lock::Locked => "locked",
        }
        .to_string()
    }

    /// How far the pose is from the lock, radians in [0, pi/2].
    #[wasm_bindgen(js_name = lockDistance, getter)]
    pub fn lock_distance(&self) -> f64 {
        self.gimbal.lock_distance()
    }

    /// The lock test's number: `cos b` for Tait-Bryan orders, `sin b` for proper Euler orders
    /// (the pose is locked when its size is below 1e-7).
    #[wasm_bindgen(js_name = lockTest, getter)]
    pub fn lock_test(&self) -> f64 {
        self.gimbal.lock_test()
    }

    /// Nine numbers: the world axis each slider turns the cube about, for `a`, then `b`, then `c`
    /// (unit vectors). At the lock the axes of `a` and `c` are equal up to sign.
    #[wasm_bindgen(js_name = sliderAxes)]
    pub fn slider_axes(&self) -> Array {
        let axes = self.gimbal.slider_axes();
        array(&[
            axes[0].x, axes[0].y, axes[0].z, axes[1].x, axes[1].y, axes[1].z, axes[2].x, axes[2].y,
            axes[2].z,
        ])
    }

    /// Six numbers for the outer, middle and inner ring: the coordinate axis it turns about
    /// (0 = x, 1 = y, 2 = z) and the angle that drives it (0 = a, 1 = b, 2 = c), as pairs.
    pub fn rings(&self) -> Array {
        let r = self.gimbal.rings();
        let pairs: Vec<f64> = (0..3)
            .flat_map(|n| [r.axes[n] as f64, r.angle_of[n] as f64])
            .collect();
        array(&pairs)
    }

    /// Twelve numbers: the three axis-angle quaternions of the product `q = q_1 q_2 q_3` in
    /// product order (outer ring first), each `[w, x, y, z]` with `q_n = (cos(theta/2), e
    /// sin(theta/2))` for the ring's coordinate axis `e`.
    pub fn factors(&self) -> Array {
        let r = self.gimbal.rings();
        let angles = self.gimbal.angles();
        let values: Vec<f64> = (0..3)
            .flat_map(|n| components(elementary(r.axes[n], angles[r.angle_of[n]])))
            .collect();
        array(&values)
    }

    /// `[x, y, z]`: the world axis the gimbal turns about worst, `A x (F_0 B)` (perpendicular to
    /// the outer and middle ring axes). At the lock no change of the angles turns about it.
    #[wasm_bindgen(js_name = lostAxis)]
    pub fn lost_axis(&self) -> Array {
        let n = self.gimbal.lost_axis();
        array(&[n.x, n.y, n.z])
    }

    /// Turns the cube by `angle` radians (default 10 degrees) about the lost axis with a
    /// quaternion, `q' = rotationAxis(n, angle) q`, and lets the rings follow through `toEuler`.
    /// Returns `[da, db, dc]`, how far each Euler angle had to jump (radians). Throws for NaN or
    /// infinity; the pose stays.
    #[wasm_bindgen(js_name = turnByQuaternion)]
    pub fn turn_by_quaternion(&mut self, angle: Option<f64>) -> Result<Array, JsError> {
        let turn = self
            .gimbal
            .turn_by_quaternion(angle.unwrap_or(QUATERNION_TURN))
            .map_err(js)?;
        Ok(array(&turn.jumps))
    }

    /// `[x, y, z, angle, da, db, dc]` of the last quaternion turn, or an empty array once the
    /// pose was set another way.
    #[wasm_bindgen(js_name = lastTurn)]
    pub fn last_turn(&self) -> Array {
        match self.gimbal.last_turn() {
            Some(t) => array(&[
                t.axis.x, t.axis.y, t.axis.z, t.angle, t.jumps[0], t.jumps[1], t.jumps[2],
            ]),
            None => Array::new(),
        }
    }

    /// Sets the pose to the rotation by `angle` radians about `(x, y, z)` (normalized), in this
    /// order's Euler angles. Throws for the zero axis or NaN/infinity; the pose stays.
    #[wasm_bindgen(js_name = setAxisAngle)]
    pub fn set_axis_angle(&mut self, x: f64, y: f64, z: f64, angle: f64) -> Result<(), JsError> {
        let axis: DVec3 = vector("the axis", x, y, z)?;
        self.gimbal.set_axis_angle(axis, angle).map_err(js)
    }

    /// Sets the interpolation's start triple `(a, b, c)` in radians. Throws for NaN/infinity.
    #[wasm_bindgen(js_name = setStart)]
    pub fn set_start(&mut self, a: f64, b: f64, c: f64) -> Result<(), JsError> {
        let angles = triple("the start", a, b, c)?;
        self.gimbal.set_start(angles).map_err(js)
    }

    /// Sets the interpolation's end triple `(a, b, c)` in radians. Throws for NaN/infinity.
    #[wasm_bindgen(js_name = setEnd)]
    pub fn set_end(&mut self, a: f64, b: f64, c: f64) -> Result<(), JsError> {
        let angles = triple("the end", a, b, c)?;
        self.gimbal.set_end(angles).map_err(js)
    }

    /// `[a, b, c]` of the interpolation's start, radians.
    pub fn start(&self) -> Array {
        array(&self.gimbal.start())
    }

    /// `[a, b, c]` of the interpolation's end, radians.
    pub fn end(&self) -> Array {
        array(&self.gimbal.end())
    }

    /// The interpolation parameter t in [0, 1].
    #[wasm_bindgen(getter)]
    pub fn t(&self) -> f64 {
        self.gimbal.t()
    }

    /// Sets t (clamped to [0, 1]) and puts the rings at the Euler-angle interpolation
    /// `start + t (end - start)`. Throws for NaN or infinity.
    #[wasm_bindgen(js_name = setT)]
    pub fn set_t(&mut self, t: f64) -> Result<(), JsError> {
        self.gimbal.set_t(t).map_err(js)
    }

    /// Whether the pose is the interpolation at t (after `setT` or `play`).
    #[wasm_bindgen(getter)]
    pub fn interpolating(&self) -> bool {
        self.gimbal.interpolating()
    }

    /// Nine numbers at the current t: the Euler-interpolated orientation `[w, x, y, z]`, the
    /// slerped one `[w, x, y, z]`, and the rotation angle between them (radians, in [0, pi]).
    pub fn interpolation(&self) -> Result<Array, JsError> {
        let t = self.gimbal.t();
        let qe = self.gimbal.euler_orientation_at(t).map_err(js)?;
        let qs = self.gimbal.slerp_at(t).map_err(js)?;
        let gap = self.gimbal.interpolation_gap(t).map_err(js)?;
        let mut values = components(qe).to_vec();
        values.extend(components(qs));
        values.push(gap);
        Ok(array(&values))
    }

    /// Starts or stops playing the interpolation back and forth (4 s per sweep).
    #[wasm_bindgen(js_name = setPlaying)]
    pub fn set_playing(&mut self, playing: bool) {
        self.gimbal.set_playing(playing);
    }

    /// Whether the interpolation is playing.
    #[wasm_bindgen(getter)]
    pub fn playing(&self) -> bool {
        self.gimbal.playing()
    }

    /// Advances the interpolation by `dt` seconds (while playing) and draws one frame.
    pub fn frame(&mut self, dt: f64) -> Result<(), JsError> {
        self.gimbal.advance(dt).map_err(js)?;
        self.draw()
    }

    /// Draws the current state.
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        let drawn = self
            .gimbal
            .frame(v.width, v.height, v.emphasis)
            .map_err(js)?;
        self.surface.paint(&drawn)
    }
}

super::surface::surface_methods!(GimbalScene);
super::surface::camera_methods!(GimbalScene, |this| &mut this.gimbal.camera);
