//! `clew compare SCENARIO --algo A --algo B`: two live runs on one world,
//! side by side in the terminal, stepped together (see `clew::tui::compare`).

use super::step::need_terminal;
use super::{CliResult, Failure};
use clap::Args;
use clew::algo::{ALGORITHMS, Choice};
use clew::tui::compare::Compare;
use clew::tui::{App, Run};
use std::path::PathBuf;

/// Events each algorithm may run ahead of the viewer's intake.
const BUFFER: usize = 1 << 14;

#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The scenario file (RON, or the exchange JSON), e.g. scenarios/holes-10x10.ron.
    pub scenario: PathBuf,
    /// The two algorithms: --algo A --algo B (the same one twice is allowed,
    /// e.g. bounded with two lengths).
    #[arg(long, num_args = 1)]
    pub algo: Vec<String>,
    /// String lengths for the algorithms that take one (bounded, bounded+,
    /// bounded-unknown), in the order of those algorithms; a single
    /// --length serves both.
    #[arg(long)]
    pub length: Vec<u32>,
    /// Stop each run after this many crossings.
    #[arg(long)]
    pub max_crossings: Option<u64>,
    /// Run one algorithm (a single --algo) on SCENARIO and, beside it, on
    /// this second world, such as a twin written by `clew mappable
    /// --twin-out`: where the robot cannot tell them apart, both sides take
    /// the same actions and sense the same things, step by step.
    #[arg(long, value_name = "WORLD.ron")]
    pub beside: Option<PathBuf>,
    #[command(flatten)]
    pub save: super::step::SaveArgs,
    /// With --robot CMD, one --algo runs beside the robot.
    #[command(flatten)]
    pub robot: super::robot::RobotArgs,
}

/// The two choices, lengths handed out to the algorithms that take one.
pub fn choices(algos: &[String], lengths: &[u32]) -> Result<[Choice; 2], String> {
    let [a, b] = algos else {
        return Err(format!(
            "clew compare needs exactly two algorithms (--algo A --algo B), got {}",
            algos.len()
        ));
    };
    let takes = |name: &str| ALGORITHMS.iter().any(|x| x.name == name && x.takes_length);
    let takers = [a, b].iter().filter(|n| takes(n)).count();
    let mut given = lengths.iter().copied();
    let shared = (lengths.len() == 1).then(|| lengths[0]);
    if lengths.len() > takers.max(1) {
        return Err(format!(
            "{} --length values for {takers} algorithm(s) that take one; give one per such --algo",
            lengths.len()
        ));
    }
    let mut pick = |name: &str| {
        if takes(name) {
            shared.or_else(|| given.next())
        } else if takers == 0 {
            // Let Choice::new say that this algorithm takes no length.
            lengths.first().copied()
        } else {
            None
        }
    };
    let la = pick(a);
    let lb = pick(b);
    Ok([Choice::new(a, la)?, Choice::new(b, lb)?])
}

pub fn run(args: CompareArgs) -> CliResult {
    if args.beside.is_some() && args.robot.robot.is_some() {
        return Err(Failure::input(
            "--beside runs one built-in algorithm on two worlds; it takes no --robot",
        ));
    }
    let robot = if args.robot.robot.is_some() {
        let [algo] = args.algo.as_slice() else {
            return Err(Failure::input(format!(
                "clew compare with --robot needs exactly one --algo to run beside it, got {}",
                args.algo.len()
            )));
        };
        // --length goes to the robot's oracle if it takes one, else to the algorithm.
        let takes = |name: &str| ALGORITHMS.iter().any(|x| x.name == name && x.takes_length);
        let oracle = args.robot.oracle.as_deref().unwrap_or("none");
        let (lr, la) = match args.length.as_slice() {
            [] => (None, None),
            [l] if takes(oracle) && takes(algo) => (Some(*l), Some(*l)),
            [l] if takes(oracle) => (Some(*l), None),
            [l] => (None, Some(*l)),
            [a, b] => (Some(*b), Some(*a)),
            more => {
                return Err(Failure::input(format!(
                    "{} --length values for one algorithm and one robot; give at most two",
                    more.len()
                )));
            }
        };
        let (cr, remote) = args
            .robot
            .choice(lr, clew::remote::Stderr::Null, false)?
            .expect("--robot given");
        let ca = Choice::new(algo, la).map_err(Failure::input)?;
        Some((ca, cr, remote))
    } else {
        None
    };
    let (ca, cb, remote) = match (robot, &args.beside) {
        (Some((ca, cr, remote)), _) => (ca, cr, Some(remote)),
        (None, None) => {
            let [ca, cb] = choices(&args.algo, &args.length).map_err(Failure::input)?;
            (ca, cb, None)
        }
        (None, Some(_)) => {
            let [name] = args.algo.as_slice() else {
                return Err(Failure::input(format!(
                    "with --beside, give one algorithm (--algo A), it runs on both worlds; got {}",
                    args.algo.len()
                )));
            };
            let length = match args.length.as_slice() {
                [] => None,
                [l] => Some(*l),
                _ => return Err(Failure::input("with --beside, give at most one --length")),
            };
            let c = Choice::new(name, length).map_err(Failure::input)?;
            (c, c, None)
        }
    };
    need_terminal("clew compare")?;
    let scenario = clew::scenario::load(&args.scenario).map_err(Failure::input)?;
    if let Some(r) = &remote {
        r.fit_to(scenario.world.n(), scenario.world.m());
    }
    let other = match &args.beside {
        Some(path) => clew::scenario::load(path).map_err(Failure::input)?,
        None => scenario.clone(),
    };
    let side = |choice: Choice, scenario: &clew::scenario::Scenario| {
        let live = clew::run::spawn(
            std::sync::Arc::clone(&scenario.world),
            choice,
            args.max_crossings,
            BUFFER,
        );
        let mut app = App::live(
            Run {
                scenario: scenario.clone(),
                choice,
                max_crossings: args.max_crossings,
            },
            live,
        );
        args.save.apply(&mut app);
        app
    };
    let mut compare = Compare::new(side(ca, &scenario), side(cb, &other));
    let result = clew::tui::run_in_terminal(&mut compare)
        .map_err(|e| super::step::stepper_failed("clew compare", &e));
    if let Some(remote) = remote {
        args.robot.write_log(&remote, false)?;
    }
    result
}
