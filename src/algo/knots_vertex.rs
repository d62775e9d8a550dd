//! `knots-vertex` (III.B-1, the first approach, O(m)): an unbounded string
//! tied at v0 and played out on every crossing, never rewound, with a plain
//! knot at v0 and at each new vertex. The knot answers place validation on
//! arrival; back-link validation takes one step to a stringed neighbour.
//!
//! On entering a knotted vertex y by e = (v_k, a), the robot crosses relative
//! door i, the first door clockwise from the entry door with string along it,
//! reads the knot z beyond, and stays there. The search for i starts at 1:
//! door 0 is the entry door itself, which always carries the segment just
//! laid and leads back to v_k, so it could never tell two doors of y apart.
//! Every door of y that was crossed has string (nothing is ever rewound), so
//! such an i always exists. When e is a self-loop at y, door i may be e's own
//! other end, door a, which leads back into y. The entry door is the door r
//! of y in U for which map door (r + i) mod d of y leads to z, or is e's own
//! door a when e is a self-loop at y and z = y. The rule is applied as
//! written: that doors r + 1 .. r + i - 1 carry no string is not used to
//! narrow the choice (that pruning would be a separate algorithm). The step
//! is back-link validation and is tagged `validate`. It is taken even when y
//! has a single door in U
//! (MODEL.md §5: it always crosses). If not exactly one r fits (two doors of
//! y to the same neighbour, e.g. parallel edges), a plain knot cannot tell
//! them apart and the run stops with [`Halt::Cannot`] instead of guessing.
//!
//! Strategy: GREEDY, the closest edge from U. The robot stays where it
//! arrives (MODEL.md §5), which after the step is z: it does not cross back
//! to y, since nothing in MODEL.md or the paper asks for that crossing.
//! (An earlier reading crossed back; the independent reference in
//! `tests/reference/` settles on this one, `--probe-return` there is the other.)

use super::knots::{knot_here, tie_knot};
use super::map::Door;
use super::nav::{greedy, wrap};
use super::{Map, Params, Pose};
use crate::body::{Halt, Robot};
use crate::event::{Event, Half, Intent};

pub fn run(robot: &mut Robot, _: Params) -> Result<Map, Halt> {
    robot.tie(None)?;
    let map = Map::new(robot.degree());
    tie_knot(robot, 0, None)?;
    greedy(robot, map, arrive)
}

/// On arrival at v_u by e: place validation by the knot, back-link
/// validation by the knot one stringed door further.
fn arrive(robot: &mut Robot, map: &mut Map, e: Half) -> Result<Pose, Halt> {
    let d = robot.degree();
    let Some((y, _)) = knot_here(robot, map)? else {
        tie_knot(robot, map.n(), None)?;
        robot.note(Event::NonLoop { degree: d as u32 })?;
        let v = map.add_vertex(e, d);
        return Ok(Pose { at: v, ref_door: 0 });
    };
    robot.note(Event::Recognise { v: y as u32 })?;
    if map.degree(y) != d {
        return Err(Halt::Misuse(format!(
            "map vertex {y} has {} doors but {d} are sensed",
            map.degree(y)
        )));
    }
    let Some(i) = (1..d).find(|&door| robot.segments(door) > 0) else {
        // A known vertex was entered or left before by a door not in U.
        return Err(Halt::Misuse(format!(
            "knots-vertex: map vertex {y} shows no string besides the entry door"
        )));
    };
    robot.go(i, Intent::Validate)?;
    let z = knot_here(robot, map)?.map(|(z, _)| z);
    let Some(z) = z else {
        return Err(Halt::Misuse(format!(
            "knots-vertex: no knot beyond the stringed door {i} of map vertex {y}"
        )));
    };
    let leads_to_z = |r: usize| match map.door(Half::new(y, wrap(r + i, d))) {
        Door::To(t) => t.v as usize == z,
        Door::Taken => e == Half::new(y, wrap(r + i, d)) && z == y,
        Door::Open => false,
    };
    let (mut r, mut twice) = (None, None);
    for door in map.open_doors(y).filter(|&door| leads_to_z(door)) {
        match r {
            None => r = Some(door),
            Some(_) => twice = twice.or(Some(door)),
        }
    }
    // The true entry door always fits: none fitting is a contradiction.
    let Some(r) = r else {
        return Err(Halt::Misuse(format!(
            "knots-vertex: no unexplored door of map vertex {y} has door +{i} leading to map vertex {z}"
        )));
    };
    if let Some(r2) = twice {
        return Err(Halt::Cannot(format!(
            "knots-vertex: the entry door of map vertex {y} is ambiguous: doors {r} and {r2} \
             both have door +{i} leading to map vertex {z}, and a plain knot cannot tell them \
             apart (use knots-door)"
        )));
    }
    let other = Half::new(y, r);
    robot.note(Event::Loop { e, other })?;
    map.join(e, other);
    // The step crossed map door r + i of y, so the robot stands at its far
    // end, entered there by the door that end names.
    let far = map
        .target(Half::new(y, wrap(r + i, d)))
        .expect("door r + i leads to z");
    Ok(Pose {
        at: far.v as usize,
        ref_door: far.door as usize,
    })
}
