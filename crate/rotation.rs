//! Rotation in 3D: the axis-angle quaternion, the axis-angle matrix, the quaternion rotation
//! matrix `R_q`, and the way back from a matrix or a quaternion to an axis and an angle.
//!
//! Conventions: angles in radians; right-handed (a positive angle turns counter-clockwise when
//! the axis points at the viewer); column vectors, `v' = M v`, as the lecture prints `R_q`; the
//! course's own library uses row vectors (`v' = v M`) and so the transpose,
//! [`row_vector_rotation_quaternion`].

use glam::{DMat4, DQuat, DVec3};

use crate::error::{finite, MathError, MathResult};
use crate::matrix::{from_rows, to_rows};
use crate::quaternion::{components, normalize, quaternion, vector_part, IDENTITY};

/// Tolerance of [`check_rotation_matrix`]: each entry of `R R^T - I`, of the last row and column
/// and of `det R - 1` may be off by at most this much.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// The unit vector along `axis`: `axis / |axis|`, computed with the largest component factored
/// out so that axes as long as 1e300 or as short as 1e-300 work.
///
/// Singular input: the zero axis gives [`MathError::ZeroAxis`]; NaN or infinity gives
/// [`MathError::NotFinite`].
pub fn axis_direction(axis: DVec3) -> MathResult<DVec3> {
    finite("axis x", axis.x)?;
    finite("axis y", axis.y)?;
    finite("axis z", axis.z)?;
    let largest = axis.abs().max_element();
    if largest == 0.0 {
        return Err(MathError::ZeroAxis);
    }
    let scaled = axis / largest;
    Ok(scaled / scaled.length())
}

fn unit_axis(axis: DVec3, angle: f64) -> MathResult<DVec3> {
    let direction = axis_direction(axis)?;
    finite("the angle", angle)?;
    Ok(direction)
}

/// The axis-angle quaternion (the lecture's `Quaternion::RotationAxis`):
///
/// ```text
/// q_w = cos(theta/2),  q_x = v_x sin(theta/2),  q_y = v_y sin(theta/2),  q_z = v_z sin(theta/2)
/// ```
///
/// `angle` (theta) is in radians; the axis is normalized first, so any nonzero length works and
/// the result is always a unit quaternion (glam, three.js and gl-matrix do not normalize).
/// Singular input: the zero axis gives [`MathError::ZeroAxis`]; NaN or infinity gives
/// [`MathError::NotFinite`].
/// Example: `rotation_axis((0, 0, 2), pi/2) = (cos(pi/4), 0, 0, sin(pi/4))`.
pub fn rotation_axis(axis: DVec3, angle: f64) -> MathResult<DQuat> {
    let v = unit_axis(axis, angle)?;
    let (s, c) = (angle / 2.0).sin_cos();
    Ok(quaternion(c, v.x * s, v.y * s, v.z * s))
}

