//! The world pane as a user reads it: lattices on the character grid with
//! every edge a line between its two vertices, labels where there is room,
//! parallel edges apart, zoom, pan, follow, and the mouse.

use crate::tui_common as common;

use clew::tui::widgets::world::{frame, frame_in};
use clew::tui::{Action, App, View, render_text, ui};
use common::*;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{MouseButton, MouseEventKind};
use ratatui::layout::Rect;
use ratatui::widgets::Widget;

fn shipped(name: &str) -> clew::scenario::Scenario {
    let text = std::fs::read_to_string(format!("scenarios/{name}.ron")).unwrap();
    clew::scenario::parse(&text, name).unwrap()
}

fn draw(app: &App, w: u16, h: u16) -> Buffer {
    let area = Rect::new(0, 0, w, h);
    let mut buf = Buffer::empty(area);
    app.render(area, &mut buf);
    buf
}

fn world_area(app: &App, w: u16, h: u16) -> Rect {
    ui::areas(app, Rect::new(0, 0, w, h)).world
}

/// Every edge of the scene whose two ends are inside the pane is drawn as an
/// unbroken run of edge glyphs (or `e`) on the cells between them.
fn assert_every_edge_drawn(app: &App, w: u16, h: u16) -> usize {
    let buf = draw(app, w, h);
    let (scene, fr) = frame_in(app, world_area(app, w, h));
    assert_eq!(fr.mode, frame::Mode::Grid, "{}", render_text(app, w, h));
    let mut checked = 0;
    for e in &scene.edges {
        let (Some(a), Some(b)) = (
            fr.cell_of(scene.vertices[e.a].at),
            fr.cell_of(scene.vertices[e.b].at),
        ) else {
            continue;
        };
        let cells: Vec<(u16, u16)> = if a.1 == b.1 {
            (a.0.min(b.0) + 1..a.0.max(b.0)).map(|x| (x, a.1)).collect()
        } else {
            assert_eq!(a.0, b.0, "an edge of a lattice is across or down");
            (a.1.min(b.1) + 1..a.1.max(b.1)).map(|y| (a.0, y)).collect()
        };
        assert!(!cells.is_empty(), "vertices {a:?} and {b:?} touch");
        let glyphs: String = cells.iter().map(|&c| buf[c].symbol()).collect();
        let ok = |s: &str| "─│┄┆·━┃═║╌╎e ".contains(s);
        assert!(
            cells.iter().all(|&c| ok(buf[c].symbol())),
            "edge {a:?}-{b:?} drawn as {glyphs:?}\n{}",
            render_text(app, w, h)
        );
        // Unknown edges are dotted, every other edge is a solid run.
        assert!(
            cells.iter().all(|&c| buf[c].symbol() != " ") || glyphs.contains('·'),
            "edge {a:?}-{b:?} has a gap: {glyphs:?}\n{}",
            render_text(app, w, h)
        );
        checked += 1;
    }
    checked
}

#[test]
fn lattices_are_drawn_on_the_grid_with_every_edge_visible() {
    for (name, algo) in [
        ("default", "movable-epsilon"),
        ("holes-10x10", "fixed-epsilon"),
        ("lattice-4x4", "knots-door"),
        ("lattice-8x8", "bounded"),
    ] {
        let length = (algo == "bounded").then_some(4);
        let mut app = recorded(shipped(name), algo, length);
        for (w, h) in [(80, 24), (100, 30), (120, 40), (160, 50), (200, 60)] {
            app.resize(Rect::new(0, 0, w, h));
            for step in [0, 40, usize::MAX] {
                app.go_to_step(step);
                let m = app.observer().world().m();
                let (_, fr) = frame_in(&app, world_area(&app, w, h));
                assert_eq!(
                    fr.mode,
                    frame::Mode::Grid,
                    "{name} at {w}×{h}: a lattice opens on the grid"
                );
                let checked = assert_every_edge_drawn(&app, w, h);
                if !fr.around {
                    assert_eq!(checked, m, "{name} at {w}×{h}: not every edge fits");
                    continue;
                }
                // Around the robot: only a lattice too large for the densest
                // grid, whose whole (Z) is on the canvas; z comes back.
                assert!(checked > 0, "{name} at {w}×{h}: no edge in view");
                app.update(Action::ZoomOut);
                let (scene, fr) = frame_in(&app, world_area(&app, w, h));
                assert_eq!(
                    fr.mode,
                    frame::Mode::Canvas,
                    "{name} at {w}×{h}: Z shows the whole"
                );
                let (xs, ys): (Vec<f64>, Vec<f64>) = scene.vertices.iter().map(|v| v.at).unzip();
                let span = |v: &[f64]| {
                    v.iter().cloned().fold(f64::MIN, f64::max)
                        - v.iter().cloned().fold(f64::MAX, f64::min)
                };
                let (sx, sy) = frame::GRID_SPACINGS[0];
                assert!(
                    span(&xs) * f64::from(sx) + 3.0 > f64::from(fr.area.width)
                        || span(&ys) * f64::from(sy) + 1.0 > f64::from(fr.area.height),
                    "{name} fits the grid at {w}×{h} but was drawn on the canvas"
                );
                app.update(Action::ZoomIn);
                let (_, fr) = frame_in(&app, world_area(&app, w, h));
                assert!(
                    fr.around && fr.mode == frame::Mode::Grid,
                    "{name}: z is the grid again"
                );
            }
        }
    }
}

