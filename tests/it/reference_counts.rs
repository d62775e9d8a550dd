//! clew's crossing counts against an independent implementation of MODEL.md,
//! written in Python from the text alone (tests/reference/): every algorithm,
//! every reference world, total and by intent, to the crossing.
//!
//! `expected.json` is regenerated with
//! `python3 tests/reference/clew_ref.py --expected > tests/reference/expected.json`.

use clew::algo::Choice;
use clew::body::{Halt, NullSink};
use clew::event::Intent;
use clew::exchange::Exchange;
use clew::run::run;
use clew::world::World;
use serde_json::Value;
use std::sync::Arc;

fn world_of(file: &str) -> World {
    let text = std::fs::read_to_string(format!("tests/reference/{file}")).unwrap();
    let ex = Exchange::from_json(&text).unwrap();
    let ports = ex
        .vertices
        .iter()
        .map(|v| {
            v.doors
                .iter()
                .map(|d| d.map(|d| (d.to, d.door)).unwrap())
                .collect()
        })
        .collect();
    World::from_ports(ports, ex.start, ex.start_port).unwrap()
}

#[test]
fn counts_agree_with_the_independent_reference() {
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string("tests/reference/expected.json").unwrap())
            .unwrap();
    let mut checked = 0;
    let mut wrong = Vec::new();
    for entry in expected["worlds"].as_array().unwrap() {
        let name = entry["world"].as_str().unwrap();
        let w = Arc::new(world_of(entry["file"].as_str().unwrap()));
        for r in entry["results"].as_array().unwrap() {
            let algo = r["algorithm"].as_str().unwrap();
            let length = r.get("length").and_then(Value::as_u64).map(|l| l as u32);
            let choice = Choice::new(algo, length).unwrap();
            let out = run(&w, &choice, None, &mut NullSink);
            let label = format!("{name} {}", choice.label());
            let halted = r.get("halted").is_some_and(|h| !h.is_null() && h != false);
            if halted {
                // The reference stopped where MODEL.md says knots-vertex must.
                if !matches!(out.halt, Some(Halt::Cannot(_))) {
                    wrong.push(format!(
                        "{label}: reference halts, clew gives {:?}",
                        out.halt
                    ));
                }
                checked += 1;
                continue;
            }
            assert_eq!(r["correct"], true, "{label}: the reference's map is wrong");
            if !out.correct() {
                wrong.push(format!(
                    "{label}: clew's map is wrong: {:?} {:?}",
                    out.halt, out.check
                ));
            }
            let total = r["crossings"].as_u64().unwrap();
            if out.costs.total() != total {
                wrong.push(format!(
                    "{label}: total {} against the reference's {total}",
                    out.costs.total()
                ));
            }
            for intent in Intent::ALL {
                let want = r["by_intent"][intent.name()].as_u64().unwrap();
                if out.costs.get(intent) != want {
                    wrong.push(format!(
                        "{label}: {} {} against the reference's {want}",
                        intent.name(),
                        out.costs.get(intent)
                    ));
                }
            }
            checked += 1;
        }
    }
    assert!(checked > 300, "only {checked} results checked");
    assert!(
        wrong.is_empty(),
        "{} disagreements:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}