/// The axis-angle rotation matrix (the lecture's `Matrix4::RotationAxis`), with `c = cos(theta)`,
/// `s = sin(theta)` and the unit axis `(x, y, z)`:
///
/// ```text
/// | x^2(1-c) + c    xy(1-c) - zs    xz(1-c) + ys   0 |
/// | xy(1-c) + zs    y^2(1-c) + c    yz(1-c) - xs   0 |
/// | xz(1-c) - ys    yz(1-c) + xs    z^2(1-c) + c   0 |
/// | 0               0               0              1 |
/// ```
///
/// Column vectors (`v' = M v`), right-handed, radians; the axis is normalized first.
/// Singular input: as [`rotation_axis`].
pub fn rotation_axis_matrix(axis: DVec3, angle: f64) -> MathResult<DMat4> {
    let DVec3 { x, y, z } = unit_axis(axis, angle)?;
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    Ok(from_rows([
        [x * x * t + c, x * y * t - z * s, x * z * t + y * s, 0.0],
        [x * y * t + z * s, y * y * t + c, y * z * t - x * s, 0.0],
        [x * z * t - y * s, y * z * t + x * s, z * z * t + c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// The quaternion rotation matrix `R_q` (the lecture's `Matrix4::RotationQuaternion`):
///
/// ```text
///       | 1 - 2y^2 - 2z^2   2xy - 2wz         2xz + 2wy         0 |
/// R_q = | 2xy + 2wz         1 - 2x^2 - 2z^2   2yz - 2wx         0 |
///       | 2xz - 2wy         2yz + 2wx         1 - 2x^2 - 2y^2   0 |
///       | 0                 0                 0                 1 |
/// ```
///
/// The formula assumes `|q| = 1`, so `q` is normalized first; `q` and `-q` give the same matrix.
/// Column vectors (`v' = R_q v`), right-handed. It equals [`rotation_axis_matrix`] for the same
/// axis and angle, and `R_q v = q v q^-1`.
/// Singular input: `q = 0` gives [`MathError::ZeroQuaternion`].
pub fn rotation_quaternion(q: DQuat) -> MathResult<DMat4> {
    let [w, x, y, z] = components(normalize(q).map_err(|_| MathError::ZeroQuaternion {
        operation: "build a rotation matrix from",
    })?);
    Ok(from_rows([
        [
            1.0 - 2.0 * y * y - 2.0 * z * z,
            2.0 * x * y - 2.0 * w * z,
            2.0 * x * z + 2.0 * w * y,
            0.0,
        ],
        [
            2.0 * x * y + 2.0 * w * z,
            1.0 - 2.0 * x * x - 2.0 * z * z,
            2.0 * y * z - 2.0 * w * x,
            0.0,
        ],
        [
            2.0 * x * z - 2.0 * w * y,
            2.0 * y * z + 2.0 * w * x,
            1.0 - 2.0 * x * x - 2.0 * y * y,
            0.0,
        ],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// `R_q` transposed, for a math library that multiplies row vectors (`v' = v M`), as the
/// lecture's course library does ("we need to transpose this for our math library").
///
/// `v R_q^T` (row vector on the left) gives the same point as `R_q v` (column vector on the right).
pub fn row_vector_rotation_quaternion(q: DQuat) -> MathResult<DMat4> {
    Ok(rotation_quaternion(q)?.transpose())
}

/// Checks that `m` is a rotation: finite entries, last row and last column `0 0 0 1`, the upper
/// 3x3 part orthonormal (`R R^T = I`) and its determinant +1, each within
/// [`ROTATION_TOLERANCE`]. The error says which condition failed and by how much.
pub fn check_rotation_matrix(m: DMat4) -> MathResult<()> {
    let rows = to_rows(m);
    if rows.iter().flatten().any(|v| !v.is_finite()) {
        return Err(MathError::NotARotation {
            reason: "it has an entry that is NaN or infinite".into(),
        });
    }
    let edge = (0..3)
        .map(|i| rows[3][i].abs().max(rows[i][3].abs()))
        .fold((rows[3][3] - 1.0).abs(), f64::max);
    if edge > ROTATION_TOLERANCE {
        return Err(MathError::NotARotation {
            reason: "its last row and last column must be 0 0 0 1 (no translation or projection)"
                .into(),
        });
    }
    let r = glam::DMat3::from_mat4(m);
    let off = (r * r.transpose() - glam::DMat3::IDENTITY)
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |a, v| a.max(v.abs()));
    if off > ROTATION_TOLERANCE {
        return Err(MathError::NotARotation {
            reason: format!(
                "its rows are not orthonormal (R R^T differs from the identity by up to {})",
                crate::decimal::exponent(off, 3)
            ),
        });
    }
    let det = r.determinant();
    if (det - 1.0).abs() > ROTATION_TOLERANCE {
        return Err(MathError::NotARotation {
            reason: format!(
                "its determinant is {}, not 1 (a negative determinant is a reflection)",
                crate::decimal::fixed(det, 6)
            ),
        });
    }
    Ok(())
}

/// The unit quaternion of a rotation matrix, by Shepperd's method: of `4w^2 = 1 + R00 + R11 + R22`,
/// `4x^2 = 1 + R00 - R11 - R22`, `4y^2 = 1 - R00 + R11 - R22`, `4z^2 = 1 - R00 - R11 + R22`, take
/// the square root of the largest (never near zero, since the four sum to 4) and get the other
/// three from the off-diagonal sums and differences, e.g. `x = (R21 - R12) / 4w`.
///
/// The sign is chosen so that `w >= 0`; `R_q` of the result equals `m`.
/// Singular input: a matrix that is not a rotation gives [`MathError::NotARotation`] (see
/// [`check_rotation_matrix`]).
pub fn matrix_to_quaternion(m: DMat4) -> MathResult<DQuat> {
    check_rotation_matrix(m)?;
    let r = to_rows(m);
    let (r00, r11, r22) = (r[0][0], r[1][1], r[2][2]);
    let squares = [
        1.0 + r00 + r11 + r22,
        1.0 + r00 - r11 - r22,
        1.0 - r00 + r11 - r22,
        1.0 - r00 - r11 + r22,
    ];
    let pivot = (0..4).fold(
        0,
        |best, i| if squares[i] > squares[best] { i } else { best },
    );
    let big = 0.5 * squares[pivot].sqrt();
    let f = 0.25 / big;
    let q = match pivot {
        0 => quaternion(
            big,
            (r[2][1] - r[1][2]) * f,
            (r[0][2] - r[2][0]) * f,
            (r[1][0] - r[0][1]) * f,
        ),
        1 => quaternion(
            (r[2][1] - r[1][2]) * f,
            big,
            (r[0][1] + r[1][0]) * f,
            (r[0][2] + r[2][0]) * f,
        ),
        2 => quaternion(
            (r[0][2] - r[2][0]) * f,
            (r[0][1] + r[1][0]) * f,
            big,
            (r[1][2] + r[2][1]) * f,
        ),
        _ => quaternion(
            (r[1][0] - r[0][1]) * f,
            (r[0][2] + r[2][0]) * f,
            (r[1][2] + r[2][1]) * f,
            big,
        ),
    };
    let q = if q.w < 0.0 { -q } else { q };
    normalize(q)
}

/// The axis and angle of the rotation `q`: `q/|q| = (cos(theta/2), a sin(theta/2))` with a unit
/// axis `a` and `theta` in [0, pi] (the sign of `q` is chosen so that `w >= 0`; `q` and `-q` give
/// the same answer). Computed as `theta = 2 atan2(|v|, w)`, precise near 0 and pi.
///
/// Singular inputs: the identity (no rotation) has no axis; this returns `((1, 0, 0), 0)`.
/// `q = 0` gives [`MathError::ZeroQuaternion`].
/// Example: `(cos(pi/4), 0, 0, sin(pi/4))` gives `((0, 0, 1), pi/2)`.
pub fn to_axis_angle(q: DQuat) -> MathResult<(DVec3, f64)> {
    let q = normalize(q).map_err(|_| MathError::ZeroQuaternion {
        operation: "find the axis and angle of",
    })?;
    let q = if q.w < 0.0 { -q } else { q };
    let v = vector_part(q);
    let length = v.length();
    if length == 0.0 {
        return Ok((DVec3::X, 0.0));
    }
    Ok((v / length, 2.0 * length.atan2(q.w)))
}

/// The unit quaternion for the elementary rotation by `angle` radians about the coordinate axis
/// `axis` (0 = x, 1 = y, 2 = z).
pub(crate) fn elementary(axis: usize, angle: f64) -> DQuat {
    let (s, c) = (angle / 2.0).sin_cos();
    match axis {
        0 => quaternion(c, s, 0.0, 0.0),
        1 => quaternion(c, 0.0, s, 0.0),
        2 => quaternion(c, 0.0, 0.0, s),
        _ => IDENTITY,
    }
}
