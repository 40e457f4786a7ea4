//! The one conversion between the core's named data ([`crate::record::Value`]) and plain
//! JavaScript values: numbers, booleans, strings, arrays and objects with named fields. Every
//! scene's state, partial update, readouts and refusals cross through these two functions.

use js_sys::{Array, Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};

use crate::record::{Patch, Refusal, Value};

/// A [`Value`] as a plain JavaScript value (records become objects with their field names).
pub fn to_js(value: &Value) -> JsValue {
    match value {
        Value::Null => JsValue::NULL,
        Value::Bool(b) => JsValue::from_bool(*b),
        Value::Number(n) => JsValue::from_f64(*n),
        Value::Text(s) => JsValue::from_str(s),
        Value::List(items) => items.iter().map(to_js).collect::<Array>().into(),
        Value::Record(fields) => {
            let object = Object::new();
            for (name, v) in fields {
                // Setting a data property on a fresh plain object cannot fail.
                let _ = Reflect::set(&object, &JsValue::from_str(name), &to_js(v));
            }
            object.into()
        }
    }
}

/// A JavaScript value as a [`Value`]: `null` and `undefined` are `Null`, arrays are lists (of
/// their elements, read the same way), objects are `Null` (no state field is an object).
pub fn from_js(value: &JsValue) -> Value {
    if let Some(b) = value.as_bool() {
        Value::Bool(b)
    } else if let Some(n) = value.as_f64() {
        Value::Number(n)
    } else if let Some(s) = value.as_string() {
        Value::Text(s)
    } else if Array::is_array(value) {
        let array: &Array = value.unchecked_ref();
        // A state field is never longer than a few numbers: a huge array is refused by its
        // field as the wrong length without being read whole.
        let n = array.length().min(64);
        Value::List((0..n).map(|i| from_js(&array.get(i))).collect())
    } else {
        Value::Null
    }
}

/// Reads a partial update from the JavaScript object `patch`: each field the record names, if
/// present and not `undefined`. Getters that throw count as absent.
///
/// Errors: `patch` is not an object.
pub fn read_patch<P: Patch>(patch: &JsValue) -> Result<(P, Vec<Refusal>), String> {
    if !patch.is_object() || Array::is_array(patch) {
        return Err("setState needs an object of named parameters, e.g. { t: 0.5 }".into());
    }
    Ok(P::read(&mut |name| {
        let v = Reflect::get(patch, &JsValue::from_str(name)).ok()?;
        if v.is_undefined() {
            None
        } else {
            Some(from_js(&v))
        }
    }))
}

/// Refusals as a JavaScript array of `{ name, message }` objects.
pub fn refusals_to_js(refusals: &[Refusal]) -> JsValue {
    refusals
        .iter()
        .map(|r| {
            to_js(&Value::Record(vec![
                ("name", Value::Text(r.name.to_string())),
                ("message", Value::Text(r.message.clone())),
            ]))
        })
        .collect::<Array>()
        .into()
}
