//! The gimbal-lock scene (`gimbal`): three nested rings driven by Euler angles, the lock at a middle angle of
//! +-90 degrees (Tait-Bryan orders) where the first and third rings turn about the same axis, the
//! same orientation as a quaternion, and Euler-angle interpolation beside slerp.
//!
//! The rings follow the order. For the intrinsic order `"ABC"` with angles `(a, b, c)` the
//! orientation is `q = q_A(a) q_B(b) q_C(c)`: the outer ring turns by `a` about the fixed world
//! axis A, the middle ring by `b` about B carried by the outer ring, the inner ring by `c` about C
//! carried by both, and the object sits in the inner ring. The extrinsic order `"ABCEx"` is the
//! intrinsic `"CBA"` with the angles reversed, `q = q_C(c) q_B(b) q_A(a)`: its outer ring turns by
//! `c`, its inner ring by `a`. Each ring is drawn in the plane perpendicular to the axis it turns
//! about, in that axis's colour, so at the lock the outer and inner rings become coplanar.
//!
//! Angles in radians; the state keeps them as given (a link's `7.5` stays `7.5`) and the rings
//! use them wrapped into (-pi, pi] ([`wrap_angle`]); right-handed, y up; column vectors;
//! components (w, x, y, z). Pure math: no web types, tested natively and in the browser.

use std::f64::consts::{PI, TAU};

use glam::{DQuat, DVec3};

use crate::error::{finite, MathError, MathResult};
use crate::euler::{from_euler, to_euler, EulerAngles, EulerOrder, GIMBAL_LOCK_TOLERANCE};
use crate::interpolation::{slerp, Path};
use crate::picture::{flatten, Align, Drawn, Layer, LayerKey, Paint, Rgb, Shape, BACKGROUND};
use crate::quaternion::{components, conjugate, hamilton_product, rotate_vector};
use crate::rotation::{elementary, rotation_axis, to_axis_angle};
use crate::scene::{
    check_viewport, lighten, shaded, Camera, BACK_FACE_ALPHA, FRONT_FACE_ALPHA,
    ROTATION_AXIS_COLOR, X_COLOR, Y_COLOR, Z_COLOR,
};

/// Radii of the outer, middle and inner ring, in world units.
pub const RING_RADII: [f64; 3] = [1.9, 1.6, 1.3];
/// How far from the lock still counts as "near" it: 5 degrees, in radians.
pub const NEAR_LOCK: f64 = 5.0 * PI / 180.0;
/// Interpolation speed while playing, in units of t per second (a sweep takes 4 s).
pub const PLAY_SPEED: f64 = 0.25;
/// The default size of a "turn by a quaternion": 10 degrees, in radians.
pub const QUATERNION_TURN: f64 = 10.0 * PI / 180.0;

/// Half the side of the object (a cube) in the inner ring.
const CUBE_HALF: f64 = 0.45;
/// The length of the cube's body axes drawn from its centre.
const BODY_AXIS: f64 = 0.85;
/// Half the length of the stand the outer ring turns on.
const STAND: f64 = 2.3;
/// The radius at which the tip of a body axis is traced for the interpolation (outside the
/// outer ring, so the two paths stand clear of the rings).
const TRACE_RADIUS: f64 = 2.15;
/// Pieces per ring; each sorts on its own, so rings pass in front of and behind each other.
const RING_SEGMENTS: usize = 60;
/// Samples of each interpolation path.
const PATH_SAMPLES: usize = 48;
/// The depth step of the rings' shading and of the runs rings and lines are drawn in, world
/// units along the view: consecutive pieces of one ring or line whose depths (the distance from
/// the camera's plane, [`crate::scene::Projected::depth`]) fall in the same step are one stroke,
/// sorted at their mean depth, and a ring's pieces in one step have one shade (steps of 4 to 6 %
/// of the ring's colour, outer to inner). Where two rings cross on screen their depths differ by
/// about the difference of their radii (0.3) or more, so the nearer piece lies in a nearer step
/// and is drawn over the farther one (a test checks this at some 800 crossings of random poses).
const DEPTH_STEP: f64 = 0.3;
/// Widths of a ring's band, its highlight and its glow at the lock, CSS pixels.
const BAND_WIDTH: f64 = 7.0;
const HIGHLIGHT_WIDTH: f64 = 2.0;
const GLOW_WIDTH: f64 = 14.0;

/// The colour of the Euler-angle interpolation (orange).
pub const EULER_COLOR: Rgb = [255, 150, 60];
/// The colour of slerp (cyan).
pub const SLERP_COLOR: Rgb = [90, 215, 250];

/// The colour of the coordinate axis `axis` (0 = x red, 1 = y green, 2 = z blue).
pub fn axis_color(axis: usize) -> Rgb {
    [X_COLOR, Y_COLOR, Z_COLOR][axis.min(2)]
}

const AXIS_NAMES: [&str; 3] = ["X", "Y", "Z"];
const ANGLE_NAMES: [&str; 3] = ["a", "b", "c"];
const RING_NAMES: [&str; 3] = ["outer", "middle", "inner"];

fn unit(axis: usize) -> DVec3 {
    [DVec3::X, DVec3::Y, DVec3::Z][axis.min(2)]
}

/// `angle` in (-pi, pi], in radians: an angle already in that range comes back bit for bit
/// (so a typed or linked angle such as -0.7 is not moved by an ulp); others are wrapped by
/// whole turns. Example: `wrap_angle(4.0)` is `4.0 - 2 pi`.
pub fn wrap_angle(angle: f64) -> f64 {
    if angle > -PI && angle <= PI {
        return angle;
    }
    let r = angle.rem_euclid(TAU);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// How close a pose is to gimbal lock.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lock {
    /// The three rings turn about three independent axes.
    Free,
    /// Within [`NEAR_LOCK`] of the lock: the first and third axes are almost parallel.
    Near,
    /// At the lock (within the core's [`GIMBAL_LOCK_TOLERANCE`]): one degree of freedom is lost.
    Locked,
}

/// The three rings of a pose, outer to inner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rings {
    /// The coordinate axis each ring turns about in its own frame (0 = x, 1 = y, 2 = z).
    pub axes: [usize; 3],
    /// Which Euler angle (0 = a, 1 = b, 2 = c) drives each ring.
    pub angle_of: [usize; 3],
    /// The orientation of each ring: `F_0 = q_A`, `F_1 = F_0 q_B`, `F_2 = F_1 q_C = q`.
    pub frames: [DQuat; 3],
    /// The world axis each ring turns about now: `A`, `F_0 B`, `F_1 C`.
    pub world_axes: [DVec3; 3],
    /// A unit direction in each ring's plane that turns with the ring: where the next ring's
    /// axle is fixed to it (and, for the inner ring, where the object is held).
    pub references: [DVec3; 3],
}

impl Rings {
    /// The rings of `order` at the angles `(a, b, c)` (radians).
    pub fn new(order: EulerOrder, angles: [f64; 3]) -> Rings {
        let [i, j, k] = order.axes;
        let (axes, angle_of) = if order.extrinsic {
            ([k, j, i], [2, 1, 0])
        } else {
            ([i, j, k], [0, 1, 2])
        };
        let turn = |n: usize| elementary(axes[n], angles[angle_of[n]]);
        let f0 = turn(0);
        let f1 = hamilton_product(f0, turn(1));
        let f2 = hamilton_product(f1, turn(2));
        let frames = [f0, f1, f2];
        let rotate = |q: DQuat, v: DVec3| rotate_vector(q, v).unwrap_or(v);
        let world_axes = [
            unit(axes[0]),
            rotate(f0, unit(axes[1])),
            rotate(f1, unit(axes[2])),
        ];
        // The inner ring holds the object along a body axis other than its own.
        let holder = if axes[0] != axes[2] { axes[0] } else { axes[1] };
        let references = [world_axes[1], world_axes[2], rotate(f2, unit(holder))];
        Rings {
            axes,
            angle_of,
            frames,
            world_axes,
            references,
        }
    }
}

