//! Names for messages: lists of known names and "did you mean" suggestions.
//!
//! A leaf module: every phase's errors use it, and it uses nothing of the crate.

use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;

/// A list of known names, printed as `` `a`, `b`, `c` `` in messages.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Names(pub Vec<String>);

impl fmt::Display for Names {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return f.write_str("none");
        }
        for (i, n) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "`{n}`")?;
        }
        Ok(())
    }
}

/// A suggestion appended to messages: `` (did you mean `P`?) `` or nothing.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Suggestion(pub Option<String>);

impl fmt::Display for Suggestion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Some(s) => write!(f, " (did you mean `{s}`?)"),
            None => Ok(()),
        }
    }
}

/// The closest of `known` to `name` by edit distance, if it is close enough to be a typo.
pub(crate) fn suggest<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Suggestion {
    // Typos are short; a long name (a hostile file's 10,000-letter one) gets no suggestion
    // rather than a quadratic distance table.
    const LONGEST: usize = 64;
    let len = name.chars().count();
    if len > LONGEST {
        return Suggestion(None);
    }
    let limit = (len / 3).max(1);
    let lower = name.to_lowercase();
    let mut best: Option<(usize, &str)> = None;
    for k in known {
        let k_len = k.chars().count();
        if k_len > LONGEST || k_len.abs_diff(len) > limit {
            continue;
        }
        let d = edit_distance(&lower, &k.to_lowercase());
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, k));
        }
    }
    Suggestion(
        best.filter(|&(d, _)| d <= limit)
            .map(|(_, k)| String::from(k)),
    )
}

/// Optimal-string-alignment distance: insertions, deletions, substitutions and adjacent
/// transpositions (`HIHG` → `HIGH` is one edit) each cost 1.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let w = b.len() + 1;
    let mut d = alloc::vec![0usize; (a.len() + 1) * w];
    for i in 0..=a.len() {
        d[i * w] = i;
    }
    for (j, cell) in d.iter_mut().enumerate().take(w) {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[(i - 1) * w + j] + 1)
                .min(d[i * w + j - 1] + 1)
                .min(d[(i - 1) * w + j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[(i - 2) * w + j - 2] + 1);
            }
            d[i * w + j] = v;
        }
    }
    d[a.len() * w + b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_close_names_only() {
        assert_eq!(suggest("PS", ["NS", "Z", "PS2"]).0.as_deref(), Some("NS"));
        assert_eq!(suggest("pb", ["NB", "PB"]).0.as_deref(), Some("PB"));
        assert_eq!(suggest("temperature", ["e", "de"]).0, None);
        let long = "a".repeat(10_000);
        assert_eq!(suggest(&long, [long.as_str()]).0, None);
        assert_eq!(
            suggest("tempreature", ["temperature"]).0.as_deref(),
            Some("temperature")
        );
        assert_eq!(suggest("HIHG", ["LOW", "HIGH"]).0.as_deref(), Some("HIGH"));
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }

    #[test]
    fn names_display() {
        let n = Names(alloc::vec![String::from("a"), String::from("b")]);
        assert_eq!(alloc::format!("{n}"), "`a`, `b`");
        assert_eq!(alloc::format!("{}", Names::default()), "none");
    }
}
