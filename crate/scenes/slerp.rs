//! The interpolation scene (`slerp`): lerp, nlerp and slerp (the sin formula and the power form
//! `q_i (q_i^-1 q_f)^t`) between a start and an end orientation, as pure math.
//!
//! The picture: a wireframe unit sphere on which the tip of one body axis is traced under each
//! method's `q(t)` for `t` in [0, 1] (one colour and one marker shape per method, marks at equal
//! steps of `t`), a small cube with its body axes at the current `t` of the followed method, and
//! below it a plot of the angular speed over `t` (rotation angle per unit of `t`, by finite
//! differences), which is flat only for slerp.
//!
//! Conventions: quaternions in (w, x, y, z) order, radians, right-handed, y up in the world;
//! screen coordinates are CSS pixels with y down. Start and end are given as axis and angle,
//! `q = (cos(theta/2), v sin(theta/2))`, so an angle of `theta + 360 degrees` gives `-q`.

use glam::{DQuat, DVec3};

use crate::error::{finite, MathResult};
use crate::interpolation::{lerp, nlerp, slerp, slerp_power, Path};
use crate::picture::{
    sort_far_to_near, Align, Drawn, Layer, LayerKey, Paint, Rgb, Shape, Viewport, BACKGROUND,
};
use crate::quaternion::{
    add, components, conjugate, dot, hamilton_product, norm, normalize, rotate_vector, sub,
    vector_length, vector_part, IDENTITY,
};
use crate::rotation::{axis_direction, rotation_axis};
use crate::scene::{lighten, shaded, Camera, X_COLOR, Y_COLOR, Z_COLOR};

/// One of the four interpolation methods the scene compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Raw component-wise `q0 + t (q1 - q0)`: no sign check, not normalized.
    Lerp,
    /// Normalized lerp, the short way.
    Nlerp,
    /// The sin formula `sin((1-t) Omega)/sin Omega p0 + sin(t Omega)/sin Omega p1`.
    Slerp,
    /// The power form `q_i (q_i^-1 q_f)^t`.
    SlerpPower,
}

impl Method {
    /// All four, in the order they are listed and drawn.
    pub const ALL: [Method; 4] = [
        Method::Lerp,
        Method::Nlerp,
        Method::Slerp,
        Method::SlerpPower,
    ];

    /// The name used in the legend and by the JS API: `lerp`, `nlerp`, `slerp`, `slerp-power`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Lerp => "lerp",
            Method::Nlerp => "nlerp",
            Method::Slerp => "slerp",
            Method::SlerpPower => "slerp-power",
        }
    }

    /// The method named `name` (see [`Method::name`]), or `None`.
    pub fn parse(name: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == name)
    }

    /// The colour of its path, marks and speed curve.
    pub fn color(self) -> Rgb {
        match self {
            Method::Lerp => LERP_COLOR,
            Method::Nlerp => NLERP_COLOR,
            Method::Slerp => SLERP_COLOR,
            Method::SlerpPower => POWER_COLOR,
        }
    }

    fn legend(self) -> &'static str {
        match self {
            Method::Lerp => "lerp (raw)",
            Method::Nlerp => "nlerp",
            Method::Slerp => "slerp (sin form)",
            Method::SlerpPower => "q_i (q_i^-1 q_f)^t",
        }
    }
}

/// Colour of lerp (pink; drawn dashed, with square marks).
pub const LERP_COLOR: Rgb = [240, 110, 200];
/// Colour of nlerp (violet; triangle marks).
pub const NLERP_COLOR: Rgb = [165, 135, 255];
/// Colour of slerp by the sin formula (cyan; round marks).
pub const SLERP_COLOR: Rgb = [60, 210, 230];
/// Colour of slerp in the power form (white; ring marks, dotted line over slerp's).
pub const POWER_COLOR: Rgb = [235, 238, 245];

/// How fast Play sweeps `t`: a quarter of [0, 1] per second, so 4 s from start to end.
pub const SWEEP_PER_SECOND: f64 = 0.25;
/// Steps of `t` between the marks on each path (marks at t = 0, 0.1, ..., 1).
pub const MARKS: usize = 10;
/// Samples of `t` in the speed plot.
pub const PLOT_SAMPLES: usize = 80;
/// The methods whose speed is plotted (slerp in the power form would lie on slerp's curve).
const PLOTTED: [Method; 3] = [Method::Lerp, Method::Nlerp, Method::Slerp];
/// Half the step of the central finite difference of the rotation angle.
pub const SPEED_STEP: f64 = 1e-4;
/// Below this `|q|` the angular speed is not computed (see [`SlerpScene::angular_speed`]).
pub const NEAR_ZERO: f64 = 1e-2;
/// Speeds below this (rad per unit t) are rounding noise for the plot's scale: a component
/// carries about 1e-16, and a difference over 2e-4 of t turns that into at most about 1e-10.
pub const SPEED_NOISE: f64 = 1e-9;

/// An orientation as a unit axis and an angle in radians: `q = (cos(theta/2), v sin(theta/2))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orientation {
    /// The unit axis.
    pub axis: DVec3,
    /// The angle in radians (any finite value; `theta + 2 pi` is the same rotation as `-q`).
    pub angle: f64,
}

impl Orientation {
    /// The axis (normalized) and angle; errors: the zero axis gives [`MathError::ZeroAxis`], NaN
    /// or infinity [`MathError::NotFinite`].
    pub fn new(axis: DVec3, angle: f64) -> MathResult<Orientation> {
        let axis = axis_direction(axis)?;
        finite("the angle", angle)?;
        Ok(Orientation { axis, angle })
    }

    /// The unit quaternion `(cos(theta/2), v sin(theta/2))`.
    ///
    /// Whole turns are taken out first, `theta = r + 2 pi k` with `r` in (-pi, pi], and each
    /// turn negates `q` (half the angle grows by pi): `q(theta) = (-1)^k q(r)`. The value is the
    /// same, but exact, so `theta` and `theta + 360 degrees` give exactly `q` and `-q`, and lerp
    /// from `q` to `-q` passes exactly through 0.
    pub fn quaternion(&self) -> DQuat {
        use std::f64::consts::{PI, TAU};
        let turns = ((self.angle - PI) / TAU).ceil();
        let rest = self.angle - turns * TAU;
        let q = rotation_axis(self.axis, rest).unwrap_or(IDENTITY);
        if turns.rem_euclid(2.0) == 1.0 {
            crate::quaternion::neg(q)
        } else {
            q
        }
    }

