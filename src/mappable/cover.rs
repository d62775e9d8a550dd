//! No oracle: the 2-fold cover.
//!
//! Take two copies of W and re-join one edge that closes a cycle (any edge
//! off a spanning tree: a self-loop, a second parallel door, or a chord)
//! across the copies; every other edge stays in its copy, and every room
//! keeps its rotation. The result is connected (the tree joins each copy,
//! the crossed edge joins the copies) and has 2n rooms, and the map
//! "forget the copy" sends each (room, entry port) state to one of W's with
//! the same degree and the same successors door by door. So a robot that
//! senses only degrees meets the same degrees on every walk in both: no
//! robot without an oracle can map a world with a cycle. A tree has no
//! edge off its spanning tree; it is its own universal cover.

use crate::world::World;
use std::collections::VecDeque;

/// The first edge off the breadth-first spanning tree from the start, as
/// its smaller end (vertex, port), or `None` for a tree.
pub fn chord(world: &World) -> Option<(usize, usize)> {
    let n = world.n();
    let mut tree_port: Vec<Option<(usize, usize)>> = vec![None; n];
    let mut seen = vec![false; n];
    seen[world.start()] = true;
    let mut queue = VecDeque::from([world.start()]);
    while let Some(v) = queue.pop_front() {
        for p in 0..world.degree(v) {
            let e = world.end(v, p);
            if !seen[e.vertex] {
                seen[e.vertex] = true;
                tree_port[e.vertex] = Some((e.vertex, e.port));
                queue.push_back(e.vertex);
            }
        }
    }
    world.edges().find_map(|(v, p, e)| {
        let tree = tree_port[e.vertex] == Some((e.vertex, e.port)) || tree_port[v] == Some((v, p));
        (!tree).then_some((v, p))
    })
}

/// The 2-fold cover of `world` that crosses the copies along the edge at
/// `(v, p)`; copy 0 holds the start. Room x of copy c is room x + c·n.
pub fn double_cover(
    world: &World,
    (v, p): (usize, usize),
) -> Result<World, crate::world::BuildError> {
    let n = world.n();
    let far = world.end(v, p);
    let crossed = |x: usize, q: usize| (x, q) == (v, p) || (x, q) == (far.vertex, far.port);
    let ports: Vec<Vec<(usize, usize)>> = (0..2 * n)
        .map(|room| {
            let (x, copy) = (room % n, room / n);
            (0..world.degree(x))
                .map(|q| {
                    let e = world.end(x, q);
                    let to = if crossed(x, q) { 1 - copy } else { copy };
                    (e.vertex + to * n, e.port)
                })
                .collect()
        })
        .collect();
    World::from_ports(ports, world.start(), world.start_port())
}
