//! The spinning-object scene: its geometry natively (projection, depth order, back faces), and
//! in Chromium the renderer's real pixels read back from a canvas.

mod common;

use std::f64::consts::FRAC_PI_2;

use common::*;
use glam::{DQuat, DVec3};
use quaternion_playground::picture::{Drawn, Shape};
use quaternion_playground::quaternion::IDENTITY;
use quaternion_playground::rotation::rotation_axis;
use quaternion_playground::scene::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const W: f64 = 240.0;
const H: f64 = 180.0;

#[wasm_bindgen_test(unsupported = test)]
fn origin_projects_to_the_centre_of_the_viewport() {
    let camera = Camera::default();
    let p = camera.project(DVec3::ZERO, W, H);
    assert_all_close("origin on screen", &[p.x, p.y], &[W / 2.0, H / 2.0], 1e-12);
    assert_close(
        "origin depth is the camera distance",
        p.depth,
        camera.distance,
        1e-12,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn camera_without_orbit_sees_x_right_y_up() {
    let camera = Camera {
        yaw: 0.0,
        pitch: 0.0,
        ..Camera::default()
    };
    let focal = 0.5 * H / (0.5 * camera.fov).tan();
    let right = camera.project(DVec3::X, W, H);
    assert_all_close(
        "x goes right by focal / distance",
        &[right.x, right.y],
        &[W / 2.0 + focal / camera.distance, H / 2.0],
        1e-12,
    );
    let up = camera.project(DVec3::Y, W, H);
    assert!(up.y < H / 2.0, "y is up, screen y grows down: {}", up.y);
    let tall = camera.project(DVec3::X, 100.0, 300.0);
    let tall_focal = 0.5 * 100.0 / (0.5 * camera.fov).tan();
    assert_close(
        "a tall viewport scales by its width",
        tall.x,
        50.0 + tall_focal / camera.distance,
        1e-12,
    );
    let near = camera.project(DVec3::Z, W, H);
    assert_close(
        "z points at the viewer",
        near.depth,
        camera.distance - 1.0,
        1e-12,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn positive_yaw_moves_the_camera_towards_x() {
    let camera = Camera {
        yaw: FRAC_PI_2,
        pitch: 0.0,
        ..Camera::default()
    };
    let p = camera.project(DVec3::X, W, H);
    assert_close(
        "+x is nearest after a quarter yaw",
        p.depth,
        camera.distance - 1.0,
        1e-12,
    );
}

/// The cube's faces as (depth, facing the camera), told apart by their fill opacity.
fn faces(drawn: &[Drawn]) -> Vec<(f64, bool)> {
    drawn
        .iter()
        .filter(|d| matches!(d.shape, Shape::Polygon { .. }))
        .map(|d| {
            let alpha = d.paint.fill.map(|f| f.1).unwrap_or(0.0);
            assert!(
                alpha == FRONT_FACE_ALPHA || alpha == BACK_FACE_ALPHA,
                "face opacity {alpha}"
            );
            (d.depth, alpha == FRONT_FACE_ALPHA)
        })
        .collect()
}

#[wasm_bindgen_test(unsupported = test)]
fn frame_is_sorted_far_to_near_with_six_faces_and_three_labels() {
    let camera = Camera::default();
    let mut rng = Rng::new(60);
    for _ in 0..50 {
        let q = rng.unit_quaternion();
        let drawn = spinner_frame(q, DVec3::Y, &camera, W, H).expect("unit");
        assert!(
            drawn.windows(2).all(|w| w[0].depth >= w[1].depth),
            "not sorted far to near"
        );
        let faces = faces(&drawn);
        assert_eq!(faces.len(), 6);
        let front = faces.iter().filter(|f| f.1).count();
        assert!(
            (1..=3).contains(&front),
            "a cube shows one to three faces, got {front}"
        );
        let labels = drawn
            .iter()
            .filter(|d| matches!(d.shape, Shape::Text { .. }))
            .count();
        assert_eq!(labels, 3);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn face_towards_the_camera_is_front_and_the_opposite_is_back() {
    let camera = Camera {
        yaw: 0.0,
        pitch: 0.0,
        ..Camera::default()
    };
    let drawn = spinner_frame(IDENTITY, DVec3::Y, &camera, W, H).expect("unit");
    let faces = faces(&drawn);
    // Looking straight down -z: only the +z face (nearest, depth distance - 0.8) faces us.
    let front: Vec<_> = faces.iter().filter(|f| f.1).collect();
    assert_eq!(front.len(), 1, "faces: {faces:?}");
    assert_close(
        "the front face is the +z face",
        front[0].0,
        camera.distance - 0.8,
        1e-12,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn spinner_turns_at_its_speed_about_its_axis() {
    let mut s = Spinner::default();
    s.set_axis(DVec3::new(0.0, 0.0, 3.0)).expect("nonzero");
    s.set_speed(FRAC_PI_2).expect("finite");
    s.advance(1.0).expect("finite");
    assert_close("angle after 1 s at pi/2 rad/s", s.angle(), FRAC_PI_2, 1e-15);
    assert_quat(
        "orientation",
        s.orientation(),
        rotation_axis(DVec3::Z, FRAC_PI_2).expect("axis"),
        1e-15,
    );
    s.advance(-2.0).expect("finite");
    assert_close(
        "angles wrap into [0, 2 pi)",
        s.angle(),
        3.0 * FRAC_PI_2,
        1e-15,
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_spinner_input_keeps_the_last_good_state() {
    let mut s = Spinner::default();
    s.set_axis(DVec3::X).expect("nonzero");
    s.set_speed(1.0).expect("finite");
    assert_eq!(s.set_axis(DVec3::ZERO), Err(MathError::ZeroAxis));
    assert!(s.set_speed(f64::NAN).is_err());
    assert!(s.advance(f64::INFINITY).is_err());
    assert_vec3("axis kept", s.axis(), DVec3::X, 0.0);
    assert_close("speed kept", s.speed(), 1.0, 0.0);
    assert!(spinner_frame(
        DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        DVec3::X,
        &Camera::default(),
        W,
        H
    )
    .is_err());
    assert!(
        check_viewport(0.0, 10.0, 1.0).is_err() && check_viewport(10.0, 10.0, f64::NAN).is_err()
    );
}

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use super::*;
    use crate::common::browser::{canvas, pixel};
    use quaternion_playground::renderer::{draw, Viewport, BACKGROUND};

    /// The screen point 3/4 of the way along body axis `axis` (outside the cube).
    fn along_axis(camera: &Camera, axis: DVec3, scale: f64) -> (f64, f64) {
        let p = camera.project(axis * 1.3, W, H);
        (p.x * scale, p.y * scale)
    }

    fn dominant(rgb: [u8; 3]) -> usize {
        (0..3).max_by_key(|i| rgb[*i]).unwrap_or(0)
    }

    #[wasm_bindgen_test]
    fn renderer_draws_x_red_y_green_z_blue_on_the_background() {
        let ctx = canvas(W as u32, H as u32);
        let camera = Camera::default();
        let drawn =
            spinner_frame(IDENTITY, DVec3::new(1.0, 1.0, 0.0), &camera, W, H).expect("unit");
        draw(
            &ctx,
            &drawn,
            Viewport {
                width: W,
                height: H,
                pixel_ratio: 1.0,
                emphasis: 1.0,
            },
        )
        .expect("drawing works");
        assert_eq!(
            pixel(&ctx, 2.0, 2.0),
            BACKGROUND,
            "corner shows the background"
        );
        for (axis, channel) in [(DVec3::X, 0), (DVec3::Y, 1), (DVec3::Z, 2)] {
            let (x, y) = along_axis(&camera, axis, 1.0);
            let rgb = pixel(&ctx, x, y);
            assert_eq!(
                dominant(rgb),
                channel,
                "pixel at ({x:.1}, {y:.1}) on the {axis:?} axis is {rgb:?}"
            );
        }
    }

    #[wasm_bindgen_test]
    fn renderer_is_sharp_at_pixel_ratio_two() {
        let ctx = canvas(2 * W as u32, 2 * H as u32);
        let camera = Camera::default();
        let drawn = spinner_frame(IDENTITY, DVec3::Y, &camera, W, H).expect("unit");
        draw(
            &ctx,
            &drawn,
            Viewport {
                width: W,
                height: H,
                pixel_ratio: 2.0,
                emphasis: 1.0,
            },
        )
        .expect("drawing works");
        let (x, y) = along_axis(&camera, DVec3::X, 2.0);
        assert_eq!(
            dominant(pixel(&ctx, x, y)),
            0,
            "x axis at double resolution"
        );
        assert_eq!(
            pixel(&ctx, 2.0 * W - 3.0, 2.0 * H - 3.0),
            BACKGROUND,
            "the whole backing store is painted"
        );
    }

    use quaternion_playground::picture::{Layer, LayerKey, Paint};
    use quaternion_playground::renderer::Painter;

    const VIEW: Viewport = Viewport {
        width: W,
        height: H,
        pixel_ratio: 1.0,
        emphasis: 1.0,
    };

    /// A filled square of `color` with its centre at (x, y), 40 px wide.
    fn square(x: f64, y: f64, color: [u8; 3]) -> Drawn {
        Drawn {
            depth: 0.0,
            shape: Shape::Polygon {
                points: vec![
                    [x - 20.0, y - 20.0],
                    [x + 20.0, y - 20.0],
                    [x + 20.0, y + 20.0],
                    [x - 20.0, y + 20.0],
                ],
            },
            paint: Paint::fill(color, 1.0),
        }
    }

    const RED: [u8; 3] = [230, 30, 30];
    const BLUE: [u8; 3] = [30, 30, 230];
    const GREEN: [u8; 3] = [30, 200, 30];

    #[wasm_bindgen_test]
    fn kept_layer_shows_its_pixels_without_its_shapes_and_is_redrawn_when_its_key_changes() {
        let ctx = canvas(W as u32, H as u32);
        let painter = Painter::new(ctx.clone());
        let one = LayerKey::default().with(1.0);
        let two = LayerKey::default().with(2.0);
        assert!(
            !painter.has(0, one, VIEW),
            "nothing is kept before the first paint"
        );
        // Kept: a red square on the left; live: a green square on the right.
        painter
            .paint(
                vec![
                    Layer::kept(one, vec![square(60.0, 90.0, RED)]),
                    Layer::live(vec![square(180.0, 90.0, GREEN)]),
                ],
                VIEW,
                true,
            )
            .expect("painting works");
        assert_eq!(pixel(&ctx, 60.0, 90.0), RED, "the kept layer is drawn");
        assert!(painter.has(0, one, VIEW), "and kept under its key");
        assert!(!painter.has(0, two, VIEW), "not under another key");
        let wider = Viewport {
            width: W + 10.0,
            ..VIEW
        };
        assert!(!painter.has(0, one, wider), "nor for another viewport");
        // The same key with no shapes: the pixels kept are shown; the live layer moved.
        painter
            .paint(
                vec![
                    Layer::kept(one, Vec::new()),
                    Layer::live(vec![square(120.0, 90.0, GREEN)]),
                ],
                VIEW,
                true,
            )
            .expect("painting works");
        assert_eq!(
            pixel(&ctx, 60.0, 90.0),
            RED,
            "kept pixels, without their shapes"
        );
        assert_eq!(
            pixel(&ctx, 120.0, 90.0),
            GREEN,
            "the live layer where it is now"
        );
        assert_eq!(pixel(&ctx, 180.0, 90.0), BACKGROUND, "and not where it was");
        // A new key (an input changed): the layer is drawn again from its new shapes.
        painter
            .paint(
                vec![
                    Layer::kept(two, vec![square(60.0, 90.0, BLUE)]),
                    Layer::live(Vec::new()),
                ],
                VIEW,
                true,
            )
            .expect("painting works");
        assert_eq!(pixel(&ctx, 60.0, 90.0), BLUE, "redrawn for the new key");
        assert_eq!(
            pixel(&ctx, 120.0, 90.0),
            BACKGROUND,
            "the live layer is empty now"
        );
    }

    #[wasm_bindgen_test]
    fn kept_layer_lies_between_the_live_layers_around_it() {
        let ctx = canvas(W as u32, H as u32);
        let painter = Painter::new(ctx.clone());
        let key = LayerKey::default();
        // Live red under a kept blue square half over it, then live green over both.
        let layers = |kept: Vec<Drawn>| {
            vec![
                Layer::live(vec![square(100.0, 90.0, RED)]),
                Layer::kept(key, kept),
                Layer::live(vec![square(140.0, 90.0, GREEN)]),
            ]
        };
        for kept in [vec![square(120.0, 90.0, BLUE)], Vec::new()] {
            painter
                .paint(layers(kept), VIEW, true)
                .expect("painting works");
            assert_eq!(pixel(&ctx, 85.0, 90.0), RED, "the live layer below shows");
            assert_eq!(pixel(&ctx, 110.0, 90.0), BLUE, "the kept layer covers it");
            assert_eq!(
                pixel(&ctx, 130.0, 90.0),
                GREEN,
                "the live layer above covers that"
            );
        }
    }

    #[wasm_bindgen_test]
    fn painter_leaves_an_unchanged_picture_alone_unless_told_to_paint() {
        let ctx = canvas(W as u32, H as u32);
        let painter = Painter::new(ctx.clone());
        let picture = || vec![Layer::live(vec![square(60.0, 90.0, RED)])];
        painter
            .paint(picture(), VIEW, false)
            .expect("painting works");
        assert_eq!(pixel(&ctx, 60.0, 90.0), RED, "the first paint draws");
        // Something else marks the canvas, to see whether the next paint draws.
        ctx.set_fill_style_str("rgb(30, 200, 30)");
        ctx.fill_rect(50.0, 80.0, 20.0, 20.0);
        painter
            .paint(picture(), VIEW, false)
            .expect("painting works");
        assert_eq!(
            pixel(&ctx, 60.0, 90.0),
            GREEN,
            "the same picture is not drawn again"
        );
        painter
            .paint(
                vec![Layer::live(vec![square(61.0, 90.0, RED)])],
                VIEW,
                false,
            )
            .expect("painting works");
        assert_eq!(pixel(&ctx, 60.0, 90.0), RED, "a changed picture is drawn");
        ctx.fill_rect(50.0, 80.0, 20.0, 20.0);
        painter
            .paint(vec![Layer::live(vec![square(61.0, 90.0, RED)])], VIEW, true)
            .expect("painting works");
        assert_eq!(
            pixel(&ctx, 60.0, 90.0),
            RED,
            "and the same one when told to"
        );
    }
}
