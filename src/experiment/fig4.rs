//! Figure 4: cost against lattice size, (a) full k × k lattices, (b) with
//! holes, `graphs` lattices per size (mean and standard error).

use super::exec::{Job, Lattice, build_all, choose, execute};
use super::plot::{Chart, Legend, Point, Series};
use super::record::{Row, write_csv};
use super::stats::mean_se;
use super::{Config, Error, OnProgress, Output, Progress, Report, Which};

/// The strings of Figure 4, in the paper's order (most expensive first).
pub const FIG4_ALGORITHMS: [&str; 5] = [
    "fixed-epsilon",
    "movable-epsilon",
    "circumference",
    "knots-door",
    "knots-vertex",
];

/// The pebble baselines beyond the paper (issue 7), run as extra series
/// after every paper run, so the paper's rows keep their order and bytes.
/// A `fixed-marker` run that stops because its pebble cannot tell doors
/// apart (`Halt::Cannot`) is kept as a row with `correct` false, left out
/// of the means and counted in the notes; a wrong map still fails.
pub const PEBBLES: [&str; 2] = ["marker", "fixed-marker"];

/// One size of one algorithm's series.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Level {
    pub k: usize,
    pub runs: usize,
    pub n: f64,
    pub m: f64,
    pub mean: f64,
    pub se: f64,
}

/// The runs of Figure 4a (`holed` false) or 4b.
#[derive(Clone, Debug)]
pub struct Fig4 {
    pub holed: bool,
    pub algorithms: Vec<&'static str>,
    /// The pebble series (those `--algorithms` names, when it is given).
    pub pebbles: Vec<&'static str>,
    /// A robot program's series (`--robot`), last.
    pub robots: Vec<&'static str>,
    pub rows: Vec<Row>,
}

pub fn run(cfg: &Config, holed: bool, progress: OnProgress) -> Result<Fig4, Error> {
    let which = if holed { "fig4b" } else { "fig4a" };
    let algorithms: Vec<&'static str> = FIG4_ALGORITHMS
        .iter()
        .copied()
        .filter(|a| {
            cfg.algorithms
                .as_ref()
                .is_none_or(|list| list.iter().any(|n| n == a))
        })
        .collect();
    let choices = algorithms
        .iter()
        .map(|&a| choose(which, a, None))
        .collect::<Result<Vec<_>, _>>()?;
    let mut lattices = Vec::new();
    for &k in &cfg.sizes {
        if holed {
            for i in 0..cfg.graphs {
                lattices.push(Lattice::square(
                    k,
                    cfg.holes,
                    cfg.seed.wrapping_add(i as u64),
                ));
            }
        } else {
            lattices.push(Lattice::square(k, 0.0, 0));
        }
    }
    let worlds = build_all(&lattices)?;
    let mut jobs = Vec::new();
    for (w, lat) in lattices.iter().enumerate() {
        for (a, choice) in algorithms.iter().zip(&choices) {
            if *a == "fixed-epsilon" && lat.rows > cfg.fixed_max_k {
                continue;
            }
            jobs.push(Job {
                world: w,
                algorithm: a,
                length: None,
                choice: *choice,
                may_stop: false,
            });
        }
    }
    let pebbles: Vec<&'static str> = PEBBLES
        .iter()
        .copied()
        .filter(|a| {
            cfg.algorithms
                .as_ref()
                .is_none_or(|list| list.iter().any(|n| n == a))
        })
        .collect();
    for &a in &pebbles {
        let choice = choose(which, a, None)?;
        for w in 0..lattices.len() {
            jobs.push(Job {
                world: w,
                algorithm: a,
                length: None,
                choice,
                may_stop: true,
            });
        }
    }
    // A robot may give up (kept as an incorrect row, as a pebble's stop);
    // a wrong map or a fault fails the experiment, naming the world.
    let robots: Vec<&'static str> = cfg.robot.iter().map(|r| r.name).collect();
    if let Some(r) = &cfg.robot {
        for w in 0..lattices.len() {
            jobs.push(Job {
                world: w,
                algorithm: r.name,
                length: r.choice.params.length,
                choice: r.choice,
                may_stop: true,
            });
        }
    }
    progress(Progress::Begin {
        what: which,
        runs: jobs.len(),
    });
    let rows = execute(&worlds, &jobs, cfg, progress)?;
    Ok(Fig4 {
        holed,
        algorithms,
        pebbles,
        robots,
        rows,
    })
}

