//! `clew verify`: rerun the recorded algorithm on the recorded scenario and
//! compare, event by event, then the summary.

use super::{Summary, Trace, TraceError, codec};
use crate::body::{Halt, Sink};
use crate::event::Event;
use crate::run::run;

/// What a rerun says about a trace.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The same events and the same summary.
    Identical,
    /// The first event that differs: `step` is its index; an event is `None`
    /// where that stream had already ended.
    Diverged {
        step: u64,
        recorded: Option<Event>,
        fresh: Option<Event>,
    },
    /// The same events, but the recorded summary is not what the run ends with.
    SummaryDiffers { recorded: Summary, fresh: Summary },
}

/// Compares the rerun's events with the recorded ones as they come, and stops
/// the rerun at the first difference: verifying an edited trace never waits for
/// a whole run (which, on an edited scenario, could be very long).
struct Compare<'a> {
    recorded: &'a [Event],
    /// The recorded run was stopped by its viewer: stop the rerun where it
    /// ended, so that a saved live run verifies.
    stop_at_end: bool,
    next: usize,
    /// The rerun's event where it first differs.
    diverged: Option<Event>,
}

impl Sink for Compare<'_> {
    fn event(&mut self, event: &Event) -> Result<(), Halt> {
        if self.stop_at_end && self.next == self.recorded.len() {
            return Err(Halt::Stopped);
        }
        if self.recorded.get(self.next) != Some(event) {
            self.diverged = Some(event.clone());
            return Err(Halt::Stopped);
        }
        self.next += 1;
        Ok(())
    }
}

/// Reruns the trace and compares. A robot program's trace needs its program:
/// [`verify_as`].
pub fn verify(trace: &Trace) -> Result<Verdict, TraceError> {
    let choice = trace.choice()?;
    verify_as(trace, &choice)
}

/// Reruns the trace with `choice` (the recorded one, or a robot program
/// carrying the recorded oracle) and compares.
pub fn verify_as(trace: &Trace, choice: &crate::algo::Choice) -> Result<Verdict, TraceError> {
    if choice.program.is_some_and(|p| p.runner.is_none()) {
        return Err(TraceError::memory(
            "a robot program's trace is rerun with its program: give --robot CMD (without it, the trace is only checked against its scenario)",
        )
        .about("algorithm"));
    }
    let scenario = trace.scenario()?;
    let mut compare = Compare {
        recorded: &trace.events,
        stop_at_end: trace.summary.halt.as_deref() == Some(&Halt::Stopped.to_string()),
        next: 0,
        diverged: None,
    };
    let outcome = run(&scenario.world, choice, trace.max_crossings, &mut compare);
    let step = compare.next;
    if compare.diverged.is_some() || step < trace.events.len() {
        return Ok(Verdict::Diverged {
            step: step as u64,
            recorded: trace.events.get(step).cloned(),
            fresh: compare.diverged,
        });
    }
    let summary = Summary::from_events(&trace.events, &outcome);
    if summary != trace.summary {
        return Ok(Verdict::SummaryDiffers {
            recorded: trace.summary.clone(),
            fresh: summary,
        });
    }
    Ok(Verdict::Identical)
}

/// A verdict with what a person needs to find the spot: the crossing count
/// there, and whether the recorded events contradict their own scenario.
#[derive(Clone, Debug)]
pub struct Report {
    pub verdict: Verdict,
    /// Crossings made before the divergence.
    pub crossings_before: Option<u64>,
    /// The first recorded event the world does not allow (or a summary the
    /// events do not add up to), if any.
    pub contradiction: Option<TraceError>,
}

impl Report {
    pub fn identical(&self) -> bool {
        self.verdict == Verdict::Identical && self.contradiction.is_none()
    }
}

/// [`verify`], plus the replay engine's check of every recorded event.
pub fn check(trace: &Trace) -> Result<Report, TraceError> {
    let choice = trace.choice()?;
    check_as(trace, &choice)
}

/// [`verify_as`], plus the replay engine's check of every recorded event.
pub fn check_as(trace: &Trace, choice: &crate::algo::Choice) -> Result<Report, TraceError> {
    let verdict = verify_as(trace, choice)?;
    let crossings_before = match &verdict {
        Verdict::Diverged { step, .. } => Some(trace.crossings_before(*step as usize)),
        _ => None,
    };
    let contradiction = trace.check_events().err();
    Ok(Report {
        verdict,
        crossings_before,
        contradiction,
    })
}

impl std::fmt::Display for Report {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let show = |e: &Option<Event>| match e {
            Some(e) => format!("`{}`", codec::token(e)),
            None => "nothing (the stream ends)".to_string(),
        };
        match &self.verdict {
            Verdict::Identical => write!(f, "identical")?,
            Verdict::Diverged {
                step,
                recorded,
                fresh,
            } => write!(
                f,
                "diverged at event {step} (after {} crossings): recorded {}, the rerun gives {}",
                self.crossings_before.unwrap_or(0),
                show(recorded),
                show(fresh)
            )?,
            Verdict::SummaryDiffers { recorded, fresh } => write!(
                f,
                "the events are identical but the summary differs: recorded {recorded}; the rerun gives {fresh}"
            )?,
        }
        if let Some(c) = &self.contradiction {
            write!(f, "\n{c}")?;
        }
        Ok(())
    }
}
