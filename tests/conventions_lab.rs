//! The conventions lab (crate/conventions_lab.rs): the 48 basis changes, q' = (w, det(M) M v),
//! checked against glam's own rotation of vectors; and every library row has its source.

mod common;

use std::f64::consts::PI;

use common::{assert_all_close, Rng};
use glam::{DQuat, DVec3};
use quaternion_playground::conventions_lab::{basis_changes, change_basis, lab_rows, BasisChange};
use quaternion_playground::quaternion::{components, quaternion};
use quaternion_playground::rotation::rotation_axis;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test(unsupported = test)]
fn there_are_48_distinct_signed_permutations_with_determinant_plus_or_minus_1() {
    let all = basis_changes();
    assert_eq!(all.len(), 48);
    let mut names: Vec<String> = all.iter().map(|m| m.name()).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), 48, "duplicate basis changes");
    let (mut plus, mut minus) = (0, 0);
    for m in &all {
        // The determinant by glam, an independent computation.
        let d = m.matrix().determinant();
        assert_eq!(
            d,
            m.determinant(),
            "{}: det {d} vs {}",
            m.name(),
            m.determinant()
        );
        if d > 0.0 {
            plus += 1
        } else {
            minus += 1
        }
        assert_eq!(
            BasisChange::parse(&m.name()),
            Ok(*m),
            "{} does not parse back",
            m.name()
        );
    }
    assert_eq!(
        (plus, minus),
        (24, 24),
        "24 rotations of the axes and 24 reflections"
    );
}

/// For all 48 basis changes and 200 random rotations, q' rotates M u to M R u within 1e-12.
#[wasm_bindgen_test(unsupported = test)]
fn the_converted_quaternion_rotates_m_u_to_m_r_u_for_all_48_and_200_rotations() {
    let mut rng = Rng::new(48);
    let mut worst = 0.0_f64;
    for m in basis_changes() {
        for _ in 0..200 {
            let q = rng.unit_quaternion();
            let u = rng.vector();
            let converted = change_basis(q, &m);
            let g = DQuat::from_xyzw(converted.x, converted.y, converted.z, converted.w);
            // glam rotates with its own formula: R u in the old frame, q' (M u) in the new one.
            let expected = m.apply(q * u);
            let actual = g * m.apply(u);
            let d = (actual - expected).abs().max_element();
            worst = worst.max(d);
            assert!(
                d <= 1e-12,
                "{} (det {}): q {:?} u {u:?}: q'(Mu) = {actual:?}, M(Ru) = {expected:?}, difference {d:e}",
                m.name(),
                m.determinant(),
                components(q)
            );
            assert!((g.length() - q.length()).abs() <= 1e-15);
        }
    }
    assert!(worst <= 1e-12, "largest difference {worst:e}");
}

#[wasm_bindgen_test(unsupported = test)]
fn flipping_z_negates_the_vector_part_then_flips_z_back_as_worked_by_hand() {
    let flip_z = BasisChange::parse("x, y, -z").unwrap();
    let (c, s) = ((PI / 4.0).cos(), (PI / 4.0).sin());
    // About x: M v = (s, 0, 0), det -1: (c, -s, 0, 0), the turn the other way round.
    let q = change_basis(quaternion(c, s, 0.0, 0.0), &flip_z);
    assert_all_close(
        "90 degrees about x, z flipped",
        &components(q),
        &[c, -s, 0.0, 0.0],
        0.0,
    );
    // About z: M v = (0, 0, -s), det -1: (c, 0, 0, s), the same as before.
    let q = change_basis(quaternion(c, 0.0, 0.0, s), &flip_z);
    assert_all_close(
        "90 degrees about z, z flipped",
        &components(q),
        &[c, 0.0, 0.0, s],
        0.0,
    );
    for bad in ["x,y", "x,x,z", "x,y,w", "", "x,y,z,x"] {
        let e = BasisChange::parse(bad).err().unwrap_or_default();
        assert!(e.contains("three signed axes"), "{bad}: {e}");
    }
}

