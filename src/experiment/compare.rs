//! Beyond the paper (issue 7): each of the paper's algorithms beside its
//! improved twin, on the Figure 4a, 4b and 5 worlds, with the ratio of
//! crossings (improved total / paper total) per world.

use super::exec::{Job, Lattice, build_all, choose, execute, execute_everywhere};
use super::fig5::auto_lengths;
use super::plot::{Chart, Legend, Point, Series};
use super::record::Row;
use super::stats::mean_se;
use super::{Config, Error, OnProgress, Output, Progress, Report, Which};

/// The Figure 4 pairs: (paper, improved). `movable-epsilon` against
/// `fixed-epsilon*` asks whether a smarter robot beats a stronger string.
pub const FIG4_PAIRS: [(&str, &str); 5] = [
    ("fixed-epsilon", "fixed-epsilon+"),
    ("fixed-epsilon", "fixed-epsilon*"),
    ("movable-epsilon", "movable-epsilon+"),
    ("movable-epsilon", "fixed-epsilon*"),
    ("circumference", "circumference+"),
];

/// The Figure 5 pairs, at every Figure 5 string length.
pub const FIG5_PAIRS: [(&str, &str); 2] = [("bounded", "bounded+"), ("bounded", "bounded-unknown")];

/// One world and pair.
#[derive(Clone, Debug, PartialEq)]
pub struct Pairing {
    /// fig4a, fig4b or fig5.
    pub series: &'static str,
    pub paper: &'static str,
    pub improved: &'static str,
    pub paper_row: Row,
    pub improved_row: Row,
}

impl Pairing {
    pub fn ratio(&self) -> f64 {
        self.improved_row.total() as f64 / self.paper_row.total().max(1) as f64
    }
}

#[derive(Clone, Debug)]
pub struct Compare {
    pub runs: Vec<Row>,
    pub pairs: Vec<Pairing>,
}

/// Every distinct algorithm of `pairs`, in first-seen order.
fn names(pairs: &[(&'static str, &'static str)]) -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Vec::new();
    for &(a, b) in pairs {
        for n in [a, b] {
            if !out.contains(&n) {
                out.push(n);
            }
        }
    }
    out
}

/// The row of `algorithm` (at `length`) on the same world as `like`.
fn find<'a>(rows: &'a [Row], like: &Row, algorithm: &str, length: Option<u32>) -> Option<&'a Row> {
    rows.iter().find(|r| {
        r.algorithm == algorithm
            && r.length == length
            && (r.rows, r.cols, r.seed) == (like.rows, like.cols, like.seed)
            && r.holes == like.holes
    })
}

