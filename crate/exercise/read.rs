//! Reading an answer: the calculator's language, a tuple `(w, x, y, z)` or `(x, y, z)`, a matrix
//! as rows separated by `;`, or `yes` / `no`. What was read is said back (the preview), so that a
//! student sees the component order and the unit before the answer is graded.
//!
//! Unreadable input is [`Invalid`], with the calculator's message and the character range to
//! underline; it is never graded as wrong.

use glam::{DQuat, DVec3};

use super::nice::{short, short_tuple};
use super::{Answer, AnswerKind};
use crate::calculator::{self, Kind};
use crate::quaternion::{components, quaternion};

/// An answer as read, and how it was read (for the preview).
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    pub answer: Answer,
    /// E.g. `"(w, x, y, z) = (0.9239, 0, 0, 0.3827)"`.
    pub text: String,
    /// A 4×4 matrix was given whose last row or column is not `0 0 0 1`.
    pub bad_homogeneous: bool,
}

/// Why an answer could not be read: the message and the character range `start..end`.
#[derive(Debug, Clone, PartialEq)]
pub struct Invalid {
    pub message: String,
    pub start: usize,
    pub end: usize,
}

fn invalid(message: impl Into<String>, start: usize, end: usize) -> Invalid {
    Invalid {
        message: message.into(),
        start,
        end,
    }
}

/// The character ranges of the parts of `s[lo..hi]` split at `sep` outside parentheses and
/// brackets.
fn split_top(chars: &[char], lo: usize, hi: usize, sep: &[char]) -> Vec<(usize, usize)> {
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0i32, lo);
    for (i, c) in chars.iter().enumerate().take(hi).skip(lo) {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            c if depth == 0 && sep.contains(c) => {
                parts.push((start, i));
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push((start, hi));
    parts
}

/// `lo..hi` without surrounding white space.
fn trim(chars: &[char], mut lo: usize, mut hi: usize) -> (usize, usize) {
    while lo < hi && chars[lo].is_whitespace() {
        lo += 1;
    }
    while hi > lo && chars[hi - 1].is_whitespace() {
        hi -= 1;
    }
    (lo, hi)
}

/// `lo..hi` without one pair of outer brackets `( )` or `[ ]` that match each other.
fn unwrap(chars: &[char], lo: usize, hi: usize) -> Option<(usize, usize)> {
    if hi - lo < 2 {
        return None;
    }
    let close = match chars[lo] {
        '(' => ')',
        '[' => ']',
        _ => return None,
    };
    if chars[hi - 1] != close {
        return None;
    }
    let mut depth = 0;
    for (i, c) in chars.iter().enumerate().take(hi).skip(lo) {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => {
                depth -= 1;
                if depth == 0 && i != hi - 1 {
                    return None;
                }
            }
            _ => {}
        }
    }
    Some((lo + 1, hi - 1))
}

/// One real number, evaluated by the calculator.
fn real(chars: &[char], lo: usize, hi: usize, what: &str) -> Result<f64, Invalid> {
    let (lo, hi) = trim(chars, lo, hi);
    if lo == hi {
        return Err(invalid(format!("{what} is empty"), lo, hi.max(lo)));
    }
    let source: String = chars[lo..hi].iter().collect();
    let r = calculator::evaluate(&source, &[], 4).map_err(|e| {
        invalid(
            format!("{what}: {}", e.message()),
            lo + e.span.start,
            lo + e.span.end,
        )
    })?;
    if r.value.kind != Kind::Real {
        return Err(invalid(
            format!(
                "{what} must be a real number, but this is a {}",
                r.value.kind.name()
            ),
            lo,
            hi,
        ));
    }
    Ok(r.value.re())
}

/// The numbers of a tuple `(a, b, ...)` if the input is one.
fn tuple(chars: &[char], lo: usize, hi: usize) -> Option<Result<Vec<f64>, Invalid>> {
    let (ilo, ihi) = unwrap(chars, lo, hi)?;
    let parts = split_top(chars, ilo, ihi, &[',']);
    if parts.len() < 2 {
        return None;
    }
    Some(
        parts
            .iter()
            .enumerate()
            .map(|(n, (a, b))| real(chars, *a, *b, &format!("component {}", n + 1)))
            .collect(),
    )
}

fn trig_note(input: &str) -> &'static str {
    let lower = input.to_lowercase();
    if ["cos", "sin", "tan", "rot("]
        .iter()
        .any(|f| lower.contains(f))
    {
        "; angles in cos, sin, tan and rot are radians (rad(60) or pi/3 for 60°)"
    } else {
        ""
    }
}

fn quaternion_text(q: DQuat) -> String {
    format!(
        "(w, x, y, z) = {}, real part first",
        short_tuple(&components(q))
    )
}

