//! Trace files: round trips, gzip, atomic and careful writing, determinism,
//! and one-line errors with a location for every kind of bad file.

use clew::algo::{ALGORITHMS, Choice};
use clew::scenario::Spec;
use clew::trace::{self, FORMAT, Trace, Verdict};
use std::path::Path;

fn spec() -> Spec {
    clew::scenario::parse(
        "Scenario(name: \"h5\", world: Lattice(rows: 5, cols: 5, holes: 0.2, seed: 2))",
        "test",
    )
    .unwrap()
    .spec
}

fn recorded(name: &str) -> Trace {
    let a = ALGORITHMS.iter().find(|a| a.name == name).unwrap();
    let choice = Choice::new(name, a.takes_length.then_some(3)).unwrap();
    Trace::record(&spec(), &choice, None).unwrap().0
}

fn first() -> Trace {
    recorded(ALGORITHMS[0].name)
}

#[test]
fn every_algorithm_round_trips_through_text_and_gzip() {
    let dir = tempfile::tempdir().unwrap();
    for a in ALGORITHMS {
        let t = recorded(a.name);
        assert_eq!(t.format, FORMAT);
        assert_eq!(t.clew, env!("CARGO_PKG_VERSION"));
        let text = trace::to_string(&t);
        assert_eq!(trace::from_str(&text, "x").unwrap(), t);
        for name in ["t.ron", "t.ron.gz"] {
            let p = dir.path().join(format!("{}-{name}", a.name));
            trace::save(&p, &t, false).unwrap();
            let f = trace::read(&p).unwrap();
            assert_eq!(f.trace, t);
            assert_eq!(f.gzipped, name.ends_with(".gz"));
            assert_eq!(f.text_bytes, text.len() as u64);
        }
        assert_eq!(trace::verify(&t).unwrap(), Verdict::Identical);
    }
}

#[test]
fn recording_twice_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for a in ALGORITHMS {
        for name in ["a.ron", "a.ron.gz"] {
            let (p, q) = (
                dir.path().join(format!("1{name}")),
                dir.path().join(format!("2{name}")),
            );
            trace::save(&p, &recorded(a.name), true).unwrap();
            trace::save(&q, &recorded(a.name), true).unwrap();
            assert_eq!(std::fs::read(&p).unwrap(), std::fs::read(&q).unwrap());
        }
    }
}

#[test]
fn saving_refuses_to_overwrite_without_force_and_leaves_no_temp_file() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("t.ron");
    std::fs::write(&p, "keep me").unwrap();
    let err = trace::save(&p, &first(), false).unwrap_err();
    assert!(err.to_string().contains("--force"), "{err}");
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "keep me");
    trace::save(&p, &first(), true).unwrap();
    assert_eq!(trace::load(&p).unwrap(), first());
    let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(names.len(), 1, "a temporary file was left behind");
    // Missing directories are made; a file in the way is said plainly.
    let deep = dir.path().join("no/such/dir/t.ron");
    trace::save(&deep, &first(), false).unwrap();
    assert_eq!(trace::load(&deep).unwrap(), first());
    let err = trace::save(&p.join("t.ron"), &first(), false).unwrap_err();
    assert!(err.to_string().contains("is not a directory"), "{err}");
}

/// The error for `text` saved as a file, as one line.
fn error_of(bytes: &[u8]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.ron");
    std::fs::write(&p, bytes).unwrap();
    let e = trace::load(&p).unwrap_err().to_string();
    assert!(!e.contains('\n'), "not one line: {e}");
    assert!(e.starts_with(&p.display().to_string()), "{e}");
    e.replace(&p.display().to_string(), "FILE")
}

fn gz(bytes: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    e.write_all(bytes).unwrap();
    e.finish().unwrap()
}

