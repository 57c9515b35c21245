//! `formats/{ron,fis,fll}/load/10000_rules`: reading one generated rule base of 10,000 rules
//! (2 inputs × 100 triangle terms, every pair of terms one rule, 21 output terms) from each
//! format's text, RON as the baseline measured in the same run.
//!
//! ```text
//! cargo bench --bench formats
//! ```

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use fuzzy::{Engine, Fallback, FileFormat};

const TERMS: usize = 100;
const OUTPUT_TERMS: usize = 21;

/// The rule base of `benches/ron.rs`, with MATLAB's midpoint fallback so that a `.fis`
/// file holds it.
fn engine() -> Result<Engine, fuzzy::Error> {
    let mut b = Engine::builder().name("big");
    let step = 2.0 / (TERMS - 1) as f64;
    for v in ["x", "y"] {
        let mut var = fuzzy::InputVariable::new(v, -1.0, 1.0);
        for i in 0..TERMS {
            let c = -1.0 + step * i as f64;
            var = var.term(
                format!("T{i}"),
                fuzzy::term::Triangle::new(c - step, c, c + step)?,
            );
        }
        b = b.input(var);
    }
    let ostep = 2.0 / (OUTPUT_TERMS - 1) as f64;
    let mut out = fuzzy::OutputVariable::new("u", -1.0, 1.0).fallback(Fallback::Value(0.0));
    for k in 0..OUTPUT_TERMS {
        let m = -1.0 + ostep * k as f64;
        out = out.term(format!("O{k}"), fuzzy::term::Gaussian::new(m, ostep)?);
    }
    b = b.output(out);
    for i in 0..TERMS {
        for j in 0..TERMS {
            let k = (i + j) * (OUTPUT_TERMS - 1) / (2 * (TERMS - 1));
            let mut r = String::new();
            let _ = write!(r, "if x is T{i} and y is T{j} then u is O{k}");
            if (i + j) % 7 == 0 {
                r.push_str(" with 0.5");
            }
            b = b.rule(r);
        }
    }
    b.build()
}

fn bench(c: &mut Criterion) {
    let engine = match engine() {
        Ok(e) => e,
        Err(e) => {
            eprintln!("formats: the generated rule base does not build: {e}");
            return;
        }
    };
    let mut group = c.benchmark_group("formats");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(2))
        .measurement_time(Duration::from_secs(8));
    for (name, format) in [
        ("ron", FileFormat::Ron),
        ("fis", FileFormat::Fis),
        ("fll", FileFormat::Fll),
    ] {
        let text = match engine.to_string_as(format) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("formats/{name}: cannot write the rule base: {e}");
                continue;
            }
        };
        match Engine::from_str_as(format, &text) {
            Ok(e) if e.rules().len() == TERMS * TERMS => {}
            other => {
                eprintln!("formats/{name}: the text does not read back: {other:?}");
                continue;
            }
        }
        group.bench_function(format!("{name}/load/10000_rules"), |b| {
            b.iter(|| Engine::from_str_as(format, black_box(&text)).map(|e| e.rules().len()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
