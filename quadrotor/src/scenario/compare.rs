//! PD versus hybrid fuzzy on the paper's scenarios (issue 5): controller kinds, paired runs and
//! Table 4 over seeds (digest §8).

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

use super::{Scenario, StandScenario};
use crate::control::{Controller, HybridFuzzyPd, PdController, StandFuzzy, StandPd};
use crate::error::Error;
use crate::metrics::{FlightMetrics, MeanStd, StandMetrics, mean_std};
use crate::model::{Disturbance, DisturbanceSchedule};
use crate::model::{QuadrotorParams, StateField};
use crate::trajectory::Trajectory;

/// Which of the two compared controllers, each in the preset the reproduction uses.
///
/// | kind | free flight | test stand |
/// |---|---|---|
/// | `Pd` | [`PdController::paper_symmetric`] | [`StandPd::experiment1`] (K_p 5, K_d 1) |
/// | `Fuzzy` | [`HybridFuzzyPd::reproduction`] (reading B, \|z − z_d\| switch, φ_max 16°) | [`StandFuzzy::experiment2`] (0.01, 0.004) |
///
/// The fuzzy free-flight preset is [`HybridConfig::reproduction`]: `paper_symmetric` with the
/// two knobs the paper leaves unspecified (altitude switch, φ_max) set so that Simulation 1
/// shows the paper's stated outcome (see its docs for the sweep). The literal reading stays
/// available as [`HybridFuzzyPd::paper_symmetric`].
///
/// [`HybridConfig::reproduction`]: crate::control::HybridConfig::reproduction
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ControllerKind {
    /// The corrected PD controller (digest §5.1, §8.3 exp. 1).
    Pd,
    /// The hybrid fuzzy PD controller (digest §5.2–5.4, §8.3 exp. 2), reproduction preset.
    Fuzzy,
}

impl ControllerKind {
    /// Both kinds, PD first.
    pub const ALL: [Self; 2] = [Self::Pd, Self::Fuzzy];

    /// `"PD"` or `"Fuzzy"`.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Pd => "PD",
            Self::Fuzzy => "Fuzzy",
        }
    }

    /// The free-flight controller of this kind for `params`.
    ///
    /// # Errors
    /// As [`PdController::new`] / [`HybridFuzzyPd::new`].
    pub fn flight_controller(self, params: &QuadrotorParams) -> Result<Box<dyn Controller>, Error> {
        Ok(match self {
            Self::Pd => Box::new(PdController::paper_symmetric(params)?),
            Self::Fuzzy => Box::new(HybridFuzzyPd::reproduction(params)?),
        })
    }

    /// The test-stand controller of this kind for a stand with authority `u4_max` (N m).
    ///
    /// # Errors
    /// As [`StandPd::new`] / [`StandFuzzy::new`].
    pub fn stand_controller(self, u4_max: f64) -> Result<Box<dyn Controller>, Error> {
        Ok(match self {
            Self::Pd => Box::new(StandPd::experiment1(u4_max)?),
            Self::Fuzzy => Box::new(StandFuzzy::experiment2(u4_max)?),
        })
    }
}

impl Scenario {
    /// Runs the scenario with the controller of `kind` ([`ControllerKind::flight_controller`]).
    ///
    /// # Errors
    /// As [`Scenario::run`].
    pub fn run_kind(&self, kind: ControllerKind) -> Result<Trajectory, Error> {
        self.run(kind.flight_controller(&self.params)?.as_mut())
    }
}

impl StandScenario {
    /// Experiment 2: fuzzy yaw step 0 → 30°, 10 s (Erginer & Altuğ §5; digest §8.3).
    #[must_use]
    pub fn experiment2() -> Self {
        Self {
            name: "stand_exp2".into(),
            description: "Test stand experiment 2: fuzzy yaw step 0 → 30°".into(),
            target_yaw: 30f64.to_radians(),
            ..Self::experiment1()
        }
    }

    /// The disturbance pulses of this experiment (empty without a schedule).
    #[must_use]
    pub fn events(&self) -> Vec<Disturbance> {
        self.disturbances
            .as_ref()
            .map(DisturbanceSchedule::events)
            .unwrap_or_default()
    }

    /// Runs the experiment with the controller of `kind` ([`ControllerKind::stand_controller`]).
    ///
    /// # Errors
    /// As [`StandScenario::run`].
    pub fn run_kind(&self, kind: ControllerKind) -> Result<Trajectory, Error> {
        self.run(kind.stand_controller(self.stand.u4_max)?.as_mut())
    }
}

