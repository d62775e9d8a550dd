//! A run's events with checkpoints, for seeking to any step in both directions.

use super::{Contradiction, Events, Observer, Steps};
use crate::body::StringLength;
use crate::event::Event;
use crate::world::World;
use std::sync::Arc;

/// Events between checkpoints, at least.
const EVERY: usize = 2048;

/// What the checkpoints may hold beyond the state itself, in bytes per
/// event so far. A checkpoint shares its chunks with the state it was taken
/// from: it costs a pointer per chunk, and the chunks the state later
/// copies to write or lets go of. The next is taken once the budget has
/// room for its pointers. A seek then re-applies about chunks · 8 / 3
/// events when the state changes in few places (a few thousand on the
/// paper's lattices, 10^5 on a cycle of 10^6), and fewer than its size in
/// bytes when it changes everywhere.
const BYTES_PER_EVENT: u64 = 3;

#[derive(Clone)]
pub struct Timeline {
    events: Events,
    /// `(applied, state after that many events)`, by increasing `applied`,
    /// the first at 0, spaced by [`BYTES_PER_EVENT`].
    checkpoints: Vec<(usize, Observer)>,
    /// The bytes of pointers in the checkpoints.
    pointers: u64,
    steps: Steps,
    /// The state after every event so far.
    head: Observer,
    /// When a checkpoint is next considered.
    next_checkpoint: usize,
}

impl Timeline {
    pub fn new(world: Arc<World>, length: StringLength) -> Timeline {
        Timeline::starting(Observer::new(world, length))
    }

    /// An empty timeline from the state `head`, its first checkpoint.
    fn starting(head: Observer) -> Timeline {
        Timeline {
            events: Events::default(),
            checkpoints: vec![(0, head.clone())],
            pointers: 0,
            steps: Steps::default(),
            head,
            next_checkpoint: EVERY,
        }
    }

    /// The timeline of a run of `choice`: a robot program's narration is
    /// advisory ([`Observer::advisory`]), a built-in's is checked.
    pub fn for_choice(world: Arc<World>, choice: &crate::algo::Choice) -> Timeline {
        Timeline::starting(Observer::for_choice(world, choice))
    }

    /// [`Timeline::from_events`] for a run of `choice`.
    pub fn from_events_of(
        world: Arc<World>,
        choice: &crate::algo::Choice,
        events: Vec<Event>,
    ) -> Result<Timeline, Contradiction> {
        Timeline::for_choice(world, choice).adopt(events)
    }

    /// A timeline of recorded events, each checked against the world.
    pub fn from_events(
        world: Arc<World>,
        length: StringLength,
        events: Vec<Event>,
    ) -> Result<Timeline, Contradiction> {
        Timeline::new(world, length).adopt(events)
    }

    /// This empty timeline with `events` checked and taken in.
    fn adopt(mut self, events: Vec<Event>) -> Result<Timeline, Contradiction> {
        for e in events {
            self.push(e)?;
        }
        self.events.shrink_to_fit();
        Ok(self)
    }

    /// Appends an event (e.g. as a live run produces it), checking it.
    pub fn push(&mut self, event: Event) -> Result<(), Contradiction> {
        if !self.events.has_room(&event) {
            return Err(Contradiction {
                index: self.events.len() as u64,
                crossings: self.steps.crossing_count() as u64,
                event,
                message: "a replay holds at most 2^30 events other than crossings; bound the run with --max-crossings".into(),
            });
        }
        self.head.apply(&event)?;
        self.steps.push(self.events.len(), &event);
        self.events
            .push(event)
            .expect("room was checked before the event was applied");
        self.checkpoint_after(self.events.len());
        Ok(())
    }

    /// Gives back the memory the events' growth left unused (once a run is
    /// all loaded).
    pub fn shrink_to_fit(&mut self) {
        self.events.shrink_to_fit();
    }

