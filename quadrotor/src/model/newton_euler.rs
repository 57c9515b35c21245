//! The full Newton–Euler model (docs/PAPER.md §3.1) and the paper-form model (docs/PAPER.md §3.2).

use nalgebra::{SVector, Vector3};

use super::state::euler_rates;
use super::{Actuation, Dynamics, GyroSign, QuadrotorParams};

/// Full rigid-body model (docs/PAPER.md §3.1), errata of eqs. (4), (9)–(12) applied.
///
/// ```text
/// m v̇ = −m g e_z + R(η) e_z U1                                    eqs. (3), (12)–(14)
/// ṗ = ((I_y − I_z) q r − J_r Ω q + l U2)/I_x                      eqs. (5)–(8), (9) corrected
/// q̇ = ((I_z − I_x) p r + J_r Ω p + l U3)/I_y                      (10) corrected
/// ṙ = ((I_x − I_y) p q + U4)/I_z                                  (11) corrected
/// η̇ = E(η) ω                                                      (4) corrected
/// ```
/// where Ω is Ω_s (or −Ω_s under [`GyroSign::PaperLiteral`]). Euler order ZYX.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonEuler {
    /// Physical parameters.
    pub params: QuadrotorParams,
    /// Gyroscopic sign convention.
    pub gyro_sign: GyroSign,
}

/// Corrected paper-form model (docs/PAPER.md §3.2), eqs. (9)–(14):
///
/// ```text
/// φ̈ = θ̇ ψ̇ (I_y − I_z)/I_x − (J_r/I_x) θ̇ Ω + (l/I_x) U2
/// θ̈ = φ̇ ψ̇ (I_z − I_x)/I_y + (J_r/I_y) φ̇ Ω + (l/I_y) U3
/// ψ̈ = φ̇ θ̇ (I_x − I_y)/I_z + U4/I_z
/// ```
/// The model is integrated on (η, η̇) exactly as printed; the state still carries body rates
/// ω = E⁻¹(η) η̇, so a controller reading [`State::euler_rates`](super::State::euler_rates) sees
/// the model's own η̇. (Eqs. (9)–(11) write Euler-angle accelerations where Euler's equation gives
/// body-rate derivatives; this is the paper's near-hover simplification, docs/PAPER.md §2 row (9).)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperForm {
    /// Physical parameters.
    pub params: QuadrotorParams,
    /// Gyroscopic sign convention.
    pub gyro_sign: GyroSign,
}

/// Linear acceleration: −g e_z + R e_z U1/m (eq. (3); third column of R from eq. (2), which
/// fixes the Sφ/Cφ swap of eq. (12)).
fn linear_acceleration(p: &QuadrotorParams, eta: &Vector3<f64>, u1: f64) -> Vector3<f64> {
    let (sf, cf) = eta.x.sin_cos();
    let (st, ct) = eta.y.sin_cos();
    let (sp, cp) = eta.z.sin_cos();
    let a = u1 / p.mass;
    Vector3::new(
        (cp * st * cf + sp * sf) * a, // eq. (12) corrected
        (sp * st * cf - cp * sf) * a, // eq. (13)
        ct * cf * a - p.gravity,      // eq. (14)
    )
}

/// Rotational acceleration from the corrected Euler equations (shared by both forms, which
/// differ only in what the rate triple means).
fn angular_acceleration(
    p: &QuadrotorParams,
    gyro: GyroSign,
    w: &Vector3<f64>,
    u: &Actuation,
) -> Vector3<f64> {
    let i = &p.inertia;
    let jo = p.rotor_inertia * gyro.gyro_speed(u.signed_speed);
    let c = &u.command;
    Vector3::new(
        ((i.y - i.z) * w.y * w.z - jo * w.y + p.arm_length * c.u2) / i.x,
        ((i.z - i.x) * w.x * w.z + jo * w.x + p.arm_length * c.u3) / i.y,
        ((i.x - i.y) * w.x * w.y + c.u4) / i.z,
    )
}

fn assemble(
    v: Vector3<f64>,
    a: Vector3<f64>,
    eta_dot: Vector3<f64>,
    wd: Vector3<f64>,
) -> SVector<f64, 12> {
    let mut d = SVector::<f64, 12>::zeros();
    d.fixed_rows_mut::<3>(0).copy_from(&v);
    d.fixed_rows_mut::<3>(3).copy_from(&a);
    d.fixed_rows_mut::<3>(6).copy_from(&eta_dot);
    d.fixed_rows_mut::<3>(9).copy_from(&wd);
    d
}

impl Dynamics<12> for NewtonEuler {
    type Input = Actuation;

    fn derivative(&self, _t: f64, x: &SVector<f64, 12>, u: &Actuation) -> SVector<f64, 12> {
        let v = x.fixed_rows::<3>(3).into_owned();
        let eta = x.fixed_rows::<3>(6).into_owned();
        let w = x.fixed_rows::<3>(9).into_owned();
        let a = linear_acceleration(&self.params, &eta, u.command.u1);
        let wd = angular_acceleration(&self.params, self.gyro_sign, &w, u);
        assemble(v, a, euler_rates(&eta, &w), wd)
    }
}

impl Dynamics<12> for PaperForm {
    type Input = Actuation;

    fn derivative(&self, _t: f64, x: &SVector<f64, 12>, u: &Actuation) -> SVector<f64, 12> {
        let v = x.fixed_rows::<3>(3).into_owned();
        let eta = x.fixed_rows::<3>(6).into_owned();
        let w = x.fixed_rows::<3>(9).into_owned();
        let a = linear_acceleration(&self.params, &eta, u.command.u1);
        let eta_dot = euler_rates(&eta, &w);
        // Eqs. (9)–(11) corrected: the same right-hand sides with (p, q, r) read as (φ̇, θ̇, ψ̇).
        let eta_ddot = angular_acceleration(&self.params, self.gyro_sign, &eta_dot, u);
        assemble(
            v,
            a,
            eta_dot,
            body_rate_derivative(&eta, &eta_dot, &eta_ddot),
        )
    }
}

/// ω̇ = d/dt (E⁻¹(η) η̇) for ZYX angles, where p = φ̇ − ψ̇ Sθ, q = θ̇ Cφ + ψ̇ Cθ Sφ,
/// r = −θ̇ Sφ + ψ̇ Cθ Cφ. This keeps the paper-form model on (η, η̇) while the state, like
/// every other [`State`](super::State), carries body rates.
fn body_rate_derivative(eta: &Vector3<f64>, d: &Vector3<f64>, dd: &Vector3<f64>) -> Vector3<f64> {
    let (sf, cf) = eta.x.sin_cos();
    let (st, ct) = eta.y.sin_cos();
    let (fd, td, pd) = (d.x, d.y, d.z);
    Vector3::new(
        dd.x - dd.z * st - pd * td * ct,
        dd.y * cf - td * fd * sf + dd.z * ct * sf - pd * td * st * sf + pd * fd * ct * cf,
        -dd.y * sf - td * fd * cf + dd.z * ct * cf - pd * td * st * cf - pd * fd * ct * sf,
    )
}
