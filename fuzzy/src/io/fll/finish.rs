//! The parts of the `.fll` reader outside its line loop: terms, norm names, rule checks, and
//! what only the whole file decides (policies, fallbacks, grids, operators).

use std::format;
use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

use super::super::text::{Index, Pos, at, column, number, syntax};
use super::super::{LoadError, Within};
use super::read::{Block, Output, TS_TERMS, WeightedType, unknown, unsupported};
use super::{FllOptions, UnlockedInputs};
use crate::defuzz::Sampling;
use crate::norm::{SNormKind, TNormKind};
use crate::rule::{Antecedent, RuleBase};
use crate::term::{Formula, FormulaShape, Function, ShapeInfo, Term};
use crate::{EngineSpec, Fallback, InputVariable, OutOfRange, SpecError};

pub(super) fn norm_error(
    path: Option<&Path>,
    pos: Pos,
    kind: &str,
    found: &str,
    within: &str,
) -> LoadError {
    let names: Vec<String> = if kind == "T-norm" {
        TNormKind::ALL.iter().map(|k| format!("{k:?}")).collect()
    } else {
        SNormKind::ALL.iter().map(|k| format!("{k:?}")).collect()
    };
    let mut known: Vec<&str> = names.iter().map(String::as_str).collect();
    known.push("none");
    unknown(path, pos, kind, found, within, &known)
}

/// `name Type p1 p2 … [height]`. In an output (`inputs` = the engine's inputs), `Constant
/// v` is read as a Takagi–Sugeno constant (turned back into a flat degree by [`finish`] if
/// the output is not weighted), `Linear c1 … cn [k]` as a linear function (fuzzylite:
/// one coefficient per input, then an optional constant, default 0) and `Function text`
/// as a [`Formula`](crate::term::Formula) over the inputs, with the place of its text
/// (`finish` checks its names, or makes it a membership function of `x` if the output is
/// not weighted). In an input, `Function text` is a [`FormulaShape`] of `x`.
pub(super) fn term(
    path: Option<&Path>,
    raw: &str,
    value: &str,
    vpos: Pos,
    within: &str,
    item: &str,
    inputs: Option<&[InputVariable]>,
) -> Result<(Term, Option<Pos>), LoadError> {
    let mut t = value.split_whitespace();
    if let (Some(name), Some(kind @ "Function")) = (t.next(), t.next()) {
        let kpos = (vpos.0, column(raw, kind));
        let (f, place) = formula(path, raw, value, kind, kpos, within, name)?;
        if inputs.is_some() {
            // Whether the output is weighted is known at the end of the file (`finish`).
            return Ok((Term::function(name, f), Some(place)));
        }
        let variable = within.split_once(": ").map_or("", |(_, v)| v);
        return FormulaShape::new(f.source())
            .map(|s| (Term::new(name, s), None))
            .map_err(|e| shape_at(path, place, variable, name, e));
    }
    numeric_term(path, raw, value, vpos, within, item, inputs).map(|t| (t, None))
}

