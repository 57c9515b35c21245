//! Membership functions.
//!
//! A membership function μ: ℝ → \[0, 1\] gives the degree to which a crisp value belongs to a
//! fuzzy set. [`MembershipFunction`] is the trait; the built-in shapes below implement it,
//! [`Shape`] is the closed enum of them that files deserialize into, and [`Term`] names a
//! shape (`NB`, `Z`, `PB`, …) inside a linguistic variable.
//!
//! Every shape has an optional **height** `h` in (0, 1] (default 1) that scales it:
//! μ(x) = h · shape(x). Every shape returns NaN for a NaN input and a degree in \[0, 1\]
//! otherwise, including the limits at ±∞.
//!
//! | shape | μ(x) (height 1) | MATLAB | scikit-fuzzy | fuzzylite |
//! |---|---|---|---|---|
//! | [`Triangle`] | (x − a)/(b − a) rising, (c − x)/(c − b) falling, 0 outside \[a, c\] | `trimf` | `trimf` | `Triangle` |
//! | [`Trapezoid`] | min((x − a)/(b − a), 1, (d − x)/(d − c)), 0 outside \[a, d\] | `trapmf` | `trapmf` | `Trapezoid` |
//! | [`Rectangle`] | 1 on \[start, end\], else 0 | — | — | `Rectangle` |
//! | [`Gaussian`] | exp(−(x − c)² / (2σ²)) | `gaussmf` | `gaussmf` | `Gaussian` |
//! | [`GaussianProduct`] | left Gaussian tail below c₁ · right Gaussian tail above c₂ | `gauss2mf` | `gauss2mf` | `GaussianProduct` |
//! | [`Bell`] | 1 / (1 + \|(x − c)/a\|^(2b)) | `gbellmf` | `gbellmf` | `Bell` |
//! | [`Sigmoid`] | 1 / (1 + exp(−a(x − c))) | `sigmf` | `sigmf` | `Sigmoid` |
//! | [`SigmoidDifference`] | \|s(x; l, r) − s(x; ρ, f)\| | `dsigmf` | — | `SigmoidDifference` |
//! | [`SigmoidProduct`] | s(x; l, r) · s(x; ρ, f) | `psigmf` | `psigmf` | `SigmoidProduct` |
//! | [`SShape`] | 0, 2t², 1 − 2(1 − t)², 1 with t = (x − a)/(b − a) | `smf` | `smf` | `SShape` |
//! | [`ZShape`] | 1 − S-shape | `zmf` | `zmf` | `ZShape` |
//! | [`PiShape`] | S-shape(a, b) · Z-shape(c, d) | `pimf` | `pimf` | `PiShape` |
//! | [`Ramp`] | (x − start)/(end − start), clamped to \[0, 1\] | `linsmf` / `linzmf` | — | `Ramp` |
//! | [`Spike`] | exp(−\|10(x − c)/w\|) | — | — | `Spike` |
//! | [`Cosine`] | ½(1 + cos(2π(x − c)/w)) on \|x − c\| ≤ w/2, else 0 | — | — | `Cosine` |
//! | [`Concave`] | (e − i)/(2e − i − x) below e, 1 from e on (mirrored if i > e) | — | — | `Concave` |
//! | [`Arc`] | √(1 − t²), t = (end − x)/(end − start), on \[start, end\]; 0 before start, 1 after end | — | — | `Arc` (pyfuzzylite 8) |
//! | [`SemiEllipse`] | √(1 − t²), t = (x − c)/r, c and r the midpoint and half-length of \[start, end\], else 0 | — | — | `SemiEllipse` (pyfuzzylite 8) |
//! | [`Binary`] | 1 from start towards direction, else 0 | — | — | `Binary` |
//! | [`Constant`] | v | — | — | `Constant` |
//! | [`Discrete`] | piecewise linear through (xᵢ, yᵢ), constant beyond the ends | — | `piecemf` (3 points) | `Discrete` |
//! | [`FormulaShape`] | clamp(f(x), 0, 1), f a formula of `x` (NaN is 0) | — | — | `Function` |
//!
//! Shapes are validated when they are built, by constructor or by deserialization
//! (`#[serde(try_from)]`), so a [`Shape`] that exists is always valid.
//!
//! # Examples
//!
//! ```
//! use fuzzy::term::{GaussianProduct, Term};
//! # fn main() -> Result<(), fuzzy::ShapeError> {
//! // Erginer & Altuğ, Table 1: the input set PB is a right shoulder at c = 0.7, σ = 0.18.
//! let pb = Term::new("PB", GaussianProduct::new(0.7, 0.18, f64::INFINITY, f64::INFINITY)?);
//! assert_eq!(pb.membership(0.9), 1.0);
//! assert!((pb.membership(0.52) - (-0.5_f64).exp()).abs() < 1e-12);
//! assert_eq!(pb.shape().map(|s| s.kind_name()), Some("GaussianProduct"));
//! # Ok(())
//! # }
//! ```

