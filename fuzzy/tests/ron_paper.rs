//! The shipped paper rule base (`examples/paper_pd.ron`) against the builder-made paper
//! controller of `tests/common/paper.rs`, the complete example of `docs/RON_FORMAT.md`,
//! and the coverage check on both.

// Strategies and helpers unwrap values they built valid: a failure there is a bug in the
// test, and clippy's allow-unwrap-in-tests does not reach helper functions.
#![allow(clippy::unwrap_used, clippy::panic)]

mod common;

use fuzzy::{Engine, EngineSpec};

const PAPER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper_pd.ron");

#[test]
fn paper_file_is_the_builder_controller_bit_for_bit() {
    let file = Engine::load(PAPER).unwrap();
    let built = common::paper::engine().unwrap();
    assert_eq!(file.spec(), built.spec());
    let (mut sf, mut sb) = (file.scratch(), built.scratch());
    let (mut of, mut ob) = ([0.0], [0.0]);
    let n = 81;
    for i in 0..=n {
        for j in 0..=n {
            // Beyond the universe on both sides too (clamped).
            let e = -1.2 + 2.4 * f64::from(i) / f64::from(n);
            let de = -1.2 + 2.4 * f64::from(j) / f64::from(n);
            file.evaluate_into(&[e, de], &mut sf, &mut of).unwrap();
            built.evaluate_into(&[e, de], &mut sb, &mut ob).unwrap();
            assert_eq!(of[0].to_bits(), ob[0].to_bits(), "f({e}, {de})");
            assert_eq!(sf.firing_strengths(), sb.firing_strengths());
        }
    }
    // Digest §5.3: f(0, 0) = 0 exactly and the stated rule e = N, de = PB → PS.
    assert_eq!(
        file.evaluate(&[0.0, 0.0]).unwrap()[0].to_bits(),
        0.0f64.to_bits()
    );
    assert!((file.evaluate(&[-0.275, 0.8]).unwrap()[0] - 0.198).abs() < 0.01);
}

#[test]
fn paper_file_numbers_carry_their_source() {
    let src = std::fs::read_to_string(PAPER).unwrap();
    let lines: Vec<&str> = src.lines().collect();
    let mut checked = 0;
    for (i, line) in lines.iter().enumerate() {
        let code = line.split("//").next().unwrap_or("").trim_start();
        // Numbers outside comments, not in rule text.
        if code.starts_with('"') && code.contains(" then ")
            || !code.contains(|c: char| c.is_ascii_digit())
        {
            continue;
        }
        let cites =
            |l: &str| l.contains("Erginer & Altuğ, Table 1") || l.contains("docs/PAPER.md §5.3");
        let previous = i.checked_sub(1).map(|j| lines[j]).unwrap_or("");
        assert!(
            cites(line) || (previous.trim_start().starts_with("//") && cites(previous)),
            "no source: {line}"
        );
        checked += 1;
    }
    // 2 × 5 input terms, 7 output terms, 3 ranges, the sampling.
    assert_eq!(checked, 10 + 7 + 3 + 1);
}

#[test]
fn paper_file_round_trips() {
    let spec = EngineSpec::load(PAPER).unwrap();
    let text = spec.to_ron_string().unwrap();
    assert_eq!(EngineSpec::from_ron_str(&text).unwrap(), spec);
}

#[test]
fn paper_rule_base_has_no_gap() {
    let engine = Engine::load(PAPER).unwrap();
    let coverage = engine.coverage(41);
    assert!(coverage.is_complete(), "{coverage}");
    assert_eq!(coverage.evaluated, 41 * 41);
    // Gaussian tails reach everywhere, so only a threshold shows the weakly covered regions
    // (near e = de = ±0.05, between the narrow Z and N/P, the strongest rule fires at 0.46).
    let weak = engine.coverage_above(41, 0.5);
    assert!(!weak.is_complete());
}

