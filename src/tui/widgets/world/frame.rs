//! Where the picture sits in the pane: world coordinates to character cells,
//! for the whole world (fit) or zoomed around a centre. One mapping serves the
//! drawing, the labels and the mouse, so a click lands on what is drawn.

use super::scene::{P, Scene};
use crate::tui::view::WorldView;
use ratatui::layout::Rect;

/// Spacings of the character grid, cells per unit (columns, rows), from
/// dense to sparse. A cell is about twice as tall as it is wide, so two
/// columns per row keep a square lattice square.
pub const GRID_SPACINGS: &[(u16, u16)] = &[(2, 2), (4, 2), (6, 3), (8, 4), (10, 5), (14, 7)];
/// The sparsest spacing a whole world is fitted with: wider would look empty.
const FIT_MAX: usize = 3;
/// Canvas zoom per level.
const CANVAS_ZOOM: f64 = 1.6;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mode {
    /// A vertex per cell and edges as line characters (`─ │`).
    Grid,
    /// Braille lines at any positions.
    Canvas,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub mode: Mode,
    /// The pane's inside.
    pub area: Rect,
    /// Cells per world unit.
    sx: f64,
    sy: f64,
    /// The cell (relative to the area) of world point (0, 0).
    ox: f64,
    oy: f64,
    /// Zoomed out all the way, yet showing the grid around the robot: the
    /// world lies on a grid too large for the pane, and a lattice reads
    /// better as a crisp part than as a blurred whole (`Z` shows the whole).
    pub around: bool,
}

impl Frame {
    /// A point's cell, fractional, relative to the area's corner.
    pub fn cell(&self, p: P) -> (f64, f64) {
        (self.ox + p.0 * self.sx, self.oy - p.1 * self.sy)
    }

    /// The cell a point is drawn in, if it lies in the area.
    pub fn cell_of(&self, p: P) -> Option<(u16, u16)> {
        let (x, y) = self.cell(p);
        let (x, y) = (x.round(), y.round());
        (x >= 0.0 && y >= 0.0 && x < f64::from(self.area.width) && y < f64::from(self.area.height))
            .then(|| (self.area.x + x as u16, self.area.y + y as u16))
    }

    /// The world point drawn at the centre of the area.
    pub fn centre(&self) -> P {
        let (w, h) = (f64::from(self.area.width), f64::from(self.area.height));
        ((w / 2.0 - self.ox) / self.sx, (self.oy - h / 2.0) / self.sy)
    }

    /// World units per cell, across and down: how far a pan of one cell goes.
    pub fn per_cell(&self) -> P {
        (1.0 / self.sx, 1.0 / self.sy)
    }
}

/// The grid a scene lies on, if it does: one unit across and one down such
/// that every vertex sits on a grid point and every edge joins two grid
/// neighbours. A lattice, with or without holes, a floor plan drawn on
/// squared paper (office), or a map that looks like one. Parallel edges,
/// loops, diagonals and diagonal stubs need the canvas.
pub fn grid_units(scene: &Scene) -> Option<(f64, f64)> {
    let at = |v: usize| scene.vertices[v].at;
    let tiny = 1e-6;
    let (mut ux, mut uy) = (f64::MAX, f64::MAX);
    for e in &scene.edges {
        if e.bundle.1 != 1 || e.bent || e.a == e.b {
            return None;
        }
        let (dx, dy) = ((at(e.b).0 - at(e.a).0).abs(), (at(e.b).1 - at(e.a).1).abs());
        match (dx > tiny, dy > tiny) {
            (true, false) => ux = ux.min(dx),
            (false, true) => uy = uy.min(dy),
            _ => return None,
        }
    }
    let (ux, uy) = (
        if ux == f64::MAX { 1.0 } else { ux },
        if uy == f64::MAX { 1.0 } else { uy },
    );
    let (x0, y0) = scene.vertices.first().map(|v| v.at)?;
    let integral = |v: f64| (v - v.round()).abs() < 1e-6;
    let grid = |p: P| ((p.0 - x0) / ux, (p.1 - y0) / uy);
    let mut seen = std::collections::HashSet::new();
    for v in &scene.vertices {
        let (x, y) = grid(v.at);
        if !(integral(x) && integral(y) && seen.insert((x.round() as i64, y.round() as i64))) {
            return None;
        }
    }
    let unit_step = |a: P, b: P| {
        let ((ax, ay), (bx, by)) = (grid(a), grid(b));
        ((ax - bx).abs() + (ay - by).abs() - 1.0).abs() < 1e-6
    };
    let edges_ok = scene.edges.iter().all(|e| unit_step(at(e.a), at(e.b)));
    let stubs_ok = scene.stubs.iter().all(|s| {
        let a = at(s.v);
        (s.to.0 - a.0).abs() < tiny || (s.to.1 - a.1).abs() < tiny
    });
    (edges_ok && stubs_ok).then_some((ux, uy))
}

fn bounds(scene: &Scene) -> (f64, f64, f64, f64) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in scene
        .vertices
        .iter()
        .map(|v| v.at)
        .chain(scene.stubs.iter().map(|s| s.to))
    {
        x0 = x0.min(p.0);
        x1 = x1.max(p.0);
        y0 = y0.min(p.1);
        y1 = y1.max(p.1);
    }
    if x0 > x1 {
        return (-1.0, 1.0, -1.0, 1.0);
    }
    (x0, x1, y0, y1)
}

