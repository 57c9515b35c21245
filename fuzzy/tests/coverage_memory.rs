//! The coverage check's memory is bounded whatever the number of outputs (issue 14, I4):
//! it used to hold one byte per output and grid point (64 outputs × 4 Mi points = 268 MB).

mod common;

use common::counting::{Counting, live_bytes, peak_bytes_since, reset_peak};
use fuzzy::defuzz::{Placement, Sampling};
use fuzzy::term::Triangle;
use fuzzy::{Engine, InputVariable, OutputVariable};

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn coverage_of_64_outputs_on_half_a_million_points_stays_small() {
    const OUTPUTS: usize = 64;
    let low = Triangle::new(0.0, 0.0, 0.5).unwrap();
    let mut builder = Engine::builder()
        .input(InputVariable::new("a", 0.0, 1.0).term("LOW", low))
        .input(InputVariable::new("b", 0.0, 1.0).term("LOW", low));
    for k in 0..OUTPUTS {
        builder = builder
            .output(
                OutputVariable::new(format!("y{k}"), 0.0, 1.0)
                    .term("T", low)
                    .sampling(Sampling::new(2, Placement::Endpoints)),
            )
            .rule(format!("if a is LOW then y{k} is T"));
    }
    let engine = builder.build().unwrap();
    let start = live_bytes();
    reset_peak();
    // 725² = 525 625 grid points: 64 outputs need two passes (63 + 1) of 4 MiB of flags.
    let coverage = engine.coverage(725);
    let peak = peak_bytes_since(start);
    assert_eq!(coverage.evaluated, 725 * 725);
    // Before: 64 × 525 625 flags of one byte = 34 MB. Now at most 4 MiB of bits, plus scratch.
    assert!(peak < 8 << 20, "coverage peaked at {peak} bytes");
    // Every output's gap (a > 0.5, any b) is found, in both passes over the grid.
    assert_eq!(coverage.gaps.len(), OUTPUTS, "{coverage}");
    for (k, gap) in coverage.gaps.iter().enumerate() {
        assert_eq!(
            (gap.output, gap.variable.as_str()),
            (k, format!("y{k}").as_str())
        );
        // 0.5 = 362/724 is a grid point, where LOW is 0.
        assert_eq!(gap.region[0].1, 0.5..=1.0, "{gap}");
        assert_eq!(gap.region[1].1, 0.0..=1.0, "{gap}");
        assert_eq!(gap.points, 363 * 725, "{gap}");
    }
}
