//! The calculator for JavaScript: `evaluate(source, variables?, digits?)`.

use glam::DVec3;
use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use super::array;
use super::scene_class::scene_class;
use crate::calculator::{self, CalcError, Evaluation, Step, Value};
use crate::complex::Complex;
use crate::quaternion::quaternion;

fn set(target: &Object, key: &str, value: &JsValue) -> Result<(), JsValue> {
    Reflect::set(target, &JsValue::from_str(key), value).map(|_| ())
}

/// A plain object with `kind`, `value` (the components) and `text` of a value.
fn value_object(v: &Value) -> Result<Object, JsValue> {
    let o = Object::new();
    set(&o, "kind", &JsValue::from_str(v.kind.name()))?;
    set(&o, "value", &array(&v.components()))?;
    set(&o, "text", &JsValue::from_str(&v.text()))?;
    Ok(o)
}

fn step_object(step: &Step) -> Result<Object, JsValue> {
    let o = Object::new();
    set(&o, "title", &JsValue::from_str(&step.title))?;
    let lines: Array = step.lines.iter().map(|l| JsValue::from_str(l)).collect();
    set(&o, "lines", &lines)?;
    if let Some(m) = &step.matrix {
        let matrix = Object::new();
        set(&matrix, "left", &array(&m.left))?;
        set(&matrix, "right", &array(&m.right))?;
        set(&matrix, "result", &array(&m.result))?;
        set(&o, "matrix", &matrix)?;
    }
    Ok(o)
}

fn result_object(r: &Evaluation) -> Result<JsValue, JsValue> {
    let o = value_object(&r.value)?;
    let steps = Array::new();
    for s in &r.steps {
        steps.push(&step_object(s)?.into());
    }
    set(&o, "steps", &steps)?;
    set(
        &o,
        "stepsOmitted",
        &JsValue::from_f64(r.steps_omitted as f64),
    )?;
    let lines = Array::new();
    for l in &r.lines {
        let line = value_object(&l.value)?;
        set(&line, "line", &JsValue::from_f64(l.line as f64))?;
        let name = l.name.as_deref().map_or(JsValue::NULL, JsValue::from_str);
        set(&line, "name", &name)?;
        lines.push(&line.into());
    }
    set(&o, "lines", &lines)?;
    Ok(o.into())
}

/// The UTF-16 offset (a JS string index) of the character index `chars` in `source`.
fn utf16_offset(source: &str, chars: usize) -> usize {
    source.chars().take(chars).map(char::len_utf16).sum()
}

/// A JS `Error` with the message, and `start` / `end` (JS string indices) of the range.
fn calc_error(source: &str, e: &CalcError) -> JsValue {
    let error = js_sys::Error::new(&e.message());
    let start = utf16_offset(source, e.span.start);
    let end = utf16_offset(source, e.span.end);
    // Setting a property of a fresh Error cannot fail; if it did, the message still says where.
    let _ = set(&error, "start", &JsValue::from_f64(start as f64));
    let _ = set(&error, "end", &JsValue::from_f64(end as f64));
    error.into()
}

