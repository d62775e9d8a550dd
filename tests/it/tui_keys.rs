//! Scripted sessions: key sequences fed to `App::update`, checked against
//! the run itself (the step is the crossing count, and any step reached by
//! seeking equals the same step reached from the start).

use crate::tui_common as common;

use clew::event::Event;
use clew::replay::Observer;
use clew::tui::action::for_key;
use clew::tui::app::Mode;
use clew::tui::{Action, App, View};
use common::*;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use std::sync::Arc;
use std::time::Duration;

fn key(code: KeyCode) -> KeyEvent {
    KeyEvent::new(code, KeyModifiers::NONE)
}

/// Feeds keys through the real key map.
fn press(app: &mut App, keys: &[KeyCode]) {
    for &k in keys {
        if let Some(a) = for_key(key(k), app.mode(), app.help_shown()) {
            app.update(a);
        }
    }
}

/// The observer state at `app`'s position, rebuilt from the start.
fn fresh(app: &App) -> Observer {
    let s = &app.timeline().head();
    let mut o = Observer::new(Arc::clone(s.world()), s.body().string().length());
    for e in app.timeline().events().iter(0..app.position()) {
        o.apply(&e).unwrap();
    }
    o
}

fn assert_consistent(app: &App) {
    let o = fresh(app);
    let obs = app.observer();
    assert_eq!(obs.applied() as usize, app.position());
    assert_eq!(obs.body().costs().total() as usize, app.step());
    assert_eq!(o.body().at(), obs.body().at());
    assert_eq!(o.map(), obs.map());
    assert_eq!(o.body().costs(), obs.body().costs());
}

#[test]
fn keys_step_jump_and_go_to() {
    let mut app = recorded(holes(), "knots-door", None);
    let total = app.total();
    assert_eq!(total as u64, app.timeline().head().body().costs().total());
    assert_eq!(app.step(), 0);

    press(
        &mut app,
        &[KeyCode::Right, KeyCode::Char('l'), KeyCode::Right],
    );
    assert_eq!(app.step(), 3);
    assert_consistent(&app);
    // Step k stands just before crossing k + 1.
    assert!(app.timeline().events().is_crossing(app.position()));

    press(&mut app, &[KeyCode::Left]);
    assert_eq!(app.step(), 2);
    assert_consistent(&app);

    press(
        &mut app,
        &[
            KeyCode::Char('g'),
            KeyCode::Char('1'),
            KeyCode::Char('7'),
            KeyCode::Backspace,
            KeyCode::Char('5'),
        ],
    );
    assert_eq!(app.mode(), &Mode::GoTo("15".into()));
    press(&mut app, &[KeyCode::Enter]);
    assert_eq!(app.mode(), &Mode::Normal);
    assert_eq!(app.step(), 15);
    assert_consistent(&app);

    // } lands just after an augmentation, { on the one before.
    press(&mut app, &[KeyCode::Char('}')]);
    let after = app.position();
    assert!(app.observer().last_event().unwrap().is_augmentation());
    assert!(app.step() >= 15);
    press(&mut app, &[KeyCode::Char('{')]);
    assert!(app.position() < after);
    assert!(app.observer().last_event().unwrap().is_augmentation());
    assert_consistent(&app);

    press(&mut app, &[KeyCode::Char(']')]);
    let e = app.observer().last_event().unwrap().clone();
    assert!(
        e.is_augmentation() || matches!(e, Event::Reject { .. } | Event::Confirm | Event::Done)
    );

    press(&mut app, &[KeyCode::End]);
    assert_eq!(app.step(), total);
    assert!(app.observer().activity().done);
    press(&mut app, &[KeyCode::Right]);
    assert_eq!(app.step(), total, "no step past the end");
    press(&mut app, &[KeyCode::Home]);
    assert_eq!(app.step(), 0);
    // Step 0 holds what comes before the first crossing, up to it.
    let start = app.position();
    assert!(start > 0 && app.timeline().events().is_crossing(start));
    press(&mut app, &[KeyCode::Left]);
    assert_eq!(app.position(), start, "no step before the start");

    // Going past the end goes to the end and says so.
    press(
        &mut app,
        &[
            KeyCode::Char('g'),
            KeyCode::Char('9'),
            KeyCode::Char('9'),
            KeyCode::Char('9'),
            KeyCode::Enter,
        ],
    );
    assert_eq!(app.step(), total);
    assert!(app.status().unwrap().contains("crossings"));
    // Esc cancels a step number.
    press(
        &mut app,
        &[KeyCode::Char('g'), KeyCode::Char('3'), KeyCode::Esc],
    );
    assert_eq!(app.mode(), &Mode::Normal);
    assert_eq!(app.step(), total);
    assert!(!app.quitting());
}

