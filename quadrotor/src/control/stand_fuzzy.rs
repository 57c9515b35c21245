//! Yaw-only fuzzy PD for the gimbal test stand (Erginer & Altuğ §5; docs/PAPER.md §8.3, experiments 2–4).

use super::fuzzy_pd::{FuzzyModule, FuzzyScale, Module, RuleTexts};
use super::{Controller, Setpoint, wrap_angle};
use crate::error::{Error, positive};
use crate::model::{Command, State};

/// The yaw fuzzy module on the test stand, in degrees with a stick output (docs/PAPER.md §8.3):
///
/// ```text
/// e = ψ − ψ_d, ė = ψ̇ − ψ̇_d   (deg, deg/s)
/// u  = −f(sat(K_p e), sat(K_d ė))   (stick, 1 = full deflection; f from rules/yaw.ron)
/// U4 = u · U4,max
/// ```
/// Experiment 2 uses K_p = 0.01 /deg and K_d = 0.004 s/deg ("the fuzzy scale factors only make
/// sense in degrees": 0.01 · 50° = 0.5). Only the yaw angle and rate of the measured state are
/// read, as for [`StandPd`](super::StandPd).
#[derive(Debug, Clone)]
pub struct StandFuzzy {
    scale: FuzzyScale,
    u4_max: f64,
    module: FuzzyModule,
    name: String,
}

impl StandFuzzy {
    /// A stand fuzzy controller with scales `scale` (1/deg, s/deg) and authority `u4_max` (N m),
    /// using the shipped yaw rule base.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for non-positive scales or authority; [`Error::Config`] if
    /// the rule base does not load.
    pub fn new(scale: FuzzyScale, u4_max: f64) -> Result<Self, Error> {
        Self::with_rules(scale, u4_max, &RuleTexts::embedded())
    }

    /// As [`StandFuzzy::new`], with the yaw rule base of `rules`.
    ///
    /// # Errors
    /// As [`StandFuzzy::new`].
    pub fn with_rules(scale: FuzzyScale, u4_max: f64, rules: &RuleTexts) -> Result<Self, Error> {
        positive("scale.kp", scale.kp)?;
        positive("scale.kd", scale.kd)?;
        positive("u4_max", u4_max)?;
        Ok(Self {
            scale,
            u4_max,
            module: FuzzyModule::load(Module::Yaw, rules)?,
            name: format!("Fuzzy stand (Kp {}, Kd {})", scale.kp, scale.kd),
        })
    }

    /// Experiment 2's scales K_p = 0.01 /deg, K_d = 0.004 s/deg (Erginer & Altuğ §5; docs/PAPER.md §8.3),
    /// used for experiments 2–4.
    ///
    /// # Errors
    /// As [`StandFuzzy::new`].
    pub fn experiment2(u4_max: f64) -> Result<Self, Error> {
        Self::new(FuzzyScale::new(0.01, 0.004), u4_max)
    }

    /// The input scales.
    #[must_use]
    pub fn scale(&self) -> FuzzyScale {
        self.scale
    }
}

impl Controller for StandFuzzy {
    fn name(&self) -> &str {
        &self.name
    }

    fn update(&mut self, measured: &State, sp: &Setpoint, _dt: f64) -> Result<Command, Error> {
        let e = wrap_angle(measured.attitude.z - sp.yaw).to_degrees();
        let ed = (measured.euler_rates().z - sp.yaw_rate).to_degrees();
        let f = self.module.eval(&self.scale.normalise(e, ed))?;
        let stick = (-f).clamp(-1.0, 1.0);
        Ok(Command {
            u4: stick * self.u4_max,
            ..Command::default()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn stick_has_the_sign_of_the_error_and_stays_below_full() {
        let mut c = StandFuzzy::experiment2(0.153).unwrap();
        let sp = Setpoint::hold(Vector3::zeros(), 50f64.to_radians());
        let u = c.update(&State::default(), &sp, 0.001).unwrap();
        // e_n = −0.5 → f ≈ −0.444 → stick ≈ +0.444.
        assert!((u.u4 / 0.153 - 0.444).abs() < 0.01, "{u:?}");
        let u = c
            .update(&State::default(), &Setpoint::default(), 0.001)
            .unwrap();
        assert_eq!(u.u4, 0.0);
    }
}
