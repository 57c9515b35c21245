//! Every shape's pieces against a 10⁶-point sampled integral.

use super::*;
use crate::term::{
    Arc, Bell, Cosine, Gaussian, GaussianProduct, MembershipFunction, SemiEllipse, Shape,
    ShapeInfo, Sigmoid, Spike, Triangle,
};
use alloc::vec::Vec;
use proptest::prelude::*;

/// (∫μ, ∫x·μ) over `[lo, hi]` from the pieces, computed in the unit coordinate of the
/// interval as the engine does.
fn exact(shape: &Shape, lo: f64, hi: f64) -> (f64, f64) {
    let (mid, half) = (0.5 * lo + 0.5 * hi, 0.5 * hi - 0.5 * lo);
    let f = |u: f64| shape.membership(mid + half * u);
    let mut spans = Vec::new();
    shape.pieces(&mut |s| spans.push(s));
    assert!(
        spans.windows(2).all(|w| w[0].hi == w[1].lo),
        "{shape:?}: {spans:?}"
    );
    let (mut i0, mut i1) = (0.0, 0.0);
    for s in spans {
        let (a, b) = (s.lo.max(lo), s.hi.min(hi));
        if a < b {
            let (ua, ub) = ((a - mid) / half, (b - mid) / half);
            let p = s.piece.to_unit(mid, half);
            let (m0, m1) = p.moments(ua, ub, &f);
            i0 += m0;
            i1 += m1;
            // The piece is the shape on its span.
            for t in [0.1, 0.5, 0.9] {
                let u = ua + t * (ub - ua);
                let (v, w) = (p.value(u, &f), f(u));
                assert!((v - w).abs() < 1e-12, "{shape:?} at {u}: {v} vs {w}");
            }
            // Level crossings are where μ = y.
            let mut roots = Roots::default();
            p.level_roots(ua, ub, 0.37 * shape.height(), &f, &mut roots);
            for &r in roots.as_slice() {
                let v = f(r);
                assert!(
                    (v - 0.37 * shape.height()).abs() < 1e-9,
                    "{shape:?} at {r}: {v}"
                );
            }
        }
    }
    (half * i0, half * (mid * i0 + half * i1))
}

/// The midpoint rule on 10⁶ cells.
fn sampled(shape: &Shape, lo: f64, hi: f64) -> (f64, f64) {
    let n = 1_000_000;
    let dx = (hi - lo) / n as f64;
    let (mut i0, mut i1) = (0.0, 0.0);
    for i in 0..n {
        let x = lo + (i as f64 + 0.5) * dx;
        let m = shape.membership(x);
        i0 += m * dx;
        i1 += x * m * dx;
    }
    (i0, i1)
}

fn check(shape: &Shape, lo: f64, hi: f64, tol: f64) {
    let (e0, e1) = exact(shape, lo, hi);
    let (s0, s1) = sampled(shape, lo, hi);
    assert!((e0 - s0).abs() <= tol, "{shape:?}: ∫μ {e0} vs {s0}");
    assert!((e1 - s1).abs() <= tol, "{shape:?}: ∫xμ {e1} vs {s1}");
}

/// Every registered shape, at height 1 and ½: a shape added to the registry without its
/// pieces does not compile, and one with wrong pieces fails here.
#[test]
fn every_registered_shape_integrates_like_a_fine_grid() {
    for info in ShapeInfo::all() {
        let shape = info.example_shape();
        // Jumps (Rectangle, Binary) cost the midpoint rule up to one cell of error.
        for s in [shape.clone(), shape.with_height(0.5).unwrap()] {
            check(&s, -1.5, 2.5, 1e-5);
        }
    }
}

#[test]
fn overlapping_two_sided_gaussian() {
    let g = GaussianProduct::new(0.3, 0.1, -0.2, 0.2).unwrap();
    check(&g.into(), -2.0, 2.0, 1e-9);
    let shoulder = GaussianProduct::new(f64::NEG_INFINITY, f64::INFINITY, -0.9, 0.15).unwrap();
    check(&shoulder.into(), -1.0, 1.0, 1e-9);
}