/// PD and fuzzy on the same free-flight scenario (same seed, so the same noise sequence).
#[derive(Debug, Clone, PartialEq)]
pub struct FlightComparison {
    /// The PD run.
    pub pd: Trajectory,
    /// The fuzzy run.
    pub fuzzy: Trajectory,
    /// Metrics of the PD run.
    pub pd_metrics: FlightMetrics,
    /// Metrics of the fuzzy run.
    pub fuzzy_metrics: FlightMetrics,
    /// RMS over time of the difference of the x, y, z trajectories (fuzzy − PD), m
    /// (digest §8.1 "similar": ≤ 0.35 m per axis).
    pub rms_difference: [f64; 3],
}

/// Runs `scenario` with both controllers.
///
/// # Errors
/// As [`Scenario::run`].
pub fn compare_flight(scenario: &Scenario) -> Result<FlightComparison, Error> {
    let pd = scenario.run_kind(ControllerKind::Pd)?;
    let fuzzy = scenario.run_kind(ControllerKind::Fuzzy)?;
    let rms_difference = std::array::from_fn(|axis| {
        let n = pd.len().min(fuzzy.len());
        if n == 0 {
            return 0.0;
        }
        let sq: f64 = (0..n)
            .map(|i| (fuzzy.state[i].position[axis] - pd.state[i].position[axis]).powi(2))
            .sum();
        #[allow(clippy::cast_precision_loss)]
        let mean = sq / n as f64;
        mean.sqrt()
    });
    Ok(FlightComparison {
        pd_metrics: FlightMetrics::from_trajectory(&pd),
        fuzzy_metrics: FlightMetrics::from_trajectory(&fuzzy),
        pd,
        fuzzy,
        rms_difference,
    })
}

/// PD and fuzzy on the same test-stand experiment (identical disturbance pulses).
#[derive(Debug, Clone, PartialEq)]
pub struct StandComparison {
    /// The PD run.
    pub pd: Trajectory,
    /// The fuzzy run.
    pub fuzzy: Trajectory,
    /// Metrics of the PD run (IAE and peaks under the pulses of `events`).
    pub pd_metrics: StandMetrics,
    /// Metrics of the fuzzy run.
    pub fuzzy_metrics: StandMetrics,
    /// The disturbance pulses both runs saw.
    pub events: Vec<Disturbance>,
}

/// Runs `scenario` with both stand controllers.
///
/// # Errors
/// As [`StandScenario::run`].
pub fn compare_stand(scenario: &StandScenario) -> Result<StandComparison, Error> {
    let events = scenario.events();
    let pd = scenario.run_kind(ControllerKind::Pd)?;
    let fuzzy = scenario.run_kind(ControllerKind::Fuzzy)?;
    Ok(StandComparison {
        pd_metrics: StandMetrics::from_trajectory(&pd, &events),
        fuzzy_metrics: StandMetrics::from_trajectory(&fuzzy, &events),
        pd,
        fuzzy,
        events,
    })
}

/// Mean or standard deviation (a Table-4 column statistic of one run).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Statistic {
    /// Mean over [0, T].
    Mean,
    /// Population standard deviation over [0, T].
    Std,
}

/// The paper's Table 4 numbers for one row (rad; % change as printed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperRow {
    /// Fuzzy column.
    pub fuzzy: f64,
    /// PD column.
    pub pd: f64,
    /// "% change" column, (|PD| − |Fuzzy|)/|PD|·100.
    pub change: f64,
}

/// Whether a row supports the paper's claim that fuzzy is better (smaller |statistic|).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// The whole 95 % confidence interval of the % change is above 0: fuzzy better.
    Holds,
    /// The whole interval is below 0: PD better, the claim does not hold.
    Contradicted,
    /// The interval contains 0.
    Inconclusive,
}

/// One row of Table 4, over seeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table4Row {
    /// e.g. `"pitch mean"`.
    pub label: &'static str,
    /// Roll, Pitch or Yaw.
    pub field: StateField,
    /// Mean or std.
    pub statistic: Statistic,
    /// The PD statistic: mean ± std over seeds, rad.
    pub pd: MeanStd,
    /// The fuzzy statistic: mean ± std over seeds, rad.
    pub fuzzy: MeanStd,
    /// % change (|PD| − |Fuzzy|)/|PD|·100 of the seed means of the statistic.
    pub change: f64,
    /// 95 % paired percentile-bootstrap interval of `change` over seeds (2000 resamples).
    pub change_ci: [f64; 2],
    /// The paper's numbers.
    pub paper: PaperRow,
    /// Whether the paper's claim holds here.
    pub verdict: Verdict,
}

