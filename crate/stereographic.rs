//! Stereographic projection of the unit quaternions (the 3-sphere S³ in 4D) into 3D, from the
//! point −1: how 3Blue1Brown and Ben Eater show "a quaternion is a rotation", and how the
//! hypersphere scene draws multiplication, interpolation and the double cover.
//!
//! ```text
//! s(q) = (x, y, z) / (1 + w)                      for a unit q = (w, x, y, z), q != -1
//! s⁻¹(p) = ((1 - |p|²), 2p) / (1 + |p|²)          for every p in R³
//! ```
//!
//! Facts the projection keeps (tests/stereographic.rs checks each):
//! - `s(1) = 0`, `s(i) = (1, 0, 0)`: the identity is the centre, the pure unit quaternions (the
//!   ijk sphere, `w = 0`) are the unit sphere;
//! - the rotation by theta about the unit axis `a`, `(cos θ/2, a sin θ/2)`, lands at
//!   `tan(θ/4) a`: every rotation with theta in [0, pi] lies in the closed unit ball, half-turns
//!   on its surface;
//! - `s(-q) = -s(q) / |s(q)|²`: the double cover is inversion in the unit sphere;
//! - a circle of S³ (a great circle in particular) goes to a circle, or to a line when it
//!   passes through −1; a great 2-sphere `{p : <p, n> = 0}` goes to the sphere of centre
//!   `n_v / n_w` and radius `sqrt(1 + |n_v / n_w|²)`, or the plane `n_v · x = 0` when `n_w = 0`.
//!
//! Conventions: components (w, x, y, z); a quaternion is normalized before it is projected; the
//! projection point is −1 (so the identity is at the centre). Pure math, no web types.

use glam::{DQuat, DVec3};

use crate::error::{finite, MathError, MathResult};
use crate::quaternion::{
    check_finite, conjugate, dot, hamilton_product, normalize, quaternion, vector_length,
    vector_part,
};
use crate::scene::Camera;

/// The projection `s(q) = (x, y, z) / (1 + w)` of the unit quaternion `q / |q|` from −1.
///
/// Near −1, `1 + w` is computed as `|v|² / (1 - w)` (the same value for a unit q, since
/// `1 - w² = |v|²`), so a point a hair away from −1 keeps its digits: `s(-1 + 1e-12 i)` is
/// about `2e12 i`, not a rounding error.
/// Singular inputs: `q = 0` gives [`MathError::ZeroQuaternion`]; `q / |q| = -1`, the projection
/// point, gives [`MathError::ProjectionPoint`] (its image is at infinity), as does a q so close
/// to −1 that its image would overflow; NaN or infinity gives [`MathError::NotFinite`].
/// Example: `stereographic(i) = (1, 0, 0)`; the rotation by 90° about z gives
/// `(0, 0, tan(π/8)) ≈ (0, 0, 0.4142)`.
pub fn stereographic(q: DQuat) -> MathResult<DVec3> {
    check_finite("the quaternion", q)?;
    let u = normalize(q).map_err(|_| MathError::ZeroQuaternion {
        operation: "project",
    })?;
    let v = vector_part(u);
    let s = if u.w >= 0.0 {
        v / (1.0 + u.w)
    } else {
        let length = vector_length(v);
        if length == 0.0 {
            return Err(MathError::ProjectionPoint);
        }
        // v (1 - w) / |v|², with |v| divided out first so that a tiny |v| does not underflow.
        (v / length) * ((1.0 - u.w) / length)
    };
    if s.is_finite() {
        Ok(s)
    } else {
        Err(MathError::ProjectionPoint)
    }
}

/// The inverse projection `s⁻¹(p) = ((1 - |p|²), 2p) / (1 + |p|²)`: the unit quaternion whose
/// projection is `p` (every point of R³ has one; −1 alone has no image).
///
/// Computed through `l = |p|` as `((1/l - l), 2p/l) / (1/l + l)` when `l > 1`, so points as far
/// as 1e300 do not overflow (they come back as −1 to rounding).
/// Errors: NaN or infinity gives [`MathError::NotFinite`].
/// Example: `from_stereographic((1, 0, 0)) = i`; `from_stereographic((0, 0, 0)) = 1`.
pub fn from_stereographic(p: DVec3) -> MathResult<DQuat> {
    finite("the point x", p.x)?;
    finite("the point y", p.y)?;
    finite("the point z", p.z)?;
    let l = vector_length(p);
    if l <= 1.0 {
        let d = 1.0 + l * l;
        let v = 2.0 * p / d;
        Ok(quaternion((1.0 - l * l) / d, v.x, v.y, v.z))
    } else {
        let d = 1.0 / l + l;
        let v = 2.0 * (p / l) / d;
        Ok(quaternion((1.0 / l - l) / d, v.x, v.y, v.z))
    }
}

/// The inversion `p -> -p / |p|²` in the unit sphere: the image of `-q` when `p = s(q)`.
///
/// Singular input: `p = 0` (the image of 1; `-1` is at infinity) gives
/// [`MathError::ProjectionPoint`]. Example: `(2, 0, 0)` goes to `(-0.5, 0, 0)`.
pub fn inversion(p: DVec3) -> MathResult<DVec3> {
    let l = vector_length(p);
    if l == 0.0 || !l.is_finite() {
        return Err(MathError::ProjectionPoint);
    }
    Ok(-(p / l) / l)
}

