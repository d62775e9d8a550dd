//! MODEL.md §5 invariance: renaming the world's vertices or turning any
//! vertex's port numbering (the start reference turned to match) changes no
//! robot-side event, no cost and no map. A difference means an algorithm saw
//! ground truth.

use crate::algo_short_support;

use algo_short_support::{choices, permutation, world};
use clew::algo::Map;
use clew::body::{Halt, Sink};
use clew::event::{Costs, Event};
use clew::run::run;
use clew::world::World;
use proptest::prelude::*;
use std::fmt::Write;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::sync::Arc;

/// Keeps the first events of a run and a digest of all of them, so runs of a
/// million crossings compare in constant memory.
#[derive(Debug, PartialEq)]
struct Stream {
    first: Vec<Event>,
    count: u64,
    digest: u64,
}

const KEPT: usize = 100_000;

impl Sink for Stream {
    fn event(&mut self, event: &Event) -> Result<(), Halt> {
        if self.first.len() < KEPT {
            self.first.push(event.clone());
        }
        self.count += 1;
        let mut h = DefaultHasher::new();
        self.digest.hash(&mut h);
        // Event has no Hash; its Debug form names every field.
        write!(Hashing(&mut h), "{event:?}").expect("hashing never fails");
        self.digest = h.finish();
        Ok(())
    }
}

struct Hashing<'a>(&'a mut DefaultHasher);

impl std::fmt::Write for Hashing<'_> {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        self.0.write(s.as_bytes());
        Ok(())
    }
}

/// Everything the robot side of a run produced.
#[derive(Debug, PartialEq)]
struct Seen {
    events: Stream,
    costs: Costs,
    map: Option<Map>,
    halt: Option<String>,
}

fn seen(w: &World) -> Vec<Seen> {
    let w = Arc::new(w.clone());
    choices()
        .iter()
        .map(|choice| {
            let mut events = Stream {
                first: Vec::new(),
                count: 0,
                digest: 0,
            };
            let out = run(&w, choice, None, &mut events);
            Seen {
                events,
                costs: out.costs,
                map: out.map,
                halt: out.halt.map(|h| h.to_string()),
            }
        })
        .collect()
}

fn rotated_everywhere(w: &World, turns: &[usize]) -> World {
    (0..w.n()).fold(w.clone(), |w, v| w.rotated(v, turns[v]))
}

/// Twins give the same runs, algorithm by algorithm, and the runs are right.
fn check_twins(w: &World, perm: &[usize], turns: &[usize]) -> Result<(), TestCaseError> {
    let base = seen(w);
    for (choice, s) in choices().iter().zip(&base) {
        // Only a too-weak oracle may stop early (knots-vertex on some
        // multigraphs, MODEL.md §4); its twins must then stop the same way.
        prop_assert!(
            s.halt
                .as_ref()
                .is_none_or(|h| h.starts_with("cannot finish")),
            "{}: {:?}",
            choice.label(),
            s.halt
        );
    }
    let relabelled = w.relabelled(perm);
    let rotated = rotated_everywhere(w, turns);
    if turns
        .iter()
        .enumerate()
        .any(|(v, &k)| k % w.degree(v).max(1) != 0)
    {
        prop_assert_ne!(&rotated, w, "a turned vertex must renumber its ports");
    }
    for (twin, name) in [(&relabelled, "relabelled"), (&rotated, "rotated")] {
        for ((choice, a), b) in choices().iter().zip(&base).zip(seen(twin)) {
            prop_assert!(
                *a == b,
                "{}: the {name} twin runs differently",
                choice.label()
            );
        }
    }
    Ok(())
}

fn twin_inputs() -> impl Strategy<Value = (World, Vec<usize>, Vec<usize>)> {
    world(8, 12).prop_flat_map(|w| {
        let n = w.n();
        // Turns of at least 1 at vertices with two doors or more, so the
        // rotated twin really renumbers something.
        let turns: Vec<_> = (0..n)
            .map(|v| {
                let d = w.degree(v);
                if d >= 2 {
                    (1..d).boxed()
                } else {
                    Just(0).boxed()
                }
            })
            .collect();
        (Just(w), permutation(n), turns)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(crate::size::cases(30, 300)))]

    #[test]
    fn twins_of_random_worlds_run_identically((w, perm, turns) in twin_inputs()) {
        prop_assume!((0..w.n()).any(|v| w.degree(v) >= 2));
        check_twins(&w, &perm, &turns)?;
    }
}

/// The same on every shipped scenario, with fixed permutations and turns.
#[test]
fn twins_of_shipped_scenarios_run_identically() {
    let mut files: Vec<_> = std::fs::read_dir("scenarios")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    files.sort();
    assert!(!files.is_empty());
    for path in files {
        let s = clew::scenario::load(&path).unwrap();
        let w = s.world.as_ref();
        let n = w.n();
        // Reverse the ids and turn every vertex with two doors or more by 1..d-1.
        let perm: Vec<usize> = (0..n).map(|v| n - 1 - v).collect();
        let turns: Vec<usize> = (0..n)
            .map(|v| match w.degree(v) {
                0 | 1 => 0,
                d => 1 + v % (d - 1),
            })
            .collect();
        check_twins(w, &perm, &turns).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}

/// The comparison is not blind: worlds the robot can tell apart (a cycle of 3
/// and one of 4, the oracles being strong enough) run differently.
#[test]
fn different_worlds_run_differently() {
    let a = seen(&clew::world::cycle(3).unwrap());
    let b = seen(&clew::world::cycle(4).unwrap());
    for ((choice, a), b) in choices().iter().zip(&a).zip(&b) {
        assert_ne!(a, b, "{}", choice.label());
    }
}
