//! Snapshot tests: key states of the stepper rendered without a terminal, at
//! 120 × 40. Runs are fixed small scenarios, so every screen is deterministic.

use crate::tui_common as common;

use clew::event::Event;
use clew::tui::{Action, App, render_text};
use common::*;

const W: u16 = 120;
const H: u16 = 40;

fn screen(app: &App) -> String {
    render_text(app, W, H)
}

/// Steps forward until the last event applied satisfies `pred`.
fn forward_until(app: &mut App, pred: impl Fn(&Event) -> bool) {
    while !app.observer().last_event().is_some_and(&pred) {
        let before = app.position();
        app.update(Action::NextEvent);
        if app.position() == before {
            panic!("no such event in the run");
        }
    }
}

#[test]
fn knots_door_start() {
    let app = recorded(holes(), "knots-door", None);
    insta::assert_snapshot!("knots_door_start", screen(&app));
}

#[test]
fn knots_door_loop_augmentation() {
    let mut app = recorded(holes(), "knots-door", None);
    forward_until(&mut app, |e| matches!(e, Event::Loop { .. }));
    let text = screen(&app);
    assert!(text.contains("loop: e = "), "{text}");
    insta::assert_snapshot!("knots_door_loop", text);
}

#[test]
fn knots_door_robot_map_view() {
    let mut app = recorded(holes(), "knots-door", None);
    app.go_to_step(12);
    app.update(Action::ToggleView);
    insta::assert_snapshot!("knots_door_robot_view", screen(&app));
}

#[test]
fn knots_door_end() {
    let mut app = recorded(holes(), "knots-door", None);
    app.update(Action::End);
    let text = screen(&app);
    assert!(text.contains("U is empty"), "{text}");
    insta::assert_snapshot!("knots_door_end", text);
}

#[test]
fn help_overlay() {
    let mut app = recorded(cycle(5), "knots-door", None);
    app.update(Action::Forward);
    app.update(Action::Help);
    insta::assert_snapshot!("help", screen(&app));
}

#[test]
fn too_small_terminal_says_so() {
    let app = recorded(cycle(5), "knots-door", None);
    let text = render_text(&app, 60, 20);
    assert!(text.contains("too small"), "{text}");
    assert!(text.contains("60 × 20"), "{text}");
    // At the minimum size the panels are drawn.
    let text = render_text(&app, 80, 24);
    assert!(
        text.contains("Hypothesis") && text.contains("Senses"),
        "{text}"
    );
}

#[test]
fn circumference_rewind() {
    let mut app = recorded(holes(), "circumference", None);
    forward_until(&mut app, |e| matches!(e, Event::Loop { .. }));
    let text = screen(&app);
    assert!(text.contains("loop: e = "), "{text}");
    insta::assert_snapshot!("circumference_loop", text);
    // Step on until the robot picks string up.
    while !matches!(app.observer().last_event(), Some(Event::Rewind { .. })) {
        let before = app.position();
        app.update(Action::Forward);
        assert_ne!(app.position(), before, "no rewind in the run");
    }
    let text = screen(&app);
    assert!(text.contains("rewind by door"), "{text}");
    insta::assert_snapshot!("circumference_rewind", text);
}

/// Every registered algorithm can be stepped through and drawn at every step
/// of a small world, in both views, and the step counter is the crossing count.
#[test]
fn every_algorithm_renders_at_every_step() {
    for algo in clew::algo::ALGORITHMS {
        let length = algo.takes_length.then_some(2);
        for s in [holes(), cycle(4)] {
            let mut app = recorded(s, algo.name, length);
            let total = app.total();
            for k in 0..=total {
                assert_eq!(app.step(), k, "{}", algo.name);
                let text = screen(&app);
                assert!(
                    text.contains(&format!("step {k} / {total}")),
                    "{}: {text}",
                    algo.name
                );
                app.update(Action::ToggleView);
                let _ = screen(&app);
                app.update(Action::ToggleView);
                app.update(Action::Forward);
            }
            assert!(app.observer().activity().done, "{}", algo.name);
        }
    }
}

#[test]
fn fixed_epsilon_hypothesis_under_test() {
    let mut app = recorded(holes(), "fixed-epsilon", None);
    // Into a test path with at least two crossings, half walked.
    loop {
        app.update(Action::Forward);
        let act = app.observer().activity();
        if let Some(h) = &act.hypothesis
            && h.outcome.is_none()
            && h.path.len() >= 3
            && h.progress >= 1
        {
            break;
        }
        assert!(app.step() < app.total(), "no such test");
    }
    let text = screen(&app);
    assert!(text.contains("outcome  pending"), "{text}");
    assert!(text.contains("■"), "{text}");
    insta::assert_snapshot!("fixed_epsilon_testing", text);

    // The verdict of that test, in the panel and in the log.
    app.update(Action::NextEvent);
    let text = screen(&app);
    assert!(
        text.contains("rejected") || text.contains("confirmed"),
        "{text}"
    );
    insta::assert_snapshot!("fixed_epsilon_verdict", text);
}

#[test]
fn fixed_epsilon_confirmed_loop_augmentation() {
    let mut app = recorded(holes(), "fixed-epsilon", None);
    forward_until(&mut app, |e| matches!(e, Event::Loop { .. }));
    let text = screen(&app);
    assert!(text.contains("confirmed (case 3)"), "{text}");
    insta::assert_snapshot!("fixed_epsilon_confirmed", text);
}

#[test]
fn movable_epsilon_tour() {
    let mut app = recorded(holes(), "movable-epsilon", None);
    forward_until(&mut app, |e| matches!(e, Event::Reject { .. }));
    let text = screen(&app);
    assert!(text.contains("rejected"), "{text}");
    insta::assert_snapshot!("movable_epsilon_reject", text);
    app.update(Action::End);
    insta::assert_snapshot!("movable_epsilon_end", screen(&app));
}

