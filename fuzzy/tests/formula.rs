//! Formula terms (fuzzylite's `Function`) in engines: values against closures, names bound
//! by input name, build errors, NaN consequents, and the RON, `.fll` and `.fis` forms with
//! their located errors.

#![allow(clippy::unwrap_used, clippy::panic)]

use fuzzy::defuzz::{WeightedAverage, WeightedSum};
use fuzzy::term::{Formula, FormulaProblem, Function, Ramp};
use fuzzy::{
    Engine, EngineBuilder, EvalError, FileFormat, InputVariable, LoadError, OutputVariable,
    ShapeError, SpecError,
};
use proptest::prelude::*;

mod common;

use common::text::place;

fn ramps(name: &str) -> InputVariable {
    InputVariable::new(name, 0.0, 1.0)
        .term("LOW", Ramp::new(1.0, 0.0).unwrap())
        .term("HIGH", Ramp::new(0.0, 1.0).unwrap())
}

/// Inputs `a`, `b` (LOW = 1 − x, HIGH = x) and output `y` with terms `T1`, `T2`.
fn engine(t1: Function, t2: Function, average: bool) -> EngineBuilder {
    let d: fuzzy::defuzz::DefuzzifierKind = if average {
        WeightedAverage::default().into()
    } else {
        WeightedSum::default().into()
    };
    Engine::builder()
        .input(ramps("a"))
        .input(ramps("b"))
        .output(
            OutputVariable::new("y", -10.0, 10.0)
                .defuzzifier(d)
                .function("T1", t1)
                .function("T2", t2),
        )
        .rule("if a is LOW then y is T1")
        .rule("if a is HIGH and b is HIGH then y is T2")
}

#[test]
fn formula_terms_by_hand() {
    // Names are bound by input name, not by order of use: `b` first here.
    let e = engine(
        Function::formula("b - 2*a").unwrap(),
        Function::formula("max(a, b) ^ 2").unwrap(),
        true,
    )
    .build()
    .unwrap();
    // a = 0.25, b = 1: w1 = 0.75, z1 = 1 − 0.5 = 0.5; w2 = min(0.25, 1) = 0.25, z2 = 1.
    // (0.75·0.5 + 0.25·1) / 1 = 0.625.
    assert_eq!(e.evaluate(&[0.25, 1.0]).unwrap(), [0.625]);
    let text = e.spec().to_ron_string().unwrap();
    assert!(text.contains("\"T1\": Formula(\"b - 2*a\")"), "{text}");
}

proptest! {
    /// A formula term gives what the closure it spells gives, with both defuzzifiers.
    #[test]
    fn formulas_match_custom_closures(a in 0.0..1.0f64, b in 0.0..1.0f64, average: bool) {
        let formula = engine(
            Function::formula("2*a - b + 1").unwrap(),
            Function::formula("sin(a) * exp(-b) + fmod(a, 0.3)").unwrap(),
            average,
        ).build().unwrap();
        let closure = engine(
            Function::custom(|x: &[f64]| 2.0 * x[0] - x[1] + 1.0),
            Function::custom(|x: &[f64]| x[0].sin() * (-x[1]).exp() + x[0] % 0.3),
            average,
        ).build().unwrap();
        match (formula.evaluate(&[a, b]), closure.evaluate(&[a, b])) {
            (Ok(f), Ok(c)) => prop_assert!((f[0] - c[0]).abs() <= 1e-12, "{f:?} vs {c:?}"),
            (f, c) => prop_assert_eq!(f.is_err(), c.is_err()),
        }
    }
}

