//! Protocol overhead: crossings per second of a robot program (the Rust
//! example robot, examples/rust_robot.rs) next to the in-process built-in
//! algorithm, measured in the same run.
//!
//! `cargo bench --bench robot` (CLEW_BENCH_REPS=N for other than 5
//! repetitions). The robot is this very binary, re-run with `--robot-child`
//! so that it is built with the same profile. Rows:
//! - `knots-door (built-in)`: clew's depth-first search with knots, in
//!   process, on a 100 × 100 lattice;
//! - `knots-door (robot)`: the same search by the robot, one message per
//!   action (each crossing and each knot), on the same lattice;
//! - `go`: the robot crossing door 0 back and forth, one `go` per message;
//! - `walk`: the same with 1000 doors per `walk` message.

#[allow(dead_code)]
#[path = "../examples/rust_robot.rs"]
mod rust_robot;

use clew::algo::Choice;
use clew::body::NullSink;
use clew::remote::{Options, Stderr};
use clew::world;
use std::sync::Arc;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("--robot-child") {
        rust_robot::serve(&args[2..]);
        return;
    }
    let reps: usize = std::env::var("CLEW_BENCH_REPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5)
        .max(1);
    let me = std::env::current_exe().expect("this bench's path");
    let k = 100;
    let world = Arc::new(world::lattice(k, k, &vec![true; k * k]).expect("a lattice"));
    let robot = |mode: &str, oracle: &str| {
        let command = format!("exec '{}' --robot-child {mode}", me.display());
        let options = Options {
            stderr: Stderr::Inherit,
            ..Options::default()
        };
        clew::remote::choice(&command, oracle, None, None, options)
            .expect("a robot choice")
            .0
    };
    let rows: Vec<(&str, Choice)> = vec![
        (
            "knots-door (built-in)",
            Choice::new("knots-door", None).unwrap(),
        ),
        ("knots-door (robot)", robot("dfs", "knots-door")),
        ("go, one per message", robot("go 300000", "none")),
        ("walk, 1000 per message", robot("walk 5000000 1000", "none")),
    ];
    println!(
        "{k}×{k} lattice (n = {}, m = {}), median of {reps} runs",
        world.n(),
        world.m()
    );
    println!(
        "{:<24} {:>10} {:>10} {:>14} {:>9}",
        "run", "crossings", "ms", "crossings/s", "ratio"
    );
    let mut builtin_rate = None;
    for (name, choice) in rows {
        let mut rates = Vec::new();
        let mut times = Vec::new();
        let mut crossings = 0;
        for _ in 0..reps {
            let t = Instant::now();
            let out = clew::run::run(&world, &choice, None, &mut NullSink);
            let secs = t.elapsed().as_secs_f64();
            let wanted = out.correct() || matches!(out.halt, Some(clew::body::Halt::Cannot(_)));
            assert!(wanted, "{name}: {:?} {:?}", out.halt, out.check);
            crossings = out.costs.total();
            rates.push(crossings as f64 / secs);
            times.push(secs * 1e3);
        }
        let rate = median(rates);
        let base = *builtin_rate.get_or_insert(rate);
        println!(
            "{name:<24} {crossings:>10} {:>10.1} {rate:>14.0} {:>9.3}",
            median(times),
            rate / base
        );
    }
}
