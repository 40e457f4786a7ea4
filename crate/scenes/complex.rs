//! The complex-numbers scene (`complex`): the complex plane with two draggable points `z1` and `z2`, their
//! sum (with the parallelogram), difference, product, quotient and the conjugate `z1*`, each an
//! arrow from the origin; the arcs that show the angles adding in the product; and
//! "multiply `z1` by `i`", a quarter turn.
//!
//! Pure math: the state, its validation, the readouts (every value from [`crate::complex`]) and
//! the shapes of one frame in CSS pixels (y down). The plane's origin is the centre of the
//! canvas; the view's `extent` is the distance in plane units from the centre to the nearer
//! edge. Plane angles are radians, counter-clockwise from the positive real axis, as in the
//! lecture; on screen that is clockwise in canvas angles, because y points down.

use std::f64::consts::{FRAC_PI_2, PI};

use crate::complex::Complex;
use crate::error::{finite, MathError, MathResult};
use crate::picture::{sort_far_to_near, Align, Drawn, Paint, Rgb, Shape, BACKGROUND};
use crate::scene::{check_viewport, lighten, ROTATION_AXIS_COLOR};

/// The colour of `z1` (orange).
pub const Z1_COLOR: Rgb = [255, 128, 64];
/// The colour of `z2` (sky blue).
pub const Z2_COLOR: Rgb = [77, 190, 255];
/// The colour of the sum `z1 + z2` (green).
pub const SUM_COLOR: Rgb = [94, 214, 126];
/// The colour of the difference `z1 - z2` (pink).
pub const DIFFERENCE_COLOR: Rgb = [255, 107, 168];
/// The colour of the product `z1 z2`: the rotation colour of the other scenes (yellow).
pub const PRODUCT_COLOR: Rgb = ROTATION_AXIS_COLOR;
/// The colour of the quotient `z1 / z2` (violet).
pub const QUOTIENT_COLOR: Rgb = [176, 140, 255];
/// The colour of the conjugate `z1*` (silver).
pub const CONJUGATE_COLOR: Rgb = [200, 208, 224];
/// The grid lines.
pub const GRID_COLOR: Rgb = [38, 46, 64];
/// The real and imaginary axes.
pub const AXIS_COLOR: Rgb = [128, 140, 166];
/// The unit circle `|z| = 1`.
pub const UNIT_CIRCLE_COLOR: Rgb = [150, 160, 186];

/// The smallest view: the unit circle with room around it.
pub const MIN_EXTENT: f64 = 1.5;
/// How much room `fit_view` leaves around the farthest shown point (for its label).
pub const FIT_MARGIN: f64 = 1.25;
/// A pointer within this many CSS pixels (times the emphasis) of a point picks it.
pub const PICK_RADIUS: f64 = 22.0;

/// One of the two points the user moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Point {
    Z1,
    Z2,
}

impl Point {
    /// `1` is `z1`, `2` is `z2`; anything else is `None`.
    pub fn from_number(n: u32) -> Option<Point> {
        match n {
            1 => Some(Point::Z1),
            2 => Some(Point::Z2),
            _ => None,
        }
    }

    /// `1` for `z1`, `2` for `z2`.
    pub fn number(self) -> u32 {
        match self {
            Point::Z1 => 1,
            Point::Z2 => 2,
        }
    }
}

/// A result that can be shown or hidden.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Operation {
    /// `z1 + z2`, with the dashed parallelogram.
    Sum,
    /// `z1 - z2`.
    Difference,
    /// `z1 z2`, with the angle arcs.
    Product,
    /// `z1 / z2`.
    Quotient,
    /// `z1*`, the mirror image of `z1` in the real axis.
    Conjugate,
}

impl Operation {
    /// Every result, in the order of the checkboxes.
    pub const ALL: [Operation; 5] = [
        Operation::Sum,
        Operation::Difference,
        Operation::Product,
        Operation::Quotient,
        Operation::Conjugate,
    ];

    /// `"sum"`, `"difference"`, `"product"`, `"quotient"` or `"conjugate"`.
    pub fn parse(name: &str) -> Option<Operation> {
        Operation::ALL.into_iter().find(|r| r.name() == name)
    }

    /// The name `parse` reads.
    pub fn name(self) -> &'static str {
        match self {
            Operation::Sum => "sum",
            Operation::Difference => "difference",
            Operation::Product => "product",
            Operation::Quotient => "quotient",
            Operation::Conjugate => "conjugate",
        }
    }

    fn index(self) -> usize {
        self as usize
    }

    /// Its label on the canvas.
    pub fn label(self) -> &'static str {
        match self {
            Operation::Sum => "z1+z2",
            Operation::Difference => "z1−z2",
            Operation::Product => "z1·z2",
            Operation::Quotient => "z1/z2",
            Operation::Conjugate => "z1*",
        }
    }

    /// Its colour on the canvas.
    pub fn color(self) -> Rgb {
        match self {
            Operation::Sum => SUM_COLOR,
            Operation::Difference => DIFFERENCE_COLOR,
            Operation::Product => PRODUCT_COLOR,
            Operation::Quotient => QUOTIENT_COLOR,
            Operation::Conjugate => CONJUGATE_COLOR,
        }
    }
}

