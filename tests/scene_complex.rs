//! The complex-numbers scene (`complex`): the lecture's four operations and the conjugate on two points of
//! the complex plane, multiplication as rotation (the lengths multiply, the angles add), the
//! quarter turn by i, the undefined quotient by 0, dragging and the keyboard, and the shapes of
//! a frame; the scene contract (the state as given, refusals, named readouts); in Chromium also
//! the real pixels of the scene class, driven through plain JS objects.
//!
//! Expected values are derived by hand from the lecture's formulas (each derivation is written
//! beside it) or come from glam's `DVec2` as an independent oracle (`a.rotate(b)` is the complex
//! product, `to_angle` the argument).

mod common;

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use common::*;
use glam::DVec2;
use quaternion_playground::complex::Complex;
use quaternion_playground::picture::Shape;
use quaternion_playground::scenes::complex::*;
use quaternion_playground::scenes::Scene;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// The page's presets (web/scenes/complex.js), as patches.
fn preset(name: &str) -> ComplexPatch {
    let only_product = |z1: [f64; 2], z2: [f64; 2]| ComplexPatch {
        z1: Some(z1),
        z2: Some(z2),
        sum: Some(false),
        difference: Some(false),
        product: Some(true),
        quotient: Some(false),
        conjugate: Some(false),
        ..Default::default()
    };
    let all = |z1: Option<[f64; 2]>, z2: [f64; 2]| ComplexPatch {
        z1,
        z2: Some(z2),
        sum: Some(true),
        difference: Some(true),
        product: Some(true),
        quotient: Some(true),
        conjugate: Some(true),
        ..Default::default()
    };
    match name {
        "i-times-i" => only_product([0.0, 1.0], [0.0, 1.0]),
        "textbook-product" => all(Some([1.0, 2.0]), [3.0, 4.0]),
        "unit-rotation" => only_product([2.0, 0.5], [(PI / 3.0).cos(), (PI / 3.0).sin()]),
        "zero-divisor" => all(None, [0.0, 0.0]),
        _ => panic!("no preset {name}"),
    }
}

#[track_caller]
fn apply(scene: &mut ComplexScene, patch: ComplexPatch) {
    let refused = scene.set_state(patch);
    assert!(refused.is_empty(), "{refused:?}");
}

const W: f64 = 400.0;
const H: f64 = 300.0;

#[track_caller]
fn assert_complex(what: &str, actual: Complex, expected: [f64; 2], tol: f64) {
    assert_all_close(what, &[actual.re, actual.im], &expected, tol);
}

/// `(start, end)` of every arc drawn, as the sweep in plane angles (counter-clockwise
/// positive) and the radius.
fn arcs(scene: &ComplexScene) -> Vec<(f64, f64)> {
    scene
        .frame(W, H, 1.0)
        .expect("a valid viewport")
        .into_iter()
        .filter_map(|d| match d.shape {
            // Screen angles are the negated plane angles (y points down).
            Shape::Arc {
                start, end, radius, ..
            } => Some((start - end, radius)),
            _ => None,
        })
        .collect()
}

