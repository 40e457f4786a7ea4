//! The benchmark scene as a scene class: bars of the comparison the page measured
//! (web/scenes/benchmark.js runs web/lib/bench-suite.js), drawn on the 2D context it passes in.

use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

use super::js;
use super::surface::Surface;
use crate::scenes::benchmark::BarChart;

/// The benchmark scene: groups of horizontal bars, one group per workload and one bar per peer,
/// each as long as its speed relative to the fastest of its group.
#[wasm_bindgen]
pub struct BenchmarkScene {
    surface: Surface,
    chart: BarChart,
}

#[wasm_bindgen]
impl BenchmarkScene {
    /// `new BenchmarkScene(ctx, width, height, pixelRatio)`: `width` and `height` in CSS pixels.
    #[wasm_bindgen(constructor)]
    pub fn new(
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        pixel_ratio: f64,
    ) -> Result<BenchmarkScene, JsError> {
        Ok(BenchmarkScene {
            surface: Surface::new(ctx, width, height, pixel_ratio)?,
            chart: BarChart::default(),
        })
    }

    /// Removes every group and bar.
    pub fn clear(&mut self) {
        self.chart.clear();
    }

    /// Starts a group (a workload) titled `title`; the next bars belong to it.
    #[wasm_bindgen(js_name = addGroup)]
    pub fn add_group(&mut self, title: &str) {
        self.chart.add_group(title);
    }

    /// Adds a measured bar: `ns` per item (a positive finite number), whether the peer is
    /// WebAssembly, and whether its results matched the f64 reference. Throws for a bad time,
    /// no group yet, or more than 40 bars; the chart stays as it was.
    #[wasm_bindgen(js_name = addBar)]
    pub fn add_bar(&mut self, label: &str, ns: f64, wasm: bool, ok: bool) -> Result<(), JsError> {
        self.chart.add_bar(label, Some(ns), wasm, ok).map_err(js)
    }

    /// Adds a bar not measured yet (an empty track with its label).
    #[wasm_bindgen(js_name = addPending)]
    pub fn add_pending(&mut self, label: &str, wasm: bool) -> Result<(), JsError> {
        self.chart.add_bar(label, None, wasm, true).map_err(js)
    }

    /// How many bars the chart has, measured or not.
    #[wasm_bindgen(js_name = barCount)]
    pub fn bar_count(&self) -> usize {
        self.chart.groups.iter().map(|g| g.bars.len()).sum()
    }

    /// Draws the chart.
    pub fn draw(&self) -> Result<(), JsError> {
        let v = self.surface.view;
        self.surface
            .paint(&self.chart.frame(v.width, v.height, v.emphasis))
    }

    /// One frame: the chart does not animate, so this is a draw.
    pub fn frame(&self) -> Result<(), JsError> {
        self.draw()
    }
}

super::surface::surface_methods!(BenchmarkScene);
