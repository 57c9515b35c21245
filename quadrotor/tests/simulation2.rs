//! PD on Simulation 2 with noise reading (a), over 20 seeds (docs/PAPER.md §8.2, Table 4).

// Helpers outside #[test] fns may unwrap too: a failure is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use quadrotor::metrics::mean_std;
use quadrotor::study::{FINAL_DISTANCE_MAX_A, FINAL_DISTANCE_MAX_B};
use quadrotor::{FlightMetrics, NoiseReading, PdController, Scenario};

#[test]
fn yaw_statistics_match_table_4_over_20_seeds() {
    let base = Scenario::simulation2(NoiseReading::A);
    let mut pd = PdController::paper_symmetric(&base.params).unwrap();
    let (mut means, mut stds, mut finals) = (Vec::new(), Vec::new(), Vec::new());
    for seed in 0..20 {
        let m = FlightMetrics::from_trajectory(&base.clone().with_seed(seed).run(&mut pd).unwrap());
        means.push(m.attitude[2].mean);
        stds.push(m.attitude[2].std);
        finals.push(m.final_distance);
    }
    let (mean, std) = (mean_std(&means), mean_std(&stds));
    println!(
        "Simulation 2 (a), PD, 20 seeds: yaw mean = {:.4} ± {:.4} rad, yaw std = {:.4} ± {:.4} rad",
        mean.mean, mean.std, std.mean, std.std
    );
    assert!(
        (0.040..=0.053).contains(&mean.mean),
        "yaw mean {}",
        mean.mean
    );
    assert!((0.160..=0.185).contains(&std.mean), "yaw std {}", std.mean);
    // Digest §8.2 soft check: ‖p − goal‖ < 20 cm at T with noise (a); we check the seed mean
    // (single seeds reach 0.34 m: the held attitude noise makes x/y wander).
    let fin = mean_std(&finals);
    println!(
        "final distance {:.3} ± {:.3} m, max {:.3} m",
        fin.mean,
        fin.std,
        finals.iter().copied().fold(0.0, f64::max)
    );
    assert!(fin.mean < FINAL_DISTANCE_MAX_A, "{finals:?}");
}

#[test]
fn reading_b_and_noise_free_reach_the_goal() {
    let s = Scenario::simulation2(NoiseReading::B);
    let mut pd = PdController::paper_symmetric(&s.params).unwrap();
    let m = FlightMetrics::from_trajectory(&s.run(&mut pd).unwrap());
    assert!(
        m.final_distance < FINAL_DISTANCE_MAX_B,
        "{}",
        m.final_distance
    );
    let mut clean = Scenario::simulation2(NoiseReading::A);
    clean.sensor.noise = None;
    let m = FlightMetrics::from_trajectory(&clean.run(&mut pd).unwrap());
    let reach = m.reach_5cm().unwrap();
    println!("Simulation 2 noise-free reach(5 cm) = {reach:.3} s");
    assert!((reach - 6.8).abs() < 0.2, "{reach}"); // prototype 6.80 s (docs/PAPER.md §8.2)
}
