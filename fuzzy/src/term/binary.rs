//! [`Binary`].

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::finite;
use super::integral::{Pieces, Span, constant, emit};
use super::registry::{Compat, Foreign};

/// A crisp edge: 1 from `start` (inclusive) towards `direction`, 0 on the other side.
///
/// μ(x) = h for x ≥ s if d > s, h for x ≤ s if d < s, else 0; with s = `start` and
/// d = `direction` (a point, usually `inf` or `-inf`, on the side that belongs to the set).
///
/// Same definition as fuzzylite's `Binary`. It is discontinuous at `start`.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{Binary, MembershipFunction};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let positive = Binary::new(0.0, f64::INFINITY)?;
/// assert_eq!(positive.membership(0.0), 1.0);
/// assert_eq!(positive.membership(-0.1), 0.0);
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawBinary")]
pub struct Binary {
    start: f64,
    direction: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(
    Binary,
    "Binary",
    RawBinary {
        start: f64,
        direction: f64
    }
);

impl Binary {
    /// An edge at `start`, with degree 1 on the side where `direction` lies, height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::NotFinite`] if `start` is NaN or infinite or `direction` is NaN, and
    /// [`ShapeError::Equal`] if `direction == start` (no side is chosen).
    pub fn new(start: f64, direction: f64) -> Result<Self, ShapeError> {
        let n = Self::NAME;
        finite(n, "start", start)?;
        if direction.is_nan() {
            return Err(ShapeError::NotFinite {
                shape: n,
                param: "direction",
                value: direction,
            });
        }
        if direction == start {
            return Err(ShapeError::Equal {
                shape: n,
                first: "start",
                second: "direction",
                value: start,
            });
        }
        Ok(Self {
            start,
            direction,
            height: 1.0,
        })
    }

    /// The edge (it belongs to the set).
    #[must_use]
    pub fn start(&self) -> f64 {
        self.start
    }

    /// A point on the side of `start` that belongs to the set.
    #[must_use]
    pub fn direction(&self) -> f64 {
        self.direction
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        let inside = if self.direction > self.start {
            x >= self.start
        } else {
            x <= self.start
        };
        if inside { 1.0 } else { 0.0 }
    }
}

impl Pieces for Binary {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        let (h, s) = (self.height, self.start);
        let (left, right) = if self.direction > s {
            (0.0, h)
        } else {
            (h, 0.0)
        };
        emit(sink, f64::NEG_INFINITY, s, constant(left));
        emit(sink, s, f64::INFINITY, constant(right));
    }
}

impl Compat for Binary {
    const MATLAB: &'static [Foreign] = &[];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Binary", &["start", "direction"])];
    const EXAMPLE: &'static [f64] = &[0.5, 1.0];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::MembershipFunction;

    #[test]
    fn hand_computed_points() {
        let up = Binary::new(1.0, 2.0).unwrap();
        assert_eq!(up.membership(1.0), 1.0);
        assert_eq!(up.membership(0.999), 0.0);
        assert_eq!(up.membership(f64::INFINITY), 1.0);
        assert_eq!(up.membership(f64::NEG_INFINITY), 0.0);
        let down = Binary::new(1.0, f64::NEG_INFINITY).unwrap();
        assert_eq!(down.membership(1.0), 1.0);
        assert_eq!(down.membership(1.001), 0.0);
        assert_eq!(down.membership(f64::NEG_INFINITY), 1.0);
        assert!(down.membership(f64::NAN).is_nan());
        assert_eq!(down.with_height(0.5).unwrap().membership(0.0), 0.5);
    }

    #[test]
    fn rejected_parameters() {
        use ShapeError as E;
        assert!(matches!(
            Binary::new(f64::INFINITY, 1.0),
            Err(E::NotFinite { param: "start", .. })
        ));
        assert!(matches!(
            Binary::new(0.0, f64::NAN),
            Err(E::NotFinite {
                param: "direction",
                ..
            })
        ));
        assert!(matches!(
            Binary::new(0.0, 0.0),
            Err(E::Equal {
                second: "direction",
                ..
            })
        ));
    }
}
