//! `.fll` text → [`EngineSpec`], with fuzzylite's semantics: cell-midpoint sampling at the
//! written resolution (or the version's default), the fuzzylite profile's defuzzifiers,
//! `default`/`lock-previous` as the output's fallback, `lock-range` as the input's policy.

use std::format;
use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

use super::super::text::{Index, Pos, at, column, find_snorm, find_tnorm, number, syntax};
use super::super::{LoadError, Within};
use super::FllOptions;
use super::activation::activation;
use super::finish::{finish, norm_error, term};
use crate::defuzz::{Method, Profile};
use crate::norm::{SNormKind, TNormKind};
use crate::rule::Activation;
use crate::rule::parse_rule;
use crate::suggest::{Names, suggest};
use crate::{EngineSpec, Fallback, InputVariable, OutOfRange, OutputVariable, Universe};

/// Integral defuzzifiers by the crate's (= fuzzylite's) names.
pub(super) const METHODS: [Method; 5] = [
    Method::Centroid,
    Method::Bisector,
    Method::MeanOfMaximum,
    Method::SmallestOfMaximum,
    Method::LargestOfMaximum,
];

/// fuzzylite names the crate cannot represent yet.
const TS_DEFUZZIFIERS: &[&str] = &["WeightedAverageCustom", "WeightedSumCustom"];
/// fuzzylite terms the crate cannot represent yet (none since `Function`, `Arc` and
/// `SemiEllipse`; kept for the next one).
pub(super) const TS_TERMS: &[&str] = &[];

const ENGINE_KEYS: &[&str] = &[
    "Engine",
    "description",
    "InputVariable",
    "OutputVariable",
    "RuleBlock",
];
const INPUT_KEYS: &[&str] = &["description", "enabled", "range", "lock-range", "term"];
const OUTPUT_KEYS: &[&str] = &[
    "description",
    "enabled",
    "range",
    "lock-range",
    "aggregation",
    "defuzzifier",
    "default",
    "lock-previous",
    "term",
];
const BLOCK_KEYS: &[&str] = &[
    "description",
    "enabled",
    "conjunction",
    "disjunction",
    "implication",
    "activation",
    "rule",
];

#[derive(Clone, Copy, PartialEq)]
enum Section {
    Engine,
    Input,
    Output,
    Block,
}

/// An output's fields until the end of the file.
pub(super) struct Output {
    pub(super) method: Option<(Method, Option<usize>)>,
    /// A weighted defuzzifier's type (`TakagiSugeno`, `Tsukamoto`, `Automatic`) and where.
    pub(super) weighted_type: Option<(WeightedType, Pos)>,
    pub(super) default: f64,
    pub(super) default_pos: Pos,
    pub(super) lock_previous: bool,
    /// `Some(None)` is `aggregation: none`.
    pub(super) aggregation: Option<Option<SNormKind>>,
    pub(super) aggregation_pos: Pos,
    /// Each `Function` term's name and the place of its text.
    pub(super) formulas: Vec<(String, Pos)>,
}

/// The type of fuzzylite's weighted defuzzifiers.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum WeightedType {
    Automatic,
    TakagiSugeno,
    Tsukamoto,
}

/// fuzzylite's weighted defuzzifiers, by name.
const WEIGHTED: [(&str, Method); 2] = [
    ("WeightedAverage", Method::WeightedAverage),
    ("WeightedSum", Method::WeightedSum),
];

pub(super) struct Block {
    pub(super) name: String,
    pub(super) enabled: bool,
    pub(super) activation: Activation,
    pub(super) conjunction: Option<TNormKind>,
    pub(super) disjunction: Option<SNormKind>,
    pub(super) implication: Option<TNormKind>,
    pub(super) pos: [Pos; 3],
    pub(super) rules: Vec<crate::rule::Rule>,
}

fn bool_of(
    path: Option<&Path>,
    pos: Pos,
    key: &str,
    v: &str,
    within: &str,
) -> Result<bool, LoadError> {
    match v {
        "true" => Ok(true),
        "false" => Ok(false),
        _ => Err(syntax(
            path,
            pos,
            format!("`{key}`: expected `true` or `false`, found `{v}`"),
            within,
        )),
    }
}

pub(super) fn unknown(
    path: Option<&Path>,
    pos: Pos,
    kind: &str,
    found: &str,
    within: &str,
    known: &[&str],
) -> LoadError {
    LoadError::UnknownVariant {
        at: at(path, pos),
        kind: kind.into(),
        found: found.to_string(),
        within: Within(within.to_string()),
        suggestion: suggest(found, known.iter().copied()),
        expected: Names(known.iter().map(|k| (*k).to_string()).collect()),
    }
}

