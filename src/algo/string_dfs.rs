//! The depth-first string search shared by `circumference` (III.B-2,
//! Algorithm 3) and `bounded` (III.B-3, Algorithm 4): one piece of code, as
//! Algorithm 3 is Algorithm 4 with a string that never runs short.
//!
//! The string is tied at the tie vertex (v0 at first) and the robot holds the
//! free end; the string lies along a simple path from the tie vertex to the
//! robot, the depth-first stack. Each stack vertex above the bottom was
//! pushed as new from the one below, so it reaches its parent by its own
//! door 0, and its segment is the one its door 0 carries.
//!
//! One step, at the top vertex x (MODEL.md §5):
//! - x is at length l (as many segments laid as the string has) -> rewind one
//!   segment, although x may not be saturated (bounded only);
//! - x has an unexplored door: take the lowest, a, e = (x, a), and explore it,
//!   laying a segment, to v_u;
//! - x is saturated -> rewind one segment; at the tie vertex itself, untie,
//!   carry the string (laying nothing) to the candidate nearest the tie vertex
//!   (ties to the lowest map vertex) and tie it there (bounded only: with a
//!   long enough string every vertex with a door in U is on the stack).
//!
//! At v_u:
//! - string besides the new segment (another segment, or the tied end): v_u
//!   is on the stack. Drop the free end, cross e back to x, and walk down the
//!   stack until the vertex holding the free end, entered by door c: loop
//!   augmentation (x, a) ~ (that vertex, c). Unless U is now empty, pick the
//!   free end up and rewind along c to x.
//! - only the new segment, and candidates off the string (known vertices with
//!   a door in U, not on the stack; there are none with a long enough
//!   string): drop the free end, cross e back to x, tour the candidates,
//!   each the nearest from where the robot stands, looking for the free end.
//!   Found -> loop augmentation and, unless U is empty, rewind. Not found ->
//!   back to x and across e to v_u, pick the free end up, v_u is new.
//! - only the new segment and no candidate off the string: v_u is new at
//!   once (non-loop augmentation), push it.
//!
//! Intents: crossing e back and every step of the search or tour is
//! `validate`; the way back to v_u after a fruitless tour is `retrace`;
//! picking string up is `rewind`; carrying the untied string to its new tie
//! vertex is `travel`. Narration: `Visit{v}` announces each vertex the robot
//! heads for to look for the free end (in the search along the string, x
//! first, then each stack vertex down; in a tour, each candidate).
//!
//! "Long enough" for `bounded` to be `circumference` means at least the most
//! segments laid at once: the stack's depth plus, during a loop augmentation,
//! the segment along e (at most n in all).

use super::candidates::Candidates;
use super::legs::Legs;
use super::nav::wrap;
use super::search::Search;
use super::tree::Tree;
use super::{Map, Pose};
use crate::body::{Halt, Robot, Step};
use crate::event::{Event, Half, Intent};

/// Runs the search with a string of `length` segments, `None` for one that
/// never runs short (the circumference).
pub(super) fn run(robot: &mut Robot, length: Option<u32>) -> Result<Map, Halt> {
    run_with(robot, length, Rules::default())
}

/// What the robot of a variant beyond the paper does differently.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Rules {
    /// `circumference+`, `bounded+`: identify v_u from what it senses on
    /// arrival when S leaves one possibility, and tour only candidates of
    /// the sensed degree ([`super::string_dfs_plus`]).
    pub identify: bool,
    /// `bounded-unknown`: the robot is not told l; it learns it from the
    /// first refused `go` ([`super::bounded_unknown`]).
    pub untold: bool,
}

pub(super) fn run_with(robot: &mut Robot, length: Option<u32>, rules: Rules) -> Result<Map, Halt> {
    // Untold, the robot plans as if the string never ran short, until a
    // refusal tells it l; only its body knows the real length.
    let length = if rules.untold { None } else { length };
    robot.tie(None)?;
    let mut dfs = Dfs {
        map: Map::new(robot.degree()),
        pose: Pose::start(),
        stack: vec![0],
        on_stack: vec![true],
        off_string: 0,
        length,
        rules,
        search: Search::new(),
        legs: Legs::new(),
        back: Tree::new(),
        candidates: Candidates::new(),
    };
    while !dfs.map.u_is_empty() {
        dfs.step(robot)?;
    }
    robot.note(Event::Done)?;
    Ok(dfs.map)
}

struct Dfs {
    map: Map,
    pose: Pose,
    /// The stack, bottom the tie vertex: segment j lies from stack[j] to stack[j + 1].
    stack: Vec<usize>,
    on_stack: Vec<bool>,
    /// How many candidates are off the string (known, a door in U, not on the stack).
    off_string: usize,
    length: Option<u32>,
    rules: Rules,
    search: Search,
    /// The tour legs of the last tours. Told of every augmentation, so that
    /// it keeps them across the several that lie between two tours (told of
    /// none, it would only forget them, never answer wrongly).
    legs: Legs,
    /// The search for the way back to x after a fruitless tour, rooted
    /// where that way begins: most tours end at the same candidate as the
    /// last one, and S changed little near it since. Once rooted, told of
    /// every augmentation, as `legs` is.
    back: Tree,
    /// The candidates a tour has yet to visit (kept to reuse its buffer).
    candidates: Candidates,
}

