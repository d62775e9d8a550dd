//! The event stream of a run: what the robot did and why, in robot-side terms
//! only (relative doors, map vertex numbers, knot ids). No vertex id or port
//! number of the world ever appears here, which is what makes the invariance
//! test of MODEL.md §5 meaningful.

use serde::{Deserialize, Serialize};

/// Why a crossing was made (MODEL.md §3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Intent {
    Explore,
    Travel,
    Validate,
    Retrace,
    Rewind,
}

impl Intent {
    pub const ALL: [Intent; 5] = [
        Intent::Explore,
        Intent::Travel,
        Intent::Validate,
        Intent::Retrace,
        Intent::Rewind,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Intent::Explore => "explore",
            Intent::Travel => "travel",
            Intent::Validate => "validate",
            Intent::Retrace => "retrace",
            Intent::Rewind => "rewind",
        }
    }
}

/// How a hypothesis test ended, in the paper's numbering (III.A-1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Case {
    /// The string was met before the end of the test path.
    StringEarly,
    /// At the end of the path: no string, or the wrong arrival door.
    WrongEnd,
    /// A door of the path is not there (the sensed degree is too small).
    NoDoor,
    /// A sensed degree is not the degree S gives the vertex the hypothesis
    /// puts the robot at (the improved algorithms only).
    Degree,
}

impl Case {
    /// The paper's case number; a missing door counts as case 2 (the robot did
    /// not arrive where the hypothesis said).
    pub fn number(self) -> u8 {
        match self {
            Case::StringEarly => 1,
            Case::WrongEnd | Case::NoDoor | Case::Degree => 2,
        }
    }
}

/// A map half-edge (v, door) in the robot's own numbering.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Half {
    pub v: u32,
    pub door: u32,
}

impl Half {
    pub fn new(v: usize, door: usize) -> Half {
        Half {
            v: v as u32,
            door: door as u32,
        }
    }
}

impl std::fmt::Display for Half {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // A map door, written apart from the robot's relative "door d".
        write!(f, "(v{}, {})", self.v, self.door)
    }
}

/// One event of a run. The first group is physical and emitted by the robot's
/// body itself; the second is the algorithm's narration of what it is doing.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Event {
    /// Cross relative door `door` (cost 1). Holding the free end of a tied
    /// string lays one segment along the edge.
    Go {
        door: u32,
        intent: Intent,
    },
    /// Cross back along the last laid segment, picking it up (cost 1).
    Rewind {
        door: u32,
    },
    /// A `go` through `door` refused: it needs more string than there is.
    Refused {
        door: u32,
    },
    /// Tie the carried string here; an ε string points at `door`.
    Tie {
        door: Option<u32>,
    },
    Untie,
    /// Drop the free end here.
    Drop,
    /// Pick the free end up here.
    PickUp,
    /// Tie knot `id` here, plain or next to `door`.
    Knot {
        id: u32,
        door: Option<u32>,
    },
    /// Put the marker down here (it marks the vertex, not a door).
    PlaceMarker,
    /// Pick the marker up here.
    TakeMarker,

    /// e = (v_k, a) is taken from U to be explored.
    Explore {
        e: Half,
    },
    /// Hypothesis k of `of`: "v_u is h.v, entered by h.door", tested by walking
    /// `path` (relative doors, the last one the expected arrival door at v0
    /// relative to the string's direction, for `fixed-epsilon`).
    Test {
        k: u32,
        of: u32,
        h: Half,
        path: Vec<u32>,
    },
    /// The hypothesis under test is rejected after `after` steps of its path.
    Reject {
        case: Case,
        after: u32,
    },
    /// The hypothesis under test is confirmed (the paper's case 3).
    Confirm,
    /// The robot heads for known vertex `v` to look for the string (a tour
    /// of candidates, or a search back along the string).
    Visit {
        v: u32,
    },
    /// v_u is new: it becomes map vertex |S|, with `degree` doors, door 0 the
    /// far end of e.
    NonLoop {
        degree: u32,
    },
    /// v_u is the known vertex `other.v`, entered by `other.door`: e ~ other.
    Loop {
        e: Half,
        other: Half,
    },
    /// e goes back to U: the robot cannot tell yet where it leads (a
    /// pebble robot whose marker cannot name the door it came in by). It
    /// is tried again once S has grown.
    Defer {
        e: Half,
    },
    /// Map vertex `v` is identified on arrival: by its knot (knots
    /// algorithms), or by sight (`circumference+`, `bounded+`).
    Recognise {
        v: u32,
    },
    /// U is empty: the map is complete.
    Done,
    /// Free text from a robot program's narration (docs/robots.md): shown
    /// in the log, never checked. At most [`NOTE_MAX`] characters.
    Note {
        text: String,
    },
}

