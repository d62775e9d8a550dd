//! `clew run SCENARIO --algo NAME`: one unrecorded run, its costs, and the map
//! checked against the world.
//!
//! The JSON form leaves out the wall time so that the same command prints the
//! same bytes; the human form shows it.

use super::{CliResult, Failure};
use clap::Args;
use clew::algo::Choice;
use clew::body::{Halt, NullSink, Sink};
use clew::event::{Costs, Intent};
use clew::exchange::Exchange;
use clew::run::Outcome;
use clew::trace::Trace;
use serde::Serialize;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct RunArgs {
    /// The scenario file (RON, or the exchange JSON).
    pub scenario: PathBuf,
    /// The algorithm (see `clew algos`); or give --robot CMD.
    #[arg(long, required_unless_present = "robot", conflicts_with = "robot")]
    pub algo: Option<String>,
    /// The string length l in edges, for the algorithms that take one:
    /// bounded, bounded+ and bounded-unknown (`clew algos` marks them).
    #[arg(long)]
    pub length: Option<u32>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the robot's final map in the exchange JSON form.
    #[arg(long, value_name = "MAP.json")]
    pub map_out: Option<PathBuf>,
    /// Record the run as a trace (RON; a `.ron.gz` name is gzipped).
    #[arg(long, value_name = "TRACE.ron")]
    pub trace_out: Option<PathBuf>,
    /// Overwrite the --map-out or --trace-out file if it exists.
    #[arg(long)]
    pub force: bool,
    /// Stop the run after this many crossings.
    #[arg(long, value_name = "N")]
    pub max_crossings: Option<u64>,
    #[command(flatten)]
    pub robot: super::robot::RobotArgs,
    /// Where a pebble robot stops and `clew mappable` finds a twin, write
    /// the twin there as a scenario.
    #[arg(long, value_name = "TWIN.ron")]
    pub twin_out: Option<PathBuf>,
}

/// Above this many crossings by the bound's expression, a run without
/// --max-crossings gets a note on stderr (roughly a minute of simulation).
const LONG_RUN: u64 = 2_000_000_000;

pub fn run(args: RunArgs) -> CliResult {
    let (choice, remote) =
        match args
            .robot
            .choice(args.length, clew::remote::Stderr::Inherit, args.force)?
        {
            Some((choice, remote)) => (choice, Some(remote)),
            None => {
                let name = args.algo.as_deref().unwrap_or_default();
                (
                    Choice::new(name, args.length).map_err(Failure::input)?,
                    None,
                )
            }
        };
    let scenario = clew::scenario::load(&args.scenario).map_err(Failure::input)?;
    if let Some(r) = &remote {
        r.fit_to(scenario.world.n(), scenario.world.m());
    }
    // Before the run, so that an unusable path fails at once, not after it.
    for out in args
        .map_out
        .iter()
        .chain(&args.trace_out)
        .chain(&args.twin_out)
    {
        check_writable(out, args.force)?;
    }
    let (n, m) = (scenario.world.n() as u64, scenario.world.m() as u64);
    let scale = (choice.algorithm.bound_value)(n, m);
    if args.max_crossings.is_none() && scale > LONG_RUN && !choice.is_robot() {
        eprintln!(
            "clew: note: {} is {} and n = {n}, m = {m} (about {scale:.1e} crossings): this may take long; --max-crossings N bounds it",
            choice.name(),
            choice.algorithm.bound,
            scale = scale as f64
        );
    }
    // A recorded run writes its events to disk as they come (trace::Recorder);
    // otherwise nothing is kept. Memory stays flat either way.
    let mut recorder = match &args.trace_out {
        Some(out) => Some(clew::trace::Recorder::beside(out).map_err(Failure::input)?),
        None => None,
    };
    let sink: &mut dyn Sink = match recorder.as_mut() {
        Some(r) => r,
        None => &mut NullSink,
    };
    let outcome = clew::run::run(&scenario.world, &choice, args.max_crossings, sink);
    let mut saved = None;
    if let Some(remote) = &remote {
        args.robot.write_log(remote, args.force)?;
    }
    if let (Some(out), Some(recorder)) = (&args.trace_out, recorder) {
        let mut trace = Trace::from_run(
            &scenario.spec,
            &choice,
            args.max_crossings,
            Vec::new(),
            &outcome,
        );
        trace.summary = recorder.summary(&outcome);
        let events = recorder.events();
        recorder
            .save(out, &trace, args.force)
            .map_err(Failure::write)?;
        saved = Some((out, events));
    }
    if args.json {
        println!("{}", json(&scenario.spec.name, &choice, &outcome));
    } else {
        print!("{}", table(&scenario.spec.name, &choice, &outcome));
    }
    // Confirmations after the summary, the trace's and the map's alike.
    if let Some((out, events)) = saved {
        super::wrote(out, &format!("{events} events"));
    }
    if let (Some(out), Some(map)) = (&args.map_out, &outcome.map) {
        write_atomic(out, &Exchange::from_map(map).to_json(), args.force)?;
        super::wrote(out, "the map");
    }
    if args.map_out.is_some() && outcome.map.is_none() {
        eprintln!("clew: no map to write: --map-out left untouched");
    }
    let (why, twin) = why_not(&scenario.spec.name, &choice, &scenario.world, &outcome);
    match (&args.twin_out, twin) {
        (Some(out), Some(text)) => {
            write_atomic(out, &text, args.force)?;
            eprintln!("clew: wrote the twin to {}", clew::text::path(out));
        }
        (Some(_), None) => eprintln!("clew: no twin to write: --twin-out left untouched"),
        _ => {}
    }
    verdict(&outcome, &why)
}

