//! Nothing on the stepper's screen is cut off: every shipped scenario at the
//! five usual terminal sizes, with and without the pseudocode panel, at the
//! start, a middle step and the end. The Costs panel must show every number
//! in full, equal to the run's own costs (what `clew run` prints) and the
//! algorithm's bound; a status message must appear whole, wrapped or not.

use crate::tui_common as common;

use clew::algo::Choice;
use clew::event::{Costs, Event, Intent};
use clew::tui::{Action, App, Run, render_text};
use std::path::Path;

const SIZES: [(u16, u16); 5] = [(80, 24), (100, 30), (120, 40), (160, 50), (200, 60)];

/// Beyond this many crossings a scenario is run with movable-epsilon
/// instead of fixed-epsilon, to keep the test quick.
const FIXED_LIMIT: u64 = 400_000;

/// Every shipped scenario with a finished run of it in the stepper, and the
/// run's costs as `clew run` reports them.
fn shipped() -> Vec<(String, App, Costs, u64)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 10, "{paths:?}");
    paths
        .into_iter()
        .map(|path| {
            let scenario = clew::scenario::load(&path).unwrap();
            let mut choice = Choice::new("fixed-epsilon", None).unwrap();
            let mut events: Vec<Event> = Vec::new();
            let mut out = clew::run::run(&scenario.world, &choice, Some(FIXED_LIMIT), &mut events);
            if out.halt.is_some() {
                choice = Choice::new("movable-epsilon", None).unwrap();
                events.clear();
                out = clew::run::run(&scenario.world, &choice, None, &mut events);
            }
            assert!(out.correct(), "{}", path.display());
            let costs = out.costs;
            let world = &scenario.world;
            let bound = (choice.algorithm.bound_value)(world.n() as u64, world.m() as u64);
            let app = App::recorded(
                Run {
                    scenario,
                    choice,
                    max_crossings: None,
                },
                events,
                Some(out),
            );
            (path.display().to_string(), app, costs, bound)
        })
        .collect()
}

/// The text inside the panel whose top border carries `title`, row by row.
fn panel(screen: &str, title: &str) -> Option<Vec<String>> {
    let rows: Vec<Vec<char>> = screen.lines().map(|l| l.chars().collect()).collect();
    for (y, row) in rows.iter().enumerate() {
        let line: String = row.iter().collect();
        let Some(at) = line.find(&format!("┌ {title}")) else {
            continue;
        };
        let left = line[..at].chars().count();
        let right = (left + 1..row.len()).find(|&x| row[x] == '┐')?;
        let mut out = Vec::new();
        for r in &rows[y + 1..] {
            if r.get(left) == Some(&'└') {
                return Some(out);
            }
            out.push(r[left + 1..right.min(r.len())].iter().collect());
        }
    }
    None
}

/// The numbers after each label in the panel, in reading order.
fn number_after(words: &[&str], label: &[&str]) -> Option<u64> {
    let at = words.windows(label.len()).position(|w| w == label)?;
    words.get(at + label.len())?.parse().ok()
}

fn check_costs(screen: &str, bound: u64, want: &Costs, what: &str) {
    let rows = panel(screen, "Costs").unwrap_or_else(|| panic!("{what}: no Costs panel\n{screen}"));
    let text = rows.join(" ");
    let words: Vec<&str> = text.split_whitespace().collect();
    let got = |label: &[&str]| number_after(&words, label);
    assert_eq!(
        got(&["total"]),
        Some(want.total()),
        "{what}: total\n{screen}"
    );
    for i in Intent::ALL {
        assert_eq!(
            got(&[i.name()]),
            Some(want.get(i)),
            "{what}: {}\n{screen}",
            i.name()
        );
    }
    assert_eq!(got(&["bound", "≈"]), Some(bound), "{what}: bound\n{screen}");
}

/// The screen's text with borders and spaces taken out, row after row, so a
/// message wrapped over rows reads as one.
fn flat(screen: &str) -> String {
    screen
        .lines()
        .map(|l| l.trim_matches(|c: char| c == '│' || c.is_whitespace()))
        .collect::<String>()
        .replace(' ', "")
}

fn check_status(screen: &str, app: &App, what: &str) {
    if let Some(status) = app.status() {
        assert!(
            flat(screen).contains(&status.replace(' ', "")),
            "{what}: the status {status:?} is cut\n{screen}"
        );
    }
}

