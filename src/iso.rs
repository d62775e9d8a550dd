//! Isomorphism of rooted embedded graphs (MODEL.md §4): decides whether a map
//! and a world, or two worlds, are the same from their start references.

use crate::algo::{Door, Map};
use crate::event::Half;
use crate::store::Storage;
use crate::world::World;

/// Anything with ports: a world, a map, an exchange file.
pub trait Ports {
    fn n(&self) -> usize;
    fn degree(&self, v: usize) -> usize;
    /// The other end of port `p` of `v`, or `None` if unexplored.
    fn end(&self, v: usize, p: usize) -> Option<(usize, usize)>;
    fn start(&self) -> usize;
    fn start_port(&self) -> usize;
}

impl Ports for World {
    fn n(&self) -> usize {
        World::n(self)
    }
    fn degree(&self, v: usize) -> usize {
        World::degree(self, v)
    }
    fn end(&self, v: usize, p: usize) -> Option<(usize, usize)> {
        let e = World::end(self, v, p);
        Some((e.vertex, e.port))
    }
    fn start(&self) -> usize {
        World::start(self)
    }
    fn start_port(&self) -> usize {
        World::start_port(self)
    }
}

impl<S: Storage> Ports for Map<S> {
    fn n(&self) -> usize {
        Map::n(self)
    }
    fn degree(&self, v: usize) -> usize {
        Map::degree(self, v)
    }
    fn end(&self, v: usize, p: usize) -> Option<(usize, usize)> {
        match self.door(Half::new(v, p)) {
            Door::To(h) => Some((h.v as usize, h.door as usize)),
            _ => None,
        }
    }
    fn start(&self) -> usize {
        0
    }
    fn start_port(&self) -> usize {
        0
    }
}

/// Why two embedded graphs, `a` and `b` of [`isomorphic`], are not
/// isomorphic. Vertex numbers are each graph's own: [`Mismatch::between`]
/// says which is which ("map vertex 3", "world vertex 5").
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Mismatch {
    /// a has .0 vertices, b .1.
    Vertices(usize, usize),
    /// a's vertex .0 of degree .1 meets, in its place, b's vertex .2 of
    /// degree .3.
    Degree(usize, usize, usize, usize),
    /// Door .2 of vertex .1 of one side is unexplored.
    Unexplored(Side, usize, usize),
    /// Door .1 of a's vertex .0 leads to a's .2:.3, but the matching door of b
    /// does not lead to the match of that.
    Edge(usize, usize, usize, usize),
    /// a's vertex .0 is not reached from a's start.
    Unreached(usize),
    /// a's vertices .0 and .1 are both matched with b's vertex .2.
    NotInjective(usize, usize, usize),
    /// a's start .0 or b's start .1 is not below the vertex count .2.
    Start(usize, usize, usize),
}

/// Which graph of a [`Mismatch`] a vertex belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    A,
    B,
}

impl Mismatch {
    /// The mismatch in words, `a` and `b` naming the two graphs as nouns
    /// ("map", "world").
    pub fn between(&self, a: &str, b: &str) -> String {
        match *self {
            Mismatch::Vertices(x, y) => {
                let noun = if x == 1 { "vertex" } else { "vertices" };
                format!("the {a} has {x} {noun}, the {b} {y}")
            }
            Mismatch::Degree(v, d, w, e) => format!(
                "{a} vertex {v} has degree {d}, but {b} vertex {w} in its place has degree {e}"
            ),
            Mismatch::Unexplored(side, v, p) => {
                let of = if side == Side::A { a } else { b };
                format!("door {p} of {of} vertex {v} is unexplored")
            }
            Mismatch::Edge(v, p, t, j) => format!(
                "door {p} of {a} vertex {v} leads to its vertex {t} door {j}, but the matching door of the {b} leads elsewhere"
            ),
            Mismatch::Unreached(v) => {
                format!("{a} vertex {v} cannot be reached from the {a}'s start")
            }
            Mismatch::NotInjective(v, w, x) => {
                format!("{a} vertices {v} and {w} are both matched with {b} vertex {x}")
            }
            Mismatch::Start(s, t, n) => format!(
                "the {a}'s start {s} or the {b}'s start {t} is out of range for {n} vertices"
            ),
        }
    }
}

