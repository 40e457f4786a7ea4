//! Quaternion algebra (`algebra`): two quaternions `p` and `q`, and everything the lecture does with
//! them. The sum `p + q`, the Hamilton products `pq` and `qp` (and where they differ), the matrix
//! `P` with `pq = P q`, the conjugate, norm and inverse of `q`, the basis table `ij = k`,
//! `ji = -k`, and real numbers and vectors as quaternions. The picture is a bar chart of the
//! four components of `p`, `q`, `pq` and `qp`.
//!
//! Every number comes from [`crate::quaternion`]; this module only holds the state (`p` and `q`
//! as given), checks the input (bad input keeps the last good state), names every readout the
//! page shows ([`AlgebraReadouts`]) and lays out the chart.

use glam::{DQuat, DVec3};

use crate::error::{finite, MathError, MathResult};
use crate::matrix;
use crate::picture::{sort_far_to_near, Align, Drawn, Paint, Rgb, Shape};
use crate::quaternion::{
    self as quat, add, components, conjugate, from_scalar, from_vector, hamilton_product,
    quaternion, vector_part,
};
use crate::rotation::rotation_axis;
use crate::scene::{lighten, X_COLOR, Y_COLOR, Z_COLOR};

/// Which of the two quaternions an edit is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Factor {
    /// The left factor `p = (s, v)`.
    P,
    /// The right factor `q = (s', v')`.
    Q,
}

impl Factor {
    /// `"p"` or `"q"`.
    pub fn name(self) -> &'static str {
        match self {
            Factor::P => "p",
            Factor::Q => "q",
        }
    }

    /// `"p"` or `"q"` (any case) to a factor.
    pub fn parse(name: &str) -> Option<Factor> {
        match name.trim().to_ascii_lowercase().as_str() {
            "p" => Some(Factor::P),
            "q" => Some(Factor::Q),
            _ => None,
        }
    }
}

/// The names of the components in the lecture's order (w, x, y, z).
pub const COMPONENT_NAMES: [&str; 4] = ["w", "x", "y", "z"];

/// The names of the basis quaternions `1, i, j, k`, in that order.
pub const BASIS_NAMES: [&str; 4] = ["1", "i", "j", "k"];

/// The basis quaternion `1, i, j, k` with the index 0, 1, 2 or 3 (`None` for another index).
pub fn basis(index: usize) -> Option<DQuat> {
    match index {
        0 => Some(quat::IDENTITY),
        1 => Some(quat::I),
        2 => Some(quat::J),
        3 => Some(quat::K),
        _ => None,
    }
}

/// The name of `q` when it is `+-1, +-i, +-j` or `+-k` exactly (e.g. `"-k"`), else `None`.
pub fn basis_name(q: DQuat) -> Option<String> {
    for (index, name) in BASIS_NAMES.iter().enumerate() {
        let b = basis(index)?;
        if q == b {
            return Some((*name).to_string());
        }
        if q == quat::neg(b) {
            return Some(format!("-{name}"));
        }
    }
    None
}

/// The product of two basis quaternions by name, from the Hamilton product: `("i", "j")` gives
/// `"k"`, `("j", "i")` gives `"-k"`, `("i", "i")` gives `"-1"`. `None` for an index above 3.
pub fn basis_product(a: usize, b: usize) -> Option<String> {
    basis_name(hamilton_product(basis(a)?, basis(b)?))
}

/// The index 0, 1, 2, 3 of `q` when it is exactly the basis quaternion `1, i, j` or `k` (one
/// component 1, the others 0; `-i` is not in the table), else `None`.
pub fn basis_of(q: DQuat) -> Option<usize> {
    (0..4).find(|i| basis(*i) == Some(q))
}

/// How the components are listed in the chart: the lecture's (w, x, y, z), or glam's and many
/// engines' (x, y, z, w).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ComponentOrder {
    #[default]
    Wxyz,
    Xyzw,
}

impl ComponentOrder {
    /// `"wxyz"` or `"xyzw"` to an order.
    pub fn parse(name: &str) -> Option<ComponentOrder> {
        match name.trim().to_ascii_lowercase().as_str() {
            "wxyz" => Some(ComponentOrder::Wxyz),
            "xyzw" => Some(ComponentOrder::Xyzw),
            _ => None,
        }
    }

