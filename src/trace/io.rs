//! Reading and writing trace files: RON text, gzipped when the name ends in
//! `.gz`, written atomically.

use super::{FORMAT, Summary, Trace, TraceError, codec, locate};
pub use crate::fsio::write_atomic;
use crate::scenario::Spec;
use flate2::Compression;
use flate2::read::MultiGzDecoder;
use serde::{Deserialize, Serialize};
use std::io::{Read, Write};
use std::path::Path;

/// The largest trace text (after gunzip) clew writes or reads: about 4·10^8
/// crossings. Reading streams, so the limit bounds time, not memory; a run
/// whose trace would pass it is stopped there, so clew reads back whatever it
/// writes.
pub const MAX_TEXT: u64 = 4 << 30;

/// The largest head (all before the event lines) clew reads, and the largest
/// trace it reads whole (one not laid out as clew writes it): a head is
/// parsed in memory.
pub const MAX_HEAD: u64 = 256 << 20;

/// The file as written; field order is the file's order, summary before the
/// (long) event stream so that the head of a file says what it is.
#[derive(Serialize, Deserialize)]
#[serde(rename = "Trace", deny_unknown_fields)]
struct Raw {
    format: u32,
    clew: String,
    scenario: Spec,
    algorithm: String,
    length: Option<u32>,
    seed: Option<u64>,
    max_crossings: Option<u64>,
    summary: Summary,
    events: Vec<String>,
}

/// Just enough to tell the version of a file this clew cannot otherwise read.
#[derive(Deserialize)]
#[serde(rename = "Trace")]
struct Header {
    format: u32,
    #[serde(default)]
    clew: Option<String>,
}

const HEAD: &str = "// A clew trace. `clew trace info FILE` summarises it, `clew verify FILE` \
reruns it; the event tokens are explained in docs/guide.md, section Traces.\n";

/// The trace as RON text (deterministic: the same trace, the same bytes).
pub fn to_string(trace: &Trace) -> String {
    let raw = Raw {
        format: trace.format,
        clew: trace.clew.clone(),
        scenario: trace.scenario.clone(),
        algorithm: trace.algorithm.clone(),
        length: trace.length,
        seed: trace.seed,
        max_crossings: trace.max_crossings,
        summary: trace.summary.clone(),
        events: codec::lines(&trace.events),
    };
    let config = ron::ser::PrettyConfig::new().struct_names(true);
    let body = ron::ser::to_string_pretty(&raw, config)
        .expect("a trace always serialises: it holds no maps with non-string keys");
    format!("{HEAD}{body}\n")
}

/// The trace text around its event lines, for a writer that streams them
/// (`record`): everything up to and including `events: [`, and from the
/// closing `],` on; with no events, the whole text and nothing. The same
/// serialiser as [`to_string`], so the bytes agree.
pub(super) fn header_and_footer(trace: &Trace, has_events: bool) -> (String, String) {
    let empty = Trace {
        events: Vec::new(),
        ..trace.clone()
    };
    let text = to_string(&empty);
    const EMPTY: &str = "    events: [],\n";
    match (has_events, text.rfind(EMPTY)) {
        (true, Some(at)) => (
            format!("{}    events: [\n", &text[..at]),
            format!("    ],\n{}", &text[at + EMPTY.len()..]),
        ),
        _ => (text, String::new()),
    }
}

