//! The yaw-only gimbal test stand of Erginer & Altuğ §5 as a 1-DoF model (docs/PAPER.md §8.3):
//! its assumed physical parameters and its dynamics.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use super::Dynamics;

/// Physical assumptions for the stand (the paper gives none; docs/PAPER.md §8.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StandConfig {
    /// Yaw inertia I_z, kg m². OS4 1.3e-2 (docs/PAPER.md §4.2; the Draganflyer's is unknown).
    pub inertia: f64,
    /// Viscous stand friction c_ψ, N m s. 1e-3 (assumption, docs/PAPER.md §8.3).
    pub friction: f64,
    /// Yaw authority U4,max at full stick, N m. OS4 with r_tw = 2: 0.153 (docs/PAPER.md §3.3).
    pub u4_max: f64,
    /// First-order lag τ_m of the yaw torque, s; `None` (default) = none. Digest §8.3 suggests
    /// 0.1 s when enabled; with it the experiment-1 PD overshoots ≈ 64 %, so the reproduction
    /// default follows the paper, which has no motor dynamics.
    pub motor_lag: Option<f64>,
    /// Pure command delay t_d, s (whole multiple of dt). Default 40 ms (RC PPM, docs/PAPER.md §8.3).
    pub command_delay: f64,
}

impl Default for StandConfig {
    fn default() -> Self {
        Self {
            inertia: 1.3e-2,
            friction: 1e-3,
            u4_max: 0.153,
            motor_lag: None,
            command_delay: 0.04,
        }
    }
}

/// Input of [`StandDynamics`] over one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StandInput {
    /// Commanded yaw torque (after the delay), N m.
    pub torque: f64,
    /// External disturbance torque τ_d, N m.
    pub disturbance: f64,
}

/// I_z ψ̈ = τ_m − c_ψ ψ̇ + τ_d, with τ̇_m = (U4 − τ_m)/τ_lag (or τ_m = U4 without lag).
/// State `[ψ, ψ̇, τ_m]`; without a lag τ_m is not a state and `x[2]` stays unused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandDynamics {
    /// Stand parameters.
    pub config: StandConfig,
}

impl Dynamics<3> for StandDynamics {
    type Input = StandInput;

    fn derivative(&self, _t: f64, x: &SVector<f64, 3>, u: &StandInput) -> SVector<f64, 3> {
        let c = &self.config;
        let (torque, lag_rate) = match c.motor_lag {
            Some(tau) => (x[2], (u.torque - x[2]) / tau),
            None => (u.torque, 0.0),
        };
        SVector::<f64, 3>::new(
            x[1],
            (torque - c.friction * x[1] + u.disturbance) / c.inertia,
            lag_rate,
        )
    }
}
