//! A map drawn as a piece of the square grid: every door given one of the four
//! compass directions, clockwise in the robot's order, every edge one unit
//! long between distinct grid points. A lattice with holes has such a drawing
//! (the world's own), but the corner angles alone do not find it: a room of
//! degree 2 between two holes may be a bend or a straight, and only the
//! closing of the holes around it tells. So this is a search, with the
//! closure checked as each vertex is placed.
//!
//! What prunes it: a closed face of four edges is a unit square (every grid
//! 4-cycle is), so its corners turn 90°; and no two vertices share a point.
//! The previous grid drawing is kept where the map has not changed, and
//! searched again only near the change (`repair`), so that a drawing that
//! stays consistent does not move as the map grows; elsewhere its corners
//! are tried first.

use super::faces::Faces;
use super::map::Rotation;
use super::plane::P;
use std::collections::{HashMap, VecDeque};
use std::f64::consts::FRAC_PI_2;

/// Door directions: 0 north, 1 east, 2 south, 3 west (clockwise).
pub type Dirs = Vec<Vec<u8>>;

const UNSET: u8 = u8::MAX;
/// The search recurses once per vertex placed: beyond this many it would
/// ask for megabytes of stack (and the stepper lays out maps only up to
/// 1000 vertices); larger maps keep the corner rounding of `snap`.
const MAX_VERTICES: usize = 4096;
/// Options tried per vertex before giving up: a map that is no lattice
/// piece fails within it, and a real one mostly needs about one.
const BUDGET_PER_VERTEX: usize = 20;
/// A partial map that the last drawing's repair does not fit is searched
/// whole up to this many vertices. Its open faces prune nothing, so a
/// larger one mostly wanders to the end of its budget (at 400 vertices: a
/// grid in a third of the updates, up to 60 ms each); up to here the search
/// finds one in 76-100 % of the updates of the 10 × 10 lattice with holes,
/// at most 2.4 ms each, and 3.4 ms with a failed repair before it
/// (docs/performance.md, 2026-12-24).
const PARTIAL_MAX_VERTICES: usize = 100;

/// The last grid drawing is repaired only while at most this many vertices
/// have changed since, two augmentations' worth. Once a repair has failed,
/// the changes pile up and each later one would search longer for less
/// (on the 20 × 20 lattice with holes: 4 times the layout time for no more
/// grids), so the map keeps the corner rounding until a rounding or the
/// completed map gives a grid again.
const REPAIR_MAX_CHANGED: usize = 4;

/// The grid drawing: corner angles (in the `theta` convention of
/// `angles`), door directions in radians, and positions.
pub struct Grid {
    pub dirs: Dirs,
    pub theta: Vec<f64>,
    pub turtle: Vec<Vec<f64>>,
    pub pos: Vec<P>,
    /// The face taken for the outside (`None`: an open one).
    pub outer: Option<usize>,
}

/// The last grid drawing: the map it drew, its door directions and
/// positions, and a corner of the face it took for the outside.
#[derive(Clone, Debug, Default)]
pub struct Prior {
    rot: Rotation,
    dirs: Dirs,
    pos: Vec<P>,
    outside: Option<usize>,
}

impl Prior {
    pub fn new(rot: &Rotation, faces: &Faces, grid: &Grid) -> Prior {
        Prior {
            rot: rot.clone(),
            dirs: grid.dirs.clone(),
            pos: grid.pos.clone(),
            outside: grid
                .outer
                .and_then(|f| faces.face.iter().position(|&g| g == f)),
        }
    }

    /// A grid drawing found otherwise (the corner rounding), from its door
    /// directions in radians (as `Grid::turtle`) and positions.
    pub fn drawn(
        rot: &Rotation,
        faces: &Faces,
        turtle: &[Vec<f64>],
        pos: &[P],
        outer: Option<usize>,
    ) -> Prior {
        let grid = Grid {
            dirs: turtle
                .iter()
                .map(|k| k.iter().map(|&a| compass(a)).collect())
                .collect(),
            theta: Vec::new(),
            turtle: Vec::new(),
            pos: pos.to_vec(),
            outer,
        };
        Prior::new(rot, faces, &grid)
    }

