//! The paper's mapping algorithms. Each receives only a [`Robot`] and returns
//! its map S; nothing in this module may name `crate::world` or read ground
//! truth (a test in `tests/it/architecture.rs` checks the imports).

pub mod map;
pub mod nav;

mod bounded;
mod bounded_unknown;
mod candidates;
mod circumference;
mod fixed_epsilon;
mod fixed_epsilon_plus;
mod fixed_epsilon_star;
mod fixed_marker;
mod frame;
mod knots;
mod knots_door;
mod knots_greedy;
mod knots_vertex;
mod legs;
mod marker;
mod movable_epsilon;
mod movable_epsilon_plus;
mod predict;
mod search;
mod string_dfs;
mod string_dfs_plus;
mod tree;

pub use map::{Door, Map};
pub use nav::Pose;

use crate::body::{Halt, Robot, StringLength};

/// Parameters a run is started with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Params {
    /// The string length l, for the algorithms that take one.
    pub length: Option<u32>,
}

/// One selectable algorithm.
pub struct Algorithm {
    pub name: &'static str,
    pub oracle: &'static str,
    pub section: &'static str,
    /// The paper's bound, as written there.
    pub bound: &'static str,
    /// The bound's expression evaluated without constants, for a sense of scale.
    pub bound_value: fn(n: u64, m: u64) -> u64,
    pub takes_length: bool,
    /// The oracle is a vertex marker (a pebble), not a string: views and
    /// words speak of the marker.
    pub pebble: bool,
    pub string: fn(Params) -> StringLength,
    pub run: fn(&mut Robot, Params) -> Result<Map, Halt>,
}

/// The registered algorithm called `name`.
pub fn named(name: &str) -> Option<&'static Algorithm> {
    ALGORITHMS.iter().find(|a| a.name == name)
}

