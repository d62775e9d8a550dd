//! S and U, with the entries the current step touches highlighted.

use crate::event::{Event, Half};
use crate::replay::count;
use crate::tui::app::App;
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

fn short(h: Half) -> String {
    format!("(v{},{})", h.v, h.door)
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let obs = app.observer();
    let map = obs.map();
    let act = obs.activity();
    let width = usize::from(area.width.saturating_sub(2));
    let rows = usize::from(area.height.saturating_sub(2));
    let (vertices, edges) = (
        count(map.n() as u64, "vertex", "vertices"),
        count(map.m() as u64, "edge", "edges"),
    );
    let one = format!("S  {vertices} · {edges}");
    let mut lines = if one.chars().count() <= width {
        vec![Line::from(one)]
    } else {
        vec![
            Line::from(format!("S  {vertices}")),
            Line::from(format!("   {edges}")),
        ]
    };
    lines.push(Line::from(format!(
        "U  {}",
        count(map.u_len() as u64, "half-edge", "half-edges")
    )));
    // What the last event touched.
    let mut touched: Vec<Half> = Vec::new();
    match obs.last_event() {
        Some(Event::Test { h, .. }) => touched.push(*h),
        Some(Event::NonLoop { .. }) => {
            let v = map.n() - 1;
            touched.extend(map.open_doors(v).map(|d| Half::new(v, d)));
        }
        Some(Event::Visit { v }) => {
            let v = *v as usize;
            touched.extend(map.open_doors(v).map(|d| Half::new(v, d)));
        }
        Some(Event::Loop { e, other }) => {
            lines.push(Line::from(vec![
                Span::raw("joined "),
                Span::styled(
                    format!("▸{} ~ {}", short(*e), short(*other)),
                    style::touched(),
                ),
            ]));
        }
        _ => {}
    }
    let mut spans: Vec<Span> = Vec::new();
    let mut line_len = 0;
    let mut push = |lines: &mut Vec<Line>, text: String, st: Style| {
        let len = text.chars().count() + 1;
        if line_len + len > width && !spans.is_empty() {
            lines.push(Line::from(std::mem::take(&mut spans)));
            line_len = 0;
        }
        line_len += len;
        spans.push(Span::styled(text, st));
        spans.push(Span::raw(" "));
    };
    if let Some(e) = act.e {
        push(
            &mut lines,
            format!("e{}", short(e)),
            style::touched().fg(style::EDGE_E),
        );
    }
    let hypothesis = act.hypothesis.as_ref().map(|h| h.h);
    let budget = rows.saturating_sub(lines.len()) * width / 7 + 1;
    let mut shown = 0;
    for h in map.u() {
        if shown >= budget {
            break;
        }
        shown += 1;
        let hit = touched.contains(&h);
        let mut st = if hit { style::touched() } else { Style::new() };
        if hypothesis == Some(h) {
            st = st
                .fg(style::TEST)
                .add_modifier(ratatui::style::Modifier::BOLD);
        }
        let text = if hit {
            format!("▸{}", short(h))
        } else {
            short(h)
        };
        push(&mut lines, text, st);
    }
    if map.u_len() > shown {
        push(
            &mut lines,
            format!("… {} more", map.u_len() - shown),
            style::dim(),
        );
    }
    if !spans.is_empty() {
        lines.push(Line::from(spans));
    }
    Paragraph::new(lines)
        .block(super::panel_fit(
            &["Sets · ▸ this step touches", "Sets · ▸ touched", "Sets"],
            area.width,
        ))
        .render(area, buf);
}
