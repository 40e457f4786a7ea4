//! Conventions (`conventions`): the same rotation written the ways libraries write it.
//!
//! - The lecture's `R_q` for column vectors (`v' = R_q v`, as glam does) next to its transpose
//!   for a row-vector library (`v' = v R_q^T`, as the lecture's course library does): both give
//!   the same `v'`.
//! - Right-handedness as a picture: the x, y, z axes (x right, y up, z towards the viewer at the
//!   default camera), the rotation axis with a curled arrow for the direction of a positive
//!   angle (counter-clockwise when the axis points at you), and a vector `v` with its image `v'`.
//!
//! The component order (w, x, y, z) or (x, y, z, w) and the angle unit are display settings of
//! the page; here everything is in the core's conventions: (w, x, y, z) and radians.
//! Pure math: no web types, so all of it is tested natively. The state is kept as given
//! ([`ConventionsState`]: the axis as typed); the unit axis is derived when read.

use glam::{DMat4, DQuat, DVec3};

use crate::error::{finite, MathError, MathResult};
use crate::matrix::{to_row_major, to_rows, transform_point};
use crate::picture::Viewport;
use crate::picture::{sort_far_to_near, Align, Drawn, Paint, Rgb, Shape, BACKGROUND};
use crate::quaternion::{components, rotate_vector, IDENTITY};
use crate::record::Refusal;
use crate::rotation::{
    axis_direction, rotation_axis, rotation_quaternion, row_vector_rotation_quaternion,
};
use crate::scene::{
    label, lighten, shaded, Camera, ROTATION_AXIS_COLOR, X_COLOR, Y_COLOR, Z_COLOR,
};

/// The colour of the vector `v` (near white).
pub const V_COLOR: Rgb = [235, 240, 250];
/// The colour of the image `v'` (violet, apart from the axis colours).
pub const V_IMAGE_COLOR: Rgb = [205, 120, 255];
/// The colour of the curled arrow of a positive angle (the rotation axis colour).
pub const CURL_COLOR: Rgb = ROTATION_AXIS_COLOR;

/// Length of the drawn positive half of each coordinate axis, in world units.
pub const AXIS_LENGTH: f64 = 1.6;
/// Where the curled arrow sits along the rotation axis, in world units from the origin.
pub const CURL_CENTRE: f64 = 1.25;
/// Radius of the curled arrow, in world units.
pub const CURL_RADIUS: f64 = 0.36;
/// How far the curled arrow turns, radians (300 degrees: open, so its direction reads at once).
pub const CURL_SWEEP: f64 = 5.0 * std::f64::consts::PI / 3.0;
/// How far below the centre of the canvas the origin is drawn, as a fraction of the shorter
/// side.
pub const ORIGIN_DROP: f64 = 0.06;
/// Depth biases (world units, nearer at equal depth). Lines are sorted in pieces of different
/// lengths, so a line along another (the rotation axis along a coordinate axis, `v` along
/// either) needs a bias larger than a piece to stay on top along its whole length. There are
/// no faces here, so the bias never hides anything that should show.
const BIAS_AXIS: f64 = 0.12;
const BIAS_PATH: f64 = 0.15;
const BIAS_VECTOR: f64 = 0.2;
const BIAS_LABEL: f64 = 0.6;
/// Vectors are drawn with a length in this range (longer or shorter ones are scaled to fit).
pub const DRAWN_LENGTH: (f64, f64) = (0.5, 1.7);

/// A row vector times a matrix, as a row-vector library computes it: `v' = v M` with `v`
/// extended to `(x, y, z, 1)`, so `v'_c = x M[0][c] + y M[1][c] + z M[2][c] + M[3][c]`
/// (entries as printed, row then column).
///
/// For a rotation the last row is `0 0 0 1` and adds nothing. `v M^T` equals `M v`.
/// Example: the row-vector matrix of 90 degrees about z has first row `(0, 1, 0, 0)`, so
/// `(1, 0, 0) M = (0, 1, 0)`.
pub fn row_vector_times(v: DVec3, m: DMat4) -> DVec3 {
    let r = to_rows(m);
    let column = |c: usize| v.x * r[0][c] + v.y * r[1][c] + v.z * r[2][c] + r[3][c];
    DVec3::new(column(0), column(1), column(2))
}

