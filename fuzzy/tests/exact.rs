//! Exact inference (`Sampling::exact`): the paper controller against an independent
//! reference, each shape × implication against 10⁶-point sampling, the laws (odd symmetry,
//! continuity), degenerate sets, and the file form.

#![allow(clippy::unwrap_used, clippy::panic)]

mod common;

use common::paper;
use fuzzy::defuzz::{Bisector, Centroid, DefuzzifierKind, Method, Placement, Sampling};
use fuzzy::norm::TNormKind;
use fuzzy::term::{
    Arc, Bell, Cosine, FormulaShape, Gaussian, GaussianProduct, PiShape, SemiEllipse, Shape,
    Sigmoid, Spike, Trapezoid, Triangle,
};
use fuzzy::{Engine, EngineSpec, Error, InputVariable, OutputVariable, SpecError};
use proptest::prelude::*;

/// tests/exact/paper_reference.csv: e, de, centroid, bisector of the paper controller from
/// mpmath quadrature (tests/exact/reference.py), 10,273 inputs.
fn reference() -> Vec<[f64; 4]> {
    let text = include_str!("exact/paper_reference.csv");
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect()
}

#[test]
fn paper_controller_matches_the_independent_reference_to_1e_9() {
    let rows = reference();
    assert!(rows.len() >= 10_000, "{} rows", rows.len());
    let c = paper::exact(DefuzzifierKind::Centroid(Centroid::default())).unwrap();
    let b = paper::exact(DefuzzifierKind::Bisector(Bisector::default())).unwrap();
    let (mut sc, mut sb) = (c.scratch(), b.scratch());
    let mut out = [0.0];
    let (mut worst_c, mut worst_b) = (0.0_f64, 0.0_f64);
    for [e, de, rc, rb] in rows {
        c.evaluate_into(&[e, de], &mut sc, &mut out).unwrap();
        worst_c = worst_c.max((out[0] - rc).abs());
        b.evaluate_into(&[e, de], &mut sb, &mut out).unwrap();
        worst_b = worst_b.max((out[0] - rb).abs());
    }
    assert!(worst_c <= 1e-9, "centroid off by {worst_c:e}");
    assert!(worst_b <= 1e-9, "bisector off by {worst_b:e}");
}

