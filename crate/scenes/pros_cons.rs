//! The lecture's pros and cons of quaternions (`pros-cons`), as pure math:
//!
//! - **Memory**: 4 floats for any rotation, against 9 for a 3x3 rotation matrix and 16 for a 4x4
//!   one, read off the real glam types with `std::mem::size_of` (f32 and f64), with Euler
//!   angles (3 floats) for comparison.
//! - **Drift**: `N` small rotations composed in f32 with glam's `Quat` and `Mat3` (and in f64
//!   with the core's Hamilton product as a reference), with and without renormalizing every `k`
//!   steps (`q / |q|`, Gram-Schmidt for the matrix). The errors `||q| - 1|` and
//!   `max |R R^T - I|` are recorded at about 100 log-spaced steps, once per change of the
//!   experiment, and plotted on log-log axes.
//! - **Readability**: a quaternion's four numbers next to their decoding, the axis and angle of
//!   `q = (cos(theta/2), v sin(theta/2))` and the Euler angles ZYX.
//!
//! Conventions: components (w, x, y, z); radians; column vectors; right-handed; `pq` applies
//! `q` first. Errors are measured in f64 from the f32 numbers, so the measurement adds no
//! rounding of its own.

use std::mem::size_of;

use glam::{DMat3, DQuat, DVec3, Mat3, Mat4, Quat, Vec3};

use crate::error::{finite, MathError, MathResult};
use crate::euler::{from_euler, to_euler, EulerOrder};
use crate::picture::{sort_far_to_near, Align, Drawn, Paint, Rgb, Shape, BACKGROUND};
use crate::quaternion::{
    components, conjugate, hamilton_product, neg, norm, normalize, quaternion, IDENTITY,
};
use crate::rotation::{axis_direction, rotation_axis, rotation_quaternion, to_axis_angle};
use crate::scene::{lighten, spinner_frame, Camera};

// ---------------------------------------------------------------------------------------------
// Memory
// ---------------------------------------------------------------------------------------------

/// One way to store a rotation, with its size measured on the real glam types of this target.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MemoryRow {
    /// What is stored, in the lecture's words.
    pub name: &'static str,
    /// The glam types measured, f32 and f64.
    pub types: &'static str,
    /// Numbers stored: `size_of::<T>() / size_of::<f32>()`.
    pub floats: usize,
    /// `size_of` the f32 type, in bytes.
    pub bytes_f32: usize,
    /// `size_of` the f64 type, in bytes.
    pub bytes_f64: usize,
}

/// The memory table: Euler angles (`Vec3`, 3 floats), a quaternion (`Quat`, 4), a 3x3 rotation
/// matrix (`Mat3`, 9) and a 4x4 transform (`Mat4`, 16), with their f64 versions (`DVec3`,
/// `DQuat`, `DMat3`, `DMat4`). Sizes come from `std::mem::size_of`, so they are what this build
/// really uses.
pub fn memory_table() -> [MemoryRow; 4] {
    fn row<T32, T64>(name: &'static str, types: &'static str) -> MemoryRow {
        MemoryRow {
            name,
            types,
            floats: size_of::<T32>() / size_of::<f32>(),
            bytes_f32: size_of::<T32>(),
            bytes_f64: size_of::<T64>(),
        }
    }
    [
        row::<Vec3, DVec3>("Euler angles", "Vec3 / DVec3"),
        row::<Quat, DQuat>("quaternion", "Quat / DQuat"),
        row::<Mat3, DMat3>("3x3 matrix", "Mat3 / DMat3"),
        row::<Mat4, glam::DMat4>("4x4 matrix", "Mat4 / DMat4"),
    ]
}

// ---------------------------------------------------------------------------------------------
// Drift
// ---------------------------------------------------------------------------------------------

/// The largest number of steps one experiment may compose (1e6), so it stays fast.
pub const MAX_STEPS: u32 = 1_000_000;
/// How many log-spaced steps are recorded (at most; repeats at small steps are dropped).
pub const SAMPLES: usize = 100;

/// The drift experiment: compose `steps` rotations by `step_angle` radians about `axis`, and
/// renormalize the second copy every `interval` steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriftSettings {
    /// `N`, from 1 to [`MAX_STEPS`].
    pub steps: u32,
    /// The small rotation's angle, radians (any finite value).
    pub step_angle: f64,
    /// The small rotation's axis (any nonzero length; normalized).
    pub axis: DVec3,
    /// `k`: renormalize every `k` steps (at least 1).
    pub interval: u32,
}

impl Default for DriftSettings {
    fn default() -> DriftSettings {
        DriftSettings {
            steps: 100_000,
            step_angle: 0.01,
            axis: DVec3::new(1.0, 2.0, 3.0),
            interval: 1,
        }
    }
}

impl DriftSettings {
    /// Checks every input; the unit axis on success.
    ///
    /// Errors: a zero axis gives [`MathError::ZeroAxis`]; NaN or infinity gives
    /// [`MathError::NotFinite`]; `steps = 0` or `interval = 0` gives [`MathError::NotPositive`].
    /// (`steps` above [`MAX_STEPS`] is refused by the scene class, which says so.)
    pub fn check(&self) -> MathResult<DVec3> {
        let axis = axis_direction(self.axis)?;
        finite("the step angle", self.step_angle)?;
        if self.steps == 0 {
            return Err(MathError::NotPositive {
                what: "the number of steps N".to_string(),
            });
        }
        if self.interval == 0 {
            return Err(MathError::NotPositive {
                what: "the renormalizing interval k".to_string(),
            });
        }
        Ok(axis)
    }
}

/// Plain composition, and composition renormalized every `k` steps.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pair {
    pub raw: f64,
    pub renormalized: f64,
}

impl Pair {
    /// The raw value, or the renormalized one.
    pub fn pick(&self, renormalized: bool) -> f64 {
        if renormalized {
            self.renormalized
        } else {
            self.raw
        }
    }
}

/// The errors after `step` steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriftSample {
    /// How many rotations have been composed (1 to N).
    pub step: u32,
    /// f32 `Quat`: `||q| - 1|`.
    pub quaternion: Pair,
    /// f32 `Mat3`: `max |R R^T - I|` over the nine entries.
    pub matrix: Pair,
    /// f64 quaternion (the core's Hamilton product), never renormalized: `||q| - 1|`.
    pub reference: f64,
    /// The f32 quaternion's angle away from the exact rotation by `step * step_angle`, radians.
    pub quaternion_angle: Pair,
    /// The f32 matrix's angle away from the exact rotation, radians.
    pub matrix_angle: Pair,
}

