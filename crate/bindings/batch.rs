//! The f32 batch kernels ([`crate::batch`]) for JavaScript, in two styles:
//!
//! - The fast path, [`QuaternionBatch`]: buffers allocated in WASM memory once, with a given
//!   capacity. JS fills and reads them through `Float32Array` views on `wasmMemory().buffer`
//!   at the byte offsets the getters give (`web/lib/batch.js` builds the views and rebuilds them
//!   when the memory grows, which detaches the old ones). A call then passes only a count, so
//!   nothing is copied and no object is created.
//! - Convenience functions on slices (`batchHamiltonProduct(a, b)` and so on): each copies its
//!   `Float32Array` arguments into WASM memory and returns a new `Float32Array`. Simpler, and
//!   several hundred nanoseconds slower per call.
//!
//! Layouts (see [`crate::batch`]): quaternions 4 floats each in the lecture's order
//! `(w, x, y, z)`; vectors 3 floats `(x, y, z)`; matrices 16 floats row by row. The SoA
//! methods read planes: plane `k` of a buffer starts at float `k * planeStride`.
//!
//! Bad input (a count above the capacity or not a whole number, slices of mismatched length,
//! a non-finite `t` or rotation quaternion, the zero rotation quaternion) throws an `Error` with
//! a message; nothing is written then. NaN or infinity inside the data is not checked (that
//! would cost as much as the work): it propagates to the outputs of its own pair or vector.

use glam::Quat;
use wasm_bindgen::prelude::*;

use super::js;
use crate::batch;

/// The largest capacity of a [`QuaternionBatch`]: 2^22 = 4,194,304 items, which takes 480 MiB
/// of WASM memory (30 floats per item).
pub const MAX_CAPACITY: usize = 1 << 22;

/// The WebAssembly memory of this module, for building `Float32Array` views on its `buffer`
/// at the offsets a [`QuaternionBatch`] gives. `buffer` is replaced when the memory grows.
#[wasm_bindgen(js_name = wasmMemory)]
pub fn wasm_memory() -> JsValue {
    wasm_bindgen::memory()
}

fn zeroed(len: usize) -> Result<Vec<f32>, JsError> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| {
        JsError::new(&format!(
            "not enough memory for the batch's buffers ({len} floats): choose a smaller capacity"
        ))
    })?;
    v.resize(len, 0.0);
    Ok(v)
}

/// A rotation quaternion given as 4 numbers from JS, in (w, x, y, z) order, as f32.
fn rotation(w: f64, x: f64, y: f64, z: f64) -> Result<Quat, JsError> {
    if ![w, x, y, z].iter().all(|c| c.is_finite()) {
        return Err(JsError::new(
            "the rotation quaternion's components must be finite numbers (NaN and Infinity are not allowed)",
        ));
    }
    let q = Quat::from_xyzw(x as f32, y as f32, z as f32, w as f32);
    if q.length_squared() == 0.0 || !q.length_squared().is_finite() {
        return Err(JsError::new(
            "cannot rotate by the zero quaternion (0, 0, 0, 0) (or one too small or too large for f32): it has no direction",
        ));
    }
    Ok(q)
}

fn parameter(t: f64) -> Result<f32, JsError> {
    if t.is_finite() {
        Ok(t as f32)
    } else {
        Err(JsError::new(
            "t must be a finite number (NaN and Infinity are not allowed)",
        ))
    }
}

/// Floats per 4 KiB page.
const PAGE: usize = 1024;
/// Floats between the "colours" of two planes: 80 floats = 320 bytes.
const COLOUR: usize = 80;

/// The smallest `x >= from` with `x = colour (mod PAGE)`.
fn place(from: usize, colour: usize) -> usize {
    from + (colour + PAGE - from % PAGE) % PAGE
}

