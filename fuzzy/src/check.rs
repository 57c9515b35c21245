//! Design-time lints of a rule base: coverage gaps, unused terms, rules that can never fire,
//! duplicate and contradicting rules, each with its location.

use alloc::collections::BTreeMap;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt;

use crate::norm::{SNorm, TNorm};
use crate::rule::{Antecedent, Proposition};
use crate::surface::linspace;
use crate::term::Term;
use crate::variable::Universe;
use crate::{Coverage, Engine, Gap};

/// Samples per universe when deciding that a term is 0 on all of it.
const SUPPORT_SAMPLES: usize = 4097;

/// One finding of [`Engine::check`], with its location.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Finding {
    /// A region of the input space where no rule fires for an output.
    Gap(Gap),
    /// A term no rule uses.
    UnusedTerm {
        /// `"input"` or `"output"`.
        role: &'static str,
        /// The variable.
        variable: String,
        /// The term.
        term: String,
    },
    /// A rule whose firing strength is 0 for every input.
    NeverFires {
        /// Index of the rule (0-based).
        rule: usize,
        /// The rule as text.
        text: String,
        /// Why.
        reason: NeverFires,
    },
    /// A rule with the same antecedent and consequents as an earlier one.
    Duplicate {
        /// Index of the rule (0-based).
        rule: usize,
        /// The rule as text.
        text: String,
        /// Index of the earlier rule.
        first: usize,
    },
    /// A rule with the same antecedent as an earlier one but another term for an output.
    Contradiction {
        /// Index of the rule (0-based).
        rule: usize,
        /// The rule as text.
        text: String,
        /// Index of the earlier rule.
        first: usize,
        /// The output variable.
        output: String,
        /// The earlier rule's term and this rule's term.
        terms: (String, String),
    },
}

/// Why a rule can never fire.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum NeverFires {
    /// Its weight is 0.
    ZeroWeight,
    /// Its antecedent is 0 on the whole input space; these propositions are 0 on their
    /// whole universe (inputs are clamped into it), given as `(variable, term)`.
    Antecedent(Vec<(String, String)>),
    /// Its antecedent is an `and` of propositions on one variable whose conjunction is 0
    /// at every point of that variable's universe (terms with disjoint supports, as in
    /// `x is LOW and x is HIGH`): the variable and the propositions, in rule order.
    Disjoint {
        /// The input variable.
        variable: String,
        /// Its propositions in the `and` chain, as written (`x is very HIGH`).
        propositions: Vec<String>,
    },
}

/// The result of [`Engine::check`].
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// The coverage check that found the gaps.
    pub coverage: Coverage,
    /// Every finding: gaps first, then unused terms, then rules in rule order.
    pub findings: Vec<Finding>,
}

impl Check {
    /// Whether there is nothing to report (and the coverage grid was evaluated).
    #[must_use]
    pub fn is_clean(&self) -> bool {
        self.findings.is_empty() && self.coverage.evaluated > 0
    }
}

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Finding::Gap(g) => write!(f, "gap: {g}"),
            Finding::UnusedTerm {
                role,
                variable,
                term,
            } => write!(
                f,
                "unused term: {role} `{variable}` term `{term}` is in no rule"
            ),
            Finding::NeverFires { rule, text, reason } => {
                write!(f, "rule {} `{text}`: can never fire: ", rule + 1)?;
                match reason {
                    NeverFires::ZeroWeight => f.write_str("its weight is 0"),
                    NeverFires::Antecedent(props) if props.is_empty() => {
                        f.write_str("its antecedent is 0 for every input")
                    }
                    NeverFires::Antecedent(props) => {
                        for (k, (v, t)) in props.iter().enumerate() {
                            let sep = if k == 0 { "" } else { ", " };
                            write!(f, "{sep}`{v} is {t}`")?;
                        }
                        f.write_str(" is 0 on the whole universe")
                    }
                    NeverFires::Disjoint {
                        variable,
                        propositions,
                    } => write!(
                        f,
                        "`{}` is 0 on the whole universe of `{variable}`",
                        propositions.join(" and ")
                    ),
                }
            }
            Finding::Duplicate { rule, text, first } => {
                write!(
                    f,
                    "rule {} `{text}`: duplicate of rule {}",
                    rule + 1,
                    first + 1
                )
            }
            Finding::Contradiction {
                rule,
                text,
                first,
                output,
                terms,
            } => write!(
                f,
                "rule {} `{text}`: contradicts rule {}: same antecedent, output `{output}` is `{}` there and `{}` here",
                rule + 1,
                first + 1,
                terms.0,
                terms.1
            ),
        }
    }
}

