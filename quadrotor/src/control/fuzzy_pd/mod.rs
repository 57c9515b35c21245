//! The hybrid fuzzy PD controller of Erginer & Altuğ §3.2 (digest §5.2–5.5).
//!
//! # Usage
//!
//! ```
//! use quadrotor::control::{HybridFuzzyPd, Module};
//! use quadrotor::study::ControllerKind;
//! use quadrotor::{FlightMetrics, Scenario};
//! # fn main() -> Result<(), quadrotor::Error> {
//! let mut scenario = Scenario::simulation1();
//! scenario.duration = 0.5;
//! // Directly …
//! let mut fuzzy = HybridFuzzyPd::reproduction(&scenario.params)?;
//! let run = scenario.run(&mut fuzzy)?;
//! // … or by kind (the PD and fuzzy presets the reproduction compares).
//! let same = scenario.run_kind(ControllerKind::Fuzzy)?;
//! assert_eq!(run.state, same.state);
//! let _metrics = FlightMetrics::from_trajectory(&run);
//! // A module's control surface at normalised inputs (e_n, ė_n) ∈ [−1, 1]²:
//! let u = fuzzy.surface(Module::Yaw, 0.5, 0.0)?;
//! assert!((u - 0.444).abs() < 0.01);
//! # Ok(())
//! # }
//! ```
//!
//! Whole-scenario helpers (PD vs fuzzy comparisons, Table 4 over seeds) are in
//! [`crate::study`]: [`ControllerKind`](crate::study::ControllerKind),
//! [`compare_flight`](crate::study::compare_flight),
//! [`compare_stand`](crate::study::compare_stand) and [`table4`](crate::study::table4).
//!
//! # Structure
//!
//! Six modules, each a `fuzzy` engine with inputs (e, ė) normalised by the Table-3 scale factors
//! and saturated to ±1, and output u ∈ [−1, 1] (digest §5.2–5.4):
//!
//! ```text
//! e = actual − desired (every loop),  e_n = sat(K_p e), ė_n = sat(K_d ė)
//! altitude  U1  = m (g − G_z f_z)/(Cθ Cφ)        G_z = g;  scales (1, 1) for z ≥ 0.05 m, (20, 20) below
//!                                                (reproduction preset: |z − z_d| in place of z)
//! y         φ_d = +φ_max f_y                     (reading B; reading A: eqs. (19)–(20) PD)
//! x         θ_d = −θ_max f_x                     (reading B; reading A: eq. (23) corrected PD)
//! rates     φ̇_d = κ K_py ė_y/√(1 − u_y²),  θ̇_d = −κ K_px ė_x/√(1 − u_x²)    eqs. (21)/(24), classical PD
//! roll      U2  = −G_φ f_φ(φ − φ_d, φ̇ − φ̇_d)       G_φ = G_θ = (r_tw − 1) m g/2
//! pitch     U3  = −G_θ f_θ(θ − θ_d, θ̇ − θ̇_d)
//! yaw       U4  = −G_ψ f_ψ(ψ − ψ_d, ψ̇ − ψ̇_d)       G_ψ = (r_tw − 1) m g d/b
//! ```
//!
//! The minus signs follow from the reconstructed Table 2: f has the sign of e + ė, and
//! e = actual − desired (digest §5.3).
//!
//! All six modules share one normalised rule base (Table 1 sets with the P erratum, the
//! reconstructed Table 2, min/min/max, bisector on 1001 points). Each ships as its own RON file
//! in `quadrotor/rules/` (embedded with `include_str!`; see [`RuleTexts`] to load others), so a
//! single loop can be changed without touching the rest. The two altitude rule bases of the
//! paper differ only in their input scales, so both use `altitude.ron`.

mod config;
mod controller;
mod rules;
mod vocabulary;

pub use config::{AltitudeSwitch, FuzzyScale, HybridConfig, OutputGains, Reading};
pub use controller::HybridFuzzyPd;
pub(crate) use rules::FuzzyModule;
pub use rules::RuleTexts;
pub use vocabulary::{Action, Level, Module, PdInput, PdOutput};
