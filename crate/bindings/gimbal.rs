//! The gimbal-lock scene (`gimbal`) for JavaScript: the shared scene class, plus the two verbs
//! that are not state: turning the cube by a quaternion about the lost axis, and setting the
//! pose from an axis and an angle.

use wasm_bindgen::prelude::*;

use super::scene_class::scene_class;
use super::{js_error, vector};
use crate::scenes::gimbal::{
    self as scene, GimbalReadouts, GimbalRing, GimbalState, GimbalTurn, QUATERNION_TURN,
};

scene_class! {
    /// The gimbal-lock scene: an outer, a middle and an inner ring turned by the Euler angles
    /// `(a, b, c)` of an order, with a cube in the middle.
    ///
    /// Orders are glam's names: intrinsic `"XYZ"` is `q = q_x(a) q_y(b) q_z(c)` (outer ring `a`
    /// about x, middle `b` about y carried by it, inner `c` about z carried by both); extrinsic
    /// `"XYZEx"` is `q = q_z(c) q_y(b) q_x(a)` (outer ring `c` about z). Angles in radians, kept
    /// as given in the state and used wrapped into (-pi, pi]; quaternions as `[w, x, y, z]`;
    /// right-handed, y up.
    /// Example: `s.setState({ euler: 'YXZ', angles: [Math.PI / 6, Math.PI / 2, 0] });
    /// s.readouts().lock` is `"locked"`.
    GimbalScene(scene::GimbalScene) {
        state: GimbalStateJs = "GimbalState",
        patch: GimbalPatchJs = "Partial<GimbalState>",
        readouts: GimbalReadoutsJs = "GimbalReadouts",
        records: [GimbalState, GimbalReadouts, GimbalRing, GimbalTurn],
    }
}

#[wasm_bindgen]
impl GimbalScene {
    /// Turns the cube by `angle` radians (default 10 degrees) about the lost axis with a
    /// quaternion, `q' = rotationAxis(n, angle) q`, and lets the rings follow through `toEuler`
    /// (the state's `angles` become the angles read back; the interpolation stops). The jumps of
    /// the angles are in `readouts().turn`. Throws for NaN or infinity; the pose stays.
    #[wasm_bindgen(js_name = turnByQuaternion)]
    pub fn turn_by_quaternion(&mut self, angle: Option<f64>) -> Result<(), JsError> {
        self.scene
            .turn_by_quaternion(angle.unwrap_or(QUATERNION_TURN))
            .map(|_| ())
            .map_err(js_error)
    }

    /// Sets the pose to the rotation by `angle` radians about `(x, y, z)` (normalized), in this
    /// order's Euler angles. Throws for the zero axis or NaN/infinity; the pose stays.
    #[wasm_bindgen(js_name = setAxisAngle)]
    pub fn set_axis_angle(&mut self, x: f64, y: f64, z: f64, angle: f64) -> Result<(), JsError> {
        let axis = vector("the axis", x, y, z)?;
        self.scene.set_axis_angle(axis, angle).map_err(js_error)
    }
}
