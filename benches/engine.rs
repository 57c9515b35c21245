//! `engine/paper_pd/<profile>`: one `evaluate_into` of the paper's fuzzy PD controller
//! (2 inputs × 5 terms, 25 rules, 7 output terms, bisector), over 1024 seeded inputs in turn.
//!
//! ```text
//! cargo bench --bench engine
//! cargo bench --bench engine -- 'exact|bisector_1001|batch'
//! cargo bench --bench engine -- 'paper_pd_ts|matlab_101'
//! ```
//!
//! `engine/paper_pd_ts/evaluate_into`: its zero-order Takagi–Sugeno version (7 constants);
//! `engine/paper_pd_ts/fuzzify_only`: its ten input degrees alone, the floor under any
//! evaluation of it.

#[path = "../fuzzy/tests/common/paper.rs"]
mod paper;

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use fuzzy::Engine;
use fuzzy::defuzz::{Method, Profile, Sampling};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

fn engines() -> Result<Vec<(String, Engine)>, fuzzy::Error> {
    let mut v = Vec::new();
    for (name, profile) in [
        ("matlab_101", Profile::Matlab),
        ("fuzzylite6_100", Profile::Fuzzylite6),
        ("fuzzylite_1000", Profile::Fuzzylite),
    ] {
        let (sampling, d) = profile.sampling_and_defuzzifier(Method::Bisector);
        v.push((name.to_string(), paper::builder(sampling, d)?.build()?));
    }
    for points in [1001, 10001] {
        let d = Profile::Default.defuzzifier(Method::Bisector);
        v.push((
            format!("bisector_{points}"),
            paper::builder(Sampling::new(points, Default::default()), d)?.build()?,
        ));
    }
    let d = Profile::Default.defuzzifier(Method::Centroid);
    v.push((
        "centroid_1001".into(),
        paper::builder(Sampling::default(), d)?.build()?,
    ));
    for (name, method) in [
        ("exact_bisector", Method::Bisector),
        ("exact_centroid", Method::Centroid),
    ] {
        let d = Profile::Default.defuzzifier(method);
        v.push((name.into(), paper::builder(Sampling::exact(), d)?.build()?));
    }
    let general = paper::engine()?.without_folding();
    v.push(("bisector_1001_general_path".into(), general));
    Ok(v)
}

fn bench(c: &mut Criterion) {
    let mut rng = StdRng::seed_from_u64(0x5eed);
    let inputs: Vec<[f64; 2]> = (0..1024)
        .map(|_| [rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)])
        .collect();
    let mut group = c.benchmark_group("engine/paper_pd");
    group
        .sample_size(60)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    let Ok(engines) = engines() else { return };
    for (name, engine) in &engines {
        let mut scratch = engine.scratch();
        let mut out = [0.0];
        let mut k = 0;
        group.bench_function(BenchmarkId::new("evaluate_into", name), |b| {
            b.iter(|| {
                k = (k + 1) % inputs.len();
                let _ = engine.evaluate_into(black_box(&inputs[k]), &mut scratch, &mut out);
                black_box(out[0])
            });
        });
    }
    group.finish();
    takagi_sugeno(c, &inputs);
    batch(c, &inputs);
}

/// `engine/paper_pd_ts/evaluate_into`: the zero-order Takagi–Sugeno version of the paper
/// controller (same 2 inputs and 25 rules, the 7 output sets replaced by constants at their
/// centres, weighted average), over the same 1024 inputs.
fn takagi_sugeno(c: &mut Criterion, inputs: &[[f64; 2]]) {
    let mut group = c.benchmark_group("engine/paper_pd_ts");
    group
        .sample_size(60)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    let Ok(engine) = paper::takagi_sugeno() else {
        return;
    };
    let mut scratch = engine.scratch();
    let mut out = [0.0];
    let mut k = 0;
    group.bench_function("evaluate_into", |b| {
        b.iter(|| {
            k = (k + 1) % inputs.len();
            let _ = engine.evaluate_into(black_box(&inputs[k]), &mut scratch, &mut out);
            black_box(out[0])
        });
    });
    // The floor under any evaluation of this engine: the ten input degrees alone (two
    // inputs × five Gaussian or two-sided Gaussian terms, std's `exp`), nothing else.
    let terms: Vec<Vec<fuzzy::term::Shape>> = engine
        .inputs()
        .iter()
        .map(|v| v.terms.iter().filter_map(|t| t.shape().cloned()).collect())
        .collect();
    group.bench_function("fuzzify_only", |b| {
        b.iter(|| {
            use fuzzy::term::MembershipFunction;
            k = (k + 1) % inputs.len();
            let x = black_box(&inputs[k]);
            let mut sum = 0.0;
            for (shapes, &xi) in terms.iter().zip(x) {
                for s in shapes {
                    sum += s.membership(xi);
                }
            }
            black_box(sum)
        });
    });
    group.finish();
}

/// `engine/paper_pd_batch/<sampling>`: `evaluate_batch` over the 1024 inputs, one scratch
/// (throughput = 1024 / median).
fn batch(c: &mut Criterion, inputs: &[[f64; 2]]) {
    let mut group = c.benchmark_group("engine/paper_pd_batch");
    group
        .sample_size(30)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .throughput(criterion::Throughput::Elements(inputs.len() as u64));
    let d = Profile::Default.defuzzifier(Method::Bisector);
    for (name, sampling) in [
        ("bisector_1001", Sampling::default()),
        ("exact_bisector", Sampling::exact()),
    ] {
        let Ok(engine) = paper::builder(sampling, d.clone())
            .map_err(fuzzy::Error::from)
            .and_then(|b| b.build())
        else {
            return;
        };
        let mut scratch = engine.scratch();
        let rows = inputs.as_flattened();
        let mut out = vec![0.0; inputs.len()];
        group.bench_function(BenchmarkId::new("evaluate_batch", name), |b| {
            b.iter(|| {
                let _ = engine.evaluate_batch(black_box(rows), &mut scratch, &mut out);
                black_box(out[0])
            });
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
