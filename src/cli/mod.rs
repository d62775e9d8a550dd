//! The command line (clap derive). Each subcommand lives in its own file.

mod algos;
mod check_log;
mod compare;
mod distinguish;
mod experiment;
mod export;
mod mappable;
pub mod out;
mod robot;
mod run;
mod scenario;
mod step;
pub mod suggest;
mod trace;
pub mod usage;

use clap::{Parser, Subcommand};

/// A command's failure: exit code 2 for bad input or usage (an unusable
/// output path included), 1 for a failed run or write (README, Exit codes).
#[derive(Debug)]
pub struct Failure {
    pub code: u8,
    pub message: String,
}

impl Failure {
    /// Bad input or usage: exit 2.
    pub fn input(message: impl std::fmt::Display) -> Failure {
        Failure {
            code: 2,
            message: message.to_string(),
        }
    }

    /// A robot program's fault (crash, hang, protocol or rule broken): exit 3.
    pub fn fault(message: impl std::fmt::Display) -> Failure {
        Failure {
            code: robot::FAULT,
            message: message.to_string(),
        }
    }

    /// A run that failed or an internal error: exit 1.
    pub fn failed(message: impl std::fmt::Display) -> Failure {
        Failure {
            code: 1,
            message: message.to_string(),
        }
    }
}

impl Failure {
    /// A failed file write: exit 2 when the path was unusable, 1 when the
    /// write itself failed.
    pub fn write(e: clew::fsio::WriteError) -> Failure {
        Failure {
            code: if e.unusable { 2 } else { 1 },
            message: e.message,
        }
    }
}

pub type CliResult = Result<(), Failure>;

#[derive(Parser, Debug)]
#[command(
    name = "clew",
    version,
    about = "Watch and measure how a robot maps an anonymous embedded graph with a string",
    long_about = "clew simulates the string oracles of Wang, Jenkin and Dymond, \"Using a string to map \
the world\": a robot that cannot tell places apart maps an embedded graph with a short or long, \
fixed or movable, knotted or plain string. With no command, it opens the stepper on a built-in \
scenario."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Check, show, export, generate and import scenario files.
    #[command(subcommand)]
    Scenario(scenario::ScenarioCmd),
    /// Run one algorithm on a scenario: costs by intent, and the map checked.
    Run(run::RunArgs),
    /// List the algorithms with their oracle, paper section and bound.
    Algos,
    /// Reproduce the paper's Figures 4a, 4b, 5 and Table I (CSV, SVG, Markdown).
    #[command(long_about = experiment::LONG_ABOUT)]
    Experiment(experiment::ExperimentArgs),
    /// Could a robot with no oracle ever tell world A from world B? (Section III)
    #[command(long_about = distinguish::LONG_ABOUT)]
    Distinguish(distinguish::DistinguishArgs),
    /// Can any robot with this oracle map the world? yes, no (with a twin), or unknown.
    #[command(long_about = mappable::LONG_ABOUT)]
    Mappable(mappable::MappableArgs),
    /// Inspect trace files (recorded runs).
    #[command(subcommand)]
    Trace(trace::TraceCmd),
    /// Rerun a trace and say whether it is identical; exit 1 if not, 2 for a bad file.
    /// A robot program's trace is checked against its scenario, and rerun with --robot CMD.
    Verify {
        file: std::path::PathBuf,
        /// Rerun a robot program's trace with this program (its oracle and
        /// length are the trace's).
        #[arg(long, value_name = "CMD")]
        robot: Option<String>,
        /// Seconds to wait for each of the robot's answers (default 10).
        #[arg(long, value_name = "SECS", requires = "robot")]
        robot_timeout: Option<String>,
    },
    /// Step through a live run in the terminal stepper.
    Step(step::StepArgs),
    /// Step through a saved trace in the terminal stepper (no rerun).
    Replay(step::ReplayArgs),
    /// Two live runs on one world, side by side, stepped together.
    Compare(compare::CompareArgs),
    /// Robot programs (docs/robots.md): `clew robot check CMD` is a conformance run.
    #[command(subcommand)]
    Robot(robot::RobotCmd),
    /// Write a trace as SVG frames and/or an asciicast recording, for teaching.
    Export(export::ExportArgs),
}

pub fn main(cli: Cli) -> CliResult {
    match cli.command {
        Some(Command::Scenario(cmd)) => scenario::run(cmd),
        Some(Command::Run(args)) => run::run(args),
        Some(Command::Algos) => algos::run(),
        Some(Command::Experiment(args)) => experiment::run(args),
        Some(Command::Distinguish(args)) => distinguish::run(args),
        Some(Command::Mappable(args)) => mappable::run(args),
        Some(Command::Trace(cmd)) => trace::run(cmd),
        Some(Command::Verify {
            file,
            robot,
            robot_timeout,
        }) => trace::verify(&file, robot.as_deref(), robot_timeout),
        Some(Command::Step(args)) => step::step(args),
        Some(Command::Replay(args)) => step::replay(args),
        Some(Command::Export(args)) => export::run(args),
        Some(Command::Compare(args)) => compare::run(args),
        Some(Command::Robot(cmd)) => robot::run(cmd),
        None => step::default(),
    }
}

/// Confirms on stderr that an output file is in place, so that stdout stays
/// the data and a user still sees where the file went.
fn wrote(path: &std::path::Path, what: &str) {
    let size = std::fs::metadata(path)
        .map(|m| format!(" ({})", clew::fsio::size(m.len())))
        .unwrap_or_default();
    eprintln!("clew: wrote {what} to {}{size}", clew::text::path(path));
}
