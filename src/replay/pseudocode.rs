//! The running algorithm's pseudocode and the line the event stream is at.
//!
//! Algorithms 1-4 copy the paper's listings and numbering (III.A-1, III.A-2,
//! III.B-2, III.B-3). The knotted strings have no listing in the paper: their
//! pseudocode is clew's own short reading of MODEL.md §5, numbered by clew and
//! marked as such, and so is the generic outline used for any other
//! algorithm. The current line is read from the events only: the last event
//! applied, the last narration before it, and the observer state there.

use super::{EventSeq, Observer};
use crate::body::StringLength;
use crate::event::{Event, Intent};

/// One line of a listing; continuation lines carry no number.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    pub number: Option<u8>,
    pub indent: u8,
    pub text: &'static str,
}

/// A listing: where it comes from and its lines.
#[derive(Debug)]
pub struct Listing {
    pub title: &'static str,
    /// True for the paper's own listing and numbering.
    pub paper: bool,
    pub rows: &'static [Row],
}

const fn n(number: u8, indent: u8, text: &'static str) -> Row {
    Row {
        number: Some(number),
        indent,
        text,
    }
}

const fn c(indent: u8, text: &'static str) -> Row {
    Row {
        number: None,
        indent,
        text,
    }
}

pub const ALGORITHM_1: Listing = Listing {
    title: "Algorithm 1: mapping by fixing a l = ε string",
    paper: true,
    rows: &[
        n(
            1,
            0,
            "the robot ties the string at v0, laying out in a direction;",
        ),
        n(2, 0, "S ← v0; U ← edges in v0; // initial S & U"),
        n(3, 0, "while U is not empty do"),
        n(4, 1, "remove an unexplored edge e = (v_k, v_u) from U;"),
        n(5, 1, "the robot traverses S to v_k and follows e to v_u;"),
        n(6, 1, "for each edge (hypothesis) e' = (v'_k, v'_u) in U do"),
        n(7, 2, "compute the shortest path {v'_k, …, v0};"),
        n(8, 2, "the robot traverses path {v'_k, …, v0};"),
        n(9, 2, "based on the sensory info during traversal do"),
        n(10, 3, "case (1) or (2)"),
        n(11, 4, "the robot retraces to v_u;"),
        n(12, 4, "reject the hypothesis and continue;"),
        n(13, 3, "case (3)"),
        n(14, 4, "confirm the hypothesis and exit loop;"),
        n(15, 1, "if a hypothesis is confirmed then"),
        n(16, 2, "do 'loop augmentation' on S;"),
        n(17, 1, "else // all hypotheses are rejected"),
        n(18, 2, "do 'non-loop augmentation' on S and U;"),
        n(19, 0, "return S;"),
    ],
};

pub const ALGORITHM_2: Listing = Listing {
    title: "Algorithm 2: mapping by carrying a l = ε string",
    paper: true,
    rows: &[
        n(1, 0, "S ← v0; U ← edges in v0;"),
        n(2, 0, "while U is not empty do"),
        n(3, 1, "remove an unexplored edge e = (v_k, v_u) from U;"),
        n(
            4,
            1,
            "the robot traverses S to v_k and follows e to v_u; ties",
        ),
        c(1, "the string at v_u laying toward e;"),
        n(5, 1, "the robot traverses S searching for the string;"),
        n(6, 1, "if the string is found then"),
        n(7, 2, "do 'loop augmentation' on S;"),
        n(8, 1, "else"),
        n(9, 2, "do 'non-loop augmentation' on S and U;"),
        n(10, 1, "the robot (goes to v_u and) picks up the string;"),
        n(11, 0, "return S;"),
    ],
};

pub const ALGORITHM_3: Listing = Listing {
    title: "Algorithm 3: mapping with a l = c(G) string",
    paper: true,
    rows: &[
        n(
            1,
            0,
            "robot ties the string at v0; S ← v0; U ← edges in v0;",
        ),
        n(2, 0, "while U is not empty do"),
        n(3, 1, "remove a closest edge e = (v_k, v_u) from U;"),
        n(4, 1, "the robot traverses S to v_k and follows e to v_u;"),
        c(1, "unwinds the string along e to v_u;"),
        n(5, 1, "if v_u only contains the new string then"),
        n(6, 2, "do 'non-loop augmentation' on S and U;"),
        n(7, 2, "if v_u becomes saturated now then"),
        n(8, 3, "robot rewinds string to an unsaturated node;"),
        n(9, 1, "else // v_u contains the string already"),
        n(10, 2, "robot searches back along the string looking for"),
        c(2, "the vertex that has one more stringed edge;"),
        n(11, 2, "do 'loop augmentation' on S;"),
        n(12, 2, "robot rewinds string to an unsaturated node;"),
        n(13, 0, "return S;"),
    ],
};

