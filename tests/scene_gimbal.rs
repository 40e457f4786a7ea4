//! The gimbal-lock scene (`gimbal`): the rings follow the Euler order, the lock at a middle angle of +-90
//! degrees makes the first and third rings turn about one axis, a quaternion turns where the
//! locked gimbal cannot, and Euler-angle interpolation strays from slerp. Expected values are
//! derived by hand (in the comments) or taken from glam as an oracle.

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use common::*;
use glam::{DQuat, DVec3, EulerRot};
use quaternion_playground::euler::{to_euler, EulerOrder, ORDER_NAMES};
use quaternion_playground::picture::{Drawn, Shape};
use quaternion_playground::scene::Camera;
use quaternion_playground::scene::ROTATION_AXIS_COLOR;
use quaternion_playground::scenes::gimbal::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const W: f64 = 480.0;
const H: f64 = 480.0;

fn deg(d: f64) -> f64 {
    d * PI / 180.0
}

fn gimbal(order: &str, angles: [f64; 3]) -> GimbalScene {
    let mut g = GimbalScene::default();
    g.set_order(order).expect("a known order");
    g.set_angles(angles).expect("finite angles");
    g
}

/// The angle of the rotation taking `p` to `q` (unit quaternions): `2 acos |p . q|`.
fn rotation_between(p: DQuat, q: DQuat) -> f64 {
    2.0 * p.dot(q).abs().min(1.0).acos()
}

