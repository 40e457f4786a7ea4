//! The exercise scene (`exercise`), as pure state: which problem (the set of types, the type,
//! the seed and the student), the answer as typed, how many hints are shown, whether the
//! worked solution is shown and whether the answer has been checked. The problem, the preview,
//! the verdict and the hints come from [`crate::exercise`]; the picture is the axis-angle
//! scene's cube with the given data (the vector to turn, the start of the arc), turned by the
//! answer's rotation once the answer is right (for a product: the product, normalized). Nothing
//! drawn before then gives the answer away.
//!
//! Conventions: as [`crate::exercise`]: quaternions `(w, x, y, z)`, radians.

use glam::{DQuat, DVec3};

use crate::error::MathResult;
use crate::exercise::{self, check, read::read, Answer, Exercise, Given, ProblemType, Verdict};
use crate::picture::{Drawn, Viewport};
use crate::quaternion::{normalize, quaternion};
use crate::record::Refusal;
use crate::rotation::to_axis_angle;
use crate::scene::Camera;
use crate::scenes::axis_angle::{AxisAnglePatch, AxisAngleScene};
use crate::scenes::{Refusals, Scene};

/// The largest seed: JavaScript's `Number.MAX_SAFE_INTEGER`.
pub const MAX_SEED: f64 = 9_007_199_254_740_991.0;
/// The longest answer and student name, in characters.
pub const MAX_ANSWER_CHARS: usize = 2000;
pub const MAX_STUDENT_CHARS: usize = 100;

crate::record! {
    /// The exercise scene's state as given: the link's parameters.
    pub struct ExerciseState, patch ExercisePatch {
        /// The problem types of the set, comma-separated, e.g. `"product,axis-angle,slerp"`.
        set: String => "set",
        /// The type shown, as given: empty (the set's first), or one of the set (another type
        /// shows the set's first).
        kind: String => "type",
        /// The course's seed, a whole number from 0 to 2^53 - 1.
        seed: f64 => "seed",
        /// A student's name or id: when given, the problems' seed is it hashed with `seed`.
        student: String => "student",
        /// The answer as typed.
        answer: String => "answer",
        /// How many hints are shown, 0 to 3.
        hints: f64 => "hints",
        /// Whether the worked solution is shown.
        solution: bool => "solution",
        /// Whether the answer was checked (typing again clears it).
        checked: bool => "checked",
    }
}

crate::record! {
    /// What the exercise scene shows.
    pub struct ExerciseReadouts {
        /// The type shown.
        kind: String => "type",
        /// The type's title.
        title: String => "title",
        /// The problem's seed: `seed`, or `student` hashed with it.
        problem_seed: f64 => "problemSeed",
        /// The type's place in the set (0-based) and the set's size.
        position: f64 => "position",
        count: f64 => "count",
        statement: String => "statement",
        /// The statement's formula, TeX.
        formula: String => "formula",
        /// `"quaternion"`, `"vector"`, `"matrix"` or `"yes-no"`.
        answer_kind: String => "answerKind",
        /// `"either"` or `"exact"`.
        sign: String => "sign",
        /// How the answer was read (empty if it could not be).
        read: String => "read",
        /// Why the answer cannot be read (empty if it can, or if nothing is typed), and the
        /// characters to underline.
        invalid: String => "invalid",
        invalid_start: f64 => "invalidStart",
        invalid_end: f64 => "invalidEnd",
        /// After checking: `"correct"`, `"wrong"` or `"invalid"`; empty before.
        verdict: String => "verdict",
        /// After checking: the score after the hints' penalties.
        score: f64 => "score",
        /// After checking: the misconception's tag, or empty.
        misconception: String => "misconception",
        /// After checking: the message for the student.
        message: String => "message",
        /// The hints shown, one per line.
        hint_text: String => "hintText",
        /// Every hint's penalty, in order (as many as there are hints).
        penalties: Vec<f64> => "penalties",
        /// The worked solution, one line per line, when shown; empty otherwise.
        solution_text: String => "solutionText",
    }
}

/// The exercise scene.
#[derive(Debug, Clone)]
pub struct ExerciseScene {
    set: Vec<ProblemType>,
    set_text: String,
    kind_text: String,
    kind: ProblemType,
    seed: u64,
    student: String,
    answer: String,
    hints: usize,
    solution: bool,
    checked: bool,
    problem: Exercise,
    cube: AxisAngleScene,
}

impl Default for ExerciseScene {
    /// Every type in the lecture's order, starting with `product`, seed 1, no student, nothing
    /// typed.
    fn default() -> ExerciseScene {
        let mut scene = ExerciseScene {
            set: exercise::TYPES.to_vec(),
            set_text: exercise::TYPES
                .iter()
                .map(|t| t.id())
                .collect::<Vec<_>>()
                .join(","),
            kind_text: String::new(),
            kind: ProblemType::Product,
            seed: 1,
            student: String::new(),
            answer: String::new(),
            hints: 0,
            solution: false,
            checked: false,
            problem: exercise::exercise(ProblemType::Product, 1),
            cube: AxisAngleScene::default(),
        };
        let _ = scene.cube.set_state(AxisAnglePatch {
            play: Some(false),
            ..Default::default()
        });
        scene.rebuild();
        scene
    }
}

