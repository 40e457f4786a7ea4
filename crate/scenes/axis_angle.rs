//! Axis-angle rotation (`axis-angle`) as pure math: a rotation by the angle theta about the unit axis
//! `v` is the unit quaternion `q = (cos(theta/2), v sin(theta/2))`; it turns the cube with its
//! labelled body axes, and takes a point `p` to its image `q p q^-1`, which sweeps an arc about
//! the axis as theta grows from 0. The lecture's axis-angle matrix and `R_q` are computed side
//! by side (they are equal). A sphere gizmo in the corner of the canvas sets the axis: a screen
//! point on it becomes a point on the unit sphere, seen through the camera.
//!
//! Conventions: radians; right-handed (a positive angle turns counter-clockwise when the axis
//! points at the viewer); column vectors `p' = M p`; components (w, x, y, z). Screen
//! coordinates are CSS pixels with y down. Bad input is refused with a [`MathError`] and the
//! last good state stays. The state is kept as given ([`AxisAngleState`]: the axis as typed, the
//! angle unwrapped); the unit axis and the angle in `[0, 4 pi)` are derived when read.

use std::f64::consts::TAU;

use glam::{DMat4, DQuat, DVec3};

use crate::error::{finite, MathResult};
use crate::matrix::to_row_major;
use crate::picture::Viewport;
use crate::picture::{sort_far_to_near, Align, Drawn, Paint, Rgb, Shape, BACKGROUND};
use crate::quaternion::{
    components, conjugate, from_vector, hamilton_product, inverse, vector_part,
};
use crate::record::Refusal;
use crate::rotation::{
    axis_direction, rotation_axis, rotation_axis_matrix, rotation_quaternion, to_axis_angle,
};
use crate::scene::{
    lighten, spinner_frame, Camera, ROTATION_AXIS_COLOR, X_COLOR, Y_COLOR, Z_COLOR,
};

/// The period of `q(theta)`: `q(theta + 2 pi) = -q(theta)`, so the quaternion only repeats after
/// two full turns, `4 pi`. The scene reads its angle in `[0, 4 pi)`.
pub const QUATERNION_PERIOD: f64 = 2.0 * TAU;

/// The colour of the point `p` (magenta), labelled "p".
pub const POINT_COLOR: Rgb = [226, 104, 236];
/// The colour of the image `q p q^-1` and of the arc it sweeps (cyan), labelled "q p q⁻¹".
pub const IMAGE_COLOR: Rgb = [64, 214, 226];
/// The colour of the circle the point travels on, and of the spokes from the axis.
const ORBIT_COLOR: Rgb = [160, 172, 196];
/// The colour of the gizmo's sphere.
const GIZMO_COLOR: Rgb = [196, 208, 232];

/// Segments of a full circle (the orbit, the sweep arc, the gizmo's great circles).
const CIRCLE_PIECES: usize = 64;
/// How far (in gizmo radii) beyond the rim a press still counts as on the gizmo.
const GIZMO_SLACK: f64 = 1.15;
/// Depth of the gizmo layer: far in front of the 3D scene (depths there are about 2 to 10).
const GIZMO_DEPTH: f64 = -1000.0;
/// How much nearer than their depth the dots (and their labels) are sorted: more than half a
/// piece of the orbit circle, so a piece ending at a dot never covers it.
const DOT_BIAS: f64 = 0.08;
/// Depth of the labels "p" and "q p q⁻¹": in front of the 3D scene, behind the gizmo.
const LABEL_DEPTH: f64 = -500.0;

/// The sphere gizmo that sets the axis: a disc of `radius` CSS pixels around `center`, showing
/// the unit sphere as the camera sees it (orthographically).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gizmo {
    pub center: [f64; 2],
    pub radius: f64,
}

