//! `--quick` runs of every experiment: the CSV parses, every run is correct,
//! rows regenerate from their recorded scenario and seed, outputs are
//! byte-identical across runs and thread counts, and the orderings the
//! paper claims hold.
//!
//! The ordering tests need algorithms built on other branches:
//!   fig4a/fig4b: fixed-epsilon, movable-epsilon, circumference, knots-door,
//!                knots-vertex
//!   fig5:        bounded, circumference
//! Where one is missing they print a SKIPPED note and return; once every
//! algorithm is merged they run for real (and the skips should go).

use clew::algo::Choice;
use clew::body::NullSink;
use clew::experiment::{
    self, Config, Error, FIG4_ALGORITHMS, PEBBLES, Row, Which, parse_csv, quiet,
};
use std::collections::BTreeMap;
use std::process::Command;

/// Whether every algorithm is built; prints a skip note if not.
fn available(test: &str, names: &[&str]) -> bool {
    let missing: Vec<&str> = names
        .iter()
        .copied()
        .filter(|n| {
            let length = (*n == "bounded").then_some(1);
            Choice::new(n, length).is_err()
        })
        .collect();
    if missing.is_empty() {
        return true;
    }
    eprintln!(
        "SKIPPED {test}: algorithm(s) {} not available on this branch",
        missing.join(", ")
    );
    false
}

fn csv_of(report: &experiment::Report) -> Vec<Row> {
    let csv = report
        .files
        .iter()
        .find(|f| f.name.ends_with(".csv"))
        .expect("a csv output");
    parse_csv(std::str::from_utf8(&csv.bytes).unwrap()).expect("the CSV parses")
}

fn knots_door_only() -> Config {
    Config {
        algorithms: Some(vec!["knots-door".into()]),
        ..Config::quick()
    }
}

/// Re-runs a row from its recorded scenario and seed alone.
fn assert_regenerates(row: &Row) {
    let scenario = row.spec().build().unwrap();
    assert_eq!((scenario.world.n(), scenario.world.m()), (row.n, row.m));
    let choice = Choice::new(&row.algorithm, row.length).unwrap();
    let out = clew::run::run(&scenario.world, &choice, None, &mut NullSink);
    assert!(out.correct());
    assert_eq!(out.costs, row.costs, "{row:?}");
}

// Pipeline tests that run on any branch (knots-door exists everywhere).

#[test]
fn fig4_with_knots_door_only_is_correct_and_regenerates() {
    for which in [Which::Fig4a, Which::Fig4b] {
        let cfg = knots_door_only();
        let report = experiment::run(which, &cfg, &quiet).unwrap();
        let rows = csv_of(&report);
        assert_eq!(rows, report.rows, "the CSV round-trips");
        let per_size = if which == Which::Fig4b { cfg.graphs } else { 1 };
        assert_eq!(rows.len(), cfg.sizes.len() * per_size);
        for row in &rows {
            assert!(row.correct);
            assert_eq!(row.algorithm, "knots-door");
            // III.B-1: depth-first search with knots costs at most 2m.
            assert!(row.total() <= 2 * row.m as u64, "{row:?}");
            assert_eq!(row.rows, row.cols);
        }
        if which == Which::Fig4b {
            let seeds: Vec<u64> = rows.iter().take(cfg.graphs).map(|r| r.seed).collect();
            let want: Vec<u64> = (0..cfg.graphs as u64).map(|i| cfg.seed + i).collect();
            assert_eq!(seeds, want, "graph i has seed base + i");
            assert!(rows.iter().all(|r| r.n < r.rows * r.cols), "holes were cut");
        }
        for row in rows.iter().step_by(3) {
            assert_regenerates(row);
        }
        let names: Vec<&str> = report.files.iter().map(|f| f.name.as_str()).collect();
        let want: Vec<String> = which.outputs();
        assert_eq!(names, want.iter().map(String::as_str).collect::<Vec<_>>());
        let svg = String::from_utf8(report.files[1].bytes.clone()).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("knots-door"));
        assert!(svg.contains("log scale"));
    }
}

