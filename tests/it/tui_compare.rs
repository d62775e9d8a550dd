//! `clew compare`: two runs side by side. Scripted keys move both sides as
//! documented (crossings together, augmentations aligned by count), the
//! screen shows both costs and their ratio, and it draws for every algorithm.

use crate::tui_common as common;

use clew::algo::ALGORITHMS;
use clew::tui::compare::{Compare, render_text};
use clew::tui::{Action, App, Screen};
use common::*;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

fn compare(a: &str, b: &str) -> Compare {
    let length = |n: &str| {
        ALGORITHMS
            .iter()
            .any(|x| x.name == n && x.takes_length)
            .then_some(3)
    };
    Compare::new(
        recorded(holes(), a, length(a)),
        recorded(holes(), b, length(b)),
    )
}

fn press(c: &mut Compare, keys: &[KeyCode]) {
    for &k in keys {
        c.key(KeyEvent::new(k, KeyModifiers::NONE));
    }
}

fn augmentations(app: &App) -> u64 {
    app.observer().activity().augmentations
}

#[test]
fn keys_step_both_sides_by_crossing_and_align_them_by_augmentation_count() {
    let mut c = compare("fixed-epsilon", "movable-epsilon");
    press(&mut c, &[KeyCode::Right, KeyCode::Right, KeyCode::Right]);
    assert_eq!(c.side(0).step(), 3);
    assert_eq!(c.side(1).step(), 3);
    press(&mut c, &[KeyCode::Left]);
    assert_eq!((c.side(0).step(), c.side(1).step()), (2, 2));
    // } aligns by count: both just after augmentation k, one more than the
    // further side has made.
    let start = augmentations(c.side(0)).max(augmentations(c.side(1)));
    for k in start + 1..=start + 10 {
        press(&mut c, &[KeyCode::Char('}')]);
        for i in 0..2 {
            let side = c.side(i);
            assert_eq!(augmentations(side), k, "side {i}");
            assert!(side.observer().last_event().unwrap().is_augmentation());
            assert_eq!(side.observer().map().m() as u64, k);
        }
    }
    press(&mut c, &[KeyCode::Char('{'), KeyCode::Char('{')]);
    assert_eq!(augmentations(c.side(0)), start + 8);
    assert_eq!(augmentations(c.side(1)), start + 8);
    // g N Enter puts both at step N.
    press(
        &mut c,
        &[
            KeyCode::Char('g'),
            KeyCode::Char('4'),
            KeyCode::Char('0'),
            KeyCode::Enter,
        ],
    );
    assert_eq!((c.side(0).step(), c.side(1).step()), (40, 40));
    press(&mut c, &[KeyCode::End]);
    assert_eq!(c.side(0).step(), c.side(0).total());
    assert_eq!(c.side(1).step(), c.side(1).total());
    // } at the end says so and moves nothing.
    press(&mut c, &[KeyCode::Char('}')]);
    assert!(c.status().unwrap().contains("no augmentation"));
    press(&mut c, &[KeyCode::Char('?')]);
    assert!(c.help_shown());
    press(&mut c, &[KeyCode::Esc]);
    assert!(!c.help_shown());
    assert!(!c.quitting());
    press(&mut c, &[KeyCode::Char('q')]);
    assert!(c.quitting());
}

#[test]
fn playing_moves_both_sides_together() {
    let mut c = compare("circumference", "knots-door");
    c.update(Action::TogglePlay);
    c.tick(std::time::Duration::from_millis(500));
    let (a, b) = (c.side(0).step(), c.side(1).step());
    assert!(a > 0 && a == b, "{a} {b}");
}

#[test]
fn the_screen_shows_both_runs_and_the_ratio_of_their_costs() {
    let mut c = compare("fixed-epsilon", "movable-epsilon");
    for _ in 0..5 {
        c.update(Action::NextAugmentation);
    }
    let text = render_text(&c, 120, 40);
    assert!(text.contains("A · fixed-epsilon") && text.contains("B · movable-epsilon"));
    assert!(text.contains("A/B = "), "{text}");
    let (ta, tb) = (c.side(0).total(), c.side(1).total());
    assert!(
        text.contains(&format!("A/B = {:.2}", ta as f64 / tb as f64)),
        "{text}"
    );
    insta::assert_snapshot!("compare_fixed_vs_movable", text);
}

#[test]
fn every_algorithm_can_be_compared_with_every_size() {
    for a in ALGORITHMS {
        let mut c = compare(a.name, "knots-door");
        for _ in 0..3 {
            c.update(Action::NextAugmentation);
        }
        for (w, h) in [(60, 20), (80, 24), (120, 40), (200, 60)] {
            let text = render_text(&c, w, h);
            if w < 80 {
                assert!(text.contains("too small"), "{text}");
            } else {
                assert!(
                    text.contains(a.name) && text.contains("Hypothesis"),
                    "{text}"
                );
            }
        }
    }
}

