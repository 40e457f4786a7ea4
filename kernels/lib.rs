//! Batch kernels in f32: the lecture's formulas applied to N quaternions or vectors at once,
//! on glam's f32 `Quat`, `Vec3A`, `Vec4` and `Mat4`, which use WASM SIMD (`simd128`, 4 lanes)
//! when the crate is built with `-C target-feature=+simd128` (see `.cargo/config.toml`) and
//! SSE2 natively. The f64 functions of the playground's core (`quaternion`, `rotation`,
//! `interpolation`) stay the reference; these trade precision (about 1e-7 relative) and input
//! checks for speed.
//!
//! They are a crate of their own so that they compile at `opt-level = 3` (Cargo.toml's
//! `[profile.release.package.quaternion-kernels]`) while the rest of the `.wasm` is built for
//! size: at `opt-level = "s"` the SoA product runs at half the speed.
//!
//! # Layouts
//! - Interleaved quaternions ("array of structures"): 4 floats per quaternion in the lecture's
//!   order `(w, x, y, z)`, so quaternion `i` is `q[4i..4i + 4]` with `w` first. (glam, three.js
//!   and gl-matrix store `x, y, z, w`; only [`load`] and [`store`] translate.)
//! - Structure of arrays ("SoA"): one plane per component, `w[i]`, `x[i]`, `y[i]`, `z[i]`, each
//!   a separate slice of length N; SIMD then handles 4 quaternions per instruction.
//! - Interleaved vectors: 3 floats per vector, `v[3i..3i + 3] = (x, y, z)`; SoA vectors: planes
//!   `x`, `y`, `z`.
//! - Matrices: 16 floats per quaternion, **row by row** as the lecture prints `R_q` and as the
//!   rest of the JS API passes matrices: entry (row r, column c) of matrix i is
//!   `m[16i + 4r + c]`. Column vectors, `v' = R_q v`.
//!
//! # What is not checked
//! - Lengths are checked once per call ([`BatchError::WrongLength`]); the values are not.
//! - NaN and infinity are not rejected: they propagate into the outputs of the pairs or vectors
//!   they occur in (IEEE arithmetic), and other entries are unaffected, except that a NaN in the
//!   one quaternion of [`rotate_vectors`] makes every output NaN.
//! - [`slerp`], [`nlerp`] (with unit inputs) and [`to_matrices`] assume unit quaternions, as
//!   glam, three.js and gl-matrix do; they do not normalize first (the f64 core does).
//!   [`rotate_vectors`] normalizes its one quaternion (once per call), so any nonzero `q` rotates
//!   as `q/|q|`; the zero quaternion gives NaN.

pub use glam::Quat;
use glam::{Mat3A, Mat4, Vec3A, Vec4, Vec4Swizzles};

/// A batch whose length does not fit: checked once per call, before any item is computed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BatchError {
    /// An array of the wrong length where a fixed number of values is needed.
    WrongLength {
        what: &'static str,
        expected: usize,
        given: usize,
    },
    /// A buffer whose length is not a whole number of items (4 floats per quaternion, 3 per
    /// vector).
    NotAMultiple {
        what: &'static str,
        multiple: usize,
        given: usize,
    },
}

/// The result of a batch kernel.
pub type BatchResult<T> = Result<T, BatchError>;

/// Reads quaternion `(w, x, y, z)` from the first 4 floats of `s` into glam's `x, y, z, w`.
///
/// Example: `load(&[1.0, 2.0, 3.0, 4.0])` is `1 + 2i + 3j + 4k`, glam's
/// `Quat::from_xyzw(2.0, 3.0, 4.0, 1.0)`.
#[inline(always)]
pub fn load(s: &[f32]) -> Quat {
    Quat::from_vec4(Vec4::from_slice(s).yzwx())
}

/// Writes `q` to the first 4 floats of `out` in the lecture's order `(w, x, y, z)`.
#[inline(always)]
pub fn store(q: Quat, out: &mut [f32]) {
    Vec4::from(q).wxyz().write_to_slice(out);
}

fn check_len(what: &'static str, expected: usize, given: usize) -> BatchResult<()> {
    if expected == given {
        Ok(())
    } else {
        Err(BatchError::WrongLength {
            what,
            expected,
            given,
        })
    }
}

/// The number of quaternions in an interleaved buffer of `len` floats (a multiple of 4).
fn quaternion_count(what: &'static str, len: usize) -> BatchResult<usize> {
    if len % 4 == 0 {
        Ok(len / 4)
    } else {
        Err(BatchError::NotAMultiple {
            what,
            multiple: 4,
            given: len,
        })
    }
}

