//! Validation and compilation of an [`EngineSpec`] into an [`Engine`].

use alloc::format;
use alloc::string::ToString;
use alloc::vec::Vec;

use super::SpecError;
use super::{
    CompiledConsequent, CompiledInput, CompiledOutput, CompiledRule, Engine, EngineSpec, Fold, Op,
};
use crate::defuzz::{Grid, Sampling};
use crate::norm::{SNormKind, TNormKind};
use crate::rule::RuleError;
use crate::rule::{Antecedent, Rule, Span};
use crate::suggest::{Names, suggest};
use crate::term::{MembershipFunction, Term};
use crate::variable::Fallback;

/// Deepest antecedent tree an engine compiles (compilation recurses). Rule text stays far
/// below it (at most `parse::MAX_PROPOSITIONS` propositions); rules built in code are
/// checked against it before anything recurses.
const MAX_RULE_DEPTH: usize = 1024;

/// Most grid points of one output (a step of 2e-6 on `[−1, 1]`); files have the same limit,
/// so that every engine built in code can be saved and loaded again.
pub(crate) const MAX_POINTS: usize = 1_000_000;

/// Most pre-sampled values (grid points × terms) of all outputs of one engine together:
/// 2²⁴ doubles = 128 MiB of tables. Real rule bases use a few thousand per output; the
/// limit turns a typo such as `points: 1e12`, or a file with thousands of outputs, into an
/// error instead of an allocation failure.
pub(crate) const MAX_SAMPLES: usize = 1 << 24;