#[test]
fn bad_files_get_one_line_errors_with_a_location() {
    let text = trace::to_string(&first());
    let cases: Vec<(Vec<u8>, &str)> = vec![
        (Vec::new(), "FILE: the file is empty"),
        (text.as_bytes()[..text.len() / 2].to_vec(), "truncated"),
        (
            text.replace("format: 1", "format: 9").into_bytes(),
            "with format 9; this clew",
        ),
        (
            text.replace("format: 1,", "format: 2,\n    extra: 3,")
                .into_bytes(),
            "FILE:3:5: written by clew",
        ),
        (
            std::fs::read(
                Path::new(env!("CARGO_MANIFEST_DIR")).join("traces/knots-door-cycle-5.ron"),
            )
            .unwrap()
            .iter()
            .map(|&b| if b == b'e' { b'E' } else { b })
            .collect(),
            "FILE:",
        ),
        (
            b"Scenario(name: \"x\", world: Cycle(n: 3))".to_vec(),
            "FILE:1:1: this is a scenario file, not a trace",
        ),
        (vec![0xff, 0xfe, 0x00, 0x12], "binary data"),
        (gz(&[0xff, 0x00, 0xfe]), "gzipped content is binary"),
        (
            gz(text.as_bytes())[..100].to_vec(),
            "gzip data is damaged or truncated",
        ),
        (
            [gz(text.as_bytes()), b"JUNK\n".to_vec()].concat(),
            "5 bytes follow the gzip data, which ends at byte",
        ),
        (
            text.replacen("\"tie", "\"tie:x", 1).into_bytes(),
            "is not an event token; expected `tie` or `tie:DOOR`",
        ),
        (
            text.replace("total: ", "total: 1").into_bytes(),
            "not the sum",
        ),
        (
            text.replace(ALGORITHMS[0].name, "nonesuch").into_bytes(),
            "unknown algorithm `nonesuch`",
        ),
        (
            text.replace("rows: 5", "rows: 0").into_bytes(),
            "the scenario does not build",
        ),
    ];
    for (bytes, want) in cases {
        let e = error_of(&bytes);
        assert!(e.contains(want), "want {want:?} in {e}");
    }
}

#[test]
fn a_bad_token_is_located_at_its_line_and_column() {
    let text = trace::to_string(&first());
    let (line, col) = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("        \""))
        .find_map(|(i, l)| l.find(" e").map(|c| (i + 1, c + 2)))
        .unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    lines[line - 1].replace_range(col - 1..col, "q");
    let bad = lines.join("\n");
    let e = trace::from_str(&bad, "F").unwrap_err();
    assert_eq!(e.at, Some((line, col)), "{e}");
}

#[test]
fn an_edited_event_is_found_by_verify_and_by_the_replay_engine() {
    let t = first();
    let text = trace::to_string(&t);
    // Turn the first exploring crossing through door d into door d + 7: a
    // door no lattice vertex has.
    let i = t
        .events
        .iter()
        .position(|e| matches!(e, clew::event::Event::Go { .. }))
        .unwrap();
    let tok = trace::codec::token(&t.events[i]);
    let door: u32 = tok[1..].parse().unwrap();
    let edited = text.replacen(
        &format!(" {tok}"),
        &format!(" {}{}", &tok[..1], door + 7),
        1,
    );
    let bad = trace::from_str(&edited, "F").unwrap();
    match trace::verify(&bad).unwrap() {
        Verdict::Diverged {
            step,
            recorded,
            fresh,
        } => {
            assert_eq!(step as usize, i);
            assert_eq!(fresh.as_ref(), Some(&t.events[i]));
            assert_ne!(recorded, fresh);
        }
        v => panic!("{v:?}"),
    }
    let err = bad.timeline().err().unwrap();
    assert_eq!(err.event, Some(i as u64));
    assert_eq!(
        trace::locate_event(&edited, i as u64),
        trace::locate_event(&text, i as u64)
    );
    let report = trace::check(&bad).unwrap();
    assert!(!report.identical());
    assert!(report.contradiction.is_some());
}

#[test]
fn a_summary_that_the_events_do_not_make_is_reported() {
    let mut t = first();
    t.summary.crossings.explore += 1;
    t.summary.crossings.travel -= 1;
    assert!(matches!(
        trace::verify(&t).unwrap(),
        Verdict::SummaryDiffers { .. }
    ));
    assert!(t.timeline().is_err());
}

#[test]
fn a_stopped_run_verifies_too() {
    let choice = Choice::new(ALGORITHMS[0].name, ALGORITHMS[0].takes_length.then_some(3)).unwrap();
    let (t, out) = Trace::record(&spec(), &choice, Some(9)).unwrap();
    assert!(!t.summary.correct);
    assert_eq!(t.summary.total, 9);
    assert_eq!(t.summary.halt, out.halt.map(|h| h.to_string()));
    assert_eq!(trace::verify(&t).unwrap(), Verdict::Identical);
    let mut longer = t.clone();
    longer.max_crossings = Some(10);
    assert!(matches!(
        trace::verify(&longer).unwrap(),
        Verdict::Diverged { recorded: None, .. }
    ));
}

