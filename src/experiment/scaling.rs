//! Past the paper's sizes: the Figure 4 lattices, full and with holes, to
//! k = 64 for every O(mn) and O(m) walk and those beyond the paper, and to
//! `--fixed-max-k` for the O(m²n) ones. Two questions Figure 4 leaves open:
//! do the fitted exponents of Table I approach the bounds as k grows, and
//! does fixed-epsilon* (cheaper than movable-epsilon at every k ≤ 20) cross
//! over, and where?
//!
//! The worlds are Figure 4's (graph i of size k has holes seed `seed + i`),
//! so at the paper's sizes a row here is the same run as in fig4a or fig4b.

use super::exec::{Job, Lattice, build_all, choose, execute};
use super::fig4::{Level, levels};
use super::plot::{Chart, Legend, Point, Series};
use super::record::{Row, write_csv};
use super::stats::loglog_slope;
use super::{Config, Error, OnProgress, Output, Progress, Report, Which};
use std::collections::BTreeMap;

/// One series: its algorithm, the exponent its bound predicts on lattices
/// (m ≈ 2n), and whether it is an O(m²n) walk that stops at
/// `--fixed-max-k`, and whether it is plotted (twelve curves in one chart
/// cannot be told apart; every series is in the CSV and the Markdown). The
/// paper's strings first, in Figure 4's order and colours.
pub struct Curve {
    pub algorithm: &'static str,
    pub expected: f64,
    pub capped: bool,
    pub plotted: bool,
}

const fn s(algorithm: &'static str, expected: f64, capped: bool, plotted: bool) -> Curve {
    Curve {
        algorithm,
        expected,
        capped,
        plotted,
    }
}

pub const SCALING_SERIES: [Curve; 12] = [
    s("fixed-epsilon", 3.0, true, true),
    s("movable-epsilon", 2.0, false, true),
    s("circumference", 2.0, false, true),
    s("knots-door", 1.0, false, true),
    s("knots-vertex", 1.0, false, true),
    s("fixed-epsilon*", 3.0, false, true),
    s("knots-greedy", 1.0, false, true),
    s("fixed-epsilon+", 3.0, true, false),
    s("movable-epsilon+", 2.0, false, false),
    s("circumference+", 2.0, false, false),
    s("marker", 2.0, false, false),
    s("fixed-marker", 3.0, true, false),
];

/// The pair whose crossover the experiment looks for.
pub const CROSSOVER: (&str, &str) = ("fixed-epsilon*", "movable-epsilon");

/// The paper's largest lattice side: exponents are fitted below and above it.
const PAPER_MAX_K: usize = 20;

/// The runs of the sweep, full lattices first, then those with holes.
#[derive(Clone, Debug)]
pub struct Scaling {
    pub rows: Vec<Row>,
}

pub fn run(cfg: &Config, progress: OnProgress) -> Result<Scaling, Error> {
    let series: Vec<&Curve> = SCALING_SERIES
        .iter()
        .filter(|s| {
            cfg.algorithms
                .as_ref()
                .is_none_or(|list| list.iter().any(|n| n == s.algorithm))
        })
        .collect();
    let choices = series
        .iter()
        .map(|s| choose("scaling", s.algorithm, None))
        .collect::<Result<Vec<_>, _>>()?;
    let mut lattices: Vec<Lattice> = cfg
        .sizes
        .iter()
        .map(|&k| Lattice::square(k, 0.0, 0))
        .collect();
    for &k in &cfg.sizes {
        for i in 0..cfg.graphs {
            lattices.push(Lattice::square(
                k,
                cfg.holes,
                cfg.seed.wrapping_add(i as u64),
            ));
        }
    }
    let worlds = build_all(&lattices)?;
    let mut jobs = Vec::new();
    for (w, lat) in lattices.iter().enumerate() {
        for (s, choice) in series.iter().zip(&choices) {
            if s.capped && lat.rows > cfg.fixed_max_k {
                continue;
            }
            jobs.push(Job {
                world: w,
                algorithm: s.algorithm,
                length: None,
                choice: *choice,
                // A pebble may be unable to tell doors apart (Figure 4).
                may_stop: crate::algo::named(s.algorithm).is_some_and(|a| a.pebble),
            });
        }
    }
    progress(Progress::Begin {
        what: "scaling",
        runs: jobs.len(),
    });
    Ok(Scaling {
        rows: execute(&worlds, &jobs, cfg, progress)?,
    })
}