pub const ALGORITHM_4: Listing = Listing {
    title: "Algorithm 4: mapping with a l < c(G) string",
    paper: true,
    rows: &[
        n(
            1,
            0,
            "robot ties the string at v0; S ← v0; U ← edges in v0;",
        ),
        n(2, 0, "while U is not empty do"),
        n(3, 1, "remove a closest edge e = (v_k, v_u) from U;"),
        n(
            4,
            1,
            "the robot traverses e to v_u; unwinds the string to v_u;",
        ),
        n(5, 1, "if v_u only contains the new string then"),
        n(6, 2, "robot searches non-string vertices on S looking"),
        n(7, 2, "for the vertex having a stringed edge;"),
        n(8, 2, "do 'non-loop augmentation' on S and U;"),
        n(9, 1, "else // v_u contains the string already"),
        n(10, 2, "robot searches back along the string looking for"),
        n(11, 2, "the vertex having one more stringed edge;"),
        n(12, 2, "do 'loop augmentation' on S;"),
        n(13, 1, "if string length l is reached then"),
        n(14, 2, "robot rewinds string to an unsaturated vertex;"),
        n(15, 1, "if all vertices within distance l are explored then"),
        n(16, 2, "robot unties string and reties it at a new node;"),
    ],
};

pub const KNOTS_DOOR: Listing = Listing {
    title: "knots-door: depth-first search (clew's reading, clew's numbering)",
    paper: false,
    rows: &[
        n(1, 0, "tie the string at v0; knot 0 next to door 0; S ← v0;"),
        n(2, 0, "while U is not empty do"),
        n(3, 1, "x ← the top of the depth-first stack;"),
        n(4, 1, "if x has no door in U then"),
        n(5, 2, "pop x: cross back to its parent by door 0;"),
        n(6, 1, "else"),
        n(7, 2, "remove e = (x, a), a the lowest door of x in U;"),
        n(8, 2, "follow e to v_u, playing out the string;"),
        n(9, 2, "if v_u has no knot then"),
        n(10, 3, "tie a knot next to the entry door;"),
        n(11, 3, "do 'non-loop augmentation'; push v_u;"),
        n(12, 2, "else // the knot names v'_k and its door 0"),
        n(13, 3, "do 'loop augmentation' e ~ (v'_k, entry door);"),
        n(14, 3, "unless U is empty, cross e back to x;"),
        n(15, 0, "return S;"),
    ],
};

pub const KNOTS_GREEDY: Listing = Listing {
    title: "knots-greedy: GREEDY (clew's reading, clew's numbering)",
    paper: false,
    rows: &[
        n(1, 0, "tie the string at v0; knot 0 next to door 0; S ← v0;"),
        n(2, 0, "while U is not empty do"),
        n(3, 1, "remove the closest e = (v_k, a) from U;"),
        n(4, 1, "traverse S to v_k and follow e to v_u;"),
        n(5, 1, "if v_u has no knot then"),
        n(6, 2, "tie a knot next to the entry door;"),
        n(7, 2, "do 'non-loop augmentation' on S and U;"),
        n(8, 1, "else // the knot names v'_k and its door 0"),
        n(9, 2, "do 'loop augmentation' e ~ (v'_k, entry door);"),
        n(10, 0, "return S;"),
    ],
};

