//! The compare screen: per side a header line and the stepper's own world,
//! hypothesis and costs panels; under them both totals and their ratio.

use super::Compare;
use crate::replay::count;
use crate::tui::app::{App, Mode};
use crate::tui::{style, ui, widgets};
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget};

impl Widget for &Compare {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if area.width < ui::MIN_WIDTH || area.height < ui::MIN_HEIGHT {
            ui::too_small(area, buf);
            return;
        }
        let [a, b] = [self.side(0), self.side(1)];
        let state = if self.playing {
            "▶ playing"
        } else {
            "‖ paused"
        };
        let speed = format!(" {state} {}/s ", self.speed());
        // The longest title that leaves the play state its room.
        let room = usize::from(area.width).saturating_sub(speed.chars().count() + 17);
        let (name, la, lb) = (
            &a.run.scenario.spec.name,
            a.run.choice.label(),
            b.run.choice.label(),
        );
        let title = [
            format!("· {name} · A {la} vs B {lb} "),
            format!("· A {la} vs B {lb} "),
            format!("· {name} "),
        ]
        .into_iter()
        .find(|t| t.chars().count() <= room)
        .unwrap_or_default();
        let mut outer = Block::bordered()
            .title(Line::from(vec![
                Span::styled(" clew compare ", style::bold()),
                Span::raw(title),
            ]))
            .title_top(Line::raw(speed).right_aligned());
        // A status too long for the border wraps onto rows of its own.
        let status_rows = widgets::status::rows(self.status(), area.width);
        if let Some(title) = widgets::status::title(self.status(), area.width) {
            outer = outer.title_bottom(title);
        }
        outer.render(area, buf);
        let Areas {
            inner,
            columns,
            summary,
            keys,
            status,
        } = areas(self, area);
        widgets::status::render(self.status().filter(|_| status_rows > 0), status, buf);
        for (i, col) in columns.into_iter().enumerate() {
            let name = if i == 0 { "A" } else { "B" };
            side(self.side(i), name, self.pseudocode, col, buf);
        }
        totals(self, summary, buf);
        key_line(self, keys, buf);
        if self.help_shown() {
            help(self.help_scroll, inner, buf);
        }
    }
}

/// Where compare draws, for drawing and the mouse alike.
pub(super) struct Areas {
    inner: Rect,
    /// Side A's column and side B's.
    pub columns: [Rect; 2],
    summary: Rect,
    keys: Rect,
    status: Rect,
}

pub(super) fn areas(c: &Compare, area: Rect) -> Areas {
    let status_rows = widgets::status::rows(c.status(), area.width);
    let inner = Block::bordered().inner(area);
    let [main, summary, keys, status] = Layout::vertical([
        Constraint::Fill(1),
        Constraint::Length(2),
        Constraint::Length(1),
        Constraint::Length(status_rows),
    ])
    .areas(inner);
    let columns =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(main);
    Areas {
        inner,
        columns,
        summary,
        keys,
        status,
    }
}

/// A side column's header, world, hypothesis and (given room) costs.
pub(super) fn side_areas(area: Rect) -> [Rect; 4] {
    let costs = if area.height >= 30 { 9 } else { 0 };
    Layout::vertical([
        Constraint::Length(1),
        Constraint::Fill(1),
        Constraint::Length(7),
        Constraint::Length(costs),
    ])
    .areas(area)
}

/// One side: its header, then the world (or with `code` its pseudocode),
/// the hypothesis and, given room, the costs.
fn side(app: &App, name: &str, code: bool, area: Rect, buf: &mut Buffer) {
    let [head, world, hypothesis, cost] = side_areas(area);
    let costs = cost.height;
    let more = if app.running() { "…" } else { "" };
    let augs = app.observer().activity().augmentations;
    let (k, n) = (app.step(), app.total());
    let name = format!(" {name} · {} ", app.run.choice.label());
    // The longest that fits, one cell short of the column so the two
    // headers never run together.
    let room = usize::from(head.width).saturating_sub(name.chars().count() + 1);
    let rest = [
        format!(
            "· step {k} / {n}{more} · {}",
            count(augs, "augmentation", "augmentations")
        ),
        format!("· step {k} / {n}{more} · {augs} aug."),
        format!("· {k}/{n}{more} · {augs} aug."),
        format!("· {k}/{n}{more}"),
    ]
    .into_iter()
    .find(|r| r.chars().count() <= room)
    .unwrap_or_default();
    Paragraph::new(Line::from(vec![
        Span::styled(name, style::bold()),
        Span::raw(rest),
    ]))
    .render(head, buf);
    if code {
        widgets::pseudocode::render(app, world, buf);
    } else {
        widgets::world::render(app, world, buf);
    }
    widgets::hypothesis::render(app, hypothesis, buf);
    if costs > 0 {
        widgets::costs::render(app, cost, buf);
    }
}

fn ratio(a: u64, b: u64) -> String {
    if b == 0 {
        "—".into()
    } else {
        format!("{:.2}", a as f64 / b as f64)
    }
}

/// The crossings so far and in the whole runs, and A / B for both.
fn totals(c: &Compare, area: Rect, buf: &mut Buffer) {
    let [a, b] = [c.side(0), c.side(1)];
    let (na, nb) = (
        a.observer().body().costs().total(),
        b.observer().body().costs().total(),
    );
    let (ta, tb) = (a.total() as u64, b.total() as u64);
    let so_far = if a.running() || b.running() {
        "so far, runs still going"
    } else {
        "whole runs"
    };
    let lines = vec![
        Line::from(vec![
            Span::styled(format!(" {:<11} ", "now"), style::bold()),
            Span::raw(format!(
                "A {} · B {} · ",
                count(na, "crossing", "crossings"),
                count(nb, "crossing", "crossings")
            )),
            Span::styled(format!("A/B = {}", ratio(na, nb)), style::bold()),
        ]),
        Line::from(vec![
            Span::styled(format!(" {so_far:<11} "), style::bold()),
            Span::raw(format!(
                "A {} · B {} · ",
                count(ta, "crossing", "crossings"),
                count(tb, "crossing", "crossings")
            )),
            Span::styled(format!("A/B = {}", ratio(ta, tb)), style::bold()),
        ]),
    ];
    Paragraph::new(lines).render(area, buf);
}

fn key_line(c: &Compare, area: Rect, buf: &mut Buffer) {
    let line = match c.mode() {
        Mode::GoTo(digits) => Line::from(vec![
            Span::styled(" go to step (both sides): ", style::bold()),
            Span::styled(format!("{digits}_"), style::touched()),
            Span::raw("   (Enter goes, Esc cancels)"),
        ]),
        Mode::Normal | Mode::Inspect(_) => widgets::keys::line(widgets::keys::COMPARE, area.width),
    };
    Paragraph::new(line).render(area, buf);
}

const NOTES: &[&str] = &[
    "Two runs on one world. Stepping by crossings keeps both at the same \
     step k; } and { align them by augmentation count instead: after k \
     augmentations each map S holds k edges, so the costs show what each \
     algorithm paid for the same amount of map.",
    "\"now\" compares the crossings up to the shown steps, the line under \
     it the whole runs (so far, while a live run goes on).",
];

/// How far compare's help can scroll at the smallest screen.
pub(super) fn max_help_scroll() -> usize {
    widgets::help::max_scroll_of(widgets::keys::COMPARE, NOTES)
}

fn help(scroll: usize, area: Rect, buf: &mut Buffer) {
    widgets::help::overlay("Compare", widgets::keys::COMPARE, NOTES, scroll, area, buf);
}
