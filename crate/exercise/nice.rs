//! "Nice" numbers: the exact forms a problem's numbers are shown in (`1/2`, `√3/2`, `π/3`, `60°`).
//!
//! A number is recognised by checking whether `x d / r` is a small integer for a denominator `d`
//! and a root `r` (1, √2, √3, √6); otherwise it is shown with 4 decimals. The checks have a margin
//! of 1e-9, far above the last-bit differences between native and WebAssembly `sin`/`cos`, so the
//! text is the same on both.

use std::f64::consts::PI;

const ROOTS: [(f64, &str, &str); 4] = [
    (1.0, "", ""),
    (std::f64::consts::SQRT_2, "√2", "\\sqrt{2}"),
    (1.732_050_807_568_877_2, "√3", "\\sqrt{3}"),
    (2.449_489_742_783_178, "√6", "\\sqrt{6}"),
];

/// `x` as exact text and as TeX: `(text, tex)`, e.g. `(0.7071...) -> ("√2/2", "\tfrac{\sqrt{2}}{2}")`.
pub fn number(x: f64) -> (String, String) {
    if x.abs() < 1e-12 {
        return ("0".into(), "0".into());
    }
    let sign = if x < 0.0 { "-" } else { "" };
    let a = x.abs();
    for d in [1.0, 2.0, 3.0, 4.0, 6.0, 9.0, 12.0] {
        for (r, rt, rtex) in ROOTS {
            let n = a * d / r;
            let m = n.round();
            if (1.0..=24.0).contains(&m) && (n - m).abs() < 1e-9 {
                let m = m as i64;
                let top = match (m, rt.is_empty()) {
                    (_, true) => m.to_string(),
                    (1, false) => rt.to_string(),
                    (_, false) => format!("{m}{rt}"),
                };
                let top_tex = match (m, rt.is_empty()) {
                    (_, true) => m.to_string(),
                    (1, false) => rtex.to_string(),
                    (_, false) => format!("{m}{rtex}"),
                };
                return if d == 1.0 {
                    (format!("{sign}{top}"), format!("{sign}{top_tex}"))
                } else {
                    (
                        format!("{sign}{top}/{}", d as i64),
                        format!("{sign}\\tfrac{{{top_tex}}}{{{}}}", d as i64),
                    )
                };
            }
        }
    }
    let t = crate::decimal::fixed(x, 4);
    (t.clone(), t)
}

/// Exact text of `x`.
pub fn text(x: f64) -> String {
    number(x).0
}

/// TeX of `x`.
pub fn tex(x: f64) -> String {
    number(x).1
}

/// An angle `n π / d` radians, kept as its fraction so that its text is exact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Angle {
    pub num: i32,
    pub den: i32,
}

impl Angle {
    pub const fn new(num: i32, den: i32) -> Angle {
        Angle { num, den }
    }

    /// The angle in radians: `num π / den`.
    pub fn radians(self) -> f64 {
        self.num as f64 * PI / self.den as f64
    }

    /// The angle in degrees as a whole number (every table angle is a whole number of degrees).
    pub fn degrees(self) -> i32 {
        self.num * 180 / self.den
    }

    /// `"60°"`.
    pub fn degrees_text(self) -> String {
        format!("{}°", self.degrees())
    }

    /// `"π/3"`, `"-2π/3"`, `"π"`, `"0"`.
    pub fn radians_text(self) -> String {
        let g = gcd(self.num.abs(), self.den);
        let (n, d) = (self.num / g.max(1), self.den / g.max(1));
        let sign = if n < 0 { "-" } else { "" };
        let top = match n.abs() {
            0 => return "0".into(),
            1 => "π".to_string(),
            m => format!("{m}π"),
        };
        if d == 1 {
            format!("{sign}{top}")
        } else {
            format!("{sign}{top}/{d}")
        }
    }

    /// `"\\tfrac{\\pi}{3}"`.
    pub fn radians_tex(self) -> String {
        let g = gcd(self.num.abs(), self.den).max(1);
        let (n, d) = (self.num / g, self.den / g);
        let sign = if n < 0 { "-" } else { "" };
        let top = match n.abs() {
            0 => return "0".into(),
            1 => "\\pi".to_string(),
            m => format!("{m}\\pi"),
        };
        if d == 1 {
            format!("{sign}{top}")
        } else {
            format!("{sign}\\tfrac{{{top}}}{{{d}}}")
        }
    }
}

fn gcd(a: i32, b: i32) -> i32 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// A quaternion `(w, x, y, z)` as exact text: `"(√2/2, 0, 0, √2/2)"`.
pub fn tuple(c: &[f64]) -> String {
    let parts: Vec<String> = c.iter().map(|x| text(*x)).collect();
    format!("({})", parts.join(", "))
}

/// The same as TeX.
pub fn tuple_tex(c: &[f64]) -> String {
    let parts: Vec<String> = c.iter().map(|x| tex(*x)).collect();
    format!("\\left({}\\right)", parts.join(", "))
}

/// A number with up to 4 decimals, trailing zeros dropped (for the preview and messages).
pub fn short(x: f64) -> String {
    crate::calculator::steps::number(x, 4)
}

/// Components with [`short`], in parentheses.
pub fn short_tuple(c: &[f64]) -> String {
    let parts: Vec<String> = c.iter().map(|x| short(*x)).collect();
    format!("({})", parts.join(", "))
}
