//! [`FormulaShape`]: a membership function written as a formula of `x`, fuzzylite's
//! `Function` term in an input or a Mamdani output (`term: bump Function 1 - abs(x)`).

use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;

use serde::{Deserialize, Serialize};

use super::formula::{Formula, FormulaProblem, Program};
use super::integral::{Piece, Pieces, Span, emit};
use super::registry::{Compat, Foreign, Positional};
use super::{MembershipFunction, ShapeError};

/// The one variable a membership formula may name.
const X: &str = "x";

/// A membership function given by a formula of `x`: μ(x) = h · clamp(f(x), 0, 1), where a
/// NaN value of f (such as `sqrt(x)` below 0, or `x/x` at 0) is degree 0.
///
/// The formula has [`Formula`]'s grammar and functions; its only variable is `x`. This is
/// fuzzylite's `Function` term used as a membership function, with two differences listed in
/// `docs/COMPATIBILITY.md`: fuzzylite returns f(x) unclamped (a degree outside \[0, 1\]
/// or NaN reaches its norms), and it lets the formula name the engine's variables, which
/// would make a degree depend on other inputs.
///
/// The shape has no kinks that the crate can see, so exact inference integrates it by
/// adaptive Gauss–Kronrod quadrature (the `Numeric` piece of `integral`), and the sampled
/// grids sample it like any other shape. Files write it as `Formula("1 - abs(x)")` (RON,
/// in an input or a Mamdani output; in a Takagi–Sugeno output the same spelling is a
/// [`Formula`] of the inputs) and `Function 1 - abs(x)` (`.fll`); MATLAB's `.fis` has no
/// such term.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{FormulaShape, MembershipFunction};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let bump = FormulaShape::new("1 - abs(x - 0.5) / 0.25")?;
/// assert_eq!(bump.membership(0.5), 1.0);
/// assert_eq!(bump.membership(0.625), 0.5);
/// // Clamped to [0, 1]: the formula is negative here.
/// assert_eq!(bump.membership(2.0), 0.0);
/// // Only `x` is a variable.
/// assert!(FormulaShape::new("1 - abs(x - y)").is_err());
/// # Ok(()) }
/// ```
#[derive(Clone, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct FormulaShape {
    formula: Formula,
    /// The formula with `x` bound to slot 0.
    program: Program,
    height: f64,
}

impl FormulaShape {
    /// The shape's name as spelled in files and messages.
    const NAME: &'static str = "Formula";

    /// Parses `text`, a formula of `x`, height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::Formula`] with the 1-based column: the text does not parse (see
    /// [`Formula::new`]), or it names a variable other than `x`
    /// ([`FormulaProblem::NotX`]).
    pub fn new(text: impl Into<String>) -> Result<Self, ShapeError> {
        let formula = Formula::new(text)?;
        let program = formula
            .bind(&[X])
            .map_err(|(_, column)| ShapeError::Formula {
                column,
                problem: FormulaProblem::NotX,
            })?;
        Ok(Self {
            formula,
            program,
            height: 1.0,
        })
    }

    /// The formula, as written.
    #[must_use]
    pub fn formula(&self) -> &Formula {
        &self.formula
    }

    /// The formula's text, as written.
    #[must_use]
    pub fn source(&self) -> &str {
        self.formula.source()
    }

    /// The same shape scaled to peak at `height`: μ(x) = height · clamp(f(x), 0, 1).
    ///
    /// # Errors
    ///
    /// [`ShapeError::Height`] unless `0 < height <= 1`.
    pub fn with_height(mut self, height: f64) -> Result<Self, ShapeError> {
        self.height = super::error::height(Self::NAME, height)?;
        Ok(self)
    }

    /// The scale h in (0, 1]; 1 unless set with [`with_height`](Self::with_height).
    #[must_use]
    pub fn height(&self) -> f64 {
        self.height
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        let v = self.program.value(core::slice::from_ref(&x));
        // `clamp` keeps a NaN; a formula that has no value at x gives no membership.
        if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
    }
}

impl MembershipFunction for FormulaShape {
    #[inline]
    fn membership(&self, x: f64) -> f64 {
        if x.is_nan() {
            return f64::NAN;
        }
        self.height * self.unit(x)
    }
}

