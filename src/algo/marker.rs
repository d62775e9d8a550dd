//! `marker` (beyond the paper: the unidirectional movable marker of Dudek
//! et al., the baseline the paper's ε string improves on, III.A-2). The
//! robot carries one marker; it marks a vertex, not a door, so place
//! validation and back-link validation are two steps, where the ε string
//! does both at once.
//!
//! GREEDY, as `movable-epsilon`: take the closest e = (v_k, a) from U,
//! travel to v_k, explore a to v_u. With no candidate, v_u is new at once.
//! Otherwise:
//!
//! 1. Place validation: put the marker down at v_u, cross e back to v_k and
//!    visit the candidates, each the nearest from where the robot stands,
//!    until the marker is found (narrated as in `movable-epsilon`: `Test`,
//!    `Visit`, then `Confirm` or `Reject`). Not found: back to v_k, across
//!    e, pick the marker up, v_u is new.
//! 2. Back-link validation, the marker found at y: e's far end is one of
//!    y's doors in U. With one, that is it. With more, pick the marker up,
//!    carry it to v_k, put it down, come back to y, and cross each door c of
//!    y in U and back (the paper's remark: the entry door is found by going
//!    back through each unexplored door and looking where one arrives).
//!    e's far end surely arrives at v_k; another door can only through a
//!    second unexplored edge between y and v_k (two doors of y to one
//!    neighbour, or a self-loop when y = v_k). So one arrival is the
//!    answer (and when v_k has no other door in U, y ≠ v_k, the first
//!    arrival is, and the rest are not tried).
//! 3. Two or more arrivals: for each, cross it again and ask by which of
//!    v_k's unexplored doors X (those in U, and a) the robot came in, by
//!    probes of a few crossings out and back ([`super::frame`]: each
//!    x predicts degrees and the marker wherever S knows the way; S is
//!    exact, so a contradiction is proof). a refuted: not e; a alone: e. If
//!    in the end more than one door is left, the arrivals look alike from
//!    v_k (only on worlds with two doors of one vertex to one neighbour):
//!    the robot does not guess but defers e. It fetches the marker from v_k,
//!    puts e back in U and takes the closest edge not deferred; e is tried
//!    again after the next augmentation. Otherwise loop augmentation, and
//!    the robot fetches the marker from v_k.
//! 4. If every edge of U is deferred with S unchanged, each is tried once
//!    more, and where arrivals still look alike from v_k the robot moves
//!    the marker to each other vertex z of S in turn (by map number) and
//!    asks again with the marker at z: rooms around v_k that looked alike
//!    may not with the marker elsewhere. It then brings the marker back to
//!    v_k. If every edge is deferred in that pass too, a movable marker can
//!    still do what a fixed one does: the robot carries it to v0 through S
//!    (`travel`), puts it down and goes on from S as `fixed-marker`, with
//!    that robot's thorough questions. Only if that stops too does the run
//!    stop with `Halt::Cannot`. Runs that never get stuck are unchanged.
//!    (`clew mappable --oracle marker` says whether any robot could finish
//!    where it stops: at the sizes tested it stops only on worlds with a
//!    twin, or with none but where neither robot finds the telling walk.)
//!
//! Intents: every crossing of steps 1 and 2 is `validate`, the way back to
//! v_u after a fruitless tour `retrace`.

use super::candidates::Candidates;
use super::frame::{Doors, Memory};
use super::movable_epsilon::{non_loop, tour};
use super::nav::{Arrival, Explored, greedy_or_stuck};
use super::search::Search;
use super::{Map, Params, Pose};
use crate::body::{Halt, Robot};
use crate::event::{Event, Half, Intent};

