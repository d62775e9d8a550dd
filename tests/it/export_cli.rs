//! `clew export`: SVG frames (one per augmentation, well-formed) and an
//! asciicast v2 recording (valid JSON lines), for every algorithm,
//! deterministic, never overwriting without --force, bad traces refused.

use clew::algo::ALGORITHMS;
use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_clew");

fn clew(args: &[&str], dir: &Path) -> std::process::Output {
    Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// Records `algo` on a small lattice with holes as `name`.
fn trace(dir: &Path, algo: &str, name: &str) {
    let scenario = dir.join("s.ron");
    std::fs::write(
        &scenario,
        r#"Scenario(name: "holes-4x4", world: Lattice(rows: 4, cols: 4, holes: 0.2, seed: 3))"#,
    )
    .unwrap();
    let mut args = vec!["run", "s.ron", "--algo", algo, "--trace-out", name];
    if ALGORITHMS.iter().any(|a| a.name == algo && a.takes_length) {
        args.extend(["--length", "3"]);
    }
    let out = clew(&args, dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Checks that tags nest and close, attributes are quoted, and text holds
/// no raw `<` or stray `&`: enough to call the file well-formed XML here.
fn well_formed(svg: &str) -> Result<(), String> {
    let mut stack: Vec<String> = Vec::new();
    let mut rest = svg;
    while let Some(open) = rest.find('<') {
        let text = &rest[..open];
        check_text(text)?;
        let close = rest[open..].find('>').ok_or("unclosed tag")? + open;
        let tag = &rest[open + 1..close];
        if let Some(name) = tag.strip_prefix('/') {
            let top = stack.pop().ok_or(format!("</{name}> closes nothing"))?;
            if top != name {
                return Err(format!("</{name}> closes <{top}>"));
            }
        } else {
            let self_closing = tag.ends_with('/');
            let body = tag.trim_end_matches('/');
            let name = body.split_whitespace().next().ok_or("empty tag")?;
            if !body.matches('"').count().is_multiple_of(2) {
                return Err(format!("unbalanced quotes in <{body}>"));
            }
            if !self_closing {
                stack.push(name.to_string());
            }
        }
        rest = &rest[close + 1..];
    }
    check_text(rest)?;
    if stack.is_empty() {
        Ok(())
    } else {
        Err(format!("unclosed {stack:?}"))
    }
}

fn check_text(text: &str) -> Result<(), String> {
    for (i, _) in text.match_indices('&') {
        let entity = &text[i..];
        if !["&amp;", "&lt;", "&gt;", "&quot;", "&apos;"]
            .iter()
            .any(|e| entity.starts_with(e))
        {
            return Err(format!("stray & in {text:?}"));
        }
    }
    Ok(())
}

#[test]
fn every_algorithm_exports_one_well_formed_svg_per_augmentation_and_a_valid_cast() {
    let dir = tempfile::tempdir().unwrap();
    for a in ALGORITHMS {
        let name = format!("{}.ron", a.name);
        trace(dir.path(), a.name, &name);
        let file = clew::trace::read(&dir.path().join(&name)).unwrap();
        let augmentations = file
            .trace
            .events
            .iter()
            .filter(|e| e.is_augmentation())
            .count();
        let crossings = file.trace.events.iter().filter(|e| e.is_crossing()).count();
        let svg = format!("svg-{}", a.name);
        let cast = format!("{}.cast", a.name);
        let out = clew(
            &["export", &name, "--svg", &svg, "--cast", &cast],
            dir.path(),
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let mut frames: Vec<_> = std::fs::read_dir(dir.path().join(&svg))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        frames.sort();
        assert_eq!(frames.len(), augmentations, "{}", a.name);
        for f in &frames {
            let text = std::fs::read_to_string(f).unwrap();
            well_formed(&text).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            assert!(
                text.starts_with("<svg") && text.contains("step "),
                "{}",
                f.display()
            );
        }
        // The last frame of a finished run is its last augmentation: U is empty.
        if file.trace.summary.correct {
            let last = std::fs::read_to_string(frames.last().unwrap()).unwrap();
            assert!(last.contains("U 0 half-edges"), "{}: {last}", a.name);
        }

        let text = std::fs::read_to_string(dir.path().join(&cast)).unwrap();
        let mut lines = text.lines();
        let header: serde_json::Value = serde_json::from_str(lines.next().unwrap()).unwrap();
        assert_eq!(header["version"], 2);
        assert_eq!(header["width"], 120);
        assert_eq!(header["height"], 40);
        let mut count = 0;
        let mut last_t = -1.0;
        for line in lines {
            let v: serde_json::Value = serde_json::from_str(line).unwrap();
            let t = v[0].as_f64().unwrap();
            assert!(t > last_t);
            last_t = t;
            assert_eq!(v[1], "o");
            assert!(v[2].as_str().unwrap().contains("\u{1b}[H"));
            count += 1;
        }
        // The start, one frame per augmentation, and the end after Done.
        let end = usize::from(
            !file
                .trace
                .events
                .last()
                .is_some_and(|e| e.is_augmentation()),
        );
        assert_eq!(count, augmentations + 1 + end, "{}", a.name);
        assert!(crossings > 0);
    }
}

#[test]
fn every_n_crossings_gives_the_steps_0_n_2n_and_the_last() {
    let dir = tempfile::tempdir().unwrap();
    trace(dir.path(), "circumference", "c.ron");
    let file = clew::trace::read(&dir.path().join("c.ron")).unwrap();
    let crossings = file.trace.events.iter().filter(|e| e.is_crossing()).count();
    let out = clew(
        &["export", "c.ron", "--svg", "every", "--every", "7"],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let n = std::fs::read_dir(dir.path().join("every")).unwrap().count();
    let expected = crossings / 7 + 1 + usize::from(!crossings.is_multiple_of(7));
    assert_eq!(n, expected);
    let first = std::fs::read_to_string(dir.path().join("every/frame-0001.svg")).unwrap();
    assert!(first.contains(&format!("step 0 / {crossings}")), "{first}");
}

#[test]
fn exports_are_deterministic_and_never_overwrite_without_force() {
    let dir = tempfile::tempdir().unwrap();
    trace(dir.path(), "fixed-epsilon", "f.ron");
    let run = |svg: &str, cast: &str, force: bool| {
        let mut args = vec!["export", "f.ron", "--svg", svg, "--cast", cast];
        if force {
            args.push("--force");
        }
        clew(&args, dir.path())
    };
    assert!(run("a", "a.cast", false).status.success());
    assert!(run("b", "b.cast", false).status.success());
    let read = |p: &str| std::fs::read(dir.path().join(p)).unwrap();
    assert_eq!(read("a.cast"), read("b.cast"));
    assert_eq!(read("a/frame-0003.svg"), read("b/frame-0003.svg"));
    let again = run("a", "c.cast", false);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    let again = run("c", "a.cast", false);
    assert_eq!(again.status.code(), Some(2));
    assert!(run("a", "a.cast", true).status.success());
    assert_eq!(read("a.cast"), read("b.cast"));
}

#[test]
fn a_bad_trace_is_refused_with_the_loaders_message() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.ron"), "Trace(format: 1, nonsense").unwrap();
    let out = clew(&["export", "bad.ron", "--svg", "x"], dir.path());
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.ron"), "{err}");
    assert!(!dir.path().join("x").exists());
    let out = clew(&["export", "bad.ron"], dir.path());
    assert_eq!(out.status.code(), Some(2));
}

/// The segments of `<line class="edge s" …>` elements in an SVG frame.
fn edge_lines(svg: &str, class: &str) -> Vec<[f64; 4]> {
    svg.lines()
        .filter(|l| l.starts_with(&format!("<line class=\"{class}\"")))
        .map(|l| {
            let num = |key: &str| -> f64 {
                let from = l.find(&format!(" {key}=\"")).unwrap() + key.len() + 3;
                let to = l[from..].find('"').unwrap() + from;
                l[from..to].parse().unwrap()
            };
            [num("x1"), num("y1"), num("x2"), num("y2")]
        })
        .collect()
}

fn proper_crossings(segs: &[[f64; 4]]) -> usize {
    let orient = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
    };
    let mut count = 0;
    for (i, s) in segs.iter().enumerate() {
        for t in &segs[i + 1..] {
            let (a, b, c, d) = ((s[0], s[1]), (s[2], s[3]), (t[0], t[1]), (t[2], t[3]));
            let shared = [a, b].iter().any(|p| {
                [c, d]
                    .iter()
                    .any(|q| (p.0 - q.0).abs() < 0.2 && (p.1 - q.1).abs() < 0.2)
            });
            let (o1, o2, o3, o4) = (
                orient(a, b, c),
                orient(a, b, d),
                orient(c, d, a),
                orient(c, d, b),
            );
            if !shared && o1 * o2 < -1e-6 && o3 * o4 < -1e-6 {
                count += 1;
            }
        }
    }
    count
}

#[test]
fn the_map_view_draws_s_as_lines_a_reader_can_check() {
    let dir = tempfile::tempdir().unwrap();
    trace(dir.path(), "movable-epsilon", "m.ron");
    let out = clew(
        &["export", "m.ron", "--svg", "map", "--view", "map"],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut frames: Vec<_> = std::fs::read_dir(dir.path().join("map"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    frames.sort();
    assert!(frames.len() > 5);
    for (k, path) in frames.iter().enumerate() {
        let svg = std::fs::read_to_string(path).unwrap();
        well_formed(&svg).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(svg.contains("the robot's map"));
        // As many drawn edges as the caption says S has, and no crossing
        // among the straight ones (the holes lattice is planar).
        let m: usize = svg
            .split(" edges · U")
            .next()
            .and_then(|s| s.rsplit(' ').next())
            .unwrap()
            .parse()
            .unwrap();
        let lines = edge_lines(&svg, "edge s");
        let paths = svg.matches("<path class=\"edge s\"").count();
        assert_eq!(lines.len() + paths, m, "frame {k}");
        assert_eq!(proper_crossings(&lines), 0, "frame {k} has crossings");
    }
    let last = std::fs::read_to_string(frames.last().unwrap()).unwrap();
    assert!(last.contains("U 0 half-edges"));
    assert_eq!(last.matches("class=\"stub u\"").count(), 0);
    let first = std::fs::read_to_string(&frames[0]).unwrap();
    assert!(
        first.matches("class=\"stub u\"").count() > 0,
        "the first frame shows U's stubs"
    );
    // The world view (the default) draws every world edge as a classed line.
    let out = clew(&["export", "m.ron", "--svg", "world"], dir.path());
    assert!(out.status.success());
    let world = std::fs::read_to_string(dir.path().join("world/frame-0001.svg")).unwrap();
    let drawn = edge_lines(&world, "edge s").len() + edge_lines(&world, "edge u").len();
    let m_world =
        edge_lines(&last, "edge s").len() + last.matches("<path class=\"edge s\"").count();
    assert_eq!(drawn, m_world, "every world edge as an edge line");
}

#[test]
fn force_replaces_the_whole_frame_set() {
    let dir = tempfile::tempdir().unwrap();
    trace(dir.path(), "circumference", "c.ron");
    let count = |d: &str| {
        std::fs::read_dir(dir.path().join(d))
            .unwrap()
            .filter(|e| {
                e.as_ref()
                    .unwrap()
                    .file_name()
                    .to_string_lossy()
                    .starts_with("frame-")
            })
            .count()
    };
    assert!(
        clew(&["export", "c.ron", "--svg", "out"], dir.path())
            .status
            .success()
    );
    let all = count("out");
    std::fs::write(dir.path().join("out/notes.txt"), "mine").unwrap();
    std::fs::write(dir.path().join("out/frame-final.svg"), "mine").unwrap();
    let out = clew(
        &[
            "export", "c.ron", "--svg", "out", "--every", "50", "--force",
        ],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let file = clew::trace::read(&dir.path().join("c.ron")).unwrap();
    let crossings = file.trace.events.iter().filter(|e| e.is_crossing()).count();
    let expected = crossings / 50 + 1 + usize::from(!crossings.is_multiple_of(50));
    assert!(expected < all, "{expected} frames now, {all} before");
    // Only clew's own frames went: the new set and the files that are not frames.
    assert_eq!(count("out"), expected + 1);
    assert!(dir.path().join("out/notes.txt").exists());
    assert!(dir.path().join("out/frame-final.svg").exists());
    assert!(
        !dir.path()
            .join(format!("out/frame-{:04}.svg", expected + 1))
            .exists()
    );
}
