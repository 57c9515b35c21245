//! The hybrid fuzzy PD controller of Erginer & Altuğ §3.2 (docs/PAPER.md §5.2–5.5): the typed
//! vocabulary of its modules, their rule files, the configuration and presets, and the
//! controller (documented on [`HybridFuzzyPd`]).

mod config;
mod controller;
mod rules;
mod vocabulary;

pub use config::{AltitudeSwitch, FuzzyScale, HybridConfig, OutputGains, Reading};
pub use controller::HybridFuzzyPd;
pub(crate) use rules::FuzzyModule;
pub use rules::RuleTexts;
pub use vocabulary::{Action, Level, Module, PdInput, PdOutput};
