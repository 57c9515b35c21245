//! Maximum-based defuzzifiers: mean, smallest and largest of maximum.

use super::kind::Registered;
use super::{Defuzzifier, Grid, Profile};

/// The largest sample, in eight independent lanes (a single chain is latency-bound).
/// `if v > m` rather than `f64::max`: it compiles to a plain `maxpd` (and lets the loop
/// vectorise); a NaN sample never compares greater, so NaN never wins, as with `f64::max`.
#[inline]
fn max_of(s: &[f64]) -> f64 {
    #[inline(always)]
    fn mx(m: f64, v: f64) -> f64 {
        if v > m { v } else { m }
    }
    let mut lane = [f64::NEG_INFINITY; 8];
    let mut chunks = s.chunks_exact(8);
    for c in &mut chunks {
        for (l, v) in lane.iter_mut().zip(c) {
            *l = mx(*l, *v);
        }
    }
    let m = lane.iter().fold(f64::NEG_INFINITY, |m, v| mx(m, *v));
    chunks.remainder().iter().fold(m, |m, v| mx(m, *v))
}

/// The samples used and their maximum, or `None` for an empty (all-zero) or non-finite set.
#[inline]
fn peak<'s>(grid: &Grid, samples: &'s [f64]) -> Option<(&'s [f64], f64)> {
    let s = samples.get(..grid.len()).unwrap_or(samples);
    let top = max_of(s);
    (top > 0.0 && top.is_finite()).then_some((s, top))
}

/// Mean of maximum: the mean of every x_i whose sample equals the maximum degree.
///
/// x* = (1/|M|)·Σ_{i∈M} x_i with M = { i : μ_i = max_j μ_j }. This is MATLAB's
/// `defuzz(x, mf, 'mom')`. fuzzylite's `MeanOfMaximum` averages only the smallest and the
/// largest maximiser, (x_min + x_max)/2; the two agree when the maximisers form one
/// contiguous plateau (and differ when the maximum is reached in separate places).
///
/// `None` when all samples are zero. Exactly odd under mirroring on a symmetric universe: the
/// sum of positions is accumulated in integer index units, which is exact in any order.
///
/// # Examples
///
/// ```
/// use fuzzy::defuzz::{Defuzzifier, Grid, MeanOfMaximum, Placement, Sampling};
/// # fn main() -> Result<(), fuzzy::defuzz::GridError> {
/// let grid = Grid::new(0.0, 4.0, Sampling::new(5, Placement::Endpoints))?;
/// let mom = MeanOfMaximum.defuzzify(&grid, &[0.2, 1.0, 1.0, 0.5, 1.0]);
/// assert!(mom.is_some_and(|x| (x - 7.0 / 3.0).abs() < 1e-12)); // mean of 1, 2 and 4
/// assert_eq!(MeanOfMaximum.defuzzify(&grid, &[0.0; 5]), None);
/// # Ok(())
/// # }
/// ```
#[doc(alias = "mom")]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct MeanOfMaximum;

impl Defuzzifier for MeanOfMaximum {
    fn supports_exact(&self) -> bool {
        true
    }
    fn defuzzify_exact(&self, set: &super::ExactSet<'_>) -> Option<f64> {
        set.mean_of_maximum()
    }
    fn defuzzify(&self, grid: &Grid, samples: &[f64]) -> Option<f64> {
        let (s, top) = peak(grid, samples)?;
        let m = s.len() as i64;
        // Index units: sample i at k_i = 2i − (m − 1). Integer sums: exact, so mirrored samples
        // give exactly the negated sum, and no branch in the loop.
        let (mut sum_k, mut count) = (0i64, 0i64);
        let mut k = 1 - m;
        for v in s {
            let hit = i64::from(*v == top);
            sum_k += hit * k;
            count += hit;
            k += 2;
        }
        if count == 0 {
            return None;
        }
        Some(grid.position(s.len(), sum_k as f64 / count as f64))
    }
}

/// Smallest of maximum: the smallest x_i whose sample equals the maximum degree.
///
/// x* = min { x_i : μ_i = max_j μ_j }, fuzzylite's `SmallestOfMaximum`. MATLAB's
/// `defuzz(x, mf, 'som')` picks the maximiser of smallest *absolute* value instead; the two
/// agree when all maximisers are ≥ 0. The mirror image of [`LargestOfMaximum`]:
/// SOM(mirror(s)) = −LOM(s) on a symmetric universe.
///
/// # Examples
///
/// ```
/// use fuzzy::defuzz::{Defuzzifier, Grid, Placement, Sampling, SmallestOfMaximum};
/// # fn main() -> Result<(), fuzzy::defuzz::GridError> {
/// let grid = Grid::new(0.0, 4.0, Sampling::new(5, Placement::Endpoints))?;
/// assert_eq!(SmallestOfMaximum.defuzzify(&grid, &[0.2, 1.0, 1.0, 0.5, 1.0]), Some(1.0));
/// # Ok(())
/// # }
/// ```
#[doc(alias = "som")]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct SmallestOfMaximum;

