//! [`ShapeError`] and the checks that every constructor shares.

/// Invalid membership-function parameters.
///
/// Every variant names the shape (as it is spelled in files, e.g. `Triangle`), the
/// parameter at fault and the value given, so a message points at what to change.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ShapeError {
    /// Two parameters in the wrong order (or NaN, which has no order).
    #[error(
        "{shape}: `{rule}` must hold (got {} = {low:?}, {} = {high:?})",
        first_word(.rule),
        last_word(.rule)
    )]
    Unordered {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The relation that fails, such as `a <= b` or `start < end`.
        rule: &'static str,
        /// The value of the parameter on the left of `rule`.
        low: f64,
        /// The value of the parameter on the right of `rule`.
        high: f64,
    },
    /// Two parameters that must differ are equal.
    #[error("{shape}: `{first}` and `{second}` must differ (both are {value:?})")]
    Equal {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The first parameter.
        first: &'static str,
        /// The second parameter.
        second: &'static str,
        /// Their common value.
        value: f64,
    },
    /// A width, standard deviation or slope that is zero, negative, NaN or infinite.
    #[error("{shape}: `{param}` must be positive and finite (got {value:?})")]
    NotPositive {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The parameter.
        param: &'static str,
        /// Its value.
        value: f64,
    },
    /// A slope that is zero (or NaN): the shape would be flat.
    #[error("{shape}: `{param}` must be finite and non-zero (got {value:?})")]
    Zero {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The parameter.
        param: &'static str,
        /// Its value.
        value: f64,
    },
    /// A location that is NaN or infinite.
    #[error("{shape}: `{param}` must be finite (got {value:?})")]
    NotFinite {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The parameter.
        param: &'static str,
        /// Its value.
        value: f64,
    },
    /// An infinite parameter on the side where it makes no shoulder (a Triangle or
    /// Trapezoid foot, a GaussianProduct mean).
    #[error(
        "{shape}: `{param}` must be finite or {allowed:?} (got {value:?}); \
         -inf on the left side or inf on the right gives a shoulder"
    )]
    WrongInfinity {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The parameter.
        param: &'static str,
        /// Its value.
        value: f64,
        /// The one infinity that the parameter accepts.
        allowed: f64,
    },
    /// Two parameters so far apart that their distance overflows `f64`.
    #[error(
        "{shape}: `{difference}` overflows (got {} = {high:?}, {} = {low:?}); rescale the universe",
        first_word(.difference),
        last_word(.difference)
    )]
    Span {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The difference that overflows, such as `c - a`.
        difference: &'static str,
        /// The value of the parameter subtracted (on the right of `difference`).
        low: f64,
        /// The value of the parameter on the left of `difference`.
        high: f64,
    },
    /// A height outside `(0, 1]` (or NaN).
    #[error("{shape}: `height` must be in (0, 1] (got {value:?})")]
    Height {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The height given.
        value: f64,
    },
    /// A degree outside `[0, 1]` (or NaN).
    #[error("{shape}: `{param}` must be in [0, 1] (got {value:?})")]
    OutOfUnit {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// The parameter.
        param: &'static str,
        /// Its value.
        value: f64,
    },
    /// A positional parameter list ([`ShapeInfo::build`](super::ShapeInfo::build)) of the
    /// wrong length.
    #[error("{shape}: takes {expected} parameters, then optionally the height (got {got})")]
    Arity {
        /// The shape, as spelled in files.
        shape: &'static str,
        /// Parameters without the height.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// A shape without numeric parameters ([`FormulaShape`](super::FormulaShape)) given
    /// to a positional constructor ([`ShapeInfo::build`](super::ShapeInfo::build)).
    #[error("{shape}: has no numeric parameters (it is written as its text)")]
    NotPositional {
        /// The shape, as spelled in files.
        shape: &'static str,
    },
    /// A [`Formula`](super::Formula) whose text does not parse.
    #[error("Formula: column {column}: {problem}")]
    Formula {
        /// 1-based character column in the formula's text.
        column: usize,
        /// What is wrong there.
        problem: super::FormulaProblem,
    },
    /// A [`Discrete`](super::Discrete) shape without points.
    #[error("Discrete: `points` must hold at least one (x, y) point (got none)")]
    NoPoints,
    /// A [`Discrete`](super::Discrete) point whose `x` is NaN or infinite.
    #[error("Discrete: point {index} has x = {x:?}; every x must be finite")]
    PointNotFinite {
        /// 0-based index of the point in `points`.
        index: usize,
        /// Its `x`.
        x: f64,
    },
    /// [`Discrete`](super::Discrete) points whose `x` values do not strictly increase.
    #[error(
        "Discrete: x values must strictly increase, but point {index} has x = {x:?} \
         after x = {previous:?}"
    )]
    Unsorted {
        /// 0-based index of the offending point in `points`.
        index: usize,
        /// The `x` of the point before it.
        previous: f64,
        /// Its `x`.
        x: f64,
    },
    /// A [`Discrete`](super::Discrete) point whose degree `y` is outside `[0, 1]` (or NaN).
    #[error("Discrete: point {index} has y = {y:?}; every y must be in [0, 1]")]
    PointDegree {
        /// 0-based index of the point in `points`.
        index: usize,
        /// Its `y`.
        y: f64,
    },
}

/// `value`, if it is finite or the one infinity `allowed` (a shoulder on that side).
pub(crate) fn finite_or(
    shape: &'static str,
    param: &'static str,
    value: f64,
    allowed: f64,
) -> Result<f64, ShapeError> {
    if value.is_finite() || value == allowed {
        Ok(value)
    } else if value.is_nan() {
        Err(ShapeError::NotFinite {
            shape,
            param,
            value,
        })
    } else {
        Err(ShapeError::WrongInfinity {
            shape,
            param,
            value,
            allowed,
        })
    }
}