/// Every number the scene shows, computed with the core's [`Complex`] (the page reads them as
/// [`ComplexReadouts`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    pub z1: Complex,
    pub z2: Complex,
    /// `(a + c) + (b + d)i`.
    pub sum: Complex,
    /// `(a - c) + (b - d)i`.
    pub difference: Complex,
    /// `(ac - bd) + (ad + bc)i`.
    pub product: Complex,
    /// `z1 / z2`, or why it is undefined (`z2 = 0`, or a result too large).
    pub quotient: MathResult<Complex>,
    /// `z1* = a - bi`.
    pub conjugate: Complex,
    /// The terms of the product and quotient formulas: `[ac, bd, ad, bc, c^2 + d^2, ac + bd,
    /// bc - ad]`.
    pub terms: [f64; 7],
    /// `(r1, theta1)`: `|z1|` and `arg z1` in (-pi, pi] (0 when `z1 = 0`).
    pub polar1: (f64, f64),
    /// `(r2, theta2)`.
    pub polar2: (f64, f64),
    /// `(|z1 z2|, arg(z1 z2))`.
    pub polar_product: (f64, f64),
    /// `theta1 + theta2`, not reduced: it can differ from `arg(z1 z2)` by `2 pi`.
    pub theta_sum: f64,
    /// `r1 r2`, which equals `|z1 z2|`: the lengths multiply.
    pub r1_r2: f64,
    /// `i^2 = (0, 1)(0, 1)`.
    pub i_squared: Complex,
    /// `z1 z1* = (a + bi)(a - bi)`, a real number.
    pub z1_z1_conjugate: Complex,
    /// `|z1|^2 = a^2 + b^2`.
    pub abs1_squared: f64,
    /// How many times `z1` was multiplied by `i` since it was last set.
    pub turns: u32,
    /// `z1` before those turns, `z1 (-i)^turns` (`None` without turns).
    pub before: Option<Complex>,
    /// `i^turns`.
    pub i_power: Complex,
    /// The angle of all those quarter turns, `turns pi/2` radians.
    pub turn_angle: f64,
}

/// The state of the complex-plane scene.
#[derive(Debug, Clone, PartialEq)]
pub struct ComplexScene {
    z1: Complex,
    z2: Complex,
    shown: [bool; 5],
    selected: Point,
    extent: f64,
    /// How many times `z1` was multiplied by `i` since it was last set (`z1` is after them).
    turns: u32,
}

/// The most quarter turns a state holds (a link replays no more).
pub const MAX_TURNS: u32 = 10_000;

/// The point names of a state's `selected`.
const POINT_NAMES: [&str; 2] = ["z1", "z2"];

impl Default for ComplexScene {
    /// `z1 = 2 + i`, `z2 = -1 + i`, every result shown, `z1` selected: the results land in
    /// different quadrants, so no two labels overlap.
    fn default() -> ComplexScene {
        let mut scene = ComplexScene {
            z1: Complex::new(2.0, 1.0),
            z2: Complex::new(-1.0, 1.0),
            shown: [true; 5],
            selected: Point::Z1,
            extent: 3.0,
            turns: 0,
        };
        scene.fit_view();
        scene
    }
}

fn finite_complex(what: &str, z: Complex) -> MathResult<Complex> {
    finite(what, z.re)?;
    finite(what, z.im)?;
    Ok(z)
}

/// `z (-i)^turns`: the point that `turns` quarter turns by `i` took to `z` (exact: each turn
/// back is a swap and a sign).
pub fn turn_back(z: Complex, turns: u32) -> Complex {
    let mut z = z;
    for _ in 0..turns % 4 {
        z = Complex::new(z.im, -z.re);
    }
    z
}

/// The smallest of `1, 1.5, 2, 3, 4, 6, 8` times a power of ten that is at least `value`.
fn nice_at_least(value: f64) -> f64 {
    const STEPS: [f64; 7] = [1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0];
    let power = 10f64.powf(value.log10().floor());
    for k in STEPS {
        if k * power >= value * (1.0 - 1e-12) {
            return k * power;
        }
    }
    10.0 * power
}

/// The largest of `1, 2, 5` times a power of ten that is at most `value`.
fn nice_at_most(value: f64) -> f64 {
    let power = 10f64.powf(value.log10().floor());
    for k in [5.0, 2.0, 1.0] {
        if k * power <= value * (1.0 + 1e-12) {
            return k * power;
        }
    }
    power
}

impl ComplexScene {
    /// The starting state (see `Default`).
    pub fn new() -> ComplexScene {
        ComplexScene::default()
    }

    /// The point `which`.
    pub fn z(&self, which: Point) -> Complex {
        match which {
            Point::Z1 => self.z1,
            Point::Z2 => self.z2,
        }
    }

    /// The readouts of `z1` and `z2` as they would be, rejecting any that is not finite.
    fn values_of(z1: Complex, z2: Complex, turns: u32) -> MathResult<Values> {
        let (a, b, c, d) = (z1.re, z1.im, z2.re, z2.im);
        let quotient = z1
            .div(z2)
            .and_then(|q| finite_complex("the quotient z1 / z2 of these inputs", q));
        let polar1 = z1.to_polar();
        let polar2 = z2.to_polar();
        let product = finite_complex("the product z1 z2 of these inputs", z1.mul(z2))?;
        let mut i_power = Complex::ONE;
        // i^4 = 1, so only the remainder of the count matters.
        for _ in 0..turns % 4 {
            i_power = i_power.mul(Complex::I);
        }
        let values = Values {
            z1,
            z2,
            sum: finite_complex("the sum z1 + z2 of these inputs", z1.add(z2))?,
            difference: finite_complex("the difference z1 - z2 of these inputs", z1.sub(z2))?,
            product,
            quotient,
            conjugate: z1.conjugate(),
            terms: [
                a * c,
                b * d,
                a * d,
                b * c,
                c * c + d * d,
                a * c + b * d,
                b * c - a * d,
            ],
            polar1,
            polar2,
            polar_product: product.to_polar(),
            theta_sum: polar1.1 + polar2.1,
            r1_r2: finite("r1 r2 of these inputs", polar1.0 * polar2.0)?,
            i_squared: Complex::I.mul(Complex::I),
            z1_z1_conjugate: finite_complex(
                "z1 z1* = |z1|^2 of these inputs",
                z1.mul(z1.conjugate()),
            )?,
            abs1_squared: finite("|z1|^2 of these inputs", polar1.0 * polar1.0)?,
            turns,
            before: (turns > 0).then(|| turn_back(z1, turns)),
            i_power,
            turn_angle: f64::from(turns) * FRAC_PI_2,
        };
        // The terms of the formulas overflow before the results do only in corner cases;
        // the formula shows them, so they must be numbers too.
        for term in values.terms {
            finite(
                "a term of the product or quotient formula for these inputs",
                term,
            )?;
        }
        Ok(values)
    }

