//! Can any robot with a given oracle map this world? (issue 15)
//!
//! Two rooted worlds are *indistinguishable* to an oracle when every
//! sequence of actions gives the same senses in both. A robot can map W
//! only if every world indistinguishable from W is isomorphic to W; a
//! non-isomorphic indistinguishable world, a *twin*, proves that no robot
//! with that oracle can: whatever map it returns is wrong for one of them.
//! [`decide`] answers:
//!
//! - **no**, with a twin: the 2-fold cover ([`cover`]) for no oracle; for a
//!   marker, a world built from the minimal automaton Q ([`quotient`],
//!   [`twin`]), checked by partition refinement (for a movable marker over
//!   (room, entry door, marker) states, [`pebble`]) and by `iso`;
//! - **yes**, with the reason a robot finishes: the algorithm that maps
//!   every world, or for a marker "no twin exists" (Q minimal, or the
//!   search from Q complete) together with a built-in robot that maps W;
//! - **unknown**: the search stopped at its bound, or no twin exists but no
//!   built-in robot of the oracle finishes on W.
//!
//! This reads ground truth (`World`), so it lives with the studies, not in
//! `algo`.

pub mod cover;
mod oracle;
pub mod pebble;
pub mod quotient;
pub mod rejoin;
pub mod tell;
pub mod twin;

pub use oracle::{Oracle, oracle};

use crate::algo::Choice;
use crate::body::NullSink;
use crate::distinguish::{Mark, Refinement};
use crate::iso::isomorphic;
use crate::world::World;
use quotient::Quotient;
use std::sync::Arc;
use twin::Search;

/// The answer's kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    Yes,
    No,
    Unknown,
}

impl Verdict {
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Yes => "yes",
            Verdict::No => "no",
            Verdict::Unknown => "unknown",
        }
    }
}

/// What the twin search did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SearchReport {
    /// Built from what: "quotient" (a fixed marker) or "re-pairing" (a
    /// movable marker).
    pub from: &'static str,
    /// Classes of Q, and states per class (for the quotient).
    pub classes: usize,
    pub fibre: usize,
    /// Partial worlds built (the quotient), or candidates tried (re-pairing),
    /// and the bound on them.
    pub nodes: u64,
    pub bound: u64,
    /// Complete candidates met.
    pub candidates: u64,
    /// Candidates not isomorphic to W that a fixed marker cannot tell
    /// apart (quotient search), or that were checked (re-pairing).
    pub fixed_twins: u64,
    /// Whether a twin was found.
    pub found: bool,
    /// Whether every candidate was met (when no twin was found).
    pub complete: bool,
}

impl SearchReport {
    pub fn describe(&self) -> String {
        let end = if self.found {
            "a twin found"
        } else if self.complete {
            "complete, no twin"
        } else {
            "stopped at the bound"
        };
        if self.from == "re-pairing" {
            return format!(
                "twin search over re-pairings of parallel doors and self-loops: {} of {} \
                 candidate{} tried (bound {}), {end}",
                self.candidates,
                self.nodes,
                plural(self.nodes as usize),
                self.bound,
            );
        }
        format!(
            "twin search from the quotient: {} class{}, {} state{} per class; {} partial world{} \
             built (bound {}), {} complete candidate{}{}, {end}",
            self.classes,
            if self.classes == 1 { "" } else { "es" },
            self.fibre,
            plural(self.fibre),
            self.nodes,
            plural(self.nodes as usize),
            self.bound,
            self.candidates,
            plural(self.candidates as usize),
            if self.fixed_twins > 0 {
                format!(" ({} not isomorphic to W)", self.fixed_twins)
            } else {
                String::new()
            },
        )
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The answer for one world and one oracle.
#[derive(Clone, Debug)]
pub struct Answer {
    pub verdict: Verdict,
    pub reason: String,
    /// With "no": the twin, its start at room 0.
    pub twin: Option<World>,
    pub search: Option<SearchReport>,
    /// Proven: no world is a twin (so an "unknown" is only about robots
    /// knowing when to stop).
    pub twin_free: bool,
}

/// Limits, so that an absurd input ends with "unknown" and its reason.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Partial worlds the twin search may build.
    pub bound: u64,
    /// Crossings a built-in robot may take to show a "yes".
    pub max_crossings: u64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            bound: twin::BOUND,
            max_crossings: 50_000_000,
        }
    }
}