    /// The axis and angle of `q / |q|` keeping its sign: `theta = 2 atan2(|v|, w)` in [0, 2 pi],
    /// so `w < 0` gives an angle above pi and `rotation_axis` gives back `q` itself, not `-q`.
    /// With no vector part (`q = +-1`) the axis is `fallback`. Errors: `q = 0`.
    pub fn from_quaternion(q: DQuat, fallback: DVec3) -> MathResult<Orientation> {
        let q = normalize(q)?;
        let v = vector_part(q);
        let length = vector_length(v);
        if length == 0.0 {
            let angle = if q.w > 0.0 {
                0.0
            } else {
                std::f64::consts::TAU
            };
            return Orientation::new(fallback, angle);
        }
        Orientation::new(v / length, 2.0 * length.atan2(q.w))
    }
}

/// Which of the two orientations a drag turns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Which {
    Start,
    End,
}

/// The rotation angle (in [0, pi]) that takes the rotation `a` to the rotation `b`:
/// `2 atan2(|v|, |w|)` of `a^-1 b` for the unit `a`, `b` (the `|w|` makes the sign of either
/// irrelevant, as `q` and `-q` are the same rotation). `None` if either is zero.
pub fn rotation_between(a: DQuat, b: DQuat) -> Option<f64> {
    let a = normalize(a).ok()?;
    let b = normalize(b).ok()?;
    let r = hamilton_product(conjugate(a), b);
    Some(2.0 * vector_length(vector_part(r)).atan2(r.w.abs()))
}

/// The state of the interpolation scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SlerpScene {
    start: Orientation,
    end: Orientation,
    /// The start and end as given: axis x, y, z (any nonzero length) and angle, radians.
    start_given: [f64; 4],
    end_given: [f64; 4],
    t: f64,
    direction: f64,
    path: Path,
    follow: Method,
    traced: usize,
    camera: Camera,
    degrees: bool,
    drag: Drag,
    play: bool,
    /// The speed plot's largest value for the still picture's key (it takes every curve).
    plot_scale: PlotScale,
}

/// A remembered value, not part of the state: scenes with equal state are equal whatever it
/// holds.
#[derive(Debug, Clone, Default)]
struct PlotScale(std::cell::Cell<Option<(LayerKey, f64)>>);

impl PartialEq for PlotScale {
    fn eq(&self, _: &PlotScale) -> bool {
        true
    }
}

impl PlotScale {
    fn get(&self) -> Option<(LayerKey, f64)> {
        self.0.get()
    }

    fn set(&self, value: Option<(LayerKey, f64)>) {
        self.0.set(value);
    }
}

/// Which shapes of the picture to list: those that stay while only `t` moves (the sphere, the
/// paths and their marks, the legend, the plot's curves), those that move with `t` (the cube
/// and its axes, the marks at `t`, the `t` label, the plot's line and marks at `t`), or both.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    Still,
    Moving,
    Both,
}

impl Part {
    fn still(self) -> bool {
        self != Part::Moving
    }

    fn moving(self) -> bool {
        self != Part::Still
    }
}

/// What dragging the picture does: orbit the camera or turn one of the orientations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drag {
    Orbit,
    Start,
    End,
}

/// The link names of [`Drag`]'s choices, in order.
pub const DRAG_NAMES: [&str; 3] = ["orbit", "start", "end"];
/// The link names of the traced body axis tip (0, 1, 2).
pub const TRACED_NAMES: [&str; 3] = ["x", "y", "z"];

/// The camera of this scene: closer than the cube scene's, as the sphere has radius 1.
pub fn default_camera() -> Camera {
    Camera {
        yaw: 0.55,
        pitch: 0.4,
        distance: 3.15,
        fov: 0.75,
    }
}

impl Default for SlerpScene {
    /// Start 30 degrees about z, end 150 degrees about (1, 1, 0); `t = 0.3`; shortest path; the
    /// cube follows slerp; the tip of the body y axis is traced.
    fn default() -> SlerpScene {
        SlerpScene {
            start: Orientation {
                axis: DVec3::Z,
                angle: 30f64.to_radians(),
            },
            end: Orientation {
                axis: DVec3::new(1.0, 1.0, 0.0).normalize(),
                angle: 150f64.to_radians(),
            },
            start_given: [0.0, 0.0, 1.0, 30f64.to_radians()],
            end_given: [1.0, 1.0, 0.0, 150f64.to_radians()],
            t: 0.3,
            direction: 1.0,
            path: Path::Shortest,
            follow: Method::Slerp,
            traced: 1,
            camera: default_camera(),
            degrees: false,
            drag: Drag::Orbit,
            play: true,
            plot_scale: PlotScale::default(),
        }
    }
}

impl SlerpScene {
    /// Sets the start orientation (axis normalized; angle in radians). On error it stays.
    pub fn set_start(&mut self, axis: DVec3, angle: f64) -> MathResult<()> {
        self.start = Orientation::new(axis, angle)?;
        self.start_given = [axis.x, axis.y, axis.z, angle];
        Ok(())
    }

    /// Sets the end orientation (axis normalized; angle in radians). On error it stays.
    pub fn set_end(&mut self, axis: DVec3, angle: f64) -> MathResult<()> {
        self.end = Orientation::new(axis, angle)?;
        self.end_given = [axis.x, axis.y, axis.z, angle];
        Ok(())
    }

    pub fn start(&self) -> Orientation {
        self.start
    }

    pub fn end(&self) -> Orientation {
        self.end
    }

    /// The start quaternion `q0` (unit).
    pub fn q0(&self) -> DQuat {
        self.start.quaternion()
    }

    /// The end quaternion `q1` (unit), as typed: `-q1` is not substituted here.
    pub fn q1(&self) -> DQuat {
        self.end.quaternion()
    }

    /// Sets `t`, clamped to [0, 1]. NaN or infinity is an error; the old `t` stays.
    pub fn set_t(&mut self, t: f64) -> MathResult<()> {
        self.t = finite("t", t)?.clamp(0.0, 1.0);
        Ok(())
    }

    pub fn t(&self) -> f64 {
        self.t
    }

    /// Moves `t` by `dt` seconds of Play, back and forth between 0 and 1
    /// ([`SWEEP_PER_SECOND`]). Non-finite `dt` is an error.
    pub fn advance(&mut self, dt: f64) -> MathResult<()> {
        finite("the time step", dt)?;
        let mut t = self.t + self.direction * SWEEP_PER_SECOND * dt;
        // Reflect at the ends (a step never exceeds one sweep, but loop to be safe).
        for _ in 0..4 {
            if t > 1.0 {
                t = 2.0 - t;
                self.direction = -1.0;
            } else if t < 0.0 {
                t = -t;
                self.direction = 1.0;
            } else {
                break;
            }
        }
        self.t = t.clamp(0.0, 1.0);
        Ok(())
    }

