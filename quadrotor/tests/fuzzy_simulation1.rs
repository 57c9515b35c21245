//! Hybrid fuzzy PD on Simulation 1 against the PD (docs/PAPER.md §8.1 acceptance for the hybrid).

// Helpers outside #[test] fns may unwrap too: a failure is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use quadrotor::control::{AltitudeSwitch, HybridConfig, HybridFuzzyPd, Reading};
use quadrotor::metrics::peak_to_peak;
use quadrotor::study::{
    ControllerKind, REACH_5CM_MAX, REACH_GAP_MAX, RMS_DIFFERENCE_MAX, TAIL_FROM,
    TAIL_PEAK_TO_PEAK_MAX, YAW_SETTLING_RATIO_MAX, compare_flight, rms_difference,
};
use quadrotor::{FlightMetrics, Scenario, StateField, Trajectory};

/// Peak-to-peak of x, y, z and of the distance to the goal over t ≥ `from`, m.
fn tail_peak_to_peak(traj: &Trajectory, from: f64) -> [f64; 4] {
    let keep = |i: &usize| traj.t[*i] >= from;
    let axis = |k: usize| -> f64 {
        let v: Vec<f64> = (0..traj.len())
            .filter(keep)
            .map(|i| traj.state[i].position[k])
            .collect();
        peak_to_peak(&v)
    };
    let d = traj.distance_to_goal();
    let dist: Vec<f64> = (0..traj.len()).filter(keep).map(|i| d[i]).collect();
    [axis(0), axis(1), axis(2), peak_to_peak(&dist)]
}

/// Time at which z first reaches the 0.05 m switching height (the "soft take-off" creep).
fn creep(traj: &Trajectory) -> f64 {
    let z = traj.signal(StateField::Z);
    z.iter()
        .position(|&z| z >= 0.05)
        .map_or(f64::INFINITY, |i| traj.t[i])
}

#[test]
fn converges_yaw_faster_and_stays_similar_to_the_pd() {
    // The default comparison flies the reproduction preset (|z − z_d| switch, φ_max = 16°).
    let c = compare_flight(&Scenario::simulation1()).unwrap();
    assert_eq!(c.fuzzy.controller, "Fuzzy (reproduction)");
    let (pd, fz) = (&c.pd_metrics, &c.fuzzy_metrics);
    let reach_pd = pd.reach_5cm().unwrap();
    let reach_fz = fz.reach_5cm().unwrap();
    let yaw_pd = pd.yaw_settling.unwrap();
    let yaw_fz = fz.yaw_settling.unwrap();
    let ptp = tail_peak_to_peak(&c.fuzzy, TAIL_FROM);
    println!(
        "Simulation 1: reach 5 cm PD {reach_pd:.3} s, fuzzy {reach_fz:.3} s; reach 2 cm PD {:.3?}, fuzzy {:.3?}",
        pd.reach[0], fz.reach[0]
    );
    println!(
        "ts2% x/y/z PD {:.2?}, fuzzy {:.2?}; yaw settling PD {yaw_pd:.3} s, fuzzy {yaw_fz:.3} s (ratio {:.2})",
        pd.settling,
        fz.settling,
        yaw_fz / yaw_pd
    );
    println!(
        "overshoot x/y/z PD {:.1?} %, fuzzy {:.1?} %; z creep to 0.05 m: fuzzy {:.3} s, PD {:.3} s",
        pd.overshoot,
        fz.overshoot,
        creep(&c.fuzzy),
        creep(&c.pd)
    );
    println!(
        "saturation fraction PD {:.5}, fuzzy {:.5}; max tilt PD {:.2}°, fuzzy {:.2}°",
        pd.saturation_fraction,
        fz.saturation_fraction,
        pd.max_tilt.to_degrees(),
        fz.max_tilt.to_degrees()
    );
    println!(
        "RMS difference fuzzy − PD x/y/z = {:.3?} m; fuzzy peak-to-peak after 12 s x/y/z/d = {ptp:?} m",
        c.rms_difference
    );

    // Converges within 5 cm by 7.1 s × 1.3 = 9.2 s, no sustained oscillation after 12 s.
    assert!(reach_fz <= REACH_5CM_MAX, "fuzzy reach {reach_fz}");
    assert!(ptp.iter().all(|&p| p < TAIL_PEAK_TO_PEAK_MAX), "{ptp:?}");
    assert!(fz.final_distance < 0.01, "{}", fz.final_distance);
    // The paper's claim: the fuzzy yaw settles in at most half the PD's time.
    assert!(
        yaw_fz <= YAW_SETTLING_RATIO_MAX * yaw_pd,
        "yaw {yaw_fz} vs PD {yaw_pd}"
    );
    // "x, y, z similar" (docs/PAPER.md §8.1): reach times within 2.5 s of each other, and
    // RMS(fuzzy − PD) ≤ 0.35 m per axis. Measured with the reproduction preset: 0.315 / 0.342 /
    // 0.149 m. What remains is transient shape: the fuzzy x/y modules tilt harder early (10°
    // against 6°) and overshoot 16/20 % (docs/PAPER.md §8.1 expects 9–20 % for this reconstruction).
    assert!((reach_fz - reach_pd).abs() <= REACH_GAP_MAX);
    for (axis, rms) in c.rms_difference.iter().enumerate() {
        assert!(
            *rms <= RMS_DIFFERENCE_MAX,
            "axis {axis}: RMS difference {rms}"
        );
    }
    // The |z − z_d| switch: no take-off creep (z passes 5 cm in ≈ 0.2 s, as the PD does).
    assert!(creep(&c.fuzzy) < 0.5, "creep {}", creep(&c.fuzzy));
    let late = |from: f64| max_late_difference(&c.pd, &c.fuzzy, from);
    println!(
        "max |fuzzy − PD| per axis after 8 s: {:.4} m, after 10 s: {:.4} m, after 12 s: {:.4} m",
        late(8.0),
        late(10.0),
        late(12.0)
    );
    // The curves agree late in the flight. The literal preset meets < 1 cm after 10 s (tested
    // below); the reproduction's φ_max = 16° tilts less, so its y arrives later (reach 2 cm
    // 9.36 s against the PD's 8.17 s) and is still 1.2 cm off at 10 s. Bound: 1.5 cm after
    // 10 s, 1 cm after 12 s.
    assert!(late(10.0) < 0.015, "late difference {}", late(10.0));
    assert!(late(12.0) < 0.01, "late difference {}", late(12.0));
}

