//! Probes into U, measured. When no walk through S tells the doors left
//! apart, S looks the same from each of them, and only what lies beyond S
//! can. S cannot predict that, but the robot can measure it: standing at
//! `at` where it knows its frame, it walks a probe from each door x left
//! (turning its frame to x is only arithmetic) and notes what it senses.
//! Walked later from the unknown frame, the same probe senses what the true
//! door sensed, so those measurements are predictions as exact as S's.
//!
//! The probes, in order: for each vertex s of S with a door in U, s taken
//! by distance from `at` then map number, the path of S from `at` to s as
//! `wanted` reads it, then each door of s in U, in order; then (if those
//! tell nothing) the same, one door further (any door but the way back),
//! and so on up to [`Measured::deepest`] crossings past S (two, or more at
//! the last level of effort, where the robot would otherwise stop).
//! Each is measured from every door left; the robot stops at the first on
//! which `wanted` and another door sense differently. What a probe senses
//! from a door of `at` is a fact of the world, so it is measured once per
//! run ([`Measured`]) and remembered for every later question.

use super::{Doors, Memory, Probe, Sensed};
use crate::algo::Pose;
use crate::algo::search::Search;
use crate::body::{Halt, Robot};
use std::collections::HashMap;

/// What probes sensed, walked from `at` where the robot knew its frame:
/// (the map door left by, the relative doors after it) to what was sensed.
/// Keyed by the walk itself, so a probe read in two frames is walked once.
#[derive(Debug)]
pub(in crate::algo) struct Measured {
    seen: HashMap<(usize, Vec<usize>), Sensed>,
    /// The most crossings past S a probe goes (2 unless asked for more).
    pub deepest: usize,
}

impl Default for Measured {
    fn default() -> Measured {
        Measured {
            seen: HashMap::new(),
            deepest: 2,
        }
    }
}

impl Doors<'_> {
    /// Measures probes into U from every door of `xs` until one tells
    /// `wanted` from another, the robot standing at `at` as `pose` says;
    /// whether one did. Nothing measured before is walked again.
    pub fn learn(
        &self,
        robot: &mut Robot,
        pose: &mut Pose,
        (xs, wanted): (&[usize], usize),
        memory: &mut Memory,
        measured: &mut Measured,
    ) -> Result<bool, Halt> {
        debug_assert_eq!(pose.at, self.at, "learn: the robot is not at `at`");
        let d = self.map.degree(self.at);
        for beyond in 1..=measured.deepest {
            for trail in self.probes_into_u(wanted, beyond) {
                if memory.learnt.iter().any(|p| p.trail == trail) {
                    continue;
                }
                let mut by = Vec::with_capacity(xs.len());
                for &x in xs {
                    let key = ((x + trail[0]) % d, trail[1..].to_vec());
                    if let Some(seen) = measured.seen.get(&key) {
                        by.push((x, seen.clone()));
                        continue;
                    }
                    let turn = (pose.ref_door + d - x) % d;
                    let seen = self.probe(robot, &trail, turn)?;
                    pose.ref_door = (x + trail[0]) % d;
                    measured.seen.insert(key, seen.clone());
                    by.push((x, seen));
                }
                let own = &by
                    .iter()
                    .find(|(x, _)| *x == wanted)
                    .expect("wanted is left")
                    .1;
                let tells = by.iter().any(|(_, s)| s != own);
                if tells {
                    memory.learnt.push(Probe { trail, by });
                    return Ok(true);
                }
            }
        }
        Ok(false)
    }

    /// The probes that leave S after the path to a vertex with a door in
    /// U, `beyond` crossings past S, as the frame `wanted` reads them.
    fn probes_into_u(&self, wanted: usize, beyond: usize) -> Vec<Vec<usize>> {
        let map = self.map;
        let mut search = Search::new();
        search.tree(map, self.at);
        let mut order: Vec<usize> = (0..map.n())
            .filter(|&s| map.has_open(s) && search.depth(s).is_some())
            .collect();
        order.sort_by_key(|&s| (search.depth(s), s));
        let widest = self.widest();
        let mut trails = Vec::new();
        for s in order {
            // The path up from s, crossed the other way from `at`.
            let up = search.path_up(map, s).to_vec();
            let (mut doors, mut r) = (Vec::with_capacity(up.len() + beyond), wanted);
            for h in up.iter().rev() {
                let out = map.target(*h).expect("tree edges are explored");
                let dv = map.degree(out.v as usize);
                doors.push((out.door as usize + dv - r) % dv);
                r = h.door as usize;
            }
            let ds = map.degree(s);
            for c in map.open_doors(s) {
                let mut trail = doors.clone();
                trail.push((c + ds - r) % ds);
                // Then `beyond - 1` doors more, each any door but the way back.
                let mut level = vec![trail];
                for _ in 1..beyond {
                    level = level
                        .iter()
                        .flat_map(|t| (1..widest).map(move |j| [t.as_slice(), &[j]].concat()))
                        .collect();
                }
                trails.extend(level);
            }
        }
        trails
    }
}
