//! Engine behaviour: errors that name the culprit, input guards, fallbacks, rule features,
//! and the rule-folding fast path against the general path.

// Helpers outside #[test] fns unwrap too (clippy.toml covers only the test fns themselves).
#![allow(clippy::unwrap_used, clippy::panic)]

mod common;

use common::paper;
use fuzzy::defuzz::{DefuzzifierKind, Sampling};
use fuzzy::norm::{SNormKind, TNormKind};
use fuzzy::rule::{Antecedent, Rule};
use fuzzy::term::Triangle;
use fuzzy::{
    Engine, EngineBuilder, Error, EvalError, Fallback, InputVariable, OutOfRange, OutputVariable,
    RuleError, SpecError,
};
use proptest::prelude::*;

fn tri(a: f64, b: f64, c: f64) -> Triangle {
    Triangle::new(a, b, c).unwrap()
}

/// A small two-input engine whose terms leave a gap (x in (0.4, 0.6) fires nothing).
fn gappy() -> EngineBuilder {
    Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("LOW", tri(0.0, 0.0, 0.4))
                .term("HIGH", tri(0.6, 1.0, 1.0)),
        )
        .input(InputVariable::new("y", 0.0, 1.0).term("ANY", tri(0.0, 0.5, 1.0)))
        .output(
            OutputVariable::new("u", 0.0, 1.0)
                .term("LOW", tri(0.0, 0.25, 0.5))
                .term("HIGH", tri(0.5, 0.75, 1.0)),
        )
}

fn rule_error(b: EngineBuilder) -> RuleError {
    match b.build() {
        Err(Error::Rule(e)) | Err(Error::Spec(SpecError::Rule(e))) => e,
        other => panic!("expected a rule error, got {other:?}"),
    }
}

#[test]
fn malformed_rule_text_names_column_and_word() {
    let e = rule_error(
        gappy()
            .rule("if x is LOW then u is LOW")
            .rule("if x is LOW than u is HIGH"),
    );
    let RuleError::Syntax {
        rule,
        column,
        ref found,
        ..
    } = e
    else {
        panic!("{e:?}")
    };
    assert_eq!((rule, column, found.as_str()), (1, 13, "`than`"));
    // The field is the index; the message counts from 1, as `fuzzy check` does.
    let msg = e.to_string();
    assert!(
        msg.contains("rule 2, column 13") && msg.contains("`than`"),
        "{msg}"
    );
}

#[test]
fn unknown_variable_and_term_suggest_alternatives() {
    let e = rule_error(gappy().rule("if xx is LOW then u is LOW"));
    assert!(
        matches!(e, RuleError::UnknownVariable { ref name, column: 4, kind: "input", .. } if name == "xx"),
        "{e:?}"
    );
    assert!(e.to_string().contains("did you mean `x`?"), "{e}");
    let e = rule_error(gappy().rule("if x is HIHG then u is LOW"));
    assert!(
        matches!(e, RuleError::UnknownTerm { ref term, column: 9, .. } if term == "HIHG"),
        "{e:?}"
    );
    let msg = e.to_string();
    assert!(
        msg.contains("did you mean `HIGH`?") && msg.contains("`LOW`, `HIGH`"),
        "{msg}"
    );
    let e = rule_error(gappy().rule("if x is LOW then u is MEDIUM"));
    assert!(
        matches!(e, RuleError::UnknownTerm { ref variable, .. } if variable == "u"),
        "{e:?}"
    );
}

