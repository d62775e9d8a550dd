//! The replay engine rebuilds the run: its map is the robot's, its costs the
//! robot's, and seeking lands on the same state as applying from the start.

use clew::algo::Choice;
use clew::event::Event;
use clew::iso::isomorphic;
use clew::replay::Timeline;
use clew::run::run;
use clew::world;
use std::sync::Arc;

#[test]
fn timeline_rebuilds_knots_door_on_a_lattice() {
    let w = Arc::new(world::lattice(6, 6, &[true; 36]).unwrap());
    let choice = Choice::new("knots-door", None).unwrap();
    let mut events: Vec<Event> = Vec::new();
    let out = run(&w, &choice, None, &mut events);
    assert!(out.correct());
    let t = Timeline::from_events(Arc::clone(&w), choice.string(), events.clone()).unwrap();
    let head = t.head();
    assert!(head.activity().done);
    assert_eq!(head.body().costs(), out.costs);
    isomorphic(head.map(), w.as_ref()).unwrap();
    assert_eq!(t.crossing_count() as u64, out.costs.total());
    for k in [0, 1, 7, t.len() / 2, t.len() - 1, t.len()] {
        let s = t.at(k);
        assert_eq!(s.applied(), k as u64);
        let mut fresh: clew::replay::Observer<clew::store::Plain> =
            clew::replay::Observer::new(Arc::clone(&w), choice.string());
        for e in &events[..k] {
            fresh.apply(e).unwrap();
        }
        assert_eq!(fresh.body().at(), s.body().at());
        assert_eq!(fresh.map(), s.map());
    }
}

#[test]
fn a_crossing_through_a_missing_door_is_a_contradiction() {
    let w = Arc::new(world::cycle(4).unwrap());
    let choice = Choice::new("knots-door", None).unwrap();
    let mut events: Vec<Event> = Vec::new();
    run(&w, &choice, None, &mut events);
    let i = events
        .iter()
        .position(|e| matches!(e, Event::Go { .. }))
        .unwrap();
    events[i] = Event::Go {
        door: 7,
        intent: clew::event::Intent::Explore,
    };
    let err = Timeline::from_events(w, choice.string(), events)
        .err()
        .unwrap();
    assert_eq!(err.index, i as u64);
}
