//! The paper's fuzzy PD controller (Erginer & Altuğ, Table 1 with the erratum, reconstructed
//! Table 2): golden values, exact odd symmetry, and continuity with a derived bound.
//!
//! Golden values come from docs/PAPER.md §5.3, computed there with an
//! independent reference implementation (bisector on 1001 samples; MATLAB's snapped bisector
//! on 101 samples in brackets).

// Helpers outside #[test] fns unwrap too (clippy.toml covers only the test fns themselves).
#![allow(clippy::unwrap_used, clippy::panic)]

mod common;

use common::paper;
use fuzzy::Engine;
use fuzzy::defuzz::{Bisector, Centroid, DefuzzifierKind, Sampling};
use proptest::prelude::*;

fn f(engine: &Engine, e: f64, de: f64) -> f64 {
    engine.evaluate(&[e, de]).unwrap()[0]
}

fn matlab() -> Engine {
    paper::builder(
        Sampling::matlab(),
        DefuzzifierKind::Bisector(Bisector::matlab()),
    )
    .unwrap()
    .build()
    .unwrap()
}

fn centroid() -> Engine {
    paper::builder(
        Sampling::default(),
        DefuzzifierKind::Centroid(Centroid::default()),
    )
    .unwrap()
    .build()
    .unwrap()
}

/// (e, de, bisector at 1001 samples, MATLAB bisector at 101 samples), docs/PAPER.md §5.3.
const GOLDEN: [(f64, f64, f64, f64); 9] = [
    (0.0, 0.0, 0.0, 0.0),
    (0.05, 0.0, 0.158, 0.160),
    (0.1, 0.0, 0.218, 0.220),
    (0.3, 0.0, 0.256, 0.260),
    (0.5, 0.0, 0.444, 0.440),
    (1.0, 0.0, 0.518, 0.520),
    (0.5, 0.5, 0.664, 0.660),
    (1.0, 1.0, 0.856, 0.860),
    (1.0, -1.0, 0.0, 0.0),
];

#[test]
fn golden_values_of_paper_md() {
    let (fine, coarse) = (paper::engine().unwrap(), matlab());
    for (e, de, want, want_matlab) in GOLDEN {
        let got = f(&fine, e, de);
        assert!(
            (got - want).abs() <= 0.01,
            "f({e}, {de}) = {got}, docs/PAPER.md {want}"
        );
        let got = f(&coarse, e, de);
        assert!(
            (got - want_matlab).abs() <= 0.01,
            "MATLAB profile f({e}, {de}) = {got}, docs/PAPER.md [{want_matlab}]"
        );
    }
    // f(0.01, 0) = 0.020 is on the steep slope near zero (slope ≈ 2–3): only the fine grid.
    assert!((f(&fine, 0.01, 0.0) - 0.020).abs() <= 0.01);
}

#[test]
fn the_one_rule_the_paper_states_holds() {
    // e = N, de = PB → PS (paper §3.2): at the N and PB centres the output is PS-like.
    let engine = paper::engine().unwrap();
    let v = f(&engine, -0.275, 0.8);
    assert!((v - 0.198).abs() <= 0.01, "f(−0.275, 0.8) = {v}");
    assert!((f(&engine, 0.275, -0.8) + 0.198).abs() <= 0.01);
    let rule = engine
        .rules()
        .iter()
        .position(|r| r.to_string() == "if e is N and de is PB then u is PS");
    assert!(rule.is_some(), "the rule base lacks the paper's rule");
}

#[test]
fn centroid_values_of_paper_md() {
    let engine = centroid();
    for (e, de, want) in [(0.05, 0.0, 0.0965), (1.0, 0.0, 0.482), (1.0, 1.0, 0.8395)] {
        let got = f(&engine, e, de);
        assert!(
            (got - want).abs() <= 0.01,
            "centroid f({e}, {de}) = {got}, docs/PAPER.md {want}"
        );
    }
}

#[test]
fn zero_maps_to_exactly_zero_in_every_profile() {
    for engine in [
        paper::engine().unwrap(),
        matlab(),
        centroid(),
        paper::engine().unwrap().without_folding(),
    ] {
        assert_eq!(f(&engine, 0.0, 0.0), 0.0);
    }
}