#[test]
fn unknown_names_and_misplaced_formulas_are_build_errors() {
    let e = engine(
        Function::formula("a + bb").unwrap(),
        Function::constant(0.0).unwrap(),
        true,
    )
    .build()
    .unwrap_err();
    let fuzzy::Error::Spec(SpecError::FormulaName {
        variable,
        term,
        name,
        column,
        suggestion,
        ..
    }) = &e
    else {
        panic!("{e:?}")
    };
    assert_eq!(
        (variable.as_str(), term.as_str(), name.as_str(), *column),
        ("y", "T1", "bb", 5)
    );
    assert_eq!(suggestion.0.as_deref(), Some("b"));
    assert!(
        e.to_string().contains("`bb` (column 5) is not an input"),
        "{e}"
    );
    // In a Mamdani output, a formula is not a membership function.
    let e = Engine::builder()
        .input(ramps("a"))
        .output(
            OutputVariable::new("y", 0.0, 1.0)
                .term("LOW", Ramp::new(1.0, 0.0).unwrap())
                .function("F", Function::formula("a").unwrap()),
        )
        .rule("if a is LOW then y is LOW")
        .build()
        .unwrap_err();
    assert!(
        matches!(&e, fuzzy::Error::Spec(SpecError::FunctionTerm { term, kind: "Formula", .. }) if term == "F"),
        "{e:?}"
    );
}

#[test]
fn a_nan_or_infinite_consequent_is_an_error_not_a_value() {
    // a = 0.25 fires T1 = sqrt(a − 0.5) = NaN: the output is NaN, which the engine reports.
    let e = engine(
        Function::formula("sqrt(a - 0.5)").unwrap(),
        Function::formula("1 / (a - b)").unwrap(),
        true,
    )
    .build()
    .unwrap();
    assert!(
        matches!(e.evaluate(&[0.25, 0.0]), Err(EvalError::NotFinite { ref variable, value }) if &**variable == "y" && value.is_nan())
    );
    // a = b = 1 fires only T2 = 1/0 = ∞ (T1's weight is 0, so its NaN is never used).
    assert!(matches!(
        e.evaluate(&[1.0, 1.0]),
        Err(EvalError::NotFinite { value, .. }) if value == f64::INFINITY
    ));
    // a = 1, b = 0.5: T1 has weight 0 and T2 = 1/0.5 = 2.
    assert_eq!(e.evaluate(&[1.0, 0.5]).unwrap(), [2.0]);
}

const RON: &str = r#"Engine(
    inputs: {
        "a": (range: (min: 0.0, max: 1.0), terms: {
            "LOW": Ramp(start: 1.0, end: 0.0),
            "HIGH": Ramp(start: 0.0, end: 1.0),
        }),
        "b": (range: (min: 0.0, max: 1.0), terms: {
            "LOW": Ramp(start: 1.0, end: 0.0),
        }),
    },
    outputs: {
        "y": (
            range: (min: -10.0, max: 10.0),
            defuzzifier: WeightedAverage,
            terms: {
                "T1": Formula("2*a - b + 1"),
                "T2": Constant(value: 1.0),
            },
        ),
    },
    rules: [
        "if a is LOW then y is T1",
        "if a is HIGH then y is T2",
    ],
)"#;

#[test]
fn ron_reads_writes_and_locates_formulas() {
    let e = Engine::from_ron_str(RON).unwrap();
    // a = 0, b = 0.5: only T1, 0 − 0.5 + 1.
    assert_eq!(e.evaluate(&[0.0, 0.5]).unwrap(), [0.5]);
    let text = e.spec().to_ron_string().unwrap();
    assert_eq!(Engine::from_ron_str(&text).unwrap().spec(), e.spec());
    // A parse error: at the term, with the column inside the formula.
    let bad = RON.replace("2*a - b + 1", "2*a - (b + 1");
    let err = Engine::from_ron_str(&bad).unwrap_err();
    let LoadError::Spec { at, error } = &err else {
        panic!("{err:?}")
    };
    assert!(
        matches!(error, SpecError::Shape { variable, term, error: ShapeError::Formula { column: 13, problem: FormulaProblem::Expected { .. } } } if variable == "y" && term == "T1"),
        "{err}"
    );
    assert_eq!((at.line, at.column), place(&bad, "Formula("), "{err}");
    // An unknown name: at the term, naming it.
    let bad = RON.replace("2*a - b + 1", "2*a - c + 1");
    let err = Engine::from_ron_str(&bad).unwrap_err();
    let LoadError::Spec { at, error } = &err else {
        panic!("{err:?}")
    };
    assert!(
        matches!(error, SpecError::FormulaName { term, name, column: 7, .. } if term == "T1" && name == "c"),
        "{err}"
    );
    assert_eq!(at.line, place(&bad, "Formula(").0, "{err}");
    // Misspelt kind: the known names include Formula.
    let msg = Engine::from_ron_str(&RON.replace("Formula(", "Formola("))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("Formula"), "{msg}");
}