/// The Hamilton product of N pairs, interleaved: `out_i = a_i b_i`, formula (5.10) of the
/// lecture (see `quaternion_playground::quaternion::hamilton_product`): 16 multiplies and 12 adds per pair.
///
/// `a`, `b` and `out` hold N quaternions each, 4 floats in `(w, x, y, z)` order.
/// Errors: a length that is not a multiple of 4, or lengths that differ.
/// NaN in a pair gives NaN in that pair's product only.
/// Example: `a = [1, 2, 3, 4]`, `b = [5, 6, 7, 8]` gives `out = [-60, 12, 30, 24]`.
pub fn hamilton_products(a: &[f32], b: &[f32], out: &mut [f32]) -> BatchResult<()> {
    quaternion_count("the quaternions a (4 numbers each)", a.len())?;
    check_len("the quaternions b, as many as a,", a.len(), b.len())?;
    check_len("the output, as long as a,", a.len(), out.len())?;
    for ((pa, pb), po) in a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .zip(out.chunks_exact_mut(4))
    {
        store(load(pa) * load(pb), po);
    }
    Ok(())
}

/// Four quaternions in SoA form: the planes `[w, x, y, z]`, each N floats long.
pub type Planes4<'a> = [&'a [f32]; 4];
/// Four output planes `[w, x, y, z]`, each N floats long.
pub type Planes4Mut<'a> = [&'a mut [f32]; 4];

fn plane_len(what: &'static str, planes: &[usize]) -> BatchResult<usize> {
    let n = planes[0];
    for &len in planes {
        check_len(what, n, len)?;
    }
    Ok(n)
}

/// The Hamilton product of N pairs in the structure-of-arrays layout: planes `[w, x, y, z]` of
/// `a`, `b` and `out`, each N floats long. The same formula as [`hamilton_products`], computed
/// for 4 pairs per SIMD instruction (`Vec4` lanes are 4 different quaternions).
///
/// Errors: planes of different lengths. NaN propagates per pair, as in [`hamilton_products`].
pub fn hamilton_products_soa(a: Planes4, b: Planes4, out: Planes4Mut) -> BatchResult<()> {
    let n = plane_len(
        "every plane (w, x, y, z of a, b and out) has the same length:",
        &[
            a[0].len(),
            a[1].len(),
            a[2].len(),
            a[3].len(),
            b[0].len(),
            b[1].len(),
            b[2].len(),
            b[3].len(),
            out[0].len(),
            out[1].len(),
            out[2].len(),
            out[3].len(),
        ],
    )?;
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    let [ow, ox, oy, oz] = out;
    let lhs = groups(aw).zip(groups(ax)).zip(groups(ay)).zip(groups(az));
    let rhs = groups(bw).zip(groups(bx)).zip(groups(by)).zip(groups(bz));
    let dst = ow
        .chunks_exact_mut(4)
        .zip(ox.chunks_exact_mut(4))
        .zip(oy.chunks_exact_mut(4))
        .zip(oz.chunks_exact_mut(4));
    for (((((pw, px), py), pz), (((qw, qx), qy), qz)), (((rw, rx), ry), rz)) in
        lhs.zip(rhs).zip(dst)
    {
        let (p0, p1, p2, p3) = (
            Vec4::from_slice(pw),
            Vec4::from_slice(px),
            Vec4::from_slice(py),
            Vec4::from_slice(pz),
        );
        let (q0, q1, q2, q3) = (
            Vec4::from_slice(qw),
            Vec4::from_slice(qx),
            Vec4::from_slice(qy),
            Vec4::from_slice(qz),
        );
        (p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3).write_to_slice(rw);
        (p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2).write_to_slice(rx);
        (p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1).write_to_slice(ry);
        (p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0).write_to_slice(rz);
    }
    for i in n / 4 * 4..n {
        let (p0, p1, p2, p3) = (aw[i], ax[i], ay[i], az[i]);
        let (q0, q1, q2, q3) = (bw[i], bx[i], by[i], bz[i]);
        ow[i] = p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3;
        ox[i] = p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2;
        oy[i] = p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1;
        oz[i] = p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0;
    }
    Ok(())
}

/// Groups of exactly 4 floats, which let the compiler drop the bounds checks of SIMD loads.
fn groups(p: &[f32]) -> std::slice::ChunksExact<'_, f32> {
    p.chunks_exact(4)
}