    /// The component indices (0 = w, 1 = x, 2 = y, 3 = z) in display order.
    pub fn indices(self) -> [usize; 4] {
        match self {
            ComponentOrder::Wxyz => [0, 1, 2, 3],
            ComponentOrder::Xyzw => [1, 2, 3, 0],
        }
    }
}

/// The classic cases of the scene, one button each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// `p = i`, `q = j`: `ij = k`.
    IjIsK,
    /// `p = j`, `q = i`: `ji = -k`.
    JiIsMinusK,
    /// `q = p`: a quaternion commutes with itself, so `pq = qp`.
    Commute,
    /// The worked example `(1, 2, 3, 4)(5, 6, 7, 8) = (-60, 12, 30, 24)`, `qp = (-60, 20, 14, 32)`.
    WorkedExample,
    /// `q` to `-q`: every product changes sign (the same rotation, a different quaternion).
    NegateQ,
    /// `q = 0`: it has no inverse; everything else still works.
    ZeroQ,
    /// A unit `q = (1/2, 1/2, 1/2, 1/2)` (120 degrees about `(1, 1, 1)`): `q^-1 = q* =
    /// (1/2, -1/2, -1/2, -1/2)`; `p` stays.
    UnitQ,
    /// `p = q` = 90 degrees about x: `pq = i`, the rotation by 180 degrees about x.
    QuarterTurnsAboutX,
    /// Back to the starting `p` and `q`.
    Reset,
}

impl Preset {
    /// Every preset, in the order of the buttons.
    pub const ALL: [Preset; 9] = [
        Preset::IjIsK,
        Preset::JiIsMinusK,
        Preset::Commute,
        Preset::WorkedExample,
        Preset::NegateQ,
        Preset::ZeroQ,
        Preset::UnitQ,
        Preset::QuarterTurnsAboutX,
        Preset::Reset,
    ];

    /// The name JavaScript passes: `"ij"`, `"ji"`, `"commute"`, `"worked-example"`,
    /// `"negate-q"`, `"zero-q"`, `"unit-q"`, `"quarter-turns-x"`, `"reset"`.
    pub fn name(self) -> &'static str {
        match self {
            Preset::IjIsK => "ij",
            Preset::JiIsMinusK => "ji",
            Preset::Commute => "commute",
            Preset::WorkedExample => "worked-example",
            Preset::NegateQ => "negate-q",
            Preset::ZeroQ => "zero-q",
            Preset::UnitQ => "unit-q",
            Preset::QuarterTurnsAboutX => "quarter-turns-x",
            Preset::Reset => "reset",
        }
    }

    /// A name of [`Preset::name`] to the preset.
    pub fn parse(name: &str) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| p.name() == name.trim())
    }
}

/// How far `|q|^2` may be from 1 for `q` to count as a unit quaternion (rounding of typed
/// decimals such as `0.7071` is not enough: `|q|^2` must be 1 to about 12 digits).
pub const UNIT_TOLERANCE: f64 = 1e-12;

/// The starting left factor `p = (1, 1, 2, 0)`.
pub const START_P: DQuat = quaternion(1.0, 1.0, 2.0, 0.0);
/// The starting right factor `q = (2, 0, 1, 1)`.
pub const START_Q: DQuat = quaternion(2.0, 0.0, 1.0, 1.0);

/// The scene: the two quaternions as given, and the component order of the chart (a setting of
/// the reader, not part of the state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlgebraScene {
    p: DQuat,
    q: DQuat,
    order: ComponentOrder,
}

impl Default for AlgebraScene {
    /// `p = (1, 1, 2, 0)`, `q = (2, 0, 1, 1)`; the chart in the lecture's order (w, x, y, z).
    fn default() -> AlgebraScene {
        AlgebraScene {
            p: START_P,
            q: START_Q,
            order: ComponentOrder::Wxyz,
        }
    }
}

/// `Err` when a result overflowed: every readout must be a finite number.
fn all_finite(values: &[f64]) -> MathResult<()> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(MathError::NotFinite {
            what: "every component of p + q, pq and qp (these components are too large)"
                .to_string(),
        })
    }
}

impl AlgebraScene {
    /// The left factor `p`.
    pub fn p(&self) -> DQuat {
        self.p
    }

    /// The right factor `q`.
    pub fn q(&self) -> DQuat {
        self.q
    }

    /// The factor `which`.
    pub fn get(&self, which: Factor) -> DQuat {
        match which {
            Factor::P => self.p,
            Factor::Q => self.q,
        }
    }