#[test]
fn every_step_matches_a_replay_from_the_start() {
    let mut app = recorded(cycle(6), "knots-door", None);
    let total = app.total();
    for k in 0..=total {
        assert_eq!(app.step(), k);
        assert_consistent(&app);
        app.update(Action::Forward);
    }
    for k in (0..total).rev() {
        app.update(Action::Back);
        assert_eq!(app.step(), k);
        assert_consistent(&app);
    }
}

#[test]
fn play_speed_view_help_and_quit() {
    let mut app = recorded(holes(), "knots-door", None);
    let start = app.speed();
    press(&mut app, &[KeyCode::Char('+'), KeyCode::Char('+')]);
    assert!(app.speed() > start);
    press(&mut app, &[KeyCode::Char('-')]);
    let speed = app.speed() as usize;
    press(&mut app, &[KeyCode::Char(' ')]);
    assert!(app.playing());
    app.tick(Duration::from_secs(1));
    assert_eq!(app.step(), speed, "one second plays `speed` crossings");
    assert_consistent(&app);
    // A long tick never runs past the end, and playback stops there.
    for _ in 0..100 {
        app.tick(Duration::from_secs(1));
    }
    assert_eq!(app.step(), app.total());
    assert!(!app.playing());
    // Top speed goes through the whole run in one frame.
    press(&mut app, &[KeyCode::Home]);
    for _ in 0..20 {
        press(&mut app, &[KeyCode::Char('+')]);
    }
    assert_eq!(app.speed(), 100_000);
    press(&mut app, &[KeyCode::Char(' ')]);
    app.tick(Duration::from_millis(20));
    assert_eq!(app.step(), app.total());

    press(&mut app, &[KeyCode::Tab]);
    assert_eq!(app.view(), View::Robot);
    press(&mut app, &[KeyCode::Tab]);
    assert_eq!(app.view(), View::Truth);

    press(&mut app, &[KeyCode::Char('?')]);
    assert!(app.help_shown());
    press(&mut app, &[KeyCode::Esc]);
    assert!(
        !app.help_shown() && !app.quitting(),
        "Esc closes the help first"
    );
    press(&mut app, &[KeyCode::Char('q')]);
    assert!(app.quitting());

    let mut app = recorded(cycle(3), "knots-door", None);
    let ctrl_c = KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL);
    app.update(for_key(ctrl_c, app.mode(), false).unwrap());
    assert!(app.quitting(), "Ctrl-C quits");
}

/// Turning a vertex's port numbering changes nothing the robot can sense, so
/// nothing on screen may change: not the senses, not the log, not the sets.
#[test]
fn the_screen_is_invariant_under_port_rotation() {
    let base = holes();
    let mut twin = base.clone();
    let w = &base.world;
    let mut rotated = (**w).clone();
    for v in 0..w.n() {
        rotated = rotated.rotated(v, v % w.degree(v).max(1));
    }
    twin.world = Arc::new(rotated);
    let mut a = recorded(base, "knots-door", None);
    let mut b = recorded(twin, "knots-door", None);
    assert_eq!(a.total(), b.total());
    for k in [0, 1, 5, 13, 22, a.total()] {
        a.go_to_step(k);
        b.go_to_step(k);
        assert_eq!(
            clew::tui::render_text(&a, 120, 40),
            clew::tui::render_text(&b, 120, 40),
            "step {k}"
        );
    }
}

/// A live run: events arrive while the viewer stays where it is; once the
/// run ends the stepper has every crossing and the run's outcome.
#[test]
fn a_live_run_fills_the_timeline_while_the_viewer_stands_still() {
    let s = holes();
    let choice = clew::algo::Choice::new("movable-epsilon", None).unwrap();
    let (_, expected) = events(&s, &choice);
    let live = clew::run::spawn(Arc::clone(&s.world), choice, None, 64);
    let mut app = App::live(
        clew::tui::Run {
            scenario: s,
            choice,
            max_crossings: None,
        },
        live,
    );
    assert!(app.running());
    app.update(Action::Forward);
    let mut rounds = 0;
    while app.running() {
        app.drain(Duration::from_millis(2));
        rounds += 1;
        assert!(rounds < 1_000_000, "the run never ended");
    }
    assert!(app.step() <= 1, "the viewer did not move by itself");
    assert_eq!(app.total() as u64, expected.costs.total());
    assert!(
        app.status().unwrap().contains("complete"),
        "{:?}",
        app.status()
    );
    app.update(Action::End);
    assert_eq!(app.observer().body().costs(), expected.costs);
    assert!(app.observer().activity().done);
    let text = clew::tui::render_text(&app, 120, 40);
    assert!(!text.contains('…'), "a finished run shows no …");
}

