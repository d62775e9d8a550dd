//! `clew trace info FILE`, `clew trace at FILE STEP` and `clew verify FILE`.
//! A step is a crossing here as everywhere: `trace at FILE K` is the stepper's
//! step K.

use super::{CliResult, Failure};
use clap::Subcommand;
use clew::event::Event;
use clew::replay::{Observer, count, narrate_for};
use clew::trace::{self, Info};
use std::path::{Path, PathBuf};

#[derive(Subcommand, Debug)]
pub enum TraceCmd {
    /// What a trace holds: scenario, algorithm, crossings, correctness, size.
    Info { file: PathBuf },
    /// The replayed state at step STEP, as the stepper shows it: after STEP
    /// crossings and all they led to (a rejection, an augmentation), just
    /// before the next crossing. With --event, after STEP events instead.
    At {
        /// The trace file (`.ron` or `.ron.gz`).
        file: PathBuf,
        /// The step: crossings made (the stepper's "step k"), or with
        /// --event the number of events applied.
        #[arg(value_parser = parse_step, allow_negative_numbers = true)]
        step: usize,
        /// Count STEP in events (the event index) instead of crossings.
        #[arg(long)]
        event: bool,
    },
}

/// A step as a count, with what to give instead of a bad one (clap's own
/// words, "invalid digit found in string", say neither).
fn parse_step(text: &str) -> Result<usize, String> {
    text.parse().map_err(|_| {
        "a step counts crossings (or with --event, events): give a whole number from 0, such as 57"
            .to_string()
    })
}

pub fn run(cmd: TraceCmd) -> CliResult {
    match cmd {
        TraceCmd::Info { file } => {
            let info = Info::read(&file).map_err(Failure::input)?;
            println!(
                "{}\n  {}",
                file.display(),
                info.to_string().replace('\n', "\n  ")
            );
            Ok(())
        }
        TraceCmd::At { file, step, event } => at(&file, step, event),
    }
}

/// Where `trace at` looks: after `applied` events, with the step's
/// narration from event `from` (its crossing, or the start for step 0).
#[derive(Clone, Copy)]
struct Spot {
    applied: u64,
    from: u64,
    /// The step: crossings within `applied`.
    k: u64,
}

/// Reads the trace twice, holding one state: first through, checking every
/// event as the stepper would load it and finding the step; then up to the
/// step, narrating it. A file that cannot be read twice (a pipe) is kept in
/// memory after the first pass.
fn at(file: &Path, step: usize, event: bool) -> CliResult {
    let step = step as u64;
    let mut stream = trace::Stream::open(file).map_err(Failure::input)?;
    let head = stream.head.clone();
    let locator = stream.locator();
    let again = file.is_file();
    let mut kept = Vec::new();
    let (mut index, mut crossings, mut last_crossing) = (0u64, 0u64, 0u64);
    let mut spot = None;
    let len = head
        .check_recorded(&mut stream, |e| {
            let here = if event {
                index == step
            } else {
                e.is_crossing() && crossings == step
            };
            if here && spot.is_none() {
                spot = Some(Spot {
                    applied: index,
                    from: last_crossing,
                    k: crossings,
                });
            }
            if e.is_crossing() {
                crossings += 1;
                last_crossing = index;
            }
            if !again {
                kept.push(e.clone());
            }
            index += 1;
        })
        .map_err(|e| Failure::input(locator.locate(e)))?;
    if event && step > len {
        return Err(Failure::input(format!(
            "{}: event {step} is past the end: the run has {}",
            file.display(),
            count(len, "event", "events")
        )));
    }
    if !event && step > crossings {
        return Err(Failure::input(format!(
            "{}: step {step} is past the end: the run has {} (--event counts events)",
            file.display(),
            count(crossings, "crossing", "crossings")
        )));
    }
    let Spot { applied, from, k } = spot.unwrap_or(Spot {
        applied: len,
        from: last_crossing,
        k: crossings,
    });
    println!(
        "{} at step {k} of {crossings} (after {applied} of {len} events)",
        file.display()
    );
    let algorithm = head.algorithm.as_str();
    let choice = head
        .choice()
        .map_err(|e| Failure::input(locator.locate(e)))?;
    let world = head
        .scenario()
        .map_err(|e| Failure::input(locator.locate(e)))?
        .world;
    let mut state: Observer<clew::store::Plain> = Observer::for_choice(world, &choice);
    let mut events: Box<dyn Iterator<Item = Result<Event, trace::TraceError>>> = if again {
        Box::new(trace::Stream::open(file).map_err(Failure::input)?)
    } else {
        Box::new(kept.into_iter().map(Ok))
    };
    let mut lines = Vec::new();
    for i in 0..applied {
        let Some(e) = events.next() else { break };
        let e = e.map_err(Failure::input)?;
        if i >= from {
            lines.push(narrate_for(&e, &state, algorithm));
        }
        state
            .apply(&e)
            .map_err(|c| Failure::input(format!("{}: {c}", file.display())))?;
    }
    if !lines.is_empty() {
        println!("  step {k}:");
        for line in lines {
            println!("    {line}");
        }
    }
    println!(
        "  {}",
        clew::replay::describe(&state, algorithm).replace('\n', "\n  ")
    );
    Ok(())
}

