//! `bounded` with a string at least as long as the most segments
//! `circumference` ever lays costs exactly what `circumference` costs — here
//! checked event for event, which implies the same crossings by intent — and
//! a shorter string does change the run.

use crate::common;

use clew::scenario;
use clew::world::{self, World};
use common::*;
use std::path::Path;

/// Compares bounded to circumference on `world` for l = n, l = the most
/// segments circumference lays, and one less.
fn check(world: &World) {
    let (circ, circ_events) = record(world, &choice("circumference", None));
    assert_correct(world, &choice("circumference", None), &circ);
    let need = most_laid(&circ_events);
    assert!(
        need as usize <= world.n(),
        "a simple path plus e has at most n segments"
    );
    for l in [world.n() as u32, need.max(1), need + 3] {
        let bounded = choice("bounded", Some(l));
        let (out, events) = record(world, &bounded);
        assert_correct(world, &bounded, &out);
        assert_eq!(by_intent(&out), by_intent(&circ), "bounded --length {l}");
        assert_eq!(events, circ_events, "bounded --length {l}");
        assert_eq!(out.map, circ.map);
    }
    if need >= 2 {
        // Short of what circumference lays, the string must run out somewhere.
        let bounded = choice("bounded", Some(need - 1));
        let (out, events) = record(world, &bounded);
        assert_correct(world, &bounded, &out);
        assert_ne!(events, circ_events, "bounded --length {}", need - 1);
        assert!(most_laid(&events) < need);
    }
}

#[test]
fn long_enough_bounded_is_circumference_on_random_worlds() {
    for seed in 0..400u64 {
        let n = 1 + (seed as usize) % 25;
        let extra = [0, n / 3, n, 3 * n][seed as usize % 4];
        check(&random_world(seed, n, extra));
    }
}

#[test]
fn long_enough_bounded_is_circumference_on_lattices_and_cycles() {
    for k in [2, 3, 5, 8, 12] {
        check(&world::lattice(k, k, &vec![true; k * k]).unwrap());
    }
    for n in [1, 2, 3, 4, 9, 30] {
        check(&world::cycle(n).unwrap());
    }
    for seed in 0..10 {
        let holes = scenario::Holes::draw(12, 12, 0.2, seed).unwrap();
        check(&world::lattice(12, 12, holes.present()).unwrap());
    }
}

#[test]
fn long_enough_bounded_is_circumference_on_shipped_scenarios() {
    let mut seen = 0;
    for entry in std::fs::read_dir(Path::new("scenarios")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "ron") {
            let scenario = scenario::load(&path).unwrap();
            check(&scenario.world);
            seen += 1;
        }
    }
    assert!(seen > 0, "no shipped scenario found");
}

/// Short strings: every length from 1 up maps correctly, and the most
/// segments laid never exceeds the length.
#[test]
fn every_length_maps_correctly() {
    for seed in 0..80u64 {
        let n = 2 + (seed as usize) % 20;
        let world = random_world(seed, n, n);
        for l in 1..=n as u32 + 1 {
            let bounded = choice("bounded", Some(l));
            let (out, events) = record(&world, &bounded);
            assert_correct(&world, &bounded, &out);
            assert!(most_laid(&events) <= l);
            assert!(
                !events
                    .iter()
                    .any(|e| matches!(e, clew::event::Event::Refused { .. }))
            );
        }
    }
}
