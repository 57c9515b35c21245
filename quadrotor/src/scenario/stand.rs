//! The yaw-only gimbal test stand of Erginer & Altuğ §5 as its own 1-DoF model (digest §8.3).

use std::path::Path;

use nalgebra::{SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};

use crate::control::{Controller, Setpoint};
use crate::error::{Error, non_negative, positive, steps_per};
use crate::integrate::{Integrator, IntegratorKind};
use crate::model::{Command, Dynamics, State};
use crate::sense::{DelayLine, delay_steps};
use crate::trajectory::{Trajectory, recorded_samples};

/// Physical assumptions for the stand (the paper gives none; digest §8.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StandConfig {
    /// Yaw inertia I_z, kg m². OS4 1.3e-2 (digest §4.2; the Draganflyer's is unknown).
    pub inertia: f64,
    /// Viscous stand friction c_ψ, N m s. 1e-3 (assumption, digest §8.3).
    pub friction: f64,
    /// Yaw authority U4,max at full stick, N m. OS4 with r_tw = 2: 0.153 (digest §3.3).
    pub u4_max: f64,
    /// First-order lag τ_m of the yaw torque, s; `None` (default) = none. Digest §8.3 suggests
    /// 0.1 s when enabled; with it the experiment-1 PD overshoots ≈ 64 %, so the reproduction
    /// default follows the paper, which has no motor dynamics.
    pub motor_lag: Option<f64>,
    /// Pure command delay t_d, s (whole multiple of dt). Default 40 ms (RC PPM, digest §8.3).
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

/// Yaw-torque pulses τ_d = s_k A for `duration` s at each of `times`, with seeded random signs
/// s_k = ±1 (digest §8.3, experiment 4).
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
    /// use quadrotor::scenario::DisturbanceSchedule;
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

/// Input of [`StandDynamics`] over one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StandInput {
    /// Commanded yaw torque (after the delay), N m.
    pub torque: f64,
    /// External disturbance torque τ_d, N m.
    pub disturbance: f64,
}

/// I_z ψ̈ = τ_m − c_ψ ψ̇ + τ_d, with τ̇_m = (U4 − τ_m)/τ_lag (or τ_m = U4 without lag).
/// State `[ψ, ψ̇, τ_m]`.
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

/// A test-stand experiment (digest §8.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StandScenario {
    /// Short name, e.g. `stand_exp1`.
    pub name: String,
    /// What the experiment reproduces.
    #[serde(default)]
    pub description: String,
    /// Run length, s.
    pub duration: f64,
    /// Integration step, s.
    pub dt: f64,
    /// Control period, s (ZOH).
    pub control_period: f64,
    /// Record every n-th step.
    #[serde(default = "one")]
    pub record_every: usize,
    /// Initial yaw, rad.
    pub initial_yaw: f64,
    /// Yaw set point, rad (stepped at t = 0).
    pub target_yaw: f64,
    /// Stand parameters.
    #[serde(default)]
    pub stand: StandConfig,
    /// Disturbance pulses (experiment 4).
    #[serde(default)]
    pub disturbances: Option<DisturbanceSchedule>,
}

const fn one() -> usize {
    1
}

impl StandScenario {
    /// Experiment 1: PD yaw step 0 → 50°, 10 s (Erginer & Altuğ §5; digest §8.3).
    #[must_use]
    pub fn experiment1() -> Self {
        Self {
            name: "stand_exp1".into(),
            description: "Test stand experiment 1: yaw step 0 → 50°".into(),
            duration: 10.0,
            dt: 0.001,
            control_period: 0.001,
            record_every: 1,
            initial_yaw: 0.0,
            target_yaw: 50f64.to_radians(),
            stand: StandConfig::default(),
            disturbances: None,
        }
    }

    /// Experiment 3: the 0 → 50° step on which PD and fuzzy are compared (digest §8.3).
    #[must_use]
    pub fn experiment3() -> Self {
        Self {
            name: "stand_exp3".into(),
            description: "Test stand experiment 3: yaw step 0 → 50°, PD vs fuzzy".into(),
            ..Self::experiment1()
        }
    }

