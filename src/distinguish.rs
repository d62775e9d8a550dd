//! Section III: can a robot with no oracle tell two worlds apart?
//!
//! Without an oracle the robot senses only the degree of each vertex it
//! arrives at, and chooses relative doors (door 0 = the door it came in by,
//! or at the start the hidden start reference). Its whole experience is
//! therefore fixed by its state (vertex, entry port): two states are
//! indistinguishable iff they have the same degree and, for every relative
//! door i, the states that door leads to are indistinguishable. This is the
//! coarsest stable partition of the states of both worlds (their disjoint
//! union), found here by synchronous rounds of refinement that revisit only
//! the classes a change in the last round can split. Because the worlds are
//! deterministic, an adaptive robot learns nothing a fixed walk would not, so
//! "distinguishable" means exactly "some walk of relative doors meets a
//! different degree in the two worlds".
//!
//! A robot that also senses a mark on one vertex (a pebble) is the same
//! machine with the marked vertex's states told apart from the start
//! (a marked refinement); [`start_doors_alike`] asks it about one world.
//!
//! Class ids are kept stable across rounds (the largest part of a split
//! class keeps its id), so each state changes id at most log2(states) times
//! and the whole history fits in O(states log states) memory. That history
//! gives the *shortest* distinguishing walk: a pair first separated in round
//! r is separated by a walk of length r and by no shorter one.

use crate::world::World;
use std::collections::HashMap;

/// Where a robot starts: a vertex and the port that is its relative door 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Start {
    pub vertex: usize,
    pub port: usize,
}

impl Start {
    /// The world's own start (the scenario's start vertex and start port).
    pub fn of(world: &World) -> Start {
        Start {
            vertex: world.start(),
            port: world.start_port(),
        }
    }
}

/// The answer for one pair of starts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Every walk meets the same degrees in both worlds.
    Indistinguishable {
        /// Classes of (vertex, entry port) states of both worlds, after
        /// refinement.
        classes: usize,
        /// Refinement rounds until the partition was stable.
        rounds: usize,
        /// The distinct degrees that occur, ascending.
        degrees: Vec<usize>,
    },
    /// After `walk` (relative doors, taken in both worlds) the robot senses
    /// `degree_a` in A and `degree_b` in B. `sensed` lists the degrees it
    /// sensed on the way, the same in both: at the start and after each step
    /// but the last.
    Distinguished {
        walk: Vec<usize>,
        sensed: Vec<usize>,
        degree_a: usize,
        degree_b: usize,
    },
}

impl Verdict {
    pub fn indistinguishable(&self) -> bool {
        matches!(self, Verdict::Indistinguishable { .. })
    }

    /// A one-paragraph explanation for a person.
    pub fn explain(&self) -> String {
        match self {
            Verdict::Indistinguishable {
                classes,
                rounds,
                degrees,
            } => {
                let classes = format!("{classes} class{}", if *classes == 1 { "" } else { "es" });
                let refinement = if *rounds == 0 {
                    format!(
                        "the partition of the (vertex, entry port) states of both worlds by \
                         degree is already stable, with {classes}"
                    )
                } else {
                    format!(
                        "partition refinement on the (vertex, entry port) states of both worlds \
                         is stable after {rounds} round{} with {classes}, and the two starts \
                         share a class",
                        if *rounds == 1 { "" } else { "s" },
                    )
                };
                if let [d] = degrees.as_slice() {
                    format!(
                        "indistinguishable: every vertex of both worlds has degree {d}, so whatever \
                         it does the robot sees {d}-door rooms forever ({refinement})"
                    )
                } else {
                    format!(
                        "indistinguishable: {refinement}, so every walk of relative doors meets \
                         the same sequence of degrees in both worlds"
                    )
                }
            }
            Verdict::Distinguished {
                walk,
                sensed,
                degree_a,
                degree_b,
            } => {
                if walk.is_empty() {
                    return format!(
                        "distinguished at the start: the start vertex has degree {degree_a} in A \
                         and {degree_b} in B"
                    );
                }
                let doors: Vec<String> = walk.iter().map(|d| d.to_string()).collect();
                let seen: Vec<String> = sensed.iter().map(|d| d.to_string()).collect();
                format!(
                    "distinguished by the walk of relative doors [{}] ({} step{}): the robot senses \
                     degrees {} in both worlds, then degree {degree_a} in A and {degree_b} in B",
                    doors.join(", "),
                    walk.len(),
                    if walk.len() == 1 { "" } else { "s" },
                    seen.join(" "),
                )
            }
        }
    }
}