/// Table 4 (Erginer & Altuğ; digest §8.2) over seeds, PD and fuzzy on the same noise sequences.
#[derive(Debug, Clone, PartialEq)]
pub struct Table4 {
    /// Scenario name (`simulation2a` or `simulation2b`).
    pub scenario: String,
    /// The seeds run.
    pub seeds: Vec<u64>,
    /// The paper's six rows in its order (pitch, roll, yaw; mean, std), true attitude.
    pub rows: Vec<Table4Row>,
    /// The same rows for the measured (noisy) attitude the controllers saw.
    pub rows_measured: Vec<Table4Row>,
    /// Per seed, the PD and fuzzy metrics (final distance, reach times, saturation, …).
    pub runs: Vec<(FlightMetrics, FlightMetrics)>,
}

impl Table4 {
    /// Final distance to the goal over seeds, (PD, fuzzy), m.
    #[must_use]
    pub fn final_distance(&self) -> (MeanStd, MeanStd) {
        let pd: Vec<f64> = self.runs.iter().map(|r| r.0.final_distance).collect();
        let fz: Vec<f64> = self.runs.iter().map(|r| r.1.final_distance).collect();
        (mean_std(&pd), mean_std(&fz))
    }
}

/// The paper's Table 4 in its row order (rad), with the printed "% change".
pub const PAPER_TABLE4: [(&str, StateField, Statistic, PaperRow); 6] = [
    row(
        "pitch mean",
        StateField::Pitch,
        Statistic::Mean,
        7.4e-4,
        -1.4e-3,
        47.1,
    ),
    row(
        "pitch std",
        StateField::Pitch,
        Statistic::Std,
        0.073,
        0.076,
        3.9,
    ),
    row(
        "roll mean",
        StateField::Roll,
        Statistic::Mean,
        2.9e-4,
        1.9e-3,
        84.7,
    ),
    row(
        "roll std",
        StateField::Roll,
        Statistic::Std,
        0.044,
        0.046,
        4.3,
    ),
    row(
        "yaw mean",
        StateField::Yaw,
        Statistic::Mean,
        0.0083,
        0.0483,
        82.8,
    ),
    row(
        "yaw std",
        StateField::Yaw,
        Statistic::Std,
        0.0811,
        0.17,
        52.2,
    ),
];

const fn row(
    label: &'static str,
    field: StateField,
    statistic: Statistic,
    fuzzy: f64,
    pd: f64,
    change: f64,
) -> (&'static str, StateField, Statistic, PaperRow) {
    (label, field, statistic, PaperRow { fuzzy, pd, change })
}

/// Runs `scenario` (Simulation 2a or 2b) with seeds `0..seeds` for both controllers, in
/// parallel over the available cores, and computes Table 4. Deterministic for given inputs.
///
/// # Errors
/// As [`Scenario::run`]; [`Error::InvalidParameter`] for fewer than 2 seeds.
pub fn table4(scenario: &Scenario, seeds: u64) -> Result<Table4, Error> {
    if seeds < 2 {
        #[allow(clippy::cast_precision_loss)]
        return Err(Error::InvalidParameter {
            name: "seeds",
            value: seeds as f64,
            reason: "Table 4 needs at least 2 seeds",
        });
    }
    let seed_list: Vec<u64> = (0..seeds).collect();
    let runs = run_seeds(scenario, &seed_list)?;
    let make = |measured: bool| -> Vec<Table4Row> {
        PAPER_TABLE4
            .iter()
            .map(|&(label, field, statistic, paper)| {
                let pick = |m: &FlightMetrics| {
                    let att = if measured {
                        &m.attitude_measured
                    } else {
                        &m.attitude
                    };
                    let s = att[field.index() - StateField::Roll.index()];
                    match statistic {
                        Statistic::Mean => s.mean,
                        Statistic::Std => s.std,
                    }
                };
                let pd: Vec<f64> = runs.iter().map(|r| pick(&r.0)).collect();
                let fz: Vec<f64> = runs.iter().map(|r| pick(&r.1)).collect();
                let change = pct_change(&pd, &fz, None);
                let change_ci = bootstrap(&pd, &fz);
                let verdict = if change_ci[0] > 0.0 {
                    Verdict::Holds
                } else if change_ci[1] < 0.0 {
                    Verdict::Contradicted
                } else {
                    Verdict::Inconclusive
                };
                Table4Row {
                    label,
                    field,
                    statistic,
                    pd: mean_std(&pd),
                    fuzzy: mean_std(&fz),
                    change,
                    change_ci,
                    paper,
                    verdict,
                }
            })
            .collect()
    };
    Ok(Table4 {
        scenario: scenario.name.clone(),
        seeds: seed_list,
        rows: make(false),
        rows_measured: make(true),
        runs,
    })
}