    /// Every number the scene shows.
    pub fn values(&self) -> Values {
        // The state was validated when it was set, so this cannot fail; the fallback keeps the
        // signature simple without a panic.
        ComplexScene::values_of(self.z1, self.z2, self.turns).unwrap_or_else(|_| Values {
            z1: self.z1,
            z2: self.z2,
            sum: Complex::ZERO,
            difference: Complex::ZERO,
            product: Complex::ZERO,
            quotient: Err(MathError::ZeroComplexDivisor),
            conjugate: self.z1.conjugate(),
            terms: [0.0; 7],
            polar1: (0.0, 0.0),
            polar2: (0.0, 0.0),
            polar_product: (0.0, 0.0),
            theta_sum: 0.0,
            r1_r2: 0.0,
            i_squared: Complex::I.mul(Complex::I),
            z1_z1_conjugate: Complex::ZERO,
            abs1_squared: 0.0,
            turns: self.turns,
            before: None,
            i_power: Complex::ONE,
            turn_angle: 0.0,
        })
    }

    /// Sets `which` without refitting the view; on error nothing changes.
    fn put(&mut self, which: Point, z: Complex) -> MathResult<()> {
        let name = match which {
            Point::Z1 => "z1",
            Point::Z2 => "z2",
        };
        finite(&format!("the real part of {name}"), z.re)?;
        finite(&format!("the imaginary part of {name}"), z.im)?;
        let (z1, z2) = match which {
            Point::Z1 => (z, self.z2),
            Point::Z2 => (self.z1, z),
        };
        ComplexScene::values_of(z1, z2, 0)?;
        self.z1 = z1;
        self.z2 = z2;
        if which == Point::Z1 {
            self.turns = 0;
        }
        Ok(())
    }

    /// Sets `z1` or `z2` to `re + im i` (as typed) and fits the view to it.
    ///
    /// Errors: NaN or Infinity, or a value whose results overflow (e.g. `|z1|^2` for
    /// `|z1| > 1e154`), give [`MathError::NotFinite`]; the old state stays.
    pub fn set(&mut self, which: Point, re: f64, im: f64) -> MathResult<()> {
        self.put(which, Complex::new(re, im))?;
        self.fit_view();
        Ok(())
    }

    /// The point the arrow keys move.
    pub fn selected(&self) -> Point {
        self.selected
    }

    /// Chooses the point the arrow keys move.
    pub fn select(&mut self, which: Point) {
        self.selected = which;
    }

    /// Whether `result` is drawn.
    pub fn shown(&self, result: Operation) -> bool {
        self.shown[result.index()]
    }

    /// Shows or hides `result`, and fits the view to what is shown.
    pub fn set_shown(&mut self, result: Operation, shown: bool) {
        self.shown[result.index()] = shown;
        self.fit_view();
    }

    /// `z1 <- z1 i`: a quarter turn counter-clockwise (`i = cos 90deg + i sin 90deg`, length 1).
    /// Twice gives `z1 i^2 = -z1`, a half turn. The state counts the turns (`turns`), so `z1`
    /// before the first one is `z1 (-i)^turns`.
    ///
    /// Errors: none in practice (a quarter turn keeps every length); on error nothing changes.
    pub fn multiply_z1_by_i(&mut self) -> MathResult<()> {
        let turns = self.turns.saturating_add(1);
        let z1 = self.z1.mul(Complex::I);
        ComplexScene::values_of(z1, self.z2, turns)?;
        self.z1 = z1;
        self.turns = turns;
        self.fit_view();
        Ok(())
    }

    /// `z1` before the first of the current run of multiplications by `i`: `z1 (-i)^turns`.
    pub fn before_turns(&self) -> Option<Complex> {
        (self.turns > 0).then(|| turn_back(self.z1, self.turns))
    }

    /// The distance in plane units from the centre of the canvas to its nearer edge.
    pub fn extent(&self) -> f64 {
        self.extent
    }

    /// The spacing of the grid lines: 1, 2 or 5 times a power of ten, about a third of the
    /// extent.
    pub fn grid_step(&self) -> f64 {
        nice_at_most(self.extent / 2.5)
    }

    /// The step of a drag and of an arrow key: a tenth of the grid step.
    pub fn snap_step(&self) -> f64 {
        self.grid_step() / 10.0
    }

    /// Zooms so that `z1`, `z2` and every shown result fit with room for their labels: the
    /// smallest of 1.5, 2, 3, 4, 6, 8, 10, 15, ... that is at least `1.25 max(|re|, |im|)`.
    pub fn fit_view(&mut self) {
        let r = self.values();
        let mut points = vec![self.z1, self.z2];
        if let Some(before) = r.before {
            points.push(before);
        }
        for (result, z) in [
            (Operation::Sum, Ok(r.sum)),
            (Operation::Difference, Ok(r.difference)),
            (Operation::Product, Ok(r.product)),
            (Operation::Quotient, r.quotient.clone()),
            (Operation::Conjugate, Ok(r.conjugate)),
        ] {
            if let (true, Ok(z)) = (self.shown(result), z) {
                points.push(z);
            }
        }
        let farthest = points
            .iter()
            .map(|z| z.re.abs().max(z.im.abs()))
            .fold(0.0, f64::max);
        let extent = nice_at_least((farthest * FIT_MARGIN).max(MIN_EXTENT));
        if extent.is_finite() {
            self.extent = extent;
        }
    }

    /// Pixels per plane unit on a `width` x `height` canvas.
    pub fn scale(&self, width: f64, height: f64) -> f64 {
        0.5 * width.min(height) / self.extent
    }

    /// The screen point (CSS pixels, y down) of the plane point `z`.
    pub fn to_screen(&self, z: Complex, width: f64, height: f64) -> [f64; 2] {
        let s = self.scale(width, height);
        [0.5 * width + s * z.re, 0.5 * height - s * z.im]
    }

    /// The plane point under the screen point `(x, y)`.
    pub fn to_plane(&self, x: f64, y: f64, width: f64, height: f64) -> Complex {
        let s = self.scale(width, height);
        Complex::new((x - 0.5 * width) / s, (0.5 * height - y) / s)
    }