    /// The chart's component order.
    pub fn order(&self) -> ComponentOrder {
        self.order
    }

    /// Sets the chart's component order.
    pub fn set_order(&mut self, order: ComponentOrder) {
        self.order = order;
    }

    /// Sets both factors at once. Errors (the state stays as it was): a NaN or infinite
    /// component, named like `"q.x"`, or components so large that a product overflows.
    pub fn set_both(&mut self, p: DQuat, q: DQuat) -> MathResult<()> {
        quat::check_finite("p", p)?;
        quat::check_finite("q", q)?;
        let next = AlgebraScene { p, q, ..*self };
        let mut values = Vec::with_capacity(16);
        for r in [next.sum(), next.pq(), next.qp()] {
            values.extend(components(r));
        }
        all_finite(&values)?;
        *self = next;
        Ok(())
    }

    /// Sets the factor `which` to `value`. Errors as [`AlgebraScene::set_both`]; the state stays.
    pub fn set(&mut self, which: Factor, value: DQuat) -> MathResult<()> {
        match which {
            Factor::P => self.set_both(value, self.q),
            Factor::Q => self.set_both(self.p, value),
        }
    }

    /// Sets component `index` (0 = w, 1 = x, 2 = y, 3 = z) of the factor `which` to `value`.
    /// Errors: a component index above 3 ([`MathError::IndexOutOfRange`]), a NaN or infinite
    /// value, or an overflowing product; the state stays as it was.
    pub fn set_component(&mut self, which: Factor, index: usize, value: f64) -> MathResult<()> {
        if index > 3 {
            return Err(MathError::IndexOutOfRange { row: 0, col: index });
        }
        let name = format!("{}.{}", which.name(), COMPONENT_NAMES[index]);
        let mut parts = components(self.get(which));
        parts[index] = finite(&name, value)?;
        let [w, x, y, z] = parts;
        self.set(which, quaternion(w, x, y, z))
    }

    /// `p` = basis `a`, `q` = basis `b` (indices 0..=3 for `1, i, j, k`); the clickable table.
    /// Errors: an index above 3 ([`MathError::IndexOutOfRange`] with row `a`, column `b`).
    pub fn set_basis(&mut self, a: usize, b: usize) -> MathResult<()> {
        match (basis(a), basis(b)) {
            (Some(p), Some(q)) => self.set_both(p, q),
            _ => Err(MathError::IndexOutOfRange { row: a, col: b }),
        }
    }

    /// Applies a preset. Errors (the state stays as it was): only [`Preset::Commute`] can fail,
    /// when `p` is so large that `pp` overflows; every other preset keeps or shrinks the
    /// magnitudes of finite input.
    pub fn apply(&mut self, preset: Preset) -> MathResult<()> {
        let (p, q) = self.preset_pair(preset)?;
        self.set_both(p, q)
    }

    /// The `p` and `q` a preset gives from the current state, not yet checked (see
    /// [`AlgebraScene::apply`]); the page sets them as a state, so a refusal is named.
    pub fn preset_pair(&self, preset: Preset) -> MathResult<(DQuat, DQuat)> {
        let quarter_x = rotation_axis(DVec3::X, std::f64::consts::FRAC_PI_2)?;
        Ok(match preset {
            Preset::IjIsK => (quat::I, quat::J),
            Preset::JiIsMinusK => (quat::J, quat::I),
            Preset::Commute => (self.p, self.p),
            Preset::WorkedExample => (
                quaternion(1.0, 2.0, 3.0, 4.0),
                quaternion(5.0, 6.0, 7.0, 8.0),
            ),
            Preset::NegateQ => (self.p, quat::neg(self.q)),
            Preset::ZeroQ => (self.p, quaternion(0.0, 0.0, 0.0, 0.0)),
            Preset::UnitQ => (self.p, quaternion(0.5, 0.5, 0.5, 0.5)),
            Preset::QuarterTurnsAboutX => (quarter_x, quarter_x),
            Preset::Reset => (START_P, START_Q),
        })
    }

    /// `p + q = [s + s', v + v']`.
    pub fn sum(&self) -> DQuat {
        add(self.p, self.q)
    }

    /// The Hamilton product `pq` (formula 5.10).
    pub fn pq(&self) -> DQuat {
        hamilton_product(self.p, self.q)
    }

    /// The Hamilton product the other way round, `qp`.
    pub fn qp(&self) -> DQuat {
        hamilton_product(self.q, self.p)
    }