/// The elliptic pieces against their areas by hand: a half disc of radius 1 has area π/2
/// and, centred on 0, ∫x·μ = 0; the quarter disc of `Arc(0, 1)` has area π/4 and
/// ∫₀¹ x√(1 − (1 − x)²) dx = ∫₀¹ (1 − u)√(1 − u²) du = π/4 − ⅓.
#[test]
fn elliptic_pieces_have_the_areas_of_discs() {
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};
    let dome: Shape = SemiEllipse::new(-1.0, 1.0).unwrap().into();
    let (i0, i1) = exact(&dome, -3.0, 2.0);
    assert!((i0 - FRAC_PI_2).abs() < 1e-14, "{i0}");
    assert!(i1.abs() < 1e-14, "{i1}");
    let arc: Shape = Arc::new(0.0, 1.0).unwrap().into();
    let (i0, i1) = exact(&arc, -1.0, 1.0);
    assert!((i0 - FRAC_PI_4).abs() < 1e-14, "{i0}");
    assert!((i1 - (FRAC_PI_4 - 1.0 / 3.0)).abs() < 1e-14, "{i1}");
    // Beyond `end` the arc is 1: ∫₁² 1 dx = 1 and ∫₁² x dx = 3/2 more.
    let (j0, j1) = exact(&arc, -1.0, 2.0);
    assert!((j0 - i0 - 1.0).abs() < 1e-14 && (j1 - i1 - 1.5).abs() < 1e-14);
    // Height ½ halves both.
    let low = arc.with_height(0.5).unwrap();
    let (k0, k1) = exact(&low, -1.0, 1.0);
    assert!((k0 - 0.5 * i0).abs() < 1e-15 && (k1 - 0.5 * i1).abs() < 1e-15);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn smooth_shapes_match_a_fine_grid(
        c in -1.0f64..1.0, w in 0.01f64..1.0, k in 0usize..8, h in 0.1f64..=1.0,
    ) {
        let shape: Shape = match k {
            0 => Gaussian::new(c, w).unwrap().into(),
            1 => GaussianProduct::new(c, w, c + w, 0.5 * w).unwrap().into(),
            2 => Triangle::new(c - w, c, c + 0.5 * w).unwrap().into(),
            3 => Spike::new(c, w).unwrap().into(),
            4 => Cosine::new(c, w).unwrap().into(),
            5 => Arc::new(c + w, c).unwrap().into(),
            6 => SemiEllipse::new(c - w, c + 0.5 * w).unwrap().into(),
            _ => if c > 0.0 {
                Bell::new(c, w, 2.0).unwrap().into()
            } else {
                Sigmoid::new(c, 1.0 / w).unwrap().into()
            },
        };
        let shape = shape.with_height(h).unwrap();
        // The midpoint rule's error at a square-root end (Arc, SemiEllipse) is of order
        // dx·√(dx/r), up to 1e-7 for the narrowest here; elsewhere it is far below 1e-8.
        let tol = if matches!(k, 5 | 6) { 3e-7 } else { 1e-8 };
        check(&shape, -2.0, 2.0, tol);
    }
}

/// A narrow Spike far from the interval's left end: its left piece's exponential grows by
/// e^(k·w) > e^709 over the span, where the old formula took 0·∞ and lost that half of the
/// area (found by `smooth_shapes_match_a_fine_grid`).
#[test]
fn a_narrow_spike_keeps_both_halves() {
    let spike: Shape = Spike::new(0.783, 0.0258)
        .unwrap()
        .with_height(0.825)
        .unwrap()
        .into();
    let (i0, _) = exact(&spike, -2.0, 2.0);
    // ∫ h·exp(−|10(x − c)/w|) dx = 2·h·w/10.
    assert!((i0 - 2.0 * 0.825 * 0.0258 / 10.0).abs() < 1e-12, "{i0}");
    check(&spike, -2.0, 2.0, 1e-8);
}
