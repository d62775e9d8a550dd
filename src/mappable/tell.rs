//! Section III's question for every oracle: could a robot with this oracle
//! tell A (from one start) from B (from another)? `clew distinguish
//! --oracle NAME`.
//!
//! - No oracle, a fixed marker, a fixed ε string: partition refinement on
//!   (room, entry port) states, the oracle sensed as a mark that never
//!   moves ([`crate::distinguish::Mark`]); the witness is the shortest walk
//!   of relative doors.
//! - A movable marker: refinement on (room, entry port, marker) states
//!   ([`super::pebble`]); the witness is the shortest walk of doors, puts
//!   and takes.
//! - The strings that can be carried (a movable ε string, knots, strings of
//!   the circumference or of l edges): their algorithms map every world, so
//!   A and B are indistinguishable iff they are isomorphic (rooted). The
//!   witness is that algorithm's own run: it takes the same actions in both
//!   worlds until it senses something different, and its first differing
//!   event shows what.

use super::Oracle;
use super::pebble::Pebble;
use crate::algo::Choice;
use crate::distinguish::{Mark, Refinement, Start};
use crate::event::Event;
use crate::world::World;
use std::sync::Arc;

/// The answer: alike or not, in words.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Told {
    pub alike: bool,
    pub explain: String,
}

