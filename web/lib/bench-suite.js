// The benchmark of the batch kernels against the JS libraries people would otherwise use, on
// the same data in the same page: gl-matrix, three.js (its objects and its flat-array helpers),
// Quaternion.js, plain hand-written JS loops, and this crate's WASM API in each style (f64
// objects, copied slices, views into WASM memory). Used by the benchmark page (bench.html,
// `make bench`) and by the playground's benchmark scene, which runs a small version.
//
// Method:
// - every peer gets the same random unit quaternions and vectors (rounded to f32), each in its
//   own format, prepared before timing;
// - warm-up: each peer runs for `warmMs` (at least 3 runs) so V8 has tiered its code up;
// - then `rounds` rounds; in each round every peer (in a shuffled order, so that noise from
//   other processes hits all alike) takes one sample of `k` whole-batch runs, `k` doubled after
//   the warm-up until the quickest of 3 samples lasts at least `sampleMs` (the page's clock
//   ticks in 0.1 ms);
// - the result per peer is the median time per item (ns) with the spread (min, quartiles, max);
// - afterwards every peer's output is checked against an f64 reference computed with the
//   core's f64 scalar API (a different code path): a peer whose results are off by more than
//   the tolerance is marked failed and cannot be "fastest".
// The JS peer libraries are loaded lazily with import(), so the page that does not benchmark
// does not load them.

import { BatchViews } from './batch.js';

/** The JS peer libraries, loaded on first use. */
export async function loadPeers() {
  const [glMatrix, threeQuaternion, threeVector3, threeMatrix4, quaternionJs] = await Promise.all([
    import('gl-matrix'),
    import('three/src/math/Quaternion.js'),
    import('three/src/math/Vector3.js'),
    import('three/src/math/Matrix4.js'),
    import('quaternion'),
  ]);
  return {
    glMatrix,
    three: { Quaternion: threeQuaternion.Quaternion, Vector3: threeVector3.Vector3, Matrix4: threeMatrix4.Matrix4 },
    QuaternionJs: quaternionJs.Quaternion ?? quaternionJs.default,
  };
}

