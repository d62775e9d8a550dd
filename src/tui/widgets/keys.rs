//! Every key, in one table per screen: the help overlay lists them all and
//! the key line along the bottom the ones with a short name, so the two
//! never disagree.

use crate::tui::app::{App, Mode};
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

pub struct Key {
    /// The keys as the help writes them.
    pub keys: &'static str,
    /// What they do, in full.
    pub what: &'static str,
    /// On the key line: the keys and a word or two, in table order as far
    /// as they fit (the last two always show).
    pub line: Option<(&'static str, &'static str)>,
}

const fn key(keys: &'static str, what: &'static str) -> Key {
    Key {
        keys,
        what,
        line: None,
    }
}

const fn shown(
    keys: &'static str,
    what: &'static str,
    tag: &'static str,
    word: &'static str,
) -> Key {
    Key {
        keys,
        what,
        line: Some((tag, word)),
    }
}

/// The stepper's keys.
pub const STEPPER: &[Key] = &[
    shown("Space", "play or pause", "space", "play"),
    shown("→ or l", "one crossing forward", "←/→", "step"),
    key("← or h", "one crossing back (instant)"),
    shown(
        "] and [",
        "next / previous hypothesis result or augmentation",
        "[ ]",
        "event",
    ),
    shown("} and {", "next / previous augmentation", "{ }", "aug"),
    key("Home, End", "the start, the last step so far"),
    shown("g N Enter", "go to step N", "g", "go to"),
    shown(
        "+ and -",
        "play faster / slower (crossings per second)",
        "+/-",
        "speed",
    ),
    shown(
        "Tab",
        "world pane: ground truth / the robot's map S",
        "Tab",
        "view",
    ),
    shown(
        "p",
        "pseudocode, the current line lit (in place of Senses)",
        "p",
        "code",
    ),
    shown(
        "s",
        "save the run as a trace (.ron) in the current directory, or the one \
         given by --save-dir; never over a file. A replay is its file already",
        "s",
        "save",
    ),
    key(
        "S",
        "the same, gzipped (.ron.gz); --save-gzip makes s do this",
    ),
    shown("z and Z", "zoom the world in / out", "z/Z", "zoom"),
    key("Shift+arrows, H J K L", "pan the world"),
    key("f", "keep the robot centred while zoomed (on at first)"),
    shown("n", "vertex labels on / off", "n", "labels"),
    shown(
        "i N Enter",
        "inspect map vertex vN: what the robot knows of it",
        "i",
        "inspect",
    ),
    key(
        "↑ ↓ PgUp PgDn",
        "scroll the log back and forth (this help, while it is open)",
    ),
    key(
        "mouse",
        "click the timeline to seek; the wheel scrolls the log, or zooms over \
         the world; drag pans the world; click a vertex to inspect it",
    ),
    shown("?", "this help (Esc closes it)", "?", "help"),
    shown("q, Esc", "quit", "q", "quit"),
];

/// `clew compare`'s keys.
pub const COMPARE: &[Key] = &[
    shown(
        "Space",
        "play or pause both, crossing by crossing",
        "space",
        "play",
    ),
    shown(
        "→ or l",
        "one crossing forward on each side",
        "←/→",
        "step both",
    ),
    key("← or h", "one crossing back on each side"),
    shown(
        "} and {",
        "both to just after their next / previous augmentation k",
        "{ }",
        "augmentation k",
    ),
    shown(
        "] and [",
        "each side to its next / previous hypothesis result",
        "[ ]",
        "event",
    ),
    key("Home, End", "both to the start, to the end"),
    shown(
        "p",
        "pseudocode of both algorithms in place of the worlds",
        "p",
        "code",
    ),
    shown(
        "s",
        "save both runs as traces (.ron) in the current directory, or the one \
         given by --save-dir (clew replay opens each)",
        "s",
        "save",
    ),
    key("S", "the same, gzipped (.ron.gz)"),
    shown("g N Enter", "both to step N", "g", "go to"),
    shown(
        "+ and -",
        "play faster / slower (crossings per second)",
        "+/-",
        "speed",
    ),
    shown(
        "Tab",
        "world panes: ground truth / the robot's map S",
        "Tab",
        "view",
    ),
    key("↑ ↓ PgUp PgDn", "scroll this help, while it is open"),
    shown("?", "this help (Esc closes it)", "?", "help"),
    shown("q, Esc", "quit", "q", "quit"),
];

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let line = match app.mode() {
        Mode::GoTo(digits) => Line::from(vec![
            Span::styled(" go to step: ", style::bold()),
            Span::styled(format!("{digits}_"), style::touched()),
            Span::raw(format!(
                "   (0 to {}; Enter goes, Esc cancels)",
                app.total()
            )),
        ]),
        Mode::Inspect(digits) => Line::from(vec![
            Span::styled(" inspect map vertex: v", style::bold()),
            Span::styled(format!("{digits}_"), style::touched()),
            Span::raw(format!(
                "   (v0 to v{}; Enter shows it, Esc cancels)",
                app.observer().map().n().saturating_sub(1)
            )),
        ]),
        Mode::Normal => line(STEPPER, area.width),
    };
    Paragraph::new(line).render(area, buf);
}

/// The keys of `keys` that have a short name, on one line of `width` cells:
/// as many as fit, in order; the last two (help and quit) always show.
pub(crate) fn line(keys: &[Key], width: u16) -> Line<'static> {
    let keys: Vec<(&str, &str)> = keys.iter().filter_map(|k| k.line).collect();
    let (head, tail) = keys.split_at(keys.len().saturating_sub(2));
    let cells = |(k, w): &(&str, &str)| k.chars().count() + w.chars().count() + 4;
    let mut room = usize::from(width).saturating_sub(1 + tail.iter().map(cells).sum::<usize>());
    let mut chosen: Vec<&(&str, &str)> = Vec::new();
    for k in head {
        if cells(k) > room {
            break;
        }
        room -= cells(k);
        chosen.push(k);
    }
    chosen.extend(tail);
    let mut spans = vec![Span::raw(" ")];
    for (i, (key, what)) in chosen.into_iter().enumerate() {
        if i > 0 {
            spans.push(Span::styled(" · ", style::dim()));
        }
        spans.push(Span::styled(*key, style::bold()));
        spans.push(Span::raw(format!(" {what}")));
    }
    Line::from(spans)
}
