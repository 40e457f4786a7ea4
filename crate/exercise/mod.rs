//! Self-checking exercises: problems generated from `(type, seed)` with nice numbers, answers
//! read in the calculator's language, graded with a tolerance, and wrong answers compared with
//! the core's own wrong conventions, so that a match names the misconception.
//!
//! Pure Rust, no web types; the JS API (`exerciseTypes`, `createExercise`, `checkAnswer`) is in
//! `crate::bindings::exercise`.
//!
//! - [`prng`]: the deterministic random numbers (SplitMix64, integers only);
//! - [`nice`]: the exact text of the problems' numbers;
//! - [`read`]: reading an answer (the preview);
//! - `problems`: the eight problem types.
//!
//! Conventions: quaternions `(w, x, y, z)`, angles in radians in [`Exercise::given`] whatever
//! the statement shows, matrices row by row, column vectors (`v' = R v`).
//!
//! Example:
//! ```
//! use quaternion_playground::exercise::{exercise, check, ProblemType, Verdict};
//! let ex = exercise(ProblemType::Product, 7);
//! let c = check(&ex, &ex.answer.input_text(), 0);
//! assert_eq!((c.verdict, c.score), (Verdict::Correct, 1.0));
//! assert_eq!(check(&ex, "1 + * 2", 0).verdict, Verdict::Invalid);
//! ```

pub mod nice;
pub mod prng;
mod problems;
pub mod read;

use glam::{DQuat, DVec3};

use crate::quaternion::{components, normalize, rotate_vector};

/// The eight problem types, in the lecture's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProblemType {
    Product,
    AxisAngle,
    Rotate,
    BetweenVectors,
    Matrix,
    Slerp,
    Euler,
    Gimbal,
}

/// Every problem type, in the lecture's order.
pub const TYPES: [ProblemType; 8] = [
    ProblemType::Product,
    ProblemType::AxisAngle,
    ProblemType::Rotate,
    ProblemType::BetweenVectors,
    ProblemType::Matrix,
    ProblemType::Slerp,
    ProblemType::Euler,
    ProblemType::Gimbal,
];

impl ProblemType {
    /// The id used in links and in the JS API, e.g. `"between-vectors"`.
    pub fn id(self) -> &'static str {
        match self {
            ProblemType::Product => "product",
            ProblemType::AxisAngle => "axis-angle",
            ProblemType::Rotate => "rotate",
            ProblemType::BetweenVectors => "between-vectors",
            ProblemType::Matrix => "matrix",
            ProblemType::Slerp => "slerp",
            ProblemType::Euler => "euler",
            ProblemType::Gimbal => "gimbal",
        }
    }

    /// A title for a list of exercises.
    pub fn title(self) -> &'static str {
        match self {
            ProblemType::Product => "Quaternion products and inverses",
            ProblemType::AxisAngle => "The quaternion of an axis and an angle",
            ProblemType::Rotate => "Rotating a vector: q v q⁻¹",
            ProblemType::BetweenVectors => "A rotation that takes u to v",
            ProblemType::Matrix => "The rotation matrix of a quaternion",
            ProblemType::Slerp => "Spherical linear interpolation",
            ProblemType::Euler => "Euler angles to a quaternion",
            ProblemType::Gimbal => "Gimbal lock",
        }
    }

    /// The type of an id. Errors: an unknown id, with the list of the known ones.
    pub fn parse(id: &str) -> Result<ProblemType, String> {
        TYPES.iter().copied().find(|t| t.id() == id).ok_or_else(|| {
            let known: Vec<&str> = TYPES.iter().map(|t| t.id()).collect();
            format!(
                "unknown exercise type \"{}\": use one of {}",
                id.chars().take(40).collect::<String>(),
                known.join(", ")
            )
        })
    }

    /// What the answer is.
    pub fn answer_kind(self) -> AnswerKind {
        match self {
            ProblemType::Rotate => AnswerKind::Vector,
            ProblemType::Matrix => AnswerKind::Matrix,
            ProblemType::Gimbal => AnswerKind::YesNo,
            _ => AnswerKind::Quaternion,
        }
    }

    /// Whether `-q` counts as `q`: yes where the answer is a rotation.
    pub fn sign(self) -> Sign {
        match self {
            ProblemType::AxisAngle
            | ProblemType::BetweenVectors
            | ProblemType::Euler
            | ProblemType::Slerp => Sign::Either,
            _ => Sign::Exact,
        }
    }

    /// The misconception tags this type recognises.
    pub fn tags(self) -> &'static [&'static str] {
        match self {
            ProblemType::Product => &[
                "order",
                "no-cross",
                "component-order",
                "conjugate",
                "conjugate-as-inverse",
                "norm-not-squared",
                "sign",
            ],
            ProblemType::AxisAngle => &[
                "half-angle",
                "degrees",
                "component-order",
                "unnormalized-axis",
            ],
            ProblemType::Rotate => &["order", "one-sided", "half-angle", "component-order"],
            ProblemType::BetweenVectors => &["order", "half-angle", "component-order", "not-unit"],
            ProblemType::Matrix => &["transpose", "component-order", "half-angle"],
            ProblemType::Slerp => &["nlerp", "lerp", "long-path", "component-order"],
            ProblemType::Euler => &[
                "intrinsic-extrinsic",
                "euler-order",
                "degrees",
                "half-angle",
                "component-order",
            ],
            ProblemType::Gimbal => &[
                "missed-lock",
                "negative-angle",
                "outer-angle",
                "proper-euler",
            ],
        }
    }

    fn salt(self) -> u64 {
        (TYPES.iter().position(|t| *t == self).unwrap_or(0) as u64 + 1)
            .wrapping_mul(0xA076_1D64_78BD_642F)
    }
}

