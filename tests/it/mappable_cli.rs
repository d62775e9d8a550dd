//! `clew mappable` and `clew distinguish --oracle` from the command line:
//! verdicts, the twin file (written once, kept without --force), JSON,
//! the same bytes twice, one-line errors with exit 2.

use std::path::Path;
use std::process::{Command, Output};

fn clew(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_clew"))
        .args(args)
        .output()
        .unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const K4: &str = "Scenario(name: \"K4\", world: Embedded(edges: [(0, 1), (0, 2), (0, 3), (1, 2), (2, 3), (3, 1)], rotation: [[0, 1, 2], [0, 5, 3], [1, 3, 4], [2, 4, 5]]))\n";

fn k4(dir: &Path) -> String {
    let path = dir.join("k4.ron");
    std::fs::write(&path, K4).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn k4_fixed_marker_no_with_a_twin_that_distinguish_confirms() {
    let dir = tempfile::tempdir().unwrap();
    let k4 = k4(dir.path());
    let twin = dir.path().join("twin.ron");
    let twin_s = twin.to_str().unwrap();
    let o = clew(&[
        "mappable",
        &k4,
        "--oracle",
        "fixed-marker",
        "--twin-out",
        twin_s,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("verdict: no"), "{}", stdout(&o));
    assert!(twin.exists());
    // Not overwritten without --force.
    let before = std::fs::read(&twin).unwrap();
    let o = clew(&[
        "mappable",
        &k4,
        "--oracle",
        "fixed-marker",
        "--twin-out",
        twin_s,
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read(&twin).unwrap(), before);
    let o = clew(&[
        "mappable",
        &k4,
        "--oracle",
        "fixed-marker",
        "--twin-out",
        twin_s,
        "--force",
    ]);
    assert!(o.status.success());
    // distinguish: a fixed marker cannot tell them apart, a movable one can.
    let o = clew(&["distinguish", &k4, twin_s, "--oracle", "fixed-marker"]);
    assert!(stdout(&o).contains("indistinguishable"), "{}", stdout(&o));
    let o = clew(&["distinguish", &k4, twin_s, "--oracle", "marker"]);
    assert!(
        stdout(&o).contains("distinguished by the actions"),
        "{}",
        stdout(&o)
    );
    for oracle in [
        "none",
        "fixed-epsilon",
        "movable-epsilon",
        "knots-door",
        "circumference",
        "bounded",
    ] {
        let o = clew(&["distinguish", &k4, twin_s, "--oracle", oracle]);
        assert!(o.status.success(), "{oracle}: {}", stderr(&o));
        let want = if oracle == "none" {
            "indistinguishable"
        } else {
            "distinguished"
        };
        assert!(
            stdout(&o).lines().last().unwrap().starts_with(want),
            "{oracle}: {}",
            stdout(&o)
        );
    }
    // A pebble run that stops names the reason and can write the twin.
    let run_twin = dir.path().join("run-twin.ron");
    let o = clew(&[
        "run",
        &k4,
        "--algo",
        "fixed-marker",
        "--twin-out",
        run_twin.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("no robot with this oracle can map this world"),
        "{}",
        stderr(&o)
    );
    assert!(run_twin.exists());
}

#[test]
fn json_is_the_same_bytes_twice_and_names_the_verdict() {
    let args = [
        "mappable",
        "scenarios/torus-4x4.ron",
        "--oracle",
        "fixed-marker",
        "--json",
    ];
    let (a, b) = (clew(&args), clew(&args));
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    assert_eq!(v["verdict"], "no");
    assert!(
        v["twin"]["scenario"]
            .as_str()
            .unwrap()
            .starts_with("Scenario(")
    );
    let v: serde_json::Value = serde_json::from_slice(
        &clew(&[
            "mappable",
            "scenarios/tree.ron",
            "--oracle",
            "none",
            "--json",
        ])
        .stdout,
    )
    .unwrap();
    assert_eq!(v["verdict"], "yes");
    assert!(v["twin"].is_null());
}

#[test]
fn every_oracle_name_answers() {
    let mut names: Vec<&str> = clew::algo::ALGORITHMS.iter().map(|a| a.name).collect();
    names.push("none");
    for name in names {
        let o = clew(&["mappable", "scenarios/parallel.ron", "--oracle", name]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        assert!(stdout(&o).contains("verdict: "), "{name}");
    }
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    for args in [
        vec!["mappable", "scenarios/tree.ron", "--oracle", "pebble"],
        vec!["mappable", "no-such.ron", "--oracle", "marker"],
        vec![
            "mappable",
            "scenarios/tree.ron",
            "--oracle",
            "marker",
            "--twin-out",
            "Cargo.toml/t.ron",
        ],
        vec!["distinguish", "cycle:3", "cycle:4", "--oracle", "nothing"],
        vec![
            "distinguish",
            "cycle:3",
            "cycle:4",
            "--oracle",
            "marker",
            "--any-port",
        ],
        vec![
            "distinguish",
            "cycle:3",
            "cycle:4",
            "--oracle",
            "marker",
            "--length",
            "2",
        ],
    ] {
        let o = clew(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert_eq!(
            stderr(&o).trim_end().lines().count(),
            1,
            "{args:?}: {}",
            stderr(&o)
        );
    }
}

#[test]
fn the_bound_is_stated_and_an_absurd_world_ends() {
    // The torus with a movable marker: no parallel doors, so no twin at once.
    let o = clew(&["mappable", "scenarios/torus-4x4.ron", "--oracle", "marker"]);
    assert!(stdout(&o).contains("verdict: yes"), "{}", stdout(&o));
    // A tiny bound on K4-like searches is stated in the answer.
    let o = clew(&[
        "mappable",
        "scenarios/torus-4x4.ron",
        "--oracle",
        "fixed-marker",
        "--bound",
        "3",
    ]);
    assert!(stdout(&o).contains("verdict: unknown"), "{}", stdout(&o));
    assert!(
        stdout(&o).contains("bound of 3 partial worlds"),
        "{}",
        stdout(&o)
    );
    // A large lattice: minimal, decided without a search.
    let o = clew(&["mappable", "lattice:60x60", "--oracle", "none"]);
    assert!(stdout(&o).contains("verdict: no"));
}
