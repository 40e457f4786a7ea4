//! Shared helpers of the algebra suite: a seeded generator (so native and browser runs see the
//! same cases), random inputs, and comparisons that print the actual difference on failure.
#![allow(dead_code)]

pub mod contract;
pub mod exercise;

use glam::{DMat4, DQuat, DVec3};
use quaternion_playground::picture::{Drawn, Shape};
use quaternion_playground::quaternion::{components, quaternion};

/// How many pseudo-random cases each identity sweep checks.
pub const SWEEP: usize = 500;

/// SplitMix64: small, seeded, and the same on every target.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }

    /// Components uniform in [-3, 3): a general, usually non-unit quaternion.
    pub fn quaternion(&mut self) -> DQuat {
        quaternion(
            self.range(-3.0, 3.0),
            self.range(-3.0, 3.0),
            self.range(-3.0, 3.0),
            self.range(-3.0, 3.0),
        )
    }

    /// A unit quaternion (a random general one, normalized; never near zero).
    pub fn unit_quaternion(&mut self) -> DQuat {
        loop {
            let q = self.quaternion();
            if q.length() > 0.1 {
                return q.normalize();
            }
        }
    }

    pub fn vector(&mut self) -> DVec3 {
        DVec3::new(
            self.range(-5.0, 5.0),
            self.range(-5.0, 5.0),
            self.range(-5.0, 5.0),
        )
    }

    /// A unit vector.
    pub fn direction(&mut self) -> DVec3 {
        loop {
            let v = self.vector();
            if v.length() > 0.1 {
                return v.normalize();
            }
        }
    }
}

/// The largest component-wise difference.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "comparing arrays of different lengths");
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
}

/// Asserts `|actual - expected| <= tol`, printing both and the difference.
#[track_caller]
pub fn assert_close(what: &str, actual: f64, expected: f64, tol: f64) {
    let diff = (actual - expected).abs();
    assert!(
        diff <= tol,
        "{what}: actual {actual:e}, expected {expected:e}, difference {diff:e} > tolerance {tol:e}"
    );
}

/// Asserts two arrays agree component-wise within `tol`, printing both and the difference.
#[track_caller]
pub fn assert_all_close(what: &str, actual: &[f64], expected: &[f64], tol: f64) {
    let diff = max_diff(actual, expected);
    assert!(
        diff <= tol,
        "{what}: actual {actual:?}, expected {expected:?}, largest difference {diff:e} > tolerance {tol:e}"
    );
}

/// Quaternions equal component-wise, in (w, x, y, z) order.
#[track_caller]
pub fn assert_quat(what: &str, actual: DQuat, expected: DQuat, tol: f64) {
    assert_all_close(what, &components(actual), &components(expected), tol);
}

/// Unit quaternions that are the same rotation: equal up to sign.
#[track_caller]
pub fn assert_same_rotation(what: &str, actual: DQuat, expected: DQuat, tol: f64) {
    let a = components(actual);
    let e = components(expected);
    let minus: Vec<f64> = e.iter().map(|v| -v).collect();
    let diff = max_diff(&a, &e).min(max_diff(&a, &minus));
    assert!(
        diff <= tol,
        "{what}: {actual:?} and {expected:?} are not the same rotation: difference up to sign {diff:e} > {tol:e}"
    );
}

#[track_caller]
pub fn assert_vec3(what: &str, actual: DVec3, expected: DVec3, tol: f64) {
    assert_all_close(what, &actual.to_array(), &expected.to_array(), tol);
}

#[track_caller]
pub fn assert_mat4(what: &str, actual: DMat4, expected: DMat4, tol: f64) {
    assert_all_close(
        what,
        &actual.to_cols_array(),
        &expected.to_cols_array(),
        tol,
    );
}

/// Canvases for the pixel tests that run only in the browser.
#[cfg(target_arch = "wasm32")]
pub mod browser {
    use wasm_bindgen::JsCast;
    use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

    /// A new `width` x `height` canvas (not in the page) and its 2D context.
    pub fn canvas(width: u32, height: u32) -> CanvasRenderingContext2d {
        let document = web_sys::window()
            .expect("window")
            .document()
            .expect("document");
        let canvas: HtmlCanvasElement = document
            .create_element("canvas")
            .expect("canvas")
            .dyn_into()
            .expect("a canvas");
        canvas.set_width(width);
        canvas.set_height(height);
        canvas
            .get_context("2d")
            .expect("2d")
            .expect("2d context")
            .dyn_into()
            .expect("a 2d context")
    }

    /// The RGB of the pixel at (x, y), rounded to whole pixels.
    pub fn pixel(ctx: &CanvasRenderingContext2d, x: f64, y: f64) -> [u8; 3] {
        let data = ctx
            .get_image_data(x.round(), y.round(), 1.0, 1.0)
            .expect("pixels")
            .data();
        [data[0], data[1], data[2]]
    }

    /// A plain JS object with these fields, as a page passes to `setState`.
    pub fn js_object(pairs: &[(&str, wasm_bindgen::JsValue)]) -> wasm_bindgen::JsValue {
        let o = js_sys::Object::new();
        for (k, v) in pairs {
            js_sys::Reflect::set(&o, &wasm_bindgen::JsValue::from_str(k), v).expect("set");
        }
        o.into()
    }

    /// Field `k` of a JS object.
    pub fn js_get(o: &wasm_bindgen::JsValue, k: &str) -> wasm_bindgen::JsValue {
        js_sys::Reflect::get(o, &wasm_bindgen::JsValue::from_str(k)).expect("get")
    }

    /// A JS array of numbers.
    pub fn js_numbers(values: &[f64]) -> wasm_bindgen::JsValue {
        values
            .iter()
            .map(|v| wasm_bindgen::JsValue::from_f64(*v))
            .collect::<js_sys::Array>()
            .into()
    }

    /// A JS array of numbers as a `Vec` (NaN for anything that is not a number).
    pub fn to_numbers(a: js_sys::Array) -> Vec<f64> {
        a.iter().map(|v| v.as_f64().unwrap_or(f64::NAN)).collect()
    }
}

/// The strings of a frame's text labels, in drawing order.
pub fn texts(drawn: &[Drawn]) -> Vec<String> {
    labels(drawn).into_iter().map(|(text, _, _)| text).collect()
}

/// A frame's text labels with their size (px) and anchor `[x, y]`, in drawing order.
pub fn labels(drawn: &[Drawn]) -> Vec<(String, f64, [f64; 2])> {
    drawn
        .iter()
        .filter_map(|d| match &d.shape {
            Shape::Text { text, size, at, .. } => Some((text.clone(), *size, *at)),
            _ => None,
        })
        .collect()
}