#[test]
fn a_live_run_stopped_by_its_viewer_verifies_and_replays() {
    // What the viewer does: a live run whose events are pushed into a
    // timeline as they come, stopped early and saved. The run thread may
    // have acted once more, and buffered a few events, beyond what the viewer
    // took: the trace holds what the viewer took, and must add up and verify.
    let choice = Choice::new(ALGORITHMS[0].name, ALGORITHMS[0].takes_length.then_some(3)).unwrap();
    let scenario = spec().build().unwrap();
    for take in [0, 1, 40, 41, 100] {
        let live = clew::run::spawn(std::sync::Arc::clone(&scenario.world), choice, None, 4);
        let mut timeline =
            clew::replay::Timeline::new(std::sync::Arc::clone(&scenario.world), choice.string());
        for e in live.events.iter().take(take) {
            timeline.push(e).unwrap();
        }
        let outcome = live.finish();
        assert_eq!(outcome.halt, Some(clew::body::Halt::Stopped));
        let t = Trace::from_run(&spec(), &choice, None, timeline.events().to_vec(), &outcome);
        assert_eq!(t.summary.halt.as_deref(), Some("stopped by the viewer"));
        let replayed = t.timeline().unwrap();
        assert_eq!(replayed.len(), take);
        assert_eq!(
            replayed.head().body().costs(),
            timeline.head().body().costs()
        );
        assert_eq!(
            trace::verify(&t).unwrap(),
            Verdict::Identical,
            "take {take}"
        );
        let mut edited = t.clone();
        edited.summary.hypotheses += 1;
        assert!(matches!(
            trace::verify(&edited).unwrap(),
            Verdict::SummaryDiffers { .. }
        ));
    }
}

/// `clew run --trace-out` records to disk as the run goes (trace::Recorder)
/// and puts the file together at the end: the bytes must be those of the
/// same run serialised whole, plain and gzipped, with and without events.
#[test]
fn a_run_recorded_to_disk_is_the_bytes_of_its_trace() {
    use std::process::Command;
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (name, algo, max) in [
        ("one-room", "knots-door", None),
        ("default", "movable-epsilon", None),
        ("holes-10x10", "fixed-epsilon", Some(5000u64)),
        ("petersen", "marker", None),
    ] {
        let path = root.join(format!("scenarios/{name}.ron"));
        let spec = clew::scenario::load(&path).unwrap().spec;
        let choice = clew::algo::Choice::new(algo, None).unwrap();
        let (whole, _) = trace::Trace::record(&spec, &choice, max).unwrap();
        let want = trace::to_string(&whole);
        for file in ["t.ron", "t.ron.gz"] {
            let out = dir.path().join(format!("{name}-{file}"));
            let mut cmd = Command::new(env!("CARGO_BIN_EXE_clew"));
            cmd.arg("run")
                .arg(&path)
                .args(["--algo", algo, "--trace-out"])
                .arg(&out);
            if let Some(m) = max {
                cmd.args(["--max-crossings", &m.to_string()]);
            }
            let status = cmd.output().unwrap().status;
            assert!(status.code().is_some_and(|c| c <= 1), "{name} {algo}");
            let bytes = std::fs::read(&out).unwrap();
            let text = if file.ends_with(".gz") {
                let mut s = String::new();
                std::io::Read::read_to_string(
                    &mut flate2::read::GzDecoder::new(&bytes[..]),
                    &mut s,
                )
                .unwrap();
                s
            } else {
                String::from_utf8(bytes).unwrap()
            };
            assert!(
                text == want,
                "{name} {algo} {file}: the recorded trace differs"
            );
        }
    }
    // No scratch file is left beside the traces.
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn saving_events_one_at_a_time_gives_the_bytes_of_saving_the_trace() {
    let dir = tempfile::tempdir().unwrap();
    for a in ALGORITHMS {
        let t = recorded(a.name);
        let head = Trace {
            events: Vec::new(),
            ..t.clone()
        };
        for name in ["t.ron", "t.ron.gz"] {
            let (whole, streamed) = (
                dir.path().join(format!("w-{name}")),
                dir.path().join(format!("s-{name}")),
            );
            trace::save(&whole, &t, true).unwrap();
            trace::save_events(
                &streamed,
                &head,
                t.events.iter().cloned(),
                !t.events.is_empty(),
                true,
            )
            .unwrap();
            assert_eq!(
                std::fs::read(&whole).unwrap(),
                std::fs::read(&streamed).unwrap(),
                "{} {name}",
                a.name
            );
        }
    }
}
