//! The acceptance checks of docs/PAPER.md §8 (issue 5, "Done when"; docs/PAPER.md §8) and their thresholds. The
//! integration tests check the same claims against the same constants.

use super::Findings;
use super::compare::rms_difference;
use super::kind::ControllerKind;
use crate::metrics::{FlightMetrics, peak_to_peak};
use crate::model::StateField;
use crate::report::{Table, fmt_opt};
use crate::trajectory::Trajectory;

/// Simulation 1: the fuzzy reaches 5 cm within 1.3 × the paper's 7.1 s, s.
pub const REACH_5CM_MAX: f64 = 9.2;
/// Simulation 1: the tail (t ≥ [`TAIL_FROM`]) whose peak-to-peak is checked, s.
pub const TAIL_FROM: f64 = 12.0;
/// Simulation 1: largest fuzzy peak-to-peak of x, y, z after [`TAIL_FROM`] (no sustained
/// oscillation), m.
pub const TAIL_PEAK_TO_PEAK_MAX: f64 = 0.02;
/// Simulation 1: the fuzzy yaw settles in at most this fraction of the PD's time.
pub const YAW_SETTLING_RATIO_MAX: f64 = 0.5;
/// Simulation 1 "x, y, z similar": RMS(fuzzy − PD) per axis at most this, m (docs/PAPER.md §8.1).
pub const RMS_DIFFERENCE_MAX: f64 = 0.35;
/// Simulation 1 "similar": the reach times (5 cm) within this of each other, s.
pub const REACH_GAP_MAX: f64 = 2.5;
/// Simulation 2 (a): final distance to the goal below this (seed mean), m (docs/PAPER.md §8.2).
pub const FINAL_DISTANCE_MAX_A: f64 = 0.2;
/// Simulation 2 (b): final distance to the goal below this, m.
pub const FINAL_DISTANCE_MAX_B: f64 = 0.02;
/// Stand experiment 4: recovery to ±5 % (±2.5°) after each pulse within this, s (docs/PAPER.md
/// asks it of the fuzzy; the PD meets it too).
pub const STAND_RECOVERY_MAX: f64 = 2.0;

/// Whether every axis of an RMS difference is within [`RMS_DIFFERENCE_MAX`].
pub(super) fn similar(rms: &[f64; 3]) -> bool {
    rms.iter().all(|r| *r <= RMS_DIFFERENCE_MAX)
}

fn ok(b: bool) -> &'static str {
    if b { "yes" } else { "NO" }
}

/// Largest peak-to-peak of x, y, z over t ≥ [`TAIL_FROM`], m.
fn tail(tr: &Trajectory) -> f64 {
    [StateField::X, StateField::Y, StateField::Z]
        .iter()
        .map(|&fld| {
            let v: Vec<f64> =
                tr.t.iter()
                    .zip(tr.signal(fld))
                    .filter(|(t, _)| **t >= TAIL_FROM)
                    .map(|(_, v)| v)
                    .collect();
            peak_to_peak(&v)
        })
        .fold(0.0, f64::max)
}

