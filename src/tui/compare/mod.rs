//! `clew compare`: two runs on one world, side by side, stepped together.
//!
//! Each side is a whole stepper [`App`] (its own timeline, live run and
//! position), drawn with the stepper's own panels; this module only decides
//! how the two move together:
//! - → / ← step each side one crossing, so sides that start together stay at
//!   the same crossing count (Space plays the same way; g N goes to step N);
//! - } / { align by augmentation count: both go to just after their k-th
//!   augmentation, k one more (less) than where the sides are, so both maps
//!   S then hold the same number of edges and the costs show what each paid
//!   for them;
//! - ] / [, Home, End and Tab act on each side as in the stepper;
//! - p shows both algorithms' pseudocode in place of the world panes, each
//!   with its current line lit, and s saves both runs as traces.

mod ui;

use super::action::{self, Action};
use super::app::{App, Mode, SPEEDS};
use super::term::Screen;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyEvent, MouseButton, MouseEvent, MouseEventKind};
use ratatui::layout::Rect;
use ratatui::widgets::Widget;
use std::time::Duration;

const DEFAULT_SPEED: usize = 3;

pub struct Compare {
    pub(crate) sides: [App; 2],
    pub(crate) playing: bool,
    pub(crate) speed: usize,
    owed: f64,
    pub(crate) mode: Mode,
    pub(crate) help: bool,
    pub(crate) help_scroll: usize,
    /// Whether the pseudocode replaces the world panes (`p`).
    pub(crate) pseudocode: bool,
    pub(crate) status: Option<String>,
    quit: bool,
    /// The size the last frame was drawn at, for the mouse.
    screen: Rect,
}

impl Compare {
    /// Both sides must be runs on the same scenario.
    pub fn new(a: App, b: App) -> Compare {
        Compare {
            sides: [a, b],
            playing: false,
            speed: DEFAULT_SPEED,
            owed: 0.0,
            mode: Mode::Normal,
            help: false,
            help_scroll: 0,
            pseudocode: false,
            screen: Rect::new(0, 0, 120, 40),
            status: Some(
                "→ steps both by a crossing, } both to the next augmentation, ? explains".into(),
            ),
            quit: false,
        }
    }

    pub fn side(&self, i: usize) -> &App {
        &self.sides[i]
    }

    pub fn mode(&self) -> &Mode {
        &self.mode
    }

    pub fn help_shown(&self) -> bool {
        self.help
    }

    pub fn speed(&self) -> u32 {
        SPEEDS[self.speed]
    }

    pub fn status(&self) -> Option<&str> {
        self.status.as_deref()
    }

    fn running(&self) -> bool {
        self.sides.iter().any(App::running)
    }

    fn at_end(side: &App) -> bool {
        side.position() == side.timeline().len()
    }

    /// Augmentations applied at a side's position.
    fn count(side: &App) -> usize {
        side.observer().activity().augmentations as usize
    }

    /// The position just after a side's k-th augmentation (0: step 0).
    fn after(side: &App, k: usize) -> Option<usize> {
        match k {
            0 => Some(side.step_position(0)),
            k => side.augmentation_positions().get(k - 1).copied(),
        }
    }

