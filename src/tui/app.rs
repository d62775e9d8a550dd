//! The stepper's state and how actions change it. Rendering reads this and
//! nothing else (see `ui.rs`), so any state can be drawn without a terminal.
//!
//! A *step* is one edge crossing. The stepper stands at a position in the
//! event stream; "step k" is the position just before crossing k + 1, so the
//! screen shows crossing k with everything it led to (a rejection, an
//! augmentation, the next edge taken from U). Step 0 is the start, with what
//! the robot does before its first crossing (tying the string, taking e).

use super::action::Action;
use super::layout;
use super::map_view::{MapView, Placed};
use super::view::WorldView;
use crate::algo::Choice;
use crate::event::Event;
use crate::replay::{Contradiction, Observer, Timeline};
use crate::run::{Live, Outcome};
use crate::scenario::Scenario;
use crate::trace::Trace;
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::mpsc::TryRecvError;
use std::time::{Duration, Instant};

/// Play speeds, in crossings per second.
pub const SPEEDS: &[u32] = &[
    1, 2, 5, 10, 20, 50, 100, 200, 500, 1_000, 2_000, 5_000, 10_000, 20_000, 50_000, 100_000,
];
const DEFAULT_SPEED: usize = 3;
/// Events of a live run kept at most, so that a run far too long to watch
/// (fixed-epsilon on a large world) cannot exhaust memory.
pub const LIVE_EVENT_CAP: usize = 5_000_000;

/// Which picture the world pane shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// The world as the observer sees it, with what the robot knows on it.
    Truth,
    /// S as the robot knows it: no positions, its own numbering.
    Robot,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Mode {
    Normal,
    /// `g` was pressed; the digits typed so far.
    GoTo(String),
    /// `i` was pressed: the map vertex to inspect, as typed so far.
    Inspect(String),
}

/// What was run: enough to name it and to save it.
pub struct Run {
    pub scenario: Scenario,
    pub choice: Choice,
    pub max_crossings: Option<u64>,
}

pub struct App {
    pub(crate) run: Run,
    pub(crate) timeline: Timeline,
    /// The observer state at `pos`.
    pub(crate) obs: Observer,
    /// Events applied.
    pub(crate) pos: usize,
    live: Option<Live>,
    pub(crate) outcome: Option<Outcome>,
    pub(crate) playing: bool,
    pub(crate) speed: usize,
    /// Crossings owed to playback since the last tick.
    owed: f64,
    pub(crate) view: View,
    /// Whether the pseudocode panel is shown (`p`).
    pub(crate) pseudocode: bool,
    /// Log lines scrolled back from the current event.
    pub(crate) log_scroll: usize,
    pub(crate) mode: Mode,
    pub(crate) help: bool,
    /// Lines the help overlay is scrolled down by.
    pub(crate) help_scroll: usize,
    pub(crate) status: Option<String>,
    pub(crate) quit: bool,
    /// Positions just after each augmentation event.
    pub(crate) augmentations: Vec<usize>,
    /// For each augmentation: the step it came at, and whether it was a loop
    /// (for the timeline's marks, without a search per mark per frame).
    pub(crate) augmentation_marks: Vec<(usize, bool)>,
    /// Positions just after each hypothesis result, augmentation or Done.
    marks: Vec<usize>,
    pub(crate) error: Option<Contradiction>,
    /// Drawing positions of the world's vertices.
    pub(crate) positions: Vec<(f64, f64)>,
    /// The trace this app replays, when it replays one (saved as it is).
    trace: Option<Trace>,
    /// Events a live run may bring in before the stepper stops it.
    event_cap: usize,
    /// Where `s` saves (the current directory by default).
    save_dir: PathBuf,
    /// Whether `s` saves gzipped (`S` always does).
    save_gzip: bool,
    /// The file a replay shows, which `s` need not write again.
    replay_of: Option<PathBuf>,
    /// A typical edge length at those positions, for drawing self-loops.
    pub(crate) unit: f64,
    /// Zoom, pan, follow and labels of the world pane.
    pub(crate) world_view: WorldView,
    /// The robot's map laid out augmentation by augmentation (a memo: the
    /// picture depends only on the run and the step).
    map_view: RefCell<MapView>,
    /// The map vertex whose knowledge the Sets panel shows instead.
    pub(crate) inspected: Option<usize>,
    /// The screen the last frame was drawn on.
    pub(crate) screen: ratatui::layout::Rect,
    /// Where a mouse drag was last seen.
    pub(crate) drag: Option<ratatui::layout::Position>,
    /// For each world edge (in `World::edges` order), whether it is drawn
    /// bent because a straight line would pass through another vertex.
    bent: Vec<bool>,
    /// The grid the world's picture lies on, worked out on first use.
    world_grid: std::cell::OnceCell<Option<(f64, f64)>>,
}

