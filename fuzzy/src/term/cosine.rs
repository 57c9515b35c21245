//! [`Cosine`].

use core::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::{finite, positive};
use super::integral::{Piece, Pieces, Span, constant, emit};
use super::registry::{Compat, Foreign};

/// A raised cosine: one period of a cosine, centred on `center`, over `width`.
///
/// μ(x) = h · ½ (1 + cos(2π (x − c) / w)) for |x − c| ≤ w/2, else 0, with c = `center`,
/// w = `width`.
///
/// Same definition as fuzzylite's `Cosine`.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{Cosine, MembershipFunction};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let c = Cosine::new(0.0, 4.0)?;
/// assert_eq!(c.membership(0.0), 1.0);
/// assert!((c.membership(1.0) - 0.5).abs() < 1e-15);
/// assert_eq!(c.membership(3.0), 0.0);
/// # Ok(())
/// # }
/// ```
#[doc(alias = "raised cosine")]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawCosine")]
pub struct Cosine {
    center: f64,
    width: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(
    Cosine,
    "Cosine",
    RawCosine {
        center: f64,
        width: f64
    }
);

impl Cosine {
    /// A raised cosine on \[`center − width/2`, `center + width/2`\], height 1.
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

    /// The support's length: the degree is 0 from `center ± width/2` outwards.
    #[must_use]
    pub fn width(&self) -> f64 {
        self.width
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        let d = x - self.center;
        if d.abs() > 0.5 * self.width {
            0.0
        } else {
            // cos ≥ −1, so the result is in [0, 1].
            0.5 * (1.0 + crate::math::cos(2.0 * PI * d / self.width))
        }
    }
}

impl Pieces for Cosine {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        let (h, c, w) = (self.height, self.center, self.width);
        let piece = Piece::Cos { h, c, w };
        emit(sink, f64::NEG_INFINITY, c - 0.5 * w, constant(0.0));
        emit(sink, c - 0.5 * w, c, piece);
        emit(sink, c, c + 0.5 * w, piece);
        emit(sink, c + 0.5 * w, f64::INFINITY, constant(0.0));
    }
}

impl Compat for Cosine {
    const MATLAB: &'static [Foreign] = &[];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Cosine", &["center", "width"])];
    const EXAMPLE: &'static [f64] = &[0.5, 0.5];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::MembershipFunction;
    use approx::assert_abs_diff_eq;

    #[test]
    fn hand_computed_points() {
        let c = Cosine::new(1.0, 2.0).unwrap();
        assert_eq!(c.membership(1.0), 1.0);
        // ½ (1 + cos(2π · 0.5 / 2)) = ½ (1 + cos(π/2)) = ½
        assert_abs_diff_eq!(c.membership(1.5), 0.5, epsilon = 1e-15);
        assert_abs_diff_eq!(c.membership(0.5), 0.5, epsilon = 1e-15);
        // ½ (1 + cos(π)) = 0 at the edge, and 0 beyond
        assert_abs_diff_eq!(c.membership(2.0), 0.0, epsilon = 1e-15);
        assert_eq!(c.membership(2.01), 0.0);
        assert_eq!(c.membership(f64::INFINITY), 0.0);
        assert_eq!(c.membership(f64::NEG_INFINITY), 0.0);
        assert!(c.membership(f64::NAN).is_nan());
    }

    #[test]
    fn rejected_parameters() {
        use ShapeError as E;
        assert!(matches!(
            Cosine::new(f64::INFINITY, 1.0),
            Err(E::NotFinite {
                param: "center",
                ..
            })
        ));
        assert!(matches!(
            Cosine::new(0.0, 0.0),
            Err(E::NotPositive { param: "width", .. })
        ));
        assert!(matches!(
            Cosine::new(0.0, f64::NAN),
            Err(E::NotPositive { param: "width", .. })
        ));
    }
}
