//! The quaternion calculator: typed expressions, evaluated with the core's formulas, with the
//! working shown. Pure Rust (no web types); the JS API is `evaluate` in `crate::bindings`.
//!
//! The language, in brief (the README has all of it):
//! - numbers (`2`, `0.5`, `1e-3`), the units `i`, `j`, `k`, the constants `pi` and `e`;
//! - `+ - * / ^`, unary minus, parentheses, and implicit multiplication before a name or `(`
//!   (`2i`, `(1 + i)(1 - i)`); `p / q` is `p q^-1` (the inverse on the right);
//! - functions such as `conj(q)`, `rot(0, 0, 1, pi/2)` ([`functions::FUNCTIONS`]);
//! - lines (or `;`-separated parts) with `name = expression`, which later lines can use.
//!
//! Kinds: `3 - 4i` is complex, `1 + 2i - 3j` a quaternion, `vec(q)` a vector; a real number
//! times anything scales it. Conventions: components in (w, x, y, z) order, radians.
//!
//! Errors carry the character range to underline ([`CalcError::span`]); nothing panics, on
//! any input: the source length, the nesting depth, the tree height and the exponents are
//! bounded ([`limits`]), so recursion stays shallow and every input is fast.
//!
//! Example:
//! ```
//! use quaternion_playground::calculator::{evaluate, Kind};
//! let r = evaluate("(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)", &[], 4).unwrap();
//! assert_eq!(r.value.kind, Kind::Quaternion);
//! assert_eq!(r.value.components(), vec![-60.0, 12.0, 30.0, 24.0]);
//! let e = evaluate("1 + * 2", &[], 4).unwrap_err();
//! assert!(e.message().starts_with("expected a number or '(' at column 5"));
//! ```

pub mod ast;
pub mod error;
pub mod eval;
pub mod functions;
pub mod lexer;
pub mod limits;
pub mod parser;
pub mod steps;
pub mod value;

use std::collections::BTreeMap;

pub use ast::{Expr, ExprKind, Program, Statement};
pub use error::{CalcError, Span};
pub use eval::{Evaluation, LineResult};
pub use steps::{ProductMatrix, Step};
pub use value::{Kind, Value};

use limits::MAX_SOURCE_CHARS;

/// The most decimals the working may show.
pub const MAX_DIGITS: usize = 12;

/// Parses `source` into statements. Errors carry the range and a message naming the column.
pub fn parse(source: &str) -> Result<Program, CalcError> {
    let chars: Vec<char> = source.chars().collect();
    parse_chars(&chars).map_err(|e| e.locate(&chars))
}

fn parse_chars(chars: &[char]) -> Result<Program, CalcError> {
    if chars.len() > MAX_SOURCE_CHARS {
        return Err(CalcError::new(
            Span::new(MAX_SOURCE_CHARS, chars.len()),
            "the input is too long".to_string(),
            format!(
                "at most {MAX_SOURCE_CHARS} characters, this has {}",
                chars.len()
            ),
        ));
    }
    let tokens = lexer::tokenize(chars)?;
    parser::parse_tokens(&tokens)
}

/// Parses and evaluates `source`, with `variables` (such as the scene's `p` and `q`) known by
/// name, and the working's numbers shown with at most `digits` decimals (up to
/// [`MAX_DIGITS`]).
///
/// The result is the value of the last statement, the value of every statement, and the
/// working shown for each product, quotient and inverse (see [`steps`]).
/// Errors: a parse error, an unknown name, a wrong argument count, a division by zero, `log`
/// of zero, an overflow to infinity, ... each with its range and a message that names the
/// column. Variables whose names are reserved (`i`, `pi`, `conj`, ...) or whose values are not
/// finite are refused (range 0..0).
pub fn evaluate(
    source: &str,
    variables: &[(&str, Value)],
    digits: usize,
) -> Result<Evaluation, CalcError> {
    let chars: Vec<char> = source.chars().collect();
    let run = || {
        let mut known = BTreeMap::new();
        for (name, value) in variables {
            check_variable(name, value)?;
            known.insert(name.to_string(), *value);
        }
        let program = parse_chars(&chars)?;
        let line_of = |span: Span| {
            1 + chars
                .get(..span.start.min(chars.len()))
                .unwrap_or_default()
                .iter()
                .filter(|&&c| c == '\n')
                .count()
        };
        eval::Evaluator::new(known, digits.min(MAX_DIGITS)).run(&program, line_of)
    };
    run().map_err(|e| e.locate(&chars))
}

fn check_variable(name: &str, value: &Value) -> Result<(), CalcError> {
    let here = Span::new(0, 0);
    let valid = name.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid {
        return Err(CalcError::new(
            here,
            format!("the variable name '{}' is not a name", lexer::clip(name)),
            "a name starts with a letter and has letters, digits and _".to_string(),
        ));
    }
    parser::check_assignable(name, here)?;
    if !value.is_finite() {
        return Err(CalcError::new(
            here,
            format!("the variable {name} is not finite"),
            "NaN and Infinity are not allowed".to_string(),
        ));
    }
    Ok(())
}

/// The properties the fuzz target and the corpus replay check on any source, panicking when
/// one fails: evaluating never panics; an error's range lies within the source and its message
/// names a column; a program that parses prints as text that parses to the same program.
///
/// Example: `check_source("(1 + i)(1 - i)")` returns normally.
pub fn check_source(source: &str) {
    let length = source.chars().count();
    let p = Value::quaternion(crate::quaternion::quaternion(1.0, 1.0, 2.0, 0.0));
    let q = Value::quaternion(crate::quaternion::quaternion(2.0, 0.0, 1.0, 1.0));
    match evaluate(source, &[("p", p), ("q", q)], 4) {
        Ok(r) => assert!(r.value.is_finite(), "{source:?} evaluated to {:?}", r.value),
        Err(e) => {
            assert!(
                e.span.start <= e.span.end && e.span.end <= length,
                "{source:?}: error range {:?} outside 0..{length}",
                e.span
            );
            assert!(e.message().contains("column"), "{source:?}: {e}");
        }
    }
    if let Ok(program) = parse(source) {
        let printed = program.to_string();
        if printed.chars().count() <= MAX_SOURCE_CHARS {
            match parse(&printed) {
                Ok(again) => assert!(
                    again == program,
                    "{source:?} printed as {printed:?}, which parses differently"
                ),
                Err(e) => panic!("{source:?} printed as {printed:?}, which does not parse: {e}"),
            }
        }
    }
}
