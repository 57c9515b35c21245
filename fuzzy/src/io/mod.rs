//! Rule-base files: loading with errors that point into the file, and saving back.
//!
//! Each format is a [`Format`] (a reader and a writer) registered by extension in
//! [`FORMATS`]; [`Engine::load`] and [`Engine::save`] pick one by the path's extension. RON
//! (`ron/`) is the native format; a new one is a file `io/NAME.rs` with a `Format` constant
//! and one line in [`FORMATS`].
//!
//! The RON format is described field by field in `docs/RON_FORMAT.md`. In short:
//!
//! ```ron
//! Engine(
//!     name: "dimmer",
//!     inputs: {
//!         "ambient": (
//!             range: (min: 0.0, max: 1.0),
//!             terms: {
//!                 "DARK": Triangle(a: 0.0, b: 0.0, c: 0.5),
//!                 "BRIGHT": Triangle(a: 0.5, b: 1.0, c: 1.0),
//!             },
//!         ),
//!     },
//!     outputs: {
//!         "power": (
//!             range: (min: 0.0, max: 1.0),
//!             defuzzifier: Bisector,
//!             terms: {
//!                 "LOW": Triangle(a: 0.0, b: 0.0, c: 0.5),
//!                 "HIGH": Triangle(a: 0.5, b: 1.0, c: 1.0),
//!             },
//!         ),
//!     },
//!     rules: [
//!         "if ambient is DARK then power is HIGH",
//!         "if ambient is BRIGHT then power is LOW",
//!     ],
//! )
//! ```

mod error;
mod fis;
mod fll;
mod format;
mod ron;
mod text;

use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

pub use error::{LoadError, Location, Within};
pub use fll::{FllOptions, FuzzyliteVersion, UnlockedInputs};
pub use format::FileFormat;

use crate::suggest::Names;
use crate::{Engine, EngineSpec, SpecError};

/// A file format: text → [`EngineSpec`] with located errors, and back.
///
/// The seam every format implements (RON, MATLAB `.fis`, fuzzylite `.fll`).
/// `read` checks what only the text can place (names, shapes, rules, its own limits) and
/// returns a specification; the caller compiles it and hands a compile error to `locate`,
/// which places it in the same text.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Format {
    /// File extensions, lowercase, without the dot.
    pub(crate) extensions: &'static [&'static str],
    /// Text (and the path it came from, for locations) → a specification.
    pub(crate) read: fn(&str, Option<&Path>) -> Result<EngineSpec, LoadError>,
    /// A compile error of a specification `read` returned, placed in the text.
    pub(crate) locate: fn(&str, Option<&Path>, SpecError) -> LoadError,
    /// A specification → text, or an error naming what the format cannot hold.
    pub(crate) write: fn(&EngineSpec) -> Result<String, LoadError>,
}

/// The extension table: every format, once. A new format is one line here.
pub(crate) const FORMATS: &[Format] = &[ron::RON, fis::FIS, fll::FLL];

/// The format of `path`, by its extension (case-insensitive).
fn format_of(path: &Path) -> Result<&'static Format, LoadError> {
    let extension = path
        .extension()
        .map(|e| e.to_string_lossy().to_lowercase())
        .unwrap_or_default();
    FORMATS
        .iter()
        .find(|f| f.extensions.contains(&extension.as_str()))
        .ok_or_else(|| LoadError::UnknownFormat {
            path: path.to_path_buf(),
            extension,
            known: Names(
                FORMATS
                    .iter()
                    .flat_map(|f| f.extensions.iter().map(|e| (*e).to_string()))
                    .collect::<Vec<_>>(),
            ),
        })
}

/// Reads, validates and compiles a text in `format`.
///
/// A leading UTF-8 byte-order mark (which some Windows editors write) is skipped, so the
/// file loads as it would without it and positions count from the character after it.
fn load_str(format: &Format, src: &str, path: Option<&Path>) -> Result<Engine, LoadError> {
    let src = src.strip_prefix('\u{feff}').unwrap_or(src);
    let spec = (format.read)(src, path)?;
    Engine::from_spec(spec).map_err(|e| (format.locate)(src, path, e))
}

fn load_path(path: &Path) -> Result<Engine, LoadError> {
    let format = format_of(path)?;
    let src = read_text(path)?;
    load_str(format, &src, Some(path))
}