use alloc::boxed::Box;
use alloc::string::String;
use core::fmt;

use serde::{Deserialize, Serialize};

/// Implements what every shape shares: its raw serde twin (`deny_unknown_fields`, `height`
/// optional with default 1) with the `TryFrom` that validates through `new`, `with_height`,
/// `height`, and `MembershipFunction` (NaN in, NaN out; height times the unit shape, which
/// each shape provides as a private `fn unit(&self, x: f64) -> f64` for non-NaN `x`).
///
/// For a shape whose parameters are all `f64` it also writes the registry's
/// [`Positional`](registry::Positional) impl: the file name, the field names (which are the
/// struct's, in constructor order) and the positional constructor. Other shapes
/// (`Discrete`) write that impl by hand.
macro_rules! shape_common {
    ($shape:ident, $name:literal, $raw:ident { $($field:ident : f64),+ $(,)? }) => {
        shape_common!(@common $shape, $name, $raw { $($field: f64),+ });

        impl crate::term::registry::Positional for $shape {
            const NAME: &'static str = $name;
            const FIELDS: &'static [&'static str] = &[$(stringify!($field),)+ "height"];

            fn from_params(p: &[f64]) -> Result<Self, crate::term::ShapeError> {
                match *p {
                    [$($field),+] => Self::new($($field),+),
                    [$($field,)+ height] => Self::new($($field),+)?.with_height(height),
                    _ => Err(crate::term::ShapeError::Arity {
                        shape: $name,
                        expected: <Self as crate::term::registry::Positional>::FIELDS.len() - 1,
                        got: p.len(),
                    }),
                }
            }

            fn params(&self) -> alloc::vec::Vec<f64> {
                let mut v = alloc::vec![$(self.$field),+];
                if self.height != 1.0 {
                    v.push(self.height);
                }
                v
            }
        }
    };
    ($shape:ident, $name:literal, $raw:ident { $($field:ident : $ty:ty),+ $(,)? }) => {
        shape_common!(@common $shape, $name, $raw { $($field: $ty),+ });
    };
    (@common $shape:ident, $name:literal, $raw:ident { $($field:ident : $ty:ty),+ }) => {
        #[derive(serde::Deserialize)]
        #[serde(rename = $name, deny_unknown_fields)]
        struct $raw {
            $($field: $ty,)+
            #[serde(default = "crate::term::unit_height")]
            height: f64,
        }

        impl TryFrom<$raw> for $shape {
            type Error = crate::term::ShapeError;

            fn try_from(raw: $raw) -> Result<Self, Self::Error> {
                Self::new($(raw.$field),+)?.with_height(raw.height)
            }
        }

        impl $shape {
            /// The shape's name as spelled in files and messages.
            const NAME: &'static str = $name;

            /// The same shape scaled to peak at `height`: μ(x) = height · shape(x).
            ///
            /// # Errors
            ///
            /// [`ShapeError::Height`](crate::term::ShapeError::Height) unless
            /// `0 < height <= 1`.
            pub fn with_height(mut self, height: f64) -> Result<Self, crate::term::ShapeError> {
                self.height = crate::term::error::height(Self::NAME, height)?;
                Ok(self)
            }

            /// The peak degree, in (0, 1]; 1 unless set with [`with_height`](Self::with_height).
            #[must_use]
            pub fn height(&self) -> f64 {
                self.height
            }
        }

        impl crate::term::MembershipFunction for $shape {
            #[inline]
            fn membership(&self, x: f64) -> f64 {
                if x.is_nan() {
                    return f64::NAN;
                }
                self.height * self.unit(x)
            }
        }
    };
}

