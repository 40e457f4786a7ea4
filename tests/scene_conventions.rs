//! ConventionsScene (`conventions`): column vectors (`v' = R_q v`, the lecture) and row vectors
//! (`v' = v R_q^T`, the course library) give the same point; (w, x, y, z) versus glam's
//! (x, y, z, w); radians in the core; right-handedness in the picture; the scene contract (state
//! as given, refusals by name, named readouts). Natively, and in Chromium with the real pixels
//! of the scene class, driven through plain JS objects.

mod common;

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use common::contract::*;
use common::*;
use glam::{DMat4, DQuat, DVec3};
use quaternion_playground::matrix::{from_rows, to_rows};
use quaternion_playground::picture::Shape;
use quaternion_playground::quaternion::components;
use quaternion_playground::scene::Camera;
use quaternion_playground::scenes::conventions::*;
use quaternion_playground::scenes::Scene;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const W: f64 = 320.0;
const H: f64 = 240.0;

/// The upper-left 3x3 block of `m`, row by row as printed.
fn rows3(m: DMat4) -> Vec<f64> {
    let r = to_rows(m);
    (0..3).flat_map(|i| (0..3).map(move |j| r[i][j])).collect()
}

fn scene(axis: DVec3, angle: f64, v: DVec3) -> ConventionsScene {
    let mut s = ConventionsScene::default();
    s.set_axis(axis).expect("a nonzero axis");
    s.set_angle(angle).expect("a finite angle");
    s.set_vector(v).expect("a finite vector");
    s
}

