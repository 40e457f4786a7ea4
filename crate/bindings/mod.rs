//! The JavaScript API: the only module with `#[wasm_bindgen]`.
//!
//! - [`api`]: the algebra of the lecture (`Complex`, `Quaternion`, `Matrix4`, the
//!   interpolation functions).
//! - [`batch`]: the f32 batch kernels on `Float32Array`s: `QuaternionBatch` (buffers in WASM
//!   memory, read and written through views) and slice-taking functions.
//! - One module per scene class, each drawing on a [`surface::Surface`] (the 2D context the page
//!   passes in, so several scenes can live on one page).
//!
//! Every export returns `Result<_, JsError>` where its input can be wrong, so bad input becomes
//! a thrown JS `Error` with a message a student can act on, never a panic (which would kill the
//! module for the whole page). No method consumes its arguments: they are taken by reference,
//! so a JS object stays usable after it is passed.
//!
//! Conventions: radians; components in (w, x, y, z) order; matrices as 16 numbers row by row,
//! exactly as the lecture prints them (column vectors, `v' = M v`); right-handed.

pub mod algebra;
mod api;
pub mod axis_angle;
pub mod batch;
pub mod benchmark;
mod calculator;
pub mod complex;
pub mod conventions;
pub mod gimbal;
pub mod js;
pub mod pros_cons;
mod scene_class;
pub mod slerp;
pub mod surface;

pub use algebra::AlgebraScene;
pub use api::*;
#[allow(unused_imports)]
pub(crate) use api::{array, finite_all, finite_quaternion, js, path, tolerance, vector};
pub use axis_angle::AxisAngleScene;
pub use batch::{
    batch_hamilton_product, batch_nlerp, batch_rotate, batch_rotation_matrices, batch_slerp,
    wasm_memory, QuaternionBatch,
};
pub use benchmark::BenchmarkScene;
pub use calculator::{calculator_functions, evaluate, CalculatorScene};
pub use complex::ComplexScene;
pub use conventions::ConventionsScene;
pub use gimbal::GimbalScene;
pub use pros_cons::ProsConsScene;
pub use slerp::SlerpScene;

use wasm_bindgen::prelude::*;

/// A core error as a thrown JS `Error` with the core's message.
pub(crate) fn js_error(error: crate::MathError) -> JsError {
    JsError::new(&error.to_string())
}

#[wasm_bindgen(typescript_custom_section)]
const REFUSAL: &'static str = "export interface Refusal { name: string; message: string; }";

#[wasm_bindgen]
extern "C" {
    /// The parameters a scene refused in `setState`: `{ name, message }` each.
    #[wasm_bindgen(typescript_type = "Refusal[]")]
    pub type Refusals;
}
