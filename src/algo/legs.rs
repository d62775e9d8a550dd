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
//! cheaper than the search. When an augmentation did touch the leg's
//! vertices, most often it changed nothing the leg depends on (on a 20 × 20
//! lattice with l = 8, 470 of 735 such legs, six tenths of all the search
//! work): the memo keeps every augmentation it followed and replays those
//! since the leg was found over the leg's recorded distances. The leg
//! still holds when no distance changed (each new edge joins vertices at
//! most one apart, or lies beyond r), no vertex came nearer than r (a leaf
//! hung within r - 2 is recorded, and wanted it ends the leg), and no new
//! door of a path vertex leads one step nearer by a lower door than the
//! path's. The memo follows the map one augmentation at a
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
    /// The map followed and its edit count when last brought up to date,
    /// and then its number of vertices.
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
    /// Augmentation number i (of `count`) is `log[i - 1]`.
    log: Vec<Augmentation>,
    /// Per map vertex: its leg in `legs`, if one was found from it.
    from: Vec<u32>,
    legs: Vec<Leg>,
    /// Every leg's vertices (with their distances from its start) and path,
    /// one after the other in tables rather than lists a leg (their
    /// allocations were a tenth of a run). A leg found again is written
    /// over the old one where it fits, else at the end; the tables are
    /// copied without the dead entries when those are most of them.
    vertices: Vec<u32>,
    depths: Vec<u32>,
    paths: Vec<Half>,
    /// What of the vertex and path tables the legs use.
    live: (usize, usize),
    /// A replay's distances, per map vertex, marked by its stamp; the
    /// vertices it found nearer than r or in the rim since the leg was found.
    scratch: Vec<(u32, u32)>,
    stamp: u32,
    extras: Vec<(u32, u32)>,
    /// What the memo did (read by the tests).
    counts: Counts,
}

/// An augmentation as a replay reads it.
#[derive(Clone, Copy, Debug)]
enum Augmentation {
    /// Non-loop: `leaf` is new, hung on vertex `on`.
    Grew { on: u32, leaf: u32 },
    /// Loop: a new edge between these two doors.
    Joined(Half, Half),
}

/// What a look at a remembered leg's vertices says.
enum Check {
    Holds,
    /// Nothing wanted changed, but an augmentation touched the leg.
    Touched,
    Fails,
}

/// How often a remembered leg was given back, replayed and of those kept,
/// the tables compacted, every leg forgotten, and of those because the memo
/// was full.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Counts {
    hits: u64,
    replays: u64,
    kept: u64,
    compactions: u64,
    forgets: u64,
    full: u64,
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

/// The most vertices the legs may hold, per vertex of S plus room for
/// small maps, where a hub's leaves could each remember a leg over all the
/// others: past it every leg is forgotten and the memo starts again. With
/// the dead entries (8 bytes each, with its distance), the paths (no longer
/// than their legs' lists, at 8 bytes a step), the legs, the per-vertex
/// tables and the log (20 bytes an augmentation), the memo then stays under
/// about 600 bytes a vertex of S, and one leg more. Small in the tests, so
/// that they reach it.
const ROOM_PER_VERTEX: usize = if cfg!(test) { 1 } else { 16 };
const ROOM: usize = if cfg!(test) { 16 } else { 1 << 16 };

/// The most vertices the legs may hold on a map of `n` vertices.
fn room(n: usize) -> usize {
    ROOM_PER_VERTEX * n + ROOM
}

/// Dead entries the tables may hold beyond the live ones before they are
/// compacted (none in the tests, so that they compact often).
const SLACK: usize = if cfg!(test) { 0 } else { 1024 };

/// Whether tables of `len` entries, `live` of them used, are compacted:
/// once dead entries outnumber live ones, so that the tables stay small
/// enough to be read from cache (letting them grow to the memo's limit made
/// a 20 x 20 run slower for all its savings). In the tests, at the first
/// dead entry.
fn sparse(len: usize, live: usize) -> bool {
    let dead_per_live = if cfg!(test) { 0 } else { 1 };
    len > (1 + dead_per_live) * live + SLACK
}