const FLL: &str = "Engine: f
InputVariable: p
  range: -2 2
  lock-range: true
  term: neg Ramp 1 -2
  term: pos Ramp -1 2
InputVariable: q
  range: 0 4
  lock-range: true
  term: low Ramp 4 0
OutputVariable: z
  range: -50 50
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: false
  term: f1 Function 2*p - q + 1
  term: f2 Function max(p, q) * pi
RuleBlock: b
  conjunction: Minimum
  implication: none
  activation: General
  rule: if p is neg then z is f1
  rule: if p is pos and q is low then z is f2
";

#[test]
fn fll_reads_writes_and_locates_formulas() {
    let e = Engine::from_str_as(FileFormat::Fll, FLL).unwrap();
    // p = −2, q = 0: only f1 (pos is 0 there), −4 − 0 + 1.
    assert_eq!(e.evaluate(&[-2.0, 0.0]).unwrap(), [-3.0]);
    let text = e.to_string_as(FileFormat::Fll).unwrap();
    assert!(text.contains("term: f1 Function 2*p - q + 1\n"), "{text}");
    let back = Engine::from_str_as(FileFormat::Fll, &text).unwrap();
    assert_eq!(back.spec(), e.spec());
    // A parse error: line and column of the offending character in the file.
    let bad = FLL.replace("2*p - q + 1", "2*p - q + $");
    let err = Engine::from_str_as(FileFormat::Fll, &bad).unwrap_err();
    let LoadError::Spec { at, error } = &err else {
        panic!("{err:?}")
    };
    assert!(
        matches!(error, SpecError::Shape { term, error: ShapeError::Formula { column: 11, problem: FormulaProblem::Character('$') }, .. } if term == "f1"),
        "{err}"
    );
    assert_eq!((at.line, at.column), place(&bad, "$"), "{err}");
    // An unknown name: at its column, naming output, term and name.
    let bad = FLL.replace("max(p, q)", "max(p, r)");
    let err = Engine::from_str_as(FileFormat::Fll, &bad).unwrap_err();
    let LoadError::Spec { at, error } = &err else {
        panic!("{err:?}")
    };
    assert!(
        matches!(error, SpecError::FormulaName { variable, term, name, .. } if variable == "z" && term == "f2" && name == "r"),
        "{err}"
    );
    assert_eq!((at.line, at.column), place(&bad, "r) * pi"), "{err}");
    // In an input, a membership function of `x`: the same degrees as the Ramp it replaces,
    // (x − 4)/(0 − 4) = 1 − x/4, so the same outputs.
    let as_mf = FLL.replace("term: low Ramp 4 0", "term: low Function 1 - x / 4");
    let f = Engine::from_str_as(FileFormat::Fll, &as_mf).unwrap();
    for row in [[0.5, 1.0], [1.5, 3.0], [-1.0, 0.25], [2.0, 3.5]] {
        let (a, b) = (e.evaluate(&row).unwrap(), f.evaluate(&row).unwrap());
        assert!((a[0] - b[0]).abs() < 1e-12, "{row:?}: {a:?} vs {b:?}");
    }
    let text = f.to_string_as(FileFormat::Fll).unwrap();
    assert!(text.contains("term: low Function 1 - x / 4\n"), "{text}");
    assert_eq!(
        Engine::from_str_as(FileFormat::Fll, &text).unwrap().spec(),
        f.spec()
    );
    // Naming another variable there is an error at the name's column.
    let bad = FLL.replace("term: low Ramp 4 0", "term: low Function 1 - p / 4");
    let err = Engine::from_str_as(FileFormat::Fll, &bad).unwrap_err();
    let LoadError::Spec { at, error } = &err else {
        panic!("{err:?}")
    };
    assert!(
        matches!(error, SpecError::Shape { variable, term, error: ShapeError::Formula { column: 5, problem: FormulaProblem::NotX } } if variable == "q" && term == "low"),
        "{err}"
    );
    assert_eq!((at.line, at.column), place(&bad, "p / 4"), "{err}");
    // In an output that is not weighted, `Function` is a membership function of `x` too:
    // here f1 names p and q, which is an error at `p`.
    let mamdani = |fll: &str| {
        fll.replace(
            "defuzzifier: WeightedAverage TakagiSugeno",
            "defuzzifier: Centroid",
        )
        .replace("aggregation: none", "aggregation: Maximum")
        .replace("implication: none", "implication: Minimum")
    };
    let bad = mamdani(FLL);
    let err = Engine::from_str_as(FileFormat::Fll, &bad).unwrap_err();
    let LoadError::Spec { at, error } = &err else {
        panic!("{err:?}")
    };
    assert!(
        matches!(error, SpecError::Shape { variable, term, error: ShapeError::Formula { column: 3, problem: FormulaProblem::NotX } } if variable == "z" && term == "f1"),
        "{err}"
    );
    assert_eq!((at.line, at.column), place(&bad, "p - q + 1"), "{err}");
    // Written in `x`, it loads, and the output term is the formula's clamped degree.
    let good = mamdani(FLL)
        .replace(
            "f1 Function 2*p - q + 1",
            "f1 Function 1 - abs(x + 20) / 10",
        )
        .replace("f2 Function max(p, q) * pi", "f2 Function (x - 10) / 20");
    let m = Engine::from_str_as(FileFormat::Fll, &good).unwrap();
    let z = &m.outputs()[0];
    let degree = |t: usize, x: f64| z.terms[t].membership(x);
    assert_eq!(
        (degree(0, -20.0), degree(0, -15.0), degree(0, 0.0)),
        (1.0, 0.5, 0.0)
    );
    assert_eq!(
        (degree(1, 0.0), degree(1, 20.0), degree(1, 40.0)),
        (0.0, 0.5, 1.0)
    );
    // p = −2 fires only f1 (a triangle about −20): the centroid is near −20.
    let y = m.evaluate(&[-2.0, 0.0]).unwrap()[0];
    assert!((y + 20.0).abs() < 0.05, "{y}");
}