/// Buffers for N quaternions, pairs and vectors in WASM memory, allocated once; see the module
/// documentation and the README's "Batch API". Every method takes the count `n` of items to
/// process (from the start of each buffer), at most the capacity.
///
/// | buffer    | floats at least | holds                                                    |
/// |-----------|-----------------|----------------------------------------------------------|
/// | `a`, `b`  | 4 capacity      | quaternions (w, x, y, z), or SoA planes w, x, y, z       |
/// | `out`     | 16 capacity     | results: quaternions (4 per item) or matrices (16 each)  |
/// | `vectors` | 3 capacity      | vectors (x, y, z), or SoA planes x, y, z                 |
/// | `rotated` | 3 capacity      | rotated vectors, same layout as `vectors`                |
///
/// In the SoA layout plane `k` of a buffer starts at float `k * planeStride` of it
/// (`planeStride >= capacity`). The stride and the buffers' starts are padded so that no two
/// streams a kernel reads and writes lie a multiple of 4 KiB apart: on x86 such loads wait for
/// unrelated stores ("4K aliasing"), which made the SoA product 3 times slower.
#[wasm_bindgen]
pub struct QuaternionBatch {
    capacity: usize,
    stride: usize,
    mem: Vec<f32>,
    /// Float offsets in `mem` of a, b, out, vectors, rotated.
    a: usize,
    b: usize,
    out: usize,
    vectors: usize,
    rotated: usize,
}

impl QuaternionBatch {
    fn ptr(&self, offset: usize) -> usize {
        self.mem.as_ptr() as usize + 4 * offset
    }
}

/// Splits `mem` at the float offsets `first < second` into the slice at `first` (length
/// `len_first`) and the mutable slice at `second` (length `len_second`).
fn split(
    mem: &mut [f32],
    first: usize,
    len_first: usize,
    second: usize,
    len_second: usize,
) -> (&[f32], &mut [f32]) {
    let (head, tail) = mem.split_at_mut(second);
    (&head[first..first + len_first], &mut tail[..len_second])
}

fn planes_mut(buf: &mut [f32], stride: usize, n: usize) -> [&mut [f32]; 4] {
    let (p0, rest) = buf.split_at_mut(stride);
    let (p1, rest) = rest.split_at_mut(stride);
    let (p2, rest) = rest.split_at_mut(stride);
    [&mut p0[..n], &mut p1[..n], &mut p2[..n], &mut rest[..n]]
}

#[wasm_bindgen]
impl QuaternionBatch {
    /// `new QuaternionBatch(capacity)`: zeroed buffers for `capacity` items (1 to 4,194,304).
    /// Throws for another capacity, or when the memory cannot grow that far.
    #[wasm_bindgen(constructor)]
    pub fn new(capacity: f64) -> Result<QuaternionBatch, JsError> {
        if !(capacity.fract() == 0.0 && (1.0..=MAX_CAPACITY as f64).contains(&capacity)) {
            return Err(JsError::new(&format!(
                "the capacity must be a whole number from 1 to {MAX_CAPACITY}, not {}",
                crate::decimal::display(capacity)
            )));
        }
        let c = capacity as usize;
        let stride = place(c, COLOUR);
        let quads = 3 * stride + c; // 4 planes, and at least 4c floats interleaved
        let triples = 2 * stride + c;
        // Offsets relative to a 4 KiB boundary, found after allocating.
        let a = 0;
        let b = place(a + quads, 4 * COLOUR);
        let out = place(b + quads, 8 * COLOUR);
        let vectors = place(out + quads.max(16 * c), 0);
        let rotated = place(vectors + triples, 4 * COLOUR);
        let len = rotated + triples + PAGE;
        let mem = zeroed(len)?;
        let base = (PAGE - (mem.as_ptr() as usize / 4) % PAGE) % PAGE;
        Ok(QuaternionBatch {
            capacity: c,
            stride,
            mem,
            a: base + a,
            b: base + b,
            out: base + out,
            vectors: base + vectors,
            rotated: base + rotated,
        })
    }

    /// How many items each buffer holds.
    #[wasm_bindgen(getter)]
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Floats from one SoA plane of a buffer to the next (at least the capacity).
    #[wasm_bindgen(getter, js_name = planeStride)]
    pub fn plane_stride(&self) -> usize {
        self.stride
    }

    /// Byte offset of buffer `a` in `wasmMemory().buffer` (4 capacity floats interleaved, or 4
    /// planes of `capacity` floats, `planeStride` apart).
    #[wasm_bindgen(getter, js_name = aPtr)]
    pub fn a_ptr(&self) -> usize {
        self.ptr(self.a)
    }

    /// Byte offset of buffer `b` (as `a`).
    #[wasm_bindgen(getter, js_name = bPtr)]
    pub fn b_ptr(&self) -> usize {
        self.ptr(self.b)
    }