    /// Shortest path (`true`) or the long way (`false`) for both slerps (see [`Path`]); lerp
    /// never checks the sign and nlerp always takes the short way.
    pub fn set_shortest(&mut self, shortest: bool) {
        self.path = if shortest {
            Path::Shortest
        } else {
            Path::Longest
        };
    }

    pub fn path(&self) -> Path {
        self.path
    }

    /// The method whose `q(t)` turns the cube.
    pub fn set_follow(&mut self, method: Method) {
        self.follow = method;
    }

    pub fn follow(&self) -> Method {
        self.follow
    }

    /// Which body axis tip is traced: 0 (x), 1 (y) or 2 (z). Returns `false` (and changes
    /// nothing) for any other number.
    pub fn set_traced(&mut self, axis: usize) -> bool {
        if axis > 2 {
            return false;
        }
        self.traced = axis;
        true
    }

    pub fn traced(&self) -> usize {
        self.traced
    }

    /// The traced body vector (a unit coordinate axis).
    pub fn traced_vector(&self) -> DVec3 {
        [DVec3::X, DVec3::Y, DVec3::Z][self.traced]
    }

    /// Whether the plot labels speeds in degrees (the page's angle unit).
    pub fn set_degrees(&mut self, degrees: bool) {
        self.degrees = degrees;
    }

    pub fn camera(&self) -> Camera {
        self.camera
    }

    pub fn reset_camera(&mut self) {
        self.camera = default_camera();
    }

    /// The camera, to change in place (e.g. [`Camera::set_orbit`]).
    pub fn camera_mut(&mut self) -> &mut Camera {
        &mut self.camera
    }

    /// Turns the start or the end orientation as seen on screen: `right` radians about the
    /// screen's up axis (a drag to the right turns the front to the right) and `down` radians
    /// about the screen's right axis (a drag down turns the top towards the viewer), applied in
    /// the world frame: `q' = d q`. The sign of `q` is kept (the angle may go past pi), so a
    /// drag never flips `q0 . q1` by itself.
    pub fn turn(&mut self, which: Which, right: f64, down: f64) -> MathResult<()> {
        finite("the drag right", right)?;
        finite("the drag down", down)?;
        let to_world = conjugate(self.camera.view());
        let up = rotate_vector(to_world, DVec3::Y)?;
        let side = rotate_vector(to_world, DVec3::X)?;
        let d = hamilton_product(rotation_axis(up, right)?, rotation_axis(side, down)?);
        let old = match which {
            Which::Start => self.start,
            Which::End => self.end,
        };
        let new = Orientation::from_quaternion(hamilton_product(d, old.quaternion()), old.axis)?;
        let given = [new.axis.x, new.axis.y, new.axis.z, new.angle];
        match which {
            Which::Start => (self.start, self.start_given) = (new, given),
            Which::End => (self.end, self.end_given) = (new, given),
        }
        Ok(())
    }

    /// The dot product `q0 . q1` of the unit start and end quaternions; its sign decides the
    /// short way: negative means `-q1` is nearer.
    pub fn dot(&self) -> f64 {
        dot(self.q0(), self.q1())
    }

    /// The end `p1` both slerps use: `q1` or `-q1`, as the path asks (see [`Path::choose_end`]).
    pub fn chosen_end(&self) -> DQuat {
        self.path.choose_end(self.q0(), self.q1())
    }

    /// Whether slerp uses `-q1` instead of `q1`.
    pub fn flipped(&self) -> bool {
        let d = self.dot();
        match self.path {
            Path::Shortest => d < 0.0,
            Path::Longest => d > 0.0,
            Path::AsGiven => false,
        }
    }

    /// `Omega = arccos(p0 . p1)`, the angle on the 4D sphere between `p0 = q0` and the chosen
    /// `p1`, computed as `2 atan2(|p0 - p1|, |p0 + p1|)` (the same value, precise when the two
    /// are nearly equal). The rotation swept is `2 Omega`.
    pub fn omega(&self) -> f64 {
        let (p0, p1) = (self.q0(), self.chosen_end());
        2.0 * norm(sub(p0, p1)).atan2(norm(add(p0, p1)))
    }

    /// The weights `(sin((1-t) Omega)/sin Omega, sin(t Omega)/sin Omega)` of `p0` and `p1` at
    /// `t`; their limit `(1 - t, t)` when `Omega` is below 1e-12. For `p1 = -p0` (`Omega = pi`,
    /// only on the long path) `sin Omega = 0`: the weights are not finite and slerp turns about
    /// the body x axis instead (see [`crate::interpolation::slerp`]).
    pub fn weights(&self, t: f64) -> (f64, f64) {
        let omega = self.omega();
        if omega < 1e-12 {
            return (1.0 - t, t);
        }
        let s = omega.sin();
        (((1.0 - t) * omega).sin() / s, (t * omega).sin() / s)
    }

    /// `q(t)` of `method`. Lerp gets `q0` and `q1` as given; nlerp takes the short way; both
    /// slerps use the chosen path. Errors: only for non-finite `t`.
    pub fn at(&self, method: Method, t: f64) -> MathResult<DQuat> {
        let (q0, q1) = (self.q0(), self.q1());
        match method {
            Method::Lerp => lerp(q0, q1, t),
            Method::Nlerp => nlerp(q0, q1, t),
            Method::Slerp => slerp(q0, q1, t, self.path),
            Method::SlerpPower => slerp_power(q0, q1, t, self.path),
        }
    }

    /// `|lerp(t)|`: 1 at the ends, below 1 in between (0 half way from `q` to `-q`).
    pub fn lerp_norm(&self, t: f64) -> MathResult<f64> {
        Ok(norm(self.at(Method::Lerp, t)?))
    }