/// Exponents of cost ≈ a·x^b, x = n, over sizes in a range of k.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exponents {
    /// 12 ≤ k ≤ 20: Table I's larger half.
    pub paper: Option<f64>,
    /// 20 < k ≤ 40.
    pub middle: Option<f64>,
    /// k > 40.
    pub top: Option<f64>,
    /// The larger half of this sweep's sizes (k ≥ their median).
    pub upper: Option<f64>,
    /// The same, in m.
    pub upper_m: Option<f64>,
    pub largest_k: usize,
    /// Mean cost over mean m at the largest size.
    pub per_m: f64,
}

impl Scaling {
    fn runs<'a>(&'a self, algorithm: &'a str, holed: bool) -> impl Iterator<Item = &'a Row> {
        self.rows
            .iter()
            .filter(move |r| r.algorithm == algorithm && (r.holes > 0.0) == holed && r.correct)
    }

    /// Per-size means of `algorithm`, sizes ascending.
    pub fn levels(&self, algorithm: &str, holed: bool) -> Vec<Level> {
        levels(&self.runs(algorithm, holed).collect::<Vec<_>>())
    }

    /// Least-squares exponents over every run in each range of sizes.
    pub fn exponents(&self, algorithm: &str, holed: bool) -> Option<Exponents> {
        let runs: Vec<&Row> = self.runs(algorithm, holed).collect();
        let mut sizes: Vec<usize> = runs.iter().map(|r| r.rows).collect();
        sizes.sort_unstable();
        sizes.dedup();
        let largest_k = *sizes.last()?;
        let median = sizes[sizes.len() / 2];
        let slope = |keep: &dyn Fn(usize) -> bool, by: fn(&Row) -> usize| {
            let pts: Vec<(f64, f64)> = runs
                .iter()
                .filter(|r| keep(r.rows))
                .map(|r| (by(r) as f64, r.total() as f64))
                .collect();
            loglog_slope(&pts)
        };
        let last: Vec<&&Row> = runs.iter().filter(|r| r.rows == largest_k).collect();
        let cost: f64 = last.iter().map(|r| r.total() as f64).sum();
        let m: f64 = last.iter().map(|r| r.m as f64).sum();
        Some(Exponents {
            paper: slope(&|k| (12..=PAPER_MAX_K).contains(&k), |r| r.n),
            middle: slope(&|k| k > PAPER_MAX_K && k <= 40, |r| r.n),
            top: slope(&|k| k > 40, |r| r.n),
            upper: slope(&|k| k >= median, |r| r.n),
            upper_m: slope(&|k| k >= median, |r| r.m),
            largest_k,
            per_m: cost / m,
        })
    }

    /// `a` over `b` per size: the ratio of their mean costs, and on how
    /// many of the worlds both finished `a` was the cheaper.
    pub fn ratios(&self, a: &str, b: &str, holed: bool) -> Vec<(usize, f64, usize, usize)> {
        let lb = self.levels(b, holed);
        // b's cost per world, so that pairing a run with its twin is a lookup.
        let of_b: BTreeMap<(usize, u64), u64> = self
            .runs(b, holed)
            .map(|r| ((r.rows, r.seed), r.total()))
            .collect();
        let mut pairs: BTreeMap<usize, (usize, usize)> = BTreeMap::new();
        for ra in self.runs(a, holed) {
            if let Some(&tb) = of_b.get(&(ra.rows, ra.seed)) {
                let (cheaper, both) = pairs.entry(ra.rows).or_default();
                *both += 1;
                *cheaper += usize::from(ra.total() < tb);
            }
        }
        self.levels(a, holed)
            .iter()
            .filter_map(|x| {
                let y = lb.iter().find(|y| y.k == x.k)?;
                let (cheaper, both) = pairs.get(&x.k).copied().unwrap_or_default();
                Some((x.k, x.mean / y.mean, cheaper, both))
            })
            .collect()
    }

