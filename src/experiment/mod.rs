//! Reproducing the paper's Section III.C (MODEL.md §6): Figure 4a/4b (cost
//! against lattice size), Figure 5 (`bounded` against string length) and
//! Table I (bounds against fitted growth exponents).
//!
//! Algorithms are looked up by name in the registry, so an experiment whose
//! algorithm is not built fails with "algorithm X not available". Every run
//! is checked against its world; a wrong map fails the whole experiment.
//! Rows come back in job order whatever the parallel schedule, and contain
//! no wall times, so the same configuration always gives the same bytes.
//! Terminal concerns (progress bars, timing) stay with the caller, which
//! passes a [`Progress`] callback and runs this inside its own rayon pool.

mod compare;
mod exec;
mod fig4;
mod fig5;
mod files;
mod plot;
mod record;
mod scaling;
mod shard;
mod stats;
mod table1;

pub use compare::{Compare, FIG4_PAIRS, FIG5_PAIRS, Pairing, Summary};
pub use exec::Lattice;
pub use fig4::{FIG4_ALGORITHMS, Fig4, PEBBLES};
pub use fig5::Fig5;
pub use files::{Output, check_all, existing, write_all};
pub use plot::{Chart, Legend, Point, Series};
pub use record::{HEADER, Row, lattice_spec, parse_csv, write_csv};
pub use scaling::{CROSSOVER, Curve, SCALING_SERIES, Scaling};
pub use shard::{Rows, Shard, merge as merge_shards, shard_file};
pub use stats::{loglog_slope, mean_se};
pub use table1::{Fit, Table1};

/// The experiments, as named on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Which {
    Fig4a,
    Fig4b,
    Fig5,
    Table1,
    /// Beyond the paper: each algorithm beside its improved twin.
    Compare,
    /// Beyond the paper's sizes: Figure 4's lattices to k = 64. Not part
    /// of `all`, which reproduces the paper.
    Scaling,
}

impl Which {
    pub const ALL: [Which; 5] = [
        Which::Fig4a,
        Which::Fig4b,
        Which::Fig5,
        Which::Table1,
        Which::Compare,
    ];

    /// Every experiment, those of `all` and the rest.
    pub const EVERY: [Which; 6] = [
        Which::Fig4a,
        Which::Fig4b,
        Which::Fig5,
        Which::Table1,
        Which::Compare,
        Which::Scaling,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Which::Fig4a => "fig4a",
            Which::Fig4b => "fig4b",
            Which::Fig5 => "fig5",
            Which::Table1 => "table1",
            Which::Compare => "compare",
            Which::Scaling => "scaling",
        }
    }

    /// The files the experiment writes into the output directory.
    pub fn outputs(self) -> Vec<String> {
        if self == Which::Scaling {
            return [
                "scaling.csv",
                "scaling.svg",
                "scaling-ratio.svg",
                "scaling.md",
            ]
            .map(String::from)
            .to_vec();
        }
        ["csv", "svg", "md"]
            .iter()
            .map(|ext| format!("{}.{ext}", self.name()))
            .collect()
    }
}

/// What to run. [`Config::paper`] is the default sweep, [`Config::quick`] a
/// small one for tests.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Config {
    /// Lattice sides k (k × k) for Figure 4.
    pub sizes: Vec<usize>,
    /// Graphs per size (Figure 4b) and in Figure 5.
    pub graphs: usize,
    /// Fraction of vertices deleted for Figure 4b and Figure 5.
    pub holes: f64,
    /// `fixed-epsilon` runs only on k ≤ this (its cost grows as m²n).
    pub fixed_max_k: usize,
    /// The lattice side of Figure 5.
    pub fig5_size: usize,
    /// Figure 5's string lengths; `None` picks them from the deepest string
    /// `circumference` needs on those graphs.
    pub lengths: Option<Vec<u32>>,
    /// Graph i of a size has holes seed `seed + i` (wrapping at 2^64).
    pub seed: u64,
    /// Only these Figure 4 algorithms (all of them when `None`).
    pub algorithms: Option<Vec<String>>,
    /// A run that needs more crossings than this fails the experiment.
    pub max_crossings: u64,
    /// Where the rows come from: runs made here, a shard's slice of them,
    /// or the merged slices (`shard`). Not part of the sweep.
    #[serde(skip)]
    pub rows: Rows,
    /// A robot program (docs/robots.md) run as one more series of Figure
    /// 4a and 4b, after every built-in run. Not recorded in shard files:
    /// `--shard` refuses a robot.
    #[serde(skip)]
    pub robot: Option<RobotSeries>,
}

