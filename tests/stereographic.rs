//! The stereographic projection of the unit quaternions from −1 (`crate/stereographic.rs`),
//! natively and in Chromium: every fact of issue 14, item 1, within 1e-12; the images of great
//! circles and great 2-spheres fitted by circles and spheres (the fits are this file's own
//! linear algebra) within 1e-9 over seeded random multipliers; the rule of multiplication.
//!
//! Expected values are derived by hand in the comments; glam's `DQuat::from_axis_angle` and its
//! `*` (the Hamilton product) serve as the independent oracle where a quaternion is needed.

mod common;

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use common::*;
use glam::{DQuat, DVec3};
use quaternion_playground::quaternion::{quaternion, I, IDENTITY, J, K};
use quaternion_playground::scene::Camera;
use quaternion_playground::stereographic::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// How many random multipliers the fits try (the issue asks for at least 100).
const MULTIPLIERS: usize = 120;

fn s(q: DQuat) -> DVec3 {
    stereographic(q).expect("a point other than -1")
}

#[wasm_bindgen_test(unsupported = test)]
fn one_goes_to_the_origin_and_i_j_k_to_the_unit_axes() {
    // s(1) = (0, 0, 0)/(1 + 1) = 0; s(i) = (1, 0, 0)/(1 + 0).
    assert_vec3("s(1)", s(IDENTITY), DVec3::ZERO, 1e-12);
    assert_vec3("s(i)", s(I), DVec3::X, 1e-12);
    assert_vec3("s(j)", s(J), DVec3::Y, 1e-12);
    assert_vec3("s(k)", s(K), DVec3::Z, 1e-12);
    assert_vec3("s(-i)", s(-I), -DVec3::X, 1e-12);
    // q is normalized first: 2i projects as i.
    assert_vec3("s(2i)", s(I * 2.0), DVec3::X, 1e-12);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_rotation_by_theta_about_a_lands_at_tan_theta_over_4_times_a() {
    // (cos θ/2, a sin θ/2) / (1 + cos θ/2) = a sin(θ/2)/(1 + cos(θ/2)) = a tan(θ/4).
    let mut rng = Rng::new(14);
    for _ in 0..SWEEP {
        let a = rng.direction();
        let theta = rng.range(0.0, 1.9 * TAU);
        let q = DQuat::from_axis_angle(a, theta);
        let expected = a * (theta / 4.0).tan();
        let got = s(q);
        assert_vec3(
            &format!("s(rotation {theta} about {a})"),
            got,
            expected,
            1e-12 * expected.length().max(1.0),
        );
        assert_close(
            "rotation_radius",
            rotation_radius(theta),
            (theta / 4.0).tan(),
            1e-15,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn every_rotation_lies_in_the_unit_ball_and_half_turns_on_its_surface() {
    // θ in [0, π] gives |tan(θ/4)| <= tan(π/4) = 1, with equality at θ = π.
    let mut rng = Rng::new(15);
    for _ in 0..SWEEP {
        let a = rng.direction();
        let theta = rng.range(0.0, PI);
        let r = s(DQuat::from_axis_angle(a, theta)).length();
        assert!(
            r <= 1.0 + 1e-12,
            "rotation by {theta} lands at radius {r} > 1"
        );
        let half = s(DQuat::from_axis_angle(a, PI)).length();
        assert_close("a half-turn's radius", half, 1.0, 1e-12);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn minus_q_is_the_inversion_of_q_in_the_unit_sphere() {
    // s(-q) = -v/(1 - w) and -s/|s|² = -v (1 + w)/|v|² = -v (1 + w)/((1 - w)(1 + w)): equal.
    let mut rng = Rng::new(16);
    for _ in 0..SWEEP {
        let q = rng.unit_quaternion();
        let p = s(q);
        let expected = -p / p.length_squared();
        let got = s(-q);
        let tol = 1e-12 * expected.length().max(1.0) * (1.0 + 1.0 / p.length().min(1.0));
        assert_vec3("s(-q)", got, expected, tol);
        assert_vec3(
            "inversion(s(q))",
            inversion(p).expect("p != 0"),
            expected,
            tol,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_inverse_projection_gives_the_unit_quaternion_back() {
    // s⁻¹(1, 0, 0) = (1 - 1, 2, 0, 0)/2 = i; s⁻¹(0) = 1; s⁻¹(tan(θ/4) a) = the rotation.
    assert_quat(
        "s⁻¹(x)",
        from_stereographic(DVec3::X).expect("finite"),
        I,
        1e-12,
    );
    assert_quat(
        "s⁻¹(0)",
        from_stereographic(DVec3::ZERO).expect("finite"),
        IDENTITY,
        1e-12,
    );
    let mut rng = Rng::new(17);
    for _ in 0..SWEEP {
        let q = rng.unit_quaternion();
        let back = from_stereographic(s(q)).expect("finite");
        assert_quat("s⁻¹(s(q))", back, q, 1e-12);
        assert_close("|s⁻¹(p)|", back.length(), 1.0, 1e-12);
        let p = rng.vector();
        assert_vec3(
            "s(s⁻¹(p))",
            s(from_stereographic(p).expect("finite")),
            p,
            1e-12 * p.length().max(1.0),
        );
    }
    // Far points come back near -1, with no overflow.
    let far = from_stereographic(DVec3::new(1e300, 0.0, 0.0)).expect("finite");
    assert_quat("s⁻¹(1e300 x)", far, quaternion(-1.0, 0.0, 0.0, 0.0), 1e-12);
}

#[wasm_bindgen_test(unsupported = test)]
fn minus_one_is_refused_and_its_neighbours_are_finite() {
    assert_eq!(stereographic(-IDENTITY), Err(MathError::ProjectionPoint));
    assert_eq!(
        stereographic(quaternion(-3.0, 0.0, 0.0, 0.0)),
        Err(MathError::ProjectionPoint)
    );
    assert!(
        MathError::ProjectionPoint
            .to_string()
            .contains("projection point"),
        "the message says why"
    );
    assert!(matches!(
        stereographic(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
        Err(MathError::ZeroQuaternion { .. })
    ));
    assert!(matches!(
        stereographic(quaternion(f64::NAN, 0.0, 0.0, 0.0)),
        Err(MathError::NotFinite { .. })
    ));
    // q = -1 + 1e-12 i (normalized): s = v (1 - w)/|v|² with |v| = 1e-12, 1 - w = 2: 2e12 i.
    for (e, expected) in [(1e-12, 2e12), (-1e-12, -2e12)] {
        let got = s(quaternion(-1.0, e, 0.0, 0.0));
        assert_close("s(-1 ± 1e-12 i).x", got.x, expected, 1e-12 * 2e12);
        assert!(got.is_finite());
    }
    assert!(matches!(
        from_stereographic(DVec3::new(f64::INFINITY, 0.0, 0.0)),
        Err(MathError::NotFinite { .. })
    ));
}

/// The circle through three points: centre, radius and the unit normal of its plane.
fn circumcircle(a: DVec3, b: DVec3, c: DVec3) -> (DVec3, f64, DVec3) {
    let (u, v) = (b - a, c - a);
    let n = u.cross(v);
    let centre = a
        + (v.length_squared() * n.cross(u) + u.length_squared() * v.cross(n))
            / (2.0 * n.length_squared());
    (centre, (a - centre).length(), n.normalize())
}

/// The sphere through four points: centre and radius (2 (x_i - x_0) · c = |x_i|² - |x_0|²).
fn circumsphere(p: [DVec3; 4]) -> (DVec3, f64) {
    let rows = [p[1] - p[0], p[2] - p[0], p[3] - p[0]].map(|r| 2.0 * r);
    let rhs = [1, 2, 3].map(|i| p[i].length_squared() - p[0].length_squared());
    let m = glam::DMat3::from_cols(rows[0], rows[1], rows[2]).transpose();
    let centre = m.inverse() * DVec3::from_array(rhs);
    (centre, (p[0] - centre).length())
}

fn action(rng: &mut Rng) -> Action {
    Action::from_index((rng.next_u64() % 3) as usize)
}

#[wasm_bindgen_test(unsupported = test)]
fn great_circles_multiplied_project_to_circles_within_1e_9() {
    let mut rng = Rng::new(18);
    let mut fitted = 0;
    for _ in 0..MULTIPLIERS {
        let m = rng.unit_quaternion();
        let act = action(&mut rng);
        let circle =
            GreatCircle::through(rng.unit_quaternion(), rng.unit_quaternion()).expect("two points");
        // Points within reach 20, so the fit is well conditioned; a circle too near -1 is a line
        // (checked below) and skipped here.
        let points: Vec<DVec3> = circle
            .sample(60)
            .into_iter()
            .filter_map(|p| stereographic(act.apply(m, p)).ok())
            .filter(|p| p.length() < 20.0)
            .collect();
        if points.len() < 40 {
            continue;
        }
        let n = points.len();
        let (centre, radius, normal) = circumcircle(points[0], points[n / 3], points[2 * n / 3]);
        if radius > 1e3 {
            continue;
        }
        fitted += 1;
        for p in &points {
            let tol = 1e-9 * radius.max(1.0);
            assert_close(
                "distance to the circle's centre",
                (*p - centre).length(),
                radius,
                tol,
            );
            assert_close(
                "distance to the circle's plane",
                (*p - centre).dot(normal),
                0.0,
                tol,
            );
        }
    }
    assert!(fitted >= 100, "only {fitted} circles fitted");
}

#[wasm_bindgen_test(unsupported = test)]
fn a_great_circle_through_minus_one_projects_to_a_line_through_the_origin() {
    // The circle through -1 and m passes through 1 too (it is a great circle through -1): its
    // image is the line through 0 along s(m).
    let mut rng = Rng::new(19);
    for _ in 0..MULTIPLIERS {
        let m = rng.unit_quaternion();
        let circle = GreatCircle::through(-IDENTITY, m).expect("m != ±1");
        let direction = s(m).normalize();
        for p in circle.sample(64) {
            if let Ok(x) = stereographic(p) {
                if x.length() < 1e6 {
                    let off = x - direction * x.dot(direction);
                    assert_close(
                        "distance from the line",
                        off.length(),
                        0.0,
                        1e-9 * x.length().max(1.0),
                    );
                }
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn reference_spheres_multiplied_project_to_spheres_or_planes_within_1e_9() {
    // The great 2-sphere orthogonal to n, moved by m, is the one orthogonal to n' = act(m, n)
    // (each action is an isometry of R⁴). Its image: fitted here, compared with sphere_image.
    let mut rng = Rng::new(20);
    for i in 0..MULTIPLIERS {
        let n = [IDENTITY, K, J, I][i % 4];
        let m = rng.unit_quaternion();
        let act = action(&mut rng);
        let [e1, e2, e3] = sphere_basis(n);
        let mut points = Vec::new();
        for a in 0..9 {
            for b in 0..8 {
                let (t, u) = (PI * (a as f64 + 0.5) / 9.0, TAU * b as f64 / 8.0);
                let p = e1 * t.cos() + (e2 * u.cos() + e3 * u.sin()) * t.sin();
                assert_close("<p, n>", p.dot(n), 0.0, 1e-12);
                if let Ok(x) = stereographic(act.apply(m, p)) {
                    if x.length() < 30.0 {
                        points.push(x);
                    }
                }
            }
        }
        let moved = act.apply(m, n);
        let image = sphere_image(moved).expect("unit n");
        let k = points.len();
        assert!(k >= 20, "{k} points in reach");
        let (centre, radius) =
            circumsphere([points[0], points[k / 4], points[k / 2], points[3 * k / 4]]);
        match image {
            SphereImage::Sphere { center, radius: r } if r < 1e3 => {
                let tol = 1e-9 * r.max(1.0);
                assert_vec3("the fitted centre", centre, center, tol * 10.0);
                for p in &points {
                    assert_close(
                        "distance to the sphere's centre",
                        (*p - center).length(),
                        r,
                        tol,
                    );
                }
                assert_close("the fitted radius", radius, r, tol * 10.0);
            }
            SphereImage::Sphere { center, radius: r } => {
                // Nearly a plane: the points still lie on it.
                for p in &points {
                    assert_close(
                        "distance to a large sphere",
                        (*p - center).length(),
                        r,
                        1e-9 * r,
                    );
                }
            }
            SphereImage::Plane { normal } => {
                for p in &points {
                    assert_close(
                        "distance to the plane",
                        p.dot(normal),
                        0.0,
                        1e-9 * p.length().max(1.0),
                    );
                }
            }
        }
    }
    // By hand: n = 1, the ijk sphere, is the unit sphere; n = k (the 1ij sphere) is z = 0.
    assert_eq!(
        sphere_image(IDENTITY),
        Ok(SphereImage::Sphere {
            center: DVec3::ZERO,
            radius: 1.0
        })
    );
    assert_eq!(sphere_image(K), Ok(SphereImage::Plane { normal: DVec3::Z }));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_rule_of_multiplication_for_m_equal_e_to_the_0_3_i() {
    // m = e^{0.3 i} = cos 0.3 + i sin 0.3. m j = cos 0.3 j + sin 0.3 ij = cos 0.3 j + sin 0.3 k;
    // j m = cos 0.3 j + sin 0.3 ji = cos 0.3 j - sin 0.3 k; m j m* turns j by 0.6 about i.
    let m = quaternion(0.3_f64.cos(), 0.3_f64.sin(), 0.0, 0.0);
    let (c, sn) = (0.3_f64.cos(), 0.3_f64.sin());
    assert_quat(
        "m j",
        Action::Left.apply(m, J),
        quaternion(0.0, 0.0, c, sn),
        1e-12,
    );
    assert_quat(
        "j m",
        Action::Right.apply(m, J),
        quaternion(0.0, 0.0, c, -sn),
        1e-12,
    );
    assert_quat(
        "m 1 m*",
        Action::Rotation.apply(m, IDENTITY),
        IDENTITY,
        1e-12,
    );
    assert_quat("m i m*", Action::Rotation.apply(m, I), I, 1e-12);
    let (c2, s2) = (0.6_f64.cos(), 0.6_f64.sin());
    assert_quat(
        "m j m*",
        Action::Rotation.apply(m, J),
        quaternion(0.0, 0.0, c2, s2),
        1e-12,
    );
    // In the projection: j sits at (0, 1, 0) on the unit sphere and turns about the x axis,
    // right-handed on the left, left-handed on the right.
    assert_vec3(
        "s(m j)",
        s(Action::Left.apply(m, J)),
        DVec3::new(0.0, c, sn),
        1e-12,
    );
    assert_vec3(
        "s(j m)",
        s(Action::Right.apply(m, J)),
        DVec3::new(0.0, c, -sn),
        1e-12,
    );
    // On the left, 1 goes to m along the circle 1, i: s(m) = tan(0.15) (1, 0, 0).
    assert_vec3(
        "s(m 1)",
        s(Action::Left.apply(m, IDENTITY)),
        DVec3::new(0.15_f64.tan(), 0.0, 0.0),
        1e-12,
    );
    // glam's product agrees (the oracle): m * j.
    let glam_mj = m * J;
    assert_quat("m j, glam", Action::Left.apply(m, J), glam_mj, 1e-12);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_circle_one_i_minus_one_minus_i_splits_near_minus_one() {
    // 1, i, -1, -i: the x axis. Sampled at 64 points with reach 3, the points near -1 are cut
    // and the loop is one piece from -x through 0 to +x (the closing seam joined).
    let circle = GreatCircle::through(IDENTITY, I).expect("1 and i");
    assert_quat("c(π/2) = i", circle.at(FRAC_PI_2), I, 1e-15);
    let pieces = projected_pieces(&circle.sample(64), 3.0);
    assert_eq!(pieces.len(), 1, "one piece: {pieces:?}");
    let piece = &pieces[0];
    for p in piece {
        assert!(
            p.length() <= 3.0 && p.y == 0.0 && p.z == 0.0,
            "{p} on the x axis within reach"
        );
    }
    // It runs from the far left to the far right: tan(θ/4) at the last sample within reach 3.
    let xs: Vec<f64> = piece.iter().map(|p| p.x).collect();
    assert!(
        xs.windows(2).all(|w| w[1] > w[0]),
        "increasing along the piece: {xs:?}"
    );
    assert!(xs[0] < -2.0 && *xs.last().unwrap() > 2.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn screen_runs_are_finite_and_carry_a_depth_each() {
    let camera = Camera {
        distance: 8.0,
        ..Camera::default()
    };
    // A line that reaches far behind the camera: every point that comes out is finite and in
    // front of the camera.
    let piece: Vec<DVec3> = (0..=40)
        .map(|k| DVec3::new(0.3, 0.2, -20.0 + k as f64))
        .collect();
    let runs = screen_runs(&[piece], &camera, 640.0, 480.0, 8, 0.5);
    assert!(!runs.is_empty());
    for r in &runs {
        assert!(
            r.points.len() >= 2 && r.points.len() <= 9,
            "{} points",
            r.points.len()
        );
        assert!(r.depth > 0.5 && r.depth.is_finite());
        assert!(r
            .points
            .iter()
            .all(|p| p[0].is_finite() && p[1].is_finite()));
    }
    // Each point where the camera puts it (Camera::project, the oracle for the per-run formula).
    let inside: Vec<DVec3> = (0..=40)
        .map(|k| DVec3::new(0.3, 0.2, -20.0 + k as f64))
        .filter(|p| camera.distance - camera.to_view(*p).z > 0.5)
        .collect();
    let drawn: Vec<[f64; 2]> = runs.iter().flat_map(|r| r.points.clone()).collect();
    let mut expected: Vec<[f64; 2]> = Vec::new();
    for (i, p) in inside.iter().enumerate() {
        let s = camera.project(*p, 640.0, 480.0);
        expected.push([s.x, s.y]);
        // A run's last point starts the next run too.
        if i > 0 && i % 8 == 0 && i + 1 < inside.len() {
            expected.push([s.x, s.y]);
        }
    }
    assert_eq!(drawn.len(), expected.len());
    for (d, e) in drawn.iter().zip(&expected) {
        assert_all_close("screen point", d, e, 1e-9);
    }
    // Runs join end to end: a run starts where the one before ended (the points in front of
    // the camera are one piece here).
    for w in runs.windows(2) {
        assert_eq!(w[0].points.last(), w[1].points.first(), "runs join");
    }
}