    /// The point within `PICK_RADIUS * emphasis` pixels of `(x, y)`, the nearer if both are;
    /// at equal distance the selected one.
    pub fn pick(&self, x: f64, y: f64, width: f64, height: f64, emphasis: f64) -> Option<Point> {
        let radius = PICK_RADIUS * emphasis.max(1.0);
        let distance = |which: Point| {
            let p = self.to_screen(self.z(which), width, height);
            (p[0] - x).hypot(p[1] - y)
        };
        let other = match self.selected {
            Point::Z1 => Point::Z2,
            Point::Z2 => Point::Z1,
        };
        [self.selected, other]
            .into_iter()
            .map(|which| (which, distance(which)))
            .filter(|(_, d)| *d <= radius)
            .fold(None, |best: Option<(Point, f64)>, (which, d)| match best {
                Some((_, bd)) if bd <= d => best,
                _ => Some((which, d)),
            })
            .map(|(which, _)| which)
    }

    fn snap(&self, z: Complex) -> Complex {
        // The step is m 10^p with m in {1, 2, 5}. Multiplying the integer k m by 10^p (or
        // dividing by 10^-p) gives the double nearest to the decimal, so 3 steps of 0.1 are
        // 0.3, not 0.30000000000000004.
        let step = self.snap_step();
        let p = step.log10().floor();
        let m = (step / 10f64.powf(p)).round();
        let snap = |v: f64| {
            let k = (v / step).round() * m;
            let snapped = if p < 0.0 {
                k / 10f64.powf(-p)
            } else {
                k * 10f64.powf(p)
            };
            if snapped.is_finite() {
                snapped + 0.0
            } else {
                v
            }
        };
        Complex::new(snap(z.re), snap(z.im))
    }

    /// Moves `which` to the plane point under the pointer at `(x, y)` (clamped to the canvas,
    /// snapped to a tenth of the grid step) and selects it. The view does not change while
    /// dragging; call `fit_view` when the drag ends.
    ///
    /// Errors: non-finite coordinates give [`MathError::NotFinite`]; the old state stays.
    pub fn drag_to(
        &mut self,
        which: Point,
        x: f64,
        y: f64,
        width: f64,
        height: f64,
    ) -> MathResult<()> {
        check_viewport(width, height, 1.0)?;
        let x = finite("the pointer x", x)?.clamp(0.0, width);
        let y = finite("the pointer y", y)?.clamp(0.0, height);
        let z = self.snap(self.to_plane(x, y, width, height));
        self.put(which, z)?;
        self.selected = which;
        Ok(())
    }

    /// Moves the selected point by `(dx, dy)` snap steps (the arrow keys: 1, or 10 with Shift),
    /// then fits the view.
    ///
    /// Errors: non-finite steps give [`MathError::NotFinite`]; the old state stays.
    pub fn nudge(&mut self, dx: f64, dy: f64) -> MathResult<()> {
        finite("the step right", dx)?;
        finite("the step up", dy)?;
        let step = self.snap_step();
        let z = self.z(self.selected);
        let moved = self.snap(Complex::new(z.re + dx * step, z.im + dy * step));
        self.put(self.selected, moved)?;
        self.fit_view();
        Ok(())
    }