/// What the last "turn by a quaternion" did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuaternionTurn {
    /// The world axis turned about (unit).
    pub axis: DVec3,
    /// The angle turned, radians.
    pub angle: f64,
    /// How much each Euler angle had to change to follow, radians in (-pi, pi].
    pub jumps: [f64; 3],
}

/// The gimbal-lock scene: an Euler order, the pose's three angles, an interpolation from a start
/// to an end triple, and the camera. The triples are kept as given; the rings use them wrapped.
#[derive(Debug, Clone, PartialEq)]
pub struct GimbalScene {
    order: EulerOrder,
    /// The pose as given (used when not interpolating), radians, any finite values.
    angles: [f64; 3],
    /// The interpolation's start and end as given, radians.
    start: [f64; 3],
    end: [f64; 3],
    t: f64,
    interpolating: bool,
    playing: bool,
    direction: f64,
    last_turn: Option<QuaternionTurn>,
    camera: Camera,
}

fn degrees(values: [f64; 3]) -> [f64; 3] {
    values.map(|v| v * PI / 180.0)
}

/// The default pose, degrees (a general orientation with all three rings apart).
pub const DEFAULT_POSE_DEGREES: [f64; 3] = [30.0, 25.0, 15.0];
/// The default interpolation start, degrees, for the order YXZ: close to the lock (pitch 80),
/// where `(a, b, c)` and `(a + 180, b, c - 180)` are only 20 degrees apart as orientations
/// (`2 (90 - b)`), yet lerping the angles swings the outer and inner rings by 180 degrees each
/// and the cube through a whole extra turn, while slerp takes the short 20 degrees.
pub const NEAR_LOCK_START_DEGREES: [f64; 3] = [-90.0, 80.0, 90.0];
/// See [`NEAR_LOCK_START_DEGREES`].
pub const NEAR_LOCK_END_DEGREES: [f64; 3] = [90.0, 80.0, -90.0];

/// The camera of this scene: a little farther out than the cube scene's, so the rings fit.
pub fn default_camera() -> Camera {
    Camera {
        distance: 6.6,
        ..Camera::default()
    }
}

impl Default for GimbalScene {
    /// Order YXZ, the pose (30, 25, 15) degrees, the interpolation from (-90, 80, 90) to
    /// (90, 80, -90) degrees at t = 0, not shown on the rings, not playing.
    fn default() -> GimbalScene {
        GimbalScene {
            // Yaw about y, pitch about x, roll about z: the usual order of a y-up game engine.
            order: EulerOrder {
                axes: [1, 0, 2],
                extrinsic: false,
            },
            angles: degrees(DEFAULT_POSE_DEGREES),
            start: degrees(NEAR_LOCK_START_DEGREES),
            end: degrees(NEAR_LOCK_END_DEGREES),
            t: 0.0,
            interpolating: false,
            playing: false,
            direction: 1.0,
            last_turn: None,
            camera: default_camera(),
        }
    }
}

fn finite_angles(what: &str, angles: [f64; 3]) -> MathResult<[f64; 3]> {
    for (name, value) in ANGLE_NAMES.iter().zip(angles) {
        finite(&format!("{what} angle {name}"), value)?;
    }
    Ok(angles)
}

impl GimbalScene {
    /// The Euler order.
    pub fn order(&self) -> EulerOrder {
        self.order
    }

    /// Changes the Euler order and keeps the orientation: the pose, the start and the end are
    /// re-expressed in the new order by [`to_euler`] (so the object stays put and the rings
    /// rearrange). Errors: an unknown name gives [`MathError::UnknownEulerOrder`]; the old order
    /// stays.
    /// The same order again changes nothing (the angles stay as given).
    pub fn set_order(&mut self, name: &str) -> MathResult<()> {
        let order = EulerOrder::parse(name)?;
        if order == self.order {
            return Ok(());
        }
        let convert = |angles: [f64; 3]| -> MathResult<[f64; 3]> {
            let q = from_euler(self.order, angles[0], angles[1], angles[2])?;
            Ok(to_euler(q, order)?.angles.map(wrap_angle))
        };
        let (angles, start, end) = (
            convert(self.angles)?,
            convert(self.start)?,
            convert(self.end)?,
        );
        self.order = order;
        self.angles = angles;
        self.start = start;
        self.end = end;
        self.last_turn = None;
        Ok(())
    }

    /// The pose's Euler angles `[a, b, c]` the rings show, radians in (-pi, pi], in the order's
    /// sequence: the given pose wrapped, or while interpolating `start + t (end - start)`.
    pub fn angles(&self) -> [f64; 3] {
        if self.interpolating {
            self.euler_at(self.t)
        } else {
            self.angles.map(wrap_angle)
        }
    }

    /// The pose as given (any finite radians), the one shown when not interpolating.
    pub fn angles_given(&self) -> [f64; 3] {
        self.angles
    }

    /// Sets the pose (radians as given; the rings use them wrapped into (-pi, pi]) and leaves
    /// the interpolation.
    /// Errors: a non-finite angle gives [`MathError::NotFinite`]; the old pose stays.
    pub fn set_angles(&mut self, angles: [f64; 3]) -> MathResult<()> {
        self.angles = finite_angles("the Euler", angles)?;
        self.interpolating = false;
        self.playing = false;
        self.last_turn = None;
        Ok(())
    }

    /// The orientation of the pose, `from_euler(order, a, b, c)`, a unit quaternion.
    pub fn orientation(&self) -> DQuat {
        let [a, b, c] = self.angles();
        from_euler(self.order, a, b, c).unwrap_or(DQuat::IDENTITY)
    }

    /// The rings of the pose.
    pub fn rings(&self) -> Rings {
        Rings::new(self.order, self.angles())
    }

    /// `to_euler(q, order)` of the pose's quaternion: the angles read back (equal to the pose's
    /// away from the lock; at the lock the core puts the whole turn in one angle).
    pub fn angles_back(&self) -> MathResult<EulerAngles> {
        to_euler(self.orientation(), self.order)
    }

    /// The angle between the pose and the lock, radians in [0, pi/2]: for Tait-Bryan orders how
    /// far the middle angle is from +-pi/2 (`asin |cos b|`), for proper Euler orders from 0 or pi
    /// (`asin |sin b|`).
    pub fn lock_distance(&self) -> f64 {
        self.lock_closeness().clamp(0.0, 1.0).asin()
    }

    fn lock_closeness(&self) -> f64 {
        self.lock_test().abs()
    }

    /// The number the lock test looks at: `cos b` for Tait-Bryan orders (0 at the lock,
    /// b = +-pi/2), `sin b` for proper Euler orders (0 at b = 0 or pi).
    pub fn lock_test(&self) -> f64 {
        let b = self.angles()[1];
        if self.order.is_proper() {
            b.sin()
        } else {
            b.cos()
        }
    }

