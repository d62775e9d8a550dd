//! The status message (what the last key did, or why it could not). It sits
//! in the bottom border when it fits there and otherwise wraps onto rows of
//! its own just above it, so a message is never cut.

use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

/// The status as a bottom-border title of a frame `width` cells wide, when
/// it fits there whole.
pub fn title(status: Option<&str>, width: u16) -> Option<Line<'static>> {
    let status = status?;
    (status.chars().count() + 4 <= usize::from(width))
        .then(|| Line::from(Span::styled(format!(" {status} "), style::bold())))
}

/// The rows the status needs inside a frame `width` cells wide: none when it
/// fits in the border (or there is none).
pub fn rows(status: Option<&str>, width: u16) -> u16 {
    match status {
        Some(s) if title(Some(s), width).is_none() => {
            lines(s, width.saturating_sub(2)).len() as u16
        }
        _ => 0,
    }
}

fn lines(status: &str, width: u16) -> Vec<String> {
    super::wrap(status, usize::from(width.saturating_sub(1)))
}

/// Draws the status into the rows [`rows`] asked for.
pub fn render(status: Option<&str>, area: Rect, buf: &mut Buffer) {
    let Some(status) = status else { return };
    let text: Vec<Line> = lines(status, area.width)
        .into_iter()
        .map(|l| Line::styled(format!(" {l}"), style::bold()))
        .collect();
    Paragraph::new(text).render(area, buf);
}
