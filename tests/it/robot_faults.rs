//! Robot programs that fail: each fault of issue 14 point 4 gives one line
//! and a documented exit code (3 for a robot fault, 1 for a give-up or a
//! wrong map, 2 for bad usage), never a panic, a leftover process or a lost
//! trace.

use clew::algo::Choice;
use clew::body::Halt;
use clew::remote::Options;
use std::path::Path;
use std::process::Command;
use std::time::Duration;

const FAULT: &str = "python3 tests/data/robots/fault.py";

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn clew(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_clew"))
        .current_dir(root())
        .args(args)
        .output()
        .unwrap()
}

/// Runs fault mode `mode` on the office with `oracle` (and more args), and
/// checks the exit code and that stderr is one line containing `want`.
fn expect(mode: &str, oracle: &[&str], code: i32, want: &str) {
    let robot = format!("{FAULT} {mode}");
    let mut args = vec![
        "run",
        "scenarios/office.ron",
        "--robot",
        &robot,
        "--robot-timeout",
        "2",
    ];
    args.extend(["--oracle"]);
    args.extend(oracle);
    let out = clew(&args);
    let err = String::from_utf8_lossy(&out.stderr);
    let ours: Vec<&str> = err.lines().filter(|l| l.starts_with("clew:")).collect();
    assert_eq!(out.status.code(), Some(code), "{mode}: {err}");
    assert_eq!(ours.len(), 1, "{mode}: one line from clew: {err}");
    assert!(
        ours[0].contains(want),
        "{mode}: `{}` lacks `{want}`",
        ours[0]
    );
    assert!(!err.contains("panicked"), "{mode}: {err}");
}

#[test]
fn a_crash_is_a_fault_with_the_exit_status() {
    expect(
        "crash",
        &["knots-door"],
        3,
        "robot fault: the robot ended (exit status 7) after line 1",
    );
}

#[test]
fn a_hang_is_a_fault_after_the_timeout() {
    expect(
        "hang",
        &["knots-door"],
        3,
        "did not answer within 2 s (--robot-timeout)",
    );
}

#[test]
fn a_flood_without_newlines_is_a_fault() {
    expect("flood", &["knots-door"], 3, "without a newline (a flood)");
}

#[test]
fn a_robot_that_writes_and_never_reads_is_a_fault() {
    expect(
        "flood_lines",
        &["knots-door"],
        3,
        "did not read its input for 2 s",
    );
}

#[test]
fn malformed_json_and_unknown_actions_are_faults_naming_the_line() {
    expect(
        "malformed",
        &["knots-door"],
        3,
        "line 2: not a protocol message",
    );
    expect("malformed", &["knots-door"], 3, "`{this is not json`");
    expect("unknown", &["knots-door"], 3, "unknown variant `teleport`");
}

#[test]
fn broken_rules_are_faults() {
    expect(
        "bad_door",
        &["knots-door"],
        3,
        "door 7 does not exist here: the vertex has degree 2",
    );
    expect(
        "tie",
        &["none"],
        3,
        "this robot has no string (--oracle none)",
    );
    expect(
        "knot",
        &["circumference"],
        3,
        "a knot needs an unbounded string",
    );
    expect(
        "untie_fixed",
        &["fixed-epsilon"],
        3,
        "the string of --oracle fixed-epsilon is fixed",
    );
    expect(
        "take_fixed_marker",
        &["fixed-marker"],
        3,
        "the marker of --oracle fixed-marker is fixed",
    );
    expect(
        "bad_map",
        &["knots-door"],
        3,
        "the map sent with `done` has the wrong form",
    );
}

#[test]
fn a_wrong_map_and_a_give_up_are_failed_runs_not_faults() {
    expect("wrong_map", &["knots-door"], 1, "the map is WRONG");
    expect(
        "give_up",
        &["knots-door"],
        1,
        "the robot gave up: this world is too hard",
    );
}

#[test]
fn a_go_short_of_string_is_refused_not_a_fault() {
    // The walk's second step needs a second segment of a 1-edge string.
    expect(
        "walk_refused",
        &["bounded", "--length", "1"],
        1,
        "walked 1, ok False",
    );
}

