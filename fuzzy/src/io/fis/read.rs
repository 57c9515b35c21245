//! `.fis` text → [`EngineSpec`], with MATLAB's semantics: 101 sample points with both ends,
//! MATLAB's centroid and bisector, the midpoint of the range when no rule fires, and inputs
//! that are not clamped (rejected outside their range until a raw policy exists).

use std::format;
use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

use super::super::text::{Index, Pos, at, column, number, syntax};
use super::super::{LoadError, Within};
use super::{AGG_METHODS, AND_METHODS, DEFUZZ_METHODS, OR_METHODS, SUGENO_ONLY, find};
use crate::defuzz::{Method, Profile};
use crate::rule::{Antecedent, Hedge, Rule, RuleBase};
use crate::suggest::{Names, suggest};
use crate::term::{ShapeInfo, Term};
use crate::{EngineSpec, Fallback, InputVariable, OutOfRange, OutputVariable, SpecError, Universe};

/// One `Key=value` line.
struct Entry<'a> {
    key: &'a str,
    value: &'a str,
    line: &'a str,
    no: usize,
}

impl Entry<'_> {
    fn pos(&self) -> Pos {
        (self.no, column(self.line, self.key))
    }
    fn value_pos(&self) -> Pos {
        (self.no, column(self.line, self.value))
    }
}

struct Section<'a> {
    name: &'a str,
    pos: Pos,
    entries: Vec<Entry<'a>>,
    /// Raw lines of `[Rules]`.
    lines: Vec<(usize, &'a str)>,
}

const SECTIONS: &[&str] = &["[System]", "[InputN]", "[OutputN]", "[Rules]"];
const SYSTEM_KEYS: &[&str] = &[
    "Name",
    "Type",
    "Version",
    "NumInputs",
    "NumOutputs",
    "NumRules",
    "AndMethod",
    "OrMethod",
    "ImpMethod",
    "AggMethod",
    "DefuzzMethod",
];
const VARIABLE_KEYS: &[&str] = &["Name", "Range", "NumMFs", "MFn"];

/// Reads a `.fis` text; the index places later compile errors.
pub(super) fn read(src: &str, path: Option<&Path>) -> Result<(EngineSpec, Index), LoadError> {
    let sections = split(src, path)?;
    let mut system = None;
    let mut inputs: Vec<(usize, &Section<'_>)> = Vec::new();
    let mut outputs: Vec<(usize, &Section<'_>)> = Vec::new();
    let mut rules = None;
    let mut seen: Vec<&str> = Vec::new();
    for s in &sections {
        if seen.contains(&s.name) {
            return Err(LoadError::DuplicateField {
                at: at(path, s.pos),
                field: format!("[{}]", s.name),
                within: Within::default(),
            });
        }
        seen.push(s.name);
        let numbered = |prefix: &str| {
            s.name
                .strip_prefix(prefix)
                .and_then(|n| n.parse::<usize>().ok())
                .filter(|n| *n >= 1)
        };
        if s.name == "System" {
            system = Some(s);
        } else if s.name == "Rules" {
            rules = Some(s);
        } else if let Some(k) = numbered("Input") {
            inputs.push((k, s));
        } else if let Some(k) = numbered("Output") {
            outputs.push((k, s));
        } else {
            return Err(unknown_key(path, s.pos, s.name, "", SECTIONS));
        }
    }
    let Some(system) = system else {
        return Err(LoadError::MissingField {
            at: at(path, (1, 1)),
            field: "[System]".into(),
            within: Within::default(),
        });
    };
    let sys = System::read(system, path)?;
    let mut index = Index::default();
    let mut spec = EngineSpec {
        name: sys.name.clone(),
        ..EngineSpec::default()
    };
    let profile = Profile::Matlab;
    for (_, s) in ordered(&mut inputs, "Input", path)? {
        let v = Variable::read(s, path, &mut index)?;
        spec.inputs.push(InputVariable {
            name: v.name,
            range: v.range,
            out_of_range: OutOfRange::Reject,
            terms: v.terms,
        });
    }
    for (_, s) in ordered(&mut outputs, "Output", path)? {
        let v = Variable::read(s, path, &mut index)?;
        let mid = 0.5 * (v.range.min + v.range.max);
        spec.outputs.push(OutputVariable {
            name: v.name,
            range: v.range,
            aggregation: sys.aggregation,
            defuzzifier: profile.defuzzifier(sys.method),
            sampling: profile.sampling(),
            fallback: Fallback::Value(mid),
            terms: v.terms,
        });
    }
    check_count(path, system, "NumInputs", spec.inputs.len())?;
    check_count(path, system, "NumOutputs", spec.outputs.len())?;
    check_names(&spec, &index, path)?;
    spec.rules = RuleBase {
        conjunction: sys.and,
        disjunction: sys.or,
        implication: sys.implication,
        rules: Vec::new(),
    };
    if let Some(r) = rules {
        for (i, (no, line)) in r.lines.iter().enumerate() {
            index.rules.push((*no, 1));
            spec.rules.rules.push(rule(&spec, path, i + 1, *no, line)?);
        }
    }
    check_count(path, system, "NumRules", spec.rules.rules.len())?;
    Ok((spec, index))
}

/// The numbered sections sorted, checked to be `1..=n`.
fn ordered<'s, 'a>(
    list: &'s mut [(usize, &'s Section<'a>)],
    prefix: &str,
    path: Option<&Path>,
) -> Result<&'s [(usize, &'s Section<'a>)], LoadError> {
    list.sort_by_key(|(n, _)| *n);
    for (i, (n, s)) in list.iter().enumerate() {
        if *n != i + 1 {
            return Err(syntax(
                path,
                s.pos,
                format!("[{prefix}{n}] without [{prefix}{}]", i + 1),
                "",
            ));
        }
    }
    Ok(list)
}

/// Splits the text into sections of `Key=value` lines (and the raw lines of `[Rules]`).
fn split<'a>(src: &'a str, path: Option<&Path>) -> Result<Vec<Section<'a>>, LoadError> {
    let mut sections: Vec<Section<'a>> = Vec::new();
    for (i, raw) in src.lines().enumerate() {
        let no = i + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('%') || line.starts_with('#') {
            continue;
        }
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            sections.push(Section {
                name: name.trim(),
                pos: (no, column(raw, line)),
                entries: Vec::new(),
                lines: Vec::new(),
            });
            continue;
        }
        let Some(section) = sections.last_mut() else {
            return Err(syntax(
                path,
                (no, column(raw, line)),
                "expected `[System]`",
                "",
            ));
        };
        if section.name == "Rules" {
            section.lines.push((no, raw));
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            let within = format!("[{}]", section.name);
            return Err(syntax(
                path,
                (no, column(raw, line)),
                "expected `Key=value`",
                &within,
            ));
        };
        section.entries.push(Entry {
            key: key.trim(),
            value: value.trim(),
            line: raw,
            no,
        });
    }
    Ok(sections)
}

