//! The robot program as a child process: lines out to its stdin, lines in
//! from its stdout, each bounded in time and length, and the child killed
//! and reaped on every path (also on a panic or an early return: `Drop`).
//!
//! Both pipes are non-blocking and waited on with poll(2) against a
//! deadline, in this thread: a robot that hangs, floods or stops reading
//! can delay clew by at most its timeout, and no reader thread sits between
//! clew and the robot on each of the many small round trips of a walk.
//! The child runs in a process group of its own, so that the kill reaches
//! what a shell command started, and a Ctrl-C meant for the stepper does
//! not reach the robot.

use super::stderr_log::Kept;
use std::io::{Read, Write};
use std::os::fd::AsRawFd;
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::process::{ChildStdin, ChildStdout, Command, ExitStatus, Stdio};
use std::sync::mpsc::Receiver;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Why talking to the robot failed: the robot's fault, as one line.
#[derive(Debug)]
pub enum PipeFault {
    /// Its stdout closed (it exited or closed it) before it was done.
    Closed,
    /// No whole line (or no room to write) before the deadline.
    Timeout,
    /// A line longer than the limit: a flood.
    TooLong(usize),
    /// The pipe itself failed.
    Io(std::io::Error),
}

/// The robot's stderr so far, and the signal that its pipe has closed.
type Log = (Arc<Mutex<Kept>>, Receiver<()>);

pub struct Child {
    child: std::process::Child,
    stdin: Option<ChildStdin>,
    stdout: ChildStdout,
    /// Bytes read and not yet returned as a line.
    buf: Vec<u8>,
    /// Where the next line starts in `buf`.
    start: usize,
    /// What each read reads into.
    chunk: Box<[u8]>,
    /// The last line returned, in `buf` until the next `recv`.
    last: std::ops::Range<usize>,
    max_line: usize,
    /// Collects the robot's stderr when it goes to `--robot-log`: the bytes
    /// so far, and a signal when the pipe has closed.
    log: Option<Log>,
    reaped: Option<ExitStatus>,
}

/// Where the robot's stderr goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stderr {
    /// clew's own stderr (`clew run`).
    Inherit,
    /// Collected, for `--robot-log`.
    Collect,
    /// Discarded (the stepper owns the terminal).
    Null,
}

fn nonblocking(fd: &impl AsRawFd) -> std::io::Result<()> {
    let fd = fd.as_raw_fd();
    // SAFETY: fcntl on a descriptor this process owns; no memory involved.
    let flags = unsafe { libc::fcntl(fd, libc::F_GETFL) };
    if flags < 0 || unsafe { libc::fcntl(fd, libc::F_SETFL, flags | libc::O_NONBLOCK) } < 0 {
        return Err(std::io::Error::last_os_error());
    }
    Ok(())
}

/// Waits until `fd` is ready for `events` or the deadline passes; `false`
/// on time-out.
fn wait(fd: &impl AsRawFd, events: libc::c_short, deadline: Instant) -> std::io::Result<bool> {
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        // Rounded up, so that a sub-millisecond rest still waits.
        let ms = left.as_micros().div_ceil(1000).min(i32::MAX as u128) as i32;
        let mut p = libc::pollfd {
            fd: fd.as_raw_fd(),
            events,
            revents: 0,
        };
        // SAFETY: one valid pollfd, for the duration of the call.
        let n = unsafe { libc::poll(&mut p, 1, ms) };
        if n > 0 {
            return Ok(true);
        }
        if n == 0 {
            if Instant::now() >= deadline {
                return Ok(false);
            }
            continue;
        }
        let e = std::io::Error::last_os_error();
        if e.kind() != std::io::ErrorKind::Interrupted {
            return Err(e);
        }
    }
}

