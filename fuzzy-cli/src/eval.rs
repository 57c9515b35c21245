//! `fuzzy eval`: rows in, inputs and outputs out.

use std::fmt::Write as _;
use std::io::Write;

use fuzzy::{Engine, EvalError};

use crate::Failure;
use crate::rows::for_each_row;

/// Evaluates every row of `src`, writing `inputs outputs` lines to `out` and a message per
/// bad row to stderr; returns how many rows were bad. Stops quietly when `out` is closed.
pub fn eval(engine: &Engine, src: &str, out: &mut impl Write) -> Result<usize, Failure> {
    let names: Vec<String> = engine.inputs().iter().map(|v| v.name.clone()).collect();
    let lines = src.lines().count();
    let bar = crate::progress::bar(lines, "eval");
    let mut scratch = engine.scratch();
    let mut values = vec![0.0; engine.outputs().len()];
    let mut line = String::with_capacity(128);
    let mut bad = 0;
    let result = for_each_row(src, names.len(), &names, |n, row| {
        if n % 1024 == 0 {
            bar.set_position(n as u64);
        }
        let row = match row {
            Ok(row) => row,
            Err(m) => {
                eprintln!("line {n}: {m}");
                bad += 1;
                return Ok(());
            }
        };
        values.fill(f64::NAN);
        match engine.evaluate_into(row, &mut scratch, &mut values) {
            Ok(()) | Err(EvalError::NoRuleFired { .. } | EvalError::NotFinite { .. }) => {}
            Err(e) => {
                eprintln!("line {n}: {e}");
                bad += 1;
                return Ok(());
            }
        }
        line.clear();
        for (k, v) in row.iter().chain(values.iter()).enumerate() {
            let sep = if k == 0 { "" } else { " " };
            // `{}` of an f64 is the shortest text that reads back to the same number.
            let _ = if v.is_nan() {
                write!(line, "{sep}nan")
            } else {
                write!(line, "{sep}{v}")
            };
        }
        line.push('\n');
        out.write_all(line.as_bytes())
    });
    bar.finish_and_clear();
    match result {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
        Err(e) => return Err(Failure::Failed(format!("cannot write stdout: {e}"))),
    }
    Ok(bad)
}
