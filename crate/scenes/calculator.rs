//! The calculator scene (`calculator`), as pure state: the typed source, the scene's `p` and `q`
//! as typed (each an expression, evaluated by [`crate::calculator`]) and the decimals shown. The
//! picture is the algebra scene's bar chart of `p`, `q`, `pq` and `qp`; the result and the
//! working come from [`crate::calculator::evaluate`] (the page calls it with the readouts' `p`
//! and `q` as variables).
//!
//! Conventions: quaternions `[w, x, y, z]`; a real number `r` is `(r, 0, 0, 0)`, a complex
//! `a + bi` is `(a, b, 0, 0)`.

use glam::DQuat;

use crate::calculator::{self, value::Kind};
use crate::error::MathResult;
use crate::picture::{Drawn, Viewport};
use crate::quaternion::{components, quaternion};
use crate::record::Refusal;
use crate::scenes::algebra::{AlgebraScene, ComponentOrder};
use crate::scenes::{Refusals, Scene};

/// The source a new calculator shows: one example of each kind of working.
pub const START_SOURCE: &str =
    "p q\n(1 + 2i)/(3 + 4i)\ninv(1 + 2i + 3j + 4k)\n(1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k)";
/// The decimals the page may show (link values).
pub const DECIMALS: [&str; 10] = ["0", "1", "2", "3", "4", "5", "6", "8", "10", "12"];
/// The longest `p` or `q` expression, in characters (a link value is at most 200).
pub const MAX_FACTOR_CHARS: usize = 200;

crate::record! {
    /// The calculator's state as given: the link's parameters.
    pub struct CalculatorState, patch CalculatorPatch {
        /// The typed expressions, one statement per line.
        source: String => "source",
        /// The scene's `p`, as typed (an expression such as `1 + i + 2j`).
        p: String => "p",
        /// The scene's `q`, as typed.
        q: String => "q",
        /// The decimals shown, one of [`DECIMALS`].
        decimals: String => "decimals",
    }
}

crate::record! {
    /// What the page needs besides the evaluation itself.
    pub struct CalculatorReadouts {
        /// The value of `p`, `[w, x, y, z]`.
        p: [f64; 4] => "p",
        /// The value of `q`.
        q: [f64; 4] => "q",
        /// The decimals shown, as a number.
        digits: f64 => "digits",
    }
}

/// The calculator scene: its state as given and the values of `p` and `q`.
#[derive(Debug, Clone, PartialEq)]
pub struct CalculatorScene {
    source: String,
    p_text: String,
    q_text: String,
    decimals: usize,
    chart: AlgebraScene,
}

impl Default for CalculatorScene {
    /// The example source; `p = 1 + i + 2j`, `q = 2 + j + k` (the algebra scene's); 4 decimals.
    fn default() -> CalculatorScene {
        let mut chart = AlgebraScene::default();
        // The algebra scene starts with exactly these p and q.
        let _ = chart.set_both(
            quaternion(1.0, 1.0, 2.0, 0.0),
            quaternion(2.0, 0.0, 1.0, 1.0),
        );
        CalculatorScene {
            source: START_SOURCE.to_string(),
            p_text: "1 + i + 2j".to_string(),
            q_text: "2 + j + k".to_string(),
            decimals: 4,
            chart,
        }
    }
}

/// The value of a factor's text: a real, complex or quaternion expression.
///
/// Errors (as a message for a student): a calculator error (with its column), a vector, a text
/// over [`MAX_FACTOR_CHARS`].
pub fn factor_value(name: &str, text: &str) -> Result<DQuat, String> {
    if text.chars().count() > MAX_FACTOR_CHARS {
        return Err(format!(
            "{name} is longer than {MAX_FACTOR_CHARS} characters"
        ));
    }
    let r = calculator::evaluate(text, &[], 4).map_err(|e| e.message())?;
    if r.value.kind == Kind::Vector {
        return Err(format!(
            "{name} must be a number, a complex number or a quaternion, not a vector"
        ));
    }
    let c = r.value.components();
    let mut q = [0.0; 4];
    for (slot, v) in q.iter_mut().zip(c) {
        *slot = v;
    }
    Ok(quaternion(q[0], q[1], q[2], q[3]))
}

impl CalculatorScene {
    /// `p` and `q`.
    pub fn factors(&self) -> (DQuat, DQuat) {
        (self.chart.p(), self.chart.q())
    }

    fn set_factor(&mut self, name: &'static str, text: String) -> Result<(), String> {
        let value = factor_value(name, &text)?;
        let (p, q) = self.factors();
        let (p, q) = if name == "p" { (value, q) } else { (p, value) };
        self.chart.set_both(p, q).map_err(|e| e.to_string())?;
        if name == "p" {
            self.p_text = text;
        } else {
            self.q_text = text;
        }
        Ok(())
    }
}

impl Scene for CalculatorScene {
    type State = CalculatorState;
    type Patch = CalculatorPatch;
    type Readouts = CalculatorReadouts;

    fn state(&self) -> CalculatorState {
        CalculatorState {
            source: self.source.clone(),
            p: self.p_text.clone(),
            q: self.q_text.clone(),
            decimals: self.decimals.to_string(),
        }
    }

    fn set_state(&mut self, patch: CalculatorPatch) -> Vec<Refusal> {
        let mut r = Refusals::default();
        if let Some(source) = patch.source {
            if source.chars().count() > calculator::limits::MAX_SOURCE_CHARS {
                r.say("source", "the input is too long");
            } else {
                self.source = source;
            }
        }
        for (name, text) in [("p", patch.p), ("q", patch.q)] {
            if let Some(text) = text {
                if let Err(e) = self.set_factor(name, text) {
                    r.say(name, e);
                }
            }
        }
        if let Some(d) = patch.decimals {
            match DECIMALS.iter().position(|x| *x == d) {
                Some(_) => self.decimals = d.parse().unwrap_or(4),
                None => r.say(
                    "decimals",
                    format!("the decimals must be one of {}", DECIMALS.join(", ")),
                ),
            }
        }
        r.into_vec()
    }

    fn readouts(&self) -> CalculatorReadouts {
        let (p, q) = self.factors();
        CalculatorReadouts {
            p: components(p),
            q: components(q),
            digits: self.decimals as f64,
        }
    }

    fn frame(&self, view: &Viewport) -> MathResult<Vec<Drawn>> {
        Ok(self.chart.frame(view.width, view.height, view.emphasis))
    }

    fn set_xyzw(&mut self, xyzw: bool) {
        self.chart.set_order(if xyzw {
            ComponentOrder::Xyzw
        } else {
            ComponentOrder::Wxyz
        });
    }
}
