//! The shape registry: [`ShapeInfo`] for every built-in shape, written by the `shapes!` list
//! in `shape.rs` from what each shape's own file declares (its [`Positional`] form, written
//! by `shape_common!`, and its [`Compat`] names in MATLAB and fuzzylite). Readers and
//! writers of every format look shapes up here.

use alloc::vec::Vec;

use super::shape::{NAMES, REGISTRY};
use super::{Shape, ShapeError};

/// A shape's name and parameters as files spell them, with its positional constructor.
/// Written by `shape_common!` (by hand for `Discrete`).
pub(crate) trait Positional: Sized {
    /// The name in files (`Triangle`).
    const NAME: &'static str;
    /// The field names in constructor order, then `height`.
    const FIELDS: &'static [&'static str];
    /// Builds from the parameters in constructor order, optionally followed by the height.
    fn from_params(params: &[f64]) -> Result<Self, ShapeError>;
    /// The parameters in constructor order, followed by the height unless it is 1.
    fn params(&self) -> Vec<f64>;
}

/// A shape's names in other tools, written by hand in the shape's own file.
pub(crate) trait Compat {
    /// MATLAB Fuzzy Logic Toolbox (`trimf`, …); empty if MATLAB has no such shape.
    const MATLAB: &'static [Foreign];
    /// fuzzylite (`Triangle`, …); empty if fuzzylite has no such shape.
    const FUZZYLITE: &'static [Foreign];
    /// Valid positional parameters, for the registry's tests and documentation.
    const EXAMPLE: &'static [f64];
}

/// A shape as another tool names it: the tool's name and, in the tool's positional order,
/// the names of our parameters (see [`ShapeInfo::params`]).
///
/// MATLAB's `gaussmf` takes `[sigma c]`, so its entry for [`Gaussian`](super::Gaussian) is
/// `("gaussmf", ["sd", "mean"])`. A trailing height, where the tool has one (fuzzylite), is
/// not listed.
///
/// # Examples
///
/// ```
/// use fuzzy::term::ShapeInfo;
///
/// let (info, foreign) = ShapeInfo::find_matlab("gaussmf").expect("registered");
/// assert_eq!((info.name(), foreign.params()), ("Gaussian", &["sd", "mean"][..]));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Foreign {
    name: &'static str,
    params: &'static [&'static str],
}

impl Foreign {
    pub(crate) const fn new(name: &'static str, params: &'static [&'static str]) -> Self {
        Foreign { name, params }
    }

    /// The tool's name for the shape.
    #[must_use]
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// Our parameter names, in the tool's order.
    #[must_use]
    pub fn params(&self) -> &'static [&'static str] {
        self.params
    }
}

/// One entry of the shape registry: a shape's file name, its parameters, its positional
/// constructor, and its names in MATLAB and fuzzylite.
///
/// [`ShapeInfo::all`] lists every built-in shape once, in the order of [`Shape`]'s
/// variants. Positional parameters are in constructor order (the order of
/// [`ShapeInfo::params`]), optionally followed by the height; [`Discrete`](super::Discrete)'s one parameter
/// `points` is positionally `x0, y0, x1, y1, …` (an odd count ends with the height).
///
/// # Examples
///
/// ```
/// use fuzzy::term::{Shape, ShapeInfo, Triangle};
/// # fn main() -> Result<(), fuzzy::ShapeError> {
/// let info = ShapeInfo::find("Triangle").expect("registered");
/// assert_eq!(info.params(), ["a", "b", "c"]);
/// let t = info.build(&[0.0, 0.5, 1.0, 0.8])?;
/// assert_eq!(t, Shape::from(Triangle::new(0.0, 0.5, 1.0)?.with_height(0.8)?));
/// assert_eq!(t.params(), [0.0, 0.5, 1.0, 0.8]);
/// # Ok(()) }
/// ```
#[derive(Debug, Clone, Copy)]
pub struct ShapeInfo {
    pub(super) name: &'static str,
    pub(super) fields: &'static [&'static str],
    pub(super) matlab: &'static [Foreign],
    pub(super) fuzzylite: &'static [Foreign],
    pub(super) example: &'static [f64],
    pub(super) build: fn(&[f64]) -> Result<Shape, ShapeError>,
}