/// The recorded experiment (computed once per change of [`DriftSettings`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DriftSeries {
    pub settings: DriftSettings,
    /// Log-spaced from step 1 to step N, increasing.
    pub samples: Vec<DriftSample>,
}

impl DriftSeries {
    /// The last sample, at step N.
    pub fn last(&self) -> Option<&DriftSample> {
        self.samples.last()
    }
}

/// About [`SAMPLES`] steps from 1 to `n`, evenly spaced on a log scale (`round(n^(i/99))`),
/// increasing, without repeats, always ending at `n`. `n = 0` gives no steps.
pub fn sample_steps(n: u32) -> Vec<u32> {
    let mut steps: Vec<u32> = Vec::with_capacity(SAMPLES);
    if n == 0 {
        return steps;
    }
    let top = (n as f64).ln();
    for i in 0..SAMPLES {
        let t = i as f64 / (SAMPLES - 1) as f64;
        let s = ((top * t).exp().round() as u32).clamp(1, n);
        if steps.last().is_none_or(|last| s > *last) {
            steps.push(s);
        }
    }
    if steps.last() != Some(&n) {
        steps.push(n);
    }
    steps
}

/// `||q| - 1|`, measured in f64.
pub fn norm_error(q: Quat) -> f64 {
    (norm(q.as_dquat()) - 1.0).abs()
}

/// `max |R R^T - I|` over the nine entries, measured in f64.
pub fn orthonormality_error(m: Mat3) -> f64 {
    let r = m.as_dmat3();
    let e = r * r.transpose() - DMat3::IDENTITY;
    e.to_cols_array().iter().fold(0.0, |a, v| a.max(v.abs()))
}

/// Gram-Schmidt in f32: the columns made orthonormal, in order (x, then y against x, then z
/// against both), so the matrix is a rotation again up to rounding.
pub fn gram_schmidt(m: Mat3) -> Mat3 {
    let x = m.x_axis.normalize();
    let y = (m.y_axis - x * x.dot(m.y_axis)).normalize();
    let z = (m.z_axis - x * x.dot(m.z_axis) - y * y.dot(m.z_axis)).normalize();
    Mat3::from_cols(x, y, z)
}

/// The angle between the rotation of `q` (normalized) and the exact rotation `exact`, radians in
/// [0, pi]: the angle of `exact* q`.
fn quaternion_angle_error(q: Quat, exact: DQuat) -> f64 {
    to_axis_angle(hamilton_product(conjugate(exact), q.as_dquat()))
        .map(|(_, angle)| angle)
        .unwrap_or(f64::NAN)
}

/// The angle of `E = exact^T R`, radians: `atan2(|axial part of (E - E^T)/2|, (tr E - 1)/2)`,
/// precise for small angles.
fn matrix_angle_error(m: Mat3, exact: DMat3) -> f64 {
    let e = exact.transpose() * m.as_dmat3();
    let axial = DVec3::new(
        e.y_axis.z - e.z_axis.y,
        e.z_axis.x - e.x_axis.z,
        e.x_axis.y - e.y_axis.x,
    ) * 0.5;
    let cos = (e.x_axis.x + e.y_axis.y + e.z_axis.z - 1.0) * 0.5;
    axial.length().atan2(cos)
}

/// Runs the experiment. Each step multiplies on the right, `q <- q s` and `R <- R S` (all steps
/// turn about one axis, so the order does not change the exact result `N * step_angle`). The
/// step `s = (cos(theta/2), v sin(theta/2))` and `S = R_s` are computed in f64 with the
/// lecture's formulas and rounded once to f32.
///
/// Errors: see [`DriftSettings::check`]; on error nothing is computed.
pub fn run_drift(settings: DriftSettings) -> MathResult<DriftSeries> {
    let axis = settings.check()?;
    let step64 = rotation_axis(axis, settings.step_angle)?;
    let step_matrix64 = DMat3::from_mat4(rotation_quaternion(step64)?);
    let (step32, step_matrix32) = (step64.as_quat(), step_matrix64.as_mat3());
    let k = settings.interval;
    let wanted = sample_steps(settings.steps);
    let mut samples = Vec::with_capacity(wanted.len());
    let (mut q_raw, mut q_fixed) = (Quat::IDENTITY, Quat::IDENTITY);
    let (mut m_raw, mut m_fixed) = (Mat3::IDENTITY, Mat3::IDENTITY);
    let mut reference = IDENTITY;
    let mut next = wanted.iter().copied().peekable();
    for step in 1..=settings.steps {
        q_raw *= step32;
        q_fixed *= step32;
        m_raw *= step_matrix32;
        m_fixed *= step_matrix32;
        if step % k == 0 {
            q_fixed = q_fixed.normalize();
            m_fixed = gram_schmidt(m_fixed);
        }
        reference = hamilton_product(reference, step64);
        if next.peek() == Some(&step) {
            next.next();
            let exact = rotation_axis(axis, step as f64 * settings.step_angle)?;
            let exact_matrix = DMat3::from_mat4(rotation_quaternion(exact)?);
            samples.push(DriftSample {
                step,
                quaternion: Pair {
                    raw: norm_error(q_raw),
                    renormalized: norm_error(q_fixed),
                },
                matrix: Pair {
                    raw: orthonormality_error(m_raw),
                    renormalized: orthonormality_error(m_fixed),
                },
                reference: (norm(reference) - 1.0).abs(),
                quaternion_angle: Pair {
                    raw: quaternion_angle_error(q_raw, exact),
                    renormalized: quaternion_angle_error(q_fixed, exact),
                },
                matrix_angle: Pair {
                    raw: matrix_angle_error(m_raw, exact_matrix),
                    renormalized: matrix_angle_error(m_fixed, exact_matrix),
                },
            });
        }
    }
    Ok(DriftSeries { settings, samples })
}

// ---------------------------------------------------------------------------------------------
// Readability
// ---------------------------------------------------------------------------------------------