/// Every row names its documentation: a test fails if a row has no source.
#[wasm_bindgen_test(unsupported = test)]
fn every_conventions_lab_row_cites_its_source() {
    let rows = lab_rows(rotation_axis(DVec3::new(1.0, 2.0, 3.0), 1.0).unwrap(), 4).unwrap();
    let targets: Vec<&str> = rows.iter().map(|r| r.target).collect();
    for expected in [
        "VGP334",
        "Unity (Quaternion)",
        "Unity.Mathematics",
        "FQuat",
        "FRotator",
        "DirectXMath",
        "GLM",
        "Eigen",
        "glTF",
    ] {
        assert!(
            targets.iter().any(|t| t.contains(expected)),
            "no row for {expected}: {targets:?}"
        );
    }
    for row in &rows {
        assert!(
            row.source.starts_with("https://") || row.source.starts_with("the lecture"),
            "{}: the source {:?} is not a documentation address or the lecture",
            row.target,
            row.source
        );
        assert!(
            row.source.len() > 20,
            "{}: source {:?}",
            row.target,
            row.source
        );
        assert!(
            !row.handedness.is_empty()
                && !row.memory_order.is_empty()
                && !row.matrix_layout.is_empty(),
            "{}",
            row.target
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn each_row_holds_the_same_physical_rotation_in_its_own_frame() {
    let q = rotation_axis(DVec3::new(1.0, -2.0, 0.5), 2.2).unwrap();
    let u = DVec3::new(0.3, -0.7, 1.1);
    for row in lab_rows(q, 6).unwrap() {
        let m = BasisChange::parse(&row.frame).unwrap();
        let [w, x, y, z] = row.quaternion;
        let local = DQuat::from_xyzw(x, y, z, w);
        let d = (local * m.apply(u) - m.apply(q * u)).abs().max_element();
        assert!(d <= 1e-12, "{}: difference {d:e}", row.target);
        // The memory order names the numbers it lists.
        let by_name = |n: &str| match n {
            "w" => w,
            "x" => x,
            "y" => y,
            _ => z,
        };
        let named: Vec<f64> = row.memory_order.split(", ").map(by_name).collect();
        assert_eq!(named, row.memory.to_vec(), "{}", row.target);
        // The 9 matrix numbers in memory are the columns of R (both row-vector-row-major and
        // column-vector-column-major libraries store them so), checked against glam.
        let r = glam::DMat3::from_quat(local);
        let cols = [r.x_axis, r.y_axis, r.z_axis];
        let expected: Vec<f64> = cols.iter().flat_map(|c| c.to_array()).collect();
        assert_all_close(row.target, &row.matrix, &expected, 1e-12);
    }
}

/// A turn counter-clockwise about up, seen from above, in the playground's right-handed +Y-up
/// frame: Unity (left-handed, clockwise-positive about +Y) and Unreal (Yaw clockwise from
/// above) both read it as -30 degrees.
#[wasm_bindgen_test(unsupported = test)]
fn thirty_degrees_about_up_is_yaw_minus_30_in_unity_and_unreal() {
    let q = rotation_axis(DVec3::Y, PI / 6.0).unwrap();
    let rows = lab_rows(q, 3).unwrap();
    let row = |name: &str| rows.iter().find(|r| r.target.contains(name)).unwrap();
    assert!(
        row("Unity (Quaternion)")
            .euler
            .starts_with("Quaternion.Euler(0.000, -30.000, 0.000)"),
        "{}",
        row("Unity (Quaternion)").euler
    );
    assert!(
        row("FRotator")
            .euler
            .starts_with("FRotator(0.000, -30.000, 0.000)"),
        "{}",
        row("FRotator").euler
    );
    assert!(
        row("glTF")
            .euler
            .starts_with("new THREE.Euler(0.000, 0.524, 0.000"),
        "{}",
        row("glTF").euler
    );
    assert_eq!(
        row("GLM").constructor,
        "glm::quat(0.966, 0.000, 0.259, 0.000)"
    );
    assert_eq!(
        row("Unity (Quaternion)").constructor,
        "new Quaternion(0.000, -0.259, 0.000, 0.966)"
    );
}
