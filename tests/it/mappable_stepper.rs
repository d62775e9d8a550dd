//! The twin beside the world in the stepper (`clew compare W --algo A
//! --beside TWIN`): the same robot on a world and on its twin takes the
//! same actions and senses the same, step by step, to the end.

use crate::tui_common as common;

use clew::mappable::{Limits, Oracle, decide, twin_scenario};
use clew::tui::Screen;
use clew::tui::compare::{Compare, render_text};
use common::scenario;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

const K4: &str = "Scenario(name: \"K4\", world: Embedded(edges: [(0, 1), (0, 2), (0, 3), (1, 2), (2, 3), (3, 1)], rotation: [[0, 1, 2], [0, 5, 3], [1, 3, 4], [2, 4, 5]]))";

/// A recorded run that may stop (the tests' helper insists on a map).
fn stopping(s: clew::scenario::Scenario, algo: &str) -> clew::tui::App {
    let choice = clew::algo::Choice::new(algo, None).unwrap();
    let mut events = Vec::new();
    let out = clew::run::run(&s.world, &choice, None, &mut events);
    assert!(out.halt.is_some(), "{algo} stops on K4 and on its twin");
    clew::tui::App::recorded(
        clew::tui::Run {
            scenario: s,
            choice,
            max_crossings: None,
        },
        events,
        Some(out),
    )
}

#[test]
fn a_robot_steps_alike_on_k4_and_its_twin() {
    let w = scenario(K4);
    let answer = decide(&w.world, Oracle::FixedMarker, Limits::default()).unwrap();
    let twin = scenario(&twin_scenario("K4", "fixed-marker", &answer).unwrap());
    let mut c = Compare::new(stopping(w, "fixed-marker"), stopping(twin, "fixed-marker"));
    assert_eq!(c.side(0).total(), c.side(1).total());
    while c.side(0).step() < c.side(0).total() {
        c.key(KeyEvent::new(KeyCode::Right, KeyModifiers::NONE));
        assert_eq!(c.side(0).step(), c.side(1).step());
        assert_eq!(
            c.side(0).observer().last_event(),
            c.side(1).observer().last_event()
        );
    }
    let screen = render_text(&c, 160, 48);
    assert!(screen.contains("fixed-marker"), "{screen}");
}
