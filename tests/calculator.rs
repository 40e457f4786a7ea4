//! The calculator: the table of worked examples and errors (tests/vectors/calculator-examples.json,
//! expected values derived by hand, shared with tests/js/calculator.test.mjs), the working shown,
//! the limits, print-then-parse round trips over generated expressions, and the replay of the
//! fuzzer's corpus (tests/calculator-corpus). Runs natively and in Chromium.

mod common;

use common::*;
use quaternion_playground::calculator::ast::{BinaryOp, Expr, ExprKind, Unit};
use quaternion_playground::calculator::functions::FUNCTIONS;
use quaternion_playground::calculator::{
    check_source, evaluate, parse, Evaluation, Kind, Span, Statement, Value,
};
use quaternion_playground::quaternion::quaternion;
use serde_json::Value as Json;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const TABLE: &str = include_str!("vectors/calculator-examples.json");

fn table() -> Json {
    serde_json::from_str(TABLE).expect("calculator-examples.json is JSON")
}

fn numbers(v: &Json) -> Vec<f64> {
    v.as_array()
        .expect("an array of numbers")
        .iter()
        .map(|n| n.as_f64().expect("a number"))
        .collect()
}

fn variables(case: &Json) -> Vec<(String, Value)> {
    let Some(vars) = case.get("variables").and_then(|v| v.as_object()) else {
        return Vec::new();
    };
    vars.iter()
        .map(|(name, v)| {
            let c = numbers(v);
            assert_eq!(c.len(), 4, "table variables are quaternions");
            (
                name.clone(),
                Value::quaternion(quaternion(c[0], c[1], c[2], c[3])),
            )
        })
        .collect()
}

fn eval(source: &str) -> Evaluation {
    evaluate(source, &[], 4).unwrap_or_else(|e| panic!("{source:?} failed: {e}"))
}

// ---- the table ----

