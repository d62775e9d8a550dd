//! A run's events as a replay holds them: four bytes for each crossing, which
//! is nearly every event of a long run, and the rest kept whole. A trace of
//! 10^8 crossings then fits in about 400 MB instead of 4 GB.

use crate::event::{Event, Intent};
use std::ops::Range;

/// Codes `kind << 29 | door`: kinds 0 to 4 a `go` with that intent, 5 a
/// rewind; a code with both top bits set is the index of an event in `rare`.
const KIND_SHIFT: u32 = 29;
const DOOR_LIMIT: u32 = 1 << KIND_SHIFT;
const REWIND: u32 = 5;
const RARE: u32 = 0b11 << 30;
const RARE_LIMIT: usize = 1 << 30;

#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Events {
    codes: Vec<u32>,
    rare: Vec<Event>,
}

fn intent_code(intent: Intent) -> u32 {
    match intent {
        Intent::Explore => 0,
        Intent::Travel => 1,
        Intent::Validate => 2,
        Intent::Retrace => 3,
        Intent::Rewind => 4,
    }
}

impl Events {
    pub fn len(&self) -> usize {
        self.codes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.codes.is_empty()
    }

    /// Appends `event`; gives it back when too many events other than
    /// crossings are held already.
    pub fn push(&mut self, event: Event) -> Result<(), Event> {
        let code = match event {
            Event::Go { door, intent } if door < DOOR_LIMIT => {
                intent_code(intent) << KIND_SHIFT | door
            }
            Event::Rewind { door } if door < DOOR_LIMIT => REWIND << KIND_SHIFT | door,
            event => {
                if self.rare.len() >= RARE_LIMIT {
                    return Err(event);
                }
                self.rare.push(event);
                RARE | (self.rare.len() - 1) as u32
            }
        };
        self.codes.push(code);
        Ok(())
    }

    /// Whether `event` can be pushed.
    pub fn has_room(&self, event: &Event) -> bool {
        let coded =
            matches!(event, Event::Go { door, .. } | Event::Rewind { door } if *door < DOOR_LIMIT);
        coded || self.rare.len() < RARE_LIMIT
    }

    /// Event `i`. Panics past the end, as indexing a slice does.
    pub fn get(&self, i: usize) -> Event {
        let code = self.codes[i];
        if code & RARE == RARE {
            return self.rare[(code & !RARE) as usize].clone();
        }
        let door = code & (DOOR_LIMIT - 1);
        match code >> KIND_SHIFT {
            REWIND => Event::Rewind { door },
            kind => Event::Go {
                door,
                intent: Intent::ALL[kind as usize],
            },
        }
    }

    /// Whether event `i` is a crossing, without building it.
    pub fn is_crossing(&self, i: usize) -> bool {
        let code = self.codes[i];
        code & RARE != RARE || self.rare[(code & !RARE) as usize].is_crossing()
    }

    /// The events in `range`, in order (and backwards with `rev`).
    pub fn iter(&self, range: Range<usize>) -> impl DoubleEndedIterator<Item = Event> + '_ {
        range.map(|i| self.get(i))
    }

    pub fn to_vec(&self) -> Vec<Event> {
        self.iter(0..self.len()).collect()
    }

    /// Gives back the memory a loaded run's growth left unused.
    pub fn shrink_to_fit(&mut self) {
        self.codes.shrink_to_fit();
        self.rare.shrink_to_fit();
    }
}

/// The events a reader of a prefix of the run sees: a slice, or the first
/// `len` events of a timeline.
pub trait EventSeq {
    fn len(&self) -> usize;
    fn get(&self, i: usize) -> Event;

    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl EventSeq for [Event] {
    fn len(&self) -> usize {
        <[Event]>::len(self)
    }

    fn get(&self, i: usize) -> Event {
        self[i].clone()
    }
}

/// The first `len` events of `events`.
pub struct Prefix<'a> {
    pub events: &'a Events,
    pub len: usize,
}

impl EventSeq for Prefix<'_> {
    fn len(&self) -> usize {
        self.len
    }

    fn get(&self, i: usize) -> Event {
        assert!(i < self.len, "event {i} is past the prefix");
        self.events.get(i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::event::Half;

    #[test]
    fn every_kind_of_event_comes_back_as_it_went_in() {
        let all = vec![
            Event::Go {
                door: 3,
                intent: Intent::Validate,
            },
            Event::Go {
                door: DOOR_LIMIT - 1,
                intent: Intent::Rewind,
            },
            Event::Go {
                door: DOOR_LIMIT,
                intent: Intent::Explore,
            },
            Event::Rewind { door: 0 },
            Event::Rewind { door: u32::MAX },
            Event::Explore {
                e: Half { v: 1, door: 2 },
            },
            Event::Test {
                k: 1,
                of: 2,
                h: Half { v: 0, door: 1 },
                path: vec![1, 0, 3],
            },
            Event::Done,
        ];
        let mut events = Events::default();
        for e in &all {
            events.push(e.clone()).unwrap();
        }
        assert_eq!(events.to_vec(), all);
        for (i, e) in all.iter().enumerate() {
            assert_eq!(events.is_crossing(i), e.is_crossing());
        }
        assert_eq!(events.iter(0..all.len()).next_back(), Some(Event::Done));
    }
}
