//! `fixed-epsilon` (III.A-1, Algorithm 1, O(m²n)): an ε string tied once at
//! v0, pointing at its door 0, and never moved. After each exploration of
//! e = (v_k, a) the robot stands at the unknown end v_u and tests every other
//! half-edge h' = (v'_k, b) of U as the hypothesis "v_u is v'_k, entered by
//! b", by walking the shortest S-path from v'_k to the string at v0.
//!
//! How this reads MODEL.md §5 where it leaves room:
//! - Hypotheses are ordered by the length of their test path (the depth of
//!   v'_k in the search tree rooted at v0, which only changes on an
//!   augmentation), then by (v'_k, b).
//! - The test path, as narrated in `Test { path }`, holds one relative door per
//!   crossing and then the expected arrival door at v0 relative to the
//!   string's direction: the map door of v0 the path enters by, counted
//!   clockwise from the door the string points at (map door 0), so it is
//!   simply that map door. A hypothesis about v0 itself (path of no crossing)
//!   is `[b]`.
//! - At each vertex of the walk the string is sensed first, then the next
//!   door is checked against the sensed degree: at v_u, where both are
//!   possible, a string there rejects with case 1 (`StringEarly`), not as a
//!   missing door.
//! - Test paths are written relative to v_u's original entry door; after a
//!   retrace the robot's door 0 there is the first door of the last test
//!   path, so its `Go` at v_u is `path[0]` turned back by that much.
//! - `Reject { after }` counts the crossings of the test path made before the
//!   reject; the retrace crosses exactly those back (intent `Retrace`).
//! - A world of one vertex and no edge has no door to point the string at:
//!   U is empty from the start, so nothing is tied and the run is done.

use super::nav::{greedy_with, wrap};
use super::tree::Tree;
use super::{Map, Params, Pose};
use crate::body::{Halt, Robot};
use crate::event::{Case, Event, Half, Intent};

pub fn run(robot: &mut Robot, _: Params) -> Result<Map, Halt> {
    run_with(robot, false)
}

/// The run, with `prune` the degree rules of `fixed-epsilon+`.
pub(super) fn run_with(robot: &mut Robot, prune: bool) -> Result<Map, Halt> {
    let map = Map::new(robot.degree());
    if robot.degree() > 0 {
        robot.tie(Some(0))?;
    }
    let mut lists = Lists::default();
    greedy_with(robot, map, &mut Tree::new(), |robot, map, tree, e| {
        validate(robot, map, (tree, &mut lists), e, prune)
    })
}

/// The lists a validation builds, kept from one exploration to the next: on
/// a star `fixed-epsilon+` tests no hypothesis at all, and allocating room
/// for lists that stayed empty was a sixth of the run.
#[derive(Default)]
struct Lists {
    at: Vec<(u32, u32)>,
    hypotheses: Vec<Half>,
    path: Vec<u32>,
    degrees: Vec<usize>,
    taken: Vec<(usize, usize)>,
}

/// At v_u, just entered by e: tests the hypotheses in order, then augments S.
/// Returns where the robot stands afterwards.
fn validate(
    robot: &mut Robot,
    map: &mut Map,
    (tree, lists): (&mut Tree, &mut Lists),
    e: Half,
    prune: bool,
) -> Result<Pose, Halt> {
    // Test paths run up the search tree rooted at v0, which only changes on
    // an augmentation: one tree serves every hypothesis of this e, and
    // grows on from the last one's.
    tree.sync(map);
    let Lists {
        at,
        hypotheses,
        path,
        degrees,
        taken,
    } = lists;
    if prune {
        hypotheses_of_degree_into(map, tree, robot.degree(), at, hypotheses);
    } else {
        hypotheses_into(map, tree, hypotheses);
    }
    let of = hypotheses.len() as u32;
    // The entry-relative index of the robot's current door 0 at v_u: a retrace
    // comes back by the first door of the last test path, not by e.
    let mut turn = 0;
    for (k, h) in hypotheses.iter().enumerate() {
        test_path_into(map, tree, *h, path, prune.then_some(&mut *degrees));
        robot.test(k as u32 + 1, of, *h, || path.clone())?;
        let verdict = walk(robot, path, turn, prune.then_some(&degrees[..]), taken)?;
        match verdict {
            Ok(()) => {
                robot.note(Event::Confirm)?;
                robot.note(Event::Loop { e, other: *h })?;
                map.join(e, *h);
                // The robot stands at v0, having entered by the path's last
                // door; a path of no crossing leaves it at v_u = v0 turned by
                // `turn` from its entry door b.
                let entered = *path.last().expect("a test path ends with its arrival door");
                let ref_door = if taken.is_empty() {
                    (entered as usize + turn) % map.degree(0)
                } else {
                    entered as usize
                };
                return Ok(Pose { at: 0, ref_door });
            }
            Err(case) => {
                robot.note(Event::Reject {
                    case,
                    after: taken.len() as u32,
                })?;
                if let Some(&(first, _)) = taken.first() {
                    retrace(robot, taken)?;
                    turn = first;
                }
            }
        }
    }
    let degree = robot.degree();
    robot.note(Event::NonLoop {
        degree: degree as u32,
    })?;
    let v = map.add_vertex(e, degree);
    Ok(Pose {
        at: v,
        ref_door: turn,
    })
}

