//! RON loading and saving with path-aware errors.

use std::path::Path;

use ron::extensions::Extensions;
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::Error;

fn options() -> ron::Options {
    // `Some(x)` may be written as `x` (e.g. `motor_lag: 0.1`).
    ron::Options::default().with_default_extension(Extensions::IMPLICIT_SOME)
}

/// Parses `text`, reporting errors against `path`.
pub(crate) fn parse<T: DeserializeOwned>(text: &str, path: &Path) -> Result<T, Error> {
    // Editors on Windows may start a UTF-8 file with a byte-order mark; RON does not allow it.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    options().from_str(text).map_err(|e| Error::Config {
        path: path.to_path_buf(),
        line: e.span.start.line,
        col: e.span.start.col,
        message: e.code.to_string(),
    })
}

/// Reads and parses a RON file.
pub(crate) fn load<T: DeserializeOwned>(path: &Path) -> Result<T, Error> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse(&text, path)
}

/// Pretty RON.
pub(crate) fn to_string<T: Serialize>(value: &T) -> Result<String, Error> {
    options()
        .to_string_pretty(value, ron::ser::PrettyConfig::default())
        .map_err(|e| Error::Config {
            path: "<output>".into(),
            line: 0,
            col: 0,
            message: e.to_string(),
        })
}
