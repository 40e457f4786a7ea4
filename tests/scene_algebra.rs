//! Quaternion algebra (`algebra`): the scene's state, presets and readouts in the lecture's terms
//! (checked against values derived by hand, or against glam as an independent oracle), its bar
//! chart natively, and in Chromium the real pixels of the scene class.

mod common;

use common::*;
use glam::{DQuat, DVec3, DVec4};
use quaternion_playground::matrix;
use quaternion_playground::picture::{Drawn, Shape};
use quaternion_playground::quaternion::{components, quaternion};
use quaternion_playground::scene::{X_COLOR, Y_COLOR, Z_COLOR};
use quaternion_playground::scenes::algebra::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// glam's `DQuat` from the lecture's order (w, x, y, z); glam's `*` is the Hamilton product and
/// serves as the oracle.
fn glam(w: f64, x: f64, y: f64, z: f64) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

fn with(p: DQuat, q: DQuat) -> AlgebraScene {
    let mut scene = AlgebraScene::default();
    scene.set_both(p, q).expect("finite p and q");
    scene
}

/// The bars of the chart: filled polygons and the ticks of zero components, on layer 1.
fn bars(drawn: &[Drawn]) -> Vec<&Drawn> {
    drawn.iter().filter(|d| d.depth == 1.0).collect()
}

// ---------------------------------------------------------------- the products

#[wasm_bindgen_test(unsupported = test)]
fn worked_example_pq_is_minus_60_12_30_24_and_qp_is_minus_60_20_14_32() {
    // By hand, formula (5.10) with p = (1, 2, 3, 4), q = (5, 6, 7, 8):
    //   w = 1*5 - 2*6 - 3*7 - 4*8 = 5 - 12 - 21 - 32 = -60
    //   x = 1*6 + 2*5 + 3*8 - 4*7 = 6 + 10 + 24 - 28 = 12
    //   y = 1*7 - 2*8 + 3*5 + 4*6 = 7 - 16 + 15 + 24 = 30
    //   z = 1*8 + 2*7 - 3*6 + 4*5 = 8 + 14 - 18 + 20 = 24
    // and the other way round, q first:
    //   w = 5 - 12 - 21 - 32 = -60, x = 5*2 + 6*1 + 7*4 - 8*3 = 20,
    //   y = 5*3 - 6*4 + 7*1 + 8*2 = 14, z = 5*4 + 6*3 - 7*2 + 8*1 = 32.
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::WorkedExample).expect("a finite preset");
    assert_quat("p", scene.p(), quaternion(1.0, 2.0, 3.0, 4.0), 0.0);
    assert_quat("q", scene.q(), quaternion(5.0, 6.0, 7.0, 8.0), 0.0);
    assert_quat("pq", scene.pq(), quaternion(-60.0, 12.0, 30.0, 24.0), 1e-12);
    assert_quat("qp", scene.qp(), quaternion(-60.0, 20.0, 14.0, 32.0), 1e-12);
    assert_eq!(
        scene.differs(),
        [false, true, true, true],
        "the real parts agree, all three imaginary parts differ"
    );
    assert!(!scene.commute());
}