/// The gizmo of a `width` x `height` viewport: in the bottom-right corner, with a radius of 12 %
/// of the shorter side (kept between 34 and 78 CSS pixels) and a margin of 14 pixels.
pub fn gizmo(width: f64, height: f64) -> Gizmo {
    let radius = (0.12 * width.min(height)).clamp(34.0, 78.0);
    let margin = 14.0;
    Gizmo {
        center: [width - margin - radius, height - margin - radius],
        radius,
    }
}

impl Gizmo {
    /// `true` if the screen point `(x, y)` is on the gizmo (or within 15 % of its radius
    /// outside the rim).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let (u, v) = self.local(x, y);
        u * u + v * v <= GIZMO_SLACK * GIZMO_SLACK
    }

    fn local(&self, x: f64, y: f64) -> (f64, f64) {
        (
            (x - self.center[0]) / self.radius,
            -(y - self.center[1]) / self.radius,
        )
    }

    /// The point of the unit sphere under the screen point `(x, y)`, in camera (view)
    /// coordinates (x right, y up, z towards the viewer): with `(u, u')` the offset from the
    /// centre in radii, `(u, u', sqrt(1 - u^2 - u'^2))` on the front half; outside the rim the
    /// nearest rim point `(u, u', 0) / |(u, u')|`. `None` when off the gizmo.
    pub fn sphere_point(&self, x: f64, y: f64) -> Option<DVec3> {
        if !(x.is_finite() && y.is_finite() && self.contains(x, y)) {
            return None;
        }
        let (u, v) = self.local(x, y);
        let d2 = u * u + v * v;
        Some(if d2 > 1.0 {
            let d = d2.sqrt();
            DVec3::new(u / d, v / d, 0.0)
        } else {
            DVec3::new(u, v, (1.0 - d2).sqrt())
        })
    }

    /// A point given in camera coordinates on the unit sphere, on screen.
    fn screen(&self, view: DVec3) -> [f64; 2] {
        [
            self.center[0] + self.radius * view.x,
            self.center[1] - self.radius * view.y,
        ]
    }
}

/// The state of the axis-angle scene: the axis `v` as given (and its unit direction), the
/// angle theta as given, the point `p`, the camera, the angular speed of Play and whether it
/// plays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisAngleScene {
    axis_given: DVec3,
    axis: DVec3,
    angle: f64,
    point: DVec3,
    speed: f64,
    play: bool,
    /// The orbiting camera of the 3D view (and of the gizmo).
    pub camera: Camera,
}

impl Default for AxisAngleScene {
    /// Axis `(1, 1, 0)` (unit `(1, 1, 0) / sqrt 2`), angle 0, point `(1, 0, 0)`, speed
    /// 0.8 rad/s, playing, default camera.
    fn default() -> AxisAngleScene {
        AxisAngleScene {
            axis_given: DVec3::new(1.0, 1.0, 0.0),
            axis: DVec3::new(1.0, 1.0, 0.0) / 2.0_f64.sqrt(),
            angle: 0.0,
            point: DVec3::X,
            speed: 0.8,
            play: true,
            camera: Camera::default(),
        }
    }
}

impl AxisAngleScene {
    /// Sets the rotation axis; any nonzero length works (kept as given, used as `v / |v|`).
    ///
    /// Singular input: the zero axis gives [`MathError::ZeroAxis`], NaN or infinity
    /// [`MathError::NotFinite`]; the last good axis stays.
    pub fn set_axis(&mut self, axis: DVec3) -> MathResult<()> {
        self.axis = axis_direction(axis)?;
        self.axis_given = axis;
        Ok(())
    }

    /// The axis as given (any nonzero length).
    pub fn axis_given(&self) -> DVec3 {
        self.axis_given
    }

    /// The unit rotation axis `v`.
    pub fn axis(&self) -> DVec3 {
        self.axis
    }

