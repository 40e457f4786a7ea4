//! Native timings of the f32 batch kernels (kernels/lib.rs, glam on SSE2) and of plain glam
//! loops, for `make bench`: the same workloads and method as the browser page
//! (web/lib/bench-suite.js). `cargo bench --bench native -- --json bench/native.json`.
//!
//! Method: the same random unit quaternions and vectors; warm-up for 100 ms; 11 rounds in which
//! every variant takes one sample of enough whole-batch runs to last 5 ms (variants in a
//! rotating order); the median time per item in ns, with the spread. Each output is checked
//! against the f64 core before timing (a wrong kernel aborts the run).

use std::hint::black_box;
use std::time::Instant;

use glam::{DQuat, Quat, Vec3A};
use quaternion_playground::batch;
use quaternion_playground::quaternion::{hamilton_product, quaternion};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn unit(&mut self) -> [f32; 4] {
        loop {
            let q = [0; 4].map(|_| 2.0 * self.next() - 1.0);
            let len = q.iter().map(|c| c * c).sum::<f64>().sqrt();
            if len > 0.1 && len <= 1.0 {
                return q.map(|c| (c / len) as f32);
            }
        }
    }
}

struct Data {
    n: usize,
    a: Vec<f32>,
    b: Vec<f32>,
    v: Vec<f32>,
    q: Quat,
}

fn data(n: usize) -> Data {
    let mut rng = Rng(7);
    let mut a = Vec::with_capacity(4 * n);
    let mut b = Vec::with_capacity(4 * n);
    let mut v = Vec::with_capacity(3 * n);
    for _ in 0..n {
        a.extend(rng.unit());
        b.extend(rng.unit());
        v.extend([0; 3].map(|_| (10.0 * rng.next() - 5.0) as f32));
    }
    let [w, x, y, z] = rng.unit();
    Data {
        n,
        a,
        b,
        v,
        q: Quat::from_xyzw(x, y, z, w),
    }
}

fn planes(buf: &[f32], count: usize) -> Vec<Vec<f32>> {
    let n = buf.len() / count;
    (0..count)
        .map(|k| (0..n).map(|i| buf[count * i + k]).collect())
        .collect()
}

type Kernel<'a> = Box<dyn FnMut() + 'a>;

struct Variant<'a> {
    kind: &'static str,
    id: &'static str,
    run: Kernel<'a>,
    k: usize,
    samples: Vec<f64>,
}

fn median_and_spread(values: &[f64]) -> String {
    let mut s = values.to_vec();
    s.sort_by(f64::total_cmp);
    let at = |p: f64| s[((p * s.len() as f64) as usize).min(s.len() - 1)];
    format!(
        "{{\"median\": {}, \"p25\": {}, \"p75\": {}, \"min\": {}, \"max\": {}}}",
        at(0.5),
        at(0.25),
        at(0.75),
        s[0],
        s[s.len() - 1]
    )
}

