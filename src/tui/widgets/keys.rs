//! The key line, or the step number being typed after `g`.

use crate::tui::app::{App, Mode};
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

const KEYS: &[(&str, &str)] = &[
    ("space", "play"),
    ("←/→", "step"),
    ("[ ]", "event"),
    ("{ }", "aug"),
    ("g", "go to"),
    ("+/-", "speed"),
    ("Tab", "view"),
    ("s", "save"),
    ("p", "code"),
    ("?", "help"),
    ("q", "quit"),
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
        Mode::Normal => line(KEYS, area.width),
    };
    Paragraph::new(line).render(area, buf);
}

/// `keys` (key, what it does) on one line of `width` cells: as many as fit,
/// in order; the last two (help and quit) always show.
pub(crate) fn line(keys: &[(&'static str, &'static str)], width: u16) -> Line<'static> {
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