/// A start that does not exist in its world.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StartError {
    #[error(
        "world {world} has no vertex {vertex} (it has {n} vertices: use 0 to {})",
        n.saturating_sub(1)
    )]
    NoVertex {
        world: char,
        vertex: usize,
        n: usize,
    },
    #[error(
        "vertex {vertex} of world {world} has degree {degree}, so it has no port {port} \
         (use 0 to {})",
        degree.saturating_sub(1)
    )]
    NoPort {
        world: char,
        vertex: usize,
        port: usize,
        degree: usize,
    },
    #[error(
        "the worlds are too large to refine within {budget} steps; try smaller worlds \
         (this check is meant for up to about 10^5 edge ends)"
    )]
    TooLarge { budget: u64 },
    #[error(
        "the two worlds have {states} (vertex, entry port) states together; at most {max} \
         are supported, so try smaller worlds"
    )]
    TooManyStates { states: usize, max: usize },
}

/// Work allowed for refinement (signature entries written, summed over
/// rounds), so an absurd input stops with a message instead of hanging
/// (about 20 s; a 300 × 300 lattice against itself takes 10 s).
const BUDGET: u64 = 1_000_000_000;

/// States of both worlds together, bounded so memory stays bounded (about
/// 100 bytes per state).
pub const MAX_STATES: usize = 2_000_000;

/// What a robot senses besides the degree that stays where it was put:
/// a pebble on a vertex (`fixed-marker`: it marks a room, not a door) or an
/// ε string tied at a vertex pointing at one of its ports (`fixed-epsilon`:
/// the robot senses the relative door it points at).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    Vertex(usize),
    Door { vertex: usize, port: usize },
}

/// What the robot senses in one state: the degree, and the mark if it
/// stands on it (for a string, the relative door it points at).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sensed {
    pub degree: usize,
    /// `None`: no mark here; `Some(None)`: the pebble; `Some(Some(i))`: the
    /// string, pointing at relative door i.
    pub mark: Option<Option<usize>>,
}

impl std::fmt::Display for Sensed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "degree {}", self.degree)?;
        match self.mark {
            None => write!(f, ", no mark"),
            Some(None) => write!(f, ", the marker"),
            Some(Some(i)) => write!(f, ", the string pointing at door {i}"),
        }
    }
}

/// The stable partition of the states of two worlds, with its history.
pub struct Refinement<'w> {
    worlds: [&'w World; 2],
    /// What each world carries that the robot senses besides degrees.
    marks: [Option<Mark>; 2],
    /// First state of each vertex, per world; a vertex of degree 0 has one
    /// state, otherwise one per entry port.
    first: [Vec<u32>; 2],
    /// (world, vertex, port) of each state.
    states: Vec<(u8, u32, u32)>,
    /// Class id in round 0 (by degree).
    initial: Vec<u32>,
    /// (round, new id) each time a state's class id changed, ascending.
    changes: Vec<Vec<(u32, u32)>>,
    /// Class ids in the stable partition.
    class: Vec<u32>,
    rounds: usize,
    classes: usize,
}