/// U (which no longer holds e) ordered by test path length, then map ids,
/// `tree` grown whole first.
pub(super) fn hypotheses(map: &Map, tree: &mut Tree) -> Vec<Half> {
    let mut u = Vec::new();
    hypotheses_into(map, tree, &mut u);
    u
}

/// [`hypotheses`] into `u`.
fn hypotheses_into(map: &Map, tree: &mut Tree, u: &mut Vec<Half>) {
    tree.grow(map, |_, _| false);
    u.clear();
    u.extend(map.u());
    // `u()` is already in map-id order and the sort is stable.
    u.sort_by_key(|h| tree.depth(h.v as usize));
}

/// The hypotheses whose v'_k has degree `d`, in the order of [`hypotheses`]
/// (the others are what the degree rule drops), into `u`, with `tree`
/// holding the tree rooted at v0 as far as their test paths need and `at`
/// for room (a robot asks on every exploration, so it keeps both). U is
/// listed from the vertices with an open door, an index, not from S, and the
/// tree stops growing once it has reached them all (with none, it is not
/// grown): an augmentation then costs what its hypotheses need, not O(|S|).
pub(super) fn hypotheses_of_degree_into(
    map: &Map,
    tree: &mut Tree,
    d: usize,
    at: &mut Vec<(u32, u32)>,
    u: &mut Vec<Half>,
) {
    // A vertex is a hypothesis's iff it has a door in U and degree d: read
    // off the map as the search discovers it, not looked up in a list.
    let of_degree = |v: usize| map.degree(v) == d;
    at.clear();
    u.clear();
    for &v in map.vertices_with_open().iter() {
        if of_degree(v as usize) {
            at.push((0, v));
        }
    }
    if at.is_empty() {
        return;
    }
    // The tree may have reached some already, v0 always.
    let mut left = at
        .iter()
        .filter(|&&(_, v)| tree.depth(v as usize).is_none())
        .count();
    if left > 0 {
        tree.grow(map, |w, _| {
            if of_degree(w) && map.has_open(w) {
                left -= 1;
            }
            left == 0
        });
    }
    for (depth, v) in at.iter_mut() {
        *depth = tree
            .depth(*v as usize)
            .expect("S is connected: the tree reached every vertex it waited for");
    }
    // By test path length, then map id and door, as in `hypotheses`.
    at.sort_unstable();
    u.reserve(2 * at.len());
    for &(_, v) in at.iter() {
        u.extend(map.open_doors(v as usize).map(|b| Half::new(v as usize, b)));
    }
}

/// The test path of h' = (v'_k, b): relative doors along the shortest S-path
/// from v'_k to v0, the first relative to b, then the arrival door at v0
/// relative to the string's direction.
///
/// The string points at map door 0 of v0, so "relative to the string" of a
/// map door t of v0 is (t - 0) mod d(v0) = t. On arrival the robot senses the
/// string at relative door s (relative to its entry door), so it entered by
/// the map door (d(v0) - s) mod d(v0): the test passes iff that equals t.
pub(super) fn test_path(map: &Map, tree: &Tree, h: Half) -> Vec<u32> {
    let mut path = Vec::new();
    test_path_into(map, tree, h, &mut path, None);
    path
}

