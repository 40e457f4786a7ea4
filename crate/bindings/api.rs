//! The algebra of the lecture for JavaScript: `Complex`, `Quaternion`, `Matrix4` and the
//! interpolation functions (the `api` feature; the calculator's page alone needs only
//! `new Quaternion` and `toAxisAngle`).
#![cfg_attr(not(feature = "api"), allow(dead_code, unused_imports))]

use glam::{DMat4, DQuat, DVec3};
use js_sys::Array;
use wasm_bindgen::prelude::*;

use super::{array, finite_all, js, vector};
use crate::complex;
use crate::error::finite;
use crate::euler::{self, EulerOrder};
use crate::interpolation::{self, Path};
use crate::matrix;
use crate::quaternion as quat;
use crate::rotation;

pub(crate) fn tolerance(eps: Option<f64>) -> Result<f64, JsError> {
    let eps = eps.unwrap_or(quat::DEFAULT_EPS);
    if !eps.is_finite() || eps < 0.0 {
        return Err(JsError::new(
            "the tolerance eps must be a finite number >= 0",
        ));
    }
    Ok(eps)
}

pub(crate) fn path(shortest: Option<bool>) -> Path {
    if shortest.unwrap_or(true) {
        Path::Shortest
    } else {
        Path::Longest
    }
}

/// `" + 2i"` or `" - 2i"`; a negative zero prints as `+ 0`.
fn signed(value: f64, unit: &str) -> String {
    if value < 0.0 {
        format!(" - {}{unit}", crate::decimal::display(-value))
    } else {
        format!(" + {}{unit}", crate::decimal::display(value + 0.0))
    }
}

const OVERFLOW: &str = "the result is not a finite number: a component overflowed to Infinity (the inputs are too large)";

pub(crate) fn finite_quaternion(q: DQuat) -> Result<Quaternion, JsError> {
    if quat::components(q).iter().all(|c| c.is_finite()) {
        Ok(Quaternion(q))
    } else {
        Err(JsError::new(OVERFLOW))
    }
}

#[cfg(feature = "api")]
fn finite_complex(z: complex::Complex) -> Result<Complex, JsError> {
    if z.re.is_finite() && z.im.is_finite() {
        Ok(Complex(z))
    } else {
        Err(JsError::new(OVERFLOW))
    }
}

/// A matrix index given from JS: an integer from 0 to 3.
pub(crate) fn index(what: &str, value: f64) -> Result<usize, JsError> {
    if value.fract() == 0.0 && (0.0..=3.0).contains(&value) {
        Ok(value as usize)
    } else {
        Err(JsError::new(&format!(
            "that matrix entry does not exist: the {what} index must be an integer from 0 to 3, not {value}"
        )))
    }
}

#[cfg(feature = "api")]
/// A complex number `re + im i`. Immutable: every operation returns a new `Complex`.
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct Complex(pub(crate) complex::Complex);

#[cfg(feature = "api")]
#[wasm_bindgen]
impl Complex {
    /// `new Complex(re, im)` is `re + im i`. Throws for NaN or infinite parts.
    #[wasm_bindgen(constructor)]
    pub fn new(re: f64, im: f64) -> Result<Complex, JsError> {
        finite_all(
            "the complex number's",
            &["real part", "imaginary part"],
            &[re, im],
        )?;
        Ok(Complex(complex::Complex::new(re, im)))
    }

    /// `Complex.fromPolar(r, theta)` is `r (cos theta + i sin theta)`; theta in radians.
    #[wasm_bindgen(js_name = fromPolar)]
    pub fn from_polar(r: f64, theta: f64) -> Result<Complex, JsError> {
        finite_all("the polar", &["radius r", "angle theta"], &[r, theta])?;
        finite_complex(complex::Complex::from_polar(r, theta))
    }

    /// The real part `a` of `a + bi`.
    #[wasm_bindgen(getter)]
    pub fn re(&self) -> f64 {
        self.0.re
    }