/// The grid spacing that shows the whole scene, with a row and a label's
/// width to spare, if any does.
fn grid_fit(scene: &Scene, units: (f64, f64), area: Rect) -> Option<usize> {
    let (x0, x1, y0, y1) = bounds(scene);
    let (x0, x1, y0, y1) = (x0 / units.0, x1 / units.0, y0 / units.1, y1 / units.1);
    let (w, h) = (f64::from(area.width), f64::from(area.height));
    (0..=FIT_MAX).rev().find(|&i| {
        let (sx, sy) = GRID_SPACINGS[i];
        let (sx, sy) = (f64::from(sx), f64::from(sy));
        (x1 - x0) * sx + 1.0 + 2.0 <= w && (y1 - y0) * sy + 1.0 <= h
    })
}

/// The frame for a scene in an area, as the view asks: fitted at zoom 0,
/// else zoomed around the view's centre (the robot while following).
pub fn frame(scene: &Scene, area: Rect, view: &WorldView) -> Frame {
    let units = scene.grid.unwrap_or_else(|| grid_units(scene));
    let grid = units.is_some();
    let (gx, gy) = units.unwrap_or((1.0, 1.0));
    let fit = units.and_then(|u| grid_fit(scene, u, area));
    let (x0, x1, y0, y1) = bounds(scene);
    let (w, h) = (f64::from(area.width), f64::from(area.height));
    let zoom = usize::from(view.zoom);
    let around = zoom == 0 && fit.is_none() && grid && !view.overview;
    let whole = zoom == 0 && !around;
    let centre = if whole {
        ((x0 + x1) / 2.0, (y0 + y1) / 2.0)
    } else if view.follow
        && let Some(r) = scene.robot
    {
        r
    } else {
        view.centre
            .or(scene.robot)
            .unwrap_or(((x0 + x1) / 2.0, (y0 + y1) / 2.0))
    };
    // Grid levels: the fitting spacing at zoom 0, then sparser; a world
    // too big for the grid starts on the canvas and zooms into the grid.
    let grid_level = match fit {
        Some(f) => Some((f + zoom).min(GRID_SPACINGS.len() - 1)),
        None if grid && (zoom > 0 || around) => Some(zoom.min(GRID_SPACINGS.len() - 1)),
        None => None,
    };
    if let Some(level) = grid_level {
        let (sx, sy) = GRID_SPACINGS[level];
        let (sx, sy) = (f64::from(sx) / gx, f64::from(sy) / gy);
        let (ox, oy) = if whole {
            let span_x = (x1 - x0) * sx + 1.0;
            let span_y = (y1 - y0) * sy + 1.0;
            (
                ((w - span_x) / 2.0).floor() - x0 * sx,
                ((h - span_y) / 2.0).floor() + y1 * sy,
            )
        } else {
            // The centre snaps to a grid point, so vertices land on cells.
            let (x0, y0) = scene.vertices.first().map_or((0.0, 0.0), |v| v.at);
            let cx = x0 + ((centre.0 - x0) / gx).round() * gx;
            let cy = y0 + ((centre.1 - y0) / gy).round() * gy;
            ((w / 2.0).floor() - cx * sx, (h / 2.0).floor() + cy * sy)
        };
        // Around the robot by default, but never with blank beyond the
        // world's edge while some of it is out of view: a robot in a corner
        // shows that corner, not a quarter of empty pane.
        let (ox, oy) = if around {
            let (lx, ly) = (
                scene.vertices.first().map_or(0.0, |v| v.at.0),
                scene.vertices.first().map_or(0.0, |v| v.at.1),
            );
            let snap = |o: f64, step: f64, anchor: f64| {
                // Keep vertices on whole cells after the shift.
                o + ((anchor * step + o).round() - (anchor * step + o))
            };
            let fit_axis = |o: f64, lo: f64, hi: f64, cells: f64| {
                // `lo` and `hi` are the world's first and last cell at `o`.
                if hi - lo + 1.0 <= cells {
                    o - lo + ((cells - (hi - lo + 1.0)) / 2.0).floor()
                } else if lo > 0.0 {
                    o - lo
                } else if hi < cells - 1.0 {
                    o + (cells - 1.0 - hi)
                } else {
                    o
                }
            };
            let ox = fit_axis(ox, ox + x0 * sx, ox + x1 * sx, w);
            let oy = fit_axis(oy, oy - y1 * sy, oy - y0 * sy, h);
            (snap(ox, sx, lx), snap(oy, -sy, ly))
        } else {
            (ox, oy)
        };
        return Frame {
            mode: Mode::Grid,
            area,
            sx,
            sy,
            ox,
            oy,
            around,
        };
    }
    // The canvas: a square in the world stays square on screen.
    let pad = scene.unit * 0.5;
    let (wx, wy) = (
        (x1 - x0 + 2.0 * pad).max(1e-9),
        (y1 - y0 + 2.0 * pad).max(1e-9),
    );
    // A small map is not blown up to fill the pane: a typical edge spans at
    // most sixteen columns.
    let k_fit = ((w - 1.0) / wx)
        .min(2.0 * (h - 1.0) / wy)
        .min(16.0 / scene.unit.max(1e-9))
        .max(1e-9);
    let k = k_fit * CANVAS_ZOOM.powi(zoom as i32);
    let (sx, sy) = (k, k / 2.0);
    Frame {
        mode: Mode::Canvas,
        area,
        sx,
        sy,
        ox: (w - 1.0) / 2.0 - centre.0 * sx,
        oy: (h - 1.0) / 2.0 + centre.1 * sy,
        around: false,
    }
}
