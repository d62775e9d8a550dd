//! The run as a bar: where the stepper stands, marks at augmentations.

use crate::tui::app::App;
use crate::tui::style;
use crate::tui::widgets::header::play_state;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let info = format!(
        " step {} / {}{} · {}",
        app.step(),
        app.total(),
        if app.running() { "…" } else { "" },
        play_state(app)
    );
    let width = usize::from(area.width)
        .saturating_sub(info.chars().count() + 2)
        .max(10);
    let total = app.total().max(1);
    let cursor = (app.step() * (width - 1) / total).min(width - 1);
    let bar: String = (0..width)
        .map(|i| match i.cmp(&cursor) {
            std::cmp::Ordering::Less => '█',
            std::cmp::Ordering::Equal => '┃',
            std::cmp::Ordering::Greater => '░',
        })
        .collect();
    // A loop augmentation (`L`) outranks a new vertex (`n`) in a shared column.
    let mut marks = vec![' '; width];
    let timeline = app.timeline();
    for &p in &app.augmentations {
        let step = timeline.crossings_within(p);
        let col = (step * (width - 1) / total).min(width - 1);
        let glyph = match timeline.events()[p - 1] {
            crate::event::Event::Loop { .. } => 'L',
            _ => 'n',
        };
        if marks[col] != 'L' {
            marks[col] = glyph;
        }
    }
    let marks: String = marks.into_iter().collect();
    let lines = vec![
        Line::from(vec![
            Span::raw("▕"),
            Span::raw(bar),
            Span::raw("▏"),
            Span::styled(info, style::bold()),
        ]),
        Line::from(vec![
            Span::raw(" "),
            Span::styled(marks, style::dim()),
            Span::raw(" "),
            Span::styled("L loop · n new vertex", style::dim()),
        ]),
    ];
    Paragraph::new(lines).render(area, buf);
}

/// The bar's width in cells within `area`, as `render` draws it, so a click
/// can be mapped back to a step.
pub fn bar_width(app: &App, area: Rect) -> usize {
    let info = format!(
        " step {} / {}{} · {}",
        app.step(),
        app.total(),
        if app.running() { "…" } else { "" },
        play_state(app)
    );
    usize::from(area.width)
        .saturating_sub(info.chars().count() + 2)
        .max(10)
}
