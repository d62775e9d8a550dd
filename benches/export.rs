//! Teaching exports (issue 7 §5): the time to draw one SVG frame and one
//! asciicast frame, against the stepper's plain-text frame (the baseline)
//! at the same positions in the same run; and the pseudocode line lookup.
//!
//! `cargo bench --bench export`

use clew::algo::Choice;
use clew::event::Event;
use clew::export::svg;
use clew::run::run;
use clew::scenario::parse;
use clew::tui::{App, Run, render_text};
use std::time::{Duration, Instant};

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn main() {
    for k in [10usize, 30] {
        let s = parse(
            &format!(r#"Scenario(name: "holes-{k}x{k}", world: Lattice(rows: {k}, cols: {k}, holes: 0.2, seed: 1))"#),
            "bench",
        )
        .unwrap();
        let choice = Choice::new("movable-epsilon", None).unwrap();
        let mut events: Vec<Event> = Vec::new();
        let out = run(&s.world, &choice, None, &mut events);
        assert!(out.correct());
        let timeline =
            clew::replay::Timeline::from_events(s.world.clone(), choice.string(), events.clone())
                .unwrap();
        let frames = clew::export::frames(&timeline, None);
        let positions = clew::layout::positions(&s.world, s.positions.as_ref());
        let unit = clew::layout::typical_edge(&s.world, &positions);
        let mut app = App::recorded(
            Run {
                scenario: s.clone(),
                choice,
                max_crossings: None,
            },
            events,
            Some(out),
        );
        let (mut text, mut svgs, mut casts, mut lines) = (vec![], vec![], vec![], vec![]);
        let title = "bench";
        for &p in frames.iter().step_by((frames.len() / 60).max(1)) {
            app.show(p);
            let t = Instant::now();
            std::hint::black_box(render_text(&app, 120, 40));
            text.push(t.elapsed());
            let t = Instant::now();
            std::hint::black_box(clew::tui::cast::ansi_frame(&app, 120, 40));
            casts.push(t.elapsed());
            let obs = app.observer();
            let before = timeline.at(p.saturating_sub(1));
            let t = Instant::now();
            std::hint::black_box(svg::frame(&svg::Frame {
                title,
                algorithm: "movable-epsilon",
                timeline: &timeline,
                pos: p,
                obs,
                before: (p > 0).then_some(&before),
                positions: &positions,
                unit,
            }));
            svgs.push(t.elapsed());
            let t = Instant::now();
            std::hint::black_box(clew::replay::pseudocode::current(
                "movable-epsilon",
                &timeline.prefix(p),
                obs,
            ));
            lines.push(t.elapsed());
        }
        let base = median(text);
        println!(
            "holes-{k}x{k} movable-epsilon, {} augmentation frames, {} sampled (median):",
            frames.len(),
            svgs.len()
        );
        println!(
            "  baseline: stepper frame as text 120x40  {:8.3} ms",
            ms(base)
        );
        for (name, v) in [
            ("asciicast frame (ANSI) 120x40", casts),
            ("SVG frame", svgs),
            ("pseudocode line lookup", lines),
        ] {
            let m = median(v);
            println!(
                "  {name:<38}  {:8.4} ms  ({:.3}x baseline)",
                ms(m),
                m.as_secs_f64() / base.as_secs_f64()
            );
        }
    }
}
