//! The test cases of an exported file, computed by the core's own formulas.
//!
//! Every expected value comes from the lecture's formulas as the core implements them
//! ([`crate::quaternion`], [`crate::rotation`], [`crate::interpolation`], [`crate::euler`]); the
//! writers ([`super::cpp`], [`super::csharp`], [`super::shader`]) only print them. Quaternions
//! are in the lecture's order (w, x, y, z), angles in radians unless the convention says
//! degrees, and a matrix is given as the 16 entries the target library holds at (row, col):
//! `R_q` for column-vector libraries, its transpose for row-vector ones (the course library).

use std::f64::consts::PI;

use glam::{DQuat, DVec3};

use crate::decimal::display;
use crate::euler::{from_euler, EulerOrder};
use crate::interpolation::{slerp, Path};
use crate::matrix::to_rows;
use crate::quaternion::{
    components, conjugate, hamilton_product, inverse, neg, norm, normalize, quaternion,
    rotate_vector, I, IDENTITY, J, K,
};
use crate::rotation::{rotation_axis, rotation_quaternion};
use crate::MathResult;

use super::Convention;

/// What a case calls in the student's library, with its inputs.
#[derive(Debug, Clone, PartialEq)]
pub enum Operation {
    /// The Hamilton product `pq`.
    Product { p: [f64; 4], q: [f64; 4] },
    /// The conjugate `q*`.
    Conjugate { q: [f64; 4] },
    /// The inverse `q^-1 = q* / |q|^2`.
    Inverse { q: [f64; 4] },
    /// The norm `|q|`.
    Norm { q: [f64; 4] },
    /// `Quaternion::RotationAxis(axis, angle)`, the angle in radians, the axis a unit vector.
    RotationAxis { axis: [f64; 3], angle: f64 },
    /// `Matrix4::RotationQuaternion(q)`, q a unit quaternion.
    RotationQuaternion { q: [f64; 4] },
    /// Rotating the vector `v` by the unit quaternion `q`.
    Rotate { q: [f64; 4], v: [f64; 3] },
    /// `Slerp(q0, q1, t)` of two unit quaternions.
    Slerp { q0: [f64; 4], q1: [f64; 4], t: f64 },
    /// The convention's Euler constructor, the three arguments in its order and unit.
    FromEuler { args: [f64; 3] },
}

/// What a case expects back.
#[derive(Debug, Clone, PartialEq)]
pub enum Expected {
    /// A quaternion (w, x, y, z); `either_sign` accepts `-q` too (the same rotation).
    Quaternion { value: [f64; 4], either_sign: bool },
    /// A vector (x, y, z).
    Vector([f64; 3]),
    /// A number.
    Scalar(f64),
    /// The 16 entries as the library holds them at (row, col): `rows[row][col]`.
    Matrix([[f64; 4]; 4]),
}

/// One test case: a name, the formula it checks, what to call, what to expect, and how close.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// An identifier (letters, digits, `_`), unique in the file: `product_ij_is_k`.
    pub id: String,
    /// What the case claims, in the lecture's words: `"ij = k"`.
    pub title: String,
    /// The lecture's formula (and section) the case checks; printed when the case fails.
    pub formula: &'static str,
    /// The largest absolute difference allowed per component.
    pub tolerance: f64,
    /// What to call.
    pub operation: Operation,
    /// What it must return.
    pub expected: Expected,
}

/// A small seeded generator (SplitMix64): the same cases for the same seed on every target.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi), rounded to 6 decimals so the printed inputs are short and exact
    /// enough for a float library.
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        ((lo + (hi - lo) * unit) * 1e6).round() / 1e6
    }

    /// A unit vector: a random direction (rejecting short draws), normalized.
    fn axis(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            );
            let l = v.length();
            if l > 0.2 && l <= 1.0 {
                return v / l;
            }
        }
    }

    /// A unit quaternion from a random axis and an angle in (0.3, 2.8) radians.
    fn rotation(&mut self) -> MathResult<DQuat> {
        let axis = self.axis();
        let angle = self.range(0.3, 2.8);
        rotation_axis(axis, angle)
    }
}

