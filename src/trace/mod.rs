//! Traces: a recorded run that replays exactly with no rerun, on any machine,
//! and can be checked against the current code (`clew verify`).
//!
//! A trace is one RON file holding everything replay needs: the format
//! version, the clew version, the whole scenario, the algorithm with its
//! parameters and seed, the crossing budget, the summary and the event stream,
//! the events as compact tokens (see [`codec`]). A `.ron.gz` name is gzipped.

pub mod codec;
mod info;
mod io;
mod lines;
mod locate;
mod record;
mod stream;
mod verify;

pub use info::Info;
pub use io::{
    File, Locator, MAX_HEAD, MAX_TEXT, from_str, load, load_timeline, read, save, save_checked,
    save_events, to_string, write_atomic,
};
pub use locate::{field as locate_field, locate_event};
pub use record::Recorder;
pub use stream::Stream;
pub use verify::{Recorded, Report, Verdict, check, check_as, check_stream, verify, verify_as};

use crate::algo::Choice;
use crate::event::{Costs, Event};
use crate::replay::Timeline;
use crate::run::{Outcome, run};
use crate::scenario::{Scenario, Spec};
use serde::{Deserialize, Serialize};

/// The trace format this clew writes and reads.
pub const FORMAT: u32 = 1;

/// A recorded run.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    pub format: u32,
    /// The clew version that recorded it.
    pub clew: String,
    pub scenario: Spec,
    pub algorithm: String,
    pub length: Option<u32>,
    /// The algorithm's seed; no algorithm is random yet, so always `None`.
    pub seed: Option<u64>,
    pub max_crossings: Option<u64>,
    pub events: Vec<Event>,
    pub summary: Summary,
}

/// How the recorded run ended.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename = "Summary", deny_unknown_fields)]
pub struct Summary {
    pub crossings: Costs,
    pub total: u64,
    pub hypotheses: u64,
    /// U emptied and the map isomorphic to the world.
    pub correct: bool,
    /// Why the run stopped early, if it did.
    pub halt: Option<String>,
}

impl Summary {
    /// The summary of a run whose sink received every event.
    pub fn of(outcome: &Outcome) -> Summary {
        Summary {
            crossings: outcome.costs,
            total: outcome.costs.total(),
            hypotheses: outcome.hypotheses,
            correct: outcome.correct(),
            halt: halt_text(outcome),
        }
    }

    /// The summary of `events` as received from a run that ended with
    /// `outcome`. A live run stopped by its viewer may have acted once more
    /// than the viewer took (or buffered a few events it never read): the
    /// counts come from the events, so that the trace adds up.
    pub fn from_events(
        events: impl IntoIterator<Item = impl std::borrow::Borrow<Event>>,
        outcome: &Outcome,
    ) -> Summary {
        let mut crossings = Costs::default();
        let mut hypotheses = 0;
        for e in events {
            let e = e.borrow();
            if let Some(intent) = e.intent() {
                crossings.add(intent);
            }
            if matches!(e, Event::Test { .. }) {
                hypotheses += 1;
            }
        }
        Summary::from_counts(crossings, hypotheses, outcome)
    }

    /// The summary of a run from its crossings by intent and its tests.
    pub fn from_counts(crossings: Costs, hypotheses: u64, outcome: &Outcome) -> Summary {
        Summary {
            crossings,
            total: crossings.total(),
            hypotheses,
            correct: outcome.correct(),
            halt: halt_text(outcome),
        }
    }
}

fn halt_text(outcome: &Outcome) -> Option<String> {
    outcome.halt.as_ref().map(|h| h.to_string()).or_else(|| {
        outcome
            .check
            .as_ref()
            .err()
            .map(|m| format!("wrong map: {m}"))
    })
}

/// Crossings by intent, as `explore 3, travel 1, ...`.
pub fn costs_text(c: &Costs) -> String {
    let by: Vec<String> = crate::event::Intent::ALL
        .iter()
        .map(|&i| format!("{} {}", i.name(), c.get(i)))
        .collect();
    by.join(", ")
}

impl std::fmt::Display for Summary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} ({}), {}, ",
            crate::replay::count(self.total, "crossing", "crossings"),
            costs_text(&self.crossings),
            crate::replay::count(self.hypotheses, "hypothesis", "hypotheses")
        )?;
        match (&self.halt, self.correct) {
            (_, true) => write!(f, "correct"),
            (Some(h), false) => write!(f, "not correct: {h}"),
            (None, false) => write!(f, "not correct"),
        }
    }
}

/// A trace that cannot be used: one line, `FILE:LINE:COL: what is wrong; what
/// to do`, the location where known.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{origin}{}: {message}", at.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default())]
pub struct TraceError {
    /// The file, or `trace` for one held in memory.
    pub origin: String,
    /// Line and column (1-based), where known.
    pub at: Option<(usize, usize)>,
    /// The event the error is about, if it is about one.
    pub event: Option<u64>,
    /// The top-level field the error is about (`summary`, `scenario`, ...).
    pub field: Option<&'static str>,
    pub message: String,
}

impl TraceError {
    pub fn new(origin: &str, at: Option<(usize, usize)>, message: impl Into<String>) -> TraceError {
        TraceError {
            origin: origin.to_string(),
            at,
            event: None,
            field: None,
            message: message.into(),
        }
    }

    fn memory(message: impl Into<String>) -> TraceError {
        TraceError::new("trace", None, message)
    }

