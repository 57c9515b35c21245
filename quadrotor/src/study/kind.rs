//! Which controller a study run uses: the two the reproduction compares and the literal
//! presets it reports beside them. This is the one controller factory of the study.

use crate::control::{Controller, HybridConfig, HybridFuzzyPd, PdController, StandFuzzy, StandPd};
use crate::error::Error;
use crate::model::QuadrotorParams;
use crate::report::LineStyle;
use crate::scenario::{Scenario, StandScenario};
use crate::trajectory::Trajectory;

/// A controller preset of the study.
///
/// | kind | free flight | test stand |
/// |---|---|---|
/// | `Pd` | [`PdController::paper_symmetric`] | [`StandPd::experiment1`] (K_p 5, K_d 1) |
/// | `Fuzzy` | [`HybridFuzzyPd::reproduction`] (reading B, \|z − z_d\| switch, φ_max 16°) | [`StandFuzzy::experiment2`] (0.01, 0.004) |
/// | `PdLiteral` | [`PdController::paper_literal`] (Table 3 as printed) | – |
/// | `FuzzySymmetric` | [`HybridFuzzyPd::paper_symmetric`] | – |
/// | `FuzzyLiteral` | [`HybridFuzzyPd::paper_literal`] | – |
///
/// The fuzzy free-flight preset is [`HybridConfig::reproduction`]: `paper_symmetric` with the
/// two knobs the paper leaves unspecified (altitude switch, φ_max) set so that Simulation 1
/// shows the paper's stated outcome (see its docs for the sweep). The literal readings stay
/// available as `FuzzySymmetric` and `FuzzyLiteral`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum ControllerKind {
    /// The corrected PD controller (digest §5.1, §8.3 exp. 1).
    Pd,
    /// The hybrid fuzzy PD controller (digest §5.2–5.4, §8.3 exp. 2), reproduction preset.
    Fuzzy,
    /// The PD with Table 3's gains as printed (digest §5.5; never reaches 5 cm in Simulation 1).
    PdLiteral,
    /// The hybrid fuzzy PD in the symmetric literal reading (z < 0.05 m switch, φ_max 20°).
    FuzzySymmetric,
    /// The hybrid fuzzy PD with Table 3 as printed (pitch scales (10, 3)).
    FuzzyLiteral,
}

impl ControllerKind {
    /// The two kinds the reproduction compares, PD first.
    pub const ALL: [Self; 2] = [Self::Pd, Self::Fuzzy];

    /// The three hybrid presets, the compared one first.
    pub const HYBRID_PRESETS: [Self; 3] = [Self::Fuzzy, Self::FuzzySymmetric, Self::FuzzyLiteral];

    /// `"PD"` or `"Fuzzy"` (the literal presets: their preset name).
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Pd => "PD",
            Self::Fuzzy => "Fuzzy",
            Self::PdLiteral => "PD (paper_literal)",
            Self::FuzzySymmetric => "paper_symmetric",
            Self::FuzzyLiteral => "paper_literal",
        }
    }

    /// The file-name tag of the kind's trajectories: `pd`, `fuzzy`, ….
    #[must_use]
    pub fn file_tag(self) -> &'static str {
        match self {
            Self::Pd => "pd",
            Self::Fuzzy => "fuzzy",
            Self::PdLiteral => "pd_literal",
            Self::FuzzySymmetric => "fuzzy_symmetric",
            Self::FuzzyLiteral => "fuzzy_literal",
        }
    }

    /// The line style of the kind in figures: PD dashed, fuzzy solid (as the paper draws them).
    #[must_use]
    pub fn style(self) -> LineStyle {
        match self {
            Self::Pd | Self::PdLiteral => LineStyle::PD,
            _ => LineStyle::FUZZY,
        }
    }

    /// The hybrid configuration of a fuzzy kind (`None` for the PD kinds).
    #[must_use]
    pub fn hybrid_config(self) -> Option<HybridConfig> {
        match self {
            Self::Fuzzy => Some(HybridConfig::reproduction()),
            Self::FuzzySymmetric => Some(HybridConfig::paper_symmetric()),
            Self::FuzzyLiteral => Some(HybridConfig::paper_literal()),
            Self::Pd | Self::PdLiteral => None,
        }
    }

    /// The free-flight controller of this kind for `params`.
    ///
    /// # Errors
    /// As [`PdController::new`] / [`HybridFuzzyPd::new`].
    pub fn flight_controller(self, params: &QuadrotorParams) -> Result<Box<dyn Controller>, Error> {
        Ok(match self {
            Self::Pd => Box::new(PdController::paper_symmetric(params)?),
            Self::PdLiteral => Box::new(PdController::paper_literal(params)?),
            Self::Fuzzy => Box::new(HybridFuzzyPd::reproduction(params)?),
            Self::FuzzySymmetric => Box::new(HybridFuzzyPd::paper_symmetric(params)?),
            Self::FuzzyLiteral => Box::new(HybridFuzzyPd::paper_literal(params)?),
        })
    }

    /// The test-stand controller of this kind for a stand with authority `u4_max` (N m).
    ///
    /// # Errors
    /// As [`StandPd::new`] / [`StandFuzzy::new`]; [`Error::InvalidParameter`] for a kind
    /// without a test-stand preset.
    pub fn stand_controller(self, u4_max: f64) -> Result<Box<dyn Controller>, Error> {
        Ok(match self {
            Self::Pd => Box::new(StandPd::experiment1(u4_max)?),
            Self::Fuzzy => Box::new(StandFuzzy::experiment2(u4_max)?),
            _ => {
                return Err(Error::InvalidParameter {
                    name: "controller",
                    value: u4_max,
                    reason: "the test stand has only the PD and fuzzy presets",
                });
            }
        })
    }
}

impl Scenario {
    /// Runs the scenario with the controller of `kind` ([`ControllerKind::flight_controller`]).
    ///
    /// # Errors
    /// As [`Scenario::run`].
    pub fn run_kind(&self, kind: ControllerKind) -> Result<Trajectory, Error> {
        self.run(kind.flight_controller(&self.params)?.as_mut())
    }
}

impl StandScenario {
    /// Runs the experiment with the controller of `kind` ([`ControllerKind::stand_controller`]).
    ///
    /// # Errors
    /// As [`StandScenario::run`].
    pub fn run_kind(&self, kind: ControllerKind) -> Result<Trajectory, Error> {
        self.run(kind.stand_controller(self.stand.u4_max)?.as_mut())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literal_kinds_have_no_stand_preset_and_the_compared_ones_do() {
        for kind in ControllerKind::ALL {
            assert!(kind.stand_controller(0.153).is_ok(), "{kind:?}");
        }
        let e = ControllerKind::PdLiteral
            .stand_controller(0.153)
            .err()
            .map(|e| e.to_string());
        assert!(e.is_some_and(|m| m.contains("controller")));
        assert!(ControllerKind::Pd.hybrid_config().is_none());
        assert_eq!(
            ControllerKind::Fuzzy.hybrid_config(),
            Some(HybridConfig::reproduction())
        );
    }
}
