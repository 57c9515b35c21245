//! `ron`'s errors as [`LoadError`]s: the position, the enclosing field as a path, and the
//! known names with a suggestion for an unknown one.

use std::string::{String, ToString};

use super::locate::Pos;
use super::source::Source;
use crate::io::{LoadError, Within};
use crate::suggest::{Names, suggest};

impl Source<'_> {
    pub(super) fn ron_error(&self, e: ron::error::SpannedError) -> LoadError {
        use ron::Error as E;
        let pos = Pos {
            line: e.span.start.line,
            col: e.span.start.col,
        };
        let at = self.at(pos);
        let on_field = matches!(
            e.code,
            E::NoSuchStructField { .. }
                | E::DuplicateStructField { .. }
                | E::MissingStructField { .. }
        );
        let within = Within(self.locator().context(pos, on_field));
        let names = |v: &[&str]| Names(v.iter().map(|s| (*s).to_string()).collect());
        match e.code {
            E::NoSuchStructField {
                expected, found, ..
            } => LoadError::UnknownField {
                at,
                suggestion: suggest(&found, expected.iter().copied()),
                field: found,
                within,
                expected: names(expected),
            },
            E::MissingStructField { field, .. } => LoadError::MissingField {
                at,
                field: field.to_string(),
                within,
            },
            E::DuplicateStructField { field, .. } => LoadError::DuplicateField {
                at,
                field: field.to_string(),
                within,
            },
            E::NoSuchEnumVariant {
                expected,
                found,
                outer,
            } => LoadError::UnknownVariant {
                at,
                kind: kind_name(outer.as_deref()).to_string(),
                suggestion: suggest(&found, expected.iter().copied()),
                found,
                within,
                expected: names(expected),
            },
            E::ExceededRecursionLimit => LoadError::TooDeep {
                at,
                limit: RECURSION_LIMIT,
                within,
            },
            E::Eof => LoadError::Syntax {
                at,
                message: "the file ends early".to_string(),
                within,
            },
            code if at_end(pos, self.src) => {
                let message = std::format!(
                    "the file ends early: {}",
                    lowercase_first(&code.to_string())
                );
                LoadError::Syntax {
                    at,
                    message,
                    within,
                }
            }
            code => LoadError::Syntax {
                at,
                message: lowercase_first(&code.to_string()),
                within,
            },
        }
    }
}

/// Whether `pos` is on or past the last character that is not whitespace (`ron` reports
/// a truncated file there).
fn at_end(pos: Pos, src: &str) -> bool {
    let end = end_of(src);
    pos >= end || (pos.line == end.line && pos.col + 1 == end.col)
}

/// The position just past the last character that is not whitespace.
fn end_of(src: &str) -> Pos {
    let text = src.trim_end();
    let line = 1 + text.matches('\n').count();
    let col = 1 + text.rsplit('\n').next().map_or(0, |l| l.chars().count());
    Pos { line, col }
}

/// `ron` capitalises its messages; ours are lowercase (they follow a `line:col:` prefix).
fn lowercase_first(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_lowercase().chain(c).collect(),
        None => String::new(),
    }
}

/// `ron`'s default recursion limit, which [`options`] keeps.
const RECURSION_LIMIT: usize = 128;

/// What a file calls the enum that `ron` names by its Rust type.
fn kind_name(outer: Option<&str>) -> &'static str {
    match outer {
        Some("Shape") => "shape",
        Some("TNormKind") => "T-norm",
        Some("SNormKind") => "S-norm",
        Some("DefuzzifierKind") => "defuzzifier",
        Some("BisectorMode") => "bisector mode",
        Some("Integration") => "integration",
        Some("Placement") => "placement",
        Some("OutOfRange") => "out-of-range policy",
        Some("Fallback") => "fallback",
        _ => "name",
    }
}
