//! Stepper performance (issue 5 §6): frame render time on large lattices,
//! against an empty frame in the same run; how fast a held → steps; and how
//! many crossings per second playback reaches at top speed.
//!
//! `cargo bench --bench tui` (add `-- quick` for fewer samples).

use clew::algo::{ALGORITHMS, Choice};
use clew::event::Event;
use clew::run::run;
use clew::scenario::parse;
use clew::tui::{Action, App, Run};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::time::{Duration, Instant};

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// The algorithm benchmarked: the default of the stepper where this build has it.
fn algorithm() -> &'static str {
    ["movable-epsilon", "knots-door"]
        .into_iter()
        .find(|n| ALGORITHMS.iter().any(|a| a.name == *n))
        .unwrap()
}

fn lattice(k: usize, algo: &str) -> App {
    let s = parse(
        &format!(r#"Scenario(name: "lattice-{k}x{k}", world: Lattice(rows: {k}, cols: {k}))"#),
        "bench",
    )
    .unwrap();
    let choice = Choice::new(algo, None).unwrap();
    let mut events: Vec<Event> = Vec::new();
    let out = run(&s.world, &choice, None, &mut events);
    assert!(out.correct());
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

fn frames(term: &mut Terminal<TestBackend>, app: &App, samples: usize) -> Duration {
    let mut times = Vec::with_capacity(samples);
    for _ in 0..samples {
        let t = Instant::now();
        term.draw(|f| f.render_widget(app, f.area())).unwrap();
        times.push(t.elapsed());
    }
    median(times)
}

fn main() {
    let quick = std::env::args().any(|a| a == "quick");
    let samples = if quick { 15 } else { 61 };
    let algo = algorithm();
    println!("stepper benchmark, algorithm {algo}, {samples} samples per median");
    let mut term = Terminal::new(TestBackend::new(120, 40)).unwrap();

    // Baseline: an empty frame through the same terminal.
    let mut times = Vec::new();
    for _ in 0..samples {
        let t = Instant::now();
        term.draw(|_| {}).unwrap();
        times.push(t.elapsed());
    }
    let empty = median(times);
    println!("empty frame 120x40: median {:.3} ms (baseline)", ms(empty));

    // The world pane's modes at 200 × 60 on a 50 × 50 lattice: the braille
    // overview (too big for the grid whole), the character grid one zoom in,
    // and the robot's map, each against the empty frame at that size.
    {
        let mut big = Terminal::new(TestBackend::new(200, 60)).unwrap();
        let mut times = Vec::new();
        for _ in 0..samples {
            let t = Instant::now();
            big.draw(|_| {}).unwrap();
            times.push(t.elapsed());
        }
        let empty = median(times);
        let mut app = lattice(50, algo);
        app.resize(ratatui::layout::Rect::new(0, 0, 200, 60));
        app.go_to_step(app.total() / 2);
        let overview = frames(&mut big, &app, samples);
        app.update(Action::ZoomIn);
        let grid = frames(&mut big, &app, samples);
        app.update(Action::ZoomOut);
        app.update(Action::ToggleView);
        let map = frames(&mut big, &app, samples);
        println!(
            "50x50 lattice at 200x60: empty {:.3} ms; overview (canvas) {:.3} ms ({:.0}x); \
             grid (zoom 1) {:.3} ms ({:.0}x); robot's map {:.3} ms ({:.0}x)",
            ms(empty),
            ms(overview),
            ms(overview) / ms(empty),
            ms(grid),
            ms(grid) / ms(empty),
            ms(map),
            ms(map) / ms(empty)
        );
    }

    for k in [30, 50] {
        let mut app = lattice(k, algo);
        let total = app.total();
        app.go_to_step(total / 2);
        let mid = frames(&mut term, &app, samples);
        app.update(Action::ToggleView);
        let robot = frames(&mut term, &app, samples);
        app.update(Action::ToggleView);
        println!(
            "{k}x{k} lattice ({total} crossings), frame at the middle: median {:.3} ms \
             ({:.0}x the empty frame); robot's-map view {:.3} ms",
            ms(mid),
            ms(mid) / ms(empty),
            ms(robot)
        );

        // A held →: one step and one frame per key repeat.
        let mut times = Vec::new();
        for _ in 0..samples {
            let t = Instant::now();
            app.update(Action::Forward);
            term.draw(|f| f.render_widget(&app, f.area())).unwrap();
            times.push(t.elapsed());
        }
        let key = median(times);
        println!(
            "{k}x{k}: → step + frame median {:.3} ms: up to {:.0} crossings/s when held",
            ms(key),
            1.0 / key.as_secs_f64()
        );

        // Top speed: the real frame cycle (tick by wall time, then draw),
        // replaying from the start until 2 s have passed.
        for _ in 0..20 {
            app.update(Action::Faster);
        }
        let started = Instant::now();
        let (mut crossings, mut drawn) = (0usize, 0usize);
        let limit = Duration::from_secs(if quick { 1 } else { 2 });
        while started.elapsed() < limit {
            app.update(Action::Home);
            app.update(Action::TogglePlay);
            let mut last = Instant::now();
            while app.playing() && started.elapsed() < limit {
                let before = app.step();
                let now = Instant::now();
                app.tick(now - last);
                last = now;
                term.draw(|f| f.render_widget(&app, f.area())).unwrap();
                crossings += app.step() - before;
                drawn += 1;
            }
        }
        let secs = started.elapsed().as_secs_f64();
        println!(
            "{k}x{k}: playing at {}/s: {:.0} crossings/s over {:.1} s, {:.0} frames/s",
            app.speed(),
            crossings as f64 / secs,
            secs,
            drawn as f64 / secs
        );
    }
}