#[test]
fn same_seeds_give_identical_files_whatever_the_thread_count() {
    let cfg = knots_door_only();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| experiment::run(Which::Fig4b, &cfg, &quiet).unwrap())
    };
    let one = run(1);
    let two = run(3);
    for (a, b) in one.files.iter().zip(&two.files) {
        assert_eq!(a.name, b.name);
        assert!(
            a.bytes == b.bytes,
            "{} differs between 1 and 3 threads",
            a.name
        );
    }
    let other_seed = experiment::run(
        Which::Fig4b,
        &Config {
            seed: 99,
            ..cfg.clone()
        },
        &quiet,
    )
    .unwrap();
    assert_ne!(one.files[0].bytes, other_seed.files[0].bytes);
}

#[test]
fn an_unknown_algorithm_fails_with_its_name() {
    let cfg = Config {
        algorithms: Some(vec!["no-such-string".into()]),
        ..Config::quick()
    };
    let e = experiment::run(Which::Fig4a, &cfg, &quiet).unwrap_err();
    assert!(e.to_string().contains("no-such-string"), "{e}");
}

#[test]
fn a_run_that_does_not_finish_fails_the_experiment_by_name() {
    // No algorithm returns a wrong map on purpose; the crossing budget makes
    // one stop early, which takes the same path (the run is not correct).
    let cfg = Config {
        max_crossings: 5,
        ..knots_door_only()
    };
    let e = experiment::run(Which::Fig4b, &cfg, &quiet).unwrap_err();
    let Error::Wrong {
        scenario,
        seed,
        algorithm,
        why,
    } = &e
    else {
        panic!("{e}");
    };
    assert_eq!(scenario, "lattice 3x3 holes 0.2");
    assert_eq!(*seed, cfg.seed, "the first failing run in job order");
    assert_eq!(algorithm, "knots-door");
    assert!(why.contains("safety budget of 5 crossings"), "{why}");

    let dir = tempfile::tempdir().unwrap();
    let out = clew()
        .args([
            "experiment",
            "fig4b",
            "--quick",
            "--algorithms",
            "knots-door",
        ])
        .args(["--max-crossings", "5", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(
        msg.contains("FAILED RUN on lattice 3x3 holes 0.2 (seed 1) with knots-door"),
        "{msg}"
    );
    assert!(!dir.path().join("fig4b.csv").exists(), "nothing written");
}

#[test]
fn bad_configurations_are_refused() {
    for cfg in [
        Config {
            sizes: vec![],
            ..Config::quick()
        },
        Config {
            sizes: vec![1],
            ..Config::quick()
        },
        Config {
            graphs: 0,
            ..Config::quick()
        },
        Config {
            lengths: Some(vec![0, 3]),
            ..Config::quick()
        },
        Config {
            algorithms: Some(vec!["dfs".into()]),
            ..Config::quick()
        },
    ] {
        let e = experiment::run(Which::Fig4a, &cfg, &quiet).unwrap_err();
        assert!(matches!(e, Error::Config(_)), "{e}");
    }
}

// The paper's claims (Section III.C). These need the algorithms above.

fn by_size(rows: &[Row], algorithm: &str) -> BTreeMap<usize, f64> {
    let mut sums: BTreeMap<usize, (f64, usize)> = BTreeMap::new();
    for r in rows.iter().filter(|r| r.algorithm == algorithm) {
        let e = sums.entry(r.rows).or_default();
        e.0 += r.total() as f64;
        e.1 += 1;
    }
    sums.into_iter()
        .map(|(k, (s, c))| (k, s / c as f64))
        .collect()
}

fn assert_fig4_orderings(which: Which) {
    let cfg = Config::quick();
    let report = experiment::run(which, &cfg, &quiet).unwrap();
    let rows = csv_of(&report);
    assert!(rows.iter().all(|r| r.correct));
    for a in FIG4_ALGORITHMS {
        assert!(rows.iter().any(|r| r.algorithm == a), "{a} has no rows");
    }
    let fixed = by_size(&rows, "fixed-epsilon");
    let movable = by_size(&rows, "movable-epsilon");
    let circ = by_size(&rows, "circumference");
    let door = by_size(&rows, "knots-door");
    let vertex = by_size(&rows, "knots-vertex");
    for (k, f) in &fixed {
        // On the smallest lattices the order flips (k = 3 in Figure 4a, and
        // k = 3, 4 with holes: movable-epsilon's tours cost more than the
        // few short test paths there); the paper's claim holds from k = 5.
        if *k >= 5 {
            assert!(
                f > &movable[k],
                "{which:?} k={k}: fixed {f} <= movable {}",
                movable[k]
            );
        }
    }
    assert!(
        fixed.keys().any(|&k| k >= 5),
        "the quick sweep reaches k = 5"
    );
    for (k, c) in &circ {
        assert!(
            c > &door[k],
            "{which:?} k={k}: circumference {c} <= knots-door"
        );
        assert!(
            c > &vertex[k],
            "{which:?} k={k}: circumference {c} <= knots-vertex"
        );
    }
    for row in rows.iter().step_by(7) {
        assert_regenerates(row);
    }
}

#[test]
fn fig4a_keeps_the_papers_ordering() {
    if available("fig4a_keeps_the_papers_ordering", &FIG4_ALGORITHMS) {
        assert_fig4_orderings(Which::Fig4a);
    }
}

#[test]
fn fig4b_keeps_the_papers_ordering() {
    if available("fig4b_keeps_the_papers_ordering", &FIG4_ALGORITHMS) {
        assert_fig4_orderings(Which::Fig4b);
    }
}

#[test]
fn fig5_falls_then_flattens_at_the_circumference_cost() {
    if !available(
        "fig5_falls_then_flattens_at_the_circumference_cost",
        &["bounded", "circumference"],
    ) {
        return;
    }
    let cfg = Config::quick();
    let report = experiment::run(Which::Fig5, &cfg, &quiet).unwrap();
    let rows = csv_of(&report);
    assert!(rows.iter().all(|r| r.correct));
    let circ: Vec<&Row> = rows
        .iter()
        .filter(|r| r.algorithm == "circumference")
        .collect();
    assert_eq!(circ.len(), cfg.graphs);
    let circ_mean = circ.iter().map(|r| r.total() as f64).sum::<f64>() / circ.len() as f64;
    let deepest = circ.iter().map(|r| r.max_laid).max().unwrap();
    let mut means: BTreeMap<u32, f64> = BTreeMap::new();
    for r in rows.iter().filter(|r| r.algorithm == "bounded") {
        *means.entry(r.length.unwrap()).or_default() += r.total() as f64 / cfg.graphs as f64;
    }
    let (&l_max, &last) = means.iter().next_back().unwrap();
    let (_, &first) = means.iter().next().unwrap();
    assert!(l_max as u64 > deepest, "the lengths reach past the plateau");
    assert!(
        first > last,
        "the cost falls: l=1 {first}, l={l_max} {last}"
    );
    assert!(
        (last - circ_mean).abs() < 1e-9,
        "flat at the circumference mean: {last} vs {circ_mean}"
    );
    // MODEL.md §5: with l at least the deepest string circumference lays,
    // bounded costs exactly what circumference costs, graph by graph.
    for c in &circ {
        for r in rows.iter().filter(|r| {
            r.algorithm == "bounded" && r.seed == c.seed && r.length.unwrap() as u64 >= c.max_laid
        }) {
            assert_eq!(r.total(), c.total(), "seed {} l={:?}", c.seed, r.length);
        }
    }
    // Falls "ish": the early third costs more on average than the late third.
    let v: Vec<f64> = means.values().copied().collect();
    let third = v.len() / 3;
    let early = v[..third].iter().sum::<f64>() / third as f64;
    let late = v[v.len() - third..].iter().sum::<f64>() / third as f64;
    assert!(early > late);
}

// The binary.

fn clew() -> Command {
    Command::new(env!("CARGO_BIN_EXE_clew"))
}

#[test]
fn the_binary_writes_files_and_refuses_to_overwrite_without_force() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("res");
    let args = [
        "experiment",
        "fig4b",
        "--quick",
        "--algorithms",
        "knots-door",
        "--jobs",
        "2",
        "--out",
    ];
    let first = clew().args(args).arg(&out).output().unwrap();
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    for name in ["fig4b.csv", "fig4b.svg", "fig4b.md"] {
        assert!(out.join(name).is_file(), "{name} missing");
    }
    let csv = std::fs::read_to_string(out.join("fig4b.csv")).unwrap();
    let rows = parse_csv(&csv).unwrap();
    assert_eq!(
        rows.len(),
        Config::quick().sizes.len() * Config::quick().graphs
    );
    assert!(rows.iter().all(|r| r.correct));
    let stderr = String::from_utf8_lossy(&first.stderr);
    assert!(
        stderr.contains("fig4b: ") && stderr.contains(" s with 2 threads"),
        "{stderr}"
    );
    assert!(
        !stderr.contains('\u{1b}'),
        "no progress bar without a terminal"
    );

    let again = clew().args(args).arg(&out).output().unwrap();
    assert_eq!(again.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&again.stderr);
    assert!(
        msg.contains("--force") && msg.contains("fig4b.csv"),
        "{msg}"
    );

    let forced = clew().args(args).arg(&out).arg("--force").output().unwrap();
    assert!(forced.status.success());
    assert_eq!(std::fs::read_to_string(out.join("fig4b.csv")).unwrap(), csv);
    let leftovers: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .ends_with(".tmp")
        })
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn the_binary_rejects_bad_options() {
    for bad in [
        &["experiment", "fig4a", "--sizes", "3..x"][..],
        &["experiment", "fig4a", "--sizes", "1"],
        &["experiment", "fig4a", "--jobs", "0"],
        &["experiment", "fig9"],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = clew().current_dir(dir.path()).args(bad).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        let msg = String::from_utf8_lossy(&out.stderr);
        assert!(!msg.contains("panicked"), "{msg}");
        // Refused as usage, before any output directory is made.
        assert!(
            !dir.path().join("results").exists(),
            "{bad:?} made results/"
        );
    }
}

