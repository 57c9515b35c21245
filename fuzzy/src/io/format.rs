//! [`FileFormat`]: the public name of each registered format, and the format-generic
//! reading and writing calls.

use std::path::Path;
use std::string::String;

use super::{FORMATS, Format, LoadError, fis, fll, format_of, load_str, ron};
use crate::{Engine, EngineSpec};

/// A rule-base file format. [`Engine::load`] and [`Engine::save`] pick one by extension;
/// [`Engine::from_str_as`] and [`Engine::to_string_as`] take it explicitly.
///
/// | format | extension | semantics applied by the reader |
/// |---|---|---|
/// | [`FileFormat::Ron`] | `.ron` | as written (`docs/RON_FORMAT.md`) |
/// | [`FileFormat::Fis`] | `.fis` | MATLAB: [`Profile::Matlab`](crate::defuzz::Profile::Matlab), midpoint fallback, inputs rejected outside their range |
/// | [`FileFormat::Fll`] | `.fll` | fuzzylite: [`Profile::Fuzzylite`](crate::defuzz::Profile::Fuzzylite), resolution as written (see [`FllOptions`](crate::FllOptions)) |
///
/// `docs/FORMATS.md` maps every name and lists what each format cannot hold; writing
/// something a format cannot hold is a [`LoadError::CannotHold`] naming it.
///
/// # Examples
///
/// ```
/// use fuzzy::{Engine, FileFormat};
/// # fn main() -> Result<(), fuzzy::Error> {
/// let engine = Engine::load(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper_pd.ron"))?;
/// assert_eq!(FileFormat::from_path("controller.FLL")?, FileFormat::Fll);
/// let fll = engine.to_string_as(FileFormat::Fll)?;
/// let back = Engine::from_str_as(FileFormat::Fll, &fll)?;
/// assert_eq!(back.rules(), engine.rules());
/// # Ok(()) }
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum FileFormat {
    /// The native RON format.
    Ron,
    /// MATLAB Fuzzy Logic Toolbox `.fis`.
    Fis,
    /// fuzzylite `.fll` (FuzzyLite Language).
    Fll,
}

impl FileFormat {
    /// Every format, in the order of the extension table.
    pub const ALL: [FileFormat; 3] = [FileFormat::Ron, FileFormat::Fis, FileFormat::Fll];

    /// The format of `path`, by its extension (case-insensitive).
    ///
    /// # Errors
    ///
    /// [`LoadError::UnknownFormat`] naming the known extensions.
    pub fn from_path(path: impl AsRef<Path>) -> Result<FileFormat, LoadError> {
        let f = format_of(path.as_ref())?;
        FileFormat::ALL
            .into_iter()
            .find(|k| k.format().extensions == f.extensions)
            .ok_or_else(|| LoadError::Serialize {
                message: "format table out of step".into(),
            })
    }

    /// The extension, without the dot (`"fis"`).
    #[must_use]
    pub fn extension(self) -> &'static str {
        self.format().extensions.first().copied().unwrap_or("")
    }

    fn format(self) -> &'static Format {
        match self {
            FileFormat::Ron => &ron::RON,
            FileFormat::Fis => &fis::FIS,
            FileFormat::Fll => &fll::FLL,
        }
    }
}

// Every format of the table has a name, and every name is in the table.
const _: () = assert!(FORMATS.len() == FileFormat::ALL.len());

impl Engine {
    /// Loads an engine from text in `format`, with that format's semantics (see
    /// [`FileFormat`]); `.fll` with the default [`FllOptions`](crate::FllOptions).
    ///
    /// # Errors
    ///
    /// A [`LoadError`] with the line and column, naming the key, variable, term or rule at
    /// fault; [`LoadError::Unsupported`] for what the crate cannot represent yet.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::{Engine, FileFormat};
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let fis = "[System]\nName='one'\n[Input1]\nName='x'\nRange=[0 1]\nMF1='hi':'linsmf',[0 1]\n\
    ///            [Output1]\nName='y'\nRange=[0 1]\nMF1='hi':'trimf',[0 1 1]\n[Rules]\n1, 1 (1) : 1\n";
    /// let engine = Engine::from_str_as(FileFormat::Fis, fis)?;
    /// assert_eq!(engine.outputs()[0].sampling.points, 101);
    /// # Ok(()) }
    /// ```
    pub fn from_str_as(format: FileFormat, src: &str) -> Result<Engine, LoadError> {
        load_str(format.format(), src, None)
    }

    /// The engine as text in `format` (for RON, as [`Engine::to_ron_string`]).
    ///
    /// # Errors
    ///
    /// [`LoadError::CannotHold`] naming what the format cannot hold (see `docs/FORMATS.md`),
    /// [`LoadError::NotSerializable`] for a custom defuzzifier in RON.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::{Engine, FileFormat};
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let engine = Engine::load(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper_pd.ron"))?;
    /// let fll = engine.to_string_as(FileFormat::Fll)?;
    /// assert!(fll.contains("term: NB GaussianProduct"));
    /// # Ok(()) }
    /// ```
    pub fn to_string_as(&self, format: FileFormat) -> Result<String, LoadError> {
        (format.format().write)(self.spec())
    }
}

impl EngineSpec {
    /// The specification as text in `format` (see [`Engine::to_string_as`]); not validated.
    ///
    /// # Errors
    ///
    /// As [`Engine::to_string_as`].
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::{EngineSpec, FileFormat};
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let text = EngineSpec::default().to_string_as(FileFormat::Fis)?;
    /// assert!(text.starts_with("[System]\nName=''\nType='mamdani'"));
    /// # Ok(()) }
    /// ```
    pub fn to_string_as(&self, format: FileFormat) -> Result<String, LoadError> {
        (format.format().write)(self)
    }
}