/// A matrix times a column vector, as the lecture (and glam) computes it: `v' = M v` with `v`
/// extended to `(x, y, z, 1)` (no division by the fourth component).
pub fn column_vector_times(m: DMat4, v: DVec3) -> DVec3 {
    DVec3::from_array(transform_point(m, v.x, v.y, v.z))
}

/// The points of the curled arrow that shows a positive angle about the unit axis `axis`: a
/// circle of radius [`CURL_RADIUS`] around the point `CURL_CENTRE * axis`, in the plane
/// perpendicular to the axis, from angle 0 to [`CURL_SWEEP`] (so the last point is where the
/// arrowhead goes). Each point is the start point turned by the core's axis-angle quaternion,
/// so the curl turns exactly as a positive angle does: counter-clockwise when the axis points
/// at the viewer (right-handed). `samples` >= 2 points; a zero axis gives
/// [`MathError::ZeroAxis`].
pub fn positive_curl(axis: DVec3, samples: usize) -> MathResult<Vec<DVec3>> {
    let a = axis_direction(axis)?;
    let (start, _) = a.any_orthonormal_pair();
    let centre = a * CURL_CENTRE;
    let samples = samples.max(2);
    (0..samples)
        .map(|i| {
            let t = CURL_SWEEP * i as f64 / (samples - 1) as f64;
            Ok(centre + rotate_vector(rotation_axis(a, t)?, start * CURL_RADIUS)?)
        })
        .collect()
}

/// The default camera of this scene: x to the right, y up, z towards the viewer (turned a
/// little so that z does not point straight out of the screen).
pub fn default_camera() -> Camera {
    Camera {
        yaw: 0.5,
        pitch: 0.32,
        distance: 5.1,
        fov: 0.75,
    }
}

/// The scene's state: a rotation (the axis as given, its unit direction, and the angle in
/// radians), a vector `v`, and the camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConventionsScene {
    axis_given: DVec3,
    axis: DVec3,
    angle: f64,
    vector: DVec3,
    /// The orbiting camera (drag to orbit).
    pub camera: Camera,
}

impl Default for ConventionsScene {
    /// 60 degrees about (1, 2, 2) (unit (1, 2, 2) / 3), and `v = (1, 0, 0)`: a rotation whose
    /// matrix is not symmetric, so `R_q` and its transpose visibly differ.
    fn default() -> ConventionsScene {
        ConventionsScene {
            axis_given: DVec3::new(1.0, 2.0, 2.0),
            axis: DVec3::new(1.0, 2.0, 2.0) / 3.0,
            angle: std::f64::consts::FRAC_PI_3,
            vector: DVec3::X,
            camera: default_camera(),
        }
    }
}

impl ConventionsScene {
    /// Sets the rotation axis (any nonzero length; kept as given, used normalized). On error
    /// the old axis stays. Singular input: the zero axis gives [`MathError::ZeroAxis`].
    pub fn set_axis(&mut self, axis: DVec3) -> MathResult<()> {
        self.axis = axis_direction(axis)?;
        self.axis_given = axis;
        Ok(())
    }

    /// The axis as given (any nonzero length).
    pub fn axis_given(&self) -> DVec3 {
        self.axis_given
    }

    /// The unit rotation axis.
    pub fn axis(&self) -> DVec3 {
        self.axis
    }

    /// Sets the rotation angle, radians (any finite value; a positive angle turns
    /// counter-clockwise seen from the tip of the axis). On error the old angle stays.
    pub fn set_angle(&mut self, radians: f64) -> MathResult<()> {
        self.angle = finite("the angle", radians)?;
        Ok(())
    }

