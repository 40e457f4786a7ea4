//! Rotation: axis-angle quaternion and matrix, R_q and its row-vector transpose, matrix to
//! quaternion, axis-angle decoding and Euler angles in all 24 orders, checked by hand-derived
//! examples, identities over seeded random inputs, and glam as an independent oracle.

mod common;

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

use common::*;
use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};
use quaternion_playground::euler::{self, EulerOrder, ORDER_NAMES};
use quaternion_playground::matrix::{self, from_rows, to_rows};
use quaternion_playground::quaternion::*;
use quaternion_playground::rotation::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn quarter_turn_about_z() -> DMat4 {
    from_rows([
        [0.0, -1.0, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

#[wasm_bindgen_test(unsupported = test)]
fn rotation_axis_gives_cos_half_angle_and_sin_half_angle_axis() {
    let q = rotation_axis(DVec3::new(0.0, 0.0, 2.0), FRAC_PI_2).expect("nonzero axis");
    assert_quat(
        "90 degrees about z",
        q,
        quaternion(FRAC_1_SQRT_2, 0.0, 0.0, FRAC_1_SQRT_2),
        2e-16,
    );
    let mut rng = Rng::new(30);
    for _ in 0..SWEEP {
        let (axis, angle) = (rng.vector(), rng.range(-7.0, 7.0));
        let q = rotation_axis(axis, angle).expect("nonzero axis");
        assert_close("|rotation_axis|", norm(q), 1.0, 1e-15);
        assert_quat(
            "rotation_axis vs glam from_axis_angle",
            q,
            DQuat::from_axis_angle(axis.normalize(), angle),
            1e-15,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn rotation_axis_refuses_zero_axis_and_non_finite_angle() {
    assert_eq!(rotation_axis(DVec3::ZERO, 1.0), Err(MathError::ZeroAxis));
    assert!(matches!(
        rotation_axis(DVec3::X, f64::NAN),
        Err(MathError::NotFinite { .. })
    ));
    assert!(matches!(
        rotation_axis(DVec3::new(f64::INFINITY, 0.0, 0.0), 1.0),
        Err(MathError::NotFinite { .. })
    ));
    assert!(matches!(
        rotation_axis_matrix(DVec3::ZERO, 1.0),
        Err(MathError::ZeroAxis)
    ));
}

#[wasm_bindgen_test(unsupported = test)]
fn quarter_turn_about_z_takes_x_to_y() {
    let q = rotation_axis(DVec3::Z, FRAC_PI_2).expect("axis");
    assert_vec3(
        "q x q^-1",
        rotate_vector(q, DVec3::X).expect("unit"),
        DVec3::Y,
        1e-15,
    );
    assert_vec3(
        "q y q^-1",
        rotate_vector(q, DVec3::Y).expect("unit"),
        -DVec3::X,
        1e-15,
    );
    let third = rotation_axis(DVec3::ONE, 2.0 * PI / 3.0).expect("axis");
    assert_vec3(
        "120 degrees about (1,1,1) maps x to y",
        rotate_vector(third, DVec3::X).expect("unit"),
        DVec3::Y,
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn rotation_preserves_length_and_handedness() {
    let mut rng = Rng::new(31);
    for _ in 0..SWEEP {
        let q = rng.quaternion();
        let (a, b) = (rng.vector(), rng.vector());
        let (ra, rb) = (
            rotate_vector(q, a).expect("nonzero"),
            rotate_vector(q, b).expect("nonzero"),
        );
        assert_close("|q v q^-1| - |v|", ra.length(), a.length(), 1e-12);
        assert_close(
            "angle preserved: (Ra).(Rb) - a.b",
            ra.dot(rb),
            a.dot(b),
            1e-11,
        );
        let rc = rotate_vector(q, a.cross(b)).expect("nonzero");
        assert_vec3("R(a x b) = Ra x Rb (no mirror)", rc, ra.cross(rb), 1e-10);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn rotate_vector_matches_glam_mul_vec3() {
    let mut rng = Rng::new(32);
    for _ in 0..SWEEP {
        let (q, v) = (rng.unit_quaternion(), rng.vector());
        assert_vec3(
            "q v q^-1 vs glam",
            rotate_vector(q, v).expect("unit"),
            q.mul_vec3(v),
            1e-13,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn non_unit_quaternion_rotates_like_its_normalization() {
    let mut rng = Rng::new(33);
    for _ in 0..SWEEP {
        let (q, v) = (rng.quaternion(), rng.vector());
        let expected = rotate_vector(normalize(q).expect("nonzero"), v).expect("unit");
        assert_vec3(
            "non-unit q v q^-1",
            rotate_vector(q, v).expect("nonzero"),
            expected,
            1e-12,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn product_applies_the_right_factor_first() {
    let a = rotation_axis(DVec3::X, FRAC_PI_2).expect("axis");
    let b = rotation_axis(DVec3::Z, FRAC_PI_2).expect("axis");
    // b first: x -> y; then a (90 about x): y -> z.
    assert_vec3(
        "(ab) x = a(b x)",
        rotate_vector(hamilton_product(a, b), DVec3::X).expect("unit"),
        DVec3::Z,
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn rotation_matrices_have_the_lecture_layout_for_a_quarter_turn() {
    let q = rotation_axis(DVec3::Z, FRAC_PI_2).expect("axis");
    assert_mat4(
        "R_q",
        rotation_quaternion(q).expect("nonzero"),
        quarter_turn_about_z(),
        1e-15,
    );
    assert_mat4(
        "axis-angle matrix",
        rotation_axis_matrix(DVec3::Z, FRAC_PI_2).expect("axis"),
        quarter_turn_about_z(),
        1e-15,
    );
    let cycle = rotation_quaternion(quaternion(0.5, 0.5, 0.5, 0.5)).expect("nonzero");
    let expected = from_rows([
        [0.0, 0.0, 1.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    assert_mat4("R_q cycles x -> y -> z", cycle, expected, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn rotation_quaternion_equals_axis_angle_matrix() {
    let mut rng = Rng::new(34);
    for _ in 0..SWEEP {
        let (axis, angle) = (rng.vector(), rng.range(-7.0, 7.0));
        let from_q = rotation_quaternion(rotation_axis(axis, angle).expect("axis")).expect("unit");
        let direct = rotation_axis_matrix(axis, angle).expect("axis");
        assert_mat4("R_q vs axis-angle matrix", from_q, direct, 1e-14);
        assert_mat4(
            "R_q vs glam from_axis_angle",
            from_q,
            DMat4::from_axis_angle(axis.normalize(), angle),
            1e-14,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn rotation_quaternion_is_orthonormal_with_determinant_one() {
    let mut rng = Rng::new(35);
    for _ in 0..SWEEP {
        let q = rng.quaternion();
        let m = rotation_quaternion(q).expect("nonzero");
        let r = DMat3::from_mat4(m);
        assert_all_close(
            "R R^T = I",
            &(r * r.transpose()).to_cols_array(),
            &DMat3::IDENTITY.to_cols_array(),
            1e-14,
        );
        assert_close("det R_q", r.determinant(), 1.0, 1e-14);
        assert!(
            check_rotation_matrix(m).is_ok(),
            "R_q of {q:?} failed the rotation check"
        );
        assert_mat4(
            "R_q(q) = R_q(-q)",
            m,
            rotation_quaternion(neg(q)).expect("nonzero"),
            1e-15,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn rotation_quaternion_times_v_equals_q_v_q_inverse() {
    let mut rng = Rng::new(36);
    for _ in 0..SWEEP {
        let (q, v) = (rng.quaternion(), rng.vector());
        let [x, y, z] =
            matrix::transform_point(rotation_quaternion(q).expect("nonzero"), v.x, v.y, v.z);
        assert_vec3(
            "R_q v vs q v q^-1",
            DVec3::new(x, y, z),
            rotate_vector(q, v).expect("nonzero"),
            1e-12,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn row_vector_transpose_gives_the_same_point() {
    let mut rng = Rng::new(37);
    for _ in 0..SWEEP {
        let (q, v) = (rng.unit_quaternion(), rng.vector());
        let column = rotation_quaternion(q).expect("unit") * DVec4::new(v.x, v.y, v.z, 1.0);
        // A row vector times the transposed matrix: (v M)_c = sum_r v_r M[r][c].
        let m = to_rows(row_vector_rotation_quaternion(q).expect("unit"));
        let row: Vec<f64> = (0..4)
            .map(|c| v.x * m[0][c] + v.y * m[1][c] + v.z * m[2][c] + m[3][c])
            .collect();
        assert_all_close("v R_q^T vs R_q v", &row, &column.to_array(), 1e-13);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn matrix_to_quaternion_round_trips() {
    let mut rng = Rng::new(38);
    for _ in 0..SWEEP {
        let q = rng.unit_quaternion();
        let m = rotation_quaternion(q).expect("unit");
        let back = matrix_to_quaternion(m).expect("a rotation");
        assert!(back.w >= 0.0, "w >= 0 was promised, got {back:?}");
        assert_same_rotation("matrix -> quaternion", back, q, 1e-13);
        assert_mat4(
            "matrix -> quaternion -> matrix",
            rotation_quaternion(back).expect("unit"),
            m,
            1e-13,
        );
        assert_same_rotation("vs glam from_mat4", back, DQuat::from_mat4(&m), 1e-13);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn matrix_to_quaternion_is_precise_near_half_turns() {
    // Where w is near 0 a w-only formula divides by ~0; the pivot keeps full precision.
    for axis in [DVec3::X, DVec3::Y, DVec3::Z, DVec3::new(1.0, -2.0, 0.5)] {
        for angle in [PI, PI - 1e-9, PI + 1e-7] {
            let q = rotation_axis(axis, angle).expect("axis");
            let back =
                matrix_to_quaternion(rotation_quaternion(q).expect("unit")).expect("rotation");
            assert_same_rotation(
                &format!("half turn about {axis:?} by {angle}"),
                back,
                q,
                1e-14,
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn matrix_that_is_not_a_rotation_is_refused() {
    let cases = [
        (
            DMat4::from_diagonal(DVec4::new(2.0, 2.0, 2.0, 1.0)),
            "orthonormal",
        ),
        (
            DMat4::from_diagonal(DVec4::new(1.0, 1.0, -1.0, 1.0)),
            "determinant",
        ),
        (
            DMat4::from_translation(DVec3::new(1.0, 0.0, 0.0)),
            "last row and last column",
        ),
        (DMat4::from_cols_array(&[f64::NAN; 16]), "NaN"),
    ];
    for (m, words) in cases {
        match matrix_to_quaternion(m) {
            Err(MathError::NotARotation { reason }) => {
                assert!(reason.contains(words), "reason {reason:?} lacks {words:?}")
            }
            other => panic!("expected NotARotation for {m:?}, got {other:?}"),
        }
    }
    let nearly =
        rotation_quaternion(rotation_axis(DVec3::Y, 0.3).expect("axis")).expect("unit") * 1.0000001;
    assert!(
        matrix_to_quaternion(nearly).is_ok(),
        "an error of 1e-7 is within the tolerance"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn matrix_entries_are_read_row_by_row() {
    let m = quarter_turn_about_z();
    assert_close(
        "M[0][1]",
        matrix::entry(m, 0, 1).expect("in range"),
        -1.0,
        0.0,
    );
    assert_close(
        "M[1][0]",
        matrix::entry(m, 1, 0).expect("in range"),
        1.0,
        0.0,
    );
    assert!(matches!(
        matrix::entry(m, 4, 0),
        Err(MathError::IndexOutOfRange { .. })
    ));
    let values: Vec<f64> = (0..16).map(f64::from).collect();
    let parsed = matrix::from_row_major(&values).expect("16 finite numbers");
    assert_close(
        "row 1, col 2 is values[6]",
        matrix::entry(parsed, 1, 2).expect("in range"),
        6.0,
        0.0,
    );
    assert_all_close("round trip", &matrix::to_row_major(parsed), &values, 0.0);
    assert!(matches!(
        matrix::from_row_major(&values[..15]),
        Err(MathError::WrongLength { .. })
    ));
    assert_all_close(
        "transform_point",
        &matrix::transform_point(m, 1.0, 2.0, 3.0),
        &[-2.0, 1.0, 3.0],
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn axis_angle_decoding_round_trips() {
    let mut rng = Rng::new(39);
    for _ in 0..SWEEP {
        let (axis, angle) = (rng.direction(), rng.range(1e-3, PI - 1e-3));
        let q = rotation_axis(axis, angle).expect("axis");
        for sign in [1.0, -1.0] {
            let (a, theta) = to_axis_angle(scale(q, sign * 2.5)).expect("nonzero");
            assert_vec3("decoded axis", a, axis, 1e-12);
            assert_close("decoded angle", theta, angle, 1e-12);
        }
    }
    assert_eq!(to_axis_angle(IDENTITY).expect("nonzero"), (DVec3::X, 0.0));
    let (_, theta) = to_axis_angle(rotation_axis(DVec3::Y, 1e-10).expect("axis")).expect("nonzero");
    assert_close("tiny angle keeps precision", theta, 1e-10, 1e-24);
}

fn euler_orders() -> Vec<EulerOrder> {
    ORDER_NAMES
        .iter()
        .map(|n| EulerOrder::parse(n).expect("known order"))
        .collect()
}

#[wasm_bindgen_test(unsupported = test)]
fn all_24_euler_orders_parse_and_unknown_ones_are_refused() {
    assert_eq!(euler_orders().len(), 24);
    for order in euler_orders() {
        assert_eq!(EulerOrder::parse(&order.name()), Ok(order));
    }
    for bad in ["xyz", "XXY", "", "XYZex", "XYZW"] {
        let err = EulerOrder::parse(bad).unwrap_err();
        assert!(
            err.to_string().contains("unknown Euler order"),
            "{bad}: {err}"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn intrinsic_xyz_is_rx_ry_rz() {
    let (a, b, c) = (0.3, -0.7, 1.1);
    let expected = hamilton_product(
        hamilton_product(
            rotation_axis(DVec3::X, a).expect("x"),
            rotation_axis(DVec3::Y, b).expect("y"),
        ),
        rotation_axis(DVec3::Z, c).expect("z"),
    );
    let q = euler::from_euler(EulerOrder::parse("XYZ").expect("order"), a, b, c).expect("finite");
    assert_quat("XYZ = qx(a) qy(b) qz(c)", q, expected, 1e-15);
    let ex =
        euler::from_euler(EulerOrder::parse("ZYXEx").expect("order"), c, b, a).expect("finite");
    assert_quat("ZYXEx (c, b, a) = XYZ (a, b, c)", ex, expected, 1e-15);
}

#[wasm_bindgen_test(unsupported = test)]
fn from_euler_matches_glam_in_every_order() {
    let mut rng = Rng::new(40);
    for order in euler_orders() {
        for _ in 0..50 {
            let (a, b, c) = (
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
            );
            let q = euler::from_euler(order, a, b, c).expect("finite");
            let oracle = DQuat::from_euler(order.to_glam(), a, b, c);
            assert_same_rotation(&format!("{} vs glam", order.name()), q, oracle, 1e-14);
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn euler_round_trips_away_from_gimbal_lock() {
    let mut rng = Rng::new(41);
    for order in euler_orders() {
        for _ in 0..50 {
            let q = rng.unit_quaternion();
            let angles = euler::to_euler(q, order).expect("nonzero");
            let [a, b, c] = angles.angles;
            if order.is_proper() {
                assert!(
                    (0.0..=PI).contains(&b),
                    "{}: middle angle {b} outside [0, pi]",
                    order.name()
                );
            } else {
                assert!(
                    (-FRAC_PI_2..=FRAC_PI_2).contains(&b),
                    "{}: middle angle {b} outside [-pi/2, pi/2]",
                    order.name()
                );
            }
            let back = euler::from_euler(order, a, b, c).expect("finite");
            assert_same_rotation(&format!("{} round trip", order.name()), back, q, 1e-12);
            let (ga, gb, gc) = q.to_euler(order.to_glam());
            let glam_back = DQuat::from_euler(order.to_glam(), ga, gb, gc);
            assert_same_rotation(
                &format!("{} vs glam's to_euler", order.name()),
                back,
                glam_back,
                1e-9,
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn pitch_of_90_degrees_is_gimbal_lock() {
    for order in euler_orders() {
        let middle = if order.is_proper() { 0.0 } else { FRAC_PI_2 };
        for (a, c) in [(0.4, -0.9), (1.3, 0.2)] {
            let q = euler::from_euler(order, a, middle, c).expect("finite");
            let found = euler::to_euler(q, order).expect("nonzero");
            assert!(
                found.gimbal_lock,
                "{} at middle angle {middle} is gimbal lock",
                order.name()
            );
            let [fa, fb, fc] = found.angles;
            assert_close(
                &format!("{} locked middle angle", order.name()),
                fb,
                middle,
                1e-7,
            );
            let zeroed = if order.extrinsic { fa } else { fc };
            assert_close(
                &format!("{} angle set to 0 at lock", order.name()),
                zeroed,
                0.0,
                0.0,
            );
            let back = euler::from_euler(order, fa, fb, fc).expect("finite");
            assert_same_rotation(
                &format!("{} round trip at lock", order.name()),
                back,
                q,
                1e-9,
            );
            // One degree of freedom is lost: moving the first angle by d and the last by -d or +d
            // (which one depends on whether the two locked axes point the same way) is no change.
            let same = |sign: f64| {
                let other =
                    euler::from_euler(order, a + 0.5, middle, c + sign * 0.5).expect("finite");
                same_rotation(other, q, 1e-12).expect("nonzero")
            };
            assert!(
                same(-1.0) != same(1.0),
                "{}: exactly one trade of first and last angle keeps the rotation",
                order.name()
            );
        }
        let free = euler::from_euler(order, 0.4, if order.is_proper() { 1.0 } else { 0.3 }, -0.9)
            .expect("finite");
        assert!(
            !euler::is_gimbal_lock(free, order).expect("nonzero"),
            "{} away from lock",
            order.name()
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn euler_zyx_yaw_90_pitch_90_worked_example() {
    let q = euler::from_euler(
        EulerOrder::parse("ZYX").expect("order"),
        FRAC_PI_2,
        FRAC_PI_2,
        0.0,
    )
    .expect("finite");
    assert_quat(
        "qz(pi/2) qy(pi/2)",
        q,
        quaternion(0.5, -0.5, 0.5, 0.5),
        1e-15,
    );
    let back = euler::to_euler(q, EulerOrder::parse("ZYX").expect("order")).expect("nonzero");
    assert!(back.gimbal_lock);
    assert_all_close(
        "ZYX angles at lock",
        &back.angles,
        &[FRAC_PI_2, FRAC_PI_2, 0.0],
        1e-9,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn euler_angles_refuse_non_finite_input() {
    let order = EulerOrder::parse("XYZ").expect("order");
    assert!(matches!(
        euler::from_euler(order, f64::NAN, 0.0, 0.0),
        Err(MathError::NotFinite { .. })
    ));
    assert!(matches!(
        euler::to_euler(quaternion(0.0, 0.0, 0.0, 0.0), order),
        Err(MathError::ZeroQuaternion { .. })
    ));
}
