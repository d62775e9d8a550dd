//! `--oracle NAME`: the oracle a built-in algorithm carries, or `none`.
//!
//! One small function, [`oracle`], turns a name into the kind of oracle,
//! from the description the robot protocol gives of it
//! (`crate::remote::oracle`). Algorithms that
//! carry one oracle share one kind: the ε string tied once, the ε string
//! carried, an unbounded string with knots (plain or at a door: the same
//! string), a string of the circumference, a string of l ≥ 1 edges, a
//! marker put down at the start, a marker carried.

use crate::algo::ALGORITHMS;
use crate::remote::oracle::{MarkerKind, StringKind};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Oracle {
    /// Nothing: the robot senses degrees only.
    Nothing,
    FixedEpsilon,
    MovableEpsilon,
    Knots,
    Circumference,
    Bounded,
    FixedMarker,
    Marker,
}

/// The oracle `name` stands for: `none`, or a built-in algorithm's name.
pub fn oracle(name: &str) -> Result<Oracle, String> {
    use Oracle::*;
    if name == "none" {
        return Ok(Nothing);
    }
    let known = || {
        let names: Vec<_> = ALGORITHMS.iter().map(|a| a.name).collect();
        format!("`none` or an algorithm's name: {}", names.join(", "))
    };
    let Some(a) = crate::algo::named(name) else {
        return Err(format!(
            "unknown oracle `{}`; give {}",
            crate::text::echo(name),
            known()
        ));
    };
    // What the oracle is, read where the robot protocol reads it
    // (`remote::oracle`), so that a new built-in is classified once.
    let choice = crate::algo::Choice::new(a.name, a.takes_length.then_some(1))
        .map_err(|e| format!("{e}; give {}", known()))?;
    let o = crate::remote::oracle::Oracle::of(&choice);
    Ok(match (o.string, o.marker) {
        (_, MarkerKind::Fixed) => FixedMarker,
        (_, MarkerKind::Movable) => Marker,
        (StringKind::Epsilon, _) if o.fixed => FixedEpsilon,
        (StringKind::Epsilon, _) => MovableEpsilon,
        (StringKind::Unbounded, _) => Knots,
        (StringKind::Long, _) => Circumference,
        (StringKind::Edges, _) => Bounded,
        (StringKind::None, MarkerKind::None) => Nothing,
    })
}

impl Oracle {
    /// The built-in algorithms that carry this oracle, in registry order.
    pub fn algorithms(self) -> Vec<&'static str> {
        ALGORITHMS
            .iter()
            .filter(|a| oracle(a.name) == Ok(self))
            .map(|a| a.name)
            .collect()
    }

    /// In words.
    pub fn describe(self) -> &'static str {
        match self {
            Oracle::Nothing => "no oracle: the robot senses degrees only",
            Oracle::FixedEpsilon => "an ε string tied once at the start, pointing at a door",
            Oracle::MovableEpsilon => "an ε string carried and re-tied, pointing at a door",
            Oracle::Knots => "an unbounded string with knots",
            Oracle::Circumference => "a string of length c(G), the circumference",
            Oracle::Bounded => "a string of l ≥ 1 edges",
            Oracle::FixedMarker => "one marker put down at the start, never moved",
            Oracle::Marker => "one movable marker",
        }
    }
}
