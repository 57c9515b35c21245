//! [`Spike`].

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::{finite, positive};
use super::integral::{Piece, Pieces, Span, emit};
use super::registry::{Compat, Foreign};

/// A spike: a sharp exponential peak at `center`.
///
/// μ(x) = h · exp(−|10 (x − c) / w|), with c = `center`, w = `width`.
///
/// Same definition as fuzzylite's `Spike`.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{MembershipFunction, Spike};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let s = Spike::new(0.0, 10.0)?;
/// assert_eq!(s.membership(0.0), 1.0);
/// assert_eq!(s.membership(-1.0), (-1.0_f64).exp());
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawSpike")]
pub struct Spike {
    center: f64,
    width: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(
    Spike,
    "Spike",
    RawSpike {
        center: f64,
        width: f64
    }
);

impl Spike {
    /// A spike at `center` whose degree falls to e⁻¹ at `center ± width / 10`, height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::NotFinite`] if `center` is NaN or infinite, and
    /// [`ShapeError::NotPositive`] unless `width` is positive and finite.
    pub fn new(center: f64, width: f64) -> Result<Self, ShapeError> {
        finite(Self::NAME, "center", center)?;
        positive(Self::NAME, "width", width)?;
        Ok(Self {
            center,
            width,
            height: 1.0,
        })
    }

    /// The peak (degree 1).
    #[must_use]
    pub fn center(&self) -> f64 {
        self.center
    }

    /// The width w: the degree is e⁻¹ at c ± w/10.
    #[must_use]
    pub fn width(&self) -> f64 {
        self.width
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        // 10·d first, then / w: 10 / w could overflow to inf for a tiny w, and inf · 0 is NaN.
        crate::math::exp(-(10.0 * (x - self.center) / self.width).abs())
    }
}

impl Pieces for Spike {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        let (h, c, k) = (self.height, self.center, 10.0 / self.width);
        emit(sink, f64::NEG_INFINITY, c, Piece::Exp { h, x0: c, k });
        emit(sink, c, f64::INFINITY, Piece::Exp { h, x0: c, k: -k });
    }
}

impl Compat for Spike {
    const MATLAB: &'static [Foreign] = &[];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Spike", &["center", "width"])];
    const EXAMPLE: &'static [f64] = &[0.5, 0.2];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::exp;
    use crate::term::MembershipFunction;

    #[test]
    fn hand_computed_points() {
        let s = Spike::new(1.0, 5.0).unwrap();
        assert_eq!(s.membership(1.0), 1.0);
        // |10 · (2 − 1) / 5| = 2
        assert_eq!(s.membership(2.0), exp(-2.0));
        assert_eq!(s.membership(0.0), exp(-2.0));
        assert_eq!(s.membership(f64::INFINITY), 0.0);
        assert_eq!(s.membership(f64::NEG_INFINITY), 0.0);
        assert!(s.membership(f64::NAN).is_nan());
        let tiny = Spike::new(0.0, 1e-310).unwrap();
        assert_eq!(tiny.membership(0.0), 1.0);
    }

    #[test]
    fn rejected_parameters() {
        use ShapeError as E;
        assert!(matches!(
            Spike::new(f64::NAN, 1.0),
            Err(E::NotFinite {
                param: "center",
                ..
            })
        ));
        assert!(matches!(
            Spike::new(0.0, 0.0),
            Err(E::NotPositive { param: "width", .. })
        ));
        assert!(matches!(
            Spike::new(0.0, -1.0),
            Err(E::NotPositive { param: "width", .. })
        ));
        assert!(matches!(
            Spike::new(0.0, f64::INFINITY),
            Err(E::NotPositive { .. })
        ));
    }
}
