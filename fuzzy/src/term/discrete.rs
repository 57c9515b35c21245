//! [`Discrete`].

use alloc::vec::Vec;

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::integral::{Pieces, Span, constant, emit, line};
use super::registry::{Compat, Foreign, Positional};

/// A piecewise-linear shape through (x, y) points, constant beyond the first and last.
///
/// μ(x) = h · (yᵢ + (yᵢ₊₁ − yᵢ)(x − xᵢ)/(xᵢ₊₁ − xᵢ)) for xᵢ ≤ x ≤ xᵢ₊₁,
/// h · y₀ for x ≤ x₀ and h · yₙ for x ≥ xₙ.
///
/// Same definition as fuzzylite's `Discrete`; scikit-fuzzy's `piecemf` is the three-point
/// case, and a MATLAB membership function sampled on a grid becomes one of these.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{Discrete, MembershipFunction};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let d = Discrete::new([(0.0, 0.0), (1.0, 1.0), (3.0, 0.5)])?;
/// assert_eq!(d.membership(0.5), 0.5);
/// assert_eq!(d.membership(2.0), 0.75);
/// assert_eq!(d.membership(10.0), 0.5);
/// # Ok(())
/// # }
/// ```
#[doc(alias = "piecemf")]
#[doc(alias = "piecewise linear")]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawDiscrete")]
pub struct Discrete {
    points: Vec<(f64, f64)>,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(Discrete, "Discrete", RawDiscrete { points: Vec<(f64, f64)> });

impl Discrete {
    /// A piecewise-linear shape through `points` (x, y), height 1.
    ///
    /// # Errors
    ///
    /// - [`ShapeError::NoPoints`] if `points` is empty;
    /// - [`ShapeError::PointNotFinite`] if an x is NaN or infinite;
    /// - [`ShapeError::Unsorted`] unless the x values strictly increase;
    /// - [`ShapeError::PointDegree`] if a y is outside \[0, 1\] (or NaN);
    /// - [`ShapeError::Span`] if the last x minus the first overflows.
    pub fn new(points: impl Into<Vec<(f64, f64)>>) -> Result<Self, ShapeError> {
        let points = points.into();
        let mut previous: Option<f64> = None;
        for (index, &(x, y)) in points.iter().enumerate() {
            if !x.is_finite() {
                return Err(ShapeError::PointNotFinite { index, x });
            }
            // Both are finite here, so `>=` is the negation of `<`.
            if let Some(p) = previous
                && p >= x
            {
                return Err(ShapeError::Unsorted {
                    index,
                    previous: p,
                    x,
                });
            }
            if !(0.0..=1.0).contains(&y) {
                return Err(ShapeError::PointDegree { index, y });
            }
            previous = Some(x);
        }
        let (Some(&(first, _)), Some(&(last, _))) = (points.first(), points.last()) else {
            return Err(ShapeError::NoPoints);
        };
        super::error::span(Self::NAME, "x_last - x_first", first, last)?;
        Ok(Self {
            points,
            height: 1.0,
        })
    }

    /// The (x, y) points, x strictly increasing, y in \[0, 1\]; never empty.
    #[must_use]
    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        let points = self.points.as_slice();
        let (Some(&(x0, y0)), Some(&(xn, yn))) = (points.first(), points.last()) else {
            return 0.0; // unreachable: `new` rejects empty point lists
        };
        if x <= x0 {
            return y0;
        }
        if x >= xn {
            return yn;
        }
        // x0 < x < xn, so 1 <= i <= n − 1: the first point right of x, and its left neighbour.
        let i = points.partition_point(|&(px, _)| px <= x);
        match (points.get(i.wrapping_sub(1)), points.get(i)) {
            (Some(&(xa, ya)), Some(&(xb, yb))) => {
                let t = (x - xa) / (xb - xa);
                // Rounding can leave the convex combination an ulp outside [0, 1].
                (ya + t * (yb - ya)).clamp(0.0, 1.0)
            }
            _ => yn,
        }
    }
}

