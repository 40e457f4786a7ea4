//! 4x4 matrices in the lecture's printed layout.
//!
//! The lecture prints matrices for column vectors (`v' = M v`), and so does glam; glam stores
//! them column by column. The playground's API passes the 16 numbers row by row, exactly as the
//! lecture prints them: `values[4 * row + col]`. These helpers are the only place that converts.

use glam::{DMat4, DVec4};

use crate::error::{finite, MathError, MathResult};

/// A matrix from its rows as printed: `rows[r][c]` is the entry in row `r`, column `c`.
pub fn from_rows(rows: [[f64; 4]; 4]) -> DMat4 {
    DMat4::from_cols_array_2d(&rows).transpose()
}

/// The rows of `m` as printed: `to_rows(m)[r][c]` is the entry in row `r`, column `c`.
pub fn to_rows(m: DMat4) -> [[f64; 4]; 4] {
    m.transpose().to_cols_array_2d()
}

/// The 16 entries row by row (row-major): `values[4 * row + col]`.
pub fn to_row_major(m: DMat4) -> [f64; 16] {
    m.transpose().to_cols_array()
}

/// A matrix from 16 finite entries given row by row (row-major): `values[4 * row + col]`.
///
/// Errors: a length other than 16, or a NaN or infinite entry (named by its row and column).
pub fn from_row_major(values: &[f64]) -> MathResult<DMat4> {
    if values.len() != 16 {
        return Err(MathError::WrongLength {
            what: "a 4x4 matrix",
            expected: 16,
            given: values.len(),
        });
    }
    for (index, value) in values.iter().enumerate() {
        finite(
            &format!("matrix entry ({}, {})", index / 4, index % 4),
            *value,
        )?;
    }
    let mut columns = [0.0; 16];
    columns.copy_from_slice(values);
    Ok(DMat4::from_cols_array(&columns).transpose())
}

/// The entry in row `row`, column `col` (both 0..=3).
pub fn entry(m: DMat4, row: usize, col: usize) -> MathResult<f64> {
    if row > 3 || col > 3 {
        return Err(MathError::IndexOutOfRange { row, col });
    }
    Ok(m.col(col)[row])
}

/// `M (x, y, z, 1)`, returning the first three components. There is no division by the fourth
/// component: for rotations and other affine matrices it is 1.
pub fn transform_point(m: DMat4, x: f64, y: f64, z: f64) -> [f64; 3] {
    let p = m * DVec4::new(x, y, z, 1.0);
    [p.x, p.y, p.z]
}
