//! The ideal drawing of a map: an angle for every corner, then door
//! directions along a breadth-first tree, then positions that fit those
//! directions with unit edges as well as they can.
//!
//! Angles are the least-squares closest to their targets (90° in a 4-face,
//! (k - 2)·180/k in a closed k-face) under the constraints that make a
//! drawing close up: the corners of a vertex sum to 360°, the corners of a
//! closed inner face to (k - 2)·180°. A lattice, holes and all, meets every
//! target with unit edges, so it comes out as an exact grid.

use super::faces::Faces;
use super::map::Rotation;
use super::plane::P;
use std::collections::VecDeque;
use std::f64::consts::{PI, TAU};

/// Corner angles in radians, indexed like `Faces::face`.
pub fn corner_angles(rot: &Rotation, faces: &Faces, outer: Option<usize>) -> Vec<f64> {
    let n = rot.len();
    let corners = faces.face.len();
    let mut target = vec![0.0; corners];
    let mut weight = vec![0.0; corners];
    for (v, doors) in rot.iter().enumerate() {
        let d = doors.len();
        let mut fixed = 0.0;
        let mut free = 0;
        for i in 0..d {
            let c = faces.corner(v, i);
            let f = faces.face[c];
            let k = faces.len[f] as f64;
            if faces.open[f] {
                free += 1;
            } else if Some(f) == outer {
                target[c] = (k + 2.0) * PI / k;
                weight[c] = 0.01;
            } else {
                target[c] = ((k - 2.0) * PI / k).max(0.1);
                weight[c] = if k <= 4.0 { 1.0 } else { (4.0 / k).powi(2) };
                fixed += target[c];
            }
        }
        // Open corners share what the closed ones leave of the full turn.
        let share = ((TAU - fixed) / free.max(1) as f64).max(0.2);
        for i in 0..d {
            let c = faces.corner(v, i);
            if faces.open[faces.face[c]] {
                target[c] = share;
                weight[c] = 0.01;
            }
        }
    }
    // Constraint rows: one per vertex with corners, one per closed inner face.
    let mut row_of_face = vec![usize::MAX; faces.count()];
    let mut rows = n;
    let mut rhs: Vec<f64> = vec![TAU; n];
    // In a complete map the outer face's sum follows from the others.
    let complete = !faces.open.iter().any(|&o| o);
    for (f, row) in row_of_face.iter_mut().enumerate() {
        if !faces.open[f] && (Some(f) != outer || !complete) {
            *row = rows;
            rows += 1;
            let turn = if Some(f) == outer { 2.0 } else { -2.0 };
            rhs.push((faces.len[f] as f64 + turn) * PI);
        }
    }
    let vertex_of: Vec<usize> = (0..n)
        .flat_map(|v| std::iter::repeat_n(v, rot[v].len()))
        .collect();
    let active: Vec<bool> = (0..rows).map(|r| r >= n || !rot[r].is_empty()).collect();
    // A·x: each row sums its corners.
    let apply_a = |x: &[f64], out: &mut [f64]| {
        out.iter_mut().for_each(|o| *o = 0.0);
        for c in 0..corners {
            out[vertex_of[c]] += x[c];
            let r = row_of_face[faces.face[c]];
            if r != usize::MAX {
                out[r] += x[c];
            }
        }
    };
    let apply_at = |l: &[f64], out: &mut [f64]| {
        for c in 0..corners {
            let r = row_of_face[faces.face[c]];
            out[c] = l[vertex_of[c]] + if r != usize::MAX { l[r] } else { 0.0 };
        }
    };
    let mut tmp = vec![0.0; corners];
    let mut mul = |l: &[f64], out: &mut [f64]| {
        apply_at(l, &mut tmp);
        for c in 0..corners {
            tmp[c] /= weight[c];
        }
        apply_a(&tmp, out);
        for r in 0..rows {
            if !active[r] {
                out[r] = l[r];
            }
        }
    };
    let mut b = vec![0.0; rows];
    apply_a(&target, &mut b);
    for r in 0..rows {
        b[r] = if active[r] { rhs[r] - b[r] } else { 0.0 };
    }
    let mut diag = vec![0.0; rows];
    for c in 0..corners {
        diag[vertex_of[c]] += 1.0 / weight[c];
        let r = row_of_face[faces.face[c]];
        if r != usize::MAX {
            diag[r] += 1.0 / weight[c];
        }
    }
    for r in 0..rows {
        if !active[r] {
            diag[r] = 1.0;
        }
    }
    let lambda = conjugate_gradient(&mut mul, &diag, &b, vec![0.0; rows], 1e-9, 2 * rows + 50);
    let mut theta = vec![0.0; corners];
    apply_at(&lambda, &mut theta);
    for c in 0..corners {
        theta[c] = target[c] + theta[c] / weight[c];
    }
    // Keep every corner open so each door has a direction of its own.
    for v in 0..n {
        let range = faces.first[v]..faces.first[v + 1];
        let min = 0.05;
        let sum: f64 = theta[range.clone()].iter().map(|t| t.max(min)).sum();
        for t in &mut theta[range] {
            *t = t.max(min) * TAU / sum;
        }
    }
    theta
}

