//! The 12-element rigid-body state and its frames (docs/PAPER.md §1).

use nalgebra::{Matrix3, SVector, Vector3};
use serde::{Deserialize, Serialize};

/// Rigid-body state of the vehicle.
///
/// Frames (docs/PAPER.md §1): inertial frame A with z up; body frame B with x forward, y left, z up.
/// Euler angles are ZYX: R = Rz(ψ) Ry(θ) Rx(φ), mapping body vectors into A (eq. (1)–(2)).
/// The vector layout of [`State::to_vector`] is
/// `[x, y, z, ẋ, ẏ, ż, φ, θ, ψ, p, q, r]`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct State {
    /// Position (x, y, z) of the CoG in frame A, m.
    pub position: Vector3<f64>,
    /// Velocity (ẋ, ẏ, ż) in frame A, m/s.
    pub velocity: Vector3<f64>,
    /// Euler angles (φ roll, θ pitch, ψ yaw), ZYX order, rad.
    pub attitude: Vector3<f64>,
    /// Body rates ω = (p, q, r) in frame B, rad/s (in both models; see [`State::euler_rates`]).
    pub body_rates: Vector3<f64>,
}

/// One scalar component of a [`State`], in vector-layout order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[allow(missing_docs)] // the variant names are the documentation; see `name()`.
pub enum StateField {
    X,
    Y,
    Z,
    Vx,
    Vy,
    Vz,
    Roll,
    Pitch,
    Yaw,
    P,
    Q,
    R,
}

impl StateField {
    /// All fields in vector-layout order.
    pub const ALL: [Self; 12] = [
        Self::X,
        Self::Y,
        Self::Z,
        Self::Vx,
        Self::Vy,
        Self::Vz,
        Self::Roll,
        Self::Pitch,
        Self::Yaw,
        Self::P,
        Self::Q,
        Self::R,
    ];

    /// Index in the vector layout of [`State::to_vector`].
    #[must_use]
    pub fn index(self) -> usize {
        self as usize
    }

    /// Dotted name used in error messages, e.g. `attitude.pitch`.
    #[must_use]
    pub fn name(self) -> &'static str {
        [
            "position.x",
            "position.y",
            "position.z",
            "velocity.x",
            "velocity.y",
            "velocity.z",
            "attitude.roll",
            "attitude.pitch",
            "attitude.yaw",
            "body_rates.p",
            "body_rates.q",
            "body_rates.r",
        ][self.index()]
    }
}

impl State {
    /// A state at rest at `position` with yaw `yaw` (rad), level.
    #[must_use]
    pub fn at_rest(position: Vector3<f64>, yaw: f64) -> Self {
        Self {
            position,
            attitude: Vector3::new(0.0, 0.0, yaw),
            ..Self::default()
        }
    }

    /// The 12-vector `[x, y, z, ẋ, ẏ, ż, φ, θ, ψ, p, q, r]`.
    #[must_use]
    pub fn to_vector(&self) -> SVector<f64, 12> {
        let mut v = SVector::<f64, 12>::zeros();
        v.fixed_rows_mut::<3>(0).copy_from(&self.position);
        v.fixed_rows_mut::<3>(3).copy_from(&self.velocity);
        v.fixed_rows_mut::<3>(6).copy_from(&self.attitude);
        v.fixed_rows_mut::<3>(9).copy_from(&self.body_rates);
        v
    }

    /// Inverse of [`State::to_vector`].
    #[must_use]
    pub fn from_vector(v: &SVector<f64, 12>) -> Self {
        Self {
            position: v.fixed_rows::<3>(0).into_owned(),
            velocity: v.fixed_rows::<3>(3).into_owned(),
            attitude: v.fixed_rows::<3>(6).into_owned(),
            body_rates: v.fixed_rows::<3>(9).into_owned(),
        }
    }

