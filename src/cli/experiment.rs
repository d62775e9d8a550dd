//! `clew experiment ...`: the paper's figures and table, with a progress
//! bar on a terminal (the library knows nothing of terminals).

use super::{CliResult, Failure};
use clap::{Args, ValueEnum};
use clew::experiment::{self, Config, Error, Progress, Report, Which};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Instant;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Target {
    Fig4a,
    Fig4b,
    Fig5,
    Table1,
    /// Beyond the paper: each algorithm beside its improved twin.
    Compare,
    All,
}

/// The long help (set on the subcommand in `cli/mod.rs`).
pub const LONG_ABOUT: &str = "Reproduces Section III.C of the paper: fig4a (cost against lattice size \
on full k × k lattices), fig4b (the same with 20 % of the vertices deleted, mean and standard \
error over --graphs lattices per size), fig5 (bounded with growing string length l on 20 × 20 \
lattices with holes, against circumference), table1 (the paper's bounds beside exponents fitted \
to the Figure 4 series), compare (beyond the paper: each algorithm beside its improved twin on \
the fig4a, fig4b and fig5 worlds, with the ratio of crossings; one row per world and \
pair), or all of them.\n\n\
Each experiment writes NAME.csv (one row per run), NAME.svg (the plot) and NAME.md (a summary \
table) into --out. Re-running an experiment is how its results are refreshed, but existing files \
are only replaced with --force. Every run is checked against its world; a wrong map fails the \
experiment with exit 1, naming the scenario, seed and algorithm. The same options give \
byte-identical files. Time per experiment goes to stderr.";

#[derive(Args, Debug)]
pub struct ExperimentArgs {
    /// Which experiment.
    #[arg(value_enum)]
    which: Target,
    /// Lattices per size (fig4b) and in fig5 [default: 30; --quick: 4].
    #[arg(long)]
    graphs: Option<usize>,
    /// Lattice sides k, as a list and/or inclusive ranges: 3..20 or 3,5,8
    /// [default: 3..20; --quick: 3..7].
    #[arg(long, value_delimiter = ',')]
    sizes: Option<Vec<String>>,
    /// Output directory.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Worker threads [default: all cores].
    #[arg(long)]
    jobs: Option<usize>,
    /// A small sweep that finishes in seconds.
    #[arg(long)]
    quick: bool,
    /// Base seed: graph i of a size has holes seed SEED + i [default: 1].
    #[arg(long)]
    seed: Option<u64>,
    /// Replace existing result files in --out.
    #[arg(long)]
    force: bool,
    /// Largest k for fixed-epsilon, whose cost grows as m²n [default: 20; --quick: 6].
    #[arg(long)]
    fixed_max_k: Option<usize>,
    /// fig5 string lengths (list and/or ranges) [default: 1..10, then steps up to past the
    /// deepest string circumference lays].
    #[arg(long, value_delimiter = ',')]
    lengths: Option<Vec<String>>,
    /// fig5 lattice side [default: 20; --quick: 8].
    #[arg(long)]
    fig5_size: Option<usize>,
    /// Only these Figure 4 algorithms (comma-separated).
    #[arg(long, value_delimiter = ',')]
    algorithms: Option<Vec<String>>,
    /// Fail a run that needs more crossings than this.
    #[arg(long)]
    max_crossings: Option<u64>,
    /// With --robot: the robot's series name in the CSV, plot and tables.
    #[arg(long, value_name = "N", requires = "robot", default_value = "robot")]
    name: String,
    /// With --robot: the string length of its oracle, if it takes one.
    #[arg(long, value_name = "L", requires = "robot")]
    length: Option<u32>,
    /// A robot program as one more series of fig4a and fig4b (docs/robots.md).
    #[command(flatten)]
    robot: super::robot::RobotArgs,
}

/// Parses `3..20,25` into the listed numbers (ranges inclusive).
fn numbers(items: &[String], flag: &str) -> Result<Vec<u64>, Failure> {
    let bad = |s: &str| {
        Failure::input(format!(
            "{flag} `{s}`: give numbers and inclusive ranges, e.g. {flag} 3..20 or {flag} 3,5,8"
        ))
    };
    let mut out = Vec::new();
    for item in items {
        let item = item.trim();
        match item.split_once("..") {
            Some((a, b)) => {
                let b = b.strip_prefix('=').unwrap_or(b);
                let (a, b): (u64, u64) = (
                    a.parse().map_err(|_| bad(item))?,
                    b.parse().map_err(|_| bad(item))?,
                );
                if a > b || b - a > 10_000 {
                    return Err(bad(item));
                }
                out.extend(a..=b);
            }
            None => out.push(item.parse().map_err(|_| bad(item))?),
        }
    }
    out.sort_unstable();
    out.dedup();
    Ok(out)
}

