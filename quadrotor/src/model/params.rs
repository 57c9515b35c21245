//! Physical parameters of the vehicle (docs/PAPER.md §4.2).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::{Error, positive};

/// Physical parameters of a plus-configuration quadrotor.
///
/// Erginer & Altuğ give no numbers; the default is the Bouabdallah OS4 set (EPFL), which uses the
/// same U-definitions as eq. (15) and reproduces the paper's 7.1 s and Table-4 yaw statistics
/// (docs/PAPER.md §0, §4.2). Sources: Bouabdallah, Noth & Siegwart, IROS 2004; Bouabdallah & Siegwart,
/// ICRA 2005.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuadrotorParams {
    /// Mass m, kg. OS4: 0.65 (docs/PAPER.md §4.2).
    pub mass: f64,
    /// Arm length l (CoG to rotor axis), m. OS4: 0.23 (docs/PAPER.md §4.2; eq. (7) "l").
    pub arm_length: f64,
    /// Principal moments of inertia (I_x, I_y, I_z), kg m²; the body axes are principal axes,
    /// so the inertia tensor is `diag(inertia)`. OS4: (7.5e-3, 7.5e-3, 1.3e-2) (docs/PAPER.md §4.2).
    pub inertia: Vector3<f64>,
    /// Rotor (plus motor) inertia J_r about its spin axis, kg m². OS4: 6e-5 (docs/PAPER.md §4.2; eq. (6)).
    pub rotor_inertia: f64,
    /// Thrust factor b (F_i = b Ω_i²), N s². OS4: 3.13e-5 (docs/PAPER.md §4.2; eq. (15)).
    pub thrust_coeff: f64,
    /// Drag (reaction-torque) factor d (Q_i = d Ω_i²), N m s². OS4: 7.5e-7 (docs/PAPER.md §4.2; eq. (15)).
    pub drag_coeff: f64,
    /// Gravitational acceleration g, m/s². 9.81 (docs/PAPER.md §4.2; eq. (3)).
    pub gravity: f64,
}

impl Default for QuadrotorParams {
    fn default() -> Self {
        Self::os4()
    }
}

impl QuadrotorParams {
    /// The Bouabdallah OS4 parameter set (docs/PAPER.md §4.2).
    #[must_use]
    pub fn os4() -> Self {
        Self {
            mass: 0.65,
            arm_length: 0.23,
            inertia: Vector3::new(7.5e-3, 7.5e-3, 1.3e-2),
            rotor_inertia: 6.0e-5,
            thrust_coeff: 3.13e-5,
            drag_coeff: 7.5e-7,
            gravity: 9.81,
        }
    }

    /// Hover rotor speed squared Ω_h² = m g / (4 b), rad²/s² (docs/PAPER.md §3.3).
    #[must_use]
    pub fn hover_speed_sq(&self) -> f64 {
        self.mass * self.gravity / (4.0 * self.thrust_coeff)
    }

    /// Hover rotor speed Ω_h = √(m g / 4b), rad/s (OS4: 225.7; docs/PAPER.md §3.3).
    #[must_use]
    pub fn hover_speed(&self) -> f64 {
        self.hover_speed_sq().sqrt()
    }

    /// Checks that every parameter is positive and finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<(), Error> {
        positive("mass", self.mass)?;
        positive("arm_length", self.arm_length)?;
        positive("inertia.x", self.inertia.x)?;
        positive("inertia.y", self.inertia.y)?;
        positive("inertia.z", self.inertia.z)?;
        crate::error::non_negative("rotor_inertia", self.rotor_inertia)?;
        positive("thrust_coeff", self.thrust_coeff)?;
        positive("drag_coeff", self.drag_coeff)?;
        positive("gravity", self.gravity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn os4_hover_speed_matches_paper_md() {
        // docs/PAPER.md §3.3: Ω_h = 225.7 rad/s.
        assert!((QuadrotorParams::os4().hover_speed() - 225.7).abs() < 0.05);
    }

    #[test]
    fn validate_names_the_field() {
        let mut p = QuadrotorParams::os4();
        p.inertia.z = -1.0;
        assert!(matches!(
            p.validate(),
            Err(Error::InvalidParameter {
                name: "inertia.z",
                ..
            })
        ));
        assert!(QuadrotorParams::os4().validate().is_ok());
    }
}
