//! [`Rectangle`].

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::{finite, lt};
use super::integral::{Pieces, Span, constant, emit};
use super::registry::{Compat, Foreign};

/// A rectangle: 1 on \[`start`, `end`\], 0 elsewhere.
///
/// μ(x) = h for start ≤ x ≤ end, else 0. Same definition as fuzzylite's `Rectangle`.
/// It is discontinuous at both edges; prefer a [`Trapezoid`](super::Trapezoid) where the
/// crisp output must be continuous in the inputs.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{MembershipFunction, Rectangle};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let r = Rectangle::new(-1.0, 1.0)?;
/// assert_eq!(r.membership(1.0), 1.0);
/// assert_eq!(r.membership(1.5), 0.0);
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawRectangle")]
pub struct Rectangle {
    start: f64,
    end: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(
    Rectangle,
    "Rectangle",
    RawRectangle {
        start: f64,
        end: f64
    }
);

impl Rectangle {
    /// A rectangle over \[`start`, `end`\], height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::NotFinite`] if a parameter is NaN or infinite, and
    /// [`ShapeError::Unordered`] unless `start < end`.
    pub fn new(start: f64, end: f64) -> Result<Self, ShapeError> {
        let n = Self::NAME;
        finite(n, "start", start)?;
        finite(n, "end", end)?;
        lt(n, "start < end", start, end)?;
        Ok(Self {
            start,
            end,
            height: 1.0,
        })
    }

    /// The left edge (inclusive).
    #[must_use]
    pub fn start(&self) -> f64 {
        self.start
    }

    /// The right edge (inclusive).
    #[must_use]
    pub fn end(&self) -> f64 {
        self.end
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        if x >= self.start && x <= self.end {
            1.0
        } else {
            0.0
        }
    }
}

impl Pieces for Rectangle {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        emit(sink, f64::NEG_INFINITY, self.start, constant(0.0));
        emit(sink, self.start, self.end, constant(self.height));
        emit(sink, self.end, f64::INFINITY, constant(0.0));
    }
}

impl Compat for Rectangle {
    const MATLAB: &'static [Foreign] = &[];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Rectangle", &["start", "end"])];
    const EXAMPLE: &'static [f64] = &[0.25, 0.75];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::MembershipFunction;

    #[test]
    fn hand_computed_points() {
        let r = Rectangle::new(0.0, 2.0).unwrap();
        assert_eq!(r.membership(0.0), 1.0);
        assert_eq!(r.membership(2.0), 1.0);
        assert_eq!(r.membership(-0.001), 0.0);
        assert_eq!(r.membership(f64::INFINITY), 0.0);
        assert!(r.membership(f64::NAN).is_nan());
        assert_eq!(r.with_height(0.3).unwrap().membership(1.0), 0.3);
    }

    #[test]
    fn rejected_parameters() {
        use ShapeError as E;
        assert!(matches!(
            Rectangle::new(f64::NAN, 1.0),
            Err(E::NotFinite { param: "start", .. })
        ));
        assert!(matches!(
            Rectangle::new(0.0, f64::INFINITY),
            Err(E::NotFinite { param: "end", .. })
        ));
        assert!(matches!(
            Rectangle::new(1.0, 1.0),
            Err(E::Unordered {
                rule: "start < end",
                ..
            })
        ));
        assert!(matches!(Rectangle::new(2.0, 1.0), Err(E::Unordered { .. })));
    }
}
