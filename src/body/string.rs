//! The string's physics, in ground-truth vertices and ports.

use super::{Misuse, misuse};
use crate::store::{Footprint, Plain, Storage, Table};
use crate::world::World;
use serde::{Deserialize, Serialize};

/// The end of a knot chain.
const NONE: u32 = u32::MAX;

/// How long the string is, in edges.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum StringLength {
    /// l = ε: only long enough to be tied pointing at a door.
    Epsilon,
    /// At most this many segments can be laid.
    Edges(u32),
    /// l ≫ |E|: never runs out; knots may be tied.
    Unbounded,
}

/// One laid segment, from the vertex and port it left to those it reached.
/// Held as 32-bit numbers (a world has at most `MAX_VERTICES` vertices and
/// as many ports per vertex as it has edges): a knotted run lays one per
/// crossing, and half the bytes is half the memory of a long string.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Segment {
    from: (u32, u32),
    to: (u32, u32),
}

impl Segment {
    fn new(from: (usize, usize), to: (usize, usize)) -> Segment {
        Segment {
            from: (from.0 as u32, from.1 as u32),
            to: (to.0 as u32, to.1 as u32),
        }
    }

    /// The vertex and port it left.
    pub fn from(&self) -> (usize, usize) {
        (self.from.0 as usize, self.from.1 as usize)
    }