    /// Experiment 4: hold 50° (stepped at 0) with 0.2 s pulses of ±0.5 U4,max at 3, 6, 10 s;
    /// 14 s (digest §8.3).
    #[must_use]
    pub fn experiment4() -> Self {
        let stand = StandConfig::default();
        Self {
            name: "stand_exp4".into(),
            description: "Test stand experiment 4: disturbance pulses at 3, 6, 10 s".into(),
            duration: 14.0,
            disturbances: Some(DisturbanceSchedule {
                times: vec![3.0, 6.0, 10.0],
                duration: 0.2,
                amplitude: 0.5 * stand.u4_max,
                seed: 4,
            }),
            stand,
            ..Self::experiment1()
        }
    }

    /// Experiments 1, 3 and 4.
    #[must_use]
    pub fn all_paper() -> Vec<Self> {
        vec![
            Self::experiment1(),
            Self::experiment3(),
            Self::experiment4(),
        ]
    }

    /// Loads an experiment from a RON file.
    ///
    /// # Errors
    /// [`Error::Io`] or [`Error::Config`] (with path and line:col).
    pub fn from_ron_file(path: impl AsRef<Path>) -> Result<Self, Error> {
        super::io::load(path.as_ref())
    }

    /// The experiment as pretty RON.
    ///
    /// # Errors
    /// [`Error::Config`] if serialisation fails.
    pub fn to_ron_string(&self) -> Result<String, Error> {
        super::io::to_string(self)
    }

    /// Runs the experiment. The controller sees a [`State`] whose yaw and yaw rate are the
    /// stand's (everything else zero) and returns U4 in N m (clamped to ±U4,max here).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`], [`Error::Diverged`] or the controller's error.
    pub fn run<C: Controller + ?Sized>(&self, controller: &mut C) -> Result<Trajectory, Error> {
        let c = &self.stand;
        positive("dt", self.dt)?;
        positive("stand.inertia", c.inertia)?;
        non_negative("stand.friction", c.friction)?;
        positive("stand.u4_max", c.u4_max)?;
        if let Some(tau) = c.motor_lag {
            positive("stand.motor_lag", tau)?;
        }
        let steps = steps_per("duration", self.duration, self.dt)?;
        let control_every = steps_per("control_period", self.control_period, self.dt)?;
        let delay = delay_steps("stand.command_delay", c.command_delay, self.dt)?;
        let samples = recorded_samples(steps, self.record_every, self.duration)?;
        if let Some(d) = &self.disturbances {
            d.validate()?;
        }
        let events = self
            .disturbances
            .as_ref()
            .map(DisturbanceSchedule::events)
            .unwrap_or_default();
        let dynamics = StandDynamics { config: *c };
        let setpoint = Setpoint::hold(Vector3::zeros(), self.target_yaw);
        let mut line = DelayLine::new(delay);
        controller.reset();
        let mut traj = Trajectory::with_capacity(&self.name, controller.name(), setpoint, samples);
        let mut x = SVector::<f64, 3>::new(self.initial_yaw, 0.0, 0.0);
        let mut command = Command::default();
        for k in 0..=steps {
            #[allow(clippy::cast_precision_loss)]
            let t = k as f64 * self.dt;
            let truth = stand_state(&x);
            if let Some(field) = truth.first_non_finite() {
                return Err(Error::Diverged {
                    t,
                    field: field.name(),
                });
            }
            if k % control_every == 0 {
                command = controller.update(&truth, &setpoint, self.control_period)?;
                if let Some(field) = command.first_non_finite() {
                    return Err(Error::Diverged { t, field });
                }
            }
            let torque = line.push(command.u4.clamp(-c.u4_max, c.u4_max));
            if k % self.record_every == 0 {
                let saturated = command.u4.abs() >= c.u4_max;
                traj.push(t, truth, truth, command, [0.0; 4], saturated);
            }
            if k == steps {
                break;
            }
            let mid = t + 0.5 * self.dt;
            let disturbance: f64 = events
                .iter()
                .filter(|e| mid >= e.start && mid < e.start + e.duration)
                .map(|e| e.torque)
                .sum();
            let input = StandInput {
                torque,
                disturbance,
            };
            x = IntegratorKind::Rk4.step(|t, x| dynamics.derivative(t, x, &input), t, &x, self.dt);
            if c.motor_lag.is_none() {
                x[2] = torque;
            }
        }
        Ok(traj)
    }
}

fn stand_state(x: &SVector<f64, 3>) -> State {
    State {
        attitude: Vector3::new(0.0, 0.0, x[0]),
        body_rates: Vector3::new(0.0, 0.0, x[1]),
        ..State::default()
    }
}
