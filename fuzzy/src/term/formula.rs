//! [`Formula`]: a Takagi–Sugeno consequent written as an infix expression over the input
//! variables, fuzzylite's `Function` term (`term: f1 Function 2*p - q + 1`).
//!
//! The text is parsed once (`parse.rs`) into a postfix program whose deepest stack is known,
//! so evaluation runs on a fixed array and allocates nothing. Names are bound to the
//! engine's inputs when the engine is built.

mod parse;

use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt;

use serde::{Deserialize, Serialize};

use super::ShapeError;

/// Longest formula text, in characters.
pub(crate) const MAX_CHARS: usize = 4096;
/// Deepest nesting (parentheses, arguments, prefix signs, `^` chains).
pub(crate) const MAX_DEPTH: usize = 32;
/// Most values a program holds at once (checked when it is parsed).
pub(crate) const STACK: usize = 64;

/// One postfix instruction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Op {
    /// Pushes the number.
    Num(f64),
    /// Pushes a variable: the index of its name (parsed) or of its input (bound).
    Var(usize),
    /// Replaces the top value.
    Un(Un),
    /// Replaces the two top values (left below right) with one.
    Bin(Bin),
}

/// Functions of one value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Un {
    Neg,
    Not,
    Abs,
    Acos,
    Acosh,
    Asin,
    Asinh,
    Atan,
    Atanh,
    Ceil,
    Cos,
    Cosh,
    Exp,
    Floor,
    Ln,
    Log10,
    Log1p,
    Round,
    Sin,
    Sinh,
    Sqrt,
    Tan,
    Tanh,
}

/// Functions of two values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Bin {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Pow,
    And,
    Or,
    Min,
    Max,
    Atan2,
    Gt,
    Ge,
    Eq,
    Neq,
    Le,
    Lt,
}

/// 1 for true, 0 for false.
fn truth(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

/// NaN if either is NaN, else `f(a, b)`: comparisons, logic, min and max keep a NaN.
fn keep_nan(a: f64, b: f64, f: impl Fn(f64, f64) -> f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        f(a, b)
    }
}

impl Un {
    #[inline]
    fn apply(self, x: f64) -> f64 {
        match self {
            Un::Neg => -x,
            Un::Not if x.is_nan() => f64::NAN,
            Un::Not => truth(x == 0.0),
            Un::Abs => libm::fabs(x),
            Un::Acos => libm::acos(x),
            Un::Acosh => libm::acosh(x),
            Un::Asin => libm::asin(x),
            Un::Asinh => libm::asinh(x),
            Un::Atan => libm::atan(x),
            Un::Atanh => libm::atanh(x),
            Un::Ceil => libm::ceil(x),
            Un::Cos => libm::cos(x),
            Un::Cosh => libm::cosh(x),
            Un::Exp => libm::exp(x),
            Un::Floor => libm::floor(x),
            Un::Ln => libm::log(x),
            Un::Log10 => libm::log10(x),
            Un::Log1p => libm::log1p(x),
            Un::Round => libm::round(x),
            Un::Sin => libm::sin(x),
            Un::Sinh => libm::sinh(x),
            Un::Sqrt => libm::sqrt(x),
            Un::Tan => libm::tan(x),
            Un::Tanh => libm::tanh(x),
        }
    }
}

impl Bin {
    #[inline]
    fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Bin::Add => a + b,
            Bin::Sub => a - b,
            Bin::Mul => a * b,
            Bin::Div => a / b,
            // C's fmod: the sign of the dividend (Rust's `%` on f64).
            Bin::Rem => a % b,
            Bin::Pow => libm::pow(a, b),
            Bin::And => keep_nan(a, b, |a, b| truth(a != 0.0 && b != 0.0)),
            Bin::Or => keep_nan(a, b, |a, b| truth(a != 0.0 || b != 0.0)),
            Bin::Min => keep_nan(a, b, f64::min),
            Bin::Max => keep_nan(a, b, f64::max),
            Bin::Atan2 => libm::atan2(a, b),
            Bin::Gt => keep_nan(a, b, |a, b| truth(a > b)),
            Bin::Ge => keep_nan(a, b, |a, b| truth(a >= b)),
            Bin::Eq => keep_nan(a, b, |a, b| truth(a == b)),
            Bin::Neq => keep_nan(a, b, |a, b| truth(a != b)),
            Bin::Le => keep_nan(a, b, |a, b| truth(a <= b)),
            Bin::Lt => keep_nan(a, b, |a, b| truth(a < b)),
        }
    }
}

