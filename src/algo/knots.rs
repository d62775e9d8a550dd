//! What the knotted-string algorithms (III.B-1) share: the knot that names
//! each map vertex.
//!
//! The string is unbounded, tied at v0 and played out on every crossing. The
//! robot ties one knot at v0 and one at each new vertex, in discovery order;
//! knot ids are handed out in order too, so the knot of map vertex v has id v
//! and recognising a vertex is an index, not a search.

use super::Map;
use crate::body::{Halt, Robot};

/// Ties the knot of map vertex `v` here, plain or next to `door`.
#[inline]
pub(super) fn tie_knot(robot: &mut Robot, v: usize, door: Option<usize>) -> Result<(), Halt> {
    let id = robot.knot(door)?;
    if id as usize != v {
        return Err(Halt::Misuse(format!(
            "knot {id} tied for map vertex {v}: knots must be tied in discovery order"
        )));
    }
    Ok(())
}

/// The door v0's knot lies next to: door 0, the start reference, when v0 has
/// doors at all (n = 1, m = 0 has none, and nothing ever comes back there).
pub(super) fn start_door(robot: &Robot) -> Option<usize> {
    (robot.degree() > 0).then_some(0)
}

/// The map vertex whose knot is here, with the relative door it lies next to.
// Always inlined: every arrival of a knotted robot reads it, and a call
// returns its answer through memory.
#[inline(always)]
pub(super) fn knot_here(robot: &Robot, map: &Map) -> Result<Option<(usize, Option<usize>)>, Halt> {
    let Some((id, door)) = robot.first_knot_here() else {
        return Ok(None);
    };
    let v = id as usize;
    if v >= map.n() {
        return Err(Halt::Misuse(format!(
            "knot {id} here, but S has only {} vertices",
            map.n()
        )));
    }
    Ok(Some((v, door)))
}
