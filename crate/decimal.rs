//! Decimal text of an `f64`, exactly as Rust's `format!` writes it:
//!
//! | function | the same text as |
//! |---|---|
//! | [`display`] | `format!("{v}")`: the shortest digits that read back as `v`, no exponent |
//! | [`debug`] | `format!("{v:?}")`: the same digits, with `.0` on whole numbers, and exponent form below `1e-4` and from `1e16` |
//! | [`fixed`] | `format!("{v:.n$}")`: exactly `n` decimals, rounded exactly, ties to even |
//! | [`exponent`] | `format!("{v:.n$e}")`: one digit, `n` decimals and an exponent (`1.25e-7`), ties to even |
//! | [`shortest_exponent`] | `format!("{v:e}")`: the shortest digits in exponent form (`5e0`, `2.5e-7`) |
//!
//! Natively these are `format!`. In WebAssembly the digits come from JavaScript's `Number`
//! (`toString` gives the shortest digits that read back, `toFixed` and `toExponential` round the
//! exact binary value), and only the layout and the tie rule are written here: Rust's own float
//! printing (Grisu and Dragon with their tables, about 21 kB of the calculator's module, 9 kB
//! gzipped) then stays out of the module. JavaScript rounds an exact tie (`0.125` to 2 decimals)
//! up and Rust to the even digit (`0.12`); a tie is recognised exactly (below) and its last digit
//! made even, so the text is Rust's in both builds.
//!
//! Units: none; `n` is a count of decimals, at most 100 (JavaScript's limit; larger counts are
//! read as 100). Non-finite values read `NaN`, `inf` and `-inf`; `-0.0` keeps its sign (`-0`),
//! as in Rust.
//!
//! ```
//! use quaternion_playground::decimal;
//! assert_eq!(decimal::display(0.1 + 0.2), "0.30000000000000004");
//! assert_eq!(decimal::debug(1e-7), "1e-7");
//! assert_eq!(decimal::fixed(0.125, 2), "0.12");
//! assert_eq!(decimal::exponent(-1234.5, 2), "-1.23e3");
//! ```

/// The text of `format!("{v}")`.
pub fn display(v: f64) -> String {
    #[cfg(not(target_arch = "wasm32"))]
    return format!("{v}");
    #[cfg(target_arch = "wasm32")]
    return js::display(v);
}

/// The text of `format!("{v:?}")`.
pub fn debug(v: f64) -> String {
    #[cfg(not(target_arch = "wasm32"))]
    return format!("{v:?}");
    #[cfg(target_arch = "wasm32")]
    return js::debug(v);
}

/// The text of `format!("{v:e}")`.
pub fn shortest_exponent(v: f64) -> String {
    #[cfg(not(target_arch = "wasm32"))]
    return format!("{v:e}");
    #[cfg(target_arch = "wasm32")]
    return js::shortest_exponent(v);
}

/// The text of `format!("{v:.n$}")`, `n` at most 100.
pub fn fixed(v: f64, n: usize) -> String {
    let n = n.min(100);
    #[cfg(not(target_arch = "wasm32"))]
    return format!("{v:.n$}");
    #[cfg(target_arch = "wasm32")]
    return js::fixed(v, n);
}

/// The text of `format!("{v:.n$e}")`, `n` at most 100.
pub fn exponent(v: f64, n: usize) -> String {
    let n = n.min(100);
    #[cfg(not(target_arch = "wasm32"))]
    return format!("{v:.n$e}");
    #[cfg(target_arch = "wasm32")]
    return js::exponent(v, n);
}

/// Whether rounding `a >= 0` to a multiple of `10^p` is an exact tie, `a = (2m + 1)·10^p / 2`
/// for an integer `m`. As `a` is a binary fraction, that holds exactly when `u = a·2^(1 - p)` is
/// an odd integer which, for `p > 0`, is a multiple of `5^p` (`u = (2m + 1)·5^p`); for `p <= 0`
/// the factor `5^-p` is in `2m + 1` and `u` is odd. `a·2^k` is exact (a power of two), and an
/// odd `u` is below 2^53, so the test is exact too.
pub fn is_tie(a: f64, p: i32) -> bool {
    let u = times_power_of_two(a, 1 - p);
    let whole = u < 9_007_199_254_740_992.0 && u == (u as u64) as f64;
    if !whole || (u as u64) & 1 == 0 {
        return false;
    }
    p <= 0 || (p <= 22 && (u as u64) % 5u64.pow(p as u32) == 0)
}

