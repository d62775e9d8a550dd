//! Positions for graphs that come without any: a deterministic layout, so the
//! same graph is always drawn the same way.

mod angles;
mod faces;
mod lattice;
pub mod map;
mod mover;
mod plane;
mod shape;
mod snap;
mod tutte;

use crate::world::World;
use std::collections::VecDeque;

/// Where to draw each vertex: the scenario's positions, or else a spring
/// layout of the world (the stepper, compare and the SVG export agree).
pub fn positions(world: &World, given: Option<&Vec<(f64, f64)>>) -> Vec<(f64, f64)> {
    if let Some(p) = given {
        return p.clone();
    }
    let mut edges = Vec::new();
    for v in 0..world.n() {
        for p in 0..world.degree(v) {
            let e = world.end(v, p);
            if (v, p) < (e.vertex, e.port) {
                edges.push((v, e.vertex));
            }
        }
    }
    spring(world.n(), &edges, world.start())
}

/// A typical edge length at those positions (the median), for drawing
/// self-loops at a sensible size.
pub fn typical_edge(world: &World, pos: &[(f64, f64)]) -> f64 {
    let mut lengths: Vec<f64> = (0..world.n())
        .flat_map(|v| (0..world.degree(v)).map(move |p| (v, world.end(v, p).vertex)))
        .filter(|(a, b)| a != b)
        .map(|(a, b)| ((pos[a].0 - pos[b].0).powi(2) + (pos[a].1 - pos[b].1).powi(2)).sqrt())
        .filter(|d| *d > 0.0)
        .collect();
    if lengths.is_empty() {
        return 1.0;
    }
    let mid = lengths.len() / 2;
    *lengths.select_nth_unstable_by(mid, f64::total_cmp).1
}

/// Breadth-first layers from `root`: layer i on row -i, each layer's vertices
/// side by side in discovery order, centred. Unreached vertices go on a last
/// row. Cheap (O(n + m)) and stable as a graph grows by discovery order.
pub fn layers(n: usize, neighbours: impl Fn(usize) -> Vec<usize>, root: usize) -> Vec<(f64, f64)> {
    let mut layer = vec![usize::MAX; n];
    let mut rows: Vec<Vec<usize>> = Vec::new();
    if n == 0 {
        return Vec::new();
    }
    let mut queue = VecDeque::from([root]);
    layer[root] = 0;
    while let Some(v) = queue.pop_front() {
        let l = layer[v];
        if rows.len() <= l {
            rows.push(Vec::new());
        }
        rows[l].push(v);
        for w in neighbours(v) {
            if layer[w] == usize::MAX {
                layer[w] = l + 1;
                queue.push_back(w);
            }
        }
    }
    let lost: Vec<usize> = (0..n).filter(|&v| layer[v] == usize::MAX).collect();
    if !lost.is_empty() {
        rows.push(lost);
    }
    let widest = rows.iter().map(Vec::len).max().unwrap_or(1) as f64;
    let mut pos = vec![(0.0, 0.0); n];
    for (r, row) in rows.iter().enumerate() {
        let offset = (widest - row.len() as f64) / 2.0;
        for (i, &v) in row.iter().enumerate() {
            pos[v] = (offset + i as f64, -(r as f64));
        }
    }
    pos
}

/// A force-directed layout (Fruchterman–Reingold) started from the layers,
/// with a fixed number of rounds: deterministic, for worlds of up to a few
/// hundred vertices. Larger ones keep the layered layout.
pub fn spring(n: usize, edges: &[(usize, usize)], root: usize) -> Vec<(f64, f64)> {
    let mut adj = vec![Vec::new(); n];
    for &(a, b) in edges {
        adj[a].push(b);
        adj[b].push(a);
    }
    let mut pos = layers(n, |v| adj[v].clone(), root);
    if !(3..=400).contains(&n) {
        return pos;
    }
    let side = (n as f64).sqrt();
    let k = side / (n as f64).sqrt().max(1.0);
    let mut heat = side / 4.0;
    for _ in 0..150 {
        let mut shift = vec![(0.0f64, 0.0f64); n];
        for a in 0..n {
            for b in a + 1..n {
                let (dx, dy) = (pos[a].0 - pos[b].0, pos[a].1 - pos[b].1);
                let d2 = (dx * dx + dy * dy).max(1e-4);
                let f = k * k / d2;
                shift[a].0 += dx * f;
                shift[a].1 += dy * f;
                shift[b].0 -= dx * f;
                shift[b].1 -= dy * f;
            }
        }
        for &(a, b) in edges {
            if a == b {
                continue;
            }
            let (dx, dy) = (pos[a].0 - pos[b].0, pos[a].1 - pos[b].1);
            let d = (dx * dx + dy * dy).sqrt().max(1e-2);
            let f = d / k;
            shift[a].0 -= dx * f;
            shift[a].1 -= dy * f;
            shift[b].0 += dx * f;
            shift[b].1 += dy * f;
        }
        for v in 0..n {
            let (sx, sy) = shift[v];
            let len = (sx * sx + sy * sy).sqrt().max(1e-9);
            let step = len.min(heat);
            pos[v].0 += sx / len * step;
            pos[v].1 += sy / len * step;
        }
        heat *= 0.96;
    }
    pos
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_put_each_breadth_first_layer_on_its_own_row() {
        // A path 0 - 1 - 2 and a leaf 3 on 0.
        let adj = [vec![1, 3], vec![0, 2], vec![1], vec![0]];
        let pos = layers(4, |v| adj[v].clone(), 0);
        assert_eq!(pos[0].1, 0.0);
        assert_eq!(pos[1].1, -1.0);
        assert_eq!(pos[3].1, -1.0);
        assert_eq!(pos[2].1, -2.0);
        assert_ne!(pos[1].0, pos[3].0);
    }

    #[test]
    fn spring_is_deterministic_and_separates_vertices() {
        let edges = [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2)];
        let a = spring(4, &edges, 0);
        let b = spring(4, &edges, 0);
        assert_eq!(a, b);
        for i in 0..4 {
            for j in i + 1..4 {
                let d = ((a[i].0 - a[j].0).powi(2) + (a[i].1 - a[j].1).powi(2)).sqrt();
                assert!(d > 0.1, "{i} and {j} overlap: {a:?}");
            }
        }
    }
}
