//! Straight-line geometry of a drawing: crossings, the checks that make a
//! drawing acceptable, and vertex moves that cannot change its topology.

use std::f64::consts::TAU;

pub type P = (f64, f64);

/// Vertices closer than this (in edge lengths) count as crowded.
pub const APART: f64 = 0.5;
/// A vertex this close to an edge it is not on looks as if it were on it.
pub const CLEAR: f64 = 0.15;
const EPS: f64 = 1e-9;

pub fn orient(a: P, b: P, c: P) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// Whether segments ab and cd cross at a point inside both.
pub fn cross(a: P, b: P, c: P, d: P) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    ((o1 > EPS && o2 < -EPS) || (o1 < -EPS && o2 > EPS))
        && ((o3 > EPS && o4 < -EPS) || (o3 < -EPS && o4 > EPS))
}

pub fn dist(a: P, b: P) -> f64 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

pub fn seg_dist(p: P, a: P, b: P) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let l2 = dx * dx + dy * dy;
    if l2 < 1e-18 {
        return dist(p, a);
    }
    let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / l2).clamp(0.0, 1.0);
    dist(p, (a.0 + t * dx, a.1 + t * dy))
}

pub fn in_triangle(p: P, a: P, b: P, c: P) -> bool {
    let (d1, d2, d3) = (orient(a, b, p), orient(b, c, p), orient(c, a, p));
    let neg = d1 < -EPS || d2 < -EPS || d3 < -EPS;
    let pos = d1 > EPS || d2 > EPS || d3 > EPS;
    !(neg && pos)
}

/// Calls `f` for every pair of boxes (min x, max x, id) that overlap in x
/// within `margin`: a sweep, so sparse drawings cost about O(m log m).
fn pairs(mut boxes: Vec<(f64, f64, usize)>, margin: f64, mut f: impl FnMut(usize, usize)) {
    boxes.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.2.cmp(&b.2)));
    for i in 0..boxes.len() {
        let reach = boxes[i].1 + margin;
        for j in i + 1..boxes.len() {
            if boxes[j].0 > reach {
                break;
            }
            f(boxes[i].2, boxes[j].2);
        }
    }
}

/// Edge pairs without a shared endpoint whose segments cross.
pub fn count_crossings(edges: &[(usize, usize)], pos: &[P]) -> usize {
    let boxes = edges
        .iter()
        .enumerate()
        .map(|(k, &(a, b))| (pos[a].0.min(pos[b].0), pos[a].0.max(pos[b].0), k))
        .collect();
    let mut count = 0;
    pairs(boxes, 0.0, |i, j| {
        let ((a, b), (c, d)) = (edges[i], edges[j]);
        if a != c && a != d && b != c && b != d && cross(pos[a], pos[b], pos[c], pos[d]) {
            count += 1;
        }
    });
    count
}

/// No crossing, no crowded vertices, no vertex touching an edge it is not
/// on, and around every vertex its distinct neighbours in clockwise order.
pub fn acceptable(edges: &[(usize, usize)], order: &[Vec<usize>], pos: &[P]) -> bool {
    if pos.iter().any(|p| !p.0.is_finite() || !p.1.is_finite()) {
        return false;
    }
    if count_crossings(edges, pos) > 0 {
        return false;
    }
    let n = pos.len();
    let mut ok = true;
    let boxes = pos.iter().enumerate().map(|(v, p)| (p.0, p.0, v)).collect();
    pairs(boxes, APART, |a, b| {
        ok &= dist(pos[a], pos[b]) >= APART - EPS
    });
    if !ok {
        return false;
    }
    // Vertices are ids 0..n, edges n.. in one sweep.
    let mut boxes: Vec<(f64, f64, usize)> =
        pos.iter().enumerate().map(|(v, p)| (p.0, p.0, v)).collect();
    boxes.extend(
        edges
            .iter()
            .enumerate()
            .map(|(k, &(a, b))| (pos[a].0.min(pos[b].0), pos[a].0.max(pos[b].0), n + k)),
    );
    pairs(boxes, CLEAR, |i, j| {
        let (v, k) = match (i < n, j < n) {
            (true, false) => (i, j - n),
            (false, true) => (j, i - n),
            _ => return,
        };
        let (a, b) = edges[k];
        if v != a && v != b && seg_dist(pos[v], pos[a], pos[b]) < CLEAR {
            ok = false;
        }
    });
    ok && (0..n).all(|v| clockwise(pos, v, &order[v]))
}

/// Whether the neighbours listed go round v clockwise exactly once.
pub fn clockwise(pos: &[P], v: usize, around: &[usize]) -> bool {
    if around.len() < 3 {
        return around.len() < 2 || dist(pos[around[0]], pos[v]) > EPS;
    }
    let angle = |w: usize| (pos[w].1 - pos[v].1).atan2(pos[w].0 - pos[v].0);
    let mut turn = 0.0;
    for i in 0..around.len() {
        let step = (angle(around[i]) - angle(around[(i + 1) % around.len()])).rem_euclid(TAU);
        if step < 1e-6 {
            return false;
        }
        turn += step;
    }
    (turn - TAU).abs() < 1e-6
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_needs_a_point_inside_both() {
        assert!(cross((0.0, 0.0), (1.0, 1.0), (0.0, 1.0), (1.0, 0.0)));
        // Touching at an end, or collinear, is not a crossing.
        assert!(!cross((0.0, 0.0), (1.0, 0.0), (1.0, 0.0), (1.0, 1.0)));
        assert!(!cross((0.0, 0.0), (2.0, 0.0), (1.0, 0.0), (3.0, 0.0)));
    }

    #[test]
    fn a_square_with_its_diagonals_crosses_once() {
        let pos = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        let mut edges = vec![(0, 1), (1, 2), (2, 3), (3, 0)];
        assert_eq!(count_crossings(&edges, &pos), 0);
        edges.extend([(0, 2), (1, 3)]);
        assert_eq!(count_crossings(&edges, &pos), 1);
    }

    #[test]
    fn clockwise_order_is_checked_both_ways() {
        let pos = [(0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)];
        assert!(clockwise(&pos, 0, &[1, 2, 3, 4]));
        assert!(clockwise(&pos, 0, &[3, 4, 1, 2]));
        assert!(!clockwise(&pos, 0, &[1, 4, 3, 2]));
        assert!(!clockwise(&pos, 0, &[1, 3, 2, 4]));
    }
}
