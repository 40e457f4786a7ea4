//! The limits that keep every input fast and the evaluator's recursion shallow.

/// The longest source accepted, in characters.
pub const MAX_SOURCE_CHARS: usize = 10_000;
/// The deepest nesting of parentheses, unary signs, powers and calls.
pub const MAX_DEPTH: usize = 64;
/// The tallest syntax tree (the longest chain of operations, such as a sum of 200 terms).
pub const MAX_HEIGHT: usize = 200;
/// The largest exponent magnitude of `^` and `pow`.
pub const MAX_EXPONENT: f64 = 1.0e6;
/// [`MAX_EXPONENT`] as the messages write it (`format!("{:e}")` would add Rust's float printing
/// to the WebAssembly module for this one number; a test checks that the two agree).
pub const MAX_EXPONENT_TEXT: &str = "1e6";
/// The most product, quotient and inverse workings shown for one source.
pub const MAX_STEPS: usize = 12;

#[cfg(test)]
mod tests {
    #[test]
    fn the_exponent_limit_text_is_the_limit_in_exponent_form() {
        assert_eq!(
            super::MAX_EXPONENT_TEXT,
            format!("{:e}", super::MAX_EXPONENT)
        );
    }
}
