//! Exact inference: the aggregated output set integrated piece by piece, with no sampling.
//!
//! For Maximum aggregation with Minimum or AlgebraicProduct implication the aggregate is
//! A(x) = max_t imp(α_t, μ_t(x)) over the output's terms t with activation α_t > 0. It is
//! cut at its **breakpoints**:
//!
//! - the universe ends and each active term's kinks (the ends of its [`Piece`]s);
//! - (Minimum) where a term crosses a clip level, μ_t(x) = α_s for α_s ≤ α_t;
//! - where two implied terms cross: μ_s = μ_t (Minimum) or α_s·μ_s = α_t·μ_t (product).
//!
//! Between two neighbouring breakpoints no two implied terms cross and no term crosses a
//! level, so A is one known function there: a clip level α_t, or a term μ_t scaled by 1 or
//! α_t. Its ∫A and ∫x·A are the pieces' closed forms (`term::integral`), summed in the
//! universe's unit coordinate u = (x − mid)/half so that no intermediate overflows on a
//! universe of 1e300. The centroid is their ratio; the bisector is solved in its piece by
//! safeguarded Newton on the closed-form partial area; the maxima come from each piece's
//! own maximum.
//!
//! Cost: with k active terms of at most p pieces each, O(k²p²) closed-form crossings, a sort
//! of the breakpoints, and k evaluations per piece to find the winner.

use alloc::vec::Vec;

use crate::term::integral::{Piece, Roots, Span};
use crate::term::{MembershipFunction, Shape};

/// Relative slack of the tests that drop breakpoints which cannot change the aggregate
/// (keeping an extra one costs a piece; dropping a needed one would cost accuracy).
const SLACK: f64 = 1e-9;

/// An output's terms as pieces in its unit coordinate, built once with the engine.
#[derive(Debug, Clone)]
pub(crate) struct ExactOutput {
    mid: f64,
    half: f64,
    /// Every term's spans, cut to u ∈ \[−1, 1\], term after term.
    spans: Vec<Span>,
    /// `spans[ranges[t].0..ranges[t].1]` are term t's.
    ranges: Vec<(usize, usize)>,
    shapes: Vec<Shape>,
    product: bool,
    /// `mirror[t]`: the term that is t's mirror image, when the universe and the terms are
    /// symmetric about 0.
    mirror: Option<Vec<usize>>,
    capacity: usize,
}

/// Working memory of the exact path, kept in the engine's `Scratch`.
#[derive(Debug, Clone, Default)]
pub(crate) struct ExactBuffers {
    breaks: Vec<f64>,
    pieces: Vec<Rec>,
    acts: Vec<f64>,
}

impl ExactBuffers {
    /// Makes room for `breaks` breakpoints and `terms` activations (allocates only when
    /// they grow).
    pub(crate) fn reserve(&mut self, breaks: usize, terms: usize) {
        self.breaks
            .reserve(breaks.saturating_sub(self.breaks.len()));
        self.pieces
            .reserve(breaks.saturating_sub(self.pieces.len()));
        self.acts.reserve(terms.saturating_sub(self.acts.len()));
    }
}

/// One piece of the aggregate: on `[a, b]` it is `level` (a clip) when `span` is `None`,
/// else `scale · spans[span]`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rec {
    a: f64,
    b: f64,
    span: Option<usize>,
    term: usize,
    scale: f64,
    area: f64,
    moment: f64,
}