    fn about(self, field: &'static str) -> TraceError {
        TraceError {
            field: Some(field),
            ..self
        }
    }
}

impl Trace {
    /// The trace of a run; `events` are what its sink received (all of them,
    /// or, for a live run stopped by its viewer, those the viewer took).
    pub fn from_run(
        spec: &Spec,
        choice: &Choice,
        max_crossings: Option<u64>,
        events: Vec<Event>,
        outcome: &Outcome,
    ) -> Trace {
        Trace {
            format: FORMAT,
            clew: env!("CARGO_PKG_VERSION").to_string(),
            scenario: spec.clone(),
            algorithm: choice.trace_name(),
            length: choice.params.length,
            seed: None,
            max_crossings,
            summary: Summary::from_events(&events, outcome),
            events,
        }
    }

    /// Builds the world, runs `choice` on it and records every event.
    pub fn record(
        spec: &Spec,
        choice: &Choice,
        max_crossings: Option<u64>,
    ) -> Result<(Trace, Outcome), TraceError> {
        let scenario = spec.build().map_err(|e| {
            TraceError::memory(format!(
                "scenario `{}` does not build: {e}; fix the scenario",
                spec.name
            ))
        })?;
        let mut events: Vec<Event> = Vec::new();
        let outcome = run(&scenario.world, choice, max_crossings, &mut events);
        let trace = Trace::from_run(spec, choice, max_crossings, events, &outcome);
        Ok((trace, outcome))
    }

    /// The recorded algorithm with its parameters, checked.
    pub fn choice(&self) -> Result<Choice, TraceError> {
        Choice::new(&self.algorithm, self.length)
            .map_err(|e| TraceError::memory(format!("{e} (the trace names it)")).about("algorithm"))
    }

    /// The recorded scenario, built.
    pub fn scenario(&self) -> Result<Scenario, TraceError> {
        self.scenario.build().map_err(|e| {
            TraceError::memory(format!(
                "the recorded scenario `{}` does not build: {e}; the trace was edited or is damaged",
                self.scenario.name
            ))
            .about("scenario")
        })
    }

    /// Crossings among the first `events` events.
    pub fn crossings_before(&self, events: usize) -> u64 {
        self.events[..events.min(self.events.len())]
            .iter()
            .filter(|e| e.is_crossing())
            .count() as u64
    }

    /// The replay timeline. Every event is checked against the world; an event
    /// the world does not allow, or a summary the events do not add up to, is
    /// an error naming the event.
    pub fn timeline(&self) -> Result<Timeline, TraceError> {
        self.build_timeline(self.events.clone())
    }

    /// [`Trace::timeline`] without copying the events.
    pub fn into_timeline(mut self) -> Result<Timeline, TraceError> {
        let events = std::mem::take(&mut self.events);
        self.build_timeline(events)
    }

    fn build_timeline(&self, events: Vec<Event>) -> Result<Timeline, TraceError> {
        let choice = self.choice()?;
        let scenario = self.scenario()?;
        let timeline =
            Timeline::from_events_of(scenario.world, &choice, events).map_err(contradiction)?;
        self.check_summary(timeline.head())?;
        Ok(timeline)
    }

    /// What [`Trace::timeline`] checks (every event against the scenario,
    /// the summary against the events) of events read one at a time (this
    /// trace giving the rest), on one running state: no events held and no
    /// checkpoints. Each event is shown to `each` once checked; the number of
    /// events.
    pub fn check_recorded(
        &self,
        events: verify::Recorded<'_>,
        mut each: impl FnMut(&Event),
    ) -> Result<u64, TraceError> {
        let choice = self.choice()?;
        let scenario = self.scenario()?;
        let mut state: crate::replay::Observer<crate::store::Plain> =
            crate::replay::Observer::for_choice(scenario.world, &choice);
        let mut count = 0;
        for e in events {
            let e = e?;
            state.apply(&e).map_err(contradiction)?;
            each(&e);
            count += 1;
        }
        self.check_summary(&state)?;
        Ok(count)
    }

    /// The summary against the state after every event.
    fn check_summary<S: crate::store::Storage>(
        &self,
        head: &crate::replay::Observer<S>,
    ) -> Result<(), TraceError> {
        let costs = head.body().costs();
        if costs != self.summary.crossings || costs.total() != self.summary.total {
            return Err(TraceError::memory(format!(
                "the summary says {} crossings ({}) but the events make {} ({}); the summary or the events were edited: re-record the trace",
                self.summary.total,
                costs_text(&self.summary.crossings),
                costs.total(),
                costs_text(&costs)
            ))
            .about("summary"));
        }
        let tested = head.activity().hypotheses_tested;
        if tested != self.summary.hypotheses {
            return Err(TraceError::memory(format!(
                "the summary says {} hypotheses but the events test {tested}; the summary or the events were edited: re-record the trace",
                self.summary.hypotheses
            ))
            .about("summary"));
        }
        Ok(())
    }
}

/// A recorded event the scenario does not allow, as an error at that event.
fn contradiction(c: crate::replay::Contradiction) -> TraceError {
    TraceError {
        event: Some(c.index),
        ..TraceError::memory(format!(
            "event {} (`{}`, after {} crossings) contradicts the scenario: {}; the trace was edited or is damaged: re-record it",
            c.index,
            codec::token(&c.event),
            c.crossings,
            c.message
        ))
    }
}