#[test]
fn a_live_run_stopped_by_max_crossings_says_so() {
    let s = holes();
    let choice = clew::algo::Choice::new("fixed-epsilon", None).unwrap();
    let live = clew::run::spawn(Arc::clone(&s.world), choice, Some(50), 64);
    let mut app = App::live(
        clew::tui::Run {
            scenario: s,
            choice,
            max_crossings: Some(50),
        },
        live,
    );
    while app.running() {
        app.drain(Duration::from_millis(2));
    }
    assert_eq!(app.total(), 50);
    assert!(
        app.status().unwrap().contains("50 crossings"),
        "{:?}",
        app.status()
    );
}

/// A stepper opened on a checked timeline (as `clew replay` does) shows the
/// same screens and jumps as one fed the events one by one.
#[test]
fn a_timeline_opens_like_the_run_it_records() {
    let s = holes();
    let choice = clew::algo::Choice::new("fixed-epsilon", None).unwrap();
    let (evs, _) = events(&s, &choice);
    let run = || clew::tui::Run {
        scenario: s.clone(),
        choice,
        max_crossings: None,
    };
    let mut a = App::recorded(run(), evs.clone(), None);
    let timeline =
        clew::replay::Timeline::from_events(Arc::clone(&s.world), choice.string(), evs).unwrap();
    let mut b = App::from_timeline(run(), timeline);
    for action in [
        Action::Forward,
        Action::NextEvent,
        Action::NextEvent,
        Action::NextAugmentation,
        Action::Forward,
        Action::PrevEvent,
        Action::End,
        Action::PrevAugmentation,
    ] {
        a.update(action);
        b.update(action);
        assert_eq!(a.position(), b.position(), "{action:?}");
        assert_eq!(
            clew::tui::render_text(&a, 120, 40),
            clew::tui::render_text(&b, 120, 40)
        );
    }
}

/// `s` writes a trace under the save directory with a fresh name, never over
/// an existing file; the trace replays to the same screens.
#[test]
fn save_writes_a_trace_that_replays_to_the_same_screen() {
    let dir = tempfile::tempdir().unwrap();
    let mut app = recorded(holes(), "fixed-epsilon", None);
    app.save_to(dir.path());
    app.go_to_step(40);
    press(&mut app, &[KeyCode::Char('s')]);
    let status = app.status().unwrap().to_string();
    assert!(status.starts_with("saved "), "{status}");
    let first = app.save_now().unwrap();
    let files: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(files.len(), 2, "a second save takes a new name");
    let name = first.file_name().unwrap().to_str().unwrap();
    assert!(name.starts_with("holes-5x5-fixed-epsilon-"), "{name}");
    assert!(name.ends_with(".ron"), "{name}");

    let trace = clew::trace::load(&first).unwrap();
    assert_eq!(trace.events, app.timeline().events().to_vec());
    assert_eq!(trace.summary.total, app.total() as u64);
    let run = clew::tui::Run {
        scenario: trace.scenario().unwrap(),
        choice: trace.choice().unwrap(),
        max_crossings: trace.max_crossings,
    };
    let timeline = trace.timeline().unwrap();
    let mut replayed = App::replay(run, timeline, trace);
    replayed.go_to_step(40);
    let a = clew::tui::render_text(&app, 120, 40);
    let b = clew::tui::render_text(&replayed, 120, 40);
    // The same screen but for the status line along the bottom border.
    let body = |t: &str| t.lines().take(39).collect::<Vec<_>>().join("\n");
    assert_eq!(body(&a), body(&b));

    // A replayed trace saves again, events and all.
    replayed.save_to(dir.path());
    let again = replayed.save_now().unwrap();
    assert_eq!(
        clew::trace::load(&again).unwrap().events,
        app.timeline().events().to_vec()
    );
}

#[test]
fn a_live_run_is_saved_only_once_it_has_ended() {
    let s = holes();
    let choice = clew::algo::Choice::new("knots-door", None).unwrap();
    // A tiny buffer keeps the run going until the viewer drains it.
    let live = clew::run::spawn(Arc::clone(&s.world), choice, None, 1);
    let dir = tempfile::tempdir().unwrap();
    let mut app = App::live(
        clew::tui::Run {
            scenario: s,
            choice,
            max_crossings: None,
        },
        live,
    );
    app.save_to(dir.path());
    assert!(app.running());
    let err = app.save_now().unwrap_err();
    assert!(err.contains("still going"), "{err}");
    while app.running() {
        app.drain(Duration::from_millis(2));
    }
    let path = app.save_now().unwrap();
    let trace = clew::trace::load(&path).unwrap();
    assert!(trace.summary.correct);
    assert_eq!(trace.events, app.timeline().events().to_vec());
}

