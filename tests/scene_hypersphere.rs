//! The hypersphere scene (`hypersphere`), natively and in Chromium: the rule of multiplication
//! on the scene's readouts (m = e^{0.3 i}: left, right, the rotation), q and −q as inversion,
//! dragging q through the inverse projection, Play's sweep of t, a picture with only finite
//! coordinates for q = −1 ± 1e-12, and the scene contract (state as given, refusals by name).
//!
//! Expected values are derived by hand in the comments.

mod common;

use common::contract::*;
use common::*;
use glam::DVec3;
use quaternion_playground::picture::{Drawn, Shape, Viewport};
use quaternion_playground::scenes::hypersphere::*;
use quaternion_playground::scenes::Scene;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const VIEW: Viewport = Viewport {
    width: 640.0,
    height: 480.0,
    pixel_ratio: 1.0,
    emphasis: 1.0,
};

fn with(patch: HyperspherePatch) -> HypersphereScene {
    let mut s = HypersphereScene::default();
    let refused = s.set_state(patch);
    assert!(refused.is_empty(), "refused: {refused:?}");
    s
}

fn e03i() -> [f64; 4] {
    [0.3_f64.cos(), 0.3_f64.sin(), 0.0, 0.0]
}

#[wasm_bindgen_test(unsupported = test)]
fn multiplying_by_e_to_the_0_3_i_on_the_left_turns_j_towards_k() {
    // m j = cos 0.3 j + sin 0.3 ij = cos 0.3 j + sin 0.3 k; m 1 = m.
    let (c, s) = (0.3_f64.cos(), 0.3_f64.sin());
    let scene = with(HyperspherePatch {
        m: Some(e03i()),
        mode: Some("left".into()),
        t: Some(1.0),
        ..Default::default()
    });
    let images = scene.readouts().images;
    assert_all_close("m 1", &images[0..4], &[c, s, 0.0, 0.0], 1e-12);
    assert_all_close("m j", &images[8..12], &[0.0, 0.0, c, s], 1e-12);
}

