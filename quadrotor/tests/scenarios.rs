//! Scenario files, configuration errors, divergence and determinism.

// Helpers outside #[test] fns may unwrap too: a failure is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::PathBuf;

use quadrotor::{Error, NoiseReading, PdConfig, PdController, PdGains, Scenario, StandScenario};

fn file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios")
        .join(name)
}

#[test]
fn ron_files_equal_the_constructors() {
    for s in Scenario::all_paper() {
        let loaded = Scenario::from_ron_file(file(&format!("{}.ron", s.name))).unwrap();
        assert_eq!(loaded, s, "{}", s.name);
        assert_eq!(
            Scenario::from_ron_str(&s.to_ron_string().unwrap()).unwrap(),
            s
        );
    }
    for s in StandScenario::all_paper() {
        assert_eq!(
            StandScenario::from_ron_file(file(&format!("{}.ron", s.name))).unwrap(),
            s,
            "{}",
            s.name
        );
    }
}

#[test]
fn config_errors_name_path_line_and_column() {
    let path = std::env::temp_dir().join(format!("quadrotor-bad-{}.ron", std::process::id()));
    std::fs::write(
        &path,
        "(\n    name: \"x\",\n    duration: 1.0,\n    dt: 0.001,\n    dtt: 2,\n)",
    )
    .unwrap();
    let err = Scenario::from_ron_file(&path).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    match &err {
        Error::Config {
            path: p,
            line,
            message,
            ..
        } => {
            assert_eq!(p, &path);
            assert_eq!(*line, 5);
            assert!(message.contains("dtt"), "{message}");
        }
        e => panic!("{e:?}"),
    }
    assert!(
        err.to_string()
            .starts_with(&format!("{}:5:", path.display())),
        "{err}"
    );
    let missing = Scenario::from_ron_file("/nonexistent/scenario.ron").unwrap_err();
    assert!(matches!(missing, Error::Io { ref path, .. } if path.ends_with("scenario.ron")));
}

#[test]
fn invalid_numerics_are_rejected() {
    let mut pd = PdController::paper_symmetric(&Scenario::simulation1().params).unwrap();
    let mut s = Scenario::simulation1();
    s.control = quadrotor::ControlTiming::Sampled { period: 0.0015 };
    assert!(matches!(
        s.run(&mut pd),
        Err(Error::InvalidParameter {
            name: "control.period",
            ..
        })
    ));
    let mut s = Scenario::simulation1();
    s.params.mass = f64::NAN;
    assert!(matches!(
        s.run(&mut pd),
        Err(Error::InvalidParameter { name: "mass", .. })
    ));
}

#[test]
fn divergence_stops_the_run_and_names_the_field() {
    // Negative gains are now refused (issue 14, I5): a derivative gain far too large for the
    // 1 ms step makes the sampled pitch loop unstable instead, and the vehicle blows up.
    let mut cfg = PdConfig::paper_symmetric();
    cfg.pitch = PdGains::new(31.8, 1e5);
    let mut s = Scenario::simulation1();
    s.model.limits.saturation = quadrotor::Saturation::Off;
    let mut pd = PdController::new(cfg, &s.params, "unstable").unwrap();
    match s.run(&mut pd) {
        Err(Error::Diverged { t, field }) => {
            println!("diverged at t = {t} s in {field}");
            assert!(t > 0.0 && t < 20.0, "{t}");
            assert!(
                quadrotor::StateField::ALL.iter().any(|f| f.name() == field)
                    || field.starts_with("command"),
                "{field}"
            );
        }
        other => panic!("expected divergence, got {:?}", other.map(|t| t.len())),
    }
    let mut s = Scenario::simulation1();
    s.initial.attitude.y = f64::NAN;
    assert!(matches!(
        s.run(&mut pd),
        Err(Error::Diverged {
            t: 0.0,
            field: "attitude.pitch"
        })
    ));
}

#[test]
fn same_seed_gives_a_bit_identical_trajectory() {
    let s = Scenario::simulation2(NoiseReading::A).with_seed(11);
    let mut pd = PdController::paper_symmetric(&s.params).unwrap();
    let a = s.run(&mut pd).unwrap();
    let b = s.run(&mut pd).unwrap();
    assert!(a == b, "same seed must give identical trajectories");
    let bits = |t: &quadrotor::Trajectory| {
        t.state
            .iter()
            .flat_map(|s| {
                s.to_vector()
                    .iter()
                    .map(|v| v.to_bits())
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&a), bits(&b));
    let c = s.clone().with_seed(12).run(&mut pd).unwrap();
    assert_ne!(bits(&a), bits(&c));
}

#[test]
fn decimation_keeps_every_nth_sample() {
    let mut s = Scenario::simulation1();
    s.duration = 1.0;
    let mut pd = PdController::paper_symmetric(&s.params).unwrap();
    let full = s.run(&mut pd).unwrap();
    s.record_every = 10;
    let dec = s.run(&mut pd).unwrap();
    assert_eq!(dec.len(), 101);
    assert_eq!(dec.state[7], full.state[70]);
    assert_eq!(dec.t[100], 1.0);
}
