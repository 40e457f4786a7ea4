//! The benchmark scene (`benchmark`) for JavaScript: the shared scene class, plus the verbs
//! that fill the chart with what the page measured (web/scenes/benchmark.js runs
//! web/lib/bench-suite.js).

use wasm_bindgen::prelude::*;

use super::js_error;
use super::scene_class::scene_class;
use crate::scenes::benchmark::{self as scene, BenchmarkReadouts, BenchmarkState};

scene_class! {
    /// The benchmark scene: groups of horizontal bars, one group per workload and one bar per
    /// peer, each as long as its speed relative to the fastest of its group. Its state is the N
    /// chosen.
    BenchmarkScene(scene::BenchmarkScene) {
        state: BenchmarkStateJs = "BenchmarkState",
        patch: BenchmarkPatchJs = "Partial<BenchmarkState>",
        readouts: BenchmarkReadoutsJs = "BenchmarkReadouts",
        records: [BenchmarkState, BenchmarkReadouts],
    }
}

#[wasm_bindgen]
impl BenchmarkScene {
    /// Removes every group and bar.
    pub fn clear(&mut self) {
        self.scene.chart.clear();
    }

    /// Starts a group (a workload) titled `title`; the next bars belong to it.
    #[wasm_bindgen(js_name = addGroup)]
    pub fn add_group(&mut self, title: &str) {
        self.scene.chart.add_group(title);
    }

    /// Adds a measured bar: `ns` per item (a positive finite number), whether the peer is
    /// WebAssembly, and whether its results matched the f64 reference. Throws for a bad time,
    /// no group yet, or more than 40 bars; the chart stays as it was.
    #[wasm_bindgen(js_name = addBar)]
    pub fn add_bar(&mut self, label: &str, ns: f64, wasm: bool, ok: bool) -> Result<(), JsError> {
        self.scene
            .chart
            .add_bar(label, Some(ns), wasm, ok)
            .map_err(js_error)
    }

    /// Adds a bar not measured yet (an empty track with its label).
    #[wasm_bindgen(js_name = addPending)]
    pub fn add_pending(&mut self, label: &str, wasm: bool) -> Result<(), JsError> {
        self.scene
            .chart
            .add_bar(label, None, wasm, true)
            .map_err(js_error)
    }
}