/// A robot program as an experiment series: its name in the CSV, the plot
/// and the tables, and its choice (a program carrying an oracle).
#[derive(Clone, Copy, Debug)]
pub struct RobotSeries {
    pub name: &'static str,
    pub choice: crate::algo::Choice,
}

impl PartialEq for RobotSeries {
    /// By name and oracle: two programs cannot be compared otherwise.
    fn eq(&self, other: &RobotSeries) -> bool {
        self.name == other.name && self.choice.label() == other.choice.label()
    }
}

impl Config {
    /// The paper's sweep: k = 3..=20 for every algorithm (fixed-epsilon
    /// included: on this project's implementation k = 20 takes about a
    /// million crossings, well under a second), 30 graphs, 20 % holes,
    /// 20 × 20 for Figure 5.
    pub fn paper() -> Config {
        Config {
            sizes: (3..=20).collect(),
            graphs: 30,
            holes: 0.2,
            fixed_max_k: 20,
            fig5_size: 20,
            lengths: None,
            seed: 1,
            algorithms: None,
            max_crossings: 200_000_000,
            rows: Rows::Run,
            robot: None,
        }
    }

    /// The sweep of `experiment scaling`: every k to 32, so that a
    /// crossover is found to the size, then steps of 4 to 64 (the O(m²n)
    /// walks to 40), on the paper's 30 graphs per size: at the paper's
    /// sizes its runs are those of Figure 4a and 4b.
    pub fn scaling() -> Config {
        Config {
            sizes: (3..=32).chain((36..=64).step_by(4)).collect(),
            fixed_max_k: 40,
            ..Config::paper()
        }
    }

    /// A small sweep that finishes in seconds.
    pub fn quick() -> Config {
        Config {
            sizes: (3..=7).collect(),
            graphs: 4,
            fixed_max_k: 6,
            fig5_size: 8,
            ..Config::paper()
        }
    }

    /// Checks the numbers a user can set.
    pub fn validate(&self) -> Result<(), String> {
        if self.sizes.is_empty() {
            return Err("--sizes is empty; give lattice sides such as 3..20".into());
        }
        // The extreme side, so that `3..300` is refused for its 300, not 201.
        let (lo, hi) = (
            self.sizes.iter().copied().min().unwrap_or(2),
            self.sizes.iter().copied().max().unwrap_or(2),
        );
        if let Some(k) = [hi, lo].into_iter().find(|k| !(2..=200).contains(k)) {
            return Err(format!(
                "lattice side {k} is out of range; --sizes takes sides from 2 to 200"
            ));
        }
        if !(1..=1000).contains(&self.graphs) {
            return Err(format!(
                "--graphs {} is out of range; use 1 to 1000",
                self.graphs
            ));
        }
        if !(0.0..0.9).contains(&self.holes) {
            return Err(format!(
                "holes fraction {} is out of range; use 0 to 0.9",
                self.holes
            ));
        }
        if !(3..=200).contains(&self.fig5_size) {
            return Err(format!(
                "Figure 5 size {} is out of range; use 3 to 200",
                self.fig5_size
            ));
        }
        if let Some(ls) = &self.lengths
            && (ls.is_empty() || ls.contains(&0))
        {
            return Err("--lengths needs string lengths of at least 1".into());
        }
        Ok(())
    }

    /// [`Config::validate`], and `--algorithms` names series that `which`
    /// runs: Figure 4's (with the pebbles), or for `scaling` its own.
    pub fn validate_for(&self, which: &[Which]) -> Result<(), String> {
        self.validate()?;
        let Some(names) = &self.algorithms else {
            return Ok(());
        };
        let (known, what): (Vec<&str>, &str) = if which == [Which::Scaling] {
            (
                SCALING_SERIES.iter().map(|s| s.algorithm).collect(),
                "a scaling",
            )
        } else {
            (
                FIG4_ALGORITHMS.iter().chain(&PEBBLES).copied().collect(),
                "a Figure 4",
            )
        };
        match names.iter().find(|n| !known.contains(&n.as_str())) {
            Some(bad) => Err(format!(
                "`{}` is not {what} algorithm; choose from {}",
                crate::text::echo(bad),
                known.join(", ")
            )),
            None => Ok(()),
        }
    }

