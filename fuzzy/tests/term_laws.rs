//! Laws every built-in membership function must keep, checked with proptest.
//!
//! Strategies generate valid parameters for every shape. Each continuous shape comes with a
//! Lipschitz constant L (the largest |dμ/dx|, derived below per shape), and the continuity
//! law checks |μ(x + δ) − μ(x)| ≤ L·|δ| (plus rounding slack), both at random pairs and on a
//! fine scan across the steep part. The constants are the exact suprema, so a scan step near
//! the steepest point comes within a few percent of L: an error in a shape's slope (or in a
//! derivation below) fails the law.

// Strategies build shapes from parameters they generated valid: an `unwrap` failing there is
// a bug in the test, and clippy's allow-unwrap-in-tests does not reach helper functions.
#![allow(clippy::unwrap_used)]

use fuzzy::term::{
    Arc, Bell, Binary, Concave, Constant, Cosine, Discrete, FormulaShape, Gaussian,
    GaussianProduct, MembershipFunction, PiShape, Ramp, Rectangle, SShape, SemiEllipse, Shape,
    Sigmoid, SigmoidDifference, SigmoidProduct, Spike, Term, Trapezoid, Triangle, ZShape,
};
use proptest::prelude::*;

const INF: f64 = f64::INFINITY;

/// A location: where shapes are placed.
fn loc() -> impl Strategy<Value = f64> {
    -100.0..100.0
}

/// A width, standard deviation or gap: positive, not so small that L overflows the slack.
fn width() -> impl Strategy<Value = f64> {
    0.01..20.0
}

/// A slope magnitude with either sign.
fn slope() -> impl Strategy<Value = f64> {
    (0.05..20.0f64, any::<bool>()).prop_map(|(s, neg)| if neg { -s } else { s })
}

fn height() -> impl Strategy<Value = f64> {
    prop_oneof![Just(1.0), 0.01..=1.0]
}

/// max |dμ/dx| of exp(−(x − c)²/(2σ²)): attained at x = c ± σ, equal to 1/(σ√e).
fn gauss_lipschitz(sd: f64) -> f64 {
    1.0 / (sd * 1f64.exp().sqrt())
}

/// A continuous shape (height 1), its Lipschitz constant, and an interval `[lo, hi]` that
/// holds its steepest part (where a grid scan can see whether the constant is tight).
#[derive(Debug, Clone)]
struct Case {
    shape: Shape,
    lipschitz: f64,
    lo: f64,
    hi: f64,
}

fn case(shape: impl Into<Shape>, lipschitz: f64, lo: f64, hi: f64) -> Case {
    Case {
        shape: shape.into(),
        lipschitz,
        lo,
        hi,
    }
}