fn fig4_runs(
    cfg: &Config,
    series: &'static str,
    lattices: Vec<Lattice>,
    progress: OnProgress,
) -> Result<(Vec<Row>, Vec<Pairing>), Error> {
    let algorithms = names(&FIG4_PAIRS);
    let choices = algorithms
        .iter()
        .map(|&a| choose("compare", a, None))
        .collect::<Result<Vec<_>, _>>()?;
    let worlds = build_all(&lattices)?;
    let mut jobs = Vec::new();
    for (w, lat) in lattices.iter().enumerate() {
        for (a, choice) in algorithms.iter().zip(&choices) {
            // The same cap as Figure 4: fixed-epsilon and its + twin grow as m²n.
            if a.starts_with("fixed-epsilon")
                && *a != "fixed-epsilon*"
                && lat.rows > cfg.fixed_max_k
            {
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
    progress(Progress::Begin {
        what: series,
        runs: jobs.len(),
    });
    let rows = execute(&worlds, &jobs, cfg, progress)?;
    let mut pairs = Vec::new();
    for &(paper, improved) in &FIG4_PAIRS {
        for p in rows.iter().filter(|r| r.algorithm == paper) {
            if let Some(i) = find(&rows, p, improved, None) {
                pairs.push(Pairing {
                    series,
                    paper,
                    improved,
                    paper_row: p.clone(),
                    improved_row: i.clone(),
                });
            }
        }
    }
    Ok((rows, pairs))
}

pub fn run(cfg: &Config, progress: OnProgress) -> Result<Compare, Error> {
    let full = cfg
        .sizes
        .iter()
        .map(|&k| Lattice::square(k, 0.0, 0))
        .collect();
    let (mut runs, mut pairs) = fig4_runs(cfg, "fig4a", full, progress)?;
    let mut holed = Vec::new();
    for &k in &cfg.sizes {
        for i in 0..cfg.graphs {
            holed.push(Lattice::square(
                k,
                cfg.holes,
                cfg.seed.wrapping_add(i as u64),
            ));
        }
    }
    let (r, p) = fig4_runs(cfg, "fig4b", holed, progress)?;
    runs.extend(r);
    pairs.extend(p);

    // Figure 5's worlds and lengths (from circumference's deepest string).
    let lattices: Vec<Lattice> = (0..cfg.graphs)
        .map(|i| Lattice::square(cfg.fig5_size, cfg.holes, cfg.seed.wrapping_add(i as u64)))
        .collect();
    let worlds = build_all(&lattices)?;
    let circ = choose("compare", "circumference", None)?;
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
        what: "compare fig5 (circumference)",
        runs: jobs.len(),
    });
    let deepest = execute_everywhere(&worlds, &jobs, cfg, progress)?
        .iter()
        .map(|r| r.max_laid)
        .max()
        .unwrap_or(1);
    let lengths = match &cfg.lengths {
        Some(ls) => {
            let mut ls = ls.clone();
            ls.sort_unstable();
            ls.dedup();
            ls
        }
        None => auto_lengths(deepest.min(u32::MAX as u64) as u32),
    };
    let algorithms = names(&FIG5_PAIRS);
    let mut jobs = Vec::new();
    for w in 0..worlds.len() {
        for &l in &lengths {
            for &a in &algorithms {
                jobs.push(Job {
                    world: w,
                    algorithm: a,
                    length: Some(l),
                    choice: choose("compare", a, Some(l))?,
                    may_stop: false,
                });
            }
        }
    }
    progress(Progress::Begin {
        what: "compare fig5",
        runs: jobs.len(),
    });
    let rows = execute(&worlds, &jobs, cfg, progress)?;
    for &(paper, improved) in &FIG5_PAIRS {
        for p in rows.iter().filter(|r| r.algorithm == paper) {
            if let Some(i) = find(&rows, p, improved, p.length) {
                pairs.push(Pairing {
                    series: "fig5",
                    paper,
                    improved,
                    paper_row: p.clone(),
                    improved_row: i.clone(),
                });
            }
        }
    }
    runs.extend(rows);
    Ok(Compare { runs, pairs })
}

/// One series and pair, summed.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    pub series: &'static str,
    pub paper: &'static str,
    pub improved: &'static str,
    pub worlds: usize,
    pub paper_total: u64,
    pub improved_total: u64,
    pub mean_ratio: f64,
}

impl Compare {
    /// Per series and pair, in run order.
    pub fn summaries(&self) -> Vec<Summary> {
        let mut out: Vec<Summary> = Vec::new();
        for p in &self.pairs {
            let at = match out
                .iter()
                .position(|s| (s.series, s.paper, s.improved) == (p.series, p.paper, p.improved))
            {
                Some(at) => at,
                None => {
                    out.push(Summary {
                        series: p.series,
                        paper: p.paper,
                        improved: p.improved,
                        worlds: 0,
                        paper_total: 0,
                        improved_total: 0,
                        mean_ratio: 0.0,
                    });
                    out.len() - 1
                }
            };
            let s = &mut out[at];
            s.worlds += 1;
            s.paper_total += p.paper_row.total();
            s.improved_total += p.improved_row.total();
            s.mean_ratio += p.ratio();
        }
        for s in &mut out {
            s.mean_ratio /= s.worlds.max(1) as f64;
        }
        out
    }

