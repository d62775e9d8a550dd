//! The protocol's perception boundary: what clew sends a robot names no
//! vertex, port or position (only the fields docs/robots.md lists), and a
//! relabelled and rotated twin of a world gets exactly the same lines.
//! Every built-in's oracle can be given to a robot.

use clew::algo::{ALGORITHMS, Choice};
use clew::remote::{Options, Oracle};
use clew::run::run;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the recording robot with `oracle` on `world`; the lines clew sent.
fn record(
    world: &std::sync::Arc<clew::world::World>,
    oracle: &str,
    length: Option<u32>,
) -> Vec<String> {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("sent.jsonl");
    let command = format!(
        "cd {} && exec python3 tests/data/robots/recorder.py {}",
        root().display(),
        log.display()
    );
    let (choice, _) =
        clew::remote::choice(&command, oracle, length, None, Options::default()).unwrap();
    let out = run(world, &choice, None, &mut clew::body::NullSink);
    assert!(
        matches!(&out.halt, Some(clew::body::Halt::Cannot(w)) if w.contains("recorded")),
        "{oracle}: {:?}",
        out.halt
    );
    std::fs::read_to_string(&log)
        .unwrap()
        .lines()
        .map(String::from)
        .collect()
}

const TOP: &[&str] = &[
    "protocol", "version", "oracle", "senses", "ok", "refused", "knot", "walked", "stopped", "end",
    "fault",
];
const ORACLE: &[&str] = &["name", "string", "length", "fixed", "knots", "marker"];
const SENSES: &[&str] = &[
    "degree", "string", "tied", "free_end", "knots", "marker", "holding", "carrying",
];

fn keys(v: &serde_json::Value) -> Vec<String> {
    v.as_object()
        .map(|o| o.keys().cloned().collect())
        .unwrap_or_default()
}

#[test]
fn clew_sends_only_the_senses_of_model_section_2() {
    let s = clew::scenario::load(&root().join("scenarios/office.ron")).unwrap();
    for (oracle, length) in [
        ("knots-door", None),
        ("fixed-epsilon", None),
        ("movable-epsilon", None),
        ("bounded", Some(3)),
        ("bounded-unknown", Some(3)),
        ("circumference", None),
        ("marker", None),
        ("fixed-marker", None),
        ("none", None),
    ] {
        let lines = record(&s.world, oracle, length);
        assert!(lines.len() > 3, "{oracle}: {lines:?}");
        for line in &lines {
            let v: serde_json::Value = serde_json::from_str(line).unwrap();
            for k in keys(&v) {
                assert!(TOP.contains(&k.as_str()), "{oracle}: `{k}` in {line}");
            }
            if let Some(o) = v.get("oracle") {
                for k in keys(o) {
                    assert!(ORACLE.contains(&k.as_str()), "{oracle}: `{k}` in {line}");
                }
                if oracle == "bounded-unknown" {
                    assert!(
                        o["length"].is_null(),
                        "bounded-unknown does not tell l: {line}"
                    );
                }
            }
            if let Some(s) = v.get("senses") {
                for k in keys(s) {
                    assert!(SENSES.contains(&k.as_str()), "{oracle}: `{k}` in {line}");
                }
                for (k, inner) in s.as_object().unwrap() {
                    if let Some(list) = inner.as_array() {
                        for item in list {
                            for k2 in keys(item) {
                                assert!(
                                    ["id", "door"].contains(&k2.as_str()),
                                    "{oracle}: `{k}.{k2}` in {line}"
                                );
                            }
                        }
                    }
                    for k2 in keys(inner) {
                        assert_eq!(k2, "door", "{oracle}: `{k}.{k2}` in {line}");
                    }
                }
            }
        }
    }
}

