//! The small conversions every binding shares: a core error as a JS `Error`, numbers as a JS
//! array, finite inputs checked with the input's name in the message.

use glam::DVec3;
use js_sys::Array;
use wasm_bindgen::prelude::*;

use crate::error::{finite, MathError};

pub(crate) fn js(error: MathError) -> JsError {
    JsError::new(&error.to_string())
}

pub(crate) fn array(values: &[f64]) -> Array {
    values.iter().map(|v| JsValue::from_f64(*v)).collect()
}

pub(crate) fn finite_all(what: &str, names: &[&str], values: &[f64]) -> Result<(), JsError> {
    for (name, value) in names.iter().zip(values) {
        finite(&format!("{what} {name}"), *value).map_err(js)?;
    }
    Ok(())
}

pub(crate) fn vector(what: &str, x: f64, y: f64, z: f64) -> Result<DVec3, JsError> {
    finite_all(what, &["x", "y", "z"], &[x, y, z])?;
    Ok(DVec3::new(x, y, z))
}