/// A Mamdani engine whose input and output terms are formulas of `x`.
const RON_MF: &str = r#"Engine(
    inputs: {
        "a": (range: (min: 0.0, max: 1.0), terms: {
            "LOW": Formula("1 - x"),
            "HIGH": Formula("x^2"),
        }),
    },
    outputs: {
        "y": (
            range: (min: 0.0, max: 1.0),
            sampling: (placement: Exact),
            terms: {
                "DOWN": Formula("1 - 2*x"),
                "UP": Ramp(start: 0.5, end: 1.0),
            },
        ),
    },
    rules: [
        "if a is LOW then y is DOWN",
        "if a is HIGH then y is UP",
    ],
)"#;

#[test]
fn ron_formulas_of_x_are_membership_functions() {
    let e = Engine::from_ron_str(RON_MF).unwrap();
    let a = &e.inputs()[0];
    assert_eq!(
        (a.terms[0].membership(0.25), a.terms[1].membership(0.5)),
        (0.75, 0.25)
    );
    // `1 - x` and `1 - 2*x` are Ramps from 1 and 0.5 down to 0: with them as Ramps (their
    // closed-form pieces against the formulas' quadrature) the outputs agree.
    let ramps = RON_MF
        .replace(r#"Formula("1 - x")"#, "Ramp(start: 1.0, end: 0.0)")
        .replace(r#"Formula("1 - 2*x")"#, "Ramp(start: 0.5, end: 0.0)");
    let r = Engine::from_ron_str(&ramps).unwrap();
    for x in [0.0, 0.3, 0.5, 0.9] {
        let (f, g) = (e.evaluate(&[x]).unwrap()[0], r.evaluate(&[x]).unwrap()[0]);
        assert!((f - g).abs() < 1e-9, "{x}: {f} vs {g}");
    }
    let text = e.spec().to_ron_string().unwrap();
    assert!(text.contains(r#""LOW": Formula("1 - x")"#), "{text}");
    assert_eq!(Engine::from_ron_str(&text).unwrap().spec(), e.spec());
    // Another variable in an input's formula: at the term, with the column in the formula.
    let bad = RON_MF.replace(r#"Formula("x^2")"#, r#"Formula("x^2 + y")"#);
    let err = Engine::from_ron_str(&bad).unwrap_err();
    let LoadError::Spec { at, error } = &err else {
        panic!("{err:?}")
    };
    assert!(
        matches!(error, SpecError::Shape { variable, term, error: ShapeError::Formula { column: 7, problem: FormulaProblem::NotX } } if variable == "a" && term == "HIGH"),
        "{err}"
    );
    assert_eq!(at.line, place(&bad, "Formula(\"x^2 + y").0, "{err}");
    // and in a Mamdani output's.
    let bad = RON_MF.replace(r#"Formula("1 - 2*x")"#, r#"Formula("1 - 2*a")"#);
    let err = Engine::from_ron_str(&bad).unwrap_err();
    assert!(
        matches!(&err, LoadError::Spec { error: SpecError::Shape { variable, term, error: ShapeError::Formula { problem: FormulaProblem::NotX, .. } }, .. } if variable == "y" && term == "DOWN"),
        "{err}"
    );
    // `.fis` has no such term: an error naming it, not a silent change (with the fallback
    // and grid MATLAB has, so that the term is what it cannot hold).
    let matlab = RON_MF.replace(
        "sampling: (placement: Exact),",
        "sampling: (points: 101, placement: Endpoints), fallback: Value(0.5),",
    );
    let err = Engine::from_ron_str(&matlab)
        .unwrap()
        .to_string_as(FileFormat::Fis)
        .unwrap_err();
    let LoadError::CannotHold { item, .. } = &err else {
        panic!("{err:?}")
    };
    assert!(item.contains("`LOW`"), "{err}");
}

#[test]
fn fis_cannot_hold_a_formula_and_says_which_term() {
    // MATLAB gives the range's midpoint when no rule fires: the fallback says so.
    let src = RON.replace(
        "defuzzifier: WeightedAverage,",
        "defuzzifier: WeightedAverage, fallback: Value(0.0),",
    );
    let e = Engine::from_ron_str(&src).unwrap();
    let err = e.to_string_as(FileFormat::Fis).unwrap_err();
    let LoadError::CannotHold { item, reason, .. } = &err else {
        panic!("{err:?}")
    };
    assert!(item.contains("`T1`") && reason.contains("linear"), "{err}");
}

#[test]
fn formula_values_outside_an_engine() {
    let f = Formula::new("hypotenuse").unwrap();
    assert_eq!(f.names().collect::<Vec<_>>(), ["hypotenuse"]);
    assert!(Function::formula("2 +").is_err());
    assert_eq!(Function::formula("p*q").unwrap().value(&[2.0, 3.0]), 6.0);
    assert_eq!(Function::formula("1").unwrap().kind_name(), "Formula");
}
