//! A movable marker: partition refinement on (room, entry port, where the
//! marker is) states of two worlds.
//!
//! A robot that carries one marker can put it down where it stands and
//! pick it up where it lies. Its experience is fixed by its room and entry
//! port and by where the marker is (a room, or carried); it senses the
//! degree, whether the marker is here, and whether it carries it. Two
//! starts are indistinguishable iff they share a class of the coarsest
//! stable partition of these states of both worlds: the pairs of states
//! that the same walks (doors, puts and takes) reach agree on every sense.
//! There are 2m(n + 1) states per world, so this is for small worlds (the
//! twins of [`super::twin`], and `clew distinguish --oracle marker`).

use crate::world::World;
use std::collections::HashMap;

/// An action of a marker robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    Go(usize),
    Put,
    Take,
}

impl std::fmt::Display for Action {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Action::Go(i) => write!(f, "go {i}"),
            Action::Put => write!(f, "put"),
            Action::Take => write!(f, "take"),
        }
    }
}

/// What a marker robot senses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sensed {
    pub degree: usize,
    pub marker_here: bool,
    pub carrying: bool,
}

impl std::fmt::Display for Sensed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "degree {}, {}",
            self.degree,
            if self.carrying {
                "carrying the marker"
            } else if self.marker_here {
                "the marker here"
            } else {
                "no marker here"
            }
        )
    }
}

/// States of both worlds together, at most.
pub const MAX_STATES: usize = 1_000_000;

/// Class ids kept per round, at most (rounds × states), so a witness walk
/// can be read back.
const MAX_HISTORY: usize = 30_000_000;

#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PebbleError {
    #[error(
        "a movable marker's refinement needs {states} (room, entry port, marker) states; at most \
         {max} are supported, so try smaller worlds"
    )]
    TooManyStates { states: usize, max: usize },
    #[error("the refinement needs more than {max} class ids of history; try smaller worlds")]
    TooLong { max: usize },
}

/// The stable partition for a movable marker over two worlds, each with
/// at least one edge.
pub struct Pebble<'w> {
    worlds: [&'w World; 2],
    base: [usize; 2],
    /// Class ids after each round, round 0 (by senses) first.
    history: Vec<Vec<u32>>,
}

