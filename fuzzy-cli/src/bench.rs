//! `fuzzy bench`: nanoseconds per evaluation, timed one evaluation at a time.

use std::time::Instant;

use fuzzy::{Engine, EvalError};

use crate::Failure;
use crate::rows::for_each_row;

/// A fixed pseudo-random point set over the input universes (the same on every run).
fn points(engine: &Engine, count: usize) -> Vec<Vec<f64>> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    (0..count)
        .map(|_| {
            engine
                .inputs()
                .iter()
                .map(|v| {
                    // xorshift64*: enough for spreading points, and dependency-free.
                    state ^= state >> 12;
                    state ^= state << 25;
                    state ^= state >> 27;
                    let u = (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64
                        / (1u64 << 53) as f64;
                    v.range.min + (v.range.max - v.range.min) * u
                })
                .collect()
        })
        .collect()
}

pub fn run(engine: &Engine, rows: Option<&str>, iterations: usize) -> Result<(), Failure> {
    let inputs = match rows {
        None => points(engine, 1024),
        Some(src) => {
            let names: Vec<String> = engine.inputs().iter().map(|v| v.name.clone()).collect();
            let mut v = Vec::new();
            for_each_row(src, names.len(), &names, |n, r| match r {
                Ok(r) => {
                    v.push(r.to_vec());
                    Ok(())
                }
                Err(m) => Err(Failure::Failed(format!("input line {n}: {m}"))),
            })?;
            if v.is_empty() {
                return Err(Failure::Failed("the input file has no rows".into()));
            }
            v
        }
    };
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.outputs().len()];
    for x in &inputs {
        match engine.evaluate_into(x, &mut scratch, &mut out) {
            Ok(()) | Err(EvalError::NoRuleFired { .. }) => {}
            Err(e) => return Err(Failure::failed(e)),
        }
    }
    let bar = crate::progress::bar(iterations, "bench");
    let mut times = Vec::with_capacity(iterations);
    for (k, x) in inputs.iter().cycle().take(iterations).enumerate() {
        let start = Instant::now();
        let r = engine.evaluate_into(x, &mut scratch, &mut out);
        let t = start.elapsed();
        std::hint::black_box((r.is_ok(), &out));
        times.push(u64::try_from(t.as_nanos()).unwrap_or(u64::MAX));
        if k % 4096 == 0 {
            bar.set_position(k as u64);
        }
    }
    bar.finish_and_clear();
    times.sort_unstable();
    let at = |q: f64| times[((times.len() - 1) as f64 * q).round() as usize];
    let mean = times.iter().map(|&t| t as f64).sum::<f64>() / times.len() as f64;
    println!(
        "{}: {} evaluations over {} input rows",
        if engine.name().is_empty() {
            "engine"
        } else {
            engine.name()
        },
        times.len(),
        inputs.len()
    );
    println!(
        "median {} ns, p99 {} ns, mean {mean:.0} ns, min {} ns, max {} ns",
        at(0.5),
        at(0.99),
        times[0],
        times[times.len() - 1]
    );
    Ok(())
}
