//! By which door did the robot come in? For the pebble robots, which know
//! the vertex they stand at (the marker is here) but not the door: the
//! robot at map vertex `at`, its door 0 one of the map doors `xs`.
//!
//! Each x in xs predicts what a probe senses: a probe is one to
//! [`DEPTH`] crossings out (relative doors) and the same back, and at each vertex it
//! reaches x predicts the degree and whether the marker lies there, as long
//! as the doors it takes are explored in S (or are the door `via`, which S
//! knows to lead to a vertex, but not by which door). S is exact, so a
//! sensed value other than x's prediction refutes x; the true door is never
//! refuted. Probes are taken the shortest first, and among those the most
//! telling (the one whose worst outcome leaves fewest doors open, then the
//! one fewest doors say nothing about, then the first in order), each at
//! most once, until `wanted` is refuted, is alone, or no short probe can
//! tell the doors left apart.
//!
//! Then come probes the robot has measured ([`learn`]: walked from each
//! door x itself, from a place where it knows its frame), and after them a
//! longer walk through S ([`split`]) on which `wanted` and some other door
//! both predict, and differently. Only when none is left do the doors look
//! alike.

mod learn;
mod split;

pub(super) use learn::Measured;

use super::Map;
use crate::body::{Halt, Robot};
use crate::event::{Half, Intent};

/// What the robot senses on arrival: degree, and the marker here.
type Seen = (usize, bool);

/// What a probe senses at each step, where known.
type Sensed = Vec<Option<Seen>>;

/// Where a frame puts the robot: a map vertex and the map door that is its
/// relative door 0 there.
type Place = (usize, usize);

/// The most crossings out of a short probe (as many back).
const DEPTH: usize = 2;

pub(super) struct Doors<'m> {
    pub map: &'m Map,
    /// Where the robot stands.
    pub at: usize,
    /// The vertex the marker lies at.
    pub marker: usize,
    /// A door of `at` not yet explored that S knows leads to this vertex.
    pub via: Option<(usize, usize)>,
}

/// What one question (by which door did the robot come in, this time) has
/// taught so far: the probes already walked from the unknown frame, and
/// probes into U with what each door x senses on them, measured.
#[derive(Debug, Default)]
pub(super) struct Memory {
    tried: Vec<Vec<usize>>,
    learnt: Vec<Probe>,
}