impl App {
    fn new(run: Run) -> App {
        let world = std::sync::Arc::clone(&run.scenario.world);
        let length = run.choice.string();
        let positions = layout::positions(&world, run.scenario.positions.as_ref());
        let unit = layout::typical_edge(&world, &positions);
        let ends: Vec<(usize, usize)> = world.edges().map(|(v, _, e)| (v, e.vertex)).collect();
        let bent = super::widgets::world::scene::through_vertex(&positions, &ends, unit);
        let _ = length;
        let timeline = Timeline::for_choice(std::sync::Arc::clone(&world), &run.choice);
        let obs = timeline.at(0);
        App {
            run,
            timeline,
            obs,
            pos: 0,
            live: None,
            outcome: None,
            playing: false,
            speed: DEFAULT_SPEED,
            owed: 0.0,
            view: View::Truth,
            pseudocode: false,
            log_scroll: 0,
            mode: Mode::Normal,
            help: false,
            help_scroll: 0,
            status: Some(
                "Space plays, → steps a crossing, p shows the pseudocode, ? explains".into(),
            ),
            quit: false,
            augmentations: Vec::new(),
            augmentation_marks: Vec::new(),
            marks: Vec::new(),
            error: None,
            positions,
            trace: None,
            event_cap: LIVE_EVENT_CAP,
            save_dir: PathBuf::new(),
            save_gzip: false,
            replay_of: None,
            unit,
            world_view: WorldView::default(),
            map_view: RefCell::new(MapView::default()),
            inspected: None,
            screen: ratatui::layout::Rect::new(0, 0, 120, 40),
            drag: None,
            bent,
            world_grid: std::cell::OnceCell::new(),
        }
    }

    /// A finished run (or a loaded trace), all of its events at hand.
    pub fn recorded(run: Run, events: Vec<Event>, outcome: Option<Outcome>) -> App {
        let mut app = App::new(run);
        for e in events {
            if !app.ingest_one(e) {
                break;
            }
        }
        app.outcome = outcome;
        app.go_to_step(0);
        app
    }

    /// A checked timeline (e.g. a loaded trace's), all of its events at hand.
    pub fn from_timeline(run: Run, timeline: Timeline) -> App {
        let mut app = App::new(run);
        app.timeline = timeline;
        for at in 1..=app.timeline.len() {
            app.mark(at);
        }
        app.go_to_step(0);
        app
    }

    /// A loaded trace, its timeline already built (and so checked).
    pub fn replay(run: Run, timeline: Timeline, mut trace: Trace) -> App {
        // The timeline holds the events; the trace keeps the rest.
        trace.events = Vec::new();
        let mut app = App::from_timeline(run, timeline);
        app.trace = Some(trace);
        app
    }

    /// Saves to `dir` instead of the current directory.
    pub fn save_to(&mut self, dir: &Path) {
        self.save_dir = dir.to_path_buf();
    }

