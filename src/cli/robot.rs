//! `--robot CMD` and its options, shared by `run`, `step` and `compare`, and
//! `clew robot check`.

use super::{Failure, check_log};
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
    /// Save the robot's stderr to FILE instead of passing it through (in
    /// `step` and `compare`, whose screen owns the terminal, it is
    /// discarded unless this is given).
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

/// `clew robot ...`.
#[derive(clap::Subcommand, Debug)]
pub enum RobotCmd {
    /// A conformance run: the robot on every shipped scenario, generated
    /// cycles, lattices with holes and multigraphs, and relabelled and rotated
    /// twins; world by world, its verdict beside the built-in of its oracle.
    /// Exit 0 only if every map is correct (see docs/robots.md).
    Check(CheckArgs),
}

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The robot program (a shell command).
    pub command: String,
    /// The oracle it carries (any algorithm's name, or `none`).
    #[arg(long, value_name = "NAME", default_value = "none")]
    pub oracle: String,
    /// The string length, for the oracles that take one.
    #[arg(long)]
    pub length: Option<u32>,
    /// Seconds for each answer, and with `,TOTAL` for each world's run.
    #[arg(long, value_name = "SECS[,TOTAL]", default_value = "10,120")]
    pub robot_timeout: String,
    /// Where the shipped scenarios are (default: ./scenarios, skipped if absent).
    #[arg(long, value_name = "DIR")]
    pub scenarios: Option<PathBuf>,
    /// Stop each run after this many crossings.
    #[arg(long, value_name = "N", default_value_t = 10_000_000)]
    pub max_crossings: u64,
    /// Save the robot's stderr, world by world under a header each, to
    /// FILE. Without it the stderr is not shown: a failing world's line
    /// quotes its last line.
    #[arg(long, value_name = "FILE")]
    pub robot_log: Option<PathBuf>,
    /// Overwrite an existing --robot-log file.
    #[arg(long, requires = "robot_log")]
    pub force: bool,
}

pub fn run(cmd: RobotCmd) -> super::CliResult {
    match cmd {
        RobotCmd::Check(args) => check(args),
    }
}

/// The worlds of a conformance run, by name.
type Named = (String, clew::world::World);
/// The worlds, and the twins with the index of the world each is a twin of.
type Worlds = (Vec<Named>, Vec<(usize, Named)>);

