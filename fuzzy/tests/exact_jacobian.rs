//! Output gradients (`Engine::jacobian_into`): exact in Exact mode (the differentiated
//! breakpoint solution) against finite differences and closed forms, central differences
//! elsewhere; split from `exact.rs`.

#![allow(clippy::unwrap_used, clippy::panic)]

mod common;

use common::paper;
use fuzzy::defuzz::{Bisector, Centroid, DefuzzifierKind, Sampling};
use fuzzy::term::Triangle;
use fuzzy::{Engine, InputVariable, OutputVariable};
use proptest::prelude::*;

#[test]
fn jacobian_matches_finite_differences() {
    for engine in [
        paper::exact(DefuzzifierKind::Centroid(Centroid::default())).unwrap(),
        paper::exact(DefuzzifierKind::Bisector(Bisector::default())).unwrap(),
    ] {
        let mut s = engine.scratch();
        let mut j = [0.0; 2];
        // Not (0.05, 0.5): there μ_P(e) = μ_P(de) exactly (both 0.225 from P's mean), a
        // kink of the min where a central difference averages two slopes (1.4805, 1.4967).
        for (e, de) in [(0.3, -0.2), (-0.6, 0.1), (0.07, 0.5)] {
            engine.jacobian_into(&[e, de], &mut s, &mut j).unwrap();
            let h = 1e-5;
            let f = |x: f64, y: f64| engine.evaluate(&[x, y]).unwrap()[0];
            let fd = [
                (f(e + h, de) - f(e - h, de)) / (2.0 * h),
                (f(e, de + h) - f(e, de - h)) / (2.0 * h),
            ];
            for k in 0..2 {
                assert!(
                    (j[k] - fd[k]).abs() <= 1e-4 * (1.0 + fd[k].abs()),
                    "({e}, {de}) ∂{k}: {} vs {}",
                    j[k],
                    fd[k]
                );
            }
            assert!(j.iter().all(|v| v.is_finite()));
        }
        assert!(
            engine
                .jacobian_into(&[0.0, 0.0], &mut s, &mut [0.0; 3])
                .is_err()
        );
    }
}

/// Two clipped rectangles, A on [−1, 0] at 1 − x and B on [1, 2] at x: the centroid is
/// −0.5 + 2x and, for x < ½, the bisector 0.5/(1 − x) − 1, so the derivatives are known.
fn rectangles(d: DefuzzifierKind) -> Engine {
    Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("LO", Triangle::new(-1.0, 0.0, 1.0).unwrap())
                .term("HI", Triangle::new(0.0, 1.0, 2.0).unwrap()),
        )
        .output(
            OutputVariable::new("y", -1.0, 2.0)
                .term("A", fuzzy::term::Rectangle::new(-1.0, 0.0).unwrap())
                .term("B", fuzzy::term::Rectangle::new(1.0, 2.0).unwrap())
                .sampling(Sampling::exact())
                .defuzzifier(d),
        )
        .rule("if x is LO then y is A")
        .rule("if x is HI then y is B")
        .build()
        .unwrap()
}

#[test]
fn exact_jacobian_is_the_closed_form_derivative() {
    let c = rectangles(DefuzzifierKind::Centroid(Centroid::default()));
    let b = rectangles(DefuzzifierKind::Bisector(Bisector::default()));
    let mut j = [0.0];
    for x in [0.1, 0.25, 0.4] {
        c.jacobian_into(&[x], &mut c.scratch(), &mut j).unwrap();
        // A central difference would be off by its rounding, about 1e-10.
        assert!((j[0] - 2.0).abs() < 1e-13, "centroid at {x}: {}", j[0]);
        b.jacobian_into(&[x], &mut b.scratch(), &mut j).unwrap();
        let want = 0.5 / ((1.0 - x) * (1.0 - x));
        assert!(
            (j[0] - want).abs() < 1e-12,
            "bisector at {x}: {} vs {want}",
            j[0]
        );
    }
    // Clamped inputs are flat.
    c.jacobian_into(&[1.5], &mut c.scratch(), &mut j).unwrap();
    assert_eq!(j[0], 0.0);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// The exact Jacobian of the paper controller agrees with one-sided differences: where
    /// the function is smooth both agree with it; at a kink (a min or max changing its
    /// argument) it is one of the two one-sided slopes.
    #[test]
    fn exact_jacobian_matches_one_sided_differences(
        e in -0.95f64..0.95,
        de in -0.95f64..0.95,
        bisector in any::<bool>(),
    ) {
        let engine = paper::exact(if bisector {
            DefuzzifierKind::Bisector(Bisector::default())
        } else {
            DefuzzifierKind::Centroid(Centroid::default())
        }).unwrap();
        let mut s = engine.scratch();
        let mut j = [0.0; 2];
        engine.jacobian_into(&[e, de], &mut s, &mut j)?;
        let f = |x: f64, y: f64| engine.evaluate(&[x, y]).unwrap()[0];
        let y0 = f(e, de);
        let h = 1e-7;
        for (k, (dx, dy)) in [(h, 0.0), (0.0, h)].into_iter().enumerate() {
            let up = (f(e + dx, de + dy) - y0) / h;
            let down = (y0 - f(e - dx, de - dy)) / h;
            let (lo, hi) = (up.min(down), up.max(down));
            let tol = 1e-4 * (1.0 + hi.abs());
            prop_assert!(
                j[k] >= lo - tol && j[k] <= hi + tol,
                "∂{k} at ({e}, {de}): {} not in [{lo}, {hi}]",
                j[k]
            );
        }
    }
}

#[test]
fn exact_jacobian_at_a_tie_is_the_right_derivative() {
    // At the origin terms tie (α_NM = α_NS = μ_N(0), mirrored rules fire equally): the
    // columns are the derivatives in the +x_i direction, the limit of y(h)/h (y(0) = 0).
    let engine = paper::exact(DefuzzifierKind::Bisector(Bisector::default())).unwrap();
    let mut j = [0.0; 2];
    engine
        .jacobian_into(&[0.0, 0.0], &mut engine.scratch(), &mut j)
        .unwrap();
    let h = 1e-8;
    let right = [
        engine.evaluate(&[h, 0.0]).unwrap()[0] / h,
        engine.evaluate(&[0.0, h]).unwrap()[0] / h,
    ];
    for k in 0..2 {
        assert!(
            (j[k] - right[k]).abs() < 1e-6,
            "∂{k}: {} vs {}",
            j[k],
            right[k]
        );
    }
}