// The formulas, as the lecture writes them (quaternions-lecture.md), printed by failing cases.
const SPECIAL: &str = "the special products i^2 = j^2 = k^2 = ijk = -1, ij = k, ji = -k, jk = i, kj = -i, ki = j, ik = -j (lecture: Special Products)";
const HAMILTON: &str = "the Hamilton product (5.10): pq = (p0q0 - p1q1 - p2q2 - p3q3, p0q1 + p1q0 + p2q3 - p3q2, p0q2 - p1q3 + p2q0 + p3q1, p0q3 + p1q2 - p2q1 + p3q0), not commutative (lecture: Hamilton Product)";
const CONJ: &str = "the conjugate q* = (q0, -q1, -q2, -q3) (lecture: Conjugate and Norm)";
const NORM: &str = "the norm |q| = sqrt(q0^2 + q1^2 + q2^2 + q3^2) (lecture: Conjugate and Norm)";
const INVERSE: &str =
    "the inverse q^-1 = q* / |q|^2, which is q* only when |q| = 1 (lecture: Inverse)";
const AXIS_ANGLE: &str = "RotationAxis: q_w = cos(theta/2), q_xyz = v sin(theta/2), theta in radians (lecture: Axis-Angle Quaternion)";
const RQ_ROW: &str = "Matrix4::RotationQuaternion: the transpose of R_q, because the course library multiplies row vectors v' = v M (lecture: 'we need to transpose this for our math library!')";
const RQ_COL: &str = "R_q = [1-2y^2-2z^2, 2xy-2wz, 2xz+2wy; 2xy+2wz, 1-2x^2-2z^2, 2yz-2wx; 2xz-2wy, 2yz+2wx, 1-2x^2-2y^2] for column vectors v' = R_q v (lecture: Quaternion Rotation Matrix)";
const ROTATE: &str = "rotating v by q: v' = q v q^-1 = R_q v (lecture: Quaternion Rotation Matrix)";
const SLERP: &str = "Slerp(p0, p1, t) = sin((1-t)Omega)/sin(Omega) p0 + sin(t Omega)/sin(Omega) p1, Omega = arccos(p0 . p1), p1 negated first when Dot(p0, p1) < 0 (lecture: Quaternion Slerp)";
const SLERP_NEAR: &str = "Slerp of nearly equal inputs: sin(Omega) is close to 0, so the weights need care (a fall-back to lerp or nlerp is fine) (lecture: Quaternion Slerp)";
const SLERP_SIGN: &str = "Slerp direction: when Dot(p0, p1) < 0, negate p1 so the turn is the short one (lecture: Quaternion Slerp, 'you may need to determine the Slerp direction')";

/// Tolerances, per kind of case, for a library in 32-bit floats (24-bit mantissa, about 6e-8
/// relative): exact inputs through a few products, a few roundings of the largest magnitude;
/// trigonometry and normalizing in float, about 1e-6; slerp's weights, a little more.
const TOL_EXACT: f64 = 1e-6;
const TOL_TRIG: f64 = 1e-5;
const TOL_SLERP: f64 = 2e-5;

fn q4(q: DQuat) -> [f64; 4] {
    components(q)
}

fn v3(v: DVec3) -> [f64; 3] {
    v.to_array()
}

