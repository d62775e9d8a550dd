//! The robot's body in the world: where it stands, the string's physics, the
//! knots and the crossing counts (MODEL.md §2–3).
//!
//! [`Body`] is ground truth and is read by observers (replay, viewer). An
//! algorithm only ever holds a [`Robot`], whose body is a private field: the
//! perception boundary is this module's privacy.

mod robot;
mod string;

pub use robot::{Halt, Listens, NullSink, Robot, Sink};
pub use string::{Knot, Segment, StringLength, StringState};

use crate::event::{Costs, Event, Intent};
use crate::store::{Plain, Storage};
use crate::world::World;
use std::sync::Arc;

/// Why the world does not allow an action. For an algorithm this is a bug; for
/// a replayed trace it means the trace contradicts its scenario.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct Misuse(pub String);

fn misuse<T>(msg: impl Into<String>) -> Result<T, Misuse> {
    Err(Misuse(msg.into()))
}

/// (a + b) mod d, without a division in the usual case a, b < d: every
/// crossing turns doors into ports and back.
pub(crate) fn turn(a: usize, b: usize, d: usize) -> usize {
    let s = a + b;
    if s < d {
        s
    } else if s - d < d {
        s - d
    } else {
        s % d
    }
}

/// Whether a `go` moved the robot or was refused for lack of string.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    Moved,
    Refused,
}

#[derive(Clone, Debug)]
pub struct Body<S: Storage = Plain> {
    world: Arc<World>,
    at: usize,
    ref_port: usize,
    string: StringState<S>,
    /// The one marker (a pebble): `None` while the robot carries it, else
    /// the vertex it lies at. It marks a vertex, never a door.
    marker: Option<usize>,
    /// Crossings by intent, indexed by `Intent as usize`: a crossing adds
    /// to its count without branching on the intent, where a `match` over
    /// `Costs`' fields compiled to a jump table on every crossing.
    tally: [u64; Intent::ALL.len()],
}

impl<S: Storage> Body<S> {
    pub fn new(world: Arc<World>, length: StringLength) -> Body<S> {
        let at = world.start();
        let ref_port = world.start_port();
        let string = StringState::new(&world, length);
        Body {
            world,
            at,
            ref_port,
            string,
            marker: None,
            tally: [0; Intent::ALL.len()],
        }
    }

    pub fn world(&self) -> &Arc<World> {
        &self.world
    }

    /// The robot's vertex (ground truth).
    pub fn at(&self) -> usize {
        self.at
    }

    /// The port the robot's door 0 is (ground truth).
    pub fn ref_port(&self) -> usize {
        self.ref_port
    }

    pub fn string(&self) -> &StringState<S> {
        &self.string
    }

    #[inline]
    pub fn costs(&self) -> Costs {
        Costs::from_tally(self.tally)
    }

    /// Every crossing so far: `costs().total()`.
    #[inline]
    pub fn crossings(&self) -> u64 {
        self.tally.iter().sum()
    }

    #[inline]
    pub fn degree(&self) -> usize {
        self.world.degree(self.at)
    }

    /// The port behind relative door `door` (0 at a vertex without doors).
    #[inline]
    pub fn port_of(&self, door: usize) -> usize {
        // A vertex with no doors has no door to name: max(1) keeps it total.
        turn(self.ref_port, door, self.degree().max(1))
    }

    /// The relative door of port `port` of the robot's vertex.
    #[inline]
    pub fn door_of(&self, port: usize) -> usize {
        let d = self.degree().max(1);
        turn(port, d - self.ref_port, d)
    }

    #[inline]
    fn check_door(&self, door: usize) -> Result<usize, Misuse> {
        if door >= self.degree() {
            return misuse(format!(
                "door {door} does not exist here: the vertex has degree {}",
                self.degree()
            ));
        }
        Ok(self.port_of(door))
    }

    /// Cross door `door`; lays a segment when holding a tied string's free end.
    // Always inlined, for the robot's `try_go`, its caller on every
    // crossing of a run: left to itself the compiler at times kept it a call
    // of its own, a quarter more instructions a crossing for fixed-epsilon.
    #[inline(always)]
    pub fn go(&mut self, door: usize, intent: Intent) -> Result<Step, Misuse> {
        let port = self.check_door(door)?;
        let end = self.world.end(self.at, port);
        if self.string.lays_on_move() {
            if !self.string.has_room() {
                return Ok(Step::Refused);
            }
            self.string
                .lay(&self.world, (self.at, port), (end.vertex, end.port));
        }
        self.cross(end.vertex, end.port, intent);
        Ok(Step::Moved)
    }

    /// Cross back along the last laid segment, picking it up. Returns the door.
    // Always inlined (with `unlay`) into the robot's rewind, one call a
    // rewind; forcing `Robot::try_go` in too made lattice runs slower.
    #[inline(always)]
    pub fn rewind(&mut self) -> Result<usize, Misuse> {
        let Some(last) = self.string.last_segment_into(self.at) else {
            return misuse("rewind needs the free end in hand and a last segment ending here");
        };
        let door = self.door_of(last.to().1);
        self.string.unlay(&self.world);
        self.cross(last.from().0, last.from().1, Intent::Rewind);
        Ok(door)
    }

    #[inline]
    fn cross(&mut self, vertex: usize, port: usize, intent: Intent) {
        self.at = vertex;
        self.ref_port = port;
        self.tally[intent as usize] += 1;
    }