/// Decides whether a robot with `oracle` can map `world`. Errors are
/// inputs too large to refine.
pub fn decide(world: &World, oracle: Oracle, limits: Limits) -> Result<Answer, String> {
    let yes = |reason: String| Answer {
        verdict: Verdict::Yes,
        reason,
        twin: None,
        search: None,
        twin_free: true,
    };
    Ok(match oracle {
        Oracle::Nothing => no_oracle(world)?,
        Oracle::FixedEpsilon => yes(
            "the ε string points at a door, so the robot knows the door it comes back by: \
             Algorithm 1 (fixed-epsilon, III.A-1) maps every world"
                .into(),
        ),
        Oracle::MovableEpsilon => yes(
            "the ε string points at a door: Algorithm 2 (movable-epsilon, III.A-2) maps every \
             world"
                .into(),
        ),
        Oracle::Knots => yes(
            "a knot next to the entry door names room and door: knots-door (III.B-1, depth-first \
             search, at most 2m crossings) maps every world (knots-vertex, with plain knots only, \
             may stop on some multigraphs, MODEL.md §5)"
                .into(),
        ),
        Oracle::Circumference => yes(
            "a string no simple path exhausts: Algorithm 3 (circumference, III.B-2) maps every \
             world"
                .into(),
        ),
        Oracle::Bounded => yes(
            "a string of any l ≥ 1 edges: Algorithm 4 (bounded, III.B-3) maps every world, for \
             every l ≥ 1"
                .into(),
        ),
        Oracle::FixedMarker | Oracle::Marker => marker(world, oracle, limits)?,
    })
}

fn no_oracle(world: &World) -> Result<Answer, String> {
    let Some((v, p)) = cover::chord(world) else {
        return Ok(Answer {
            verdict: Verdict::Yes,
            reason: if world.m() == 0 {
                ONE_ROOM.into()
            } else {
                "W is a tree, its own universal cover, so every world indistinguishable from it \
                 is W; a depth-first search that takes every door as leading to a new room and \
                 comes back by door 0 ends, with the right map (on a world with a cycle it never \
                 ends, so it never returns a wrong map)"
                    .into()
            },
            twin: None,
            search: None,
            twin_free: true,
        });
    };
    let twin = cover::double_cover(world, (v, p)).map_err(|e| format!("the 2-fold cover: {e}"))?;
    // The covering map is the proof; refinement checks it again where that
    // is quick (both worlds together, 6m states).
    let checked = if 6 * world.m() <= CHECK_STATES {
        let r = Refinement::new(world, &twin).map_err(|e| e.to_string())?;
        let (s, t) = (
            r.state_at(0, world.start(), world.start_port()),
            r.state_at(1, twin.start(), twin.start_port()),
        );
        if !r.equivalent(s, t) {
            return Err("internal error: the 2-fold cover is told apart from W".into());
        }
        format!(
            " (partition refinement on both worlds: the starts share a class, of {} in all)",
            r.classes()
        )
    } else {
        String::new()
    };
    let far = world.end(v, p);
    Ok(Answer {
        verdict: Verdict::No,
        reason: format!(
            "W has a cycle (the edge from vertex {v} port {p} to vertex {} port {} closes one), so \
             its 2-fold cover is a twin: two copies of W with that edge crossed between them, {} \
             rooms against W's {}, every room keeping its rotation; forgetting the copy maps each \
             (room, entry door) state onto one of W's with the same degree, door by door, so \
             every walk meets the same degrees in both{checked}",
            far.vertex,
            far.port,
            twin.n(),
            world.n(),
        ),
        twin: Some(twin),
        search: None,
        twin_free: false,
    })
}