    /// Makes `s` save gzipped (`.ron.gz`), as `S` does.
    pub fn save_gzipped(&mut self, gzip: bool) {
        self.save_gzip = gzip;
    }

    /// Names the file this replay shows: the header says so, and `s` does
    /// not write a copy of it.
    pub fn replaying(&mut self, file: &Path) {
        self.replay_of = Some(file.to_path_buf());
    }

    pub fn saves_gzipped(&self) -> bool {
        self.save_gzip
    }

    /// The file a replay shows.
    pub fn replay_file(&self) -> Option<&Path> {
        self.replay_of.as_deref()
    }

    /// A run still going on its own thread; `drain` brings its events in.
    pub fn live(run: Run, live: Live) -> App {
        let mut app = App::new(run);
        app.live = Some(live);
        app
    }

    /// Whether the run may still produce events.
    pub fn running(&self) -> bool {
        self.live.is_some()
    }

    pub fn quitting(&self) -> bool {
        self.quit
    }

    /// Takes the live run's events for at most `budget`, so a fast algorithm
    /// never holds up a frame.
    pub fn drain(&mut self, budget: Duration) {
        if self.live.is_none() {
            return;
        }
        let started = Instant::now();
        let mut taken = 0usize;
        let mut ended = false;
        let mut capped = false;
        while let Some(live) = &self.live {
            match live.events.try_recv() {
                Ok(e) => {
                    if !self.ingest_one(e) {
                        ended = true;
                        break;
                    }
                    taken += 1;
                    if self.timeline.len() >= self.event_cap {
                        capped = true;
                        break;
                    }
                    if taken.is_multiple_of(256) && started.elapsed() >= budget {
                        break;
                    }
                }
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => {
                    ended = true;
                    break;
                }
            }
        }
        // Step 0 is everything before the first crossing: while the run is
        // still producing it, the screen keeps up with it.
        if self.step() == 0 && self.pos < self.settled(0) {
            self.seek(self.settled(0));
        }
        if !(ended || capped) {
            return;
        }
        // Dropping the receiver stops a run that is still going.
        let Some(live) = self.live.take() else { return };
        let outcome = live.finish();
        if self.error.is_none() {
            self.status = Some(match (&outcome.halt, &outcome.check) {
                _ if capped => format!(
                    "the stepper stopped the run after {} crossings: it keeps at most {} events \
                     (use --max-crossings, or clew run for the whole run)",
                    self.total(),
                    self.event_cap
                ),
                (Some(h), _) => format!("the run stopped: {h}"),
                (None, Ok(())) => "the run is complete; its map matches the world".into(),
                (None, Err(m)) => format!("the run ended with a wrong map: {m}"),
            });
        }
        self.outcome = Some(outcome);
    }

    /// Keeps at most `cap` events of a live run (the default bounds memory to
    /// about a gigabyte); the run is stopped there.
    pub fn cap_events(&mut self, cap: usize) {
        self.event_cap = cap.max(1);
    }

    /// Appends one event; false when it contradicts the world (a bug or a bad
    /// trace), which stops the feed.
    fn ingest_one(&mut self, e: Event) -> bool {
        if let Err(c) = self.timeline.push(e) {
            self.status = Some(format!("the event stream contradicts the world: {c}"));
            self.error = Some(c);
            return false;
        }
        self.mark(self.timeline.len());
        true
    }

    /// Notes the event just before position `at` for the jumps.
    fn mark(&mut self, at: usize) {
        let e = &self.timeline.event(at - 1);
        if e.is_augmentation() {
            self.augmentations.push(at);
            self.augmentation_marks.push((
                self.timeline.crossings_within(at),
                matches!(e, Event::Loop { .. }),
            ));
        }
        if e.is_augmentation()
            || matches!(
                e,
                Event::Reject { .. } | Event::Confirm | Event::Defer { .. } | Event::Done
            )
        {
            self.marks.push(at);
        }
    }

    // Positions and steps.

