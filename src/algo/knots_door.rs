//! `knots-door` (III.B-1): an unbounded string tied at v0 and played out on
//! every crossing, with a knot next to the entry door of each new vertex. A
//! knot names both the place and the door, so neither place nor back-link
//! validation is ever needed: this is plain depth-first search, at most 2m.

use super::knots::{knot_here, start_door, tie_knot};
use super::nav::wrap;
use super::{Map, Params, Pose};
use crate::body::{Halt, Robot};
use crate::event::{Event, Half, Intent};

/// Where the door knot says the robot arrived by e.
pub(super) enum Arrival {
    /// v_u was blank: it is a new map vertex, entered by its door 0.
    New(Pose),
    /// v_u is a known vertex: loop augmentation e ~ (pose.at, pose.ref_door).
    Loop(Pose),
}

pub fn run(robot: &mut Robot, _: Params) -> Result<Map, Halt> {
    robot.tie(None)?;
    let mut map = Map::new(robot.degree());
    // v0 gets a knot next to its door 0 (the start reference).
    tie_knot(robot, 0, start_door(robot))?;
    let mut pose = Pose::start();
    // The depth-first stack of map vertices; each reaches its parent by door 0.
    let mut stack = vec![0usize];
    while !map.u_is_empty() {
        let x = *stack
            .last()
            .expect("the stack holds v0 while U is not empty");
        let Some(a) = map.first_open(x) else {
            // x is saturated: back to its parent.
            stack.pop();
            pose.cross(robot, &map, 0, Intent::Travel)?;
            continue;
        };
        let e = Half::new(x, a);
        map.take(e);
        robot.note(Event::Explore { e })?;
        pose.explore(robot, &map, a)?;
        match arrive(robot, &mut map, e)? {
            Arrival::New(at) => {
                pose = at;
                stack.push(at.at);
            }
            Arrival::Loop(at) => {
                pose = at;
                if !map.u_is_empty() {
                    pose.cross(robot, &map, at.ref_door, Intent::Travel)?;
                }
            }
        }
    }
    robot.note(Event::Done)?;
    Ok(map)
}

/// The door-knot oracle, on arrival at v_u by e: no knot -> v_u is new (knot
/// it next to its entry door, non-loop augmentation); a knot -> it names the
/// vertex y and lies next to y's door 0, which fixes the entry door.
#[inline(always)]
pub(super) fn arrive(robot: &mut Robot, map: &mut Map, e: Half) -> Result<Arrival, Halt> {
    let degree = robot.degree();
    let Some((y, knot_door)) = knot_here(robot, map)? else {
        tie_knot(robot, map.n(), Some(0))?;
        robot.note(Event::NonLoop {
            degree: degree as u32,
        })?;
        let v = map.add_vertex(e, degree);
        return Ok(Arrival::New(Pose { at: v, ref_door: 0 }));
    };
    let Some(knot_door) = knot_door else {
        return Err(Halt::Misuse(
            "a knot without a door: this oracle ties every knot next to one".into(),
        ));
    };
    // The knot lies next to map door 0 of y, `knot_door` doors clockwise of
    // the entry door: the entry door is map door -knot_door.
    let d = map.degree(y);
    let other = Half::new(y, wrap(d - knot_door, d));
    robot.note(Event::Recognise { v: y as u32 })?;
    robot.note(Event::Loop { e, other })?;
    map.join(e, other);
    Ok(Arrival::Loop(Pose {
        at: y,
        ref_door: other.door as usize,
    }))
}
