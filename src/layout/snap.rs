//! Lattice corners: when a map could be a piece of the square grid (degrees
//! at most 4, closed faces of even length at least 4), round its corner
//! angles to multiples of 90° such that each vertex still makes a full turn
//! and each closed inner face of length k still turns (k - 2)·180°. The
//! rounding that needs repair is fixed along alternating paths of the
//! vertex-face incidence graph, cheapest first (an orthogonal
//! representation in Tamassia's sense, without bends).

use super::faces::Faces;
use super::map::Rotation;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::f64::consts::FRAC_PI_2;

/// Corner angles in right angles, or `None` when the map is no lattice piece
/// or no such rounding exists.
pub fn snap(
    rot: &Rotation,
    faces: &Faces,
    outer: Option<usize>,
    theta: &[f64],
) -> Option<Vec<f64>> {
    let n = rot.len();
    if rot.iter().any(|d| d.len() > 4 || d.is_empty()) {
        return None;
    }
    let nf = faces.count();
    // Nodes: vertices 0..n, faces n..n+nf; a slack face takes any sum.
    // The outer face is held to its sum too: without it nothing would
    // straighten a lattice's rim.
    let slack: Vec<bool> = faces.open.clone();
    for (f, &s) in slack.iter().enumerate() {
        if !s && Some(f) != outer && (faces.len[f] < 4 || faces.len[f] % 2 == 1) {
            return None;
        }
    }
    let corners = faces.face.len();
    let vertex_of: Vec<usize> = (0..n)
        .flat_map(|v| std::iter::repeat_n(v, rot[v].len()))
        .collect();
    let units: Vec<f64> = theta.iter().map(|t| t / FRAC_PI_2).collect();
    // A corner takes at least one right angle, so at most 5 - degree.
    let top: Vec<i32> = vertex_of.iter().map(|&v| 5 - rot[v].len() as i32).collect();
    let mut x: Vec<i32> = (0..corners)
        .map(|c| (units[c].round() as i32).clamp(1, top[c]))
        .collect();
    let mut excess = vec![-4i32; n + nf];
    for f in 0..nf {
        let turn = if Some(f) == outer { 4 } else { -4 };
        excess[n + f] = -(2 * faces.len[f] as i32 + turn);
    }
    for c in 0..corners {
        excess[vertex_of[c]] += x[c];
        excess[n + faces.face[c]] += x[c];
    }
    let mut at: Vec<Vec<usize>> = vec![Vec::new(); n + nf];
    for c in 0..corners {
        at[vertex_of[c]].push(c);
        at[n + faces.face[c]].push(c);
    }
    let is_slack = |node: usize| node >= n && slack[node - n];
    // One unit at a time from a node with excess to one with the opposite
    // excess (or a slack face), alternately lowering and raising corners.
    let mut guard = 0;
    while let Some(s) = (0..n + nf).find(|&k| !is_slack(k) && excess[k] != 0) {
        guard += 1;
        if guard > 4 * corners + 16 {
            return None;
        }
        let sign = excess[s].signum();
        // Dijkstra over (node, whether the next change lowers).
        let mut best: Vec<f64> = vec![f64::INFINITY; n + nf];
        let mut via: Vec<usize> = vec![usize::MAX; n + nf];
        let mut heap = BinaryHeap::new();
        best[s] = 0.0;
        heap.push(Reverse((0u64, s)));
        let mut end = None;
        while let Some(Reverse((key, node))) = heap.pop() {
            if key > (best[node] * 1e9) as u64 {
                continue;
            }
            let depth = path_len(node, s, &via, &vertex_of, faces, n);
            // Along the path the changes alternate, starting against the excess.
            let lower = depth.is_multiple_of(2) == (sign > 0);
            if node != s
                && (is_slack(node) || excess[node] * if depth % 2 == 1 { sign } else { -sign } > 0)
            {
                end = Some(node);
                break;
            }
            for &c in &at[node] {
                let next = if node < n {
                    n + faces.face[c]
                } else {
                    vertex_of[c]
                };
                if next == node || (lower && x[c] <= 1) || (!lower && x[c] >= top[c]) {
                    continue;
                }
                let change = if lower { -1.0 } else { 1.0 };
                let cost = ((units[c] - (x[c] as f64 + change)).abs()
                    - (units[c] - x[c] as f64).abs())
                .max(0.0)
                    + 1e-3;
                let d = best[node] + cost;
                if d < best[next] - 1e-12 && next != s {
                    best[next] = d;
                    via[next] = c;
                    heap.push(Reverse(((d * 1e9) as u64, next)));
                }
            }
        }
        let mut node = end?;
        // Walk back, applying the alternating changes.
        let depth = path_len(node, s, &via, &vertex_of, faces, n);
        let mut k = depth;
        while node != s {
            let c = via[node];
            let lower = (k - 1).is_multiple_of(2) == (sign > 0);
            let change = if lower { -1 } else { 1 };
            x[c] += change;
            excess[vertex_of[c]] += change;
            excess[n + faces.face[c]] += change;
            node = if node < n {
                n + faces.face[c]
            } else {
                vertex_of[c]
            };
            k -= 1;
        }
    }
    Some(x.iter().map(|&u| u as f64 * FRAC_PI_2).collect())
}

