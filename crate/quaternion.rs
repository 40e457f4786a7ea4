//! Quaternion algebra as the lecture defines it, on glam's `DQuat`.
//!
//! A quaternion `q = (s, x, y, z) = (s, v) = s + ix + jy + kz` has the real (scalar) part `s`,
//! called `w` here, and the imaginary vector part `v = (x, y, z)`. Everything in this module
//! speaks in that order, (w, x, y, z); glam stores the same four numbers as `x, y, z, w`, and
//! [`quaternion`] / [`components`] are the only places that translate.
//!
//! glam's own operators are not used for the formulas: they serve as an independent oracle in
//! the tests. Two of them differ from the lecture on purpose: glam's `inverse` is the conjugate
//! (it assumes `|q| = 1`), and glam's `lerp` is nlerp.

use glam::{DMat4, DQuat, DVec3, DVec4};

use crate::error::{finite, MathError, MathResult};

/// The identity quaternion `1 = (1, 0, 0, 0)`: the rotation by angle 0.
pub const IDENTITY: DQuat = DQuat::from_xyzw(0.0, 0.0, 0.0, 1.0);
/// The basis quaternion `i = (0, 1, 0, 0)`.
pub const I: DQuat = DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
/// The basis quaternion `j = (0, 0, 1, 0)`.
pub const J: DQuat = DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0);
/// The basis quaternion `k = (0, 0, 0, 1)`.
pub const K: DQuat = DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0);

/// The default tolerance of [`equals`] and [`same_rotation`]: 1e-9 per component.
pub const DEFAULT_EPS: f64 = 1e-9;

/// Builds `q = (w, x, y, z) = w + ix + jy + kz`, in the lecture's order.
///
/// Example: `quaternion(1.0, 2.0, 3.0, 4.0)` is `1 + 2i + 3j + 4k`.
pub const fn quaternion(w: f64, x: f64, y: f64, z: f64) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

