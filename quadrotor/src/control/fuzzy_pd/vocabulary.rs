//! The typed vocabulary of the fuzzy modules: the Table-1 terms, the module inputs and output,
//! and the six modules themselves (docs/PAPER.md §5.2).

use fuzzy::typed::{TermSet, VariableSet};
use serde::{Deserialize, Serialize};

/// The input terms of every module (Erginer & Altuğ Table 1): `NB, N, Z, P, PB`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, TermSet)]
#[fuzzy(rename_all = "UPPERCASE")]
pub enum Level {
    /// Negative big (flat left shoulder from −0.7, σ = 0.18).
    Nb,
    /// Negative (c = −0.275, σ = 0.18).
    N,
    /// Zero (c = 0, σ = 0.015).
    Z,
    /// Positive (c = +0.275, σ = 0.18; printed −0.275, docs/PAPER.md §2).
    P,
    /// Positive big (flat right shoulder from 0.7, σ = 0.18).
    Pb,
}

/// The output terms of every module (Erginer & Altuğ Table 1): `NB, NM, NS, Z, PS, PM, PB`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, TermSet)]
#[fuzzy(rename_all = "UPPERCASE")]
pub enum Action {
    /// Negative big (flat left shoulder from −0.9, σ = 0.15).
    Nb,
    /// Negative medium (c = −0.55, σ = 0.15).
    Nm,
    /// Negative small (c = −0.2, σ = 0.15).
    Ns,
    /// Zero (c = 0, σ = 0.006).
    Z,
    /// Positive small (c = 0.2, σ = 0.15).
    Ps,
    /// Positive medium (c = 0.55, σ = 0.15).
    Pm,
    /// Positive big (flat right shoulder from 0.9, σ = 0.15).
    Pb,
}

/// The inputs of a module: normalised error and error rate, each in [−1, 1].
#[derive(Debug, Clone, Copy, PartialEq, Default, VariableSet)]
pub struct PdInput {
    /// Normalised error e_n = sat(K_p (actual − desired), ±1).
    #[fuzzy(terms = Level)]
    pub e: f64,
    /// Normalised error rate ė_n = sat(K_d (rate − desired rate), ±1).
    #[fuzzy(terms = Level)]
    pub de: f64,
}

/// The output of a module: u ∈ [−1, 1], with the sign of e + ė.
#[derive(Debug, Clone, Copy, PartialEq, Default, VariableSet)]
pub struct PdOutput {
    /// Crisp output (bisector).
    #[fuzzy(terms = Action)]
    pub u: f64,
}

/// One of the six fuzzy modules (docs/PAPER.md §5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Module {
    /// Altitude: (z − z_d, ż − ż_d) → U1 (both altitude rule bases).
    Altitude,
    /// Yaw: (ψ − ψ_d, ψ̇ − ψ̇_d) → U4.
    Yaw,
    /// Roll: (φ − φ_d, φ̇ − φ̇_d) → U2.
    Roll,
    /// Pitch: (θ − θ_d, θ̇ − θ̇_d) → U3.
    Pitch,
    /// x-motion: (x − x_d, ẋ − ẋ_d) → θ_d (reading B).
    X,
    /// y-motion: (y − y_d, ẏ − ẏ_d) → φ_d (reading B).
    Y,
}

impl Module {
    /// The six modules, in the order of [`RuleTexts`](crate::RuleTexts) and
    /// [`HybridFuzzyPd::last_outputs`](crate::HybridFuzzyPd::last_outputs).
    pub const ALL: [Self; 6] = [
        Self::Altitude,
        Self::Yaw,
        Self::Roll,
        Self::Pitch,
        Self::X,
        Self::Y,
    ];

    /// Lower-case name, also the RON file stem: `altitude`, `yaw`, `roll`, `pitch`, `x`, `y`.
    #[must_use]
    pub fn name(self) -> &'static str {
        ["altitude", "yaw", "roll", "pitch", "x", "y"][self.index()]
    }

    /// Position in [`Module::ALL`].
    #[must_use]
    pub fn index(self) -> usize {
        self as usize
    }

    /// The shipped rule base (`quadrotor/rules/<name>.ron`, embedded at compile time).
    #[must_use]
    pub fn embedded_rules(self) -> &'static str {
        match self {
            Self::Altitude => include_str!("../../../rules/altitude.ron"),
            Self::Yaw => include_str!("../../../rules/yaw.ron"),
            Self::Roll => include_str!("../../../rules/roll.ron"),
            Self::Pitch => include_str!("../../../rules/pitch.ron"),
            Self::X => include_str!("../../../rules/x.ron"),
            Self::Y => include_str!("../../../rules/y.ron"),
        }
    }

    /// The parameter name used in evaluation errors, e.g. `fuzzy.yaw`.
    pub(super) fn error_name(self) -> &'static str {
        [
            "fuzzy.altitude",
            "fuzzy.yaw",
            "fuzzy.roll",
            "fuzzy.pitch",
            "fuzzy.x",
            "fuzzy.y",
        ][self.index()]
    }
}