/// The rotation matrix of `q / |q|` as glam's `Mat3A` (column vectors), for rotating many
/// vectors: `R_q v` costs 9 multiplies and 6 adds, against 2 cross products for `q v q*`.
/// The zero quaternion gives NaN entries.
fn rotation_of(q: Quat) -> Mat3A {
    let q = Vec4::from(q);
    Mat3A::from_quat(Quat::from_vec4(q / q.length()))
}

/// Rotates N interleaved vectors by one quaternion: `out_i = q v_i q^-1` (as
/// `quaternion_playground::quaternion::rotate_vector`), computed as `R_q v_i` with `R_q` built once from
/// `q / |q|` (so a non-unit `q` rotates as `q/|q|`). Right-handed, column vectors.
///
/// `v` and `out` hold 3 floats per vector, `(x, y, z)`. Errors: a length that is not a multiple
/// of 3, or `out` of another length. Singular input: `q = 0` gives NaN everywhere; NaN in `q`
/// likewise; NaN in one vector gives NaN in that output vector only.
/// Example: `q = (cos 45deg, 0, 0, sin 45deg)` (90 degrees about z) takes `[1, 0, 0]` to
/// `[0, 1, 0]`.
pub fn rotate_vectors(q: Quat, v: &[f32], out: &mut [f32]) -> BatchResult<()> {
    if v.len() % 3 != 0 {
        return Err(BatchError::NotAMultiple {
            what: "the vectors (3 numbers each, x y z)",
            multiple: 3,
            given: v.len(),
        });
    }
    check_len("the output, as long as the vectors,", v.len(), out.len())?;
    let m = rotation_of(q);
    for (pv, po) in v.chunks_exact(3).zip(out.chunks_exact_mut(3)) {
        let r = m * Vec3A::new(pv[0], pv[1], pv[2]);
        po[0] = r.x;
        po[1] = r.y;
        po[2] = r.z;
    }
    Ok(())
}

/// Rotates N vectors in the structure-of-arrays layout (planes `x`, `y`, `z` in and out, each N
/// floats long) by one quaternion: the same `R_q v_i` as [`rotate_vectors`], for 4 vectors per
/// SIMD instruction.
///
/// Errors: planes of different lengths. Singular input and NaN: as [`rotate_vectors`].
pub fn rotate_vectors_soa(q: Quat, v: [&[f32]; 3], out: [&mut [f32]; 3]) -> BatchResult<()> {
    let n = plane_len(
        "every plane (x, y, z in and out) has the same length:",
        &[
            v[0].len(),
            v[1].len(),
            v[2].len(),
            out[0].len(),
            out[1].len(),
            out[2].len(),
        ],
    )?;
    let m = rotation_of(q);
    let [vx, vy, vz] = v;
    let [ox, oy, oz] = out;
    let e = |row: usize, col: usize| m.col(col)[row];
    let (m00, m01, m02) = (e(0, 0), e(0, 1), e(0, 2));
    let (m10, m11, m12) = (e(1, 0), e(1, 1), e(1, 2));
    let (m20, m21, m22) = (e(2, 0), e(2, 1), e(2, 2));
    let s = Vec4::splat;
    let (s00, s01, s02, s10, s11, s12, s20, s21, s22) = (
        s(m00),
        s(m01),
        s(m02),
        s(m10),
        s(m11),
        s(m12),
        s(m20),
        s(m21),
        s(m22),
    );
    let src = vx
        .chunks_exact(4)
        .zip(vy.chunks_exact(4))
        .zip(vz.chunks_exact(4));
    let dst = ox
        .chunks_exact_mut(4)
        .zip(oy.chunks_exact_mut(4))
        .zip(oz.chunks_exact_mut(4));
    for (((px, py), pz), ((rx, ry), rz)) in src.zip(dst) {
        let x = Vec4::from_slice(px);
        let y = Vec4::from_slice(py);
        let z = Vec4::from_slice(pz);
        (s00 * x + s01 * y + s02 * z).write_to_slice(rx);
        (s10 * x + s11 * y + s12 * z).write_to_slice(ry);
        (s20 * x + s21 * y + s22 * z).write_to_slice(rz);
    }
    let full = n / 4 * 4;
    for i in full..n {
        let (x, y, z) = (vx[i], vy[i], vz[i]);
        ox[i] = m00 * x + m01 * y + m02 * z;
        oy[i] = m10 * x + m11 * y + m12 * z;
        oz[i] = m20 * x + m21 * y + m22 * z;
    }
    Ok(())
}

