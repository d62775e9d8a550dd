//! `clew` (no command), `clew step` and `clew replay`: the terminal stepper.

use super::{CliResult, Failure};
use clap::Args;
use clew::algo::{ALGORITHMS, Choice};
use clew::scenario::Scenario;
use clew::tui::{App, Run};
use std::io::IsTerminal;
use std::path::PathBuf;

/// The algorithm the stepper opens with when none is named: the movable short
/// string, when this build has it.
const PREFERRED: &str = "movable-epsilon";

/// Events the algorithm may run ahead of the viewer's intake.
const BUFFER: usize = 1 << 14;

#[derive(Args, Debug)]
pub struct StepArgs {
    /// The scenario file (RON, or the exchange JSON), e.g. scenarios/lattice-4x4.ron.
    pub scenario: PathBuf,
    /// The algorithm (default: movable-epsilon where available).
    #[arg(long, conflicts_with = "robot")]
    pub algo: Option<String>,
    /// The string length l in edges, for the algorithms that take one:
    /// bounded, bounded+ and bounded-unknown (`clew algos` marks them).
    #[arg(long)]
    pub length: Option<u32>,
    /// Stop the run after this many crossings.
    #[arg(long)]
    pub max_crossings: Option<u64>,
    #[command(flatten)]
    pub save: SaveArgs,
    #[command(flatten)]
    pub robot: super::robot::RobotArgs,
}

#[derive(Args, Debug)]
pub struct ReplayArgs {
    /// A trace file (from `s` in the stepper or `clew run --trace-out`).
    pub trace: PathBuf,
    #[command(flatten)]
    pub save: SaveArgs,
}

/// Where the stepper's `s` writes.
#[derive(Args, Debug, Default)]
pub struct SaveArgs {
    /// The directory `s` saves traces into (default: the current directory).
    #[arg(long, value_name = "DIR")]
    pub save_dir: Option<PathBuf>,
    /// Make `s` save gzipped traces (.ron.gz), as `S` does.
    #[arg(long)]
    pub save_gzip: bool,
}

impl SaveArgs {
    pub fn apply(&self, app: &mut App) {
        if let Some(dir) = &self.save_dir {
            app.save_to(dir);
        }
        app.save_gzipped(self.save_gzip);
    }
}

fn default_algorithm() -> &'static str {
    ALGORITHMS
        .iter()
        .find(|a| a.name == PREFERRED)
        .unwrap_or(&ALGORITHMS[0])
        .name
}

pub(super) fn need_terminal(what: &str) -> CliResult {
    if std::io::stdout().is_terminal() && std::io::stdin().is_terminal() {
        return Ok(());
    }
    let instead = if what == "clew replay" {
        "to look into a trace without the stepper, use `clew trace info TRACE`, \
         `clew trace at TRACE STEP` or `clew verify TRACE`"
    } else {
        "to run without the stepper, use `clew run SCENARIO --algo NAME`"
    };
    Err(Failure::input(format!(
        "{what} needs a terminal (stdin and stdout must be one); {instead} (all commands: `clew --help`)"
    )))
}

/// How the stepper ended, if not by q: a signal (Ctrl-C as SIGINT) exits
/// 128 + its number, quietly, as a process it killed would; anything else is a
/// failure of the terminal.
pub(super) fn stepper_failed(what: &str, e: &clew::tui::term::LoopError) -> Failure {
    match clew::tui::interrupted(e) {
        Some(i) => Failure {
            code: i.exit_code(),
            message: String::new(),
        },
        None => Failure::failed(format!("{what}: {e}")),
    }
}

/// `clew step`: a live run, stepped while the algorithm runs.
pub fn step(args: StepArgs) -> CliResult {
    need_terminal("clew step")?;
    let scenario = clew::scenario::load(&args.scenario).map_err(Failure::input)?;
    // The stepper owns the terminal: a robot's stderr goes to --robot-log
    // or nowhere.
    if let Some((choice, remote)) =
        args.robot
            .choice(args.length, clew::remote::Stderr::Null, false)?
    {
        remote.fit_to(scenario.world.n(), scenario.world.m());
        let result = live(scenario, choice, args.max_crossings, &args.save);
        args.robot.write_log(&remote, false)?;
        return result;
    }
    let name = args.algo.unwrap_or_else(|| default_algorithm().to_string());
    let choice = Choice::new(&name, args.length).map_err(Failure::input)?;
    live(scenario, choice, args.max_crossings, &args.save)
}

/// `clew replay`: a saved trace, with no rerun. Its events are checked
/// against its scenario before the screen opens.
pub fn replay(args: ReplayArgs) -> CliResult {
    need_terminal("clew replay")?;
    let (timeline, scenario, choice, trace) =
        clew::trace::load_timeline(&args.trace).map_err(Failure::input)?;
    let run = Run {
        scenario,
        choice,
        max_crossings: trace.max_crossings,
    };
    let mut app = App::replay(run, timeline, trace);
    app.replaying(&args.trace);
    args.save.apply(&mut app);
    clew::tui::run_in_terminal(&mut app).map_err(|e| stepper_failed("the stepper", &e))
}

/// `clew` with no command: the built-in scenario with the default algorithm.
pub fn default() -> CliResult {
    need_terminal("clew (the stepper)")?;
    let choice = Choice::new(default_algorithm(), None).map_err(Failure::failed)?;
    live(
        clew::scenario::builtin(),
        choice,
        None,
        &SaveArgs::default(),
    )
}

fn live(
    scenario: Scenario,
    choice: Choice,
    max_crossings: Option<u64>,
    save: &SaveArgs,
) -> CliResult {
    let handle = clew::run::spawn(
        std::sync::Arc::clone(&scenario.world),
        choice,
        max_crossings,
        BUFFER,
    );
    let mut app = App::live(
        Run {
            scenario,
            choice,
            max_crossings,
        },
        handle,
    );
    save.apply(&mut app);
    clew::tui::run_in_terminal(&mut app).map_err(|e| stepper_failed("the stepper", &e))
}
