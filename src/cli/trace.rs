//! `clew trace info FILE`, `clew trace at FILE STEP` and `clew verify FILE`.
//! A step is a crossing here as everywhere: `trace at FILE K` is the stepper's
//! step K.

use super::{CliResult, Failure};
use clap::Subcommand;
use clew::replay::{Observer, Steps, count, narrate_for};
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
        step: usize,
        /// Count STEP in events (the event index) instead of crossings.
        #[arg(long)]
        event: bool,
    },
}

pub fn run(cmd: TraceCmd) -> CliResult {
    match cmd {
        TraceCmd::Info { file } => {
            let f = trace::read(&file).map_err(Failure::input)?;
            let info = Info::of(&f).map_err(Failure::input)?;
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

fn at(file: &Path, step: usize, event: bool) -> CliResult {
    let f = trace::read(file).map_err(Failure::input)?;
    // The whole trace is checked as the stepper would load it, but on one
    // running state: no timeline, whose checkpoints a single look at one
    // step does not need.
    f.trace
        .check_events()
        .map_err(|e| Failure::input(f.locate(e)))?;
    let events = &f.trace.events;
    let steps = Steps::of(events);
    let (len, total) = (events.len(), steps.crossing_count());
    let algorithm = f.trace.algorithm.as_str();
    let applied = if event {
        if step > len {
            return Err(Failure::input(format!(
                "{}: event {step} is past the end: the run has {}",
                file.display(),
                count(len as u64, "event", "events")
            )));
        }
        step
    } else if step > total {
        return Err(Failure::input(format!(
            "{}: step {step} is past the end: the run has {} (--event counts events)",
            file.display(),
            count(total as u64, "crossing", "crossings")
        )));
    } else {
        steps.step_position(step)
    };
    let k = steps.crossings_within(applied);
    println!(
        "{} at step {k} of {total} (after {applied} of {len} events)",
        file.display()
    );
    // The step's events, as the stepper's log lists them: from crossing k on
    // (from the start for step 0).
    let from = if k == 0 {
        0
    } else {
        steps.events_through_crossing(k) - 1
    };
    let choice = f.trace.choice().map_err(|e| Failure::input(f.locate(e)))?;
    let world = f
        .trace
        .scenario()
        .map_err(|e| Failure::input(f.locate(e)))?
        .world;
    let mut state = Observer::for_choice(world, &choice);
    let apply = |state: &mut Observer, e: &clew::event::Event| {
        state
            .apply(e)
            .map_err(|c| Failure::input(format!("{}: {c}", file.display())))
    };
    for e in &events[..from.min(applied)] {
        apply(&mut state, e)?;
    }
    if from < applied {
        println!("  step {k}:");
        for e in &events[from..applied] {
            println!("    {}", narrate_for(e, &state, algorithm));
            apply(&mut state, e)?;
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
    let f = trace::read(file).map_err(Failure::input)?;
    let mut choice = f.trace.choice().map_err(|e| Failure::input(f.locate(e)))?;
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
        if let Ok(s) = f.trace.scenario() {
            remote.fit_to(s.world.n(), s.world.m());
        }
        choice = c;
    }
    if choice.program.is_some_and(|p| p.runner.is_none()) {
        // A robot's trace without its program: every event checked against
        // the scenario, nothing rerun.
        f.trace
            .timeline()
            .map_err(|e| Failure::failed(f.locate(e)))?;
        println!(
            "{}: consistent with its scenario ({}, {}); a robot program's trace, not rerun: give --robot CMD to rerun it",
            file.display(),
            count(f.trace.events.len() as u64, "event", "events"),
            count(f.trace.summary.total, "crossing", "crossings")
        );
        return Ok(());
    }
    let mut report = trace::check_as(&f.trace, &choice).map_err(|e| Failure::input(f.locate(e)))?;
    report.contradiction = report.contradiction.map(|c| f.locate(c));
    if report.identical() {
        println!(
            "{}: identical ({}, {})",
            file.display(),
            count(f.trace.events.len() as u64, "event", "events"),
            count(f.trace.summary.total, "crossing", "crossings")
        );
        return Ok(());
    }
    let at = match &report.verdict {
        trace::Verdict::Diverged { step, .. } => trace::locate_event(&f.text, *step),
        trace::Verdict::SummaryDiffers { .. } => trace::locate_field(&f.text, "summary"),
        trace::Verdict::Identical => None,
    };
    let mut message = match at {
        Some((l, c)) => format!("{}:{l}:{c}: {report}", file.display()),
        None => format!("{}: {report}", file.display()),
    };
    let mine = env!("CARGO_PKG_VERSION");
    if f.trace.clew != mine {
        message += &format!(
            "\n(recorded by clew {}; this is clew {mine}: a difference may be a change of the code, not of the file)",
            f.trace.clew
        );
    }
    Err(Failure::failed(message))
}