    /// Crossings in the run so far.
    pub fn total(&self) -> usize {
        self.timeline.crossing_count()
    }

    /// The current step: crossings made so far.
    pub fn step(&self) -> usize {
        self.timeline.crossings_within(self.pos)
    }

    pub fn position(&self) -> usize {
        self.pos
    }

    pub fn observer(&self) -> &Observer {
        &self.obs
    }

    pub fn timeline(&self) -> &Timeline {
        &self.timeline
    }

    pub fn view(&self) -> View {
        self.view
    }

    pub fn playing(&self) -> bool {
        self.playing
    }

    pub fn speed(&self) -> u32 {
        SPEEDS[self.speed]
    }

    pub fn status(&self) -> Option<&str> {
        self.status.as_deref()
    }

    pub fn mode(&self) -> &Mode {
        &self.mode
    }

    pub fn pseudocode_shown(&self) -> bool {
        self.pseudocode
    }

    pub fn help_shown(&self) -> bool {
        self.help
    }

    /// The world's grid (see `widgets::world::frame::grid_units`), computed
    /// by `find` the first time.
    pub(crate) fn world_grid(
        &self,
        find: impl FnOnce() -> Option<(f64, f64)>,
    ) -> Option<(f64, f64)> {
        *self.world_grid.get_or_init(find)
    }

    /// Whether the world lies on a grid, once the pane has looked.
    pub(crate) fn world_grid_known(&self) -> bool {
        matches!(self.world_grid.get(), Some(Some(_)))
    }

    pub(crate) fn bent_edges(&self) -> &[bool] {
        &self.bent
    }

    pub fn world_view(&self) -> &WorldView {
        &self.world_view
    }

    /// The map vertex being inspected, if any.
    pub fn inspected(&self) -> Option<usize> {
        self.inspected.filter(|&v| v < self.obs.map().n())
    }

    /// S's drawing positions at this step (see `map_view`).
    pub fn map_layout(&self) -> std::rc::Rc<Placed> {
        let done = self.obs.activity().augmentations as usize;
        self.map_view
            .borrow_mut()
            .placed(&self.timeline, done, || self.map_rows())
    }

    /// Breadth-first rows of the map as it is, for a map too large for the
    /// layout chain.
    fn map_rows(&self) -> Placed {
        let map = self.obs.map();
        let pos = layout::layers(
            map.n(),
            |v| {
                map.doors(v)
                    .filter_map(|d| match d {
                        crate::algo::Door::To(t) => Some(t.v as usize),
                        _ => None,
                    })
                    .collect()
            },
            0,
        );
        let stubs = (0..map.n())
            .map(|v| {
                let d = map.degree(v).max(1) as f64;
                (0..map.degree(v))
                    .map(|i| {
                        let a = std::f64::consts::TAU * i as f64 / d;
                        (pos[v].0 + 0.35 * a.sin(), pos[v].1 + 0.35 * a.cos())
                    })
                    .collect()
            })
            .collect();
        Placed { pos, stubs }
    }

    /// The position of step k (see the module comment).
    fn settled(&self, k: usize) -> usize {
        if k < self.total() {
            self.timeline.events_through_crossing(k + 1) - 1
        } else {
            self.timeline.len()
        }
    }

    pub(crate) fn seek(&mut self, target: usize) {
        let target = target.min(self.timeline.len());
        self.timeline.seek(&mut self.obs, target);
        self.pos = target;
        self.log_scroll = 0;
    }

    /// Shows the position after `position` events (clamped), with no status
    /// line: what an export draws.
    pub fn show(&mut self, position: usize) {
        self.seek(position);
        self.status = None;
        self.playing = false;
    }

    /// Positions just after each augmentation event.
    pub fn augmentation_positions(&self) -> &[usize] {
        &self.augmentations
    }

    /// The position of step k: just before crossing k + 1, or the end.
    pub fn step_position(&self, k: usize) -> usize {
        self.settled(k.min(self.total()))
    }

