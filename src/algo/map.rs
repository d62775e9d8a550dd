//! The robot's map: the explored subgraph S and the unexplored half-edges U,
//! in the robot's own numbering (MODEL.md §4). Its searches (the order rules
//! of MODEL.md §5) are [`super::search::Search`].

use crate::event::Half;
use crate::store::{Footprint, Plain, Storage, Table};
use std::sync::atomic::{AtomicU64, Ordering};

/// Which map of the process this is. A clone is another map, so it gets
/// another identity: the two may then grow apart with the same edit count.
#[derive(Debug)]
struct Identity(u64);

impl Identity {
    fn fresh() -> Identity {
        static NEXT: AtomicU64 = AtomicU64::new(1);
        Identity(NEXT.fetch_add(1, Ordering::Relaxed))
    }
}

impl Clone for Identity {
    fn clone(&self) -> Identity {
        Identity::fresh()
    }
}

/// The state of one door of a map vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Door {
    /// In U: never crossed.
    Open,
    /// Taken from U as the edge e under exploration.
    Taken,
    /// Explored: leads to this half-edge.
    To(Half),
}

/// S and U. Map vertex 0 is v0; door 0 of any other vertex is the door by
/// which the robot first entered it.
#[derive(Clone, Debug)]
pub struct Map<S: Storage = Plain> {
    /// Every door of S in one table, vertex after vertex: a new vertex costs
    /// no allocation of its own (the knotted runs add one every other
    /// crossing).
    doors: S::Table<Door>,
    /// One record per vertex: where its doors are, and its indexes.
    rows: S::Table<Row>,
    /// The vertices with a door in U, in no particular order (each one's
    /// place in it is its `Row::slot`). Candidates are listed from it, not
    /// found by scanning S.
    with_open: S::Table<u32>,
    open: usize,
    edges: usize,
    /// With `edits`, the edition of S: it changes whenever an edge joins S,
    /// and only then, so a search of S stays valid while its edition is the
    /// map's (`Search::path`).
    identity: Identity,
    edits: u64,
    /// The two ends of the edge the last augmentation added (for a non-loop
    /// one, e and the new vertex's door 0): the only doors it changed.
    last: (Half, Half),
    /// How many doors are taken, and which one when a single door was
    /// taken since none was (`None` once a count above one falls back: then
    /// the doors are looked through).
    taken: (u32, Option<Half>),
}

/// A map vertex: its doors, its first door in U, its place in the list of
/// vertices with one. One record, so that a new vertex is one push and a
/// vertex's doors are one read (the knotted runs add a vertex every other
/// crossing; the searches read a vertex's doors at every step).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Row {
    /// Vertex v's doors are `doors[start..end]`.
    start: u32,
    end: u32,
    /// Its first door in U (its degree when none is): every door before it
    /// is explored or taken. A hub's open doors are then found without
    /// passing its explored ones, so a crossing costs the same at any
    /// degree.
    first_open: u32,
    /// Its place in `with_open` (`u32::MAX`: not in it).
    slot: u32,
}

impl Row {
    #[inline]
    fn degree(&self) -> u32 {
        self.end - self.start
    }

    #[inline]
    fn doors(&self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }
}

/// Two maps are equal when they hold the same doors, vertex by vertex: the
/// rows are compared by where their doors lie only, since a row's first open
/// door follows from its doors and its slot, like the order of the index
/// `with_open`, depends on the history, not on S and U.
impl<S: Storage, T: Storage> PartialEq<Map<T>> for Map<S> {
    fn eq(&self, other: &Map<T>) -> bool {
        let places = |r: &Row| (r.start, r.end);
        self.doors.iter().eq(other.doors.iter())
            && self
                .rows
                .iter()
                .map(places)
                .eq(other.rows.iter().map(places))
    }
}

impl<S: Storage> Eq for Map<S> {}

impl Map {
    /// The doors of map vertex `v`, in increasing order, as one slice: what
    /// the searches read.
    #[inline]
    pub fn doors_of(&self, v: usize) -> &[Door] {
        let row = self.rows[v];
        &self.doors[row.doors()]
    }

    /// Where map vertex `v`'s doors lie in one numbering of all the doors
    /// of S, vertex after vertex, and how many there are: a table of its
    /// own per door of S can be read a door a step, not a vertex's record
    /// and then its door.
    #[inline]
    pub fn span(&self, v: usize) -> (u32, u32) {
        let row = self.rows[v];
        (row.start, row.degree())
    }
}

/// The vertices a new map has room for before its tables grow: the
/// paper's largest lattice (20 × 20, 400 vertices and 1 520 doors) runs
/// without a reallocation (at 256 it was 2 % of a knotted run's
/// instructions there, and more of its time).
const ROOM: usize = 512;

