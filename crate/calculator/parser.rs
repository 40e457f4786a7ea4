//! The calculator's parser: tokens to a [`Program`], by recursive descent.
//!
//! ```text
//! program   = statement { (newline | ";") statement }
//! statement = [ name "=" ] expression          (or nothing: empty lines are skipped)
//! expression = term { ("+" | "-") term }
//! term      = unary { ("*" | "/") unary | power }    a power right after a term: implicit *
//! unary     = ("-" | "+") unary | power
//! power     = primary [ "^" unary ]            right-associative: 2^3^2 = 2^(3^2)
//! primary   = number | name | function "(" expression { "," expression } ")" | "(" expression ")"
//! ```
//!
//! Implicit multiplication binds like `*` (`1/2i` is `(1/2) i`); it applies before a name or
//! `(` (`2i`, `2 pi`, `(1 + i)(1 - i)`, `p q`), never before a number (`2 3` is an error), and
//! a minus is always a subtraction (`2 -3` is -1). A name made only of the letters i, j, k
//! (`ij`, `kji`) is the product of those units. The nesting depth (parentheses, unary minus,
//! powers, calls) and the height of the tree are bounded, so deep input is an error, not a
//! stack overflow.

use super::ast::{BinaryOp, Expr, ExprKind, Program, Statement, Unit};
use super::error::{CalcError, Span};
use super::functions::{function, Function};
use super::lexer::{Token, TokenKind};
use super::limits::{MAX_DEPTH, MAX_HEIGHT};

/// Parses the tokens of a whole source (as from [`super::lexer::tokenize`]).
pub fn parse_tokens(tokens: &[Token]) -> Result<Program, CalcError> {
    let mut parser = Parser {
        tokens,
        pos: 0,
        depth: 0,
    };
    let mut statements = Vec::new();
    loop {
        match parser.peek().kind {
            TokenKind::End => break,
            TokenKind::Separator => {
                parser.pos += 1;
                continue;
            }
            _ => {}
        }
        statements.push(parser.statement()?);
        let next = parser.peek().clone();
        match next.kind {
            TokenKind::Separator => parser.pos += 1,
            TokenKind::End => break,
            _ => return Err(unexpected_after_statement(&next)),
        }
    }
    Ok(Program { statements })
}

fn unexpected_after_statement(token: &Token) -> CalcError {
    let (headline, detail) = match &token.kind {
        TokenKind::Number(_) => (
            "expected an operator before this number".to_string(),
            "write 2 * 3, not 2 3 (implicit multiplication works before a name or '(', as in 2i)"
                .to_string(),
        ),
        TokenKind::RParen => ("this ')' has no matching '('".to_string(), String::new()),
        TokenKind::Equals => (
            "unexpected '='".to_string(),
            "an assignment is name = expression, at the start of a line".to_string(),
        ),
        TokenKind::Comma => (
            "unexpected ','".to_string(),
            "commas separate the arguments of a function, as in dot(p, q)".to_string(),
        ),
        other => (
            format!(
                "expected an operator or the end of the line, but found {}",
                other.describe()
            ),
            String::new(),
        ),
    };
    CalcError::new(token.span, headline, detail)
}

struct Parser<'a> {
    tokens: &'a [Token],
    pos: usize,
    depth: usize,
}

const END: Token = Token {
    kind: TokenKind::End,
    span: Span::new(0, 0),
};