/// The types of a comma-separated list. Errors: an unknown or repeated type, an empty list.
pub fn parse_set(text: &str) -> Result<Vec<ProblemType>, String> {
    let mut set = Vec::new();
    for id in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let t = ProblemType::parse(id)?;
        if set.contains(&t) {
            return Err(format!("the set names {id} twice"));
        }
        set.push(t);
    }
    if set.is_empty() {
        return Err("the set needs at least one exercise type".into());
    }
    Ok(set)
}

fn quaternion_given(ex: &Exercise, name: &str) -> Option<DQuat> {
    match ex.given(name) {
        Some(Given::Quaternion(c)) => Some(quaternion(c[0], c[1], c[2], c[3])),
        _ => None,
    }
}

fn vector_given(ex: &Exercise, name: &str) -> Option<DVec3> {
    match ex.given(name) {
        Some(Given::Vector(c)) => Some(DVec3::from_array(*c)),
        _ => None,
    }
}

impl ExerciseScene {
    /// The problem shown.
    pub fn problem(&self) -> &Exercise {
        &self.problem
    }

    /// The problem's seed: the course's seed, or the student hashed with it.
    pub fn problem_seed(&self) -> u64 {
        if self.student.is_empty() {
            self.seed
        } else {
            exercise::prng::student_seed(&self.student, self.seed)
        }
    }

    fn rebuild(&mut self) {
        self.problem = exercise::exercise(self.kind, self.problem_seed());
        self.show_rotation();
    }

    /// The rotation the cube shows: the given data, and the answer's rotation once it is right.
    fn show_rotation(&mut self) {
        let ex = &self.problem;
        let right = self.checked && check(ex, &self.answer, 0).verdict == Verdict::Correct;
        // The vector of the problem, or a basis vector off the rotation's axis, to see it turn.
        let off_axis = || {
            let axis = exercise_rotation(ex)
                .and_then(|q| to_axis_angle(q).ok())
                .map_or(DVec3::Z, |(a, _)| a);
            let basis = [DVec3::X, DVec3::Y, DVec3::Z];
            let least = basis
                .iter()
                .copied()
                .min_by(|a, b| a.dot(axis).abs().total_cmp(&b.dot(axis).abs()));
            least.unwrap_or(DVec3::X)
        };
        let point = vector_given(ex, "v")
            .filter(|_| ex.problem == ProblemType::Rotate)
            .or_else(|| vector_given(ex, "u"))
            .unwrap_or_else(off_axis);
        let start = quaternion_given(ex, "q0").unwrap_or(DQuat::IDENTITY);
        let shown = if right {
            match read(ex.answer_kind, &self.answer).map(|r| r.answer) {
                Ok(Answer::Quaternion(q)) => normalize(q).unwrap_or(start),
                _ => match ex.problem {
                    ProblemType::Rotate | ProblemType::Matrix => {
                        quaternion_given(ex, "q").unwrap_or(start)
                    }
                    _ => exercise_rotation(ex).unwrap_or(start),
                },
            }
        } else {
            start
        };
        let (axis, angle) = to_axis_angle(shown).unwrap_or((DVec3::X, 0.0));
        let _ = self.cube.set_state(AxisAnglePatch {
            axis: Some(axis.to_array()),
            angle: Some(angle),
            point: Some(point.to_array()),
            ..Default::default()
        });
    }

    /// Applies `patch`; the fields it does not name but that belong to the problem (the answer,
    /// the hints, the solution, the check) start again when the problem changes.
    fn apply(&mut self, p: ExercisePatch) -> Vec<Refusal> {
        let mut r = Refusals::default();
        let before = (self.kind, self.problem_seed());
        if let Some(text) = &p.set {
            match parse_set(text) {
                Ok(set) => {
                    self.set = set;
                    self.set_text = text.clone();
                }
                Err(e) => r.say("set", e),
            }
        }
        if let Some(id) = &p.kind {
            match ProblemType::parse(id) {
                _ if id.is_empty() => self.kind_text.clear(),
                Ok(_) => self.kind_text = id.clone(),
                Err(e) => r.say("type", e),
            }
        }
        self.kind = ProblemType::parse(&self.kind_text)
            .ok()
            .filter(|t| self.set.contains(t))
            .unwrap_or(self.set[0]);
        if let Some(seed) = p.seed {
            if seed.fract() == 0.0 && (0.0..=MAX_SEED).contains(&seed) {
                self.seed = seed as u64;
            } else {
                r.say(
                    "seed",
                    format!("the seed must be a whole number from 0 to {MAX_SEED}"),
                );
            }
        }
        if let Some(student) = &p.student {
            if student.chars().count() > MAX_STUDENT_CHARS {
                r.say(
                    "student",
                    format!("the student's name is longer than {MAX_STUDENT_CHARS} characters"),
                );
            } else {
                self.student = student.clone();
            }
        }
        if (self.kind, self.problem_seed()) != before {
            self.answer.clear();
            self.hints = 0;
            self.solution = false;
            self.checked = false;
            self.problem = exercise::exercise(self.kind, self.problem_seed());
        }
        if let Some(answer) = &p.answer {
            if answer.chars().count() > MAX_ANSWER_CHARS {
                r.say(
                    "answer",
                    format!("the answer is longer than {MAX_ANSWER_CHARS} characters"),
                );
            } else if *answer != self.answer {
                self.answer = answer.clone();
                self.checked = false;
            }
        }
        if let Some(h) = p.hints {
            if h.fract() == 0.0 && (0.0..=self.problem.hints.len() as f64).contains(&h) {
                self.hints = h as usize;
            } else {
                r.say(
                    "hints",
                    format!(
                        "hints must be a whole number from 0 to {}",
                        self.problem.hints.len()
                    ),
                );
            }
        }
        if let Some(s) = p.solution {
            self.solution = s;
        }
        if let Some(c) = p.checked {
            self.checked = c;
        }
        self.show_rotation();
        r.into_vec()
    }
}

