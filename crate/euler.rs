//! Euler angles: three elementary rotations about coordinate axes, in the 24 orders that glam's
//! `EulerRot` names, converted to and from quaternions, with gimbal-lock detection.
//!
//! Naming follows glam: `"XYZ"` is intrinsic, each rotation about the axes of the already
//! rotated body, so `from_euler("XYZ", a, b, c) = Rx(a) Ry(b) Rz(c)`. `"XYZEx"` is extrinsic,
//! each rotation about the fixed world axes in the order written, so it is `Rz(c) Ry(b) Rx(a)`.
//! Orders with three different axes (XYZ, ZYX, ...) are Tait-Bryan angles (yaw, pitch, roll);
//! orders whose first and last axis agree (XYX, ZXZ, ...) are proper Euler angles.
//! Angles in radians; right-handed; column vectors.

use glam::{DQuat, EulerRot};

use crate::error::{finite, MathError, MathResult};
use crate::matrix::to_rows;
use crate::quaternion::hamilton_product;
use crate::rotation::{elementary, rotation_quaternion};

/// How close to gimbal lock a decomposition counts as locked: `|cos(middle)|` for Tait-Bryan
/// orders, `|sin(middle)|` for proper Euler orders, below this value.
pub const GIMBAL_LOCK_TOLERANCE: f64 = 1e-7;

/// One of the 24 Euler orders: three axes (0 = x, 1 = y, 2 = z) and intrinsic or extrinsic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EulerOrder {
    /// The axes in the order they are named, e.g. `[0, 1, 2]` for `"XYZ"` and `"XYZEx"`.
    pub axes: [usize; 3],
    /// `true` for the `...Ex` orders (rotations about the fixed world axes).
    pub extrinsic: bool,
}

/// All 24 order names, as glam's `EulerRot` spells them.
pub const ORDER_NAMES: [&str; 24] = [
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "XYZEx",
    "XZYEx", "YXZEx", "YZXEx", "ZXYEx", "ZYXEx", "XYXEx", "XZXEx", "YXYEx", "YZYEx", "ZXZEx",
    "ZYZEx",
];

impl EulerOrder {
    /// Parses a name such as `"XYZ"`, `"ZXZ"` or `"YXZEx"` (exactly glam's `EulerRot` names).
    ///
    /// Errors: any other text gives [`MathError::UnknownEulerOrder`].
    pub fn parse(name: &str) -> MathResult<EulerOrder> {
        let unknown = || MathError::UnknownEulerOrder {
            given: name.chars().take(40).collect(),
        };
        if !ORDER_NAMES.contains(&name) {
            return Err(unknown());
        }
        let (letters, extrinsic) = match name.strip_suffix("Ex") {
            Some(letters) => (letters, true),
            None => (name, false),
        };
        let mut axes = [0; 3];
        for (slot, letter) in axes.iter_mut().zip(letters.chars()) {
            *slot = match letter {
                'X' => 0,
                'Y' => 1,
                _ => 2,
            };
        }
        Ok(EulerOrder { axes, extrinsic })
    }

    /// The name, e.g. `"XYZEx"`.
    pub fn name(self) -> String {
        let mut name: String = self.axes.iter().map(|a| ['X', 'Y', 'Z'][*a]).collect();
        if self.extrinsic {
            name.push_str("Ex");
        }
        name
    }

