//! Every number the study quotes from Erginer & Altuğ, each with where the paper prints it,
//! and docs/PAPER.md's reference values printed beside ours (docs/PAPER.md §8).
//!
//! | item | paper source |
//! |---|---|
//! | [`TABLE4`] | Table 4 (Simulation 2, attitude mean and std under noise, "% change") |
//! | [`TABLE5`] | Table 5 (qualitative comparison) |
//! | [`SIMULATION1_REACH`] | §4 and Fig. 5 ("both reach the goal in 7.1 s") |
//! | [`PD_SIMULATION1`], [`PD_SIMULATION2`], [`PD_STAND`] | §4, Table 4, §5; docs/PAPER.md §8 references |

use crate::model::StateField;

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

/// One row of the paper's Table 4: what it measures and the printed numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table4Entry {
    /// e.g. `"pitch mean"`.
    pub label: &'static str,
    /// Roll, Pitch or Yaw.
    pub field: StateField,
    /// Mean or std.
    pub statistic: Statistic,
    /// The printed numbers.
    pub paper: PaperRow,
    /// Where they are printed.
    pub source: &'static str,
}

const fn t4(
    label: &'static str,
    field: StateField,
    statistic: Statistic,
    fuzzy: f64,
    pd: f64,
    change: f64,
) -> Table4Entry {
    Table4Entry {
        label,
        field,
        statistic,
        paper: PaperRow { fuzzy, pd, change },
        source: "Erginer & Altuğ, Table 4",
    }
}

/// The paper's Table 4 in its row order (rad), with the printed "% change".
pub const TABLE4: [Table4Entry; 6] = [
    t4(
        "pitch mean",
        StateField::Pitch,
        Statistic::Mean,
        7.4e-4,
        -1.4e-3,
        47.1,
    ),
    t4(
        "pitch std",
        StateField::Pitch,
        Statistic::Std,
        0.073,
        0.076,
        3.9,
    ),
    t4(
        "roll mean",
        StateField::Roll,
        Statistic::Mean,
        2.9e-4,
        1.9e-3,
        84.7,
    ),
    t4(
        "roll std",
        StateField::Roll,
        Statistic::Std,
        0.044,
        0.046,
        4.3,
    ),
    t4(
        "yaw mean",
        StateField::Yaw,
        Statistic::Mean,
        0.0083,
        0.0483,
        82.8,
    ),
    t4(
        "yaw std",
        StateField::Yaw,
        Statistic::Std,
        0.0811,
        0.17,
        52.2,
    ),
];

/// One row of the paper's Table 5 as printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Table5Entry {
    /// The criterion, e.g. `"Steady state error"`.
    pub criterion: &'static str,
    /// The PD column.
    pub pd: &'static str,
    /// The fuzzy column.
    pub fuzzy: &'static str,
    /// Where it is printed.
    pub source: &'static str,
}

const fn t5(criterion: &'static str, pd: &'static str, fuzzy: &'static str) -> Table5Entry {
    Table5Entry {
        criterion,
        pd,
        fuzzy,
        source: "Erginer & Altuğ, Table 5",
    }
}

/// Erginer & Altuğ Table 5 (qualitative) as printed.
pub const TABLE5: [Table5Entry; 6] = [
    t5("Steady state error", "Good", "Good"),
    t5("Tracking performance", "Good", "Good"),
    t5("Disturbance rejection", "Good", "Better"),
    t5("Requiring modelling", "Yes", "No"),
    t5("Computation time", "Small", "Moderate"),
    t5("Ease of tuning", "Moderate", "Simple and verbal"),
];

/// A number the paper states in its text or a figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stated {
    /// The value, in the unit of `what`.
    pub value: f64,
    /// What it is.
    pub what: &'static str,
    /// Where the paper states it.
    pub source: &'static str,
}

/// Simulation 1: both controllers reach the goal in 7.1 s.
pub const SIMULATION1_REACH: Stated = Stated {
    value: 7.1,
    what: "Simulation 1: time for both controllers to reach the goal [s]",
    source: "Erginer & Altuğ §4, Fig. 5",
};

