//! `clew distinguish` through the binary: answers on stdout, exit 0 either
//! way; bad input is a one-line error with exit 2.

use std::process::Command;

fn clew(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_clew"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn cycles_are_indistinguishable() {
    let (code, out, _) = clew(&["distinguish", "cycle:3", "cycle:4"]);
    assert_eq!(code, Some(0));
    assert!(out.contains("indistinguishable"), "{out}");
    assert!(out.contains("2-door rooms forever"), "{out}");
}

#[test]
fn a_scenario_file_against_a_shorthand_with_a_walk() {
    let (code, out, _) = clew(&[
        "distinguish",
        "scenarios/lattice-4x4.ron",
        "lattice:4x4",
        "--from",
        "0:0",
        "--from",
        "3:1",
    ]);
    assert_eq!(code, Some(0));
    assert!(out.contains("start vertex 3 port 1"), "{out}");
    assert!(
        out.contains("distinguished by the walk of relative doors [0, 1]"),
        "{out}"
    );
    assert!(out.contains("degree 3 in A and 4 in B"), "{out}");
}

#[test]
fn any_port_lists_the_matching_start_doors() {
    let (code, out, _) = clew(&[
        "distinguish",
        "lattice:4x4",
        "lattice:4x4",
        "--from",
        "0",
        "--from",
        "3",
        "--any-port",
    ]);
    assert_eq!(code, Some(0));
    assert!(
        out.contains("A start port 0: indistinguishable from B start port(s) 0"),
        "{out}"
    );
    assert!(
        out.contains("A start port 1: indistinguishable from B start port(s) 1"),
        "{out}"
    );
    assert!(
        out.contains("for some choice of the hidden start references"),
        "{out}"
    );
}

#[test]
fn bad_input_is_a_one_line_error() {
    for args in [
        &["distinguish", "cycle:x", "cycle:3"][..],
        &["distinguish", "nope.ron", "cycle:3"],
        &["distinguish", "cycle:3", "cycle:3", "--from", "7"],
        &["distinguish", "cycle:3", "cycle:3", "--from", "0:9"],
        &["distinguish", "cycle:3", "cycle:3", "--from", "a:b"],
        &["distinguish", "lattice:3x", "cycle:3"],
        &["distinguish", "lattice:5000x5000", "cycle:3"],
        &[
            "distinguish",
            "cycle:3",
            "cycle:3",
            "--from",
            "0",
            "--from",
            "0",
            "--from",
            "0",
        ],
    ] {
        let (code, out, err) = clew(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}
