//! What the robot senses where it stands, in its own relative doors. Only
//! `Body`'s sensing methods are read here (the same ones a `Robot` offers an
//! algorithm): no vertex id, no port, no position.

use crate::tui::app::App;
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget, Wrap};

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let body = app.observer().body();
    let degree = body.degree();
    let reference = if body.costs().total() == 0 {
        "start reference"
    } else {
        "entry door"
    };
    let mut lines = vec![Line::from(format!(
        "degree {degree} · door 0 = {reference}, clockwise"
    ))];
    let mut doors = Vec::new();
    for d in 0..degree.min(24) {
        let segs = body.segments(d);
        doors.push(Span::raw(format!("{d}")));
        if segs > 0 {
            doors.push(Span::styled(
                if segs == 1 {
                    "═".to_string()
                } else {
                    format!("═{segs}")
                },
                Style::new().fg(style::STRING),
            ));
        }
        doors.push(Span::raw("  "));
    }
    if degree > 24 {
        doors.push(Span::raw(format!("… {} more", degree - 24)));
    }
    lines.push(Line::from(doors));
    if app.run.choice.algorithm.pebble {
        // A vertex marker: all the robot senses of it is whether it lies here.
        lines.push(Line::from(if body.marker_here() {
            Span::styled("the marker lies here", Style::new().fg(style::STRING))
        } else if body.carries_marker() {
            Span::raw("the marker is in hand")
        } else {
            Span::raw("no marker here")
        }));
    } else {
        string_lines(app, &mut lines);
    }
    Paragraph::new(lines)
        .wrap(Wrap { trim: false })
        .block(super::panel_fit(
            &["Senses · the robot's own view", "Senses"],
            area.width,
        ))
        .render(area, buf);
}

/// The string's ends and the knots here.
fn string_lines(app: &App, lines: &mut Vec<Line<'static>>) {
    let body = app.observer().body();
    let door = |d: Option<usize>| {
        d.map(|d| format!("door {d}"))
            .unwrap_or_else(|| "no door".into())
    };
    lines.push(Line::from(match body.tied_here() {
        Some(Some(d)) => format!("tied end here, pointing at door {d}"),
        Some(None) => "tied end here".into(),
        None => "tied end not here".into(),
    }));
    lines.push(Line::from(match (body.free_end_here(), body.holding()) {
        (Some(d), true) => format!("free end in hand, last segment by {}", door(d)),
        (Some(d), false) => format!("free end lying here, last segment by {}", door(d)),
        (None, true) => "string in hand".into(),
        (None, false) => "no free end here".into(),
    }));
    let knots = body.knots_here();
    lines.push(Line::from(if knots.is_empty() {
        "knots: none".to_string()
    } else {
        let list: Vec<String> = knots
            .iter()
            .take(6)
            .map(|(id, d)| match d {
                Some(d) => format!("#{id} by door {d}"),
                None => format!("#{id} plain"),
            })
            .collect();
        format!("knots: {}", list.join(", "))
    }));
}
