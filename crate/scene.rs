//! The geometry of the spinning-object scene, as pure math: a camera, a cube with its body axes,
//! and the list of 2D primitives the renderer draws, sorted far to near.
//!
//! World coordinates are right-handed with y up and z towards the default viewer. Screen
//! coordinates are CSS pixels with y down, as on a canvas. No web types here, so all of it
//! is tested natively.

use glam::{DQuat, DVec3};

use crate::error::{finite, MathError, MathResult};
use crate::picture::{sort_far_to_near, Align, Drawn, Paint, Rgb, Shape};
use crate::quaternion::{hamilton_product, rotate_vector};
use crate::rotation::{axis_direction, elementary, rotation_axis};

/// The colour of the x axis (red), as in every 3D tool.
pub const X_COLOR: Rgb = [230, 57, 70];
/// The colour of the y axis (green).
pub const Y_COLOR: Rgb = [42, 157, 80];
/// The colour of the z axis (blue).
pub const Z_COLOR: Rgb = [40, 110, 230];
/// The colour of the rotation axis.
pub const ROTATION_AXIS_COLOR: Rgb = [245, 190, 40];

/// An orbiting perspective camera looking at the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Turn about the world y axis, radians (positive: the camera moves towards +x).
    pub yaw: f64,
    /// Tilt, radians (positive: the camera looks down from above).
    pub pitch: f64,
    /// Distance from the origin, in world units.
    pub distance: f64,
    /// Vertical field of view, radians.
    pub fov: f64,
}

impl Default for Camera {
    fn default() -> Camera {
        Camera {
            yaw: 0.6,
            pitch: 0.45,
            distance: 5.9,
            fov: 0.75,
        }
    }
}

/// A point after projection: screen position in CSS pixels and distance from the camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projected {
    pub x: f64,
    pub y: f64,
    pub depth: f64,
}

impl Camera {
    /// Puts the camera at `yaw` and `pitch` radians (as in a shared link): the yaw is wrapped
    /// into `[0, 2 pi)` and the pitch kept within `+-1.5` (just short of straight down or up).
    ///
    /// Errors: NaN or infinity gives [`MathError::NotFinite`]; the camera stays.
    ///
    /// Example: `set_orbit(-0.5, 2.0)` gives yaw `2 pi - 0.5` and pitch `1.5`.
    pub fn set_orbit(&mut self, yaw: f64, pitch: f64) -> MathResult<()> {
        finite("the camera yaw", yaw)?;
        finite("the camera pitch", pitch)?;
        self.yaw = yaw.rem_euclid(std::f64::consts::TAU);
        self.pitch = pitch.clamp(-1.5, 1.5);
        Ok(())
    }

    /// Orbits the camera by `d_yaw` and `d_pitch` radians (a drag or an arrow key): the yaw
    /// wraps into `[0, 2 pi)`, the pitch stays within `+-1.5`.
    ///
    /// Errors: NaN or infinity gives [`MathError::NotFinite`]; the camera stays.
    ///
    /// Example: from yaw 0.5, pitch 1.4, `orbit(-1.0, 0.3)` gives yaw `2 pi - 0.5`, pitch 1.5.
    pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) -> MathResult<()> {
        finite("the orbit yaw", d_yaw)?;
        finite("the orbit pitch", d_pitch)?;
        self.set_orbit(self.yaw + d_yaw, self.pitch + d_pitch)
    }

    /// The camera as `[yaw, pitch]` in radians, as a link gives it.
    pub fn orbit_angles(&self) -> [f64; 2] {
        [self.yaw, self.pitch]
    }

    /// The rotation that takes world coordinates to camera coordinates:
    /// first `-yaw` about y, then `pitch` about x.
    pub fn view(&self) -> DQuat {
        hamilton_product(elementary(0, self.pitch), elementary(1, -self.yaw))
    }

    /// World point to camera coordinates (camera at `(0, 0, distance)` looking along -z).
    pub fn to_view(&self, p: DVec3) -> DVec3 {
        rotate_vector(self.view(), p).unwrap_or(p)
    }

    /// Perspective projection of the world point `p` onto a `width` x `height` viewport: the
    /// origin lands in the centre; one world unit at the origin spans
    /// `min(width, height) / (2 tan(fov/2) distance)` pixels, so the object fits tall and wide
    /// viewports alike (`fov` is the field of view across the shorter side).
    pub fn project(&self, p: DVec3, width: f64, height: f64) -> Projected {
        let v = self.to_view(p);
        let depth = (self.distance - v.z).max(1e-6);
        let focal = 0.5 * width.min(height) / (0.5 * self.fov).tan();
        Projected {
            x: 0.5 * width + focal * v.x / depth,
            y: 0.5 * height - focal * v.y / depth,
            depth,
        }
    }
}

