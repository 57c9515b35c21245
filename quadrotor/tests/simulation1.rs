//! PD `paper_symmetric` on Simulation 1 (docs/PAPER.md §8.1).

// Helpers outside #[test] fns may unwrap too: a failure is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use quadrotor::{
    ControlTiming, FlightMetrics, ModelForm, PdController, Saturation, Scenario, StateField,
    Trajectory,
};

fn run(scenario: &Scenario) -> Trajectory {
    let mut pd = PdController::paper_symmetric(&scenario.params).unwrap();
    scenario.run(&mut pd).unwrap()
}

#[test]
fn reaches_within_5cm_at_7_1_s() {
    let traj = run(&Scenario::simulation1());
    let m = FlightMetrics::from_trajectory(&traj);
    let reach = m.reach_5cm().unwrap();
    println!("Simulation 1 PD: reach(5 cm) = {reach:.3} s, {m:?}");
    assert!((reach - 7.1).abs() <= 0.2, "reach {reach}");
    // Final state (docs/PAPER.md §8.1).
    let last = traj.final_state().unwrap();
    assert!(m.final_distance < 0.01);
    assert!(last.attitude.z.abs() < 0.1f64.to_radians());
    assert!(m.max_tilt < 8f64.to_radians());
    // Altitude step metrics: OS 4.32 ± 0.05 %, ts2% 4.2 ± 0.1 s.
    assert!(
        (m.overshoot[2] - 4.32).abs() < 0.05,
        "OS_z {}",
        m.overshoot[2]
    );
    assert!(
        (m.settling[2].unwrap() - 4.2).abs() < 0.1,
        "ts_z {:?}",
        m.settling[2]
    );
}

#[test]
fn paper_form_model_reaches_at_the_same_time() {
    let mut s = Scenario::simulation1();
    s.model.form = ModelForm::Paper;
    let reach = FlightMetrics::from_trajectory(&run(&s))
        .reach_5cm()
        .unwrap();
    assert!((reach - 7.1).abs() <= 0.2, "reach {reach}");
}

/// z̈ + 2ż + 2(z − 2) = 0, z(0) = 0, ż(0) = 0: z = 2 − 2e^(−t)(cos t + sin t).
fn altitude(t: f64) -> f64 {
    2.0 - 2.0 * (-t).exp() * (t.cos() + t.sin())
}

#[test]
fn altitude_equals_the_analytic_response_while_unsaturated() {
    // Continuous-time control (as a Simulink PD block) and no rotor clamp (with the clamp the
    // first 3 ms saturate): the altitude loop is then exactly linear, eq. (16) corrected.
    let mut s = Scenario::simulation1();
    s.control = ControlTiming::Continuous;
    s.model.limits.saturation = Saturation::Off;
    let traj = run(&s);
    let err = (0..traj.len())
        .map(|i| (traj.state[i].position.z - altitude(traj.t[i])).abs())
        .fold(0.0, f64::max);
    println!("continuous control: max |z − z_analytic| = {err:e} m");
    assert!(err < 1e-6, "{err:e}");
    // With the default 1 kHz zero-order hold and the rotor clamp, the half-sample delay shows.
    let traj = run(&Scenario::simulation1());
    let err = traj
        .t
        .iter()
        .zip(&traj.state)
        .map(|(t, s)| (s.position.z - altitude(*t)).abs())
        .fold(0.0, f64::max);
    println!("1 kHz ZOH, clamp: max |z − z_analytic| = {err:e} m");
    assert!(err < 2e-3, "{err:e}");
}

fn yaw_error_deg(form: ModelForm) -> f64 {
    let mut s = Scenario::simulation1();
    s.model.form = form;
    s.model.limits.saturation = Saturation::Off;
    let iz = s.params.inertia.z;
    let (kp, kd) = (0.008, 0.01); // Erginer & Altuğ, Table 3
    let wn = (kp / iz).sqrt();
    let zeta = kd / (2.0 * (kp * iz).sqrt());
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let psi0 = s.initial.attitude.z;
    let analytic =
        |t: f64| psi0 * (-zeta * wn * t).exp() * ((wd * t).cos() + zeta * wn / wd * (wd * t).sin());
    let traj = run(&s);
    let yaw = traj.signal(StateField::Yaw);
    let err = traj
        .t
        .iter()
        .zip(&yaw)
        .map(|(t, y)| (y - analytic(*t)).abs())
        .fold(0.0, f64::max);
    println!(
        "yaw ({form:?}): ζ = {zeta:.3}, ω_n = {wn:.3}, max error = {:.4}°",
        err.to_degrees()
    );
    assert!((zeta - 0.490).abs() < 0.001 && (wn - 0.784).abs() < 0.001);
    err.to_degrees()
}

#[test]
fn yaw_matches_its_analytic_response_within_0_05_deg() {
    // Paper form: ψ̈ = U4/I_z exactly when I_x = I_y (eq. (11) corrected), 1 kHz ZOH control.
    let err = yaw_error_deg(ModelForm::Paper);
    assert!(err < 0.05, "{err}°");
    // Full model: ψ̇ = (q Sφ + r Cφ)/Cθ couples the tilt path into yaw (≈ 0.24° here).
    let err = yaw_error_deg(ModelForm::Full);
    assert!(err < 0.3, "{err}°");
}

#[test]
fn paper_literal_preset_does_not_reach_within_20_s() {
    // Digest §8.1: with the printed y gains (0.05, 0.05) y does not settle by 20 s.
    let s = Scenario::simulation1();
    let mut pd = PdController::paper_literal(&s.params).unwrap();
    let m = FlightMetrics::from_trajectory(&s.run(&mut pd).unwrap());
    assert_eq!(m.reach_5cm(), None);
}
