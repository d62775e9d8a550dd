//! `fixed-marker` (beyond the paper: the pebble that never moves, the
//! baseline of `fixed-epsilon`). The marker is put down at v0 and stays
//! there; it marks the vertex, not a door, so where `fixed-epsilon` reads
//! the arrival door off the string's direction, this robot must find it.
//!
//! As `fixed-epsilon` (GREEDY; hypotheses h' = (v'_k, b) of U in order of
//! test path length, then map ids; the same test paths, walked from v_u):
//! - marker met before the end of the path (at v_u itself included) ->
//!   reject (case 1); a door the sensed degree does not have -> reject;
//!   no marker at the end -> reject (case 2);
//! - the marker at the end: the robot is at v0, and h' holds iff it came in
//!   by the map door the path says (walking back from there retraces S
//!   exactly to (v'_k, b), and no other way, since every door of the path
//!   is explored). Which door it came in by: first the doors its own walk
//!   allows ([`could_have_come`]: walked back from the door through S, the
//!   sensed degrees and unmarked vertices must fit, and e's far end must be
//!   in U), then probes ([`super::frame`]). The wanted door alone ->
//!   confirm (case 3), loop augmentation; refuted -> reject (case 2),
//!   retrace; the doors of v0 look alike from what S knows -> e is
//!   deferred: the robot retraces to v_u, crosses e back to v_k, where it
//!   knows its frame again, and puts e back in U. It takes the closest edge
//!   not deferred instead, and tries e again after the next augmentation,
//!   when S may tell the doors apart; the hypotheses already refuted for e
//!   are not tested again (what refuted them still holds).
//! - once every edge of U is deferred with S unchanged, each is tried
//!   again thoroughly: where probes through S leave doors alike, the robot
//!   goes back to v0 by a way it knows, measures probes into U from each
//!   doubtful door ([`super::frame`]'s `learn`), comes the first way again
//!   and walks them. When nothing more is learnt it defers e again, going
//!   from v0 to v_k through S. It never guesses: if every edge of U is
//!   deferred in the thorough pass too, a last pass asks again with probes
//!   up to three crossings past S (only runs that stopped before ever get
//!   there, so every other run is unchanged); if every edge is deferred in
//!   that pass too, the run stops with `Halt::Cannot`.
//!   Measured probes go at most three crossings past S, so this is no proof
//!   that it finishes wherever some walk could tell. On clew's enumerated
//!   and planar test worlds it gives up only where `clew mappable --oracle
//!   fixed-marker` finds a twin, so that no robot could finish
//!   (docs/results.md, "What each oracle can map"). Random worlds found one
//!   exception, two rooms joined by eight corridors, where probes to six
//!   crossings would have been needed
//!   (`proptest_maps::fixed_marker_stops_on_a_world_with_no_twin`).
//!
//! All rejected: v_u is new. Probes and the ways of a thorough question
//! are `validate`, like the test path; the way back from a deferred e is
//! `retrace`.

use super::fixed_epsilon::{hypotheses, retrace_from, test_path};
use super::frame::{Doors, Measured, Memory};
use super::nav::{Arrival, DEEPEST, greedy_thorough_from, wrap};
use super::search::Search;
use super::tree::Tree;
use super::{Door, Map, Params, Pose};
use crate::body::{Halt, Robot};
use crate::event::{Case, Event, Half, Intent};
use std::collections::HashMap;

/// How many crossings past S the probes of the last level go.
const DEEP_PROBES: usize = 3;

pub fn run(robot: &mut Robot, _: Params) -> Result<Map, Halt> {
    let map = Map::new(robot.degree());
    robot.place_marker()?;
    go_on(robot, map, Pose::start())
}

/// Puts the marker down at v0, where the robot stands (as `pose` says),
/// and goes on from S as this robot does: where `marker` hands over.
pub(super) fn go_on_placed(robot: &mut Robot, map: Map, pose: Pose) -> Result<Map, Halt> {
    robot.place_marker()?;
    go_on(robot, map, pose)
}

/// GREEDY with this robot's validation from S and a pose the robot knows,
/// the marker lying at v0.
fn go_on(robot: &mut Robot, map: Map, pose: Pose) -> Result<Map, Halt> {
    let mut tree = Tree::new();
    let mut measured = Measured::default();
    // A hypothesis refuted for e stays refuted when e is tried again.
    let mut refuted: HashMap<Half, Vec<Half>> = HashMap::new();
    greedy_thorough_from(robot, map, pose, |robot, map, e, level| {
        // Level 1 probes one or two crossings past S; the last level, met
        // only where the robot would otherwise stop, goes deeper.
        measured.deepest = if level >= DEEPEST { DEEP_PROBES } else { 2 };
        let measured = (level > 0).then_some(&mut measured);
        let refuted = refuted.entry(e).or_default();
        validate(robot, map, &mut tree, (e, refuted), measured)
    })
}

