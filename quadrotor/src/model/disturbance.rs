//! External disturbances: seeded yaw-torque pulses (Erginer & Altuğ §5, experiment 4; docs/PAPER.md
//! §8.3). They live in the model so that runners, metrics and reports share them.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};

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
