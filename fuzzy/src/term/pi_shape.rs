//! [`PiShape`] (`pimf`).

use serde::{Deserialize, Serialize};

use super::ShapeError;
use super::error::{finite, le, lt, span};
use super::integral::{Pieces, Span, constant, emit};
use super::registry::{Compat, Foreign};
use super::s_shape::{s_curve, s_pieces, z_curve};

/// A π-shaped spline: an S-edge up from `bottom_left` to `top_left`, 1 up to `top_right`,
/// and a Z-edge down to `bottom_right`.
///
/// μ(x) = h · S(x; a, b) · Z(x; c, d), with a = `bottom_left`, b = `top_left`,
/// c = `top_right`, d = `bottom_right`, S and Z as in [`SShape`](super::SShape) and
/// [`ZShape`](super::ZShape).
///
/// Same definition as MATLAB's `pimf` (parameters `[a b c d]`), scikit-fuzzy's `pimf` and
/// fuzzylite's `PiShape`.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{MembershipFunction, PiShape};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let p = PiShape::new(0.0, 2.0, 3.0, 5.0)?;
/// assert_eq!(p.membership(1.0), 0.5);
/// assert_eq!(p.membership(2.5), 1.0);
/// assert_eq!(p.membership(4.0), 0.5);
/// # Ok(())
/// # }
/// ```
#[doc(alias = "pimf")]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawPiShape")]
pub struct PiShape {
    bottom_left: f64,
    top_left: f64,
    top_right: f64,
    bottom_right: f64,
    #[serde(skip_serializing_if = "super::is_unit_height")]
    height: f64,
}

shape_common!(
    PiShape,
    "PiShape",
    RawPiShape {
        bottom_left: f64,
        top_left: f64,
        top_right: f64,
        bottom_right: f64
    }
);

impl PiShape {
    /// A π-shape with feet `bottom_left`, `bottom_right` and top
    /// \[`top_left`, `top_right`\], height 1.
    ///
    /// # Errors
    ///
    /// [`ShapeError::NotFinite`] if a parameter is NaN or infinite,
    /// [`ShapeError::Unordered`] unless
    /// `bottom_left < top_left <= top_right < bottom_right`, and [`ShapeError::Span`] if
    /// `bottom_right − bottom_left` overflows.
    pub fn new(
        bottom_left: f64,
        top_left: f64,
        top_right: f64,
        bottom_right: f64,
    ) -> Result<Self, ShapeError> {
        let n = Self::NAME;
        let bl = ("bottom_left", bottom_left);
        let tl = ("top_left", top_left);
        let tr = ("top_right", top_right);
        let br = ("bottom_right", bottom_right);
        for (param, value) in [bl, tl, tr, br] {
            finite(n, param, value)?;
        }
        lt(n, "bottom_left < top_left", bottom_left, top_left)?;
        le(n, "top_left <= top_right", top_left, top_right)?;
        lt(n, "top_right < bottom_right", top_right, bottom_right)?;
        span(n, "bottom_right - bottom_left", bottom_left, bottom_right)?;
        Ok(Self {
            bottom_left,
            top_left,
            top_right,
            bottom_right,
            height: 1.0,
        })
    }

    /// Where the rise starts (degree 0).
    #[must_use]
    pub fn bottom_left(&self) -> f64 {
        self.bottom_left
    }

    /// Where the rise ends (degree 1).
    #[must_use]
    pub fn top_left(&self) -> f64 {
        self.top_left
    }

    /// Where the fall starts (degree 1).
    #[must_use]
    pub fn top_right(&self) -> f64 {
        self.top_right
    }

    /// Where the fall ends (degree 0).
    #[must_use]
    pub fn bottom_right(&self) -> f64 {
        self.bottom_right
    }

    #[inline]
    fn unit(&self, x: f64) -> f64 {
        s_curve(x, self.bottom_left, self.top_left) * z_curve(x, self.top_right, self.bottom_right)
    }
}

impl Pieces for PiShape {
    fn pieces(&self, sink: &mut dyn FnMut(Span)) {
        let h = self.height;
        let (bl, tl, tr, br) = (
            self.bottom_left,
            self.top_left,
            self.top_right,
            self.bottom_right,
        );
        emit(sink, f64::NEG_INFINITY, bl, constant(0.0));
        s_pieces(sink, bl, tl, h, true);
        emit(sink, tl, tr, constant(h));
        s_pieces(sink, tr, br, h, false);
        emit(sink, br, f64::INFINITY, constant(0.0));
    }
}

impl Compat for PiShape {
    const MATLAB: &'static [Foreign] = &[Foreign::new(
        "pimf",
        &["bottom_left", "top_left", "top_right", "bottom_right"],
    )];
    const FUZZYLITE: &'static [Foreign] = &[Foreign::new(
        "PiShape",
        &["bottom_left", "top_left", "top_right", "bottom_right"],
    )];
    const EXAMPLE: &'static [f64] = &[0.0, 0.25, 0.75, 1.0];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::MembershipFunction;

    #[test]
    fn hand_computed_points() {
        let p = PiShape::new(0.0, 4.0, 6.0, 10.0).unwrap();
        // S: t = 1/4 → 2/16 = 0.125; Z is still 1
        assert_eq!(p.membership(1.0), 0.125);
        assert_eq!(p.membership(5.0), 1.0);
        // Z over [6, 10] at 9: t = 1/4 from the end → 2/16
        assert_eq!(p.membership(9.0), 0.125);
        assert_eq!(p.membership(0.0), 0.0);
        assert_eq!(p.membership(10.0), 0.0);
        assert_eq!(p.membership(f64::INFINITY), 0.0);
        assert_eq!(p.membership(f64::NEG_INFINITY), 0.0);
        assert!(p.membership(f64::NAN).is_nan());
        // A single top point: b = c.
        let q = PiShape::new(0.0, 1.0, 1.0, 2.0).unwrap();
        assert_eq!(q.membership(1.0), 1.0);
    }

    #[test]
    fn rejected_parameters() {
        use crate::term::error::Expect;
        use ShapeError as E;
        let cases: [([f64; 4], Expect); 5] = [
            ([f64::NAN, 1.0, 2.0, 3.0], |e| {
                matches!(
                    e,
                    E::NotFinite {
                        param: "bottom_left",
                        ..
                    }
                )
            }),
            ([1.0, 1.0, 2.0, 3.0], |e| {
                matches!(
                    e,
                    E::Unordered {
                        rule: "bottom_left < top_left",
                        ..
                    }
                )
            }),
            ([0.0, 2.0, 1.0, 3.0], |e| {
                matches!(
                    e,
                    E::Unordered {
                        rule: "top_left <= top_right",
                        ..
                    }
                )
            }),
            ([0.0, 1.0, 3.0, 3.0], |e| {
                matches!(
                    e,
                    E::Unordered {
                        rule: "top_right < bottom_right",
                        ..
                    }
                )
            }),
            ([-1e308, 0.0, 0.0, 1e308], |e| matches!(e, E::Span { .. })),
        ];
        for ([a, b, c, d], is_expected) in cases {
            let e = PiShape::new(a, b, c, d).unwrap_err();
            assert!(is_expected(&e), "({a}, {b}, {c}, {d}) gave {e:?}");
        }
    }
}
