//! Interpolation: raw lerp, nlerp, slerp by the sin formula and slerp as q_i (q_i^-1 q_f)^t,
//! the shortest and the long path, the numerical edge cases, and drift under repeated rotation.

mod common;

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, FRAC_PI_4, PI};

use common::*;
use glam::{DQuat, DVec3, Quat, Vec3};
use quaternion_playground::interpolation::*;
use quaternion_playground::quaternion::*;
use quaternion_playground::rotation::{rotation_axis, to_axis_angle};
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const PATHS: [Path; 3] = [Path::Shortest, Path::Longest, Path::AsGiven];

fn about_z(angle: f64) -> DQuat {
    rotation_axis(DVec3::Z, angle).expect("axis")
}

/// The rotation angle between two unit quaternions, in [0, pi]: 2 acos|p . q|, computed stably.
fn rotation_between(p: DQuat, q: DQuat) -> f64 {
    to_axis_angle(hamilton_product(inverse(p).expect("unit"), q))
        .expect("unit")
        .1
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_midpoint_of_quarter_turn_is_eighth_turn() {
    let expected = quaternion((PI / 8.0).cos(), 0.0, 0.0, (PI / 8.0).sin());
    for f in [slerp, slerp_power] {
        assert_quat(
            "slerp(1, 90 about z, 1/2)",
            f(IDENTITY, about_z(FRAC_PI_2), 0.5, Path::Shortest).expect("ok"),
            expected,
            1e-15,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_hits_both_endpoints() {
    let mut rng = Rng::new(50);
    for _ in 0..SWEEP {
        let (p, q) = (rng.unit_quaternion(), rng.unit_quaternion());
        for path in PATHS {
            for f in [slerp, slerp_power] {
                assert_quat("slerp at t = 0", f(p, q, 0.0, path).expect("ok"), p, 1e-14);
                let end = path.choose_end(p, q);
                assert_quat(
                    "slerp at t = 1",
                    f(p, q, 1.0, path).expect("ok"),
                    end,
                    1e-13,
                );
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn both_slerp_forms_agree() {
    let mut rng = Rng::new(51);
    let mut worst = 0.0_f64;
    for _ in 0..SWEEP {
        let (p, q, t) = (
            rng.unit_quaternion(),
            rng.unit_quaternion(),
            rng.range(-0.5, 1.5),
        );
        for path in PATHS {
            let a = slerp(p, q, t, path).expect("ok");
            let b = slerp_power(p, q, t, path).expect("ok");
            worst = worst.max(max_diff(&components(a), &components(b)));
        }
    }
    assert!(
        worst < 1e-13,
        "sin form vs power form: largest difference {worst:e}"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_matches_glam_slerp() {
    let mut rng = Rng::new(52);
    for _ in 0..SWEEP {
        let (p, q, t) = (
            rng.unit_quaternion(),
            rng.unit_quaternion(),
            rng.range(0.0, 1.0),
        );
        assert_quat(
            "shortest vs glam slerp",
            slerp(p, q, t, Path::Shortest).expect("ok"),
            p.slerp(q, t),
            1e-13,
        );
        assert_quat(
            "as given vs glam slerp_long",
            slerp(p, q, t, Path::AsGiven).expect("ok"),
            p.slerp_long(q, t),
            1e-13,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_has_constant_angular_speed() {
    let mut rng = Rng::new(53);
    for _ in 0..100 {
        let (p, q) = (rng.unit_quaternion(), rng.unit_quaternion());
        for path in [Path::Shortest, Path::Longest] {
            let total = 2.0 * dot(p, path.choose_end(p, q)).clamp(-1.0, 1.0).acos();
            let steps = 16;
            let points: Vec<DQuat> = (0..=steps)
                .map(|i| slerp(p, q, i as f64 / steps as f64, path).expect("ok"))
                .collect();
            for pair in points.windows(2) {
                // Each step turns by the same angle, total / steps (rotation angles up to 2 pi).
                let step = 2.0 * dot(pair[0], pair[1]).clamp(-1.0, 1.0).acos();
                assert_close("angle per step", step, total / steps as f64, 1e-6);
                assert_close("|slerp|", norm(pair[1]), 1.0, 1e-14);
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn nlerp_speed_is_not_constant_but_its_path_is_slerps() {
    let (p, q) = (IDENTITY, about_z(2.5));
    let steps = 10;
    let angle_at = |f: fn(DQuat, DQuat, f64) -> Result<DQuat, MathError>, i: usize| {
        rotation_between(p, f(p, q, i as f64 / steps as f64).expect("ok"))
    };
    let first = angle_at(nlerp, 1) - angle_at(nlerp, 0);
    let middle = angle_at(nlerp, 6) - angle_at(nlerp, 5);
    assert!(
        middle > first * 1.1,
        "nlerp is faster in the middle: first step {first}, middle step {middle}"
    );
    // Same great circle: every nlerp point is a slerp point at some other t.
    for i in 0..=steps {
        let n = nlerp(p, q, i as f64 / steps as f64).expect("ok");
        let (axis, _) = to_axis_angle(n).expect("unit");
        if i > 0 {
            assert_vec3("nlerp stays on the z rotation", axis, DVec3::Z, 1e-12);
        }
        assert_close("|nlerp|", norm(n), 1.0, 1e-15);
    }
    assert_quat(
        "nlerp vs glam lerp (glam's lerp is nlerp)",
        nlerp(p, q, 0.3).expect("ok"),
        p.lerp(q, 0.3),
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn lerp_is_raw_and_passes_through_zero_from_q_to_minus_q() {
    let q = about_z(1.0);
    assert_quat(
        "lerp(q, -q, 1/2)",
        lerp(q, neg(q), 0.5).expect("finite"),
        quaternion(0.0, 0.0, 0.0, 0.0),
        0.0,
    );
    let mid = lerp(IDENTITY, K, 0.5).expect("finite");
    assert_quat("lerp(1, k, 1/2)", mid, quaternion(0.5, 0.0, 0.0, 0.5), 0.0);
    assert_close(
        "its norm is 1/sqrt 2, not 1",
        norm(mid),
        FRAC_1_SQRT_2,
        1e-16,
    );
    assert_quat(
        "lerp extrapolates",
        lerp(IDENTITY, K, 2.0).expect("finite"),
        quaternion(-1.0, 0.0, 0.0, 2.0),
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn shortest_path_flips_only_for_negative_dot() {
    let q0 = IDENTITY;
    let q1 = about_z(FRAC_PI_2);
    assert_quat("dot > 0: kept", Path::Shortest.choose_end(q0, q1), q1, 0.0);
    assert_quat(
        "dot < 0: flipped",
        Path::Shortest.choose_end(q0, neg(q1)),
        q1,
        0.0,
    );
    assert_quat("dot = 0: kept", Path::Shortest.choose_end(q0, K), K, 0.0);
    assert_quat(
        "long path, dot > 0: flipped",
        Path::Longest.choose_end(q0, q1),
        neg(q1),
        0.0,
    );
    assert_quat(
        "as given: kept",
        Path::AsGiven.choose_end(q0, neg(q1)),
        neg(q1),
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn long_path_turns_the_other_way_round() {
    // From 0 to 90 degrees about z the long way is -270 degrees; half of it, -135 degrees.
    let expected = about_z(-3.0 * PI / 4.0);
    for f in [slerp, slerp_power] {
        let mid = f(IDENTITY, about_z(FRAC_PI_2), 0.5, Path::Longest).expect("ok");
        assert_same_rotation("long-path midpoint", mid, expected, 1e-15);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_of_q_to_itself_is_q() {
    let q = normalize(quaternion(1.0, 2.0, 3.0, 4.0)).expect("nonzero");
    for t in [0.0, 0.3, 1.0, 2.0, -1.0] {
        for f in [slerp, slerp_power] {
            let r = f(q, q, t, Path::Shortest).expect("ok");
            assert_quat("slerp(q, q, t)", r, q, 1e-15);
            assert!(
                components(r).iter().all(|c| c.is_finite()),
                "no NaN from sin(0)/sin(0)"
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_of_q_to_minus_q_is_q() {
    let q = normalize(quaternion(1.0, 2.0, 3.0, 4.0)).expect("nonzero");
    for f in [slerp, slerp_power] {
        assert_quat(
            "slerp(q, -q, 0.7), shortest",
            f(q, neg(q), 0.7, Path::Shortest).expect("ok"),
            q,
            1e-15,
        );
    }
    // The long way from q to -q is a full turn: every great circle qualifies; both forms pick
    // the one through q i, and stay unit length.
    for t in [0.25, 0.5, 0.9] {
        let a = slerp(q, q, t, Path::Longest).expect("ok");
        let b = slerp_power(q, q, t, Path::Longest).expect("ok");
        assert_quat("full-turn long path, both forms", a, b, 1e-14);
        assert_close("|long path|", norm(a), 1.0, 1e-15);
        assert_close(
            "rotation reached at t",
            rotation_between(q, a),
            if t <= 0.5 {
                2.0 * PI * t
            } else {
                2.0 * PI * (1.0 - t)
            },
            1e-12,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_between_quaternions_1e8_rad_apart_is_precise() {
    let q0 = normalize(quaternion(0.3, -0.5, 0.7, 0.2)).expect("nonzero");
    let step = rotation_axis(DVec3::new(1.0, 2.0, -1.0), 1e-8).expect("axis");
    let q1 = hamilton_product(q0, step);
    assert_eq!(
        dot(q0, q1).clamp(-1.0, 1.0).acos(),
        0.0,
        "arccos(dot) rounds to 0 here: the case the atan2 form is for"
    );
    for t in [0.0, 0.25, 0.5, 1.0, 3.0] {
        let expected = hamilton_product(
            q0,
            rotation_axis(DVec3::new(1.0, 2.0, -1.0), 1e-8 * t).expect("axis"),
        );
        for f in [slerp, slerp_power] {
            let r = f(q0, q1, t, Path::Shortest).expect("ok");
            assert_quat("slerp 1e-8 rad apart", r, expected, 1e-16 * 8.0);
            assert_close("|r|", norm(r), 1.0, 1e-15);
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_across_180_degrees() {
    // Rotations 180 degrees apart are 90 degrees apart on the quaternion sphere (dot = 0).
    let end = rotation_axis(DVec3::X, PI).expect("axis");
    for f in [slerp, slerp_power] {
        let mid = f(IDENTITY, end, 0.5, Path::Shortest).expect("ok");
        assert_quat(
            "halfway through a half turn about x",
            mid,
            quaternion(FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0, 0.0),
            1e-15,
        );
    }
    // Just past 180 degrees the short way flips direction.
    let past = rotation_axis(DVec3::X, PI + 0.2).expect("axis");
    let mid = slerp(IDENTITY, past, 0.5, Path::Shortest).expect("ok");
    assert_same_rotation(
        "short way to 180 + 0.2 is -(180 - 0.2)",
        mid,
        rotation_axis(DVec3::X, -(PI - 0.2) / 2.0).expect("axis"),
        1e-14,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_extrapolates_outside_0_1() {
    let q1 = about_z(FRAC_PI_4);
    for (t, angle) in [(2.0, FRAC_PI_2), (-1.0, -FRAC_PI_4), (4.0, PI)] {
        for f in [slerp, slerp_power] {
            assert_same_rotation(
                &format!("t = {t}"),
                f(IDENTITY, q1, t, Path::Shortest).expect("ok"),
                about_z(angle),
                1e-15,
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_normalizes_its_inputs() {
    let (p, q) = (scale(IDENTITY, 3.0), scale(about_z(FRAC_PI_2), 0.25));
    let expected = about_z(FRAC_PI_4);
    assert_quat(
        "slerp of scaled inputs",
        slerp(p, q, 0.5, Path::Shortest).expect("ok"),
        expected,
        1e-15,
    );
    assert_quat(
        "slerp_power of scaled inputs",
        slerp_power(p, q, 0.5, Path::Shortest).expect("ok"),
        expected,
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn interpolation_refuses_bad_input() {
    let zero = quaternion(0.0, 0.0, 0.0, 0.0);
    for f in [slerp, slerp_power] {
        assert!(matches!(
            f(zero, IDENTITY, 0.5, Path::Shortest),
            Err(MathError::ZeroQuaternion { .. })
        ));
        assert!(matches!(
            f(IDENTITY, zero, 0.5, Path::Shortest),
            Err(MathError::ZeroQuaternion { .. })
        ));
        assert!(matches!(
            f(IDENTITY, K, f64::NAN, Path::Shortest),
            Err(MathError::NotFinite { .. })
        ));
        assert!(matches!(
            f(IDENTITY, K, f64::INFINITY, Path::Shortest),
            Err(MathError::NotFinite { .. })
        ));
        assert!(matches!(
            f(quaternion(f64::NAN, 0.0, 0.0, 0.0), K, 0.5, Path::Shortest),
            Err(MathError::NotFinite { .. })
        ));
    }
    assert!(matches!(
        lerp(IDENTITY, K, f64::NAN),
        Err(MathError::NotFinite { .. })
    ));
    assert!(matches!(
        nlerp(IDENTITY, scale(IDENTITY, 3.0), -0.5),
        Err(MathError::ZeroQuaternion { .. })
    ));
    let message = slerp(IDENTITY, K, f64::NAN, Path::Shortest)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains('t') && message.contains("finite"),
        "message: {message}"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn composing_1e5_small_rotations_drifts_little_in_f64() {
    let steps = 100_000;
    let step = rotation_axis(
        DVec3::new(0.3, -1.0, 0.5),
        std::f64::consts::TAU / steps as f64,
    )
    .expect("axis");
    let mut q = IDENTITY;
    for _ in 0..steps {
        q = hamilton_product(q, step);
    }
    // 1e5 steps of 2 pi / 1e5 is one full turn: the quaternion -1 (a rotation by 2 pi).
    assert_close("|q| after 1e5 f64 products", norm(q), 1.0, 1e-11);
    assert_quat("a full turn is -1", q, from_scalar(-1.0), 1e-9);
}

#[wasm_bindgen_test(unsupported = test)]
fn renormalizing_removes_f32_drift() {
    // The same experiment in f32 with glam's Quat: the norm wanders unless renormalized.
    let steps = 100_000;
    let axis = Vec3::new(0.3, -1.0, 0.5).normalize();
    let step = Quat::from_axis_angle(axis, std::f32::consts::TAU / steps as f32);
    let (mut raw, mut renormalized) = (Quat::IDENTITY, Quat::IDENTITY);
    for _ in 0..steps {
        raw *= step;
        renormalized = (renormalized * step).normalize();
    }
    let raw_drift = (raw.length() - 1.0).abs();
    let fixed_drift = (renormalized.length() - 1.0).abs();
    assert!(
        raw_drift > 1e-6,
        "f32 drift after 1e5 products: {raw_drift:e} (about 1e-5 to 3e-4, depending on the target)"
    );
    assert!(
        fixed_drift <= 3e-7,
        "renormalized drift: {fixed_drift:e} (a few f32 ulps at most)"
    );
    assert!(
        fixed_drift * 10.0 < raw_drift,
        "renormalizing helps: {fixed_drift:e} vs {raw_drift:e}"
    );
}