impl<'w> Pebble<'w> {
    pub fn new(a: &'w World, b: &'w World) -> Result<Pebble<'w>, PebbleError> {
        let size = |w: &World| 2 * w.m() * (w.n() + 1);
        let states = size(a) + size(b);
        if states > MAX_STATES {
            return Err(PebbleError::TooManyStates {
                states,
                max: MAX_STATES,
            });
        }
        let mut p = Pebble {
            worlds: [a, b],
            base: [0, size(a)],
            history: Vec::new(),
        };
        p.refine(states)?;
        Ok(p)
    }

    /// The state: world, room, entry port, marker (a room, or n = carried).
    pub fn state(&self, w: usize, v: usize, port: usize, marker: Option<usize>) -> usize {
        let world = self.worlds[w];
        let n = world.n();
        self.base[w] + world.port_index(v, port) * (n + 1) + marker.unwrap_or(n)
    }

    /// The start: the world's start, the marker carried.
    pub fn start(&self, w: usize) -> usize {
        let world = self.worlds[w];
        self.state(w, world.start(), world.start_port(), None)
    }

    fn decode(&self, s: usize) -> (usize, usize, usize, usize) {
        let w = usize::from(s >= self.base[1]);
        let world = self.worlds[w];
        let n = world.n();
        let local = s - self.base[w];
        let (port, marker) = (local / (n + 1), local % (n + 1));
        // The room of a dense port index: the last room starting at or before it.
        let v = (0..n)
            .rfind(|&v| world.port_index(v, 0) <= port && world.degree(v) > 0)
            .expect("a port belongs to a room");
        (w, v, port - world.port_index(v, 0), marker)
    }

    fn sensed_of(&self, w: usize, v: usize, marker: usize) -> Sensed {
        let world = self.worlds[w];
        Sensed {
            degree: world.degree(v),
            marker_here: marker == v,
            carrying: marker == world.n(),
        }
    }

    pub fn sensed(&self, s: usize) -> Sensed {
        let (w, v, _, marker) = self.decode(s);
        self.sensed_of(w, v, marker)
    }

    /// The actions possible in a state of degree d: d doors, put, take
    /// (put and take where they do nothing leave the state as it is).
    fn successor_of(&self, w: usize, v: usize, port: usize, marker: usize, a: Action) -> usize {
        let world = self.worlds[w];
        let n = world.n();
        let d = world.degree(v);
        let at = |v: usize, p: usize, m: usize| self.base[w] + world.port_index(v, p) * (n + 1) + m;
        match a {
            Action::Go(i) => {
                let e = world.end(v, (port + i) % d);
                at(e.vertex, e.port, marker)
            }
            Action::Put if marker == n => at(v, port, v),
            Action::Take if marker == v => at(v, port, n),
            _ => at(v, port, marker),
        }
    }

    pub fn successor(&self, s: usize, a: Action) -> usize {
        let (w, v, port, marker) = self.decode(s);
        self.successor_of(w, v, port, marker, a)
    }

    /// Synchronous rounds: a state's next id is its id with the ids of its
    /// successors, until the number of classes stops growing.
    fn refine(&mut self, states: usize) -> Result<(), PebbleError> {
        // Each state, decoded once: (world, room, port, marker).
        let mut decoded = Vec::with_capacity(states);
        for w in 0..2 {
            let world = self.worlds[w];
            for v in 0..world.n() {
                for port in 0..world.degree(v) {
                    for marker in 0..=world.n() {
                        decoded.push((w, v, port, marker));
                    }
                }
            }
        }
        let mut ids: HashMap<Sensed, u32> = HashMap::new();
        let mut class: Vec<u32> = decoded
            .iter()
            .map(|&(w, v, _, m)| {
                let next = ids.len() as u32;
                *ids.entry(self.sensed_of(w, v, m)).or_insert(next)
            })
            .collect();
        let mut count = ids.len();
        let mut succ: Vec<u32> = Vec::new();
        let mut offsets = Vec::with_capacity(states + 1);
        for &(w, v, port, m) in &decoded {
            offsets.push(succ.len());
            let d = self.worlds[w].degree(v);
            let actions = (0..d).map(Action::Go).chain([Action::Put, Action::Take]);
            for a in actions {
                succ.push(self.successor_of(w, v, port, m, a) as u32);
            }
        }
        offsets.push(succ.len());
        loop {
            if (self.history.len() + 1) * states > MAX_HISTORY {
                return Err(PebbleError::TooLong { max: MAX_HISTORY });
            }
            let mut ids: HashMap<Vec<u32>, u32> = HashMap::new();
            let mut next = Vec::with_capacity(states);
            let mut key = Vec::new();
            for s in 0..states {
                key.clear();
                key.push(class[s]);
                key.extend(
                    succ[offsets[s]..offsets[s + 1]]
                        .iter()
                        .map(|&t| class[t as usize]),
                );
                let fresh = ids.len() as u32;
                next.push(*ids.entry(key.clone()).or_insert(fresh));
            }
            let stable = ids.len() == count;
            count = ids.len();
            self.history.push(std::mem::replace(&mut class, next));
            if stable {
                break;
            }
        }
        Ok(())
    }

    fn class_at(&self, s: usize, round: usize) -> u32 {
        self.history[round][s]
    }

    pub fn equivalent(&self, s: usize, t: usize) -> bool {
        let last = self.history.len() - 1;
        self.class_at(s, last) == self.class_at(t, last)
    }

    /// `None` when alike; else the shortest separating walk, what is
    /// sensed on the way (the same in both), and what is sensed at its end
    /// in A and in B.
    pub fn walk(&self, s: usize, t: usize) -> Option<(Vec<Action>, Vec<Sensed>, Sensed, Sensed)> {
        if self.equivalent(s, t) {
            return None;
        }
        let mut round = (0..self.history.len())
            .find(|&r| self.class_at(s, r) != self.class_at(t, r))
            .expect("separated in some round");
        let (mut s, mut t) = (s, t);
        let (mut walk, mut sensed) = (Vec::new(), Vec::new());
        while round > 0 {
            let d = self.sensed(s).degree;
            let actions = (0..d).map(Action::Go).chain([Action::Put, Action::Take]);
            let a = actions
                .into_iter()
                .find(|&a| {
                    self.class_at(self.successor(s, a), round - 1)
                        != self.class_at(self.successor(t, a), round - 1)
                })
                .expect("a pair separated in round r has an action separating in round r - 1");
            sensed.push(self.sensed(s));
            walk.push(a);
            s = self.successor(s, a);
            t = self.successor(t, a);
            round -= 1;
        }
        Some((walk, sensed, self.sensed(s), self.sensed(t)))
    }
}

/// Whether a robot with a movable marker could tell `a` from `b`, each
/// from its start with the marker carried; worlds without an edge are one
/// room, told apart from any other by the degree.
pub fn alike(a: &World, b: &World) -> Result<bool, PebbleError> {
    if a.m() == 0 || b.m() == 0 {
        return Ok(a.m() == b.m());
    }
    let p = Pebble::new(a, b)?;
    Ok(p.equivalent(p.start(0), p.start(1)))
}
