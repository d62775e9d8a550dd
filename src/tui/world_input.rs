//! The world pane's own input: zoom, pan, follow, labels, inspecting a
//! vertex, and the mouse (which only ever does what some key does too).

use super::action::Action;
use super::app::{App, View};
use super::ui;
use super::widgets::world;
use ratatui::crossterm::event::{MouseButton, MouseEvent, MouseEventKind};
use ratatui::layout::{Position, Rect};

impl App {
    /// The screen size the last frame was drawn at, which pans and clicks
    /// are measured against.
    pub fn resize(&mut self, area: Rect) {
        self.screen = area;
    }

    fn world_area(&self) -> Rect {
        ui::areas(self, self.screen).world
    }

    pub(crate) fn world_action(&mut self, action: Action) {
        let (scene, frame) = world::frame_in(self, self.world_area());
        let view = &mut self.world_view;
        match action {
            Action::ZoomIn if view.overview => view.overview = false,
            Action::ZoomIn => view.zoom_in(scene.robot),
            Action::ZoomOut if frame.around => view.overview = true,
            Action::ZoomOut => view.zoom_out(),
            Action::Pan(dx, dy) => {
                if view.zoom == 0 && !frame.around {
                    view.zoom_in(scene.robot);
                }
                // A quarter of the pane per press.
                let (ux, uy) = frame.per_cell();
                let (w, h) = (f64::from(frame.area.width), f64::from(frame.area.height));
                let d = (
                    f64::from(dx) * ux * (w / 4.0).max(1.0),
                    -f64::from(dy) * uy * (h / 4.0).max(1.0),
                );
                view.pan(frame.centre(), d);
            }
            Action::ToggleFollow => {
                view.follow = !view.follow;
                if !view.follow {
                    view.centre = Some(frame.centre());
                }
                self.status = Some(
                    if self.world_view.follow {
                        "following the robot while zoomed (z zooms in)"
                    } else {
                        "not following the robot: the view stays where it is"
                    }
                    .into(),
                );
            }
            Action::ToggleLabels => view.labels = !view.labels,
            _ => {}
        }
    }

    /// Shows what the robot knows of map vertex `v`.
    pub(crate) fn inspect(&mut self, v: usize) {
        let n = self.observer().map().n();
        if v < n {
            self.inspected = Some(v);
        } else {
            self.status = Some(format!(
                "S has {n} {} so far (v0 to v{}); v{v} is not in it",
                if n == 1 { "vertex" } else { "vertices" },
                n - 1
            ));
        }
    }

    /// One mouse event on a screen of the last drawn size.
    pub fn mouse(&mut self, ev: MouseEvent) {
        let a = ui::areas(self, self.screen);
        let at = Position::new(ev.column, ev.row);
        match ev.kind {
            MouseEventKind::ScrollUp | MouseEventKind::ScrollDown if a.log.contains(at) => {
                let up = ev.kind == MouseEventKind::ScrollUp;
                self.update(if up { Action::LogUp } else { Action::LogDown });
            }
            MouseEventKind::Down(MouseButton::Left) if a.bar.contains(at) => {
                self.drag = Some(at);
                self.seek_bar(a.bar, ev.column);
            }
            MouseEventKind::Drag(MouseButton::Left)
                if self.drag.is_some_and(|from| a.bar.contains(from)) =>
            {
                self.drag = Some(at);
                self.seek_bar(a.bar, ev.column);
            }
            _ => self.mouse_in_world(ev, a.world),
        }
    }

    /// A mouse event for the world pane drawn in `world` (the stepper's, or
    /// one side of compare): the wheel zooms (toward the point under the
    /// mouse), a drag pans, a click on a vertex inspects it.
    pub fn mouse_in_world(&mut self, ev: MouseEvent, world_area: Rect) {
        let at = Position::new(ev.column, ev.row);
        match ev.kind {
            MouseEventKind::ScrollUp | MouseEventKind::ScrollDown => {
                if !world_area.contains(at) {
                    return;
                }
                let up = ev.kind == MouseEventKind::ScrollUp;
                let (scene, frame) = world::frame_in(self, world_area);
                let view = &mut self.world_view;
                if up {
                    // Zoom toward the point under the mouse.
                    let (cx, cy) = (
                        f64::from(ev.column) - f64::from(frame.area.x),
                        f64::from(ev.row) - f64::from(frame.area.y),
                    );
                    let c = frame.centre();
                    let (ux, uy) = frame.per_cell();
                    let (w, h) = (f64::from(frame.area.width), f64::from(frame.area.height));
                    let point = (c.0 + (cx - w / 2.0) * ux, c.1 - (cy - h / 2.0) * uy);
                    if view.overview {
                        view.overview = false;
                    } else {
                        if view.zoom > 0 || scene.robot.is_some() {
                            view.follow = false;
                        }
                        view.zoom_in(Some(point));
                    }
                } else if frame.around {
                    view.overview = true;
                } else {
                    view.zoom_out();
                }
            }
            MouseEventKind::Down(MouseButton::Left) => {
                self.drag = Some(at);
                if world_area.contains(at) {
                    self.click_world(world_area, at);
                }
            }
            MouseEventKind::Drag(MouseButton::Left) => {
                let Some(from) = self.drag else { return };
                self.drag = Some(at);
                if world_area.contains(from) {
                    let (_, frame) = world::frame_in(self, world_area);
                    let (ux, uy) = frame.per_cell();
                    let d = (
                        -(f64::from(at.x) - f64::from(from.x)) * ux,
                        (f64::from(at.y) - f64::from(from.y)) * uy,
                    );
                    if self.world_view.zoom == 0 && !frame.around {
                        self.world_view.zoom_in(Some(frame.centre()));
                    }
                    self.world_view.pan(frame.centre(), d);
                }
            }
            MouseEventKind::Up(_) => self.drag = None,
            _ => {}
        }
    }

    /// A click on the timeline: the step under the mouse, as the bar maps
    /// steps to columns.
    fn seek_bar(&mut self, bar: Rect, column: u16) {
        let width = super::widgets::timeline::bar_width(self, bar);
        let col = usize::from(column.saturating_sub(bar.x + 1));
        if col >= width {
            return;
        }
        let step = (col * self.total()).div_ceil(width.saturating_sub(1).max(1));
        self.playing = false;
        self.go_to_step(step.min(self.total()));
        self.status = Some(format!("step {} (clicked on the timeline)", self.step()));
    }

    fn click_world(&mut self, area: Rect, at: Position) {
        let Some(v) = world::vertex_at(self, area, at.x, at.y) else {
            return;
        };
        let map_vertex = match self.view() {
            View::Robot => Some(v),
            View::Truth => self.observer().map_vertex_at(v),
        };
        match map_vertex {
            Some(s) => self.inspect(s),
            None => {
                self.status =
                    Some("that room is not in S yet: the robot knows nothing of it".into())
            }
        }
    }
}