/// The Euler order of the readability panel: ZYX intrinsic (yaw about z, pitch about the turned
/// y, roll about the twice-turned x), `q = q_z(yaw) q_y(pitch) q_x(roll)`.
pub const READING_ORDER: EulerOrder = EulerOrder {
    axes: [2, 1, 0],
    extrinsic: false,
};

/// A quaternion and what it means: its axis and angle and its Euler angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reading {
    /// The four numbers as given (not normalized).
    pub q: DQuat,
    /// `|q|`.
    pub norm: f64,
    /// `q / |q|`, the unit quaternion whose numbers the formula shows.
    pub unit: DQuat,
    /// The unit rotation axis of `q / |q|` (`(1, 0, 0)` for the identity).
    pub axis: DVec3,
    /// The rotation angle, radians in [0, pi].
    pub angle: f64,
    /// `cos(theta/2)` and `sin(theta/2)` of that angle: `q / |q| = +-(cos, axis sin)`.
    pub half_cos_sin: [f64; 2],
    /// The ZYX Euler angles (yaw, pitch, roll), radians.
    pub euler: [f64; 3],
    /// Whether the pitch is +-90 degrees, so only yaw - roll (or yaw + roll) is determined.
    pub gimbal_lock: bool,
}

/// Decodes `q`: `q / |q| = (cos(theta/2), a sin(theta/2))` up to sign, and the ZYX Euler angles.
///
/// Errors: the zero quaternion gives [`MathError::ZeroQuaternion`]; NaN or infinity gives
/// [`MathError::NotFinite`].
/// Example: `(0.7071, 0.7071, 0, 0)` reads as the axis `(1, 0, 0)`, the angle `pi/2`, and the
/// Euler angles `(0, 0, pi/2)` (a pure roll).
pub fn read_quaternion(q: DQuat) -> MathResult<Reading> {
    crate::quaternion::check_finite("the quaternion", q)?;
    let (axis, angle) = to_axis_angle(q)?;
    let euler = to_euler(q, READING_ORDER)?;
    let (s, c) = (angle / 2.0).sin_cos();
    Ok(Reading {
        q,
        norm: norm(q),
        unit: normalize(q)?,
        axis,
        angle,
        half_cos_sin: [c, s],
        euler: euler.angles,
        gimbal_lock: euler.gimbal_lock,
    })
}

/// A uniformly random unit quaternion from `seed` (Shoemake's method on a SplitMix64 stream),
/// the same on every target.
pub fn random_quaternion(seed: u32) -> DQuat {
    let mut state = u64::from(seed).wrapping_mul(0x2545_F491_4F6C_DD1D);
    let mut next = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let (u1, u2, u3) = (next(), next(), next());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    quaternion(
        b * (tau * u3).cos(),
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
    )
}

// ---------------------------------------------------------------------------------------------
// The scene
// ---------------------------------------------------------------------------------------------

/// The scene's state: the drift experiment (cached), whether the renormalized curves are shown,
/// the quaternion being read and the camera of its picture.
#[derive(Debug, Clone, PartialEq)]
pub struct ProsConsScene {
    series: DriftSeries,
    renormalize: bool,
    reading: Reading,
    /// The seed of the last "Random q" (0: none yet).
    seed: u32,
    /// The camera of the small cube picture (drag to orbit).
    pub camera: Camera,
}

impl Default for ProsConsScene {
    fn default() -> ProsConsScene {
        ProsConsScene::new()
    }
}

/// The quaternion shown first: 90 degrees about x.
fn first_reading() -> Reading {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    Reading {
        q: quaternion(h, h, 0.0, 0.0),
        norm: 1.0,
        unit: quaternion(h, h, 0.0, 0.0),
        axis: DVec3::X,
        angle: std::f64::consts::FRAC_PI_2,
        half_cos_sin: [h, h],
        euler: [0.0, 0.0, std::f64::consts::FRAC_PI_2],
        gimbal_lock: false,
    }
}

impl ProsConsScene {
    /// The default experiment (1e5 steps of 0.01 rad about (1, 2, 3), renormalizing off,
    /// k = 1) and the quaternion of 90 degrees about x.
    pub fn new() -> ProsConsScene {
        let settings = DriftSettings::default();
        let series = run_drift(settings).unwrap_or(DriftSeries {
            settings,
            samples: Vec::new(),
        });
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let reading =
            read_quaternion(quaternion(h, h, 0.0, 0.0)).unwrap_or_else(|_| first_reading());
        ProsConsScene {
            series,
            renormalize: false,
            reading,
            seed: 0,
            camera: Camera::default(),
        }
    }

    /// Reruns the experiment with `settings`. On error the last good series stays.
    pub fn set_drift(&mut self, settings: DriftSettings) -> MathResult<()> {
        if settings != self.series.settings {
            self.series = run_drift(settings)?;
        }
        Ok(())
    }

    /// The recorded experiment.
    pub fn series(&self) -> &DriftSeries {
        &self.series
    }

    /// Shows (and reads out) the renormalized curves, or only the plain ones.
    pub fn set_renormalize(&mut self, on: bool) {
        self.renormalize = on;
    }

    pub fn renormalize(&self) -> bool {
        self.renormalize
    }

    /// The final sample (step N); zeros if nothing was computed.
    pub fn last(&self) -> DriftSample {
        self.series.last().copied().unwrap_or(DriftSample {
            step: 0,
            quaternion: Pair::default(),
            matrix: Pair::default(),
            reference: 0.0,
            quaternion_angle: Pair::default(),
            matrix_angle: Pair::default(),
        })
    }

    /// Reads `q` (any nonzero length). On error the last good quaternion stays.
    pub fn set_quaternion(&mut self, q: DQuat) -> MathResult<()> {
        self.reading = read_quaternion(q)?;
        Ok(())
    }

    /// Reads the rotation by `angle` radians about `axis`. On error the last good one stays.
    pub fn set_axis_angle(&mut self, axis: DVec3, angle: f64) -> MathResult<()> {
        self.set_quaternion(rotation_axis(axis, angle)?)
    }

    /// Reads the rotation of the ZYX Euler angles (yaw, pitch, roll) in radians.
    pub fn set_euler(&mut self, yaw: f64, pitch: f64, roll: f64) -> MathResult<()> {
        self.set_quaternion(from_euler(READING_ORDER, yaw, pitch, roll)?)
    }

    /// Replaces `q` by `-q`: the same rotation with four different numbers.
    pub fn negate(&mut self) {
        let q = neg(self.reading.q);
        self.reading = read_quaternion(q).unwrap_or(self.reading);
    }