pub(super) fn unsupported(
    path: Option<&Path>,
    pos: Pos,
    item: String,
    feature: impl Into<String>,
) -> LoadError {
    LoadError::Unsupported {
        at: at(path, pos),
        item,
        feature: feature.into(),
    }
}

/// Reads a `.fll` text; the index places later compile errors.
#[allow(clippy::too_many_lines)]
pub(super) fn read(
    src: &str,
    path: Option<&Path>,
    options: FllOptions,
) -> Result<(EngineSpec, Index), LoadError> {
    let mut spec = EngineSpec::default();
    let mut index = Index::default();
    let mut section = Section::Engine;
    let mut outputs: Vec<Output> = Vec::new();
    let mut locks: Vec<(bool, Pos)> = Vec::new();
    let mut ranges: Vec<bool> = Vec::new();
    let mut blocks: Vec<Block> = Vec::new();
    let mut within = String::new();
    let mut engine_seen = false;
    for (i, raw) in src.lines().enumerate() {
        let no = i + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let Some((key, value)) = line.split_once(':') else {
            return Err(syntax(
                path,
                (no, column(raw, line)),
                "expected `key: value`",
                &within,
            ));
        };
        let (key, value) = (key.trim(), value.trim());
        let kpos = (no, column(raw, key));
        let vpos = (
            no,
            if value.is_empty() {
                column(raw, key) + key.chars().count() + 1
            } else {
                column(raw, value)
            },
        );
        let known = match section {
            Section::Engine => ENGINE_KEYS,
            Section::Input => INPUT_KEYS,
            Section::Output => OUTPUT_KEYS,
            Section::Block => BLOCK_KEYS,
        };
        let header = matches!(
            key,
            "Engine" | "InputVariable" | "OutputVariable" | "RuleBlock"
        );
        if !header && !known.contains(&key) {
            return Err(LoadError::UnknownField {
                at: at(path, kpos),
                field: key.to_string(),
                within: Within(within.clone()),
                suggestion: suggest(key, known.iter().copied()),
                expected: Names(known.iter().map(|k| (*k).to_string()).collect()),
            });
        }
        let item = || match section {
            Section::Engine => "the engine".to_string(),
            Section::Input => format!(
                "input `{}`",
                spec.inputs.last().map_or("", |v| v.name.as_str())
            ),
            Section::Output => format!(
                "output `{}`",
                spec.outputs.last().map_or("", |v| v.name.as_str())
            ),
            Section::Block => format!(
                "rule block `{}`",
                blocks.last().map_or("", |b| b.name.as_str())
            ),
        };
        match key {
            "Engine" => {
                if engine_seen || section != Section::Engine {
                    return Err(LoadError::DuplicateField {
                        at: at(path, kpos),
                        field: "Engine".into(),
                        within: Within::default(),
                    });
                }
                engine_seen = true;
                spec.name = value.to_string();
            }
            "InputVariable" | "OutputVariable" => {
                let name = value.to_string();
                if let Some((_, first)) = index.variables.iter().find(|(n, _)| *n == name) {
                    return Err(LoadError::DuplicateName {
                        at: at(path, vpos),
                        first: at(path, *first),
                        kind: "a variable".into(),
                        name,
                    });
                }
                index.variables.push((name.clone(), vpos));
                ranges.push(false);
                within = format!("{key}: {name}");
                if key == "InputVariable" {
                    if !spec.outputs.is_empty() || !blocks.is_empty() {
                        return Err(syntax(
                            path,
                            kpos,
                            "input variables come before outputs and rule blocks",
                            "",
                        ));
                    }
                    section = Section::Input;
                    locks.push((false, vpos));
                    spec.inputs.push(InputVariable {
                        name,
                        range: Universe::new(0.0, 0.0),
                        out_of_range: OutOfRange::Clamp,
                        terms: Vec::new(),
                    });
                } else {
                    if !blocks.is_empty() {
                        return Err(syntax(
                            path,
                            kpos,
                            "output variables come before rule blocks",
                            "",
                        ));
                    }
                    section = Section::Output;
                    let profile = Profile::Fuzzylite;
                    outputs.push(Output {
                        method: None,
                        weighted_type: None,
                        default: f64::NAN,
                        default_pos: vpos,
                        lock_previous: false,
                        aggregation: None,
                        aggregation_pos: vpos,
                        formulas: Vec::new(),
                    });
                    spec.outputs.push(OutputVariable {
                        name,
                        range: Universe::new(0.0, 0.0),
                        aggregation: SNormKind::Maximum,
                        defuzzifier: profile.defuzzifier(Method::Centroid),
                        sampling: profile.sampling(),
                        fallback: Fallback::Error,
                        lock_range: false,
                        terms: Vec::new(),
                    });
                }
            }
            "RuleBlock" => {
                section = Section::Block;
                within = format!("RuleBlock: {value}");
                blocks.push(Block {
                    name: value.to_string(),
                    enabled: true,
                    activation: Activation::General,
                    conjunction: None,
                    disjunction: None,
                    implication: None,
                    pos: [kpos; 3],
                    rules: Vec::new(),
                });
            }
            "description" => {}
            "enabled" => {
                let on = bool_of(path, vpos, key, value, &within)?;
                if section == Section::Block {
                    blocks.last_mut().into_iter().for_each(|b| b.enabled = on);
                } else if !on {
                    return Err(unsupported(path, vpos, item(), "`enabled: false`"));
                }
            }
            "range" => {
                let v: Vec<&str> = value.split_whitespace().collect();
                let nums: Option<Vec<f64>> = v.iter().map(|t| number(t)).collect();
                let (Some([min, max]), 2) = (
                    nums.as_deref().and_then(|n| <[f64; 2]>::try_from(n).ok()),
                    v.len(),
                ) else {
                    return Err(syntax(
                        path,
                        vpos,
                        format!("`range`: expected two numbers, found `{value}`"),
                        &within,
                    ));
                };
                let r = Universe::new(min, max);
                if let Some(f) = ranges.last_mut() {
                    *f = true;
                }
                match section {
                    Section::Input => spec.inputs.last_mut().iter_mut().for_each(|v| v.range = r),
                    _ => spec.outputs.last_mut().iter_mut().for_each(|v| v.range = r),
                }
            }
            "lock-range" => {
                let lock = bool_of(path, vpos, key, value, &within)?;
                if section == Section::Output {
                    spec.outputs
                        .last_mut()
                        .iter_mut()
                        .for_each(|v| v.lock_range = lock);
                } else if let Some(l) = locks.last_mut() {
                    *l = (lock, vpos);
                }
            }
            "term" => {
                let inputs = (section == Section::Output).then_some(spec.inputs.as_slice());
                let (term, formula) = term(path, raw, value, vpos, &within, &item(), inputs)?;
                if let (Some(place), Some(o)) = (formula, outputs.last_mut()) {
                    o.formulas.push((term.name().to_string(), place));
                }
                let variable = index
                    .variables
                    .last()
                    .map(|(n, _)| n.clone())
                    .unwrap_or_default();
                if let Some((_, _, first)) = index
                    .terms
                    .iter()
                    .find(|(v, t, _)| *v == variable && t == term.name())
                {
                    return Err(LoadError::DuplicateName {
                        at: at(path, vpos),
                        first: at(path, *first),
                        kind: format!("a term of `{variable}`"),
                        name: term.name().to_string(),
                    });
                }
                index.terms.push((variable, term.name().to_string(), vpos));
                match section {
                    Section::Input => spec
                        .inputs
                        .last_mut()
                        .iter_mut()
                        .for_each(|v| v.terms.push(term.clone())),
                    _ => spec
                        .outputs
                        .last_mut()
                        .iter_mut()
                        .for_each(|v| v.terms.push(term.clone())),
                }
            }
            "aggregation" => {
                let o = outputs.last_mut();
                // `none` is checked once the defuzzifier is known (weighted outputs only).
                let k = if value == "none" {
                    None
                } else {
                    Some(
                        find_snorm(value)
                            .ok_or_else(|| norm_error(path, vpos, "S-norm", value, &within))?,
                    )
                };
                o.into_iter().for_each(|o| {
                    o.aggregation = Some(k);
                    o.aggregation_pos = vpos;
                });
            }
            "defuzzifier" => {
                let mut t = value.split_whitespace();
                let name = t.next().unwrap_or("");
                if let Some((_, method)) = WEIGHTED.iter().find(|(n, _)| *n == name) {
                    let kind = match t.next() {
                        None | Some("Automatic") => WeightedType::Automatic,
                        Some("TakagiSugeno") => WeightedType::TakagiSugeno,
                        Some("Tsukamoto") => WeightedType::Tsukamoto,
                        Some(k) => {
                            let known = ["Automatic", "TakagiSugeno", "Tsukamoto"];
                            let pos = (no, column(raw, k));
                            return Err(unknown(path, pos, "weighted type", k, &within, &known));
                        }
                    };
                    if let Some(extra) = t.next() {
                        return Err(syntax(
                            path,
                            (no, column(raw, extra)),
                            format!("`defuzzifier`: unexpected `{extra}`"),
                            &within,
                        ));
                    }
                    if let Some(o) = outputs.last_mut() {
                        o.method = Some((*method, None));
                        o.weighted_type = Some((kind, vpos));
                    }
                    continue;
                }
                let method = METHODS
                    .into_iter()
                    .find(|m| Profile::Default.defuzzifier(*m).name() == Some(name));
                let Some(method) = method else {
                    if TS_DEFUZZIFIERS.contains(&name) {
                        return Err(unsupported(
                            path,
                            vpos,
                            item(),
                            format!("Takagi–Sugeno and Tsukamoto outputs (`{value}`)"),
                        ));
                    }
                    let known: Vec<&str> = crate::defuzz::DefuzzifierKind::names().to_vec();
                    return Err(unknown(path, vpos, "defuzzifier", name, &within, &known));
                };
                let resolution = match t.next() {
                    None => None,
                    Some(r) => Some(r.parse::<usize>().map_err(|_| {
                        syntax(
                            path,
                            (no, column(raw, r)),
                            format!("`defuzzifier`: expected a resolution, found `{r}`"),
                            &within,
                        )
                    })?),
                };
                if let Some(extra) = t.next() {
                    return Err(syntax(
                        path,
                        (no, column(raw, extra)),
                        format!("`defuzzifier`: unexpected `{extra}`"),
                        &within,
                    ));
                }
                outputs.last_mut().into_iter().for_each(|o| {
                    o.method = Some((method, resolution));
                    o.weighted_type = None;
                });
            }
            "default" => {
                let d = number(value).ok_or_else(|| {
                    syntax(
                        path,
                        vpos,
                        format!("`default`: expected a number or `nan`, found `{value}`"),
                        &within,
                    )
                })?;
                outputs.last_mut().into_iter().for_each(|o| {
                    o.default = d;
                    o.default_pos = vpos;
                });
            }
            "lock-previous" => {
                let b = bool_of(path, vpos, key, value, &within)?;
                outputs
                    .last_mut()
                    .into_iter()
                    .for_each(|o| o.lock_previous = b);
            }
            "conjunction" | "implication" => {
                let k = if value == "none" {
                    None
                } else {
                    Some(
                        find_tnorm(value)
                            .ok_or_else(|| norm_error(path, vpos, "T-norm", value, &within))?,
                    )
                };
                if let Some(b) = blocks.last_mut() {
                    if key == "conjunction" {
                        (b.conjunction, b.pos[0]) = (k, vpos);
                    } else {
                        (b.implication, b.pos[2]) = (k, vpos);
                    }
                }
            }
            "disjunction" => {
                let k = if value == "none" {
                    None
                } else {
                    Some(
                        find_snorm(value)
                            .ok_or_else(|| norm_error(path, vpos, "S-norm", value, &within))?,
                    )
                };
                if let Some(b) = blocks.last_mut() {
                    (b.disjunction, b.pos[1]) = (k, vpos);
                }
            }
            "activation" => {
                let a = activation(path, raw, value, vpos, &within)?;
                let b = blocks.len().saturating_sub(1);
                if let Some(block) = blocks.last_mut() {
                    a.validate().map_err(|error| LoadError::Spec {
                        at: at(path, vpos),
                        error: crate::SpecError::Activation {
                            block: format!("rule block `{}`", block.name),
                            index: b,
                            error,
                        },
                    })?;
                    block.activation = a;
                }
            }
            "rule" => {
                let n = index.rules.len();
                let start = (no, vpos.1);
                let rule = parse_rule(value, n).map_err(|error| {
                    let col = match &error {
                        crate::RuleError::Syntax { column, .. } => *column,
                        _ => 1,
                    };
                    LoadError::Rule {
                        at: at(path, (no, start.1 + col - 1)),
                        error,
                    }
                })?;
                index.rules.push(start);
                match blocks.last_mut() {
                    Some(b) => b.rules.push(rule),
                    None => {
                        return Err(syntax(path, kpos, "a rule outside a `RuleBlock`", &within));
                    }
                }
            }
            _ => {
                return Err(LoadError::UnknownField {
                    at: at(path, kpos),
                    field: key.to_string(),
                    within: Within(within.clone()),
                    suggestion: suggest(key, known.iter().copied()),
                    expected: Names(known.iter().map(|k| (*k).to_string()).collect()),
                });
            }
        }
    }
    finish(
        &mut spec, &index, path, options, &outputs, &locks, &ranges, blocks,
    )?;
    Ok((spec, index))
}
