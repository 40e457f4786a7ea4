//! The playground's scenes as pure math: each module holds a scene's state, validates its
//! inputs, computes its readouts with the core's formulas and lists the shapes to draw
//! ([`crate::picture`]). No web types here, so every scene is tested natively too; the scene
//! classes in [`crate::bindings`] wrap these for JavaScript.
pub mod algebra;
pub mod axis_angle;
pub mod benchmark;
pub mod complex_plane;
pub mod gimbal;

pub mod conventions;
pub mod pros_cons;
pub mod slerp;
