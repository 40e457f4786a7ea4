// Float32Array views on a QuaternionBatch's buffers in WASM memory (the fast batch path).
//
// A QuaternionBatch allocates its buffers in WASM memory once; JS writes the inputs and reads
// the results through views, and each call passes only a count, so nothing is copied. When the
// WASM memory grows (any allocation in the module can grow it), `memory.buffer` is replaced
// and every old view is detached (its length becomes 0). The getters here compare
// `memory.buffer` with the one the views were built on and rebuild them when it changed, so
// read the views through them after any call that may allocate; do not keep your own copy
// of a view across such a call.
//
// Layouts (the README's "Batch API"): quaternions 4 floats each in (w, x, y, z) order; vectors
// 3 floats (x, y, z); matrices 16 floats row by row. The SoA planes: plane k of a buffer starts
// at float k * batch.planeStride of it (`aPlanes = [w, x, y, z]`, `vectorPlanes = [x, y, z]`,
// ...; each `capacity` floats; the stride is a little more than the capacity, padded so that
// the planes are not a multiple of 4 KiB apart, which slows x86 loads down).
// NaN in the data is not checked: it propagates to the result of its own pair or vector.

/**
 * `new BatchViews(core, capacity)`: a QuaternionBatch of `capacity` items and its views.
 * `core` is the initialised WASM package (the module namespace of quaternion_playground.js).
 */
export class BatchViews {
  constructor(core, capacity) {
    this.core = core;
    this.batch = new core.QuaternionBatch(capacity);
    this.capacity = this.batch.capacity;
    this.memory = core.wasmMemory();
    this.buffer = null;
    /** How many times the views were (re)built: 1 after construction, +1 per memory growth. */
    this.builds = 0;
    this.refresh();
  }

  /** Rebuilds the views if `memory.buffer` changed; returns whether it did. */
  refresh() {
    const buffer = this.memory.buffer;
    if (buffer === this.buffer) return false;
    const c = this.capacity;
    const b = this.batch;
    const view = (ptr, floats) => new Float32Array(buffer, ptr, floats);
    const stride = b.planeStride;
    const planes = (ptr, count) => Array.from({ length: count }, (_, k) => view(ptr + 4 * k * stride, c));
    this.buffer = buffer;
    this.views = {
      a: view(b.aPtr, 4 * c),
      b: view(b.bPtr, 4 * c),
      out: view(b.outPtr, 16 * c),
      vectors: view(b.vectorsPtr, 3 * c),
      rotated: view(b.rotatedPtr, 3 * c),
    };
    this.views.aPlanes = planes(b.aPtr, 4);
    this.views.bPlanes = planes(b.bPtr, 4);
    this.views.outPlanes = planes(b.outPtr, 4);
    this.views.vectorPlanes = planes(b.vectorsPtr, 3);
    this.views.rotatedPlanes = planes(b.rotatedPtr, 3);
    this.builds++;
    return true;
  }

  /** Interleaved quaternions a (4 capacity floats). */
  get a() {
    this.refresh();
    return this.views.a;
  }
  get b() {
    this.refresh();
    return this.views.b;
  }
  /** Results: 4 floats per quaternion, or 16 per matrix (16 capacity floats). */
  get out() {
    this.refresh();
    return this.views.out;
  }
  get vectors() {
    this.refresh();
    return this.views.vectors;
  }
  get rotated() {
    this.refresh();
    return this.views.rotated;
  }
  /** SoA planes [w, x, y, z] of a, each `capacity` floats, sharing memory with `a`. */
  get aPlanes() {
    this.refresh();
    return this.views.aPlanes;
  }
  get bPlanes() {
    this.refresh();
    return this.views.bPlanes;
  }
  get outPlanes() {
    this.refresh();
    return this.views.outPlanes;
  }
  /** SoA planes [x, y, z] of the vectors. */
  get vectorPlanes() {
    this.refresh();
    return this.views.vectorPlanes;
  }
  get rotatedPlanes() {
    this.refresh();
    return this.views.rotatedPlanes;
  }

  /** Frees the WASM buffers; the views must not be used afterwards. */
  free() {
    this.batch.free();
    this.views = null;
    this.buffer = null;
  }
}
