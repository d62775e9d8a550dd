//! One vertex of S as the robot knows it (a click or `i N Enter`): its doors,
//! which are in U, and the hypotheses that named it so far. Only the map and
//! the robot-side events, never the world.

use crate::algo::Door;
use crate::event::Event;
use crate::tui::app::App;
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget, Wrap};

/// Hypotheses listed at most: the latest ones.
const SHOWN: usize = 8;

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let Some(v) = app.inspected() else { return };
    let obs = app.observer();
    let map = obs.map();
    let act = obs.activity();
    let mut lines = Vec::new();
    let doors: Vec<Door> = map.doors(v).copied().collect();
    let open = doors.iter().filter(|d| !matches!(d, Door::To(_))).count();
    lines.push(Line::from(format!(
        "{} {} · {} in U",
        doors.len(),
        if doors.len() == 1 { "door" } else { "doors" },
        open
    )));
    let mut spans = Vec::new();
    for (i, d) in doors.iter().enumerate() {
        let (text, style) = match d {
            Door::To(t) => (
                format!("{i}→(v{},{}) ", t.v, t.door),
                ratatui::style::Style::new(),
            ),
            Door::Open => (format!("{i}:U "), style::dim()),
            Door::Taken => (format!("{i}:e "), style::bold().fg(style::EDGE_E)),
        };
        spans.push(Span::styled(text, style));
    }
    lines.push(Line::from(spans));
    // The hypotheses that named v, with their outcome where it is known.
    let events = app.timeline().events().iter(0..app.position());
    // A test's outcome follows it before the next test starts, so an open
    // test is always the latest one named.
    let mut named: std::collections::VecDeque<String> = Default::default();
    let mut open = false;
    let mut total = 0usize;
    for e in events {
        match &e {
            Event::Test { k, of, h, .. } => {
                open = h.v as usize == v;
                if open {
                    total += 1;
                    if named.len() == SHOWN {
                        named.pop_front();
                    }
                    named.push_back(format!("h{k} of {of} = (v{}, door {})", h.v, h.door));
                }
            }
            Event::Reject { .. } | Event::Confirm if open => {
                open = false;
                if let Some(last) = named.back_mut() {
                    last.push_str(if matches!(e, Event::Confirm) {
                        ": confirmed"
                    } else {
                        ": rejected"
                    });
                }
            }
            _ => {}
        }
    }
    lines.push(Line::styled(
        match total {
            0 => "no hypothesis has named it".to_string(),
            1 => "1 hypothesis named it:".to_string(),
            n => format!("{n} hypotheses named it (latest last):"),
        },
        style::dim(),
    ));
    for n in &named {
        lines.push(Line::from(format!(" {n}")));
    }
    if act.hypothesis.as_ref().is_some_and(|h| h.h.v as usize == v) {
        lines.push(Line::styled(
            " (under test now)",
            style::bold().fg(style::TEST),
        ));
    }
    Paragraph::new(lines)
        .wrap(Wrap { trim: false })
        .block(super::panel_owned(format!(
            "v{v} · what the robot knows (Esc closes)"
        )))
        .render(area, buf);
}