#[wasm_bindgen_test(unsupported = test)]
fn every_worked_example_evaluates_to_its_hand_derived_value_and_kind() {
    let table = table();
    let cases = table["examples"].as_array().expect("examples");
    assert!(cases.len() >= 60, "the table has {} examples", cases.len());
    for case in cases {
        let source = case["source"].as_str().expect("source");
        let vars = variables(case);
        let named: Vec<(&str, Value)> = vars.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        let r = evaluate(source, &named, 4).unwrap_or_else(|e| panic!("{source:?} failed: {e}"));
        let kind = case["kind"].as_str().expect("kind");
        assert_eq!(
            r.value.kind.name(),
            kind,
            "{source:?}: kind ({})",
            case["why"]
        );
        assert_all_close(
            &format!("{source:?} ({})", case["why"]),
            &r.value.components(),
            &numbers(&case["value"]),
            case["tol"].as_f64().expect("tol"),
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn every_bad_input_names_what_is_wrong_and_its_range() {
    let table = table();
    let cases = table["errors"].as_array().expect("errors");
    assert!(cases.len() >= 30, "the table has {} errors", cases.len());
    for case in cases {
        let source = case["source"].as_str().expect("source");
        let e = match evaluate(source, &[], 4) {
            Ok(r) => panic!("{source:?} should fail but gave {}", r.value.text()),
            Err(e) => e,
        };
        let expected = case["message"].as_str().expect("message");
        assert!(
            e.message().contains(expected),
            "{source:?}: message {:?} does not contain {expected:?}",
            e.message()
        );
        let span = Span::new(
            case["start"].as_u64().expect("start") as usize,
            case["end"].as_u64().expect("end") as usize,
        );
        assert_eq!(e.span, span, "{source:?}: the range of {:?}", e.message());
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_issues_example_error_reads_exactly_expected_a_number_or_paren_at_column_5() {
    let e = evaluate("1 + * 2", &[], 4).expect_err("1 + * 2 is bad");
    assert_eq!(
        e.message(),
        "expected a number or '(' at column 5: found '*'"
    );
    assert_eq!(e.span, Span::new(4, 5));
}

// ---- the working shown ----

#[wasm_bindgen_test(unsupported = test)]
fn a_quaternion_product_is_worked_term_by_term_then_by_formula_5_10_and_the_matrix() {
    let r = eval("(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)");
    assert_eq!(r.steps.len(), 1, "one product");
    let step = &r.steps[0];
    let has = |line: &str| {
        assert!(
            step.lines.iter().any(|l| l == line),
            "missing line {line:?} in {:#?}",
            step.lines
        )
    };
    // By hand: 2i times each term of q, then i^2 = -1, ij = k, ik = -j.
    has("1·(5 + 6i + 7j + 8k) = 5 + 6i + 7j + 8k");
    has("2i·(5 + 6i + 7j + 8k) = 10i + 12i² + 14ij + 16ik = 10i - 12 + 14k - 16j");
    has("3j·(5 + 6i + 7j + 8k) = 15j + 18ji + 21j² + 24jk = 15j - 18k - 21 + 24i");
    has("4k·(5 + 6i + 7j + 8k) = 20k + 24ki + 28kj + 32k² = 20k + 24j - 28i - 32");
    has("w = p0q0 - p1q1 - p2q2 - p3q3 = 1·5 - 2·6 - 3·7 - 4·8 = -60");
    has("x = p0q1 + p1q0 + p2q3 - p3q2 = 1·6 + 2·5 + 3·8 - 4·7 = 12");
    has("y = p0q2 - p1q3 + p2q0 + p3q1 = 1·7 - 2·8 + 3·5 + 4·6 = 30");
    has("z = p0q3 + p1q2 - p2q1 + p3q0 = 1·8 + 2·7 - 3·6 + 4·5 = 24");
    has("pq = -60 + 12i + 30j + 24k");
    let m = step.matrix.as_ref().expect("the matrix form");
    // The lecture's P for p = (1, 2, 3, 4), row by row.
    let p_rows = [
        1.0, -2.0, -3.0, -4.0, 2.0, 1.0, -4.0, 3.0, 3.0, 4.0, 1.0, -2.0, 4.0, -3.0, 2.0, 1.0,
    ];
    assert_all_close("P", &m.left, &p_rows, 0.0);
    assert_all_close("q", &m.right, &[5.0, 6.0, 7.0, 8.0], 0.0);
    assert_all_close("P q", &m.result, &[-60.0, 12.0, 30.0, 24.0], 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn complex_product_and_quotient_show_the_lectures_formulas_with_the_numbers() {
    let r = eval("(1 + 2i)(3 + 4i)");
    assert_eq!(
        r.steps[0].lines[1..],
        [
            "(a + bi)(c + di) = (ac - bd) + (ad + bc)i".to_string(),
            "= (1·3 - 2·4) + (1·4 + 2·3)i".to_string(),
            "= -5 + 10i".to_string(),
        ]
    );
    let r = eval("(1 + 2i)/(3 + 4i)");
    assert_eq!(
        r.steps[0].lines[1..],
        [
            "(a + bi)/(c + di) = (ac + bd)/(c² + d²) + (bc - ad)/(c² + d²) i".to_string(),
            "= (1·3 + 2·4)/(3² + 4²) + (2·3 - 1·4)/(3² + 4²) i".to_string(),
            "= 11/25 + 2/25 i".to_string(),
            "= 0.44 + 0.08i".to_string(),
        ]
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn an_inverse_is_shown_as_the_conjugate_over_the_squared_norm() {
    let r = eval("inv(1 + 2i + 3j + 4k)");
    assert_eq!(
        r.steps[0].lines,
        [
            "q^-1 = q* / |q|²",
            "q = 1 + 2i + 3j + 4k",
            "q* = 1 - 2i - 3j - 4k",
            "|q|² = 1² + 2² + 3² + 4² = 30",
            "q^-1 = (1 - 2i - 3j - 4k) / 30 = 0.0333 - 0.0667i - 0.1j - 0.1333k",
        ]
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn a_quaternion_quotient_states_the_inverse_is_on_the_right_then_multiplies() {
    let r = eval("i / j");
    assert_eq!(r.steps.len(), 2, "the inverse of j, then i times it");
    assert!(
        r.steps[0].title.contains("the inverse on the right"),
        "{}",
        r.steps[0].title
    );
    assert!(
        r.steps[0]
            .lines
            .contains(&"q^-1 = (-j) / 1 = -j".to_string()),
        "{:?}",
        r.steps[0].lines
    );
    assert!(
        r.steps[1].lines.contains(&"i·(-j) = -ij = -k".to_string()),
        "{:?}",
        r.steps[1].lines
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_working_shows_the_chosen_number_of_decimals() {
    let r = evaluate("inv(3k)", &[], 2).expect("inv(3k)");
    assert!(
        r.steps[0]
            .lines
            .contains(&"q^-1 = (-3k) / 9 = -0.33k".to_string()),
        "{:?}",
        r.steps[0].lines
    );
    let r = evaluate("inv(3k)", &[], 6).expect("inv(3k)");
    assert!(
        r.steps[0]
            .lines
            .contains(&"q^-1 = (-3k) / 9 = -0.333333k".to_string()),
        "{:?}",
        r.steps[0].lines
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn at_most_twelve_pieces_of_working_are_kept_and_the_rest_counted() {
    let source = ["(i + j)(j + k)"; 20].join("; ");
    let r = eval(&source);
    assert_eq!(r.steps.len(), 12);
    assert_eq!(r.steps_omitted, 8);
}

#[wasm_bindgen_test(unsupported = test)]
fn every_line_reports_its_value_and_assigned_name() {
    let r = eval("a = 1 + i\n\nb = a a\nb + 1");
    let summary: Vec<(usize, Option<&str>, Vec<f64>)> = r
        .lines
        .iter()
        .map(|l| (l.line, l.name.as_deref(), l.value.components()))
        .collect();
    assert_eq!(
        summary,
        [
            (1, Some("a"), vec![1.0, 1.0]),
            (3, Some("b"), vec![0.0, 2.0]),
            (4, None, vec![1.0, 2.0]),
        ]
    );
    assert_eq!(r.value.kind, Kind::Complex);
}

#[wasm_bindgen_test(unsupported = test)]
fn values_print_in_the_calculators_own_syntax() {
    assert_eq!(
        eval("(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)").value.text(),
        "-60 + 12i + 30j + 24k"
    );
    assert_eq!(eval("3 - 4i").value.text(), "3 - 4i");
    assert_eq!(eval("vec(1 + 2i - 3j)").value.text(), "(2, -3, 0)");
    assert_eq!(eval("-0.5").value.text(), "-0.5");
}

// ---- limits ----

#[wasm_bindgen_test(unsupported = test)]
fn a_long_chain_of_operations_is_refused_before_it_can_overflow_the_stack() {
    let source = ["1"; 300].join(" + ");
    let e = evaluate(&source, &[], 4).expect_err("300 terms");
    assert!(
        e.message().contains("the expression is too long"),
        "{}",
        e.message()
    );
    let fine = ["1"; 150].join(" + ");
    assert_close("150 ones", eval(&fine).value.re(), 150.0, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn an_input_longer_than_ten_thousand_characters_is_refused() {
    let source = "1".repeat(10_001);
    let e = evaluate(&source, &[], 4).expect_err("too long");
    assert!(
        e.message()
            .starts_with("the input is too long at column 10001"),
        "{}",
        e.message()
    );
    assert_eq!(e.span, Span::new(10_000, 10_001));
}

#[wasm_bindgen_test(unsupported = test)]
fn deep_nesting_is_refused_at_any_depth_without_a_crash() {
    for depth in [65, 1000, 4000] {
        let source = format!("{}1{}", "(".repeat(depth), ")".repeat(depth));
        let e = evaluate(&source, &[], 4).expect_err("too deep");
        assert!(
            e.message().contains("nested too deeply"),
            "{depth}: {}",
            e.message()
        );
    }
    let ok = format!("{}1{}", "(".repeat(60), ")".repeat(60));
    assert_close("60 parentheses", eval(&ok).value.re(), 1.0, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn reserved_or_non_finite_variables_are_refused() {
    let v = Value::real(1.0);
    for name in ["i", "pi", "conj", "2x", ""] {
        assert!(evaluate("1", &[(name, v)], 4).is_err(), "variable {name:?}");
    }
    assert!(evaluate("1", &[("t", Value::real(f64::NAN))], 4).is_err());
}

// ---- print, then parse again ----

fn leaf(rng: &mut Rng) -> ExprKind {
    match rng.next_u64() % 7 {
        0 => ExprKind::Number((rng.range(0.0, 100.0) * 100.0).round() / 100.0),
        1 => ExprKind::Number([0.0, 1e-7, 2.5e20, 1e300, 0.1][(rng.next_u64() % 5) as usize]),
        2 => ExprKind::Unit([Unit::I, Unit::J, Unit::K][(rng.next_u64() % 3) as usize]),
        3 => ExprKind::Constant(if rng.next_u64() % 2 == 0 { "pi" } else { "e" }),
        4 => ExprKind::Variable(
            ["p", "q", "x1", "angle_2"][(rng.next_u64() % 4) as usize].to_string(),
        ),
        _ => ExprKind::Number((rng.next_u64() % 10) as f64),
    }
}

fn generate(rng: &mut Rng, depth: usize) -> Expr {
    let here = Span::default();
    if depth == 0 || rng.next_u64() % 4 == 0 {
        return Expr::new(leaf(rng), here);
    }
    let kind = match rng.next_u64() % 9 {
        0 => ExprKind::Neg(Box::new(generate(rng, depth - 1))),
        1 => {
            let f = &FUNCTIONS[(rng.next_u64() as usize) % FUNCTIONS.len()];
            ExprKind::Call(
                f.name,
                (0..f.arity).map(|_| generate(rng, depth - 1)).collect(),
            )
        }
        2 => ExprKind::Binary(
            BinaryOp::Mul,
            Box::new(Expr::new(
                ExprKind::Number(rng.next_u64() as f64 % 10.0),
                here,
            )),
            Box::new(Expr::new(ExprKind::Unit(Unit::J), here)),
        ),
        n => {
            let op = [
                BinaryOp::Add,
                BinaryOp::Sub,
                BinaryOp::Mul,
                BinaryOp::Div,
                BinaryOp::Pow,
                BinaryOp::Mul,
            ][(n - 3) as usize];
            ExprKind::Binary(
                op,
                Box::new(generate(rng, depth - 1)),
                Box::new(generate(rng, depth - 1)),
            )
        }
    };
    Expr::new(kind, here)
}

#[wasm_bindgen_test(unsupported = test)]
fn printing_a_generated_expression_and_parsing_it_again_gives_the_same_tree() {
    let mut rng = Rng::new(6);
    for _ in 0..SWEEP {
        let e = generate(&mut rng, 6);
        let printed = e.to_string();
        let program =
            parse(&printed).unwrap_or_else(|err| panic!("{printed:?} does not parse: {err}"));
        assert_eq!(program.statements.len(), 1, "{printed:?}");
        match &program.statements[0] {
            Statement::Expression(again) => {
                assert!(*again == e, "{printed:?} parses to {again:?}, not {e:?}")
            }
            other => panic!("{printed:?} parsed as {other:?}"),
        }
        assert_eq!(program.to_string(), printed, "printing is stable");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_printer_puts_parentheses_only_where_the_grammar_needs_them() {
    let cases = [
        ("(1 + 2) * 3", "(1 + 2) * 3"),
        ("1 + (2 * 3)", "1 + 2 * 3"),
        ("(-2)^2", "(-2)^2"),
        ("-(2^2)", "-2^2"),
        ("(2^3)^2", "(2^3)^2"),
        ("2^(3^2)", "2^3^2"),
        ("1 - (2 - 3)", "1 - (2 - 3)"),
        ("2 i", "2i"),
        ("(1 + i)(1 - i)", "(1 + i) * (1 - i)"),
        ("p = 2 ij", "p = 2 * (i * j)"),
    ];
    for (source, printed) in cases {
        assert_eq!(
            parse(source).expect(source).to_string(),
            printed,
            "{source:?}"
        );
    }
}

// ---- the fuzzer's corpus ----

mod corpus {
    include!("calculator-corpus/list.rs");
}

#[wasm_bindgen_test(unsupported = test)]
fn every_input_in_the_fuzz_corpus_still_passes_the_fuzz_targets_checks() {
    assert!(
        corpus::CORPUS.len() >= 20,
        "the corpus has {} inputs",
        corpus::CORPUS.len()
    );
    for (name, bytes) in corpus::CORPUS {
        // Panics, naming the input, if one of the fuzz target's checks fails.
        let source = String::from_utf8_lossy(bytes);
        assert!(!name.is_empty());
        check_source(&source);
    }
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn the_embedded_corpus_list_names_every_file_in_the_corpus_folder() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/calculator-corpus");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .expect("tests/calculator-corpus")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n != "list.rs")
        .collect();
    files.sort();
    let mut listed: Vec<String> = corpus::CORPUS.iter().map(|(n, _)| n.to_string()).collect();
    listed.sort();
    assert_eq!(
        listed, files,
        "run scripts/corpus-list.sh after changing the corpus"
    );
}

// ---- random token soup, under both targets ----

#[wasm_bindgen_test(unsupported = test)]
fn random_token_soup_never_breaks_the_fuzz_targets_checks() {
    const PIECES: &[&str] = &[
        "1", "2.5", "1e308", "0", ".", "e", "pi", "i", "j", "k", "ij", "p", "q", "x", "+", "-",
        "*", "/", "^", "(", ")", ",", "=", "\n", ";", " ", "conj(", "inv(", "log(", "pow(", "rot(",
        "slerp(", "rotate(", "axis(", "deg(", "#", "π", "−", "$",
    ];
    let mut rng = Rng::new(66);
    for _ in 0..3 * SWEEP {
        let n = 1 + (rng.next_u64() % 24) as usize;
        let source: String = (0..n)
            .map(|_| PIECES[(rng.next_u64() as usize) % PIECES.len()])
            .collect();
        check_source(&source);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn results_that_overflow_are_errors_not_infinity() {
    for source in [
        "exp(1000)",
        "(1e200 + 1e200j)^2",
        "10^400",
        "2^1000000",
        "1e308 + 1e308",
    ] {
        let e = evaluate(source, &[], 4).expect_err(source);
        assert!(
            e.message().contains("the result is too large"),
            "{source}: {}",
            e.message()
        );
    }
}