/// Mean cost (with its standard error), n and m per size k of `runs`,
/// sizes ascending.
pub fn levels(runs: &[&Row]) -> Vec<Level> {
    let mut sizes: Vec<usize> = runs.iter().map(|r| r.rows).collect();
    sizes.sort_unstable();
    sizes.dedup();
    sizes
        .into_iter()
        .map(|k| {
            let at: Vec<&Row> = runs.iter().copied().filter(|r| r.rows == k).collect();
            let costs: Vec<f64> = at.iter().map(|r| r.total() as f64).collect();
            let (mean, se) = mean_se(&costs);
            let avg = |f: fn(&Row) -> usize| {
                at.iter().map(|r| f(r) as f64).sum::<f64>() / at.len() as f64
            };
            Level {
                k,
                runs: at.len(),
                n: avg(|r| r.n),
                m: avg(|r| r.m),
                mean,
                se,
            }
        })
        .collect()
}

impl Fig4 {
    pub fn which(&self) -> Which {
        if self.holed {
            Which::Fig4b
        } else {
            Which::Fig4a
        }
    }

    /// Mean cost per size for `algorithm` over its finished runs, sizes
    /// ascending.
    pub fn series(&self, algorithm: &str) -> Vec<Level> {
        let runs: Vec<&Row> = self
            .rows
            .iter()
            .filter(|r| r.algorithm == algorithm && r.correct)
            .collect();
        levels(&runs)
    }