    /// Byte offset of buffer `out` (16 capacity floats, or 4 planes as `a`).
    #[wasm_bindgen(getter, js_name = outPtr)]
    pub fn out_ptr(&self) -> usize {
        self.ptr(self.out)
    }

    /// Byte offset of buffer `vectors` (3 capacity floats, or 3 planes `planeStride` apart).
    #[wasm_bindgen(getter, js_name = vectorsPtr)]
    pub fn vectors_ptr(&self) -> usize {
        self.ptr(self.vectors)
    }

    /// Byte offset of buffer `rotated` (as `vectors`).
    #[wasm_bindgen(getter, js_name = rotatedPtr)]
    pub fn rotated_ptr(&self) -> usize {
        self.ptr(self.rotated)
    }

    fn count(&self, n: f64) -> Result<usize, JsError> {
        if n.fract() == 0.0 && (0.0..=self.capacity as f64).contains(&n) {
            Ok(n as usize)
        } else {
            Err(JsError::new(&format!(
                "n = {} items cannot be processed: n must be a whole number from 0 to this batch's capacity, {} (make a larger QuaternionBatch for more)",
                crate::decimal::display(n),
                self.capacity
            )))
        }
    }

    /// The interleaved inputs a, b (4n floats each) and the output (`width` n floats).
    fn pairs(&mut self, n: usize, width: usize) -> (&[f32], &[f32], &mut [f32]) {
        let (head, tail) = self.mem.split_at_mut(self.out);
        (
            &head[self.a..self.a + 4 * n],
            &head[self.b..self.b + 4 * n],
            &mut tail[..width * n],
        )
    }

    /// `out[i] = a[i] b[i]` (Hamilton product) for the first `n` interleaved pairs.
    #[wasm_bindgen(js_name = hamiltonProduct)]
    pub fn hamilton_product(&mut self, n: f64) -> Result<(), JsError> {
        let n = self.count(n)?;
        let (a, b, out) = self.pairs(n, 4);
        batch::hamilton_products(a, b, out).map_err(js)
    }

    /// The Hamilton product in the SoA layout: planes w, x, y, z of `a` and `b` (plane k at
    /// float `k * planeStride`) to the same planes of `out`.
    #[wasm_bindgen(js_name = hamiltonProductSoa)]
    pub fn hamilton_product_soa(&mut self, n: f64) -> Result<(), JsError> {
        let n = self.count(n)?;
        let (s, a0, b0) = (self.stride, self.a, self.b);
        let (head, tail) = self.mem.split_at_mut(self.out);
        let head: &[f32] = head;
        let plane = |start: usize, k: usize| &head[start + k * s..start + k * s + n];
        let a = [0, 1, 2, 3].map(|k| plane(a0, k));
        let b = [0, 1, 2, 3].map(|k| plane(b0, k));
        batch::hamilton_products_soa(a, b, planes_mut(tail, s, n)).map_err(js)
    }

    /// Rotates the first `n` interleaved vectors (x, y, z) of `vectors` by `q = (w, x, y, z)`
    /// (normalized first) into `rotated`. Throws for a zero or non-finite `q`.
    pub fn rotate(&mut self, n: f64, w: f64, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        let n = self.count(n)?;
        let q = rotation(w, x, y, z)?;
        let (v, out) = split(&mut self.mem, self.vectors, 3 * n, self.rotated, 3 * n);
        batch::rotate_vectors(q, v, out).map_err(js)
    }

    /// `rotate` in the SoA layout: planes x, y, z of `vectors` (plane k at float
    /// `k * planeStride`) to the same planes of `rotated`.
    #[wasm_bindgen(js_name = rotateSoa)]
    pub fn rotate_soa(&mut self, n: f64, w: f64, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        let n = self.count(n)?;
        let q = rotation(w, x, y, z)?;
        let s = self.stride;
        let (v, out) = split(
            &mut self.mem,
            self.vectors,
            2 * s + n,
            self.rotated,
            2 * s + n,
        );
        let (r0, rest) = out.split_at_mut(s);
        let (r1, r2) = rest.split_at_mut(s);
        batch::rotate_vectors_soa(
            q,
            [&v[..n], &v[s..s + n], &v[2 * s..2 * s + n]],
            [&mut r0[..n], &mut r1[..n], &mut r2[..n]],
        )
        .map_err(js)
    }

