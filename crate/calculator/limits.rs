//! The limits that keep every input fast and the evaluator's recursion shallow.

/// The longest source accepted, in characters.
pub const MAX_SOURCE_CHARS: usize = 10_000;
/// The deepest nesting of parentheses, unary signs, powers and calls.
pub const MAX_DEPTH: usize = 64;
/// The tallest syntax tree (the longest chain of operations, such as a sum of 200 terms).
pub const MAX_HEIGHT: usize = 200;
/// The largest exponent magnitude of `^` and `pow`.
pub const MAX_EXPONENT: f64 = 1.0e6;
/// The most product, quotient and inverse workings shown for one source.
pub const MAX_STEPS: usize = 12;