/// Smallest and largest degree of `p` over its variable's universe, on a fine grid.
fn proposition_bounds(engine: &Engine, p: &Proposition) -> (f64, f64) {
    let Some(var) = engine.inputs().iter().find(|v| v.name == p.variable) else {
        return (0.0, 1.0);
    };
    let Some(term) = &p.term else {
        return (1.0, 1.0);
    };
    let Some(term) = var.terms.iter().find(|t| t.name() == term) else {
        return (0.0, 1.0);
    };
    let Universe { min, max } = var.range;
    linspace(min, max, SUPPORT_SAMPLES)
        .into_iter()
        .map(|x| {
            p.hedges
                .iter()
                .rev()
                .fold(term.membership(x), |v, h| h.apply(v))
        })
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// Bounds of an antecedent's degree over the input space (norms are monotone, so the bounds
/// of the parts give bounds of the whole), and the propositions that are 0 everywhere.
fn antecedent_bounds(
    engine: &Engine,
    a: &Antecedent,
    zero: &mut Vec<(String, String)>,
) -> (f64, f64) {
    let rules = &engine.spec().rules;
    match a {
        Antecedent::Is(p) => {
            let b = proposition_bounds(engine, p);
            if b.1 <= 0.0 {
                zero.push((p.variable.clone(), p.term.clone().unwrap_or_default()));
            }
            b
        }
        Antecedent::And(l, r) => {
            let (l, r) = (
                antecedent_bounds(engine, l, zero),
                antecedent_bounds(engine, r, zero),
            );
            let t = rules.conjunction;
            (t.compute(l.0, r.0), t.compute(l.1, r.1))
        }
        Antecedent::Or(l, r) => {
            let (l, r) = (
                antecedent_bounds(engine, l, zero),
                antecedent_bounds(engine, r, zero),
            );
            let s = rules.disjunction;
            (s.compute(l.0, r.0), s.compute(l.1, r.1))
        }
        Antecedent::Not(x) => {
            let mut ignored = Vec::new();
            let (lo, hi) = antecedent_bounds(engine, x, &mut ignored);
            (1.0 - hi, 1.0 - lo)
        }
    }
}

/// The first input variable that an antecedent's top-level `and` chain names twice or more
/// with a conjunction that is 0 at every sample of the variable's universe, with those
/// propositions as written (the bounds of [`antecedent_bounds`] miss this: each proposition
/// alone reaches 1).
fn disjoint_conjunction(engine: &Engine, a: &Antecedent) -> Option<(String, Vec<String>)> {
    fn leaves<'a>(a: &'a Antecedent, out: &mut Vec<&'a Proposition>) {
        match a {
            Antecedent::And(l, r) => {
                leaves(l, out);
                leaves(r, out);
            }
            Antecedent::Is(p) => out.push(p),
            // `or` and `not` can fire without every part: not a plain conjunction.
            Antecedent::Or(..) | Antecedent::Not(_) => {}
        }
    }
    if !matches!(a, Antecedent::And(..)) {
        return None;
    }
    let mut props = Vec::new();
    leaves(a, &mut props);
    let t = engine.spec().rules.conjunction;
    for (k, first) in props.iter().enumerate() {
        let same: Vec<&Proposition> = props
            .iter()
            .filter(|p| p.variable == first.variable && p.term.is_some())
            .copied()
            .collect();
        // Each variable once, from its first proposition.
        if same.len() < 2 || props[..k].iter().any(|p| p.variable == first.variable) {
            continue;
        }
        let Some(var) = engine.inputs().iter().find(|v| v.name == first.variable) else {
            continue;
        };
        let terms: Option<Vec<&Term>> = same
            .iter()
            .map(|p| {
                let name = p.term.as_deref()?;
                var.terms.iter().find(|t| t.name() == name)
            })
            .collect();
        let Some(terms) = terms else {
            continue;
        };
        let degree = |p: &Proposition, term: &Term, x: f64| {
            p.hedges
                .iter()
                .rev()
                .fold(term.membership(x), |v, h| h.apply(v))
        };
        let Universe { min, max } = var.range;
        let never = linspace(min, max, SUPPORT_SAMPLES).into_iter().all(|x| {
            let mut d = 1.0;
            for (p, term) in same.iter().zip(&terms) {
                d = t.compute(d, degree(p, term, x));
            }
            d <= 0.0
        });
        if never {
            let text = same.iter().map(ToString::to_string).collect();
            return Some((first.variable.clone(), text));
        }
    }
    None
}

fn uses(a: &Antecedent, out: &mut Vec<(String, String)>) {
    match a {
        Antecedent::Is(p) => {
            if let Some(t) = &p.term {
                out.push((p.variable.clone(), t.clone()));
            }
        }
        Antecedent::And(l, r) | Antecedent::Or(l, r) => {
            uses(l, out);
            uses(r, out);
        }
        Antecedent::Not(x) => uses(x, out),
    }
}

fn unused_terms(
    role: &'static str,
    variable: &str,
    terms: &[Term],
    used: &[(String, String)],
    findings: &mut Vec<Finding>,
) {
    for t in terms {
        if !used.iter().any(|(v, u)| v == variable && u == t.name()) {
            findings.push(Finding::UnusedTerm {
                role,
                variable: variable.to_string(),
                term: t.name().to_string(),
            });
        }
    }
}