    /// Keeps a checkpoint after `at` events when the budget has room.
    fn checkpoint_after(&mut self, at: usize) {
        if at < self.next_checkpoint {
            return;
        }
        let footprint = self.head.footprint();
        let pointers = (footprint.pieces * size_of::<usize>()) as u64;
        let held = self.pointers + footprint.parted + pointers;
        let budget = BYTES_PER_EVENT * at as u64;
        if held <= budget {
            self.checkpoints.push((at, self.head.clone()));
            self.pointers += pointers;
            self.next_checkpoint = at + EVERY;
        } else {
            self.next_checkpoint = (at + EVERY).max(held.div_ceil(BYTES_PER_EVENT) as usize);
        }
    }

    /// All the events.
    pub fn events(&self) -> &Events {
        &self.events
    }

    /// Event `i` (0-based; the one that position `i + 1` has just applied).
    pub fn event(&self, i: usize) -> Event {
        self.events.get(i)
    }

    /// The first `len` events, as the pseudocode reads them.
    pub fn prefix(&self, len: usize) -> super::Prefix<'_> {
        super::Prefix {
            events: &self.events,
            len: len.min(self.events.len()),
        }
    }

    pub fn len(&self) -> usize {
        self.events.len()
    }

    pub fn is_empty(&self) -> bool {
        self.events.is_empty()
    }

    /// The state after all events.
    pub fn head(&self) -> &Observer {
        &self.head
    }

    /// Crossings so far.
    pub fn crossing_count(&self) -> usize {
        self.steps.crossing_count()
    }

    /// See [`Steps::events_through_crossing`].
    pub fn events_through_crossing(&self, k: usize) -> usize {
        self.steps.events_through_crossing(&self.events, k)
    }

    /// See [`Steps::step_position`].
    pub fn step_position(&self, k: usize) -> usize {
        self.steps.step_position(&self.events, k)
    }

    /// See [`Steps::crossings_within`].
    pub fn crossings_within(&self, applied: usize) -> usize {
        self.steps.crossings_within(&self.events, applied)
    }

    /// The checkpoint at or before `applied`.
    fn checkpoint(&self, applied: usize) -> &(usize, Observer) {
        let i = self.checkpoints.partition_point(|c| c.0 <= applied);
        &self.checkpoints[i - 1]
    }

    /// The state after the first `applied` events.
    pub fn at(&self, applied: usize) -> Observer {
        let applied = applied.min(self.events.len());
        if applied == self.events.len() {
            return self.head.clone();
        }
        let (base, state) = self.checkpoint(applied);
        let mut state = state.clone();
        self.replay(&mut state, *base, applied);
        state
    }

    /// Moves `state` (a state of this timeline) to `applied` events, stepping
    /// forward when that is cheaper than starting from a checkpoint: what a
    /// viewer stepping one event at a time wants.
    pub fn seek(&self, state: &mut Observer, applied: usize) {
        let applied = applied.min(self.events.len());
        let now = state.applied() as usize;
        let (base, _) = self.checkpoint(applied);
        if now <= applied && now >= *base {
            self.replay(state, now, applied);
        } else {
            *state = self.at(applied);
        }
    }

    fn replay(&self, state: &mut Observer, from: usize, to: usize) {
        for e in self.events.iter(from..to) {
            state
                .apply(&e)
                .expect("events were checked when they were pushed");
        }
    }

    /// How many checkpoints are kept (for benchmarks and tests).
    pub fn checkpoint_count(&self) -> usize {
        self.checkpoints.len()
    }

    /// About what the checkpoints hold beyond the head state, in bytes:
    /// their pointers, and the chunks the head no longer shares with them.
    pub fn checkpoint_bytes(&self) -> u64 {
        self.pointers + self.head.footprint().parted
    }

    /// The first position after `from` whose last event satisfies `pred`.
    pub fn next_where(&self, from: usize, pred: impl Fn(&Event) -> bool) -> Option<usize> {
        (from..self.events.len())
            .find(|&i| pred(&self.events.get(i)))
            .map(|i| i + 1)
    }

    /// The last position before `from` whose last event satisfies `pred`.
    pub fn prev_where(&self, from: usize, pred: impl Fn(&Event) -> bool) -> Option<usize> {
        (0..from.saturating_sub(1).min(self.events.len()))
            .rev()
            .find(|&i| pred(&self.events.get(i)))
            .map(|i| i + 1)
    }
}
