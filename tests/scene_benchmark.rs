//! The benchmark scene's chart: bars as long as their speed relative to the fastest of their
//! group, the speed-up against the fastest JS peer in the label, failed checks shown and left
//! out, and bad times refused.

mod common;

use common::texts;
use quaternion_playground::picture::{Drawn, Paint, Shape};
use quaternion_playground::scenes::benchmark::*;
use quaternion_playground::MathError;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn chart() -> BarChart {
    let mut c = BarChart::default();
    c.add_group("Hamilton product, N = 4096");
    c.add_bar("WASM views", Some(1.0), true, true)
        .expect("valid");
    c.add_bar("plain JS", Some(2.0), false, true)
        .expect("valid");
    c.add_bar("gl-matrix", Some(4.0), false, true)
        .expect("valid");
    c.add_bar("broken", Some(0.1), true, false).expect("valid");
    c
}

/// The widths of the filled bars of `colour`, in drawing order.
fn bar_widths(drawn: &[Drawn], colour: [u8; 3]) -> Vec<f64> {
    drawn
        .iter()
        .filter_map(|d| match (&d.shape, d.paint) {
            (
                Shape::Polygon { points },
                Paint {
                    fill: Some((c, a)), ..
                },
            ) if c == colour && a == 1.0 => Some(points[1][0] - points[0][0]),
            _ => None,
        })
        .collect()
}

#[wasm_bindgen_test(unsupported = test)]
fn bars_are_as_long_as_their_speed_relative_to_the_fastest() {
    let c = chart();
    let g = &c.groups[0];
    // The failed bar (0.1 ns) is not the fastest: the fastest checked one is 1 ns.
    assert_eq!(g.fastest(), Some(1.0));
    assert_eq!(g.fastest_js(), Some(2.0));
    let fractions: Vec<f64> = g.bars.iter().map(|b| g.fraction(b)).collect();
    assert_eq!(
        fractions,
        vec![1.0, 0.5, 0.25, 0.0],
        "fastest / time; 0 for the failed bar"
    );

    let drawn = c.frame(800.0, 400.0, 1.0);
    let wasm = bar_widths(&drawn, WASM_COLOUR);
    let js = bar_widths(&drawn, JS_COLOUR);
    assert_eq!(
        wasm.len(),
        1,
        "one WASM bar drawn (the failed one has no bar): {wasm:?}"
    );
    assert_eq!(js.len(), 2);
    assert!(
        (js[0] - wasm[0] / 2.0).abs() < 1e-9,
        "2 ns is half as long as 1 ns: {js:?} vs {wasm:?}"
    );
    assert!(
        (js[1] - wasm[0] / 4.0).abs() < 1e-9,
        "4 ns is a quarter: {js:?}"
    );
    assert!(bar_widths(&drawn, FAILED_COLOUR).is_empty());
}

#[wasm_bindgen_test(unsupported = test)]
fn labels_give_the_time_and_the_speed_up_against_the_fastest_js_peer() {
    let t = texts(&chart().frame(800.0, 400.0, 1.0));
    for expected in [
        "Hamilton product, N = 4096",
        "1.00 ns  2.0x",
        "2.00 ns  1.0x",
        "4.00 ns  0.5x",
        "wrong result",
    ] {
        assert!(
            t.iter().any(|s| s == expected),
            "missing label {expected:?} in {t:?}"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn bad_times_are_refused_and_the_chart_stays() {
    let mut c = BarChart::default();
    assert!(
        matches!(
            c.add_bar("x", Some(1.0), true, true),
            Err(MathError::NotPositive { .. })
        ),
        "no group yet"
    );
    c.add_group("g");
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let err = c.add_bar("x", Some(t), true, true).expect_err("refused");
        assert!(err.to_string().contains("time per item"), "{err}");
    }
    assert!(c.groups[0].bars.is_empty(), "nothing was added");
    for _ in 0..MAX_BARS {
        c.add_bar("x", None, false, true).expect("room");
    }
    assert!(c.add_bar("one too many", None, false, true).is_err());
}

#[wasm_bindgen_test(unsupported = test)]
fn an_empty_chart_says_what_to_do_and_pending_bars_draw_their_tracks() {
    let mut c = BarChart::default();
    assert_eq!(
        texts(&c.frame(600.0, 300.0, 1.0)),
        vec!["Press \"Run the comparison\" to measure".to_string()]
    );
    c.add_group("g");
    c.add_bar("WASM views", None, true, true).expect("valid");
    let drawn = c.frame(600.0, 300.0, 1.0);
    assert!(
        bar_widths(&drawn, WASM_COLOUR).is_empty(),
        "nothing measured, no bar"
    );
    assert!(texts(&drawn).contains(&"not measured".to_string()));
    let tracks = drawn
        .iter()
        .filter(|d| matches!(d.paint.fill, Some((c, _)) if c == PENDING_COLOUR))
        .count();
    assert_eq!(tracks, 1, "its empty track");
}
