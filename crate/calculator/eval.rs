//! The calculator's evaluator: a [`Program`] to values, with the core's formulas doing the math.

use std::collections::BTreeMap;

use glam::DVec3;

use super::ast::{BinaryOp, Expr, ExprKind, Program, Statement, Unit};
use super::error::{CalcError, Span};
use super::lexer::clip;
use super::limits::{MAX_EXPONENT, MAX_EXPONENT_TEXT, MAX_STEPS};
use super::steps::{self, Step};
use super::value::{Kind, Value};
use crate::complex::Complex;
use crate::error::MathError;
use crate::interpolation::{slerp, Path};
use crate::quaternion::{self as quat, quaternion};
use crate::rotation::{rotation_axis, to_axis_angle};

/// The value of one statement.
#[derive(Debug, Clone, PartialEq)]
pub struct LineResult {
    /// The 1-based line the statement starts on.
    pub line: usize,
    /// The assigned name, for `name = expression`.
    pub name: Option<String>,
    pub value: Value,
}

/// What a whole source evaluates to.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The value of the last statement.
    pub value: Value,
    /// The value of every statement, in order.
    pub lines: Vec<LineResult>,
    /// The working shown, at most [`MAX_STEPS`] pieces.
    pub steps: Vec<Step>,
    /// How many pieces of working were left out beyond [`MAX_STEPS`].
    pub steps_omitted: usize,
}

pub(crate) struct Evaluator {
    variables: BTreeMap<String, Value>,
    steps: Vec<Step>,
    omitted: usize,
    digits: usize,
}

/// The printed form of `e` for a message or a title, cut to 60 characters.
fn shown(e: &Expr) -> String {
    let text = e.to_string();
    if text.chars().count() > 60 {
        let mut cut: String = text.chars().take(57).collect();
        cut.push_str("...");
        cut
    } else {
        text
    }
}

fn error(e: &Expr, detail: String) -> CalcError {
    CalcError::new(e.span, shown(e), detail)
}

const OVERFLOW: &str = "the result is too large: a component overflowed past about 1.8e308";

impl Evaluator {
    pub(crate) fn new(variables: BTreeMap<String, Value>, digits: usize) -> Evaluator {
        Evaluator {
            variables,
            steps: Vec::new(),
            omitted: 0,
            digits,
        }
    }

    pub(crate) fn run(
        mut self,
        program: &Program,
        line_of: impl Fn(Span) -> usize,
    ) -> Result<Evaluation, CalcError> {
        let mut lines = Vec::new();
        for statement in &program.statements {
            let e = statement.expression();
            let value = self.eval(e)?;
            let name = match statement {
                Statement::Assign { name, .. } => {
                    self.variables.insert(name.clone(), value);
                    Some(name.clone())
                }
                Statement::Expression(_) => None,
            };
            lines.push(LineResult {
                line: line_of(e.span),
                name,
                value,
            });
        }
        let Some(last) = lines.last() else {
            return Err(CalcError::new(
                Span::new(0, 0),
                "there is nothing to evaluate".to_string(),
                "type an expression such as (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)".to_string(),
            ));
        };
        Ok(Evaluation {
            value: last.value,
            lines,
            steps: self.steps,
            steps_omitted: self.omitted,
        })
    }

    fn step(&mut self, make: impl FnOnce(usize) -> Step) {
        if self.steps.len() < MAX_STEPS {
            self.steps.push(make(self.digits));
        } else {
            self.omitted += 1;
        }
    }

