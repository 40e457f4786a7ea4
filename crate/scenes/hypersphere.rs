//! The hypersphere (`hypersphere`) as pure math: the unit quaternions, a 3-sphere in 4D, seen
//! in 3D by the stereographic projection from −1 ([`crate::stereographic`]), as 3Blue1Brown and
//! Ben Eater show them. The point q with a line from the origin and −q beside it (the inversion
//! of q in the unit sphere); the reference spheres ijk (the unit sphere) and 1ij, 1ik, 1jk (which
//! pass through −1, so they begin as planes); the circle 1, i, −1, −i; a multiplier m applied as
//! m p (left), p m (right) or m p m* (the rotation), a fraction t at a time (`m^t`), moving every
//! sphere and circle, with curl arrows for the right-hand rule (left) and the left-hand rule
//! (right); the slerp scene's q0 → q1 as slerp, nlerp, raw lerp and the long path; the Hopf
//! fibres of left multiplication by `e^{s u}` (u the axis of m).
//!
//! Conventions: components (w, x, y, z); radians; the projection point is −1, so 1 is the
//! centre and i, j, k are the points (1, 0, 0), (0, 1, 0), (0, 0, 1) of the world (right-handed,
//! y up, z towards the default viewer); screen coordinates are CSS pixels with y down. The state
//! is kept as given ([`HypersphereState`]: q and m as typed, normalized when read). Bad input is
//! refused with a [`MathError`] and the last good state stays. Every coordinate drawn is finite:
//! a curve is cut where it runs farther than [`REACH`] from the origin (near −1).

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

use glam::{DQuat, DVec3};

use crate::error::{finite, MathError, MathResult};
use crate::interpolation::{lerp, nlerp, slerp, Path};
use crate::picture::{
    sort_far_to_near, Align, Drawn, Layer, LayerKey, Paint, Rgb, Shape, Viewport, BACKGROUND,
};
use crate::quaternion::{
    check_finite, components, conjugate, from_vector, hamilton_product, normalize, pow, quaternion,
    vector_part, I, IDENTITY, J, K,
};
use crate::record::Refusal;
use crate::rotation::rotation_axis;
use crate::scene::{lighten, Camera};
use crate::scenes::{choice_index, Refusals};
use crate::stereographic::{
    from_stereographic, projected_pieces, screen_runs, sphere_basis, stereographic, Action,
    GreatCircle, ACTION_NAMES,
};

/// How far from the origin a curve is drawn (world units); beyond it, near −1, it is cut.
pub const REACH: f64 = 2.8;
/// Samples of a full circle of S³ (the default density).
pub const SAMPLES: usize = 72;
/// Segments per stroke: each run of a curve sorts with its own depth.
const RUN: usize = 18;
/// Points nearer the camera than this (world units) are not drawn.
const NEAR: f64 = 0.6;
/// How fast Play sweeps `t`: from 0 to 1 in 4 s, then back.
const SPEED: f64 = 0.25;
/// How near (CSS pixels, times the emphasis) a press must be to q's dot to drag it.
const PICK_RADIUS: f64 = 16.0;
/// Depth of the labels: in front of the 3D picture.
const LABEL_DEPTH: f64 = -500.0;

/// The names of the reference spheres, in the order of [`HypersphereScene`]'s flags, and the
/// unit quaternion n each is orthogonal to: ijk ⟂ 1 (w = 0), 1ij ⟂ k, 1ik ⟂ j, 1jk ⟂ i.
pub const SPHERES: [(&str, DQuat); 4] = [("ijk", IDENTITY), ("1ij", K), ("1ik", J), ("1jk", I)];

/// The colours of the reference spheres (ijk, 1ij, 1ik, 1jk).
pub const SPHERE_COLORS: [Rgb; 4] = [
    [170, 184, 214],
    [236, 200, 90],
    [236, 120, 120],
    [110, 170, 240],
];
/// The colour of q (pink, as 3Blue1Brown's dot).
pub const Q_COLOR: Rgb = [240, 110, 190];
/// The colour of the moved point `act(m^t, q)` and its trail.
pub const PRODUCT_COLOR: Rgb = [250, 220, 80];
/// The colour of the circle 1, i, −1, −i.
pub const CIRCLE_COLOR: Rgb = [120, 220, 140];
/// The colour of the curl arrows and the circles they ride on.
pub const CURL_COLOR: Rgb = [255, 160, 60];
/// The colours of the interpolation paths: slerp, nlerp, raw lerp, the long path.
pub const PATH_COLORS: [Rgb; 4] = [
    [64, 214, 226],
    [170, 130, 250],
    [255, 120, 150],
    [200, 210, 230],
];
const AXIS_COLOR: Rgb = [120, 130, 152];
const TEXT_COLOR: Rgb = [200, 208, 224];

/// The slerp scene's start, 30° about z (axis, angle), and end, 150° about (1, 1, 0): the
/// paths' q0 and q1 (tests/scene_hypersphere.rs checks they equal `SlerpScene::defaults()`;
/// written here so this scene's module does not carry the slerp scene).
pub const SLERP_START: [f64; 4] = [0.0, 0.0, 1.0, 30.0 * PI / 180.0];
/// The slerp scene's end, 150° about (1, 1, 0).
pub const SLERP_END: [f64; 4] = [1.0, 1.0, 0.0, 150.0 * PI / 180.0];