    fn csv(&self) -> String {
        let mut s = String::from(
            "series,scenario,rows,cols,holes,seed,length,n,m,paper,improved,paper_total,improved_total,ratio,paper_correct,improved_correct\n",
        );
        for p in &self.pairs {
            let r = &p.paper_row;
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{:.4},{},{}\n",
                p.series,
                r.scenario,
                r.rows,
                r.cols,
                r.holes,
                r.seed,
                r.length.map_or(String::new(), |l| l.to_string()),
                r.n,
                r.m,
                p.paper,
                p.improved,
                r.total(),
                p.improved_row.total(),
                p.ratio(),
                r.correct,
                p.improved_row.correct
            ));
        }
        s
    }

    fn markdown(&self, cfg: &Config) -> String {
        let mut md = String::from(
            "# Beyond the paper: each algorithm beside its improved twin\n\n\
             Edge crossings on the Figure 4a worlds (full k × k), the Figure 4b worlds \
             (same holes and seeds) and the Figure 5 worlds (every Figure 5 string length). \
             Ratio = improved total / paper total on one world; the mean is over the worlds \
             of the series, the last column is the ratio of the summed totals. Every run is \
             checked correct against its world.\n\n\
             | series | paper | improved | worlds | paper total | improved total | mean ratio | ratio of totals |\n\
             |---|---|---|---:|---:|---:|---:|---:|\n",
        );
        for s in self.summaries() {
            md.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {:.3} | {:.3} |\n",
                s.series,
                s.paper,
                s.improved,
                s.worlds,
                s.paper_total,
                s.improved_total,
                s.mean_ratio,
                s.improved_total as f64 / s.paper_total.max(1) as f64
            ));
        }
        md.push_str(&format!(
            "\nfixed-epsilon and fixed-epsilon+ run only up to k = {} (--fixed-max-k).\n\nSweep: {}.\n",
            cfg.fixed_max_k,
            cfg.describe()
        ));
        md
    }

    /// Figure 4b's ratio per lattice side, mean ± standard error over the
    /// graphs, one series per pair.
    pub fn chart(&self) -> Chart {
        let series = FIG4_PAIRS
            .iter()
            .enumerate()
            .map(|(color, &(paper, improved))| {
                let mine: Vec<&Pairing> = self
                    .pairs
                    .iter()
                    .filter(|p| (p.series, p.paper, p.improved) == ("fig4b", paper, improved))
                    .collect();
                let mut sizes: Vec<usize> = mine.iter().map(|p| p.paper_row.rows).collect();
                sizes.dedup();
                let points = sizes
                    .into_iter()
                    .map(|k| {
                        let ratios: Vec<f64> = mine
                            .iter()
                            .filter(|p| p.paper_row.rows == k)
                            .map(|p| p.ratio())
                            .collect();
                        let (y, se) = mean_se(&ratios);
                        Point { x: k as f64, y, se }
                    })
                    .collect();
                Series::solid(format!("{improved} / {paper}"), color, points)
            })
            .collect();
        Chart {
            title: "Improved twin / paper algorithm, lattices with holes (mean ± s.e.)".into(),
            x_label: "lattice side k (k × k vertices)".into(),
            y_label: "ratio of edge crossings".into(),
            log_x: false,
            log_y: false,
            series,
            hlines: vec![("equal cost".into(), 1.0)],
            vlines: Vec::new(),
            legend: Legend::UpperLeft,
            headroom: 1.5,
        }
    }

    pub fn report(&self, cfg: &Config) -> Result<Report, Error> {
        let svg = self.chart().svg().map_err(Error::Output)?;
        Ok(Report {
            which: Which::Compare,
            files: vec![
                Output {
                    name: "compare.csv".into(),
                    bytes: self.csv().into_bytes(),
                },
                Output {
                    name: "compare.svg".into(),
                    bytes: svg.into_bytes(),
                },
                Output {
                    name: "compare.md".into(),
                    bytes: self.markdown(cfg).into_bytes(),
                },
            ],
            rows: self.runs.clone(),
            notes: Vec::new(),
        })
    }
}
