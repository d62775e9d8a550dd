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

use super::fixed_epsilon::{hypotheses_of_degree_into, retrace, step_door, test_path};
use super::nav::{greedy_with, wrap};
use super::predict::{Arrivals, Predictions, SILENT, Seen, fits, place, seen};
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
    arrivals: Arrivals,
    predicted: Predictions,
    rows: Vec<u32>,
    probed: Vec<bool>,
    classes: Vec<(Seen, usize)>,
    /// What the robot sensed after each crossing of a walk home.
    sensed: Vec<Seen>,
    taken: Vec<(usize, usize)>,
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
    room.arrivals.sync(map);
    let arrivals = &room.arrivals;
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
    predicted.fill(map, arrivals, open, d);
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
                arrivals.step(place(map, open[r]), i).1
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
        rows.retain(|&r| fits(predicted.get(map, arrivals, open, r as usize, i), seen));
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
                room.arrivals.follow(map, [e, h]);
                let ref_door = if h.v == 0 {
                    (entered + turn) % map.degree(0)
                } else {
                    entered
                };
                return Ok(Pose { at: 0, ref_door });
            }
            Home::Refuted { first } => turn = first,
        }
    }
    robot.note(Event::NonLoop { degree: d as u32 })?;
    let v = map.add_vertex(e, d);
    room.arrivals.follow(map, [e, Half::new(v, 0)]);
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
    /// entry-relative door the walk began by (a walk from v0 takes no step,
    /// so it cannot be refuted).
    Refuted { first: usize },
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
        arrivals,
        ..
    } = room;
    sensed.clear();
    taken.clear();
    let h = open[0];
    let (mut turn, mut at) = (turn, place(map, h));
    let (mut v, mut entered) = (h.v as usize, h.door as usize);
    while v != 0 {
        let up = tree.up(v);
        let (door, d) = (step_door(map, up, entered), map.degree(v));
        let arrival = map.target(up).expect("tree edges are explored");
        (v, entered) = (arrival.v as usize, arrival.door as usize);
        robot.go(wrap(door + d - turn, d), Intent::Validate)?;
        taken.push((door, d));
        turn = 0;
        let seen = sense(robot);
        sensed.push(seen);
        let p;
        (at, p) = arrivals.step(at, door);
        if !fits(p, seen) {
            robot.note(Event::Reject {
                case: Case::Degree,
                after: taken.len() as u32,
            })?;
            retrace(robot, taken)?;
            // h is refuted; of the others, keep those that agree with what
            // was sensed.
            open.retain(|&h| {
                let mut at = place(map, h);
                for (&(door, _), &seen) in taken.iter().zip(sensed.iter()) {
                    let p;
                    (at, p) = arrivals.step(at, door);
                    if !fits(p, seen) {
                        return false;
                    }
                    if p == SILENT {
                        // S predicts nothing further along: h' stands.
                        return true;
                    }
                }
                true
            });
            return Ok(Home::Refuted { first: taken[0].0 });
        }
    }
    // h predicted every degree and, at the end, v0 with the string where
    // it is: the string check of `fixed-epsilon` passed.
    Ok(Home::Reached { entered })
}

/// What the robot senses on arrival: its degree and where the string
/// points, relative to the door it came in by.
fn sense(robot: &Robot) -> Seen {
    seen(robot.degree(), robot.tied_here().map(|s| s.unwrap_or(0)))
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
