//! The f32 batch kernels (crate/batch.rs) against the f64 core and glam's f64 types as oracles,
//! natively and in Chromium (where they run on simd128). Tolerances are per assertion: f32 has
//! a relative precision of 6e-8, and a result built from a few products of unit-sized numbers
//! is off by a few times that; each tolerance below says why it is what it is.

mod common;

use std::f64::consts::FRAC_PI_4;

use common::*;
use glam::{DQuat, DVec3, Quat};
use quaternion_playground::batch::*;
use quaternion_playground::interpolation::{self, Path};
use quaternion_playground::matrix::to_row_major;
use quaternion_playground::quaternion::{components, hamilton_product, quaternion, rotate_vector};
use quaternion_playground::rotation::rotation_quaternion;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Sizes that cover the empty batch, fewer than one SIMD group, exact groups and remainders.
const SIZES: [usize; 8] = [0, 1, 3, 4, 5, 8, 17, 257];

/// `[w, x, y, z]` of an f64 quaternion, rounded to f32.
fn f32s(q: DQuat) -> [f32; 4] {
    components(q).map(|c| c as f32)
}

/// The f32 quaternion at `i` of an interleaved buffer, widened to f64 (w, x, y, z).
fn at(buf: &[f32], i: usize) -> DQuat {
    let s = &buf[4 * i..4 * i + 4];
    quaternion(s[0] as f64, s[1] as f64, s[2] as f64, s[3] as f64)
}

/// `n` unit quaternions, interleaved, as f32, and the same values (already rounded) in f64.
fn unit_batch(rng: &mut Rng, n: usize) -> (Vec<f32>, Vec<DQuat>) {
    let mut buf = Vec::with_capacity(4 * n);
    for _ in 0..n {
        buf.extend(f32s(rng.unit_quaternion()));
    }
    let exact = (0..n).map(|i| at(&buf, i)).collect();
    (buf, exact)
}

/// Splits an interleaved buffer into the planes w, x, y, z.
fn planes(buf: &[f32]) -> [Vec<f32>; 4] {
    let n = buf.len() / 4;
    [0, 1, 2, 3].map(|c| (0..n).map(|i| buf[4 * i + c]).collect())
}

#[wasm_bindgen_test(unsupported = test)]
fn product_of_worked_example_is_exact() {
    // (1, 2, 3, 4)(5, 6, 7, 8) = (-60, 12, 30, 24): integers, exact in f32 too.
    let mut out = [0.0_f32; 8];
    hamilton_products(
        &[1.0, 2.0, 3.0, 4.0, 0.0, 1.0, 0.0, 0.0],
        &[5.0, 6.0, 7.0, 8.0, 0.0, 0.0, 1.0, 0.0],
        &mut out,
    )
    .expect("lengths match");
    // The second pair is ij = k.
    assert_eq!(out, [-60.0, 12.0, 30.0, 24.0, 0.0, 0.0, 0.0, 1.0]);
}

