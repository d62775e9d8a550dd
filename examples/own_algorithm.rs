//! Your own algorithm in Rust, in process: implement `clew::algo::External`
//! and run it through `clew::run::run`, which checks its map against the
//! world exactly as for the built-ins. Here: depth-first search with knots,
//! compared with the built-in `knots-door` on a scenario.
//!
//! `cargo run --example own_algorithm -- scenarios/office.ron`

use clew::algo::{Choice, External, Map, Params, Program};
use clew::body::{Halt, NullSink, Robot};
use clew::event::{Half, Intent};
use std::sync::Arc;

struct Dfs;

impl External for Dfs {
    fn run(&self, robot: &mut Robot, _: Params) -> Result<Map, Halt> {
        robot.tie(None)?;
        let mut map = Map::new(robot.degree());
        robot.knot((robot.degree() > 0).then_some(0))?;
        // Where the robot is in its map, and which map door is its door 0.
        let (mut at, mut rf) = (0usize, 0usize);
        let mut stack = vec![0usize];
        let rel = |map: &Map, at: usize, rf: usize, door: usize| {
            let d = map.degree(at);
            (door + d - rf) % d
        };
        while !map.u_is_empty() {
            let x = *stack.last().expect("v0 stays on the stack");
            let Some(a) = map.open_doors(x).next() else {
                stack.pop();
                robot.go(rel(&map, at, rf, 0), Intent::Travel)?;
                let to = map.target(Half::new(x, 0)).expect("door 0 is explored");
                (at, rf) = (to.v as usize, to.door as usize);
                continue;
            };
            let e = Half::new(x, a);
            map.take(e);
            robot.go(rel(&map, at, rf, a), Intent::Explore)?;
            match robot.first_knot_here() {
                None => {
                    robot.knot(Some(0))?;
                    let v = map.add_vertex(e, robot.degree());
                    (at, rf) = (v, 0);
                    stack.push(v);
                }
                Some((y, k)) => {
                    let y = y as usize;
                    let d = map.degree(y);
                    let other = Half::new(y, (d - k.unwrap_or(0)) % d);
                    map.join(e, other);
                    (at, rf) = (y, other.door as usize);
                    if !map.u_is_empty() {
                        robot.go(0, Intent::Travel)?;
                        (at, rf) = (x, a);
                    }
                }
            }
        }
        Ok(map)
    }
}

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "scenarios/office.ron".into());
    let scenario = clew::scenario::load(std::path::Path::new(&path)).expect("a scenario");
    let program = Program {
        name: "my-dfs".into(),
        runner: Some(Arc::new(Dfs)),
    };
    let mine = Choice::robot("knots-door", None, program).expect("an oracle");
    let builtin = Choice::new("knots-door", None).expect("built in");
    for choice in [&mine, &builtin] {
        let out = clew::run::run(&scenario.world, choice, None, &mut NullSink);
        println!(
            "{:<28} {} crossings, correct: {}",
            choice.label(),
            out.costs.total(),
            out.correct()
        );
    }
}