pub const KNOTS_VERTEX: Listing = Listing {
    title: "knots-vertex: plain knots (clew's reading, clew's numbering)",
    paper: false,
    rows: &[
        n(1, 0, "tie the string at v0; a plain knot at v0; S ← v0;"),
        n(2, 0, "while U is not empty do"),
        n(3, 1, "remove the closest e = (v_k, a) from U;"),
        n(4, 1, "traverse S to v_k and follow e to v_u;"),
        n(5, 1, "if v_u has no knot then"),
        n(6, 2, "tie a plain knot;"),
        n(7, 2, "do 'non-loop augmentation' on S and U;"),
        n(8, 1, "else // the knot names the place y"),
        n(
            9,
            2,
            "cross door i, the first stringed door after the entry;",
        ),
        n(
            10,
            2,
            "read knot z: the entry is the r in U with r + i → z;",
        ),
        n(11, 2, "do 'loop augmentation' e ~ (y, r);"),
        n(12, 0, "return S;"),
    ],
};

pub const FIXED_MARKER: Listing = Listing {
    title: "fixed-marker: a pebble that never moves (clew's numbering)",
    paper: false,
    rows: &[
        n(1, 0, "put the marker down at v0; S ← v0; U ← doors of v0;"),
        n(2, 0, "while U is not empty do"),
        n(
            3,
            1,
            "remove the closest e = (v_k, a) from U, passing over those put back;",
        ),
        n(4, 1, "traverse S to v_k and follow e to v_u;"),
        n(5, 1, "for each hypothesis h' = (v'_k, b) in U do"),
        n(6, 2, "the robot traverses the shortest path {v'_k, …, v0};"),
        n(
            7,
            2,
            "if the marker is at the end then // the robot is at v0",
        ),
        n(
            8,
            3,
            "probe (measure, if need be) by which door it came in;",
        ),
        n(
            9,
            3,
            "the door the path says, alone: confirm h', exit loop;",
        ),
        n(
            10,
            3,
            "doors alike: put e back in U, cross back to v_k, next e;",
        ),
        n(11, 2, "reject h' (case 1 or 2), retrace to v_u, continue;"),
        n(
            12,
            1,
            "if a hypothesis is confirmed then do 'loop augmentation';",
        ),
        n(13, 1, "else do 'non-loop augmentation' on S and U;"),
        n(14, 0, "return S;"),
    ],
};

pub const GENERIC: Listing = Listing {
    title: "the outline of Section III (clew's numbering)",
    paper: false,
    rows: &[
        n(1, 0, "S ← v0; U ← doors of v0; place the oracle;"),
        n(2, 0, "while U is not empty do"),
        n(3, 1, "remove an edge e = (v_k, a) from U;"),
        n(4, 1, "traverse S to v_k and follow e to v_u;"),
        n(5, 1, "validate: where is v_u in S, entered by which door?"),
        n(6, 1, "if v_u is a known vertex then"),
        n(7, 2, "do 'loop augmentation' on S;"),
        n(8, 1, "else"),
        n(9, 2, "do 'non-loop augmentation' on S and U;"),
        n(
            10,
            1,
            "move the oracle as needed (rewind, re-tie, pick up);",
        ),
        n(11, 0, "return S;"),
    ],
};

/// The listing shown for `algorithm`.
pub fn listing(algorithm: &str) -> &'static Listing {
    match algorithm {
        "fixed-epsilon" => &ALGORITHM_1,
        "movable-epsilon" => &ALGORITHM_2,
        "circumference" => &ALGORITHM_3,
        "bounded" => &ALGORITHM_4,
        "knots-door" => &KNOTS_DOOR,
        "knots-greedy" => &KNOTS_GREEDY,
        "knots-vertex" => &KNOTS_VERTEX,
        "fixed-marker" => &FIXED_MARKER,
        _ => &GENERIC,
    }
}

/// The numbered lines `first..=last` that the current event executes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Span {
    pub first: u8,
    pub last: u8,
}

impl Span {
    fn one(line: u8) -> Option<Span> {
        Some(Span {
            first: line,
            last: line,
        })
    }

    fn range(first: u8, last: u8) -> Option<Span> {
        Some(Span { first, last })
    }

    pub fn contains(&self, line: u8) -> bool {
        (self.first..=self.last).contains(&line)
    }
}

/// What the lines are read from: the events applied (`events`, the last one
/// the current) and the observer state after them.
/// A sequence of events by reference, so that a slice too is read through
/// one `dyn` (a slice is unsized).
struct By<'a, E: ?Sized>(&'a E);

impl<E: EventSeq + ?Sized> EventSeq for By<'_, E> {
    fn len(&self) -> usize {
        self.0.len()
    }

    fn get(&self, i: usize) -> Event {
        self.0.get(i)
    }
}

