//! One evaluation laid open: every input term's degree, every rule's firing strength and
//! every output's aggregated fuzzy set.

use alloc::string::{String, ToString};
use alloc::vec::Vec;

use crate::{Engine, EvalError};

/// The degree of one input term.
#[derive(Debug, Clone, PartialEq)]
pub struct TermDegree {
    /// The input variable.
    pub variable: String,
    /// The term.
    pub term: String,
    /// Its membership degree at the input value.
    pub degree: f64,
}

/// One rule's firing strength.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleFiring {
    /// Index of the rule (0-based, in rule order).
    pub index: usize,
    /// The rule as text.
    pub text: String,
    /// Antecedent degree × weight.
    pub strength: f64,
}

/// One output's aggregated set and crisp value.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputExplanation {
    /// The output variable.
    pub variable: String,
    /// The crisp value, or `None` when the output has no value (no rule fired, no fallback).
    pub value: Option<f64>,
    /// The grid the set is sampled on (empty when no rule fired).
    pub xs: Vec<f64>,
    /// The aggregated set on `xs` (empty when no rule fired).
    pub samples: Vec<f64>,
}

/// The result of [`Engine::explain`].
#[derive(Debug, Clone, PartialEq)]
pub struct Explanation {
    /// The input values as given.
    pub inputs: Vec<f64>,
    /// Every input term's degree, inputs and terms in order.
    pub terms: Vec<TermDegree>,
    /// Every rule's firing strength, in rule order.
    pub rules: Vec<RuleFiring>,
    /// Every output, in order.
    pub outputs: Vec<OutputExplanation>,
}

impl Engine {
    /// Evaluates once and reports the inner numbers, read from the [`Scratch`](crate::Scratch)
    /// accessors: [`degrees`](crate::Scratch::degrees),
    /// [`firing_strengths`](crate::Scratch::firing_strengths) and
    /// [`aggregate`](crate::Scratch::aggregate).
    ///
    /// An output with no value is not an error here: its `value` is `None`.
    ///
    /// # Errors
    ///
    /// [`EvalError::Arity`], [`EvalError::NotANumber`] or [`EvalError::OutOfRange`] for
    /// inputs that cannot be evaluated.
    ///
    /// # Examples
    ///
    /// ```
    /// use fuzzy::Engine;
    /// # fn main() -> Result<(), Box<dyn std::error::Error>> {
    /// let engine = Engine::load(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/paper_pd.ron"))?;
    /// let x = engine.explain(&[0.0, 0.0])?;
    /// let ze = x.terms.iter().find(|t| t.variable == "e" && t.term == "Z").map(|t| t.degree);
    /// assert_eq!(ze, Some(1.0));
    /// assert_eq!(x.rules.len(), 25);
    /// assert_eq!(x.outputs[0].value, Some(0.0));
    /// # Ok(()) }
    /// ```
    pub fn explain(&self, inputs: &[f64]) -> Result<Explanation, EvalError> {
        let mut scratch = self.scratch();
        let mut out = alloc::vec![f64::NAN; self.outputs().len()];
        match self.evaluate_into(inputs, &mut scratch, &mut out) {
            Ok(()) | Err(EvalError::NoRuleFired { .. } | EvalError::NotFinite { .. }) => {}
            Err(e) => return Err(e),
        }
        let mut degrees = scratch.degrees().iter();
        let terms = self
            .inputs()
            .iter()
            .flat_map(|v| v.terms.iter().map(move |t| (v, t)))
            .map(|(v, t)| TermDegree {
                variable: v.name.clone(),
                term: t.name().to_string(),
                degree: degrees.next().copied().unwrap_or(0.0),
            })
            .collect();
        let rules = self
            .rules()
            .iter()
            .zip(scratch.firing_strengths())
            .enumerate()
            .map(|(index, (r, &strength))| RuleFiring {
                index,
                text: r.to_string(),
                strength,
            })
            .collect();
        let outputs = self
            .outputs()
            .iter()
            .enumerate()
            .map(|(o, v)| {
                let samples = scratch.aggregate(o).to_vec();
                let xs = match self.grid(o) {
                    Some(g) if !samples.is_empty() => g.iter().collect(),
                    _ => Vec::new(),
                };
                OutputExplanation {
                    variable: v.name.clone(),
                    value: out.get(o).copied().filter(|x| !x.is_nan()),
                    xs,
                    samples,
                }
            })
            .collect();
        Ok(Explanation {
            inputs: inputs.to_vec(),
            terms,
            rules,
            outputs,
        })
    }
}

#[cfg(test)]
mod tests {
    use alloc::vec::Vec;

    use crate::term::Triangle;
    use crate::{Engine, EvalError, Fallback, InputVariable, OutputVariable};

    fn gap_engine(fallback: Fallback) -> Engine {
        Engine::builder()
            .input(
                InputVariable::new("x", 0.0, 1.0)
                    .term("LOW", Triangle::new(0.0, 0.0, 0.4).unwrap())
                    .term("HIGH", Triangle::new(0.5, 1.0, 1.0).unwrap()),
            )
            .output(
                OutputVariable::new("y", 0.0, 1.0)
                    .term("A", Triangle::new(0.0, 0.25, 0.5).unwrap())
                    .term("B", Triangle::new(0.5, 0.75, 1.0).unwrap())
                    .fallback(fallback),
            )
            .rule("if x is LOW then y is A")
            .rule("if x is HIGH then y is B with 0.5")
            .build()
            .unwrap()
    }

    #[test]
    fn degrees_strengths_and_the_aggregated_set() {
        let e = gap_engine(Fallback::Error);
        let x = e.explain(&[0.75]).unwrap();
        let d: Vec<_> = x
            .terms
            .iter()
            .map(|t| (t.term.as_str(), t.degree))
            .collect();
        assert_eq!(d, [("LOW", 0.0), ("HIGH", 0.5)]);
        let s: Vec<_> = x.rules.iter().map(|r| r.strength).collect();
        assert_eq!(s, [0.0, 0.25]);
        assert_eq!(x.rules[1].text, "if x is HIGH then y is B with 0.5");
        let out = &x.outputs[0];
        assert_eq!(out.xs.len(), out.samples.len());
        assert_eq!(out.xs.len(), 1001);
        let height = out.samples.iter().fold(0.0f64, |m, &v| m.max(v));
        assert_eq!(height, 0.25);
        assert_eq!(out.value, Some(e.evaluate(&[0.75]).unwrap()[0]));
    }

    #[test]
    fn no_value_is_none_and_bad_inputs_are_errors() {
        let x = gap_engine(Fallback::Error).explain(&[0.45]).unwrap();
        assert_eq!(x.outputs[0].value, None);
        assert!(x.outputs[0].samples.is_empty() && x.outputs[0].xs.is_empty());
        let v = gap_engine(Fallback::Value(0.5)).explain(&[0.45]).unwrap();
        assert_eq!(v.outputs[0].value, Some(0.5));
        let e = gap_engine(Fallback::Error);
        assert!(matches!(
            e.explain(&[f64::NAN]),
            Err(EvalError::NotANumber { .. })
        ));
        assert!(matches!(
            e.explain(&[0.1, 0.2]),
            Err(EvalError::Arity { .. })
        ));
    }
}
