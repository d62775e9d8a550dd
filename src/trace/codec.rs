//! The compact event tokens of a trace: one short token per event, so that a
//! run of a million crossings stays a few bytes per crossing and still reads
//! (and diffs) as text.
//!
//! Crossings, the bulk of any long run, are a letter and a door: `e3` explore
//! through door 3, `t0` travel, `v2` validate, `r1` retrace, `w1` rewind along
//! door 1. Everything else is a word with its fields: `tie`, `tie:0`, `untie`,
//! `drop`, `pickup`, `refused:2`, `knot:5`, `knot:5@0`, `explore:3.1`,
//! `test:1/4:2.0:1,0,3`, `reject:early@3` (or `end`, `nodoor`, `degree`), `place`, `take` (the marker), `confirm`,
//! `visit:3`, `nonloop:4`, `loop:3.1=0.2`, `recognise:2`, `defer:3.1`, `done`. A half-edge
//! is written `v.door`. A `go` tagged rewind (no string picked up) is `gw1`. A robot
//! program's free-text note is `note:` and its UTF-8 bytes, each byte other than a
//! letter, a digit or one of `-_.,!?'()` written `%XX` (so `note:two%20doors`).

use crate::event::{Case, Event, Half, Intent};
use std::fmt::Write;

/// Most tokens on one line of the `events` list.
pub const PER_LINE: usize = 64;

/// Appends the token of `event` to `out`.
pub fn write_token(out: &mut String, event: &Event) {
    // Writing to a String cannot fail.
    let _ = match event {
        Event::Go { door, intent } => {
            let c = match intent {
                Intent::Explore => "e",
                Intent::Travel => "t",
                Intent::Validate => "v",
                Intent::Retrace => "r",
                Intent::Rewind => "gw",
            };
            write!(out, "{c}{door}")
        }
        Event::Rewind { door } => write!(out, "w{door}"),
        Event::Refused { door } => write!(out, "refused:{door}"),
        Event::Tie { door: None } => write!(out, "tie"),
        Event::Tie { door: Some(d) } => write!(out, "tie:{d}"),
        Event::Untie => write!(out, "untie"),
        Event::Drop => write!(out, "drop"),
        Event::PickUp => write!(out, "pickup"),
        Event::PlaceMarker => write!(out, "place"),
        Event::TakeMarker => write!(out, "take"),
        Event::Knot { id, door: None } => write!(out, "knot:{id}"),
        Event::Knot { id, door: Some(d) } => write!(out, "knot:{id}@{d}"),
        Event::Explore { e } => write!(out, "explore:{}.{}", e.v, e.door),
        Event::Test { k, of, h, path } => {
            let _ = write!(out, "test:{k}/{of}:{}.{}:", h.v, h.door);
            for (i, d) in path.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                let _ = write!(out, "{d}");
            }
            Ok(())
        }
        Event::Reject { case, after } => {
            let c = match case {
                Case::StringEarly => "early",
                Case::WrongEnd => "end",
                Case::NoDoor => "nodoor",
                Case::Degree => "degree",
            };
            write!(out, "reject:{c}@{after}")
        }
        Event::Confirm => write!(out, "confirm"),
        Event::Visit { v } => write!(out, "visit:{v}"),
        Event::NonLoop { degree } => write!(out, "nonloop:{degree}"),
        Event::Loop { e, other } => {
            write!(out, "loop:{}.{}={}.{}", e.v, e.door, other.v, other.door)
        }
        Event::Recognise { v } => write!(out, "recognise:{v}"),
        Event::Defer { e } => write!(out, "defer:{}.{}", e.v, e.door),
        Event::Done => write!(out, "done"),
        Event::Note { text } => {
            out.push_str("note:");
            for b in text.bytes() {
                if b.is_ascii_alphanumeric() || b"-_.,!?'()".contains(&b) {
                    out.push(b as char);
                } else {
                    let _ = write!(out, "%{b:02X}");
                }
            }
            Ok(())
        }
    };
}

