//! What an observer knows at one point of a run: the ground-truth body, the
//! robot's map S and U rebuilt from its narration, where each map vertex lies in
//! the world, and what the algorithm is doing right now.
//!
//! Applying an event checks that the world allows it, so a trace that
//! contradicts its own scenario is caught at the first bad event.

use crate::algo::Map;
use crate::body::{Body, StringLength};
use crate::event::{Case, Event, Half, Intent};
use crate::store::{Footprint, Shared, Storage, Table};
use crate::world::World;
use std::sync::Arc;

/// The hypothesis under test and how far its test path has got.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Hypothesis {
    pub k: u32,
    pub of: u32,
    pub h: Half,
    pub path: Vec<u32>,
    /// Steps of the path walked so far.
    pub progress: u32,
    pub outcome: Option<Verdict>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    Rejected { case: Case, after: u32 },
    Confirmed,
}

/// What the algorithm is doing, from its narration.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Activity {
    /// The edge e = (v_k, a) under exploration.
    pub e: Option<Half>,
    /// Where e's exploring crossing arrived: v_u and its port (ground truth).
    pub v_u: Option<(usize, usize)>,
    pub hypothesis: Option<Hypothesis>,
    /// The known vertex being visited in a search for the string.
    pub visiting: Option<u32>,
    pub hypotheses_tested: u64,
    pub augmentations: u64,
    pub done: bool,
    /// Narration set aside because it did not fit the map or the world (a
    /// robot program's, whose narration is advisory).
    pub ignored: u64,
}

/// A trace event the world or the robot's own map does not allow.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("event {index} ({event:?}): {message}")]
pub struct Contradiction {
    pub index: u64,
    /// Crossings made before the event.
    pub crossings: u64,
    pub event: Event,
    pub message: String,
}

/// Over [`Shared`] storage by default, so that the timeline's checkpoints
/// share what they have in common; a single pass (verify, `trace at`) runs
/// over [`crate::store::Plain`] vectors, which are faster to write.
#[derive(Clone, Debug)]
pub struct Observer<S: Storage = Shared> {
    body: Body<S>,
    map: Map<S>,
    /// Map vertex s lies at world vertex `image[s].0`, its door 0 being port
    /// `image[s].1` there.
    image: S::Table<(usize, usize)>,
    /// The inverse of `image`: the map vertex at each world vertex, if any
    /// (`u32::MAX`: none). A non-loop augmentation checks v_u against it in
    /// O(1); a scan of `image` made replay quadratic in n.
    in_s: S::Table<u32>,
    activity: Activity,
    /// Events applied so far.
    applied: u64,
    last: Option<Event>,
    /// Narration that does not fit is set aside rather than refused: a robot
    /// program's narration is advisory (docs/robots.md); only its physical
    /// events and its final map are checked.
    advisory: bool,
}

impl<S: Storage> Observer<S> {
    /// This observer, with narration advisory: a narration event that the
    /// map or the world contradicts is counted in `Activity::ignored` and
    /// changes nothing; a physical event is checked as ever.
    pub fn advisory(mut self) -> Observer<S> {
        self.advisory = true;
        self
    }

    /// The state at the start of a run of `choice`: a robot program's
    /// narration is advisory, a built-in's is checked.
    pub fn for_choice(world: Arc<World>, choice: &crate::algo::Choice) -> Observer<S> {
        let state = Observer::new(world, choice.string());
        if choice.is_robot() {
            state.advisory()
        } else {
            state
        }
    }

    pub fn new(world: Arc<World>, length: StringLength) -> Observer<S> {
        let start = (world.start(), world.start_port());
        let map = Map::new(world.degree(world.start()));
        let mut in_s = S::Table::filled(u32::MAX, world.n());
        in_s[start.0] = 0;
        Observer {
            body: Body::new(world, length),
            map,
            image: S::Table::filled(start, 1),
            in_s,
            activity: Activity::default(),
            applied: 0,
            last: None,
            advisory: false,
        }
    }

    pub fn body(&self) -> &Body<S> {
        &self.body
    }