    /// The shapes of one frame on a `width` x `height` canvas (CSS pixels), sorted far to near:
    /// the grid, the Re and Im axes with their numbers, the unit circle, the shown results as
    /// labelled arrows from the origin (the dashed parallelogram of the sum, the dashed
    /// difference `z2 -> z1`, the mirror line of the conjugate, the arcs of `theta1`, `theta2`
    /// and `theta1 + theta2` for the product), `z1` before its turns by `i`, and `z1`, `z2`
    /// with their handles (the selected one ringed).
    ///
    /// `emphasis` scales arrowheads, arc radii and label offsets (the renderer scales line
    /// widths and text).
    ///
    /// Errors: a viewport that is not positive and finite gives [`MathError::NotPositive`] or
    /// [`MathError::NotFinite`].
    pub fn frame(&self, width: f64, height: f64, emphasis: f64) -> MathResult<Vec<Drawn>> {
        check_viewport(width, height, 1.0)?;
        if finite("the emphasis", emphasis)? <= 0.0 {
            return Err(MathError::NotPositive {
                what: "the emphasis".to_string(),
            });
        }
        let mut pen = Pen {
            out: Vec::with_capacity(96),
            width,
            height,
            e: emphasis,
        };
        let r = self.values();
        let screen = |z: Complex| self.to_screen(z, width, height);
        let origin = screen(Complex::ZERO);
        self.grid(&mut pen, origin);

        // The unit circle |z| = 1.
        let s = self.scale(width, height);
        pen.out.push(Drawn {
            depth: 8.0,
            shape: Shape::Circle {
                center: origin,
                radius: s,
            },
            paint: Paint::stroke(UNIT_CIRCLE_COLOR, 1.5).dashed(),
        });
        let at = screen(Complex::from_polar(1.0, -PI / 3.0));
        pen.tag(
            7.0,
            [at[0] + 6.0 * emphasis, at[1] + 10.0 * emphasis],
            "|z| = 1",
            UNIT_CIRCLE_COLOR,
            Align::Left,
            12.0,
        );

        let z1 = screen(r.z1);
        let z2 = screen(r.z2);
        if self.shown(Operation::Sum) {
            let sum = screen(r.sum);
            let dashed = Paint::stroke(SUM_COLOR, 1.5).dashed();
            pen.out.push(Drawn {
                depth: 6.0,
                shape: Shape::Polyline {
                    points: vec![z1, sum, z2],
                },
                paint: dashed,
            });
            pen.arrow(
                4.0,
                origin,
                sum,
                Operation::Sum.color(),
                Operation::Sum.label(),
            );
        }
        if self.shown(Operation::Difference) {
            pen.out.push(Drawn {
                depth: 6.0,
                shape: Shape::Polyline {
                    points: vec![z2, z1],
                },
                paint: Paint::stroke(DIFFERENCE_COLOR, 1.5).dashed(),
            });
            let difference = screen(r.difference);
            pen.arrow(
                4.0,
                origin,
                difference,
                Operation::Difference.color(),
                Operation::Difference.label(),
            );
        }
        if self.shown(Operation::Conjugate) {
            let conjugate = screen(r.conjugate);
            pen.out.push(Drawn {
                depth: 6.0,
                shape: Shape::Polyline {
                    points: vec![z1, conjugate],
                },
                paint: Paint::stroke(CONJUGATE_COLOR, 1.2).dashed(),
            });
            pen.arrow(
                4.0,
                origin,
                conjugate,
                Operation::Conjugate.color(),
                Operation::Conjugate.label(),
            );
        }
        if self.shown(Operation::Quotient) {
            match &r.quotient {
                Ok(q) => pen.arrow(
                    4.0,
                    origin,
                    screen(*q),
                    Operation::Quotient.color(),
                    Operation::Quotient.label(),
                ),
                Err(_) => pen.tag(
                    1.0,
                    [12.0 * emphasis, 16.0 * emphasis],
                    "z1/z2 undefined: z2 = 0",
                    QUOTIENT_COLOR,
                    Align::Left,
                    14.0,
                ),
            }
        }
        if self.shown(Operation::Product) {
            // theta1, theta2 and theta1 + theta2 at growing radii: the angles add.
            if r.polar1.0 > 0.0 && r.polar2.0 > 0.0 {
                let (rho1, rho2, rho3) = arc_radii(
                    r.polar1.0 * s,
                    r.polar2.0 * s,
                    r.polar_product.0 * s,
                    emphasis,
                );
                for (sweep, radius, color, text) in [
                    (r.polar1.1, rho1, Z1_COLOR, "θ1"),
                    (r.polar2.1, rho2, Z2_COLOR, "θ2"),
                    (r.theta_sum, rho3, PRODUCT_COLOR, "θ1+θ2"),
                ] {
                    pen.arc(origin, radius, 0.0, sweep, color, text);
                }
            }
            pen.arrow(
                4.0,
                origin,
                screen(r.product),
                Operation::Product.color(),
                Operation::Product.label(),
            );
        }
        if let Some(before) = r.before {
            let b = screen(before);
            pen.out.push(Drawn {
                depth: 5.0,
                shape: Shape::Polyline {
                    points: vec![origin, b],
                },
                paint: Paint::stroke(Z1_COLOR, 2.0).dashed(),
            });
            // Near the tip, on the clockwise side (the turn goes the other way), away from
            // the label of the tip and from the product's arcs near the origin.
            let u = Pen::direction(origin, b);
            let along = 0.85 * (b[0] - origin[0]).hypot(b[1] - origin[1]);
            let side = 14.0 * emphasis;
            let at = [
                origin[0] + u[0] * along - u[1] * side,
                origin[1] + u[1] * along + u[0] * side,
            ];
            pen.tag(
                1.0,
                at,
                "z1 before",
                lighten(Z1_COLOR, 0.2),
                Align::Center,
                12.0,
            );
            let turned = f64::from(self.turns % 4) * FRAC_PI_2;
            let sweep = if self.turns % 4 == 0 && self.turns > 0 {
                2.0 * PI
            } else {
                turned
            };
            let text = format!("×i{}", superscript(self.turns));
            pen.arc(
                origin,
                (0.7 * before.abs() * s).max(18.0 * emphasis),
                before.arg(),
                sweep,
                Z1_COLOR,
                &text,
            );
        }

        // z1 and z2 on top, with their handles.
        pen.arrow(2.0, origin, z2, Z2_COLOR, "z2");
        pen.arrow(2.0, origin, z1, Z1_COLOR, "z1");
        for (which, p, color) in [(Point::Z2, z2, Z2_COLOR), (Point::Z1, z1, Z1_COLOR)] {
            if which == self.selected {
                pen.out.push(Drawn {
                    depth: 1.5,
                    shape: Shape::Circle {
                        center: p,
                        radius: 12.0 * emphasis,
                    },
                    paint: Paint::stroke([255, 255, 255], 2.0),
                });
            }
            pen.out.push(Drawn {
                depth: 1.5,
                shape: Shape::Circle {
                    center: p,
                    radius: 7.0 * emphasis,
                },
                paint: Paint::fill(color, 1.0).with_stroke(BACKGROUND, 1.0, 2.0),
            });
        }

        let mut out = pen.out;
        sort_far_to_near(&mut out);
        Ok(out)
    }

    fn grid(&self, pen: &mut Pen, origin: [f64; 2]) {
        let (width, height, e) = (pen.width, pen.height, pen.e);
        let step = self.grid_step();
        let s = self.scale(width, height);
        let half_w = 0.5 * width / s;
        let half_h = 0.5 * height / s;
        let lines = |half: f64| {
            let n = (half / step).floor() as i64;
            (-n..=n).filter(|k| k.unsigned_abs() <= 200)
        };
        for k in lines(half_w) {
            let x = origin[0] + k as f64 * step * s;
            if k != 0 {
                pen.out
                    .push(Drawn::line(10.0, [x, 0.0], [x, height], GRID_COLOR, 1.0));
                let text = number_label(k as f64 * step, "");
                if x < 16.0 * e || x > width - 16.0 * e {
                    continue;
                }
                pen.plain(
                    7.5,
                    [x, origin[1] + 13.0 * e],
                    &text,
                    AXIS_COLOR,
                    Align::Center,
                    11.0,
                );
            }
        }
        for k in lines(half_h) {
            let y = origin[1] - k as f64 * step * s;
            if k != 0 {
                pen.out
                    .push(Drawn::line(10.0, [0.0, y], [width, y], GRID_COLOR, 1.0));
                let text = number_label(k as f64 * step, "i");
                if y < 12.0 * e || y > height - 12.0 * e {
                    continue;
                }
                pen.plain(
                    7.5,
                    [origin[0] - 6.0 * e, y],
                    &text,
                    AXIS_COLOR,
                    Align::Right,
                    11.0,
                );
            }
        }
        pen.out.push(Drawn::line(
            9.0,
            [0.0, origin[1]],
            [width, origin[1]],
            AXIS_COLOR,
            1.5,
        ));
        pen.out.push(Drawn::line(
            9.0,
            [origin[0], 0.0],
            [origin[0], height],
            AXIS_COLOR,
            1.5,
        ));
        pen.tag(
            7.0,
            [width - 10.0 * e, origin[1] - 13.0 * e],
            "Re",
            lighten(AXIS_COLOR, 0.4),
            Align::Right,
            15.0,
        );
        pen.tag(
            7.0,
            [origin[0] + 10.0 * e, 14.0 * e],
            "Im",
            lighten(AXIS_COLOR, 0.4),
            Align::Left,
            15.0,
        );
    }
}