    /// Whether the pose is free, near the lock or locked. Locked means `|cos b|` (Tait-Bryan) or
    /// `|sin b|` (proper) is below the core's [`GIMBAL_LOCK_TOLERANCE`], the same test as
    /// [`to_euler`]'s `gimbal_lock` flag; near means within [`NEAR_LOCK`].
    pub fn lock(&self) -> Lock {
        if self.lock_closeness() < GIMBAL_LOCK_TOLERANCE {
            Lock::Locked
        } else if self.lock_distance() < NEAR_LOCK {
            Lock::Near
        } else {
            Lock::Free
        }
    }

    /// The world axis each angle's slider turns the object about, in the order `[a, b, c]`:
    /// changing that angle alone turns the object about this axis. At the lock the axes of `a`
    /// and `c` are parallel (equal up to sign).
    pub fn slider_axes(&self) -> [DVec3; 3] {
        let rings = self.rings();
        let mut axes = [DVec3::ZERO; 3];
        for (ring, angle) in rings.angle_of.iter().enumerate() {
            axes[*angle] = rings.world_axes[ring];
        }
        axes
    }

    /// The world axis the gimbal turns about worst: perpendicular to the outer and middle ring
    /// axes, `n = A x (F_0 B)` (unit, as the two are perpendicular). At the lock no change of
    /// the three angles turns the object about `n`.
    pub fn lost_axis(&self) -> DVec3 {
        let w = self.rings().world_axes;
        w[0].cross(w[1]).normalize_or(DVec3::Z)
    }

    /// Turns the object by `angle` radians about the world axis [`GimbalScene::lost_axis`] with a
    /// quaternion, `q' = rotation_axis(n, angle) q`, then reads the angles back with
    /// [`to_euler`] so the rings follow. Returns how much each angle had to jump: near the lock a
    /// small turn of the quaternion makes the outer and inner rings swing far.
    /// Errors: a non-finite angle gives [`MathError::NotFinite`]; the pose stays.
    pub fn turn_by_quaternion(&mut self, angle: f64) -> MathResult<QuaternionTurn> {
        let axis = self.lost_axis();
        let r = rotation_axis(axis, finite("the quaternion turn angle", angle)?)?;
        let q = hamilton_product(r, self.orientation());
        let after = to_euler(q, self.order)?.angles.map(wrap_angle);
        let before = self.angles();
        let mut jumps = [0.0; 3];
        for (n, jump) in jumps.iter_mut().enumerate() {
            *jump = wrap_angle(after[n] - before[n]);
        }
        self.angles = after;
        self.interpolating = false;
        self.playing = false;
        let turn = QuaternionTurn { axis, angle, jumps };
        self.last_turn = Some(turn);
        Ok(turn)
    }

    /// The last quaternion turn, if the pose has not been set since.
    pub fn last_turn(&self) -> Option<QuaternionTurn> {
        self.last_turn
    }

    /// Sets the pose to the rotation by `angle` radians about `axis` (normalized), expressed in
    /// the order's Euler angles by [`to_euler`]. Errors: the zero axis gives
    /// [`MathError::ZeroAxis`], non-finite input [`MathError::NotFinite`]; the pose stays.
    pub fn set_axis_angle(&mut self, axis: DVec3, angle: f64) -> MathResult<()> {
        let q = rotation_axis(axis, angle)?;
        let angles = to_euler(q, self.order)?.angles;
        self.set_angles(angles)
    }

    /// The interpolation's start triple, radians wrapped into (-pi, pi].
    pub fn start(&self) -> [f64; 3] {
        self.start.map(wrap_angle)
    }

    /// The interpolation's end triple, radians wrapped into (-pi, pi].
    pub fn end(&self) -> [f64; 3] {
        self.end.map(wrap_angle)
    }

    /// Sets the start triple (radians as given; used wrapped). Errors: non-finite gives
    /// [`MathError::NotFinite`]; the old start stays.
    pub fn set_start(&mut self, angles: [f64; 3]) -> MathResult<()> {
        self.start = finite_angles("the start", angles)?;
        Ok(())
    }

    /// Sets the end triple (radians as given; used wrapped). Errors as
    /// [`GimbalScene::set_start`].
    pub fn set_end(&mut self, angles: [f64; 3]) -> MathResult<()> {
        self.end = finite_angles("the end", angles)?;
        Ok(())
    }

    /// The interpolation parameter t in [0, 1].
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Whether the pose is the Euler-angle interpolation at t (set by [`GimbalScene::set_t`]).
    pub fn interpolating(&self) -> bool {
        self.interpolating
    }

    /// Sets t (clamped to [0, 1]) and puts the gimbal at the Euler-angle interpolation
    /// `start + t (end - start)`. Errors: a non-finite t gives [`MathError::NotFinite`].
    pub fn set_t(&mut self, t: f64) -> MathResult<()> {
        self.t = finite("t", t)?.clamp(0.0, 1.0);
        self.interpolating = true;
        self.last_turn = None;
        Ok(())
    }

    /// Euler-angle interpolation: each angle lerped, `start + t (end - start)` (radians).
    pub fn euler_at(&self, t: f64) -> [f64; 3] {
        let (start, end) = (self.start(), self.end());
        let mut out = [0.0; 3];
        for (n, v) in out.iter_mut().enumerate() {
            *v = start[n] + t * (end[n] - start[n]);
        }
        out
    }

    /// The orientation of the Euler-angle interpolation at t.
    pub fn euler_orientation_at(&self, t: f64) -> MathResult<DQuat> {
        let [a, b, c] = self.euler_at(t);
        from_euler(self.order, a, b, c)
    }

    /// Slerp between the start and end orientations (the short way), at t.
    pub fn slerp_at(&self, t: f64) -> MathResult<DQuat> {
        let [a0, b0, c0] = self.start();
        let [a1, b1, c1] = self.end();
        slerp(
            from_euler(self.order, a0, b0, c0)?,
            from_euler(self.order, a1, b1, c1)?,
            t,
            Path::Shortest,
        )
    }

    /// The rotation angle between the Euler-interpolated and the slerped orientation at t,
    /// radians in [0, pi]: how far Euler interpolation strays from slerp's path.
    pub fn interpolation_gap(&self, t: f64) -> MathResult<f64> {
        let qe = self.euler_orientation_at(t)?;
        let qs = self.slerp_at(t)?;
        Ok(to_axis_angle(hamilton_product(conjugate(qe), qs))?.1)
    }

    /// Starts or stops playing the interpolation (playing also shows it).
    pub fn set_playing(&mut self, playing: bool) {
        self.playing = playing;
        if playing {
            self.interpolating = true;
        }
    }

    /// Whether the interpolation is playing.
    pub fn playing(&self) -> bool {
        self.playing
    }

    /// Advances the interpolation by `dt` seconds while playing, going back and forth between
    /// t = 0 and t = 1 at [`PLAY_SPEED`]. Errors: a non-finite dt gives [`MathError::NotFinite`].
    pub fn advance(&mut self, dt: f64) -> MathResult<()> {
        finite("the time step", dt)?;
        if !self.playing {
            return Ok(());
        }
        let mut t = self.t + self.direction * PLAY_SPEED * dt.clamp(0.0, 1.0);
        if t > 1.0 {
            t = 2.0 - t;
            self.direction = -1.0;
        } else if t < 0.0 {
            t = -t;
            self.direction = 1.0;
        }
        self.t = t.clamp(0.0, 1.0);
        Ok(())
    }