/// States up to which a 2-fold cover is also checked by refinement.
const CHECK_STATES: usize = 200_000;

/// Runs a built-in robot; `Ok(crossings)` when its map is right.
fn maps(world: &World, name: &str, max_crossings: u64) -> Result<u64, String> {
    let choice = Choice::new(name, None)?;
    let out = crate::run::run(
        &Arc::new(world.clone()),
        &choice,
        Some(max_crossings),
        &mut NullSink,
    );
    match (&out.halt, &out.check) {
        (None, Ok(())) => Ok(out.costs.total()),
        (Some(h), _) => Err(format!("{name} stops: {h}")),
        (None, Err(m)) => Err(format!("{name} returns a wrong map: {m}")),
    }
}

/// The "yes" when no twin exists: a built-in robot of the oracle that maps
/// W (for a movable marker, `fixed-marker` too: the marker can stay at the
/// start).
fn no_twin(world: &World, oracle: Oracle, why: String, limits: Limits) -> (Verdict, String) {
    let robots: &[&str] = if oracle == Oracle::Marker {
        &["marker", "fixed-marker"]
    } else {
        &["fixed-marker"]
    };
    let mut stops = Vec::new();
    for &name in robots {
        match maps(world, name, limits.max_crossings) {
            Ok(crossings) => {
                let also = if name == "fixed-marker" && oracle == Oracle::Marker {
                    " (a movable marker can be left at the start)"
                } else {
                    ""
                };
                let before = if stops.is_empty() {
                    String::new()
                } else {
                    format!(" ({})", stops.join("; "))
                };
                return (
                    Verdict::Yes,
                    format!(
                        "{why}; and {name} maps W in {crossings} crossings{also}, its map \
                         checked{before}"
                    ),
                );
            }
            Err(e) => stops.push(e),
        }
    }
    let tail = if stops.iter().any(|s| s.contains("--max-crossings")) {
        "; a larger --max-crossings may let it finish"
    } else {
        ", so whether a robot with this oracle can know when it has seen enough is not \
         settled here"
    };
    (
        Verdict::Unknown,
        format!("{why}; but {}{tail}", stops.join(", and ")),
    )
}

const ONE_ROOM: &str = "one room and no door: there is nothing more to map";

fn answer(verdict: Verdict, reason: String, search: Option<SearchReport>) -> Answer {
    Answer {
        verdict,
        reason,
        twin: None,
        search,
        twin_free: false,
    }
}

/// An answer after a proof that no twin exists.
fn twin_free(verdict: Verdict, reason: String, search: Option<SearchReport>) -> Answer {
    Answer {
        twin_free: true,
        ..answer(verdict, reason, search)
    }
}

