//! The replay engine on every algorithm: seeking anywhere lands on the state
//! a fresh observer reaches by applying the same events from the start, the
//! final map is the world's, and the costs are the run's.

use clew::algo::{ALGORITHMS, Choice};
use clew::event::Event;
use clew::iso::isomorphic;
use clew::replay::{Observer, Timeline};
use clew::run::run;
use clew::scenario::Spec;
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::sync::Arc;

fn specs() -> Vec<Spec> {
    [
        "Scenario(name: \"c7\", world: Cycle(n: 7), start: 2, start_port: 1)",
        "Scenario(name: \"l4\", world: Lattice(rows: 4, cols: 4))",
        "Scenario(name: \"h6\", world: Lattice(rows: 6, cols: 6, holes: 0.2, seed: 3))",
        "Scenario(name: \"multi\", world: Embedded(edges: [(0, 1), (1, 2), (2, 0), (0, 0), (1, 2)], \
         rotation: [[0, 3, 2, 3], [0, 1, 4], [1, 2, 4]]), start_port: 1)",
    ]
    .iter()
    .map(|t| clew::scenario::parse(t, "test").unwrap().spec)
    .collect()
}

fn choices() -> Vec<Choice> {
    ALGORITHMS
        .iter()
        .map(|a| Choice::new(a.name, a.takes_length.then_some(3)).unwrap())
        .collect()
}

/// Every part of the observer state the viewer shows.
fn assert_same(a: &Observer, b: &Observer, what: &str) {
    assert_eq!(a.applied(), b.applied(), "{what}: applied");
    assert_eq!(a.body().at(), b.body().at(), "{what}: vertex");
    assert_eq!(a.body().ref_port(), b.body().ref_port(), "{what}: ref port");
    assert_eq!(a.body().costs(), b.body().costs(), "{what}: costs");
    let (sa, sb) = (a.body().string(), b.body().string());
    assert_eq!(sa.laid(), sb.laid(), "{what}: string");
    assert_eq!(sa.tied(), sb.tied(), "{what}: tied end");
    assert_eq!(sa.free_end(), sb.free_end(), "{what}: free end");
    assert_eq!(sa.held(), sb.held(), "{what}: held");
    assert_eq!(sa.knots(), sb.knots(), "{what}: knots");
    assert_eq!(a.map(), b.map(), "{what}: map");
    assert_eq!(a.image(), b.image(), "{what}: image");
    assert_eq!(a.activity(), b.activity(), "{what}: activity");
    assert_eq!(a.last_event(), b.last_event(), "{what}: last event");
}

#[test]
fn seeking_anywhere_matches_applying_from_the_start() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for spec in specs() {
        let scenario = spec.build().unwrap();
        let w = &scenario.world;
        for choice in choices() {
            let what = format!("{} on {}", choice.label(), spec.name);
            let mut events: Vec<Event> = Vec::new();
            let out = run(w, &choice, None, &mut events);
            let t = Timeline::from_events(Arc::clone(w), choice.string(), events.clone())
                .unwrap_or_else(|c| panic!("{what}: {c}"));
            assert_eq!(t.head().body().costs(), out.costs, "{what}");
            assert_eq!(t.crossing_count() as u64, out.costs.total(), "{what}");
            assert_eq!(
                t.head().activity().hypotheses_tested,
                out.hypotheses,
                "{what}"
            );
            if out.correct() {
                assert!(t.head().activity().done, "{what}");
                isomorphic(t.head().map(), w.as_ref()).unwrap();
                // Each map vertex's image is where it lies in the world.
                let mut seen: Vec<_> = t.head().image().iter().map(|p| p.0).collect();
                seen.sort_unstable();
                seen.dedup();
                assert_eq!(seen.len(), w.n(), "{what}");
            }
            // Fresh observers at every step, compared with random seeks.
            let mut fresh = Observer::new(Arc::clone(w), choice.string());
            let mut states = vec![fresh.clone()];
            for e in &events {
                fresh.apply(e).unwrap();
                states.push(fresh.clone());
            }
            let mut cursor = t.at(0);
            for _ in 0..200 {
                let k = (rng.next_u64() % (events.len() as u64 + 1)) as usize;
                assert_same(&t.at(k), &states[k], &format!("{what}: at({k})"));
                t.seek(&mut cursor, k);
                assert_same(&cursor, &states[k], &format!("{what}: seek({k})"));
                t.seek(&mut cursor, k + 1);
                assert_same(
                    &cursor,
                    &states[(k + 1).min(events.len())],
                    &format!("{what}: step to {}", k + 1),
                );
            }
            for c in 0..=t.crossing_count() {
                assert_eq!(t.crossings_within(t.events_through_crossing(c)), c);
            }
            assert_eq!(t.events_through_crossing(t.crossing_count() + 5), t.len());
        }
    }
}