fn unknown_key(
    path: Option<&Path>,
    pos: Pos,
    key: &str,
    within: &str,
    known: &[&str],
) -> LoadError {
    LoadError::UnknownField {
        at: at(path, pos),
        field: key.to_string(),
        within: Within(within.to_string()),
        suggestion: suggest(key, known.iter().copied()),
        expected: Names(known.iter().map(|k| (*k).to_string()).collect()),
    }
}

/// `'text'` or `"text"` or bare text, without the quotes.
fn unquote(s: &str) -> &str {
    for q in ['\'', '"'] {
        if let Some(inner) = s.strip_prefix(q).and_then(|s| s.strip_suffix(q)) {
            return inner;
        }
    }
    s
}

/// A `Num…=n` key, when present, must equal the count found.
fn check_count(
    path: Option<&Path>,
    s: &Section<'_>,
    key: &str,
    found: usize,
) -> Result<(), LoadError> {
    for e in s.entries.iter().filter(|e| e.key == key) {
        if e.value.parse::<usize>().ok() != Some(found) {
            let within = format!("[{}]", s.name);
            let message = format!("{key}={} but the file has {found}", e.value);
            return Err(syntax(path, e.value_pos(), message, &within));
        }
    }
    Ok(())
}

fn duplicate_keys(path: Option<&Path>, s: &Section<'_>) -> Result<(), LoadError> {
    for (i, e) in s.entries.iter().enumerate() {
        if s.entries[..i].iter().any(|f| f.key == e.key) {
            return Err(LoadError::DuplicateField {
                at: at(path, e.pos()),
                field: e.key.to_string(),
                within: Within(format!("[{}]", s.name)),
            });
        }
    }
    Ok(())
}

struct System {
    name: String,
    and: crate::norm::TNormKind,
    or: crate::norm::SNormKind,
    implication: crate::norm::TNormKind,
    aggregation: crate::norm::SNormKind,
    method: Method,
}

