//! The corrected PD controller of Erginer & Altuğ §3.1 (docs/PAPER.md §5.1).

use serde::{Deserialize, Serialize};

use super::{Controller, Setpoint, wrap_angle};
use crate::error::{Error, non_negative, positive};
use crate::model::{Command, QuadrotorParams, State};

/// Proportional and derivative gain of one loop; units per loop are given on [`PdConfig`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PdGains {
    /// Proportional gain K_p.
    pub kp: f64,
    /// Derivative gain K_d.
    pub kd: f64,
}

impl PdGains {
    /// `PdGains { kp, kd }`.
    #[must_use]
    pub const fn new(kp: f64, kd: f64) -> Self {
        Self { kp, kd }
    }
}

/// How the x/y outer loops are scaled in eqs. (20)–(25) (docs/PAPER.md §2, rows (20)–(21)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Kappa {
    /// κ = m/U1 ("combine U1 and m with the constants"), the default; ≈ 1/g at hover.
    #[default]
    ThrustScaled,
    /// κ = 1: the gains are taken as already scaled.
    Unity,
}

/// Gains and limits of [`PdController`] (Erginer & Altuğ Table 3; docs/PAPER.md §5.5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PdConfig {
    /// Altitude loop, eq. (16) corrected: K_p in 1/s², K_d in 1/s (z̈ = −K_p e_z − K_d ė_z).
    pub z: PdGains,
    /// x loop → θ_d, eqs. (23)–(24) corrected: K_p in 1/s², K_d in 1/s (scaled by κ).
    pub x: PdGains,
    /// y loop → φ_d, eqs. (19)–(21): K_p in 1/s², K_d in 1/s (scaled by κ).
    pub y: PdGains,
    /// Roll loop → U2, eq. (17): K_p in N/rad, K_d in N s/rad.
    pub roll: PdGains,
    /// Pitch loop → U3, eq. (17): K_p in N/rad, K_d in N s/rad.
    pub pitch: PdGains,
    /// Yaw loop → U4, eq. (17): K_p in N m/rad, K_d in N m s/rad.
    pub yaw: PdGains,
    /// Scaling of the x/y loops.
    pub kappa: Kappa,
    /// Tilt clamp φ_max = θ_max on the desired angles, rad. Default 30° (a safety clamp, not in the
    /// paper; it does not bind in Simulations 1/2, docs/PAPER.md §5.1).
    pub max_tilt: f64,
}

impl PdConfig {
    /// Table 3 as printed (docs/PAPER.md §5.5): pitch (3048.9, 15), y (0.05, 0.05).
    #[must_use]
    pub fn paper_literal() -> Self {
        Self {
            z: PdGains::new(2.0, 2.0),         // Erginer & Altuğ, Table 3
            x: PdGains::new(0.45, 1.0),        // Table 3, "θ_d" row
            y: PdGains::new(0.05, 0.05), // Table 3, "φ_d" row (OCR-damaged, docs/PAPER.md §5.5)
            roll: PdGains::new(31.8, 10.0), // Table 3
            pitch: PdGains::new(3048.9, 15.0), // Table 3 (suspicious, docs/PAPER.md §5.5)
            yaw: PdGains::new(0.008, 0.01), // Table 3
            kappa: Kappa::ThrustScaled,
            max_tilt: 30f64.to_radians(),
        }
    }

    /// The symmetric reading of Table 3 (docs/PAPER.md §5.5): pitch = roll = (31.8, 10), y = x = (0.45, 1).
    /// Reproduces the paper's 7.1 s for Simulation 1 (docs/PAPER.md §8.1).
    #[must_use]
    pub fn paper_symmetric() -> Self {
        Self {
            pitch: PdGains::new(31.8, 10.0),
            y: PdGains::new(0.45, 1.0),
            ..Self::paper_literal()
        }
    }
}

/// The corrected PD controller of Erginer & Altuğ §3.1 (docs/PAPER.md §5.1).
///
/// ```text
/// e = actual − desired (position loops),  κ = m/U1
/// U1  = m [g − K_pz e_z − K_dz ė_z]/(Cθ Cφ)                        eq. (16) corrected
/// u_y = κ (K_py e_y + K_dy ė_y),  φ_d = asin(sat(u_y)),  φ̇_d = κ K_py ė_y/√(1 − u_y²)   (19)–(22)
/// u_x = κ (K_px e_x + K_dx ė_x),  θ_d = −asin(sat(u_x)), θ̇_d = −κ K_px ė_x/√(1 − u_x²)  (23)–(25) corrected
/// U2 = K_pφ(φ_d − φ) + K_dφ(φ̇_d − φ̇), U3 likewise, U4 = K_pψ(ψ_d − ψ) + K_dψ(ψ̇_d − ψ̇)  (17)
/// ```
/// Feedback uses Euler rates (φ̇, θ̇, ψ̇) = E(η) ω, as eq. (17) does. The yaw error is wrapped
/// into (−π, π]. `sat` clamps to ±sin(max_tilt), and the √ uses the clamped u.
#[derive(Debug, Clone, PartialEq)]
pub struct PdController {
    config: PdConfig,
    mass: f64,
    gravity: f64,
    name: String,
}