/// What a function name stands for.
#[derive(Debug, Clone, Copy)]
pub(crate) enum FunctionKind {
    Constant(f64),
    Unary(Un),
    Binary(Bin),
}

/// fuzzylite's functions (pyfuzzylite 8's `FunctionFactory`), by name.
pub(crate) const FUNCTIONS: &[(&str, FunctionKind)] = {
    use FunctionKind::{Binary as B, Constant as C, Unary as U};
    &[
        ("pi", C(core::f64::consts::PI)),
        ("abs", U(Un::Abs)),
        ("fabs", U(Un::Abs)),
        ("acos", U(Un::Acos)),
        ("acosh", U(Un::Acosh)),
        ("asin", U(Un::Asin)),
        ("asinh", U(Un::Asinh)),
        ("atan", U(Un::Atan)),
        ("atanh", U(Un::Atanh)),
        ("ceil", U(Un::Ceil)),
        ("cos", U(Un::Cos)),
        ("cosh", U(Un::Cosh)),
        ("exp", U(Un::Exp)),
        ("floor", U(Un::Floor)),
        ("log", U(Un::Ln)),
        ("log10", U(Un::Log10)),
        ("log1p", U(Un::Log1p)),
        ("round", U(Un::Round)),
        ("sin", U(Un::Sin)),
        ("sinh", U(Un::Sinh)),
        ("sqrt", U(Un::Sqrt)),
        ("tan", U(Un::Tan)),
        ("tanh", U(Un::Tanh)),
        ("min", B(Bin::Min)),
        ("max", B(Bin::Max)),
        ("pow", B(Bin::Pow)),
        ("atan2", B(Bin::Atan2)),
        ("fmod", B(Bin::Rem)),
        ("gt", B(Bin::Gt)),
        ("ge", B(Bin::Ge)),
        ("eq", B(Bin::Eq)),
        ("neq", B(Bin::Neq)),
        ("le", B(Bin::Le)),
        ("lt", B(Bin::Lt)),
    ]
};

/// The known function closest to `name`, if one is close.
fn suggest_function(name: &str) -> Option<&'static str> {
    let s = crate::suggest::suggest(name, FUNCTIONS.iter().map(|(n, _)| *n));
    let s = s.0?;
    FUNCTIONS.iter().map(|(n, _)| *n).find(|n| *n == s)
}

/// The token a formula error points at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum FoundToken {
    /// The end of the text.
    End,
    /// An operator or punctuation character.
    Char(char),
    /// A name.
    Name,
    /// A number.
    Number,
}

impl fmt::Display for FoundToken {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FoundToken::End => f.write_str("the end"),
            FoundToken::Char(c) => write!(f, "`{c}`"),
            FoundToken::Name => f.write_str("a name"),
            FoundToken::Number => f.write_str("a number"),
        }
    }
}

pub(crate) use FoundToken as Found;