/// The state of the hypersphere scene.
#[derive(Debug, Clone, PartialEq)]
pub struct HypersphereScene {
    q_given: [f64; 4],
    m_given: [f64; 4],
    action: Action,
    t: f64,
    spheres: [bool; 4],
    circle: bool,
    paths: bool,
    fibres: bool,
    start_given: [f64; 4],
    end_given: [f64; 4],
    play: bool,
    /// Play sweeps t up (true) or down.
    rising: bool,
    /// The orbiting camera.
    pub camera: Camera,
}

impl Default for HypersphereScene {
    /// q = (1/2, 1/2, 1/2, 1/2) (120° about (1, 1, 1), projected to (1/3, 1/3, 1/3)); m = i on
    /// the left, t = 0, playing; the ijk sphere and the circle 1, i, −1, −i shown; the slerp
    /// scene's start and end (its defaults) for the paths, hidden; no fibres.
    fn default() -> HypersphereScene {
        HypersphereScene {
            q_given: [0.5, 0.5, 0.5, 0.5],
            m_given: [0.0, 1.0, 0.0, 0.0],
            action: Action::Left,
            t: 0.0,
            spheres: [true, false, false, false],
            circle: true,
            paths: false,
            fibres: false,
            start_given: SLERP_START,
            end_given: SLERP_END,
            play: true,
            rising: true,
            camera: Camera {
                yaw: 0.5,
                pitch: 0.35,
                distance: 5.0,
                fov: 0.75,
            },
        }
    }
}

fn unit(what: &'static str, q: [f64; 4]) -> MathResult<DQuat> {
    let q = quaternion(q[0], q[1], q[2], q[3]);
    check_finite(what, q)?;
    normalize(q).map_err(|_| MathError::ZeroQuaternion {
        operation: "use as a point of the hypersphere",
    })
}

fn orientation(what: &'static str, given: [f64; 4]) -> MathResult<DQuat> {
    finite(what, given[3])?;
    rotation_axis(DVec3::new(given[0], given[1], given[2]), given[3])
}

/// The axis and angle of the unit q = (cos θ/2, a sin θ/2): θ = 2 atan2(|v|, w) in [0, 2π] and
/// the unit axis a (x for a real q).
pub fn axis_angle_of(q: DQuat) -> (DVec3, f64) {
    let v = vector_part(q);
    let length = v.length();
    let axis = if length > 0.0 { v / length } else { DVec3::X };
    (axis, 2.0 * length.atan2(q.w))
}

impl HypersphereScene {
    /// Sets q (any nonzero length; used as `q/|q|`). `q/|q| = -1` is taken: its image is at
    /// infinity, so it is not drawn (−q is then at the centre).
    ///
    /// Errors: zero gives [`MathError::ZeroQuaternion`], NaN or infinity
    /// [`MathError::NotFinite`]; the last good q stays.
    pub fn set_q(&mut self, q: [f64; 4]) -> MathResult<()> {
        unit("q", q)?;
        self.q_given = q;
        Ok(())
    }

    /// Sets the multiplier m (any nonzero length; used as `m/|m|`). Errors as [`Self::set_q`].
    pub fn set_m(&mut self, m: [f64; 4]) -> MathResult<()> {
        unit("m", m)?;
        self.m_given = m;
        Ok(())
    }

    /// Sets the fraction t in [0, 1] of m applied (`m^t`).
    ///
    /// Errors: NaN or infinity gives [`MathError::NotFinite`]; outside [0, 1] a message.
    pub fn set_t(&mut self, t: f64) -> Result<(), String> {
        finite("t", t).map_err(|e| e.to_string())?;
        if !(0.0..=1.0).contains(&t) {
            return Err("t must be between 0 and 1".into());
        }
        self.t = t;
        Ok(())
    }

    /// The unit q.
    pub fn q(&self) -> DQuat {
        unit("q", self.q_given).unwrap_or(IDENTITY)
    }

    /// The unit multiplier m.
    pub fn m(&self) -> DQuat {
        unit("m", self.m_given).unwrap_or(IDENTITY)
    }

    /// How m acts: m p, p m or m p m*.
    pub fn action(&self) -> Action {
        self.action
    }

    /// `m^t = exp(t log m)`: the part of m applied so far (1 at t = 0, m at t = 1).
    pub fn m_t(&self) -> DQuat {
        pow(self.m(), self.t).unwrap_or(IDENTITY)
    }

    /// The unit pure quaternion u of m's axis, m = (cos φ, u sin φ) (i when m is real).
    pub fn m_axis(&self) -> DVec3 {
        axis_angle_of(self.m()).0
    }

    /// `act(m^t, p)`: what the picture applies to every point p.
    pub fn moved(&self, p: DQuat) -> DQuat {
        self.action.apply(self.m_t(), p)
    }