/// Where a pebble robot gives up, the reason in the world's terms (the
/// observer may say what the robot cannot know): `clew mappable`'s verdict
/// for the robot's oracle, and the twin as scenario text when there is one.
fn why_not(
    name: &str,
    choice: &Choice,
    world: &clew::world::World,
    outcome: &Outcome,
) -> (String, Option<String>) {
    use clew::mappable::{self, Verdict};
    if !(choice.algorithm.pebble && matches!(outcome.halt, Some(Halt::Cannot(_)))) {
        return (String::new(), None);
    }
    let Ok(oracle) = mappable::oracle(choice.name()) else {
        return (String::new(), None);
    };
    let answer = match mappable::decide(world, oracle, mappable::Limits::default()) {
        Ok(answer) => answer,
        Err(e) => {
            return (
                format!(" (`clew mappable` cannot decide this world: {e})"),
                None,
            );
        }
    };
    let twin = mappable::twin_scenario(name, choice.name(), &answer);
    let why = match answer.verdict {
        Verdict::No => match &answer.twin {
            Some(t) => format!(
                "; and no robot with this oracle can map this world: it has a twin ({} rooms, {} \
                 edges) that every walk senses alike (`clew mappable --oracle {}` says why; \
                 --twin-out FILE writes it)",
                t.n(),
                t.m(),
                choice.name()
            ),
            None => format!("; `clew mappable` says no: {}", answer.reason),
        },
        Verdict::Unknown => format!(
            "; `clew mappable --oracle {}` says unknown: {}",
            choice.name(),
            if answer.search.as_ref().is_some_and(|s| s.complete) {
                "no twin exists, yet no built-in robot of this oracle finishes here"
            } else {
                "its twin search stopped at its bound"
            }
        ),
        Verdict::Yes => format!(
            "; `clew mappable --oracle {}` says yes, so this stop is the algorithm's own limit",
            choice.name()
        ),
    };
    (why, twin)
}

/// Exit 1 with the reason (and `why`), unless the run finished with a
/// correct map.
fn verdict(outcome: &Outcome, why: &str) -> CliResult {
    match (&outcome.halt, &outcome.check) {
        (Some(Halt::Fault(why)), _) => Err(Failure::fault(format!("robot fault: {why}"))),
        (Some(Halt::MaxCrossings(max)), _) => Err(Failure::failed(format!(
            "the run passed --max-crossings {max} and was stopped; the map is incomplete (raise the limit)"
        ))),
        (Some(halt), _) => Err(Failure::failed(format!(
            "the run did not finish: {halt}; no map{why}"
        ))),
        (None, Err(mismatch)) => Err(Failure::failed(format!("the map is WRONG: {mismatch}"))),
        (None, Ok(())) => Ok(()),
    }
}

