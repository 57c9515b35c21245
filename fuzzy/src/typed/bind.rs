//! Binding Rust types to an engine, and typed evaluation.

use alloc::string::String;
use alloc::vec::Vec;
use core::borrow::Borrow;
use core::fmt;
use core::marker::PhantomData;

use super::VariableSet;
use crate::suggest::{Names, Suggestion, suggest};
use crate::{Engine, EvalError, Scratch};

/// Rust types that do not match an engine: the first mismatch found, checking inputs, then
/// outputs, then the terms of each variable tagged with a [`TermSet`](super::TermSet).
///
/// `kind` is `input` or `output`; `rust_type` is the [`VariableSet`] type's path.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum BindError {
    /// The Rust type has a variable that the engine does not have.
    #[error(
        "{kind} variable `{name}` of `{rust_type}` is not in the engine{suggestion}; the engine's {kind} variables: {known}"
    )]
    UnknownVariable {
        /// `input` or `output`.
        kind: &'static str,
        /// The variable's name on the Rust side.
        name: &'static str,
        /// The [`VariableSet`] type.
        rust_type: &'static str,
        /// The closest engine variable, if one is close.
        suggestion: Suggestion,
        /// The engine's variables of that kind.
        known: Names,
    },
    /// The engine has a variable that the Rust type lacks.
    #[error("the engine's {kind} variable `{name}` is missing from `{rust_type}`")]
    MissingVariable {
        /// `input` or `output`.
        kind: &'static str,
        /// The engine variable.
        name: String,
        /// The [`VariableSet`] type.
        rust_type: &'static str,
    },
    /// The Rust type names a variable twice (a hand-written [`VariableSet`]).
    #[error("{kind} variable `{name}` appears twice in `{rust_type}`")]
    DuplicateVariable {
        /// `input` or `output`.
        kind: &'static str,
        /// The repeated name.
        name: &'static str,
        /// The [`VariableSet`] type.
        rust_type: &'static str,
    },
    /// A variable's term set has a term that the engine's variable does not have.
    #[error(
        "{kind} variable `{variable}` of `{rust_type}`: term `{term}` is not in the engine{suggestion}; the engine's terms: {known}"
    )]
    UnknownTerm {
        /// `input` or `output`.
        kind: &'static str,
        /// The variable.
        variable: &'static str,
        /// The term's name on the Rust side.
        term: &'static str,
        /// The [`VariableSet`] type.
        rust_type: &'static str,
        /// The closest engine term, if one is close.
        suggestion: Suggestion,
        /// The engine variable's terms.
        known: Names,
    },
    /// The engine's variable has a term that the Rust term set lacks.
    #[error(
        "{kind} variable `{variable}` of `{rust_type}`: the engine's term `{term}` is missing from its term set"
    )]
    MissingTerm {
        /// `input` or `output`.
        kind: &'static str,
        /// The variable.
        variable: &'static str,
        /// The engine term.
        term: String,
        /// The [`VariableSet`] type.
        rust_type: &'static str,
    },
}

