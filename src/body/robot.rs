//! The perception boundary: the only handle an algorithm gets.

use super::{Body, Misuse, Step};
use crate::event::{Costs, Event, Half, Intent};

/// Why a run stopped before the map was complete.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Halt {
    #[error("stopped after {0} crossings (--max-crossings)")]
    MaxCrossings(u64),
    /// The oracle is too weak for this world (MODEL.md §4).
    #[error("cannot finish: {0}")]
    Cannot(String),
    /// Whoever consumed the events went away.
    #[error("stopped by the viewer")]
    Stopped,
    /// The algorithm asked the world for something it does not allow: a bug.
    #[error("internal error: {0}")]
    Misuse(String),
    /// A robot program (`crate::remote`) crashed, hung, broke the protocol
    /// or a rule of the world: its fault, not clew's (exit 3).
    #[error("robot fault: {0}")]
    Fault(String),
}

impl From<Misuse> for Halt {
    fn from(m: Misuse) -> Halt {
        Halt::Misuse(m.0)
    }
}

/// Where events go: a recorder, a live viewer, or nowhere.
pub trait Sink {
    fn event(&mut self, event: &Event) -> Result<(), Halt>;

    /// Which events this sink reads. The robot builds no event a sink
    /// would drop: a hypothesis's path, in particular, is a fresh list.
    fn listens(&self) -> Listens {
        Listens::Everything
    }
}

/// The events a [`Sink`] wants.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Listens {
    Everything,
    /// Physical events only: no narration.
    Actions,
    Nothing,
}

/// Keeps nothing, so an unrecorded run uses memory independent of its length.
pub struct NullSink;

impl Sink for NullSink {
    fn event(&mut self, _: &Event) -> Result<(), Halt> {
        Ok(())
    }

    fn listens(&self) -> Listens {
        Listens::Nothing
    }
}

impl Sink for Vec<Event> {
    fn event(&mut self, event: &Event) -> Result<(), Halt> {
        self.push(event.clone());
        Ok(())
    }
}

/// What an algorithm holds: senses and actions in relative doors, and nothing
/// that names a vertex, a port or a position.
pub struct Robot<'s> {
    body: Body,
    sink: &'s mut dyn Sink,
    listens: Listens,
    max_crossings: Option<u64>,
    /// Test events narrated, heard or not.
    hypotheses: u64,
}

impl<'s> Robot<'s> {
    pub(crate) fn new(body: Body, sink: &'s mut dyn Sink, max_crossings: Option<u64>) -> Self {
        Robot {
            body,
            listens: sink.listens(),
            sink,
            max_crossings,
            hypotheses: 0,
        }
    }

    /// The body, and the hypotheses the algorithm tested.
    pub(crate) fn finish(self) -> (Body, u64) {
        (self.body, self.hypotheses)
    }

    #[inline]
    fn emit(&mut self, event: Event) -> Result<(), Halt> {
        if self.listens == Listens::Nothing {
            return Ok(());
        }
        self.sink.event(&event)
    }

    #[inline]
    fn budget(&self) -> Result<(), Halt> {
        match self.max_crossings {
            Some(max) if self.body.crossings() >= max => Err(Halt::MaxCrossings(max)),
            _ => Ok(()),
        }
    }

    // Actions.

    /// Cross door `door`. A refusal for lack of string is an error here; use
    /// [`Robot::try_go`] where the robot does not know its string's length.
    // Always inlined for the same reason as `try_go` below: it is on every
    // crossing of the robots that know their string.
    #[inline(always)]
    pub fn go(&mut self, door: usize, intent: Intent) -> Result<(), Halt> {
        match self.try_go(door, intent)? {
            Step::Moved => Ok(()),
            Step::Refused => Err(Halt::Misuse(format!(
                "go through door {door} refused: the string is exhausted"
            ))),
        }
    }

    // Always inlined: every crossing of a run comes through it; as a call
    // of its own it returned its answer through memory (knots-greedy and
    // knots-vertex: about one point of the raw walk's rate each).
    #[inline(always)]
    pub fn try_go(&mut self, door: usize, intent: Intent) -> Result<Step, Halt> {
        self.budget()?;
        let step = self.body.go(door, intent)?;
        let door = door as u32;
        self.emit(match step {
            Step::Moved => Event::Go { door, intent },
            Step::Refused => Event::Refused { door },
        })?;
        Ok(step)
    }