    /// The quaternion being read and its decoding.
    pub fn reading(&self) -> &Reading {
        &self.reading
    }

    /// The picture of one frame on a `width` x `height` canvas (CSS pixels) drawn with
    /// `emphasis` (the renderer scales text and lines by it; the layout here scales with it).
    pub fn frame(&self, width: f64, height: f64, emphasis: f64) -> Vec<Drawn> {
        let e = layout_emphasis(width, height, emphasis);
        let mut pen = Pen {
            e,
            drawn: Vec::with_capacity(1200),
        };
        let (w, h) = (width / e, height / e);
        let layout = Layout::new(w, h);
        if let Some(memory) = layout.memory {
            draw_memory(&mut pen, memory);
        }
        if let Some(inset) = layout.inset {
            self.draw_inset(&mut pen, inset);
        }
        self.draw_plot(&mut pen, layout.plot);
        let mut drawn = pen.drawn;
        sort_far_to_near(&mut drawn);
        drawn
    }

    fn draw_inset(&self, pen: &mut Pen, r: Rect) {
        pen.panel(r);
        pen.text(
            LAYER_TEXT,
            [r.x + 8.0, r.y + 11.0],
            "q as a picture",
            11.0,
            MUTED,
            Align::Left,
        );
        let q = normalize(self.reading.q).unwrap_or(IDENTITY);
        // Farther away than in the big cube scenes, so the axis labels stay inside the inset.
        let camera = Camera {
            distance: INSET_CAMERA_DISTANCE,
            ..self.camera
        };
        let (w, h) = (r.w, r.h - 18.0);
        let Ok(cube) = spinner_frame(q, self.reading.axis, &camera, w, h) else {
            return;
        };
        for mut d in cube {
            d.depth += LAYER_CUBE;
            if let Shape::Text { size, .. } = &mut d.shape {
                *size = 14.0;
            }
            pen.place(d, r.x, r.y + 18.0);
        }
    }

    fn draw_plot(&self, pen: &mut Pen, r: Rect) {
        pen.panel(r);
        let series = &self.series;
        let n = series.settings.steps.max(1);
        let title = if self.renormalize {
            format!(
                "Error after n of N = {} rotations, renormalized every k = {}",
                count_text(n),
                count_text(series.settings.interval)
            )
        } else {
            format!(
                "Error after n of N = {} small rotations (log-log)",
                count_text(n)
            )
        };
        pen.text(
            LAYER_TEXT,
            [r.x + 8.0, r.y + 12.0],
            title,
            12.0,
            TEXT,
            Align::Left,
        );

        // The legend, in columns above the axes.
        let shown = self.curves();
        let column = 172.0;
        let columns = (((r.w - 16.0) / column).floor() as usize).clamp(1, 3);
        let mut rows = shown.len().div_ceil(columns);
        if r.h - 64.0 - 14.0 * (rows as f64) < 60.0 {
            rows = 0; // a tiny canvas: the curves, without the legend
        }
        for (i, curve) in shown.iter().enumerate().take(rows * columns) {
            let x = r.x + 10.0 + column * (i % columns) as f64;
            let y = r.y + 30.0 + 14.0 * (i / columns) as f64;
            pen.push(
                LAYER_LEGEND,
                Shape::Polyline {
                    points: vec![[x, y], [x + 22.0, y]],
                },
                curve.paint(),
            );
            pen.marker(LAYER_LEGEND - 1.0, curve, [x + 11.0, y]);
            pen.text(
                LAYER_LEGEND - 2.0,
                [x + 28.0, y],
                curve.label,
                10.0,
                lighten(curve.color, 0.3),
                Align::Left,
            );
        }

        // The axes' box.
        let left = r.x + 46.0;
        let right = r.x + r.w - 16.0;
        let top = r.y + 30.0 + 14.0 * rows as f64 + 4.0;
        let bottom = r.y + r.h - 30.0;
        if right - left < 40.0 || bottom - top < 30.0 {
            return;
        }
        let (lo, hi) = decade_range(series);
        let x_hi = (n as f64).log10().max(1.0);
        let to_x = |step: f64| left + (right - left) * step.log10() / x_hi;
        let to_y = |v: f64| bottom - (bottom - top) * (v.log10() - lo) / (hi - lo);

        // Grid and tick labels: powers of ten, every decade or every few.
        let most_labels = ((bottom - top) / 22.0).floor().max(2.0);
        let label_every = ((hi - lo) / most_labels).ceil().max(1.0) as i32;
        for d in (lo as i32)..=(hi as i32) {
            let y = to_y(10f64.powi(d));
            pen.line(LAYER_GRID, [left, y], [right, y], GRID, 1.0);
            if (hi as i32 - d) % label_every == 0 {
                pen.text(
                    LAYER_TEXT,
                    [left - 5.0, y],
                    power_of_ten(d),
                    10.5,
                    MUTED,
                    Align::Right,
                );
            }
        }
        let x_decades = x_hi.floor() as i32;
        for d in 0..=x_decades {
            let x = to_x(10f64.powi(d));
            pen.line(LAYER_GRID, [x, top], [x, bottom], GRID, 1.0);
            pen.text(
                LAYER_TEXT,
                [x, bottom + 10.0],
                power_of_ten(d),
                10.5,
                MUTED,
                Align::Center,
            );
        }
        pen.stroke_polygon(
            LAYER_GRID - 1.0,
            vec![[left, top], [right, top], [right, bottom], [left, bottom]],
            FRAME,
            1.0,
        );
        pen.text(
            LAYER_TEXT,
            [0.5 * (left + right), bottom + 22.0],
            "steps n",
            10.5,
            MUTED,
            Align::Center,
        );

        // The curves.
        for (index, curve) in shown.iter().enumerate() {
            let points: Vec<Option<[f64; 2]>> = series
                .samples
                .iter()
                .map(|s| {
                    let v = (curve.value)(s);
                    (v > 0.0 && v.is_finite()).then(|| [to_x(s.step as f64), to_y(v)])
                })
                .collect();
            pen.curve(curve, &points, index);
        }
    }

