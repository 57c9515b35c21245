//! Statistics over seeds: summaries with a Student-t confidence interval and the paper's
//! % change.

/// Two-sided 97.5 % quantiles t₀.₉₇₅(df) of Student's t for df = 1…30 (any statistics table,
/// e.g. NIST/SEMATECH e-Handbook §1.3.6.7.2).
const T975: [f64; 30] = [
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
    2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
    2.052, 2.048, 2.045, 2.042,
];

/// The standard normal 97.5 % quantile z₀.₉₇₅.
const Z975: f64 = 1.959_963_984_540_054;

/// Student's t quantile t₀.₉₇₅(df), the half-width factor of a two-sided 95 % interval.
///
/// Tabulated for df ≤ 30; above, the Cornish–Fisher expansion
/// t ≈ z + (z³ + z)/(4 df) + (5z⁵ + 16z³ + 3z)/(96 df²) (error < 1e-3 for df > 30).
/// df = 0 gives +∞ (no interval from one sample).
///
/// # Examples
/// ```
/// use quadrotor::report::student_t_975;
/// assert_eq!(student_t_975(19), 2.093); // 20 seeds
/// assert!((student_t_975(1000) - 1.962).abs() < 1e-3);
/// ```
#[must_use]
pub fn student_t_975(df: usize) -> f64 {
    match df {
        0 => f64::INFINITY,
        1..=30 => T975[df - 1],
        _ => {
            #[allow(clippy::cast_precision_loss)]
            let n = df as f64;
            let z = Z975;
            let (z3, z5) = (z.powi(3), z.powi(5));
            z + (z3 + z) / (4.0 * n) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n)
        }
    }
}

/// Mean, sample standard deviation and 95 % confidence interval of the mean of values over
/// seeds.
///
/// `std` is the sample standard deviation √(Σ(x − x̄)²/(n − 1)) (0 for n = 1), and
/// `ci95 = x̄ ± t₀.₉₇₅(n − 1)·std/√n` (infinite for n = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Number of values.
    pub n: usize,
    /// Mean x̄.
    pub mean: f64,
    /// Sample standard deviation.
    pub std: f64,
    /// 95 % confidence interval (lower, upper) of the mean.
    pub ci95: (f64, f64),
}

impl Summary {
    /// Summarises `values`; `None` if there are none or one is not finite.
    ///
    /// # Examples
    /// ```
    /// use quadrotor::report::Summary;
    /// let s = Summary::of(&[1.0, 2.0, 3.0]).ok_or("empty")?;
    /// assert_eq!((s.mean, s.std), (2.0, 1.0));
    /// let h = 4.303 / 3f64.sqrt(); // t(2)·s/√n
    /// assert!((s.ci95.0 - (2.0 - h)).abs() < 1e-12 && (s.ci95.1 - (2.0 + h)).abs() < 1e-12);
    /// # Ok::<(), &str>(())
    /// ```
    #[must_use]
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() || values.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let n = values.len();
        #[allow(clippy::cast_precision_loss)]
        let nf = n as f64;
        let mean = values.iter().sum::<f64>() / nf;
        let std = if n > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (nf - 1.0)).sqrt()
        } else {
            0.0
        };
        let half = if n > 1 {
            student_t_975(n - 1) * std / nf.sqrt()
        } else {
            f64::INFINITY
        };
        Some(Self {
            n,
            mean,
            std,
            ci95: (mean - half, mean + half),
        })
    }

    /// Half-width of the 95 % confidence interval.
    #[must_use]
    pub fn half_width(&self) -> f64 {
        0.5 * (self.ci95.1 - self.ci95.0)
    }
}