/// [`term`] for every type but `Function`.
fn numeric_term(
    path: Option<&Path>,
    raw: &str,
    value: &str,
    vpos: Pos,
    within: &str,
    item: &str,
    inputs: Option<&[InputVariable]>,
) -> Result<Term, LoadError> {
    let mut t = value.split_whitespace();
    let (Some(name), Some(kind)) = (t.next(), t.next()) else {
        return Err(syntax(
            path,
            vpos,
            "`term`: expected `name Type parameters…`",
            within,
        ));
    };
    let kpos = (vpos.0, column(raw, kind));
    // Checked before the parameters: a `Function` holds an expression, not numbers.
    if TS_TERMS.contains(&kind) {
        return Err(unsupported(
            path,
            kpos,
            format!("term `{name}` of {}", item.trim_start_matches("the ")),
            format!("the `{kind}` term"),
        ));
    }
    let mut values = Vec::new();
    for p in t {
        values.push(number(p).ok_or_else(|| {
            syntax(
                path,
                (vpos.0, column(raw, p)),
                format!("term `{name}`: expected a number, found `{p}`"),
                within,
            )
        })?);
    }
    let variable = within.split_once(": ").map_or("", |(_, v)| v).to_string();
    let spec_error = |error| LoadError::Spec {
        at: at(path, kpos),
        error,
    };
    let shape_error = |error| {
        spec_error(SpecError::Shape {
            variable: variable.clone(),
            term: name.to_string(),
            error,
        })
    };
    match (kind, inputs.map(<[_]>::len)) {
        ("Constant", Some(_)) if values.len() == 1 => {
            return Function::constant(values[0])
                .map(|f| Term::function(name, f))
                .map_err(shape_error);
        }
        ("Linear", Some(n)) => {
            let (coefficients, constant) = match values.len() {
                k if k == n => (&values[..], 0.0),
                k if k == n + 1 => (&values[..n], values[n]),
                got => {
                    return Err(spec_error(SpecError::Coefficients {
                        variable: variable.clone(),
                        term: name.to_string(),
                        expected: n,
                        got,
                    }));
                }
            };
            return Function::linear(coefficients, constant)
                .map(|f| Term::function(name, f))
                .map_err(shape_error);
        }
        ("Linear", None) => {
            return Err(unsupported(
                path,
                kpos,
                format!("term `{name}` of {}", item.trim_start_matches("the ")),
                "a `Linear` term in an input",
            ));
        }
        _ => {}
    }
    let Some((info, foreign)) = ShapeInfo::find_fuzzylite(kind) else {
        let mut known: Vec<&str> = ShapeInfo::all()
            .iter()
            .flat_map(|s| s.fuzzylite().iter().map(|f| f.name()))
            .collect();
        known.extend_from_slice(&["Linear", "Function"]);
        known.extend_from_slice(TS_TERMS);
        return Err(unknown(path, kpos, "fuzzylite term", kind, within, &known));
    };
    info.build_foreign(foreign, &values)
        .map(|s| Term::new(name, s))
        .map_err(shape_error)
}

/// `Function text` (the rest of the line after `kind`, a subslice of `value`), parsed,
/// with the place of its first character; a parse error at its column in the line.
fn formula(
    path: Option<&Path>,
    raw: &str,
    value: &str,
    kind: &str,
    kpos: Pos,
    within: &str,
    term: &str,
) -> Result<(Formula, Pos), LoadError> {
    let start = (kind.as_ptr() as usize).wrapping_sub(value.as_ptr() as usize) + kind.len();
    let text = value.get(start..).unwrap_or("").trim();
    let place = (kpos.0, column(raw, text));
    let variable = within.split_once(": ").map_or("", |(_, v)| v);
    let f = Formula::new(text).map_err(|error| shape_at(path, place, variable, term, error))?;
    Ok((f, place))
}

/// A formula's [`ShapeError`] placed at its column, counted from the text's `place`.
fn shape_at(
    path: Option<&Path>,
    place: Pos,
    variable: &str,
    term: &str,
    error: crate::ShapeError,
) -> LoadError {
    let c = match error {
        crate::ShapeError::Formula { column, .. } => column,
        _ => 1,
    };
    LoadError::Spec {
        at: at(path, (place.0, place.1 + c - 1)),
        error: SpecError::Shape {
            variable: variable.to_string(),
            term: term.to_string(),
            error,
        },
    }
}

/// A Takagi–Sugeno formula's names checked against the engine's `inputs`; the first
/// unknown one is an error at its column, counted from the text's `place`.
fn bind_check(
    path: Option<&Path>,
    place: Pos,
    f: &Formula,
    variable: &str,
    term: &str,
    inputs: &[InputVariable],
) -> Result<(), LoadError> {
    let names: Vec<&str> = inputs.iter().map(|v| v.name.as_str()).collect();
    match f.bind(&names) {
        Ok(_) => Ok(()),
        Err((name, c)) => Err(LoadError::Spec {
            at: at(path, (place.0, place.1 + c - 1)),
            error: SpecError::FormulaName {
                variable: variable.to_string(),
                term: term.to_string(),
                name: name.to_string(),
                column: c,
                suggestion: crate::suggest::suggest(name, names.iter().copied()),
                known: crate::suggest::Names(names.iter().map(|n| (*n).to_string()).collect()),
            },
        }),
    }
}