    /// A one-line description of the sweep, for summaries.
    pub fn describe(&self) -> String {
        format!(
            "{}; Figure 5 on {s}x{s}",
            self.describe_lattices(),
            s = self.fig5_size
        ) + &self
            .robot
            .map(|r| {
                format!(
                    "; the robot program `{}` as a series ({})",
                    r.name,
                    r.choice.label()
                )
            })
            .unwrap_or_default()
    }

    /// The lattice part of [`Config::describe`], for sweeps without Figure 5.
    pub fn describe_lattices(&self) -> String {
        let sizes = match (self.sizes.first(), self.sizes.last()) {
            (Some(a), Some(b)) if self.sizes.len() == b - a + 1 => format!("k = {a}..={b}"),
            _ => format!(
                "k = {}",
                self.sizes
                    .iter()
                    .map(|k| k.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        };
        format!(
            "{sizes}; {} graphs per size with {} % holes (seeds {}..={}); fixed-epsilon for k <= {}",
            self.graphs,
            self.holes * 100.0,
            self.seed,
            self.seed.wrapping_add(self.graphs as u64 - 1),
            self.fixed_max_k,
        )
    }
}

/// Why an experiment failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    #[error("algorithm `{algorithm}` not available ({experiment} needs it): {why}")]
    Missing {
        algorithm: String,
        experiment: &'static str,
        why: String,
    },
    #[error("FAILED RUN on {scenario} (seed {seed}) with {algorithm}: {why}")]
    Wrong {
        scenario: String,
        seed: u64,
        algorithm: String,
        why: String,
    },
    #[error("cannot build {scenario} (seed {seed}): {message}")]
    Build {
        scenario: String,
        seed: u64,
        message: String,
    },
    #[error("{0}")]
    Config(String),
    #[error("{0}")]
    Output(String),
}

/// Progress reports for the caller's bar.
#[derive(Clone, Copy, Debug)]
pub enum Progress {
    /// A batch of `runs` runs begins.
    Begin { what: &'static str, runs: usize },
    /// One run finished.
    Run,
}

pub type OnProgress<'a> = &'a (dyn Fn(Progress) + Sync);

/// Ignores progress.
pub fn quiet(_: Progress) {}

/// An experiment's result: its rows and the files that show it.
#[derive(Clone, Debug)]
pub struct Report {
    pub which: Which,
    pub rows: Vec<Row>,
    pub files: Vec<Output>,
    /// Things a reader must know (caps, deviations).
    pub notes: Vec<String>,
}

/// Runs one experiment. `table1` runs Figure 4a and 4b itself (without
/// writing their files); use [`run_all`] to share them.
pub fn run(which: Which, cfg: &Config, progress: OnProgress) -> Result<Report, Error> {
    cfg.validate_for(&[which]).map_err(Error::Config)?;
    match which {
        Which::Fig4a => fig4::run(cfg, false, progress)?.report(cfg),
        Which::Fig4b => fig4::run(cfg, true, progress)?.report(cfg),
        Which::Fig5 => fig5::run(cfg, progress)?.report(cfg),
        Which::Table1 => {
            let a = fig4::run(cfg, false, progress)?;
            let b = fig4::run(cfg, true, progress)?;
            Table1::from_fig4(&a, &b).report(cfg)
        }
        Which::Compare => compare::run(cfg, progress)?.report(cfg),
        Which::Scaling => scaling::run(cfg, progress)?.report(cfg),
    }
}

/// Runs every experiment, Table I from the Figure 4 runs; calls `done`
/// after each with its report (for timing and writing as it goes).
pub fn run_all(
    cfg: &Config,
    progress: OnProgress,
    done: &mut dyn FnMut(&Report) -> Result<(), Error>,
) -> Result<Vec<Report>, Error> {
    cfg.validate_for(&Which::ALL).map_err(Error::Config)?;
    let a = fig4::run(cfg, false, progress)?;
    let ra = a.report(cfg)?;
    done(&ra)?;
    let b = fig4::run(cfg, true, progress)?;
    let rb = b.report(cfg)?;
    done(&rb)?;
    let r5 = fig5::run(cfg, progress)?.report(cfg)?;
    done(&r5)?;
    let rt = Table1::from_fig4(&a, &b).report(cfg)?;
    done(&rt)?;
    let rc = compare::run(cfg, progress)?.report(cfg)?;
    done(&rc)?;
    Ok(vec![ra, rb, r5, rt, rc])
}
