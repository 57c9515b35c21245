//! External disturbances: seeded yaw-torque pulses (Erginer & Altuğ §5, experiment 4; docs/PAPER.md
//! §8.3). They live in the model so that runners, metrics and reports share them.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};

use crate::error::{Error, non_negative};

/// Yaw-torque pulses τ_d = s_k A for `duration` s at each of `times`, with seeded random signs
/// s_k = ±1 (docs/PAPER.md §8.3, experiment 4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisturbanceSchedule {
    /// Pulse start times, s. Experiment 4: 3, 6, 10 s.
    pub times: Vec<f64>,
    /// Pulse length, s. 0.2 s.
    pub duration: f64,
    /// Pulse magnitude A, N m. 0.5 U4,max.
    pub amplitude: f64,
    /// Seed of the signs.
    pub seed: u64,
}

/// One disturbance pulse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disturbance {
    /// Start, s.
    pub start: f64,
    /// Length, s.
    pub duration: f64,
    /// Signed torque, N m.
    pub torque: f64,
}

impl DisturbanceSchedule {
    /// Checks the schedule: finite start times (in any order: each pulse draws its sign in
    /// list order), a non-negative finite length and a finite amplitude.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `disturbances.times`, `disturbances.duration` or
    /// `disturbances.amplitude`.
    ///
    /// # Examples
    /// ```
    /// use quadrotor::DisturbanceSchedule;
    /// let mut d = DisturbanceSchedule { times: vec![3.0, 6.0], duration: 0.2, amplitude: 0.1, seed: 4 };
    /// assert!(d.validate().is_ok());
    /// d.times.push(f64::NAN);
    /// assert!(d.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), Error> {
        if let Some(&t) = self.times.iter().find(|t| !t.is_finite()) {
            return Err(Error::InvalidParameter {
                name: "disturbances.times",
                value: t,
                reason: "must be finite",
            });
        }
        non_negative("disturbances.duration", self.duration)?;
        if !self.amplitude.is_finite() {
            return Err(Error::InvalidParameter {
                name: "disturbances.amplitude",
                value: self.amplitude,
                reason: "must be finite",
            });
        }
        Ok(())
    }

    /// The pulses, signs drawn from the seed (identical for every controller).
    #[must_use]
    pub fn events(&self) -> Vec<Disturbance> {
        let mut rng = StdRng::seed_from_u64(self.seed);
        self.times
            .iter()
            .map(|&start| {
                let sign = if rng.random::<bool>() { 1.0 } else { -1.0 };
                Disturbance {
                    start,
                    duration: self.duration,
                    torque: sign * self.amplitude,
                }
            })
            .collect()
    }
}