fn pairwise(
    a: &[f32],
    b: &[f32],
    out: &mut [f32],
    f: impl Fn(Quat, Quat) -> Quat,
) -> BatchResult<()> {
    quaternion_count("the start quaternions (4 numbers each)", a.len())?;
    check_len(
        "the end quaternions, as many as the starts,",
        a.len(),
        b.len(),
    )?;
    check_len("the output, as long as the starts,", a.len(), out.len())?;
    for ((pa, pb), po) in a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .zip(out.chunks_exact_mut(4))
    {
        store(f(load(pa), load(pb)), po);
    }
    Ok(())
}

/// Spherical linear interpolation of N pairs at one `t`, glam's f32 `slerp`:
/// `sin((1 - t) Omega) / sin Omega a_i + sin(t Omega) / sin Omega b_i` with `Omega` the angle
/// between `a_i` and `b_i` (the lecture's sin formula, `quaternion_playground::interpolation::slerp`).
///
/// The short way: `b_i` is negated when `a_i . b_i < 0`. Near `a_i = b_i` (dot above
/// `1 - f32::EPSILON`) it switches to nlerp, so there is no 0/0. `t` outside [0, 1]
/// extrapolates. The inputs must be unit quaternions (not normalized here).
/// Errors: lengths as [`hamilton_products`]. NaN in a pair or in `t` gives NaN in the output
/// (for `t`, every output).
/// Example: `a = [1, 0, 0, 0]`, `b = [cos 45deg, 0, 0, sin 45deg]`, `t = 1/2` gives
/// `[cos 22.5deg, 0, 0, sin 22.5deg]`.
pub fn slerp(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> BatchResult<()> {
    pairwise(a, b, out, |p, q| p.slerp(q, t))
}

/// Normalized lerp of N pairs at one `t`, glam's f32 `lerp` (which is nlerp):
/// `b_i` negated when `a_i . b_i < 0`, then `(a_i + t (b_i - a_i)) / |a_i + t (b_i - a_i)|`, as
/// `quaternion_playground::interpolation::nlerp`. The same arc as [`slerp`], at a speed that is not constant.
///
/// Errors: lengths as [`hamilton_products`]. NaN propagates as in [`slerp`]; an interpolated
/// quaternion of zero length (only for non-unit inputs, e.g. `a = -b` at `t = 1/2`) gives NaN.
pub fn nlerp(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> BatchResult<()> {
    pairwise(a, b, out, |p, q| p.lerp(q, t))
}

/// The rotation matrix `R_q` of N unit quaternions (`quaternion_playground::rotation::rotation_quaternion`),
/// 16 floats each, **row by row** (`m[16i + 4r + c]` is row r, column c), for column vectors:
///
/// ```text
/// | 1 - 2y^2 - 2z^2   2xy - 2wz         2xz + 2wy         0 |
/// | 2xy + 2wz         1 - 2x^2 - 2z^2   2yz - 2wx         0 |
/// | 2xz - 2wy         2yz + 2wx         1 - 2x^2 - 2y^2   0 |
/// | 0                 0                 0                 1 |
/// ```
///
/// The quaternions must be unit (not normalized here); a row-vector library (`v' = v M`) uses
/// the transpose, which is the same 16 numbers read column by column.
/// Errors: `q` not a multiple of 4 floats, or `out` not 4 times as long as `q`.
/// Example: `[cos 45deg, 0, 0, sin 45deg]` gives `[0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]`.
pub fn to_matrices(q: &[f32], out: &mut [f32]) -> BatchResult<()> {
    let n = quaternion_count("the quaternions (4 numbers each)", q.len())?;
    check_len("the output (16 numbers per quaternion)", 16 * n, out.len())?;
    for (pq, po) in q.chunks_exact(4).zip(out.chunks_exact_mut(16)) {
        Mat4::from_quat(load(pq))
            .transpose()
            .write_cols_to_slice(po);
    }
    Ok(())
}

/// Floating-point operations of one Hamilton product (16 multiplies, 12 adds), for the
/// benchmark's arithmetic ceiling.
pub const PRODUCT_FLOPS: usize = 28;
/// Floating-point operations of one vector rotation by a prepared `R_q` (9 multiplies, 6 adds).
pub const ROTATE_FLOPS: usize = 15;
