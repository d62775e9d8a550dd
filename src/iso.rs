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

/// Why two embedded graphs are not isomorphic.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Mismatch {
    #[error("vertex counts differ: {0} against {1}")]
    Vertices(usize, usize),
    #[error("vertex {0} has degree {1}, its image {2} has degree {3}")]
    Degree(usize, usize, usize, usize),
    #[error("door {1} of vertex {0} is unexplored")]
    Unexplored(usize, usize),
    #[error("door {1} of vertex {0} leads to {2}:{3}, but its image leads elsewhere")]
    Edge(usize, usize, usize, usize),
    #[error("vertex {0} cannot be reached from the start")]
    Unreached(usize),
    #[error("two vertices, {0} and {1}, map to the same vertex {2}")]
    NotInjective(usize, usize, usize),
    #[error("start {0} or {1} is out of range for {2} vertices")]
    Start(usize, usize, usize),
}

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
                return Err(Mismatch::Unexplored(s, i));
            };
            let port = (i + r[s]) % d;
            let Some((w, q)) = b.end(f[s], port) else {
                return Err(Mismatch::Unexplored(f[s], port));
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