pub(super) fn build<T: Positional + Into<Shape>>(params: &[f64]) -> Result<Shape, ShapeError> {
    T::from_params(params).map(Into::into)
}

impl ShapeInfo {
    /// Every built-in shape.
    #[must_use]
    pub fn all() -> &'static [ShapeInfo] {
        REGISTRY
    }

    /// The names of every built-in shape, as files spell them.
    #[must_use]
    pub fn names() -> &'static [&'static str] {
        NAMES
    }

    /// The shape called `name` in files.
    #[must_use]
    pub fn find(name: &str) -> Option<&'static ShapeInfo> {
        REGISTRY.iter().find(|s| s.name == name)
    }

    /// The shape MATLAB calls `name` (`trimf`, `gauss2mf`, …), with MATLAB's parameter order.
    #[must_use]
    pub fn find_matlab(name: &str) -> Option<(&'static ShapeInfo, &'static Foreign)> {
        Self::find_foreign(name, |s| s.matlab)
    }

    /// The shape fuzzylite calls `name`, with fuzzylite's parameter order.
    #[must_use]
    pub fn find_fuzzylite(name: &str) -> Option<(&'static ShapeInfo, &'static Foreign)> {
        Self::find_foreign(name, |s| s.fuzzylite)
    }

    fn find_foreign(
        name: &str,
        tool: fn(&ShapeInfo) -> &'static [Foreign],
    ) -> Option<(&'static ShapeInfo, &'static Foreign)> {
        REGISTRY
            .iter()
            .find_map(|s| tool(s).iter().find(|f| f.name == name).map(|f| (s, f)))
    }

    /// The name in files (`Triangle`).
    #[must_use]
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// The parameter names in constructor order, without `height`.
    #[must_use]
    pub fn params(&self) -> &'static [&'static str] {
        self.fields.split_last().map_or(&[], |(_, p)| p)
    }

    /// The field names a file may give: [`params`](Self::params), then `height`.
    #[must_use]
    pub fn fields(&self) -> &'static [&'static str] {
        self.fields
    }

    /// MATLAB's names for the shape (two for [`Ramp`](super::Ramp): `linsmf` and `linzmf`); empty if
    /// MATLAB has none.
    #[must_use]
    pub fn matlab(&self) -> &'static [Foreign] {
        self.matlab
    }

    /// fuzzylite's name for the shape; empty if fuzzylite has none.
    #[must_use]
    pub fn fuzzylite(&self) -> &'static [Foreign] {
        self.fuzzylite
    }

    /// Valid positional parameters of this shape (an example).
    #[must_use]
    pub fn example(&self) -> &'static [f64] {
        self.example
    }

    /// An example of this shape for tests: built from [`example`](Self::example), or for
    /// the one shape without numeric parameters, a [`FormulaShape`](super::FormulaShape).
    #[cfg(test)]
    pub(crate) fn example_shape(&self) -> Shape {
        match self.build(self.example) {
            Ok(s) => s,
            Err(_) => super::FormulaShape::new("1 - abs(x - 0.5) / 0.75")
                .map(Shape::from)
                .expect("a valid formula"),
        }
    }

    /// Builds the shape from positional parameters (see the type's documentation).
    ///
    /// # Errors
    ///
    /// [`ShapeError::Arity`] for the wrong number of values, whatever the shape's
    /// constructor rejects, and [`ShapeError::NotPositional`] for
    /// [`FormulaShape`](super::FormulaShape), which is its text, not numbers.
    pub fn build(&self, params: &[f64]) -> Result<Shape, ShapeError> {
        (self.build)(params)
    }

    /// Builds the shape from parameters in `foreign`'s order (one of [`matlab`](Self::matlab)
    /// or [`fuzzylite`](Self::fuzzylite)), optionally followed by the height.
    ///
    /// # Errors
    ///
    /// As [`build`](Self::build).
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::term::{Gaussian, Shape, ShapeInfo};
    /// # fn main() -> Result<(), fuzzy::ShapeError> {
    /// let (info, gaussmf) = ShapeInfo::find_matlab("gaussmf").expect("registered");
    /// assert_eq!(info.build_foreign(gaussmf, &[0.1, 0.5])?, Shape::from(Gaussian::new(0.5, 0.1)?));
    /// # Ok(()) }
    /// ```
    pub fn build_foreign(&self, foreign: &Foreign, values: &[f64]) -> Result<Shape, ShapeError> {
        match self.reorder(foreign, values, |i, j| (i, j)) {
            Some(native) => self.build(&native),
            None => self.build(values),
        }
    }

    /// The parameters of `shape` (one of this entry's) in `foreign`'s order, followed by the
    /// height unless it is 1.
    #[must_use]
    pub fn to_foreign(&self, foreign: &Foreign, shape: &Shape) -> Vec<f64> {
        let native = shape.params();
        self.reorder(foreign, &native, |i, j| (j, i))
            .unwrap_or(native)
    }

    /// Moves `values` between our order and `foreign`'s: `pick(foreign index, native index)`
    /// gives (source, destination). `None` when the order is the same or the list is not
    /// one value per parameter (plus the height).
    fn reorder(
        &self,
        foreign: &Foreign,
        values: &[f64],
        pick: fn(usize, usize) -> (usize, usize),
    ) -> Option<Vec<f64>> {
        let params = self.params();
        let n = params.len();
        if foreign.params == params || !(n..=n + 1).contains(&values.len()) {
            return None;
        }
        let mut out = values.to_vec();
        for (fi, name) in foreign.params.iter().enumerate() {
            let ni = params.iter().position(|p| p == name)?;
            let (from, to) = pick(fi, ni);
            *out.get_mut(to)? = *values.get(from)?;
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::term::GaussianProduct;

    /// Every foreign name is unique within its tool, names a permutation of our parameters,
    /// and maps the parameters both ways.
    #[test]
    fn foreign_names_map_parameters_both_ways() {
        type Names = fn(&ShapeInfo) -> &'static [Foreign];
        type Find = fn(&str) -> Option<(&'static ShapeInfo, &'static Foreign)>;
        let tools: [(Names, Find); 2] = [
            (ShapeInfo::matlab, ShapeInfo::find_matlab),
            (ShapeInfo::fuzzylite, ShapeInfo::find_fuzzylite),
        ];
        for (tool, find) in tools {
            let mut seen: Vec<&str> = Vec::new();
            for info in ShapeInfo::all() {
                for f in tool(info) {
                    assert!(!seen.contains(&f.name()), "{} twice", f.name());
                    seen.push(f.name());
                    assert_eq!(find(f.name()).map(|(i, _)| i.name()), Some(info.name()));
                    let mut ours: Vec<&str> = info.params().to_vec();
                    let mut theirs: Vec<&str> = f.params().to_vec();
                    ours.sort_unstable();
                    theirs.sort_unstable();
                    assert_eq!(ours, theirs, "{}", f.name());
                    let shape = info.example_shape();
                    let values = info.to_foreign(f, &shape);
                    assert_eq!(
                        info.build_foreign(f, &values).unwrap(),
                        shape,
                        "{}",
                        f.name()
                    );
                }
            }
        }
        // MATLAB's gauss2mf is [sig1 c1 sig2 c2]; ours is (mean_a, sd_a, mean_b, sd_b).
        let (info, f) = ShapeInfo::find_matlab("gauss2mf").unwrap();
        let shape = info.build_foreign(f, &[0.1, -1.0, 0.2, 1.0]).unwrap();
        assert_eq!(
            shape,
            GaussianProduct::new(-1.0, 0.1, 1.0, 0.2).unwrap().into()
        );
        assert_eq!(info.to_foreign(f, &shape), [0.1, -1.0, 0.2, 1.0]);
    }
}