fn config(args: &ExperimentArgs) -> Result<Config, Failure> {
    let mut cfg = if args.quick {
        Config::quick()
    } else {
        Config::paper()
    };
    if let Some(g) = args.graphs {
        cfg.graphs = g;
    }
    if let Some(s) = &args.sizes {
        cfg.sizes = numbers(s, "--sizes")?
            .into_iter()
            .map(|k| k.min(usize::MAX as u64) as usize)
            .collect();
    }
    if let Some(s) = args.seed {
        cfg.seed = s;
    }
    if let Some(k) = args.fixed_max_k {
        cfg.fixed_max_k = k;
    }
    if let Some(l) = &args.lengths {
        cfg.lengths = Some(
            numbers(l, "--lengths")?
                .into_iter()
                .map(|l| l.min(u32::MAX as u64) as u32)
                .collect(),
        );
    }
    if let Some(s) = args.fig5_size {
        cfg.fig5_size = s;
    }
    if let Some(a) = &args.algorithms {
        cfg.algorithms = Some(a.clone());
    }
    if let Some(m) = args.max_crossings {
        cfg.max_crossings = m;
    }
    if args.robot.robot.is_some() {
        if !matches!(args.which, Target::Fig4a | Target::Fig4b | Target::All) {
            return Err(Failure::input(
                "--robot adds a series to fig4a and fig4b (and so to `all`); fig5, table1 and compare take none",
            ));
        }
        if args.robot.robot_log.is_some() {
            return Err(Failure::input(
                "--robot-log is not available in experiments, which run many robots at once; drop it",
            ));
        }
        let name = args.name.as_str();
        let ok = !name.is_empty()
            && name.len() <= 40
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_.+".contains(c));
        if !ok || clew::algo::named(name).is_some() {
            return Err(Failure::input(format!(
                "--name `{}`: give a series name of letters, digits and -_.+ (at most 40) that is not a built-in algorithm's",
                clew::text::echo(name)
            )));
        }
        let (choice, _) = args
            .robot
            .choice(args.length, clew::remote::Stderr::Null, false)?
            .expect("--robot given");
        cfg.robot = Some(clew::experiment::RobotSeries {
            name: Box::leak(name.to_string().into_boxed_str()),
            choice,
        });
    }
    cfg.validate().map_err(Failure::input)?;
    Ok(cfg)
}

fn failure(e: Error) -> Failure {
    match e {
        Error::Config(_) => Failure::input(e),
        _ => Failure::failed(e),
    }
}

/// A bar per batch on a terminal; nothing otherwise.
struct Bars {
    on: bool,
    bar: Mutex<Option<ProgressBar>>,
}

impl Bars {
    fn progress(&self, p: Progress) {
        if !self.on {
            return;
        }
        let mut bar = self.bar.lock().unwrap_or_else(|e| e.into_inner());
        match p {
            Progress::Begin { what, runs } => {
                if let Some(b) = bar.take() {
                    b.finish_and_clear();
                }
                let b = ProgressBar::new(runs as u64);
                b.set_style(
                    ProgressStyle::with_template("{prefix:>22} [{bar:40}] {pos}/{len} {elapsed}")
                        .unwrap_or_else(|_| ProgressStyle::default_bar())
                        .progress_chars("=> "),
                );
                b.set_prefix(what);
                *bar = Some(b);
            }
            Progress::Run => {
                if let Some(b) = bar.as_ref() {
                    b.inc(1);
                }
            }
        }
    }

    fn clear(&self) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|e| e.into_inner()).take() {
            b.finish_and_clear();
        }
    }
}

pub fn run(args: ExperimentArgs) -> CliResult {
    let cfg = config(&args)?;
    let which: Vec<Which> = match args.which {
        Target::Fig4a => vec![Which::Fig4a],
        Target::Fig4b => vec![Which::Fig4b],
        Target::Fig5 => vec![Which::Fig5],
        Target::Table1 => vec![Which::Table1],
        Target::Compare => vec![Which::Compare],
        Target::All => Which::ALL.to_vec(),
    };
    // Refuse before spending minutes, not after: every file of the set.
    let names: Vec<String> = which.iter().flat_map(|w| w.outputs()).collect();
    experiment::check_all(&args.out, &names, args.force).map_err(Failure::input)?;
    let jobs = match args.jobs {
        Some(0) => return Err(Failure::input("--jobs 0: use at least 1 worker thread")),
        Some(j) => j.min(256),
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(Failure::failed)?;
    let bars = Bars {
        on: std::io::stderr().is_terminal(),
        bar: Mutex::new(None),
    };
    let progress = |p: Progress| bars.progress(p);
    let started = Instant::now();
    let mut last = Instant::now();
    let mut write = |r: &Report| -> Result<(), Error> {
        bars.clear();
        let paths = experiment::write_all(&args.out, &r.files, args.force).map_err(|e| {
            // An unusable path is bad input (exit 2), a failed write is not.
            if e.unusable {
                Error::Config(e.message)
            } else {
                Error::Output(e.message)
            }
        })?;
        let runs = r.rows.len();
        eprintln!(
            "{}: {} in {:.2} s with {jobs} thread{}",
            r.which.name(),
            if runs > 0 {
                format!("{runs} runs")
            } else {
                "table".to_string()
            },
            last.elapsed().as_secs_f64(),
            if jobs == 1 { "" } else { "s" },
        );
        last = Instant::now();
        let shown: Vec<String> = paths.iter().map(|p| clew::text::path(p)).collect();
        println!("{}: {}", r.which.name(), shown.join(" "));
        for note in &r.notes {
            println!("  note: {note}");
        }
        Ok(())
    };
    let result = pool.install(|| -> Result<(), Error> {
        if which.len() > 1 {
            experiment::run_all(&cfg, &progress, &mut write)?;
        } else {
            let r = experiment::run(which[0], &cfg, &progress)?;
            write(&r)?;
        }
        Ok(())
    });
    bars.clear();
    result.map_err(failure)?;
    if which.len() > 1 {
        eprintln!("all: {:.2} s", started.elapsed().as_secs_f64());
    }
    Ok(())
}