    /// The product `act(m^t, q)`: m^t q, q m^t or m^t q m^t*.
    pub fn product(&self) -> DQuat {
        self.moved(self.q())
    }

    /// The start q0 and end q1 of the slerp scene's interpolation (unit).
    pub fn ends(&self) -> (DQuat, DQuat) {
        (
            orientation("the start angle", self.start_given).unwrap_or(IDENTITY),
            orientation("the end angle", self.end_given).unwrap_or(IDENTITY),
        )
    }

    /// Whether Play sweeps t.
    pub fn playing(&self) -> bool {
        self.play
    }

    /// Moves t on by `dt` seconds of Play (0 to 1 in 4 s, then back, and again).
    ///
    /// Errors: a non-finite `dt` gives [`MathError::NotFinite`]; nothing changes.
    pub fn advance(&mut self, dt: f64) -> MathResult<()> {
        finite("the time step", dt)?;
        if !self.play {
            return Ok(());
        }
        let mut step = (SPEED * dt).clamp(-1.0, 1.0);
        let mut t = self.t;
        for _ in 0..3 {
            if step == 0.0 {
                break;
            }
            let next = if self.rising { t + step } else { t - step };
            if next > 1.0 {
                step = next - 1.0;
                t = 1.0;
                self.rising = false;
            } else if next < 0.0 {
                step = -next;
                t = 0.0;
                self.rising = true;
            } else {
                t = next;
                step = 0.0;
            }
        }
        self.t = t.clamp(0.0, 1.0);
        Ok(())
    }

    /// The screen point of q's image (CSS pixels) and its depth, or `None` when the image is
    /// beyond [`REACH`] (q near −1) or behind the camera.
    pub fn q_on_screen(&self, width: f64, height: f64) -> Option<[f64; 3]> {
        let s = stereographic(self.q())
            .ok()
            .filter(|s| s.length() <= REACH)?;
        let p = self.camera.project(s, width, height);
        (self.camera.distance - self.camera.to_view(s).z > NEAR).then_some([p.x, p.y, p.depth])
    }

    /// `true` if the screen point `(x, y)` is on q's dot (within 16 px times the emphasis).
    pub fn pick(&self, x: f64, y: f64, width: f64, height: f64, emphasis: f64) -> bool {
        let Some([px, py, _]) = self.q_on_screen(width, height) else {
            return false;
        };
        (x - px).hypot(y - py) <= PICK_RADIUS * emphasis.clamp(0.5, 4.0)
    }

    /// Drags q to the screen point `(x, y)`: the point of 3D space under it in the plane through
    /// q's image that faces the camera, taken back to the hypersphere by the inverse
    /// projection (q becomes that unit quaternion). Returns `false`, changing nothing, when q's
    /// image is off the picture.
    ///
    /// Errors: NaN or infinite coordinates give [`MathError::NotFinite`].
    pub fn drag_to(&mut self, x: f64, y: f64, width: f64, height: f64) -> MathResult<bool> {
        finite("the pointer x", x)?;
        finite("the pointer y", y)?;
        let Some(s) = stereographic(self.q()).ok().filter(|s| s.length() <= REACH) else {
            return Ok(false);
        };
        let camera = &self.camera;
        let view = camera.to_view(s);
        let depth = camera.distance - view.z;
        if depth <= NEAR {
            return Ok(false);
        }
        let focal = 0.5 * width.min(height) / (0.5 * camera.fov).tan();
        let moved = DVec3::new(
            (x - 0.5 * width) * depth / focal,
            -(y - 0.5 * height) * depth / focal,
            view.z,
        );
        let world = vector_part(hamilton_product(
            hamilton_product(conjugate(camera.view()), from_vector(moved)),
            camera.view(),
        ));
        // Kept within reach, so q stays on the picture.
        let world = if world.length() > REACH {
            world * (REACH / world.length())
        } else {
            world
        };
        self.q_given = components(from_stereographic(world)?);
        Ok(true)
    }

    /// Moves q's image by `(dx, dy)` CSS pixels on screen (the arrow keys), as a drag does.
    ///
    /// Errors: NaN or infinity gives [`MathError::NotFinite`].
    pub fn nudge(&mut self, dx: f64, dy: f64, width: f64, height: f64) -> MathResult<bool> {
        finite("the nudge x", dx)?;
        finite("the nudge y", dy)?;
        let Some([x, y, _]) = self.q_on_screen(width, height) else {
            return Ok(false);
        };
        self.drag_to(x + dx, y + dy, width, height)
    }

    /// The primitives of one frame on `view`, far to near (see the module's doc): the still
    /// part (the axes and their labels) under the moving part.
    ///
    /// Errors: a viewport that is not positive and finite.
    pub fn frame(&self, view: &Viewport) -> MathResult<Vec<Drawn>> {
        let mut drawn = self.still(view)?;
        drawn.extend(self.moving(view)?);
        Ok(drawn)
    }

    /// The inputs of [`Self::still`]: the camera (the viewport is the painter's to check).
    pub fn still_key(&self) -> LayerKey {
        LayerKey::default().with_all(&[
            self.camera.yaw,
            self.camera.pitch,
            self.camera.distance,
            self.camera.fov,
        ])
    }

