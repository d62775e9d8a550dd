//! Where to draw the robot's own map S, from nothing but its rotation system:
//! no edge crossings when the map is planar, each vertex's doors clockwise
//! in the robot's order, vertices apart, and little movement from one
//! augmentation to the next.
//!
//! Each update computes the ideal drawing (`angles`: corner angles, door
//! directions, unit edges), which is an exact grid for a lattice. If that
//! drawing is clean it is used. Otherwise the previous drawing is extended by
//! the new vertices and edges and pulled towards the ideal one by moves that
//! never change its topology (`plane::safe_move`).

use super::angles::{corner_angles, door_directions, fit_positions, tree_positions};
use super::faces::Faces;
use super::lattice;
use super::mover::Mover;
use super::plane::{self, P};
use super::shape::Shape;
use super::snap::snap;
use super::tutte::tutte;
use std::f64::consts::TAU;

/// One vertex's doors in the robot's clockwise order: Some((w, j)) = this
/// door leads to door j of map vertex w; None = an open half-edge (in U, or
/// the edge being explored) drawn as a stub.
pub type Rotation = Vec<Vec<Option<(usize, usize)>>>;

/// A stub's length, in edge lengths.
const STUB: f64 = 0.3;
/// Sweeps of the pull towards the ideal drawing per update.
const SWEEPS: usize = 6;

/// Incremental layout state: the last map and its drawing.
#[derive(Clone, Debug, Default)]
pub struct MapLayout {
    rot: Rotation,
    pos: Vec<P>,
    /// The direction of every door in the drawing (radians, x east, y north).
    dir: Vec<Vec<f64>>,
    /// The last right-angle corners that made an exact grid: the next
    /// rounding keeps to them, so guesses at the frontier do not flip.
    right: Vec<f64>,
    /// The last grid drawing: the next search keeps it where the map has not
    /// changed.
    grid: lattice::Prior,
    /// The last smooth ideal drawing: each update's fit starts from it.
    fit_smooth: Vec<P>,
}

impl MapLayout {
    pub fn new() -> MapLayout {
        MapLayout::default()
    }

    /// Positions for the map `rot`, which extends the map of the previous call
    /// (vertices are only added, open doors only become joined). Deterministic:
    /// the result depends only on the sequence of maps given. A map that does
    /// not extend the last one starts the layout afresh.
    pub fn update(&mut self, rot: &Rotation) -> &[(f64, f64)] {
        if !extends(&self.rot, rot) {
            *self = MapLayout::new();
        }
        let faces = Faces::trace(rot);
        let shape = Shape::of(rot);
        let planar = super::faces::genus(rot) == 0;
        let outer = faces.outer(&self.pos);
        let smooth = corner_angles(rot, &faces, outer);
        let mut prior = smooth.clone();
        prior[..self.right.len()].copy_from_slice(&self.right);
        // Right angles first (a lattice piece as an exact grid), else the
        // smooth angles.
        let mut tries = Vec::new();
        let ok = |t: &(Vec<f64>, Vec<Vec<f64>>, Vec<P>)| {
            !planar || plane::acceptable(&shape.edges, &shape.order, &t.2)
        };
        // The rounding's drawing when it is a grid: an exact grid has every
        // edge unit and along its doors, and the tree's positions already
        // are that drawing when it exists (a least-squares fit could only
        // return them), so no solve.
        let snapped = snap(rot, &faces, outer, &prior);
        let rounded = snapped.clone().and_then(|right| {
            let turtle = door_directions(rot, &faces, &right);
            let ideal = tree_positions(rot, &turtle);
            unit_edges(&shape.edges, &ideal).then_some((right, turtle, ideal))
        });
        let rounded_grid = rounded.as_ref().is_some_and(ok);
        // A large partial map that the rounding draws as a grid is taken as
        // it is, as it was before repairs: searching it too cost a tenth
        // more time an update on the 20 × 20 lattice.
        let search = !rounded_grid || lattice::searched_whole(rot, &faces);
        let found = search
            .then(|| lattice::embed(rot, &faces, outer, snapped.as_deref(), &self.grid))
            .flatten();
        // Whether the first try is clean, where that is known already (a
        // crossing check costs a tenth of an update on the 20 × 20 lattice).
        let mut first_ok = None;
        if let Some(grid) = found {
            self.right = grid.theta.clone();
            self.grid = lattice::Prior::new(rot, &faces, &grid);
            tries.push((grid.theta, grid.turtle, grid.pos));
        } else if let Some((right, turtle, ideal)) = rounded {
            self.right = right.clone();
            if rounded_grid {
                self.grid = lattice::Prior::drawn(rot, &faces, &turtle, &ideal, outer);
            }
            first_ok = Some(rounded_grid);
            tries.push((right, turtle, ideal));
        }
        // The smooth drawing only when the grid one will not do.
        let first_ok = first_ok.unwrap_or_else(|| tries.first().is_some_and(ok));
        let mut clean = first_ok.then_some(0);
        if clean.is_none() {
            let turtle = door_directions(rot, &faces, &smooth);
            let ideal = fit_positions(rot, &turtle, &self.fit_smooth);
            self.fit_smooth = ideal.clone();
            tries.push((smooth, turtle, ideal));
            clean = ok(tries.last().unwrap()).then_some(tries.len() - 1);
        }
        let (theta, turtle, ideal) = tries.swap_remove(clean.unwrap_or(0));
        let clean = clean.is_some();
        self.pos = if !planar {
            // Not planar: unfolded along a tree, then crowded vertices
            // pushed apart; crossings are unavoidable here anyway.
            let mut pos = tree_positions(rot, &turtle);
            spread(&mut pos);
            pos
        } else if clean {
            ideal
        } else {
            let start = self
                .extend(rot, &shape, &faces, &theta, &turtle)
                .or_else(|| tutte(rot.len(), &shape, rot, &ideal));
            match start {
                Some(mut pos) => {
                    relax(&mut pos, &ideal, &shape);
                    pos
                }
                None => ideal,
            }
        };
        self.dir = (0..rot.len())
            .map(|v| drawn_directions(rot, &self.pos, v, rot.len(), &faces, &theta, &turtle))
            .collect();
        self.rot = rot.clone();
        &self.pos
    }

