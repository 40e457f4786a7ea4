//! The exercises for JavaScript: `exerciseTypes()`, `createExercise(type, seed)`,
//! `checkAnswer(type, seed, answer, hintsUsed?)` and `studentSeed(student, seed)`.
//!
//! Problems are regenerated from `(type, seed)` on every call, so a page keeps no answer key.

//!
//! With the feature `scene-exercise` alone (the scene's own module) only the scene class
//! `ExerciseScene` is here: the scene's readouts carry the problem, the preview and the verdict.
#![cfg_attr(not(feature = "exercise"), allow(dead_code, unused_imports))]

use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use super::array;
use super::scene_class::scene_class;
use crate::exercise::{self, prng, Exercise, Given, ProblemType};

#[cfg(feature = "scene-exercise")]
scene_class! {
    /// The exercise scene: one problem of the set (`set`, `type`, `seed`, `student`), the
    /// answer as typed with its preview (`readouts().read`, or `invalid` with the range), the
    /// verdict once `checked`, the hints shown (`hints`) and the worked solution (`solution`).
    /// The canvas shows the given data, and the rotation once the answer is right.
    ExerciseScene(crate::scenes::exercise::ExerciseScene) {
        state: ExerciseStateJs = "ExerciseState",
        patch: ExercisePatchJs = "Partial<ExerciseState>",
        readouts: ExerciseReadoutsJs = "ExerciseReadouts",
        records: [
            crate::scenes::exercise::ExerciseState,
            crate::scenes::exercise::ExerciseReadouts,
        ],
    }
}

/// The largest seed: JavaScript's `Number.MAX_SAFE_INTEGER`.
const MAX_SEED: f64 = 9_007_199_254_740_991.0;

fn set(target: &Object, key: &str, value: &JsValue) -> Result<(), JsValue> {
    Reflect::set(target, &JsValue::from_str(key), value).map(|_| ())
}

