//! `clew mappable SCENARIO --oracle NAME`: can any robot with this oracle
//! map the world? yes, no (with a twin), or unknown.

use super::{CliResult, Failure};
use clap::Args;
use clew::mappable::{self, Limits, Verdict};
use std::path::PathBuf;

/// The long help (set on the subcommand in `cli/mod.rs`).
pub const LONG_ABOUT: &str = "Decides whether any robot with the oracle NAME could map the world. \
NAME is a built-in algorithm's name, standing for the oracle it carries (`fixed-marker`: one marker \
put down at the start; `marker`: one movable marker; `fixed-epsilon`: the ε string tied once; ...), \
or `none`.\n\n\
The answer is one of three. \"no\": a twin exists, a world that no walk tells from this one but \
that is not isomorphic to it, so whatever map a robot returns is wrong for one of them; \
--twin-out writes it as a scenario. \"yes\": with the reason a robot finishes with a correct map \
(an algorithm that maps every world; for a marker, no twin exists and a built-in robot maps this \
world). \"unknown\": the twin search reached its bound (--bound, counted in partial worlds), or no \
twin exists but no built-in robot of the oracle finishes.\n\n\
For none, every world with a cycle has a 2-fold cover as its twin, and a tree is mappable. For a \
fixed marker, twins are built from the minimal (room, entry door) automaton: every twin maps onto \
it and has the world's size, so a search that runs to its end is complete. For a movable marker, a \
twin has the world's rooms and, around each, its neighbours in order, so only the doors of parallel \
corridors and of several self-loops can be paired otherwise; each such re-pairing is checked by \
refinement on (room, entry door, marker) states. The exit code is 0 whatever the verdict, 2 for \
bad input.";

#[derive(Args, Debug)]
pub struct MappableArgs {
    /// The world: a scenario file, cycle:N or lattice:RxC.
    scenario: String,
    /// The oracle: a built-in algorithm's name (the oracle it carries) or `none`.
    #[arg(long, value_name = "NAME")]
    oracle: String,
    /// Print JSON: verdict, reason, twin (as scenario text) and the search.
    #[arg(long)]
    json: bool,
    /// Write the twin (when the verdict is "no") as a scenario file.
    #[arg(long, value_name = "FILE.ron")]
    twin_out: Option<PathBuf>,
    /// Overwrite --twin-out if it exists.
    #[arg(long)]
    force: bool,
    /// Partial worlds the twin search may build.
    #[arg(long, value_name = "N", default_value_t = mappable::twin::BOUND)]
    bound: u64,
    /// Crossings a built-in robot may take to back a "yes" (a marker).
    #[arg(long, value_name = "N", default_value_t = Limits::default().max_crossings)]
    max_crossings: u64,
}

#[derive(serde::Serialize)]
struct Report<'a> {
    world: &'a str,
    n: usize,
    m: usize,
    oracle: &'a str,
    verdict: &'a str,
    reason: &'a str,
    /// Proven that no twin exists.
    twin_free: bool,
    twin: Option<Twin>,
    search: Option<Search>,
}

#[derive(serde::Serialize)]
struct Twin {
    n: usize,
    m: usize,
    scenario: String,
}

#[derive(serde::Serialize)]
struct Search {
    from: &'static str,
    classes: usize,
    fibre: usize,
    nodes: u64,
    bound: u64,
    candidates: u64,
    found: bool,
    complete: bool,
}

pub fn run(args: MappableArgs) -> CliResult {
    let kind =
        mappable::oracle(&args.oracle).map_err(|e| Failure::input(format!("--oracle: {e}")))?;
    if let Some(out) = &args.twin_out {
        clew::fsio::check_writable(out, args.force)
            .map_err(|e| Failure::input(format!("--twin-out {e}")))?;
    }
    let (name, world) = super::distinguish::load(&args.scenario)?;
    let limits = Limits {
        bound: args.bound,
        max_crossings: args.max_crossings,
    };
    let answer = mappable::decide(&world, kind, limits).map_err(Failure::input)?;
    let scenario = mappable::twin_scenario(&name, &args.oracle, &answer);
    if let (Some(out), Some(text)) = (&args.twin_out, &scenario) {
        clew::fsio::write_atomic(out, text.as_bytes(), args.force).map_err(Failure::write)?;
        eprintln!("clew: wrote the twin to {}", clew::text::path(out));
    } else if let Some(out) = &args.twin_out {
        eprintln!(
            "clew: no twin (the verdict is {}): {} left untouched",
            answer.verdict.word(),
            clew::text::path(out)
        );
    }
    if args.json {
        let report = Report {
            world: &name,
            n: world.n(),
            m: world.m(),
            oracle: &args.oracle,
            verdict: answer.verdict.word(),
            reason: &answer.reason,
            twin_free: answer.twin_free,
            twin: answer
                .twin
                .as_ref()
                .zip(scenario)
                .map(|(t, scenario)| Twin {
                    n: t.n(),
                    m: t.m(),
                    scenario,
                }),
            search: answer.search.as_ref().map(|s| Search {
                from: s.from,
                classes: s.classes,
                fibre: s.fibre,
                nodes: s.nodes,
                bound: s.bound,
                candidates: s.candidates,
                found: s.found,
                complete: s.complete,
            }),
        };
        println!(
            "{}",
            serde_json::to_string(&report).expect("a report serialises")
        );
        return Ok(());
    }
    println!("world: {name}, n={} m={}", world.n(), world.m());
    println!("oracle: {} ({})", args.oracle, kind.describe());
    println!("verdict: {}", answer.verdict.word());
    println!("reason: {}", answer.reason);
    if let Some(search) = &answer.search {
        println!("search: {}", search.describe());
    }
    if let Some(twin) = &answer.twin {
        println!(
            "twin: n={} m={}{}",
            twin.n(),
            twin.m(),
            if args.twin_out.is_some() {
                String::new()
            } else {
                "; --twin-out FILE writes it as a scenario".into()
            }
        );
    }
    if answer.verdict == Verdict::No && !matches!(kind, mappable::Oracle::Nothing) {
        println!(
            "check: clew distinguish {} TWIN --oracle {}",
            args.scenario, args.oracle
        );
    }
    Ok(())
}