mod arc;
mod bell;
mod binary;
mod concave;
mod constant;
mod cosine;
mod discrete;
mod error;
mod formula;
mod formula_shape;
mod function;
mod gaussian;
mod gaussian_product;
pub(crate) mod integral;
mod pi_shape;
mod quadrature;
mod ramp;
mod rectangle;
mod registry;
mod s_shape;
mod semi_ellipse;
mod shape;
mod sigmoid;
mod spike;
mod trapezoid;
mod triangle;

pub use arc::Arc;
pub use bell::Bell;
pub use binary::Binary;
pub use concave::Concave;
pub use constant::Constant;
pub use cosine::Cosine;
pub use discrete::Discrete;
pub use error::ShapeError;
pub(crate) use formula::Program;
pub use formula::{Formula, FormulaProblem, FoundToken};
pub use formula_shape::FormulaShape;
pub use function::{CustomFunction, Function, FunctionOfInputs, Linear};
pub use gaussian::Gaussian;
pub use gaussian_product::GaussianProduct;
pub use pi_shape::PiShape;
pub use ramp::Ramp;
pub use rectangle::Rectangle;
pub use registry::{Foreign, ShapeInfo};
pub use s_shape::{SShape, ZShape};
pub use semi_ellipse::SemiEllipse;
pub use shape::Shape;
pub use sigmoid::{Sigmoid, SigmoidDifference, SigmoidProduct};
pub use spike::Spike;
pub use trapezoid::Trapezoid;
pub use triangle::Triangle;

/// Serde default for `height`.
pub(crate) fn unit_height() -> f64 {
    1.0
}

/// Serde skip test for `height`: the default is not written back.
#[allow(clippy::trivially_copy_pass_by_ref)] // serde passes a reference
pub(crate) fn is_unit_height(height: &f64) -> bool {
    *height == 1.0
}

/// A membership function μ: ℝ → \[0, 1\].
///
/// Implementations return NaN for a NaN `x` and a degree in \[0, 1\] for every other `x`,
/// including ±∞ (where they return the limit). The engine relies on this contract.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{MembershipFunction, Triangle};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// fn peak(m: &impl MembershipFunction, xs: &[f64]) -> f64 {
///     xs.iter().map(|&x| m.membership(x)).fold(0.0, f64::max)
/// }
/// let t = Triangle::new(0.0, 1.0, 2.0)?;
/// assert_eq!(peak(&t, &[0.5, 1.0, 1.5]), 1.0);
/// # Ok(())
/// # }
/// ```
pub trait MembershipFunction {
    /// Degree of membership of `x`; NaN for NaN `x`, otherwise in `[0, 1]`.
    fn membership(&self, x: f64) -> f64;
}

impl<M: MembershipFunction + ?Sized> MembershipFunction for &M {
    #[inline]
    fn membership(&self, x: f64) -> f64 {
        (**self).membership(x)
    }
}

impl<M: MembershipFunction + ?Sized> MembershipFunction for Box<M> {
    #[inline]
    fn membership(&self, x: f64) -> f64 {
        (**self).membership(x)
    }
}

/// A membership function from a closure; see [`from_fn`].
#[derive(Clone, Copy)]
pub struct FromFn<F>(F);

impl<F> fmt::Debug for FromFn<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("FromFn(..)")
    }
}

impl<F: Fn(f64) -> f64> MembershipFunction for FromFn<F> {
    #[inline]
    fn membership(&self, x: f64) -> f64 {
        (self.0)(x)
    }
}

/// Wraps a closure as a [`MembershipFunction`], like [`core::iter::from_fn`].
///
/// The closure must keep the trait's contract (NaN for NaN, otherwise in \[0, 1\]); the
/// wrapper does not check it. A newtype instead of a blanket impl for `Fn(f64) -> f64`
/// keeps the `&M` and `Box<M>` impls coherent.
///
/// # Examples
///
/// ```
/// use fuzzy::term::{from_fn, MembershipFunction};
/// let near_zero = from_fn(|x: f64| (1.0 - x.abs()).clamp(0.0, 1.0)); // clamp keeps NaN
/// assert_eq!(near_zero.membership(0.25), 0.75);
/// assert!(near_zero.membership(f64::NAN).is_nan());
/// ```
pub fn from_fn<F: Fn(f64) -> f64>(f: F) -> FromFn<F> {
    FromFn(f)
}

