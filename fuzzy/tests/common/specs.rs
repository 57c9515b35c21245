//! Strategies for generated engine specifications, shared by the round-trip tests of every
//! format (`ron_roundtrip.rs`, `formats_roundtrip.rs`).

// Strategies unwrap values they built valid; not every test binary uses every strategy.
#![allow(clippy::unwrap_used, clippy::panic, dead_code)]

use fuzzy::defuzz::{
    Bisector, BisectorMode, Centroid, DefuzzifierKind, Integration, LargestOfMaximum, MaximumMode,
    MeanOfMaximum, Placement, Sampling, SmallestOfMaximum,
};
use fuzzy::norm::{SNormKind, TNormKind};
use fuzzy::rule::{Activation, Antecedent, Comparison, Hedge, Rule, RuleBase};
use fuzzy::term::{
    Arc, Bell, Binary, Concave, Constant, Cosine, Discrete, FormulaShape, Gaussian,
    GaussianProduct, PiShape, Ramp, Rectangle, SShape, SemiEllipse, Shape, Sigmoid,
    SigmoidDifference, SigmoidProduct, Spike, Term, Trapezoid, Triangle, ZShape,
};
use fuzzy::{EngineSpec, Fallback, InputVariable, OutOfRange, OutputVariable, Universe};
use proptest::prelude::*;

/// A finite number with full precision and an occasional awkward value.
pub fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -3.0..3.0f64,
        1 => Just(-0.0),
        1 => prop_oneof![Just(1e-300), Just(-1e300), Just(0.1), Just(1.0 / 3.0), Just(f64::MIN_POSITIVE)],
    ]
}

pub fn positive() -> impl Strategy<Value = f64> {
    prop_oneof![8 => 1e-3..5.0f64, 1 => Just(f64::MIN_POSITIVE), 1 => Just(1e200)]
}

pub fn nonzero() -> impl Strategy<Value = f64> {
    (positive(), any::<bool>()).prop_map(|(v, neg)| if neg { -v } else { v })
}

/// `n` strictly increasing numbers.
pub fn increasing(n: usize) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-3.0..3.0f64, n).prop_filter_map("distinct", |mut v| {
        v.sort_by(f64::total_cmp);
        v.windows(2).all(|w| w[0] < w[1]).then_some(v)
    })
}

pub fn height() -> impl Strategy<Value = f64> {
    prop_oneof![3 => Just(1.0), 1 => 1e-3..=1.0f64]
}