#[wasm_bindgen_test(unsupported = test)]
fn pq_minus_qp_is_zero_real_part_and_twice_v_cross_v_prime() {
    // Worked example by hand: v x v' = (2, 3, 4) x (6, 7, 8)
    //   = (3*8 - 4*7, 4*6 - 2*8, 2*7 - 3*6) = (-4, 8, -4), so pq - qp = (0, -8, 16, -8),
    // which is also (-60, 12, 30, 24) - (-60, 20, 14, 32).
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::WorkedExample).expect("a finite preset");
    assert_vec3("v x v'", scene.cross(), DVec3::new(-4.0, 8.0, -4.0), 1e-12);
    assert_quat(
        "pq - qp",
        scene.commutator(),
        quaternion(0.0, -8.0, 16.0, -8.0),
        1e-12,
    );
    // Any p and q: glam's cross product and glam's products are the oracle.
    let mut rng = Rng::new(0xA16E_B7A2);
    for _ in 0..SWEEP {
        let (p, q) = (rng.quaternion(), rng.quaternion());
        let scene = with(p, q);
        let v = DVec3::new(p.x, p.y, p.z);
        let v2 = DVec3::new(q.x, q.y, q.z);
        let twice_cross = 2.0 * v.cross(v2);
        assert_quat(
            "pq - qp = (0, 2 v x v')",
            scene.commutator(),
            glam(0.0, twice_cross.x, twice_cross.y, twice_cross.z),
            1e-12,
        );
        assert_vec3("v x v'", scene.cross(), v.cross(v2), 1e-12);
        assert_quat("pq is glam's p * q", scene.pq(), p * q, 1e-12);
        assert_quat("qp is glam's q * p", scene.qp(), q * p, 1e-12);
        assert!(
            !scene.differs()[0],
            "the real parts of pq and qp never differ: both are ss' - v . v'"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_starting_pair_differs_in_x_y_and_z() {
    // p = (1, 1, 2, 0), q = (2, 0, 1, 1) by hand with (5.10):
    //   pq = (2 - 0 - 2 - 0, 0 + 2 + 2 - 0, 1 - 1 + 4 + 0, 1 + 1 - 0 + 0) = (0, 4, 4, 2)
    //   v x v' = (1, 2, 0) x (0, 1, 1) = (2*1 - 0*1, 0*0 - 1*1, 1*1 - 2*0) = (2, -1, 1)
    //   qp = pq - 2 v x v' = (0, 4 - 4, 4 + 2, 2 - 2) = (0, 0, 6, 0)
    let scene = AlgebraScene::default();
    assert_quat("start p", scene.p(), START_P, 0.0);
    assert_quat("start q", scene.q(), START_Q, 0.0);
    assert_quat("pq", scene.pq(), quaternion(0.0, 4.0, 4.0, 2.0), 1e-12);
    assert_quat("qp", scene.qp(), quaternion(0.0, 0.0, 6.0, 0.0), 1e-12);
    assert_eq!(scene.differs(), [false, true, true, true]);
}

#[wasm_bindgen_test(unsupported = test)]
fn p_plus_q_adds_component_by_component() {
    // (1, 1, 2, 0) + (2, 0, 1, 1) = (3, 1, 3, 1)
    assert_quat(
        "p + q",
        AlgebraScene::default().sum(),
        quaternion(3.0, 1.0, 3.0, 1.0),
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn ij_is_k_and_ji_is_minus_k_from_the_presets() {
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::IjIsK).expect("a finite preset");
    assert_quat("p = i", scene.p(), quaternion(0.0, 1.0, 0.0, 0.0), 0.0);
    assert_quat("q = j", scene.q(), quaternion(0.0, 0.0, 1.0, 0.0), 0.0);
    assert_quat("ij = k", scene.pq(), quaternion(0.0, 0.0, 0.0, 1.0), 0.0);
    assert_quat("ji = -k", scene.qp(), quaternion(0.0, 0.0, 0.0, -1.0), 0.0);
    assert_eq!(
        scene.differs(),
        [false, false, false, true],
        "only k differs"
    );
    scene.apply(Preset::JiIsMinusK).expect("a finite preset");
    assert_quat("ji = -k", scene.pq(), quaternion(0.0, 0.0, 0.0, -1.0), 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn basis_table_follows_i2_j2_k2_ijk_minus_one() {
    // The lecture's special products: i^2 = j^2 = k^2 = -1, ij = k, ji = -k, jk = i, kj = -i,
    // ki = j, ik = -j, and 1 times anything is itself. Rows are p, columns q.
    let expected = [
        ["1", "i", "j", "k"],
        ["i", "-1", "k", "-j"],
        ["j", "-k", "-1", "i"],
        ["k", "j", "-i", "-1"],
    ];
    for (a, row) in expected.iter().enumerate() {
        for (b, want) in row.iter().enumerate() {
            assert_eq!(
                basis_product(a, b).as_deref(),
                Some(*want),
                "{} times {}",
                BASIS_NAMES[a],
                BASIS_NAMES[b]
            );
            let mut scene = AlgebraScene::default();
            scene.set_basis(a, b).expect("a basis pair");
            assert_eq!(basis_name(scene.pq()).as_deref(), Some(*want));
        }
    }
    // ijk = (ij)k = k k = -1.
    let ij = basis(1).and_then(|i| basis(2).map(|j| i * j));
    let ijk = ij.and_then(|ij| basis(3).map(|k| ij * k));
    assert_eq!(ijk.and_then(basis_name).as_deref(), Some("-1"), "ijk = -1");
    assert_eq!(basis_product(4, 0), None, "there is no fifth basis element");
    assert_eq!(basis_name(quaternion(0.5, 0.5, 0.0, 0.0)), None);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_quaternion_commutes_with_itself_so_the_commute_preset_marks_nothing() {
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::WorkedExample).expect("a finite preset");
    scene.apply(Preset::Commute).expect("a finite preset");
    assert_quat("q = p", scene.q(), quaternion(1.0, 2.0, 3.0, 4.0), 0.0);
    assert_quat("pq = qp", scene.pq(), scene.qp(), 0.0);
    assert_eq!(scene.differs(), [false; 4]);
    assert!(scene.commute());
    assert_vec3("v x v = 0", scene.cross(), DVec3::ZERO, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_real_number_commutes_with_every_quaternion() {
    // s = (s, 0, 0, 0): s q = (s q0, s q1, s q2, s q3) = q s. With p = (1, 1, 2, 0), s = 1,
    // so s q = q = (2, 0, 1, 1).
    let scene = AlgebraScene::default();
    assert_quat("1 q = q", scene.scalar_product(), START_Q, 0.0);
    let mut rng = Rng::new(7);
    for _ in 0..SWEEP {
        let (s, q) = (rng.range(-3.0, 3.0), rng.quaternion());
        let scene = with(glam(s, 0.0, 0.0, 0.0), q);
        assert_quat(
            "s q = q s",
            scene.scalar_product(),
            scene.scalar_product_reversed(),
            1e-15,
        );
        assert_quat("s q is scaling", scene.scalar_product(), q * s, 1e-12);
        assert!(scene.commute(), "a real p commutes with q");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn product_of_pure_quaternions_is_minus_dot_and_cross() {
    // u = (0, 1, 2, 0), u' = (0, 0, 1, 1): u . u' = 0 + 2 + 0 = 2, u x u' = (2, -1, 1),
    // so u u' = (-2, 2, -1, 1).
    assert_quat(
        "u u' for the starting pair",
        AlgebraScene::default().pure_product(),
        quaternion(-2.0, 2.0, -1.0, 1.0),
        1e-15,
    );
    let mut rng = Rng::new(11);
    for _ in 0..SWEEP {
        let (p, q) = (rng.quaternion(), rng.quaternion());
        let (u, u2) = (DVec3::new(p.x, p.y, p.z), DVec3::new(q.x, q.y, q.z));
        let c = u.cross(u2);
        assert_quat(
            "(0, u)(0, u') = (-u . u', u x u')",
            with(p, q).pure_product(),
            glam(-u.dot(u2), c.x, c.y, c.z),
            1e-12,
        );
    }
}

// ---------------------------------------------------------------- the matrix P

#[wasm_bindgen_test(unsupported = test)]
fn left_matrix_of_the_worked_example_is_laid_out_as_in_the_lecture() {
    // P of p = (1, 2, 3, 4): rows [p0 -p1 -p2 -p3], [p1 p0 -p3 p2], [p2 p3 p0 -p1],
    // [p3 -p2 p1 p0].
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::WorkedExample).expect("a finite preset");
    let expected = [
        1.0, -2.0, -3.0, -4.0, //
        2.0, 1.0, -4.0, 3.0, //
        3.0, 4.0, 1.0, -2.0, //
        4.0, -3.0, 2.0, 1.0,
    ];
    assert_all_close("P row by row", &scene.left_matrix(), &expected, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn matrix_p_times_the_column_of_q_is_pq() {
    let mut rng = Rng::new(0x5EED);
    for _ in 0..SWEEP {
        let (p, q) = (rng.quaternion(), rng.quaternion());
        let scene = with(p, q);
        let m = matrix::from_row_major(&scene.left_matrix()).expect("16 finite numbers");
        let column = m * DVec4::new(q.w, q.x, q.y, q.z);
        assert_all_close(
            "P [q0 q1 q2 q3]^T = pq (glam's p * q)",
            &column.to_array(),
            &components(p * q),
            1e-12,
        );
    }
}

// ---------------------------------------------------------------- conjugate, norm, inverse

#[wasm_bindgen_test(unsupported = test)]
fn inverse_is_conjugate_over_norm_squared_and_q_times_it_is_one() {
    // q = (1, 2, 3, 4): q* = (1, -2, -3, -4), |q|^2 = 1 + 4 + 9 + 16 = 30, |q| = sqrt 30,
    // q^-1 = (1, -2, -3, -4) / 30.
    let scene = with(START_P, quaternion(1.0, 2.0, 3.0, 4.0));
    assert_quat(
        "q*",
        scene.conjugate(),
        quaternion(1.0, -2.0, -3.0, -4.0),
        0.0,
    );
    assert_close("|q|^2", scene.norm_squared(), 30.0, 1e-12);
    assert_close("|q|", scene.norm(), 30f64.sqrt(), 1e-12);
    let inverse = scene.inverse().expect("q is not zero");
    assert_quat(
        "q^-1 = q* / |q|^2",
        inverse,
        quaternion(1.0 / 30.0, -2.0 / 30.0, -3.0 / 30.0, -4.0 / 30.0),
        1e-15,
    );
    // glam's inverse is only the conjugate: it assumes |q| = 1 (see the README).
    assert_close(
        "glam's (1,2,3,4) times its 'inverse' is 30, not 1",
        (glam(1.0, 2.0, 3.0, 4.0) * glam(1.0, 2.0, 3.0, 4.0).inverse()).w,
        30.0,
        1e-12,
    );
    let mut rng = Rng::new(3);
    for _ in 0..SWEEP {
        let q = rng.quaternion();
        let scene = with(START_P, q);
        assert_quat(
            "q q^-1 = 1",
            scene.inverse_check().expect("nonzero"),
            glam(1.0, 0.0, 0.0, 0.0),
            1e-12,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn zero_q_has_no_inverse_but_everything_else_still_shows() {
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::ZeroQ).expect("a finite preset");
    assert_eq!(
        scene.inverse(),
        Err(MathError::ZeroQuaternion {
            operation: "invert"
        })
    );
    assert!(scene.inverse_check().is_err());
    let message = scene.inverse().map(|_| ()).unwrap_err().to_string();
    assert!(
        message.contains("cannot invert the zero quaternion"),
        "{message}"
    );
    assert_quat("p + 0 = p", scene.sum(), START_P, 0.0);
    assert_quat("p 0 = 0", scene.pq(), glam(0.0, 0.0, 0.0, 0.0), 0.0);
    assert_quat("0 p = 0", scene.qp(), glam(0.0, 0.0, 0.0, 0.0), 0.0);
    assert_close("|0| = 0", scene.norm(), 0.0, 0.0);
    assert_quat("0* = 0", scene.conjugate(), glam(0.0, 0.0, 0.0, 0.0), 0.0);
    assert!(scene.commute(), "zero commutes with everything");
    assert_eq!(
        bars(&scene.frame(480.0, 360.0, 1.0)).len(),
        16,
        "the chart still draws"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn q_to_minus_q_flips_the_sign_of_every_product() {
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::WorkedExample).expect("a finite preset");
    scene.apply(Preset::NegateQ).expect("a finite preset");
    assert_quat("-q", scene.q(), quaternion(-5.0, -6.0, -7.0, -8.0), 0.0);
    assert_quat(
        "p(-q) = -(pq)",
        scene.pq(),
        quaternion(60.0, -12.0, -30.0, -24.0),
        1e-12,
    );
    assert_quat(
        "(-q)p = -(qp)",
        scene.qp(),
        quaternion(60.0, -20.0, -14.0, -32.0),
        1e-12,
    );
    assert_close("|-q| = |q|", scene.norm(), 174f64.sqrt(), 1e-12);
    scene.apply(Preset::NegateQ).expect("a finite preset");
    assert_quat("-(-q) = q", scene.q(), quaternion(5.0, 6.0, 7.0, 8.0), 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn ninety_degrees_about_x_twice_is_i_the_half_turn_about_x() {
    // q = (cos 45deg, sin 45deg, 0, 0); q q = (cos^2 - sin^2, 2 sin cos, 0, 0) = (cos 90deg,
    // sin 90deg, 0, 0) = (0, 1, 0, 0) = i: 180 degrees about x.
    let mut scene = AlgebraScene::default();
    scene
        .apply(Preset::QuarterTurnsAboutX)
        .expect("a finite preset");
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert_quat("p = q", scene.q(), quaternion(h, h, 0.0, 0.0), 1e-15);
    assert_quat("pq = i", scene.pq(), quaternion(0.0, 1.0, 0.0, 0.0), 1e-15);
    assert!(scene.commute());
}

#[wasm_bindgen_test(unsupported = test)]
fn reset_returns_to_the_starting_pair() {
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::WorkedExample).expect("a finite preset");
    scene.apply(Preset::Reset).expect("a finite preset");
    assert_eq!(scene, AlgebraScene::default());
}

#[wasm_bindgen_test(unsupported = test)]
fn preset_names_round_trip() {
    for preset in Preset::ALL {
        assert_eq!(Preset::parse(preset.name()), Some(preset));
    }
    assert_eq!(Preset::parse("nope"), None);
    assert_eq!(Factor::parse(" Q "), Some(Factor::Q));
    assert_eq!(Factor::parse("r"), None);
    assert_eq!(ComponentOrder::parse("xyzw"), Some(ComponentOrder::Xyzw));
    assert_eq!(ComponentOrder::parse("wzyx"), None);
}

// ---------------------------------------------------------------- bad input

#[wasm_bindgen_test(unsupported = test)]
fn bad_input_keeps_the_last_good_state() {
    let mut scene = AlgebraScene::default();
    scene
        .set_component(Factor::Q, 1, 2.5)
        .expect("a finite component");
    let good = scene;
    assert_quat("q.x = 2.5", scene.q(), quaternion(2.0, 2.5, 1.0, 1.0), 0.0);

    let nan = scene.set_component(Factor::P, 0, f64::NAN);
    assert_eq!(
        nan,
        Err(MathError::NotFinite {
            what: "p.w".to_string()
        })
    );
    assert!(scene.set_component(Factor::Q, 3, f64::INFINITY).is_err());
    assert!(
        scene.set_component(Factor::P, 4, 1.0).is_err(),
        "there is no fifth component"
    );
    assert!(
        scene.set_basis(0, 4).is_err(),
        "there is no fifth basis element"
    );
    assert!(scene
        .set(Factor::Q, quaternion(0.0, f64::NEG_INFINITY, 0.0, 0.0))
        .is_err());
    // Finite, but the products overflow: 1e200 * 1e200 is Infinity.
    scene
        .set_component(Factor::P, 0, 1e200)
        .expect("p alone is fine");
    let before_overflow = scene;
    let overflow = scene.set_component(Factor::Q, 0, 1e200);
    assert!(
        matches!(overflow, Err(MathError::NotFinite { .. })),
        "{overflow:?}"
    );
    assert_eq!(scene, before_overflow, "an overflowing product is refused");
    scene
        .set_component(Factor::P, 0, 1.0)
        .expect("back to p.w = 1");
    assert_eq!(scene, good, "every refused input left the state as it was");

    // p = q would square a huge p: refused, and nothing changes.
    scene
        .set_component(Factor::P, 1, 1e200)
        .expect("p alone is fine");
    let huge = scene;
    assert!(scene.apply(Preset::Commute).is_err(), "pp overflows");
    assert_eq!(scene, huge);
}

// ---------------------------------------------------------------- the chart

#[wasm_bindgen_test(unsupported = test)]
fn chart_has_four_labelled_groups_of_four_coloured_bars() {
    let drawn = AlgebraScene::default().frame(640.0, 480.0, 1.0);
    let shown = labels(&drawn);
    for group in ["p", "q", "pq", "qp"] {
        assert_eq!(
            shown
                .iter()
                .filter(|(t, size, _)| t == group && *size == 16.0)
                .count(),
            1,
            "group label {group}"
        );
    }
    for name in COMPONENT_NAMES {
        assert_eq!(
            shown.iter().filter(|(t, _, _)| t == name).count(),
            4,
            "component label {name} under each group"
        );
    }
    let bars = bars(&drawn);
    assert_eq!(bars.len(), 16);
    let colour = |d: &Drawn| match (&d.shape, d.paint.fill, d.paint.stroke) {
        (Shape::Polygon { .. }, Some((c, _)), _) => c,
        (_, _, Some((c, _, _))) => c,
        _ => [0, 0, 0],
    };
    // Groups in order p, q, pq, qp, each w, x, y, z: grey, red, green, blue.
    for (n, bar) in bars.iter().enumerate() {
        let expected = [W_COLOR, X_COLOR, Y_COLOR, Z_COLOR][n % 4];
        assert_eq!(colour(bar), expected, "bar {n}");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn chart_marks_exactly_the_components_where_pq_and_qp_differ() {
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::IjIsK).expect("a finite preset"); // only k differs: ij = k, ji = -k
    let drawn = scene.frame(640.0, 480.0, 1.0);
    let starred: Vec<String> = texts(&drawn)
        .into_iter()
        .filter(|t| t.ends_with('*') && t.len() > 1)
        .collect();
    assert_eq!(starred, vec!["1*", "\u{2212}1*"], "pq.z = 1 and qp.z = -1");
    let dashed_bars = bars(&drawn).iter().filter(|d| d.paint.dashed).count();
    assert_eq!(dashed_bars, 2);
    assert!(texts(&drawn).iter().any(|t| t.contains("differ")));

    scene.apply(Preset::Commute).expect("a finite preset");
    let drawn = scene.frame(640.0, 480.0, 1.0);
    assert!(bars(&drawn).iter().all(|d| !d.paint.dashed));
    assert!(texts(&drawn).iter().any(|t| t.contains("commute")));
}

#[wasm_bindgen_test(unsupported = test)]
fn chart_stays_inside_the_viewport_at_every_size_and_emphasis() {
    let mut scene = AlgebraScene::default();
    for preset in [Preset::WorkedExample, Preset::ZeroQ, Preset::IjIsK] {
        scene.apply(preset).expect("a finite preset");
        for (w, h, e) in [
            (640.0, 480.0, 1.0),
            (320.0, 240.0, 1.0),
            (1000.0, 560.0, 1.7),
        ] {
            for d in scene.frame(w, h, e) {
                let points: Vec<[f64; 2]> = match &d.shape {
                    Shape::Polygon { points } | Shape::Polyline { points } => points.clone(),
                    Shape::Text { at, .. } => vec![*at],
                    _ => vec![],
                };
                for [x, y] in points {
                    assert!(
                        (0.0..=w).contains(&x) && (0.0..=h).contains(&y),
                        "{preset:?} at {w}x{h}, emphasis {e}: ({x}, {y}) is outside"
                    );
                }
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn chart_bar_heights_are_proportional_to_the_components() {
    let mut scene = AlgebraScene::default();
    scene.apply(Preset::WorkedExample).expect("a finite preset");
    let drawn = scene.frame(640.0, 480.0, 1.0);
    // pq = (-60, 12, 30, 24): bar 8 is pq.w, bar 10 is pq.y. Heights are value times one
    // pixel scale, so pq.w / pq.y = -60 / 30 = -2 (screen y grows down).
    let height = |d: &Drawn| match &d.shape {
        Shape::Polygon { points } => points[0][1] - points[2][1],
        _ => 0.0,
    };
    let bars = bars(&drawn);
    assert_close(
        "pq.w / pq.y",
        height(bars[8]) / height(bars[10]),
        -2.0,
        1e-9,
    );
    assert_close(
        "qp.z / pq.x = 32 / 12",
        height(bars[15]) / height(bars[9]),
        32.0 / 12.0,
        1e-9,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn chart_in_xyzw_order_lists_w_last() {
    let mut scene = AlgebraScene::default();
    scene.set_order(ComponentOrder::Xyzw);
    let drawn = scene.frame(640.0, 480.0, 1.0);
    let names: Vec<String> = labels(&drawn)
        .into_iter()
        .filter(|(t, size, _)| COMPONENT_NAMES.contains(&t.as_str()) && *size == 12.0)
        .take(4)
        .map(|(t, _, _)| t)
        .collect();
    // Texts are sorted far to near with equal depths in order of creation: group p first.
    assert_eq!(names, ["x", "y", "z", "w"]);
    let first = bars(&drawn)[0];
    assert_eq!(
        first.paint.fill.map(|f| f.0),
        Some(X_COLOR),
        "the first bar is x"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn chart_scale_covers_the_values_with_nice_steps() {
    let s = Scale::covering(&[-60.0, 32.0, 12.0]);
    assert!(s.low <= -60.0 && s.high >= 32.0, "{s:?}");
    assert_eq!(s.step, 25.0, "a span of 92 in about four steps: 25");
    assert_eq!(s.ticks().first(), Some(&-75.0));
    assert_eq!(s.ticks().last(), Some(&50.0));
    let unit = Scale::covering(&[0.0, 0.0]);
    assert_eq!((unit.low, unit.high), (0.0, 1.0), "all zero: 0 to 1");
    assert_eq!(nice_step(0.3), 0.5);
    assert_eq!(nice_step(2.1), 2.5);
    assert_eq!(nice_step(f64::NAN), 1.0);
    assert_eq!(short_number(-60.0), "\u{2212}60");
    assert_eq!(short_number(0.7049), "0.7");
    assert_eq!(short_number(1.2345), "1.23");
    assert_eq!(short_number(-0.001), "\u{2212}1.0e\u{2212}3");
    assert_eq!(short_number(-0.0), "0");
}

// ---------------------------------------------------------------- the scene contract

mod contract {
    use super::*;
    use crate::common::contract::{contract_holds, declared_fields, refuses};
    use quaternion_playground::scenes::Scene;

    /// Both factors changed, with a -0 and values no preset gives, as a link would type them.
    fn given() -> AlgebraState {
        AlgebraState {
            p: [-0.0, 1e-300, 2.5, -7.125],
            q: [0.1, 0.2, 0.3, 1e150],
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_state_comes_back_exactly_as_given() {
        contract_holds::<AlgebraScene>(given());
        let mut s = AlgebraScene::default();
        assert!(s.set_state(given().into()).is_empty());
        assert!(
            s.state().p[0].is_sign_negative(),
            "-0 comes back as -0, bit for bit"
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_defaults_are_the_starting_pair() {
        let d = AlgebraScene::defaults();
        assert_eq!(d.p, [1.0, 1.0, 2.0, 0.0]);
        assert_eq!(d.q, [2.0, 0.0, 1.0, 1.0]);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_non_finite_component_or_an_overflowing_product_is_refused_by_name() {
        let mut s = AlgebraScene::default();
        let nan = AlgebraPatch {
            p: Some([f64::NAN, 0.0, 0.0, 0.0]),
            ..Default::default()
        };
        refuses(&mut s, nan, "p", "p.w must be a finite number");
        let infinite = AlgebraPatch {
            q: Some([0.0, 0.0, 0.0, f64::NEG_INFINITY]),
            ..Default::default()
        };
        refuses(&mut s, infinite, "q", "q.z must be a finite number");
        // Finite, but with p = 1e200 the products overflow: 1e200 * 1e200 is Infinity.
        assert!(s
            .set_state(AlgebraPatch {
                p: Some([1e200, 0.0, 0.0, 0.0]),
                ..Default::default()
            })
            .is_empty());
        let overflow = AlgebraPatch {
            q: Some([1e200, 0.0, 0.0, 0.0]),
            ..Default::default()
        };
        refuses(&mut s, overflow, "q", "too large");
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_good_pair_is_taken_together_and_a_bad_one_field_by_field() {
        // From p = 1e200, the pair (1, 1e200) is good although q = 1e200 alone would overflow.
        let mut s = AlgebraScene::default();
        assert!(s
            .set_state(AlgebraPatch {
                p: Some([1e200, 0.0, 0.0, 0.0]),
                ..Default::default()
            })
            .is_empty());
        let pair = AlgebraPatch {
            p: Some([1.0, 0.0, 0.0, 0.0]),
            q: Some([1e200, 0.0, 0.0, 0.0]),
        };
        assert!(s.set_state(pair).is_empty());
        assert_eq!(s.state().q, [1e200, 0.0, 0.0, 0.0]);
        // A NaN in q: p is still taken, q keeps its value before.
        let refused = s.set_state(AlgebraPatch {
            p: Some([3.0, 0.0, 0.0, 0.0]),
            q: Some([f64::NAN, 0.0, 0.0, 0.0]),
        });
        assert_eq!(refused.len(), 1);
        assert_eq!(refused[0].name, "q");
        assert_eq!(s.state().p, [3.0, 0.0, 0.0, 0.0]);
        assert_eq!(s.state().q, [1e200, 0.0, 0.0, 0.0]);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_readouts_of_the_worked_example_by_hand() {
        // p = (1, 2, 3, 4), q = (5, 6, 7, 8) (the lecture's worked example):
        //   p + q = (6, 8, 10, 12);
        //   pq = (-60, 12, 30, 24) and qp = (-60, 20, 14, 32) by (5.10) (see the first test);
        //   v x v' = (2, 3, 4) x (6, 7, 8) = (3*8 - 4*7, 4*6 - 2*8, 2*7 - 3*6) = (-4, 8, -4),
        //   pq - qp = (0, 2 v x v') = (0, -8, 16, -8): w agrees, x, y, z differ;
        //   q* = (5, -6, -7, -8); |q|^2 = 25 + 36 + 49 + 64 = 174; q^-1 = q* / 174;
        //   u u' = (-v . v', v x v') with v . v' = 12 + 21 + 32 = 65: (-65, -4, 8, -4);
        //   s q with s = 1: q = (5, 6, 7, 8);
        //   P's first row is [p0 -p1 -p2 -p3] = [1 -2 -3 -4].
        let mut s = AlgebraScene::default();
        assert!(s
            .set_state(AlgebraPatch {
                p: Some([1.0, 2.0, 3.0, 4.0]),
                q: Some([5.0, 6.0, 7.0, 8.0]),
            })
            .is_empty());
        let r = s.readouts();
        assert_eq!(r.p, [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(r.sum, [6.0, 8.0, 10.0, 12.0]);
        assert_all_close("pq", &r.pq, &[-60.0, 12.0, 30.0, 24.0], 1e-12);
        assert_all_close("qp", &r.qp, &[-60.0, 20.0, 14.0, 32.0], 1e-12);
        assert_all_close("v x v'", &r.cross, &[-4.0, 8.0, -4.0], 1e-12);
        assert_all_close("pq - qp", &r.commutator, &[0.0, -8.0, 16.0, -8.0], 1e-12);
        assert_eq!(
            r.differs,
            Differs {
                w: false,
                x: true,
                y: true,
                z: true
            }
        );
        assert!(!r.commute);
        assert_eq!(&r.left_matrix[..4], &[1.0, -2.0, -3.0, -4.0]);
        assert_eq!(r.conjugate, [5.0, -6.0, -7.0, -8.0]);
        assert_close("|q|^2", r.norm_squared, 174.0, 1e-12);
        assert_close("|q|", r.norm, 174f64.sqrt(), 1e-12);
        let inverse = r.inverse.expect("q is not 0");
        let expected = [5.0 / 174.0, -6.0 / 174.0, -7.0 / 174.0, -8.0 / 174.0];
        assert_all_close("q^-1", &inverse, &expected, 1e-15);
        let check = r.inverse_check.expect("q is not 0");
        assert_all_close("q q^-1", &check, &[1.0, 0.0, 0.0, 0.0], 1e-12);
        assert_eq!(r.inverse_message, None);
        assert_all_close("u u'", &r.pure_product, &[-65.0, -4.0, 8.0, -4.0], 1e-12);
        assert_eq!(r.scalar_product, [5.0, 6.0, 7.0, 8.0]);
        assert_eq!(r.scalar_product_reversed, r.scalar_product);
        assert_eq!(r.basis_pair, None, "(1, 2, 3, 4) is not a basis quaternion");
        assert!(r.basis_table.iter().all(|c| !c.current));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_basis_readouts_name_ij_k_and_mark_the_current_cell() {
        // p = i, q = j: ij = k, ji = -k; the table is row by row, so (i, j) is cell 4 * 1 + 2.
        let mut s = AlgebraScene::default();
        assert!(s
            .set_state(AlgebraPatch {
                p: Some([0.0, 1.0, 0.0, 0.0]),
                q: Some([0.0, 0.0, 1.0, 0.0]),
            })
            .is_empty());
        let r = s.readouts();
        let pair = r.basis_pair.expect("both are basis quaternions");
        assert_eq!(
            (
                pair.p.as_str(),
                pair.q.as_str(),
                pair.pq.as_str(),
                pair.qp.as_str()
            ),
            ("i", "j", "k", "-k")
        );
        assert_eq!(r.basis_table.len(), 16);
        let current: Vec<usize> = (0..16).filter(|n| r.basis_table[*n].current).collect();
        assert_eq!(current, [6]);
        let cell = &r.basis_table[6];
        assert_eq!((cell.row.as_str(), cell.column.as_str()), ("i", "j"));
        assert_eq!(
            (cell.p, cell.q),
            ([0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0])
        );
        assert_eq!(r.basis_table[9].product, "-k", "row j, column i");
        // -i is not in the table.
        s.set_state(AlgebraPatch {
            p: Some([0.0, -1.0, 0.0, 0.0]),
            ..Default::default()
        });
        assert_eq!(s.readouts().basis_pair, None);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn zero_q_has_no_inverse_in_the_readouts_and_says_why() {
        let mut s = AlgebraScene::default();
        let zero = s.preset_state(Preset::ZeroQ).expect("a preset");
        assert_eq!(zero.p, [1.0, 1.0, 2.0, 0.0], "p stays");
        assert!(s.set_state(zero.into()).is_empty());
        let r = s.readouts();
        assert_eq!((r.inverse, r.inverse_check), (None, None));
        let message = r.inverse_message.expect("a reason");
        assert!(
            message.contains("cannot invert the zero quaternion"),
            "{message}"
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_records_declare_their_link_names_and_typescript_types() {
        assert_eq!(
            declared_fields::<AlgebraState>(),
            [
                "p: [number, number, number, number]",
                "q: [number, number, number, number]"
            ]
        );
        let readouts = declared_fields::<AlgebraReadouts>();
        for field in [
            "differs: Differs",
            "leftMatrix: number[] /* 16 */",
            "inverse: [number, number, number, number] | null",
            "inverseMessage: string | null",
            "basisTable: BasisCell[]",
            "basisPair: BasisPair | null",
        ] {
            assert!(
                readouts.contains(&field.to_string()),
                "{field}: {readouts:?}"
            );
        }
    }
}

// ---------------------------------------------------------------- in Chromium

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use super::*;
    use crate::common::browser::canvas;
    use crate::common::browser::{js_get, js_numbers, js_object, to_numbers};
    use js_sys::Array;
    use quaternion_playground::bindings::AlgebraScene;
    use quaternion_playground::renderer::BACKGROUND;
    use wasm_bindgen::{JsCast, JsValue};
    use web_sys::CanvasRenderingContext2d;

    /// How many pixels are within 30 (per channel) of `color`.
    fn count(ctx: &CanvasRenderingContext2d, w: f64, h: f64, color: [u8; 3]) -> usize {
        let data = ctx.get_image_data(0.0, 0.0, w, h).expect("pixels").data();
        data.chunks(4)
            .filter(|px| (0..3).all(|c| (px[c] as i32 - color[c] as i32).abs() <= 30))
            .count()
    }

    fn refused(scene: &mut AlgebraScene, patch: JsValue) -> Vec<String> {
        let refused: Array = scene
            .set_state(patch.unchecked_ref())
            .map_err(|_| "setState")
            .expect("an object")
            .unchecked_into();
        refused
            .iter()
            .map(|r| js_get(&r, "name").as_string().unwrap_or_default())
            .collect()
    }

    #[wasm_bindgen_test]
    fn scene_class_draws_red_green_blue_bars_and_diff_marks() {
        let (w, h) = (480.0, 360.0);
        let ctx = canvas(w as u32, h as u32);
        let mut scene = AlgebraScene::new(ctx.clone(), w, h, 1.0)
            .map_err(|_| "new")
            .expect("a scene");
        let worked: JsValue = scene
            .preset_state("worked-example")
            .map_err(|_| "preset")
            .expect("a known preset")
            .into();
        assert!(refused(&mut scene, worked).is_empty());
        scene.draw().map_err(|_| "draw").expect("drawing works");
        let corner = ctx
            .get_image_data(1.0, 1.0, 1.0, 1.0)
            .expect("pixel")
            .data();
        assert_eq!([corner[0], corner[1], corner[2]], BACKGROUND);
        for (name, color) in [
            ("x", X_COLOR),
            ("y", Y_COLOR),
            ("z", Z_COLOR),
            ("w", W_COLOR),
        ] {
            let n = count(&ctx, w, h, color);
            assert!(n > 200, "{name} bars: only {n} pixels near {color:?}");
        }
        let marks = count(&ctx, w, h, DIFF_COLOR);
        assert!(marks > 50, "diff marks: only {marks} pixels");
        let readouts: JsValue = scene.readouts().into();
        assert_all_close(
            "pq through the binding",
            &to_numbers(js_get(&readouts, "pq").unchecked_into()),
            &[-60.0, 12.0, 30.0, 24.0],
            1e-12,
        );
        assert_eq!(
            js_get(&js_get(&readouts, "differs"), "x").as_bool(),
            Some(true)
        );
        let table: Array = js_get(&readouts, "basisTable").unchecked_into();
        assert_eq!(table.length(), 16);
        assert_eq!(
            js_get(&table.get(6), "product").as_string().as_deref(),
            Some("k"),
            "i j = k"
        );
    }

    #[wasm_bindgen_test]
    fn scene_class_refuses_bad_input_and_keeps_its_state() {
        let ctx = canvas(200, 150);
        let mut scene = AlgebraScene::new(ctx, 200.0, 150.0, 1.0)
            .map_err(|_| "new")
            .expect("a scene");
        assert!(scene.preset_state("nope").is_err());
        assert!(
            scene.set_reading("rad", "zyx").is_err(),
            "an unknown component order"
        );
        assert!(
            scene.set_reading("grad", "wxyz").is_err(),
            "an unknown angle unit"
        );
        let nan = js_object(&[("q", js_numbers(&[f64::NAN, 0.0, 0.0, 0.0]))]);
        assert_eq!(refused(&mut scene, nan), ["q"]);
        let short = js_object(&[("p", js_numbers(&[1.0, 2.0, 3.0]))]);
        assert_eq!(
            refused(&mut scene, short),
            ["p"],
            "three numbers are not a quaternion"
        );
        let text = js_object(&[("p", JsValue::from_str("i"))]);
        assert_eq!(refused(&mut scene, text), ["p"]);
        assert!(scene
            .set_state(JsValue::from_f64(1.0).unchecked_ref())
            .is_err());
        let state: JsValue = scene.state().into();
        assert_all_close(
            "p unchanged",
            &to_numbers(js_get(&state, "p").unchecked_into()),
            &components(START_P),
            0.0,
        );
        assert_all_close(
            "q unchanged",
            &to_numbers(js_get(&state, "q").unchecked_into()),
            &components(START_Q),
            0.0,
        );
        let zero: JsValue = scene
            .preset_state("zero-q")
            .map_err(|_| "preset")
            .expect("known")
            .into();
        assert!(refused(&mut scene, zero).is_empty());
        let readouts: JsValue = scene.readouts().into();
        assert!(js_get(&readouts, "inverse").is_null(), "0 has no inverse");
        assert_all_close(
            "p + 0",
            &to_numbers(js_get(&readouts, "sum").unchecked_into()),
            &components(START_P),
            0.0,
        );
        scene.draw().map_err(|_| "draw").expect("still draws");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_unit_q_preset_has_its_conjugate_as_inverse() {
    // q = (1/2, 1/2, 1/2, 1/2): |q|^2 = 4/4 = 1, so q^-1 = q* / 1 = q* = (1/2, -1/2, -1/2, -1/2)
    // (the lecture: "for unit quaternions whose norm is 1, q^-1 = q*"). p stays.
    let mut scene = AlgebraScene::default();
    assert!(
        !scene.is_unit(),
        "the starting q = (2, 0, 1, 1) has |q|^2 = 6"
    );
    scene.apply(Preset::UnitQ).expect("a finite preset");
    assert_eq!(scene.p(), START_P);
    assert!(scene.is_unit());
    let half = quaternion(0.5, -0.5, -0.5, -0.5);
    assert_quat("q*", scene.conjugate(), half, 0.0);
    assert_quat("q^-1", scene.inverse().expect("q is not 0"), half, 0.0);
    assert_eq!(Preset::parse("unit-q"), Some(Preset::UnitQ));
}
