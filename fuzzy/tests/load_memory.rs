//! Peak memory while loading a file, good or bad, stays under 20 × its size plus a constant
//! (issue 14, D3). The error locator used to keep every token and a copy of the path of every
//! element: the 10 MB file `Engine(name: "x", rules: [1,1,…], oops: 1)` peaked at 1.82 GB,
//! about 180 × its size, before its typed error.
//!
//! Engines with large output tables are outside this bound: those are counted against the
//! sample budget (at most 2²⁴ doubles), not the file size.

mod common;

use std::fmt::Write as _;

use common::counting::{Counting, live_bytes, peak_bytes_since, reset_peak};
use fuzzy::{Engine, LoadError};

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Most heap a load of `src` may take: 20 bytes per byte of the file, plus 1 MiB.
fn bound(src: &str) -> usize {
    20 * src.len() + (1 << 20)
}

/// Loads `src` and returns the result with the peak heap bytes the load took.
fn load(src: &str) -> (Result<Engine, LoadError>, usize) {
    let start = live_bytes();
    reset_peak();
    let result = Engine::from_ron_str(src);
    (result, peak_bytes_since(start))
}

fn check(what: &str, src: &str) -> Result<Engine, LoadError> {
    let (result, peak) = load(src);
    let ratio = peak as f64 / src.len() as f64;
    eprintln!(
        "{what}: {} bytes, peak {peak} bytes ({ratio:.1} x)",
        src.len()
    );
    assert!(
        peak < bound(src),
        "{what}: a {} byte file peaked at {peak} bytes ({ratio:.1} x its size)",
        src.len()
    );
    result
}

const VARIABLES: &str = r#"inputs: { "x": (range: (min: 0.0, max: 1.0), terms: { "HIGH": Ramp(start: 0.0, end: 1.0) }) },
    outputs: { "y": (range: (min: 0.0, max: 1.0), terms: { "HIGH": Ramp(start: 0.0, end: 1.0) }) },"#;

#[test]
fn a_long_sequence_with_an_error_stays_within_the_bound() {
    // The issue's file at a tenth of its size: 1 MB of `1,` in a sequence of strings.
    let src = format!(
        "Engine(name: \"x\", rules: [{}1], oops: 1)",
        "1,".repeat(500_000)
    );
    let e = check("rules of numbers", &src).unwrap_err();
    assert!(matches!(e, LoadError::Syntax { .. }), "{e:?}");
    assert!(e.to_string().starts_with("1:"), "{e}");
}

#[test]
fn an_error_after_many_entries_stays_within_the_bound() {
    // The locator walks every entry before the error, which is at the end.
    let rules = "\"if x is HIGH then y is HIGH\",".repeat(30_000);
    let src = format!("Engine(\n    {VARIABLES}\n    rules: [{rules}],\n    oops: 1,\n)");
    let e = check("unknown field after 30k rules", &src).unwrap_err();
    assert!(matches!(e, LoadError::UnknownField { .. }), "{e:?}");
    assert!(e.to_string().starts_with("5:5:"), "{e}");
}

/// Many terms, and a rule at the end that names one that does not exist, or two terms with
/// one name: the error is located by a walk over the whole file.
#[test]
fn spec_errors_in_a_large_file_stay_within_the_bound() {
    let mut terms = String::new();
    for k in 0..20_000 {
        let _ = write!(terms, "\"T{k}\": Ramp(start: 0.0, end: 1.0), ");
    }
    let rules: String = (0..20_000)
        .map(|k| format!("\"if x is T{k} then y is HIGH\", "))
        .collect();
    let file = |terms: &str, last_rule: &str| {
        format!(
            "Engine(\n    inputs: {{ \"x\": (range: (min: 0.0, max: 1.0), terms: {{ {terms} }}) }},\n    \
             outputs: {{ \"y\": (range: (min: 0.0, max: 1.0), terms: {{ \"HIGH\": Ramp(start: 0.0, end: 1.0) }}) }},\n    \
             rules: [{rules}{last_rule}],\n)"
        )
    };
    let good = file(&terms, "");
    let engine = check("20k terms, 20k rules", &good).unwrap();
    assert_eq!(engine.rules().len(), 20_000);
    let unknown = file(&terms, "\"if x is T20000 then y is HIGH\"");
    let e = check("unknown term in the last rule", &unknown).unwrap_err();
    assert!(matches!(e, LoadError::Rule { .. }), "{e:?}");
    assert!(e.to_string().starts_with("4:"), "{e}");
    let duplicate = file(&format!("{terms}\"T0\": Ramp(start: 0.0, end: 1.0)"), "");
    let e = check("duplicate term at the end", &duplicate).unwrap_err();
    assert!(matches!(e, LoadError::DuplicateName { .. }), "{e:?}");
    assert!(e.to_string().starts_with("2:"), "{e}");
}
