//! Quaternion Playground's core: the formulas of the quaternion lecture (complex numbers,
//! quaternion algebra, rotation, Euler angles, interpolation) on glam's f64 types, exported to
//! JavaScript by [`bindings`] and drawn on a canvas by [`renderer`].
//!
//! Conventions, everywhere: components in the lecture's order (w, x, y, z); angles in radians;
//! column vectors (`v' = M v`); right-handed; `pq` applies `q` first when rotating.
//!
//! The math modules ([`complex`], [`quaternion`], [`rotation`], [`matrix`], [`euler`],
//! [`interpolation`], [`stereographic`], [`scene`], and the f32 batch kernels [`batch`]) have no web types and are tested natively and in the browser.

pub mod batch;
pub mod bindings;
pub mod calculator;
pub mod complex;
pub mod conventions_lab;
pub mod decimal;
pub mod error;
pub mod euler;
pub mod exercise;
pub mod export;
pub mod interpolation;
pub mod matrix;
pub mod picture;
pub mod quaternion;
pub mod record;
pub mod renderer;
pub mod rotation;
pub mod scene;
pub mod scenes;
pub mod stereographic;

pub use error::{MathError, MathResult};