    /// The body axis (0 = x, 1 = y, 2 = z) whose tip the interpolation paths trace: the one whose
    /// Euler and slerp paths are farthest apart, so the difference shows.
    pub fn traced_axis(&self) -> MathResult<usize> {
        let mut best = (0, -1.0);
        for axis in 0..3 {
            let mut apart: f64 = 0.0;
            for s in 0..=8 {
                let t = s as f64 / 8.0;
                let e = rotate_vector(self.euler_orientation_at(t)?, unit(axis))?;
                let q = rotate_vector(self.slerp_at(t)?, unit(axis))?;
                apart = apart.max((e - q).length());
            }
            if apart > best.1 + 1e-9 {
                best = (axis, apart);
            }
        }
        Ok(best.0)
    }

    /// Puts everything back as it started (order YXZ, the default pose, camera, interpolation).
    pub fn reset(&mut self) {
        *self = GimbalScene::default();
    }

    /// The shapes of one frame on a `width` x `height` viewport (CSS pixels), in drawing order
    /// (the layers of [`GimbalScene::layers`] one after the other, each sorted far to near): the
    /// stand, the three rings with their axles, the cube with its body axes, the lost axis near
    /// the lock, the interpolation paths while interpolating, and a legend. `emphasis` is the
    /// renderer's text scale (1 normally, larger in a lecture hall); the legend's lines are
    /// spaced by it so they never overlap.
    /// Errors: a viewport or emphasis that is not positive gives [`MathError::NotPositive`].
    pub fn frame(&self, width: f64, height: f64, emphasis: f64) -> MathResult<Vec<Drawn>> {
        Ok(flatten(
            self.layers(width, height, emphasis, &|_, _| false)?,
        ))
    }

    /// The key of what the still layers are drawn from: the order, the interpolation's start
    /// and end, and the camera (the renderer adds the viewport).
    pub fn still_key(&self) -> LayerKey {
        let c = self.camera;
        let [i, j, k] = self.order.axes.map(|a| a as f64);
        LayerKey::default()
            .with_all(&[i, j, k, f64::from(u8::from(self.order.extrinsic))])
            .with_all(&self.start())
            .with_all(&self.end())
            .with_all(&[c.yaw, c.pitch, c.distance, c.fov])
    }

    /// The picture as layers. While interpolating, the paths and the legends do not move: the
    /// paths' runs on the far side of their sphere (with the labels there) are a kept layer
    /// under everything, their runs on the near side with the legends a kept layer over
    /// everything, and the tip marks on the near side and the lock banner a live layer on top;
    /// the rest is the live layer between, sorted far to near. Otherwise all is one live layer.
    /// `kept(index, key)`: whether the renderer still has layer `index` drawn with `key` (then
    /// its shapes are left out). Errors as [`GimbalScene::frame`].
    pub fn layers(
        &self,
        width: f64,
        height: f64,
        emphasis: f64,
        kept: &dyn Fn(usize, LayerKey) -> bool,
    ) -> MathResult<Vec<Layer>> {
        let drawn = self.picture(width, height, emphasis)?;
        if !self.interpolating {
            return Ok(vec![Layer::live(
                drawn.into_iter().map(|(d, _)| d).collect(),
            )]);
        }
        let mut parts: [Vec<Drawn>; 4] = Default::default();
        for (d, part) in drawn {
            parts[part as usize].push(d);
        }
        let key = self.still_key();
        let [behind, moving, over, top] = parts;
        let keep = |index: usize, drawn: Vec<Drawn>| {
            Layer::kept(key, if kept(index, key) { Vec::new() } else { drawn })
        };
        Ok(vec![
            keep(Part::Behind as usize, behind),
            Layer::live(moving),
            keep(Part::Over as usize, over),
            Layer::live(top),
        ])
    }

    /// Every shape of the frame with the layer it belongs to, sorted far to near.
    fn picture(&self, width: f64, height: f64, emphasis: f64) -> MathResult<Vec<(Drawn, Part)>> {
        check_viewport(width, height, 1.0)?;
        if finite("the emphasis", emphasis)? <= 0.0 {
            return Err(MathError::NotPositive {
                what: "the emphasis".to_string(),
            });
        }
        let line = 19.0 * emphasis;
        let rings = self.rings();
        let mut pen = Pen {
            camera: self.camera,
            width,
            height,
            emphasis,
            cube: rings.frames[2],
            drawn: Vec::with_capacity(400),
            part: Part::Moving,
        };
        let lock = self.lock();
        let colors = rings.axes.map(axis_color);
        let letters = rings.angle_of.map(|n| ANGLE_NAMES[n]);

        // The stand, fixed in the world: the outer ring turns on it.
        let stand = rings.world_axes[0] * STAND;
        let style = Stroke::solid(shaded(colors[0], 0.8), 3.0, 1e-3);
        pen.line(-stand, stand, style, 20, true);
        // Each ring's axle is a diameter of the ring outside it, fixed to that ring.
        for n in 1..3 {
            let half = rings.world_axes[n] * RING_RADII[n - 1];
            pen.line(-half, half, Stroke::solid(colors[n], 3.0, 1e-3), 16, true);
        }
        // The inner ring holds the cube by two spokes along a body axis, from the cube's faces
        // (on the axis's positive side from where the cube's own axis ends, which it would
        // otherwise hide).
        let holder = rings.references[2];
        for side in [-1.0, 1.0] {
            let start = if side > 0.0 { BODY_AXIS } else { CUBE_HALF };
            let from = holder * (side * start);
            let to = holder * (side * RING_RADII[2]);
            let style = Stroke::solid(lighten(colors[2], 0.25), 2.5, 1e-3);
            pen.line(from, to, style, 6, false);
        }

        for n in 0..3 {
            let glow = lock == Lock::Locked && n != 1;
            let sorted_at = pen.ring(
                rings.world_axes[n],
                rings.references[n],
                RING_RADII[n],
                colors[n],
                glow,
            );
            // Beads where the next axle (or the cube's spokes) is fixed to the ring, at the start
            // of piece 0 and of the piece halfway round, over the ring's runs on either side.
            let half = RING_SEGMENTS / 2;
            for (side, pieces) in [(1.0, [RING_SEGMENTS - 1, 0]), (-1.0, [half - 1, half])] {
                let p = pen.project(rings.references[n] * (side * RING_RADII[n]));
                let under = sorted_at[pieces[0]].min(sorted_at[pieces[1]]);
                pen.push(Drawn {
                    depth: p.depth.min(under) - 3e-3,
                    shape: Shape::Circle {
                        center: [p.x, p.y],
                        radius: 4.5,
                    },
                    paint: Paint::fill(lighten(colors[n], 0.5), 1.0)
                        .with_stroke(BACKGROUND, 0.9, 1.5),
                });
            }
            // The ring's angle letter, a little outside the ring, 45 degrees from its bead (the
            // middle of the piece an eighth of the way round), over that piece's run.
            let u = rings.references[n];
            let v = rings.world_axes[n].cross(u);
            let at = (u + v).normalize_or(u) * (RING_RADII[n] + 0.16);
            let p = pen.project(at);
            pen.text(
                p.depth.min(sorted_at[RING_SEGMENTS / 8]) - 5e-3,
                [p.x, p.y],
                letters[n],
                17.0,
                colors[n],
                Align::Center,
            );
        }

        let q = rings.frames[2];
        pen.cube(q);

        if lock != Lock::Free {
            let n = self.lost_axis() * (RING_RADII[0] + 0.2);
            let style = Stroke::dashed(ROTATION_AXIS_COLOR, 2.5, 2e-3);
            pen.line(-n, n, style, 18, true);
            let p = pen.project(n * 1.1);
            pen.text(
                p.depth - 5e-3,
                [p.x, p.y],
                "lost",
                15.0,
                ROTATION_AXIS_COLOR,
                Align::Center,
            );
        }

        if self.interpolating {
            self.interpolation_shapes(&mut pen, q, line)?;
        }

        // The legend, in front of everything: which ring turns by which angle about which axis.
        pen.part = Part::Over;
        for n in 0..3 {
            pen.text(
                -1e6,
                [12.0, 0.95 * line + line * n as f64],
                &format!(
                    "{} ring: {} about {}",
                    RING_NAMES[n], letters[n], AXIS_NAMES[rings.axes[n]]
                ),
                13.0,
                colors[n],
                Align::Left,
            );
        }
        let banner = match lock {
            Lock::Locked => Some(("GIMBAL LOCK", "turn about one axis")),
            Lock::Near => Some(("near gimbal lock", "turn about almost one axis")),
            Lock::Free => None,
        };
        pen.part = Part::Top;
        if let Some((title, rest)) = banner {
            let detail = format!("{} and {} {rest}", letters[0], letters[2]);
            for (n, (text, size)) in [(title, 16.0), (detail.as_str(), 13.0)]
                .into_iter()
                .enumerate()
            {
                pen.text(
                    -1e6,
                    [0.5 * width, height - 2.1 * line + line * n as f64],
                    text,
                    size,
                    ROTATION_AXIS_COLOR,
                    Align::Center,
                );
            }
        }

        let mut drawn = pen.drawn;
        drawn.sort_by(|a, b| b.0.depth.total_cmp(&a.0.depth));
        Ok(drawn)
    }

