//! The benchmark scene (`benchmark`) as pure math: its state (the N chosen), groups of bars (one group per workload, one bar per peer)
//! and the shapes that draw them. The page measures (web/lib/bench-suite.js) and hands the
//! times over; this module checks them and lays the chart out.
//!
//! A bar's length is its speed relative to the fastest bar of its group: `fastest time / time`,
//! so the fastest bar spans the whole track and one twice as slow spans half of it. The label
//! beside it gives the time per item and the speed-up against the fastest JS peer of the group,
//! `fastest JS time / time` (above 1 is faster than every JS library in that run).

use crate::error::{MathError, MathResult};
use crate::picture::{Align, Drawn, Paint, Rgb, Shape};

/// The colour of WebAssembly bars (the playground's amber).
pub const WASM_COLOUR: Rgb = [245, 190, 40];
/// The colour of JavaScript bars (blue).
pub const JS_COLOUR: Rgb = [90, 150, 230];
/// The colour of a bar whose results failed the check against the f64 reference.
pub const FAILED_COLOUR: Rgb = [230, 70, 70];
/// The colour of a bar not measured yet.
pub const PENDING_COLOUR: Rgb = [120, 130, 150];
const TEXT: Rgb = [220, 225, 235];

/// One peer's result: `ns` per item (None before it is measured).
#[derive(Debug, Clone, PartialEq)]
pub struct Bar {
    pub label: String,
    pub ns: Option<f64>,
    pub wasm: bool,
    /// Whether its results matched the f64 reference.
    pub ok: bool,
}

/// One workload: a title and its bars, in the order given.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Group {
    pub title: String,
    pub bars: Vec<Bar>,
}

impl Group {
    /// The fastest time of the group's checked bars, in ns per item.
    pub fn fastest(&self) -> Option<f64> {
        self.times(|_| true)
    }

    /// The fastest time of the group's checked JS bars.
    pub fn fastest_js(&self) -> Option<f64> {
        self.times(|b| !b.wasm)
    }

    fn times(&self, keep: impl Fn(&Bar) -> bool) -> Option<f64> {
        self.bars
            .iter()
            .filter(|b| b.ok && keep(b))
            .filter_map(|b| b.ns)
            .reduce(f64::min)
    }

    /// The length of `bar` as a fraction of the track: fastest time / its time, in (0, 1];
    /// 0 for a bar not measured or failed.
    pub fn fraction(&self, bar: &Bar) -> f64 {
        match (self.fastest(), bar.ns) {
            (Some(best), Some(ns)) if bar.ok => best / ns,
            _ => 0.0,
        }
    }
}

/// The chart: its groups of bars.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BarChart {
    pub groups: Vec<Group>,
}

/// The largest number of bars the chart takes (more would not fit a canvas legibly).
pub const MAX_BARS: usize = 40;

impl BarChart {
    /// Removes every group.
    pub fn clear(&mut self) {
        self.groups.clear();
    }

    /// Starts a new group titled `title`; the bars added next belong to it.
    pub fn add_group(&mut self, title: &str) {
        self.groups.push(Group {
            title: title.to_string(),
            bars: Vec::new(),
        });
    }

    fn bar_count(&self) -> usize {
        self.groups.iter().map(|g| g.bars.len()).sum()
    }

    /// Adds a bar to the last group. `ns` is the time per item in nanoseconds (finite and
    /// greater than 0), or None for a bar not measured yet.
    /// Errors: no group yet, a time that is not a positive finite number, or more than
    /// [`MAX_BARS`] bars.
    pub fn add_bar(
        &mut self,
        label: &str,
        ns: Option<f64>,
        wasm: bool,
        ok: bool,
    ) -> MathResult<()> {
        if let Some(t) = ns {
            if !(t.is_finite() && t > 0.0) {
                return Err(MathError::NotPositive {
                    what: format!(
                        "the time per item of \"{label}\" ({} ns)",
                        crate::decimal::display(t)
                    ),
                });
            }
        }
        if self.bar_count() >= MAX_BARS {
            return Err(MathError::WrongLength {
                what: "the benchmark chart",
                expected: MAX_BARS,
                given: MAX_BARS + 1,
            });
        }
        let group = self.groups.last_mut().ok_or(MathError::NotPositive {
            what: "the number of groups (add a group before its bars)".into(),
        })?;
        group.bars.push(Bar {
            label: label.to_string(),
            ns,
            wasm,
            ok,
        });
        Ok(())
    }

