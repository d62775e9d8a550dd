//! Robot programs: any program that speaks the JSON-lines protocol of
//! docs/robots.md on its stdin and stdout is run as an algorithm.
//!
//! From clew's side a robot program is one more [`External`] algorithm: its
//! session receives the same `&mut Robot` as the built-ins, performs the
//! program's actions on it and returns the program's map, so runs, the map
//! check, traces, replay, the stepper and compare work unchanged. The
//! protocol carries only what MODEL.md §2 lets a robot sense.
//!
//! - [`oracle`]: which oracle `--oracle NAME` gives, and its rules.
//! - [`message`]: the protocol's messages.
//! - [`process`]: the child process, its pipes, timeouts and kill.
//! - [`stderr_log`]: what is kept of the robot's stderr.
//! - [`session`]: the exchange, action by action.

pub mod message;
pub mod oracle;
pub mod process;
mod session;
pub mod stderr_log;

pub use message::VERSION;
pub use oracle::Oracle;
pub use process::Stderr;
pub use stderr_log::LOG_LIMIT;

use crate::algo::{Choice, External, Map, Params, Program};
use crate::body::{Halt, Robot};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// How long clew waits for each answer unless told (`--robot-timeout`).
pub const DEFAULT_ANSWER_TIMEOUT: Duration = Duration::from_secs(10);

/// How a robot program is started and bounded.
#[derive(Clone, Debug)]
pub struct Options {
    /// Bounds each answer.
    pub answer_timeout: Duration,
    /// Bounds the whole run, if set.
    pub total_timeout: Option<Duration>,
    pub stderr: Stderr,
    /// The longest line the robot may send (a map is one line); see
    /// [`Remote::fit_to`]. Parsing a line takes memory a few times its size,
    /// so this bounds what a flooding robot can cost.
    pub max_line: usize,
}

/// The line limit for a world of n vertices and m edges: room for its map
/// (about 64 bytes per vertex and door end, and 8 MiB besides), at most 1 GiB.
pub fn line_limit(n: usize, m: usize) -> usize {
    (8usize << 20)
        .saturating_add(n.saturating_add(2 * m).saturating_mul(64))
        .min(1 << 30)
}

impl Default for Options {
    fn default() -> Options {
        Options {
            answer_timeout: DEFAULT_ANSWER_TIMEOUT,
            total_timeout: None,
            stderr: Stderr::Inherit,
            max_line: 8 << 20,
        }
    }
}

/// A robot program: the command and the oracle it carries.
pub struct Remote {
    command: String,
    oracle: Oracle,
    options: Options,
    /// The line limit for the next run, when fitted to a world (0: the
    /// options' own).
    fitted: std::sync::atomic::AtomicUsize,
    /// The robot's stderr from the last run, when collected.
    log: Mutex<Option<Vec<u8>>>,
    /// Whether the last run's command could not be run at all.
    unrunnable: std::sync::atomic::AtomicBool,
}

impl Remote {
    pub fn oracle(&self) -> &Oracle {
        &self.oracle
    }

    pub fn command(&self) -> &str {
        &self.command
    }

    /// Fits the line limit to the world the next runs are on, of n vertices
    /// and m edges (clew's side knows them; the robot is told nothing):
    /// [`line_limit`].
    pub fn fit_to(&self, n: usize, m: usize) {
        let limit = line_limit(n, m).max(self.options.max_line);
        self.fitted
            .store(limit, std::sync::atomic::Ordering::Relaxed);
    }

    /// The line limit of the next run.
    pub(crate) fn max_line(&self) -> usize {
        match self.fitted.load(std::sync::atomic::Ordering::Relaxed) {
            0 => self.options.max_line,
            n => n,
        }
    }

    /// The stderr the last run collected (`Stderr::Collect`), taken.
    pub fn take_log(&self) -> Option<Vec<u8>> {
        self.log.lock().ok()?.take()
    }

    /// Whether the last run's command could not be run at all: the shell
    /// exited 127 (not found) or 126 (not executable) before the robot sent
    /// anything, so no other world would go better.
    pub fn unrunnable(&self) -> bool {
        self.unrunnable.load(std::sync::atomic::Ordering::Relaxed)
    }
}

impl External for Remote {
    fn run(&self, robot: &mut Robot, _: Params) -> Result<Map, Halt> {
        let (result, ending) = session::run(self, robot);
        if let Ok(mut slot) = self.log.lock() {
            *slot = ending.log;
        }
        self.unrunnable
            .store(ending.unrunnable, std::sync::atomic::Ordering::Relaxed);
        result
    }
}

/// The choice that runs `command` as a robot carrying the oracle of the
/// algorithm `oracle` (or `none`), with its `length` checked as for that
/// algorithm. `name` is how views and tables call it. Returns the remote
/// too, for its log.
pub fn choice(
    command: &str,
    oracle: &str,
    length: Option<u32>,
    name: Option<&str>,
    options: Options,
) -> Result<(Choice, Arc<Remote>), String> {
    if command.trim().is_empty() {
        return Err("--robot: the command is empty; give the robot program to run".into());
    }
    let base = Choice::new(&format!("{}{oracle}", crate::algo::ROBOT_PREFIX), length)?;
    let remote = Arc::new(Remote {
        command: command.to_string(),
        oracle: Oracle::of(&base),
        options,
        fitted: std::sync::atomic::AtomicUsize::new(0),
        log: Mutex::new(None),
        unrunnable: std::sync::atomic::AtomicBool::new(false),
    });
    let program = Program {
        name: name.unwrap_or("robot").to_string(),
        runner: Some(remote.clone() as Arc<dyn External>),
    };
    Ok((Choice::robot(oracle, length, program)?, remote))
}
