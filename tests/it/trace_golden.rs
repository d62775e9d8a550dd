//! Golden traces: every algorithm on a few small scenarios, recorded in
//! `traces/`. Each is regenerated and compared byte for byte, then verified.
//!
//! After an intended change of the format or of an algorithm's events:
//!     CLEW_REGEN=1 cargo test --test it trace_golden
//! rewrites them (review the diff before committing).

use clew::algo::{ALGORITHMS, Choice};
use clew::scenario::Spec;
use clew::trace::{self, Trace, Verdict};
use std::path::{Path, PathBuf};

const SCENARIOS: &[(&str, &str)] = &[
    ("cycle-5", "Scenario(name: \"cycle-5\", world: Cycle(n: 5))"),
    (
        // A self-loop at v0 and two parallel edges between 1 and 2.
        "multi",
        "Scenario(name: \"multi\", world: Embedded(edges: [(0, 1), (1, 2), (2, 0), (0, 0), (1, 2)], \
         rotation: [[0, 3, 2, 3], [0, 1, 4], [1, 2, 4]]), start_port: 1)",
    ),
    (
        "holes-5x5",
        "Scenario(name: \"holes-5x5\", world: Lattice(rows: 5, cols: 5, holes: 0.2, seed: 1))",
    ),
];

/// A run stopped by its crossing budget is a trace too.
const HALTED: (&str, u64) = ("holes-5x5", 25);

struct Golden {
    file: PathBuf,
    spec: Spec,
    choice: Choice,
    max_crossings: Option<u64>,
}

fn goldens() -> Vec<Golden> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("traces");
    let mut out = Vec::new();
    for a in ALGORITHMS {
        let choice = Choice::new(a.name, a.takes_length.then_some(3)).unwrap();
        let spec = |name: &str| {
            let text = SCENARIOS.iter().find(|(n, _)| *n == name).unwrap().1;
            clew::scenario::parse(text, name).unwrap().spec
        };
        for (name, _) in SCENARIOS {
            out.push(Golden {
                file: dir.join(format!("{}-{name}.ron", a.name)),
                spec: spec(name),
                choice,
                max_crossings: None,
            });
        }
        out.push(Golden {
            file: dir.join(format!("{}-{}-max{}.ron", a.name, HALTED.0, HALTED.1)),
            spec: spec(HALTED.0),
            choice,
            max_crossings: Some(HALTED.1),
        });
    }
    out
}

/// The other tests read what this one rewrites, so they wait for a normal run.
fn regenerating() -> bool {
    std::env::var_os("CLEW_REGEN").is_some_and(|v| v == "1")
}

#[test]
fn golden_traces_are_reproduced_byte_for_byte() {
    let regen = regenerating();
    let mut stale = Vec::new();
    for g in goldens() {
        let (t, _) = Trace::record(&g.spec, &g.choice, g.max_crossings).unwrap();
        let text = trace::to_string(&t);
        if regen {
            trace::save(&g.file, &t, true).unwrap();
            continue;
        }
        match std::fs::read_to_string(&g.file) {
            Ok(old) if old == text => {}
            Ok(_) => stale.push(format!("{} differs", g.file.display())),
            Err(_) => stale.push(format!("{} is missing", g.file.display())),
        }
    }
    assert!(
        stale.is_empty(),
        "{}\nif the change is intended: CLEW_REGEN=1 cargo test --test trace_golden",
        stale.join("\n")
    );
}

#[test]
fn every_golden_trace_verifies_and_replays() {
    if regenerating() {
        return;
    }
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("traces");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if !path.to_string_lossy().contains(".ron") {
            continue;
        }
        seen += 1;
        let t = trace::load(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            trace::verify(&t).unwrap(),
            Verdict::Identical,
            "{}",
            path.display()
        );
        let timeline = t.timeline().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(timeline.len(), t.events.len());
        assert_eq!(timeline.head().body().costs(), t.summary.crossings);
        if t.summary.correct {
            let world = t.scenario().unwrap().world;
            clew::iso::isomorphic(timeline.head().map(), world.as_ref()).unwrap();
            assert!(timeline.head().activity().done);
        }
    }
    assert!(seen >= goldens().len(), "traces/ holds {seen} traces");
}

#[test]
fn every_algorithm_has_a_golden_trace() {
    if regenerating() {
        return;
    }
    for a in ALGORITHMS {
        assert!(
            goldens()
                .iter()
                .any(|g| g.choice.name() == a.name && g.file.exists()),
            "no golden trace for {}: CLEW_REGEN=1 cargo test --test trace_golden",
            a.name
        );
    }
}