/// Positionally, `points` is flattened: `x0, y0, x1, y1, …`, and an odd count ends with the
/// height (fuzzylite's `Discrete` reads its parameters the same way).
impl Positional for Discrete {
    const NAME: &'static str = "Discrete";
    const FIELDS: &'static [&'static str] = &["points", "height"];

    fn from_params(params: &[f64]) -> Result<Self, ShapeError> {
        let (coords, height) = match params.split_last() {
            Some((h, rest)) if params.len() % 2 == 1 => (rest, *h),
            _ => (params, 1.0),
        };
        let points: Vec<(f64, f64)> = coords
            .chunks_exact(2)
            .filter_map(|c| match *c {
                [x, y] => Some((x, y)),
                _ => None,
            })
            .collect();
        Self::new(points)?.with_height(height)
    }

    fn params(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self.points.iter().flat_map(|&(x, y)| [x, y]).collect();
        if self.height != 1.0 {
            v.push(self.height);
        }
        v
    }
}

impl Pieces for Discrete {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        let h = self.height;
        let (Some(&(x0, y0)), Some(&(xn, yn))) = (self.points.first(), self.points.last()) else {
            return;
        };
        emit(sink, f64::NEG_INFINITY, x0, constant(h * y0));
        for w in self.points.windows(2) {
            if let [(xa, ya), (xb, yb)] = *w {
                emit(sink, xa, xb, line(xa, h * ya, h * (yb - ya) / (xb - xa)));
            }
        }
        emit(sink, xn, f64::INFINITY, constant(h * yn));
    }
}

impl Compat for Discrete {
    const MATLAB: &'static [Foreign] = &[];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Discrete", &["points"])];
    const EXAMPLE: &'static [f64] = &[0.0, 0.0, 0.5, 1.0, 1.0, 0.0];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::MembershipFunction;
    use approx::assert_relative_eq;

    #[test]
    fn hand_computed_points() {
        let d = Discrete::new([(-1.0, 0.2), (1.0, 1.0), (2.0, 0.0)]).unwrap();
        // 0.2 + (1 − 0.2) · (0 + 1)/2 = 0.6
        assert_relative_eq!(d.membership(0.0), 0.6, max_relative = 1e-15);
        // 1 + (0 − 1) · 0.5/1 = 0.5
        assert_eq!(d.membership(1.5), 0.5);
        assert_eq!(d.membership(1.0), 1.0);
        assert_eq!(d.membership(-1.0), 0.2);
        assert_eq!(d.membership(-5.0), 0.2);
        assert_eq!(d.membership(f64::NEG_INFINITY), 0.2);
        assert_eq!(d.membership(f64::INFINITY), 0.0);
        assert!(d.membership(f64::NAN).is_nan());
        let one = Discrete::new([(3.0, 0.7)]).unwrap();
        assert_eq!(one.membership(-1.0), 0.7);
        assert_eq!(one.membership(3.0), 0.7);
        assert_eq!(one.membership(9.0), 0.7);
    }

    #[test]
    fn rejected_parameters() {
        use crate::term::error::Expect;
        use ShapeError as E;
        let nan = f64::NAN;
        let cases: [(Vec<(f64, f64)>, Expect); 7] = [
            (alloc::vec![], |e| matches!(e, E::NoPoints)),
            (alloc::vec![(nan, 0.0)], |e| {
                matches!(e, E::PointNotFinite { index: 0, .. })
            }),
            (alloc::vec![(0.0, 0.0), (f64::INFINITY, 0.0)], |e| {
                matches!(e, E::PointNotFinite { index: 1, .. })
            }),
            (alloc::vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)], |e| {
                matches!(e, E::Unsorted { index: 2, .. })
            }),
            (alloc::vec![(1.0, 0.0), (0.0, 0.0)], |e| {
                matches!(e, E::Unsorted { index: 1, .. })
            }),
            (alloc::vec![(0.0, 0.0), (1.0, 1.5)], |e| {
                matches!(e, E::PointDegree { index: 1, .. })
            }),
            (alloc::vec![(-1e308, 0.0), (1e308, 1.0)], |e| {
                matches!(e, E::Span { .. })
            }),
        ];
        for (points, is_expected) in cases {
            let e = Discrete::new(points.clone()).unwrap_err();
            assert!(is_expected(&e), "{points:?} gave {e:?}");
        }
        assert!(matches!(
            Discrete::new([(0.0, nan)]),
            Err(E::PointDegree { index: 0, .. })
        ));
    }
}