    /// The imaginary part `b` of `a + bi`.
    #[wasm_bindgen(getter)]
    pub fn im(&self) -> f64 {
        self.0.im
    }

    /// `(a + bi) + (c + di) = (a + c) + (b + d)i`.
    pub fn add(&self, other: &Complex) -> Result<Complex, JsError> {
        finite_complex(self.0.add(other.0))
    }

    /// `(a + bi) - (c + di) = (a - c) + (b - d)i`.
    pub fn sub(&self, other: &Complex) -> Result<Complex, JsError> {
        finite_complex(self.0.sub(other.0))
    }

    /// `(a + bi)(c + di) = (ac - bd) + (ad + bc)i`: magnitudes multiply, angles add.
    pub fn mul(&self, other: &Complex) -> Result<Complex, JsError> {
        finite_complex(self.0.mul(other.0))
    }

    /// `(a + bi)/(c + di)`; throws when dividing by 0.
    pub fn div(&self, other: &Complex) -> Result<Complex, JsError> {
        finite_complex(self.0.div(other.0).map_err(js)?)
    }

    /// The conjugate `a - bi`.
    pub fn conj(&self) -> Complex {
        Complex(self.0.conjugate())
    }

    /// The magnitude `|z| = sqrt(a^2 + b^2)`.
    pub fn abs(&self) -> f64 {
        self.0.abs()
    }

    /// The angle `atan2(b, a)` in radians, in (-pi, pi]; 0 for `z = 0`.
    pub fn arg(&self) -> f64 {
        self.0.arg()
    }

    /// `"a + bi"`, e.g. `"-5 + 10i"`.
    #[wasm_bindgen(js_name = toString)]
    pub fn to_string_js(&self) -> String {
        format!(
            "{}{}",
            crate::decimal::display(self.0.re + 0.0),
            signed(self.0.im, "i")
        )
    }
}

/// A quaternion `w + xi + yj + zk`, components in the lecture's order (w, x, y, z).
/// Immutable: every operation returns a new `Quaternion`.
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct Quaternion(pub(crate) DQuat);

impl Quaternion {
    /// The glam value, for Rust callers.
    pub fn value(&self) -> DQuat {
        self.0
    }
}

// The calculator scene's page needs only these two (the `scene-calculator` feature without
// `api`); everything else of the class is in the next block.
#[wasm_bindgen]
impl Quaternion {
    /// `new Quaternion(w, x, y, z)` is `w + xi + yj + zk`. Throws for NaN or infinite components.
    #[wasm_bindgen(constructor)]
    pub fn new(w: f64, x: f64, y: f64, z: f64) -> Result<Quaternion, JsError> {
        let q = quat::quaternion(w, x, y, z);
        quat::check_finite("the quaternion", q).map_err(js)?;
        Ok(Quaternion(q))
    }

    /// `[ax, ay, az, angle]`: a unit axis and the angle in [0, pi] (radians). The identity gives
    /// `[1, 0, 0, 0]`. Throws for the zero quaternion.
    #[wasm_bindgen(js_name = toAxisAngle)]
    pub fn to_axis_angle(&self) -> Result<Array, JsError> {
        let (axis, angle) = rotation::to_axis_angle(self.0).map_err(js)?;
        Ok(array(&[axis.x, axis.y, axis.z, angle]))
    }
}

#[cfg(feature = "api")]
#[wasm_bindgen]
impl Quaternion {
    /// The identity `1 = (1, 0, 0, 0)`, the rotation by angle 0.
    pub fn identity() -> Quaternion {
        Quaternion(quat::IDENTITY)
    }

    /// A real number as a quaternion, `(s, 0, 0, 0)`.
    #[wasm_bindgen(js_name = fromScalar)]
    pub fn from_scalar(s: f64) -> Result<Quaternion, JsError> {
        finite("the scalar", s).map_err(js)?;
        Ok(Quaternion(quat::from_scalar(s)))
    }