/// A run too long to keep is stopped at the cap, says so, and what was
/// taken still saves as a trace that adds up and replays.
#[test]
fn a_live_run_beyond_the_event_cap_is_stopped_and_still_saves() {
    let s = holes();
    let choice = clew::algo::Choice::new("fixed-epsilon", None).unwrap();
    let live = clew::run::spawn(Arc::clone(&s.world), choice, None, 16);
    let mut app = App::live(
        clew::tui::Run {
            scenario: s,
            choice,
            max_crossings: None,
        },
        live,
    );
    app.cap_events(300);
    while app.running() {
        app.drain(Duration::from_millis(2));
    }
    assert_eq!(app.timeline().len(), 300);
    assert!(
        app.status().unwrap().contains("stopped the run"),
        "{:?}",
        app.status()
    );
    let dir = tempfile::tempdir().unwrap();
    app.save_to(dir.path());
    let path = app.save_now().unwrap();
    let trace = clew::trace::load(&path).unwrap();
    assert_eq!(trace.events.len(), 300);
    assert_eq!(trace.summary.total as usize, app.total());
    assert!(!trace.summary.correct);
    trace.timeline().unwrap();
    assert_eq!(
        clew::trace::verify(&trace).unwrap(),
        clew::trace::Verdict::Identical,
        "the rerun stops where the viewer stopped"
    );
}

/// A live run opens at step 0 as a replay does: with what happened before the
/// first crossing (the tie, the first e) already on screen.
#[test]
fn a_live_run_opens_at_step_zero_like_a_replay() {
    let s = holes();
    let choice = clew::algo::Choice::new("movable-epsilon", None).unwrap();
    let (expected, _) = events(&s, &choice);
    let replay = App::recorded(
        clew::tui::Run {
            scenario: s.clone(),
            choice,
            max_crossings: None,
        },
        expected,
        None,
    );
    let live = clew::run::spawn(Arc::clone(&s.world), choice, None, 64);
    let mut app = App::live(
        clew::tui::Run {
            scenario: s,
            choice,
            max_crossings: None,
        },
        live,
    );
    while app.running() {
        app.drain(Duration::from_millis(2));
    }
    assert_eq!(app.step(), 0);
    assert_eq!(app.position(), replay.position());
    assert!(
        app.observer().activity().e.is_some(),
        "the first e is shown at step 0"
    );
}

/// A replay of a file is that file already: `s` says so and writes nothing,
/// and `S` does not either; the title names the file.
#[test]
fn a_replay_of_a_file_is_not_saved_again() {
    let dir = tempfile::tempdir().unwrap();
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("traces/knots-door-cycle-5.ron");
    let trace = clew::trace::load(&file).unwrap();
    let run = clew::tui::Run {
        scenario: trace.scenario().unwrap(),
        choice: trace.choice().unwrap(),
        max_crossings: trace.max_crossings,
    };
    let timeline = trace.timeline().unwrap();
    let mut app = App::replay(run, timeline, trace);
    app.replaying(&file);
    app.save_to(dir.path());
    for key in ['s', 'S'] {
        press(&mut app, &[KeyCode::Char(key)]);
        let status = app.status().unwrap();
        assert_eq!(
            status,
            format!(
                "this is {} already (clew replay opens it again)",
                file.display()
            )
        );
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    let screen = clew::tui::render_text(&app, 200, 40);
    assert!(
        screen.lines().next().unwrap().contains("replay of "),
        "{screen}"
    );
}

/// `S` saves gzipped, `s` plain, both into the save directory.
#[test]
fn shift_s_saves_gzipped() {
    let dir = tempfile::tempdir().unwrap();
    let mut app = recorded(holes(), "fixed-epsilon", None);
    app.save_to(dir.path());
    press(&mut app, &[KeyCode::Char('S')]);
    let status = app.status().unwrap().to_string();
    let path = status.split_whitespace().nth(1).unwrap();
    assert!(path.ends_with(".ron.gz"), "{status}");
    let trace = clew::trace::load(std::path::Path::new(path)).unwrap();
    assert_eq!(trace.events, app.timeline().events().to_vec());
    press(&mut app, &[KeyCode::Char('s')]);
    assert!(
        app.status()
            .unwrap()
            .split_whitespace()
            .nth(1)
            .unwrap()
            .ends_with(".ron")
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}