    /// `out[i] = slerp(a[i], b[i], t)` for the first `n` interleaved pairs of unit quaternions
    /// (the short way; glam's f32 slerp). Throws for a non-finite `t`.
    pub fn slerp(&mut self, n: f64, t: f64) -> Result<(), JsError> {
        let n = self.count(n)?;
        let t = parameter(t)?;
        let (a, b, out) = self.pairs(n, 4);
        batch::slerp(a, b, t, out).map_err(js)
    }

    /// `out[i] = nlerp(a[i], b[i], t)` for the first `n` interleaved pairs. Throws for a
    /// non-finite `t`.
    pub fn nlerp(&mut self, n: f64, t: f64) -> Result<(), JsError> {
        let n = self.count(n)?;
        let t = parameter(t)?;
        let (a, b, out) = self.pairs(n, 4);
        batch::nlerp(a, b, t, out).map_err(js)
    }

    /// `R_q` of the first `n` unit quaternions of `a`, 16 floats each, row by row, into `out`.
    #[wasm_bindgen(js_name = rotationMatrices)]
    pub fn rotation_matrices(&mut self, n: f64) -> Result<(), JsError> {
        let n = self.count(n)?;
        let (a, _, out) = self.pairs(n, 16);
        batch::to_matrices(a, out).map_err(js)
    }
}

/// `batchHamiltonProduct(a, b)`: the Hamilton products `a_i b_i` of interleaved quaternions
/// (4 floats each, w x y z) as a new `Float32Array`. Throws for lengths that differ or are not a
/// multiple of 4.
#[wasm_bindgen(js_name = batchHamiltonProduct)]
pub fn batch_hamilton_product(a: &[f32], b: &[f32]) -> Result<Vec<f32>, JsError> {
    let mut out = vec![0.0; a.len()];
    batch::hamilton_products(a, b, &mut out).map_err(js)?;
    Ok(out)
}

/// `batchRotate(w, x, y, z, vectors)`: the interleaved vectors (3 floats each) rotated by
/// `q = (w, x, y, z)` (normalized first), as a new `Float32Array`. Throws for a zero or
/// non-finite `q`, or a length that is not a multiple of 3.
#[wasm_bindgen(js_name = batchRotate)]
pub fn batch_rotate(w: f64, x: f64, y: f64, z: f64, vectors: &[f32]) -> Result<Vec<f32>, JsError> {
    let q = rotation(w, x, y, z)?;
    let mut out = vec![0.0; vectors.len()];
    batch::rotate_vectors(q, vectors, &mut out).map_err(js)?;
    Ok(out)
}

/// `batchSlerp(a, b, t)`: slerp of the interleaved unit quaternion pairs at `t`, as a new
/// `Float32Array`. Throws for mismatched lengths or a non-finite `t`.
#[wasm_bindgen(js_name = batchSlerp)]
pub fn batch_slerp(a: &[f32], b: &[f32], t: f64) -> Result<Vec<f32>, JsError> {
    let t = parameter(t)?;
    let mut out = vec![0.0; a.len()];
    batch::slerp(a, b, t, &mut out).map_err(js)?;
    Ok(out)
}

/// `batchNlerp(a, b, t)`: nlerp of the interleaved pairs at `t`, as a new `Float32Array`.
#[wasm_bindgen(js_name = batchNlerp)]
pub fn batch_nlerp(a: &[f32], b: &[f32], t: f64) -> Result<Vec<f32>, JsError> {
    let t = parameter(t)?;
    let mut out = vec![0.0; a.len()];
    batch::nlerp(a, b, t, &mut out).map_err(js)?;
    Ok(out)
}

/// `batchRotationMatrices(q)`: `R_q` of each interleaved unit quaternion, 16 floats row by row
/// per quaternion, as a new `Float32Array`.
#[wasm_bindgen(js_name = batchRotationMatrices)]
pub fn batch_rotation_matrices(q: &[f32]) -> Result<Vec<f32>, JsError> {
    let mut out = vec![0.0; 4 * q.len()];
    batch::to_matrices(q, &mut out).map_err(js)?;
    Ok(out)
}