fn validate(
    robot: &mut Robot,
    map: &mut Map,
    tree: &mut Tree,
    (e, refuted): (Half, &mut Vec<Half>),
    mut thorough: Option<&mut Measured>,
) -> Result<Arrival, Halt> {
    tree.sync(map);
    let mut hypotheses = hypotheses(map, tree);
    hypotheses.retain(|h| !refuted.contains(h));
    let of = hypotheses.len() as u32;
    let d0 = map.degree(0);
    // The entry-relative index of the robot's door 0 at v_u.
    let mut turn = 0;
    for (k, &h) in hypotheses.iter().enumerate() {
        let path = test_path(map, tree, h);
        robot.test(k as u32 + 1, of, h, || path.clone())?;
        let (doors, arrival) = path.split_at(path.len() - 1);
        let mut taken = Vec::with_capacity(doors.len());
        let mut verdict = None;
        for &door in doors {
            let (door, d) = (door as usize, robot.degree());
            if robot.marker_here() {
                verdict = Some(Case::StringEarly);
                break;
            }
            if door >= d {
                verdict = Some(Case::NoDoor);
                break;
            }
            let t = if taken.is_empty() { turn } else { 0 };
            robot.go(wrap(door + d - t, d), Intent::Validate)?;
            taken.push((door, d));
        }
        // The relative door back along the last crossing (or, at v_u, the
        // entry-relative turn of door 0 added to `turn`).
        let mut back = 0;
        if verdict.is_none() && !robot.marker_here() {
            verdict = Some(Case::WrongEnd);
        } else if verdict.is_none() {
            let ways = Doors {
                map,
                at: 0,
                marker: 0,
                via: None,
            };
            let wanted = if taken.is_empty() {
                (arrival[0] as usize + turn) % d0
            } else {
                arrival[0] as usize
            };
            // At v_u itself, the robot's door 0 is entry-relative `turn`.
            let shift = if taken.is_empty() { turn } else { 0 };
            let mut xs = (0..d0)
                .filter(|&x| could_have_come(map, &taken, x))
                .map(|x| (x + shift) % d0)
                .collect();
            let mut memory = Memory::default();
            let (mut found, b) = ways.identify(robot, &mut xs, wanted, 0, &mut memory)?;
            back = b;
            if let (None, Some(measured)) = (found, thorough.as_deref_mut()) {
                let asked = Asked {
                    e,
                    taken: &taken,
                    turn,
                    wanted,
                };
                match asked.again(robot, &ways, back, &mut xs, (&mut memory, measured))? {
                    Thorough::Answer(yes, b) => (found, back) = (Some(yes), b),
                    // At v0, its frame known: straight to v_k through S.
                    Thorough::Undecided(mut pose) => {
                        robot.note(Event::Defer { e })?;
                        // Met only where the robot would otherwise stop.
                        Search::new().go_to(
                            robot,
                            map,
                            &mut pose,
                            e.v as usize,
                            Intent::Retrace,
                        )?;
                        return Ok(Arrival::Deferred(pose));
                    }
                }
            }
            // The map door the robot's door 0 now is, if h' holds.
            let now = (wanted + d0 - back) % d0;
            match found {
                Some(true) => {
                    robot.note(Event::Confirm)?;
                    robot.note(Event::Loop { e, other: h })?;
                    map.join(e, h);
                    return Ok(Arrival::Known(Pose {
                        at: 0,
                        ref_door: now,
                    }));
                }
                Some(false) => verdict = Some(Case::WrongEnd),
                None => {
                    robot.note(Event::Defer { e })?;
                    return back_to_v_k(robot, &taken, (back, turn), e, Intent::Retrace)
                        .map(Arrival::Deferred);
                }
            }
        }
        let case = verdict.expect("rejected");
        robot.note(Event::Reject {
            case,
            after: taken.len() as u32,
        })?;
        refuted.push(h);
        turn = back_to_v_u(robot, &taken, (back, turn), Intent::Retrace)?;
    }
    let degree = robot.degree();
    robot.note(Event::NonLoop {
        degree: degree as u32,
    })?;
    let v = map.add_vertex(e, degree);
    Ok(Arrival::Known(Pose {
        at: v,
        ref_door: turn,
    }))
}