    /// Whether vertex v is as the last grid drew it: same doors, joined to
    /// the same places.
    fn kept(&self, rot: &Rotation, v: usize) -> bool {
        self.rot.get(v) == Some(&rot[v])
            && self.dirs.get(v).is_some_and(|k| k.len() == rot[v].len())
    }

    /// The faces that may be the outside now, likeliest first: the last
    /// grid's outside if it is still closed (a face is never opened), else
    /// none (the outside has stubs); then the two longest closed faces
    /// through a changed vertex, since the edge that closed one may have
    /// closed the outside.
    fn outsides(&self, rot: &Rotation, faces: &Faces) -> Vec<Option<usize>> {
        // Corners are numbered by vertex, so a kept corner keeps its number.
        let kept = self
            .outside
            .filter(|&c| c < faces.face.len())
            .map(|c| faces.face[c])
            .filter(|&f| !faces.open[f]);
        let new = (0..faces.count())
            .filter(|&f| !faces.open[f] && Some(f) != kept)
            .filter(|&f| faces.walk[f].iter().any(|&v| !self.kept(rot, v)));
        // The longest first: an outside is long.
        let mut new: Vec<usize> = new.collect();
        new.sort_by_key(|&f| std::cmp::Reverse(faces.len[f]));
        std::iter::once(kept)
            .chain(new.into_iter().take(2).map(Some))
            .collect()
    }
}

/// Whether `embed` searches this map whole when the last drawing cannot be
/// repaired: a complete map, or a partial one up to `PARTIAL_MAX_VERTICES`.
pub fn searched_whole(rot: &Rotation, faces: &Faces) -> bool {
    rot.len() <= PARTIAL_MAX_VERTICES || !faces.open.iter().any(|&o| o)
}

/// The map as a unit grid drawing, if it has one within the budget.
/// `outer` is the face taken for the outside; `hint` gives corner turns to
/// try first (a rounding such as `snap` finds, in radians), and `prior` the
/// last grid drawing, kept where the map has not changed since.
pub fn embed(
    rot: &Rotation,
    faces: &Faces,
    outer: Option<usize>,
    hint: Option<&[f64]>,
    prior: &Prior,
) -> Option<Grid> {
    let n = rot.len();
    if n == 0 || n > MAX_VERTICES || rot.iter().any(|d| d.is_empty() || d.len() > 4) {
        return None;
    }
    for (v, doors) in rot.iter().enumerate() {
        let mut seen = Vec::new();
        for &(w, _) in doors.iter().flatten() {
            // Self-loops and parallel edges have no place on a grid.
            if w == v || seen.contains(&w) {
                return None;
            }
            seen.push(w);
        }
    }
    // Every vertex must be reached from vertex 0 for the search to place it.
    bfs(rot)?;
    let hint: Vec<u8> = match hint {
        Some(h) => h
            .iter()
            .map(|t| (t / FRAC_PI_2).round().clamp(0.0, 4.0) as u8)
            .collect(),
        None => Vec::new(),
    };
    if let Some(grid) = repair(rot, faces, &hint, prior) {
        return Some(grid);
    }
    // A complete map's outside is known and every face's closing prunes the
    // search. In a partial map the outside may be open or closed and most
    // choices are free: only small ones are searched.
    if !searched_whole(rot, faces) {
        return None;
    }
    let mut budget = BUDGET_PER_VERTEX * n + 500;
    attempt(rot, faces, outer, &hint, &prior.dirs, None, &mut budget)
}

