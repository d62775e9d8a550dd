//! The world pane: the world at its positions with what the robot has done on
//! it (ground truth), or S drawn as the robot knows it (Tab). A lattice is
//! drawn on the character grid, anything else on a braille canvas; both read
//! one [`scene::Scene`] through one [`frame::Frame`].

mod canvas;
pub mod frame;
mod grid;
pub mod scene;

use crate::tui::app::{App, View};
use crate::tui::style;
use frame::{Frame, Mode};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Widget};
use scene::{Edge, Kind, Scene, Stub};

pub(super) fn edge_style(e: &Edge) -> Style {
    if e.e {
        style::bold().fg(style::EDGE_E)
    } else if e.string.is_some() {
        Style::new().fg(style::STRING)
    } else if e.test.is_some() {
        Style::new().fg(style::TEST)
    } else {
        match e.kind {
            Kind::Explored => Style::new(),
            Kind::Open | Kind::Unknown => style::dim(),
        }
    }
}

pub(super) fn stub_style(s: &Stub) -> Style {
    if s.e {
        style::bold().fg(style::EDGE_E)
    } else {
        style::dim()
    }
}

/// The scene the app's view shows.
pub fn scene(app: &App) -> Scene {
    match app.view() {
        View::Truth => scene::truth(app),
        View::Robot => scene::robot(app),
    }
}

/// The pane's frame: a title and a legend that fit its width, the shorter
/// forms chosen rather than cut.
fn block(app: &App, frame: &Frame, width: u16) -> Block<'static> {
    let view = app.world_view();
    let room = usize::from(width).saturating_sub(4);
    let zoom = match view.zoom {
        0 if frame.around => " · around R, Z: all".to_string(),
        0 if frame.mode == Mode::Canvas && app.view() == View::Truth && app.world_grid_known() => {
            " · z: the grid".to_string()
        }
        0 => String::new(),
        z if view.follow => format!(" · zoom {z}, following R"),
        z => format!(" · zoom {z}"),
    };
    let titles = match app.view() {
        View::Truth => [
            format!("World · ground truth{zoom} (Tab: robot's map)"),
            format!("World · ground truth{zoom}"),
            format!("World{zoom}"),
            "World".to_string(),
        ],
        View::Robot => [
            format!("World · the robot's map S, its own layout{zoom} (Tab: ground truth)"),
            format!("World · the robot's map S{zoom} (Tab: truth)"),
            format!("The robot's map S{zoom}"),
            "The robot's map S".to_string(),
        ],
    };
    let title = titles
        .iter()
        .find(|t| t.chars().count() + 2 <= room)
        .unwrap_or(&titles[3])
        .clone();
    // Legend entries in order of need; as many as fit.
    let mut entries: Vec<Vec<Span<'static>>> = vec![vec![
        Span::styled("R", style::bold().fg(style::ROBOT)),
        Span::raw(" robot"),
    ]];
    if app.run.choice.algorithm.pebble {
        entries.push(vec![
            Span::styled("M", style::bold().fg(style::STRING)),
            Span::raw(" marker"),
        ]);
    } else {
        entries.push(vec![
            Span::styled("━", Style::new().fg(style::STRING)),
            Span::raw(" string"),
        ]);
    }
    entries.push(vec![Span::raw("─ S ┄ U")]);
    entries.push(vec![
        Span::styled("e", style::bold().fg(style::EDGE_E)),
        Span::raw(" "),
        Span::styled("h'", style::bold().fg(style::TEST)),
        Span::styled(" ═", Style::new().fg(style::TEST)),
        Span::raw(" test"),
    ]);
    if app.view() == View::Truth {
        entries.push(vec![Span::styled("·", style::dim()), Span::raw(" unseen")]);
    }
    if !app.run.choice.algorithm.pebble {
        entries.push(vec![Span::raw("T tie * knot")]);
    }
    let mut legend = vec![Span::raw(" ")];
    let mut used = 1;
    for entry in entries {
        let len: usize = entry.iter().map(|s| s.width()).sum::<usize>() + 1;
        if used + len > room {
            break;
        }
        used += len;
        legend.extend(entry);
        legend.push(Span::raw(" "));
    }
    super::panel_owned(title).title_bottom(Line::from(legend))
}

/// The frame the pane draws with, for the mouse: the same one `render` uses.
pub fn frame_in(app: &App, area: Rect) -> (Scene, Frame) {
    let inner = Block::bordered().inner(area);
    let scene = scene(app);
    let frame = frame::frame(&scene, inner, app.world_view());
    (scene, frame)
}