#[test]
fn coverage_finds_a_missing_rule_region() {
    // Triangles vanish outside their feet, so a missing rule leaves a real hole.
    let src = r#"Engine(
        inputs: {
            "a": (range: (min: 0.0, max: 1.0), terms: {
                "LOW": Triangle(a: 0.0, b: 0.0, c: 0.5),
                "HIGH": Triangle(a: 0.5, b: 1.0, c: 1.0),
            }),
            "b": (range: (min: 0.0, max: 1.0), terms: {
                "LOW": Triangle(a: 0.0, b: 0.0, c: 1.0),
                "HIGH": Triangle(a: 0.0, b: 1.0, c: 1.0),
            }),
        },
        outputs: {
            "u": (range: (min: 0.0, max: 1.0), fallback: Value(0.5), terms: { "MID": Triangle(a: 0.0, b: 0.5, c: 1.0) }),
            "v": (range: (min: 0.0, max: 1.0), terms: { "MID": Triangle(a: 0.0, b: 0.5, c: 1.0) }),
        },
        rules: [
            "if a is LOW then u is MID and v is MID",
            "if a is HIGH and b is LOW then u is MID",
            "if b is HIGH then v is MID",
        ],
    )"#;
    let engine = Engine::from_ron_str(src).unwrap();
    let c = engine.coverage(11);
    // u: no rule at a = 0.5 (both triangles are 0 there), nor for a > 0.5 with b = 1.
    let u: Vec<_> = c.gaps.iter().filter(|g| g.variable == "u").collect();
    assert_eq!(u.iter().map(|g| g.points).sum::<usize>(), 11 + 5);
    assert!(
        u.iter()
            .any(|g| g.region[0].1 == (0.5..=0.5) && g.region[1].1 == (0.0..=1.0)),
        "{c}"
    );
    assert!(
        u.iter()
            .any(|g| g.region[0].1 == (0.6..=1.0) && g.region[1].1 == (1.0..=1.0)),
        "{c}"
    );
    // v: b = 0 with a >= 0.5.
    let v: Vec<_> = c.gaps.iter().filter(|g| g.variable == "v").collect();
    assert_eq!(v.len(), 1, "{c}");
    assert_eq!(
        (
            v[0].region[0].1.clone(),
            v[0].region[1].1.clone(),
            v[0].points
        ),
        (0.5..=1.0, 0.0..=0.0, 6)
    );
    assert_eq!(v[0].output, 1);
    assert!(
        c.to_string()
            .contains("output `v`: no rule fires for a in [0.5, 1], b in [0, 0] (6 grid points)"),
        "{c}"
    );
}

/// The complete example of `docs/RON_FORMAT.md` loads, so the document cannot rot.
#[test]
fn format_document_example_loads() {
    let doc = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../docs/RON_FORMAT.md"
    ))
    .unwrap();
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in doc.lines() {
        match (&mut current, line.trim_start()) {
            (None, l) if l.starts_with("```ron") => current = Some(String::new()),
            (Some(_), l) if l.starts_with("```") => blocks.extend(current.take()),
            (Some(b), _) => {
                b.push_str(line);
                b.push('\n');
            }
            (None, _) => {}
        }
    }
    let complete: Vec<&String> = blocks
        .iter()
        .filter(|b| b.lines().any(|l| l.starts_with("Engine(")))
        .collect();
    assert!(
        !complete.is_empty(),
        "no complete ```ron example in docs/RON_FORMAT.md"
    );
    for b in complete {
        let engine =
            Engine::from_ron_str(b).unwrap_or_else(|e| panic!("docs/RON_FORMAT.md example: {e}"));
        assert!(
            engine.coverage(21).is_complete(),
            "the documented example has a gap"
        );
        let back = Engine::from_ron_str(&engine.to_ron_string().unwrap()).unwrap();
        assert_eq!(back.spec(), engine.spec());
    }
}
