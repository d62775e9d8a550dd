//! Figure 5: `bounded` with growing string length l on lattices with holes,
//! against `circumference` on the same graphs.
//!
//! MODEL.md §5: with l at least the deepest string `circumference` ever lays
//! on a graph, `bounded` costs exactly what `circumference` costs there. So
//! the plateau of the mean curve starts at the largest such depth over the
//! graphs; this experiment measures that depth on each graph (the most
//! segments out at once in its `circumference` run), chooses lengths up to
//! past it, and checks the claim.

use super::exec::{Job, Lattice, build_all, choose, execute, execute_everywhere};
use super::fig4::fmt_count;
use super::plot::{Chart, Legend, Point, Series};
use super::record::{Row, write_csv};
use super::stats::mean_se;
use super::{Config, Error, OnProgress, Output, Progress, Report, Which};

/// Within this fraction of the `circumference` mean counts as "on the
/// plateau" for the tolerant definition.
pub const TOLERANCE: f64 = 0.005;

#[derive(Clone, Debug)]
pub struct Fig5 {
    /// One `circumference` run per graph, in graph order.
    pub circumference: Vec<Row>,
    /// `bounded` runs, graph-major then length.
    pub bounded: Vec<Row>,
    pub lengths: Vec<u32>,
    /// A robot program's runs at every length (`--robot` with an oracle
    /// that takes one), graph-major then length; empty without one.
    pub robot: Vec<Row>,
}

/// One string length's point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Level {
    pub length: u32,
    pub mean: f64,
    pub se: f64,
    /// Graphs on which `bounded` cost exactly what `circumference` cost.
    pub equal: usize,
}

pub fn run(cfg: &Config, progress: OnProgress) -> Result<Fig5, Error> {
    let circ = choose("fig5", "circumference", None)?;
    choose("fig5", "bounded", Some(1))?;
    let lattices: Vec<Lattice> = (0..cfg.graphs)
        .map(|i| Lattice::square(cfg.fig5_size, cfg.holes, cfg.seed.wrapping_add(i as u64)))
        .collect();
    let worlds = build_all(&lattices)?;
    let jobs: Vec<Job> = (0..worlds.len())
        .map(|w| Job {
            world: w,
            algorithm: "circumference",
            length: None,
            choice: circ,
            may_stop: false,
        })
        .collect();
    progress(Progress::Begin {
        what: "fig5 (circumference)",
        runs: jobs.len(),
    });
    let circumference = execute_everywhere(&worlds, &jobs, cfg, progress)?;
    let deepest = circumference.iter().map(|r| r.max_laid).max().unwrap_or(1);
    let lengths = match &cfg.lengths {
        Some(ls) => {
            let mut ls = ls.clone();
            ls.sort_unstable();
            ls.dedup();
            ls
        }
        None => auto_lengths(deepest.min(u32::MAX as u64) as u32),
    };
    let mut jobs = Vec::new();
    for w in 0..worlds.len() {
        for &l in &lengths {
            jobs.push(Job {
                world: w,
                algorithm: "bounded",
                length: Some(l),
                choice: choose("fig5", "bounded", Some(l))?,
                may_stop: false,
            });
        }
    }
    progress(Progress::Begin {
        what: "fig5 (bounded)",
        runs: jobs.len(),
    });
    let bounded = execute(&worlds, &jobs, cfg, progress)?;
    // A robot carrying a string of l edges, at every l of the sweep; a
    // give-up is kept as an incorrect row and left out of its means.
    let mut jobs = Vec::new();
    if let Some(r) = cfg
        .robot
        .as_ref()
        .filter(|r| r.choice.algorithm.takes_length)
    {
        for w in 0..worlds.len() {
            for &l in &lengths {
                let mut choice = r.choice;
                choice.params.length = Some(l);
                jobs.push(Job {
                    world: w,
                    algorithm: r.name,
                    length: Some(l),
                    choice,
                    may_stop: true,
                });
            }
        }
        progress(Progress::Begin {
            what: "fig5 (robot)",
            runs: jobs.len(),
        });
    }
    let robot = execute(&worlds, &jobs, cfg, progress)?;
    Ok(Fig5 {
        circumference,
        bounded,
        lengths,
        robot,
    })
}

/// Every l from 1 to 10, then about 16 geometric steps up to `deepest`, then
/// `deepest` - 1, `deepest` and two lengths past it.
pub fn auto_lengths(deepest: u32) -> Vec<u32> {
    let top = deepest.max(1);
    let mut v: Vec<u32> = (1..=top.min(10)).collect();
    if top > 10 {
        let ratio = (top as f64 / 10.0).powf(1.0 / 16.0);
        let mut x = 10.0 * ratio;
        while x < top as f64 {
            v.push(x.round() as u32);
            x *= ratio;
        }
    }
    v.extend([top.saturating_sub(1).max(1), top]);
    v.push(top + (top / 10).max(1));
    v.push(top + (top / 4).max(2));
    v.sort_unstable();
    v.dedup();
    v
}