    /// A vector as a pure quaternion, `(0, x, y, z)`.
    #[wasm_bindgen(js_name = fromVector)]
    pub fn from_vector(x: f64, y: f64, z: f64) -> Result<Quaternion, JsError> {
        Ok(Quaternion(quat::from_vector(vector(
            "the vector",
            x,
            y,
            z,
        )?)))
    }

    /// `(cos(angle/2), a sin(angle/2))` for the axis `(ax, ay, az)` (normalized first) and the
    /// angle in radians. Throws for the zero axis.
    #[wasm_bindgen(js_name = rotationAxis)]
    pub fn rotation_axis(ax: f64, ay: f64, az: f64, angle: f64) -> Result<Quaternion, JsError> {
        rotation::rotation_axis(DVec3::new(ax, ay, az), angle)
            .map(Quaternion)
            .map_err(js)
    }

    /// The quaternion of Euler angles `(a, b, c)` in radians. `order` is one of glam's `EulerRot`
    /// names: `"XYZ"` (intrinsic, `Rx(a) Ry(b) Rz(c)`), `"XYZEx"` (extrinsic, `Rz(c) Ry(b) Rx(a)`)
    /// and the other 22. Throws for an unknown order.
    #[wasm_bindgen(js_name = fromEuler)]
    pub fn from_euler(order: &str, a: f64, b: f64, c: f64) -> Result<Quaternion, JsError> {
        let order = EulerOrder::parse(order).map_err(js)?;
        euler::from_euler(order, a, b, c)
            .map(Quaternion)
            .map_err(js)
    }

    /// The unit quaternion of a rotation matrix (Shepperd's method, `w >= 0`). Throws if `m` is
    /// not a rotation (orthonormal, determinant 1, last row and column 0 0 0 1, within 1e-6).
    #[wasm_bindgen(js_name = fromMatrix)]
    pub fn from_matrix(m: &Matrix4) -> Result<Quaternion, JsError> {
        rotation::matrix_to_quaternion(m.0)
            .map(Quaternion)
            .map_err(js)
    }

    /// The real part `w`.
    #[wasm_bindgen(getter)]
    pub fn w(&self) -> f64 {
        self.0.w
    }

    /// The i component `x`.
    #[wasm_bindgen(getter)]
    pub fn x(&self) -> f64 {
        self.0.x
    }

    /// The j component `y`.
    #[wasm_bindgen(getter)]
    pub fn y(&self) -> f64 {
        self.0.y
    }

    /// The k component `z`.
    #[wasm_bindgen(getter)]
    pub fn z(&self) -> f64 {
        self.0.z
    }

    /// `p + q`, component-wise.
    pub fn add(&self, q: &Quaternion) -> Result<Quaternion, JsError> {
        finite_quaternion(quat::add(self.0, q.0))
    }

    /// `p - q`, component-wise.
    pub fn sub(&self, q: &Quaternion) -> Result<Quaternion, JsError> {
        finite_quaternion(quat::sub(self.0, q.0))
    }

    /// The Hamilton product: `p.mul(q)` is `pq` (formula 5.10); as rotations, `q` is applied first.
    pub fn mul(&self, q: &Quaternion) -> Result<Quaternion, JsError> {
        finite_quaternion(quat::hamilton_product(self.0, q.0))
    }

    /// `s q`, every component times the real number `s`.
    pub fn scale(&self, s: f64) -> Result<Quaternion, JsError> {
        finite("the scale factor", s).map_err(js)?;
        finite_quaternion(quat::scale(self.0, s))
    }

    /// `-q`: for a unit quaternion, the same rotation.
    pub fn neg(&self) -> Quaternion {
        Quaternion(quat::neg(self.0))
    }

    /// The conjugate `q* = (w, -x, -y, -z)`.
    pub fn conj(&self) -> Quaternion {
        Quaternion(quat::conjugate(self.0))
    }

    /// The norm `|q| = sqrt(w^2 + x^2 + y^2 + z^2)`.
    pub fn norm(&self) -> f64 {
        quat::norm(self.0)
    }

