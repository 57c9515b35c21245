//! Both controllers on Simulation 2 over 20 seeds and both noise readings; Table 4 (docs/PAPER.md §8.2).

// Helpers outside #[test] fns may unwrap too: a failure is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use quadrotor::study::{FINAL_DISTANCE_MAX_A, FINAL_DISTANCE_MAX_B, Table4, Verdict, table4};
use quadrotor::{NoiseReading, Scenario};

const SEEDS: u64 = 20;

fn print(t: &Table4) {
    println!(
        "Table 4, {} over {} seeds (true attitude, rad):",
        t.scenario,
        t.seeds.len()
    );
    println!(
        "  row        | fuzzy (ours)        | PD (ours)           | % change [95 % CI]     | paper fz / PD / %      | verdict"
    );
    for r in &t.rows {
        println!(
            "  {:<10} | {:+.4} ± {:.4} | {:+.4} ± {:.4} | {:+6.1} [{:+6.1}, {:+6.1}] | {:+.4} / {:+.4} / {:4.1} | {:?}",
            r.label,
            r.fuzzy.mean,
            r.fuzzy.std,
            r.pd.mean,
            r.pd.std,
            r.change,
            r.change_ci[0],
            r.change_ci[1],
            r.paper.fuzzy,
            r.paper.pd,
            r.paper.change,
            r.verdict
        );
    }
    let (pd, fz) = t.final_distance();
    let sat_pd: f64 =
        t.runs.iter().map(|r| r.0.saturation_fraction).sum::<f64>() / t.runs.len() as f64;
    let sat_fz: f64 =
        t.runs.iter().map(|r| r.1.saturation_fraction).sum::<f64>() / t.runs.len() as f64;
    println!(
        "  final distance PD {:.4} ± {:.4} m, fuzzy {:.4} ± {:.4} m; saturation PD {sat_pd:.4}, fuzzy {sat_fz:.4}",
        pd.mean, pd.std, fz.mean, fz.std
    );
}

#[test]
fn both_reach_the_goal_and_table_4_is_produced_for_both_readings() {
    for (reading, tol) in [
        (NoiseReading::A, FINAL_DISTANCE_MAX_A),
        (NoiseReading::B, FINAL_DISTANCE_MAX_B),
    ] {
        let t = table4(&Scenario::simulation2(reading), SEEDS).unwrap();
        print(&t);
        assert_eq!(t.rows.len(), 6);
        assert_eq!(t.runs.len(), SEEDS as usize);
        // Both reach the goal: seed mean of ‖p − goal‖ at T below 20 cm (a) / 2 cm (b).
        let (pd, fz) = t.final_distance();
        assert!(
            pd.mean < tol && fz.mean < tol,
            "{reading:?}: PD {pd:?}, fuzzy {fz:?}"
        );
        if reading == NoiseReading::B {
            // Reading (b) is nearly noise-free: every seed must be within 2 cm.
            assert!(
                t.runs
                    .iter()
                    .all(|r| r.0.final_distance < tol && r.1.final_distance < tol)
            );
        }
        for r in t.rows.iter().chain(&t.rows_measured) {
            assert!(
                r.change.is_finite() && r.change_ci[0] <= r.change_ci[1],
                "{r:?}"
            );
        }
        // The one Table-4 claim docs/PAPER.md expects to reproduce robustly (§8.2, prototype
        // −53 % / −41 %): the fuzzy yaw mean and std are below the PD's. The other rows are
        // recorded (printed above) and judged in the report, not asserted.
        for r in &t.rows[4..6] {
            assert_eq!(r.verdict, Verdict::Holds, "{r:?}");
        }
    }
}