/// `value`, if it is finite.
pub(crate) fn finite(
    shape: &'static str,
    param: &'static str,
    value: f64,
) -> Result<f64, ShapeError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ShapeError::NotFinite {
            shape,
            param,
            value,
        })
    }
}

/// `value`, if it is positive and finite.
pub(crate) fn positive(
    shape: &'static str,
    param: &'static str,
    value: f64,
) -> Result<f64, ShapeError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(ShapeError::NotPositive {
            shape,
            param,
            value,
        })
    }
}

/// `value`, if it is finite and not zero.
pub(crate) fn non_zero(
    shape: &'static str,
    param: &'static str,
    value: f64,
) -> Result<f64, ShapeError> {
    if value != 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(ShapeError::Zero {
            shape,
            param,
            value,
        })
    }
}

/// `value`, if it is in `[0, 1]`.
pub(crate) fn unit(
    shape: &'static str,
    param: &'static str,
    value: f64,
) -> Result<f64, ShapeError> {
    if (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(ShapeError::OutOfUnit {
            shape,
            param,
            value,
        })
    }
}

/// `value`, if it is a valid height: in `(0, 1]`.
pub(crate) fn height(shape: &'static str, value: f64) -> Result<f64, ShapeError> {
    if value > 0.0 && value <= 1.0 {
        Ok(value)
    } else {
        Err(ShapeError::Height { shape, value })
    }
}

/// The parameter on the left of a `rule` such as `a <= b`.
fn first_word(rule: &str) -> &str {
    rule.split(' ').next().unwrap_or(rule)
}

/// The parameter on the right of a `rule` such as `a <= b`.
fn last_word(rule: &str) -> &str {
    rule.rsplit(' ').next().unwrap_or(rule)
}

/// `Ok` if `low <= high` (false for NaN); `rule` spells the relation, e.g. `"a <= b"`.
pub(crate) fn le(
    shape: &'static str,
    rule: &'static str,
    low: f64,
    high: f64,
) -> Result<(), ShapeError> {
    if low <= high {
        Ok(())
    } else {
        Err(ShapeError::Unordered {
            shape,
            rule,
            low,
            high,
        })
    }
}

/// `Ok` if `low < high` (false for NaN); `rule` spells the relation, e.g. `"a < c"`.
pub(crate) fn lt(
    shape: &'static str,
    rule: &'static str,
    low: f64,
    high: f64,
) -> Result<(), ShapeError> {
    if low < high {
        Ok(())
    } else {
        Err(ShapeError::Unordered {
            shape,
            rule,
            low,
            high,
        })
    }
}

/// `Ok` if `high - low` is finite, so that ratios over the span never meet `inf / inf`;
/// `difference` spells it, e.g. `"c - a"`.
pub(crate) fn span(
    shape: &'static str,
    difference: &'static str,
    low: f64,
    high: f64,
) -> Result<(), ShapeError> {
    if (high - low).is_finite() {
        Ok(())
    } else {
        Err(ShapeError::Span {
            shape,
            difference,
            low,
            high,
        })
    }
}

/// A predicate on the error a rejected-parameter case must give (unit-test tables).
#[cfg(test)]
pub(crate) type Expect = fn(&ShapeError) -> bool;

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    #[test]
    fn messages_name_shape_parameter_and_value() {
        let e = le("Triangle", "a <= b", 2.0, 1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "Triangle: `a <= b` must hold (got a = 2.0, b = 1.0)"
        );
        let e = positive("Gaussian", "sd", 0.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "Gaussian: `sd` must be positive and finite (got 0.0)"
        );
        let e = height("Bell", 1.5).unwrap_err();
        assert_eq!(e.to_string(), "Bell: `height` must be in (0, 1] (got 1.5)");
        let e = span("Ramp", "end - start", -1e308, 1e308).unwrap_err();
        assert_eq!(
            e.to_string(),
            "Ramp: `end - start` overflows (got end = 1e308, start = -1e308); rescale the universe"
        );
        assert_eq!(
            ShapeError::Unsorted {
                index: 2,
                previous: 1.0,
                x: 0.5
            }
            .to_string(),
            "Discrete: x values must strictly increase, but point 2 has x = 0.5 after x = 1.0"
        );
    }

    #[test]
    fn stays_small() {
        // Wrapping errors (`SpecError::Shape` adds two `String`s) must stay under clippy's
        // `result_large_err` limit of 128 bytes, so the shape's part gets at most 64.
        assert!(core::mem::size_of::<ShapeError>() <= 64);
    }

    #[test]
    fn checks_reject_nan() {
        assert!(finite("S", "p", f64::NAN).is_err());
        assert!(positive("S", "p", f64::NAN).is_err());
        assert!(positive("S", "p", f64::INFINITY).is_err());
        assert!(non_zero("S", "p", f64::NAN).is_err());
        assert!(non_zero("S", "p", -0.0).is_err());
        assert!(unit("S", "p", f64::NAN).is_err());
        assert!(height("S", f64::NAN).is_err());
        assert!(height("S", 0.0).is_err());
        assert_eq!(height("S", 1.0), Ok(1.0));
        assert!(le("S", "a <= b", f64::NAN, 1.0).is_err());
        assert!(lt("S", "a < b", 1.0, 1.0).is_err());
        assert!(le("S", "a <= b", 1.0, 1.0).is_ok());
    }
}