    /// Proper Euler angles (first axis = last axis) rather than Tait-Bryan.
    pub fn is_proper(self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The same order as glam's enum, for comparing with glam in tests.
    pub fn to_glam(self) -> EulerRot {
        use EulerRot::*;
        const ALL: [EulerRot; 24] = [
            XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ, XYZEx, XZYEx, YXZEx, YZXEx,
            ZXYEx, ZYXEx, XYXEx, XZXEx, YXYEx, YZYEx, ZXZEx, ZYZEx,
        ];
        let name = self.name();
        let index = ORDER_NAMES.iter().position(|n| *n == name).unwrap_or(0);
        ALL[index]
    }

    /// The intrinsic order that gives the same rotation with the angles reversed:
    /// extrinsic `XYZEx (a, b, c)` is intrinsic `ZYX (c, b, a)`.
    fn as_intrinsic(self) -> EulerOrder {
        if self.extrinsic {
            let [i, j, k] = self.axes;
            EulerOrder {
                axes: [k, j, i],
                extrinsic: false,
            }
        } else {
            self
        }
    }
}

/// The quaternion of the Euler angles `(a, b, c)` in radians, in `order`.
///
/// Intrinsic `"XYZ"`: `q = q_x(a) q_y(b) q_z(c)` (Hamilton products of the three axis-angle
/// quaternions, so the rotation matrix is `Rx(a) Ry(b) Rz(c)`). Extrinsic `"XYZEx"`:
/// `q = q_z(c) q_y(b) q_x(a)`. The result is a unit quaternion.
/// Errors: a non-finite angle gives [`MathError::NotFinite`].
/// Example: `from_euler(ZYX, pi/2, pi/2, 0) = (1/2, -1/2, 1/2, 1/2)`.
pub fn from_euler(order: EulerOrder, a: f64, b: f64, c: f64) -> MathResult<DQuat> {
    finite("the first Euler angle", a)?;
    finite("the second Euler angle", b)?;
    finite("the third Euler angle", c)?;
    let [i, j, k] = order.axes;
    let (qi, qj, qk) = (elementary(i, a), elementary(j, b), elementary(k, c));
    Ok(if order.extrinsic {
        hamilton_product(hamilton_product(qk, qj), qi)
    } else {
        hamilton_product(hamilton_product(qi, qj), qk)
    })
}

/// Euler angles `[a, b, c]` of a rotation, and whether it is at gimbal lock.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerAngles {
    /// The three angles in radians, in the order's sequence.
    pub angles: [f64; 3],
    /// `true` when the middle rotation lines the first and last axes up (Tait-Bryan: middle angle
    /// +-pi/2; proper: 0 or pi), so only their sum or difference is determined.
    pub gimbal_lock: bool,
}

/// The Euler angles of the rotation `q` in `order`: the inverse of [`from_euler`] up to the
/// usual ambiguity, read off `R_q`.
///
/// Ranges: the first and last angles in (-pi, pi]; the middle angle in [-pi/2, pi/2] for the
/// Tait-Bryan orders and in [0, pi] for the proper Euler orders.
/// Gimbal lock (see [`GIMBAL_LOCK_TOLERANCE`]): the first and last axes coincide and only their
/// combined angle is determined. Then this sets the angle that is applied first to a vector to 0
/// (the last angle for intrinsic orders, the first for extrinsic ones) and puts the whole turn in
/// the other, and reports `gimbal_lock: true`; `from_euler` of the result is still `q`.
/// Errors: `q = 0` gives [`MathError::ZeroQuaternion`].
pub fn to_euler(q: DQuat, order: EulerOrder) -> MathResult<EulerAngles> {
    let m = to_rows(rotation_quaternion(q)?);
    let intrinsic = order.as_intrinsic();
    let [i, j, k0] = intrinsic.axes;
    let k = if intrinsic.is_proper() { 3 - i - j } else { k0 };
    // +1 when (i, j, k) is a cyclic order of (x, y, z), -1 otherwise.
    let e = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
    let (a, b, c, gimbal_lock);
    if intrinsic.is_proper() {
        let sb = m[i][j].hypot(m[i][k]);
        b = sb.atan2(m[i][i]);
        gimbal_lock = sb < GIMBAL_LOCK_TOLERANCE;
        if gimbal_lock {
            c = 0.0;
            a = (e * m[k][j]).atan2(m[j][j]);
        } else {
            c = m[i][j].atan2(e * m[i][k]);
            a = m[j][i].atan2(-e * m[k][i]);
        }
    } else {
        let cb = m[i][i].hypot(m[i][j]);
        b = (e * m[i][k]).atan2(cb);
        gimbal_lock = cb < GIMBAL_LOCK_TOLERANCE;
        if gimbal_lock {
            c = 0.0;
            a = (e * m[k][j]).atan2(m[j][j]);
        } else {
            a = (-e * m[j][k]).atan2(m[k][k]);
            c = (-e * m[i][j]).atan2(m[i][i]);
        }
    }
    let angles = if order.extrinsic {
        [c, b, a]
    } else {
        [a, b, c]
    };
    Ok(EulerAngles {
        angles,
        gimbal_lock,
    })
}

/// Whether the rotation `q` is at gimbal lock for `order` (see [`to_euler`]).
pub fn is_gimbal_lock(q: DQuat, order: EulerOrder) -> MathResult<bool> {
    Ok(to_euler(q, order)?.gimbal_lock)
}
