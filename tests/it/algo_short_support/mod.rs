//! Shared by the property tests: random connected embedded multigraphs, and
//! every registered algorithm as a list of choices.

#![allow(dead_code)]

use clew::algo::{ALGORITHMS, Choice};
use clew::world::World;
use proptest::prelude::*;

/// String lengths tried for the algorithms that take one.
pub const LENGTHS: [u32; 4] = [1, 2, 3, 64];

/// Every registered algorithm, those with a length at each of [`LENGTHS`].
pub fn choices() -> Vec<Choice> {
    ALGORITHMS
        .iter()
        .flat_map(|a| {
            let lengths: Vec<Option<u32>> = if a.takes_length {
                LENGTHS.iter().map(|&l| Some(l)).collect()
            } else {
                vec![None]
            };
            lengths
                .into_iter()
                .map(|l| Choice::new(a.name, l).expect("registered"))
        })
        .collect()
}

/// Draws from a list of raw numbers, cycling, so proptest can shrink them.
struct Draw<'a> {
    raw: &'a [u32],
    at: usize,
}

impl Draw<'_> {
    fn below(&mut self, n: usize) -> usize {
        let x = self.raw[self.at % self.raw.len()];
        self.at += 1;
        x as usize % n.max(1)
    }
}

/// A connected embedded multigraph with at most `max_n` vertices and `max_m`
/// edges: a random spanning tree plus random extra edges (self-loops and
/// parallel edges included), each vertex's edge ends in random clockwise
/// order, a random start and start reference.
pub fn world(max_n: usize, max_m: usize) -> impl Strategy<Value = World> {
    (
        1..=max_n,
        0..=max_m,
        prop::collection::vec(any::<u32>(), 1..96),
    )
        .prop_map(move |(n, extra, raw)| {
            let mut draw = Draw { raw: &raw, at: 0 };
            let mut edges: Vec<(usize, usize)> = (1..n).map(|v| (draw.below(v), v)).collect();
            let extra = extra.min((max_m + 1).saturating_sub(n));
            for _ in 0..extra {
                edges.push((draw.below(n), draw.below(n)));
            }
            build(n, &edges, &mut draw)
        })
}

fn build(n: usize, edges: &[(usize, usize)], draw: &mut Draw) -> World {
    // Each vertex's edge ends (edge, side), shuffled into clockwise order.
    let mut at: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
    for (i, &(a, b)) in edges.iter().enumerate() {
        at[a].push((i, 0));
        at[b].push((i, 1));
    }
    for list in &mut at {
        for i in (1..list.len()).rev() {
            list.swap(i, draw.below(i + 1));
        }
    }
    let mut port_of = vec![[(0, 0); 2]; edges.len()];
    for (v, list) in at.iter().enumerate() {
        for (p, &(e, side)) in list.iter().enumerate() {
            port_of[e][side] = (v, p);
        }
    }
    let ports = at
        .iter()
        .map(|list| list.iter().map(|&(e, side)| port_of[e][1 - side]).collect())
        .collect();
    let start = draw.below(n);
    let start_port = draw.below(at[start].len());
    World::from_ports(ports, start, start_port).expect("a spanning tree keeps it connected")
}

/// A permutation of 0..n drawn by proptest.
pub fn permutation(n: usize) -> impl Strategy<Value = Vec<usize>> {
    Just((0..n).collect::<Vec<_>>()).prop_shuffle()
}
