//! The protocol's messages (docs/robots.md): what a robot program may send,
//! and the senses clew answers with. Field names here are the protocol; a
//! change is a new protocol version.

use super::oracle::Oracle;
use crate::body::Robot;
use crate::event::{Case, Intent};

use crate::exchange::Exchange;
use serde::{Deserialize, Serialize};

/// The protocol version this clew speaks.
pub const VERSION: u32 = 1;

/// One message from the robot. Unknown fields and unknown `do` values are
/// protocol violations, so that a typo is told, not ignored.
#[derive(Debug, Deserialize)]
#[serde(tag = "do", rename_all = "snake_case", deny_unknown_fields)]
pub enum Action {
    Go {
        door: usize,
        #[serde(default)]
        intent: Option<Why>,
    },
    /// Several doors in one message; stops early after the first crossing
    /// whose arrival shows one of `until`, or at a refused step.
    Walk {
        doors: Vec<usize>,
        #[serde(default)]
        intent: Option<Why>,
        #[serde(default)]
        until: Vec<Sight>,
    },
    Rewind,
    Tie {
        #[serde(default)]
        door: Option<usize>,
    },
    Untie,
    Drop,
    PickUp,
    Knot {
        #[serde(default)]
        door: Option<usize>,
    },
    PlaceMarker,
    TakeMarker,
    // Narration: advisory, shown and recorded, never checked.
    Explore {
        v: u32,
        door: u32,
    },
    Test {
        k: u32,
        of: u32,
        v: u32,
        door: u32,
        #[serde(default)]
        path: Vec<u32>,
    },
    Reject {
        case: CaseName,
        #[serde(default)]
        after: u32,
    },
    Confirm,
    Visit {
        v: u32,
    },
    NonLoop {
        degree: u32,
    },
    Loop {
        v: u32,
        door: u32,
        to_v: u32,
        to_door: u32,
    },
    Defer {
        v: u32,
        door: u32,
    },
    Recognise {
        v: u32,
    },
    /// Free text for the log (cut to `event::NOTE_MAX` characters).
    Note {
        text: String,
    },
    /// The end: the robot's map in the exchange JSON, in its own numbering.
    Done {
        map: Exchange,
    },
    GiveUp {
        #[serde(default)]
        reason: String,
    },
}

/// What a walk may stop at, sensed on arrival.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sight {
    /// Any string here: a segment, an end or a knot.
    String,
    Knot,
    Marker,
    Tied,
    FreeEnd,
}

impl Sight {
    pub fn seen(self, robot: &Robot) -> bool {
        match self {
            Sight::String => robot.string_here(),
            Sight::Knot => robot.first_knot_here().is_some(),
            Sight::Marker => robot.marker_here(),
            Sight::Tied => robot.tied_here().is_some(),
            Sight::FreeEnd => robot.free_end_here().is_some(),
        }
    }
}

/// An end of the string here: the door it points at (ε) or its last segment
/// came in by (`null` when none).
#[derive(Serialize)]
pub struct End {
    pub door: Option<usize>,
}

#[derive(Serialize)]
pub struct KnotSeen {
    pub id: u32,
    pub door: Option<usize>,
}

/// Everything MODEL.md §2 lets the robot sense where it stands, and nothing
/// else: relative doors, counts and knot ids. Absent fields are empty or
/// false, which keeps the usual answer short.
#[derive(Serialize)]
pub struct Senses {
    pub degree: usize,
    /// `[door, segments]` for each door with string along it.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub string: Vec<(usize, u32)>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tied: Option<End>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub free_end: Option<End>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub knots: Vec<KnotSeen>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub marker: bool,
    /// Whether the robot holds the free end (or carries the untied string);
    /// only with a string.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub holding: Option<bool>,
    /// Whether the robot carries the marker; only with a marker.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub carrying: Option<bool>,
}

impl Senses {
    pub fn read(robot: &Robot, oracle: &Oracle) -> Senses {
        let string = oracle.has_string();
        let marker = oracle.marker != super::oracle::MarkerKind::None;
        Senses {
            degree: robot.degree(),
            string: if string {
                robot.string_doors()
            } else {
                Vec::new()
            },
            tied: robot
                .tied_here()
                .filter(|_| string)
                .map(|door| End { door }),
            free_end: robot
                .free_end_here()
                .filter(|_| string)
                .map(|door| End { door }),
            knots: robot
                .knots_here()
                .into_iter()
                .map(|(id, door)| KnotSeen { id, door })
                .collect(),
            marker: marker && robot.marker_here(),
            holding: string.then(|| robot.holding()),
            carrying: marker.then(|| robot.carries_marker()),
        }
    }
}

/// The first line clew sends.
#[derive(Serialize)]
pub struct Greeting<'a> {
    pub protocol: &'static str,
    pub version: u32,
    pub oracle: &'a Oracle,
    pub senses: Senses,
}

/// The answer to every message but the last.
#[derive(Serialize, Default)]
pub struct Answer {
    pub ok: bool,
    /// Why a `go` (or a walk's step) was refused: not a fault.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub refused: Option<String>,
    /// The id of the knot just tied.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub knot: Option<u32>,
    /// Steps a walk took.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub walked: Option<usize>,
    /// The sight a walk stopped at.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped: Option<&'static str>,
    /// `done` or `give_up` acknowledged: clew closes the robot's input next.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end: Option<&'static str>,
    /// The robot broke the protocol or a rule; the run ends.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fault: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub senses: Option<Senses>,
}

impl Sight {
    pub fn name(self) -> &'static str {
        match self {
            Sight::String => "string",
            Sight::Knot => "knot",
            Sight::Marker => "marker",
            Sight::Tied => "tied",
            Sight::FreeEnd => "free_end",
        }
    }
}

/// A crossing's intent as the protocol spells it (MODEL.md §3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Why {
    Explore,
    Travel,
    Validate,
    Retrace,
    Rewind,
}

impl Why {
    /// `travel` when the robot does not say: the neutral one.
    pub fn intent(why: Option<Why>) -> Intent {
        match why.unwrap_or(Why::Travel) {
            Why::Explore => Intent::Explore,
            Why::Travel => Intent::Travel,
            Why::Validate => Intent::Validate,
            Why::Retrace => Intent::Retrace,
            Why::Rewind => Intent::Rewind,
        }
    }
}

/// How a hypothesis test ended, as the protocol spells it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CaseName {
    StringEarly,
    WrongEnd,
    NoDoor,
    Degree,
}

impl From<CaseName> for Case {
    fn from(c: CaseName) -> Case {
        match c {
            CaseName::StringEarly => Case::StringEarly,
            CaseName::WrongEnd => Case::WrongEnd,
            CaseName::NoDoor => Case::NoDoor,
            CaseName::Degree => Case::Degree,
        }
    }
}
