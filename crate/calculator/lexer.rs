//! The calculator's lexer: source text to tokens, each with its character range.
//!
//! Numbers are decimal (`2`, `0.5`, `.5`) with an optional exponent (`1e-3`, `2E+4`); an `e`
//! right after a number is an exponent only when a digit (or a sign and a digit) follows it, so
//! `2e` is `2 * e`. Names are ASCII letters, digits and `_`, starting with a letter. A few
//! characters from printed formulas are read as their ASCII forms: `π` as `pi`, `−` as `-`,
//! `×` and `·` as `*`, `÷` as `/`. `#` starts a comment to the end of the line. A newline or
//! `;` ends a statement.

use super::error::{CalcError, Span};

/// What a token is.
#[derive(Debug, Clone, PartialEq)]
pub enum TokenKind {
    Number(f64),
    Name(String),
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    LParen,
    RParen,
    Comma,
    Equals,
    /// A newline or `;`: the end of a statement.
    Separator,
    /// The end of the input.
    End,
}

impl TokenKind {
    /// How the token reads in a message: `'*'`, `the number 2`, `the name foo`.
    pub fn describe(&self) -> String {
        match self {
            TokenKind::Number(_) => "a number".to_string(),
            TokenKind::Name(name) => format!("the name '{}'", clip(name)),
            TokenKind::Plus => "'+'".to_string(),
            TokenKind::Minus => "'-'".to_string(),
            TokenKind::Star => "'*'".to_string(),
            TokenKind::Slash => "'/'".to_string(),
            TokenKind::Caret => "'^'".to_string(),
            TokenKind::LParen => "'('".to_string(),
            TokenKind::RParen => "')'".to_string(),
            TokenKind::Comma => "','".to_string(),
            TokenKind::Equals => "'='".to_string(),
            TokenKind::Separator => "the end of the line".to_string(),
            TokenKind::End => "the end of the input".to_string(),
        }
    }
}

/// A name cut to 20 characters for a message.
pub(crate) fn clip(text: &str) -> String {
    let mut out: String = text.chars().take(20).collect();
    if text.chars().count() > 20 {
        out.push_str("...");
    }
    out
}

/// A token and where it is in the source.
#[derive(Debug, Clone, PartialEq)]
pub struct Token {
    pub kind: TokenKind,
    pub span: Span,
}

/// Splits `chars` (the source as characters) into tokens, ending with [`TokenKind::End`].
///
/// Errors: a character that is not part of the language, a malformed number (`1e`, `1.2.3`)
/// or a number too large for a 64-bit float (`1e400`), each with its range.
pub fn tokenize(chars: &[char]) -> Result<Vec<Token>, CalcError> {
    let mut tokens = Vec::new();
    let mut pos = 0;
    let at = |i: usize| chars.get(i).copied();
    while let Some(c) = at(pos) {
        let start = pos;
        let single = |kind: TokenKind| Token {
            kind,
            span: Span::new(start, start + 1),
        };
        match c {
            ' ' | '\t' | '\r' | '\u{a0}' => pos += 1,
            '#' => {
                while let Some(c) = at(pos) {
                    if c == '\n' {
                        break;
                    }
                    pos += 1;
                }
            }
            '\n' | ';' => {
                tokens.push(single(TokenKind::Separator));
                pos += 1;
            }
            '+' => {
                tokens.push(single(TokenKind::Plus));
                pos += 1;
            }
            '-' | '\u{2212}' => {
                tokens.push(single(TokenKind::Minus));
                pos += 1;
            }
            '*' | '\u{d7}' | '\u{b7}' | '\u{22c5}' => {
                tokens.push(single(TokenKind::Star));
                pos += 1;
            }
            '/' | '\u{f7}' => {
                tokens.push(single(TokenKind::Slash));
                pos += 1;
            }
            '^' => {
                tokens.push(single(TokenKind::Caret));
                pos += 1;
            }
            '(' => {
                tokens.push(single(TokenKind::LParen));
                pos += 1;
            }
            ')' => {
                tokens.push(single(TokenKind::RParen));
                pos += 1;
            }
            ',' => {
                tokens.push(single(TokenKind::Comma));
                pos += 1;
            }
            '=' => {
                tokens.push(single(TokenKind::Equals));
                pos += 1;
            }
            '\u{3c0}' => {
                tokens.push(single(TokenKind::Name("pi".to_string())));
                pos += 1;
            }
            c if c.is_ascii_digit() || c == '.' => {
                let (value, end) = number(chars, start)?;
                tokens.push(Token {
                    kind: TokenKind::Number(value),
                    span: Span::new(start, end),
                });
                pos = end;
            }
            c if c.is_ascii_alphabetic() => {
                let mut end = start;
                while at(end).is_some_and(|c| c.is_ascii_alphanumeric() || c == '_') {
                    end += 1;
                }
                let name: String = chars.get(start..end).unwrap_or_default().iter().collect();
                tokens.push(Token {
                    kind: TokenKind::Name(name),
                    span: Span::new(start, end),
                });
                pos = end;
            }
            other => {
                let shown = if other.is_control() {
                    format!("the control character U+{:04X}", other as u32)
                } else {
                    format!("'{other}'")
                };
                return Err(CalcError::new(
                    Span::new(start, start + 1),
                    format!("{shown} is not part of the calculator's language"),
                    "use numbers, i, j, k, names, + - * / ^, parentheses and commas".to_string(),
                ));
            }
        }
    }
    let end = chars.len();
    tokens.push(Token {
        kind: TokenKind::End,
        span: Span::new(end, end),
    });
    Ok(tokens)
}