    /// `}`: both to just after augmentation k, one more than the further
    /// side. A side with no augmentation k goes to (or stays at) its last.
    fn next_augmentation(&mut self) {
        let k = self.sides.iter().map(Self::count).max().unwrap_or(0) + 1;
        let have: Vec<bool> = self
            .sides
            .iter()
            .map(|s| Self::after(s, k).is_some())
            .collect();
        let yet = if self.running() {
            " yet (a run is still going)"
        } else {
            ""
        };
        if !have.contains(&true) {
            // No augmentation k: a side short of the last one both runs
            // have catches up to it; none goes back, none claims one that
            // does not exist.
            let last = self
                .sides
                .iter()
                .map(|s| s.augmentation_positions().len())
                .min()
                .unwrap_or(0);
            let mut moved = Vec::new();
            for (side, name) in self.sides.iter_mut().zip(["A", "B"]) {
                if let Some(p) = Self::after(side, last).filter(|&p| p > side.position()) {
                    side.show(p);
                    moved.push(name);
                }
            }
            self.status = Some(if let [name] = moved[..] {
                let other = if name == "A" { "B" } else { "A" };
                format!(
                    "augmentation {last} is the last{yet}: {name} goes just after it, {other} stays past it"
                )
            } else if !moved.is_empty() {
                format!(
                    "both sides just after augmentation {last}, the last{yet}: S has {} on each side",
                    crate::replay::count(last as u64, "edge", "edges")
                )
            } else {
                format!(
                    "no augmentation after {last}, the last{yet}: both sides stay where they are"
                )
            });
            return;
        }
        let mut short = Vec::new();
        for ((side, has), name) in self.sides.iter_mut().zip(&have).zip(["A", "B"]) {
            let j = if *has {
                k
            } else {
                short.push(format!(
                    "{name} has only {}{yet}, and stays at its last",
                    crate::replay::count(
                        side.augmentation_positions().len() as u64,
                        "augmentation",
                        "augmentations"
                    )
                ));
                side.augmentation_positions().len()
            };
            if let Some(p) = Self::after(side, j).filter(|&p| *has || p > side.position()) {
                side.show(p);
            }
        }
        let last = !self.running()
            && self
                .sides
                .iter()
                .all(|s| s.augmentation_positions().len() == k);
        self.status = Some(if short.is_empty() {
            format!(
                "both sides just after augmentation {k}{}: S has {} on each side",
                if last { ", the last" } else { "" },
                crate::replay::count(k as u64, "edge", "edges")
            )
        } else {
            format!(
                "just after augmentation {k} where there is one; {}",
                short.join("; ")
            )
        });
    }

    /// `{`: both to just after augmentation k, one less than the nearer side.
    fn prev_augmentation(&mut self) {
        let k = self
            .sides
            .iter()
            .map(|s| {
                let c = Self::count(s);
                if Self::after(s, c) == Some(s.position()) {
                    c.saturating_sub(1)
                } else {
                    c
                }
            })
            .min()
            .unwrap_or(0);
        for side in &mut self.sides {
            if let Some(p) = Self::after(side, k) {
                side.show(p);
            }
        }
        self.status = Some(match k {
            0 => "both sides at the start".into(),
            k => format!(
                "both sides just after augmentation {k}: S has {} on each side",
                crate::replay::count(k as u64, "edge", "edges")
            ),
        });
    }

    /// `s`: both runs as traces, each under its side's save directory.
    fn save(&mut self, gzip: bool) {
        let saved: Vec<String> = self
            .sides
            .iter_mut()
            .zip(["A", "B"])
            .map(
                |(side, name)| match side.save_now_as(gzip || side.saves_gzipped()) {
                    Ok(path) => format!("{name} saved {}", path.display()),
                    Err(why) => format!("{name} not saved: {why}"),
                },
            )
            .collect();
        self.status = Some(saved.join(" · "));
    }

