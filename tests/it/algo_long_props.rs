//! Property tests for knots-vertex, knots-door, knots-greedy, circumference
//! and bounded on random connected embedded multigraphs: trees, self-loops,
//! parallel edges, n = 1, random rotations and start references. Every map is
//! checked against its world with the isomorphism checker, and relabelled or
//! rotated twins must give the very same robot-side events and costs.

use crate::common;

use clew::algo::Choice;
use common::*;
use proptest::prelude::*;

fn choices(n: usize, l: u32) -> Vec<Choice> {
    vec![
        choice("knots-vertex", None),
        choice("knots-door", None),
        choice("knots-greedy", None),
        choice("circumference", None),
        choice("bounded", Some(l)),
        choice("bounded", Some(1)),
        choice("bounded", Some(n as u32 + 1)),
    ]
}

/// Worlds from a tree (extra = 0) to dense multigraphs.
fn worlds() -> impl Strategy<Value = (u64, usize, usize)> {
    (
        any::<u64>(),
        1usize..=9,
        prop_oneof![Just(0usize), 0usize..4, 0usize..14],
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn every_map_is_the_world((seed, n, extra) in worlds(), l in 1u32..6) {
        let world = random_world(seed, n, extra);
        for choice in choices(n, l) {
            let (out, _) = record(&world, &choice);
            if choice.name() == "knots-vertex" && !out.correct() {
                prop_assert!(
                    is_honest_cannot(&world, &out),
                    "knots-vertex on {:?}: halt {:?}, check {:?}", world.to_ports(), out.halt, out.check
                );
                continue;
            }
            prop_assert!(
                out.correct(),
                "{} on {:?}: halt {:?}, check {:?}", choice.label(), world.to_ports(), out.halt, out.check
            );
            if choice.name() == "knots-door" {
                prop_assert!(out.costs.total() <= 2 * world.m() as u64);
            }
        }
    }

    #[test]
    fn twins_give_identical_runs((seed, n, extra) in worlds(), l in 1u32..6, twin_seed in any::<u64>()) {
        let world = random_world(seed, n, extra);
        let other = twin(&world, twin_seed);
        for choice in choices(n, l) {
            let (a, ea) = record(&world, &choice);
            let (b, eb) = record(&other, &choice);
            prop_assert_eq!(&ea, &eb, "{} events differ", choice.label());
            prop_assert_eq!(a.costs, b.costs);
            prop_assert_eq!(&a.map, &b.map);
            prop_assert_eq!(&a.halt, &b.halt);
        }
    }

    /// On worlds without two doors to one neighbour, a plain knot always suffices.
    #[test]
    fn knots_vertex_finishes_on_simple_graphs(seed in any::<u64>(), n in 1usize..=12, extra in 0usize..20) {
        let world = random_simple_world(seed, n, extra);
        prop_assert!(!has_repeated_neighbour(&world));
        let choice = choice("knots-vertex", None);
        let (out, _) = record(&world, &choice);
        prop_assert!(out.correct(), "{:?}: {:?} {:?}", world.to_ports(), out.halt, out.check);
    }
}

/// Larger random worlds, deterministic seeds.
#[test]
fn larger_random_worlds() {
    for seed in 0..60u64 {
        let n = 10 + (seed as usize * 7) % 40;
        let world = random_world(seed, n, n / 2 + (seed as usize % 3) * n);
        for choice in choices(n, 1 + (seed as u32 % 7)) {
            let (out, _) = record(&world, &choice);
            if choice.name() == "knots-vertex" && !out.correct() {
                assert!(is_honest_cannot(&world, &out), "{:?}", out.halt);
                continue;
            }
            assert_correct(&world, &choice, &out);
        }
    }
}
