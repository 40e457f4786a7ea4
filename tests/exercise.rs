//! The exercises' core (`crate/exercise/`): over 1,000 seeds of every type the model answer
//! agrees with glam and scores 1, each recognised misconception scores below 1 with its tag,
//! −q scores 1 where the sign is `either`, garbage is `invalid`; 20 seeds per type are pinned in
//! tests/golden/exercises.tsv. Natively and in Chromium.

mod common;

use common::exercise::*;
use glam::{DQuat, DVec3};
use quaternion_playground::exercise::prng::{student_seed, Rng};
use quaternion_playground::exercise::read::read;
use quaternion_playground::exercise::*;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const SEEDS: u64 = 1000;
const GOLDEN: &str = include_str!("golden/exercises.tsv");

fn typed(a: &Answer) -> String {
    a.input_text()
}

#[wasm_bindgen_test(unsupported = test)]
fn the_model_answer_agrees_with_glam_and_scores_1_for_1000_seeds_of_every_type() {
    for t in TYPES {
        for seed in 0..SEEDS {
            let ex = exercise(t, seed);
            let truth = oracle(&ex);
            // glam's answer is right too (for between-vectors: graded by the property).
            let d = distance(&ex.answer, &truth, Sign::Either);
            assert!(
                ex.takes.is_some() || d <= 1e-9,
                "{} seed {seed}: model {:?} vs glam {:?}: difference {d:e}",
                t.id(),
                ex.answer,
                truth
            );
            if t.sign() == Sign::Exact && t.answer_kind() == AnswerKind::Quaternion {
                let d = distance(&ex.answer, &truth, Sign::Exact);
                assert!(
                    d <= 1e-9,
                    "{} seed {seed}: sign differs from glam by {d:e}",
                    t.id()
                );
            }
            for answer in [typed(&ex.answer), typed(&truth)] {
                let c = check(&ex, &answer, 0);
                assert_eq!(
                    (c.verdict, c.score, c.misconception),
                    (Verdict::Correct, 1.0, None),
                    "{} seed {seed}: {answer} read as {}: {}",
                    t.id(),
                    c.read,
                    c.message
                );
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn every_misconception_scores_below_1_with_its_tag_and_each_type_shows_at_least_3() {
    for t in TYPES {
        let mut seen: Vec<(&str, usize)> = Vec::new();
        for seed in 0..SEEDS {
            let ex = exercise(t, seed);
            assert!(
                !ex.misconceptions.is_empty(),
                "{} seed {seed}: no misconception",
                t.id()
            );
            for m in &ex.misconceptions {
                assert!(
                    t.tags().contains(&m.tag),
                    "{}: tag {} is not listed in tags()",
                    t.id(),
                    m.tag
                );
                // Graded as read; typed out and read back for the first 100 seeds (reading
                // is the slow part in a debug build, and the model answers read every seed).
                let (score, tag, message) = grade(&ex, &m.answer, false);
                assert!(
                    score < 1.0,
                    "{} seed {seed} {}: score {score}",
                    t.id(),
                    m.tag
                );
                assert_eq!(
                    tag,
                    Some(m.tag),
                    "{} seed {seed}: {:?}: {message}",
                    t.id(),
                    m.answer
                );
                if seed < 100 {
                    let c = check(&ex, &typed(&m.answer), 0);
                    assert_eq!(
                        c.verdict,
                        Verdict::Wrong,
                        "{} seed {seed} {}: {}",
                        t.id(),
                        m.tag,
                        c.message
                    );
                    assert_eq!(
                        (c.score, c.misconception),
                        (score, tag),
                        "{} seed {seed}: {} read as {}",
                        t.id(),
                        typed(&m.answer),
                        c.read
                    );
                }
                match seen.iter_mut().find(|(tag, _)| *tag == m.tag) {
                    Some(s) => s.1 += 1,
                    None => seen.push((m.tag, 1)),
                }
            }
        }
        assert!(seen.len() >= 3, "{} shows only {seen:?}", t.id());
        // Every tag the type lists shows in a good share of the seeds (sign only where a student
        // typed −q, which is not among the generated wrong answers).
        for tag in t
            .tags()
            .iter()
            .filter(|t| !matches!(**t, "sign" | "unnormalized-axis"))
        {
            let n = seen.iter().find(|(s, _)| s == tag).map_or(0, |s| s.1);
            let share = if t == ProblemType::Gimbal
                || (t == ProblemType::Product && *tag != "component-order")
            {
                100
            } else {
                SEEDS as usize
            };
            assert!(
                n >= share,
                "{}: {tag} shows in {n} of {SEEDS} seeds, expected at least {share}: {seen:?}",
                t.id()
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn minus_q_scores_1_where_the_sign_is_either_and_is_named_where_it_is_exact() {
    for t in TYPES
        .iter()
        .filter(|t| t.answer_kind() == AnswerKind::Quaternion)
    {
        for seed in 0..SEEDS {
            let ex = exercise(*t, seed);
            let Answer::Quaternion(q) = ex.answer else {
                unreachable!()
            };
            let c = check(&ex, &typed(&Answer::Quaternion(-q)), 0);
            if t.sign() == Sign::Either {
                assert_eq!(
                    (c.verdict, c.score),
                    (Verdict::Correct, 1.0),
                    "{} seed {seed}: −q: {}",
                    t.id(),
                    c.message
                );
            } else {
                assert_eq!(
                    (c.verdict, c.misconception),
                    (Verdict::Wrong, Some("sign")),
                    "{} seed {seed}: −q",
                    t.id()
                );
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn between_vectors_accepts_any_rotation_that_takes_u_to_v_and_half_credits_a_non_unit_one() {
    for seed in 0..SEEDS {
        let ex = exercise(ProblemType::BetweenVectors, seed);
        let (u, v) = (given_v(&ex, "u"), given_v(&ex, "v"));
        // The half turn about the bisector (u + v)/|u + v| takes u to v: another right answer.
        let b = (u + v).normalize();
        let half_turn = DQuat::from_xyzw(b.x, b.y, b.z, 0.0);
        let c = check(&ex, &typed(&Answer::Quaternion(half_turn)), 0);
        assert_eq!(
            (c.verdict, c.score),
            (Verdict::Correct, 1.0),
            "seed {seed}: half turn {half_turn:?}: {}",
            c.message
        );
        let twice = check(&ex, &typed(&Answer::Quaternion(half_turn * 2.0)), 0);
        assert_eq!(
            (twice.score, twice.misconception),
            (0.5, Some("not-unit")),
            "seed {seed}"
        );
        // The turn u → v followed by a turn about v still takes u to v.
        let extra = DQuat::from_axis_angle(v, 1.0) * DQuat::from_rotation_arc(u, v);
        assert_eq!(
            check(&ex, &typed(&Answer::Quaternion(extra)), 0).score,
            1.0,
            "seed {seed}"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn garbage_is_invalid_with_a_message_and_a_range_and_costs_nothing() {
    let cases: [(ProblemType, &str, &str); 10] = [
        (ProblemType::Product, "", "type an answer"),
        (ProblemType::Product, "1 + * 2", "column 5"),
        (ProblemType::Product, "(1, 2, 3)", "4 components"),
        (ProblemType::Product, "(1, 2, foo, 4)", "component 3"),
        (
            ProblemType::AxisAngle,
            "cos(pi/8) + sin(pi/8) *",
            "expected",
        ),
        (ProblemType::Rotate, "1 + 2i + 3j + 4k", "vector"),
        (ProblemType::Rotate, "(1, 2, 3, 4)", "3 components"),
        (ProblemType::Matrix, "1, 0, 0; 0, 1, 0", "3 rows of 3"),
        (
            ProblemType::Matrix,
            "1, 0, 0; 0, 1, 0; 0, 0, (",
            "entry (3, 3)",
        ),
        (ProblemType::Gimbal, "maybe", "yes or no"),
    ];
    for (t, answer, expect) in cases {
        let ex = exercise(t, 3);
        let c = check(&ex, answer, 0);
        assert_eq!(
            c.verdict,
            Verdict::Invalid,
            "{} {answer:?}: {}",
            t.id(),
            c.message
        );
        assert_eq!(c.score, 0.0);
        assert!(
            c.message.contains(expect),
            "{} {answer:?}: message {:?} lacks {expect:?}",
            t.id(),
            c.message
        );
        let (start, end) = c.range.expect("a range");
        assert!(
            start <= end && end <= answer.chars().count(),
            "{answer:?}: range {start}..{end}"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_preview_says_how_the_answer_was_read() {
    // cos(π/8) = 0.92388, sin(π/8) = 0.38268 (tables).
    let r = read(AnswerKind::Quaternion, "cos(pi/8) + sin(pi/8)k").expect("reads");
    let Answer::Quaternion(q) = r.answer else {
        panic!("{r:?}")
    };
    assert!(
        (q.w - 0.923_879_5).abs() < 1e-7 && (q.z - 0.382_683_4).abs() < 1e-7,
        "{q:?}"
    );
    assert!(
        r.text.contains("(w, x, y, z) = (0.9239, 0, 0, 0.3827)"),
        "{}",
        r.text
    );
    assert!(r.text.contains("radians"), "{}", r.text);
    let r = read(AnswerKind::Quaternion, "(1/2, 1/2, 1/2, 1/2)").expect("reads");
    assert_eq!(
        r.answer,
        Answer::Quaternion(DQuat::from_xyzw(0.5, 0.5, 0.5, 0.5))
    );
    let r = read(AnswerKind::Vector, "rotate(rot(0,0,1,pi/2), 1, 0, 0)").expect("reads");
    let Answer::Vector(v) = r.answer else {
        panic!()
    };
    assert!((v - DVec3::Y).length() < 1e-12, "{v:?}");
    let r = read(AnswerKind::Matrix, "[1 0 0 0; 0 0 -1 0; 0 1 0 0; 0 0 0 1]").expect("reads");
    assert_eq!(
        (r.answer, r.bad_homogeneous),
        (
            Answer::Matrix([1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0]),
            false
        )
    );
    assert!(r.text.starts_with("4×4"), "{}", r.text);
    assert!(
        read(AnswerKind::Matrix, "1,0,0,1; 0,1,0,0; 0,0,1,0; 0,0,0,1")
            .expect("reads")
            .bad_homogeneous
    );
    assert_eq!(
        read(AnswerKind::YesNo, " Yes ").expect("reads").answer,
        Answer::YesNo(true)
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn hints_cost_their_stated_penalty_and_a_right_part_earns_half() {
    let ex = exercise(ProblemType::Slerp, 7);
    let answer = typed(&ex.answer);
    assert_eq!(ex.hints.len(), 3);
    assert_eq!(check(&ex, &answer, 1).score, 0.9);
    let all = check(&ex, &answer, 3).score;
    assert!((all - 0.9 * 0.8 * 0.7).abs() < 1e-12, "{all}");
    // Re(pq) = Re(qp) = p_w q_w − p_v·q_v: qp for pq has the right real part, so half credit.
    let seed = (0..100)
        .find(|s| given_text(&exercise(ProblemType::Product, *s), "form") == "pq")
        .expect("a pq seed");
    let ex = exercise(ProblemType::Product, seed);
    let (p, q) = (given_q(&ex, "p"), given_q(&ex, "q"));
    let c = check(&ex, &typed(&Answer::Quaternion(q * p)), 0);
    assert_eq!(
        (c.score, c.misconception),
        (0.5, Some("order")),
        "{}",
        c.message
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_generator_is_splitmix64_and_a_student_gets_their_own_seed() {
    // The reference SplitMix64's first output for seed 0.
    assert_eq!(Rng::new(0).next_u64(), 0xE220_A839_7B1D_CDAF);
    assert_eq!(student_seed("ada", 42), student_seed("ada", 42));
    assert_ne!(student_seed("ada", 42), student_seed("bob", 42));
    assert!(student_seed("ada", 42) < 1 << 53);
}

#[cfg(not(target_arch = "wasm32"))]
fn golden_line(ex: &Exercise) -> String {
    let values: Vec<String> = ex
        .answer
        .values()
        .iter()
        .map(|x| format!("{x:?}"))
        .collect();
    format!(
        "{}\t{}\t{}\t{}",
        ex.problem.id(),
        ex.seed,
        ex.statement,
        values.join(",")
    )
}

#[wasm_bindgen_test(unsupported = test)]
fn twenty_seeds_of_every_type_give_the_pinned_statement_and_answer() {
    let mut n = 0;
    for line in GOLDEN
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
    {
        let f: Vec<&str> = line.split('\t').collect();
        let t = ProblemType::parse(f[0]).expect("type");
        let seed: u64 = f[1].parse().expect("seed");
        let ex = exercise(t, seed);
        assert_eq!(ex.statement, f[2], "{} seed {seed}", f[0]);
        let pinned: Vec<f64> = f[3]
            .split(',')
            .map(|x| x.parse().expect("number"))
            .collect();
        let now = ex.answer.values();
        assert_eq!(pinned.len(), now.len());
        for (a, b) in pinned.iter().zip(&now) {
            assert!(
                (a - b).abs() <= 1e-12,
                "{} seed {seed}: pinned {a}, now {b}: difference {:e}",
                f[0],
                (a - b).abs()
            );
        }
        n += 1;
    }
    assert_eq!(n, 20 * TYPES.len());
}

/// Writes the golden file (run once, natively: `cargo test --test exercise -- --ignored`).
#[cfg(not(target_arch = "wasm32"))]
#[test]
#[ignore]
fn write_golden() {
    let mut out = String::from(
        "# type\tseed\tstatement\tanswer (w,x,y,z | x,y,z | 3x3 row by row | yes=1)\n",
    );
    for t in TYPES {
        for seed in 0..20 {
            out.push_str(&golden_line(&exercise(t, seed)));
            out.push('\n');
        }
    }
    std::fs::write(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/exercises.tsv"),
        out,
    )
    .expect("write");
}

#[wasm_bindgen_test(unsupported = test)]
fn golden_lines_worked_by_hand() {
    // product 0: (2 + j)(-i - j - k) = -2i - 2j - 2k - ji - j² - jk = -2i - 2j - 2k + k + 1 - i
    //          = 1 - 3i - 2j - k.
    let ex = exercise(ProblemType::Product, 0);
    assert_eq!(
        ex.statement,
        "Let p = 2 + j and q = -i - j - k. Find the product p q."
    );
    assert_eq!(check(&ex, "1 - 3i - 2j - k", 0).score, 1.0);
    // axis-angle 1: 90° about -x: (cos 45°, -sin 45°, 0, 0).
    let ex = exercise(ProblemType::AxisAngle, 1);
    assert!(
        ex.statement.contains("θ = 90°") && ex.statement.contains("(-1, 0, 0)"),
        "{}",
        ex.statement
    );
    assert_eq!(check(&ex, "(sqrt(2)/2, -sqrt(2)/2, 0, 0)", 0).score, 1.0);
    // matrix 0: q = (1/2, 0, -√3/2, 0); 1 - 2y² = -1/2, 2wy = -√3/2, so
    // R_q = [-1/2, 0, -√3/2; 0, 1, 0; √3/2, 0, -1/2].
    let ex = exercise(ProblemType::Matrix, 0);
    assert!(
        ex.statement.contains("(1/2, 0, -√3/2, 0)") && ex.statement.contains("column"),
        "{}",
        ex.statement
    );
    let c = check(&ex, "-1/2, 0, -sqrt(3)/2; 0, 1, 0; sqrt(3)/2, 0, -1/2", 0);
    assert_eq!(c.score, 1.0, "{}", c.message);
    // gimbal 1: ZXZEx is a proper Euler order with b = 180°: locked.
    let ex = exercise(ProblemType::Gimbal, 1);
    assert!(
        ex.statement.contains("b = 180°") && ex.statement.contains("ZXZEx"),
        "{}",
        ex.statement
    );
    assert_eq!(check(&ex, "yes", 0).score, 1.0);
    assert_eq!(check(&ex, "no", 0).misconception, Some("proper-euler"));
}