impl<S: Storage> Map<S> {
    /// S = {v0} with `degree` doors, all in U.
    pub fn new(degree: usize) -> Map<S> {
        // Room for a first few hundred vertices, so that a short run does
        // not spend its time growing tables (a tenth of a knotted run on a
        // 20 × 20 lattice went to reallocation). The robot cannot know the
        // world's size: this is a guess, not a reading of it.
        let mut rows = S::Table::with_capacity(ROOM);
        rows.push(Row {
            start: 0,
            end: degree as u32,
            first_open: 0,
            slot: if degree > 0 { 0 } else { u32::MAX },
        });
        let mut with_open = S::Table::with_capacity(ROOM);
        if degree > 0 {
            with_open.push(0);
        }
        let mut doors = S::Table::with_capacity(4 * ROOM);
        for _ in 0..degree {
            doors.push(Door::Open);
        }
        Map {
            doors,
            rows,
            with_open,
            open: degree,
            edges: 0,
            identity: Identity::fresh(),
            edits: 0,
            last: (Half::new(0, 0), Half::new(0, 0)),
            taken: (0, None),
        }
    }

    /// What a clone copies, and what the tables have parted from their
    /// clones ([`crate::store::Table::footprint`]).
    pub fn footprint(&self) -> Footprint {
        self.doors.footprint() + self.rows.footprint() + self.with_open.footprint()
    }

    /// Which S this is: two maps of one edition hold the same edges.
    pub fn edition(&self) -> (u64, u64) {
        (self.identity.0, self.edits)
    }

    /// |S| vertices.
    pub fn n(&self) -> usize {
        self.rows.len()
    }

    /// Explored edges of S.
    pub fn m(&self) -> usize {
        self.edges
    }

    #[inline]
    pub fn degree(&self, v: usize) -> usize {
        self.rows[v].degree() as usize
    }

    #[inline]
    pub fn door(&self, h: Half) -> Door {
        self.doors[self.index(h)]
    }

    /// Where an explored door leads.
    #[inline]
    pub fn target(&self, h: Half) -> Option<Half> {
        match self.door(h) {
            Door::To(t) => Some(t),
            _ => None,
        }
    }

    /// |U|.
    pub fn u_len(&self) -> usize {
        self.open
    }

    #[inline]
    pub fn u_is_empty(&self) -> bool {
        self.open == 0
    }

