//! The pseudocode panel: every event of every algorithm maps to a line of its
//! listing (or, for the few physical events no line describes, to none), the
//! paper's numbering is where it should be, and the panel draws.

use crate::tui_common as common;

use clew::algo::{ALGORITHMS, Choice};
use clew::event::{Event, Intent};
use clew::replay::Observer;
use clew::replay::pseudocode::{self, Span};
use clew::tui::{Action, render_text};
use common::*;
use std::sync::Arc;

fn choice(name: &str) -> Choice {
    let length = ALGORITHMS
        .iter()
        .find(|a| a.name == name)
        .and_then(|a| a.takes_length.then_some(3));
    Choice::new(name, length).unwrap()
}

/// (event, span) for every prefix of a run of `name` on the holes lattice.
fn spans(name: &str) -> Vec<(Event, Option<Span>)> {
    spans_on(holes(), choice(name))
}

/// The shipped 10 × 10 lattice with holes: it has dead ends, cycles of every
/// length the string can close, and tours with a 6-edge string.
fn spans_on(s: clew::scenario::Scenario, c: Choice) -> Vec<(Event, Option<Span>)> {
    let name = c.name();
    let (events, _) = events(&s, &c);
    let mut obs = Observer::new(Arc::clone(&s.world), c.string());
    let mut out = Vec::new();
    for i in 0..events.len() {
        obs.apply(&events[i]).unwrap();
        out.push((
            events[i].clone(),
            pseudocode::current(name, &events[..=i], &obs),
        ));
    }
    out
}

#[test]
fn every_narration_event_of_every_algorithm_has_a_line_of_its_listing() {
    for a in ALGORITHMS {
        let listing = pseudocode::listing(a.name);
        let numbers: Vec<u8> = listing.rows.iter().filter_map(|r| r.number).collect();
        for (event, span) in spans(a.name) {
            if !event.is_physical() || event.is_crossing() {
                let span = span.unwrap_or_else(|| panic!("{}: no line for {event:?}", a.name));
                assert!(
                    numbers.contains(&span.first) && numbers.contains(&span.last),
                    "{}: {span:?} is not in its listing",
                    a.name
                );
            }
        }
    }
}

fn line_of(name: &str, pred: impl Fn(&Event) -> bool) -> Vec<Option<Span>> {
    spans(name)
        .into_iter()
        .filter(|(e, _)| pred(e))
        .map(|(_, s)| s)
        .collect()
}

fn one(k: u8) -> Option<Span> {
    Some(Span { first: k, last: k })
}

#[test]
fn algorithm_1_lines_follow_the_events() {
    let f = "fixed-epsilon";
    assert!(
        line_of(f, |e| matches!(e, Event::Explore { .. }))
            .iter()
            .all(|s| *s == one(4))
    );
    assert!(
        line_of(f, |e| matches!(e, Event::Test { .. }))
            .iter()
            .all(|s| *s == Some(Span { first: 6, last: 7 }))
    );
    assert!(
        line_of(f, |e| matches!(
            e,
            Event::Go {
                intent: Intent::Validate,
                ..
            }
        ))
        .iter()
        .all(|s| *s == one(8))
    );
    assert!(
        line_of(f, |e| matches!(e, Event::Reject { .. }))
            .iter()
            .all(|s| *s == one(10))
    );
    assert!(
        line_of(f, |e| matches!(
            e,
            Event::Go {
                intent: Intent::Retrace,
                ..
            }
        ))
        .iter()
        .all(|s| *s == one(11))
    );
    assert!(
        line_of(f, |e| matches!(e, Event::Loop { .. }))
            .iter()
            .all(|s| *s == one(16))
    );
    assert!(
        line_of(f, |e| matches!(e, Event::NonLoop { .. }))
            .iter()
            .all(|s| *s == one(18))
    );
    assert_eq!(line_of(f, |e| matches!(e, Event::Done)), vec![one(19)]);
}