/// `a·2^k`, exact unless it overflows or underflows, for `k` in -1100..=1100.
fn times_power_of_two(a: f64, k: i32) -> f64 {
    let mut a = a;
    let mut k = k.clamp(-1100, 1100);
    while k != 0 {
        let step = k.clamp(-1000, 1000);
        a *= f64::from_bits(((step + 1023) as u64) << 52);
        k -= step;
    }
    a
}

#[cfg(target_arch = "wasm32")]
mod js {
    //! Over ASCII bytes, with no string slicing: a slice's panic message would bring Rust's
    //! Unicode tables for escaping the text it prints.
    use js_sys::{BigInt, JsString, Number};
    use wasm_bindgen::JsValue;

    fn bytes(s: Result<JsString, JsValue>) -> Vec<u8> {
        s.map(String::from).unwrap_or_default().into_bytes()
    }

    fn special(v: f64) -> Option<String> {
        if v.is_nan() {
            Some("NaN".into())
        } else if v.is_infinite() {
            Some(if v > 0.0 { "inf" } else { "-inf" }.into())
        } else {
            None
        }
    }

    /// The text so far: the sign of `v` (`-` also for `-0.0`, as Rust writes it).
    fn start(v: f64) -> Vec<u8> {
        if v.is_sign_negative() {
            vec![b'-']
        } else {
            Vec::new()
        }
    }

    fn finish(out: Vec<u8>) -> String {
        String::from_utf8(out).unwrap_or_default()
    }

    fn zeros(out: &mut Vec<u8>, n: i32) {
        out.extend(std::iter::repeat_n(b'0', n.max(0) as usize));
    }

    fn push_int(out: &mut Vec<u8>, n: i32) {
        if n < 0 {
            out.push(b'-');
        }
        let mut m = n.unsigned_abs();
        let mut d = Vec::new();
        loop {
            d.push(b'0' + (m % 10) as u8);
            m /= 10;
            if m == 0 {
                break;
            }
        }
        out.extend(d.iter().rev());
    }

    /// The digits of a JavaScript number text (`123.45`, `1.2e+21`, `1e-7`) without leading or
    /// trailing zeros, and the place of the decimal point: the value is `0.d1 d2 … × 10^point`.
    fn digits_of(text: &[u8]) -> (Vec<u8>, i32) {
        let mut digits = Vec::new();
        let mut int_len = 0;
        let mut in_int = true;
        let mut exp = 0i32;
        let mut exp_negative = false;
        let mut in_exp = false;
        for &c in text {
            match c {
                b'e' => in_exp = true,
                b'-' if in_exp => exp_negative = true,
                b'.' => in_int = false,
                b'0'..=b'9' if in_exp => exp = exp * 10 + i32::from(c - b'0'),
                b'0'..=b'9' => {
                    digits.push(c);
                    if in_int {
                        int_len += 1;
                    }
                }
                _ => {}
            }
        }
        let lead = digits.iter().take_while(|&&d| d == b'0').count();
        digits.drain(..lead);
        while digits.last() == Some(&b'0') {
            digits.pop();
        }
        let exp = if exp_negative { -exp } else { exp };
        (digits, int_len + exp - lead as i32)
    }

    /// The shortest digits of `a > 0` (finite) that read back as `a`, and the place of the
    /// point. When two candidates of that length are equally close (the exact value is a tie
    /// at the last digit), JavaScript takes the even one and Rust the larger: the larger, from
    /// `toExponential`, which rounds ties up.
    fn shortest(a: f64) -> (Vec<u8>, i32) {
        let (digits, point) = digits_of(&bytes(Number::from(a).to_string_with_radix(10)));
        let k = digits.len() as i32;
        if k > 0 && super::is_tie(a, point - k) {
            return digits_of(&bytes(Number::from(a).to_exponential((k - 1) as u8)));
        }
        (digits, point)
    }