/// The angle from `a` to `b`, reduced to (-pi, pi].
fn angle_between(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(TAU);
    if d > PI {
        d - TAU
    } else {
        d
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn sum_difference_product_quotient_and_conjugate_follow_the_lecture_formulas() {
    // The start: z1 = a + bi = 2 + i, z2 = c + di = -1 + i.
    let r = ComplexScene::new().values();
    assert_complex("z1", r.z1, [2.0, 1.0], 0.0);
    assert_complex("z2", r.z2, [-1.0, 1.0], 0.0);
    // (a + c) + (b + d)i = (2 - 1) + (1 + 1)i = 1 + 2i
    assert_complex("z1 + z2", r.sum, [1.0, 2.0], 1e-15);
    // (a - c) + (b - d)i = (2 + 1) + (1 - 1)i = 3 + 0i
    assert_complex("z1 - z2", r.difference, [3.0, 0.0], 1e-15);
    // (ac - bd) + (ad + bc)i = (-2 - 1) + (2 - 1)i = -3 + i
    assert_complex("z1 z2", r.product, [-3.0, 1.0], 1e-15);
    // (ac + bd)/(c^2 + d^2) + (bc - ad)/(c^2 + d^2) i = (-2 + 1)/2 + (-1 - 2)/2 i = -0.5 - 1.5i
    let q = r.quotient.expect("z2 is not 0");
    assert_complex("z1 / z2", q, [-0.5, -1.5], 1e-15);
    // z1* = a - bi = 2 - i
    assert_complex("z1*", r.conjugate, [2.0, -1.0], 0.0);
    // The formula's terms: ac = -2, bd = 1, ad = 2, bc = -1, c^2 + d^2 = 2, ac + bd = -1,
    // bc - ad = -3.
    assert_all_close(
        "terms",
        &r.terms,
        &[-2.0, 1.0, 2.0, -1.0, 2.0, -1.0, -3.0],
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_textbook_product_one_plus_two_i_times_three_plus_four_i_is_minus_five_plus_ten_i() {
    let mut scene = ComplexScene::new();
    apply(&mut scene, preset("textbook-product"));
    let r = scene.values();
    // (1 + 2i)(3 + 4i) = (3 - 8) + (4 + 6)i = -5 + 10i
    assert_complex("(1 + 2i)(3 + 4i)", r.product, [-5.0, 10.0], 0.0);
    // (3 + 8)/25 + (6 - 4)/25 i = 0.44 + 0.08i
    let q = r.quotient.expect("3 + 4i is not 0");
    assert_complex("(1 + 2i) / (3 + 4i)", q, [0.44, 0.08], 1e-15);
    // |1 + 2i| |3 + 4i| = sqrt(5) 5 = sqrt(125) = |-5 + 10i|
    assert_close("r1 r2", r.r1_r2, 125f64.sqrt(), 1e-13);
    assert_close("|z1 z2|", r.polar_product.0, 125f64.sqrt(), 1e-13);
}

#[wasm_bindgen_test(unsupported = test)]
fn i_times_i_is_minus_one() {
    let mut scene = ComplexScene::new();
    apply(&mut scene, preset("i-times-i"));
    let r = scene.values();
    // i^2 = (0, 1)(0, 1) = (0 - 1, 0 + 0) = (-1, 0) = -1
    assert_complex("i i", r.product, [-1.0, 0.0], 0.0);
    assert_complex("i^2", r.i_squared, [-1.0, 0.0], 0.0);
    // Angles: pi/2 + pi/2 = pi, the angle of -1.
    assert_close("theta1 + theta2", r.theta_sum, PI, 1e-15);
    assert_close("arg(i i)", r.polar_product.1, PI, 1e-15);
    assert!(
        scene.shown(Operation::Product) && !scene.shown(Operation::Sum),
        "the preset shows only the product"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn multiplying_z1_by_i_turns_it_a_quarter_turn_and_twice_a_half_turn() {
    let mut scene = ComplexScene::new();
    scene.multiply_z1_by_i().expect("a quarter turn");
    // (2 + i) i = 2i + i^2 = -1 + 2i: turned by 90 degrees, length sqrt(5) kept.
    let r = scene.values();
    assert_complex("(2 + i) i", r.z1, [-1.0, 2.0], 0.0);
    assert_close(
        "turned by pi/2",
        angle_between(DVec2::new(2.0, 1.0).to_angle(), r.polar1.1),
        FRAC_PI_2,
        1e-15,
    );
    assert_close("length kept", r.polar1.0, 5f64.sqrt(), 1e-15);
    scene.multiply_z1_by_i().expect("another quarter turn");
    // (-1 + 2i) i = -i + 2i^2 = -2 - i = -(2 + i): i^2 = -1 is a half turn.
    let r = scene.values();
    assert_complex("(2 + i) i^2", r.z1, [-2.0, -1.0], 0.0);
    assert_eq!(r.turns, 2);
    assert_complex("i^2", r.i_power, [-1.0, 0.0], 0.0);
    assert_close("the turn", r.turn_angle, PI, 1e-15);
    let before = scene.before_turns().expect("z1 before the turns");
    assert_complex("z1 before", before, [2.0, 1.0], 0.0);
    assert!(
        texts(&scene.frame(W, H, 1.0).expect("a valid viewport"))
            .iter()
            .any(|t| t == "×i²"),
        "the turn arc is labelled ×i²"
    );
    // Setting z1 starts afresh.
    scene.set(Point::Z1, 1.0, 0.0).expect("a finite point");
    assert_eq!(scene.values().turns, 0);
    assert_eq!(scene.before_turns(), None);
}

#[wasm_bindgen_test(unsupported = test)]
fn in_polar_form_the_lengths_multiply_and_the_angles_add() {
    let mut rng = Rng::new(0xC0FFEE);
    let mut scene = ComplexScene::new();
    for _ in 0..SWEEP {
        let (a, b, c, d) = (
            rng.range(-5.0, 5.0),
            rng.range(-5.0, 5.0),
            rng.range(-5.0, 5.0),
            rng.range(-5.0, 5.0),
        );
        scene.set(Point::Z1, a, b).expect("finite");
        scene.set(Point::Z2, c, d).expect("finite");
        let r = scene.values();
        // glam's rotate is (ac - bd, bc + ad): the complex product, computed independently.
        let oracle = DVec2::new(a, b).rotate(DVec2::new(c, d));
        assert_complex("z1 z2 against glam", r.product, [oracle.x, oracle.y], 1e-13);
        let length = oracle.length();
        assert_close("r1 r2 = |z1 z2|", r.r1_r2, length, 1e-13 * length.max(1.0));
        assert_close(
            "|z1 z2|",
            r.polar_product.0,
            length,
            1e-13 * length.max(1.0),
        );
        // theta1 + theta2 is the product's angle up to a whole turn.
        let t1 = DVec2::new(a, b).to_angle();
        let t2 = DVec2::new(c, d).to_angle();
        assert_close("theta1 + theta2", r.theta_sum, t1 + t2, 1e-14);
        assert_close(
            "theta1 + theta2 = arg(z1 z2) mod 2 pi",
            angle_between(oracle.to_angle(), r.theta_sum),
            0.0,
            1e-12,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn a_unit_complex_number_turns_z1_without_changing_its_length() {
    let mut scene = ComplexScene::new();
    apply(&mut scene, preset("unit-rotation"));
    let r = scene.values();
    // z2 = cos 60deg + i sin 60deg = 1/2 + (sqrt 3 / 2) i, length 1.
    assert_complex("z2", r.z2, [0.5, 3f64.sqrt() / 2.0], 1e-15);
    assert_close("r2", r.polar2.0, 1.0, 1e-15);
    // (2 + 0.5i)(1/2 + (sqrt 3/2) i) = (1 - sqrt 3/4) + (sqrt 3 + 1/4) i
    let s3 = 3f64.sqrt();
    assert_complex("z1 z2", r.product, [1.0 - s3 / 4.0, s3 + 0.25], 1e-15);
    assert_close("|z1 z2| = |z1|", r.polar_product.0, 4.25f64.sqrt(), 1e-15);
    assert_close(
        "turned by 60 degrees",
        angle_between(r.polar1.1, r.polar_product.1),
        PI / 3.0,
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn dividing_by_zero_is_undefined_with_the_cores_message_and_the_other_results_still_show() {
    let mut scene = ComplexScene::new();
    apply(&mut scene, preset("zero-divisor"));
    let r = scene.values();
    assert_complex("z2", r.z2, [0.0, 0.0], 0.0);
    assert_eq!(r.quotient, Err(MathError::ZeroComplexDivisor));
    let message = r.quotient.clone().expect_err("undefined").to_string();
    assert!(
        message.contains("cannot divide by the complex number 0"),
        "{message}"
    );
    // z1 + 0 = z1 - 0 = z1, z1 0 = 0.
    assert_complex("z1 + 0", r.sum, [2.0, 1.0], 0.0);
    assert_complex("z1 - 0", r.difference, [2.0, 1.0], 0.0);
    assert_complex("z1 0", r.product, [0.0, 0.0], 0.0);
    let shown = texts(&scene.frame(W, H, 1.0).expect("a valid viewport"));
    assert!(
        shown.iter().any(|t| t == "z1/z2 undefined: z2 = 0"),
        "the canvas says the quotient is undefined: {shown:?}"
    );
    assert!(!shown.iter().any(|t| t == "z1/z2"), "no quotient arrow");
    for label in ["z1+z2", "z1−z2", "z1·z2", "z1*"] {
        assert!(shown.iter().any(|t| t == label), "{label} still drawn");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn z_times_its_conjugate_is_the_real_number_a_squared_plus_b_squared() {
    let mut scene = ComplexScene::new();
    // (2 + i)(2 - i) = 4 - 2i + 2i - i^2 = 4 + 1 = 5
    let r = scene.values();
    assert_complex("z1 z1*", r.z1_z1_conjugate, [5.0, 0.0], 1e-15);
    assert_close("|z1|^2", r.abs1_squared, 5.0, 1e-14);
    // (3 - 4i)(3 + 4i) = 9 + 16 = 25
    scene.set(Point::Z1, 3.0, -4.0).expect("finite");
    let r = scene.values();
    assert_complex("z1 z1*", r.z1_z1_conjugate, [25.0, 0.0], 0.0);
    assert_close("|z1|^2", r.abs1_squared, 25.0, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_input_is_refused_and_the_last_good_state_stays() {
    let mut scene = ComplexScene::new();
    let good = scene.clone();
    for (re, im) in [
        (f64::NAN, 0.0),
        (0.0, f64::INFINITY),
        (f64::NEG_INFINITY, 1.0),
    ] {
        let err = scene.set(Point::Z1, re, im).expect_err("not finite");
        assert!(matches!(err, MathError::NotFinite { .. }), "{err:?}");
        assert_eq!(scene, good, "the state after {re} + {im}i");
    }
    // |z1|^2 = 1e400 overflows: refused.
    let err = scene.set(Point::Z1, 1e200, 0.0).expect_err("too large");
    assert!(err.to_string().contains("finite"), "{err}");
    assert_eq!(scene, good);
    // z2 = 1e300: the quotient formula's c^2 + d^2 = 1e600 overflows: refused.
    assert!(scene.set(Point::Z2, 1e300, 0.0).is_err());
    assert_eq!(scene, good);
    // z2 = 1e150 is fine with z1 = 2 + i (c^2 = 1e300), but then z1 = 1e160 makes the
    // product 1e310.
    scene.set(Point::Z2, 1e150, 0.0).expect("finite results");
    let before = scene.clone();
    let err = scene
        .set(Point::Z1, 1e160, 0.0)
        .expect_err("product overflows");
    assert!(err.to_string().contains("product"), "{err}");
    assert_eq!(scene, before);
    assert!(scene.drag_to(Point::Z1, f64::NAN, 1.0, W, H).is_err());
    assert!(scene.nudge(f64::INFINITY, 0.0).is_err());
    assert!(scene.drag_to(Point::Z1, 1.0, 1.0, 0.0, H).is_err());
    assert_eq!(scene, before);
    assert!(scene.frame(W, f64::NAN, 1.0).is_err());
    assert!(scene.frame(W, H, 0.0).is_err());
}

#[wasm_bindgen_test(unsupported = test)]
fn the_screen_and_the_plane_agree_and_a_drag_puts_the_point_under_the_pointer() {
    let mut scene = ComplexScene::new();
    // The farthest shown point is -3 + i or 3 + 0i: 1.25 * 3 = 3.75, so the view reaches 4
    // units from the centre to the nearer edge: 0.5 * 300 / 4 = 37.5 pixels per unit.
    assert_close("extent", scene.extent(), 4.0, 0.0);
    assert_close("scale", scene.scale(W, H), 37.5, 0.0);
    assert_close("grid step", scene.grid_step(), 1.0, 0.0);
    // 2 + i is 2 units right of and 1 unit above the centre (200, 150).
    let p = scene.to_screen(Complex::new(2.0, 1.0), W, H);
    assert_all_close("z1 on screen", &p, &[275.0, 112.5], 0.0);
    let z = scene.to_plane(p[0], p[1], W, H);
    assert_complex("back to the plane", z, [2.0, 1.0], 0.0);
    // The pointer at 1.23 - 0.5i lands on the snap grid of 0.1: 1.2 - 0.5i.
    let (x, y) = (200.0 + 37.5 * 1.23, 150.0 + 37.5 * 0.5);
    scene.select(Point::Z1);
    scene.drag_to(Point::Z2, x, y, W, H).expect("a drag");
    assert_complex("z2 under the pointer", scene.z(Point::Z2), [1.2, -0.5], 0.0);
    assert_eq!(scene.selected(), Point::Z2, "dragging selects");
    assert_close("the view stays during a drag", scene.extent(), 4.0, 0.0);
    // A pointer outside the canvas is clamped to its edge: x = 400 is 200 / 37.5 = 5.33 units.
    scene.drag_to(Point::Z2, 1e6, 150.0, W, H).expect("a drag");
    assert_complex("clamped", scene.z(Point::Z2), [5.3, 0.0], 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn pick_finds_the_point_under_the_pointer_and_nothing_far_away() {
    let scene = ComplexScene::new();
    // z1 = 2 + i at (275, 112.5), z2 = -1 + i at (162.5, 112.5) (see the test above).
    assert_eq!(scene.pick(280.0, 109.5, W, H, 1.0), Some(Point::Z1));
    assert_eq!(scene.pick(160.0, 118.0, W, H, 1.0), Some(Point::Z2));
    assert_eq!(scene.pick(10.0, 10.0, W, H, 1.0), None);
    // 30 pixels away is out of reach normally (22) but within reach at emphasis 1.7 (37.4).
    assert_eq!(scene.pick(305.0, 112.5, W, H, 1.0), None);
    assert_eq!(scene.pick(305.0, 112.5, W, H, 1.7), Some(Point::Z1));
}

#[wasm_bindgen_test(unsupported = test)]
fn arrow_keys_nudge_the_selected_point_by_a_tenth_of_the_grid_step() {
    let mut scene = ComplexScene::new();
    scene.select(Point::Z2);
    // The grid step is 1, so a key moves 0.1: -1 + i -> -0.9 + i.
    scene.nudge(1.0, 0.0).expect("a step right");
    assert_complex("one step right", scene.z(Point::Z2), [-0.9, 1.0], 0.0);
    // Shift + down: ten steps, 1 unit: -0.9 + 0i.
    scene.nudge(0.0, -10.0).expect("ten steps down");
    assert_complex("ten steps down", scene.z(Point::Z2), [-0.9, 0.0], 0.0);
    assert_complex("z1 did not move", scene.z(Point::Z1), [2.0, 1.0], 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_frame_has_the_axes_the_unit_circle_and_a_labelled_arrow_for_each_shown_result() {
    let mut scene = ComplexScene::new();
    let drawn = scene.frame(W, H, 1.0).expect("a frame");
    assert!(
        drawn.windows(2).all(|w| w[0].depth >= w[1].depth),
        "sorted far to near"
    );
    // The unit circle: radius 1 unit = 37.5 pixels about the centre.
    assert!(
        drawn
            .iter()
            .any(|d| matches!(d.shape, Shape::Circle { center, radius }
            if center == [200.0, 150.0] && radius == 37.5)),
        "the unit circle"
    );
    let shown = texts(&scene.frame(W, H, 1.0).expect("a valid viewport"));
    for label in [
        "Re", "Im", "|z| = 1", "z1", "z2", "z1+z2", "z1−z2", "z1·z2", "z1/z2", "z1*", "θ1", "θ2",
        "θ1+θ2", "i", "−i", "1", "−1",
    ] {
        assert!(
            shown.iter().any(|t| t == label),
            "{label:?} missing from {shown:?}"
        );
    }
    scene.set_shown(Operation::Sum, false);
    scene.set_shown(Operation::Product, false);
    let shown = texts(&scene.frame(W, H, 1.0).expect("a valid viewport"));
    for hidden in ["z1+z2", "z1·z2", "θ1+θ2"] {
        assert!(!shown.iter().any(|t| t == hidden), "{hidden} is hidden");
    }
    assert!(arcs(&scene).is_empty(), "no angle arcs without the product");
}

#[wasm_bindgen_test(unsupported = test)]
fn the_product_arcs_sweep_theta1_theta2_and_their_sum_at_different_radii() {
    let scene = ComplexScene::new();
    let t1 = DVec2::new(2.0, 1.0).to_angle();
    let t2 = DVec2::new(-1.0, 1.0).to_angle(); // 3 pi / 4
    let found = arcs(&scene);
    assert_eq!(found.len(), 3, "{found:?}");
    let sweeps: Vec<f64> = found.iter().map(|a| a.0).collect();
    assert_all_close("sweeps", &sweeps, &[t1, t2, t1 + t2], 1e-15);
    let radii: Vec<f64> = found.iter().map(|a| a.1).collect();
    assert!(
        radii[0] + 10.0 <= radii[1] && radii[1] + 10.0 <= radii[2],
        "growing radii, 10 pixels apart: {radii:?}"
    );
    // The pure helper: about halfway along each arrow, spread when they are alike.
    let (r1, r2, r3) = arc_radii(60.0, 60.0, 60.0, 1.0);
    assert_all_close(
        "radii of equal arrows",
        &[r1, r2, r3],
        &[30.0, 40.0, 50.0],
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn fit_view_keeps_z1_z2_and_every_shown_result_on_the_canvas() {
    let mut scene = ComplexScene::new();
    apply(&mut scene, preset("textbook-product"));
    // The farthest point is -5 + 10i: 1.25 * 10 = 12.5, so the view reaches 15.
    assert_close("extent", scene.extent(), 15.0, 0.0);
    let r = scene.values();
    let quotient = r.quotient.clone().expect("defined");
    for z in [
        r.z1,
        r.z2,
        r.sum,
        r.difference,
        r.product,
        quotient,
        r.conjugate,
    ] {
        let p = scene.to_screen(z, W, H);
        assert!(
            (0.0..=W).contains(&p[0]) && (0.0..=H).contains(&p[1]),
            "{z:?} at {p:?} is on the canvas"
        );
    }
    // Without the product the farthest is 4 + 6i: 7.5, so 8.
    scene.set_shown(Operation::Product, false);
    assert_close("extent without the product", scene.extent(), 8.0, 0.0);
    // Small numbers still show the unit circle: at least 1.5.
    scene.set(Point::Z1, 0.01, 0.0).expect("finite");
    scene.set(Point::Z2, 0.0, 0.01).expect("finite");
    assert_close("the smallest view", scene.extent(), MIN_EXTENT, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_presets_are_patches_and_reset_restores_the_start() {
    for operation in Operation::ALL {
        assert_eq!(Operation::parse(operation.name()), Some(operation));
    }
    let mut scene = ComplexScene::new();
    apply(&mut scene, preset("textbook-product"));
    scene.multiply_z1_by_i().expect("a turn");
    apply(
        &mut scene,
        ComplexPatch {
            quotient: Some(false),
            selected: Some("z2".into()),
            ..Default::default()
        },
    );
    // Reset applies the defaults, the state of a new scene.
    apply(&mut scene, ComplexScene::defaults().into());
    assert_eq!(scene, ComplexScene::new());
}

// The scene contract (crate/scenes/mod.rs).

/// Every field changed: `z1` after 7 quarter turns (more than a whole turn), `z2` elsewhere,
/// `z2` selected, every result hidden.
fn given() -> ComplexState {
    ComplexState {
        z1: [-0.75, 3.5],
        z2: [0.25, -2.0],
        turns: 7.0,
        selected: "z2".into(),
        sum: false,
        difference: false,
        product: false,
        quotient: false,
        conjugate: false,
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_state_comes_back_exactly_as_given() {
    common::contract::contract_holds::<ComplexScene>(given());
}

#[wasm_bindgen_test(unsupported = test)]
fn the_defaults_are_z1_two_plus_i_z2_minus_one_plus_i_every_result_shown() {
    let d = ComplexScene::defaults();
    assert_eq!((d.z1, d.z2, d.turns), ([2.0, 1.0], [-1.0, 1.0], 0.0));
    assert_eq!(d.selected, "z1");
    assert!(d.sum && d.difference && d.product && d.quotient && d.conjugate);
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_points_turns_and_choices_are_refused_by_name_and_the_value_stays() {
    use common::contract::refuses;
    let mut s = ComplexScene::default();
    s.multiply_z1_by_i().expect("a turn");
    let z1 = |z: [f64; 2]| ComplexPatch {
        z1: Some(z),
        ..Default::default()
    };
    refuses(&mut s, z1([f64::NAN, 0.0]), "z1", "finite");
    // |z1|^2 = 1e400 overflows.
    refuses(&mut s, z1([1e200, 0.0]), "z1", "finite");
    let z2 = ComplexPatch {
        z2: Some([0.0, f64::INFINITY]),
        ..Default::default()
    };
    refuses(&mut s, z2, "z2", "finite");
    for bad in [2.5, -1.0, 10_001.0, f64::NAN] {
        let turns = ComplexPatch {
            turns: Some(bad),
            ..Default::default()
        };
        refuses(&mut s, turns, "turns", "whole number from 0 to 10000");
    }
    let z3 = ComplexPatch {
        selected: Some("z3".into()),
        ..Default::default()
    };
    refuses(&mut s, z3, "selected", "z1, z2");
}

#[wasm_bindgen_test(unsupported = test)]
fn one_bad_field_does_not_stop_the_others_and_a_new_z1_starts_its_turns_afresh() {
    let mut s = ComplexScene::default();
    let refused = s.set_state(ComplexPatch {
        z1: Some([f64::NAN, 0.0]),
        z2: Some([0.0, 3.0]),
        sum: Some(false),
        ..Default::default()
    });
    assert_eq!(refused.len(), 1, "{refused:?}");
    assert_eq!(refused[0].name, "z1");
    let state = s.state();
    assert_eq!(
        (state.z1, state.z2, state.sum),
        ([2.0, 1.0], [0.0, 3.0], false)
    );
    s.multiply_z1_by_i().expect("a turn");
    assert_eq!(s.state().turns, 1.0);
    apply(
        &mut s,
        ComplexPatch {
            z1: Some([1.0, 1.0]),
            ..Default::default()
        },
    );
    assert_eq!(s.state().turns, 0.0, "z1 set without turns: no turns");
    assert_eq!(s.values().before, None);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_readouts_of_minus_four_plus_three_i_after_one_turn_and_one_minus_two_i() {
    // z1 = a + bi = -4 + 3i after one quarter turn, z2 = c + di = 1 - 2i.
    let mut s = ComplexScene::default();
    apply(
        &mut s,
        ComplexPatch {
            z1: Some([-4.0, 3.0]),
            z2: Some([1.0, -2.0]),
            turns: Some(1.0),
            ..Default::default()
        },
    );
    let r = s.readouts();
    // (a + c) + (b + d)i = -3 + i; (a - c) + (b - d)i = -5 + 5i.
    assert_eq!(r.sum, [-3.0, 1.0]);
    assert_eq!(r.difference, [-5.0, 5.0]);
    // ac = -4, bd = -6, ad = 8, bc = 3: (ac - bd) + (ad + bc)i = 2 + 11i.
    let t = &r.terms;
    assert_eq!([t.ac, t.bd, t.ad, t.bc], [-4.0, -6.0, 8.0, 3.0]);
    assert_eq!(r.product, [2.0, 11.0]);
    // c^2 + d^2 = 5, ac + bd = -10, bc - ad = -5: the quotient is -10/5 + (-5/5)i = -2 - i.
    assert_eq!([t.denominator, t.real_top, t.imag_top], [5.0, -10.0, -5.0]);
    assert_all_close(
        "z1 / z2",
        &r.quotient.expect("defined"),
        &[-2.0, -1.0],
        1e-15,
    );
    assert_eq!(r.quotient_error, None);
    // z1* = -4 - 3i; z1 z1* = 16 + 9 = 25 = |z1|^2.
    assert_eq!(r.conjugate, [-4.0, -3.0]);
    assert_eq!(r.z1_z1_conjugate, [25.0, 0.0]);
    assert_close("|z1|^2", r.abs1_squared, 25.0, 0.0);
    // r1 = 5, r2 = sqrt 5, r1 r2 = 5 sqrt 5 = sqrt(4 + 121) = |2 + 11i|.
    assert_all_close("polar z1", &r.polar1, &[5.0, 3f64.atan2(-4.0)], 1e-15);
    assert_all_close(
        "polar z2",
        &r.polar2,
        &[5f64.sqrt(), (-2f64).atan2(1.0)],
        1e-15,
    );
    assert_close("r1 r2", r.r1_r2, 125f64.sqrt(), 1e-14);
    assert_close("|z1 z2|", r.polar_product[0], 125f64.sqrt(), 1e-14);
    assert_close(
        "theta1 + theta2",
        r.theta_sum,
        3f64.atan2(-4.0) + (-2f64).atan2(1.0),
        1e-15,
    );
    // One turn: i^1 = i, pi/2; before it z1 (-i) = 4i + 3 = 3 + 4i.
    assert_eq!(
        (r.turns, r.i_power, r.before),
        (1.0, [0.0, 1.0], Some([3.0, 4.0]))
    );
    assert_close("turn angle", r.turn_angle, FRAC_PI_2, 0.0);
    assert_eq!(r.i_squared, [-1.0, 0.0]);
    // The farthest point shown is 2 + 11i: 1.25 * 11 = 13.75, so the view reaches 15, and the
    // grid step is the largest 1, 2, 5 times 10^k at most 15 / 2.5 = 6: 5.
    assert_eq!((r.extent, r.grid_step), (15.0, 5.0));
    // z2 = 0: the quotient is undefined, with the core's message.
    apply(
        &mut s,
        ComplexPatch {
            z2: Some([0.0, 0.0]),
            ..Default::default()
        },
    );
    let r = s.readouts();
    assert_eq!(r.quotient, None);
    assert!(r
        .quotient_error
        .expect("a message")
        .contains("cannot divide by the complex number 0"));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_records_declare_their_link_names_and_typescript_types() {
    use common::contract::{declared_fields, value_names};
    use quaternion_playground::record::Field;
    let fields = declared_fields::<ComplexState>();
    assert_eq!(
        fields,
        [
            "z1: [number, number]",
            "z2: [number, number]",
            "turns: number",
            "selected: string",
            "sum: boolean",
            "difference: boolean",
            "product: boolean",
            "quotient: boolean",
            "conjugate: boolean",
        ]
    );
    let names = value_names(&given().to_value());
    assert_eq!(names.len(), fields.len());
    let readouts = declared_fields::<ComplexReadouts>();
    for field in [
        "quotient: [number, number] | null",
        "quotientError: string | null",
        "terms: ComplexTerms",
        "before: [number, number] | null",
    ] {
        assert!(
            readouts.contains(&field.to_string()),
            "{field} in {readouts:?}"
        );
    }
}

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use super::*;
    use crate::common::browser::{canvas, pixel};
    use crate::common::browser::{js_get, js_numbers, js_object};
    use js_sys::Array;
    use quaternion_playground::bindings::ComplexScene as ComplexSceneClass;
    use quaternion_playground::picture::BACKGROUND;
    use wasm_bindgen::{JsCast, JsValue};

    fn near(a: [u8; 3], b: [u8; 3], tol: i32) -> bool {
        a.iter()
            .zip(b)
            .all(|(x, y)| (*x as i32 - y as i32).abs() <= tol)
    }

    fn set_state(scene: &mut ComplexSceneClass, patch: &JsValue) -> Array {
        scene
            .set_state(patch.unchecked_ref())
            .expect("an object")
            .unchecked_into()
    }

    #[wasm_bindgen_test]
    fn the_scene_class_draws_z1_and_z2_in_their_colours_where_they_are() {
        let ctx = canvas(W as u32, H as u32);
        let mut scene = ComplexSceneClass::new(ctx.clone(), W, H, 1.0).expect("a scene");
        scene.draw().expect("drawn");
        // z1 = 2 + i at (275, 112.5) and z2 = -1 + i at (162.5, 112.5): their handles.
        let z1 = pixel(&ctx, 275.0, 112.0);
        assert!(near(z1, Z1_COLOR, 12), "z1's handle is {z1:?}");
        let z2 = pixel(&ctx, 162.0, 112.0);
        assert!(near(z2, Z2_COLOR, 12), "z2's handle is {z2:?}");
        let corner = pixel(&ctx, 5.0, 285.0);
        assert!(near(corner, BACKGROUND, 4), "background {corner:?}");
        // Picking and dragging through the class: z1 moves to 0.5i, its old place clears.
        assert_eq!(scene.pick(275.0, 112.5), 1);
        assert_eq!(scene.pick(f64::NAN, 1.0), 0);
        scene.drag_to(1, 200.0, 150.0 - 37.5 * 0.5).expect("a drag");
        scene.draw().expect("drawn");
        let moved = pixel(&ctx, 200.0, 131.0);
        assert!(near(moved, Z1_COLOR, 12), "z1 now at 0.5i: {moved:?}");
        let state: JsValue = scene.state().into();
        let z1: Array = js_get(&state, "z1").unchecked_into();
        assert_eq!(
            (z1.get(0).as_f64(), z1.get(1).as_f64()),
            (Some(0.0), Some(0.5))
        );
        assert!(
            scene.drag_to(3, 1.0, 1.0).is_err(),
            "only 1 and 2 are points"
        );
        assert!(scene.nudge(f64::NAN, 0.0).is_err());
    }

    #[wasm_bindgen_test]
    fn the_scene_class_takes_and_gives_plain_objects_with_the_link_names() {
        let ctx = canvas(W as u32, H as u32);
        let mut scene = ComplexSceneClass::new(ctx, W, H, 1.0).expect("a scene");
        let patch = js_object(&[
            ("z1", js_numbers(&[-4.0, 3.0])),
            ("z2", js_numbers(&[1.0, -2.0])),
            ("turns", JsValue::from_f64(5.0)),
            ("selected", JsValue::from_str("z2")),
            ("sum", JsValue::FALSE),
        ]);
        assert_eq!(set_state(&mut scene, &patch).length(), 0);
        let state: JsValue = scene.state().into();
        assert_eq!(
            js_get(&state, "turns").as_f64(),
            Some(5.0),
            "the turns as given"
        );
        assert_eq!(
            js_get(&state, "selected").as_string().as_deref(),
            Some("z2")
        );
        assert_eq!(js_get(&state, "sum").as_bool(), Some(false));
        let r: JsValue = scene.readouts().into();
        // (-4 + 3i)(1 - 2i) = (-4 + 6) + (8 + 3)i = 2 + 11i; five turns: z1 (-i)^5 = z1 (-i) = 3 + 4i.
        let product: Array = js_get(&r, "product").unchecked_into();
        assert_eq!(
            (product.get(0).as_f64(), product.get(1).as_f64()),
            (Some(2.0), Some(11.0))
        );
        let before: Array = js_get(&r, "before").unchecked_into();
        assert_eq!(
            (before.get(0).as_f64(), before.get(1).as_f64()),
            (Some(3.0), Some(4.0))
        );
        assert_eq!(
            js_get(&js_get(&r, "terms"), "denominator").as_f64(),
            Some(5.0)
        );
        assert!(js_get(&r, "quotientError").is_null());
        // z1 multiplied by i through the class: (-4 + 3i) i = -3 - 4i, six turns.
        scene.multiply_z1_by_i().expect("a turn");
        let state: JsValue = scene.state().into();
        assert_eq!(js_get(&state, "turns").as_f64(), Some(6.0));
    }

    #[wasm_bindgen_test]
    fn a_bad_value_is_refused_by_name_and_a_non_object_throws() {
        let ctx = canvas(W as u32, H as u32);
        let mut scene = ComplexSceneClass::new(ctx, W, H, 1.0).expect("a scene");
        let patch = js_object(&[
            ("z1", js_numbers(&[f64::NAN, 0.0])),
            ("sum", JsValue::from_str("yes")),
            ("selected", JsValue::from_str("z3")),
            ("product", JsValue::FALSE),
        ]);
        let refused = set_state(&mut scene, &patch);
        let names: Vec<String> = refused
            .iter()
            .map(|r| js_get(&r, "name").as_string().expect("a name"))
            .collect();
        assert_eq!(names, ["sum", "z1", "selected"]);
        assert_eq!(
            js_get(&refused.get(0), "message").as_string().as_deref(),
            Some("expected true or false, got a text")
        );
        let state: JsValue = scene.state().into();
        let z1: Array = js_get(&state, "z1").unchecked_into();
        assert_eq!(z1.get(0).as_f64(), Some(2.0), "z1 stays");
        assert_eq!(
            js_get(&state, "product").as_bool(),
            Some(false),
            "the rest applies"
        );
        assert!(scene
            .set_state(JsValue::from_f64(3.0).unchecked_ref())
            .is_err());
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_polar_quotient_and_the_unit_direction_follow_the_lecture() {
    // z1 = 2 + i, z2 = -1 + i (the defaults). By hand: r1 = sqrt 5, r2 = sqrt 2, so
    // r1 / r2 = sqrt(5/2); theta1 = atan(1/2), theta2 = 3 pi / 4, and the quotient's angle is
    // theta1 - theta2; cos theta1 + i sin theta1 = (2 + i) / sqrt 5.
    let s = ComplexScene::default();
    let r = s.readouts();
    let ratio = r.r1_over_r2.expect("z2 is not 0");
    assert_close("r1 / r2", ratio, (5.0f64 / 2.0).sqrt(), 1e-15);
    assert_close(
        "theta1 - theta2",
        r.theta_difference,
        0.5f64.atan() - 0.75 * PI,
        1e-15,
    );
    let sqrt5 = 5.0f64.sqrt();
    assert_all_close("unit z1", &r.unit1, &[2.0 / sqrt5, 1.0 / sqrt5], 1e-15);
    // (r1/r2)[cos(theta1 - theta2) + i sin(theta1 - theta2)] is z1 / z2 = -1/2 - 3/2 i.
    let (c, sn) = (r.theta_difference.cos(), r.theta_difference.sin());
    assert_all_close(
        "polar quotient",
        &[ratio * c, ratio * sn],
        &[-0.5, -1.5],
        1e-15,
    );

    // z2 = 0: the quotient has no polar form either.
    let mut s = ComplexScene::default();
    apply(
        &mut s,
        ComplexPatch {
            z2: Some([0.0, 0.0]),
            ..Default::default()
        },
    );
    assert_eq!(s.readouts().r1_over_r2, None);
}