/// [`test_path`] into `path`; with `degrees`, also the degree S gives each
/// vertex of the path, v'_k first and v0 last (what `fixed-epsilon+` checks
/// on the way), read on the same walk up the tree.
pub(super) fn test_path_into(
    map: &Map,
    tree: &Tree,
    h: Half,
    path: &mut Vec<u32>,
    mut degrees: Option<&mut Vec<usize>>,
) {
    let from = h.v as usize;
    let mut entered = h.door as usize;
    path.clear();
    path.reserve(tree.depth(from).map_or(0, |d| d as usize) + 1);
    if let Some(degrees) = degrees.as_deref_mut() {
        degrees.clear();
        degrees.push(map.degree(from));
    }
    tree.up_from(map, from, |step, arrival| {
        path.push(step_door(map, step, entered) as u32);
        entered = arrival.door as usize;
        if let Some(degrees) = degrees.as_deref_mut() {
            degrees.push(map.degree(arrival.v as usize));
        }
    });
    path.push(entered as u32);
}

/// A test path's step `up` (a tree edge out of up.v towards v0), as a door
/// relative to the map door `entered` by which the walk came into up.v.
/// (`fixed-epsilon*` walks its test paths step by step with it.)
#[inline]
pub(super) fn step_door(map: &Map, up: Half, entered: usize) -> usize {
    let d = map.degree(up.v as usize);
    wrap(up.door as usize + d - entered, d)
}

/// Walks a test path from v_u, whose current door 0 is entry-relative door
/// `turn`, sensing the string before each step and at the end; with
/// `degrees` (`fixed-epsilon+`), a sensed degree other than S's rejects too.
/// The verdict, with each crossing made in `taken`: (its door relative to
/// the entry of the vertex it left, that vertex's sensed degree; at v_u the
/// entry is e's far end).
fn walk(
    robot: &mut Robot,
    path: &[u32],
    turn: usize,
    degrees: Option<&[usize]>,
    taken: &mut Vec<(usize, usize)>,
) -> Result<Result<(), Case>, Halt> {
    let (doors, arrival) = path.split_at(path.len() - 1);
    taken.clear();
    let mut turn = turn;
    let wrong_degree =
        |robot: &Robot, step: usize| degrees.is_some_and(|d| d[step] != robot.degree());
    for (step, &door) in doors.iter().enumerate() {
        let door = door as usize;
        let verdict = if robot.tied_here().is_some() {
            Some(Case::StringEarly)
        } else if wrong_degree(robot, step) {
            Some(Case::Degree)
        } else if door >= robot.degree() {
            Some(Case::NoDoor)
        } else {
            None
        };
        if let Some(case) = verdict {
            return Ok(Err(case));
        }
        let d = robot.degree();
        robot.go(wrap(door + d - turn, d), Intent::Validate)?;
        taken.push((door, d));
        turn = 0;
    }
    let verdict = match robot.tied_here() {
        _ if wrong_degree(robot, doors.len()) => Err(Case::Degree),
        Some(Some(s)) => {
            let d = robot.degree();
            // The entry door counted from the string's door, clockwise.
            let entry = (d + d - s - turn) % d;
            if entry == arrival[0] as usize {
                Ok(())
            } else {
                Err(Case::WrongEnd)
            }
        }
        _ => Err(Case::WrongEnd),
    };
    Ok(verdict)
}

/// Crosses back the steps actually taken, last first, to v_u.
pub(super) fn retrace(robot: &mut Robot, taken: &[(usize, usize)]) -> Result<(), Halt> {
    retrace_from(robot, taken, 0, Intent::Retrace)
}

/// As [`retrace`], the way back being relative door `back` at the end, each
/// crossing tagged `intent`.
pub(super) fn retrace_from(
    robot: &mut Robot,
    taken: &[(usize, usize)],
    back: usize,
    intent: Intent,
) -> Result<(), Halt> {
    // At the end of the walk the robot's door 0 is the way back. Coming back
    // into a vertex by the door it was left by, door 0 of its first entry (the
    // way further back) is that door's index turned back.
    let mut came_back_by = back;
    for &(door, degree) in taken.iter().rev() {
        robot.go(came_back_by, intent)?;
        came_back_by = wrap(degree - door, degree);
    }
    Ok(())
}
