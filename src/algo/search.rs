//! Every breadth-first search of S, in one place: the order rules of
//! MODEL.md §5 (vertices in queue order, doors in increasing order, the first
//! discovery sets a vertex's parent and parent edge) live in
//! [`breadth_first`], which serves the searches here ([`Search::grow`]) and
//! the one search kept across augmentations ([`super::tree::Tree`]).
//!
//! The searches stop as soon as they know the answer and keep their tables
//! between calls, so a move near the robot costs a few vertices, not |S|:
//! GREEDY, candidate tours and re-ties plan a move on every step.

use super::map::{Door, Map};
use super::nav::Pose;
use crate::body::{Halt, Robot};
use crate::event::{Half, Intent};

#[derive(Debug, Default)]
pub struct Search {
    /// What the current search knows of each map vertex, in one record so
    /// that a discovery touches one place.
    seen: Vec<Seen>,
    stamp: u32,
    queue: Vec<u32>,
    path: Vec<Half>,
    root: usize,
    /// The edition of S the last search read (`Map::edition`).
    edition: (u64, u64),
    /// The last answer GREEDY found one crossing away, with the door a path
    /// there takes: `go_to` then needs no search.
    step: Option<Step>,
}

/// A shortest path of one crossing: from `from`, by `door`, to `to`, in
/// edition `edition` of S.
#[derive(Clone, Copy, Debug)]
struct Step {
    edition: (u64, u64),
    from: usize,
    to: usize,
    door: usize,
}

#[derive(Clone, Copy, Debug, Default)]
struct Seen {
    /// `mark == stamp`: discovered by the current search.
    mark: u32,
    /// Distance from the root, for discovered vertices.
    dist: u32,
    /// The door that leads to the parent, for discovered vertices.
    up: u32,
}

impl Search {
    pub fn new() -> Search {
        Search::default()
    }

    /// A fresh search from `root`, calling `stop(w, dist)` on each newly
    /// discovered vertex in discovery order (non-decreasing distance); a true
    /// answer ends the search there.
    fn grow(&mut self, map: &Map, root: usize, mut stop: impl FnMut(usize, u32) -> bool) {
        let n = map.n();
        if self.seen.len() < n {
            self.seen.resize(n, Seen::default());
        }
        self.fresh_stamp();
        let stamp = self.stamp;
        self.root = root;
        self.edition = map.edition();
        let (records, queue) = (&mut self.seen[..], &mut self.queue);
        queue.clear();
        queue.push(root as u32);
        records[root] = Seen {
            mark: stamp,
            dist: 0,
            up: 0,
        };
        let mut marks = Stamped { records, stamp };
        breadth_first(map, &mut marks, queue, &mut (0, 0), &mut stop);
    }

