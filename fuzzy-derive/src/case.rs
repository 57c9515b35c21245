//! `rename_all` conventions (serde's names and rules) and the rule-text name check.

/// A naming convention for `#[fuzzy(rename_all = "...")]`.
#[derive(Clone, Copy)]
pub(crate) enum RenameRule {
    Lower,
    Upper,
    Pascal,
    Camel,
    Snake,
    ScreamingSnake,
}

/// The accepted values, for messages.
pub(crate) const RULES: &str = "\"lowercase\", \"UPPERCASE\", \"PascalCase\", \"camelCase\", \"snake_case\" or \"SCREAMING_SNAKE_CASE\"";

impl RenameRule {
    pub(crate) fn from_str(s: &str) -> Option<Self> {
        Some(match s {
            "lowercase" => Self::Lower,
            "UPPERCASE" => Self::Upper,
            "PascalCase" => Self::Pascal,
            "camelCase" => Self::Camel,
            "snake_case" => Self::Snake,
            "SCREAMING_SNAKE_CASE" => Self::ScreamingSnake,
            _ => return None,
        })
    }

    /// Applies the convention to a Rust identifier (a `PascalCase` variant or a
    /// `snake_case` field; either is split into words at `_` and at lower-to-upper changes).
    pub(crate) fn apply(self, ident: &str) -> String {
        match self {
            Self::Lower => ident.to_lowercase(),
            Self::Upper => ident.to_uppercase(),
            Self::Pascal => words(ident).iter().map(|w| capitalize(w)).collect(),
            Self::Camel => {
                let mut out = String::new();
                for (i, w) in words(ident).iter().enumerate() {
                    out.push_str(&if i == 0 {
                        w.to_lowercase()
                    } else {
                        capitalize(w)
                    });
                }
                out
            }
            Self::Snake => join(ident, str::to_lowercase),
            Self::ScreamingSnake => join(ident, str::to_uppercase),
        }
    }
}

fn words(ident: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut current = String::new();
    let mut prev_lower = false;
    for c in ident.chars() {
        if c == '_' {
            if !current.is_empty() {
                words.push(core::mem::take(&mut current));
            }
            prev_lower = false;
            continue;
        }
        if c.is_uppercase() && prev_lower && !current.is_empty() {
            words.push(core::mem::take(&mut current));
        }
        prev_lower = c.is_lowercase() || c.is_numeric();
        current.push(c);
    }
    if !current.is_empty() {
        words.push(current);
    }
    words
}

fn capitalize(word: &str) -> String {
    let mut chars = word.chars();
    chars.next().map_or_else(String::new, |first| {
        first
            .to_uppercase()
            .chain(chars.flat_map(char::to_lowercase))
            .collect()
    })
}

fn join(ident: &str, case: fn(&str) -> String) -> String {
    words(ident)
        .iter()
        .map(|w| case(w))
        .collect::<Vec<_>>()
        .join("_")
}

/// The keywords of rule text, which cannot be names: a copy of `fuzzy::rule::KEYWORDS` (a
/// proc-macro crate cannot depend on the crate it serves); a test fails if they drift.
const KEYWORDS: [&str; 12] = [
    "if",
    "then",
    "is",
    "and",
    "or",
    "with",
    "not",
    "very",
    "somewhat",
    "extremely",
    "seldom",
    "any",
];

/// Why `name` cannot appear in rule text, if it cannot.
pub(crate) fn invalid_name(name: &str) -> Option<String> {
    if name.is_empty() {
        Some("a name cannot be empty".to_owned())
    } else if name.starts_with(|c: char| c.is_ascii_digit()) {
        Some(format!(
            "`{name}` cannot be used in rule text: names cannot start with a digit"
        ))
    } else if let Some(c) = name.chars().find(|&c| !(c.is_alphanumeric() || c == '_')) {
        Some(format!(
            "`{name}` cannot be used in rule text: names are letters, digits and `_`, not {c:?}"
        ))
    } else if KEYWORDS.contains(&name) {
        Some(format!(
            "`{name}` cannot be used in rule text: it is a keyword"
        ))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keywords_are_fuzzys() {
        let mut ours = KEYWORDS.to_vec();
        let mut theirs = fuzzy::rule::KEYWORDS.to_vec();
        ours.sort_unstable();
        theirs.sort_unstable();
        assert_eq!(ours, theirs);
    }

    #[test]
    fn conventions() {
        let cases = [
            ("Nb", ["nb", "NB", "Nb", "nb", "nb", "NB"]),
            (
                "NegBig",
                ["negbig", "NEGBIG", "NegBig", "negBig", "neg_big", "NEG_BIG"],
            ),
            (
                "neg_big",
                [
                    "neg_big", "NEG_BIG", "NegBig", "negBig", "neg_big", "NEG_BIG",
                ],
            ),
            ("de2", ["de2", "DE2", "De2", "de2", "de2", "DE2"]),
        ];
        let rules = [
            "lowercase",
            "UPPERCASE",
            "PascalCase",
            "camelCase",
            "snake_case",
            "SCREAMING_SNAKE_CASE",
        ];
        for (ident, expected) in cases {
            for (rule, want) in rules.iter().zip(expected) {
                assert_eq!(
                    RenameRule::from_str(rule).unwrap().apply(ident),
                    want,
                    "{rule} of {ident}"
                );
            }
        }
        assert!(RenameRule::from_str("kebab-case").is_none());
    }

    #[test]
    fn names() {
        assert_eq!(invalid_name("NB"), None);
        assert_eq!(invalid_name("ñ_2"), None);
        assert!(invalid_name("").is_some());
        assert!(invalid_name("2x").is_some());
        assert!(invalid_name("a b").is_some());
        assert!(invalid_name("any").is_some());
    }
}