/// Every built-in shape, with valid parameters.
pub fn shape() -> impl Strategy<Value = Shape> {
    let inf_or = |v: f64, inf: f64, pick: bool| if pick { inf } else { v };
    let kinds = prop_oneof![
        // Open feet at ±∞ too (fuzzylite's shoulders, issue 10).
        (increasing(3), any::<(bool, bool)>()).prop_map(move |(v, (l, r))| {
            let (a, c) = (
                inf_or(v[0], f64::NEG_INFINITY, l),
                inf_or(v[2], f64::INFINITY, r),
            );
            Shape::from(Triangle::new(a, v[1], c).unwrap())
        }),
        (increasing(4), any::<bool>(), any::<(bool, bool)>()).prop_map(move |(v, flat, (l, r))| {
            // Also a degenerate plateau b = c.
            let c = if flat { v[1] } else { v[2] };
            let (a, d) = (
                inf_or(v[0], f64::NEG_INFINITY, l),
                inf_or(v[3], f64::INFINITY, r),
            );
            Shape::from(Trapezoid::new(a, v[1], c, d).unwrap())
        }),
        increasing(2).prop_map(|v| Shape::from(Rectangle::new(v[0], v[1]).unwrap())),
        (number(), positive()).prop_map(|(m, s)| Shape::from(Gaussian::new(m, s).unwrap())),
        (
            increasing(2),
            positive(),
            positive(),
            any::<bool>(),
            any::<bool>()
        )
            .prop_map(move |(m, s1, s2, l, r)| {
                let (ma, sa) = (
                    inf_or(m[0], f64::NEG_INFINITY, l),
                    inf_or(s1, f64::INFINITY, l),
                );
                let (mb, sb) = (inf_or(m[1], f64::INFINITY, r), inf_or(s2, f64::INFINITY, r));
                Shape::from(GaussianProduct::new(ma, sa, mb, sb).unwrap())
            }),
        (number(), positive(), positive())
            .prop_map(|(c, w, s)| Shape::from(Bell::new(c, w, s).unwrap())),
        (number(), nonzero()).prop_map(|(c, s)| Shape::from(Sigmoid::new(c, s).unwrap())),
        (number(), nonzero(), nonzero(), number())
            .prop_map(|(l, r, f, rr)| Shape::from(SigmoidDifference::new(l, r, f, rr).unwrap())),
        (number(), nonzero(), nonzero(), number())
            .prop_map(|(l, r, f, rr)| Shape::from(SigmoidProduct::new(l, r, f, rr).unwrap())),
        increasing(2).prop_map(|v| Shape::from(SShape::new(v[0], v[1]).unwrap())),
        increasing(2).prop_map(|v| Shape::from(ZShape::new(v[0], v[1]).unwrap())),
        (increasing(4), any::<bool>()).prop_map(|(v, flat)| {
            let tr = if flat { v[1] } else { v[2] };
            Shape::from(PiShape::new(v[0], v[1], tr, v[3]).unwrap())
        }),
        (increasing(2), any::<bool>()).prop_map(|(v, down)| {
            let (s, e) = if down { (v[1], v[0]) } else { (v[0], v[1]) };
            Shape::from(Ramp::new(s, e).unwrap())
        }),
        (number(), positive()).prop_map(|(c, w)| Shape::from(Spike::new(c, w).unwrap())),
        (number(), positive()).prop_map(|(c, w)| Shape::from(Cosine::new(c, w).unwrap())),
        (increasing(2), any::<bool>()).prop_map(|(v, down)| {
            let (i, e) = if down { (v[1], v[0]) } else { (v[0], v[1]) };
            Shape::from(Concave::new(i, e).unwrap())
        }),
        (increasing(2), any::<bool>(), any::<bool>()).prop_map(|(v, down, inf)| {
            let (s, d) = if down { (v[1], v[0]) } else { (v[0], v[1]) };
            let d = if inf {
                if down {
                    f64::NEG_INFINITY
                } else {
                    f64::INFINITY
                }
            } else {
                d
            };
            Shape::from(Binary::new(s, d).unwrap())
        }),
        (0.0..=1.0f64).prop_map(|v| Shape::from(Constant::new(v).unwrap())),
        (increasing(2), any::<bool>()).prop_map(|(v, down)| {
            let (s, e) = if down { (v[1], v[0]) } else { (v[0], v[1]) };
            Shape::from(Arc::new(s, e).unwrap())
        }),
        (increasing(2), any::<bool>()).prop_map(|(v, reversed)| {
            let (s, e) = if reversed { (v[1], v[0]) } else { (v[0], v[1]) };
            Shape::from(SemiEllipse::new(s, e).unwrap())
        }),
        (1usize..6)
            .prop_flat_map(|n| (increasing(n), proptest::collection::vec(0.0..=1.0f64, n)))
            .prop_map(|(xs, ys)| Shape::from(
                Discrete::new(xs.into_iter().zip(ys).collect::<Vec<_>>()).unwrap()
            )),
    ];
    prop_oneof![
        20 => (kinds, height()).prop_map(|(s, h)| s.with_height(h).unwrap()),
        // At height 1: a formula's height is written into its text, so a file gives the
        // same degrees back but not the same shape.
        1 => formula_shape(),
    ]
}

/// A [`FormulaShape`] of `x`: a bump, a Gaussian, a square root (no value below its
/// start, degree 0 there) or a wave, with the file-format numbers of `number()`.
pub fn formula_shape() -> impl Strategy<Value = Shape> {
    let text = prop_oneof![
        (number(), positive()).prop_map(|(m, w)| format!("1 - abs(x - ({m:?})) / {w:?}")),
        (number(), positive()).prop_map(|(m, s)| format!("exp(-((x - ({m:?})) / {s:?})^2)")),
        number().prop_map(|m| format!("sqrt(x - ({m:?}))")),
        (0.0..=1.0f64, -2.0..=2.0f64).prop_map(|(a, b)| format!("{a:?} + {b:?} * sin(3*x)")),
    ];
    text.prop_map(|t| Shape::from(FormulaShape::new(t).unwrap()))
}

pub fn tnorm() -> impl Strategy<Value = TNormKind> {
    proptest::sample::select(TNormKind::ALL.to_vec())
}

pub fn snorm() -> impl Strategy<Value = SNormKind> {
    proptest::sample::select(SNormKind::ALL.to_vec())
}

