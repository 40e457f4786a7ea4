//! The shared table of worked examples (tests/vectors/worked-examples.json), run through the
//! Rust core. tests/js/api.test.mjs runs the same table through the JS API.

mod common;

use common::max_diff;
use glam::DVec3;
use quaternion_playground::complex::Complex;
use quaternion_playground::euler::{self, EulerOrder};
use quaternion_playground::interpolation::{self, Path};
use quaternion_playground::matrix;
use quaternion_playground::quaternion::{self as q, components, quaternion, DEFAULT_EPS};
use quaternion_playground::rotation;
use quaternion_playground::MathError;
use serde_json::Value;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const TABLE: &str = include_str!("vectors/worked-examples.json");

/// What an operation produced: numbers, or a yes/no answer.
enum Answer {
    Numbers(Vec<f64>),
    Yes(bool),
}

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(numbers).collect(),
        Value::Number(n) => vec![n.as_f64().expect("a number")],
        other => panic!("expected numbers, got {other}"),
    }
}

fn quat(v: &Value) -> glam::DQuat {
    let c = numbers(v);
    assert_eq!(c.len(), 4, "a quaternion has four components: {v}");
    quaternion(c[0], c[1], c[2], c[3])
}

fn complex(v: &Value) -> Complex {
    let c = numbers(v);
    Complex::new(c[0], c[1])
}

fn vec3(v: &Value) -> DVec3 {
    let c = numbers(v);
    DVec3::new(c[0], c[1], c[2])
}

fn num(v: &Value) -> f64 {
    v.as_f64()
        .unwrap_or_else(|| panic!("expected a number, got {v}"))
}

fn order(v: &Value) -> Result<EulerOrder, MathError> {
    EulerOrder::parse(v.as_str().expect("an order name"))
}

fn path(v: &Value) -> Path {
    if v.as_bool().expect("shortest is true or false") {
        Path::Shortest
    } else {
        Path::Longest
    }
}

