//! A real terminal for the tests that drive the binary as a person would.
//!
//! Each session runs on a tmux server of its own (`-L`): when parallel tests
//! all start the first session of one shared server at once, some of them
//! lose the race ("tmux new-session failed", seen in CI).

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

pub const BIN: &str = env!("CARGO_BIN_EXE_clew");

/// A tmux server with one 120 × 40 session, killed however the test ends.
pub struct Session {
    socket: String,
}

impl Session {
    /// `command` run in the project's root.
    pub fn start(tag: &str, command: &str) -> Session {
        Session::start_in(tag, command, Path::new(env!("CARGO_MANIFEST_DIR")))
    }

    /// `command` run in `dir`.
    pub fn start_in(tag: &str, command: &str, dir: &Path) -> Session {
        let session = Session {
            socket: format!("clew-test-{tag}-{}", std::process::id()),
        };
        let status = session
            .command()
            .args([
                "new-session",
                "-d",
                "-s",
                "t",
                "-x",
                "120",
                "-y",
                "40",
                "-c",
            ])
            .arg(dir)
            .arg(command)
            .status()
            .expect("tmux must be installed to run this test (apt-get install tmux)");
        assert!(status.success(), "tmux new-session failed");
        session
    }

    fn command(&self) -> Command {
        let mut c = Command::new("tmux");
        c.args(["-L", &self.socket]);
        c
    }

    /// Any tmux command on this session's server; its stdout.
    pub fn tmux(&self, args: &[&str]) -> String {
        let out = self.command().args(args).output().unwrap();
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    pub fn keys(&self, keys: &[&str]) {
        let status = self
            .command()
            .args(["send-keys", "-t", "t"])
            .args(keys)
            .status()
            .unwrap();
        assert!(status.success());
    }

    pub fn resize(&self, columns: u16, rows: u16) {
        let (x, y) = (columns.to_string(), rows.to_string());
        self.tmux(&["resize-window", "-t", "t", "-x", &x, "-y", &y]);
    }

    pub fn capture(&self) -> String {
        self.tmux(&["capture-pane", "-p", "-t", "t"])
    }

    /// `#{format}` of the pane, e.g. `#{alternate_on}`.
    pub fn display(&self, format: &str) -> String {
        self.tmux(&["display", "-p", "-t", "t", format])
    }

    /// Polls the pane for up to 15 s until `pred` holds.
    pub fn wait_for(&self, what: &str, pred: impl Fn(&str) -> bool) -> String {
        let started = Instant::now();
        let mut last = String::new();
        loop {
            let screen = self.capture();
            // A frame is written in pieces: take it once it holds still.
            if pred(&screen) && screen == last {
                return screen;
            }
            last = screen.clone();
            if started.elapsed() > Duration::from_secs(15) {
                panic!("timed out waiting for {what}; the pane shows:\n{screen}");
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// Ends the server, and with it the terminal the program runs in.
    pub fn kill(&self) {
        let _ = self.command().arg("kill-server").status();
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        self.kill();
    }
}

/// `clew ARGS` in a shell that says RESTORED when clew has ended.
pub fn shell(args: &str) -> String {
    format!("sh -c '\"{BIN}\" {args}; echo RESTORED; sleep 5'")
}
