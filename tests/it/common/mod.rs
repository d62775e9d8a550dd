//! Shared by the tests of the long-string and knotted-string algorithms.
#![allow(dead_code)]

use clew::algo::Choice;
use clew::body::Halt;
use clew::event::{Event, Intent};
use clew::run::{Outcome, run};
use clew::world::World;
use std::sync::Arc;

/// The algorithms this test suite covers, with a length where one is needed.
pub fn choice(name: &str, length: Option<u32>) -> Choice {
    Choice::new(name, length).unwrap()
}

/// Runs and records every event.
pub fn record(world: &World, choice: &Choice) -> (Outcome, Vec<Event>) {
    let world = Arc::new(world.clone());
    let mut events = Vec::new();
    let out = run(&world, choice, Some(50_000_000), &mut events);
    (out, events)
}

/// A small deterministic generator (splitmix64), so a test world is a seed.
pub struct Mix(pub u64);

impl Mix {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    pub fn below(&mut self, k: usize) -> usize {
        (self.next() % k as u64) as usize
    }

    pub fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            let j = self.below(i + 1);
            v.swap(i, j);
        }
    }
}

/// A random connected embedded multigraph: a random spanning tree on `n`
/// vertices plus `extra` random edges (self-loops and parallel edges
/// allowed), each vertex's edge ends in a random clockwise order, a random
/// start and start reference.
pub fn random_world(seed: u64, n: usize, extra: usize) -> World {
    embed(seed, n, extra, false)
}

/// As [`random_world`], but simple: no self-loop, no parallel edge.
pub fn random_simple_world(seed: u64, n: usize, extra: usize) -> World {
    embed(seed, n, extra, true)
}

fn embed(seed: u64, n: usize, extra: usize, simple: bool) -> World {
    let mut rng = Mix(seed);
    let mut edges = Vec::new();
    for v in 1..n {
        edges.push((rng.below(v), v));
    }
    for _ in 0..extra {
        let (a, b) = (rng.below(n), rng.below(n));
        let taken = |e: &(usize, usize)| *e == (a, b) || *e == (b, a);
        if !simple || (a != b && !edges.iter().any(taken)) {
            edges.push((a, b));
        }
    }
    // The ends at each vertex, as (edge, side).
    let mut ends: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
    for (i, &(a, b)) in edges.iter().enumerate() {
        ends[a].push((i, 0));
        ends[b].push((i, 1));
    }
    for list in &mut ends {
        rng.shuffle(list);
    }
    let mut place = vec![[(0, 0); 2]; edges.len()];
    for (v, list) in ends.iter().enumerate() {
        for (p, &(i, side)) in list.iter().enumerate() {
            place[i][side] = (v, p);
        }
    }
    let mut ports: Vec<Vec<(usize, usize)>> = ends.iter().map(|l| vec![(0, 0); l.len()]).collect();
    for [x, y] in place {
        ports[x.0][x.1] = y;
        ports[y.0][y.1] = x;
    }
    let start = rng.below(n);
    let start_port = if ports[start].is_empty() {
        0
    } else {
        rng.below(ports[start].len())
    };
    World::from_ports(ports, start, start_port).unwrap()
}

/// Whether some vertex has two ports to the same neighbour (a self-loop
/// counts: both its ends lead to the vertex itself).
pub fn has_repeated_neighbour(world: &World) -> bool {
    (0..world.n()).any(|v| {
        let mut seen: Vec<usize> = (0..world.degree(v))
            .map(|p| world.end(v, p).vertex)
            .collect();
        seen.sort_unstable();
        seen.windows(2).any(|w| w[0] == w[1])
    })
}

/// A twin of `world`: vertices renamed by a random permutation and a few
/// vertices' port numberings turned.
pub fn twin(world: &World, seed: u64) -> World {
    let mut rng = Mix(seed ^ 0xABCD_EF01);
    let mut perm: Vec<usize> = (0..world.n()).collect();
    rng.shuffle(&mut perm);
    let mut w = world.relabelled(&perm);
    for _ in 0..3 {
        let v = rng.below(w.n());
        let k = rng.below(w.degree(v).max(1));
        w = w.rotated(v, k);
    }
    w
}

/// The most segments laid at once, read from the event stream.
pub fn most_laid(events: &[Event]) -> u32 {
    let (mut laid, mut most, mut holding, mut tied) = (0u32, 0u32, true, false);
    for e in events {
        match e {
            Event::Go { .. } if holding && tied => laid += 1,
            Event::Rewind { .. } => laid -= 1,
            Event::Drop => holding = false,
            Event::PickUp => holding = true,
            Event::Tie { .. } => tied = true,
            Event::Untie => tied = false,
            _ => {}
        }
        most = most.max(laid);
    }
    most
}

/// The crossings by intent, as (explore, travel, validate, retrace, rewind).
pub fn by_intent(out: &Outcome) -> [u64; 5] {
    Intent::ALL.map(|i| out.costs.get(i))
}

/// Asserts the run mapped the world correctly.
pub fn assert_correct(world: &World, choice: &Choice, out: &Outcome) {
    assert!(
        out.correct(),
        "{} on {:?}: halt {:?}, check {:?}",
        choice.label(),
        world.to_ports(),
        out.halt,
        out.check
    );
}

/// A knots-vertex stop is allowed only where a plain knot cannot tell two
/// doors apart, and never comes with a map.
pub fn is_honest_cannot(world: &World, out: &Outcome) -> bool {
    matches!(out.halt, Some(Halt::Cannot(_)))
        && out.map.is_none()
        && !out.correct()
        && has_repeated_neighbour(world)
}