/// Reads `input` as an answer of `kind`. See the module documentation.
///
/// Example: `read(AnswerKind::Quaternion, "(1, 0, 0, 0)")` reads the identity, and its text is
/// `"(w, x, y, z) = (1, 0, 0, 0), real part first"`.
pub fn read(kind: AnswerKind, input: &str) -> Result<Reading, Invalid> {
    let chars: Vec<char> = input.chars().collect();
    if chars.len() > 2000 {
        return Err(invalid(
            "the answer is too long: at most 2000 characters",
            2000,
            chars.len(),
        ));
    }
    let (lo, hi) = trim(&chars, 0, chars.len());
    if lo == hi {
        return Err(invalid("type an answer first", 0, 0));
    }
    let note = trig_note(input);
    let plain = |answer: Answer, text: String| Reading {
        answer,
        text,
        bad_homogeneous: false,
    };
    match kind {
        AnswerKind::YesNo => {
            let word: String = chars[lo..hi].iter().collect::<String>().to_lowercase();
            match word.as_str() {
                "yes" | "y" | "true" => Ok(plain(Answer::YesNo(true), "yes".into())),
                "no" | "n" | "false" => Ok(plain(Answer::YesNo(false), "no".into())),
                _ => Err(invalid("answer yes or no", lo, hi)),
            }
        }
        AnswerKind::Quaternion => {
            if let Some(numbers) = tuple(&chars, lo, hi) {
                let n = numbers?;
                if n.len() != 4 {
                    return Err(invalid(
                        format!(
                            "a quaternion tuple has 4 components (w, x, y, z), this has {}",
                            n.len()
                        ),
                        lo,
                        hi,
                    ));
                }
                let q = quaternion(n[0], n[1], n[2], n[3]);
                return Ok(plain(
                    Answer::Quaternion(q),
                    format!("{}{note}", quaternion_text(q)),
                ));
            }
            let source: String = chars.iter().collect();
            let r = calculator::evaluate(&source, &[], 4)
                .map_err(|e| invalid(e.message(), e.span.start, e.span.end))?;
            let q = r.value.q;
            let how = if r.value.kind == Kind::Vector {
                "the vector as the pure quaternion "
            } else {
                ""
            };
            Ok(plain(
                Answer::Quaternion(q),
                format!("{how}{}{note}", quaternion_text(q)),
            ))
        }
        AnswerKind::Vector => {
            if let Some(numbers) = tuple(&chars, lo, hi) {
                let n = numbers?;
                if n.len() != 3 {
                    return Err(invalid(
                        format!("a vector has 3 components (x, y, z), this has {}", n.len()),
                        lo,
                        hi,
                    ));
                }
                let v = DVec3::new(n[0], n[1], n[2]);
                return Ok(plain(
                    Answer::Vector(v),
                    format!("(x, y, z) = {}{note}", short_tuple(&n)),
                ));
            }
            let source: String = chars.iter().collect();
            let r = calculator::evaluate(&source, &[], 4)
                .map_err(|e| invalid(e.message(), e.span.start, e.span.end))?;
            let pure = r.value.kind == Kind::Vector
                || (r.value.kind == Kind::Quaternion && r.value.q.w == 0.0);
            if !pure {
                return Err(invalid(
                    format!(
                        "the answer is a vector (x, y, z), but this is the {} {}",
                        r.value.kind.name(),
                        r.value.text()
                    ),
                    lo,
                    hi,
                ));
            }
            let v = r.value.vector_part();
            Ok(plain(
                Answer::Vector(v),
                format!("(x, y, z) = {}{note}", short_tuple(&[v.x, v.y, v.z])),
            ))
        }
        AnswerKind::Matrix => read_matrix(&chars, lo, hi, note),
    }
}

fn read_matrix(chars: &[char], lo: usize, hi: usize, note: &str) -> Result<Reading, Invalid> {
    let (lo, hi) = unwrap(chars, lo, hi)
        .filter(|(a, b)| split_top(chars, *a, *b, &[';', '\n']).len() > 1)
        .unwrap_or((lo, hi));
    let rows: Vec<(usize, usize)> = split_top(chars, lo, hi, &[';', '\n'])
        .into_iter()
        .map(|(a, b)| trim(chars, a, b))
        .filter(|(a, b)| a < b)
        .collect();
    let mut values: Vec<Vec<f64>> = Vec::new();
    for (r, (a, b)) in rows.iter().enumerate() {
        let (a, b) = unwrap(chars, *a, *b).unwrap_or((*a, *b));
        let mut parts = split_top(chars, a, b, &[',']);
        if parts.len() == 1 {
            parts = split_top(chars, a, b, &[' ', '\t'])
                .into_iter()
                .filter(|(x, y)| trim(chars, *x, *y).0 < trim(chars, *x, *y).1)
                .collect();
        }
        let mut row = Vec::new();
        for (c, (x, y)) in parts.iter().enumerate() {
            row.push(real(
                chars,
                *x,
                *y,
                &format!("entry ({}, {})", r + 1, c + 1),
            )?);
        }
        values.push(row);
    }
    let n = values.len();
    if !(n == 3 || n == 4) || values.iter().any(|row| row.len() != n) {
        let shape: Vec<String> = values.iter().map(|r| r.len().to_string()).collect();
        return Err(invalid(
            format!(
                "a matrix is 3 rows of 3 numbers or 4 rows of 4, rows separated by ';' (this has {} rows of {} numbers)",
                n,
                shape.join(", ")
            ),
            lo,
            hi,
        ));
    }
    let mut m = [0.0; 9];
    for r in 0..3 {
        for c in 0..3 {
            m[3 * r + c] = values[r][c];
        }
    }
    let unit_row = [0.0, 0.0, 0.0, 1.0];
    let bad = n == 4
        && (0..4).any(|k| {
            (values[3][k] - unit_row[k]).abs() > 1e-9 || (values[k][3] - unit_row[k]).abs() > 1e-9
        });
    let rows_text: Vec<String> = values
        .iter()
        .map(|row| row.iter().map(|x| short(*x)).collect::<Vec<_>>().join(" "))
        .collect();
    Ok(Reading {
        answer: Answer::Matrix(m),
        text: format!("{n}×{n}, row by row: [{}]{note}", rows_text.join("; ")),
        bad_homogeneous: bad,
    })
}