/// Each kind of world is drawn at its own positions: a cycle on a circle,
/// given positions as given, parallel edges and self-loops, and an automatic
/// layout for a world given by its rotation only.
#[test]
fn world_layouts() {
    for (file, algo) in [
        ("scenarios/cycle-6.ron", "circumference"),
        ("scenarios/office.ron", "movable-epsilon"),
        ("scenarios/tree.ron", "knots-vertex"),
        ("scenarios/self-loop.ron", "knots-door"),
    ] {
        let s = clew::scenario::load(std::path::Path::new(file)).unwrap();
        let mut app = recorded(s, algo, None);
        app.go_to_step(app.total() / 2);
        let name = std::path::Path::new(file)
            .file_stem()
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        insta::assert_snapshot!(format!("layout_{name}"), screen(&app));
    }
}

/// The odd worlds (one room, parallel corridors, self-loops, a tree, the
/// Petersen graph) with every algorithm, finished or not: every step draws.
#[test]
fn odd_worlds_draw_at_every_step_with_every_algorithm() {
    for file in [
        "one-room",
        "parallel",
        "self-loop",
        "triangle-tail",
        "tree",
        "petersen",
    ] {
        let s =
            clew::scenario::load(std::path::Path::new(&format!("scenarios/{file}.ron"))).unwrap();
        for algo in clew::algo::ALGORITHMS {
            let choice =
                clew::algo::Choice::new(algo.name, algo.takes_length.then_some(3)).unwrap();
            let mut evs: Vec<Event> = Vec::new();
            let out = clew::run::run(&s.world, &choice, Some(20_000), &mut evs);
            let mut app = App::recorded(
                clew::tui::Run {
                    scenario: s.clone(),
                    choice,
                    max_crossings: Some(20_000),
                },
                evs,
                Some(out),
            );
            loop {
                for (w, h) in [(120, 40), (80, 24)] {
                    let text = render_text(&app, w, h);
                    assert!(text.contains("Senses"), "{file} {}", algo.name);
                }
                let before = app.position();
                app.update(Action::Forward);
                if app.position() == before {
                    break;
                }
            }
        }
    }
}

#[test]
fn the_smallest_screen_keeps_help_and_quit_on_the_key_line() {
    let app = recorded(holes(), "fixed-epsilon", None);
    let text = render_text(&app, 80, 24);
    let keys = text.lines().nth(22).unwrap();
    assert!(keys.contains("? help") && keys.contains("q quit"), "{keys}");
    insta::assert_snapshot!("smallest_screen", text);
}

/// Every golden trace opens in the stepper and draws at its start, middle
/// and end, the counter showing the trace's own crossing total.
#[test]
fn golden_traces_replay_in_the_stepper() {
    let mut seen = 0;
    for entry in std::fs::read_dir("traces").unwrap() {
        let path = entry.unwrap().path();
        if !path.to_string_lossy().ends_with(".ron") {
            continue;
        }
        seen += 1;
        let trace = clew::trace::load(&path).unwrap();
        let total = trace.summary.total as usize;
        let run = clew::tui::Run {
            scenario: trace.scenario().unwrap(),
            choice: trace.choice().unwrap(),
            max_crossings: trace.max_crossings,
        };
        let timeline = trace.timeline().unwrap();
        let mut app = App::replay(run, timeline, trace);
        assert_eq!(app.total(), total, "{}", path.display());
        for k in [0, total / 2, total] {
            app.go_to_step(k);
            let text = screen(&app);
            assert!(
                text.contains(&format!("step {k} / {total} ")),
                "{}: {text}",
                path.display()
            );
        }
    }
    assert!(seen > 0, "no golden traces under traces/");
}

/// Worked by hand: fixed-epsilon on the triangle. The string is tied at v0
/// pointing at door 0; e = (v0, 0) leads to an unknown v_u; the only other
/// half-edge (v0, 1) is hypothesis 1 of 1, "v_u is v0 entered by its door
/// 1", whose test path has no crossing and then the arrival door 1 of v0. No
/// string at v_u: rejected after 0 crossings (case 2), and v_u becomes v1.
#[test]
fn fixed_epsilon_on_the_triangle_by_hand() {
    let mut app = recorded(cycle(3), "fixed-epsilon", None);
    app.update(Action::NextEvent);
    assert!(matches!(
        app.observer().last_event(),
        Some(Event::Reject {
            case: clew::event::Case::WrongEnd,
            after: 0
        })
    ));
    assert_eq!(app.step(), 1);
    let text = screen(&app);
    for want in [
        "e  = (v0, 0) → v_u crossed",
        "h' 1 of 1 = (v0, 1): v_u is v0?",
        "path: no crossing → in by (v0, 1)",
        "outcome  rejected (case 2): no string / wrong door",
        "S  1 vertex · 0 edges",
        "U  1 half-edge",
        "e(v0,0) (v0,1)",
        "degree 2 · door 0 = entry door, clockwise",
        "tied end not here",
        "h1 of 1 = (v0, 1): no walk → in by (v0, 1)",
        "h1 = (v0, 1) rejected: no string, or",
        "explore        1",
    ] {
        assert!(text.contains(want), "missing {want:?} in\n{text}");
    }
    // Back at the start, the robot stands by the tied end.
    app.update(Action::Home);
    app.update(Action::Forward);
    app.update(Action::Back);
    assert_eq!(app.step(), 0);
    let body = app.observer().body();
    assert_eq!(body.tied_here(), Some(Some(0)));
}
