//! One `[Rules]` line: `i1 i2, o1 (w) : c` or the older `i1 i2 o1 w c`.

use std::format;
use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

use super::super::LoadError;
use super::super::text::{at, column, number, syntax};
use crate::EngineSpec;
use crate::rule::{Antecedent, Hedge, Rule};
use crate::term::Term;

/// One rule line: `i1 i2, o1 (w) : c`, or the older `i1 i2 o1 w c`.
pub(super) fn rule(
    spec: &EngineSpec,
    path: Option<&Path>,
    n: usize,
    no: usize,
    line: &str,
) -> Result<Rule, LoadError> {
    let (ni, no_) = (spec.inputs.len(), spec.outputs.len());
    let within = format!("[Rules] rule {n}");
    let tokens: Vec<&str> = line
        .split(|c: char| c.is_whitespace() || matches!(c, ',' | '(' | ')' | ':'))
        .filter(|t| !t.is_empty())
        .collect();
    let structured = line.contains(',');
    if tokens.len() != ni + no_ + 2 || (structured && !(line.contains('(') && line.contains(':'))) {
        let form =
            "one index per input, `,`, one per output, `(weight)`, `:` and 1 (and) or 2 (or)";
        let message = format!(
            "expected {form}: {} numbers, found {}",
            ni + no_ + 2,
            tokens.len()
        );
        return Err(syntax(
            path,
            (no, column(line, line.trim_start())),
            message,
            &within,
        ));
    }
    let pos = |t: &str| (no, column(line, t));
    let int = |t: &str| {
        number(t)
            .filter(|x| x.fract() == 0.0 && x.abs() < 1e9)
            .map(|x| x as i64)
            .ok_or_else(|| {
                syntax(
                    path,
                    pos(t),
                    format!("expected an integer index, found `{t}`"),
                    &within,
                )
            })
    };
    let resolve =
        |t: &str, name: &str, terms: &[Term]| -> Result<Option<(bool, String)>, LoadError> {
            let k = int(t)?;
            if k == 0 {
                return Ok(None);
            }
            let count = terms.len();
            let term = usize::try_from(k.unsigned_abs())
                .ok()
                .and_then(|i| terms.get(i.wrapping_sub(1)));
            let Some(term) = term else {
                return Err(LoadError::Index {
                    at: at(path, pos(t)),
                    rule: n,
                    variable: name.to_string(),
                    index: k,
                    count,
                });
            };
            Ok(Some((k < 0, term.name().to_string())))
        };
    let mut antecedent: Option<Antecedent> = None;
    let connection = tokens[ni + no_ + 1];
    let or = match int(connection)? {
        1 => false,
        2 => true,
        _ => {
            return Err(syntax(
                path,
                pos(connection),
                format!("connection must be 1 (and) or 2 (or), found `{connection}`"),
                &within,
            ));
        }
    };
    for (t, v) in tokens[..ni].iter().zip(&spec.inputs) {
        if let Some((not, term)) = resolve(t, &v.name, &v.terms)? {
            let hedges: &[Hedge] = if not { &[Hedge::Not] } else { &[] };
            let p = Antecedent::is_hedged(v.name.clone(), hedges, term);
            antecedent = Some(match antecedent {
                None => p,
                Some(a) if or => a.or(p),
                Some(a) => a.and(p),
            });
        }
    }
    let Some(antecedent) = antecedent else {
        return Err(syntax(
            path,
            (no, column(line, line.trim_start())),
            "a rule needs at least one input index other than 0",
            &within,
        ));
    };
    let mut rule = Rule::new(antecedent);
    for (t, v) in tokens[ni..ni + no_].iter().zip(&spec.outputs) {
        if let Some((not, term)) = resolve(t, &v.name, &v.terms)? {
            if not {
                return Err(LoadError::Unsupported {
                    at: at(path, pos(t)),
                    item: format!("rule {n}"),
                    feature: format!(
                        "a negated consequent (`{t}` for `{}`: MATLAB complements the output set)",
                        v.name
                    ),
                });
            }
            rule = rule.then(v.name.clone(), term);
        }
    }
    if rule.consequents.is_empty() {
        return Err(syntax(
            path,
            (no, column(line, line.trim_start())),
            "a rule needs at least one output index other than 0",
            &within,
        ));
    }
    let w = tokens[ni + no_];
    let weight = number(w)
        .filter(|x| (0.0..=1.0).contains(x))
        .ok_or_else(|| {
            syntax(
                path,
                pos(w),
                format!("expected a weight in [0, 1], found `{w}`"),
                &within,
            )
        })?;
    Ok(rule.with_weight(weight))
}
