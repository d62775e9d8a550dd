//! `clew run` and `clew algos` as a user meets them: output, exit codes and
//! the map file.

use clew::algo::ALGORITHMS;
use clew::exchange::Exchange;
use clew::iso::isomorphic;
use std::path::Path;
use std::process::{Command, Output};

fn clew(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_clew"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const LATTICE: &str = "scenarios/lattice-4x4.ron";

#[test]
fn algos_lists_every_registered_algorithm() {
    let o = clew(&["algos"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    for a in ALGORITHMS {
        let line = text
            .lines()
            .find(|l| l.starts_with(a.name))
            .unwrap_or_else(|| panic!("{} missing:\n{text}", a.name));
        assert!(line.contains(a.bound) && line.contains(a.section), "{line}");
    }
}

#[test]
fn run_prints_costs_and_checks_the_map() {
    let o = clew(&["run", LATTICE, "--algo", "fixed-epsilon"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    for want in [
        "algorithm   fixed-epsilon",
        "n, m        16, 24",
        "crossings   512",
        "  validate  248",
        "hypotheses  102",
        "correct     yes",
        "wall time",
    ] {
        assert!(text.contains(want), "{want:?} not in\n{text}");
    }
}

#[test]
fn json_is_one_object_and_the_same_every_time() {
    let args = ["run", LATTICE, "--algo", "movable-epsilon", "--json"];
    let (a, b) = (clew(&args), clew(&args));
    assert!(a.status.success(), "{}", stderr(&a));
    assert_eq!(a.stdout, b.stdout, "byte-identical output");
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    assert_eq!(v["algorithm"], "movable-epsilon");
    assert_eq!((v["n"].as_u64(), v["m"].as_u64()), (Some(16), Some(24)));
    assert_eq!(v["correct"], true);
    let by_intent = v["by_intent"].as_object().unwrap();
    let sum: u64 = by_intent.values().map(|x| x.as_u64().unwrap()).sum();
    assert_eq!(Some(sum), v["crossings"].as_u64());
    assert_eq!(by_intent.len(), 5);
}

#[test]
fn map_out_writes_an_isomorphic_map_and_never_overwrites_unasked() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("map.json");
    let out_s = out.to_str().unwrap();
    let o = clew(&[
        "run",
        LATTICE,
        "--algo",
        "fixed-epsilon",
        "--map-out",
        out_s,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let map: Exchange = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let world = clew::scenario::load(Path::new(LATTICE)).unwrap().world;
    assert_eq!(isomorphic(&map, world.as_ref()), Ok(()));
    assert_eq!(map.start, 0);

    std::fs::write(&out, "keep me").unwrap();
    let o = clew(&[
        "run",
        LATTICE,
        "--algo",
        "fixed-epsilon",
        "--map-out",
        out_s,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--force"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "keep me");

    let o = clew(&[
        "run",
        LATTICE,
        "--algo",
        "fixed-epsilon",
        "--map-out",
        out_s,
        "--force",
    ]);
    assert!(o.status.success());
    assert_ne!(std::fs::read_to_string(&out).unwrap(), "keep me");
    // Nothing but the map is left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn bad_input_exits_2_with_a_clear_line() {
    let cases: [(&[&str], &str); 4] = [
        (
            &["run", LATTICE, "--algo", "nope"],
            "choose one of: fixed-epsilon",
        ),
        (
            &["run", LATTICE, "--algo", "fixed-epsilon", "--length", "3"],
            "takes no string length",
        ),
        (
            &["run", "no/such.ron", "--algo", "fixed-epsilon"],
            "no/such.ron",
        ),
        (
            &[
                "run",
                LATTICE,
                "--algo",
                "fixed-epsilon",
                "--map-out",
                "Cargo.toml/m.json",
            ],
            "Cargo.toml is not a directory",
        ),
    ];
    for (args, want) in cases {
        let o = clew(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
}

/// The length rules of `bounded`, once it is registered.
#[test]
fn length_rules_for_algorithms_that_take_one() {
    for a in ALGORITHMS.iter().filter(|a| a.takes_length) {
        for args in [vec![], vec!["--length", "0"]] {
            let mut all = vec!["run", LATTICE, "--algo", a.name];
            all.extend(args);
            let o = clew(&all);
            assert_eq!(o.status.code(), Some(2), "{all:?}");
            assert!(stderr(&o).contains("--length"), "{}", stderr(&o));
        }
    }
}

#[test]
fn max_crossings_stops_the_run_with_exit_1() {
    let o = clew(&[
        "run",
        LATTICE,
        "--algo",
        "fixed-epsilon",
        "--max-crossings",
        "10",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--max-crossings 10"), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("crossings   10\n") && !text.contains("yes"),
        "{text}"
    );
}