#[test]
fn the_binary_runs_everything_quick() {
    let all = [FIG4_ALGORITHMS.as_slice(), &["bounded"]].concat();
    if !available("the_binary_runs_everything_quick", &all) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = clew()
        .args(["experiment", "all", "--quick", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for w in Which::ALL {
        for name in w.outputs() {
            assert!(dir.path().join(&name).is_file(), "{name} missing");
        }
    }
    let table = std::fs::read_to_string(dir.path().join("table1.md")).unwrap();
    assert!(table.contains("O(m²n)") && table.contains("fixed-epsilon"));
}

// Beyond the paper: the pebble baselines ride along in Figure 4.

#[test]
fn fig4_carries_the_pebble_series_after_the_papers_rows() {
    let needed = [FIG4_ALGORITHMS.as_slice(), &PEBBLES].concat();
    if !available("fig4_carries_the_pebble_series", &needed) {
        return;
    }
    for which in [Which::Fig4a, Which::Fig4b] {
        let cfg = Config::quick();
        let report = experiment::run(which, &cfg, &quiet).unwrap();
        let rows = csv_of(&report);
        for p in PEBBLES {
            let mine: Vec<&Row> = rows.iter().filter(|r| r.algorithm == p).collect();
            let per_size = if which == Which::Fig4b { cfg.graphs } else { 1 };
            assert_eq!(mine.len(), cfg.sizes.len() * per_size, "{p}");
            // Full lattices never defeat the pebble.
            if which == Which::Fig4a {
                assert!(mine.iter().all(|r| r.correct), "{p}");
            }
            assert!(mine.iter().filter(|r| r.correct).all(|r| r.total() > 0));
        }
        // The paper's rows come first, untouched by the extra series.
        let first = rows
            .iter()
            .position(|r| PEBBLES.contains(&r.algorithm.as_str()));
        assert!(
            rows[first.unwrap()..]
                .iter()
                .all(|r| PEBBLES.contains(&r.algorithm.as_str()))
        );
        let md = &report
            .files
            .iter()
            .find(|f| f.name.ends_with(".md"))
            .unwrap()
            .bytes;
        let md = std::str::from_utf8(md).unwrap();
        assert!(md.contains("| marker | fixed-marker |"), "{md}");
    }
}

// Beyond the paper: the comparison of each algorithm with its improved twin.

#[test]
fn compare_quick_improved_twins_cost_less() {
    let needed = [
        "fixed-epsilon",
        "fixed-epsilon+",
        "fixed-epsilon*",
        "movable-epsilon",
        "movable-epsilon+",
        "circumference",
        "circumference+",
        "bounded",
        "bounded+",
        "bounded-unknown",
    ];
    if !available("compare_quick_improved_twins_cost_less", &needed) {
        return;
    }
    let cfg = Config::quick();
    let report = experiment::run(Which::Compare, &cfg, &quiet).unwrap();
    assert!(report.rows.iter().all(|r| r.correct));
    let csv = &report
        .files
        .iter()
        .find(|f| f.name == "compare.csv")
        .unwrap()
        .bytes;
    let csv = std::str::from_utf8(csv).unwrap();
    let lines: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert!(!lines.is_empty());
    // (series, paper, improved) -> (paper total, improved total)
    let mut sums: std::collections::BTreeMap<(&str, &str, &str), (u64, u64)> = Default::default();
    for f in &lines {
        let (series, paper, improved) = (f[0], f[9], f[10]);
        let (p, i): (u64, u64) = (f[11].parse().unwrap(), f[12].parse().unwrap());
        if (paper, improved) == ("fixed-epsilon", "fixed-epsilon+") {
            assert!(i <= p, "fixed-epsilon+ costs more on {f:?}");
        }
        let s = sums.entry((series, paper, improved)).or_default();
        s.0 += p;
        s.1 += i;
    }
    for series in ["fig4a", "fig4b"] {
        for (paper, improved) in experiment::FIG4_PAIRS {
            let (p, i) = sums[&(series, paper, improved)];
            assert!(i < p, "{series}: {improved} {i} against {paper} {p}");
        }
    }
    let (p, i) = sums[&("fig5", "bounded", "bounded+")];
    assert!(i < p, "fig5: bounded+ {i} against bounded {p}");
    assert!(sums.contains_key(&("fig5", "bounded", "bounded-unknown")));
    // The weaker string with the smarter robot, world by world on fig4a.
    for f in lines
        .iter()
        .filter(|f| f[0] == "fig4a" && f[9] == "movable-epsilon" && f[10] == "fixed-epsilon*")
    {
        let (p, i): (u64, u64) = (f[11].parse().unwrap(), f[12].parse().unwrap());
        assert!(
            i < p,
            "fixed-epsilon* {i} against movable-epsilon {p} on {}",
            f[1]
        );
    }
    let md = &report
        .files
        .iter()
        .find(|f| f.name == "compare.md")
        .unwrap()
        .bytes;
    assert!(
        std::str::from_utf8(md)
            .unwrap()
            .contains("| fig5 | bounded | bounded+ |")
    );
    assert!(
        report
            .files
            .iter()
            .any(|f| f.name == "compare.svg" && f.bytes.starts_with(b"<svg"))
    );
    // Deterministic: the same configuration gives the same bytes.
    let again = experiment::run(Which::Compare, &cfg, &quiet).unwrap();
    for (a, b) in again.files.iter().zip(&report.files) {
        assert_eq!((&a.name, &a.bytes), (&b.name, &b.bytes));
    }
}
