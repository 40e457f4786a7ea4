//! The lecture's pros and cons (`pros-cons`): "memory efficient (4 floats for any arbitrary rotation
//! compared to 9 for a rotation matrix)", drift when many small rotations are composed in f32
//! (and what renormalizing does), and "harder to comprehend": a quaternion's numbers decoded to
//! an axis, an angle and Euler angles; the scene contract (state as given, refusals by name,
//! named readouts). In Chromium also the scene class's real pixels, driven by plain JS objects.

mod common;

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI, TAU};

use common::*;
use glam::{DMat3, DQuat, DVec3, Mat3, Quat};
use quaternion_playground::picture::{Drawn, Shape};
use quaternion_playground::quaternion::{components, neg, quaternion};
use quaternion_playground::scenes::pros_cons::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// The field notes' experiment: 1e5 steps of 2 pi / 1e5 (one full turn) about (0.3, -1, 0.5).
fn full_turn(interval: u32) -> DriftSettings {
    DriftSettings {
        steps: 100_000,
        step_angle: TAU / 1e5,
        axis: DVec3::new(0.3, -1.0, 0.5),
        interval,
    }
}

fn run(settings: DriftSettings) -> DriftSeries {
    run_drift(settings).expect("a valid experiment")
}

fn last(series: &DriftSeries) -> DriftSample {
    *series.last().expect("at least one sample")
}

