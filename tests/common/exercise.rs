//! Helpers of the exercise suites: the given numbers by name, and glam as the oracle of every
//! problem type's model answer.

use glam::{DMat3, DQuat, DVec3, EulerRot};
use quaternion_playground::euler::EulerOrder;
use quaternion_playground::exercise::{Answer, Exercise, Given, ProblemType};

fn q_of(c: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(c[1], c[2], c[3], c[0])
}

pub fn given_q(ex: &Exercise, name: &str) -> DQuat {
    match ex.given(name) {
        Some(Given::Quaternion(c)) => q_of(*c),
        other => panic!("{}: given {name} is {other:?}", ex.problem.id()),
    }
}

pub fn given_v(ex: &Exercise, name: &str) -> DVec3 {
    match ex.given(name) {
        Some(Given::Vector(c)) => DVec3::from_array(*c),
        other => panic!("{}: given {name} is {other:?}", ex.problem.id()),
    }
}

pub fn given_x(ex: &Exercise, name: &str) -> f64 {
    match ex.given(name) {
        Some(Given::Number(x)) => *x,
        other => panic!("{}: given {name} is {other:?}", ex.problem.id()),
    }
}

pub fn given_text(ex: &Exercise, name: &str) -> String {
    match ex.given(name) {
        Some(Given::Text(t)) => t.clone(),
        other => panic!("{}: given {name} is {other:?}", ex.problem.id()),
    }
}

pub fn given_numbers(ex: &Exercise, name: &str) -> Vec<f64> {
    match ex.given(name) {
        Some(Given::Numbers(n)) => n.clone(),
        other => panic!("{}: given {name} is {other:?}", ex.problem.id()),
    }
}

fn glam_order(name: &str) -> EulerRot {
    EulerOrder::parse(name).expect("a known order").to_glam()
}

/// The answer glam computes from the given numbers alone (for gimbal: the lecture's rule on the
/// middle angle). between-vectors has many answers: glam's `from_rotation_arc`.
pub fn oracle(ex: &Exercise) -> Answer {
    match ex.problem {
        ProblemType::Product => {
            let (p, q) = (given_q(ex, "p"), given_q(ex, "q"));
            Answer::Quaternion(match given_text(ex, "form").as_str() {
                "pq" => p * q,
                "qp" => q * p,
                "pq*" => p * q.conjugate(),
                "p^-1" => p.conjugate() / p.length_squared(),
                f => panic!("form {f}"),
            })
        }
        ProblemType::AxisAngle => Answer::Quaternion(DQuat::from_axis_angle(
            given_v(ex, "axis").normalize(),
            given_x(ex, "angle"),
        )),
        ProblemType::Rotate => Answer::Vector(given_q(ex, "q") * given_v(ex, "v")),
        ProblemType::BetweenVectors => {
            Answer::Quaternion(DQuat::from_rotation_arc(given_v(ex, "u"), given_v(ex, "v")))
        }
        ProblemType::Matrix => {
            let m = DMat3::from_quat(given_q(ex, "q"));
            let m = if given_text(ex, "layout") == "row" {
                m.transpose()
            } else {
                m
            };
            let mut out = [0.0; 9];
            for r in 0..3 {
                for c in 0..3 {
                    out[3 * r + c] = m.row(r)[c];
                }
            }
            Answer::Matrix(out)
        }
        ProblemType::Slerp => {
            Answer::Quaternion(given_q(ex, "q0").slerp(given_q(ex, "q1"), given_x(ex, "t")))
        }
        ProblemType::Euler => {
            let a = given_numbers(ex, "angles");
            Answer::Quaternion(DQuat::from_euler(
                glam_order(&given_text(ex, "order")),
                a[0],
                a[1],
                a[2],
            ))
        }
        ProblemType::Gimbal => {
            let a = given_numbers(ex, "angles");
            let order = EulerOrder::parse(&given_text(ex, "order")).expect("order");
            let b = a[1].to_degrees().round();
            Answer::YesNo(if order.is_proper() {
                b == 0.0 || b == 180.0
            } else {
                b.abs() == 90.0
            })
        }
    }
}
