//! Where each step lies in a run's events: step k is the position just
//! before crossing k + 1, so with everything crossing k led to. The index
//! the timeline keeps as events arrive; `clew trace at` counts the same way
//! as it reads a file (`tests/it/trace_stream.rs` holds the two together).
//!
//! Only every [`STRIDE`]-th crossing's place is kept, and the rest are found
//! by reading the events from there: a run of 10^8 crossings then keeps
//! 12 MB of index, not 800 MB, and a lookup reads at most a stride of events.

use super::Events;
use crate::event::Event;

const STRIDE: usize = 64;

#[derive(Clone, Debug, Default)]
pub struct Steps {
    /// The event index of crossings 0, STRIDE, 2·STRIDE, … (0-based).
    every: Vec<u64>,
    /// Crossings so far.
    crossings: usize,
}

impl Steps {
    /// Notes `event`, the event at `index`.
    pub fn push(&mut self, index: usize, event: &Event) {
        if event.is_crossing() {
            if self.crossings.is_multiple_of(STRIDE) {
                self.every.push(index as u64);
            }
            self.crossings += 1;
        }
    }

    /// Crossings so far.
    pub fn crossing_count(&self) -> usize {
        self.crossings
    }

    /// The event index of crossing `c` (0-based; `c` < the crossing count).
    fn crossing_at(&self, events: &Events, c: usize) -> usize {
        let mut i = self.every[c / STRIDE] as usize;
        let mut left = c % STRIDE;
        loop {
            if events.is_crossing(i) {
                if left == 0 {
                    return i;
                }
                left -= 1;
            }
            i += 1;
        }
    }

    /// How many events are applied once crossing `k` (1-based) has been made;
    /// `0` for k = 0, all events for k beyond the last crossing.
    pub fn events_through_crossing(&self, events: &Events, k: usize) -> usize {
        match k {
            0 => 0,
            k if k > self.crossings => events.len(),
            k => self.crossing_at(events, k - 1) + 1,
        }
    }

    /// The position of step k, as the stepper and `clew trace at` show it:
    /// just before crossing k + 1, or the end for the last step.
    pub fn step_position(&self, events: &Events, k: usize) -> usize {
        if k < self.crossings {
            self.crossing_at(events, k)
        } else {
            events.len()
        }
    }

    /// Crossings made within the first `applied` events.
    pub fn crossings_within(&self, events: &Events, applied: usize) -> usize {
        let applied = applied.min(events.len());
        let j = self.every.partition_point(|&i| (i as usize) < applied);
        let Some(&from) = j.checked_sub(1).map(|j| &self.every[j]) else {
            return 0;
        };
        let from = from as usize;
        (j - 1) * STRIDE + (from..applied).filter(|&i| events.is_crossing(i)).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::event::Intent;

    /// The sparse index answers as a full list of crossing places would.
    #[test]
    fn answers_as_the_full_index_does() {
        let mut seed = 7u64;
        for len in [0, 1, 63, 64, 65, 200, 1000] {
            let (mut events, mut steps, mut full) = (Events::default(), Steps::default(), vec![]);
            for i in 0..len {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let e = match seed >> 61 {
                    0 | 1 => Event::Done,
                    2 => Event::Rewind { door: 1 },
                    _ => Event::Go {
                        door: 0,
                        intent: Intent::Travel,
                    },
                };
                if e.is_crossing() {
                    full.push(i);
                }
                steps.push(i, &e);
                events.push(e).unwrap();
            }
            assert_eq!(steps.crossing_count(), full.len());
            for k in 0..full.len() + 3 {
                let through = match k {
                    0 => 0,
                    k if k > full.len() => len,
                    k => full[k - 1] + 1,
                };
                assert_eq!(steps.events_through_crossing(&events, k), through);
                let at = full.get(k).copied().unwrap_or(len);
                assert_eq!(steps.step_position(&events, k), at);
            }
            for applied in 0..len + 2 {
                let within = full.iter().filter(|&&i| i < applied).count();
                assert_eq!(
                    steps.crossings_within(&events, applied),
                    within,
                    "{len} {applied}"
                );
            }
        }
    }
}
