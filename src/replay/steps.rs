//! Where each step lies in a run's events: step k is the position just
//! before crossing k + 1, so with everything crossing k led to. The index
//! the timeline keeps as events arrive; `clew trace at` counts the same way
//! as it reads a file (`tests/it/trace_stream.rs` holds the two together).

use crate::event::Event;

#[derive(Clone, Debug, Default)]
pub struct Steps {
    /// The event index of each crossing, in order.
    crossings: Vec<usize>,
    /// Events so far.
    events: usize,
}

impl Steps {
    pub fn push(&mut self, event: &Event) {
        if event.is_crossing() {
            self.crossings.push(self.events);
        }
        self.events += 1;
    }

    /// Crossings so far.
    pub fn crossing_count(&self) -> usize {
        self.crossings.len()
    }

    /// How many events are applied once crossing `k` (1-based) has been made;
    /// `0` for k = 0, all events for k beyond the last crossing.
    pub fn events_through_crossing(&self, k: usize) -> usize {
        match k {
            0 => 0,
            k if k > self.crossings.len() => self.events,
            k => self.crossings[k - 1] + 1,
        }
    }

    /// The position of step k, as the stepper and `clew trace at` show it:
    /// just before crossing k + 1, or the end for the last step.
    pub fn step_position(&self, k: usize) -> usize {
        if k < self.crossings.len() {
            self.crossings[k]
        } else {
            self.events
        }
    }

    /// Crossings made within the first `applied` events.
    pub fn crossings_within(&self, applied: usize) -> usize {
        self.crossings.partition_point(|&i| i < applied)
    }
}
