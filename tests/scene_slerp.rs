//! The interpolation scene (`slerp`): lerp, nlerp and slerp between two orientations, checked against the
//! lecture's formulas worked by hand (derivations in the comments) and against glam as an
//! oracle; in Chromium also the pixels the scene class draws.

mod common;

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

use common::*;
use glam::{DQuat, DVec3};
use quaternion_playground::picture::Shape;
use quaternion_playground::quaternion::{components, neg, norm, quaternion};
use quaternion_playground::scenes::slerp::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// From the identity to `angle` about `axis`, tracing the tip of body `traced`.
fn scene(axis: DVec3, angle: f64, traced: usize) -> SlerpScene {
    let mut s = SlerpScene::default();
    s.set_start(DVec3::X, 0.0).expect("identity");
    s.set_end(axis, angle).expect("end");
    assert!(s.set_traced(traced));
    s
}

/// The angle between two unit vectors, precise for small and large angles.
fn angle_between(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b))
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_halfway_from_identity_to_90_degrees_about_x_is_45_degrees_about_x() {
    // q0 = 1, q1 = (cos 45, sin 45, 0, 0); p0 . p1 = cos 45, so Omega = 45 degrees and
    // the weights at t = 1/2 are both sin(22.5)/sin(45). Their sum is
    // (sin 22.5/sin 45)(1 + cos 45, sin 45, 0, 0) = (cos 22.5, sin 22.5, 0, 0) by the half-angle
    // identities: the rotation by 45 degrees about x.
    let mut s = scene(DVec3::X, FRAC_PI_2, 1);
    s.set_t(0.5).expect("t");
    let (c, h) = (PI / 8.0).sin_cos();
    let expected = quaternion(h, c, 0.0, 0.0);
    assert_close("Omega is 45 degrees", s.omega(), FRAC_PI_4, 1e-15);
    let (w0, w1) = s.weights(0.5);
    let w = (PI / 8.0).sin() / FRAC_PI_4.sin();
    assert_all_close("both weights sin(22.5)/sin(45)", &[w0, w1], &[w, w], 1e-15);
    assert_quat(
        "sin formula",
        s.at(Method::Slerp, 0.5).expect("slerp"),
        expected,
        1e-15,
    );
    assert_quat(
        "power form q_i (q_i^-1 q_f)^t",
        s.at(Method::SlerpPower, 0.5).expect("power"),
        expected,
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn raw_lerp_halfway_is_shorter_than_one_by_cos_half_omega() {
    // lerp(1/2) = (q0 + q1)/2 = ((1 + cos 45)/2, sin 45/2, 0, 0); its squared norm is
    // (2 + 2 cos 45)/4 = cos^2(22.5), so |lerp(1/2)| = cos(22.5) = 0.92388 < 1.
    let s = scene(DVec3::X, FRAC_PI_2, 1);
    assert_close(
        "|lerp(1/2)| = cos(Omega/2)",
        s.lerp_norm(0.5).expect("lerp"),
        (PI / 8.0).cos(),
        1e-15,
    );
    assert_close("|lerp(0)| = 1", s.lerp_norm(0.0).expect("lerp"), 1.0, 1e-15);
    assert_close("|lerp(1)| = 1", s.lerp_norm(1.0).expect("lerp"), 1.0, 1e-15);
    for i in 1..20 {
        let t = i as f64 / 20.0;
        assert!(s.lerp_norm(t).expect("lerp") < 1.0, "|lerp({t})| < 1");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn lerp_and_nlerp_trace_the_same_points_because_a_non_unit_q_rotates_as_q_over_its_norm() {
    let mut rng = Rng::new(5);
    for _ in 0..50 {
        let mut s = SlerpScene::default();
        s.set_start(rng.direction(), rng.range(-PI, PI))
            .expect("start");
        s.set_end(rng.direction(), rng.range(-PI, PI)).expect("end");
        if s.dot() < 0.0 {
            continue; // then nlerp flips q1 and lerp does not: different paths
        }
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            let a = s.traced_point(Method::Lerp, t).expect("lerp point");
            let b = s.traced_point(Method::Nlerp, t).expect("nlerp point");
            assert_vec3("lerp and nlerp at the same t", a, b, 1e-12);
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn only_slerp_puts_the_marks_at_equal_angles() {
    // The tip of body y turns about x, perpendicular to it, so its angle from the start is the
    // rotation angle. Slerp: 2 Omega t = (pi/2) t, so every step of 0.1 is pi/20.
    // nlerp: the direction of (1 - t) p0 + t p1 is at 4D angle atan2(t sin Omega,
    // 1 - t + t cos Omega) from p0 (p0, p1 span a plane with p1 at angle Omega), and the rotation
    // angle is twice that.
    let s = scene(DVec3::X, FRAC_PI_2, 1);
    let start = s.traced_point(Method::Slerp, 0.0).expect("start");
    assert_vec3("body y starts at y", start, DVec3::Y, 1e-15);
    let omega = FRAC_PI_4;
    for k in 0..=MARKS {
        let t = k as f64 / MARKS as f64;
        let slerp = angle_between(start, s.traced_point(Method::Slerp, t).expect("slerp"));
        assert_close("slerp mark angle", slerp, FRAC_PI_2 * t, 1e-14);
        let nlerp = angle_between(start, s.traced_point(Method::Nlerp, t).expect("nlerp"));
        let by_hand = 2.0 * (t * omega.sin()).atan2(1.0 - t + t * omega.cos());
        assert_close("nlerp mark angle", nlerp, by_hand, 1e-14);
    }
    let step = |m: Method, k: usize| {
        let a = s.traced_point(m, k as f64 / 10.0).expect("a");
        let b = s.traced_point(m, (k + 1) as f64 / 10.0).expect("b");
        angle_between(a, b)
    };
    assert!(
        step(Method::Nlerp, 5) > 1.05 * step(Method::Nlerp, 0),
        "nlerp's marks are farther apart in the middle"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_turns_at_the_constant_speed_two_omega_and_nlerp_does_not() {
    // Rotation angle of nlerp: phi(t) = 2 atan2(t sin Omega, 1 - t + t cos Omega), so
    // phi'(t) = 2 sin Omega / ((1 - t + t cos Omega)^2 + t^2 sin^2 Omega): 2 sin Omega at t = 0
    // and 2 sin Omega / ((1 + cos Omega)/2) = 4 tan(Omega/2) at t = 1/2. For Omega = 45 degrees:
    // sqrt(2) = 1.41421 at the ends, 4 (sqrt 2 - 1) = 1.65685 in the middle; slerp pi/2.
    let s = scene(DVec3::X, FRAC_PI_2, 1);
    for i in 0..=20 {
        let t = i as f64 / 20.0;
        let v = s.angular_speed(Method::Slerp, t).expect("speed");
        assert_close("slerp speed 2 Omega", v, FRAC_PI_2, 1e-7);
        let p = s.angular_speed(Method::SlerpPower, t).expect("speed");
        assert_close("power form speed 2 Omega", p, FRAC_PI_2, 1e-7);
    }
    let nlerp = |t: f64| s.angular_speed(Method::Nlerp, t).expect("speed");
    assert_close("nlerp speed at t = 0", nlerp(0.0), 2f64.sqrt(), 1e-3);
    assert_close(
        "nlerp speed at t = 1/2",
        nlerp(0.5),
        4.0 * (2f64.sqrt() - 1.0),
        1e-7,
    );
    assert_close(
        "lerp speed = nlerp speed (same rotations)",
        s.angular_speed(Method::Lerp, 0.5).expect("speed"),
        nlerp(0.5),
        1e-9,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn a_negative_dot_product_makes_the_shortest_path_use_minus_q1() {
    // q1 = 270 degrees about z = (cos 135, 0, 0, sin 135); q0 . q1 = cos 135 = -0.70711 < 0.
    // Shortest: p1 = -q1 = (cos 45, 0, 0, -sin 45), the rotation by -90 degrees; Omega = 45,
    // and halfway is -45 degrees about z: (cos 22.5, 0, 0, -sin 22.5).
    // Long way: p1 = q1, Omega = 135 degrees, halfway is 135 degrees about z.
    let mut s = scene(DVec3::Z, 1.5 * PI, 0);
    assert_close("q0 . q1 = cos 135", s.dot(), -FRAC_PI_4.cos(), 1e-15);
    assert!(s.flipped(), "the shortest path flips q1");
    assert_quat("p1 = -q1", s.chosen_end(), neg(s.q1()), 0.0);
    assert_close("Omega = 45 degrees", s.omega(), FRAC_PI_4, 1e-15);
    let (c, h) = (PI / 8.0).sin_cos();
    assert_quat(
        "halfway: -45 degrees about z",
        s.at(Method::Slerp, 0.5).expect("slerp"),
        quaternion(h, 0.0, 0.0, -c),
        1e-15,
    );
    s.set_shortest(false);
    assert!(!s.flipped(), "the long way keeps q1 when q0 . q1 < 0");
    assert_close("Omega = 135 degrees", s.omega(), 3.0 * FRAC_PI_4, 1e-15);
    let (c, h) = (3.0 * PI / 8.0).sin_cos();
    assert_quat(
        "halfway the long way: 135 degrees about z",
        s.at(Method::Slerp, 0.5).expect("slerp"),
        quaternion(h, 0.0, 0.0, c),
        1e-15,
    );
    assert_close(
        "long-way speed 2 Omega = 270 degrees per unit t",
        s.angular_speed(Method::Slerp, 0.3).expect("speed"),
        1.5 * PI,
        1e-7,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn from_q_to_minus_q_lerp_passes_through_zero_shortest_stands_still_long_way_turns_once() {
    // theta + 360 degrees halves to theta/2 + 180 degrees: q1 = -q0 exactly (whole turns are
    // taken out before the sin and cos). lerp(1/2) = (q0 + q1)/2 = 0. Shortest: p1 = -q1 = q0,
    // Omega = 0, so slerp(t) = q0 for every t. Long way: p1 = q1 = -p0, and slerp turns about
    // body x: cos(pi t) p0 + sin(pi t) p0 i, a full turn of 360 degrees (pi at t = 1/2).
    let mut s = SlerpScene::default();
    s.set_start(DVec3::X, FRAC_PI_2).expect("start");
    s.set_end(DVec3::X, FRAC_PI_2 + TAU).expect("end");
    assert_quat("q1 = -q0 exactly", s.q1(), neg(s.q0()), 0.0);
    assert_eq!(
        s.lerp_norm(0.5),
        Ok(0.0),
        "lerp(1/2) is the zero quaternion"
    );
    assert_eq!(
        s.traced_point(Method::Lerp, 0.5),
        None,
        "no point for q = 0"
    );
    assert_eq!(
        s.angular_speed(Method::Lerp, 0.5),
        None,
        "no speed near q = 0"
    );
    assert_close("shortest Omega", s.omega(), 0.0, 0.0);
    for i in 0..=10 {
        let t = i as f64 / 10.0;
        assert_quat(
            "shortest path stands still",
            s.at(Method::Slerp, t).expect("slerp"),
            s.q0(),
            1e-15,
        );
        assert_close(
            "speed 0",
            s.angular_speed(Method::Slerp, t).expect("speed"),
            0.0,
            1e-12,
        );
    }
    s.set_shortest(false);
    assert_close("long Omega = pi", s.omega(), PI, 1e-15);
    let half = s.at(Method::Slerp, 0.5).expect("slerp");
    assert_close(
        "half way round: 180 degrees from q0",
        rotation_between(s.q0(), half).expect("angle"),
        PI,
        1e-7,
    );
    assert_close(
        "a full turn: 2 pi per unit t",
        s.angular_speed(Method::Slerp, 0.25).expect("speed"),
        TAU,
        1e-6,
    );
    assert!(
        s.slerp_difference(0.37).expect("diff") < 1e-15,
        "both forms pick body x"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn orientations_180_degrees_apart_are_a_quarter_circle_apart_on_the_4d_sphere() {
    // 180 degrees about z: q1 = (cos 90, 0, 0, sin 90) = (6e-17, 0, 0, 1), so q0 . q1 is 0 up to
    // rounding and Omega = 90 degrees; both ways round are 180 degrees. The angle pi is kept as
    // it is (not reduced to -pi), so the dot is not negative and lerp, nlerp and slerp agree.
    let s = scene(DVec3::Z, PI, 0);
    assert_quat("q1 = k", s.q1(), quaternion(0.0, 0.0, 0.0, 1.0), 1e-16);
    assert!(s.dot() >= 0.0 && s.dot() < 1e-16, "dot {:e}", s.dot());
    assert!(!s.flipped());
    assert_close("Omega = 90 degrees", s.omega(), FRAC_PI_2, 1e-15);
    for i in 0..=10 {
        let t = i as f64 / 10.0;
        let a = s.traced_point(Method::Lerp, t).expect("lerp");
        let b = s.traced_point(Method::Slerp, t).expect("slerp");
        assert!(a.y >= -1e-15 && b.y >= -1e-15, "both turn x towards +y");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn orientations_1e_minus_8_rad_apart_interpolate_exactly_without_nan() {
    // 90 degrees and 90 degrees + 1e-8 rad about x: Omega is half the rotation between them,
    // 5e-9 (to the rounding of pi/2 + 1e-8, about 2e-16); halfway is pi/2 + 5e-9 rad about x.
    // acos(p0 . p1) would give 0 here: the dot product rounds to 1.
    let mut s = SlerpScene::default();
    s.set_start(DVec3::X, FRAC_PI_2).expect("start");
    s.set_end(DVec3::X, FRAC_PI_2 + 1e-8).expect("end");
    s.set_t(0.5).expect("t");
    assert_close("Omega = 5e-9", s.omega(), 5e-9, 3e-16);
    let (sn, c) = ((FRAC_PI_2 + 5e-9) / 2.0).sin_cos();
    let half = s.at(Method::Slerp, 0.5).expect("slerp");
    assert!(components(half).iter().all(|v| v.is_finite()), "no NaN");
    assert_quat("halfway", half, quaternion(c, sn, 0.0, 0.0), 2e-16);
    assert!(s.slerp_difference(0.5).expect("diff") < 1e-15);
    // The finite difference sees a rotation of 2e-12 rad between q(t - h) and q(t + h), with
    // components carrying about 1e-16 each: a relative error up to about 1e-4.
    assert_close(
        "speed 1e-8 rad per unit t",
        s.angular_speed(Method::Slerp, 0.5).expect("speed"),
        1e-8,
        1e-12,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_two_forms_of_slerp_agree_to_about_1e_16_and_match_glam() {
    let mut rng = Rng::new(55);
    for _ in 0..SWEEP {
        let mut s = SlerpScene::default();
        s.set_start(rng.direction(), rng.range(-TAU, TAU))
            .expect("start");
        s.set_end(rng.direction(), rng.range(-TAU, TAU))
            .expect("end");
        let t = rng.range(0.0, 1.0);
        let d = s.slerp_difference(t).expect("diff");
        assert!(d < 2e-15, "sin formula and power form differ by {d:e}");
        // glam's slerp takes the short way, as the default path does.
        let oracle = s.q0().slerp(s.q1(), t);
        assert_same_rotation(
            "slerp vs glam",
            s.at(Method::Slerp, t).expect("slerp"),
            oracle,
            1e-12,
        );
        assert_close(
            "unit length",
            norm(s.at(Method::Slerp, t).expect("slerp")),
            1.0,
            1e-15,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn start_and_end_are_the_lectures_axis_angle_quaternion() {
    // (cos(theta/2), v sin(theta/2)) with v normalized: 120 degrees about (1, 1, 1) is
    // (cos 60, sin 60 / sqrt 3 (1, 1, 1)) = (1/2, 1/2, 1/2, 1/2). glam as an oracle too.
    let mut s = SlerpScene::default();
    s.set_start(DVec3::new(2.0, 2.0, 2.0), TAU / 3.0)
        .expect("start");
    assert_quat("q0", s.q0(), quaternion(0.5, 0.5, 0.5, 0.5), 1e-15);
    let glam = DQuat::from_axis_angle(DVec3::ONE.normalize(), TAU / 3.0);
    assert_quat("q0 vs glam", s.q0(), glam, 1e-15);
    assert_vec3(
        "the traced tip of body y at t = 0 is q0 y",
        s.traced_point(Method::Slerp, 0.0).expect("point"),
        glam * DVec3::Y,
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_input_is_refused_with_a_message_and_the_last_good_state_stays() {
    let mut s = SlerpScene::default();
    let before = s.clone();
    assert_eq!(s.set_end(DVec3::ZERO, 1.0), Err(MathError::ZeroAxis));
    assert_eq!(
        s.set_start(DVec3::X, f64::NAN),
        Err(MathError::NotFinite {
            what: "the angle".into()
        })
    );
    assert_eq!(
        s.set_start(DVec3::new(f64::INFINITY, 0.0, 0.0), 1.0)
            .map_err(|e| matches!(e, MathError::NotFinite { .. })),
        Err(true)
    );
    assert!(s.set_t(f64::NAN).is_err());
    assert!(s.advance(f64::INFINITY).is_err());
    assert!(s.camera_mut().orbit(f64::NAN, 0.0).is_err());
    assert!(s.turn(Which::End, f64::NAN, 0.0).is_err());
    assert!(!s.set_traced(3), "there is no fourth body axis");
    assert_eq!(s, before, "nothing changed");
    assert!(MathError::ZeroAxis.to_string().contains("no direction"));
    s.set_t(2.0).expect("finite");
    assert_eq!(s.t(), 1.0, "t is clamped to [0, 1]");
    assert_eq!(Method::parse("slerp-power"), Some(Method::SlerpPower));
    assert_eq!(Method::parse("cubic"), None);
}

#[wasm_bindgen_test(unsupported = test)]
fn play_sweeps_t_back_and_forth_a_quarter_per_second() {
    let mut s = SlerpScene::default();
    s.set_t(0.9).expect("t");
    s.advance(1.0).expect("dt"); // 0.9 + 0.25 = 1.15, reflected to 0.85
    assert_close("bounced at 1", s.t(), 0.85, 1e-15);
    s.advance(1.0).expect("dt");
    assert_close("now going down", s.t(), 0.6, 1e-15);
    s.advance(3.0).expect("dt"); // 0.6 - 0.75 = -0.15, reflected to 0.15
    assert_close("bounced at 0", s.t(), 0.15, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn dragging_turns_the_end_about_the_screen_axes_and_keeps_its_sign() {
    // With the camera looking along -z (yaw 0, pitch 0) the screen's up axis is world y: a drag
    // to the right by 0.3 rad turns the identity into 0.3 rad about y.
    let mut s = SlerpScene::default();
    let c = s.camera();
    s.camera_mut().orbit(-c.yaw, -c.pitch).expect("orbit");
    assert_eq!((s.camera().yaw, s.camera().pitch), (0.0, 0.0));
    s.set_end(DVec3::X, 0.0).expect("identity");
    s.turn(Which::End, 0.3, 0.0).expect("turn");
    assert_same_rotation(
        "0.3 rad about y",
        s.q1(),
        DQuat::from_rotation_y(0.3),
        1e-15,
    );
    // Drag down: the top comes towards the viewer, +y to +z, a positive turn about x.
    s.set_end(DVec3::X, 0.0).expect("identity");
    s.turn(Which::End, 0.0, 0.2).expect("turn");
    assert_same_rotation(
        "0.2 rad about x",
        s.q1(),
        DQuat::from_rotation_x(0.2),
        1e-15,
    );
    // Near a full turn (w < 0) a small drag keeps q, not -q: q1 moves only a little.
    s.set_end(DVec3::Z, 350f64.to_radians()).expect("end");
    let old = s.q1();
    s.turn(Which::End, 0.01, 0.0).expect("turn");
    assert!(old.dot(s.q1()) > 0.999, "the sign of q1 is kept");
    assert!(s.end().angle > PI, "so the angle stays past 180 degrees");
}

#[wasm_bindgen_test(unsupported = test)]
fn axis_angle_from_minus_q_is_an_angle_past_180_degrees() {
    // -q for 90 degrees about z = (-cos 45, 0, 0, -sin 45): vector part along -z, w < 0, so
    // theta = 2 atan2(sin 45, -cos 45) = 270 degrees about -z; (cos 135, -z sin 135) = -q.
    let q = quaternion(FRAC_PI_4.cos(), 0.0, 0.0, FRAC_PI_4.sin());
    let a = Orientation::from_quaternion(neg(q), DVec3::X).expect("nonzero");
    assert_vec3("axis -z", a.axis, -DVec3::Z, 1e-15);
    assert_close("270 degrees", a.angle, 1.5 * PI, 1e-15);
    assert_quat("gives back -q", a.quaternion(), neg(q), 1e-15);
    let minus_one =
        Orientation::from_quaternion(quaternion(-1.0, 0.0, 0.0, 0.0), DVec3::Y).expect("-1");
    assert_eq!(
        (minus_one.axis, minus_one.angle),
        (DVec3::Y, TAU),
        "-1 is a full turn"
    );
    assert_eq!(
        Orientation::from_quaternion(quaternion(0.0, 0.0, 0.0, 0.0), DVec3::X),
        Err(MathError::ZeroQuaternion {
            operation: "normalize"
        })
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_frame_is_sorted_far_to_near_with_a_legend_entry_per_method() {
    let s = SlerpScene::default();
    let drawn = s.frame(640.0, 720.0, 1.0);
    assert!(
        drawn.windows(2).all(|w| w[0].depth >= w[1].depth),
        "sorted far to near"
    );
    let texts = texts(&drawn);
    for label in [
        "lerp (raw)",
        "nlerp",
        "q_i (q_i^-1 q_f)^t",
        "q0",
        "q1",
        "x",
        "y",
        "z",
    ] {
        assert!(texts.iter().any(|t| t == label), "{label:?} in {texts:?}");
    }
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("slerp (sin form)") && t.contains("cube")),
        "the cube follows slerp"
    );
    assert!(
        texts.iter().any(|t| t == "slerp: constant"),
        "the plot names the flat curve"
    );
    for d in &drawn {
        let points: Vec<[f64; 2]> = match &d.shape {
            Shape::Polygon { points } | Shape::Polyline { points } => points.clone(),
            Shape::Circle { center, .. } | Shape::Text { at: center, .. } => vec![*center],
            Shape::Arc { center, .. } => vec![*center],
        };
        assert!(
            points.iter().flatten().all(|v| v.is_finite()),
            "finite coordinates: {d:?}"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn following_lerp_through_zero_says_there_is_no_rotation_to_show() {
    let mut s = SlerpScene::default();
    s.set_start(DVec3::X, FRAC_PI_2).expect("start");
    s.set_end(DVec3::X, FRAC_PI_2 + TAU).expect("end");
    s.set_t(0.5).expect("t");
    s.set_follow(Method::Lerp);
    let texts = texts(&s.frame(640.0, 720.0, 1.7));
    assert!(texts.iter().any(|t| t.contains("lerp(t) = 0")), "{texts:?}");
}

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use super::*;
    use quaternion_playground::bindings::SlerpScene as SlerpClass;
    use web_sys::CanvasRenderingContext2d;

    const W: f64 = 400.0;
    const H: f64 = 460.0;

    fn canvas() -> CanvasRenderingContext2d {
        crate::common::browser::canvas(W as u32, H as u32)
    }

    #[wasm_bindgen_test]
    fn the_scene_class_draws_the_slerp_dot_at_the_current_t() {
        let ctx = canvas();
        let scene = SlerpClass::new(ctx.clone(), W, H, 1.0).expect("scene");
        scene.draw().expect("draws");
        // The same default state, natively: where the slerp dot of the current t lands.
        let s = SlerpScene::default();
        let p = s.traced_point(Method::Slerp, s.t()).expect("point");
        let camera = s.camera();
        assert!(
            camera.to_view(p).z > 1.0 / camera.distance,
            "the dot is on the front half"
        );
        let at = camera.project(p, W, sphere_height(H));
        let data = ctx
            .get_image_data(at.x.round(), at.y.round(), 1.0, 1.0)
            .expect("pixels")
            .data();
        let rgb = [data[0], data[1], data[2]];
        let diff = rgb
            .iter()
            .zip(SLERP_COLOR)
            .map(|(a, b)| (*a as i32 - b as i32).abs())
            .max()
            .unwrap_or(255);
        assert!(
            diff <= 40,
            "pixel at ({:.1}, {:.1}) is {rgb:?}, slerp's colour is {SLERP_COLOR:?}",
            at.x,
            at.y
        );
        let corner = ctx
            .get_image_data(1.0, 1.0, 1.0, 1.0)
            .expect("pixels")
            .data();
        assert_eq!(
            [corner[0], corner[1], corner[2]],
            quaternion_playground::picture::BACKGROUND
        );
    }
}

/// The shapes of `layers` as debug strings, sorted (to compare as multisets).
fn shape_set(drawn: &[quaternion_playground::picture::Drawn]) -> Vec<String> {
    let mut all: Vec<String> = drawn.iter().map(|d| format!("{d:?}")).collect();
    all.sort();
    all
}

const LAYER_VIEW: quaternion_playground::picture::Viewport =
    quaternion_playground::picture::Viewport {
        width: 640.0,
        height: 720.0,
        pixel_ratio: 1.0,
        emphasis: 1.0,
    };

#[wasm_bindgen_test(unsupported = test)]
fn layers_hold_every_shape_of_the_frame_once() {
    use quaternion_playground::picture::flatten;
    let s = SlerpScene::default();
    let layers = s.layers(&LAYER_VIEW, &|_, _| false);
    assert_eq!(layers.len(), 6, "three kept and three live layers");
    let kept: Vec<bool> = layers.iter().map(|l| l.key.is_some()).collect();
    assert_eq!(kept, [true, false, true, false, true, false]);
    let frame = s.frame(640.0, 720.0, 1.0);
    let flat = flatten(layers);
    assert_eq!(flat.len(), frame.len(), "as many shapes as the frame");
    assert!(
        shape_set(&flat) == shape_set(&frame),
        "the same shapes as the frame"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn still_layers_keep_their_key_when_only_t_moves_and_change_it_with_the_inputs() {
    let mut s = SlerpScene::default();
    let key = |s: &SlerpScene| s.still_key(640.0, 720.0, 1.0);
    let before = key(&s);
    s.set_t(0.8).expect("t");
    assert_eq!(key(&s), before, "t alone keeps the still picture");
    // A kept layer the renderer still has is left empty; the live ones are not.
    let layers = s.layers(&LAYER_VIEW, &|_, k| k == before);
    assert!(layers
        .iter()
        .filter(|l| l.key.is_some())
        .all(|l| l.drawn.is_empty()));
    assert!(layers
        .iter()
        .any(|l| l.key.is_none() && !l.drawn.is_empty()));
    let mut changed = s.clone();
    changed.set_end(DVec3::X, 1.0).expect("end");
    assert_ne!(key(&changed), before, "the end changes it");
    let mut changed = s.clone();
    changed.camera_mut().orbit(0.1, 0.0).expect("orbit");
    assert_ne!(key(&changed), before, "the camera changes it");
    let mut changed = s.clone();
    changed.set_traced(0);
    assert_ne!(key(&changed), before, "the traced axis changes it");
    assert_ne!(
        s.still_key(640.0, 700.0, 1.0),
        before,
        "the viewport changes it"
    );
}

#[cfg(target_arch = "wasm32")]
mod layers_in_the_browser {
    use super::*;
    use crate::common::browser::{canvas, pixel};
    use quaternion_playground::renderer::Painter;

    /// Every 7th pixel of the canvas, as RGB.
    fn pixels(ctx: &web_sys::CanvasRenderingContext2d) -> Vec<[u8; 3]> {
        let mut out = Vec::new();
        for y in (0..720).step_by(7) {
            for x in (0..640).step_by(7) {
                out.push(pixel(ctx, x as f64, y as f64));
            }
        }
        out
    }

    /// `scene` painted by `painter` (with what it keeps), and by a new painter, as pixels.
    fn kept_and_fresh(painter: &Painter, scene: &SlerpScene) -> (Vec<[u8; 3]>, Vec<[u8; 3]>) {
        let layers = scene.layers(&LAYER_VIEW, &|i, k| painter.has(i, k, LAYER_VIEW));
        painter
            .paint(layers, LAYER_VIEW, true)
            .expect("painting works");
        let fresh = Painter::new(canvas(640, 720));
        let layers = scene.layers(&LAYER_VIEW, &|_, _| false);
        fresh
            .paint(layers, LAYER_VIEW, true)
            .expect("painting works");
        (pixels(painter.ctx()), pixels(fresh.ctx()))
    }

    fn differing(a: &[[u8; 3]], b: &[[u8; 3]]) -> usize {
        a.iter().zip(b).filter(|(p, q)| p != q).count()
    }

    #[wasm_bindgen_test]
    fn kept_sphere_and_plot_are_redrawn_when_an_input_changes_and_kept_when_only_t_moves() {
        let painter = Painter::new(canvas(640, 720));
        let mut s = SlerpScene::default();
        let (first, _) = kept_and_fresh(&painter, &s);
        s.set_t(0.7).expect("t");
        let (kept, fresh) = kept_and_fresh(&painter, &s);
        assert_eq!(
            differing(&kept, &fresh),
            0,
            "t moved: the kept layers are still right"
        );
        assert!(differing(&kept, &first) > 0, "and the cube and marks moved");
        s.set_end(DVec3::new(0.0, 1.0, 0.0), 2.0).expect("end");
        let (kept, fresh) = kept_and_fresh(&painter, &s);
        let off = differing(&kept, &fresh);
        assert_eq!(
            off, 0,
            "the end changed: the paths and plot are drawn anew ({off} pixels differ)"
        );
        s.camera_mut().orbit(0.3, 0.1).expect("orbit");
        let (kept, fresh) = kept_and_fresh(&painter, &s);
        let off = differing(&kept, &fresh);
        assert_eq!(
            off, 0,
            "the camera turned: the sphere is drawn anew ({off} pixels differ)"
        );
    }
}