/// How a multiplier `m` acts on the points `p` of the 3-sphere.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// `m p`: by the right-hand rule about m's axis (in the projection: points on the circle
    /// through 1 and m move along it, the circles about it turn right-handed).
    Left,
    /// `p m`: by the left-hand rule.
    Right,
    /// `m p m*`: the rotation (1 and the axis stay put, the ijk sphere turns by twice m's angle).
    Rotation,
}

/// The names of [`Action`] in a link: `left`, `right`, `rotation`.
pub const ACTION_NAMES: [&str; 3] = ["left", "right", "rotation"];

impl Action {
    /// `m p`, `p m` or `m p m*` (for a unit `m`, `m* = m⁻¹`). No normalizing here: a unit `m`
    /// and a unit `p` give a unit product.
    pub fn apply(self, m: DQuat, p: DQuat) -> DQuat {
        match self {
            Action::Left => hamilton_product(m, p),
            Action::Right => hamilton_product(p, m),
            Action::Rotation => hamilton_product(hamilton_product(m, p), conjugate(m)),
        }
    }

    /// The action named `left`, `right` or `rotation`.
    pub fn from_index(index: usize) -> Action {
        match index {
            0 => Action::Left,
            1 => Action::Right,
            _ => Action::Rotation,
        }
    }

    /// Its index in [`ACTION_NAMES`].
    pub fn index(self) -> usize {
        self as usize
    }
}

/// A great circle of S³: `c(t) = a cos t + b sin t` with `a`, `b` unit and orthogonal in R⁴.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GreatCircle {
    pub a: DQuat,
    pub b: DQuat,
}

impl GreatCircle {
    /// The great circle through the unit quaternions `p / |p|` and `q / |q|` (Gram-Schmidt: `b`
    /// is `q` minus its part along `p`, normalized), starting at `p` at `t = 0` and reaching `q`
    /// at `t = angle between them`.
    ///
    /// Singular input: `p` and `q` on one line through 0 (equal or opposite) span no circle,
    /// [`MathError::ZeroQuaternion`]; zero or non-finite input is refused too.
    /// Example: `through(1, i)` is the circle 1, i, −1, −i (the complex numbers of length 1).
    pub fn through(p: DQuat, q: DQuat) -> MathResult<GreatCircle> {
        check_finite("the first quaternion", p)?;
        check_finite("the second quaternion", q)?;
        let a = normalize(p)?;
        let q = normalize(q)?;
        let rest = q - a * dot(a, q);
        if crate::quaternion::norm(rest) < 1e-12 {
            return Err(MathError::ZeroQuaternion {
                operation: "span a great circle from two equal or opposite points; use two points that differ, and",
            });
        }
        Ok(GreatCircle {
            a,
            b: normalize(rest)?,
        })
    }

    /// The point `a cos t + b sin t` (t in radians).
    pub fn at(&self, t: f64) -> DQuat {
        let (s, c) = t.sin_cos();
        self.a * c + self.b * s
    }

    /// `samples` points at `t = 2 pi k / samples`, `k = 0 .. samples` (the last equals the
    /// first, closing the loop).
    pub fn sample(&self, samples: usize) -> Vec<DQuat> {
        let n = samples.max(3);
        (0..=n)
            .map(|k| self.at(std::f64::consts::TAU * k as f64 / n as f64))
            .collect()
    }
}

/// The projected pieces of a polyline on S³: each point is projected with [`stereographic`];
/// the line is split where a point is −1 or lands farther than `reach` from the origin (there
/// the image runs off to infinity). Pieces of fewer than two points are dropped.
///
/// Example: the circle 1, i, −1, −i sampled at 8 points with reach 3 gives one piece from −i
/// through 1 to i, without the points near −1.
pub fn projected_pieces(points: &[DQuat], reach: f64) -> Vec<Vec<DVec3>> {
    let mut pieces = Vec::new();
    let mut piece: Vec<DVec3> = Vec::new();
    // Whether the first point and the last one are in reach (their pieces then meet at the
    // seam of a closed loop).
    let mut ends = [false, false];
    for (index, q) in points.iter().enumerate() {
        match stereographic(*q) {
            Ok(p) if p.length() <= reach => {
                piece.push(p);
                if index == 0 {
                    ends[0] = true;
                }
                if index + 1 == points.len() {
                    ends[1] = true;
                }
            }
            _ => {
                if piece.len() >= 2 {
                    pieces.push(std::mem::take(&mut piece));
                } else {
                    piece.clear();
                }
            }
        }
    }
    if piece.len() >= 2 {
        pieces.push(piece);
    }
    // A closed loop (last point = first, to rounding) cut somewhere inside: its last piece
    // continues into the first.
    let closed = points.len() >= 3 && (points[0] - points[points.len() - 1]).length() < 1e-12;
    if closed && ends == [true, true] && pieces.len() >= 2 {
        if let Some(mut joined) = pieces.pop() {
            joined.extend_from_slice(&pieces[0][1..]);
            pieces[0] = joined;
        }
    }
    pieces
}

