//! Model checks of docs/PAPER.md §8.4 that guard the errata.

// Helpers outside #[test] fns may unwrap too: a failure is a test failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{Matrix3, SVector, Vector3};
use quadrotor::model::{
    Actuation, Command, Dynamics, GyroSign, Mixer, NewtonEuler, PaperForm, QuadrotorParams,
    RotorLimits, State, rotation,
};
use quadrotor::{Integrator, Rk4};

fn params() -> QuadrotorParams {
    QuadrotorParams::os4()
}

fn mixer() -> Mixer {
    Mixer::new(&params(), &RotorLimits::default()).unwrap()
}

/// Actuation produced by given rotor speeds (eq. (15)).
fn from_speeds(speeds: [f64; 4]) -> Actuation {
    let command = mixer().forward(&speeds.map(|w| w * w));
    Actuation {
        command,
        speeds,
        signed_speed: speeds[0] - speeds[1] + speeds[2] - speeds[3],
        saturated: false,
    }
}

fn full() -> NewtonEuler {
    NewtonEuler {
        params: params(),
        gyro_sign: GyroSign::Consistent,
    }
}

fn paper() -> PaperForm {
    PaperForm {
        params: params(),
        gyro_sign: GyroSign::Consistent,
    }
}

fn deriv(state: &State, act: &Actuation) -> (SVector<f64, 12>, SVector<f64, 12>) {
    let x = state.to_vector();
    (
        full().derivative(0.0, &x, act),
        paper().derivative(0.0, &x, act),
    )
}

#[test]
fn hover_is_an_equilibrium() {
    let h = params().hover_speed();
    let s = State::at_rest(Vector3::new(1.0, -2.0, 3.0), 0.7);
    for d in <[_; 2]>::from(deriv(&s, &from_speeds([h; 4]))) {
        assert!(d.norm() < 1e-12, "{d}");
    }
}

#[test]
fn mixer_round_trip_is_exact_when_unsaturated() {
    let m = mixer();
    for c in [
        Command {
            u1: 6.4,
            u2: 0.3,
            u3: -0.2,
            u4: 0.01,
        },
        Command {
            u1: 8.0,
            u2: -1.0,
            u3: 1.5,
            u4: -0.02,
        },
        Command {
            u1: 5.0,
            u2: 0.0,
            u3: 0.0,
            u4: 0.0,
        },
    ] {
        let a = m.mix(&c);
        assert!(!a.saturated);
        let back = a.command;
        for (x, y) in c.to_array().iter().zip(back.to_array()) {
            assert!(
                (x - y).abs() < 1e-12 * x.abs().max(1.0),
                "{c:?} -> {back:?}"
            );
        }
    }
}

#[test]
fn clamp_limits_rotor_speeds_and_off_passes_u_through() {
    let c = Command {
        u1: 30.0,
        u2: 0.0,
        u3: 0.0,
        u4: 0.0,
    };
    let a = mixer().mix(&c);
    assert!(a.saturated);
    let max = 2f64.sqrt() * params().hover_speed();
    assert!(a.speeds.iter().all(|&w| (w - max).abs() < 1e-9));
    assert!((a.command.u1 - 2.0 * params().mass * params().gravity).abs() < 1e-9);
    let off = RotorLimits {
        saturation: quadrotor::Saturation::Off,
        ..RotorLimits::default()
    };
    let a = Mixer::new(&params(), &off).unwrap().mix(&c);
    assert!(a.saturated && a.command == c);
}

#[test]
fn per_rotor_signs() {
    let h = params().hover_speed();
    let s = State::default();
    // Ω4 ↑ ⇒ ṗ > 0 (eq. (7) row 1).
    for d in <[_; 2]>::from(deriv(&s, &from_speeds([h, h, h, h + 10.0]))) {
        assert!(d[9] > 0.0 && d[10].abs() < 1e-12);
    }
    // Ω3 ↑ ⇒ q̇ > 0 (row 2).
    for d in <[_; 2]>::from(deriv(&s, &from_speeds([h, h, h + 10.0, h]))) {
        assert!(d[10] > 0.0 && d[9].abs() < 1e-12);
    }
    // Ω2 = Ω4 ↑, Ω1 = Ω3 ↓ at constant U1 ⇒ ṙ > 0 (row 3, eq. (11) corrected sign).
    let (up, down) = ((h * h + 500.0).sqrt(), (h * h - 500.0).sqrt());
    let act = from_speeds([down, up, down, up]);
    assert!((act.command.u1 - params().mass * params().gravity).abs() < 1e-9);
    for d in <[_; 2]>::from(deriv(&s, &act)) {
        assert!(d[11] > 0.0);
        assert!((d[11] - act.command.u4 / params().inertia.z).abs() < 1e-12);
        assert!(d[5].abs() < 1e-12);
    }
}

