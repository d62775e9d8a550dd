//! The legs of candidate tours, remembered from one tour to the next.
//!
//! A string search tours the candidates off the string after most
//! explorations: on a 20 × 20 lattice with l = 8, three quarters of its
//! nearest-candidate searches are legs of tours that find nothing. Two
//! tours in a row walk mostly the same legs, since S grows where the robot
//! explores, away from most candidates.
//!
//! A leg from y is the nearest wanted vertex t, r crossings away, and the
//! MODEL.md §5 path there, both read off the vertices within r of y. An
//! augmentation changes the doors of the vertices it joins and no others,
//! so a remembered leg still holds when, since it was found:
//! - no loop augmentation joined a vertex nearer than r to y. A shorter
//!   way to a vertex within r of y would leave the old S at a vertex
//!   nearer than r, and so would a way in for a vertex that was farther.
//!   The path is read off the doors of the vertices nearer than r, and at
//!   t, where it takes the lowest door to a vertex at r - 1: a new door of
//!   t leads to the other vertex joined, not one of those;
//! - no non-loop augmentation hung a new vertex on one within r - 2. A new
//!   leaf is no shortcut, and one hung at r - 1 lies at r with a higher
//!   number than t: after t in the order of §5;
//! - `want` holds at t and at no vertex before it in the order of §5 (fewer
//!   crossings, then lower vertex).
//!
//! The check reads those vertices, not their doors, which is several times
//! cheaper than the search. The memo follows the map one augmentation at a
//! time, as [`super::tree::Tree`] does: more edits at once and it forgets
//! every leg, slower but never wrong. A proptest holds its answers equal to
//! a fresh search's. `movable-epsilon` and `marker` do not use it: their
//! legs are a few vertices long, and remembering them cost more than it
//! saved (callgrind, 20 × 20 lattice: +6 % instructions for movable-epsilon).

use super::map::Map;
use super::search::Search;
use crate::event::Half;

/// No leg remembered from a vertex.
const NONE: u32 = u32::MAX;

#[derive(Debug, Default)]
pub struct Legs {
    /// The map followed, its edit count and |S| when last brought up to date.
    edition: Option<(u64, u64)>,
    n: usize,
    /// Augmentations followed while a leg was kept, and per map vertex the
    /// number of the last loop augmentation that joined it and of the last
    /// non-loop one that gave it a new neighbour. 32 bits, as everything
    /// here: the memo is read between the map's own tables, and its size
    /// is what it costs in cache.
    count: u32,
    joined: Vec<u32>,
    grown: Vec<u32>,
    /// Per map vertex: its leg in `legs`, if one was found from it.
    from: Vec<u32>,
    legs: Vec<Leg>,
    /// Every leg's vertices and path, one after the other in two tables
    /// rather than four lists a leg (their allocations were a tenth of a
    /// run). A leg found again is written at the end; the tables are
    /// copied without the dead ones when those are most of them.
    vertices: Vec<u32>,
    paths: Vec<Half>,
    /// What of the two tables the legs use.
    live: (usize, usize),
    /// Answers given from a remembered leg (for the tests).
    hits: u64,
}

#[derive(Clone, Copy, Debug)]
struct Leg {
    /// Found after this many augmentations followed (`count`).
    made: u32,
    from: u32,
    to: u32,
    /// The vertices before `to`, r crossings away, from `vertices[at..]`:
    /// `deep` of them within r - 2, then `shell` at r - 1, then `rim` at r
    /// with a lower number.
    at: u32,
    deep: u32,
    shell: u32,
    rim: u32,
    /// The path, `paths[path..path + steps]`.
    path: u32,
    steps: u32,
}

impl Leg {
    fn len(&self) -> usize {
        (self.deep + self.shell + self.rim) as usize
    }

    fn vertices(&self) -> std::ops::Range<usize> {
        self.at as usize..self.at as usize + self.len()
    }

    fn path(&self) -> std::ops::Range<usize> {
        self.path as usize..(self.path + self.steps) as usize
    }
}

/// The most the memo keeps, in vertices, per vertex of S (plus room for
/// small maps): with the dead entries, at most about 128 bytes a vertex,
/// where a hub's leaves could each remember a leg over all the others.
/// Past it every leg is forgotten and the memo starts again.
const ROOM_PER_VERTEX: usize = 16;
const ROOM: usize = 1 << 16;

/// Dead entries the tables may hold beyond the live ones before they are
/// compacted (few in the tests, so that they compact often).
const SLACK: usize = if cfg!(test) { 8 } else { 1024 };

