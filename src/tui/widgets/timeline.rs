//! The run as a bar: where the stepper stands, marks at augmentations.

use crate::tui::app::App;
use crate::tui::style;
use crate::tui::widgets::header::play_state;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let more = if app.running() { "…" } else { "" };
    let info = format!(
        " step {} / {}{more} · {}",
        app.step(),
        app.total(),
        play_state(app)
    );
    // The bar's width must not depend on the current step or speed, or every
    // mark would jump when the step number gains a digit: room is kept for
    // the widest label the run can show.
    let widest = label_width(app.total());
    let info = format!("{info:<widest$}");
    let width = bar_width(app, area);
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
    for &(step, is_loop) in &app.augmentation_marks {
        let col = (step * (width - 1) / total).min(width - 1);
        let glyph = if is_loop { 'L' } else { 'n' };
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
        // The legend starts under the label, two cells past the last mark.
        Line::from(vec![
            Span::raw(" "),
            Span::styled(marks, style::dim()),
            Span::raw("  "),
            Span::styled(LEGEND, style::dim()),
        ]),
    ];
    Paragraph::new(lines).render(area, buf);
}

const LEGEND: &str = "L = loop · n = new vertex";

/// The widest label a run of `total` crossings shows: the step at its most
/// digits, the "…" of a live run (kept when it ends, so nothing shifts),
/// the widest play state and speed.
fn label_width(total: usize) -> usize {
    let digits = total.to_string().len();
    let fastest = crate::tui::app::SPEEDS.last().copied().unwrap_or(1);
    let state = format!("▶ playing {fastest}/s").chars().count();
    let label = 6 + digits + 3 + digits + 1 + 3 + state;
    label.max(LEGEND.chars().count() + 1)
}

/// The bar's width in cells within `area`, as `render` draws it, so a click
/// can be mapped back to a step.
pub fn bar_width(app: &App, area: Rect) -> usize {
    let widest = label_width(app.total());
    usize::from(area.width).saturating_sub(widest + 2).max(10)
}
