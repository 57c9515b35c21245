//! The free-flight runner: sensor → controller (ZOH) → actuator → dynamics → RK4.

use nalgebra::SVector;

use super::{ControlTiming, Scenario};
use crate::control::Controller;
use crate::error::{Error, positive, steps_per};
use crate::integrate::Integrator;
use crate::model::{Actuation, Actuator, Dynamics, Mixer, State};
use crate::sense::{Noisy, Sensor};
use crate::trajectory::{Trajectory, recorded_samples};

/// Runs `s` on `dynamics` with `controller`; see [`Scenario::run`].
pub(crate) fn run<D, C>(s: &Scenario, dynamics: &D, controller: &mut C) -> Result<Trajectory, Error>
where
    D: Dynamics<12, Input = Actuation>,
    C: Controller + ?Sized,
{
    positive("dt", s.dt)?;
    let steps = steps_per("duration", s.duration, s.dt)?;
    let samples = recorded_samples(steps, s.record_every, s.duration)?;
    let mixer = Mixer::new(&s.params, &s.model.limits)?;
    let mut actuator = Actuator::new(mixer, &s.params, s.model.motor_lag)?;
    let mut sensor = Noisy::new(&s.sensor, s.dt, s.seed)?;
    let (control_every, control_dt, continuous) = match s.control {
        ControlTiming::Sampled { period } => {
            (steps_per("control.period", period, s.dt)?, period, false)
        }
        ControlTiming::Continuous => {
            if s.sensor.noise.is_some() || s.sensor.delay > 0.0 || s.model.motor_lag.is_some() {
                return Err(Error::InvalidParameter {
                    name: "control",
                    value: 0.0,
                    reason: "continuous control needs perfect sensing and no motor lag",
                });
            }
            (1, s.dt, true)
        }
    };
    controller.reset();
    let mut traj = Trajectory::with_capacity(&s.name, controller.name(), s.setpoint, samples);
    let mut x = s.initial.to_vector();
    let mut command = crate::model::Command::default();
    for k in 0..=steps {
        #[allow(clippy::cast_precision_loss)]
        let t = k as f64 * s.dt;
        let truth = State::from_vector(&x);
        if let Some(field) = truth.first_non_finite() {
            return Err(Error::Diverged {
                t,
                field: field.name(),
            });
        }
        let measured = sensor.measure(t, &truth);
        if k % control_every == 0 {
            command = controller.update(&measured, &s.setpoint, control_dt)?;
            if let Some(field) = command.first_non_finite() {
                return Err(Error::Diverged { t, field });
            }
        }
        let act = actuator.apply(&command, s.dt);
        if k % s.record_every == 0 {
            traj.push(t, truth, measured, command, act.speeds, act.saturated);
        }
        if k == steps {
            break;
        }
        x = if continuous {
            step_continuous(s, dynamics, controller, &mixer, t, &x)?
        } else {
            s.integrator
                .step(|t, x| dynamics.derivative(t, x, &act), t, &x, s.dt)
        };
    }
    Ok(traj)
}

/// One integration step with the controller evaluated at every stage (perfect sensing).
fn step_continuous<D, C>(
    s: &Scenario,
    dynamics: &D,
    controller: &mut C,
    mixer: &Mixer,
    t: f64,
    x: &SVector<f64, 12>,
) -> Result<SVector<f64, 12>, Error>
where
    D: Dynamics<12, Input = Actuation>,
    C: Controller + ?Sized,
{
    let mut failure = None;
    let next = s.integrator.step(
        |ts, xs| match controller.update(&State::from_vector(xs), &s.setpoint, s.dt) {
            Ok(c) => dynamics.derivative(ts, xs, &mixer.mix(&c)),
            Err(e) => {
                failure.get_or_insert(e);
                SVector::zeros()
            }
        },
        t,
        x,
        s.dt,
    );
    failure.map_or(Ok(next), Err)
}