/// Largest |fuzzy − PD| over the three axes for t ≥ `from`, m.
fn max_late_difference(pd: &Trajectory, fz: &Trajectory, from: f64) -> f64 {
    (0..pd.len().min(fz.len()))
        .filter(|&i| pd.t[i] >= from)
        .map(|i| (pd.state[i].position - fz.state[i].position).abs().max())
        .fold(0.0, f64::max)
}

#[test]
fn literal_height_switch_records_the_take_off_creep() {
    // The literal reading of the paper (paper_symmetric: altitude switch on z < 0.05 m,
    // φ_max = 20°), kept and reported as the documented deviation (REPRODUCTION.md).
    // Measured: RMS(fuzzy − PD) 0.365 / 0.388 / 0.400 m, reach 5 cm 6.72 s, creep 1.14 s.
    // The whole difference is transient shape, not oscillation or offset. z: the near-ground
    // rule base (scales 20, 20 below z = 0.05 m) holds the climb at ≈ 0.04 m/s for 1.14 s, and
    // then the altitude module limits |ż| to ≈ 0.6 m/s (docs/PAPER.md §5.3); the PD z is a linear
    // ζ = 0.707 loop that reaches 2 m in ≈ 3 s. x, y: 12° of tilt against 6°, overshoot 15/20 %.
    // Bounded loosely (0.42 m) so that a regression shows; the 0.35 m target is met by the
    // reproduction preset (test above).
    let s = Scenario::simulation1();
    let pd = s.run_kind(ControllerKind::Pd).unwrap();
    let mut lit = HybridFuzzyPd::paper_symmetric(&s.params).unwrap();
    assert_eq!(lit.config().altitude_switch, AltitudeSwitch::Height);
    let fz = s.run(&mut lit).unwrap();
    let (mp, mf) = (
        FlightMetrics::from_trajectory(&pd),
        FlightMetrics::from_trajectory(&fz),
    );
    let rms = rms_difference(&pd, &fz);
    let (reach_pd, reach_fz) = (mp.reach_5cm().unwrap(), mf.reach_5cm().unwrap());
    let ptp = tail_peak_to_peak(&fz, TAIL_FROM);
    let late = max_late_difference(&pd, &fz, 10.0);
    println!(
        "paper_symmetric (z < 0.05 m, 20°): RMS {rms:.3?} m, reach 5 cm {reach_fz:.3} s, creep {:.3} s, yaw settling {:.3?} s, after 10 s {late:.4} m",
        creep(&fz),
        mf.yaw_settling
    );
    assert!(rms.iter().all(|r| *r <= 0.42), "{rms:?}");
    assert!(
        rms[2] > RMS_DIFFERENCE_MAX,
        "z RMS {}: the creep deviation went away",
        rms[2]
    );
    assert!((1.0..1.3).contains(&creep(&fz)), "creep {}", creep(&fz));
    assert!(reach_fz <= REACH_5CM_MAX && (reach_fz - reach_pd).abs() <= REACH_GAP_MAX);
    assert!(ptp.iter().all(|&p| p < TAIL_PEAK_TO_PEAK_MAX), "{ptp:?}");
    assert!(mf.yaw_settling.unwrap() <= 0.5 * mp.yaw_settling.unwrap());
    assert!(late < 0.01, "late difference {late}");
}