    /// Sets the angle theta in radians, kept as given; it is read in `[0, 4 pi)` (see
    /// [`QUATERNION_PERIOD`]): so `theta + 2 pi` stays distinct from theta and gives `-q`.
    ///
    /// Errors: NaN or infinity gives [`MathError::NotFinite`]; the last good angle stays.
    pub fn set_angle(&mut self, radians: f64) -> MathResult<()> {
        self.angle = finite("the angle", radians)?;
        Ok(())
    }

    /// The angle as given, radians (not wrapped).
    pub fn angle_given(&self) -> f64 {
        self.angle
    }

    /// The angle theta in radians, in `[0, 4 pi)`: the angle as given modulo `4 pi`.
    pub fn angle(&self) -> f64 {
        let wrapped = self.angle.rem_euclid(QUATERNION_PERIOD);
        // rem_euclid can round up to the period itself for tiny negative angles.
        if wrapped >= QUATERNION_PERIOD {
            0.0
        } else {
            wrapped
        }
    }

    /// The angle within the current turn, `theta mod 2 pi`, in `[0, 2 pi)`: the same rotation
    /// as theta, and the span of the arc the image has swept.
    pub fn turn_angle(&self) -> f64 {
        let t = self.angle().rem_euclid(TAU);
        if t >= TAU {
            0.0
        } else {
            t
        }
    }

    /// `true` on the second turn, `2 pi <= theta < 4 pi`, where `q(theta) = -q(theta - 2 pi)`.
    pub fn second_turn(&self) -> bool {
        self.angle() >= TAU
    }

    /// Sets the point `p` that is rotated (any finite vector; `0` stays at the origin).
    ///
    /// Errors: NaN or infinity gives [`MathError::NotFinite`]; the last good point stays.
    pub fn set_point(&mut self, point: DVec3) -> MathResult<()> {
        finite("the point x", point.x)?;
        finite("the point y", point.y)?;
        finite("the point z", point.z)?;
        self.point = point;
        Ok(())
    }

    /// The point `p`.
    pub fn point(&self) -> DVec3 {
        self.point
    }

    /// Sets the angular speed of Play in radians per second (negative turns back).
    ///
    /// Errors: NaN or infinity gives [`MathError::NotFinite`]; the last good speed stays.
    pub fn set_speed(&mut self, radians_per_second: f64) -> MathResult<()> {
        self.speed = finite("the angular speed", radians_per_second)?;
        Ok(())
    }

    /// The angular speed of Play, radians per second.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Advances the angle by `speed * dt` (`dt` in seconds), wrapping at `4 pi`.
    ///
    /// Errors: a non-finite `dt` gives [`MathError::NotFinite`]; nothing changes.
    pub fn advance(&mut self, dt: f64) -> MathResult<()> {
        finite("the time step", dt)?;
        self.set_angle(self.angle() + self.speed * dt)?;
        self.angle = self.angle();
        Ok(())
    }

    /// Whether the angle plays.
    pub fn playing(&self) -> bool {
        self.play
    }

    /// The axis-angle quaternion `q = (cos(theta/2), v sin(theta/2))` (a unit quaternion).
    pub fn quaternion(&self) -> DQuat {
        rotation_axis(self.axis, self.angle()).unwrap_or(DQuat::IDENTITY)
    }

    /// The quaternion one full turn further, `q(theta + 2 pi) = (cos(theta/2 + pi),
    /// v sin(theta/2 + pi)) = -q`: the opposite quaternion, the same rotation.
    pub fn opposite(&self) -> DQuat {
        rotation_axis(self.axis, self.angle() + TAU).unwrap_or(DQuat::IDENTITY)
    }

    /// The image `q p q^-1` of the point `p` (the lecture's inverse `q^-1 = q* / |q|^2`).
    pub fn image(&self) -> DVec3 {
        self.image_at(self.angle())
    }

    fn image_at(&self, angle: f64) -> DVec3 {
        let q = rotation_axis(self.axis, angle).unwrap_or(DQuat::IDENTITY);
        let q_inverse = inverse(q).unwrap_or_else(|_| conjugate(q));
        vector_part(hamilton_product(
            hamilton_product(q, from_vector(self.point)),
            q_inverse,
        ))
    }

