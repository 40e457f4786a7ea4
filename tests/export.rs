//! The test-file export (crate/export): every listed target gives a file; bad choices are refused
//! by name; and every expected value in the cases agrees with an independent oracle (glam's own
//! operators, or values worked out by hand from the lecture), within 1e-12.
//! tests/cpp/run.sh compiles the C++ files with g++ and runs them.

mod common;

use std::f64::consts::PI;

use common::{assert_all_close, max_diff};
use glam::{DMat4, DQuat, DVec3, EulerRot};
use quaternion_playground::export::cases::{cases, Expected, Operation};
use quaternion_playground::export::{convention, export_tests, seed, ExportError, TARGETS};
use quaternion_playground::matrix::to_rows;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn glam_quat(c: &[f64; 4]) -> DQuat {
    DQuat::from_xyzw(c[1], c[2], c[3], c[0])
}

fn lecture_order(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

fn every_choice() -> Vec<(&'static str, &'static str, &'static str)> {
    TARGETS
        .iter()
        .flat_map(|t| {
            t.frameworks
                .iter()
                .flat_map(move |f| t.conventions.iter().map(move |c| (t.language, *f, *c)))
        })
        .collect()
}

#[wasm_bindgen_test(unsupported = test)]
fn every_listed_choice_gives_a_file_naming_every_case_and_its_formula() {
    for (language, framework, convention_id) in every_choice() {
        let file = export_tests(language, framework, convention_id, 1)
            .unwrap_or_else(|e| panic!("{language}/{framework}/{convention_id}: {e}"));
        let conv = convention(convention_id).expect("a listed convention exists");
        let list = cases(&conv, 1).expect("the cases compute");
        assert!(list.len() >= 35, "{} cases only", list.len());
        let shader = matches!(language, "hlsl" | "glsl");
        for case in &list {
            if shader && matches!(case.operation, Operation::FromEuler { .. }) {
                assert!(
                    !file.text.contains(&case.id),
                    "{}: shaders leave Euler out",
                    file.filename
                );
                continue;
            }
            assert!(
                file.text.contains(&case.id),
                "{}: case {} is not in the file",
                file.filename,
                case.id
            );
            assert!(
                file.text.contains(case.formula),
                "{}: the formula of {} is not in the file",
                file.filename,
                case.id
            );
            assert!(
                case.tolerance > 0.0 && case.tolerance <= 1e-4,
                "{}: tolerance {}",
                case.id,
                case.tolerance
            );
        }
        assert!(
            file.text.contains("ADAPTER"),
            "{}: no adapter section",
            file.filename
        );
        assert!(
            file.filename
                .contains(convention_id.split('-').next().unwrap_or(""))
                || language == "csharp",
            "{}",
            file.filename
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_same_seed_gives_the_same_text_and_another_seed_other_seeded_cases() {
    let a = export_tests("cpp", "doctest", "vgp334", 1).unwrap();
    let b = export_tests("cpp", "doctest", "vgp334", 1).unwrap();
    let c = export_tests("cpp", "doctest", "vgp334", 2).unwrap();
    assert_eq!(a, b);
    assert_ne!(a.text, c.text);
    assert_eq!(a.filename, "test_quaternion_vgp334_doctest_seed1.cpp");
    // The fixed cases are the same in both.
    assert!(c.text.contains("-60.0, 12.0, 30.0, 24.0"));
}

#[wasm_bindgen_test(unsupported = test)]
fn a_bad_choice_is_refused_by_name_with_the_valid_choices() {
    let message = |r: Result<_, ExportError>| r.err().map(|e| e.to_string()).unwrap_or_default();
    let m = message(export_tests("rust", "doctest", "vgp334", 1));
    assert!(
        m.contains("unknown language \"rust\"") && m.contains("\"cpp\""),
        "{m}"
    );
    let m = message(export_tests("cpp", "boost", "vgp334", 1));
    assert!(
        m.contains("unknown framework \"boost\"") && m.contains("\"doctest\""),
        "{m}"
    );
    let m = message(export_tests("cpp", "doctest", "unreal", 1));
    assert!(
        m.contains("unknown convention \"unreal\"") && m.contains("\"glm\""),
        "{m}"
    );
    for bad in [-1.0, 0.5, f64::NAN, f64::INFINITY, 4294967296.0] {
        let m = seed(bad).err().map(|e| e.to_string()).unwrap_or_default();
        assert!(
            m.contains("must be an integer from 0 to 4294967295"),
            "{bad}: {m}"
        );
    }
    assert_eq!(seed(4294967295.0).ok(), Some(u32::MAX));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_lecture_examples_are_in_the_cases_as_worked_by_hand() {
    let list = cases(&convention("vgp334").unwrap(), 1).unwrap();
    let expected = |id: &str| {
        list.iter()
            .find(|c| c.id == id)
            .map(|c| c.expected.clone())
            .unwrap()
    };
    let quat = |value: [f64; 4]| Expected::Quaternion {
        value,
        either_sign: false,
    };
    // (5.10) by hand: (1,2,3,4)(5,6,7,8) = (5-12-21-32, 6+10+24-28, 7-16+15+24, 8+14-18+20).
    assert_eq!(expected("product_pq"), quat([-60.0, 12.0, 30.0, 24.0]));
    assert_eq!(expected("product_qp"), quat([-60.0, 20.0, 14.0, 32.0]));
    assert_eq!(expected("product_ij_is_k"), quat([0.0, 0.0, 0.0, 1.0]));
    assert_eq!(
        expected("product_ji_is_minus_k"),
        quat([0.0, 0.0, 0.0, -1.0])
    );
    assert_eq!(
        expected("product_ii_is_minus_1"),
        quat([-1.0, 0.0, 0.0, 0.0])
    );
    let Expected::Quaternion { value, .. } = expected("inverse_non_unit") else {
        panic!()
    };
    assert_all_close(
        "(1,2,3,4)^-1 = (1,-2,-3,-4)/30",
        &value,
        &[1.0 / 30.0, -2.0 / 30.0, -3.0 / 30.0, -4.0 / 30.0],
        1e-16,
    );
    let Expected::Quaternion { value, .. } = expected("rotation_axis_two_pi") else {
        panic!()
    };
    assert_all_close(
        "RotationAxis(z, 2 pi) = -1",
        &value,
        &[-1.0, 0.0, 0.0, 0.0],
        1e-15,
    );
    let Expected::Quaternion { value, .. } = expected("rotation_axis_diagonal") else {
        panic!()
    };
    assert_all_close("RotationAxis((1,1,1), 2pi/3)", &value, &[0.5; 4], 1e-15);
    // R_q of 90 degrees about z is [0 -1 0; 1 0 0; 0 0 1]; the course library holds its transpose.
    let Expected::Matrix(m) = expected("rotation_quaternion_quarter_turn_z") else {
        panic!()
    };
    assert_all_close("row 0 of R_q^T", &m[0], &[0.0, 1.0, 0.0, 0.0], 1e-15);
    assert_all_close("row 1 of R_q^T", &m[1], &[-1.0, 0.0, 0.0, 0.0], 1e-15);
    let glm = cases(&convention("glm").unwrap(), 1).unwrap();
    let Some(Expected::Matrix(m)) = glm
        .iter()
        .find(|c| c.id == "rotation_quaternion_quarter_turn_z")
        .map(|c| c.expected.clone())
    else {
        panic!()
    };
    assert_all_close(
        "row 0 of R_q (GLM, column vectors)",
        &m[0],
        &[0.0, -1.0, 0.0, 0.0],
        1e-15,
    );
    // Slerp of 30 and -(150) degrees about x, halfway the short way: 90 degrees about x.
    let Expected::Quaternion { value, either_sign } = expected("slerp_opposite_sign_t05") else {
        panic!()
    };
    assert!(either_sign);
    let h = (PI / 4.0).cos();
    let d = max_diff(&value, &[h, h, 0.0, 0.0]).min(max_diff(&value, &[-h, -h, 0.0, 0.0]));
    assert!(d <= 1e-15, "slerp halfway: {value:?}, difference {d:e}");
}

/// Every case of every convention and a few seeds against glam's operators, which the core does
/// not use for these formulas.
#[wasm_bindgen_test(unsupported = test)]
fn every_expected_value_agrees_with_glam_for_every_convention_and_seed() {
    for id in ["vgp334", "glm", "system-numerics", "unity"] {
        let conv = convention(id).unwrap();
        for s in [0, 1, 2, 99, u32::MAX] {
            for case in cases(&conv, s).unwrap() {
                let what = format!("{id} seed {s} {}", case.id);
                let oracle: Vec<f64> = match &case.operation {
                    Operation::Product { p, q } => {
                        lecture_order(glam_quat(p) * glam_quat(q)).to_vec()
                    }
                    Operation::Conjugate { q } => lecture_order(glam_quat(q).conjugate()).to_vec(),
                    Operation::Inverse { q } => {
                        let g = glam_quat(q);
                        lecture_order(g.conjugate() / g.length_squared()).to_vec()
                    }
                    Operation::Norm { q } => vec![glam_quat(q).length()],
                    Operation::RotationAxis { axis, angle } => {
                        lecture_order(DQuat::from_axis_angle(DVec3::from_array(*axis), *angle))
                            .to_vec()
                    }
                    Operation::RotationQuaternion { q } => {
                        let m = DMat4::from_quat(glam_quat(q));
                        let m = if conv.row_vectors { m.transpose() } else { m };
                        to_rows(m).concat()
                    }
                    Operation::Rotate { q, v } => {
                        (glam_quat(q) * DVec3::from_array(*v)).to_array().to_vec()
                    }
                    Operation::Slerp { q0, q1, t } => {
                        lecture_order(glam_quat(q0).slerp(glam_quat(q1), *t)).to_vec()
                    }
                    Operation::FromEuler { args } => {
                        let e = conv.euler.as_ref().unwrap();
                        let scale = if e.degrees { PI / 180.0 } else { 1.0 };
                        let r = args.map(|a| a * scale);
                        let [a, b, c] = e.slots.map(|i| r[i]);
                        let order = match e.order {
                            "XYZEx" => EulerRot::XYZEx,
                            "YXZ" => EulerRot::YXZ,
                            other => panic!("no oracle for {other}"),
                        };
                        lecture_order(DQuat::from_euler(order, a, b, c)).to_vec()
                    }
                };
                let (got, either) = match &case.expected {
                    Expected::Quaternion { value, either_sign } => (value.to_vec(), *either_sign),
                    Expected::Vector(v) => (v.to_vec(), false),
                    Expected::Scalar(s) => (vec![*s], false),
                    Expected::Matrix(m) => (m.concat(), false),
                };
                let mut d = max_diff(&got, &oracle);
                if either {
                    let minus: Vec<f64> = oracle.iter().map(|v| -v).collect();
                    d = d.min(max_diff(&got, &minus));
                }
                assert!(
                    d <= 1e-12,
                    "{what}: core {got:?}, glam {oracle:?}, difference {d:e}"
                );
            }
        }
    }
}

/// The Euler cases check the order each convention documents; the ordering is what they catch.
#[wasm_bindgen_test(unsupported = test)]
fn the_euler_cases_tell_the_orders_apart() {
    let conv = convention("vgp334").unwrap();
    let list = cases(&conv, 1).unwrap();
    let case = list.iter().find(|c| c.id == "euler_fixed").unwrap();
    let Expected::Quaternion { value, .. } = &case.expected else {
        panic!()
    };
    let other = lecture_order(DQuat::from_euler(EulerRot::XYZ, 0.3, -0.5, 1.1));
    let minus: Vec<f64> = other.iter().map(|v| -v).collect();
    let d = max_diff(value, &other).min(max_diff(value, &minus));
    assert!(
        d > 0.1,
        "XYZEx and XYZ of (0.3, -0.5, 1.1) differ by {d}, so a wrong order fails"
    );
}

/// Strips C#/C-family string and character literals and comments, leaving the code.
fn code_only(text: &str) -> String {
    let mut out = String::new();
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' | '\'' => {
                while let Some(d) = chars.next() {
                    if d == '\\' {
                        chars.next();
                    } else if d == c {
                        break;
                    }
                }
                out.push_str("\"\"");
            }
            '/' if chars.peek() == Some(&'/') => {
                for d in chars.by_ref() {
                    if d == '\n' {
                        out.push('\n');
                        break;
                    }
                }
            }
            _ => out.push(c),
        }
    }
    out
}

/// Brackets balance and nest: (), [], {}.
fn assert_balanced(name: &str, code: &str) {
    let mut stack = Vec::new();
    for (line, text) in code.lines().enumerate() {
        for c in text.chars() {
            match c {
                '(' | '[' | '{' => stack.push((c, line + 1)),
                ')' | ']' | '}' => {
                    let open = match c {
                        ')' => '(',
                        ']' => '[',
                        _ => '{',
                    };
                    match stack.pop() {
                        Some((o, _)) if o == open => {}
                        other => panic!("{name}: line {}: '{c}' closes {other:?}", line + 1),
                    }
                }
                _ => {}
            }
        }
    }
    assert!(stack.is_empty(), "{name}: unclosed {stack:?}");
}

/// The .NET SDK cannot be installed here, so the C# files are checked as text: every case is a
/// [Test] method named after it, the brackets balance outside strings and comments, every
/// statement inside a test ends with a semicolon, and the adapter's usings come first.
#[wasm_bindgen_test(unsupported = test)]
fn the_csharp_files_name_every_case_as_a_test_and_parse_as_balanced_csharp() {
    for (framework, convention_id) in [
        ("nunit", "system-numerics"),
        ("unity", "unity"),
        ("nunit", "unity"),
        ("unity", "system-numerics"),
    ] {
        let file = export_tests("csharp", framework, convention_id, 5).unwrap();
        assert!(file.filename.ends_with(".cs"), "{}", file.filename);
        let list = cases(&convention(convention_id).unwrap(), 5).unwrap();
        for (n, case) in list.iter().enumerate() {
            let method = format!("public void Case{:02}_{}()", n + 1, case.id);
            assert!(
                file.text.contains(&method),
                "{}: no method {method}",
                file.filename
            );
        }
        assert_eq!(
            file.text.matches("[Test]").count(),
            list.len(),
            "{}",
            file.filename
        );
        let code = code_only(&file.text);
        assert_balanced(&file.filename, &code);
        // Directives: using NUnit.Framework and the three aliases, before any type.
        let first_type = code.find("public static class").unwrap();
        for using in [
            "using NUnit.Framework;",
            "using Quat = ",
            "using Vec3 = ",
            "using Mat4 = ",
        ] {
            let at = code
                .find(using)
                .unwrap_or_else(|| panic!("{}: no {using}", file.filename));
            assert!(at < first_type, "{}: {using} after a type", file.filename);
        }
        // Each QpCheck call is one statement ending in ';'.
        assert_eq!(
            code.matches("QpCheck.").count(),
            list.len(),
            "{}",
            file.filename
        );
        for call in code.split("QpCheck.").skip(1) {
            // The call's parentheses close, then a semicolon follows.
            let mut depth = 0;
            let mut closed_at = None;
            for (i, c) in call.char_indices() {
                match c {
                    '(' => depth += 1,
                    ')' => {
                        depth -= 1;
                        if depth == 0 {
                            closed_at = Some(i);
                            break;
                        }
                    }
                    _ => {}
                }
            }
            let rest = closed_at.map(|i| call[i + 1..].trim_start()).unwrap_or("");
            assert!(
                rest.starts_with(';'),
                "{}: a check without its semicolon: {}",
                file.filename,
                &call[..80.min(call.len())]
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_shader_files_return_the_number_of_the_first_failing_case() {
    for (language, convention_id) in [("hlsl", "vgp334"), ("glsl", "glm")] {
        let file = export_tests(language, "function", convention_id, 1).unwrap();
        let list: Vec<_> = cases(&convention(convention_id).unwrap(), 1)
            .unwrap()
            .into_iter()
            .filter(|c| !matches!(c.operation, Operation::FromEuler { .. }))
            .collect();
        assert_balanced(&file.filename, &code_only(&file.text));
        for (n, case) in list.iter().enumerate() {
            assert!(
                file.text
                    .contains(&format!("return {};  // {}", n + 1, case.id)),
                "{}: {}",
                file.filename,
                case.id
            );
        }
        assert!(file.text.contains("int qp_failed_cases()"));
        let matrix = if language == "hlsl" {
            "float4x4"
        } else {
            "mat4"
        };
        assert!(file.text.contains(matrix), "{}", file.filename);
    }
}

mod code_beside {
    use super::*;
    use quaternion_playground::export::code::{
        code_view, rust_function, CodeInputs, CODE_FUNCTIONS, CODE_TARGETS,
    };

    fn inputs() -> CodeInputs {
        let half = (PI / 4.0).sin();
        CodeInputs {
            axis: DVec3::new(0.0, 0.0, 2.0),
            angle: PI / 2.0,
            p: DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0), // k
            q: DQuat::from_xyzw(0.0, 0.0, half, half),
            t: 0.5,
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn every_function_has_code_a_live_call_and_the_rust_source_for_every_target() {
        for function in CODE_FUNCTIONS {
            for target in CODE_TARGETS {
                let view = code_view(function, target, &inputs()).unwrap();
                assert!(
                    view.code.lines().count() >= 2,
                    "{function}/{target}: no code"
                );
                assert!(
                    !view.call.is_empty() && !view.result.is_empty(),
                    "{function}/{target}"
                );
                assert!(
                    view.rust.contains("pub fn ") && view.rust.starts_with("///"),
                    "{function}/{target}: {}",
                    view.rust
                );
                assert!(view.rust_path.starts_with("crate/"), "{}", view.rust_path);
            }
        }
        let e = code_view("lerp", "vgp334", &inputs())
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(
            e.contains("unknown function \"lerp\" for codeBeside"),
            "{e}"
        );
        let e = code_view("slerp", "unreal", &inputs())
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(e.contains("unknown target \"unreal\""), "{e}");
    }

    /// By hand: RotationAxis((0, 0, 2), pi/2) = (cos 45, 0, 0, sin 45) = (0.7071, 0, 0, 0.7071);
    /// Unity writes it x first; R_q of it has rows (0 -1 0; 1 0 0; 0 0 1), the course library
    /// its transpose; p = k times q = 90 degrees about z: k (c + s k) = c k + s k^2 = (-s, 0, 0, c).
    #[wasm_bindgen_test(unsupported = test)]
    fn the_live_results_are_the_lecture_values_in_each_targets_order() {
        let v = |f: &str, t: &str| code_view(f, t, &inputs()).unwrap();
        assert_eq!(
            v("rotation-axis", "vgp334").result,
            "Quaternion(0.7071, 0.0000, 0.0000, 0.7071)"
        );
        assert_eq!(
            v("rotation-axis", "unity").result,
            "new Quaternion(0.0000, 0.0000, 0.7071, 0.7071)"
        );
        assert_eq!(
            v("rotation-axis", "unity").call,
            "Quaternion.AngleAxis(90.0000f, new Vector3(0.0000, 0.0000, 2.0000))"
        );
        assert_eq!(
            v("rotation-quaternion", "glm").result,
            "rows of R_q: [0.0000 -1.0000 0.0000; 1.0000 0.0000 0.0000; 0.0000 0.0000 1.0000]"
        );
        assert_eq!(v("rotation-quaternion", "vgp334").result, "rows of R_q transposed: [0.0000 1.0000 0.0000; -1.0000 0.0000 0.0000; 0.0000 0.0000 1.0000]");
        assert_eq!(
            v("hamilton-product", "glm").result,
            "glm::quat(-0.7071, 0.0000, 0.0000, 0.7071)"
        );
        // Slerp(k, 90 degrees about z, 1/2): k . q = sin 45 > 0, halfway on the arc.
        let s = glam::DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0).slerp(inputs().q, 0.5);
        assert_eq!(
            v("slerp", "hlsl").result,
            format!(
                "float4({:.4}, {:.4}, {:.4}, {:.4})",
                s.x + 0.0,
                s.y + 0.0,
                s.z,
                s.w
            )
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_rust_source_is_the_whole_function_with_its_doc_comment() {
        let src = "/// One.\n/// Two.\npub fn f(x: f64) -> f64 {\n    x\n}\n\npub fn g() {}\n";
        assert_eq!(
            rust_function(src, "f").as_deref(),
            Some("/// One.\n/// Two.\npub fn f(x: f64) -> f64 {\n    x\n}")
        );
        assert_eq!(rust_function(src, "h"), None);
    }
}
