//! Membership functions as written in files: the shape's name and its parameters, read
//! without validation so that the constructors validate them and return a [`ShapeError`]
//! that the loader can place in the file and attribute to its variable and term.

use std::string::String;
use std::vec::Vec;

use serde::de::{self, DeserializeSeed, EnumAccess, MapAccess, VariantAccess, Visitor};
use serde::{Deserialize, Deserializer};

use crate::ShapeError;
use crate::term::{FormulaShape, Shape, ShapeInfo};

/// An identifier (a variant or field name), read with `deserialize_identifier`: `ron` reads
/// a `String` only from a quoted string.
pub(crate) struct Ident(pub(crate) String);

impl<'de> Deserialize<'de> for Ident {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct IdentVisitor;
        impl Visitor<'_> for IdentVisitor {
            type Value = Ident;
            fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.write_str("a name")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Ident, E> {
                Ok(Ident(v.into()))
            }
        }
        deserializer.deserialize_identifier(IdentVisitor)
    }
}

/// A parameter value.
#[derive(Debug, Clone, PartialEq)]
enum Param {
    Number(f64),
    Points(Vec<(f64, f64)>),
}

/// A shape as written: its registry entry and parameters, not yet validated.
#[derive(Debug, Clone)]
pub(crate) struct RawShape {
    info: &'static ShapeInfo,
    /// Parameters in the order of [`ShapeInfo::fields`] (all present but `height`, checked
    /// when read).
    params: Vec<Option<Param>>,
    /// The text of a `Formula("…")` (then `params` is empty).
    formula: Option<String>,
}

/// An output term as written: a shape (a weighted output's `Constant` is read as one and
/// becomes a Takagi–Sugeno constant in `convert`), a Takagi–Sugeno `Linear`, or a
/// `Formula("…")` (a Takagi–Sugeno formula of the inputs in a weighted output, a membership
/// function of `x` elsewhere, decided in `convert`), not yet validated.
#[derive(Debug, Clone)]
pub(crate) enum RawTerm {
    Shape(RawShape),
    Linear(RawLinear),
    Formula(String),
}

/// `Linear(coefficients: […], constant: k)` as written.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(rename = "Linear", deny_unknown_fields)]
pub(crate) struct RawLinear {
    pub(crate) coefficients: Vec<f64>,
    #[serde(default)]
    pub(crate) constant: f64,
}

impl<'de> Deserialize<'de> for RawTerm {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_enum("Shape", term_names(), TermVisitor)
    }
}

/// The shape names (`Formula` among them) and `Linear`, for `unknown variant` messages
/// (made once; `ron` wants a `'static` list).
fn term_names() -> &'static [&'static str] {
    static NAMES: std::sync::OnceLock<&'static [&'static str]> = std::sync::OnceLock::new();
    NAMES.get_or_init(|| {
        let mut v = ShapeInfo::names().to_vec();
        v.push(LINEAR);
        v.leak()
    })
}

const LINEAR: &str = "Linear";
const FORMULA: &str = "Formula";

struct TermVisitor;

impl<'de> Visitor<'de> for TermVisitor {
    type Value = RawTerm;

    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("a membership function such as `Triangle(a: 0.0, b: 0.5, c: 1.0)` or `Linear(coefficients: [1.0], constant: 0.0)`")
    }

    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<RawTerm, A::Error> {
        let (Ident(name), variant) = data.variant::<Ident>()?;
        if name == LINEAR {
            return variant.newtype_variant::<RawLinear>().map(RawTerm::Linear);
        }
        if name == FORMULA {
            return variant.newtype_variant::<String>().map(RawTerm::Formula);
        }
        let Some(info) = ShapeInfo::find(&name) else {
            return Err(de::Error::unknown_variant(&name, term_names()));
        };
        variant
            .newtype_variant_seed(Params { info })
            .map(RawTerm::Shape)
    }
}

impl RawShape {
    /// The value of a `Constant(value: v)` written without a height: in a weighted output it
    /// is a Takagi–Sugeno constant.
    pub(crate) fn constant_value(&self) -> Option<f64> {
        match self.params.as_slice() {
            [Some(Param::Number(v)), None] if self.info.name() == "Constant" => Some(*v),
            _ => None,
        }
    }

    /// A `Formula("…")` membership function of `x`.
    pub(crate) fn formula(text: String) -> Self {
        RawShape {
            info: ShapeInfo::find(FORMULA).unwrap_or(&ShapeInfo::all()[0]),
            params: Vec::new(),
            formula: Some(text),
        }
    }

    /// Validates the parameters through the shape's positional constructor (a formula
    /// through [`FormulaShape::new`]).
    pub(crate) fn build(&self) -> Result<Shape, ShapeError> {
        if let Some(text) = &self.formula {
            return FormulaShape::new(text.as_str()).map(Shape::from);
        }
        let mut flat = Vec::with_capacity(self.params.len());
        for p in self.params.iter().flatten() {
            match p {
                Param::Number(v) => flat.push(*v),
                Param::Points(points) => flat.extend(points.iter().flat_map(|&(x, y)| [x, y])),
            }
        }
        self.info.build(&flat)
    }
}