#[test]
fn paper_controller_is_odd_bit_for_bit_and_zero_at_the_origin() {
    for d in [Method::Centroid, Method::Bisector, Method::MeanOfMaximum] {
        let engine = paper::exact(fuzzy::defuzz::Profile::Default.defuzzifier(d)).unwrap();
        let mut s = engine.scratch();
        let mut out = [0.0];
        engine.evaluate_into(&[0.0, 0.0], &mut s, &mut out).unwrap();
        assert_eq!(out[0].to_bits(), 0.0f64.to_bits(), "{d:?}");
        for i in 0..=200 {
            for j in (0..=200).step_by(7) {
                let (e, de) = (f64::from(i) / 100.0 - 1.0, f64::from(j) / 100.0 - 1.0);
                engine.evaluate_into(&[e, de], &mut s, &mut out).unwrap();
                let a = out[0];
                engine.evaluate_into(&[-e, -de], &mut s, &mut out).unwrap();
                assert_eq!(
                    a.to_bits(),
                    (-out[0] + 0.0).to_bits(),
                    "{d:?} at ({e}, {de})"
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Continuity: a step δ in the inputs moves the output by at most L·δ. The inputs' terms
    /// have slopes below 1/(σ√e) ≤ 41 (narrow Z, σ = 0.015); the output's level sets move
    /// by at most the widest term's 1/slope ratio, so L = 41 · 2 (both inputs) · 25 bounds
    /// the change with room to spare, and a jump would be far above it.
    #[test]
    fn exact_outputs_are_continuous(e in -1.0f64..1.0, de in -1.0f64..1.0, t in -1.0f64..1.0) {
        let engine = paper::exact(DefuzzifierKind::Bisector(Bisector::default())).unwrap();
        let d = 1e-7 * t;
        let a = engine.evaluate(&[e, de])?[0];
        let b = engine.evaluate(&[e + d, de - d])?[0];
        prop_assert!((a - b).abs() <= 41.0 * 2.0 * 25.0 * d.abs() + 1e-12, "{a} vs {b}");
    }
}

/// A two-term output of `shape` and its shifted copy, one input, with `imp`lication.
fn small(shape: Shape, other: Shape, imp: TNormKind, sampling: Sampling, d: Method) -> Engine {
    Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("LO", Triangle::new(-1.0, 0.0, 1.0).unwrap())
                .term("HI", Triangle::new(0.0, 1.0, 2.0).unwrap()),
        )
        .output(
            OutputVariable::new("y", -1.0, 2.0)
                .term("A", shape)
                .term("B", other)
                .sampling(sampling)
                .defuzzifier(fuzzy::defuzz::Profile::Default.defuzzifier(d)),
        )
        .rule("if x is LO then y is A")
        .rule("if x is HI then y is B")
        .implication(imp)
        .build()
        .unwrap()
}

#[test]
fn every_shape_and_implication_matches_a_million_points() {
    let shapes: Vec<(Shape, Shape, f64)> = vec![
        (
            Triangle::new(-0.5, 0.2, 0.8).unwrap().into(),
            Triangle::new(0.3, 0.9, 1.5).unwrap().into(),
            1e-9,
        ),
        (
            Trapezoid::new(-0.8, -0.2, 0.3, 0.9).unwrap().into(),
            Trapezoid::new(0.2, 0.6, 1.0, 1.9).unwrap().into(),
            1e-9,
        ),
        (
            Gaussian::new(0.1, 0.2).unwrap().into(),
            Gaussian::new(0.9, 0.05).unwrap().into(),
            1e-9,
        ),
        (
            GaussianProduct::new(0.0, 0.1, 0.4, 0.3).unwrap().into(),
            GaussianProduct::new(1.2, 0.2, 0.9, 0.1).unwrap().into(),
            1e-9,
        ),
        (
            Spike::new(0.2, 1.0).unwrap().into(),
            Spike::new(1.0, 0.5).unwrap().into(),
            1e-9,
        ),
        (
            Cosine::new(0.0, 1.2).unwrap().into(),
            Cosine::new(1.0, 0.8).unwrap().into(),
            1e-9,
        ),
        (
            SemiEllipse::new(-0.6, 0.7).unwrap().into(),
            SemiEllipse::new(1.5, 0.3).unwrap().into(),
            1e-9,
        ),
        (
            Arc::new(-0.5, 0.4).unwrap().into(),
            Arc::new(1.3, 0.6).unwrap().into(),
            1e-9,
        ),
        (
            PiShape::new(-0.6, -0.1, 0.2, 0.7).unwrap().into(),
            PiShape::new(0.4, 0.8, 1.1, 1.6).unwrap().into(),
            1e-9,
        ),
        (
            Bell::new(0.2, 0.3, 2.0).unwrap().into(),
            Bell::new(1.1, 0.2, 3.0).unwrap().into(),
            1e-8,
        ),
        (
            Sigmoid::new(0.5, -6.0).unwrap().into(),
            Sigmoid::new(1.0, 9.0).unwrap().into(),
            1e-8,
        ),
        // Formulas of x: one smooth, one with kinks where it is clamped to 0 and at its
        // peak, both integrated by quadrature.
        (
            FormulaShape::new("exp(-((x - 0.2) / 0.25)^2)")
                .unwrap()
                .into(),
            FormulaShape::new("1.5 - abs(x - 0.8) / 0.4")
                .unwrap()
                .into(),
            1e-8,
        ),
    ];
    let fine = Sampling::new(1_000_000, Placement::Endpoints);
    for (a, b, tol) in shapes {
        for imp in [TNormKind::Minimum, TNormKind::AlgebraicProduct] {
            for d in [Method::Centroid, Method::Bisector] {
                let exact = small(a.clone(), b.clone(), imp, Sampling::exact(), d);
                let grid = small(a.clone(), b.clone(), imp, fine, d);
                for x in [0.0, 0.2, 0.5, 0.77, 1.0] {
                    let (e, g) = (
                        exact.evaluate(&[x]).unwrap()[0],
                        grid.evaluate(&[x]).unwrap()[0],
                    );
                    // The grid's own error at dx = 3e-6 is about dx² · |μ''| ≤ 1e-8.
                    assert!(
                        (e - g).abs() <= tol.max(2e-8),
                        "{a:?}/{b:?} {imp:?} {d:?} at {x}: {e} vs {g}"
                    );
                }
            }
        }
    }
}

#[test]
fn maxima_are_exact() {
    // Clipped triangles: the plateau of the higher clip is the maximising set.
    let e = small(
        Triangle::new(-1.0, 0.0, 1.0).unwrap().into(),
        Triangle::new(0.0, 1.0, 2.0).unwrap().into(),
        TNormKind::Minimum,
        Sampling::exact(),
        Method::MeanOfMaximum,
    );
    // x = 0.25: A clipped at 0.75 on [−0.25, 0.25] (its plateau), B at 0.25.
    let mom = e.evaluate(&[0.25]).unwrap()[0];
    assert!(mom.abs() < 1e-15, "{mom}");
    let som = small(
        Triangle::new(-1.0, 0.0, 1.0).unwrap().into(),
        Triangle::new(0.0, 1.0, 2.0).unwrap().into(),
        TNormKind::Minimum,
        Sampling::exact(),
        Method::SmallestOfMaximum,
    );
    assert!((som.evaluate(&[0.25]).unwrap()[0] + 0.25).abs() < 1e-15);
}

#[test]
fn degenerate_sets_are_finite() {
    let cases: Vec<(f64, Shape, Shape)> = vec![
        // coincident terms
        (
            1.0,
            Gaussian::new(0.3, 0.2).unwrap().into(),
            Gaussian::new(0.3, 0.2).unwrap().into(),
        ),
        // σ near 0 and a zero-width spike
        (
            1.0,
            Gaussian::new(0.3, 1e-300).unwrap().into(),
            Spike::new(0.5, 1e-310).unwrap().into(),
        ),
        // a universe of 1e300
        (
            1e300,
            Gaussian::new(0.0, 1e299).unwrap().into(),
            Triangle::new(-1e300, 5e299, 1e300).unwrap().into(),
        ),
        // a vertical edge
        (
            1.0,
            Triangle::new(0.5, 0.5, 0.6).unwrap().into(),
            Gaussian::new(-0.5, 0.1).unwrap().into(),
        ),
    ];
    for (w, a, b) in cases {
        for imp in [TNormKind::Minimum, TNormKind::AlgebraicProduct] {
            for d in [
                Method::Centroid,
                Method::Bisector,
                Method::MeanOfMaximum,
                Method::LargestOfMaximum,
            ] {
                let engine = Engine::builder()
                    .input(
                        InputVariable::new("x", 0.0, 1.0)
                            .term("ANY", fuzzy::term::Constant::new(1.0).unwrap()),
                    )
                    .output(
                        OutputVariable::new("y", -w, w)
                            .term("A", a.clone())
                            .term("B", b.clone())
                            .sampling(Sampling::exact())
                            .fallback(fuzzy::Fallback::Value(0.0))
                            .defuzzifier(fuzzy::defuzz::Profile::Default.defuzzifier(d)),
                    )
                    .rule("if x is ANY then y is A")
                    .rule("if x is ANY then y is B")
                    .implication(imp)
                    .build()
                    .unwrap();
                let y = engine.evaluate(&[0.5]);
                let y = y.map(|v| v[0]);
                assert!(
                    y.as_ref().is_ok_and(|v| v.is_finite() && v.abs() <= w),
                    "{a:?} {b:?} {d:?}: {y:?}"
                );
            }
        }
    }
}

#[test]
fn unsupported_combinations_are_build_errors_naming_them() {
    let b = paper::builder(
        Sampling::exact(),
        DefuzzifierKind::Centroid(Centroid::default()),
    )
    .unwrap()
    .implication(TNormKind::BoundedDifference);
    match b.build() {
        Err(Error::Spec(SpecError::Exact { variable, what })) => {
            assert_eq!(variable, "u");
            assert!(what.contains("BoundedDifference"), "{what}");
        }
        other => panic!("{other:?}"),
    }
    struct Mine;
    impl fuzzy::defuzz::Defuzzifier for Mine {
        fn defuzzify(&self, _: &fuzzy::defuzz::Grid, _: &[f64]) -> Option<f64> {
            Some(0.0)
        }
    }
    let custom =
        DefuzzifierKind::Custom(fuzzy::defuzz::CustomDefuzzifier(std::sync::Arc::new(Mine)));
    let err = paper::builder(Sampling::exact(), custom).unwrap().build();
    assert!(
        matches!(err, Err(Error::Spec(SpecError::Exact { .. }))),
        "{err:?}"
    );
}

#[test]
fn exact_sampling_round_trips_through_ron() {
    let text = include_str!("../examples/paper_pd.ron").replace(
        "sampling: (points: 1001, placement: Endpoints)",
        "sampling: (placement: Exact)",
    );
    let spec = EngineSpec::from_ron_str(&text).unwrap();
    assert!(spec.outputs[0].sampling.is_exact());
    let saved = spec.to_ron_string().unwrap();
    assert!(saved.contains("Exact"), "{saved}");
    let back = EngineSpec::from_ron_str(&saved).unwrap();
    assert_eq!(back, spec);
    let engine = Engine::from_spec(back).unwrap();
    assert!(engine.is_exact(0) && engine.grid(0).is_none());
    let reference = paper::exact(DefuzzifierKind::Bisector(Bisector::default())).unwrap();
    let (a, b) = (
        engine.evaluate(&[0.3, -0.6]).unwrap(),
        reference.evaluate(&[0.3, -0.6]).unwrap(),
    );
    assert_eq!(a, b);
}

#[test]
fn batch_is_row_by_row_bit_for_bit() {
    for engine in [
        paper::exact(DefuzzifierKind::Bisector(Bisector::default())).unwrap(),
        paper::engine().unwrap(),
    ] {
        let rows: Vec<f64> = (0..500)
            .map(|i| (f64::from(i) * 0.618_034).fract() * 2.0 - 1.0)
            .collect();
        let mut batch = vec![0.0; 250];
        engine
            .evaluate_batch(&rows, &mut engine.scratch(), &mut batch)
            .unwrap();
        let mut s = engine.scratch();
        for (row, &b) in rows.chunks_exact(2).zip(&batch) {
            let mut out = [0.0];
            engine.evaluate_into(row, &mut s, &mut out).unwrap();
            assert_eq!(out[0].to_bits(), b.to_bits());
        }
        assert!(
            engine
                .evaluate_batch(&rows[..3], &mut s, &mut batch[..1])
                .is_err()
        );
        assert!(
            engine
                .evaluate_batch(&rows, &mut s, &mut batch[..3])
                .is_err()
        );
    }
}

#[test]
fn parallel_batch_equals_serial_bit_for_bit() {
    for engine in [
        paper::exact(DefuzzifierKind::Bisector(Bisector::default())).unwrap(),
        paper::engine().unwrap(),
    ] {
        let rows: Vec<f64> = (0..2000)
            .map(|i| (f64::from(i) * 0.618_034).fract() * 2.0 - 1.0)
            .collect();
        let mut serial = vec![0.0; 1000];
        engine
            .evaluate_batch(&rows, &mut engine.scratch(), &mut serial)
            .unwrap();
        for chunk in [1, 7, 64, 5000] {
            let mut par = vec![f64::NAN; 1000];
            engine.evaluate_batch_par(&rows, &mut par, chunk).unwrap();
            assert!(
                serial
                    .iter()
                    .zip(&par)
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "chunk {chunk}"
            );
        }
        assert!(
            engine
                .evaluate_batch_par(&rows[..3], &mut serial, 8)
                .is_err()
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Degenerate pieces: σ down to 1e-300, zero-width triangles, coincident terms, clip
    /// levels 0 and 1, universes from 1e-300 to 1e300 wide. The output is finite and in the
    /// universe, or the fallback; never a NaN, never a panic.
    #[test]
    fn degenerate_pieces_give_finite_outputs(
        scale_exp in -300i32..=300,
        mean in -1.0f64..1.0,
        sd_exp in -300i32..=0,
        apex in -1.0f64..1.0,
        coincident in any::<bool>(),
        level in prop_oneof![Just(0.0), Just(1.0), 0.0f64..1.0],
        product in any::<bool>(),
        method in prop_oneof![
            Just(Method::Centroid),
            Just(Method::Bisector),
            Just(Method::MeanOfMaximum),
            Just(Method::SmallestOfMaximum),
            Just(Method::LargestOfMaximum),
        ],
    ) {
        let w = 10f64.powi(scale_exp);
        let sd = (10f64.powi(sd_exp) * w).max(f64::MIN_POSITIVE);
        let a: Shape = Gaussian::new(mean * w, sd).unwrap().into();
        let b: Shape = if coincident {
            a.clone()
        } else {
            // A vertical left edge and a width of 1e-12 of the universe.
            Triangle::new(apex * w, apex * w, (apex + 1e-12) * w).unwrap().into()
        };
        let imp = if product { TNormKind::AlgebraicProduct } else { TNormKind::Minimum };
        let engine = Engine::builder()
            .input(
                InputVariable::new("x", 0.0, 1.0)
                    .term("UP", Triangle::new(0.0, 1.0, 1.0).unwrap())
                    .term("ANY", fuzzy::term::Constant::new(1.0).unwrap()),
            )
            .output(
                OutputVariable::new("y", -w, w)
                    .term("A", a)
                    .term("B", b)
                    .sampling(Sampling::exact())
                    .fallback(fuzzy::Fallback::Value(0.0))
                    .defuzzifier(fuzzy::defuzz::Profile::Default.defuzzifier(method)),
            )
            .rule("if x is UP then y is A")
            .rule("if x is ANY then y is B")
            .implication(imp)
            .build()
            .unwrap();
        let y = engine.evaluate(&[level])?[0];
        prop_assert!(y.is_finite() && y.abs() <= w, "{y} on ±{w}");
    }
}
