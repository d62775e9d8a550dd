//! The recent events in words, the current one marked; ↑/↓ scroll back.

use crate::replay::narrate_for;
use crate::tui::app::App;
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let rows = usize::from(area.height.saturating_sub(2));
    let pos = app.position();
    let end = pos.saturating_sub(app.log_scroll);
    let start = end.saturating_sub(rows);
    let timeline = app.timeline();
    let mut before = timeline.at(start);
    let width = usize::from(area.width.saturating_sub(2));
    // The step column is as wide as the run's last step, so no line is
    // pushed past the border by a step number of more digits.
    let digits = app.total().to_string().len().max(6);
    let text_width = width.saturating_sub(digits + 2).max(10);
    let mut lines = Vec::with_capacity(rows);
    for i in start..end {
        let event = &timeline.event(i);
        let text = narrate_for(event, &before, app.run.choice.name());
        before
            .apply(event)
            .expect("events were checked when they were pushed");
        let step = timeline.crossings_within(i + 1);
        let current = i + 1 == pos;
        let marker = if current { "▸" } else { " " };
        let st = if current {
            style::touched()
        } else if event.is_crossing() {
            style::dim()
        } else {
            Style::new()
        };
        for (j, chunk) in super::wrap(&text, text_width).into_iter().enumerate() {
            let head = if j == 0 {
                format!("{marker}{step:>digits$} ")
            } else {
                " ".repeat(digits + 2)
            };
            lines.push(Line::from(Span::styled(head + &chunk, st)));
        }
    }
    // Keep the newest lines that fit.
    let lines: Vec<Line> = lines.split_off(lines.len().saturating_sub(rows));
    let mut lines = lines;
    if lines.is_empty() {
        lines.push(Line::styled("  (nothing has happened yet)", style::dim()));
    }
    let titles = if app.log_scroll > 0 {
        vec![
            format!("Log · {} back (↓ returns)", app.log_scroll),
            format!("Log · {} back", app.log_scroll),
        ]
    } else {
        vec![
            "Log · step, event (↑ scrolls back)".to_string(),
            "Log · ↑ scrolls back".to_string(),
        ]
    };
    let titles: Vec<&str> = titles.iter().map(String::as_str).chain(["Log"]).collect();
    Paragraph::new(lines)
        .block(super::panel_fit(&titles, area.width))
        .render(area, buf);
}
