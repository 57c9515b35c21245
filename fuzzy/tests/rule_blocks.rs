//! Issue 10, rule blocks: each block's own operators, activation methods and `enabled`,
//! through the engine and the RON and `.fll` formats (split from `inference_options.rs`).

#![allow(clippy::unwrap_used, clippy::panic)]

mod common;

use fuzzy::term::Triangle;
use fuzzy::{Engine, Fallback, FileFormat, InputVariable, OutputVariable};

fn tri(a: f64, b: f64, c: f64) -> Triangle {
    Triangle::new(a, b, c).unwrap()
}

use fuzzy::norm::{SNormKind, TNormKind};
use fuzzy::rule::{Activation, Comparison, RuleBase};
use fuzzy::{LoadError, SpecError};
use proptest::prelude::*;

fn r(text: &str) -> fuzzy::rule::Rule {
    text.parse().unwrap()
}

/// Two inputs, one output, the rules of corpus engine 15: strengths a, b, min(1−a, 1−b),
/// min(a, b).
fn base() -> fuzzy::EngineBuilder {
    Engine::builder()
        .input(
            InputVariable::new("a", 0.0, 1.0)
                .term("lo", tri(-1.0, 0.0, 1.0))
                .term("hi", tri(0.0, 1.0, 2.0)),
        )
        .input(
            InputVariable::new("b", 0.0, 1.0)
                .term("lo", tri(-1.0, 0.0, 1.0))
                .term("hi", tri(0.0, 1.0, 2.0)),
        )
        .output(
            OutputVariable::new("y", 0.0, 1.0)
                .term("lo", tri(0.0, 0.0, 1.0))
                .term("hi", tri(0.0, 1.0, 1.0))
                .fallback(Fallback::Value(0.5)),
        )
}

fn ranked(activation: Activation) -> RuleBase {
    RuleBase::named("ranked")
        .activation(activation)
        .rule(r("if a is hi then y is hi"))
        .rule(r("if b is hi then y is hi"))
        .rule(r("if a is lo and b is lo then y is lo"))
        .rule(r("if a is hi and b is hi then y is hi"))
}

fn strengths(engine: &Engine, x: [f64; 2]) -> Vec<f64> {
    let mut s = engine.scratch();
    engine.evaluate_into(&x, &mut s, &mut [0.0]).unwrap();
    s.firing_strengths().to_vec()
}

/// Each block uses its own operators; rules are numbered across blocks; a disabled
/// block fires nothing; the first block is the builder's.
#[test]
fn blocks_have_their_own_operators() {
    let engine = base()
        .rule("if a is hi and b is hi then y is hi")
        .block(
            RuleBase::named("product")
                .conjunction(TNormKind::AlgebraicProduct)
                .disjunction(SNormKind::AlgebraicSum)
                .rule(r("if a is hi and b is hi then y is hi"))
                .rule(r("if a is hi or b is hi then y is lo")),
        )
        .block(
            RuleBase::named("off")
                .enabled(false)
                .rule(r("if a is hi then y is lo")),
        )
        .build()
        .unwrap();
    assert_eq!(engine.rules().len(), 4);
    assert_eq!(engine.spec().all_blocks().count(), 3);
    let w = strengths(&engine, [0.8, 0.5]);
    // min(0.8, 0.5); 0.8 · 0.5; 0.8 + 0.5 − 0.4; disabled.
    assert_eq!(w, [0.5, 0.8 * 0.5, 0.8 + 0.5 - 0.8 * 0.5, 0.0]);
}

/// The activation methods through the engine, at a = 0.8, b = 0.4 (strengths 0.8, 0.4,
/// 0.2, 0.4), as pyfuzzylite 8 selects them.
#[test]
fn activation_methods_select_rules() {
    let cases = [
        (Activation::General, [0.8, 0.4, 0.2, 0.4]),
        (
            Activation::Highest {
                count: 2,
                threshold: 0.0,
            },
            [0.8, 0.4, 0.0, 0.0],
        ),
        (
            Activation::Lowest {
                count: 1,
                threshold: 0.0,
            },
            [0.0, 0.0, 0.2, 0.0],
        ),
        (
            Activation::First {
                count: 2,
                threshold: 0.3,
            },
            [0.8, 0.4, 0.0, 0.0],
        ),
        (
            Activation::Last {
                count: 1,
                threshold: 0.0,
            },
            [0.0, 0.0, 0.0, 0.4],
        ),
        (
            Activation::Threshold {
                comparison: Comparison::LessOrEqual,
                value: 0.4,
            },
            [0.0, 0.4, 0.2, 0.4],
        ),
    ];
    for (activation, want) in cases {
        let engine = base().block(ranked(activation)).build().unwrap();
        let w = strengths(&engine, [0.8, 0.4]);
        for (g, e) in w.iter().zip(want) {
            assert!((g - e).abs() < 1e-12, "{activation:?}: {w:?}");
        }
    }
    let engine = base()
        .block(ranked(Activation::Proportional))
        .build()
        .unwrap();
    let w = strengths(&engine, [0.8, 0.4]);
    let sum = 0.8 + 0.4 + 0.2 + 0.4;
    assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12, "{w:?}");
    assert!((w[0] - 0.8 / sum).abs() < 1e-12);
}