/// Every continuous shape with its Lipschitz constant L = sup |dμ/dx| (height 1; a height
/// h ∈ (0, 1] scales it to h·L).
fn continuous() -> impl Strategy<Value = Case> {
    prop_oneof![
        // Triangle: slopes 1/(b − a) and 1/(c − b).
        (loc(), width(), width()).prop_map(|(a, g1, g2)| {
            let (b, c) = (a + g1, a + g1 + g2);
            let l = (1.0 / (b - a)).max(1.0 / (c - b));
            case(Triangle::new(a, b, c).unwrap(), l, a - 1.0, c + 1.0)
        }),
        // Trapezoid: slopes 1/(b − a) and 1/(d − c); the plateau may be empty.
        (loc(), width(), 0.0..10.0, width()).prop_map(|(a, g1, p, g3)| {
            let (b, c, d) = (a + g1, a + g1 + p, a + g1 + p + g3);
            let l = (1.0 / (b - a)).max(1.0 / (d - c));
            case(Trapezoid::new(a, b, c, d).unwrap(), l, a - 1.0, d + 1.0)
        }),
        // Gaussian: |x − c|/σ² · exp(−(x − c)²/(2σ²)) peaks at x = c ± σ with 1/(σ√e).
        (loc(), width()).prop_map(|(c, s)| {
            case(
                Gaussian::new(c, s).unwrap(),
                gauss_lipschitz(s),
                c - 4.0 * s,
                c + 4.0 * s,
            )
        }),
        // GaussianProduct: each factor is ≤ 1 with slope ≤ 1/(σ√e), so L ≤ L₁ + L₂ (product
        // rule) when the tails overlap (c₁ > c₂); an infinite side is flat (L = 0).
        gaussian_product().prop_map(|g| {
            let side = |m: f64, s: f64| {
                if m.is_finite() {
                    gauss_lipschitz(s)
                } else {
                    0.0
                }
            };
            let (la, lb) = (side(g.mean_a(), g.sd_a()), side(g.mean_b(), g.sd_b()));
            // With c₁ ≤ c₂ at most one tail is active at any x, so the steeper one bounds it.
            let l = if g.mean_a() <= g.mean_b() {
                la.max(lb)
            } else {
                la + lb
            };
            let left = if g.mean_a().is_finite() {
                g.mean_a() - 4.0 * g.sd_a()
            } else {
                g.mean_b() - 1.0
            };
            let right = if g.mean_b().is_finite() {
                g.mean_b() + 4.0 * g.sd_b()
            } else {
                g.mean_a() + 1.0
            };
            // Both sides flat: the constant 1, scanned anywhere.
            let (left, right) = if left.is_finite() {
                (left, right)
            } else {
                (-1.0, 1.0)
            };
            case(g, l, left.min(right - 1.0), right.max(left + 1.0))
        }),
        // Bell: with u = |x − c|/a and s = u^(2b), |dμ/du| = 2b·u^(2b−1)/(1 + s)². Setting its
        // derivative to 0 gives (2b − 1)(1 + s) = 4bs, so s* = (2b − 1)/(2b + 1) and
        // L = (2b/a) · s*^((2b−1)/(2b)) / (1 + s*)² (= 1/a at b = ½). For b < ½ the slope is
        // unbounded at the centre (continuous but not Lipschitz), so slopes start at ½ here.
        (loc(), width(), 0.5..8.0f64).prop_map(|(c, a, b)| {
            let s = (2.0 * b - 1.0) / (2.0 * b + 1.0);
            let l = 2.0 * b / a * s.powf((2.0 * b - 1.0) / (2.0 * b)) / ((1.0 + s) * (1.0 + s));
            case(Bell::new(c, a, b).unwrap(), l, c - 3.0 * a, c + 3.0 * a)
        }),
        // Sigmoid: the logistic's slope is at most ¼, times |a|.
        (loc(), slope()).prop_map(|(c, a)| {
            let w = 8.0 / a.abs();
            case(Sigmoid::new(c, a).unwrap(), a.abs() / 4.0, c - w, c + w)
        }),
        // Two sigmoids: |s₁ − s₂| and s₁·s₂ both have slope ≤ |r|/4 + |f|/4.
        (loc(), slope(), slope(), loc()).prop_map(|(l, r, f, rr)| {
            let w = 8.0 / r.abs().min(f.abs());
            let lip = (r.abs() + f.abs()) / 4.0;
            case(
                SigmoidDifference::new(l, r, f, rr).unwrap(),
                lip,
                l.min(rr) - w,
                l.max(rr) + w,
            )
        }),
        (loc(), slope(), slope(), loc()).prop_map(|(l, r, f, rr)| {
            let w = 8.0 / r.abs().min(f.abs());
            let lip = (r.abs() + f.abs()) / 4.0;
            case(
                SigmoidProduct::new(l, r, f, rr).unwrap(),
                lip,
                l.min(rr) - w,
                l.max(rr) + w,
            )
        }),
        // S and Z: 4t/(b − a) with t ≤ ½ at the midpoint, so 2/(b − a).
        (loc(), width()).prop_map(|(a, w)| {
            let b = a + w;
            case(SShape::new(a, b).unwrap(), 2.0 / (b - a), a - 1.0, b + 1.0)
        }),
        (loc(), width()).prop_map(|(a, w)| {
            let b = a + w;
            case(ZShape::new(a, b).unwrap(), 2.0 / (b - a), a - 1.0, b + 1.0)
        }),
        // Pi: product of S and Z, each ≤ 1: 2/(b − a) + 2/(d − c).
        (loc(), width(), 0.0..10.0, width()).prop_map(|(a, g1, p, g3)| {
            let (b, c, d) = (a + g1, a + g1 + p, a + g1 + p + g3);
            let l = 2.0 / (b - a) + 2.0 / (d - c);
            case(PiShape::new(a, b, c, d).unwrap(), l, a - 1.0, d + 1.0)
        }),
        // Ramp: 1/|end − start|.
        (loc(), width(), any::<bool>()).prop_map(|(s, w, up)| {
            let e = if up { s + w } else { s - w };
            case(
                Ramp::new(s, e).unwrap(),
                1.0 / (e - s).abs(),
                s.min(e) - 1.0,
                s.max(e) + 1.0,
            )
        }),
        // Spike: |d/dx exp(−10|x − c|/w)| ≤ 10/w, at the cusp.
        (loc(), width()).prop_map(|(c, w)| case(Spike::new(c, w).unwrap(), 10.0 / w, c - w, c + w)),
        // Cosine: ½ · (2π/w) · |sin| ≤ π/w.
        (loc(), width()).prop_map(|(c, w)| {
            case(
                Cosine::new(c, w).unwrap(),
                core::f64::consts::PI / w,
                c - w,
                c + w,
            )
        }),
        // Concave: (e − i)/((e − i) + (e − x))² is largest at x = e: 1/|e − i|.
        (loc(), width(), any::<bool>()).prop_map(|(i, w, up)| {
            let e = if up { i + w } else { i - w };
            let (lo, hi) = (i.min(e) - 4.0 * w, i.max(e) + 4.0 * w);
            case(Concave::new(i, e).unwrap(), 1.0 / (e - i).abs(), lo, hi)
        }),
        (0.0..=1.0).prop_map(|v| case(Constant::new(v).unwrap(), 0.0, -1.0, 1.0)),
        // Discrete: the steepest segment.
        discrete().prop_map(|d| {
            let p = d.points();
            let l = p
                .windows(2)
                .map(|w| ((w[1].1 - w[0].1) / (w[1].0 - w[0].0)).abs())
                .fold(0.0, f64::max);
            let (lo, hi) = (p[0].0 - 1.0, p[p.len() - 1].0 + 1.0);
            case(d, l, lo, hi)
        }),
    ]
}