impl Child {
    /// Starts `command` with `sh -c`, with nothing of the world in its
    /// arguments or environment beyond what the user's shell gives it.
    pub fn spawn(command: &str, stderr: Stderr, max_line: usize) -> Result<Child, String> {
        let mut cmd = Command::new("sh");
        cmd.arg("-c")
            .arg(command)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(match stderr {
                Stderr::Inherit => Stdio::inherit(),
                Stderr::Collect => Stdio::piped(),
                Stderr::Null => Stdio::null(),
            })
            .process_group(0);
        let mut child = cmd.spawn().map_err(|e| {
            format!(
                "cannot start the robot `{}`: {e}",
                crate::text::echo(command)
            )
        })?;
        let stdin = child.stdin.take().expect("piped");
        let stdout = child.stdout.take().expect("piped");
        let log = child.stderr.take().map(|mut err| {
            let kept = Arc::new(Mutex::new(Kept::default()));
            let (closed, on_close) = std::sync::mpsc::channel();
            let sink = Arc::clone(&kept);
            // Detached: a process that escaped the group may hold the pipe
            // open, and clew must not wait for it (see `take_log`).
            std::thread::spawn(move || {
                let mut chunk = [0u8; 8192];
                // Read to the end even past the limit, so the robot never
                // blocks on a full stderr pipe.
                while let Ok(n) = err.read(&mut chunk) {
                    if n == 0 {
                        break;
                    }
                    if let Ok(mut kept) = sink.lock() {
                        kept.push(&chunk[..n]);
                    }
                }
                let _ = closed.send(());
            });
            (kept, on_close)
        });
        let c = Child {
            child,
            stdin: Some(stdin),
            stdout,
            buf: Vec::with_capacity(4096),
            start: 0,
            chunk: vec![0; 1 << 16].into_boxed_slice(),
            last: 0..0,
            max_line,
            log,
            reaped: None,
        };
        for fd in [
            c.stdin.as_ref().map(|s| s.as_raw_fd()),
            Some(c.stdout.as_raw_fd()),
        ]
        .into_iter()
        .flatten()
        {
            nonblocking(&fd).map_err(|e| format!("cannot set up the robot's pipes: {e}"))?;
        }
        Ok(c)
    }