/// Opacity of a cube face that faces the camera.
pub const FRONT_FACE_ALPHA: f64 = 0.72;
/// Opacity of a back face: dimmed, so the hidden axes show through.
pub const BACK_FACE_ALPHA: f64 = 0.35;

/// The spinning object: a unit-quaternion orientation turning about a fixed axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spinner {
    axis: DVec3,
    angle: f64,
    speed: f64,
}

impl Default for Spinner {
    fn default() -> Spinner {
        Spinner {
            axis: DVec3::new(1.0, 1.0, 0.0).normalize(),
            angle: 0.0,
            speed: 0.8,
        }
    }
}

impl Spinner {
    /// Sets the rotation axis (any nonzero length; normalized). On error the old axis stays.
    pub fn set_axis(&mut self, axis: DVec3) -> MathResult<()> {
        self.axis = axis_direction(axis)?;
        Ok(())
    }

    /// The unit rotation axis.
    pub fn axis(&self) -> DVec3 {
        self.axis
    }

    /// Sets the angular speed in radians per second. On error the old speed stays.
    pub fn set_speed(&mut self, radians_per_second: f64) -> MathResult<()> {
        self.speed = finite("the angular speed", radians_per_second)?;
        Ok(())
    }

    /// The angular speed in radians per second.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The angle turned so far, in radians, kept in [0, 2 pi) so it never loses precision.
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// Sets the angle (radians). On error the old angle stays.
    pub fn set_angle(&mut self, angle: f64) -> MathResult<()> {
        self.angle = finite("the angle", angle)?.rem_euclid(std::f64::consts::TAU);
        Ok(())
    }

    /// Advances by `dt` seconds (negative `dt` turns back). Non-finite `dt` is an error.
    pub fn advance(&mut self, dt: f64) -> MathResult<()> {
        finite("the time step", dt)?;
        self.set_angle(self.angle + self.speed * dt)
    }

    /// The orientation `rotation_axis(axis, angle)`.
    pub fn orientation(&self) -> DQuat {
        rotation_axis(self.axis, self.angle).unwrap_or(DQuat::IDENTITY)
    }
}

/// The colour of the cube's edges.
const EDGE_COLOR: Rgb = [235, 240, 250];

/// `color` with each channel times `light` (0 black, 1 unchanged).
pub fn shaded(color: Rgb, light: f64) -> Rgb {
    color.map(|c| (c as f64 * light).round().clamp(0.0, 255.0) as u8)
}

/// `color` mixed with white by `amount` in [0, 1], for text that must stand out.
pub fn lighten(color: Rgb, amount: f64) -> Rgb {
    color.map(|c| (c as f64 + (255.0 - c as f64) * amount).round() as u8)
}

/// An axis label: bold, in a lighter tint of the axis colour, with a dark outline that keeps it
/// readable over lines and faces.
pub fn label(depth: f64, at: [f64; 2], text: &str, color: Rgb) -> Drawn {
    let mut d = Drawn::text(depth, at, text, 22.0, lighten(color, 0.35), Align::Center);
    d.paint = d.paint.with_stroke(crate::picture::BACKGROUND, 1.0, 5.0);
    d
}

const CUBE_FACES: [([usize; 4], Rgb); 6] = [
    ([1, 3, 7, 5], [236, 110, 118]), // +x
    ([0, 4, 6, 2], [236, 110, 118]), // -x
    ([2, 6, 7, 3], [110, 200, 130]), // +y
    ([0, 1, 5, 4], [110, 200, 130]), // -y
    ([4, 5, 7, 6], [110, 150, 236]), // +z
    ([0, 2, 3, 1], [110, 150, 236]), // -z
];

fn cube_corner(index: usize, half: f64) -> DVec3 {
    let pick = |bit: usize| if index & bit != 0 { half } else { -half };
    DVec3::new(pick(1), pick(2), pick(4))
}

