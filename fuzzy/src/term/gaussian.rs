//! [`Gaussian`] (`gaussmf`).

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::{finite, positive};
use super::integral::{Piece, Pieces, Span, emit};
use super::registry::{Compat, Foreign};

/// exp(−(d/σ)²/2), the Gaussian of a distance `d` from the mean.
///
/// Squaring `d / sd` rather than dividing `d²` by `2σ²` keeps `x = mean` at exactly 1
/// even when `σ²` underflows to 0 (no 0/0), and it is odd-safe: `d` and `−d` give the
/// same bits, so mirrored sets (mean `c` at `x`, mean `−c` at `−x`) agree bit for bit.
#[inline]
pub(crate) fn tail(d: f64, sd: f64) -> f64 {
    let z = d / sd;
    crate::math::exp(-0.5 * (z * z))
}

/// A Gaussian bell centred on `mean` with standard deviation `sd`.
///
/// μ(x) = h · exp(−(x − c)² / (2σ²)), with c = `mean`, σ = `sd`.
///
/// Erginer & Altuğ, eq. (26) (the sets N, Z, P of Table 1); same definition as MATLAB's
/// `gaussmf`, scikit-fuzzy's `gaussmf` and fuzzylite's `Gaussian`. See also
/// [`GaussianProduct`](super::GaussianProduct) for shoulders.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{Gaussian, MembershipFunction};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let n = Gaussian::new(-0.275, 0.18)?; // Erginer & Altuğ, Table 1, input set N
/// assert_eq!(n.membership(-0.275), 1.0);
/// assert!((n.membership(-0.275 + 0.18) - (-0.5_f64).exp()).abs() < 1e-12);
/// # Ok(())
/// # }
/// ```
#[doc(alias = "gaussmf")]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawGaussian")]
pub struct Gaussian {
    mean: f64,
    sd: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(Gaussian, "Gaussian", RawGaussian { mean: f64, sd: f64 });

impl Gaussian {
    /// A Gaussian with centre `mean` and standard deviation `sd`, height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::NotFinite`] if `mean` is NaN or infinite, and
    /// [`ShapeError::NotPositive`] unless `sd` is positive and finite.
    pub fn new(mean: f64, sd: f64) -> Result<Self, ShapeError> {
        finite(Self::NAME, "mean", mean)?;
        positive(Self::NAME, "sd", sd)?;
        Ok(Self {
            mean,
            sd,
            height: 1.0,
        })
    }

    /// The centre c (degree 1).
    #[must_use]
    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// The standard deviation σ: degree exp(−½) ≈ 0.607 at c ± σ.
    #[must_use]
    pub fn sd(&self) -> f64 {
        self.sd
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        tail(x - self.mean, self.sd)
    }
}

impl Pieces for Gaussian {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        let piece = Piece::Gauss {
            h: self.height,
            m: self.mean,
            s: self.sd,
        };
        emit(sink, f64::NEG_INFINITY, f64::INFINITY, piece);
    }
}

impl Compat for Gaussian {
    const MATLAB: &'static [Foreign] = &[Foreign::new("gaussmf", &["sd", "mean"])];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new("Gaussian", &["mean", "sd"])];
    const EXAMPLE: &'static [f64] = &[0.5, 0.1];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::exp;
    use crate::term::MembershipFunction;
    use approx::assert_relative_eq;

    #[test]
    fn hand_computed_points() {
        let g = Gaussian::new(1.0, 2.0).unwrap();
        assert_eq!(g.membership(1.0), 1.0);
        // (3 − 1)² / (2 · 2²) = 4/8 = 0.5
        assert_relative_eq!(g.membership(3.0), exp(-0.5), max_relative = 1e-15);
        // (1 − 5)² / 8 = 2
        assert_relative_eq!(g.membership(-3.0), exp(-2.0), max_relative = 1e-15);
        assert_eq!(g.membership(f64::INFINITY), 0.0);
        assert_eq!(g.membership(f64::NEG_INFINITY), 0.0);
        assert_eq!(g.membership(1e300), 0.0);
        assert!(g.membership(f64::NAN).is_nan());
        // 0.5 · exp(−0.5)
        assert_relative_eq!(
            g.with_height(0.5).unwrap().membership(3.0),
            0.5 * exp(-0.5),
            max_relative = 1e-15
        );
    }

    #[test]
    fn tiny_sd_keeps_the_peak_at_one() {
        // σ² = 1e−320 underflows; the peak must still be 1, not 0/0 = NaN.
        let g = Gaussian::new(0.0, 1e-160).unwrap();
        assert_eq!(g.membership(0.0), 1.0);
        assert_eq!(g.membership(1e-150), 0.0);
    }

    #[test]
    fn mirrored_means_agree_bit_for_bit() {
        let p = Gaussian::new(0.55, 0.15).unwrap();
        let n = Gaussian::new(-0.55, 0.15).unwrap();
        for x in [0.0, 0.1, 0.3, 0.55, 0.77, 1.0] {
            assert_eq!(p.membership(x).to_bits(), n.membership(-x).to_bits());
        }
    }

    #[test]
    fn rejected_parameters() {
        use crate::term::error::Expect;
        use ShapeError as E;
        let cases: [(f64, f64, Expect); 6] = [
            (f64::NAN, 1.0, |e| {
                matches!(e, E::NotFinite { param: "mean", .. })
            }),
            (f64::INFINITY, 1.0, |e| {
                matches!(e, E::NotFinite { param: "mean", .. })
            }),
            (0.0, 0.0, |e| {
                matches!(e, E::NotPositive { param: "sd", .. })
            }),
            (0.0, -1.0, |e| {
                matches!(e, E::NotPositive { param: "sd", .. })
            }),
            (0.0, f64::NAN, |e| {
                matches!(e, E::NotPositive { param: "sd", .. })
            }),
            (0.0, f64::INFINITY, |e| {
                matches!(e, E::NotPositive { param: "sd", .. })
            }),
        ];
        for (mean, sd, is_expected) in cases {
            let e = Gaussian::new(mean, sd).unwrap_err();
            assert!(is_expected(&e), "({mean}, {sd}) gave {e:?}");
        }
    }
}