    /// The lecture's axis-angle matrix for the axis `v` and the angle theta (`c = cos theta`,
    /// `s = sin theta`), see [`rotation_axis_matrix`].
    pub fn axis_angle_matrix(&self) -> DMat4 {
        rotation_axis_matrix(self.axis, self.angle()).unwrap_or(DMat4::IDENTITY)
    }

    /// The quaternion rotation matrix `R_q` of `q`, see [`rotation_quaternion`].
    pub fn rotation_quaternion_matrix(&self) -> DMat4 {
        rotation_quaternion(self.quaternion()).unwrap_or(DMat4::IDENTITY)
    }

    /// The largest entry of `|M(v, theta) - R_q|`: zero in exact arithmetic, about 1e-16 in
    /// floating point.
    pub fn largest_difference(&self) -> f64 {
        let a = to_row_major(self.axis_angle_matrix());
        let b = to_row_major(self.rotation_quaternion_matrix());
        a.iter()
            .zip(b.iter())
            .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
    }

    /// The axis and angle read back from `q` ([`to_axis_angle`]): theta in `[0, pi]`, with the
    /// axis flipped when the typed angle is past `pi`.
    pub fn axis_angle_back(&self) -> (DVec3, f64) {
        to_axis_angle(self.quaternion()).unwrap_or((DVec3::X, 0.0))
    }

    /// Points the axis at the gizmo's sphere point under the screen point `(x, y)` of a
    /// `width` x `height` viewport: the sphere point in camera coordinates turned back to world
    /// coordinates (by the inverse of the camera's view rotation). Returns `false`, changing
    /// nothing, when `(x, y)` is off the gizmo.
    ///
    /// Errors: NaN or infinite coordinates give [`MathError::NotFinite`].
    pub fn point_axis_at(&mut self, x: f64, y: f64, width: f64, height: f64) -> MathResult<bool> {
        finite("the pointer x", x)?;
        finite("the pointer y", y)?;
        let Some(view_point) = gizmo(width, height).sphere_point(x, y) else {
            return Ok(false);
        };
        let world = vector_part(hamilton_product(
            hamilton_product(conjugate(self.camera.view()), from_vector(view_point)),
            self.camera.view(),
        ));
        self.set_axis(world)?;
        Ok(true)
    }