#[test]
fn thrust_direction_guards_eqs_12_and_23() {
    let h = params().hover_speed();
    let act = from_speeds([h; 4]);
    let mut s = State::default();
    s.attitude.y = 0.1; // θ > 0 ⇒ ẍ > 0
    for d in <[_; 2]>::from(deriv(&s, &act)) {
        assert!(d[3] > 0.0 && d[4].abs() < 1e-12, "{d}");
    }
    s.attitude = Vector3::new(0.1, 0.0, 0.0); // φ > 0 ⇒ ÿ < 0
    for d in <[_; 2]>::from(deriv(&s, &act)) {
        assert!(d[4] < 0.0 && d[3].abs() < 1e-12, "{d}");
    }
    // The printed eq. (12) would give ẍ = 0 at φ = ψ = 0 for any θ; the corrected one is g tan θ.
    s.attitude = Vector3::new(0.0, 0.3, 0.0);
    let (d, _) = deriv(&s, &act);
    assert!((d[3] - 9.81 * 0.3f64.sin()).abs() < 1e-12);
}

fn unskew(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) * 0.5
}

#[test]
fn euler_kinematics_match_finite_differences_of_r() {
    for (eta, omega) in [
        (Vector3::new(0.3, -0.4, 1.2), Vector3::new(0.7, -0.2, 0.5)),
        (Vector3::new(-1.0, 0.8, -2.5), Vector3::new(-0.3, 1.1, -0.9)),
    ] {
        let s = State {
            attitude: eta,
            body_rates: omega,
            ..State::default()
        };
        let eta_dot = s.euler_rates();
        let h = 1e-6;
        let r_dot = (rotation(&(eta + eta_dot * h)) - rotation(&(eta - eta_dot * h))) / (2.0 * h);
        let w = unskew(&(rotation(&eta).transpose() * r_dot));
        assert!((w - omega).norm() < 1e-8, "{w} vs {omega}");
    }
}

/// Torque-free body, no rotors: I ω̇ = −ω × Iω.
fn torque_free(inertia: Vector3<f64>, dt: f64, t_end: f64) -> (State, State) {
    let model = NewtonEuler {
        params: QuadrotorParams {
            inertia,
            ..params()
        },
        gyro_sign: GyroSign::Consistent,
    };
    let act = Actuation::default();
    let s0 = State {
        attitude: Vector3::new(0.1, -0.05, 0.3),
        body_rates: Vector3::new(0.3, -0.2, 2.0),
        ..State::default()
    };
    let mut x = s0.to_vector();
    let n = (t_end / dt).round() as usize;
    for k in 0..n {
        x = Rk4.step(|t, x| model.derivative(t, x, &act), k as f64 * dt, &x, dt);
    }
    (s0, State::from_vector(&x))
}

#[test]
fn torque_free_body_conserves_momentum_and_energy() {
    let inertia = Vector3::new(7.5e-3, 9.0e-3, 1.3e-2); // asymmetric, so all couplings act
    let i = Matrix3::from_diagonal(&inertia);
    let (s0, s1) = torque_free(inertia, 1e-3, 10.0);
    let momentum = |s: &State| s.rotation() * i * s.body_rates;
    let energy = |s: &State| 0.5 * s.body_rates.dot(&(i * s.body_rates));
    let dl = (momentum(&s1) - momentum(&s0)).norm();
    let de = (energy(&s1) - energy(&s0)).abs();
    assert!(dl < 1e-9, "ΔL = {dl:e}");
    assert!(de < 1e-9, "ΔE = {de:e}");
    // Gravity still acts on the translation: free fall.
    assert!((s1.position.z + 0.5 * 9.81 * 100.0).abs() < 1e-6);
}

#[test]
fn rk4_error_ratio_on_the_rigid_body_is_16() {
    let inertia = Vector3::new(7.5e-3, 9.0e-3, 1.3e-2);
    let (_, reference) = torque_free(inertia, 0.5e-3, 2.0);
    let err = |dt| (torque_free(inertia, dt, 2.0).1.to_vector() - reference.to_vector()).norm();
    let (e1, e2) = (err(0.04), err(0.02));
    let ratio = e1 / e2;
    assert!(
        (ratio - 16.0).abs() < 1.5,
        "ratio {ratio} ({e1:e} / {e2:e})"
    );
}

#[test]
fn gyroscopic_sign() {
    let h = params().hover_speed();
    // Rotors 1, 3 faster ⇒ Ω_s > 0; positive roll rate p.
    let act = from_speeds([h + 20.0, h, h + 20.0, h]);
    assert!(act.signed_speed > 0.0);
    let s = State {
        body_rates: Vector3::new(0.5, 0.0, 0.0),
        ..State::default()
    };
    let no_rotor = QuadrotorParams {
        rotor_inertia: 0.0,
        ..params()
    };
    let x = s.to_vector();
    let expected = params().rotor_inertia * act.signed_speed * 0.5 / params().inertia.y;
    for (gyro, sign) in [(GyroSign::Consistent, 1.0), (GyroSign::PaperLiteral, -1.0)] {
        let with = NewtonEuler {
            params: params(),
            gyro_sign: gyro,
        }
        .derivative(0.0, &x, &act);
        let without = NewtonEuler {
            params: no_rotor,
            gyro_sign: gyro,
        }
        .derivative(0.0, &x, &act);
        assert!((with[10] - without[10] - sign * expected).abs() < 1e-12);
        let with = PaperForm {
            params: params(),
            gyro_sign: gyro,
        }
        .derivative(0.0, &x, &act);
        let without = PaperForm {
            params: no_rotor,
            gyro_sign: gyro,
        }
        .derivative(0.0, &x, &act);
        assert!((with[10] - without[10] - sign * expected).abs() < 1e-12);
    }
    assert!(expected > 0.0);
}