/// Whether an antecedent uses `and` and `or`.
fn connectives(a: &Antecedent) -> (bool, bool) {
    match a {
        Antecedent::Is(_) => (false, false),
        Antecedent::Not(a) => connectives(a),
        Antecedent::And(l, r) | Antecedent::Or(l, r) => {
            let (l, r) = (connectives(l), connectives(r));
            let here = matches!(a, Antecedent::And(..));
            (l.0 || r.0 || here, l.1 || r.1 || !here)
        }
    }
}

/// A weighted output (`WeightedAverage`/`WeightedSum`): its grouping by version, and its
/// terms checked against the written type.
fn weighted(
    v: &mut crate::OutputVariable,
    kind: WeightedType,
    pos: Pos,
    options: FllOptions,
    path: Option<&Path>,
) -> Result<(), LoadError> {
    use crate::defuzz::{DefuzzifierKind as K, Grouping, WeightedAverage, WeightedSum};
    // fuzzylite 6 weighs each rule; fuzzylite 7 and pyfuzzylite 8 group a term's rules.
    let grouping = match options.version {
        super::FuzzyliteVersion::V6 => Grouping::Rules,
        super::FuzzyliteVersion::Current => Grouping::Terms,
    };
    v.defuzzifier = match v.defuzzifier {
        K::WeightedSum(_) => WeightedSum { grouping }.into(),
        _ => WeightedAverage { grouping }.into(),
    };
    let functions = v.terms.iter().filter(|t| t.as_function().is_some()).count();
    let item = || format!("output `{}`", v.name);
    let feature = match kind {
        WeightedType::TakagiSugeno if functions < v.terms.len() => {
            "the `TakagiSugeno` type on membership-function terms (fuzzylite takes μ(w) as the value)"
        }
        WeightedType::Tsukamoto if functions > 0 => {
            "the `Tsukamoto` type on `Constant` or `Linear` terms"
        }
        WeightedType::Automatic if functions > 0 && functions < v.terms.len() => {
            "Takagi–Sugeno and Tsukamoto terms in one output (fuzzylite infers one type)"
        }
        _ => return Ok(()),
    };
    Err(unsupported(path, pos, item(), feature))
}