/// Parses trace text; `origin` names it in errors (usually the path).
pub fn from_str(text: &str, origin: &str) -> Result<Trace, TraceError> {
    // A byte-order mark (some editors on Windows add one) is not RON.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let fail = |at, message: String| TraceError::new(origin, at, message);
    if text.trim().is_empty() {
        return Err(fail(
            None,
            "the file is empty; a trace starts with `Trace(format: 1, ...)`: record one with `clew run SCENARIO --algo NAME --trace-out FILE`".into(),
        ));
    }
    if let Some(what) = not_a_trace(text) {
        return Err(fail(
            None,
            format!(
                "not a clew trace: {what}; give a file written by `clew run SCENARIO --algo NAME --trace-out FILE`"
            ),
        ));
    }
    let options =
        ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
    let raw: Raw = match options.from_str(text) {
        Ok(raw) => raw,
        Err(e) => {
            // A newer format may have fields this clew does not know: say so
            // rather than complain about the field.
            if let Ok(h) = options.from_str::<Header>(text) {
                check_format(h.format, h.clew.as_deref(), text, origin)?;
            }
            let at = Some((e.span.start.line, e.span.start.col));
            // Nothing after the error but the rest of one line: cut short.
            let offset = locate::offset_of(text, e.span.start.line, e.span.start.col);
            let at_end = !text[offset..].trim().contains('\n');
            let message = match &e.code {
                ron::Error::ExpectedDifferentStructName { found, .. } if found == "Scenario" => {
                    format!(
                        "this is a scenario file, not a trace; record a trace of it with `clew run {origin} --algo NAME --trace-out TRACE.ron`"
                    )
                }
                ron::Error::ExpectedDifferentStructName { found, .. } => format!(
                    "this is a `{}`, not a clew trace; give a file written by `clew run SCENARIO --algo NAME --trace-out FILE`",
                    crate::text::echo(found)
                ),
                ron::Error::MissingStructField { field, .. } => format!(
                    "the trace has no `{field}` field; the trace is damaged or was edited: re-record it"
                ),
                ron::Error::TrailingCharacters => {
                    "text follows the end of the trace; remove it (or re-record the trace)"
                        .to_string()
                }
                _ if at_end => {
                    "the file ends before the trace does (truncated?); re-record the trace"
                        .to_string()
                }
                ron::Error::Eof => {
                    "the file ends too early (truncated?); re-record the trace".to_string()
                }
                code => format!(
                    "{}; the trace is damaged or was edited: fix it there or re-record it",
                    crate::text::cut(&code.to_string(), 200)
                ),
            };
            return Err(fail(at, message));
        }
    };
    check_format(raw.format, Some(&raw.clew), text, origin)?;
    let field = |name| locate::field(text, name);
    if let Some(seed) = raw.seed {
        return Err(fail(
            field("seed"),
            format!(
                "`seed: Some({seed})`, but no algorithm is random and clew always writes `seed: None`; the trace was edited: put None back or re-record it"
            ),
        ));
    }
    if let Err(e) = crate::algo::Choice::new(&raw.algorithm, raw.length) {
        return Err(fail(field("algorithm"), format!("{e} (in the trace)")));
    }
    if let Err(e) = raw.scenario.build() {
        return Err(fail(
            field("scenario"),
            format!("the scenario does not build: {e}; fix the scenario or re-record the trace"),
        ));
    }
    if raw.summary.total != raw.summary.crossings.total() {
        return Err(fail(
            field("summary"),
            format!(
                "the summary's total {} is not the sum of its crossings by intent ({}); fix it or re-record the trace",
                raw.summary.total,
                raw.summary.crossings.total()
            ),
        ));
    }
    let mut events = Vec::with_capacity(raw.events.len() * codec::PER_LINE);
    for (i, line) in raw.events.iter().enumerate() {
        codec::parse_line(line, &mut events).map_err(|bad| {
            let mut err = fail(
                locate::locate_in_line(text, i, bad.offset),
                format!("{}; fix the token or re-record the trace", bad.message),
            );
            err.event = Some(events.len() as u64);
            err
        })?;
    }
    events.shrink_to_fit();
    Ok(Trace {
        format: raw.format,
        clew: raw.clew,
        scenario: raw.scenario,
        algorithm: raw.algorithm,
        length: raw.length,
        seed: raw.seed,
        max_crossings: raw.max_crossings,
        events,
        summary: raw.summary,
    })
}

/// `rest` with its leading blanks and comments skipped.
pub(super) fn skip_blanks(mut rest: &str) -> &str {
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix("//") {
            rest = r.split_once('\n').map_or("", |(_, r)| r);
        } else if let Some(r) = rest.strip_prefix("/*") {
            rest = r.split_once("*/").map_or("", |(_, r)| r);
        } else {
            return rest;
        }
    }
}

