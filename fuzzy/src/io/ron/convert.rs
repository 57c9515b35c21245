//! The file form to an [`EngineSpec`]: names checked for duplicates, shapes built through
//! their constructors, rules parsed, each failure placed in the file.

use std::collections::HashMap;
use std::string::{String, ToString};
use std::vec::Vec;

use super::file::{EngineIn, Ordered};
use super::locate::{Seg, field, key};
use super::shape::{RawShape, RawTerm};
use super::source::Source;
use crate::defuzz::Sampling;
// The engine's own limits (points per output; points × terms over all outputs), checked
// here first so that the error points at the `sampling` field.
use crate::engine::{MAX_POINTS, MAX_SAMPLES, stored_points};
use crate::io::LoadError;
use crate::rule::{Rule, RuleBase, is_valid_name, parse_rule};
use crate::term::{Function, Linear, Term};
use crate::{EngineSpec, InputVariable, OutputVariable, SpecError};

impl Source<'_> {
    /// The file form, checked for duplicates, with shapes and rules built.
    pub(super) fn convert(&self, file: EngineIn) -> Result<EngineSpec, LoadError> {
        self.check_names(&file)?;
        self.count_rules(&file);
        let mut inputs = Vec::with_capacity(file.inputs.0.len());
        for (name, v) in file.inputs.0 {
            let terms = self.terms(&name, v.terms)?;
            inputs.push(InputVariable {
                name,
                range: v.range,
                out_of_range: v.out_of_range,
                terms,
            });
        }
        let mut outputs = Vec::with_capacity(file.outputs.0.len());
        for (name, v) in file.outputs.0 {
            let weighted = v.defuzzifier.weighted().is_some();
            let terms = self.output_terms(&name, v.terms, weighted)?;
            if !weighted {
                self.check_sampling(&name, v.sampling, terms.len())?;
            }
            outputs.push(OutputVariable {
                name,
                range: v.range,
                aggregation: v.aggregation,
                defuzzifier: v.defuzzifier,
                sampling: v.sampling,
                fallback: v.fallback,
                lock_range: v.lock_range,
                terms,
            });
        }
        let mut index = 0;
        let mut parse = |texts: &[String]| -> Result<Vec<Rule>, LoadError> {
            let mut rules = Vec::with_capacity(texts.len());
            for text in texts {
                rules.push(parse_rule(text, index).map_err(|e| self.rule_error(e))?);
                index += 1;
            }
            Ok(rules)
        };
        let rules = RuleBase {
            name: file.block_name.clone(),
            enabled: file.enabled,
            activation: file.activation,
            min_strength: file.min_strength,
            conjunction: file.conjunction,
            disjunction: file.disjunction,
            implication: file.implication,
            rules: parse(&file.rules)?,
        };
        let mut blocks = Vec::with_capacity(file.blocks.len());
        for b in &file.blocks {
            blocks.push(RuleBase {
                name: b.name.clone(),
                enabled: b.enabled,
                activation: b.activation,
                min_strength: b.min_strength,
                conjunction: b.conjunction,
                disjunction: b.disjunction,
                implication: b.implication,
                rules: parse(&b.rules)?,
            });
        }
        Ok(EngineSpec {
            name: file.name,
            inputs,
            outputs,
            rules,
            blocks,
        })
    }

    /// Records the rules per block, which place a rule numbered across blocks.
    pub(super) fn count_rules(&self, file: &EngineIn) {
        let counts = core::iter::once(file.rules.len())
            .chain(file.blocks.iter().map(|b| b.rules.len()))
            .collect();
        let _ = self.counts.set(counts);
    }

    fn terms(&self, variable: &str, terms: Ordered<RawShape>) -> Result<Vec<Term>, LoadError> {
        terms
            .0
            .into_iter()
            .map(|(name, raw)| match raw.build() {
                Ok(shape) => Ok(Term::new(name, shape)),
                Err(error) => Err(LoadError::Spec {
                    at: self.term(variable, &name),
                    error: SpecError::Shape {
                        variable: variable.to_string(),
                        term: name,
                        error,
                    },
                }),
            })
            .collect()
    }

    /// An output's terms; in a weighted output (Takagi–Sugeno), `Constant(value: v)` is the
    /// constant v, not a flat degree.
    fn output_terms(
        &self,
        variable: &str,
        terms: Ordered<RawTerm>,
        weighted: bool,
    ) -> Result<Vec<Term>, LoadError> {
        let at = |name: &str, error| LoadError::Spec {
            at: self.term(variable, name),
            error: SpecError::Shape {
                variable: variable.to_string(),
                term: name.to_string(),
                error,
            },
        };
        terms
            .0
            .into_iter()
            .map(|(name, raw)| match raw {
                RawTerm::Shape(raw) => match raw.constant_value() {
                    Some(v) if weighted => match Function::constant(v) {
                        Ok(f) => Ok(Term::function(name, f)),
                        Err(e) => Err(at(&name, e)),
                    },
                    _ => match raw.build() {
                        Ok(shape) => Ok(Term::new(name, shape)),
                        Err(e) => Err(at(&name, e)),
                    },
                },
                RawTerm::Linear(l) => match Linear::new(l.coefficients, l.constant) {
                    Ok(f) => Ok(Term::function(name, f)),
                    Err(e) => Err(at(&name, e)),
                },
                RawTerm::Formula(text) if weighted => match Function::formula(text) {
                    Ok(f) => Ok(Term::function(name, f)),
                    Err(e) => Err(at(&name, e)),
                },
                RawTerm::Formula(text) => match RawShape::formula(text).build() {
                    Ok(shape) => Ok(Term::new(name, shape)),
                    Err(e) => Err(at(&name, e)),
                },
            })
            .collect()
    }

    fn check_sampling(
        &self,
        variable: &str,
        sampling: Sampling,
        terms: usize,
    ) -> Result<(), LoadError> {
        if sampling.is_exact() {
            return Ok(());
        }
        let min = Sampling::min_points(sampling.placement);
        // Tables are stored in whole blocks: the most points whose blocks fit the budget.
        let max = MAX_POINTS.min(MAX_SAMPLES / terms.max(1) / stored_points(1) * stored_points(1));
        if (min..=max).contains(&sampling.points) {
            return Ok(());
        }
        if max < min {
            // Too many terms for any grid.
            return Err(LoadError::Spec {
                at: self.variable(variable, "terms"),
                error: SpecError::TooLarge {
                    variable: variable.to_string(),
                    points: sampling.points,
                    terms,
                    max: MAX_SAMPLES,
                },
            });
        }
        Err(LoadError::Spec {
            at: self.variable(variable, "sampling"),
            error: SpecError::Sampling {
                variable: variable.to_string(),
                points: sampling.points,
                min,
                max,
            },
        })
    }

    /// Variables (inputs and outputs together) and the terms of each have unique names.
    fn check_names(&self, file: &EngineIn) -> Result<(), LoadError> {
        let inputs = file.inputs.0.iter().map(|(n, _)| ("inputs", n.as_str()));
        let outputs = file.outputs.0.iter().map(|(n, _)| ("outputs", n.as_str()));
        let mut seen: HashMap<&str, &str> = HashMap::new();
        for (section, name) in inputs.chain(outputs) {
            if let Some(first_section) = seen.insert(name, section) {
                let mut places = self.locator().all(&[field(first_section), key(name)]);
                if first_section != section {
                    places.truncate(1);
                    places.extend(self.locator().find(&[field(section), key(name)]));
                }
                return Err(self.duplicate(&places, "a variable".to_string(), name));
            }
        }
        let inputs = file.inputs.0.iter().map(|(n, v)| {
            let terms: Vec<&str> = v.terms.0.iter().map(|(t, _)| t.as_str()).collect();
            ("inputs", n, terms)
        });
        let outputs = file.outputs.0.iter().map(|(n, v)| {
            let terms: Vec<&str> = v.terms.0.iter().map(|(t, _)| t.as_str()).collect();
            ("outputs", n, terms)
        });
        for (section, variable, terms) in inputs.chain(outputs) {
            // Names rule text cannot hold, at the name (compiling would reject them too,
            // but without a place in the file).
            let invalid = |kind: std::string::String, name: &str, path: &[Seg]| LoadError::Spec {
                at: self.find(&[path]),
                error: SpecError::Name {
                    kind,
                    name: name.to_string(),
                },
            };
            if !is_valid_name(variable) {
                let path = [field(section), key(variable)];
                return Err(invalid("variable".to_string(), variable, &path));
            }
            if let Some(term) = terms.iter().find(|t| !is_valid_name(t)) {
                let path = [field(section), key(variable), field("terms"), key(term)];
                let kind = std::format!("term of `{variable}`");
                return Err(invalid(kind, term, &path));
            }
            let mut seen = HashMap::new();
            for term in &terms {
                if seen.insert(*term, ()).is_some() {
                    let path = [field(section), key(variable), field("terms"), key(term)];
                    let places = self.locator().all(&path);
                    return Err(self.duplicate(
                        &places,
                        std::format!("a term of `{variable}`"),
                        term,
                    ));
                }
            }
        }
        Ok(())
    }
}
