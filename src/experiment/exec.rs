//! Running many (world, algorithm) jobs in parallel, each checked correct.

use super::record::{Row, lattice_name, lattice_spec};
use super::shard::{Rows, key};
use super::{Config, Error, OnProgress, Progress};
use crate::algo::Choice;
use crate::body::{Halt, Listens, Sink, StringLength};
use crate::event::Event;
use crate::world::World;
use rayon::prelude::*;
use std::sync::Arc;

/// A lattice to build: rows × cols with `holes` deleted under `seed`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lattice {
    pub rows: usize,
    pub cols: usize,
    pub holes: f64,
    pub seed: u64,
}

impl Lattice {
    pub fn square(k: usize, holes: f64, seed: u64) -> Lattice {
        Lattice {
            rows: k,
            cols: k,
            holes,
            seed: if holes > 0.0 { seed } else { 0 },
        }
    }

    pub fn build(&self) -> Result<Arc<World>, Error> {
        lattice_spec(self.rows, self.cols, self.holes, self.seed)
            .build()
            .map(|s| s.world)
            .map_err(|e| Error::Build {
                scenario: lattice_name(self.rows, self.cols, self.holes),
                seed: self.seed,
                message: e.to_string(),
            })
    }
}

/// One run to make: which world (an index into the built worlds) and which
/// algorithm, under the name it is recorded as.
#[derive(Clone, Debug)]
pub struct Job {
    pub world: usize,
    pub algorithm: &'static str,
    /// The string length asked for.
    pub length: Option<u32>,
    pub choice: Choice,
    /// A `Halt::Cannot` stop is recorded (as an incorrect row) instead of
    /// failing the batch: a pebble baseline may be unable to finish.
    pub may_stop: bool,
}

/// Looks an algorithm up by name, for experiment `experiment`.
pub fn choose(
    experiment: &'static str,
    name: &'static str,
    length: Option<u32>,
) -> Result<Choice, Error> {
    Choice::new(name, length).map_err(|why| Error::Missing {
        algorithm: name.to_string(),
        experiment,
        why,
    })
}

/// Follows the string's events to find the most segments out at once.
#[derive(Default)]
struct Laid {
    tied: bool,
    held: bool,
    now: u64,
    max: u64,
}

impl Sink for Laid {
    fn event(&mut self, event: &Event) -> Result<(), Halt> {
        match event {
            Event::Tie { .. } => {
                self.tied = true;
                self.held = true;
            }
            Event::Untie => self.tied = false,
            Event::Drop => self.held = false,
            Event::PickUp => self.held = true,
            Event::Go { .. } if self.tied && self.held => {
                self.now += 1;
                self.max = self.max.max(self.now);
            }
            Event::Rewind { .. } => self.now = self.now.saturating_sub(1),
            _ => {}
        }
        Ok(())
    }

    fn listens(&self) -> Listens {
        Listens::Actions
    }
}

/// Runs every job (in parallel on the current rayon pool), in job order.
/// Any wrong map, early stop or exhausted budget fails the whole batch,
/// naming the first such run in job order.
pub fn execute(
    worlds: &[(Lattice, Arc<World>)],
    jobs: &[Job],
    cfg: &Config,
    progress: OnProgress,
) -> Result<Vec<Row>, Error> {
    execute_where(worlds, jobs, cfg, progress, false)
}

/// [`execute`] for the runs that decide the shape of a sweep (Figure 5's
/// string lengths): every shard makes them all, so that every shard builds
/// the same sweep.
pub fn execute_everywhere(
    worlds: &[(Lattice, Arc<World>)],
    jobs: &[Job],
    cfg: &Config,
    progress: OnProgress,
) -> Result<Vec<Row>, Error> {
    execute_where(worlds, jobs, cfg, progress, true)
}

fn execute_where(
    worlds: &[(Lattice, Arc<World>)],
    jobs: &[Job],
    cfg: &Config,
    progress: OnProgress,
    everywhere: bool,
) -> Result<Vec<Row>, Error> {
    let results: Vec<Result<Row, Error>> = jobs
        .par_iter()
        .map(|job| {
            let world = &worlds[job.world];
            let r = match &cfg.rows {
                Rows::Run => run_one(world, job, cfg),
                Rows::Shard { shard, kept } => {
                    let stand_in = placeholder(world, job);
                    let k = key(&stand_in);
                    if everywhere || shard.owns(&k) {
                        let r = run_one(world, job, cfg);
                        if let Ok(row) = &r {
                            kept.lock()
                                .unwrap_or_else(|e| e.into_inner())
                                .insert(k, row.clone());
                        }
                        r
                    } else {
                        Ok(stand_in)
                    }
                }
                Rows::Merged(rows) => {
                    let k = key(&placeholder(world, job));
                    rows.get(&k).cloned().ok_or_else(|| {
                        Error::Config(format!(
                            "the shards hold no run {k}: were they made with other options?"
                        ))
                    })
                }
            };
            progress(Progress::Run);
            r
        })
        .collect();
    results.into_iter().collect()
}

/// The row of a job a shard does not make: its identity and world size,
/// and one crossing, so that the summaries a sharded run still computes
/// (and never writes: only its shard file is) meet no empty series or
/// log of zero.
fn placeholder(world: &(Lattice, Arc<World>), job: &Job) -> Row {
    let (lat, w) = world;
    Row {
        scenario: lattice_name(lat.rows, lat.cols, lat.holes),
        rows: lat.rows,
        cols: lat.cols,
        holes: lat.holes,
        seed: lat.seed,
        algorithm: job.algorithm.to_string(),
        length: job.length,
        n: w.n(),
        m: w.m(),
        costs: crate::event::Costs {
            explore: 1,
            ..Default::default()
        },
        max_laid: 0,
        correct: true,
    }
}

fn run_one(world: &(Lattice, Arc<World>), job: &Job, cfg: &Config) -> Result<Row, Error> {
    let (lat, w) = world;
    let mut laid = Laid::default();
    let epsilon = job.choice.string() == StringLength::Epsilon;
    let out = crate::run::run(w, &job.choice, Some(cfg.max_crossings), &mut laid);
    let row = Row {
        scenario: lattice_name(lat.rows, lat.cols, lat.holes),
        rows: lat.rows,
        cols: lat.cols,
        holes: lat.holes,
        seed: lat.seed,
        algorithm: job.algorithm.to_string(),
        length: job.length,
        n: out.n,
        m: out.m,
        costs: out.costs,
        max_laid: if epsilon { 0 } else { laid.max },
        correct: out.correct(),
    };
    if row.correct || (job.may_stop && matches!(out.halt, Some(Halt::Cannot(_)))) {
        return Ok(row);
    }
    let why = match (&out.halt, &out.check) {
        (Some(Halt::MaxCrossings(max)), _) => format!(
            "stopped at the safety budget of {max} crossings per run; lower the sizes \
             (or --fixed-max-k for fixed-epsilon)"
        ),
        (Some(h), _) => format!("stopped early: {h}"),
        (None, Err(m)) => format!("the map is wrong: {m}"),
        (None, Ok(())) => "not correct".to_string(),
    };
    Err(Error::Wrong {
        scenario: row.scenario,
        seed: row.seed,
        algorithm: job.choice.label(),
        why,
    })
}

/// Builds the worlds (in parallel), in order.
pub fn build_all(lattices: &[Lattice]) -> Result<Vec<(Lattice, Arc<World>)>, Error> {
    lattices
        .par_iter()
        .map(|l| l.build().map(|w| (*l, w)))
        .collect::<Vec<_>>()
        .into_iter()
        .collect()
}