impl<'w> Refinement<'w> {
    /// Refines the states of `a` and `b` until stable.
    pub fn new(a: &'w World, b: &'w World) -> Result<Refinement<'w>, StartError> {
        Refinement::marked(a, b, [None, None])
    }

    /// As [`Refinement::new`], for a robot that also senses a fixed mark
    /// in each world ([`Mark`]). [`Refinement::verdict`] speaks of degrees
    /// alone; with marks, read [`Refinement::walk`] and
    /// [`Refinement::sensed`].
    pub fn marked(
        a: &'w World,
        b: &'w World,
        marks: [Option<Mark>; 2],
    ) -> Result<Refinement<'w>, StartError> {
        let worlds = [a, b];
        let states: usize = worlds
            .iter()
            .flat_map(|w| (0..w.n()).map(|v| w.degree(v).max(1)))
            .sum();
        if states > MAX_STATES {
            return Err(StartError::TooManyStates {
                states,
                max: MAX_STATES,
            });
        }
        let mut first: [Vec<u32>; 2] = [Vec::new(), Vec::new()];
        let mut states = Vec::new();
        for (w, world) in worlds.iter().enumerate() {
            for v in 0..world.n() {
                first[w].push(states.len() as u32);
                for p in 0..world.degree(v).max(1) {
                    states.push((w as u8, v as u32, p as u32));
                }
            }
            first[w].push(states.len() as u32);
        }
        let mut r = Refinement {
            worlds,
            marks,
            first,
            initial: Vec::new(),
            changes: vec![Vec::new(); states.len()],
            class: Vec::new(),
            states,
            rounds: 0,
            classes: 0,
        };
        r.refine()?;
        Ok(r)
    }

    fn degree(&self, s: usize) -> usize {
        let (w, v, _) = self.states[s];
        self.worlds[w as usize].degree(v as usize)
    }

    /// What the robot senses in state `s`.
    pub fn sensed(&self, s: usize) -> Sensed {
        let (w, v, p) = self.states[s];
        let degree = self.degree(s);
        let mark = match self.marks[w as usize] {
            Some(Mark::Vertex(x)) if x == v as usize => Some(None),
            Some(Mark::Door { vertex, port }) if vertex == v as usize => {
                Some(Some((port + degree - p as usize) % degree.max(1)))
            }
            _ => None,
        };
        Sensed { degree, mark }
    }

    /// The stable class of state `s` (ids dense in `0..classes()`).
    pub fn class_of(&self, s: usize) -> u32 {
        self.class[s]
    }

    /// The state of port `port` of `vertex` in world 0 (A) or 1 (B), for
    /// callers that have checked both.
    pub fn state_at(&self, world: usize, vertex: usize, port: usize) -> usize {
        self.first[world][vertex] as usize + port
    }

    /// The state relative door `door` of state `s` leads to.
    pub fn successor(&self, s: usize, door: usize) -> usize {
        let (w, v, p) = self.states[s];
        let world = self.worlds[w as usize];
        let d = world.degree(v as usize);
        let end = world.end(v as usize, (p as usize + door) % d);
        self.first[w as usize][end.vertex] as usize + end.port
    }

    /// The state of a start in world 0 (A) or 1 (B).
    pub fn state(&self, world: usize, start: Start) -> Result<usize, StartError> {
        let name = if world == 0 { 'A' } else { 'B' };
        let w = self.worlds[world];
        if start.vertex >= w.n() {
            return Err(StartError::NoVertex {
                world: name,
                vertex: start.vertex,
                n: w.n(),
            });
        }
        let degree = w.degree(start.vertex);
        if start.port >= degree.max(1) {
            return Err(StartError::NoPort {
                world: name,
                vertex: start.vertex,
                port: start.port,
                degree,
            });
        }
        Ok(self.first[world][start.vertex] as usize + start.port)
    }

    /// The states of the vertex at the far end of state `s`'s port: the
    /// states whose successors include `s`.
    fn predecessors(&self, s: usize) -> std::ops::Range<usize> {
        let (w, v, p) = self.states[s];
        let world = self.worlds[w as usize];
        if world.degree(v as usize) == 0 {
            return 0..0;
        }
        let u = world.end(v as usize, p as usize).vertex;
        let first = &self.first[w as usize];
        first[u] as usize..first[u + 1] as usize
    }

    /// Synchronous rounds of refinement, each reading only the previous
    /// round's ids. A class can split in a round only if a member's
    /// successor changed id in the round before, so each round looks only at
    /// the classes of the predecessors of the states that changed.
    fn refine(&mut self) -> Result<(), StartError> {
        let count = self.states.len();
        // Round 0: by degree (and mark), ids in order of first appearance.
        let mut by_degree: HashMap<Sensed, u32> = HashMap::new();
        let mut class = Vec::with_capacity(count);
        for s in 0..count {
            let next = by_degree.len() as u32;
            let key = self.sensed(s);
            class.push(*by_degree.entry(key).or_insert(next));
        }
        self.initial = class.clone();
        let mut members: Vec<Vec<u32>> = vec![Vec::new(); by_degree.len()];
        for (s, &c) in class.iter().enumerate() {
            members[c as usize].push(s as u32);
        }
        let mut affected: Vec<u32> = (0..members.len() as u32).collect();
        let mut mark: Vec<u32> = vec![0; members.len()];
        let mut work: u64 = 0;
        let mut round = 0u32;
        let mut signature: Vec<u32> = Vec::new();
        loop {
            round += 1;
            // (state, new id) decided this round from last round's ids.
            let mut planned: Vec<(u32, u32)> = Vec::new();
            let mut fresh = members.len() as u32;
            let mut new_members: Vec<Vec<u32>> = Vec::new();
            affected.sort_unstable();
            for &c in &affected {
                let list = &members[c as usize];
                if list.len() < 2 {
                    continue;
                }
                let d = self.degree(list[0] as usize);
                signature.clear();
                for &s in list {
                    for door in 0..d {
                        signature.push(class[self.successor(s as usize, door)]);
                    }
                }
                work += signature.len() as u64 + list.len() as u64;
                if work > BUDGET {
                    return Err(StartError::TooLarge { budget: BUDGET });
                }
                // Group the members by signature, groups in order of first
                // appearance (hashing keeps a round linear in its work).
                let mut group_of: HashMap<&[u32], usize> = HashMap::new();
                let mut groups: Vec<Vec<u32>> = Vec::new();
                for (i, &st) in list.iter().enumerate() {
                    let key = &signature[i * d..(i + 1) * d];
                    let next = groups.len();
                    let g = *group_of.entry(key).or_insert(next);
                    if g == next {
                        groups.push(Vec::new());
                    }
                    groups[g].push(st);
                }
                if groups.len() < 2 {
                    continue;
                }
                // The largest group keeps the id (the first on a tie).
                let keep = (0..groups.len())
                    .max_by_key(|&g| (groups[g].len(), std::cmp::Reverse(g)))
                    .expect("at least two groups");
                groups.remove(keep);
                for states in groups {
                    for &st in &states {
                        planned.push((st, fresh));
                    }
                    new_members.push(states);
                    fresh += 1;
                }
            }
            if planned.is_empty() {
                break;
            }
            for &(s, id) in &planned {
                class[s as usize] = id;
                self.changes[s as usize].push((round, id));
            }
            // Rebuild the lists of the classes that lost members.
            for &c in &affected {
                members[c as usize].retain(|&s| class[s as usize] == c);
            }
            members.extend(new_members);
            mark.resize(members.len(), 0);
            // Next round looks at the classes of the predecessors of every
            // state that changed id.
            affected.clear();
            for &(s, _) in &planned {
                for t in self.predecessors(s as usize) {
                    let c = class[t];
                    if mark[c as usize] != round {
                        mark[c as usize] = round;
                        affected.push(c);
                    }
                }
            }
        }
        self.rounds = round as usize - 1;
        self.classes = members.len();
        self.class = class;
        Ok(())
    }

    /// The class id of state `s` after `round` rounds.
    fn class_at(&self, s: usize, round: usize) -> u32 {
        let changes = &self.changes[s];
        let i = changes.partition_point(|&(r, _)| r as usize <= round);
        if i == 0 {
            self.initial[s]
        } else {
            changes[i - 1].1
        }
    }

    pub fn equivalent(&self, s: usize, t: usize) -> bool {
        self.class[s] == self.class[t]
    }

    pub fn classes(&self) -> usize {
        self.classes
    }

    pub fn rounds(&self) -> usize {
        self.rounds
    }

    /// The verdict for state `s` of A against state `t` of B.
    pub fn verdict(&self, s: usize, t: usize) -> Verdict {
        if self.equivalent(s, t) {
            let mut degrees: Vec<usize> = (0..self.states.len()).map(|s| self.degree(s)).collect();
            degrees.sort_unstable();
            degrees.dedup();
            return Verdict::Indistinguishable {
                classes: self.classes,
                rounds: self.rounds,
                degrees,
            };
        }
        let (walk, sensed, s, t) = self.separate(s, t);
        Verdict::Distinguished {
            walk,
            sensed: sensed.iter().map(|x| x.degree).collect(),
            degree_a: self.degree(s),
            degree_b: self.degree(t),
        }
    }

    /// For states in different classes: the shortest walk of relative
    /// doors after which the robot senses something different, what it
    /// sensed on the way (the same in both, at the start and after each
    /// step but the last), and the two states it ends in.
    fn separate(&self, s: usize, t: usize) -> (Vec<usize>, Vec<Sensed>, usize, usize) {
        // The first round that separates them is the length of the shortest
        // distinguishing walk; follow a separating door down to round 0.
        let mut round = (0..=self.rounds)
            .find(|&r| self.class_at(s, r) != self.class_at(t, r))
            .expect("states in different stable classes are separated in some round");
        let (mut s, mut t) = (s, t);
        let mut walk = Vec::with_capacity(round);
        let mut sensed = Vec::with_capacity(round);
        while round > 0 {
            let door = (0..self.degree(s))
                .find(|&i| {
                    self.class_at(self.successor(s, i), round - 1)
                        != self.class_at(self.successor(t, i), round - 1)
                })
                .expect("a pair separated in round r has a door separating in round r - 1");
            sensed.push(self.sensed(s));
            walk.push(door);
            s = self.successor(s, door);
            t = self.successor(t, door);
            round -= 1;
        }
        (walk, sensed, s, t)
    }

    /// With marks: `None` when states `s` and `t` are alike, else the
    /// shortest separating walk, what was sensed on the way, and what is
    /// sensed at its end in A and in B.
    pub fn walk(&self, s: usize, t: usize) -> Option<(Vec<usize>, Vec<Sensed>, Sensed, Sensed)> {
        if self.equivalent(s, t) {
            return None;
        }
        let (walk, sensed, s, t) = self.separate(s, t);
        Some((walk, sensed, self.sensed(s), self.sensed(t)))
    }
}