fn error(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

fn problem_type(value: &JsValue) -> Result<ProblemType, JsValue> {
    let Some(id) = value.as_string() else {
        return Err(error("the exercise type must be a string such as \"slerp\": use one of product, axis-angle, rotate, between-vectors, matrix, slerp, euler, gimbal"));
    };
    ProblemType::parse(&id).map_err(|m| error(&m))
}

fn seed(value: &JsValue) -> Result<u64, JsValue> {
    match value.as_f64() {
        Some(s) if s.fract() == 0.0 && (0.0..=MAX_SEED).contains(&s) => Ok(s as u64),
        _ => Err(error(&format!(
            "the seed must be a whole number from 0 to {MAX_SEED}, but it is {}",
            value
                .as_f64()
                .map(|s| s.to_string())
                .or_else(|| value
                    .as_string()
                    .map(|s| format!("the string \"{}\"", s.chars().take(20).collect::<String>())))
                .unwrap_or_else(|| "not a number".into())
        ))),
    }
}

fn given_object(ex: &Exercise) -> Result<Object, JsValue> {
    let o = Object::new();
    for (name, g) in &ex.given {
        let v: JsValue = match g {
            Given::Quaternion(c) => array(c).into(),
            Given::Vector(c) => array(c).into(),
            Given::Numbers(n) => array(n).into(),
            Given::Number(x) => JsValue::from_f64(*x),
            Given::Text(t) => JsValue::from_str(t),
        };
        set(&o, name, &v)?;
    }
    Ok(o)
}

/// The problem types as `[{ type, title }]`, in the lecture's order.
#[cfg(feature = "exercise")]
#[wasm_bindgen(js_name = exerciseTypes)]
pub fn exercise_types() -> Result<Array, JsValue> {
    let list = Array::new();
    for t in exercise::TYPES {
        let o = Object::new();
        set(&o, "type", &JsValue::from_str(t.id()))?;
        set(&o, "title", &JsValue::from_str(t.title()))?;
        let tags: Array = t.tags().iter().map(|s| JsValue::from_str(s)).collect();
        set(&o, "misconceptions", &tags)?;
        list.push(&o.into());
    }
    Ok(list)
}

/// The problem of `type` and `seed` (a whole number from 0 to 2^53 - 1), the same on every
/// machine: `{ type, seed, statement, formula, given, answerKind, sign, tolerance, hints,
/// solution }`. `given` holds the numbers by name, quaternions as `[w, x, y, z]` and angles in
/// radians; `answerKind` is `"quaternion"`, `"vector"`, `"matrix"` or `"yes-no"`; `sign` is
/// `"either"` (q and -q both right) or `"exact"`; `hints` are `[{ text, penalty }]`; `solution`
/// the worked solution's lines.
///
/// Throws an `Error` for an unknown type or a seed that is not a non-negative whole number.
/// Example: `createExercise("slerp", 7).given.t` is one of 1/4, 1/3, 2/3, 3/4.
#[cfg(feature = "exercise")]
#[wasm_bindgen(js_name = createExercise)]
pub fn create_exercise(kind: &JsValue, seed_value: &JsValue) -> Result<JsValue, JsValue> {
    let ex = exercise::exercise(problem_type(kind)?, seed(seed_value)?);
    let o = Object::new();
    set(&o, "type", &JsValue::from_str(ex.problem.id()))?;
    set(&o, "seed", &JsValue::from_f64(ex.seed as f64))?;
    set(&o, "statement", &JsValue::from_str(&ex.statement))?;
    set(&o, "formula", &JsValue::from_str(&ex.formula))?;
    set(&o, "given", &given_object(&ex)?.into())?;
    set(&o, "answerKind", &JsValue::from_str(ex.answer_kind.name()))?;
    set(&o, "sign", &JsValue::from_str(ex.sign.name()))?;
    set(&o, "tolerance", &JsValue::from_f64(ex.tolerance))?;
    let hints = Array::new();
    for h in &ex.hints {
        let hint = Object::new();
        set(&hint, "text", &JsValue::from_str(&h.text))?;
        set(&hint, "penalty", &JsValue::from_f64(h.penalty))?;
        hints.push(&hint.into());
    }
    set(&o, "hints", &hints)?;
    let solution: Array = ex
        .worked_solution()
        .iter()
        .map(|l| JsValue::from_str(l))
        .collect();
    set(&o, "solution", &solution)?;
    Ok(o.into())
}

/// Checks `answer` (a string: the calculator's language, `(w, x, y, z)`, `(x, y, z)`, matrix rows
/// separated by `;`, or `yes` / `no`) for the problem of `type` and `seed`, with the penalties of
/// the first `hintsUsed` hints (default 0): `{ verdict, score, misconception, message, read }`.
/// `verdict` is `"correct"`, `"wrong"` or `"invalid"` (unreadable: score 0, nothing counted,
/// with `start` and `end`, the string indices of the range to underline); `misconception` a tag
/// such as `"order"` or null; `read` how the answer was read.
///
/// Throws an `Error` for an unknown type, a bad seed, an answer that is not a string, or a
/// `hintsUsed` that is not a whole number from 0 to 3.
#[cfg(feature = "exercise")]
#[wasm_bindgen(js_name = checkAnswer)]
pub fn check_answer(
    kind: &JsValue,
    seed_value: &JsValue,
    answer: &JsValue,
    hints_used: Option<f64>,
) -> Result<JsValue, JsValue> {
    let problem = problem_type(kind)?;
    let seed = seed(seed_value)?;
    let Some(text) = answer.as_string() else {
        return Err(error(
            "the answer must be a string, such as \"(1, 0, 0, 0)\" or \"cos(pi/8) + sin(pi/8)k\"",
        ));
    };
    let hints = match hints_used {
        None => 0,
        Some(h) if h.fract() == 0.0 && (0.0..=3.0).contains(&h) => h as usize,
        Some(_) => return Err(error("hintsUsed must be a whole number from 0 to 3")),
    };
    let ex = exercise::exercise(problem, seed);
    let c = exercise::check(&ex, &text, hints);
    let o = Object::new();
    set(&o, "verdict", &JsValue::from_str(c.verdict.name()))?;
    set(&o, "score", &JsValue::from_f64(c.score))?;
    set(
        &o,
        "misconception",
        &c.misconception.map_or(JsValue::NULL, JsValue::from_str),
    )?;
    set(&o, "message", &JsValue::from_str(&c.message))?;
    set(&o, "read", &JsValue::from_str(&c.read))?;
    if let Some((start, end)) = c.range {
        let utf16 =
            |chars: usize| text.chars().take(chars).map(char::len_utf16).sum::<usize>() as f64;
        set(&o, "start", &JsValue::from_f64(utf16(start)))?;
        set(&o, "end", &JsValue::from_f64(utf16(end)))?;
    }
    Ok(o.into())
}

/// The seed of one student's problems: `student` (any text) hashed with the course's `seed`
/// (FNV-1a), a whole number below 2^53, the same on every machine.
#[cfg(feature = "exercise")]
#[wasm_bindgen(js_name = studentSeed)]
pub fn student_seed(student: &str, seed_value: &JsValue) -> Result<f64, JsValue> {
    Ok(prng::student_seed(student, seed(seed_value)?) as f64)
}
