//! Finding things in trace text for error messages: a top-level field, or the
//! token of event i. Only run when something is wrong, so it rescans freely.

use crate::ron_text::{self, Kind};
pub use crate::ron_text::{line_col, offset_of};

/// What the scanner found: top-level fields of `Trace(...)` and the string
/// literals of its `events` list (their content's byte range).
struct Layout {
    fields: Vec<(String, usize)>,
    strings: Vec<(usize, usize)>,
}

fn scan(text: &str) -> Layout {
    let fields: Vec<(String, usize)> = ron_text::fields(text)
        .filter(|(t, _)| t.depth == 1)
        .map(|(t, name)| (name.to_string(), t.start))
        .collect();
    // The string literals inside the top-level `events: [...]` list.
    let mut strings = Vec::new();
    if let Some(&(_, at)) = fields.iter().find(|(n, _)| n == "events") {
        let after = ron_text::tokens(text)
            .skip_while(|t| t.start <= at)
            .skip_while(|t| t.kind == Kind::Colon);
        for t in after {
            match t.kind {
                Kind::Str if t.depth == 2 => strings.push((t.start, t.end)),
                Kind::Close if t.depth <= 1 => break,
                _ => {}
            }
        }
    }
    Layout { fields, strings }
}

/// Where top-level field `name` of the trace is written.
pub fn field(text: &str, name: &str) -> Option<(usize, usize)> {
    let layout = scan(text);
    let &(_, at) = layout.fields.iter().find(|(n, _)| n == name)?;
    Some(line_col(text, at))
}

/// Where the token of event `index` is written.
pub fn locate_event(text: &str, index: u64) -> Option<(usize, usize)> {
    let layout = scan(text);
    let mut left = index;
    for &(start, end) in &layout.strings {
        let line = &text[start..end];
        let base = line.as_ptr() as usize;
        for tok in line.split_ascii_whitespace() {
            if left == 0 {
                return Some(line_col(text, start + (tok.as_ptr() as usize - base)));
            }
            left -= 1;
        }
    }
    None
}

/// Where byte `offset` of events line `line` (0-based) is written.
pub fn locate_in_line(text: &str, line: usize, offset: usize) -> Option<(usize, usize)> {
    let layout = scan(text);
    let &(start, _) = layout.strings.get(line)?;
    Some(line_col(text, start + offset))
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "// c\nTrace(\n    format: 1,\n    name: \"a(b\\\"\",\n    events: [\n        \"t0 t1\",\n        \"e2  done\",\n    ],\n    summary: S(x: 1),\n)\n";

    #[test]
    fn finds_fields_and_tokens() {
        assert_eq!(field(TEXT, "format"), Some((3, 5)));
        assert_eq!(field(TEXT, "summary"), Some((9, 5)));
        assert_eq!(field(TEXT, "x"), None);
        assert_eq!(locate_event(TEXT, 0), Some((6, 10)));
        assert_eq!(locate_event(TEXT, 1), Some((6, 13)));
        assert_eq!(locate_event(TEXT, 3), Some((7, 14)));
        assert_eq!(locate_event(TEXT, 4), None);
        assert_eq!(locate_in_line(TEXT, 1, 4), Some((7, 14)));
        for offset in [0, 5, 30, TEXT.len()] {
            let (l, c) = line_col(TEXT, offset);
            assert_eq!(offset_of(TEXT, l, c), offset);
        }
    }
}