/// A named linguistic term: a name such as `PB` and what it stands for, a membership
/// function ([`Shape`]) or, in a Takagi–Sugeno output, a [`Function`] of the inputs.
///
/// fuzzylite calls the shape itself a term; here the words are kept apart:
/// **Term = name + Shape** (or name + Function).
///
/// # Examples
///
/// ```
/// use fuzzy::term::{Function, Gaussian, MembershipFunction, Term};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// // Erginer & Altuğ, Table 1: the input set Z.
/// let z = Term::new("Z", Gaussian::new(0.0, 0.015)?);
/// assert_eq!(z.name(), "Z");
/// assert_eq!(z.membership(0.0), 1.0);
/// assert!(MembershipFunction::membership(&z, 0.1) < 1e-9);
/// let fast = Term::function("FAST", Function::constant(4.0)?);
/// assert!(fast.shape().is_none());
/// assert_eq!(fast.as_function(), Some(&Function::Constant(4.0)));
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Term {
    name: String,
    kind: TermKind,
}

/// What a [`Term`] stands for.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum TermKind {
    /// A membership function (inputs, Mamdani and Tsukamoto outputs).
    Shape(Shape),
    /// A crisp function of the inputs (Takagi–Sugeno outputs).
    Function(Function),
}

impl Term {
    /// A term called `name` with membership function `shape`.
    #[must_use]
    pub fn new(name: impl Into<String>, shape: impl Into<Shape>) -> Self {
        Self {
            name: name.into(),
            kind: TermKind::Shape(shape.into()),
        }
    }

    /// A Takagi–Sugeno term called `name` whose value is `function` of the inputs.
    #[must_use]
    pub fn function(name: impl Into<String>, function: impl Into<Function>) -> Self {
        Self {
            name: name.into(),
            kind: TermKind::Function(function.into()),
        }
    }

    /// The term's name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// What the term stands for.
    #[must_use]
    pub fn kind(&self) -> &TermKind {
        &self.kind
    }

    /// The term's membership function, or `None` for a Takagi–Sugeno [`Function`] term.
    #[must_use]
    pub fn shape(&self) -> Option<&Shape> {
        match &self.kind {
            TermKind::Shape(s) => Some(s),
            TermKind::Function(_) => None,
        }
    }

    /// The term's Takagi–Sugeno function, or `None` for a membership function.
    #[must_use]
    pub fn as_function(&self) -> Option<&Function> {
        match &self.kind {
            TermKind::Function(f) => Some(f),
            TermKind::Shape(_) => None,
        }
    }

    /// Degree of membership of `x` in this term; see [`MembershipFunction`].
    ///
    /// A [`Function::Constant`] term is the singleton at its value (1 there, 0 elsewhere);
    /// a term that depends on the inputs ([`Linear`], custom) has no set on the output's
    /// universe and gives 0. NaN gives NaN.
    #[inline]
    #[must_use]
    pub fn membership(&self, x: f64) -> f64 {
        match &self.kind {
            TermKind::Shape(s) => s.membership(x),
            _ if x.is_nan() => f64::NAN,
            TermKind::Function(Function::Constant(v)) if x == *v => 1.0,
            TermKind::Function(_) => 0.0,
        }
    }
}

impl MembershipFunction for Term {
    #[inline]
    fn membership(&self, x: f64) -> f64 {
        Term::membership(self, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_boxes_and_closures_are_membership_functions() {
        fn eval<M: MembershipFunction>(m: M, x: f64) -> f64 {
            m.membership(x)
        }
        let t = Triangle::new(0.0, 1.0, 2.0).unwrap();
        let boxed: Box<dyn MembershipFunction> = Box::new(t);
        // (0.5 − 0) / (1 − 0) = 0.5
        let by_ref: &Triangle = &t;
        assert_eq!(eval(by_ref, 0.5), 0.5);
        assert_eq!(eval(&boxed, 0.5), 0.5);
        assert_eq!(eval(boxed, 0.5), 0.5);
        let f = from_fn(|x: f64| x.clamp(0.0, 1.0));
        assert_eq!(f.membership(0.3), 0.3);
        assert_eq!(alloc::format!("{f:?}"), "FromFn(..)");
    }

    #[test]
    fn term_delegates_to_its_shape() {
        let t = Term::new("Z", Gaussian::new(0.0, 1.0).unwrap());
        assert_eq!(t.name(), "Z");
        assert_eq!(t.shape().unwrap().kind_name(), "Gaussian");
        // exp(−1²/2) = exp(−0.5)
        assert_eq!(t.membership(1.0), crate::math::exp(-0.5));
        assert!(t.membership(f64::NAN).is_nan());
    }
}