#[wasm_bindgen_test(unsupported = test)]
fn column_vectors_and_row_vectors_give_the_same_v_prime_as_glam() {
    // Oracle: glam's own quaternion rotation, DQuat::from_axis_angle(unit axis, angle) * v.
    let mut rng = Rng::new(404);
    for _ in 0..200 {
        let (axis, angle, v) = (rng.direction(), rng.range(-7.0, 7.0), rng.vector());
        let s = scene(axis, angle, v);
        let expected = DQuat::from_axis_angle(axis, angle) * v;
        assert_vec3("R_q v (column vector)", s.column_image(), expected, 1e-12);
        assert_vec3("v R_q^T (row vector)", s.row_image(), expected, 1e-12);
        assert_vec3("q v q^-1", s.quaternion_image(), expected, 1e-12);
        assert!(
            s.difference() <= 1e-12,
            "the two conventions differ by {:e}",
            s.difference()
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_row_vector_matrix_is_the_transpose_of_the_lectures_r_q() {
    // Oracle: glam's DMat4::from_quat is R_q for column vectors; the row form is its transpose.
    let mut rng = Rng::new(405);
    for _ in 0..100 {
        let (axis, angle) = (rng.direction(), rng.range(-7.0, 7.0));
        let s = scene(axis, angle, DVec3::X);
        let glam_matrix = DMat4::from_quat(DQuat::from_axis_angle(axis, angle));
        assert_mat4(
            "R_q is glam's matrix",
            s.column_matrix(),
            glam_matrix,
            1e-14,
        );
        assert_mat4(
            "the row-vector matrix is R_q^T",
            s.row_matrix(),
            glam_matrix.transpose(),
            1e-14,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn ninety_degrees_about_z_takes_x_to_y_in_both_conventions() {
    // q = (cos 45, 0, 0, sin 45): w = z = 1/sqrt 2, so 2wz = 1, 2z^2 = 1 and the lecture's R_q is
    // | 1 - 2z^2   -2wz       0 |   | 0 -1 0 |
    // | 2wz        1 - 2z^2   0 | = | 1  0 0 |
    // | 0          0          1 |   | 0  0 1 |
    // R_q (1, 0, 0) is its first column (0, 1, 0); (1, 0, 0) R_q^T is the first row of R_q^T,
    // which is the same first column: (0, 1, 0).
    let s = scene(DVec3::Z, FRAC_PI_2, DVec3::X);
    assert_all_close(
        "R_q",
        &rows3(s.column_matrix()),
        &[0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        1e-15,
    );
    assert_all_close(
        "R_q^T",
        &rows3(s.row_matrix()),
        &[0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        1e-15,
    );
    assert_vec3("R_q x", s.column_image(), DVec3::Y, 1e-15);
    assert_vec3("x R_q^T", s.row_image(), DVec3::Y, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn ninety_degrees_about_x_takes_y_to_z_in_both_conventions() {
    // q = (cos 45, sin 45, 0, 0): w = x = 1/sqrt 2, 2wx = 1, 2x^2 = 1:
    // R_q = | 1 0  0 |     R_q (0, 1, 0) = second column = (0, 0, 1),
    //       | 0 0 -1 |     (0, 1, 0) R_q^T = second row of R_q^T = (0, 0, 1).
    //       | 0 1  0 |
    let s = scene(DVec3::X, FRAC_PI_2, DVec3::Y);
    assert_all_close(
        "R_q",
        &rows3(s.column_matrix()),
        &[1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0],
        1e-15,
    );
    assert_vec3("R_q y", s.column_image(), DVec3::Z, 1e-15);
    assert_vec3("y R_q^T", s.row_image(), DVec3::Z, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_row_vector_library_keeps_a_translation_in_the_last_row() {
    // v M with v = (1, 2, 3, 1) and M = identity with (5, 6, 7) in its last row:
    // each column c gives v_c + M[3][c], so (1 + 5, 2 + 6, 3 + 7) = (6, 8, 10). The column-vector
    // matrix of the same translation is the transpose, with (5, 6, 7) in its last column.
    let row_form = from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [5.0, 6.0, 7.0, 1.0],
    ]);
    let v = DVec3::new(1.0, 2.0, 3.0);
    let expected = DVec3::new(6.0, 8.0, 10.0);
    assert_vec3("v M", row_vector_times(v, row_form), expected, 0.0);
    assert_vec3(
        "M^T v",
        column_vector_times(row_form.transpose(), v),
        expected,
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_lecture_lists_w_first_and_glam_stores_it_last() {
    // The default rotation: 60 degrees about (1, 2, 2)/3, so cos 30 = sqrt(3)/2 and
    // sin 30 = 1/2: q = (sqrt(3)/2, 1/6, 1/3, 1/3) in the lecture's (w, x, y, z).
    let q = ConventionsScene::default().quaternion();
    let w = 3.0_f64.sqrt() / 2.0;
    assert_all_close(
        "(w, x, y, z)",
        &components(q),
        &[w, 1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0],
        1e-15,
    );
    assert_all_close(
        "glam's storage (x, y, z, w)",
        &q.to_array(),
        &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, w],
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn q_and_minus_q_give_the_same_matrix_and_the_same_v_prime() {
    // theta + 2 pi: (cos(theta/2 + pi), a sin(theta/2 + pi)) = -q, and R_q is quadratic in q.
    let v = DVec3::new(0.3, -1.2, 2.0);
    let s = scene(DVec3::new(1.0, 2.0, 2.0), 1.0, v);
    let t = scene(DVec3::new(1.0, 2.0, 2.0), 1.0 + TAU, v);
    assert_quat(
        "a full turn more is -q",
        t.quaternion(),
        -s.quaternion(),
        1e-15,
    );
    assert_mat4("same R_q", t.column_matrix(), s.column_matrix(), 1e-14);
    assert_mat4("same R_q^T", t.row_matrix(), s.row_matrix(), 1e-14);
    assert_vec3("same v'", t.row_image(), s.row_image(), 1e-14);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_core_takes_radians_so_90_is_not_a_quarter_turn() {
    // About z, x goes to (cos theta, sin theta, 0) with theta in radians.
    let quarter = scene(DVec3::Z, 90.0_f64.to_radians(), DVec3::X);
    assert_vec3("pi/2 radians", quarter.column_image(), DVec3::Y, 1e-15);
    let ninety = scene(DVec3::Z, 90.0, DVec3::X);
    assert_vec3(
        "90 radians",
        ninety.column_image(),
        DVec3::new(90.0_f64.cos(), 90.0_f64.sin(), 0.0),
        1e-13,
    );
    assert!((ninety.column_image() - DVec3::Y).length() > 0.1);
}

#[wasm_bindgen_test(unsupported = test)]
fn right_handed_x_cross_y_is_z_and_a_positive_angle_turns_x_towards_y() {
    assert_vec3("x cross y", DVec3::X.cross(DVec3::Y), DVec3::Z, 0.0);
    assert_vec3("y cross z", DVec3::Y.cross(DVec3::Z), DVec3::X, 0.0);
    assert_vec3("z cross x", DVec3::Z.cross(DVec3::X), DVec3::Y, 0.0);
    // A small positive turn about z moves x towards +y (counter-clockwise seen from +z).
    let s = scene(DVec3::Z, 0.1, DVec3::X);
    assert!(s.column_image().y > 0.09, "{:?}", s.column_image());
    let s = scene(DVec3::X, 0.1, DVec3::Y);
    assert!(s.column_image().z > 0.09, "y turns towards z about x");
}

/// Twice the signed area swept about `centre` by the projected curl, counter-clockwise positive
/// as seen on screen (screen y grows down, so y is flipped).
fn seen_area(points: &[DVec3], centre: DVec3, camera: &Camera) -> f64 {
    let c = camera.project(centre, W, H);
    let screen: Vec<_> = points
        .iter()
        .map(|p| camera.project(*p, W, H))
        .map(|p| (p.x - c.x, c.y - p.y))
        .collect();
    screen
        .windows(2)
        .map(|w| w[0].0 * w[1].1 - w[1].0 * w[0].1)
        .sum()
}

#[wasm_bindgen_test(unsupported = test)]
fn the_curled_arrow_turns_counter_clockwise_when_the_axis_points_at_the_viewer() {
    // Cameras on +z (yaw 0), on +x (a quarter yaw towards x) and on +y (looking straight down):
    // each axis points at its viewer, so a positive angle must look counter-clockwise, and the
    // opposite axis (pointing away) clockwise.
    let at = |yaw: f64, pitch: f64| Camera {
        yaw,
        pitch,
        ..default_camera()
    };
    for (axis, camera) in [
        (DVec3::Z, at(0.0, 0.0)),
        (DVec3::X, at(FRAC_PI_2, 0.0)),
        (DVec3::Y, at(0.0, FRAC_PI_2)),
    ] {
        let curl = positive_curl(axis, 40).expect("a nonzero axis");
        assert_eq!(curl.len(), 40);
        assert!(
            seen_area(&curl, axis * CURL_CENTRE, &camera) > 0.0,
            "about {axis:?}: not counter-clockwise"
        );
        let away = positive_curl(-axis, 40).expect("a nonzero axis");
        assert!(
            seen_area(&away, -axis * CURL_CENTRE, &camera) < 0.0,
            "about -{axis:?}: not clockwise"
        );
        for p in &curl {
            let radial = *p - axis * CURL_CENTRE;
            assert_close("curl radius", radial.length(), CURL_RADIUS, 1e-14);
            assert_close("curl plane", radial.dot(axis), 0.0, 1e-14);
        }
    }
    assert_eq!(positive_curl(DVec3::ZERO, 8), Err(MathError::ZeroAxis));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_default_camera_shows_x_right_y_up_and_z_towards_the_viewer() {
    let camera = default_camera();
    let o = camera.project(DVec3::ZERO, W, H);
    let x = camera.project(DVec3::X, W, H);
    let y = camera.project(DVec3::Y, W, H);
    let z = camera.project(DVec3::Z, W, H);
    assert!(x.x > o.x + 20.0, "x points right: {} vs {}", x.x, o.x);
    assert!(y.y < o.y - 20.0, "y points up (screen y grows down)");
    assert!(z.depth < o.depth - 0.5, "z points towards the viewer");
}

#[wasm_bindgen_test(unsupported = test)]
fn the_picture_is_sorted_far_to_near_and_labels_every_axis_and_vector() {
    let drawn = ConventionsScene::default().frame(W, H, 1.0);
    assert!(
        drawn.windows(2).all(|w| w[0].depth >= w[1].depth),
        "not sorted far to near"
    );
    let texts = texts(&drawn);
    for expected in [
        "x",
        "y",
        "z",
        "a",
        "+θ",
        "v",
        "v′",
        "right-handed: x × y = z",
    ] {
        assert!(
            texts.iter().any(|t| t == expected),
            "no label {expected:?} in {texts:?}"
        );
    }
    assert!(
        drawn
            .iter()
            .filter(|d| matches!(d.shape, Shape::Polygon { .. }))
            .count()
            >= 6,
        "arrowheads on x, y, z, a, the curl, v and v'"
    );
    // Everything but the caption lies inside the viewport.
    for d in &drawn {
        if let Shape::Polyline { points } | Shape::Polygon { points } = &d.shape {
            for p in points {
                assert!(
                    (0.0..=W).contains(&p[0]) && (0.0..=H).contains(&p[1]),
                    "{p:?} is off the canvas"
                );
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn a_vector_along_the_axis_is_its_own_image_and_one_label_says_so() {
    let s = scene(DVec3::new(0.0, 0.0, 2.0), 1.0, DVec3::new(0.0, 0.0, 1.0));
    assert_vec3("v along the axis stays", s.column_image(), DVec3::Z, 1e-15);
    let texts = texts(&s.frame(W, H, 1.0));
    assert!(texts.iter().any(|t| t == "v = v′"), "{texts:?}");
    assert!(!texts.iter().any(|t| t == "v′"), "{texts:?}");
}

#[wasm_bindgen_test(unsupported = test)]
fn a_long_vector_is_drawn_scaled_and_the_caption_says_so() {
    // |v| = 100 is drawn at the longest drawn length 1.7: a factor 0.017.
    let s = scene(DVec3::Z, 1.0, DVec3::new(100.0, 0.0, 0.0));
    assert_close("drawn scale", s.drawn_scale(), 0.017, 1e-15);
    let texts = texts(&s.frame(W, H, 1.0));
    assert!(
        texts.iter().any(|t| t == "v and v′ drawn at ×0.017 to fit"),
        "{texts:?}"
    );
    assert_close(
        "a vector of length 1 is drawn as it is",
        ConventionsScene::default().drawn_scale(),
        1.0,
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_input_keeps_the_last_good_state() {
    let mut s = scene(DVec3::X, 0.5, DVec3::new(1.0, 2.0, 3.0));
    let before = s;
    assert_eq!(s.set_axis(DVec3::ZERO), Err(MathError::ZeroAxis));
    assert!(matches!(
        s.set_axis(DVec3::new(f64::NAN, 0.0, 1.0)),
        Err(MathError::NotFinite { .. })
    ));
    assert!(matches!(
        s.set_angle(f64::INFINITY),
        Err(MathError::NotFinite { .. })
    ));
    assert!(s.set_vector(DVec3::new(0.0, f64::NAN, 0.0)).is_err());
    // Finite but so large that R_q v overflows to infinity.
    let huge = f64::MAX;
    assert!(s.set_vector(DVec3::new(huge, huge, huge)).is_err());
    assert!(s.camera.orbit(f64::NAN, 0.0).is_err());
    assert_eq!(s, before, "every bad input left the state alone");
    let rendered = s.frame(W, H, 1.0);
    assert!(!rendered.is_empty());
}

#[wasm_bindgen_test(unsupported = test)]
fn reset_returns_to_sixty_degrees_about_one_two_two() {
    let mut s = scene(DVec3::Y, 2.0, DVec3::ONE);
    s.camera.orbit(1.0, 0.3).expect("finite");
    // Reset applies the defaults.
    assert!(s.set_state(ConventionsScene::defaults().into()).is_empty());
    assert_eq!(s, ConventionsScene::default());
    assert_vec3("axis", s.axis(), DVec3::new(1.0, 2.0, 2.0) / 3.0, 1e-15);
    assert_close("angle", s.angle(), PI / 3.0, 1e-15);
    assert_vec3("v", s.vector(), DVec3::X, 0.0);
    // q_w = cos(theta/2) = cos 30 degrees = sqrt(3)/2.
    assert_close("w", s.quaternion().w, 3.0_f64.sqrt() / 2.0, 1e-15);
}

/// Every field changed from the defaults; the axis unnormalized and the angle past a whole
/// turn, as a student would type them.
fn given() -> ConventionsState {
    ConventionsState {
        axis: [0.0, -3.0, 4.0],
        angle: -7.5,
        vector: [0.25, -2.0, 1.5],
        camera: [2.5, -1.0],
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_state_comes_back_exactly_as_given() {
    contract_holds::<ConventionsScene>(given());
}

#[wasm_bindgen_test(unsupported = test)]
fn the_defaults_are_sixty_degrees_about_1_2_2_as_typed_and_v_on_x() {
    let d = ConventionsScene::defaults();
    assert_eq!(d.axis, [1.0, 2.0, 2.0], "the axis as a link writes it");
    assert_eq!(
        d.angle,
        std::f64::consts::FRAC_PI_3,
        "pi/3 correctly rounded"
    );
    assert_eq!(d.vector, [1.0, 0.0, 0.0]);
    assert_eq!(d.camera, default_camera().orbit_angles());
}

#[wasm_bindgen_test(unsupported = test)]
fn a_zero_axis_a_non_number_or_an_overflowing_v_is_refused_by_name() {
    let mut s = ConventionsScene::default();
    let zero = ConventionsPatch {
        axis: Some([0.0, 0.0, 0.0]),
        ..Default::default()
    };
    refuses(&mut s, zero, "axis", "no direction");
    let angle = ConventionsPatch {
        angle: Some(f64::NAN),
        ..Default::default()
    };
    refuses(&mut s, angle, "angle", "finite");
    let huge = ConventionsPatch {
        vector: Some([f64::MAX; 3]),
        ..Default::default()
    };
    refuses(&mut s, huge, "vector", "too large");
    let camera = ConventionsPatch {
        camera: Some([0.0, f64::INFINITY]),
        ..Default::default()
    };
    refuses(&mut s, camera, "camera", "finite");
}

#[wasm_bindgen_test(unsupported = test)]
fn one_bad_field_does_not_stop_the_others() {
    let mut s = ConventionsScene::default();
    let refused = s.set_state(ConventionsPatch {
        axis: Some([0.0, 0.0, 0.0]),
        vector: Some([0.0, 1.0, 0.0]),
        ..Default::default()
    });
    assert_eq!(refused.len(), 1);
    assert_eq!(s.state().vector, [0.0, 1.0, 0.0]);
    assert_eq!(s.state().axis, ConventionsScene::defaults().axis);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_readouts_of_90_degrees_about_0_0_2_take_x_to_y_both_ways() {
    // Given axis (0, 0, 2), angle pi/2, v = (1, 0, 0): a = (0, 0, 1),
    // q = (cos 45deg, a sin 45deg) = (1/sqrt 2, 0, 0, 1/sqrt 2).
    // R_q (lecture, 1 - 2(y^2 + z^2) etc. with x = y = 0, z = w = 1/sqrt 2): rows (0, -1, 0),
    // (1, 0, 0), (0, 0, 1); R_q v = (0, 1, 0). R_q^T has rows (0, 1, 0), (-1, 0, 0), (0, 0, 1),
    // and v R_q^T is v's row of R_q^T: (0, 1, 0). q v q^-1 = (0, 1, 0) too; |v| = 1 is within
    // the drawn lengths [0.5, 1.7], so the drawn scale is 1.
    let mut s = ConventionsScene::default();
    let refused = s.set_state(ConventionsPatch {
        axis: Some([0.0, 0.0, 2.0]),
        angle: Some(FRAC_PI_2),
        vector: Some([1.0, 0.0, 0.0]),
        ..Default::default()
    });
    assert!(refused.is_empty());
    assert_eq!(s.state().axis, [0.0, 0.0, 2.0], "the axis as given");
    let r = s.readouts();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert_all_close("q", &r.q, &[h, 0.0, 0.0, h], 1e-15);
    assert_close("angle", r.angle, FRAC_PI_2, 0.0);
    assert_all_close("a", &r.axis, &[0.0, 0.0, 1.0], 0.0);
    assert_all_close("v", &r.vector, &[1.0, 0.0, 0.0], 0.0);
    let y = [0.0, 1.0, 0.0];
    assert_all_close("R_q v", &r.column_image, &y, 1e-15);
    assert_all_close("v R_q^T", &r.row_image, &y, 1e-15);
    assert_all_close("q v q^-1", &r.quaternion_image, &y, 1e-15);
    let m = [
        0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    let mt = [
        0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    assert_all_close("R_q", &r.column_matrix, &m, 1e-15);
    assert_all_close("R_q^T", &r.row_matrix, &mt, 1e-15);
    assert!(r.difference <= 1e-15, "{:e}", r.difference);
    assert_close("drawn scale", r.drawn_scale, 1.0, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_records_declare_their_link_names_and_typescript_types() {
    let fields = declared_fields::<ConventionsState>();
    assert_eq!(
        fields,
        [
            "axis: [number, number, number]",
            "angle: number",
            "vector: [number, number, number]",
            "camera: [number, number]"
        ]
    );
    let readouts = declared_fields::<ConventionsReadouts>();
    assert!(readouts.contains(&"columnImage: [number, number, number]".to_string()));
    assert!(readouts.contains(&"drawnScale: number".to_string()));
}

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use super::*;
    use crate::common::browser::{canvas, pixel};
    use crate::common::browser::{js_get, js_object, to_numbers};
    use js_sys::Array;
    use quaternion_playground::bindings::ConventionsScene;
    use quaternion_playground::renderer::BACKGROUND;
    use wasm_bindgen::{JsCast, JsValue};

    fn numbers_js(values: &[f64]) -> JsValue {
        values
            .iter()
            .map(|v| JsValue::from_f64(*v))
            .collect::<Array>()
            .into()
    }

    /// Where the scene draws the world point `p` (its camera, origin moved down).
    fn on_screen(p: DVec3) -> (f64, f64) {
        let s = default_camera().project(p, W, H);
        (s.x, s.y + ORIGIN_DROP * W.min(H))
    }

    #[wasm_bindgen_test]
    fn the_scene_class_draws_the_axes_in_their_colours_and_refuses_the_zero_axis() {
        let ctx = canvas(W as u32, H as u32);
        let mut scene = ConventionsScene::new(ctx.clone(), W, H, 1.0)
            .map_err(|_| "new")
            .expect("a scene");
        // v along the axis (z), so nothing is drawn over the x and y axes' outer parts.
        let patch = js_object(&[
            ("axis", numbers_js(&[0.0, 0.0, 1.0])),
            ("vector", numbers_js(&[0.0, 0.0, 0.5])),
        ]);
        let refused: Array = scene
            .set_state(patch.unchecked_ref())
            .map_err(|_| "an object")
            .expect("ok")
            .unchecked_into();
        assert_eq!(refused.length(), 0);
        let zero = js_object(&[("axis", numbers_js(&[0.0, 0.0, 0.0]))]);
        let refused: Array = scene
            .set_state(zero.unchecked_ref())
            .map_err(|_| "an object")
            .expect("ok")
            .unchecked_into();
        assert_eq!(refused.length(), 1, "the zero axis");
        assert_eq!(
            js_get(&refused.get(0), "name").as_string().as_deref(),
            Some("axis")
        );
        scene.draw().map_err(|_| "draw").expect("drawing works");
        assert_eq!(pixel(&ctx, W - 3.0, H - 3.0), BACKGROUND);
        for (axis, channel) in [(DVec3::X, 0), (DVec3::Y, 1)] {
            let (x, y) = on_screen(axis * 1.35);
            let rgb = pixel(&ctx, x, y);
            let dominant = (0..3).max_by_key(|i| rgb[*i]).unwrap_or(9);
            assert_eq!(
                dominant, channel,
                "{axis:?} axis pixel at ({x:.0}, {y:.0}) is {rgb:?}"
            );
        }
        let state: JsValue = scene.state().into();
        assert_all_close(
            "the axis stayed z, as given",
            &to_numbers(js_get(&state, "axis").unchecked_into()),
            &[0.0, 0.0, 1.0],
            0.0,
        );
        let r: JsValue = scene.readouts().into();
        let m = to_numbers(js_get(&r, "rowMatrix").unchecked_into());
        let c = to_numbers(js_get(&r, "columnMatrix").unchecked_into());
        for r in 0..4 {
            for k in 0..4 {
                assert_close(
                    "rowMatrix is columnMatrix transposed",
                    m[4 * r + k],
                    c[4 * k + r],
                    0.0,
                );
            }
        }
    }
}