impl<'de> Deserialize<'de> for RawShape {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_enum("Shape", ShapeInfo::names(), ShapeVisitor)
    }
}

struct ShapeVisitor;

impl<'de> Visitor<'de> for ShapeVisitor {
    type Value = RawShape;

    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("a membership function such as `Triangle(a: 0.0, b: 0.5, c: 1.0)`")
    }

    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<RawShape, A::Error> {
        let (Ident(name), variant) = data.variant::<Ident>()?;
        if name == FORMULA {
            return variant.newtype_variant::<String>().map(RawShape::formula);
        }
        let Some(info) = ShapeInfo::find(&name) else {
            return Err(de::Error::unknown_variant(&name, ShapeInfo::names()));
        };
        variant.newtype_variant_seed(Params { info })
    }
}

/// Reads `( name: value, … )` of one shape.
#[derive(Clone, Copy)]
struct Params {
    info: &'static ShapeInfo,
}

impl<'de> DeserializeSeed<'de> for Params {
    type Value = RawShape;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<RawShape, D::Error> {
        deserializer.deserialize_struct(self.info.name(), self.info.fields(), self)
    }
}

impl<'de> Visitor<'de> for Params {
    type Value = RawShape;

    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "the parameters of {}", self.info.name())
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<RawShape, A::Error> {
        let fields = self.info.fields();
        let mut params: Vec<Option<Param>> = fields.iter().map(|_| None).collect();
        while let Some(Ident(name)) = map.next_key::<Ident>()? {
            let Some(i) = fields.iter().position(|f| *f == name) else {
                return Err(de::Error::unknown_field(&name, fields));
            };
            let Some(slot) = params.get_mut(i) else {
                return Err(de::Error::unknown_field(&name, fields));
            };
            if slot.is_some() {
                return Err(de::Error::duplicate_field(fields[i]));
            }
            *slot = Some(if name == "points" {
                Param::Points(map.next_value()?)
            } else {
                Param::Number(map.next_value()?)
            });
        }
        let required = fields.len().saturating_sub(1);
        if let Some(i) = params.iter().take(required).position(Option::is_none) {
            return Err(de::Error::missing_field(fields[i]));
        }
        Ok(RawShape {
            info: self.info,
            params,
            formula: None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(src: &str) -> Result<RawShape, ron::error::SpannedError> {
        super::super::options().from_str(src)
    }

    #[test]
    fn reads_and_validates() {
        let by_name = |name: &str, params: &[f64]| ShapeInfo::find(name).unwrap().build(params);
        let s = read("Triangle(a: 0.0, b: 0.5, c: 1)")
            .unwrap()
            .build()
            .unwrap();
        assert_eq!(s, by_name("Triangle", &[0.0, 0.5, 1.0]).unwrap());
        let s = read("Discrete(points: [(0.0, 0.0), (1.0, 1.0)], height: 0.5)")
            .unwrap()
            .build()
            .unwrap();
        assert_eq!(s, by_name("Discrete", &[0.0, 0.0, 1.0, 1.0, 0.5]).unwrap());
        let s = read("GaussianProduct(mean_a: -inf, sd_a: inf, mean_b: -0.7, sd_b: 0.18)").unwrap();
        assert!(s.build().is_ok());
        assert!(matches!(
            read("Triangle(a: 1.0, b: 0.5, c: 1.0)").unwrap().build(),
            Err(ShapeError::Unordered { .. })
        ));
        assert!(read("Triangle(a: 0.0, b: 0.5)").is_err());
        assert!(read("Triangle(a: 0.0, b: 0.5, c: 1.0, d: 2.0)").is_err());
        assert!(read("Triangle(a: 0.0, a: 0.5, c: 1.0)").is_err());
        assert!(read("Triangel(a: 0.0, b: 0.5, c: 1.0)").is_err());
    }

    /// Every registered shape, written as the engine writer writes it (default height and
    /// not), reads back through this reader to the same shape: a shape the registry lists
    /// but the file reader cannot read fails here.
    #[test]
    fn every_registered_shape_reads_back() {
        for info in ShapeInfo::all() {
            let shape = info.example_shape();
            for s in [shape.clone(), shape.with_height(0.5).unwrap()] {
                let text = super::super::options().to_string(&s).unwrap();
                let back = read(&text).unwrap().build().unwrap();
                if s.kind_name() == "Formula" {
                    // A formula's height is written into its text: the same degrees.
                    use crate::term::MembershipFunction;
                    for x in [-1.0, 0.0, 0.3, 0.5, 1.0] {
                        assert_eq!(back.membership(x), s.membership(x), "{text}");
                    }
                    continue;
                }
                assert_eq!(back, s, "{text}");
            }
        }
    }
}