    /// The largest component difference between the two forms of slerp at `t` (about 1e-16).
    pub fn slerp_difference(&self, t: f64) -> MathResult<f64> {
        let a = components(self.at(Method::Slerp, t)?);
        let b = components(self.at(Method::SlerpPower, t)?);
        Ok(a.iter()
            .zip(b)
            .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs())))
    }

    /// The angular speed of `method` at `t`: rotation angle per unit of `t` (radians), by the
    /// central difference `angle(q(t - h), q(t + h)) / 2h` with `h` = [`SPEED_STEP`] (one-sided
    /// at 0 and 1). Constant `2 Omega` for slerp.
    ///
    /// `None` where `|q| < 0.01` on either side (only lerp, near its pass through 0 from `q` to
    /// `-q`): there the direction of `q`, and so the rotation, is rounding noise.
    pub fn angular_speed(&self, method: Method, t: f64) -> Option<f64> {
        let a = (t - SPEED_STEP).max(0.0);
        let b = (t + SPEED_STEP).min(1.0);
        let qa = self.at(method, a).ok()?;
        let qb = self.at(method, b).ok()?;
        if norm(qa) < NEAR_ZERO || norm(qb) < NEAR_ZERO {
            return None;
        }
        Some(rotation_between(qa, qb)? / (b - a))
    }

    /// Where the traced body axis tip is under `method`'s `q(t)`, on the unit sphere. `None`
    /// where `q(t)` is zero.
    pub fn traced_point(&self, method: Method, t: f64) -> Option<DVec3> {
        let q = self.at(method, t).ok()?;
        rotate_vector(q, self.traced_vector()).ok()
    }

    /// The primitives of one frame on a `width` x `height` viewport (CSS pixels), with text and
    /// spacing scaled by `emphasis`: the sphere and paths in the top part, the speed plot below.
    pub fn frame(&self, width: f64, height: f64, emphasis: f64) -> Vec<Drawn> {
        self.shapes(Part::Both, width, height, emphasis)
    }

    /// The shapes of `part` of the frame (see [`SlerpScene::frame`]), sorted far to near.
    pub fn shapes(&self, part: Part, width: f64, height: f64, emphasis: f64) -> Vec<Drawn> {
        let e = emphasis;
        let split = sphere_height(height);
        let mut drawn = Vec::with_capacity(if part == Part::Moving { 64 } else { 1200 });
        if part.still() {
            self.draw_sphere(&mut drawn, width, split);
        }
        self.draw_paths(&mut drawn, part, width, split);
        if part.moving() {
            self.draw_object(&mut drawn, width, split);
        }
        self.draw_legend(&mut drawn, part, width, split, e);
        self.draw_plot(
            &mut drawn,
            part,
            width,
            split,
            height,
            e,
            self.still_key(width, height, e),
        );
        sort_far_to_near(&mut drawn);
        drawn
    }

    /// The key of everything the still part of the picture is drawn from: all the state but
    /// `t` (and the drag mode and Play, which draw nothing), and the viewport.
    pub fn still_key(&self, width: f64, height: f64, emphasis: f64) -> LayerKey {
        let c = self.camera;
        LayerKey::default()
            .with_all(&self.start_given)
            .with_all(&self.end_given)
            .with_all(&[self.start.angle, self.end.angle])
            .with_all(&[f64::from(self.path as u8), f64::from(self.follow as u8)])
            .with_all(&[self.traced as f64, f64::from(u8::from(self.degrees))])
            .with_all(&[c.yaw, c.pitch, c.distance, c.fov, width, height, emphasis])
    }

    /// The picture as layers: the still shapes in three kept layers (behind the sphere's
    /// translucent disk; the disk and the grid's front half; the front of the sphere, the
    /// legend and the plot), the moving ones in live layers between them (behind the disk; the
    /// cube's faces and what is as deep, which the paths cover; the rest, over everything).
    /// `kept(index, key)`: whether the renderer still has layer `index` drawn with `key`.
    pub fn layers(&self, view: &Viewport, kept: &dyn Fn(usize, LayerKey) -> bool) -> Vec<Layer> {
        let (w, h, e) = (view.width, view.height, view.emphasis);
        let key = self.still_key(w, h, e);
        let d = self.camera.distance;
        // The cube's faces are never nearer than its half size (0.2) in front of its centre.
        let cube_front = d - 0.2 - 1e-9;
        let disk_front = d - 1e-6;
        let mut still = [Vec::new(), Vec::new(), Vec::new()];
        if ![0, 2, 4].iter().all(|i| kept(*i, key)) {
            for item in self.shapes(Part::Still, w, h, e) {
                let band = if item.depth > d {
                    0
                } else if item.depth >= disk_front {
                    1
                } else {
                    2
                };
                still[band].push(item);
            }
        }
        let mut moving = [Vec::new(), Vec::new(), Vec::new()];
        for item in self.shapes(Part::Moving, w, h, e) {
            let band = if item.depth > d {
                0
            } else if item.depth >= cube_front {
                1
            } else {
                2
            };
            moving[band].push(item);
        }
        let [s0, s1, s2] = still;
        let [m0, m1, m2] = moving;
        vec![
            Layer::kept(key, s0),
            Layer::live(m0),
            Layer::kept(key, s1),
            Layer::live(m1),
            Layer::kept(key, s2),
            Layer::live(m2),
        ]
    }

    fn draw_sphere(&self, drawn: &mut Vec<Drawn>, width: f64, height: f64) {
        let camera = &self.camera;
        let d = camera.distance;
        // Whole runs per side: the back half goes under the translucent disk (depth > d), the
        // front half just over it, so it stays under the paths and the cube.
        let mut circle = |points: &[DVec3], color: Rgb, front_alpha: f64| {
            let points: Vec<Option<DVec3>> = points.iter().copied().map(Some).collect();
            for run in surface_runs(&points, camera, width, height) {
                let mut line = Drawn {
                    depth: if run.front { d - 1e-6 } else { d + 0.5 },
                    shape: Shape::Polyline { points: run.points },
                    paint: Paint::stroke(color, 1.0),
                };
                if let Some(stroke) = line.paint.stroke.as_mut() {
                    stroke.1 = if run.front { front_alpha } else { 0.3 };
                }
                drawn.push(line);
            }
        };
        let ring = |f: &dyn Fn(f64) -> DVec3| -> Vec<DVec3> {
            (0..=72)
                .map(|i| f(i as f64 / 72.0 * std::f64::consts::TAU))
                .collect()
        };
        let grid: Rgb = [120, 140, 180];
        for lat in [-60.0f64, -30.0, 0.0, 30.0, 60.0] {
            let (s, c) = lat.to_radians().sin_cos();
            let points = ring(&|a: f64| DVec3::new(c * a.cos(), s, c * a.sin()));
            circle(&points, grid, if lat == 0.0 { 0.75 } else { 0.5 });
        }
        for lon in 0..6 {
            let (s, c) = (lon as f64 * 30.0f64.to_radians()).sin_cos();
            let points = ring(&|a: f64| DVec3::new(c * a.cos(), a.sin(), s * a.cos()));
            circle(&points, grid, 0.5);
        }
        // The silhouette: the circle of tangent points, radius sqrt(1 - 1/d^2) around e/d^2.
        // A translucent disk at the depth of the centre dims everything behind the sphere.
        let to_world = conjugate(camera.view());
        let r = (1.0 - 1.0 / (d * d)).sqrt();
        let outline: Vec<[f64; 2]> = (0..96)
            .map(|i| {
                let a = i as f64 / 96.0 * std::f64::consts::TAU;
                let v = DVec3::new(r * a.cos(), r * a.sin(), 1.0 / d);
                let p = camera.project(rotate_vector(to_world, v).unwrap_or(v), width, height);
                [p.x, p.y]
            })
            .collect();
        drawn.push(Drawn {
            depth: d,
            shape: Shape::Polygon { points: outline },
            paint: Paint::fill([30, 38, 58], 0.62).with_stroke([150, 165, 205], 0.8, 1.4),
        });
    }

    fn draw_paths(&self, drawn: &mut Vec<Drawn>, part: Part, width: f64, height: f64) {
        let camera = &self.camera;
        let project = |p: DVec3| camera.project(p, width, height);
        const SAMPLES: usize = 60;
        for (order, method) in Method::ALL.into_iter().enumerate() {
            let bias = 1e-3 * (4 - order) as f64;
            let color = method.color();
            let (line_width, dashed) = match method {
                Method::Lerp => (2.0, true),
                Method::Nlerp => (3.0, false),
                Method::Slerp => (5.0, false),
                Method::SlerpPower => (1.2, true),
            };
            if part.moving() {
                if let Some(p) = self.traced_point(method, self.t) {
                    let s = project(p);
                    drawn.push(mark(method, [s.x, s.y], s.depth - bias - 0.03, 1.9));
                }
            }
            if !part.still() {
                continue;
            }
            let points: Vec<Option<DVec3>> = (0..=SAMPLES)
                .map(|i| self.traced_point(method, i as f64 / SAMPLES as f64))
                .collect();
            // Front runs sort by their farthest point, so the marks on them come after; back
            // runs go under the disk, over the back of the grid.
            for run in surface_runs(&points, camera, width, height) {
                let depth = if run.front {
                    run.farthest
                } else {
                    camera.distance + 0.1
                };
                drawn.push(Drawn {
                    depth: depth - bias,
                    shape: Shape::Polyline { points: run.points },
                    paint: Paint {
                        dashed,
                        ..Paint::stroke(color, line_width)
                    },
                });
            }
            // Marks at equal steps of t: evenly spaced only for slerp.
            for k in 0..=MARKS {
                let t = k as f64 / MARKS as f64;
                if let Some(p) = self.traced_point(method, t) {
                    let s = project(p);
                    drawn.push(mark(method, [s.x, s.y], s.depth - bias - 0.01, 1.0));
                }
            }
        }
        if !part.still() {
            return;
        }
        // Where the paths start and end.
        // q0 a little above its point and q1 below, so both show when they coincide.
        for (q, text, lift) in [(self.q0(), "q0", -9.0), (self.q1(), "q1", 9.0)] {
            if let Ok(p) = rotate_vector(q, self.traced_vector()) {
                let s = project(p * 1.16);
                let mut d = Drawn::text(
                    s.depth - 0.05,
                    [s.x, s.y + lift],
                    text,
                    15.0,
                    [240, 240, 250],
                    Align::Center,
                );
                d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 4.0);
                drawn.push(d);
            }
        }
    }

    fn draw_object(&self, drawn: &mut Vec<Drawn>, width: f64, height: f64) {
        let camera = &self.camera;
        let project = |p: DVec3| camera.project(p, width, height);
        let q = match self.at(self.follow, self.t) {
            Ok(q) if norm(q) > 0.0 => q,
            _ => {
                let mut d = Drawn::text(
                    0.2,
                    [0.5 * width, 0.5 * height],
                    format!("{}(t) = 0: no rotation to show", self.follow.name()),
                    15.0,
                    LERP_COLOR,
                    Align::Center,
                );
                d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 4.0);
                drawn.push(d);
                return;
            }
        };
        let turn = |p: DVec3| rotate_vector(q, p).unwrap_or(p);
        // A small cube, shaded by a fixed light.
        let light = DVec3::new(-0.4, 0.7, 0.6).normalize();
        let eye = DVec3::new(0.0, 0.0, camera.distance);
        let half = 0.2;
        let faces: [(DVec3, DVec3, DVec3, Rgb); 6] = [
            (DVec3::X, DVec3::Y, DVec3::Z, [236, 110, 118]),
            (-DVec3::X, DVec3::Z, DVec3::Y, [236, 110, 118]),
            (DVec3::Y, DVec3::Z, DVec3::X, [110, 200, 130]),
            (-DVec3::Y, DVec3::X, DVec3::Z, [110, 200, 130]),
            (DVec3::Z, DVec3::X, DVec3::Y, [110, 150, 236]),
            (-DVec3::Z, DVec3::Y, DVec3::X, [110, 150, 236]),
        ];
        for (n, u, v, color) in faces {
            let corners = [n + u + v, n - u + v, n - u - v, n + u - v].map(|c| turn(c * half));
            let centre = camera.to_view(turn(n * half));
            let normal = camera.to_view(turn(n)) - camera.to_view(DVec3::ZERO);
            let facing = normal.dot(eye - centre) > 0.0;
            if !facing {
                continue;
            }
            let shade = 0.55 + 0.45 * normal.dot(light).max(0.0);
            let points = corners
                .iter()
                .map(|c| project(*c))
                .map(|p| [p.x, p.y])
                .collect();
            drawn.push(Drawn {
                depth: camera.distance - centre.z,
                shape: Shape::Polygon { points },
                paint: Paint::fill(shaded(color, shade), 0.9).with_stroke(
                    [235, 240, 250],
                    0.8,
                    1.0,
                ),
            });
        }
        // The body axes, from the cube to the sphere: the traced one ends on its path.
        for (i, (axis, color, text)) in [
            (DVec3::X, X_COLOR, "x"),
            (DVec3::Y, Y_COLOR, "y"),
            (DVec3::Z, Z_COLOR, "z"),
        ]
        .into_iter()
        .enumerate()
        {
            let pieces = 8;
            let width_px = if i == self.traced { 3.5 } else { 2.5 };
            for k in 0..pieces {
                let a = turn(axis * (half + (1.0 - half) * k as f64 / pieces as f64));
                let b = turn(axis * (half + (1.0 - half) * (k + 1) as f64 / pieces as f64));
                let (pa, pb) = (project(a), project(b));
                drawn.push(Drawn::line(
                    0.5 * (pa.depth + pb.depth) - 2e-3,
                    [pa.x, pa.y],
                    [pb.x, pb.y],
                    color,
                    width_px,
                ));
            }
            let tip = project(turn(axis * 0.78) + 0.12 * camera_side(camera));
            let mut d = Drawn::text(
                tip.depth - 0.02,
                [tip.x, tip.y],
                text,
                16.0,
                lighten(color, 0.35),
                Align::Center,
            );
            d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 4.0);
            drawn.push(d);
        }
    }

    fn draw_legend(&self, drawn: &mut Vec<Drawn>, part: Part, width: f64, height: f64, e: f64) {
        if part.moving() {
            let mut d = Drawn::text(
                -1.2,
                [width - 12.0, 16.0 + 19.0 * e],
                format!("t = {}", crate::decimal::fixed(self.t, 2)),
                12.5,
                [200, 208, 225],
                Align::Right,
            );
            d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 3.0);
            drawn.push(d);
        }
        if !part.still() {
            return;
        }
        let x = 14.0 * e.min(1.3);
        for (i, method) in Method::ALL.into_iter().enumerate() {
            let y = height - 14.0 - 19.0 * e * (3 - i) as f64;
            let color = method.color();
            let mut line = Drawn::line(-1.0, [x, y], [x + 26.0 * e, y], color, 2.0);
            line.paint.dashed = matches!(method, Method::Lerp | Method::SlerpPower);
            drawn.push(line);
            drawn.push(mark(method, [x + 13.0 * e, y], -1.1, e.min(1.4)));
            let text = if method == self.follow {
                format!("{}  \u{2190} cube", method.legend())
            } else {
                method.legend().to_string()
            };
            let mut d = Drawn::text(
                -1.2,
                [x + 34.0 * e, y],
                text,
                12.5,
                lighten(color, 0.25),
                Align::Left,
            );
            d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 3.0);
            drawn.push(d);
        }
        let axis = ["x", "y", "z"][self.traced];
        let mut d = Drawn::text(
            -1.2,
            [width - 12.0, 16.0],
            format!("traced: tip of body {axis}"),
            12.5,
            [200, 208, 225],
            Align::Right,
        );
        d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 3.0);
        drawn.push(d);
    }

    /// The angular speed of lerp, nlerp and slerp at the plot's samples of `t`.
    fn speed_curves(&self) -> Vec<Vec<Option<f64>>> {
        PLOTTED
            .iter()
            .map(|m| {
                (0..=PLOT_SAMPLES)
                    .map(|i| self.angular_speed(*m, i as f64 / PLOT_SAMPLES as f64))
                    .collect()
            })
            .collect()
    }

    #[allow(clippy::too_many_arguments)]
    fn draw_plot(
        &self,
        drawn: &mut Vec<Drawn>,
        part: Part,
        width: f64,
        top: f64,
        height: f64,
        e: f64,
        key: LayerKey,
    ) {
        if part.still() {
            let panel = [[0.0, top], [width, top], [width, height], [0.0, height]];
            drawn.push(Drawn {
                depth: -2.0,
                shape: Shape::Polygon {
                    points: panel.to_vec(),
                },
                paint: Paint::fill([22, 27, 40], 1.0),
            });
            drawn.push(Drawn::line(
                -2.1,
                [0.0, top],
                [width, top],
                [60, 70, 95],
                1.0,
            ));
        }
        let left = 24.0 + 56.0 * e;
        let right = width - 14.0;
        let y0 = height - 12.0 - 18.0 * e;
        let y1 = top + 16.0 + 34.0 * e;
        if right - left < 20.0 || y0 - y1 < 10.0 {
            return;
        }
        const SAMPLES: usize = PLOT_SAMPLES;
        let plotted = PLOTTED;
        let largest_of = |curves: &[Vec<Option<f64>>]| {
            let largest = curves
                .iter()
                .flatten()
                .flatten()
                .fold(0.0_f64, |m, v| m.max(*v));
            if largest > SPEED_NOISE {
                largest
            } else {
                0.0
            }
        };
        let curves = if part.still() {
            self.speed_curves()
        } else {
            Vec::new()
        };
        let largest = match self.plot_scale.get() {
            Some((k, largest)) if k == key => largest,
            _ => {
                let largest = if part.still() {
                    largest_of(&curves)
                } else {
                    largest_of(&self.speed_curves())
                };
                self.plot_scale.set(Some((key, largest)));
                largest
            }
        };
        let top_value = if largest > 0.0 { largest * 1.2 } else { 1.0 };
        let sx = |t: f64| left + (right - left) * t;
        let sy = |v: f64| y0 - (y0 - y1) * (v / top_value);
        if part.moving() {
            // Now: a dashed line at the current t, a mark on each curve.
            let mut now = Drawn::line(
                -2.8,
                [sx(self.t), y0],
                [sx(self.t), y1],
                [200, 208, 225],
                1.0,
            );
            now.paint.dashed = true;
            drawn.push(now);
            for (order, method) in plotted.iter().enumerate() {
                if let Some(v) = self.angular_speed(*method, self.t) {
                    drawn.push(mark(
                        *method,
                        [sx(self.t), sy(v)],
                        -3.5 - 0.1 * order as f64,
                        1.2,
                    ));
                }
            }
        }
        if !part.still() {
            return;
        }
        let axis_color: Rgb = [150, 160, 185];
        drawn.push(Drawn::line(-2.2, [left, y0], [right, y0], axis_color, 1.0));
        drawn.push(Drawn::line(-2.2, [left, y0], [left, y1], axis_color, 1.0));
        let text = |at: [f64; 2], s: String, align: Align| {
            Drawn::text(-2.5, at, s, 12.0, [190, 198, 215], align)
        };
        drawn.push(text(
            [12.0, top + 12.0 * e],
            "angular speed: rotation angle per unit t (finite differences)".into(),
            Align::Left,
        ));
        for (t, s) in [(0.0, "0"), (0.5, "0.5"), (1.0, "1")] {
            drawn.push(text([sx(t), y0 + 12.0 * e], s.into(), Align::Center));
        }
        drawn.push(text(
            [sx(0.75), y0 + 12.0 * e],
            "t \u{2192}".into(),
            Align::Center,
        ));
        let unit = |v: f64| {
            let (v, u) = if self.degrees {
                (v.to_degrees(), "\u{b0}")
            } else {
                (v, " rad")
            };
            if v != 0.0 && v.abs() < 0.01 {
                format!("{}{u}", crate::decimal::exponent(v, 2))
            } else {
                format!("{}{u}", crate::decimal::fixed(v, 2))
            }
        };
        drawn.push(text([left - 6.0, y0], unit(0.0), Align::Right));
        if largest > 0.0 {
            drawn.push(Drawn::line(
                -2.2,
                [left - 3.0, sy(largest)],
                [left + 3.0, sy(largest)],
                axis_color,
                1.0,
            ));
            drawn.push(text(
                [left + 6.0, sy(largest) - 9.0 * e],
                format!("max {}", unit(largest)),
                Align::Left,
            ));
        }
        for (order, (method, curve)) in plotted.iter().zip(&curves).enumerate() {
            let (line_width, dashed) = match method {
                Method::Lerp => (2.0, true),
                Method::Nlerp => (2.5, false),
                _ => (3.5, false),
            };
            let mut run: Vec<[f64; 2]> = Vec::new();
            let flush = |run: &mut Vec<[f64; 2]>, drawn: &mut Vec<Drawn>| {
                if run.len() >= 2 {
                    drawn.push(Drawn {
                        depth: -3.0 - 0.1 * (3 - order) as f64,
                        shape: Shape::Polyline {
                            points: std::mem::take(run),
                        },
                        paint: Paint {
                            dashed,
                            ..Paint::stroke(method.color(), line_width)
                        },
                    });
                }
                run.clear();
            };
            for (i, v) in curve.iter().enumerate() {
                match v {
                    Some(v) => run.push([sx(i as f64 / SAMPLES as f64), sy(*v)]),
                    None => flush(&mut run, drawn),
                }
            }
            flush(&mut run, drawn);
        }
        // Which curve is which, in a row under the title: slerp's is the flat one.
        let mut x = right;
        for method in [Method::Lerp, Method::Nlerp, Method::Slerp] {
            let label = match method {
                Method::Slerp => "slerp: constant",
                m => m.name(),
            };
            let y = top + 12.0 * e + 17.0 * e;
            let mut d = Drawn::text(
                -4.0,
                [x, y],
                label,
                12.0,
                lighten(method.color(), 0.25),
                Align::Right,
            );
            d.paint = d.paint.with_stroke([22, 27, 40], 1.0, 3.0);
            drawn.push(d);
            let advance = 7.0 * e * label.len() as f64 + 8.0 * e;
            let mut sample = Drawn::line(
                -4.0,
                [x - advance - 22.0 * e, y],
                [x - advance, y],
                method.color(),
                2.5,
            );
            sample.paint.dashed = method == Method::Lerp;
            drawn.push(sample);
            x -= advance + 34.0 * e;
        }
    }
}