impl System {
    fn read(s: &Section<'_>, path: Option<&Path>) -> Result<System, LoadError> {
        duplicate_keys(path, s)?;
        let mut sys = System {
            name: String::new(),
            and: AND_METHODS[0].1,
            or: OR_METHODS[0].1,
            implication: AND_METHODS[0].1,
            aggregation: AGG_METHODS[0].1,
            method: Method::Centroid,
        };
        for e in &s.entries {
            let v = unquote(e.value);
            let pick = |kind: &str, names: &[&str]| {
                if SUGENO_ONLY.contains(&v) {
                    return LoadError::Unsupported {
                        at: at(path, e.value_pos()),
                        item: format!("`{}={}`", e.key, e.value),
                        feature: "Takagi–Sugeno inference".into(),
                    };
                }
                LoadError::UnknownVariant {
                    at: at(path, e.value_pos()),
                    kind: kind.into(),
                    found: v.to_string(),
                    within: Within(format!("[System] {}", e.key)),
                    suggestion: suggest(v, names.iter().copied()),
                    expected: Names(names.iter().map(|n| (*n).to_string()).collect()),
                }
            };
            match e.key {
                "Name" => sys.name = v.to_string(),
                "Type" => {
                    if v != "mamdani" {
                        return Err(pick("system type", &["mamdani"]));
                    }
                }
                "Version" | "NumInputs" | "NumOutputs" | "NumRules" => {}
                "AndMethod" => {
                    sys.and = find(AND_METHODS, v)
                        .ok_or_else(|| pick("AndMethod", &names(AND_METHODS)))?
                }
                "OrMethod" => {
                    sys.or =
                        find(OR_METHODS, v).ok_or_else(|| pick("OrMethod", &names(OR_METHODS)))?
                }
                "ImpMethod" => {
                    sys.implication = find(AND_METHODS, v)
                        .ok_or_else(|| pick("ImpMethod", &names(AND_METHODS)))?;
                }
                "AggMethod" => {
                    sys.aggregation = find(AGG_METHODS, v)
                        .ok_or_else(|| pick("AggMethod", &names(AGG_METHODS)))?;
                }
                "DefuzzMethod" => {
                    sys.method = find(DEFUZZ_METHODS, v)
                        .ok_or_else(|| pick("DefuzzMethod", &names(DEFUZZ_METHODS)))?;
                }
                _ => return Err(unknown_key(path, e.pos(), e.key, "[System]", SYSTEM_KEYS)),
            }
        }
        Ok(sys)
    }
}