pub fn run(robot: &mut Robot, _: Params) -> Result<Map, Halt> {
    let map = Map::new(robot.degree());
    let mut search = Search::new();
    let mut candidates = Candidates::new();
    let explored = greedy_or_stuck(robot, map, |robot, map, e, level| {
        validate(robot, map, &mut search, &mut candidates, e, level)
    })?;
    let (map, mut pose) = match explored {
        Explored::Done(map) => return Ok(map),
        Explored::Stuck { map, pose } => (map, pose),
    };
    // Stuck, the marker in hand: a movable marker can do what a fixed one
    // does. Carry it to v0 through S, put it down, and go on from S as
    // `fixed-marker` does, with its deeper questions (probes into U from
    // v0); it stops only where that robot stops too.
    search.go_to(robot, &map, &mut pose, 0, Intent::Travel)?;
    super::fixed_marker::go_on_placed(robot, map, pose).map_err(|h| match h {
        Halt::Cannot(why) => Halt::Cannot(format!(
            "{why} (tried as a movable marker, then with the marker left at the start)"
        )),
        other => other,
    })
}

fn validate(
    robot: &mut Robot,
    map: &mut Map,
    search: &mut Search,
    candidates: &mut Candidates,
    e: Half,
    level: u8,
) -> Result<Arrival, Halt> {
    let of = candidates.fill(map, |_| true);
    if of == 0 {
        return non_loop(robot, map, e).map(Arrival::Known);
    }
    let (v_k, a) = (e.v as usize, e.door as usize);
    robot.place_marker()?;
    robot.go(0, Intent::Validate)?;
    let mut pose = Pose {
        at: v_k,
        ref_door: a,
    };
    if tour(
        robot,
        map,
        search,
        &mut pose,
        candidates.left(),
        of,
        |robot| robot.marker_here(),
    )? {
        robot.note(Event::Confirm)?;
        let Some((c, fetch)) = back_link(robot, map, search, &mut pose, e, level)? else {
            robot.note(Event::Defer { e })?;
            search.go_to(robot, map, &mut pose, v_k, Intent::Validate)?;
            robot.take_marker()?;
            return Ok(Arrival::Deferred(pose));
        };
        let other = Half::new(pose.at, c);
        robot.note(Event::Loop { e, other })?;
        map.join(e, other);
        if fetch {
            search.go_to(robot, map, &mut pose, v_k, Intent::Validate)?;
            robot.take_marker()?;
        }
        return Ok(Arrival::Known(pose));
    }
    search.go_to(robot, map, &mut pose, v_k, Intent::Retrace)?;
    robot.go(pose.relative(map, a), Intent::Retrace)?;
    robot.take_marker()?;
    non_loop(robot, map, e).map(Arrival::Known)
}

