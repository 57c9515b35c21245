//! [`RuleError`]: a rule that cannot be parsed or whose names do not resolve.

use alloc::string::String;

use crate::suggest::{Names, Suggestion};

/// A rule that cannot be parsed or whose names do not resolve.
///
/// `rule` is the rule's index in its rule base (0-based) and `column` the 1-based
/// character column in the rule text. Messages number rules from 1, as `fuzzy check`,
/// MATLAB and fuzzylite do (`rule 1` is index 0).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RuleError {
    /// The text does not follow the rule grammar.
    #[error(
        "rule {number}, column {column}: expected {expected}, found {found} in `{text}`",
        number = .rule + 1,
        found = crate::suggest::Clip(.found),
        text = crate::suggest::Excerpt(.text, *.column)
    )]
    Syntax {
        /// Index of the rule in its rule base.
        rule: usize,
        /// The rule text.
        text: String,
        /// 1-based character column of the offending word.
        column: usize,
        /// What the grammar allows here.
        expected: String,
        /// The offending word, quoted, or `end of rule`.
        found: String,
    },
    /// A variable name that the engine does not have (or of the wrong kind).
    #[error(
        "rule {number}, column {column}: unknown {kind} variable `{name}`{suggestion}; known: {known}; in `{text}`",
        number = .rule + 1,
        name = crate::suggest::Clip(.name),
        text = crate::suggest::Excerpt(.text, *.column)
    )]
    UnknownVariable {
        /// Index of the rule in its rule base.
        rule: usize,
        /// The rule text (as written, or as displayed for rules built in code).
        text: String,
        /// 1-based character column of the name.
        column: usize,
        /// `input` or `output`.
        kind: &'static str,
        /// The unknown name.
        name: String,
        /// The closest known name, if any is close.
        suggestion: Suggestion,
        /// Every known variable of that kind.
        known: Names,
    },
    /// A term name that the variable does not have.
    #[error(
        "rule {number}, column {column}: variable `{variable}` has no term `{term}`{suggestion}; known: {known}; in `{text}`",
        number = .rule + 1,
        variable = crate::suggest::Clip(.variable),
        term = crate::suggest::Clip(.term),
        text = crate::suggest::Excerpt(.text, *.column)
    )]
    UnknownTerm {
        /// Index of the rule in its rule base.
        rule: usize,
        /// The rule text (as written, or as displayed for rules built in code).
        text: String,
        /// 1-based character column of the term.
        column: usize,
        /// The variable named before `is`.
        variable: String,
        /// The unknown term.
        term: String,
        /// The closest known term, if any is close.
        suggestion: Suggestion,
        /// Every term of the variable.
        known: Names,
    },
    /// A variable used on the wrong side of a rule (an output in the `if` part or an input
    /// in the `then` part).
    #[error(
        "rule {number}, column {column}: `{name}` is an {actual} variable, but {expected} variables are expected here; in `{text}`",
        number = .rule + 1,
        name = crate::suggest::Clip(.name),
        text = crate::suggest::Excerpt(.text, *.column)
    )]
    WrongRole {
        /// Index of the rule in its rule base.
        rule: usize,
        /// The rule text (as written, or as displayed for rules built in code).
        text: String,
        /// 1-based character column of the name.
        column: usize,
        /// The variable.
        name: String,
        /// `input` or `output`: what the position needs.
        expected: &'static str,
        /// What the variable is.
        actual: &'static str,
    },
    /// A rule built in code with no consequent.
    #[error("rule {} has no consequent", .rule + 1)]
    NoConsequent {
        /// Index of the rule in its rule base.
        rule: usize,
    },
    /// A rule built in code nested deeper than the engine accepts.
    #[error("rule {} is nested deeper than {max} levels", .rule + 1)]
    TooDeep {
        /// Index of the rule in its rule base.
        rule: usize,
        /// The limit.
        max: usize,
    },
    /// A rule weight outside `[0, 1]` (or NaN).
    #[error(
        "rule {number}, column {column}: weight must be in [0, 1] (got {weight}); in `{text}`",
        number = .rule + 1,
        text = crate::suggest::Excerpt(.text, *.column)
    )]
    Weight {
        /// Index of the rule in its rule base.
        rule: usize,
        /// The rule text (as written, or as displayed for rules built in code).
        text: String,
        /// 1-based character column of the weight.
        column: usize,
        /// The weight as written.
        weight: f64,
    },
}

impl RuleError {
    /// The rule index and 1-based column the error names (column 1 when it names none), for
    /// the format readers that turn it into a file location (all of them need `std`).
    #[cfg(feature = "std")]
    pub(crate) fn place(&self) -> (usize, usize) {
        match self {
            RuleError::Syntax { rule, column, .. }
            | RuleError::UnknownVariable { rule, column, .. }
            | RuleError::UnknownTerm { rule, column, .. }
            | RuleError::WrongRole { rule, column, .. }
            | RuleError::Weight { rule, column, .. } => (*rule, *column),
            RuleError::NoConsequent { rule } | RuleError::TooDeep { rule, .. } => (*rule, 1),
        }
    }
}
