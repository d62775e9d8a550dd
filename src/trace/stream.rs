//! Reading a trace as a stream, so that reading holds one line of the file,
//! not the file.
//!
//! clew writes the event tokens one quoted line per text line, between
//! `    events: [` and `    ],`, after everything else (format, scenario,
//! algorithm, summary). The head up to the events is parsed whole, by the
//! same parser as any trace text; the event lines are parsed as they are
//! asked for. A file laid out otherwise (edited by hand) is read whole as
//! before, up to [`MAX_HEAD`], and gives the same events and the same errors.

use super::io::{MAX_HEAD, MAX_TEXT, from_str, read_whole};
use super::lines::Text;
use super::{Trace, TraceError, codec};
use crate::event::Event;
use std::path::Path;

const EVENTS_OPEN: &str = "    events: [";
const EVENTS_CLOSE: &str = "    ],";

/// The tokens of an event line as clew writes it (eight spaces, one quoted
/// string, a comma; at most [`codec::PER_LINE`] tokens, checked by the
/// caller), with their byte offset in the line; `None` for anything else,
/// which the whole-text parser then reads.
fn tokens_of(line: &str) -> Option<(&str, usize)> {
    const INDENT: &str = "        \"";
    let inner = line.strip_prefix(INDENT)?.strip_suffix("\",")?;
    // Bytes, not chars: this runs on every line of a long trace. The token
    // count is checked as the line is parsed.
    let plain = !inner.bytes().any(|b| b == b'"' || b == b'\\');
    plain.then_some((inner, INDENT.len()))
}

/// A trace file being read: its head now, its events one at a time
/// (an iterator of events, stopping at the first error).
pub struct Stream {
    /// The trace without its events.
    pub head: Trace,
    /// The text before the events (the whole text of a file read whole), for
    /// pointing at a field.
    pub(super) head_text: String,
    file: Text,
    /// Events of the line being handed out, in reverse order.
    pending: Vec<Event>,
    /// Events handed out.
    given: u64,
    state: State,
}

enum State {
    /// Reading clew's event lines.
    Lines,
    /// The file was read whole; the events not yet handed out.
    Whole(std::vec::IntoIter<Event>),
    /// The events ended (or failed): nothing more.
    Ended,
}

/// What one line of the events list held.
enum Line {
    Events,
    Close,
    /// Not a line as clew writes it.
    Other,
}

impl Stream {
    /// Opens a trace file (gzipped or not, whatever its name) and reads its
    /// head: everything but the events, checked.
    pub fn open(path: &Path) -> Result<Stream, TraceError> {
        let mut file = Text::open(path)?;
        let mut head = String::new();
        loop {
            let Some(line) = file.read_line(MAX_HEAD, "a trace's head (all before its events)")?
            else {
                // No event lines as clew writes them: the whole file is in
                // `head`, parsed as any trace text.
                let trace = from_str(&head, &file.origin)?;
                return Ok(Stream::whole(file, trace, head));
            };
            head.push_str(&line);
            let open = line.trim_end_matches(['\n', '\r']) == EVENTS_OPEN;
            file.buf = line.into_bytes();
            if open {
                break;
            }
        }
        // The head with an empty events list closed after it: the same
        // parser and the same checks as a whole file, and errors in the head
        // keep their line and column.
        let closed = format!("{head}    ],\n)\n");
        match from_str(&closed, &file.origin) {
            Ok(head) => Ok(Stream {
                head,
                head_text: closed,
                file,
                pending: Vec::new(),
                given: 0,
                state: State::Lines,
            }),
            Err(e) => match file.reread() {
                Some(Ok((trace, text, disk))) => {
                    file.disk.set(disk);
                    Ok(Stream::whole(file, trace, text))
                }
                Some(Err(whole)) => Err(whole),
                // An error past the head's own lines is about what the head
                // lacks: a field after the events, which only a whole
                // reading would find.
                None if e.at.is_some_and(|(line, _)| line > file.line_no) => Err(TraceError::new(
                    &file.origin,
                    Some((file.line_no, 1)),
                    format!(
                        "{}, or comes after the events: clew writes every field before them, and reads a pipe (or a file over {}) only in that layout; move it before `events` or re-record the trace",
                        e.message.split(';').next().unwrap_or(&e.message),
                        crate::fsio::size(MAX_HEAD)
                    ),
                )),
                None => Err(e),
            },
        }
    }

    /// Serves the events of a trace read whole.
    fn whole(file: Text, mut trace: Trace, text: String) -> Stream {
        let events = std::mem::take(&mut trace.events).into_iter();
        Stream {
            head: trace,
            head_text: text,
            file,
            pending: Vec::new(),
            given: 0,
            state: State::Whole(events),
        }
    }

