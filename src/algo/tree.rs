//! The search tree rooted at v0 that the ε-string robots test their
//! hypotheses along, kept from one exploration to the next. (The string
//! searches keep one rooted where their way back after a tour begins:
//! [`Tree::path`].)
//!
//! A robot that walks home to v0 reads every test path off this tree, and
//! [`super::search::Search`] would grow it afresh after every augmentation:
//! O(|S|) each time, most of an ε run's planning. But an augmentation only
//! changes the doors of the two vertices it joins, and a breadth-first search
//! reads a vertex's doors only when it takes that vertex off the queue. So
//! everything the search did before it first took either vertex is the same
//! on the new S: the tree goes back to that point and grows on from there,
//! through the same order rules (MODEL.md §5: vertices in queue order,
//! doors in increasing order, a vertex's parent the first to discover it).
//! The robot explores where S ends, far from v0, so little is redone.
//!
//! The tree learns what changed from the map, which records the two
//! vertices its last augmentation joined. Anything else (another map, more
//! edits than one augmentation makes) and the tree starts again from its
//! root: slower, never wrong. A proptest holds it equal to a fresh search after
//! random augmentations.

use super::map::Map;
use super::nav::{Plan, Pose};
use super::search::{Marks, Search, breadth_first, climb, read_path};
use crate::body::{Halt, Robot};
use crate::event::{Half, Intent};

/// Not reached (a queue position no vertex has).
const UNREACHED: u32 = u32::MAX;

#[derive(Debug, Default)]
pub struct Tree {
    /// The vertex the search starts from: v0 unless [`Tree::path`] moved it.
    root: usize,
    /// Per map vertex: its depth, the door to its parent, and its place in
    /// the queue (`UNREACHED`: not discovered yet).
    nodes: Vec<Node>,
    /// Map vertices in discovery order (breadth-first order).
    queue: Vec<u32>,
    /// `begun[i]`: how many vertices were discovered when the search
    /// started reading the doors of `queue[i]`.
    begun: Vec<u32>,
    /// The queue position whose doors are read next, and the next door.
    next: usize,
    door: usize,
    /// The edition of S this tree was grown on.
    edition: Option<(u64, u64)>,
    /// The last path read off the tree (kept to reuse its buffer).
    path: Vec<Half>,
}

#[derive(Clone, Copy, Debug)]
struct Node {
    dist: u32,
    up: u32,
    pos: u32,
}

/// The tree's nodes, with the log of where each vertex's doors were begun
/// that an augmentation undoes the search back to.
struct Logged<'a> {
    nodes: &'a mut [Node],
    begun: &'a mut Vec<u32>,
}

impl Marks for Logged<'_> {
    #[inline]
    fn dist(&self, v: usize) -> u32 {
        self.nodes[v].dist
    }

    #[inline]
    fn discover(&mut self, v: usize, dist: u32, up: u32, pos: u32) -> bool {
        let node = &mut self.nodes[v];
        if node.pos != UNREACHED {
            return false;
        }
        *node = Node { dist, up, pos };
        true
    }

    #[inline]
    fn begin(&mut self, queue_len: usize) {
        self.begun.push(queue_len as u32);
    }
}

/// The depth of `v`, if reached.
fn depth(nodes: &[Node], v: usize) -> Option<u32> {
    nodes.get(v).filter(|n| n.pos != UNREACHED).map(|n| n.dist)
}

const BLANK: Node = Node {
    dist: 0,
    up: 0,
    pos: UNREACHED,
};

impl Tree {
    pub fn new() -> Tree {
        Tree::default()
    }

    /// Brings the tree to `map`: since the last call, S may have changed by
    /// one augmentation (or not at all).
    pub fn sync(&mut self, map: &Map) {
        let (identity, edits) = map.edition();
        let changed = match self.edition {
            Some((i, before)) if i == identity && before == edits => Some(None),
            Some((i, before)) if i == identity && before + 2 == edits => {
                Some(Some(map.last_augmentation()))
            }
            _ => None,
        };
        if self.nodes.len() < map.n() {
            self.nodes.resize(map.n(), BLANK);
        }
        match changed {
            Some(None) => {}
            Some(Some((x, y))) => self.redo_from(x, y),
            None => self.restart(),
        }
        self.edition = Some((identity, edits));
    }

    /// Whether the tree was ever brought to a map: until then there is
    /// nothing to keep up to date.
    pub fn rooted(&self) -> bool {
        self.edition.is_some()
    }

