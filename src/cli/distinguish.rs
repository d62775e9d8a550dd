//! `clew distinguish A B`: could a robot with no oracle tell A from B?

use super::{CliResult, Failure};
use clap::Args;
use clew::distinguish::{Refinement, Start};
use clew::world::World;
use std::path::Path;

/// The long help (set on the subcommand in `cli/mod.rs`).
pub const LONG_ABOUT: &str = "Decides whether a robot with no oracle (no string, no marker) could ever tell \
world A from world B (Section III of the paper). The robot senses only the degree of each vertex \
it reaches and chooses doors relative to the door it came in by, so its experience is fixed by its \
(vertex, entry port) state; the answer comes from partition refinement on those states of both \
worlds. It prints either \"indistinguishable\" with the reason, or the shortest walk of relative \
doors after which the robot senses different degrees.\n\n\
A world is a scenario file (.ron, or exchange .json) or a shorthand: cycle:N (the cycle C_N) or lattice:RxC (a full \
R × C lattice). The start is the scenario's start vertex and hidden start reference port \
(vertex 0, port 0 for the shorthands); --from changes it. Without an oracle the robot never learns \
which door its start reference is, so --any-port compares every start door of A with every start \
door of B.\n\n--oracle NAME gives the robot the oracle of a built-in algorithm (or `none`, the default): a \
fixed marker or a fixed ε string is sensed as a mark on the start (refinement on the same states); \
a movable marker adds where the marker is to the state (refinement on (vertex, entry port, marker) \
states, the witness a walk of doors, puts and takes); for the strings that can be carried \
(movable-epsilon, knots, circumference, bounded) the oracle's algorithm maps every world, so the \
worlds differ iff they are not isomorphic, and its run is the witness.";

#[derive(Args, Debug)]
pub struct DistinguishArgs {
    /// World A: a scenario file, cycle:N or lattice:RxC.
    a: String,
    /// World B: a scenario file, cycle:N or lattice:RxC.
    b: String,
    /// Start at VERTEX (the start reference port PORT; without it, the
    /// scenario's start port if VERTEX is its start vertex, else port 0).
    /// Give it twice for A then B; once sets both.
    #[arg(long = "from", value_name = "VERTEX[:PORT]")]
    from: Vec<String>,
    /// Compare every start door at A's start vertex with every start door at B's.
    #[arg(long)]
    any_port: bool,
    /// The robot's oracle: a built-in algorithm's name (the oracle it
    /// carries) or `none` (the default).
    #[arg(long, value_name = "NAME", default_value = "none")]
    oracle: String,
    /// The string length, for `--oracle bounded` (default 1).
    #[arg(long, value_name = "L")]
    length: Option<u32>,
}

pub(super) fn load(arg: &str) -> Result<(String, World), Failure> {
    if !Path::new(arg).exists() {
        if let Some(n) = arg.strip_prefix("cycle:") {
            let n: usize = n.parse().map_err(|_| {
                Failure::input(format!("`{arg}`: cycle:N needs a whole number N >= 1"))
            })?;
            let w = clew::world::cycle(n).map_err(|e| Failure::input(format!("`{arg}`: {e}")))?;
            return Ok((format!("the cycle C{n}"), w));
        }
        if let Some(rc) = arg.strip_prefix("lattice:") {
            let bad = || Failure::input(format!("`{arg}`: lattice:RxC needs sizes like 4x5"));
            let (r, c) = rc.split_once('x').ok_or_else(bad)?;
            let (r, c): (usize, usize) =
                (r.parse().map_err(|_| bad())?, c.parse().map_err(|_| bad())?);
            // Up to four states per cell: refuse before building what cannot be refined.
            let max = clew::distinguish::MAX_STATES / 4;
            let cells = r.checked_mul(c).filter(|&n| n <= max).ok_or_else(|| {
                Failure::input(format!("`{arg}`: at most {max} vertices for distinguish"))
            })?;
            let w = clew::world::lattice(r, c, &vec![true; cells])
                .map_err(|e| Failure::input(format!("`{arg}`: {e}")))?;
            return Ok((format!("the full {r} × {c} lattice"), w));
        }
    }
    let s = clew::scenario::load(Path::new(arg)).map_err(Failure::input)?;
    Ok((format!("{} ({arg})", s.spec.name), World::clone(&s.world)))
}