/// The rotation of a rotation problem's model answer, where it is one.
fn exercise_rotation(ex: &Exercise) -> Option<DQuat> {
    match ex.answer {
        Answer::Quaternion(q) => normalize(q).ok(),
        _ => match ex.given("order") {
            Some(Given::Text(order)) => {
                let a = match ex.given("angles") {
                    Some(Given::Numbers(a)) if a.len() == 3 => [a[0], a[1], a[2]],
                    _ => return None,
                };
                let o = crate::euler::EulerOrder::parse(order).ok()?;
                crate::euler::from_euler(o, a[0], a[1], a[2]).ok()
            }
            _ => None,
        },
    }
}

impl Scene for ExerciseScene {
    type State = ExerciseState;
    type Patch = ExercisePatch;
    type Readouts = ExerciseReadouts;

    fn state(&self) -> ExerciseState {
        ExerciseState {
            set: self.set_text.clone(),
            kind: self.kind_text.clone(),
            seed: self.seed as f64,
            student: self.student.clone(),
            answer: self.answer.clone(),
            hints: self.hints as f64,
            solution: self.solution,
            checked: self.checked,
        }
    }

    fn set_state(&mut self, patch: ExercisePatch) -> Vec<Refusal> {
        self.apply(patch)
    }

    fn readouts(&self) -> ExerciseReadouts {
        let ex = &self.problem;
        let typed = !self.answer.trim().is_empty();
        let (read_text, invalid, range) = match read(ex.answer_kind, &self.answer) {
            Ok(r) => (r.text, String::new(), (0, 0)),
            Err(e) if typed => (String::new(), e.message, (e.start, e.end)),
            Err(_) => (String::new(), String::new(), (0, 0)),
        };
        let utf16 = |chars: usize| {
            self.answer
                .chars()
                .take(chars)
                .map(char::len_utf16)
                .sum::<usize>() as f64
        };
        let c = self.checked.then(|| check(ex, &self.answer, self.hints));
        ExerciseReadouts {
            kind: ex.problem.id().to_string(),
            title: ex.problem.title().to_string(),
            problem_seed: self.problem_seed() as f64,
            position: self.set.iter().position(|t| *t == self.kind).unwrap_or(0) as f64,
            count: self.set.len() as f64,
            statement: ex.statement.clone(),
            formula: ex.formula.clone(),
            answer_kind: ex.answer_kind.name().to_string(),
            sign: ex.sign.name().to_string(),
            read: read_text,
            invalid,
            invalid_start: utf16(range.0),
            invalid_end: utf16(range.1),
            verdict: c
                .as_ref()
                .map_or(String::new(), |c| c.verdict.name().to_string()),
            score: c.as_ref().map_or(0.0, |c| c.score),
            misconception: c
                .as_ref()
                .and_then(|c| c.misconception)
                .unwrap_or("")
                .to_string(),
            message: c.as_ref().map_or(String::new(), |c| c.message.clone()),
            hint_text: ex
                .hints
                .iter()
                .take(self.hints)
                .map(|h| h.text.as_str())
                .collect::<Vec<_>>()
                .join("\n"),
            penalties: ex.hints.iter().map(|h| h.penalty).collect(),
            solution_text: if self.solution {
                ex.worked_solution().join("\n")
            } else {
                String::new()
            },
        }
    }

    fn frame(&self, view: &Viewport) -> MathResult<Vec<Drawn>> {
        self.cube.frame(view.width, view.height, view.emphasis)
    }

    fn camera_mut(&mut self) -> Option<&mut Camera> {
        self.cube.camera_mut()
    }

    fn set_degrees(&mut self, degrees: bool) {
        self.cube.set_degrees(degrees);
    }

    fn set_xyzw(&mut self, xyzw: bool) {
        self.cube.set_xyzw(xyzw);
    }
}