    /// A stamp no mark holds yet.
    fn fresh_stamp(&mut self) {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.seen.fill(Seen::default());
            self.stamp = 1;
        }
    }

    /// The vertex nearest `from` (fewest crossings within S, then lowest map
    /// vertex) for which `want` holds.
    pub fn nearest(
        &mut self,
        map: &Map,
        from: usize,
        want: impl Fn(usize) -> bool,
    ) -> Option<usize> {
        if want(from) {
            return Some(from);
        }
        let mut best: Option<(u32, usize)> = None;
        self.grow(map, from, |w, d| {
            // Discovery is in order of distance: the first vertex beyond the
            // best one's distance closes that level.
            if best.is_some_and(|(bd, _)| d > bd) {
                return true;
            }
            if want(w) && best.is_none_or(|(_, b)| w < b) {
                best = Some((d, w));
            }
            false
        });
        best.map(|(_, v)| v)
    }

    /// The closest e in U from `from` that is not one of `skip`: fewest
    /// crossings, then lowest map vertex, then lowest door.
    // Inlined, with the search itself left a call: the knotted robots ask
    // on every step, and most often the answer is where they stand.
    #[inline]
    pub fn closest_open_but(&mut self, map: &Map, from: usize, skip: &[Half]) -> Option<Half> {
        if skip.is_empty() {
            // Only the pebble robots pass doors over: for the others a
            // vertex's lowest open door is an index, not a scan, and most
            // often the robot stands at it. `nearest` would answer the same
            // from `from`, through a call the knotted robots make on every
            // step (callgrind: knots-greedy +2.5 % without this).
            if let Some(d) = map.first_open(from) {
                return Some(Half::new(from, d));
            }
        }
        self.closest_open_searched(map, from, skip)
    }

    /// [`Search::closest_open_but`] where the robot's own vertex does not
    /// answer.
    #[inline(never)]
    fn closest_open_searched(&mut self, map: &Map, from: usize, skip: &[Half]) -> Option<Half> {
        if skip.is_empty() {
            let v = match self.open_neighbour(map, from) {
                Some(v) => v,
                None => self.nearest(map, from, |v| map.has_open(v))?,
            };
            return map.first_open(v).map(|d| Half::new(v, d));
        }
        let open = |v: usize| {
            map.open_doors(v)
                .map(move |d| Half::new(v, d))
                .find(|h| !skip.contains(h))
        };
        let v = self.nearest(map, from, |v| open(v).is_some())?;
        open(v)
    }

    /// The lowest map vertex one crossing from `from` with a door in U:
    /// `nearest`'s answer when there is one, since the vertices one crossing
    /// away are `from`'s neighbours, read off `from`'s doors without marks or
    /// a queue. (A knotted robot that validates stands past the vertex it
    /// recognised, which most often still has such a door.) The door a path
    /// there takes is remembered: of parallel doors, the one whose far end is
    /// the lowest door, as [`read_path`] takes it.
    fn open_neighbour(&mut self, map: &Map, from: usize) -> Option<usize> {
        let mut best: Option<(Half, usize)> = None;
        for (door, d) in map.doors_of(from).iter().enumerate() {
            if let Door::To(t) = *d
                && map.has_open(t.v as usize)
                && best.is_none_or(|(b, _)| (t.v, t.door) < (b.v, b.door))
            {
                best = Some((t, door));
            }
        }
        let (to, door) = best?;
        let to = to.v as usize;
        self.step = Some(Step {
            edition: map.edition(),
            from,
            to,
            door,
        });
        Some(to)
    }

    /// The whole search tree rooted at `root`; read it with [`Search::depth`]
    /// and [`Search::path_up`].
    pub fn tree(&mut self, map: &Map, root: usize) {
        self.grow(map, root, |_, _| false);
    }

    /// The vertices the last search discovered, in discovery order, each
    /// with its distance from the root.
    pub fn discovered(&self) -> impl Iterator<Item = (usize, u32)> + '_ {
        self.queue
            .iter()
            .map(|&v| (v as usize, self.seen[v as usize].dist))
    }

    /// The depth of `v` in the last search, if it reached v.
    pub fn depth(&self, v: usize) -> Option<u32> {
        self.seen
            .get(v)
            .filter(|s| s.mark == self.stamp)
            .map(|s| s.dist)
    }

    /// The crossings from `from` up to the root of the last search,
    /// following parents: each is (vertex, its door).
    pub fn path_up(&mut self, map: &Map, from: usize) -> &[Half] {
        assert!(
            self.depth(from).is_some(),
            "path: S does not join v{from} to v{}",
            self.root
        );
        let (seen, path) = (&self.seen, &mut self.path);
        path.clear();
        climb(map, from, self.root, |v| seen[v].up, |h, _| path.push(h));
        &self.path
    }

    /// The shortest S-path from `from` to `to`: parents in the search tree
    /// rooted at `to` (MODEL.md §5), read without growing that tree.
    ///
    /// Breadth-first order makes a vertex's tree path the least door sequence,
    /// read from the root, among its shortest paths: the parents are
    /// processed in that order, each door by door. So from `to`, the path
    /// takes at each vertex its lowest door one step nearer `from`, which
    /// needs only the distances from `from`. Those are the last search's when it was rooted
    /// at `from` in this edition of S and reached `to` (a candidate tour and
    /// GREEDY look for the nearest vertex, then go there); otherwise a search
    /// from `from` stops once it reaches `to`, all nearer vertices known.
    pub fn path(&mut self, map: &Map, from: usize, to: usize) -> &[Half] {
        self.path.clear();
        if from == to {
            return &self.path;
        }
        if let Some(step) = self.step
            && (step.edition, step.from, step.to) == (map.edition(), from, to)
        {
            self.path.push(Half::new(from, step.door));
            return &self.path;
        }
        let reached = self.edition == map.edition() && self.root == from;
        if !reached || self.depth(to).is_none() {
            self.grow(map, from, |w, _| w == to);
        }
        let seen = (&self.seen, self.stamp);
        let depth = |v: usize| seen.0.get(v).filter(|s| s.mark == seen.1).map(|s| s.dist);
        read_path(map, from, to, depth, &mut self.path);
        &self.path
    }

    /// Moves the robot to map vertex `to` along the shortest S-path.
    pub fn go_to(
        &mut self,
        robot: &mut Robot,
        map: &Map,
        pose: &mut Pose,
        to: usize,
        intent: Intent,
    ) -> Result<(), Halt> {
        if pose.at == to {
            return Ok(());
        }
        let path = self.path(map, pose.at, to);
        pose.walk(robot, map, path, intent)
    }
}