/// p shows both listings in place of the worlds, each with its own current
/// line named; s writes both runs as traces that load back to their runs.
#[test]
fn p_shows_both_listings_and_s_saves_both_runs() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = recorded(holes(), "fixed-epsilon", None);
    let mut b = recorded(holes(), "fixed-marker", None);
    a.save_to(dir.path());
    b.save_to(dir.path());
    let mut c = Compare::new(a, b);
    press(&mut c, &[KeyCode::Right; 40]);
    let before = render_text(&c, 200, 50);
    assert!(
        !before.contains("Algorithm 1: mapping by fixing"),
        "{before}"
    );
    press(&mut c, &[KeyCode::Char('p')]);
    let screen = render_text(&c, 200, 50);
    assert!(
        screen.contains("Algorithm 1: mapping by fixing"),
        "{screen}"
    );
    assert!(
        screen.contains("fixed-marker: a pebble that never moves"),
        "{screen}"
    );
    press(&mut c, &[KeyCode::Char('p')]);
    assert_eq!(render_text(&c, 200, 50), before);
    press(&mut c, &[KeyCode::Char('s')]);
    let status = c.status().unwrap().to_string();
    assert!(
        status.starts_with("A saved ") && status.contains(" · B saved "),
        "{status}"
    );
    let mut files: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert_eq!(files.len(), 2, "{files:?}");
    for (i, f) in files.iter().enumerate() {
        let t = clew::trace::load(f).unwrap();
        let name = t.algorithm.as_str();
        assert!(
            ["fixed-epsilon", "fixed-marker"].contains(&name),
            "{i}: {name}"
        );
        let side = usize::from(name == "fixed-marker");
        assert_eq!(t.events.len(), c.side(side).timeline().len());
    }
}

/// Past the last augmentation `}` aligns both sides on the last one and
/// says so, rather than naming an augmentation the world has no edge for;
/// pressed again it stays put.
#[test]
fn next_augmentation_past_the_last_stays_and_says_so() {
    let mut c = compare("fixed-epsilon", "movable-epsilon");
    let m = c.side(0).observer().world().m() as u64;
    // A still short of its last augmentation, B at its end.
    let a_steps = c.side(0).total();
    let b_steps = c.side(1).total();
    assert!(a_steps > b_steps + 10, "{a_steps} {b_steps}");
    let k = b_steps + 1;
    press(&mut c, &[KeyCode::Char('g')]);
    for d in k.to_string().chars() {
        press(&mut c, &[KeyCode::Char(d)]);
    }
    press(&mut c, &[KeyCode::Enter]);
    assert!(augmentations(c.side(0)) < m);
    press(&mut c, &[KeyCode::Char('}')]);
    let status = c.status().unwrap().to_string();
    assert!(
        !status.contains(&format!("augmentation {}", m + 1)),
        "{status}"
    );
    assert!(
        status.contains(&format!("augmentation {m} is the last")),
        "{status}"
    );
    assert!(status.contains("A goes just after it, B stays"), "{status}");
    assert_eq!(augmentations(c.side(0)), m);
    assert!(c.side(0).observer().last_event().unwrap().is_augmentation());
    assert_eq!(c.side(1).step(), b_steps);
    let at = [c.side(0).position(), c.side(1).position()];
    press(&mut c, &[KeyCode::Char('}')]);
    let status = c.status().unwrap().to_string();
    assert_eq!([c.side(0).position(), c.side(1).position()], at, "{status}");
    assert!(
        status.contains(&format!("no augmentation after {m}, the last")),
        "{status}"
    );
    for (w, h) in [(80, 24), (120, 40)] {
        let screen = render_text(&c, w, h);
        let flat: String = screen
            .lines()
            .map(|l| l.trim_matches(|ch: char| ch == '│' || ch.is_whitespace()))
            .collect::<String>()
            .replace(' ', "");
        assert!(flat.contains(&status.replace(' ', "")), "{screen}");
    }
    // One short of the last: } reaches it and says it is the last.
    press(&mut c, &[KeyCode::Char('{')]);
    assert_eq!(augmentations(c.side(1)), m - 1);
    assert_eq!(augmentations(c.side(0)), m - 1);
    press(&mut c, &[KeyCode::Char('}')]);
    assert!(
        c.status()
            .unwrap()
            .contains(&format!("augmentation {m}, the last:")),
        "{:?}",
        c.status()
    );
}

/// Each side's header fits its column and leaves a gap before the other's.
#[test]
fn side_headers_fit_with_a_gap() {
    let mut c = compare("fixed-epsilon", "movable-epsilon");
    press(&mut c, &[KeyCode::End]);
    for (w, h) in [(80, 24), (100, 30), (120, 40), (160, 50), (200, 60)] {
        let screen = render_text(&c, w, h);
        let head = screen.lines().find(|l| l.contains(" A · ")).unwrap();
        let b = head.find(" B · ").unwrap();
        assert!(head[..b].ends_with(' '), "{w}×{h}: {head}");
        assert!(!head.contains("augmentationsB"), "{head}");
    }
}

