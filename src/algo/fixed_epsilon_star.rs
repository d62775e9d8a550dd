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

use super::fixed_epsilon::{hypotheses_of_degree_into, retrace, test_path_into};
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
    probed: Vec<bool>,
    classes: Vec<(Seen, usize)>,
    path: Vec<u32>,
    states: Vec<Option<(usize, usize)>>,
    taken: Vec<(usize, usize)>,
}

/// What a probe senses at the neighbour: its degree and where the string
/// points, relative to the door the probe arrived by.
type Seen = (usize, Option<usize>);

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
    // Entry-relative index of the robot's door 0 at v_u.
    let mut turn = 0;
    let probed = &mut room.probed;
    probed.clear();
    probed.resize(d, false);
    while !open.is_empty() {
        let Some(i) = best_probe(map, open, probed, &mut room.classes) else {
            break;
        };
        probed[i] = true;
        robot.go(wrap(i + d - turn, d), Intent::Validate)?;
        let seen = sense(robot);
        robot.go(0, Intent::Validate)?;
        turn = i;
        open.retain(|h| step(map, Some(start(*h)), i).is_none_or(|(_, p)| p == seen));
    }
    let mut k = 0;
    while let Some(&h) = room.open.first() {
        k += 1;
        test_path_into(map, tree, h, &mut room.path, None);
        let left = room.open.len() as u32;
        robot.test(k, k + left - 1, h, || room.path.clone())?;
        if walk_home(robot, map, room, turn)? {
            robot.note(Event::Confirm)?;
            robot.note(Event::Loop { e, other: h })?;
            map.join(e, h);
            let path = &room.path;
            let entered = *path.last().expect("a test path ends with its arrival door") as usize;
            let ref_door = if path.len() == 1 {
                (entered + turn) % map.degree(0)
            } else {
                entered
            };
            return Ok(Pose { at: 0, ref_door });
        }
        if room.path.len() > 1 {
            turn = room.path[0] as usize;
        }
    }
    robot.note(Event::NonLoop { degree: d as u32 })?;
    let v = map.add_vertex(e, d);
    Ok(Pose {
        at: v,
        ref_door: turn,
    })
}

/// Walks `room.path`, the test path of the first open hypothesis, from v_u
/// (door 0 entry-relative `turn`); after each crossing drops every open
/// hypothesis that predicted something else along the same doors. The
/// walked one still open at the end is confirmed (true); else the robot
/// retraces to v_u (false).
fn walk_home(robot: &mut Robot, map: &Map, room: &mut Room, turn: usize) -> Result<bool, Halt> {
    let Room {
        open,
        path,
        states,
        taken,
        ..
    } = room;
    let h = open[0];
    let doors = &path[..path.len() - 1];
    states.clear();
    states.extend(open.iter().map(|h| Some(start(*h))));
    taken.clear();
    let mut turn = turn;
    for &door in doors {
        let (door, d) = (door as usize, robot.degree());
        robot.go(wrap(door + d - turn, d), Intent::Validate)?;
        taken.push((door, d));
        turn = 0;
        let seen = sense(robot);
        let mut kept = 0;
        for j in 0..open.len() {
            let next = step(map, states[j], door);
            if next.is_none_or(|(_, p)| p == seen) {
                open[kept] = open[j];
                states[kept] = next.map(|(s, _)| s);
                kept += 1;
            }
        }
        open.truncate(kept);
        states.truncate(kept);
        if open.first() != Some(&h) {
            robot.note(Event::Reject {
                case: Case::Degree,
                after: taken.len() as u32,
            })?;
            retrace(robot, taken)?;
            return Ok(false);
        }
    }
    // h predicted every degree and, at the end, v0 with the string where
    // it is: the string check of `fixed-epsilon` passed.
    Ok(true)
}

/// The robot at v_u under h = (y, b): at y, its frame's door 0 map door b.
fn start(h: Half) -> (usize, usize) {
    (h.v as usize, h.door as usize)
}

/// What the robot senses on arrival: its degree and where the string
/// points, relative to the door it came in by.
fn sense(robot: &Robot) -> Seen {
    (robot.degree(), robot.tied_here().map(|s| s.unwrap_or(0)))
}

/// One predicted crossing: from `at` = (map vertex, map door of the frame's
/// door 0), through relative door `i`, where the robot arrives (its new
/// `at`) and what it senses there; `None` when the door is unexplored (or
/// nothing is predicted any more).
// Inlined into its two loops over the open hypotheses, where the planning
// time goes (8 % fewer instructions per run than a call).
#[inline(always)]
fn step(map: &Map, at: Option<(usize, usize)>, i: usize) -> Option<((usize, usize), Seen)> {
    let (y, r) = at?;
    // r and i are doors of y's degree: a wrap, not a division, on the
    // path of every open hypothesis at every crossing, and one slice of
    // y's doors rather than a lookup of each.
    let doors = map.doors_of(y);
    let Door::To(to) = doors[wrap(r + i, doors.len())] else {
        return None;
    };
    let (w, j) = (to.v as usize, to.door as usize);
    let dw = map.degree(w);
    Some(((w, j), (dw, (w == 0).then(|| (dw - j) % dw))))
}

/// The most informative door not probed yet (see the module doc), if any
/// hypothesis predicts something through it.
fn best_probe(
    map: &Map,
    open: &[Half],
    probed: &[bool],
    classes: &mut Vec<(Seen, usize)>,
) -> Option<usize> {
    let mut best: Option<((usize, usize), usize)> = None;
    for i in (1..probed.len()).filter(|&i| !probed[i]) {
        classes.clear();
        let mut silent = 0;
        for h in open {
            match step(map, Some(start(*h)), i).map(|(_, p)| p) {
                None => silent += 1,
                Some(p) => match classes.iter_mut().find(|(q, _)| *q == p) {
                    Some((_, c)) => *c += 1,
                    None => classes.push((p, 1)),
                },
            }
        }
        if silent == open.len() {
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