fn all_points(drawn: &[Drawn]) -> Vec<[f64; 2]> {
    drawn
        .iter()
        .flat_map(|d| match &d.shape {
            Shape::Polygon { points } | Shape::Polyline { points } => points.clone(),
            Shape::Circle { center, .. } | Shape::Arc { center, .. } => vec![*center],
            Shape::Text { at, .. } => vec![*at],
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Memory
// ---------------------------------------------------------------------------------------------

#[wasm_bindgen_test(unsupported = test)]
fn a_quaternion_is_4_floats_against_9_for_a_rotation_matrix_and_16_for_a_4x4() {
    // By hand: an f32 is 4 bytes and an f64 8. A quaternion stores w, x, y, z: 4 floats, 16 or
    // 32 bytes. A 3x3 matrix 9 floats: 36 or 72 bytes. A 4x4 matrix 16: 64 or 128. Euler angles
    // 3: 12 or 24. (glam's Mat3 has no padding; only Mat3A would.)
    let table = memory_table();
    let expected = [
        ("Euler angles", 3, 12, 24),
        ("quaternion", 4, 16, 32),
        ("3x3 matrix", 9, 36, 72),
        ("4x4 matrix", 16, 64, 128),
    ];
    for (row, (name, floats, bytes32, bytes64)) in table.iter().zip(expected) {
        assert_eq!(row.name, name);
        assert_eq!(row.floats, floats, "{name}: floats");
        assert_eq!(row.bytes_f32, bytes32, "{name}: bytes in f32");
        assert_eq!(row.bytes_f64, bytes64, "{name}: bytes in f64");
    }
}

// ---------------------------------------------------------------------------------------------
// Drift
// ---------------------------------------------------------------------------------------------

#[wasm_bindgen_test(unsupported = test)]
fn samples_are_log_spaced_from_step_1_to_step_n() {
    assert_eq!(sample_steps(0), Vec::<u32>::new(), "no steps, no samples");
    assert_eq!(sample_steps(1), vec![1], "one step, one sample");
    for n in [1_000, 100_000, 1_000_000] {
        let steps = sample_steps(n);
        assert_eq!(steps.first(), Some(&1), "n = {n}: starts at step 1");
        assert_eq!(steps.last(), Some(&n), "n = {n}: ends at step n");
        assert!(steps.windows(2).all(|w| w[0] < w[1]), "n = {n}: increasing");
        assert!(
            (50..=SAMPLES).contains(&steps.len()),
            "n = {n}: {} samples",
            steps.len()
        );
        // Log-spaced: past the small steps (where rounding to whole steps repeats), each sample
        // is n^(1/99) times the one before, e.g. 10^(5/99) = 1.123 for n = 1e5.
        let ratio = (n as f64).powf(1.0 / 99.0);
        let tail = &steps[steps.len() - 10..];
        for w in tail.windows(2) {
            assert_close(
                "ratio of neighbouring samples",
                w[1] as f64 / w[0] as f64,
                ratio,
                0.01,
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn no_rotation_means_no_drift() {
    // A step by angle 0 is exactly (1, 0, 0, 0) and exactly I: products with them are exact.
    let series = run(DriftSettings {
        step_angle: 0.0,
        ..full_turn(1)
    });
    for s in &series.samples {
        assert_eq!(s.quaternion.raw, 0.0, "step {}", s.step);
        assert_eq!(s.matrix.raw, 0.0, "step {}", s.step);
        assert_eq!(s.reference, 0.0, "step {}", s.step);
        assert_eq!(s.quaternion_angle.raw, 0.0, "step {}", s.step);
        assert_eq!(s.matrix_angle.raw, 0.0, "step {}", s.step);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn f32_quaternion_drifts_from_unit_length_unless_renormalized() {
    let settings = full_turn(1);
    let s = last(&run(settings));
    // Oracle: the same loop written with glam alone (glam's f64 axis-angle, rounded to f32).
    let axis = settings.axis.normalize();
    let step = DQuat::from_axis_angle(axis, settings.step_angle).as_quat();
    let mut q = Quat::IDENTITY;
    for _ in 0..settings.steps {
        q *= step;
    }
    let oracle = (q.as_dquat().length() - 1.0).abs();
    // Same f32 operations in the same order on the same target: equal up to a different last
    // bit of the rounded step, which the tolerance allows.
    assert_close(
        "||q| - 1| after 1e5 products",
        s.quaternion.raw,
        oracle,
        0.5 * oracle,
    );
    assert!(
        s.quaternion.raw > 1e-6,
        "f32 drift after 1e5 products: {:e} (about 1e-5 to 3e-4, depending on the target)",
        s.quaternion.raw
    );
    // q / |q| in f32 is unit to a few ulps (f32 epsilon 1.19e-7).
    assert!(
        s.quaternion.renormalized <= 3e-7,
        "renormalized: {:e}",
        s.quaternion.renormalized
    );
    assert!(s.quaternion.renormalized * 10.0 < s.quaternion.raw);
}

#[wasm_bindgen_test(unsupported = test)]
fn f32_matrix_loses_orthonormality_and_gram_schmidt_restores_it() {
    let settings = full_turn(1);
    let s = last(&run(settings));
    // Oracle: glam's own axis-angle matrix rounded to f32, multiplied 1e5 times.
    let step = DMat3::from_axis_angle(settings.axis.normalize(), settings.step_angle).as_mat3();
    let mut m = Mat3::IDENTITY;
    for _ in 0..settings.steps {
        m *= step;
    }
    let r = m.as_dmat3();
    let oracle = (r * r.transpose() - DMat3::IDENTITY)
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |a, v| a.max(v.abs()));
    // The two steps differ in their last f32 bits, so the random walks differ: same size only.
    let ratio = s.matrix.raw / oracle;
    assert!(
        (0.1..=10.0).contains(&ratio),
        "matrix drift {:e} vs glam loop {oracle:e}",
        s.matrix.raw
    );
    assert!(s.matrix.raw > 1e-6, "f32 matrix drift: {:e}", s.matrix.raw);
    assert!(
        s.matrix.renormalized <= 1e-6,
        "after Gram-Schmidt: {:e} (a few f32 ulps)",
        s.matrix.renormalized
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn gram_schmidt_makes_a_sheared_matrix_a_rotation() {
    // By hand: columns (2, 0, 0), (1, 3, 0), (0, 0, 0.5) become x = (1, 0, 0), y = (0, 1, 0)
    // after removing the x part of (1, 3, 0), and z = (0, 0, 1).
    let m = Mat3::from_cols(
        glam::Vec3::new(2.0, 0.0, 0.0),
        glam::Vec3::new(1.0, 3.0, 0.0),
        glam::Vec3::new(0.0, 0.0, 0.5),
    );
    let g = gram_schmidt(m);
    let expected = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let actual: Vec<f64> = g.to_cols_array().iter().map(|v| *v as f64).collect();
    assert_all_close("Gram-Schmidt of a shear", &actual, &expected, 1e-7);
    assert_eq!(orthonormality_error(Mat3::IDENTITY), 0.0);
    // The rows of m are (2, 1, 0), (0, 3, 0), (0, 0, 0.5), so R R^T - I has the diagonal
    // 5 - 1, 9 - 1, 0.25 - 1 and off the diagonal (0, 1) = 3: the largest is 8.
    assert_close(
        "the shear's error max |R R^T - I|",
        orthonormality_error(m),
        8.0,
        1e-12,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn f64_drifts_a_million_times_less_than_f32() {
    // Field notes: f64 after 1e7 products is off by about 4e-10; after 1e5 far less.
    let s = last(&run(full_turn(1)));
    assert!(
        s.reference <= 1e-10,
        "f64 drift after 1e5 products: {:e}",
        s.reference
    );
    assert!(
        s.quaternion.raw > 1e5 * s.reference,
        "f32 {:e} vs f64 {:e}",
        s.quaternion.raw,
        s.reference
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn renormalizing_fixes_the_length_not_the_angle() {
    // q / |q| only removes the length error; the accumulated rounding of the direction stays.
    // The exact result after n steps is the rotation by n * step about the axis.
    let s = last(&run(full_turn(1)));
    assert!(s.quaternion.renormalized <= 3e-7);
    assert!(
        s.quaternion_angle.renormalized > 1e-6,
        "angle error after renormalizing: {:e} rad",
        s.quaternion_angle.renormalized
    );
    assert!(
        s.quaternion_angle.raw > 1e-6 && s.quaternion_angle.raw < 1e-2,
        "angle error without: {:e} rad",
        s.quaternion_angle.raw
    );
    assert!(
        s.matrix_angle.raw > 1e-7 && s.matrix_angle.raw < 1e-2,
        "matrix angle error: {:e} rad",
        s.matrix_angle.raw
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn renormalizing_every_k_steps_and_never() {
    // k = 100 divides N = 1e5, so the last step was just renormalized: unit to a few ulps.
    let every_100 = last(&run(full_turn(100)));
    assert!(
        every_100.quaternion.renormalized <= 3e-7,
        "{:e}",
        every_100.quaternion.renormalized
    );
    assert!(every_100.matrix.renormalized <= 1e-6);
    // k larger than N never renormalizes: the two copies are the same numbers.
    let never = run(DriftSettings {
        interval: 200_000,
        ..full_turn(1)
    });
    for s in &never.samples {
        assert_eq!(
            s.quaternion.raw, s.quaternion.renormalized,
            "step {}",
            s.step
        );
        assert_eq!(s.matrix.raw, s.matrix.renormalized, "step {}", s.step);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn a_bad_experiment_is_refused_and_the_last_good_one_stays() {
    let mut scene = ProsConsScene::new();
    let before = scene.series().clone();
    let good = before.settings;
    let cases = [
        (
            DriftSettings {
                axis: DVec3::ZERO,
                ..good
            },
            MathError::ZeroAxis,
        ),
        (
            DriftSettings {
                step_angle: f64::NAN,
                ..good
            },
            MathError::NotFinite {
                what: "the step angle".into(),
            },
        ),
        (
            DriftSettings { steps: 0, ..good },
            MathError::NotPositive {
                what: "the number of steps N".into(),
            },
        ),
        (
            DriftSettings {
                interval: 0,
                ..good
            },
            MathError::NotPositive {
                what: "the renormalizing interval k".into(),
            },
        ),
    ];
    for (bad, error) in cases {
        assert_eq!(scene.set_drift(bad), Err(error));
        assert_eq!(scene.series(), &before, "the last good series stays");
    }
    assert!(
        MathError::ZeroAxis.to_string().contains("(0, 0, 0)"),
        "the message names the zero axis"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_scene_starts_with_1e5_steps_and_switching_renormalizing_lowers_the_final_error() {
    let mut scene = ProsConsScene::new();
    let s = scene.last();
    assert_eq!(s.step, 100_000);
    assert!(!scene.renormalize());
    scene.set_renormalize(true);
    let on = scene.last();
    assert!(on.quaternion.pick(true) < on.quaternion.pick(false) / 10.0);
    assert!(on.matrix.pick(true) < on.matrix.pick(false) / 10.0);
}

// ---------------------------------------------------------------------------------------------
// Readability
// ---------------------------------------------------------------------------------------------

#[wasm_bindgen_test(unsupported = test)]
fn ninety_degrees_about_x_reads_as_axis_x_angle_pi_over_2_and_a_pure_roll() {
    // q = (cos 45deg, sin 45deg (1, 0, 0)) = (0.7071, 0.7071, 0, 0). In ZYX (yaw, pitch, roll),
    // q = q_z(0) q_y(0) q_x(pi/2): a roll of pi/2.
    let r = read_quaternion(quaternion(FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0, 0.0)).expect("unit");
    assert_vec3("axis", r.axis, DVec3::X, 1e-15);
    assert_close("angle", r.angle, FRAC_PI_2, 1e-15);
    assert_all_close(
        "cos, sin of the half angle",
        &r.half_cos_sin,
        &[FRAC_1_SQRT_2, FRAC_1_SQRT_2],
        1e-15,
    );
    assert_all_close("Euler ZYX", &r.euler, &[0.0, 0.0, FRAC_PI_2], 1e-14);
    assert!(!r.gimbal_lock);
    assert_close("norm", r.norm, 1.0, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn one_eighty_about_y_is_0_0_1_0() {
    // q = (cos 90deg, sin 90deg (0, 1, 0)) = (0, 0, 1, 0). As ZYX with the pitch in
    // [-90deg, 90deg]: Ry(pi) = diag(-1, 1, -1) = Rz(pi) Ry(0) Rx(pi), so yaw = roll = pi.
    let mut scene = ProsConsScene::new();
    scene.set_axis_angle(DVec3::Y, PI).expect("axis");
    let r = scene.reading();
    assert_quat("q", r.q, quaternion(0.0, 0.0, 1.0, 0.0), 1e-15);
    assert_vec3("axis", r.axis, DVec3::Y, 1e-15);
    assert_close("angle", r.angle, PI, 1e-15);
    assert_close("|yaw|", r.euler[0].abs(), PI, 1e-12);
    assert_close("pitch", r.euler[1], 0.0, 1e-12);
    assert_close("|roll|", r.euler[2].abs(), PI, 1e-12);
}

#[wasm_bindgen_test(unsupported = test)]
fn q_and_minus_q_are_the_same_rotation_with_different_numbers() {
    let mut scene = ProsConsScene::new();
    scene
        .set_axis_angle(DVec3::new(1.0, 2.0, 2.0), 2.0)
        .expect("axis");
    let plus = *scene.reading();
    scene.negate();
    let minus = *scene.reading();
    assert_quat("the numbers flip sign", minus.q, neg(plus.q), 0.0);
    assert!(plus.q.w > 0.0 && minus.q.w < 0.0);
    // The axis (1, 2, 2) / 3 and the angle 2 rad read the same either way.
    assert_vec3(
        "same axis",
        minus.axis,
        DVec3::new(1.0, 2.0, 2.0) / 3.0,
        1e-15,
    );
    assert_close("same angle", minus.angle, 2.0, 1e-14);
    assert_all_close("same Euler angles", &minus.euler, &plus.euler, 1e-14);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_gimbal_lock_pose_is_flagged() {
    // ZYX with pitch 90deg: q = q_z(a) q_y(pi/2). By the Hamilton product of
    // (cos(a/2), 0, 0, sin(a/2)) and (c, 0, c, 0), c = 1/sqrt 2:
    // q = c (cos(a/2), -sin(a/2), cos(a/2), sin(a/2)).
    let a: f64 = 0.7;
    let mut scene = ProsConsScene::new();
    scene.set_euler(a, FRAC_PI_2, 0.0).expect("finite");
    let r = scene.reading();
    let (s, co) = (a / 2.0).sin_cos();
    let c = FRAC_1_SQRT_2;
    assert_quat("q", r.q, quaternion(c * co, -c * s, c * co, c * s), 1e-15);
    assert!(r.gimbal_lock, "pitch 90 degrees is gimbal lock");
    assert_close("pitch", r.euler[1], FRAC_PI_2, 1e-7);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_typed_non_unit_quaternion_reads_as_q_over_its_norm() {
    // (0, 0, 0, 3) / 3 = (cos 90deg, sin 90deg (0, 0, 1)): 180 degrees about z.
    let r = read_quaternion(quaternion(0.0, 0.0, 0.0, 3.0)).expect("nonzero");
    assert_close("norm", r.norm, 3.0, 0.0);
    assert_vec3("axis", r.axis, DVec3::Z, 0.0);
    assert_close("angle", r.angle, PI, 1e-15);
    // (2, 0, 0, 0) / 2 is the identity: angle 0, axis reported as (1, 0, 0).
    let r = read_quaternion(quaternion(2.0, 0.0, 0.0, 0.0)).expect("nonzero");
    assert_close("angle", r.angle, 0.0, 0.0);
    assert_vec3("axis", r.axis, DVec3::X, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_zero_quaternion_is_refused_and_the_last_good_one_stays() {
    let mut scene = ProsConsScene::new();
    let before = *scene.reading();
    assert!(matches!(
        scene.set_quaternion(quaternion(0.0, 0.0, 0.0, 0.0)),
        Err(MathError::ZeroQuaternion { .. })
    ));
    assert!(matches!(
        scene.set_quaternion(quaternion(f64::NAN, 0.0, 0.0, 0.0)),
        Err(MathError::NotFinite { .. })
    ));
    assert_eq!(
        scene.set_axis_angle(DVec3::ZERO, 1.0),
        Err(MathError::ZeroAxis)
    );
    assert_eq!(scene.reading(), &before);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_random_quaternion_is_unit_reproducible_and_uniform() {
    assert_eq!(random_quaternion(7), random_quaternion(7), "same seed");
    assert_ne!(random_quaternion(7), random_quaternion(8), "other seed");
    // Uniform on the unit sphere of R^4: each squared component averages 1/4.
    let n = 4000;
    let mut mean = [0.0; 4];
    for seed in 0..n {
        let q = random_quaternion(seed);
        assert_close("|q|", q.length(), 1.0, 1e-15);
        for (m, c) in mean.iter_mut().zip([q.w, q.x, q.y, q.z]) {
            *m += c * c / n as f64;
        }
    }
    assert_all_close("mean squares", &mean, &[0.25; 4], 0.02);
}

// ---------------------------------------------------------------------------------------------
// The picture
// ---------------------------------------------------------------------------------------------

#[wasm_bindgen_test(unsupported = test)]
fn power_of_ten_tick_labels() {
    assert_eq!(power_of_ten(0), "1");
    assert_eq!(power_of_ten(1), "10");
    assert_eq!(power_of_ten(5), "10⁵");
    assert_eq!(power_of_ten(-7), "10⁻⁷");
    assert_eq!(power_of_ten(-12), "10⁻¹²");
}

#[wasm_bindgen_test(unsupported = test)]
fn the_picture_has_memory_bars_log_log_ticks_and_a_legend() {
    let mut scene = ProsConsScene::new();
    let drawn = scene.frame(640.0, 480.0, 1.0);
    let t = texts(&drawn);
    for want in [
        "3 floats = 12 B",
        "4 floats = 16 B",
        "9 floats = 36 B",
        "16 floats = 64 B",
        "1",
        "10",
        "10⁵",
        "quaternion f32  ||q| - 1|",
        "quaternion f64 (reference)",
        "steps n",
    ] {
        assert!(
            t.iter().any(|s| s == want),
            "missing text {want:?} in {t:?}"
        );
    }
    let dashed = |d: &[Drawn]| {
        d.iter()
            .filter(|x| x.paint.dashed && matches!(x.shape, Shape::Polyline { .. }))
            .count()
    };
    assert_eq!(dashed(&drawn), 0, "no renormalized curves while off");
    scene.set_renormalize(true);
    let on = scene.frame(640.0, 480.0, 1.0);
    assert!(
        dashed(&on) >= 4,
        "two dashed curves and their legend lines: {}",
        dashed(&on)
    );
    assert!(texts(&on).iter().any(|s| s == "quaternion, q / |q|"));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_picture_stays_inside_the_canvas_in_every_size_and_in_lecture_mode() {
    let scene = ProsConsScene::new();
    for (w, h, e) in [
        (640.0, 480.0, 1.0),
        (900.0, 675.0, 1.0),
        (368.0, 276.0, 1.7),
        (810.0, 607.0, 1.7),
        (200.0, 150.0, 1.0),
    ] {
        let drawn = scene.frame(w, h, e);
        assert!(drawn.len() > 50, "{w}x{h}: {} shapes", drawn.len());
        for p in all_points(&drawn) {
            assert!(
                p[0] >= 0.0 && p[0] <= w && p[1] >= 0.0 && p[1] <= h,
                "{w}x{h} at emphasis {e}: point {p:?} outside"
            );
        }
        let depths: Vec<f64> = drawn.iter().map(|d| d.depth).collect();
        assert!(
            depths.windows(2).all(|d| d[0] >= d[1]),
            "sorted far to near"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_cube_of_the_quaternion_stays_inside_its_inset_in_every_orientation() {
    // On 640 x 480 the top band is 130 units tall from y = 8 (0.36 * 480 = 173, capped at 130),
    // and the inset takes the right 190 units (0.3 * 640 = 192, capped at 190), from x = 442.
    // The cube's shapes sit on layers 200 to 300 (above the panels at 300, below the plot).
    let mut rng = Rng::new(7);
    let mut scene = ProsConsScene::new();
    for _ in 0..50 {
        scene.set_quaternion(rng.unit_quaternion()).expect("unit");
        let drawn = scene.frame(640.0, 480.0, 1.0);
        let cube: Vec<Drawn> = drawn
            .into_iter()
            .filter(|d| d.depth > 200.0 && d.depth < 300.0)
            .collect();
        assert!(cube.len() >= 40, "faces, axes and labels: {}", cube.len());
        for p in all_points(&cube) {
            assert!(
                p[0] >= 442.0 && p[0] <= 632.0 && p[1] >= 8.0 + 12.0 && p[1] <= 138.0,
                "cube point {p:?} outside the inset for q = {:?}",
                scene.reading().q
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn lecture_mode_enlarges_the_picture_only_as_far_as_it_fits() {
    // 1.7 on a wide canvas: all of it. On a 368 x 276 canvas 1.7 would leave a 216-unit-wide
    // layout, so the picture keeps 1 (never less than the normal size).
    assert_close("wide canvas", layout_emphasis(900.0, 675.0, 1.7), 1.7, 0.0);
    assert_close("small canvas", layout_emphasis(368.0, 276.0, 1.7), 1.0, 0.0);
    // 600 / 420 = 1.43 < 1.7: as much as fits.
    assert_close(
        "in between",
        layout_emphasis(600.0, 600.0, 1.7),
        600.0 / 420.0,
        1e-15,
    );
    assert_close("normal mode", layout_emphasis(640.0, 480.0, 1.0), 1.0, 0.0);
    assert_close(
        "a smaller emphasis stays",
        layout_emphasis(640.0, 480.0, 0.5),
        0.5,
        0.0,
    );
    assert_close(
        "NaN counts as 1",
        layout_emphasis(640.0, 480.0, f64::NAN),
        1.0,
        0.0,
    );
}

// ---------------------------------------------------------------------------------------------
// The scene contract
// ---------------------------------------------------------------------------------------------

mod contract {
    use super::*;
    use crate::common::contract::{contract_holds, refuses};
    use quaternion_playground::scenes::Scene;

    /// A state unlike the defaults in every field, as a student would type it: an axis of
    /// length 5.4, a step angle past a turn, a quaternion of length 2 sqrt 2.
    fn given() -> ProsConsState {
        ProsConsState {
            steps: "1000".into(),
            step_angle: 7.0,
            axis: [0.0, 2.0, -5.0],
            renormalize: true,
            interval: "10".into(),
            q: [2.0, 0.0, 0.0, -2.0],
            seed: 7.0,
            camera: [1.25, -0.5],
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_state_comes_back_exactly_as_given() {
        contract_holds::<ProsConsScene>(given());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_defaults_are_1e5_steps_of_0_01_about_1_2_3_and_90_degrees_about_x() {
        let d = ProsConsScene::defaults();
        assert_eq!(d.steps, "100000");
        assert_eq!(d.step_angle, 0.01);
        assert_eq!(d.axis, [1.0, 2.0, 3.0], "the axis as given, not normalized");
        assert!(!d.renormalize);
        assert_eq!(d.interval, "1");
        assert_eq!(d.q, [FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0, 0.0]);
        assert_eq!(d.seed, 0.0);
        assert_eq!(d.camera, [0.6, 0.45]);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn every_kind_of_bad_input_is_refused_by_name_and_the_value_before_stays() {
        let mut s = ProsConsScene::default();
        let patch = |f: &dyn Fn(&mut ProsConsPatch)| {
            let mut p = ProsConsPatch::default();
            f(&mut p);
            p
        };
        for (steps, words) in [
            ("2000000", "whole number from 1 to 1000000"),
            ("0", "whole number from 1"),
            ("1e3", "\"1e3\" was given"),
            ("1000.5", "whole number"),
            ("abc", "whole number"),
        ] {
            let p = patch(&|p| p.steps = Some(steps.into()));
            refuses(&mut s, p, "steps", words);
        }
        refuses(
            &mut s,
            patch(&|p| p.step_angle = Some(f64::NAN)),
            "step-angle",
            "step angle",
        );
        refuses(
            &mut s,
            patch(&|p| p.axis = Some([0.0, 0.0, 0.0])),
            "axis",
            "has no direction",
        );
        refuses(
            &mut s,
            patch(&|p| p.axis = Some([1.0, f64::INFINITY, 0.0])),
            "axis",
            "",
        );
        for k in ["0", "-1", "every"] {
            let p = patch(&|p| p.interval = Some(k.into()));
            refuses(&mut s, p, "interval", "renormalizing interval k");
        }
        refuses(
            &mut s,
            patch(&|p| p.q = Some([0.0, 0.0, 0.0, 0.0])),
            "q",
            "zero quaternion",
        );
        refuses(
            &mut s,
            patch(&|p| p.q = Some([f64::NAN, 0.0, 0.0, 0.0])),
            "q",
            "",
        );
        for seed in [1.5, -1.0, 5e9] {
            let p = patch(&|p| p.seed = Some(seed));
            refuses(&mut s, p, "seed", "whole number from 0 to 4294967295");
        }
        refuses(
            &mut s,
            patch(&|p| p.camera = Some([f64::NAN, 0.0])),
            "camera",
            "yaw",
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn one_bad_part_of_the_experiment_does_not_stop_the_others() {
        let mut s = ProsConsScene::default();
        let refused = s.set_state(ProsConsPatch {
            steps: Some("1000".into()),
            axis: Some([0.0, 0.0, 0.0]),
            interval: Some("10".into()),
            ..Default::default()
        });
        assert_eq!(refused.len(), 1);
        assert_eq!(refused[0].name, "axis");
        let state = s.state();
        assert_eq!(
            (state.steps.as_str(), state.interval.as_str()),
            ("1000", "10")
        );
        assert_eq!(state.axis, [1.0, 2.0, 3.0], "the axis before stays");
        assert_eq!(
            s.readouts().errors.steps,
            1000.0,
            "the experiment ran with N = 1000"
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_readouts_of_2_0_0_2_are_90_degrees_about_z_and_no_rotation_has_no_drift() {
        let mut s = ProsConsScene::default();
        let refused = s.set_state(ProsConsPatch {
            q: Some([2.0, 0.0, 0.0, 2.0]),
            steps: Some("1000".into()),
            step_angle: Some(0.0),
            renormalize: Some(true),
            ..Default::default()
        });
        assert!(refused.is_empty(), "{refused:?}");
        let r = s.readouts();
        let g = &r.reading;
        // By hand: |q| = sqrt(4 + 4) = 2 sqrt 2; q / |q| = (1/sqrt 2, 0, 0, 1/sqrt 2), so
        // cos(theta/2) = sin(theta/2) = 1/sqrt 2, theta = pi/2, and (x, y, z) / sin(theta/2) is
        // the axis (0, 0, 1): a pure yaw of pi/2 in ZYX, far from the gimbal lock.
        assert_eq!(g.q, [2.0, 0.0, 0.0, 2.0], "q as given");
        assert_close("|q|", g.norm, 2.0 * 2f64.sqrt(), 1e-15);
        assert_all_close(
            "q/|q|",
            &g.unit,
            &[FRAC_1_SQRT_2, 0.0, 0.0, FRAC_1_SQRT_2],
            1e-15,
        );
        assert_all_close("axis", &g.axis, &[0.0, 0.0, 1.0], 1e-15);
        assert_close("angle", g.angle, FRAC_PI_2, 1e-15);
        assert_close("cos", g.cos_half, FRAC_1_SQRT_2, 1e-15);
        assert_close("sin", g.sin_half, FRAC_1_SQRT_2, 1e-15);
        assert_all_close("euler", &g.euler, &[FRAC_PI_2, 0.0, 0.0], 1e-12);
        assert!(!g.gimbal_lock);
        assert_eq!(r.source, "typed");
        // By hand: a step angle of 0 is the step (1, 0, 0, 0), exact in f32, so q stays
        // (1, 0, 0, 0) and R stays I: every error is exactly 0, at N = 1000.
        let e = &r.errors;
        assert_eq!(e.steps, 1000.0);
        assert!(e.renormalized);
        for v in [
            e.quaternion,
            e.matrix,
            e.quaternion_angle,
            e.matrix_angle,
            e.reference,
            e.quaternion_raw,
            e.matrix_raw,
        ] {
            assert_eq!(v, 0.0);
        }
        // The memory table: 3, 4, 9, 16 floats of 4 bytes (f32) or 8 (f64).
        let rows: Vec<[f64; 3]> = r
            .memory
            .iter()
            .map(|m| [m.floats, m.bytes_f32, m.bytes_f64])
            .collect();
        assert_eq!(
            rows,
            vec![
                [3.0, 12.0, 24.0],
                [4.0, 16.0, 32.0],
                [9.0, 36.0, 72.0],
                [16.0, 64.0, 128.0]
            ]
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_source_of_q_follows_from_q_and_the_seed() {
        let mut s = ProsConsScene::default();
        assert_eq!(s.readouts().source, "preset: 90° about x");
        // "Random q": the next seed and its quaternion, as the readouts give them.
        let next = s.readouts().next_random;
        assert_eq!(next, components(random_quaternion(1)));
        s.set_state(ProsConsPatch {
            seed: Some(1.0),
            q: Some(next),
            ..Default::default()
        });
        assert_eq!(s.readouts().source, "random, seed 1");
        for (i, named) in s.readouts().named.into_iter().enumerate() {
            assert_eq!(named.label, NAMED_QUATERNIONS[i]);
            s.set_state(ProsConsPatch {
                q: Some(named.q),
                ..Default::default()
            });
            assert_eq!(s.readouts().source, format!("preset: {}", named.label));
            s.set_state(ProsConsPatch {
                q: Some(named.q.map(|v| -v)),
                ..Default::default()
            });
            assert!(s.readouts().source.contains("same rotation"));
        }
        let gimbal = s.readouts().named[2].q;
        s.set_state(ProsConsPatch {
            q: Some(gimbal),
            ..Default::default()
        });
        assert!(
            s.readouts().reading.gimbal_lock,
            "the third preset is the gimbal lock"
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_records_declare_their_link_names_and_typescript_types() {
        use crate::common::contract::declared_fields;
        assert_eq!(
            declared_fields::<ProsConsState>(),
            [
                "steps: string",
                "\"step-angle\": number",
                "axis: [number, number, number]",
                "renormalize: boolean",
                "interval: string",
                "q: [number, number, number, number]",
                "seed: number",
                "camera: [number, number]"
            ]
        );
        let readouts = declared_fields::<ProsConsReadouts>();
        assert!(readouts.contains(&"reading: ProsConsReading".to_string()));
        assert!(readouts.contains(&"memory: ProsConsMemory[]".to_string()));
    }
}

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use super::*;
    use crate::common::browser::{js_get, js_object};
    use js_sys::Array;
    use quaternion_playground::bindings::ProsConsScene;
    use quaternion_playground::renderer::BACKGROUND;
    use wasm_bindgen::{JsCast, JsValue};
    use web_sys::CanvasRenderingContext2d;

    const W: f64 = 480.0;
    const H: f64 = 360.0;

    fn canvas() -> CanvasRenderingContext2d {
        crate::common::browser::canvas(W as u32, H as u32)
    }

    fn pixels(ctx: &CanvasRenderingContext2d) -> Vec<u8> {
        ctx.get_image_data(0.0, 0.0, W, H)
            .expect("pixels")
            .data()
            .to_vec()
    }

    fn near(data: &[u8], color: [u8; 3], tol: i32) -> usize {
        data.chunks(4)
            .filter(|p| {
                (0..3)
                    .map(|i| (p[i] as i32 - color[i] as i32).pow(2))
                    .sum::<i32>()
                    <= tol * tol
            })
            .count()
    }

    #[wasm_bindgen_test]
    fn the_scene_draws_yellow_quaternion_bars_and_curves_on_the_background() {
        let ctx = canvas();
        let scene = ProsConsScene::new(ctx.clone(), W, H, 1.0)
            .map_err(|_| "new")
            .expect("a scene");
        scene.draw().map_err(|_| "draw").expect("drawing works");
        let data = pixels(&ctx);
        assert_eq!(&data[0..3], &BACKGROUND, "the corner shows the background");
        let yellow = near(&data, QUATERNION_COLOR, 30);
        let blue = near(&data, MATRIX_COLOR, 30);
        assert!(yellow > 200, "quaternion yellow pixels: {yellow}");
        assert!(blue > 200, "matrix blue pixels: {blue}");
    }

    /// `readouts().errors[name]`.
    fn error(scene: &ProsConsScene, name: &str) -> f64 {
        let readouts: JsValue = scene.readouts().into();
        js_get(&js_get(&readouts, "errors"), name)
            .as_f64()
            .expect("a number")
    }

    /// `setState(patch)`: the names refused.
    fn set(scene: &mut ProsConsScene, patch: &[(&str, JsValue)]) -> Vec<String> {
        let refused: Array = scene
            .set_state(js_object(patch).unchecked_ref())
            .map_err(|_| "an object")
            .expect("an object")
            .unchecked_into();
        refused
            .iter()
            .map(|r| js_get(&r, "name").as_string().expect("a name"))
            .collect()
    }

    #[wasm_bindgen_test]
    fn switching_renormalizing_on_changes_the_pixels_and_lowers_the_readout() {
        let ctx = canvas();
        let mut scene = ProsConsScene::new(ctx.clone(), W, H, 1.0)
            .map_err(|_| "new")
            .expect("a scene");
        scene.draw().map_err(|_| "draw").expect("draw");
        let off = pixels(&ctx);
        let before = error(&scene, "quaternion");
        assert!(set(&mut scene, &[("renormalize", JsValue::TRUE)]).is_empty());
        scene.draw().map_err(|_| "draw").expect("draw");
        let on = pixels(&ctx);
        let after = error(&scene, "quaternion");
        let differ = off
            .chunks(4)
            .zip(on.chunks(4))
            .filter(|(a, b)| a != b)
            .count();
        assert!(differ > 500, "{differ} pixels changed");
        assert!(after * 10.0 < before, "{after:e} vs {before:e}");
    }

    #[wasm_bindgen_test]
    fn too_many_steps_are_refused_and_the_experiment_stays() {
        let mut scene = ProsConsScene::new(canvas(), W, H, 1.0)
            .map_err(|_| "new")
            .expect("a scene");
        let errors = |scene: &ProsConsScene| {
            let r: JsValue = scene.readouts().into();
            js_sys::JSON::stringify(&js_get(&r, "errors")).expect("json")
        };
        let before = errors(&scene);
        let axis: Array = [0.0, 0.0, 0.0]
            .iter()
            .map(|v| JsValue::from_f64(*v))
            .collect();
        assert_eq!(set(&mut scene, &[("steps", "2000000".into())]), ["steps"]);
        assert_eq!(set(&mut scene, &[("axis", axis.into())]), ["axis"]);
        assert_eq!(set(&mut scene, &[("interval", "0.5".into())]), ["interval"]);
        assert_eq!(
            set(&mut scene, &[("steps", JsValue::from_f64(1e3))]),
            ["steps"],
            "N is the link's text"
        );
        assert_eq!(errors(&scene), before, "the experiment stays");
        assert!(set(&mut scene, &[("steps", "1000".into())]).is_empty());
        assert_eq!(error(&scene, "steps"), 1e3);
        let state: JsValue = scene.state().into();
        assert_eq!(js_get(&state, "steps").as_string().as_deref(), Some("1000"));
        assert!(scene.set_state(JsValue::NULL.unchecked_ref()).is_err());
    }
}
