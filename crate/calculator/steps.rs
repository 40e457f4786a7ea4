//! The working shown: the lecture's formulas with the numbers in, line by line.
//!
//! - A product of two quaternions: the distributive law term by term with the special products
//!   `i² = j² = k² = -1`, `ij = k`, `jk = i`, `ki = j`, `ji = -k`, `kj = -i`, `ik = -j`, then the
//!   four components of formula (5.10), and the matrix form `pq = P q`.
//! - A product and a quotient of complex numbers: `(ac - bd) + (ad + bc)i` and
//!   `(ac + bd)/(c² + d²) + (bc - ad)/(c² + d²) i`.
//! - An inverse: `q^-1 = q* / |q|²`.
//!
//! Numbers are written with at most `digits` decimals (trailing zeros dropped).

use glam::DQuat;

use crate::complex::Complex;
use crate::matrix::to_row_major;
use crate::quaternion::{components, conjugate, norm_squared, product_matrix};

/// The matrix form of a product: `pq = P q`, with `P` row by row (16 numbers).
#[derive(Debug, Clone, PartialEq)]
pub struct ProductMatrix {
    pub left: [f64; 16],
    pub right: [f64; 4],
    pub result: [f64; 4],
}

/// One piece of working: a title (which subexpression), lines of text, and for a quaternion
/// product its matrix form.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    pub title: String,
    pub lines: Vec<String>,
    pub matrix: Option<ProductMatrix>,
}

/// `v` with at most `digits` decimals, trailing zeros dropped, no `-0`; very large or very small
/// numbers in exponent form.
pub fn number(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return crate::decimal::display(v);
    }
    let a = v.abs();
    let text = if a != 0.0 && (a >= 1e15 || a < 0.5 * 10f64.powi(-(digits as i32))) {
        let s = crate::decimal::exponent(v, digits);
        match s.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim(mantissa)),
            None => s,
        }
    } else {
        trim(&crate::decimal::fixed(v, digits))
    };
    if text == "-0" {
        "0".to_string()
    } else {
        text
    }
}

