//! The character-grid picture: a vertex per cell, each edge a run of line
//! characters between its two vertices, so every edge reads as a line
//! joining them. Only scenes that [`super::frame::grid_units`] accepts.

use super::frame::Frame;
use super::scene::{Edge, Kind, Part, Scene};
use super::{edge_style, stub_style};
use ratatui::buffer::Buffer;

/// The glyph for an edge cell, across or down.
fn glyph(e: &Edge, near_a: bool, across: bool) -> &'static str {
    let string = match e.string {
        Some(Part::Whole) => true,
        Some(Part::Near(v)) => (v == e.a) == near_a,
        None => false,
    };
    match (string, e.test, e.kind, across) {
        (true, _, _, true) => "━",
        (true, _, _, false) => "┃",
        (false, Some(true), _, true) => "═",
        (false, Some(true), _, false) => "║",
        (false, Some(false), _, true) => "╌",
        (false, Some(false), _, false) => "╎",
        (false, None, Kind::Explored, true) => "─",
        (false, None, Kind::Explored, false) => "│",
        (false, None, Kind::Open, true) => "┄",
        (false, None, Kind::Open, false) => "┆",
        (false, None, Kind::Unknown, true) => "·",
        (false, None, Kind::Unknown, false) => "·",
    }
}

pub fn draw(scene: &Scene, frame: &Frame, buf: &mut Buffer) {
    let area = frame.area;
    let inside = |x: f64, y: f64| {
        x >= 0.0 && y >= 0.0 && x < f64::from(area.width) && y < f64::from(area.height)
    };
    let mut put = |x: f64, y: f64, symbol: &str, style| {
        if inside(x, y) {
            buf[(area.x + x as u16, area.y + y as u16)]
                .set_symbol(symbol)
                .set_style(style);
        }
    };
    for e in &scene.edges {
        let (ax, ay) = frame.cell(scene.vertices[e.a].at);
        let (bx, by) = frame.cell(scene.vertices[e.b].at);
        let (ax, ay, bx, by) = (ax.round(), ay.round(), bx.round(), by.round());
        let across = ay == by;
        let n = if across {
            (bx - ax).abs()
        } else {
            (by - ay).abs()
        } as i64;
        let style = edge_style(e);
        for i in 1..n {
            let f = i as f64 / n as f64;
            let (x, y) = (ax + (bx - ax) * f, ay + (by - ay) * f);
            // The unknown edges are dotted: every other cell.
            if e.kind == Kind::Unknown && e.string.is_none() && e.test.is_none() && i % 2 == 0 {
                continue;
            }
            let symbol = if e.e && i == n / 2 {
                "e"
            } else {
                glyph(e, 2 * i <= n, across)
            };
            put(x.round(), y.round(), symbol, style);
        }
    }
    for s in &scene.stubs {
        let (ax, ay) = frame.cell(scene.vertices[s.v].at);
        let (bx, by) = frame.cell(s.to);
        let (ax, ay, bx, by) = (ax.round(), ay.round(), bx.round(), by.round());
        let across = (by - ay).abs() < 0.5;
        let n = if across {
            (bx - ax).abs()
        } else {
            (by - ay).abs()
        }
        .max(1.0) as i64;
        let step = if across {
            ((bx - ax).signum(), 0.0)
        } else {
            (0.0, (by - ay).signum())
        };
        for i in 1..=n {
            let symbol = match (s.e, across) {
                (true, _) if i == n => "e",
                (true, true) => "─",
                (true, false) => "│",
                (false, true) => "┄",
                (false, false) => "┆",
            };
            put(
                ax + step.0 * i as f64,
                ay + step.1 * i as f64,
                symbol,
                stub_style(s),
            );
        }
    }
}