#[test]
fn a_relabelled_and_rotated_twin_gets_the_same_lines() {
    for name in ["office", "petersen", "self-loop", "holes-10x10"] {
        let s = clew::scenario::load(&root().join(format!("scenarios/{name}.ron"))).unwrap();
        let w = &s.world;
        let perm: Vec<usize> = (0..w.n()).rev().collect();
        let mut twin = w.relabelled(&perm);
        for v in 0..twin.n() {
            twin = twin.rotated(v, v % 3 + 1);
        }
        let twin = std::sync::Arc::new(twin);
        for oracle in ["knots-door", "fixed-epsilon", "marker"] {
            assert_eq!(
                record(w, oracle, None),
                record(&twin, oracle, None),
                "{name} {oracle}"
            );
        }
    }
}

#[test]
fn every_builtin_oracle_can_be_given_to_a_robot() {
    for a in ALGORITHMS {
        let length = a.takes_length.then_some(4);
        let (choice, remote) =
            clew::remote::choice("true", a.name, length, None, Options::default())
                .unwrap_or_else(|e| panic!("{}: {e}", a.name));
        assert_eq!(choice.algorithm.name, a.name);
        assert_eq!(
            choice.string(),
            Choice::new(a.name, length).unwrap().string()
        );
        let o: &Oracle = remote.oracle();
        assert_eq!(
            o.marker != clew::remote::oracle::MarkerKind::None,
            a.pebble,
            "{}",
            a.name
        );
        assert_eq!(o.knots, a.name.starts_with("knots"), "{}", a.name);
        assert_eq!(o.fixed, a.name.starts_with("fixed-epsilon"), "{}", a.name);
        assert_eq!(
            o.length.is_some(),
            a.takes_length && a.name != "bounded-unknown",
            "{}",
            a.name
        );
    }
    assert!(clew::remote::choice("true", "none", None, None, Options::default()).is_ok());
    assert!(clew::remote::choice("true", "none", Some(3), None, Options::default()).is_err());
    assert!(clew::remote::choice("true", "nope", None, None, Options::default()).is_err());
}

#[test]
fn a_fixed_oracle_is_in_place_before_the_greeting() {
    let s = clew::scenario::load(&root().join("scenarios/office.ron")).unwrap();
    let eps = record(&s.world, "fixed-epsilon", None);
    let hello: serde_json::Value = serde_json::from_str(&eps[0]).unwrap();
    assert_eq!(hello["senses"]["tied"]["door"], 0);
    assert_eq!(hello["oracle"]["fixed"], true);
    let marker = record(&s.world, "fixed-marker", None);
    let hello: serde_json::Value = serde_json::from_str(&marker[0]).unwrap();
    assert_eq!(hello["senses"]["marker"], true);
    assert_eq!(hello["senses"]["carrying"], false);
    assert_eq!(hello["oracle"]["marker"], "fixed");
}

/// The perception boundary holds for robot programs as for the built-ins:
/// the protocol code sees only the `Robot` (as `tests/architecture.rs`
/// checks for `src/algo/`), and it never names the terminal.
#[test]
fn the_protocol_code_cannot_reach_ground_truth() {
    let forbidden = [
        "crate::world",
        "World",
        "Body",
        "scenario",
        "ratatui",
        "crossterm",
    ];
    let mut hits = Vec::new();
    for entry in std::fs::read_dir(root().join("src/remote")).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("//") {
                continue;
            }
            for word in forbidden {
                if line.contains(word) {
                    hits.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(
        hits.is_empty(),
        "src/remote names ground truth:\n{}",
        hits.join("\n")
    );
}

#[test]
fn a_walk_stops_at_the_first_sight_asked_for() {
    let s = clew::scenario::load(&root().join("scenarios/cycle-4.ron")).unwrap();
    let command = format!(
        "cd {} && exec python3 tests/data/robots/walk_until.py",
        root().display()
    );
    let (choice, _) =
        clew::remote::choice(&command, "knots-door", None, None, Options::default()).unwrap();
    let out = run(&s.world, &choice, None, &mut clew::body::NullSink);
    // Round the 4-cycle and back to the knotted start: 4 crossings, not 10.
    assert_eq!(out.costs.total(), 4);
    assert_eq!(out.costs.explore, 4);
    let halt = out.halt.unwrap().to_string();
    assert!(
        halt.contains("walked 4 stopped knot knots [{'id': 0, 'door': None}]"),
        "{halt}"
    );
}
