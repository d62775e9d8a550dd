//! `--oracle NAME`: the oracle a built-in algorithm carries, or `none`.
//!
//! One small function, [`oracle`], turns a name into the kind of oracle,
//! so that a shared `Oracle` type can replace it later. Algorithms that
//! carry one oracle share one kind: the ε string tied once, the ε string
//! carried, an unbounded string with knots (plain or at a door: the same
//! string), a string of the circumference, a string of l ≥ 1 edges, a
//! marker put down at the start, a marker carried.

use crate::algo::ALGORITHMS;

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
    Ok(match a.name {
        "fixed-epsilon" | "fixed-epsilon+" | "fixed-epsilon*" => FixedEpsilon,
        "movable-epsilon" | "movable-epsilon+" => MovableEpsilon,
        "knots-door" | "knots-vertex" | "knots-greedy" => Knots,
        "circumference" | "circumference+" => Circumference,
        "bounded" | "bounded+" | "bounded-unknown" => Bounded,
        "fixed-marker" => FixedMarker,
        "marker" => Marker,
        other => {
            return Err(format!(
                "the oracle of `{other}` is not known to `mappable` yet; give {}",
                known()
            ));
        }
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