    /// The primitives of one frame on a `width` x `height` viewport (CSS pixels), far to near:
    /// the cube turned by `q` with its body axes and the rotation axis (with an arrowhead at
    /// `+v`), the circle `p` travels on about the axis, the arc its image sweeps from theta = 0
    /// (mod 2 pi) with an arrowhead, the dots `p` and `q p q^-1` with labels, and the sphere
    /// gizmo. `emphasis` scales dot sizes and label offsets (1 normally, 1.7 in a lecture hall).
    ///
    /// Errors: a viewport that is not positive and finite gives [`MathError::NotPositive`] or
    /// [`MathError::NotFinite`].
    pub fn frame(&self, width: f64, height: f64, emphasis: f64) -> MathResult<Vec<Drawn>> {
        crate::scene::check_viewport(width, height, 1.0)?;
        let e = if emphasis.is_finite() {
            emphasis.clamp(0.5, 4.0)
        } else {
            1.0
        };
        let camera = &self.camera;
        let mut drawn = spinner_frame(self.quaternion(), self.axis, camera, width, height)?;
        let project = |p: DVec3| camera.project(p, width, height);
        let visible = |p: DVec3| camera.distance - camera.to_view(p).z > 0.3;

        // The rotation axis points along +v: an arrowhead at its end.
        let tip = self.axis * 2.2;
        let base = self.axis * 2.0;
        if visible(tip) && visible(base) {
            let (pt, pb) = (project(tip), project(base));
            if let Some(head) = arrowhead([pb.x, pb.y], [pt.x, pt.y], 10.0 * e) {
                drawn.push(Drawn {
                    depth: pt.depth - 1e-3,
                    shape: head,
                    paint: Paint::fill(ROTATION_AXIS_COLOR, 1.0),
                });
            }
        }

        // The circle about the axis through p: centre c = (p . v) v, radius |p - c|.
        let centre = self.axis * self.point.dot(self.axis);
        let radius = (self.point - centre).length();
        let image = self.image();
        let faint = Paint {
            fill: None,
            stroke: Some((ORBIT_COLOR, 0.55, 1.2)),
            dashed: false,
        };
        let mut segment = |a: DVec3, b: DVec3, paint: Paint, bias: f64| {
            if visible(a) && visible(b) {
                let (pa, pb) = (project(a), project(b));
                drawn.push(Drawn {
                    depth: 0.5 * (pa.depth + pb.depth) - bias,
                    shape: Shape::Polyline {
                        points: vec![[pa.x, pa.y], [pb.x, pb.y]],
                    },
                    paint,
                });
            }
        };
        let sweep = self.turn_angle();
        if radius > 1e-9 * self.point.length().max(1.0) {
            for i in 0..CIRCLE_PIECES {
                let t0 = TAU * i as f64 / CIRCLE_PIECES as f64;
                let t1 = TAU * (i + 1) as f64 / CIRCLE_PIECES as f64;
                segment(self.image_at(t0), self.image_at(t1), faint, 0.0);
            }
            let pieces = ((sweep / TAU) * CIRCLE_PIECES as f64).ceil().max(1.0) as usize;
            if sweep > 1e-6 {
                let arc = Paint::stroke(IMAGE_COLOR, 3.0);
                for i in 0..pieces {
                    let t0 = sweep * i as f64 / pieces as f64;
                    let t1 = sweep * (i + 1) as f64 / pieces as f64;
                    segment(self.image_at(t0), self.image_at(t1), arc, 5e-4);
                }
            }
            let spoke = Paint {
                fill: None,
                stroke: Some((ORBIT_COLOR, 0.8, 1.2)),
                dashed: true,
            };
            segment(centre, self.point, spoke, 0.0);
            segment(centre, image, spoke, 0.0);
        }

        // The arc's arrowhead, along the direction of travel at the image.
        if sweep > 0.15 && radius > 1e-9 && visible(image) {
            let before = project(self.image_at(sweep - 0.08));
            let at = project(image);
            // The tip touches the dot's rim rather than hiding under it.
            let (dx, dy) = (at.x - before.x, at.y - before.y);
            let length = dx.hypot(dy).max(1e-9);
            let inset = (6.5 * e / length).min(0.5);
            let tip = [at.x - dx * inset, at.y - dy * inset];
            if let Some(head) = arrowhead([before.x, before.y], tip, 11.0 * e) {
                drawn.push(Drawn {
                    depth: at.depth - DOT_BIAS + 1e-3,
                    shape: head,
                    paint: Paint::fill(IMAGE_COLOR, 1.0),
                });
            }
        }

        // The dots and their labels ("p" and "q p q⁻¹"), so colour is not the only signal.
        let same_place = (image - self.point).length() < 1e-9 * self.point.length().max(1.0);
        let labels = [
            (self.point, POINT_COLOR, "p", -1.0),
            (image, IMAGE_COLOR, "q p q⁻¹", 1.0),
        ];
        for (at, color, text, side) in labels {
            if !visible(at) {
                continue;
            }
            let p = project(at);
            // Where the two coincide (theta = 0, or p on the axis), p is a ring around its image.
            let dot_radius = match (text == "p", same_place) {
                (true, true) => 9.0,
                (true, false) => 6.5,
                _ => 5.5,
            } * e;
            drawn.push(Drawn {
                depth: p.depth - DOT_BIAS,
                shape: Shape::Circle {
                    center: [p.x, p.y],
                    radius: dot_radius,
                },
                paint: Paint::fill(color, 1.0).with_stroke(BACKGROUND, 1.0, 1.5),
            });
            // Labels to the left of p and to the right of its image; stacked when they meet.
            let dy = if same_place { side * 11.0 * e } else { 0.0 };
            let (x, align) = if side < 0.0 {
                (p.x - 11.0 * e, Align::Right)
            } else {
                (p.x + 11.0 * e, Align::Left)
            };
            let mut text = Drawn::text(
                // Over the whole 3D scene, so a label stays readable behind the cube.
                LABEL_DEPTH + 1e-3 * p.depth,
                [x, p.y - 12.0 * e + dy],
                text,
                17.0,
                lighten(color, 0.3),
                align,
            );
            text.paint = text.paint.with_stroke(BACKGROUND, 1.0, 4.0);
            drawn.push(text);
        }

        drawn.extend(self.gizmo_drawn(width, height, e));
        sort_far_to_near(&mut drawn);
        Ok(drawn)
    }

