//! `.fll` text → [`EngineSpec`], with fuzzylite's semantics: cell-midpoint sampling at the
//! written resolution (or the version's default), the fuzzylite profile's defuzzifiers,
//! `default`/`lock-previous` as the output's fallback, `lock-range` as the input's policy.

use std::format;
use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

use super::super::text::{Index, Pos, at, column, find_snorm, find_tnorm, number, syntax};
use super::super::{LoadError, Within};
use super::{FllOptions, UnlockedInputs};
use crate::defuzz::{Method, Profile, Sampling};
use crate::norm::{SNormKind, TNormKind};
use crate::rule::{Antecedent, RuleBase, parse_rule};
use crate::suggest::{Names, suggest};
use crate::term::{ShapeInfo, Term};
use crate::{EngineSpec, Fallback, InputVariable, OutOfRange, OutputVariable, SpecError, Universe};

/// Integral defuzzifiers by the crate's (= fuzzylite's) names.
pub(super) const METHODS: [Method; 5] = [
    Method::Centroid,
    Method::Bisector,
    Method::MeanOfMaximum,
    Method::SmallestOfMaximum,
    Method::LargestOfMaximum,
];

/// fuzzylite names the crate cannot represent yet (issue 10).
const TS_DEFUZZIFIERS: &[&str] = &[
    "WeightedAverage",
    "WeightedSum",
    "WeightedAverageCustom",
    "WeightedSumCustom",
];
const TS_TERMS: &[&str] = &["Linear", "Function", "Arc", "SemiEllipse"];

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
struct Output {
    method: Option<(Method, Option<usize>)>,
    default: f64,
    default_pos: Pos,
    lock_previous: bool,
    aggregation: Option<SNormKind>,
}

