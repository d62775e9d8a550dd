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

/// The recorded events as they are read: from memory or from a file.
pub type Recorded<'a> = &'a mut dyn Iterator<Item = Result<Event, TraceError>>;

/// Compares the rerun's events with the recorded ones as they come, and stops
/// the rerun at the first difference: verifying an edited trace never waits for
/// a whole run (which, on an edited scenario, could be very long). Each
/// recorded event is also applied to a replay state as it is read, so one pass
/// both reruns and checks the events against their scenario.
struct Compare<'a> {
    recorded: Recorded<'a>,
    /// The recorded run was stopped by its viewer: stop the rerun where it
    /// ended, so that a saved live run verifies.
    stop_at_end: bool,
    /// Recorded events that matched.
    next: u64,
    /// The rerun's event where it first differs, and the recorded one there.
    diverged: Option<(Option<Event>, Option<Event>)>,
    /// Crossings among the matched events.
    crossings_matched: u64,
    read: Read,
    /// A recorded event that did not parse.
    error: Option<TraceError>,
}

/// What is learnt of the recorded events by reading them.
struct Read {
    state: crate::replay::Observer<crate::store::Plain>,
    /// The first recorded event the scenario does not allow.
    contradiction: Option<crate::replay::Contradiction>,
    crossings: crate::event::Costs,
    hypotheses: u64,
    events: u64,
}

impl Read {
    fn take(&mut self, e: &Event) {
        self.events += 1;
        if let Some(intent) = e.intent() {
            self.crossings.add(intent);
        }
        if matches!(e, Event::Test { .. }) {
            self.hypotheses += 1;
        }
        if self.contradiction.is_none()
            && let Err(c) = self.state.apply(e)
        {
            self.contradiction = Some(c);
        }
    }
}

impl Compare<'_> {
    /// The next recorded event, read and checked.
    fn pull(&mut self) -> Result<Option<Event>, TraceError> {
        let e = self.recorded.next().transpose()?;
        if let Some(e) = &e {
            self.read.take(e);
        }
        Ok(e)
    }
}

impl Sink for Compare<'_> {
    fn event(&mut self, event: &Event) -> Result<(), Halt> {
        let recorded = match self.pull() {
            Ok(r) => r,
            Err(e) => {
                self.error = Some(e);
                return Err(Halt::Stopped);
            }
        };
        match recorded {
            None if self.stop_at_end => Err(Halt::Stopped),
            Some(r) if r == *event => {
                self.next += 1;
                self.crossings_matched += r.is_crossing() as u64;
                Ok(())
            }
            other => {
                self.diverged = Some((other, Some(event.clone())));
                Err(Halt::Stopped)
            }
        }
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
    check_as(trace, choice).map(|r| r.verdict)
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
    /// Recorded events read.
    pub events: u64,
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
    let mut events = trace.events.iter().cloned().map(Ok);
    check_stream(trace, &mut events, choice)
}

/// [`check_as`] of a trace whose events come one at a time (from
/// [`super::Stream`]): `head` gives everything but the events. Holds one
/// replay state and the rerun, never the events.
pub fn check_stream(
    head: &Trace,
    recorded: Recorded<'_>,
    choice: &crate::algo::Choice,
) -> Result<Report, TraceError> {
    if choice.program.is_some_and(|p| p.runner.is_none()) {
        return Err(TraceError::memory(
            "a robot program's trace is rerun with its program: give --robot CMD (without it, the trace is only checked against its scenario)",
        )
        .about("algorithm"));
    }
    let scenario = head.scenario()?;
    let state = crate::replay::Observer::for_choice(scenario.world.clone(), &head.choice()?);
    let mut compare = Compare {
        recorded,
        stop_at_end: head.summary.halt.as_deref() == Some(&Halt::Stopped.to_string()),
        next: 0,
        diverged: None,
        crossings_matched: 0,
        read: Read {
            state,
            contradiction: None,
            crossings: Default::default(),
            hypotheses: 0,
            events: 0,
        },
        error: None,
    };
    let outcome = run(&scenario.world, choice, head.max_crossings, &mut compare);
    if let Some(e) = compare.error.take() {
        return Err(e);
    }
    if compare.diverged.is_none()
        && let Some(more) = compare.pull()?
    {
        // The rerun ended where the recording goes on.
        compare.diverged = Some((Some(more), None));
    }
    while compare.pull()?.is_some() {}
    let step = compare.next;
    let read = compare.read;
    let contradiction = match read.contradiction {
        Some(c) => Some(super::contradiction(c)),
        None => head.check_summary(&read.state).err(),
    };
    let (verdict, crossings_before) = match compare.diverged {
        Some((recorded, fresh)) => (
            Verdict::Diverged {
                step,
                recorded,
                fresh,
            },
            Some(compare.crossings_matched),
        ),
        None => {
            let fresh = Summary::from_counts(read.crossings, read.hypotheses, &outcome);
            if fresh == head.summary {
                (Verdict::Identical, None)
            } else {
                (
                    Verdict::SummaryDiffers {
                        recorded: head.summary.clone(),
                        fresh,
                    },
                    None,
                )
            }
        }
    };
    Ok(Report {
        verdict,
        crossings_before,
        contradiction,
        events: read.events,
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