    /// The search from the root with nothing done yet.
    fn restart(&mut self) {
        // Only the vertices in the queue were reached: a restart costs what
        // the search had done, not |S| (the string searches move the root
        // often).
        for &v in &self.queue {
            self.nodes[v as usize] = BLANK;
        }
        self.queue.clear();
        self.begun.clear();
        self.queue.push(self.root as u32);
        self.nodes[self.root] = Node {
            dist: 0,
            up: 0,
            pos: 0,
        };
        (self.next, self.door) = (0, 0);
    }

    /// Undoes the search from the first time it read the doors of x or y.
    fn redo_from(&mut self, x: usize, y: usize) {
        let read = |v: usize| {
            let pos = self.nodes[v].pos;
            (pos != UNREACHED && (pos as usize) < self.begun.len()).then_some(pos as usize)
        };
        let Some(i) = [read(x), read(y)].into_iter().flatten().min() else {
            return;
        };
        let kept = self.begun[i] as usize;
        for &v in &self.queue[kept..] {
            self.nodes[v as usize].pos = UNREACHED;
        }
        self.queue.truncate(kept);
        self.begun.truncate(i);
        (self.next, self.door) = (i, 0);
    }

    /// Grows the tree, calling `stop(w, depth)` on each vertex discovered
    /// now, in discovery order; true ends the growth there (it resumes there
    /// next time). Vertices reached before are not announced again.
    pub fn grow(&mut self, map: &Map, mut stop: impl FnMut(usize, u32) -> bool) {
        let mut marks = Logged {
            nodes: &mut self.nodes,
            begun: &mut self.begun,
        };
        let mut at = (self.next, self.door);
        breadth_first(map, &mut marks, &mut self.queue, &mut at, &mut stop);
        (self.next, self.door) = at;
    }

    /// GREEDY's next edge from the root (MODEL.md §5: the closest vertex
    /// with a door in U, ties to the lowest map vertex, then its lowest open
    /// door), as a search from the root would find it, with the tree brought
    /// to `map` and grown only as far as that takes.
    pub fn nearest_open(&mut self, map: &Map) -> Option<Half> {
        self.sync(map);
        let mut best: Option<(u32, usize)> = None;
        let mut consider = |depth: u32, v: usize| {
            if best.is_none_or(|b| (depth, v) < b) {
                best = Some((depth, v));
            }
        };
        for &v in map.vertices_with_open().iter() {
            if let Some(depth) = self.depth(v as usize) {
                consider(depth, v as usize);
            }
        }
        // Discovery is in order of depth: once a vertex deeper than the
        // best is discovered, nothing nearer is left to find.
        let deepest = self.queue.last().map(|&v| self.nodes[v as usize].dist);
        if best.is_none_or(|(depth, _)| deepest <= Some(depth)) {
            self.grow(map, |w, depth| {
                if best.is_some_and(|(b, _)| depth > b) {
                    return true;
                }
                if map.has_open(w) && best.is_none_or(|b| (depth, w) < b) {
                    best = Some((depth, w));
                }
                false
            });
        }
        let (_, v) = best?;
        map.first_open(v).map(|d| Half::new(v, d))
    }

    /// The shortest S-path from `from` to `to` (MODEL.md §5, as
    /// [`super::search::Search::path`] gives it), read off the depths of
    /// the tree rooted at `from`: the tree grows until it reaches `to`, all
    /// nearer vertices with it. A tree rooted elsewhere starts again from
    /// `from`; one rooted there goes on from what it kept, so the next way
    /// from the same vertex costs only what S changed near it.
    pub fn path(&mut self, map: &Map, from: usize, to: usize) -> &[Half] {
        if self.root != from {
            self.root = from;
            self.edition = None;
        }
        self.sync(map);
        self.path.clear();
        if from == to {
            return &self.path;
        }
        if self.depth(to).is_none() {
            self.grow(map, |w, _| w == to);
        }
        let nodes = &self.nodes;
        read_path(map, from, to, |v| depth(nodes, v), &mut self.path);
        &self.path
    }

    /// The depth of `v`, if the tree has reached it.
    pub fn depth(&self, v: usize) -> Option<u32> {
        depth(&self.nodes, v)
    }

    /// The crossing one step up from `v` (reached, not the root) towards
    /// the root.
    pub fn up(&self, v: usize) -> Half {
        debug_assert!(v != self.root && self.depth(v).is_some());
        Half::new(v, self.nodes[v].up as usize)
    }