crate::record! {
    /// The complex-numbers scene's state as given: the link's parameters (README, "Links").
    pub struct ComplexState, patch ComplexPatch {
        /// `z1` as `[re, im]`, as shown (after its turns by `i`).
        z1: [f64; 2] => "z1",
        /// `z2` as `[re, im]`.
        z2: [f64; 2] => "z2",
        /// How often "Multiply z1 by i" was pressed since `z1` was last set (0 to 10000): `z1`
        /// before them is `z1 (-i)^turns`. Setting `z1` without `turns` starts afresh at 0.
        turns: f64 => "turns",
        /// The point the arrow keys move: `z1` or `z2`.
        selected: String => "selected",
        /// Whether each result is drawn.
        sum: bool => "sum",
        difference: bool => "difference",
        product: bool => "product",
        quotient: bool => "quotient",
        conjugate: bool => "conjugate",
    }
}

crate::record! {
    /// The terms of the product and quotient formulas of `z1 = a + bi`, `z2 = c + di`.
    pub struct ComplexTerms {
        ac: f64 => "ac",
        bd: f64 => "bd",
        ad: f64 => "ad",
        bc: f64 => "bc",
        /// `c^2 + d^2`, the quotient's denominator.
        denominator: f64 => "denominator",
        /// `ac + bd`, the numerator of the quotient's real part.
        real_top: f64 => "realTop",
        /// `bc - ad`, the numerator of its imaginary part.
        imag_top: f64 => "imagTop",
    }
}

crate::record! {
    /// Every number the complex-numbers scene shows: complex numbers as `[re, im]`, polar forms
    /// as `[r, theta]` (radians, theta in (-pi, pi], 0 for the zero vector).
    pub struct ComplexReadouts {
        z1: [f64; 2] => "z1",
        z2: [f64; 2] => "z2",
        sum: [f64; 2] => "sum",
        difference: [f64; 2] => "difference",
        product: [f64; 2] => "product",
        /// `z1 / z2`, `null` when undefined (then `quotientError` says why).
        quotient: Option<[f64; 2]> => "quotient",
        quotient_error: Option<String> => "quotientError",
        conjugate: [f64; 2] => "conjugate",
        terms: ComplexTerms => "terms",
        polar1: [f64; 2] => "polar1",
        polar2: [f64; 2] => "polar2",
        polar_product: [f64; 2] => "polarProduct",
        /// `theta1 + theta2`, not reduced: it can differ from `arg(z1 z2)` by `2 pi`.
        theta_sum: f64 => "thetaSum",
        /// `r1 r2 = |z1 z2|`.
        r1_r2: f64 => "r1r2",
        /// The quotient in polar form, `z1 / z2 = (r1/r2)[cos(theta1 - theta2) + i sin(theta1 -
        /// theta2)]`: `r1 / r2` (`null` when `z2 = 0`) and `theta1 - theta2`, not reduced (it can
        /// differ from `arg(z1 / z2)` by `2 pi`), radians.
        r1_over_r2: Option<f64> => "r1OverR2",
        theta_difference: f64 => "thetaDifference",
        /// `cos theta1 + i sin theta1`, the unit complex number of `z1`'s direction (`1` for
        /// `z1 = 0`): the real scalar `r1` times it is `z1` (scalar multiplication,
        /// `k(a + bi) = ka + kbi`).
        unit1: [f64; 2] => "unit1",
        /// `i^2 = (0, 1)(0, 1)`.
        i_squared: [f64; 2] => "iSquared",
        /// `z1 z1*`, a real number, and `|z1|^2`.
        z1_z1_conjugate: [f64; 2] => "z1z1Conjugate",
        abs1_squared: f64 => "abs1Squared",
        /// The turns by `i`, `i^turns`, the angle `turns pi/2` and `z1` before them (`null`
        /// without turns).
        turns: f64 => "turns",
        i_power: [f64; 2] => "iPower",
        turn_angle: f64 => "turnAngle",
        before: Option<[f64; 2]> => "before",
        /// The view: plane units from the centre to the nearer edge, and the grid step.
        extent: f64 => "extent",
        grid_step: f64 => "gridStep",
    }
}

fn pair(z: Complex) -> [f64; 2] {
    [z.re, z.im]
}

impl ComplexScene {
    fn set_point(&mut self, which: Point, [re, im]: [f64; 2]) -> MathResult<()> {
        self.put(which, Complex::new(re, im))
    }

    fn set_turns(&mut self, turns: f64) -> Result<(), String> {
        if !(turns.is_finite()
            && turns.fract() == 0.0
            && (0.0..=f64::from(MAX_TURNS)).contains(&turns))
        {
            return Err(format!(
                "turns must be a whole number from 0 to {MAX_TURNS}, not {}",
                crate::decimal::display(turns)
            ));
        }
        // Lossless: a whole number in 0..=MAX_TURNS.
        self.turns = turns as u32;
        Ok(())
    }
}

impl crate::scenes::Scene for ComplexScene {
    type State = ComplexState;
    type Patch = ComplexPatch;
    type Readouts = ComplexReadouts;