    /// `pq - qp`, which is `(0, 2 v x v')`: only the cross product of the vector parts
    /// depends on the order.
    pub fn commutator(&self) -> DQuat {
        quat::sub(self.pq(), self.qp())
    }

    /// `v x v'`, the cross product of the vector parts of `p` and `q`: the vector part of the
    /// product of the pure quaternions `(0, v)(0, v')`.
    pub fn cross(&self) -> DVec3 {
        vector_part(self.pure_product())
    }

    /// For each component (w, x, y, z), whether `pq` and `qp` differ there, beyond rounding
    /// (`1e-12 |p||q|`). The real part never differs: `(pq)_w = (qp)_w = ss' - v . v'`.
    pub fn differs(&self) -> [bool; 4] {
        let tolerance = 1e-12 * quat::norm(self.p) * quat::norm(self.q);
        components(self.commutator()).map(|d| d.abs() > tolerance)
    }

    /// Whether `pq = qp` (no component differs).
    pub fn commute(&self) -> bool {
        !self.differs().iter().any(|d| *d)
    }

    /// The lecture's matrix `P` of `p`, row by row (`values[4 * row + col]`), with `pq = P q`.
    pub fn left_matrix(&self) -> [f64; 16] {
        matrix::to_row_major(quat::product_matrix(self.p))
    }

    /// The conjugate `q* = (q0, -q1, -q2, -q3)`.
    pub fn conjugate(&self) -> DQuat {
        conjugate(self.q)
    }

    /// The norm `|q|`.
    pub fn norm(&self) -> f64 {
        quat::norm(self.q)
    }

    /// `|q|^2`.
    pub fn norm_squared(&self) -> f64 {
        quat::norm_squared(self.q)
    }

    /// Whether `q` is a unit quaternion, `|q|^2 = 1` within `UNIT_TOLERANCE`: then
    /// `q^-1 = q*` (the lecture: "for unit quaternions whose norm is 1").
    pub fn is_unit(&self) -> bool {
        (self.norm_squared() - 1.0).abs() <= UNIT_TOLERANCE
    }

    /// `q^-1 = q* / |q|^2`. Errors: `q = 0` ([`MathError::ZeroQuaternion`]).
    pub fn inverse(&self) -> MathResult<DQuat> {
        quat::inverse(self.q)
    }

    /// `q q^-1`, which is `1 = (1, 0, 0, 0)` up to rounding. Errors: `q = 0`.
    pub fn inverse_check(&self) -> MathResult<DQuat> {
        Ok(hamilton_product(self.q, self.inverse()?))
    }

    /// The vectors `u = (0, v)` and `u' = (0, v')` of the vector parts of `p` and `q` as pure
    /// quaternions, and their product `u u' = (-v . v', v x v')`.
    pub fn pure_product(&self) -> DQuat {
        hamilton_product(
            from_vector(vector_part(self.p)),
            from_vector(vector_part(self.q)),
        )
    }

    /// The real part `s` of `p` as the quaternion `(s, 0, 0, 0)`, times `q`: `s q = q s`, since
    /// a real number commutes with every quaternion.
    pub fn scalar_product(&self) -> DQuat {
        hamilton_product(from_scalar(self.p.w), self.q)
    }

    /// `q s`, the same product the other way round (equal to [`AlgebraScene::scalar_product`]).
    pub fn scalar_product_reversed(&self) -> DQuat {
        hamilton_product(self.q, from_scalar(self.p.w))
    }

    /// The bar chart of one frame, in a `width` x `height` viewport (CSS pixels): four groups
    /// `p`, `q`, `pq`, `qp` of four bars each (w grey, x red, y green, z blue, in the chart's
    /// component order), a zero line with a labelled scale, and a `*` with a dashed outline on
    /// each bar of `pq` and `qp` where the two products differ. `emphasis` is the renderer's
    /// text scale (1, or larger in lecture-hall mode): margins grow with it so labels fit.
    pub fn frame(&self, width: f64, height: f64, emphasis: f64) -> Vec<Drawn> {
        chart(self, width, height, emphasis.clamp(0.5, 4.0))
    }
}

/// The colour of the real part w: a neutral light grey.
pub const W_COLOR: Rgb = [196, 202, 214];
/// The colour of the `*` marks and outlines where `pq` and `qp` differ.
pub const DIFF_COLOR: Rgb = [255, 209, 102];
const TEXT_COLOR: Rgb = [232, 236, 245];
const MUTED_COLOR: Rgb = [150, 160, 182];
const GRID_COLOR: Rgb = [60, 70, 94];