pub const ALGORITHMS: &[Algorithm] = &[
    Algorithm {
        name: "fixed-epsilon",
        oracle: "ε string tied once at the start, pointing at a door",
        section: "III.A-1 (Algorithm 1)",
        bound: "O(m²n)",
        bound_value: |n, m| m.saturating_mul(m).saturating_mul(n),
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Epsilon,
        run: fixed_epsilon::run,
    },
    Algorithm {
        name: "movable-epsilon",
        oracle: "ε string carried and re-tied, pointing at a door",
        section: "III.A-2 (Algorithm 2)",
        bound: "O(mn)",
        bound_value: |n, m| m.saturating_mul(n),
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Epsilon,
        run: movable_epsilon::run,
    },
    Algorithm {
        name: "knots-door",
        oracle: "unbounded string, a knot next to each entry door",
        section: "III.B-1 (depth-first search)",
        bound: "2m",
        bound_value: |_, m| 2 * m,
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Unbounded,
        run: knots_door::run,
    },
    Algorithm {
        name: "knots-vertex",
        oracle: "unbounded string, a plain knot at each vertex",
        section: "III.B-1 (first approach)",
        bound: "O(m)",
        bound_value: |_, m| m,
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Unbounded,
        run: knots_vertex::run,
    },
    Algorithm {
        name: "knots-greedy",
        oracle: "unbounded string, a knot next to each entry door",
        section: "III.B-1 (GREEDY)",
        bound: "O(m)",
        bound_value: |_, m| m,
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Unbounded,
        run: knots_greedy::run,
    },
    Algorithm {
        name: "circumference",
        oracle: "string of length c(G), the circumference",
        section: "III.B-2 (Algorithm 3)",
        bound: "O(mn)",
        bound_value: |n, m| m * n,
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Unbounded,
        run: circumference::run,
    },
    Algorithm {
        name: "bounded",
        oracle: "string of l edges (--length l)",
        section: "III.B-3 (Algorithm 4)",
        bound: "O(mn)",
        bound_value: |n, m| m * n,
        takes_length: true,
        pebble: false,
        string: |p| StringLength::Edges(p.length.unwrap_or(0)),
        run: bounded::run,
    },
    Algorithm {
        name: "fixed-epsilon+",
        oracle: "ε string tied once at the start, pointing at a door",
        section: "beyond the paper: III.A-1 pruned by sensed degree",
        bound: "O(m²n)",
        bound_value: |n, m| m.saturating_mul(m).saturating_mul(n),
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Epsilon,
        run: fixed_epsilon_plus::run,
    },
    Algorithm {
        name: "fixed-epsilon*",
        oracle: "ε string tied once at the start, pointing at a door",
        section: "beyond the paper: III.A-1 with local probes of neighbour degrees",
        bound: "O(m²n)",
        bound_value: |n, m| m.saturating_mul(m).saturating_mul(n),
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Epsilon,
        run: fixed_epsilon_star::run,
    },
    Algorithm {
        name: "movable-epsilon+",
        oracle: "ε string carried and re-tied, pointing at a door",
        section: "beyond the paper: III.A-2 touring only candidates of the sensed degree",
        bound: "O(mn)",
        bound_value: |n, m| m.saturating_mul(n),
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Epsilon,
        run: movable_epsilon_plus::run,
    },
    Algorithm {
        name: "circumference+",
        oracle: "string of length c(G), the circumference",
        section: "beyond the paper: III.B-2 identifying v_u by sight",
        bound: "O(mn)",
        bound_value: |n, m| m * n,
        takes_length: false,
        pebble: false,
        string: |_| StringLength::Unbounded,
        run: string_dfs_plus::circumference,
    },
    Algorithm {
        name: "bounded+",
        oracle: "string of l edges (--length l)",
        section: "beyond the paper: III.B-3 identifying v_u by sight",
        bound: "O(mn)",
        bound_value: |n, m| m * n,
        takes_length: true,
        pebble: false,
        string: |p| StringLength::Edges(p.length.unwrap_or(0)),
        run: string_dfs_plus::bounded,
    },
    Algorithm {
        name: "bounded-unknown",
        oracle: "string of l edges, l not told to the robot (--length l)",
        section: "beyond the paper: III.B-3 remark, l learnt from a refused go",
        bound: "O(mn)",
        bound_value: |n, m| m * n,
        takes_length: true,
        pebble: false,
        string: |p| StringLength::Edges(p.length.unwrap_or(0)),
        run: bounded_unknown::run,
    },
    Algorithm {
        name: "marker",
        oracle: "one movable marker: marks a vertex, not a door",
        section: "beyond the paper: Dudek et al.'s marker (III.A-2 baseline)",
        bound: "O(mn) if no deferral",
        bound_value: |n, m| m.saturating_mul(n),
        takes_length: false,
        pebble: true,
        string: |_| StringLength::Epsilon,
        run: marker::run,
    },
    Algorithm {
        name: "fixed-marker",
        oracle: "one marker put down at the start, never moved",
        section: "beyond the paper: a fixed pebble (III.A-1 baseline)",
        bound: "O(m²n) if no deferral",
        bound_value: |n, m| m.saturating_mul(m).saturating_mul(n),
        takes_length: false,
        pebble: true,
        string: |_| StringLength::Epsilon,
        run: fixed_marker::run,
    },
];

/// The oracle `--oracle none` gives a robot program: no string, no marker.
/// Not in [`ALGORITHMS`]: no built-in algorithm runs without an oracle.
pub static NO_ORACLE: Algorithm = Algorithm {
    name: "none",
    oracle: "no oracle: doors and degrees only",
    section: "robot program",
    bound: "none (Section III: some worlds cannot be mapped)",
    bound_value: |_, _| 0,
    takes_length: false,
    pebble: false,
    string: |_| StringLength::Epsilon,
    run: |_, _| Err(Halt::Cannot("no algorithm runs without an oracle".into())),
};

/// An algorithm not compiled into clew: a robot program (`crate::remote`)
/// driven through the same [`Robot`], so that runs, traces and the stepper
/// treat it like the built-ins. A trait object, not a fn pointer, because it
/// carries its command and timeouts.
pub trait External: Send + Sync {
    fn run(&self, robot: &mut Robot, params: Params) -> Result<Map, Halt>;
}

/// What makes a [`Choice`] a robot program rather than a built-in: its
/// display name and, for a live run, the runner (`None` when replaying a
/// recorded robot run, which needs no program).
pub struct Program {
    pub name: String,
    pub runner: Option<std::sync::Arc<dyn External>>,
}

/// The program of every recorded robot run: nothing to run.
static REPLAYED: Program = Program {
    name: String::new(),
    runner: None,
};

/// How a trace names a robot run: `robot/ORACLE` (with the oracle's length
/// in the trace's `length`).
pub const ROBOT_PREFIX: &str = "robot/";