crate::record! {
    /// The interpolation scene's state as given: the link's parameters (README, "Links").
    pub struct SlerpState, patch SlerpPatch {
        /// The start `q0`: axis x, y, z as given (any nonzero length) and the angle, radians.
        start: [f64; 4] => "start",
        /// The end `q1`, as `start`.
        end: [f64; 4] => "end",
        /// The interpolation parameter, in [0, 1].
        t: f64 => "t",
        /// Both slerps take the shortest path (`false`: the long way).
        shortest: bool => "shortest",
        /// The method the cube follows: `lerp`, `nlerp`, `slerp` or `slerp-power`.
        follow: String => "follow",
        /// The body axis whose tip is traced: `x`, `y` or `z`.
        traced: String => "traced",
        /// What dragging the picture does: `orbit`, `start` or `end`.
        drag: String => "drag",
        /// The camera's yaw and pitch, radians.
        camera: [f64; 2] => "camera",
        /// Whether `t` sweeps by itself.
        play: bool => "play",
    }
}

crate::record! {
    /// Every number the interpolation scene shows.
    pub struct SlerpReadouts {
        /// The interpolation parameter.
        t: f64 => "t",
        /// `q0` and `q1` (unit, `[w, x, y, z]`; `q1` as given, before any flip).
        q0: [f64; 4] => "q0",
        q1: [f64; 4] => "q1",
        /// `q0 . q1`: negative means `-q1` is nearer.
        dot: f64 => "dot",
        /// Whether the slerps use `-q1` for `p1`.
        flipped: bool => "flipped",
        /// `Omega = arccos(p0 . p1)`, radians; the rotation swept is `2 Omega`.
        omega: f64 => "omega",
        /// The sin-formula weights of `p0` and `p1` at `t`.
        weights: [f64; 2] => "weights",
        /// `q(t)` of each method, `[w, x, y, z]`.
        lerp: [f64; 4] => "lerp",
        nlerp: [f64; 4] => "nlerp",
        slerp: [f64; 4] => "slerp",
        slerp_power: [f64; 4] => "slerpPower",
        /// `|lerp(t)|`.
        lerp_norm: f64 => "lerpNorm",
        /// The largest component difference between the two forms of slerp.
        slerp_difference: f64 => "slerpDifference",
        /// The angular speed of each method, radians per unit `t` (`null` where `|q| ~ 0`).
        speed_lerp: Option<f64> => "speedLerp",
        speed_nlerp: Option<f64> => "speedNlerp",
        speed_slerp: Option<f64> => "speedSlerp",
    }
}

