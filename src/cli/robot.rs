//! `--robot CMD` and its options, shared by `run`, `step` and `compare`, and
//! `clew robot check`.

use super::Failure;
use clap::Args;
use clew::algo::Choice;
use clew::remote::{Options, Remote, Stderr};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

#[derive(Args, Debug, Default, Clone)]
pub struct RobotArgs {
    /// Run a robot program instead of a built-in algorithm: a shell command
    /// whose stdin and stdout speak the protocol of docs/robots.md, e.g.
    /// "python3 clients/python/examples/dfs_knots.py".
    #[arg(long, value_name = "CMD")]
    pub robot: Option<String>,
    /// The oracle the robot carries: the name of any algorithm (`clew algos`)
    /// gives that algorithm's oracle; `none` gives none (the default).
    #[arg(long, value_name = "NAME", requires = "robot")]
    pub oracle: Option<String>,
    /// Seconds clew waits for each answer (default 10); `ANSWER,TOTAL`
    /// bounds the whole run too.
    #[arg(long, value_name = "SECS[,TOTAL]", requires = "robot")]
    pub robot_timeout: Option<String>,
    /// Save the robot's stderr to FILE instead of passing it through.
    #[arg(long, value_name = "FILE", requires = "robot")]
    pub robot_log: Option<PathBuf>,
}

/// Exit code for a robot program's fault (README, Exit codes).
pub const FAULT: u8 = 3;

fn seconds(text: &str) -> Result<Duration, String> {
    let s: f64 = text.trim().parse().map_err(|_| {
        format!(
            "--robot-timeout: `{}` is not a number of seconds; give e.g. 10 or 10,600",
            clew::text::echo(text)
        )
    })?;
    if !(s.is_finite() && s > 0.0 && s < 1e9) {
        return Err(format!(
            "--robot-timeout: {s} is not a usable number of seconds; give a positive number"
        ));
    }
    Ok(Duration::from_secs_f64(s))
}

impl RobotArgs {
    /// The robot's choice, if `--robot` was given. `stderr` is where its
    /// stderr goes without `--robot-log`.
    pub fn choice(
        &self,
        length: Option<u32>,
        stderr: Stderr,
        force: bool,
    ) -> Result<Option<(Choice, Arc<Remote>)>, Failure> {
        let Some(command) = &self.robot else {
            return Ok(None);
        };
        let mut options = Options {
            stderr,
            ..Options::default()
        };
        if let Some(t) = &self.robot_timeout {
            let (answer, total) = match t.split_once(',') {
                Some((a, b)) => (a, Some(b)),
                None => (t.as_str(), None),
            };
            options.answer_timeout = seconds(answer).map_err(Failure::input)?;
            options.total_timeout = total.map(seconds).transpose().map_err(Failure::input)?;
        }
        if let Some(log) = &self.robot_log {
            clew::fsio::check_writable(log, force).map_err(Failure::input)?;
            options.stderr = Stderr::Collect;
        }
        let oracle = self.oracle.as_deref().unwrap_or("none");
        clew::remote::choice(command, oracle, length, None, options)
            .map(Some)
            .map_err(Failure::input)
    }

    /// Writes the robot's stderr to `--robot-log`, if asked.
    pub fn write_log(&self, remote: &Remote, force: bool) -> Result<(), Failure> {
        if let (Some(path), Some(log)) = (&self.robot_log, remote.take_log()) {
            write_log(path, &log, force)?;
        }
        Ok(())
    }
}

fn write_log(path: &Path, log: &[u8], force: bool) -> Result<(), Failure> {
    clew::fsio::write_atomic(path, log, force).map_err(Failure::write)
}