/// The last drawing kept where the map has not changed. Its corners are
/// kept everywhere but near the change, and the vertices near it are
/// searched, nearest first: those on the old paths that each new edge
/// closes into a cycle (or, for a new vertex, between its neighbour and
/// the vertex already drawn where it would go), since a bend that the new
/// edge contradicts lies on such a path; then everything within r edges of
/// them, for r = 1, 2, 4, .... Searching all of a large partial map instead
/// wanders: its open faces prune nothing.
fn repair(rot: &Rotation, faces: &Faces, hint: &[u8], prior: &Prior) -> Option<Grid> {
    let n = rot.len();
    let changed: Vec<bool> = (0..n).map(|v| !prior.kept(rot, v)).collect();
    let count = changed.iter().filter(|&&c| c).count();
    if count == n || count > REPAIR_MAX_CHANGED {
        return None;
    }
    let mut dist: Vec<Option<u32>> = changed.iter().map(|&c| c.then_some(0)).collect();
    for v in suspects(rot, prior) {
        dist[v] = Some(0);
    }
    let mut queue: VecDeque<usize> = (0..n).filter(|&v| dist[v].is_some()).collect();
    while let Some(v) = queue.pop_front() {
        let d = dist[v].expect("queued with a distance");
        for &(w, _) in rot[v].iter().flatten() {
            if dist[w].is_none() {
                dist[w] = Some(d + 1);
                queue.push_back(w);
            }
        }
    }
    // All the attempts of a repair together search no more than one search
    // of the whole map would.
    let mut left = BUDGET_PER_VERTEX * n + 500;
    for outer in prior.outsides(rot, faces) {
        let (mut r, mut last) = (0, None);
        while left > 0 {
            let free: Vec<bool> = dist.iter().map(|d| d.is_some_and(|d| d <= r)).collect();
            let searched = free.iter().filter(|&&f| f).count();
            // The whole map is `embed`'s to search; a ring that adds nothing
            // (nothing changed, or the rest is not joined) ends the widening.
            if searched == n || last == Some(searched) {
                break;
            }
            last = Some(searched);
            let mut budget = (n + BUDGET_PER_VERTEX * searched + 500).min(left);
            left -= budget;
            let got = attempt(
                rot,
                faces,
                outer,
                hint,
                &prior.dirs,
                Some(&free),
                &mut budget,
            );
            left += budget;
            if got.is_some() {
                return got;
            }
            r = if r == 0 { 1 } else { r.saturating_mul(2) };
        }
    }
    None
}

/// The vertices of the old paths that the new edges close into cycles:
/// for an edge between two old vertices, a shortest old path between them;
/// for a new vertex, between its old neighbour and the old vertex drawn
/// where it would go, if one is.
fn suspects(rot: &Rotation, prior: &Prior) -> Vec<usize> {
    let old = prior.rot.len().min(rot.len());
    let at: HashMap<(i64, i64), usize> = prior
        .pos
        .iter()
        .enumerate()
        .map(|(v, &p)| (cell(p), v))
        .collect();
    let mut out = Vec::new();
    for (v, doors) in rot.iter().enumerate().take(old) {
        for (i, door) in doors.iter().enumerate() {
            let Some((w, _)) = *door else { continue };
            if prior.rot[v][i].is_some() {
                continue;
            }
            let other = if w < old {
                Some(w)
            } else {
                // Where the last drawing would put the new vertex.
                let (x, y) = step(prior.dirs[v][i]);
                let (px, py) = cell(prior.pos[v]);
                at.get(&(px + i64::from(x), py + i64::from(y))).copied()
            };
            if let Some(w) = other {
                out.extend(old_path(&prior.rot, v, w));
            }
        }
    }
    out
}

/// A shortest path from `from` to `to` in the old map, both ends included
/// (empty when they are not joined there).
fn old_path(rot: &Rotation, from: usize, to: usize) -> Vec<usize> {
    let mut parent: Vec<Option<usize>> = vec![None; rot.len()];
    parent[from] = Some(from);
    let mut queue = VecDeque::from([from]);
    while let Some(v) = queue.pop_front() {
        if v == to {
            let mut path = vec![to];
            let mut x = to;
            while x != from {
                x = parent[x].expect("reached");
                path.push(x);
            }
            return path;
        }
        for &(w, _) in rot[v].iter().flatten() {
            if parent[w].is_none() {
                parent[w] = Some(v);
                queue.push_back(w);
            }
        }
    }
    Vec::new()
}

