//! On lattices the paper's ordering shows: the circumference string, which
//! searches back along the string, costs more than any knotted string
//! (Table I: O(mn) against O(m)). And knots-vertex, where a plain knot cannot
//! tell two doors apart, says so instead of returning a wrong map.

use crate::common;

use clew::body::Halt;
use clew::scenario::Holes;
use clew::world::{self, World};
use common::*;

fn costs(world: &World, name: &str) -> u64 {
    let choice = choice(name, None);
    let (out, _) = record(world, &choice);
    assert_correct(world, &choice, &out);
    out.costs.total()
}

fn check_ordering(world: &World) {
    let circumference = costs(world, "circumference");
    for name in ["knots-vertex", "knots-door", "knots-greedy"] {
        let knots = costs(world, name);
        assert!(
            circumference > knots,
            "circumference {circumference} <= {name} {knots} on n = {}",
            world.n()
        );
    }
    assert!(costs(world, "knots-door") <= 2 * world.m() as u64);
}

#[test]
fn circumference_costs_more_than_knots_on_full_lattices() {
    for k in [6, 8, 10] {
        check_ordering(&world::lattice(k, k, &vec![true; k * k]).unwrap());
    }
}

#[test]
fn circumference_costs_more_than_knots_on_lattices_with_holes() {
    for seed in 0..10 {
        let holes = Holes::draw(8, 8, 0.2, seed).unwrap();
        check_ordering(&world::lattice(8, 8, holes.present()).unwrap());
    }
}

#[test]
fn knots_door_stays_within_2m() {
    for seed in 0..300u64 {
        let n = 1 + seed as usize % 40;
        let world = random_world(seed, n, [0, n, 3 * n][seed as usize % 3]);
        assert!(costs(&world, "knots-door") <= 2 * world.m() as u64);
    }
}

/// The first random multigraph where a plain knot is not enough: the run
/// stops with a reason, no map, and is not counted correct; the door-knot
/// oracle maps the same world.
#[test]
fn knots_vertex_says_when_it_cannot() {
    let world = (0..)
        .map(|seed| random_world(seed, 4, 6))
        .find(|w| {
            let (out, _) = record(w, &choice("knots-vertex", None));
            out.halt.is_some()
        })
        .unwrap();
    let (out, events) = record(&world, &choice("knots-vertex", None));
    let Some(Halt::Cannot(why)) = &out.halt else {
        panic!("{:?}", out.halt)
    };
    assert!(why.contains("ambiguous"), "{why}");
    assert!(out.map.is_none() && !out.correct());
    assert!(is_honest_cannot(&world, &out));
    assert!(!events.contains(&clew::event::Event::Done));
    costs(&world, "knots-door");
}
