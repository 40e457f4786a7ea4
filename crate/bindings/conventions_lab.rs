//! `conventionsLab`, `changeBasis` and `basisChanges`: the conventions lab
//! ([`crate::conventions_lab`]) for the Conventions scene's page and the JS API.

use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use crate::conventions_lab::{basis_changes, change_basis, lab_rows, BasisChange};
use crate::quaternion::{check_finite, components, quaternion};

#[wasm_bindgen(typescript_custom_section)]
const LAB_TYPES: &'static str = r#"
export interface ConventionsLabRow { target: string; frame: string; handedness: string; quaternion: number[]; constructor: string; memoryOrder: string; memory: number[]; euler: string; matrix: number[]; matrixLayout: string; source: string; ambiguity: string | null; }
export interface BasisChangeResult { frame: string; determinant: number; quaternion: number[]; matrix: number[]; }
"#;

#[wasm_bindgen]
extern "C" {
    /// `[{ target, frame, handedness, quaternion, constructor, memoryOrder, memory, euler,
    /// matrix, matrixLayout, source, ambiguity }]`.
    #[wasm_bindgen(typescript_type = "ConventionsLabRow[]")]
    pub type ConventionsLabRows;
    /// `{ frame, determinant, quaternion, matrix }`.
    #[wasm_bindgen(typescript_type = "BasisChangeResult")]
    pub type BasisChangeResult;
}

fn set(object: &Object, name: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(object, &JsValue::from_str(name), value)
        .map(|_| ())
        .map_err(|_| JsError::new("could not build the result object"))
}

fn numbers(values: &[f64]) -> JsValue {
    values
        .iter()
        .map(|v| JsValue::from_f64(*v))
        .collect::<Array>()
        .into()
}

/// The rotation `q = (w, x, y, z)` (in the playground's frame: right-handed, +Y up, +Z forward)
/// as each library holds it: the VGP334 course library, Unity (`Quaternion`,
/// Unity.Mathematics), Unreal (`FQuat`, `FRotator`), DirectXMath, GLM, Eigen, glTF/three.js.
/// Each row: its frame, handedness, quaternion, constructor call, memory order, Euler triple
/// in its order and unit, the 3x3 matrix in memory order, the layout, its documentation and
/// what that leaves open. `digits` (0 to 12, default 4) for the texts.
///
/// Errors: NaN or Infinity, or the zero quaternion.
#[wasm_bindgen(js_name = conventionsLab)]
pub fn conventions_lab(
    w: f64,
    x: f64,
    y: f64,
    z: f64,
    digits: Option<u32>,
) -> Result<ConventionsLabRows, JsError> {
    let q = check_finite("q", quaternion(w, x, y, z)).map_err(super::js_error)?;
    let rows = lab_rows(q, digits.unwrap_or(4) as usize).map_err(super::js_error)?;
    let list = Array::new();
    for row in rows {
        let o = Object::new();
        set(&o, "target", &JsValue::from_str(row.target))?;
        set(&o, "frame", &JsValue::from_str(&row.frame))?;
        set(&o, "handedness", &JsValue::from_str(row.handedness))?;
        set(&o, "quaternion", &numbers(&row.quaternion))?;
        set(&o, "constructor", &JsValue::from_str(&row.constructor))?;
        set(&o, "memoryOrder", &JsValue::from_str(row.memory_order))?;
        set(&o, "memory", &numbers(&row.memory))?;
        set(&o, "euler", &JsValue::from_str(&row.euler))?;
        set(&o, "matrix", &numbers(&row.matrix))?;
        set(&o, "matrixLayout", &JsValue::from_str(row.matrix_layout))?;
        set(&o, "source", &JsValue::from_str(row.source))?;
        let ambiguity = row
            .ambiguity
            .map(JsValue::from_str)
            .unwrap_or(JsValue::NULL);
        set(&o, "ambiguity", &ambiguity)?;
        list.push(&o.into());
    }
    Ok(JsValue::from(list).unchecked_into())
}

/// The rotation `q = (w, x, y, z)` in another frame: `frame` names the new axes in the old ones
/// (`"z,-x,y"`: new x = old z, new y = -old x, new z = old y), one of the 48 signed axis
/// permutations M. Returns `{ frame, determinant, quaternion: (w, det(M) M v), matrix: M (9
/// numbers row by row) }`; the result rotates `M u` to `M R u`.
///
/// Errors: a frame that is not three signed axes, NaN or Infinity.
#[wasm_bindgen(js_name = changeBasis)]
pub fn change_basis_js(
    w: f64,
    x: f64,
    y: f64,
    z: f64,
    frame: &str,
) -> Result<BasisChangeResult, JsError> {
    let q = check_finite("q", quaternion(w, x, y, z)).map_err(super::js_error)?;
    let m = BasisChange::parse(frame).map_err(|e| JsError::new(&e))?;
    let converted = change_basis(q, &m);
    let rows = m.matrix().transpose().to_cols_array();
    let o = Object::new();
    set(&o, "frame", &JsValue::from_str(&m.name()))?;
    set(&o, "determinant", &JsValue::from_f64(m.determinant()))?;
    set(&o, "quaternion", &numbers(&components(converted)))?;
    set(&o, "matrix", &numbers(&rows))?;
    Ok(JsValue::from(o).unchecked_into())
}

/// The names of the 48 signed axis permutations, the identity `"x,y,z"` first.
#[wasm_bindgen(js_name = basisChanges)]
pub fn basis_change_names() -> Vec<String> {
    basis_changes().iter().map(|m| m.name()).collect()
}
