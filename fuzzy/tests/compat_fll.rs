//! The fuzzylite corpus (`tests/compat/`, see its README) read with the `.fll` reader.
//!
//! Every engine either loads, or fails with [`LoadError::Unsupported`] naming the feature the
//! crate lacks (issue 10: Takagi–Sugeno and Tsukamoto outputs, rule blocks, activation
//! methods, unclamped inputs, output locking, infinite vertices, `not any`); the table
//! [`UNSUPPORTED`] says which, so the test changes when a feature lands.
//!
//! An engine that loads is evaluated on its input rows, in file order on one engine per
//! output (so `lock-previous` carries over as in the tools), and compared with both
//! references within 1e-6: `*.fuzzylite6.fld` read as fuzzylite 6, `*.pyfuzzylite.fld` as
//! current fuzzylite. `lock-range: false` inputs are read with the raw policy, as fuzzylite
//! evaluates them, so rows outside a range are compared too.
//! A cell that differs by more than 1e-6 fails the test unless [`EXCEPTIONS`] lists its row,
//! under the id of its row in `docs/COMPATIBILITY.md` (the reason is there); a listed cell
//! that matches fails it too. Entries for engines that do not load yet wait for them.

#![allow(clippy::unwrap_used, clippy::panic)]

use std::path::{Path, PathBuf};

use fuzzy::{Engine, EvalError, FllOptions, FuzzyliteVersion, LoadError};

/// Engines the crate cannot represent yet, with the feature the reader names (the first one
/// it meets in the file; most engines need several, see the corpus README).
const UNSUPPORTED: &[(&str, &str)] = &[];