/// What is wrong with a formula's text ([`ShapeError::Formula`] gives the column).
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum FormulaProblem {
    /// Nothing but spaces.
    #[error("the formula is empty")]
    Empty,
    /// Longer than the limit, in characters.
    #[error("longer than {max} characters")]
    TooLong {
        /// The limit.
        max: usize,
    },
    /// Nested deeper than the limit (parentheses, arguments, signs, `^` chains).
    #[error("nested deeper than {max} levels")]
    TooDeep {
        /// The limit.
        max: usize,
    },
    /// A character that no token starts with.
    #[error("unexpected character `{0}`")]
    Character(char),
    /// A number that is not finite (`1e999`).
    #[error("number out of range (it must be finite)")]
    Number,
    /// A token where the grammar wants another.
    #[error("expected {expected}, found {found}")]
    Expected {
        /// What the grammar allows here.
        expected: &'static str,
        /// What is there.
        found: FoundToken,
    },
    /// A variable other than `x` in a membership function's formula
    /// ([`FormulaShape`](super::FormulaShape)).
    #[error("a membership function's formula names only `x`")]
    NotX,
    /// A call of a name that is not a function.
    #[error("unknown function{}", match .suggestion { Some(s) => alloc::format!(" (did you mean `{s}`?)"), None => String::new() })]
    UnknownFunction {
        /// The closest function name, if one is close.
        suggestion: Option<&'static str>,
    },
    /// A function called with the wrong number of arguments.
    #[error("`{function}` takes {expected} argument(s) (got {got})")]
    Arity {
        /// The function.
        function: &'static str,
        /// How many it takes.
        expected: usize,
        /// How many were given (counting stops at the first extra one).
        got: usize,
    },
}

/// A Takagi–Sugeno value written as a formula over the input variables (fuzzylite's
/// `Function` term): `2*p - q + 1`.
///
/// Operators, tightest first (`^` groups to the right, the others to the left):
///
/// | operators | meaning |
/// |---|---|
/// | `!a`, `~a` | not (1 if a = 0, else 0), negation (fuzzylite binds both tighter than `^`: `~2^2` = 4) |
/// | `a ^ b`, `a ** b` | power (`2^3^2` = 2⁹; `2^-1` = 0.5) |
/// | `-a`, `+a`, `.-a`, `.+a` | sign (`-2^2` = −4) |
/// | `a * b`, `a / b`, `a % b` | product, quotient, remainder with the sign of `a` (C `fmod`) |
/// | `a + b`, `a - b` | sum, difference |
/// | `a and b` | 1 if both ≠ 0, else 0 |
/// | `a or b` | 1 if either ≠ 0, else 0 |
///
/// Functions (fuzzylite's, C `<math.h>` semantics): `abs`/`fabs`, `acos`, `acosh`, `asin`,
/// `asinh`, `atan`, `atanh`, `ceil`, `cos`, `cosh`, `exp`, `floor`, `log` (natural),
/// `log10`, `log1p`, `round` (half away from zero), `sin`, `sinh`, `sqrt`, `tan`, `tanh`;
/// `min`, `max`, `pow`, `atan2(y, x)`, `fmod`; comparisons `gt`, `ge`, `eq`, `neq`, `le`,
/// `lt` (1 or 0). The constant `pi` (also `pi()`). Numbers are decimal (`.5`, `2.`,
/// `1e-3`). Comparisons, logic, `min` and `max` return NaN for a NaN operand.
///
/// Every other name is a variable: an engine binds it to the input of that name when it
/// is built (an unknown name is [`SpecError::FormulaName`](crate::SpecError::FormulaName)).
/// The text is kept as written and is what files hold. At most 4096 characters and 32
/// levels of nesting; evaluation allocates nothing.
///
/// # Examples
///
/// ```
/// use fuzzy::term::Formula;
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let f = Formula::new("2*p - q + 1")?;
/// assert_eq!(f.names().collect::<Vec<_>>(), ["p", "q"]);
/// // Values in the order of `names`: 2·3 − 4 + 1.
/// assert_eq!(f.value(&[3.0, 4.0]), 3.0);
/// assert_eq!(Formula::new("-2^2")?.value(&[]), -4.0);
/// let e = Formula::new("2 * (p + 1").unwrap_err();
/// assert_eq!(e.to_string(), "Formula: column 11: expected `)`, found the end");
/// # Ok(()) }
/// ```
#[derive(Clone, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Formula {
    source: String,
    /// Names in order of first use, each with the column of that use.
    names: Vec<(String, usize)>,
    ops: Vec<Op>,
}

impl Formula {
    /// The name in files and messages.
    pub const NAME: &'static str = "Formula";

