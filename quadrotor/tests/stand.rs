//! PD test-stand experiments 1, 3, 4 (docs/PAPER.md §8.3).

// Helpers outside #[test] fns may unwrap too: a failure is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use quadrotor::study::STAND_RECOVERY_MAX;
use quadrotor::{StandMetrics, StandPd, StandScenario};

fn run(s: &StandScenario) -> StandMetrics {
    let mut pd = StandPd::experiment1(s.stand.u4_max).unwrap();
    let traj = s.run(&mut pd).unwrap();
    let events = s
        .disturbances
        .as_ref()
        .map(|d| d.events())
        .unwrap_or_default();
    StandMetrics::from_trajectory(&traj, &events)
}

#[test]
fn experiments_1_and_3_meet_the_thresholds() {
    for s in [StandScenario::experiment1(), StandScenario::experiment3()] {
        let m = run(&s);
        println!("{}: {m:?}", s.name);
        assert!(m.final_error < 1.0, "e_ss {}°", m.final_error);
        assert!(m.overshoot < 20.0, "OS {} %", m.overshoot);
        assert!(
            m.tail_peak_to_peak < 1.0,
            "limit cycle {}°",
            m.tail_peak_to_peak
        );
        assert!(m.settling_5pc.is_some());
    }
}

#[test]
fn experiment_4_pd_recovers_from_every_pulse() {
    let s = StandScenario::experiment4();
    let m = run(&s);
    println!("{}: {m:?}", s.name);
    assert_eq!(m.disturbances.len(), 3);
    for d in &m.disturbances {
        assert!(d.peak > 0.5, "the pulse must be visible: {d:?}");
        assert!(d.recovery.is_some_and(|r| r <= STAND_RECOVERY_MAX), "{d:?}");
    }
    assert!(m.disturbance_iae > 0.0);
    assert!(m.final_error < 1.0);
}
