//! An independent reading of MODEL.md §5 for knots-door, knots-greedy,
//! knots-vertex, circumference and bounded, written on ground truth: it knows
//! which world vertex the robot stands on, so it never senses string or
//! knots, and it only counts crossings by intent. The robot-side algorithms
//! must get the very same counts on every world (the acceptance criterion
//! "an independent implementation of MODEL.md gets the same count").

use crate::common;

use clew::world::{self, World};
use common::*;
use std::collections::VecDeque;

const E: usize = 0;
const T: usize = 1;
const V: usize = 2;
const R: usize = 3;
const W: usize = 4;

/// S and U in the robot's numbering, kept on ground truth: map vertex s is
/// world vertex `vert[s]`, its map door j is world port (j + off[s]) mod d.
struct Known<'w> {
    w: &'w World,
    id: Vec<Option<usize>>,
    vert: Vec<usize>,
    off: Vec<usize>,
    explored: Vec<Vec<bool>>,
    /// e's near end, while it is under exploration.
    taken: Option<(usize, usize)>,
}

impl<'w> Known<'w> {
    fn new(w: &'w World) -> Known<'w> {
        let mut k = Known {
            w,
            id: vec![None; w.n()],
            vert: Vec::new(),
            off: Vec::new(),
            explored: (0..w.n()).map(|v| vec![false; w.degree(v)]).collect(),
            taken: None,
        };
        k.discover(w.start(), w.start_port());
        k
    }

    fn discover(&mut self, v: usize, entry: usize) -> usize {
        let s = self.vert.len();
        self.id[v] = Some(s);
        self.vert.push(v);
        self.off.push(entry);
        s
    }

    fn port(&self, s: usize, j: usize) -> usize {
        let d = self.w.degree(self.vert[s]);
        (j + self.off[s]) % d
    }

    fn is_open(&self, v: usize, p: usize) -> bool {
        !self.explored[v][p] && self.taken != Some((v, p))
    }

    /// The lowest map door of s in U.
    fn open_door(&self, s: usize) -> Option<usize> {
        let v = self.vert[s];
        (0..self.w.degree(v)).find(|&j| self.is_open(v, self.port(s, j)))
    }

    fn u_empty(&self) -> bool {
        (0..self.vert.len()).all(|s| self.open_door(s).is_none())
    }

    fn join(&mut self, v: usize, p: usize) {
        let end = self.w.end(v, p);
        self.explored[v][p] = true;
        self.explored[end.vertex][end.port] = true;
        self.taken = None;
    }

    /// Crossings within S from map vertex s to every map vertex.
    fn dist(&self, s: usize) -> Vec<u32> {
        let mut dist = vec![u32::MAX; self.vert.len()];
        dist[s] = 0;
        let mut queue = VecDeque::from([s]);
        while let Some(t) = queue.pop_front() {
            let v = self.vert[t];
            for p in 0..self.w.degree(v) {
                if self.explored[v][p] {
                    let u = self.id[self.w.end(v, p).vertex].unwrap();
                    if dist[u] == u32::MAX {
                        dist[u] = dist[t] + 1;
                        queue.push_back(u);
                    }
                }
            }
        }
        dist
    }

    /// The nearest map vertex from s satisfying `want`, and its distance.
    fn nearest(&self, s: usize, want: impl Fn(usize) -> bool) -> Option<(usize, u32)> {
        let dist = self.dist(s);
        (0..self.vert.len())
            .filter(|&t| want(t))
            .min_by_key(|&t| (dist[t], t))
            .map(|t| (t, dist[t]))
    }
}

/// circumference (`length` None) and bounded.
fn string_dfs(w: &World, length: Option<usize>) -> [u64; 5] {
    let mut k = Known::new(w);
    let mut c = [0u64; 5];
    let mut stack = vec![w.start()];
    while !k.u_empty() {
        let x = *stack.last().unwrap();
        let s = k.id[x].unwrap();
        let room = length.is_none_or(|l| stack.len() - 1 < l);
        match k.open_door(s) {
            Some(a) if room => {
                let p = k.port(s, a);
                let end = w.end(x, p);
                let y = end.vertex;
                k.taken = Some((x, p));
                c[E] += 1;
                let candidates: Vec<usize> = (0..k.vert.len())
                    .filter(|&t| !stack.contains(&k.vert[t]) && k.open_door(t).is_some())
                    .collect();
                if let Some(i) = stack.iter().position(|&v| v == y) {
                    // Back to x, then down the stack to y.
                    c[V] += 1 + (stack.len() - 1 - i) as u64;
                    k.join(x, p);
                    if k.u_empty() {
                        break;
                    }
                    c[W] += 1;
                } else if !candidates.is_empty() {
                    c[V] += 1;
                    let mut at = s;
                    let mut left = candidates;
                    let mut found = false;
                    while let Some((t, d)) = k.nearest(at, |t| left.contains(&t)) {
                        c[V] += d as u64;
                        at = t;
                        left.retain(|&u| u != t);
                        if k.vert[t] == y {
                            found = true;
                            break;
                        }
                    }
                    if found {
                        k.join(x, p);
                        if k.u_empty() {
                            break;
                        }
                        c[W] += 1;
                    } else {
                        c[R] += k.dist(at)[s] as u64 + 1;
                        k.join(x, p);
                        k.discover(y, end.port);
                        stack.push(y);
                    }
                } else {
                    k.join(x, p);
                    k.discover(y, end.port);
                    stack.push(y);
                }
            }
            _ if stack.len() > 1 => {
                c[W] += 1;
                stack.pop();
            }
            _ => {
                let on: Vec<usize> = stack.iter().map(|&v| k.id[v].unwrap()).collect();
                let (t, d) = k
                    .nearest(s, |t| !on.contains(&t) && k.open_door(t).is_some())
                    .unwrap();
                c[T] += d as u64;
                stack = vec![k.vert[t]];
            }
        }
    }
    c
}

/// knots-door: depth-first, crossing back after a loop.
fn knots_door(w: &World) -> [u64; 5] {
    let mut k = Known::new(w);
    let mut c = [0u64; 5];
    let mut stack = vec![w.start()];
    while !k.u_empty() {
        let x = *stack.last().unwrap();
        let s = k.id[x].unwrap();
        let Some(a) = k.open_door(s) else {
            stack.pop();
            c[T] += 1;
            continue;
        };
        let p = k.port(s, a);
        let end = w.end(x, p);
        c[E] += 1;
        let known = k.id[end.vertex].is_some();
        k.join(x, p);
        if known {
            if !k.u_empty() {
                c[T] += 1;
            }
        } else {
            k.discover(end.vertex, end.port);
            stack.push(end.vertex);
        }
    }
    c
}

/// knots-greedy (`plain` false) and knots-vertex (`plain` true); `None`
/// where knots-vertex cannot tell the entry door.
fn knots_greedy(w: &World, plain: bool) -> Option<[u64; 5]> {
    let mut k = Known::new(w);
    let mut c = [0u64; 5];
    let mut at = 0;
    while !k.u_empty() {
        let (s, d) = k.nearest(at, |t| k.open_door(t).is_some()).unwrap();
        c[T] += d as u64;
        let x = k.vert[s];
        let p = k.port(s, k.open_door(s).unwrap());
        let end = w.end(x, p);
        let (y, q) = (end.vertex, end.port);
        c[E] += 1;
        k.taken = Some((x, p));
        match k.id[y] {
            None => {
                k.join(x, p);
                at = k.discover(y, q);
            }
            Some(t) => {
                if plain {
                    let dy = w.degree(y);
                    let stringed =
                        |port: usize| k.explored[y][port] || port == q || (x, p) == (y, port);
                    let i = (1..dy).find(|&i| stringed((q + i) % dy))?;
                    c[V] += 1;
                    let z = w.end(y, (q + i) % dy).vertex;
                    let fits: Vec<usize> = (0..dy)
                        .filter(|&r| k.is_open(y, k.port(t, r)))
                        .filter(|&r| {
                            let port = k.port(t, (r + i) % dy);
                            (k.explored[y][port] && w.end(y, port).vertex == z)
                                || ((x, p) == (y, port) && z == y)
                        })
                        .collect();
                    if fits.len() != 1 {
                        return None;
                    }
                    assert_eq!(k.port(t, fits[0]), q, "the rule picks the true entry door");
                    k.join(x, p);
                    // The robot stays beyond the step: at z.
                    at = k.id[z].expect("z is knotted");
                    continue;
                }
                k.join(x, p);
                at = t;
            }
        }
    }
    Some(c)
}

fn implementation(w: &World, name: &str, length: Option<u32>) -> Option<[u64; 5]> {
    let choice = choice(name, length);
    let (out, _) = record(w, &choice);
    if name == "knots-vertex" && !out.correct() {
        assert!(is_honest_cannot(w, &out));
        return None;
    }
    assert_correct(w, &choice, &out);
    Some(by_intent(&out))
}

fn compare(w: &World) {
    assert_eq!(implementation(w, "knots-door", None), Some(knots_door(w)));
    assert_eq!(
        implementation(w, "knots-greedy", None),
        knots_greedy(w, false)
    );
    assert_eq!(
        implementation(w, "knots-vertex", None),
        knots_greedy(w, true)
    );
    assert_eq!(
        implementation(w, "circumference", None),
        Some(string_dfs(w, None))
    );
    for l in [1, 2, 3, 5, w.n()] {
        assert_eq!(
            implementation(w, "bounded", Some(l as u32)),
            Some(string_dfs(w, Some(l.max(1)))),
            "bounded --length {l}"
        );
    }
}

#[test]
fn same_counts_on_random_multigraphs() {
    for seed in 0..1500u64 {
        let n = 1 + seed as usize % 14;
        let extra = [0, 1, n / 2, n, 2 * n][seed as usize % 5];
        compare(&random_world(seed, n, extra));
    }
}

#[test]
fn same_counts_on_lattices_and_cycles() {
    for k in [1, 2, 3, 4, 6] {
        compare(&world::lattice(k, k + 1, &vec![true; k * (k + 1)]).unwrap());
    }
    for n in [1, 2, 3, 7] {
        compare(&world::cycle(n).unwrap());
    }
    for seed in 0..5 {
        let holes = clew::scenario::Holes::draw(7, 7, 0.2, seed).unwrap();
        compare(&world::lattice(7, 7, holes.present()).unwrap());
    }
}