fn marker(world: &World, oracle: Oracle, limits: Limits) -> Result<Answer, String> {
    let Some(q) = Quotient::of(world).map_err(|e| e.to_string())? else {
        return Ok(twin_free(Verdict::Yes, ONE_ROOM.into(), None));
    };
    let states = 2 * world.m();
    if q.minimal() {
        let why = format!(
            "the (room, entry door) automaton with the marker at the start is minimal (all {states} \
             states are told apart), so every world indistinguishable from W covers W, and a \
             cover with one marked room is W itself: no twin exists{}",
            if oracle == Oracle::Marker {
                " (a movable marker's twin would be a fixed marker's twin too: the marker can be \
                 put down at the start and left there)"
            } else {
                ""
            }
        );
        let (verdict, reason) = no_twin(world, oracle, why, limits);
        return Ok(twin_free(verdict, reason, None));
    }
    if oracle == Oracle::Marker {
        return movable(world, &q, limits);
    }
    let mut fixed_twins = 0u64;
    let mut accept = |_: &World| {
        fixed_twins += 1;
        true
    };
    let found = twin::search(&q, world, limits.bound, &mut accept);
    let mut report = SearchReport {
        from: "quotient",
        classes: q.classes(),
        fibre: q.fibre,
        nodes: 0,
        bound: limits.bound,
        candidates: 0,
        fixed_twins,
        found: false,
        complete: false,
    };
    match found {
        Search::TooLarge => Ok(answer(
            Verdict::Unknown,
            format!(
                "the automaton is not minimal ({} classes of {states} states), and W has more \
                 than {} edges, too many for the twin search",
                q.classes(),
                twin::MAX_EDGES
            ),
            None,
        )),
        Search::Found {
            twin,
            nodes,
            leaves,
        } => {
            (report.nodes, report.candidates, report.found) = (nodes, leaves, true);
            report.fixed_twins = 1;
            let reason = twin_reason(world, &twin, oracle, &q)?;
            Ok(Answer {
                verdict: Verdict::No,
                reason,
                twin: Some(twin),
                search: Some(report),
                twin_free: false,
            })
        }
        Search::Stopped { nodes, leaves } => {
            (report.nodes, report.candidates) = (nodes, leaves);
            Ok(answer(
                Verdict::Unknown,
                format!(
                    "the (room, entry door) automaton with the marker is not minimal ({} classes \
                     of {states} states), and the twin search stopped at its bound of {} partial \
                     worlds without finding a twin",
                    q.classes(),
                    limits.bound
                ),
                Some(report),
            ))
        }
        Search::Exhausted { nodes, leaves } => {
            (report.nodes, report.candidates, report.complete) = (nodes, leaves, true);
            let why = format!(
                "the (room, entry door) automaton with the marker is not minimal ({} classes of \
                 {states} states, {} per class), but every twin maps onto it with W's size, and \
                 the {} world{} that do{} built, each isomorphic to W: no twin exists",
                q.classes(),
                q.fibre,
                leaves,
                plural(leaves as usize),
                if leaves == 1 { " was" } else { " were all" },
            );
            let (verdict, reason) = no_twin(world, oracle, why, limits);
            Ok(twin_free(verdict, reason, Some(report)))
        }
    }
}

/// A movable marker on a world whose fixed-marker automaton is not
/// minimal: the twins are re-pairings ([`rejoin`]).
fn movable(world: &World, q: &Quotient, limits: Limits) -> Result<Answer, String> {
    let why_rooms = "a movable marker learns which walks end in the same room, so a world it \
                     cannot tell from W has W's rooms and, around each, W's neighbours in W's \
                     order";
    if !rejoin::has_choices(world) {
        let why = format!(
            "{why_rooms}; no two rooms of W share two corridors and no room has two self-loops, \
             so that fixes every door: no twin exists"
        );
        let (verdict, reason) = no_twin(world, Oracle::Marker, why, limits);
        return Ok(twin_free(verdict, reason, None));
    }
    let mut checked = 0u64;
    let mut undecided: Option<String> = None;
    let mut accept = |w: &World| {
        checked += 1;
        match pebble::alike(world, w) {
            Ok(alike) => alike,
            Err(e) => {
                undecided.get_or_insert(e.to_string());
                false
            }
        }
    };
    let found = rejoin::search(world, limits.bound, &mut accept);
    let mut report = SearchReport {
        from: "re-pairing",
        classes: q.classes(),
        fibre: q.fibre,
        nodes: rejoin::count(world),
        bound: limits.bound,
        candidates: 0,
        fixed_twins: checked,
        found: false,
        complete: false,
    };
    match found {
        rejoin::Rejoin::Found { twin, candidates } => {
            (report.candidates, report.found) = (candidates, true);
            let reason = twin_reason(world, &twin, Oracle::Marker, q)?;
            Ok(Answer {
                verdict: Verdict::No,
                reason,
                twin: Some(twin),
                search: Some(report),
                twin_free: false,
            })
        }
        rejoin::Rejoin::Stopped { candidates } => {
            report.candidates = candidates;
            Ok(answer(
                Verdict::Unknown,
                format!(
                    "{why_rooms}; W's parallel doors and self-loops can be re-paired in {} ways, \
                     more than the bound of {}, so the twin search was not run",
                    report.nodes, limits.bound
                ),
                Some(report),
            ))
        }
        rejoin::Rejoin::Exhausted { candidates } => {
            report.candidates = candidates;
            if let Some(e) = undecided {
                return Ok(answer(
                    Verdict::Unknown,
                    format!("the twin search could not check a candidate: {e}"),
                    Some(report),
                ));
            }
            report.complete = true;
            let why = format!(
                "{why_rooms}; only W's parallel doors and self-loops can be paired otherwise, \
                 and a movable marker tells each of the {} other pairing{} from W: no twin \
                 exists",
                candidates - 1,
                plural(candidates as usize - 1)
            );
            let (verdict, reason) = no_twin(world, Oracle::Marker, why, limits);
            Ok(twin_free(verdict, reason, Some(report)))
        }
    }
}