/// Smallest Cθ Cφ used in eq. (16), so that U1 stays finite near 90° tilt.
const MIN_TILT_COSINE: f64 = 1e-3;
/// Smallest U1 used in κ = m/U1, N.
const MIN_THRUST: f64 = 1e-6;

impl PdController {
    /// A PD controller for a vehicle of `params`, labelled `name` in reports.
    ///
    /// Every gain must be finite and non-negative: with the sign convention above (errors
    /// `actual − desired` in the position loops, `desired − actual` in eq. (17)), a positive
    /// gain is stabilising and a negative one makes its loop diverge.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for invalid params, a negative or non-finite gain (named
    /// e.g. `pitch.kd`) or a max tilt outside (0, 90°).
    pub fn new(
        config: PdConfig,
        params: &QuadrotorParams,
        name: impl Into<String>,
    ) -> Result<Self, Error> {
        params.validate()?;
        let c = &config;
        for (name, gain) in [
            ("z.kp", c.z.kp),
            ("z.kd", c.z.kd),
            ("x.kp", c.x.kp),
            ("x.kd", c.x.kd),
            ("y.kp", c.y.kp),
            ("y.kd", c.y.kd),
            ("roll.kp", c.roll.kp),
            ("roll.kd", c.roll.kd),
            ("pitch.kp", c.pitch.kp),
            ("pitch.kd", c.pitch.kd),
            ("yaw.kp", c.yaw.kp),
            ("yaw.kd", c.yaw.kd),
        ] {
            non_negative(name, gain)?;
        }
        positive("max_tilt", config.max_tilt)?;
        if config.max_tilt >= std::f64::consts::FRAC_PI_2 {
            return Err(Error::InvalidParameter {
                name: "max_tilt",
                value: config.max_tilt,
                reason: "must be below 90°",
            });
        }
        Ok(Self {
            config,
            mass: params.mass,
            gravity: params.gravity,
            name: name.into(),
        })
    }

    /// The `paper_symmetric` preset, named `"PD (paper_symmetric)"`.
    ///
    /// # Errors
    /// As [`PdController::new`].
    pub fn paper_symmetric(params: &QuadrotorParams) -> Result<Self, Error> {
        Self::new(PdConfig::paper_symmetric(), params, "PD (paper_symmetric)")
    }

    /// The `paper_literal` preset, named `"PD (paper_literal)"`.
    ///
    /// # Errors
    /// As [`PdController::new`].
    pub fn paper_literal(params: &QuadrotorParams) -> Result<Self, Error> {
        Self::new(PdConfig::paper_literal(), params, "PD (paper_literal)")
    }

    /// The gains.
    #[must_use]
    pub fn config(&self) -> &PdConfig {
        &self.config
    }

    /// Desired tilt and its rate from a position loop, eqs. (19)–(25) corrected.
    /// Returns (asin(sat u), κ K_p ė/√(1 − sat(u)²)); the caller applies the x-channel sign.
    fn tilt(&self, g: &PdGains, kappa: f64, e: f64, ed: f64) -> (f64, f64) {
        let lim = self.config.max_tilt.sin();
        let u = (kappa * (g.kp * e + g.kd * ed)).clamp(-lim, lim);
        let delta = 1.0 - u * u; // eq. (22)/(25) corrected: Δ = 1 − u²  (≥ cos² max_tilt)
        (u.asin(), kappa * g.kp * ed / delta.sqrt())
    }
}

impl Controller for PdController {
    fn name(&self) -> &str {
        &self.name
    }