/// A rule its block drops concludes nothing, even `y is not lo` (not(0) would be 1).
#[test]
fn dropped_rules_conclude_nothing_even_through_not() {
    let engine = base()
        .block(
            RuleBase::named("one")
                .activation(Activation::Highest {
                    count: 1,
                    threshold: 0.0,
                })
                .rule(r("if a is hi then y is hi"))
                .rule(r("if b is hi then y is not lo")),
        )
        .build()
        .unwrap();
    let mut s = engine.scratch();
    engine
        .evaluate_into(&[0.9, 0.2], &mut s, &mut [0.0])
        .unwrap();
    assert_eq!(s.firing_strengths(), &[0.9, 0.0]);
    let general = base()
        .rule("if a is hi then y is hi")
        .rule("if b is hi then y is not lo")
        .build()
        .unwrap();
    let (x, y) = (
        engine.evaluate(&[0.9, 0.2]).unwrap()[0],
        general.evaluate(&[0.9, 0.2]).unwrap()[0],
    );
    assert_ne!(
        x, y,
        "the `not lo` conclusion must only count in the general block"
    );
}

/// A bad count or threshold is a typed build error naming the block.
#[test]
fn bad_activation_parameters_name_the_block() {
    let bad = [
        Activation::First {
            count: 0,
            threshold: 0.0,
        },
        Activation::Highest {
            count: 1,
            threshold: f64::NAN,
        },
        Activation::Threshold {
            comparison: Comparison::Equal,
            value: 1.5,
        },
    ];
    for a in bad {
        let e = base().block(ranked(a)).build().unwrap_err();
        let text = e.to_string();
        assert!(
            matches!(
                e,
                fuzzy::Error::Spec(SpecError::Activation { index: 1, .. })
            ),
            "{a:?}: {e:?}"
        );
        assert!(text.contains("rule block `ranked`"), "{text}");
    }
}

/// Blocks and activation methods in RON: a single block stays the plain form, more
/// blocks are a `blocks` list; both read back to the same engine.
#[test]
fn ron_writes_blocks_and_reads_them_back() {
    let plain = base().rule("if a is hi then y is hi").build().unwrap();
    let text = plain.to_string_as(FileFormat::Ron).unwrap();
    assert!(
        !text.contains("blocks") && !text.contains("activation"),
        "{text}"
    );
    let engine = base()
        .rule("if a is hi then y is hi")
        .activation(Activation::Proportional)
        .block(
            ranked(Activation::Threshold {
                comparison: Comparison::GreaterThan,
                value: 0.25,
            })
            .conjunction(TNormKind::AlgebraicProduct),
        )
        .block(
            RuleBase::default()
                .enabled(false)
                .rule(r("if b is lo then y is lo")),
        )
        .build()
        .unwrap();
    let text = engine.to_string_as(FileFormat::Ron).unwrap();
    assert!(text.contains("activation: Proportional"), "{text}");
    assert!(
        text.contains("activation: Threshold(comparison: GreaterThan, value: 0.25)"),
        "{text}"
    );
    assert!(text.contains("enabled: false"), "{text}");
    let back = Engine::from_str_as(FileFormat::Ron, &text).unwrap();
    assert_eq!(back.spec(), engine.spec());
    assert_eq!(back.to_string_as(FileFormat::Ron).unwrap(), text);
    // In .fll too: three RuleBlock sections.
    let fll = engine.to_string_as(FileFormat::Fll).unwrap();
    assert_eq!(fll.matches("RuleBlock:").count(), 3, "{fll}");
    assert!(fll.contains("activation: Threshold > 0.25"), "{fll}");
    let back = Engine::from_str_as(FileFormat::Fll, &fll).unwrap();
    // The same blocks and strengths (the outputs differ only by fuzzylite's grid).
    assert_eq!(back.spec().blocks.len(), 2);
    assert_eq!(
        back.spec().blocks[0].activation,
        engine.spec().blocks[0].activation
    );
    for x in [[0.1, 0.9], [0.7, 0.6], [1.0, 0.0]] {
        assert_eq!(strengths(&back, x), strengths(&engine, x));
    }
    // A .fis holds one block.
    let e = engine.to_string_as(FileFormat::Fis).unwrap_err();
    assert!(e.to_string().contains("rule block `ranked`"), "{e}");
}