    /// The curves drawn: the plain ones, and the renormalized ones when switched on.
    fn curves(&self) -> Vec<Curve> {
        let faded = if self.renormalize { 0.5 } else { 1.0 };
        let mut curves = vec![
            Curve {
                label: "quaternion f32  ||q| - 1|",
                color: QUATERNION_COLOR,
                alpha: faded,
                dashed: false,
                marker: Marker::Circle,
                hollow: false,
                value: |s| s.quaternion.raw,
            },
            Curve {
                label: "matrix f32  max|RRᵀ - I|",
                color: MATRIX_COLOR,
                alpha: faded,
                dashed: false,
                marker: Marker::Square,
                hollow: false,
                value: |s| s.matrix.raw,
            },
        ];
        if self.renormalize {
            curves.push(Curve {
                label: "quaternion, q / |q|",
                color: QUATERNION_COLOR,
                alpha: 1.0,
                dashed: true,
                marker: Marker::Circle,
                hollow: true,
                value: |s| s.quaternion.renormalized,
            });
            curves.push(Curve {
                label: "matrix, Gram-Schmidt",
                color: MATRIX_COLOR,
                alpha: 1.0,
                dashed: true,
                marker: Marker::Square,
                hollow: true,
                value: |s| s.matrix.renormalized,
            });
        }
        curves.push(Curve {
            label: "quaternion f64 (reference)",
            color: REFERENCE_COLOR,
            alpha: 1.0,
            dashed: false,
            marker: Marker::Triangle,
            hollow: false,
            value: |s| s.reference,
        });
        curves
    }
}

// ---------------------------------------------------------------------------------------------
// Drawing helpers
// ---------------------------------------------------------------------------------------------

/// The emphasis the picture is drawn with: the page's `emphasis`, but never so large that the
/// layout gets smaller than 420 by 340 units (a small canvas in lecture-hall mode keeps the
/// plot readable instead of overflowing), and never below 1. The renderer must scale text and
/// lines by the same value. Non-finite or non-positive input counts as 1.
pub fn layout_emphasis(width: f64, height: f64, emphasis: f64) -> f64 {
    let e = if emphasis.is_finite() && emphasis > 0.0 {
        emphasis
    } else {
        1.0
    };
    let room = (width / 420.0).min(height / 340.0);
    let room = if room.is_finite() { room.max(1.0) } else { 1.0 };
    e.min(room).max(e.min(1.0))
}

/// The colour of the quaternion curves and bar (the rotation-axis yellow).
pub const QUATERNION_COLOR: Rgb = [245, 190, 40];
/// The colour of the matrix curves and bars.
pub const MATRIX_COLOR: Rgb = [90, 170, 255];
/// The colour of the f64 reference curve.
pub const REFERENCE_COLOR: Rgb = [185, 192, 210];
/// The colour of the Euler-angle bar.
pub const EULER_COLOR: Rgb = [200, 120, 230];
const TEXT: Rgb = [232, 236, 245];
const MUTED: Rgb = [167, 176, 196];
const GRID: Rgb = [40, 48, 68];
const FRAME: Rgb = [78, 90, 118];
const PANEL: Rgb = [26, 31, 46];

/// The inset cube's camera distance: the labels at 1.95 units stay inside a square inset.
const INSET_CAMERA_DISTANCE: f64 = 8.0;

const LAYER_PANEL: f64 = 300.0;
const LAYER_CUBE: f64 = 200.0;
const LAYER_GRID: f64 = 50.0;
const LAYER_CURVE: f64 = 40.0;
const LAYER_MARKER: f64 = 30.0;
const LAYER_LEGEND: f64 = 20.0;
const LAYER_TEXT: f64 = 10.0;

#[derive(Debug, Clone, Copy, PartialEq)]
struct Rect {
    x: f64,
    y: f64,
    w: f64,
    h: f64,
}

impl Rect {
    fn corners(&self) -> Vec<[f64; 2]> {
        vec![
            [self.x, self.y],
            [self.x + self.w, self.y],
            [self.x + self.w, self.y + self.h],
            [self.x, self.y + self.h],
        ]
    }
}

/// Where the three parts go on a canvas of `w` x `h` layout units (CSS pixels / emphasis): the
/// memory bars and the cube on top when there is room, the plot below.
struct Layout {
    memory: Option<Rect>,
    inset: Option<Rect>,
    plot: Rect,
}