#[test]
fn sweep_of_the_two_unspecified_knobs() {
    // The sweep behind HybridConfig::reproduction (its docs and REPRODUCTION.md): RMS(fuzzy −
    // PD) per axis and reach 5 cm for the altitude switch × φ_max. 16° is the largest φ_max with
    // every axis ≤ 0.35 m (18° gives y 0.359 m).
    let s = Scenario::simulation1();
    let pd = s.run_kind(ControllerKind::Pd).unwrap();
    let rows: [(AltitudeSwitch, f64, [f64; 3], f64); 5] = [
        (AltitudeSwitch::Height, 20.0, [0.365, 0.388, 0.400], 6.72),
        (AltitudeSwitch::Error, 20.0, [0.363, 0.380, 0.149], 6.52),
        (AltitudeSwitch::Error, 18.0, [0.340, 0.359, 0.149], 6.95),
        (AltitudeSwitch::Error, 16.0, [0.315, 0.342, 0.149], 7.47),
        (AltitudeSwitch::Error, 14.0, [0.288, 0.332, 0.149], 8.07),
    ];
    for (switch, deg, want_rms, want_reach) in rows {
        let cfg = HybridConfig {
            altitude_switch: switch,
            max_tilt: deg.to_radians(),
            ..HybridConfig::paper_symmetric()
        };
        let mut c = HybridFuzzyPd::new(cfg, &s.params, "sweep").unwrap();
        let fz = s.run(&mut c).unwrap();
        let rms = rms_difference(&pd, &fz);
        let reach = FlightMetrics::from_trajectory(&fz).reach_5cm().unwrap();
        println!("{switch:?} {deg}°: RMS {rms:.3?} m, reach 5 cm {reach:.2} s");
        for (got, want) in rms.iter().zip(want_rms) {
            assert!((got - want).abs() < 0.0015, "{switch:?} {deg}°: {rms:?}");
        }
        assert!(
            (reach - want_reach).abs() < 0.015,
            "{switch:?} {deg}°: {reach}"
        );
        if switch == AltitudeSwitch::Height {
            continue;
        }
        assert_eq!(rms.iter().all(|r| *r <= RMS_DIFFERENCE_MAX), deg <= 16.0);
    }
    // The literal switch keeps RMS z at 0.40 m whatever φ_max (the creep dominates).
    for deg in [10.0, 15.0] {
        let cfg = HybridConfig {
            max_tilt: f64::to_radians(deg),
            ..HybridConfig::paper_symmetric()
        };
        let mut c = HybridFuzzyPd::new(cfg, &s.params, "sweep").unwrap();
        let rms = rms_difference(&pd, &s.run(&mut c).unwrap());
        println!("Height {deg}°: RMS {rms:.3?} m");
        assert!(rms[2] > 0.39, "{deg}°: {rms:?}");
    }
    // The preset is the 16° row.
    assert_eq!(
        HybridConfig::reproduction(),
        HybridConfig {
            altitude_switch: AltitudeSwitch::Error,
            max_tilt: 16f64.to_radians(),
            ..HybridConfig::paper_symmetric()
        }
    );
}

#[test]
fn reading_a_and_the_literal_preset_run() {
    // Recorded, not accepted: reading A with the fuzzy-column outer gains is lightly damped
    // (docs/PAPER.md §5.2: 45–60 % overshoot) and the literal pitch scale (10, 3) slows x.
    let s = Scenario::simulation1();
    for (name, cfg) in [
        (
            "reading A",
            HybridConfig {
                reading: Reading::A,
                ..HybridConfig::paper_symmetric()
            },
        ),
        ("paper_literal", HybridConfig::paper_literal()),
    ] {
        let mut fz = HybridFuzzyPd::new(cfg, &s.params, name).unwrap();
        let m = FlightMetrics::from_trajectory(&s.run(&mut fz).unwrap());
        println!(
            "{name}: reach {:.2?}, OS x/y/z {:.1?} %, yaw settling {:.2?} s, final {:.3} m",
            m.reach, m.overshoot, m.yaw_settling, m.final_distance
        );
        assert!(m.final_distance.is_finite());
        assert!(m.max_tilt < 30f64.to_radians());
    }
}