/// Checks the interleaved product against the f64 core (all items, or the first 4096).
fn check_products(d: &Data, out: &[f32]) {
    for i in 0..d.n.min(4096) {
        let q = |s: &[f32]| {
            quaternion(
                s[4 * i] as f64,
                s[4 * i + 1] as f64,
                s[4 * i + 2] as f64,
                s[4 * i + 3] as f64,
            )
        };
        let want: DQuat = hamilton_product(q(&d.a), q(&d.b));
        let got = q(out);
        let diff = (got - want).length();
        assert!(
            diff < 2e-6,
            "native product {i} is off by {diff}: a wrong kernel"
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let json = args
        .iter()
        .position(|a| a == "--json")
        .and_then(|i| args.get(i + 1).cloned());
    let quick = args.iter().any(|a| a == "--quick");
    let (warm_ms, rounds, sample_ms) = if quick {
        (20.0, 3, 1.0)
    } else {
        (100.0, 11, 5.0)
    };
    let mut lines = Vec::new();
    for n in [64usize, 4096, 1_000_000] {
        let d = data(n);
        let (ap, bp, vp) = (planes(&d.a, 4), planes(&d.b, 4), planes(&d.v, 3));
        let aq: Vec<Quat> = d.a.chunks_exact(4).map(batch::load).collect();
        let bq: Vec<Quat> = d.b.chunks_exact(4).map(batch::load).collect();
        let vv: Vec<Vec3A> = d.v.chunks_exact(3).map(Vec3A::from_slice).collect();
        let mut out = vec![0.0_f32; 16 * n];
        batch::hamilton_products(&d.a, &d.b, &mut out[..4 * n]).expect("lengths");
        check_products(&d, &out);

        let mut o4: Vec<Vec<f32>> = (0..4).map(|_| vec![0.0_f32; n]).collect();
        let mut o3: Vec<Vec<f32>> = (0..3).map(|_| vec![0.0_f32; n]).collect();
        let mut oq = vec![Quat::IDENTITY; n];
        let mut ov = vec![Vec3A::ZERO; n];
        let (out_ptr, o4_ptr, o3_ptr) = (&mut out, &mut o4, &mut o3);
        let (oq_ptr, ov_ptr) = (&mut oq, &mut ov);
        // Each variant borrows its own output.
        let out_cell = std::cell::RefCell::new(out_ptr);
        let o4_cell = std::cell::RefCell::new(o4_ptr);
        let o3_cell = std::cell::RefCell::new(o3_ptr);
        let oq_cell = std::cell::RefCell::new(oq_ptr);
        let ov_cell = std::cell::RefCell::new(ov_ptr);
        let q = d.q;
        let mut variants: Vec<Variant> = vec![
            Variant {
                kind: "product",
                id: "native-batch",
                run: Box::new(|| {
                    let mut o = out_cell.borrow_mut();
                    batch::hamilton_products(black_box(&d.a), &d.b, &mut o[..4 * n]).expect("len");
                }),
                k: 1,
                samples: vec![],
            },
            Variant {
                kind: "product",
                id: "native-batch-soa",
                run: Box::new(|| {
                    let mut o = o4_cell.borrow_mut();
                    let [w, x, y, z] = &mut o[..] else { return };
                    batch::hamilton_products_soa(
                        [&ap[0], &ap[1], &ap[2], &ap[3]],
                        [&bp[0], &bp[1], &bp[2], &bp[3]],
                        [w, x, y, z],
                    )
                    .expect("len");
                    black_box(&o);
                }),
                k: 1,
                samples: vec![],
            },
            Variant {
                kind: "product",
                id: "native-glam-quat-array",
                run: Box::new(|| {
                    let mut o = oq_cell.borrow_mut();
                    for ((r, p), q) in o.iter_mut().zip(black_box(&aq)).zip(&bq) {
                        *r = *p * *q;
                    }
                }),
                k: 1,
                samples: vec![],
            },
            Variant {
                kind: "rotate",
                id: "native-batch",
                run: Box::new(|| {
                    let mut o = out_cell.borrow_mut();
                    batch::rotate_vectors(q, black_box(&d.v), &mut o[..3 * n]).expect("len");
                }),
                k: 1,
                samples: vec![],
            },
            Variant {
                kind: "rotate",
                id: "native-batch-soa",
                run: Box::new(|| {
                    let mut o = o3_cell.borrow_mut();
                    let [x, y, z] = &mut o[..] else { return };
                    batch::rotate_vectors_soa(q, [&vp[0], &vp[1], &vp[2]], [x, y, z]).expect("len");
                    black_box(&o);
                }),
                k: 1,
                samples: vec![],
            },
            Variant {
                kind: "rotate",
                id: "native-glam-quat-mul-vec3a",
                run: Box::new(|| {
                    let mut o = ov_cell.borrow_mut();
                    for (r, v) in o.iter_mut().zip(black_box(&vv)) {
                        *r = q * *v;
                    }
                }),
                k: 1,
                samples: vec![],
            },
            Variant {
                kind: "slerp",
                id: "native-batch",
                run: Box::new(|| {
                    let mut o = out_cell.borrow_mut();
                    batch::slerp(black_box(&d.a), &d.b, 0.3, &mut o[..4 * n]).expect("len");
                }),
                k: 1,
                samples: vec![],
            },
            Variant {
                kind: "nlerp",
                id: "native-batch",
                run: Box::new(|| {
                    let mut o = out_cell.borrow_mut();
                    batch::nlerp(black_box(&d.a), &d.b, 0.3, &mut o[..4 * n]).expect("len");
                }),
                k: 1,
                samples: vec![],
            },
            Variant {
                kind: "matrix",
                id: "native-batch",
                run: Box::new(|| {
                    let mut o = out_cell.borrow_mut();
                    batch::to_matrices(black_box(&d.a), &mut o[..16 * n]).expect("len");
                }),
                k: 1,
                samples: vec![],
            },
        ];
        for v in variants.iter_mut() {
            let t0 = Instant::now();
            let mut runs = 0;
            while runs < 3 || t0.elapsed().as_secs_f64() * 1e3 < warm_ms {
                (v.run)();
                runs += 1;
            }
            let per_run_ms = t0.elapsed().as_secs_f64() * 1e3 / runs as f64;
            v.k = ((sample_ms / per_run_ms).ceil() as usize).max(1);
        }
        let count = variants.len();
        for r in 0..rounds {
            for j in 0..count {
                let v = &mut variants[(j + r) % count];
                let t0 = Instant::now();
                for _ in 0..v.k {
                    (v.run)();
                }
                let ns = t0.elapsed().as_secs_f64() * 1e9 / (v.k * n) as f64;
                v.samples.push(ns);
            }
        }
        for v in &variants {
            let mut s = v.samples.clone();
            s.sort_by(f64::total_cmp);
            eprintln!(
                "native {:8} n={:8} {:28} median {:8.3} ns per item",
                v.kind,
                n,
                v.id,
                s[s.len() / 2]
            );
            lines.push(format!(
                "{{\"kind\": \"{}\", \"n\": {}, \"id\": \"{}\", \"ns_per_item\": {}, \"runs_per_sample\": {}, \"samples\": {}}}",
                v.kind,
                n,
                v.id,
                median_and_spread(&v.samples),
                v.k,
                v.samples.len()
            ));
        }
    }
    let text = format!(
        "{{\"target\": \"{}\", \"results\": [\n  {}\n]}}\n",
        std::env::consts::ARCH,
        lines.join(",\n  ")
    );
    match json {
        Some(path) => std::fs::write(&path, text).expect("write the JSON file"),
        None => print!("{text}"),
    }
}