    pub fn update(&mut self, action: Action) {
        if !matches!(action, Action::Digit(_) | Action::Erase | Action::GoTo) {
            self.status = None;
        }
        match action {
            Action::TogglePlay => {
                self.playing = !self.playing;
                self.owed = 0.0;
                if self.playing && self.sides.iter().all(Self::at_end) && !self.running() {
                    for side in &mut self.sides {
                        side.go_to_step(0);
                    }
                }
            }
            Action::Forward => {
                self.playing = false;
                for side in &mut self.sides {
                    side.forward(1);
                }
            }
            Action::Back => {
                self.playing = false;
                for side in &mut self.sides {
                    side.back();
                }
            }
            Action::NextAugmentation => self.next_augmentation(),
            Action::PrevAugmentation => self.prev_augmentation(),
            Action::NextEvent
            | Action::PrevEvent
            | Action::Home
            | Action::End
            | Action::ToggleView
            | Action::ZoomIn
            | Action::ZoomOut
            | Action::Pan(..)
            | Action::ToggleFollow
            | Action::ToggleLabels => {
                for side in &mut self.sides {
                    side.update(action);
                }
            }
            Action::Faster => self.speed = (self.speed + 1).min(SPEEDS.len() - 1),
            Action::Slower => self.speed = self.speed.saturating_sub(1),
            Action::GoTo => {
                self.playing = false;
                self.mode = Mode::GoTo(String::new());
            }
            Action::Digit(d) => {
                if let Mode::GoTo(s) = &mut self.mode
                    && s.len() < 12
                {
                    s.push(char::from(b'0' + d));
                }
            }
            Action::Erase => {
                if let Mode::GoTo(s) = &mut self.mode {
                    s.pop();
                }
            }
            Action::Submit => {
                if let Mode::GoTo(s) = std::mem::replace(&mut self.mode, Mode::Normal)
                    && let Ok(k) = s.parse::<usize>()
                {
                    for side in &mut self.sides {
                        side.go_to_step(k);
                    }
                }
            }
            Action::Cancel => {
                self.mode = Mode::Normal;
                self.help = false;
            }
            Action::TogglePseudocode => self.pseudocode = !self.pseudocode,
            Action::Save => self.save(false),
            Action::SaveGzip => self.save(true),
            Action::Help => {
                self.help = !self.help;
                self.help_scroll = 0;
            }
            Action::HelpScroll(by) => {
                self.help_scroll = self
                    .help_scroll
                    .saturating_add_signed(isize::from(by))
                    .min(ui::max_help_scroll());
            }
            Action::LogUp | Action::LogDown | Action::Inspect => {}
            Action::Quit => self.quit = true,
        }
    }
}

impl Screen for Compare {
    fn drain(&mut self, budget: Duration) {
        for side in &mut self.sides {
            side.drain(budget / 2);
        }
    }

    fn tick(&mut self, dt: Duration) {
        if !self.playing {
            return;
        }
        let speed = f64::from(self.speed());
        self.owed = (self.owed + speed * dt.as_secs_f64()).min(speed.max(1.0));
        let n = self.owed.floor() as usize;
        if n == 0 {
            return;
        }
        self.owed -= n as f64;
        if self.sides.iter().all(Self::at_end) {
            if !self.running() {
                self.playing = false;
                self.status = Some("end of both runs".into());
            }
            return;
        }
        for side in &mut self.sides {
            side.forward(n);
        }
    }

    fn busy(&self) -> bool {
        self.playing || self.running()
    }

    fn quitting(&self) -> bool {
        self.quit
    }

    fn key(&mut self, key: KeyEvent) {
        if let Some(a) = action::for_key(key, &self.mode, self.help) {
            self.update(a);
        }
    }

    fn mouse(&mut self, ev: MouseEvent) {
        // The world panes take the wheel and drags as the stepper's does,
        // each side its own; nothing else on this screen is a target.
        if self.help || self.pseudocode {
            return;
        }
        let columns = ui::areas(self, self.screen).columns;
        let at = ratatui::layout::Position::new(ev.column, ev.row);
        for (side, col) in self.sides.iter_mut().zip(columns) {
            let world = ui::side_areas(col)[1];
            let down = matches!(ev.kind, MouseEventKind::Down(MouseButton::Left));
            if down && world.contains(at) {
                // Compare has no inspector: a press only starts a drag.
                side.drag = Some(at);
            } else if world.contains(at) || side.drag.is_some() {
                side.mouse_in_world(ev, world);
            }
        }
    }

    fn resize(&mut self, area: Rect) {
        self.screen = area;
    }

    fn draw(&self, area: Rect, buf: &mut Buffer) {
        self.render(area, buf)
    }
}

/// Draws `compare` into a plain-text grid, for tests.
pub fn render_text(compare: &Compare, width: u16, height: u16) -> String {
    let area = Rect::new(0, 0, width, height);
    let mut buf = Buffer::empty(area);
    compare.render(area, &mut buf);
    let mut out = String::new();
    for y in 0..height {
        let line: String = (0..width).map(|x| buf[(x, y)].symbol()).collect();
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}