impl Defuzzifier for SmallestOfMaximum {
    fn supports_exact(&self) -> bool {
        true
    }
    fn defuzzify_exact(&self, set: &super::ExactSet<'_>) -> Option<f64> {
        set.smallest_of_maximum()
    }
    fn defuzzify(&self, grid: &Grid, samples: &[f64]) -> Option<f64> {
        let (s, top) = peak(grid, samples)?;
        s.iter().position(|v| *v == top).map(|i| grid.x(i))
    }
}

/// Largest of maximum: the largest x_i whose sample equals the maximum degree.
///
/// x* = max { x_i : μ_i = max_j μ_j }, fuzzylite's `LargestOfMaximum`. MATLAB's
/// `defuzz(x, mf, 'lom')` picks the maximiser of largest *absolute* value instead; the two
/// agree when all maximisers are ≥ 0.
///
/// # Examples
///
/// ```
/// use fuzzy::defuzz::{Defuzzifier, Grid, LargestOfMaximum, Placement, Sampling};
/// # fn main() -> Result<(), fuzzy::defuzz::GridError> {
/// let grid = Grid::new(0.0, 4.0, Sampling::new(5, Placement::Endpoints))?;
/// assert_eq!(LargestOfMaximum.defuzzify(&grid, &[0.2, 1.0, 1.0, 0.5, 1.0]), Some(4.0));
/// # Ok(())
/// # }
/// ```
#[doc(alias = "lom")]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct LargestOfMaximum;

impl Defuzzifier for LargestOfMaximum {
    fn supports_exact(&self) -> bool {
        true
    }
    fn defuzzify_exact(&self, set: &super::ExactSet<'_>) -> Option<f64> {
        set.largest_of_maximum()
    }
    fn defuzzify(&self, grid: &Grid, samples: &[f64]) -> Option<f64> {
        let (s, top) = peak(grid, samples)?;
        s.iter().rposition(|v| *v == top).map(|i| grid.x(i))
    }
}

/// The maximum methods are the same in every profile.
macro_rules! same_in_every_profile {
    ($($t:ident),+) => {$(
        impl Registered for $t {
            const NAME: &'static str = stringify!($t);

            fn for_profile(_: Profile) -> Self {
                $t
            }
        }
    )+};
}

same_in_every_profile!(MeanOfMaximum, SmallestOfMaximum, LargestOfMaximum);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::defuzz::{Placement, Sampling};
    use alloc::vec::Vec;

    fn g(n: usize) -> Grid {
        Grid::new(-1.0, 1.0, Sampling::new(n, Placement::Endpoints)).unwrap()
    }

    #[test]
    fn plateau() {
        let grid = g(5); // −1, −0.5, 0, 0.5, 1
        let s = [0.0, 0.7, 0.7, 0.2, 0.0];
        assert_eq!(MeanOfMaximum.defuzzify(&grid, &s), Some(-0.25));
        assert_eq!(SmallestOfMaximum.defuzzify(&grid, &s), Some(-0.5));
        assert_eq!(LargestOfMaximum.defuzzify(&grid, &s), Some(0.0));
    }

    #[test]
    fn none_for_empty_nan_and_infinite() {
        let grid = g(4);
        for s in [[0.0; 4], [f64::NAN; 4], [0.0, f64::INFINITY, 0.0, 0.0]] {
            assert_eq!(MeanOfMaximum.defuzzify(&grid, &s), None);
            assert_eq!(SmallestOfMaximum.defuzzify(&grid, &s), None);
            assert_eq!(LargestOfMaximum.defuzzify(&grid, &s), None);
        }
        assert_eq!(MeanOfMaximum.defuzzify(&grid, &[]), None);
    }

    #[test]
    fn mirror() {
        let grid = g(101);
        let mut s: Vec<f64> = (0..101).map(|i| ((i * 13 % 7) as f64) / 6.0).collect();
        s[20] = 1.5;
        s[33] = 1.5;
        let r: Vec<f64> = s.iter().rev().copied().collect();
        let a = MeanOfMaximum.defuzzify(&grid, &s).unwrap();
        let b = MeanOfMaximum.defuzzify(&grid, &r).unwrap();
        assert_eq!((a + 0.0).to_bits(), (-b + 0.0).to_bits());
        assert!(a != 0.0);
        assert_eq!(
            SmallestOfMaximum.defuzzify(&grid, &r).unwrap(),
            -LargestOfMaximum.defuzzify(&grid, &s).unwrap()
        );
    }

    #[test]
    fn max_of_lanes() {
        for n in 0..12 {
            let s: Vec<f64> = (0..n).map(|i| ((i * 5) % 7) as f64).collect();
            let naive = s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(max_of(&s), naive);
        }
    }
}
