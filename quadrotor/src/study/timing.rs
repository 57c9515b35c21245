//! The computation-time row of Table 5: criterion's medians (read from its JSON) and a quick
//! in-process timing of one control step.

use std::path::Path;
use std::time::Instant;

use nalgebra::Vector3;

use crate::control::{Controller, HybridFuzzyPd, PdController, Setpoint};
use crate::error::Error;
use crate::model::{QuadrotorParams, State};

/// The median of a criterion benchmark in ns, read from
/// `<criterion_dir>/<group>/<bench>/new/estimates.json` (`median.point_estimate`); `None` if
/// the file is missing or unreadable (run `cargo bench --bench quadrotor`).
#[must_use]
pub fn criterion_median_ns(criterion_dir: &Path, group: &str, bench: &str) -> Option<f64> {
    let path = criterion_dir
        .join(group)
        .join(bench)
        .join("new")
        .join("estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    parse_median(&text)
}

/// `median.point_estimate` of a criterion `estimates.json` text.
#[must_use]
pub fn parse_median(json: &str) -> Option<f64> {
    let after = &json[json.find("\"median\"")?..];
    let key = "\"point_estimate\":";
    let rest = after[after.find(key)? + key.len()..].trim_start();
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')))
        .unwrap_or(rest.len());
    rest[..end].parse().ok().filter(|v: &f64| v.is_finite())
}

/// Median time of `f` over 15 batches of 2000 calls, ns per call (a quick in-process timing,
/// not criterion).
fn quick_time(mut f: impl FnMut()) -> f64 {
    let batch = 2000;
    let mut per_call: Vec<f64> = (0..15)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            t.elapsed().as_secs_f64() * 1e9 / f64::from(batch)
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    per_call[per_call.len() / 2]
}

/// Quick medians of one control step, (PD, hybrid fuzzy PD), ns, at a state away from the set
/// point (both controllers in their compared presets).
///
/// # Errors
/// As [`PdController::paper_symmetric`] / [`HybridFuzzyPd::reproduction`].
pub fn controller_timing() -> Result<(f64, f64), Error> {
    let params = QuadrotorParams::os4();
    let mut pd = PdController::paper_symmetric(&params)?;
    let mut fz = HybridFuzzyPd::reproduction(&params)?;
    let mut state = State::at_rest(Vector3::new(0.5, -0.2, 1.0), 0.3);
    state.body_rates = Vector3::new(0.1, -0.2, 0.05);
    let sp = Setpoint::hold(Vector3::new(3.0, 4.0, 2.0), 0.0);
    let mut sink = 0.0;
    let t_pd = quick_time(|| {
        if let Ok(c) = pd.update(std::hint::black_box(&state), &sp, 0.001) {
            sink += c.u1;
        }
    });
    let t_fz = quick_time(|| {
        if let Ok(c) = fz.update(std::hint::black_box(&state), &sp, 0.001) {
            sink += c.u1;
        }
    });
    std::hint::black_box(sink);
    Ok((t_pd, t_fz))
}