#[test]
fn the_output_never_reaches_the_universe_edge() {
    // Digest §5.3: the output peaks near 0.52 with one input saturated and 0.86 with both.
    let engine = paper::engine().unwrap();
    let peak = (0..=40)
        .flat_map(|i| (0..=40).map(move |j| (f64::from(i) / 20.0 - 1.0, f64::from(j) / 20.0 - 1.0)))
        .map(|(e, de)| f(&engine, e, de).abs())
        .fold(0.0, f64::max);
    assert!(peak < 0.9 && peak > 0.8, "peak |f| = {peak}");
}

/// Steepest slope of any input membership function: the Gaussian maximum slope is
/// 1/(σ√e) at x = c ± σ, and the narrowest input set is Z with σ = 0.015 (Table 1), so every
/// degree, every rule strength (min of degrees) and every term activation (max of strengths)
/// is Lipschitz in (e, de) (sup norm) with this constant; the shoulders (σ = 0.18) are gentler.
const L_INPUT: f64 = 1.0 / (0.015 * 1.648_721_270_700_128_1);

/// The aggregated set μ(y) = max_t min(α_t, T_t(y)) moves pointwise by at most L_INPUT·|δ|
/// (min and max are 1-Lipschitz), so with ε = L_INPUT·|δ|:
/// - centroid c = N/D with N = ∫yμ, D = ∫μ on [−1, 1]: |Δc| ≤ (|ΔN| + |c|·|ΔD|)/D' ≤ (ε + 1·2ε)/D'
///   = 3ε/D', with D' the smaller area of the two sets;
/// - bisector: the half-area condition moves by at most ε (½|∫ᵇ Δ − ∫_b Δ| ≤ ε), and the
///   cumulative area grows at rate μ ≥ m' between the two bisectors, so |Δb| ≤ ε/m', with m'
///   the smaller density at the two bisectors.
///
/// The test takes D' and m' from the engine's own aggregated sets and allows 1 % for the
/// grid (the bisector's m' is interpolated on the grid, not exact).
fn check_continuity(engine: &Engine, centroid: bool, e: f64, de: f64, delta: f64) {
    let mut s = engine.scratch();
    let mut out = [0.0];
    let grid = *engine.grid(0).unwrap();
    let dx = (grid.max() - grid.min()) / (grid.len() - 1) as f64;
    let mut measure = |e: f64, de: f64| {
        engine.evaluate_into(&[e, de], &mut s, &mut out).unwrap();
        let mu = s.aggregate(0);
        let area: f64 = mu.iter().sum::<f64>() * dx;
        let k = ((out[0] - grid.min()) / dx).floor() as usize;
        let density = mu[k.min(mu.len() - 1)].min(mu[(k + 1).min(mu.len() - 1)]);
        (out[0], area, density)
    };
    let (y0, a0, m0) = measure(e, de);
    let (y1, a1, m1) = measure(e + delta, de - delta);
    let eps = L_INPUT * delta;
    let bound = if centroid {
        3.0 * eps / a0.min(a1)
    } else {
        eps / m0.min(m1)
    };
    assert!(
        (y1 - y0).abs() <= 1.01 * bound + 1e-12,
        "|f(x+δ) − f(x)| = {} > L·|δ| = {bound} at ({e}, {de})",
        (y1 - y0).abs()
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn exactly_odd_and_symmetric(e in -1.0f64..1.0, de in -1.0f64..1.0) {
        for engine in [paper::engine().unwrap(), matlab(), centroid()] {
            let v = f(&engine, e, de);
            let mirrored = -f(&engine, -e, -de);
            // Bit for bit; an exact zero may come back as −0.0 from the negation.
            prop_assert!(mirrored.to_bits() == v.to_bits() || (v == 0.0 && mirrored == 0.0), "odd at ({}, {}): {} vs {}", e, de, v, mirrored);
            prop_assert_eq!(f(&engine, de, e).to_bits(), v.to_bits(), "symmetric at ({}, {})", e, de);
        }
    }

    #[test]
    fn bisector_is_continuous_with_the_derived_bound(e in -1.0f64..1.0, de in -1.0f64..1.0) {
        check_continuity(&paper::engine().unwrap(), false, e, de, 1e-6);
    }

    #[test]
    fn centroid_is_continuous_with_the_derived_bound(e in -1.0f64..1.0, de in -1.0f64..1.0) {
        check_continuity(&centroid(), true, e, de, 1e-6);
    }
}