/// Why `twin` is a twin, each claim checked again here: refinement puts
/// the starts in one class (for a movable marker, over (room, entry door,
/// marker) states too), and `iso` says where they differ.
fn twin_reason(
    world: &World,
    twin: &World,
    oracle: Oracle,
    q: &Quotient,
) -> Result<String, String> {
    let marks = [
        Some(Mark::Vertex(world.start())),
        Some(Mark::Vertex(twin.start())),
    ];
    let r = Refinement::marked(world, twin, marks).map_err(|e| e.to_string())?;
    let (s, t) = (
        r.state_at(0, world.start(), world.start_port()),
        r.state_at(1, twin.start(), twin.start_port()),
    );
    if !r.equivalent(s, t) {
        return Err("internal error: a fixed marker tells the twin apart".into());
    }
    let mismatch = match isomorphic(twin, world) {
        Ok(()) => return Err("internal error: the twin is isomorphic to W".into()),
        Err(m) => m.between("twin", "world"),
    };
    if oracle == Oracle::Marker {
        if pebble::alike(world, twin) != Ok(true) {
            return Err("internal error: a movable marker tells the twin apart".into());
        }
        return Ok(format!(
            "a twin with W's rooms, degrees and neighbours, only the doors of rooms joined by \
             several corridors (or of a room's self-loops) paired otherwise: the marker marks a \
             room, not a door, and partition refinement on the (room, entry door, where the \
             marker is) states of both worlds, the pairs of states that the same walks, puts and \
             takes reach, puts the two starts in one class; and it is not W (as rooted embedded \
             graphs: {mismatch})"
        ));
    }
    Ok(format!(
        "a twin with W's {} room{} and {} edge{}: its (room, entry door) states map onto the {} \
         class{} of W's minimal automaton with the marker, {} per class as in W, keeping \
         degrees, the marker, turns and crossings, so every walk senses the same degrees and \
         marker in both (partition refinement on both worlds puts the starts in one class); and \
         it is not W (as rooted embedded graphs: {mismatch})",
        twin.n(),
        plural(twin.n()),
        twin.m(),
        plural(twin.m()),
        q.classes(),
        if q.classes() == 1 { "" } else { "es" },
        q.fibre,
    ))
}

/// The twin as a scenario file (RON, an explicit `Embedded` world).
pub fn twin_scenario(name: &str, oracle_name: &str, answer: &Answer) -> Option<String> {
    let twin = answer.twin.as_ref()?;
    let placeholder = crate::scenario::Spec {
        name: format!("twin of {name} for --oracle {oracle_name}"),
        description: Some(answer.reason.clone()),
        world: crate::scenario::WorldSpec::Cycle { n: 1 },
        start: 0,
        start_port: 0,
    };
    let scenario = crate::scenario::Scenario {
        spec: placeholder,
        world: Arc::new(twin.clone()),
        positions: None,
    };
    Some(crate::scenario::to_ron(&crate::scenario::embedded_spec(
        &scenario,
    )))
}
