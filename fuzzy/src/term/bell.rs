//! [`Bell`] (`gbellmf`).

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::{finite, positive};
use super::integral::{Piece, Pieces, Span, emit};
use super::registry::{Compat, Foreign};

/// A generalized bell: flat near `center`, with sides whose steepness `slope` sets.
///
/// μ(x) = h / (1 + |(x − c)/a|^(2b)), with c = `center`, a = `width` (the half-width at
/// degree ½: μ(c ± a) = h/2) and b = `slope`.
///
/// Same definition as MATLAB's `gbellmf` (parameters `[a b c]`), scikit-fuzzy's `gbellmf`
/// and fuzzylite's `Bell`.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{Bell, MembershipFunction};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let b = Bell::new(0.0, 2.0, 3.0)?;
/// assert_eq!(b.membership(0.0), 1.0);
/// assert_eq!(b.membership(2.0), 0.5);
/// # Ok(())
/// # }
/// ```
#[doc(alias = "gbellmf")]
#[doc(alias = "generalized bell")]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawBell")]
pub struct Bell {
    center: f64,
    width: f64,
    slope: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(
    Bell,
    "Bell",
    RawBell {
        center: f64,
        width: f64,
        slope: f64
    }
);

impl Bell {
    /// A bell centred on `center`, with half-width `width` and side steepness `slope`,
    /// height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::NotFinite`] if `center` is NaN or infinite, and
    /// [`ShapeError::NotPositive`] unless `width` and `slope` are positive and finite.
    pub fn new(center: f64, width: f64, slope: f64) -> Result<Self, ShapeError> {
        finite(Self::NAME, "center", center)?;
        positive(Self::NAME, "width", width)?;
        positive(Self::NAME, "slope", slope)?;
        Ok(Self {
            center,
            width,
            slope,
            height: 1.0,
        })
    }

    /// The centre c (degree 1).
    #[must_use]
    pub fn center(&self) -> f64 {
        self.center
    }

    /// The half-width a: the degree is ½ at c ± a.
    #[must_use]
    pub fn width(&self) -> f64 {
        self.width
    }

    /// The exponent b: larger is steeper sides and a flatter top.
    #[must_use]
    pub fn slope(&self) -> f64 {
        self.slope
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        let u = ((x - self.center) / self.width).abs();
        1.0 / (1.0 + crate::math::powf(u, 2.0 * self.slope))
    }
}

impl Pieces for Bell {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        emit(sink, f64::NEG_INFINITY, self.center, Piece::Numeric);
        emit(sink, self.center, f64::INFINITY, Piece::Numeric);
    }
}

impl Compat for Bell {
    const MATLAB: &'static [Foreign] = &[Foreign::new("gbellmf", &["width", "slope", "center"])];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Bell", &["center", "width", "slope"])];
    const EXAMPLE: &'static [f64] = &[0.5, 0.2, 2.0];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::MembershipFunction;
    use approx::assert_relative_eq;

    #[test]
    fn hand_computed_points() {
        let b = Bell::new(1.0, 2.0, 1.5).unwrap();
        assert_eq!(b.membership(1.0), 1.0);
        // |(3 − 1)/2|^3 = 1 → 1/2
        assert_eq!(b.membership(3.0), 0.5);
        // |(5 − 1)/2|^3 = 8 → 1/9
        assert_relative_eq!(b.membership(5.0), 1.0 / 9.0, max_relative = 1e-15);
        // |(−3 − 1)/2|^3 = 8 → 1/9
        assert_relative_eq!(b.membership(-3.0), 1.0 / 9.0, max_relative = 1e-15);
        assert_eq!(b.membership(f64::INFINITY), 0.0);
        assert_eq!(b.membership(f64::NEG_INFINITY), 0.0);
        assert!(b.membership(f64::NAN).is_nan());
    }

    #[test]
    fn rejected_parameters() {
        use crate::term::error::Expect;
        use ShapeError as E;
        let cases: [([f64; 3], Expect); 5] = [
            ([f64::NAN, 1.0, 1.0], |e| {
                matches!(
                    e,
                    E::NotFinite {
                        param: "center",
                        ..
                    }
                )
            }),
            ([0.0, 0.0, 1.0], |e| {
                matches!(e, E::NotPositive { param: "width", .. })
            }),
            ([0.0, -2.0, 1.0], |e| {
                matches!(e, E::NotPositive { param: "width", .. })
            }),
            ([0.0, 1.0, 0.0], |e| {
                matches!(e, E::NotPositive { param: "slope", .. })
            }),
            ([0.0, 1.0, f64::INFINITY], |e| {
                matches!(e, E::NotPositive { param: "slope", .. })
            }),
        ];
        for ([c, a, b], is_expected) in cases {
            let e = Bell::new(c, a, b).unwrap_err();
            assert!(is_expected(&e), "({c}, {a}, {b}) gave {e:?}");
        }
    }
}
