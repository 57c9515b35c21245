//! The test-stand experiments of Erginer & Altuğ §5 (docs/PAPER.md §8.3) and their runner: a
//! [`Simulation`] of [`StandDynamics`] with the stick, delay and disturbance actuator.

use std::path::Path;

use nalgebra::{SVector, Vector3};
use serde::{Deserialize, Serialize};

use crate::control::{Controller, Setpoint};
use crate::error::{Error, non_negative, positive, steps_per};
use crate::integrate::IntegratorKind;
use crate::model::{
    Command, Disturbance, DisturbanceSchedule, StandConfig, StandDynamics, StandInput,
};
use crate::sense::{DelayLine, Perfect, delay_steps};
use crate::simulation::{Actuate, Actuated, Simulation, Timing};
use crate::trajectory::{Trajectory, recorded_samples};

/// A test-stand experiment (docs/PAPER.md §8.3).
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
    /// Experiment 1: PD yaw step 0 → 50°, 10 s (Erginer & Altuğ §5; docs/PAPER.md §8.3).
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

    /// Experiment 2: fuzzy yaw step 0 → 30°, 10 s (Erginer & Altuğ §5; docs/PAPER.md §8.3).
    #[must_use]
    pub fn experiment2() -> Self {
        Self {
            name: "stand_exp2".into(),
            description: "Test stand experiment 2: fuzzy yaw step 0 → 30°".into(),
            target_yaw: 30f64.to_radians(),
            ..Self::experiment1()
        }
    }

    /// Experiment 3: the 0 → 50° step on which PD and fuzzy are compared (docs/PAPER.md §8.3).
    #[must_use]
    pub fn experiment3() -> Self {
        Self {
            name: "stand_exp3".into(),
            description: "Test stand experiment 3: yaw step 0 → 50°, PD vs fuzzy".into(),
            ..Self::experiment1()
        }
    }

    /// Experiment 4: hold 50° (stepped at 0) with 0.2 s pulses of ±0.5 U4,max at 3, 6, 10 s;
    /// 14 s (docs/PAPER.md §8.3).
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

    /// The disturbance pulses of this experiment (empty without a schedule).
    #[must_use]
    pub fn events(&self) -> Vec<Disturbance> {
        self.disturbances
            .as_ref()
            .map(DisturbanceSchedule::events)
            .unwrap_or_default()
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

    /// Runs the experiment. The controller sees a [`State`](crate::State) whose yaw and yaw rate are the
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
        recorded_samples(steps, self.record_every, self.duration)?;
        if let Some(d) = &self.disturbances {
            d.validate()?;
        }
        let events = self.events();
        let mut sim = Simulation {
            dynamics: StandDynamics { config: *c },
            integrator: IntegratorKind::Rk4,
            sensor: Perfect,
            actuator: StandActuator {
                u4_max: c.u4_max,
                line: DelayLine::new(delay),
                events,
            },
            timing: Timing {
                dt: self.dt,
                steps,
                control_every,
                control_dt: self.control_period,
                record_every: self.record_every,
                continuous: false,
            },
        };
        let setpoint = Setpoint::hold(Vector3::zeros(), self.target_yaw);
        let initial = SVector::<f64, 3>::new(self.initial_yaw, 0.0, 0.0);
        sim.run(&self.name, initial, &setpoint, controller)
    }
}

/// The stand's actuator: the stick clamped to ±U4,max, the command delay, and the disturbance
/// pulses evaluated at the middle of each step.
#[derive(Debug, Clone)]
struct StandActuator {
    u4_max: f64,
    line: DelayLine<f64>,
    events: Vec<Disturbance>,
}

impl Actuate for StandActuator {
    type Input = StandInput;

    fn apply(&mut self, command: &Command, t: f64, dt: f64) -> Actuated<StandInput> {
        let torque = self.line.push(command.u4.clamp(-self.u4_max, self.u4_max));
        let mid = t + 0.5 * dt;
        let disturbance: f64 = self
            .events
            .iter()
            .filter(|e| mid >= e.start && mid < e.start + e.duration)
            .map(|e| e.torque)
            .sum();
        Actuated {
            input: StandInput {
                torque,
                disturbance,
            },
            speeds: [0.0; 4],
            saturated: command.u4.abs() >= self.u4_max,
        }
    }
}