/// The token of one event.
pub fn token(event: &Event) -> String {
    let mut s = String::new();
    write_token(&mut s, event);
    s
}

/// The events as lines of tokens: a new line at each `explore:` (one
/// augmentation step per line, so a diff stays local) and after
/// [`PER_LINE`] tokens.
pub fn lines(events: &[Event]) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    let mut count = 0;
    for e in events {
        if count > 0 && (count == PER_LINE || matches!(e, Event::Explore { .. })) {
            lines.push(std::mem::take(&mut line));
            count = 0;
        }
        if count > 0 {
            line.push(' ');
        }
        write_token(&mut line, e);
        count += 1;
    }
    if count > 0 {
        lines.push(line);
    }
    lines
}

/// The events list as written, one line at a time: the line breaks of
/// [`lines`], each line quoted and indented as the RON serialiser writes a
/// string of the `events` list, so that a trace written a line at a time has
/// the bytes of [`super::to_string`].
#[derive(Default)]
pub struct LineWriter {
    line: String,
    in_line: usize,
}

impl LineWriter {
    /// Adds `event`, first handing a finished line to `out` when one is due.
    pub fn push(
        &mut self,
        event: &Event,
        out: &mut dyn FnMut(&str) -> std::io::Result<()>,
    ) -> std::io::Result<()> {
        if self.in_line > 0 && (self.in_line == PER_LINE || matches!(event, Event::Explore { .. }))
        {
            self.finish(out)?;
        }
        if self.in_line > 0 {
            self.line.push(' ');
        }
        write_token(&mut self.line, event);
        self.in_line += 1;
        Ok(())
    }

    /// Hands the line being built, if any, to `out`.
    pub fn finish(
        &mut self,
        out: &mut dyn FnMut(&str) -> std::io::Result<()>,
    ) -> std::io::Result<()> {
        if self.in_line == 0 {
            return Ok(());
        }
        let quoted = ron::to_string(&self.line).map_err(std::io::Error::other)?;
        out(&format!("        {quoted},\n"))?;
        self.line.clear();
        self.in_line = 0;
        Ok(())
    }

    /// Bytes of the line being built (not yet handed out).
    pub fn pending(&self) -> usize {
        self.line.len()
    }
}

/// Why a token does not parse, and what it should look like.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BadToken {
    /// Byte offset of the token within its line.
    pub offset: usize,
    pub message: String,
}

/// Parses one line of tokens, appending the events.
pub fn parse_line(line: &str, out: &mut Vec<Event>) -> Result<(), BadToken> {
    let base = line.as_ptr() as usize;
    for tok in line.split_ascii_whitespace() {
        let offset = tok.as_ptr() as usize - base;
        let event = parse_token(tok).ok_or_else(|| BadToken {
            offset,
            message: format!(
                "`{}` is not an event token; {}",
                crate::text::name(&shorten(tok)),
                expected(tok)
            ),
        })?;
        out.push(event);
    }
    Ok(())
}

fn shorten(tok: &str) -> String {
    if tok.chars().count() > 40 {
        format!("{}...", tok.chars().take(40).collect::<String>())
    } else {
        tok.to_string()
    }
}

/// What a token starting like `tok` should look like.
fn expected(tok: &str) -> &'static str {
    let word = tok.split(':').next().unwrap_or("");
    match word {
        "refused" => "expected `refused:DOOR`",
        "tie" => "expected `tie` or `tie:DOOR`",
        "knot" => "expected `knot:ID` or `knot:ID@DOOR`",
        "explore" => "expected `explore:V.DOOR`",
        "test" => "expected `test:K/OF:V.DOOR:D,D,...`",
        "reject" => {
            "expected `reject:early@N`, `reject:end@N`, `reject:nodoor@N` or `reject:degree@N`"
        }
        "visit" => "expected `visit:V`",
        "nonloop" => "expected `nonloop:DEGREE`",
        "loop" => "expected `loop:V.DOOR=V.DOOR`",
        "recognise" => "expected `recognise:V`",
        _ => {
            "a crossing is e/t/v/r/w followed by a door number (e.g. `t2`); see `Traces` in docs/guide.md for the rest"
        }
    }
}

