//! `clew trace info` and `clew verify` as a user runs them.

use std::path::{Path, PathBuf};
use std::process::Command;

fn clew(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_clew"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn golden() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("traces");
    let name = format!("{}-holes-5x5.ron", clew::algo::ALGORITHMS[0].name);
    dir.join(name)
}

#[test]
fn info_shows_scenario_algorithm_costs_and_size() {
    let g = golden();
    let (code, out, err) = clew(&["trace", "info", g.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let t = clew::trace::load(&g).unwrap();
    for want in [
        "holes-5x5  (n=20 m=24)".to_string(),
        format!("algorithm   {}", t.algorithm),
        format!("crossings   {}", t.summary.total),
        format!("events      {}", t.events.len()),
        format!("size        {} bytes", std::fs::metadata(&g).unwrap().len()),
        "format      1".to_string(),
    ] {
        assert!(out.contains(&want), "want {want:?} in\n{out}");
    }
}

#[test]
fn verify_says_identical_then_finds_a_hand_edit() {
    let g = golden();
    let (code, out, err) = clew(&["verify", g.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("identical"), "{out}");

    // Edit the first travel crossing by hand: `tD` becomes `t(D+1)`.
    let text = std::fs::read_to_string(&g).unwrap();
    let t = clew::trace::from_str(&text, "g").unwrap();
    let i = t
        .events
        .iter()
        .position(|e| {
            matches!(
                e,
                clew::event::Event::Go {
                    intent: clew::event::Intent::Travel,
                    ..
                }
            )
        })
        .unwrap();
    let (line, col) = clew::trace::locate_event(&text, i as u64).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let l = &mut lines[line - 1];
    let start = l.char_indices().nth(col - 1).unwrap().0;
    let end = start + l[start..].find([' ', '"']).unwrap();
    let door: u32 = l[start + 1..end].parse().unwrap();
    l.replace_range(start..end, &format!("t{}", door + 1));
    let dir = tempfile::tempdir().unwrap();
    let edited = dir.path().join("edited.ron");
    std::fs::write(&edited, lines.join("\n")).unwrap();
    let (code, _, err) = clew(&["verify", edited.to_str().unwrap()]);
    assert_eq!(code, 1, "{err}");
    let crossings = t.crossings_before(i);
    let want = format!(
        "{}:{line}:{col}: diverged at event {i} (after {crossings} crossings): recorded `t{}`, the rerun gives `t{door}`",
        edited.display(),
        door + 1
    );
    assert!(err.contains(&want), "want {want}\nin {err}");
}

#[test]
fn bad_files_exit_2_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let junk = dir.path().join("junk.ron");
    std::fs::write(&junk, [0u8, 159, 146, 150, 1, 2, 3]).unwrap();
    let scenario = dir.path().join("s.ron");
    std::fs::write(&scenario, "Scenario(name: \"x\", world: Cycle(n: 3))").unwrap();
    for f in [&junk, &scenario, &dir.path().join("missing.ron")] {
        for args in [vec!["verify"], vec!["trace", "info"]] {
            let mut a = args.clone();
            a.push(f.to_str().unwrap());
            let (code, _, err) = clew(&a);
            assert_eq!(code, 2, "{a:?}: {err}");
            assert_eq!(err.trim().lines().count(), 1, "{err}");
            assert!(err.contains(&f.display().to_string()), "{err}");
        }
    }
}

/// `clew trace at FILE K` is the stepper's step K: the same position, the
/// same costs, the hypothesis in the same words; `--event K` counts events.
#[test]
fn at_shows_the_replayed_state_for_every_algorithm() {
    for a in clew::algo::ALGORITHMS {
        let g = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("traces")
            .join(format!("{}-holes-5x5.ron", a.name));
        let t = clew::trace::load(&g).unwrap();
        let timeline = t.timeline().unwrap();
        let total = timeline.crossing_count();
        let run = clew::tui::Run {
            scenario: t.scenario().unwrap(),
            choice: t.choice().unwrap(),
            max_crossings: t.max_crossings,
        };
        let mut app = clew::tui::App::replay(run, timeline.clone(), t.clone());
        // A step whose crossing led to a rejection, where there is one.
        let rejected = (1..total).find(|&k| {
            let p = timeline.step_position(k);
            timeline
                .events()
                .iter(0..p)
                .rev()
                .take_while(|e| !e.is_crossing())
                .any(|e| matches!(e, clew::event::Event::Reject { .. }))
        });
        for k in [0, total / 2, total].into_iter().chain(rejected) {
            let (code, out, err) = clew(&["trace", "at", g.to_str().unwrap(), &k.to_string()]);
            assert_eq!(code, 0, "{err}");
            app.go_to_step(k);
            let p = app.position();
            assert_eq!(p, timeline.step_position(k), "{}", a.name);
            let state = app.observer();
            let body = state.body();
            for want in [
                format!(
                    "at step {k} of {total} (after {p} of {} events)",
                    timeline.len()
                ),
                format!("world vertex {} (degree {})", body.at(), body.degree()),
                format!("crossings   {} (", body.costs().total()),
            ] {
                assert!(
                    out.contains(&want),
                    "{} step {k}: want {want:?} in\n{out}",
                    a.name
                );
            }
            let screen = clew::tui::render_text(&app, 160, 50);
            if let Some(h) = &state.activity().hypothesis {
                let words = clew::replay::reading::words(a.name, h);
                let claim = words.claim.concat();
                assert!(out.contains(&format!("hypothesis  {claim}")), "{out}");
                assert!(
                    screen.contains(&claim),
                    "{} step {k}: {claim}\n{screen}",
                    a.name
                );
                let outcome = format!("outcome  {}", words.outcome);
                assert!(screen.contains(&outcome), "{screen}");
                assert!(out.contains(&format!("outcome {}", words.outcome)), "{out}");
            }
            if Some(k) == rejected {
                assert!(out.contains("rejected"), "{} step {k}: {out}", a.name);
            }
        }
        let k = timeline.len() / 2;
        let (code, out, _) = clew(&[
            "trace",
            "at",
            g.to_str().unwrap(),
            &k.to_string(),
            "--event",
        ]);
        assert_eq!(code, 0);
        assert!(
            out.contains(&format!("(after {k} of {} events)", timeline.len())),
            "{out}"
        );
        let (code, _, err) = clew(&["trace", "at", g.to_str().unwrap(), "999999"]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains("past the end"), "{err}");
    }
}

/// `clew run --trace-out` records every algorithm; the file verifies, is
/// byte-identical when recorded twice, and is not overwritten without --force.
#[test]
fn run_records_traces_that_verify_and_are_kept() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/triangle-tail.ron");
    let scenario = scenario.to_str().unwrap();
    for a in clew::algo::ALGORITHMS {
        let length = a.takes_length.then_some("3");
        for name in ["a.ron", "a.ron.gz"] {
            let path = dir.path().join(format!("{}-{name}", a.name));
            let p = path.to_str().unwrap();
            let mut args = vec!["run", scenario, "--algo", a.name, "--trace-out", p];
            if let Some(l) = length {
                args.extend(["--length", l]);
            }
            let (code, _, err) = clew(&args);
            assert_eq!(code, 0, "{}: {err}", a.name);
            let first = std::fs::read(&path).unwrap();
            let (code, out, err) = clew(&["verify", p]);
            assert_eq!(code, 0, "{}: {out}{err}", a.name);
            assert!(out.contains("identical"), "{out}");
            let (code, _, err) = clew(&args);
            assert_eq!(code, 2, "an existing trace must be refused: {err}");
            assert!(err.contains("--force"), "{err}");
            args.push("--force");
            let (code, _, err) = clew(&args);
            assert_eq!(code, 0, "{err}");
            assert_eq!(
                std::fs::read(&path).unwrap(),
                first,
                "{}: not deterministic",
                a.name
            );
        }
    }
}
