//! Yaw-only PD for the gimbal test stand (Erginer & Altuğ §5; docs/PAPER.md §8.3, experiment 1).

use super::{Controller, Setpoint, wrap_angle};
use crate::error::{Error, non_negative, positive};
use crate::model::{Command, State};

/// Yaw PD working in degrees with a stick output, as on the paper's test stand (docs/PAPER.md §8.3):
///
/// ```text
/// u  = sat((K_p e_deg + K_d ė_deg)/full_scale, ±1)    (stick, 1 = full deflection)
/// U4 = u · U4,max
/// ```
/// with e = ψ_d − ψ in degrees. Experiment 1 uses K_p = 5, K_d = 1, full_scale = 100 (percent
/// stick). Only the yaw angle and yaw rate of the measured state are read, so the same
/// controller drives the 1-DoF stand and the full vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct StandPd {
    kp: f64,
    kd: f64,
    full_scale: f64,
    u4_max: f64,
    name: String,
}

impl StandPd {
    /// A stand PD; `kp` in %stick/deg, `kd` in %stick/(deg/s) when `full_scale` = 100, `u4_max`
    /// in N m (OS4 with r_tw = 2: 0.153, docs/PAPER.md §3.3).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a negative or non-finite gain (e = ψ_d − ψ, so a
    /// positive gain is stabilising) or a non-positive scale or authority.
    pub fn new(kp: f64, kd: f64, full_scale: f64, u4_max: f64) -> Result<Self, Error> {
        non_negative("kp", kp)?;
        non_negative("kd", kd)?;
        positive("full_scale", full_scale)?;
        positive("u4_max", u4_max)?;
        Ok(Self {
            kp,
            kd,
            full_scale,
            u4_max,
            name: format!("PD stand (Kp {kp}, Kd {kd})"),
        })
    }

    /// Experiment 1's PD: K_p = 5, K_d = 1, percent stick (Erginer & Altuğ §5; docs/PAPER.md §8.3).
    ///
    /// # Errors
    /// As [`StandPd::new`].
    pub fn experiment1(u4_max: f64) -> Result<Self, Error> {
        Self::new(5.0, 1.0, 100.0, u4_max)
    }
}

impl Controller for StandPd {
    fn name(&self) -> &str {
        &self.name
    }

    fn update(&mut self, measured: &State, sp: &Setpoint, _dt: f64) -> Result<Command, Error> {
        let e = wrap_angle(sp.yaw - measured.attitude.z).to_degrees();
        let ed = (sp.yaw_rate - measured.euler_rates().z).to_degrees();
        let stick = ((self.kp * e + self.kd * ed) / self.full_scale).clamp(-1.0, 1.0);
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
    fn gains_are_validated() {
        assert!(matches!(
            StandPd::new(f64::NAN, 1.0, 100.0, 0.153),
            Err(Error::InvalidParameter { name: "kp", .. })
        ));
        assert!(matches!(
            StandPd::new(5.0, -1.0, 100.0, 0.153),
            Err(Error::InvalidParameter { name: "kd", .. })
        ));
    }

    #[test]
    fn stick_is_percent_and_saturates() {
        let mut c = StandPd::experiment1(0.153).unwrap();
        let sp = Setpoint::hold(Vector3::zeros(), 10f64.to_radians());
        let u = c.update(&State::default(), &sp, 0.001).unwrap();
        assert!((u.u4 - 0.5 * 0.153).abs() < 1e-12); // 5·10° = 50 % stick
        let sp = Setpoint::hold(Vector3::zeros(), 50f64.to_radians());
        assert!((c.update(&State::default(), &sp, 0.001).unwrap().u4 - 0.153).abs() < 1e-12);
    }
}