fn list<T: std::fmt::Display>(xs: &[T]) -> String {
    xs.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Decides it; `length` is the string length for the `bounded` oracle.
pub fn tell(
    a: &World,
    sa: Start,
    b: &World,
    sb: Start,
    oracle: Oracle,
    length: Option<u32>,
) -> Result<Told, String> {
    for (name, w, s) in [('A', a, sa), ('B', b, sb)] {
        if s.vertex >= w.n() || s.port >= w.degree(s.vertex).max(1) {
            return Err(format!(
                "world {name} has no start vertex {} port {}",
                s.vertex, s.port
            ));
        }
    }
    match oracle {
        Oracle::Nothing | Oracle::FixedMarker | Oracle::FixedEpsilon => {
            let mark = |s: Start| match oracle {
                Oracle::FixedMarker => Some(Mark::Vertex(s.vertex)),
                Oracle::FixedEpsilon => Some(Mark::Door {
                    vertex: s.vertex,
                    port: s.port,
                }),
                _ => None,
            };
            let r = Refinement::marked(a, b, [mark(sa), mark(sb)]).map_err(|e| e.to_string())?;
            let (s, t) = (
                r.state(0, sa).map_err(|e| e.to_string())?,
                r.state(1, sb).map_err(|e| e.to_string())?,
            );
            Ok(match r.walk(s, t) {
                None => Told {
                    alike: true,
                    explain: format!(
                        "indistinguishable: partition refinement on the (vertex, entry port) \
                         states of both worlds, sensing the degree{}, is stable with {} classes, \
                         and the two starts share one",
                        match oracle {
                            Oracle::FixedMarker => " and the marker at the start",
                            Oracle::FixedEpsilon => " and the string's direction at the start",
                            _ => "",
                        },
                        r.classes()
                    ),
                },
                Some((walk, sensed, x, y)) => Told {
                    alike: false,
                    explain: if walk.is_empty() {
                        format!("distinguished at the start: {x} in A, {y} in B")
                    } else {
                        format!(
                            "distinguished by the walk of relative doors [{}] ({} steps): the \
                             robot senses the same in both on the way ({}), then {x} in A and \
                             {y} in B",
                            list(&walk),
                            walk.len(),
                            sensed
                                .iter()
                                .map(|s| s.to_string())
                                .collect::<Vec<_>>()
                                .join("; ")
                        )
                    },
                },
            })
        }
        Oracle::Marker => {
            if a.m() == 0 || b.m() == 0 {
                let alike = a.m() == b.m();
                return Ok(Told {
                    alike,
                    explain: if alike {
                        "indistinguishable: one room with no door in both".into()
                    } else {
                        "distinguished at the start: one world is one room with no door".into()
                    },
                });
            }
            let p = Pebble::new(a, b).map_err(|e| e.to_string())?;
            let s = p.state(0, sa.vertex, sa.port, None);
            let t = p.state(1, sb.vertex, sb.port, None);
            Ok(match p.walk(s, t) {
                None => Told {
                    alike: true,
                    explain: "indistinguishable: partition refinement on the (vertex, entry port, \
                              where the marker is) states of both worlds puts the two starts, \
                              the marker carried, in one class"
                        .into(),
                },
                Some((walk, _, x, y)) => Told {
                    alike: false,
                    explain: if walk.is_empty() {
                        format!("distinguished at the start: {x} in A, {y} in B")
                    } else {
                        format!(
                            "distinguished by the actions [{}] ({} steps): then {x} in A and {y} \
                             in B",
                            list(&walk),
                            walk.len()
                        )
                    },
                },
            })
        }
        Oracle::MovableEpsilon | Oracle::Knots | Oracle::Circumference | Oracle::Bounded => {
            let (name, length) = match oracle {
                Oracle::MovableEpsilon => ("movable-epsilon", None),
                Oracle::Knots => ("knots-door", None),
                Oracle::Circumference => ("circumference", None),
                _ => ("bounded", Some(length.unwrap_or(1))),
            };
            by_run(a, sa, b, sb, name, length)
        }
    }
}

/// The longest run compared, in events.
const MAX_EVENTS: usize = 20_000_000;

fn by_run(
    a: &World,
    sa: Start,
    b: &World,
    sb: Start,
    name: &str,
    length: Option<u32>,
) -> Result<Told, String> {
    let choice = Choice::new(name, length)?;
    let mut events: [Vec<Event>; 2] = [Vec::new(), Vec::new()];
    for (i, (w, s)) in [(a, sa), (b, sb)].into_iter().enumerate() {
        let w = w.with_start(s.vertex, s.port).map_err(|e| e.to_string())?;
        let max = (MAX_EVENTS / 4) as u64;
        let out = crate::run::run(&Arc::new(w), &choice, Some(max), &mut events[i]);
        if let Some(h) = out
            .halt
            .filter(|h| !matches!(h, crate::body::Halt::Cannot(_)))
        {
            return Err(format!("{} stopped: {h}", choice.label()));
        }
    }
    let first = events[0].iter().zip(&events[1]).position(|(x, y)| x != y);
    let first = first
        .or((events[0].len() != events[1].len()).then(|| events[0].len().min(events[1].len())));
    let Some(k) = first else {
        return Ok(Told {
            alike: true,
            explain: format!(
                "indistinguishable: {} maps every world and behaves the same in both, event for \
                 event ({} events), so the two are isomorphic as rooted embedded graphs",
                choice.label(),
                events[0].len()
            ),
        });
    };
    let actions: Vec<String> = events[0][..k].iter().filter_map(physical).collect();
    let show = |e: Option<&Event>| e.map_or("the end of the run".to_string(), |e| format!("{e:?}"));
    Ok(Told {
        alike: false,
        explain: format!(
            "distinguished: {} takes the same {} actions in both ([{}]), and its next event is {} \
             in A but {} in B",
            choice.label(),
            actions.len(),
            actions.join(", "),
            show(events[0].get(k)),
            show(events[1].get(k)),
        ),
    })
}

/// A physical event as an action word.
fn physical(e: &Event) -> Option<String> {
    Some(match e {
        Event::Go { door, .. } => format!("go {door}"),
        Event::Rewind { door } => format!("rewind {door}"),
        Event::Refused { door } => format!("refused {door}"),
        Event::Tie { door: Some(d) } => format!("tie at {d}"),
        Event::Tie { door: None } => "tie".into(),
        Event::Untie => "untie".into(),
        Event::Drop => "drop".into(),
        Event::PickUp => "pick up".into(),
        Event::Knot { id, door } => match door {
            Some(d) => format!("knot {id} at {d}"),
            None => format!("knot {id}"),
        },
        Event::PlaceMarker => "put".into(),
        Event::TakeMarker => "take".into(),
        _ => return None,
    })
}