/// The colour of component `index` (0 = w, 1 = x, 2 = y, 3 = z).
pub fn component_color(index: usize) -> Rgb {
    match index {
        1 => X_COLOR,
        2 => Y_COLOR,
        3 => Z_COLOR,
        _ => W_COLOR,
    }
}

/// The smallest "nice" step (1, 2, 2.5 or 5 times a power of ten) at least `value` (> 0);
/// 1 for zero, negative or non-finite input.
pub fn nice_step(value: f64) -> f64 {
    if !(value.is_finite() && value > 0.0) {
        return 1.0;
    }
    let power = 10f64.powf(value.log10().floor());
    for step in [1.0, 2.0, 2.5, 5.0] {
        if step * power >= value * (1.0 - 1e-12) {
            return step * power;
        }
    }
    10.0 * power
}

/// The value axis of the chart: from `low` to `high` (both multiples of `step`, `low <= 0 <=
/// high`) covering every value in `values`, with about four steps; 0 to 1 when all are 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    pub low: f64,
    pub high: f64,
    pub step: f64,
}

impl Scale {
    /// The scale for `values` (non-finite values are ignored).
    pub fn covering(values: &[f64]) -> Scale {
        let finite = values.iter().filter(|v| v.is_finite());
        let high = finite.clone().fold(0.0_f64, |m, v| m.max(*v));
        let low = finite.fold(0.0_f64, |m, v| m.min(*v));
        let span = (high - low).max(1.0);
        let step = nice_step(span / 4.0);
        let high = (high / step - 1e-9).ceil().max(0.0) * step;
        let low = (low / step + 1e-9).floor().min(0.0) * step;
        if high - low < step {
            // Every value is zero: show 0 to 1, so the empty bars sit on a readable scale.
            return Scale {
                low: 0.0,
                high: 1.0,
                step: 0.25,
            };
        }
        Scale { low, high, step }
    }

    /// The tick values from `low` to `high`, one per step.
    pub fn ticks(&self) -> Vec<f64> {
        let count = ((self.high - self.low) / self.step).round() as usize;
        (0..=count.min(40))
            .map(|i| self.low + self.step * i as f64)
            .collect()
    }
}

/// A short label for a value on the chart: at most two decimals, trailing zeros dropped
/// (`12`, `-0.5`, `0.71`), and no `-0`.
pub fn short_number(value: f64) -> String {
    if !value.is_finite() {
        return "?".to_string();
    }
    let magnitude = value.abs();
    let text = if magnitude >= 1e6 || (magnitude > 0.0 && magnitude < 0.005) {
        crate::decimal::exponent(value, 1)
    } else {
        let fixed = crate::decimal::fixed(value, 2);
        let trimmed = fixed.trim_end_matches('0').trim_end_matches('.');
        trimmed.to_string()
    };
    if text == "-0" {
        "0".to_string()
    } else {
        text.replace('-', "\u{2212}")
    }
}

fn text(
    depth: f64,
    at: [f64; 2],
    s: impl Into<String>,
    size: f64,
    color: Rgb,
    align: Align,
) -> Drawn {
    Drawn::text(depth, at, s, size, color, align)
}