    /// The rotation angle, radians, as set (not reduced: `theta + 2 pi` gives `-q`).
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// Sets the vector `v`. On error (NaN, infinity, or so large that `v'` overflows) the old
    /// vector stays.
    pub fn set_vector(&mut self, v: DVec3) -> MathResult<()> {
        finite("v x", v.x)?;
        finite("v y", v.y)?;
        finite("v z", v.z)?;
        let trial = ConventionsScene { vector: v, ..*self };
        let images = [
            trial.column_image(),
            trial.row_image(),
            trial.quaternion_image(),
        ];
        if !images.iter().all(|p| p.is_finite()) {
            return Err(MathError::NotFinite {
                what: "v' (v is too large)".to_string(),
            });
        }
        self.vector = v;
        Ok(())
    }

    /// The vector `v`.
    pub fn vector(&self) -> DVec3 {
        self.vector
    }

    /// The rotation quaternion `q = (cos(theta/2), a sin(theta/2))`, in the core's (w, x, y, z).
    pub fn quaternion(&self) -> DQuat {
        rotation_axis(self.axis, self.angle).unwrap_or(IDENTITY)
    }

    /// The lecture's `R_q`, for column vectors (`v' = R_q v`).
    pub fn column_matrix(&self) -> DMat4 {
        rotation_quaternion(self.quaternion()).unwrap_or(DMat4::IDENTITY)
    }

    /// `R_q^T`, the matrix a row-vector library uses (`v' = v R_q^T`), from the core's
    /// `row_vector_rotation_quaternion`.
    pub fn row_matrix(&self) -> DMat4 {
        row_vector_rotation_quaternion(self.quaternion()).unwrap_or(DMat4::IDENTITY)
    }

    /// `v' = R_q v`: the matrix on the left of the column vector.
    pub fn column_image(&self) -> DVec3 {
        column_vector_times(self.column_matrix(), self.vector)
    }

    /// `v' = v R_q^T`: the row vector on the left of the transposed matrix.
    pub fn row_image(&self) -> DVec3 {
        row_vector_times(self.vector, self.row_matrix())
    }

    /// `v' = q v q^-1`, the quaternion's own way (a third route to the same point).
    pub fn quaternion_image(&self) -> DVec3 {
        rotate_vector(self.quaternion(), self.vector).unwrap_or(self.vector)
    }

    /// The largest component of `|R_q v - v R_q^T|`: 0 up to rounding, since the two
    /// conventions describe the same rotation.
    pub fn difference(&self) -> f64 {
        (self.column_image() - self.row_image()).abs().max_element()
    }

    /// The factor `v` and `v'` are drawn at, so that they fit the picture: 1 for lengths within
    /// [`DRAWN_LENGTH`], otherwise the factor that brings the length to the nearer end
    /// (1 for `v = 0`).
    pub fn drawn_scale(&self) -> f64 {
        let length = self.vector.length();
        if length == 0.0 || !length.is_finite() {
            return 1.0;
        }
        length.clamp(DRAWN_LENGTH.0, DRAWN_LENGTH.1) / length
    }

