//! Issue 10, part B: hedges in front of `any`, the raw out-of-range policy, output locking
//! and Triangle/Trapezoid vertices at ±∞, through the engine and the file formats.

#![allow(clippy::unwrap_used, clippy::panic)]

mod common;

use fuzzy::term::{Ramp, Trapezoid, Triangle};
use fuzzy::{
    Engine, EngineSpec, EvalError, Fallback, FileFormat, InputVariable, OutOfRange, OutputVariable,
};

fn tri(a: f64, b: f64, c: f64) -> Triangle {
    Triangle::new(a, b, c).unwrap()
}

fn one_rule(rule: &str) -> Engine {
    Engine::builder()
        .input(InputVariable::new("a", 0.0, 1.0).term("t", tri(0.0, 0.5, 1.0)))
        .output(
            OutputVariable::new("y", 0.0, 1.0)
                .term("t", tri(0.0, 0.5, 1.0))
                .fallback(Fallback::Value(0.0)),
        )
        .rule(rule)
        .build()
        .unwrap()
}

/// The repro of issue 10: `not any` is not(1) = 0, so the rule never fires and the output
/// takes its fallback 0 (the crate used to drop the hedge: 0.5 with strength 1).
#[test]
fn not_any_never_fires() {
    let engine = one_rule("if a is not any then y is t");
    let mut scratch = engine.scratch();
    let mut y = [f64::NAN];
    for x in [0.2, 0.7] {
        engine.evaluate_into(&[x], &mut scratch, &mut y).unwrap();
        assert_eq!(y[0], 0.0, "x = {x}");
        assert_eq!(scratch.firing_strengths(), &[0.0], "x = {x}");
    }
}

/// The other hedges apply to the 1 of `any` like to any degree: very, somewhat, extremely
/// and seldom keep 1, a double `not` gives 1 again; `not any` inside `or` is the identity.
#[test]
fn hedges_before_any_apply_to_one() {
    for (rule, strength) in [
        ("if a is any then y is t", 1.0),
        ("if a is very any then y is t", 1.0),
        ("if a is somewhat any then y is t", 1.0),
        ("if a is extremely any then y is t", 1.0),
        ("if a is seldom any then y is t", 1.0),
        ("if a is not not any then y is t", 1.0),
        ("if a is very not any then y is t", 0.0),
    ] {
        let engine = one_rule(rule);
        let mut scratch = engine.scratch();
        let mut y = [0.0];
        engine.evaluate_into(&[0.3], &mut scratch, &mut y).unwrap();
        assert_eq!(scratch.firing_strengths(), &[strength], "{rule}");
    }
    // max(1 − μ_t(0.2), 0) = 1 − 0.4
    let engine = one_rule("if a is not t or a is not any then y is t");
    let mut scratch = engine.scratch();
    engine
        .evaluate_into(&[0.2], &mut scratch, &mut [0.0])
        .unwrap();
    assert!((scratch.firing_strengths()[0] - 0.6).abs() < 1e-15);
}

/// `not any` reads from `.fll` (fuzzylite gives it degree 0) and writes back.
#[test]
fn not_any_reads_and_writes_in_fll() {
    let engine = one_rule("if a is not any then y is t");
    let text = engine.to_string_as(FileFormat::Fll).unwrap();
    assert!(text.contains("rule: if a is not any then y is t"), "{text}");
    let back = Engine::from_str_as(FileFormat::Fll, &text).unwrap();
    assert_eq!(back.rules(), engine.rules());
}

fn ramp_engine(policy: OutOfRange) -> Engine {
    Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 1.0)
                .term("up", Ramp::new(0.0, 2.0).unwrap())
                .out_of_range(policy),
        )
        .output(
            OutputVariable::new("y", 0.0, 1.0)
                .term("lo", tri(0.0, 0.0, 1.0))
                .term("hi", tri(0.0, 1.0, 1.0)),
        )
        .rule("if x is up then y is hi")
        .rule("if x is not up then y is lo")
        .build()
        .unwrap()
}

/// The raw policy evaluates the terms at the value itself: a ramp 0 → 2 on the universe
/// [0, 1] reads 0.75 at x = 1.5, where clamping reads μ(1) = 0.5; Reject fails.
#[test]
fn raw_inputs_are_evaluated_outside_the_universe() {
    let raw = ramp_engine(OutOfRange::Raw);
    let clamp = ramp_engine(OutOfRange::Clamp);
    let mut s = raw.scratch();
    raw.evaluate_into(&[1.5], &mut s, &mut [0.0]).unwrap();
    assert_eq!(s.firing_strengths(), &[0.75, 0.25]);
    let mut s = clamp.scratch();
    clamp.evaluate_into(&[1.5], &mut s, &mut [0.0]).unwrap();
    assert_eq!(s.firing_strengths(), &[0.5, 0.5]);
    // Inside the universe the three policies agree to the bit.
    let reject = ramp_engine(OutOfRange::Reject);
    for x in [0.0, 0.3, 1.0] {
        let r = raw.evaluate(&[x]).unwrap();
        assert_eq!(r, clamp.evaluate(&[x]).unwrap());
        assert_eq!(r, reject.evaluate(&[x]).unwrap());
    }
    assert!(matches!(
        reject.evaluate(&[1.5]),
        Err(EvalError::OutOfRange { .. })
    ));
    // Far outside: μ = 1 (the ramp saturates); infinite inputs too; NaN is still an error.
    assert_eq!(
        raw.evaluate(&[1e6]).unwrap(),
        raw.evaluate(&[f64::INFINITY]).unwrap()
    );
    assert!(matches!(
        raw.evaluate(&[f64::NAN]),
        Err(EvalError::NotANumber { .. })
    ));
}