    /// The vertex and port it reached.
    pub fn to(&self) -> (usize, usize) {
        (self.to.0 as usize, self.to.1 as usize)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Knot {
    pub id: u32,
    pub vertex: usize,
    pub port: Option<usize>,
}

#[derive(Clone, Debug)]
pub struct StringState<S: Storage = Plain> {
    length: StringLength,
    /// The tied end: its vertex and, for ε, the port it points at.
    tie: Option<(usize, Option<usize>)>,
    /// The laid segments, from the tied end to the free end.
    laid: S::Table<Segment>,
    /// The robot holds the free end (or, untied, carries the whole string).
    held: bool,
    /// Segments per port, indexed by [`World::port_index`].
    per_port: S::Table<u32>,
    knots: S::Table<Knot>,
    /// The knots at each vertex as a chain in tying order: the first knot
    /// tied at v, and after each knot the next one tied at its vertex
    /// ([`NONE`] ends a chain). One table for all, not a list per vertex.
    first_knot: S::Table<u32>,
    last_knot: S::Table<u32>,
    next_knot: S::Table<u32>,
}

impl<S: Storage> StringState<S> {
    pub(super) fn new(world: &World, length: StringLength) -> StringState<S> {
        // Room reserved up front, so a run does not keep growing its tables:
        // a string lays at most about 2m segments in the algorithms that knot
        // it (more is fine, it only grows), and knots one vertex at a time.
        let (laid_room, knot_room) = match length {
            StringLength::Epsilon => (0, 0),
            StringLength::Edges(l) => ((l as usize).min(2 * world.m()), 0),
            StringLength::Unbounded => (2 * world.m(), world.n()),
        };
        StringState {
            length,
            tie: None,
            laid: Table::with_capacity(laid_room),
            held: true,
            per_port: Table::filled(0, 2 * world.m()),
            knots: Table::with_capacity(knot_room),
            first_knot: Table::with_capacity(knot_room),
            last_knot: Table::with_capacity(knot_room),
            next_knot: Table::with_capacity(knot_room),
        }
    }

    pub fn length(&self) -> StringLength {
        self.length
    }

    pub fn held(&self) -> bool {
        self.held
    }

    /// The tied end's vertex and pointing port, if tied.
    #[inline]
    pub fn tied(&self) -> Option<(usize, Option<usize>)> {
        self.tie
    }

    /// What a clone copies, and what the tables have parted from their
    /// clones ([`crate::store::Table::footprint`]).
    pub fn footprint(&self) -> Footprint {
        self.laid.footprint()
            + self.per_port.footprint()
            + self.knots.footprint()
            + self.first_knot.footprint()
            + self.last_knot.footprint()
            + self.next_knot.footprint()
    }

    /// The laid segments, from the tied end to the free end.
    pub fn laid(&self) -> &S::Table<Segment> {
        &self.laid
    }

    /// The knots by id.
    pub fn knots(&self) -> &S::Table<Knot> {
        &self.knots
    }

    /// The free end of a tied long string: its vertex and the port its last
    /// segment came in by (none when nothing is laid).
    #[inline]
    pub fn free_end(&self) -> Option<(usize, Option<usize>)> {
        if self.length == StringLength::Epsilon {
            return None;
        }
        let (tie, _) = self.tie?;
        Some(match self.laid.last() {
            Some(s) => (s.to().0, Some(s.to().1)),
            None => (tie, None),
        })
    }

    #[inline]
    pub(super) fn lays_on_move(&self) -> bool {
        self.held && self.tie.is_some() && self.length != StringLength::Epsilon
    }

    #[inline]
    pub(super) fn has_room(&self) -> bool {
        match self.length {
            StringLength::Epsilon => false,
            StringLength::Edges(l) => self.laid.len() < l as usize,
            StringLength::Unbounded => true,
        }
    }

    #[inline]
    pub(super) fn lay(&mut self, world: &World, from: (usize, usize), to: (usize, usize)) {
        self.per_port[world.port_index(from.0, from.1)] += 1;
        self.per_port[world.port_index(to.0, to.1)] += 1;
        self.laid.push(Segment::new(from, to));
    }

    /// The last segment, if the robot holds the free end at `at`.
    pub(super) fn last_segment_into(&self, at: usize) -> Option<Segment> {
        let last = *self.laid.last()?;
        (self.held && last.to().0 == at).then_some(last)
    }

    #[inline(always)]
    pub(super) fn unlay(&mut self, world: &World) {
        if let Some(s) = self.laid.pop() {
            let (from, to) = (s.from(), s.to());
            self.per_port[world.port_index(from.0, from.1)] -= 1;
            self.per_port[world.port_index(to.0, to.1)] -= 1;
        }
    }

    #[inline]
    pub fn segments_at(&self, world: &World, v: usize, port: usize) -> u32 {
        self.per_port[world.port_index(v, port)]
    }

    pub(super) fn tie(&mut self, at: usize, port: Option<usize>) -> Result<(), Misuse> {
        if self.tie.is_some() {
            return misuse("tie: the string is already tied; untie it first");
        }
        if self.length == StringLength::Epsilon && port.is_none() {
            return misuse("tie: an ε string is tied pointing at a door");
        }
        self.tie = Some((at, port));
        // An ε string is too short to hold on to: it stays where it was tied.
        self.held = self.length != StringLength::Epsilon;
        Ok(())
    }

    pub(super) fn untie(&mut self, at: usize) -> Result<(), Misuse> {
        match self.tie {
            Some((v, _)) if v == at && self.laid.is_empty() => {
                self.tie = None;
                self.held = true;
                Ok(())
            }
            Some((v, _)) if v == at => misuse("untie: string is still laid out; rewind it first"),
            Some(_) => misuse("untie: the tied end is not here"),
            None => misuse("untie: the string is not tied"),
        }
    }

    pub(super) fn drop_end(&mut self, at: usize) -> Result<(), Misuse> {
        match self.free_end() {
            Some((v, _)) if self.held && v == at => {
                self.held = false;
                Ok(())
            }
            _ => misuse("drop: the robot does not hold the free end of a tied string"),
        }
    }

    pub(super) fn pick_up(&mut self, at: usize) -> Result<(), Misuse> {
        match self.free_end() {
            Some((v, _)) if !self.held && v == at => {
                self.held = true;
                Ok(())
            }
            Some(_) if self.held => misuse("pick up: the free end is already in hand"),
            _ => misuse("pick up: the free end is not here"),
        }
    }

    #[inline]
    pub(super) fn knot(&mut self, at: usize, port: Option<usize>) -> Result<u32, Misuse> {
        if self.length != StringLength::Unbounded {
            return misuse("knot: only an unbounded string can be knotted");
        }
        if self.free_end().map(|(v, _)| v) != Some(at) || !self.held {
            return misuse("knot: the robot must hold the string's free end here");
        }
        let id = self.knots.len() as u32;
        self.knots.push(Knot {
            id,
            vertex: at,
            port,
        });
        if at >= self.first_knot.len() {
            self.first_knot.resize(at + 1, NONE);
            self.last_knot.resize(at + 1, NONE);
        }
        self.next_knot.push(NONE);
        match std::mem::replace(&mut self.last_knot[at], id) {
            NONE => self.first_knot[at] = id,
            last => self.next_knot[last as usize] = id,
        }
        Ok(id)
    }

    /// The first knot tied at v: what the knotted robots read on every
    /// arrival, without the chain's iterator.
    #[inline(always)]
    pub fn first_knot_at(&self, v: usize) -> Option<&Knot> {
        let k = *self.first_knot.get(v)?;
        self.knots.get(k as usize)
    }

    #[inline]
    pub fn knots_at(&self, v: usize) -> impl Iterator<Item = &Knot> {
        let mut k = self.first_knot.get(v).copied().unwrap_or(NONE);
        std::iter::from_fn(move || {
            let knot = self.knots.get(k as usize)?;
            k = self.next_knot[k as usize];
            Some(knot)
        })
    }
}
