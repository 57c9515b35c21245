//! [`Profile`]: the grid and defuzzifiers that reproduce a tool.

use serde::{Deserialize, Serialize};

use super::{DefuzzifierKind, Method, Sampling};

/// Compatibility profiles: the grid and defuzzifier that reproduce a tool.
///
/// | profile | sampling | centroid | bisector |
/// |---|---|---|---|
/// | `Default` | 1001 points, both ends | `Linear` | continuous, `Linear` |
/// | `Matlab` | 101 points, both ends (`evalfis` `NumSamplePoints`) | `Sum` (`defuzz` `'centroid'`) | `Matlab` (`defuzz` `'bisector'`) |
/// | `Fuzzylite` | 100 midpoints (fuzzylite 6 default resolution) | `Sum` (midpoint rule) | `Fuzzylite` |
///
/// The maximum methods are the same in all profiles. Known differences that remain:
/// fuzzylite's `MeanOfMaximum` averages the smallest and largest maximiser (ours averages all
/// of them, as MATLAB's `'mom'`; they agree when the maximisers are contiguous and evenly
/// spread), and MATLAB's `'som'`/`'lom'` compare maximisers by absolute value (ours, like
/// fuzzylite's, by value; they agree when all maximisers have the same sign).
///
/// # Examples
///
/// ```
/// use fuzzy::defuzz::{Bisector, DefuzzifierKind, Method, Profile, Sampling};
///
/// let (sampling, kind) = Profile::Matlab.sampling_and_defuzzifier(Method::Bisector);
/// assert_eq!(sampling, Sampling::matlab());
/// assert_eq!(kind, DefuzzifierKind::Bisector(Bisector::matlab()));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Profile {
    /// Accuracy first: 1001 points and the continuous methods.
    #[default]
    Default,
    /// MATLAB Fuzzy Logic Toolbox (`evalfis`, `defuzz`).
    Matlab,
    /// fuzzylite 6.
    Fuzzylite,
}

impl Profile {
    /// The output sampling of this profile.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::defuzz::{Profile, Sampling};
    ///
    /// assert_eq!(Profile::Fuzzylite.sampling(), Sampling::fuzzylite());
    /// ```
    #[must_use]
    pub fn sampling(self) -> Sampling {
        match self {
            Profile::Default => Sampling::default(),
            Profile::Matlab => Sampling::matlab(),
            Profile::Fuzzylite => Sampling::fuzzylite(),
        }
    }

    /// The defuzzifier implementing `method` the way this profile's tool does.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::defuzz::{Centroid, DefuzzifierKind, Method, Profile};
    ///
    /// assert_eq!(Profile::Default.defuzzifier(Method::Centroid), Centroid::default().into());
    /// assert_eq!(Profile::Matlab.defuzzifier(Method::MeanOfMaximum), DefuzzifierKind::MeanOfMaximum);
    /// ```
    #[must_use]
    pub fn defuzzifier(self, method: Method) -> DefuzzifierKind {
        method.with_profile(self)
    }

    /// Both: `(self.sampling(), self.defuzzifier(method))`.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::defuzz::{Centroid, Method, Profile, Sampling};
    ///
    /// let (s, d) = Profile::Fuzzylite.sampling_and_defuzzifier(Method::Centroid);
    /// assert_eq!((s, d), (Sampling::fuzzylite(), Centroid::fuzzylite().into()));
    /// ```
    #[must_use]
    pub fn sampling_and_defuzzifier(self, method: Method) -> (Sampling, DefuzzifierKind) {
        (self.sampling(), self.defuzzifier(method))
    }

    /// The old name of [`Profile::sampling_and_defuzzifier`].
    #[deprecated(since = "0.2.0", note = "renamed to `sampling_and_defuzzifier`")]
    #[must_use]
    pub fn setup(self, method: Method) -> (Sampling, DefuzzifierKind) {
        self.sampling_and_defuzzifier(method)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::defuzz::Bisector;

    #[test]
    fn profiles() {
        for p in [Profile::Default, Profile::Matlab, Profile::Fuzzylite] {
            let (s, d) = p.sampling_and_defuzzifier(Method::MeanOfMaximum);
            assert_eq!(s, p.sampling());
            assert_eq!(d, DefuzzifierKind::MeanOfMaximum);
        }
        assert_eq!(
            Profile::Fuzzylite.defuzzifier(Method::Bisector),
            Bisector::fuzzylite().into()
        );
    }
}
