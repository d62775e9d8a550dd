//! The embedded world: ground truth that only observers may read.
//!
//! Algorithms never receive a [`World`]; they get a [`crate::body::Robot`],
//! which keeps its world in a private field. Everything here is therefore free
//! to expose vertex ids and port numbers.

mod build;
mod shape;

pub use build::{
    BuildError, MAX_COORD, MAX_VERTICES, check_grid_edges, check_positions, cycle, from_rotation,
    lattice, rotation_from_positions, torus,
};

/// One edge end: the vertex and port at the other side of a port.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct End {
    pub vertex: usize,
    pub port: usize,
}

/// A finite connected embedded multigraph with a start vertex and a hidden start
/// reference port (MODEL.md §1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct World {
    /// `first[v]..first[v + 1]` indexes the ports of v in `ends`, clockwise.
    first: Vec<u32>,
    ends: Vec<(u32, u32)>,
    start: usize,
    start_port: usize,
}

impl World {
    pub fn n(&self) -> usize {
        self.first.len() - 1
    }

    pub fn m(&self) -> usize {
        self.ends.len() / 2
    }

    #[inline]
    pub fn degree(&self, v: usize) -> usize {
        (self.first[v + 1] - self.first[v]) as usize
    }

    /// The end at the other side of port `p` of `v`.
    #[inline]
    pub fn end(&self, v: usize, p: usize) -> End {
        let (w, q) = self.ends[self.first[v] as usize + p];
        End {
            vertex: w as usize,
            port: q as usize,
        }
    }

    /// Every edge once, as the end (v, p) that is the smaller of its two
    /// ends, with the end at the other side.
    pub fn edges(&self) -> impl Iterator<Item = (usize, usize, End)> + '_ {
        (0..self.n()).flat_map(move |v| {
            (0..self.degree(v)).filter_map(move |p| {
                let end = self.end(v, p);
                ((v, p) <= (end.vertex, end.port)).then_some((v, p, end))
            })
        })
    }

    /// A dense index for the port, `0..2m`, for per-port tables.
    #[inline]
    pub fn port_index(&self, v: usize, p: usize) -> usize {
        self.first[v] as usize + p
    }

    pub fn start(&self) -> usize {
        self.start
    }

    pub fn start_port(&self) -> usize {
        self.start_port
    }

    pub fn degree_range(&self) -> (usize, usize) {
        let degrees = (0..self.n()).map(|v| self.degree(v));
        (
            degrees.clone().min().unwrap_or(0),
            degrees.max().unwrap_or(0),
        )
    }

    /// The deepest simple path is hard; this is the length of the longest
    /// shortest path from the start, used for layout and bounds only.
    pub fn eccentricity_of_start(&self) -> usize {
        let mut dist = vec![usize::MAX; self.n()];
        let mut queue = std::collections::VecDeque::from([self.start]);
        dist[self.start] = 0;
        let mut far = 0;
        while let Some(v) = queue.pop_front() {
            far = far.max(dist[v]);
            for p in 0..self.degree(v) {
                let w = self.end(v, p).vertex;
                if dist[w] == usize::MAX {
                    dist[w] = dist[v] + 1;
                    queue.push_back(w);
                }
            }
        }
        far
    }

    /// The same world with vertex `v` renamed `perm[v]` (an invariance twin).
    pub fn relabelled(&self, perm: &[usize]) -> World {
        let n = self.n();
        let mut inverse = vec![0; n];
        for (v, &w) in perm.iter().enumerate() {
            inverse[w] = v;
        }
        let ports: Vec<Vec<(usize, usize)>> = (0..n)
            .map(|new| {
                let old = inverse[new];
                (0..self.degree(old))
                    .map(|p| {
                        let e = self.end(old, p);
                        (perm[e.vertex], e.port)
                    })
                    .collect()
            })
            .collect();
        World::from_ports(ports, perm[self.start], self.start_port)
            .expect("a relabelled world stays valid")
    }

    /// The same world with the port numbering of `v` turned by `k` (port p
    /// becomes port p + k), the start reference adjusted to match.
    pub fn rotated(&self, v: usize, k: usize) -> World {
        let d = self.degree(v);
        if d == 0 {
            return self.clone();
        }
        let shift = |w: usize, p: usize| if w == v { (p + k) % d } else { p };
        let mut ports: Vec<Vec<(usize, usize)>> = (0..self.n())
            .map(|w| vec![(0, 0); self.degree(w)])
            .collect();
        for w in 0..self.n() {
            for p in 0..self.degree(w) {
                let e = self.end(w, p);
                ports[w][shift(w, p)] = (e.vertex, shift(e.vertex, e.port));
            }
        }
        let start_port = shift(self.start, self.start_port);
        World::from_ports(ports, self.start, start_port).expect("a rotated world stays valid")
    }

    /// `ports[v][p] = (w, q)`: port p of v is joined to port q of w.
    pub fn from_ports(
        ports: Vec<Vec<(usize, usize)>>,
        start: usize,
        start_port: usize,
    ) -> Result<World, BuildError> {
        build::from_ports(ports, start, start_port)
    }

    /// Everything as plain lists, e.g. for export.
    pub fn to_ports(&self) -> Vec<Vec<(usize, usize)>> {
        (0..self.n())
            .map(|v| {
                (0..self.degree(v))
                    .map(|p| {
                        let e = self.end(v, p);
                        (e.vertex, e.port)
                    })
                    .collect()
            })
            .collect()
    }

    /// The same graph started elsewhere.
    pub fn with_start(&self, start: usize, start_port: usize) -> Result<World, BuildError> {
        let n = self.n();
        if start >= n {
            return Err(BuildError::StartOutOfRange { start, n });
        }
        let degree = self.degree(start);
        if (degree > 0 && start_port >= degree) || (degree == 0 && start_port != 0) {
            return Err(BuildError::StartPortOutOfRange {
                port: start_port,
                degree,
            });
        }
        Ok(World {
            start,
            start_port,
            ..self.clone()
        })
    }
}