fn correct_text(outcome: &Outcome) -> String {
    match (&outcome.halt, &outcome.check) {
        (Some(_), _) => "no (the run did not finish)".into(),
        (None, Err(m)) => format!("NO: {m}"),
        (None, Ok(())) => "yes (isomorphic to the world)".into(),
    }
}

fn table(scenario: &str, choice: &Choice, outcome: &Outcome) -> String {
    let c = &outcome.costs;
    let mut s = String::new();
    let mut line = |k: &str, v: String| s.push_str(&format!("{k:<12}{v}\n"));
    line("algorithm", choice.label());
    line("scenario", scenario.to_string());
    line("n, m", format!("{}, {}", outcome.n, outcome.m));
    line("crossings", c.total().to_string());
    for intent in Intent::ALL {
        line(&format!("  {}", intent.name()), c.get(intent).to_string());
    }
    line("hypotheses", outcome.hypotheses.to_string());
    line("correct", correct_text(outcome));
    if let Some(halt) = &outcome.halt {
        line("stopped", halt.to_string());
    }
    line(
        "wall time",
        format!("{:.3} ms", outcome.wall.as_secs_f64() * 1e3),
    );
    s
}

/// The `--json` form, fields in this order.
#[derive(Serialize)]
struct Report<'a> {
    algorithm: &'a str,
    length: Option<u32>,
    scenario: &'a str,
    n: usize,
    m: usize,
    crossings: u64,
    by_intent: Costs,
    hypotheses: u64,
    correct: bool,
    /// Why the run stopped early, if it did.
    halt: Option<String>,
    /// Why the map is wrong, if it is.
    mismatch: Option<String>,
}

fn json(scenario: &str, choice: &Choice, outcome: &Outcome) -> String {
    let report = Report {
        algorithm: &choice.trace_name(),
        length: choice.params.length,
        scenario,
        n: outcome.n,
        m: outcome.m,
        crossings: outcome.costs.total(),
        by_intent: outcome.costs,
        hypotheses: outcome.hypotheses,
        correct: outcome.correct(),
        halt: outcome.halt.as_ref().map(|h| h.to_string()),
        mismatch: outcome.check.as_ref().err().map(|m| m.to_string()),
    };
    serde_json::to_string(&report).expect("a report serialises")
}

/// Refuses, before the run, an output that exists (without --force) or whose
/// directory does not.
fn check_writable(path: &Path, force: bool) -> CliResult {
    clew::fsio::check_writable(path, force)
        .map(|_| ())
        .map_err(Failure::input)
}

fn write_atomic(path: &Path, text: &str, force: bool) -> CliResult {
    clew::fsio::write_atomic(path, text.as_bytes(), force).map_err(Failure::write)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clew::event::Costs;
    use clew::iso::Mismatch;
    use clew::run::WrongMap;
    use std::time::Duration;

    fn outcome(halt: Option<Halt>, check: Result<(), WrongMap>) -> Outcome {
        Outcome {
            costs: Costs::default(),
            hypotheses: 0,
            map: None,
            halt,
            check,
            wall: Duration::ZERO,
            n: 1,
            m: 0,
        }
    }

    #[test]
    fn a_wrong_or_unfinished_map_is_never_reported_correct() {
        let choice = Choice::new("fixed-epsilon", None).unwrap();
        let cases = [
            (
                outcome(None, Err(WrongMap(Mismatch::Vertices(2, 3)))),
                "the map is WRONG",
            ),
            (
                outcome(Some(Halt::Cannot("two doors fit".into())), Ok(())),
                "cannot finish: two doors fit",
            ),
            (
                outcome(Some(Halt::MaxCrossings(5)), Ok(())),
                "--max-crossings 5",
            ),
        ];
        for (o, want) in cases {
            let f = verdict(&o, "").unwrap_err();
            assert_eq!(f.code, 1);
            assert!(f.message.contains(want), "{}", f.message);
            assert!(!table("t", &choice, &o).contains("yes"));
            assert!(json("t", &choice, &o).contains("\"correct\":false"));
        }
    }
}