    /// The paper's series, then the pebbles.
    fn all_series(&self) -> Vec<&'static str> {
        self.algorithms
            .iter()
            .chain(&self.pebbles)
            .chain(&self.robots)
            .copied()
            .collect()
    }

    /// Runs of `algorithm` that stopped unable to finish.
    pub fn stopped(&self, algorithm: &str) -> usize {
        self.rows
            .iter()
            .filter(|r| r.algorithm == algorithm && !r.correct)
            .count()
    }

    pub fn chart(&self) -> Chart {
        let series = self
            .all_series()
            .iter()
            .map(|a| {
                let pebble = PEBBLES.iter().position(|b| b == a);
                let robot = self.robots.contains(a);
                let color = match pebble {
                    Some(i) => FIG4_ALGORITHMS.len() + i,
                    None if robot => FIG4_ALGORITHMS.len() + PEBBLES.len(),
                    None => FIG4_ALGORITHMS.iter().position(|b| b == a).unwrap_or(0),
                };
                let points = self
                    .series(a)
                    .iter()
                    .map(|l| Point {
                        x: l.k as f64,
                        y: l.mean,
                        se: l.se,
                    })
                    .collect();
                let mut s = Series::solid(*a, color, points);
                // Pebbles are baselines beyond the paper: dashed, so the
                // paper's strings stand out.
                s.dashed = pebble.is_some();
                s
            })
            .collect();
        Chart {
            title: if self.holed {
                "Figure 4b: lattices with holes (mean ± standard error)".into()
            } else {
                "Figure 4a: homogeneous lattices".into()
            },
            x_label: "lattice side k (k × k vertices)".into(),
            y_label: if self.holed {
                "mean edge crossings (log scale)".into()
            } else {
                "edge crossings (log scale)".into()
            },
            log_x: false,
            log_y: true,
            series,
            hlines: Vec::new(),
            vlines: Vec::new(),
            legend: Legend::UpperLeft,
            headroom: 1.5,
        }
    }

    pub fn notes(&self, cfg: &Config) -> Vec<String> {
        let mut notes: Vec<String> = Vec::new();
        if self.algorithms.contains(&"fixed-epsilon")
            && cfg.sizes.iter().any(|&k| k > cfg.fixed_max_k)
        {
            notes.push(format!(
                "fixed-epsilon runs only up to k = {} (--fixed-max-k), as its cost grows as m²n",
                cfg.fixed_max_k
            ));
        }
        for &p in &self.pebbles {
            let stopped = self.stopped(p);
            if stopped > 0 {
                let runs = self.rows.iter().filter(|r| r.algorithm == p).count();
                notes.push(format!(
                    "{p}: {stopped} of {runs} runs stopped because the pebble cannot tell \
                     doors apart; they are left out of its means (correct = false in the CSV)"
                ));
            }
        }
        for &r in &self.robots {
            let stopped = self.stopped(r);
            let runs = self.rows.iter().filter(|x| x.algorithm == r).count();
            if stopped > 0 {
                notes.push(format!(
                    "{r} (a robot program): {stopped} of {runs} runs gave up; they are left out \
                     of its means (correct = false in the CSV)"
                ));
            }
        }
        notes
    }

    fn markdown(&self, cfg: &Config) -> String {
        let mut md = String::new();
        let title = if self.holed {
            format!(
                "# Figure 4b: k × k lattices with {} % holes\n\n",
                cfg.holes * 100.0
            )
        } else {
            "# Figure 4a: homogeneous k × k lattices\n\n".to_string()
        };
        md.push_str(&title);
        if self.holed {
            md.push_str(&format!(
                "Edge crossings (total cost), mean ± standard error over {} graphs per size; \
                 graph i has holes seed {} + i. n and m are means. One graph again: \
                 `clew scenario gen lattice K K --holes {} --seed S`.\n\n",
                cfg.graphs, cfg.seed, cfg.holes
            ));
        } else {
            md.push_str("Edge crossings (total cost), one run per size.\n\n");
        }
        for note in self.notes(cfg) {
            md.push_str(&format!("> {note}\n\n"));
        }
        md.push_str("| k | n | m |");
        for a in self.all_series() {
            md.push_str(&format!(" {a} |"));
        }
        md.push_str("\n|---:|---:|---:|");
        for _ in self.all_series() {
            md.push_str("---:|");
        }
        md.push('\n');
        let all: Vec<Vec<Level>> = self.all_series().iter().map(|a| self.series(a)).collect();
        for &k in &cfg.sizes {
            let Some(any) = all.iter().flatten().find(|l| l.k == k) else {
                continue;
            };
            if self.holed {
                md.push_str(&format!("| {k} | {:.1} | {:.1} |", any.n, any.m));
            } else {
                md.push_str(&format!(
                    "| {k} | {} | {} |",
                    fmt_count(any.n),
                    fmt_count(any.m)
                ));
            }
            for levels in &all {
                match levels.iter().find(|l| l.k == k) {
                    Some(l) if self.holed => {
                        md.push_str(&format!(" {:.1} ± {:.1} |", l.mean, l.se))
                    }
                    Some(l) => md.push_str(&format!(" {} |", fmt_count(l.mean))),
                    None => md.push_str(" — |"),
                }
            }
            md.push('\n');
        }
        md.push_str(&format!("\nSweep: {}.\n", cfg.describe()));
        md
    }

    pub fn report(&self, cfg: &Config) -> Result<Report, Error> {
        let which = self.which();
        let svg = self.chart().svg().map_err(Error::Output)?;
        Ok(Report {
            which,
            files: vec![
                Output {
                    name: format!("{}.csv", which.name()),
                    bytes: write_csv(&self.rows).into_bytes(),
                },
                Output {
                    name: format!("{}.svg", which.name()),
                    bytes: svg.into_bytes(),
                },
                Output {
                    name: format!("{}.md", which.name()),
                    bytes: self.markdown(cfg).into_bytes(),
                },
            ],
            rows: self.rows.clone(),
            notes: self.notes(cfg),
        })
    }
}

/// A count for a table: integers as integers, means to one decimal.
pub fn fmt_count(x: f64) -> String {
    if x.fract() == 0.0 {
        format!("{x:.0}")
    } else {
        format!("{x:.1}")
    }
}