/// What a breadth-first search knows of the vertices it has discovered.
pub(super) trait Marks {
    /// The distance from the root of a discovered vertex.
    fn dist(&self, v: usize) -> u32;
    /// Discovers `v` (at `dist`, its parent by its door `up`, queue position
    /// `pos`) unless it is already: whether it was new.
    fn discover(&mut self, v: usize, dist: u32, up: u32, pos: u32) -> bool;
    /// The search starts reading the doors of a vertex of the queue, at its
    /// door 0 (once per queue position: a search that resumes in the middle
    /// of a vertex's doors does not begin it again), `queue_len` vertices
    /// discovered so far.
    fn begin(&mut self, _queue_len: usize) {}
}

/// A search's records, marked by its stamp.
struct Stamped<'a> {
    records: &'a mut [Seen],
    stamp: u32,
}

impl Marks for Stamped<'_> {
    #[inline]
    fn dist(&self, v: usize) -> u32 {
        self.records[v].dist
    }

    #[inline]
    fn discover(&mut self, v: usize, dist: u32, up: u32, _: u32) -> bool {
        let seen = &mut self.records[v];
        if seen.mark == self.stamp {
            return false;
        }
        *seen = Seen {
            mark: self.stamp,
            dist,
            up,
        };
        true
    }
}

/// The breadth-first loop of MODEL.md §5: vertices in queue order, each
/// one's doors in increasing order, a vertex's parent the first to discover
/// it. Goes on from `at` (queue position, next door) with the discovered
/// vertices in `queue`, calling `stop(w, dist)` on each newly discovered
/// vertex; a true answer ends it there, with `at` where it would go on.
#[inline]
pub(super) fn breadth_first(
    map: &Map,
    marks: &mut impl Marks,
    queue: &mut Vec<u32>,
    at: &mut (usize, usize),
    stop: &mut impl FnMut(usize, u32) -> bool,
) {
    // Local copies, so that the loop keeps them in registers.
    let (mut next, mut door) = *at;
    'search: while let Some(&v) = queue.get(next) {
        let doors = map.doors_of(v as usize);
        if door == 0 {
            marks.begin(queue.len());
        }
        let dist = marks.dist(v as usize) + 1;
        while let Some(&d) = doors.get(door) {
            door += 1;
            if let Door::To(t) = d
                && marks.discover(t.v as usize, dist, t.door, queue.len() as u32)
            {
                queue.push(t.v);
                if stop(t.v as usize, dist) {
                    break 'search;
                }
            }
        }
        (next, door) = (next + 1, 0);
    }
    *at = (next, door);
}

/// The shortest S-path from `from` to `to` (not `from`) into `path`, read
/// off `depth`, the distances from `from` of a breadth-first search that
/// has discovered every vertex nearer than `to` ([`Search::path`] says
/// why this is the path of MODEL.md §5).
pub(super) fn read_path(
    map: &Map,
    from: usize,
    to: usize,
    depth: impl Fn(usize) -> Option<u32>,
    path: &mut Vec<Half>,
) {
    path.clear();
    let Some(mut left) = depth(to) else {
        panic!("path: S does not join v{from} to v{to}");
    };
    let mut v = to;
    while left > 1 {
        let t = map
            .doors_of(v)
            .iter()
            .find_map(|d| match *d {
                Door::To(t) if depth(t.v as usize) == Some(left - 1) => Some(t),
                _ => None,
            })
            .expect("a vertex of the search has a parent");
        path.push(t);
        v = t.v as usize;
        left -= 1;
    }
    path.push(Half::new(from, adjacent(map, from, v)));
    path.reverse();
}