/// Maps the Rust variables of `V` to engine variables; `engine_names[j]` and `engine_terms[j]`
/// describe engine variable `j`. Returns `field[j]`: the Rust field of engine variable `j`.
fn bind_set<'a, V: VariableSet>(
    kind: &'static str,
    engine_names: &[&'a str],
    engine_terms: impl Fn(usize) -> Vec<&'a str>,
) -> Result<Vec<usize>, BindError> {
    let rust_type = core::any::type_name::<V>();
    let owned = |names: &[&str]| Names(names.iter().map(|&n| String::from(n)).collect());
    for (k, &name) in V::NAMES.iter().enumerate() {
        if V::NAMES[..k].contains(&name) {
            return Err(BindError::DuplicateVariable {
                kind,
                name,
                rust_type,
            });
        }
        if !engine_names.contains(&name) {
            return Err(BindError::UnknownVariable {
                kind,
                name,
                rust_type,
                suggestion: suggest(name, engine_names.iter().copied()),
                known: owned(engine_names),
            });
        }
    }
    let mut field = Vec::with_capacity(engine_names.len());
    for &name in engine_names {
        match V::NAMES.iter().position(|&n| n == name) {
            Some(k) => field.push(k),
            None => {
                return Err(BindError::MissingVariable {
                    kind,
                    name: name.into(),
                    rust_type,
                });
            }
        }
    }
    for (j, &k) in field.iter().enumerate() {
        let Some(Some(rust_terms)) = V::TERMS.get(k) else {
            continue;
        };
        let Some(&variable) = V::NAMES.get(k) else {
            continue;
        };
        let known = engine_terms(j);
        for &term in *rust_terms {
            if !known.contains(&term) {
                return Err(BindError::UnknownTerm {
                    kind,
                    variable,
                    term,
                    rust_type,
                    suggestion: suggest(term, known.iter().copied()),
                    known: owned(&known),
                });
            }
        }
        if let Some(&term) = known.iter().find(|t| !rust_terms.contains(t)) {
            return Err(BindError::MissingTerm {
                kind,
                variable,
                term: term.into(),
                rust_type,
            });
        }
    }
    Ok(field)
}

/// An engine bound to Rust input and output types: evaluates `&In` to `Out`.
///
/// Made by [`Engine::typed`] (borrowing), [`Engine::into_typed`] (owning) or
/// [`TypedEngine::new`] with any `E: Borrow<Engine>` (such as `Arc<Engine>`). Binding
/// checks every name once and keeps the index permutation between the Rust field order and
/// the engine's variable order, so evaluation only copies values.
pub struct TypedEngine<In, Out, E = Engine> {
    engine: E,
    /// `inputs[j]`: the `In` field of engine input `j`.
    inputs: Vec<usize>,
    /// `outputs[k]`: the engine output of `Out` field `k`.
    outputs: Vec<usize>,
    types: PhantomData<fn(&In) -> Out>,
}

/// Working memory for [`TypedEngine::evaluate_with`]: the engine's [`Scratch`] and the
/// input and output slices in engine order.
///
/// Make one with [`TypedEngine::scratch`] and reuse it; evaluation then allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct TypedScratch {
    scratch: Scratch,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
}

impl TypedScratch {
    /// The engine's scratch, to inspect the last evaluation (firing strengths, aggregates).
    #[must_use]
    pub fn inner(&self) -> &Scratch {
        &self.scratch
    }

    /// The last inputs and outputs, in engine order.
    #[must_use]
    pub fn values(&self) -> (&[f64], &[f64]) {
        (&self.inputs, &self.outputs)
    }
}

fn fit(v: &mut Vec<f64>, len: usize) {
    if v.len() != len {
        v.clear();
        v.resize(len, 0.0);
    }
}

impl<In: VariableSet, Out: VariableSet, E: Borrow<Engine>> TypedEngine<In, Out, E> {
    /// Binds `In` to the engine's inputs and `Out` to its outputs.
    ///
    /// # Errors
    ///
    /// [`BindError`] for the first variable or term name that one side has and the other
    /// lacks (inputs, then outputs, then terms of the fields tagged `#[fuzzy(terms = …)]`).
    pub fn new(engine: E) -> Result<Self, BindError> {
        let e = engine.borrow();
        let in_names: Vec<&str> = e.inputs().iter().map(|v| v.name.as_str()).collect();
        let out_names: Vec<&str> = e.outputs().iter().map(|v| v.name.as_str()).collect();
        let in_terms = |j: usize| {
            e.inputs()
                .get(j)
                .map(|v| v.terms().iter().map(|t| t.name()).collect())
                .unwrap_or_default()
        };
        let out_terms = |j: usize| {
            e.outputs()
                .get(j)
                .map(|v| v.terms().iter().map(|t| t.name()).collect())
                .unwrap_or_default()
        };
        let inputs = bind_set::<In>("input", &in_names, in_terms)?;
        let field_of_output = bind_set::<Out>("output", &out_names, out_terms)?;
        // Invert: the engine output of each `Out` field.
        let mut outputs = alloc::vec![0; field_of_output.len()];
        for (j, &k) in field_of_output.iter().enumerate() {
            if let Some(slot) = outputs.get_mut(k) {
                *slot = j;
            }
        }
        Ok(Self {
            engine,
            inputs,
            outputs,
            types: PhantomData,
        })
    }

