//! `fixed-epsilon*` (beyond the paper: a fixed ε string and a robot that
//! probes before it walks home). The string is tied at v0 pointing at door 0
//! and never moves, as in `fixed-epsilon`; the strategy is GREEDY.
//!
//! At v_u, entered by e = (v_k, a), with sensed degree d, the open
//! hypotheses are the h' = (v'_k, b) of U with deg(v'_k) = d, and also agree
//! with the string here: tied at v_u -> only v'_k = v0 with the string at
//! entry-relative door -b; not tied -> v'_k ≠ v0.
//!
//! A probe crosses entry-relative door i of v_u, senses the neighbour's
//! degree and string, and crosses back (2 crossings, `validate`). Under h'
//! the probe goes out by map door t = (b + i) mod d of v'_k. If t is
//! explored, to (w, j), it predicts degree deg(w) and, when w = v0, the
//! string at relative door -j there (the string points at map door 0 of
//! v0), else no string. If t is unexplored it predicts nothing, and h'
//! survives whatever is sensed. S is exact, so a sensed value that differs
//! from a prediction is real evidence against that hypothesis.
//!
//! Probes are chosen greedily: among the doors not probed yet on which some
//! open hypothesis makes a prediction, the one whose worst predicted outcome
//! leaves the fewest open (the largest class of equal predictions plus those
//! that predict nothing), then fewest that predict nothing, then lowest door.
//! Probing stops when no door is informative or no hypothesis is left.
//!
//! - No hypothesis left: every h' of U was refuted by a degree or a string
//!   the robot sensed (or never matched v_u's own), so v_u is no known
//!   vertex entered by a door in U: it is new. (A known vertex entered by a
//!   door not in U is impossible: e is unexplored, so its far end is too.)
//! - Otherwise the survivors are tested as in `fixed-epsilon+`, by walks
//!   home in order of test path length, each checked by degree on the way:
//!   a consistent probe is not a proof, only the string at v0 is. The last
//!   one standing is confirmed only by reaching v0 the way it says.

use super::fixed_epsilon::{hypotheses_of_degree_into, retrace, test_path};
use super::map::Door;
use super::nav::{greedy_with, wrap};
use super::tree::Tree;
use super::{Map, Params, Pose};
use crate::body::{Halt, Robot};
use crate::event::{Case, Event, Half, Intent};

pub fn run(robot: &mut Robot, _: Params) -> Result<Map, Halt> {
    let map = Map::new(robot.degree());
    if robot.degree() > 0 {
        robot.tie(Some(0))?;
    }
    let mut room = Room::default();
    greedy_with(robot, map, &mut Tree::new(), |robot, map, tree, e| {
        validate(robot, map, (tree, &mut room), e)
    })
}

/// The lists a validation builds, kept from one to the next: an exploration
/// tests a few hypotheses in a few crossings each, where allocating them
/// afresh was a tenth of the run.
#[derive(Default)]
struct Room {
    at: Vec<(u32, u32)>,
    open: Vec<Half>,
    predicted: Predictions,
    rows: Vec<u32>,
    probed: Vec<bool>,
    classes: Vec<(Seen, usize)>,
    /// What the robot sensed after each crossing of a walk home.
    sensed: Vec<Seen>,
    taken: Vec<(usize, usize)>,
}

/// What a probe senses at the neighbour, packed: its degree above, and
/// below 1 + the door the string points at relative to the door the probe
/// arrived by, 0 when there is no string. [`SILENT`] when S predicts
/// nothing.
type Seen = u64;

/// No prediction: the door is unexplored in S.
const SILENT: Seen = u64::MAX;

/// Where a hypothesis puts the robot: at a map vertex, given by where its
/// doors lie and how many it has ([`Map::span`]), whether it is v0, and the
/// map door that is the frame's door 0 there.
#[derive(Clone, Copy, PartialEq, Eq)]
struct At {
    start: u32,
    degree: u32,
    v0: bool,
    door: u32,
}

