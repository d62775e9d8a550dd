//! `clew experiment scaling`: at the paper's sizes its rows are the very
//! runs of fig4a and fig4b; every run maps its world; the O(m²n) walks stop
//! at `--fixed-max-k`; `--algorithms` takes its own series; the crossover
//! and the exponents are read from the rows.

use clew::experiment::{
    self, CROSSOVER, Config, Row, SCALING_SERIES, Scaling, Which, parse_csv, quiet,
};
use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_clew");

fn csv(report: &experiment::Report, name: &str) -> Vec<Row> {
    let file = report.files.iter().find(|f| f.name == name).unwrap();
    parse_csv(std::str::from_utf8(&file.bytes).unwrap()).unwrap()
}

fn key(r: &Row) -> (String, u64, String) {
    (r.scenario.clone(), r.seed, r.algorithm.clone())
}

#[test]
fn at_the_papers_sizes_scaling_runs_are_figure_4s() {
    let cfg = Config::quick();
    let scaling = experiment::run(Which::Scaling, &cfg, &quiet).unwrap();
    let rows = csv(&scaling, "scaling.csv");
    assert_eq!(rows, scaling.rows, "the CSV round-trips");
    let mut shared = 0;
    for which in [Which::Fig4a, Which::Fig4b] {
        let fig = experiment::run(which, &cfg, &quiet).unwrap();
        for r in fig.rows.iter().filter(|r| r.length.is_none()) {
            if let Some(s) = rows.iter().find(|s| key(s) == key(r)) {
                assert_eq!(s, r, "the same world and walk give the same row");
                shared += 1;
            }
        }
    }
    // Every Figure 4 series is in scaling, so all of its rows are shared.
    assert!(shared > 100, "only {shared} rows shared");
    for r in &rows {
        let pebble = clew::algo::named(&r.algorithm).is_some_and(|a| a.pebble);
        assert!(r.correct || pebble, "{r:?}");
        let world = r.spec().build().unwrap().world;
        assert_eq!((world.n(), world.m()), (r.n, r.m));
    }
}

#[test]
fn every_series_runs_at_every_size_and_the_cubic_ones_stop_at_the_cap() {
    let cfg = Config {
        sizes: vec![3, 4, 5],
        graphs: 2,
        fixed_max_k: 4,
        ..Config::quick()
    };
    let report = experiment::run(Which::Scaling, &cfg, &quiet).unwrap();
    for s in &SCALING_SERIES {
        for k in &cfg.sizes {
            let runs = report
                .rows
                .iter()
                .filter(|r| r.algorithm == s.algorithm && r.rows == *k)
                .count();
            let want = if s.capped && *k > cfg.fixed_max_k {
                0
            } else {
                1 + cfg.graphs
            };
            assert_eq!(runs, want, "{} at k = {k}", s.algorithm);
        }
    }
    let names: Vec<&str> = report.files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, Which::Scaling.outputs());
    let md = String::from_utf8(report.files[3].bytes.clone()).unwrap();
    assert!(
        md.contains("## fixed-epsilon* against movable-epsilon"),
        "{md}"
    );
    assert!(md.contains("stop at k = 4"), "{md}");
}

#[test]
fn the_crossover_is_the_first_size_from_which_the_ratio_stays_at_or_above_1() {
    let cfg = Config {
        sizes: vec![3, 4, 5, 6],
        graphs: 1,
        algorithms: Some(vec![CROSSOVER.0.into(), CROSSOVER.1.into()]),
        ..Config::quick()
    };
    let report = experiment::run(Which::Scaling, &cfg, &quiet).unwrap();
    let mut rows = report.rows.clone();
    let real = Scaling { rows: rows.clone() };
    // At these sizes fixed-epsilon* is the cheaper (0.5 to 0.7 of the cost).
    assert_eq!(real.crossover(false), None);
    let ratios = real.ratios(CROSSOVER.0, CROSSOVER.1, false);
    assert_eq!(ratios.len(), 4);
    assert!(ratios.iter().all(|r| r.1 < 1.0), "{ratios:?}");
    // Make fixed-epsilon* dearer from k = 5 on, and dearer at k = 3 only
    // for a moment: the crossover is where the ratio stays above 1.
    for r in rows.iter_mut().filter(|r| r.algorithm == CROSSOVER.0) {
        if r.rows == 3 || r.rows >= 5 {
            r.costs.explore *= 10;
        }
    }
    let made = Scaling { rows };
    assert_eq!(made.crossover(false), Some(5));
}

#[test]
fn exponents_of_an_exact_power_are_that_power() {
    let report = experiment::run(
        Which::Scaling,
        &Config {
            sizes: vec![3, 4, 5, 6, 7],
            graphs: 1,
            algorithms: Some(vec!["knots-door".into()]),
            ..Config::quick()
        },
        &quiet,
    )
    .unwrap();
    let mut rows = report.rows.clone();
    for r in &mut rows {
        // cost = n², exactly
        r.costs = Default::default();
        r.costs.explore = (r.n * r.n) as u64;
    }
    let e = Scaling { rows }.exponents("knots-door", false).unwrap();
    let upper = e.upper.unwrap();
    assert!((upper - 2.0).abs() < 1e-9, "{e:?}");
    assert_eq!(e.largest_k, 7);
    assert_eq!(e.paper, None, "no size in 12..=20");
}

fn clew(dir: &Path, args: &[&str]) -> (i32, String) {
    let out = Command::new(BIN)
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn algorithms_are_checked_against_the_experiments_own_series() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let (code, err) = clew(
        d,
        &[
            "experiment",
            "scaling",
            "--quick",
            "--algorithms",
            "knots-greedy,fixed-epsilon*",
            "--out",
            "s",
        ],
    );
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(d.join("s/scaling.csv")).unwrap();
    assert!(text.contains(",knots-greedy,") && text.contains(",fixed-epsilon*,"));
    let (code, err) = clew(
        d,
        &[
            "experiment",
            "fig4a",
            "--quick",
            "--algorithms",
            "knots-greedy",
            "--out",
            "f",
        ],
    );
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("`knots-greedy` is not a Figure 4 algorithm"),
        "{err}"
    );
    let (code, err) = clew(
        d,
        &[
            "experiment",
            "scaling",
            "--quick",
            "--algorithms",
            "bounded",
        ],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is not a scaling algorithm"), "{err}");
    assert!(
        !d.join("results").exists(),
        "a refused sweep writes nothing"
    );
}

#[test]
fn bad_sizes_and_unbuildable_worlds_are_one_line_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let cases: [(&[&str], &str); 3] = [
        (&["--sizes", "3..300"], "lattice side 300 is out of range"),
        (
            &["--sizes", "7..3"],
            "`7..3` runs backwards; write --sizes 3..7",
        ),
        // 20 % holes leave an 80 × 80 lattice connected too rarely.
        (
            &[
                "--sizes",
                "80",
                "--graphs",
                "1",
                "--algorithms",
                "knots-door",
            ],
            "cannot build lattice 80x80 holes 0.2 (seed 1)",
        ),
    ];
    for (extra, want) in cases {
        let mut args = vec!["experiment", "scaling"];
        args.extend(extra);
        let (code, err) = clew(d, &args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    }
    let (code, _) = clew(
        d,
        &[
            "experiment",
            "scaling",
            "--quick",
            "--algorithms",
            "knots-door",
            "--out",
            "k",
        ],
    );
    assert_eq!(code, 0);
    let md = std::fs::read_to_string(d.join("k/scaling.md")).unwrap();
    assert!(
        md.contains("Full lattices: not measured: the sweep did not run both"),
        "no answer without both series: {md}"
    );
}
