//! Which oracle a robot program carries: read off the built-in algorithm
//! named by `--oracle`, so that every oracle clew has can be given to a
//! robot, and what that oracle lets the robot do.

use crate::algo::Choice;
use crate::body::StringLength;
use serde::Serialize;

/// The string, as the robot is told of it in the greeting.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StringKind {
    /// No string at all (`none`, the marker oracles).
    None,
    /// l = ε: tied pointing at a door, never laid.
    Epsilon,
    /// l edges (`bounded`); the length is told unless `bounded-unknown`.
    Edges,
    /// Long enough that no simple path exhausts it (`circumference`); no knots.
    Long,
    /// l ≫ |E|, knots allowed (the knotted algorithms).
    Unbounded,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MarkerKind {
    None,
    /// Carried from the start; put down and picked up anywhere.
    Movable,
    /// Put down at the start by clew; the robot may not move it.
    Fixed,
}

/// The oracle, as sent in the greeting (field names are the protocol's).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Oracle {
    /// The `--oracle` name: a built-in algorithm's, or `none`.
    pub name: &'static str,
    pub string: StringKind,
    /// l, for `edges` when the robot is told it; `null` otherwise.
    pub length: Option<u32>,
    /// The string is tied by clew at the start, pointing at door 0, and may
    /// not be moved.
    pub fixed: bool,
    pub knots: bool,
    pub marker: MarkerKind,
}

impl Oracle {
    /// The oracle of `choice.algorithm`. Read from the algorithm's string
    /// and marker fields, with its name telling fixed from movable, knotted
    /// from plain and told from untold, so that a new built-in gets one too.
    pub fn of(choice: &Choice) -> Oracle {
        let a = choice.algorithm;
        let fixed = a.name.starts_with("fixed-");
        let mut oracle = Oracle {
            name: a.name,
            string: StringKind::None,
            length: None,
            fixed: false,
            knots: false,
            marker: MarkerKind::None,
        };
        if a.name == crate::algo::NO_ORACLE.name {
            return oracle;
        }
        if a.pebble {
            oracle.marker = if fixed {
                MarkerKind::Fixed
            } else {
                MarkerKind::Movable
            };
            return oracle;
        }
        match choice.string() {
            StringLength::Epsilon => {
                oracle.string = StringKind::Epsilon;
                oracle.fixed = fixed;
            }
            StringLength::Edges(l) => {
                oracle.string = StringKind::Edges;
                oracle.length = (!a.name.ends_with("-unknown")).then_some(l);
            }
            StringLength::Unbounded if a.name.starts_with("knots") => {
                oracle.string = StringKind::Unbounded;
                oracle.knots = true;
            }
            StringLength::Unbounded => oracle.string = StringKind::Long,
        }
        oracle
    }

    pub fn has_string(&self) -> bool {
        self.string != StringKind::None
    }
}