impl Legs {
    pub fn new() -> Legs {
        Legs::default()
    }

    /// Brings the memo to `map`: since the last call S may have changed by
    /// one augmentation; anything more and every leg is forgotten.
    #[inline]
    pub fn sync(&mut self, map: &Map) {
        if self.edition != Some(map.edition()) {
            self.catch_up(map);
        }
    }

    fn catch_up(&mut self, map: &Map) {
        let (identity, edits) = map.edition();
        let n = map.n();
        match self.edition {
            Some((i, before)) if i == identity && before == edits => {}
            // No leg to keep yet: a leg found later was found after this.
            Some((i, _)) if i == identity && self.legs.is_empty() => {}
            Some((i, before)) if i == identity && before + 2 == edits => {
                self.size(n);
                self.count += 1;
                if self.count == u32::MAX {
                    self.forget();
                    self.count = 0;
                    self.joined.fill(0);
                    self.grown.fill(0);
                } else {
                    let (x, y) = map.last_augmentation();
                    if n == self.n + 1 {
                        self.grown[x] = self.count;
                    } else {
                        self.joined[x] = self.count;
                        self.joined[y] = self.count;
                    }
                }
            }
            _ => self.forget(),
        }
        self.edition = Some((identity, edits));
        self.n = n;
    }

    /// Room in the per-vertex tables for `n` vertices.
    #[inline]
    fn size(&mut self, n: usize) {
        if self.from.len() < n {
            self.joined.resize(n, 0);
            self.grown.resize(n, 0);
            self.from.resize(n, NONE);
        }
    }

    /// Forgets every leg, in time of their number, not of S.
    fn forget(&mut self) {
        for leg in self.legs.drain(..) {
            self.from[leg.from as usize] = NONE;
        }
        self.vertices.clear();
        self.paths.clear();
        self.live = (0, 0);
    }

    /// [`Search::nearest`] from `from`, and the path there
    /// ([`Search::path`]): the leg remembered from `from` when it still
    /// holds, else a search, remembered.
    pub fn nearest<'a>(
        &'a mut self,
        search: &'a mut Search,
        map: &Map,
        from: usize,
        want: impl Fn(usize) -> bool,
    ) -> Option<(usize, &'a [Half])> {
        if want(from) {
            return Some((from, &[]));
        }
        self.sync(map);
        self.size(map.n());
        if let Some(&leg) = self.legs.get(self.from[from] as usize)
            && self.holds(&leg, &want)
        {
            self.hits += 1;
            return Some((leg.to as usize, &self.paths[leg.path()]));
        }
        let to = search.nearest(map, from, &want)?;
        let leg = self.remember(search, map, from, to);
        Some((to, &self.paths[leg.path()]))
    }

    /// Whether `leg` is still the answer on the map the memo follows.
    fn holds(&self, leg: &Leg, want: impl Fn(usize) -> bool) -> bool {
        let (made, (joined, grown)) = (leg.made, (&self.joined, &self.grown));
        let all = &self.vertices[leg.vertices()];
        let (deep, rest) = all.split_at(leg.deep as usize);
        let (shell, rim) = rest.split_at(leg.shell as usize);
        want(leg.to as usize)
            && deep.iter().all(|&v| {
                let v = v as usize;
                joined[v] <= made && grown[v] <= made && !want(v)
            })
            && shell
                .iter()
                .all(|&v| joined[v as usize] <= made && !want(v as usize))
            && rim.iter().all(|&v| !want(v as usize))
    }

    /// Writes down the leg the last search found from `from` to `to`.
    fn remember(&mut self, search: &mut Search, map: &Map, from: usize, to: usize) -> Leg {
        if let Some(old) = self.legs.get(self.from[from] as usize) {
            self.live.0 -= old.len();
            self.live.1 -= old.steps as usize;
        }
        // Compacted once dead entries outnumber live ones, so that the
        // tables stay small enough to be read from cache (letting them grow
        // to the limit below made a 20 x 20 run slower for all its savings).
        if self.live.0 > ROOM_PER_VERTEX * map.n() + ROOM {
            self.forget();
        } else if self.vertices.len() > 2 * self.live.0 + SLACK {
            self.compact();
        }
        let r = search.depth(to).expect("the search reached its answer");
        let at = self.vertices.len();
        let (mut deep, mut shell) = (0, 0);
        for (v, d) in search.discovered() {
            if d > r || (d == r && v >= to) {
                continue;
            }
            self.vertices.push(v as u32);
            if d + 1 < r {
                deep += 1;
            } else if d + 1 == r {
                shell += 1;
            }
        }
        let path_at = self.paths.len();
        self.paths.extend_from_slice(search.path(map, from, to));
        let leg = Leg {
            made: self.count,
            from: from as u32,
            to: to as u32,
            at: at as u32,
            deep,
            shell,
            rim: (self.vertices.len() - at) as u32 - deep - shell,
            path: path_at as u32,
            steps: (self.paths.len() - path_at) as u32,
        };
        self.live.0 += leg.len();
        self.live.1 += leg.steps as usize;
        match self.legs.get_mut(self.from[from] as usize) {
            Some(slot) => *slot = leg,
            None => {
                self.from[from] = self.legs.len() as u32;
                self.legs.push(leg);
            }
        }
        leg
    }

    /// The two tables without what no leg uses any more.
    fn compact(&mut self) {
        let mut vertices = Vec::with_capacity(self.live.0);
        let mut paths = Vec::with_capacity(self.live.1);
        for leg in &mut self.legs {
            let at = vertices.len() as u32;
            vertices.extend_from_slice(&self.vertices[leg.vertices()]);
            leg.at = at;
            let path = paths.len() as u32;
            paths.extend_from_slice(&self.paths[leg.path()]);
            leg.path = path;
        }
        self.vertices = vertices;
        self.paths = paths;
    }
}

