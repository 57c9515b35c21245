//! Fuzzy yaw controller on the test stand, experiments 2–4, against the PD (docs/PAPER.md §8.3).

// Helpers outside #[test] fns may unwrap too: a failure is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use quadrotor::StandScenario;
use quadrotor::study::{STAND_RECOVERY_MAX, compare_stand};

#[test]
fn experiment_2_meets_the_step_thresholds() {
    let s = StandScenario::experiment2();
    let c = compare_stand(&s).unwrap();
    let m = &c.fuzzy_metrics;
    println!("stand_exp2 fuzzy: {m:?}");
    assert!(m.final_error < 1.0, "e_ss {}°", m.final_error);
    assert!(m.overshoot < 20.0, "OS {} %", m.overshoot);
    assert!(
        m.tail_peak_to_peak < 1.0,
        "limit cycle {}°",
        m.tail_peak_to_peak
    );
    assert!(m.settling_5pc.is_some());
}

#[test]
fn experiment_3_pd_versus_fuzzy() {
    let c = compare_stand(&StandScenario::experiment3()).unwrap();
    let (pd, fz) = (&c.pd_metrics, &c.fuzzy_metrics);
    println!(
        "stand_exp3: ts5% PD {:.3?} s, fuzzy {:.3?} s; OS PD {:.2} %, fuzzy {:.2} %; e_ss PD {:.2e}°, fuzzy {:.2e}°",
        pd.settling_5pc,
        fz.settling_5pc,
        pd.overshoot,
        fz.overshoot,
        pd.final_error,
        fz.final_error
    );
    assert!(fz.final_error < 1.0 && fz.tail_peak_to_peak < 1.0);
    // Holds: OS(fuzzy) ≤ OS(PD) + 5 points.
    assert!(fz.overshoot <= pd.overshoot + 5.0);
    // Digest §8.3 also asks ts5%(fuzzy) ≤ ts5%(PD). It does NOT hold here, and we do not tune it:
    // with the output normalised to the stick (docs/PAPER.md §8.3), the fuzzy surface gives at most
    // |u| = 0.52 with one input saturated (0.444 at the 50° step, e_n = 0.5), while the PD
    // (5 %/deg) saturates at full stick up to 20° of error. The fuzzy accelerates the stand
    // with less than half the torque: no overshoot, but a slower 5 % settling. We record
    // the ratio and bound it so a regression shows.
    let ratio = fz.settling_5pc.unwrap() / pd.settling_5pc.unwrap();
    println!("stand_exp3: ts5% fuzzy/PD = {ratio:.2} (paper: fuzzy 'slightly better')");
    assert!(ratio < 1.6, "{ratio}");
}

#[test]
fn experiment_4_fuzzy_recovers_from_every_pulse_within_2_s() {
    let s = StandScenario::experiment4();
    let c = compare_stand(&s).unwrap();
    assert_eq!(c.events, s.events(), "both controllers see the same pulses");
    assert_eq!(c.events.len(), 3);
    let (pd, fz) = (&c.pd_metrics, &c.fuzzy_metrics);
    for (p, f) in pd.disturbances.iter().zip(&fz.disturbances) {
        println!(
            "pulse at {:.0} s ({:+.4} N m): peak PD {:.2}°, fuzzy {:.2}°; recovery PD {:.3?} s, fuzzy {:.3?} s",
            p.start,
            c.events.iter().find(|e| e.start == p.start).unwrap().torque,
            p.peak,
            f.peak,
            p.recovery,
            f.recovery
        );
        assert!(f.peak > 0.5, "the pulse must be visible: {f:?}");
        assert!(f.recovery.is_some_and(|r| r <= STAND_RECOVERY_MAX), "{f:?}");
    }
    println!(
        "IAE over [3, 14] s: PD {:.3} deg s, fuzzy {:.3} deg s",
        pd.disturbance_iae, fz.disturbance_iae
    );
    assert!(fz.final_error < 1.0);
    // The "better disturbance rejection" checks of docs/PAPER.md §8.3 (IAE_fuzzy ≤ IAE_PD, peak_fuzzy ≤
    // peak_PD) do NOT hold in this reproduction (same cause as experiment 3: less stick
    // authority near zero error: 0.02–0.03 stick/deg against the PD's 0.05). They are
    // reported, not asserted.
}
