//! How to read a hypothesis's test path, which differs by algorithm
//! (MODEL.md §5 and each algorithm's notes):
//! - the half-edge testers (`fixed-epsilon`, `fixed-epsilon+`,
//!   `fixed-epsilon*`, `fixed-marker`): relative doors from v_u, written
//!   relative to v_u's original entry door, then the expected arrival door at
//!   v0 (not a crossing: the map door of v0 the walk enters by);
//! - the touring robots (`movable-epsilon`, `movable-epsilon+`, `marker`):
//!   the relative doors of the move from where the robot stands when the
//!   test starts, all crossings.
//!
//! The hypothesis in words lives here too, so that the stepper's Hypothesis
//! panel and `clew trace at` write it the same way.

use super::{Hypothesis, Observer, Timeline, Verdict};
use crate::event::{Case, Event, Half};

/// Whether `algorithm` tests places by touring to them: its hypothesis names
/// a vertex only (h.door means nothing) and its path is a move.
pub fn touring(algorithm: &str) -> bool {
    matches!(algorithm, "movable-epsilon" | "movable-epsilon+" | "marker")
}

/// A test path split into its crossings and the arrival door at the end.
pub fn split_path<'a>(algorithm: &str, path: &'a [u32]) -> (&'a [u32], Option<u32>) {
    match path.split_last() {
        Some((last, rest)) if !touring(algorithm) => (rest, Some(*last)),
        _ => (path, None),
    }
}

/// The hypothesis as the algorithm means it: a half-edge "(v3, 1)", v_u is
/// v3 entered by its map door 1, or for a touring robot a place "v3".
pub fn hypothesis_label(algorithm: &str, h: Half) -> String {
    if touring(algorithm) {
        format!("v{}", h.v)
    } else {
        h.to_string()
    }
}

/// The hypothesis under test in words, in three parts.
pub struct Words {
    /// "h' 2 of 5 = ", the label, ": v_u is v3?".
    pub claim: [String; 3],
    /// "path 1 0 → in by (v0, 1)", or "path: no crossing".
    pub path: String,
    /// The arrival part of `path` (" → in by (v0, 1)"), or nothing.
    pub arrival: String,
    /// Crossings of the path walked, and in all.
    pub walked: usize,
    pub crossings: usize,
    /// "pending", "rejected (case 2): no string / wrong door", ...
    pub outcome: String,
}

pub fn words(algorithm: &str, h: &Hypothesis) -> Words {
    let (crossings, arrival) = split_path(algorithm, &h.path);
    let doors: Vec<String> = crossings.iter().map(u32::to_string).collect();
    let arrival = arrival.map_or(String::new(), |a| {
        format!(" → in by {}", Half { v: 0, door: a })
    });
    let path = if crossings.is_empty() {
        format!("path: no crossing{arrival}")
    } else {
        format!("path {}{arrival}", doors.join(" "))
    };
    let pebble = crate::algo::named(algorithm).is_some_and(|a| a.pebble);
    let oracle = if pebble { "marker" } else { "string" };
    let outcome = match h.outcome {
        None => "pending".to_string(),
        Some(Verdict::Confirmed) => "confirmed (case 3): loop augmentation".to_string(),
        Some(Verdict::Rejected { case, .. }) => format!(
            "rejected (case {}): {}",
            case.number(),
            match case {
                Case::StringEarly => format!("{oracle} met early"),
                Case::WrongEnd if touring(algorithm) => format!("no {oracle} there"),
                Case::WrongEnd => format!("no {oracle} / wrong door"),
                Case::NoDoor => "door missing".to_string(),
                Case::Degree => "degree contradicts S".to_string(),
            }
        ),
    };
    Words {
        claim: [
            format!("h' {} of {} = ", h.k, h.of),
            hypothesis_label(algorithm, h.h),
            format!(": v_u is v{}?", h.h.v),
        ],
        path,
        arrival,
        walked: (h.progress as usize).min(crossings.len()),
        crossings: crossings.len(),
        outcome,
    }
}

pub struct TestPath {
    /// The world vertex and reference port the walk starts from.
    pub start: (usize, usize),
    /// The doors crossed, relative to each vertex's entry door.
    pub crossings: Vec<u32>,
    /// The expected arrival door at the end, when the path has one.
    pub arrival: Option<u32>,
}

/// The test path of the hypothesis under test after `pos` events of a run
/// of `algorithm`, `obs` being the state there.
pub fn test_path(
    algorithm: &str,
    timeline: &Timeline,
    pos: usize,
    obs: &Observer,
) -> Option<TestPath> {
    let h = obs.activity().hypothesis.as_ref()?;
    if !touring(algorithm) {
        let (crossings, arrival) = split_path(algorithm, &h.path);
        return Some(TestPath {
            start: obs.activity().v_u?,
            crossings: crossings.to_vec(),
            arrival,
        });
    }
    // Where the robot stood when the test began.
    let at = timeline.prev_where(pos + 1, |e| matches!(e, Event::Test { .. }))?;
    let body = timeline.at(at).body().clone();
    Some(TestPath {
        start: (body.at(), body.ref_port()),
        crossings: h.path.clone(),
        arrival: None,
    })
}

/// The world edges (a, b) of a test path, walked on the world by relative
/// doors, each with whether it was walked already.
pub fn test_edges(obs: &Observer, t: &TestPath) -> Vec<(usize, usize, bool)> {
    let world = obs.world();
    let progress = obs.activity().hypothesis.as_ref().map_or(0, |h| h.progress);
    let (mut at, mut reference) = t.start;
    let mut out = Vec::new();
    for (i, &door) in t.crossings.iter().enumerate() {
        let d = world.degree(at);
        if door as usize >= d {
            break;
        }
        let end = world.end(at, (reference + door as usize) % d);
        out.push((at, end.vertex, (i as u32) < progress));
        at = end.vertex;
        reference = end.port;
    }
    out
}