#[test]
fn algorithm_3_rewinds_after_a_loop_on_line_12_and_after_a_new_vertex_on_line_8() {
    let s = clew::scenario::load(std::path::Path::new("scenarios/holes-10x10.ron")).unwrap();
    let all = spans_on(s, choice("circumference"));
    let mut last_aug = None;
    let mut seen = (false, false);
    for (e, s) in &all {
        if e.is_augmentation() {
            last_aug = Some(e.clone());
        }
        if matches!(e, Event::Rewind { .. }) {
            match last_aug {
                Some(Event::Loop { .. }) => {
                    assert_eq!(*s, one(12));
                    seen.0 = true;
                }
                _ => {
                    assert_eq!(*s, Some(Span { first: 7, last: 8 }));
                    seen.1 = true;
                }
            }
        }
    }
    assert!(seen.0 && seen.1, "the run has both kinds of rewind");
}

#[test]
fn algorithm_4_tells_the_tour_from_the_search_along_the_string() {
    let s = clew::scenario::load(std::path::Path::new("scenarios/holes-10x10.ron")).unwrap();
    let all = spans_on(s, Choice::new("bounded", Some(6)).unwrap());
    let tour = all
        .iter()
        .filter(|(_, s)| *s == Some(Span { first: 6, last: 7 }))
        .count();
    let along = all
        .iter()
        .filter(|(_, s)| {
            *s == Some(Span {
                first: 10,
                last: 11,
            })
        })
        .count();
    assert!(tour > 0 && along > 0, "tour {tour}, along {along}");
}

#[test]
fn the_panel_shows_the_listing_with_the_current_line() {
    let mut app = recorded(holes(), "fixed-epsilon", None);
    app.update(Action::TogglePseudocode);
    while !matches!(app.observer().last_event(), Some(Event::Test { .. })) {
        app.update(Action::NextEvent);
        app.update(Action::Forward);
    }
    let text = render_text(&app, 120, 40);
    assert!(text.contains("Algorithm 1"), "{text}");
    assert!(text.contains("lines 6-7"), "{text}");
    insta::assert_snapshot!("pseudocode_fixed_epsilon", text);
}

#[test]
fn the_panel_draws_for_every_algorithm_at_every_size() {
    for a in ALGORITHMS {
        let length = a.takes_length.then_some(3);
        let mut app = recorded(holes(), a.name, length);
        app.update(Action::TogglePseudocode);
        for _ in 0..5 {
            app.update(Action::NextAugmentation);
        }
        for (w, h) in [(80, 24), (120, 40), (200, 60)] {
            let text = render_text(&app, w, h);
            assert!(text.contains("Pseudocode"), "{}: {text}", a.name);
            assert!(text.contains(" line"), "{}: {text}", a.name);
        }
        app.update(Action::TogglePseudocode);
        assert!(!render_text(&app, 120, 40).contains("Pseudocode"));
    }
}

/// `fixed-marker` on Petersen defers doors it cannot place and probes at
/// v0: the deferral is line 10 (and so is the way back to v_k after it),
/// probes past the test path lines 7-8, the walk of the path line 6.
#[test]
fn fixed_marker_lines_follow_the_events() {
    let petersen = clew::scenario::load(std::path::Path::new("scenarios/petersen.ron")).unwrap();
    let spans = spans_on(petersen, choice("fixed-marker"));
    let defers: Vec<usize> = (0..spans.len())
        .filter(|&i| matches!(spans[i].0, Event::Defer { .. }))
        .collect();
    assert!(!defers.is_empty(), "Petersen makes fixed-marker defer");
    for &i in &defers {
        assert_eq!(spans[i].1, one(10));
        // The crossings back to v_k right after a deferral.
        let back = spans[i + 1..].iter().take_while(|(e, _)| {
            matches!(
                e,
                Event::Go {
                    intent: Intent::Retrace,
                    ..
                }
            )
        });
        for (_, s) in back {
            assert_eq!(*s, one(10));
        }
    }
    let (mut walked, mut probed) = (0, 0);
    for (e, s) in &spans {
        if matches!(
            e,
            Event::Go {
                intent: Intent::Validate,
                ..
            }
        ) {
            match s {
                s if *s == one(6) => walked += 1,
                Some(Span { first: 7, last: 8 }) => probed += 1,
                other => panic!("a validate crossing on {other:?}"),
            }
        }
    }
    assert!(walked > 0 && probed > 0, "{walked} {probed}");
    assert!(
        spans
            .iter()
            .filter(|(e, _)| matches!(e, Event::Confirm))
            .all(|(_, s)| *s == one(9))
    );
}
