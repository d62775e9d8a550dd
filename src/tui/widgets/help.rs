//! The `?` overlay: the keys, what a step is, and what the glyphs mean. It
//! scrolls (↑/↓, PgUp/PgDn) when the terminal is too short for all of it.

use super::keys::{self, Key};
use crate::tui::app::App;
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget};

/// The overlay's width at most; narrower terminals get all their width.
const WIDTH: u16 = 78;
/// The key column.
const KEY_COLUMN: usize = 15;

const NOTES: &[&str] = &[
    "A step is one edge crossing. \"step k / N\" counts crossings, the same total \
     that `clew run` and `clew trace info` report (… while a live run is still \
     going). Step k shows crossing k and everything it led to (a rejection, an \
     augmentation); step 0 what comes before the first crossing. `clew trace at \
     FILE k` prints the same step.",
    "Hypothesis: e = (v_k, a) is the edge under exploration and v_u its far end, \
     not yet known. h' is the hypothesis under test: the vertex of S that v_u is \
     supposed to be. For most algorithms it is a half-edge (v'_k, b) of U, \"v_u is \
     v'_k, entered by its door b\"; the touring robots (movable-epsilon, \
     movable-epsilon+, marker) name a vertex only. The test walks its path and \
     either rejects h' (cases 1, 2, 4) or confirms it (case 3: a loop \
     augmentation). When every h' is rejected, v_u is a new vertex (non-loop).",
    "Doors: \"door 2\" is the robot's own relative door, counted clockwise from the \
     door it came in by; \"(v3, 1)\" is door 1 of vertex v3 of its map S.",
    "World: R robot, ● vertex in S, ○ unknown, solid edges explored, dashed in U, \
     █ the string (T tied end, F free end lying, * knot), e the edge under \
     exploration, h the hypothesised vertex and its test path, ? a vertex visited \
     to look for the string.",
    "Senses shows only what the robot senses where it stands, in its own doors, \
     numbered clockwise from the door it came in by.",
];

/// The overlay's lines at `width` cells inside its frame: wrapped, each
/// continuation indented like the line it continues.
fn lines(keys: &[Key], notes: &[&str], width: usize) -> Vec<Line<'static>> {
    let mut out = Vec::new();
    for k in keys {
        let room = width.saturating_sub(KEY_COLUMN + 1).max(10);
        let mut head = Some(format!(" {:<w$}", k.keys, w = KEY_COLUMN - 1));
        // A key name wider than its column gets a line to itself.
        if k.keys.chars().count() >= KEY_COLUMN - 1 {
            out.push(Line::styled(head.take().unwrap_or_default(), style::bold()));
        }
        for piece in super::wrap(k.what, room) {
            let lead = head.take().unwrap_or_else(|| " ".repeat(KEY_COLUMN));
            out.push(Line::from(vec![
                Span::styled(lead, style::bold()),
                Span::raw(piece),
            ]));
        }
    }
    for text in notes {
        out.push(Line::raw(""));
        for piece in super::wrap(text, width.saturating_sub(2).max(10)) {
            out.push(Line::raw(format!(" {piece}")));
        }
    }
    out
}

/// How far the help can scroll at the smallest screen, the most it ever
/// can: the app keeps its scroll within this.
pub fn max_scroll() -> usize {
    max_scroll_of(keys::STEPPER, NOTES)
}

pub(crate) fn max_scroll_of(keys: &[Key], notes: &[&str]) -> usize {
    let inner_w = usize::from(WIDTH.min(crate::tui::MIN_WIDTH - 2) - 2);
    let inner_h = usize::from(crate::tui::MIN_HEIGHT - 2 - 2);
    lines(keys, notes, inner_w).len().saturating_sub(inner_h)
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    overlay("Help", keys::STEPPER, NOTES, app.help_scroll, area, buf);
}

/// Draws a help overlay of `keys` and `notes` over `area`, scrolled down by
/// `scroll` lines (clamped to what there is).
pub(crate) fn overlay(
    name: &str,
    keys: &[Key],
    notes: &[&str],
    scroll: usize,
    area: Rect,
    buf: &mut Buffer,
) {
    let width = WIDTH.min(area.width);
    let text = lines(keys, notes, usize::from(width.saturating_sub(2)));
    let height = (text.len() as u16 + 2).min(area.height);
    let [area] = Layout::horizontal([Constraint::Length(width)])
        .flex(Flex::Center)
        .areas(area);
    let [area] = Layout::vertical([Constraint::Length(height)])
        .flex(Flex::Center)
        .areas(area);
    Clear.render(area, buf);
    let rows = usize::from(height.saturating_sub(2));
    let top = scroll.min(text.len().saturating_sub(rows));
    let more = text.len() > rows;
    let title = if more {
        format!("{name} · ↑/↓ PgUp/PgDn scroll · ? or Esc closes")
    } else {
        format!("{name} · keys and glyphs (? or Esc closes)")
    };
    let mut block = super::panel_fit(&[title.as_str(), name], width);
    if more {
        block = block.title_bottom(Line::styled(
            format!(
                " lines {}-{} of {} ",
                top + 1,
                (top + rows).min(text.len()),
                text.len()
            ),
            style::bold(),
        ));
    }
    let shown: Vec<Line> = text.into_iter().skip(top).take(rows).collect();
    Paragraph::new(shown).block(block).render(area, buf);
}