/// One search, with `outer` as the outside.
fn attempt(
    rot: &Rotation,
    faces: &Faces,
    outer: Option<usize>,
    hint: &[u8],
    prefer: &Dirs,
    free: Option<&[bool]>,
    budget: &mut usize,
) -> Option<Grid> {
    let n = rot.len();
    // What each closed face's corners must turn in all, and the least and
    // most the undecided ones can still add.
    let nf = faces.count();
    let need: Vec<i32> = (0..nf)
        .map(|f| 2 * faces.len[f] as i32 + if Some(f) == outer { 4 } else { -4 })
        .collect();
    let (mut low, mut high) = (vec![0i32; nf], vec![0i32; nf]);
    for (v, doors) in rot.iter().enumerate() {
        let (lo, hi) = range(doors.len());
        for i in 0..doors.len() {
            let f = faces.face[faces.corner(v, i)];
            low[f] += lo;
            high[f] += hi;
        }
    }
    let mut seen_in = vec![Vec::new(); n];
    for f in (0..nf).filter(|&f| !faces.open[f]) {
        for (at, &x) in faces.walk[f].iter().enumerate() {
            seen_in[x].push((f, at));
        }
    }
    let mut s = Search {
        rot,
        faces,
        prefer,
        free,
        dirs: rot.iter().map(|d| vec![UNSET; d.len()]).collect(),
        want: rot.iter().map(|d| vec![UNSET; d.len()]).collect(),
        pos: vec![None; n],
        at: HashMap::with_capacity(2 * n),
        frontier: vec![0],
        need,
        low,
        high,
        sum: vec![0; nf],
        seen_in,
        hint,
        trail: Vec::new(),
        budget: *budget,
    };
    s.pos[0] = Some((0, 0));
    s.at.insert((0, 0), 0);
    // Door 0 of vertex 0 points north, as in `angles::door_directions`.
    s.want[0][0] = 0;
    let ok = s.place();
    *budget = s.budget;
    ok.then(|| s.finish(outer))
}

/// Vertices in breadth-first order from vertex 0 along joined doors; `None`
/// when some vertex is not reached.
fn bfs(rot: &Rotation) -> Option<Vec<usize>> {
    let mut seen = vec![false; rot.len()];
    let mut order = vec![0];
    seen[0] = true;
    let mut queue = VecDeque::from([0]);
    while let Some(v) = queue.pop_front() {
        for &(w, _) in rot[v].iter().flatten() {
            if !seen[w] {
                seen[w] = true;
                order.push(w);
                queue.push_back(w);
            }
        }
    }
    (order.len() == rot.len()).then_some(order)
}

enum Undo {
    /// A vertex's directions, and with them its corners' turns; where it
    /// stood on the frontier.
    Dirs(usize, usize),
    Want(usize, usize),
    Pos(usize, (i32, i32)),
}

struct Search<'a> {
    rot: &'a Rotation,
    faces: &'a Faces,
    prefer: &'a Dirs,
    /// Which vertices may leave their `prefer` directions (`None`: all).
    free: Option<&'a [bool]>,
    dirs: Dirs,
    /// The direction a door must have, set by the neighbour it leads to.
    want: Dirs,
    pos: Vec<Option<(i32, i32)>>,
    at: HashMap<(i32, i32), usize>,
    /// The vertices with a point but no directions yet.
    frontier: Vec<usize>,
    /// Per face: the turn its corners need, the least and most its undecided
    /// corners can add, and what the decided ones turn.
    need: Vec<i32>,
    low: Vec<i32>,
    high: Vec<i32>,
    sum: Vec<i32>,
    /// Where each vertex appears on the walks of closed faces.
    seen_in: Vec<Vec<(usize, usize)>>,
    /// Corner turns to try first, in right angles (empty: none).
    hint: &'a [u8],
    trail: Vec<Undo>,
    budget: usize,
}

/// The least and most a corner of a vertex of degree d can turn.
fn range(d: usize) -> (i32, i32) {
    match d {
        1 => (4, 4),
        2 => (1, 3),
        3 => (1, 2),
        _ => (1, 1),
    }
}

/// The turn, in right angles, from door i of a vertex with directions `k`
/// to its next door clockwise (a full turn for a single door).
fn turn(k: &[u8], i: usize) -> u8 {
    match (k[(i + 1) % k.len()] + 4 - k[i]) % 4 {
        0 => 4,
        t => t,
    }
}

/// The grid point a drawn position stands on.
fn cell(p: P) -> (i64, i64) {
    (p.0.round() as i64, p.1.round() as i64)
}

/// A compass direction (0 north, clockwise) as an angle in radians (x
/// east, y north), and back.
fn angle(k: u8) -> f64 {
    FRAC_PI_2 - f64::from(k) * FRAC_PI_2
}

fn compass(a: f64) -> u8 {
    ((FRAC_PI_2 - a) / FRAC_PI_2).round().rem_euclid(4.0) as u8
}

