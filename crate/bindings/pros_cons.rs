//! Scene 7, pros and cons of quaternions, as a scene class: memory of the real types, drift of
//! many small rotations in f32, and a quaternion's numbers next to their meaning.

use js_sys::Array;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::surface::Surface;
use super::{array, finite_all, js, vector};
use crate::quaternion::{components, quaternion};
use crate::renderer::{self, Viewport};
use crate::scene::Camera;
use crate::scenes::pros_cons::{
    layout_emphasis, memory_table, random_quaternion, DriftSettings, ProsCons, MAX_STEPS,
};

/// The pros-and-cons scene: memory bars, the drift plot (log-log) and a small cube of the
/// quaternion being read, drawn on the 2D context the page passes in.
///
/// All getters return plain numbers or arrays of numbers, so the page's frame path creates no
/// wasm-bindgen objects.
#[wasm_bindgen]
pub struct ProsConsScene {
    surface: Surface,
    scene: ProsCons,
}

#[wasm_bindgen]
impl ProsConsScene {
    /// `new ProsConsScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS pixels.
    /// Runs the default drift experiment (1e5 steps of 0.01 rad about (1, 2, 3)).
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<ProsConsScene, JsError> {
        Ok(ProsConsScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            scene: ProsCons::new(),
        })
    }

    /// The memory table as 12 numbers, 3 per row for Euler angles, quaternion, 3x3 matrix and
    /// 4x4 matrix: `[floats, bytes in f32, bytes in f64, ...]`, measured with
    /// `std::mem::size_of` on glam's `Vec3`, `Quat`, `Mat3`, `Mat4` and their f64 versions.
    /// Example: the quaternion row is `4, 16, 32`.
    #[wasm_bindgen(js_name = memoryTable)]
    pub fn memory_table(&self) -> Array {
        let values: Vec<f64> = memory_table()
            .iter()
            .flat_map(|r| [r.floats as f64, r.bytes_f32 as f64, r.bytes_f64 as f64])
            .collect();
        array(&values)
    }

    /// Reruns the drift experiment: `steps` (N, 1 to 1000000) rotations by `stepAngle` radians
    /// about `(ax, ay, az)` (any nonzero length), renormalizing a copy every `interval` (k >= 1)
    /// steps. Records about 100 log-spaced samples once; drawing reuses them.
    ///
    /// Throws for a zero axis, NaN or Infinity, N outside 1 to 1e6 or k = 0; the last good
    /// experiment stays.
    #[wasm_bindgen(js_name = setDrift)]
    pub fn set_drift(
        &mut self,
        steps: f64,
        step_angle: f64,
        ax: f64,
        ay: f64,
        az: f64,
        interval: f64,
    ) -> Result<(), JsError> {
        let axis = vector("the axis", ax, ay, az)?;
        finite_all(
            "the drift experiment's",
            &["number of steps N", "step angle", "interval k"],
            &[steps, step_angle, interval],
        )?;
        if !(steps.fract() == 0.0 && (1.0..=MAX_STEPS as f64).contains(&steps)) {
            return Err(JsError::new(&format!(
                "the number of steps N must be a whole number from 1 to {MAX_STEPS} (1e6), so the experiment stays fast; {steps} was given"
            )));
        }
        if !(interval.fract() == 0.0 && interval >= 1.0 && interval <= u32::MAX as f64) {
            return Err(JsError::new(&format!(
                "the renormalizing interval k must be a whole number of steps, 1 or more; {interval} was given"
            )));
        }
        self.scene
            .set_drift(DriftSettings {
                steps: steps as u32,
                step_angle,
                axis,
                interval: interval as u32,
            })
            .map_err(js)
    }

    /// Shows the renormalized curves (and reads them out in `finalErrors`), or only the plain
    /// ones. Needs no recomputation.
    #[wasm_bindgen(js_name = setRenormalize)]
    pub fn set_renormalize(&mut self, on: bool) {
        self.scene.set_renormalize(on);
    }

    /// Whether the renormalized curves are shown.
    #[wasm_bindgen(getter)]
    pub fn renormalize(&self) -> bool {
        self.scene.renormalize()
    }

    /// The errors at step N, 9 numbers:
    /// `[N, quaternion ||q| - 1|, matrix max|R R^T - I|, quaternion angle error, matrix angle
    /// error, f64 reference ||q| - 1|, quaternion ||q| - 1| without renormalizing, matrix
    /// error without renormalizing, renormalized 1 or 0]`. The first four errors are the
    /// renormalized ones when renormalizing is on, else the plain ones; angles in radians.
    #[wasm_bindgen(js_name = finalErrors)]
    pub fn final_errors(&self) -> Array {
        let s = self.scene.last();
        let on = self.scene.renormalize();
        array(&[
            s.step as f64,
            s.quaternion.pick(on),
            s.matrix.pick(on),
            s.quaternion_angle.pick(on),
            s.matrix_angle.pick(on),
            s.reference,
            s.quaternion.raw,
            s.matrix.raw,
            if on { 1.0 } else { 0.0 },
        ])
    }

    /// The recorded samples as a flat array, 10 numbers per sample: `[step, quaternion raw,
    /// quaternion renormalized, matrix raw, matrix renormalized, f64 reference, quaternion angle
    /// raw, quaternion angle renormalized, matrix angle raw, matrix angle renormalized, ...]`.
    pub fn samples(&self) -> Array {
        let values: Vec<f64> = self
            .scene
            .series()
            .samples
            .iter()
            .flat_map(|s| {
                [
                    s.step as f64,
                    s.quaternion.raw,
                    s.quaternion.renormalized,
                    s.matrix.raw,
                    s.matrix.renormalized,
                    s.reference,
                    s.quaternion_angle.raw,
                    s.quaternion_angle.renormalized,
                    s.matrix_angle.raw,
                    s.matrix_angle.renormalized,
                ]
            })
            .collect();
        array(&values)
    }

    /// Reads the quaternion `(w, x, y, z)` (any nonzero length). Throws for the zero quaternion
    /// or NaN or Infinity; the last good quaternion stays.
    #[wasm_bindgen(js_name = setQuaternion)]
    pub fn set_quaternion(&mut self, w: f64, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        finite_all("the quaternion", &["w", "x", "y", "z"], &[w, x, y, z])?;
        self.scene
            .set_quaternion(quaternion(w, x, y, z))
            .map_err(js)
    }

    /// Reads the rotation by `angle` radians about `(ax, ay, az)`, `q = (cos(theta/2),
    /// v sin(theta/2))`. Throws for the zero axis; the last good quaternion stays.
    #[wasm_bindgen(js_name = setAxisAngle)]
    pub fn set_axis_angle(&mut self, ax: f64, ay: f64, az: f64, angle: f64) -> Result<(), JsError> {
        let axis = vector("the axis", ax, ay, az)?;
        self.scene.set_axis_angle(axis, angle).map_err(js)
    }

    /// Reads the rotation of the ZYX Euler angles in radians, `q = q_z(yaw) q_y(pitch)
    /// q_x(roll)` (intrinsic). A pitch of pi/2 is the gimbal-lock pose.
    #[wasm_bindgen(js_name = setEuler)]
    pub fn set_euler(&mut self, yaw: f64, pitch: f64, roll: f64) -> Result<(), JsError> {
        self.scene.set_euler(yaw, pitch, roll).map_err(js)
    }

    /// Replaces `q` by `-q`: the same rotation, four different numbers.
    pub fn negate(&mut self) {
        self.scene.negate();
    }

    /// Reads a uniformly random unit quaternion made from `seed` (the same on every machine).
    pub fn random(&mut self, seed: u32) -> Result<(), JsError> {
        self.scene
            .set_quaternion(random_quaternion(seed))
            .map_err(js)
    }

    /// The quaternion being read and its decoding, 19 numbers: `[w, x, y, z, |q|, axis x,
    /// axis y, axis z, angle, cos(angle/2), sin(angle/2), yaw, pitch, roll, gimbal lock 1 or 0,
    /// and q / |q| as w, x, y, z]`. The axis and angle are those of `q / |q|` with the angle in [0, pi]; the
    /// Euler angles are ZYX intrinsic, radians.
    pub fn reading(&self) -> Array {
        let r = self.scene.reading();
        let [w, x, y, z] = components(r.q);
        let [uw, ux, uy, uz] = components(r.unit);
        array(&[
            w,
            x,
            y,
            z,
            r.norm,
            r.axis.x,
            r.axis.y,
            r.axis.z,
            r.angle,
            r.half_cos_sin[0],
            r.half_cos_sin[1],
            r.euler[0],
            r.euler[1],
            r.euler[2],
            if r.gimbal_lock { 1.0 } else { 0.0 },
            uw,
            ux,
            uy,
            uz,
        ])
    }

    /// Orbits the cube picture's camera by `d_yaw` and `d_pitch` radians (pitch within +-1.5).
    pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) -> Result<(), JsError> {
        finite_all("the orbit", &["yaw", "pitch"], &[d_yaw, d_pitch])?;
        let c = &mut self.scene.camera;
        c.yaw = (c.yaw + d_yaw).rem_euclid(std::f64::consts::TAU);
        c.pitch = (c.pitch + d_pitch).clamp(-1.5, 1.5);
        Ok(())
    }

    /// Puts the cube picture's camera back where it started.
    #[wasm_bindgen(js_name = resetCamera)]
    pub fn reset_camera(&mut self) {
        self.scene.camera = Camera::default();
    }

    /// Draws the cached experiment and the current quaternion (no recomputation).
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        let drawn = self.scene.frame(v.width, v.height, v.emphasis);
        // The picture chose how much of the emphasis fits (see `layout_emphasis`); the renderer
        // scales text and lines by the same amount.
        let view = Viewport {
            emphasis: layout_emphasis(v.width, v.height, v.emphasis),
            ..v
        };
        renderer::draw(&self.surface.ctx, &drawn, view)
            .map_err(|e| JsError::new(&format!("drawing on the canvas failed: {e:?}")))
    }
}

super::surface::surface_methods!(ProsConsScene);
super::surface::camera_methods!(ProsConsScene, |this| &mut this.scene.camera);