/// Every panel title and bottom-border note ends before its corner: a cut
/// one runs into it ("Pseudocode · clew's nu┐"). The world pane's own
/// title and legend are drawn by `world.rs` and left out here.
fn check_titles(screen: &str, what: &str) {
    for line in screen.lines() {
        let chars: Vec<char> = line.chars().collect();
        for (open, close) in [('┌', '┐'), ('└', '┘')] {
            let mut x = 0;
            while let Some(start) = (x..chars.len()).find(|&i| chars[i] == open) {
                let Some(end) = (start + 1..chars.len()).find(|&i| chars[i] == close) else {
                    break;
                };
                let seg: String = chars[start..=end].iter().collect();
                let world = seg.starts_with("┌ World") || seg.starts_with("└ R robot");
                assert!(
                    world || matches!(chars[end - 1], '─' | ' '),
                    "{what}: cut title {seg:?}\n{screen}"
                );
                x = end + 1;
            }
        }
    }
}

#[test]
fn every_cost_and_status_shows_whole_at_every_size() {
    for (name, mut app, costs, bound) in shipped() {
        let total = app.total();
        for step in [0, total / 2, total] {
            app.go_to_step(step);
            for code in [false, true] {
                if app.pseudocode_shown() != code {
                    app.update(Action::TogglePseudocode);
                }
                for (w, h) in SIZES {
                    let what = format!("{name} step {step} at {w}×{h}, pseudocode {code}");
                    let screen = render_text(&app, w, h);
                    let want = if step == total {
                        costs
                    } else {
                        app.observer().body().costs()
                    };
                    check_costs(&screen, bound, &want, &what);
                    check_status(&screen, &app, &what);
                    check_titles(&screen, &what);
                    let counter = format!("step {} / {} ", app.step(), app.total());
                    assert!(
                        screen.lines().next().unwrap().contains(&counter),
                        "{what}: {counter:?}\n{screen}"
                    );
                }
            }
        }
        // The longest messages the stepper gives: a save under a long path
        // and a go-to past the end.
        let dir = tempfile::tempdir().unwrap();
        let deep = dir
            .path()
            .join("a-rather-long-directory-name-for-the-traces-of-this-test");
        app.save_to(&deep);
        app.update(Action::Save);
        assert!(
            app.status().unwrap().starts_with("saved "),
            "{:?}",
            app.status()
        );
        for (w, h) in SIZES {
            check_status(
                &render_text(&app, w, h),
                &app,
                &format!("{name} save at {w}×{h}"),
            );
        }
        app.update(Action::GoTo);
        for d in [9, 9, 9, 9, 9, 9, 9] {
            app.update(Action::Digit(d));
        }
        app.update(Action::Submit);
        for (w, h) in SIZES {
            let screen = render_text(&app, w, h);
            check_status(&screen, &app, &format!("{name} go-to at {w}×{h}"));
            check_costs(&screen, bound, &costs, &format!("{name} go-to at {w}×{h}"));
        }
    }
}

/// The status check fails on a cut message: the old border title cut the
/// stepper's event-cap message at 80 columns.
#[test]
fn the_checks_see_a_cut_message_and_a_cut_title() {
    let cut = "┌ x ┐\n│ abc │\n└ the stepper stopped the run (use --max-cr ┘\n";
    assert!(
        !flat(cut).contains(&"the stepper stopped the run (use --max-crossings)".replace(' ', ""))
    );
    assert!(flat(cut).contains("thestepperstoppedtherun"));
    let titled = "┌ Costs ──┐┌ Pseudocode · clew's nu┐\n";
    assert!(std::panic::catch_unwind(|| check_titles(titled, "cut")).is_err());
    check_titles("┌ Costs ──┐┌ Pseudocode ┐\n", "whole");
}