/// Decides whether a robot with no oracle could tell A started at `sa` from B
/// started at `sb`.
pub fn distinguish(a: &World, sa: Start, b: &World, sb: Start) -> Result<Verdict, StartError> {
    let r = Refinement::new(a, b)?;
    let s = r.state(0, sa)?;
    let t = r.state(1, sb)?;
    Ok(r.verdict(s, t))
}

/// How many of the start's doors a robot that senses degrees and a mark on
/// the start vertex can never tell from the start reference, by any walk:
/// the ports p of the start with (start, p) indistinguishable from (start,
/// start reference), so at least 1. Coming back to the start by a new way,
/// a pebble robot cannot know which of these doors it came in by.
pub fn start_doors_alike(world: &World) -> Result<usize, StartError> {
    // The refinement compares two worlds; the second, one bare vertex,
    // costs one state.
    let bare = World::from_ports(vec![vec![]], 0, 0).expect("one vertex is a world");
    let r = Refinement::marked(world, &bare, [Some(Mark::Vertex(world.start())), None])?;
    let own = r.state(0, Start::of(world))?;
    let vertex = world.start();
    let ports = world.degree(vertex).max(1);
    Ok((0..ports)
        .filter(|&port| {
            let s = r.state(0, Start { vertex, port });
            s.is_ok_and(|s| r.equivalent(own, s))
        })
        .count())
}

/// The degrees a robot senses walking `walk` from `start`: at the start and
/// after each step. Stops early (shorter result) where a door is missing.
pub fn sense(world: &World, start: Start, walk: &[usize]) -> Vec<usize> {
    let (mut v, mut p) = (start.vertex, start.port);
    let mut out = vec![world.degree(v)];
    for &door in walk {
        let d = world.degree(v);
        if door >= d {
            break;
        }
        let end = world.end(v, (p + door) % d);
        (v, p) = (end.vertex, end.port);
        out.push(world.degree(v));
    }
    out
}
