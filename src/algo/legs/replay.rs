//! The replay of a remembered leg that an augmentation touched (see
//! [`super`]): the augmentations since the leg was found, read over the
//! distances it records.

use super::{Leg, Legs, room};
use crate::algo::map::Map;
use crate::event::Half;

/// A leg is replayed over at most this many augmentations per vertex it
/// records (and a few more): a replay reads each in a few instructions,
/// the search it saves its vertices' doors at about a hundred each.
const REPLAY_PER_VERTEX: usize = 8;

/// An augmentation as a replay reads it.
#[derive(Clone, Copy, Debug)]
pub(super) enum Augmentation {
    /// Non-loop: `leaf` is new, hung on vertex `on`.
    Grew { on: u32, leaf: u32 },
    /// Loop: a new edge between these two doors.
    Joined(Half, Half),
}

impl Legs {
    /// Whether the leg in `slot`, touched by augmentations since it was
    /// found, still holds: they are replayed over its distances (see the
    /// module's comment). If it holds, it is made as if found now, and
    /// returned as it then lies in the tables.
    pub(super) fn replay(
        &mut self,
        map: &Map,
        slot: usize,
        want: impl Fn(usize) -> bool,
    ) -> Option<Leg> {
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
        if self.live.0 + self.live.1 + self.extras.len() > room(self.n) {
            return None;
        }
        if self.sparse() {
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