    pub fn tie(&mut self, door: Option<usize>) -> Result<(), Misuse> {
        let port = door.map(|d| self.check_door(d)).transpose()?;
        self.string.tie(self.at, port)
    }

    pub fn untie(&mut self) -> Result<(), Misuse> {
        self.string.untie(self.at)
    }

    pub fn drop_end(&mut self) -> Result<(), Misuse> {
        self.string.drop_end(self.at)
    }

    pub fn pick_up(&mut self) -> Result<(), Misuse> {
        self.string.pick_up(self.at)
    }

    /// Put the carried marker down here.
    pub fn place_marker(&mut self) -> Result<(), Misuse> {
        if self.marker.is_some() {
            return misuse("place marker: the robot does not carry the marker");
        }
        self.marker = Some(self.at);
        Ok(())
    }

    /// Pick the marker up here.
    pub fn take_marker(&mut self) -> Result<(), Misuse> {
        if self.marker != Some(self.at) {
            return misuse("take marker: the marker is not here");
        }
        self.marker = None;
        Ok(())
    }

    /// Where the marker lies (ground truth), `None` while carried.
    pub fn marker(&self) -> Option<usize> {
        self.marker
    }

    /// Whether the marker lies here: all the robot senses of it.
    pub fn marker_here(&self) -> bool {
        self.marker == Some(self.at)
    }

    /// Whether the robot carries the marker (it knows, as it knows what it
    /// did).
    pub fn carries_marker(&self) -> bool {
        self.marker.is_none()
    }

    #[inline]
    pub fn knot(&mut self, door: Option<usize>) -> Result<u32, Misuse> {
        let port = door.map(|d| self.check_door(d)).transpose()?;
        self.string.knot(self.at, port)
    }

    /// Applies a recorded physical event, checking that the world allows it.
    /// Narration events are ignored here (the replay engine reads them).
    pub fn apply(&mut self, event: &Event) -> Result<(), Misuse> {
        let door = |d: &Option<u32>| d.map(|d| d as usize);
        match event {
            Event::Go { door, intent } => match self.go(*door as usize, *intent)? {
                Step::Moved => Ok(()),
                Step::Refused => misuse(format!(
                    "go through door {door} would need more string than there is"
                )),
            },
            Event::Rewind { door } => {
                let actual = self.rewind()?;
                if actual != *door as usize {
                    return misuse(format!(
                        "rewind along door {door}, but the last segment lies along door {actual}"
                    ));
                }
                Ok(())
            }
            Event::Refused { door } => {
                let port = self.check_door(*door as usize)?;
                let _ = port;
                if self.string.lays_on_move() && !self.string.has_room() {
                    Ok(())
                } else {
                    misuse(format!(
                        "a go through door {door} was refused, but there is string to spare"
                    ))
                }
            }
            Event::Tie { door: d } => self.tie(door(d)),
            Event::Untie => self.untie(),
            Event::PlaceMarker => self.place_marker(),
            Event::TakeMarker => self.take_marker(),
            Event::Drop => self.drop_end(),
            Event::PickUp => self.pick_up(),
            Event::Knot { id, door: d } => {
                let got = self.knot(door(d))?;
                if got != *id {
                    return misuse(format!("knot id {id}, but the next fresh id is {got}"));
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    // Senses, in the robot's relative doors.

    /// Segments lying along relative door `door` here.
    #[inline]
    pub fn segments(&self, door: usize) -> u32 {
        // A door the vertex does not have carries no string (and must not
        // wrap round to one it has).
        if door >= self.degree() {
            return 0;
        }
        self.string
            .segments_at(&self.world, self.at, self.port_of(door))
    }

    /// The doors along which string lies here, with their counts.
    pub fn string_doors(&self) -> Vec<(usize, u32)> {
        (0..self.degree())
            .map(|door| (door, self.segments(door)))
            .filter(|&(_, c)| c > 0)
            .collect()
    }

    /// `Some(pointing door)` when the tied end is here.
    #[inline]
    pub fn tied_here(&self) -> Option<Option<usize>> {
        let (v, port) = self.string.tied()?;
        (v == self.at).then(|| port.map(|p| self.door_of(p)))
    }

    /// `Some(door of its last segment)` when the free end of a tied long string
    /// is here (held or lying).
    #[inline]
    pub fn free_end_here(&self) -> Option<Option<usize>> {
        let (v, port) = self.string.free_end()?;
        (v == self.at).then(|| port.map(|p| self.door_of(p)))
    }

    /// The knots here, by id, with the door each is next to.
    pub fn knots_here(&self) -> Vec<(u32, Option<usize>)> {
        self.string
            .knots_at(self.at)
            .map(|k| (k.id, k.port.map(|p| self.door_of(p))))
            .collect()
    }

    /// The first knot tied here, without building a list: what the knotted
    /// algorithms read on every arrival.
    #[inline]
    pub fn first_knot_here(&self) -> Option<(u32, Option<usize>)> {
        let k = self.string.first_knot_at(self.at)?;
        Some((k.id, k.port.map(|p| self.door_of(p))))
    }

    /// Any string here at all: a segment, an end, or a knot.
    pub fn string_here(&self) -> bool {
        self.tied_here().is_some()
            || self.free_end_here().is_some()
            || (0..self.degree()).any(|d| self.segments(d) > 0)
            || self.string.knots_at(self.at).next().is_some()
    }

    /// Whether the robot holds the free end (or carries the untied string).
    pub fn holding(&self) -> bool {
        self.string.held()
    }
}