    /// The smallest size from which the ratio stays at or above 1, if any.
    pub fn crossover(&self, holed: bool) -> Option<usize> {
        let r = self.ratios(CROSSOVER.0, CROSSOVER.1, holed);
        let from = r
            .iter()
            .rposition(|&(_, q, _, _)| q < 1.0)
            .map_or(0, |i| i + 1);
        r.get(from).map(|x| x.0)
    }

    fn present(&self) -> Vec<&'static Curve> {
        SCALING_SERIES
            .iter()
            .filter(|s| self.rows.iter().any(|r| r.algorithm == s.algorithm))
            .collect()
    }

    /// Mean cost per edge against k, log y, full lattices solid and those
    /// with holes dashed.
    pub fn chart(&self, cfg: &Config) -> Chart {
        let mut series = Vec::new();
        let plotted = self.present().into_iter().filter(|s| s.plotted);
        for (i, s) in plotted.enumerate() {
            for holed in [false, true] {
                let points = self
                    .levels(s.algorithm, holed)
                    .iter()
                    .map(|l| Point {
                        x: l.k as f64,
                        y: l.mean / l.m,
                        se: l.se / l.m,
                    })
                    .collect();
                let label = if holed {
                    String::new()
                } else {
                    s.algorithm.to_string()
                };
                let mut line = Series::solid(label, i, points);
                line.dashed = holed;
                series.push(line);
            }
        }
        Chart {
            title: format!(
                "Crossings per edge, past k = 20 (full solid, {} % holes dashed)",
                cfg.holes * 100.0
            ),
            x_label: "lattice side k (k × k vertices)".into(),
            y_label: "mean edge crossings per edge (log scale)".into(),
            log_x: false,
            log_y: true,
            series,
            hlines: Vec::new(),
            vlines: vec![(
                format!("k = {PAPER_MAX_K}, the paper's largest"),
                PAPER_MAX_K as f64,
            )],
            legend: Legend::UpperRight,
            // Above fixed-epsilon's last point, clear of the holed curves.
            headroom: 4.0,
        }
    }

    /// fixed-epsilon* over movable-epsilon per size.
    pub fn ratio_chart(&self, cfg: &Config) -> Chart {
        let series = [false, true]
            .into_iter()
            .map(|holed| {
                let points = self
                    .ratios(CROSSOVER.0, CROSSOVER.1, holed)
                    .iter()
                    .map(|&(k, q, _, _)| Point {
                        x: k as f64,
                        y: q,
                        se: 0.0,
                    })
                    .collect();
                let label = if holed {
                    format!("{} % holes (ratio of means)", cfg.holes * 100.0)
                } else {
                    "full lattices".to_string()
                };
                Series::solid(label, usize::from(holed), points)
            })
            .collect();
        Chart {
            title: format!(
                "{a} over {b}: cost ratio (below 1, {a} is the cheaper)",
                a = CROSSOVER.0,
                b = CROSSOVER.1
            ),
            x_label: "lattice side k (k × k vertices)".into(),
            y_label: "cost ratio".into(),
            log_x: false,
            log_y: false,
            series,
            hlines: vec![("equal cost".into(), 1.0)],
            vlines: vec![(format!("k = {PAPER_MAX_K}"), PAPER_MAX_K as f64)],
            legend: Legend::UpperLeft,
            headroom: 1.5,
        }
    }

    fn markdown(&self, cfg: &Config) -> String {
        let f2 = |x: Option<f64>| x.map_or("—".to_string(), |x| format!("{x:.2}"));
        let mut md = String::from(
            "# Past the paper's sizes\n\n\
             The Figure 4 lattices (graph i of a size has holes seed SEED + i) at larger k. \
             Every run is checked against its world.\n\n\
             ## Growth exponents\n\n\
             Exponent b of cost ≈ a·n^b, fitted by least squares on (ln n, ln cost) over every \
             run whose side k lies in the range; the larger half is k ≥ the median size, \
             fitted in n and in m. On lattices m ≈ 2n, so O(m²n) predicts 3, O(mn) 2 and O(m) \
             1. 12 ≤ k ≤ 20 is Table I's fit.\n\n",
        );
        for holed in [false, true] {
            md.push_str(if holed {
                "### Lattices with holes\n\n"
            } else {
                "### Full lattices\n\n"
            });
            md.push_str(
                "| algorithm | bound | expected | 12 ≤ k ≤ 20 | 20 < k ≤ 40 | k > 40 | larger half, n | larger half, m | cost/m at the largest k |\n\
                 |---|---|---:|---:|---:|---:|---:|---:|---:|\n",
            );
            for s in self.present() {
                let Some(e) = self.exponents(s.algorithm, holed) else {
                    continue;
                };
                let bound = crate::algo::named(s.algorithm).map_or("", |a| a.bound);
                md.push_str(&format!(
                    "| {} | {bound} | {} | {} | {} | {} | {} | {} | {:.2} (k = {}) |\n",
                    s.algorithm,
                    s.expected,
                    f2(e.paper),
                    f2(e.middle),
                    f2(e.top),
                    f2(e.upper),
                    f2(e.upper_m),
                    e.per_m,
                    e.largest_k
                ));
            }
            md.push('\n');
        }
        let (a, b) = CROSSOVER;
        md.push_str(&format!(
            "## {a} against {b}\n\nCost of {a} over cost of {b} (with holes: the ratio of the \
             means, and on how many worlds {a} was the cheaper).\n\n"
        ));
        for holed in [false, true] {
            let measured = !self.ratios(a, b, holed).is_empty();
            let answer = match self.crossover(holed) {
                _ if !measured => format!("not measured: the sweep did not run both {a} and {b}"),
                Some(k) => format!("from k = {k} on, {a} costs at least as much as {b}"),
                None => format!("{a} stays cheaper than {b} at every size measured"),
            };
            md.push_str(&format!(
                "{}: {answer}.\n\n",
                if holed { "With holes" } else { "Full lattices" }
            ));
        }
        md.push_str("| k | full | holes | cheaper with holes |\n|---:|---:|---:|---:|\n");
        let full = self.ratios(a, b, false);
        let holes = self.ratios(a, b, true);
        for &k in &cfg.sizes {
            let f = full.iter().find(|x| x.0 == k);
            let h = holes.iter().find(|x| x.0 == k);
            if f.is_none() && h.is_none() {
                continue;
            }
            md.push_str(&format!(
                "| {k} | {} | {} | {} |\n",
                f.map_or("—".into(), |x| format!("{:.3}", x.1)),
                h.map_or("—".into(), |x| format!("{:.3}", x.1)),
                h.map_or("—".into(), |x| format!("{} of {}", x.2, x.3)),
            ));
        }
        let stopped = self.rows.iter().filter(|r| !r.correct).count();
        if stopped > 0 {
            md.push_str(&format!(
                "\n{stopped} pebble {} stopped because the pebble cannot tell doors apart; \
                 left out of the means and fits (correct = false in the CSV).\n",
                if stopped == 1 { "run" } else { "runs" }
            ));
        }
        let capped: Vec<&str> = SCALING_SERIES
            .iter()
            .filter(|s| s.capped)
            .map(|s| s.algorithm)
            .collect();
        md.push_str(&format!(
            "\nSweep: {}. The O(m²n) walks ({}) stop at k = {}.\n",
            cfg.describe_lattices(),
            capped.join(", "),
            cfg.fixed_max_k
        ));
        md
    }

    pub fn report(&self, cfg: &Config) -> Result<Report, Error> {
        let svg = |c: Chart| c.svg().map_err(Error::Output).map(String::into_bytes);
        Ok(Report {
            which: Which::Scaling,
            files: vec![
                Output {
                    name: "scaling.csv".into(),
                    bytes: write_csv(&self.rows).into_bytes(),
                },
                Output {
                    name: "scaling.svg".into(),
                    bytes: svg(self.chart(cfg))?,
                },
                Output {
                    name: "scaling-ratio.svg".into(),
                    bytes: svg(self.ratio_chart(cfg))?,
                },
                Output {
                    name: "scaling.md".into(),
                    bytes: self.markdown(cfg).into_bytes(),
                },
            ],
            rows: self.rows.clone(),
            notes: Vec::new(),
        })
    }
}