    /// `|q|^2 = w^2 + x^2 + y^2 + z^2`.
    #[wasm_bindgen(js_name = normSquared)]
    pub fn norm_squared(&self) -> f64 {
        quat::norm_squared(self.0)
    }

    /// The inverse `q^-1 = q* / |q|^2` (any nonzero q, not only unit ones). Throws for zero.
    pub fn inverse(&self) -> Result<Quaternion, JsError> {
        finite_quaternion(quat::inverse(self.0).map_err(js)?)
    }

    /// `q/|q|`. Throws for zero.
    pub fn normalize(&self) -> Result<Quaternion, JsError> {
        quat::normalize(self.0).map(Quaternion).map_err(js)
    }

    /// The 4D dot product `w w' + x x' + y y' + z z'`.
    pub fn dot(&self, q: &Quaternion) -> f64 {
        quat::dot(self.0, q.0)
    }

    /// Rotates the vector `(x, y, z)`: `q v q^-1`, returned as `[x', y', z']`. A non-unit `q`
    /// rotates as `q/|q|` does. Throws for the zero quaternion.
    pub fn rotate(&self, x: f64, y: f64, z: f64) -> Result<Array, JsError> {
        let v = quat::rotate_vector(self.0, vector("the vector", x, y, z)?).map_err(js)?;
        Ok(array(&[v.x, v.y, v.z]))
    }

    /// The stereographic projection from −1 of `q / |q|`: `[x, y, z] / (1 + w)` (the
    /// hypersphere scene's view). 1 goes to `[0, 0, 0]`, i to `[1, 0, 0]`, the rotation by theta
    /// about the unit axis a to `tan(theta/4) a`. Throws for the zero quaternion and for
    /// `q / |q| = -1`, the projection point (its image is at infinity).
    pub fn stereographic(&self) -> Result<Array, JsError> {
        let p = crate::stereographic::stereographic(self.0).map_err(js)?;
        Ok(array(&[p.x, p.y, p.z]))
    }

    /// The unit quaternion whose stereographic projection is `(x, y, z)`:
    /// `((1 - |p|^2), 2p) / (1 + |p|^2)`; every finite point has one (far points come back near
    /// −1). Throws for NaN or Infinity.
    #[wasm_bindgen(js_name = fromStereographic)]
    pub fn from_stereographic(x: f64, y: f64, z: f64) -> Result<Quaternion, JsError> {
        crate::stereographic::from_stereographic(vector("the point", x, y, z)?)
            .map(Quaternion)
            .map_err(js)
    }

    /// The lecture's 4x4 matrix `P` of this quaternion `p`, with `pq = P q`: 16 numbers row by row.
    #[wasm_bindgen(js_name = leftMatrix)]
    pub fn left_matrix(&self) -> Array {
        array(&matrix::to_row_major(quat::product_matrix(self.0)))
    }

    /// `[a, b, c]`, the Euler angles in radians for `order` (see `fromEuler`). Tait-Bryan orders
    /// give the middle angle in [-pi/2, pi/2], proper Euler orders in [0, pi]. At gimbal lock
    /// (see `isGimbalLock`) the angle applied first to a vector (the last one for intrinsic
    /// orders, the first for extrinsic ones) is 0 and the other carries the whole turn.
    #[wasm_bindgen(js_name = toEuler)]
    pub fn to_euler(&self, order: &str) -> Result<Array, JsError> {
        let order = EulerOrder::parse(order).map_err(js)?;
        let angles = euler::to_euler(self.0, order).map_err(js)?;
        Ok(array(&angles.angles))
    }

    /// Whether this rotation is at gimbal lock for `order` (Tait-Bryan: middle angle +-pi/2;
    /// proper Euler: 0 or pi; within 1e-7 of the cosine or sine).
    #[wasm_bindgen(js_name = isGimbalLock)]
    pub fn is_gimbal_lock(&self, order: &str) -> Result<bool, JsError> {
        let order = EulerOrder::parse(order).map_err(js)?;
        euler::is_gimbal_lock(self.0, order).map_err(js)
    }

