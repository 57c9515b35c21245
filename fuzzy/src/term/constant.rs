//! [`Constant`].

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::unit;
use super::integral::{Pieces, Span, constant, emit};
use super::registry::{Compat, Foreign};

/// The same degree everywhere.
///
/// μ(x) = h · v, with v = `value`. Same definition as fuzzylite's `Constant` (restricted to
/// \[0, 1\], since it is a degree here).
///
/// # Examples
///
/// ```
/// use fuzzy::term::{Constant, MembershipFunction};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let c = Constant::new(0.25)?;
/// assert_eq!(c.membership(-1e9), 0.25);
/// assert_eq!(c.membership(f64::INFINITY), 0.25);
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawConstant")]
pub struct Constant {
    value: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(Constant, "Constant", RawConstant { value: f64 });

impl Constant {
    /// The constant degree `value`, height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::OutOfUnit`] unless `value` is in \[0, 1\].
    pub fn new(value: f64) -> Result<Self, ShapeError> {
        unit(Self::NAME, "value", value)?;
        Ok(Self { value, height: 1.0 })
    }

    /// The degree, in \[0, 1\] (before the height is applied).
    #[must_use]
    pub fn value(&self) -> f64 {
        self.value
    }

    #[inline]
    fn unit(&self, _x: f64) -> f64 {
        self.value
    }
}

impl Pieces for Constant {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        emit(
            sink,
            f64::NEG_INFINITY,
            f64::INFINITY,
            constant(self.height * self.value),
        );
    }
}

impl Compat for Constant {
    const MATLAB: &'static [Foreign] = &[];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Constant", &["value"])];
    const EXAMPLE: &'static [f64] = &[0.5];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::MembershipFunction;

    #[test]
    fn hand_computed_points() {
        let c = Constant::new(0.5).unwrap();
        assert_eq!(c.membership(0.0), 0.5);
        assert_eq!(c.membership(f64::NEG_INFINITY), 0.5);
        assert!(c.membership(f64::NAN).is_nan());
        // 0.5 · 0.5
        assert_eq!(c.with_height(0.5).unwrap().membership(7.0), 0.25);
        assert_eq!(Constant::new(0.0).unwrap().membership(1.0), 0.0);
    }

    #[test]
    fn rejected_parameters() {
        use ShapeError as E;
        for v in [-0.1, 1.1, f64::NAN, f64::INFINITY] {
            assert!(
                matches!(Constant::new(v), Err(E::OutOfUnit { param: "value", .. })),
                "{v}"
            );
        }
    }
}