    /// U in order of map vertex, then door.
    pub fn u(&self) -> impl Iterator<Item = Half> + '_ {
        (0..self.n()).flat_map(move |v| self.open_doors(v).map(move |d| Half::new(v, d)))
    }

    #[inline]
    pub fn open_doors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        let row = self.rows[v];
        let from = row.first_open as usize;
        self.doors
            .range(row.start as usize + from..row.end as usize)
            .enumerate()
            .filter(|(_, d)| **d == Door::Open)
            .map(move |(i, _)| from + i)
    }

    /// The lowest door of v in U: `open_doors(v).next()`, read off the index.
    #[inline]
    pub fn first_open(&self, v: usize) -> Option<usize> {
        let row = self.rows[v];
        (row.first_open < row.degree()).then_some(row.first_open as usize)
    }

    #[inline]
    pub fn has_open(&self, v: usize) -> bool {
        let row = self.rows[v];
        row.first_open < row.degree()
    }

    /// Whether v has a door not yet explored: in U, or taken. A vertex
    /// without one can never gain an edge, so no later augmentation
    /// changes its doors.
    #[inline]
    pub fn unexplored(&self, v: usize) -> bool {
        self.has_open(v)
            || match self.taken {
                (0, _) => false,
                (_, Some(e)) => e.v as usize == v,
                (_, None) => self.doors(v).any(|d| *d == Door::Taken),
            }
    }

    /// A taken door left that state: which one is left taken, if one is,
    /// is no longer known.
    #[inline]
    fn untake(&mut self) {
        self.taken.0 -= 1;
        self.taken.1 = None;
    }

    /// Keeps v's first open door true after door `door` of v left U.
    #[inline]
    fn closed(&mut self, v: usize, door: usize) {
        let row = self.rows[v];
        if row.first_open as usize == door {
            let degree = row.degree() as usize;
            let next = self
                .doors
                .range(row.start as usize + door..row.end as usize)
                .position(|d| *d == Door::Open)
                .map_or(degree, |k| door + k);
            self.rows[v].first_open = next as u32;
            if next == degree {
                self.leave_open_list(v);
            }
        }
    }

    fn leave_open_list(&mut self, v: usize) {
        let at = self.rows[v].slot;
        if at == u32::MAX {
            return;
        }
        self.with_open.swap_remove(at as usize);
        if let Some(&moved) = self.with_open.get(at as usize) {
            self.rows[moved as usize].slot = at;
        }
        self.rows[v].slot = u32::MAX;
    }

    fn join_open_list(&mut self, v: usize) {
        if self.rows[v].slot == u32::MAX {
            self.rows[v].slot = self.with_open.len() as u32;
            self.with_open.push(v as u32);
        }
    }

    /// The vertices with a door in U, in no particular order: what a tour of
    /// candidates starts from, without passing the rest of S.
    pub fn vertices_with_open(&self) -> &S::Table<u32> {
        &self.with_open
    }

    /// Removes e from U: it is now the edge under exploration.
    // Always inlined: the string search takes a door of the hub for every
    // leaf of a star (callgrind: -1.4 % a crossing there, the rest ±0.5 %).
    #[inline(always)]
    pub fn take(&mut self, e: Half) {
        let i = self.index(e);
        let door = &mut self.doors[i];
        assert_eq!(*door, Door::Open, "take: {e} is not in U");
        *door = Door::Taken;
        self.taken.0 += 1;
        self.taken.1 = (self.taken.0 == 1).then_some(e);
        self.open -= 1;
        self.closed(e.v as usize, e.door as usize);
    }

    /// Puts e back in U: its crossing was refused (the string ran out).
    pub fn give_back(&mut self, e: Half) {
        let i = self.index(e);
        assert_eq!(self.doors[i], Door::Taken, "give back: {e} was not taken");
        self.doors[i] = Door::Open;
        self.untake();
        self.open += 1;
        let v = e.v as usize;
        self.rows[v].first_open = self.rows[v].first_open.min(e.door);
        self.join_open_list(v);
    }

    // Always inlined into add_vertex and join: on a star every other
    // crossing adds a vertex (callgrind: -8 % a crossing there).
    #[inline(always)]
    fn close(&mut self, h: Half, to: Half) {
        let i = self.index(h);
        let door = &mut self.doors[i];
        let was_open = match *door {
            Door::Open => true,
            Door::Taken => false,
            Door::To(_) => panic!("{h} is already explored"),
        };
        *door = Door::To(to);
        if !was_open {
            self.untake();
        }
        self.edits += 1;
        if was_open {
            self.open -= 1;
            self.closed(h.v as usize, h.door as usize);
        }
    }

    /// Non-loop augmentation: v_u is new, with `degree` doors; its door 0 is the
    /// far end of e. Returns the new vertex.
    pub fn add_vertex(&mut self, e: Half, degree: usize) -> usize {
        assert!(degree >= 1, "a vertex entered by an edge has a door");
        let v = self.n();
        let far = Half::new(v, 0);
        // Door 0 is written explored and the rest open, rather than all
        // open and then closed: the knotted runs add a vertex every other
        // crossing.
        let start = self.doors.len() as u32;
        self.doors.push(Door::To(e));
        if degree > 1 {
            self.doors.resize(self.doors.len() + degree - 1, Door::Open);
        }
        // Door 1 is the first open one; with one door, 1 = degree says none is.
        self.rows.push(Row {
            start,
            end: self.doors.len() as u32,
            first_open: 1,
            slot: u32::MAX,
        });
        if degree > 1 {
            self.join_open_list(v);
        }
        self.open += degree - 1;
        self.edits += 1;
        self.close(e, far);
        self.edges += 1;
        self.last = (e, far);
        v
    }

    /// Loop augmentation: e and `other` are the two ends of one edge.
    #[inline]
    pub fn join(&mut self, e: Half, other: Half) {
        assert_ne!(e, other, "an edge has two ends");
        self.close(e, other);
        self.close(other, e);
        self.edges += 1;
        self.last = (e, other);
    }

    /// The two vertices the last augmentation joined, the only ones whose
    /// doors it changed. One augmentation moves the edition's edit count by
    /// 2 (two doors become explored), so a reader of an edition 2 edits
    /// back knows what changed since.
    pub fn last_augmentation(&self) -> (usize, usize) {
        (self.last.0.v as usize, self.last.1.v as usize)
    }

    /// The two ends of the edge the last augmentation added, e first.
    pub fn last_edge(&self) -> (Half, Half) {
        self.last
    }

    /// A map given whole, as a robot program hands it over: `doors[v][i]` is
    /// where door i of vertex v leads (`None`: in U). The caller has checked
    /// that every explored door leads to an existing door that leads back
    /// (`crate::exchange::Exchange::validate`); vertex 0 is the start.
    pub fn from_doors(doors: &[Vec<Option<Half>>]) -> Map<S> {
        let mut map: Map<S> = Map {
            doors: Default::default(),
            rows: Default::default(),
            with_open: Default::default(),
            open: 0,
            edges: 0,
            identity: Identity::fresh(),
            edits: 0,
            last: (Half::new(0, 0), Half::new(0, 0)),
            taken: (0, None),
        };
        for (v, vertex) in doors.iter().enumerate() {
            let start = map.doors.len() as u32;
            let mut first_open = vertex.len();
            for (i, d) in vertex.iter().enumerate() {
                map.doors.push(match d {
                    Some(h) => Door::To(*h),
                    None => {
                        map.open += 1;
                        first_open = first_open.min(i);
                        Door::Open
                    }
                });
            }
            map.rows.push(Row {
                start,
                end: map.doors.len() as u32,
                first_open: first_open as u32,
                slot: u32::MAX,
            });
            if first_open < vertex.len() {
                map.join_open_list(v);
            }
        }
        let ends = map
            .doors
            .iter()
            .filter(|d| matches!(d, Door::To(_)))
            .count();
        map.edges = ends / 2;
        map
    }

    /// The doors of map vertex `v`, in increasing order.
    pub fn doors(&self, v: usize) -> impl DoubleEndedIterator<Item = &Door> + Clone + '_ {
        let row = self.rows[v];
        self.doors.range(row.doors())
    }

    /// S as a plain rotation system for drawing (`crate::layout::map`): a
    /// door in U or under exploration is open.
    pub fn rotation(&self) -> crate::layout::map::Rotation {
        (0..self.n())
            .map(|v| {
                self.doors(v)
                    .map(|d| match d {
                        Door::To(t) => Some((t.v as usize, t.door as usize)),
                        Door::Open | Door::Taken => None,
                    })
                    .collect()
            })
            .collect()
    }

    #[inline]
    fn index(&self, h: Half) -> usize {
        let row = self.rows[h.v as usize];
        assert!(h.door < row.degree(), "{h} is not a door of S");
        (row.start + h.door) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::Shared;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 500, failure_persistence: None, ..ProptestConfig::default() })]
        /// The indexes (first open door, vertices with an open door) say
        /// what a scan of the doors says, through takes, give-backs, new
        /// vertices and joins in any order.
        #[test]
        fn indexes_agree_with_a_scan(ops in prop::collection::vec(any::<(u8, u8, u8)>(), 0..60)) {
            let mut map: Map = Map::new(3);
            // The same edits on shared storage, with a clone kept (a
            // checkpoint's) so that its writes copy chunks.
            let mut shared: Map<Shared> = Map::new(3);
            let mut kept = Vec::new();
            let mut taken: Vec<Half> = Vec::new();
            for (kind, pick, degree) in ops {
                let open: Vec<Half> = (0..map.n())
                    .flat_map(|v| (0..map.degree(v)).map(move |d| Half::new(v, d)))
                    .filter(|&h| map.door(h) == Door::Open)
                    .collect();
                match kind % 4 {
                    0 if !open.is_empty() => {
                        let e = open[pick as usize % open.len()];
                        map.take(e);
                        shared.take(e);
                        taken.push(e);
                    }
                    1 if !taken.is_empty() => {
                        let e = taken.swap_remove(pick as usize % taken.len());
                        map.give_back(e);
                        shared.give_back(e);
                    }
                    2 if !taken.is_empty() => {
                        let e = taken.swap_remove(pick as usize % taken.len());
                        map.add_vertex(e, 1 + degree as usize % 5);
                        shared.add_vertex(e, 1 + degree as usize % 5);
                        kept.push((map.clone(), shared.clone()));
                    }
                    3 if !taken.is_empty() && !open.is_empty() => {
                        let e = taken.swap_remove(pick as usize % taken.len());
                        map.join(e, open[degree as usize % open.len()]);
                        shared.join(e, open[degree as usize % open.len()]);
                    }
                    _ => {}
                }
                let mut listed: Vec<usize> = map.vertices_with_open().iter().map(|&v| v as usize).collect();
                listed.sort();
                let scanned: Vec<usize> = (0..map.n())
                    .filter(|&v| map.doors_of(v).contains(&Door::Open))
                    .collect();
                prop_assert_eq!(listed, scanned.clone());
                for v in 0..map.n() {
                    prop_assert_eq!(map.has_open(v), scanned.contains(&v));
                    prop_assert_eq!(
                        map.unexplored(v),
                        map.doors_of(v).iter().any(|d| !matches!(d, Door::To(_)))
                    );
                    let doors: Vec<usize> = map.open_doors(v).collect();
                    let want: Vec<usize> = (0..map.degree(v))
                        .filter(|&d| map.door(Half::new(v, d)) == Door::Open)
                        .collect();
                    prop_assert_eq!(doors, want);
                }
                prop_assert_eq!(map.u().count(), map.u_len());
                prop_assert!(shared == map);
                prop_assert!(shared.vertices_with_open().iter().eq(map.vertices_with_open().iter()));
                prop_assert!(shared.u().eq(map.u()));
            }
            for (plain, shared) in kept {
                prop_assert!(shared == plain);
                prop_assert!(shared.u().eq(plain.u()));
            }
        }
    }
}
