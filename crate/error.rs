//! The one error type of the core: every way an input can be outside what a formula accepts.
//!
//! The messages are written for a student reading them in the browser console or in the
//! playground's message line: they say what was wrong and, where it helps, what to do instead.
//! The bindings turn each into a thrown JavaScript `Error` with this text.

use std::fmt;

/// Why a formula of the lecture cannot be applied to the given input.
#[derive(Debug, Clone, PartialEq)]
pub enum MathError {
    /// A component, angle or parameter is NaN or infinite. `what` names it.
    NotFinite { what: String },
    /// `q^-1 = q* / |q|^2` and `q / |q|` need `|q| > 0`. `operation` names what was attempted.
    ZeroQuaternion { operation: &'static str },
    /// `z1 / z2` needs `c^2 + d^2 > 0`.
    ZeroComplexDivisor,
    /// An axis-angle rotation needs a direction; `(0, 0, 0)` has none.
    ZeroAxis,
    /// An Euler order that is not one of glam's 24 `EulerRot` names.
    UnknownEulerOrder { given: String },
    /// A matrix that is not a rotation (orthonormal, determinant +1, last row and column 0 0 0 1).
    NotARotation { reason: String },
    /// An array of the wrong length was passed where a fixed number of values is needed.
    WrongLength {
        what: &'static str,
        expected: usize,
        given: usize,
    },
    /// A batch buffer whose length is not a whole number of items (4 floats per quaternion,
    /// 3 per vector).
    NotAMultiple {
        what: &'static str,
        multiple: usize,
        given: usize,
    },
    /// A size or ratio that must be greater than zero. `what` names it.
    NotPositive { what: String },
    /// A row or column index outside 0..=3.
    IndexOutOfRange { row: usize, col: usize },
    /// The stereographic projection from −1 sends −1 (and the points a hair from it) to
    /// infinity.
    ProjectionPoint,
}

impl fmt::Display for MathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MathError::NotFinite { what } => write!(
                f,
                "{what} must be a finite number (NaN and Infinity are not allowed)"
            ),
            MathError::ZeroQuaternion { operation } => write!(
                f,
                "cannot {operation} the zero quaternion (0, 0, 0, 0): its norm |q| is 0, and this needs |q| > 0"
            ),
            MathError::ZeroComplexDivisor => write!(
                f,
                "cannot divide by the complex number 0: the formula divides by c^2 + d^2, which is 0"
            ),
            MathError::ZeroAxis => write!(
                f,
                "the rotation axis (0, 0, 0) has no direction: give an axis with at least one nonzero component"
            ),
            MathError::UnknownEulerOrder { given } => write!(
                f,
                "unknown Euler order \"{given}\": use one of XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ (intrinsic) or the same with the suffix Ex (extrinsic), e.g. \"XYZEx\""
            ),
            MathError::NotARotation { reason } => write!(f, "this matrix is not a rotation: {reason}"),
            MathError::WrongLength { what, expected, given } => {
                write!(f, "{what} needs exactly {expected} numbers, but {given} were given")
            }
            MathError::NotAMultiple { what, multiple, given } => write!(
                f,
                "{what} must be a multiple of {multiple} numbers long, but {given} numbers were given"
            ),
            MathError::NotPositive { what } => write!(f, "{what} must be greater than 0"),
            MathError::IndexOutOfRange { row, col } => write!(
                f,
                "matrix entry ({row}, {col}) does not exist: row and column go from 0 to 3"
            ),
            MathError::ProjectionPoint => write!(
                f,
                "q = -1 is the projection point: the stereographic projection s(q) = (x, y, z)/(1 + w) divides by 1 + w = 0, so its image is at infinity; use any other unit quaternion"
            ),
        }
    }
}

impl std::error::Error for MathError {}

/// Result of a formula that can reject its input.
pub type MathResult<T> = Result<T, MathError>;

/// Checks that `value` is finite, naming it in the error.
pub(crate) fn finite(what: &str, value: f64) -> MathResult<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MathError::NotFinite {
            what: what.to_string(),
        })
    }
}