impl Engine {
    /// Lints the rule base: the coverage check ([`Engine::coverage`] on `points_per_input`
    /// points per input), terms no rule uses, rules that can never fire (weight 0, an
    /// antecedent that is 0 on the whole input space, e.g. a term whose support lies outside
    /// its universe, or an `and` of terms of one variable that are never above 0 together,
    /// `x is LOW and x is HIGH`; both on 4097 samples of each universe), rules that repeat
    /// an earlier antecedent and consequents, and rules that repeat an earlier antecedent
    /// with another term for the same output.
    ///
    /// Antecedents are compared as written (`a and b` and `b and a` are not the same).
    /// "Never fires" is decided on 4097 points per universe, so a term narrower than that
    /// spacing may be reported falsely.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::{Engine, InputVariable, OutputVariable, term::Triangle};
    /// # fn main() -> Result<(), fuzzy::Error> {
    /// let engine = Engine::builder()
    ///     .input(InputVariable::new("x", 0.0, 1.0)
    ///         .term("ALL", Triangle::new(-1.0, 0.5, 2.0)?)
    ///         .term("FAR", Triangle::new(2.0, 3.0, 4.0)?))
    ///     .output(OutputVariable::new("y", 0.0, 1.0)
    ///         .term("LOW", Triangle::new(0.0, 0.0, 0.5)?)
    ///         .term("HIGH", Triangle::new(0.5, 1.0, 1.0)?))
    ///     .rule("if x is ALL then y is LOW")
    ///     .rule("if x is ALL then y is HIGH")
    ///     .rule("if x is FAR then y is HIGH")
    ///     .build()?;
    /// let check = engine.check(11);
    /// let text: Vec<String> = check.findings.iter().map(|f| f.to_string()).collect();
    /// assert_eq!(text, [
    ///     "rule 2 `if x is ALL then y is HIGH`: contradicts rule 1: same antecedent, output `y` is `LOW` there and `HIGH` here",
    ///     "rule 3 `if x is FAR then y is HIGH`: can never fire: `x is FAR` is 0 on the whole universe",
    /// ]);
    /// assert!(!check.is_clean());
    /// # Ok(()) }
    /// ```
    #[must_use]
    pub fn check(&self, points_per_input: usize) -> Check {
        let coverage = self.coverage(points_per_input);
        let mut findings: Vec<Finding> = coverage.gaps.iter().cloned().map(Finding::Gap).collect();

        let mut used_in = Vec::new();
        let mut used_out = Vec::new();
        for r in self.rules() {
            uses(&r.antecedent, &mut used_in);
            used_out.extend(
                r.consequents
                    .iter()
                    .map(|c| (c.variable.clone(), c.term.clone())),
            );
        }
        for v in self.inputs() {
            unused_terms("input", &v.name, &v.terms, &used_in, &mut findings);
        }
        for v in self.outputs() {
            unused_terms("output", &v.name, &v.terms, &used_out, &mut findings);
        }

        // Earlier rules by antecedent text (spans and formatting do not matter).
        let mut seen: BTreeMap<String, Vec<usize>> = BTreeMap::new();
        for (i, r) in self.rules().iter().enumerate() {
            let text = r.to_string();
            let mut zero = Vec::new();
            let (_, hi) = antecedent_bounds(self, &r.antecedent, &mut zero);
            if r.weight <= 0.0 {
                findings.push(Finding::NeverFires {
                    rule: i,
                    text: text.clone(),
                    reason: NeverFires::ZeroWeight,
                });
            } else if hi <= 0.0 {
                findings.push(Finding::NeverFires {
                    rule: i,
                    text: text.clone(),
                    reason: NeverFires::Antecedent(zero),
                });
            } else if let Some((variable, propositions)) = disjoint_conjunction(self, &r.antecedent)
            {
                findings.push(Finding::NeverFires {
                    rule: i,
                    text: text.clone(),
                    reason: NeverFires::Disjoint {
                        variable,
                        propositions,
                    },
                });
            }
            let key = r.antecedent.to_string();
            let earlier = seen.entry(key).or_default();
            'earlier: for &j in earlier.iter() {
                let other = &self.rules()[j];
                if other.consequents == r.consequents {
                    findings.push(Finding::Duplicate {
                        rule: i,
                        text: text.clone(),
                        first: j,
                    });
                    break;
                }
                for c in &r.consequents {
                    if let Some(o) = other
                        .consequents
                        .iter()
                        .find(|o| o.variable == c.variable && o.term != c.term)
                    {
                        findings.push(Finding::Contradiction {
                            rule: i,
                            text: text.clone(),
                            first: j,
                            output: c.variable.clone(),
                            terms: (o.term.clone(), c.term.clone()),
                        });
                        break 'earlier;
                    }
                }
            }
            earlier.push(i);
        }
        Check { coverage, findings }
    }
}

#[cfg(test)]
#[path = "check_tests.rs"]
mod tests;
