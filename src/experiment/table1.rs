//! Table I: the paper's bounds beside growth exponents fitted by least
//! squares on log–log to the Figure 4 series.
//!
//! On lattices m ≈ 2n, so O(m²n) predicts exponent 3 in n and in m, O(mn)
//! predicts 2 and O(m) predicts 1. Small lattices carry large lower-order
//! terms, so besides the fit over all sizes the table shows the fit over the
//! larger half of the sizes (k at least the median size of the series).

use super::fig4::Fig4;
use super::fig4::{FIG4_ALGORITHMS, Level};
use super::plot::{Chart, Legend, Point, Series};
use super::record::Row;
use super::stats::{loglog_fit, loglog_slope};
use super::{Config, Error, Output, Report, Which};

/// Table I of the paper, row by row, with the algorithms that implement it.
pub const PAPER: [(&str, &str, &str, f64); 6] = [
    (
        "a short l = ε string, fixed",
        "fixed-epsilon",
        "O(m²n)",
        3.0,
    ),
    (
        "a short l = ε string, movable",
        "movable-epsilon",
        "O(mn)",
        2.0,
    ),
    ("a long string l < c(G)", "bounded", "O(mn)", 2.0),
    ("a longer string l = c(G)", "circumference", "O(mn)", 2.0),
    (
        "an infinite string l ≫ |E(G)|",
        "knots-door",
        "O(m) optimal",
        1.0,
    ),
    (
        "an infinite string l ≫ |E(G)|",
        "knots-vertex",
        "O(m) optimal",
        1.0,
    ),
];

/// Fitted exponents of one algorithm on one Figure 4 series.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit {
    pub n_all: Option<f64>,
    pub m_all: Option<f64>,
    pub n_upper: Option<f64>,
    pub m_upper: Option<f64>,
    pub smallest_k: usize,
    pub largest_k: usize,
    /// Mean cost divided by mean m at the largest size.
    pub per_m: f64,
    /// ln a and b of cost = a m^b over the larger half, and the m range.
    pub m_line: Option<(f64, f64, f64, f64)>,
}

#[derive(Clone, Debug)]
pub struct Line {
    pub string: &'static str,
    pub algorithm: &'static str,
    pub bound: &'static str,
    pub expected: f64,
    pub a: Option<Fit>,
    pub b: Option<Fit>,
}

#[derive(Clone, Debug)]
pub struct Table1 {
    pub lines: Vec<Line>,
    /// Figure 4b's per-size means, per Figure 4 algorithm, for the plot.
    pub means: Vec<(&'static str, Vec<Level>)>,
}

fn fit(rows: &[Row], algorithm: &str) -> Option<Fit> {
    let runs: Vec<&Row> = rows.iter().filter(|r| r.algorithm == algorithm).collect();
    let mut sizes: Vec<usize> = runs.iter().map(|r| r.rows).collect();
    sizes.sort_unstable();
    sizes.dedup();
    let (&smallest_k, &largest_k) = (sizes.first()?, sizes.last()?);
    let median = sizes[sizes.len() / 2];
    let slope = |upper: bool, by: fn(&Row) -> usize| {
        let pts: Vec<(f64, f64)> = runs
            .iter()
            .filter(|r| !upper || r.rows >= median)
            .map(|r| (by(r) as f64, r.total() as f64))
            .collect();
        loglog_slope(&pts)
    };
    let upper: Vec<(f64, f64)> = runs
        .iter()
        .filter(|r| r.rows >= median)
        .map(|r| (r.m as f64, r.total() as f64))
        .collect();
    let m_line = loglog_fit(&upper).map(|(a, b)| {
        let lo = upper.iter().map(|p| p.0).fold(f64::MAX, f64::min);
        let hi = upper.iter().map(|p| p.0).fold(f64::MIN, f64::max);
        (a, b, lo, hi)
    });
    let last: Vec<&&Row> = runs.iter().filter(|r| r.rows == largest_k).collect();
    let cost: f64 = last.iter().map(|r| r.total() as f64).sum();
    let m: f64 = last.iter().map(|r| r.m as f64).sum();
    Some(Fit {
        n_all: slope(false, |r| r.n),
        m_all: slope(false, |r| r.m),
        n_upper: slope(true, |r| r.n),
        m_upper: slope(true, |r| r.m),
        smallest_k,
        largest_k,
        per_m: cost / m,
        m_line,
    })
}

fn f3(x: Option<f64>) -> String {
    x.map_or(String::new(), |x| format!("{x:.3}"))
}

fn f2(x: Option<f64>) -> String {
    x.map_or("—".to_string(), |x| format!("{x:.2}"))
}

impl Table1 {
    pub fn from_fig4(a: &Fig4, b: &Fig4) -> Table1 {
        Table1 {
            lines: PAPER
                .iter()
                .map(|&(string, algorithm, bound, expected)| Line {
                    string,
                    algorithm,
                    bound,
                    expected,
                    a: fit(&a.rows, algorithm),
                    b: fit(&b.rows, algorithm),
                })
                .collect(),
            means: b.algorithms.iter().map(|a| (*a, b.series(a))).collect(),
        }
    }

