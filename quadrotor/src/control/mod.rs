//! Controllers: the [`Controller`] trait, set points, and the PD controllers.
//!
//! | controller | loops | source |
//! |---|---|---|
//! | [`PdController`] | z, x → θ_d, y → φ_d, φ, θ, ψ | Erginer & Altuğ §3.1, corrected (docs/PAPER.md §5.1) |
//! | [`StandPd`] | yaw only, stick output | test stand, docs/PAPER.md §8.3 |
//! | [`HybridFuzzyPd`] | six fuzzy modules + PD desired rates | Erginer & Altuğ §3.2 (docs/PAPER.md §5.2–5.4) |
//! | [`StandFuzzy`] | yaw fuzzy module, stick output | test stand, docs/PAPER.md §8.3 |
//!
//! A controller is called by the runner every control period and its command is held
//! (zero-order hold) until the next call; see [`crate::scenario::ControlTiming`].

mod fuzzy_pd;
mod pd;
mod stand;
mod stand_fuzzy;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::Error;
pub use crate::model::Command;
use crate::model::State;
pub use fuzzy_pd::{
    Action, AltitudeSwitch, FuzzyScale, HybridConfig, HybridFuzzyPd, Level, Module, OutputGains,
    PdInput, PdOutput, Reading, RuleTexts,
};
pub use pd::{Kappa, PdConfig, PdController, PdGains};
pub use stand::StandPd;
pub use stand_fuzzy::StandFuzzy;

/// The reference a controller tracks.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Setpoint {
    /// Desired position (x_d, y_d, z_d), m.
    pub position: Vector3<f64>,
    /// Desired velocity (ẋ_d, ẏ_d, ż_d), m/s (0 for set-point tasks).
    #[serde(default)]
    pub velocity: Vector3<f64>,
    /// Desired yaw ψ_d, rad.
    pub yaw: f64,
    /// Desired yaw rate ψ̇_d, rad/s.
    #[serde(default)]
    pub yaw_rate: f64,
}

impl Setpoint {
    /// Hold `position` with yaw `yaw` (rad).
    #[must_use]
    pub fn hold(position: Vector3<f64>, yaw: f64) -> Self {
        Self {
            position,
            yaw,
            ..Self::default()
        }
    }
}

/// A feedback law from a measured state and a set point to U1–U4.
///
/// Implementations must not allocate in [`Controller::update`] (it runs at 1 kHz); the hybrid
/// fuzzy controller keeps its `fuzzy` scratch buffers inside `self` for that reason.
pub trait Controller {
    /// Short name for reports, e.g. `"PD (paper_symmetric)"`.
    fn name(&self) -> &str;

    /// The command for this control period.
    ///
    /// `dt` is the control period, s (the time since the previous call).
    ///
    /// # Errors
    /// Implementation-defined (e.g. a fuzzy engine's evaluation error).
    fn update(&mut self, measured: &State, setpoint: &Setpoint, dt: f64) -> Result<Command, Error>;

    /// Forgets internal state before a new run.
    fn reset(&mut self) {}
}

impl<C: Controller + ?Sized> Controller for &mut C {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn update(&mut self, measured: &State, setpoint: &Setpoint, dt: f64) -> Result<Command, Error> {
        (**self).update(measured, setpoint, dt)
    }
    fn reset(&mut self) {
        (**self).reset();
    }
}

impl<C: Controller + ?Sized> Controller for Box<C> {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn update(&mut self, measured: &State, setpoint: &Setpoint, dt: f64) -> Result<Command, Error> {
        (**self).update(measured, setpoint, dt)
    }
    fn reset(&mut self) {
        (**self).reset();
    }
}

/// Wraps an angle difference into (−π, π].
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let w = a.rem_euclid(TAU);
    if w > PI { w - TAU } else { w }
}