    /// The primitives of one frame on a `width` x `height` viewport (CSS pixels), sorted far to
    /// near: the coordinate axes (positive halves solid with arrowheads and labels, negative
    /// halves dashed), the rotation axis, the curled arrow of a positive angle, `v`, `v'` and
    /// the dashed path from one to the other, and a caption. `emphasis` (1 normally, larger in
    /// lecture-hall mode) scales the arrowheads and the caption spacing; the renderer scales
    /// line widths and text sizes itself.
    pub fn frame(&self, width: f64, height: f64, emphasis: f64) -> Vec<Drawn> {
        let camera = self.camera;
        let mut picture = Picture {
            camera,
            width,
            height,
            arrow: 11.0 * emphasis,
            drawn: Vec::new(),
        };

        for (e, color, text) in [
            (DVec3::X, X_COLOR, "x"),
            (DVec3::Y, Y_COLOR, "y"),
            (DVec3::Z, Z_COLOR, "z"),
        ] {
            picture.dashed(&[-e, DVec3::ZERO], shaded(color, 0.7), 1.5);
            picture.arrow(DVec3::ZERO, e * AXIS_LENGTH, color, 3.0, 2e-3);
            let p = picture.project(e * (AXIS_LENGTH + 0.25));
            picture
                .drawn
                .push(label(p.depth - BIAS_LABEL, [p.x, p.y], text, color));
        }

        // The rotation axis: through the origin, its positive direction with an arrowhead.
        let a = self.axis;
        picture.dashed(
            &[-a * 1.9, DVec3::ZERO],
            shaded(ROTATION_AXIS_COLOR, 0.75),
            1.5,
        );
        picture.arrow(DVec3::ZERO, a * 1.95, ROTATION_AXIS_COLOR, 2.0, BIAS_AXIS);
        let tip = picture.project(a * 2.18);
        picture.drawn.push(label(
            tip.depth - BIAS_LABEL,
            [tip.x, tip.y],
            "a",
            ROTATION_AXIS_COLOR,
        ));

        // The curled arrow of a positive angle, with "+θ" beside it.
        if let Ok(curl) = positive_curl(a, 40) {
            picture.curve(&curl, CURL_COLOR, 2.5, true, BIAS_AXIS, false);
            // Beside the curl where it is farthest from the axis on screen, so the label stays
            // clear of the axis even when the curl is seen edge-on.
            let (o, tip) = (picture.project(DVec3::ZERO), picture.project(a * 2.0));
            let (ax, ay) = (tip.x - o.x, tip.y - o.y);
            let along = ax.hypot(ay).max(1e-9);
            // Signed distance from the axis on screen; the widest point on each side.
            let off_axis =
                |p: &crate::scene::Projected| ((p.x - o.x) * ay - (p.y - o.y) * ax) / along;
            let screen: Vec<_> = curl.iter().map(|c| picture.project(*c)).collect();
            let widest = |side: f64| {
                screen.iter().copied().fold(screen[0], |best, p| {
                    if side * off_axis(&p) > side * off_axis(&best) {
                        p
                    } else {
                        best
                    }
                })
            };
            // Of the two sides, the one farther from the tips of v and v'.
            let tips = [
                picture.project(self.vector * self.drawn_scale()),
                picture.project(self.column_image() * self.drawn_scale()),
            ];
            let clearance = |p: &crate::scene::Projected| {
                tips.iter()
                    .map(|t| (t.x - p.x).hypot(t.y - p.y))
                    .fold(f64::INFINITY, f64::min)
            };
            let (left, right) = (widest(-1.0), widest(1.0));
            let widest = if clearance(&left) > clearance(&right) {
                left
            } else {
                right
            };
            let centre = picture.project(a * CURL_CENTRE);
            let (dx, dy) = (widest.x - centre.x, widest.y - centre.y);
            let d = dx.hypot(dy).max(1e-9);
            let gap = 16.0 * emphasis;
            let p = crate::scene::Projected {
                x: widest.x + dx / d * gap,
                y: widest.y + dy / d * gap,
                depth: widest.depth,
            };
            let mut text = Drawn::text(
                p.depth - BIAS_LABEL,
                [p.x, p.y],
                "+θ",
                17.0,
                lighten(CURL_COLOR, 0.3),
                Align::Center,
            );
            text.paint = text.paint.with_stroke(BACKGROUND, 1.0, 4.0);
            picture.drawn.push(text);
        }

        // v, v' and the turn from one to the other (the path of v under angles 0 to theta).
        let scale = self.drawn_scale();
        let v = self.vector * scale;
        let image = self.column_image() * scale;
        let turns = self.angle.abs() / std::f64::consts::TAU;
        let samples = ((turns * 96.0).ceil() as usize).clamp(2, 480);
        // From 4 % to 94 % of the turn, so the dots and the arrowhead of v' stay clear.
        let path: Vec<DVec3> = (0..samples)
            .map(|i| {
                let t = self.angle * (0.04 + 0.9 * i as f64 / (samples - 1) as f64);
                rotation_axis(a, t)
                    .and_then(|q| rotate_vector(q, v))
                    .unwrap_or(v)
            })
            .collect();
        let moved = (image - v).length() > 1e-3 * v.length().max(1e-9);
        if v.length() > 0.0 {
            if moved {
                picture.curve(
                    &path,
                    lighten(V_IMAGE_COLOR, 0.2),
                    1.6,
                    true,
                    BIAS_PATH,
                    true,
                );
            }
            picture.arrow(DVec3::ZERO, v, V_COLOR, 3.0, BIAS_VECTOR);
            picture.arrow(DVec3::ZERO, image, V_IMAGE_COLOR, 3.0, BIAS_VECTOR + 0.02);
        }
        for (p, color) in [(v, V_COLOR), (image, V_IMAGE_COLOR)] {
            let s = picture.project(p);
            picture.drawn.push(Drawn::dot(
                s.depth - BIAS_VECTOR - 0.05,
                [s.x, s.y],
                4.0 * emphasis,
                color,
            ));
        }
        let (sv, si) = (picture.project(v), picture.project(image));
        let apart = (sv.x - si.x).hypot(sv.y - si.y) > 24.0 * emphasis;
        if apart {
            picture.tip_label(v, "v", V_COLOR);
            picture.tip_label(image, "v′", V_IMAGE_COLOR);
        } else {
            picture.tip_label(v, "v = v′", V_COLOR);
        }

        // The caption: handedness, and the scale of v when it is not drawn at its true length.
        let line = 20.0 * emphasis;
        let mut caption = vec!["right-handed: x × y = z".to_string()];
        if (scale - 1.0).abs() > 1e-12 {
            caption.push(format!(
                "v and v′ drawn at ×{} to fit",
                crate::decimal::fixed(scale, 3)
            ));
        }
        for (i, text) in caption.into_iter().enumerate() {
            let d = Drawn {
                depth: -1.0,
                shape: Shape::Text {
                    at: [12.0 * emphasis, 16.0 * emphasis + line * i as f64],
                    text,
                    size: 14.0,
                    align: Align::Left,
                    bold: false,
                },
                paint: Paint::fill([200, 208, 224], 1.0),
            };
            picture.drawn.push(d);
        }

        let mut drawn = picture.drawn;
        sort_far_to_near(&mut drawn);
        drawn
    }
}