/// Reads the number starting at `start`: digits, an optional fraction, an optional exponent.
/// Returns its value and the index after it.
fn number(chars: &[char], start: usize) -> Result<(f64, usize), CalcError> {
    let digit = |i: usize| chars.get(i).is_some_and(|c| c.is_ascii_digit());
    let mut end = start;
    while digit(end) {
        end += 1;
    }
    let mut has_digits = end > start;
    if chars.get(end) == Some(&'.') {
        end += 1;
        while digit(end) {
            end += 1;
            has_digits = true;
        }
    }
    if !has_digits {
        return Err(CalcError::new(
            Span::new(start, end),
            "a '.' needs digits".to_string(),
            "write 0.5 or .5, not a lone '.'".to_string(),
        ));
    }
    if matches!(chars.get(end), Some('e' | 'E')) {
        let sign = matches!(chars.get(end + 1), Some('+' | '-'));
        let first = end + 1 + usize::from(sign);
        if digit(first) {
            end = first;
            while digit(end) {
                end += 1;
            }
        }
    }
    if chars.get(end) == Some(&'.') {
        return Err(CalcError::new(
            Span::new(start, end + 1),
            "a number has at most one '.'".to_string(),
            "write 1.25, not 1.2.5".to_string(),
        ));
    }
    let text: String = chars.get(start..end).unwrap_or_default().iter().collect();
    let value = decimal(&text).ok_or_else(|| {
        CalcError::new(
            Span::new(start, end),
            format!("'{}' is not a number", clip(&text)),
            "write a number like 2, 0.5 or 1e-3".to_string(),
        )
    })?;
    if !value.is_finite() {
        return Err(CalcError::new(
            Span::new(start, end),
            format!("the number {} is too large", clip(&text)),
            "numbers go up to about 1.8e308".to_string(),
        ));
    }
    Ok((value, end))
}

/// The value of a decimal literal `digits[.digits][e[+-]digits]` (as [`number`] scans it),
/// correctly rounded to the nearest f64; `1e400` is infinite. In WebAssembly it is JavaScript's
/// `parseFloat(text)`, which rounds the same way: Rust's `str::parse::<f64>` would add its tables of
/// powers of ten (13 kB gzipped of the calculator's module) for this one call. Natively, `parse`.
#[cfg(target_arch = "wasm32")]
fn decimal(text: &str) -> Option<f64> {
    let value = js_sys::parse_float(text);
    (!value.is_nan()).then_some(value)
}

#[cfg(not(target_arch = "wasm32"))]
fn decimal(text: &str) -> Option<f64> {
    text.parse().ok()
}
