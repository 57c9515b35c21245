//! The crate's error type.

use std::path::PathBuf;

/// Everything that can go wrong while configuring or running a simulation.
///
/// The library never panics on user data: invalid parameters, unreadable or malformed scenario
/// files and diverging runs all end up here, each naming what must be fixed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The state became non-finite (NaN or ±∞); the run was stopped at time `t`.
    ///
    /// Numbers in the messages of this enum use Rust's `Debug` float formatting: `1.5`, but
    /// `1e300` rather than 301 digits.
    #[error("state diverged at t = {t:?} s: `{field}` is not finite")]
    Diverged {
        /// Simulation time of the first non-finite sample, s.
        t: f64,
        /// The state (or command) field that is not finite, e.g. `attitude.pitch`.
        field: &'static str,
    },
    /// A scenario file could not be parsed (RON syntax or an unknown/missing field).
    #[error("{}:{line}:{col}: {message}", .path.display())]
    Config {
        /// The file (or `<inline>` for a string).
        path: PathBuf,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column of the error.
        col: usize,
        /// What RON/serde reported.
        message: String,
    },
    /// A scenario file could not be read or written.
    #[error("cannot access {}", .path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A report (CSV, SVG figure or table) could not be produced.
    #[error("cannot write report {}: {message}", .path.display())]
    Report {
        /// The file being written.
        path: PathBuf,
        /// What went wrong (plotters' message, or the data problem).
        message: String,
    },
    /// A fuzzy module could not be evaluated: a NaN input, or no rule fired and the module's
    /// fallback is an error (the `fuzzy` error names the variable).
    #[error("fuzzy module `{module}`: {error}")]
    Fuzzy {
        /// The module, e.g. `fuzzy.yaw`.
        module: &'static str,
        /// What the engine reported.
        error: fuzzy::EvalError,
    },
    /// A parameter is outside its valid range.
    #[error("parameter `{name}` = {value:?} is invalid: {reason}")]
    InvalidParameter {
        /// The parameter's name as it appears in the configuration.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// What the value must satisfy.
        reason: &'static str,
    },
}

/// Checks `value > 0` and finite, naming the parameter otherwise.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), Error> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            reason: "must be positive and finite",
        })
    }
}

/// Checks `value >= 0` and finite, naming the parameter otherwise.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), Error> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            reason: "must be non-negative and finite",
        })
    }
}

/// Number of `dt` steps in `period`, which must be a positive whole multiple of `dt`.
pub(crate) fn steps_per(name: &'static str, period: f64, dt: f64) -> Result<usize, Error> {
    positive(name, period)?;
    let ratio = period / dt;
    let n = ratio.round();
    if n > 1e9 {
        return Err(Error::InvalidParameter {
            name,
            value: period,
            reason: "needs more than 10^9 integration steps of dt",
        });
    }
    if n < 1.0 || (ratio - n).abs() > 1e-6 * n.max(1.0) {
        return Err(Error::InvalidParameter {
            name,
            value: period,
            reason: "must be a whole multiple (>= 1) of the integration step dt",
        });
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    Ok(n as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_the_field_and_time() {
        let e = Error::Diverged {
            t: 1.5,
            field: "attitude.pitch",
        };
        assert_eq!(
            e.to_string(),
            "state diverged at t = 1.5 s: `attitude.pitch` is not finite"
        );
        let e = Error::Config {
            path: "a.ron".into(),
            line: 3,
            col: 7,
            message: "x".into(),
        };
        assert_eq!(e.to_string(), "a.ron:3:7: x");
    }

    #[test]
    fn huge_and_tiny_numbers_print_short() {
        // Display of f64 prints 1e300 as 301 digits; the messages use the exponent form.
        let e = Error::Diverged {
            t: 1e300,
            field: "position.x",
        };
        assert_eq!(
            e.to_string(),
            "state diverged at t = 1e300 s: `position.x` is not finite"
        );
        let e = Error::InvalidParameter {
            name: "duration",
            value: -1e-300,
            reason: "must be positive and finite",
        };
        assert_eq!(
            e.to_string(),
            "parameter `duration` = -1e-300 is invalid: must be positive and finite"
        );
    }

    #[test]
    fn steps_per_rejects_fractions() {
        assert_eq!(steps_per("p", 0.01, 0.001).unwrap(), 10);
        assert!(steps_per("p", 0.0015, 0.001).is_err());
        assert!(steps_per("p", 0.0, 0.001).is_err());
        assert!(steps_per("p", f64::NAN, 0.001).is_err());
        let e = steps_per("duration", 20.0, 1e-300).unwrap_err();
        assert!(e.to_string().contains("10^9 integration steps"), "{e}");
    }
}