impl Fig5 {
    /// Most segments `circumference` laid at once, per graph.
    pub fn deepest(&self) -> Vec<u64> {
        self.circumference.iter().map(|r| r.max_laid).collect()
    }

    pub fn circumference_mean(&self) -> (f64, f64) {
        let c: Vec<f64> = self
            .circumference
            .iter()
            .map(|r| r.total() as f64)
            .collect();
        mean_se(&c)
    }

    fn bounded_at(&self, graph: usize, l: u32) -> Option<&Row> {
        let seed = self.circumference[graph].seed;
        self.bounded
            .iter()
            .find(|r| r.seed == seed && r.length == Some(l))
    }

    pub fn levels(&self) -> Vec<Level> {
        self.lengths
            .iter()
            .map(|&l| {
                let mut costs = Vec::new();
                let mut equal = 0;
                for (g, c) in self.circumference.iter().enumerate() {
                    if let Some(r) = self.bounded_at(g, l) {
                        costs.push(r.total() as f64);
                        equal += usize::from(r.total() == c.total());
                    }
                }
                let (mean, se) = mean_se(&costs);
                Level {
                    length: l,
                    mean,
                    se,
                    equal,
                }
            })
            .collect()
    }

    /// The smallest measured l from which every graph costs exactly its
    /// `circumference` cost, at that l and every larger measured one.
    pub fn plateau_exact(&self) -> Option<u32> {
        let graphs = self.circumference.len();
        let levels = self.levels();
        let mut start = None;
        for lv in levels.iter().rev() {
            if lv.equal == graphs {
                start = Some(lv.length);
            } else {
                break;
            }
        }
        start
    }

    /// The smallest measured l from which the mean stays within
    /// [`TOLERANCE`] of the `circumference` mean.
    pub fn plateau_within(&self) -> Option<u32> {
        let (c, _) = self.circumference_mean();
        let mut start = None;
        for lv in self.levels().iter().rev() {
            if (lv.mean - c).abs() <= TOLERANCE * c {
                start = Some(lv.length);
            } else {
                break;
            }
        }
        start
    }

    /// (graph seed, l) where l is at least the graph's deepest
    /// `circumference` string and yet `bounded` costs something else:
    /// counterexamples to MODEL.md §5's claim.
    pub fn violations(&self) -> Vec<(u64, u32, u64, u64)> {
        let mut out = Vec::new();
        for (g, c) in self.circumference.iter().enumerate() {
            for &l in &self.lengths {
                if (l as u64) < c.max_laid {
                    continue;
                }
                if let Some(r) = self.bounded_at(g, l)
                    && r.total() != c.total()
                {
                    out.push((c.seed, l, r.total(), c.total()));
                }
            }
        }
        out
    }

    pub fn rows(&self) -> Vec<Row> {
        let mut rows = self.circumference.clone();
        rows.extend(self.bounded.iter().cloned());
        rows.extend(self.robot.iter().cloned());
        rows
    }

    /// The robot series' name, if there is one.
    fn robot_name(&self) -> Option<&str> {
        self.robot.first().map(|r| r.algorithm.as_str())
    }

    /// The robot's mean and standard error at each length, over the runs
    /// that finished, and how many gave up.
    fn robot_levels(&self) -> Vec<(u32, f64, f64, usize)> {
        self.lengths
            .iter()
            .map(|&l| {
                let at: Vec<&Row> = self.robot.iter().filter(|r| r.length == Some(l)).collect();
                let costs: Vec<f64> = at
                    .iter()
                    .filter(|r| r.correct)
                    .map(|r| r.total() as f64)
                    .collect();
                let (mean, se) = mean_se(&costs);
                (l, mean, se, at.len() - costs.len())
            })
            .collect()
    }

    pub fn notes(&self) -> Vec<String> {
        let mut notes: Vec<String> = Vec::new();
        if let Some(name) = self.robot_name() {
            let stopped = self.robot.iter().filter(|r| !r.correct).count();
            if stopped > 0 {
                notes.push(format!(
                    "{name} (a robot program): {stopped} of {} runs gave up; they are left out \
                     of its means",
                    self.robot.len()
                ));
            }
        }
        let deepest = self.deepest().into_iter().max().unwrap_or(0);
        match self.plateau_exact() {
            Some(l) => notes.push(format!(
                "plateau: from l = {l} every graph costs exactly its circumference cost \
                 (the deepest string circumference laid on any graph is {deepest})"
            )),
            None => notes.push(format!(
                "no plateau within the measured lengths (up to {}); the deepest circumference \
                 string is {deepest}",
                self.lengths.last().copied().unwrap_or(0)
            )),
        }
        let v = self.violations();
        if let Some(&(seed, l, b, c)) = v.first() {
            notes.push(format!(
                "MODEL.md §5 says bounded with l >= the deepest stack costs what circumference \
                 costs, but {} (graph, l) pairs differ, e.g. seed {seed}, l = {l}: {b} against {c}",
                v.len()
            ));
        }
        notes
    }

