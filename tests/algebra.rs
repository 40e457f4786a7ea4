//! Complex numbers and quaternion algebra: the lecture's formulas with worked examples, and the
//! identities of the algebra swept over seeded random inputs, compared with glam where glam has
//! the operation. Runs natively (`cargo test`) and in Chromium (`wasm-pack test`).

mod common;

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, FRAC_PI_4, PI};

use common::*;
use glam::{DQuat, DVec3, DVec4};
use quaternion_playground::complex::Complex;
use quaternion_playground::quaternion::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn c(re: f64, im: f64) -> Complex {
    Complex::new(re, im)
}

fn assert_complex(what: &str, actual: Complex, expected: Complex, tol: f64) {
    assert_all_close(
        what,
        &[actual.re, actual.im],
        &[expected.re, expected.im],
        tol,
    );
}

// ---- complex numbers ----

#[wasm_bindgen_test(unsupported = test)]
fn complex_addition_and_subtraction_work_per_part() {
    assert_complex(
        "(1+2i)+(3+4i)",
        c(1.0, 2.0).add(c(3.0, 4.0)),
        c(4.0, 6.0),
        0.0,
    );
    assert_complex(
        "(1+2i)-(3+4i)",
        c(1.0, 2.0).sub(c(3.0, 4.0)),
        c(-2.0, -2.0),
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn complex_product_follows_ac_minus_bd() {
    assert_complex(
        "(1+2i)(3+4i)",
        c(1.0, 2.0).mul(c(3.0, 4.0)),
        c(-5.0, 10.0),
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn i_squared_is_minus_one() {
    assert_complex("i*i", Complex::I.mul(Complex::I), c(-1.0, 0.0), 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn complex_quotient_follows_the_lecture_formula() {
    let q = c(1.0, 2.0).div(c(3.0, 4.0)).expect("nonzero divisor");
    assert_complex("(1+2i)/(3+4i) = 11/25 + 2/25 i", q, c(0.44, 0.08), 1e-16);
}

#[wasm_bindgen_test(unsupported = test)]
fn dividing_by_complex_zero_is_an_error() {
    assert_eq!(
        c(1.0, 2.0).div(Complex::ZERO),
        Err(MathError::ZeroComplexDivisor)
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn z_times_its_conjugate_is_abs_squared() {
    let mut rng = Rng::new(1);
    for _ in 0..SWEEP {
        let z = c(rng.range(-4.0, 4.0), rng.range(-4.0, 4.0));
        let p = z.mul(z.conjugate());
        assert_close("Im(z z*)", p.im, 0.0, 0.0);
        assert_close("Re(z z*) - |z|^2", p.re, z.abs() * z.abs(), 1e-13);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn polar_form_round_trips() {
    let mut rng = Rng::new(2);
    for _ in 0..SWEEP {
        let z = c(rng.range(-4.0, 4.0), rng.range(-4.0, 4.0));
        let (r, theta) = z.to_polar();
        assert!(theta > -PI && theta <= PI, "arg {theta} outside (-pi, pi]");
        assert_complex(
            "from_polar(to_polar(z))",
            Complex::from_polar(r, theta),
            z,
            1e-14,
        );
    }
    assert_complex(
        "2 at pi/2 is 2i",
        Complex::from_polar(2.0, FRAC_PI_2),
        c(0.0, 2.0),
        1e-15,
    );
    assert_close("arg(i)", Complex::I.arg(), FRAC_PI_2, 0.0);
    assert_close("|3+4i|", c(3.0, 4.0).abs(), 5.0, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn complex_product_adds_angles_and_multiplies_lengths() {
    let mut rng = Rng::new(3);
    for _ in 0..SWEEP {
        let (r1, t1, r2, t2) = (
            rng.range(0.1, 3.0),
            rng.range(-1.5, 1.5),
            rng.range(0.1, 3.0),
            rng.range(-1.5, 1.5),
        );
        let product = Complex::from_polar(r1, t1).mul(Complex::from_polar(r2, t2));
        assert_complex(
            "z1 z2 = r1 r2 cis(t1 + t2)",
            product,
            Complex::from_polar(r1 * r2, t1 + t2),
            1e-14,
        );
        let quotient = Complex::from_polar(r1, t1)
            .div(Complex::from_polar(r2, t2))
            .expect("nonzero");
        assert_complex(
            "z1/z2 = r1/r2 cis(t1 - t2)",
            quotient,
            Complex::from_polar(r1 / r2, t1 - t2),
            1e-13,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn multiplying_by_i_turns_a_quarter() {
    let z = c(3.0, 1.0);
    let turned = z.mul(Complex::I);
    assert_complex("i(3 + i) = -1 + 3i", turned, c(-1.0, 3.0), 0.0);
    assert_close(
        "the angle grows by pi/2",
        turned.arg() - z.arg(),
        FRAC_PI_2,
        1e-15,
    );
}

// ---- quaternion algebra ----

#[wasm_bindgen_test(unsupported = test)]
fn quaternion_addition_is_componentwise() {
    let p = quaternion(1.0, 2.0, 3.0, 4.0);
    let q = quaternion(5.0, 6.0, 7.0, 8.0);
    assert_quat("p + q", add(p, q), quaternion(6.0, 8.0, 10.0, 12.0), 0.0);
    assert_quat("p - q", sub(p, q), quaternion(-4.0, -4.0, -4.0, -4.0), 0.0);
    assert_quat("2p", scale(p, 2.0), quaternion(2.0, 4.0, 6.0, 8.0), 0.0);
    assert_quat("-p", neg(p), quaternion(-1.0, -2.0, -3.0, -4.0), 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn hamilton_product_matches_worked_example() {
    let p = quaternion(1.0, 2.0, 3.0, 4.0);
    let q = quaternion(5.0, 6.0, 7.0, 8.0);
    assert_quat(
        "pq",
        hamilton_product(p, q),
        quaternion(-60.0, 12.0, 30.0, 24.0),
        0.0,
    );
    assert_quat(
        "qp",
        hamilton_product(q, p),
        quaternion(-60.0, 20.0, 14.0, 32.0),
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn ij_is_k() {
    assert_quat("ij", hamilton_product(I, J), K, 0.0);
    assert_quat("jk", hamilton_product(J, K), I, 0.0);
    assert_quat("ki", hamilton_product(K, I), J, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn ji_is_minus_k() {
    assert_quat("ji", hamilton_product(J, I), neg(K), 0.0);
    assert_quat("kj", hamilton_product(K, J), neg(I), 0.0);
    assert_quat("ik", hamilton_product(I, K), neg(J), 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn i_j_k_squared_and_ijk_are_minus_one() {
    let minus_one = from_scalar(-1.0);
    for (name, b) in [("i", I), ("j", J), ("k", K)] {
        assert_quat(&format!("{name}^2"), hamilton_product(b, b), minus_one, 0.0);
    }
    assert_quat(
        "ijk",
        hamilton_product(hamilton_product(I, J), K),
        minus_one,
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn scalars_and_vectors_embed_as_quaternions() {
    assert_quat(
        "s = (s, 0)",
        from_scalar(2.5),
        quaternion(2.5, 0.0, 0.0, 0.0),
        0.0,
    );
    assert_quat(
        "u = (0, u)",
        from_vector(DVec3::new(1.0, 2.0, 3.0)),
        quaternion(0.0, 1.0, 2.0, 3.0),
        0.0,
    );
    assert_quat("1 = (1, 0)", IDENTITY, quaternion(1.0, 0.0, 0.0, 0.0), 0.0);
    // A product of two pure quaternions is (-u.v, u x v).
    let (u, v) = (DVec3::new(1.0, 2.0, 3.0), DVec3::new(-2.0, 0.5, 4.0));
    let uv = hamilton_product(from_vector(u), from_vector(v));
    let c = u.cross(v);
    assert_quat(
        "uv = (-u.v, u x v)",
        uv,
        quaternion(-u.dot(v), c.x, c.y, c.z),
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn hamilton_product_equals_glam_mul() {
    let mut rng = Rng::new(10);
    for _ in 0..SWEEP {
        let (p, q) = (rng.quaternion(), rng.quaternion());
        assert_quat(
            "hamilton_product vs glam p * q",
            hamilton_product(p, q),
            p * q,
            1e-13,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn hamilton_product_is_associative() {
    let mut rng = Rng::new(11);
    for _ in 0..SWEEP {
        let (p, q, r) = (rng.quaternion(), rng.quaternion(), rng.quaternion());
        let left = hamilton_product(hamilton_product(p, q), r);
        let right = hamilton_product(p, hamilton_product(q, r));
        assert_quat("(pq)r vs p(qr)", left, right, 1e-12);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn hamilton_product_is_not_commutative() {
    let mut rng = Rng::new(12);
    for _ in 0..SWEEP {
        let (p, q) = (rng.quaternion(), rng.quaternion());
        let (pq, qp) = (hamilton_product(p, q), hamilton_product(q, p));
        // pq - qp = (0, 2 v_p x v_q): zero only for parallel vector parts.
        let cross = vector_part(p).cross(vector_part(q)) * 2.0;
        assert_quat(
            "pq - qp = (0, 2 v x v')",
            sub(pq, qp),
            from_vector(cross),
            1e-12,
        );
        assert!(
            cross.length() > 1e-6,
            "random vector parts came out parallel: {p:?} {q:?}"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn norm_of_product_is_product_of_norms() {
    let mut rng = Rng::new(13);
    for _ in 0..SWEEP {
        let (p, q) = (rng.quaternion(), rng.quaternion());
        assert_close(
            "|pq| - |p||q|",
            norm(hamilton_product(p, q)),
            norm(p) * norm(q),
            1e-12,
        );
    }
    assert_close(
        "|(1,2,3,4)|",
        norm(quaternion(1.0, 2.0, 3.0, 4.0)),
        30f64.sqrt(),
        1e-15,
    );
    assert_close(
        "|q|^2",
        norm_squared(quaternion(1.0, 2.0, 3.0, 4.0)),
        30.0,
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn norm_does_not_overflow_or_underflow() {
    assert_close(
        "|(3e200, 4e200, 0, 0)| / 1e200",
        norm(quaternion(3e200, 4e200, 0.0, 0.0)) / 1e200,
        5.0,
        1e-14,
    );
    assert_close(
        "|(3e-200, 4e-200, 0, 0)| * 1e200",
        norm(quaternion(3e-200, 4e-200, 0.0, 0.0)) * 1e200,
        5.0,
        1e-14,
    );
    let inv = inverse(quaternion(1e200, 0.0, 0.0, 0.0)).expect("nonzero");
    assert_close("(1e200)^-1 * 1e200", inv.w * 1e200, 1.0, 1e-14);
}

#[wasm_bindgen_test(unsupported = test)]
fn conjugate_of_product_reverses_the_order() {
    let mut rng = Rng::new(14);
    for _ in 0..SWEEP {
        let (p, q) = (rng.quaternion(), rng.quaternion());
        let left = conjugate(hamilton_product(p, q));
        let right = hamilton_product(conjugate(q), conjugate(p));
        assert_quat("(pq)* vs q* p*", left, right, 1e-12);
    }
    assert_quat(
        "(1,2,3,4)*",
        conjugate(quaternion(1.0, 2.0, 3.0, 4.0)),
        quaternion(1.0, -2.0, -3.0, -4.0),
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn q_times_conjugate_is_norm_squared() {
    let mut rng = Rng::new(15);
    for _ in 0..SWEEP {
        let q = rng.quaternion();
        assert_quat(
            "q q* = |q|^2",
            hamilton_product(q, conjugate(q)),
            from_scalar(norm_squared(q)),
            1e-12,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn q_times_inverse_is_one() {
    let mut rng = Rng::new(16);
    for _ in 0..SWEEP {
        let q = rng.quaternion();
        let inv = inverse(q).expect("random quaternion is nonzero");
        assert_quat("q q^-1", hamilton_product(q, inv), IDENTITY, 1e-14);
        assert_quat("q^-1 q", hamilton_product(inv, q), IDENTITY, 1e-14);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn inverse_of_1_2_3_4_is_conjugate_over_30() {
    let inv = inverse(quaternion(1.0, 2.0, 3.0, 4.0)).expect("nonzero");
    assert_quat(
        "(1,2,3,4)^-1",
        inv,
        scale(quaternion(1.0, -2.0, -3.0, -4.0), 1.0 / 30.0),
        1e-16,
    );
    // glam's inverse is the conjugate: times q it gives |q|^2 = 30, not 1.
    let q = quaternion(1.0, 2.0, 3.0, 4.0);
    assert_quat(
        "glam: q * q.inverse()",
        q * q.inverse(),
        from_scalar(30.0),
        1e-13,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn inverse_of_unit_quaternion_is_its_conjugate() {
    let mut rng = Rng::new(17);
    for _ in 0..SWEEP {
        let q = rng.unit_quaternion();
        assert_quat("q^-1 vs q*", inverse(q).expect("unit"), conjugate(q), 1e-15);
        assert_quat(
            "q^-1 vs glam inverse (unit q)",
            inverse(q).expect("unit"),
            q.inverse(),
            1e-15,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn zero_quaternion_has_no_inverse_and_no_direction() {
    let zero = quaternion(0.0, 0.0, 0.0, 0.0);
    assert!(matches!(
        inverse(zero),
        Err(MathError::ZeroQuaternion { .. })
    ));
    assert!(matches!(
        normalize(zero),
        Err(MathError::ZeroQuaternion { .. })
    ));
    assert!(matches!(log(zero), Err(MathError::ZeroQuaternion { .. })));
    assert!(matches!(
        pow(zero, 0.5),
        Err(MathError::ZeroQuaternion { .. })
    ));
    assert!(matches!(
        rotate_vector(zero, DVec3::X),
        Err(MathError::ZeroQuaternion { .. })
    ));
    let message = inverse(zero).unwrap_err().to_string();
    assert!(message.contains("zero quaternion"), "message: {message}");
}

#[wasm_bindgen_test(unsupported = test)]
fn normalize_gives_norm_one() {
    let mut rng = Rng::new(18);
    for _ in 0..SWEEP {
        let q = rng.quaternion();
        let n = normalize(q).expect("nonzero");
        assert_close("|q/|q||", norm(n), 1.0, 1e-15);
        assert_quat("normalize vs glam", n, q.normalize(), 1e-15);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn product_matrix_times_q_equals_pq() {
    let mut rng = Rng::new(19);
    for _ in 0..SWEEP {
        let (p, q) = (rng.quaternion(), rng.quaternion());
        let column = DVec4::from_array(components(q));
        let product = product_matrix(p) * column;
        assert_all_close(
            "P q vs pq",
            &product.to_array(),
            &components(hamilton_product(p, q)),
            1e-12,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn product_matrix_has_the_lecture_layout() {
    let m = product_matrix(quaternion(1.0, 2.0, 3.0, 4.0));
    let rows: Vec<f64> = (0..4).flat_map(|r| m.row(r).to_array()).collect();
    let expected = [
        1.0, -2.0, -3.0, -4.0, 2.0, 1.0, -4.0, 3.0, 3.0, 4.0, 1.0, -2.0, 4.0, -3.0, 2.0, 1.0,
    ];
    assert_all_close("rows of P", &rows, &expected, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn dot_product_of_unit_quaternions_is_cos_of_their_angle() {
    assert_close(
        "(1,2,3,4).(5,6,7,8)",
        dot(
            quaternion(1.0, 2.0, 3.0, 4.0),
            quaternion(5.0, 6.0, 7.0, 8.0),
        ),
        70.0,
        0.0,
    );
    let a = quaternion(1.0, 0.0, 0.0, 0.0);
    let b = quaternion(FRAC_PI_4.cos(), 0.0, 0.0, FRAC_PI_4.sin());
    assert_close("cos(pi/4)", dot(a, b), FRAC_PI_4.cos(), 1e-16);
}

#[wasm_bindgen_test(unsupported = test)]
fn exp_of_log_is_the_quaternion() {
    let mut rng = Rng::new(20);
    for _ in 0..SWEEP {
        let q = rng.quaternion();
        let back = exp(log(q).expect("nonzero"));
        assert_quat("exp(log q)", back, q, 1e-13);
    }
    for q in [
        quaternion(2.0, 0.0, 0.0, 0.0),
        quaternion(-3.0, 0.0, 0.0, 0.0),
        quaternion(-3.0, 1e-9, 0.0, 0.0),
    ] {
        assert_quat(
            "exp(log q) on the real axis",
            exp(log(q).expect("nonzero")),
            q,
            1e-14,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn exp_of_pure_quaternion_is_rotation_quaternion() {
    let e = exp(quaternion(0.0, FRAC_PI_2, 0.0, 0.0));
    assert_quat("exp(pi/2 i) = i", e, I, 1e-16);
    assert_quat(
        "exp(1) = e",
        exp(from_scalar(1.0)),
        from_scalar(std::f64::consts::E),
        1e-15,
    );
    // Near v = 0 the sin|v|/|v| factor must not lose precision.
    let tiny = exp(quaternion(0.0, 1e-9, 0.0, 0.0));
    assert_quat("exp(1e-9 i)", tiny, quaternion(1.0, 1e-9, 0.0, 0.0), 1e-20);
}

#[wasm_bindgen_test(unsupported = test)]
fn log_of_negative_real_uses_the_x_axis() {
    let l = log(from_scalar(-1.0)).expect("nonzero");
    assert_quat("log(-1) = pi i", l, quaternion(0.0, PI, 0.0, 0.0), 1e-16);
    let root = pow(from_scalar(-1.0), 0.5).expect("nonzero");
    assert_quat("(-1)^(1/2) = i", root, I, 1e-16);
    assert_quat(
        "log(2)",
        log(from_scalar(2.0)).expect("nonzero"),
        from_scalar(2f64.ln()),
        1e-16,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn integer_powers_are_repeated_products() {
    let mut rng = Rng::new(21);
    for _ in 0..SWEEP {
        let q = rng.quaternion();
        let q2 = hamilton_product(q, q);
        let q3 = hamilton_product(q2, q);
        assert_quat("q^2", pow(q, 2.0).expect("nonzero"), q2, 1e-11);
        assert_quat("q^3", pow(q, 3.0).expect("nonzero"), q3, 1e-10);
        assert_quat("q^0 = 1", pow(q, 0.0).expect("nonzero"), IDENTITY, 1e-15);
        assert_quat(
            "q^-1",
            pow(q, -1.0).expect("nonzero"),
            inverse(q).expect("nonzero"),
            1e-13,
        );
        assert_quat(
            "(q^(1/2))^2",
            pow(pow(q, 0.5).expect("nonzero"), 2.0).expect("nonzero"),
            q,
            1e-12,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn pow_refuses_non_finite_exponent() {
    assert!(matches!(pow(I, f64::NAN), Err(MathError::NotFinite { .. })));
    assert!(matches!(
        pow(I, f64::INFINITY),
        Err(MathError::NotFinite { .. })
    ));
}

#[wasm_bindgen_test(unsupported = test)]
fn same_rotation_accepts_minus_q_but_equals_does_not() {
    let q = normalize(quaternion(1.0, 2.0, 3.0, 4.0)).expect("nonzero");
    assert!(!equals(q, neg(q), DEFAULT_EPS), "equals is component-wise");
    assert!(same_rotation(q, neg(q), DEFAULT_EPS).expect("nonzero"));
    assert!(
        same_rotation(quaternion(2.0, 4.0, 6.0, 8.0), q, DEFAULT_EPS).expect("nonzero"),
        "a scaled q is the same rotation"
    );
    assert!(equals(q, add(q, from_scalar(1e-10)), DEFAULT_EPS));
    assert!(!equals(q, add(q, from_scalar(1e-8)), DEFAULT_EPS));
    assert!(same_rotation(q, from_scalar(0.0), 1e-9).is_err());
}

#[wasm_bindgen_test(unsupported = test)]
fn non_finite_components_are_named_in_the_error() {
    let bad = DQuat::from_xyzw(0.0, f64::NAN, 0.0, 1.0);
    let message = check_finite("q", bad).unwrap_err().to_string();
    assert!(
        message.contains("q.y") && message.contains("finite"),
        "message: {message}"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn extreme_but_finite_magnitudes_keep_their_direction() {
    let a = FRAC_1_SQRT_2;
    for m in [1e-310, 1e-200, 1e200, 1.7e308] {
        let q = quaternion(m, 0.0, 0.0, m);
        assert_quat(
            &format!("normalize at {m:e}"),
            normalize(q).expect("nonzero"),
            quaternion(a, 0.0, 0.0, a),
            1e-15,
        );
        assert_vec3(
            &format!("rotate at {m:e}"),
            rotate_vector(q, DVec3::X).expect("nonzero"),
            DVec3::Y,
            1e-15,
        );
        if m > 1e-300 && m < 1e300 {
            let inv = inverse(q).expect("nonzero");
            assert_quat(
                &format!("q q^-1 at {m:e}"),
                hamilton_product(q, inv),
                IDENTITY,
                1e-15,
            );
            let l = log(q).expect("nonzero");
            assert_all_close(
                &format!("log direction at {m:e}"),
                &[l.x, l.y, l.z],
                &[0.0, 0.0, FRAC_PI_4],
                1e-15,
            );
        }
    }
}