fn gaussian_product() -> impl Strategy<Value = GaussianProduct> {
    let left = prop_oneof![
        3 => (loc(), width()),
        1 => prop_oneof![Just(INF), width()].prop_map(|s| (-INF, s)),
    ];
    let right = prop_oneof![
        3 => (loc(), width()),
        1 => prop_oneof![Just(INF), width()].prop_map(|s| (INF, s)),
    ];
    (left, right).prop_map(|((ma, sa), (mb, sb))| GaussianProduct::new(ma, sa, mb, sb).unwrap())
}

fn discrete() -> impl Strategy<Value = Discrete> {
    (loc(), prop::collection::vec((width(), 0.0..=1.0), 1..8)).prop_map(|(x0, steps)| {
        let mut x = x0;
        let points: Vec<(f64, f64)> = steps
            .into_iter()
            .map(|(dx, y)| {
                x += dx;
                (x, y)
            })
            .collect();
        Discrete::new(points).unwrap()
    })
}

/// The shapes with square-root ends (Arc, SemiEllipse), with their ½-Hölder constant K in
/// `lipschitz`: continuous but not Lipschitz (the slope is infinite at an end). With
/// μ = √(1 − t²) and t = (x − c)/r, |√(1 − u²) − √(1 − v²)| ≤ √|u² − v²| ≤ √(2|u − v|) on
/// \[−1, 1\] (and clipping to 0 beyond only shrinks the gap), so
/// |μ(x) − μ(y)| ≤ √(2/r)·√|x − y|; tight at an end, where √(1 − (1 − δ)²) ≈ √(2δ).
/// The Arc's radius is |end − start|, the SemiEllipse's half of it.
fn square_root_ends() -> impl Strategy<Value = Case> {
    prop_oneof![
        (loc(), width(), any::<bool>()).prop_map(|(s, w, up)| {
            let e = if up { s + w } else { s - w };
            let r = (e - s).abs();
            case(
                Arc::new(s, e).unwrap(),
                (2.0 / r).sqrt(),
                s.min(e) - 1.0,
                s.max(e) + 1.0,
            )
        }),
        (loc(), width(), any::<bool>()).prop_map(|(s, w, reversed)| {
            let e = if reversed { s - w } else { s + w };
            let r = 0.5 * (e - s).abs();
            let (lo, hi) = (s.min(e) - 1.0, s.max(e) + 1.0);
            case(SemiEllipse::new(s, e).unwrap(), (2.0 / r).sqrt(), lo, hi)
        }),
    ]
}

