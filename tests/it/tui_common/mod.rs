//! Shared helpers for the stepper's tests.
#![allow(dead_code)]

use clew::algo::Choice;
use clew::event::Event;
use clew::run::run;
use clew::scenario::{Scenario, parse};
use clew::tui::{App, Run};

pub fn scenario(text: &str) -> Scenario {
    parse(text, "test").unwrap()
}

/// A small lattice with holes, fixed by its seed.
pub fn holes() -> Scenario {
    scenario(
        r#"Scenario(name: "holes-5x5", world: Lattice(rows: 5, cols: 5, holes: 0.2, seed: 3))"#,
    )
}

pub fn cycle(n: usize) -> Scenario {
    scenario(&format!(
        r#"Scenario(name: "cycle-{n}", world: Cycle(n: {n}))"#
    ))
}

/// The run's events and outcome, checked correct.
pub fn events(s: &Scenario, choice: &Choice) -> (Vec<Event>, clew::run::Outcome) {
    let mut events: Vec<Event> = Vec::new();
    let out = run(&s.world, choice, None, &mut events);
    assert!(out.correct(), "{:?} {:?}", out.halt, out.check);
    (events, out)
}

/// A finished run opened in the stepper.
pub fn recorded(s: Scenario, algo: &str, length: Option<u32>) -> App {
    let choice = Choice::new(algo, length).unwrap();
    let (events, out) = events(&s, &choice);
    App::recorded(
        Run {
            scenario: s,
            choice,
            max_crossings: None,
        },
        events,
        Some(out),
    )
}

/// A mouse event with no modifier.
pub fn mouse(
    kind: ratatui::crossterm::event::MouseEventKind,
    column: u16,
    row: u16,
) -> ratatui::crossterm::event::MouseEvent {
    ratatui::crossterm::event::MouseEvent {
        kind,
        column,
        row,
        modifiers: ratatui::crossterm::event::KeyModifiers::NONE,
    }
}