/// An algorithm with its parameters checked. For a robot program,
/// `algorithm` is the algorithm whose oracle it carries (or [`NO_ORACLE`]).
/// A program is `'static` so that a choice stays `Copy`, as all of clew
/// passes it: [`Choice::robot`] leaks one small `Program` per robot
/// program started (one per `--robot`), not per run.
#[derive(Clone, Copy)]
pub struct Choice {
    pub algorithm: &'static Algorithm,
    pub params: Params,
    pub program: Option<&'static Program>,
}

impl std::fmt::Debug for Choice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(p) = self.program {
            write!(f, "robot `{}` ", p.name)?;
        }
        write!(f, "{}{:?}", self.algorithm.name, self.params)
    }
}

impl Choice {
    /// A robot program carrying the oracle of algorithm `oracle` (or `none`),
    /// its length checked as for that algorithm.
    pub fn robot(oracle: &str, length: Option<u32>, program: Program) -> Result<Choice, String> {
        let base = Choice::robot_base(oracle, length)?;
        Ok(Choice {
            program: Some(Box::leak(Box::new(program))),
            ..base
        })
    }

    /// The choice of a recorded robot run: its oracle, no program.
    fn replayed(oracle: &str, length: Option<u32>) -> Result<Choice, String> {
        let base = Choice::robot_base(oracle, length)?;
        Ok(Choice {
            program: Some(&REPLAYED),
            ..base
        })
    }

    fn robot_base(oracle: &str, length: Option<u32>) -> Result<Choice, String> {
        if oracle == NO_ORACLE.name {
            if length.is_some() {
                return Err("`--oracle none` takes no string length; drop --length".into());
            }
            return Ok(Choice {
                algorithm: &NO_ORACLE,
                params: Params { length },
                program: None,
            });
        }
        Choice::new(oracle, length).map_err(|e| format!("--oracle: {e}, or `none`"))
    }

    /// Whether this is a robot program (live or replayed).
    pub fn is_robot(&self) -> bool {
        self.program.is_some()
    }

    /// The name a trace records: the algorithm's, or `robot/ORACLE`.
    pub fn trace_name(&self) -> String {
        match self.program {
            Some(_) => format!("{ROBOT_PREFIX}{}", self.algorithm.name),
            None => self.algorithm.name.to_string(),
        }
    }

    /// Looks the algorithm up and checks its length parameter. `robot/ORACLE`
    /// (a recorded robot run) gives a robot choice with no runner.
    pub fn new(name: &str, length: Option<u32>) -> Result<Choice, String> {
        if let Some(oracle) = name.strip_prefix(ROBOT_PREFIX) {
            return Choice::replayed(oracle, length);
        }
        let algorithm = named(name).ok_or_else(|| {
            let names: Vec<_> = ALGORITHMS.iter().map(|a| a.name).collect();
            format!(
                "unknown algorithm `{}`; choose one of: {}",
                crate::text::echo(name),
                names.join(", ")
            )
        })?;
        match (algorithm.takes_length, length) {
            (true, None) => Err(format!(
                "`{name}` needs a string length: add --length L (L >= 1)"
            )),
            (true, Some(0)) => Err(format!(
                "`{name}` needs a string length of at least 1 edge: --length 0 is not a string"
            )),
            (false, Some(_)) => Err(format!(
                "`{name}` takes no string length; drop --length (only `bounded`, `bounded+` and `bounded-unknown` take one)"
            )),
            _ => Ok(Choice {
                algorithm,
                params: Params { length },
                program: None,
            }),
        }
    }

    /// The algorithm's name; `robot` for every robot program, so that views
    /// keyed by name (pseudocode, narration) never show a built-in's lines.
    pub fn name(&self) -> &'static str {
        match self.program {
            Some(_) => "robot",
            None => self.algorithm.name,
        }
    }

    pub fn string(&self) -> StringLength {
        (self.algorithm.string)(self.params)
    }

    /// `name` or `name --length L`, as a user would type it; a robot
    /// program as `NAME --oracle O [--length L]`.
    pub fn label(&self) -> String {
        let base = match self.program {
            Some(p) if p.name.is_empty() => format!("robot --oracle {}", self.algorithm.name),
            Some(p) => format!("{} --oracle {}", p.name, self.algorithm.name),
            None => self.name().to_string(),
        };
        match self.params.length {
            Some(l) => format!("{base} --length {l}"),
            None => base,
        }
    }
}
