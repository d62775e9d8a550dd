//! The replay engine follows every registered algorithm, those beyond the
//! paper included (a refused exploring `go`, and later the marker events):
//! each trace replays without contradiction, to the robot's own costs and a
//! map isomorphic to the world.

use crate::algo_short_support;

use algo_short_support::{choices, world};
use clew::event::Event;
use clew::iso::isomorphic;
use clew::replay::Timeline;
use clew::run::run;
use proptest::prelude::*;
use std::sync::Arc;

proptest! {
    #![proptest_config(ProptestConfig { cases: crate::size::cases(50, 200), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn every_trace_replays(w in world(8, 12)) {
        let w = Arc::new(w);
        for choice in choices() {
            let mut events: Vec<Event> = Vec::new();
            let out = run(&w, &choice, None, &mut events);
            if !out.correct() {
                // knots-vertex may give up (tests/proptest_maps.rs says when).
                continue;
            }
            let t = Timeline::from_events(Arc::clone(&w), choice.string(), events);
            let t = t.map_err(|e| format!("{}: {e:?}", choice.label()));
            prop_assert!(t.is_ok(), "{:?}", t.err());
            let t = t.unwrap();
            let head = t.head();
            prop_assert!(head.activity().done, "{}", choice.label());
            prop_assert_eq!(head.body().costs(), out.costs);
            prop_assert_eq!(isomorphic(head.map(), w.as_ref()), Ok(()));
        }
    }
}

/// A refused exploration really happens in these runs, so the replay of a
/// refusal is exercised above.
#[test]
fn bounded_unknown_meets_a_refusal_on_a_lattice() {
    let w = Arc::new(clew::world::lattice(5, 5, &[true; 25]).unwrap());
    let choice = clew::algo::Choice::new("bounded-unknown", Some(3)).unwrap();
    let mut events: Vec<Event> = Vec::new();
    let out = run(&w, &choice, None, &mut events);
    assert!(out.correct());
    let refused = events
        .iter()
        .filter(|e| matches!(e, Event::Refused { .. }))
        .count();
    assert!(refused >= 1, "no refusal with l = 3 on a 5 × 5 lattice");
    Timeline::from_events(Arc::clone(&w), choice.string(), events).unwrap();
}