/// Solves M x = b for a symmetric positive definite M given as a product,
/// preconditioned by M's diagonal `diag` (weights of very different sizes
/// would otherwise cost thousands of iterations).
pub fn conjugate_gradient(
    mul: &mut dyn FnMut(&[f64], &mut [f64]),
    diag: &[f64],
    b: &[f64],
    mut x: Vec<f64>,
    tol: f64,
    max_iter: usize,
) -> Vec<f64> {
    let len = b.len();
    let mut ax = vec![0.0; len];
    mul(&x, &mut ax);
    let mut r: Vec<f64> = (0..len).map(|i| b[i] - ax[i]).collect();
    let inv: Vec<f64> = diag
        .iter()
        .map(|d| if *d > 1e-300 { 1.0 / d } else { 1.0 })
        .collect();
    let mut z: Vec<f64> = (0..len).map(|i| r[i] * inv[i]).collect();
    let mut p = z.clone();
    let mut rz: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
    let scale = b.iter().map(|v| v * v).sum::<f64>().max(1.0);
    let mut ap = vec![0.0; len];
    for _ in 0..max_iter {
        let rr: f64 = r.iter().map(|v| v * v).sum();
        if rr <= tol * tol * scale {
            break;
        }
        mul(&p, &mut ap);
        let pap: f64 = p.iter().zip(&ap).map(|(a, b)| a * b).sum();
        if pap.abs() < 1e-300 {
            break;
        }
        let alpha = rz / pap;
        for i in 0..len {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
            z[i] = r[i] * inv[i];
        }
        let next: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
        let beta = next / rz;
        rz = next;
        for i in 0..len {
            p[i] = z[i] + beta * p[i];
        }
    }
    x
}

/// One axis of the solver's start: `warm` where it has the vertex, else the
/// tree's offset from the first neighbour placed before it. Roots keep the
/// tree's place: their rows pin them there.
fn warm_start(
    tree: &[P],
    warm: &[P],
    adj: &[Vec<(usize, f64, f64)>],
    roots: &[bool],
    axis: usize,
) -> Vec<f64> {
    let coord = |p: P| if axis == 0 { p.0 } else { p.1 };
    let mut start: Vec<f64> = tree.iter().map(|&p| coord(p)).collect();
    for v in 0..tree.len() {
        if roots[v] {
            continue;
        }
        if v < warm.len() && warm[v].0.is_finite() && warm[v].1.is_finite() {
            start[v] = coord(warm[v]);
        } else if let Some(&(w, _, _)) = adj[v].iter().find(|&&(w, _, _)| w < v) {
            start[v] = start[w] + coord(tree[v]) - coord(tree[w]);
        }
    }
    start
}

/// Door directions (radians, x east, y north) turned out along a breadth-first
/// tree from vertex 0, whose door 0 points north; vertices the tree does not
/// reach (a map that is not connected) start their own tree pointing north.
pub fn door_directions(rot: &Rotation, faces: &Faces, theta: &[f64]) -> Vec<Vec<f64>> {
    let n = rot.len();
    let mut dir: Vec<Vec<f64>> = vec![Vec::new(); n];
    let set = |dir: &mut Vec<Vec<f64>>, v: usize, j: usize, a: f64| {
        let d = rot[v].len();
        let mut at = vec![0.0; d];
        at[j] = a;
        for k in 1..d {
            let i = (j + k) % d;
            let prev = (i + d - 1) % d;
            at[i] = at[prev] - theta[faces.corner(v, prev)];
        }
        dir[v] = at;
    };
    let mut seen = vec![false; n];
    for root in 0..n {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        if !rot[root].is_empty() {
            set(&mut dir, root, 0, PI / 2.0);
        }
        let mut queue = VecDeque::from([root]);
        while let Some(v) = queue.pop_front() {
            for i in 0..rot[v].len() {
                if let Some((w, j)) = rot[v][i]
                    && !seen[w]
                {
                    seen[w] = true;
                    let a = dir[v][i] + PI;
                    set(&mut dir, w, j, a);
                    queue.push_back(w);
                }
            }
        }
    }
    dir
}

/// Positions whose edges best match the directions with unit length
/// (least squares, vertex 0 at the origin). The solver starts from `warm`,
/// the fit of the map this one extends, with each new vertex placed off an
/// older neighbour as the tree places it: one augmentation moves the optimum
/// little, so this takes a fraction of the iterations a cold start takes.
pub fn fit_positions(rot: &Rotation, dir: &[Vec<f64>], warm: &[P]) -> Vec<P> {
    fit(rot, dir, Some(warm))
}