#[test]
fn next_and_prev_find_augmentations() {
    let spec = &specs()[2];
    let w = spec.build().unwrap().world;
    for choice in choices() {
        let mut events: Vec<Event> = Vec::new();
        run(&w, &choice, None, &mut events);
        let t = Timeline::from_events(Arc::clone(&w), choice.string(), events.clone()).unwrap();
        let marks: Vec<usize> = events
            .iter()
            .enumerate()
            .filter(|(_, e)| e.is_augmentation())
            .map(|(i, _)| i + 1)
            .collect();
        let mut at = 0;
        let mut forward = Vec::new();
        while let Some(next) = t.next_where(at, Event::is_augmentation) {
            forward.push(next);
            at = next;
        }
        assert_eq!(forward, marks);
        let mut back = Vec::new();
        let mut at = t.len() + 1;
        while let Some(prev) = t.prev_where(at, Event::is_augmentation) {
            back.push(prev);
            at = prev;
        }
        back.reverse();
        assert_eq!(back, marks);
    }
}

#[test]
fn checkpoints_stay_few_when_the_string_grows_with_the_run() {
    // A walk that lays string on every crossing: the state grows with the
    // run, so checkpoints must thin out instead of copying it every 2048
    // events.
    let w = Arc::new(clew::world::lattice(10, 10, &[true; 100]).unwrap());
    let mut t = Timeline::new(Arc::clone(&w), clew::body::StringLength::Unbounded);
    t.push(Event::Tie { door: None }).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let n = 200_000;
    for _ in 0..n {
        let d = t.head().body().degree() as u64;
        let door = (rng.next_u64() % d) as u32;
        t.push(Event::Go {
            door,
            intent: clew::event::Intent::Travel,
        })
        .unwrap();
    }
    // Spaced by half the state: the sum of the checkpoints' string lengths
    // stays within a few times the run.
    assert!(t.checkpoint_count() < n / 2048, "{}", t.checkpoint_count());
    let k = n / 3;
    let mut fresh = Observer::new(Arc::clone(&w), clew::body::StringLength::Unbounded);
    for e in t.events().iter(0..k) {
        fresh.apply(&e).unwrap();
    }
    assert_same(&t.at(k), &fresh, "long walk");
}

#[test]
fn an_event_after_done_is_a_contradiction() {
    let w = specs()[0].build().unwrap().world;
    let choice = choices()[0];
    let mut events: Vec<Event> = Vec::new();
    run(&w, &choice, None, &mut events);
    events.push(Event::Go {
        door: 0,
        intent: clew::event::Intent::Travel,
    });
    let err = Timeline::from_events(w, choice.string(), events.clone())
        .err()
        .unwrap();
    assert_eq!(err.index as usize, events.len() - 1);
}

#[test]
fn a_rejection_comes_after_as_many_validate_steps_as_it_says() {
    // The replayed hypothesis progress counts the test path's crossings; a
    // Reject names how many steps were walked: the two must agree.
    // `fixed-marker` also probes at v0 before it rejects (out and back,
    // tagged validate), so it counts more, never fewer; every other
    // algorithm agrees exactly.
    const PROBING: [&str; 1] = ["fixed-marker"];
    let mut seen = 0;
    let mut more: Vec<&str> = Vec::new();
    for spec in specs() {
        let w = spec.build().unwrap().world;
        for choice in choices() {
            let mut events: Vec<Event> = Vec::new();
            run(&w, &choice, None, &mut events);
            let mut obs: Observer<clew::store::Plain> =
                Observer::new(Arc::clone(&w), choice.string());
            for e in &events {
                obs.apply(e).unwrap();
                if let Event::Reject { after, .. } = e {
                    seen += 1;
                    let h = obs.activity().hypothesis.as_ref().unwrap();
                    let label = format!("{} on {}: {e:?}", choice.label(), spec.name);
                    if PROBING.contains(&choice.name()) {
                        assert!(h.progress >= *after, "{label}: {}", h.progress);
                        if h.progress > *after && !more.contains(&choice.name()) {
                            more.push(choice.name());
                        }
                    } else {
                        assert_eq!(h.progress, *after, "{label}");
                    }
                }
            }
        }
    }
    assert!(seen > 0, "no rejection in any run");
    // The exception is needed: it does probe in these runs.
    more.sort_unstable();
    let mut all = PROBING.to_vec();
    all.sort_unstable();
    assert_eq!(more, all);
}