/// The chart (see [`AlgebraScene::frame`]). Layers: 3 backgrounds, 2 grid, 1 bars, 0 text.
fn chart(scene: &AlgebraScene, width: f64, height: f64, emphasis: f64) -> Vec<Drawn> {
    let e = emphasis;
    let groups: [(&str, DQuat, bool); 4] = [
        ("p", scene.p(), false),
        ("q", scene.q(), false),
        ("pq", scene.pq(), true),
        ("qp", scene.qp(), true),
    ];
    let differs = scene.differs();
    let order = scene.order().indices();

    let values: Vec<f64> = groups.iter().flat_map(|(_, q, _)| components(*q)).collect();
    let scale = Scale::covering(&values);

    let left = 14.0 + 44.0 * e;
    let right = width - 10.0;
    let top = 18.0 + 34.0 * e + 8.0 * e; // room for the title (and a second legend line)
    let bottom = height - (14.0 + 44.0 * e);
    // The bars stay inside the group panels with room for their value labels.
    let inset = 18.0 * e;
    let plot_h = (bottom - top - 2.0 * inset).max(10.0);
    let to_y = |v: f64| top + inset + (scale.high - v) / (scale.high - scale.low) * plot_h;
    let zero_y = to_y(0.0);
    let band = ((right - left) / 4.0).max(8.0);

    let mut drawn = Vec::with_capacity(120);

    // Title and legend; the legend gets its own line when both do not fit on one.
    let title = "Components of p, q, pq and qp";
    let legend = if scene.commute() {
        "pq = qp here: they commute"
    } else {
        "* pq and qp differ here"
    };
    let text_width = |s: &str, size: f64| s.chars().count() as f64 * size * 0.56 * e;
    let title_y = 10.0 + 11.0 * e;
    let one_line = left + text_width(title, 13.0) + 24.0 + text_width(legend, 12.0) <= right;
    drawn.push(text(
        0.0,
        [left, title_y],
        title,
        13.0,
        TEXT_COLOR,
        Align::Left,
    ));
    drawn.push(if one_line {
        text(
            0.0,
            [right, title_y],
            legend,
            12.0,
            DIFF_COLOR,
            Align::Right,
        )
    } else {
        text(
            0.0,
            [left, title_y + 17.0 * e],
            legend,
            12.0,
            DIFF_COLOR,
            Align::Left,
        )
    });

    // Scale: a grid line and a label at every step; the zero line stands out.
    for v in scale.ticks() {
        let zero = v.abs() < 0.5 * scale.step;
        let v = if zero { 0.0 } else { v };
        let y = to_y(v);
        let (color, line_width) = if zero {
            (MUTED_COLOR, 1.5)
        } else {
            (GRID_COLOR, 1.0)
        };
        let mut line = Drawn::line(2.0, [left, y], [right, y], color, line_width);
        if !zero {
            line.paint = line.paint.dashed();
        }
        drawn.push(line);
        drawn.push(text(
            0.0,
            [left - 6.0, y],
            short_number(v),
            11.0,
            MUTED_COLOR,
            Align::Right,
        ));
    }

    for (g, (name, value, is_product)) in groups.iter().enumerate() {
        let x0 = left + band * g as f64;
        let inner = band * 0.84;
        let pad = 0.5 * (band - inner);
        let bar_w = inner / 4.0;
        // A faint panel behind each group; the products get a slightly warmer one.
        let panel_color: Rgb = if *is_product {
            [40, 38, 52]
        } else {
            [30, 36, 52]
        };
        drawn.push(Drawn {
            depth: 3.0,
            shape: Shape::Polygon {
                points: vec![
                    [x0 + 3.0, top],
                    [x0 + band - 3.0, top],
                    [x0 + band - 3.0, bottom],
                    [x0 + 3.0, bottom],
                ],
            },
            paint: Paint::fill(panel_color, 0.9),
        });
        let parts = components(*value);
        for (slot, index) in order.iter().enumerate() {
            let v = parts[*index];
            let color = component_color(*index);
            let bx = x0 + pad + bar_w * slot as f64;
            let (l, r) = (bx + 0.12 * bar_w, bx + 0.88 * bar_w);
            let cx = 0.5 * (l + r);
            let y = to_y(v);
            let marked = *is_product && differs[*index];
            if (y - zero_y).abs() < 1.5 {
                // A zero (or tiny) component: a short thick tick, so the bar is still visible.
                drawn.push(Drawn::line(1.0, [l, zero_y], [r, zero_y], color, 3.0));
            } else {
                let mut paint = Paint::fill(color, 0.92);
                if marked {
                    paint = paint.with_stroke(DIFF_COLOR, 1.0, 2.0).dashed();
                }
                drawn.push(Drawn {
                    depth: 1.0,
                    shape: Shape::Polygon {
                        points: vec![[l, zero_y], [r, zero_y], [r, y], [l, y]],
                    },
                    paint,
                });
            }
            // The value beside the bar's end, outside the bar.
            let above = v >= 0.0;
            let gap = 9.0 * e;
            let label_y = if above { y - gap } else { y + gap };
            let label = if marked {
                format!("{}*", short_number(v))
            } else {
                short_number(v)
            };
            drawn.push(text(
                0.0,
                [cx, label_y],
                label,
                10.5,
                if marked {
                    DIFF_COLOR
                } else {
                    lighten(color, 0.45)
                },
                Align::Center,
            ));
            // The component name under the chart.
            drawn.push(text(
                0.0,
                [cx, bottom + 12.0 * e],
                COMPONENT_NAMES[*index],
                12.0,
                lighten(color, 0.35),
                Align::Center,
            ));
        }
        drawn.push(text(
            0.0,
            [x0 + 0.5 * band, bottom + 31.0 * e],
            *name,
            16.0,
            TEXT_COLOR,
            Align::Center,
        ));
    }

    sort_far_to_near(&mut drawn);
    drawn
}