/// Collects the primitives of one frame: 3D lines cut into pieces that sort on their own,
/// arrowheads, labels.
struct Picture {
    camera: Camera,
    width: f64,
    height: f64,
    /// Arrowhead length, pixels.
    arrow: f64,
    drawn: Vec<Drawn>,
}

crate::record! {
    /// The conventions scene's state as given: the link's parameters (README, "Links"). The
    /// component order, the angle unit and the decimals are the page's settings, not state.
    pub struct ConventionsState, patch ConventionsPatch {
        /// The rotation axis as typed, x, y, z (any nonzero length; used normalized).
        axis: [f64; 3] => "axis",
        /// The rotation angle, radians, as given (`theta + 2 pi` gives `-q`).
        angle: f64 => "angle",
        /// The vector `v` that is rotated.
        vector: [f64; 3] => "vector",
        /// The camera's yaw and pitch, radians.
        camera: [f64; 2] => "camera",
    }
}

crate::record! {
    /// Every number the conventions scene shows.
    pub struct ConventionsReadouts {
        /// `q = (cos(theta/2), a sin(theta/2))`, `[w, x, y, z]`.
        q: [f64; 4] => "q",
        /// The angle theta, radians.
        angle: f64 => "angle",
        /// The unit axis `a`.
        axis: [f64; 3] => "axis",
        /// The vector `v`.
        vector: [f64; 3] => "vector",
        /// `v' = R_q v` (column vectors).
        column_image: [f64; 3] => "columnImage",
        /// `v' = v R_q^T` (row vectors).
        row_image: [f64; 3] => "rowImage",
        /// `v' = q v q^-1`.
        quaternion_image: [f64; 3] => "quaternionImage",
        /// The lecture's `R_q`, 16 numbers row by row.
        column_matrix: [f64; 16] => "columnMatrix",
        /// `R_q^T`, a row-vector library's matrix, 16 numbers row by row.
        row_matrix: [f64; 16] => "rowMatrix",
        /// The largest component of `|R_q v - v R_q^T|` (0 up to rounding).
        difference: f64 => "difference",
        /// The factor `v` and `v'` are drawn at to fit the picture.
        drawn_scale: f64 => "drawnScale",
    }
}