impl SlerpScene {
    fn set_orientation(&mut self, which: Which, given: [f64; 4]) -> MathResult<()> {
        let [x, y, z, angle] = given;
        for v in given {
            finite(
                match which {
                    Which::Start => "the start",
                    Which::End => "the end",
                },
                v,
            )?;
        }
        match which {
            Which::Start => self.set_start(DVec3::new(x, y, z), angle),
            Which::End => self.set_end(DVec3::new(x, y, z), angle),
        }
    }
}

impl crate::scenes::Scene for SlerpScene {
    type State = SlerpState;
    type Patch = SlerpPatch;
    type Readouts = SlerpReadouts;

    fn state(&self) -> SlerpState {
        SlerpState {
            start: self.start_given,
            end: self.end_given,
            t: self.t,
            shortest: self.path != Path::Longest,
            follow: self.follow.name().to_string(),
            traced: TRACED_NAMES[self.traced].to_string(),
            drag: DRAG_NAMES[self.drag as usize].to_string(),
            camera: self.camera.orbit_angles(),
            play: self.play,
        }
    }

    fn set_state(&mut self, p: SlerpPatch) -> Vec<crate::record::Refusal> {
        use crate::scenes::{choice_index, Refusals};
        let mut r = Refusals::default();
        if let Some(v) = p.start {
            r.check("start", self.set_orientation(Which::Start, v));
        }
        if let Some(v) = p.end {
            r.check("end", self.set_orientation(Which::End, v));
        }
        if let Some(t) = p.t {
            r.check("t", self.set_t(t));
        }
        if let Some(shortest) = p.shortest {
            self.set_shortest(shortest);
        }
        if let Some(name) = p.follow {
            match Method::parse(&name) {
                Some(m) => self.set_follow(m),
                None => r.say(
                    "follow",
                    "the method must be one of lerp, nlerp, slerp, slerp-power",
                ),
            }
        }
        if let Some(name) = p.traced {
            match choice_index("the traced axis", &TRACED_NAMES, &name) {
                Ok(i) => self.traced = i,
                Err(e) => r.say("traced", e),
            }
        }
        if let Some(name) = p.drag {
            match choice_index("the drag mode", &DRAG_NAMES, &name) {
                Ok(i) => self.drag = [Drag::Orbit, Drag::Start, Drag::End][i],
                Err(e) => r.say("drag", e),
            }
        }
        if let Some([yaw, pitch]) = p.camera {
            r.check("camera", self.camera.set_orbit(yaw, pitch));
        }
        if let Some(play) = p.play {
            self.play = play;
        }
        r.into_vec()
    }