    pub fn world(&self) -> &Arc<World> {
        self.body.world()
    }

    /// S and U as the robot knows them.
    pub fn map(&self) -> &Map<S> {
        &self.map
    }

    /// The world vertex and door-0 port of each map vertex.
    pub fn image(&self) -> &S::Table<(usize, usize)> {
        &self.image
    }

    /// The map vertex at world vertex `w`, if S has one there.
    pub fn map_vertex_at(&self, w: usize) -> Option<usize> {
        self.in_s
            .get(w)
            .filter(|&&s| s != u32::MAX)
            .map(|&s| s as usize)
    }

    /// The world port behind map door `door` of map vertex `v`.
    pub fn world_port(&self, v: usize, door: usize) -> (usize, usize) {
        let (w, p0) = self.image[v];
        (w, (p0 + door) % self.world().degree(w))
    }

    pub fn activity(&self) -> &Activity {
        &self.activity
    }

    /// How many events have been applied.
    pub fn applied(&self) -> u64 {
        self.applied
    }

    pub fn last_event(&self) -> Option<&Event> {
        self.last.as_ref()
    }

    /// S laid on the world: which world ports are explored edge ends (by
    /// [`World::port_index`]) and which world vertices are in S.
    pub fn explored_on_world(&self) -> (Vec<bool>, Vec<bool>) {
        let world = self.world();
        let mut explored = vec![false; 2 * world.m()];
        let mut known = vec![false; world.n()];
        for s in 0..self.map.n() {
            known[self.image[s].0] = true;
            for (i, d) in self.map.doors(s).enumerate() {
                if matches!(d, crate::algo::Door::To(_)) {
                    let (w, p) = self.world_port(s, i);
                    explored[world.port_index(w, p)] = true;
                }
            }
        }
        (explored, known)
    }

    /// What a clone of this state shares and what it has of its own: the
    /// timeline spaces its checkpoints by it, so that together they stay
    /// within a few bytes per event however long the string grows.
    pub fn footprint(&self) -> Footprint {
        self.body.string().footprint()
            + self.map.footprint()
            + self.image.footprint()
            + self.in_s.footprint()
    }

    pub fn apply(&mut self, event: &Event) -> Result<(), Contradiction> {
        let index = self.applied;
        let crossings = self.body.costs().total();
        // Every check in `step` comes before its change, so a refused
        // narration leaves the state as it was.
        match self.step(event) {
            Ok(()) => {}
            Err(_) if self.advisory && !event.is_physical() => {
                self.activity.ignored += 1;
                if matches!(event, Event::Test { .. }) {
                    // Counted as tested all the same: the summary counts Tests.
                    self.activity.hypotheses_tested += 1;
                }
            }
            Err(message) => {
                return Err(Contradiction {
                    index,
                    crossings,
                    event: event.clone(),
                    message,
                });
            }
        }
        self.applied += 1;
        self.last = Some(event.clone());
        Ok(())
    }