pub fn defuzzifier() -> impl Strategy<Value = DefuzzifierKind> {
    let integration = prop_oneof![Just(Integration::Linear), Just(Integration::Sum)];
    let mode = prop_oneof![
        Just(BisectorMode::Continuous),
        Just(BisectorMode::Matlab),
        Just(BisectorMode::Fuzzylite),
        Just(BisectorMode::Fuzzylite6)
    ];
    let max = prop_oneof![Just(MaximumMode::Exact), Just(MaximumMode::Fuzzylite6)];
    prop_oneof![
        integration
            .clone()
            .prop_map(|integration| DefuzzifierKind::Centroid(Centroid { integration })),
        (integration, mode).prop_map(|(integration, mode)| DefuzzifierKind::Bisector(Bisector {
            integration,
            mode
        })),
        max.clone()
            .prop_map(|mode| DefuzzifierKind::MeanOfMaximum(MeanOfMaximum { mode })),
        max.clone()
            .prop_map(|mode| DefuzzifierKind::SmallestOfMaximum(SmallestOfMaximum { mode })),
        max.prop_map(|mode| DefuzzifierKind::LargestOfMaximum(LargestOfMaximum { mode })),
    ]
}

pub fn sampling() -> impl Strategy<Value = Sampling> {
    prop_oneof![
        2 => Just(Sampling::default()),
        1 => (2usize..300, prop_oneof![Just(Placement::Endpoints), Just(Placement::Midpoints)])
            .prop_map(|(points, placement)| Sampling { points, placement }),
    ]
}

pub fn fallback() -> impl Strategy<Value = Fallback> {
    prop_oneof![
        Just(Fallback::Error),
        Just(Fallback::Hold),
        number().prop_map(Fallback::Value),
        number().prop_map(Fallback::HoldOr),
    ]
}

pub fn universe() -> impl Strategy<Value = Universe> {
    prop_oneof![
        3 => increasing(2).prop_map(|v| Universe::new(v[0], v[1])),
        1 => Just(Universe::new(-1.0, 1.0)),
    ]
}

/// Names that rules can use: any script, unique by their index.
pub fn name(prefix: &'static [&'static str], i: usize) -> impl Strategy<Value = String> {
    proptest::sample::select(prefix).prop_map(move |p| format!("{p}{i}"))
}

pub const VARIABLE_PREFIXES: &[&str] = &["e", "de", "température", "x_", "Speed", "ψ"];
pub const TERM_PREFIXES: &[&str] = &["NB", "Z", "pb", "Ñ", "t_", "HIGH"];

pub fn terms(n: usize) -> impl Strategy<Value = Vec<Term>> {
    (0..n)
        .map(|i| (name(TERM_PREFIXES, i), shape()).prop_map(|(n, s)| Term::new(n, s)))
        .collect::<Vec<_>>()
}

pub fn input(i: usize) -> impl Strategy<Value = InputVariable> {
    (
        name(VARIABLE_PREFIXES, i),
        universe(),
        proptest::sample::select(vec![OutOfRange::Clamp, OutOfRange::Reject, OutOfRange::Raw]),
        (1usize..4).prop_flat_map(terms),
    )
        .prop_map(|(name, range, out_of_range, terms)| InputVariable {
            name,
            range,
            out_of_range,
            terms,
        })
}

pub fn output(i: usize) -> impl Strategy<Value = OutputVariable> {
    (
        name(VARIABLE_PREFIXES, i),
        universe(),
        snorm(),
        defuzzifier(),
        sampling(),
        (fallback(), any::<bool>()),
        (1usize..4).prop_flat_map(terms),
    )
        .prop_map(
            |(name, range, aggregation, defuzzifier, sampling, (fallback, lock_range), terms)| {
                OutputVariable {
                    name,
                    range,
                    aggregation,
                    defuzzifier,
                    sampling,
                    // A fallback value lies in the universe (outside it is a build error).
                    fallback: match fallback {
                        Fallback::Value(v) => Fallback::Value(range.clamp(v)),
                        Fallback::HoldOr(v) => Fallback::HoldOr(range.clamp(v)),
                        other => other,
                    },
                    lock_range,
                    terms,
                }
            },
        )
}

pub fn hedges() -> impl Strategy<Value = Vec<Hedge>> {
    let hedge = proptest::sample::select(vec![
        Hedge::Not,
        Hedge::Very,
        Hedge::Somewhat,
        Hedge::Extremely,
        Hedge::Seldom,
    ]);
    proptest::collection::vec(hedge, 0..3)
}

/// An antecedent over `inputs` (name, term names).
pub fn antecedent(inputs: Vec<(String, Vec<String>)>) -> impl Strategy<Value = Antecedent> {
    let leaf = (
        proptest::sample::select(inputs),
        hedges(),
        any::<prop::sample::Index>(),
        0..8u8,
    )
        .prop_map(|((v, terms), hedges, t, any_term)| {
            if any_term == 0 {
                Antecedent::any(v)
            } else {
                Antecedent::is_hedged(v, &hedges, t.get(&terms).clone())
            }
        });
    leaf.prop_recursive(3, 12, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| a.and(b)),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| a.or(b)),
            inner.prop_map(Antecedent::not),
        ]
    })
}