    /// The part of the picture that only the camera moves: the faint axes and the labels 1, i,
    /// j, k, far to near.
    pub fn still(&self, view: &Viewport) -> MathResult<Vec<Drawn>> {
        let mut pen = self.pen(view)?;
        self.axes(&mut pen);
        let mut drawn = pen.drawn;
        sort_far_to_near(&mut drawn);
        Ok(drawn)
    }

    fn pen(&self, view: &Viewport) -> MathResult<Pen<'_>> {
        crate::scene::check_viewport(view.width, view.height, view.pixel_ratio)?;
        let e = if view.emphasis.is_finite() {
            view.emphasis.clamp(0.5, 4.0)
        } else {
            1.0
        };
        Ok(Pen {
            camera: &self.camera,
            action: self.action,
            mt: self.m_t(),
            width: view.width,
            height: view.height,
            e,
            drawn: Vec::with_capacity(256),
        })
    }

    /// The part of the picture that q, m, t and the options move, far to near.
    pub fn moving(&self, view: &Viewport) -> MathResult<Vec<Drawn>> {
        let mut pen = self.pen(view)?;
        let samples = SAMPLES;
        for (index, (_, n)) in SPHERES.iter().enumerate() {
            if self.spheres[index] {
                self.sphere(&mut pen, *n, SPHERE_COLORS[index], samples);
            }
        }
        if self.circle {
            let circle = GreatCircle { a: IDENTITY, b: I };
            let points: Vec<DQuat> = circle
                .sample(samples)
                .into_iter()
                .map(|p| pen.moved(p))
                .collect();
            pen.curve(&points, Paint::stroke(CIRCLE_COLOR, 2.2), 0.0);
        }
        self.curls(&mut pen, samples);
        if self.fibres {
            self.fibres(&mut pen, samples);
        }
        if self.paths {
            self.paths(&mut pen);
        }
        self.points(&mut pen);
        let mut drawn = pen.drawn;
        sort_far_to_near(&mut drawn);
        Ok(drawn)
    }

    /// Faint x, y, z axes through the centre, and the labels 1, i, j, k at their fixed images.
    fn axes(&self, pen: &mut Pen) {
        for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
            pen.segment(-axis * 1.6, axis * 1.6, Paint::stroke(AXIS_COLOR, 1.0), 0.0);
        }
        for (at, text) in [
            (DVec3::ZERO, "1"),
            (DVec3::X, "i"),
            (DVec3::Y, "j"),
            (DVec3::Z, "k"),
        ] {
            pen.label(
                at + DVec3::new(0.07, 0.09, 0.0),
                text,
                TEXT_COLOR,
                14.0,
                Align::Left,
            );
        }
    }

    /// The great 2-sphere orthogonal to n, moved: four meridians (great circles through n k)
    /// and three parallels, each a circle of S³ sampled in 4D, moved, projected.
    fn sphere(&self, pen: &mut Pen, n: DQuat, color: Rgb, samples: usize) {
        let [ei, ej, ek] = sphere_basis(n);
        let (pole, a, b) = (ek, ei, ej);
        let paint = Paint {
            fill: None,
            stroke: Some((color, 0.55, 1.1)),
            dashed: false,
        };
        for k in 0..4 {
            let phi = FRAC_PI_4 * k as f64;
            let side = a * phi.cos() + b * phi.sin();
            let points: Vec<DQuat> = (0..=samples)
                .map(|i| {
                    let t = TAU * i as f64 / samples as f64;
                    pen.moved(pole * t.cos() + side * t.sin())
                })
                .collect();
            pen.curve(&points, paint, 0.0);
        }
        for theta in [FRAC_PI_4, FRAC_PI_2, 3.0 * FRAC_PI_4] {
            let points: Vec<DQuat> = (0..=samples)
                .map(|i| {
                    let u = TAU * i as f64 / samples as f64;
                    pen.moved(pole * theta.cos() + (a * u.cos() + b * u.sin()) * theta.sin())
                })
                .collect();
            pen.curve(&points, paint, 0.0);
        }
    }

    /// The curl arrows of the action: along the circle through 1 and u (u the axis of m) and
    /// around the circle of the pure quaternions orthogonal to u, both moved; each arrow points
    /// the way `act(m^{t + ε}, ·)` carries its point. Left: 1 runs to u and the circle turns by
    /// the right-hand rule about u; right: the left-hand rule; the rotation: 1 stays, the
    /// circle turns right-handed by twice m's angle.
    fn curls(&self, pen: &mut Pen, samples: usize) {
        let (axis, angle) = axis_angle_of(self.m());
        if angle.abs() < 1e-9 || (angle - TAU).abs() < 1e-9 {
            return;
        }
        let u = from_vector(axis);
        let helper = if axis.x.abs() < 0.9 {
            DVec3::X
        } else {
            DVec3::Y
        };
        let v = axis.cross(helper).normalize();
        let w = axis.cross(v);
        let (v, w) = (from_vector(v), from_vector(w));
        let paint = Paint {
            fill: None,
            stroke: Some((CURL_COLOR, 0.7, 1.4)),
            dashed: true,
        };
        let ring = GreatCircle { a: v, b: w };
        let ring_points: Vec<DQuat> = ring
            .sample(samples)
            .into_iter()
            .map(|p| pen.moved(p))
            .collect();
        pen.curve(&ring_points, paint, 0.0);
        let line = GreatCircle { a: IDENTITY, b: u };
        if self.action != Action::Rotation {
            let points: Vec<DQuat> = line
                .sample(samples)
                .into_iter()
                .map(|p| pen.moved(p))
                .collect();
            pen.curve(&points, paint, 0.0);
        }
        // The arrows: the direction of travel of a point under a little more of m.
        let step = exp_axis(axis, 0.02 * angle.signum());
        let mut arrow = |p: DQuat| {
            let here = pen.moved(p);
            let ahead = self.action.apply(hamilton_product(self.m_t(), step), p);
            let (Ok(a), Ok(b)) = (stereographic(here), stereographic(ahead)) else {
                return;
            };
            pen.arrow(a, b, CURL_COLOR);
        };
        for k in 0..3 {
            arrow(ring.at(TAU * k as f64 / 3.0 + 0.4));
        }
        if self.action != Action::Rotation {
            for t in [0.35, PI - 0.35] {
                arrow(line.at(t));
            }
        }
    }

    /// The Hopf fibres: the orbits `s -> e^{s u} p` of left multiplication (u the axis of m)
    /// through eight points p on a torus, each a great circle through p and u p, moved.
    fn fibres(&self, pen: &mut Pen, samples: usize) {
        let axis = self.m_axis();
        let helper = if axis.x.abs() < 0.9 {
            DVec3::X
        } else {
            DVec3::Y
        };
        let v = from_vector(axis.cross(helper).normalize());
        let u = from_vector(axis);
        for k in 0..8 {
            let phi = TAU * k as f64 / 8.0;
            // p = cos(π/4) + sin(π/4) (v cos φ + (u v) sin φ): on the Clifford torus about u.
            let uv = hamilton_product(u, v);
            let p = IDENTITY * FRAC_PI_4.cos() + (v * phi.cos() + uv * phi.sin()) * FRAC_PI_4.sin();
            let circle = GreatCircle {
                a: p,
                b: hamilton_product(u, p),
            };
            let color = hue(k as f64 / 8.0);
            let points: Vec<DQuat> = circle
                .sample(samples)
                .into_iter()
                .map(|p| pen.moved(p))
                .collect();
            pen.curve(&points, Paint::stroke(color, 1.6), 0.0);
        }
    }

    /// The interpolation paths from q0 to q1 (not moved by m): slerp on the shortest arc with a
    /// dot every 0.1 of t, nlerp's marks on the same arc (bunched in the middle), the raw lerp,
    /// projected as `v/(1 + w)` without normalizing (the straight chord, off the sphere), and
    /// the long path, dashed.
    fn paths(&self, pen: &mut Pen) {
        let (q0, q1) = self.ends();
        let sample = |f: &dyn Fn(f64) -> Option<DQuat>, n: usize| -> Vec<DQuat> {
            (0..=n).filter_map(|i| f(i as f64 / n as f64)).collect()
        };
        let slerp_points = sample(&|t| slerp(q0, q1, t, Path::Shortest).ok(), 48);
        pen.curve(&slerp_points, Paint::stroke(PATH_COLORS[0], 2.6), 0.0);
        let long = sample(&|t| slerp(q0, q1, t, Path::Longest).ok(), 96);
        pen.curve(&long, Paint::stroke(PATH_COLORS[3], 1.4).dashed(), 0.0);
        // Raw lerp: the chord of R⁴, projected from −1 as it is (lines go to lines).
        let chord: Vec<DVec3> = (0..=10)
            .filter_map(|i| lerp(q0, q1, i as f64 / 10.0).ok())
            .filter_map(|q| raw_projection(q).filter(|p| p.length() <= REACH))
            .collect();
        pen.pieces(
            std::slice::from_ref(&chord),
            Paint::stroke(PATH_COLORS[2], 1.8).dashed(),
            0.0,
        );
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            if let Some(p) = slerp(q0, q1, t, Path::Shortest)
                .ok()
                .and_then(|q| stereographic(q).ok())
            {
                pen.dot(p, 3.6, PATH_COLORS[0]);
            }
            if let Some(p) = nlerp(q0, q1, t).ok().and_then(|q| stereographic(q).ok()) {
                pen.square(p, 3.0, PATH_COLORS[1]);
            }
        }
        for p in &chord {
            pen.square(*p, 2.6, PATH_COLORS[2]);
        }
        for (q, text) in [(q0, "q0"), (q1, "q1")] {
            if let Ok(p) = stereographic(q) {
                pen.dot(p, 5.0, PATH_COLORS[0]);
                pen.label(
                    p + DVec3::new(0.08, 0.1, 0.0),
                    text,
                    lighten(PATH_COLORS[0], 0.3),
                    15.0,
                    Align::Left,
                );
            }
        }
    }

    /// q with its line from the origin, −q (a ring), and the moved point with its trail.
    fn points(&self, pen: &mut Pen) {
        let q = self.q();
        if let Ok(s) = stereographic(q) {
            if s.length() <= REACH {
                pen.segment(DVec3::ZERO, s, Paint::stroke([235, 235, 245], 1.6), -0.01);
                pen.dot(s, 6.5, Q_COLOR);
                pen.label(
                    s + DVec3::new(0.1, 0.12, 0.0),
                    "q",
                    lighten(Q_COLOR, 0.3),
                    17.0,
                    Align::Left,
                );
            }
        }
        if let Ok(s) = stereographic(-q) {
            if s.length() <= REACH {
                pen.ring(s, 6.0, Q_COLOR);
                pen.label(
                    s + DVec3::new(0.1, -0.12, 0.0),
                    "−q",
                    lighten(Q_COLOR, 0.3),
                    15.0,
                    Align::Left,
                );
            }
        }
        if self.t > 0.0 && self.m().w < 1.0 - 1e-15 {
            let trail: Vec<DQuat> = (0..=32)
                .map(|i| {
                    let m = pow(self.m(), self.t * i as f64 / 32.0).unwrap_or(IDENTITY);
                    self.action.apply(m, q)
                })
                .collect();
            pen.curve(&trail, Paint::stroke(PRODUCT_COLOR, 2.4), -0.005);
            if let Ok(s) = stereographic(self.product()) {
                if s.length() <= REACH {
                    pen.dot(s, 5.5, PRODUCT_COLOR);
                    let text = ["m q", "q m", "m q m*"][self.action.index()];
                    pen.label(
                        s + DVec3::new(0.1, 0.12, 0.0),
                        text,
                        lighten(PRODUCT_COLOR, 0.3),
                        15.0,
                        Align::Left,
                    );
                }
            }
        }
    }
}