/** A seeded PRNG (mulberry32), numbers in [0, 1). */
export function random(seed) {
  let s = seed | 0;
  return () => {
    s = (s + 0x6d2b79f5) | 0;
    let t = Math.imul(s ^ (s >>> 15), 1 | s);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function unitQuaternion(rand) {
  for (;;) {
    const q = [0, 0, 0, 0].map(() => 2 * rand() - 1);
    const len = Math.hypot(...q);
    if (len > 0.1 && len <= 1) return q.map((c) => Math.fround(c / len));
  }
}

/**
 * The data of one workload: `n` pairs of unit quaternions `a`, `b` (interleaved, w x y z,
 * values rounded to f32, stored as f64), `n` vectors `v` (x y z), one rotation `q`, and `t`.
 */
export function makeData(n, seed = 1) {
  const rand = random(seed);
  const a = new Float64Array(4 * n);
  const b = new Float64Array(4 * n);
  const v = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    a.set(unitQuaternion(rand), 4 * i);
    b.set(unitQuaternion(rand), 4 * i);
    for (let k = 0; k < 3; k++) v[3 * i + k] = Math.fround(10 * rand() - 5);
  }
  return { n, a, b, v, q: unitQuaternion(rand), t: 0.3 };
}

/** @type {(buf: ArrayLike<number>, i: number) => [number, number, number, number]} */
const quat = (buf, i) => [buf[4 * i], buf[4 * i + 1], buf[4 * i + 2], buf[4 * i + 3]];
const vec = (buf, i) => [buf[3 * i], buf[3 * i + 1], buf[3 * i + 2]];
/** @type {(q: [number, number, number, number]) => [number, number, number, number]} */
const xyzw = ([w, x, y, z]) => [x, y, z, w];
const wxyz = (s) => [s[3], s[0], s[1], s[2]];
/** A column-major 4x4 matrix (gl-matrix, three.js) read row by row. */
const rowsOf = (m) => [0, 1, 2, 3].flatMap((r) => [m[r], m[4 + r], m[8 + r], m[12 + r]]);

function interleaved32(buf) {
  return Float32Array.from(buf);
}

/**
 * One set of `count` planes of `n` floats per entry of `bufs`, all in one ArrayBuffer, with the planes'
 * distances padded so that none is a multiple of 4 KiB (the same padding as QuaternionBatch:
 * on x86, loads from an address a multiple of 4 KiB away from a recent store wait for it).
 * Fills each set from its interleaved buffer (`count` numbers per item), if not null.
 */
function planes32(bufs, count, n) {
  const stride = n + ((80 - (n % 1024) + 1024) % 1024);
  const memory = new Float32Array(stride * count * bufs.length);
  return bufs.map((buf, g) => {
    const set = Array.from({ length: count }, (_, k) => memory.subarray((g * count + k) * stride, (g * count + k) * stride + n));
    if (buf) set.forEach((p, k) => {
      for (let i = 0; i < n; i++) p[i] = buf[count * i + k];
    });
    return set;
  });
}

function xyzw32(buf, n) {
  const out = new Float32Array(4 * n);
  for (let i = 0; i < n; i++) out.set(xyzw(quat(buf, i)), 4 * i);
  return out;
}

/** The f64 reference of item `i`, from the core's f64 scalar API. */
function reference(core, kind, data, i) {
  const { Quaternion, Matrix4 } = core;
  const mk = (buf) => new Quaternion(...quat(buf, i));
  const free = (...xs) => xs.forEach((x) => x.free());
  const p = mk(data.a);
  const q = mk(data.b);
  try {
    switch (kind) {
      case 'product':
      case 'product-per-call': {
        const r = p.mul(q);
        const out = r.toArray();
        free(r);
        return out;
      }
      case 'rotate': {
        const r = new Quaternion(...data.q);
        const out = r.rotate(...vec(data.v, i));
        free(r);
        return out;
      }
      case 'slerp': {
        const r = core.slerp(p, q, data.t);
        const out = r.toArray();
        free(r);
        return out;
      }
      case 'nlerp': {
        const r = core.nlerp(p, q, data.t);
        const out = r.toArray();
        free(r);
        return out;
      }
      case 'matrix': {
        const m = Matrix4.rotationQuaternion(p);
        const out = m.toArray();
        free(m);
        return out;
      }
      default:
        throw new Error(`unknown workload ${kind}`);
    }
  } finally {
    free(p, q);
  }
}

/** The tolerance of the check, per workload (f32 results against the f64 reference). */
export const TOLERANCE = { product: 2e-6, 'product-per-call': 2e-6, rotate: 2e-5, slerp: 2e-5, nlerp: 2e-6, matrix: 2e-6 };

// ---- the peers of each workload ----------------------------------------------------------
// A peer: { id, label, family: 'wasm' | 'js', style, setup(ctx) -> { prepare?(), run(), read(i) } }.
// `ctx = { core, libs, data, views }`; `read(i)` gives item i in the canonical form: (w, x, y, z),
// (x, y, z) or 16 numbers row by row.

function wasmViews(kind, soa = false) {
  return {
    id: `wasm-views${soa ? '-soa' : ''}`,
    label: `WASM views${soa ? ' (SoA)' : ''}`,
    family: 'wasm',
    style: soa ? 'views, structure of arrays' : 'views, interleaved',
    setup({ data, views }) {
      const { n } = data;
      const batch = views.batch;
      const c = views.capacity;
      const [qw, qx, qy, qz] = data.q;
      const prepare = () => {
        if (kind === 'rotate') {
          if (soa) {
            const [x, y, z] = views.vectorPlanes;
            for (let i = 0; i < n; i++) {
              x[i] = data.v[3 * i];
              y[i] = data.v[3 * i + 1];
              z[i] = data.v[3 * i + 2];
            }
          } else views.vectors.set(data.v);
        } else if (soa) {
          const A = views.aPlanes;
          const B = views.bPlanes;
          for (let i = 0; i < n; i++)
            for (let k = 0; k < 4; k++) {
              A[k][i] = data.a[4 * i + k];
              B[k][i] = data.b[4 * i + k];
            }
        } else {
          views.a.set(data.a);
          views.b.set(data.b);
        }
      };
      const runs = {
        product: soa ? () => batch.hamiltonProductSoa(n) : () => batch.hamiltonProduct(n),
        rotate: soa ? () => batch.rotateSoa(n, qw, qx, qy, qz) : () => batch.rotate(n, qw, qx, qy, qz),
        slerp: () => batch.slerp(n, data.t),
        nlerp: () => batch.nlerp(n, data.t),
        matrix: () => batch.rotationMatrices(n),
      };
      const read = (i) => {
        if (kind === 'rotate') {
          if (soa) return views.rotatedPlanes.map((p) => p[i]);
          return Array.from(views.rotated.subarray(3 * i, 3 * i + 3));
        }
        if (kind === 'matrix') return Array.from(views.out.subarray(16 * i, 16 * i + 16));
        if (soa) return views.outPlanes.map((p) => p[i]);
        return Array.from(views.out.subarray(4 * i, 4 * i + 4));
      };
      void c;
      return { prepare, run: runs[kind], read };
    },
  };
}

function wasmSlices(kind) {
  return {
    id: 'wasm-slices',
    label: 'WASM slices',
    family: 'wasm',
    style: 'slices (copied in, new Float32Array out)',
    setup({ core, data }) {
      const a = interleaved32(data.a);
      const b = interleaved32(data.b);
      const v = interleaved32(data.v);
      const [qw, qx, qy, qz] = data.q;
      let out = null;
      const runs = {
        product: () => (out = core.batchHamiltonProduct(a, b)),
        rotate: () => (out = core.batchRotate(qw, qx, qy, qz, v)),
        slerp: () => (out = core.batchSlerp(a, b, data.t)),
        nlerp: () => (out = core.batchNlerp(a, b, data.t)),
        matrix: () => (out = core.batchRotationMatrices(a)),
      };
      const width = { rotate: 3, matrix: 16 }[kind] ?? 4;
      return { run: runs[kind], read: (i) => Array.from(out.subarray(width * i, width * i + width)) };
    },
  };
}

function plainJs(kind, soa = false) {
  return {
    id: `js-plain${soa ? '-soa' : ''}`,
    label: `plain JS loop${soa ? ' (SoA)' : ''}`,
    family: 'js',
    style: soa ? 'Float32Array planes' : 'Float32Array, interleaved',
    setup({ data }) {
      const { n, t } = data;
      if (kind === 'product' && soa) {
        const [[aw, ax, ay, az], [bw, bx, by, bz], o] = planes32([data.a, data.b, null], 4, n);
        const [ow, ox, oy, oz] = o;
        return {
          run() {
            for (let i = 0; i < n; i++) {
              const p0 = aw[i], p1 = ax[i], p2 = ay[i], p3 = az[i];
              const q0 = bw[i], q1 = bx[i], q2 = by[i], q3 = bz[i];
              ow[i] = p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3;
              ox[i] = p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2;
              oy[i] = p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1;
              oz[i] = p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0;
            }
          },
          read: (i) => o.map((p) => p[i]),
        };
      }
      if (kind === 'rotate') {
        // R_q once, then 9 multiplies and 6 adds per vector: the same algorithm as the kernel.
        const [w, x, y, z] = data.q;
        const m00 = 1 - 2 * (y * y + z * z), m01 = 2 * (x * y - w * z), m02 = 2 * (x * z + w * y);
        const m10 = 2 * (x * y + w * z), m11 = 1 - 2 * (x * x + z * z), m12 = 2 * (y * z - w * x);
        const m20 = 2 * (x * z - w * y), m21 = 2 * (y * z + w * x), m22 = 1 - 2 * (x * x + y * y);
        if (soa) {
          const [[vx, vy, vz], o] = planes32([data.v, null], 3, n);
          const [ox, oy, oz] = o;
          return {
            run() {
              for (let i = 0; i < n; i++) {
                const a = vx[i], b = vy[i], c = vz[i];
                ox[i] = m00 * a + m01 * b + m02 * c;
                oy[i] = m10 * a + m11 * b + m12 * c;
                oz[i] = m20 * a + m21 * b + m22 * c;
              }
            },
            read: (i) => o.map((p) => p[i]),
          };
        }
        const v = interleaved32(data.v);
        const out = new Float32Array(3 * n);
        return {
          run() {
            for (let i = 0; i < 3 * n; i += 3) {
              const a = v[i], b = v[i + 1], c = v[i + 2];
              out[i] = m00 * a + m01 * b + m02 * c;
              out[i + 1] = m10 * a + m11 * b + m12 * c;
              out[i + 2] = m20 * a + m21 * b + m22 * c;
            }
          },
          read: (i) => Array.from(out.subarray(3 * i, 3 * i + 3)),
        };
      }
      const a = interleaved32(data.a);
      const b = interleaved32(data.b);
      const width = kind === 'matrix' ? 16 : 4;
      const out = new Float32Array(width * n);
      const read = (i) => Array.from(out.subarray(width * i, width * i + width));
      if (kind === 'product') {
        return {
          run() {
            for (let i = 0; i < 4 * n; i += 4) {
              const p0 = a[i], p1 = a[i + 1], p2 = a[i + 2], p3 = a[i + 3];
              const q0 = b[i], q1 = b[i + 1], q2 = b[i + 2], q3 = b[i + 3];
              out[i] = p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3;
              out[i + 1] = p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2;
              out[i + 2] = p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1;
              out[i + 3] = p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0;
            }
          },
          read,
        };
      }
      if (kind === 'nlerp' || kind === 'slerp') {
        const slerp = kind === 'slerp';
        return {
          run() {
            for (let i = 0; i < 4 * n; i += 4) {
              const p0 = a[i], p1 = a[i + 1], p2 = a[i + 2], p3 = a[i + 3];
              let q0 = b[i], q1 = b[i + 1], q2 = b[i + 2], q3 = b[i + 3];
              let d = p0 * q0 + p1 * q1 + p2 * q2 + p3 * q3;
              if (d < 0) {
                q0 = -q0; q1 = -q1; q2 = -q2; q3 = -q3; d = -d;
              }
              let s0 = 1 - t;
              let s1 = t;
              if (slerp && d < 1 - 1e-6) {
                const omega = Math.acos(d);
                const sin = Math.sin(omega);
                s0 = Math.sin((1 - t) * omega) / sin;
                s1 = Math.sin(t * omega) / sin;
              }
              let r0 = s0 * p0 + s1 * q0, r1 = s0 * p1 + s1 * q1, r2 = s0 * p2 + s1 * q2, r3 = s0 * p3 + s1 * q3;
              if (!slerp || d >= 1 - 1e-6) {
                const len = Math.sqrt(r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3);
                r0 /= len; r1 /= len; r2 /= len; r3 /= len;
              }
              out[i] = r0; out[i + 1] = r1; out[i + 2] = r2; out[i + 3] = r3;
            }
          },
          read,
        };
      }
      // matrix: R_q row by row.
      return {
        run() {
          for (let i = 0, j = 0; i < 4 * n; i += 4, j += 16) {
            const w = a[i], x = a[i + 1], y = a[i + 2], z = a[i + 3];
            out[j] = 1 - 2 * (y * y + z * z); out[j + 1] = 2 * (x * y - w * z); out[j + 2] = 2 * (x * z + w * y); out[j + 3] = 0;
            out[j + 4] = 2 * (x * y + w * z); out[j + 5] = 1 - 2 * (x * x + z * z); out[j + 6] = 2 * (y * z - w * x); out[j + 7] = 0;
            out[j + 8] = 2 * (x * z - w * y); out[j + 9] = 2 * (y * z + w * x); out[j + 10] = 1 - 2 * (x * x + y * y); out[j + 11] = 0;
            out[j + 12] = 0; out[j + 13] = 0; out[j + 14] = 0; out[j + 15] = 1;
          }
        },
        read,
      };
    },
  };
}

function glMatrixPeer(kind) {
  return {
    id: 'gl-matrix',
    label: 'gl-matrix',
    family: 'js',
    style: 'one Float32Array per quaternion (x y z w)',
    setup({ libs, data }) {
      const { quat: Q, vec3: V, mat4: M } = libs.glMatrix;
      const { n, t } = data;
      const a = Array.from({ length: n }, (_, i) => Q.fromValues(...xyzw(quat(data.a, i))));
      const b = Array.from({ length: n }, (_, i) => Q.fromValues(...xyzw(quat(data.b, i))));
      if (kind === 'rotate') {
        const q = Q.fromValues(...xyzw(data.q));
        const v = Array.from({ length: n }, (_, i) => V.fromValues(...vec(data.v, i)));
        const out = Array.from({ length: n }, () => V.create());
        return {
          run() {
            for (let i = 0; i < n; i++) V.transformQuat(out[i], v[i], q);
          },
          read: (i) => Array.from(out[i]),
        };
      }
      if (kind === 'matrix') {
        const out = Array.from({ length: n }, () => M.create());
        return {
          run() {
            for (let i = 0; i < n; i++) M.fromQuat(out[i], a[i]);
          },
          read: (i) => rowsOf(out[i]),
        };
      }
      const out = Array.from({ length: n }, () => Q.create());
      const runs = {
        product() {
          for (let i = 0; i < n; i++) Q.multiply(out[i], a[i], b[i]);
        },
        slerp() {
          for (let i = 0; i < n; i++) Q.slerp(out[i], a[i], b[i], t);
        },
      };
      return { run: runs[kind], read: (i) => wxyz(out[i]) };
    },
  };
}

function threeObjects(kind) {
  return {
    id: 'three-objects',
    label: 'three.js objects',
    family: 'js',
    style: 'Quaternion / Vector3 / Matrix4 objects',
    setup({ libs, data }) {
      const { Quaternion, Vector3, Matrix4 } = libs.three;
      const { n, t } = data;
      const mk = (buf, i) => new Quaternion(...xyzw(quat(buf, i)));
      const a = Array.from({ length: n }, (_, i) => mk(data.a, i));
      const b = Array.from({ length: n }, (_, i) => mk(data.b, i));
      if (kind === 'rotate') {
        const q = new Quaternion(...xyzw(data.q));
        const v = Array.from({ length: n }, (_, i) => new Vector3(...vec(data.v, i)));
        const out = Array.from({ length: n }, () => new Vector3());
        return {
          run() {
            for (let i = 0; i < n; i++) out[i].copy(v[i]).applyQuaternion(q);
          },
          read: (i) => [out[i].x, out[i].y, out[i].z],
        };
      }
      if (kind === 'matrix') {
        const out = Array.from({ length: n }, () => new Matrix4());
        return {
          run() {
            for (let i = 0; i < n; i++) out[i].makeRotationFromQuaternion(a[i]);
          },
          read: (i) => rowsOf(out[i].elements),
        };
      }
      const out = Array.from({ length: n }, () => new Quaternion());
      const runs = {
        product() {
          for (let i = 0; i < n; i++) out[i].multiplyQuaternions(a[i], b[i]);
        },
        slerp() {
          for (let i = 0; i < n; i++) out[i].slerpQuaternions(a[i], b[i], t);
        },
      };
      return { run: runs[kind], read: (i) => [out[i].w, out[i].x, out[i].y, out[i].z] };
    },
  };
}

function threeFlat(kind) {
  return {
    id: 'three-flat',
    label: 'three.js flat arrays',
    family: 'js',
    style: kind === 'rotate' ? 'Vector3.fromArray / applyQuaternion / toArray' : 'Quaternion.multiplyQuaternionsFlat / slerpFlat',
    setup({ libs, data }) {
      const { Quaternion, Vector3 } = libs.three;
      const { n, t } = data;
      if (kind === 'rotate') {
        const q = new Quaternion(...xyzw(data.q));
        const v = interleaved32(data.v);
        const out = new Float32Array(3 * n);
        const tmp = new Vector3();
        return {
          run() {
            for (let i = 0; i < 3 * n; i += 3) tmp.fromArray(v, i).applyQuaternion(q).toArray(out, i);
          },
          read: (i) => Array.from(out.subarray(3 * i, 3 * i + 3)),
        };
      }
      const a = xyzw32(data.a, n);
      const b = xyzw32(data.b, n);
      const out = new Float32Array(4 * n);
      const runs = {
        product() {
          for (let i = 0; i < 4 * n; i += 4) Quaternion.multiplyQuaternionsFlat(out, i, a, i, b, i);
        },
        slerp() {
          for (let i = 0; i < 4 * n; i += 4) Quaternion.slerpFlat(out, i, a, i, b, i, t);
        },
      };
      return { run: runs[kind], read: (i) => wxyz(out.subarray(4 * i, 4 * i + 4)) };
    },
  };
}

function quaternionJsPeer(kind) {
  return {
    id: 'quaternion-js',
    label: 'Quaternion.js',
    family: 'js',
    style: 'immutable objects (a new one per result)',
    setup({ libs, data }) {
      const Q = libs.QuaternionJs;
      const { n, t } = data;
      const a = Array.from({ length: n }, (_, i) => new Q(...quat(data.a, i)));
      const b = Array.from({ length: n }, (_, i) => new Q(...quat(data.b, i)));
      const out = new Array(n);
      if (kind === 'rotate') {
        const q = new Q(...data.q);
        const v = Array.from({ length: n }, (_, i) => vec(data.v, i));
        return {
          run() {
            for (let i = 0; i < n; i++) out[i] = q.rotateVector(v[i]);
          },
          read: (i) => out[i],
        };
      }
      if (kind === 'matrix') {
        return {
          run() {
            for (let i = 0; i < n; i++) out[i] = a[i].toMatrix4();
          },
          read: (i) => out[i],
        };
      }
      const runs = {
        product() {
          for (let i = 0; i < n; i++) out[i] = a[i].mul(b[i]);
        },
        slerp() {
          for (let i = 0; i < n; i++) out[i] = a[i].slerp(b[i])(t);
        },
      };
      return { run: runs[kind], read: (i) => [out[i].w, out[i].x, out[i].y, out[i].z] };
    },
  };
}

// ---- one product per call, through each API style ----------------------------------------
function perCall(style) {
  const labels = {
    objects: ['WASM f64 objects, one call each', 'Quaternion objects: p.mul(q) returns a new object (freed)'],
    slices: ['WASM slices, one call each', 'batchHamiltonProduct(4 floats, 4 floats) per pair'],
    views: ['WASM views, one call each', 'write 8 floats to the views, hamiltonProduct(1), read 4'],
    glmatrix: ['gl-matrix, one call each', 'quat.multiply per pair'],
  };
  return {
    id: `per-call-${style}`,
    label: labels[style][0],
    family: style === 'glmatrix' ? 'js' : 'wasm',
    style: labels[style][1],
    setup({ core, libs, data, views }) {
      const { n } = data;
      if (style === 'objects') {
        const a = Array.from({ length: n }, (_, i) => new core.Quaternion(...quat(data.a, i)));
        const b = Array.from({ length: n }, (_, i) => new core.Quaternion(...quat(data.b, i)));
        const out = new Float64Array(4 * n);
        return {
          run() {
            for (let i = 0; i < n; i++) {
              const r = a[i].mul(b[i]);
              out[4 * i] = r.w;
              r.free();
            }
          },
          read: (i) => {
            const r = a[i].mul(b[i]);
            const v = r.toArray();
            r.free();
            return v;
          },
          dispose: () => [...a, ...b].forEach((q) => q.free()),
        };
      }
      if (style === 'slices') {
        const a = Array.from({ length: n }, (_, i) => Float32Array.from(quat(data.a, i)));
        const b = Array.from({ length: n }, (_, i) => Float32Array.from(quat(data.b, i)));
        const out = new Array(n);
        return {
          run() {
            for (let i = 0; i < n; i++) out[i] = core.batchHamiltonProduct(a[i], b[i]);
          },
          read: (i) => Array.from(out[i]),
        };
      }
      if (style === 'views') {
        const a = interleaved32(data.a);
        const b = interleaved32(data.b);
        const result = new Float32Array(4 * n);
        const batch = views.batch;
        return {
          run() {
            const va = views.a;
            const vb = views.b;
            const vo = views.out;
            for (let i = 0; i < 4 * n; i += 4) {
              va[0] = a[i]; va[1] = a[i + 1]; va[2] = a[i + 2]; va[3] = a[i + 3];
              vb[0] = b[i]; vb[1] = b[i + 1]; vb[2] = b[i + 2]; vb[3] = b[i + 3];
              batch.hamiltonProduct(1);
              result[i] = vo[0]; result[i + 1] = vo[1]; result[i + 2] = vo[2]; result[i + 3] = vo[3];
            }
          },
          read: (i) => Array.from(result.subarray(4 * i, 4 * i + 4)),
        };
      }
      return glMatrixPeer('product').setup({ libs, data });
    },
  };
}

/** The peers of each workload, WASM first. */
export function peersFor(kind) {
  switch (kind) {
    case 'product':
      return [wasmViews(kind), wasmViews(kind, true), wasmSlices(kind), plainJs(kind), plainJs(kind, true), glMatrixPeer(kind), threeObjects(kind), threeFlat(kind), quaternionJsPeer(kind)];
    case 'rotate':
      return [wasmViews(kind), wasmViews(kind, true), wasmSlices(kind), plainJs(kind), plainJs(kind, true), glMatrixPeer(kind), threeObjects(kind), threeFlat(kind), quaternionJsPeer(kind)];
    case 'slerp':
      return [wasmViews(kind), wasmSlices(kind), plainJs(kind), glMatrixPeer(kind), threeObjects(kind), threeFlat(kind), quaternionJsPeer(kind)];
    case 'nlerp':
      return [wasmViews(kind), wasmSlices(kind), plainJs(kind)];
    case 'matrix':
      return [wasmViews(kind), wasmSlices(kind), plainJs(kind), glMatrixPeer(kind), threeObjects(kind), quaternionJsPeer(kind)];
    case 'product-per-call':
      return [perCall('objects'), perCall('slices'), perCall('views'), perCall('glmatrix')];
    default:
      throw new Error(`unknown workload ${kind}`);
  }
}

const now = () => performance.now();

function summary(values) {
  const s = [...values].sort((x, y) => x - y);
  const at = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  return { median: at(0.5), p25: at(0.25), p75: at(0.75), min: s[0], max: s[s.length - 1] };
}

function shuffle(list, rand) {
  const out = [...list];
  for (let i = out.length - 1; i > 0; i--) {
    const j = Math.floor(rand() * (i + 1));
    [out[i], out[j]] = [out[j], out[i]];
  }
  return out;
}

/** Indices to check: all up to 4096 items, else 4096 spread over the batch plus both ends. */
function checkIndices(n) {
  if (n <= 4096) return Array.from({ length: n }, (_, i) => i);
  const out = new Set([0, n - 1]);
  for (let k = 0; k < 4096; k++) out.add(Math.floor((k * n) / 4096));
  return [...out];
}

/**
 * Runs one workload (`kind` at `n` items) over its peers and returns one result per peer:
 * `{ id, label, family, style, ns_per_item: {median, p25, p75, min, max}, runs_per_sample,
 * samples, check: {max_diff, tolerance, ok} }`.
 * `views` is a BatchViews with capacity >= n (shared by the workloads of one page).
 */
export function runWorkload({ core, libs, views, kind, n, warmMs = 150, rounds = 11, sampleMs = 8, seed = 7, only = null }) {
  const data = makeData(n, seed);
  const rand = random(seed + 1);
  let peers = peersFor(kind);
  if (only) peers = peers.filter((p) => only.includes(p.id));
  const live = peers.map((peer) => ({ peer, impl: peer.setup({ core, libs, data, views }), samples: [], k: 1 }));
  for (const p of live) {
    p.impl.prepare?.();
    const t0 = now();
    let runs = 0;
    while (runs < 3 || now() - t0 < warmMs) {
      p.impl.run();
      runs++;
    }
    // Calibrate: double the runs per sample until the quickest of 3 samples lasts at least
    // sampleMs (the quickest, so that one sample slowed by a pause cannot stop it early).
    p.k = 1;
    for (;;) {
      let quickest = Infinity;
      for (let rep = 0; rep < 3; rep++) {
        const t1 = now();
        for (let k = 0; k < p.k; k++) p.impl.run();
        quickest = Math.min(quickest, now() - t1);
      }
      if (quickest >= sampleMs) break;
      p.k *= 2;
    }
  }
  for (let r = 0; r < rounds; r++) {
    for (const p of shuffle(live, rand)) {
      p.impl.prepare?.();
      const t0 = now();
      for (let k = 0; k < p.k; k++) p.impl.run();
      const ms = (now() - t0) / p.k;
      p.samples.push((ms * 1e6) / n);
    }
  }
  const indices = checkIndices(n);
  const refs = indices.map((i) => reference(core, kind, data, i));
  const tolerance = TOLERANCE[kind];
  const results = live.map((p) => {
    p.impl.prepare?.();
    p.impl.run();
    let maxDiff = 0;
    indices.forEach((i, j) => {
      const got = p.impl.read(i);
      const want = refs[j];
      // Interpolated rotations are compared up to sign (q and -q are the same rotation:
      // Quaternion.js negates the start instead of the end when a . b < 0).
      const signs = kind === 'slerp' || kind === 'nlerp' ? [1, -1] : [1];
      const diff = Math.min(
        ...signs.map((sign) => {
          let worst = 0;
          for (let c = 0; c < want.length; c++) {
            const d = Math.abs(sign * got[c] - want[c]);
            worst = Number.isNaN(d) ? Infinity : Math.max(worst, d);
          }
          return worst;
        }),
      );
      maxDiff = Math.max(maxDiff, diff);
    });
    p.impl.dispose?.();
    return {
      id: p.peer.id,
      label: p.peer.label,
      family: p.peer.family,
      style: p.peer.style,
      ns_per_item: summary(p.samples),
      runs_per_sample: p.k,
      samples: p.samples.length,
      check: { max_diff: maxDiff, tolerance, ok: maxDiff <= tolerance, checked: indices.length },
    };
  });
  return { kind, n, results };
}

/** The fastest JS peer and the fastest WASM peer of a workload (failed checks excluded). */
export function fastest(workload) {
  const pick = (family) =>
    workload.results.filter((r) => r.family === family && r.check.ok).reduce((best, r) => (!best || r.ns_per_item.median < best.ns_per_item.median ? r : best), null);
  return { js: pick('js'), wasm: pick('wasm') };
}

export { BatchViews };
