//! `movable-epsilon` (III.A-2, Algorithm 2, O(mn)): the robot carries an ε
//! string. After exploring e = (v_k, a) to v_u it ties the string there,
//! pointing back along e, and tours the candidates of S looking for it. Found
//! at y pointing at relative door c: v_u is y, and e's far end is the map door
//! of c (place and back-link validation at once). Not found: v_u is new.
//!
//! How this reads MODEL.md §3 and §5 where they leave room:
//! - Each candidate y is a hypothesis "v_u is y": a place, not a half-edge,
//!   since the string itself tells the door. It is narrated as
//!   `Test { k, of, h: (y, door 0), path }` then `Visit { v: y }`, and ends in
//!   `Confirm` or `Reject { case: WrongEnd, after: crossings of the move }`
//!   (no string where the hypothesis put it: the paper's case 2). `h.door` is
//!   always 0 and means nothing; `of` is the number of candidates, `path` the
//!   relative doors of the move from where the robot stands to y (no arrival
//!   door: any door will do, the string names it).
//! - Intents: crossing e back to v_k starts the search for the string, and
//!   every move of the tour is part of it: `Validate`. After an unsuccessful
//!   tour, the move to v_k and the second crossing of e return the robot to
//!   v_u once every hypothesis is rejected: `Retrace`, as the return to v_u
//!   in `fixed-epsilon`.
//! - The string is sensed only at candidates. It cannot lie anywhere else on
//!   the way: it is tied at v_u, which, if known, is a candidate nearer than
//!   the one the shortest move is heading for.
//! - With no candidate, v_u is new at once and nothing is tied. On a find the
//!   order is `Confirm`, `Loop`, `Untie`; after an unsuccessful tour it is
//!   `Untie`, `NonLoop`.

use super::candidates::Candidates;
use super::nav::greedy;
use super::search::Search;
use super::{Door, Map, Params, Pose};
use crate::body::{Halt, Robot};
use crate::event::{Case, Event, Half, Intent};

pub fn run(robot: &mut Robot, _: Params) -> Result<Map, Halt> {
    run_with(robot, false)
}

/// The run, with `prune` the degree rule of `movable-epsilon+`.
pub(super) fn run_with(robot: &mut Robot, prune: bool) -> Result<Map, Halt> {
    let map = Map::new(robot.degree());
    let mut search = Search::new();
    let mut candidates = Candidates::new();
    greedy(robot, map, |robot, map, e| {
        validate(robot, map, &mut search, &mut candidates, e, prune)
    })
}

/// At v_u, just entered by e: ties the string, tours the candidates, then
/// augments S. Returns where the robot stands afterwards.
fn validate(
    robot: &mut Robot,
    map: &mut Map,
    search: &mut Search,
    candidates: &mut Candidates,
    e: Half,
    prune: bool,
) -> Result<Pose, Halt> {
    // The candidates not visited yet.
    let degree = robot.degree();
    let of = candidates.fill(map, |v| !prune || map.degree(v) == degree);
    if of == 0 {
        return non_loop(robot, map, e);
    }
    let (v_k, a) = (e.v as usize, e.door as usize);
    robot.tie(Some(0))?;
    robot.go(0, Intent::Validate)?;
    let mut pose = Pose {
        at: v_k,
        ref_door: a,
    };
    let found = tour(
        robot,
        map,
        search,
        &mut pose,
        candidates.left(),
        of,
        |robot| robot.tied_here().is_some(),
    )?;
    if found {
        let y = pose.at;
        let Some(Some(c)) = robot.tied_here() else {
            return Err(Halt::Misuse("an ε string points at a door".into()));
        };
        let other = Half::new(y, pose.absolute(map, c));
        if map.door(other) != Door::Open {
            return Err(Halt::Misuse(format!(
                "the string at v{y} points at {other}, which is not in U"
            )));
        }
        robot.note(Event::Confirm)?;
        robot.note(Event::Loop { e, other })?;
        map.join(e, other);
        robot.untie()?;
        return Ok(pose);
    }
    search.go_to(robot, map, &mut pose, v_k, Intent::Retrace)?;
    robot.go(pose.relative(map, a), Intent::Retrace)?;
    robot.untie()?;
    non_loop(robot, map, e)
}

/// The tour of the candidates `left` (`of` of them), each the nearest from
/// where the robot stands, until `found` senses the sign left at v_u: true,
/// the robot standing there. Each candidate is narrated as a hypothesis
/// (module doc); the caller narrates a find.
pub(super) fn tour(
    robot: &mut Robot,
    map: &Map,
    search: &mut Search,
    pose: &mut Pose,
    left: &mut [bool],
    of: u32,
    found: impl Fn(&Robot) -> bool,
) -> Result<bool, Halt> {
    for k in 1..=of {
        let y = search
            .nearest(map, pose.at, |v| left[v])
            .expect("a candidate is left");
        left[y] = false;
        let path = search.path(map, pose.at, y);
        let at = *pose;
        robot.test(k, of, Half::new(y, 0), || relative_doors(map, at, path))?;
        robot.note(Event::Visit { v: y as u32 })?;
        pose.walk(robot, map, path, Intent::Validate)?;
        if found(robot) {
            return Ok(true);
        }
        robot.note(Event::Reject {
            case: Case::WrongEnd,
            after: path.len() as u32,
        })?;
    }
    Ok(false)
}

/// v_u is new; the robot stands there with door 0 its entry door.
pub(super) fn non_loop(robot: &mut Robot, map: &mut Map, e: Half) -> Result<Pose, Halt> {
    let degree = robot.degree();
    robot.note(Event::NonLoop {
        degree: degree as u32,
    })?;
    let at = map.add_vertex(e, degree);
    Ok(Pose { at, ref_door: 0 })
}

/// The relative doors the robot crosses walking `path` from `pose`.
pub(super) fn relative_doors(map: &Map, mut pose: Pose, path: &[Half]) -> Vec<u32> {
    path.iter()
        .map(|h| {
            let door = pose.relative(map, h.door as usize);
            let to = map.target(*h).expect("paths run within S");
            pose = Pose {
                at: to.v as usize,
                ref_door: to.door as usize,
            };
            door as u32
        })
        .collect()
}