/// `e^{s a} = (cos s, a sin s)` for the unit axis a.
fn exp_axis(axis: DVec3, s: f64) -> DQuat {
    let (sn, c) = s.sin_cos();
    quaternion(c, axis.x * sn, axis.y * sn, axis.z * sn)
}

/// The projection from −1 of a point of R⁴ as it is, not normalized: `v / (1 + w)` (where the
/// line from −1 through q meets the space w = 0); `None` at `w = -1`.
pub fn raw_projection(q: DQuat) -> Option<DVec3> {
    let d = 1.0 + q.w;
    let p = vector_part(q) / d;
    (d.abs() > 1e-12 && p.is_finite()).then_some(p)
}

/// A bright colour of hue `h` in [0, 1).
fn hue(h: f64) -> Rgb {
    let f = |n: f64| {
        let k = (n + h * 6.0) % 6.0;
        let v = 1.0 - (k.min(4.0 - k).clamp(0.0, 1.0));
        (90.0 + 160.0 * v).round() as u8
    };
    [f(5.0), f(3.0), f(1.0)]
}

/// What one frame is drawn with: the camera, the viewport and the shapes so far.
struct Pen<'a> {
    camera: &'a Camera,
    /// The action and `m^t`, computed once per frame.
    action: Action,
    mt: DQuat,
    width: f64,
    height: f64,
    e: f64,
    drawn: Vec<Drawn>,
}