pub(super) fn compile(spec: EngineSpec) -> Result<Engine, SpecError> {
    if spec.inputs.is_empty() {
        return Err(SpecError::Empty { kind: "input" });
    }
    if spec.outputs.is_empty() {
        return Err(SpecError::Empty { kind: "output" });
    }
    check_unique(
        "variable",
        spec.inputs
            .iter()
            .map(|v| v.name.as_str())
            .chain(spec.outputs.iter().map(|v| v.name.as_str())),
    )?;

    let mut inputs = Vec::with_capacity(spec.inputs.len());
    let mut shapes = Vec::new();
    for v in &spec.inputs {
        check_variable(&v.name, v.range.min, v.range.max, &v.terms)?;
        let start = shapes.len();
        shapes.extend(v.terms.iter().map(|t| t.shape().clone()));
        inputs.push(CompiledInput {
            name: v.name.as_str().into(),
            range: v.range,
            policy: v.out_of_range,
            terms: start..shapes.len(),
        });
    }

    let mut outputs = Vec::with_capacity(spec.outputs.len());
    let mut activations = 0;
    let mut total_points = 0;
    check_table_budget(&spec)?;
    for v in &spec.outputs {
        check_variable(&v.name, v.range.min, v.range.max, &v.terms)?;
        let min = Sampling::min_points(v.sampling.placement);
        let grid = Grid::new(v.range.min, v.range.max, v.sampling)
            .ok()
            .filter(|_| (min..=MAX_POINTS).contains(&v.sampling.points))
            .ok_or_else(|| SpecError::Sampling {
                variable: v.name.clone(),
                points: v.sampling.points,
                min,
                max: MAX_POINTS,
            })?;
        if let Fallback::Value(value) = v.fallback
            && !value.is_finite()
        {
            return Err(SpecError::Fallback {
                variable: v.name.clone(),
                value,
            });
        }
        let points = grid.len();
        const BLOCK: usize = super::eval::BLOCK;
        let blocks = points.div_ceil(BLOCK);
        let mut tables = alloc::vec![[0.0; BLOCK]; blocks * v.terms.len()];
        for (t, term) in v.terms.iter().enumerate() {
            for i in 0..points {
                tables[t * blocks + i / BLOCK][i % BLOCK] = term.shape().membership(grid.x(i));
            }
        }
        let mut bounds = alloc::vec![(0.0, 0.0); blocks * v.terms.len()];
        for b in 0..blocks {
            let len = (points - b * BLOCK).min(BLOCK);
            for t in 0..v.terms.len() {
                let row = &tables[t * blocks + b][..len];
                bounds[t * blocks + b] = row
                    .iter()
                    .fold((0.0_f64, 1.0_f64), |(hi, lo), &m| (hi.max(m), lo.min(m)));
            }
        }
        let fold = match (v.aggregation, spec.rules.implication) {
            (SNormKind::Maximum, TNormKind::Minimum) => Fold::Min,
            (SNormKind::Maximum, TNormKind::AlgebraicProduct) => Fold::Product,
            _ => Fold::General,
        };
        outputs.push(CompiledOutput {
            name: v.name.as_str().into(),
            grid,
            tables,
            bounds,
            blocks,
            terms: v.terms.len(),
            activation: activations,
            samples: total_points,
            consequents: Vec::new(),
            aggregation: v.aggregation,
            defuzzifier: v.defuzzifier.clone(),
            fallback: v.fallback,
            fold,
        });
        activations += v.terms.len();
        total_points += blocks * BLOCK;
    }

    let mut c = Compiler {
        spec: &spec,
        ops: Vec::new(),
        hedges: Vec::new(),
        depth: 0,
        max_depth: 0,
    };
    let mut rules = Vec::with_capacity(spec.rules.rules.len());
    let mut consequents = Vec::new();
    let mut chains = Vec::new();
    for (index, rule) in spec.rules.rules.iter().enumerate() {
        if depth(&rule.antecedent, MAX_RULE_DEPTH) > MAX_RULE_DEPTH {
            return Err(RuleError::TooDeep {
                rule: index,
                max: MAX_RULE_DEPTH,
            }
            .into());
        }
        let rule = with_spans(rule);
        let text = rule.to_string();
        if !(0.0..=1.0).contains(&rule.weight) {
            return Err(RuleError::Weight {
                rule: index,
                text,
                column: rule.weight_span.0.unwrap_or(0),
                weight: rule.weight,
            }
            .into());
        }
        if rule.consequents.is_empty() {
            return Err(RuleError::NoConsequent { rule: index }.into());
        }
        let start = c.ops.len();
        c.depth = 0;
        c.antecedent(&rule.antecedent, index, &text, 0)?;
        let chain = conjunction_chain(&c.ops[start..]).map(|degrees| {
            let first = chains.len();
            chains.extend(degrees);
            first..chains.len()
        });
        rules.push(CompiledRule {
            ops: start..c.ops.len(),
            chain,
            weight: rule.weight,
        });
        for q in &rule.consequents {
            let col = q.variable_span.0.unwrap_or(0);
            let output = match spec.outputs.iter().position(|v| v.name == q.variable) {
                Some(o) => o,
                None => {
                    return Err(c
                        .unknown_variable(index, &text, col, &q.variable, false)
                        .into());
                }
            };
            let variable = &spec.outputs[output];
            let term = find_term(
                &variable.terms,
                &variable.name,
                &q.term,
                index,
                &text,
                q.term_span,
            )?;
            let h = c.hedges.len();
            c.hedges.extend_from_slice(&q.hedges);
            outputs[output].consequents.push(consequents.len());
            consequents.push(CompiledConsequent {
                rule: index,
                output,
                term,
                hedges: h..c.hedges.len(),
            });
        }
    }
    let (ops, hedges, stack_depth) = (c.ops, c.hedges, c.max_depth);
    Ok(Engine {
        conjunction: spec.rules.conjunction,
        disjunction: spec.rules.disjunction,
        implication: spec.rules.implication,
        spec,
        inputs,
        outputs,
        shapes,
        ops,
        chains,
        hedges,
        rules,
        consequents,
        stack_depth,
        total_points,
        activations,
    })
}

/// The degree indices of a postfix program `L L And L And …` of unhedged loads (a
/// left-deep conjunction chain, what the parser builds for `a is X and b is Y and …`).
fn conjunction_chain(ops: &[Op]) -> Option<Vec<usize>> {
    let load = |op: &Op| match *op {
        Op::Load {
            degree,
            hedges: (h0, h1),
        } if h0 == h1 => Some(degree),
        _ => None,
    };
    let mut degrees = alloc::vec![load(ops.first()?)?];
    for pair in ops.get(1..)?.chunks(2) {
        match pair {
            [l, Op::And] => degrees.push(load(l)?),
            _ => return None,
        }
    }
    Some(degrees)
}