#[test]
fn unknown_edges_are_not_dashed_like_u() {
    // At step 0 only v0's doors are in U; the rest of the world is unseen.
    let app = recorded(shipped("default"), "movable-epsilon", None);
    let buf = draw(&app, 120, 40);
    let (scene, fr) = frame_in(&app, world_area(&app, 120, 40));
    let dashed = scene
        .edges
        .iter()
        .filter(|e| {
            let (a, b) = (
                fr.cell_of(scene.vertices[e.a].at).unwrap(),
                fr.cell_of(scene.vertices[e.b].at).unwrap(),
            );
            let mid = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
            matches!(buf[mid].symbol(), "┄" | "┆")
        })
        .count();
    let v0_open = app.observer().map().u_len();
    assert!(dashed <= v0_open, "{dashed} dashed edges, U has {v0_open}");
}

#[test]
fn vertices_of_s_carry_their_map_numbers() {
    let mut app = recorded(shipped("default"), "movable-epsilon", None);
    app.update(Action::End);
    let n = app.observer().map().n();
    let text = render_text(&app, 120, 40);
    let world: String = text
        .lines()
        .skip(2)
        .take(24)
        .map(|l| l.chars().take(64).collect::<String>() + "\n")
        .collect();
    let missing: Vec<usize> = (0..n)
        .filter(|v| {
            !world
                .split(|c: char| !c.is_alphanumeric() && c != '_')
                .any(|w| w == format!("v{v}"))
        })
        .collect();
    assert!(missing.is_empty(), "no label for {missing:?}\n{world}");
    // `n` hides them, the roles stay.
    app.update(Action::ToggleLabels);
    let text = render_text(&app, 120, 40);
    assert!(!text.lines().take(26).any(|l| l.contains("v5 ")), "{text}");
}

#[test]
fn the_hypothesis_and_v_u_are_marked() {
    let mut app = recorded(holes(), "fixed-epsilon", None);
    while app.observer().activity().hypothesis.is_none() {
        app.update(Action::Forward);
    }
    let text = render_text(&app, 120, 40);
    let world: String = text.lines().take(28).collect::<Vec<_>>().join("\n");
    assert!(world.contains("h'="), "{world}");
}

#[test]
fn parallel_corridors_are_three_curves_in_both_views() {
    for view in [View::Truth, View::Robot] {
        let mut app = recorded(shipped("parallel"), "knots-door", None);
        app.update(Action::End);
        if view == View::Robot {
            app.update(Action::ToggleView);
        }
        let (w, h) = (120, 40);
        let buf = draw(&app, w, h);
        let (scene, fr) = frame_in(&app, world_area(&app, w, h));
        let (a, b) = (scene.edges[0].a, scene.edges[0].b);
        let (ca, cb) = (
            fr.cell_of(scene.vertices[a].at).unwrap(),
            fr.cell_of(scene.vertices[b].at).unwrap(),
        );
        // Across the middle between the two rooms, count separate runs of
        // painted cells: one per corridor.
        let (mx, my) = ((ca.0 + cb.0) / 2, (ca.1 + cb.1) / 2);
        let (top, bottom) = (fr.area.top(), fr.area.bottom());
        let (dx, dy) = (
            i32::from(cb.0) - i32::from(ca.0),
            i32::from(cb.1) - i32::from(ca.1),
        );
        let runs = if dx.abs() >= dy.abs() {
            let col: Vec<bool> = (top..bottom)
                .map(|y| buf[(mx, y)].symbol() != " ")
                .collect();
            col.windows(2).filter(|p| p[1] && !p[0]).count() + usize::from(col[0])
        } else {
            let row: Vec<bool> = (fr.area.left()..fr.area.right())
                .map(|x| buf[(x, my)].symbol() != " ")
                .collect();
            row.windows(2).filter(|p| p[1] && !p[0]).count() + usize::from(row[0])
        };
        assert!(
            runs >= 3,
            "{view:?}: {runs} runs\n{}",
            render_text(&app, w, h)
        );
    }
}