fn num(s: &str) -> Option<u32> {
    // Digits only (`u32::from_str` would take a leading `+`), in one pass:
    // every crossing token has a number.
    if s.is_empty() {
        return None;
    }
    s.bytes().try_fold(0u32, |n, b| {
        let digit = b.wrapping_sub(b'0');
        (digit <= 9).then_some(())?;
        n.checked_mul(10)?.checked_add(u32::from(digit))
    })
}

/// A note's text from its `%XX` form; `None` for a malformed escape, a raw
/// byte that should have been escaped, or bytes that are not UTF-8.
fn unescape(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            if !hex.bytes().all(|c| c.is_ascii_hexdigit()) {
                return None;
            }
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else if b[i].is_ascii_alphanumeric() || b"-_.,!?'()".contains(&b[i]) {
            out.push(b[i]);
            i += 1;
        } else {
            return None;
        }
    }
    if out.len() > 4 * crate::event::NOTE_MAX {
        return None;
    }
    String::from_utf8(out).ok()
}

fn half(s: &str) -> Option<Half> {
    let (v, d) = s.split_once('.')?;
    Some(Half {
        v: num(v)?,
        door: num(d)?,
    })
}

/// One token, or `None` if it is not one.
pub fn parse_token(tok: &str) -> Option<Event> {
    let bytes = tok.as_bytes();
    // Crossings first: they are almost every token of a long run.
    if bytes.len() >= 2 && bytes[1].is_ascii_digit() {
        let door = num(&tok[1..])?;
        return Some(match bytes[0] {
            b'e' => Event::Go {
                door,
                intent: Intent::Explore,
            },
            b't' => Event::Go {
                door,
                intent: Intent::Travel,
            },
            b'v' => Event::Go {
                door,
                intent: Intent::Validate,
            },
            b'r' => Event::Go {
                door,
                intent: Intent::Retrace,
            },
            b'w' => Event::Rewind { door },
            _ => return None,
        });
    }
    if let Some(d) = tok.strip_prefix("gw") {
        return Some(Event::Go {
            door: num(d)?,
            intent: Intent::Rewind,
        });
    }
    let (word, rest) = match tok.split_once(':') {
        Some((w, r)) => (w, Some(r)),
        None => (tok, None),
    };
    Some(match (word, rest) {
        ("tie", None) => Event::Tie { door: None },
        ("tie", Some(d)) => Event::Tie {
            door: Some(num(d)?),
        },
        ("untie", None) => Event::Untie,
        ("drop", None) => Event::Drop,
        ("pickup", None) => Event::PickUp,
        ("place", None) => Event::PlaceMarker,
        ("take", None) => Event::TakeMarker,
        ("confirm", None) => Event::Confirm,
        ("done", None) => Event::Done,
        ("note", Some(r)) => Event::Note { text: unescape(r)? },
        ("refused", Some(d)) => Event::Refused { door: num(d)? },
        ("knot", Some(r)) => match r.split_once('@') {
            Some((id, d)) => Event::Knot {
                id: num(id)?,
                door: Some(num(d)?),
            },
            None => Event::Knot {
                id: num(r)?,
                door: None,
            },
        },
        ("explore", Some(r)) => Event::Explore { e: half(r)? },
        ("test", Some(r)) => {
            let (ko, r) = r.split_once(':')?;
            let (k, of) = ko.split_once('/')?;
            let (h, path) = r.split_once(':')?;
            let path = if path.is_empty() {
                Vec::new()
            } else {
                path.split(',').map(num).collect::<Option<Vec<u32>>>()?
            };
            Event::Test {
                k: num(k)?,
                of: num(of)?,
                h: half(h)?,
                path,
            }
        }
        ("reject", Some(r)) => {
            let (c, after) = r.split_once('@')?;
            let case = match c {
                "early" => Case::StringEarly,
                "end" => Case::WrongEnd,
                "nodoor" => Case::NoDoor,
                "degree" => Case::Degree,
                _ => return None,
            };
            Event::Reject {
                case,
                after: num(after)?,
            }
        }
        ("visit", Some(v)) => Event::Visit { v: num(v)? },
        ("nonloop", Some(d)) => Event::NonLoop { degree: num(d)? },
        ("loop", Some(r)) => {
            let (e, other) = r.split_once('=')?;
            Event::Loop {
                e: half(e)?,
                other: half(other)?,
            }
        }
        ("recognise", Some(v)) => Event::Recognise { v: num(v)? },
        ("defer", Some(r)) => Event::Defer { e: half(r)? },
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all() -> Vec<Event> {
        let h = Half { v: 3, door: 1 };
        let o = Half { v: 0, door: 2 };
        let mut v = Vec::new();
        for intent in Intent::ALL {
            v.push(Event::Go { door: 12, intent });
        }
        v.extend([
            Event::Rewind { door: 0 },
            Event::Refused { door: 4 },
            Event::Tie { door: None },
            Event::Tie { door: Some(2) },
            Event::Untie,
            Event::Drop,
            Event::PickUp,
            Event::Knot { id: 7, door: None },
            Event::Knot {
                id: 8,
                door: Some(0),
            },
            Event::Explore { e: h },
            Event::Test {
                k: 1,
                of: 4,
                h,
                path: vec![1, 0, 3],
            },
            Event::Test {
                k: 2,
                of: 4,
                h: o,
                path: vec![],
            },
            Event::Reject {
                case: Case::StringEarly,
                after: 0,
            },
            Event::Reject {
                case: Case::WrongEnd,
                after: 3,
            },
            Event::Reject {
                case: Case::NoDoor,
                after: 2,
            },
            Event::Confirm,
            Event::Visit { v: 5 },
            Event::NonLoop { degree: 4 },
            Event::Loop { e: h, other: o },
            Event::Recognise { v: 2 },
            Event::Defer { e: h },
            Event::Done,
        ]);
        v
    }

    #[test]
    fn every_event_round_trips() {
        for e in all() {
            let t = token(&e);
            assert!(!t.contains(char::is_whitespace), "{t}");
            assert_eq!(parse_token(&t), Some(e.clone()), "{t}");
        }
    }

    #[test]
    fn tokens_are_distinct() {
        let tokens: std::collections::HashSet<_> = all().iter().map(token).collect();
        assert_eq!(tokens.len(), all().len());
    }

    #[test]
    fn lines_round_trip_and_break_at_explore() {
        let mut events = all();
        events.extend((0..200).map(|i| Event::Go {
            door: i % 5,
            intent: Intent::Validate,
        }));
        let lines = lines(&events);
        assert!(lines.iter().skip(1).any(|l| l.starts_with("explore:")));
        assert!(lines.iter().all(|l| l.split(' ').count() <= PER_LINE));
        let mut back = Vec::new();
        for l in &lines {
            parse_line(l, &mut back).unwrap();
        }
        assert_eq!(back, events);
    }

    #[test]
    fn bad_tokens_are_refused_with_their_offset() {
        for bad in [
            "x3",
            "e",
            "e+3",
            "e-1",
            "t99999999999",
            "tie:",
            "knot:1@",
            "test:1/2:3.0",
            "loop:1.0",
            "reject:maybe@1",
            "explore:1",
            "done:1",
            "gw",
            "é3",
        ] {
            assert_eq!(parse_token(bad), None, "{bad}");
        }
        let mut out = Vec::new();
        let err = parse_line("t0  t1 zz9 t2", &mut out).unwrap_err();
        assert_eq!(err.offset, 7);
        assert!(err.message.contains("zz9"));
    }
}