/// The worlds of a conformance run, and the twins, each with the index of
/// the world it is a twin of.
fn worlds(dir: Option<&Path>) -> Result<Worlds, Failure> {
    use clew::world::{self, World};
    let mut out: Vec<(String, World)> = Vec::new();
    let dir_given = dir.is_some();
    let dir = dir.unwrap_or(Path::new("scenarios"));
    match std::fs::read_dir(dir) {
        Ok(entries) => {
            let mut paths: Vec<PathBuf> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "ron" || x == "json"))
                .collect();
            paths.sort();
            for p in paths {
                let s = clew::scenario::load(&p).map_err(Failure::input)?;
                out.push((s.spec.name.clone(), (*s.world).clone()));
            }
        }
        Err(e) if dir_given => {
            return Err(Failure::input(format!(
                "--scenarios {}: {e}; give the directory of the scenario files",
                dir.display()
            )));
        }
        Err(_) => eprintln!(
            "clew: note: no ./scenarios here, so the shipped scenarios are not checked; run from clew's directory or give --scenarios DIR"
        ),
    }
    let built = |r: Result<World, world::BuildError>| r.map_err(|e| Failure::failed(e.to_string()));
    for n in [3, 5, 8] {
        out.push((format!("cycle {n}"), built(world::cycle(n))?));
    }
    for seed in [1, 2, 3] {
        let holes = clew::scenario::Holes::draw(7, 7, 0.2, seed)
            .map_err(|e| Failure::failed(e.to_string()))?;
        out.push((
            format!("7x7 lattice, 20% holes, seed {seed}"),
            built(world::lattice(7, 7, holes.present()))?,
        ));
    }
    // Multigraphs: parallel edges, self-loops, a bouquet.
    out.push((
        "two rooms, three parallel doors".into(),
        built(world::from_rotation(
            2,
            &[(0, 1), (0, 1), (0, 1)],
            &[vec![0, 1, 2], vec![2, 1, 0]],
            0,
            0,
        ))?,
    ));
    out.push((
        "a room with two self-loops and a tail".into(),
        built(world::from_rotation(
            2,
            &[(0, 0), (0, 0), (0, 1)],
            &[vec![0, 1, 0, 2, 1], vec![2]],
            0,
            0,
        ))?,
    ));
    out.push((
        "a triangle with a doubled side".into(),
        built(world::from_rotation(
            3,
            &[(0, 1), (1, 2), (2, 0), (0, 1)],
            &[vec![0, 3, 2], vec![1, 3, 0], vec![2, 1]],
            0,
            1,
        ))?,
    ));
    // Twins (MODEL.md §5): the robot must not be able to tell them apart.
    let originals: Vec<(usize, String, World)> = out
        .iter()
        .enumerate()
        .filter(|(_, (_, w))| w.n() >= 2 && w.n() <= 100)
        .map(|(i, (name, w))| (i, name.clone(), w.clone()))
        .collect();
    let mut twins = Vec::new();
    for (i, name, w) in originals {
        let perm: Vec<usize> = (0..w.n()).rev().collect();
        let mut twin = w.relabelled(&perm);
        for v in 0..twin.n() {
            twin = twin.rotated(v, v % 3 + 1);
        }
        twins.push((i, (format!("{name}, relabelled and rotated"), twin)));
    }
    Ok((out, twins))
}

