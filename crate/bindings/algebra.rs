//! Scene 2, quaternion algebra, as a scene class: two quaternions `p` and `q`, their sum and
//! products, the matrix `P`, conjugate, norm and inverse, drawn as a bar chart.

use js_sys::Array;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::surface::Surface;
use super::{array, finite_all, js};
use crate::quaternion::{self as quat, components};
use crate::scenes::algebra::{self, Algebra, ComponentOrder, Factor, Preset};

/// The quaternion-algebra scene: `p` and `q` with `p + q`, `pq`, `qp` (and where they differ),
/// the matrix `P` of `p` with `pq = P q`, and `q*`, `|q|`, `q^-1 = q* / |q|^2`; drawn as a bar
/// chart of the components of `p`, `q`, `pq` and `qp` on the 2D context the page passes in.
///
/// Every quaternion crosses the boundary as a plain array `[w, x, y, z]` (the lecture's order),
/// so reading the readouts creates no wasm-bindgen objects to free.
///
/// Example: `scene.preset("worked-example"); scene.pq()` is `[-60, 12, 30, 24]` and
/// `scene.qp()` is `[-60, 20, 14, 32]`.
#[wasm_bindgen]
pub struct AlgebraScene {
    surface: Surface,
    algebra: Algebra,
}

fn factor(name: &str) -> Result<Factor, JsError> {
    Factor::parse(name).ok_or_else(|| {
        JsError::new(&format!(
            "unknown quaternion \"{}\": use \"p\" or \"q\"",
            name.chars().take(20).collect::<String>()
        ))
    })
}

/// A component index from JS: 0 (w), 1 (x), 2 (y) or 3 (z).
fn component(index: f64) -> Result<usize, JsError> {
    if index.fract() == 0.0 && (0.0..=3.0).contains(&index) {
        Ok(index as usize)
    } else {
        Err(JsError::new(&format!(
            "there is no component {index}: use 0 (w), 1 (x), 2 (y) or 3 (z)"
        )))
    }
}

/// A basis index from JS: 0 (1), 1 (i), 2 (j) or 3 (k).
fn basis_index(index: f64) -> Result<usize, JsError> {
    if index.fract() == 0.0 && (0.0..=3.0).contains(&index) {
        Ok(index as usize)
    } else {
        Err(JsError::new(&format!(
            "there is no basis quaternion number {index}: use 0 (1), 1 (i), 2 (j) or 3 (k)"
        )))
    }
}

fn quaternion_array(q: glam::DQuat) -> Array {
    array(&components(q))
}