impl ExactOutput {
    /// Pieces of `shapes` on the universe `[min, max]`; `product` for AlgebraicProduct
    /// implication (else Minimum).
    pub(crate) fn new(min: f64, max: f64, shapes: Vec<Shape>, product: bool) -> Self {
        let (mid, half) = (0.5 * min + 0.5 * max, 0.5 * max - 0.5 * min);
        let mut spans = Vec::new();
        let mut ranges = Vec::with_capacity(shapes.len());
        for shape in &shapes {
            let start = spans.len();
            shape.pieces(&mut |s: Span| {
                let (lo, hi) = ((s.lo - mid) / half, (s.hi - mid) / half);
                let (lo, hi) = (lo.max(-1.0), hi.min(1.0));
                if lo < hi {
                    spans.push(Span {
                        lo,
                        hi,
                        piece: s.piece.to_unit(mid, half),
                    });
                }
            });
            ranges.push((start, spans.len()));
        }
        let roots = |s: &Span| match s.piece {
            Piece::Numeric => Roots::CAP,
            _ => 2,
        };
        let k = shapes.len();
        let p = spans.len();
        let per_level: usize = spans.iter().map(roots).sum();
        let pairs: usize = spans
            .iter()
            .map(|s| spans.iter().map(|t| roots(s).max(roots(t))).sum::<usize>())
            .sum();
        let capacity = 2 + 2 * p + k * per_level + pairs;
        let mut out = ExactOutput {
            mid,
            half,
            spans,
            ranges,
            shapes,
            product,
            mirror: None,
            capacity,
        };
        out.mirror = out.find_mirror(min, max);
        out
    }

    /// The number of terms.
    pub(crate) fn terms(&self) -> usize {
        self.shapes.len()
    }

    /// The breakpoint buffer size this output needs.
    pub(crate) fn capacity(&self) -> usize {
        self.capacity
    }

    /// Terms in mirror pairs whose pieces are exact mirror images (and numeric pieces agree
    /// at 257 points), on a universe with min = −max.
    fn find_mirror(&self, min: f64, max: f64) -> Option<Vec<usize>> {
        if min != -max {
            return None;
        }
        let k = self.shapes.len();
        let mut mirror = Vec::with_capacity(k);
        for (t, &(a, b)) in self.ranges.iter().enumerate() {
            let found = (0..k).find(|&s| {
                let (c, d) = self.ranges[s];
                d - c == b - a
                    && self.spans[a..b]
                        .iter()
                        .zip(self.spans[c..d].iter().rev())
                        .all(|(x, y)| x.lo == -y.hi && x.hi == -y.lo && x.piece.mirror() == y.piece)
                    && (0..=256).all(|i| {
                        let x = -max + (2.0 * max) * (i as f64 / 256.0);
                        self.shapes[t].membership(x) == self.shapes[s].membership(-x)
                    })
            })?;
            mirror.push(found);
        }
        Some(mirror)
    }

    /// Term t's spans.
    fn term_spans(&self, t: usize) -> &[Span] {
        let (a, b) = self.ranges[t];
        &self.spans[a..b]
    }