struct Ctx<'a> {
    events: &'a dyn EventSeq,
    obs: &'a Observer,
}

impl Ctx<'_> {
    fn get(&self, i: usize) -> Event {
        self.events.get(i)
    }

    fn last(&self) -> Option<Event> {
        self.events.len().checked_sub(1).map(|i| self.get(i))
    }

    /// The event before the current one.
    fn previous(&self) -> Option<Event> {
        self.events.len().checked_sub(2).map(|i| self.get(i))
    }

    /// Whether anything was explored yet (the set-up is over).
    fn started(&self) -> bool {
        (0..self.events.len()).any(|i| matches!(self.get(i), Event::Explore { .. }))
    }

    /// Where the events since the last Explore start (inclusive).
    fn explored_at(&self) -> usize {
        (0..self.events.len())
            .rev()
            .find(|&i| matches!(self.get(i), Event::Explore { .. }))
            .unwrap_or(0)
    }

    /// The events since the last Explore (inclusive), latest first.
    fn since_explore_backwards(&self) -> impl Iterator<Item = Event> + '_ {
        (self.explored_at()..self.events.len())
            .rev()
            .map(|i| self.get(i))
    }

    /// The algorithm's latest narration since the last Explore.
    fn narration(&self) -> Option<Event> {
        self.since_explore_backwards().find(|e| !e.is_physical())
    }

    /// The latest augmentation since the last Explore.
    fn augmented(&self) -> Option<Event> {
        self.since_explore_backwards().find(|e| e.is_augmentation())
    }

    /// For the string searches: whether the events since the last Explore
    /// show a search back along the string (the Drop followed by a Visit)
    /// rather than a tour of vertices off the string (Drop then a crossing).
    fn searched_along_string(&self) -> Option<bool> {
        let len = self.events.len();
        let drop = (self.explored_at()..len).find(|&i| matches!(self.get(i), Event::Drop))?;
        match (drop + 1 < len).then(|| self.get(drop + 1)) {
            Some(Event::Visit { .. }) => Some(true),
            Some(_) => Some(false),
            // The Drop is the current event: read v_u's string, as the
            // algorithm does (MODEL.md §5.5-6).
            None => Some(other_string_here(self.obs)),
        }
    }
}

/// Whether the robot's vertex holds string besides the last segment laid.
fn other_string_here(obs: &Observer) -> bool {
    let body = obs.body();
    let string = body.string();
    let here = body.at();
    if string.tied().is_some_and(|(v, _)| v == here) {
        return true;
    }
    let laid = string.laid();
    let before = laid.len().saturating_sub(1);
    laid.iter()
        .take(before)
        .any(|s| s.from().0 == here || s.to().0 == here)
}

/// The lines of `algorithm`'s listing that the last of `events` executes,
/// `obs` being the state after them; `None` before anything happened, or
/// for an event no line describes.
pub fn current<E: EventSeq + ?Sized>(algorithm: &str, events: &E, obs: &Observer) -> Option<Span> {
    let events = By(events);
    let ctx = Ctx {
        events: &events,
        obs,
    };
    let last = &ctx.last()?;
    match algorithm {
        "fixed-epsilon" => fixed_epsilon(&ctx, last),
        "movable-epsilon" => movable_epsilon(&ctx, last),
        "circumference" => circumference(&ctx, last),
        "bounded" => bounded(&ctx, last),
        "knots-door" => knots_door(&ctx, last),
        "knots-greedy" => knots_greedy(&ctx, last),
        "knots-vertex" => knots_vertex(&ctx, last),
        "fixed-marker" => fixed_marker(&ctx, last),
        _ => generic(&ctx, last),
    }
}

fn fixed_epsilon(ctx: &Ctx, last: &Event) -> Option<Span> {
    match last {
        Event::Tie { .. } => Span::one(1),
        Event::Explore { .. } => Span::one(4),
        Event::Go {
            intent: Intent::Travel | Intent::Explore,
            ..
        } => Span::one(5),
        Event::Test { .. } => Span::range(6, 7),
        Event::Go {
            intent: Intent::Validate,
            ..
        } => Span::one(8),
        Event::Reject { .. } => Span::one(10),
        Event::Go {
            intent: Intent::Retrace,
            ..
        } => Span::one(11),
        Event::Confirm => Span::range(13, 14),
        Event::Loop { .. } => Span::one(16),
        Event::NonLoop { .. } => Span::one(18),
        Event::Done => Span::one(19),
        _ => fallback(ctx),
    }
}