/// What kind of answer a problem asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AnswerKind {
    Quaternion,
    Vector,
    Matrix,
    YesNo,
}

impl AnswerKind {
    /// `"quaternion"`, `"vector"`, `"matrix"` or `"yes-no"`.
    pub fn name(self) -> &'static str {
        match self {
            AnswerKind::Quaternion => "quaternion",
            AnswerKind::Vector => "vector",
            AnswerKind::Matrix => "matrix",
            AnswerKind::YesNo => "yes-no",
        }
    }
}

/// Whether `q` and `-q` are both right.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sign {
    Either,
    Exact,
}

impl Sign {
    /// `"either"` or `"exact"`.
    pub fn name(self) -> &'static str {
        match self {
            Sign::Either => "either",
            Sign::Exact => "exact",
        }
    }
}

/// One given number of a problem, by name.
#[derive(Debug, Clone, PartialEq)]
pub enum Given {
    /// `[w, x, y, z]`.
    Quaternion([f64; 4]),
    Vector([f64; 3]),
    Number(f64),
    Numbers(Vec<f64>),
    Text(String),
}

/// An answer: the model answer, a misconception's answer, or a student's as read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Answer {
    Quaternion(DQuat),
    Vector(DVec3),
    /// 3×3, row by row.
    Matrix([f64; 9]),
    YesNo(bool),
}

impl Answer {
    /// The numbers, quaternions as `[w, x, y, z]`, matrices row by row, yes = 1, no = 0.
    pub fn values(&self) -> Vec<f64> {
        match self {
            Answer::Quaternion(q) => components(*q).to_vec(),
            Answer::Vector(v) => vec![v.x, v.y, v.z],
            Answer::Matrix(m) => m.to_vec(),
            Answer::YesNo(b) => vec![if *b { 1.0 } else { 0.0 }],
        }
    }

    /// The answer as a student could type it, every digit kept: `"(w, x, y, z)"`, `"(x, y, z)"`,
    /// `"a, b, c; d, e, f; g, h, i"`, `"yes"`.
    pub fn input_text(&self) -> String {
        let n = |x: &f64| crate::decimal::debug(*x);
        match self {
            Answer::YesNo(b) => (if *b { "yes" } else { "no" }).into(),
            Answer::Matrix(m) => m
                .chunks(3)
                .map(|r| r.iter().map(n).collect::<Vec<_>>().join(", "))
                .collect::<Vec<_>>()
                .join("; "),
            a => format!(
                "({})",
                a.values().iter().map(n).collect::<Vec<_>>().join(", ")
            ),
        }
    }