fn path_len(
    mut node: usize,
    s: usize,
    via: &[usize],
    vertex_of: &[usize],
    faces: &Faces,
    n: usize,
) -> usize {
    let mut k = 0;
    while node != s {
        let c = via[node];
        node = if node < n {
            n + faces.face[c]
        } else {
            vertex_of[c]
        };
        k += 1;
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::angles::corner_angles;

    /// A k × k lattice, vertex r*k+c, doors clockwise from north.
    fn grid(k: usize, skip: &[usize]) -> Rotation {
        let id = |r: usize, c: usize| r * k + c;
        let mut rot: Rotation = vec![Vec::new(); k * k];
        let nb = |r: usize, c: usize, d: usize| -> Option<usize> {
            let (r2, c2) = match d {
                0 => (r.checked_sub(1)?, c),
                1 => (r, c + 1),
                2 => (r + 1, c),
                _ => (r, c.checked_sub(1)?),
            };
            (r2 < k && c2 < k && !skip.contains(&id(r2, c2))).then_some(id(r2, c2))
        };
        for r in 0..k {
            for c in 0..k {
                if skip.contains(&id(r, c)) {
                    continue;
                }
                for d in 0..4 {
                    if let Some(w) = nb(r, c, d) {
                        rot[id(r, c)].push(Some((w, 0)));
                    }
                }
            }
        }
        let keep: Vec<usize> = (0..k * k).filter(|v| !skip.contains(v)).collect();
        let new = |v: usize| keep.iter().position(|&x| x == v).unwrap();
        let mut rot: Rotation = keep
            .iter()
            .map(|&v| rot[v].iter().map(|d| d.map(|(w, j)| (new(w), j))).collect())
            .collect();
        let copy = rot.clone();
        for (v, doors) in rot.iter_mut().enumerate() {
            for d in doors.iter_mut() {
                let w = d.unwrap().0;
                let j = copy[w].iter().position(|x| x.unwrap().0 == v).unwrap();
                *d = Some((w, j));
            }
        }
        rot
    }

    #[test]
    fn a_lattice_with_a_hole_snaps_to_right_angles() {
        let rot = grid(6, &[7, 14, 15, 22, 28]);
        let faces = Faces::trace(&rot);
        let theta = corner_angles(&rot, &faces, faces.outer(&[]));
        let s = snap(&rot, &faces, faces.outer(&[]), &theta).expect("a lattice snaps");
        assert!(
            s.iter()
                .all(|t| (t / FRAC_PI_2 - (t / FRAC_PI_2).round()).abs() < 1e-9)
        );
    }
}
