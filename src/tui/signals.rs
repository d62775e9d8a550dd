//! Signals while the stepper holds the terminal.
//!
//! Raw mode, the alternate screen and the hidden cursor are the terminal's
//! state, not the process's: if SIGTERM or SIGHUP killed clew outright, the
//! shell would be left without echo and line editing. So while the screen is
//! up, these signals only raise a flag; the main loop sees it within one wait
//! for input, the terminal is restored on the way out, and the command exits
//! 128 + the signal's number, as a process killed by it would. Ctrl-C in raw
//! mode arrives as a key, not as SIGINT, and is treated as SIGINT.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

pub use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};

/// The signals that end the stepper with the terminal restored.
pub const CAUGHT: [i32; 3] = [SIGTERM, SIGHUP, SIGINT];

/// The stepper was ended by a signal (or Ctrl-C, as SIGINT).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interrupted {
    pub signal: i32,
}

impl Interrupted {
    /// The exit code a shell reports for a process killed by the signal.
    pub fn exit_code(self) -> u8 {
        u8::try_from(128 + self.signal).unwrap_or(255)
    }
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "interrupted by signal {}", self.signal)
    }
}

impl std::error::Error for Interrupted {}

/// Catches [`CAUGHT`] while it lives; the default actions come back when it
/// is dropped.
pub struct Catch {
    got: Arc<AtomicUsize>,
    ids: Vec<signal_hook::SigId>,
}

impl Catch {
    pub fn new() -> std::io::Result<Catch> {
        let got = Arc::new(AtomicUsize::new(0));
        let mut ids = Vec::new();
        for sig in CAUGHT {
            ids.push(signal_hook::flag::register_usize(
                sig,
                Arc::clone(&got),
                sig as usize,
            )?);
        }
        Ok(Catch { got, ids })
    }

    /// The signal received, if any.
    pub fn received(&self) -> Option<Interrupted> {
        match self.got.load(Ordering::SeqCst) {
            0 => None,
            s => Some(Interrupted { signal: s as i32 }),
        }
    }
}

impl Drop for Catch {
    fn drop(&mut self) {
        for id in self.ids.drain(..) {
            signal_hook::low_level::unregister(id);
        }
    }
}