    /// The answer with up to 4 decimals, for messages and the solution.
    pub fn short_text(&self) -> String {
        match self {
            Answer::YesNo(b) => (if *b { "yes" } else { "no" }).into(),
            Answer::Matrix(m) => m
                .chunks(3)
                .map(|r| {
                    r.iter()
                        .map(|x| nice::short(*x))
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .collect::<Vec<_>>()
                .join("; "),
            a => nice::short_tuple(&a.values()),
        }
    }
}

/// The largest component difference between two answers (with `sign: either`, the smaller of
/// the distances to `b` and `-b`); infinite between kinds.
pub fn distance(a: &Answer, b: &Answer, sign: Sign) -> f64 {
    let (x, y) = (a.values(), b.values());
    if std::mem::discriminant(a) != std::mem::discriminant(b) || x.len() != y.len() {
        return f64::INFINITY;
    }
    if let Answer::YesNo(_) = a {
        return if x == y { 0.0 } else { f64::INFINITY };
    }
    let d = |s: f64| {
        x.iter()
            .zip(&y)
            .map(|(p, q)| (p - s * q).abs())
            .fold(0.0, f64::max)
    };
    match (sign, a) {
        (Sign::Either, Answer::Quaternion(_)) => d(1.0).min(d(-1.0)),
        _ => d(1.0),
    }
}

/// A known wrong answer and what it tells about the student's thinking.
#[derive(Debug, Clone, PartialEq)]
pub struct Misconception {
    pub tag: &'static str,
    pub message: String,
    pub answer: Answer,
}

/// A hint, and what it costs: the score is multiplied by `1 - penalty` for each hint seen.
#[derive(Debug, Clone, PartialEq)]
pub struct Hint {
    pub text: String,
    pub penalty: f64,
}

/// One generated problem, with everything needed to grade it.
#[derive(Debug, Clone, PartialEq)]
pub struct Exercise {
    pub problem: ProblemType,
    pub seed: u64,
    /// Plain text, numbers in exact form.
    pub statement: String,
    /// The same as TeX (for the scene's formula), one line per `\n`.
    pub formula: String,
    /// The problem's numbers by name; quaternions `[w, x, y, z]`, angles in radians.
    pub given: Vec<(&'static str, Given)>,
    pub answer_kind: AnswerKind,
    pub sign: Sign,
    /// The largest error allowed in any component.
    pub tolerance: f64,
    /// The model answer.
    pub answer: Answer,
    /// The wrong answers recognised, none of them within 5 tolerances of the model answer or of
    /// each other.
    pub misconceptions: Vec<Misconception>,
    /// Up to three hints.
    pub hints: Vec<Hint>,
    /// The worked solution's own lines (see [`Exercise::worked_solution`]).
    pub solution: Vec<String>,
    /// The calculator's working that [`Exercise::worked_solution`] puts among them.
    pub work: Option<Work>,
    /// `Some((u, v))` where any rotation that takes `u` to `v` is right (between-vectors).
    pub takes: Option<(DVec3, DVec3)>,
}

/// A calculator source whose working (the product term by term, (5.10) with numbers,
/// q* / |q|²) is part of a worked solution, inserted before line `at`. It is evaluated only when
/// the solution is asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Work {
    pub source: &'static str,
    pub variables: Vec<(&'static str, crate::calculator::Value)>,
    pub at: usize,
}

impl Work {
    pub fn new(
        source: &'static str,
        variables: &[(&'static str, crate::calculator::Value)],
        at: usize,
    ) -> Work {
        Work {
            source,
            variables: variables.to_vec(),
            at,
        }
    }
}

impl Exercise {
    /// The worked solution, line by line, with the calculator's working.
    pub fn worked_solution(&self) -> Vec<String> {
        let mut lines = self.solution.clone();
        if let Some(w) = &self.work {
            if let Ok(r) = crate::calculator::evaluate(w.source, &w.variables, 4) {
                let working: Vec<String> = r
                    .steps
                    .iter()
                    .flat_map(|s| {
                        std::iter::once(format!("{}:", s.title)).chain(s.lines.iter().cloned())
                    })
                    .collect();
                let at = w.at.min(lines.len());
                lines.splice(at..at, working);
            }
        }
        lines
    }

    /// A given number by name.
    pub fn given(&self, name: &str) -> Option<&Given> {
        self.given.iter().find(|(n, _)| *n == name).map(|(_, g)| g)
    }
}

/// The three verdicts: `invalid` is an unreadable answer, never a wrong one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    Correct,
    Wrong,
    Invalid,
}

impl Verdict {
    /// `"correct"`, `"wrong"` or `"invalid"`.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Correct => "correct",
            Verdict::Wrong => "wrong",
            Verdict::Invalid => "invalid",
        }
    }
}

/// The result of checking an answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    pub verdict: Verdict,
    /// 0 to 1, after the hints' penalties.
    pub score: f64,
    pub misconception: Option<&'static str>,
    pub message: String,
    /// How the answer was read (empty when it could not be read).
    pub read: String,
    /// For an invalid answer: the characters to underline, `start..end`.
    pub range: Option<(usize, usize)>,
}

/// The problem of `problem` and `seed`: the same on every machine.
///
/// Example: `exercise(ProblemType::Slerp, 7).given("t")` is one of 1/4, 1/3, 2/3, 3/4.
pub fn exercise(problem: ProblemType, seed: u64) -> Exercise {
    let mut rng = prng::Rng::new(seed ^ problem.salt());
    let mut last = None;
    for _ in 0..200 {
        let ex = problems::build(problem, seed, &mut rng);
        if ex.1 {
            return ex.0;
        }
        last = Some(ex.0);
    }
    // Unreachable in practice (the tests draw 1,000 seeds per type): the last draw, with the
    // misconceptions that could be told apart.
    last.unwrap_or_else(|| problems::build(problem, seed, &mut rng).0)
}

/// Keeps the misconceptions that can be told apart from the model answer and from those before
/// them; `true` when every tag of `required` is kept.
pub(crate) fn settle(ex: &mut Exercise, required: &[&str]) -> bool {
    let limit = 5.0 * ex.tolerance;
    let mut kept: Vec<Misconception> = Vec::new();
    for m in ex.misconceptions.drain(..) {
        let far_from_model = distance(&m.answer, &ex.answer, Sign::Either) > limit;
        let right_anyway = ex
            .takes
            .is_some_and(|(u, v)| m.tag != "not-unit" && takes(&m.answer, u, v, ex.tolerance).0);
        let new = kept
            .iter()
            .all(|k| distance(&m.answer, &k.answer, Sign::Either) > limit);
        if far_from_model && !right_anyway && new {
            kept.push(m);
        }
    }
    ex.misconceptions = kept;
    required
        .iter()
        .all(|t| ex.misconceptions.iter().any(|m| m.tag == *t))
}

/// Whether `a` turns `u` into `v` (as `a/|a|`), and whether `|a| = 1`, within `tol`.
fn takes(a: &Answer, u: DVec3, v: DVec3, tol: f64) -> (bool, bool) {
    let Answer::Quaternion(q) = a else {
        return (false, false);
    };
    let Ok(unit) = normalize(*q) else {
        return (false, false);
    };
    let turned = rotate_vector(unit, u)
        .map(|w| (w - v).abs().max_element() <= tol)
        .unwrap_or(false);
    (turned, (crate::quaternion::norm(*q) - 1.0).abs() <= tol)
}

/// Partial credit: half for a right real or vector part of a quaternion, and for vectors and
/// matrices half the share of right components.
fn partial(a: &Answer, model: &Answer, sign: Sign, tol: f64) -> (f64, &'static str) {
    let (x, y) = (a.values(), model.values());
    if x.len() != y.len() {
        return (0.0, "");
    }
    let signs: &[f64] = if sign == Sign::Either {
        &[1.0, -1.0]
    } else {
        &[1.0]
    };
    let mut best: (f64, &'static str) = (0.0, "");
    for s in signs {
        let ok: Vec<bool> = x
            .iter()
            .zip(&y)
            .map(|(p, q)| (p - s * q).abs() <= tol)
            .collect();
        let found = match a {
            Answer::Quaternion(_) => {
                let (w, v) = (ok[0], ok[1..].iter().all(|b| *b));
                match (w, v) {
                    (true, false) => (0.5, " The real part is right; the vector part is not."),
                    (false, true) => (0.5, " The vector part is right; the real part is not."),
                    _ => (0.0, ""),
                }
            }
            Answer::Vector(_) | Answer::Matrix(_) => {
                let right = ok.iter().filter(|b| **b).count() as f64;
                (0.5 * right / ok.len() as f64, " Some components are right.")
            }
            Answer::YesNo(_) => (0.0, ""),
        };
        if found.0 > best.0 {
            best = found;
        }
    }
    if best.0 == 0.0 {
        best.1 = "";
    }
    best
}

/// Grades an answer already read: `(score, misconception, message)`, before hint penalties.
pub fn grade(
    ex: &Exercise,
    a: &Answer,
    bad_homogeneous: bool,
) -> (f64, Option<&'static str>, String) {
    let tol = ex.tolerance;
    if let Some((u, v)) = ex.takes {
        let (turned, unit) = takes(a, u, v, tol);
        if turned && unit {
            return (1.0, None, "Correct: this rotation takes u to v.".into());
        }
        if turned {
            return (
                0.5,
                Some("not-unit"),
                "This quaternion turns u into v, but it is not a unit quaternion: divide it by its norm.".into(),
            );
        }
    } else if distance(a, &ex.answer, ex.sign) <= tol {
        if bad_homogeneous {
            return (
                0.5,
                None,
                "The 3×3 part is right, but the last row and column of the 4×4 form are 0 0 0 1."
                    .into(),
            );
        }
        let flipped = ex.sign == Sign::Either && distance(a, &ex.answer, Sign::Exact) > tol;
        let note = if flipped {
            " (−q: the same rotation as q)"
        } else {
            ""
        };
        return (1.0, None, format!("Correct{note}."));
    }
    let (score, part) = if ex.takes.is_some() {
        (0.0, "")
    } else {
        partial(a, &ex.answer, ex.sign, tol)
    };
    for m in &ex.misconceptions {
        if distance(a, &m.answer, Sign::Either) <= tol {
            return (score, Some(m.tag), format!("{}{part}", m.message));
        }
    }
    if ex.sign == Sign::Exact
        && matches!(a, Answer::Quaternion(_))
        && distance(a, &ex.answer, Sign::Either) <= tol
    {
        return (
            score,
            Some("sign"),
            "This is the answer with the opposite sign: here q and −q are different quaternions."
                .into(),
        );
    }
    (score, None, format!("Not this one.{part}"))
}

/// Reads and grades `input`, with the first `hints_used` hints' penalties.
pub fn check(ex: &Exercise, input: &str, hints_used: usize) -> Check {
    match read::read(ex.answer_kind, input) {
        Err(e) => Check {
            verdict: Verdict::Invalid,
            score: 0.0,
            misconception: None,
            message: e.message,
            read: String::new(),
            range: Some((e.start, e.end)),
        },
        Ok(r) => {
            let (score, tag, message) = grade(ex, &r.answer, r.bad_homogeneous);
            let keep: f64 = ex
                .hints
                .iter()
                .take(hints_used)
                .map(|h| 1.0 - h.penalty)
                .product();
            Check {
                verdict: if score == 1.0 {
                    Verdict::Correct
                } else {
                    Verdict::Wrong
                },
                score: score * keep,
                misconception: tag,
                message,
                read: r.text,
                range: None,
            }
        }
    }
}