#[wasm_bindgen_test(unsupported = test)]
fn products_match_the_f64_core_and_glam() {
    let mut rng = Rng::new(501);
    for n in SIZES {
        let (a, ea) = unit_batch(&mut rng, n);
        let (b, eb) = unit_batch(&mut rng, n);
        let mut out = vec![0.0; 4 * n];
        hamilton_products(&a, &b, &mut out).expect("lengths match");
        for i in 0..n {
            let core = hamilton_product(ea[i], eb[i]);
            // Each component sums 4 products of numbers in [-1, 1]: 4 roundings of at most
            // 6e-8 each, plus the final one; 5e-7 leaves room.
            assert_quat(
                &format!("a_{i} b_{i} vs the core, n = {n}"),
                at(&out, i),
                core,
                5e-7,
            );
            assert_quat(
                &format!("a_{i} b_{i} vs glam f64, n = {n}"),
                at(&out, i),
                ea[i] * eb[i],
                5e-7,
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn products_of_general_quaternions_are_relatively_exact() {
    let mut rng = Rng::new(502);
    let n = 100;
    let a: Vec<f32> = (0..n).flat_map(|_| f32s(rng.quaternion())).collect();
    let b: Vec<f32> = (0..n).flat_map(|_| f32s(rng.quaternion())).collect();
    let mut out = vec![0.0; 4 * n];
    hamilton_products(&a, &b, &mut out).expect("lengths match");
    for i in 0..n {
        let expected = at(&a, i) * at(&b, i);
        // Components up to 3: the error scales with |a||b| (up to 36).
        let tol = 4e-7 * at(&a, i).length() * at(&b, i).length();
        assert_quat(&format!("general a_{i} b_{i}"), at(&out, i), expected, tol);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn soa_products_equal_the_interleaved_ones() {
    let mut rng = Rng::new(503);
    for n in SIZES {
        let (a, ea) = unit_batch(&mut rng, n);
        let (b, eb) = unit_batch(&mut rng, n);
        let [aw, ax, ay, az] = planes(&a);
        let [bw, bx, by, bz] = planes(&b);
        let mut o = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let [ow, ox, oy, oz] = &mut o;
        hamilton_products_soa([&aw, &ax, &ay, &az], [&bw, &bx, &by, &bz], [ow, ox, oy, oz])
            .expect("lengths match");
        for i in 0..n {
            let got = quaternion(
                o[0][i] as f64,
                o[1][i] as f64,
                o[2][i] as f64,
                o[3][i] as f64,
            );
            assert_quat(
                &format!("SoA a_{i} b_{i}, n = {n}"),
                got,
                hamilton_product(ea[i], eb[i]),
                5e-7,
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn rotating_x_by_quarter_turn_about_z_gives_y() {
    let (s, c) = FRAC_PI_4.sin_cos();
    let q = Quat::from_xyzw(0.0, 0.0, s as f32, c as f32);
    let mut out = [9.0_f32; 6];
    rotate_vectors(q, &[1.0, 0.0, 0.0, 0.0, 0.0, 2.0], &mut out).expect("lengths match");
    // R_q for 90 degrees about z: x -> y, and z stays; entries of R_q are off by ~1e-7.
    assert_all_close(
        "90 degrees about z of (1,0,0) and (0,0,2)",
        &out.map(f64::from),
        &[0.0, 1.0, 0.0, 0.0, 0.0, 2.0],
        3e-7,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn rotations_match_the_core_in_both_layouts() {
    let mut rng = Rng::new(504);
    for n in SIZES {
        // A non-unit quaternion: it must rotate as q/|q|.
        let q64 = rng.unit_quaternion() * 2.5;
        let q = Quat::from_xyzw(q64.x as f32, q64.y as f32, q64.z as f32, q64.w as f32);
        let q_exact = DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64);
        let v: Vec<f32> = (0..n)
            .flat_map(|_| rng.vector().to_array().map(|c| c as f32))
            .collect();
        let mut out = vec![0.0; 3 * n];
        rotate_vectors(q, &v, &mut out).expect("lengths match");
        let [vx, vy, vz] = [0, 1, 2].map(|c| (0..n).map(|i| v[3 * i + c]).collect::<Vec<f32>>());
        let mut soa = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let [sx, sy, sz] = &mut soa;
        rotate_vectors_soa(q, [&vx, &vy, &vz], [sx, sy, sz]).expect("lengths match");
        for i in 0..n {
            let vi = DVec3::new(v[3 * i] as f64, v[3 * i + 1] as f64, v[3 * i + 2] as f64);
            let expected = rotate_vector(q_exact, vi).expect("nonzero q");
            let got = DVec3::new(
                out[3 * i] as f64,
                out[3 * i + 1] as f64,
                out[3 * i + 2] as f64,
            );
            let got_soa = DVec3::new(soa[0][i] as f64, soa[1][i] as f64, soa[2][i] as f64);
            // |v| < 9: R_q entries off by ~2e-7 times |v|, plus 3 roundings of the sum.
            let tol = 4e-7 * vi.length().max(1.0);
            assert_vec3(
                &format!("interleaved R_q v_{i}, n = {n}"),
                got,
                expected,
                tol,
            );
            assert_vec3(&format!("SoA R_q v_{i}, n = {n}"), got_soa, expected, tol);
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_matches_the_core_sin_formula() {
    let mut rng = Rng::new(505);
    for n in SIZES {
        let (a, ea) = unit_batch(&mut rng, n);
        let (b, eb) = unit_batch(&mut rng, n);
        for t in [0.0, 0.25, 0.5, 0.9, 1.0, 1.5, -0.5] {
            let mut out = vec![0.0; 4 * n];
            slerp(&a, &b, t as f32, &mut out).expect("lengths match");
            for i in 0..n {
                let expected = interpolation::slerp(ea[i], eb[i], t, Path::Shortest).expect("unit");
                // glam's f32 slerp takes Omega from a polynomial acos (DirectXMath's, error
                // about 1e-7 rad) and sin in f32; 2e-6 covers the f32 rounding of the weights.
                assert_quat(
                    &format!("slerp(a_{i}, b_{i}, {t}), n = {n}"),
                    at(&out, i),
                    expected,
                    2e-6,
                );
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn slerp_of_nearly_equal_and_opposite_inputs_stays_finite_and_short() {
    let p = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 1.0);
    let near = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 1.0 + 1e-6);
    let a: Vec<f32> = [p, p, p].iter().flat_map(|q| f32s(*q)).collect();
    // b: equal, nearly equal, and -p (the same rotation: the short way stays at p).
    let b: Vec<f32> = [p, near, -p].iter().flat_map(|q| f32s(*q)).collect();
    let mut out = vec![0.0; 12];
    slerp(&a, &b, 0.5, &mut out).expect("lengths match");
    for i in 0..3 {
        // All three midpoints are p itself, up to 1e-6 rad / 2 of turn and f32 rounding.
        assert_same_rotation(&format!("midpoint {i}"), at(&out, i), p, 1e-6);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn nlerp_matches_the_core() {
    let mut rng = Rng::new(506);
    for n in SIZES {
        let (a, ea) = unit_batch(&mut rng, n);
        let (b, eb) = unit_batch(&mut rng, n);
        for t in [0.0, 0.3, 0.5, 1.0, 2.0] {
            let mut out = vec![0.0; 4 * n];
            nlerp(&a, &b, t as f32, &mut out).expect("lengths match");
            for i in 0..n {
                let expected = interpolation::nlerp(ea[i], eb[i], t).expect("nonzero");
                // A lerp and a normalization: a few roundings of numbers up to 3 (t = 2), over
                // a norm that can be as small as ~0.7; 1e-6.
                assert_quat(
                    &format!("nlerp(a_{i}, b_{i}, {t}), n = {n}"),
                    at(&out, i),
                    expected,
                    1e-6,
                );
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn matrices_are_r_q_row_by_row() {
    // The README's example: 90 degrees about z, row by row.
    let (s, c) = FRAC_PI_4.sin_cos();
    let mut out = [0.0_f32; 16];
    to_matrices(&[c as f32, 0.0, 0.0, s as f32], &mut out).expect("lengths match");
    let expected = [
        0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    assert_all_close("R_q of 90 about z", &out.map(f64::from), &expected, 3e-7);

    let mut rng = Rng::new(507);
    for n in SIZES {
        let (q, eq) = unit_batch(&mut rng, n);
        let mut m = vec![0.0; 16 * n];
        to_matrices(&q, &mut m).expect("lengths match");
        for i in 0..n {
            let expected = to_row_major(rotation_quaternion(eq[i]).expect("unit"));
            let got: Vec<f64> = m[16 * i..16 * i + 16].iter().map(|v| *v as f64).collect();
            // Entries 2xy - 2wz etc.: 2 products and a difference, plus f32 rounding of the
            // not exactly unit input (the core normalizes, the kernel does not): 1e-6.
            assert_all_close(&format!("R_q of q_{i}, n = {n}"), &got, &expected, 1e-6);
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn wrong_lengths_are_errors_and_leave_the_output_alone() {
    let four = [1.0_f32, 0.0, 0.0, 0.0];
    let eight = [1.0_f32; 8];
    let mut out = [7.0_f32; 4];
    let mut out8 = [7.0_f32; 8];
    let not_multiple = |e: MathError| matches!(e, MathError::NotAMultiple { .. });
    let wrong = |e: MathError| matches!(e, MathError::WrongLength { .. });

    assert!(not_multiple(
        hamilton_products(&four[..3], &four[..3], &mut out[..3]).unwrap_err()
    ));
    assert!(wrong(
        hamilton_products(&four, &eight, &mut out).unwrap_err()
    ));
    assert!(wrong(
        hamilton_products(&eight, &eight, &mut out).unwrap_err()
    ));
    assert!(wrong(slerp(&four, &eight, 0.5, &mut out).unwrap_err()));
    assert!(wrong(nlerp(&four, &four, 0.5, &mut out8).unwrap_err()));
    assert!(wrong(to_matrices(&four, &mut out8).unwrap_err()));
    assert!(not_multiple(
        rotate_vectors(Quat::IDENTITY, &four, &mut out).unwrap_err()
    ));
    assert!(wrong(
        rotate_vectors(Quat::IDENTITY, &four[..3], &mut out).unwrap_err()
    ));
    let (x, y) = ([0.0_f32; 4], [0.0_f32; 3]);
    let (mut ox, mut oy, mut oz) = ([0.0_f32; 4], [0.0_f32; 4], [0.0_f32; 4]);
    assert!(wrong(
        rotate_vectors_soa(Quat::IDENTITY, [&x, &y, &x], [&mut ox, &mut oy, &mut oz]).unwrap_err()
    ));
    assert_eq!(out, [7.0; 4], "a refused call writes nothing");
    assert_eq!(out8, [7.0; 8], "a refused call writes nothing");
    let message = hamilton_products(&four[..3], &four[..3], &mut out[..3])
        .unwrap_err()
        .to_string();
    assert!(message.contains("multiple of 4"), "message: {message}");
}

#[wasm_bindgen_test(unsupported = test)]
fn nan_propagates_to_its_own_pair_only() {
    let a = [f32::NAN, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    let b = [1.0_f32, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
    let mut out = [0.0_f32; 8];
    hamilton_products(&a, &b, &mut out).expect("lengths match");
    assert!(
        out[..4].iter().any(|v| v.is_nan()),
        "the NaN pair gives NaN: {out:?}"
    );
    assert_eq!(
        &out[4..],
        &[0.0, 1.0, 0.0, 0.0],
        "1 * i = i, untouched by the NaN next door"
    );

    let mut v = [0.0_f32; 6];
    rotate_vectors(Quat::IDENTITY, &[f32::NAN, 0.0, 0.0, 1.0, 2.0, 3.0], &mut v).expect("lengths");
    assert!(v[0].is_nan(), "the NaN vector stays NaN: {v:?}");
    assert_eq!(
        &v[3..],
        &[1.0, 2.0, 3.0],
        "the identity leaves the other vector alone"
    );

    rotate_vectors(
        Quat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        &[1.0, 2.0, 3.0],
        &mut v[..3],
    )
    .expect("lengths");
    assert!(
        v[..3].iter().all(|c| c.is_nan()),
        "the zero quaternion gives NaN: {v:?}"
    );
}