    /// Parses `text`.
    ///
    /// # Errors
    ///
    /// [`ShapeError::Formula`] with the 1-based character column and the
    /// [`FormulaProblem`].
    pub fn new(text: impl Into<String>) -> Result<Self, ShapeError> {
        let source = text.into();
        let error = |column, problem| ShapeError::Formula { column, problem };
        if source.chars().nth(MAX_CHARS).is_some() {
            return Err(error(
                MAX_CHARS + 1,
                FormulaProblem::TooLong { max: MAX_CHARS },
            ));
        }
        if source.trim().is_empty() {
            return Err(error(1, FormulaProblem::Empty));
        }
        let parsed = parse::parse(&source).map_err(|(c, p)| error(c, p))?;
        Ok(Formula {
            source,
            names: parsed.names,
            ops: parsed.ops,
        })
    }

    /// The text as written.
    #[must_use]
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The variable names, in order of first use.
    pub fn names(&self) -> impl Iterator<Item = &str> + '_ {
        self.names.iter().map(|(n, _)| n.as_str())
    }

    /// The value with `values[i]` for the i-th of [`names`](Self::names) (NaN for a
    /// missing one). An engine binds the names to its inputs instead.
    #[must_use]
    pub fn value(&self, values: &[f64]) -> f64 {
        run(&self.ops, |i| values.get(i).copied().unwrap_or(f64::NAN))
    }

    /// The program with each name replaced by the index of the input of that name, or the
    /// first name (with its column) that is not an input.
    pub(crate) fn bind<'a>(&'a self, inputs: &[&str]) -> Result<Program, (&'a str, usize)> {
        let mut slots = Vec::with_capacity(self.names.len());
        for (name, col) in &self.names {
            match inputs.iter().position(|i| i == name) {
                Some(k) => slots.push(k),
                None => return Err((name, *col)),
            }
        }
        let ops = self
            .ops
            .iter()
            .map(|op| match *op {
                Op::Var(i) => Op::Var(slots.get(i).copied().unwrap_or(usize::MAX)),
                op => op,
            })
            .collect();
        Ok(Program { ops })
    }
}

/// A formula bound to an engine's inputs.
#[derive(Debug, Clone)]
pub(crate) struct Program {
    ops: Vec<Op>,
}

impl Program {
    /// The value at the engine's input values.
    #[inline]
    pub(crate) fn value(&self, inputs: &[f64]) -> f64 {
        run(&self.ops, |i| inputs.get(i).copied().unwrap_or(f64::NAN))
    }
}

/// Runs a program built by the parser (whose stack never exceeds [`STACK`]).
#[inline]
fn run(ops: &[Op], var: impl Fn(usize) -> f64) -> f64 {
    let mut stack = [0.0_f64; STACK];
    let mut sp = 0;
    for op in ops {
        match *op {
            Op::Num(v) => {
                stack[sp] = v;
                sp += 1;
            }
            Op::Var(i) => {
                stack[sp] = var(i);
                sp += 1;
            }
            Op::Un(u) => stack[sp - 1] = u.apply(stack[sp - 1]),
            Op::Bin(b) => {
                sp -= 1;
                stack[sp - 1] = b.apply(stack[sp - 1], stack[sp]);
            }
        }
    }
    stack[0]
}

impl fmt::Debug for Formula {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_tuple("Formula").field(&self.source).finish()
    }
}

impl fmt::Display for Formula {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.source)
    }
}

/// Two formulas are equal when their texts are.
impl PartialEq for Formula {
    fn eq(&self, other: &Self) -> bool {
        self.source == other.source
    }
}

impl TryFrom<String> for Formula {
    type Error = ShapeError;
    fn try_from(s: String) -> Result<Self, ShapeError> {
        Formula::new(s)
    }
}

impl From<Formula> for String {
    fn from(f: Formula) -> String {
        f.source
    }
}

impl core::str::FromStr for Formula {
    type Err = ShapeError;
    fn from_str(s: &str) -> Result<Self, ShapeError> {
        Formula::new(s.to_string())
    }
}

#[cfg(test)]
mod tests;