/// The primitives of one frame: a cube of side 1.6 turned by `orientation`, its body axes
/// x, y, z (red, green, blue, labelled), and the rotation axis; sorted far to near so that
/// drawing them in order gives correct occlusion (painter's algorithm). Lines are cut into
/// short pieces so each piece sorts on its own against the faces.
///
/// Errors: a zero orientation gives [`MathError::ZeroQuaternion`].
pub fn spinner_frame(
    orientation: DQuat,
    rotation_axis: DVec3,
    camera: &Camera,
    width: f64,
    height: f64,
) -> MathResult<Vec<Drawn>> {
    rotate_vector(orientation, DVec3::X)?;
    let turn = |p: DVec3| rotate_vector(orientation, p).unwrap_or(p);
    let project = |p: DVec3| camera.project(p, width, height);
    let eye = DVec3::new(0.0, 0.0, camera.distance);
    let light = DVec3::new(-0.4, 0.7, 0.6).normalize();
    let mut drawn = Vec::new();

    for (corners, color) in CUBE_FACES {
        let world: Vec<DVec3> = corners.iter().map(|c| turn(cube_corner(*c, 0.8))).collect();
        let view: Vec<DVec3> = world.iter().map(|p| camera.to_view(*p)).collect();
        let centre = view.iter().fold(DVec3::ZERO, |a, p| a + *p) / 4.0;
        let normal = (view[1] - view[0])
            .cross(view[2] - view[1])
            .normalize_or_zero();
        let facing = normal.dot(eye - centre) > 0.0;
        let shade = 0.55 + 0.45 * normal.dot(light).max(0.0);
        let points = world
            .iter()
            .map(|p| project(*p))
            .map(|p| [p.x, p.y])
            .collect();
        // Back faces are dimmed and more transparent, so the hidden axes show through.
        let (alpha, light) = if facing {
            (FRONT_FACE_ALPHA, shade)
        } else {
            (BACK_FACE_ALPHA, 0.45 * shade)
        };
        let edge_alpha = if facing { 0.9 } else { 0.3 };
        drawn.push(Drawn {
            depth: camera.distance - centre.z,
            shape: Shape::Polygon { points },
            paint: Paint::fill(shaded(color, light), alpha)
                .with_stroke(EDGE_COLOR, edge_alpha, 1.2),
        });
    }

    // At equal depth, later (nearer) wins: body axes are biased over the rotation axis, and
    // labels over both, so a rotation axis along a body axis does not hide it.
    let mut line = |from: DVec3, to: DVec3, color: Rgb, width: f64, pieces: usize, bias: f64| {
        for piece in 0..pieces {
            let a = from.lerp(to, piece as f64 / pieces as f64);
            let b = from.lerp(to, (piece + 1) as f64 / pieces as f64);
            let (pa, pb) = (project(a), project(b));
            drawn.push(Drawn::line(
                0.5 * (pa.depth + pb.depth) - bias,
                [pa.x, pa.y],
                [pb.x, pb.y],
                color,
                width,
            ));
        }
    };
    for (axis, color) in [
        (DVec3::X, X_COLOR),
        (DVec3::Y, Y_COLOR),
        (DVec3::Z, Z_COLOR),
    ] {
        line(DVec3::ZERO, turn(axis * 1.7), color, 3.0, 12, 2e-3);
    }
    let a = rotation_axis.normalize_or_zero();
    line(-a * 2.2, a * 2.2, ROTATION_AXIS_COLOR, 2.0, 16, 1e-3);

    for (axis, color, text) in [
        (DVec3::X, X_COLOR, "x"),
        (DVec3::Y, Y_COLOR, "y"),
        (DVec3::Z, Z_COLOR, "z"),
    ] {
        let p = project(turn(axis * 1.95));
        drawn.push(label(p.depth - 5e-3, [p.x, p.y], text, color));
    }

    sort_far_to_near(&mut drawn);
    Ok(drawn)
}

/// `Err` for a viewport that cannot be drawn on (non-finite or not positive).
pub fn check_viewport(width: f64, height: f64, pixel_ratio: f64) -> MathResult<()> {
    for (what, value) in [
        ("the canvas width", width),
        ("the canvas height", height),
        ("the pixel ratio", pixel_ratio),
    ] {
        if finite(what, value)? <= 0.0 {
            return Err(MathError::NotPositive {
                what: what.to_string(),
            });
        }
    }
    Ok(())
}