    fn readouts(&self) -> SlerpReadouts {
        let t = self.t;
        let q = |m: Method| components(self.at(m, t).unwrap_or(IDENTITY));
        let (w0, w1) = self.weights(t);
        SlerpReadouts {
            t,
            q0: components(self.q0()),
            q1: components(self.q1()),
            dot: self.dot(),
            flipped: self.flipped(),
            omega: self.omega(),
            weights: [w0, w1],
            lerp: q(Method::Lerp),
            nlerp: q(Method::Nlerp),
            slerp: q(Method::Slerp),
            slerp_power: q(Method::SlerpPower),
            lerp_norm: self.lerp_norm(t).unwrap_or(f64::NAN),
            slerp_difference: self.slerp_difference(t).unwrap_or(f64::NAN),
            speed_lerp: self.angular_speed(Method::Lerp, t),
            speed_nlerp: self.angular_speed(Method::Nlerp, t),
            speed_slerp: self.angular_speed(Method::Slerp, t),
        }
    }

    fn advance(&mut self, dt: f64) -> MathResult<()> {
        SlerpScene::advance(self, dt)
    }

    fn frame(&self, view: &crate::picture::Viewport) -> MathResult<Vec<Drawn>> {
        Ok(SlerpScene::frame(
            self,
            view.width,
            view.height,
            view.emphasis,
        ))
    }

