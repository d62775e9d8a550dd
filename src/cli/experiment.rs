//! `clew experiment ...`: the paper's figures and table, with a progress
//! bar on a terminal (the library knows nothing of terminals).

use super::{CliResult, Failure};
use clap::{Args, ValueEnum};
use clew::experiment::{self, Config, Error, Progress, Report, Rows, Shard, Which};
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
    /// Beyond the paper's sizes: Figure 4's lattices, full and with holes,
    /// to k = 64 (fixed-epsilon and the other O(m²n) walks to 40); not in `all`.
    Scaling,
    All,
    /// Join the shard files of `--shard` runs (in the directories given)
    /// into the files one unsharded run writes.
    Merge,
}

/// The long help (set on the subcommand in `cli/mod.rs`).
pub const LONG_ABOUT: &str = "Reproduces Section III.C of the paper: fig4a (cost against lattice size \
on full k × k lattices), fig4b (the same with 20 % of the vertices deleted, mean and standard \
error over --graphs lattices per size), fig5 (bounded with growing string length l on 20 × 20 \
lattices with holes, against circumference), table1 (the paper's bounds beside exponents fitted \
to the Figure 4 series), compare (beyond the paper: each algorithm beside its improved twin on \
the fig4a, fig4b and fig5 worlds, with the ratio of crossings; one row per world and \
pair), or all of them. scaling (not part of all) runs the Figure 4 lattices past the paper's \
sizes, to k = 64, for its twelve lattice series (every Figure 4 algorithm, knots-greedy, \
fixed-epsilon*, the + twins of the ε strings and circumference, the pebbles), refits Table I's exponents on the larger sizes and asks \
where fixed-epsilon* stops beating movable-epsilon (NAME.md answers; also NAME-ratio.svg); \
it takes minutes, and --shard splits it.\n\n\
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
    /// Lattices with holes per size (fig4b, scaling) and in fig5 [default: 30; --quick: 4].
    #[arg(long)]
    graphs: Option<usize>,
    /// Lattice sides k, as a list and/or inclusive ranges: 3..20 or 3,5,8
    /// [default: 3..20; scaling: 3..32,36,40,44,48,52,56,60,64; --quick: 3..7].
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
    /// Largest k for fixed-epsilon, whose cost grows as m²n (in scaling, also
    /// fixed-epsilon+ and fixed-marker) [default: 20; scaling: 40; --quick: 6].
    #[arg(long)]
    fixed_max_k: Option<usize>,
    /// fig5 string lengths (list and/or ranges) [default: 1..10, then steps up to past the
    /// deepest string circumference lays].
    #[arg(long, value_delimiter = ',')]
    lengths: Option<Vec<String>>,
    /// fig5 lattice side [default: 20; --quick: 8].
    #[arg(long)]
    fig5_size: Option<usize>,
    /// Only these Figure 4 series (comma-separated): fixed-epsilon,
    /// movable-epsilon, circumference, knots-door, knots-vertex, and the
    /// pebbles marker and fixed-marker; scaling also takes knots-greedy,
    /// fixed-epsilon+, fixed-epsilon*, movable-epsilon+ and circumference+.
    #[arg(long, value_delimiter = ',')]
    algorithms: Option<Vec<String>>,
    /// Fail a run that needs more crossings than this.
    #[arg(long)]
    max_crossings: Option<u64>,
    /// Run only slice I of N of the sweep (1 <= I <= N) and write
    /// SERIES.shard-I-of-N.csv into --out; `clew experiment merge` joins
    /// the N slices into the files of an unsharded run, byte for byte.
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// For `merge`: the directories holding the shard files.
    #[arg(value_name = "DIR")]
    dirs: Vec<PathBuf>,
    /// With --robot: the robot's series name in the CSV, plot and tables.
    #[arg(long, value_name = "N", requires = "robot", default_value = "robot")]
    name: String,
    /// With --robot: the string length of its oracle, if it takes one.
    #[arg(long, value_name = "L", requires = "robot")]
    length: Option<u32>,
    /// A robot program as one more series of fig4a, fig4b and fig5 (docs/robots.md).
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
                if a > b {
                    return Err(Failure::input(format!(
                        "{flag} `{item}` runs backwards; write {flag} {b}..{a}"
                    )));
                }
                if b - a > 10_000 {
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

/// The experiments a target runs.
fn targets(which: Target) -> Vec<Which> {
    match which {
        Target::Fig4a => vec![Which::Fig4a],
        Target::Fig4b => vec![Which::Fig4b],
        Target::Fig5 => vec![Which::Fig5],
        Target::Table1 => vec![Which::Table1],
        Target::Compare => vec![Which::Compare],
        Target::Scaling => vec![Which::Scaling],
        Target::All => Which::ALL.to_vec(),
        Target::Merge => Vec::new(),
    }
}

fn config(args: &ExperimentArgs) -> Result<Config, Failure> {
    let mut cfg = if args.quick {
        Config::quick()
    } else if args.which == Target::Scaling {
        Config::scaling()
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
        if !matches!(
            args.which,
            Target::Fig4a | Target::Fig4b | Target::Fig5 | Target::All
        ) {
            return Err(Failure::input(
                "--robot adds a series to fig4a, fig4b and fig5 (and so to `all`); table1, compare and scaling take none",
            ));
        }
        let oracle = args.robot.oracle.as_deref().unwrap_or("none");
        let takes = clew::algo::named(oracle).is_some_and(|a| a.takes_length);
        if args.which == Target::Fig5 && !takes {
            return Err(Failure::input(format!(
                "fig5 --robot: Figure 5 varies the string length l, so give an oracle that takes one (--oracle bounded, bounded+ or bounded-unknown), not `{}`",
                clew::text::echo(oracle)
            )));
        }
        if args.which == Target::Fig5 && args.length.is_some() {
            return Err(Failure::input(
                "fig5 --robot: the robot runs at every Figure 5 length (--lengths); drop --length",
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
        // Figure 5 sets l per run; any l makes the choice until then.
        let length = match args.length {
            None if args.which == Target::Fig5 => Some(1),
            l => l,
        };
        let (choice, _) = args
            .robot
            .choice(length, clew::remote::Stderr::Null, false)?
            .expect("--robot given");
        cfg.robot = Some(clew::experiment::RobotSeries {
            name: Box::leak(name.to_string().into_boxed_str()),
            choice,
        });
    }
    cfg.validate_for(&targets(args.which))
        .map_err(Failure::input)?;
    Ok(cfg)
}

fn failure(e: Error) -> Failure {
    match e {
        // A lattice the options cannot build (too many holes to stay
        // connected) is bad input: other sizes or seeds are the fix.
        Error::Config(_) | Error::Build { .. } => Failure::input(e),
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
    if args.which == Target::Merge {
        return merge(&args);
    }
    if !args.dirs.is_empty() {
        return Err(Failure::input(format!(
            "unexpected argument {}: only `clew experiment merge` takes directories",
            clew::text::path(&args.dirs[0])
        )));
    }
    let mut cfg = config(&args)?;
    let shard = match &args.shard {
        Some(s) => Some(Shard::parse(s).map_err(Failure::input)?),
        None => None,
    };
    if let Some(shard) = shard {
        if cfg.robot.is_some() {
            return Err(Failure::input(
                "--shard with --robot: a shard file cannot name the robot program, so the merge could not rebuild its series; run robot series unsharded",
            ));
        }
        cfg.rows = Rows::shard(shard);
    }
    let which = targets(args.which);
    if let Some(shard) = shard {
        return run_shard(&args, &cfg, shard, &which);
    }
    execute(&args, &cfg, &which, None)
}

/// The name a series set goes by in shard files.
fn series_name(which: &[Which]) -> &'static str {
    match which {
        [one] => one.name(),
        _ => "all",
    }
}

/// Runs one slice and writes its shard file, nothing else.
fn run_shard(args: &ExperimentArgs, cfg: &Config, shard: Shard, which: &[Which]) -> CliResult {
    let name = shard.file_name(series_name(which));
    let pool = pool(args.jobs)?;
    experiment::check_all(&args.out, std::slice::from_ref(&name), args.force)
        .map_err(Failure::input)?;
    let started = Instant::now();
    pool.install(|| -> Result<(), Error> {
        if which.len() > 1 {
            experiment::run_all(cfg, &experiment::quiet, &mut |_| Ok(()))?;
        } else {
            experiment::run(which[0], cfg, &experiment::quiet)?;
        }
        Ok(())
    })
    .map_err(failure)?;
    let text = experiment::shard_file(series_name(which), cfg).map_err(Failure::failed)?;
    let path = args.out.join(&name);
    clew::fsio::write_atomic(&path, text.as_bytes(), args.force).map_err(Failure::write)?;
    eprintln!(
        "shard {}/{}: {} runs in {:.2} s",
        shard.index,
        shard.count,
        text.lines().count().saturating_sub(2),
        started.elapsed().as_secs_f64()
    );
    println!("{}", clew::text::path(&path));
    Ok(())
}

/// Reads every shard file in `args.dirs` and writes what the unsharded run
/// would have written into --out.
fn merge(args: &ExperimentArgs) -> CliResult {
    if args.dirs.is_empty() {
        return Err(Failure::input(
            "merge needs the directories the shards wrote: clew experiment merge DIR...",
        ));
    }
    let mut files = Vec::new();
    for dir in &args.dirs {
        let entries = std::fs::read_dir(dir).map_err(|e| {
            Failure::input(format!(
                "{}: cannot read the directory: {e}",
                clew::text::path(dir)
            ))
        })?;
        let mut names: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.contains(".shard-") && n.ends_with(".csv"))
            })
            .collect();
        names.sort();
        if names.is_empty() {
            // Named on purpose, so most likely a slip (a glob that caught
            // another directory, a shard not finished): say so, not skip it.
            return Err(Failure::input(format!(
                "{}: no shard files here (SERIES.shard-I-of-N.csv, written by `--shard I/N --out DIR`): name only the directories the shards wrote",
                clew::text::path(dir)
            )));
        }
        for p in names {
            let bytes = clew::fsio::read_limited(&p, 1 << 30).map_err(Failure::input)?;
            let text = String::from_utf8(bytes)
                .map_err(|_| Failure::input(format!("{}: not UTF-8 text", clew::text::path(&p))))?;
            files.push((clew::text::path(&p), text));
        }
    }
    let (which, cfg) = experiment::merge_shards(&files).map_err(Failure::input)?;
    execute(args, &cfg, &which, Some(files.len()))
}

fn pool(jobs: Option<usize>) -> Result<rayon::ThreadPool, Failure> {
    let jobs = match jobs {
        Some(0) => return Err(Failure::input("--jobs 0: use at least 1 worker thread")),
        Some(j) => j.min(256),
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(Failure::failed)
}

/// Runs (or, merged from `merged` shard files, re-reads) the series and
/// writes their files.
fn execute(
    args: &ExperimentArgs,
    cfg: &Config,
    which: &[Which],
    merged: Option<usize>,
) -> CliResult {
    let cfg = cfg.clone();
    // Usage first: a bad --jobs must not leave an empty --out behind.
    let pool = pool(args.jobs)?;
    // Refuse before spending minutes, not after: every file of the set.
    let names: Vec<String> = which.iter().flat_map(|w| w.outputs()).collect();
    experiment::check_all(&args.out, &names, args.force).map_err(Failure::input)?;
    let jobs = pool.current_num_threads();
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
        let what = match (runs, merged) {
            (0, _) => "table".to_string(),
            (_, Some(shards)) => format!(
                "{runs} runs merged from {shards} shard file{}",
                if shards == 1 { "" } else { "s" }
            ),
            _ => format!("{runs} runs"),
        };
        eprintln!(
            "{}: {what} in {:.2} s with {jobs} thread{}",
            r.which.name(),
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