/// Every case of a file for `convention` and `seed`, in a fixed order.
///
/// Errors: none for valid conventions (every input here is a nonzero, finite quaternion or a
/// unit axis); the `MathResult` carries the core's error should that ever change.
pub fn cases(convention: &Convention, seed: u32) -> MathResult<Vec<Case>> {
    let mut rng = Rng(u64::from(seed) ^ 0x5157_5054_4553_5453);
    let mut out = Vec::new();
    let mut push = |id: &str, title: String, formula, tolerance, operation, expected| {
        out.push(Case {
            id: id.to_string(),
            title,
            formula,
            tolerance,
            operation,
            expected,
        })
    };
    let quat = |value: DQuat| Expected::Quaternion {
        value: q4(value),
        either_sign: false,
    };

    // The i/j/k table.
    let units = [("1", IDENTITY), ("i", I), ("j", J), ("k", K)];
    let table = [
        (1, 1),
        (2, 2),
        (3, 3),
        (1, 2),
        (2, 1),
        (2, 3),
        (3, 2),
        (3, 1),
        (1, 3),
    ];
    for (a, b) in table {
        let (na, pa) = units[a];
        let (nb, pb) = units[b];
        let r = hamilton_product(pa, pb);
        let name = unit_name(r);
        push(
            &format!("product_{na}{nb}_is_{}", name.replace('-', "minus_")),
            format!("{na}{nb} = {name}"),
            SPECIAL,
            TOL_EXACT,
            Operation::Product {
                p: q4(pa),
                q: q4(pb),
            },
            quat(r),
        );
    }

    // Products in both orders: the lecture's example and a seeded pair.
    let p = quaternion(1.0, 2.0, 3.0, 4.0);
    let q = quaternion(5.0, 6.0, 7.0, 8.0);
    let big = 6e-5; // magnitudes up to 60: 60 times TOL_EXACT
    push(
        "product_pq",
        "(1, 2, 3, 4)(5, 6, 7, 8) = (-60, 12, 30, 24)".into(),
        HAMILTON,
        big,
        Operation::Product { p: q4(p), q: q4(q) },
        quat(hamilton_product(p, q)),
    );
    push(
        "product_qp",
        "(5, 6, 7, 8)(1, 2, 3, 4) = (-60, 20, 14, 32): qp differs from pq".into(),
        HAMILTON,
        big,
        Operation::Product { p: q4(q), q: q4(p) },
        quat(hamilton_product(q, p)),
    );
    let a = quaternion(
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
    );
    let b = quaternion(
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
    );
    push(
        "product_seeded_ab",
        "ab for two seeded quaternions".into(),
        HAMILTON,
        16.0 * TOL_EXACT,
        Operation::Product { p: q4(a), q: q4(b) },
        quat(hamilton_product(a, b)),
    );
    push(
        "product_seeded_ba",
        "ba for the same pair, the other order".into(),
        HAMILTON,
        16.0 * TOL_EXACT,
        Operation::Product { p: q4(b), q: q4(a) },
        quat(hamilton_product(b, a)),
    );

    // Conjugate, norm, inverse (of non-unit quaternions).
    push(
        "conjugate",
        "(1, 2, 3, 4)* = (1, -2, -3, -4)".into(),
        CONJ,
        TOL_EXACT,
        Operation::Conjugate { q: q4(p) },
        quat(conjugate(p)),
    );
    push(
        "norm",
        "|(1, 2, 3, 4)| = sqrt(30)".into(),
        NORM,
        TOL_TRIG,
        Operation::Norm { q: q4(p) },
        Expected::Scalar(norm(p)),
    );
    push(
        "norm_seeded",
        "|a| for the seeded a".into(),
        NORM,
        TOL_TRIG,
        Operation::Norm { q: q4(a) },
        Expected::Scalar(norm(a)),
    );
    push(
        "inverse_non_unit",
        "(1, 2, 3, 4)^-1 = (1, -2, -3, -4) / 30, not the conjugate".into(),
        INVERSE,
        TOL_EXACT,
        Operation::Inverse { q: q4(p) },
        quat(inverse(p)?),
    );
    push(
        "inverse_seeded",
        "a^-1 for the seeded a, |a| != 1".into(),
        INVERSE,
        TOL_TRIG,
        Operation::Inverse { q: q4(a) },
        quat(inverse(a)?),
    );
    let unit = rng.rotation()?;
    push(
        "inverse_unit_is_conjugate",
        "for |q| = 1, q^-1 = q*".into(),
        INVERSE,
        TOL_TRIG,
        Operation::Inverse { q: q4(unit) },
        quat(conjugate(unit)),
    );

    // RotationAxis at 0, pi/2, pi, 2 pi about z, a diagonal axis, and seeded axes.
    let z = DVec3::Z;
    for (id, label, angle) in [
        ("rotation_axis_0", "0", 0.0),
        ("rotation_axis_half_pi", "pi/2", PI / 2.0),
        ("rotation_axis_pi", "pi", PI),
        ("rotation_axis_two_pi", "2 pi", 2.0 * PI),
    ] {
        let r = rotation_axis(z, angle)?;
        push(
            id,
            format!(
                "RotationAxis((0, 0, 1), {label}) = ({}, 0, 0, {})",
                short(r.w),
                short(r.z)
            ),
            AXIS_ANGLE,
            TOL_TRIG,
            Operation::RotationAxis { axis: v3(z), angle },
            quat(r),
        );
    }
    let diagonal = DVec3::ONE.normalize();
    let r = rotation_axis(diagonal, 2.0 * PI / 3.0)?;
    push(
        "rotation_axis_diagonal",
        "RotationAxis((1, 1, 1)/sqrt 3, 2 pi/3) = (1/2, 1/2, 1/2, 1/2)".into(),
        AXIS_ANGLE,
        TOL_TRIG,
        Operation::RotationAxis {
            axis: v3(diagonal),
            angle: 2.0 * PI / 3.0,
        },
        quat(r),
    );
    for n in 1..=2 {
        let axis = rng.axis();
        let angle = rng.range(-3.0, 3.0);
        push(
            &format!("rotation_axis_seeded_{n}"),
            format!("RotationAxis of a seeded axis and angle {}", display(angle)),
            AXIS_ANGLE,
            TOL_TRIG,
            Operation::RotationAxis {
                axis: v3(axis),
                angle,
            },
            quat(rotation_axis(axis, angle)?),
        );
    }

    // R_q, in the library's layout.
    let (rq_formula, rq_what) = if convention.row_vectors {
        (RQ_ROW, "R_q transposed")
    } else {
        (RQ_COL, "R_q")
    };
    let quarter = rotation_axis(z, PI / 2.0)?;
    let seeded = rng.rotation()?;
    for (id, title, q) in [
        (
            "rotation_quaternion_quarter_turn_z",
            format!("RotationQuaternion of 90 degrees about z is {rq_what}"),
            quarter,
        ),
        (
            "rotation_quaternion_seeded",
            format!("RotationQuaternion of a seeded rotation is {rq_what}"),
            seeded,
        ),
    ] {
        let m = rotation_quaternion(q)?;
        let m = if convention.row_vectors {
            m.transpose()
        } else {
            m
        };
        push(
            id,
            title,
            rq_formula,
            TOL_TRIG,
            Operation::RotationQuaternion { q: q4(q) },
            Expected::Matrix(to_rows(m)),
        );
    }

    // Rotating vectors.
    let third = rotation_axis(DVec3::ONE, 2.0 * PI / 3.0)?;
    let v = DVec3::new(
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
    );
    for (id, title, q, v) in [
        (
            "rotate_x_by_quarter_turn_z",
            "90 degrees about z takes (1, 0, 0) to (0, 1, 0)".to_string(),
            quarter,
            DVec3::X,
        ),
        (
            "rotate_x_by_third_turn_diagonal",
            "120 degrees about (1, 1, 1) takes (1, 0, 0) to (0, 1, 0)".to_string(),
            third,
            DVec3::X,
        ),
        (
            "rotate_seeded",
            "a seeded rotation of a seeded vector".to_string(),
            seeded,
            v,
        ),
    ] {
        push(
            id,
            title,
            ROTATE,
            2.0 * TOL_TRIG,
            Operation::Rotate { q: q4(q), v: v3(v) },
            Expected::Vector(v3(rotate_vector(q, v)?)),
        );
    }

    // Slerp at t = 0, 0.25, 0.5, 1; nearly equal; opposite signs.
    let either = |value: DQuat| Expected::Quaternion {
        value: q4(value),
        either_sign: true,
    };
    for (id, t) in [
        ("slerp_t0", 0.0),
        ("slerp_t025", 0.25),
        ("slerp_t05", 0.5),
        ("slerp_t1", 1.0),
    ] {
        push(
            id,
            format!(
                "Slerp(1, 90 degrees about z, {}) = {} degrees about z",
                display(t),
                display(90.0 * t)
            ),
            SLERP,
            TOL_SLERP,
            Operation::Slerp {
                q0: q4(IDENTITY),
                q1: q4(quarter),
                t,
            },
            either(slerp(IDENTITY, quarter, t, Path::Shortest)?),
        );
    }
    let start = rng.rotation()?;
    let nudge = rotation_axis(rng.axis(), 2e-3)?;
    let near = normalize(hamilton_product(nudge, start))?;
    push(
        "slerp_nearly_equal",
        "Slerp halfway between two rotations 0.002 rad apart".into(),
        SLERP_NEAR,
        TOL_SLERP,
        Operation::Slerp {
            q0: q4(start),
            q1: q4(near),
            t: 0.5,
        },
        either(slerp(start, near, 0.5, Path::Shortest)?),
    );
    let x30 = rotation_axis(DVec3::X, PI / 6.0)?;
    let x150 = neg(rotation_axis(DVec3::X, 5.0 * PI / 6.0)?);
    for (id, t) in [
        ("slerp_opposite_sign_t05", 0.5),
        ("slerp_opposite_sign_t025", 0.25),
    ] {
        push(
            id,
            format!(
                "Slerp(30 degrees about x, -(150 degrees about x), {}): Dot < 0, so the short way",
                display(t)
            ),
            SLERP_SIGN,
            TOL_SLERP,
            Operation::Slerp {
                q0: q4(x30),
                q1: q4(x150),
                t,
            },
            either(slerp(x30, x150, t, Path::Shortest)?),
        );
    }
    let s0 = rng.rotation()?;
    let s1 = neg(rng.rotation()?);
    let ts = rng.range(0.1, 0.9);
    push(
        "slerp_seeded",
        format!("Slerp of two seeded rotations at t = {}", display(ts)),
        SLERP,
        TOL_SLERP,
        Operation::Slerp {
            q0: q4(s0),
            q1: q4(s1),
            t: ts,
        },
        either(slerp(s0, s1, ts, Path::Shortest)?),
    );

    // Euler angles in the convention's order and unit.
    if let Some(euler) = &convention.euler {
        let order = EulerOrder::parse(euler.order)?;
        let fixed = [0.3, -0.5, 1.1];
        let random = [
            rng.range(-1.4, 1.4),
            rng.range(-1.4, 1.4),
            rng.range(-1.4, 1.4),
        ];
        for (id, radians) in [("euler_fixed", fixed), ("euler_seeded", random)] {
            let [a, b, c] = euler.slots.map(|i| radians[i]);
            let scale = if euler.degrees { 180.0 / PI } else { 1.0 };
            let args = radians.map(|r| r * scale);
            push(
                id,
                format!(
                    "{}({}, {}, {})",
                    euler.function,
                    short(args[0]),
                    short(args[1]),
                    short(args[2])
                ),
                euler.formula,
                TOL_TRIG,
                Operation::FromEuler { args },
                either(from_euler(order, a, b, c)?),
            );
        }
    }
    Ok(out)
}

/// `"k"`, `"-k"`, `"-1"` for a signed basis quaternion.
fn unit_name(q: DQuat) -> String {
    let names = ["1", "i", "j", "k"];
    let c = components(q);
    let (index, value) = c.iter().enumerate().fold((0, 0.0_f64), |best, (i, v)| {
        if v.abs() > best.1.abs() {
            (i, *v)
        } else {
            best
        }
    });
    let sign = if value < 0.0 { "-" } else { "" };
    format!("{sign}{}", names[index])
}

/// A number for a title: at most 6 decimals, no trailing zeros, no `-0`.
pub(crate) fn short(value: f64) -> String {
    let rounded = (value * 1e6).round() / 1e6 + 0.0;
    display(rounded)
}
