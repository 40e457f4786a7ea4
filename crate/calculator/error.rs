//! The calculator's error: what is wrong, and where (a character range of the source).

use std::fmt;

/// A range of characters of the source, `start..end` (0-based, `end` exclusive), counted in
/// Unicode characters (not bytes). An empty range (`start == end`) points between characters,
/// e.g. at the end of the input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

impl Span {
    pub const fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The smallest range that covers both.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
}

/// Why the source could not be parsed or evaluated, with the range to underline.
///
/// The message reads `"<what> at column <n>"` (or `"at line <l>, column <n>"` when the source
/// has several lines), then `": <detail>"` where a hint or the core's explanation helps.
/// Columns are 1-based and count characters. Example: `1 + * 2` gives
/// `"expected a number or '(' at column 5, but found '*'"`.
#[derive(Debug, Clone, PartialEq)]
pub struct CalcError {
    /// The characters to underline.
    pub span: Span,
    headline: String,
    detail: String,
    location: String,
}

impl CalcError {
    /// An error at `span`; [`CalcError::locate`] later turns the range into line and column.
    pub fn new(span: Span, headline: String, detail: String) -> CalcError {
        let location = format!("character {}", span.start + 1);
        CalcError {
            span,
            headline,
            detail,
            location,
        }
    }

    /// Fills in the line and column of the range's start, from the source's characters.
    pub(crate) fn locate(mut self, chars: &[char]) -> CalcError {
        let start = self.span.start.min(chars.len());
        let before = chars.get(..start).unwrap_or_default();
        let line = 1 + before.iter().filter(|&&c| c == '\n').count();
        let line_start = before.iter().rposition(|&c| c == '\n').map_or(0, |p| p + 1);
        let column = start - line_start + 1;
        self.location = if chars.contains(&'\n') {
            format!("line {line}, column {column}")
        } else {
            format!("column {column}")
        };
        self
    }

    /// What is wrong, without the position.
    pub fn headline(&self) -> &str {
        &self.headline
    }

    /// The full message for a student.
    pub fn message(&self) -> String {
        self.to_string()
    }
}

impl fmt::Display for CalcError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} at {}", self.headline, self.location)?;
        if !self.detail.is_empty() {
            write!(f, ": {}", self.detail)?;
        }
        Ok(())
    }
}

impl std::error::Error for CalcError {}