#[wasm_bindgen_test(unsupported = test)]
fn multiplying_on_the_right_turns_j_away_from_k() {
    // j m = cos 0.3 j + sin 0.3 ji = cos 0.3 j - sin 0.3 k.
    let (c, s) = (0.3_f64.cos(), 0.3_f64.sin());
    let scene = with(HyperspherePatch {
        m: Some(e03i()),
        mode: Some("right".into()),
        t: Some(1.0),
        ..Default::default()
    });
    let images = scene.readouts().images;
    assert_all_close("j m", &images[8..12], &[0.0, 0.0, c, -s], 1e-12);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_rotation_keeps_1_and_i_and_turns_j_by_0_6() {
    // m p m* with m = e^{0.3 i}: the rotation by 0.6 about i.
    let scene = with(HyperspherePatch {
        m: Some(e03i()),
        mode: Some("rotation".into()),
        t: Some(1.0),
        ..Default::default()
    });
    let images = scene.readouts().images;
    assert_all_close("m 1 m*", &images[0..4], &[1.0, 0.0, 0.0, 0.0], 1e-12);
    assert_all_close("m i m*", &images[4..8], &[0.0, 1.0, 0.0, 0.0], 1e-12);
    assert_all_close(
        "m j m*",
        &images[8..12],
        &[0.0, 0.0, 0.6_f64.cos(), 0.6_f64.sin()],
        1e-12,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn half_of_m_is_applied_at_t_one_half() {
    // m = i = e^{(π/2) i}: m^(1/2) = e^{(π/4) i} = (cos 45°, sin 45°, 0, 0); on the left it
    // takes 1 there.
    let scene = with(HyperspherePatch {
        m: Some([0.0, 2.0, 0.0, 0.0]),
        t: Some(0.5),
        ..Default::default()
    });
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert_all_close("m^(1/2)", &scene.readouts().m_t, &[h, h, 0.0, 0.0], 1e-12);
    assert_all_close(
        "m^(1/2) 1",
        &scene.readouts().images[0..4],
        &[h, h, 0.0, 0.0],
        1e-12,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_readouts_give_s_of_q_tan_of_a_quarter_angle_and_minus_q_as_inversion() {
    // q = (1/2, 1/2, 1/2, 1/2): s = (1/2, 1/2, 1/2)/(3/2) = (1/3, 1/3, 1/3); θ = 120° about
    // (1, 1, 1)/√3, tan(30°) = 1/√3 = |s|; s(−q) = −s/|s|² = −(1, 1, 1).
    let r = HypersphereScene::default().readouts();
    let third = 1.0 / 3.0;
    assert_all_close("s(q)", &r.s.expect("finite"), &[third; 3], 1e-12);
    assert_close("θ", r.angle, 2.0 * std::f64::consts::PI / 3.0, 1e-12);
    assert_close("tan(θ/4)", r.tan_quarter, 1.0 / 3f64.sqrt(), 1e-12);
    assert_all_close("s(−q)", &r.s_neg.expect("finite"), &[-1.0; 3], 1e-12);
    // q = 1: s = 0 and −1 is at infinity (null).
    let r = with(HyperspherePatch {
        q: Some([3.0, 0.0, 0.0, 0.0]),
        ..Default::default()
    })
    .readouts();
    assert_eq!(r.s, Some([0.0; 3]));
    assert_eq!(r.s_neg, None);
}

fn all_finite(drawn: &[Drawn]) -> bool {
    drawn.iter().all(|d| {
        d.depth.is_finite()
            && match &d.shape {
                Shape::Polygon { points } | Shape::Polyline { points } => {
                    points.iter().all(|p| p[0].is_finite() && p[1].is_finite())
                }
                Shape::Circle { center, radius } => {
                    center[0].is_finite() && center[1].is_finite() && radius.is_finite()
                }
                Shape::Arc { center, radius, .. } => {
                    center[0].is_finite() && center[1].is_finite() && radius.is_finite()
                }
                Shape::Text { at, .. } => at[0].is_finite() && at[1].is_finite(),
            }
    })
}

#[wasm_bindgen_test(unsupported = test)]
fn no_nan_or_infinite_coordinate_for_q_near_minus_one() {
    // Every option on, every action, q = −1 ± 1e-12 in each component and m = −1 ± 1e-12 too.
    for q in [
        [-1.0, 1e-12, 0.0, 0.0],
        [-1.0, -1e-12, 1e-12, 0.0],
        [-1.0 + 1e-12, 0.0, 0.0, -1e-12],
        [-1.0 - 1e-12, 0.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0, 0.0],
    ] {
        for mode in ["left", "right", "rotation"] {
            for t in [0.0, 0.5, 1.0] {
                let s = with(HyperspherePatch {
                    q: Some(q),
                    m: Some([-1.0, 1e-12, 0.0, 0.0]),
                    mode: Some(mode.into()),
                    t: Some(t),
                    sphere_ijk: Some(true),
                    sphere_1ij: Some(true),
                    sphere_1ik: Some(true),
                    sphere_1jk: Some(true),
                    paths: Some(true),
                    fibres: Some(true),
                    start: Some([1.0, 0.0, 0.0, 6.3]),
                    ..Default::default()
                });
                let drawn = s.frame(&VIEW).expect("a picture");
                assert!(drawn.len() > 20, "something is drawn");
                assert!(
                    all_finite(&drawn),
                    "a NaN or infinite coordinate for q = {q:?}, {mode}, t = {t}"
                );
                let r = s.readouts();
                let numbers = [
                    &r.q[..],
                    &r.m[..],
                    &r.m_t[..],
                    &r.product[..],
                    &r.images[..],
                ]
                .concat();
                assert!(numbers.iter().all(|v| v.is_finite()), "finite readouts");
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn dragging_q_goes_through_the_inverse_projection() {
    let mut s = HypersphereScene::default();
    let [x, y, _] = s
        .q_on_screen(VIEW.width, VIEW.height)
        .expect("on the picture");
    assert!(s.pick(x, y, VIEW.width, VIEW.height, 1.0));
    assert!(!s.pick(x + 40.0, y, VIEW.width, VIEW.height, 1.0));
    // Dragging to where q already is leaves q in place (to rounding).
    let before = s.q();
    assert!(s.drag_to(x, y, VIEW.width, VIEW.height).expect("finite"));
    assert_quat("q after a drag to itself", s.q(), before, 1e-12);
    // Dragging 30 px right: q's dot follows the pointer, and q stays a unit quaternion.
    assert!(s
        .drag_to(x + 30.0, y, VIEW.width, VIEW.height)
        .expect("finite"));
    let [x2, y2, _] = s
        .q_on_screen(VIEW.width, VIEW.height)
        .expect("on the picture");
    assert_close("dot x", x2, x + 30.0, 1e-9);
    assert_close("dot y", y2, y, 1e-9);
    assert_close(
        "|q|",
        DVec3::from_slice(&s.state().q[1..]).length_squared() + s.state().q[0].powi(2),
        1.0,
        1e-12,
    );
    // A nudge moves it the same way.
    assert!(s.nudge(0.0, 10.0, VIEW.width, VIEW.height).expect("finite"));
    let [_, y3, _] = s
        .q_on_screen(VIEW.width, VIEW.height)
        .expect("on the picture");
    assert_close("dot y after a nudge", y3, y + 10.0, 1e-9);
    assert!(s.drag_to(f64::NAN, 0.0, VIEW.width, VIEW.height).is_err());
}

#[wasm_bindgen_test(unsupported = test)]
fn play_sweeps_t_from_0_to_1_in_4_seconds_and_back() {
    let mut s = HypersphereScene::default();
    s.advance(2.0).expect("finite");
    assert_close("t after 2 s", s.readouts().t, 0.5, 1e-12);
    s.advance(3.0).expect("finite");
    assert_close("t after 5 s (back from 1)", s.readouts().t, 0.75, 1e-12);
    assert!(s.advance(f64::NAN).is_err());
    let mut paused = with(HyperspherePatch {
        play: Some(false),
        ..Default::default()
    });
    paused.advance(1.0).expect("finite");
    assert_eq!(paused.readouts().t, 0.0);
}

fn given() -> HypersphereState {
    HypersphereState {
        q: [1.0, 2.0, -3.0, 0.5],
        m: [0.0, 0.0, 3.0, 0.0],
        mode: "rotation".into(),
        t: 0.25,
        sphere_ijk: false,
        sphere_1ij: true,
        sphere_1ik: true,
        sphere_1jk: true,
        circle: false,
        paths: true,
        fibres: true,
        start: [0.0, 1.0, 0.0, 0.5],
        end: [0.0, 0.0, 2.0, 7.0],
        camera: [1.0, -0.3],
        play: false,
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_scene_contract_holds() {
    let g = given();
    assert!(g.q != HypersphereScene::defaults().q);
    contract_holds::<HypersphereScene>(g);
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_values_are_refused_by_name_and_the_value_before_stays() {
    let mut s = HypersphereScene::default();
    refuses(
        &mut s,
        HyperspherePatch {
            q: Some([0.0; 4]),
            ..Default::default()
        },
        "q",
        "zero quaternion",
    );
    refuses(
        &mut s,
        HyperspherePatch {
            m: Some([f64::NAN, 0.0, 0.0, 0.0]),
            ..Default::default()
        },
        "m",
        "finite",
    );
    refuses(
        &mut s,
        HyperspherePatch {
            mode: Some("up".into()),
            ..Default::default()
        },
        "mode",
        "left, right, rotation",
    );
    refuses(
        &mut s,
        HyperspherePatch {
            t: Some(1.5),
            ..Default::default()
        },
        "t",
        "between 0 and 1",
    );
    refuses(
        &mut s,
        HyperspherePatch {
            start: Some([0.0, 0.0, 0.0, 1.0]),
            ..Default::default()
        },
        "start",
        "no direction",
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_paths_start_and_end_are_the_slerp_scenes() {
    let slerp = quaternion_playground::scenes::slerp::SlerpScene::defaults();
    let own = HypersphereScene::defaults();
    assert_eq!((own.start, own.end), (slerp.start, slerp.end));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_axes_are_a_kept_layer_and_the_layers_are_the_whole_frame() {
    use quaternion_playground::picture::flatten;
    let mut s = HypersphereScene::default();
    s.advance(0.7).expect("finite");
    let layers = s.layers(&VIEW, &|_, _| false).expect("a picture");
    assert_eq!(layers.len(), 2);
    assert!(
        layers[0].key.is_some() && layers[1].key.is_none(),
        "kept, then live"
    );
    assert_eq!(flatten(layers), s.frame(&VIEW).expect("a picture"));
    // A renderer that still has the axes gets no shapes for them.
    let layers = s.layers(&VIEW, &|i, _| i == 0).expect("a picture");
    assert!(layers[0].drawn.is_empty());
    // Play moves t, not the camera: the key stays; an orbit changes it.
    let key = s.still_key();
    s.advance(0.5).expect("finite");
    assert_eq!(s.still_key(), key);
    s.camera.orbit(0.1, 0.0).expect("finite");
    assert_ne!(s.still_key(), key);
}