    /// Each crossing from `from` up to the root, with the half-edge it
    /// arrives by.
    // Inlined, so that the walk's closure keeps its state in registers: as a
    // call of its own, the ε robots' test paths took a tenth more
    // instructions (callgrind 20 × 20, fixed-epsilon+ 42.2 against 46.5 M).
    #[inline]
    pub fn up_from(&self, map: &Map, from: usize, each: impl FnMut(Half, Half)) {
        assert!(
            self.depth(from).is_some(),
            "path: the tree has not reached v{from}"
        );
        climb(map, from, self.root, |v| self.nodes[v].up, each);
    }
}

/// GREEDY planned from v0, where a loop leaves an ε robot, off this tree
/// (a search from v0 would pass most of S), and from elsewhere by a search
/// from where the robot stands.
impl Plan for Tree {
    fn closest(
        &mut self,
        search: &mut Search,
        map: &Map,
        from: usize,
        skip: &[Half],
    ) -> Option<Half> {
        if from == 0 && self.root == 0 && skip.is_empty() {
            self.nearest_open(map)
        } else {
            search.closest_open_but(map, from, skip)
        }
    }

    fn go_to(
        &mut self,
        search: &mut Search,
        robot: &mut Robot,
        map: &Map,
        pose: &mut Pose,
        to: usize,
    ) -> Result<(), Halt> {
        if pose.at != 0 || to == 0 {
            return search.go_to(robot, map, pose, to, Intent::Travel);
        }
        let path = self.path(map, 0, to);
        pose.walk(robot, map, path, Intent::Travel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::search::Search;
    use crate::algo::search::testing::{augment, full};
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]
        /// After each augmentation of a random map, the tree grown on (in
        /// random stretches) agrees with a fresh search from v0.
        #[test]
        fn agrees_with_a_fresh_search(steps in prop::collection::vec(any::<(u8, u8, u8)>(), 1..40), stops in prop::collection::vec(0usize..6, 40), roots in prop::collection::vec((0u8..4, any::<u8>(), 0u8..4), 40)) {
            let mut tree = Tree::new();
            let mut rooted = Tree::new();
            let mut root = 0;
            let mut map = Map::new(3);
            for (k, step) in steps.iter().enumerate() {
                let Some(e) = map.u().nth(step.0 as usize % map.u_len().max(1)) else {
                    break;
                };
                map.take(e);
                tree.sync(&map);
                // Part of the tree, as a robot that needs only some of it grows it.
                let mut left = stops[k];
                tree.grow(&map, |_, _| {
                    left = left.saturating_sub(1);
                    left == 0
                });
                augment(&mut map, e, *step);
                // Told of most augmentations, not all: told of none since the
                // last, it sees two at once and starts again.
                let (moves, pick, tells) = roots[k];
                if tells > 0 {
                    rooted.sync(&map);
                }
                // GREEDY's next edge from v0, read off the tree grown on.
                let mut from_v0 = Tree::new();
                from_v0.sync(&map);
                prop_assert_eq!(tree.nearest_open(&map), Search::new().closest_open_but(&map, 0, &[]));
                prop_assert_eq!(from_v0.nearest_open(&map), Search::new().closest_open_but(&map, 0, &[]));
                let mut whole = Tree::new();
                whole.sync(&map);
                whole.grow(&map, |_, _| false);
                tree.sync(&map);
                tree.grow(&map, |_, _| false);
                let want = full(&map, 0);
                for (v, want) in want.iter().enumerate() {
                    prop_assert_eq!(tree.depth(v), want.map(|w| w.0));
                    prop_assert_eq!(whole.depth(v), want.map(|w| w.0));
                    if v != 0 {
                        prop_assert_eq!(tree.nodes[v].up, want.unwrap().1);
                    }
                }
                prop_assert_eq!(&tree.queue, &whole.queue);
                for to in 1..map.n() {
                    let want = Search::new().path(&map, 0, to).to_vec();
                    prop_assert_eq!(tree.path(&map, 0, to), &want[..]);
                }
                // A tree rooted elsewhere, kept across augmentations and
                // moved now and then, gives the paths and depths of a fresh
                // search, grown far or not.
                if moves == 0 || root >= map.n() {
                    root = pick as usize % map.n();
                }
                let far = stops[k] % 3 == 0;
                let ends: Vec<usize> = if far { (0..map.n()).collect() } else { vec![pick as usize % map.n()] };
                for &to in &ends {
                    let want = Search::new().path(&map, root, to).to_vec();
                    prop_assert_eq!(rooted.path(&map, root, to), &want[..], "v{} to v{}", root, to);
                }
                if far {
                    for (v, want) in full(&map, root).iter().enumerate() {
                        prop_assert_eq!(rooted.depth(v), want.map(|w| w.0), "v{} from v{}", v, root);
                    }
                }
            }
        }
    }
}