impl Layout {
    fn new(w: f64, h: f64) -> Layout {
        let m = 8.0;
        if w < 300.0 || h < 300.0 {
            return Layout {
                memory: None,
                inset: None,
                plot: Rect {
                    x: m,
                    y: m,
                    w: w - 2.0 * m,
                    h: h - 2.0 * m,
                },
            };
        }
        let band = (0.36 * h).clamp(110.0, 130.0);
        let with_inset = w >= 430.0;
        let inset_w = if with_inset {
            (0.3 * w).min(190.0)
        } else {
            0.0
        };
        let memory = Rect {
            x: m,
            y: m,
            w: w - 2.0 * m - if with_inset { inset_w + m } else { 0.0 },
            h: band,
        };
        Layout {
            memory: Some(memory),
            inset: with_inset.then_some(Rect {
                x: w - m - inset_w,
                y: m,
                w: inset_w,
                h: band,
            }),
            plot: Rect {
                x: m,
                y: 2.0 * m + band,
                w: w - 2.0 * m,
                h: h - 3.0 * m - band,
            },
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Marker {
    Circle,
    Square,
    Triangle,
}

struct Curve {
    label: &'static str,
    color: Rgb,
    alpha: f64,
    dashed: bool,
    marker: Marker,
    hollow: bool,
    value: fn(&DriftSample) -> f64,
}

impl Curve {
    fn paint(&self) -> Paint {
        let p = Paint {
            fill: None,
            stroke: Some((self.color, self.alpha, 2.0)),
            dashed: false,
        };
        if self.dashed {
            p.dashed()
        } else {
            p
        }
    }
}

/// Collects shapes given in layout units and scales them to CSS pixels by the emphasis.
struct Pen {
    e: f64,
    drawn: Vec<Drawn>,
}

impl Pen {
    fn push(&mut self, depth: f64, shape: Shape, paint: Paint) {
        let e = self.e;
        let shape = shape.map_points(|p| [p[0] * e, p[1] * e], |r| r * e);
        self.drawn.push(Drawn {
            depth,
            shape,
            paint,
        });
    }

    /// A shape drawn for a viewport at `(dx, dy)` (layout units), moved there.
    fn place(&mut self, d: Drawn, dx: f64, dy: f64) {
        let shape = d.shape.map_points(|p| [p[0] + dx, p[1] + dy], |r| r);
        self.push(d.depth, shape, d.paint);
    }

    fn line(&mut self, depth: f64, from: [f64; 2], to: [f64; 2], color: Rgb, width: f64) {
        self.push(
            depth,
            Shape::Polyline {
                points: vec![from, to],
            },
            Paint::stroke(color, width),
        );
    }

    fn stroke_polygon(&mut self, depth: f64, points: Vec<[f64; 2]>, color: Rgb, width: f64) {
        self.push(
            depth,
            Shape::Polygon { points },
            Paint::stroke(color, width),
        );
    }

    fn text(
        &mut self,
        depth: f64,
        at: [f64; 2],
        text: impl Into<String>,
        size: f64,
        color: Rgb,
        align: Align,
    ) {
        let d = Drawn::text(depth, at, text, size, color, align);
        self.push(d.depth, d.shape, d.paint);
    }

    fn panel(&mut self, r: Rect) {
        self.push(
            LAYER_PANEL,
            Shape::Polygon {
                points: r.corners(),
            },
            Paint::fill(PANEL, 1.0).with_stroke(FRAME, 0.7, 1.0),
        );
    }

    fn marker(&mut self, depth: f64, curve: &Curve, c: [f64; 2]) {
        let r = 3.6;
        let shape = match curve.marker {
            Marker::Circle => Shape::Circle {
                center: c,
                radius: r,
            },
            Marker::Square => Shape::Polygon {
                points: vec![
                    [c[0] - r, c[1] - r],
                    [c[0] + r, c[1] - r],
                    [c[0] + r, c[1] + r],
                    [c[0] - r, c[1] + r],
                ],
            },
            Marker::Triangle => Shape::Polygon {
                points: vec![
                    [c[0], c[1] - 1.2 * r],
                    [c[0] + 1.1 * r, c[1] + 0.8 * r],
                    [c[0] - 1.1 * r, c[1] + 0.8 * r],
                ],
            },
        };
        let paint = if curve.hollow {
            Paint::fill(BACKGROUND, 1.0).with_stroke(curve.color, curve.alpha, 1.6)
        } else {
            Paint::fill(curve.color, curve.alpha).with_stroke(BACKGROUND, 1.0, 1.0)
        };
        self.push(depth, shape, paint);
    }

    /// A curve through `points` (gaps where a value is 0 and has no logarithm), with a marker
    /// every few samples, offset per curve so that markers of overlapping curves alternate.
    fn curve(&mut self, curve: &Curve, points: &[Option<[f64; 2]>], index: usize) {
        let mut run: Vec<[f64; 2]> = Vec::new();
        let flush = |pen: &mut Pen, run: &mut Vec<[f64; 2]>| {
            if run.len() >= 2 {
                pen.push(
                    LAYER_CURVE - index as f64 * 0.1,
                    Shape::Polyline {
                        points: std::mem::take(run),
                    },
                    curve.paint(),
                );
            } else if let Some(p) = run.pop() {
                pen.push(
                    LAYER_CURVE,
                    Shape::Circle {
                        center: p,
                        radius: 1.2,
                    },
                    Paint::fill(curve.color, curve.alpha),
                );
            }
            run.clear();
        };
        for p in points {
            match p {
                Some(p) => run.push(*p),
                None => flush(self, &mut run),
            }
        }
        flush(self, &mut run);
        let every = 12;
        for (i, p) in points.iter().enumerate() {
            if let Some(p) = p {
                if (i + 3 * index) % every == every - 1 || i + 1 == points.len() {
                    self.marker(LAYER_MARKER - index as f64 * 0.1, curve, *p);
                }
            }
        }
    }
}

fn draw_memory(pen: &mut Pen, r: Rect) {
    pen.panel(r);
    pen.text(
        LAYER_TEXT,
        [r.x + 8.0, r.y + 12.0],
        "Memory per rotation (f32: 4 bytes a float)",
        12.0,
        TEXT,
        Align::Left,
    );
    let rows = memory_table();
    let label_w = 86.0;
    let value_w = 96.0;
    let x0 = r.x + 8.0 + label_w;
    let bar_w = (r.w - 16.0 - label_w - value_w).max(32.0);
    let top = r.y + 26.0;
    let row_h = (r.h - 30.0) / rows.len() as f64;
    let most = rows.iter().map(|row| row.floats).max().unwrap_or(16).max(1) as f64;
    let cell = bar_w / most;
    for (i, row) in rows.iter().enumerate() {
        let y = top + row_h * (i as f64 + 0.5);
        let color = match i {
            0 => EULER_COLOR,
            1 => QUATERNION_COLOR,
            _ => MATRIX_COLOR,
        };
        pen.text(
            LAYER_TEXT,
            [r.x + 8.0, y],
            row.name,
            11.0,
            if i == 1 { lighten(color, 0.3) } else { TEXT },
            Align::Left,
        );
        let half = (0.36 * row_h).min(8.0);
        // One cell per float, so "4 vs 9 vs 16" can be counted.
        for f in 0..row.floats {
            let x = x0 + cell * f as f64;
            pen.push(
                LAYER_CURVE,
                Shape::Polygon {
                    points: vec![
                        [x + 0.5, y - half],
                        [x + cell - 1.0, y - half],
                        [x + cell - 1.0, y + half],
                        [x + 0.5, y + half],
                    ],
                },
                Paint::fill(color, if i == 1 { 0.95 } else { 0.7 }),
            );
        }
        pen.text(
            LAYER_TEXT,
            [x0 + cell * row.floats as f64 + 6.0, y],
            format!("{} floats = {} B", row.floats, row.bytes_f32),
            10.5,
            if i == 1 { lighten(color, 0.3) } else { MUTED },
            Align::Left,
        );
    }
}

/// The lowest and highest power of ten of every recorded error (all curves, so switching the
/// renormalized curves on or off does not move the axes); at least two decades.
fn decade_range(series: &DriftSeries) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in &series.samples {
        for v in [
            s.quaternion.raw,
            s.quaternion.renormalized,
            s.matrix.raw,
            s.matrix.renormalized,
            s.reference,
        ] {
            if v > 0.0 && v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() {
        return (-8.0, 0.0);
    }
    let (mut lo, mut hi) = (lo.log10().floor(), hi.log10().ceil());
    if hi - lo < 2.0 {
        lo = hi - 2.0;
    }
    if hi <= lo {
        hi = lo + 2.0;
    }
    (lo, hi)
}

/// `10^d` as a tick label: "1", "10", "10²", "10⁻⁷".
pub fn power_of_ten(d: i32) -> String {
    match d {
        0 => "1".to_string(),
        1 => "10".to_string(),
        _ => {
            const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
            let mut s = String::from("10");
            if d < 0 {
                s.push('⁻');
            }
            for c in d.unsigned_abs().to_string().chars() {
                s.push(DIGITS[c.to_digit(10).unwrap_or(0) as usize]);
            }
            s
        }
    }
}

/// A step count as the lecture would say it: "1000", "10⁵" for exact powers of ten above 1e4.
fn count_text(n: u32) -> String {
    let d = (n as f64).log10();
    if n >= 10_000 && d.fract() == 0.0 {
        power_of_ten(d as i32)
    } else {
        n.to_string()
    }
}

// ---------------------------------------------------------------------------------------------
// The scene contract
// ---------------------------------------------------------------------------------------------

crate::record! {
    /// The pros-and-cons scene's state as given: the link's parameters (README, "Links").
    pub struct ProsConsState, patch ProsConsPatch {
        /// `N`, the number of small rotations, as a whole number in decimal ("100000"), 1 to 1e6.
        steps: String => "steps",
        /// The small rotation's angle, radians, as given (not wrapped).
        step_angle: f64 => "step-angle",
        /// The small rotation's axis as given (any nonzero length).
        axis: [f64; 3] => "axis",
        /// Whether the renormalized curves are shown (and read out).
        renormalize: bool => "renormalize",
        /// `k`: renormalize every `k` steps, a whole number in decimal ("1"), at least 1.
        interval: String => "interval",
        /// The quaternion being read, `[w, x, y, z]` as given (any nonzero length).
        q: [f64; 4] => "q",
        /// The seed of the last "Random q" (0: none yet; the next press uses `seed + 1`).
        seed: f64 => "seed",
        /// The cube picture's camera: yaw and pitch, radians.
        camera: [f64; 2] => "camera",
    }
}

crate::record! {
    /// The quaternion being read and its decoding (see [`Reading`]).
    pub struct ProsConsReading {
        /// `q` as given, `[w, x, y, z]`.
        q: [f64; 4] => "q",
        /// `|q|`.
        norm: f64 => "norm",
        /// `q / |q|`.
        unit: [f64; 4] => "unit",
        /// The unit rotation axis of `q / |q|`.
        axis: [f64; 3] => "axis",
        /// The rotation angle, radians in [0, pi].
        angle: f64 => "angle",
        /// `cos(theta/2)` and `sin(theta/2)`.
        cos_half: f64 => "cosHalf",
        sin_half: f64 => "sinHalf",
        /// The ZYX Euler angles `[yaw, pitch, roll]`, radians.
        euler: [f64; 3] => "euler",
        /// Whether the pitch is +-90 degrees.
        gimbal_lock: bool => "gimbalLock",
    }
}

crate::record! {
    /// The drift experiment's errors at step N. The first four are the renormalized ones when
    /// renormalizing is on, else the plain ones; angles in radians.
    pub struct ProsConsErrors {
        /// N.
        steps: f64 => "steps",
        /// `||q| - 1|` of the f32 quaternion.
        quaternion: f64 => "quaternion",
        /// `max |R R^T - I|` of the f32 matrix.
        matrix: f64 => "matrix",
        /// The rotation angle error of the quaternion and of the matrix.
        quaternion_angle: f64 => "quaternionAngle",
        matrix_angle: f64 => "matrixAngle",
        /// `||q| - 1|` of the f64 reference.
        reference: f64 => "reference",
        /// The quaternion's and the matrix's errors without renormalizing.
        quaternion_raw: f64 => "quaternionRaw",
        matrix_raw: f64 => "matrixRaw",
        /// Whether the first four are the renormalized errors.
        renormalized: bool => "renormalized",
    }
}

crate::record! {
    /// One row of the memory table ([`memory_table`]).
    pub struct ProsConsMemory {
        name: String => "name",
        types: String => "types",
        floats: f64 => "floats",
        bytes_f32: f64 => "bytesF32",
        bytes_f64: f64 => "bytesF64",
    }
}

crate::record! {
    /// A quaternion a preset sets, with the preset's name (see [`NAMED_QUATERNIONS`]).
    pub struct ProsConsNamed {
        label: String => "label",
        q: [f64; 4] => "q",
    }
}

crate::record! {
    /// Every number the pros-and-cons scene shows.
    pub struct ProsConsReadouts {
        /// The quaternion being read, decoded.
        reading: ProsConsReading => "reading",
        /// Where `q` came from: "preset: 90° about x", "random, seed 3", "typed", ...
        source: String => "source",
        /// The quaternion the next "Random q" gives (seed + 1).
        next_random: [f64; 4] => "nextRandom",
        /// The presets' quaternions, by label.
        named: Vec<ProsConsNamed> => "named",
        /// The drift experiment's errors at step N.
        errors: ProsConsErrors => "errors",
        /// The memory table, rows Euler angles, quaternion, 3x3 matrix, 4x4 matrix.
        memory: Vec<ProsConsMemory> => "memory",
    }
}

/// The labels of the quaternions the presets set, in the order of [`named_quaternions`].
pub const NAMED_QUATERNIONS: [&str; 3] = [
    "90° about x",
    "180° about y",
    "ZYX yaw 30°, pitch 90°, roll 0",
];

/// The quaternions of [`NAMED_QUATERNIONS`]: `(cos 45°, sin 45°, 0, 0)` (the default), the
/// rotation by pi about y, and the gimbal-lock pose `q_z(30°) q_y(90°)`.
pub fn named_quaternions() -> [DQuat; 3] {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    [
        quaternion(h, h, 0.0, 0.0),
        rotation_axis(DVec3::Y, std::f64::consts::PI).unwrap_or(IDENTITY),
        from_euler(
            READING_ORDER,
            30f64.to_radians(),
            std::f64::consts::FRAC_PI_2,
            0.0,
        )
        .unwrap_or(IDENTITY),
    ]
}

/// A whole number written in decimal with no sign, no leading zeros and no exponent (so it
/// reads back the same), from `min` up.
fn whole_number(what: &str, text: &str, min: u32, max: u32, why: &str) -> Result<u32, String> {
    match text.parse::<u32>() {
        Ok(n) if n.to_string() == text && (min..=max).contains(&n) => Ok(n),
        _ => Err(format!(
            "{what} must be a whole number from {min} to {max}{why}; \"{}\" was given",
            text.chars().take(20).collect::<String>()
        )),
    }
}

impl ProsConsScene {
    /// Where the quaternion being read came from, derived from `q` and the seed (so a link
    /// shows the same as the page that made it).
    pub fn source(&self) -> String {
        let q = self.reading.q;
        let same = |a: DQuat, b: DQuat| components(a) == components(b);
        for (label, named) in NAMED_QUATERNIONS.iter().zip(named_quaternions()) {
            if same(q, named) {
                return format!("preset: {label}");
            }
            if same(q, neg(named)) {
                return format!("preset: −q of {label} (same rotation)");
            }
        }
        if self.seed > 0 {
            let random = random_quaternion(self.seed);
            if same(q, random) {
                return format!("random, seed {}", self.seed);
            }
            if same(q, neg(random)) {
                return format!("−q of random, seed {} (same rotation)", self.seed);
            }
        }
        "typed".to_string()
    }
}

impl crate::scenes::Scene for ProsConsScene {
    type State = ProsConsState;
    type Patch = ProsConsPatch;
    type Readouts = ProsConsReadouts;

    fn state(&self) -> ProsConsState {
        let s = self.series.settings;
        ProsConsState {
            steps: s.steps.to_string(),
            step_angle: s.step_angle,
            axis: s.axis.to_array(),
            renormalize: self.renormalize,
            interval: s.interval.to_string(),
            q: components(self.reading.q),
            seed: f64::from(self.seed),
            camera: self.camera.orbit_angles(),
        }
    }

    fn set_state(&mut self, p: ProsConsPatch) -> Vec<crate::record::Refusal> {
        let mut r = crate::scenes::Refusals::default();
        // The experiment: each part checked alone (refused by name), then run once.
        let mut next = self.series.settings;
        if let Some(text) = p.steps {
            let why = " (1e6), so the experiment stays fast";
            match whole_number("the number of steps N", &text, 1, MAX_STEPS, why) {
                Ok(n) => next.steps = n,
                Err(e) => r.say("steps", e),
            }
        }
        if let Some(angle) = p.step_angle {
            match finite("the step angle", angle) {
                Ok(_) => next.step_angle = angle,
                Err(e) => r.refuse("step-angle", e),
            }
        }
        if let Some([x, y, z]) = p.axis {
            let axis = DVec3::new(x, y, z);
            match axis_direction(axis) {
                Ok(_) => next.axis = axis,
                Err(e) => r.refuse("axis", e),
            }
        }
        if let Some(text) = p.interval {
            let what = "the renormalizing interval k";
            match whole_number(what, &text, 1, u32::MAX, " (steps)") {
                Ok(k) => next.interval = k,
                Err(e) => r.say("interval", e),
            }
        }
        if let Err(e) = self.set_drift(next) {
            r.refuse("steps", e);
        }
        if let Some(on) = p.renormalize {
            self.renormalize = on;
        }
        if let Some(seed) = p.seed {
            if seed.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&seed) {
                self.seed = seed as u32;
            } else {
                r.say(
                    "seed",
                    format!(
                        "the seed must be a whole number from 0 to {}; {} was given",
                        u32::MAX,
                        crate::decimal::display(seed)
                    ),
                );
            }
        }
        if let Some([w, x, y, z]) = p.q {
            r.check("q", self.set_quaternion(quaternion(w, x, y, z)));
        }
        if let Some([yaw, pitch]) = p.camera {
            r.check("camera", self.camera.set_orbit(yaw, pitch));
        }
        r.into_vec()
    }

    fn readouts(&self) -> ProsConsReadouts {
        let g = &self.reading;
        let last = self.last();
        let on = self.renormalize;
        let next_seed = self.seed.wrapping_add(1).max(1);
        ProsConsReadouts {
            reading: ProsConsReading {
                q: components(g.q),
                norm: g.norm,
                unit: components(g.unit),
                axis: g.axis.to_array(),
                angle: g.angle,
                cos_half: g.half_cos_sin[0],
                sin_half: g.half_cos_sin[1],
                euler: g.euler,
                gimbal_lock: g.gimbal_lock,
            },
            source: self.source(),
            next_random: components(random_quaternion(next_seed)),
            named: NAMED_QUATERNIONS
                .iter()
                .zip(named_quaternions())
                .map(|(label, q)| ProsConsNamed {
                    label: label.to_string(),
                    q: components(q),
                })
                .collect(),
            errors: ProsConsErrors {
                steps: f64::from(last.step),
                quaternion: last.quaternion.pick(on),
                matrix: last.matrix.pick(on),
                quaternion_angle: last.quaternion_angle.pick(on),
                matrix_angle: last.matrix_angle.pick(on),
                reference: last.reference,
                quaternion_raw: last.quaternion.raw,
                matrix_raw: last.matrix.raw,
                renormalized: on,
            },
            memory: memory_table()
                .iter()
                .map(|m| ProsConsMemory {
                    name: m.name.to_string(),
                    types: m.types.to_string(),
                    floats: m.floats as f64,
                    bytes_f32: m.bytes_f32 as f64,
                    bytes_f64: m.bytes_f64 as f64,
                })
                .collect(),
        }
    }

    fn frame(&self, view: &crate::picture::Viewport) -> MathResult<Vec<Drawn>> {
        Ok(ProsConsScene::frame(
            self,
            view.width,
            view.height,
            view.emphasis,
        ))
    }

    /// The picture fits the emphasis to its layout ([`layout_emphasis`]): text and lines are
    /// drawn with the same value.
    fn painted(&self, view: &crate::picture::Viewport) -> crate::picture::Viewport {
        crate::picture::Viewport {
            emphasis: layout_emphasis(view.width, view.height, view.emphasis),
            ..*view
        }
    }

    fn camera_mut(&mut self) -> Option<&mut Camera> {
        Some(&mut self.camera)
    }
}
