//! [`GaussianProduct`] (`gauss2mf`).

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::gaussian::tail;
use super::integral::{Piece, Pieces, Span, constant, emit};
use super::registry::{Compat, Foreign};

/// A two-sided Gaussian: 1 between the means, with a Gaussian tail on each side.
///
/// μ(x) = h · f₁(x) · f₂(x), where
/// f₁(x) = exp(−(x − c₁)² / (2σ₁²)) for x < c₁, else 1, and
/// f₂(x) = exp(−(x − c₂)² / (2σ₂²)) for x > c₂, else 1,
/// with c₁ = `mean_a`, σ₁ = `sd_a`, c₂ = `mean_b`, σ₂ = `sd_b`.
///
/// For c₁ ≤ c₂ the plateau \[c₁, c₂\] has degree h; for c₁ > c₂ the tails overlap and the
/// peak is below h, as in MATLAB. `mean_a = −∞` makes the left side flat (a left shoulder,
/// the paper's NB) and `mean_b = +∞` the right side (PB); the `sd` of an infinite side is
/// then unused and may be given as `inf`, as Erginer & Altuğ's Table 1 writes σ = ∞.
///
/// Same definition as MATLAB's `gauss2mf`, scikit-fuzzy's `gauss2mf` and fuzzylite's
/// `GaussianProduct`. See also [`Gaussian`](super::Gaussian).
///
/// # Examples
///
/// ```
/// use fuzzy::term::{GaussianProduct, MembershipFunction};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// // Erginer & Altuğ, Table 1, input set NB: c = (−∞, −0.7), σ = (∞, 0.18).
/// let nb = GaussianProduct::new(f64::NEG_INFINITY, f64::INFINITY, -0.7, 0.18)?;
/// assert_eq!(nb.membership(-5.0), 1.0);
/// assert_eq!(nb.membership(-0.7), 1.0);
/// assert!((nb.membership(-0.52) - (-0.5_f64).exp()).abs() < 1e-12);
/// # Ok(())
/// # }
/// ```
#[doc(alias = "gauss2mf")]
#[doc(alias = "two-sided Gaussian")]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawGaussianProduct")]
pub struct GaussianProduct {
    mean_a: f64,
    sd_a: f64,
    mean_b: f64,
    sd_b: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(
    GaussianProduct,
    "GaussianProduct",
    RawGaussianProduct {
        mean_a: f64,
        sd_a: f64,
        mean_b: f64,
        sd_b: f64
    }
);

impl GaussianProduct {
    /// A two-sided Gaussian with left tail (`mean_a`, `sd_a`) and right tail
    /// (`mean_b`, `sd_b`), height 1.
    ///
    /// # Errors
    ///
    /// - [`ShapeError::NotFinite`] if a mean is NaN;
    /// - [`ShapeError::WrongInfinity`] if `mean_a` is `+inf` or `mean_b` is `−inf`;
    /// - [`ShapeError::NotPositive`] unless each `sd` is positive; it must also be finite
    ///   unless its mean is infinite.
    pub fn new(mean_a: f64, sd_a: f64, mean_b: f64, sd_b: f64) -> Result<Self, ShapeError> {
        side(("mean_a", mean_a), ("sd_a", sd_a), f64::NEG_INFINITY)?;
        side(("mean_b", mean_b), ("sd_b", sd_b), f64::INFINITY)?;
        Ok(Self {
            mean_a,
            sd_a,
            mean_b,
            sd_b,
            height: 1.0,
        })
    }

    /// The left mean c₁: the left tail starts here (`−inf` for a left shoulder).
    #[must_use]
    pub fn mean_a(&self) -> f64 {
        self.mean_a
    }

    /// The left standard deviation σ₁ (unused, possibly `inf`, when `mean_a` is `−inf`).
    #[must_use]
    pub fn sd_a(&self) -> f64 {
        self.sd_a
    }

    /// The right mean c₂: the right tail starts here (`inf` for a right shoulder).
    #[must_use]
    pub fn mean_b(&self) -> f64 {
        self.mean_b
    }