impl Doors<'_> {
    /// What a probe out along `trail` senses at each step if door 0 is x:
    /// measured, if the robot has walked it from x, else as S predicts.
    fn predict(&self, memory: &Memory, x: usize, trail: &[usize]) -> Sensed {
        if let Some(learnt) = memory.learnt.iter().find(|p| p.trail == trail) {
            return learnt
                .by
                .iter()
                .find(|(y, _)| *y == x)
                .map_or_else(|| vec![None; trail.len()], |(_, s)| s.clone());
        }
        let mut seen = vec![None; trail.len()];
        let mut state = Some((self.at, x));
        for (k, &j) in trail.iter().enumerate() {
            let Some(place) = state else { break };
            let (step, next) = self.step(place, j);
            seen[k] = step;
            state = next;
        }
        seen
    }

    /// One crossing of relative door `j` from `place`, as S predicts it: what
    /// is sensed on arrival, and where the robot then is, when S knows.
    fn step(&self, (v, r): Place, j: usize) -> (Option<Seen>, Option<Place>) {
        let d = self.map.degree(v);
        if j >= d {
            return (None, None);
        }
        let t = (r + j) % d;
        let sense = |w: usize| Some((self.map.degree(w), w == self.marker));
        if let Some(to) = self.map.target(Half::new(v, t)) {
            let w = to.v as usize;
            return (sense(w), Some((w, to.door as usize)));
        }
        match self.via {
            Some((door, w)) if v == self.at && t == door => (sense(w), None),
            _ => (None, None),
        }
    }

    /// The widest vertex of S: the doors a probe may take beyond the first.
    fn widest(&self) -> usize {
        (0..self.map.n())
            .map(|v| self.map.degree(v))
            .max()
            .unwrap_or(1)
    }

    /// The probes of `len` crossings out: any door first, then any door
    /// but the way back. Door 0 too: it is the way the robot came only if
    /// the robot came the way S says, which is what is asked.
    fn probes(&self, d: usize, len: usize) -> Vec<Vec<usize>> {
        let widest = self.widest();
        let mut probes: Vec<Vec<usize>> = (0..d).map(|j| vec![j]).collect();
        for _ in 1..len {
            probes = probes
                .iter()
                .flat_map(|t| (1..widest).map(move |j| [t.as_slice(), &[j]].concat()))
                .collect();
        }
        probes
    }

    /// Runs the probes, the robot's door 0 being door `turn` of the frame
    /// `xs` name; keeps in `xs` the doors still possible. `Some(true)` when
    /// only `wanted` is left, `Some(false)` when it is refuted, `None` when
    /// the doors left look alike. Also returns the relative door that is
    /// now door 0 of that frame.
    pub fn identify(
        &self,
        robot: &mut Robot,
        xs: &mut Vec<usize>,
        wanted: usize,
        mut turn: usize,
        memory: &mut Memory,
    ) -> Result<(Option<bool>, usize), Halt> {
        let d = robot.degree();
        // Longer probes are only listed, and tried, when no shorter one
        // tells anything: they cost more, and there are many. Each comes
        // with what every door of xs predicts on it (S does not change
        // while the robot probes).
        let mut tiers: Vec<Vec<Probe>> = Vec::new();
        let verdict = loop {
            if !xs.contains(&wanted) {
                break Some(false);
            }
            if xs.len() == 1 {
                break Some(true);
            }
            let mut pick = None;
            for len in 1..=DEPTH {
                if tiers.len() < len {
                    let mut tier = self.probes(d, len);
                    tier.retain(|t| !memory.tried.contains(t));
                    tiers.push(self.predicted(memory, xs, tier));
                }
                if let Some(i) = best(xs, &tiers[len - 1]) {
                    pick = Some(tiers[len - 1].remove(i).trail);
                    break;
                }
            }
            let pick = pick.or_else(|| {
                let learnt = memory.learnt.iter().map(|p| p.trail.clone());
                let learnt = learnt.filter(|t| !memory.tried.contains(t)).collect();
                let learnt = self.predicted(memory, xs, learnt);
                best(xs, &learnt).map(|i| learnt[i].trail.clone())
            });
            let pick = pick.or_else(|| self.longer(xs, wanted));
            let Some(trail) = pick.filter(|t| !memory.tried.contains(t)) else {
                break None;
            };
            let seen = self.probe(robot, &trail, turn)?;
            turn = trail[0];
            xs.retain(|&x| {
                let p = self.predict(memory, x, &trail);
                (0..trail.len()).all(|k| p[k].is_none_or(|p| Some(p) == seen[k]))
            });
            memory.tried.push(trail);
        };
        Ok((verdict, (d - turn) % d))
    }

    /// The probes `trails` with what each door of xs predicts on them.
    fn predicted(&self, memory: &Memory, xs: &[usize], trails: Vec<Vec<usize>>) -> Vec<Probe> {
        trails
            .into_iter()
            .map(|trail| Probe {
                by: xs
                    .iter()
                    .map(|&x| (x, self.predict(memory, x, &trail)))
                    .collect(),
                trail,
            })
            .collect()
    }

    /// Walks a probe out and back (`validate`), the robot's door 0 at `at`
    /// being door `turn` of the frame `trail` is read in; returns what it
    /// sensed at each step.
    fn probe(&self, robot: &mut Robot, trail: &[usize], turn: usize) -> Result<Sensed, Halt> {
        let d = robot.degree();
        let mut seen = vec![None; trail.len()];
        robot.go((trail[0] + d - turn) % d, Intent::Validate)?;
        seen[0] = Some((robot.degree(), robot.marker_here()));
        // Coming back into a vertex by the door it was left by j, the way
        // further back is door -j there.
        let mut back = vec![0];
        for (k, &j) in trail.iter().enumerate().skip(1) {
            let dk = robot.degree();
            if j >= dk {
                break;
            }
            robot.go(j, Intent::Validate)?;
            seen[k] = Some((robot.degree(), robot.marker_here()));
            back.push((dk - j) % dk);
        }
        // Door 0 first, then the ways further back, last laid first.
        back[1..].reverse();
        for door in back {
            robot.go(door, Intent::Validate)?;
        }
        Ok(seen)
    }
}

/// A probe, with what each door predicts (or was measured to sense) on it.
#[derive(Debug)]
struct Probe {
    trail: Vec<usize>,
    by: Vec<(usize, Sensed)>,
}

/// The index of the most telling probe for the doors `xs` still left, if
/// one can refute anything.
fn best(xs: &[usize], probes: &[Probe]) -> Option<usize> {
    let fits = |a: &[Option<Seen>], b: &[Option<Seen>]| {
        a.iter()
            .zip(b)
            .all(|(a, b)| a.is_none() || b.is_none() || a == b)
    };
    let mut best: Option<((usize, usize), usize)> = None;
    for (i, probe) in probes.iter().enumerate() {
        let seen: Vec<&Sensed> = probe
            .by
            .iter()
            .filter(|(x, _)| xs.contains(x))
            .map(|(_, s)| s)
            .collect();
        let worst = seen
            .iter()
            .map(|a| seen.iter().filter(|b| fits(a, b)).count())
            .max()
            .unwrap_or(0);
        // A door x that predicts nothing survives any outcome; one that
        // predicts something can be refuted even when no other x
        // predicts otherwise (the true door may predict nothing).
        let silent = seen
            .iter()
            .filter(|a| a.iter().all(Option::is_none))
            .count();
        // Nothing predicted at the far end: the probe tells no more than
        // the shorter one without its last door, and costs more.
        let deep = seen.iter().any(|a| a.last().is_some_and(Option::is_some));
        if silent == xs.len() || !deep {
            continue;
        }
        let score = (worst, silent);
        if best.is_none_or(|(s, _)| score < s) {
            best = Some((score, i));
        }
    }
    best.map(|(_, i)| i)
}
