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

// Each part is a cargo feature (Cargo.toml), all on by default: `web/pkg` is the whole API.
// `make pkg` also builds one module per scene (`--no-default-features --features scene-ID`),
// holding only that scene's class and what its page uses, for the playground's pages.
#[cfg(feature = "scene-algebra")]
pub mod algebra;
#[cfg(any(feature = "api", feature = "scene-calculator"))]
mod api;
#[cfg(feature = "scene-axis-angle")]
pub mod axis_angle;
#[cfg(feature = "batch")]
pub mod batch;
#[cfg(feature = "scene-benchmark")]
pub mod benchmark;
#[cfg(feature = "calculator")]
mod calculator;
#[cfg(feature = "scene-complex")]
pub mod complex;
#[cfg(feature = "scene-conventions")]
pub mod conventions;
#[cfg(any(feature = "exercise", feature = "scene-exercise"))]
pub mod exercise;
// A module of one scene uses only some of these.
#[cfg(feature = "scene-conventions-lab")]
mod conventions_lab;
#[allow(dead_code)]
mod convert;
#[cfg(feature = "scene-conventions-lab")]
mod export;
#[cfg(feature = "scene-gimbal")]
pub mod gimbal;
#[cfg(feature = "scene-hypersphere")]
pub mod hypersphere;
pub mod js;
#[cfg(feature = "scene-pros-cons")]
pub mod pros_cons;
// The conventions-lab module (not a scene) has no scene class.
#[cfg_attr(
    feature = "scene-conventions-lab",
    allow(unused_macros, unused_imports)
)]
mod scene_class;
#[cfg(feature = "scene-slerp")]
pub mod slerp;
pub mod surface;

#[cfg(feature = "scene-algebra")]
pub use algebra::AlgebraScene;
#[cfg(any(feature = "api", feature = "scene-calculator"))]
pub use api::*;
#[cfg(feature = "scene-axis-angle")]
pub use axis_angle::AxisAngleScene;
#[cfg(feature = "batch")]
pub use batch::{
    batch_hamilton_product, batch_nlerp, batch_rotate, batch_rotation_matrices, batch_slerp,
    wasm_memory, QuaternionBatch,
};
#[cfg(feature = "scene-benchmark")]
pub use benchmark::BenchmarkScene;
#[cfg(feature = "scene-calculator")]
pub use calculator::CalculatorScene;
#[cfg(feature = "calculator")]
pub use calculator::{calculator_functions, evaluate};
#[cfg(feature = "scene-complex")]
pub use complex::ComplexScene;
#[cfg(feature = "scene-conventions")]
pub use conventions::ConventionsScene;
#[cfg(feature = "scene-conventions-lab")]
pub use conventions_lab::{basis_change_names, change_basis_js, conventions_lab};
#[allow(unused_imports)]
pub(crate) use convert::{array, finite_all, js, vector};
#[cfg(feature = "scene-exercise")]
pub use exercise::ExerciseScene;
#[cfg(feature = "exercise")]
pub use exercise::{check_answer, create_exercise, exercise_types, student_seed};
#[cfg(feature = "scene-conventions-lab")]
pub use export::{code_beside, export_targets, export_tests};
#[cfg(feature = "scene-gimbal")]
pub use gimbal::GimbalScene;
#[cfg(feature = "scene-hypersphere")]
pub use hypersphere::HypersphereScene;
#[cfg(feature = "scene-pros-cons")]
pub use pros_cons::ProsConsScene;
#[cfg(feature = "scene-slerp")]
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