    /// Builds the aggregate of activations `acts` into `buf` and returns it.
    pub(crate) fn aggregate<'a>(
        &'a self,
        acts: &[f64],
        buf: &'a mut ExactBuffers,
        mirrored: bool,
    ) -> ExactSet<'a> {
        let ExactBuffers {
            breaks,
            pieces,
            acts: flipped,
        } = buf;
        let acts = if mirrored {
            if let Some(m) = &self.mirror {
                flipped.clear();
                flipped.extend(m.iter().map(|&s| acts.get(s).copied().unwrap_or(0.0)));
                &flipped[..]
            } else {
                acts
            }
        } else {
            acts
        };
        breaks.clear();
        pieces.clear();
        // Sized by `Scratch` from `capacity` (an upper bound), so pushes never reallocate.
        let cap = self.capacity.min(breaks.capacity());
        let mut push = |x: f64| {
            if breaks.len() < cap {
                breaks.push(x);
            }
        };
        push(-1.0);
        push(1.0);
        let mut roots = Roots::default();
        let k = self.shapes.len().min(acts.len());
        for t in (0..k).filter(|&t| acts[t] > 0.0) {
            let ft = |u: f64| self.shapes[t].membership(self.mid + self.half * u);
            for s in self.term_spans(t) {
                push(s.lo);
                push(s.hi);
                if !self.product {
                    for (q, &y) in acts.iter().enumerate().take(k) {
                        if !(y > 0.0 && y <= acts[t]) {
                            continue;
                        }
                        roots.clear();
                        s.piece.level_roots(s.lo, s.hi, y, &ft, &mut roots);
                        // μ_t = α_q only matters where q is clipped (there g_q = α_q); the
                        // slack keeps every crossing that rounding could put either side.
                        let fq = |u: f64| self.shapes[q].membership(self.mid + self.half * u);
                        for &x in roots.as_slice() {
                            if q == t || fq(x) >= y * (1.0 - SLACK) {
                                push(x);
                            }
                        }
                    }
                }
            }
            for q in (t + 1..k).filter(|&q| acts[q] > 0.0) {
                let fq = |u: f64| self.shapes[q].membership(self.mid + self.half * u);
                let (st, sq) = if self.product {
                    (acts[t], acts[q])
                } else {
                    (1.0, 1.0)
                };
                for s in self.term_spans(t) {
                    for r in self.term_spans(q) {
                        let (a, b) = (s.lo.max(r.lo), s.hi.min(r.hi));
                        if a < b {
                            roots.clear();
                            Piece::cross_roots(
                                (&s.piece, st, &ft),
                                (&r.piece, sq, &fq),
                                a,
                                b,
                                &mut roots,
                            );
                            // With Minimum, μ_t = μ_q only matters below both clip levels.
                            let top = acts[t].min(acts[q]) * (1.0 + SLACK);
                            for &x in roots.as_slice() {
                                if self.product || s.piece.value(x, &ft) <= top {
                                    push(x);
                                }
                            }
                        }
                    }
                }
            }
        }
        breaks.sort_unstable_by(f64::total_cmp);
        breaks.dedup();
        let (mut area, mut moment) = (0.0, 0.0);
        for w in breaks.windows(2) {
            let (a, b) = (w[0], w[1]);
            if a.is_nan() || b.is_nan() || a >= b {
                continue;
            }
            let Some(rec) = self.winner(acts, a, b) else {
                continue;
            };
            area += rec.area;
            moment += rec.moment;
            let merge = pieces.last().is_some_and(|last| {
                last.b == a
                    && last.span == rec.span
                    && last.term == rec.term
                    && last.scale == rec.scale
            });
            if merge {
                if let Some(last) = pieces.last_mut() {
                    last.b = b;
                    last.area += rec.area;
                    last.moment += rec.moment;
                }
            } else if pieces.len() < cap {
                pieces.push(rec);
            }
        }
        ExactSet {
            output: self,
            pieces,
            area,
            moment,
        }
    }

    /// The implied term that is largest on `(a, b)` (judged at the midpoint), with its
    /// moments there; `None` where the aggregate is 0.
    fn winner(&self, acts: &[f64], a: f64, b: f64) -> Option<Rec> {
        let m = 0.5 * (a + b);
        let mut best: Option<(f64, Rec)> = None;
        for (t, &alpha) in acts.iter().enumerate().take(self.shapes.len()) {
            if alpha <= 0.0 {
                continue;
            }
            let (lo, hi) = self.ranges[t];
            let Some(j) = (lo..hi).find(|&j| self.spans[j].lo <= m && m <= self.spans[j].hi) else {
                continue;
            };
            let f = |u: f64| self.shapes[t].membership(self.mid + self.half * u);
            let mu = self.spans[j].piece.value(m, &f);
            let (v, span, scale) = if self.product {
                (alpha * mu, Some(j), alpha)
            } else if alpha < mu {
                (alpha, None, alpha)
            } else {
                (mu, Some(j), 1.0)
            };
            if v > best.map_or(0.0, |(bv, _)| bv) {
                let rec = Rec {
                    a,
                    b,
                    span,
                    term: t,
                    scale,
                    area: 0.0,
                    moment: 0.0,
                };
                best = Some((v, rec));
            }
        }
        let (_, mut rec) = best?;
        let (i0, i1) = self.rec_moments(&rec, a, b);
        rec.area = i0;
        rec.moment = i1;
        Some(rec)
    }

    /// (∫, ∫u·) of the function of `rec` over `[a, b]`.
    fn rec_moments(&self, rec: &Rec, a: f64, b: f64) -> (f64, f64) {
        match rec.span {
            None => {
                let w = b - a;
                (rec.scale * w, rec.scale * w * (0.5 * a + 0.5 * b))
            }
            Some(j) => {
                let f = |u: f64| self.shapes[rec.term].membership(self.mid + self.half * u);
                let (i0, i1) = self.spans[j].piece.moments(a, b, &f);
                (rec.scale * i0, rec.scale * i1)
            }
        }
    }

    /// The value of the function of `rec` at u.
    fn rec_value(&self, rec: &Rec, u: f64) -> f64 {
        match rec.span {
            None => rec.scale,
            Some(j) => {
                let f = |v: f64| self.shapes[rec.term].membership(self.mid + self.half * v);
                rec.scale * self.spans[j].piece.value(u, &f)
            }
        }
    }

    /// Whether activations `acts` are to be defuzzified mirrored (to keep odd symmetry bit
    /// for bit), and whether they are symmetric themselves. `None` without a mirror.
    pub(crate) fn orientation(&self, acts: &[f64]) -> Option<Orientation> {
        let m = self.mirror.as_ref()?;
        for (t, &s) in m.iter().enumerate() {
            let (x, y) = (acts.get(t).copied()?, acts.get(s).copied()?);
            if x != y {
                return Some(if x > y {
                    Orientation::Direct
                } else {
                    Orientation::Mirrored
                });
            }
        }
        Some(Orientation::Symmetric)
    }
}