#[test]
fn a_trace_is_written_up_to_the_fault_and_replays() {
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("t.ron");
    let t = t.to_str().unwrap();
    let robot = format!("{FAULT} crash");
    let out = clew(&[
        "run",
        "scenarios/office.ron",
        "--robot",
        &robot,
        "--oracle",
        "knots-door",
        "--trace-out",
        t,
    ]);
    assert_eq!(out.status.code(), Some(3));
    let trace = clew::trace::load(Path::new(t)).unwrap();
    assert_eq!(trace.summary.total, 1);
    assert!(!trace.summary.correct);
    let halt = trace.summary.halt.as_deref().unwrap();
    assert!(halt.starts_with("robot fault: the robot ended"), "{halt}");
    trace.timeline().unwrap();
    assert!(clew(&["verify", t]).status.success());
}

#[test]
fn the_robots_stderr_goes_to_robot_log_and_an_existing_log_is_kept() {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("robot.log");
    let log = log.to_str().unwrap();
    let robot = format!("{FAULT} crash");
    let run = |extra: &[&str]| {
        let mut args = vec![
            "run",
            "scenarios/office.ron",
            "--robot",
            &robot,
            "--oracle",
            "knots-door",
            "--robot-log",
            log,
        ];
        args.extend(extra);
        clew(&args)
    };
    let out = run(&[]);
    assert_eq!(out.status.code(), Some(3));
    assert!(!String::from_utf8_lossy(&out.stderr).contains("crashing on purpose"));
    let text = std::fs::read_to_string(log).unwrap();
    assert_eq!(text, "fault.py: crashing on purpose\n");
    let again = run(&[]);
    assert_eq!(again.status.code(), Some(2), "an existing log is kept");
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    assert_eq!(run(&["--force"]).status.code(), Some(3));
}

#[test]
fn bad_usage_is_exit_2() {
    for (args, want) in [
        (vec!["--oracle", "nope"], "unknown algorithm `nope`"),
        (vec!["--oracle", "bounded"], "needs a string length"),
        (
            vec!["--robot-timeout", "soon"],
            "is not a number of seconds",
        ),
        (
            vec!["--robot-timeout", "0"],
            "not a usable number of seconds",
        ),
        (vec!["--algo", "knots-door"], "cannot be used with"),
    ] {
        let mut a = vec!["run", "scenarios/office.ron", "--robot", "true"];
        a.extend(&args);
        let out = clew(&a);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(want),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let out = clew(&["run", "scenarios/office.ron", "--robot", " "]);
    assert_eq!(out.status.code(), Some(2));
}

fn alive(pid: i32) -> bool {
    // A zombie still has a /proc entry: gone means exited and reaped.
    Path::new(&format!("/proc/{pid}")).exists()
}

/// In-process, so that a zombie would be ours: after a hang and a crash the
/// robot process is gone, killed and reaped.
#[test]
fn no_robot_process_is_left_behind() {
    let dir = tempfile::tempdir().unwrap();
    let s = clew::scenario::load(&root().join("scenarios/office.ron")).unwrap();
    for mode in ["hang", "crash", "flood_lines"] {
        let pidfile = dir.path().join(format!("{mode}.pid"));
        let command = format!(
            "cd {} && exec {FAULT} {mode} {}",
            root().display(),
            pidfile.display()
        );
        let options = Options {
            answer_timeout: Duration::from_secs(1),
            stderr: clew::remote::Stderr::Null,
            ..Options::default()
        };
        let (choice, _) =
            clew::remote::choice(&command, "knots-door", None, None, options).unwrap();
        let out = clew::run::run(&s.world, &choice, None, &mut clew::body::NullSink);
        assert!(
            matches!(out.halt, Some(Halt::Fault(_))),
            "{mode}: {:?}",
            out.halt
        );
        let pid: i32 = std::fs::read_to_string(&pidfile)
            .unwrap()
            .trim()
            .parse()
            .unwrap();
        assert!(!alive(pid), "{mode}: robot process {pid} is still there");
    }
}

#[test]
fn the_whole_run_timeout_stops_a_robot_that_never_finishes() {
    // flood_lines walks door 0 forever, answering fast: only the whole-run
    // limit stops it (or its not reading, whichever comes first).
    let out = clew(&[
        "run",
        "scenarios/office.ron",
        "--robot",
        "python3 tests/data/robots/walker.py",
        "--robot-timeout",
        "5,1",
    ]);
    assert_eq!(out.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&out.stderr).contains("whole-run limit of 1 s"));
}

#[test]
fn max_crossings_stops_a_robot_as_a_builtin() {
    let out = clew(&[
        "run",
        "scenarios/office.ron",
        "--robot",
        "python3 tests/data/robots/walker.py",
        "--max-crossings",
        "100",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--max-crossings 100"));
    let _ = Choice::new("knots-door", None).unwrap();
}
