//! One `Arc<Engine>` shared by 8 threads gives results bit-equal to one thread: the engine
//! is immutable after loading and every thread's mutable state lives in its own `Scratch`.

use std::sync::{Arc, Barrier};
use std::thread;

use fuzzy::Engine;

const THREADS: usize = 8;

fn paper_engine() -> Result<Engine, fuzzy::LoadError> {
    Engine::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/paper_pd.ron"
    ))
}

/// 4 225 rows on [−1.2, 1.2]² (some outside the universe, clamped), 65 × 65.
fn rows() -> Vec<[f64; 2]> {
    let axis = |k: u32| -1.2 + 2.4 * f64::from(k) / 64.0;
    (0..65)
        .flat_map(|i| (0..65).map(move |j| [axis(i), axis(j)]))
        .collect()
}

fn evaluate_all(
    engine: &Engine,
    rows: &[[f64; 2]],
    start: usize,
) -> Result<Vec<u64>, fuzzy::EvalError> {
    // Each thread walks the rows from its own starting point, so that the threads work on
    // different rows at the same time; results are stored in row order.
    let mut scratch = engine.scratch();
    let mut out = [0.0];
    let mut bits = vec![0u64; rows.len()];
    for k in 0..rows.len() {
        let i = (start + k) % rows.len();
        engine.evaluate_into(&rows[i], &mut scratch, &mut out)?;
        bits[i] = out[0].to_bits();
    }
    Ok(bits)
}

#[test]
fn eight_threads_sharing_one_engine_match_one_thread_bit_for_bit() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Engine>();

    let engine = Arc::new(paper_engine().unwrap());
    let rows = Arc::new(rows());
    let reference = evaluate_all(&engine, &rows, 0).unwrap();
    // The reference is not trivial: the paper controller's output varies over the grid.
    let distinct: std::collections::BTreeSet<u64> = reference.iter().copied().collect();
    assert!(distinct.len() > 1000, "{} distinct outputs", distinct.len());

    let barrier = Arc::new(Barrier::new(THREADS));
    let handles: Vec<_> = (0..THREADS)
        .map(|t| {
            let (engine, rows, barrier) =
                (Arc::clone(&engine), Arc::clone(&rows), Arc::clone(&barrier));
            thread::spawn(move || {
                barrier.wait();
                let mut all = Vec::new();
                for round in 0..3 {
                    all.push(evaluate_all(&engine, &rows, t * 531 + round * 97).unwrap());
                }
                all
            })
        })
        .collect();
    for (t, handle) in handles.into_iter().enumerate() {
        for (round, bits) in handle.join().unwrap().into_iter().enumerate() {
            let first_diff = bits.iter().zip(&reference).position(|(a, b)| a != b);
            assert_eq!(
                first_diff, None,
                "thread {t}, round {round}: row {first_diff:?} differs"
            );
        }
    }
}