/// What the text is, when it is plainly not a trace: the first thing after
/// comments and `#![...]` attributes is not a `Trace(` (or an unnamed `(`).
fn not_a_trace(text: &str) -> Option<String> {
    let mut rest = skip_blanks(text.trim_start_matches('\u{feff}'));
    while rest.starts_with("#![") {
        rest = skip_blanks(rest.split_once(']').map_or("", |(_, r)| r));
    }
    let word: String = rest
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    let after = rest[word.len()..].trim_start();
    // A named struct gets its own message from the parser (a scenario, a
    // `Foo(...)`), and an unnamed one may be a trace.
    let ron_struct = !word.is_empty() && after.starts_with('(');
    if ron_struct || (word.is_empty() && rest.starts_with('(')) || rest.is_empty() {
        return None;
    }
    let first_line = rest.lines().next().unwrap_or("");
    let guess = if rest.starts_with('{')
        || (rest.starts_with('[') && serde_json::from_str::<serde_json::Value>(text).is_ok())
    {
        if crate::exchange::Exchange::from_json(text).is_ok() {
            "this is JSON in the exchange form (a world or a map, as `clew scenario export --json` or `clew run --map-out` write), a scenario to run or step on rather than a trace".to_string()
        } else {
            "this is JSON".to_string()
        }
    } else if rest.starts_with('[') && first_line.trim_end().ends_with(']') {
        "this looks like TOML or INI text (it begins with a `[section]`)".to_string()
    } else if rest.starts_with('#') {
        "this looks like Markdown or a script (it begins with `#`)".to_string()
    } else {
        format!(
            "this is text that begins `{}`",
            crate::text::echo(&crate::text::cut(first_line, 40))
        )
    };
    Some(guess)
}

fn check_format(
    format: u32,
    clew: Option<&str>,
    text: &str,
    origin: &str,
) -> Result<(), TraceError> {
    if format == FORMAT {
        return Ok(());
    }
    let by = clew
        .map(|c| format!("clew {c}"))
        .unwrap_or("another clew".into());
    let at = locate::field(text, "format");
    let message = if format > FORMAT {
        format!(
            "written by {by} with format {format}; this clew ({}) reads format {FORMAT}; upgrade clew",
            env!("CARGO_PKG_VERSION")
        )
    } else {
        format!("format {format} does not exist (formats start at 1); the trace is damaged")
    };
    Err(TraceError::new(origin, at, message))
}

/// A trace read from disk, with what is needed to point into it.
#[derive(Clone, Debug)]
pub struct File {
    pub trace: Trace,
    /// Size on disk.
    pub bytes: u64,
    /// Size of the RON text (after gunzip).
    pub text_bytes: u64,
    pub gzipped: bool,
    pub origin: String,
    pub at: Locator,
}

/// Finds the line and column of what an error is about, in a trace file.
#[derive(Clone, Debug)]
pub struct Locator {
    pub(super) origin: String,
    pub(super) path: std::path::PathBuf,
    /// The text before the events (the whole text of a file not laid out
    /// as clew writes it).
    pub(super) head: String,
}

impl Locator {
    /// Adds the file, and the line and column of the event or field the
    /// error names.
    pub fn locate(&self, mut err: TraceError) -> TraceError {
        err.origin = self.origin.clone();
        if err.at.is_none() {
            err.at = match (err.event, err.field) {
                (Some(i), _) => self.event(i),
                (None, Some(f)) => self.field(f),
                _ => None,
            };
        }
        err
    }

    /// Where the token of event `index` is written (the file is read again
    /// to find it: only ever for a message).
    pub fn event(&self, index: u64) -> Option<(usize, usize)> {
        // A pipe or a FIFO cannot be read again (opening a FIFO would wait
        // for a writer that is gone).
        if !self.path.is_file() {
            return None;
        }
        super::Stream::open(&self.path).ok()?.locate_event(index)
    }