impl Pen<'_> {
    /// `act(m^t, p)`.
    fn moved(&self, p: DQuat) -> DQuat {
        self.action.apply(self.mt, p)
    }

    fn visible(&self, p: DVec3) -> Option<[f64; 3]> {
        if !p.is_finite() || self.camera.distance - self.camera.to_view(p).z <= NEAR {
            return None;
        }
        let s = self.camera.project(p, self.width, self.height);
        (s.x.is_finite() && s.y.is_finite()).then_some([s.x, s.y, s.depth])
    }

    /// A curve of S³ (points in 4D): projected, cut near −1, drawn in runs with a depth each.
    fn curve(&mut self, points: &[DQuat], paint: Paint, bias: f64) {
        let pieces = projected_pieces(points, REACH);
        self.pieces(&pieces, paint, bias);
    }

    fn pieces(&mut self, pieces: &[Vec<DVec3>], paint: Paint, bias: f64) {
        for run in screen_runs(pieces, self.camera, self.width, self.height, RUN, NEAR) {
            self.drawn.push(Drawn {
                depth: run.depth + bias,
                shape: Shape::Polyline { points: run.points },
                paint,
            });
        }
    }

    fn segment(&mut self, a: DVec3, b: DVec3, paint: Paint, bias: f64) {
        self.pieces(&[vec![a, b]], paint, bias);
    }

    /// A circle of `radius` (before emphasis) at `p`, drawn just in front of what is at its depth.
    fn circle(&mut self, p: DVec3, radius: f64, paint: Paint) {
        if let Some([x, y, depth]) = self.visible(p) {
            self.drawn.push(Drawn {
                depth: depth - 0.1,
                shape: Shape::Circle {
                    center: [x, y],
                    radius: radius * self.e,
                },
                paint,
            });
        }
    }

    fn dot(&mut self, p: DVec3, radius: f64, color: Rgb) {
        self.circle(
            p,
            radius,
            Paint::fill(color, 1.0).with_stroke(BACKGROUND, 1.0, 1.5),
        );
    }

    fn ring(&mut self, p: DVec3, radius: f64, color: Rgb) {
        self.circle(
            p,
            radius,
            Paint::fill(BACKGROUND, 0.7).with_stroke(color, 1.0, 2.2),
        );
    }

    fn square(&mut self, p: DVec3, half: f64, color: Rgb) {
        if let Some([x, y, depth]) = self.visible(p) {
            let h = half * self.e;
            self.drawn.push(Drawn {
                depth: depth - 0.09,
                shape: Shape::Polygon {
                    points: vec![
                        [x - h, y - h],
                        [x + h, y - h],
                        [x + h, y + h],
                        [x - h, y + h],
                    ],
                },
                paint: Paint::fill(color, 1.0),
            });
        }
    }

    fn label(&mut self, p: DVec3, text: &str, color: Rgb, size: f64, align: Align) {
        if let Some([x, y, depth]) = self.visible(p) {
            let mut d = Drawn::text(LABEL_DEPTH + 1e-3 * depth, [x, y], text, size, color, align);
            d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 4.0);
            self.drawn.push(d);
        }
    }

    /// An arrowhead at `a` pointing towards `b` (screen directions), 11 px times the emphasis.
    fn arrow(&mut self, a: DVec3, b: DVec3, color: Rgb) {
        let (Some(pa), Some(pb)) = (self.visible(a), self.visible(b)) else {
            return;
        };
        let (dx, dy) = (pb[0] - pa[0], pb[1] - pa[1]);
        let length = dx.hypot(dy);
        if length.is_nan() || length <= 1e-9 {
            return;
        }
        let size = 11.0 * self.e;
        let (ux, uy) = (dx / length, dy / length);
        let tip = [pa[0] + ux * 0.5 * size, pa[1] + uy * 0.5 * size];
        let back = [tip[0] - ux * size, tip[1] - uy * size];
        self.drawn.push(Drawn {
            depth: pa[2] - 0.05,
            shape: Shape::Polygon {
                points: vec![
                    tip,
                    [back[0] - uy * 0.5 * size, back[1] + ux * 0.5 * size],
                    [back[0] + uy * 0.5 * size, back[1] - ux * 0.5 * size],
                ],
            },
            paint: Paint::fill(color, 1.0),
        });
    }
}