    /// Cross back along the last laid segment, picking it up.
    pub fn rewind(&mut self) -> Result<(), Halt> {
        self.budget()?;
        let door = self.body.rewind()? as u32;
        self.emit(Event::Rewind { door })
    }

    pub fn tie(&mut self, door: Option<usize>) -> Result<(), Halt> {
        self.body.tie(door)?;
        self.emit(Event::Tie {
            door: door.map(|d| d as u32),
        })
    }

    pub fn untie(&mut self) -> Result<(), Halt> {
        self.body.untie()?;
        self.emit(Event::Untie)
    }

    pub fn drop_end(&mut self) -> Result<(), Halt> {
        self.body.drop_end()?;
        self.emit(Event::Drop)
    }

    pub fn pick_up(&mut self) -> Result<(), Halt> {
        self.body.pick_up()?;
        self.emit(Event::PickUp)
    }

    /// Put the marker (carried from the start) down here.
    pub fn place_marker(&mut self) -> Result<(), Halt> {
        self.body.place_marker()?;
        self.emit(Event::PlaceMarker)
    }

    /// Pick the marker up; it must lie here.
    pub fn take_marker(&mut self) -> Result<(), Halt> {
        self.body.take_marker()?;
        self.emit(Event::TakeMarker)
    }

    /// Tie a knot here, plain or next to `door`; returns its fresh id.
    #[inline]
    pub fn knot(&mut self, door: Option<usize>) -> Result<u32, Halt> {
        let id = self.body.knot(door)?;
        self.emit(Event::Knot {
            id,
            door: door.map(|d| d as u32),
        })?;
        Ok(id)
    }

    /// Narrate what the algorithm is doing (hypotheses, augmentations, ...).
    // Always inlined: called with a literal event, it folds to the listens
    // check, where a call would build the event, and drop it, in memory.
    #[inline(always)]
    pub fn note(&mut self, event: Event) -> Result<(), Halt> {
        if event.is_physical() {
            return Err(Halt::Misuse(format!(
                "{event:?} is an action, not a narration"
            )));
        }
        if matches!(event, Event::Test { .. }) {
            self.hypotheses += 1;
        }
        if self.listens != Listens::Everything {
            return Ok(());
        }
        self.sink.event(&event)
    }

    /// Narrate the test of hypothesis `k` of `of`, `h`, walked by the
    /// relative doors `path`: a `Test` event, its path listed only for a
    /// sink that reads narration.
    #[inline]
    pub fn test(
        &mut self,
        k: u32,
        of: u32,
        h: Half,
        path: impl FnOnce() -> Vec<u32>,
    ) -> Result<(), Halt> {
        self.hypotheses += 1;
        if self.listens != Listens::Everything {
            return Ok(());
        }
        self.sink.event(&Event::Test {
            k,
            of,
            h,
            path: path(),
        })
    }

    // Senses, all relative to the door the robot entered by.

    #[inline]
    pub fn degree(&self) -> usize {
        self.body.degree()
    }

    /// Segments lying along `door` here.
    #[inline]
    pub fn segments(&self, door: usize) -> u32 {
        self.body.segments(door)
    }

    /// The doors with string along them here, with their counts.
    pub fn string_doors(&self) -> Vec<(usize, u32)> {
        self.body.string_doors()
    }

    /// `Some(door it points at)` when the tied end is here.
    #[inline]
    pub fn tied_here(&self) -> Option<Option<usize>> {
        self.body.tied_here()
    }

    /// `Some(door its last segment came in by)` when the free end is here.
    #[inline]
    pub fn free_end_here(&self) -> Option<Option<usize>> {
        self.body.free_end_here()
    }

    pub fn knots_here(&self) -> Vec<(u32, Option<usize>)> {
        self.body.knots_here()
    }

    /// The first knot here (the knotted algorithms tie at most one per
    /// vertex), like `knots_here().first()` without the list.
    #[inline]
    pub fn first_knot_here(&self) -> Option<(u32, Option<usize>)> {
        self.body.first_knot_here()
    }

    /// Whether the marker lies here (it marks the vertex, not a door).
    pub fn marker_here(&self) -> bool {
        self.body.marker_here()
    }

    pub fn string_here(&self) -> bool {
        self.body.string_here()
    }

    pub fn holding(&self) -> bool {
        self.body.holding()
    }

    /// Whether the robot carries the marker (it knows what it did).
    pub fn carries_marker(&self) -> bool {
        self.body.carries_marker()
    }

    /// The robot's own count of its crossings.
    #[inline]
    pub fn costs(&self) -> Costs {
        self.body.costs()
    }
}
