//! Axis-angle rotation (`axis-angle`): the lecture's claims about `q = (cos(theta/2), v sin(theta/2))`
//! checked on the scene's state (natively and in Chromium), its picture as geometry, the sphere
//! gizmo's screen-to-sphere mapping, the scene contract (state as given, refusals by name,
//! named readouts), and in Chromium the real pixels of `AxisAngleScene`, driven through plain
//! JS objects.
//!
//! Expected values are derived by hand in the comments, or taken from glam as an independent
//! oracle (`DQuat::from_axis_angle`, `DMat4::from_axis_angle`, which the core does not call).

mod common;

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI, TAU};

use common::contract::*;
use common::*;
use glam::{DMat4, DQuat, DVec3};
use quaternion_playground::matrix::from_rows;
use quaternion_playground::picture::{Drawn, Shape};
use quaternion_playground::quaternion::{neg, quaternion};
use quaternion_playground::scene::Camera;
use quaternion_playground::scenes::axis_angle::*;
use quaternion_playground::scenes::Scene;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const W: f64 = 640.0;
const H: f64 = 480.0;

fn scene(axis: DVec3, angle: f64) -> AxisAngleScene {
    let mut s = AxisAngleScene::default();
    s.set_axis(axis).expect("a nonzero axis");
    s.set_angle(angle).expect("a finite angle");
    s
}