/// Applies what only the whole file decides: policies, fallbacks, grids and operators.
#[allow(clippy::too_many_arguments)]
pub(super) fn finish(
    spec: &mut EngineSpec,
    index: &Index,
    path: Option<&Path>,
    options: FllOptions,
    outputs: &[Output],
    locks: &[(bool, Pos)],
    ranges: &[bool],
    blocks: Vec<Block>,
) -> Result<(), LoadError> {
    for ((name, pos), has) in index.variables.iter().zip(ranges) {
        if !has {
            return Err(LoadError::MissingField {
                at: at(path, *pos),
                field: "range".into(),
                within: Within(format!("variable {name}")),
            });
        }
    }
    for (v, (lock, _)) in spec.inputs.iter_mut().zip(locks) {
        v.out_of_range = match (lock, options.unlocked_inputs) {
            (true, _) => OutOfRange::Clamp,
            (false, UnlockedInputs::Reject) => OutOfRange::Reject,
            (false, _) => OutOfRange::Raw,
        };
    }
    let profile = options.version.profile();
    for (v, o) in spec.outputs.iter_mut().zip(outputs) {
        let here = index
            .variables
            .iter()
            .find(|(n, _)| *n == v.name)
            .map_or((1, 1), |(_, p)| *p);
        let missing = |field: &str| LoadError::MissingField {
            at: at(path, here),
            field: field.into(),
            within: Within(format!("OutputVariable: {}", v.name)),
        };
        let (method, resolution) = o.method.ok_or_else(|| missing("defuzzifier"))?;
        v.defuzzifier = profile.defuzzifier(method);
        if let Some((kind, pos)) = o.weighted_type {
            for (term, place) in &o.formulas {
                if let Some(Function::Formula(f)) = v
                    .terms
                    .iter()
                    .find(|t| t.name() == term)
                    .and_then(Term::as_function)
                {
                    bind_check(path, *place, f, &v.name, term, &spec.inputs)?;
                }
            }
            weighted(v, kind, pos, options, path)?;
            // Without an aggregation the weights of a repeated term add up (fuzzylite 7,
            // pyfuzzylite 8; fuzzylite 6 ignores the aggregation and weighs each rule).
            v.aggregation = o.aggregation.flatten().unwrap_or(SNormKind::UnboundedSum);
        } else {
            v.aggregation = match o.aggregation {
                None => return Err(missing("aggregation")),
                Some(Some(k)) => k,
                Some(None) => {
                    return Err(unsupported(
                        path,
                        o.aggregation_pos,
                        format!("output `{}`", v.name),
                        "`aggregation: none` on an output that is not weighted (only WeightedAverage and WeightedSum outputs go without)",
                    ));
                }
            };
            // `Constant v` was read as a Takagi–Sugeno constant: here it is a flat degree,
            // and a `Function` is a membership function of `x`.
            for t in &mut v.terms {
                if let Some(Function::Formula(f)) = t.as_function() {
                    let place = o
                        .formulas
                        .iter()
                        .find(|(n, _)| n == t.name())
                        .map_or(here, |(_, p)| *p);
                    let shape = FormulaShape::new(f.source())
                        .map_err(|e| shape_at(path, place, &v.name, t.name(), e))?;
                    *t = Term::new(t.name(), shape);
                    continue;
                }
                if let Some(Function::Constant(c)) = t.as_function() {
                    let shape = crate::term::Constant::new(*c).map_err(|error| {
                        index.locate(
                            path,
                            SpecError::Shape {
                                variable: v.name.clone(),
                                term: t.name().to_string(),
                                error,
                            },
                        )
                    })?;
                    *t = Term::new(t.name(), shape);
                }
            }
        }
        v.sampling = Sampling {
            points: resolution.unwrap_or(options.version.default_resolution()),
            ..profile.sampling()
        };
        // fuzzylite clamps whatever value an output takes into a locked range, the default
        // too: a default outside the range of a `lock-range: true` output is that end.
        let default = if v.lock_range {
            v.range.clamp(o.default)
        } else {
            o.default
        };
        v.fallback = match (default.is_nan(), o.lock_previous) {
            (true, false) => Fallback::Error,
            (true, true) => Fallback::Hold,
            (false, false) => Fallback::Value(default),
            (false, true) => Fallback::HoldOr(default),
        };
    }
    let mamdani = spec
        .outputs
        .iter()
        .any(|v| v.defuzzifier.weighted().is_none());
    let mut compiled = Vec::with_capacity(blocks.len().max(1));
    for b in blocks {
        let mut block = block_of(b, path, mamdani)?;
        block.min_strength = options.min_strength();
        compiled.push(block);
    }
    let mut compiled = compiled.into_iter();
    spec.rules = compiled.next().unwrap_or_default();
    spec.blocks = compiled.collect();
    Ok(())
}

/// A block's operators, checked against what its rules use (`none` only where no rule needs
/// the operator).
fn block_of(b: Block, path: Option<&Path>, mamdani: bool) -> Result<RuleBase, LoadError> {
    let (mut and, mut or) = (false, false);
    for r in &b.rules {
        let (a, o) = connectives(&r.antecedent);
        and |= a;
        or |= o;
    }
    let within = format!("RuleBlock: {}", b.name);
    let none = |pos: Pos, what: &str| {
        syntax(
            path,
            pos,
            format!("`{what}: none`, but a rule needs it"),
            &within,
        )
    };
    if and && b.conjunction.is_none() {
        return Err(none(b.pos[0], "conjunction"));
    }
    if or && b.disjunction.is_none() {
        return Err(none(b.pos[1], "disjunction"));
    }
    // Weighted (Takagi–Sugeno, Tsukamoto) outputs need no implication.
    if mamdani && !b.rules.is_empty() && b.implication.is_none() {
        return Err(none(b.pos[2], "implication"));
    }
    Ok(RuleBase {
        name: b.name,
        enabled: b.enabled,
        activation: b.activation,
        conjunction: b.conjunction.unwrap_or_default(),
        disjunction: b.disjunction.unwrap_or_default(),
        implication: b.implication.unwrap_or_default(),
        min_strength: 0.0,
        rules: b.rules,
    })
}
