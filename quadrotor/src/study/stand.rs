//! The test-stand part of the study: experiments 1–4 (docs/PAPER.md §8.3) and their metrics table.

use super::kind::ControllerKind;
use super::{Plan, Results};
use crate::error::Error;
use crate::metrics::StandMetrics;
use crate::report::{stand_table, trajectory_csv};
use crate::scenario::StandScenario;

/// Experiment 1 (PD), 2 (fuzzy), 3 and 4 (each controller of the plan).
pub(super) fn stand(plan: &Plan, res: &mut Results) -> Result<(), Error> {
    let kinds = plan.kinds();
    let mut runs: Vec<(StandScenario, ControllerKind)> = Vec::new();
    if kinds.contains(&ControllerKind::Pd) {
        runs.push((StandScenario::experiment1(), ControllerKind::Pd));
    }
    if kinds.contains(&ControllerKind::Fuzzy) {
        runs.push((StandScenario::experiment2(), ControllerKind::Fuzzy));
    }
    for s in [StandScenario::experiment3(), StandScenario::experiment4()] {
        runs.extend(kinds.iter().map(|&k| (s.clone(), k)));
    }
    let mut cols: Vec<(String, StandMetrics)> = Vec::new();
    for (s, kind) in runs {
        let traj = s.run_kind(kind)?;
        res.csv(
            format!("{}_{}", s.name, kind.file_tag()),
            trajectory_csv(&traj, plan.csv_every),
        );
        let m = StandMetrics::from_trajectory(&traj, &s.events());
        cols.push((format!("{} {}", s.name, kind.label()), m.clone()));
        res.findings.stand.push((s.name.clone(), kind, m));
        res.findings.runs.push((s.name, kind, traj));
    }
    let refs: Vec<_> = cols.iter().map(|(n, m)| (n.as_str(), m)).collect();
    let mut t = stand_table("Test stand: step and disturbance metrics (degrees)", &refs);
    t.push_note("experiment 4: the same seeded pulse signs for PD and fuzzy");
    res.table(t);
    Ok(())
}
