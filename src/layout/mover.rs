//! Moving vertices of a drawing without changing its topology, fast enough
//! for hundreds of vertices: a grid of cells finds what is near a move.
//!
//! A straight move of v from p to p' is safe when no vertex lies in a
//! triangle (p, p', w) swept by one of v's edges, the new edges cross
//! nothing and touch no vertex, p' touches no edge, and at each neighbour w
//! no other edge of w lies inside the angle the edge to v sweeps. Then an
//! edge entering a swept triangle would have to leave it by a new edge, so
//! no crossing appears and every rotation is kept.

use super::plane::{APART, CLEAR, P, cross, dist, in_triangle, orient, seg_dist};
use std::collections::HashMap;

/// Cells are looked up on every tried move: a fast fixed hash (no
/// per-process seed, so nothing about a run depends on the process) instead
/// of SipHash, which took an eighth of the layout's time.
type Grid = HashMap<Cell, Vec<usize>, foldhash::fast::FixedState>;

const EPS: f64 = 1e-9;
/// Edges spanning more cells than this are checked against every move.
const LONG: i64 = 64;

type Cell = (i64, i64);

pub struct Mover {
    pub pos: Vec<P>,
    adj: Vec<Vec<usize>>,
    edges: Vec<(usize, usize)>,
    incident: Vec<Vec<usize>>,
    vertices: Grid,
    cells: Grid,
    long: Vec<usize>,
    mark: Vec<u32>,
    stamp: u32,
}

fn cell(p: P) -> Cell {
    (p.0.floor() as i64, p.1.floor() as i64)
}

fn span(a: P, b: P, pad: f64) -> (Cell, Cell) {
    let lo = cell((a.0.min(b.0) - pad, a.1.min(b.1) - pad));
    let hi = cell((a.0.max(b.0) + pad, a.1.max(b.1) + pad));
    (lo, hi)
}

impl Mover {
    pub fn new(pos: Vec<P>, edges: &[(usize, usize)]) -> Mover {
        let n = pos.len();
        let mut adj = vec![Vec::new(); n];
        let mut incident = vec![Vec::new(); n];
        for (k, &(a, b)) in edges.iter().enumerate() {
            adj[a].push(b);
            adj[b].push(a);
            incident[a].push(k);
            incident[b].push(k);
        }
        let mut m = Mover {
            pos,
            adj,
            edges: edges.to_vec(),
            incident,
            vertices: Grid::default(),
            cells: Grid::default(),
            long: Vec::new(),
            mark: vec![0; edges.len().max(n)],
            stamp: 0,
        };
        for v in 0..n {
            m.vertices.entry(cell(m.pos[v])).or_default().push(v);
        }
        for k in 0..edges.len() {
            m.file(k, true);
        }
        m
    }

    /// Puts edge k into (or takes it out of) the cells its box covers.
    fn file(&mut self, k: usize, insert: bool) {
        let (a, b) = self.edges[k];
        let ((x0, y0), (x1, y1)) = span(self.pos[a], self.pos[b], 0.0);
        if (x1 - x0 + 1) * (y1 - y0 + 1) > LONG {
            if insert {
                self.long.push(k);
            } else {
                self.long.retain(|&e| e != k);
            }
            return;
        }
        for x in x0..=x1 {
            for y in y0..=y1 {
                let list = self.cells.entry((x, y)).or_default();
                if insert {
                    list.push(k);
                } else {
                    list.retain(|&e| e != k);
                }
            }
        }
    }

    pub fn near_vertices(&self, a: P, b: P, pad: f64) -> Vec<usize> {
        let ((x0, y0), (x1, y1)) = span(a, b, pad);
        let mut out = Vec::new();
        for x in x0..=x1 {
            for y in y0..=y1 {
                if let Some(l) = self.vertices.get(&(x, y)) {
                    out.extend_from_slice(l);
                }
            }
        }
        out
    }

    fn near_edges(&mut self, a: P, b: P, pad: f64) -> Vec<usize> {
        let ((x0, y0), (x1, y1)) = span(a, b, pad);
        self.stamp += 1;
        let mut out = Vec::new();
        for &k in &self.long {
            self.mark[k] = self.stamp;
            out.push(k);
        }
        for x in x0..=x1 {
            for y in y0..=y1 {
                if let Some(l) = self.cells.get(&(x, y)) {
                    for &k in l {
                        if self.mark[k] != self.stamp {
                            self.mark[k] = self.stamp;
                            out.push(k);
                        }
                    }
                }
            }
        }
        out
    }

    /// Moves v to `to` if that is safe; says whether it did.
    pub fn try_move(&mut self, v: usize, to: P) -> bool {
        if !self.safe(v, to) {
            return false;
        }
        let old = self.pos[v];
        if let Some(l) = self.vertices.get_mut(&cell(old)) {
            l.retain(|&x| x != v);
        }
        let inc = self.incident[v].clone();
        for &k in &inc {
            self.file(k, false);
        }
        self.pos[v] = to;
        self.vertices.entry(cell(to)).or_default().push(v);
        for &k in &inc {
            self.file(k, true);
        }
        true
    }

    fn safe(&mut self, v: usize, to: P) -> bool {
        let from = self.pos[v];
        for x in self.near_vertices(to, to, APART) {
            let p = self.pos[x];
            if x != v && dist(p, to) < APART && dist(p, to) < dist(p, from) {
                return false;
            }
        }
        let adj = self.adj[v].clone();
        for &w in &adj {
            let pw = self.pos[w];
            let corner = (from.0.min(to.0), from.1.min(to.1));
            let far = (from.0.max(to.0), from.1.max(to.1));
            let lo = (corner.0.min(pw.0), corner.1.min(pw.1));
            let hi = (far.0.max(pw.0), far.1.max(pw.1));
            for x in self.near_vertices(lo, hi, CLEAR) {
                let p = self.pos[x];
                if x != v && x != w && (in_triangle(p, from, to, pw) || seg_dist(p, to, pw) < CLEAR)
                {
                    return false;
                }
            }
            for k in self.near_edges(to, pw, 0.0) {
                let (a, b) = self.edges[k];
                if a != v && b != v && a != w && b != w && cross(to, pw, self.pos[a], self.pos[b]) {
                    return false;
                }
            }
            let o = orient(pw, from, to);
            for &x in &self.adj[w] {
                if x == v {
                    continue;
                }
                let px = self.pos[x];
                let inside =
                    o.abs() > EPS && orient(pw, from, px) * o > 0.0 && orient(pw, px, to) * o > 0.0;
                let along = orient(pw, px, to).abs() < EPS
                    && (px.0 - pw.0) * (to.0 - pw.0) + (px.1 - pw.1) * (to.1 - pw.1) > 0.0;
                if inside || along {
                    return false;
                }
            }
        }
        for k in self.near_edges(to, to, CLEAR) {
            let (a, b) = self.edges[k];
            if a != v && b != v && seg_dist(to, self.pos[a], self.pos[b]) < CLEAR {
                return false;
            }
        }
        true
    }
}