    fn layers(
        &self,
        view: &Viewport,
        kept: &dyn Fn(usize, LayerKey) -> bool,
    ) -> MathResult<Vec<Layer>> {
        Ok(SlerpScene::layers(self, view, kept))
    }

    fn camera_mut(&mut self) -> Option<&mut Camera> {
        Some(&mut self.camera)
    }

    fn set_degrees(&mut self, degrees: bool) {
        self.degrees = degrees;
    }
}

/// A stretch of a curve on the unit sphere that stays on one side of the silhouette.
struct Run {
    front: bool,
    farthest: f64,
    points: Vec<[f64; 2]>,
}

/// Cuts the curve through `points` (on the unit sphere; `None` breaks it) into runs on the
/// half facing the camera and on the back half, projected to the screen. A segment's side is its
/// midpoint's: in view coordinates a point of the unit sphere faces the camera at distance `d`
/// when its z exceeds `1/d`.
fn surface_runs(points: &[Option<DVec3>], camera: &Camera, width: f64, height: f64) -> Vec<Run> {
    let limit = 1.0 / camera.distance;
    let mut runs: Vec<Run> = Vec::new();
    let mut open = false;
    for pair in points.windows(2) {
        let (Some(a), Some(b)) = (pair[0], pair[1]) else {
            open = false;
            continue;
        };
        let front = camera.to_view(0.5 * (a + b)).z > limit;
        let (pa, pb) = (
            camera.project(a, width, height),
            camera.project(b, width, height),
        );
        match runs.last_mut() {
            Some(run) if open && run.front == front => {
                run.points.push([pb.x, pb.y]);
                run.farthest = run.farthest.max(pb.depth);
            }
            _ => runs.push(Run {
                front,
                farthest: pa.depth.max(pb.depth),
                points: vec![[pa.x, pa.y], [pb.x, pb.y]],
            }),
        }
        open = true;
    }
    runs
}

/// The height of the sphere's part of a `height` tall viewport (the plot fills the rest); the
/// sphere is projected as on a `width` x `sphere_height(height)` viewport.
pub fn sphere_height(height: f64) -> f64 {
    (height * 0.64).round()
}

/// A unit vector to the right on screen, in world coordinates (to offset labels).
fn camera_side(camera: &Camera) -> DVec3 {
    rotate_vector(conjugate(camera.view()), DVec3::X).unwrap_or(DVec3::X)
}

/// The mark of `method` at `at`: a square (lerp), a triangle (nlerp), a dot (slerp) or a ring
/// (slerp in the power form), so the shape tells them apart as well as the colour.
fn mark(method: Method, at: [f64; 2], depth: f64, scale: f64) -> Drawn {
    let [x, y] = at;
    let color = method.color();
    let (shape, paint) = match method {
        Method::Lerp => {
            let h = 4.5 * scale;
            (
                Shape::Polygon {
                    points: vec![
                        [x - h, y - h],
                        [x + h, y - h],
                        [x + h, y + h],
                        [x - h, y + h],
                    ],
                },
                Paint::fill(color, 0.35).with_stroke(color, 1.0, 1.5),
            )
        }
        Method::Nlerp => {
            let h = 5.0 * scale;
            (
                Shape::Polygon {
                    points: vec![
                        [x, y - 1.15 * h],
                        [x + h, y + 0.75 * h],
                        [x - h, y + 0.75 * h],
                    ],
                },
                Paint::fill(color, 0.35).with_stroke(color, 1.0, 1.5),
            )
        }
        Method::Slerp => (
            Shape::Circle {
                center: at,
                radius: 3.2 * scale,
            },
            Paint::fill(color, 1.0).with_stroke(BACKGROUND, 1.0, 1.0),
        ),
        Method::SlerpPower => (
            Shape::Circle {
                center: at,
                radius: 6.5 * scale,
            },
            Paint::stroke(color, 1.2),
        ),
    };
    Drawn {
        depth,
        shape,
        paint,
    }
}
