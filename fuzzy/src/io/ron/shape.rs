//! Membership functions as written in files: the shape's name and its parameters, read
//! without validation so that the constructors validate them and return a [`ShapeError`]
//! that the loader can place in the file and attribute to its variable and term.

use std::string::String;
use std::vec::Vec;

use serde::de::{self, DeserializeSeed, EnumAccess, MapAccess, VariantAccess, Visitor};
use serde::{Deserialize, Deserializer};

use crate::ShapeError;
use crate::term::{
    Bell, Binary, Concave, Constant, Cosine, Discrete, Gaussian, GaussianProduct, PiShape, Ramp,
    Rectangle, SShape, Shape, Sigmoid, SigmoidDifference, SigmoidProduct, Spike, Trapezoid,
    Triangle, ZShape,
};

/// Every shape, with its parameters in constructor order and then the optional `height`.
/// The same names as the shapes' own serde form (a round-trip test over all shapes checks it).
const SHAPES: &[(&str, &[&str])] = &[
    ("Triangle", &["a", "b", "c", "height"]),
    ("Trapezoid", &["a", "b", "c", "d", "height"]),
    ("Rectangle", &["start", "end", "height"]),
    ("Gaussian", &["mean", "sd", "height"]),
    (
        "GaussianProduct",
        &["mean_a", "sd_a", "mean_b", "sd_b", "height"],
    ),
    ("Bell", &["center", "width", "slope", "height"]),
    ("Sigmoid", &["inflection", "slope", "height"]),
    (
        "SigmoidDifference",
        &["left", "rising", "falling", "right", "height"],
    ),
    (
        "SigmoidProduct",
        &["left", "rising", "falling", "right", "height"],
    ),
    ("SShape", &["start", "end", "height"]),
    ("ZShape", &["start", "end", "height"]),
    (
        "PiShape",
        &[
            "bottom_left",
            "top_left",
            "top_right",
            "bottom_right",
            "height",
        ],
    ),
    ("Ramp", &["start", "end", "height"]),
    ("Spike", &["center", "width", "height"]),
    ("Cosine", &["center", "width", "height"]),
    ("Concave", &["inflection", "end", "height"]),
    ("Binary", &["start", "direction", "height"]),
    ("Constant", &["value", "height"]),
    ("Discrete", &["points", "height"]),
];

/// The shape names, for "unknown variant" messages.
const NAMES: &[&str] = &[
    "Triangle",
    "Trapezoid",
    "Rectangle",
    "Gaussian",
    "GaussianProduct",
    "Bell",
    "Sigmoid",
    "SigmoidDifference",
    "SigmoidProduct",
    "SShape",
    "ZShape",
    "PiShape",
    "Ramp",
    "Spike",
    "Cosine",
    "Concave",
    "Binary",
    "Constant",
    "Discrete",
];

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

/// A shape as written: its name and parameters, not yet validated.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct RawShape {
    kind: &'static str,
    /// Parameters in the order of `SHAPES` (all present but `height`, checked when read).
    params: Vec<Option<Param>>,
}