#[wasm_bindgen]
impl AlgebraScene {
    /// `new AlgebraScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS pixels.
    /// Starts with `p = (1, 1, 2, 0)` and `q = (2, 0, 1, 1)`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<AlgebraScene, JsError> {
        Ok(AlgebraScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            algebra: Algebra::default(),
        })
    }

    /// The chart's component order: `"wxyz"` (the lecture's) or `"xyzw"`.
    #[wasm_bindgen(js_name = setComponentOrder)]
    pub fn set_component_order(&mut self, order: &str) -> Result<(), JsError> {
        let order = ComponentOrder::parse(order)
            .ok_or_else(|| JsError::new("the component order must be \"wxyz\" or \"xyzw\""))?;
        self.algebra.set_order(order);
        Ok(())
    }

    /// Sets `p = (w, x, y, z)`. Throws for NaN, Infinity or a product that overflows; the last
    /// good `p` stays.
    #[wasm_bindgen(js_name = setP)]
    pub fn set_p(&mut self, w: f64, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        finite_all("p", &["w", "x", "y", "z"], &[w, x, y, z])?;
        self.algebra
            .set(Factor::P, quat::quaternion(w, x, y, z))
            .map_err(js)
    }

    /// Sets `q = (w, x, y, z)`. Throws as `setP`; the last good `q` stays.
    #[wasm_bindgen(js_name = setQ)]
    pub fn set_q(&mut self, w: f64, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        finite_all("q", &["w", "x", "y", "z"], &[w, x, y, z])?;
        self.algebra
            .set(Factor::Q, quat::quaternion(w, x, y, z))
            .map_err(js)
    }

    /// Sets one component: `which` is `"p"` or `"q"`, `index` is 0 (w), 1 (x), 2 (y) or 3 (z).
    /// Throws for another name or index, NaN, Infinity or an overflowing product; the last good
    /// state stays. Example: `setComponent("q", 0, 5)` makes the real part of `q` 5.
    #[wasm_bindgen(js_name = setComponent)]
    pub fn set_component(&mut self, which: &str, index: f64, value: f64) -> Result<(), JsError> {
        let which = factor(which)?;
        let index = component(index)?;
        self.algebra.set_component(which, index, value).map_err(js)
    }

    /// `p` = basis `a`, `q` = basis `b`, with 0, 1, 2, 3 for `1, i, j, k` (the clickable table).
    /// Example: `setBasis(1, 2)` gives `pq = ij = k`. Throws for another index.
    #[wasm_bindgen(js_name = setBasis)]
    pub fn set_basis(&mut self, a: f64, b: f64) -> Result<(), JsError> {
        let (a, b) = (basis_index(a)?, basis_index(b)?);
        self.algebra.set_basis(a, b).map_err(js)
    }

    /// The product of two basis quaternions by name, from the Hamilton product: `(1, 2)` gives
    /// `"k"` (ij = k), `(2, 1)` gives `"-k"`, `(1, 1)` gives `"-1"` (i^2 = -1).
    #[wasm_bindgen(js_name = basisProduct)]
    pub fn basis_product(a: f64, b: f64) -> Result<String, JsError> {
        let (a, b) = (basis_index(a)?, basis_index(b)?);
        algebra::basis_product(a, b)
            .ok_or_else(|| JsError::new("the product of two basis quaternions has no name"))
    }

    /// The name of basis quaternion 0, 1, 2, 3: `"1"`, `"i"`, `"j"`, `"k"`.
    #[wasm_bindgen(js_name = basisName)]
    pub fn basis_name(index: f64) -> Result<String, JsError> {
        Ok(algebra::BASIS_NAMES[basis_index(index)?].to_string())
    }

    /// Applies a preset: `"ij"` (p = i, q = j), `"ji"`, `"commute"` (q = p),
    /// `"worked-example"` ((1, 2, 3, 4) and (5, 6, 7, 8)), `"negate-q"` (q to -q), `"zero-q"`,
    /// `"quarter-turns-x"` (p = q = 90 degrees about x), `"reset"`. Throws for another name, or
    /// when `"commute"` would overflow (a huge `p` times itself); the state then stays.
    pub fn preset(&mut self, name: &str) -> Result<(), JsError> {
        let preset = Preset::parse(name).ok_or_else(|| {
            let names: Vec<&str> = Preset::ALL.iter().map(|p| p.name()).collect();
            JsError::new(&format!(
                "unknown preset \"{}\": use one of {}",
                name.chars().take(30).collect::<String>(),
                names.join(", ")
            ))
        })?;
        self.algebra.apply(preset).map_err(js)
    }

    /// Back to `p = (1, 1, 2, 0)`, `q = (2, 0, 1, 1)`; the chart's component order stays.
    pub fn reset(&mut self) {
        let order = self.algebra.order();
        self.algebra = Algebra::default();
        self.algebra.set_order(order);
    }

    /// `p` as `[w, x, y, z]`.
    pub fn p(&self) -> Array {
        quaternion_array(self.algebra.p())
    }

    /// `q` as `[w, x, y, z]`.
    pub fn q(&self) -> Array {
        quaternion_array(self.algebra.q())
    }

    /// `p + q = [s + s', v + v']` as `[w, x, y, z]`.
    pub fn sum(&self) -> Array {
        quaternion_array(self.algebra.sum())
    }

    /// The Hamilton product `pq` as `[w, x, y, z]`.
    pub fn pq(&self) -> Array {
        quaternion_array(self.algebra.pq())
    }

    /// The Hamilton product `qp` as `[w, x, y, z]`.
    pub fn qp(&self) -> Array {
        quaternion_array(self.algebra.qp())
    }

    /// `pq - qp = (0, 2 v x v')` as `[w, x, y, z]`.
    pub fn commutator(&self) -> Array {
        quaternion_array(self.algebra.commutator())
    }

    /// `v x v'`, the cross product of the vector parts of `p` and `q`, as `[x, y, z]`.
    pub fn cross(&self) -> Array {
        let c = self.algebra.cross();
        array(&[c.x, c.y, c.z])
    }

    /// Four booleans `[w, x, y, z]`: where `pq` and `qp` differ (beyond rounding).
    pub fn differs(&self) -> Array {
        self.algebra
            .differs()
            .iter()
            .map(|d| JsValue::from_bool(*d))
            .collect()
    }

    /// Whether `pq = qp`.
    pub fn commute(&self) -> bool {
        self.algebra.commute()
    }

    /// The lecture's 4x4 matrix `P` of `p`, 16 numbers row by row, with `pq = P q`.
    #[wasm_bindgen(js_name = leftMatrix)]
    pub fn left_matrix(&self) -> Array {
        array(&self.algebra.left_matrix())
    }

    /// The conjugate `q* = (q0, -q1, -q2, -q3)` as `[w, x, y, z]`.
    pub fn conjugate(&self) -> Array {
        quaternion_array(self.algebra.conjugate())
    }

    /// The norm `|q| = sqrt(q0^2 + q1^2 + q2^2 + q3^2)`.
    pub fn norm(&self) -> f64 {
        self.algebra.norm()
    }

    /// `|q|^2`.
    #[wasm_bindgen(js_name = normSquared)]
    pub fn norm_squared(&self) -> f64 {
        self.algebra.norm_squared()
    }

    /// `q^-1 = q* / |q|^2` as `[w, x, y, z]`. Throws for `q = 0` (it has no inverse).
    pub fn inverse(&self) -> Result<Array, JsError> {
        Ok(quaternion_array(self.algebra.inverse().map_err(js)?))
    }

    /// `q q^-1` as `[w, x, y, z]`: `(1, 0, 0, 0)` up to rounding. Throws for `q = 0`.
    #[wasm_bindgen(js_name = inverseCheck)]
    pub fn inverse_check(&self) -> Result<Array, JsError> {
        Ok(quaternion_array(self.algebra.inverse_check().map_err(js)?))
    }

    /// `u u'` for the vector parts as pure quaternions `u = (0, v)`, `u' = (0, v')`:
    /// `(-v . v', v x v')` as `[w, x, y, z]`.
    #[wasm_bindgen(js_name = pureProduct)]
    pub fn pure_product(&self) -> Array {
        quaternion_array(self.algebra.pure_product())
    }

    /// `s q` with the real part `s` of `p` as the quaternion `(s, 0, 0, 0)`, as `[w, x, y, z]`.
    #[wasm_bindgen(js_name = scalarProduct)]
    pub fn scalar_product(&self) -> Array {
        quaternion_array(self.algebra.scalar_product())
    }

    /// `q s`, the same product the other way round (equal: real numbers commute).
    #[wasm_bindgen(js_name = scalarProductReversed)]
    pub fn scalar_product_reversed(&self) -> Array {
        quaternion_array(self.algebra.scalar_product_reversed())
    }

    /// Draws one frame of the chart (the scene has no animation; this is the per-frame work).
    pub fn frame(&self) -> Result<(), JsError> {
        self.draw()
    }

    /// Draws the bar chart of `p`, `q`, `pq` and `qp`.
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        let drawn = self.algebra.frame(v.width, v.height, v.emphasis);
        self.surface.paint(&drawn)
    }
}

super::surface::surface_methods!(AlgebraScene);