/// At y = v_u with the marker: which of y's doors in U is e's far end, and
/// whether the marker was left at v_k to be fetched (with one door in U it
/// is picked up at y at once); `None` when the doors look alike (the
/// marker is then at v_k, the robot at y).
fn back_link(
    robot: &mut Robot,
    map: &Map,
    search: &mut Search,
    pose: &mut Pose,
    e: Half,
    level: u8,
) -> Result<Option<(usize, bool)>, Halt> {
    let (y, v_k) = (pose.at, e.v as usize);
    let doors: Vec<usize> = map.open_doors(y).collect();
    robot.take_marker()?;
    if doors.len() == 1 {
        return Ok(Some((doors[0], false)));
    }
    search.go_to(robot, map, pose, v_k, Intent::Validate)?;
    robot.place_marker()?;
    search.go_to(robot, map, pose, y, Intent::Validate)?;
    let sure = y != v_k && !map.has_open(v_k);
    // First the doors that arrive at v_k at all; e's far end is one.
    let mut landers = Vec::new();
    for &c in &doors {
        robot.go(pose.relative(map, c), Intent::Validate)?;
        let arrived = robot.marker_here();
        robot.go(0, Intent::Validate)?;
        *pose = Pose { at: y, ref_door: c };
        if arrived {
            landers.push(c);
            if sure {
                break;
            }
        }
    }
    if landers.len() < 2 {
        let c = landers.first().copied();
        let c = c.ok_or_else(|| Halt::Misuse(format!("no door of v{y} in U leads to v{v_k}")))?;
        return Ok(Some((c, true)));
    }
    // Two or more: ask, from v_k, by which door each one came in.
    let mut left = Vec::new();
    for &c in &landers {
        robot.go(pose.relative(map, c), Intent::Validate)?;
        let (v_k, a) = (e.v as usize, e.door as usize);
        // Entered v_k by one of its unexplored doors: those in U, and a.
        let xs = map.open_doors(v_k).chain([a]);
        let mut xs = xs.filter(|&x| y != v_k || x != c).collect();
        let doors = Doors {
            map,
            at: v_k,
            marker: v_k,
            via: Some((a, y)),
        };
        let mut memory = Memory::default();
        let (verdict, back) = doors.identify(robot, &mut xs, a, 0, &mut memory)?;
        robot.go(back, Intent::Validate)?;
        *pose = Pose { at: y, ref_door: c };
        match verdict {
            Some(true) => return Ok(Some((c, true))),
            Some(false) => {}
            None => left.push(c),
        }
    }
    match left[..] {
        [c] => Ok(Some((c, true))),
        [] => Err(Halt::Misuse(format!(
            "no door of v{y} in U leads back to v{v_k}"
        ))),
        // Met only where the robot would otherwise be stuck.
        _ if level >= 1 => {
            moved_marker(robot, map, search, pose, e, left).map(|c| c.map(|c| (c, true)))
        }
        _ => Ok(None),
    }
}

/// The landers still alike from v_k with the marker there: with the marker
/// put down at another vertex z of S (each in turn, by map number), the
/// rooms around v_k may look different from the doors left. The robot,
/// at y, carries the marker from v_k to z, crosses each door left and asks
/// again, then brings the marker back to v_k; the door that is e's far end
/// when the answer is one, `None` when every z leaves several.
fn moved_marker(
    robot: &mut Robot,
    map: &Map,
    search: &mut Search,
    pose: &mut Pose,
    e: Half,
    mut left: Vec<usize>,
) -> Result<Option<usize>, Halt> {
    let (y, v_k, a) = (pose.at, e.v as usize, e.door as usize);
    for z in (0..map.n()).filter(|&z| z != v_k) {
        search.go_to(robot, map, pose, v_k, Intent::Validate)?;
        robot.take_marker()?;
        search.go_to(robot, map, pose, z, Intent::Validate)?;
        robot.place_marker()?;
        search.go_to(robot, map, pose, y, Intent::Validate)?;
        let (mut still, mut found) = (Vec::new(), None);
        for &c in &left {
            robot.go(pose.relative(map, c), Intent::Validate)?;
            let xs = map.open_doors(v_k).chain([a]);
            let mut xs = xs.filter(|&x| y != v_k || x != c).collect();
            let doors = Doors {
                map,
                at: v_k,
                marker: z,
                via: Some((a, y)),
            };
            let mut memory = Memory::default();
            let (verdict, back) = doors.identify(robot, &mut xs, a, 0, &mut memory)?;
            robot.go(back, Intent::Validate)?;
            *pose = Pose { at: y, ref_door: c };
            match verdict {
                Some(true) => {
                    found = Some(c);
                    break;
                }
                Some(false) => {}
                None => still.push(c),
            }
        }
        search.go_to(robot, map, pose, z, Intent::Validate)?;
        robot.take_marker()?;
        search.go_to(robot, map, pose, v_k, Intent::Validate)?;
        robot.place_marker()?;
        search.go_to(robot, map, pose, y, Intent::Validate)?;
        if let Some(c) = found.or(if still.len() == 1 {
            Some(still[0])
        } else {
            None
        }) {
            return Ok(Some(c));
        }
        if !still.is_empty() {
            left = still;
        }
    }
    Ok(None)
}