/// The shapes with jumps: Rectangle, Binary, and triangle/trapezoid shoulders.
fn discontinuous() -> impl Strategy<Value = Shape> {
    prop_oneof![
        (loc(), width()).prop_map(|(s, w)| Rectangle::new(s, s + w).unwrap().into()),
        (loc(), prop_oneof![Just(INF), Just(-INF), loc()])
            .prop_filter("direction must differ from start", |(s, d)| s != d)
            .prop_map(|(s, d)| Binary::new(s, d).unwrap().into()),
        (loc(), width()).prop_map(|(a, w)| Triangle::new(a, a, a + w).unwrap().into()),
        (loc(), width()).prop_map(|(a, w)| Trapezoid::new(a, a + w, a + w, a + w).unwrap().into()),
    ]
}

/// Formulas of `x` that leave \[0, 1\], have no value (NaN) on part of the line, jump or
/// overflow: the shape clamps them to \[0, h\] and gives 0 where there is no value.
fn formula() -> impl Strategy<Value = Shape> {
    let text = prop_oneof![
        (loc(), width()).prop_map(|(m, w)| format!("1 - abs(x - ({m:?})) / {w:?}")),
        (loc(), width()).prop_map(|(m, w)| format!("(x - ({m:?})) / {w:?}")),
        loc().prop_map(|m| format!("sqrt(x - ({m:?}))")),
        loc().prop_map(|m| format!("log(x - ({m:?}))")),
        Just("x / x".to_string()),
        Just("exp(x) * 1e300".to_string()),
        Just("floor(x) % 2".to_string()),
        Just("tan(x)".to_string()),
    ];
    text.prop_map(|t| Shape::from(FormulaShape::new(t).unwrap()))
}

/// Every shape, with a random height.
fn any_shape() -> impl Strategy<Value = Shape> {
    (
        prop_oneof![
            3 => continuous().prop_map(|c| c.shape),
            1 => square_root_ends().prop_map(|c| c.shape),
            1 => discontinuous(),
            1 => formula(),
        ],
        height(),
    )
        .prop_map(|(s, h)| s.with_height(h).unwrap())
}

/// Any non-NaN input, finite or infinite, with extra weight near the shapes.
fn input() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -150.0..150.0,
        1 => any::<f64>().prop_filter("not NaN", |x| !x.is_nan()),
        1 => prop_oneof![Just(INF), Just(-INF), Just(f64::MAX), Just(-f64::MAX), Just(0.0)],
    ]
}