    pub fn chart(&self) -> Chart {
        let (c, _) = self.circumference_mean();
        let mut vlines = Vec::new();
        if let Some(l) = self.plateau_exact() {
            vlines.push((format!("plateau starts: l = {l}"), l as f64));
        }
        Chart {
            title: "Figure 5: bounded string of length l (mean ± standard error)".into(),
            x_label: "string length l (edges)".into(),
            y_label: "mean edge crossings".into(),
            log_x: false,
            log_y: false,
            series: std::iter::once(Series::solid(
                "bounded",
                0,
                self.levels()
                    .iter()
                    .map(|lv| Point {
                        x: lv.length as f64,
                        y: lv.mean,
                        se: lv.se,
                    })
                    .collect(),
            ))
            .chain(self.robot_name().map(|name| {
                Series::solid(
                    format!("{name} (robot)"),
                    7,
                    self.robot_levels()
                        .iter()
                        .filter(|lv| lv.3 < self.circumference.len())
                        .map(|&(l, mean, se, _)| Point {
                            x: l as f64,
                            y: mean,
                            se,
                        })
                        .collect(),
                )
            }))
            .collect(),
            hlines: vec![(format!("circumference (mean {})", fmt_count(c.round())), c)],
            vlines,
            legend: Legend::UpperRight,
            headroom: 1.5,
        }
    }

    fn markdown(&self, cfg: &Config) -> String {
        let s = cfg.fig5_size;
        let (c, cse) = self.circumference_mean();
        let mut deepest = self.deepest();
        deepest.sort_unstable();
        let mut md = format!(
            "# Figure 5: bounded string on {s} × {s} lattices with {} % holes\n\n\
             Edge crossings, mean ± standard error over {} graphs (holes seeds {}..={}). \
             circumference on the same graphs: {:.1} ± {:.1}. One graph again: \
             `clew scenario gen lattice {s} {s} --holes {} --seed S`.\n\n",
            cfg.holes * 100.0,
            self.circumference.len(),
            cfg.seed,
            cfg.seed.wrapping_add(cfg.graphs as u64 - 1),
            c,
            cse,
            cfg.holes,
        );
        for note in self.notes() {
            md.push_str(&format!("> {note}\n\n"));
        }
        md.push_str(&format!(
            "Plateau, exactly: the smallest measured l from which every graph costs exactly its \
             circumference cost at every measured length: {}. Within {} %: the smallest measured \
             l from which the mean stays within {} % of the circumference mean: {}. Deepest \
             circumference string per graph: min {}, median {}, max {}.\n\n",
            self.plateau_exact()
                .map_or("none".to_string(), |l| l.to_string()),
            TOLERANCE * 100.0,
            TOLERANCE * 100.0,
            self.plateau_within()
                .map_or("none".to_string(), |l| l.to_string()),
            deepest.first().copied().unwrap_or(0),
            deepest.get(deepest.len() / 2).copied().unwrap_or(0),
            deepest.last().copied().unwrap_or(0),
        ));
        let robot = self
            .robot_name()
            .map(|name| (name.to_string(), self.robot_levels()));
        match &robot {
            None => md.push_str(
                "| l | mean | se | graphs equal to circumference |\n|---:|---:|---:|---:|\n",
            ),
            Some((name, _)) => md.push_str(&format!(
                "| l | mean | se | graphs equal to circumference | {name} mean | se | gave up |\n\
                 |---:|---:|---:|---:|---:|---:|---:|\n"
            )),
        }
        for (i, lv) in self.levels().iter().enumerate() {
            md.push_str(&format!(
                "| {} | {:.1} | {:.1} | {}/{} |",
                lv.length,
                lv.mean,
                lv.se,
                lv.equal,
                self.circumference.len()
            ));
            if let Some((_, levels)) = &robot {
                let (_, mean, se, gave_up) = levels[i];
                md.push_str(&format!(" {mean:.1} | {se:.1} | {gave_up} |"));
            }
            md.push('\n');
        }
        md
    }

    pub fn report(&self, cfg: &Config) -> Result<Report, Error> {
        let svg = self.chart().svg().map_err(Error::Output)?;
        let rows = self.rows();
        Ok(Report {
            which: Which::Fig5,
            files: vec![
                Output {
                    name: "fig5.csv".into(),
                    bytes: write_csv(&rows).into_bytes(),
                },
                Output {
                    name: "fig5.svg".into(),
                    bytes: svg.into_bytes(),
                },
                Output {
                    name: "fig5.md".into(),
                    bytes: self.markdown(cfg).into_bytes(),
                },
            ],
            rows,
            notes: self.notes(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::auto_lengths;

    #[test]
    fn lengths_reach_past_the_deepest_string() {
        let l = auto_lengths(240);
        assert_eq!(&l[..10], &(1..=10).collect::<Vec<_>>()[..]);
        assert!(l.contains(&239) && l.contains(&240));
        assert!(*l.last().unwrap() > 240);
        assert!(l.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(auto_lengths(1), vec![1, 2, 3]);
    }
}