    fn interpolation_shapes(&self, pen: &mut Pen, q: DQuat, line: f64) -> MathResult<()> {
        let axis = self.traced_axis()?;
        let tip = unit(axis) * TRACE_RADIUS;
        let mut euler = Vec::with_capacity(PATH_SAMPLES + 1);
        let mut slerped = Vec::with_capacity(PATH_SAMPLES + 1);
        for s in 0..=PATH_SAMPLES {
            let t = s as f64 / PATH_SAMPLES as f64;
            euler.push(rotate_vector(self.euler_orientation_at(t)?, tip)?);
            slerped.push(rotate_vector(self.slerp_at(t)?, tip)?);
        }
        pen.trace(&euler, Stroke::solid(EULER_COLOR, 2.5, 1e-3));
        pen.trace(&slerped, Stroke::dashed(SLERP_COLOR, 2.5, 1e-3));
        // The ends' labels, still too, over the paths on their side of the sphere.
        for (p, text) in [(euler[0], "t=0"), (euler[PATH_SAMPLES], "t=1")] {
            let s = pen.project(p * 1.09);
            let part = if pen.seen(p) {
                Part::Over
            } else {
                Part::Behind
            };
            pen.in_part(part, |pen| {
                pen.text(-1e5, [s.x, s.y], text, 13.0, EULER_COLOR, Align::Center)
            });
        }
        // The slerped object: a dashed wire cube and its traced tip.
        let qs = self.slerp_at(self.t)?;
        pen.wire_cube(qs, SLERP_COLOR);
        let slerp_tip = rotate_vector(qs, tip)?;
        pen.line(
            DVec3::ZERO,
            slerp_tip,
            Stroke::dashed(SLERP_COLOR, 2.0, 1e-3),
            6,
            true,
        );
        let euler_tip = rotate_vector(q, tip)?;
        pen.line(
            DVec3::ZERO,
            euler_tip,
            Stroke::solid(EULER_COLOR, 2.0, 1e-3),
            6,
            true,
        );
        // The tips' marks: on the near side of the paths' sphere over everything (the paths
        // too), on the far side sorted with the rest.
        for (p, color) in [(euler_tip, EULER_COLOR), (slerp_tip, SLERP_COLOR)] {
            let s = pen.project(p);
            let part = if pen.seen(p) { Part::Top } else { Part::Moving };
            pen.in_part(part, |pen| {
                pen.push(Drawn {
                    depth: s.depth - 4e-3,
                    shape: Shape::Circle {
                        center: [s.x, s.y],
                        radius: 5.0,
                    },
                    paint: Paint::fill(color, 1.0).with_stroke(BACKGROUND, 1.0, 1.5),
                })
            });
        }
        let right = pen.width - 12.0;
        let body = ["x", "y", "z"][axis];
        for (n, (text, color)) in [
            ("Euler angles lerped (solid)".to_string(), EULER_COLOR),
            ("slerp (dashed)".to_string(), SLERP_COLOR),
            (
                format!("paths of the body {body} axis tip"),
                [200, 206, 220],
            ),
        ]
        .into_iter()
        .enumerate()
        {
            pen.in_part(Part::Over, |pen| {
                pen.text(
                    -1e6,
                    [right, 0.95 * line + line * n as f64],
                    &text,
                    13.0,
                    color,
                    Align::Right,
                )
            });
        }
        Ok(())
    }
}

crate::record! {
    /// The gimbal-lock scene's state as given: the link's parameters (README, "Links").
    pub struct GimbalState, patch GimbalPatch {
        /// The Euler order, one of glam's 24 names (`YXZ`, `XYZEx`, ...). Changing it alone
        /// re-expresses the pose, start and end in the new order (the cube stays put).
        euler: String => "euler",
        /// The pose `[a, b, c]`, radians as given (the rings use them wrapped into (-pi, pi]);
        /// shown when not interpolating.
        angles: [f64; 3] => "angles",
        /// The interpolation's start and end triples, radians as given.
        start: [f64; 3] => "start",
        end: [f64; 3] => "end",
        /// The interpolation parameter, in [0, 1]. Setting it alone shows the interpolation.
        t: f64 => "t",
        /// Whether the rings show the Euler-angle interpolation at `t` (then the pose is
        /// `start + t (end - start)` and `angles` waits). Setting `angles` alone clears it.
        interpolate: bool => "interpolate",
        /// The camera's yaw and pitch, radians.
        camera: [f64; 2] => "camera",
        /// Whether the interpolation plays back and forth (playing alone also shows it).
        play: bool => "play",
    }
}

crate::record! {
    /// One ring of the gimbal, outer to inner.
    pub struct GimbalRing {
        /// `outer`, `middle` or `inner`.
        name: String => "name",
        /// The coordinate axis it turns about in its own frame: `X`, `Y` or `Z`.
        axis: String => "axis",
        /// The Euler angle that drives it: `a`, `b` or `c`.
        angle: String => "angle",
        /// That angle's value, radians in (-pi, pi].
        value: f64 => "value",
        /// Its factor of the product `q = q_1 q_2 q_3`: `(cos(theta/2), e sin(theta/2))` for the
        /// ring's coordinate axis `e`, `[w, x, y, z]`.
        factor: [f64; 4] => "factor",
    }
}

crate::record! {
    /// What the last turn by a quaternion did.
    pub struct GimbalTurn {
        /// The world axis turned about (unit, the lost axis).
        axis: [f64; 3] => "axis",
        /// The angle turned, radians.
        angle: f64 => "angle",
        /// How far each Euler angle `a`, `b`, `c` had to jump, radians in (-pi, pi].
        jumps: [f64; 3] => "jumps",
    }
}