fn check(args: CheckArgs) -> super::CliResult {
    let robot = RobotArgs {
        robot: Some(args.command.clone()),
        oracle: Some(args.oracle.clone()),
        robot_timeout: Some(args.robot_timeout.clone()),
        robot_log: args.robot_log.clone(),
    };
    // Collected world by world, never passed through: 49 runs of a robot
    // that prints a traceback each would bury the verdicts.
    let (choice, remote) = robot
        .choice(args.length, Stderr::Collect, args.force)?
        .expect("a command");
    let mut log = check_log::Log::default();
    // The built-in whose oracle the robot carries, as the baseline.
    let builtin = (choice.algorithm.name != clew::algo::NO_ORACLE.name)
        .then(|| Choice::new(choice.algorithm.name, args.length).ok())
        .flatten();
    // The oracle as `clew mappable` reads it, to judge a give-up.
    let mappable = clew::mappable::oracle(choice.algorithm.name).ok();
    let (mut worlds, twins) = worlds(args.scenarios.as_deref())?;
    let originals = worlds.len();
    let twin_of: Vec<Option<usize>> = (0..originals)
        .map(|_| None)
        .chain(twins.iter().map(|(i, _)| Some(*i)))
        .collect();
    worlds.extend(twins.into_iter().map(|(_, w)| w));
    let mut crossings: Vec<Option<u64>> = Vec::new();
    let (mut good, mut bad) = (0, 0);
    let mut unrunnable = None;
    println!(
        "robot check: `{}` with --oracle {}, {} worlds",
        clew::text::echo(&args.command),
        choice.algorithm.name,
        worlds.len()
    );
    for (k, (name, world)) in worlds.iter().enumerate() {
        let world = Arc::new(world.clone());
        remote.fit_to(world.n(), world.m());
        let out = clew::run::run(
            &world,
            &choice,
            Some(args.max_crossings),
            &mut clew::body::NullSink,
        );
        let last_line = log.add(name, &world, remote.take_log().unwrap_or_default());
        let base = builtin.as_ref().map(|b| {
            clew::run::run(
                &world,
                b,
                Some(args.max_crossings),
                &mut clew::body::NullSink,
            )
        });
        let beside = match &base {
            Some(b) if b.correct() => format!("; {} {}", b_name(&builtin), b.costs.total()),
            Some(b) => format!(
                "; {} cannot finish ({})",
                b_name(&builtin),
                b.halt
                    .as_ref()
                    .map(|h| h.to_string())
                    .unwrap_or_else(|| "wrong map".into())
            ),
            None => String::new(),
        };
        use clew::body::Halt;
        let (ok, verdict) = match (&out.halt, &out.check) {
            (None, Ok(())) => (true, format!("correct, {} crossings", out.costs.total())),
            (None, Err(m)) => (false, format!("WRONG MAP: {m}")),
            (Some(Halt::Cannot(why)), _) => {
                // A give-up is right exactly where no robot with this oracle
                // could finish: where `clew mappable` finds a twin.
                let answer = mappable.and_then(|o| {
                    clew::mappable::decide(&world, o, clew::mappable::Limits::default()).ok()
                });
                let excused = answer
                    .as_ref()
                    .is_some_and(|a| a.verdict == clew::mappable::Verdict::No);
                let said = match &answer {
                    Some(a) => format!(" (mappable: {})", a.verdict.word()),
                    None => String::new(),
                };
                (
                    excused,
                    format!(
                        "{}: {why}{said}",
                        if excused {
                            "gave up (accepted: the world has a twin)"
                        } else {
                            "GAVE UP"
                        }
                    ),
                )
            }
            (Some(Halt::Fault(why)), _) if why.contains("--robot-timeout") => {
                (false, format!("TIME-OUT: {why}"))
            }
            (Some(Halt::Fault(why)), _) => (false, format!("PROTOCOL OR RULE VIOLATION: {why}")),
            (Some(h), _) => (false, format!("STOPPED: {h}")),
        };
        crossings.push(out.correct().then(|| out.costs.total()));
        // A twin differs from its world only in what the robot cannot sense.
        let twin_note = match twin_of[k].map(|i| crossings[i]) {
            Some(Some(c)) if Some(c) != crossings[k] => format!(
                "; note: {c} crossings on the world it is a twin of (a deterministic robot makes the same)"
            ),
            _ => String::new(),
        };
        if ok {
            good += 1;
        } else {
            bad += 1;
        }
        let quoted = match last_line {
            Some(last) if !ok => check_log::quote(&last, out.halt.as_ref()),
            _ => String::new(),
        };
        println!(
            "{} {} (n={}, m={}): {verdict}{beside}{twin_note}{quoted}",
            if ok { "ok  " } else { "FAIL" },
            clew::text::echo(name),
            world.n(),
            world.m()
        );
        // A command the shell cannot run fails every world the same way;
        // one that ran before is judged world by world.
        if k == 0 && !ok && remote.unrunnable() && worlds.len() > 1 {
            unrunnable = Some(worlds.len() - k - 1);
            break;
        }
    }
    if let Some(left) = unrunnable {
        if let Some(path) = &args.robot_log {
            write_log(path, log.text(), args.force)?;
        }
        return Err(Failure::fault(format!(
            "robot check: the command `{}` could not be run (the shell exited before the robot \
             sent anything, as for a missing or non-executable program), so the other {left} \
             worlds were not tried: check the command",
            clew::text::echo(&args.command)
        )));
    }
    println!("{good} passed, {bad} failed");
    match &args.robot_log {
        Some(path) => write_log(path, log.text(), args.force)?,
        None if log.worlds() > 0 => eprintln!(
            "clew: note: the robot wrote to its stderr in {} of {} worlds; --robot-log FILE keeps it",
            log.worlds(),
            worlds.len()
        ),
        None => {}
    }
    if bad > 0 {
        return Err(Failure::failed(format!(
            "robot check: {bad} of {} worlds failed",
            worlds.len()
        )));
    }
    Ok(())
}

fn b_name(b: &Option<Choice>) -> String {
    b.as_ref().map(|c| c.label()).unwrap_or_default()
}
