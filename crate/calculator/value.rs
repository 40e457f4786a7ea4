//! What an expression evaluates to: a real number, a complex number, a quaternion or a vector.

use glam::{DQuat, DVec3};

use super::ast::number_text;
use crate::complex::Complex;
use crate::quaternion::{components, quaternion};

/// The kind of a value. Complex numbers are the quaternions `a + bi`; a vector `(x, y, z)` takes
/// part in quaternion arithmetic as the pure quaternion `(0, x, y, z)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Complex,
    Quaternion,
    Vector,
}

impl Kind {
    /// `"real"`, `"complex"`, `"quaternion"` or `"vector"`.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "real",
            Kind::Complex => "complex",
            Kind::Quaternion => "quaternion",
            Kind::Vector => "vector",
        }
    }

    /// The kind of a sum or difference: the larger of the two number systems; a vector plus a
    /// vector is a vector, a vector plus anything else a quaternion (`s + v = (s, v)`).
    pub fn join(self, other: Kind) -> Kind {
        use Kind::*;
        match (self, other) {
            (Vector, Vector) => Vector,
            (Vector, _) | (_, Vector) => Quaternion,
            (Quaternion, _) | (_, Quaternion) => Quaternion,
            (Complex, _) | (_, Complex) => Complex,
            (Real, Real) => Real,
        }
    }

    /// As an operand of a product or a function of quaternions: a vector is a pure quaternion.
    pub fn as_number(self) -> Kind {
        if self == Kind::Vector {
            Kind::Quaternion
        } else {
            self
        }
    }
}

/// A value: its kind and its components as a quaternion `(w, x, y, z)` (a real number is
/// `(w, 0, 0, 0)`, a complex number `(a, b, 0, 0)`, a vector `(0, x, y, z)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Value {
    pub kind: Kind,
    pub q: DQuat,
}

impl Value {
    pub fn real(x: f64) -> Value {
        Value {
            kind: Kind::Real,
            q: quaternion(x, 0.0, 0.0, 0.0),
        }
    }

    pub fn complex(z: Complex) -> Value {
        Value {
            kind: Kind::Complex,
            q: quaternion(z.re, z.im, 0.0, 0.0),
        }
    }

    pub fn quaternion(q: DQuat) -> Value {
        Value {
            kind: Kind::Quaternion,
            q,
        }
    }

    pub fn vector(v: DVec3) -> Value {
        Value {
            kind: Kind::Vector,
            q: quaternion(0.0, v.x, v.y, v.z),
        }
    }

    /// A value of `kind` with the components of `q` (the parts `kind` has no room for dropped).
    pub fn of_kind(kind: Kind, q: DQuat) -> Value {
        let [w, x, y, z] = components(q);
        let q = match kind {
            Kind::Real => quaternion(w, 0.0, 0.0, 0.0),
            Kind::Complex => quaternion(w, x, 0.0, 0.0),
            Kind::Quaternion => q,
            Kind::Vector => quaternion(0.0, x, y, z),
        };
        Value { kind, q }
    }

    /// The real number (the `w` component).
    pub fn re(&self) -> f64 {
        self.q.w
    }

    pub fn as_complex(&self) -> Complex {
        Complex::new(self.q.w, self.q.x)
    }

    pub fn vector_part(&self) -> DVec3 {
        DVec3::new(self.q.x, self.q.y, self.q.z)
    }

    /// The components that the kind has: `[x]`, `[a, b]`, `[w, x, y, z]` or `[x, y, z]`.
    pub fn components(&self) -> Vec<f64> {
        let [w, x, y, z] = components(self.q);
        match self.kind {
            Kind::Real => vec![w],
            Kind::Complex => vec![w, x],
            Kind::Quaternion => vec![w, x, y, z],
            Kind::Vector => vec![x, y, z],
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        components(self.q).iter().all(|c| c.is_finite())
    }

    /// The value in the calculator's syntax, every digit kept: `"5"`, `"3 - 4i"`,
    /// `"1 + 2i - 3j + 0.5k"`, `"(1, 2, 3)"`.
    pub fn text(&self) -> String {
        let [w, x, y, z] = components(self.q);
        let n = number_text;
        let signed = |v: f64, unit: &str| {
            if v < 0.0 {
                format!(" - {}{unit}", number_text(-v))
            } else {
                format!(" + {}{unit}", number_text(v))
            }
        };
        match self.kind {
            Kind::Real => n(w),
            Kind::Complex => format!("{}{}", n(w), signed(x, "i")),
            Kind::Quaternion => format!(
                "{}{}{}{}",
                n(w),
                signed(x, "i"),
                signed(y, "j"),
                signed(z, "k")
            ),
            Kind::Vector => format!("({}, {}, {})", n(x), n(y), n(z)),
        }
    }
}