/// (|mean PD| − |mean Fz|)/|mean PD|·100 over the samples `idx` (all when `None`).
fn pct_change(pd: &[f64], fz: &[f64], idx: Option<&[usize]>) -> f64 {
    let mean = |v: &[f64]| -> f64 {
        match idx {
            Some(ix) => {
                #[allow(clippy::cast_precision_loss)]
                let n = ix.len() as f64;
                ix.iter().map(|&i| v[i]).sum::<f64>() / n
            }
            None => mean_std(v).mean,
        }
    };
    let (p, f) = (mean(pd).abs(), mean(fz).abs());
    if p == 0.0 {
        return if f == 0.0 { 0.0 } else { f64::NEG_INFINITY };
    }
    (p - f) / p * 100.0
}

/// 95 % percentile-bootstrap interval of [`pct_change`], resampling seeds in pairs.
fn bootstrap(pd: &[f64], fz: &[f64]) -> [f64; 2] {
    const RESAMPLES: usize = 2000;
    let n = pd.len();
    let mut rng = StdRng::seed_from_u64(0x007A_B1E4);
    let mut idx = vec![0; n];
    let mut stats: Vec<f64> = (0..RESAMPLES)
        .map(|_| {
            for slot in &mut idx {
                *slot = rng.random_range(0..n);
            }
            pct_change(pd, fz, Some(&idx))
        })
        .collect();
    stats.sort_by(f64::total_cmp);
    [stats[RESAMPLES / 40], stats[RESAMPLES - 1 - RESAMPLES / 40]]
}

/// Both controllers on every seed, spread over the available threads; results in seed order.
fn run_seeds(
    scenario: &Scenario,
    seeds: &[u64],
) -> Result<Vec<(FlightMetrics, FlightMetrics)>, Error> {
    let threads = std::thread::available_parallelism()
        .map_or(1, std::num::NonZeroUsize::get)
        .clamp(1, seeds.len().max(1));
    let one = |seed: u64| -> Result<(FlightMetrics, FlightMetrics), Error> {
        let s = scenario.clone().with_seed(seed);
        let pd = FlightMetrics::from_trajectory(&s.run_kind(ControllerKind::Pd)?);
        let fz = FlightMetrics::from_trajectory(&s.run_kind(ControllerKind::Fuzzy)?);
        Ok((pd, fz))
    };
    let chunks: Vec<&[u64]> = seeds.chunks(seeds.len().div_ceil(threads)).collect();
    let results: Vec<Result<Vec<_>, Error>> = std::thread::scope(|scope| {
        let handles: Vec<_> = chunks
            .iter()
            .map(|chunk| scope.spawn(move || chunk.iter().map(|&s| one(s)).collect()))
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join().unwrap_or(Err(Error::InvalidParameter {
                    name: "table4",
                    value: f64::NAN,
                    reason: "a simulation thread panicked",
                }))
            })
            .collect()
    });
    let mut out = Vec::with_capacity(seeds.len());
    for r in results {
        out.extend(r?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_change_follows_the_paper_definition() {
        // Paper yaw mean: (0.0483 − 0.0083)/0.0483 = 82.8 %.
        let c = pct_change(&[0.0483, 0.0483], &[0.0083, 0.0083], None);
        assert!((c - 82.8).abs() < 0.05, "{c}");
        let ci = bootstrap(&[1.0, 1.1, 0.9, 1.0], &[0.5, 0.6, 0.4, 0.5]);
        assert!(ci[0] > 0.0 && ci[1] < 100.0 && ci[0] <= ci[1], "{ci:?}");
    }

    #[test]
    fn paper_rows_reproduce_their_printed_change() {
        for (label, _, _, p) in PAPER_TABLE4 {
            let c = (p.pd.abs() - p.fuzzy.abs()) / p.pd.abs() * 100.0;
            assert!((c - p.change).abs() < 0.15, "{label}: {c}");
        }
    }
}