/// Cells that differ from a reference by more than [`TOLERANCE`], each a row of
/// `docs/COMPATIBILITY.md` (its id first): (id, engine, tool, output, data rows counted
/// from 1). Anything else that differs fails the test, and so does an entry that matches.
const EXCEPTIONS: &[(&str, &str, &str, &str, &[usize])] = &[
    // Consequent-hedge carry-over, which neither profile copies (both tools have it).
    (
        "H1",
        "07_hedges",
        "fuzzylite6",
        "c_second",
        &[4, 5, 6, 7, 8, 10, 11, 12, 13, 19, 20, 21, 22],
    ),
    (
        "H1",
        "07_hedges",
        "fuzzylite6",
        "c_third",
        &[4, 5, 6, 7, 8, 10, 11, 12, 13, 19, 20, 21, 22],
    ),
    (
        "H1",
        "07_hedges",
        "pyfuzzylite",
        "c_second",
        &[4, 5, 6, 7, 8, 10, 11, 12, 13, 19, 20, 21, 22],
    ),
    (
        "H1",
        "07_hedges",
        "pyfuzzylite",
        "c_third",
        &[4, 5, 6, 7, 8, 10, 11, 12, 13, 17, 19, 20, 21, 22],
    ),
    // fuzzylite 6's 1e-6 tolerance at term vertices (corpus README, cause A.1), where it
    // moves a value by more than 1e-6.
    ("V1", "03_edge_terms", "fuzzylite6", "o_binup", &[22]),
    ("V1", "03_edge_terms", "fuzzylite6", "o_bindown", &[23]),
    ("V1", "04_tnorms", "fuzzylite6", "t_drasticproduct", &[33]),
    ("V1", "07_hedges", "fuzzylite6", "h_very", &[18]),
    ("V1", "07_hedges", "fuzzylite6", "h_seldom", &[18]),
    ("V1", "07_hedges", "fuzzylite6", "h_not_very", &[18]),
    ("V1", "07_hedges", "fuzzylite6", "c_first", &[18]),
    // The exact bounded difference of 0.1 and 0.9 (2.8e-17) fires; the tools round it to 0.
    (
        "N1",
        "04_tnorms",
        "pyfuzzylite",
        "t_boundeddifference",
        &[12, 27],
    ),
    // fuzzylite 6's Threshold activation compares within 1e-6 (cause A.3).
    (
        "A1",
        "14_activation_threshold",
        "fuzzylite6",
        "o_thr_eq",
        &[23],
    ),
    (
        "A1",
        "14_activation_threshold",
        "fuzzylite6",
        "o_thr_ne",
        &[23],
    ),
    (
        "A1",
        "14_activation_threshold",
        "fuzzylite6",
        "o_thr_le",
        &[22],
    ),
    (
        "A1",
        "14_activation_threshold",
        "fuzzylite6",
        "o_thr_gt",
        &[22],
    ),
    // Ties in Highest/Lowest: fuzzylite 6's heap order (cause G).
    (
        "G1",
        "15_activation_rank",
        "fuzzylite6",
        "o_highest2",
        &[3, 7, 8],
    ),
    ("G1", "15_activation_rank", "fuzzylite6", "o_lowest2", &[3]),
    // fuzzylite 6's SShape, ZShape and Concave inverses (causes F.2, F.3).
    (
        "K1",
        "12_tsukamoto",
        "fuzzylite6",
        "t_avg",
        &[6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21],
    ),
    (
        "K1",
        "12_tsukamoto",
        "fuzzylite6",
        "t_sum",
        &[6, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21],
    ),
    ("K1", "12_tsukamoto", "fuzzylite6", "t_auto", &[3, 4, 5, 18]),
    (
        "K1",
        "12_tsukamoto",
        "fuzzylite6",
        "t_max",
        &[8, 9, 10, 11, 12, 13, 14, 15, 19, 20],
    ),
    (
        "K1",
        "12_tsukamoto",
        "fuzzylite6",
        "t_safe",
        &[7, 8, 9, 10, 11, 21],
    ),
    // pyfuzzylite 8 weighs degree-0 rules: 0·∞ = nan (cause F.1).
    (
        "K2",
        "12_tsukamoto",
        "pyfuzzylite",
        "t_avg",
        &[1, 2, 3, 4, 5, 6, 7, 18, 21],
    ),
    (
        "K2",
        "12_tsukamoto",
        "pyfuzzylite",
        "t_sum",
        &[1, 2, 3, 4, 5, 6, 7, 18, 21],
    ),
    (
        "K2",
        "12_tsukamoto",
        "pyfuzzylite",
        "t_max",
        &[1, 2, 3, 4, 5, 6, 7, 18, 21],
    ),
    // Sigmoid at degree 1: inf in pyfuzzylite 8, the range end here (cause F.4).
    ("K3", "12_tsukamoto", "pyfuzzylite", "t_sig", &[9]),
    // A `Function` membership of x outside [0, 1] (the input `level` outside its range):
    // the tools use the raw value (1.5, 1.44, 2.25; pyfuzzylite also fires −0.2 and −0.5),
    // the crate clamps it to [0, 1].
    ("F2", "20_function_terms", "fuzzylite6", "p_low", &[16, 17]),
    (
        "F2",
        "20_function_terms",
        "fuzzylite6",
        "p_high",
        &[18, 19, 20],
    ),
    (
        "F2",
        "20_function_terms",
        "pyfuzzylite",
        "p_low",
        &[16, 17, 18, 19, 20],
    ),
    (
        "F2",
        "20_function_terms",
        "pyfuzzylite",
        "p_high",
        &[18, 19, 20],
    ),
];

const TOLERANCE: f64 = 1e-6;

fn corpus() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/compat");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "fll"))
        .collect();
    files.sort();
    files
}

fn table(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|t| t.parse().unwrap()).collect())
        .collect()
}

/// Every row through the whole engine, in file order on one scratch (so `lock-previous`
/// carries over as in the tools, and activation methods see every rule of a block): one
/// `Vec` of outputs per row, NaN for an output with no value (no rule fired, no fallback),
/// `None` for a row rejected as out of range.
fn run(engine: &Engine, inputs: &[Vec<f64>]) -> Vec<Option<Vec<f64>>> {
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.outputs().len()];
    inputs
        .iter()
        .enumerate()
        .map(|(row, x)| {
            out.fill(f64::NAN);
            match engine.evaluate_into(x, &mut scratch, &mut out) {
                Ok(()) | Err(EvalError::NoRuleFired { .. }) => Some(out.clone()),
                Err(EvalError::OutOfRange { .. }) => None,
                Err(e) => panic!("row {}: {e}", row + 1),
            }
        })
        .collect()
}

#[derive(Default, Debug)]
struct Tally {
    matched: usize,
    outside: usize,
    /// (data row from 1, description).
    differing: Vec<(usize, String)>,
}