fn run(op: &str, a: &[Value]) -> Result<Answer, MathError> {
    use Answer::*;
    let qv = |q: glam::DQuat| Numbers(components(q).to_vec());
    let cv = |c: Complex| Numbers(vec![c.re, c.im]);
    let mv = |m: glam::DMat4| Numbers(matrix::to_row_major(m).to_vec());
    Ok(match op {
        "complex_add" => cv(complex(&a[0]).add(complex(&a[1]))),
        "complex_sub" => cv(complex(&a[0]).sub(complex(&a[1]))),
        "complex_mul" => cv(complex(&a[0]).mul(complex(&a[1]))),
        "complex_div" => cv(complex(&a[0]).div(complex(&a[1]))?),
        "complex_conj" => cv(complex(&a[0]).conjugate()),
        "complex_abs" => Numbers(vec![complex(&a[0]).abs()]),
        "complex_arg" => Numbers(vec![complex(&a[0]).arg()]),
        "complex_from_polar" => cv(Complex::from_polar(num(&a[0]), num(&a[1]))),
        "quat_add" => qv(q::add(quat(&a[0]), quat(&a[1]))),
        "quat_sub" => qv(q::sub(quat(&a[0]), quat(&a[1]))),
        "quat_mul" => qv(q::hamilton_product(quat(&a[0]), quat(&a[1]))),
        "quat_scale" => qv(q::scale(quat(&a[0]), num(&a[1]))),
        "quat_conj" => qv(q::conjugate(quat(&a[0]))),
        "quat_norm" => Numbers(vec![q::norm(quat(&a[0]))]),
        "quat_norm_squared" => Numbers(vec![q::norm_squared(quat(&a[0]))]),
        "quat_inverse" => qv(q::inverse(quat(&a[0]))?),
        "quat_normalize" => qv(q::normalize(quat(&a[0]))?),
        "quat_dot" => Numbers(vec![q::dot(quat(&a[0]), quat(&a[1]))]),
        "quat_rotate" => Numbers(
            q::rotate_vector(quat(&a[0]), vec3(&a[1]))?
                .to_array()
                .to_vec(),
        ),
        "quat_left_matrix" => mv(q::product_matrix(quat(&a[0]))),
        "quat_exp" => qv(q::exp(quat(&a[0]))),
        "quat_log" => qv(q::log(quat(&a[0]))?),
        "quat_pow" => qv(q::pow(quat(&a[0]), num(&a[1]))?),
        "quat_to_axis_angle" => {
            let (axis, angle) = rotation::to_axis_angle(quat(&a[0]))?;
            Numbers(vec![axis.x, axis.y, axis.z, angle])
        }
        "quat_to_euler" => Numbers(euler::to_euler(quat(&a[0]), order(&a[1])?)?.angles.to_vec()),
        "quat_is_gimbal_lock" => Yes(euler::is_gimbal_lock(quat(&a[0]), order(&a[1])?)?),
        "rotation_axis" => qv(rotation::rotation_axis(vec3(&a[0]), num(&a[1]))?),
        "from_euler" => qv(euler::from_euler(
            order(&a[0])?,
            num(&a[1]),
            num(&a[2]),
            num(&a[3]),
        )?),
        "from_matrix" => qv(rotation::matrix_to_quaternion(matrix::from_row_major(
            &numbers(&a[0]),
        )?)?),
        "matrix_rotation_axis" => mv(rotation::rotation_axis_matrix(vec3(&a[0]), num(&a[1]))?),
        "matrix_rotation_quaternion" => mv(rotation::rotation_quaternion(quat(&a[0]))?),
        "matrix_transform_point" => {
            let m = matrix::from_row_major(&numbers(&a[0]))?;
            let p = vec3(&a[1]);
            Numbers(matrix::transform_point(m, p.x, p.y, p.z).to_vec())
        }
        "lerp" => qv(interpolation::lerp(quat(&a[0]), quat(&a[1]), num(&a[2]))?),
        "nlerp" => qv(interpolation::nlerp(quat(&a[0]), quat(&a[1]), num(&a[2]))?),
        "slerp" => qv(interpolation::slerp(
            quat(&a[0]),
            quat(&a[1]),
            num(&a[2]),
            path(&a[3]),
        )?),
        "slerp_power" => qv(interpolation::slerp_power(
            quat(&a[0]),
            quat(&a[1]),
            num(&a[2]),
            path(&a[3]),
        )?),
        "equals" => Yes(q::equals(quat(&a[0]), quat(&a[1]), DEFAULT_EPS)),
        "same_rotation" => Yes(q::same_rotation(quat(&a[0]), quat(&a[1]), DEFAULT_EPS)?),
        other => panic!("the table names the operation {other:?}, which this runner does not know"),
    })
}

#[wasm_bindgen_test(unsupported = test)]
fn every_worked_example_in_the_shared_table_holds() {
    let table: Value = serde_json::from_str(TABLE).expect("the table is valid JSON");
    let cases = table["cases"].as_array().expect("a list of cases");
    assert!(cases.len() >= 80, "the table has {} cases", cases.len());
    let mut failures = Vec::new();
    for case in cases {
        let name = case["name"].as_str().expect("a name");
        let op = case["op"].as_str().expect("an op");
        let args = case["args"].as_array().expect("args");
        let outcome = run(op, args);
        match (&case.get("error"), outcome) {
            (Some(words), Err(e)) => {
                let words = words.as_str().expect("error text");
                if !e.to_string().contains(words) {
                    failures.push(format!("{name}: error {e:?} does not say {words:?}"));
                }
            }
            (Some(words), Ok(_)) => failures.push(format!(
                "{name}: expected an error saying {words}, got a value"
            )),
            (None, Err(e)) => failures.push(format!("{name}: unexpected error {e}")),
            (None, Ok(Answer::Yes(b))) => {
                if case["expected"].as_bool() != Some(b) {
                    failures.push(format!("{name}: got {b}, expected {}", case["expected"]));
                }
            }
            (None, Ok(Answer::Numbers(actual))) => {
                let expected = numbers(&case["expected"]);
                let tol = num(&case["tol"]);
                if actual.len() != expected.len() || max_diff(&actual, &expected) > tol {
                    let diff = if actual.len() == expected.len() {
                        max_diff(&actual, &expected)
                    } else {
                        f64::NAN
                    };
                    failures.push(format!("{name}: actual {actual:?}, expected {expected:?}, difference {diff:e} > {tol:e}"));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} worked examples failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