impl std::fmt::Display for Mismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.between("first graph", "second graph"))
    }
}

impl std::error::Error for Mismatch {}

/// Checks that `a` and `b` are isomorphic as rooted embedded graphs: a
/// bijection f with f(start_a) = start_b and per vertex an offset r with port i
/// of s being port (i + r(s)) of f(s), the start references matched. Linear in
/// the size.
pub fn isomorphic(a: &impl Ports, b: &impl Ports) -> Result<(), Mismatch> {
    if a.n() != b.n() {
        return Err(Mismatch::Vertices(a.n(), b.n()));
    }
    let n = a.n();
    // Unvalidated input (an exchange file) must not make the check panic.
    if a.start() >= n || b.start() >= n {
        return Err(Mismatch::Start(a.start(), b.start(), n));
    }
    let mut f = vec![usize::MAX; n];
    let mut r = vec![0usize; n];
    let mut preimage = vec![usize::MAX; n];
    let (s0, t0) = (a.start(), b.start());
    let d0 = a.degree(s0);
    if d0 != b.degree(t0) {
        return Err(Mismatch::Degree(s0, d0, t0, b.degree(t0)));
    }
    f[s0] = t0;
    preimage[t0] = s0;
    r[s0] = if d0 == 0 {
        0
    } else {
        (b.start_port() + d0 - a.start_port() % d0) % d0
    };
    let mut stack = vec![s0];
    while let Some(s) = stack.pop() {
        let d = a.degree(s);
        for i in 0..d {
            let Some((t, j)) = a.end(s, i) else {
                return Err(Mismatch::Unexplored(Side::A, s, i));
            };
            let port = (i + r[s]) % d;
            let Some((w, q)) = b.end(f[s], port) else {
                return Err(Mismatch::Unexplored(Side::B, f[s], port));
            };
            if t >= n || w >= n {
                return Err(Mismatch::Edge(s, i, t, j));
            }
            let dt = a.degree(t);
            if dt != b.degree(w) {
                return Err(Mismatch::Degree(t, dt, w, b.degree(w)));
            }
            if dt == 0 || j >= dt || q >= dt {
                return Err(Mismatch::Edge(s, i, t, j));
            }
            let offset = (q + dt - j) % dt;
            if f[t] == usize::MAX {
                if preimage[w] != usize::MAX {
                    return Err(Mismatch::NotInjective(preimage[w], t, w));
                }
                f[t] = w;
                preimage[w] = t;
                r[t] = offset;
                stack.push(t);
            } else if f[t] != w || r[t] != offset {
                return Err(Mismatch::Edge(s, i, t, j));
            }
        }
    }
    if let Some(s) = f.iter().position(|&x| x == usize::MAX) {
        return Err(Mismatch::Unreached(s));
    }
    Ok(())
}

/// Isomorphic for some choice of b's start reference: what a robot could tell
/// apart if it did not know where door 0 points. Time: size × start degree.
pub fn isomorphic_any_reference(a: &impl Ports, b: &impl Ports) -> bool {
    struct Turned<'a, P>(&'a P, usize);
    impl<P: Ports> Ports for Turned<'_, P> {
        fn n(&self) -> usize {
            self.0.n()
        }
        fn degree(&self, v: usize) -> usize {
            self.0.degree(v)
        }
        fn end(&self, v: usize, p: usize) -> Option<(usize, usize)> {
            self.0.end(v, p)
        }
        fn start(&self) -> usize {
            self.0.start()
        }
        fn start_port(&self) -> usize {
            self.1
        }
    }
    let d = b.degree(b.start()).max(1);
    (0..d).any(|p| isomorphic(a, &Turned(b, p)).is_ok())
}