crate::record! {
    /// The hypersphere scene's state as given: the link's parameters (README, "Links").
    pub struct HypersphereState, patch HyperspherePatch {
        /// The point q, `[w, x, y, z]` as typed (any nonzero length; used normalized).
        q: [f64; 4] => "q",
        /// The multiplier m, `[w, x, y, z]` as typed (any nonzero length; used normalized).
        m: [f64; 4] => "m",
        /// How m acts: `left` (m p), `right` (p m) or `rotation` (m p m*).
        mode: String => "mode",
        /// The fraction of m applied, in [0, 1]: the picture shows `act(m^t, p)`.
        t: f64 => "t",
        /// Whether the ijk sphere (the pure unit quaternions, the unit sphere) is shown.
        sphere_ijk: bool => "ijk",
        /// Whether the 1ij sphere (z = 0 before m acts: a plane) is shown.
        sphere_1ij: bool => "1ij",
        /// Whether the 1ik sphere is shown.
        sphere_1ik: bool => "1ik",
        /// Whether the 1jk sphere is shown.
        sphere_1jk: bool => "1jk",
        /// Whether the circle 1, i, −1, −i is shown.
        circle: bool => "circle",
        /// Whether the interpolation paths from start to end are shown.
        paths: bool => "paths",
        /// Whether the Hopf fibres are shown.
        fibres: bool => "fibres",
        /// The start q0 as axis x, y, z and angle (radians), as in the slerp scene.
        start: [f64; 4] => "start",
        /// The end q1, the same way.
        end: [f64; 4] => "end",
        /// The camera's yaw and pitch, radians.
        camera: [f64; 2] => "camera",
        /// Whether Play sweeps t.
        play: bool => "play",
    }
}

crate::record! {
    /// Every number the hypersphere scene shows.
    pub struct HypersphereReadouts {
        /// The unit q, `[w, x, y, z]`.
        q: [f64; 4] => "q",
        /// `s(q) = (x, y, z)/(1 + w)`; null at q = −1.
        s: Option<[f64; 3]> => "s",
        /// `s(−q) = −s/|s|²`; null at q = 1.
        s_neg: Option<[f64; 3]> => "sNeg",
        /// q's rotation axis a (x for a real q).
        axis: [f64; 3] => "axis",
        /// q's angle θ in [0, 2π]: q = (cos θ/2, a sin θ/2).
        angle: f64 => "angle",
        /// `tan(θ/4)`, the distance of s(q) from the centre.
        tan_quarter: f64 => "tanQuarter",
        /// The unit multiplier m.
        m: [f64; 4] => "m",
        /// The fraction t of m applied.
        t: f64 => "t",
        /// `m^t`.
        m_t: [f64; 4] => "mt",
        /// `act(m^t, q)`: m^t q, q m^t or m^t q (m^t)*.
        product: [f64; 4] => "product",
        /// Its projection; null at −1.
        product_s: Option<[f64; 3]> => "productS",
        /// Where 1, i, j and k go: `act(m^t, 1)`, ..., 16 numbers, four quaternions.
        images: [f64; 16] => "images",
        /// The start q0 and end q1 of the paths.
        q0: [f64; 4] => "q0",
        q1: [f64; 4] => "q1",
    }
}