/// Each crossing from `from` up to `root` along a search tree's parents
/// (`up(v)`: v's door to its parent), with the half-edge it arrives by.
pub(super) fn climb(
    map: &Map,
    from: usize,
    root: usize,
    up: impl Fn(usize) -> u32,
    mut each: impl FnMut(Half, Half),
) {
    let mut v = from;
    while v != root {
        let h = Half::new(v, up(v) as usize);
        let arrival = map.target(h).expect("tree edges are explored");
        each(h, arrival);
        v = arrival.v as usize;
    }
}

/// The door of `from` on which the lowest door of its neighbour `to`
/// towards it arrives, read from the side of smaller degree: a step next
/// to a hub costs the other end's degree, not the hub's.
fn adjacent(map: &Map, from: usize, to: usize) -> usize {
    let ends = |v: usize, w: usize| {
        map.doors_of(v)
            .iter()
            .enumerate()
            .filter_map(move |(i, d)| match *d {
                Door::To(t) if t.v as usize == w => Some((i, t.door as usize)),
                _ => None,
            })
    };
    if map.degree(from) < map.degree(to) {
        ends(from, to).min_by_key(|&(_, far)| far).map(|(i, _)| i)
    } else {
        ends(to, from).next().map(|(_, far)| far)
    }
    .expect("neighbours in S")
}

/// Random maps and a plain reading of the order rules, for the tests of
/// the searches here and in [`super::tree`].
#[cfg(test)]
pub(super) mod testing {
    use super::*;
    use std::collections::VecDeque;

    /// A map grown by random augmentations: each step closes a chosen open
    /// door, by a new vertex or by joining another open door (self-loops and
    /// parallel edges included).
    pub fn grow(steps: &[(u8, u8, u8)]) -> Map {
        let mut map = Map::new(3);
        for &step in steps {
            let open: Vec<Half> = map.u().collect();
            if open.is_empty() {
                break;
            }
            augment(&mut map, open[step.0 as usize % open.len()], step);
        }
        map
    }

    /// One augmentation of e (open or taken): a join with another open door
    /// when `kind` says so and there is one, else a new vertex.
    pub fn augment(map: &mut Map, e: Half, (_, kind, degree): (u8, u8, u8)) {
        let others: Vec<Half> = map.u().filter(|&h| h != e).collect();
        if kind % 3 == 0 && !others.is_empty() {
            map.join(e, others[degree as usize % others.len()]);
        } else {
            map.add_vertex(e, 1 + degree as usize % 4);
        }
    }

    /// MODEL.md §5 read the plain way: a full search with a queue, giving
    /// (distance, door to the parent) of every vertex.
    pub fn full(map: &Map, root: usize) -> Vec<Option<(u32, u32)>> {
        let mut seen = vec![None; map.n()];
        seen[root] = Some((0, u32::MAX));
        let mut queue = VecDeque::from([root]);
        while let Some(v) = queue.pop_front() {
            let d = seen[v].unwrap().0;
            for door in map.doors_of(v) {
                if let Door::To(t) = *door
                    && seen[t.v as usize].is_none()
                {
                    seen[t.v as usize] = Some((d + 1, t.door));
                    queue.push_back(t.v as usize);
                }
            }
        }
        seen
    }
}

#[cfg(test)]
mod tests {
    use super::testing::{augment, full, grow};
    use super::*;
    use proptest::prelude::*;

    fn full_path(map: &Map, from: usize, to: usize) -> Vec<Half> {
        let tree = full(map, to);
        let mut path = Vec::new();
        let mut v = from;
        while v != to {
            let h = Half::new(v, tree[v].unwrap().1 as usize);
            path.push(h);
            v = map.target(h).unwrap().v as usize;
        }
        path
    }