/// Rules built in code have no columns; parse their displayed text to get some, so that
/// every error can point at a word.
fn with_spans(rule: &Rule) -> Rule {
    // Rule trees built in code may be arbitrarily deep; the caller checks the depth first
    // (iteratively), so the recursive Display and parse below stay shallow.
    let has_spans = match &rule.antecedent {
        Antecedent::Is(p) => p.variable_span.0.is_some(),
        _ => rule
            .consequents
            .first()
            .is_some_and(|c| c.variable_span.0.is_some()),
    };
    if has_spans {
        return rule.clone();
    }
    // Valid names make the displayed text parse back to the same tree; the re-parsed rule
    // is used only if it does (spans compare equal), so it can never change a rule's meaning.
    match crate::rule::parse_rule(&rule.to_string(), 0) {
        Ok(parsed) if parsed == *rule => parsed,
        _ => rule.clone(),
    }
}

/// Points × terms over all outputs within `MAX_SAMPLES`, checked before any table is made.
fn check_table_budget(spec: &EngineSpec) -> Result<(), SpecError> {
    let mut sampled: usize = 0;
    for v in &spec.outputs {
        let points = v.sampling.points;
        sampled = points
            .min(MAX_POINTS + 1)
            .checked_mul(v.terms.len())
            .and_then(|n| n.checked_add(sampled))
            .unwrap_or(usize::MAX);
        if sampled > MAX_SAMPLES && points <= MAX_POINTS {
            return Err(SpecError::TooLarge {
                variable: v.name.clone(),
                points,
                terms: v.terms.len(),
                max: MAX_SAMPLES,
            });
        }
    }
    Ok(())
}

/// The depth of an antecedent tree, measured without recursion, stopping at `limit + 1`.
fn depth(a: &Antecedent, limit: usize) -> usize {
    let mut deepest = 0;
    let mut stack = alloc::vec![(a, 1usize)];
    while let Some((node, d)) = stack.pop() {
        deepest = deepest.max(d);
        if deepest > limit {
            break;
        }
        match node {
            Antecedent::Is(_) => {}
            Antecedent::Not(x) => stack.push((x, d + 1)),
            Antecedent::And(l, r) | Antecedent::Or(l, r) => {
                stack.push((l, d + 1));
                stack.push((r, d + 1));
            }
        }
    }
    deepest
}

fn check_unique<'a>(kind: &str, names: impl Iterator<Item = &'a str>) -> Result<(), SpecError> {
    // A set, not pairwise comparison: a hostile file may hold very many names.
    let mut seen = alloc::collections::BTreeSet::new();
    for name in names {
        if !seen.insert(name) {
            return Err(SpecError::Duplicate {
                kind: kind.to_string(),
                name: name.to_string(),
            });
        }
    }
    Ok(())
}

/// A name that rule text can hold: letters, digits and `_` (any script), not starting with a
/// digit, not a keyword. Anything else would parse differently, or not at all, in a rule or
/// a saved file.
fn check_name(kind: &str, name: &str) -> Result<(), SpecError> {
    if crate::rule::is_valid_name(name) {
        Ok(())
    } else {
        Err(SpecError::Name {
            kind: kind.to_string(),
            name: name.to_string(),
        })
    }
}

fn check_variable(name: &str, min: f64, max: f64, terms: &[Term]) -> Result<(), SpecError> {
    check_name("variable", name)?;
    for t in terms {
        check_name(&format!("term of `{name}`"), t.name())?;
    }
    if !(min.is_finite() && max.is_finite() && min < max) {
        return Err(SpecError::Universe {
            variable: name.to_string(),
            min,
            max,
        });
    }
    if terms.is_empty() {
        return Err(SpecError::NoTerms {
            variable: name.to_string(),
        });
    }
    check_unique(&format!("term of `{name}`"), terms.iter().map(Term::name))
}