    fn update(&mut self, measured: &State, sp: &Setpoint, _dt: f64) -> Result<Command, Error> {
        let c = &self.config;
        let e = measured.position - sp.position;
        let ed = measured.velocity - sp.velocity;
        let eta = measured.attitude;
        let eta_dot = measured.euler_rates();
        let tilt_cos = (eta.x.cos() * eta.y.cos()).max(MIN_TILT_COSINE);
        // eq. (16), sign corrected (docs/PAPER.md §2): U1 = m[g − K_pz e_z − K_dz ė_z]/(CθCφ).
        let u1 = self.mass * (self.gravity - c.z.kp * e.z - c.z.kd * ed.z) / tilt_cos;
        let kappa = match c.kappa {
            Kappa::ThrustScaled => self.mass / u1.max(MIN_THRUST),
            Kappa::Unity => 1.0,
        };
        // eqs. (19)–(22): sin φ_d = κ(K_py e_y + K_dy ė_y), since ÿ = −Sφ U1/m at θ = ψ = 0.
        let (phi_d, phi_d_dot) = self.tilt(&c.y, kappa, e.y, ed.y);
        // eqs. (23)–(25), sign corrected: ẍ = +Sθ U1/m, so θ_d = −asin(κ(K_px e_x + K_dx ė_x)).
        let (theta_d, theta_d_dot) = self.tilt(&c.x, kappa, e.x, ed.x);
        let (theta_d, theta_d_dot) = (-theta_d, -theta_d_dot);
        // eq. (17): error = desired − actual.
        let u2 = c.roll.kp * (phi_d - eta.x) + c.roll.kd * (phi_d_dot - eta_dot.x);
        let u3 = c.pitch.kp * (theta_d - eta.y) + c.pitch.kd * (theta_d_dot - eta_dot.y);
        let u4 = c.yaw.kp * wrap_angle(sp.yaw - eta.z) + c.yaw.kd * (sp.yaw_rate - eta_dot.z);
        Ok(Command { u1, u2, u3, u4 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn pd() -> PdController {
        PdController::paper_symmetric(&QuadrotorParams::os4()).unwrap()
    }

    #[test]
    fn at_the_set_point_it_commands_hover() {
        let p = QuadrotorParams::os4();
        let s = State::at_rest(Vector3::new(1.0, 2.0, 3.0), 0.1);
        let c = pd()
            .update(&s, &Setpoint::hold(s.position, 0.1), 0.001)
            .unwrap();
        assert!((c.u1 - p.mass * p.gravity).abs() < 1e-12);
        assert_eq!([c.u2, c.u3, c.u4], [0.0; 3]);
    }

    #[test]
    fn outer_loop_signs_follow_the_corrected_equations() {
        // Goal at +x and +y: need θ > 0 (U3 > 0, docs/PAPER.md §2, erratum (23)) and φ < 0 (U2 < 0).
        let s = State::default();
        let c = pd()
            .update(&s, &Setpoint::hold(Vector3::new(1.0, 1.0, 0.0), 0.0), 0.001)
            .unwrap();
        assert!(c.u3 > 0.0 && c.u2 < 0.0, "{c:?}");
        // Goal above: more thrust than hover (erratum (16)).
        let c = pd()
            .update(&s, &Setpoint::hold(Vector3::new(0.0, 0.0, 1.0), 0.0), 0.001)
            .unwrap();
        assert!(c.u1 > 0.65 * 9.81);
        // Yaw set point above ψ: U4 > 0.
        let c = pd()
            .update(&s, &Setpoint::hold(Vector3::zeros(), 0.2), 0.001)
            .unwrap();
        assert!((c.u4 - 0.008 * 0.2).abs() < 1e-15);
    }

    #[test]
    fn desired_tilt_is_clamped() {
        let s = State::default();
        let mut pd = pd();
        let far = Setpoint::hold(Vector3::new(0.0, -1e6, 0.0), 0.0);
        let c = pd.update(&s, &far, 0.001).unwrap();
        assert!((c.u2 - 31.8 * 30f64.to_radians()).abs() < 1e-9, "{c:?}");
    }

    #[test]
    fn invalid_gains_are_rejected_by_name() {
        // Before the check, a NaN gain surfaced as `Diverged` at t = 0 and a negative one
        // diverged silently.
        let p = QuadrotorParams::os4();
        let with = |f: fn(&mut PdConfig)| {
            let mut cfg = PdConfig::paper_symmetric();
            f(&mut cfg);
            PdController::new(cfg, &p, "x")
        };
        assert!(matches!(
            with(|c| c.pitch.kd = f64::NAN),
            Err(Error::InvalidParameter {
                name: "pitch.kd",
                ..
            })
        ));
        assert!(matches!(
            with(|c| c.z.kp = -2.0),
            Err(Error::InvalidParameter { name: "z.kp", value, .. }) if value == -2.0
        ));
        assert!(matches!(
            with(|c| c.yaw.kp = f64::INFINITY),
            Err(Error::InvalidParameter { name: "yaw.kp", .. })
        ));
        assert!(
            with(|c| c.x.kd = 0.0).is_ok(),
            "a zero gain switches a term off"
        );
    }

    #[test]
    fn invalid_tilt_is_rejected() {
        let cfg = PdConfig {
            max_tilt: 2.0,
            ..PdConfig::paper_symmetric()
        };
        assert!(PdController::new(cfg, &QuadrotorParams::os4(), "x").is_err());
    }
}