/// A leg is replayed over at most this many augmentations per vertex it
/// records (and a few more): a replay reads each in a few instructions,
/// the search it saves its vertices' doors at about a hundred each.
const REPLAY_PER_VERTEX: usize = 8;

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
            // No leg to keep yet: a leg found later was found after this.
            Some((i, _)) if i == identity && self.legs.is_empty() => {}
            Some((i, before)) if i == identity && before + 2 == edits => {
                self.size(n);
                self.count += 1;
                if self.count == u32::MAX {
                    self.forget();
                    self.count = 0;
                    self.log.clear();
                    self.joined.fill(0);
                    self.grown.fill(0);
                } else {
                    let (e, other) = map.last_edge();
                    if n == self.n + 1 {
                        self.grown[e.v as usize] = self.count;
                        self.log.push(Augmentation::Grew {
                            on: e.v,
                            leaf: other.v,
                        });
                    } else {
                        self.joined[e.v as usize] = self.count;
                        self.joined[other.v as usize] = self.count;
                        self.log.push(Augmentation::Joined(e, other));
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
        self.counts.forgets += 1;
        for leg in self.legs.drain(..) {
            self.from[leg.from as usize] = NONE;
        }
        self.vertices.clear();
        self.depths.clear();
        self.paths.clear();
        self.live = (0, 0);
    }

    /// [`Search::nearest`] from `from`, and the path there
    /// ([`Search::path`]): the leg remembered from `from` when it still
    /// holds, else a search, remembered.
    pub fn nearest<'a>(
        &'a mut self,
        search: &mut Search,
        map: &Map,
        from: usize,
        want: impl Fn(usize) -> bool,
    ) -> Option<(usize, &'a [Half])> {
        if want(from) {
            return Some((from, &[]));
        }
        self.sync(map);
        self.size(map.n());
        let slot = self.from[from] as usize;
        if let Some(&leg) = self.legs.get(slot) {
            let kept = match self.check(&leg, &want) {
                Check::Holds => Some(leg),
                // Where the replay left it: it may have compacted the tables.
                Check::Touched => self.replay(map, slot, &want),
                Check::Fails => None,
            };
            if let Some(leg) = kept {
                self.counts.hits += 1;
                return Some((leg.to as usize, &self.paths[leg.path()]));
            }
        }
        let to = search.nearest(map, from, &want)?;
        let leg = self.remember(search, map, from, to);
        Some((to, &self.paths[leg.path()]))
    }

    /// Whether `leg` is still the answer on the map the memo follows, as
    /// far as its vertices tell.
    fn check(&self, leg: &Leg, want: impl Fn(usize) -> bool) -> Check {
        let (made, joined, grown) = (leg.made, &self.joined, &self.grown);
        let all = &self.vertices[leg.vertices()];
        let (deep, rest) = all.split_at(leg.deep as usize);
        let (shell, rim) = rest.split_at(leg.shell as usize);
        if !want(leg.to as usize) {
            return Check::Fails;
        }
        let mut touched = false;
        for &v in deep {
            let v = v as usize;
            if want(v) {
                return Check::Fails;
            }
            touched |= joined[v] > made || grown[v] > made;
        }
        for &v in shell {
            let v = v as usize;
            if want(v) {
                return Check::Fails;
            }
            touched |= joined[v] > made;
        }
        if rim.iter().any(|&v| want(v as usize)) {
            return Check::Fails;
        }
        if touched {
            Check::Touched
        } else {
            Check::Holds
        }
    }

    /// Whether the leg in `slot`, touched by augmentations since it was
    /// found, still holds: they are replayed over its distances (see the
    /// module's comment). If it holds, it is made as if found now, and
    /// returned as it then lies in the tables.
    fn replay(&mut self, map: &Map, slot: usize, want: impl Fn(usize) -> bool) -> Option<Leg> {
        let leg = self.legs[slot];
        let since = leg.made as usize..self.count as usize;
        if since.len() > REPLAY_PER_VERTEX * (leg.len() + 8) {
            return None;
        }
        self.counts.replays += 1;
        if self.scratch.len() < map.n() {
            self.scratch.resize(map.n(), (0, 0));
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.scratch.fill((0, 0));
            self.stamp = 1;
        }
        let (r, to, stamp) = (leg.steps, leg.to, self.stamp);
        let Legs {
            scratch,
            extras,
            log,
            vertices,
            depths,
            paths,
            ..
        } = self;
        for i in leg.vertices() {
            scratch[vertices[i] as usize] = (stamp, depths[i]);
        }
        scratch[to as usize] = (stamp, r);
        let path = &paths[leg.path()];
        extras.clear();
        for &augmentation in &log[since] {
            let dist = |v: u32| {
                Some(scratch[v as usize])
                    .filter(|s| s.0 == stamp)
                    .map(|s| s.1)
            };
            match augmentation {
                Augmentation::Grew { on, leaf } => {
                    if let Some(d) = dist(on)
                        && d + 1 < r
                    {
                        scratch[leaf as usize] = (stamp, d + 1);
                        extras.push((leaf, d + 1));
                    }
                }
                Augmentation::Joined(a, b) => match (dist(a.v), dist(b.v)) {
                    (None, None) => {}
                    (Some(d), None) | (None, Some(d)) if d + 2 <= r => return None,
                    (Some(d), None) | (None, Some(d)) => {
                        // From r - 1, the other end comes to r: in the rim
                        // if numbered below `to`.
                        let far = if dist(a.v).is_some() { b.v } else { a.v };
                        if d + 1 == r && far < to {
                            scratch[far as usize] = (stamp, r);
                            extras.push((far, r));
                        }
                    }
                    (Some(da), Some(db)) => {
                        if da.abs_diff(db) > 1
                            || (db + 1 == da && lowers(map, path, a))
                            || (da + 1 == db && lowers(map, path, b))
                        {
                            return None;
                        }
                    }
                },
            }
        }
        if extras.iter().any(|&(v, _)| want(v as usize)) {
            return None;
        }
        let kept = if self.extras.is_empty() {
            self.legs[slot].made = self.count;
            Some(self.legs[slot])
        } else {
            self.rewrite(slot)
        };
        self.counts.kept += kept.is_some() as u64;
        kept
    }

    /// Writes the leg in `slot` again at the end of the tables with the
    /// replay's extra vertices, as if found now; `None` if the memo is full.
    fn rewrite(&mut self, slot: usize) -> Option<Leg> {
        if self.live.0 + self.extras.len() > room(self.n) {
            return None;
        }
        if sparse(self.vertices.len(), self.live.0) {
            self.compact();
        }
        let old = self.legs[slot];
        let r = old.steps;
        // 0 within r - 2, 1 at r - 1, 2 at r.
        let group = |d: u32| (d + 1 >= r) as usize + (d >= r) as usize;
        let ends = [
            old.at,
            old.at + old.deep,
            old.at + old.deep + old.shell,
            old.at + old.len() as u32,
        ];
        let at = self.vertices.len();
        let mut sizes = [0u32; 3];
        for (g, size) in sizes.iter_mut().enumerate() {
            let before = self.vertices.len();
            let was = ends[g] as usize..ends[g + 1] as usize;
            self.vertices.extend_from_within(was.clone());
            self.depths.extend_from_within(was);
            for i in 0..self.extras.len() {
                let (v, d) = self.extras[i];
                if group(d) == g {
                    self.vertices.push(v);
                    self.depths.push(d);
                }
            }
            *size = (self.vertices.len() - before) as u32;
        }
        self.live.0 += self.extras.len();
        self.legs[slot] = Leg {
            made: self.count,
            at: at as u32,
            deep: sizes[0],
            shell: sizes[1],
            rim: sizes[2],
            ..old
        };
        Some(self.legs[slot])
    }

    /// Writes down the leg the last search found from `from` to `to`.
    fn remember(&mut self, search: &mut Search, map: &Map, from: usize, to: usize) -> Leg {
        if self.live.0 > room(map.n()) {
            self.counts.full += 1;
            self.forget();
        } else if sparse(self.vertices.len(), self.live.0) {
            self.compact();
        }
        // The leg from `from` is replaced: its entries are dead from here.
        let old = self.legs.get(self.from[from] as usize).copied();
        if let Some(old) = old {
            self.live.0 -= old.len();
            self.live.1 -= old.steps as usize;
        }
        let r = search.depth(to).expect("the search reached its answer");
        let at = self.vertices.len();
        let (mut deep, mut shell) = (0, 0);
        for (v, d) in search.discovered() {
            if d > r || (d == r && v >= to) {
                continue;
            }
            self.vertices.push(v as u32);
            self.depths.push(d);
            if d + 1 < r {
                deep += 1;
            } else if d + 1 == r {
                shell += 1;
            }
        }
        let path_at = self.paths.len();
        self.paths.extend_from_slice(search.path(map, from, to));
        let mut leg = Leg {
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
        // Written over the old leg where it fits: a leg is most often
        // found again no longer, and the tables then compact less often.
        if let Some(old) = old {
            if leg.len() <= old.len() {
                self.vertices.copy_within(at.., old.at as usize);
                self.depths.copy_within(at.., old.at as usize);
                self.vertices.truncate(at);
                self.depths.truncate(at);
                leg.at = old.at;
            }
            if leg.steps <= old.steps {
                self.paths.copy_within(path_at.., old.path as usize);
                self.paths.truncate(path_at);
                leg.path = old.path;
            }
        }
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

    /// The tables without what no leg uses any more, each as large as it
    /// was: fresh ones would grow again by copies.
    fn compact(&mut self) {
        self.counts.compactions += 1;
        let mut vertices = Vec::with_capacity(self.vertices.capacity());
        let mut depths = Vec::with_capacity(self.depths.capacity());
        let mut paths = Vec::with_capacity(self.paths.capacity());
        for leg in &mut self.legs {
            let at = vertices.len() as u32;
            vertices.extend_from_slice(&self.vertices[leg.vertices()]);
            depths.extend_from_slice(&self.depths[leg.vertices()]);
            leg.at = at;
            let path = paths.len() as u32;
            paths.extend_from_slice(&self.paths[leg.path()]);
            leg.path = path;
        }
        self.vertices = vertices;
        self.depths = depths;
        self.paths = paths;
    }
}

/// Whether a new door `h` would give the path's vertex `h.v` a lower door
/// one step nearer the path's start than the one the path leaves by
/// (MODEL.md §5 reads the path back from its end, by lowest doors).
fn lowers(map: &Map, path: &[Half], h: Half) -> bool {
    path.iter().any(|&step| {
        let arrival = map.target(step).expect("path steps are explored");
        arrival.v == h.v && h.door < arrival.door
    })
}

#[cfg(test)]
mod tests {
    use super::super::search::testing::{augment, grow};
    use super::*;
    use proptest::prelude::*;
    use rand_chacha::ChaCha8Rng;
    use rand_core::{RngCore, SeedableRng};

    /// One history: a map grown from `start`, then for each step one
    /// augmentation (now and then two at once, which the memo cannot follow:
    /// it must forget), after which some vertices (all, or one in 2, 3 or 4,
    /// so that legs wait through several augmentations before they are
    /// replayed) ask for their nearest wanted vertex, and the memo must
    /// answer as a fresh search does, path and all. Few wanted vertices,
    /// changing slowly, so that legs are reused. Returns what the memo did.
    fn history(
        start: &[(u8, u8, u8)],
        steps: &[((u8, u8, u8), u8, u8)],
        (mut a, b): (u64, u64),
    ) -> Result<Counts, TestCaseError> {
        let mut map = grow(start);
        let mut legs = Legs::new();
        let (mut memo, mut fresh) = (Search::new(), Search::new());
        for &(step, flip, ask) in steps {
            a ^= 1 << (flip % 64);
            for _ in 0..1 + (flip >> 6 == 3) as usize {
                let open: Vec<Half> = map.u().collect();
                let Some(&e) = open.get(step.0 as usize % open.len().max(1)) else {
                    break;
                };
                augment(&mut map, e, step);
            }
            legs.sync(&map);
            let wanted = |v: usize| a >> (v % 64) & 1 == 1 && b >> (v / 3 % 64) & 1 == 1;
            let every = 1 + (ask >> 6) as usize;
            for from in (0..map.n()).filter(|v| (v + ask as usize).is_multiple_of(every)) {
                let expected = fresh
                    .nearest(&map, from, wanted)
                    .map(|to| (to, fresh.path(&map, from, to).to_vec()));
                let got = legs
                    .nearest(&mut memo, &map, from, wanted)
                    .map(|(to, path)| (to, path.to_vec()));
                prop_assert_eq!(got, expected);
            }
        }
        Ok(legs.counts)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]
        #[test]
        fn answers_as_a_fresh_search(
            start in prop::collection::vec(any::<(u8, u8, u8)>(), 0..12),
            steps in prop::collection::vec((any::<(u8, u8, u8)>(), any::<u8>(), any::<u8>()), 1..30),
            masks in any::<(u64, u64)>(),
        ) {
            history(&start, &steps, masks)?;
        }
    }

    /// The histories above reach every way the memo has of answering and
    /// of keeping its tables: a proptest whose legs were never given back,
    /// replayed and kept or not, compacted or forgotten, could not fail where
    /// those go wrong.
    #[test]
    fn histories_give_legs_back_compact_and_forget() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        let mut byte = || rng.next_u32() as u8;
        let mut total = Counts::default();
        for _ in 0..200 {
            let start: Vec<_> = (0..8).map(|_| (byte(), byte(), byte())).collect();
            let steps: Vec<_> = (0..40)
                .map(|_| ((byte(), byte(), byte()), byte(), byte()))
                .collect();
            let masks = (u64::MAX, u64::from(byte()) << 8 | 0x3f);
            let counts = history(&start, &steps, masks).expect("the memo answers as a search");
            total.hits += counts.hits;
            total.replays += counts.replays;
            total.kept += counts.kept;
            total.compactions += counts.compactions;
            // Less the first, when the memo meets its map.
            total.forgets += counts.forgets - 1;
            total.full += counts.full;
        }
        assert!(
            total.hits > total.kept
                && total.kept > 0
                && total.replays > total.kept
                && total.compactions > 0
                && total.forgets > total.full
                && total.full > 0,
            "{total:?}"
        );
    }

    /// A vertex as near as the leg's end and numbered lower comes first in
    /// the order of §5 once it is wanted: from v0, with v1 and v2 both one
    /// door away, the leg to v2 ends when v1 is wanted too.
    #[test]
    fn a_nearer_vertex_in_the_order_that_becomes_wanted_ends_the_leg() {
        let mut map = Map::new(2);
        let u = map.add_vertex(Half::new(0, 0), 1);
        let t = map.add_vertex(Half::new(0, 1), 1);
        let (mut legs, mut search) = (Legs::new(), Search::new());
        let to = |legs: &mut Legs, search: &mut Search, wanted: &dyn Fn(usize) -> bool| {
            legs.nearest(search, &map, 0, wanted).map(|(to, _)| to)
        };
        assert_eq!(to(&mut legs, &mut search, &|v| v == t), Some(t));
        assert_eq!(to(&mut legs, &mut search, &|v| v == t), Some(t));
        assert_eq!(legs.counts.hits, 1);
        assert_eq!(to(&mut legs, &mut search, &|v| v == t || v == u), Some(u));
    }

    /// On a path a - b - c - d with d wanted, a new vertex beyond d leaves
    /// the leg from a alone, and a new edge at b ends it.
    #[test]
    fn a_leg_is_reused_until_an_augmentation_changes_it() {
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
        assert_eq!(legs.counts.hits, 0);
        map.add_vertex(Half::new(d, 1), 1);
        assert_eq!(ask(&mut legs, &mut search, &map), Some((d, 3)));
        assert_eq!(
            legs.counts.hits, 1,
            "an augmentation beyond the leg's end keeps it"
        );
        map.join(Half::new(b, 2), Half::new(d, 2));
        assert_eq!(ask(&mut legs, &mut search, &map), Some((d, 2)));
        assert_eq!(
            legs.counts.hits, 1,
            "an augmentation within the leg ends it"
        );
    }

    /// From v0, p and q one door away and t beyond p, t wanted: an edge
    /// between p and q (both at 1) changes no distance and keeps the leg; a
    /// leaf hung on v0 is recorded at 1, and once wanted it is the answer.
    #[test]
    fn a_replayed_leg_is_kept_by_what_changes_no_distance() {
        let mut map = Map::new(3);
        let p = map.add_vertex(Half::new(0, 0), 3);
        let q = map.add_vertex(Half::new(0, 1), 3);
        let t = map.add_vertex(Half::new(p, 1), 1);
        let (mut legs, mut search) = (Legs::new(), Search::new());
        let ask =
            |legs: &mut Legs, search: &mut Search, map: &Map, wanted: &dyn Fn(usize) -> bool| {
                legs.nearest(search, map, 0, wanted)
                    .map(|(to, path)| (to, path.to_vec()))
            };
        let to_t = ask(&mut legs, &mut search, &map, &|v| v == t);
        assert_eq!(
            to_t.as_ref().map(|(to, path)| (*to, path.len())),
            Some((t, 2))
        );
        map.join(Half::new(p, 2), Half::new(q, 1));
        assert_eq!(ask(&mut legs, &mut search, &map, &|v| v == t), to_t);
        assert_eq!((legs.counts.replays, legs.counts.kept), (1, 1));
        let z = map.add_vertex(Half::new(0, 2), 1);
        assert_eq!(ask(&mut legs, &mut search, &map, &|v| v == t), to_t);
        assert_eq!((legs.counts.replays, legs.counts.kept), (2, 2));
        let to_z = ask(&mut legs, &mut search, &map, &|v| v == t || v == z);
        assert_eq!(to_z.map(|(to, _)| to), Some(z));
        assert_eq!(legs.counts.hits, 2, "the leaf, recorded, ends the leg");
    }
}