/// `s` names both saved files in full, wrapped if need be.
#[test]
fn the_save_message_names_both_files_whole() {
    let dir = tempfile::tempdir().unwrap();
    let deep = dir
        .path()
        .join("a-long-directory-for-the-saved-traces-of-both-sides");
    let mut a = recorded(holes(), "fixed-epsilon", None);
    let mut b = recorded(holes(), "movable-epsilon", None);
    a.save_to(&deep);
    b.save_to(&deep);
    let mut c = Compare::new(a, b);
    press(&mut c, &[KeyCode::Char('s')]);
    let status = c.status().unwrap().to_string();
    assert!(status.contains("B saved"), "{status}");
    for (w, h) in [(80, 24), (100, 30), (120, 40)] {
        let screen = render_text(&c, w, h);
        let flat: String = screen
            .lines()
            .map(|l| l.trim_matches(|ch: char| ch == '│' || ch.is_whitespace()))
            .collect::<String>()
            .replace(' ', "");
        assert!(flat.contains(&status.replace(' ', "")), "{w}×{h}\n{screen}");
    }
}

/// At every usual size, with and without the pseudocode, no title or
/// border note of the compare screen runs into its corner (the world panes'
/// own title and legend are `world.rs`'s, left out here).
#[test]
fn nothing_runs_into_a_corner_at_any_size() {
    let mut c = compare("fixed-epsilon", "movable-epsilon");
    for keys in [&[][..], &[KeyCode::Char('}'); 7][..], &[KeyCode::End][..]] {
        press(&mut c, keys);
        // p twice: first the worlds, then the listings, back to the worlds.
        for _ in 0..2 {
            press(&mut c, &[KeyCode::Char('p')]);
            for (w, h) in [(80, 24), (100, 30), (120, 40), (160, 50), (200, 60)] {
                let screen = render_text(&c, w, h);
                for line in screen.lines() {
                    let chars: Vec<char> = line.chars().collect();
                    for (open, close) in [('┌', '┐'), ('└', '┘')] {
                        let mut x = 0;
                        while let Some(s) = (x..chars.len()).find(|&i| chars[i] == open) {
                            let Some(e) = (s + 1..chars.len()).find(|&i| chars[i] == close) else {
                                break;
                            };
                            let seg: String = chars[s..=e].iter().collect();
                            let world = seg.starts_with("┌ World") || seg.starts_with("└ R robot");
                            assert!(
                                world || matches!(chars[e - 1], '─' | ' '),
                                "{w}×{h}: {seg:?}\n{screen}"
                            );
                            x = e + 1;
                        }
                    }
                }
            }
        }
    }
}

/// The wheel zooms the world pane it is over, and only that side's; a drag
/// pans it; the rest of the screen ignores the mouse.
#[test]
fn the_mouse_zooms_and_pans_each_side_on_its_own() {
    use ratatui::crossterm::event::{MouseButton, MouseEventKind};
    let mut c = compare("fixed-epsilon", "movable-epsilon");
    c.resize(ratatui::layout::Rect::new(0, 0, 120, 40));
    // At 120 × 40, side A's world pane spans columns 1–59 and rows 2–19,
    // side B's columns 60–118.
    c.mouse(mouse(MouseEventKind::ScrollUp, 20, 8));
    assert_eq!(c.side(0).world_view().zoom, 1, "A zoomed");
    assert_eq!(c.side(1).world_view().zoom, 0, "B did not");
    c.mouse(mouse(MouseEventKind::ScrollUp, 80, 8));
    assert_eq!(c.side(1).world_view().zoom, 1, "B zoomed");
    let before = render_text(&c, 120, 40);
    c.mouse(mouse(MouseEventKind::Down(MouseButton::Left), 20, 8));
    c.mouse(mouse(MouseEventKind::Drag(MouseButton::Left), 30, 12));
    c.mouse(mouse(MouseEventKind::Up(MouseButton::Left), 30, 12));
    let after = render_text(&c, 120, 40);
    assert_ne!(after, before, "the drag panned A");
    let half = |t: &str, right: bool| -> String {
        t.lines()
            .map(|l| {
                let cells: Vec<char> = l.chars().collect();
                let (a, b) = cells.split_at(cells.len() / 2);
                if right { b } else { a }.iter().collect::<String>() + "\n"
            })
            .collect()
    };
    assert_eq!(half(&after, true), half(&before, true), "B did not move");
    // The wheel over the totals row does nothing.
    c.mouse(mouse(MouseEventKind::ScrollUp, 20, 36));
    assert_eq!(render_text(&c, 120, 40), after);
}