    /// The sphere gizmo: a translucent disc, its equator and two meridians (front halves
    /// brighter), the world axes x, y, z and the rotation axis `v` with its handle.
    fn gizmo_drawn(&self, width: f64, height: f64, e: f64) -> Vec<Drawn> {
        let g = gizmo(width, height);
        let view = |p: DVec3| self.camera.to_view(p);
        // Layers (larger depth is drawn first): the back half of the sphere (view z < 0), the
        // disc, then the front half; within a half, the great circles, the world axes, and the
        // axis v with its handle and label on top. A layer per kind, not a depth per piece, so
        // a circle through the handle never covers it.
        let depth = |front: bool, rank: f64| {
            if front {
                GIZMO_DEPTH - 1.0 - rank
            } else {
                GIZMO_DEPTH + 1.0 - 0.1 * rank
            }
        };
        let mut out = vec![Drawn {
            depth: GIZMO_DEPTH,
            shape: Shape::Circle {
                center: g.center,
                radius: g.radius,
            },
            paint: Paint::fill(GIZMO_COLOR, 0.10).with_stroke(GIZMO_COLOR, 0.7, 1.2),
        }];
        let great_circles: [fn(f64) -> DVec3; 3] = [
            |t| DVec3::new(t.cos(), 0.0, t.sin()),
            |t| DVec3::new(t.cos(), t.sin(), 0.0),
            |t| DVec3::new(0.0, t.sin(), t.cos()),
        ];
        for circle in great_circles {
            for i in 0..CIRCLE_PIECES / 2 {
                let a = view(circle(TAU * i as f64 / (CIRCLE_PIECES / 2) as f64));
                let b = view(circle(TAU * (i + 1) as f64 / (CIRCLE_PIECES / 2) as f64));
                let mid = 0.5 * (a + b);
                let alpha = if mid.z >= 0.0 { 0.45 } else { 0.16 };
                out.push(Drawn {
                    depth: depth(mid.z >= 0.0, 0.0),
                    shape: Shape::Polyline {
                        points: vec![g.screen(a), g.screen(b)],
                    },
                    paint: Paint {
                        fill: None,
                        stroke: Some((GIZMO_COLOR, alpha, 1.0)),
                        dashed: false,
                    },
                });
            }
        }
        for (axis, color, text) in [
            (DVec3::X, X_COLOR, "x"),
            (DVec3::Y, Y_COLOR, "y"),
            (DVec3::Z, Z_COLOR, "z"),
        ] {
            let end = view(axis);
            let front = end.z >= -0.05;
            let alpha = if front { 1.0 } else { 0.45 };
            // Nearer axes over farther ones: rank by z in (-1, 1).
            out.push(Drawn {
                depth: depth(front, 1.5 + 0.1 * end.z),
                shape: Shape::Polyline {
                    points: vec![g.center, g.screen(end * 0.92)],
                },
                paint: Paint {
                    fill: None,
                    stroke: Some((color, alpha, 2.0)),
                    dashed: false,
                },
            });
            let mut name = Drawn::text(
                depth(front, 2.0),
                g.screen(end * 1.12),
                text,
                12.0,
                lighten(color, 0.35),
                Align::Center,
            );
            name.paint = name.paint.with_stroke(BACKGROUND, 1.0, 3.0);
            name.paint.fill = Some((lighten(color, 0.35), alpha));
            out.push(name);
        }
        // The axis v: a line from the centre and a handle; hollow and dashed behind the sphere.
        let a = view(self.axis);
        let front = a.z >= 0.0;
        out.push(Drawn {
            depth: depth(front, 3.0),
            shape: Shape::Polyline {
                points: vec![g.center, g.screen(a)],
            },
            paint: Paint {
                fill: None,
                stroke: Some((ROTATION_AXIS_COLOR, 1.0, 2.5)),
                dashed: !front,
            },
        });
        out.push(Drawn {
            depth: depth(front, 3.1),
            shape: Shape::Circle {
                center: g.screen(a),
                radius: 6.0 * e,
            },
            paint: if front {
                Paint::fill(ROTATION_AXIS_COLOR, 1.0).with_stroke(BACKGROUND, 1.0, 1.5)
            } else {
                Paint::fill(BACKGROUND, 0.8).with_stroke(ROTATION_AXIS_COLOR, 1.0, 2.0)
            },
        });
        let mut name = Drawn::text(
            depth(front, 3.2),
            [g.screen(a)[0] + 12.0 * e, g.screen(a)[1] - 10.0 * e],
            "v",
            15.0,
            lighten(ROTATION_AXIS_COLOR, 0.35),
            Align::Left,
        );
        name.paint = name.paint.with_stroke(BACKGROUND, 1.0, 4.0);
        out.push(name);
        // A caption, where the canvas has room for it above the gizmo.
        if height >= 300.0 && width >= 360.0 {
            out.push(Drawn::text(
                GIZMO_DEPTH - 10.0,
                [g.center[0], g.center[1] - g.radius - 11.0 * e],
                "drag: axis v",
                12.0,
                [176, 186, 206],
                Align::Center,
            ));
        }
        out
    }
}