/// One row of a "PD vs paper" table: the metric, the paper's number (as printed, `-` when the
/// paper gives none) and docs/PAPER.md's reference or acceptance bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Expected {
    /// The metric, as the table's first column.
    pub metric: &'static str,
    /// The paper's number as printed, or `-`.
    pub paper: &'static str,
    /// docs/PAPER.md's reference value or bound.
    pub reference: &'static str,
    /// Where the paper number is printed (empty when there is none).
    pub source: &'static str,
}

const fn ex(
    metric: &'static str,
    paper: &'static str,
    reference: &'static str,
    source: &'static str,
) -> Expected {
    Expected {
        metric,
        paper,
        reference,
        source,
    }
}

/// PD on Simulation 1 (`paper_symmetric`).
pub const PD_SIMULATION1: [Expected; 6] = [
    ex(
        "reach 5 cm [s]",
        "7.1",
        "7.11 (docs/PAPER.md §8.1)",
        "§4, Fig. 5",
    ),
    ex("reach 2 cm [s]", "-", "8.17", ""),
    ex("ts2% x / y / z [s]", "-", "6.83 / 5.84 / 4.22", ""),
    ex("overshoot z [%]", "-", "4.32", ""),
    ex("yaw settling [s]", "-", "9.85", ""),
    ex("final distance [m]", "-", "< 0.01", ""),
];

/// PD (`paper_literal`) on Simulation 1.
pub const PD_LITERAL_SIMULATION1: [Expected; 1] = [ex(
    "reach 5 cm [s]",
    "7.1",
    "none by 20 s (docs/PAPER.md §8.1)",
    "§4, Fig. 5",
)];

/// PD on Simulation 2: the PD column of Table 4.
pub const PD_SIMULATION2: [Expected; 7] = [
    ex("roll mean [rad]", "1.9e-3", "|.| <= 5e-3", "Table 4"),
    ex("roll std [rad]", "0.046", "0.018 (prototype)", "Table 4"),
    ex("pitch mean [rad]", "-1.4e-3", "|.| <= 5e-3", "Table 4"),
    ex("pitch std [rad]", "0.076", "0.022 (prototype)", "Table 4"),
    ex("yaw mean [rad]", "0.0483", "[0.040, 0.053]", "Table 4"),
    ex("yaw std [rad]", "0.17", "[0.160, 0.185]", "Table 4"),
    ex("final distance [m]", "-", "< 0.2 (a), < 0.02 (b)", ""),
];

/// PD on the test stand (experiment 1, with and without motor lag).
pub const PD_STAND: [Expected; 4] = [
    ex("ts5% [s]", "-", "-", ""),
    ex("overshoot [%]", "-", "< 20", ""),
    ex("|e_ss| at end [deg]", "-", "< 1", ""),
    ex("p-p last 2 s [deg]", "-", "< 1", ""),
];

/// PD on test-stand experiment 4.
pub const PD_STAND_PULSES: [Expected; 1] = [ex("recovery to ±2.5° [s]", "-", "<= 2 (fuzzy)", "")];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_rows_reproduce_their_printed_change() {
        for e in TABLE4 {
            let p = e.paper;
            let c = (p.pd.abs() - p.fuzzy.abs()) / p.pd.abs() * 100.0;
            assert!((c - p.change).abs() < 0.15, "{}: {c}", e.label);
        }
    }

    #[test]
    fn the_pd_vs_paper_rows_quote_table4() {
        // The "paper" column of the Simulation-2 PD table is Table 4's PD column.
        for row in PD_SIMULATION2.iter().filter(|r| r.source == "Table 4") {
            let label = row.metric.trim_end_matches(" [rad]");
            let entry = TABLE4.iter().find(|e| e.label == label);
            let printed: Option<f64> = row.paper.parse().ok();
            assert_eq!(printed, entry.map(|e| e.paper.pd), "{}", row.metric);
        }
        let reach: Option<f64> = PD_SIMULATION1[0].paper.parse().ok();
        assert_eq!(reach, Some(SIMULATION1_REACH.value));
    }
}