fn movable_epsilon(ctx: &Ctx, last: &Event) -> Option<Span> {
    match last {
        Event::Explore { .. } => Span::one(3),
        Event::Go {
            intent: Intent::Travel | Intent::Explore,
            ..
        }
        | Event::Tie { .. } => Span::one(4),
        Event::Go {
            intent: Intent::Validate,
            ..
        }
        | Event::Test { .. }
        | Event::Visit { .. } => Span::one(5),
        // The last candidate's rejection ends the tour: the string was not found.
        Event::Reject { .. } => match &ctx.obs.activity().hypothesis {
            Some(h) if h.k == h.of => Span::one(8),
            _ => Span::one(5),
        },
        Event::Confirm => Span::one(6),
        Event::Loop { .. } => Span::one(7),
        Event::NonLoop { .. } => Span::one(9),
        Event::Go {
            intent: Intent::Retrace,
            ..
        }
        | Event::Untie => Span::one(10),
        Event::Done => Span::one(11),
        _ => fallback(ctx),
    }
}

fn circumference(ctx: &Ctx, last: &Event) -> Option<Span> {
    match last {
        Event::Tie { .. } => Span::one(1),
        Event::Explore { .. } => Span::one(3),
        Event::Go {
            intent: Intent::Explore | Intent::Travel,
            ..
        } => Span::one(4),
        Event::NonLoop { .. } => Span::one(6),
        Event::Drop => Span::one(9),
        Event::Visit { .. }
        | Event::Go {
            intent: Intent::Validate,
            ..
        } => Span::one(10),
        Event::Loop { .. } => Span::one(11),
        Event::PickUp => Span::one(12),
        Event::Rewind { .. } => match ctx.augmented() {
            Some(Event::Loop { .. }) => Span::one(12),
            _ => Span::range(7, 8),
        },
        Event::Done => Span::one(13),
        _ => fallback(ctx),
    }
}

fn bounded(ctx: &Ctx, last: &Event) -> Option<Span> {
    let tour = || ctx.searched_along_string() == Some(false);
    match last {
        Event::Tie { .. } if !ctx.started() => Span::one(1),
        Event::Tie { .. }
        | Event::Untie
        | Event::Go {
            intent: Intent::Travel,
            ..
        } => Span::range(15, 16),
        Event::Explore { .. } => Span::one(3),
        Event::Go {
            intent: Intent::Explore,
            ..
        } => Span::one(4),
        Event::NonLoop { .. } => Span::one(8),
        Event::Loop { .. } => Span::one(12),
        Event::Drop if tour() => Span::range(5, 7),
        Event::Drop => Span::one(9),
        Event::Go {
            intent: Intent::Validate,
            ..
        }
        | Event::Visit { .. } => {
            if tour() {
                Span::range(6, 7)
            } else {
                Span::range(10, 11)
            }
        }
        Event::Go {
            intent: Intent::Retrace,
            ..
        } => Span::range(6, 7),
        Event::PickUp => match ctx.augmented() {
            Some(Event::Loop { .. }) => Span::one(14),
            _ => Span::range(6, 7),
        },
        Event::Rewind { .. } => {
            let body = ctx.obs.body();
            let full = match body.string().length() {
                StringLength::Edges(l) => body.string().laid().len() + 1 == l as usize,
                _ => false,
            };
            if full && !matches!(ctx.previous(), Some(Event::PickUp)) {
                Span::range(13, 14)
            } else {
                Span::one(14)
            }
        }
        // Algorithm 4 has no `return S`: the loop of line 2 ends.
        Event::Done => Span::one(2),
        _ => fallback(ctx),
    }
}

