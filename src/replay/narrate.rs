//! Events in words, for the stepper's log and for any text export (the
//! observer state as text is `describe.rs`). The words
//! use the robot's own numbering (map vertices, relative doors), so they read
//! the same in a live run and in a replay.

use super::Observer;
use crate::event::{Case, Event, Intent};
use crate::store::Storage;

/// A step is a crossing everywhere, so a rejection counts its crossings.
fn steps(n: u32) -> &'static str {
    if n == 1 { "crossing" } else { "crossings" }
}

/// One event of a run of `algorithm` in words, reading its hypotheses as
/// that algorithm narrates them: the touring robots (`movable-epsilon`,
/// `movable-epsilon+`, `marker`) test places (h.door means nothing there,
/// and the path is a move to the candidate), the others half-edges; the
/// pebble robots look for the marker, not the string.
pub fn narrate_for<S: Storage>(event: &Event, before: &Observer<S>, algorithm: &str) -> String {
    let pebble = crate::algo::named(algorithm).is_some_and(|a| a.pebble);
    let oracle = if pebble { "marker" } else { "string" };
    let act = before.activity();
    if !matches!(algorithm, "movable-epsilon" | "movable-epsilon+" | "marker") {
        // `fixed-marker` past its test path's doors: at v0, probing (or
        // on its way to measure probes from a door it knows).
        let probing = act.hypothesis.as_ref().is_some_and(|h| {
            h.outcome.is_none() && h.progress as usize >= h.path.len().saturating_sub(1)
        });
        if let Event::Go {
            door,
            intent: Intent::Validate,
        } = event
            && pebble
            && probing
        {
            return format!(
                "cross door {door} (validate: which door of v0 did the robot come in by?)"
            );
        }
        return narrate_in(event, before, oracle);
    }
    let place = || act.hypothesis.as_ref().map(|h| h.h.v);
    match event {
        Event::Test { k, of, h, path } => {
            let doors: Vec<String> = path.iter().map(u32::to_string).collect();
            if path.is_empty() {
                format!("h{k} of {of}: is v_u v{}? look for the {oracle} here", h.v)
            } else {
                format!(
                    "h{k} of {of}: is v_u v{}? go [{}] and look for the {oracle}",
                    h.v,
                    doors.join(" ")
                )
            }
        }
        Event::Reject { case, .. } => match place() {
            Some(v) => format!(
                "h = v{v} rejected: no {oracle} there (case {})",
                case.number()
            ),
            None => format!("rejected: no {oracle} there"),
        },
        Event::Confirm => match place() {
            Some(v) => format!("h = v{v} confirmed: the {oracle} is here, v_u is v{v}"),
            None => format!("confirmed: the {oracle} is here"),
        },
        // `marker` has found v_u; which of its doors e came in by is next.
        Event::Go {
            door,
            intent: Intent::Validate,
        } if pebble
            && act.e.is_some()
            && act.hypothesis.as_ref().is_some_and(|h| h.outcome.is_some()) =>
        {
            format!("cross door {door} (validate: which door of v_u is e's far end?)")
        }
        _ => narrate_in(event, before, oracle),
    }
}

/// One event in words. `before` is the observer state just before the event
/// (it supplies the hypothesis a rejection refers to, and the number a new
/// vertex gets).
pub fn narrate<S: Storage>(event: &Event, before: &Observer<S>) -> String {
    narrate_in(event, before, "string")
}

/// [`narrate`], the oracle searched for being called `oracle`.
fn narrate_in<S: Storage>(event: &Event, before: &Observer<S>, oracle: &str) -> String {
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
        // The path's last door is not walked: it is the door of v0 the
        // robot should come in by.
        Event::Test { k, of, h, path } => match path.split_last() {
            Some((arrive, [])) => format!("h{k} of {of} = {h}: no walk → in by (v0, {arrive})"),
            Some((arrive, walk)) => {
                let doors: Vec<String> = walk.iter().map(u32::to_string).collect();
                format!(
                    "h{k} of {of} = {h}: walk [{}] → in by (v0, {arrive})",
                    doors.join(" ")
                )
            }
            None => format!("h{k} of {of} = {h}"),
        },
        Event::Reject { case, after } => {
            let why = match case {
                Case::StringEarly => format!("{oracle} met after {after} {}", steps(*after)),
                Case::WrongEnd => format!(
                    "no {oracle}, or the wrong arrival door, after {after} {}",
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
        Event::Visit { v } => format!("head for v{v} to look for the {oracle}"),
        Event::NonLoop { degree } => format!(
            "non-loop: v_u is new, v{} ({})",
            before.map().n(),
            super::count(*degree, "door", "doors")
        ),
        Event::Loop { e, other } => format!("loop: e = {e} ~ {other}"),
        Event::Recognise { v } => format!("knot read: v_u is v{v}"),
        Event::Defer { e } => {
            format!("e = {e} goes back to U: its far end cannot be told yet; other edges first")
        }
        Event::Done => format!(
            "done: U is empty, S has {}, {}",
            super::count(before.map().n() as u64, "vertex", "vertices"),
            super::count(before.map().m() as u64, "edge", "edges")
        ),
        Event::Note { text } => format!("note: {}", crate::text::echo(text)),
    }
}