    /// Where to draw the stub of open door `door` of vertex `v` (a short
    /// segment end point, in the door's direction). For a joined door it is
    /// the same point in that door's direction, which is where a self-loop or
    /// a parallel edge leaves.
    pub fn stub(&self, v: usize, door: usize) -> (f64, f64) {
        let a = self.dir[v][door];
        (
            self.pos[v].0 + STUB * a.cos(),
            self.pos[v].1 + STUB * a.sin(),
        )
    }

    /// The last positions given.
    pub fn positions(&self) -> &[(f64, f64)] {
        &self.pos
    }

    /// The previous drawing with the new vertices put out along their doors
    /// (as far as they go without touching anything) and the new edges drawn;
    /// `None` when a new edge cannot be drawn straight without a crossing.
    fn extend(
        &self,
        rot: &Rotation,
        shape: &Shape,
        faces: &Faces,
        theta: &[f64],
        turtle: &[Vec<f64>],
    ) -> Option<Vec<P>> {
        let old = self.pos.len();
        if old == 0 {
            return None;
        }
        let mut pos = self.pos.clone();
        for u in old..rot.len() {
            let (v, a) = rot[u].first().copied().flatten()?;
            if v >= u {
                return None;
            }
            let dir = drawn_directions(rot, &pos, v, u, faces, theta, turtle)[a];
            let placed: Vec<(usize, usize)> = shape
                .edges
                .iter()
                .copied()
                .filter(|&(a, b)| a < u && b < u)
                .collect();
            let mut len = 1.0;
            let spot = loop {
                let p = (pos[v].0 + len * dir.cos(), pos[v].1 + len * dir.sin());
                if clear_leaf(v, p, &pos, &placed) {
                    break p;
                }
                len /= 2.0;
                if len < 1e-3 {
                    return None;
                }
            };
            pos.push(spot);
        }
        let drawn = plane::count_crossings(&shape.edges, &pos) == 0
            && (0..rot.len()).all(|v| plane::clockwise(&pos, v, &shape.order[v]));
        drawn.then_some(pos)
    }
}

/// Whether a new leaf at p on an edge from v touches nothing drawn; near
/// things already crowding v it only keeps half their distance from v.
fn clear_leaf(v: usize, p: P, pos: &[P], edges: &[(usize, usize)]) -> bool {
    let q = pos[v];
    let vertices = pos.iter().enumerate().all(|(x, &r)| {
        let room = plane::dist(q, r) / 2.0;
        x == v
            || (plane::dist(p, r) >= room.min(plane::APART / 2.0)
                && plane::seg_dist(r, q, p) >= room.min(plane::CLEAR))
    });
    vertices
        && edges.iter().all(|&(a, b)| {
            let room = plane::seg_dist(q, pos[a], pos[b]) / 2.0;
            a == v
                || b == v
                || (!plane::cross(q, p, pos[a], pos[b])
                    && plane::seg_dist(p, pos[a], pos[b]) >= room.min(plane::CLEAR))
        })
}