/// The positions a breadth-first tree from vertex 0 gives, each vertex one
/// unit from its parent along the edge's direction, with no fitting of the
/// other edges. On a map of genus > 0 the fit would pull the wrap-around
/// cycles shut and fold every vertex onto a few points; the tree unfolds
/// the map instead (a torus lattice into a piece of the plane lattice, each
/// vertex on a point of its own).
pub fn tree_positions(rot: &Rotation, dir: &[Vec<f64>]) -> Vec<(f64, f64)> {
    fit(rot, dir, None)
}

fn fit(rot: &Rotation, dir: &[Vec<f64>], warm: Option<&[P]>) -> Vec<(f64, f64)> {
    let n = rot.len();
    let mut pos = vec![(f64::NAN, f64::NAN); n];
    let mut edges: Vec<(usize, usize, f64, f64)> = Vec::new();
    for v in 0..n {
        for (i, d) in rot[v].iter().enumerate() {
            if let Some((w, j)) = *d
                && v != w
                && (v, i) < (w, j)
            {
                let (a, b) = (dir[v][i], dir[w][j] + PI);
                let (mut x, mut y) = (a.cos() + b.cos(), a.sin() + b.sin());
                let len = (x * x + y * y).sqrt();
                if len < 1e-6 {
                    (x, y) = (a.cos(), a.sin());
                } else {
                    (x, y) = (x / len, y / len);
                }
                edges.push((v, w, x, y));
            }
        }
    }
    // The tree's own positions, the starting point.
    let mut adj: Vec<Vec<(usize, f64, f64)>> = vec![Vec::new(); n];
    for &(v, w, x, y) in &edges {
        adj[v].push((w, x, y));
        adj[w].push((v, -x, -y));
    }
    let mut origin = 0.0;
    for root in 0..n {
        if !pos[root].0.is_nan() {
            continue;
        }
        pos[root] = (origin, 0.0);
        let mut queue = VecDeque::from([root]);
        while let Some(v) = queue.pop_front() {
            for &(w, x, y) in &adj[v] {
                if pos[w].0.is_nan() {
                    pos[w] = (pos[v].0 + x, pos[v].1 + y);
                    queue.push_back(w);
                }
            }
        }
        origin += 2.0;
    }
    let Some(warm) = warm else {
        return pos;
    };
    let roots: Vec<bool> = {
        let mut r = vec![false; n];
        let mut seen = vec![false; n];
        for s in 0..n {
            if !seen[s] {
                r[s] = true;
                let mut stack = vec![s];
                seen[s] = true;
                while let Some(v) = stack.pop() {
                    for &(w, _, _) in &adj[v] {
                        if !seen[w] {
                            seen[w] = true;
                            stack.push(w);
                        }
                    }
                }
            }
        }
        r
    };
    let mul = |x: &[f64], out: &mut [f64]| {
        for v in 0..n {
            out[v] = if roots[v] {
                x[v]
            } else {
                adj[v].iter().map(|&(w, _, _)| x[v] - x[w]).sum()
            };
        }
    };
    for axis in 0..2 {
        let b: Vec<f64> = (0..n)
            .map(|v| {
                if roots[v] {
                    if axis == 0 { pos[v].0 } else { pos[v].1 }
                } else {
                    // Edges point away from v: p_v - p_w should be -d.
                    adj[v]
                        .iter()
                        .map(|&(_, x, y)| -(if axis == 0 { x } else { y }))
                        .sum()
                }
            })
            .collect();
        // Roots stay where the tree put them; their rows pin them.
        let mut b = b;
        for v in 0..n {
            if !roots[v] {
                for &(w, _, _) in &adj[v] {
                    if roots[w] {
                        b[v] += if axis == 0 { pos[w].0 } else { pos[w].1 };
                    }
                }
            }
        }
        let mut mul_free = |x: &[f64], out: &mut [f64]| {
            mul(x, out);
            for v in 0..n {
                if !roots[v] {
                    for &(w, _, _) in &adj[v] {
                        if roots[w] {
                            out[v] += x[w];
                        }
                    }
                }
            }
        };
        let start = warm_start(&pos, warm, &adj, &roots, axis);
        let diag: Vec<f64> = (0..n)
            .map(|v| if roots[v] { 1.0 } else { adj[v].len() as f64 })
            .collect();
        let x = conjugate_gradient(&mut mul_free, &diag, &b, start, 1e-6, 2 * n + 20);
        for v in 0..n {
            if axis == 0 {
                pos[v].0 = x[v];
            } else {
                pos[v].1 = x[v];
            }
        }
    }
    pos
}
