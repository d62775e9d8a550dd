//! The small untruths of issue 16, each held by a test: what the help, the
//! messages and the files say is what the binary does.

use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_clew");

fn clew(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(BIN)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn length_help_names_every_algorithm_that_takes_a_length() {
    for cmd in ["run", "step"] {
        let (_, help, _) = clew(&[cmd, "--help"]);
        for a in clew::algo::ALGORITHMS.iter().filter(|a| a.takes_length) {
            assert!(
                help.contains(a.name),
                "`clew {cmd} --help` omits {}",
                a.name
            );
        }
    }
}

#[test]
fn figure_4_takes_its_pebble_series_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let (code, _, err) = clew(&[
        "experiment",
        "fig4a",
        "--quick",
        "--algorithms",
        "marker,knots-door",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(out.join("fig4a.csv")).unwrap();
    let algorithms: std::collections::BTreeSet<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(5).unwrap())
        .collect();
    assert_eq!(algorithms, ["knots-door", "marker"].into_iter().collect());
    let (code, _, err) = clew(&["experiment", "fig4a", "--algorithms", "bfs"]);
    assert_eq!(code, 2);
    assert!(err.contains("marker, fixed-marker"), "{err}");
}

#[test]
fn ranges_are_said_one_way() {
    let (code, _, err) = clew(&["distinguish", "cycle:4", "cycle:4", "--from", "5"]);
    assert_eq!(code, 2);
    assert!(err.contains("use 0 to 3"), "{err}");
    assert!(!err.contains("0.."), "{err}");
}

#[test]
fn a_misspelt_command_gets_a_suggestion() {
    for (typed, want) in [("rnu", "'run'"), ("stpe", "'step'"), ("verfiy", "'verify'")] {
        let (code, _, err) = clew(&[typed]);
        assert_eq!(code, 2);
        assert!(
            err.contains(&format!("a similar subcommand exists: {want}")),
            "{typed}: {err}"
        );
    }
    let (code, _, err) = clew(&["scenario", "chekc"]);
    assert_eq!(code, 2);
    assert!(err.contains("'check'"), "{err}");
}

#[test]
fn usage_errors_are_one_line_and_help_is_not_an_error() {
    let cases: [(&[&str], &str); 5] = [
        (&["rnu"], "a similar subcommand exists: 'run'"),
        (
            &["trace", "at", "x.ron", "ten"],
            "give a whole number from 0",
        ),
        (
            &["trace", "at", "x.ron", "-1"],
            "give a whole number from 0",
        ),
        (&["run", "--bogus"], "usage: clew run"),
        (&["run", "--algo"], "a value is required for '--algo"),
    ];
    for (args, want) in cases {
        let (code, out, err) = clew(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert!(
            err.starts_with("clew: ") && err.contains(want),
            "{args:?}: {err}"
        );
        assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
    }
    let (code, out, _) = clew(&["trace", "at", "--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("Usage: clew trace at"), "{out}");
}

/// docs/MODEL.md is the project's contract as given, so that a reader of the
/// repository has the rules every count follows (the docs cite its
/// sections). Where the original sits beside the checkout, as it does where
/// clew is developed, the copy must be it, byte for byte.
#[test]
fn docs_model_is_the_contract_as_given() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let copy = std::fs::read(root.join("docs/MODEL.md")).unwrap();
    let text = String::from_utf8_lossy(&copy);
    assert!(
        text.starts_with("# The model clew simulates\n"),
        "{text:.80}"
    );
    for section in ["## 1. The world", "## 5.", "## 6. The paper's results"] {
        assert!(text.contains(section), "docs/MODEL.md lacks {section}");
    }
    for original in [
        root.join("../shared/MODEL.md"),
        "/work/shared/MODEL.md".into(),
    ] {
        if let Ok(given) = std::fs::read(&original) {
            assert!(
                given == copy,
                "docs/MODEL.md differs from {}: copy it again",
                original.display()
            );
        }
    }
}