fn find_term(
    terms: &[Term],
    variable: &str,
    term: &str,
    rule: usize,
    text: &str,
    span: Span,
) -> Result<usize, RuleError> {
    terms
        .iter()
        .position(|t| t.name() == term)
        .ok_or_else(|| RuleError::UnknownTerm {
            rule,
            text: text.to_string(),
            column: span.0.unwrap_or(0),
            variable: variable.to_string(),
            term: term.to_string(),
            suggestion: suggest(term, terms.iter().map(Term::name)),
            known: Names(terms.iter().map(|t| t.name().to_string()).collect()),
        })
}

struct Compiler<'a> {
    spec: &'a EngineSpec,
    ops: Vec<Op>,
    hedges: Vec<crate::rule::Hedge>,
    /// Current and deepest evaluation-stack depth.
    depth: usize,
    max_depth: usize,
}

impl Compiler<'_> {
    fn push(&mut self, op: Op) {
        match op {
            Op::Load { .. } | Op::One => self.depth += 1,
            Op::And | Op::Or => self.depth -= 1,
            Op::Not => {}
        }
        self.max_depth = self.max_depth.max(self.depth);
        self.ops.push(op);
    }

    fn antecedent(
        &mut self,
        a: &Antecedent,
        rule: usize,
        text: &str,
        level: usize,
    ) -> Result<(), SpecError> {
        if level > MAX_RULE_DEPTH {
            return Err(RuleError::TooDeep {
                rule,
                max: MAX_RULE_DEPTH,
            }
            .into());
        }
        match a {
            Antecedent::Is(p) => {
                let col = p.variable_span.0.unwrap_or(0);
                let Some(input) = self.spec.inputs.iter().position(|v| v.name == p.variable) else {
                    return Err(self
                        .unknown_variable(rule, text, col, &p.variable, true)
                        .into());
                };
                let h = self.hedges.len();
                self.hedges.extend_from_slice(&p.hedges);
                let hedges = (h, self.hedges.len());
                match &p.term {
                    None => {
                        // `any` is 1 whatever the hedges.
                        self.hedges.truncate(h);
                        self.push(Op::One);
                    }
                    Some(term) => {
                        let v = &self.spec.inputs[input];
                        let t = find_term(&v.terms, &v.name, term, rule, text, p.term_span)?;
                        let offset: usize = self.spec.inputs[..input]
                            .iter()
                            .map(|v| v.terms.len())
                            .sum();
                        self.push(Op::Load {
                            degree: offset + t,
                            hedges,
                        });
                    }
                }
            }
            Antecedent::And(l, r) | Antecedent::Or(l, r) => {
                self.antecedent(l, rule, text, level + 1)?;
                self.antecedent(r, rule, text, level + 1)?;
                self.push(if matches!(a, Antecedent::And(..)) {
                    Op::And
                } else {
                    Op::Or
                });
            }
            Antecedent::Not(inner) => {
                self.antecedent(inner, rule, text, level + 1)?;
                self.push(Op::Not);
            }
        }
        Ok(())
    }

    fn unknown_variable(
        &self,
        rule: usize,
        text: &str,
        column: usize,
        name: &str,
        want_input: bool,
    ) -> RuleError {
        let inputs = || self.spec.inputs.iter().map(|v| v.name.as_str());
        let outputs = || self.spec.outputs.iter().map(|v| v.name.as_str());
        let (wanted, other, expected, actual): (Vec<&str>, Vec<&str>, _, _) = if want_input {
            (inputs().collect(), outputs().collect(), "input", "output")
        } else {
            (outputs().collect(), inputs().collect(), "output", "input")
        };
        if other.contains(&name) {
            return RuleError::WrongRole {
                rule,
                text: text.to_string(),
                column,
                name: name.to_string(),
                expected,
                actual,
            };
        }
        RuleError::UnknownVariable {
            rule,
            text: text.to_string(),
            column,
            kind: expected,
            name: name.to_string(),
            suggestion: suggest(name, wanted.iter().copied()),
            known: Names(wanted.iter().map(|v| (*v).to_string()).collect()),
        }
    }
}