fn parse_from(arg: &str, world: &World) -> Result<Start, Failure> {
    let bad = || {
        Failure::input(format!(
            "--from `{arg}`: give a vertex number, or VERTEX:PORT, e.g. --from 3 or --from 3:1"
        ))
    };
    let (v, p) = match arg.split_once(':') {
        Some((v, p)) => (
            v.parse().map_err(|_| bad())?,
            Some(p.parse().map_err(|_| bad())?),
        ),
        None => (arg.parse().map_err(|_| bad())?, None),
    };
    let port = p.unwrap_or(if v == world.start() {
        world.start_port()
    } else {
        0
    });
    Ok(Start { vertex: v, port })
}

pub fn run(args: DistinguishArgs) -> CliResult {
    let (name_a, a) = load(&args.a)?;
    let (name_b, b) = load(&args.b)?;
    let (sa, sb) = match args.from.as_slice() {
        [] => (Start::of(&a), Start::of(&b)),
        [s] => (parse_from(s, &a)?, parse_from(s, &b)?),
        [s, t] => (parse_from(s, &a)?, parse_from(t, &b)?),
        _ => {
            return Err(Failure::input(
                "--from is given more than twice; give it once (both worlds) or twice (A, then B)",
            ));
        }
    };
    let oracle = clew::mappable::oracle(&args.oracle)
        .map_err(|e| Failure::input(format!("--oracle: {e}")))?;
    if args.length.is_some() && oracle != clew::mappable::Oracle::Bounded {
        return Err(Failure::input(
            "--length is for --oracle bounded (or bounded+, bounded-unknown) only",
        ));
    }
    if args.length == Some(0) {
        return Err(Failure::input("--length 0 is not a string; give L >= 1"));
    }
    if oracle != clew::mappable::Oracle::Nothing {
        if args.any_port {
            return Err(Failure::input("--any-port is for --oracle none only"));
        }
        let told = clew::mappable::tell::tell(&a, sa, &b, sb, oracle, args.length)
            .map_err(Failure::input)?;
        print_worlds((&name_a, &a, sa), (&name_b, &b, sb));
        println!("oracle: {} ({})", args.oracle, oracle.describe());
        println!("{}", told.explain);
        return Ok(());
    }
    let r = Refinement::new(&a, &b).map_err(Failure::input)?;
    let s = r.state(0, sa).map_err(Failure::input)?;
    let t = r.state(1, sb).map_err(Failure::input)?;
    print_worlds((&name_a, &a, sa), (&name_b, &b, sb));
    println!("{}", r.verdict(s, t).explain());
    if args.any_port {
        let ports = |w: &World, v: usize| w.degree(v).max(1);
        let mut some = false;
        for p in 0..ports(&a, sa.vertex) {
            let s = r
                .state(
                    0,
                    Start {
                        vertex: sa.vertex,
                        port: p,
                    },
                )
                .map_err(Failure::input)?;
            let alike: Vec<String> = (0..ports(&b, sb.vertex))
                .filter(|&q| {
                    let t = r
                        .state(
                            1,
                            Start {
                                vertex: sb.vertex,
                                port: q,
                            },
                        )
                        .expect("a port below the degree");
                    r.equivalent(s, t)
                })
                .map(|q| q.to_string())
                .collect();
            some |= !alike.is_empty();
            if alike.is_empty() {
                println!("A start port {p}: distinguished from every start port of B");
            } else {
                println!(
                    "A start port {p}: indistinguishable from B start port(s) {}",
                    alike.join(", ")
                );
            }
        }
        println!(
            "{}",
            if some {
                "for some choice of the hidden start references the robot cannot tell A from B"
            } else {
                "whatever the hidden start references, the robot can tell A from B"
            }
        );
    }
    Ok(())
}

fn print_worlds(a: (&str, &World, Start), b: (&str, &World, Start)) {
    for (label, (name, w, s)) in [("A", a), ("B", b)] {
        println!(
            "{label}: {name}, n={} m={}, start vertex {} port {}",
            w.n(),
            w.m(),
            s.vertex,
            s.port
        );
    }
}
