//! Interpolation between orientations: raw lerp, nlerp, and slerp in the lecture's two forms.
//!
//! `t` is the interpolation parameter: 0 gives the start, 1 the end; values outside [0, 1]
//! extrapolate along the same curve (as glam and numpy-quaternion do). Quaternions are in
//! (w, x, y, z) order.

use glam::DQuat;

use crate::error::{finite, MathError, MathResult};
use crate::quaternion::{
    add, check_finite, conjugate, dot, hamilton_product, neg, normalize, pow, scale, sub,
};

/// Which of the two arcs between two orientations to follow.
///
/// `q1` and `-q1` are the same rotation, so from `q0` there are two arcs on the 4D sphere that end
/// at that rotation: one to `q1` and one to `-q1`. Their angles `Omega` and `pi - Omega` add up to
/// pi; the rotation swept is `2 Omega` or `2 pi - 2 Omega`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Path {
    /// Negate `q1` when `q0 . q1 < 0`, so the rotation swept is at most 180 degrees.
    Shortest,
    /// Negate `q1` when `q0 . q1 > 0`, so the rotation swept is at least 180 degrees.
    Longest,
    /// Use `q1` as given: the lecture's formula with no direction check (glam's `slerp_long`).
    AsGiven,
}

impl Path {
    /// `q1`, or `-q1` where this path asks for it, judged by the sign of `q0 . q1`.
    pub fn choose_end(self, q0: DQuat, q1: DQuat) -> DQuat {
        let d = dot(q0, q1);
        let flip = match self {
            Path::Shortest => d < 0.0,
            Path::Longest => d > 0.0,
            Path::AsGiven => false,
        };
        if flip {
            neg(q1)
        } else {
            q1
        }
    }
}

fn check_inputs(q0: DQuat, q1: DQuat, t: f64) -> MathResult<()> {
    check_finite("the start quaternion", q0)?;
    check_finite("the end quaternion", q1)?;
    finite("t", t)?;
    Ok(())
}

/// Raw component-wise linear interpolation `lerp(q0, q1, t) = q0 + t (q1 - q0)`, the lecture's
/// formula for points applied to the four components.
///
/// No sign flip and no normalizing, so the result is generally not a unit quaternion and its
/// angular speed is not constant; from `q` to `-q` it passes through the zero quaternion at
/// `t = 1/2` (gl-matrix #404). This is the artefact the playground shows.
/// Errors: non-finite components or `t` give [`MathError::NotFinite`].
pub fn lerp(q0: DQuat, q1: DQuat, t: f64) -> MathResult<DQuat> {
    check_inputs(q0, q1, t)?;
    Ok(add(q0, scale(sub(q1, q0), t)))
}

/// Normalized lerp: `q1` is negated when `q0 . q1 < 0` (the short way), then
/// `(q0 + t (q1 - q0)) / |q0 + t (q1 - q0)|`. This is what glam calls `lerp`.
///
/// The path is the same great-circle arc as slerp, but traversed at a speed that is not
/// constant (fastest in the middle). The inputs are not normalized first.
/// Errors: non-finite input gives [`MathError::NotFinite`]; if the interpolated quaternion is
/// zero (possible only for non-unit inputs), [`MathError::ZeroQuaternion`].
pub fn nlerp(q0: DQuat, q1: DQuat, t: f64) -> MathResult<DQuat> {
    check_inputs(q0, q1, t)?;
    let q1 = Path::Shortest.choose_end(q0, q1);
    normalize(add(q0, scale(sub(q1, q0), t))).map_err(|_| MathError::ZeroQuaternion {
        operation: "normalize the nlerp result, which is",
    })
}

