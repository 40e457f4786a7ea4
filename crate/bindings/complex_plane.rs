//! Scene 1, complex numbers, as a scene class: the complex plane with the draggable points
//! `z1` and `z2` and the results of the lecture's four operations and the conjugate.

use js_sys::{Object, Reflect};
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::surface::Surface;
use super::{array, finite_all, js};
use crate::complex::Complex;
use crate::scenes::complex_plane::{ComplexPlane, Operation, Point, Preset};

fn point(which: u32) -> Result<Point, JsError> {
    Point::from_number(which)
        .ok_or_else(|| JsError::new("the point must be 1 (for z1) or 2 (for z2)"))
}

fn operation(name: &str) -> Result<Operation, JsError> {
    Operation::parse(name).ok_or_else(|| {
        JsError::new(&format!(
            "unknown result \"{name}\": use sum, difference, product, quotient or conjugate"
        ))
    })
}

fn pair(z: Complex) -> JsValue {
    array(&[z.re, z.im]).into()
}

fn set(object: &Object, key: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(object, &JsValue::from_str(key), value)
        .map(|_| ())
        .map_err(|_| JsError::new("could not build the readouts object"))
}

/// The complex plane of the lecture's first part: `z1` and `z2` as 2D vectors, their sum,
/// difference, product, quotient and the conjugate `z1*` as arrows from the origin, and
/// multiplication as rotation (the angles add, the lengths multiply). Drawn on the 2D context
/// the page passes in.
///
/// Points are numbered `1` (`z1`) and `2` (`z2`). Screen positions are CSS pixels from the
/// canvas's top-left corner, y down; plane angles are radians, counter-clockwise from the
/// positive real axis.
#[wasm_bindgen]
pub struct ComplexPlaneScene {
    surface: Surface,
    plane: ComplexPlane,
}