/// The policy is written to RON as `out_of_range: Raw` and to `.fll` as `lock-range: false`.
#[test]
fn raw_policy_round_trips() {
    let engine = ramp_engine(OutOfRange::Raw);
    let ron = engine.to_string_as(FileFormat::Ron).unwrap();
    assert!(ron.contains("out_of_range: Raw"), "{ron}");
    let back = Engine::from_str_as(FileFormat::Ron, &ron).unwrap();
    assert_eq!(back.spec(), engine.spec());
    let fll = engine.to_string_as(FileFormat::Fll).unwrap();
    assert!(fll.contains("lock-range: false"), "{fll}");
    let back = Engine::from_str_as(FileFormat::Fll, &fll).unwrap();
    assert_eq!(back.inputs()[0].out_of_range, OutOfRange::Raw);
}

/// A `.fis` reads with the raw policy: `evalfis` evaluates the membership functions at the
/// raw value (with a warning), it does not clamp.
#[test]
fn fis_inputs_are_raw() {
    let fis = "[System]\nName='r'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=1\n\
               AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\n\
               DefuzzMethod='centroid'\n\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\n\
               MF1='up':'trimf',[0 2 4]\n\n[Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\n\
               MF1='hi':'trimf',[0 1 1]\n\n[Rules]\n1, 1 (1) : 1\n";
    let engine = Engine::from_str_as(FileFormat::Fis, fis).unwrap();
    assert_eq!(engine.inputs()[0].out_of_range, OutOfRange::Raw);
    let mut s = engine.scratch();
    engine.evaluate_into(&[1.5], &mut s, &mut [0.0]).unwrap();
    // trimf(1.5; 0, 2, 4) = 0.75
    assert_eq!(s.firing_strengths(), &[0.75]);
}

/// Output locking clamps the crisp value into the range. A sampled Mamdani set gives a
/// value inside the range anyway, so locking changes nothing there; it is kept in files.
#[test]
fn output_locking_round_trips_and_keeps_values_in_range() {
    let mut spec: EngineSpec = ramp_engine(OutOfRange::Clamp).spec().clone();
    spec.outputs[0].lock_range = true;
    let locked = Engine::from_spec(spec).unwrap();
    let free = ramp_engine(OutOfRange::Clamp);
    for x in [0.0, 0.25, 0.5, 1.0] {
        let v = locked.evaluate(&[x]).unwrap();
        assert_eq!(v, free.evaluate(&[x]).unwrap());
        assert!((0.0..=1.0).contains(&v[0]));
    }
    let ron = locked.to_string_as(FileFormat::Ron).unwrap();
    assert!(ron.contains("lock_range: true"), "{ron}");
    assert_eq!(
        Engine::from_str_as(FileFormat::Ron, &ron).unwrap().spec(),
        locked.spec()
    );
    let fll = locked.to_string_as(FileFormat::Fll).unwrap();
    assert!(
        Engine::from_str_as(FileFormat::Fll, &fll)
            .unwrap()
            .outputs()[0]
            .lock_range
    );
    let e = locked.to_string_as(FileFormat::Fis).unwrap_err();
    assert!(e.to_string().contains("output `y`"), "{e}");
}

/// Open shoulders: a RON file writes and reads `-inf`/`inf` vertices, `.fll` as well, and
/// the engine evaluates them as fuzzylite does (1 on the open side).
#[test]
fn infinite_vertices_in_files() {
    let inf = f64::INFINITY;
    let engine = Engine::builder()
        .input(
            InputVariable::new("x", 0.0, 5.0)
                .term("low", tri(-inf, 0.0, 2.5))
                .term("high", Trapezoid::new(2.0, 4.0, inf, inf).unwrap()),
        )
        .output(
            OutputVariable::new("y", 0.0, 1.0)
                .term("lo", tri(0.0, 0.0, 1.0))
                .term("hi", tri(0.0, 1.0, 1.0))
                .fallback(Fallback::Value(0.5)),
        )
        .rule("if x is low then y is lo")
        .rule("if x is high then y is hi")
        .build()
        .unwrap();
    let ron = engine.to_string_as(FileFormat::Ron).unwrap();
    assert!(ron.contains("a: -inf"), "{ron}");
    assert!(ron.contains("d: inf"), "{ron}");
    let back = Engine::from_str_as(FileFormat::Ron, &ron).unwrap();
    assert_eq!(back.spec(), engine.spec());
    let fll = engine.to_string_as(FileFormat::Fll).unwrap();
    assert!(fll.contains("term: low Triangle -inf 0.0 2.5"), "{fll}");
    let back = Engine::from_str_as(FileFormat::Fll, &fll).unwrap();
    assert_eq!(back.inputs()[0].terms, engine.inputs()[0].terms);
    let mut s = engine.scratch();
    engine.evaluate_into(&[0.0], &mut s, &mut [0.0]).unwrap();
    assert_eq!(s.firing_strengths(), &[1.0, 0.0]);
    engine.evaluate_into(&[5.0], &mut s, &mut [0.0]).unwrap();
    assert_eq!(s.firing_strengths(), &[0.0, 1.0]);
    // MATLAB's trimf divides by b − a: NaN at an infinite foot, so a .fis cannot hold it.
    let e = engine.to_string_as(FileFormat::Fis).unwrap_err();
    assert!(e.to_string().contains("term `low` of `x`"), "{e}");
    // A wrong-side infinity is a typed error placed in the file.
    let bad = ron.replacen("a: -inf", "a: inf", 1);
    let e = Engine::from_str_as(FileFormat::Ron, &bad).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("low") && text.contains("inf"), "{text}");
    assert!(e.location().is_some(), "{text}");
}