    /// A way remembered in one edition of S is not taken in the next: here
    /// the door under exploration at v2 becomes a second edge to v1, whose
    /// far end is the lower door, so the way from v2 to v1 changes.
    #[test]
    fn a_remembered_way_is_for_its_edition_of_s() {
        let mut map = Map::new(2);
        map.add_vertex(Half::new(0, 0), 4);
        map.add_vertex(Half::new(0, 1), 3);
        map.join(Half::new(2, 1), Half::new(1, 3));
        map.take(Half::new(2, 2));
        let mut search = Search::new();
        assert_eq!(search.closest_open_but(&map, 2, &[]), Some(Half::new(1, 1)));
        assert_eq!(search.path(&map, 2, 1), [Half::new(2, 1)]);
        map.join(Half::new(2, 2), Half::new(1, 2));
        assert_eq!(search.path(&map, 2, 1), [Half::new(2, 2)]);
        assert_eq!(full_path(&map, 2, 1), [Half::new(2, 2)]);
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]
        #[test]
        fn agrees_with_a_plain_full_search(steps in prop::collection::vec(any::<(u8, u8, u8)>(), 0..40), mask in any::<u64>()) {
            let map = grow(&steps);
            let mut search = Search::new();
            for from in 0..map.n() {
                let tree = full(&map, from);
                let by = |want: &dyn Fn(usize) -> bool| (0..map.n())
                    .filter(|&v| want(v) && tree[v].is_some())
                    .min_by_key(|&v| (tree[v].unwrap().0, v));
                let open = by(&|v| map.has_open(v))
                    .map(|v| Half::new(v, map.open_doors(v).next().unwrap()));
                prop_assert_eq!(search.closest_open_but(&map, from, &[]), open);
                // Passing over some of U, as a deferring robot does.
                let skip: Vec<Half> = map.u().filter(|h| mask >> ((h.v + h.door) % 64) & 1 == 0).collect();
                let kept = |v: usize| map.open_doors(v).map(move |d| Half::new(v, d)).find(|h| !skip.contains(h));
                let open = by(&|v| kept(v).is_some()).and_then(kept);
                prop_assert_eq!(search.closest_open_but(&map, from, &skip), open);
                let wanted = |v: usize| mask >> (v % 64) & 1 == 1;
                prop_assert_eq!(search.nearest(&map, from, wanted), by(&wanted));
                search.tree(&map, from);
                for (v, t) in tree.iter().enumerate() {
                    prop_assert_eq!(search.depth(v), t.map(|t| t.0));
                }
                for to in 0..map.n() {
                    prop_assert_eq!(search.path(&map, from, to).to_vec(), full_path(&map, from, to));
                }
                // Paths from a root the last search did not have.
                for to in 0..map.n() {
                    prop_assert_eq!(search.path(&map, to, from).to_vec(), full_path(&map, to, from));
                    prop_assert_eq!(search.path(&map, from, to).to_vec(), full_path(&map, from, to));
                }
            }
        }

        /// GREEDY's question and its way there, with one search kept while S
        /// grows: a way remembered for one edition of S (a neighbour's, read
        /// off the doors) is not taken in the next, where a parallel door may
        /// have become the lower.
        #[test]
        fn greedy_agrees_while_s_grows(steps in prop::collection::vec(any::<(u8, u8, u8)>(), 0..40)) {
            let mut map = Map::new(3);
            let mut search = Search::new();
            let mut last = None;
            for &step in &steps {
                if let Some((from, to)) = last {
                    prop_assert_eq!(search.path(&map, from, to).to_vec(), full_path(&map, from, to));
                }
                for from in 0..map.n() {
                    let tree = full(&map, from);
                    let open = (0..map.n())
                        .filter(|&v| map.has_open(v) && tree[v].is_some())
                        .min_by_key(|&v| (tree[v].unwrap().0, v))
                        .map(|v| Half::new(v, map.open_doors(v).next().unwrap()));
                    prop_assert_eq!(search.closest_open_but(&map, from, &[]), open);
                    if let Some(e) = open {
                        let to = e.v as usize;
                        prop_assert_eq!(search.path(&map, from, to).to_vec(), full_path(&map, from, to));
                        last = Some((from, to));
                    }
                }
                let open: Vec<Half> = map.u().collect();
                if open.is_empty() {
                    break;
                }
                augment(&mut map, open[step.0 as usize % open.len()], step);
            }
        }
    }
}
