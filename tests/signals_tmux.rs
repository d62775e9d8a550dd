//! SIGTERM, SIGHUP, SIGINT and Ctrl-C while the stepper or compare holds a
//! real terminal (tmux): each ends clew with the terminal given back (line
//! mode and echo on, the alternate screen off, the cursor shown) and exit
//! 128 + the signal's number; Ctrl-C counts as SIGINT (130).

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_clew");

/// A tmux session that is killed however the test ends.
struct Session(String);

impl Session {
    fn start(tag: &str, command: &str) -> Session {
        let name = format!("harden-{tag}-{}", std::process::id());
        let status = Command::new("tmux")
            .args(["new-session", "-d", "-s", &name, "-x", "120", "-y", "40"])
            .arg("-c")
            .arg(Path::new(env!("CARGO_MANIFEST_DIR")))
            .arg(command)
            .status()
            .expect("tmux must be installed to run this test (apt-get install tmux)");
        assert!(status.success(), "tmux new-session failed");
        Session(name)
    }

    fn tmux(&self, args: &[&str]) -> String {
        let out = Command::new("tmux").args(args).output().unwrap();
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    fn capture(&self) -> String {
        self.tmux(&["capture-pane", "-p", "-t", &self.0])
    }

    fn wait_for(&self, what: &str, pred: impl Fn(&str) -> bool) -> String {
        let started = Instant::now();
        loop {
            let screen = self.capture();
            if pred(&screen) {
                return screen;
            }
            if started.elapsed() > Duration::from_secs(15) {
                panic!("timed out waiting for {what}; the pane shows:\n{screen}");
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _ = Command::new("tmux")
            .args(["kill-session", "-t", &self.0])
            .status();
    }
}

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
        s.tmux(&["send-keys", "-t", &s.0, "C-c"]);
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
    let state = s.tmux(&[
        "display",
        "-p",
        "-t",
        &s.0,
        "#{alternate_on} #{cursor_flag}",
    ]);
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