    /// Goes to step k (clamped to the run so far).
    pub fn go_to_step(&mut self, k: usize) {
        self.seek(self.settled(k.min(self.total())));
    }

    pub(crate) fn forward(&mut self, n: usize) {
        let step = self.step();
        let target = if step + n <= self.total() {
            self.settled(step + n)
        } else {
            self.timeline.len()
        };
        self.seek(target.max(self.pos));
    }

    pub(crate) fn back(&mut self) {
        let step = self.step();
        let target = if self.pos > self.settled(step) || step == 0 {
            self.settled(step)
        } else {
            self.settled(step - 1)
        };
        self.seek(target.min(self.pos));
    }

    fn jump(&mut self, marks: Ordering, forward: bool) {
        let list = match marks {
            Ordering::Event => &self.marks,
            Ordering::Augmentation => &self.augmentations,
        };
        let target = if forward {
            list.iter().find(|&&p| p > self.pos).copied()
        } else {
            list.iter().rev().find(|&&p| p < self.pos).copied()
        };
        match target {
            Some(p) => {
                self.seek(p);
                self.status = None;
            }
            None => {
                let what = match marks {
                    Ordering::Event => "hypothesis result or augmentation",
                    Ordering::Augmentation => "augmentation",
                };
                let way = if forward { "after" } else { "before" };
                let more = if forward && self.running() {
                    " yet (the run is still going)"
                } else {
                    ""
                };
                self.status = Some(format!("no {what} {way} this step{more}"));
            }
        }
    }

    /// Advances playback by `dt` of wall time.
    pub fn tick(&mut self, dt: Duration) {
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
        if self.step() >= self.total() && self.pos == self.timeline.len() {
            if !self.running() {
                self.playing = false;
                self.status = Some("end of the run".into());
            }
            return;
        }
        self.forward(n);
    }

    pub fn update(&mut self, action: Action) {
        if !matches!(
            action,
            Action::Digit(_) | Action::Erase | Action::GoTo | Action::Inspect
        ) {
            self.status = None;
        }
        match action {
            Action::TogglePlay => {
                self.playing = !self.playing;
                self.owed = 0.0;
                if self.playing && self.pos == self.timeline.len() && !self.running() {
                    self.go_to_step(0);
                }
            }
            Action::Forward => {
                self.playing = false;
                self.forward(1);
            }
            Action::Back => {
                self.playing = false;
                self.back();
            }
            Action::NextEvent => self.jump(Ordering::Event, true),
            Action::PrevEvent => self.jump(Ordering::Event, false),
            Action::NextAugmentation => self.jump(Ordering::Augmentation, true),
            Action::PrevAugmentation => self.jump(Ordering::Augmentation, false),
            Action::Home => self.go_to_step(0),
            Action::End => self.seek(self.timeline.len()),
            Action::Faster => self.speed = (self.speed + 1).min(SPEEDS.len() - 1),
            Action::Slower => self.speed = self.speed.saturating_sub(1),
            Action::GoTo => {
                self.playing = false;
                self.mode = Mode::GoTo(String::new());
            }
            Action::Inspect => self.mode = Mode::Inspect(String::new()),
            Action::Digit(d) => {
                if let Mode::GoTo(s) | Mode::Inspect(s) = &mut self.mode
                    && s.len() < 12
                {
                    s.push(char::from(b'0' + d));
                }
            }
            Action::Erase => {
                if let Mode::GoTo(s) | Mode::Inspect(s) = &mut self.mode {
                    s.pop();
                }
            }
            Action::Submit if matches!(self.mode, Mode::Inspect(_)) => {
                if let Mode::Inspect(s) = std::mem::replace(&mut self.mode, Mode::Normal)
                    && let Ok(v) = s.parse::<usize>()
                {
                    self.inspect(v);
                }
            }
            Action::ZoomIn
            | Action::ZoomOut
            | Action::Pan(..)
            | Action::ToggleFollow
            | Action::ToggleLabels => self.world_action(action),
            Action::Submit => {
                if let Mode::GoTo(s) = std::mem::replace(&mut self.mode, Mode::Normal)
                    && let Ok(k) = s.parse::<usize>()
                {
                    if k > self.total() {
                        self.status = Some(format!(
                            "the run has {}{}; went to the last",
                            crate::replay::count(self.total() as u64, "crossing", "crossings"),
                            if self.running() { " so far" } else { "" }
                        ));
                    }
                    self.go_to_step(k);
                }
            }
            Action::Cancel => {
                self.mode = Mode::Normal;
                self.help = false;
                self.inspected = None;
            }
            Action::ToggleView => {
                self.view = match self.view {
                    View::Truth => View::Robot,
                    View::Robot => View::Truth,
                }
            }
            Action::TogglePseudocode => self.pseudocode = !self.pseudocode,
            Action::Save => self.save(self.save_gzip),
            Action::SaveGzip => self.save(true),
            Action::Help => {
                self.help = !self.help;
                self.help_scroll = 0;
            }
            Action::HelpScroll(by) => {
                self.help_scroll = self
                    .help_scroll
                    .saturating_add_signed(isize::from(by))
                    .min(super::widgets::help::max_scroll());
            }
            Action::LogUp => {
                self.log_scroll = (self.log_scroll + 1).min(self.pos.saturating_sub(1))
            }
            Action::LogDown => self.log_scroll = self.log_scroll.saturating_sub(1),
            Action::Quit => self.quit = true,
        }
    }