    /// Where top-level field `name` is written.
    pub fn field(&self, name: &str) -> Option<(usize, usize)> {
        locate::field(&self.head, name)
    }
}

impl File {
    /// Adds the line and column of the event an error names.
    pub fn locate(&self, err: TraceError) -> TraceError {
        self.at.locate(err)
    }

    /// What a replay needs: the checked timeline, the scenario and the
    /// algorithm, every error located in the file.
    pub fn open(
        &self,
    ) -> Result<
        (
            crate::replay::Timeline,
            crate::scenario::Scenario,
            crate::algo::Choice,
        ),
        TraceError,
    > {
        let timeline = self.timeline()?;
        let scenario = self.trace.scenario().map_err(|e| self.locate(e))?;
        let choice = self.trace.choice().map_err(|e| self.locate(e))?;
        Ok((timeline, scenario, choice))
    }

    /// The timeline, its errors located in the file.
    pub fn timeline(&self) -> Result<crate::replay::Timeline, TraceError> {
        self.trace.timeline().map_err(|e| self.locate(e))
    }
}

/// Reads and parses a trace file (gzipped or not, whatever its name): the
/// head, then the events as a stream into memory (the text is never held
/// whole).
pub fn read(path: &Path) -> Result<File, TraceError> {
    let mut stream = super::Stream::open(path)?;
    let mut events = Vec::new();
    for e in stream.by_ref() {
        events.push(e?);
    }
    events.shrink_to_fit();
    let trace = Trace {
        events,
        ..stream.head.clone()
    };
    Ok(File {
        trace,
        bytes: stream.disk_bytes(),
        text_bytes: stream.text_bytes(),
        gzipped: stream.gzipped(),
        origin: stream.origin().to_string(),
        at: stream.locator(),
    })
}

/// A trace file made ready for replay: the timeline built as the events are
/// read (so the events are held once, in the timeline), the scenario, the
/// algorithm, and the trace without its events. Every event is checked
/// against the scenario, and the summary against the events; errors are
/// located in the file.
pub fn load_timeline(
    path: &Path,
) -> Result<
    (
        crate::replay::Timeline,
        crate::scenario::Scenario,
        crate::algo::Choice,
        Trace,
    ),
    TraceError,
> {
    let mut stream = super::Stream::open(path)?;
    let at = stream.locator();
    let head = stream.head.clone();
    let choice = head.choice().map_err(|e| at.locate(e))?;
    let scenario = head.scenario().map_err(|e| at.locate(e))?;
    let mut timeline = crate::replay::Timeline::for_choice(scenario.world.clone(), &choice);
    for e in stream.by_ref() {
        timeline
            .push(e?)
            .map_err(|c| at.locate(super::contradiction(c)))?;
    }
    head.check_summary(timeline.head())
        .map_err(|e| at.locate(e))?;
    Ok((timeline, scenario, choice, head))
}

/// The whole text of a trace file, at most `limit` bytes of it (after
/// gunzip): `(text, bytes on disk, gzipped)`.
pub(super) fn read_whole(path: &Path, limit: u64) -> Result<(String, u64, bool), TraceError> {
    let origin = crate::text::path(path);
    let fail = |message: String| TraceError::new(&origin, None, message);
    let bytes = crate::fsio::read_limited(path, limit).map_err(fail)?;
    let on_disk = bytes.len() as u64;
    let gzipped = bytes.starts_with(&[0x1f, 0x8b]);
    let raw = if gzipped {
        let mut out = Vec::new();
        MultiGzDecoder::new(bytes.as_slice())
            .take(limit + 1)
            .read_to_end(&mut out)
            .map_err(|e| fail(super::lines::gzip_fault(path, &e)))?;
        out
    } else {
        bytes
    };
    if raw.len() as u64 > limit {
        return Err(fail(format!(
            "the trace text is over {}; clew reads traces laid out otherwise than clew writes them up to that size",
            crate::fsio::size(limit)
        )));
    }
    let what = if gzipped {
        "not a trace: the gzipped content is binary data, not text"
    } else {
        "not a trace: binary data (neither text nor gzip)"
    };
    let text = String::from_utf8(raw).map_err(|e| {
        let at = String::from_utf8_lossy(&e.as_bytes()[..e.utf8_error().valid_up_to()]).to_string();
        TraceError::new(
            &origin,
            Some(locate::line_col(&at, at.len())),
            format!(
                "{what}; give a file written by `clew run SCENARIO --algo NAME --trace-out FILE`"
            ),
        )
    })?;
    Ok((text, on_disk, gzipped))
}

