//! A robot program in Rust, speaking clew's robot protocol (docs/robots.md)
//! through serde: its own message types, no clew code. Modes:
//!
//! - `rust_robot dfs`: depth-first search with knots (`--oracle knots-door`),
//!   the same crossings as clew's `knots-door`;
//! - `rust_robot go N` / `rust_robot walk N K`: N crossings back and forth
//!   along door 0, one `go` per message or K doors per `walk`, then `give_up`
//!   (the protocol-overhead benchmark, benches/robot.rs).
//!
//! ```text
//! cargo build --example rust_robot
//! clew run scenarios/office.ron --robot target/debug/examples/rust_robot --oracle knots-door
//! ```

use serde::{Deserialize, Serialize};
use std::io::{BufRead, Write};

#[derive(Deserialize, Default)]
pub struct Senses {
    pub degree: usize,
    #[serde(default)]
    pub knots: Vec<Knot>,
}

#[derive(Deserialize)]
pub struct Knot {
    pub id: u32,
    pub door: Option<usize>,
}

#[derive(Deserialize)]
pub struct Answer {
    #[serde(default)]
    pub ok: bool,
    pub senses: Option<Senses>,
    pub fault: Option<String>,
}

#[derive(Serialize)]
#[serde(tag = "do", rename_all = "snake_case")]
pub enum Action<'a> {
    Go { door: usize, intent: &'a str },
    Walk { doors: &'a [usize], intent: &'a str },
    Tie {},
    Knot { door: Option<usize> },
    Done { map: Map },
    GiveUp { reason: &'a str },
}

#[derive(Serialize)]
pub struct Map {
    pub start: usize,
    pub start_port: usize,
    pub vertices: Vec<Vertex>,
}

#[derive(Serialize)]
pub struct Vertex {
    pub doors: Vec<Option<End>>,
}

#[derive(Serialize, Clone, Copy, PartialEq)]
pub struct End {
    pub to: usize,
    pub door: usize,
}

/// The connection to clew: one line out, one line back.
pub struct Clew {
    input: std::io::StdinLock<'static>,
    output: std::io::BufWriter<std::io::StdoutLock<'static>>,
    line: String,
    pub senses: Senses,
}

impl Clew {
    pub fn connect() -> Clew {
        let mut c = Clew {
            input: std::io::stdin().lock(),
            output: std::io::BufWriter::new(std::io::stdout().lock()),
            line: String::new(),
            senses: Senses::default(),
        };
        #[derive(Deserialize)]
        struct Greeting {
            version: u32,
            senses: Senses,
        }
        let g: Greeting = serde_json::from_str(&c.read()).expect("a greeting");
        assert_eq!(g.version, 1, "this robot speaks protocol version 1");
        c.senses = g.senses;
        c
    }

    fn read(&mut self) -> String {
        self.line.clear();
        self.input.read_line(&mut self.line).expect("clew's answer");
        std::mem::take(&mut self.line)
    }

    /// Sends one action and reads the answer; `ok` is false for a refusal.
    pub fn ask(&mut self, action: &Action) -> bool {
        serde_json::to_writer(&mut self.output, action).expect("write");
        self.output.write_all(b"\n").expect("write");
        self.output.flush().expect("flush");
        let text = self.read();
        let a: Answer = serde_json::from_str(&text).expect("an answer");
        if let Some(f) = a.fault {
            eprintln!("rust_robot: clew says: {f}");
            std::process::exit(1);
        }
        if let Some(s) = a.senses {
            self.senses = s;
        }
        a.ok
    }
}

/// Depth-first search with a knot next to each new vertex's entry door.
pub fn dfs(c: &mut Clew) {
    // doors[v][i]: None in U, Some(None) taken, Some(Some(end)) explored.
    let mut doors: Vec<Vec<Option<Option<End>>>> = vec![vec![None; c.senses.degree]];
    c.ask(&Action::Tie {});
    c.ask(&Action::Knot {
        door: (c.senses.degree > 0).then_some(0),
    });
    let (mut at, mut rf) = (0usize, 0usize);
    let mut stack = vec![0usize];
    // Doors in U, counted rather than searched for: a lattice has many.
    let mut open = c.senses.degree;
    while open > 0 {
        let x = *stack.last().expect("v0 stays on the stack");
        let rel = |door: usize, at: usize, rf: usize, d: &Vec<Vec<_>>| {
            let n = d[at].len();
            (door + n - rf) % n
        };
        let Some(a) = doors[x].iter().position(|d| d.is_none()) else {
            stack.pop();
            let to = doors[at][0].flatten().expect("door 0 is explored");
            c.ask(&Action::Go {
                door: rel(0, at, rf, &doors),
                intent: "travel",
            });
            (at, rf) = (to.to, to.door);
            continue;
        };
        doors[x][a] = Some(None);
        open -= 1;
        c.ask(&Action::Go {
            door: rel(a, at, rf, &doors),
            intent: "explore",
        });
        match c.senses.knots.first() {
            None => {
                let v = doors.len();
                c.ask(&Action::Knot { door: Some(0) });
                let mut new = vec![None; c.senses.degree];
                new[0] = Some(Some(End { to: x, door: a }));
                open += c.senses.degree - 1;
                doors.push(new);
                doors[x][a] = Some(Some(End { to: v, door: 0 }));
                (at, rf) = (v, 0);
                stack.push(v);
            }
            Some(k) => {
                let y = k.id as usize;
                let d = doors[y].len();
                let other = (d - k.door.expect("door knots")) % d;
                doors[x][a] = Some(Some(End { to: y, door: other }));
                doors[y][other] = Some(Some(End { to: x, door: a }));
                open -= 1;
                (at, rf) = (y, other);
                if open > 0 {
                    c.ask(&Action::Go {
                        door: rel(other, at, rf, &doors),
                        intent: "travel",
                    });
                    (at, rf) = (x, a);
                }
            }
        }
    }
    let vertices = doors
        .into_iter()
        .map(|v| Vertex {
            doors: v.into_iter().map(|d| d.flatten()).collect(),
        })
        .collect();
    c.ask(&Action::Done {
        map: Map {
            start: 0,
            start_port: 0,
            vertices,
        },
    });
}

/// `n` crossings along door 0 (back and forth on any edge), `k` per message.
pub fn shuttle(c: &mut Clew, n: usize, k: usize) {
    if k <= 1 {
        for _ in 0..n {
            c.ask(&Action::Go {
                door: 0,
                intent: "travel",
            });
        }
    } else {
        let doors = vec![0; k];
        let mut left = n;
        while left > 0 {
            let step = left.min(k);
            c.ask(&Action::Walk {
                doors: &doors[..step],
                intent: "travel",
            });
            left -= step;
        }
    }
    c.ask(&Action::GiveUp {
        reason: "shuttle done",
    });
}

/// Runs the mode named in `args` (without the program name).
pub fn serve(args: &[String]) {
    let mut c = Clew::connect();
    let num = |i: usize| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(0);
    match args.first().map(String::as_str) {
        Some("go") => shuttle(&mut c, num(1), 1),
        Some("walk") => shuttle(&mut c, num(1), num(2)),
        _ => dfs(&mut c),
    }
}

#[allow(dead_code)]
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    serve(&args);
}