/// Where the robot is once S stops predicting.
const NOWHERE: At = At {
    start: 0,
    degree: 0,
    v0: false,
    door: 0,
};

fn seen(degree: usize, string: Option<usize>) -> Seen {
    (degree as u64) << 32 | string.map_or(0, |s| s as u64 + 1)
}

fn validate(
    robot: &mut Robot,
    map: &mut Map,
    (tree, room): (&mut Tree, &mut Room),
    e: Half,
) -> Result<Pose, Halt> {
    let d = robot.degree();
    let here = robot.tied_here().map(|s| s.unwrap_or(0));
    tree.sync(map);
    let open = &mut room.open;
    hypotheses_of_degree_into(map, tree, d, &mut room.at, open);
    open.retain(|h| {
        let y = h.v as usize;
        match here {
            Some(s) => y == 0 && s == (d - h.door as usize) % d,
            None => y != 0,
        }
    });
    let predicted = &mut room.predicted;
    predicted.fill(map, open, d, TABLE_MAX);
    // Entry-relative index of the robot's door 0 at v_u.
    let mut turn = 0;
    let probed = &mut room.probed;
    probed.clear();
    probed.resize(d, false);
    // The open hypotheses by their rows in `predicted`.
    let rows = &mut room.rows;
    rows.clear();
    rows.extend(0..open.len() as u32);
    while !rows.is_empty() {
        let classes = &mut room.classes;
        // Two copies of the choice, so that the one over the table reads it
        // straight.
        let pick = match predicted.table() {
            Some(table) => best_probe(rows, probed, classes, |r, i| table[r * d + i]),
            None => best_probe(rows, probed, classes, |r, i| {
                step(map, start(map, open[r]), i).1
            }),
        };
        let Some(i) = pick else {
            break;
        };
        probed[i] = true;
        robot.go(wrap(i + d - turn, d), Intent::Validate)?;
        let seen = sense(robot);
        robot.go(0, Intent::Validate)?;
        turn = i;
        rows.retain(|&r| {
            let p = predicted.get(map, open, r as usize, i);
            p == SILENT || p == seen
        });
    }
    for (k, &r) in rows.iter().enumerate() {
        open[k] = open[r as usize];
    }
    open.truncate(rows.len());
    let mut k = 0;
    while let Some(&h) = room.open.first() {
        k += 1;
        let left = room.open.len() as u32;
        robot.test(k, k + left - 1, h, || test_path(map, tree, h))?;
        match walk_home(robot, map, tree, room, turn)? {
            Home::Reached { entered } => {
                robot.note(Event::Confirm)?;
                robot.note(Event::Loop { e, other: h })?;
                map.join(e, h);
                let ref_door = if h.v == 0 {
                    (entered + turn) % map.degree(0)
                } else {
                    entered
                };
                return Ok(Pose { at: 0, ref_door });
            }
            Home::Refuted { first } => turn = first.unwrap_or(turn),
        }
    }
    robot.note(Event::NonLoop { degree: d as u32 })?;
    let v = map.add_vertex(e, d);
    Ok(Pose {
        at: v,
        ref_door: turn,
    })
}

/// How a walk home ended.
enum Home {
    /// At v0, entered by its map door `entered`, as h said.
    Reached { entered: usize },
    /// h is refuted and the robot is back at v_u, its door 0 the
    /// entry-relative door the walk began by (`None`: no door, h was v0).
    Refuted { first: Option<usize> },
}