    /// `s`: writes the run as a trace under the save directory, with a fresh
    /// name from the scenario, the algorithm and the time; a replay is its
    /// file already.
    fn save(&mut self, gzip: bool) {
        if let Some(file) = &self.replay_of {
            self.status = Some(format!(
                "this is {} already (clew replay opens it again)",
                file.display()
            ));
            return;
        }
        self.status = Some(match self.save_now_as(gzip) {
            Ok(path) => format!("saved {} (`clew replay` opens it)", path.display()),
            Err(why) => format!("not saved: {why}"),
        });
    }

    /// Saves and returns the path written.
    pub fn save_now(&mut self) -> Result<PathBuf, String> {
        self.save_now_as(self.save_gzip)
    }

    /// Saves, gzipped or not, and returns the path written.
    pub fn save_now_as(&mut self, gzip: bool) -> Result<PathBuf, String> {
        let events = self.timeline.events();
        let all = || events.iter(0..events.len());
        // The trace without its events: they are written from the timeline
        // as the file is, never gathered (a replay may hold 10^8 of them).
        let head = match (&self.trace, &self.outcome) {
            (Some(t), _) => Trace {
                events: Vec::new(),
                ..t.clone()
            },
            (None, _) if self.running() => {
                return Err("the run is still going; save once it has ended".into());
            }
            (None, Some(outcome)) => Trace {
                summary: crate::trace::Summary::from_events(all(), outcome),
                ..Trace::from_run(
                    &self.run.scenario.spec,
                    &self.run.choice,
                    self.run.max_crossings,
                    Vec::new(),
                    outcome,
                )
            },
            (None, None) => return Err("this run has no outcome to record".into()),
        };
        std::fs::create_dir_all(&self.save_dir)
            .map_err(|e| format!("cannot create {}: {e}", self.save_dir.display()))?;
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let path = super::save::default_path(
            &self.save_dir,
            &self.run.scenario.spec.name,
            &self.run.choice.label(),
            now,
            if gzip { "ron.gz" } else { "ron" },
        );
        crate::trace::save_events(&path, &head, all(), !events.is_empty(), false)
            .map_err(|e| e.to_string())?;
        Ok(path)
    }
}

#[derive(Clone, Copy)]
enum Ordering {
    Event,
    Augmentation,
}
