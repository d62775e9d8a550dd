//! The compare screen: per side a header line and the stepper's own world,
//! hypothesis and costs panels; under them both totals and their ratio.

use super::Compare;
use crate::replay::count;
use crate::tui::app::{App, Mode};
use crate::tui::{style, ui, widgets};
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget, Wrap};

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
        let mut outer = Block::bordered()
            .title(Line::from(vec![
                Span::styled(" clew compare ", style::bold()),
                Span::raw(format!(
                    "· {} · A {} vs B {} ",
                    a.run.scenario.spec.name,
                    a.run.choice.label(),
                    b.run.choice.label()
                )),
            ]))
            .title_top(Line::raw(format!(" {state} {}/s ", self.speed())).right_aligned());
        if let Some(status) = self.status() {
            outer = outer.title_bottom(Line::from(Span::styled(
                format!(" {status} "),
                style::bold(),
            )));
        }
        let inner = outer.inner(area);
        outer.render(area, buf);
        let [main, summary, keys] = Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(2),
            Constraint::Length(1),
        ])
        .areas(inner);
        let columns: [Rect; 2] =
            Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)])
                .areas(main);
        for (i, col) in columns.into_iter().enumerate() {
            let name = if i == 0 { "A" } else { "B" };
            side(self.side(i), name, self.pseudocode, col, buf);
        }
        totals(self, summary, buf);
        key_line(self, keys, buf);
        if self.help_shown() {
            help(inner, buf);
        }
    }
}

/// One side: its header, then the world (or with `code` its pseudocode),
/// the hypothesis and, given room, the costs.
fn side(app: &App, name: &str, code: bool, area: Rect, buf: &mut Buffer) {
    let costs = if area.height >= 30 { 9 } else { 0 };
    let [head, world, hypothesis, cost] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Fill(1),
        Constraint::Length(7),
        Constraint::Length(costs),
    ])
    .areas(area);
    let more = if app.running() { "…" } else { "" };
    let augs = app.observer().activity().augmentations;
    Paragraph::new(Line::from(vec![
        Span::styled(
            format!(" {name} · {} ", app.run.choice.label()),
            style::bold(),
        ),
        Span::raw(format!(
            "· step {} / {}{more} · {augs} augmentation{}",
            app.step(),
            app.total(),
            if augs == 1 { "" } else { "s" }
        )),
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
        Mode::Normal => widgets::keys::line(KEY_LINE, area.width),
    };
    Paragraph::new(line).render(area, buf);
}

/// The key line, most useful first.
const KEY_LINE: &[(&str, &str)] = &[
    ("space", "play"),
    ("←/→", "step both"),
    ("{ }", "augmentation k"),
    ("[ ]", "event"),
    ("p", "code"),
    ("s", "save"),
    ("g", "go to"),
    ("+/-", "speed"),
    ("Tab", "view"),
    ("?", "help"),
    ("q", "quit"),
];

const KEYS: &[(&str, &str)] = &[
    ("Space", "play or pause both, crossing by crossing"),
    ("→ or l", "one crossing forward on each side"),
    ("← or h", "one crossing back on each side"),
    (
        "} and {",
        "both to just after their next / previous augmentation k",
    ),
    (
        "] and [",
        "each side to its next / previous hypothesis result",
    ),
    ("Home, End", "both to the start, to the end"),
    ("+ and -", "play faster / slower (crossings per second)"),
    ("g N Enter", "both to step N"),
    ("Tab", "world panes: ground truth / the robot's map S"),
    ("p", "pseudocode of both algorithms in place of the worlds"),
    ("s", "save both runs as traces (clew replay opens each)"),
    ("?", "this help (Esc closes it)"),
    ("q, Esc", "quit"),
];

fn help(area: Rect, buf: &mut Buffer) {
    let [area] = Layout::horizontal([Constraint::Length(78)])
        .flex(Flex::Center)
        .areas(area);
    let [area] = Layout::vertical([Constraint::Length(24)])
        .flex(Flex::Center)
        .areas(area);
    Clear.render(area, buf);
    let mut lines: Vec<Line> = KEYS
        .iter()
        .map(|(k, w)| {
            Line::from(vec![
                Span::styled(format!(" {k:<11}"), style::bold()),
                Span::raw(*w),
            ])
        })
        .collect();
    lines.push(Line::raw(""));
    for text in [
        "Two runs on one world. Stepping by crossings keeps both at the same \
         step k; } and { align them by augmentation count instead: after k \
         augmentations each map S holds k edges, so the costs show what each \
         algorithm paid for the same amount of map.",
        "\"now\" compares the crossings up to the shown steps, the line under \
         it the whole runs (so far, while a live run goes on).",
    ] {
        lines.push(Line::raw(format!(" {text}")));
    }
    Paragraph::new(lines)
        .wrap(Wrap { trim: false })
        .block(Block::bordered().title(Span::styled(
            " Compare · keys (? or Esc closes) ",
            style::title(),
        )))
        .render(area, buf);
}
