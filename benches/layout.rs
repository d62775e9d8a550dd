//! The robot's map layout (`layout::map`, issue 11): time of one
//! `MapLayout::update` per augmentation along a whole run, warm-started from
//! the previous call as the stepper does, on the largest shipped lattices.
//! Budget: 5 ms per update at n = 400.
//!
//! `cargo bench --bench layout` (add `-- quick` for one pass).

use clew::algo::Choice;
use clew::event::Event;
use clew::layout::map::{MapLayout, Rotation, crossings};
use clew::replay::Observer;
use clew::run::run;
use clew::scenario::{Scenario, load, parse};
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// A shipped scenario, or `holes-23x23`: a lattice with 20% holes of about
/// 400 rooms, the budget's size (the shipped holed lattices stop at 320).
fn scenario(name: &str) -> Scenario {
    if name == "holes-23x23" {
        let text = "Scenario(name: \"holes-23x23\", description: \"\", \
                    world: Lattice(rows: 23, cols: 23, holes: 0.2, seed: 1))";
        return parse(text, name).unwrap();
    }
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenarios/{name}.ron"));
    load(&path).unwrap()
}

/// The map after each augmentation of a run of `algo` on a scenario.
fn maps(name: &str, algo: &str) -> Vec<Rotation> {
    let s = scenario(name);
    let choice = Choice::new(algo, None).unwrap();
    let mut events: Vec<Event> = Vec::new();
    assert!(run(&s.world, &choice, None, &mut events).correct());
    let mut obs: Observer = Observer::new(Arc::clone(&s.world), choice.string());
    let mut maps = vec![obs.map().rotation()];
    for e in &events {
        obs.apply(e).unwrap();
        if e.is_augmentation() {
            maps.push(obs.map().rotation());
        }
    }
    maps
}

fn main() {
    let quick = std::env::args().any(|a| a == "quick");
    let passes = if quick { 1 } else { 3 };
    println!(
        "map layout benchmark: one update per augmentation, {passes} pass(es), median over all"
    );
    for name in ["lattice-20x20", "holes-20x20", "holes-23x23"] {
        for algo in ["movable-epsilon", "knots-door"] {
            let maps = maps(name, algo);
            let mut times: Vec<Duration> = Vec::new();
            let mut late: Vec<Duration> = Vec::new();
            let mut last_crossings = 0;
            let mut last_time = Duration::ZERO;
            for _ in 0..passes {
                let mut layout = MapLayout::new();
                for rot in &maps {
                    let t = Instant::now();
                    let pos = layout.update(rot);
                    let el = t.elapsed();
                    times.push(el);
                    if rot.len() * 4 >= maps.last().unwrap().len() * 3 {
                        late.push(el);
                    }
                    last_crossings = crossings(rot, pos);
                    last_time = el;
                }
            }
            times.sort();
            late.sort();
            let q = |v: &[Duration], f: f64| ms(v[((v.len() - 1) as f64 * f) as usize]);
            println!(
                "{name} {algo}: {} updates, n up to {}: median {:.3} ms, p90 {:.3} ms, max {:.3} ms; \
                 at n >= 3/4 of the final: median {:.3} ms; the complete map {:.3} ms, crossings {last_crossings}",
                maps.len(),
                maps.last().unwrap().len(),
                q(&times, 0.5),
                q(&times, 0.9),
                q(&times, 1.0),
                q(&late, 0.5),
                ms(last_time),
            );
        }
    }
}