    /// The right standard deviation σ₂ (unused, possibly `inf`, when `mean_b` is `inf`).
    #[must_use]
    pub fn sd_b(&self) -> f64 {
        self.sd_b
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        // An infinite mean never satisfies the strict comparison (not even for x = ±inf),
        // so `x − mean` and `d / sd` are only computed with a finite mean and sd.
        let left = if x < self.mean_a {
            tail(x - self.mean_a, self.sd_a)
        } else {
            1.0
        };
        let right = if x > self.mean_b {
            tail(x - self.mean_b, self.sd_b)
        } else {
            1.0
        };
        left * right
    }
}

/// Checks one side: a finite mean with a positive finite sd, or the shoulder infinity
/// (`allowed`) with any positive sd (including `inf`).
fn side(
    (mean_name, mean): (&'static str, f64),
    (sd_name, sd): (&'static str, f64),
    allowed: f64,
) -> Result<(), ShapeError> {
    let shape = GaussianProduct::NAME;
    if mean.is_nan() {
        return Err(ShapeError::NotFinite {
            shape,
            param: mean_name,
            value: mean,
        });
    }
    if mean.is_infinite() && mean != allowed {
        return Err(ShapeError::WrongInfinity {
            shape,
            param: mean_name,
            value: mean,
            allowed,
        });
    }
    let sd_ok = sd > 0.0 && (sd.is_finite() || mean.is_infinite());
    if sd_ok {
        Ok(())
    } else {
        Err(ShapeError::NotPositive {
            shape,
            param: sd_name,
            value: sd,
        })
    }
}

impl Pieces for GaussianProduct {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        let Self {
            mean_a: c1,
            sd_a: s1,
            mean_b: c2,
            sd_b: s2,
            height: h,
        } = *self;
        let left = Piece::Gauss { h, m: c1, s: s1 };
        let right = Piece::Gauss { h, m: c2, s: s2 };
        if c1 <= c2 {
            emit(sink, f64::NEG_INFINITY, c1, left);
            emit(sink, c1, c2, constant(h));
            emit(sink, c2, f64::INFINITY, right);
        } else {
            // Overlapping tails (both means finite): the product of two Gaussians is one,
            // 1/s² = 1/s₁² + 1/s₂², m = s²(c₁/s₁² + c₂/s₂²), scaled by
            // exp(−(c₁ − c₂)²/(2(s₁² + s₂²))).
            let (p1, p2) = (1.0 / (s1 * s1), 1.0 / (s2 * s2));
            let s = crate::math::sqrt(1.0 / (p1 + p2));
            let m = (c1 * p1 + c2 * p2) / (p1 + p2);
            let d = c1 - c2;
            let k = crate::math::exp(-0.5 * d * d / (s1 * s1 + s2 * s2));
            emit(sink, f64::NEG_INFINITY, c2, left);
            emit(sink, c2, c1, Piece::Gauss { h: h * k, m, s });
            emit(sink, c1, f64::INFINITY, right);
        }
    }
}

impl Compat for GaussianProduct {
    const MATLAB: &'static [Foreign] = &[Foreign::new(
        "gauss2mf",
        &["sd_a", "mean_a", "sd_b", "mean_b"],
    )];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new(
        "GaussianProduct",
        &["mean_a", "sd_a", "mean_b", "sd_b"],
    )];
    const EXAMPLE: &'static [f64] = &[0.25, 0.1, 0.75, 0.2];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::exp;
    use crate::term::MembershipFunction;
    use approx::assert_relative_eq;

    const INF: f64 = f64::INFINITY;

    /// MATLAB's gauss2mf, written out independently of `tail`.
    fn gauss2mf(x: f64, c1: f64, s1: f64, c2: f64, s2: f64) -> f64 {
        let f1 = if x < c1 {
            exp(-(x - c1) * (x - c1) / (2.0 * s1 * s1))
        } else {
            1.0
        };
        let f2 = if x > c2 {
            exp(-(x - c2) * (x - c2) / (2.0 * s2 * s2))
        } else {
            1.0
        };
        f1 * f2
    }

    #[test]
    fn matches_gauss2mf_for_every_ordering_of_the_means() {
        let xs = [-3.0, -1.5, -1.0, -0.2, 0.0, 0.3, 1.0, 1.7, 4.0];
        for (c1, s1, c2, s2) in [
            (-1.0, 0.5, 1.0, 0.8),
            (0.0, 0.3, 0.0, 0.6),
            (1.0, 0.5, -1.0, 0.4),
        ] {
            let g = GaussianProduct::new(c1, s1, c2, s2).unwrap();
            for x in xs {
                assert_relative_eq!(
                    g.membership(x),
                    gauss2mf(x, c1, s1, c2, s2),
                    max_relative = 1e-14
                );
            }
        }
        // c₁ > c₂: the peak is below 1. At x = 0 with c₁ = 1, c₂ = −1, σ = 0.5, 0.4:
        // exp(−1/(2·0.25)) · exp(−1/(2·0.16)) = exp(−2) · exp(−3.125)
        let g = GaussianProduct::new(1.0, 0.5, -1.0, 0.4).unwrap();
        assert_relative_eq!(
            g.membership(0.0),
            exp(-2.0) * exp(-3.125),
            max_relative = 1e-14
        );
    }

    #[test]
    fn table_1_shoulders() {
        // Erginer & Altuğ, Table 1: NB = (−∞, −0.7; ∞, 0.18), PB its mirror.
        let nb = GaussianProduct::new(-INF, INF, -0.7, 0.18).unwrap();
        let pb = GaussianProduct::new(0.7, 0.18, INF, INF).unwrap();
        for x in [-INF, -10.0, -0.7] {
            assert_eq!(nb.membership(x), 1.0);
            assert_eq!(pb.membership(-x), 1.0);
        }
        // x = −0.34: ((−0.34 + 0.7)/0.18)² / 2 = 2² / 2 = 2
        assert_relative_eq!(nb.membership(-0.34), exp(-2.0), max_relative = 1e-12);
        assert_eq!(nb.membership(INF), 0.0);
        assert_eq!(pb.membership(-INF), 0.0);
        for x in [-1.0, -0.5, -0.1, 0.0, 0.2, 0.69, 1.3] {
            assert_relative_eq!(
                nb.membership(x),
                gauss2mf(x, -INF, 1.0, -0.7, 0.18),
                max_relative = 1e-14
            );
            assert_eq!(nb.membership(x).to_bits(), pb.membership(-x).to_bits());
        }
        // Both sides flat: the whole line.
        let all = GaussianProduct::new(-INF, INF, INF, INF).unwrap();
        assert_eq!(all.membership(-INF), 1.0);
        assert_eq!(all.membership(3.0), 1.0);
        assert!(all.membership(f64::NAN).is_nan());
    }

    #[test]
    fn rejected_parameters() {
        use crate::term::error::Expect;
        use ShapeError as E;
        let nan = f64::NAN;
        let cases: [([f64; 4], Expect); 8] = [
            ([nan, 1.0, 0.0, 1.0], |e| {
                matches!(
                    e,
                    E::NotFinite {
                        param: "mean_a",
                        ..
                    }
                )
            }),
            ([0.0, 1.0, nan, 1.0], |e| {
                matches!(
                    e,
                    E::NotFinite {
                        param: "mean_b",
                        ..
                    }
                )
            }),
            ([INF, 1.0, 0.0, 1.0], |e| {
                matches!(
                    e,
                    E::WrongInfinity {
                        param: "mean_a",
                        ..
                    }
                )
            }),
            ([0.0, 1.0, -INF, 1.0], |e| {
                matches!(
                    e,
                    E::WrongInfinity {
                        param: "mean_b",
                        ..
                    }
                )
            }),
            ([0.0, 0.0, 1.0, 1.0], |e| {
                matches!(e, E::NotPositive { param: "sd_a", .. })
            }),
            ([0.0, 1.0, 1.0, -1.0], |e| {
                matches!(e, E::NotPositive { param: "sd_b", .. })
            }),
            ([0.0, INF, 1.0, 1.0], |e| {
                matches!(e, E::NotPositive { param: "sd_a", .. })
            }),
            ([-INF, nan, 1.0, 1.0], |e| {
                matches!(e, E::NotPositive { param: "sd_a", .. })
            }),
        ];
        for ([ma, sa, mb, sb], is_expected) in cases {
            let e = GaussianProduct::new(ma, sa, mb, sb).unwrap_err();
            assert!(is_expected(&e), "({ma}, {sa}, {mb}, {sb}) gave {e:?}");
        }
    }
}