    /// Writes `line` and a newline, waiting for room until `deadline`.
    pub fn send(&mut self, line: &[u8], deadline: Instant) -> Result<(), PipeFault> {
        let Some(stdin) = self.stdin.as_mut() else {
            return Err(PipeFault::Closed);
        };
        let mut rest = line;
        let nl = [b'\n'];
        let mut tail: &[u8] = &nl;
        while !rest.is_empty() || !tail.is_empty() {
            let part = if rest.is_empty() {
                &mut tail
            } else {
                &mut rest
            };
            match stdin.write(part) {
                Ok(n) => *part = &part[n..],
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
                    if !wait(stdin, libc::POLLOUT, deadline).map_err(PipeFault::Io)? {
                        return Err(PipeFault::Timeout);
                    }
                }
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
                    return Err(PipeFault::Closed);
                }
                Err(e) => return Err(PipeFault::Io(e)),
            }
        }
        Ok(())
    }

    /// The next line (without its newline), waiting until `deadline`.
    pub fn recv(&mut self, deadline: Instant) -> Result<&[u8], PipeFault> {
        let mut scanned = self.start;
        loop {
            if let Some(i) = self.buf[scanned..].iter().position(|&b| b == b'\n') {
                let end = scanned + i;
                let line = self.start..end;
                self.start = end + 1;
                self.last = line.clone();
                return Ok(&self.buf[line]);
            }
            scanned = self.buf.len();
            if self.buf.len() - self.start > self.max_line {
                return Err(PipeFault::TooLong(self.max_line));
            }
            // Move the unread part to the front before reading more, so the
            // buffer holds at most about one line.
            if self.start > 0 {
                self.last = 0..0;
                self.buf.drain(..self.start);
                scanned -= self.start;
                self.start = 0;
            }
            let len = self.buf.len();
            // Nothing pending: the answer is usually not there yet, so wait
            // before reading rather than after a read that would block.
            if len == 0 && !wait(&self.stdout, libc::POLLIN, deadline).map_err(PipeFault::Io)? {
                return Err(PipeFault::Timeout);
            }
            // Read into a fixed chunk and copy what came: growing `buf` by a
            // zeroed chunk per read would cost a memset per message.
            let room = (self.max_line + 1 - len).clamp(1, self.chunk.len());
            match self.stdout.read(&mut self.chunk[..room]) {
                Ok(0) => return Err(PipeFault::Closed),
                Ok(n) => self.buf.extend_from_slice(&self.chunk[..n]),
                Err(e) => match e.kind() {
                    std::io::ErrorKind::WouldBlock => {
                        if !wait(&self.stdout, libc::POLLIN, deadline).map_err(PipeFault::Io)? {
                            return Err(PipeFault::Timeout);
                        }
                    }
                    std::io::ErrorKind::Interrupted => {}
                    _ => return Err(PipeFault::Io(e)),
                },
            }
        }
    }

    /// The line the last `recv` returned (for a fault message).
    pub fn last_line(&self) -> &[u8] {
        self.buf.get(self.last.clone()).unwrap_or_default()
    }

    /// Closes the robot's input: the end of the exchange.
    pub fn close_input(&mut self) {
        self.stdin = None;
    }

    /// How the robot ended, waiting up to `grace` for it to exit by itself
    /// before killing it. `None` only if it could not be reaped.
    pub fn finish(&mut self, grace: Duration) -> Option<ExitStatus> {
        self.close_input();
        let until = Instant::now() + grace;
        loop {
            match self.child.try_wait() {
                Ok(Some(status)) => {
                    self.reaped = Some(status);
                    // What a shell command left behind goes too.
                    self.kill_group();
                    return Some(status);
                }
                Ok(None) if Instant::now() < until => {
                    std::thread::sleep(Duration::from_millis(2));
                }
                _ => break,
            }
        }
        self.kill();
        self.reaped
    }

    fn kill_group(&self) {
        let pid = self.child.id() as libc::pid_t;
        // SAFETY: a signal to the process group this child leads.
        unsafe { libc::kill(-pid, libc::SIGKILL) };
    }

    fn kill(&mut self) {
        if self.reaped.is_some() {
            return;
        }
        self.kill_group();
        let _ = self.child.kill();
        self.reaped = self.child.wait().ok();
    }

    /// The robot's stderr, once it has ended (for `--robot-log`): waits a
    /// moment for the pipe to close, then takes what came.
    pub fn take_log(&mut self) -> Option<Vec<u8>> {
        self.kill();
        let (kept, closed) = self.log.take()?;
        let _ = closed.recv_timeout(Duration::from_secs(1));
        kept.lock().ok().map(|mut k| k.take())
    }
}

impl Drop for Child {
    fn drop(&mut self) {
        self.stdin = None;
        self.kill();
    }
}

/// What `sh -c` exits with when it cannot run the command at all.
const NOT_FOUND: i32 = 127;
const NOT_EXECUTABLE: i32 = 126;

/// Whether an exit code is the shell's "could not run it" (the robot itself
/// may exit so too, but then it did not start as a robot either).
pub fn shell_could_not_run(code: i32) -> bool {
    code == NOT_FOUND || code == NOT_EXECUTABLE
}

/// An exit status in words: `exit status 3`, `killed by signal 9`.
pub fn status_text(status: Option<ExitStatus>) -> String {
    match status {
        Some(s) => match (s.code(), s.signal()) {
            (Some(NOT_FOUND), _) => "exit status 127: command not found?".into(),
            (Some(NOT_EXECUTABLE), _) => "exit status 126: not executable?".into(),
            (Some(c), _) => format!("exit status {c}"),
            (None, Some(sig)) => format!("killed by signal {sig}"),
            _ => "an unknown status".into(),
        },
        None => "an unknown status".into(),
    }
}
