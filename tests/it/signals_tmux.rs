//! SIGTERM, SIGHUP, SIGINT and Ctrl-C while the stepper or compare holds a
//! real terminal (tmux): each ends clew with the terminal given back (line
//! mode and echo on, the alternate screen off, the cursor shown) and exit
//! 128 + the signal's number; Ctrl-C counts as SIGINT (130).

use crate::tmux::{BIN, Session};
use std::process::Command;

/// Runs `args` in a fresh session, ends it with `how` (a signal name for
/// kill, or "C-c" typed), and checks the terminal and the exit code.
fn ended_by(tag: &str, args: &str, ready: &str, how: &str, code: i32) {
    let dir = tempfile::tempdir().unwrap();
    let pidfile = dir.path().join("pid");
    let command = format!(
        "sh -c 'echo $$ > {pid}; exec \"{BIN}\" {args}'; echo EXIT=$?; stty -a | tr \"\\n\" \" \"; echo; echo DONE; sleep 30",
        pid = pidfile.display()
    );
    let s = Session::start(tag, &command);
    s.wait_for("the screen", |t| t.contains(ready));
    if how == "C-c" {
        s.keys(&["C-c"]);
    } else {
        let pid = std::fs::read_to_string(&pidfile).unwrap();
        let status = Command::new("kill")
            .args([&format!("-{how}"), pid.trim()])
            .status()
            .unwrap();
        assert!(status.success());
    }
    let screen = s.wait_for("the shell after the signal", |t| t.contains("DONE"));
    assert!(
        screen.contains(&format!("EXIT={code}")),
        "{how}: want exit {code}:\n{screen}"
    );
    let flat = screen.replace('\n', "");
    for flag in [" icanon", " echo "] {
        assert!(
            flat.contains(flag),
            "{how}: `stty -a` lacks {flag:?}:\n{screen}"
        );
    }
    assert!(
        !flat.contains("-icanon") && !flat.contains("-echo "),
        "{how}:\n{screen}"
    );
    let state = s.display("#{alternate_on} #{cursor_flag}");
    assert_eq!(
        state.trim(),
        "0 1",
        "{how}: alternate screen on or cursor hidden"
    );
}

const STEP: &str = "step scenarios/lattice-4x4.ron";

#[test]
fn sigterm_restores_the_terminal_and_exits_143() {
    ended_by("term", STEP, "step 0 /", "TERM", 143);
}

#[test]
fn sighup_restores_the_terminal_and_exits_129() {
    ended_by("hup", STEP, "step 0 /", "HUP", 129);
}

#[test]
fn sigint_restores_the_terminal_and_exits_130() {
    ended_by("int", STEP, "step 0 /", "INT", 130);
}

#[test]
fn ctrl_c_exits_130() {
    ended_by("ctrlc", STEP, "step 0 /", "C-c", 130);
}

#[test]
fn compare_is_restored_on_sigterm_and_ctrl_c() {
    let args = "compare scenarios/lattice-4x4.ron --algo movable-epsilon --algo knots-door";
    ended_by("cmp-term", args, "step 0", "TERM", 143);
    ended_by("cmp-ctrlc", args, "step 0", "C-c", 130);
}

/// A terminal that goes away (its window closed, here its tmux server
/// killed) must end the stepper: a closed pty reads as endless EOF, and a
/// stepper left spinning on it once ate a CPU for hours.
#[test]
fn a_closed_terminal_ends_the_stepper() {
    let dir = tempfile::tempdir().unwrap();
    let pidfile = dir.path().join("pid");
    let command = format!(
        "sh -c 'echo $$ > {pid}; exec \"{BIN}\" {STEP}'",
        pid = pidfile.display()
    );
    let s = Session::start("hangup", &command);
    s.wait_for("the stepper", |t| t.contains("step 0 /"));
    let pid = std::fs::read_to_string(&pidfile)
        .unwrap()
        .trim()
        .to_string();
    s.kill();
    let started = std::time::Instant::now();
    // Running means a /proc entry that is not a zombie: a zombie has ended,
    // it only waits for whoever adopted it to reap it.
    let running = || {
        std::fs::read_to_string(format!("/proc/{pid}/stat"))
            .map(|stat| {
                stat.rsplit(") ")
                    .next()
                    .is_some_and(|rest| !rest.starts_with('Z'))
            })
            .unwrap_or(false)
    };
    while running() {
        assert!(
            started.elapsed() < std::time::Duration::from_secs(10),
            "the stepper (pid {pid}) is still running 10 s after its terminal closed"
        );
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
}