crate::record! {
    /// Every number the gimbal-lock scene shows.
    pub struct GimbalReadouts {
        /// The pose the rings show, `[a, b, c]` radians in (-pi, pi].
        angles: [f64; 3] => "angles",
        /// `q = fromEuler(order, a, b, c)`, `[w, x, y, z]`.
        q: [f64; 4] => "q",
        /// `toEuler(q, order)` and its gimbal-lock flag (at the lock the core sets the angle
        /// applied first to 0).
        back: [f64; 3] => "back",
        back_locked: bool => "backLocked",
        /// `free`, `near` (within 5 degrees) or `locked` (the core's tolerance, 1e-7).
        lock: String => "lock",
        /// How far the pose is from the lock, radians in [0, pi/2].
        lock_distance: f64 => "lockDistance",
        /// The lock test's number: `cos b` (Tait-Bryan orders) or `sin b` (proper Euler orders).
        lock_test: f64 => "lockTest",
        /// Whether the order is a proper Euler order (first axis = last axis).
        proper: bool => "proper",
        /// The rings, outer to inner.
        rings: Vec<GimbalRing> => "rings",
        /// The world axis each angle's slider turns the cube about (unit).
        axis_a: [f64; 3] => "axisA",
        axis_b: [f64; 3] => "axisB",
        axis_c: [f64; 3] => "axisC",
        /// The lost axis `n = A x (F_0 B)`.
        lost_axis: [f64; 3] => "lostAxis",
        /// The last turn by a quaternion, `null` once the pose was set another way.
        turn: Option<GimbalTurn> => "turn",
        /// The interpolation's start and end, radians wrapped into (-pi, pi].
        start: [f64; 3] => "start",
        end: [f64; 3] => "end",
        /// At `t`: the Euler-lerped and the slerped orientation, `[w, x, y, z]`, and the rotation
        /// angle between them, radians in [0, pi].
        euler_lerp: [f64; 4] => "eulerLerp",
        slerp: [f64; 4] => "slerp",
        gap: f64 => "gap",
    }
}

impl crate::scenes::Scene for GimbalScene {
    type State = GimbalState;
    type Patch = GimbalPatch;
    type Readouts = GimbalReadouts;

    fn state(&self) -> GimbalState {
        GimbalState {
            euler: self.order.name(),
            angles: self.angles,
            start: self.start,
            end: self.end,
            t: self.t,
            interpolate: self.interpolating,
            camera: self.camera.orbit_angles(),
            play: self.playing,
        }
    }

    /// The order first (it re-expresses the triples, which a patch may then set), then start,
    /// end, `t` (shows the interpolation), the pose (leaves it), and last the explicit
    /// `interpolate` and `play`, which win over what the others imply.
    fn set_state(&mut self, p: GimbalPatch) -> Vec<crate::record::Refusal> {
        let mut r = crate::scenes::Refusals::default();
        if let Some(name) = p.euler {
            r.check("euler", self.set_order(&name));
        }
        if let Some(v) = p.start {
            r.check("start", self.set_start(v));
        }
        if let Some(v) = p.end {
            r.check("end", self.set_end(v));
        }
        if let Some(t) = p.t {
            r.check("t", self.set_t(t));
        }
        if let Some(v) = p.angles {
            r.check("angles", self.set_angles(v));
        }
        if let Some(on) = p.interpolate {
            if on != self.interpolating {
                self.last_turn = None;
            }
            self.interpolating = on;
        }
        if let Some([yaw, pitch]) = p.camera {
            r.check("camera", self.camera.set_orbit(yaw, pitch));
        }
        if let Some(play) = p.play {
            self.playing = play;
            if play && p.interpolate.is_none() {
                self.interpolating = true;
            }
        }
        r.into_vec()
    }

    fn readouts(&self) -> GimbalReadouts {
        let rings = self.rings();
        let angles = self.angles();
        let back = self.angles_back().ok();
        let axes = self.slider_axes();
        let t = self.t;
        let q = |r: MathResult<DQuat>| components(r.unwrap_or(DQuat::IDENTITY));
        GimbalReadouts {
            angles,
            q: components(self.orientation()),
            back: back.map_or([f64::NAN; 3], |b| b.angles),
            back_locked: back.is_some_and(|b| b.gimbal_lock),
            lock: match self.lock() {
                Lock::Free => "free",
                Lock::Near => "near",
                Lock::Locked => "locked",
            }
            .to_string(),
            lock_distance: self.lock_distance(),
            lock_test: self.lock_test(),
            proper: self.order.is_proper(),
            rings: (0..3)
                .map(|n| {
                    let value = angles[rings.angle_of[n]];
                    GimbalRing {
                        name: RING_NAMES[n].to_string(),
                        axis: AXIS_NAMES[rings.axes[n]].to_string(),
                        angle: ANGLE_NAMES[rings.angle_of[n]].to_string(),
                        value,
                        factor: components(elementary(rings.axes[n], value)),
                    }
                })
                .collect(),
            axis_a: axes[0].to_array(),
            axis_b: axes[1].to_array(),
            axis_c: axes[2].to_array(),
            lost_axis: self.lost_axis().to_array(),
            turn: self.last_turn.map(|turn| GimbalTurn {
                axis: turn.axis.to_array(),
                angle: turn.angle,
                jumps: turn.jumps,
            }),
            start: self.start(),
            end: self.end(),
            euler_lerp: q(self.euler_orientation_at(t)),
            slerp: q(self.slerp_at(t)),
            gap: self.interpolation_gap(t).unwrap_or(f64::NAN),
        }
    }

    fn advance(&mut self, dt: f64) -> MathResult<()> {
        GimbalScene::advance(self, dt)
    }

    fn frame(&self, view: &crate::picture::Viewport) -> MathResult<Vec<Drawn>> {
        GimbalScene::frame(self, view.width, view.height, view.emphasis)
    }

    fn layers(
        &self,
        view: &crate::picture::Viewport,
        kept: &dyn Fn(usize, LayerKey) -> bool,
    ) -> MathResult<Vec<Layer>> {
        GimbalScene::layers(self, view.width, view.height, view.emphasis, kept)
    }

    fn camera_mut(&mut self) -> Option<&mut Camera> {
        Some(&mut self.camera)
    }
}

/// Collects the shapes of a frame, projecting world points with the camera.
struct Pen {
    camera: Camera,
    width: f64,
    height: f64,
    /// The renderer's scale of line widths (a ring's band reaches this much farther).
    emphasis: f64,
    /// The orientation of the cube, where lines through it are cut.
    cube: DQuat,
    /// The shapes so far, each with the layer it goes in.
    drawn: Vec<(Drawn, Part)>,
    /// The layer of the shapes pushed now.
    part: Part,
}

/// The layers of the picture while interpolating, in drawing order (see
/// [`GimbalScene::layers`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    /// Still: the paths' runs on the far side of their sphere, under everything.
    Behind = 0,
    /// What moves with t, sorted far to near.
    Moving = 1,
    /// Still: the paths' runs on the near side and the legends, over everything.
    Over = 2,
    /// The tip marks on the near side and the lock banner.
    Top = 3,
}

/// How a line is painted: colour, width (CSS pixels), dashed or not, and how far it is pulled
/// forward in the depth order (world units).
#[derive(Debug, Clone, Copy)]
struct Stroke {
    color: Rgb,
    width: f64,
    dashed: bool,
    bias: f64,
}

impl Stroke {
    const fn solid(color: Rgb, width: f64, bias: f64) -> Stroke {
        Stroke {
            color,
            width,
            dashed: false,
            bias,
        }
    }