/// Equal when the texts and heights are.
impl PartialEq for FormulaShape {
    fn eq(&self, other: &Self) -> bool {
        self.formula == other.formula && self.height == other.height
    }
}

impl fmt::Debug for FormulaShape {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut t = f.debug_tuple("FormulaShape");
        t.field(&self.formula.source());
        if self.height != 1.0 {
            t.field(&self.height);
        }
        t.finish()
    }
}

impl TryFrom<String> for FormulaShape {
    type Error = ShapeError;
    fn try_from(s: String) -> Result<Self, ShapeError> {
        FormulaShape::new(s)
    }
}

/// The text. A height h below 1 is written into the text as `min(h, h * (text))`, which
/// reads back (at height 1) as the same degree for every x, bit for bit: h · clamp(f, 0, 1).
/// (The wrapper adds 14 or more characters and two levels of nesting, so a text within that
/// of the limits of [`Formula::new`] is refused when it is read back, never changed.)
impl From<FormulaShape> for String {
    fn from(f: FormulaShape) -> String {
        if f.height == 1.0 {
            String::from(f.formula.source())
        } else {
            alloc::format!(
                "min({:?}, {:?} * ({}))",
                f.height,
                f.height,
                f.formula.source()
            )
        }
    }
}

/// A formula has no numeric parameters: [`ShapeInfo::build`](super::ShapeInfo::build)
/// refuses it, and its text is [`FormulaShape::source`].
impl Positional for FormulaShape {
    const NAME: &'static str = "Formula";
    const FIELDS: &'static [&'static str] = &["formula", "height"];

    fn from_params(_: &[f64]) -> Result<Self, ShapeError> {
        Err(ShapeError::NotPositional { shape: Self::NAME })
    }

    fn params(&self) -> Vec<f64> {
        Vec::new()
    }
}

impl Pieces for FormulaShape {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        emit(sink, f64::NEG_INFINITY, f64::INFINITY, Piece::Numeric);
    }
}

impl Compat for FormulaShape {
    const MATLAB: &'static [Foreign] = &[];
    /// fuzzylite's `Function` holds text, not numbers: the `.fll` reader and writer
    /// handle it themselves rather than through the registry's positional mapping.
    const FUZZYLITE: &'static [Foreign] = &[];
    const EXAMPLE: &'static [f64] = &[];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_points() {
        let f = FormulaShape::new("1 - abs(x - 1) / 2").unwrap();
        assert_eq!(f.membership(1.0), 1.0);
        // 1 − 1/2
        assert_eq!(f.membership(2.0), 0.5);
        assert_eq!(f.membership(0.0), 0.5);
        // negative, clamped
        assert_eq!(f.membership(9.0), 0.0);
        assert_eq!(f.membership(f64::INFINITY), 0.0);
        assert!(f.membership(f64::NAN).is_nan());
        // above 1, clamped
        let g = FormulaShape::new("2*x").unwrap();
        assert_eq!(g.membership(0.25), 0.5);
        assert_eq!(g.membership(3.0), 1.0);
        // no value: degree 0
        let s = FormulaShape::new("sqrt(x)").unwrap();
        assert_eq!(s.membership(-1.0), 0.0);
        assert_eq!(s.membership(0.25), 0.5);
        // a constant formula names no variable
        assert_eq!(FormulaShape::new("0.25").unwrap().membership(7.0), 0.25);
        let h = g.with_height(0.5).unwrap();
        assert_eq!(h.membership(3.0), 0.5);
    }

    #[test]
    fn only_x_is_a_variable() {
        let e = FormulaShape::new("x + 2*speed").unwrap_err();
        assert_eq!(
            e,
            ShapeError::Formula {
                column: 7,
                problem: FormulaProblem::NotX
            }
        );
        assert!(alloc::format!("{e}").contains("only `x`"), "{e}");
        assert!(matches!(
            FormulaShape::new("1 - (x"),
            Err(ShapeError::Formula { column: 7, .. })
        ));
        assert!(matches!(
            FormulaShape::from_params(&[1.0]),
            Err(ShapeError::NotPositional { shape: "Formula" })
        ));
    }
}