crate::record! {
    /// The axis-angle scene's state as given: the link's parameters (README, "Links").
    pub struct AxisAngleState, patch AxisAnglePatch {
        /// The rotation axis as typed, x, y, z (any nonzero length; used normalized).
        axis: [f64; 3] => "axis",
        /// The angle theta as given, radians (read modulo `4 pi`, the same quaternion).
        angle: f64 => "angle",
        /// The point `p` that is rotated.
        point: [f64; 3] => "point",
        /// The camera's yaw and pitch, radians.
        camera: [f64; 2] => "camera",
        /// Whether the angle plays.
        play: bool => "play",
    }
}

crate::record! {
    /// Every number the axis-angle scene shows.
    pub struct AxisAngleReadouts {
        /// theta in `[0, 4 pi)`, radians.
        angle: f64 => "angle",
        /// theta mod `2 pi`, in `[0, 2 pi)`: the same rotation, and the span of the swept arc.
        turn_angle: f64 => "turnAngle",
        /// `2 pi <= theta < 4 pi`, where `q(theta) = -q(theta - 2 pi)`.
        second_turn: bool => "secondTurn",
        /// The unit axis `v`.
        axis: [f64; 3] => "axis",
        /// `q = (cos(theta/2), v sin(theta/2))`, `[w, x, y, z]`.
        q: [f64; 4] => "q",
        /// `q(theta + 2 pi) = -q`, `[w, x, y, z]`.
        opposite: [f64; 4] => "opposite",
        /// The point `p`.
        point: [f64; 3] => "point",
        /// Its image `q p q^-1`.
        image: [f64; 3] => "image",
        /// `c = cos(theta)` and `s = sin(theta)`, the letters of the axis-angle matrix.
        cos_angle: f64 => "cosAngle",
        sin_angle: f64 => "sinAngle",
        /// The lecture's axis-angle matrix `M(v, theta)`, 16 numbers row by row.
        axis_angle_matrix: [f64; 16] => "axisAngleMatrix",
        /// The quaternion rotation matrix `R_q`, 16 numbers row by row.
        rotation_matrix: [f64; 16] => "rotationMatrix",
        /// The largest entry of `|M - R_q|` (about 1e-16).
        largest_difference: f64 => "largestDifference",
        /// The axis read back from `q` (flipped past a half turn).
        back_axis: [f64; 3] => "backAxis",
        /// The angle read back from `q`, in `[0, pi]`.
        back_angle: f64 => "backAngle",
    }
}