/// How a set relates to its mirror image (see [`ExactOutput::orientation`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Orientation {
    Direct,
    Mirrored,
    Symmetric,
}

/// An aggregated output set integrated exactly: what a defuzzifier sees in exact mode
/// ([`Defuzzifier::defuzzify_exact`](super::Defuzzifier::defuzzify_exact)).
///
/// Every value is in the output's own coordinate x; `None` for an empty set (zero area).
#[derive(Debug)]
pub struct ExactSet<'a> {
    output: &'a ExactOutput,
    pieces: &'a [Rec],
    area: f64,
    moment: f64,
}

impl ExactSet<'_> {
    fn to_x(&self, u: f64) -> f64 {
        let o = self.output;
        (o.mid + o.half * u).clamp(o.mid - o.half, o.mid + o.half)
    }

    /// The universe `[min, max]`.
    #[must_use]
    pub fn universe(&self) -> (f64, f64) {
        (self.to_x(-1.0), self.to_x(1.0))
    }

    /// ∫A(x)dx over the universe, in units of x × degree (may overflow to ∞ only for a
    /// universe wider than about 1e308).
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area * self.output.half
    }

    /// The degree of the aggregated set at `x` (0 outside the universe).
    #[must_use]
    pub fn membership(&self, x: f64) -> f64 {
        let u = (x - self.output.mid) / self.output.half;
        self.pieces
            .iter()
            .find(|r| r.a <= u && u <= r.b)
            .map_or(0.0, |r| self.output.rec_value(r, u))
    }

    /// The centroid ∫x·A / ∫A, exactly (to rounding); `None` for an empty set.
    #[must_use]
    pub fn centroid(&self) -> Option<f64> {
        (self.area > 0.0).then(|| self.to_x((self.moment / self.area).clamp(-1.0, 1.0)))
    }

    /// The bisector: the x where ∫_min^x A = ½∫A, solved in its piece by safeguarded Newton
    /// on the closed-form partial area; `None` for an empty set.
    #[must_use]
    pub fn bisector(&self) -> Option<f64> {
        if self.area.is_nan() || self.area <= 0.0 {
            return None;
        }
        let target = 0.5 * self.area;
        let mut cum = 0.0;
        let last = self.pieces.len().checked_sub(1)?;
        for (i, r) in self.pieces.iter().enumerate() {
            if cum + r.area < target && i < last {
                cum += r.area;
                continue;
            }
            return Some(self.to_x(self.solve(r, target - cum)));
        }
        None
    }

    /// The u in `[r.a, r.b]` where the area of `r` from `r.a` is `want`.
    fn solve(&self, r: &Rec, want: f64) -> f64 {
        let o = self.output;
        if r.area.is_nan() || r.area <= 0.0 {
            return r.a;
        }
        let want = want.clamp(0.0, r.area);
        let (mut lo, mut hi) = (r.a, r.b);
        let mut x = r.a + (r.b - r.a) * (want / r.area);
        for _ in 0..100 {
            let g = o.rec_moments(r, r.a, x).0 - want;
            if g == 0.0 {
                return x;
            }
            if g < 0.0 {
                lo = x;
            } else {
                hi = x;
            }
            let d = o.rec_value(r, x);
            let newton = x - g / d;
            let next = if d > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if next == x || hi - lo <= 4.0 * f64::EPSILON * (1.0 + lo.abs().max(hi.abs())) {
                return next.clamp(r.a, r.b);
            }
            x = next;
        }
        x
    }

    /// The largest degree, and the pieces' extent where it is reached:
    /// (max, smallest x, largest x, mean over the maximising set).
    fn maxima(&self) -> Option<(f64, f64, f64, f64)> {
        let o = self.output;
        let mut top = 0.0;
        for r in self.pieces {
            let v = match r.span {
                None => r.scale,
                Some(j) => {
                    let f = |v: f64| o.shapes[r.term].membership(o.mid + o.half * v);
                    r.scale * o.spans[j].piece.max_on(r.a, r.b, &f).0
                }
            };
            if v > top {
                top = v;
            }
        }
        if top.is_nan() || top <= 0.0 {
            return None;
        }
        let (mut first, mut last) = (f64::INFINITY, f64::NEG_INFINITY);
        let (mut len, mut sum, mut points, mut psum) = (0.0, 0.0, 0.0, 0.0);
        for r in self.pieces {
            let flat = match r.span {
                None => Some(r.scale),
                Some(j) => o.spans[j].piece.as_constant().map(|c| r.scale * c),
            };
            if flat == Some(top) {
                first = first.min(r.a);
                last = last.max(r.b);
                len += r.b - r.a;
                sum += (r.b - r.a) * (0.5 * r.a + 0.5 * r.b);
            } else if let Some(j) = r.span {
                let f = |v: f64| o.shapes[r.term].membership(o.mid + o.half * v);
                let (v, at) = o.spans[j].piece.max_on(r.a, r.b, &f);
                if r.scale * v == top {
                    first = first.min(at);
                    last = last.max(at);
                    points += 1.0;
                    psum += at;
                }
            }
        }
        let mean = if len > 0.0 { sum / len } else { psum / points };
        Some((top, first, last, mean))
    }

    /// The mean of the set where A is largest (its midpoint-weighted mean when that set
    /// has length; the mean of its points otherwise); `None` for an empty set.
    #[must_use]
    pub fn mean_of_maximum(&self) -> Option<f64> {
        self.maxima().map(|m| self.to_x(m.3))
    }

    /// The smallest x where A is largest; `None` for an empty set.
    #[must_use]
    pub fn smallest_of_maximum(&self) -> Option<f64> {
        self.maxima().map(|m| self.to_x(m.1))
    }

    /// The largest x where A is largest; `None` for an empty set.
    #[must_use]
    pub fn largest_of_maximum(&self) -> Option<f64> {
        self.maxima().map(|m| self.to_x(m.2))
    }

    /// The number of pieces the aggregate was cut into (for cost studies).
    #[must_use]
    pub fn pieces(&self) -> usize {
        self.pieces.len()
    }
}