/// Errors in blocks are placed in the file: a bad count at the block's `activation`,
/// an unknown operator at its value, a rule at its word.
#[test]
fn ron_errors_in_blocks_have_line_and_column() {
    let engine = base()
        .rule("if a is hi then y is hi")
        .block(ranked(Activation::First {
            count: 2,
            threshold: 0.0,
        }))
        .build()
        .unwrap();
    let text = engine.to_string_as(FileFormat::Ron).unwrap();
    let line_of =
        |needle: &str, src: &str| src.lines().position(|l| l.contains(needle)).unwrap() + 1;
    let bad = text.replace("count: 2", "count: 0");
    let e = Engine::from_str_as(FileFormat::Ron, &bad).unwrap_err();
    assert!(matches!(e, LoadError::Spec { .. }), "{e:?}");
    assert!(e.to_string().contains("rule block `ranked`"), "{e}");
    assert_eq!(e.location().unwrap().line, line_of("count: 0", &bad), "{e}");
    let bad = text.replace(
        "activation: First",
        "conjunction: Minimun,\n            activation: First",
    );
    let e = Engine::from_str_as(FileFormat::Ron, &bad).unwrap_err();
    assert!(matches!(e, LoadError::UnknownVariant { .. }), "{e:?}");
    assert!(e.to_string().contains("Minimun"), "{e}");
    assert_eq!(e.location().unwrap().line, line_of("Minimun", &bad), "{e}");
    let bad = text.replace("if a is lo and b is lo", "if a is lo and b is LOW");
    let e = Engine::from_str_as(FileFormat::Ron, &bad).unwrap_err();
    assert!(matches!(e, LoadError::Rule { .. }), "{e:?}");
    assert_eq!(e.location().unwrap().line, line_of("b is LOW", &bad), "{e}");
}

/// In `.fll`: an unknown activation method and a bad count, with line and column.
#[test]
fn fll_activation_errors_are_located() {
    let engine = base().block(ranked(Activation::General)).build().unwrap();
    let fll = engine.to_string_as(FileFormat::Fll).unwrap();
    let lines: Vec<&str> = fll.lines().collect();
    let line = lines
        .iter()
        .rposition(|l| l.contains("activation:"))
        .unwrap()
        + 1;
    let at = |src: String| {
        let e = Engine::from_str_as(FileFormat::Fll, &src).unwrap_err();
        let (line, column) = e.location().map(|l| (l.line, l.column)).unwrap();
        (e, line, column)
    };
    let src = fll.replacen(
        "activation: General\n  rule: if a is hi",
        "activation: Highst 2\n  rule: if a is hi",
        1,
    );
    let (e, l, c) = at(src);
    assert!(matches!(e, LoadError::UnknownVariant { .. }), "{e:?}");
    assert!(e.to_string().contains("Highest"), "{e}");
    assert_eq!((l, c), (line, 15));
    let src = fll.replacen(
        "activation: General\n  rule: if a is hi",
        "activation: Last 0\n  rule: if a is hi",
        1,
    );
    let (e, l, _) = at(src);
    assert!(e.to_string().contains("rule block `ranked`"), "{e}");
    assert_eq!(l, line);
    let src = fll.replacen(
        "activation: General\n  rule: if a is hi",
        "activation: First two\n  rule: if a is hi",
        1,
    );
    let (e, l, c) = at(src);
    assert!(matches!(e, LoadError::Syntax { .. }), "{e:?}");
    assert_eq!((l, c), (line, 21));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Fold == general with several blocks and any activation method: the activation
    /// only changes the strengths, which both paths then fold or aggregate the same.
    #[test]
    fn fold_equals_general_with_blocks(
        rules in proptest::collection::vec((0usize..2, 0usize..2, 0usize..2, 0.0f64..=1.0), 1..12),
        split in proptest::collection::vec(any::<prop::sample::Index>(), 0..3),
        acts in proptest::collection::vec(common::specs::activation(), 3),
        product in any::<bool>(),
        x in proptest::collection::vec(-0.1f64..1.1, 2),
    ) {
        let imp = if product { TNormKind::AlgebraicProduct } else { TNormKind::Minimum };
        let texts: Vec<String> = rules.iter().map(|&(i, j, o, w)| {
            let t = ["lo", "hi"];
            format!("if a is {} and b is {} then y is {} with {w:?}", t[i], t[j], t[o])
        }).collect();
        let mut cuts: Vec<usize> = split.iter().map(|s| s.index(texts.len() + 1)).collect();
        cuts.sort_unstable();
        let mut b = base().implication(imp).activation(acts[0]);
        let mut start = 0;
        for (k, &cut) in cuts.iter().chain([texts.len()].iter()).enumerate() {
            let chunk = &texts[start..cut.max(start)];
            start = cut.max(start);
            if k == 0 {
                for t in chunk { b = b.rule(t.clone()); }
            } else {
                let mut block = RuleBase::default().implication(imp).activation(acts[k % 3]);
                for t in chunk { block = block.rule(r(t)); }
                b = b.block(block);
            }
        }
        let fold = b.build().unwrap();
        prop_assert!(fold.folds(0));
        let general = fold.clone().without_folding();
        let (mut s1, mut s2) = (fold.scratch(), general.scratch());
        let (mut o1, mut o2) = ([0.0], [0.0]);
        fold.evaluate_into(&x, &mut s1, &mut o1).unwrap();
        general.evaluate_into(&x, &mut s2, &mut o2).unwrap();
        prop_assert_eq!(s1.firing_strengths(), s2.firing_strengths());
        prop_assert_eq!(s1.aggregate(0), s2.aggregate(0));
        prop_assert_eq!(o1[0].to_bits(), o2[0].to_bits());
    }
}