    /// Rust's `digits_to_dec_str`: the digits with the point at `point`, at least `min_frac`
    /// decimals.
    fn decimal_layout(out: &mut Vec<u8>, digits: &[u8], point: i32, min_frac: i32) {
        let n = digits.len() as i32;
        if point <= 0 {
            out.extend_from_slice(b"0.");
            zeros(out, -point);
            out.extend_from_slice(digits);
        } else {
            for (i, &d) in digits.iter().enumerate() {
                if i as i32 == point {
                    out.push(b'.');
                }
                out.push(d);
            }
            if point >= n {
                zeros(out, point - n);
                if min_frac > 0 {
                    out.push(b'.');
                    zeros(out, min_frac);
                }
            }
        }
    }

    /// Rust's `digits_to_exp_str` of the shortest digits of `a > 0`: `2.5e-7`.
    fn exponent_layout(out: &mut Vec<u8>, a: f64) {
        let (digits, point) = shortest(a);
        for (i, &d) in digits.iter().enumerate() {
            if i == 1 {
                out.push(b'.');
            }
            out.push(d);
        }
        out.push(b'e');
        push_int(out, point - 1);
    }

    /// Makes the last digit before `end` of a rounded-up tie even: when it is odd, the other
    /// candidate (one unit lower in that digit) is the even one, and lowering an odd digit
    /// never borrows.
    fn even_tie(text: &mut [u8], end: usize) {
        if let Some(d) = text.iter_mut().take(end).rev().find(|d| d.is_ascii_digit()) {
            if (*d - b'0') % 2 == 1 {
                *d -= 1;
            }
        }
    }

    pub fn display(v: f64) -> String {
        if let Some(s) = special(v) {
            return s;
        }
        let mut out = start(v);
        if v == 0.0 {
            out.push(b'0');
        } else {
            let (digits, point) = shortest(v.abs());
            decimal_layout(&mut out, &digits, point, 0);
        }
        finish(out)
    }

    pub fn debug(v: f64) -> String {
        if let Some(s) = special(v) {
            return s;
        }
        let mut out = start(v);
        let a = v.abs();
        if a == 0.0 {
            out.extend_from_slice(b"0.0");
        } else if (1e-4..1e16).contains(&a) {
            let (digits, point) = shortest(a);
            decimal_layout(&mut out, &digits, point, 1);
        } else {
            exponent_layout(&mut out, a);
        }
        finish(out)
    }

    pub fn shortest_exponent(v: f64) -> String {
        if let Some(s) = special(v) {
            return s;
        }
        let mut out = start(v);
        if v == 0.0 {
            out.extend_from_slice(b"0e0");
        } else {
            exponent_layout(&mut out, v.abs());
        }
        finish(out)
    }

    pub fn fixed(v: f64, n: usize) -> String {
        if let Some(s) = special(v) {
            return s;
        }
        let a = v.abs();
        let mut out = start(v);
        if a >= 1e21 {
            // toFixed writes these in exponent form; they are whole numbers, exact as a BigInt.
            if let Ok(whole) = BigInt::new(&JsValue::from_f64(a)) {
                out.extend(bytes(whole.to_string(10).map_err(JsValue::from)));
            }
            if n > 0 {
                out.push(b'.');
                zeros(&mut out, n as i32);
            }
        } else {
            let mut body = bytes(Number::from(a).to_fixed(n as u8));
            if super::is_tie(a, -(n as i32)) {
                let end = body.len();
                even_tie(&mut body, end);
            }
            out.extend(body);
        }
        finish(out)
    }

    pub fn exponent(v: f64, n: usize) -> String {
        if let Some(s) = special(v) {
            return s;
        }
        let a = v.abs();
        let mut body = bytes(Number::from(a).to_exponential(n as u8));
        let end = body.iter().position(|&c| c == b'e').unwrap_or(body.len());
        if a != 0.0 {
            // A tie rounded up: the other candidate is one lower in the last digit, unless the
            // rounding carried into a new power of ten (9.5 to 1e1), whose digit before the
            // carry is 0, even.
            let (_, point) = shortest(a);
            let (_, rounded_point) = digits_of(&body);
            let carried = rounded_point != point;
            if !carried && super::is_tie(a, point - 1 - n as i32) {
                even_tie(&mut body, end);
            }
        }
        let mut out = start(v);
        // JavaScript writes `e+5`, Rust `e5`.
        out.extend(body.iter().filter(|&&c| c != b'+'));
        finish(out)
    }
}
