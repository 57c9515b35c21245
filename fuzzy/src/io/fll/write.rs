//! [`EngineSpec`] → `.fll` text, or [`LoadError::CannotHold`] naming what a `.fll` cannot
//! hold. The sampling's point count is written as the resolution; its placement and the
//! centroid/bisector variant are not: a `.fll` file reads with cell midpoints and the
//! profile of the version it is read as (`Fuzzylite` or `Fuzzylite6`; the maximum methods' mode
//! is not written either).

use core::fmt::Write as _;
use std::format;
use std::string::{String, ToString};

use super::super::LoadError;
use super::super::text::{snorm_name, tnorm_name, write_number};
use crate::rule::{Activation, Antecedent, Hedge, Rule, RuleBase};
use crate::term::{Function, Shape, Term};
use crate::{EngineSpec, Fallback, OutOfRange};

fn cannot(item: impl Into<String>, reason: impl Into<String>) -> LoadError {
    LoadError::CannotHold {
        format: ".fll",
        item: item.into(),
        reason: reason.into(),
    }
}

fn number(out: &mut String, x: f64) {
    write_number(out, x, "inf");
}

/// A value fuzzylite reads back as written: one line, no comment sign, no surrounding space.
fn plain(s: &str) -> bool {
    !s.contains(['#', '\n', '\r', ':']) && s.trim() == s
}

/// The specification as `.fll` text.
pub(super) fn write(spec: &EngineSpec) -> Result<String, LoadError> {
    if !plain(&spec.name) {
        return Err(cannot(
            "the engine name",
            "`#`, `:`, line breaks and surrounding spaces cannot be written",
        ));
    }
    let mut s = String::with_capacity(256 + 48 * spec.all_rules().count());
    let _ = writeln!(s, "Engine: {}", spec.name);
    for v in &spec.inputs {
        let lock = match v.out_of_range {
            OutOfRange::Clamp => "true",
            OutOfRange::Raw => "false",
            // Read back with `UnlockedInputs::Reject`.
            OutOfRange::Reject => "false",
        };
        let _ = writeln!(s, "InputVariable: {}\n  enabled: true", v.name);
        range(&mut s, v.range.min, v.range.max);
        let _ = writeln!(s, "  lock-range: {lock}");
        terms(&mut s, &v.name, &v.terms)?;
    }
    for v in &spec.outputs {
        let item = || format!("output `{}`", v.name);
        let name = v
            .defuzzifier
            .name()
            .ok_or_else(|| cannot(item(), "a custom defuzzifier has no fuzzylite name"))?;
        let (default, lock_previous) = match v.fallback {
            Fallback::Error => (f64::NAN, false),
            Fallback::Value(x) => (x, false),
            Fallback::Hold => (f64::NAN, true),
            Fallback::HoldOr(x) => (x, true),
        };
        let _ = writeln!(s, "OutputVariable: {}\n  enabled: true", v.name);
        range(&mut s, v.range.min, v.range.max);
        let _ = writeln!(
            s,
            "  lock-range: {}\n  aggregation: {}",
            v.lock_range,
            snorm_name(v.aggregation)
        );
        match v.defuzzifier.weighted() {
            // The type fuzzylite would infer, written out: Takagi–Sugeno when every term is a
            // function, Tsukamoto when every term is a shape (mixed outputs have no type).
            Some(_) => {
                let functions = v.terms.iter().filter(|t| t.as_function().is_some()).count();
                let kind = if functions == v.terms.len() {
                    " TakagiSugeno"
                } else if functions == 0 {
                    " Tsukamoto"
                } else {
                    ""
                };
                let _ = writeln!(s, "  defuzzifier: {name}{kind}");
            }
            None => {
                let _ = writeln!(s, "  defuzzifier: {name} {}", v.sampling.points);
            }
        }
        s.push_str("  default: ");
        if default.is_nan() {
            s.push_str("nan");
        } else {
            number(&mut s, default);
        }
        let _ = writeln!(s, "\n  lock-previous: {lock_previous}");
        terms(&mut s, &v.name, &v.terms)?;
    }
    let mut n = 0;
    // A file without a `RuleBlock` reads as the default, unnamed, empty block: write that
    // block as nothing, so it reads back unnamed (the fuzzing campaign found it coming back
    // named `rules`).
    let only_default = spec.blocks.is_empty() && spec.rules == RuleBase::default();
    for (b, rb) in spec.all_blocks().enumerate() {
        if only_default {
            break;
        }
        let name = match (rb.name.as_str(), b) {
            ("", 0) => "rules".to_string(),
            ("", b) => format!("rules{}", b + 1),
            (name, _) => name.to_string(),
        };
        if !plain(&name) || name.contains(char::is_whitespace) {
            return Err(cannot(
                format!("rule block `{name}`"),
                "a block name with spaces, `#` or `:` cannot be written",
            ));
        }
        // fuzzylite has no such setting: 0 is pyfuzzylite's, 1e-6 fuzzylite 6's and C++ 7's
        // built-in threshold (`FllOptions::rule_threshold` reads it back).
        if rb.min_strength != 0.0 && rb.min_strength != crate::defuzz::FUZZYLITE_TOLERANCE {
            return Err(cannot(
                format!("rule block `{name}`"),
                format!(
                    "`min_strength: {:?}`: fuzzylite's rule threshold is 0 or 1e-6",
                    rb.min_strength
                ),
            ));
        }
        let _ = writeln!(s, "RuleBlock: {name}\n  enabled: {}", rb.enabled);
        let _ = writeln!(
            s,
            "  conjunction: {}\n  disjunction: {}",
            tnorm_name(rb.conjunction),
            snorm_name(rb.disjunction)
        );
        let activation = activation(&rb.activation).ok_or_else(|| {
            cannot(
                format!("rule block `{name}`"),
                "fuzzylite's Highest and Lowest have no threshold",
            )
        })?;
        let _ = writeln!(
            s,
            "  implication: {}\n  activation: {activation}",
            tnorm_name(rb.implication)
        );
        for r in &rb.rules {
            n += 1;
            let r = fll_rule(r).map_err(|why| cannot(format!("rule {n} (`{r}`)"), why))?;
            let _ = writeln!(s, "  rule: {r}");
        }
    }
    Ok(s)
}