fn compare(
    n: usize,
    inputs: &[Vec<f64>],
    got: &[Option<Vec<f64>>],
    reference: &[Vec<f64>],
    o: usize,
) -> Tally {
    let mut t = Tally::default();
    for (row, ((x, g), r)) in inputs.iter().zip(got).zip(reference).enumerate() {
        let want = r[n + o];
        let Some(g) = g else {
            t.outside += 1;
            continue;
        };
        let got = g[o];
        if (got.is_nan() && want.is_nan()) || (got - want).abs() <= TOLERANCE {
            t.matched += 1;
        } else {
            t.differing.push((
                row + 1,
                format!("row {} {x:?}: got {got}, want {want}", row + 1),
            ));
        }
    }
    t
}

#[test]
fn the_corpus_loads_or_names_what_is_missing() {
    let files = corpus();
    assert_eq!(files.len(), 20, "the corpus README lists 20 engines");
    let mut report = Vec::new();
    let mut loaded = 0;
    let mut checked = 0;
    let mut failures = Vec::new();
    let mut no_reference = 0;
    for file in &files {
        let stem = file.file_stem().unwrap().to_str().unwrap();
        let expected = UNSUPPORTED
            .iter()
            .find(|(e, _)| *e == stem)
            .map(|(_, f)| *f);
        for (tool, version) in [
            ("fuzzylite6", FuzzyliteVersion::V6),
            ("pyfuzzylite", FuzzyliteVersion::Current),
        ] {
            let reference = file.with_file_name(format!("{stem}.{tool}.fld"));
            if !reference.exists() {
                // The tool cannot read the engine (`19_arc_semiellipse`: fuzzylite 6 has no
                // Arc), and a `.none` file says why.
                let none = file.with_file_name(format!("{stem}.{tool}.none"));
                assert!(
                    none.exists(),
                    "{stem}: no {tool} reference and no .none file"
                );
                no_reference += 1;
                continue;
            }
            let options = FllOptions::new().version(version);
            match (Engine::load_fll_with(file, options), expected) {
                (Err(LoadError::Unsupported { feature, item, .. }), Some(f)) => {
                    report.push(format!("{stem} {tool}: unsupported: {item}: {feature}"));
                    if !feature.contains(f) {
                        failures.push(format!("{stem}: {item}: {feature}, expected {f}"));
                    }
                }
                (Err(e), _) => panic!("{stem}: {e}"),
                (Ok(_), Some(f)) => {
                    failures.push(format!("{stem} loads: remove it from UNSUPPORTED ({f})"));
                }
                (Ok(engine), None) => {
                    loaded += 1;
                    let inputs = table(&file.with_file_name(format!("{stem}.inputs.fld")));
                    let want = table(&reference);
                    assert_eq!(inputs.len(), want.len(), "{stem}");
                    let got = run(&engine, &inputs);
                    for (o, v) in engine.outputs().iter().enumerate() {
                        let t = compare(engine.inputs().len(), &inputs, &got, &want, o);
                        let allowed: Vec<(&str, usize)> = EXCEPTIONS
                            .iter()
                            .filter(|k| k.1 == stem && k.2 == tool && k.3 == v.name)
                            .flat_map(|k| k.4.iter().map(move |r| (k.0, *r)))
                            .collect();
                        report.push(format!(
                            "{stem} {tool} {}: {} match, {} outside, {} differ",
                            v.name,
                            t.matched,
                            t.outside,
                            t.differing.len()
                        ));
                        let unexpected: Vec<&str> = t
                            .differing
                            .iter()
                            .filter(|(r, _)| !allowed.iter().any(|(_, a)| a == r))
                            .map(|(_, d)| d.as_str())
                            .collect();
                        if !unexpected.is_empty() {
                            failures.push(format!(
                                "{stem} {tool} `{}`:\n  {}",
                                v.name,
                                unexpected.join("\n  ")
                            ));
                        }
                        for (id, r) in &allowed {
                            if !t.differing.iter().any(|(d, _)| d == r) {
                                failures.push(format!(
                                    "{stem} {tool} `{}` row {r} matches now: remove it from {id}",
                                    v.name
                                ));
                            }
                        }
                        checked += t.matched + t.differing.len();
                    }
                }
            }
        }
    }
    println!("{}", report.join("\n"));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(loaded, 2 * (20 - UNSUPPORTED.len()) - no_reference);
    println!("{checked} cells compared");
    assert!(checked > 0);
}