    const fn dashed(color: Rgb, width: f64, bias: f64) -> Stroke {
        Stroke {
            dashed: true,
            ..Stroke::solid(color, width, bias)
        }
    }

    fn drawn(self, depth: f64, points: Vec<[f64; 2]>) -> Drawn {
        let mut paint = Paint::stroke(self.color, self.width);
        if self.dashed {
            paint = paint.dashed();
        }
        Drawn {
            depth: depth - self.bias,
            shape: Shape::Polyline { points },
            paint,
        }
    }
}

/// A run of a line being drawn: its screen points, the sum and number of its pieces' depths,
/// and its depth step (none for the part inside the cube, which joins no other piece).
struct LineRun {
    points: Vec<[f64; 2]>,
    depths: f64,
    pieces: usize,
    step: Option<i64>,
}

/// The depth step ([`DEPTH_STEP`]) of a depth.
fn depth_step(depth: f64) -> i64 {
    (depth / DEPTH_STEP).floor() as i64
}

/// The parameters `(t0, t1)` within [0, 1] between which `from + t (to - from)` lies inside the
/// cube turned by `q` (the slab test in the cube's own frame), if it passes through it.
fn cube_span(q: DQuat, from: DVec3, to: DVec3) -> Option<(f64, f64)> {
    let back = |p: DVec3| rotate_vector(conjugate(q), p).unwrap_or(p);
    let (a, d) = (back(from), back(to - from));
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for i in 0..3 {
        if d[i].abs() < 1e-12 {
            if a[i].abs() > CUBE_HALF {
                return None;
            }
        } else {
            let (u, v) = ((-CUBE_HALF - a[i]) / d[i], (CUBE_HALF - a[i]) / d[i]);
            t0 = t0.max(u.min(v));
            t1 = t1.min(u.max(v));
        }
    }
    (t1 > t0).then_some((t0, t1))
}

/// `from` moved towards `to` by `reach` (at most all the way), in screen coordinates.
fn toward(from: [f64; 2], to: [f64; 2], reach: f64) -> [f64; 2] {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let length = dx.hypot(dy);
    let k = if length > reach { reach / length } else { 1.0 };
    [from[0] + k * dx, from[1] + k * dy]
}

const FACES: [([usize; 4], Rgb); 6] = [
    ([1, 3, 7, 5], [236, 110, 118]), // +x
    ([0, 4, 6, 2], [236, 110, 118]), // -x
    ([2, 6, 7, 3], [110, 200, 130]), // +y
    ([0, 1, 5, 4], [110, 200, 130]), // -y
    ([4, 5, 7, 6], [110, 150, 236]), // +z
    ([0, 2, 3, 1], [110, 150, 236]), // -z
];

fn corner(index: usize) -> DVec3 {
    let pick = |bit: usize| {
        if index & bit != 0 {
            CUBE_HALF
        } else {
            -CUBE_HALF
        }
    };
    DVec3::new(pick(1), pick(2), pick(4))
}

impl Pen {
    fn push(&mut self, d: Drawn) {
        self.drawn.push((d, self.part));
    }

    /// Pushes what `draw` pushes in layer `part`.
    fn in_part(&mut self, part: Part, draw: impl FnOnce(&mut Pen)) {
        let before = self.part;
        self.part = part;
        draw(self);
        self.part = before;
    }

    fn project(&self, p: DVec3) -> crate::scene::Projected {
        self.camera.project(p, self.width, self.height)
    }

    /// A straight 3D line cut into `pieces`, drawn in runs: consecutive pieces in the same depth
    /// step ([`DEPTH_STEP`]) are one stroke, sorted at their mean depth. A line `through_cube` is
    /// first cut where it enters and leaves the cube: the part inside is a piece of its own, so
    /// the faces in front cover it and the faces behind do not.
    fn line(&mut self, from: DVec3, to: DVec3, style: Stroke, pieces: usize, through_cube: bool) {
        let mut cuts: Vec<(f64, f64, bool)> = Vec::with_capacity(pieces + 2);
        let split = |t0: f64, t1: f64, cuts: &mut Vec<(f64, f64, bool)>| {
            let k = ((pieces as f64 * (t1 - t0)).round() as usize).max(1);
            for i in 0..k {
                let at = |i: usize| t0 + (t1 - t0) * i as f64 / k as f64;
                cuts.push((at(i), at(i + 1), false));
            }
        };
        let span = if through_cube {
            cube_span(self.cube, from, to)
        } else {
            None
        };
        match span {
            Some((t0, t1)) => {
                if t0 > 1e-9 {
                    split(0.0, t0, &mut cuts);
                }
                cuts.push((t0, t1, true));
                if t1 < 1.0 - 1e-9 {
                    split(t1, 1.0, &mut cuts);
                }
            }
            None => split(0.0, 1.0, &mut cuts),
        }
        let mut run: Option<LineRun> = None;
        for (t0, t1, alone) in cuts {
            let (pa, pb) = (
                self.project(from.lerp(to, t0)),
                self.project(from.lerp(to, t1)),
            );
            let depth = 0.5 * (pa.depth + pb.depth);
            let step = (!alone).then(|| depth_step(depth));
            match run.as_mut() {
                Some(r) if step.is_some() && r.step == step => {
                    r.points.push([pb.x, pb.y]);
                    r.depths += depth;
                    r.pieces += 1;
                }
                _ => {
                    if let Some(r) = run.take() {
                        self.push(style.drawn(r.depths / r.pieces as f64, r.points));
                    }
                    run = Some(LineRun {
                        points: vec![[pa.x, pa.y], [pb.x, pb.y]],
                        depths: depth,
                        pieces: 1,
                        step,
                    });
                }
            }
        }
        if let Some(r) = run {
            self.push(style.drawn(r.depths / r.pieces as f64, r.points));
        }
    }

    /// A path through `points` on the sphere of radius [`TRACE_RADIUS`], in runs on the side of
    /// the sphere the camera sees and on the side it does not. Everything else but the stand's
    /// ends and a few labels lies inside that sphere, so a run on the near side goes over all of
    /// it ([`Part::Over`], sorted at its nearest piece) and a run on the far side under all of
    /// it ([`Part::Behind`], at its farthest).
    fn trace(&mut self, points: &[DVec3], style: Stroke) {
        // The current run: its points, whether it is on the near side, its depth.
        let mut run: Option<(Vec<[f64; 2]>, bool, f64)> = None;
        let side = |near: bool| if near { Part::Over } else { Part::Behind };
        for pair in points.windows(2) {
            let (pa, pb) = (self.project(pair[0]), self.project(pair[1]));
            let depth = 0.5 * (pa.depth + pb.depth);
            let near = self.seen(0.5 * (pair[0] + pair[1]));
            match run.as_mut() {
                Some((points, was, d)) if *was == near => {
                    points.push([pb.x, pb.y]);
                    *d = if near { d.min(depth) } else { d.max(depth) };
                }
                _ => {
                    if let Some((points, was, d)) = run.take() {
                        self.in_part(side(was), |pen| pen.push(style.drawn(d, points)));
                    }
                    run = Some((vec![[pa.x, pa.y], [pb.x, pb.y]], near, depth));
                }
            }
        }
        if let Some((points, was, d)) = run {
            self.in_part(side(was), |pen| pen.push(style.drawn(d, points)));
        }
    }