/// The longest note a robot may narrate, in characters.
pub const NOTE_MAX: usize = 200;

impl Event {
    /// Whether this event costs a crossing.
    pub fn is_crossing(&self) -> bool {
        matches!(self, Event::Go { .. } | Event::Rewind { .. })
    }

    /// The intent of a crossing, or `None` for zero-cost events.
    pub fn intent(&self) -> Option<Intent> {
        match self {
            Event::Go { intent, .. } => Some(*intent),
            Event::Rewind { .. } => Some(Intent::Rewind),
            _ => None,
        }
    }

    /// Events the robot's body emits itself; an algorithm may not narrate them.
    pub fn is_physical(&self) -> bool {
        matches!(
            self,
            Event::Go { .. }
                | Event::Rewind { .. }
                | Event::Refused { .. }
                | Event::Tie { .. }
                | Event::Untie
                | Event::Drop
                | Event::PickUp
                | Event::Knot { .. }
                | Event::PlaceMarker
                | Event::TakeMarker
        )
    }

    /// Augmentations, for the stepper's `{` and `}` jumps.
    pub fn is_augmentation(&self) -> bool {
        matches!(self, Event::NonLoop { .. } | Event::Loop { .. })
    }
}

/// Crossings counted by intent.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Costs {
    pub explore: u64,
    pub travel: u64,
    pub validate: u64,
    pub retrace: u64,
    pub rewind: u64,
}

// A tally indexed by `Intent as usize` reads back through `Intent::ALL`.
const _: () = {
    let mut i = 0;
    while i < Intent::ALL.len() {
        assert!(
            Intent::ALL[i] as usize == i,
            "Intent::ALL is not in declaration order"
        );
        i += 1;
    }
};

impl Costs {
    pub fn total(&self) -> u64 {
        self.explore + self.travel + self.validate + self.retrace + self.rewind
    }

    pub fn add(&mut self, intent: Intent) {
        *self.get_mut(intent) += 1;
    }

    /// The costs of counts by intent, in the order of [`Intent::ALL`]
    /// (which is `Intent as usize`, as `Body` indexes its tally: checked
    /// when compiling, below).
    pub fn from_tally(tally: [u64; Intent::ALL.len()]) -> Costs {
        let mut costs = Costs::default();
        for (intent, n) in Intent::ALL.into_iter().zip(tally) {
            *costs.get_mut(intent) = n;
        }
        costs
    }

    pub fn get(&self, intent: Intent) -> u64 {
        match intent {
            Intent::Explore => self.explore,
            Intent::Travel => self.travel,
            Intent::Validate => self.validate,
            Intent::Retrace => self.retrace,
            Intent::Rewind => self.rewind,
        }
    }

    fn get_mut(&mut self, intent: Intent) -> &mut u64 {
        match intent {
            Intent::Explore => &mut self.explore,
            Intent::Travel => &mut self.travel,
            Intent::Validate => &mut self.validate,
            Intent::Retrace => &mut self.retrace,
            Intent::Rewind => &mut self.rewind,
        }
    }
}
