//! The terminal stepper. This module is the only place ratatui appears.
//!
//! State lives in [`App`]; keys become [`Action`]s that `App::update` applies;
//! the screen is a pure function of the state (`impl Widget for &App`), so any
//! state renders into a `TestBackend` without a terminal.

pub mod action;
pub mod app;
pub mod cast;
pub mod compare;
pub use crate::layout;
pub mod map_view;
pub mod reading;
pub mod save;
pub mod signals;
pub mod style;
pub mod term;
pub mod ui;
pub mod view;
pub mod widgets;
mod world_input;

pub use action::Action;
pub use app::{App, Run, View};
pub use term::{Screen, interrupted, run_in_terminal, run_loop};
pub use ui::{MIN_HEIGHT, MIN_WIDTH};

/// Draws the app into a plain-text grid of `width` × `height` cells, for
/// tests, benchmarks and the README capture.
pub fn render_text(app: &App, width: u16, height: u16) -> String {
    let area = ratatui::layout::Rect::new(0, 0, width, height);
    let mut buf = ratatui::buffer::Buffer::empty(area);
    ratatui::widgets::Widget::render(app, area, &mut buf);
    let mut out = String::with_capacity(usize::from(width + 1) * usize::from(height));
    for y in 0..height {
        let mut line = String::new();
        for x in 0..width {
            line.push_str(buf[(x, y)].symbol());
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}
