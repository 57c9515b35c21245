//! [`Shape`]: the closed enum of built-in membership functions, and the list that the enum
//! and the shape registry ([`ShapeInfo`], in `registry.rs`) are written from.
//!
//! A new shape is a file `term/NAME.rs` (the type, `shape_common!`, and an `impl Compat`
//! with its MATLAB and fuzzylite names) plus one line in the `shapes!` list below.

use alloc::vec::Vec;

use serde::{Deserialize, Serialize};

use super::registry::{Compat, Positional, build};
use super::{
    Arc, Bell, Binary, Concave, Constant, Cosine, Discrete, FormulaShape, Gaussian,
    GaussianProduct, MembershipFunction, PiShape, Ramp, Rectangle, SShape, SemiEllipse, ShapeError,
    ShapeInfo, Sigmoid, SigmoidDifference, SigmoidProduct, Spike, Trapezoid, Triangle, ZShape,
};

/// The type a `shapes!` entry holds: its own name, or the one after `=`.
macro_rules! shape_type {
    ($variant:ident) => {
        $variant
    };
    ($variant:ident, $ty:ident) => {
        $ty
    };
}

/// Writes the enum, its static-dispatch `MembershipFunction` impl, `kind_name`, `height`,
/// `params`, one `From` per variant, and the registry, so a new shape is one line here.
///
/// An entry is `Variant` (the variant holds the type of the same name) or `Variant =
/// Type`.
macro_rules! shapes {
    ($($(#[$doc:meta])* $variant:ident $(= $ty:ident)?,)+) => {
        /// Any built-in membership function; what files deserialize into.
        ///
        /// Externally tagged in serde: `Triangle(a: 0.0, b: 0.5, c: 1.0)` in RON (with
        /// `unwrap_variant_newtypes`). Evaluation is a `match`, with no allocation or dynamic
        /// dispatch.
        ///
        /// # Examples
        ///
        /// ```
        /// use fuzzy::term::{MembershipFunction, Shape, Triangle};
        /// # fn main() -> Result<(), fuzzy::ShapeError> {
        /// let s: Shape = Triangle::new(0.0, 0.5, 1.0)?.into();
        /// assert_eq!(s.kind_name(), "Triangle");
        /// assert_eq!(s.membership(0.25), 0.5);
        /// # Ok(())
        /// # }
        /// ```
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        #[non_exhaustive]
        pub enum Shape {
            $($(#[$doc])* $variant(shape_type!($variant $(, $ty)?)),)+
        }

        impl MembershipFunction for Shape {
            #[inline]
            fn membership(&self, x: f64) -> f64 {
                match self {
                    $(Shape::$variant(s) => s.membership(x),)+
                }
            }
        }

        impl Shape {
            /// The variant's name, as spelled in files (`"Triangle"`, `"GaussianProduct"`, …).
            #[must_use]
            pub fn kind_name(&self) -> &'static str {
                match self {
                    $(Shape::$variant(_) => <shape_type!($variant $(, $ty)?) as Positional>::NAME,)+
                }
            }

            /// The shape's registry entry.
            #[must_use]
            pub fn info(&self) -> &'static ShapeInfo {
                let i = match self {
                    $(Shape::$variant(_) => Index::$variant,)+
                };
                &REGISTRY[i as usize]
            }

            /// The positional parameters (see [`ShapeInfo`]), followed by the height unless
            /// it is 1: `ShapeInfo::build` of them gives the shape back. Empty for
            /// [`FormulaShape`], whose parameter is its text.
            #[must_use]
            pub fn params(&self) -> Vec<f64> {
                match self {
                    $(Shape::$variant(s) => s.params(),)+
                }
            }

            /// The shape's smooth pieces, left to right, covering ℝ (see `integral`).
            pub(crate) fn pieces(&self, sink: &mut dyn FnMut(super::integral::Span)) {
                use super::integral::Pieces;
                match self {
                    $(Shape::$variant(s) => s.pieces(sink),)+
                }
            }

            /// The shape's height (its peak degree), in (0, 1].
            #[must_use]
            pub fn height(&self) -> f64 {
                match self {
                    $(Shape::$variant(s) => s.height(),)+
                }
            }

            /// The same shape scaled to peak at `height`: μ(x) = height · shape(x).
            ///
            /// # Errors
            ///
            /// [`ShapeError::Height`] unless `0 < height <= 1`.
            pub fn with_height(self, height: f64) -> Result<Self, ShapeError> {
                match self {
                    $(Shape::$variant(s) => s.with_height(height).map(Shape::$variant),)+
                }
            }
        }

        /// Registry positions, in variant order.
        #[derive(Clone, Copy)]
        #[allow(clippy::enum_variant_names)]
        enum Index {
            $($variant,)+
        }

        pub(super) const REGISTRY: &[ShapeInfo] = &[$(ShapeInfo {
            name: <shape_type!($variant $(, $ty)?) as Positional>::NAME,
            fields: <shape_type!($variant $(, $ty)?) as Positional>::FIELDS,
            matlab: <shape_type!($variant $(, $ty)?) as Compat>::MATLAB,
            fuzzylite: <shape_type!($variant $(, $ty)?) as Compat>::FUZZYLITE,
            example: <shape_type!($variant $(, $ty)?) as Compat>::EXAMPLE,
            build: build::<shape_type!($variant $(, $ty)?)>,
        },)+];

        pub(super) const NAMES: &[&str] =
            &[$(<shape_type!($variant $(, $ty)?) as Positional>::NAME,)+];

        $(
            impl From<shape_type!($variant $(, $ty)?)> for Shape {
                #[inline]
                fn from(s: shape_type!($variant $(, $ty)?)) -> Self {
                    Shape::$variant(s)
                }
            }
        )+
    };
}

shapes! {
    /// [`Triangle`] (`trimf`).
    Triangle,
    /// [`Trapezoid`] (`trapmf`).
    Trapezoid,
    /// [`Rectangle`].
    Rectangle,
    /// [`Gaussian`] (`gaussmf`).
    Gaussian,
    /// [`GaussianProduct`] (`gauss2mf`), including the infinite shoulders.
    GaussianProduct,
    /// [`Bell`] (`gbellmf`).
    Bell,
    /// [`Sigmoid`] (`sigmf`).
    Sigmoid,
    /// [`SigmoidDifference`] (`dsigmf`).
    SigmoidDifference,
    /// [`SigmoidProduct`] (`psigmf`).
    SigmoidProduct,
    /// [`SShape`] (`smf`).
    SShape,
    /// [`ZShape`] (`zmf`).
    ZShape,
    /// [`PiShape`] (`pimf`).
    PiShape,
    /// [`Ramp`].
    Ramp,
    /// [`Spike`].
    Spike,
    /// [`Cosine`].
    Cosine,
    /// [`Concave`].
    Concave,
    /// [`Arc`] (pyfuzzylite 8).
    Arc,
    /// [`SemiEllipse`] (pyfuzzylite 8).
    SemiEllipse,
    /// [`Binary`].
    Binary,
    /// [`Constant`].
    Constant,
    /// [`Discrete`].
    Discrete,
    /// [`FormulaShape`]: a formula of `x` (fuzzylite's `Function` as a membership function).
    #[serde(rename = "Formula")]
    Formula = FormulaShape,
}

impl Shape {
    /// Whether the shape is monotonic, so that a Tsukamoto output can invert it: [`Ramp`],
    /// [`Sigmoid`], [`SShape`], [`ZShape`], [`Concave`] and [`Arc`] (fuzzylite's monotonic
    /// terms).
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::term::{Ramp, Shape, Triangle};
    /// # fn main() -> Result<(), fuzzy::ShapeError> {
    /// assert!(Shape::from(Ramp::new(0.0, 1.0)?).is_monotonic());
    /// assert!(!Shape::from(Triangle::new(0.0, 0.5, 1.0)?).is_monotonic());
    /// # Ok(()) }
    /// ```
    #[must_use]
    pub fn is_monotonic(&self) -> bool {
        self.inverse(0.5).is_some()
    }

    /// The Tsukamoto inverse of a monotonic shape: the x where μ(x) = `degree`, for a degree
    /// in (0, h] (a degree above the height h is taken as h); `None` for a shape that is
    /// not monotonic. At the ends the inverse may be infinite (a [`Sigmoid`] at h, a
    /// [`Concave`] or [`Sigmoid`] as the degree tends to 0).
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::term::{MembershipFunction, Shape, SShape};
    /// # fn main() -> Result<(), fuzzy::ShapeError> {
    /// let s = Shape::from(SShape::new(0.0, 4.0)?);
    /// let x = s.inverse(0.125).unwrap();
    /// assert_eq!(x, 1.0);
    /// assert_eq!(s.membership(x), 0.125);
    /// # Ok(()) }
    /// ```
    #[must_use]
    pub fn inverse(&self, degree: f64) -> Option<f64> {
        match self {
            Shape::Ramp(s) => Some(s.inverse(degree)),
            Shape::Sigmoid(s) => Some(s.inverse(degree)),
            Shape::SShape(s) => Some(s.inverse(degree)),
            Shape::ZShape(s) => Some(s.inverse(degree)),
            Shape::Concave(s) => Some(s.inverse(degree)),
            Shape::Arc(s) => Some(s.inverse(degree)),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dispatch_matches_the_inner_shape() {
        let g = GaussianProduct::new(-1.0, 0.5, 1.0, 0.25).unwrap();
        let s = Shape::from(g);
        for x in [-3.0, -1.0, 0.0, 1.2, 9.0, f64::INFINITY] {
            assert_eq!(s.membership(x), g.membership(x));
        }
        assert_eq!(s.kind_name(), "GaussianProduct");
        let h = Shape::from(Constant::new(0.5).unwrap().with_height(0.25).unwrap());
        assert_eq!(h.height(), 0.25);
        // 0.25 · 0.5
        assert_eq!(h.membership(3.0), 0.125);
    }

    fn options() -> ron::Options {
        ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES)
    }

    /// Every registered shape: built from its example, named as files name it, its
    /// positional parameters and its RON text give it back, and the RON text spells the
    /// registry's field names.
    #[test]
    fn every_registered_shape_round_trips() {
        assert_eq!(ShapeInfo::all().len(), ShapeInfo::names().len());
        for info in ShapeInfo::all() {
            let name = info.name();
            assert_eq!(ShapeInfo::find(name).map(ShapeInfo::name), Some(name));
            let shape = info.example_shape();
            assert_eq!(shape.kind_name(), name);
            assert_eq!(shape.info().name(), name);
            let high = shape.clone().with_height(0.5).unwrap();
            // A formula is its text, not numbers.
            let positional = name != "Formula";
            if positional {
                assert_eq!(info.build(&shape.params()).unwrap(), shape, "{name}");
                assert_eq!(info.build(&high.params()).unwrap(), high, "{name}");
            } else {
                assert!(shape.params().is_empty());
                assert!(matches!(
                    info.build(&[0.5]),
                    Err(ShapeError::NotPositional { .. })
                ));
            }
            for s in [&shape, &high] {
                let text = options().to_string(s).unwrap();
                assert!(text.starts_with(&alloc::format!("{name}(")), "{text}");
                let back: Shape = options().from_str(&text).unwrap();
                if !positional {
                    // A height is written into the text (see `FormulaShape`): the same
                    // degrees, at height 1.
                    for x in [-1.0, 0.0, 0.25, 0.5, 1.0, 2.0] {
                        assert_eq!(back.membership(x), s.membership(x), "{text} at {x}");
                    }
                    continue;
                }
                assert_eq!(&back, s, "{text}");
                let given = info
                    .fields()
                    .iter()
                    .filter(|f| text.contains(&alloc::format!("{f}:")));
                let expected = if s.height() == 1.0 {
                    info.params().len()
                } else {
                    info.fields().len()
                };
                assert_eq!(given.count(), expected, "{text}");
            }
            let too_many: Vec<f64> = (0..info.fields().len() + 1).map(|_| 0.5).collect();
            if positional && name != "Discrete" {
                assert!(
                    matches!(info.build(&too_many), Err(ShapeError::Arity { .. })),
                    "{name}"
                );
            }
        }
    }
}
