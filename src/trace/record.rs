//! Recording a run straight to disk: `clew run --trace-out` writes each
//! event's token as the event happens, so that recording costs a buffer, not
//! the run's whole event stream in memory (a 290 MB trace once took 3.7 GB).
//!
//! The file's header holds the run's summary, which is known only at the
//! end, so the event lines go to a scratch file beside the target first; the
//! trace is then put together (header, the lines, the closing brackets) in
//! one pass into the atomic write. The bytes are those of
//! [`super::to_string`] for the same run (a test holds this), so a recorded
//! run reads, verifies and replays like any other.
//!
//! What clew writes, clew reads back: a run whose trace text would pass
//! [`MAX_TEXT`] is stopped there, and nothing is written.

use super::codec::LineWriter;
use super::io::{MAX_TEXT, header_and_footer};
use super::{Summary, Trace};
use crate::body::{Halt, Sink};
use crate::event::{Costs, Event};
use std::io::{BufWriter, Read, Write};
use std::path::{Path, PathBuf};

/// Room kept below [`MAX_TEXT`] for the header and closing lines.
const HEADER_ROOM: u64 = 1 << 20;

/// A [`Sink`] that writes the run's event lines to a scratch file.
pub struct Recorder {
    scratch: PathBuf,
    out: Option<BufWriter<std::fs::File>>,
    lines: LineWriter,
    bytes: u64,
    events: u64,
    crossings: Costs,
    hypotheses: u64,
    /// Set when the text would pass the read limit; the run is stopped.
    full: bool,
    /// A write to the scratch file failed (a full disk).
    failed: Option<String>,
}

impl Recorder {
    /// A recorder for a trace to be saved at `target`.
    pub fn beside(target: &Path) -> Result<Recorder, String> {
        let (scratch, file) = crate::fsio::scratch_beside(target).map_err(|e| {
            format!(
                "{}: cannot make a scratch file beside it: {e}",
                crate::text::path(target)
            )
        })?;
        Ok(Recorder {
            scratch,
            out: Some(BufWriter::new(file)),
            lines: LineWriter::default(),
            bytes: 0,
            events: 0,
            crossings: Costs::default(),
            hypotheses: 0,
            full: false,
            failed: None,
        })
    }

    pub fn events(&self) -> u64 {
        self.events
    }

    /// Whether the run was stopped because its trace would pass the limit.
    pub fn full(&self) -> bool {
        self.full
    }

    /// Writes a finished line to the scratch file.
    fn write_line(
        out: &mut Option<BufWriter<std::fs::File>>,
        bytes: &mut u64,
        text: &str,
    ) -> std::io::Result<()> {
        *bytes += text.len() as u64;
        match out.as_mut() {
            Some(out) => out.write_all(text.as_bytes()),
            None => Ok(()),
        }
    }

    /// The trace text: `head` (everything up to the events), the recorded
    /// lines, then `tail`, written through `out`.
    fn assemble(&mut self, head: &str, tail: &str, out: &mut dyn Write) -> std::io::Result<()> {
        out.write_all(head.as_bytes())?;
        let mut scratch = std::fs::File::open(&self.scratch)?;
        let mut buf = vec![0u8; 1 << 16];
        loop {
            let n = scratch.read(&mut buf)?;
            if n == 0 {
                break;
            }
            out.write_all(&buf[..n])?;
        }
        out.write_all(tail.as_bytes())
    }

    /// Writes the trace of the finished run to `path` (gzipped when the name
    /// ends in `.gz`); `trace` gives everything but the events, which are
    /// the recorded ones.
    pub fn save(
        mut self,
        path: &Path,
        trace: &Trace,
        force: bool,
    ) -> Result<(), crate::fsio::WriteError> {
        let fail = |message: String| crate::fsio::WriteError {
            unusable: false,
            message,
        };
        if let Some(e) = self.failed.take() {
            return Err(fail(format!(
                "{}: cannot record: {e}",
                crate::text::path(path)
            )));
        }
        let (out, bytes) = (&mut self.out, &mut self.bytes);
        self.lines
            .finish(&mut |text| Recorder::write_line(out, bytes, text))
            .and_then(|()| self.out.take().map_or(Ok(()), |mut o| o.flush()))
            .map_err(|e| fail(format!("{}: cannot record: {e}", crate::text::path(path))))?;
        if self.full {
            return Err(fail(format!(
                "{}: not written: the run was stopped at crossing {}, where its trace text reached the {} MiB clew reads back; bound it with --max-crossings {}",
                crate::text::path(path),
                self.crossings.total(),
                MAX_TEXT >> 20,
                self.crossings.total()
            )));
        }
        let (head, tail) = header_and_footer(trace, self.bytes > 0);
        crate::fsio::write_atomic_with(path, force, |out| {
            super::io::write_text(path, out, |out| self.assemble(&head, &tail, out))
        })
    }

    /// The summary of what was recorded, for the trace's header.
    pub fn summary(&self, outcome: &crate::run::Outcome) -> Summary {
        Summary::from_counts(self.crossings, self.hypotheses, outcome)
    }
}

impl Sink for Recorder {
    fn event(&mut self, event: &Event) -> Result<(), Halt> {
        if let Some(intent) = event.intent() {
            self.crossings.add(intent);
        }
        if matches!(event, Event::Test { .. }) {
            self.hypotheses += 1;
        }
        self.events += 1;
        let (out, bytes) = (&mut self.out, &mut self.bytes);
        if let Err(e) = self
            .lines
            .push(event, &mut |text| Recorder::write_line(out, bytes, text))
        {
            self.failed = Some(e.to_string());
            return Err(Halt::Stopped);
        }
        if self.bytes + self.lines.pending() as u64 + HEADER_ROOM > MAX_TEXT {
            self.full = true;
            return Err(Halt::Stopped);
        }
        Ok(())
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        self.out.take();
        let _ = std::fs::remove_file(&self.scratch);
    }
}