/// Walks the test path of the first open hypothesis h from v_u (door 0
/// entry-relative `turn`), up the tree to v0 as the path reads, step by
/// step, so that a walk cut short costs only the steps it took. h is
/// confirmed if it predicted nothing else along the way than what was
/// sensed. Otherwise the robot retraces to v_u, and every open hypothesis
/// that predicted something else along the doors walked is dropped. They
/// are judged only then: a confirmed h ends the validation, and the others
/// with it.
fn walk_home(
    robot: &mut Robot,
    map: &Map,
    tree: &Tree,
    room: &mut Room,
    turn: usize,
) -> Result<Home, Halt> {
    let Room {
        open,
        sensed,
        taken,
        ..
    } = room;
    sensed.clear();
    taken.clear();
    let h = open[0];
    let (mut turn, mut at) = (turn, start(map, h));
    let (mut v, mut entered) = (h.v as usize, h.door as usize);
    while v != 0 {
        let up = tree.up(v);
        let arrival = map.target(up).expect("tree edges are explored");
        let d = map.degree(v);
        let door = wrap(up.door as usize + d - entered, d);
        (v, entered) = (arrival.v as usize, arrival.door as usize);
        robot.go(wrap(door + d - turn, d), Intent::Validate)?;
        taken.push((door, d));
        turn = 0;
        let seen = sense(robot);
        sensed.push(seen);
        let p;
        (at, p) = step(map, at, door);
        if p != SILENT && p != seen {
            robot.note(Event::Reject {
                case: Case::Degree,
                after: taken.len() as u32,
            })?;
            retrace(robot, taken)?;
            // h is refuted; of the others, keep those that agree with what
            // was sensed.
            open.retain(|&h| {
                let mut at = start(map, h);
                for (&(door, _), &seen) in taken.iter().zip(sensed.iter()) {
                    let p;
                    (at, p) = step(map, at, door);
                    if p == SILENT {
                        // S predicts nothing further along: h' stands.
                        return true;
                    }
                    if p != seen {
                        return false;
                    }
                }
                true
            });
            return Ok(Home::Refuted {
                first: taken.first().map(|&(door, _)| door),
            });
        }
    }
    // h predicted every degree and, at the end, v0 with the string where
    // it is: the string check of `fixed-epsilon` passed.
    Ok(Home::Reached { entered })
}

/// The robot at v_u under h = (y, b): at y, its frame's door 0 map door b.
fn start(map: &Map, h: Half) -> At {
    at(map, h.v, h.door)
}

fn at(map: &Map, v: u32, door: u32) -> At {
    let (start, degree) = map.span(v as usize);
    At {
        start,
        degree,
        v0: v == 0,
        door,
    }
}

/// What the robot senses on arrival: its degree and where the string
/// points, relative to the door it came in by.
fn sense(robot: &Robot) -> Seen {
    seen(robot.degree(), robot.tied_here().map(|s| s.unwrap_or(0)))
}

/// One predicted crossing: from `at`, through relative door `i`, where the
/// robot arrives (its new `at`) and what it senses there; [`NOWHERE`] and
/// [`SILENT`] when the door is unexplored (or nothing is predicted any
/// more).
// Inlined into its loops over the open hypotheses, where the planning time
// goes (8 % fewer instructions per run than a call).
#[inline(always)]
fn step(map: &Map, at: At, i: usize) -> (At, Seen) {
    if at.degree == 0 {
        return (NOWHERE, SILENT);
    }
    // The door and i are doors of this vertex: a wrap, not a division, on
    // the path of every open hypothesis at every crossing, and one read of
    // the door, since `at` says where the vertex's doors lie.
    let i = wrap(at.door as usize + i, at.degree as usize);
    let Door::To(to) = map.door_at(at.start as usize + i) else {
        return (NOWHERE, SILENT);
    };
    let next = self::at(map, to.v, to.door);
    let (dw, j) = (next.degree as usize, to.door as usize);
    (next, seen(dw, next.v0.then(|| (dw - j) % dw)))
}

/// The most predictions a validation works out ahead; past it, each is
/// worked out as it is read (see [`Predictions`]).
const TABLE_MAX: usize = 1 << 18;

/// What the open hypotheses predict through each door of v_u. Every probe
/// starts from v_u, so the choice of probe and the refutations after it read
/// the same predictions: they are worked out once, a row of d per
/// hypothesis (door 0, the way in, is never asked), unless the table would
/// pass its limit (many hypotheses at wide vertices), when each is worked
/// out as it is read.
#[derive(Default)]
struct Predictions {
    table: Vec<Seen>,
    d: usize,
    tabled: bool,
}