crate::record! {
    /// The quaternion-algebra scene's state as given: the link's parameters (README, "Links").
    pub struct AlgebraState, patch AlgebraPatch {
        /// The left factor `p = (s, v)` as `[w, x, y, z]` (any finite numbers, 0 included).
        p: [f64; 4] => "p",
        /// The right factor `q = (s', v')` as `[w, x, y, z]`.
        q: [f64; 4] => "q",
    }
}

crate::record! {
    /// For each component, whether `pq` and `qp` differ there (beyond rounding).
    pub struct Differs {
        w: bool => "w",
        x: bool => "x",
        y: bool => "y",
        z: bool => "z",
    }
}

crate::record! {
    /// One cell of the multiplication table of `1, i, j, k`: row `p`, column `q`.
    pub struct BasisCell {
        /// The names of the row's and the column's basis quaternions: `"1"`, `"i"`, `"j"`, `"k"`.
        row: String => "row",
        column: String => "column",
        /// The two basis quaternions, `[w, x, y, z]`: the state a click on the cell sets.
        p: [f64; 4] => "p",
        q: [f64; 4] => "q",
        /// Their product by name, from the Hamilton product: `"k"`, `"-k"`, `"-1"`, ...
        product: String => "product",
        /// Whether the current `p` and `q` are this cell's.
        current: bool => "current",
    }
}

crate::record! {
    /// The current `p` and `q` when both are basis quaternions: their names and products.
    pub struct BasisPair {
        p: String => "p",
        q: String => "q",
        /// `pq` and `qp` by name (`"k"` and `"-k"` for `p = i`, `q = j`).
        pq: String => "pq",
        qp: String => "qp",
    }
}

crate::record! {
    /// Every number the quaternion-algebra scene shows; quaternions as `[w, x, y, z]`.
    pub struct AlgebraReadouts {
        /// The factors `p` and `q`.
        p: [f64; 4] => "p",
        q: [f64; 4] => "q",
        /// `p + q`.
        sum: [f64; 4] => "sum",
        /// The Hamilton products `pq` and `qp`.
        pq: [f64; 4] => "pq",
        qp: [f64; 4] => "qp",
        /// `pq - qp = (0, 2 v x v')`.
        commutator: [f64; 4] => "commutator",
        /// `v x v'`, the cross product of the vector parts.
        cross: [f64; 3] => "cross",
        /// Where `pq` and `qp` differ.
        differs: Differs => "differs",
        /// Whether `pq = qp`.
        commute: bool => "commute",
        /// The lecture's matrix `P` of `p`, 16 numbers row by row, with `pq = P q`.
        left_matrix: [f64; 16] => "leftMatrix",
        /// `q*`, `|q|` and `|q|^2`.
        conjugate: [f64; 4] => "conjugate",
        norm: f64 => "norm",
        norm_squared: f64 => "normSquared",
        /// Whether `|q| = 1` (within `UNIT_TOLERANCE`), so that `q^-1 = q*`.
        unit: bool => "unit",
        /// `q^-1 = q* / |q|^2` and `q q^-1`: `null` for `q = 0`, with the reason in
        /// `inverseMessage`.
        inverse: Option<[f64; 4]> => "inverse",
        inverse_check: Option<[f64; 4]> => "inverseCheck",
        inverse_message: Option<String> => "inverseMessage",
        /// `u u' = (-v . v', v x v')` for the vector parts as pure quaternions.
        pure_product: [f64; 4] => "pureProduct",
        /// `s q` and `q s` with the real part `s` of `p`.
        scalar_product: [f64; 4] => "scalarProduct",
        scalar_product_reversed: [f64; 4] => "scalarProductReversed",
        /// The table of `1, i, j, k`, 16 cells row by row (rows `p`, columns `q`).
        basis_table: Vec<BasisCell> => "basisTable",
        /// `p` and `q` by name when both are basis quaternions, else `null`.
        basis_pair: Option<BasisPair> => "basisPair",
    }
}

