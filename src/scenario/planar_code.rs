//! Importing plantri / nauty `planar_code` files (nauty's `planarg -p`,
//! plantri's default output): many embedded graphs in one binary file.
//!
//! The format: the header `>>planar_code<<` (or `>>planar_code le<<` /
//! `>>planar_code be<<`), then each graph as its vertex count n followed by,
//! for each vertex 1..n, its neighbours (1-based) in clockwise order and a 0.
//! Entries are one byte; a first byte 0 announces two-byte entries (n follows
//! in two bytes), and a two-byte 0 announces four-byte entries, as nauty's
//! `readpc_sg` reads them. Wide entries are big-endian unless the header says
//! `le`.
//!
//! Neighbour lists name vertices, not edges. For a simple graph that fixes
//! every edge. Where v lists w several times (parallel edges), the k-th
//! occurrence of w at v is paired with the k-th from last occurrence of v at
//! w, which is how a bundle of parallel edges looks from its two ends in a
//! plane drawing; a self-loop's occurrences are paired the same way (first
//! with last).

use super::{Spec, WorldSpec};
use crate::world::MAX_VERTICES;

pub const HEADER_PREFIX: &[u8] = b">>planar_code";

/// An edge list and, per vertex, the clockwise edge indices at it.
pub type EdgesAndRotation = (Vec<(usize, usize)>, Vec<Vec<usize>>);

/// One graph of a planar_code file, 0-based.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Graph {
    /// `neighbours[v]`: the neighbours of v in clockwise order.
    pub neighbours: Vec<Vec<usize>>,
}

/// A planar_code file that cannot be read: a one-line reason with the byte
/// offset and the graph it is in.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{origin}: {message}")]
pub struct PlanarCodeError {
    pub origin: String,
    pub message: String,
}

#[derive(Clone, Copy)]
enum Order {
    Big,
    Little,
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
    order: Order,
}

impl Reader<'_> {
    fn left(&self) -> usize {
        self.bytes.len() - self.at
    }

    fn entry(&mut self, width: usize) -> Option<usize> {
        let chunk = self.bytes.get(self.at..self.at + width)?;
        self.at += width;
        let mut x = 0usize;
        match self.order {
            Order::Big => chunk.iter().for_each(|&b| x = (x << 8) | b as usize),
            Order::Little => chunk.iter().rev().for_each(|&b| x = (x << 8) | b as usize),
        }
        Some(x)
    }
}

/// Reads every graph of a planar_code file.
pub fn parse(bytes: &[u8], origin: &str) -> Result<Vec<Graph>, PlanarCodeError> {
    let fail = |message: String| PlanarCodeError {
        origin: origin.to_string(),
        message,
    };
    let order = if bytes.starts_with(b">>planar_code<<") {
        (Order::Big, 15)
    } else if bytes.starts_with(b">>planar_code be<<") {
        (Order::Big, 18)
    } else if bytes.starts_with(b">>planar_code le<<") {
        (Order::Little, 18)
    } else {
        return Err(fail(
            "not a planar_code file: it does not start with the header `>>planar_code<<` \
             (write one with `nauty-planarg -p` or plantri)"
                .into(),
        ));
    };
    let mut r = Reader {
        bytes,
        at: order.1,
        order: order.0,
    };
    let mut graphs = Vec::new();
    while r.left() > 0 {
        let k = graphs.len() + 1;
        let start = r.at;
        let cut = |what: &str| {
            fail(format!(
                "graph {k} (from byte {start}) is cut short: {what}; the file is truncated or not planar_code"
            ))
        };
        let (n, width) = match r.entry(1) {
            Some(0) => match r.entry(2).ok_or_else(|| cut("no vertex count"))? {
                0 => (r.entry(4).ok_or_else(|| cut("no vertex count"))?, 4),
                n => (n, 2),
            },
            Some(n) => (n, 1),
            None => unreachable!("left() > 0"),
        };
        if n == 0 {
            return Err(fail(format!(
                "graph {k} (byte {start}) has 0 vertices; a world needs at least one"
            )));
        }
        // Each vertex takes at least its terminating 0: refuse before allocating.
        if n > MAX_VERTICES {
            return Err(fail(format!(
                "graph {k} (byte {start}) has {n} vertices; at most {MAX_VERTICES} are supported"
            )));
        }
        if n > r.left() / width {
            return Err(cut(&format!(
                "it claims {n} vertices but only {} bytes follow",
                r.left()
            )));
        }
        let mut neighbours = Vec::with_capacity(n);
        for v in 0..n {
            let mut list = Vec::new();
            loop {
                let at = r.at;
                let Some(w) = r.entry(width) else {
                    return Err(cut(&format!("vertex {} has no terminating 0", v + 1)));
                };
                if w == 0 {
                    break;
                }
                if w > n {
                    return Err(fail(format!(
                        "graph {k}, byte {at}: vertex {} lists neighbour {w}, but the graph has {n} vertices (1..{n})",
                        v + 1
                    )));
                }
                list.push(w - 1);
            }
            neighbours.push(list);
        }
        graphs.push(Graph { neighbours });
    }
    Ok(graphs)
}