#[test]
fn a_large_lattice_zooms_into_the_grid_around_the_robot() {
    let mut app = recorded(shipped("lattice-20x20"), "knots-door", None);
    app.go_to_step(300);
    let (w, h) = (120, 40);
    app.resize(Rect::new(0, 0, w, h));
    // It opens on the grid around the robot (the whole, on the canvas, is
    // one Z away), and z zooms further in from there.
    let (_, fr) = frame_in(&app, world_area(&app, w, h));
    assert!(fr.around, "20×20 does not fit whole");
    assert!(assert_every_edge_drawn(&app, w, h) > 60);
    app.update(Action::ZoomOut);
    let (_, fr) = frame_in(&app, world_area(&app, w, h));
    assert_eq!(fr.mode, frame::Mode::Canvas);
    app.update(Action::ZoomIn);
    app.update(Action::ZoomIn);
    let checked = assert_every_edge_drawn(&app, w, h);
    assert!(checked > 60, "only {checked} edges in view");
    let (scene, fr) = frame_in(&app, world_area(&app, w, h));
    let robot = fr
        .cell_of(scene.robot.unwrap())
        .expect("the robot is in view");
    let c = (
        fr.area.x + fr.area.width / 2,
        fr.area.y + fr.area.height / 2,
    );
    assert!(
        robot.0.abs_diff(c.0) <= 4 && robot.1.abs_diff(c.1) <= 2,
        "{robot:?} vs {c:?}"
    );
    // Following: the robot stays centred as it moves.
    app.go_to_step(700);
    let (scene, fr) = frame_in(&app, world_area(&app, w, h));
    let robot = fr.cell_of(scene.robot.unwrap()).expect("still in view");
    assert!(robot.0.abs_diff(c.0) <= 4 && robot.1.abs_diff(c.1) <= 2);
    // Panning stops following and moves the view.
    let before = fr.centre();
    app.update(Action::Pan(1, 0));
    let (_, fr) = frame_in(&app, world_area(&app, w, h));
    assert!(
        fr.centre().0 > before.0 + 2.0,
        "{:?} {:?}",
        fr.centre(),
        before
    );
    assert!(!app.world_view().follow);
    app.update(Action::ToggleFollow);
    assert!(app.world_view().follow);
    app.update(Action::ZoomOut);
    assert_eq!(app.world_view().zoom, 0);
}

#[test]
fn the_mouse_seeks_scrolls_zooms_and_inspects() {
    let mut app = recorded(shipped("default"), "movable-epsilon", None);
    app.resize(Rect::new(0, 0, 120, 40));
    let a = ui::areas(&app, Rect::new(0, 0, 120, 40));
    // A click halfway along the timeline goes to about half the run.
    let bar = clew::tui::widgets::timeline::bar_width(&app, a.bar) as u16;
    app.mouse(mouse(
        MouseEventKind::Down(MouseButton::Left),
        a.bar.x + 1 + bar / 2,
        a.bar.y,
    ));
    let half = app.total() / 2;
    assert!(
        app.step().abs_diff(half) <= app.total() / bar as usize + 1,
        "{} vs {half}",
        app.step()
    );
    app.mouse(mouse(MouseEventKind::Up(MouseButton::Left), 0, 0));
    // The wheel over the world zooms, over the log scrolls it.
    app.mouse(mouse(
        MouseEventKind::ScrollUp,
        a.world.x + 10,
        a.world.y + 5,
    ));
    assert_eq!(app.world_view().zoom, 1);
    app.mouse(mouse(
        MouseEventKind::ScrollDown,
        a.world.x + 10,
        a.world.y + 5,
    ));
    assert_eq!(app.world_view().zoom, 0);
    let before = render_text(&app, 120, 40);
    app.mouse(mouse(MouseEventKind::ScrollUp, a.log.x + 3, a.log.y + 3));
    assert_ne!(render_text(&app, 120, 40), before, "the log scrolled");
    // A click on v0 shows what the robot knows of it.
    let (scene, fr) = frame_in(&app, a.world);
    let v0 = app.observer().image()[0].0;
    let (x, y) = fr.cell_of(scene.vertices[v0].at).unwrap();
    app.mouse(mouse(MouseEventKind::Down(MouseButton::Left), x, y));
    assert_eq!(app.inspected(), Some(0));
    let text = render_text(&app, 120, 40);
    assert!(text.contains("v0 · what the robot knows"), "{text}");
    app.update(Action::Cancel);
    assert_eq!(app.inspected(), None);
}