fn step(k: u8) -> (i32, i32) {
    [(0, 1), (1, 0), (0, -1), (-1, 0)][k as usize]
}

/// The ways to share a full turn among `d` corners, each at least 90°:
/// the turns, in right angles, from each door to the next.
fn turns(d: usize) -> &'static [&'static [u8]] {
    match d {
        1 => &[&[4]],
        2 => &[&[2, 2], &[1, 3], &[3, 1]],
        3 => &[&[1, 1, 2], &[1, 2, 1], &[2, 1, 1]],
        _ => &[&[1, 1, 1, 1]],
    }
}

impl Search<'_> {
    /// Places every vertex not yet given directions, the most constrained
    /// first: one with a single way left (or none) goes at once, so what a
    /// choice forces is found before the next choice is made and a wrong
    /// choice fails near where it was made.
    fn place(&mut self) -> bool {
        let mut best: Option<(usize, Vec<Vec<u8>>)> = None;
        for &v in &self.frontier {
            let options = self.options(v);
            let count = options.len();
            if best.as_ref().is_none_or(|(_, o)| count < o.len()) {
                best = Some((v, options));
                if count <= 1 {
                    break;
                }
            }
        }
        let Some((v, options)) = best else {
            return true;
        };
        for option in options {
            if self.budget == 0 {
                return false;
            }
            self.budget -= 1;
            let mark = self.trail.len();
            if self.apply(v, &option) && self.place() {
                return true;
            }
            self.undo(mark);
        }
        false
    }

    /// The door directions v may take: each way of turning that keeps the
    /// unit squares square and the directions its neighbours want, the
    /// previous drawing's first.
    fn options(&self, v: usize) -> Vec<Vec<u8>> {
        let d = self.rot[v].len();
        let Some(anchor) = (0..d).find(|&i| self.want[v][i] != UNSET) else {
            return Vec::new();
        };
        let mut out: Vec<Vec<u8>> = Vec::new();
        for turn in turns(d) {
            let mut k = vec![0u8; d];
            k[anchor] = self.want[v][anchor];
            for s in 1..d {
                let i = (anchor + s) % d;
                let prev = (i + d - 1) % d;
                k[i] = (k[prev] + turn[prev]) % 4;
            }
            // The turn from the last door back to the anchor is the rest.
            let square = (0..d).all(|i| {
                let f = self.faces.face[self.faces.corner(v, i)];
                self.faces.open[f] || self.faces.len[f] != 4 || turn[i] == 1
            });
            let wanted = (0..d).all(|i| self.want[v][i] == UNSET || self.want[v][i] == k[i]);
            if square && wanted && !out.contains(&k) {
                out.push(k);
            }
        }
        if !self.hint.is_empty() {
            let off = |k: &Vec<u8>| {
                (0..d)
                    .filter(|&i| self.hint[self.faces.corner(v, i)] != turn(k, i))
                    .count()
            };
            out.sort_by_key(off);
        }
        // The previous drawing's corners, not its compass directions: a bend
        // set right turns all beyond it, and they keep their shape.
        let prefer = self.prefer.get(v).filter(|p| p.len() == d);
        let same = |k: &Vec<u8>| prefer.is_some_and(|p| (0..d).all(|i| turn(k, i) == turn(p, i)));
        if self.free.is_some_and(|free| !free[v]) {
            out.retain(same);
            return out;
        }
        if let Some(i) = out.iter().position(same) {
            let k = out.remove(i);
            out.insert(0, k);
        }
        out
    }

    /// Gives v the directions `k` and puts each neighbour one step along its
    /// door; false on a clash (the caller undoes).
    fn apply(&mut self, v: usize, k: &[u8]) -> bool {
        self.dirs[v] = k.to_vec();
        let at = self
            .frontier
            .iter()
            .position(|&x| x == v)
            .expect("only a vertex on the frontier is given directions");
        self.frontier.swap_remove(at);
        self.trail.push(Undo::Dirs(v, at));
        if !self.turn_corners(v, 1) {
            return false;
        }
        let p = self.pos[v].expect("a vertex is placed before its turn");
        for (i, door) in self.rot[v].iter().enumerate() {
            let Some((w, j)) = *door else { continue };
            let back = (k[i] + 2) % 4;
            let (dx, dy) = step(k[i]);
            let q = (p.0 + dx, p.1 + dy);
            if self.dirs[w][j] != UNSET && self.dirs[w][j] != back {
                return false;
            }
            match self.pos[w] {
                Some(at) if at != q => return false,
                Some(_) => {}
                None => {
                    if self.at.contains_key(&q) {
                        return false;
                    }
                    self.pos[w] = Some(q);
                    self.at.insert(q, w);
                    self.frontier.push(w);
                    self.trail.push(Undo::Pos(w, q));
                    if !self.can_close(w) {
                        return false;
                    }
                }
            }
            match self.want[w][j] {
                UNSET => {
                    self.want[w][j] = back;
                    self.trail.push(Undo::Want(w, j));
                }
                x if x != back => return false,
                _ => {}
            }
        }
        true
    }

    /// Whether each closed face through w can still close: along its walk,
    /// the placed vertices before and after w are no farther from w (in grid
    /// steps) than the walk's edges between them. A wrong bend then fails
    /// as soon as it pushes a hole's rim apart, not when the rim is done.
    fn can_close(&self, w: usize) -> bool {
        let p = self.pos[w].expect("just placed");
        self.seen_in[w].iter().all(|&(f, at)| {
            let walk = &self.faces.walk[f];
            let k = walk.len();
            let fits = |gap: usize| {
                let x = walk[(at + gap) % k];
                self.pos[x].is_none_or(|q| {
                    let d = (q.0 - p.0).unsigned_abs() + (q.1 - p.1).unsigned_abs();
                    // Both arcs of the walk join them.
                    d <= gap.min(k - gap) as u32
                })
            };
            // The nearest placed vertex each way is enough: farther ones
            // were checked against those when they were placed.
            let ahead = (1..k).find(|&g| self.pos[walk[(at + g) % k]].is_some());
            let behind = (1..k).find(|&g| self.pos[walk[(at + k - g) % k]].is_some());
            ahead.is_none_or(&fits) && behind.is_none_or(|g| fits(k - g))
        })
    }

    /// Adds (sign 1) or takes back (-1) v's corner turns in its faces' sums;
    /// false when a closed face can no longer turn what it needs.
    fn turn_corners(&mut self, v: usize, sign: i32) -> bool {
        let k = &self.dirs[v];
        let d = k.len();
        let (lo, hi) = range(d);
        let mut ok = true;
        for i in 0..d {
            let turn = i32::from(turn(k, i));
            let f = self.faces.face[self.faces.corner(v, i)];
            self.sum[f] += sign * turn;
            self.low[f] -= sign * lo;
            self.high[f] -= sign * hi;
            let can = self.sum[f] + self.low[f]..=self.sum[f] + self.high[f];
            ok &= self.faces.open[f] || can.contains(&self.need[f]);
        }
        ok
    }

    fn undo(&mut self, mark: usize) {
        while self.trail.len() > mark {
            match self.trail.pop().expect("above the mark") {
                Undo::Dirs(v, at) => {
                    self.turn_corners(v, -1);
                    self.dirs[v].iter_mut().for_each(|x| *x = UNSET);
                    self.frontier.push(v);
                    let last = self.frontier.len() - 1;
                    self.frontier.swap(at, last);
                }
                Undo::Want(w, j) => self.want[w][j] = UNSET,
                Undo::Pos(w, q) => {
                    self.pos[w] = None;
                    self.at.remove(&q);
                    self.frontier.pop();
                }
            }
        }
    }

    fn finish(self, outer: Option<usize>) -> Grid {
        let mut theta = vec![0.0; self.faces.face.len()];
        for (v, k) in self.dirs.iter().enumerate() {
            let d = k.len();
            for i in 0..d {
                theta[self.faces.corner(v, i)] = f64::from(turn(k, i)) * FRAC_PI_2;
            }
        }
        let turtle = self
            .dirs
            .iter()
            .map(|k| k.iter().map(|&x| angle(x)).collect())
            .collect();
        let pos = self
            .pos
            .iter()
            .map(|p| {
                let (x, y) = p.expect("every vertex placed");
                (f64::from(x), f64::from(y))
            })
            .collect();
        Grid {
            dirs: self.dirs,
            theta,
            turtle,
            pos,
            outer,
        }
    }
}
