//! Standard output and error under one rule (see the macros in `main.rs`).
//!
//! A closed pipe (`clew trace info t.ron | head -1`) is the reader saying it
//! has enough: the command ends at once, silently, with exit 141, what a tool
//! killed by SIGPIPE gives its shell. Any other write error (a full disk, EIO)
//! means the output is lost: one line on stderr and exit 1, so that nothing is
//! reported as written that was not. Ending the process at the failed write,
//! rather than carrying the error up, holds for every line of every command;
//! files are written before their report is printed, each atomically, so no
//! half-written file is left by it.

use std::io::Write;

/// The exit code of a command whose reader went away.
pub const CLOSED_PIPE: i32 = 141;

/// The longest line of a message on stderr; input echoed in a message is cut
/// where it is made, this is the guard for any that was not.
const LONGEST_LINE: usize = 500;

fn fail(e: std::io::Error) -> ! {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(CLOSED_PIPE);
    }
    let _ = writeln!(
        std::io::stderr(),
        "clew: standard output: cannot write: {e}; the output is incomplete"
    );
    std::process::exit(1)
}

/// Prints a report: control characters escaped, line breaks and tabs kept.
pub fn print(args: std::fmt::Arguments) {
    let text = args.to_string();
    let shown = clew::text::lines(&text);
    if let Err(e) = std::io::stdout().lock().write_all(shown.as_bytes()) {
        fail(e)
    }
}

/// Writes data as it is (RON, JSON: already escaped by their writers).
pub fn data(bytes: &[u8]) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(bytes).and_then(|()| out.flush()) {
        fail(e)
    }
}

/// Flushes what `print` buffered (a report that ends without a newline).
pub fn flush() {
    if let Err(e) = std::io::stdout().lock().flush() {
        fail(e)
    }
}

/// A message on stderr, escaped and cut; if stderr itself is gone there is
/// nobody left to tell, and the exit code still says it.
pub fn note(args: std::fmt::Arguments) {
    let text = args.to_string();
    let shown = clew::text::cut_lines(&clew::text::lines(&text), LONGEST_LINE);
    let _ = std::io::stderr().lock().write_all(shown.as_bytes());
}