fn simulation1(res: &Findings, t: &mut Table) {
    let (Some(p), Some(f)) = (
        res.sim1(ControllerKind::Pd),
        res.sim1(ControllerKind::Fuzzy),
    ) else {
        return;
    };
    let (pm, fm) = (&p.2, &f.2);
    let reach = |m: &FlightMetrics| m.reach[1].unwrap_or(f64::INFINITY);
    t.push_row([
        "Sim 1: reach 5 cm [s]".into(),
        format!("fuzzy ≤ {REACH_5CM_MAX}"),
        format!("{:.2}", reach(pm)),
        format!("{:.2}", reach(fm)),
        ok(reach(fm) <= REACH_5CM_MAX).into(),
    ]);
    t.push_row([
        format!("Sim 1: max peak-to-peak of x, y, z after {TAIL_FROM} s [m]"),
        format!("fuzzy < {TAIL_PEAK_TO_PEAK_MAX}"),
        format!("{:.4}", tail(&p.1)),
        format!("{:.4}", tail(&f.1)),
        ok(tail(&f.1) < TAIL_PEAK_TO_PEAK_MAX).into(),
    ]);
    let ys = |m: &FlightMetrics| m.yaw_settling.unwrap_or(f64::INFINITY);
    t.push_row([
        "Sim 1: yaw settling [s]".into(),
        format!("fuzzy ≤ {YAW_SETTLING_RATIO_MAX} · PD"),
        format!("{:.2}", ys(pm)),
        format!("{:.2}", ys(fm)),
        ok(ys(fm) <= YAW_SETTLING_RATIO_MAX * ys(pm)).into(),
    ]);
    let rms = rms_difference(&p.1, &f.1);
    t.push_row([
        "Sim 1: RMS(fuzzy − PD) x / y / z [m]".into(),
        format!("each ≤ {RMS_DIFFERENCE_MAX}"),
        String::new(),
        format!("{:.3} / {:.3} / {:.3}", rms[0], rms[1], rms[2]),
        ok(similar(&rms)).into(),
    ]);
    let d = (reach(fm) - reach(pm)).abs();
    t.push_row([
        "Sim 1: |reach fuzzy − reach PD| [s]".into(),
        format!("≤ {REACH_GAP_MAX}"),
        String::new(),
        format!("{d:.2}"),
        ok(d <= REACH_GAP_MAX).into(),
    ]);
}

/// The acceptance table, `None` if no check applies to the runs made.
pub(super) fn acceptance(res: &Findings) -> Option<Table> {
    let mut t = Table::new(
        "Acceptance (issue 5 / docs/PAPER.md §8)",
        ["check", "threshold", "PD", "fuzzy", "pass"],
    );
    simulation1(res, &mut t);
    for (name, limit) in [
        ("simulation2a", FINAL_DISTANCE_MAX_A),
        ("simulation2b", FINAL_DISTANCE_MAX_B),
    ] {
        let get = |k| res.final_distance(name, k);
        if let (Some(p), Some(f)) = (get(ControllerKind::Pd), get(ControllerKind::Fuzzy)) {
            let t4 = res.table4.iter().find(|t| t.scenario == name);
            let worst = |pick: fn(&(FlightMetrics, FlightMetrics)) -> f64| {
                t4.map_or(f64::NAN, |t| t.runs.iter().map(pick).fold(0.0, f64::max))
            };
            let (wp, wf) = (worst(|r| r.0.final_distance), worst(|r| r.1.final_distance));
            t.push_row([
                format!("{name}: ‖p − goal‖ at 20 s, mean / worst seed [m]"),
                format!("< {limit}"),
                format!("{:.4} / {wp:.4}", p.mean),
                format!("{:.4} / {wf:.4}", f.mean),
                format!(
                    "mean {}, every seed {}",
                    ok(p.mean < limit && f.mean < limit),
                    ok(wp < limit && wf < limit)
                ),
            ]);
        }
    }
    let worst_recovery = |m: &crate::metrics::StandMetrics| {
        m.disturbances
            .iter()
            .map(|d| d.recovery.unwrap_or(f64::INFINITY))
            .fold(0.0, f64::max)
    };
    if let Some(f) = res.stand("stand_exp4", ControllerKind::Fuzzy) {
        let rec = worst_recovery(f);
        let prec = res
            .stand("stand_exp4", ControllerKind::Pd)
            .map(worst_recovery);
        t.push_row([
            "stand exp 4: worst recovery to ±2.5° [s]".into(),
            format!("fuzzy ≤ {STAND_RECOVERY_MAX}"),
            fmt_opt(prec, 2),
            format!("{rec:.2}"),
            ok(rec <= STAND_RECOVERY_MAX).into(),
        ]);
    }
    (!t.rows.is_empty()).then_some(t)
}