impl AlgebraScene {
    /// The state after a preset, for the page to set (see [`AlgebraScene::preset_pair`]).
    pub fn preset_state(&self, preset: Preset) -> MathResult<AlgebraState> {
        let (p, q) = self.preset_pair(preset)?;
        Ok(AlgebraState {
            p: components(p),
            q: components(q),
        })
    }

    /// `p` and `q` by name when both are basis quaternions.
    pub fn basis_pair(&self) -> Option<BasisPair> {
        let (a, b) = (basis_of(self.p)?, basis_of(self.q)?);
        let name = |i: usize| BASIS_NAMES[i].to_string();
        Some(BasisPair {
            p: name(a),
            q: name(b),
            pq: basis_product(a, b)?,
            qp: basis_product(b, a)?,
        })
    }

    /// The multiplication table of `1, i, j, k` (see [`BasisCell`]).
    pub fn basis_table(&self) -> Vec<BasisCell> {
        let current = (basis_of(self.p), basis_of(self.q));
        let mut cells = Vec::with_capacity(16);
        for (a, b) in (0..4).flat_map(|a| (0..4).map(move |b| (a, b))) {
            let (Some(p), Some(q), Some(product)) = (basis(a), basis(b), basis_product(a, b))
            else {
                continue;
            };
            cells.push(BasisCell {
                row: BASIS_NAMES[a].to_string(),
                column: BASIS_NAMES[b].to_string(),
                p: components(p),
                q: components(q),
                product,
                current: current == (Some(a), Some(b)),
            });
        }
        cells
    }
}

fn given(name: &str, value: [f64; 4]) -> MathResult<DQuat> {
    let [w, x, y, z] = value;
    quat::check_finite(name, quaternion(w, x, y, z))
}

impl crate::scenes::Scene for AlgebraScene {
    type State = AlgebraState;
    type Patch = AlgebraPatch;
    type Readouts = AlgebraReadouts;

    fn set_xyzw(&mut self, xyzw: bool) {
        self.set_order(if xyzw {
            ComponentOrder::Xyzw
        } else {
            ComponentOrder::Wxyz
        });
    }

    fn state(&self) -> AlgebraState {
        AlgebraState {
            p: components(self.p),
            q: components(self.q),
        }
    }

    /// `p` and `q` together when both are given and the pair is good (so a link with a huge
    /// `p` and a small `q` works whatever the state before); else each on its own, `p` first.
    fn set_state(&mut self, patch: AlgebraPatch) -> Vec<crate::record::Refusal> {
        let mut r = crate::scenes::Refusals::default();
        if let (Some(p), Some(q)) = (patch.p, patch.q) {
            let pair = given("p", p).and_then(|p| Ok((p, given("q", q)?)));
            if let Ok((p, q)) = pair {
                if self.set_both(p, q).is_ok() {
                    return r.into_vec();
                }
            }
        }
        if let Some(p) = patch.p {
            r.check("p", given("p", p).and_then(|p| self.set(Factor::P, p)));
        }
        if let Some(q) = patch.q {
            r.check("q", given("q", q).and_then(|q| self.set(Factor::Q, q)));
        }
        r.into_vec()
    }

    fn readouts(&self) -> AlgebraReadouts {
        let [w, x, y, z] = self.differs();
        let c = self.cross();
        let inverse = self.inverse();
        AlgebraReadouts {
            p: components(self.p),
            q: components(self.q),
            sum: components(self.sum()),
            pq: components(self.pq()),
            qp: components(self.qp()),
            commutator: components(self.commutator()),
            cross: [c.x, c.y, c.z],
            differs: Differs { w, x, y, z },
            commute: self.commute(),
            left_matrix: self.left_matrix(),
            conjugate: components(self.conjugate()),
            norm: self.norm(),
            norm_squared: self.norm_squared(),
            unit: self.is_unit(),
            inverse: inverse.as_ref().ok().map(|q| components(*q)),
            inverse_check: self.inverse_check().ok().map(components),
            inverse_message: inverse.err().map(|e| e.to_string()),
            pure_product: components(self.pure_product()),
            scalar_product: components(self.scalar_product()),
            scalar_product_reversed: components(self.scalar_product_reversed()),
            basis_table: self.basis_table(),
            basis_pair: self.basis_pair(),
        }
    }

    fn frame(&self, view: &crate::picture::Viewport) -> MathResult<Vec<Drawn>> {
        Ok(AlgebraScene::frame(
            self,
            view.width,
            view.height,
            view.emphasis,
        ))
    }
}