proptest! {
    #[test]
    fn degree_is_in_unit_interval(shape in any_shape(), x in input()) {
        let mu = shape.membership(x);
        prop_assert!((0.0..=1.0).contains(&mu), "{shape:?} at {x}: {mu}");
        prop_assert!(mu <= shape.height(), "{shape:?} at {x}: {mu} above its height");
    }

    #[test]
    fn degree_at_infinity_is_a_number(shape in any_shape()) {
        for x in [INF, -INF] {
            let mu = shape.membership(x);
            prop_assert!((0.0..=1.0).contains(&mu), "{shape:?} at {x}: {mu}");
        }
    }

    #[test]
    fn nan_in_nan_out(shape in any_shape()) {
        prop_assert!(shape.membership(f64::NAN).is_nan());
        let term = Term::new("t", shape);
        prop_assert!(term.membership(f64::NAN).is_nan());
    }

    #[test]
    fn gaussian_is_symmetric_about_its_mean(c in loc(), s in width(), d in 0.0..50.0f64) {
        let g = Gaussian::new(c, s).unwrap();
        // (c + d) − c and (c − d) − c round differently; compare within rounding.
        prop_assert!((g.membership(c + d) - g.membership(c - d)).abs() <= 1e-9 * (1.0 + d / s).powi(2));
        prop_assert_eq!(g.membership(c), 1.0);
    }

    #[test]
    fn mirrored_gaussian_agrees_bit_for_bit(c in loc(), s in width(), h in height(), x in input()) {
        let g = Gaussian::new(c, s).unwrap().with_height(h).unwrap();
        let m = Gaussian::new(-c, s).unwrap().with_height(h).unwrap();
        prop_assert_eq!(g.membership(x).to_bits(), m.membership(-x).to_bits());
    }

    #[test]
    fn mirrored_gaussian_product_agrees_bit_for_bit(g in gaussian_product(), h in height(), x in input()) {
        let g = g.with_height(h).unwrap();
        let m = GaussianProduct::new(-g.mean_b(), g.sd_b(), -g.mean_a(), g.sd_a())
            .unwrap()
            .with_height(h)
            .unwrap();
        prop_assert_eq!(g.membership(x).to_bits(), m.membership(-x).to_bits(), "{:?} at {}", g, x);
    }

    #[test]
    fn continuous_shapes_are_lipschitz(c in continuous(), h in height(), t in 0.0..1.0f64, dx in -1.0..1.0f64) {
        let shape = c.shape.clone().with_height(h).unwrap();
        let bound = |x: f64, y: f64| h * c.lipschitz * (y - x).abs() * (1.0 + 1e-9) + 1e-12;
        // A random pair near the steep part, at any distance up to 1 …
        let x = c.lo + t * (c.hi - c.lo);
        let x2 = x + dx;
        let jump = (shape.membership(x2) - shape.membership(x)).abs();
        prop_assert!(jump <= bound(x, x2), "{:?}: |μ({x2}) − μ({x})| = {jump}", c);
        // … and a fine scan over the steep part, where the largest step is close to L·step.
        let n = 2000;
        let step = (c.hi - c.lo) / f64::from(n);
        let mut steepest = 0.0_f64;
        for i in 0..n {
            let (a, b) = (c.lo + f64::from(i) * step, c.lo + f64::from(i + 1) * step);
            let jump = (shape.membership(b) - shape.membership(a)).abs();
            prop_assert!(jump <= bound(a, b), "{:?}: |μ({b}) − μ({a})| = {jump}", c);
            steepest = steepest.max(jump / (b - a));
        }
        prop_assert!(steepest <= h * c.lipschitz * (1.0 + 1e-9) + 1e-9, "{:?}", c);
    }

    #[test]
    fn square_root_ends_are_half_holder(c in square_root_ends(), h in height(), t in 0.0..1.0f64, dx in -1.0..1.0f64) {
        let shape = c.shape.clone().with_height(h).unwrap();
        // The slack covers rounding in t near an end, where √ magnifies it; every bound
        // here is at least 0.3·√(1e-3) ≈ 0.01.
        let bound = |x: f64, y: f64| h * c.lipschitz * (y - x).abs().sqrt() * (1.0 + 1e-9) + 1e-7;
        let x = c.lo + t * (c.hi - c.lo);
        let x2 = x + dx;
        let jump = (shape.membership(x2) - shape.membership(x)).abs();
        prop_assert!(jump <= bound(x, x2), "{:?}: |μ({x2}) − μ({x})| = {jump}", c);
        let n = 2000;
        let step = (c.hi - c.lo) / f64::from(n);
        let mut steepest = 0.0_f64;
        for i in 0..n {
            let (a, b) = (c.lo + f64::from(i) * step, c.lo + f64::from(i + 1) * step);
            let jump = (shape.membership(b) - shape.membership(a)).abs();
            prop_assert!(jump <= bound(a, b), "{:?}: |μ({b}) − μ({a})| = {jump}", c);
            steepest = steepest.max(jump / step.sqrt());
        }
        // Of the two cells at an end, with a fraction f of the first inside the support, one
        // rises by K√(f·step) and the next by K(√(1 + f) − √f)√step: the larger is at least
        // √⅓·K√step (at f = ⅓), less the (δ/r)² term. So the scan comes within half of K.
        prop_assert!(steepest >= 0.5 * h * c.lipschitz, "{:?}: {steepest}", c);
    }

    #[test]
    fn height_scales_the_degree_exactly(shape in any_shape(), h in height(), x in input()) {
        // `any_shape` already has some height; start from a unit one for exactness.
        let unit = shape.clone().with_height(1.0).unwrap();
        let scaled = shape.with_height(h).unwrap();
        prop_assert_eq!(scaled.height(), h);
        prop_assert_eq!(scaled.membership(x).to_bits(), (h * unit.membership(x)).to_bits());
    }

    #[test]
    fn ron_round_trip(shape in any_shape(), x in input()) {
        let text = ron::to_string(&shape).unwrap();
        let back: Shape = ron::from_str(&text).unwrap();
        if let (Shape::Formula(f), Shape::Formula(b)) = (&shape, &back) {
            // A formula's height is written into its text, `min(h, h * (text))`: the same
            // degree, bit for bit, at height 1.
            prop_assert_eq!(back.membership(x).to_bits(), shape.membership(x).to_bits());
            prop_assert_eq!(b.height(), 1.0);
            prop_assert_eq!(b.source() == f.source(), f.height() == 1.0);
            return Ok(());
        }
        prop_assert_eq!(&back, &shape, "{}", text);
        prop_assert_eq!(text.contains("height"), shape.height() != 1.0, "{}", text);
        let term = Term::new("NB", shape);
        let back: Term = ron::from_str(&ron::to_string(&term).unwrap()).unwrap();
        prop_assert_eq!(back, term);
    }

    #[test]
    fn ron_rejects_unordered_triangles(a in loc(), gap in width(), c in loc()) {
        // b below a: the constructor's check must run inside serde too.
        let text = format!("Triangle((a: {a:?}, b: {:?}, c: {c:?}))", a - gap);
        let err = ron::from_str::<Shape>(&text).unwrap_err();
        prop_assert!(err.to_string().contains("`a <= b` must hold"), "{}", err);
    }

    #[test]
    fn ron_rejects_non_positive_widths(c in loc(), s in -10.0..=0.0f64) {
        for text in [
            format!("Gaussian((mean: {c:?}, sd: {s:?}))"),
            format!("Bell((center: {c:?}, width: {s:?}, slope: 2.0))"),
            format!("Spike((center: {c:?}, width: {s:?}))"),
        ] {
            let err = ron::from_str::<Shape>(&text).unwrap_err();
            prop_assert!(err.to_string().contains("must be positive"), "{}: {}", text, err);
        }
    }

    #[test]
    fn ron_rejects_bad_heights(h in prop_oneof![-1.0..=0.0f64, 1.0001..10.0f64]) {
        let text = format!("Ramp((start: 0.0, end: 1.0, height: {h:?}))");
        let err = ron::from_str::<Shape>(&text).unwrap_err();
        prop_assert!(err.to_string().contains("`height` must be in (0, 1]"), "{}", err);
    }
}