fn trim(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// A number as a factor: negative numbers in parentheses, `(-6)`.
fn factor(v: f64, digits: usize) -> String {
    let s = number(v, digits);
    if s.starts_with('-') {
        format!("({s})")
    } else {
        s
    }
}

const UNITS: [&str; 4] = ["", "i", "j", "k"];

/// A coefficient times a unit name: `2i`, `-i`, `5`, `12ij`.
fn term(coefficient: f64, unit: &str, digits: usize) -> String {
    if unit.is_empty() {
        return number(coefficient, digits);
    }
    match number(coefficient, digits).as_str() {
        "1" => unit.to_string(),
        "-1" => format!("-{unit}"),
        s => format!("{s}{unit}"),
    }
}

/// Terms joined into a sum with the signs folded in: `10i - 12 + 14k`. An empty sum is `0`.
fn sum(terms: &[String]) -> String {
    let mut out = String::new();
    for t in terms {
        if out.is_empty() {
            out.push_str(t);
        } else if let Some(rest) = t.strip_prefix('-') {
            out.push_str(" - ");
            out.push_str(rest);
        } else {
            out.push_str(" + ");
            out.push_str(t);
        }
    }
    if out.is_empty() {
        "0".to_string()
    } else {
        out
    }
}

/// `q` as a sum of its nonzero terms `w + xi + yj + zk` (`0` if all are zero).
pub fn quaternion_sum(q: DQuat, digits: usize) -> String {
    let terms: Vec<String> = components(q)
        .iter()
        .zip(UNITS)
        .filter(|(c, _)| number(**c, digits) != "0")
        .map(|(c, u)| term(*c, u, digits))
        .collect();
    sum(&terms)
}

/// `a + bi` with both parts shown.
pub fn complex_text(z: Complex, digits: usize) -> String {
    let im = number(z.im, digits);
    match im.strip_prefix('-') {
        Some(rest) => format!("{} - {rest}i", number(z.re, digits)),
        None => format!("{} + {im}i", number(z.re, digits)),
    }
}

/// The product of two basis units (0 = 1, 1 = i, 2 = j, 3 = k): its sign and unit.
/// `i² = j² = k² = -1`, `ij = k`, `jk = i`, `ki = j`, `ji = -k`, `kj = -i`, `ik = -j`.
fn unit_product(a: usize, b: usize) -> (f64, usize) {
    match (a, b) {
        (0, b) => (1.0, b),
        (a, 0) => (1.0, a),
        (a, b) if a == b => (-1.0, 0),
        (1, 2) => (1.0, 3),
        (2, 3) => (1.0, 1),
        (3, 1) => (1.0, 2),
        (2, 1) => (-1.0, 3),
        (3, 2) => (-1.0, 1),
        (1, 3) => (-1.0, 2),
        _ => (1.0, 0),
    }
}

/// The unit pair as written before the special products are applied: `i²`, `ij`, `k`.
fn unit_pair(a: usize, b: usize) -> String {
    match (a, b) {
        (0, b) => UNITS[b % 4].to_string(),
        (a, 0) => UNITS[a % 4].to_string(),
        (a, b) if a == b => format!("{}²", UNITS[a % 4]),
        (a, b) => format!("{}{}", UNITS[a % 4], UNITS[b % 4]),
    }
}

/// The working of the Hamilton product `pq = result`: term by term, then (5.10), then `P q`.
pub fn quaternion_product(title: String, p: DQuat, q: DQuat, result: DQuat, digits: usize) -> Step {
    let pc = components(p);
    let qc = components(q);
    let nonzero =
        |c: &[f64; 4]| -> Vec<usize> { (0..4).filter(|&n| number(c[n], digits) != "0").collect() };
    let (pn, qn) = (nonzero(&pc), nonzero(&qc));
    let p_text = quaternion_sum(p, digits);
    let q_text = quaternion_sum(q, digits);
    let mut lines = vec![
        format!("pq = ({p_text})({q_text})"),
        "distributive law, term by term, with i² = j² = k² = -1, ij = k, jk = i, ki = j, ji = -k, kj = -i, ik = -j:".to_string(),
    ];
    if pn.is_empty() || qn.is_empty() {
        lines.push("a factor is 0, so every term is 0".to_string());
    }
    for &a in &pn {
        if qn.is_empty() {
            break;
        }
        let left = term(pc[a], UNITS[a], digits);
        let raw: Vec<String> = qn
            .iter()
            .map(|&b| term(pc[a] * qc[b], &unit_pair(a, b), digits))
            .collect();
        let reduced: Vec<String> = qn
            .iter()
            .map(|&b| {
                let (sign, unit) = unit_product(a, b);
                term(sign * pc[a] * qc[b], UNITS[unit], digits)
            })
            .collect();
        let (raw, reduced) = (sum(&raw), sum(&reduced));
        if raw == reduced {
            lines.push(format!("{left}·({q_text}) = {raw}"));
        } else {
            lines.push(format!("{left}·({q_text}) = {raw} = {reduced}"));
        }
    }
    lines.push("collecting the components, formula (5.10):".to_string());
    let f = |v: f64| factor(v, digits);
    let [p0, p1, p2, p3] = pc;
    let [q0, q1, q2, q3] = qc;
    let [w, x, y, z] = components(result);
    let rows = [
        (
            "w",
            "p0q0 - p1q1 - p2q2 - p3q3",
            [
                (1.0, p0, q0),
                (-1.0, p1, q1),
                (-1.0, p2, q2),
                (-1.0, p3, q3),
            ],
            w,
        ),
        (
            "x",
            "p0q1 + p1q0 + p2q3 - p3q2",
            [(1.0, p0, q1), (1.0, p1, q0), (1.0, p2, q3), (-1.0, p3, q2)],
            x,
        ),
        (
            "y",
            "p0q2 - p1q3 + p2q0 + p3q1",
            [(1.0, p0, q2), (-1.0, p1, q3), (1.0, p2, q0), (1.0, p3, q1)],
            y,
        ),
        (
            "z",
            "p0q3 + p1q2 - p2q1 + p3q0",
            [(1.0, p0, q3), (1.0, p1, q2), (-1.0, p2, q1), (1.0, p3, q0)],
            z,
        ),
    ];
    for (name, formula, products, value) in rows {
        let mut text = String::new();
        for (n, (sign, a, b)) in products.iter().enumerate() {
            let op = if *sign < 0.0 {
                " - "
            } else if n > 0 {
                " + "
            } else {
                ""
            };
            text.push_str(op);
            text.push_str(&format!("{}·{}", f(*a), f(*b)));
        }
        lines.push(format!(
            "{name} = {formula} = {text} = {}",
            number(value, digits)
        ));
    }
    lines.push(format!("pq = {}", quaternion_sum(result, digits)));
    lines.push("the same as the matrix product pq = P q, with P the matrix of p:".to_string());
    Step {
        title,
        lines,
        matrix: Some(ProductMatrix {
            left: to_row_major(product_matrix(p)),
            right: qc,
            result: components(result),
        }),
    }
}

/// The working of the complex product `(a + bi)(c + di)`.
pub fn complex_product(
    title: String,
    z1: Complex,
    z2: Complex,
    result: Complex,
    digits: usize,
) -> Step {
    let f = |v: f64| factor(v, digits);
    let (a, b, c, d) = (z1.re, z1.im, z2.re, z2.im);
    Step {
        title,
        lines: vec![
            format!(
                "({})({})",
                complex_text(z1, digits),
                complex_text(z2, digits)
            ),
            "(a + bi)(c + di) = (ac - bd) + (ad + bc)i".to_string(),
            format!(
                "= ({}·{} - {}·{}) + ({}·{} + {}·{})i",
                f(a),
                f(c),
                f(b),
                f(d),
                f(a),
                f(d),
                f(b),
                f(c)
            ),
            format!("= {}", complex_text(result, digits)),
        ],
        matrix: None,
    }
}

/// The working of the complex quotient `(a + bi)/(c + di)`.
pub fn complex_quotient(
    title: String,
    z1: Complex,
    z2: Complex,
    result: Complex,
    digits: usize,
) -> Step {
    let f = |v: f64| factor(v, digits);
    let (a, b, c, d) = (z1.re, z1.im, z2.re, z2.im);
    let den = c * c + d * d;
    Step {
        title,
        lines: vec![
            format!(
                "({})/({})",
                complex_text(z1, digits),
                complex_text(z2, digits)
            ),
            "(a + bi)/(c + di) = (ac + bd)/(c² + d²) + (bc - ad)/(c² + d²) i".to_string(),
            format!(
                "= ({}·{} + {}·{})/({}² + {}²) + ({}·{} - {}·{})/({}² + {}²) i",
                f(a),
                f(c),
                f(b),
                f(d),
                f(c),
                f(d),
                f(b),
                f(c),
                f(a),
                f(d),
                f(c),
                f(d)
            ),
            format!(
                "= {}/{} + {}/{} i",
                number(a * c + b * d, digits),
                number(den, digits),
                factor(b * c - a * d, digits),
                number(den, digits)
            ),
            format!("= {}", complex_text(result, digits)),
        ],
        matrix: None,
    }
}

/// The working of the inverse `q^-1 = q* / |q|²`.
pub fn inverse(title: String, q: DQuat, result: DQuat, digits: usize) -> Step {
    let squares: Vec<String> = components(q)
        .iter()
        .map(|c| format!("{}²", factor(*c, digits)))
        .collect();
    let conj = quaternion_sum(conjugate(q), digits);
    let n2 = number(norm_squared(q), digits);
    Step {
        title,
        lines: vec![
            "q^-1 = q* / |q|²".to_string(),
            format!("q = {}", quaternion_sum(q, digits)),
            format!("q* = {conj}"),
            format!("|q|² = {} = {n2}", squares.join(" + ")),
            format!(
                "q^-1 = ({conj}) / {n2} = {}",
                quaternion_sum(result, digits)
            ),
        ],
        matrix: None,
    }
}
