//! Events in words, for the stepper's log and for any text export (the
//! observer state as text is `describe.rs`). The words
//! use the robot's own numbering (map vertices, relative doors), so they read
//! the same in a live run and in a replay.

use super::Observer;
use crate::event::{Case, Event};

fn steps(n: u32) -> &'static str {
    if n == 1 { "step" } else { "steps" }
}

/// One event of a run of `algorithm` in words, reading its hypotheses as
/// that algorithm narrates them: `movable-epsilon` tests places (h.door means
/// nothing there, and its path is a move to the candidate), the others
/// half-edges.
pub fn narrate_for(event: &Event, before: &Observer, algorithm: &str) -> String {
    if algorithm != "movable-epsilon" {
        return narrate(event, before);
    }
    let act = before.activity();
    let place = || act.hypothesis.as_ref().map(|h| h.h.v);
    match event {
        Event::Test { k, of, h, path } => {
            let doors: Vec<String> = path.iter().map(u32::to_string).collect();
            if path.is_empty() {
                format!("h{k} of {of}: is v_u v{}? look for the string here", h.v)
            } else {
                format!(
                    "h{k} of {of}: is v_u v{}? go [{}] and look for the string",
                    h.v,
                    doors.join(" ")
                )
            }
        }
        Event::Reject { case, .. } => match place() {
            Some(v) => format!(
                "h = v{v} rejected: no string there (case {})",
                case.number()
            ),
            None => "rejected: no string there".to_string(),
        },
        Event::Confirm => match place() {
            Some(v) => format!("h = v{v} confirmed: the string is here, v_u is v{v}"),
            None => "confirmed: the string is here".to_string(),
        },
        _ => narrate(event, before),
    }
}

/// One event in words. `before` is the observer state just before the event
/// (it supplies the hypothesis a rejection refers to, and the number a new
/// vertex gets).
pub fn narrate(event: &Event, before: &Observer) -> String {
    let act = before.activity();
    let hypothesis = || match &act.hypothesis {
        Some(h) => format!("h{} = {}", h.k, h.h),
        None => "the hypothesis".to_string(),
    };
    match event {
        Event::Go { door, intent } => format!("cross door {door} ({})", intent.name()),
        Event::Rewind { door } => format!("rewind by door {door}, picking up string"),
        Event::Refused { door } => format!("door {door} refused: the string is all out"),
        Event::Tie { door: Some(d) } => format!("tie the string here, pointing at door {d}"),
        Event::Tie { door: None } => "tie the string here".to_string(),
        Event::Untie => "untie the string".to_string(),
        Event::Drop => "drop the free end here".to_string(),
        Event::PickUp => "pick up the free end".to_string(),
        Event::Knot { id, door: Some(d) } => format!("tie knot #{id} next to door {d}"),
        Event::Knot { id, door: None } => format!("tie plain knot #{id}"),
        Event::PlaceMarker => "put the marker down here".to_string(),
        Event::TakeMarker => "pick the marker up".to_string(),
        Event::Explore { e } => format!("explore e = {e}"),
        Event::Test { k, of, h, path } => {
            let doors: Vec<String> = path.iter().map(u32::to_string).collect();
            format!("h{k} of {of} = {h}: test path [{}]", doors.join(" "))
        }
        Event::Reject { case, after } => {
            let why = match case {
                Case::StringEarly => format!("string met after {after} {}", steps(*after)),
                Case::WrongEnd => format!(
                    "no string, or the wrong arrival door, after {after} {}",
                    steps(*after)
                ),
                Case::NoDoor => format!("a door is missing after {after} {}", steps(*after)),
                Case::Degree => format!(
                    "a sensed degree contradicts S after {after} {}",
                    steps(*after)
                ),
            };
            format!("{} rejected: {why} (case {})", hypothesis(), case.number())
        }
        Event::Confirm => match &act.hypothesis {
            Some(h) => format!("h{} = {} confirmed (case 3): v_u is v{}", h.k, h.h, h.h.v),
            None => "hypothesis confirmed (case 3)".to_string(),
        },
        Event::Visit { v } => format!("head for v{v} to look for the string"),
        Event::NonLoop { degree } => format!(
            "non-loop: v_u is new, v{} ({degree} door{})",
            before.map().n(),
            if *degree == 1 { "" } else { "s" }
        ),
        Event::Loop { e, other } => format!("loop: e = {e} ~ {other}"),
        Event::Recognise { v } => format!("knot read: v_u is v{v}"),
        Event::Defer { e } => {
            format!("e = {e} goes back to U: its far end cannot be told yet; other edges first")
        }
        Event::Done => format!(
            "done: U is empty, S has {} vertices, {} edges",
            before.map().n(),
            before.map().m()
        ),
    }
}