#[wasm_bindgen_test(unsupported = test)]
fn rings_multiply_to_the_orientation_of_every_order_as_glam_computes_it() {
    let mut rng = Rng::new(6);
    for name in ORDER_NAMES {
        let order = EulerOrder::parse(name).expect("known");
        for _ in 0..20 {
            let angles = [
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
            ];
            let g = gimbal(name, angles);
            let oracle = DQuat::from_euler(order.to_glam(), angles[0], angles[1], angles[2]);
            assert_same_rotation(
                &format!("{name}: inner ring frame F_2 = q"),
                g.rings().frames[2],
                oracle,
                1e-12,
            );
            assert_same_rotation(
                &format!("{name}: orientation"),
                g.orientation(),
                oracle,
                1e-12,
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn intrinsic_outer_ring_turns_by_a_and_extrinsic_outer_ring_by_c() {
    // Intrinsic YXZ: q = q_y(a) q_x(b) q_z(c), outer ring a about y.
    let r = gimbal("YXZ", [0.1, 0.2, 0.3]).rings();
    assert_eq!(r.axes, [1, 0, 2]);
    assert_eq!(r.angle_of, [0, 1, 2]);
    // Extrinsic XYZEx = intrinsic ZYX with the angles reversed: q = q_z(c) q_y(b) q_x(a).
    let r = gimbal("XYZEx", [0.1, 0.2, 0.3]).rings();
    assert_eq!(r.axes, [2, 1, 0]);
    assert_eq!(r.angle_of, [2, 1, 0]);
    assert_vec3(
        "the outer ring's axis is the fixed world z",
        r.world_axes[0],
        DVec3::Z,
        0.0,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn at_pitch_90_the_first_and_third_rings_turn_about_the_same_axis() {
    // YXZ at (30, 90, 0) degrees: the outer axis is y; the inner axis is
    // Ry(30) Rx(90) e_z = Ry(30) (0, -1, 0) = (0, -1, 0): the same line, opposite sense.
    let g = gimbal("YXZ", [deg(30.0), deg(90.0), 0.0]);
    assert_eq!(g.lock(), Lock::Locked);
    let axes = g.slider_axes();
    assert_vec3("a turns about y", axes[0], DVec3::Y, 1e-15);
    assert_vec3("c turns about -y", axes[2], -DVec3::Y, 1e-15);
    // The middle axis is Ry(30) e_x = (cos 30, 0, -sin 30).
    assert_vec3(
        "b turns about Ry(30) x",
        axes[1],
        DVec3::new(deg(30.0).cos(), 0.0, -deg(30.0).sin()),
        1e-15,
    );
    // Rings are drawn perpendicular to their axes and centred at the origin, so parallel axes
    // mean the outer and inner rings are coplanar.
    let w = g.rings().world_axes;
    assert_close(
        "outer and inner ring normals are parallel",
        w[0].cross(w[2]).length(),
        0.0,
        1e-15,
    );
    assert_close("lock distance", g.lock_distance(), 0.0, 1e-15);
    assert!(
        g.angles_back().expect("unit").gimbal_lock,
        "the core's to_euler agrees"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn at_the_lock_changing_a_or_changing_c_gives_the_same_motion() {
    // Ry(a) Rx(90) Rz(c) = Ry(a) Ry(-c) Rx(90) (as Rx(90) Rz(c) Rx(-90) turns about
    // Rx(90) e_z = -e_y), so only a - c matters: (a + d, 90, c) and (a, 90, c - d) agree.
    let order = EulerRot::YXZ;
    for d in [0.1, 0.7, -1.3] {
        let via_a = gimbal("YXZ", [0.4 + d, FRAC_PI_2, -0.2]).orientation();
        let via_c = gimbal("YXZ", [0.4, FRAC_PI_2, -0.2 - d]).orientation();
        assert_same_rotation("a + d equals c - d", via_a, via_c, 1e-15);
        assert_same_rotation(
            "glam agrees",
            via_a,
            DQuat::from_euler(order, 0.4 + d - (-0.2), FRAC_PI_2, 0.0),
            1e-15,
        );
    }
    // Away from the lock the two motions differ: b = 60 degrees.
    let via_a = gimbal("YXZ", [0.5, deg(60.0), 0.0]).orientation();
    let via_c = gimbal("YXZ", [0.4, deg(60.0), -0.1]).orientation();
    assert!(
        rotation_between(via_a, via_c) > 0.05,
        "free: a and c turn about different axes"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn lock_uses_the_cores_tolerance_and_near_means_within_5_degrees() {
    let at = |b: f64| gimbal("ZYX", [0.3, b, 0.2]);
    assert_eq!(
        at(FRAC_PI_2 + 1e-9).lock(),
        Lock::Locked,
        "|cos b| = 1e-9 < 1e-7"
    );
    assert_eq!(at(-FRAC_PI_2).lock(), Lock::Locked, "pitch -90 locks too");
    assert_eq!(at(FRAC_PI_2 - 1e-3).lock(), Lock::Near, "0.06 degrees away");
    assert_eq!(at(deg(84.0)).lock(), Lock::Free, "6 degrees away");
    for b in [FRAC_PI_2 + 1e-9, FRAC_PI_2 - 1e-3, 1.0] {
        let g = at(b);
        let flag = to_euler(g.orientation(), g.order())
            .expect("unit")
            .gimbal_lock;
        assert_eq!(
            flag,
            g.lock() == Lock::Locked,
            "b = {b}: the scene and to_euler agree"
        );
    }
    // asin |cos b| is the distance from +-90 degrees: b = 60 is 30 away.
    assert_close(
        "distance from the lock",
        at(deg(60.0)).lock_distance(),
        deg(30.0),
        1e-14,
    );
    // Proper Euler orders lock at b = 0 or 180 (first and last axis the same).
    assert_eq!(gimbal("ZXZ", [0.3, 0.0, 0.2]).lock(), Lock::Locked);
    assert_eq!(gimbal("ZXZ", [0.3, FRAC_PI_2, 0.2]).lock(), Lock::Free);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_lost_axis_is_perpendicular_to_the_outer_and_middle_ring_axes() {
    // YXZ at (30, 90, 0): n = y x (cos 30, 0, -sin 30) = (-sin 30, 0, -cos 30).
    let g = gimbal("YXZ", [deg(30.0), deg(90.0), 0.0]);
    let n = g.lost_axis();
    assert_vec3(
        "lost axis",
        n,
        DVec3::new(-deg(30.0).sin(), 0.0, -deg(30.0).cos()),
        1e-15,
    );
    for axis in g.slider_axes() {
        assert_close("no slider turns about n", axis.dot(n), 0.0, 1e-15);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn a_10_degree_quaternion_turn_at_the_lock_makes_two_euler_angles_jump_90_degrees() {
    // From YXZ (30, 90, 0) turn 10 degrees about n = Ry(30) (-e_z):
    // q' = Ry(30) Rz(-10) Ry(-30) Ry(30) Rx(90) = Ry(30) Rz(-10) Rx(90), and
    // Rz(-10) Rx(90) = Ry(-90) Rx(80) Rz(-90) (both send e_z to (-sin 10, -cos 10, 0) and e_x to
    // (cos 10, -sin 10, 0)). So the angles become (-60, 80, -90): jumps (-90, -10, -90).
    let mut g = gimbal("YXZ", [deg(30.0), deg(90.0), 0.0]);
    let before = g.orientation();
    let n = g.lost_axis();
    let turn = g.turn_by_quaternion(deg(10.0)).expect("finite");
    assert_all_close(
        "jumps of a, b, c",
        &turn.jumps,
        &[deg(-90.0), deg(-10.0), deg(-90.0)],
        1e-12,
    );
    assert_all_close(
        "new angles",
        &g.angles(),
        &[deg(-60.0), deg(80.0), deg(-90.0)],
        1e-12,
    );
    assert_same_rotation(
        "q' = rotation_axis(n, 10) q (glam)",
        g.orientation(),
        DQuat::from_axis_angle(n, deg(10.0)) * before,
        1e-12,
    );
    assert_close(
        "the quaternion itself moved only 10 degrees",
        rotation_between(before, g.orientation()),
        deg(10.0),
        1e-12,
    );
    assert_eq!(g.last_turn(), Some(turn));
    g.set_angles([0.0; 3]).expect("finite");
    assert_eq!(g.last_turn(), None, "a new pose forgets the turn");
}

#[wasm_bindgen_test(unsupported = test)]
fn changing_the_order_keeps_the_orientation_and_rearranges_the_rings() {
    let mut rng = Rng::new(66);
    let mut g = gimbal("YXZ", [0.4, -0.3, 1.1]);
    for _ in 0..30 {
        let name = ORDER_NAMES[(rng.next_u64() % 24) as usize];
        let before = g.orientation();
        g.set_order(name).expect("known");
        assert_eq!(g.order().name(), name);
        assert_same_rotation(
            &format!("pose kept in {name}"),
            g.orientation(),
            before,
            1e-9,
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn euler_interpolation_lerps_each_angle_while_slerp_takes_the_short_way() {
    // The default start and end (YXZ): (-90, 80, 90) and (90, 80, -90). By hand
    // R0^-1 R1 = Rz(-90) Rx(-80) Ry(180) Rx(80) Rz(-90) = Ry(2 * 80 + 180): 20 degrees apart.
    let mut g = GimbalScene::default();
    let q0 = DQuat::from_euler(EulerRot::YXZ, deg(-90.0), deg(80.0), deg(90.0));
    let q1 = DQuat::from_euler(EulerRot::YXZ, deg(90.0), deg(80.0), deg(-90.0));
    assert_close(
        "start and end are 20 degrees apart",
        rotation_between(q0, q1),
        deg(20.0),
        1e-12,
    );
    g.set_t(0.25).expect("finite");
    assert!(g.interpolating());
    assert_all_close(
        "each angle lerped: start + t (end - start)",
        &g.angles(),
        &[deg(-45.0), deg(80.0), deg(45.0)],
        1e-15,
    );
    assert_same_rotation(
        "slerp as glam computes it",
        g.slerp_at(0.25).expect("unit"),
        q0.slerp(q1, 0.25),
        1e-12,
    );
    // Halfway the Euler path is at (0, 80, 0), while slerp is 10 degrees from both ends: they
    // differ by a half turn (glam as the oracle of both).
    let expected = rotation_between(
        DQuat::from_euler(EulerRot::YXZ, 0.0, deg(80.0), 0.0),
        q0.slerp(q1, 0.5),
    );
    assert_close(
        "gap at t = 1/2",
        g.interpolation_gap(0.5).expect("unit"),
        expected,
        1e-9,
    );
    assert!(
        expected > deg(170.0),
        "the Euler path strays far: {expected}"
    );
    assert_close(
        "no gap at the ends",
        g.interpolation_gap(1.0).expect("unit"),
        0.0,
        1e-7,
    );
    assert_eq!(g.set_t(7.0), Ok(()));
    assert_close("t is clamped to [0, 1]", g.t(), 1.0, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn playing_goes_back_and_forth_between_t_0_and_1_at_a_quarter_per_second() {
    let mut g = GimbalScene::default();
    g.advance(1.0).expect("finite");
    assert_close("paused: t stays", g.t(), 0.0, 0.0);
    g.set_playing(true);
    for _ in 0..3 {
        g.advance(1.0).expect("finite");
    }
    assert_close("3 s at 0.25/s", g.t(), 0.75, 1e-15);
    g.advance(1.0).expect("finite");
    g.advance(0.5).expect("finite");
    assert_close("bounced at 1: 1 - 0.125", g.t(), 0.875, 1e-15);
    assert_all_close(
        "the pose follows the Euler lerp",
        &g.angles(),
        &g.euler_at(0.875),
        0.0,
    );
    g.set_angles([0.0; 3]).expect("finite");
    assert!(
        !g.playing() && !g.interpolating(),
        "moving a ring stops the interpolation"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn angles_are_kept_in_minus_pi_to_pi() {
    let g = gimbal("XYZ", [deg(270.0), deg(-180.0), deg(540.0)]);
    assert_all_close("wrapped", &g.angles(), &[deg(-90.0), PI, PI], 1e-12);
    assert_close("wrap_angle(pi) stays pi", wrap_angle(PI), PI, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn an_angle_already_in_range_is_kept_bit_for_bit() {
    // (-0.7).rem_euclid(2 pi) - 2 pi is -0.7000000000000002: a typed or linked angle must not
    // drift by an ulp just by being set.
    for a in [-0.7, -3.0, 0.1, 2.5, -1e-300, 0.0] {
        let g = gimbal("XYZ", [a, a, a]);
        assert_eq!(g.angles(), [a, a, a], "angles {a} set and read back");
    }
    assert_close("wrap_angle(-pi) is pi", wrap_angle(-PI), PI, 0.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_input_keeps_the_last_good_state() {
    let mut g = gimbal("ZYX", [0.1, 0.2, 0.3]);
    let before = g.clone();
    assert!(matches!(
        g.set_angles([0.0, f64::NAN, 0.0]),
        Err(MathError::NotFinite { .. })
    ));
    assert!(matches!(
        g.set_order("XYW"),
        Err(MathError::UnknownEulerOrder { .. })
    ));
    assert_eq!(g.set_axis_angle(DVec3::ZERO, 1.0), Err(MathError::ZeroAxis));
    assert!(g.set_axis_angle(DVec3::X, f64::INFINITY).is_err());
    assert!(g.set_t(f64::NAN).is_err());
    assert!(g.set_start([f64::INFINITY, 0.0, 0.0]).is_err());
    assert!(g.set_end([0.0, 0.0, f64::NEG_INFINITY]).is_err());
    assert!(g.turn_by_quaternion(f64::NAN).is_err());
    assert!(g.advance(f64::NAN).is_err());
    assert_eq!(g, before, "nothing changed");
    assert!(matches!(
        g.frame(0.0, H, 1.0),
        Err(MathError::NotPositive { .. })
    ));
    assert!(g.frame(W, f64::NAN, 1.0).is_err());
    assert!(g.frame(W, H, 0.0).is_err(), "emphasis must be positive");
}

fn polylines_of(drawn: &[quaternion_playground::picture::Drawn], color: [u8; 3]) -> usize {
    drawn
        .iter()
        .filter(|d| matches!(d.shape, Shape::Polyline { .. }))
        .filter(|d| d.paint.stroke.map(|s| s.0) == Some(color))
        .count()
}

#[wasm_bindgen_test(unsupported = test)]
fn frame_draws_sorted_rings_a_legend_and_at_the_lock_a_banner_and_the_lost_axis() {
    let free = gimbal("YXZ", [0.3, 0.4, 0.5])
        .frame(W, H, 1.0)
        .expect("draws");
    assert!(
        free.windows(2).all(|w| w[0].depth >= w[1].depth),
        "sorted far to near"
    );
    let legend = texts(&free);
    for line in [
        "outer ring: a about Y",
        "middle ring: b about X",
        "inner ring: c about Z",
    ] {
        assert!(
            legend.iter().any(|t| t == line),
            "legend {line:?} in {legend:?}"
        );
    }
    assert!(!legend.iter().any(|t| t.contains("GIMBAL LOCK")));
    assert_eq!(
        polylines_of(&free, ROTATION_AXIS_COLOR),
        0,
        "no lost axis when free"
    );

    let locked = gimbal("YXZ", [0.3, FRAC_PI_2, 0.5])
        .frame(W, H, 1.0)
        .expect("draws");
    let words = texts(&locked);
    assert!(
        words.iter().any(|t| t.starts_with("GIMBAL LOCK")),
        "{words:?}"
    );
    assert!(words.iter().any(|t| t == "lost"));
    assert!(
        polylines_of(&locked, ROTATION_AXIS_COLOR) > 0,
        "the lost axis is drawn"
    );

    let mut g = GimbalScene::default();
    g.set_t(0.3).expect("finite");
    let interpolating = g.frame(W, H, 1.0).expect("draws");
    // Each path through its 49 samples, in runs on the near and the far side of its sphere.
    for (color, what) in [
        (EULER_COLOR, "the Euler path"),
        (SLERP_COLOR, "the slerp path"),
    ] {
        let points: usize = interpolating
            .iter()
            .filter(|d| d.paint.stroke.map(|s| (s.0, s.2)) == Some((color, 2.5)))
            .map(|d| match &d.shape {
                Shape::Polyline { points } => points.len() - 1,
                _ => 0,
            })
            .sum();
        assert_eq!(points, 48, "{what}: pieces drawn");
    }
    assert!(texts(&interpolating).iter().any(|t| t.starts_with("slerp")));
    let extrinsic = gimbal("XYZEx", [0.3, 0.4, 0.5])
        .frame(W, H, 1.0)
        .expect("draws");
    assert!(texts(&extrinsic)
        .iter()
        .any(|t| t == "outer ring: c about Z"));
    // Every point lies inside the viewport, so nothing is cut off.
    for d in &free {
        if let Shape::Polyline { points } = &d.shape {
            for p in points {
                assert!(
                    p[0] > 0.0 && p[0] < W && p[1] > 0.0 && p[1] < H,
                    "{p:?} outside"
                );
            }
        }
    }
}

/// The projection of ring `n` of `g` seen by `camera` on a W x H viewport, sampled at `k`
/// angles from its reference direction: screen points and depths, from the rings' geometry
/// (ring n is the circle of radius `RING_RADII[n]` about `world_axes[n]`).
fn ring_samples(g: &GimbalScene, camera: &Camera, n: usize, k: usize) -> Vec<([f64; 2], f64)> {
    let rings = g.rings();
    let (u, axis) = (rings.references[n], rings.world_axes[n]);
    let v = axis.cross(u);
    (0..k)
        .map(|s| {
            let phi = 2.0 * PI * s as f64 / k as f64;
            let p = camera.project((u * phi.cos() + v * phi.sin()) * RING_RADII[n], W, H);
            ([p.x, p.y], p.depth)
        })
        .collect()
}

/// The rings' bands (the 7 px strokes) in drawing order: (index in the frame, ring, points).
fn bands(drawn: &[Drawn], samples: &[Vec<([f64; 2], f64)>]) -> Vec<(usize, usize, Vec<[f64; 2]>)> {
    drawn
        .iter()
        .enumerate()
        .filter(|(_, d)| d.paint.stroke.map(|s| s.2) == Some(7.0))
        .filter_map(|(i, d)| match &d.shape {
            Shape::Polyline { points } | Shape::Polygon { points } => {
                let mut points = points.clone();
                if matches!(d.shape, Shape::Polygon { .. }) {
                    points.push(points[0]);
                }
                let ring = (0..3).find(|n| {
                    samples[*n]
                        .iter()
                        .any(|(q, _)| (q[0] - points[0][0]).hypot(q[1] - points[0][1]) < 0.05)
                })?;
                Some((i, ring, points))
            }
            _ => None,
        })
        .collect()
}

/// The distance from `p` to the segment `a b`, and where along it the nearest point is.
fn to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> (f64, f64) {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = (dx * dx + dy * dy).max(1e-18);
    let t = (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0);
    ((a[0] + t * dx - p[0]).hypot(a[1] + t * dy - p[1]), t)
}

/// Where segments `a b` and `c d` cross: the parameters along each.
fn crossing(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<(f64, f64)> {
    let r = [b[0] - a[0], b[1] - a[1]];
    let s = [d[0] - c[0], d[1] - c[1]];
    let den = r[0] * s[1] - r[1] * s[0];
    if den.abs() < 1e-12 {
        return None;
    }
    let q = [c[0] - a[0], c[1] - a[1]];
    let t = (q[0] * s[1] - q[1] * s[0]) / den;
    let u = (q[0] * r[1] - q[1] * r[0]) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)).then_some((t, u))
}

/// The depth of the plane through the origin perpendicular to `axis` under the screen point
/// `p` (a W x H viewport): the eye's ray through `p` met with the plane, in view coordinates
/// (the eye at `(0, 0, distance)` looking down -z, `focal` pixels per unit at unit depth).
/// `None` where the ray runs almost along the plane (a ring seen edge-on there).
fn plane_depth(camera: &Camera, axis: DVec3, p: [f64; 2]) -> Option<f64> {
    let focal = 0.5 * W.min(H) / (0.5 * camera.fov).tan();
    let dir = DVec3::new((p[0] - 0.5 * W) / focal, -(p[1] - 0.5 * H) / focal, -1.0);
    let eye = DVec3::new(0.0, 0.0, camera.distance);
    let n = camera.to_view(axis);
    let along = n.dot(dir) / dir.length();
    if along.abs() < 0.05 {
        return None;
    }
    let s = -n.dot(eye) / n.dot(dir);
    Some(camera.distance - (eye + dir * s).z)
}

fn posed(rng: &mut Rng) -> (GimbalScene, Camera) {
    let order = ["YXZ", "XYZ", "ZXY", "XZYEx", "YZX", "ZYXEx"][(rng.next_u64() % 6) as usize];
    let mut g = gimbal(
        order,
        [rng.range(-PI, PI), rng.range(-1.4, 1.4), rng.range(-PI, PI)],
    );
    let orbit = [rng.range(0.0, 2.0 * PI), rng.range(-1.2, 1.2)];
    let refused = quaternion_playground::scenes::Scene::set_state(
        &mut g,
        GimbalPatch {
            camera: Some(orbit),
            ..GimbalPatch::default()
        },
    );
    assert!(refused.is_empty(), "{refused:?}");
    let mut camera = default_camera();
    camera.set_orbit(orbit[0], orbit[1]).expect("finite");
    (g, camera)
}

#[wasm_bindgen_test(unsupported = test)]
fn an_interpolating_frame_draws_every_ring_in_a_third_of_the_strokes_of_one_per_piece() {
    // One stroke per piece drew the default interpolation at t = 0.35 in 594 strokes (three
    // strokes for each of a ring's 60 pieces, one for each piece of the lines and paths).
    let mut g = GimbalScene::default();
    g.set_t(0.35).expect("finite");
    let drawn = g.frame(W, H, 1.0).expect("draws");
    let strokes = drawn
        .iter()
        .filter(|d| d.paint.stroke.is_some() && !matches!(d.shape, Shape::Text { .. }))
        .count();
    assert!(strokes <= 200, "{strokes} strokes, at most 200");
    // Every point of every ring lies under its band: within half a pixel of a band's centre
    // line (the pieces are chords), the band being one of that ring's.
    let camera = default_camera();
    let samples: Vec<_> = (0..3).map(|n| ring_samples(&g, &camera, n, 720)).collect();
    let bands = bands(&drawn, &samples);
    for (n, ring) in samples.iter().enumerate() {
        for (p, _) in ring {
            let nearest = bands
                .iter()
                .filter(|b| b.1 == n)
                .flat_map(|b| b.2.windows(2).map(|w| to_segment(*p, w[0], w[1]).0))
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 0.5,
                "ring {n} at {p:?}: {nearest} px from its band"
            );
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn where_rings_cross_the_nearer_is_drawn_over_and_a_ring_is_over_the_cube_only_in_front() {
    let mut rng = Rng::new(12);
    let (mut crossings, mut over_cube, mut under_cube) = (0, 0, 0);
    for _ in 0..120 {
        let (g, camera) = posed(&mut rng);
        let drawn = g.frame(W, H, 1.0).expect("draws");
        let samples: Vec<_> = (0..3).map(|n| ring_samples(&g, &camera, n, 3600)).collect();
        let bands = bands(&drawn, &samples);
        for (i, ring_i, pi) in &bands {
            for (j, ring_j, pj) in &bands {
                if ring_i >= ring_j {
                    continue;
                }
                for a in pi.windows(2) {
                    for b in pj.windows(2) {
                        let Some((t, u)) = crossing(a[0], a[1], b[0], b[1]) else {
                            continue;
                        };
                        let x = [
                            a[0][0] + t * (a[1][0] - a[0][0]),
                            a[0][1] + t * (a[1][1] - a[0][1]),
                        ];
                        let _ = u;
                        let axes = g.rings().world_axes;
                        let (Some(di), Some(dj)) = (
                            plane_depth(&camera, axes[*ring_i], x),
                            plane_depth(&camera, axes[*ring_j], x),
                        ) else {
                            continue;
                        };
                        // Rings of radii 0.3 apart cross at least that far apart in depth (in
                        // the middle of the screen); nearer than 0.05, either order would do.
                        if (di - dj).abs() < 0.05 {
                            continue;
                        }
                        crossings += 1;
                        let later_is_nearer = (j > i) == (dj < di);
                        assert!(
                            later_is_nearer,
                            "rings {ring_i} (depth {di:.3}, drawn {i} at {}) and {ring_j} (depth {dj:.3}, drawn {j} at {}) cross at {x:?}; {:?} {:?}",
                            drawn[*i].depth, drawn[*j].depth, a, b
                        );
                    }
                }
            }
        }
        // The cube's faces: a ring (radius at least 1.3, beyond the cube's corners at 0.78) is
        // wholly in front of the cube where it passes nearer than its centre, else behind.
        let faces: Vec<(usize, Vec<[f64; 2]>)> = drawn
            .iter()
            .enumerate()
            .filter_map(|(k, d)| match (&d.shape, d.paint.fill) {
                (Shape::Polygon { points }, Some(_)) => Some((k, points.clone())),
                _ => None,
            })
            .collect();
        let inside = |p: [f64; 2], poly: &[[f64; 2]]| {
            let mut sign = 0.0;
            for k in 0..poly.len() {
                let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
                let c = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
                if c.abs() < 1e-9 {
                    continue;
                }
                if sign == 0.0 {
                    sign = c.signum();
                } else if c.signum() != sign {
                    return false;
                }
            }
            true
        };
        for (i, ring, points) in &bands {
            for w in points.windows(2) {
                let mid = [0.5 * (w[0][0] + w[1][0]), 0.5 * (w[0][1] + w[1][1])];
                let Some(depth) = plane_depth(&camera, g.rings().world_axes[*ring], mid) else {
                    continue;
                };
                for (k, face) in &faces {
                    if !inside(mid, face) {
                        continue;
                    }
                    if depth < camera.distance {
                        over_cube += 1;
                        assert!(i > k, "ring {ring} in front of the cube (depth {depth:.3}) drawn before face {k}");
                    } else {
                        under_cube += 1;
                        assert!(
                            i < k,
                            "ring {ring} behind the cube (depth {depth:.3}) drawn after face {k}"
                        );
                    }
                }
            }
        }
    }
    println!("{crossings} crossings, {over_cube} over, {under_cube} under");
    assert!(crossings > 200, "{crossings} crossings looked at");
    assert!(
        over_cube > 50 && under_cube > 50,
        "{over_cube} pieces over the cube, {under_cube} under"
    );
}

mod contract {
    use super::*;
    use crate::common::contract::*;
    use quaternion_playground::record::Field;
    use quaternion_playground::scenes::Scene;

    /// Every field changed; the angles past a whole turn and out of (-pi, pi], as typed.
    fn given() -> GimbalState {
        GimbalState {
            euler: "ZXY".into(),
            angles: [7.0, -4.0, 0.25],
            start: [0.1, 0.2, 7.5],
            end: [-6.5, 0.4, 2.5],
            t: 0.6,
            interpolate: true,
            camera: [1.25, -0.5],
            play: true,
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_state_comes_back_exactly_as_given() {
        contract_holds::<GimbalScene>(given());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_defaults_are_yxz_at_30_25_15_degrees_with_the_near_lock_interpolation() {
        let d = GimbalScene::defaults();
        assert_eq!(d.euler, "YXZ");
        assert_eq!(d.angles, [30.0, 25.0, 15.0].map(deg));
        assert_eq!(d.start, [-90.0, 80.0, 90.0].map(deg));
        assert_eq!(d.end, [90.0, 80.0, -90.0].map(deg));
        assert_eq!((d.t, d.interpolate, d.play), (0.0, false, false));
        assert_eq!(d.camera, default_camera().orbit_angles());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn angles_out_of_range_stay_as_given_and_the_rings_use_them_wrapped() {
        let mut s = GimbalScene::default();
        let refused = s.set_state(GimbalPatch {
            angles: Some([deg(390.0), deg(-200.0), deg(15.0)]),
            ..Default::default()
        });
        assert!(refused.is_empty());
        assert_eq!(s.state().angles, [deg(390.0), deg(-200.0), deg(15.0)]);
        // 390 - 360 = 30; -200 + 360 = 160; 15 in range, kept bit for bit.
        let r = s.readouts();
        assert_all_close(
            "wrapped",
            &r.angles,
            &[deg(30.0), deg(160.0), deg(15.0)],
            1e-14,
        );
        assert_eq!(r.angles[2], deg(15.0));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_bad_order_or_a_non_finite_number_is_refused_by_name_and_the_value_stays() {
        let mut s = GimbalScene::default();
        let cases = [
            (
                GimbalPatch {
                    euler: Some("XYW".into()),
                    ..Default::default()
                },
                "euler",
                "unknown Euler order",
            ),
            (
                GimbalPatch {
                    angles: Some([0.0, f64::NAN, 0.0]),
                    ..Default::default()
                },
                "angles",
                "angle b must be a finite number",
            ),
            (
                GimbalPatch {
                    start: Some([f64::INFINITY, 0.0, 0.0]),
                    ..Default::default()
                },
                "start",
                "the start angle a",
            ),
            (
                GimbalPatch {
                    end: Some([0.0, 0.0, f64::NEG_INFINITY]),
                    ..Default::default()
                },
                "end",
                "the end angle c",
            ),
            (
                GimbalPatch {
                    t: Some(f64::NAN),
                    ..Default::default()
                },
                "t",
                "finite",
            ),
            (
                GimbalPatch {
                    camera: Some([f64::NAN, 0.0]),
                    ..Default::default()
                },
                "camera",
                "the camera yaw",
            ),
        ];
        for (patch, name, words) in cases {
            refuses(&mut s, patch, name, words);
        }
        // One bad field does not stop the others.
        let refused = s.set_state(GimbalPatch {
            euler: Some("nope".into()),
            t: Some(0.5),
            ..Default::default()
        });
        assert_eq!(refused.len(), 1);
        assert_eq!(s.state().euler, "YXZ");
        assert_eq!((s.state().t, s.state().interpolate), (0.5, true));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn angles_alone_leave_the_interpolation_and_t_or_play_alone_show_it() {
        let mut s = GimbalScene::default();
        s.set_state(GimbalPatch {
            t: Some(0.25),
            ..Default::default()
        });
        assert!(s.state().interpolate, "t shows the interpolation");
        s.set_state(GimbalPatch {
            angles: Some([0.1, 0.2, 0.3]),
            ..Default::default()
        });
        assert!(!s.state().interpolate, "a pose leaves it");
        assert_eq!(s.readouts().angles, [0.1, 0.2, 0.3]);
        s.set_state(GimbalPatch {
            play: Some(true),
            ..Default::default()
        });
        assert!(s.state().interpolate && s.state().play, "play shows it");
        // Changing only the order re-expresses the given pose in the new order.
        s.set_state(GimbalPatch {
            interpolate: Some(false),
            play: Some(false),
            ..Default::default()
        });
        assert_eq!(s.readouts().angles, [0.1, 0.2, 0.3], "back at the pose");
        let before = s.orientation();
        s.set_state(GimbalPatch {
            euler: Some("XYZEx".into()),
            ..Default::default()
        });
        assert_same_rotation("the cube stays", s.orientation(), before, 1e-9);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_readouts_at_the_lock_are_the_lectures_numbers() {
        // YXZ at (30, 90, 0) degrees. The factors are q_y(30) = (cos 15, 0, sin 15, 0),
        // q_x(90) = (cos 45, sin 45, 0, 0) and q_z(0) = 1. Their product, with
        // (w1, v1)(w2, v2) = (w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2) and
        // (0, s15, 0) x (s45, 0, 0) = (0, 0, -s15 s45):
        // q = (c15 c45, c15 s45, s15 c45, -s15 s45).
        // The lock test is cos b = cos 90 = 0 (6e-17 in floating point): locked. a turns about
        // y, c about Ry(30) Rx(90) e_z = (0, -1, 0), b about Ry(30) e_x = (cos 30, 0, -sin 30);
        // the lost axis n = y x (cos 30, 0, -sin 30) = (-sin 30, 0, -cos 30).
        let mut s = GimbalScene::default();
        let refused = s.set_state(GimbalPatch {
            angles: Some([deg(30.0), deg(90.0), 0.0]),
            ..Default::default()
        });
        assert!(refused.is_empty());
        let r = s.readouts();
        let (c15, s15, c45, s45) = (
            deg(15.0).cos(),
            deg(15.0).sin(),
            deg(45.0).cos(),
            deg(45.0).sin(),
        );
        assert_all_close(
            "q",
            &r.q,
            &[c15 * c45, c15 * s45, s15 * c45, -s15 * s45],
            1e-15,
        );
        let names: Vec<(&str, &str, &str)> = r
            .rings
            .iter()
            .map(|g| (g.name.as_str(), g.axis.as_str(), g.angle.as_str()))
            .collect();
        assert_eq!(
            names,
            [
                ("outer", "Y", "a"),
                ("middle", "X", "b"),
                ("inner", "Z", "c")
            ]
        );
        assert_all_close("q_y(30)", &r.rings[0].factor, &[c15, 0.0, s15, 0.0], 1e-15);
        assert_all_close("q_x(90)", &r.rings[1].factor, &[c45, s45, 0.0, 0.0], 1e-15);
        assert_all_close("q_z(0)", &r.rings[2].factor, &[1.0, 0.0, 0.0, 0.0], 0.0);
        assert_eq!(r.lock, "locked");
        assert!(!r.proper);
        assert_close("cos b", r.lock_test, 0.0, 1e-16);
        assert_close("at the lock", r.lock_distance, 0.0, 1e-15);
        assert!(r.back_locked, "toEuler flags the lock");
        assert_all_close("a about y", &r.axis_a, &[0.0, 1.0, 0.0], 1e-15);
        assert_all_close("c about -y", &r.axis_c, &[0.0, -1.0, 0.0], 1e-15);
        let (c30, s30) = (deg(30.0).cos(), deg(30.0).sin());
        assert_all_close("b", &r.axis_b, &[c30, 0.0, -s30], 1e-15);
        assert_all_close("n", &r.lost_axis, &[-s30, 0.0, -c30], 1e-15);
        assert_eq!(r.turn, None);
        // A 10 degree turn about n: the angles jump by (-90, -10, -90) degrees (derived in
        // a_10_degree_quaternion_turn_at_the_lock_makes_two_euler_angles_jump_90_degrees).
        s.turn_by_quaternion(deg(10.0)).expect("finite");
        let turn = s.readouts().turn.expect("a turn");
        assert_all_close("axis", &turn.axis, &[-s30, 0.0, -c30], 1e-15);
        assert_eq!(turn.angle, deg(10.0));
        assert_all_close(
            "jumps",
            &turn.jumps,
            &[deg(-90.0), deg(-10.0), deg(-90.0)],
            1e-12,
        );
        // At t = 1/4 of the default interpolation each angle is lerped:
        // (-90, 80, 90) + (180, 0, -180) / 4 = (-45, 80, 45).
        let mut s = GimbalScene::default();
        s.set_state(GimbalPatch {
            t: Some(0.25),
            ..Default::default()
        });
        let r = s.readouts();
        let oracle = DQuat::from_euler(EulerRot::YXZ, deg(-45.0), deg(80.0), deg(45.0));
        assert_same_rotation(
            "Euler lerp",
            DQuat::from_array([
                r.euler_lerp[1],
                r.euler_lerp[2],
                r.euler_lerp[3],
                r.euler_lerp[0],
            ]),
            oracle,
            1e-12,
        );
        assert_all_close(
            "the pose is the lerp",
            &r.angles,
            &[deg(-45.0), deg(80.0), deg(45.0)],
            1e-14,
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_records_declare_their_link_names_and_typescript_types() {
        let fields = declared_fields::<GimbalState>();
        assert_eq!(fields[0], "euler: string");
        assert_eq!(fields[1], "angles: [number, number, number]");
        assert_eq!(fields[5], "interpolate: boolean");
        assert_eq!(fields.len(), 8);
        let names = value_names(&given().to_value());
        let declared: Vec<&str> = fields
            .iter()
            .map(|f| f.split(':').next().unwrap())
            .collect();
        assert_eq!(names, declared);
        let readouts = declared_fields::<GimbalReadouts>();
        assert!(readouts.contains(&"rings: GimbalRing[]".to_string()));
        assert!(readouts.contains(&"turn: GimbalTurn | null".to_string()));
    }
}

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use super::*;
    use crate::common::browser::{canvas, pixel};
    use crate::common::browser::{js_get, js_numbers, js_object};
    use js_sys::Array;
    use quaternion_playground::bindings::GimbalScene;
    use quaternion_playground::picture::BACKGROUND;
    use wasm_bindgen::{JsCast, JsValue};

    fn set(scene: &mut GimbalScene, patch: &[(&str, JsValue)]) -> Array {
        scene
            .set_state(js_object(patch).unchecked_ref())
            .map_err(|_| "setState")
            .expect("an object")
            .unchecked_into()
    }

    #[wasm_bindgen_test]
    fn gimbal_scene_draws_the_outer_ring_in_the_colour_of_its_axis() {
        let ctx = canvas(W as u32, H as u32);
        let mut scene = GimbalScene::new(ctx.clone(), W, H, 1.0)
            .map_err(|_| "new")
            .expect("a scene");
        // XYZ at rest: the outer ring turns about x, so it lies in the y-z plane. Put the camera
        // on the +x axis (yaw pi/2, pitch 0) so that ring faces the camera as a circle.
        let refused = set(
            &mut scene,
            &[
                ("euler", JsValue::from_str("XYZ")),
                ("angles", js_numbers(&[0.0, 0.0, 0.0])),
                ("camera", js_numbers(&[FRAC_PI_2, 0.0])),
            ],
        );
        assert_eq!(refused.length(), 0);
        scene.draw().map_err(|_| "draw").expect("draws");
        assert_eq!(
            pixel(&ctx, 2.0, H - 2.0),
            BACKGROUND,
            "corner shows the background"
        );
        // Camera on +x looking at the origin: the outer ring (radius 1.9) passes straight above
        // the centre at 1.9 world units, focal / distance pixels per unit.
        let camera = default_camera();
        let focal = 0.5 * H / (0.5 * camera.fov).tan();
        let top = H / 2.0 - focal * RING_RADII[0] / camera.distance;
        let rgb = pixel(&ctx, W / 2.0, top);
        assert!(
            rgb[0] > rgb[1] && rgb[0] > rgb[2],
            "outer ring about x is red there: {rgb:?}"
        );
        let refused = set(
            &mut scene,
            &[
                ("angles", js_numbers(&[f64::NAN, 0.0, 0.0])),
                ("euler", JsValue::from_str("nope")),
            ],
        );
        let names: Vec<String> = refused
            .iter()
            .map(|r| js_get(&r, "name").as_string().unwrap_or_default())
            .collect();
        assert_eq!(
            names,
            ["euler", "angles"],
            "NaN and an unknown order refused"
        );
        let state: JsValue = scene.state().into();
        assert_eq!(js_get(&state, "euler").as_string().as_deref(), Some("XYZ"));
    }

    #[wasm_bindgen_test]
    fn the_class_gives_named_readouts_and_turns_by_a_quaternion() {
        let ctx = canvas(200, 200);
        let mut scene = GimbalScene::new(ctx, 200.0, 200.0, 1.0)
            .map_err(|_| "new")
            .expect("a scene");
        set(
            &mut scene,
            &[("angles", js_numbers(&[deg(390.0), deg(90.0), 0.0]))],
        );
        let state: JsValue = scene.state().into();
        let angles: Array = js_get(&state, "angles").unchecked_into();
        assert_eq!(
            angles.get(0).as_f64(),
            Some(deg(390.0)),
            "as given, not wrapped"
        );
        let r: JsValue = scene.readouts().into();
        assert_eq!(js_get(&r, "lock").as_string().as_deref(), Some("locked"));
        assert!(js_get(&r, "turn").is_null(), "no turn yet");
        let rings: Array = js_get(&r, "rings").unchecked_into();
        assert_eq!(
            js_get(&rings.get(0), "axis").as_string().as_deref(),
            Some("Y")
        );
        scene
            .turn_by_quaternion(None)
            .map_err(|_| "turn")
            .expect("finite");
        let r: JsValue = scene.readouts().into();
        let jumps: Array = js_get(&js_get(&r, "turn"), "jumps").unchecked_into();
        assert_close(
            "jump of a",
            jumps.get(0).as_f64().unwrap_or(0.0),
            deg(-90.0),
            1e-12,
        );
        assert!(scene.turn_by_quaternion(Some(f64::NAN)).is_err());
        assert!(
            scene.set_axis_angle(0.0, 0.0, 0.0, 1.0).is_err(),
            "the zero axis"
        );
    }
}
