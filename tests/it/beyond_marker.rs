//! The pebble baselines (issue 7 §2): `marker` maps every simple world, and
//! gives up only where two doors of one vertex lead to one neighbour;
//! `fixed-marker` maps every world but some whose start looks the same from
//! two of its doors (`clew::distinguish::start_doors_alike`), where no walk
//! tells a vertex pebble's robot which door it came back by; neither ever
//! returns a wrong map; the ε strings, which also name a door, beat both.

use crate::common;

use clew::body::Halt;
use clew::distinguish::start_doors_alike;
use clew::iso::isomorphic;
use clew::world::{self, World};
use common::*;

fn outcome(world: &World, name: &str) -> clew::run::Outcome {
    record(world, &choice(name, None)).0
}

#[test]
fn marker_maps_every_simple_world() {
    for seed in 0..400u64 {
        let n = 1 + seed as usize % 30;
        let w = random_simple_world(seed, n, [0, n / 2, 2 * n][seed as usize % 3]);
        let out = outcome(&w, "marker");
        assert!(out.correct(), "seed {seed}: {:?} {:?}", out.halt, out.check);
        assert_eq!(isomorphic(out.map.as_ref().unwrap(), &w), Ok(()));
    }
}

/// The worlds of the pebble checks: random multigraphs and random simple
/// graphs, sparse and dense, 1 to 25 vertices.
fn pebble_worlds() -> impl Iterator<Item = (u64, World)> {
    (0..1000u64).map(|seed| {
        let n = 1 + seed as usize % 25;
        let w = if seed % 2 == 0 {
            random_world(seed, n, n)
        } else {
            random_simple_world(seed, n, [0, n / 2, 2 * n][seed as usize % 3])
        };
        (seed, w)
    })
}

/// Runs `name` on every pebble world; a run that gives up must return no
/// map and satisfy `may_give_up`. Returns how many gave up.
fn gives_up_only_where(name: &str, may_give_up: impl Fn(&World) -> bool) -> usize {
    let mut gave_up = 0;
    for (seed, w) in pebble_worlds() {
        let out = outcome(&w, name);
        match out.halt {
            None => assert!(out.correct(), "{name} seed {seed}: {:?}", out.check),
            Some(Halt::Cannot(_)) => {
                assert!(out.map.is_none() && may_give_up(&w), "{name} seed {seed}");
                gave_up += 1;
            }
            Some(h) => panic!("{name} seed {seed}: {h}"),
        }
    }
    eprintln!("{name} on 1000 random worlds: {gave_up} gave up");
    gave_up
}

/// Where two doors of y lead to the marker at v_k and look alike from
/// there, `marker` defers e; it gives up only if that never resolves. In
/// these worlds that happens only where, besides, the start doors look
/// alike (an observation, checked here, not a theorem).
#[test]
fn marker_gives_up_only_on_parallel_doors_and_rarely() {
    let gave_up = gives_up_only_where("marker", |w| {
        has_repeated_neighbour(w) && start_doors_alike(w).unwrap() > 1
    });
    assert!(gave_up <= 5, "{gave_up}");
}

/// Deferring a door until S grows, then measuring probes into U, leaves
/// `fixed-marker` stuck only where the start looks the same from two of
/// its doors.
#[test]
fn fixed_marker_gives_up_only_where_the_start_doors_look_alike() {
    let gave_up = gives_up_only_where("fixed-marker", |w| start_doors_alike(w).unwrap() > 1);
    assert!(gave_up <= 10, "{gave_up}");
}

#[test]
fn fixed_marker_maps_petersen_but_not_the_torus() {
    let load = |name: &str| {
        let path = format!("scenarios/{name}.ron");
        clew::scenario::load(std::path::Path::new(&path))
            .unwrap()
            .world
    };
    let petersen = outcome(&load("petersen"), "fixed-marker");
    assert!(petersen.correct(), "{:?}", petersen.halt);
    let torus = load("torus-4x4");
    assert_eq!(start_doors_alike(&torus).unwrap(), 4);
    let out = outcome(&torus, "fixed-marker");
    assert!(matches!(out.halt, Some(Halt::Cannot(_))) && out.map.is_none());
}

#[test]
fn the_string_beats_the_marker_on_full_lattices() {
    eprintln!("full lattices: movable-epsilon vs marker");
    for k in 3..=12 {
        let w = world::lattice(k, k, &vec![true; k * k]).unwrap();
        let (string, marker) = (outcome(&w, "movable-epsilon"), outcome(&w, "marker"));
        assert!(string.correct() && marker.correct());
        let (s, m) = (string.costs.total(), marker.costs.total());
        eprintln!(
            "  k = {k:2}: {s:>7} {m:>7}  ratio {:.3}",
            m as f64 / s as f64
        );
        assert!(s <= m, "k = {k}: movable-epsilon {s} > marker {m}");
        if k > 3 {
            assert!(s < m, "k = {k}: movable-epsilon {s} >= marker {m}");
        }
    }
}

#[test]
fn fixed_marker_maps_the_figure_4_lattices_and_costs_more_than_the_string() {
    eprintln!("full lattices: fixed-epsilon vs fixed-marker");
    for k in 3..=12 {
        let w = world::lattice(k, k, &vec![true; k * k]).unwrap();
        let (string, pebble) = (outcome(&w, "fixed-epsilon"), outcome(&w, "fixed-marker"));
        assert!(pebble.correct(), "k = {k}: {:?}", pebble.halt);
        let (s, p) = (string.costs.total(), pebble.costs.total());
        eprintln!(
            "  k = {k:2}: {s:>7} {p:>7}  ratio {:.3}",
            p as f64 / s as f64
        );
        assert!(s < p, "k = {k}: fixed-epsilon {s} >= fixed-marker {p}");
    }
    for seed in 0..10 {
        let holes = clew::scenario::Holes::draw(8, 8, 0.2, seed).unwrap();
        let w = world::lattice(8, 8, holes.present()).unwrap();
        let out = outcome(&w, "fixed-marker");
        assert!(out.correct(), "holes seed {seed}: {:?}", out.halt);
    }
}