    /// The engine.
    #[must_use]
    pub fn engine(&self) -> &Engine {
        self.engine.borrow()
    }

    /// The engine, unbound.
    #[must_use]
    pub fn into_inner(self) -> E {
        self.engine
    }

    /// A scratch sized for this engine.
    #[must_use]
    pub fn scratch(&self) -> TypedScratch {
        TypedScratch {
            scratch: self.engine().scratch(),
            inputs: alloc::vec![0.0; self.inputs.len()],
            outputs: alloc::vec![0.0; self.outputs.len()],
        }
    }

    /// Evaluates the engine on `input`, with no heap allocation once `scratch` is sized
    /// ([`scratch`](Self::scratch) makes a sized one; a default one is sized on first use).
    ///
    /// # Errors
    ///
    /// As [`Engine::evaluate_into`]: NaN or rejected inputs, an output for which no rule
    /// fired and whose fallback is an error.
    pub fn evaluate_with(&self, input: &In, scratch: &mut TypedScratch) -> Result<Out, EvalError> {
        fit(&mut scratch.inputs, self.inputs.len());
        fit(&mut scratch.outputs, self.outputs.len());
        for (slot, &field) in scratch.inputs.iter_mut().zip(&self.inputs) {
            *slot = input.get(field).unwrap_or(f64::NAN);
        }
        self.engine()
            .evaluate_into(&scratch.inputs, &mut scratch.scratch, &mut scratch.outputs)?;
        let values = &scratch.outputs;
        Ok(Out::from_fn(|k| {
            self.outputs
                .get(k)
                .and_then(|&j| values.get(j))
                .copied()
                .unwrap_or(f64::NAN)
        }))
    }

    /// Evaluates the engine on `input` with a fresh scratch (allocates; in a loop, prefer
    /// [`evaluate_with`](Self::evaluate_with)).
    ///
    /// # Errors
    ///
    /// As [`evaluate_with`](Self::evaluate_with).
    pub fn evaluate(&self, input: &In) -> Result<Out, EvalError> {
        self.evaluate_with(input, &mut self.scratch())
    }
}

impl<In, Out, E: Clone> Clone for TypedEngine<In, Out, E> {
    fn clone(&self) -> Self {
        Self {
            engine: self.engine.clone(),
            inputs: self.inputs.clone(),
            outputs: self.outputs.clone(),
            types: PhantomData,
        }
    }
}

impl<In, Out, E: Borrow<Engine>> fmt::Debug for TypedEngine<In, Out, E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("TypedEngine")
            .field("engine", &self.engine.borrow().name())
            .field("inputs", &core::any::type_name::<In>())
            .field("outputs", &core::any::type_name::<Out>())
            .field("input_fields", &self.inputs)
            .field("output_indices", &self.outputs)
            .finish()
    }
}

impl Engine {
    /// Binds Rust input and output types to this engine (borrowing it).
    ///
    /// See [`TypedEngine`] and the [`typed`](crate::typed) module for an example.
    ///
    /// # Errors
    ///
    /// [`BindError`] naming the variable or term that is missing or extra.
    pub fn typed<In: VariableSet, Out: VariableSet>(
        &self,
    ) -> Result<TypedEngine<In, Out, &Engine>, BindError> {
        TypedEngine::new(self)
    }

    /// Binds Rust input and output types to this engine (taking it).
    ///
    /// # Errors
    ///
    /// As [`typed`](Self::typed).
    pub fn into_typed<In: VariableSet, Out: VariableSet>(
        self,
    ) -> Result<TypedEngine<In, Out>, BindError> {
        TypedEngine::new(self)
    }
}