    /// The scalar value of one field.
    #[must_use]
    pub fn get(&self, field: StateField) -> f64 {
        let i = field.index();
        match i / 3 {
            0 => self.position[i % 3],
            1 => self.velocity[i % 3],
            2 => self.attitude[i % 3],
            _ => self.body_rates[i % 3],
        }
    }

    /// Sets the scalar value of one field.
    pub fn set(&mut self, field: StateField, value: f64) {
        let i = field.index();
        match i / 3 {
            0 => self.position[i % 3] = value,
            1 => self.velocity[i % 3] = value,
            2 => self.attitude[i % 3] = value,
            _ => self.body_rates[i % 3] = value,
        }
    }

    /// The first field that is NaN or infinite, if any.
    #[must_use]
    pub fn first_non_finite(&self) -> Option<StateField> {
        StateField::ALL
            .into_iter()
            .find(|&f| !self.get(f).is_finite())
    }

    /// Rotation matrix R = Rz(ψ) Ry(θ) Rx(φ) (body → inertial), Erginer & Altuğ eq. (2).
    #[must_use]
    pub fn rotation(&self) -> Matrix3<f64> {
        rotation(&self.attitude)
    }

    /// Euler rates η̇ = E(η) ω (ZYX), the corrected eq. (4) (docs/PAPER.md §2).
    #[must_use]
    pub fn euler_rates(&self) -> Vector3<f64> {
        euler_rates(&self.attitude, &self.body_rates)
    }
}

/// R = Rz(ψ) Ry(θ) Rx(φ) for η = (φ, θ, ψ), entry by entry as eq. (2) of Erginer & Altuğ.
#[must_use]
pub fn rotation(eta: &Vector3<f64>) -> Matrix3<f64> {
    let (sf, cf) = eta.x.sin_cos();
    let (st, ct) = eta.y.sin_cos();
    let (sp, cp) = eta.z.sin_cos();
    Matrix3::new(
        cp * ct,
        cp * st * sf - sp * cf,
        cp * st * cf + sp * sf,
        sp * ct,
        sp * st * sf + cp * cf,
        sp * st * cf - cp * sf,
        -st,
        ct * sf,
        ct * cf,
    )
}

/// Euler rates from body rates, corrected eq. (4) (docs/PAPER.md §2, ZYX):
/// φ̇ = p + (q Sφ + r Cφ) Tθ, θ̇ = q Cφ − r Sφ, ψ̇ = (q Sφ + r Cφ)/Cθ. Singular at θ = ±90°.
#[must_use]
pub fn euler_rates(eta: &Vector3<f64>, omega: &Vector3<f64>) -> Vector3<f64> {
    let (sf, cf) = eta.x.sin_cos();
    let ct = eta.y.cos();
    let tt = eta.y.tan();
    let qs = omega.y * sf + omega.z * cf;
    Vector3::new(omega.x + qs * tt, omega.y * cf - omega.z * sf, qs / ct)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    #[test]
    fn vector_round_trip() {
        let s = State {
            position: Vector3::new(1.0, 2.0, 3.0),
            velocity: Vector3::new(4.0, 5.0, 6.0),
            attitude: Vector3::new(7.0, 8.0, 9.0),
            body_rates: Vector3::new(10.0, 11.0, 12.0),
        };
        assert_eq!(State::from_vector(&s.to_vector()), s);
        for (i, f) in StateField::ALL.into_iter().enumerate() {
            assert_eq!(s.get(f), (i + 1) as f64);
        }
    }

    #[test]
    fn rotation_is_zyx() {
        let eta = Vector3::new(0.3, -0.2, 1.1);
        let r = Rotation3::from_euler_angles(eta.x, eta.y, eta.z);
        assert!((rotation(&eta) - r.matrix()).norm() < 1e-15);
    }

    #[test]
    fn non_finite_field_is_named() {
        let mut s = State::default();
        s.attitude.y = f64::NAN;
        assert_eq!(
            s.first_non_finite().map(StateField::name),
            Some("attitude.pitch")
        );
    }
}
