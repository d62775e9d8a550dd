//! Moving within S: the robot knows which map vertex it stands on and which
//! map door its relative door 0 is, and turns map doors into relative doors.

use super::map::{Door, Map};
use super::search::Search;
use crate::body::{Halt, Robot};
use crate::event::{Event, Half, Intent};

/// `x mod d`, without a division for the usual x < 2d: every crossing turns
/// a door into a relative one, and a division costs more than the rest of
/// the turn.
pub(super) fn wrap(x: usize, d: usize) -> usize {
    if x < d {
        x
    } else if x - d < d {
        x - d
    } else {
        x % d
    }
}

/// Where the robot is in its own map: at map vertex `at`, whose map door
/// `ref_door` is the robot's relative door 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pose {
    pub at: usize,
    pub ref_door: usize,
}

impl Pose {
    /// At v0, with the start reference as door 0 (MODEL.md §4).
    pub fn start() -> Pose {
        Pose { at: 0, ref_door: 0 }
    }

    /// The relative door of map door `door` here.
    pub fn relative(&self, map: &Map, door: usize) -> usize {
        self.relative_of(door, map.degree(self.at))
    }

    /// [`Pose::relative`], this vertex having `d` doors.
    fn relative_of(&self, door: usize, d: usize) -> usize {
        wrap(door + d - self.ref_door, d)
    }

    /// The map door of relative door `door` here.
    pub fn absolute(&self, map: &Map, door: usize) -> usize {
        wrap(door + self.ref_door, map.degree(self.at))
    }

    /// Cross map door `door`, which must be explored.
    // Always inlined, like `Robot::go` under it: the map-walking robots
    // cross through here, and as a call its Result<(), Halt> came back
    // through memory (callgrind on a 20x20 lattice: bounded+ -5.5 %,
    // fixed-epsilon+ -6 % instructions with both).
    #[inline(always)]
    pub fn cross(
        &mut self,
        robot: &mut Robot,
        map: &Map,
        door: usize,
        intent: Intent,
    ) -> Result<(), Halt> {
        // One slice of this vertex's doors serves the lookup and the turn.
        let doors = map.doors_of(self.at);
        let Some(&Door::To(to)) = doors.get(door) else {
            let h = Half::new(self.at, door);
            return Err(Halt::Misuse(format!("cross: {h} is not explored")));
        };
        robot.go(self.relative_of(door, doors.len()), intent)?;
        *self = Pose {
            at: to.v as usize,
            ref_door: to.door as usize,
        };
        Ok(())
    }

    /// Walk a list of crossings, each starting where the last one ended.
    pub fn walk(
        &mut self,
        robot: &mut Robot,
        map: &Map,
        path: &[Half],
        intent: Intent,
    ) -> Result<(), Halt> {
        for h in path {
            debug_assert_eq!(h.v as usize, self.at, "walk: path does not start here");
            self.cross(robot, map, h.door as usize, intent)?;
        }
        Ok(())
    }

    /// Cross map door `door` of the current vertex into the unknown (e is
    /// not yet in S). The robot arrives with its reference at the entry door.
    #[inline]
    pub fn explore(&mut self, robot: &mut Robot, map: &Map, door: usize) -> Result<(), Halt> {
        robot.go(self.relative(map, door), Intent::Explore)
    }
}

/// How an exploration of e ended.
pub(super) enum Arrival {
    /// S and U are updated; the robot stands here.
    Known(Pose),
    /// The robot cannot tell yet where e leads: it has said `Defer`, come
    /// back to v_k (standing here), and e goes back to U.
    Deferred(Pose),
}

impl From<Pose> for Arrival {
    fn from(pose: Pose) -> Arrival {
        Arrival::Known(pose)
    }
}

/// GREEDY, the strategy of the ε algorithms, `knots-greedy` and
/// `knots-vertex` (MODEL.md §5): take the closest e = (v_k, a) from U, travel to v_k,
/// explore a; `arrive` then says where the robot is (updating S and U) and
/// returns its pose there. The robot stays where it arrives.
///
/// `arrive` may also defer e (the pebble robots): e is then passed over
/// (the closest edge not deferred is taken) until the next augmentation,
/// which may tell more; once every edge of U is deferred with S unchanged,
/// nothing more can be learnt and the run stops with `Halt::Cannot`.
pub(super) fn greedy<A: Into<Arrival>>(
    robot: &mut Robot,
    map: Map,
    mut arrive: impl FnMut(&mut Robot, &mut Map, Half) -> Result<A, Halt>,
) -> Result<Map, Halt> {
    greedy_with(robot, map, &mut BySearch, |robot, map, _, e| {
        arrive(robot, map, e)
    })
}

/// How GREEDY finds the closest edge of U and travels to it. A robot that
/// keeps a search of its own (the ε robots' tree rooted at v0, where they
/// stand after every loop) answers from it, with the answers of
/// [`Search`], which [`BySearch`] gives.
pub(super) trait Plan {
    /// The closest e in U from `from`, passing over `skip`.
    fn closest(
        &mut self,
        search: &mut Search,
        map: &Map,
        from: usize,
        skip: &[Half],
    ) -> Option<Half>;

    /// Travels along the shortest S-path to map vertex `to`.
    fn go_to(
        &mut self,
        search: &mut Search,
        robot: &mut Robot,
        map: &Map,
        pose: &mut Pose,
        to: usize,
    ) -> Result<(), Halt> {
        search.go_to(robot, map, pose, to, Intent::Travel)
    }
}