/// The four components in the lecture's order `[w, x, y, z]`.
pub fn components(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

/// Checks that every component is finite; `what` names the quaternion in the error.
pub fn check_finite(what: &str, q: DQuat) -> MathResult<DQuat> {
    for (name, value) in ["w", "x", "y", "z"].iter().zip(components(q)) {
        finite(&format!("{what}.{name}"), value)?;
    }
    Ok(q)
}

/// A real number as a quaternion: `s = (s, 0, 0, 0)`.
pub fn from_scalar(s: f64) -> DQuat {
    quaternion(s, 0.0, 0.0, 0.0)
}

/// A vector as a quaternion with zero real part: `u = (0, x, y, z)` (a "pure" quaternion).
pub fn from_vector(u: DVec3) -> DQuat {
    quaternion(0.0, u.x, u.y, u.z)
}

/// The imaginary vector part `v = (x, y, z)` of `q = (w, v)`.
pub fn vector_part(q: DQuat) -> DVec3 {
    DVec3::new(q.x, q.y, q.z)
}

/// `p + q = [s + s', v + v']`, component by component.
pub fn add(p: DQuat, q: DQuat) -> DQuat {
    quaternion(p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z)
}

/// `p - q = [s - s', v - v']`, component by component.
pub fn sub(p: DQuat, q: DQuat) -> DQuat {
    quaternion(p.w - q.w, p.x - q.x, p.y - q.y, p.z - q.z)
}

/// `a q = (a w, a x, a y, a z)`: multiplication by a real number, which commutes.
pub fn scale(q: DQuat, a: f64) -> DQuat {
    quaternion(a * q.w, a * q.x, a * q.y, a * q.z)
}

/// `-q = (-w, -x, -y, -z)`. For a unit quaternion, `-q` is the same rotation as `q`.
pub fn neg(q: DQuat) -> DQuat {
    scale(q, -1.0)
}

/// The Hamilton product `pq`, formula (5.10) of the lecture, written out:
///
/// ```text
/// (p0, p1, p2, p3)(q0, q1, q2, q3) = (p0q0 - p1q1 - p2q2 - p3q3,
///                                     p0q1 + p1q0 + p2q3 - p3q2,
///                                     p0q2 - p1q3 + p2q0 + p3q1,
///                                     p0q3 + p1q2 - p2q1 + p3q0)
/// ```
///
/// It follows from `i^2 = j^2 = k^2 = ijk = -1` and the distributive law. It is associative but
/// not commutative (`ij = k`, `ji = -k`). As rotations, `pq` applies `q` first, then `p`.
///
/// Example: `(1, 2, 3, 4)(5, 6, 7, 8) = (-60, 12, 30, 24)`, while `(5, 6, 7, 8)(1, 2, 3, 4) =
/// (-60, 20, 14, 32)`.
pub fn hamilton_product(p: DQuat, q: DQuat) -> DQuat {
    let [p0, p1, p2, p3] = components(p);
    let [q0, q1, q2, q3] = components(q);
    quaternion(
        p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3,
        p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2,
        p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1,
        p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0,
    )
}

/// The lecture's 4x4 matrix `P` of the left factor: `pq = P [q0 q1 q2 q3]^T`.
///
/// ```text
///     | p0 -p1 -p2 -p3 |
/// P = | p1  p0 -p3  p2 |
///     | p2  p3  p0 -p1 |
///     | p3 -p2  p1  p0 |
/// ```
///
/// Rows and columns are indexed in (w, x, y, z) order; the returned glam matrix has this `P` as
/// its mathematical value (`P.row(r)` is row `r` above). `P` is `|p|` times an orthogonal matrix.
pub fn product_matrix(p: DQuat) -> DMat4 {
    let [p0, p1, p2, p3] = components(p);
    DMat4::from_cols(
        DVec4::new(p0, p1, p2, p3),
        DVec4::new(-p1, p0, p3, -p2),
        DVec4::new(-p2, -p3, p0, p1),
        DVec4::new(-p3, p2, -p1, p0),
    )
}

/// The conjugate `q* = (q0, -q1, -q2, -q3)`; `q q* = |q|^2` and `(pq)* = q* p*`.
pub fn conjugate(q: DQuat) -> DQuat {
    quaternion(q.w, -q.x, -q.y, -q.z)
}

/// The dot product `p . q = p0q0 + p1q1 + p2q2 + p3q3` of the four components.
///
/// For unit quaternions it is `cos(Omega)`, Omega being the angle between them on the 4D sphere.
pub fn dot(p: DQuat, q: DQuat) -> f64 {
    p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z
}

/// `|q|^2 = q0^2 + q1^2 + q2^2 + q3^2`.
pub fn norm_squared(q: DQuat) -> f64 {
    dot(q, q)
}

/// The largest absolute component; the scale factor that keeps norms from overflowing.
fn largest_component(values: &[f64]) -> f64 {
    values.iter().fold(0.0_f64, |m, c| m.max(c.abs()))
}

/// `q / d`, component by component (a division, not a multiplication by `1/d`, which would
/// overflow for a subnormal `d`).
fn divide(q: DQuat, d: f64) -> DQuat {
    quaternion(q.w / d, q.x / d, q.y / d, q.z / d)
}

/// The length `sqrt(x^2 + y^2 + z^2)` of a vector, with its largest component factored out so
/// that lengths near 1e300 or 1e-300 neither overflow nor underflow.
pub fn vector_length(v: DVec3) -> f64 {
    let largest = largest_component(&v.to_array());
    if largest == 0.0 || !largest.is_finite() {
        return largest;
    }
    largest * (v / largest).length()
}

/// The norm (magnitude) `|q| = sqrt(q0^2 + q1^2 + q2^2 + q3^2)`.
///
/// Computed with the largest component factored out, so components near 1e300 or 1e-300 do not
/// overflow or underflow on the way. `|pq| = |p||q|`.
pub fn norm(q: DQuat) -> f64 {
    let largest = largest_component(&components(q));
    if largest == 0.0 || !largest.is_finite() {
        return largest;
    }
    largest * norm_squared(divide(q, largest)).sqrt()
}

/// The inverse `q^-1 = q* / |q|^2`, for every nonzero quaternion (not only unit ones), so that
/// `q q^-1 = q^-1 q = 1`. For `|q| = 1` it equals the conjugate `q*`.
///
/// Computed as `(q*/m) / |q/m|^2 / m` with `m` the largest component, which is the same value
/// but cannot overflow or underflow on the way.
/// Singular input: `q = 0` gives [`MathError::ZeroQuaternion`].
/// Example: `(1, 2, 3, 4)^-1 = (1, -2, -3, -4) / 30`.
/// (glam's `DQuat::inverse` returns only the conjugate: `(1, 2, 3, 4)` times it gives 30, not 1.)
pub fn inverse(q: DQuat) -> MathResult<DQuat> {
    let largest = largest_component(&components(q));
    if largest == 0.0 {
        return Err(MathError::ZeroQuaternion {
            operation: "invert",
        });
    }
    let scaled = divide(q, largest);
    Ok(divide(
        divide(conjugate(scaled), norm_squared(scaled)),
        largest,
    ))
}

/// The unit quaternion `q / |q|` (same direction on the 4D sphere, norm 1).
///
/// Computed as `(q/m) / |q/m|` with `m` the largest component, so it works for every nonzero
/// finite `q`, however large or small.
/// Singular input: `q = 0` gives [`MathError::ZeroQuaternion`].
pub fn normalize(q: DQuat) -> MathResult<DQuat> {
    let largest = largest_component(&components(q));
    if largest == 0.0 {
        return Err(MathError::ZeroQuaternion {
            operation: "normalize",
        });
    }
    let scaled = divide(q, largest);
    Ok(divide(scaled, norm_squared(scaled).sqrt()))
}

/// Rotates the vector `v` by `q`: `v' = q v q^-1`, with `v` embedded as the pure quaternion
/// `(0, v)` and the real part of the result dropped (it is 0 up to rounding).
///
/// With the general inverse `q^-1 = q*/|q|^2` the length of `q` cancels, so a non-unit `q`
/// rotates exactly as `q/|q|` does; this computes `q' v q'*` with `q' = q/|q|`, the same value,
/// so that very large or small `q` do not overflow. Right-handed: `q` for angle theta about
/// axis `a` turns `v` counter-clockwise by theta when `a` points at the viewer.
/// Singular input: `q = 0` gives [`MathError::ZeroQuaternion`].
/// Example: the quaternion for 90 degrees about z takes `(1, 0, 0)` to `(0, 1, 0)`.
pub fn rotate_vector(q: DQuat, v: DVec3) -> MathResult<DVec3> {
    let unit = normalize(q).map_err(|_| MathError::ZeroQuaternion {
        operation: "rotate a vector by",
    })?;
    let rotated = hamilton_product(hamilton_product(unit, from_vector(v)), conjugate(unit));
    Ok(vector_part(rotated))
}

/// `sin(x) / x`, exact at 0 and without 0/0 near it.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        // Taylor series; the next term x^4/120 is below 1e-18 here.
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// The quaternion exponential `exp(w, v) = e^w (cos|v|, (v/|v|) sin|v|)`.
///
/// Defined for every finite quaternion; at `v = 0` it is the real exponential `(e^w, 0, 0, 0)`
/// (computed through `sin|v|/|v|`, so there is no division by zero near it).
/// For a pure quaternion `(0, n theta/2)` with unit `n` it is the rotation quaternion for angle
/// theta about `n`. Example: `exp((0, pi/2, 0, 0)) = (0, 1, 0, 0) = i`.
pub fn exp(q: DQuat) -> DQuat {
    let v = vector_part(q);
    let angle = vector_length(v);
    let ew = q.w.exp();
    let s = ew * sinc(angle);
    quaternion(ew * angle.cos(), s * v.x, s * v.y, s * v.z)
}

/// The quaternion logarithm `log q = (ln|q|, (v/|v|) acos(w/|q|))`, for every nonzero `q`.
///
/// The angle `acos(w/|q|)` is computed as `atan2(|v|, w)`, which is the same value but keeps full
/// precision near 0 and pi. It lies in [0, pi], so `exp(log q) = q`.
/// Singular inputs: `q = 0` gives [`MathError::ZeroQuaternion`]. A negative real number
/// `(w, 0, 0, 0)`, `w < 0`, has no unique direction; this picks the x axis and returns
/// `(ln|w|, pi, 0, 0)` (so `log(-1) = pi i`).
/// Example: `log(i) = (0, pi/2, 0, 0)`, `log(2) = (ln 2, 0, 0, 0)`.
pub fn log(q: DQuat) -> MathResult<DQuat> {
    let n = norm(q);
    if n == 0.0 {
        return Err(MathError::ZeroQuaternion {
            operation: "take the logarithm of",
        });
    }
    let v = vector_part(q);
    let v_len = vector_length(v);
    if v_len == 0.0 {
        if q.w > 0.0 {
            return Ok(quaternion(n.ln(), 0.0, 0.0, 0.0));
        }
        return Ok(quaternion(n.ln(), std::f64::consts::PI, 0.0, 0.0));
    }
    let angle = v_len.atan2(q.w);
    let f = angle / v_len;
    Ok(quaternion(n.ln(), f * v.x, f * v.y, f * v.z))
}

/// The power `q^t = exp(t log q)`, for every nonzero `q` and every finite real `t`.
///
/// For a unit quaternion for angle theta about `n`, `q^t` is the rotation by `t theta` about `n`.
/// Singular inputs: `q = 0` gives [`MathError::ZeroQuaternion`]; a non-finite `t` gives
/// [`MathError::NotFinite`]; a negative real `q` uses the x axis, as [`log`] does
/// (so `(-1)^(1/2) = i`).
/// Example: `k^(1/2) = (cos(pi/4), 0, 0, sin(pi/4))`, the rotation by 90 degrees about z.
pub fn pow(q: DQuat, t: f64) -> MathResult<DQuat> {
    finite("the exponent t", t)?;
    let l = log(q).map_err(|_| MathError::ZeroQuaternion {
        operation: "raise to a power",
    })?;
    Ok(exp(scale(l, t)))
}

/// Component-wise equality within `eps`: `max |p_i - q_i| <= eps`.
///
/// `q` and `-q` are different quaternions here (see [`same_rotation`]).
pub fn equals(p: DQuat, q: DQuat, eps: f64) -> bool {
    components(sub(p, q)).iter().all(|d| d.abs() <= eps)
}

/// Whether `p` and `q` describe the same rotation: `p/|p|` equals `q/|q|` or `-q/|q|` component-
/// wise within `eps` (a unit quaternion and its negative rotate every vector the same way).
///
/// Singular input: a zero quaternion is no rotation and gives [`MathError::ZeroQuaternion`].
pub fn same_rotation(p: DQuat, q: DQuat, eps: f64) -> MathResult<bool> {
    let p = normalize(p)?;
    let q = normalize(q)?;
    Ok(equals(p, q, eps) || equals(p, neg(q), eps))
}
