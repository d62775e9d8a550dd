//! Running an algorithm on a world: the only place where a [`Robot`] is made.

mod live;

pub use live::{Live, spawn};

use crate::algo::{Choice, Map};
use crate::body::{Body, Halt, Robot, Sink};
use crate::event::Costs;
use crate::iso::{Mismatch, isomorphic};
use crate::world::World;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How a run ended.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub costs: Costs,
    /// Hypotheses tested (Test events).
    pub hypotheses: u64,
    /// The robot's map, when the algorithm finished.
    pub map: Option<Map>,
    /// Why it stopped early, if it did.
    pub halt: Option<Halt>,
    /// The map checked against the world: `Ok` means isomorphic.
    pub check: Result<(), WrongMap>,
    pub wall: Duration,
    pub n: usize,
    pub m: usize,
}

impl Outcome {
    pub fn correct(&self) -> bool {
        self.halt.is_none() && self.check.is_ok()
    }
}

/// How a finished map differs from the world, in words that say which
/// vertex numbers are the map's and which the world's.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WrongMap(pub Mismatch);

impl std::fmt::Display for WrongMap {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0.between("map", "world"))
    }
}

/// Runs `choice` on `world`, sending every event to `sink`, and checks the map.
pub fn run(
    world: &Arc<World>,
    choice: &Choice,
    max_crossings: Option<u64>,
    sink: &mut dyn Sink,
) -> Outcome {
    let started = Instant::now();
    let body = Body::new(Arc::clone(world), choice.string());
    let mut robot = Robot::new(body, sink, max_crossings);
    let result = match choice.program.map(|p| &p.runner) {
        None => (choice.algorithm.run)(&mut robot, choice.params),
        Some(Some(runner)) => runner.run(&mut robot, choice.params),
        Some(None) => Err(Halt::Misuse(
            "a recorded robot run has no program to run: give --robot CMD".into(),
        )),
    };
    let (body, hypotheses) = robot.finish();
    let costs = body.costs();
    let wall = started.elapsed();
    let (map, halt) = match result {
        Ok(map) => (Some(map), None),
        Err(halt) => (None, Some(halt)),
    };
    let check = match &map {
        Some(map) => isomorphic(map, world.as_ref()).map_err(WrongMap),
        None => Ok(()),
    };
    Outcome {
        costs,
        hypotheses,
        map,
        halt,
        check,
        wall,
        n: world.n(),
        m: world.m(),
    }
}
