//! A drawing without crossings for any planar map, whatever its shape:
//! Tutte's barycentric drawing of a triangulation that contains the map.
//!
//! Every face of the simple graph gets a ring of new vertices, one per
//! corner, each joined to the corner's two ends and to its ring neighbours,
//! and (except the outer face) a centre joined to the whole ring. That is a
//! triangulated disk bounded by the outer face's ring with no edge across
//! it, so with the ring fixed on a convex polygon every vertex at the
//! average of its neighbours is a planar drawing (Tutte; Floater), and the
//! map inside keeps its rotation. Ugly but sure: the caller smooths it.

use super::angles::conjugate_gradient;
use super::plane::P;
use super::shape::Shape;
use std::f64::consts::TAU;

/// Positions for the map's vertices, or `None` for a map too small to need
/// it or one that is not connected.
pub fn tutte(
    rot_len: usize,
    shape: &Shape,
    rot: &super::map::Rotation,
    hint: &[P],
) -> Option<Vec<P>> {
    let n = rot_len;
    if n < 3 || shape.edges.len() + 1 < n {
        return None;
    }
    // Darts along kept doors; a face walk turns to the next kept door.
    let kept_doors: Vec<Vec<usize>> = (0..n)
        .map(|v| (0..rot[v].len()).filter(|&i| shape.kept[v][i]).collect())
        .collect();
    if kept_doors.iter().any(Vec::is_empty) {
        return None;
    }
    let mut first = vec![0usize; n + 1];
    for v in 0..n {
        first[v + 1] = first[v] + kept_doors[v].len();
    }
    let rank = |v: usize, door: usize| kept_doors[v].binary_search(&door).unwrap();
    let darts = first[n];
    let mut face_of = vec![usize::MAX; darts];
    let mut walks: Vec<Vec<usize>> = Vec::new();
    for v in 0..n {
        for r in 0..kept_doors[v].len() {
            if face_of[first[v] + r] != usize::MAX {
                continue;
            }
            let f = walks.len();
            let mut walk = Vec::new();
            let (mut x, mut k) = (v, r);
            loop {
                face_of[first[x] + k] = f;
                walk.push(x);
                let (w, j) = rot[x][kept_doors[x][k]].unwrap();
                let next = (rank(w, j) + 1) % kept_doors[w].len();
                (x, k) = (w, next);
                if (x, k) == (v, r) {
                    break;
                }
            }
            walks.push(walk);
        }
    }
    if walks.iter().any(|w| w.len() < 3) {
        return None;
    }
    let outer = (0..walks.len()).max_by_key(|&f| (walks[f].len(), usize::MAX - f))?;
    // Vertices: the map's, then each face's ring, then the inner centres.
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in &shape.edges {
        adj[a].push(b);
        adj[b].push(a);
    }
    let mut fixed: Vec<Option<P>> = vec![None; n];
    let (mut cx, mut cy) = (0.0, 0.0);
    for p in hint.iter().take(n) {
        cx += p.0 / n as f64;
        cy += p.1 / n as f64;
    }
    let radius = (n as f64).sqrt().max(2.0);
    for (f, walk) in walks.iter().enumerate() {
        let k = walk.len();
        let base = adj.len();
        adj.resize(base + k, Vec::new());
        fixed.resize(base + k, None);
        for t in 0..k {
            let r = base + t;
            let (a, b) = (walk[t], walk[(t + 1) % k]);
            let next = base + (t + 1) % k;
            for x in [a, b, next] {
                adj[r].push(x);
                adj[x].push(r);
            }
            if f == outer {
                // The outer walk goes clockwise round the map.
                let angle = -TAU * t as f64 / k as f64;
                fixed[r] = Some((cx + radius * angle.cos(), cy + radius * angle.sin()));
            }
        }
        if f != outer {
            let z = adj.len();
            adj.push(Vec::new());
            fixed.push(None);
            for t in 0..k {
                adj[z].push(base + t);
                adj[base + t].push(z);
            }
        }
    }
    let total = adj.len();
    let mut out = vec![(cx, cy); total];
    for v in 0..total {
        if let Some(p) = fixed[v] {
            out[v] = p;
        } else if v < n && v < hint.len() {
            out[v] = hint[v];
        }
    }
    for axis in 0..2 {
        let coord = |p: P| if axis == 0 { p.0 } else { p.1 };
        let mut b = vec![0.0; total];
        for v in 0..total {
            if let Some(p) = fixed[v] {
                b[v] = coord(p);
            } else {
                b[v] = adj[v].iter().filter_map(|&w| fixed[w]).map(coord).sum();
            }
        }
        let mut mul = |x: &[f64], y: &mut [f64]| {
            for v in 0..total {
                y[v] = if fixed[v].is_some() {
                    x[v]
                } else {
                    let free: f64 = adj[v]
                        .iter()
                        .filter(|&&w| fixed[w].is_none())
                        .map(|&w| x[w])
                        .sum();
                    adj[v].len() as f64 * x[v] - free
                };
            }
        };
        let start: Vec<f64> = out.iter().map(|&p| coord(p)).collect();
        let diag: Vec<f64> = (0..total)
            .map(|v| {
                if fixed[v].is_some() {
                    1.0
                } else {
                    adj[v].len() as f64
                }
            })
            .collect();
        let x = conjugate_gradient(&mut mul, &diag, &b, start, 1e-12, 4 * total + 100);
        for v in 0..total {
            if axis == 0 {
                out[v].0 = x[v];
            } else {
                out[v].1 = x[v];
            }
        }
    }
    out.truncate(n);
    Some(out)
}