/// GREEDY's plans by GREEDY's own search.
pub(super) struct BySearch;

impl Plan for BySearch {
    fn closest(
        &mut self,
        search: &mut Search,
        map: &Map,
        from: usize,
        skip: &[Half],
    ) -> Option<Half> {
        search.closest_open_but(map, from, skip)
    }
}

/// [`greedy`], planned by `plan`, which `arrive` is handed too: the plan
/// of the ε robots is the tree their test paths run along.
pub(super) fn greedy_with<P: Plan, A: Into<Arrival>>(
    robot: &mut Robot,
    map: Map,
    plan: &mut P,
    mut arrive: impl FnMut(&mut Robot, &mut Map, &mut P, Half) -> Result<A, Halt>,
) -> Result<Map, Halt> {
    let arrive = |robot: &mut Robot, map: &mut Map, plan: &mut P, e, _| arrive(robot, map, plan, e);
    match explore_from(robot, map, Pose::start(), 0, plan, arrive)? {
        Explored::Done(map) => Ok(map),
        Explored::Stuck { map, .. } => Err(stuck(&map)),
    }
}

/// How GREEDY ended.
pub(super) enum Explored {
    /// U is empty: the map.
    Done(Map),
    /// Every edge of U was deferred with S unchanged (in the thorough pass
    /// too, for a robot that has one): S so far and where the robot stands.
    Stuck { map: Map, pose: Pose },
}

/// The words of a stop where nothing more can be learnt.
pub(super) fn stuck(map: &Map) -> Halt {
    Halt::Cannot(format!(
        "every door left in U ({}) was put back: from what the robot can sense, it cannot tell where any of them leads",
        map.u_len()
    ))
}

/// [`greedy`] with one more level of effort (`arrive` gets the level, 0
/// or 1, as in [`greedy_thorough_from`]), handing back S and the pose
/// where it would stop with `Halt::Cannot`, so that the robot can try
/// another way.
pub(super) fn greedy_or_stuck<A: Into<Arrival>>(
    robot: &mut Robot,
    map: Map,
    arrive: impl FnMut(&mut Robot, &mut Map, Half, u8) -> Result<A, Halt>,
) -> Result<Explored, Halt> {
    explore_by_search(robot, map, Pose::start(), 1, arrive)
}

/// GREEDY for a robot that can try harder, going on from S and a pose the
/// robot knows: once every edge of U is deferred with S unchanged, each is
/// tried again with more effort (`arrive` gets the level: 0, then 1, then
/// [`DEEPEST`]; the robot may spend more to tell); only if every one is
/// deferred at the last level does the run stop with `Halt::Cannot`. The
/// level falls back to 0 at the next augmentation.
pub(super) fn greedy_thorough_from<A: Into<Arrival>>(
    robot: &mut Robot,
    map: Map,
    pose: Pose,
    arrive: impl FnMut(&mut Robot, &mut Map, Half, u8) -> Result<A, Halt>,
) -> Result<Map, Halt> {
    match explore_by_search(robot, map, pose, DEEPEST, arrive)? {
        Explored::Done(map) => Ok(map),
        Explored::Stuck { map, .. } => Err(stuck(&map)),
    }
}

/// The last level of effort of [`greedy_thorough_from`].
pub(super) const DEEPEST: u8 = 2;

/// [`explore_from`] planned by GREEDY's own search, which `arrive` has no
/// use for.
fn explore_by_search<A: Into<Arrival>>(
    robot: &mut Robot,
    map: Map,
    pose: Pose,
    deepest: u8,
    mut arrive: impl FnMut(&mut Robot, &mut Map, Half, u8) -> Result<A, Halt>,
) -> Result<Explored, Halt> {
    let arrive =
        |robot: &mut Robot, map: &mut Map, _: &mut BySearch, e, level| arrive(robot, map, e, level);
    explore_from(robot, map, pose, deepest, &mut BySearch, arrive)
}

/// The loop of GREEDY; levels of effort above 0, up to `deepest`, only
/// for a robot that can do more when asked to.
fn explore_from<P: Plan, A: Into<Arrival>>(
    robot: &mut Robot,
    mut map: Map,
    mut pose: Pose,
    deepest: u8,
    plan: &mut P,
    mut arrive: impl FnMut(&mut Robot, &mut Map, &mut P, Half, u8) -> Result<A, Halt>,
) -> Result<Explored, Halt> {
    let mut search = Search::new();
    let (mut deferred, mut thorough) = (Vec::new(), 0u8);
    // U empty ends the run before a last search of all S finds nothing.
    while !map.u_is_empty() {
        let Some(e) = plan.closest(&mut search, &map, pose.at, &deferred) else {
            if thorough >= deepest {
                return Ok(Explored::Stuck { map, pose });
            }
            thorough += 1;
            deferred.clear();
            continue;
        };
        map.take(e);
        robot.note(Event::Explore { e })?;
        plan.go_to(&mut search, robot, &map, &mut pose, e.v as usize)?;
        pose.explore(robot, &map, e.door as usize)?;
        match arrive(robot, &mut map, plan, e, thorough)?.into() {
            Arrival::Known(p) => {
                pose = p;
                deferred.clear();
                thorough = 0;
            }
            Arrival::Deferred(p) => {
                pose = p;
                map.give_back(e);
                deferred.push(e);
            }
        }
    }
    robot.note(Event::Done)?;
    Ok(Explored::Done(map))
}
