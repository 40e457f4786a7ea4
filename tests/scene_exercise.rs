//! The exercise scene (`exercise`): the problem a link names, the preview while typing, the
//! verdict once checked, hints and their penalty, the set and the student's seed, refusals by
//! name; natively and in Chromium.

mod common;

use common::contract::{contract_holds, refuses};
use quaternion_playground::exercise::{exercise, ProblemType};
use quaternion_playground::picture::Viewport;
use quaternion_playground::scenes::exercise::*;
use quaternion_playground::scenes::Scene;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn patch(f: impl FnOnce(&mut ExercisePatch)) -> ExercisePatch {
    let mut p = ExercisePatch::default();
    f(&mut p);
    p
}

/// FNV-1a, 64 bit, of the name's bytes then the seed's 8 little-endian bytes, kept below 2^53:
/// written out again here from the published constants.
fn fnv(name: &str, seed: u64) -> u64 {
    let mut h: u64 = 14_695_981_039_346_656_037;
    for b in name.bytes().chain(seed.to_le_bytes()) {
        h = (h ^ b as u64).wrapping_mul(1_099_511_628_211);
    }
    h % (1 << 53)
}

#[wasm_bindgen_test(unsupported = test)]
fn the_state_comes_back_exactly_as_given() {
    contract_holds::<ExerciseScene>(ExerciseState {
        set: "slerp, euler".into(),
        kind: "euler".into(),
        seed: 42.0,
        student: "ada".into(),
        answer: "(1, 0, 0, 0)".into(),
        hints: 2.0,
        solution: true,
        checked: true,
    });
}

#[wasm_bindgen_test(unsupported = test)]
fn a_link_names_the_problem_and_a_set_starts_at_its_first_type() {
    let mut s = ExerciseScene::default();
    assert!(s
        .set_state(patch(|p| {
            p.kind = Some("slerp".into());
            p.seed = Some(7.0);
        }))
        .is_empty());
    assert_eq!(
        s.readouts().statement,
        exercise(ProblemType::Slerp, 7).statement
    );
    let mut s = ExerciseScene::default();
    s.set_state(patch(|p| {
        p.set = Some("euler,gimbal".into());
        p.seed = Some(42.0);
    }));
    assert_eq!(
        (
            s.readouts().kind.as_str(),
            s.readouts().count,
            s.readouts().position
        ),
        ("euler", 2.0, 0.0)
    );
    // A type outside the set shows the set's first.
    s.set_state(patch(|p| p.kind = Some("gimbal".into())));
    assert_eq!(s.readouts().kind, "gimbal");
    s.set_state(patch(|p| p.kind = Some("slerp".into())));
    assert_eq!(
        (s.state().kind.as_str(), s.readouts().kind.as_str()),
        ("slerp", "euler")
    );
    // A student's problems: the seed hashed with the name.
    s.set_state(patch(|p| p.student = Some("ada".into())));
    let seed = fnv("ada", 42);
    assert_eq!(s.readouts().problem_seed, seed as f64);
    assert_eq!(
        s.readouts().statement,
        exercise(ProblemType::Euler, seed).statement
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn typing_shows_the_preview_and_checking_gives_the_verdict() {
    let mut s = ExerciseScene::default();
    // axis-angle seed 1: 90° about -x, q = (√2/2, -√2/2, 0, 0) by hand.
    s.set_state(patch(|p| {
        p.kind = Some("axis-angle".into());
        p.seed = Some(1.0);
        p.answer = Some("(sqrt(2)/2, -sqrt(2)/2, 0, 0)".into());
    }));
    let r = s.readouts();
    assert!(r.read.contains("(0.7071, -0.7071, 0, 0)"), "{}", r.read);
    assert_eq!(r.verdict, "", "no verdict before checking");
    let view = Viewport {
        width: 400.0,
        height: 300.0,
        emphasis: 1.0,
        pixel_ratio: 1.0,
    };
    let before = s.frame(&view).expect("frame");
    s.set_state(patch(|p| p.checked = Some(true)));
    let r = s.readouts();
    assert_eq!(
        (r.verdict.as_str(), r.score),
        ("correct", 1.0),
        "{}",
        r.message
    );
    assert_ne!(
        s.frame(&view).expect("frame"),
        before,
        "the rotation is drawn after a right answer"
    );
    // Typing again clears the check.
    s.set_state(patch(|p| {
        p.answer = Some("(sqrt(2)/2, -sqrt(2)/2, 0, 1)".into())
    }));
    assert_eq!(s.readouts().verdict, "");
    // 90° used for θ/2: (cos 90°, -sin 90°, 0, 0) = (0, -1, 0, 0) is the half-angle mistake.
    s.set_state(patch(|p| {
        p.answer = Some("-i".into());
        p.checked = Some(true);
    }));
    let r = s.readouts();
    assert_eq!(
        (r.verdict.as_str(), r.misconception.as_str()),
        ("wrong", "half-angle"),
        "{}",
        r.message
    );
    // Unreadable: the message and the range, no verdict of wrong.
    s.set_state(patch(|p| p.answer = Some("1 + * 2".into())));
    let r = s.readouts();
    assert!(r.invalid.contains("column 5"), "{}", r.invalid);
    assert_eq!((r.invalid_start, r.invalid_end), (4.0, 5.0));
}

#[wasm_bindgen_test(unsupported = test)]
fn hints_cost_their_penalty_and_a_new_seed_starts_the_problem_again() {
    let mut s = ExerciseScene::default();
    let model = exercise(ProblemType::Product, 1).answer.input_text();
    s.set_state(patch(|p| {
        p.answer = Some(model.clone());
        p.hints = Some(1.0);
        p.checked = Some(true);
        p.solution = Some(true);
    }));
    let r = s.readouts();
    assert_eq!(r.score, 0.9);
    assert_eq!(r.hint_text.lines().count(), 1);
    assert_eq!(r.penalties, vec![0.1, 0.2, 0.3]);
    assert!(
        r.solution_text.contains("(5.10)") || r.solution_text.contains("inverse"),
        "{}",
        r.solution_text
    );
    s.set_state(patch(|p| p.seed = Some(2.0)));
    let st = s.state();
    assert_eq!(
        (st.answer.as_str(), st.hints, st.solution, st.checked),
        ("", 0.0, false, false)
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_values_are_refused_by_name_and_the_value_before_stays() {
    let mut s = ExerciseScene::default();
    refuses(
        &mut s,
        patch(|p| p.seed = Some(-1.0)),
        "seed",
        "whole number",
    );
    refuses(
        &mut s,
        patch(|p| p.seed = Some(0.5)),
        "seed",
        "whole number",
    );
    refuses(
        &mut s,
        patch(|p| p.kind = Some("nope".into())),
        "type",
        "unknown exercise type",
    );
    refuses(
        &mut s,
        patch(|p| p.set = Some("product,nope".into())),
        "set",
        "unknown exercise type",
    );
    refuses(
        &mut s,
        patch(|p| p.set = Some(" , ".into())),
        "set",
        "at least one",
    );
    refuses(&mut s, patch(|p| p.hints = Some(4.0)), "hints", "0 to 3");
    refuses(
        &mut s,
        patch(|p| p.student = Some("x".repeat(101))),
        "student",
        "longer than 100",
    );
}