/// The activation method as fuzzylite writes it (`Threshold >= 0.5`, `First 2 0.3`), or
/// `None` for what it has no form for.
fn activation(a: &Activation) -> Option<String> {
    let mut s = String::from(a.name());
    match *a {
        Activation::Threshold { comparison, value } => {
            let _ = write!(s, " {} ", comparison.symbol());
            number(&mut s, value);
        }
        Activation::First { count, threshold } | Activation::Last { count, threshold } => {
            let _ = write!(s, " {count} ");
            number(&mut s, threshold);
        }
        Activation::Highest { count, threshold } | Activation::Lowest { count, threshold } => {
            if threshold != 0.0 {
                return None;
            }
            let _ = write!(s, " {count}");
        }
        _ => {}
    }
    Some(s)
}

fn range(s: &mut String, min: f64, max: f64) {
    s.push_str("  range: ");
    number(s, min);
    s.push(' ');
    number(s, max);
    s.push('\n');
}

fn terms(s: &mut String, variable: &str, terms: &[Term]) -> Result<(), LoadError> {
    for t in terms {
        let Some(shape) = t.shape() else {
            let item = || format!("term `{}` of `{variable}`", t.name());
            match t.as_function() {
                Some(Function::Constant(v)) => {
                    let _ = write!(s, "  term: {} Constant ", t.name());
                    number(s, *v);
                }
                Some(Function::Linear(l)) => {
                    let _ = write!(s, "  term: {} Linear", t.name());
                    for &c in l.coefficients().iter().chain([l.constant()].iter()) {
                        s.push(' ');
                        number(s, c);
                    }
                }
                Some(Function::Formula(f)) => {
                    if !plain(f.source()) {
                        return Err(cannot(
                            item(),
                            "a formula with `#`, `:` or a line break cannot be written",
                        ));
                    }
                    let _ = write!(s, "  term: {} Function {}", t.name(), f.source());
                }
                _ => return Err(cannot(item(), "a custom function has no fuzzylite form")),
            }
            s.push('\n');
            continue;
        };
        if let Shape::Formula(f) = shape {
            // fuzzylite's `Function` of `x`; a height goes into the text.
            let text = String::from(f.clone());
            if !plain(&text) {
                let item = format!("term `{}` of `{variable}`", t.name());
                return Err(cannot(
                    item,
                    "a formula with `#`, `:` or a line break cannot be written",
                ));
            }
            let _ = writeln!(s, "  term: {} Function {text}", t.name());
            continue;
        }
        let info = shape.info();
        let Some(f) = info.fuzzylite().first() else {
            let item = format!("term `{}` of `{variable}`", t.name());
            return Err(cannot(
                item,
                format!("fuzzylite has no `{}` term", info.name()),
            ));
        };
        let _ = write!(s, "  term: {} {}", t.name(), f.name());
        for p in info.to_foreign(f, shape) {
            s.push(' ');
            number(s, p);
        }
        s.push('\n');
    }
    Ok(())
}

/// The rule in fuzzylite's grammar: `not` only as a hedge before a term, so `not (x is A)`
/// becomes `x is not A`; `not` over `and`/`or` and hedges before `any` have no form.
fn fll_rule(r: &Rule) -> Result<Rule, &'static str> {
    fn go(a: &Antecedent) -> Result<Antecedent, &'static str> {
        match a {
            Antecedent::Is(_) => Ok(a.clone()),
            Antecedent::Not(inner) => match &**inner {
                // `not (x is any)` is `x is not any`: both 0.
                Antecedent::Is(p) => {
                    let mut p = p.clone();
                    p.hedges.insert(0, Hedge::Not);
                    Ok(Antecedent::Is(p))
                }
                _ => Err("fuzzylite has `not` only before a term"),
            },
            Antecedent::And(l, r) => Ok(go(l)?.and(go(r)?)),
            Antecedent::Or(l, r) => Ok(go(l)?.or(go(r)?)),
        }
    }
    Ok(Rule {
        antecedent: go(&r.antecedent)?,
        ..r.clone()
    })
}