    /// `exp(q) = e^w (cos|v|, (v/|v|) sin|v|)`.
    pub fn exp(&self) -> Result<Quaternion, JsError> {
        finite_quaternion(quat::exp(self.0))
    }

    /// `log(q) = (ln|q|, (v/|v|) acos(w/|q|))`, any nonzero q; a negative real uses the x axis.
    pub fn log(&self) -> Result<Quaternion, JsError> {
        quat::log(self.0).map(Quaternion).map_err(js)
    }

    /// `q^t = exp(t log q)`, any nonzero q and finite t.
    pub fn pow(&self, t: f64) -> Result<Quaternion, JsError> {
        finite_quaternion(quat::pow(self.0, t).map_err(js)?)
    }

    /// Component-wise equality within `eps` (default 1e-9): `q` and `-q` are not equal here.
    pub fn equals(&self, q: &Quaternion, eps: Option<f64>) -> Result<bool, JsError> {
        Ok(quat::equals(self.0, q.0, tolerance(eps)?))
    }

    /// Whether both describe the same rotation (normalized, `q` or `-q`, within `eps`, default
    /// 1e-9). Throws for a zero quaternion, which is no rotation.
    #[wasm_bindgen(js_name = sameRotation)]
    pub fn same_rotation(&self, q: &Quaternion, eps: Option<f64>) -> Result<bool, JsError> {
        quat::same_rotation(self.0, q.0, tolerance(eps)?).map_err(js)
    }

    /// `[w, x, y, z]`.
    #[wasm_bindgen(js_name = toArray)]
    pub fn to_array(&self) -> Array {
        array(&quat::components(self.0))
    }

    /// `"w + xi + yj + zk"`, e.g. `"1 - 2i + 3j - 4k"`.
    #[wasm_bindgen(js_name = toString)]
    pub fn to_string_js(&self) -> String {
        let q = self.0;
        format!(
            "{}{}{}{}",
            crate::decimal::display(q.w),
            signed(q.x, "i"),
            signed(q.y, "j"),
            signed(q.z, "k")
        )
    }
}

#[cfg(feature = "api")]
/// A 4x4 matrix for column vectors (`v' = M v`), passed as 16 numbers row by row.
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct Matrix4(pub(crate) DMat4);

#[cfg(feature = "api")]
#[wasm_bindgen]
impl Matrix4 {
    /// The identity matrix.
    pub fn identity() -> Matrix4 {
        Matrix4(DMat4::IDENTITY)
    }

    /// A matrix from 16 finite numbers, row by row (`values[4 * row + col]`), as the lecture
    /// prints matrices. Accepts an array or a typed array. Throws for another length, or an
    /// entry that is not a finite number.
    #[wasm_bindgen(js_name = fromArray)]
    pub fn from_array(values: &JsValue) -> Result<Matrix4, JsError> {
        if !Array::is_array(values)
            && !values.is_instance_of::<js_sys::Float64Array>()
            && !values.is_instance_of::<js_sys::Float32Array>()
        {
            return Err(JsError::new(
                "Matrix4.fromArray needs an array of 16 numbers, row by row",
            ));
        }
        let items = Array::from(values);
        let mut numbers = Vec::with_capacity(items.length() as usize);
        for (index, item) in items.iter().enumerate() {
            let Some(n) = item.as_f64() else {
                return Err(JsError::new(&format!(
                    "matrix entry ({}, {}) is not a number",
                    index / 4,
                    index % 4
                )));
            };
            numbers.push(n);
        }
        matrix::from_row_major(&numbers).map(Matrix4).map_err(js)
    }

    /// The lecture's axis-angle matrix for the axis `(ax, ay, az)` (normalized first) and the
    /// angle in radians. Throws for the zero axis.
    #[wasm_bindgen(js_name = rotationAxis)]
    pub fn rotation_axis(ax: f64, ay: f64, az: f64, angle: f64) -> Result<Matrix4, JsError> {
        rotation::rotation_axis_matrix(DVec3::new(ax, ay, az), angle)
            .map(Matrix4)
            .map_err(js)
    }