#[test]
fn ron_reads_the_paper_shoulders_and_file_spellings() {
    // Erginer & Altuğ, Table 1: NB and PB of the inputs, σ = ∞ on the flat side.
    let nb: Shape =
        ron::from_str("GaussianProduct((mean_a: -inf, sd_a: inf, mean_b: -0.7, sd_b: 0.18))")
            .unwrap();
    let pb: Shape =
        ron::from_str("GaussianProduct((mean_a: 0.7, sd_a: 0.18, mean_b: inf, sd_b: inf))")
            .unwrap();
    assert_eq!(nb.membership(-3.0), 1.0);
    assert_eq!(nb.membership(0.3).to_bits(), pb.membership(-0.3).to_bits());
    // Round trip with infinities.
    let text = ron::to_string(&nb).unwrap();
    assert_eq!(ron::from_str::<Shape>(&text).unwrap(), nb);

    // The io module reads with `unwrap_variant_newtypes`: `Triangle(a: …)` without inner parens.
    let opts = ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES);
    let t: Shape = opts
        .from_str("Triangle(a: 0.0, b: 0.5, c: 1.0, height: 0.5)")
        .unwrap();
    assert_eq!(
        t,
        Shape::from(
            Triangle::new(0.0, 0.5, 1.0)
                .unwrap()
                .with_height(0.5)
                .unwrap()
        )
    );
    let d: Shape = opts
        .from_str("Discrete(points: [(0.0, 0.0), (1.0, 1.0)])")
        .unwrap();
    assert_eq!(d.membership(0.25), 0.25);
    let err = opts
        .from_str::<Shape>("Triangle(a: 0.0, b: 0.5, c: 1.0, d: 2.0)")
        .unwrap_err();
    assert!(err.to_string().contains('d'), "{err}");
    let err = opts
        .from_str::<Shape>("GaussianProduct(mean_a: inf, sd_a: 1.0, mean_b: 0.0, sd_b: 1.0)")
        .unwrap_err();
    assert!(
        err.to_string().contains("`mean_a` must be finite or -inf"),
        "{err}"
    );
    let err = opts
        .from_str::<Shape>("Discrete(points: [(1.0, 0.0), (0.0, 1.0)])")
        .unwrap_err();
    assert!(err.to_string().contains("strictly increase"), "{err}");
    let err = opts.from_str::<Shape>("Constant(value: 2.0)").unwrap_err();
    assert!(
        err.to_string().contains("`value` must be in [0, 1]"),
        "{err}"
    );
}