/// The vertex drawn at (or right next to) a cell, if any.
pub fn vertex_at(app: &App, area: Rect, col: u16, row: u16) -> Option<usize> {
    let (scene, frame) = frame_in(app, area);
    let mut best = None;
    for (v, x) in scene.vertices.iter().enumerate() {
        let (cx, cy) = frame.cell(x.at);
        let (dx, dy) = (
            cx + f64::from(frame.area.x) - f64::from(col),
            cy + f64::from(frame.area.y) - f64::from(row),
        );
        let d = dx * dx + 4.0 * dy * dy;
        if d <= 2.0 && best.is_none_or(|(_, b)| d < b) {
            best = Some((v, d));
        }
    }
    best.map(|(v, _)| v)
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let (scene, frame) = frame_in(app, area);
    block(app, &frame, area.width).render(area, buf);
    match frame.mode {
        Mode::Grid => grid::draw(&scene, &frame, buf),
        Mode::Canvas => canvas::draw(&scene, &frame, buf),
    }
    // The label of e first, so that no vertex is ever hidden by it.
    if frame.mode == Mode::Canvas
        && let Some(e) = scene.edges.iter().find(|e| e.e)
        && let Some((x, y)) = frame.cell_of(canvas::middle(&scene, e))
    {
        buf[(x, y)].set_symbol("e").set_style(edge_style(e));
    }
    // Vertices: on the canvas a crowd of plain dots would hide the lines, so
    // then only the marked ones are drawn.
    let cells = usize::from(frame.area.width) * usize::from(frame.area.height);
    let crowded = frame.mode == Mode::Canvas && scene.vertices.len() * 6 > cells;
    let mut placed_robot = false;
    for v in &scene.vertices {
        let plain = v.glyph == "●" || v.glyph == "○" || v.glyph == "*";
        if crowded && plain {
            continue;
        }
        placed_robot |= v.glyph == "R";
        if let Some((x, y)) = frame.cell_of(v.at) {
            buf[(x, y)].set_symbol(v.glyph).set_style(v.style);
        }
    }
    if !placed_robot && let Some((x, y)) = scene.robot.and_then(|p| frame.cell_of(p)) {
        buf[(x, y)]
            .set_symbol("R")
            .set_style(style::bold().fg(style::ROBOT));
    }
    labels(app, &scene, &frame, crowded, buf);
}

/// Labels where they fit: on blank cells only, so no line or glyph is
/// covered. The roles (h', v_u) first, then the robot's own numbers.
fn labels(app: &App, scene: &Scene, frame: &Frame, crowded: bool, buf: &mut Buffer) {
    let mut order: Vec<usize> = (0..scene.vertices.len())
        .filter(|&v| scene.vertices[v].number.is_some() || scene.vertices[v].role.is_some())
        .collect();
    if crowded {
        order.retain(|&v| scene.vertices[v].role.is_some());
    }
    // The roles first, then the robot's numbers in order: v0 gets the best
    // spot around its vertex, and so on.
    order.sort_by_key(|&v| (scene.vertices[v].role.is_none(), scene.vertices[v].number));
    let area = frame.area;
    let mut taken = std::collections::HashSet::new();
    for v in order {
        let x = &scene.vertices[v];
        let Some((cx, cy)) = frame.cell_of(x.at) else {
            continue;
        };
        let mut spans: Vec<Span> = Vec::new();
        if let Some((role, color)) = x.role {
            spans.push(Span::styled(role, style::bold().fg(color)));
        }
        if app.world_view().labels
            && !crowded
            && let Some(n) = x.number
        {
            if !spans.is_empty() {
                spans.push(Span::raw("="));
            }
            spans.push(Span::styled(format!("v{n}"), label_style(x.role)));
        }
        if spans.is_empty() {
            continue;
        }
        let line = Line::from(spans);
        let len = line.width() as i32;
        let (cx, cy) = (i32::from(cx), i32::from(cy));
        let spots: &[(i32, i32)] = match frame.mode {
            // Below right is inside a lattice face, where no line runs.
            Mode::Grid => &[(1, 1), (1, -1), (-len, 1), (-len, -1), (1, 0)],
            Mode::Canvas => &[(1, 0), (-len, 0), (1, 1), (1, -1), (-len, 1)],
        };
        let free = |x: i32, y: i32| {
            x >= i32::from(area.left())
                && x + len <= i32::from(area.right())
                && y >= i32::from(area.top())
                && y < i32::from(area.bottom())
                && (x..x + len).all(|c| buf[(c as u16, y as u16)].symbol() == " ")
        };
        // A label must also leave a gap before the next thing on its row and
        // after the label before it, so that `v1` and `v12` never run together.
        let gap = |x: i32, y: i32| {
            let right = x + len;
            (right >= i32::from(area.right()) || buf[(right as u16, y as u16)].symbol() == " ")
                && !taken.contains(&(x - 1, y))
        };
        if let Some(&(dx, dy)) = spots
            .iter()
            .find(|&&(dx, dy)| free(cx + dx, cy + dy) && gap(cx + dx, cy + dy))
        {
            buf.set_line((cx + dx) as u16, (cy + dy) as u16, &line, len as u16);
            taken.extend((0..len).map(|i| (cx + dx + i, cy + dy)));
        }
    }
}

fn label_style(role: Option<(&str, Color)>) -> Style {
    match role {
        Some((_, c)) => Style::new().fg(c),
        None => Style::new(),
    }
}