    /// Whether `p` lies on the side of its sphere about the origin that the camera sees: in view
    /// coordinates `z d > |p|^2` for the camera distance `d` (the tangent cone from the eye
    /// touches the sphere at `z = |p|^2 / d`).
    fn seen(&self, p: DVec3) -> bool {
        self.camera.to_view(p).z * self.camera.distance > p.length_squared()
    }

    /// A text with a dark outline, readable over lines and faces.
    fn text(&mut self, depth: f64, at: [f64; 2], text: &str, size: f64, color: Rgb, align: Align) {
        let mut d = Drawn::text(depth, at, text, size, lighten(color, 0.35), align);
        d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 4.0);
        self.push(d);
    }

    /// A ring of `radius` about `axis`, starting at `reference`: a thick tube-like band (a dark
    /// stroke shaded by how near it is, `0.5 + 0.25 (z / radius + 1)` for the view depth `z` in
    /// the middle of its depth step, with a light highlight on top), optionally with a yellow
    /// glow beneath. Its [`RING_SEGMENTS`] pieces are drawn in runs: consecutive pieces in the
    /// same depth step ([`DEPTH_STEP`]) are one band, one highlight (and one glow) stroke,
    /// sorted at the run's mean depth. Returns the depth each piece is sorted at.
    fn ring(
        &mut self,
        axis: DVec3,
        reference: DVec3,
        radius: f64,
        color: Rgb,
        glow: bool,
    ) -> [f64; RING_SEGMENTS] {
        const N: usize = RING_SEGMENTS;
        let (u, v) = (reference, axis.cross(reference));
        let screen: Vec<crate::scene::Projected> = (0..N)
            .map(|s| {
                let phi = TAU * s as f64 / N as f64;
                self.project((u * phi.cos() + v * phi.sin()) * radius)
            })
            .collect();
        let xy = |s: usize| [screen[s % N].x, screen[s % N].y];
        let depth: Vec<f64> = (0..N)
            .map(|s| 0.5 * (screen[s].depth + screen[(s + 1) % N].depth))
            .collect();
        let steps: Vec<i64> = depth.iter().map(|d| depth_step(*d)).collect();
        // The runs as (first piece, number of pieces), starting where the step changes (a ring
        // all in one step is one closed run).
        let mut runs: Vec<(usize, usize)> = Vec::new();
        match (0..N).find(|&s| steps[s] != steps[(s + N - 1) % N]) {
            None => runs.push((0, N)),
            Some(start) => {
                let mut first = 0;
                for k in 1..=N {
                    if k == N || steps[(start + k) % N] != steps[(start + first) % N] {
                        runs.push(((start + first) % N, k - first));
                        first = k;
                    }
                }
            }
        }
        let means: Vec<f64> = runs
            .iter()
            .map(|&(first, len)| (0..len).map(|k| depth[(first + k) % N]).sum::<f64>() / len as f64)
            .collect();
        // How far the band's square end reaches past the end of its run, over the neighbour's
        // highlight: a highlight is drawn that much farther where its neighbour lies behind.
        let reach = 0.5 * BAND_WIDTH * self.emphasis;
        let mut sorted_at = [0.0; N];
        for (r, &(first, len)) in runs.iter().enumerate() {
            let d = means[r];
            for k in 0..len {
                sorted_at[(first + k) % N] = d;
            }
            let closed = len == N;
            let shape = |points: Vec<[f64; 2]>| {
                if closed {
                    Shape::Polygon { points }
                } else {
                    Shape::Polyline { points }
                }
            };
            let points: Vec<[f64; 2]> = (0..len + usize::from(!closed))
                .map(|k| xy(first + k))
                .collect();
            let z = self.camera.distance - (steps[first] as f64 + 0.5) * DEPTH_STEP;
            let nearness = (z / radius).clamp(-1.0, 1.0);
            let band = shaded(color, 0.5 + 0.25 * (nearness + 1.0));
            if glow {
                // Far behind its own ring, so no glow covers a neighbouring piece of the ring.
                self.push(Drawn {
                    depth: d + 0.3,
                    shape: shape(points.clone()),
                    paint: Paint::stroke(shaded(ROTATION_AXIS_COLOR, 0.7), GLOW_WIDTH),
                });
            }
            let mut highlight = points.clone();
            if !closed {
                let (before, after) = (runs.len() - 1, 1);
                if means[(r + before) % runs.len()] > d {
                    highlight.insert(0, toward(xy(first), xy(first + N - 1), reach));
                }
                if means[(r + after) % runs.len()] > d {
                    highlight.push(toward(xy(first + len), xy(first + len + 1), reach));
                }
            }
            self.push(Drawn {
                depth: d,
                shape: shape(points),
                paint: Paint::stroke(band, BAND_WIDTH),
            });
            // At the same depth, so it comes right after its band.
            self.push(Drawn {
                depth: d,
                shape: shape(highlight),
                paint: Paint::stroke(lighten(band, 0.4), HIGHLIGHT_WIDTH),
            });
        }
        sorted_at
    }

    /// The object: a cube turned by `q`, faces shaded and back faces dimmed (as the cube scene
    /// draws it), with its body axes x, y, z.
    fn cube(&mut self, q: DQuat) {
        let turn = |p: DVec3| rotate_vector(q, p).unwrap_or(p);
        let eye = DVec3::new(0.0, 0.0, self.camera.distance);
        let light = DVec3::new(-0.4, 0.7, 0.6).normalize();
        for (corners, color) in FACES {
            let world: Vec<DVec3> = corners.iter().map(|c| turn(corner(*c))).collect();
            let view: Vec<DVec3> = world.iter().map(|p| self.camera.to_view(*p)).collect();
            let centre = view.iter().fold(DVec3::ZERO, |a, p| a + *p) / 4.0;
            let normal = (view[1] - view[0])
                .cross(view[2] - view[1])
                .normalize_or_zero();
            let facing = normal.dot(eye - centre) > 0.0;
            let shade = 0.55 + 0.45 * normal.dot(light).max(0.0);
            let (alpha, light, edge) = if facing {
                (FRONT_FACE_ALPHA, shade, 0.9)
            } else {
                (BACK_FACE_ALPHA, 0.45 * shade, 0.3)
            };
            let points = world
                .iter()
                .map(|p| self.project(*p))
                .map(|p| [p.x, p.y])
                .collect();
            self.push(Drawn {
                depth: self.camera.distance - centre.z,
                shape: Shape::Polygon { points },
                paint: Paint::fill(shaded(color, light), alpha).with_stroke(
                    [235, 240, 250],
                    edge,
                    1.2,
                ),
            });
        }
        for (axis, text) in ["x", "y", "z"].into_iter().enumerate() {
            let color = axis_color(axis);
            let style = Stroke::solid(color, 2.5, 2e-3);
            self.line(DVec3::ZERO, turn(unit(axis) * BODY_AXIS), style, 2, true);
            let p = self.project(turn(unit(axis) * 0.97));
            self.text(p.depth - 5e-3, [p.x, p.y], text, 13.0, color, Align::Center);
        }
    }

    /// The twelve edges of the cube turned by `q`, dashed.
    fn wire_cube(&mut self, q: DQuat, color: Rgb) {
        for i in 0..8 {
            for bit in [1, 2, 4] {
                if i & bit == 0 {
                    let a = rotate_vector(q, corner(i)).unwrap_or(DVec3::ZERO);
                    let b = rotate_vector(q, corner(i | bit)).unwrap_or(DVec3::ZERO);
                    self.line(a, b, Stroke::dashed(color, 1.6, 3e-3), 2, false);
                }
            }
        }
    }
}