impl crate::scenes::Scene for ConventionsScene {
    type State = ConventionsState;
    type Patch = ConventionsPatch;
    type Readouts = ConventionsReadouts;

    fn state(&self) -> ConventionsState {
        ConventionsState {
            axis: self.axis_given.to_array(),
            angle: self.angle,
            vector: self.vector.to_array(),
            camera: self.camera.orbit_angles(),
        }
    }

    fn set_state(&mut self, p: ConventionsPatch) -> Vec<Refusal> {
        let mut r = crate::scenes::Refusals::default();
        if let Some(v) = p.axis {
            r.check("axis", self.set_axis(DVec3::from_array(v)));
        }
        if let Some(a) = p.angle {
            r.check("angle", self.set_angle(a));
        }
        if let Some(v) = p.vector {
            r.check("vector", self.set_vector(DVec3::from_array(v)));
        }
        if let Some([yaw, pitch]) = p.camera {
            r.check("camera", self.camera.set_orbit(yaw, pitch));
        }
        r.into_vec()
    }

    fn readouts(&self) -> ConventionsReadouts {
        ConventionsReadouts {
            q: components(self.quaternion()),
            angle: self.angle,
            axis: self.axis.to_array(),
            vector: self.vector.to_array(),
            column_image: self.column_image().to_array(),
            row_image: self.row_image().to_array(),
            quaternion_image: self.quaternion_image().to_array(),
            column_matrix: to_row_major(self.column_matrix()),
            row_matrix: to_row_major(self.row_matrix()),
            difference: self.difference(),
            drawn_scale: self.drawn_scale(),
        }
    }

    fn frame(&self, view: &Viewport) -> MathResult<Vec<Drawn>> {
        crate::scene::check_viewport(view.width, view.height, 1.0)?;
        Ok(ConventionsScene::frame(
            self,
            view.width,
            view.height,
            view.emphasis,
        ))
    }

    fn camera_mut(&mut self) -> Option<&mut Camera> {
        Some(&mut self.camera)
    }
}

impl Picture {
    /// The camera's projection, moved down by [`ORIGIN_DROP`] of the shorter side: the
    /// picture reaches higher above the origin (y, the axis labels) than below it.
    fn project(&self, p: DVec3) -> crate::scene::Projected {
        let mut s = self.camera.project(p, self.width, self.height);
        s.y += ORIGIN_DROP * self.width.min(self.height);
        s
    }

