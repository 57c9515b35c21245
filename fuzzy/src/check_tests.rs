use super::*;
use crate::term::{Constant, Triangle};
use crate::{InputVariable, OutputVariable};
use alloc::string::ToString;

fn base() -> crate::EngineBuilder {
    Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("LOW", Triangle::new(-1.0, 0.0, 0.6).unwrap())
                .term("HIGH", Triangle::new(0.4, 1.0, 2.0).unwrap())
                .term("SPARE", Triangle::new(0.0, 0.5, 1.0).unwrap())
                .term("OUTSIDE", Triangle::new(1.5, 2.0, 3.0).unwrap()),
        )
        .input(InputVariable::new("z", 0.0, 1.0).term("ANY", Constant::new(1.0).unwrap()))
        .output(
            OutputVariable::new("y", 0.0, 1.0)
                .term("A", Triangle::new(0.0, 0.25, 0.5).unwrap())
                .term("B", Triangle::new(0.5, 0.75, 1.0).unwrap())
                .term("C", Triangle::new(0.0, 0.5, 1.0).unwrap()),
        )
}

#[test]
fn a_clean_rule_base_has_no_findings() {
    let e = base()
        .rule("if x is LOW then y is A")
        .rule("if x is HIGH and z is ANY then y is B")
        .rule("if x is SPARE then y is C")
        .rule("if x is not OUTSIDE then y is C with 0.5")
        .build()
        .unwrap();
    let c = e.check(21);
    assert_eq!(c.findings, []);
    assert!(c.is_clean());
}

#[test]
fn each_lint_reports_its_location() {
    let e = base()
        .rule("if x is LOW then y is A")
        .rule("if x is HIGH then y is B")
        .rule("if x is LOW then y is A with 0.5")
        .rule("if x is HIGH then y is A")
        .rule("if x is OUTSIDE and z is ANY then y is B")
        .rule("if x is SPARE then y is B with 0")
        .build()
        .unwrap();
    let c = e.check(21);
    let text: Vec<String> = c.findings.iter().map(ToString::to_string).collect();
    assert_eq!(
        text,
        [
            "unused term: output `y` term `C` is in no rule".to_string(),
            "rule 3 `if x is LOW then y is A with 0.5`: duplicate of rule 1".into(),
            "rule 4 `if x is HIGH then y is A`: contradicts rule 2: same antecedent, output `y` is `B` there and `A` here".into(),
            "rule 5 `if x is OUTSIDE and z is ANY then y is B`: can never fire: `x is OUTSIDE` is 0 on the whole universe".into(),
            "rule 6 `if x is SPARE then y is B with 0.0`: can never fire: its weight is 0".into(),
        ][..]
    );
    assert!(matches!(
        &c.findings[3],
        Finding::NeverFires { rule: 4, reason: NeverFires::Antecedent(p), .. } if p == &[("x".to_string(), "OUTSIDE".to_string())]
    ));
    assert!(!c.is_clean());
}

#[test]
fn gaps_come_first_and_not_of_a_zero_term_fires() {
    // LOW ends at 0.3 and HIGH starts at 0.7: without the third rule nothing fires between.
    let e = Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("LOW", Triangle::new(0.0, 0.0, 0.3).unwrap())
                .term("HIGH", Triangle::new(0.7, 1.0, 1.0).unwrap())
                .term("FAR", Triangle::new(2.0, 3.0, 4.0).unwrap()),
        )
        .output(OutputVariable::new("y", 0.0, 1.0).term("A", Triangle::new(0.0, 0.5, 1.0).unwrap()))
        .rule("if x is LOW then y is A")
        .rule("if x is HIGH then y is A")
        .rule("if x is not FAR then y is A")
        .build()
        .unwrap();
    // `not FAR` is 1 everywhere: no gap and no never-fires finding.
    assert_eq!(e.check(11).findings, []);
    let gappy = Engine::from_spec({
        let mut s = e.spec().clone();
        s.rules.rules.pop();
        s
    })
    .unwrap();
    let c = gappy.check(11);
    assert!(
        matches!(&c.findings[..], [Finding::Gap(g), Finding::UnusedTerm { term, .. }] if g.variable == "y" && term == "FAR")
    );
    assert!(
        c.findings[0]
            .to_string()
            .starts_with("gap: output `y`: no rule fires for x in [0.3, 0.7]")
    );
}

/// `x is LOW and x is HIGH` with supports that overlap on (0.4, 0.6) can fire; with
/// disjoint supports it cannot, whatever hedges and other propositions the chain has.
#[test]
fn an_and_of_disjoint_terms_of_one_variable_never_fires() {
    let e = base()
        .rule("if x is LOW and x is HIGH then y is A")
        .rule("if x is LOW and z is ANY and x is very HIGH then y is B")
        .rule("if x is SPARE and x is LOW then y is C")
        .build()
        .unwrap();
    let overlapping = e.check(21);
    let never: Vec<&Finding> = overlapping
        .findings
        .iter()
        .filter(|f| matches!(f, Finding::NeverFires { .. }))
        .collect();
    assert_eq!(never, Vec::<&Finding>::new());
    let disjoint = Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("LOW", Triangle::new(-1.0, 0.0, 0.4).unwrap())
                .term("HIGH", Triangle::new(0.6, 1.0, 2.0).unwrap())
                .term("MID", Triangle::new(0.3, 0.5, 0.7).unwrap()),
        )
        .input(InputVariable::new("z", 0.0, 1.0).term("ANY", Constant::new(1.0).unwrap()))
        .output(
            OutputVariable::new("y", 0.0, 1.0)
                .term("A", Triangle::new(0.0, 0.25, 0.5).unwrap())
                .term("B", Triangle::new(0.5, 0.75, 1.0).unwrap()),
        )
        .rule("if x is LOW then y is A")
        .rule("if x is HIGH then y is B")
        .rule("if z is ANY and x is LOW and x is very HIGH then y is A")
        .rule("if x is LOW and x is MID then y is B")
        .rule("if x is LOW or x is HIGH then y is B")
        .rule("if x is MID and x is not MID then y is A")
        .build()
        .unwrap();
    let c = disjoint.check(21);
    let text: Vec<String> = c.findings.iter().map(ToString::to_string).collect();
    assert_eq!(
        text,
        [
            // x = 0.5: LOW and HIGH are 0 there, and MID and not MID are 1 and 0.
            "gap: output `y`: no rule fires for x in [0.5, 0.5], z in [0, 1] (21 grid points)".to_string(),
            "rule 3 `if z is ANY and x is LOW and x is very HIGH then y is A`: can never fire: `x is LOW and x is very HIGH` is 0 on the whole universe of `x`".into(),
        ][..],
        "LOW and MID overlap on (0.3, 0.4); `or` and `x is MID and x is not MID` (0.5 at MID's half heights) can fire"
    );
    assert!(matches!(
        &c.findings[1],
        Finding::NeverFires { rule: 2, reason: NeverFires::Disjoint { variable, propositions }, .. }
            if variable == "x" && propositions == &["x is LOW".to_string(), "x is very HIGH".to_string()]
    ));
}