/// The file's text, or where it stops being UTF-8.
pub(crate) fn read_text(path: &Path) -> Result<String, LoadError> {
    let bytes = std::fs::read(path).map_err(|source| LoadError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let valid_up_to = e.utf8_error().valid_up_to();
        let valid = bytes
            .get(..valid_up_to)
            .and_then(|b| core::str::from_utf8(b).ok())
            .unwrap_or("");
        let line = 1 + valid.matches('\n').count();
        let column = 1 + valid.rsplit('\n').next().map_or(0, |l| l.chars().count());
        LoadError::Encoding {
            at: Location {
                path: Some(path.to_path_buf()),
                line,
                column,
            },
        }
    })
}

fn write_path(spec: &EngineSpec, path: &Path) -> Result<(), LoadError> {
    let s = (format_of(path)?.write)(spec)?;
    std::fs::write(path, s).map_err(|source| LoadError::Write {
        path: path.to_path_buf(),
        source,
    })
}

impl Engine {
    /// Loads an engine from RON text (the format of [`format`](crate::format)).
    ///
    /// # Errors
    ///
    /// A [`LoadError`] with the line and column, naming the field, variable, term or rule
    /// at fault, with the known alternatives for an unknown name.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::Engine;
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let engine = Engine::from_ron_str(r#"Engine(
    ///     inputs: { "x": (range: (min: 0.0, max: 1.0), terms: { "HIGH": Ramp(start: 0.0, end: 1.0) }) },
    ///     outputs: { "y": (range: (min: 0.0, max: 1.0), terms: { "HIGH": Ramp(start: 0.0, end: 1.0) }) },
    ///     rules: ["if x is HIGH then y is HIGH"],
    /// )"#)?;
    /// assert!(engine.evaluate(&[0.9])?[0] > 0.5);
    /// # Ok(()) }
    /// ```
    pub fn from_ron_str(src: &str) -> Result<Engine, LoadError> {
        load_str(&ron::RON, src, None)
    }

    /// Loads an engine from a file in the format its extension names (`.ron`, `.fis` or
    /// `.fll`, in any case; see [`FileFormat`]); errors name the file.
    ///
    /// # Errors
    ///
    /// [`LoadError::UnknownFormat`] for any other extension, [`LoadError::Read`] if the file
    /// cannot be read, [`LoadError::Encoding`] if it is not UTF-8, and otherwise as
    /// [`Engine::from_ron_str`] (or [`Engine::from_str_as`] for the other formats).
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::Engine;
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper_pd.ron");
    /// let engine = Engine::load(path)?;
    /// assert_eq!(engine.evaluate(&[0.0, 0.0])?, [0.0]);
    /// # Ok(()) }
    /// ```
    pub fn load(path: impl AsRef<Path>) -> Result<Engine, LoadError> {
        load_path(path.as_ref())
    }

    /// The engine as RON text, which [`Engine::from_ron_str`] loads back to the same
    /// specification. Fields at their defaults are left out.
    ///
    /// # Errors
    ///
    /// [`LoadError::NotSerializable`] for an output with a custom defuzzifier.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::{Engine, InputVariable, OutputVariable, term::Ramp};
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let engine = Engine::builder()
    ///     .input(InputVariable::new("x", 0.0, 1.0).term("HIGH", Ramp::new(0.0, 1.0)?))
    ///     .output(OutputVariable::new("y", 0.0, 1.0).term("HIGH", Ramp::new(0.0, 1.0)?))
    ///     .rule("if x is HIGH then y is HIGH")
    ///     .build()?;
    /// let text = engine.to_ron_string()?;
    /// assert!(text.contains(r#""HIGH": Ramp(start: 0.0, end: 1.0)"#));
    /// assert_eq!(Engine::from_ron_str(&text)?.spec(), engine.spec());
    /// # Ok(()) }
    /// ```
    pub fn to_ron_string(&self) -> Result<String, LoadError> {
        (ron::RON.write)(self.spec())
    }

    /// Writes the engine to a file in the format its extension names (see
    /// [`Engine::to_ron_string`] for `.ron`).
    ///
    /// # Errors
    ///
    /// [`LoadError::UnknownFormat`] for an unknown extension, [`LoadError::Write`] if the
    /// file cannot be written, and as [`Engine::to_ron_string`].
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::Engine;
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let engine = Engine::load(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper_pd.ron"))?;
    /// let path = std::env::temp_dir().join("fuzzy_doctest_save.ron");
    /// engine.save(&path)?;
    /// assert_eq!(Engine::load(&path)?.spec(), engine.spec());
    /// # Ok(()) }
    /// ```
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), LoadError> {
        write_path(self.spec(), path.as_ref())
    }
}

impl EngineSpec {
    /// Loads and validates a specification from RON text. The engine is compiled to check
    /// every name, then dropped; use [`Engine::from_ron_str`] to keep it.
    ///
    /// # Errors
    ///
    /// As [`Engine::from_ron_str`].
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::EngineSpec;
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let spec = EngineSpec::from_ron_str(r#"Engine(
    ///     name: "one",
    ///     inputs: { "x": (range: (min: 0.0, max: 1.0), terms: { "ANY": Constant(value: 1.0) }) },
    ///     outputs: { "y": (range: (min: 0.0, max: 1.0), terms: { "MID": Gaussian(mean: 0.5, sd: 0.1) }) },
    ///     rules: ["if x is ANY then y is MID"],
    /// )"#)?;
    /// assert_eq!((spec.name.as_str(), spec.inputs.len(), spec.rules.rules.len()), ("one", 1, 1));
    /// # Ok(()) }
    /// ```
    pub fn from_ron_str(src: &str) -> Result<EngineSpec, LoadError> {
        load_str(&ron::RON, src, None).map(|e| e.spec().clone())
    }

    /// Loads and validates a specification from a file in the format its extension names.
    ///
    /// # Errors
    ///
    /// As [`Engine::load`].
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::EngineSpec;
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let spec = EngineSpec::load(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper_pd.ron"))?;
    /// assert_eq!(spec.rules.rules.len(), 25);
    /// # Ok(()) }
    /// ```
    pub fn load(path: impl AsRef<Path>) -> Result<EngineSpec, LoadError> {
        load_path(path.as_ref()).map(|e| e.spec().clone())
    }

    /// The specification as RON text (see [`Engine::to_ron_string`]). It is not validated:
    /// an invalid specification is written as it is and fails when loaded.
    ///
    /// # Errors
    ///
    /// [`LoadError::NotSerializable`] for an output with a custom defuzzifier.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::EngineSpec;
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let text = EngineSpec::default().to_ron_string()?;
    /// assert_eq!(text, "Engine(\n    inputs: {},\n    outputs: {},\n    rules: [],\n)\n");
    /// # Ok(()) }
    /// ```
    pub fn to_ron_string(&self) -> Result<String, LoadError> {
        (ron::RON.write)(self)
    }

    /// Writes the specification to a file in the format its extension names (see
    /// [`EngineSpec::to_ron_string`] for `.ron`).
    ///
    /// # Errors
    ///
    /// [`LoadError::UnknownFormat`] for an unknown extension, [`LoadError::Write`] if the
    /// file cannot be written, and as [`EngineSpec::to_ron_string`].
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::EngineSpec;
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let spec = EngineSpec::load(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper_pd.ron"))?;
    /// let path = std::env::temp_dir().join("fuzzy_doctest_spec_save.ron");
    /// spec.save(&path)?;
    /// assert_eq!(EngineSpec::load(&path)?, spec);
    /// # Ok(()) }
    /// ```
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), LoadError> {
        write_path(self, path.as_ref())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_are_found_by_extension() {
        for p in ["a.ron", "dir/b.RON", "c.Ron"] {
            assert_eq!(
                format_of(Path::new(p)).map(|f| f.extensions).ok(),
                Some(&["ron"][..])
            );
        }
        let mut extensions: Vec<&str> = FORMATS
            .iter()
            .flat_map(|f| f.extensions.iter().copied())
            .collect();
        let n = extensions.len();
        extensions.sort_unstable();
        extensions.dedup();
        assert_eq!(extensions.len(), n, "an extension registered twice");
    }

    #[test]
    fn an_unknown_extension_names_the_known_ones() {
        for (p, ext) in [("rules.fiz", "fiz"), ("rules", "")] {
            let e = Engine::load(p).unwrap_err();
            let LoadError::UnknownFormat {
                extension, known, ..
            } = &e
            else {
                unreachable!("{p}: {e:?}")
            };
            assert_eq!(extension, ext);
            assert_eq!(known.0, ["ron", "fis", "fll"]);
            assert!(e.to_string().contains("known: `ron`, `fis`"), "{e}");
            let saved = EngineSpec::default().save(std::env::temp_dir().join(p));
            assert!(matches!(saved, Err(LoadError::UnknownFormat { .. })));
        }
    }
}