impl Dfs {
    fn top(&self) -> usize {
        *self.stack.last().expect("the stack holds the tie vertex")
    }

    fn laid(&self) -> usize {
        self.stack.len() - 1
    }

    fn step(&mut self, robot: &mut Robot) -> Result<(), Halt> {
        let x = self.top();
        let room = self.length.is_none_or(|l| self.laid() < l as usize);
        let a = self.map.first_open(x);
        match a {
            Some(a) if room => self.explore(robot, Half::new(x, a)),
            _ if self.laid() > 0 => self.rewind(robot),
            _ => self.retie(robot),
        }
    }

    fn explore(&mut self, robot: &mut Robot, e: Half) -> Result<(), Halt> {
        self.map.take(e);
        robot.note(Event::Explore { e })?;
        if self.rules.untold {
            let door = self.pose.relative(&self.map, e.door as usize);
            if robot.try_go(door, Intent::Explore)? == Step::Refused {
                // The string is all laid: now the robot knows l, and the
                // next step rewinds as `bounded` would have.
                self.map.give_back(e);
                self.length = Some(self.laid() as u32);
                return Ok(());
            }
        } else {
            self.pose.explore(robot, &self.map, e.door as usize)?;
        }
        if other_string(robot) {
            match self
                .rules
                .identify
                .then(|| self.on_stack_by_sight(robot, e))
                .flatten()
            {
                Some(other) => self.recognised(robot, e, other),
                None => self.search_string(robot, e),
            }
        } else if self.off_string > 0 {
            self.tour(robot, e)
        } else {
            self.new_vertex(robot, e);
            robot.note(Event::NonLoop {
                degree: robot.degree() as u32,
            })
        }
    }

    /// Non-loop augmentation: v_u, where the robot stands entered by e, is new.
    fn new_vertex(&mut self, robot: &Robot, e: Half) {
        let v = self.map.add_vertex(e, robot.degree());
        self.augmented();
        self.stack.push(v);
        self.on_stack.push(true);
        self.pose = Pose { at: v, ref_door: 0 };
    }

    /// Tells the searches kept across augmentations of the one just made.
    fn augmented(&mut self) {
        self.legs.sync(&self.map);
        // Until a first way back, there is no search to keep (a long
        // enough string never tours).
        if self.back.rooted() {
            self.back.sync(&self.map);
        }
    }

    /// Crosses e back from v_u to x, the free end left at v_u.
    fn back_to_x(&mut self, robot: &mut Robot, e: Half) -> Result<(), Halt> {
        robot.go(0, Intent::Validate)?;
        self.pose = Pose {
            at: e.v as usize,
            ref_door: e.door as usize,
        };
        Ok(())
    }

    /// v_u holds string already, so it is on the stack: look for the free
    /// end down the stack from x.
    fn search_string(&mut self, robot: &mut Robot, e: Half) -> Result<(), Halt> {
        robot.drop_end()?;
        robot.note(Event::Visit { v: e.v })?;
        self.back_to_x(robot, e)?;
        let mut j = self.laid();
        loop {
            if let Some(c) = robot.free_end_here() {
                return self.found(robot, e, c);
            }
            if j == 0 {
                return Err(Halt::Misuse(
                    "the free end is not on the string's path".into(),
                ));
            }
            j -= 1;
            robot.note(Event::Visit {
                v: self.stack[j] as u32,
            })?;
            self.pose.cross(robot, &self.map, 0, Intent::Validate)?;
        }
    }

    /// v_u shows only the new segment, but vertices off the string still
    /// have doors in U: visit them, nearest first, looking for the free end.
    fn tour(&mut self, robot: &mut Robot, e: Half) -> Result<(), Halt> {
        let (map, on_stack) = (&self.map, &self.on_stack);
        let (identify, degree) = (self.rules.identify, robot.degree());
        let of = self.candidates.fill(map, |v| {
            !on_stack[v] && (!identify || map.degree(v) == degree)
        });
        if of == 0 {
            // No candidate of v_u's degree (`bounded+` only): v_u is new.
            self.new_vertex(robot, e);
            return robot.note(Event::NonLoop {
                degree: degree as u32,
            });
        }
        robot.drop_end()?;
        self.back_to_x(robot, e)?;
        // `of` candidates, so no last search of all S to learn that none
        // is left.
        for _ in 0..of {
            let candidates = &self.candidates;
            let (y, path) = self
                .legs
                .nearest(&mut self.search, &self.map, self.pose.at, |v| {
                    candidates.is_left(v)
                })
                .expect("a candidate is left");
            self.candidates.visited(y);
            robot.note(Event::Visit { v: y as u32 })?;
            self.pose.walk(robot, &self.map, path, Intent::Validate)?;
            if let Some(c) = robot.free_end_here() {
                return self.found(robot, e, c);
            }
        }
        let x = e.v as usize;
        let back = self.back.path(&self.map, self.pose.at, x);
        self.pose.walk(robot, &self.map, back, Intent::Retrace)?;
        robot.go(
            self.pose.relative(&self.map, e.door as usize),
            Intent::Retrace,
        )?;
        robot.pick_up()?;
        self.new_vertex(robot, e);
        robot.note(Event::NonLoop {
            degree: robot.degree() as u32,
        })
    }

