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
//! cheaper than the search, and only those with a door not yet explored
//! (in U, or taken): only they can be wanted (a tour's candidates have a
//! door in U), and only they can be joined or grown. Late in a run most of
//! S is explored, and the legs record a fraction of their vertices (20 ×
//! 20, l = 8: a string search's instructions 21.9 -> 17.7 M).
//!
//! When an augmentation did touch the leg's vertices, most often it
//! changed nothing the leg depends on (on a 20 × 20 lattice with l = 8,
//! 470 of 735 such legs, six tenths of all the search work): the memo
//! keeps every augmentation it followed and replays those since the leg
//! was found over the leg's recorded distances (module `replay`). The leg still
//! holds when no distance changed (each new edge joins vertices at most
//! one apart, or lies beyond r), no vertex came nearer than r (a leaf hung
//! within r - 2 is recorded, and wanted it ends the leg), and no new door
//! of a path vertex leads one step nearer by a lower door than the path's.
//!
//! The memo follows the map one augmentation at a time, as
//! [`super::tree::Tree`] does: more edits at once and it forgets
//! every leg, slower but never wrong. A proptest holds its answers equal to
//! a fresh search's. `movable-epsilon` and `marker` do not use it: their
//! legs are a few vertices long, and remembering them cost more than it
//! saved (callgrind, 20 × 20 lattice: +6 % instructions for movable-epsilon).

mod replay;

use super::map::Map;
use super::search::Search;
use crate::event::Half;
use replay::Augmentation;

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
    /// Per map vertex: its last two legs in `legs`, the newest first, if
    /// they were found from it. Two, as tours often alternate between two
    /// orders: on a 20 × 20 lattice with l = 8, 177 of the 494 searches for
    /// a leg whose end the tour had already visited found the leg before
    /// the last one again.
    from: Vec<[u32; 2]>,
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

/// What a look at a remembered leg's vertices says.
enum Check {
    Holds,
    /// Nothing wanted changed, but an augmentation touched the leg.
    Touched,
    Fails,
}

/// How often a remembered leg was given back (and by a vertex's older
/// leg), replayed and of those kept,
/// the tables compacted, every leg forgotten, and of those because the memo
/// was full.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Counts {
    hits: u64,
    /// Of the hits, those given back by the older of a vertex's two legs.
    older: u64,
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
    /// The vertices before `to`, r crossings away, with a door not yet
    /// explored when the leg was found (and the leaves a replay hung on
    /// them), from `vertices[at..]`: `deep` of them within r - 2, then
    /// `shell` at r - 1, then `rim` at r with a lower number.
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

/// The most entries the legs may hold (their vertices and their paths'
/// steps), per vertex of S plus room for small maps, where a hub's leaves
/// could each remember a leg over all the others: past it every leg is
/// forgotten and the memo starts again. With the dead entries (8 bytes a
/// vertex, with its distance, and 8 a step), the legs, the per-vertex
/// tables and the log (20 bytes an augmentation), the memo then stays under
/// about 400 bytes a vertex of S, and one leg more. Small in the tests, so
/// that they reach it.
const ROOM_PER_VERTEX: usize = if cfg!(test) { 4 } else { 16 };
const ROOM: usize = if cfg!(test) { 16 } else { 1 << 16 };

/// The most entries the legs may hold on a map of `n` vertices.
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
            self.from.resize(n, [NONE; 2]);
        }
    }

    /// Forgets every leg, in time of their number, not of S.
    fn forget(&mut self) {
        self.counts.forgets += 1;
        for leg in self.legs.drain(..) {
            self.from[leg.from as usize] = [NONE; 2];
        }
        self.vertices.clear();
        self.depths.clear();
        self.paths.clear();
        self.live = (0, 0);
    }

    /// [`Search::nearest`] from `from`, and the path there
    /// ([`Search::path`]): the leg remembered from `from` when it still
    /// holds, else a search, remembered. `want` holds only at vertices with
    /// a door not yet explored ([`Map::unexplored`]): the legs look for
    /// wanted vertices among those alone.
    // Always inlined into the tour: called, it cost a string search 0.5 %
    // more instructions (callgrind, 20 x 20, l = 8).
    #[inline(always)]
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
        for (k, slot) in self.from[from].map(|s| s as usize).into_iter().enumerate() {
            let Some(&leg) = self.legs.get(slot) else {
                break;
            };
            let kept = match self.check(&leg, &want) {
                Check::Holds => {
                    // No augmentation since touched it: it is as if found
                    // now, and a later replay reads only what comes after.
                    self.legs[slot].made = self.count;
                    Some(leg)
                }
                // Where the replay left it: it may have compacted the tables.
                Check::Touched => self.replay(map, slot, &want),
                Check::Fails => None,
            };
            if let Some(leg) = kept {
                self.counts.hits += 1;
                self.counts.older += k as u64;
                // The newest first: tours that alternate between two
                // orders find each leg where they left it.
                self.from[from].swap(0, k);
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
            // `|`, not `||`: both tables are read anyway, and a branch on
            // the first was guessed wrong often (callgrind -0.7 %).
            touched |= (joined[v] > made) | (grown[v] > made);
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

    /// Writes down the leg the last search found from `from` to `to`.
    fn remember(&mut self, search: &mut Search, map: &Map, from: usize, to: usize) -> Leg {
        if self.live.0 + self.live.1 > room(map.n()) {
            self.counts.full += 1;
            self.forget();
        } else if self.sparse() {
            self.compact();
        }
        // The older of two legs from `from` is replaced: its entries are
        // dead from here.
        let [newest, older] = self.from[from];
        let old = self.legs.get(older as usize).copied();
        if let Some(old) = old {
            self.live.0 -= old.len();
            self.live.1 -= old.steps as usize;
        }
        let r = search.depth(to).expect("the search reached its answer");
        let at = self.vertices.len();
        let (mut deep, mut shell) = (0, 0);
        for (v, d) in search.discovered() {
            // A vertex with every door explored is never wanted, joined
            // or grown: nothing there to check.
            if d > r || (d == r && v >= to) || !map.unexplored(v) {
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
        let slot = match self.legs.get_mut(older as usize) {
            Some(slot) => {
                *slot = leg;
                older
            }
            None => {
                self.legs.push(leg);
                self.legs.len() as u32 - 1
            }
        };
        self.from[from] = [slot, newest];
        leg
    }

    /// Whether dead entries are most of the vertex table's or the path
    /// table's (see [`sparse`]).
    fn sparse(&self) -> bool {
        sparse(self.vertices.len(), self.live.0) || sparse(self.paths.len(), self.live.1)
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

#[cfg(test)]
mod tests;