/// Reruns a trace: exit 0 when identical, 1 when not, 2 for a bad file.
pub fn verify(file: &Path, robot: Option<&str>, robot_timeout: Option<String>) -> CliResult {
    // The events are read as the rerun asks for them: nothing but the
    // rerun and one replay state is held, whatever the trace's length.
    let mut stream = trace::Stream::open(file).map_err(Failure::input)?;
    let head = stream.head.clone();
    let at = stream.locator();
    let mut choice = head.choice().map_err(|e| Failure::input(at.locate(e)))?;
    if let Some(command) = robot {
        if !choice.is_robot() {
            return Err(Failure::input(format!(
                "{}: --robot: this trace is of the built-in `{}`, not of a robot program; drop --robot",
                file.display(),
                choice.name()
            )));
        }
        let args = super::robot::RobotArgs {
            robot: Some(command.to_string()),
            oracle: Some(choice.algorithm.name.to_string()),
            robot_timeout,
            robot_log: None,
        };
        let (c, remote) = args
            .choice(choice.params.length, clew::remote::Stderr::Inherit, false)?
            .expect("--robot given");
        if let Ok(s) = head.scenario() {
            remote.fit_to(s.world.n(), s.world.m());
        }
        choice = c;
    }
    if choice.program.is_some_and(|p| p.runner.is_none()) {
        // A robot's trace without its program: every event checked against
        // the scenario, nothing rerun.
        let events = head.check_recorded(&mut stream, |_| {}).map_err(|e| {
            match e.event.is_some() || e.field.is_some() {
                // A recorded event or the summary contradicts the scenario.
                true if e.at.is_none() => Failure::failed(at.locate(e)),
                _ => Failure::input(at.locate(e)),
            }
        })?;
        println!(
            "{}: consistent with its scenario ({}, {}); a robot program's trace, not rerun: give --robot CMD to rerun it",
            file.display(),
            count(events, "event", "events"),
            count(head.summary.total, "crossing", "crossings")
        );
        return Ok(());
    }
    let mut report = trace::check_stream(&head, &mut stream, &choice)
        .map_err(|e| Failure::input(at.locate(e)))?;
    report.contradiction = report.contradiction.map(|c| at.locate(c));
    if report.identical() {
        println!(
            "{}: identical ({}, {})",
            file.display(),
            count(report.events, "event", "events"),
            count(head.summary.total, "crossing", "crossings")
        );
        return Ok(());
    }
    let place = match &report.verdict {
        trace::Verdict::Diverged { step, .. } => at.event(*step),
        trace::Verdict::SummaryDiffers { .. } => at.field("summary"),
        trace::Verdict::Identical => None,
    };
    let mut message = match place {
        Some((l, c)) => format!("{}:{l}:{c}: {report}", file.display()),
        None => format!("{}: {report}", file.display()),
    };
    let mine = env!("CARGO_PKG_VERSION");
    if head.clew != mine {
        message += &format!(
            "\n(recorded by clew {}; this is clew {mine}: a difference may be a change of the code, not of the file)",
            head.clew
        );
    }
    Err(Failure::failed(message))
}