impl crate::scenes::Scene for HypersphereScene {
    type State = HypersphereState;
    type Patch = HyperspherePatch;
    type Readouts = HypersphereReadouts;

    fn state(&self) -> HypersphereState {
        HypersphereState {
            q: self.q_given,
            m: self.m_given,
            mode: ACTION_NAMES[self.action.index()].to_string(),
            t: self.t,
            sphere_ijk: self.spheres[0],
            sphere_1ij: self.spheres[1],
            sphere_1ik: self.spheres[2],
            sphere_1jk: self.spheres[3],
            circle: self.circle,
            paths: self.paths,
            fibres: self.fibres,
            start: self.start_given,
            end: self.end_given,
            camera: self.camera.orbit_angles(),
            play: self.play,
        }
    }

    fn set_state(&mut self, p: HyperspherePatch) -> Vec<Refusal> {
        let mut r = Refusals::default();
        if let Some(q) = p.q {
            r.check("q", self.set_q(q));
        }
        if let Some(m) = p.m {
            r.check("m", self.set_m(m));
        }
        if let Some(mode) = p.mode {
            match choice_index("the mode", &ACTION_NAMES, &mode) {
                Ok(i) => self.action = Action::from_index(i),
                Err(message) => r.say("mode", message),
            }
        }
        if let Some(t) = p.t {
            if let Err(message) = self.set_t(t) {
                r.say("t", message);
            }
        }
        for (index, (value, name)) in [
            (p.sphere_ijk, "ijk"),
            (p.sphere_1ij, "1ij"),
            (p.sphere_1ik, "1ik"),
            (p.sphere_1jk, "1jk"),
        ]
        .into_iter()
        .enumerate()
        {
            let _ = name;
            if let Some(v) = value {
                self.spheres[index] = v;
            }
        }
        if let Some(v) = p.circle {
            self.circle = v;
        }
        if let Some(v) = p.paths {
            self.paths = v;
        }
        if let Some(v) = p.fibres {
            self.fibres = v;
        }
        if let Some(v) = p.start {
            match orientation("the start angle", v) {
                Ok(_) => self.start_given = v,
                Err(e) => r.refuse("start", e),
            }
        }
        if let Some(v) = p.end {
            match orientation("the end angle", v) {
                Ok(_) => self.end_given = v,
                Err(e) => r.refuse("end", e),
            }
        }
        if let Some([yaw, pitch]) = p.camera {
            r.check("camera", self.camera.set_orbit(yaw, pitch));
        }
        if let Some(v) = p.play {
            self.play = v;
        }
        r.into_vec()
    }

    fn readouts(&self) -> HypersphereReadouts {
        let q = self.q();
        let (axis, angle) = axis_angle_of(q);
        let mut images = [0.0; 16];
        for (k, e) in [IDENTITY, I, J, K].into_iter().enumerate() {
            images[4 * k..4 * k + 4].copy_from_slice(&components(self.moved(e)));
        }
        let (q0, q1) = self.ends();
        HypersphereReadouts {
            q: components(q),
            s: stereographic(q).ok().map(|s| s.to_array()),
            s_neg: stereographic(-q).ok().map(|s| s.to_array()),
            axis: axis.to_array(),
            angle,
            tan_quarter: (angle / 4.0).tan(),
            m: components(self.m()),
            t: self.t,
            m_t: components(self.m_t()),
            product: components(self.product()),
            product_s: stereographic(self.product()).ok().map(|s| s.to_array()),
            images,
            q0: components(q0),
            q1: components(q1),
        }
    }

    fn advance(&mut self, dt: f64) -> MathResult<()> {
        HypersphereScene::advance(self, dt)
    }

    fn frame(&self, view: &Viewport) -> MathResult<Vec<Drawn>> {
        HypersphereScene::frame(self, view)
    }

    /// The axes and their labels as a kept layer (redrawn when the camera turns), the rest live.
    fn layers(
        &self,
        view: &Viewport,
        kept: &dyn Fn(usize, LayerKey) -> bool,
    ) -> MathResult<Vec<Layer>> {
        let key = self.still_key();
        let still = if kept(0, key) {
            Vec::new()
        } else {
            self.still(view)?
        };
        Ok(vec![
            Layer::kept(key, still),
            Layer::live(self.moving(view)?),
        ])
    }

    fn camera_mut(&mut self) -> Option<&mut Camera> {
        Some(&mut self.camera)
    }
}
