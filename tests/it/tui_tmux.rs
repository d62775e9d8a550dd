//! The real binary in a real terminal (tmux): keys move the stepper, and the
//! terminal is given back on q and on Ctrl-C. Also: without a terminal,
//! `clew step` refuses with a hint instead of drawing into a pipe.

use crate::tmux::{BIN, Session, shell};
use std::path::Path;
use std::process::Command;

#[test]
fn stepper_runs_in_tmux_and_restores_the_terminal() {
    let s = Session::start("keys", &shell("step scenarios/lattice-4x4.ron"));
    let screen = s.wait_for("the stepper", |t| t.contains("step 0 /"));
    for title in [
        "World",
        "Hypothesis",
        "Senses",
        "Log",
        "Sets",
        "Costs",
        "space play",
    ] {
        assert!(screen.contains(title), "no {title} on screen:\n{screen}");
    }
    s.keys(&["Right", "Right", "l"]);
    s.wait_for("step 3", |t| t.contains("step 3 /"));
    s.keys(&["Left"]);
    s.wait_for("step 2", |t| t.contains("step 2 /"));
    s.keys(&["g", "1", "0", "Enter"]);
    s.wait_for("step 10", |t| t.contains("step 10 /"));
    s.keys(&["?"]);
    s.wait_for("the help", |t| t.contains("┌ Help ·"));
    s.keys(&["Escape"]);
    s.wait_for("the help to close", |t| !t.contains("┌ Help ·"));
    s.keys(&["Tab"]);
    s.wait_for("the robot's map", |t| t.contains("the robot's map S"));
    s.keys(&["q"]);
    let screen = s.wait_for("the shell after quitting", |t| t.contains("RESTORED"));
    assert!(
        !screen.contains("Hypothesis") && !screen.contains("space play"),
        "the stepper left its screen behind:\n{screen}"
    );
}

#[test]
fn ctrl_c_quits_and_restores_the_terminal() {
    let s = Session::start("ctrlc", &shell("step scenarios/lattice-4x4.ron"));
    s.wait_for("the stepper", |t| t.contains("step 0 /"));
    s.keys(&["Space"]);
    s.keys(&["C-c"]);
    let screen = s.wait_for("the shell after Ctrl-C", |t| t.contains("RESTORED"));
    assert!(!screen.contains("Hypothesis"), "{screen}");
}

#[test]
fn a_tiny_terminal_gets_a_message_not_a_garbled_screen() {
    let s = Session::start("tiny", &shell("step scenarios/lattice-4x4.ron"));
    s.wait_for("the stepper", |t| t.contains("step 0 /"));
    s.resize(60, 20);
    s.wait_for("the too-small message", |t| t.contains("too small"));
    s.resize(120, 40);
    s.wait_for("the stepper again", |t| t.contains("Hypothesis"));
    s.keys(&["q"]);
    s.wait_for("the shell", |t| t.contains("RESTORED"));
}

#[test]
fn without_a_terminal_step_says_so_and_exits_2() {
    for args in [
        &["step", "scenarios/lattice-4x4.ron"][..],
        &["replay", "traces/knots-door-cycle-5.ron"][..],
        &[][..],
    ] {
        let out = Command::new(BIN).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("needs a terminal"), "{err}");
        // A trace is looked into, not rerun, without the stepper.
        let hint = if args.first() == Some(&"replay") {
            "clew trace info"
        } else {
            "clew run"
        };
        assert!(err.contains(hint), "{err}");
        assert_eq!(err.lines().count(), 1, "one line: {err}");
        assert!(out.stdout.is_empty(), "nothing drawn into the pipe");
    }
}

/// The acceptance walk: step, jump, save, quit; then `clew replay`
/// the saved file and reach the same screen at the same step. `s` saves into
/// the current directory, `S` gzipped; a replay names its file and does not
/// save a copy of it.
#[test]
fn save_then_replay_reaches_the_same_screen() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/lattice-4x4.ron");
    let s = Session::start_in(
        "save",
        &shell(&format!("step {}", scenario.display())),
        dir.path(),
    );
    // The live run ends quickly; the counter loses its "…" then.
    s.wait_for("the end of the run", |t| {
        t.contains("step 0 /") && !t.contains("…")
    });
    s.keys(&["}", "}", "Right", "]"]);
    s.keys(&["g", "4", "0", "Enter"]);
    let live = s.wait_for("step 40", |t| t.contains("step 40 /"));
    s.keys(&["s"]);
    let saved = s.wait_for("the save", |t| t.contains("saved lattice-4x4-"));
    s.keys(&["S"]);
    let gzipped = s.wait_for("the gzipped save", |t| t.contains(".ron.gz"));
    s.keys(&["q"]);
    s.wait_for("the shell", |t| t.contains("RESTORED"));
    drop(s);

    let named = |screen: &str, ext: &str| {
        screen
            .split_whitespace()
            .find(|w| w.starts_with("lattice-4x4-") && w.ends_with(ext))
            .unwrap()
            .to_string()
    };
    let name = named(&saved, ".ron");
    assert!(dir.path().join(&name).exists(), "{name} was not written");
    let gz = named(&gzipped, ".ron.gz");
    let bytes = std::fs::read(dir.path().join(&gz)).unwrap();
    assert_eq!(&bytes[..2], &[0x1f, 0x8b], "{gz} is gzip");
    assert!(!dir.path().join("traces").exists(), "nothing under traces/");
    let files = std::fs::read_dir(dir.path()).unwrap().count();
    assert_eq!(files, 2);

    let r = Session::start_in("replay", &shell(&format!("replay {name}")), dir.path());
    r.wait_for("the replay", |t| {
        t.contains("step 0 /") && t.contains(&format!("replay of {name}"))
    });
    r.keys(&["g", "4", "0", "Enter"]);
    let replayed = r.wait_for("step 40", |t| t.contains("step 40 /"));
    // Everything but the borders (the title names the replay, the status
    // differs) is the same.
    let body = |t: &str| {
        t.lines()
            .skip(1)
            .take(38)
            .map(str::to_string)
            .collect::<Vec<_>>()
    };
    assert_eq!(body(&live), body(&replayed));
    r.keys(&["s"]);
    r.wait_for("no copy", |t| {
        t.contains(&format!("this is {name} already"))
    });
    r.keys(&["q"]);
    r.wait_for("the shell", |t| t.contains("RESTORED"));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

#[test]
fn replay_of_a_bad_file_is_one_line_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.ron");
    std::fs::write(&bad, "Trace(format: 1, garbage").unwrap();
    let s = Session::start(
        "badreplay",
        &format!(
            "sh -c '\"{BIN}\" replay {} ; echo EXIT=$?; sleep 5'",
            bad.display()
        ),
    );
    let screen = s.wait_for("the error", |t| t.contains("EXIT="));
    assert!(screen.contains("EXIT=2"), "{screen}");
    assert!(screen.contains("bad.ron"), "{screen}");
}