#[test]
fn inspect_by_keys() {
    let mut app = recorded(shipped("default"), "movable-epsilon", None);
    app.update(Action::End);
    app.update(Action::Inspect);
    app.update(Action::Digit(3));
    app.update(Action::Submit);
    assert_eq!(app.inspected(), Some(3));
    let text = render_text(&app, 120, 40);
    assert!(text.contains("v3 · what the robot knows"), "{text}");
    assert!(
        text.contains("hypotheses named it") || text.contains("hypothesis named it"),
        "{text}"
    );
    // A vertex not in S is refused with a reason.
    app.update(Action::Cancel);
    app.update(Action::Inspect);
    for _ in 0..3 {
        app.update(Action::Digit(9));
    }
    app.update(Action::Submit);
    assert_eq!(app.inspected(), None);
    assert!(
        app.status().unwrap().contains("not in it"),
        "{:?}",
        app.status()
    );
}

/// Both views of the built-in world at every supported size, at the README's
/// step: what a new user sees first.
#[test]
fn snapshots_of_both_views_at_every_size() {
    for view in [View::Truth, View::Robot] {
        for (w, h) in [(80, 24), (100, 30), (120, 40), (160, 50), (200, 60)] {
            let mut app = recorded(shipped("default"), "movable-epsilon", None);
            app.go_to_step(12);
            if view == View::Robot {
                app.update(Action::ToggleView);
            }
            let name = format!("world_{view:?}_{w}x{h}").to_lowercase();
            insta::assert_snapshot!(name, render_text(&app, w, h));
        }
    }
}

/// A completed lattice with holes: the robot's map goes on the character grid
/// like the world (`layout::lattice`), every explored edge a line.
#[test]
fn a_completed_lattice_with_holes_is_a_grid_in_the_map_view() {
    let mut app = recorded(shipped("holes-10x10"), "movable-epsilon", None);
    app.update(Action::End);
    app.update(Action::ToggleView);
    let text = render_text(&app, 120, 40);
    assert!(
        !text.chars().any(|c| ('\u{2801}'..='\u{28ff}').contains(&c)),
        "no braille: the map is drawn on the grid\n{text}"
    );
    insta::assert_snapshot!("map_holes_10x10_complete_120x40", text);
}

/// No vertex is hidden: every vertex in view shows its own glyph (the robot,
/// a mark, or ● ○), whatever else is drawn, on every shipped scenario.
#[test]
fn every_vertex_in_view_shows_its_glyph() {
    let mut names: Vec<String> = std::fs::read_dir("scenarios")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    for name in names {
        let mut app = recorded(shipped(&name), "knots-door", None);
        let total = app.total();
        for view in [View::Truth, View::Robot] {
            for step in [0, 1, total / 3, total / 2, total] {
                app.go_to_step(step);
                let (w, h) = (120, 40);
                let buf = draw(&app, w, h);
                let (scene, fr) = frame_in(&app, world_area(&app, w, h));
                let cells = usize::from(fr.area.width) * usize::from(fr.area.height);
                let crowded = fr.mode == frame::Mode::Canvas && scene.vertices.len() * 6 > cells;
                // Two vertices that share a cell at this zoom show one glyph.
                let mut count = std::collections::HashMap::new();
                for v in &scene.vertices {
                    *count.entry(fr.cell_of(v.at)).or_insert(0) += 1;
                }
                for v in &scene.vertices {
                    if crowded && matches!(v.glyph, "●" | "○" | "*") {
                        continue;
                    }
                    if let Some(c) = fr.cell_of(v.at)
                        && count[&Some(c)] == 1
                    {
                        assert_eq!(
                            buf[c].symbol(),
                            v.glyph,
                            "{name} {view:?} step {step}: a vertex at {c:?} is hidden\n{}",
                            render_text(&app, w, h)
                        );
                    }
                }
            }
            app.update(Action::ToggleView);
        }
    }
}

/// The README's screenshot is the stepper as it is: the built-in world after
/// → twelve times, at 120 × 40.
#[test]
fn the_readme_screenshot_is_current() {
    let readme = std::fs::read_to_string("README.md").unwrap();
    let start = readme
        .find("```text\n┌ clew · default")
        .expect("the README shows the stepper")
        + "```text\n".len();
    let end = start + readme[start..].find("```").unwrap();
    let shown: Vec<&str> = readme[start..end].lines().collect();
    let mut app = recorded(shipped("default"), "movable-epsilon", None);
    for _ in 0..12 {
        app.update(Action::Forward);
    }
    let text = render_text(&app, 120, 40);
    let drawn: Vec<&str> = text.lines().collect();
    assert_eq!(shown, drawn, "regenerate the README screenshot");
}