fn names<T>(t: &[(&'static str, T)]) -> Vec<&'static str> {
    t.iter().map(|(n, _)| *n).collect()
}

struct Variable {
    name: String,
    range: Universe,
    terms: Vec<Term>,
}

/// `[a b c]` → the numbers, each checked.
fn numbers(
    path: Option<&Path>,
    e: &Entry<'_>,
    text: &str,
    within: &str,
) -> Result<Vec<f64>, LoadError> {
    let inner = text
        .trim()
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .ok_or_else(|| {
            syntax(
                path,
                (e.no, column(e.line, text)),
                format!("`{}`: expected `[numbers]`", e.key),
                within,
            )
        })?;
    inner
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(|t| {
            number(t).ok_or_else(|| {
                syntax(
                    path,
                    (e.no, column(e.line, t)),
                    format!("`{}`: expected a number, found `{t}`", e.key),
                    within,
                )
            })
        })
        .collect()
}

impl Variable {
    fn read(
        s: &Section<'_>,
        path: Option<&Path>,
        index: &mut Index,
    ) -> Result<Variable, LoadError> {
        duplicate_keys(path, s)?;
        let within = format!("[{}]", s.name);
        let missing = |field: &str| LoadError::MissingField {
            at: at(path, s.pos),
            field: field.into(),
            within: Within(within.clone()),
        };
        for e in &s.entries {
            let numbered = e
                .key
                .strip_prefix("MF")
                .is_some_and(|n| n.parse::<usize>().is_ok());
            if !numbered && !matches!(e.key, "Name" | "Range" | "NumMFs") {
                return Err(unknown_key(path, e.pos(), e.key, &within, VARIABLE_KEYS));
            }
        }
        let name = s
            .entries
            .iter()
            .find(|e| e.key == "Name")
            .ok_or_else(|| missing("Name"))?;
        let name = unquote(name.value).to_string();
        let range = s
            .entries
            .iter()
            .find(|e| e.key == "Range")
            .ok_or_else(|| missing("Range"))?;
        let r = numbers(path, range, range.value, &within)?;
        let [min, max] = r[..] else {
            return Err(syntax(
                path,
                range.value_pos(),
                format!("`Range`: expected 2 numbers, found {}", r.len()),
                &within,
            ));
        };
        index.variables.push((name.clone(), s.pos));
        let mut mfs: Vec<(usize, Term)> = Vec::new();
        for e in &s.entries {
            match e.key {
                "Name" | "Range" | "NumMFs" => {}
                k => {
                    let Some(n) = k.strip_prefix("MF").and_then(|n| n.parse::<usize>().ok()) else {
                        return Err(unknown_key(path, e.pos(), k, &within, VARIABLE_KEYS));
                    };
                    let term = mf(path, e, &name, &within)?;
                    if let Some((_, _, first)) = index
                        .terms
                        .iter()
                        .find(|(v, t, _)| *v == name && t == term.name())
                    {
                        return Err(LoadError::DuplicateName {
                            at: at(path, e.value_pos()),
                            first: at(path, *first),
                            kind: format!("a term of `{name}`"),
                            name: term.name().to_string(),
                        });
                    }
                    index
                        .terms
                        .push((name.clone(), term.name().to_string(), e.value_pos()));
                    mfs.push((n, term));
                }
            }
        }
        mfs.sort_by_key(|(n, _)| *n);
        if let Some((i, _)) = mfs.iter().enumerate().find(|(i, (n, _))| *n != i + 1) {
            return Err(syntax(
                path,
                s.pos,
                format!("MF{} is missing", i + 1),
                &within,
            ));
        }
        check_count(path, s, "NumMFs", mfs.len())?;
        Ok(Variable {
            name,
            range: Universe::new(min, max),
            terms: mfs.into_iter().map(|(_, t)| t).collect(),
        })
    }
}

/// `'name':'type',[params]`.
fn mf(path: Option<&Path>, e: &Entry<'_>, variable: &str, within: &str) -> Result<Term, LoadError> {
    let bad = |part: &str, what: &str| {
        syntax(
            path,
            (e.no, column(e.line, part)),
            format!("`{}`: expected {what}", e.key),
            within,
        )
    };
    let (name, rest) = e
        .value
        .split_once(':')
        .ok_or_else(|| bad(e.value, "`'name':'type',[parameters]`"))?;
    let (kind, params) = rest
        .split_once(',')
        .ok_or_else(|| bad(rest, "`'type',[parameters]`"))?;
    let (name, kind) = (unquote(name.trim()), unquote(kind.trim()));
    let values = numbers(path, e, params, within)?;
    let pos = (e.no, column(e.line, kind));
    if SUGENO_ONLY.contains(&kind) {
        return Err(LoadError::Unsupported {
            at: at(path, pos),
            item: format!("term `{name}` of `{variable}`"),
            feature: format!("Takagi–Sugeno `{kind}` membership functions"),
        });
    }
    let Some((info, foreign)) = ShapeInfo::find_matlab(kind) else {
        let known: Vec<&str> = ShapeInfo::all()
            .iter()
            .flat_map(|s| s.matlab().iter().map(|f| f.name()))
            .collect();
        return Err(LoadError::UnknownVariant {
            at: at(path, pos),
            kind: "MATLAB membership function".into(),
            found: kind.to_string(),
            within: Within(format!("{within} {}", e.key)),
            suggestion: suggest(kind, known.iter().copied()),
            expected: Names(known.iter().map(|k| (*k).to_string()).collect()),
        });
    };
    let shape_error = |error| LoadError::Spec {
        at: at(path, (e.no, column(e.line, params))),
        error: SpecError::Shape {
            variable: variable.to_string(),
            term: name.to_string(),
            error,
        },
    };
    // MATLAB shapes have no height: exactly one value per parameter.
    if values.len() != foreign.params().len() {
        return Err(shape_error(crate::ShapeError::Arity {
            shape: info.name(),
            expected: foreign.params().len(),
            got: values.len(),
        }));
    }
    let shape = info.build_foreign(foreign, &values).map_err(shape_error)?;
    Ok(Term::new(name, shape))
}

/// Names are unique across inputs and outputs.
fn check_names(spec: &EngineSpec, index: &Index, path: Option<&Path>) -> Result<(), LoadError> {
    for (i, (name, pos)) in index.variables.iter().enumerate() {
        if let Some((_, first)) = index.variables[..i].iter().find(|(n, _)| n == name) {
            return Err(LoadError::DuplicateName {
                at: at(path, *pos),
                first: at(path, *first),
                kind: "a variable".into(),
                name: name.clone(),
            });
        }
    }
    debug_assert_eq!(
        index.variables.len(),
        spec.inputs.len() + spec.outputs.len()
    );
    Ok(())
}

/// One rule line: `i1 i2, o1 (w) : c`, or the older `i1 i2 o1 w c`.
fn rule(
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
