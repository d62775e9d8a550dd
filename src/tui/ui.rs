//! The whole screen, drawn from the app state alone.

use super::app::App;
use super::widgets;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

/// Below this the panels cannot be drawn legibly.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
            too_small(area, buf);
            return;
        }
        let mut outer = Block::bordered()
            .title(widgets::header::title(self, area.width))
            .title_top(widgets::header::counter(self).right_aligned());
        // A status too long for the border wraps onto rows of its own.
        let status_rows = widgets::status::rows(self.status(), area.width);
        if let Some(title) = widgets::status::title(self.status(), area.width) {
            outer = outer.title_bottom(title);
        }
        let inner = outer.inner(area);
        outer.render(area, buf);

        let [main, bar, keys, status] = Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(2),
            Constraint::Length(1),
            Constraint::Length(status_rows),
        ])
        .areas(inner);
        widgets::status::render(self.status().filter(|_| status_rows > 0), status, buf);
        // The pseudocode's lines want a little more room than the log's.
        let right_width = if self.pseudocode_shown() {
            (main.width / 2).clamp(38, 64)
        } else {
            (main.width * 9 / 20).clamp(38, 60)
        };
        let [left, right] =
            Layout::horizontal([Constraint::Fill(1), Constraint::Length(right_width)]).areas(main);
        // The Costs panel needs its rows to show every number.
        let bottom = widgets::costs::HEIGHT.min(left.height.saturating_sub(6));
        let [world, lower] =
            Layout::vertical([Constraint::Fill(1), Constraint::Length(bottom)]).areas(left);
        let [sets, costs] =
            Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)])
                .areas(lower);
        // The pseudocode takes the Senses panel's place and most of the log's.
        let [hypothesis, senses, log] = if self.pseudocode_shown() {
            Layout::vertical([
                Constraint::Length(7),
                Constraint::Fill(1),
                Constraint::Length(6),
            ])
            .areas(right)
        } else {
            Layout::vertical([
                Constraint::Length(7),
                Constraint::Length(7),
                Constraint::Fill(1),
            ])
            .areas(right)
        };

        widgets::world::render(self, world, buf);
        widgets::sets::render(self, sets, buf);
        widgets::costs::render(self, costs, buf);
        widgets::hypothesis::render(self, hypothesis, buf);
        if self.pseudocode_shown() {
            widgets::pseudocode::render(self, senses, buf);
        } else {
            widgets::senses::render(self, senses, buf);
        }
        widgets::log::render(self, log, buf);
        widgets::timeline::render(self, bar, buf);
        widgets::keys::render(self, keys, buf);
        if self.help_shown() {
            widgets::help::render(self, inner, buf);
        }
    }
}

pub(crate) fn too_small(area: Rect, buf: &mut Buffer) {
    let text = vec![
        Line::from(Span::styled(
            "clew: the terminal is too small",
            super::style::bold(),
        )),
        Line::from(format!(
            "This one is {} × {} cells;",
            area.width, area.height
        )),
        Line::from(format!(
            "the stepper needs at least {MIN_WIDTH} × {MIN_HEIGHT}."
        )),
        Line::from("Enlarge the window (it redraws at once), or press q to quit."),
    ];
    Paragraph::new(text)
        .wrap(Wrap { trim: true })
        .render(area, buf);
}