    /// Reads the next line of the events list into `pending`.
    fn next_line(&mut self) -> Result<Line, TraceError> {
        let file = &mut self.file;
        let Some(line) = file.read_line(MAX_TEXT, "traces")? else {
            return Err(file.truncated(file.end.0, file.end.1));
        };
        let text = line.strip_suffix('\n').unwrap_or(&line);
        let kind = if text == EVENTS_CLOSE {
            Line::Close
        } else {
            match tokens_of(text) {
                Some((inner, at)) => {
                    let before = self.pending.len();
                    codec::parse_line(inner, &mut self.pending).map_err(|bad| {
                        let col = text[..at + bad.offset].chars().count() + 1;
                        let mut err = TraceError::new(
                            &file.origin,
                            Some((file.line_no, col)),
                            format!("{}; fix the token or re-record the trace", bad.message),
                        );
                        err.event = Some(self.given + (self.pending.len() - before) as u64);
                        err
                    })?;
                    if self.pending.len() - before > codec::PER_LINE {
                        // More tokens than clew puts on a line: not its layout.
                        self.pending.truncate(before);
                        Line::Other
                    } else {
                        self.pending[before..].reverse();
                        Line::Events
                    }
                }
                _ => Line::Other,
            }
        };
        file.buf = line.into_bytes();
        Ok(kind)
    }

    /// The next event, `None` at the end.
    fn next_event(&mut self) -> Result<Option<Event>, TraceError> {
        loop {
            if let Some(e) = self.pending.pop() {
                self.given += 1;
                return Ok(Some(e));
            }
            match &mut self.state {
                State::Ended => return Ok(None),
                State::Whole(events) => {
                    let e = events.next();
                    self.given += e.is_some() as u64;
                    return Ok(e);
                }
                State::Lines => {}
            }
            match self.next_line()? {
                Line::Events => {}
                Line::Close => {
                    if !self.file.read_tail()? {
                        let at = (self.file.line_no, 1);
                        self.read_whole_instead(at)?;
                    }
                    self.state = State::Ended;
                }
                Line::Other => {
                    let at = (self.file.line_no, 1);
                    self.read_whole_instead(at)?;
                }
            }
        }
    }

    /// What points errors into this file.
    pub fn locator(&self) -> super::io::Locator {
        super::io::Locator {
            origin: self.file.origin.clone(),
            path: self.file.path.clone(),
            head: self.head_text.clone(),
        }
    }

    /// Goes on from the file read whole, for a layout clew does not write
    /// (found at `at`). The head was handed out already, so the file must
    /// have the same head as read: fields after the events are refused.
    fn read_whole_instead(&mut self, at: (usize, usize)) -> Result<(), TraceError> {
        let Some(read) = self.file.reread() else {
            return Err(TraceError::new(
                &self.file.origin,
                Some(at),
                "not laid out as clew writes a trace (one quoted string of event tokens a line, eight spaces in, then `    ],` and `)`), and a pipe cannot be read twice to parse it whole; fix it or re-record the trace",
            ));
        };
        let (mut trace, text, disk) = read?;
        let events = std::mem::take(&mut trace.events);
        if trace != self.head {
            return Err(TraceError::new(
                &self.file.origin,
                Some(at),
                "the trace has fields after its events; clew reads a trace's fields before its `events`: move them there or re-record the trace",
            ));
        }
        let mut events = events.into_iter();
        for _ in 0..self.given {
            events.next();
        }
        self.pending.clear();
        self.head_text = text;
        self.file.disk.set(disk);
        self.state = State::Whole(events);
        Ok(())
    }

    /// Events handed out so far.
    pub fn given(&self) -> u64 {
        self.given
    }

    /// Whether the file is gzipped.
    pub fn gzipped(&self) -> bool {
        self.file.gzipped
    }

    /// The file's name, as errors give it.
    pub fn origin(&self) -> &str {
        &self.file.origin
    }

    /// Bytes read from the file so far: its size on disk once the events
    /// are read.
    pub fn disk_bytes(&self) -> u64 {
        self.file.disk.get()
    }

    /// Text read so far (after gunzip): its size once the events are read.
    pub fn text_bytes(&self) -> u64 {
        match self.state {
            State::Whole(_) => self.head_text.len() as u64,
            _ => self.file.text,
        }
    }

    /// Where the token of event `index` is written, reading on from here
    /// (a fresh stream finds any event).
    pub fn locate_event(mut self, index: u64) -> Option<(usize, usize)> {
        if let State::Whole(_) = self.state {
            return super::locate::locate_event(&self.head_text, index);
        }
        let mut left = index.checked_sub(self.given)?;
        loop {
            let line = self.file.read_line(MAX_TEXT, "traces").ok()??;
            let text = line.strip_suffix('\n').unwrap_or(&line);
            if text == EVENTS_CLOSE {
                return None;
            }
            let Some((inner, _)) = tokens_of(text) else {
                // Not clew's layout: the whole-text scanner knows where.
                let (text, _, _) = read_whole(&self.file.path, MAX_HEAD).ok()?;
                return super::locate::locate_event(&text, index);
            };
            for tok in inner.split_ascii_whitespace() {
                if left == 0 {
                    let offset = tok.as_ptr() as usize - text.as_ptr() as usize;
                    return Some((self.file.line_no, text[..offset].chars().count() + 1));
                }
                left -= 1;
            }
        }
    }
}

impl Iterator for Stream {
    type Item = Result<Event, TraceError>;

    fn next(&mut self) -> Option<Self::Item> {
        match self.next_event() {
            Ok(e) => e.map(Ok),
            Err(e) => {
                self.state = State::Ended;
                self.pending.clear();
                Some(Err(e))
            }
        }
    }
}
