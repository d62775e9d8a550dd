//! Crossings simulated per second, per registered algorithm, on a 20 × 20
//! lattice, run unrecorded (NullSink), next to a raw-walk baseline measured in
//! the same run: as many crossings of a random walk straight through
//! `Body::go`, the speed limit for one crossing. Both times include building
//! the robot's body.
//!
//! `cargo bench --bench algorithms` (CLEW_BENCH_REPS=N to change the 7
//! repetitions, CLEW_BENCH_ONLY=NAME for one algorithm). Each repetition
//! times the algorithm (a batch of runs lasting at least 5 ms, for the short
//! ones) and then its baseline as many times,
//! so both see the same machine load; the table shows medians, and "ratio" is
//! the median over repetitions of (algorithm rate / raw-walk rate). "planning"
//! is 1 - ratio: the share of the algorithm's time not explained by its
//! crossings at the baseline rate, i.e. time spent deciding where to go.

use clew::algo::{ALGORITHMS, Choice};
use clew::body::{Body, NullSink, StringLength};
use clew::event::Intent;
use clew::world::{self, World};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// String lengths benchmarked for the algorithms that take one.
const LENGTHS: [u32; 2] = [8, 64];
const SEED: u64 = 20;
/// The least time a repetition runs an algorithm for.
const BATCH: Duration = Duration::from_millis(5);

fn main() {
    let reps: usize = std::env::var("CLEW_BENCH_REPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7)
        .max(1);
    let k = 20;
    let world = Arc::new(world::lattice(k, k, &vec![true; k * k]).expect("a lattice"));
    // Random doors drawn once, so the baseline times crossings, not the RNG.
    let mut rng = ChaCha8Rng::seed_from_u64(SEED);
    let doors: Vec<u32> = (0..1 << 16).map(|_| rng.next_u32()).collect();
    println!(
        "{k}×{k} lattice (n = {}, m = {}), median of {reps}; baseline: a random walk of as many crossings via Body::go (ChaCha8, seed {SEED})",
        world.n(),
        world.m()
    );
    println!(
        "{:<20} {:>10} {:>10} {:>12} {:>12} {:>7} {:>9}",
        "algorithm", "crossings", "ms", "crossings/s", "raw walk/s", "ratio", "planning"
    );
    let only = std::env::var("CLEW_BENCH_ONLY").ok();
    for choice in choices() {
        if only.as_deref().is_some_and(|o| o != choice.name()) {
            continue;
        }
        let first = clew::run::run(&world, &choice, None, &mut NullSink);
        assert!(
            first.correct(),
            "{}: {:?} {:?}",
            choice.label(),
            first.halt,
            first.check
        );
        let crossings = first.costs.total();
        // A knotted run lasts about 0.1 ms, too short to time alone on a
        // shared machine: each repetition runs a batch of at least BATCH,
        // the raw walk as many times, and reports the time per run.
        let batch = (BATCH.as_secs_f64() / first.wall.as_secs_f64().max(1e-9)).ceil() as u32;
        let batch = batch.max(1);
        let mut times = Vec::with_capacity(reps);
        let mut raw = Vec::with_capacity(reps);
        for _ in 0..reps {
            let mut took = Duration::ZERO;
            for _ in 0..batch {
                let out = clew::run::run(&world, &choice, None, &mut NullSink);
                assert_eq!(out.costs.total(), crossings, "{}", choice.label());
                took += out.wall;
            }
            times.push(took / batch);
            let took: Duration = (0..batch)
                .map(|_| raw_walk(&world, crossings, &doors))
                .sum();
            raw.push(took / batch);
        }
        // Each repetition's ratio compares two runs made back to back.
        let mut ratios: Vec<f64> = raw
            .iter()
            .zip(&times)
            .map(|(r, t)| r.as_secs_f64() / t.as_secs_f64())
            .collect();
        ratios.sort_by(f64::total_cmp);
        let ratio = ratios[ratios.len() / 2];
        let (t, r) = (median(&mut times), median(&mut raw));
        let rate = crossings as f64 / t.as_secs_f64();
        let raw_rate = crossings as f64 / r.as_secs_f64();
        let planning = 1.0 - ratio;
        println!(
            "{:<20} {:>10} {:>10.3} {:>12.3e} {:>12.3e} {:>6.0}% {:>8.0}%",
            choice.label(),
            crossings,
            t.as_secs_f64() * 1e3,
            rate,
            raw_rate,
            100.0 * ratio,
            100.0 * planning.max(0.0)
        );
    }
}

fn choices() -> Vec<Choice> {
    ALGORITHMS
        .iter()
        .flat_map(|a| {
            let lengths: Vec<Option<u32>> = if a.takes_length {
                LENGTHS.iter().map(|&l| Some(l)).collect()
            } else {
                vec![None]
            };
            lengths
                .into_iter()
                .map(|l| Choice::new(a.name, l).expect("registered"))
        })
        .collect()
}

/// Times `crossings` crossings of a random walk through the body alone.
/// The body is built inside the timer, as `clew::run::run` builds the
/// algorithm's: a knotted run of a thousand crossings lasts about 0.1 ms,
/// where a body's setup is not negligible.
fn raw_walk(world: &Arc<World>, crossings: u64, doors: &[u32]) -> Duration {
    let started = Instant::now();
    let mut body: Body = Body::new(Arc::clone(world), StringLength::Epsilon);
    for i in 0..crossings as usize {
        let door = doors[i % doors.len()] as usize % body.degree();
        body.go(door, Intent::Travel)
            .expect("a door of this vertex");
    }
    let took = started.elapsed();
    assert_eq!(body.costs().total(), crossings);
    took
}

fn median(xs: &mut [Duration]) -> Duration {
    xs.sort();
    xs[xs.len() / 2]
}
