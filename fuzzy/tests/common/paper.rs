//! The fuzzy PD rule base of Erginer & Altuğ, built in code.
//!
//! Shared by the `fuzzy` tests, `examples/fuzzy_pd.rs` and `benches/engine.rs` (through
//! `#[path]`), so that all of them use one definition.
//!
//! - Membership functions: the paper's Table 1 with the erratum of
//!   docs/PAPER.md (§2: input P has c = +0.275, not −0.275). NB/PB are two-sided
//!   Gaussians with a flat outer shoulder (MATLAB `gauss2mf` with c = ∓∞).
//! - Rules: the reconstructed Table 2 of docs/PAPER.md (§5.3), out = clamp(i_e + i_de, −3, 3) with
//!   i ∈ {NB: −2, N: −1, Z: 0, P: 1, PB: 2} and out ∈ {NB: −3, …, PB: 3}; it matches the one
//!   rule the paper states (e = N, de = PB → PS).
//! - Operators: AND = min, implication = min, aggregation = max (MATLAB's defaults, docs/PAPER.md §5.3);
//!   defuzzification by bisector ("mean-area").

#![allow(dead_code, unreachable_pub)]

use fuzzy::defuzz::{DefuzzifierKind, Sampling};
use fuzzy::term::{Gaussian, GaussianProduct, Shape};
use fuzzy::{Engine, EngineBuilder, Error, InputVariable, OutputVariable, ShapeError};

/// Input term names, in the order of Table 1, with their index i in the sum table.
pub const INPUT_TERMS: [(&str, i32); 5] = [("NB", -2), ("N", -1), ("Z", 0), ("P", 1), ("PB", 2)];
/// Output term names, index −3..=3.
pub const OUTPUT_TERMS: [&str; 7] = ["NB", "NM", "NS", "Z", "PS", "PM", "PB"];

/// NB-style shoulder: 1 up to `mean`, then a Gaussian tail (gauss2mf with c1 = −∞).
fn shoulder_left(mean: f64, sd: f64) -> Result<Shape, ShapeError> {
    Ok(GaussianProduct::new(f64::NEG_INFINITY, f64::INFINITY, mean, sd)?.into())
}

/// PB-style shoulder: a Gaussian tail up to `mean`, then 1 (gauss2mf with c2 = +∞).
fn shoulder_right(mean: f64, sd: f64) -> Result<Shape, ShapeError> {
    Ok(GaussianProduct::new(mean, sd, f64::INFINITY, f64::INFINITY)?.into())
}

fn gauss(mean: f64, sd: f64) -> Result<Shape, ShapeError> {
    Ok(Gaussian::new(mean, sd)?.into())
}

/// One normalised input on [−1, 1] with the Table-1 input sets.
pub fn input(name: &str) -> Result<InputVariable, ShapeError> {
    Ok(InputVariable::new(name, -1.0, 1.0)
        .term("NB", shoulder_left(-0.7, 0.18)?) // Table 1: c = −∞, −0.7; σ = ∞, 0.18
        .term("N", gauss(-0.275, 0.18)?) // Table 1
        .term("Z", gauss(0.0, 0.015)?) // Table 1 (narrow Z, kept literal: docs/PAPER.md §2)
        .term("P", gauss(0.275, 0.18)?) // Table 1 with the erratum c = +0.275
        .term("PB", shoulder_right(0.7, 0.18)?)) // Table 1
}

/// The normalised output on [−1, 1] with the Table-1 output sets.
pub fn output(
    sampling: Sampling,
    defuzzifier: DefuzzifierKind,
) -> Result<OutputVariable, ShapeError> {
    Ok(OutputVariable::new("u", -1.0, 1.0)
        .term("NB", shoulder_left(-0.9, 0.15)?) // Table 1
        .term("NM", gauss(-0.55, 0.15)?) // Table 1
        .term("NS", gauss(-0.2, 0.15)?) // Table 1
        .term("Z", gauss(0.0, 0.006)?) // Table 1 (narrow Z, kept literal)
        .term("PS", gauss(0.2, 0.15)?) // Table 1
        .term("PM", gauss(0.55, 0.15)?) // Table 1
        .term("PB", shoulder_right(0.9, 0.15)?) // Table 1
        .sampling(sampling)
        .defuzzifier(defuzzifier))
}

/// The 25 rules of the reconstructed Table 2, as rule text.
pub fn rules() -> Vec<String> {
    let mut rules = Vec::new();
    for (e, ie) in INPUT_TERMS {
        for (de, ide) in INPUT_TERMS {
            let out = OUTPUT_TERMS[((ie + ide).clamp(-3, 3) + 3) as usize];
            rules.push(format!("if e is {e} and de is {de} then u is {out}"));
        }
    }
    rules
}

/// The builder for the paper controller with the given output sampling and defuzzifier.
pub fn builder(
    sampling: Sampling,
    defuzzifier: DefuzzifierKind,
) -> Result<EngineBuilder, ShapeError> {
    let mut b = Engine::builder()
        .name("erginer_altug_fuzzy_pd")
        .input(input("e")?)
        .input(input("de")?)
        .output(output(sampling, defuzzifier)?);
    for r in rules() {
        b = b.rule(r);
    }
    Ok(b)
}

/// The paper controller: bisector on the default grid (1001 points including both ends).
pub fn engine() -> Result<Engine, Error> {
    builder(
        Sampling::default(),
        DefuzzifierKind::Bisector(Default::default()),
    )?
    .build()
}

/// The paper controller with exact inference (`Sampling::exact()`) and `defuzzifier`.
pub fn exact(defuzzifier: DefuzzifierKind) -> Result<Engine, Error> {
    builder(Sampling::exact(), defuzzifier)?.build()
}

/// The centres of the Table-1 output sets (docs/PAPER.md §2), NB … PB: the constants of the
/// zero-order Takagi–Sugeno version.
pub const OUTPUT_CENTRES: [f64; 7] = [-0.9, -0.55, -0.2, 0.0, 0.2, 0.55, 0.9];

/// A zero-order Takagi–Sugeno version of the paper controller: the same inputs and 25 rules,
/// each output set replaced by the constant at its centre, weighted average (MATLAB
/// `wtaver`). Not the paper's controller: a benchmark and test subject (issue 10).
pub fn takagi_sugeno() -> Result<Engine, Error> {
    let mut out =
        OutputVariable::new("u", -1.0, 1.0).defuzzifier(fuzzy::defuzz::WeightedAverage::default());
    for (name, c) in OUTPUT_TERMS.iter().zip(OUTPUT_CENTRES) {
        out = out.function(*name, fuzzy::term::Function::constant(c)?);
    }
    let mut b = Engine::builder()
        .name("erginer_altug_fuzzy_pd_ts")
        .input(input("e")?)
        .input(input("de")?)
        .output(out);
    for r in rules() {
        b = b.rule(r);
    }
    b.build()
}