#[test]
fn variables_on_the_wrong_side_are_their_own_error() {
    let e = rule_error(gappy().rule("if u is LOW then u is LOW"));
    assert!(
        matches!(
            e,
            RuleError::WrongRole {
                expected: "input",
                actual: "output",
                ..
            }
        ),
        "{e:?}"
    );
    let e = rule_error(gappy().rule("if x is LOW then y is ANY"));
    assert!(
        matches!(
            e,
            RuleError::WrongRole {
                expected: "output",
                actual: "input",
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn rules_built_in_code_get_columns_too() {
    let r = Rule::new(Antecedent::is("x", "LOW").and(Antecedent::is("y", "NONE"))).then("u", "LOW");
    let e = rule_error(gappy().push_rule(r));
    assert!(
        matches!(e, RuleError::UnknownTerm { column: 22, .. }),
        "{e:?}"
    );
}

#[test]
fn weights_outside_the_unit_interval_are_rejected() {
    let e = rule_error(gappy().rule("if x is LOW then u is LOW with 1.5"));
    assert!(
        matches!(e, RuleError::Weight { weight, column: 32, .. } if weight == 1.5),
        "{e:?}"
    );
    let r = Rule::new(Antecedent::is("x", "LOW"))
        .then("u", "LOW")
        .with_weight(f64::NAN);
    assert!(matches!(
        rule_error(gappy().push_rule(r)),
        RuleError::Weight { .. }
    ));
}

#[test]
fn spec_errors_name_the_variable() {
    let bad_universe = Engine::builder()
        .input(InputVariable::new("x", 1.0, 1.0).term("A", tri(0.0, 0.5, 1.0)))
        .output(OutputVariable::new("u", 0.0, 1.0).term("A", tri(0.0, 0.5, 1.0)))
        .build();
    assert!(
        matches!(bad_universe, Err(Error::Spec(SpecError::Universe { ref variable, .. })) if variable == "x"),
        "{bad_universe:?}"
    );
    let dup = gappy()
        .input(InputVariable::new("x", 0.0, 1.0).term("A", tri(0.0, 0.5, 1.0)))
        .build();
    assert!(
        matches!(dup, Err(Error::Spec(SpecError::Duplicate { ref name, .. })) if name == "x"),
        "{dup:?}"
    );
    let dup_term = Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("A", tri(0.0, 0.5, 1.0))
                .term("A", tri(0.0, 0.5, 1.0)),
        )
        .output(OutputVariable::new("u", 0.0, 1.0).term("A", tri(0.0, 0.5, 1.0)))
        .build();
    assert!(
        matches!(dup_term, Err(Error::Spec(SpecError::Duplicate { ref kind, .. })) if kind.contains("`x`"))
    );
    let few = gappy()
        .output(
            OutputVariable::new("v", 0.0, 1.0)
                .term("A", tri(0.0, 0.5, 1.0))
                .sampling(Sampling {
                    points: 1,
                    ..Sampling::default()
                }),
        )
        .build();
    assert!(
        matches!(few, Err(Error::Spec(SpecError::Sampling { points: 1, .. }))),
        "{few:?}"
    );
    let huge = gappy()
        .output(
            OutputVariable::new("v", 0.0, 1.0)
                .term("A", tri(0.0, 0.5, 1.0))
                .sampling(Sampling {
                    points: usize::MAX,
                    ..Sampling::default()
                }),
        )
        .build();
    assert!(
        matches!(huge, Err(Error::Spec(SpecError::Sampling { ref variable, max: 1_000_000, .. })) if variable == "v"),
        "{huge:?}"
    );
    // Many outputs each within the per-output limit, too many together: refused before any
    // table is sampled.
    let mut many = gappy();
    for k in 0..17 {
        many = many.output(
            OutputVariable::new(format!("v{k}"), 0.0, 1.0)
                .term("A", tri(0.0, 0.5, 1.0))
                .sampling(Sampling {
                    points: 1_000_000,
                    ..Sampling::default()
                }),
        );
    }
    let many = many.build();
    assert!(
        matches!(many, Err(Error::Spec(SpecError::TooLarge { ref variable, .. })) if variable == "v16"),
        "{many:?}"
    );
    let nan_fallback = gappy()
        .output(
            OutputVariable::new("v", 0.0, 1.0)
                .term("A", tri(0.0, 0.5, 1.0))
                .fallback(Fallback::Value(f64::NAN)),
        )
        .build();
    assert!(matches!(
        nan_fallback,
        Err(Error::Spec(SpecError::Fallback { .. }))
    ));
    let no_terms = Engine::builder()
        .input(InputVariable::new("x", 0.0, 1.0))
        .output(OutputVariable::new("u", 0.0, 1.0))
        .build();
    assert!(
        matches!(no_terms, Err(Error::Spec(SpecError::NoTerms { ref variable })) if variable == "x")
    );
}

#[test]
fn nan_input_names_the_variable_and_out_of_range_follows_the_policy() {
    let engine = gappy()
        .rule("if x is LOW then u is LOW")
        .rule("if x is HIGH then u is HIGH")
        .build()
        .unwrap();
    let e = engine.evaluate(&[0.1, f64::NAN]).unwrap_err();
    assert_eq!(
        e,
        EvalError::NotANumber {
            variable: "y".into()
        }
    );
    assert_eq!(e.to_string(), "input `y` is NaN");
    // Clamp (the default): 7.0 behaves as 1.0 and −inf as 0.0.
    assert_eq!(
        engine.evaluate(&[7.0, 0.5]).unwrap(),
        engine.evaluate(&[1.0, 0.5]).unwrap()
    );
    assert_eq!(
        engine.evaluate(&[f64::NEG_INFINITY, 0.5]).unwrap(),
        engine.evaluate(&[0.0, 0.5]).unwrap()
    );
    let strict = Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("LOW", tri(0.0, 0.0, 1.0))
                .out_of_range(OutOfRange::Reject),
        )
        .output(OutputVariable::new("u", 0.0, 1.0).term("LOW", tri(0.0, 0.25, 0.5)))
        .rule("if x is LOW then u is LOW")
        .build()
        .unwrap();
    let e = strict.evaluate(&[1.5]).unwrap_err();
    assert!(
        matches!(e, EvalError::OutOfRange { ref variable, value, .. } if &**variable == "x" && value == 1.5)
    );
    assert!(e.to_string().contains("[0, 1]"), "{e}");
    assert_eq!(
        engine.evaluate(&[0.1]).unwrap_err(),
        EvalError::Arity {
            kind: "input",
            expected: 2,
            got: 1
        }
    );
}

#[test]
fn no_rule_fired_follows_the_fallback_policy() {
    let rules = |b: EngineBuilder| {
        b.rule("if x is LOW then u is LOW")
            .rule("if x is HIGH then u is HIGH")
    };
    let engine = rules(gappy()).build().unwrap();
    let e = engine.evaluate(&[0.5, 0.5]).unwrap_err();
    assert_eq!(
        e,
        EvalError::NoRuleFired {
            variable: "u".into()
        }
    );
    assert_eq!(e.to_string(), "no rule fired for output `u`");

    let value = |fallback| {
        let mut spec = rules(gappy()).into_spec().unwrap();
        spec.outputs[0].fallback = fallback;
        Engine::from_spec(spec).unwrap()
    };
    assert_eq!(
        value(Fallback::Value(0.3)).evaluate(&[0.5, 0.5]).unwrap(),
        [0.3]
    );

    let hold = value(Fallback::Hold);
    let mut scratch = hold.scratch();
    let mut out = [0.0];
    assert!(matches!(
        hold.evaluate_into(&[0.5, 0.5], &mut scratch, &mut out),
        Err(EvalError::NoRuleFired { .. })
    ));
    hold.evaluate_into(&[0.1, 0.5], &mut scratch, &mut out)
        .unwrap();
    let held = out[0];
    out[0] = f64::NAN;
    hold.evaluate_into(&[0.5, 0.5], &mut scratch, &mut out)
        .unwrap();
    assert_eq!(out[0], held);
    assert!(scratch.aggregate(0).is_empty());
}

#[test]
fn a_scratch_does_not_carry_held_values_to_another_engine() {
    let build = |lo: f64| {
        let mut spec = Engine::builder()
            .input(InputVariable::new("x", 0.0, 1.0).term("LOW", tri(0.0, 0.0, 0.4)))
            .output(
                OutputVariable::new("u", lo, lo + 100.0).term("A", tri(lo, lo + 50.0, lo + 100.0)),
            )
            .rule("if x is LOW then u is A")
            .into_spec()
            .unwrap();
        spec.outputs[0].fallback = Fallback::Hold;
        Engine::from_spec(spec).unwrap()
    };
    let (a, b) = (build(1000.0), build(0.0));
    let mut scratch = a.scratch();
    let mut out = [0.0];
    a.evaluate_into(&[0.1], &mut scratch, &mut out).unwrap();
    assert!(out[0] > 1000.0);
    // Same buffer sizes, another engine: nothing to hold yet.
    let e = b.evaluate_into(&[0.9], &mut scratch, &mut out);
    assert_eq!(
        e,
        Err(EvalError::NoRuleFired {
            variable: "u".into()
        })
    );
}

#[test]
fn names_that_rule_text_cannot_hold_are_rejected() {
    for (var, term) in [
        ("if", "A"),
        ("x", ""),
        ("x", "A and y is B"),
        ("2x", "A"),
        ("x y", "A"),
    ] {
        let r = Engine::builder()
            .input(InputVariable::new(var, 0.0, 1.0).term(term, tri(0.0, 0.5, 1.0)))
            .output(OutputVariable::new("u", 0.0, 1.0).term("A", tri(0.0, 0.5, 1.0)))
            .build();
        assert!(
            matches!(r, Err(Error::Spec(SpecError::Name { .. }))),
            "{var:?} {term:?}: {r:?}"
        );
    }
}

#[test]
fn long_and_chains_are_an_error_not_a_stack_overflow() {
    let chain = |n: usize| format!("if {} then u is LOW", vec!["x is LOW"; n].join(" and "));
    assert!(gappy().rule(chain(256)).build().is_ok());
    let e = rule_error(gappy().rule(chain(50_000)));
    assert!(
        matches!(e, RuleError::Syntax { ref expected, .. } if expected.contains("256 propositions")),
        "{e:?}"
    );
    // Built in code, deeper than an engine compiles: an error before anything recurses.
    // (Not much deeper: dropping a boxed tree recurses too, on the test thread's small stack.)
    let mut deep = Antecedent::is("x", "LOW");
    for _ in 0..3_000 {
        deep = Antecedent::is("x", "LOW").and(deep);
    }
    let e = rule_error(gappy().push_rule(Rule::new(deep).then("u", "LOW")));
    assert!(matches!(e, RuleError::TooDeep { .. }), "{e:?}");
}

#[test]
fn coverage_never_reports_an_unchecked_grid_as_complete() {
    let mut b = Engine::builder();
    for k in 0..23 {
        b = b.input(InputVariable::new(format!("x{k}"), 0.0, 1.0).term("LOW", tri(0.0, 0.0, 0.4)));
    }
    let engine = b
        .output(OutputVariable::new("u", 0.0, 1.0).term("A", tri(0.0, 0.5, 1.0)))
        .rule("if x0 is LOW then u is A")
        .build()
        .unwrap();
    // 2^23 points exceed the grid budget: nothing is evaluated, and that is not "complete".
    // A huge point count returns at once instead of stepping down from usize::MAX.
    for points in [2, usize::MAX] {
        let c = engine.coverage(points);
        assert_eq!(c.evaluated, 0);
        assert!(!c.is_complete());
        assert!(c.to_string().starts_with("not checked"), "{c}");
    }
}

#[test]
fn or_not_hedges_any_and_weights_behave() {
    let b = gappy()
        .rule("if x is LOW or x is HIGH then u is HIGH with 0.5")
        .rule("if not (x is LOW) and y is any then u is LOW")
        .rule("if x is very LOW then u is somewhat LOW");
    let engine = b.build().unwrap();
    let mut s = engine.scratch();
    let mut out = [0.0];
    engine.evaluate_into(&[0.1, 0.9], &mut s, &mut out).unwrap();
    let low = 1.0 - 0.1 / 0.4; // LOW(0.1) on the falling edge of (0, 0, 0.4)
    let f = s.firing_strengths();
    assert!((f[0] - 0.5 * low).abs() < 1e-15, "{f:?}");
    assert!((f[1] - (1.0 - low)).abs() < 1e-15, "{f:?}");
    assert!((f[2] - low * low).abs() < 1e-15, "{f:?}");
    assert!(out[0] > 0.0 && out[0] < 1.0);
}

#[test]
fn several_outputs_and_consequents() {
    let engine = Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("LOW", tri(0.0, 0.0, 1.0))
                .term("HIGH", tri(0.0, 1.0, 1.0)),
        )
        .output(
            OutputVariable::new("u", 0.0, 1.0)
                .term("LOW", tri(0.0, 0.0, 1.0))
                .term("HIGH", tri(0.0, 1.0, 1.0)),
        )
        .output(
            OutputVariable::new("v", -1.0, 1.0)
                .term("NEG", tri(-1.0, -1.0, 0.0))
                .term("POS", tri(0.0, 1.0, 1.0)),
        )
        .rule("if x is LOW then u is HIGH and v is NEG")
        .rule("if x is HIGH then u is LOW and v is POS")
        .build()
        .unwrap();
    let lo = engine.evaluate(&[0.0]).unwrap();
    let hi = engine.evaluate(&[1.0]).unwrap();
    assert!(
        lo[0] > 0.5 && lo[1] < 0.0 && hi[0] < 0.5 && hi[1] > 0.0,
        "{lo:?} {hi:?}"
    );
}

fn paper_with(conj: TNormKind, imp: TNormKind, agg: SNormKind, defuzz: DefuzzifierKind) -> Engine {
    let mut spec = paper::builder(Sampling::default(), defuzz)
        .unwrap()
        .conjunction(conj)
        .implication(imp)
        .into_spec()
        .unwrap();
    spec.outputs[0].aggregation = agg;
    Engine::from_spec(spec).unwrap()
}

#[test]
fn folding_applies_only_where_the_algebra_allows() {
    let b = DefuzzifierKind::Bisector(Default::default());
    assert!(
        paper_with(
            TNormKind::Minimum,
            TNormKind::Minimum,
            SNormKind::Maximum,
            b.clone()
        )
        .folds(0)
    );
    assert!(
        paper_with(
            TNormKind::Minimum,
            TNormKind::AlgebraicProduct,
            SNormKind::Maximum,
            b.clone()
        )
        .folds(0)
    );
    assert!(
        !paper_with(
            TNormKind::Minimum,
            TNormKind::Minimum,
            SNormKind::AlgebraicSum,
            b.clone()
        )
        .folds(0)
    );
    assert!(!paper::engine().unwrap().without_folding().folds(0));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The fold path gives the same numbers as the general path, bit for bit, for both
    /// foldable implications and both integral defuzzifiers.
    #[test]
    fn fold_path_equals_general_path(e in -1.2f64..1.2, de in -1.2f64..1.2, product in any::<bool>(), centroid in any::<bool>()) {
        let imp = if product { TNormKind::AlgebraicProduct } else { TNormKind::Minimum };
        let d = if centroid { DefuzzifierKind::Centroid(Default::default()) } else { DefuzzifierKind::Bisector(Default::default()) };
        let fold = paper_with(TNormKind::Minimum, imp, SNormKind::Maximum, d);
        let general = fold.clone().without_folding();
        let (mut s1, mut s2) = (fold.scratch(), general.scratch());
        let (mut o1, mut o2) = ([0.0], [0.0]);
        fold.evaluate_into(&[e, de], &mut s1, &mut o1).unwrap();
        general.evaluate_into(&[e, de], &mut s2, &mut o2).unwrap();
        prop_assert_eq!(s1.aggregate(0), s2.aggregate(0));
        prop_assert_eq!(o1[0].to_bits(), o2[0].to_bits());
    }

    /// Any input, NaN and infinities included, gives a value or a documented error: no panic.
    #[test]
    fn evaluate_never_panics(e in any::<f64>(), de in any::<f64>()) {
        let engine = paper::engine().unwrap();
        match engine.evaluate(&[e, de]) {
            Ok(v) => prop_assert!((-1.0..=1.0).contains(&v[0])),
            Err(EvalError::NotANumber { .. }) => prop_assert!(e.is_nan() || de.is_nan()),
            Err(other) => prop_assert!(false, "unexpected {other:?}"),
        }
    }

    /// Fold == general on random rule bases: triangles with zero regions (the per-block
    /// pruning skips whole blocks), any number of terms, random weights and grids, both
    /// foldable implications.
    #[test]
    fn fold_path_equals_general_path_on_random_rule_bases(
        outs in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0), 1..12),
        rules in proptest::collection::vec((0usize..4, 0usize..64, 0.0f64..=1.0), 1..40),
        points in 2usize..300,
        product in any::<bool>(),
        x in -0.1f64..1.1,
    ) {
        let mut input = InputVariable::new("x", 0.0, 1.0);
        for (k, c) in [0.0, 0.3, 0.6, 1.0].into_iter().enumerate() {
            input = input.term(format!("I{k}"), tri(c - 0.35, c, c + 0.35));
        }
        let mut output = OutputVariable::new("u", 0.0, 1.0).sampling(Sampling { points, ..Sampling::default() });
        for (k, &(a, b, c)) in outs.iter().enumerate() {
            let mut v = [a, b, c];
            v.sort_by(f64::total_cmp);
            output = output.term(format!("O{k}"), Triangle::new(v[0], v[1], v[2] + 1e-3).unwrap());
        }
        let mut b = Engine::builder()
            .input(input)
            .output(output)
            .implication(if product { TNormKind::AlgebraicProduct } else { TNormKind::Minimum });
        for &(i, o, w) in &rules {
            b = b.rule(format!("if x is I{i} then u is O{} with {w:?}", o % outs.len()));
        }
        let mut spec = b.into_spec().unwrap();
        spec.outputs[0].fallback = Fallback::Value(0.5);
        let fold = Engine::from_spec(spec).unwrap();
        prop_assert!(fold.folds(0));
        let general = fold.clone().without_folding();
        let (mut s1, mut s2) = (fold.scratch(), general.scratch());
        let (mut o1, mut o2) = ([0.0], [0.0]);
        fold.evaluate_into(&[x], &mut s1, &mut o1).unwrap();
        general.evaluate_into(&[x], &mut s2, &mut o2).unwrap();
        prop_assert_eq!(s1.aggregate(0), s2.aggregate(0));
        prop_assert_eq!(o1[0].to_bits(), o2[0].to_bits());
    }
}