    fn step(&mut self, event: &Event) -> Result<(), String> {
        if self.activity.done {
            return Err("the run already said Done".into());
        }
        self.body.apply(event).map_err(|m| m.0)?;
        let act = &mut self.activity;
        match event {
            Event::Go { intent, .. } => {
                if *intent == Intent::Explore {
                    act.v_u = Some((self.body.at(), self.body.ref_port()));
                }
                if let Some(h) = act.hypothesis.as_mut().filter(|h| h.outcome.is_none())
                    && *intent == Intent::Validate
                {
                    h.progress += 1;
                }
            }
            Event::Explore { e } => {
                self.check_half(*e)?;
                if self.map.door(*e) != crate::algo::Door::Open {
                    return Err(format!("{e} is not in U"));
                }
                self.map.take(*e);
                let act = &mut self.activity;
                act.e = Some(*e);
                act.v_u = None;
                act.hypothesis = None;
                act.visiting = None;
            }
            Event::Test { k, of, h, path } => {
                self.check_half(*h)?;
                let act = &mut self.activity;
                act.hypotheses_tested += 1;
                act.hypothesis = Some(Hypothesis {
                    k: *k,
                    of: *of,
                    h: *h,
                    path: path.clone(),
                    progress: 0,
                    outcome: None,
                });
            }
            Event::Reject { case, after } => {
                let h = act
                    .hypothesis
                    .as_mut()
                    .ok_or("a rejection with no hypothesis under test")?;
                h.outcome = Some(Verdict::Rejected {
                    case: *case,
                    after: *after,
                });
            }
            Event::Confirm => {
                let h = act
                    .hypothesis
                    .as_mut()
                    .ok_or("a confirmation with no hypothesis under test")?;
                h.outcome = Some(Verdict::Confirmed);
            }
            Event::Visit { v } => {
                if *v as usize >= self.map.n() {
                    return Err(format!("v{v} is not in S"));
                }
                act.visiting = Some(*v);
            }
            // A refused exploring `go` (a robot not told its string's
            // length): e goes back to U.
            Event::Refused { .. } if act.v_u.is_none() && act.e.is_some() => {
                let e = act.e.take().expect("checked");
                self.map.give_back(e);
            }
            Event::Defer { e } => {
                if act.e != Some(*e) {
                    return Err(format!("defer {e}, but e is not under exploration"));
                }
                act.e = None;
                act.v_u = None;
                act.hypothesis = None;
                act.visiting = None;
                self.map.give_back(*e);
            }
            Event::NonLoop { degree } => self.non_loop(*degree as usize)?,
            Event::Loop { e, other } => self.loop_augmentation(*e, *other)?,
            Event::Recognise { v } if *v as usize >= self.map.n() => {
                return Err(format!("v{v} is not in S"));
            }
            Event::Done => {
                if !self.map.u_is_empty() {
                    return Err(format!(
                        "Done, but U still holds {} half-edges",
                        self.map.u_len()
                    ));
                }
                act.done = true;
                act.e = None;
            }
            _ => {}
        }
        Ok(())
    }

    fn check_half(&self, h: Half) -> Result<(), String> {
        if (h.v as usize) < self.map.n() && (h.door as usize) < self.map.degree(h.v as usize) {
            Ok(())
        } else {
            Err(format!("{h} is not a door of S"))
        }
    }

    fn explored(&self) -> Result<(Half, (usize, usize)), String> {
        let e = self
            .activity
            .e
            .ok_or("an augmentation with no edge under exploration")?;
        let v_u = self
            .activity
            .v_u
            .ok_or("an augmentation before e was crossed")?;
        Ok((e, v_u))
    }

    fn non_loop(&mut self, degree: usize) -> Result<(), String> {
        let (e, (w, p)) = self.explored()?;
        let actual = self.world().degree(w);
        if degree != actual {
            return Err(format!("v_u has degree {actual}, not {degree}"));
        }
        if let Some(s) = self.map_vertex_at(w) {
            return Err(format!(
                "v_u is already in S as v{s}: the map would be wrong"
            ));
        }
        self.map.add_vertex(e, degree);
        self.in_s[w] = self.image.len() as u32;
        self.image.push((w, p));
        self.finish_augmentation();
        Ok(())
    }

    fn loop_augmentation(&mut self, e: Half, other: Half) -> Result<(), String> {
        let (current, (w, p)) = self.explored()?;
        if e != current {
            return Err(format!(
                "loop augmentation of {e}, but the edge under exploration is {current}"
            ));
        }
        self.check_half(other)?;
        if self.map.door(other) != crate::algo::Door::Open {
            return Err(format!("{other} is not in U"));
        }
        if self.world_port(other.v as usize, other.door as usize) != (w, p) {
            return Err(format!(
                "e does not lead to {other} in the world: the map would be wrong"
            ));
        }
        self.map.join(e, other);
        self.finish_augmentation();
        Ok(())
    }

    fn finish_augmentation(&mut self) {
        let act = &mut self.activity;
        act.augmentations += 1;
        act.e = None;
        act.visiting = None;
    }
}
