//! Fixed-step integrators for ẋ = f(t, x); they know nothing about quadrotors.
//!
//! | integrator | order | formula |
//! |---|---|---|
//! | [`Euler`] | 1 | x₁ = x₀ + h f(t₀, x₀) |
//! | [`Rk4`] | 4 | classical Runge–Kutta, Butcher tableau c = (0, ½, ½, 1), b = (⅙, ⅓, ⅓, ⅙) |

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// One fixed step of an explicit integrator; any input is held constant over the step (ZOH).
pub trait Integrator {
    /// Advances `x` at time `t` by `dt` under `f(t, x)`.
    fn step<const N: usize, F>(
        &self,
        f: F,
        t: f64,
        x: &SVector<f64, N>,
        dt: f64,
    ) -> SVector<f64, N>
    where
        F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>;
}

/// Explicit (forward) Euler, order 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Euler;

/// Classical fourth-order Runge–Kutta.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Rk4;

impl Integrator for Euler {
    fn step<const N: usize, F>(
        &self,
        mut f: F,
        t: f64,
        x: &SVector<f64, N>,
        dt: f64,
    ) -> SVector<f64, N>
    where
        F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
    {
        x + f(t, x) * dt
    }
}

impl Integrator for Rk4 {
    fn step<const N: usize, F>(
        &self,
        mut f: F,
        t: f64,
        x: &SVector<f64, N>,
        dt: f64,
    ) -> SVector<f64, N>
    where
        F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
    {
        // Butcher tableau of the classical RK4 (Kutta 1901): c = (0, 1/2, 1/2, 1),
        // a21 = a32 = 1/2, a43 = 1, b = (1/6, 1/3, 1/3, 1/6).
        let h2 = 0.5 * dt;
        let k1 = f(t, x);
        let k2 = f(t + h2, &(x + k1 * h2));
        let k3 = f(t + h2, &(x + k2 * h2));
        let k4 = f(t + dt, &(x + k3 * dt));
        x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0)
    }
}

/// Integrator choice in a scenario file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum IntegratorKind {
    /// [`Euler`].
    Euler,
    /// [`Rk4`] (default, docs/PAPER.md §7).
    #[default]
    Rk4,
}

impl Integrator for IntegratorKind {
    fn step<const N: usize, F>(&self, f: F, t: f64, x: &SVector<f64, N>, dt: f64) -> SVector<f64, N>
    where
        F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
    {
        match self {
            Self::Euler => Euler.step(f, t, x, dt),
            Self::Rk4 => Rk4.step(f, t, x, dt),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    /// Global error at t = 1 of ẋ = −x, x(0) = 1.
    fn error<I: Integrator>(i: &I, n: usize) -> f64 {
        let dt = 1.0 / n as f64;
        let mut x = Vector1::new(1.0);
        for k in 0..n {
            x = i.step(|_, x| -x, k as f64 * dt, &x, dt);
        }
        (x[0] - (-1.0f64).exp()).abs()
    }

    #[test]
    fn rk4_error_ratio_is_16_when_dt_halves() {
        let r = error(&Rk4, 50) / error(&Rk4, 100);
        assert!((r - 16.0).abs() < 0.5, "ratio {r}");
    }

    #[test]
    fn euler_error_ratio_is_2_when_dt_halves() {
        let r = error(&Euler, 500) / error(&Euler, 1000);
        assert!((r - 2.0).abs() < 0.05, "ratio {r}");
    }

    #[test]
    fn time_dependent_rhs_sees_stage_times() {
        // ẋ = 3t², exact over one step for RK4 (Simpson's rule is exact for cubics).
        let x = Rk4.step(
            |t, _| Vector1::new(3.0 * t * t),
            1.0,
            &Vector1::new(1.0),
            0.5,
        );
        assert!((x[0] - 1.5f64.powi(3)).abs() < 1e-14);
    }
}
