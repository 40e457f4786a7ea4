//! The calculator's syntax tree, and a printer whose output parses back to the same tree.

use std::fmt;

use super::error::Span;

/// A unary or binary operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinaryOp {
    Add,
    Sub,
    /// Written `*`, or implicit (`2i`, `(1 + i)(1 - i)`): the same node.
    Mul,
    /// `p / q = p q^-1`: the inverse on the right.
    Div,
    /// `q ^ t`.
    Pow,
}

impl BinaryOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Mul => "*",
            BinaryOp::Div => "/",
            BinaryOp::Pow => "^",
        }
    }
}

/// The imaginary units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    I,
    J,
    K,
}

impl Unit {
    pub fn name(self) -> &'static str {
        match self {
            Unit::I => "i",
            Unit::J => "j",
            Unit::K => "k",
        }
    }
}

/// What an expression is (without its position).
#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    Number(f64),
    Unit(Unit),
    /// `pi` or `e`.
    Constant(&'static str),
    /// A variable: assigned on an earlier line, or given by the caller (the scene's `p`, `q`).
    Variable(String),
    Neg(Box<Expr>),
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    /// A call of one of the built-in functions, by its name.
    Call(&'static str, Vec<Expr>),
}

/// An expression with the range of source it came from and its height (the longest path to a
/// leaf, 1 for a leaf), which the parser bounds so that evaluation cannot overflow the stack.
///
/// Two expressions are equal when their trees are, wherever they were written: the range is
/// ignored by `==`.
#[derive(Debug, Clone)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
    pub height: usize,
}

impl PartialEq for Expr {
    fn eq(&self, other: &Expr) -> bool {
        self.kind == other.kind
    }
}

impl Expr {
    /// A node over `kind`, its height one more than its tallest child's.
    pub fn new(kind: ExprKind, span: Span) -> Expr {
        let height = 1 + match &kind {
            ExprKind::Neg(e) => e.height,
            ExprKind::Binary(_, a, b) => a.height.max(b.height),
            ExprKind::Call(_, args) => args.iter().map(|a| a.height).max().unwrap_or(0),
            _ => 0,
        };
        Expr { kind, span, height }
    }

    /// How tightly the printed form binds: 1 sums, 2 products, 3 unary minus, 4 powers, 5 atoms.
    fn precedence(&self) -> u8 {
        match &self.kind {
            ExprKind::Binary(BinaryOp::Add | BinaryOp::Sub, ..) => 1,
            ExprKind::Binary(BinaryOp::Mul | BinaryOp::Div, ..) => 2,
            ExprKind::Neg(_) => 3,
            ExprKind::Binary(BinaryOp::Pow, ..) => 4,
            _ => 5,
        }
    }

    /// Writes `self`, in parentheses if it binds less tightly than `at_least`.
    fn write_at(&self, f: &mut fmt::Formatter<'_>, at_least: u8) -> fmt::Result {
        if self.precedence() < at_least {
            write!(f, "(")?;
            self.write(f)?;
            write!(f, ")")
        } else {
            self.write(f)
        }
    }

    fn write(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            ExprKind::Number(v) => write!(f, "{}", number_text(*v)),
            ExprKind::Unit(u) => write!(f, "{}", u.name()),
            ExprKind::Constant(name) => write!(f, "{name}"),
            ExprKind::Variable(name) => write!(f, "{name}"),
            ExprKind::Neg(e) => {
                write!(f, "-")?;
                e.write_at(f, 3)
            }
            ExprKind::Binary(op, a, b) => match op {
                BinaryOp::Add | BinaryOp::Sub => {
                    a.write_at(f, 1)?;
                    write!(f, " {} ", op.symbol())?;
                    b.write_at(f, 2)
                }
                BinaryOp::Mul | BinaryOp::Div => {
                    // A number times a unit prints as `2i`.
                    if let (BinaryOp::Mul, ExprKind::Number(v), ExprKind::Unit(u)) =
                        (op, &a.kind, &b.kind)
                    {
                        return write!(f, "{}{}", number_text(*v), u.name());
                    }
                    a.write_at(f, 2)?;
                    write!(f, " {} ", op.symbol())?;
                    b.write_at(f, 3)
                }
                BinaryOp::Pow => {
                    a.write_at(f, 5)?;
                    write!(f, "^")?;
                    b.write_at(f, 3)
                }
            },
            ExprKind::Call(name, args) => {
                write!(f, "{name}(")?;
                for (n, arg) in args.iter().enumerate() {
                    if n > 0 {
                        write!(f, ", ")?;
                    }
                    arg.write(f)?;
                }
                write!(f, ")")
            }
        }
    }
}

/// The shortest text that reads back as exactly `v` (`5`, `0.25`, `1e-7`, `1e300`).
pub fn number_text(v: f64) -> String {
    if v == v.trunc() && v.abs() < 1e16 {
        crate::decimal::display(v + 0.0)
    } else {
        crate::decimal::debug(v)
    }
}

impl fmt::Display for Expr {
    /// The expression in the calculator's own syntax, with only the parentheses it needs:
    /// parsing the text again gives the same tree.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write(f)
    }
}

/// One line (or `;`-separated part) of the source. `==` ignores where the name was written.
#[derive(Debug, Clone)]
pub enum Statement {
    /// `name = expression`.
    Assign {
        name: String,
        name_span: Span,
        value: Expr,
    },
    Expression(Expr),
}

impl PartialEq for Statement {
    fn eq(&self, other: &Statement) -> bool {
        match (self, other) {
            (
                Statement::Assign { name, value, .. },
                Statement::Assign {
                    name: n2,
                    value: v2,
                    ..
                },
            ) => name == n2 && value == v2,
            (Statement::Expression(a), Statement::Expression(b)) => a == b,
            _ => false,
        }
    }
}

impl Statement {
    pub fn expression(&self) -> &Expr {
        match self {
            Statement::Assign { value, .. } => value,
            Statement::Expression(e) => e,
        }
    }
}

impl fmt::Display for Statement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Statement::Assign { name, value, .. } => write!(f, "{name} = {value}"),
            Statement::Expression(e) => write!(f, "{e}"),
        }
    }
}

/// The parsed source: its statements in order (empty lines dropped).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Program {
    pub statements: Vec<Statement>,
}

impl fmt::Display for Program {
    /// One statement per line.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (n, s) in self.statements.iter().enumerate() {
            if n > 0 {
                writeln!(f)?;
            }
            write!(f, "{s}")?;
        }
        Ok(())
    }
}
