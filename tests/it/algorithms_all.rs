//! Every registered algorithm (those with a length at several lengths) maps
//! every shipped scenario correctly. New files in scenarios/ are covered as
//! they arrive. The same runs pin every count (crossings by intent,
//! hypotheses) in a snapshot: the paper's algorithms have an independent
//! reference (`reference_counts.rs`), those beyond the paper only this, and
//! a count that moves in a refactor is a bug.

use crate::algo_short_support;

use algo_short_support::choices;
use clew::body::{Halt, NullSink};
use clew::run::run;

#[test]
fn every_algorithm_maps_every_shipped_scenario() {
    let mut files: Vec<_> = std::fs::read_dir("scenarios")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no scenario shipped");
    let mut failures = Vec::new();
    let mut counts = String::new();
    for path in &files {
        let s = clew::scenario::load(path).unwrap_or_else(|e| panic!("{e}"));
        for choice in choices() {
            let out = run(&s.world, &choice, None, &mut NullSink);
            let c = out.costs;
            counts += &format!(
                "{} {}: {} crossings (explore {}, travel {}, validate {}, retrace {}, rewind {}), {} hypotheses{}\n",
                path.file_name().unwrap().to_string_lossy(),
                choice.label(),
                c.total(),
                c.explore,
                c.travel,
                c.validate,
                c.retrace,
                c.rewind,
                out.hypotheses,
                if out.halt.is_some() { ", stopped" } else { "" }
            );
            // fixed-marker (beyond the paper) stops where the start looks
            // the same from two of its doors (the torus); it must say so
            // and return no map.
            if choice.name() == "fixed-marker" && matches!(out.halt, Some(Halt::Cannot(_))) {
                assert!(out.map.is_none() && !out.correct());
                assert!(
                    clew::distinguish::start_doors_alike(&s.world).unwrap() > 1,
                    "{}",
                    path.display()
                );
                continue;
            }
            if !out.correct() {
                failures.push(format!(
                    "{} on {}: {:?} {:?}",
                    choice.label(),
                    path.display(),
                    out.halt,
                    out.check
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    insta::assert_snapshot!("counts_on_every_shipped_scenario", counts);
}