fn knots_door(ctx: &Ctx, last: &Event) -> Option<Span> {
    match last {
        Event::Tie { .. } | Event::Knot { id: 0, .. } => Span::one(1),
        Event::Explore { .. } => Span::one(7),
        Event::Go {
            intent: Intent::Explore,
            ..
        } => Span::one(8),
        Event::Knot { .. } => Span::one(10),
        Event::NonLoop { .. } => Span::one(11),
        Event::Recognise { .. } => Span::one(12),
        Event::Loop { .. } => Span::one(13),
        Event::Go {
            intent: Intent::Travel,
            ..
        } if matches!(ctx.previous(), Some(Event::Loop { .. })) => Span::one(14),
        Event::Go {
            intent: Intent::Travel,
            ..
        } => Span::range(4, 5),
        Event::Done => Span::one(15),
        _ => fallback(ctx),
    }
}

fn knots_greedy(ctx: &Ctx, last: &Event) -> Option<Span> {
    match last {
        Event::Tie { .. } | Event::Knot { id: 0, .. } => Span::one(1),
        Event::Explore { .. } => Span::one(3),
        Event::Go {
            intent: Intent::Travel | Intent::Explore,
            ..
        } => Span::one(4),
        Event::Knot { .. } => Span::one(6),
        Event::NonLoop { .. } => Span::one(7),
        Event::Recognise { .. } => Span::one(8),
        Event::Loop { .. } => Span::one(9),
        Event::Done => Span::one(10),
        _ => fallback(ctx),
    }
}

fn knots_vertex(ctx: &Ctx, last: &Event) -> Option<Span> {
    match last {
        Event::Tie { .. } | Event::Knot { id: 0, .. } => Span::one(1),
        Event::Explore { .. } => Span::one(3),
        Event::Go {
            intent: Intent::Travel | Intent::Explore,
            ..
        } => Span::one(4),
        Event::Knot { .. } => Span::one(6),
        Event::NonLoop { .. } => Span::one(7),
        Event::Recognise { .. } => Span::one(8),
        Event::Go {
            intent: Intent::Validate,
            ..
        } => Span::one(9),
        // The knot beyond is read and the entry door inferred in one step.
        Event::Loop { .. } => Span::range(10, 11),
        Event::Done => Span::one(12),
        _ => fallback(ctx),
    }
}

fn fixed_marker(ctx: &Ctx, last: &Event) -> Option<Span> {
    // Past the test path's doors, validating crossings are probes at v0.
    let probing = || {
        ctx.obs
            .activity()
            .hypothesis
            .as_ref()
            .is_some_and(|h| h.progress as usize >= h.path.len())
    };
    match last {
        Event::PlaceMarker => Span::one(1),
        Event::Explore { .. } => Span::one(3),
        Event::Go {
            intent: Intent::Travel | Intent::Explore,
            ..
        } => Span::one(4),
        Event::Test { .. } => Span::one(5),
        Event::Go {
            intent: Intent::Validate,
            ..
        } if probing() => Span::range(7, 8),
        Event::Go {
            intent: Intent::Validate,
            ..
        } => Span::one(6),
        Event::Confirm => Span::one(9),
        Event::Defer { .. } => Span::one(10),
        Event::Go {
            intent: Intent::Retrace,
            ..
        } => match ctx.narration() {
            Some(Event::Defer { .. }) => Span::one(10),
            _ => Span::one(11),
        },
        Event::Reject { .. } => Span::one(11),
        Event::Loop { .. } => Span::one(12),
        Event::NonLoop { .. } => Span::one(13),
        Event::Done => Span::one(14),
        _ => fallback(ctx),
    }
}

fn generic(ctx: &Ctx, last: &Event) -> Option<Span> {
    match last {
        Event::Explore { .. } => Span::one(3),
        Event::Go {
            intent: Intent::Travel | Intent::Explore,
            ..
        } if ctx.augmented().is_none() => Span::one(4),
        Event::Test { .. }
        | Event::Reject { .. }
        | Event::Confirm
        | Event::Visit { .. }
        | Event::Recognise { .. }
        | Event::Defer { .. }
        | Event::Go {
            intent: Intent::Validate | Intent::Retrace,
            ..
        } => Span::one(5),
        Event::Loop { .. } => Span::range(6, 7),
        Event::NonLoop { .. } => Span::range(8, 9),
        Event::Done => Span::one(11),
        _ if !ctx.started() => Span::one(1),
        _ => Span::one(10),
    }
}

/// An event no line of the listing describes (a refused door, say): no
/// line is highlighted rather than a guessed one.
fn fallback(_: &Ctx) -> Option<Span> {
    None
}