fn plain_error(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// A variable given from JS: a number (real), or an array of 2 (complex), 3 (vector) or 4
/// (quaternion, `[w, x, y, z]`) numbers.
fn variable(name: &str, value: &JsValue) -> Result<Value, JsValue> {
    let refuse = || {
        plain_error(&format!(
            "the variable {name} must be a number or an array of 2 (complex a + bi), 3 (vector) or 4 (quaternion [w, x, y, z]) finite numbers"
        ))
    };
    if let Some(x) = value.as_f64() {
        return Ok(Value::real(x));
    }
    if !Array::is_array(value) {
        return Err(refuse());
    }
    let items = Array::from(value);
    let mut n = Vec::new();
    for item in items.iter() {
        n.push(item.as_f64().ok_or_else(refuse)?);
    }
    Ok(match n.as_slice() {
        [a, b] => Value::complex(Complex::new(*a, *b)),
        [x, y, z] => Value::vector(DVec3::new(*x, *y, *z)),
        [w, x, y, z] => Value::quaternion(quaternion(*w, *x, *y, *z)),
        _ => return Err(refuse()),
    })
}

/// Evaluates calculator source text: numbers, `i`, `j`, `k`, `+ - * / ^`, functions such as
/// `conj(q)`, and `name = expression` lines; `p / q` is `p q^-1`. See the README for the whole
/// language.
///
/// - `variables` (optional): an object of values known by name, such as the scene's
///   `{ p: [1, 1, 2, 0], q: [2, 0, 1, 1] }` (a number is real; 2, 3 or 4 numbers are a complex
///   number, a vector or a quaternion `[w, x, y, z]`).
/// - `digits` (optional, default 4, 0 to 12): decimals of the numbers in `steps`.
///
/// Returns `{ kind, value, text, steps, stepsOmitted, lines }`: `kind` is `"real"`,
/// `"complex"`, `"quaternion"` or `"vector"`; `value` the components (`[x]`, `[a, b]`,
/// `[w, x, y, z]` or `[x, y, z]`); `text` the value in the calculator's syntax;
/// `steps` the working shown, each `{ title, lines, matrix? }` (`matrix` for a quaternion
/// product: `{ left, right, result }`, `left` the 16 entries of P row by row); `lines` the value
/// of every statement, each `{ line, name, kind, value, text }`.
///
/// Throws an `Error` for bad input whose message names the column, with `start` and `end`
/// (string indices) of the range to underline. Example: `evaluate("1 + * 2")` throws
/// "expected a number or '(' at column 5: found '*'" with `start = 4`, `end = 5`.
#[wasm_bindgen]
pub fn evaluate(
    source: &str,
    variables: &JsValue,
    digits: Option<f64>,
) -> Result<JsValue, JsValue> {
    let digits = match digits {
        None => 4,
        Some(d) if d.fract() == 0.0 && (0.0..=calculator::MAX_DIGITS as f64).contains(&d) => {
            d as usize
        }
        Some(_) => {
            return Err(plain_error(&format!(
                "digits must be a whole number from 0 to {}",
                calculator::MAX_DIGITS
            )))
        }
    };
    let mut known: Vec<(String, Value)> = Vec::new();
    if !variables.is_undefined() && !variables.is_null() {
        if !variables.is_object() || Array::is_array(variables) {
            return Err(plain_error(
                "variables must be an object such as { p: [1, 0, 0, 0], t: 0.5 }",
            ));
        }
        let entries = Object::entries(&Object::from(variables.clone()));
        for entry in entries.iter() {
            let pair = Array::from(&entry);
            let name = pair.get(0).as_string().unwrap_or_default();
            known.push((name.clone(), variable(&name, &pair.get(1))?));
        }
    }
    let named: Vec<(&str, Value)> = known.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    match calculator::evaluate(source, &named, digits) {
        Ok(r) => result_object(&r),
        Err(e) => Err(calc_error(source, &e)),
    }
}

/// The calculator's functions as `[{ name, parameters, meaning }]`, for help texts.
#[wasm_bindgen(js_name = calculatorFunctions)]
pub fn calculator_functions() -> Result<Array, JsValue> {
    let list = Array::new();
    for f in calculator::functions::FUNCTIONS {
        let o = Object::new();
        set(&o, "name", &JsValue::from_str(f.name))?;
        set(&o, "parameters", &JsValue::from_str(f.parameters))?;
        set(&o, "meaning", &JsValue::from_str(f.meaning))?;
        list.push(&o.into());
    }
    Ok(list)
}

#[cfg(feature = "scene-calculator")]
scene_class! {
    /// The calculator scene: the typed source, the scene's `p` and `q` (expressions) and the
    /// decimals shown; the canvas is the algebra scene's bar chart of `p`, `q`, `pq` and `qp`.
    /// The page evaluates the source with `evaluate(state.source, { p, q }, digits)`, taking
    /// `p`, `q` and `digits` from `readouts()`.
    CalculatorScene(crate::scenes::calculator::CalculatorScene) {
        state: CalculatorStateJs = "CalculatorState",
        patch: CalculatorPatchJs = "Partial<CalculatorState>",
        readouts: CalculatorReadoutsJs = "CalculatorReadouts",
        records: [
            crate::scenes::calculator::CalculatorState,
            crate::scenes::calculator::CalculatorReadouts,
        ],
    }
}
