//! `clew mappable` (issue 15): every "no" carries a twin that a separate
//! refinement cannot tell from the world and `iso` finds different; every
//! "yes" is mapped by every built-in algorithm of its oracle.

use crate::common;
use crate::mappable_support;

use clew::mappable::{Oracle, Verdict, oracle};
use clew::world::{self, World};
use mappable_support::*;

fn load(name: &str) -> World {
    let s = clew::scenario::load(std::path::Path::new(&format!("scenarios/{name}.ron"))).unwrap();
    World::clone(&s.world)
}

fn embedded(edges: &[(usize, usize)], rotation: &[&[usize]], start: usize) -> World {
    let edges: Vec<String> = edges.iter().map(|(a, b)| format!("({a}, {b})")).collect();
    let rotation: Vec<String> = rotation.iter().map(|r| format!("{r:?}")).collect();
    let text = format!(
        "Scenario(name: \"t\", world: Embedded(edges: [{}], rotation: [{}]), start: {start})",
        edges.join(", "),
        rotation.join(", ")
    );
    World::clone(&clew::scenario::parse(&text, "t").unwrap().world)
}

/// K4 drawn in the plane, the start at the centre.
pub fn k4() -> World {
    embedded(
        &[(0, 1), (0, 2), (0, 3), (1, 2), (2, 3), (3, 1)],
        &[&[0, 1, 2], &[0, 5, 3], &[1, 3, 4], &[2, 4, 5]],
        0,
    )
}

#[test]
fn every_algorithm_name_and_none_name_an_oracle() {
    assert_eq!(oracle("none"), Ok(Oracle::Nothing));
    for a in clew::algo::ALGORITHMS {
        assert!(oracle(a.name).is_ok(), "{}", a.name);
        assert_eq!(
            oracle(a.name) == Ok(Oracle::FixedMarker) || oracle(a.name) == Ok(Oracle::Marker),
            a.pebble,
            "{}",
            a.name
        );
    }
    assert!(
        oracle("pebble")
            .unwrap_err()
            .contains("unknown oracle `pebble`")
    );
}

#[test]
fn the_strings_map_every_world() {
    for name in [
        "fixed-epsilon",
        "movable-epsilon",
        "knots-vertex",
        "circumference",
        "bounded",
    ] {
        let a = decide_checked(&load("torus-4x4"), oracle(name).unwrap());
        assert_eq!(a.verdict, Verdict::Yes, "{name}");
    }
}

#[test]
fn without_an_oracle_a_cycle_has_a_cover_and_a_tree_none() {
    for w in [
        world::cycle(3).unwrap(),
        load("petersen"),
        load("parallel"),
        load("self-loop"),
        load("torus-4x4"),
    ] {
        let a = decide_checked(&w, Oracle::Nothing);
        assert_eq!(a.verdict, Verdict::No);
        assert_eq!(a.twin.unwrap().n(), 2 * w.n());
    }
    for w in [load("tree"), load("one-room")] {
        assert_eq!(decide_checked(&w, Oracle::Nothing).verdict, Verdict::Yes);
    }
}

#[test]
fn k4_with_a_fixed_marker_has_the_self_loop_twin() {
    let a = decide_checked(&k4(), Oracle::FixedMarker);
    assert_eq!(a.verdict, Verdict::No, "{}", a.reason);
    // The issue's twin: the start joined to three rooms, each with a self-loop.
    let twin = a.twin.unwrap();
    let loops = (1..4)
        .filter(|&v| (0..3).any(|p| twin.end(v, p).vertex == v))
        .count();
    assert_eq!((twin.n(), twin.m(), loops), (4, 6, 3));
    // A movable marker tells them apart, and maps K4.
    assert!(!movable_alike(&k4(), &twin));
    assert_eq!(decide_checked(&k4(), Oracle::Marker).verdict, Verdict::Yes);
}

#[test]
fn the_torus_with_a_fixed_marker_has_a_twin() {
    let a = decide_checked(&load("torus-4x4"), Oracle::FixedMarker);
    assert_eq!(a.verdict, Verdict::No, "{}", a.reason);
}

#[test]
fn parallel_corridors_and_self_loops_have_twins_for_every_marker() {
    let three = embedded(&[(0, 1), (0, 1), (0, 1)], &[&[0, 1, 2], &[0, 1, 2]], 0);
    let loops = embedded(&[(0, 0), (0, 0)], &[&[0, 0, 1, 1]], 0);
    for w in [three, loops] {
        for o in [Oracle::FixedMarker, Oracle::Marker] {
            let a = decide_checked(&w, o);
            assert_eq!(a.verdict, Verdict::No, "{o:?}: {}", a.reason);
        }
    }
}

/// The issue's example: no twin, fixed-marker maps it, marker alone stops.
#[test]
fn the_issue_example_is_mappable_by_both_markers() {
    let w = embedded(
        &[(0, 0), (0, 0), (0, 1), (0, 2)],
        &[&[0, 0, 2, 1, 1, 3], &[2], &[3]],
        1,
    );
    let fixed = decide_checked(&w, Oracle::FixedMarker);
    assert_eq!(fixed.verdict, Verdict::Yes, "{}", fixed.reason);
    let movable = decide_checked(&w, Oracle::Marker);
    assert_eq!(movable.verdict, Verdict::Yes, "{}", movable.reason);
}

#[test]
fn cycles_have_no_fixed_marker_twin() {
    for n in 1..9 {
        let a = decide_checked(&world::cycle(n).unwrap(), Oracle::FixedMarker);
        assert_eq!(a.verdict, Verdict::Yes, "C{n}: {}", a.reason);
    }
}

/// The shipped scenarios, every oracle with twins (the large lattices
/// are minimal for a marker at a corner and quick).
#[test]
fn shipped_scenarios() {
    for name in [
        "cycle-3",
        "cycle-4",
        "cycle-6",
        "lattice-4x4",
        "office",
        "one-room",
        "parallel",
        "petersen",
        "self-loop",
        "torus-4x4",
        "tree",
        "triangle-tail",
        "holes-10x10",
    ] {
        let w = load(name);
        for o in [Oracle::Nothing, Oracle::FixedMarker, Oracle::Marker] {
            let a = decide_checked(&w, o);
            eprintln!("{name} {o:?}: {}", a.verdict.word());
        }
    }
}

/// Random worlds, half of them multigraphs: each answer checked.
#[test]
fn random_worlds_answers_check() {
    let count = if large() { 2000 } else { 200 };
    let mut tally = std::collections::BTreeMap::new();
    for seed in 0..count as u64 {
        let n = 1 + seed as usize % 9;
        let w = if seed % 2 == 0 {
            common::random_world(seed, n, n)
        } else {
            common::random_simple_world(seed, n, n)
        };
        for o in [Oracle::Nothing, Oracle::FixedMarker, Oracle::Marker] {
            let a = decide_checked(&w, o);
            *tally
                .entry((format!("{o:?}"), a.verdict.word()))
                .or_insert(0) += 1;
        }
    }
    eprintln!("{tally:?}");
}