    /// Checks a result for overflow.
    fn finite(&self, e: &Expr, v: Value) -> Result<Value, CalcError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(error(e, OVERFLOW.to_string()))
        }
    }

    fn eval(&mut self, e: &Expr) -> Result<Value, CalcError> {
        let v = match &e.kind {
            ExprKind::Number(v) => Value::real(*v),
            ExprKind::Unit(Unit::I) => Value::complex(Complex::I),
            ExprKind::Unit(Unit::J) => Value::quaternion(quat::J),
            ExprKind::Unit(Unit::K) => Value::quaternion(quat::K),
            ExprKind::Constant("pi") => Value::real(std::f64::consts::PI),
            ExprKind::Constant(_) => Value::real(std::f64::consts::E),
            ExprKind::Variable(name) => match self.variables.get(name) {
                Some(v) => *v,
                None => return Err(self.unknown(e, name)),
            },
            ExprKind::Neg(a) => {
                let a = self.eval(a)?;
                Value::of_kind(a.kind, quat::neg(a.q))
            }
            ExprKind::Binary(op, a, b) => {
                let x = self.eval(a)?;
                let y = self.eval(b)?;
                match op {
                    BinaryOp::Add => Value::of_kind(x.kind.join(y.kind), quat::add(x.q, y.q)),
                    BinaryOp::Sub => Value::of_kind(x.kind.join(y.kind), quat::sub(x.q, y.q)),
                    BinaryOp::Mul => self.multiply(e, x, y),
                    BinaryOp::Div => self.divide(e, b, x, y)?,
                    BinaryOp::Pow => self.power(e, b, x, y)?,
                }
            }
            ExprKind::Call(name, args) => {
                let mut values = Vec::with_capacity(args.len());
                for a in args {
                    values.push(self.eval(a)?);
                }
                self.call(e, name, args, &values)?
            }
        };
        self.finite(e, v)
    }

    fn unknown(&self, e: &Expr, name: &str) -> CalcError {
        let known: Vec<&str> = self.variables.keys().map(|k| k.as_str()).collect();
        let known = if known.is_empty() {
            String::new()
        } else {
            format!(" ({} here)", known.join(", "))
        };
        CalcError::new(
            e.span,
            format!("unknown name '{}'", clip(name)),
            format!("define it on an earlier line ({} = ...), or use a variable{known}, i, j, k, pi, e or a function such as conj(q)", clip(name)),
        )
    }

    /// `x y`: a real factor scales; two complex numbers use the complex product; anything else
    /// is the Hamilton product (vectors as pure quaternions).
    fn multiply(&mut self, e: &Expr, x: Value, y: Value) -> Value {
        match (x.kind, y.kind) {
            (Kind::Real, k) => Value::of_kind(k, quat::scale(y.q, x.re())),
            (k, Kind::Real) => Value::of_kind(k, quat::scale(x.q, y.re())),
            (Kind::Complex, Kind::Complex) => {
                let (z1, z2) = (x.as_complex(), y.as_complex());
                let r = z1.mul(z2);
                self.step(|d| {
                    steps::complex_product(
                        format!("the complex product {}", shown(e)),
                        z1,
                        z2,
                        r,
                        d,
                    )
                });
                Value::complex(r)
            }
            _ => {
                let r = quat::hamilton_product(x.q, y.q);
                self.step(|d| {
                    steps::quaternion_product(format!("the product {}", shown(e)), x.q, y.q, r, d)
                });
                Value::quaternion(r)
            }
        }
    }

    /// `x / y = x y^-1`, the inverse on the right.
    fn divide(&mut self, e: &Expr, divisor: &Expr, x: Value, y: Value) -> Result<Value, CalcError> {
        let zero = || {
            CalcError::new(
                divisor.span,
                "division by zero".to_string(),
                "the divisor is zero and has no inverse (q^-1 = q*/|q|^2 needs |q| > 0)"
                    .to_string(),
            )
        };
        match (x.kind, y.kind) {
            (k, Kind::Real) => {
                let d = y.re();
                if d == 0.0 {
                    return Err(zero());
                }
                let [w, a, b, c] = quat::components(x.q);
                Ok(Value::of_kind(k, quaternion(w / d, a / d, b / d, c / d)))
            }
            (Kind::Real | Kind::Complex, Kind::Complex) => {
                let (z1, z2) = (x.as_complex(), y.as_complex());
                let r = z1.div(z2).map_err(|_| zero())?;
                self.step(|d| {
                    steps::complex_quotient(
                        format!("the complex quotient {}", shown(e)),
                        z1,
                        z2,
                        r,
                        d,
                    )
                });
                Ok(Value::complex(r))
            }
            _ => {
                let inv = quat::inverse(y.q).map_err(|_| zero())?;
                let divisor_text = shown(divisor);
                self.step(|d| steps::inverse(format!("the inverse of {divisor_text}, for {} = ({}) ({divisor_text})^-1 (the inverse on the right)", shown(e), shown_left(e)), y.q, inv, d));
                if x.kind == Kind::Real {
                    return Ok(Value::quaternion(quat::scale(inv, x.re())));
                }
                let r = quat::hamilton_product(x.q, inv);
                self.step(|d| {
                    steps::quaternion_product(
                        format!("the product ({}) ({divisor_text})^-1", shown_left(e)),
                        x.q,
                        inv,
                        r,
                        d,
                    )
                });
                Ok(Value::quaternion(r))
            }
        }
    }

    /// `x ^ y`: integer powers by repeated products (exact), real powers as `exp(t log q)`, and
    /// a positive real base to any power as `exp(y ln x)`.
    fn power(&mut self, e: &Expr, exponent: &Expr, x: Value, y: Value) -> Result<Value, CalcError> {
        if y.kind != Kind::Real {
            if x.kind == Kind::Real && x.re() > 0.0 {
                let r = quat::exp(quat::scale(y.q, x.re().ln()));
                return Ok(Value::of_kind(y.kind.as_number(), r));
            }
            return Err(error(
                exponent,
                format!("the exponent must be a real number, but it is a {}; only a positive real base takes any exponent (e^(i pi) is exp(i pi))", y.kind.name()),
            ));
        }
        self.real_power(e, exponent, x, y.re())
    }

    fn real_power(
        &mut self,
        e: &Expr,
        exponent: &Expr,
        x: Value,
        t: f64,
    ) -> Result<Value, CalcError> {
        if t.abs() > MAX_EXPONENT {
            return Err(CalcError::new(
                exponent.span,
                format!("the exponent {} is too large", steps::number(t, 4)),
                format!("use one between -{MAX_EXPONENT_TEXT} and {MAX_EXPONENT_TEXT}"),
            ));
        }
        let kind = x.kind.as_number();
        let is_zero = quat::components(x.q).iter().all(|c| *c == 0.0);
        if is_zero {
            return if t > 0.0 {
                Ok(Value::of_kind(kind, quat::scale(x.q, 0.0)))
            } else if t == 0.0 {
                Ok(Value::of_kind(kind, quat::IDENTITY))
            } else {
                Err(error(
                    e,
                    "0 to a negative power is a division by zero".to_string(),
                ))
            };
        }
        if kind == Kind::Real && (x.re() > 0.0 || t.fract() == 0.0) {
            return Ok(Value::real(x.re().powf(t)));
        }
        if t.fract() == 0.0 {
            // Exact repeated products by squaring: (1 + i)^2 = 2i with no rounding.
            let base = if t < 0.0 {
                quat::inverse(x.q).map_err(|_| {
                    error(e, "0 to a negative power is a division by zero".to_string())
                })?
            } else {
                x.q
            };
            let mut n = t.abs() as u64;
            let (mut result, mut square) = (quat::IDENTITY, base);
            while n > 0 {
                if n & 1 == 1 {
                    result = quat::hamilton_product(result, square);
                }
                n >>= 1;
                if n > 0 {
                    square = quat::hamilton_product(square, square);
                }
            }
            return Ok(Value::of_kind(kind, result));
        }
        let r = quat::pow(x.q, t).map_err(|m| error(e, m.to_string()))?;
        // A negative real to a fractional power is complex: (-4)^(1/2) = 2i.
        let kind = if kind == Kind::Real {
            Kind::Complex
        } else {
            kind
        };
        Ok(Value::of_kind(kind, r))
    }

    fn real_arg(
        &self,
        call: &str,
        parameter: &str,
        arg: &Expr,
        v: &Value,
    ) -> Result<f64, CalcError> {
        if v.kind == Kind::Real {
            Ok(v.re())
        } else {
            Err(error(
                arg,
                format!(
                    "{call}'s argument {parameter} must be a real number, but this is a {}",
                    v.kind.name()
                ),
            ))
        }
    }

    fn call(
        &mut self,
        e: &Expr,
        name: &str,
        args: &[Expr],
        v: &[Value],
    ) -> Result<Value, CalcError> {
        let core = |m: MathError| error(e, m.to_string());
        let first = *v
            .first()
            .ok_or_else(|| error(e, "needs an argument".to_string()))?;
        let arg = |n: usize| -> Result<(&Expr, Value), CalcError> {
            match (args.get(n), v.get(n)) {
                (Some(a), Some(x)) => Ok((a, *x)),
                _ => Err(error(e, format!("{name} is missing argument {}", n + 1))),
            }
        };
        let q = first.q;
        Ok(match name {
            "conj" => Value::of_kind(first.kind, quat::conjugate(q)),
            "norm" => Value::real(if first.kind == Kind::Complex {
                first.as_complex().abs()
            } else {
                quat::norm(q)
            }),
            "inv" => {
                if first.kind == Kind::Real {
                    if first.re() == 0.0 {
                        return Err(error(e, "0 has no inverse: 1/0 is a division by zero".to_string()));
                    }
                    Value::real(1.0 / first.re())
                } else {
                    let r = quat::inverse(q).map_err(core)?;
                    self.step(|d| steps::inverse(format!("the inverse {}", shown(e)), q, r, d));
                    Value::of_kind(first.kind.as_number(), r)
                }
            }
            "normalize" => Value::of_kind(first.kind, quat::normalize(q).map_err(core)?),
            "dot" => Value::real(quat::dot(q, arg(1)?.1.q)),
            "exp" => Value::of_kind(first.kind.as_number(), quat::exp(q)),
            "log" => {
                let r = quat::log(q).map_err(core)?;
                let kind = match first.kind {
                    Kind::Real if first.re() < 0.0 => Kind::Complex,
                    k => k.as_number(),
                };
                Value::of_kind(kind, r)
            }
            "pow" => {
                let (a, t) = arg(1)?;
                let t = self.real_arg(name, "t", a, &t)?;
                self.real_power(e, a, first, t)?
            }
            "sqrt" => self.real_power(e, e, first, 0.5)?,
            "re" | "scalar" => Value::real(q.w),
            "vec" => Value::vector(first.vector_part()),
            "axis" => Value::vector(to_axis_angle(q).map_err(core)?.0),
            "angle" => Value::real(to_axis_angle(q).map_err(core)?.1),
            "arg" => match first.kind {
                Kind::Real | Kind::Complex => Value::real(first.as_complex().arg()),
                k => {
                    return Err(error(
                        e,
                        format!("arg is the angle of a complex number, but this is a {}; for a rotation quaternion use angle(q)", k.name()),
                    ))
                }
            },
            "rot" => {
                let mut n = [0.0; 4];
                for (slot, (index, parameter)) in n.iter_mut().zip(["axis x", "axis y", "axis z", "angle"].iter().enumerate()) {
                    let (a, x) = arg(index)?;
                    *slot = self.real_arg(name, parameter, a, &x)?;
                }
                Value::quaternion(rotation_axis(DVec3::new(n[0], n[1], n[2]), n[3]).map_err(core)?)
            }
            "rotate" => {
                let mut n = [0.0; 3];
                for (slot, (index, parameter)) in n.iter_mut().zip(["x", "y", "z"].iter().enumerate()) {
                    let (a, x) = arg(index + 1)?;
                    *slot = self.real_arg(name, parameter, a, &x)?;
                }
                Value::vector(quat::rotate_vector(q, DVec3::new(n[0], n[1], n[2])).map_err(core)?)
            }
            "slerp" => {
                let p1 = arg(1)?.1;
                let (a, t) = arg(2)?;
                let t = self.real_arg(name, "t", a, &t)?;
                Value::quaternion(slerp(q, p1.q, t, Path::Shortest).map_err(core)?)
            }
            "deg" => Value::real(self.real_arg(name, "angle", arg(0)?.0, &first)?.to_degrees()),
            "rad" => Value::real(self.real_arg(name, "angle", arg(0)?.0, &first)?.to_radians()),
            other => return Err(error(e, format!("{other} is not a function the calculator knows"))),
        })
    }
}

/// The left operand of a binary expression, printed.
fn shown_left(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Binary(_, a, _) => shown(a),
        _ => shown(e),
    }
}