/// A run of a projected curve on screen: its points (CSS pixels) and its depth for the
/// painter's order (the mean distance from the camera of its points; larger is farther).
#[derive(Debug, Clone, PartialEq)]
pub struct ScreenRun {
    pub points: Vec<[f64; 2]>,
    pub depth: f64,
}

/// The 3D pieces of a curve seen through `camera` on a `width` x `height` viewport, as runs of
/// at most `run` segments each with its own depth (so a curve sorts piece by piece against
/// others, in few strokes). Points nearer the camera than `near` (in world units) split the
/// piece: every coordinate that comes out is finite.
pub fn screen_runs(
    pieces: &[Vec<DVec3>],
    camera: &Camera,
    width: f64,
    height: f64,
    run: usize,
    near: f64,
) -> Vec<ScreenRun> {
    let run = run.max(1);
    let mut out = Vec::new();
    let mut flush = |points: &mut Vec<[f64; 2]>, depths: &mut Vec<f64>| {
        if points.len() >= 2 {
            let depth = depths.iter().sum::<f64>() / depths.len() as f64;
            out.push(ScreenRun {
                points: std::mem::take(points),
                depth,
            });
        } else {
            points.clear();
        }
        depths.clear();
    };
    // Camera::project's formula with the view rotation computed once (not per point):
    // v' = v + 2w (u x v) + 2u x (u x v) for the unit view quaternion (w, u).
    let turn = camera.view();
    let (w, u) = (turn.w, DVec3::new(turn.x, turn.y, turn.z));
    let focal = 0.5 * width.min(height) / (0.5 * camera.fov).tan();
    for piece in pieces {
        let mut points = Vec::with_capacity(run + 1);
        let mut depths = Vec::with_capacity(run + 1);
        for p in piece {
            let t = 2.0 * u.cross(*p);
            let view = *p + w * t + u.cross(t);
            let depth = camera.distance - view.z;
            if depth.is_nan() || depth <= near {
                flush(&mut points, &mut depths);
                continue;
            }
            let s = [
                0.5 * width + focal * view.x / depth,
                0.5 * height - focal * view.y / depth,
            ];
            if !(s[0].is_finite() && s[1].is_finite()) {
                flush(&mut points, &mut depths);
                continue;
            }
            points.push(s);
            depths.push(depth);
            if points.len() == run + 1 {
                let (last, last_depth) = (s, depth);
                flush(&mut points, &mut depths);
                points.push(last);
                depths.push(last_depth);
            }
        }
        flush(&mut points, &mut depths);
    }
    out
}

/// The image of the great 2-sphere `{p in S³ : <p, n> = 0}` (n != 0) under [`stereographic`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SphereImage {
    /// A sphere: centre and radius. It never passes through −1's image, it encloses the origin.
    Sphere { center: DVec3, radius: f64 },
    /// A plane through the origin with this unit normal (the 2-sphere passes through −1).
    Plane { normal: DVec3 },
}

/// The image of the great 2-sphere orthogonal to `n`: with `p = s⁻¹(x)`,
/// `<p, n> = 0` reads `n_w (1 - |x|²) + 2 n_v · x = 0`, so for `n_w != 0`
/// `|x - c|² = 1 + |c|²` with `c = n_v / n_w`, and for `n_w = 0` the plane `n_v · x = 0`.
///
/// `n_w` counts as 0 when `|n_w| <= 1e-12 |n|`. Singular input: `n = 0` gives
/// [`MathError::ZeroQuaternion`]. Example: `n = 1` (the ijk sphere) gives the unit sphere;
/// `n = k` (the 1ij sphere) the plane `z = 0`.
pub fn sphere_image(n: DQuat) -> MathResult<SphereImage> {
    let n = normalize(n)?;
    let v = vector_part(n);
    if n.w.abs() <= 1e-12 {
        return Ok(SphereImage::Plane {
            normal: v.normalize_or(DVec3::Z),
        });
    }
    let center = v / n.w;
    Ok(SphereImage::Sphere {
        center,
        radius: (1.0 + center.length_squared()).sqrt(),
    })
}

/// The three unit quaternions orthogonal to the unit `n` and to each other: with them,
/// `e1 cos t + (e2 cos u + e3 sin u) sin t` runs over the great 2-sphere orthogonal to `n`.
/// For `n = 1` they are i, j, k; in general `n e` for `e` = i, j, k (left multiplication by a
/// unit quaternion keeps angles in R⁴, and `n · 1 = n`).
pub fn sphere_basis(n: DQuat) -> [DQuat; 3] {
    use crate::quaternion::{I, J, K};
    [I, J, K].map(|e| hamilton_product(n, e))
}

/// The scalar `tan(theta / 4)`: how far from the centre the rotation by theta lands (theta in
/// radians). Example: a half-turn (pi) lands at distance 1, on the unit sphere.
pub fn rotation_radius(theta: f64) -> f64 {
    (theta / 4.0).tan()
}
