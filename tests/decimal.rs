//! `crate::decimal`: the text of an f64 is byte for byte what Rust's `format!` writes (the oracle,
//! compiled into this test). Natively the module is `format!`, so the checks that bite are the
//! Chromium run's, where the digits come from JavaScript's Number and the layout and the ties to
//! even from the module: hand-picked edge cases (ties, carries, -0, the thresholds of `{:?}`,
//! subnormals, 1e21 and beyond) and 20,000 random values of every magnitude.

mod common;

use common::Rng;
use quaternion_playground::decimal::{debug, display, exponent, fixed, is_tie, shortest_exponent};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Every text of `v` against the oracle, for decimals 0 to 17 in the fixed and exponent forms.
fn check(v: f64) {
    assert_eq!(
        display(v),
        format!("{v}"),
        "display of {v:e} (bits {:#x})",
        v.to_bits()
    );
    assert_eq!(
        debug(v),
        format!("{v:?}"),
        "debug of {v:e} (bits {:#x})",
        v.to_bits()
    );
    assert_eq!(
        shortest_exponent(v),
        format!("{v:e}"),
        "{{:e}} of {v:e} (bits {:#x})",
        v.to_bits()
    );
    for n in 0..=17 {
        assert_eq!(
            fixed(v, n),
            format!("{v:.n$}"),
            "fixed({v:e}, {n}) (bits {:#x})",
            v.to_bits()
        );
        assert_eq!(
            exponent(v, n),
            format!("{v:.n$e}"),
            "exponent({v:e}, {n}) (bits {:#x})",
            v.to_bits()
        );
    }
}

const EDGES: [f64; 40] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    1.5,
    2.5,
    -2.5,
    9.5,
    99.5,
    0.125,
    0.375,
    -0.125,
    0.25,
    1.0625,
    1234.5,
    -0.001,
    0.1 + 0.2,
    1e-4,
    9.999e-5,
    1e16,
    9_999_999_999_999_998.0,
    1e15,
    1e21,
    1.2345678901234569e23,
    1e300,
    1.5e300,
    f64::MAX,
    f64::MIN_POSITIVE,
    5e-324,
    1e-7,
    123_456.789,
    2.675,
    1.005,
    0.045,
    4.35,
    1e6,
    33_554_432.5,
    4_503_599_627_370_495.5,
    f64::EPSILON,
];

#[wasm_bindgen_test]
#[test]
fn edge_values_print_as_rusts_format_writes_them() {
    for v in EDGES {
        check(v);
    }
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(display(v), format!("{v}"));
        assert_eq!(debug(v), format!("{v:?}"));
        assert_eq!(shortest_exponent(v), format!("{v:e}"));
        assert_eq!(fixed(v, 3), format!("{v:.3}"));
        assert_eq!(exponent(v, 3), format!("{v:.3e}"));
    }
}

#[wasm_bindgen_test]
#[test]
fn random_values_of_every_magnitude_print_as_rusts_format_writes_them() {
    let mut rng = Rng::new(0x5eed_dec1);
    for _ in 0..20_000 {
        // Any finite bit pattern (every exponent, subnormals included), or a short decimal
        // (many ties and near-ties at a few places).
        let bits = rng.next_u64();
        let v = if bits % 3 == 0 {
            let places = (bits >> 8) % 6;
            ((bits >> 16) % 200_001) as f64 / 10f64.powi(places as i32) - 10.0
        } else {
            f64::from_bits(bits)
        };
        if v.is_finite() {
            check(v);
        }
    }
}

#[wasm_bindgen_test]
#[test]
fn ties_are_exactly_the_values_halfway_between_two_roundings() {
    // By hand: 0.125 = 1/8 is halfway between 0.12 and 0.13; 2.5 between 2 and 3; 1250 = 125·10
    // halfway between 1.2e3 and 1.3e3 (p = 2); 0.1 is not a tie at any place (it is not a binary
    // fraction with a 5 at the end), nor is 2.675 (its double is 2.67499999...).
    assert!(is_tie(0.125, -2));
    assert!(!is_tie(0.125, -3));
    assert!(is_tie(2.5, 0));
    assert!(!is_tie(2.0, 0));
    assert!(is_tie(1250.0, 2));
    assert!(!is_tie(1250.0, 1));
    assert!(is_tie(15.0, 1));
    assert!(!is_tie(0.1, -1));
    assert!(!is_tie(2.675, -2));
    assert!(is_tie(5e-1, 0));
}
