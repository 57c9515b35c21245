//! [`Triangle`] (`trimf`).

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::{finite, le, lt, span};
use super::integral::{Pieces, Span, constant, emit, line};
use super::registry::{Compat, Foreign};

/// A triangle: 0 at `a`, rising linearly to 1 at `b`, falling linearly to 0 at `c`.
///
/// μ(x) = h · (x − a)/(b − a) for a ≤ x < b, h at x = b, h · (c − x)/(c − b) for
/// b < x ≤ c, and 0 outside \[a, c\]. `a = b` or `b = c` give a shoulder (a right
/// triangle), with degree h at the vertical side.
///
/// Same definition as MATLAB's `trimf`, scikit-fuzzy's `trimf` and fuzzylite's `Triangle`.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{MembershipFunction, Triangle};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let t = Triangle::new(0.0, 1.0, 3.0)?;
/// assert_eq!(t.membership(0.5), 0.5);
/// assert_eq!(t.membership(2.0), 0.5);
/// assert_eq!(t.membership(4.0), 0.0);
/// # Ok(())
/// # }
/// ```
#[doc(alias = "trimf")]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawTriangle")]
pub struct Triangle {
    a: f64,
    b: f64,
    c: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(
    Triangle,
    "Triangle",
    RawTriangle {
        a: f64,
        b: f64,
        c: f64
    }
);

impl Triangle {
    /// A triangle with feet `a`, `c` and peak `b`, height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::NotFinite`] if a parameter is NaN or infinite,
    /// [`ShapeError::Unordered`] unless `a <= b <= c` and `a < c`, and
    /// [`ShapeError::Span`] if `c − a` overflows.
    pub fn new(a: f64, b: f64, c: f64) -> Result<Self, ShapeError> {
        let n = Self::NAME;
        finite(n, "a", a)?;
        finite(n, "b", b)?;
        finite(n, "c", c)?;
        le(n, "a <= b", a, b)?;
        le(n, "b <= c", b, c)?;
        lt(n, "a < c", a, c)?;
        span(n, "c - a", a, c)?;
        Ok(Self {
            a,
            b,
            c,
            height: 1.0,
        })
    }

    /// The left foot (degree 0).
    #[must_use]
    pub fn a(&self) -> f64 {
        self.a
    }

    /// The peak (degree 1).
    #[must_use]
    pub fn b(&self) -> f64 {
        self.b
    }

    /// The right foot (degree 0).
    #[must_use]
    pub fn c(&self) -> f64 {
        self.c
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        let Self { a, b, c, .. } = *self;
        if x == b {
            1.0
        } else if x < a || x > c {
            0.0
        } else if x < b {
            // a ≤ x < b, so a < b and 0 ≤ x − a ≤ b − a: the ratio is in [0, 1].
            (x - a) / (b - a)
        } else {
            (c - x) / (c - b)
        }
    }
}

impl Pieces for Triangle {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        let Self { a, b, c, height: h } = *self;
        emit(sink, f64::NEG_INFINITY, a, constant(0.0));
        emit(sink, a, b, line(a, 0.0, h / (b - a)));
        emit(sink, b, c, line(c, 0.0, -h / (c - b)));
        emit(sink, c, f64::INFINITY, constant(0.0));
    }
}

impl Compat for Triangle {
    const MATLAB: &'static [Foreign] = &[Foreign::new("trimf", &["a", "b", "c"])];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Triangle", &["a", "b", "c"])];
    const EXAMPLE: &'static [f64] = &[0.0, 0.5, 1.0];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::MembershipFunction;

    #[test]
    fn hand_computed_points() {
        let t = Triangle::new(-1.0, 1.0, 2.0).unwrap();
        // (0 − (−1)) / (1 − (−1)) = 1/2
        assert_eq!(t.membership(0.0), 0.5);
        // (2 − 1.5) / (2 − 1) = 1/2
        assert_eq!(t.membership(1.5), 0.5);
        assert_eq!(t.membership(1.0), 1.0);
        assert_eq!(t.membership(-1.0), 0.0);
        assert_eq!(t.membership(2.0), 0.0);
        assert_eq!(t.membership(f64::NEG_INFINITY), 0.0);
        assert_eq!(t.membership(f64::INFINITY), 0.0);
        assert!(t.membership(f64::NAN).is_nan());
        // 0.5 · (0 + 1)/2
        assert_eq!(t.with_height(0.5).unwrap().membership(0.0), 0.25);
    }

    #[test]
    fn shoulders() {
        let left = Triangle::new(0.0, 0.0, 1.0).unwrap();
        assert_eq!(left.membership(0.0), 1.0);
        // (1 − 0.25) / (1 − 0)
        assert_eq!(left.membership(0.25), 0.75);
        assert_eq!(left.membership(-0.1), 0.0);
        let right = Triangle::new(0.0, 1.0, 1.0).unwrap();
        assert_eq!(right.membership(1.0), 1.0);
        assert_eq!(right.membership(0.25), 0.25);
    }

    #[test]
    fn rejected_parameters() {
        use crate::term::error::Expect;
        use ShapeError as E;
        let nan = f64::NAN;
        let cases: [(f64, f64, f64, Expect); 7] = [
            (nan, 0.0, 1.0, |e| {
                matches!(e, E::NotFinite { param: "a", .. })
            }),
            (0.0, f64::INFINITY, 1.0, |e| {
                matches!(e, E::NotFinite { param: "b", .. })
            }),
            (0.0, 0.5, f64::NEG_INFINITY, |e| {
                matches!(e, E::NotFinite { param: "c", .. })
            }),
            (1.0, 0.0, 2.0, |e| {
                matches!(e, E::Unordered { rule: "a <= b", .. })
            }),
            (0.0, 2.0, 1.0, |e| {
                matches!(e, E::Unordered { rule: "b <= c", .. })
            }),
            (1.0, 1.0, 1.0, |e| {
                matches!(e, E::Unordered { rule: "a < c", .. })
            }),
            (-1e308, 0.0, 1e308, |e| matches!(e, E::Span { .. })),
        ];
        for (a, b, c, is_expected) in cases {
            let e = Triangle::new(a, b, c).unwrap_err();
            assert!(is_expected(&e), "({a}, {b}, {c}) gave {e:?}");
        }
        let t = Triangle::new(0.0, 1.0, 2.0).unwrap();
        for h in [0.0, -0.5, 1.5, nan] {
            assert!(matches!(
                t.with_height(h),
                Err(E::Height {
                    shape: "Triangle",
                    ..
                })
            ));
        }
    }
}