/// The stepper's longest message, its event cap, at the smallest size.
#[test]
fn the_event_cap_message_wraps_whole() {
    let s = common::holes();
    let choice = Choice::new("fixed-epsilon", None).unwrap();
    let live = clew::run::spawn(std::sync::Arc::clone(&s.world), choice, None, 16);
    let mut app = App::live(
        Run {
            scenario: s,
            choice,
            max_crossings: None,
        },
        live,
    );
    app.cap_events(300);
    while app.running() {
        app.drain(std::time::Duration::from_millis(2));
    }
    assert!(app.status().unwrap().contains("clew run for the whole run"));
    for (w, h) in SIZES {
        let screen = render_text(&app, w, h);
        check_status(&screen, &app, &format!("cap at {w}×{h}"));
    }
}

/// The bar keeps its width whatever the step label says, so marks stay put
/// as the step number gains digits, and the legend keeps clear of the marks.
#[test]
fn timeline_marks_stay_put_and_apart_from_the_legend() {
    let mut app = common::recorded(common::holes(), "fixed-epsilon", None);
    let total = app.total();
    assert!(total >= 300, "{total}");
    for (w, h) in SIZES {
        let mut seen = None;
        for step in [0, 8, 12, 300, total] {
            app.go_to_step(step);
            for play in [false, true] {
                if app.playing() != play {
                    app.update(Action::TogglePlay);
                }
                let screen = render_text(&app, w, h);
                let lines: Vec<&str> = screen.lines().collect();
                let bar = lines.iter().position(|l| l.contains('▕')).unwrap();
                let end = lines[bar].chars().position(|c| c == '▏').unwrap();
                let marks: Vec<char> = lines[bar + 1].chars().collect();
                assert_eq!(
                    *seen.get_or_insert((end, marks.clone())),
                    (end, marks.clone()),
                    "{w}×{h} step {step}"
                );
                let legend = lines[bar + 1].find("L = loop").unwrap();
                let legend = lines[bar + 1][..legend].chars().count();
                assert!(legend >= end + 2, "{w}×{h}: {}", lines[bar + 1]);
                let last_mark = marks[..legend]
                    .iter()
                    .rposition(|c| !c.is_whitespace())
                    .unwrap_or(0);
                assert!(
                    last_mark < end && last_mark + 2 < legend,
                    "{}",
                    lines[bar + 1]
                );
            }
        }
        app.update(Action::TogglePlay);
        if app.playing() {
            app.update(Action::TogglePlay);
        }
    }
}

/// The help scrolls to its last line at the smallest size, and a wrapped
/// key description keeps the key column's indent.
#[test]
fn help_scrolls_to_its_end_and_keeps_its_indent() {
    let mut app = common::recorded(common::cycle(5), "fixed-epsilon", None);
    app.update(Action::Help);
    let first = render_text(&app, 80, 24);
    assert!(first.contains("lines 1-"), "{first}");
    for _ in 0..20 {
        app.update(Action::HelpScroll(10));
    }
    let last = render_text(&app, 80, 24);
    assert!(
        last.contains("numbered clockwise from the door it came in by."),
        "{last}"
    );
    let range = |screen: &str| -> (usize, usize) {
        let at = screen.rfind("lines ").unwrap();
        let words: Vec<&str> = screen[at..].split_whitespace().collect();
        let (_, to) = words[1].split_once('-').unwrap();
        (to.parse().unwrap(), words[3].parse().unwrap())
    };
    let (shown, of) = range(&last);
    assert_eq!(shown, of, "{last}");
    app.update(Action::HelpScroll(-1000));
    assert_eq!(render_text(&app, 80, 24), first);
    // The save key's text wraps under its own column.
    let at = first.lines().position(|l| l.contains(" s  ")).unwrap();
    let next = first.lines().nth(at + 1).unwrap();
    let text = next.trim_start_matches(['│', ' ']);
    let indent = next.chars().count() - text.chars().count();
    let key_line = first.lines().nth(at).unwrap();
    let column = key_line.chars().count()
        - key_line
            .trim_start_matches(['│', ' '])
            .trim_start_matches('s')
            .trim_start()
            .chars()
            .count();
    assert_eq!(indent, column, "{key_line}\n{next}");
    for want in ["h' is the hypothesis", "z and Z", "i N Enter", "mouse"] {
        let all: String = (0..6)
            .map(|i| {
                let mut a = common::recorded(common::cycle(5), "fixed-epsilon", None);
                a.update(Action::Help);
                a.update(Action::HelpScroll(i * 10));
                render_text(&a, 80, 24)
            })
            .collect();
        assert!(all.contains(want), "{want}");
    }
}
