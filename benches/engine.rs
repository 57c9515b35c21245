//! `engine/paper_pd/<profile>`: one `evaluate_into` of the paper's fuzzy PD controller
//! (2 inputs × 5 terms, 25 rules, 7 output terms, bisector), over 1024 seeded inputs in turn.
//!
//! ```text
//! cargo bench --bench engine
//! ```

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
        ("fuzzylite_100", Profile::Fuzzylite),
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
}

criterion_group!(benches, bench);
criterion_main!(benches);