impl Graph {
    pub fn n(&self) -> usize {
        self.neighbours.len()
    }

    /// The edges and rotation (see the module comment for parallel edges), or
    /// why the neighbour lists do not describe an undirected graph.
    pub fn edges_and_rotation(&self) -> Result<EdgesAndRotation, String> {
        let n = self.n();
        // The positions of w in v's list, per (v, w), in order.
        let mut at: std::collections::HashMap<(usize, usize), Vec<usize>> = Default::default();
        // Where each entry stands in its bundle: looked up, not searched, so
        // that a bundle of d parallel edges costs O(d), not O(d²).
        let mut rank: Vec<Vec<usize>> = Vec::with_capacity(n);
        for (v, list) in self.neighbours.iter().enumerate() {
            let mut ranks = Vec::with_capacity(list.len());
            for (p, &w) in list.iter().enumerate() {
                let bundle = at.entry((v, w)).or_default();
                ranks.push(bundle.len());
                bundle.push(p);
            }
            rank.push(ranks);
        }
        let mut edges = Vec::new();
        let mut rotation: Vec<Vec<usize>> = self
            .neighbours
            .iter()
            .map(|l| vec![usize::MAX; l.len()])
            .collect();
        for v in 0..n {
            for p in 0..self.neighbours[v].len() {
                if rotation[v][p] != usize::MAX {
                    continue;
                }
                let w = self.neighbours[v][p];
                let here = &at[&(v, w)];
                let there = at.get(&(w, v)).map_or(&[][..], Vec::as_slice);
                if v == w && here.len() % 2 == 1 {
                    return Err(format!(
                        "vertex {} lists itself {} times; a self-loop appears twice",
                        v + 1,
                        here.len()
                    ));
                }
                if here.len() != there.len() {
                    return Err(format!(
                        "vertex {} lists {} {} times but vertex {} lists {} {} times",
                        v + 1,
                        w + 1,
                        here.len(),
                        w + 1,
                        v + 1,
                        there.len()
                    ));
                }
                let k = rank[v][p];
                let q = there[there.len() - 1 - k];
                rotation[v][p] = edges.len();
                rotation[w][q] = edges.len();
                edges.push((v, w));
            }
        }
        Ok((edges, rotation))
    }

    /// This graph as a scenario with an explicit rotation.
    pub fn to_spec(&self, name: &str, description: &str) -> Result<Spec, String> {
        let (edges, rotation) = self.edges_and_rotation()?;
        Ok(Spec {
            name: name.to_string(),
            description: Some(description.to_string()),
            world: WorldSpec::Embedded {
                positions: None,
                edges,
                rotation: Some(rotation),
            },
            start: 0,
            start_port: 0,
        })
    }
}