struct Block {
    conjunction: Option<TNormKind>,
    disjunction: Option<SNormKind>,
    implication: Option<TNormKind>,
    pos: [Pos; 3],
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

fn unknown(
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

fn unsupported(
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
    let mut block: Option<Block> = None;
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
            Section::Block => "the rule block".to_string(),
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
                    if !spec.outputs.is_empty() || block.is_some() {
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
                    if block.is_some() {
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
                        default: f64::NAN,
                        default_pos: vpos,
                        lock_previous: false,
                        aggregation: None,
                    });
                    spec.outputs.push(OutputVariable {
                        name,
                        range: Universe::new(0.0, 0.0),
                        aggregation: SNormKind::Maximum,
                        defuzzifier: profile.defuzzifier(Method::Centroid),
                        sampling: profile.sampling(),
                        fallback: Fallback::Error,
                        terms: Vec::new(),
                    });
                }
            }
            "RuleBlock" => {
                if block.is_some() {
                    return Err(unsupported(
                        path,
                        kpos,
                        format!("rule block `{value}`"),
                        "several rule blocks",
                    ));
                }
                section = Section::Block;
                within = format!("RuleBlock: {value}");
                block = Some(Block {
                    conjunction: None,
                    disjunction: None,
                    implication: None,
                    pos: [kpos; 3],
                });
            }
            "description" => {}
            "enabled" => {
                if !bool_of(path, vpos, key, value, &within)? {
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
                    if lock {
                        return Err(unsupported(
                            path,
                            vpos,
                            item(),
                            "output locking (`lock-range: true` on an output)",
                        ));
                    }
                } else if let Some(l) = locks.last_mut() {
                    *l = (lock, vpos);
                }
            }
            "term" => {
                let term = term(path, raw, value, vpos, &within, &item())?;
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
                let k = if value == "none" {
                    return Err(unsupported(
                        path,
                        vpos,
                        item(),
                        "`aggregation: none` (Takagi–Sugeno outputs)",
                    ));
                } else {
                    find_snorm(value)
                        .ok_or_else(|| norm_error(path, vpos, "S-norm", value, &within))?
                };
                o.into_iter().for_each(|o| o.aggregation = Some(k));
            }
            "defuzzifier" => {
                let mut t = value.split_whitespace();
                let name = t.next().unwrap_or("");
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
                    let mut known: Vec<&str> = crate::defuzz::DefuzzifierKind::names().to_vec();
                    known.extend_from_slice(TS_DEFUZZIFIERS);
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
                outputs
                    .last_mut()
                    .into_iter()
                    .for_each(|o| o.method = Some((method, resolution)));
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
                if let Some(b) = block.as_mut() {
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
                if let Some(b) = block.as_mut() {
                    (b.disjunction, b.pos[1]) = (k, vpos);
                }
            }
            "activation" => {
                if value != "General" {
                    return Err(unsupported(
                        path,
                        vpos,
                        item(),
                        format!("activation method `{value}`"),
                    ));
                }
            }
            "rule" => {
                let n = spec.rules.rules.len();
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
                if hedged_any(&rule.antecedent) {
                    return Err(unsupported(
                        path,
                        start,
                        format!("rule {}", n + 1),
                        "hedges before `any` (`not any` is 0 in fuzzylite)",
                    ));
                }
                index.rules.push(start);
                spec.rules.rules.push(rule);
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
        &mut spec, &index, path, options, &outputs, &locks, &ranges, block,
    )?;
    Ok((spec, index))
}

fn norm_error(path: Option<&Path>, pos: Pos, kind: &str, found: &str, within: &str) -> LoadError {
    let names: Vec<String> = if kind == "T-norm" {
        TNormKind::ALL.iter().map(|k| format!("{k:?}")).collect()
    } else {
        SNormKind::ALL.iter().map(|k| format!("{k:?}")).collect()
    };
    let mut known: Vec<&str> = names.iter().map(String::as_str).collect();
    known.push("none");
    unknown(path, pos, kind, found, within, &known)
}

/// `name Type p1 p2 … [height]`.
fn term(
    path: Option<&Path>,
    raw: &str,
    value: &str,
    vpos: Pos,
    within: &str,
    item: &str,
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
    if TS_TERMS.contains(&kind) {
        return Err(unsupported(
            path,
            kpos,
            format!("term `{name}` of {}", item.trim_start_matches("the ")),
            format!("the `{kind}` term"),
        ));
    }
    let Some((info, foreign)) = ShapeInfo::find_fuzzylite(kind) else {
        let mut known: Vec<&str> = ShapeInfo::all()
            .iter()
            .flat_map(|s| s.fuzzylite().iter().map(|f| f.name()))
            .collect();
        known.extend_from_slice(TS_TERMS);
        return Err(unknown(path, kpos, "fuzzylite term", kind, within, &known));
    };
    let variable = within.split_once(": ").map_or("", |(_, v)| v).to_string();
    info.build_foreign(foreign, &values)
        .map(|s| Term::new(name, s))
        .map_err(|error| {
            if values.iter().any(|v| v.is_infinite()) && matches!(kind, "Triangle" | "Trapezoid") {
                return unsupported(
                    path,
                    kpos,
                    format!("term `{name}` of `{variable}`"),
                    format!("a `{kind}` vertex at ±∞"),
                );
            }
            LoadError::Spec {
                at: at(path, kpos),
                error: SpecError::Shape {
                    variable,
                    term: name.to_string(),
                    error,
                },
            }
        })
}

/// Hedges in front of `any`, which the crate drops (issue 10).
fn hedged_any(a: &Antecedent) -> bool {
    match a {
        Antecedent::Is(p) => p.term.is_none() && !p.hedges.is_empty(),
        Antecedent::Not(a) => hedged_any(a),
        Antecedent::And(l, r) | Antecedent::Or(l, r) => hedged_any(l) || hedged_any(r),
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

/// Applies what only the whole file decides: policies, fallbacks, grids and operators.
#[allow(clippy::too_many_arguments)]
fn finish(
    spec: &mut EngineSpec,
    index: &Index,
    path: Option<&Path>,
    options: FllOptions,
    outputs: &[Output],
    locks: &[(bool, Pos)],
    ranges: &[bool],
    block: Option<Block>,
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
    for (v, (lock, pos)) in spec.inputs.iter_mut().zip(locks) {
        v.out_of_range = match (lock, options.unlocked_inputs) {
            (true, _) => OutOfRange::Clamp,
            (false, UnlockedInputs::Reject) => OutOfRange::Reject,
            (false, _) => {
                let feature = "`lock-range: false` (terms evaluated outside the range)";
                return Err(unsupported(
                    path,
                    *pos,
                    format!("input `{}`", v.name),
                    feature,
                ));
            }
        };
    }
    let profile = Profile::Fuzzylite;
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
        v.aggregation = o.aggregation.ok_or_else(|| missing("aggregation"))?;
        v.defuzzifier = profile.defuzzifier(method);
        v.sampling = Sampling {
            points: resolution.unwrap_or(options.version.default_resolution()),
            ..profile.sampling()
        };
        v.fallback = match (o.default.is_nan(), o.lock_previous) {
            (true, false) => Fallback::Error,
            (true, true) => Fallback::Hold,
            (false, false) => Fallback::Value(o.default),
            (false, true) => {
                let feature = "`lock-previous: true` with a numeric `default`";
                return Err(unsupported(
                    path,
                    o.default_pos,
                    format!("output `{}`", v.name),
                    feature,
                ));
            }
        };
    }
    let b = block.unwrap_or(Block {
        conjunction: None,
        disjunction: None,
        implication: None,
        pos: [(1, 1); 3],
    });
    let (mut and, mut or) = (false, false);
    for r in &spec.rules.rules {
        let (a, o) = connectives(&r.antecedent);
        and |= a;
        or |= o;
    }
    let none = |pos: Pos, what: &str| {
        syntax(
            path,
            pos,
            format!("`{what}: none`, but a rule needs it"),
            "RuleBlock",
        )
    };
    if (and && b.conjunction.is_none()) || (or && b.disjunction.is_none()) {
        return Err(none(
            if and && b.conjunction.is_none() {
                b.pos[0]
            } else {
                b.pos[1]
            },
            if and && b.conjunction.is_none() {
                "conjunction"
            } else {
                "disjunction"
            },
        ));
    }
    if !spec.rules.rules.is_empty() && b.implication.is_none() {
        return Err(none(b.pos[2], "implication"));
    }
    spec.rules = RuleBase {
        conjunction: b.conjunction.unwrap_or_default(),
        disjunction: b.disjunction.unwrap_or_default(),
        implication: b.implication.unwrap_or_default(),
        rules: core::mem::take(&mut spec.rules.rules),
    };
    Ok(())
}
