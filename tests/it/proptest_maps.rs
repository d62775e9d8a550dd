//! Every registered algorithm maps random connected embedded multigraphs
//! correctly: trees, self-loops, parallel edges, a single vertex, random
//! rotations, random starts and start references.

use crate::algo_short_support;

use algo_short_support::{choices, world};
use clew::body::{Halt, NullSink};
use clew::distinguish::start_doors_alike;
use clew::iso::isomorphic;
use clew::run::run;
use clew::world::World;
use proptest::prelude::*;
use std::sync::Arc;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(crate::size::cases(100, 500)))]

    #[test]
    fn every_algorithm_maps_random_multigraphs(w in world(8, 12)) {
        let w = Arc::new(w);
        for choice in choices() {
            let out = run(&w, &choice, None, &mut NullSink);
            // knots-vertex may say it cannot tell two doors to the same
            // neighbour apart (MODEL.md §5.3); it then returns no map, and
            // nothing claims to be correct.
            // So may `marker` when two doors of v_u in U lead to v_k (its
            // module doc): again only with two doors to one neighbour.
            if matches!(choice.name(), "knots-vertex" | "marker") && matches!(out.halt, Some(Halt::Cannot(_))) {
                prop_assert!(out.map.is_none() && !out.correct());
                prop_assert!(has_parallel_doors(&w), "{} gave up on a simple graph: {:?}", choice.label(), w);
                continue;
            }
            // `fixed-marker` may give up, never with a wrong map. Most of its
            // stops are where the start looks the same from two of its doors
            // to every walk; not all: its probes go at most three crossings
            // past S (module doc), and `fixed_marker_stops_on_a_world_with_no_twin`
            // holds a random world where that is too short.
            if choice.name() == "fixed-marker" && matches!(out.halt, Some(Halt::Cannot(_))) {
                prop_assert!(out.map.is_none() && !out.correct());
                continue;
            }
            prop_assert!(out.halt.is_none(), "{}: {:?} on {:?}", choice.label(), out.halt, w);
            let map = out.map.as_ref().expect("a finished run has a map");
            prop_assert!(map.u_is_empty(), "{}: U is not empty", choice.label());
            prop_assert_eq!(isomorphic(map, w.as_ref()), Ok(()), "{} on {:?}", choice.label(), w);
        }
    }

    /// Trees alone, where no hypothesis is ever confirmed.
    #[test]
    fn every_algorithm_maps_random_trees(w in world(8, 0)) {
        let w = Arc::new(w);
        prop_assert_eq!(w.m() + 1, w.n());
        for choice in choices() {
            let out = run(&w, &choice, None, &mut NullSink);
            prop_assert!(out.correct(), "{}: {:?} {:?} on {:?}", choice.label(), out.halt, out.check, w);
        }
    }
}

/// Two doors of one vertex leading to the same neighbour (a self-loop or
/// parallel edges): the only worlds where a plain knot can be ambiguous.
fn has_parallel_doors(w: &World) -> bool {
    (0..w.n()).any(|v| {
        let mut to: Vec<usize> = (0..w.degree(v)).map(|p| w.end(v, p).vertex).collect();
        to.sort_unstable();
        to.windows(2).any(|p| p[0] == p[1])
    })
}

/// The generator really produces the shapes the test claims to cover.
#[test]
fn the_generator_covers_loops_parallels_and_single_vertices() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let strategy = world(8, 12);
    let (mut loops, mut parallels, mut singles, mut off_zero) = (0, 0, 0, 0);
    for _ in 0..500 {
        let w = strategy.new_tree(&mut runner).unwrap().current();
        let ports = w.to_ports();
        singles += usize::from(w.n() == 1);
        off_zero += usize::from(w.start_port() != 0);
        loops += usize::from((0..w.n()).any(|v| ports[v].iter().any(|&(to, _)| to == v)));
        parallels += usize::from((0..w.n()).any(|v| {
            let mut to: Vec<usize> = ports[v]
                .iter()
                .map(|&(t, _)| t)
                .filter(|&t| t != v)
                .collect();
            to.sort();
            to.windows(2).any(|p| p[0] == p[1])
        }));
    }
    assert!(
        loops > 20 && parallels > 20 && singles > 5 && off_zero > 50,
        "loops {loops}, parallels {parallels}, singles {singles}, start_port != 0 {off_zero}"
    );
}

/// Found by the random worlds above in CI (2026-12-22): two rooms, of 10 and
/// 6 doors, joined by six corridors, with a self-loop at the first twice.
/// No twin exists (`clew mappable` finds the marked automaton minimal, all
/// 16 states told apart) and the start's doors are all told apart, yet
/// fixed-marker's probes, at most three crossings past S, leave four doors
/// of U alike, and it stops. Probes to six crossings map it (5358
/// crossings), but would move a stopped run of Figure 4b, so the limit
/// stays; this test holds the limitation as it is, to be rewritten when it
/// goes.
#[test]
fn fixed_marker_stops_on_a_world_with_no_twin() {
    let ends = [
        (1, 0),
        (1, 2),
        (0, 4),
        (1, 1),
        (0, 2),
        (1, 5),
        (1, 3),
        (0, 9),
        (1, 4),
        (0, 7),
        (0, 0),
        (0, 3),
        (0, 1),
        (0, 6),
        (0, 8),
        (0, 5),
    ];
    let ports = vec![ends[..10].to_vec(), ends[10..].to_vec()];
    let w = Arc::new(World::from_ports(ports, 0, 0).unwrap());
    assert_eq!(start_doors_alike(&w).unwrap(), 1);
    let choice = clew::algo::Choice::new("fixed-marker", None).unwrap();
    let out = run(&w, &choice, None, &mut NullSink);
    assert!(matches!(out.halt, Some(Halt::Cannot(_))), "{:?}", out.halt);
    assert!(out.map.is_none());
    assert_eq!(out.costs.total(), 5740);
    // Every other algorithm maps it.
    for choice in choices().into_iter().filter(|c| c.name() != "fixed-marker") {
        let out = run(&w, &choice, None, &mut NullSink);
        if matches!(choice.name(), "knots-vertex" | "marker")
            && matches!(out.halt, Some(Halt::Cannot(_)))
        {
            continue;
        }
        assert!(out.correct(), "{}: {:?}", choice.label(), out.halt);
    }
}