impl Predictions {
    /// Ready for the hypotheses `open`, all at vertices of degree `d`, in
    /// a table of at most `max` predictions.
    fn fill(&mut self, map: &Map, open: &[Half], d: usize, max: usize) {
        self.d = d;
        self.table.clear();
        self.tabled = open.len().saturating_mul(d) <= max;
        if !self.tabled {
            return;
        }
        for &h in open {
            let at = start(map, h);
            self.table.extend((0..d).map(|i| match i {
                0 => SILENT,
                i => step(map, at, i).1,
            }));
        }
    }

    /// The table, a row of d per hypothesis, if it was worked out.
    fn table(&self) -> Option<&[Seen]> {
        self.tabled.then_some(&self.table[..])
    }

    /// What hypothesis `open[r]` predicts through entry-relative door `i`.
    #[inline]
    fn get(&self, map: &Map, open: &[Half], r: usize, i: usize) -> Seen {
        match self.table() {
            Some(table) => table[r * self.d + i],
            None => step(map, start(map, open[r]), i).1,
        }
    }
}

/// The most informative door not probed yet (see the module doc), if any
/// hypothesis predicts something through it: `rows` are the open ones, and
/// `predicted(r, i)` is what hypothesis r predicts through door i.
fn best_probe(
    rows: &[u32],
    probed: &[bool],
    classes: &mut Vec<(Seen, usize)>,
    predicted: impl Fn(usize, usize) -> Seen,
) -> Option<usize> {
    let mut best: Option<((usize, usize), usize)> = None;
    for i in (1..probed.len()).filter(|&i| !probed[i]) {
        classes.clear();
        let mut silent = 0;
        for &r in rows {
            match predicted(r as usize, i) {
                SILENT => silent += 1,
                p => match classes.iter_mut().find(|(q, _)| *q == p) {
                    Some((_, c)) => *c += 1,
                    None => classes.push((p, 1)),
                },
            }
        }
        if silent == rows.len() {
            continue;
        }
        let worst = classes.iter().map(|&(_, c)| c).max().unwrap_or(0) + silent;
        let score = (worst, silent);
        if best.is_none_or(|(s, _)| score < s) {
            best = Some((score, i));
        }
    }
    best.map(|(_, i)| i)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table answers as the predictions worked out one by one, for
    /// every hypothesis at every door, on a map with unexplored doors, v0
    /// among the neighbours, and vertices of several degrees.
    #[test]
    fn the_table_answers_as_each_prediction_worked_out() {
        let h = |v: usize, d: usize| Some(Half::new(v, d));
        // v0, v1 and v2 with 3 doors, v3 with 1; v2 has two doors open.
        let map: Map = Map::from_doors(&[
            vec![h(1, 0), h(2, 0), None],
            vec![h(0, 0), h(3, 0), None],
            vec![h(0, 1), None, None],
            vec![h(1, 1)],
        ]);
        let open: Vec<Half> = [(0, 2), (1, 2), (2, 1), (2, 2)]
            .iter()
            .map(|&(v, d)| Half::new(v, d))
            .collect();
        let (mut tabled, mut worked) = (Predictions::default(), Predictions::default());
        tabled.fill(&map, &open, 3, usize::MAX);
        worked.fill(&map, &open, 3, 0);
        assert!(tabled.tabled && !worked.tabled);
        let mut said = 0;
        for r in 0..open.len() {
            for i in 1..3 {
                let p = tabled.get(&map, &open, r, i);
                assert_eq!(p, worked.get(&map, &open, r, i), "hypothesis {r}, door {i}");
                said += usize::from(p != SILENT);
            }
        }
        // Some doors predict, some do not, so both kinds were compared.
        assert_eq!(said, 6);
        // v1's door 2 is open; through door +1 it is v1's door 0, to v0
        // entered by its door 0, where the string points: 3 doors, string
        // at relative door 0.
        assert_eq!(tabled.get(&map, &open, 1, 1), seen(3, Some(0)));
    }
}