    /// The lecture's `R_q` of `q` (normalized first). Throws for the zero quaternion.
    #[wasm_bindgen(js_name = rotationQuaternion)]
    pub fn rotation_quaternion(q: &Quaternion) -> Result<Matrix4, JsError> {
        rotation::rotation_quaternion(q.0).map(Matrix4).map_err(js)
    }

    /// The entry in row `row`, column `col` (0 to 3). Throws outside that range.
    pub fn get(&self, row: f64, col: f64) -> Result<f64, JsError> {
        matrix::entry(self.0, index("row", row)?, index("column", col)?).map_err(js)
    }

    /// The transpose: for a row-vector library (`v' = v M`), use the transpose of `R_q`.
    pub fn transpose(&self) -> Matrix4 {
        Matrix4(self.0.transpose())
    }

    /// The matrix product: `a.mul(b)` is `AB` (applies `B` first to a column vector).
    pub fn mul(&self, other: &Matrix4) -> Result<Matrix4, JsError> {
        let m = self.0 * other.0;
        if m.is_finite() {
            Ok(Matrix4(m))
        } else {
            Err(JsError::new(OVERFLOW))
        }
    }

    /// `M (x, y, z, 1)`, returned as `[x', y', z']` (no division by the fourth component).
    #[wasm_bindgen(js_name = transformPoint)]
    pub fn transform_point(&self, x: f64, y: f64, z: f64) -> Result<Array, JsError> {
        let p = vector("the point", x, y, z)?;
        Ok(array(&matrix::transform_point(self.0, p.x, p.y, p.z)))
    }

    /// The rotation's unit quaternion (`w >= 0`). Throws if this is not a rotation matrix.
    #[wasm_bindgen(js_name = toQuaternion)]
    pub fn to_quaternion(&self) -> Result<Quaternion, JsError> {
        rotation::matrix_to_quaternion(self.0)
            .map(Quaternion)
            .map_err(js)
    }

    /// The 16 entries row by row.
    #[wasm_bindgen(js_name = toArray)]
    pub fn to_array(&self) -> Array {
        array(&matrix::to_row_major(self.0))
    }
}

#[cfg(feature = "api")]
/// Raw component-wise `q0 + t (q1 - q0)`: no sign flip, no normalizing.
#[wasm_bindgen]
pub fn lerp(q0: &Quaternion, q1: &Quaternion, t: f64) -> Result<Quaternion, JsError> {
    interpolation::lerp(q0.0, q1.0, t)
        .map(Quaternion)
        .map_err(js)
}

#[cfg(feature = "api")]
/// Normalized lerp, flipping `q1` when `q0 . q1 < 0`.
#[wasm_bindgen]
pub fn nlerp(q0: &Quaternion, q1: &Quaternion, t: f64) -> Result<Quaternion, JsError> {
    interpolation::nlerp(q0.0, q1.0, t)
        .map(Quaternion)
        .map_err(js)
}

#[cfg(feature = "api")]
/// Slerp by the sin formula; inputs normalized first. `shortest` (default true) flips `q1` when
/// `q0 . q1 < 0`; `false` takes the long path (flips `q1` when `q0 . q1 > 0`).
#[wasm_bindgen]
pub fn slerp(
    q0: &Quaternion,
    q1: &Quaternion,
    t: f64,
    shortest: Option<bool>,
) -> Result<Quaternion, JsError> {
    interpolation::slerp(q0.0, q1.0, t, path(shortest))
        .map(Quaternion)
        .map_err(js)
}

#[cfg(feature = "api")]
/// Slerp as `q0 (q0^-1 q1)^t`; same inputs and path choice as `slerp`.
#[wasm_bindgen(js_name = slerpPower)]
pub fn slerp_power(
    q0: &Quaternion,
    q1: &Quaternion,
    t: f64,
    shortest: Option<bool>,
) -> Result<Quaternion, JsError> {
    interpolation::slerp_power(q0.0, q1.0, t, path(shortest))
        .map(Quaternion)
        .map_err(js)
}