    fn state(&self) -> ComplexState {
        let shown = |o: Operation| self.shown(o);
        ComplexState {
            z1: pair(self.z1),
            z2: pair(self.z2),
            turns: f64::from(self.turns),
            selected: POINT_NAMES[self.selected.number() as usize - 1].to_string(),
            sum: shown(Operation::Sum),
            difference: shown(Operation::Difference),
            product: shown(Operation::Product),
            quotient: shown(Operation::Quotient),
            conjugate: shown(Operation::Conjugate),
        }
    }

    /// `z1` and `z2` are checked in that order (each with the other as it is then); `turns`
    /// applies to the `z1` after that. The view then fits what is shown.
    fn set_state(&mut self, p: ComplexPatch) -> Vec<crate::record::Refusal> {
        use crate::scenes::{choice_index, Refusals};
        let mut r = Refusals::default();
        if let Some(z) = p.z1 {
            r.check("z1", self.set_point(Point::Z1, z));
        }
        if let Some(z) = p.z2 {
            r.check("z2", self.set_point(Point::Z2, z));
        }
        if let Some(turns) = p.turns {
            if let Err(e) = self.set_turns(turns) {
                r.say("turns", e);
            }
        }
        if let Some(name) = p.selected {
            match choice_index("the selected point", &POINT_NAMES, &name) {
                Ok(0) => self.selected = Point::Z1,
                Ok(_) => self.selected = Point::Z2,
                Err(e) => r.say("selected", e),
            }
        }
        for (operation, shown) in [
            (Operation::Sum, p.sum),
            (Operation::Difference, p.difference),
            (Operation::Product, p.product),
            (Operation::Quotient, p.quotient),
            (Operation::Conjugate, p.conjugate),
        ] {
            if let Some(shown) = shown {
                self.shown[operation.index()] = shown;
            }
        }
        self.fit_view();
        r.into_vec()
    }

    fn readouts(&self) -> ComplexReadouts {
        let v = self.values();
        let [ac, bd, ad, bc, denominator, real_top, imag_top] = v.terms;
        let polar = |(r, theta): (f64, f64)| [r, theta];
        ComplexReadouts {
            z1: pair(v.z1),
            z2: pair(v.z2),
            sum: pair(v.sum),
            difference: pair(v.difference),
            product: pair(v.product),
            quotient: v.quotient.as_ref().ok().map(|q| pair(*q)),
            quotient_error: v.quotient.as_ref().err().map(|e| e.to_string()),
            conjugate: pair(v.conjugate),
            terms: ComplexTerms {
                ac,
                bd,
                ad,
                bc,
                denominator,
                real_top,
                imag_top,
            },
            polar1: polar(v.polar1),
            polar2: polar(v.polar2),
            polar_product: polar(v.polar_product),
            theta_sum: v.theta_sum,
            r1_r2: v.r1_r2,
            r1_over_r2: (v.polar2.0 > 0.0)
                .then(|| v.polar1.0 / v.polar2.0)
                .filter(|r| r.is_finite()),
            theta_difference: v.polar1.1 - v.polar2.1,
            unit1: [v.polar1.1.cos(), v.polar1.1.sin()],
            i_squared: pair(v.i_squared),
            z1_z1_conjugate: pair(v.z1_z1_conjugate),
            abs1_squared: v.abs1_squared,
            turns: f64::from(v.turns),
            i_power: pair(v.i_power),
            turn_angle: v.turn_angle,
            before: v.before.map(pair),
            extent: self.extent,
            grid_step: self.grid_step(),
        }
    }

    fn frame(&self, view: &crate::picture::Viewport) -> MathResult<Vec<Drawn>> {
        ComplexScene::frame(self, view.width, view.height, view.emphasis)
    }
}

/// The radii (pixels) of the arcs of `theta1`, `theta2` and `theta1 + theta2`, given the
/// lengths on screen of `z1`, `z2` and `z1 z2`: each arc about halfway along its own arrow, and
/// always at different radii (at least 10 pixels apart, growing outwards in that order).
pub fn arc_radii(len1: f64, len2: f64, len_product: f64, emphasis: f64) -> (f64, f64, f64) {
    let gap = 10.0 * emphasis.max(1.0);
    let rho1 = (0.5 * len1).clamp(14.0, 40.0 * emphasis);
    let rho2 = (0.5 * len2).clamp(14.0, 56.0 * emphasis).max(rho1 + gap);
    let rho3 = (0.5 * len_product).max(rho2 + gap);
    (rho1, rho2, rho3)
}

/// `n` in superscript digits: `²` for 2.
fn superscript(n: u32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    n.to_string()
        .chars()
        .map(|c| c.to_digit(10).map_or(c, |d| DIGITS[d as usize]))
        .collect()
}

/// A grid number: `2`, `-0.5`, `2e6`; with the unit `i`: `i`, `-i`, `2i`.
fn number_label(value: f64, unit: &str) -> String {
    let v = value + 0.0;
    let text = if v != 0.0 && (v.abs() >= 1e5 || v.abs() < 1e-3) {
        crate::decimal::shortest_exponent(v)
    } else {
        // At most 3 decimals, without trailing zeros.
        let t = crate::decimal::fixed(v, 3);
        let t = t.trim_end_matches('0').trim_end_matches('.').to_string();
        t.replace('-', "−")
    };
    match (unit, text.as_str()) {
        ("i", "1") => "i".to_string(),
        ("i", "−1") => "−i".to_string(),
        _ => format!("{text}{unit}"),
    }
}

/// Collects shapes with the scene's sizes.
struct Pen {
    out: Vec<Drawn>,
    width: f64,
    height: f64,
    e: f64,
}

impl Pen {
    /// A text with a dark outline, readable over lines.
    fn tag(&mut self, depth: f64, at: [f64; 2], text: &str, color: Rgb, align: Align, size: f64) {
        let mut d = Drawn::text(depth, at, text, size, color, align);
        d.paint = d.paint.with_stroke(BACKGROUND, 1.0, 4.0);
        self.out.push(d);
    }