    /// The shapes of the chart on a `width` x `height` canvas (CSS pixels): per group a title,
    /// then per bar its label on the left, a track, the bar, and its numbers.
    pub fn frame(&self, width: f64, height: f64, emphasis: f64) -> Vec<Drawn> {
        let mut out = Vec::new();
        let rows = self.groups.len() as f64 * 1.6 + self.bar_count() as f64;
        if rows == 0.0 {
            out.push(Drawn::text(
                0.0,
                [width / 2.0, height / 2.0],
                "Press \"Run the comparison\" to measure",
                14.0,
                TEXT,
                Align::Center,
            ));
            return out;
        }
        let margin = 12.0;
        let row = ((height - 2.0 * margin) / rows).clamp(8.0, 40.0 * emphasis);
        let label_width = (width * 0.34).min(260.0 * emphasis);
        let numbers_width = (width * 0.22).min(190.0 * emphasis);
        let track_x = margin + label_width;
        let track_width = (width - track_x - numbers_width - 2.0 * margin).max(10.0);
        let text_size = (row * 0.6).clamp(9.0, 15.0) * emphasis.min(1.0);
        let mut y = margin;
        for group in &self.groups {
            out.push(Drawn::text(
                0.0,
                [margin, y + 0.8 * row],
                group.title.clone(),
                text_size * 1.1,
                TEXT,
                Align::Left,
            ));
            y += 1.6 * row;
            let js_best = group.fastest_js();
            for bar in &group.bars {
                let mid = y + row / 2.0;
                let (top, bottom) = (y + 0.15 * row, y + 0.85 * row);
                out.push(Drawn::text(
                    0.0,
                    [track_x - 8.0, mid],
                    bar.label.clone(),
                    text_size,
                    TEXT,
                    Align::Right,
                ));
                out.push(Drawn {
                    depth: 1.0,
                    shape: rect(track_x, top, track_x + track_width, bottom),
                    paint: Paint::fill(PENDING_COLOUR, 0.18),
                });
                let fraction = group.fraction(bar);
                let colour = match (bar.ok, bar.wasm) {
                    (false, _) => FAILED_COLOUR,
                    (true, true) => WASM_COLOUR,
                    (true, false) => JS_COLOUR,
                };
                if fraction > 0.0 {
                    out.push(Drawn {
                        depth: 0.5,
                        shape: rect(track_x, top, track_x + fraction * track_width, bottom),
                        paint: Paint::fill(colour, 1.0),
                    });
                }
                let numbers = match (bar.ns, bar.ok, js_best) {
                    (None, _, _) => "not measured".to_string(),
                    (Some(_), false, _) => "wrong result".to_string(),
                    (Some(ns), true, Some(js)) => {
                        format!("{} ns  {}x", digits(ns), crate::decimal::fixed(js / ns, 1))
                    }
                    (Some(ns), true, None) => format!("{} ns", digits(ns)),
                };
                out.push(Drawn::text(
                    0.0,
                    [track_x + track_width + 8.0, mid],
                    numbers,
                    text_size,
                    if bar.ok { TEXT } else { FAILED_COLOUR },
                    Align::Left,
                ));
                y += row;
            }
        }
        out
    }
}

/// Three significant digits: 0.412, 4.12, 41.2, 412.
fn digits(ns: f64) -> String {
    let decimals = if ns < 1.0 {
        3
    } else if ns < 10.0 {
        2
    } else if ns < 100.0 {
        1
    } else {
        0
    };
    crate::decimal::fixed(ns, decimals)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Shape {
    Shape::Polygon {
        points: vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]],
    }
}

/// The sizes N a comparison can run with (items per call), as link values.
pub const SIZES: [&str; 3] = ["64", "4096", "65536"];

crate::record! {
    /// The benchmark scene's state as given: the N chosen (a link never starts a run).
    pub struct BenchmarkState, patch BenchmarkPatch {
        /// Items per call: one of [`SIZES`].
        n: String => "n",
    }
}

crate::record! {
    /// What the page reads back.
    pub struct BenchmarkReadouts {
        /// N as a number.
        n: f64 => "n",
        /// How many bars the chart has, measured or not.
        bar_count: f64 => "barCount",
    }
}

/// The benchmark scene: the N chosen and the chart of the last run (the measurements come from
/// the page; they are shown, not state).
#[derive(Debug, Clone, PartialEq)]
pub struct BenchmarkScene {
    n: usize,
    /// The bars; the page fills them as it measures.
    pub chart: BarChart,
}

impl Default for BenchmarkScene {
    /// N = 4096; no bars.
    fn default() -> BenchmarkScene {
        BenchmarkScene {
            n: 4096,
            chart: BarChart::default(),
        }
    }
}

impl crate::scenes::Scene for BenchmarkScene {
    type State = BenchmarkState;
    type Patch = BenchmarkPatch;
    type Readouts = BenchmarkReadouts;

    fn state(&self) -> BenchmarkState {
        BenchmarkState {
            n: self.n.to_string(),
        }
    }

    fn set_state(&mut self, patch: BenchmarkPatch) -> Vec<crate::record::Refusal> {
        let mut r = crate::scenes::Refusals::default();
        if let Some(n) = patch.n {
            match crate::scenes::choice_index("N", &SIZES, &n) {
                Ok(i) => self.n = SIZES[i].parse().unwrap_or(4096),
                Err(e) => r.say("n", e),
            }
        }
        r.into_vec()
    }

    fn readouts(&self) -> BenchmarkReadouts {
        BenchmarkReadouts {
            n: self.n as f64,
            bar_count: self
                .chart
                .groups
                .iter()
                .map(|g| g.bars.len())
                .sum::<usize>() as f64,
        }
    }

    fn frame(&self, view: &crate::picture::Viewport) -> MathResult<Vec<Drawn>> {
        Ok(self.chart.frame(view.width, view.height, view.emphasis))
    }
}