#[cfg(test)]
mod tests {
    use super::super::search::testing::{augment, grow};
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]
        /// After each augmentation, every vertex asks for its nearest wanted
        /// vertex: the memo answers as a fresh search does, path and all.
        /// Few wanted vertices, changing slowly, so that legs are reused.
        #[test]
        fn answers_as_a_fresh_search(
            start in prop::collection::vec(any::<(u8, u8, u8)>(), 0..12),
            steps in prop::collection::vec((any::<(u8, u8, u8)>(), any::<u8>()), 1..30),
            masks in any::<(u64, u64)>(),
        ) {
            let mut map = grow(&start);
            let mut legs = Legs::new();
            let (mut memo, mut fresh) = (Search::new(), Search::new());
            let (mut a, b) = masks;
            for (step, flip) in steps {
                a ^= 1 << (flip % 64);
                // Now and then two augmentations at once, which the memo
                // cannot follow: it must forget.
                for _ in 0..1 + (flip >> 6 == 3) as usize {
                    let open: Vec<Half> = map.u().collect();
                    let Some(&e) = open.get(step.0 as usize % open.len().max(1)) else {
                        break;
                    };
                    augment(&mut map, e, step);
                }
                legs.sync(&map);
                let wanted = |v: usize| a >> (v % 64) & 1 == 1 && b >> (v / 3 % 64) & 1 == 1;
                for from in 0..map.n() {
                    let expected = fresh.nearest(&map, from, wanted).map(|to| (to, fresh.path(&map, from, to).to_vec()));
                    let got = legs.nearest(&mut memo, &map, from, wanted).map(|(to, path)| (to, path.to_vec()));
                    prop_assert_eq!(got, expected);
                }
            }
        }
    }

    /// The proptest above can fail only where legs are reused: on a path
    /// a - b - c - d with d wanted, a new vertex beyond d leaves the leg
    /// from a alone, and a new edge at b ends it.
    #[test]
    fn a_leg_is_reused_until_an_augmentation_touches_it() {
        let mut map = Map::new(2);
        let b = map.add_vertex(Half::new(0, 0), 3);
        let c = map.add_vertex(Half::new(b, 1), 2);
        let d = map.add_vertex(Half::new(c, 1), 3);
        let (mut legs, mut search) = (Legs::new(), Search::new());
        let wanted = |v: usize| v == d;
        let ask = |legs: &mut Legs, search: &mut Search, map: &Map| {
            legs.nearest(search, map, 0, wanted)
                .map(|(to, path)| (to, path.len()))
        };
        assert_eq!(ask(&mut legs, &mut search, &map), Some((d, 3)));
        assert_eq!(legs.hits, 0);
        map.add_vertex(Half::new(d, 1), 1);
        assert_eq!(ask(&mut legs, &mut search, &map), Some((d, 3)));
        assert_eq!(
            legs.hits, 1,
            "an augmentation beyond the leg's end keeps it"
        );
        map.join(Half::new(b, 2), Half::new(d, 2));
        assert_eq!(ask(&mut legs, &mut search, &map), Some((d, 2)));
        assert_eq!(legs.hits, 1, "an augmentation within the leg ends it");
    }
}