pub fn rule(
    inputs: Vec<(String, Vec<String>)>,
    outputs: Vec<(String, Vec<String>)>,
) -> impl Strategy<Value = Rule> {
    let consequent = (
        proptest::sample::select(outputs),
        hedges(),
        any::<prop::sample::Index>(),
    )
        .prop_map(|((v, terms), h, t)| (v, h, t.get(&terms).clone()));
    let weight = prop_oneof![3 => Just(1.0), 1 => 0.0..=1.0f64, 1 => Just(0.0)];
    (
        antecedent(inputs),
        proptest::collection::vec(consequent, 1..3),
        weight,
    )
        .prop_map(|(a, cs, w)| {
            let mut r = Rule::new(a).with_weight(w);
            for (v, h, t) in cs {
                r = r.then_hedged(v, &h, t);
            }
            r
        })
}

pub fn names(vs: &[(String, Vec<Term>)]) -> Vec<(String, Vec<String>)> {
    vs.iter()
        .map(|(n, ts)| (n.clone(), ts.iter().map(|t| t.name().to_string()).collect()))
        .collect()
}

/// A whole specification that builds.
pub fn spec() -> impl Strategy<Value = EngineSpec> {
    let inputs = (1usize..4).prop_flat_map(|n| (0..n).map(input).collect::<Vec<_>>());
    let outputs = (1usize..3).prop_flat_map(|n| (0..n).map(|i| output(10 + i)).collect::<Vec<_>>());
    let engine_name = prop_oneof![
        Just(String::new()),
        "[a-z_ ]{1,12}",
        "\\PC{0,12}",
        Just("quote \" back \\ tab\t".to_string())
    ];
    (engine_name, inputs, outputs, tnorm(), snorm(), tnorm()).prop_flat_map(
        |(name, inputs, outputs, c, d, i)| {
            let ins = names(
                &inputs
                    .iter()
                    .map(|v| (v.name.clone(), v.terms.clone()))
                    .collect::<Vec<_>>(),
            );
            let outs = names(
                &outputs
                    .iter()
                    .map(|v| (v.name.clone(), v.terms.clone()))
                    .collect::<Vec<_>>(),
            );
            (
                proptest::collection::vec(rule(ins, outs), 0..8),
                activation(),
                proptest::collection::vec(block(), 0..3),
            )
                .prop_map(move |(mut rules, activation, extra)| {
                    // Further blocks take a share of the rules each (from the end).
                    let mut blocks = Vec::new();
                    for (mut b, share) in extra {
                        let n = share.index(rules.len() + 1);
                        b.rules = rules.split_off(rules.len() - n);
                        blocks.push(b);
                    }
                    EngineSpec {
                        name: name.clone(),
                        inputs: inputs.clone(),
                        outputs: outputs.clone(),
                        rules: RuleBase {
                            conjunction: c,
                            disjunction: d,
                            implication: i,
                            activation,
                            rules,
                            ..RuleBase::default()
                        },
                        blocks,
                    }
                })
        },
    )
}

/// Every activation method, with parameters fuzzylite's `.fll` can write too (Highest and
/// Lowest without a threshold).
pub fn activation() -> impl Strategy<Value = Activation> {
    let unit = prop_oneof![Just(0.0), Just(0.5), Just(1.0), 0.0..=1.0f64];
    let comparison = proptest::sample::select(Comparison::ALL.to_vec());
    prop_oneof![
        3 => Just(Activation::General),
        1 => Just(Activation::Proportional),
        1 => (comparison, unit.clone()).prop_map(|(comparison, value)| Activation::Threshold { comparison, value }),
        1 => (1usize..4, unit.clone()).prop_map(|(count, threshold)| Activation::First { count, threshold }),
        1 => (1usize..4, unit).prop_map(|(count, threshold)| Activation::Last { count, threshold }),
        1 => (1usize..4).prop_map(|count| Activation::Highest { count, threshold: 0.0 }),
        1 => (1usize..4).prop_map(|count| Activation::Lowest { count, threshold: 0.0 }),
    ]
}

/// A further rule block without rules yet (the caller gives it a share of them, by index).
pub fn block() -> impl Strategy<Value = (RuleBase, prop::sample::Index)> {
    let name = proptest::sample::select(vec!["", "side", "b_2", "Ñ3"]);
    (
        name,
        any::<bool>(),
        tnorm(),
        snorm(),
        tnorm(),
        activation(),
        any::<prop::sample::Index>(),
    )
        .prop_map(|(name, on, c, d, i, a, share)| {
            let b = RuleBase::named(name)
                .enabled(on)
                .conjunction(c)
                .disjunction(d)
                .implication(i)
                .activation(a);
            (b, share)
        })
}
