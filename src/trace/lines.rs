//! A trace file as lines of text, gzipped or not: each line read within a
//! limit (no line, and no text, can fill memory), with its line number, and
//! the file read again whole when its layout is not clew's.

use super::io::{MAX_HEAD, MAX_TEXT, from_str, read_whole, skip_blanks};
use super::{Trace, TraceError};
use flate2::read::MultiGzDecoder;
use std::cell::Cell;
use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// What clew writes after the events.
const TAIL: &str = ")\n";
/// The most text read after the events before the file is taken as not
/// clew's layout.
const MAX_TAIL: usize = 1 << 20;

/// The file as lines of text.
pub(super) struct Text {
    pub(super) origin: String,
    pub(super) gzipped: bool,
    pub(super) path: PathBuf,
    input: Box<dyn BufRead>,
    /// Bytes read from the file (compressed, when gzipped).
    pub(super) disk: Rc<Cell<u64>>,
    /// Text read so far (after gunzip).
    pub(super) text: u64,
    pub(super) line_no: usize,
    /// Line and column of the last character read.
    pub(super) end: (usize, usize),
    pub(super) buf: Vec<u8>,
}

/// Counts the bytes read through it, for the size on disk of a pipe or a
/// gzipped file.
struct Counted<R> {
    inner: R,
    count: Rc<Cell<u64>>,
}

impl<R: Read> Read for Counted<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.count.set(self.count.get() + n as u64);
        Ok(n)
    }
}

impl Text {
    pub(super) fn open(path: &Path) -> Result<Text, TraceError> {
        let origin = crate::text::path(path);
        let fail = |message: String| TraceError::new(&origin, None, message);
        let file =
            std::fs::File::open(path).map_err(|e| fail(format!("cannot read the file: {e}")))?;
        if file.metadata().is_ok_and(|m| m.is_dir()) {
            return Err(fail("is a directory; give a file".into()));
        }
        let disk = Rc::new(Cell::new(0));
        let mut raw = BufReader::with_capacity(
            1 << 16,
            Counted {
                inner: file,
                count: disk.clone(),
            },
        );
        let start = raw
            .fill_buf()
            .map_err(|e| fail(format!("cannot read the file: {e}")))?;
        let gzipped = start.starts_with(&[0x1f, 0x8b]);
        let input: Box<dyn BufRead> = if gzipped {
            Box::new(BufReader::with_capacity(1 << 16, MultiGzDecoder::new(raw)))
        } else {
            Box::new(raw)
        };
        Ok(Text {
            origin,
            gzipped,
            path: path.to_path_buf(),
            input,
            disk,
            text: 0,
            line_no: 0,
            end: (1, 1),
            buf: Vec::new(),
        })
    }

    /// The file read again whole, when it is a file that can be (not a
    /// pipe) and is small enough: for a layout clew does not write.
    /// Whether the file is one that can be read again whole: a regular
    /// file (not a pipe) small enough.
    pub(super) fn can_reread(&self) -> bool {
        std::fs::metadata(&self.path).is_ok_and(|m| m.is_file() && m.len() <= MAX_HEAD)
    }

    pub(super) fn reread(&self) -> Option<Result<(Trace, String, u64), TraceError>> {
        if !self.can_reread() {
            return None;
        }
        Some(
            read_whole(&self.path, MAX_HEAD).and_then(|(text, disk, _)| {
                let trace = from_str(&text, &self.origin)?;
                Ok((trace, text, disk))
            }),
        )
    }

    /// The next line of text, `None` at the end; the text may not pass
    /// `limit` (`what` names what is limited).
    pub(super) fn read_line(
        &mut self,
        limit: u64,
        what: &str,
    ) -> Result<Option<String>, TraceError> {
        let mut buf = std::mem::take(&mut self.buf);
        buf.clear();
        // No line is longer than a head may be, so one line cannot fill
        // memory whatever the limit on the whole text.
        let room = limit.saturating_sub(self.text).min(MAX_HEAD);
        let n = (&mut self.input)
            .take(room.saturating_add(1))
            .read_until(b'\n', &mut buf)
            .map_err(|e| {
                let message = if self.gzipped {
                    gzip_fault(&self.path, &e)
                } else {
                    format!("cannot read the file: {e}")
                };
                TraceError::new(&self.origin, None, message)
            })?;
        if n == 0 {
            return Ok(None);
        }
        self.text += n as u64;
        self.line_no += 1;
        if n as u64 > MAX_HEAD && self.text <= limit {
            return Err(TraceError::new(
                &self.origin,
                Some((self.line_no, 1)),
                format!(
                    "line {} of the trace is over {}; clew writes lines of a few KiB: re-record the trace",
                    self.line_no,
                    crate::fsio::size(MAX_HEAD)
                ),
            ));
        }
        if self.text > limit {
            return Err(TraceError::new(
                &self.origin,
                None,
                format!(
                    "the trace text is over {}; clew reads {what} up to that size",
                    crate::fsio::size(limit)
                ),
            ));
        }
        let line = String::from_utf8(buf).map_err(|e| {
            let valid = String::from_utf8_lossy(&e.as_bytes()[..e.utf8_error().valid_up_to()])
                .chars()
                .count();
            let what = if self.gzipped {
                "not a trace: the gzipped content is binary data, not text"
            } else {
                "not a trace: binary data (neither text nor gzip)"
            };
            TraceError::new(
                &self.origin,
                Some((self.line_no, valid + 1)),
                format!(
                    "{what}; give a file written by `clew run SCENARIO --algo NAME --trace-out FILE`"
                ),
            )
        })?;
        // Where the parser of whole texts puts an early end: at the last
        // character.
        self.end = (self.line_no, line.chars().count());
        Ok(Some(line))
    }

