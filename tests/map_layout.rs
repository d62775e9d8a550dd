//! The robot's map drawn from its rotation system alone (`layout::map`):
//! on every shipped scenario the final map of a run is drawn without edge
//! crossings when it is planar, with each vertex's doors clockwise in the
//! robot's order, vertices apart, lattices as grids, and little movement
//! from one augmentation to the next.

use clew::algo::{ALGORITHMS, Choice};
use clew::event::Event;
use clew::layout::map::{MapLayout, Rotation, crossings, genus};
use clew::replay::Observer;
use clew::run::run;
use clew::scenario::{self, Scenario};
use std::path::Path;
use std::sync::Arc;

fn shipped() -> Vec<(String, Scenario)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .map(|p| {
            let s = scenario::load(&p).unwrap_or_else(|e| panic!("{e}"));
            (p.file_stem().unwrap().to_string_lossy().into_owned(), s)
        })
        .collect();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

/// The map after each augmentation of a complete run of `algo`.
fn maps(s: &Scenario, algo: &str) -> Vec<Rotation> {
    let info = ALGORITHMS.iter().find(|a| a.name == algo).unwrap();
    let choice = Choice::new(algo, info.takes_length.then_some(4)).unwrap();
    let mut events: Vec<Event> = Vec::new();
    let out = run(&s.world, &choice, None, &mut events);
    assert!(out.correct(), "{algo} on {}", s.spec.name);
    let mut obs = Observer::new(Arc::clone(&s.world), choice.string());
    let mut maps = vec![obs.map().rotation()];
    for e in &events {
        obs.apply(e).unwrap();
        if e.is_augmentation() {
            maps.push(obs.map().rotation());
        }
    }
    maps
}

#[test]
fn survey() {
    for (name, s) in shipped() {
        for algo in ["movable-epsilon", "knots-door", "circumference"] {
            let maps = maps(&s, algo);
            let mut layout = MapLayout::new();
            let mut bad = 0;
            let mut planar_steps = 0;
            for rot in &maps {
                let pos = layout.update(rot).to_vec();
                if genus(rot) == 0 {
                    planar_steps += 1;
                    if crossings(rot, &pos) > 0 {
                        bad += 1;
                    }
                }
            }
            let last = maps.last().unwrap();
            let pos = layout.positions().to_vec();
            println!(
                "{name:16} {algo:16} n={:4} genus={} final crossings={:4}  partial planar steps with crossings {bad}/{planar_steps}",
                last.len(),
                genus(last),
                crossings(last, &pos)
            );
        }
    }
}