/// Spherical linear interpolation by the sin formula of the lecture:
///
/// ```text
/// slerp(p0, p1, t) = sin((1 - t) Omega) / sin(Omega) p0 + sin(t Omega) / sin(Omega) p1,
/// Omega = arccos(p0 . p1)
/// ```
///
/// Both inputs are normalized first; `path` chooses `p1` or `-p1` (see [`Path`]). The result
/// has norm 1 and moves at the constant angular speed `2 Omega` (in rotation angle per unit t).
///
/// Numerics: `Omega` is computed as `2 atan2(|p0 - p1|, |p0 + p1|)`, which equals
/// `arccos(p0 . p1)` but keeps full precision for nearly equal inputs (where the dot product
/// rounds to 1 and `arccos` would give 0). For `Omega < 1e-12` (inputs equal to 12 digits) the
/// weights `sin(k Omega)/sin(Omega)` are replaced by their limit `k`, so there is no 0/0.
/// If `p1 = -p0` exactly and the path goes to `-p0` (only with [`Path::Longest`] or
/// [`Path::AsGiven`]), every great circle through `p0` qualifies; this one turns about the x axis
/// of the body, `cos(pi t) p0 + sin(pi t) p0 i`, the same as [`slerp_power`] picks.
/// Errors: a zero input gives [`MathError::ZeroQuaternion`], non-finite input [`MathError::NotFinite`].
/// Example: `slerp(1, (cos(pi/4), 0, 0, sin(pi/4)), 1/2) = (cos(pi/8), 0, 0, sin(pi/8))`, the
/// rotation by 45 degrees about z.
pub fn slerp(q0: DQuat, q1: DQuat, t: f64, path: Path) -> MathResult<DQuat> {
    check_inputs(q0, q1, t)?;
    let p0 = normalize(q0).map_err(|_| MathError::ZeroQuaternion {
        operation: "slerp from",
    })?;
    let p1 = normalize(q1).map_err(|_| MathError::ZeroQuaternion {
        operation: "slerp to",
    })?;
    let p1 = path.choose_end(p0, p1);
    let chord = crate::quaternion::norm(sub(p0, p1));
    let across = crate::quaternion::norm(add(p0, p1));
    if across == 0.0 {
        // p1 = -p0: a half great circle through p0 i.
        let (s, c) = (std::f64::consts::PI * t).sin_cos();
        let side = hamilton_product(p0, crate::quaternion::I);
        return Ok(add(scale(p0, c), scale(side, s)));
    }
    let omega = 2.0 * chord.atan2(across);
    let (w0, w1) = if omega < 1e-12 {
        (1.0 - t, t)
    } else {
        let s = omega.sin();
        (((1.0 - t) * omega).sin() / s, (t * omega).sin() / s)
    };
    let q = add(scale(p0, w0), scale(p1, w1));
    if omega < 1e-12 {
        // Keep the unit length exactly, as the limit of the sin weights does.
        return normalize(q);
    }
    Ok(q)
}

/// Spherical linear interpolation in the lecture's power form `slerp(q_i, q_f, t) =
/// q_i (q_i^-1 q_f)^t`, with `q^t = exp(t log q)`.
///
/// Both inputs are normalized first and `path` chooses `q_f` or `-q_f`, as for [`slerp`], and
/// then the two forms agree to rounding (about 1e-16). `q_i^-1 q_f` is the rotation from `q_i` to
/// `q_f`; raising it to `t` takes the fraction `t` of that turn.
/// Singular inputs: as [`slerp`]; for `q_f = -q_i` on the long path, `q_i^-1 q_f = -1` and the
/// power uses the x axis (see [`crate::quaternion::log`]).
pub fn slerp_power(q0: DQuat, q1: DQuat, t: f64, path: Path) -> MathResult<DQuat> {
    check_inputs(q0, q1, t)?;
    let qi = normalize(q0).map_err(|_| MathError::ZeroQuaternion {
        operation: "slerp from",
    })?;
    let qf = normalize(q1).map_err(|_| MathError::ZeroQuaternion {
        operation: "slerp to",
    })?;
    let qf = path.choose_end(qi, qf);
    // For a unit quaternion q^-1 = q* (the lecture's last line on the inverse). The conjugate is
    // also exact: q* (-q) has a vector part of exactly 0, so the antipodal case is recognised.
    let step = hamilton_product(conjugate(qi), qf);
    Ok(hamilton_product(qi, pow(step, t)?))
}