impl RawShape {
    /// Validates the parameters through the shape's constructor.
    pub(crate) fn build(&self) -> Result<Shape, ShapeError> {
        let n = |i: usize| match self.params.get(i) {
            Some(Some(Param::Number(v))) => *v,
            // Reading guarantees numbers where numbers belong; NaN fails every check.
            _ => f64::NAN,
        };
        let shape: Shape = match self.kind {
            "Triangle" => Triangle::new(n(0), n(1), n(2))?.into(),
            "Trapezoid" => Trapezoid::new(n(0), n(1), n(2), n(3))?.into(),
            "Rectangle" => Rectangle::new(n(0), n(1))?.into(),
            "Gaussian" => Gaussian::new(n(0), n(1))?.into(),
            "GaussianProduct" => GaussianProduct::new(n(0), n(1), n(2), n(3))?.into(),
            "Bell" => Bell::new(n(0), n(1), n(2))?.into(),
            "Sigmoid" => Sigmoid::new(n(0), n(1))?.into(),
            "SigmoidDifference" => SigmoidDifference::new(n(0), n(1), n(2), n(3))?.into(),
            "SigmoidProduct" => SigmoidProduct::new(n(0), n(1), n(2), n(3))?.into(),
            "SShape" => SShape::new(n(0), n(1))?.into(),
            "ZShape" => ZShape::new(n(0), n(1))?.into(),
            "PiShape" => PiShape::new(n(0), n(1), n(2), n(3))?.into(),
            "Ramp" => Ramp::new(n(0), n(1))?.into(),
            "Spike" => Spike::new(n(0), n(1))?.into(),
            "Cosine" => Cosine::new(n(0), n(1))?.into(),
            "Concave" => Concave::new(n(0), n(1))?.into(),
            "Binary" => Binary::new(n(0), n(1))?.into(),
            "Constant" => Constant::new(n(0))?.into(),
            _ => {
                let points = match self.params.first() {
                    Some(Some(Param::Points(p))) => p.clone(),
                    _ => Vec::new(),
                };
                Discrete::new(points)?.into()
            }
        };
        let last = self.params.len().saturating_sub(1);
        match self.params.get(last) {
            Some(Some(Param::Number(h))) => shape.with_height(*h),
            _ => Ok(shape),
        }
    }
}

impl<'de> Deserialize<'de> for RawShape {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_enum("Shape", NAMES, ShapeVisitor)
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
        let Some(&(kind, fields)) = SHAPES.iter().find(|(k, _)| *k == name) else {
            return Err(de::Error::unknown_variant(&name, NAMES));
        };
        variant.newtype_variant_seed(Params { kind, fields })
    }
}

/// Reads `( name: value, … )` of one shape.
#[derive(Clone, Copy)]
struct Params {
    kind: &'static str,
    fields: &'static [&'static str],
}

impl<'de> DeserializeSeed<'de> for Params {
    type Value = RawShape;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<RawShape, D::Error> {
        deserializer.deserialize_struct(self.kind, self.fields, self)
    }
}

impl<'de> Visitor<'de> for Params {
    type Value = RawShape;

    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "the parameters of {}", self.kind)
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<RawShape, A::Error> {
        let mut params: Vec<Option<Param>> = self.fields.iter().map(|_| None).collect();
        while let Some(Ident(name)) = map.next_key::<Ident>()? {
            let Some(i) = self.fields.iter().position(|f| *f == name) else {
                return Err(de::Error::unknown_field(&name, self.fields));
            };
            let Some(slot) = params.get_mut(i) else {
                return Err(de::Error::unknown_field(&name, self.fields));
            };
            if slot.is_some() {
                return Err(de::Error::duplicate_field(self.fields[i]));
            }
            *slot = Some(if name == "points" {
                Param::Points(map.next_value()?)
            } else {
                Param::Number(map.next_value()?)
            });
        }
        let required = self.fields.len().saturating_sub(1);
        if let Some(i) = params.iter().take(required).position(Option::is_none) {
            return Err(de::Error::missing_field(self.fields[i]));
        }
        Ok(RawShape {
            kind: self.kind,
            params,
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
        let s = read("Triangle(a: 0.0, b: 0.5, c: 1)")
            .unwrap()
            .build()
            .unwrap();
        assert_eq!(s, Triangle::new(0.0, 0.5, 1.0).unwrap().into());
        let s = read("Discrete(points: [(0.0, 0.0), (1.0, 1.0)], height: 0.5)")
            .unwrap()
            .build()
            .unwrap();
        assert_eq!(
            s,
            Discrete::new([(0.0, 0.0), (1.0, 1.0)])
                .unwrap()
                .with_height(0.5)
                .unwrap()
                .into()
        );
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

    #[test]
    fn names_match_the_table() {
        assert_eq!(NAMES.len(), SHAPES.len());
        for (n, (k, _)) in NAMES.iter().zip(SHAPES) {
            assert_eq!(n, k);
        }
    }
}