    /// Figure 4b's means against m on log–log axes, each with its fitted
    /// line over the larger half of the sizes.
    pub fn chart(&self) -> Chart {
        let mut series = Vec::new();
        for (algorithm, levels) in &self.means {
            let color = FIG4_ALGORITHMS
                .iter()
                .position(|a| a == algorithm)
                .unwrap_or(0);
            let line = self
                .lines
                .iter()
                .find(|l| l.algorithm == *algorithm)
                .and_then(|l| l.b)
                .and_then(|f| f.m_line);
            let label = match line {
                Some((_, b, _, _)) => format!("{algorithm} (fit: m^{b:.2})"),
                None => algorithm.to_string(),
            };
            let points = levels
                .iter()
                .map(|l| Point {
                    x: l.m,
                    y: l.mean,
                    se: l.se,
                })
                .collect();
            series.push(Series::solid(label, color, points));
            if let Some((a, b, lo, hi)) = line {
                let at = |m: f64| Point {
                    x: m,
                    y: (a + b * m.ln()).exp(),
                    se: 0.0,
                };
                series.push(Series {
                    label: String::new(),
                    points: vec![at(lo), at(hi)],
                    color,
                    dashed: true,
                });
            }
        }
        Chart {
            title: "Table I: growth on Figure 4b (log–log, fits dashed)".into(),
            x_label: "edges m (mean per size, log scale)".into(),
            y_label: "mean edge crossings (log scale)".into(),
            log_x: true,
            log_y: true,
            series,
            hlines: Vec::new(),
            vlines: Vec::new(),
            legend: Legend::UpperLeft,
            headroom: 1.5,
        }
    }

    fn csv(&self) -> String {
        let mut out = String::from(
            "algorithm,paper_bound,expected_exponent,series,smallest_k,largest_k,\
             exponent_n,exponent_m,exponent_n_larger_half,exponent_m_larger_half,cost_per_m_largest\n",
        );
        for l in &self.lines {
            for (series, f) in [("fig4a", l.a), ("fig4b", l.b)] {
                let Some(f) = f else { continue };
                out.push_str(&format!(
                    "{},{},{},{series},{},{},{},{},{},{},{:.3}\n",
                    l.algorithm,
                    l.bound,
                    l.expected,
                    f.smallest_k,
                    f.largest_k,
                    f3(f.n_all),
                    f3(f.m_all),
                    f3(f.n_upper),
                    f3(f.m_upper),
                    f.per_m
                ));
            }
        }
        out
    }

    fn markdown(&self, cfg: &Config) -> String {
        let mut md = String::from(
            "# Table I: bounds against fitted growth exponents\n\n\
             Exponent b of cost ≈ a·x^b fitted by least squares on (ln x, ln cost) over every \
             run of the Figure 4 series, x = n or m. On lattices m ≈ 2n, so O(m²n) means 3, \
             O(mn) 2 and O(m) 1 in either. Shown: the fit over the larger half of the sizes \
             (k ≥ the median size; lower-order terms weigh on small lattices), then over all \
             sizes in brackets. cost/m: mean cost over mean m at the largest size.\n\n",
        );
        md.push_str(
            "| string (paper) | algorithm | paper bound | expected | 4a: exponent in n | 4a: in m | \
             4b: in n | 4b: in m | cost/m, largest 4a | cost/m, largest 4b |\n\
             |---|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
        );
        for l in &self.lines {
            let cell = |f: Option<Fit>, n: bool| match f {
                Some(f) => {
                    let (u, a) = if n {
                        (f.n_upper, f.n_all)
                    } else {
                        (f.m_upper, f.m_all)
                    };
                    format!("{} ({})", f2(u), f2(a))
                }
                None => "—".into(),
            };
            let per_m = |f: Option<Fit>| {
                f.map_or("—".into(), |f| {
                    format!("{:.2} (k = {})", f.per_m, f.largest_k)
                })
            };
            md.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                l.string.replace('|', "\\|"),
                l.algorithm,
                l.bound,
                l.expected,
                cell(l.a, true),
                cell(l.a, false),
                cell(l.b, true),
                cell(l.b, false),
                per_m(l.a),
                per_m(l.b),
            ));
        }
        md.push_str(
            "\n`bounded` has no Figure 4 series (Figure 5 holds the size fixed and varies l), \
             so its row shows only the paper's bound.\n",
        );
        md.push_str(&format!("\nSweep: {}.\n", cfg.describe()));
        md
    }

    pub fn report(&self, cfg: &Config) -> Result<Report, Error> {
        Ok(Report {
            which: Which::Table1,
            rows: Vec::new(),
            files: vec![
                Output {
                    name: "table1.csv".into(),
                    bytes: self.csv().into_bytes(),
                },
                Output {
                    name: "table1.svg".into(),
                    bytes: self.chart().svg().map_err(Error::Output)?.into_bytes(),
                },
                Output {
                    name: "table1.md".into(),
                    bytes: self.markdown(cfg).into_bytes(),
                },
            ],
            notes: Vec::new(),
        })
    }
}
