//! `clew compare` and the stepper's pseudocode panel in a real terminal (tmux):
//! keys move both sides, the terminal is given back on q and Ctrl-C, and
//! without a terminal `clew compare` refuses with a hint.

use crate::tmux::{BIN, Session, shell};
use std::process::Command;

#[test]
fn compare_runs_in_tmux_and_restores_the_terminal() {
    let s = Session::start(
        "compare",
        &shell("compare scenarios/lattice-4x4.ron --algo fixed-epsilon --algo knots-door"),
    );
    let screen = s.wait_for("compare", |t| t.contains("A · fixed-epsilon · step 0 /"));
    assert!(screen.contains("B · knots-door · step 0 /"), "{screen}");
    assert!(screen.contains("A/B = "), "{screen}");
    s.keys(&["Right", "Right"]);
    s.wait_for("both at step 2", |t| {
        t.contains("fixed-epsilon · step 2 /") && t.contains("knots-door · step 2 /")
    });
    s.keys(&["}", "}", "}"]);
    // knots-door augments on every crossing: at step 2 it has made 2, so
    // three } reach augmentation 5 on both sides.
    s.wait_for("augmentation 5 on both", |t| {
        t.lines()
            .find(|l| l.contains("A · fixed-epsilon · step"))
            .is_some_and(|l| l.matches("· 5 augmentations").count() == 2)
    });
    s.keys(&["?"]);
    s.wait_for("the help", |t| t.contains("Compare · keys"));
    s.keys(&["Escape", "q"]);
    let screen = s.wait_for("the shell after quitting", |t| t.contains("RESTORED"));
    assert!(!screen.contains("Hypothesis"), "{screen}");
}

#[test]
fn compare_ctrl_c_restores_the_terminal() {
    let s = Session::start(
        "compare-ctrlc",
        &shell("compare scenarios/lattice-4x4.ron --algo circumference --algo bounded --length 3"),
    );
    s.wait_for("compare", |t| t.contains("B · bounded --length 3"));
    s.keys(&["Space", "C-c"]);
    let screen = s.wait_for("the shell after Ctrl-C", |t| t.contains("RESTORED"));
    assert!(!screen.contains("Hypothesis"), "{screen}");
}

#[test]
fn the_pseudocode_panel_opens_with_p_in_the_stepper() {
    let s = Session::start(
        "pseudo",
        &shell("step scenarios/lattice-4x4.ron --algo fixed-epsilon"),
    );
    s.wait_for("the stepper", |t| t.contains("step 0 /"));
    s.keys(&["p"]);
    let screen = s.wait_for("the pseudocode", |t| t.contains("Algorithm 1"));
    assert!(screen.contains("the paper's numbering"), "{screen}");
    assert!(!screen.contains("Senses"), "{screen}");
    s.keys(&["p"]);
    s.wait_for("the senses back", |t| {
        t.contains("Senses") && !t.contains("Algorithm 1")
    });
    s.keys(&["q"]);
    s.wait_for("the shell after quitting", |t| t.contains("RESTORED"));
}

#[test]
fn compare_without_a_terminal_says_so_and_exits_2() {
    let out = Command::new(BIN)
        .args([
            "compare",
            "scenarios/lattice-4x4.ron",
            "--algo",
            "fixed-epsilon",
            "--algo",
            "knots-door",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("needs a terminal"), "{err}");
}