impl Parser<'_> {
    fn peek(&self) -> &Token {
        self.tokens
            .get(self.pos)
            .or(self.tokens.last())
            .unwrap_or(&END)
    }

    fn peek_at(&self, offset: usize) -> &Token {
        self.tokens
            .get(self.pos + offset)
            .or(self.tokens.last())
            .unwrap_or(&END)
    }

    fn advance(&mut self) -> Token {
        let token = self.peek().clone();
        if self.pos < self.tokens.len() {
            self.pos += 1;
        }
        token
    }

    /// One level deeper; an error past [`MAX_DEPTH`], checked before recursing.
    fn enter(&mut self, span: Span) -> Result<(), CalcError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(CalcError::new(
                span,
                "the expression is nested too deeply".to_string(),
                format!("at most {MAX_DEPTH} levels of parentheses, minus signs, powers and calls; split it over several lines with variables"),
            ));
        }
        Ok(())
    }

    fn leave(&mut self) {
        self.depth = self.depth.saturating_sub(1);
    }

    /// A node, refused if the tree would grow taller than [`MAX_HEIGHT`].
    fn node(&self, kind: ExprKind, span: Span) -> Result<Expr, CalcError> {
        let e = Expr::new(kind, span);
        if e.height > MAX_HEIGHT {
            return Err(CalcError::new(
                span,
                "the expression is too long".to_string(),
                format!("at most {MAX_HEIGHT} operations in a chain; split it over several lines with variables"),
            ));
        }
        Ok(e)
    }

    fn statement(&mut self) -> Result<Statement, CalcError> {
        if let (TokenKind::Name(name), TokenKind::Equals) =
            (&self.peek().kind, &self.peek_at(1).kind)
        {
            let name = name.clone();
            let name_span = self.peek().span;
            check_assignable(&name, name_span)?;
            self.pos += 2;
            if matches!(self.peek().kind, TokenKind::Separator | TokenKind::End) {
                return Err(CalcError::new(
                    self.peek().span,
                    format!("expected a value for {name} after '='"),
                    String::new(),
                ));
            }
            let value = self.expression()?;
            return Ok(Statement::Assign {
                name,
                name_span,
                value,
            });
        }
        Ok(Statement::Expression(self.expression()?))
    }

    fn expression(&mut self) -> Result<Expr, CalcError> {
        let mut left = self.term()?;
        loop {
            let op = match self.peek().kind {
                TokenKind::Plus => BinaryOp::Add,
                TokenKind::Minus => BinaryOp::Sub,
                _ => return Ok(left),
            };
            self.advance();
            let right = self.term()?;
            let span = left.span.to(right.span);
            left = self.node(ExprKind::Binary(op, Box::new(left), Box::new(right)), span)?;
        }
    }

    fn term(&mut self) -> Result<Expr, CalcError> {
        let mut left = self.unary()?;
        loop {
            let (op, right) = match self.peek().kind {
                TokenKind::Star => {
                    self.advance();
                    (BinaryOp::Mul, self.unary()?)
                }
                TokenKind::Slash => {
                    self.advance();
                    (BinaryOp::Div, self.unary()?)
                }
                TokenKind::Name(_) | TokenKind::LParen => (BinaryOp::Mul, self.power()?),
                _ => return Ok(left),
            };
            let span = left.span.to(right.span);
            left = self.node(ExprKind::Binary(op, Box::new(left), Box::new(right)), span)?;
        }
    }

    fn unary(&mut self) -> Result<Expr, CalcError> {
        let token = self.peek().clone();
        match token.kind {
            TokenKind::Minus | TokenKind::Plus => {
                self.advance();
                self.enter(token.span)?;
                let operand = self.unary();
                self.leave();
                let operand = operand?;
                if token.kind == TokenKind::Plus {
                    return Ok(operand);
                }
                let span = token.span.to(operand.span);
                self.node(ExprKind::Neg(Box::new(operand)), span)
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Expr, CalcError> {
        let base = self.primary()?;
        if self.peek().kind != TokenKind::Caret {
            return Ok(base);
        }
        let caret = self.advance();
        self.enter(caret.span)?;
        let exponent = self.unary();
        self.leave();
        let exponent = exponent?;
        let span = base.span.to(exponent.span);
        self.node(
            ExprKind::Binary(BinaryOp::Pow, Box::new(base), Box::new(exponent)),
            span,
        )
    }

    fn primary(&mut self) -> Result<Expr, CalcError> {
        let token = self.peek().clone();
        match &token.kind {
            TokenKind::Number(v) => {
                self.advance();
                self.node(ExprKind::Number(*v), token.span)
            }
            TokenKind::LParen => {
                self.advance();
                self.enter(token.span)?;
                let inner = self.expression();
                self.leave();
                let mut inner = inner?;
                let close = self.peek().clone();
                if close.kind != TokenKind::RParen {
                    return Err(CalcError::new(
                        close.span,
                        format!("expected ')' but found {}", close.kind.describe()),
                        "every '(' needs a ')'".to_string(),
                    ));
                }
                self.advance();
                inner.span = token.span.to(close.span);
                Ok(inner)
            }
            TokenKind::Name(name) => {
                self.advance();
                self.name(name, token.span)
            }
            other => Err(CalcError::new(
                token.span,
                "expected a number or '('".to_string(),
                format!("found {}", other.describe()),
            )),
        }
    }

    fn name(&mut self, name: &str, span: Span) -> Result<Expr, CalcError> {
        if let Some(f) = function(name) {
            return self.call(f, span);
        }
        if let Some(constant) = constant(name) {
            return self.node(ExprKind::Constant(constant), span);
        }
        if let Some(units) = units(name) {
            // `ijk` is i * j * k, each unit with its own character range.
            let mut result: Option<Expr> = None;
            for (n, unit) in units.into_iter().enumerate() {
                let at = Span::new(span.start + n, span.start + n + 1);
                let leaf = self.node(ExprKind::Unit(unit), at)?;
                result = Some(match result {
                    None => leaf,
                    Some(left) => {
                        let whole = left.span.to(at);
                        self.node(
                            ExprKind::Binary(BinaryOp::Mul, Box::new(left), Box::new(leaf)),
                            whole,
                        )?
                    }
                });
            }
            if let Some(e) = result {
                return Ok(e);
            }
        }
        self.node(ExprKind::Variable(name.to_string()), span)
    }

    fn call(&mut self, f: &'static Function, span: Span) -> Result<Expr, CalcError> {
        let open = self.peek().clone();
        if open.kind != TokenKind::LParen {
            return Err(CalcError::new(
                span,
                format!("{} is a function", f.name),
                format!("write {}({})", f.name, f.parameters),
            ));
        }
        self.advance();
        self.enter(open.span)?;
        let args = self.arguments();
        self.leave();
        let (args, close) = args?;
        let whole = span.to(close);
        if args.len() != f.arity {
            return Err(CalcError::new(
                whole,
                format!(
                    "{} takes {} argument{} ({}), but {} {} given",
                    f.name,
                    f.arity,
                    if f.arity == 1 { "" } else { "s" },
                    f.parameters,
                    args.len(),
                    if args.len() == 1 { "was" } else { "were" }
                ),
                String::new(),
            ));
        }
        self.node(ExprKind::Call(f.name, args), whole)
    }

    /// The arguments after `(`, up to and including `)`; returns them and the `)`'s range.
    fn arguments(&mut self) -> Result<(Vec<Expr>, Span), CalcError> {
        let mut args = Vec::new();
        if self.peek().kind == TokenKind::RParen {
            return Ok((args, self.advance().span));
        }
        loop {
            args.push(self.expression()?);
            let token = self.advance();
            match token.kind {
                TokenKind::Comma => continue,
                TokenKind::RParen => return Ok((args, token.span)),
                other => {
                    return Err(CalcError::new(
                        token.span,
                        format!("expected ',' or ')' but found {}", other.describe()),
                        "arguments are separated by commas and end with ')'".to_string(),
                    ))
                }
            }
        }
    }
}

/// `pi` and `e`.
pub(crate) fn constant(name: &str) -> Option<&'static str> {
    match name {
        "pi" => Some("pi"),
        "e" => Some("e"),
        _ => None,
    }
}

/// The units of a name made only of the letters i, j and k (`"ij"` is `[I, J]`).
pub(crate) fn units(name: &str) -> Option<Vec<Unit>> {
    name.chars()
        .map(|c| match c {
            'i' => Some(Unit::I),
            'j' => Some(Unit::J),
            'k' => Some(Unit::K),
            _ => None,
        })
        .collect()
}

/// Whether `name` may be assigned: not a unit, constant or function.
pub(crate) fn check_assignable(name: &str, span: Span) -> Result<(), CalcError> {
    let reason = if units(name).is_some() {
        Some("is made of the units i, j, k")
    } else if constant(name).is_some() {
        Some("is a constant")
    } else if function(name).is_some() {
        Some("is a function")
    } else {
        None
    };
    match reason {
        Some(reason) => Err(CalcError::new(
            span,
            format!("cannot assign to {name}"),
            format!("{name} {reason}; choose another name, such as r or q2"),
        )),
        None => Ok(()),
    }
}