/// Pushes vertices closer than [`plane::APART`] apart, pair by pair, until
/// none are (or a bound on the rounds): for drawings with crossings, where
/// the topology-keeping moves of [`relax`] would refuse most moves.
/// Deterministic: coincident vertices part along a direction fixed by their
/// numbers. Quadratic, so only for maps of up to 2000 vertices; larger ones
/// keep the unfolded tree.
fn spread(pos: &mut [P]) {
    let n = pos.len();
    if n > 2000 {
        return;
    }
    for _ in 0..60 {
        let mut moved = false;
        for i in 0..n {
            for j in i + 1..n {
                let (dx, dy) = (pos[j].0 - pos[i].0, pos[j].1 - pos[i].1);
                let d = (dx * dx + dy * dy).sqrt();
                if d >= plane::APART {
                    continue;
                }
                let (ux, uy) = if d > 1e-9 {
                    (dx / d, dy / d)
                } else {
                    let a = (i * 7 + j * 13) as f64;
                    (a.cos(), a.sin())
                };
                let push = (plane::APART - d) / 2.0 + 1e-3;
                pos[i] = (pos[i].0 - push * ux, pos[i].1 - push * uy);
                pos[j] = (pos[j].0 + push * ux, pos[j].1 + push * uy);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
}

/// Pulls each vertex towards its ideal place, as far as a safe move goes.
fn relax(pos: &mut Vec<P>, ideal: &[P], shape: &Shape) {
    let mut mover = Mover::new(std::mem::take(pos), &shape.edges);
    let n = ideal.len();
    // A vertex that could not move is tried again only once a neighbour has
    // moved: otherwise nothing near it has changed, and on a drawing that
    // cannot reach its ideal the retries were most of the time.
    let mut blocked = vec![false; n];
    let mut stirred = vec![false; n];
    for _ in 0..SWEEPS {
        let mut moved = false;
        let mut now_stirred = vec![false; n];
        for (v, &goal) in ideal.iter().enumerate() {
            let at = mover.pos[v];
            if plane::dist(at, goal) < 1e-3 || (blocked[v] && !stirred[v]) {
                continue;
            }
            blocked[v] = true;
            let mut f = 1.0;
            for _ in 0..4 {
                let to = (
                    at.0 + f * (ideal[v].0 - at.0),
                    at.1 + f * (ideal[v].1 - at.1),
                );
                if mover.try_move(v, to) {
                    moved = true;
                    blocked[v] = false;
                    for &w in &shape.order[v] {
                        now_stirred[w] = true;
                    }
                    break;
                }
                f /= 2.0;
            }
        }
        if !moved {
            break;
        }
        stirred = now_stirred;
    }
    // Where the ideal itself is crowded, push crowded vertices apart.
    for _ in 0..SWEEPS / 2 {
        let mut moved = false;
        for v in 0..n {
            let at = mover.pos[v];
            let near = mover
                .near_vertices(at, at, plane::APART)
                .into_iter()
                .filter(|&u| u != v)
                .map(|u| (plane::dist(at, mover.pos[u]), u))
                .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            if let Some((d, u)) = near
                && d < plane::APART
            {
                let away = if d > 1e-9 {
                    ((at.0 - mover.pos[u].0) / d, (at.1 - mover.pos[u].1) / d)
                } else {
                    (1.0, 0.0)
                };
                let push = (plane::APART - d) * 0.6 + 0.01;
                for f in [1.0, 0.5, 0.25] {
                    let to = (at.0 + f * push * away.0, at.1 + f * push * away.1);
                    if mover.try_move(v, to) {
                        moved = true;
                        break;
                    }
                }
            }
        }
        if !moved {
            break;
        }
    }
    *pos = mover.pos;
}

/// Door directions of v in a drawing where vertices below `placed` have
/// positions: a door to a placed neighbour points at it (its first such
/// door, a parallel one or a self-loop is free); free doors share the wedge
/// between their fixed neighbours in proportion to the corner angles.
fn drawn_directions(
    rot: &Rotation,
    pos: &[P],
    v: usize,
    placed: usize,
    faces: &Faces,
    theta: &[f64],
    turtle: &[Vec<f64>],
) -> Vec<f64> {
    let d = rot[v].len();
    let mut fixed: Vec<Option<f64>> = vec![None; d];
    let mut seen = Vec::new();
    for (i, door) in rot[v].iter().enumerate() {
        if let Some((w, _)) = *door
            && w != v
            && w < placed
            && !seen.contains(&w)
        {
            seen.push(w);
            fixed[i] = Some((pos[w].1 - pos[v].1).atan2(pos[w].0 - pos[v].0));
        }
    }
    let Some(start) = (0..d).find(|&i| fixed[i].is_some()) else {
        return turtle[v].clone();
    };
    let mut out = vec![0.0; d];
    let mut i = start;
    loop {
        let a = fixed[i].unwrap();
        out[i] = a;
        let mut j = (i + 1) % d;
        while fixed[j].is_none() {
            j = (j + 1) % d;
        }
        let b = fixed[j].unwrap();
        let wedge = if j == i {
            TAU
        } else {
            let w = (a - b).rem_euclid(TAU);
            if w < 1e-9 { TAU } else { w }
        };
        let span = |from: usize, to: usize| -> f64 {
            let mut s = 0.0;
            let mut k = from;
            while k != to {
                s += theta[faces.corner(v, k)];
                k = (k + 1) % d;
            }
            s
        };
        let total = if j == i { TAU } else { span(i, j) };
        let mut k = (i + 1) % d;
        while k != j {
            out[k] = a - wedge * span(i, k) / total;
            k = (k + 1) % d;
        }
        if j <= i {
            break;
        }
        i = j;
    }
    out
}

/// Whether every edge has length 1: the angles closed up exactly.
fn unit_edges(edges: &[(usize, usize)], pos: &[P]) -> bool {
    edges
        .iter()
        .all(|&(a, b)| (plane::dist(pos[a], pos[b]) - 1.0).abs() < 1e-6)
}

/// Whether `new` only adds to `old`: the same doors, joined doors unchanged.
fn extends(old: &Rotation, new: &Rotation) -> bool {
    old.len() <= new.len()
        && old
            .iter()
            .zip(new)
            .all(|(a, b)| a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.is_none() || x == y))
}

/// Edge crossings of a straight-line drawing (for tests, benches and notes):
/// pairs of edges (not sharing an endpoint) whose segments properly cross.
pub fn crossings(rot: &Rotation, pos: &[(f64, f64)]) -> usize {
    let mut edges = Vec::new();
    for (v, doors) in rot.iter().enumerate() {
        for (i, d) in doors.iter().enumerate() {
            if let Some((w, j)) = *d
                && w != v
                && (v, i) < (w, j)
            {
                edges.push((v, w));
            }
        }
    }
    plane::count_crossings(&edges, pos)
}

/// Genus of the rotation system (faces traced with open doors treated as
/// pendant stubs), 0 = planar.
pub fn genus(rot: &Rotation) -> usize {
    super::faces::genus(rot)
}

/// A turn of the picture that lays its edges along the axes as far as they
/// go (their mean direction modulo a right angle), so that a lattice the
/// layout drew as a diamond stands square (the stepper then draws it on the
/// character grid). The stepper and the SVG export both draw through it.
/// Coordinates are rounded to a millionth so that float noise does not keep
/// a grid off the grid.
pub fn square_up(rot: &Rotation, pos: &[(f64, f64)]) -> impl Fn((f64, f64)) -> (f64, f64) + use<> {
    let (mut s, mut c) = (0.0, 0.0);
    for (v, doors) in rot.iter().enumerate() {
        for &(w, _) in doors.iter().flatten() {
            let (dx, dy) = (pos[w].0 - pos[v].0, pos[w].1 - pos[v].1);
            if dx * dx + dy * dy > 1e-12 {
                let a = 4.0 * dy.atan2(dx);
                s += a.sin();
                c += a.cos();
            }
        }
    }
    let phi = if s * s + c * c > 1e-12 {
        -s.atan2(c) / 4.0
    } else {
        0.0
    };
    let (sin, cos) = phi.sin_cos();
    let round = |x: f64| (x * 1e6).round() / 1e6 + 0.0;
    move |(x, y): (f64, f64)| (round(x * cos - y * sin), round(x * sin + y * cos))
}
