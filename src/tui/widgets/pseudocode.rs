//! The running algorithm's pseudocode, the line the last event executes
//! highlighted (`p` shows or hides it). Which line is decided in the library
//! (`replay::pseudocode`), from the event stream alone.

use crate::replay::pseudocode::{self, Span};
use crate::tui::app::App;
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget};

/// The highlighted lines at the app's position.
pub fn current(app: &App) -> Option<Span> {
    let events = app.timeline().prefix(app.position());
    pseudocode::current(app.run.choice.name(), &events, app.observer())
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let listing = pseudocode::listing(app.run.choice.name());
    let span = current(app);
    let width = usize::from(area.width.saturating_sub(2)).max(12);
    let mut lines: Vec<Line> = super::wrap(listing.title, width)
        .into_iter()
        .map(|l| Line::styled(l, style::dim()))
        .collect();
    let mut first_lit = None;
    let mut number = 0;
    for row in listing.rows {
        if let Some(k) = row.number {
            number = k;
        }
        let lit = span.is_some_and(|s| s.contains(number));
        let head = match row.number {
            Some(k) => format!("{k:>2} "),
            None => "   ".to_string(),
        };
        let indent = "  ".repeat(usize::from(row.indent));
        let room = width.saturating_sub(head.len() + indent.len()).max(8);
        for (i, piece) in super::wrap(row.text, room).into_iter().enumerate() {
            let head = if i == 0 {
                head.clone()
            } else {
                "   ".to_string()
            };
            let extra = if i == 0 { "" } else { "  " };
            let text = format!("{head}{indent}{extra}{piece}");
            if lit && first_lit.is_none() {
                first_lit = Some(lines.len());
            }
            lines.push(if lit {
                Line::styled(format!("{text:<width$}"), style::touched())
            } else {
                Line::raw(text)
            });
        }
    }
    // Keep the highlighted line in view when the listing is taller than the pane.
    let rows = usize::from(area.height.saturating_sub(2));
    let skip = match first_lit {
        Some(at) if lines.len() > rows && at + 2 > rows => {
            (at + 3).saturating_sub(rows).min(lines.len() - rows)
        }
        _ => 0,
    };
    let lines: Vec<Line> = lines.into_iter().skip(skip).collect();
    let numbering = if listing.paper {
        "the paper's numbering"
    } else {
        "clew's numbering"
    };
    let full = format!("Pseudocode · {numbering} · p hides");
    let shorter = format!("Pseudocode · {numbering}");
    let mut block = super::panel_fit(
        &[&full, &shorter, "Pseudocode · p hides", "Pseudocode"],
        area.width,
    );
    if let Some(s) = span {
        let which = if s.first == s.last {
            format!(" line {} ", s.first)
        } else {
            format!(" lines {}-{} ", s.first, s.last)
        };
        block = block.title_bottom(Line::styled(which, style::bold()));
    }
    Paragraph::new(lines).block(block).render(area, buf);
}