    /// A solid 3D polyline, each segment its own primitive (so it sorts against the others);
    /// with `head`, an arrowhead at the last point. `bias` brings it nearer at equal depth.
    fn curve(
        &mut self,
        points: &[DVec3],
        color: Rgb,
        width: f64,
        head: bool,
        bias: f64,
        dashed: bool,
    ) {
        let screen: Vec<_> = points.iter().map(|p| self.project(*p)).collect();
        if dashed {
            // One primitive, so the dash pattern runs along the whole curve.
            let depth = screen.iter().map(|p| p.depth).sum::<f64>() / screen.len().max(1) as f64;
            let mut paint = Paint::stroke(color, width).dashed();
            paint.stroke = paint.stroke.map(|(c, _, w)| (c, 0.9, w));
            self.drawn.push(Drawn {
                depth: depth - bias,
                shape: Shape::Polyline {
                    points: screen.iter().map(|p| [p.x, p.y]).collect(),
                },
                paint,
            });
        } else {
            for pair in screen.windows(2) {
                self.drawn.push(Drawn::line(
                    0.5 * (pair[0].depth + pair[1].depth) - bias,
                    [pair[0].x, pair[0].y],
                    [pair[1].x, pair[1].y],
                    color,
                    width,
                ));
            }
        }
        if head && screen.len() >= 2 {
            // Aim along the last stretch that is at least a few pixels long on screen.
            let tip = screen[screen.len() - 1];
            let from = screen
                .iter()
                .rev()
                .find(|p| (p.x - tip.x).hypot(p.y - tip.y) > 4.0)
                .copied();
            if let Some(from) = from {
                self.head(tip, from, color, bias);
            }
        }
    }

    /// A dashed 3D polyline drawn as one primitive.
    fn dashed(&mut self, points: &[DVec3], color: Rgb, width: f64) {
        let screen: Vec<_> = points.iter().map(|p| self.project(*p)).collect();
        let depth = screen.iter().map(|p| p.depth).sum::<f64>() / screen.len().max(1) as f64;
        self.drawn.push(Drawn {
            depth,
            shape: Shape::Polyline {
                points: screen.iter().map(|p| [p.x, p.y]).collect(),
            },
            paint: Paint::stroke(color, width).dashed(),
        });
    }

    /// A straight arrow from `from` to `to` (world), in 12 pieces, with an arrowhead.
    fn arrow(&mut self, from: DVec3, to: DVec3, color: Rgb, width: f64, bias: f64) {
        let points: Vec<DVec3> = (0..=12).map(|i| from.lerp(to, i as f64 / 12.0)).collect();
        self.curve(&points, color, width, true, bias, false);
    }

    /// A filled triangle with its point at `tip`, pointing away from `from` (screen points).
    fn head(
        &mut self,
        tip: crate::scene::Projected,
        from: crate::scene::Projected,
        color: Rgb,
        bias: f64,
    ) {
        let (dx, dy) = (tip.x - from.x, tip.y - from.y);
        let length = dx.hypot(dy);
        if length < 1e-9 {
            return;
        }
        let (ux, uy) = (dx / length, dy / length);
        let size = self.arrow;
        let base = [tip.x - ux * size, tip.y - uy * size];
        let half = 0.45 * size;
        self.drawn.push(Drawn {
            depth: tip.depth - bias - 1e-4,
            shape: Shape::Polygon {
                points: vec![
                    [tip.x + ux * 0.3 * size, tip.y + uy * 0.3 * size],
                    [base[0] - uy * half, base[1] + ux * half],
                    [base[0] + uy * half, base[1] - ux * half],
                ],
            },
            paint: Paint::fill(color, 1.0),
        });
    }

    /// A label just beyond the tip of the arrow to `p` (on screen, away from the origin).
    fn tip_label(&mut self, p: DVec3, text: &str, color: Rgb) {
        let tip = self.project(p);
        let origin = self.project(DVec3::ZERO);
        let (dx, dy) = (tip.x - origin.x, tip.y - origin.y);
        let length = dx.hypot(dy);
        let (ux, uy) = if length > 1e-6 {
            (dx / length, dy / length)
        } else {
            (0.7, -0.7)
        };
        let offset = 2.2 * self.arrow;
        self.drawn.push(label(
            tip.depth - BIAS_LABEL,
            [tip.x + ux * offset, tip.y + uy * offset],
            text,
            color,
        ));
    }
}