#[wasm_bindgen]
impl ComplexPlaneScene {
    /// `new ComplexPlaneScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS
    /// pixels. Starts with `z1 = 2 + i`, `z2 = -1 + i` and every result shown.
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<ComplexPlaneScene, JsError> {
        Ok(ComplexPlaneScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            plane: ComplexPlane::new(),
        })
    }

    /// Sets `z1` to `re + im i` and zooms to fit. Throws for NaN, Infinity or a value whose
    /// results overflow (e.g. `|z1|^2` for `|z1| > 1e154`); the old value stays.
    ///
    /// Example: `setZ1(1, 2)` with `z2 = 3 + 4i` gives the product `-5 + 10i`.
    #[wasm_bindgen(js_name = setZ1)]
    pub fn set_z1(&mut self, re: f64, im: f64) -> Result<(), JsError> {
        self.plane.set(Point::Z1, re, im).map_err(js)
    }

    /// Sets `z2` to `re + im i` and zooms to fit. `z2 = 0` is allowed: only the quotient is
    /// then undefined. Throws like `setZ1`; the old value stays.
    #[wasm_bindgen(js_name = setZ2)]
    pub fn set_z2(&mut self, re: f64, im: f64) -> Result<(), JsError> {
        self.plane.set(Point::Z2, re, im).map_err(js)
    }

    /// Which point is within reach of the pointer at `(x, y)` (CSS pixels): `1` for `z1`, `2`
    /// for `z2`, `0` for none. The nearer one wins; at equal distance the selected one.
    pub fn pick(&self, x: f64, y: f64) -> u32 {
        let v = self.surface.view;
        if !(x.is_finite() && y.is_finite()) {
            return 0;
        }
        self.plane
            .pick(x, y, v.width, v.height, v.emphasis)
            .map_or(0, Point::number)
    }

    /// Moves point `which` (1 or 2) under the pointer at `(x, y)` (CSS pixels, clamped to the
    /// canvas, snapped to a tenth of the grid step) and selects it. The view stays put during a
    /// drag: call `fitView()` when it ends. Throws for another `which` or non-finite
    /// coordinates; the old state stays.
    #[wasm_bindgen(js_name = dragTo)]
    pub fn drag_to(&mut self, which: u32, x: f64, y: f64) -> Result<(), JsError> {
        let v = self.surface.view;
        self.plane
            .drag_to(point(which)?, x, y, v.width, v.height)
            .map_err(js)
    }

    /// Zooms so that `z1`, `z2` and every shown result are in view.
    #[wasm_bindgen(js_name = fitView)]
    pub fn fit_view(&mut self) {
        self.plane.fit_view();
    }

    /// Chooses the point the arrow keys move: 1 (`z1`) or 2 (`z2`).
    pub fn select(&mut self, which: u32) -> Result<(), JsError> {
        self.plane.select(point(which)?);
        Ok(())
    }

    /// The point the arrow keys move: 1 or 2.
    #[wasm_bindgen(getter)]
    pub fn selected(&self) -> u32 {
        self.plane.selected().number()
    }

    /// Moves the selected point by `(dx, dy)` steps of a tenth of the grid step (right and up
    /// are positive). Throws for non-finite steps; the old state stays.
    pub fn nudge(&mut self, dx: f64, dy: f64) -> Result<(), JsError> {
        self.plane.nudge(dx, dy).map_err(js)
    }

    /// `z1 <- z1 i`: turns `z1` a quarter turn counter-clockwise. Twice: `i^2 = -1`, a half
    /// turn.
    #[wasm_bindgen(js_name = multiplyZ1ByI)]
    pub fn multiply_z1_by_i(&mut self) -> Result<(), JsError> {
        self.plane.multiply_z1_by_i().map_err(js)
    }

    /// Shows or hides a result: `"sum"`, `"difference"`, `"product"`, `"quotient"` or
    /// `"conjugate"`. Throws for another name.
    #[wasm_bindgen(js_name = setShown)]
    pub fn set_shown(&mut self, name: &str, shown: bool) -> Result<(), JsError> {
        self.plane.set_shown(operation(name)?, shown);
        Ok(())
    }

    /// Whether a result (named as in `setShown`) is drawn.
    #[wasm_bindgen(js_name = isShown)]
    pub fn is_shown(&self, name: &str) -> Result<bool, JsError> {
        Ok(self.plane.shown(operation(name)?))
    }

    /// Applies a classic case: `"i-times-i"` (`z1 = z2 = i`), `"textbook-product"`
    /// (`(1 + 2i)(3 + 4i) = -5 + 10i`), `"unit-rotation"` (`z2 = cos 60deg + i sin 60deg` turns
    /// `z1 = 2 + 0.5i`), `"zero-divisor"` (`z2 = 0`) or `"reset"`. Throws for another name.
    pub fn preset(&mut self, name: &str) -> Result<(), JsError> {
        let preset = Preset::parse(name).ok_or_else(|| {
            JsError::new(&format!(
                "unknown preset \"{name}\": use i-times-i, textbook-product, unit-rotation, zero-divisor or reset"
            ))
        })?;
        self.plane.apply(preset);
        Ok(())
    }

    /// The start: `z1 = 2 + i`, `z2 = -1 + i`, every result shown, `z1` selected.
    pub fn reset(&mut self) {
        self.plane.apply(Preset::Reset);
    }

    /// Every number the scene shows, as a plain object (no wasm-bindgen objects to free):
    /// complex numbers as `[re, im]`, polar forms as `[r, theta]` (radians, theta in
    /// (-pi, pi]).
    ///
    /// `{ z1, z2, sum, difference, product, conjugate, quotient ([re, im], or null when
    /// undefined), quotientError (the core's message, or null), terms ([ac, bd, ad, bc,
    /// c^2 + d^2, ac + bd, bc - ad]), polar1, polar2, polarProduct, thetaSum (theta1 + theta2,
    /// not reduced), r1r2, iSquared, z1z1Conjugate, abs1Squared, turns, iPower (i^turns),
    /// turnAngle (turns pi/2),
    /// before (z1 before the turns, or null), selected, extent, gridStep, shown ({ sum, ... }) }`
    pub fn readouts(&self) -> Result<Object, JsError> {
        let r = self.plane.readouts();
        let o = Object::new();
        for (key, z) in [
            ("z1", r.z1),
            ("z2", r.z2),
            ("sum", r.sum),
            ("difference", r.difference),
            ("product", r.product),
            ("conjugate", r.conjugate),
            ("iSquared", r.i_squared),
            ("z1z1Conjugate", r.z1_z1_conjugate),
            ("iPower", r.i_power),
        ] {
            set(&o, key, &pair(z))?;
        }
        match &r.quotient {
            Ok(q) => {
                set(&o, "quotient", &pair(*q))?;
                set(&o, "quotientError", &JsValue::NULL)?;
            }
            Err(e) => {
                set(&o, "quotient", &JsValue::NULL)?;
                set(&o, "quotientError", &JsValue::from_str(&e.to_string()))?;
            }
        }
        set(&o, "terms", &array(&r.terms).into())?;
        for (key, (radius, angle)) in [
            ("polar1", r.polar1),
            ("polar2", r.polar2),
            ("polarProduct", r.polar_product),
        ] {
            set(&o, key, &array(&[radius, angle]).into())?;
        }
        for (key, value) in [
            ("thetaSum", r.theta_sum),
            ("r1r2", r.r1_r2),
            ("abs1Squared", r.abs1_squared),
            ("turns", f64::from(r.turns)),
            ("turnAngle", r.turn_angle),
            ("selected", f64::from(self.plane.selected().number())),
            ("extent", self.plane.extent()),
            ("gridStep", self.plane.grid_step()),
        ] {
            set(&o, key, &JsValue::from_f64(value))?;
        }
        let before = self.plane.before_turns().map_or(JsValue::NULL, pair);
        set(&o, "before", &before)?;
        let shown = Object::new();
        for operation in Operation::ALL {
            set(
                &shown,
                operation.name(),
                &JsValue::from_bool(self.plane.shown(operation)),
            )?;
        }
        set(&o, "shown", &shown.into())?;
        Ok(o)
    }

    /// The screen point (CSS pixels) of the plane point `re + im i`, as `[x, y]`.
    #[wasm_bindgen(js_name = toScreen)]
    pub fn to_screen(&self, re: f64, im: f64) -> Result<js_sys::Array, JsError> {
        finite_all("the point", &["re", "im"], &[re, im])?;
        let v = self.surface.view;
        Ok(array(&self.plane.to_screen(
            Complex::new(re, im),
            v.width,
            v.height,
        )))
    }

    /// Draws the current state.
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        let drawn = self
            .plane
            .frame(v.width, v.height, v.emphasis)
            .map_err(js)?;
        self.surface.paint(&drawn)
    }
}

super::surface::surface_methods!(ComplexPlaneScene);