/// Whether the robot, at v0 after the walk `taken` from v_u, can have come
/// in by map door x, given what it sensed on the way. Walked back from x
/// through S, the walk must meet the degrees it sensed and no marker; and
/// if it stays in S to the end, it names v_u and e's far end there, which
/// must be a door in U (e is not explored, and it is not its own far end).
/// At v_u itself (no walk), x is the entry door, which must be in U.
fn could_have_come(map: &Map, taken: &[(usize, usize)], x: usize) -> bool {
    let (mut v, mut r, mut rel) = (0, x, 0);
    for &(door, degree) in taken.iter().rev() {
        let t = wrap(r + rel, map.degree(v));
        let Some(to) = map.target(Half::new(v, t)) else {
            // Beyond S: nothing more is known.
            return true;
        };
        let w = to.v as usize;
        if w == 0 || map.degree(w) != degree {
            return false;
        }
        (v, r, rel) = (w, to.door as usize, wrap(degree - door, degree));
    }
    let far = Half::new(v, (r + rel) % map.degree(v));
    map.door(far) == Door::Open
}

/// Crosses back the steps `taken` (the way back at their end being
/// relative door `back`) to v_u, each crossing tagged `intent`; returns the
/// new entry-relative index of the robot's door 0 there, `turn` being the
/// one before the walk.
fn back_to_v_u(
    robot: &mut Robot,
    taken: &[(usize, usize)],
    (back, turn): (usize, usize),
    intent: Intent,
) -> Result<usize, Halt> {
    if let Some(&(first, _)) = taken.first() {
        retrace_from(robot, taken, back, intent)?;
        Ok(first)
    } else {
        let d = robot.degree();
        Ok((turn + d - back) % d)
    }
}

/// Crosses back the steps `taken` to v_u (as [`back_to_v_u`]) and then e
/// to v_k, where the robot knows its frame again.
fn back_to_v_k(
    robot: &mut Robot,
    taken: &[(usize, usize)],
    frame: (usize, usize),
    e: Half,
    intent: Intent,
) -> Result<Pose, Halt> {
    let turn = back_to_v_u(robot, taken, frame, intent)?;
    // Door 0 of v_u's first entry leads back along e.
    let d = robot.degree();
    robot.go((d - turn) % d, intent)?;
    Ok(Pose {
        at: e.v as usize,
        ref_door: e.door as usize,
    })
}

/// How a thorough question ended.
enum Thorough {
    /// Whether the robot came in by `wanted`, and the relative door that is
    /// now door 0 of the frame of xs (the robot back where it asked).
    Answer(bool, usize),
    /// Nothing more was learnt; the robot stands at v0, as the pose says.
    Undecided(Pose),
}

/// The question the marker could not answer from S: the robot came to v0
/// along `taken` from v_u (whose door 0 was entry-relative `turn`), and
/// is its door 0 `wanted`?
struct Asked<'t> {
    e: Half,
    taken: &'t [(usize, usize)],
    turn: usize,
    wanted: usize,
}

impl Asked<'_> {
    /// Asks again, thoroughly: the robot goes back to v0 by a way it knows
    /// (v_u, across e, through S), measures probes into U from each door
    /// left ([`Doors::learn`]), comes the first way again (across e, along
    /// `taken`) and walks them; until the answer is known or nothing more
    /// is learnt. `back` is the relative door that is door 0 of the frame
    /// of `xs`.
    fn again(
        &self,
        robot: &mut Robot,
        ways: &Doors,
        mut back: usize,
        xs: &mut Vec<usize>,
        (memory, measured): (&mut Memory, &mut Measured),
    ) -> Result<Thorough, Halt> {
        let (map, (v_k, a)) = (ways.map, (self.e.v as usize, self.e.door as usize));
        let mut nav = Search::new();
        loop {
            // Still asking: the way back is validation, not retrace.
            let frame = (back, self.turn);
            let mut pose = back_to_v_k(robot, self.taken, frame, self.e, Intent::Validate)?;
            nav.go_to(robot, map, &mut pose, 0, Intent::Validate)?;
            if !ways.learn(robot, &mut pose, (xs, self.wanted), memory, measured)? {
                return Ok(Thorough::Undecided(pose));
            }
            nav.go_to(robot, map, &mut pose, v_k, Intent::Validate)?;
            robot.go(pose.relative(map, a), Intent::Validate)?;
            for &(door, _) in self.taken {
                robot.go(door, Intent::Validate)?;
            }
            // Door 0 of the frame of xs: the arrival, or at v_u itself the
            // entry-relative door `turn`.
            let d = robot.degree();
            let frame = if self.taken.is_empty() {
                (d - self.turn) % d
            } else {
                0
            };
            let (found, b) = ways.identify(robot, xs, self.wanted, frame, memory)?;
            back = b;
            if let Some(yes) = found {
                return Ok(Thorough::Answer(yes, back));
            }
        }
    }
}