/// Reads and parses a trace file.
pub fn load(path: &Path) -> Result<Trace, TraceError> {
    read(path).map(|f| f.trace)
}

/// Writes the trace atomically; gzipped when the name ends in `.gz`. An
/// existing file is kept unless `force`.
pub fn save(path: &Path, trace: &Trace, force: bool) -> Result<(), TraceError> {
    save_checked(path, trace, force).map_err(|e| write_failed(path, e))
}

/// A failed write as a trace error naming `path` once.
fn write_failed(path: &Path, e: crate::fsio::WriteError) -> TraceError {
    let origin = crate::text::path(path);
    let message = e
        .message
        .strip_prefix(&format!("{origin}: "))
        .unwrap_or(&e.message)
        .to_string();
    TraceError::new(&origin, None, message)
}

/// Writes the text that `body` writes through `out`, gzipped when `path`
/// ends in `.gz` (with a fixed header, so equal traces are equal bytes).
pub(super) fn write_text(
    path: &Path,
    out: &mut dyn Write,
    body: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    if path.extension().is_some_and(|e| e == "gz") {
        let mut enc = flate2::GzBuilder::new()
            .mtime(0)
            .operating_system(255)
            .write(out, Compression::new(6));
        body(&mut enc)?;
        enc.finish().map(|_| ())
    } else {
        body(out)
    }
}

/// [`save`], telling an unusable path (exit 2) from a failed write (exit 1).
pub fn save_checked(
    path: &Path,
    trace: &Trace,
    force: bool,
) -> Result<(), crate::fsio::WriteError> {
    let text = to_string(trace);
    // What clew writes, clew reads back: refuse a trace past the read limit.
    if text.len() as u64 > MAX_TEXT {
        return Err(crate::fsio::WriteError {
            unusable: false,
            message: format!(
                "{}: not written: the trace text would be {} MiB, over the {} MiB clew reads back; bound the run with --max-crossings",
                crate::text::path(path),
                text.len() >> 20,
                MAX_TEXT >> 20
            ),
        });
    }
    crate::fsio::write_atomic_with(path, force, |out| {
        write_text(path, out, |out| out.write_all(text.as_bytes()))
    })
}

/// [`save`] of `head` with `events` in place of its own, the events read one
/// at a time: the same bytes, without the whole text or an event vector in
/// memory (the stepper saving a replay of 10^8 crossings). `has_events`:
/// whether `events` yields any.
pub fn save_events(
    path: &Path,
    head: &Trace,
    events: impl Iterator<Item = crate::event::Event>,
    has_events: bool,
    force: bool,
) -> Result<(), TraceError> {
    let (top, tail) = header_and_footer(head, has_events);
    let write = |out: &mut dyn Write| -> std::io::Result<()> {
        out.write_all(top.as_bytes())?;
        let mut bytes = top.len() as u64;
        let mut lines = codec::LineWriter::default();
        let mut emit = |text: &str| {
            bytes += text.len() as u64;
            if bytes > MAX_TEXT {
                return Err(std::io::Error::other(format!(
                    "the trace text would pass the {} MiB clew reads back",
                    MAX_TEXT >> 20
                )));
            }
            out.write_all(text.as_bytes())
        };
        for e in events {
            lines.push(&e, &mut emit)?;
        }
        lines.finish(&mut emit)?;
        out.write_all(tail.as_bytes())
    };
    crate::fsio::write_atomic_with(path, force, |out| write_text(path, out, write))
        .map_err(|e| write_failed(path, e))
}