    /// The free end is here, its last segment (along e) in by relative door
    /// `c`: loop augmentation, then back to x unless U is empty.
    fn found(&mut self, robot: &mut Robot, e: Half, c: Option<usize>) -> Result<(), Halt> {
        let Some(c) = c else {
            return Err(Halt::Misuse(
                "the free end lies with no segment laid".into(),
            ));
        };
        let y = self.pose.at;
        let other = Half::new(y, self.pose.absolute(&self.map, c));
        robot.note(Event::Loop { e, other })?;
        self.map.join(e, other);
        self.augmented();
        if !self.on_stack[y] && !self.map.has_open(y) {
            self.off_string -= 1;
        }
        if !self.map.u_is_empty() {
            robot.pick_up()?;
            robot.rewind()?;
            self.pose = Pose {
                at: e.v as usize,
                ref_door: e.door as usize,
            };
        }
        Ok(())
    }

    /// Picks up the top segment, back to x's parent by x's door 0.
    fn rewind(&mut self, robot: &mut Robot) -> Result<(), Halt> {
        robot.rewind()?;
        let x = self.stack.pop().expect("a segment is laid");
        self.on_stack[x] = false;
        if self.map.has_open(x) {
            self.off_string += 1;
        }
        let parent = self
            .map
            .target(Half::new(x, 0))
            .expect("door 0 is explored");
        self.pose = Pose {
            at: parent.v as usize,
            ref_door: parent.door as usize,
        };
        Ok(())
    }

    /// Nothing more to explore within reach of the tie: move the tie to the
    /// candidate nearest it, carrying the string without laying it.
    fn retie(&mut self, robot: &mut Robot) -> Result<(), Halt> {
        let t = self.top();
        let (map, on_stack) = (&self.map, &self.on_stack);
        let Some(c) = self
            .search
            .nearest(map, t, |v| !on_stack[v] && map.has_open(v))
        else {
            return Err(Halt::Misuse(
                "U is not empty but no vertex has a door in U".into(),
            ));
        };
        robot.untie()?;
        self.search
            .go_to(robot, &self.map, &mut self.pose, c, Intent::Travel)?;
        robot.tie(None)?;
        self.on_stack[t] = false;
        self.on_stack[c] = true;
        self.stack[0] = c;
        self.off_string -= 1;
        Ok(())
    }
}

impl Dfs {
    /// v_u shows string besides the new segment, so it is a stack vertex
    /// y entered by an open door c. Each (y, c) predicts the degree, the
    /// tied end (y the bottom) and the segments along every door: y's own
    /// segments on the stack, the new one along c, and along a too when e
    /// is a self-loop at y = x. The only (y, c) that fits what is sensed is
    /// v_u (the true one always fits); two or more fit -> `None`, search.
    fn on_stack_by_sight(&self, robot: &Robot, e: Half) -> Option<Half> {
        let (map, d) = (&self.map, robot.degree());
        let tied = robot.tied_here().is_some();
        let sensed: Vec<u32> = (0..d).map(|i| robot.segments(i)).collect();
        let mut fits = None;
        let mut predicted = vec![0u32; d];
        for (j, &y) in self.stack.iter().enumerate() {
            if map.degree(y) != d || tied != (j == 0) {
                continue;
            }
            for c in map.open_doors(y) {
                predicted.fill(0);
                if j > 0 {
                    predicted[0] += 1;
                }
                if let Some(&above) = self.stack.get(j + 1) {
                    let down = map
                        .target(Half::new(above, 0))
                        .expect("stack edges are explored");
                    predicted[down.door as usize] += 1;
                }
                if y == e.v as usize {
                    predicted[e.door as usize] += 1;
                }
                predicted[c] += 1;
                if (0..d).all(|i| sensed[i] == predicted[wrap(c + i, d)]) {
                    if fits.is_some() {
                        return None;
                    }
                    fits = Some(Half::new(y, c));
                }
            }
        }
        fits
    }

    /// v_u is `other` by sight: loop augmentation where the robot stands,
    /// holding the free end, then back to x unless U is empty.
    fn recognised(&mut self, robot: &mut Robot, e: Half, other: Half) -> Result<(), Halt> {
        robot.note(Event::Recognise { v: other.v })?;
        robot.note(Event::Loop { e, other })?;
        self.map.join(e, other);
        self.augmented();
        if !self.map.u_is_empty() {
            robot.rewind()?;
            self.pose = Pose {
                at: e.v as usize,
                ref_door: e.door as usize,
            };
        }
        Ok(())
    }
}

/// Whether v_u shows string besides the segment just laid along the entry
/// door: another segment, or the tied end.
fn other_string(robot: &Robot) -> bool {
    robot.tied_here().is_some()
        || robot.segments(0) > 1
        || (1..robot.degree()).any(|door| robot.segments(door) > 0)
}