    /// After the events: the closing bracket, then nothing but blanks and
    /// comments.
    /// Whether the tail is read and good: `false` for one clew does not
    /// write, in a file that can be read again whole to parse it.
    pub(super) fn read_tail(&mut self) -> Result<bool, TraceError> {
        let first = self.line_no + 1;
        let mut tail = String::new();
        while let Some(line) = self.read_line(MAX_TEXT, "traces")? {
            tail.push_str(&line);
            if tail.len() > MAX_TAIL {
                break;
            }
        }
        if tail == TAIL {
            return Ok(true);
        }
        if self.can_reread() {
            return Ok(false);
        }
        // A pipe: what can be told without the whole-text parser.
        if tail.len() > MAX_TAIL {
            return Err(TraceError::new(
                &self.origin,
                Some((first, 1)),
                "text follows the end of the trace; remove it (or re-record the trace)",
            ));
        }
        let at = |offset: usize| {
            let (l, c) = super::locate::line_col(&tail, offset);
            (first + l - 1, c)
        };
        let rest = skip_blanks(&tail);
        let Some(after) = rest.strip_prefix(')') else {
            let offset = tail.len() - rest.len();
            let (l, c) = at(offset);
            return Err(if rest.is_empty() {
                self.truncated(l, c)
            } else {
                TraceError::new(
                    &self.origin,
                    Some((l, c)),
                    "the trace goes on after its events; clew writes the events last: re-record the trace",
                )
            });
        };
        let rest = skip_blanks(after);
        if !rest.is_empty() {
            return Err(TraceError::new(
                &self.origin,
                Some(at(tail.len() - rest.len())),
                "text follows the end of the trace; remove it (or re-record the trace)",
            ));
        }
        Ok(true)
    }

    pub(super) fn truncated(&self, line: usize, col: usize) -> TraceError {
        TraceError::new(
            &self.origin,
            Some((line, col)),
            "the file ends before the trace does (truncated?); re-record the trace",
        )
    }
}

/// What is wrong with a gzipped file whose decoding failed with `e`: bytes
/// after its last whole gzip member (which `gzip -d` ignores with a
/// warning, so the trace is intact and only they need removing), or damage.
/// A pipe cannot be read again, so it gets the second answer.
pub(super) fn gzip_fault(path: &Path, e: &std::io::Error) -> String {
    let damaged = format!("the gzip data is damaged or truncated ({e}); re-record the trace");
    let Some(len) = std::fs::metadata(path)
        .ok()
        .filter(|m| m.is_file())
        .map(|m| m.len())
    else {
        return damaged;
    };
    let Some(end) = gzip_members_end(path) else {
        return damaged;
    };
    if end == 0 || end >= len {
        return damaged;
    }
    format!(
        "{} bytes follow the gzip data, which ends at byte {end}: remove them (`head -c {end}` keeps the trace)",
        len - end
    )
}

/// Where the file's run of whole gzip members ends, if its first member is
/// whole; `None` when a member is damaged.
fn gzip_members_end(path: &Path) -> Option<u64> {
    use std::io::{Seek, SeekFrom};
    let mut input = BufReader::new(std::fs::File::open(path).ok()?);
    let mut end = 0;
    loop {
        let mut magic = Vec::new();
        input.seek(SeekFrom::Start(end)).ok()?;
        (&mut input).take(2).read_to_end(&mut magic).ok()?;
        if magic != [0x1f, 0x8b] {
            return Some(end);
        }
        input.seek(SeekFrom::Start(end)).ok()?;
        let mut member = flate2::bufread::GzDecoder::new(&mut input);
        std::io::copy(&mut member, &mut std::io::sink()).ok()?;
        end = input.stream_position().ok()?;
    }
}
