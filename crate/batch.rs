//! The f32 batch kernels (the `quaternion-kernels` crate in `kernels/`, compiled at opt-level 3
//! while the rest is built for size), with the core's error type: a wrong length is a
//! [`MathError`] like every other rejected input. See `kernels/lib.rs` for the layouts, the
//! formulas and what is not checked.

use crate::error::{MathError, MathResult};

pub use quaternion_kernels::{load, store, Planes4, Planes4Mut, PRODUCT_FLOPS, ROTATE_FLOPS};
use quaternion_kernels::{BatchError, Quat};

impl From<BatchError> for MathError {
    fn from(e: BatchError) -> MathError {
        match e {
            BatchError::WrongLength {
                what,
                expected,
                given,
            } => MathError::WrongLength {
                what,
                expected,
                given,
            },
            BatchError::NotAMultiple {
                what,
                multiple,
                given,
            } => MathError::NotAMultiple {
                what,
                multiple,
                given,
            },
        }
    }
}

/// `out_i = a_i b_i` for N interleaved pairs (`quaternion_kernels::hamilton_products`).
pub fn hamilton_products(a: &[f32], b: &[f32], out: &mut [f32]) -> MathResult<()> {
    Ok(quaternion_kernels::hamilton_products(a, b, out)?)
}

/// `out_i = a_i b_i` on SoA planes (`quaternion_kernels::hamilton_products_soa`).
pub fn hamilton_products_soa(a: Planes4, b: Planes4, out: Planes4Mut) -> MathResult<()> {
    Ok(quaternion_kernels::hamilton_products_soa(a, b, out)?)
}

/// `q v_i q^-1` for N interleaved vectors (`quaternion_kernels::rotate_vectors`).
pub fn rotate_vectors(q: Quat, v: &[f32], out: &mut [f32]) -> MathResult<()> {
    Ok(quaternion_kernels::rotate_vectors(q, v, out)?)
}

/// `q v_i q^-1` on SoA planes (`quaternion_kernels::rotate_vectors_soa`).
pub fn rotate_vectors_soa(q: Quat, v: [&[f32]; 3], out: [&mut [f32]; 3]) -> MathResult<()> {
    Ok(quaternion_kernels::rotate_vectors_soa(q, v, out)?)
}

/// Slerp of N pairs at `t` (`quaternion_kernels::slerp`).
pub fn slerp(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> MathResult<()> {
    Ok(quaternion_kernels::slerp(a, b, t, out)?)
}

/// Nlerp of N pairs at `t` (`quaternion_kernels::nlerp`).
pub fn nlerp(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> MathResult<()> {
    Ok(quaternion_kernels::nlerp(a, b, t, out)?)
}

/// `R_q` of N unit quaternions, 16 floats row by row (`quaternion_kernels::to_matrices`).
pub fn to_matrices(q: &[f32], out: &mut [f32]) -> MathResult<()> {
    Ok(quaternion_kernels::to_matrices(q, out)?)
}