    /// A text without the outline (cheaper to draw), for the grid numbers beside the axes.
    fn plain(&mut self, depth: f64, at: [f64; 2], text: &str, color: Rgb, align: Align, size: f64) {
        self.out
            .push(Drawn::text(depth, at, text, size, color, align));
    }

    fn inside(&self, p: [f64; 2], margin: f64) -> bool {
        p[0] >= margin
            && p[0] <= self.width - margin
            && p[1] >= margin
            && p[1] <= self.height - margin
    }

    /// Where the arrow from `from` to `to` leaves the canvas (inset by `margin`), or `to`.
    fn clip(&self, from: [f64; 2], to: [f64; 2], margin: f64) -> [f64; 2] {
        if self.inside(to, margin) {
            return to;
        }
        let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
        let mut t = 1.0_f64;
        for (d, p, lo, hi) in [
            (dx, from[0], margin, self.width - margin),
            (dy, from[1], margin, self.height - margin),
        ] {
            if d > 0.0 {
                t = t.min((hi - p) / d);
            } else if d < 0.0 {
                t = t.min((lo - p) / d);
            }
        }
        let t = t.clamp(0.0, 1.0);
        [from[0] + t * dx, from[1] + t * dy]
    }

    fn direction(from: [f64; 2], to: [f64; 2]) -> [f64; 2] {
        let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
        let len = dx.hypot(dy);
        if len > 1e-9 {
            [dx / len, dy / len]
        } else {
            [0.0, -1.0]
        }
    }

    fn label_point(&self, from: [f64; 2], tip: [f64; 2]) -> [f64; 2] {
        let u = Pen::direction(from, tip);
        [tip[0] + u[0] * 14.0 * self.e, tip[1] + u[1] * 14.0 * self.e]
    }

    fn label_align(&self, from: [f64; 2], tip: [f64; 2]) -> Align {
        let u = Pen::direction(from, tip);
        if u[0] > 0.35 {
            Align::Left
        } else if u[0] < -0.35 {
            Align::Right
        } else {
            Align::Center
        }
    }

    /// A labelled arrow from `from` to `to`; if `to` is off the canvas the arrow stops at the
    /// edge and the label says "(off view)".
    fn arrow(&mut self, depth: f64, from: [f64; 2], to: [f64; 2], color: Rgb, text: &str) {
        let e = self.e;
        let tip = self.clip(from, to, 18.0 * e);
        let off_view = tip != to;
        let (dx, dy) = (tip[0] - from[0], tip[1] - from[1]);
        let len = dx.hypot(dy);
        if len < 1.0 {
            self.out.push(Drawn::dot(depth, tip, 4.0 * e, color));
        } else {
            let u = [dx / len, dy / len];
            let head = (12.0 * e).min(0.6 * len);
            let base = [tip[0] - u[0] * head, tip[1] - u[1] * head];
            let n = [-u[1] * 0.5 * head, u[0] * 0.5 * head];
            self.out.push(Drawn::line(depth, from, base, color, 3.0));
            self.out.push(Drawn {
                depth,
                shape: Shape::Polygon {
                    points: vec![
                        tip,
                        [base[0] + n[0], base[1] + n[1]],
                        [base[0] - n[0], base[1] - n[1]],
                    ],
                },
                paint: Paint::fill(color, 1.0),
            });
        }
        if off_view {
            // Beside the tip and towards the inside, so the whole label stays on the canvas.
            let u = Pen::direction(from, tip);
            let at = [
                tip[0] - u[0] * 20.0 * e - u[1] * 16.0 * e,
                tip[1] - u[1] * 20.0 * e + u[0] * 16.0 * e,
            ];
            let align = match self.label_align(from, tip) {
                Align::Left => Align::Right,
                Align::Right => Align::Left,
                Align::Center => Align::Center,
            };
            let label = format!("{text} (off view)");
            self.tag(0.5, at, &label, lighten(color, 0.25), align, 15.0);
        } else {
            let at = self.label_point(from, tip);
            let align = self.label_align(from, tip);
            self.tag(0.5, at, text, lighten(color, 0.25), align, 15.0);
        }
    }

    /// An arc about `center` from the plane angle `from` sweeping `sweep` (radians,
    /// counter-clockwise positive), labelled at its middle.
    fn arc(
        &mut self,
        center: [f64; 2],
        radius: f64,
        from: f64,
        sweep: f64,
        color: Rgb,
        text: &str,
    ) {
        if sweep.abs() < 1e-9 {
            return;
        }
        // Screen angles grow clockwise (y down): the plane angle a is the screen angle -a.
        self.out.push(Drawn {
            depth: 5.0,
            shape: Shape::Arc {
                center,
                radius,
                start: -from,
                end: -(from + sweep),
                counterclockwise: sweep > 0.0,
            },
            paint: Paint::stroke(color, 2.5),
        });
        // A small arrowhead at the end shows the direction of the turn.
        let end = from + sweep;
        let tip = [
            center[0] + radius * end.cos(),
            center[1] - radius * end.sin(),
        ];
        let tangent = if sweep > 0.0 {
            [-end.sin(), -end.cos()]
        } else {
            [end.sin(), end.cos()]
        };
        let head = 7.0 * self.e;
        let base = [tip[0] - tangent[0] * head, tip[1] - tangent[1] * head];
        let n = [-tangent[1] * 0.5 * head, tangent[0] * 0.5 * head];
        self.out.push(Drawn {
            depth: 5.0,
            shape: Shape::Polygon {
                points: vec![
                    tip,
                    [base[0] + n[0], base[1] + n[1]],
                    [base[0] - n[0], base[1] - n[1]],
                ],
            },
            paint: Paint::fill(color, 1.0),
        });
        let middle = from + 0.5 * sweep;
        let at = [
            center[0] + (radius + 11.0 * self.e) * middle.cos(),
            center[1] - (radius + 11.0 * self.e) * middle.sin(),
        ];
        let align = if middle.cos() > 0.35 {
            Align::Left
        } else if middle.cos() < -0.35 {
            Align::Right
        } else {
            Align::Center
        };
        self.tag(3.0, at, text, lighten(color, 0.25), align, 12.0);
    }
}