impl crate::scenes::Scene for AxisAngleScene {
    type State = AxisAngleState;
    type Patch = AxisAnglePatch;
    type Readouts = AxisAngleReadouts;

    fn state(&self) -> AxisAngleState {
        AxisAngleState {
            axis: self.axis_given.to_array(),
            angle: self.angle,
            point: self.point.to_array(),
            camera: self.camera.orbit_angles(),
            play: self.play,
        }
    }

    fn set_state(&mut self, p: AxisAnglePatch) -> Vec<Refusal> {
        let mut r = crate::scenes::Refusals::default();
        if let Some(v) = p.axis {
            r.check("axis", self.set_axis(DVec3::from_array(v)));
        }
        if let Some(a) = p.angle {
            r.check("angle", self.set_angle(a));
        }
        if let Some(v) = p.point {
            r.check("point", self.set_point(DVec3::from_array(v)));
        }
        if let Some([yaw, pitch]) = p.camera {
            r.check("camera", self.camera.set_orbit(yaw, pitch));
        }
        if let Some(play) = p.play {
            self.play = play;
        }
        r.into_vec()
    }

    fn readouts(&self) -> AxisAngleReadouts {
        let (back_axis, back_angle) = self.axis_angle_back();
        AxisAngleReadouts {
            angle: self.angle(),
            turn_angle: self.turn_angle(),
            second_turn: self.second_turn(),
            axis: self.axis.to_array(),
            q: components(self.quaternion()),
            opposite: components(self.opposite()),
            point: self.point.to_array(),
            image: self.image().to_array(),
            cos_angle: self.angle().cos(),
            sin_angle: self.angle().sin(),
            axis_angle_matrix: to_row_major(self.axis_angle_matrix()),
            rotation_matrix: to_row_major(self.rotation_quaternion_matrix()),
            largest_difference: self.largest_difference(),
            back_axis: back_axis.to_array(),
            back_angle,
        }
    }

    fn advance(&mut self, dt: f64) -> MathResult<()> {
        AxisAngleScene::advance(self, dt)
    }

    fn frame(&self, view: &Viewport) -> MathResult<Vec<Drawn>> {
        AxisAngleScene::frame(self, view.width, view.height, view.emphasis)
    }

    fn camera_mut(&mut self) -> Option<&mut Camera> {
        Some(&mut self.camera)
    }
}

/// A filled triangle of `size` pixels pointing from `from` to `to`, its tip at `to`; `None` if
/// the two points (nearly) coincide on screen.
fn arrowhead(from: [f64; 2], to: [f64; 2], size: f64) -> Option<Shape> {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let length = (dx * dx + dy * dy).sqrt();
    if length.is_nan() || length <= 1e-6 {
        return None;
    }
    let (ux, uy) = (dx / length, dy / length);
    let back = [to[0] - ux * size, to[1] - uy * size];
    let half = 0.5 * size;
    Some(Shape::Polygon {
        points: vec![
            to,
            [back[0] - uy * half, back[1] + ux * half],
            [back[0] + uy * half, back[1] - ux * half],
        ],
    })
}
