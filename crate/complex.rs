//! Complex numbers as the lecture introduces them: an ordered pair `z = (a, b) = a + bi`,
//! and multiplication as a 2D rotation.
//!
//! Angles are in radians, measured counter-clockwise from the positive real axis.
//!
//! The operations are named methods, as in the JS API, rather than operator traits: `div` can
//! fail and returns a `Result`, which `std::ops::Div` cannot express.
#![allow(clippy::should_implement_trait)]

use crate::error::{MathError, MathResult};

/// A complex number `a + bi` with real part `re = a` and imaginary part `im = b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Complex {
    /// The real component `a`.
    pub re: f64,
    /// The imaginary component `b`.
    pub im: f64,
}

impl Complex {
    /// The imaginary unit `i = (0, 1)`; `i * i = (-1, 0) = -1`.
    pub const I: Complex = Complex { re: 0.0, im: 1.0 };
    /// The real number one, `(1, 0)`.
    pub const ONE: Complex = Complex { re: 1.0, im: 0.0 };
    /// The real number zero, `(0, 0)`.
    pub const ZERO: Complex = Complex { re: 0.0, im: 0.0 };

    /// `z = (re, im) = re + im i`.
    pub const fn new(re: f64, im: f64) -> Complex {
        Complex { re, im }
    }

    /// Polar form back to components: `r (cos theta + i sin theta)`.
    ///
    /// Units: `theta` in radians. A negative `r` points the other way (adds pi to the angle).
    ///
    /// Example: `from_polar(2, pi/2) = 2i` (up to rounding in the real part, about 1e-16).
    pub fn from_polar(r: f64, theta: f64) -> Complex {
        Complex::new(r * theta.cos(), r * theta.sin())
    }

    /// The polar form `(r, theta)` with `r = |z|` and `theta = arg z` in (-pi, pi].
    ///
    /// At `z = 0` the angle is undefined; this returns `(0, 0)`.
    pub fn to_polar(self) -> (f64, f64) {
        (self.abs(), self.arg())
    }

    /// `(a + bi) + (c + di) = (a + c) + (b + d)i`.
    pub fn add(self, other: Complex) -> Complex {
        Complex::new(self.re + other.re, self.im + other.im)
    }

    /// `(a + bi) - (c + di) = (a - c) + (b - d)i`.
    pub fn sub(self, other: Complex) -> Complex {
        Complex::new(self.re - other.re, self.im - other.im)
    }

    /// `(a + bi)(c + di) = (ac - bd) + (ad + bc)i`.
    ///
    /// In polar form the magnitudes multiply and the angles add: multiplying by a unit complex
    /// number rotates. Example: `i * i = -1`, `(1 + 2i)(3 + 4i) = -5 + 10i`.
    pub fn mul(self, other: Complex) -> Complex {
        let (a, b, c, d) = (self.re, self.im, other.re, other.im);
        Complex::new(a * c - b * d, a * d + b * c)
    }

    /// `(a + bi) / (c + di) = (ac + bd)/(c^2 + d^2) + (bc - ad)/(c^2 + d^2) i`.
    ///
    /// In polar form the magnitudes divide and the angles subtract.
    /// Singular input: `c + di = 0` gives [`MathError::ZeroComplexDivisor`].
    /// Example: `(1 + 2i) / (3 + 4i) = 0.44 + 0.08i`.
    pub fn div(self, other: Complex) -> MathResult<Complex> {
        let (a, b, c, d) = (self.re, self.im, other.re, other.im);
        let denominator = c * c + d * d;
        if denominator == 0.0 {
            return Err(MathError::ZeroComplexDivisor);
        }
        Ok(Complex::new(
            (a * c + b * d) / denominator,
            (b * c - a * d) / denominator,
        ))
    }

    /// The conjugate `z* = a - bi`; `z z* = a^2 + b^2 = |z|^2`, a real number.
    pub fn conjugate(self) -> Complex {
        Complex::new(self.re, -self.im)
    }

    /// The magnitude `|z| = sqrt(a^2 + b^2)` (computed with `hypot`, so it neither overflows
    /// nor underflows in between). Example: `|3 + 4i| = 5`.
    pub fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }

    /// The argument (angle) `theta = atan2(b, a)` in radians, in (-pi, pi].
    ///
    /// At `z = 0` the angle is undefined; this returns 0. Example: `arg(i) = pi/2`.
    pub fn arg(self) -> f64 {
        // `+ 0.0` turns -0 into +0, so that -1 - 0i has the angle pi, not -pi.
        (self.im + 0.0).atan2(self.re)
    }
}