#[wasm_bindgen_test(unsupported = test)]
fn quarter_turn_about_x_is_q_cos45_sin45_and_takes_y_to_z() {
    // theta/2 = pi/4: q = (cos 45deg, (1, 0, 0) sin 45deg) = (1/sqrt 2, 1/sqrt 2, 0, 0).
    let mut s = scene(DVec3::X, FRAC_PI_2);
    assert_quat(
        "q",
        s.quaternion(),
        quaternion(FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0, 0.0),
        1e-15,
    );
    // Right-handed, x towards the viewer: y turns counter-clockwise onto z.
    s.set_point(DVec3::Y).expect("finite");
    assert_vec3("q y q^-1", s.image(), DVec3::Z, 1e-15);
    // The lecture's matrix with (x, y, z) = (1, 0, 0), c = cos 90deg = 0, s = sin 90deg = 1.
    let expected = from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, -1.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    assert_mat4("axis-angle matrix", s.axis_angle_matrix(), expected, 1e-15);
    assert_mat4("R_q", s.rotation_quaternion_matrix(), expected, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_third_turn_about_1_1_1_is_q_one_half_and_cycles_x_to_y_to_z() {
    // theta/2 = 60deg: cos = 1/2; v sin = (1, 1, 1)/sqrt 3 * sqrt 3/2 = (1/2, 1/2, 1/2).
    let mut s = scene(DVec3::ONE, TAU / 3.0);
    assert_quat("q", s.quaternion(), quaternion(0.5, 0.5, 0.5, 0.5), 1e-15);
    for (from, to) in [
        (DVec3::X, DVec3::Y),
        (DVec3::Y, DVec3::Z),
        (DVec3::Z, DVec3::X),
    ] {
        s.set_point(from).expect("finite");
        assert_vec3(&format!("{from:?} goes to {to:?}"), s.image(), to, 1e-15);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn a_half_turn_about_y_is_the_pure_quaternion_j_and_negates_x_and_z() {
    // theta/2 = 90deg: q = (cos 90deg, (0, 1, 0) sin 90deg) = (0, 0, 1, 0) = j.
    let mut s = scene(DVec3::Y, PI);
    assert_quat("q", s.quaternion(), quaternion(0.0, 0.0, 1.0, 0.0), 1e-15);
    for (p, image) in [
        (DVec3::X, -DVec3::X),
        (DVec3::Y, DVec3::Y),
        (DVec3::Z, -DVec3::Z),
    ] {
        s.set_point(p).expect("finite");
        assert_vec3(&format!("j {p:?} j^-1"), s.image(), image, 1e-15);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn theta_plus_two_pi_gives_minus_q_and_the_same_rotation() {
    // q(theta + 2 pi) = (cos(theta/2 + pi), v sin(theta/2 + pi)) = -q(theta).
    let mut s = scene(DVec3::X, FRAC_PI_2);
    s.set_point(DVec3::new(0.3, -1.2, 2.0)).expect("finite");
    let q = s.quaternion();
    let (image, matrix) = (s.image(), s.rotation_quaternion_matrix());
    assert_quat("opposite() is -q", s.opposite(), neg(q), 1e-15);
    assert!(!s.second_turn(), "pi/2 is on the first turn");

    s.set_angle(FRAC_PI_2 + TAU).expect("finite");
    assert!(s.second_turn(), "pi/2 + 2 pi is on the second turn");
    assert_close(
        "the angle is kept, not wrapped at 2 pi",
        s.angle(),
        FRAC_PI_2 + TAU,
        1e-15,
    );
    assert_close(
        "the turn angle is pi/2 again",
        s.turn_angle(),
        FRAC_PI_2,
        1e-14,
    );
    assert_quat("q(theta + 2 pi) = -q", s.quaternion(), neg(q), 1e-15);
    assert_quat("and one more turn back gives q", s.opposite(), q, 1e-15);
    assert_vec3("the same image", s.image(), image, 1e-14);
    assert_mat4(
        "the same R_q",
        s.rotation_quaternion_matrix(),
        matrix,
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_axis_angle_matrix_equals_r_q_and_glam_for_many_axes_and_angles() {
    let mut rng = Rng::new(3);
    let mut s = AxisAngleScene::default();
    let mut largest = 0.0_f64;
    for _ in 0..SWEEP {
        let axis = rng.vector();
        if axis.length() < 0.1 {
            continue;
        }
        let angle = rng.range(-10.0, 10.0);
        s.set_axis(axis).expect("nonzero");
        s.set_angle(angle).expect("finite");
        let oracle = DMat4::from_axis_angle(axis.normalize(), angle);
        assert_mat4("M(v, theta) vs glam", s.axis_angle_matrix(), oracle, 1e-14);
        assert_mat4("R_q vs glam", s.rotation_quaternion_matrix(), oracle, 1e-14);
        // Entries are sums of three products of numbers up to 1: a few ulps of 1 (2.2e-16).
        assert!(
            s.largest_difference() <= 4e-15,
            "max |M - R_q| = {:e} for axis {axis:?}, angle {angle}",
            s.largest_difference()
        );
        largest = largest.max(s.largest_difference());
    }
    assert!(largest > 0.0, "rounding shows somewhere: {largest:e}");
}

#[wasm_bindgen_test(unsupported = test)]
fn the_image_q_p_q_inverse_matches_glam_for_many_points() {
    let mut rng = Rng::new(11);
    let mut s = AxisAngleScene::default();
    for _ in 0..SWEEP {
        let (axis, angle, p) = (rng.direction(), rng.range(0.0, 4.0 * PI), rng.vector());
        s.set_axis(axis).expect("nonzero");
        s.set_angle(angle).expect("finite");
        s.set_point(p).expect("finite");
        let oracle = DQuat::from_axis_angle(axis, angle) * p;
        assert_vec3("q p q^-1 vs glam", s.image(), oracle, 1e-13);
        assert_close("rotation keeps |p|", s.image().length(), p.length(), 1e-13);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn any_nonzero_axis_length_is_normalized_and_gives_the_same_q() {
    // (0, 0, 2) and (0, 0, 1e-300) point along z: q = (cos(theta/2), 0, 0, sin(theta/2)).
    for axis in [DVec3::new(0.0, 0.0, 2.0), DVec3::new(0.0, 0.0, 1e-300)] {
        let s = scene(axis, 1.0);
        assert_vec3("unit axis", s.axis(), DVec3::Z, 1e-15);
        assert_quat(
            "q",
            s.quaternion(),
            quaternion(0.5_f64.cos(), 0.0, 0.0, 0.5_f64.sin()),
            1e-15,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_zero_axis_and_non_numbers_are_refused_and_the_last_good_state_stays() {
    let mut s = scene(DVec3::X, 1.0);
    s.set_point(DVec3::Y).expect("finite");
    let before = s;
    assert_eq!(s.set_axis(DVec3::ZERO), Err(MathError::ZeroAxis));
    assert!(matches!(
        s.set_axis(DVec3::new(f64::NAN, 1.0, 0.0)),
        Err(MathError::NotFinite { .. })
    ));
    assert!(matches!(
        s.set_angle(f64::INFINITY),
        Err(MathError::NotFinite { .. })
    ));
    assert!(matches!(
        s.set_point(DVec3::new(0.0, f64::NEG_INFINITY, 0.0)),
        Err(MathError::NotFinite { .. })
    ));
    assert!(s.advance(f64::NAN).is_err());
    assert!(s.camera.orbit(f64::NAN, 0.0).is_err());
    assert!(s.set_speed(f64::INFINITY).is_err());
    assert!(s.point_axis_at(f64::NAN, 0.0, W, H).is_err());
    assert_eq!(s, before, "every refused input leaves the scene as it was");
    assert!(s.frame(0.0, H, 1.0).is_err(), "a zero-width canvas");
    assert!(s.frame(W, f64::NAN, 1.0).is_err(), "a NaN-height canvas");
}

#[wasm_bindgen_test(unsupported = test)]
fn the_angle_is_kept_in_0_to_4_pi_where_q_repeats() {
    let mut s = AxisAngleScene::default();
    s.set_angle(4.0 * PI + 0.5).expect("finite");
    assert_close("4 pi + 0.5 wraps to 0.5", s.angle(), 0.5, 1e-14);
    // -pi/2 wraps to 7 pi/2, and q(7 pi/2) = (cos(7 pi/4), v sin(7 pi/4)) = q(-pi/2).
    s.set_angle(-FRAC_PI_2).expect("finite");
    assert_close("-pi/2 wraps to 7 pi/2", s.angle(), 3.5 * PI, 1e-14);
    let a = s.axis();
    let (sn, c) = (-PI / 4.0).sin_cos();
    assert_quat(
        "the same quaternion as -pi/2",
        s.quaternion(),
        quaternion(c, a.x * sn, a.y * sn, a.z * sn),
        1e-15,
    );
    s.set_angle(-1e-20).expect("finite");
    assert!(
        s.angle() < 4.0 * PI,
        "a tiny negative angle stays below 4 pi"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn play_advances_the_angle_by_speed_times_dt() {
    let mut s = AxisAngleScene::default();
    s.set_speed(0.5).expect("finite");
    s.advance(2.0).expect("finite");
    assert_close("0.5 rad/s for 2 s", s.angle(), 1.0, 1e-15);
    s.set_speed(-1.0).expect("finite");
    s.advance(2.0).expect("finite");
    assert_close(
        "turning back past 0 wraps to 4 pi - 1",
        s.angle(),
        4.0 * PI - 1.0,
        1e-14,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_axis_and_angle_read_back_from_q_flip_the_axis_past_a_half_turn() {
    // 270deg about z is 90deg about -z: to_axis_angle gives theta in [0, pi].
    let s = scene(DVec3::Z, 1.5 * PI);
    let (axis, angle) = s.axis_angle_back();
    assert_vec3("axis", axis, -DVec3::Z, 1e-15);
    assert_close("angle", angle, FRAC_PI_2, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn reset_to_the_defaults_puts_the_angle_to_0_and_the_camera_back() {
    let mut s = scene(DVec3::Y, 2.0);
    s.camera.orbit(1.0, 2.0).expect("finite");
    assert_close("pitch is clamped", s.camera.pitch, 1.5, 0.0);
    assert!(s.set_state(AxisAngleScene::defaults().into()).is_empty());
    assert_eq!(s.angle(), 0.0);
    assert_eq!(s.camera, Camera::default());
    assert_vec3(
        "the default axis",
        s.axis(),
        DVec3::new(1.0, 1.0, 0.0).normalize(),
        0.0,
    );
}

/// Every field changed from the defaults; the axis unnormalized and the angle past two turns
/// (so past the `4 pi` the scene reads it modulo), as a student would type them.
fn given() -> AxisAngleState {
    AxisAngleState {
        axis: [0.0, -3.0, 4.0],
        angle: 15.0,
        point: [0.5, 2.0, -1.0],
        camera: [1.25, -0.5],
        play: false,
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_state_comes_back_exactly_as_given() {
    contract_holds::<AxisAngleScene>(given());
}

#[wasm_bindgen_test(unsupported = test)]
fn the_defaults_are_angle_0_about_1_1_0_with_p_on_x_playing() {
    let d = AxisAngleScene::defaults();
    assert_eq!(d.axis, [1.0, 1.0, 0.0], "the axis as a link writes it");
    assert_eq!(d.angle, 0.0);
    assert_eq!(d.point, [1.0, 0.0, 0.0]);
    assert_eq!(d.camera, Camera::default().orbit_angles());
    assert!(d.play);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_zero_axis_or_a_non_number_is_refused_by_name_and_the_value_stays() {
    let mut s = AxisAngleScene::default();
    let zero = AxisAnglePatch {
        axis: Some([0.0, 0.0, 0.0]),
        ..Default::default()
    };
    refuses(&mut s, zero, "axis", "no direction");
    let nan_axis = AxisAnglePatch {
        axis: Some([f64::NAN, 1.0, 0.0]),
        ..Default::default()
    };
    refuses(&mut s, nan_axis, "axis", "finite");
    let angle = AxisAnglePatch {
        angle: Some(f64::INFINITY),
        ..Default::default()
    };
    refuses(&mut s, angle, "angle", "finite");
    let point = AxisAnglePatch {
        point: Some([0.0, f64::NEG_INFINITY, 0.0]),
        ..Default::default()
    };
    refuses(&mut s, point, "point", "finite");
    let camera = AxisAnglePatch {
        camera: Some([f64::NAN, 0.0]),
        ..Default::default()
    };
    refuses(&mut s, camera, "camera", "finite");
}

#[wasm_bindgen_test(unsupported = test)]
fn one_bad_field_does_not_stop_the_others() {
    let mut s = AxisAngleScene::default();
    let refused = s.set_state(AxisAnglePatch {
        axis: Some([0.0, 0.0, 0.0]),
        angle: Some(2.5),
        ..Default::default()
    });
    assert_eq!(refused.len(), 1);
    assert_eq!(s.state().angle, 2.5);
    assert_eq!(s.state().axis, AxisAngleScene::defaults().axis);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_readouts_of_450_degrees_about_0_0_2_are_the_negated_quarter_turn_about_z() {
    // Given axis (0, 0, 2), angle 5 pi/2 (450 degrees), p = (1, 0, 0).
    // v = (0, 0, 2) / 2 = (0, 0, 1). theta mod 4 pi = 5 pi/2 (below 4 pi: kept), on the second
    // turn (>= 2 pi); theta mod 2 pi = pi/2.
    // q = (cos(5 pi/4), v sin(5 pi/4)) = (-1/sqrt 2, 0, 0, -1/sqrt 2) = -q(pi/2), and the
    // opposite q(theta + 2 pi) = (cos(9 pi/4), v sin(9 pi/4)) = (1/sqrt 2, 0, 0, 1/sqrt 2).
    // The rotation is 90 degrees about z: x goes to y, so q p q^-1 = (0, 1, 0).
    // Read back from q: to_axis_angle takes the sign with w >= 0, -q = (1/sqrt 2, 0, 0, 1/sqrt 2),
    // so theta = 2 atan2(1/sqrt 2, 1/sqrt 2) = pi/2 about (0, 0, 1): the quarter turn about z.
    // M(v, theta) with (x, y, z) = (0, 0, 1), c = cos(5 pi/2) = 0, s = sin(5 pi/2) = 1:
    // rows (0, -1, 0), (1, 0, 0), (0, 0, 1).
    let mut s = AxisAngleScene::default();
    let refused = s.set_state(AxisAnglePatch {
        axis: Some([0.0, 0.0, 2.0]),
        angle: Some(2.5 * PI),
        point: Some([1.0, 0.0, 0.0]),
        ..Default::default()
    });
    assert!(refused.is_empty());
    assert_eq!(s.state().angle, 2.5 * PI, "the angle as given");
    assert_eq!(s.state().axis, [0.0, 0.0, 2.0], "the axis as given");
    let r = s.readouts();
    let h = FRAC_1_SQRT_2;
    assert_close("theta", r.angle, 2.5 * PI, 0.0);
    assert_close("turn angle", r.turn_angle, FRAC_PI_2, 1e-15);
    assert!(r.second_turn);
    assert_all_close("v", &r.axis, &[0.0, 0.0, 1.0], 0.0);
    assert_all_close("q", &r.q, &[-h, 0.0, 0.0, -h], 1e-15);
    assert_all_close("-q", &r.opposite, &[h, 0.0, 0.0, h], 1e-15);
    assert_all_close("p", &r.point, &[1.0, 0.0, 0.0], 0.0);
    assert_all_close("q p q^-1", &r.image, &[0.0, 1.0, 0.0], 1e-15);
    let m = [
        0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    assert_all_close("M(v, theta)", &r.axis_angle_matrix, &m, 1e-15);
    assert_all_close("R_q", &r.rotation_matrix, &m, 1e-15);
    assert!(r.largest_difference <= 4e-16, "{:e}", r.largest_difference);
    assert_all_close("axis back", &r.back_axis, &[0.0, 0.0, 1.0], 1e-15);
    assert_close("angle back", r.back_angle, FRAC_PI_2, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_records_declare_their_link_names_and_typescript_types() {
    let fields = declared_fields::<AxisAngleState>();
    assert_eq!(
        fields,
        [
            "axis: [number, number, number]",
            "angle: number",
            "point: [number, number, number]",
            "camera: [number, number]",
            "play: boolean"
        ]
    );
    let readouts = declared_fields::<AxisAngleReadouts>();
    assert!(readouts.contains(&"secondTurn: boolean".to_string()));
    assert!(readouts.contains(&"q: [number, number, number, number]".to_string()));
}

/// The camera's direction (from the origin to the eye), right and up, by hand: the view is
/// `Rx(pitch) Ry(-yaw)`, so a view vector goes back to the world by `Ry(yaw) Rx(-pitch)`.
/// `Rx(-p)(0, 0, 1) = (0, sin p, cos p)`, then `Ry(yaw)(x, y, z) = (x cos + z sin, y,
/// -x sin + z cos)` gives `(sin yaw cos p, sin p, cos yaw cos p)`. Likewise the view's x is
/// `(cos yaw, 0, -sin yaw)` and its y is `(-sin p sin yaw, cos p, -sin p cos yaw)`.
fn camera_frame(c: &Camera) -> [DVec3; 3] {
    let (sy, cy) = c.yaw.sin_cos();
    let (sp, cp) = c.pitch.sin_cos();
    [
        DVec3::new(sy * cp, sp, cy * cp),
        DVec3::new(cy, 0.0, -sy),
        DVec3::new(-sp * sy, cp, -sp * cy),
    ]
}

#[wasm_bindgen_test(unsupported = test)]
fn the_gizmo_centre_points_the_axis_at_the_camera_and_its_rim_along_the_screen() {
    let mut s = AxisAngleScene::default();
    let [eye, right, up] = camera_frame(&s.camera);
    let g = gizmo(W, H);
    let [cx, cy] = g.center;
    let r = g.radius;
    assert!(s.point_axis_at(cx, cy, W, H).expect("finite"));
    assert_vec3("centre: towards the camera", s.axis(), eye, 1e-14);
    assert!(s.point_axis_at(cx + r, cy, W, H).expect("finite"));
    assert_vec3("right rim: the screen's right", s.axis(), right, 1e-14);
    assert!(s.point_axis_at(cx, cy - r, W, H).expect("finite"));
    assert_vec3("top rim: the screen's up", s.axis(), up, 1e-14);
    // Halfway to the right rim: view (1/2, 0, sqrt(3)/2).
    assert!(s.point_axis_at(cx + 0.5 * r, cy, W, H).expect("finite"));
    let expected = 0.5 * right + 0.75_f64.sqrt() * eye;
    assert_vec3("halfway out", s.axis(), expected, 1e-14);
    // Just beyond the rim (within the slack) snaps to the rim.
    assert!(s.point_axis_at(cx - 1.1 * r, cy, W, H).expect("finite"));
    assert_vec3("beyond the left rim", s.axis(), -right, 1e-14);
}

#[wasm_bindgen_test(unsupported = test)]
fn off_the_gizmo_a_press_does_not_move_the_axis() {
    let mut s = AxisAngleScene::default();
    let before = s.axis();
    assert!(!s.point_axis_at(W / 2.0, H / 2.0, W, H).expect("finite"));
    assert!(!s.point_axis_at(0.0, 0.0, W, H).expect("finite"));
    assert_eq!(s.axis(), before);
    let g = gizmo(W, H);
    assert!(g.contains(g.center[0], g.center[1]));
    assert!(!g.contains(W / 2.0, H / 2.0));
    assert!(
        g.center[0] + g.radius < W && g.center[1] + g.radius < H,
        "inside the canvas"
    );
}

fn circles_of(drawn: &[Drawn], color: [u8; 3]) -> Vec<[f64; 2]> {
    drawn
        .iter()
        .filter_map(|d| match (&d.shape, d.paint.fill) {
            (Shape::Circle { center, .. }, Some((c, _))) if c == color => Some(*center),
            _ => None,
        })
        .collect()
}

#[wasm_bindgen_test(unsupported = test)]
fn the_picture_shows_p_and_its_image_labelled_and_the_arc_from_p_to_the_image() {
    // 90deg about z takes p = (1, 0, 0) to (0, 1, 0) along the quarter circle in the xy plane.
    let s = scene(DVec3::Z, FRAC_PI_2);
    let drawn = s.frame(W, H, 1.0).expect("a good viewport");
    assert!(
        drawn.windows(2).all(|w| w[0].depth >= w[1].depth),
        "sorted far to near"
    );
    let project = |p: DVec3| {
        let q = s.camera.project(p, W, H);
        [q.x, q.y]
    };
    let points = circles_of(&drawn, POINT_COLOR);
    let images = circles_of(&drawn, IMAGE_COLOR);
    assert_eq!(points.len(), 1, "one dot for p");
    assert_eq!(images.len(), 1, "one dot for the image");
    assert_all_close("p on screen", &points[0], &project(DVec3::X), 1e-9);
    assert_all_close("image on screen", &images[0], &project(DVec3::Y), 1e-9);
    let shown = texts(&drawn);
    for name in ["p", "q p q⁻¹", "x", "y", "z", "v"] {
        assert!(
            shown.iter().any(|t| t == name),
            "label {name:?} in {shown:?}"
        );
    }
    // The arc: thick cyan pieces, the first starting at p and the last ending at the image.
    let mut arc: Vec<(f64, [f64; 2], [f64; 2])> = drawn
        .iter()
        .filter_map(|d| match (&d.shape, d.paint.stroke) {
            (Shape::Polyline { points }, Some((c, _, w))) if c == IMAGE_COLOR && w == 3.0 => {
                Some((0.0, points[0], points[1]))
            }
            _ => None,
        })
        .collect();
    assert_eq!(arc.len(), 16, "a quarter of 64 pieces");
    // Order the pieces along the arc by where they start (the depth sort shuffled them).
    let start = project(DVec3::X);
    for piece in &mut arc {
        piece.0 = (piece.1[0] - start[0]).hypot(piece.1[1] - start[1]);
    }
    arc.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert_all_close("the arc starts at p", &arc[0].1, &start, 1e-9);
    let ends: Vec<[f64; 2]> = arc.iter().map(|a| a.2).collect();
    let image = project(DVec3::Y);
    assert!(
        ends.iter()
            .any(|e| (e[0] - image[0]).hypot(e[1] - image[1]) < 1e-9),
        "the arc ends at the image"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn at_angle_0_there_is_no_arc_and_p_rings_its_image() {
    let s = AxisAngleScene::default();
    let drawn = s.frame(W, H, 1.0).expect("a good viewport");
    let arc = drawn.iter().any(|d| {
        matches!((&d.shape, d.paint.stroke), (Shape::Polyline { .. }, Some((c, _, w))) if c == IMAGE_COLOR && w == 3.0)
    });
    assert!(!arc, "nothing swept at theta = 0");
    let radius = |color| {
        drawn.iter().find_map(|d| match (&d.shape, d.paint.fill) {
            (Shape::Circle { radius, .. }, Some((c, _))) if c == color => Some(*radius),
            _ => None,
        })
    };
    let (p, image) = (radius(POINT_COLOR), radius(IMAGE_COLOR));
    assert!(
        p > image,
        "p is drawn larger, as a ring around its image: {p:?} vs {image:?}"
    );
    let ip = drawn.iter().position(|d| {
        matches!(d.paint.fill, Some((c, _)) if c == IMAGE_COLOR)
            && matches!(d.shape, Shape::Circle { .. })
    });
    let pp = drawn.iter().position(|d| {
        matches!(d.paint.fill, Some((c, _)) if c == POINT_COLOR)
            && matches!(d.shape, Shape::Circle { .. })
    });
    assert!(ip > pp, "the image is drawn over p");
}

#[wasm_bindgen_test(unsupported = test)]
fn the_gizmo_is_drawn_in_front_of_the_scene_with_the_axis_handle_where_the_axis_points() {
    let s = scene(DVec3::new(0.2, 0.9, 0.4), 1.0);
    let drawn = s.frame(W, H, 1.0).expect("a good viewport");
    let g = gizmo(W, H);
    let view = s.camera.to_view(s.axis());
    let handle = [
        g.center[0] + g.radius * view.x,
        g.center[1] - g.radius * view.y,
    ];
    let handles: Vec<&Drawn> = drawn
        .iter()
        .filter(|d| matches!(&d.shape, Shape::Circle { center, .. } if (center[0] - handle[0]).hypot(center[1] - handle[1]) < 1e-9))
        .collect();
    assert_eq!(handles.len(), 1, "one handle at the axis");
    let deepest_scene = drawn
        .iter()
        .map(|d| d.depth)
        .filter(|d| *d > -100.0) // the 3D scene, without the labels laid over it
        .fold(f64::INFINITY, f64::min);
    assert!(
        handles[0].depth < deepest_scene,
        "the gizmo is in front of (drawn after) the 3D scene"
    );
}

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use super::*;
    use crate::common::browser::{js_get, js_numbers, js_object};
    use js_sys::Array;
    use quaternion_playground::bindings::AxisAngleScene;
    use wasm_bindgen::{JsCast, JsValue};
    use web_sys::CanvasRenderingContext2d;

    const CW: f64 = 320.0;
    const CH: f64 = 240.0;

    fn canvas() -> CanvasRenderingContext2d {
        crate::common::browser::canvas(CW as u32, CH as u32)
    }

    fn pixel(ctx: &CanvasRenderingContext2d, at: [f64; 2]) -> [u8; 3] {
        let data = ctx
            .get_image_data(at[0].floor(), at[1].floor(), 1.0, 1.0)
            .expect("pixels")
            .data();
        [data[0], data[1], data[2]]
    }

    fn near(what: &str, actual: [u8; 3], expected: [u8; 3], tol: f64) {
        let d = (0..3)
            .map(|i| (actual[i] as f64 - expected[i] as f64).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            d <= tol,
            "{what}: pixel {actual:?}, expected about {expected:?} (distance {d:.1})"
        );
    }

    #[wasm_bindgen_test]
    fn the_canvas_shows_p_magenta_its_image_cyan_and_the_yellow_axis_handle() {
        let ctx = canvas();
        let mut scene = AxisAngleScene::new(ctx.clone(), CW, CH, 1.0).expect("a good size");
        // 270deg about y takes p = (1, 0, 0) to (0, 0, 1): both in front of the cube.
        let patch = js_object(&[
            ("axis", js_numbers(&[0.0, 1.0, 0.0])),
            ("angle", JsValue::from_f64(1.5 * PI)),
        ]);
        let refused: Array = scene
            .set_state(patch.unchecked_ref())
            .expect("an object")
            .unchecked_into();
        assert_eq!(refused.length(), 0);
        scene.draw().expect("drawing works");
        let camera = Camera::default();
        let on_screen = |p: DVec3| {
            let q = camera.project(p, CW, CH);
            [q.x, q.y]
        };
        near("p", pixel(&ctx, on_screen(DVec3::X)), POINT_COLOR, 30.0);
        near(
            "q p q^-1",
            pixel(&ctx, on_screen(DVec3::Z)),
            IMAGE_COLOR,
            30.0,
        );
        let g = gizmo(CW, CH);
        let v = camera.to_view(DVec3::Y);
        let handle = [g.center[0] + g.radius * v.x, g.center[1] - g.radius * v.y];
        near(
            "the gizmo's axis handle",
            pixel(&ctx, handle),
            quaternion_playground::scene::ROTATION_AXIS_COLOR,
            30.0,
        );
        // Pressing the gizmo's centre points the axis at the camera.
        assert!(scene
            .point_axis_at(g.center[0], g.center[1])
            .expect("finite"));
        let state: JsValue = scene.state().into();
        let axis: Vec<f64> = Array::from(&js_get(&state, "axis"))
            .iter()
            .map(|v| v.as_f64().expect("a number"))
            .collect();
        let eye = camera_frame(&camera)[0];
        assert_all_close("axis after the press", &axis, &eye.to_array(), 1e-14);
    }

    #[wasm_bindgen_test]
    fn the_class_takes_and_gives_plain_objects_with_the_link_names() {
        let mut scene = AxisAngleScene::new(canvas(), CW, CH, 1.0).expect("a good size");
        let patch = js_object(&[
            ("axis", js_numbers(&[0.0, 0.0, 2.0])),
            ("angle", JsValue::from_f64(2.5 * PI)),
            ("point", JsValue::from_str("abc")),
        ]);
        let refused: Array = scene
            .set_state(patch.unchecked_ref())
            .expect("an object")
            .unchecked_into();
        assert_eq!(refused.length(), 1, "the point is not a list");
        assert_eq!(
            js_get(&refused.get(0), "name").as_string().as_deref(),
            Some("point")
        );
        let state: JsValue = scene.state().into();
        let axis = Array::from(&js_get(&state, "axis"));
        assert_eq!(axis.get(2).as_f64(), Some(2.0), "the axis as given");
        assert_eq!(
            js_get(&state, "angle").as_f64(),
            Some(2.5 * PI),
            "not wrapped"
        );
        let r: JsValue = scene.readouts().into();
        assert_eq!(js_get(&r, "secondTurn").as_bool(), Some(true));
        let q = Array::from(&js_get(&r, "q"));
        assert_close(
            "q w",
            q.get(0).as_f64().expect("a number"),
            -FRAC_1_SQRT_2,
            1e-15,
        );
        assert!(scene
            .set_state(JsValue::from_f64(3.0).unchecked_ref())
            .is_err());
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn c_and_s_are_the_cosine_and_sine_of_the_matrix_angle() {
    // theta = 90 degrees: c = cos theta = 0, s = sin theta = 1, the letters of the lecture's
    // axis-angle matrix, whose entry xy(1 - c) - zs is then -1 about z.
    let mut s = AxisAngleScene::default();
    let refused = s.set_state(AxisAnglePatch {
        axis: Some([0.0, 0.0, 1.0]),
        angle: Some(FRAC_PI_2),
        ..Default::default()
    });
    assert!(refused.is_empty());
    let r = s.readouts();
    assert_close("c", r.cos_angle, 0.0, 1e-16);
    assert_close("s", r.sin_angle, 1.0, 0.0);
    assert_close("M[0][1]", r.axis_angle_matrix[1], -1.0, 1e-16);
}
