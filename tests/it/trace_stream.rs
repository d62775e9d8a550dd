//! Traces are read as streams: `trace info`, `trace at` and `verify` give
//! the same answers from a file, from a pipe and from a gzipped file, and a
//! file laid out by hand reads like the text it is.

use clew::trace;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_clew");

/// Exit code, stdout and stderr of clew, with `stdin` fed to it.
fn clew(args: &[&str], stdin: &[u8]) -> (i32, String, String) {
    let mut child = Command::new(BIN)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let bytes = stdin.to_vec();
    let feeder = std::thread::spawn(move || {
        // clew may stop reading early (an error): a broken pipe is fine.
        let _ = input.write_all(&bytes);
    });
    let out = child.wait_with_output().unwrap();
    feeder.join().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn golden(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("traces")
        .join(name)
}

/// A trace of a few hundred events written by clew, in `dir`.
fn recorded(dir: &Path, name: &str) -> PathBuf {
    let path = dir.join(name);
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/holes-10x10.ron");
    let (code, _, err) = clew(
        &[
            "run",
            scenario.to_str().unwrap(),
            "--algo",
            "movable-epsilon",
            "--trace-out",
            path.to_str().unwrap(),
        ],
        b"",
    );
    assert_eq!(code, 0, "{err}");
    path
}

#[test]
fn a_pipe_answers_as_the_file_does() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["t.ron", "t.ron.gz"] {
        let path = recorded(dir.path(), name);
        let bytes = std::fs::read(&path).unwrap();
        let file = path.to_str().unwrap();
        for args in [
            vec!["trace", "info"],
            vec!["verify"],
            vec!["trace", "at"],
            vec!["trace", "at", "--event"],
        ] {
            let with = |f: &str| {
                let mut a = args.clone();
                a.push(f);
                if args.contains(&"at") {
                    a.push("137");
                }
                a.iter().map(|s| s.to_string()).collect::<Vec<_>>()
            };
            let on_file = with(file);
            let on_file: Vec<&str> = on_file.iter().map(String::as_str).collect();
            let (code, out, err) = clew(&on_file, b"");
            assert_eq!(code, 0, "{on_file:?}: {err}");
            let on_pipe = with("/dev/stdin");
            let on_pipe: Vec<&str> = on_pipe.iter().map(String::as_str).collect();
            let (pcode, pout, perr) = clew(&on_pipe, &bytes);
            assert_eq!(pcode, 0, "{on_pipe:?}: {perr}");
            assert_eq!(pout.replace("/dev/stdin", file), out, "{args:?}");
        }
    }
}

#[test]
fn trace_at_matches_the_stepper_s_timeline_at_every_step() {
    let dir = tempfile::tempdir().unwrap();
    let path = recorded(dir.path(), "t.ron");
    let f = trace::read(&path).unwrap();
    let timeline = f.timeline().unwrap();
    let algorithm = f.trace.algorithm.clone();
    let total = timeline.crossing_count();
    for k in [0, 1, 2, total / 3, total / 2, total - 1, total] {
        let (code, out, err) = clew(
            &["trace", "at", path.to_str().unwrap(), &k.to_string()],
            b"",
        );
        assert_eq!(code, 0, "{err}");
        let applied = timeline.step_position(k);
        let first = out.lines().next().unwrap();
        assert!(
            first.ends_with(&format!(
                "at step {k} of {total} (after {applied} of {} events)",
                timeline.len()
            )),
            "{first}"
        );
        let state = timeline.at(applied);
        let described = clew::replay::describe(&state, &algorithm).replace('\n', "\n  ");
        assert!(
            out.ends_with(&format!("  {described}\n")),
            "step {k}:\n{out}"
        );
    }
    let past = (total + 1).to_string();
    let (code, _, err) = clew(&["trace", "at", path.to_str().unwrap(), &past], b"");
    assert_eq!(code, 2);
    assert!(err.contains("past the end"), "{err}");
}

#[test]
fn a_layout_clew_does_not_write_reads_as_its_text_says() {
    let dir = tempfile::tempdir().unwrap();
    let original = golden("movable-epsilon-holes-5x5.ron");
    let text = std::fs::read_to_string(&original).unwrap();
    let t = trace::from_str(&text, "x").unwrap();
    // A comment and a blank line among the event lines: still RON, still
    // the same trace.
    let lines: Vec<&str> = text.lines().collect();
    let open = lines.iter().position(|l| *l == "    events: [").unwrap();
    let mut edited: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    edited.insert(open + 3, "        // a note by hand".into());
    edited.insert(open + 2, String::new());
    let edited = edited.join("\n") + "\n";
    let path = dir.path().join("edited.ron");
    std::fs::write(&path, &edited).unwrap();
    let f = trace::read(&path).unwrap();
    assert_eq!(f.trace, t);
    let (code, out, err) = clew(&["verify", path.to_str().unwrap()], b"");
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("identical"), "{out}");
    // A pipe cannot be read twice: the stream says which line it cannot
    // read, with exit 2.
    let (code, _, err) = clew(&["trace", "info", "/dev/stdin"], edited.as_bytes());
    assert_eq!(code, 2);
    assert!(
        err.starts_with(&format!(
            "clew: /dev/stdin:{}:1: not laid out as clew writes a trace",
            open + 3
        )),
        "{err}"
    );
    // All on one line: read whole, the same trace.
    let events: Vec<&str> = lines[open + 1..]
        .iter()
        .take_while(|l| **l != "    ],")
        .map(|l| l.trim().trim_end_matches(','))
        .collect();
    let one_line = format!(
        "{}    events: [{}],\n)\n",
        lines[..open].join("\n") + "\n",
        events.join(", ")
    );
    let path = dir.path().join("one-line.ron");
    std::fs::write(&path, &one_line).unwrap();
    assert_eq!(trace::read(&path).unwrap().trace, t);
    // A byte-order mark, as some editors write.
    let path = dir.path().join("bom.ron");
    std::fs::write(&path, format!("\u{feff}{text}")).unwrap();
    assert_eq!(trace::read(&path).unwrap().trace, t);
    // After the events, what the whole-text parser says goes: an unclosed
    // comment, a non-breaking space (not RON's whitespace).
    let close = lines.iter().rposition(|l| *l == "    ],").unwrap();
    for tail in [")\n/* never closed\n", ")\u{a0}\n", ")\n// fine\n\n"] {
        let text = lines[..=close].join("\n") + "\n" + tail;
        let path = dir.path().join("tail.ron");
        std::fs::write(&path, &text).unwrap();
        let streamed = trace::read(&path)
            .map(|f| f.trace)
            .map_err(|e| e.to_string());
        let whole = trace::from_str(&text, &clew::text::path(&path)).map_err(|e| e.to_string());
        assert_eq!(streamed, whole, "{tail:?}");
    }
    // A field after the events cannot change what was read already: it is
    // refused, and says where it should go.
    let bounded = std::fs::read_to_string(golden("movable-epsilon-holes-5x5-max25.ron")).unwrap();
    let lines: Vec<&str> = bounded.lines().collect();
    let budget = lines
        .iter()
        .position(|l| l.starts_with("    max_crossings: Some"))
        .unwrap();
    let mut moved: Vec<&str> = lines.clone();
    let field = moved.remove(budget);
    let close = moved.iter().rposition(|l| *l == "    ],").unwrap();
    moved.insert(close + 1, field);
    let path = dir.path().join("moved.ron");
    std::fs::write(&path, moved.join("\n") + "\n").unwrap();
    let err = trace::read(&path).unwrap_err().to_string();
    assert!(err.contains("fields after its events"), "{err}");
    // A required field after the events: a file is read whole, a pipe is
    // told where the field belongs (not that it is missing).
    let start = lines
        .iter()
        .position(|l| *l == "    summary: Summary(")
        .unwrap();
    let end = start + lines[start..].iter().position(|l| *l == "    ),").unwrap();
    let mut moved: Vec<&str> = lines[..start].to_vec();
    moved.extend(&lines[end + 1..]);
    let close = moved.iter().rposition(|l| *l == "    ],").unwrap();
    for (i, l) in lines[start..=end].iter().enumerate() {
        moved.insert(close + 1 + i, l);
    }
    let text = moved.join("\n") + "\n";
    let path = dir.path().join("summary-last.ron");
    std::fs::write(&path, &text).unwrap();
    assert_eq!(
        trace::read(&path).unwrap().trace,
        trace::from_str(&bounded, "x").unwrap()
    );
    let (code, _, err) = clew(&["trace", "info", "/dev/stdin"], text.as_bytes());
    assert_eq!(code, 2);
    assert!(
        err.contains("no `summary` field, or comes after the events"),
        "{err}"
    );
}

#[test]
fn a_bad_token_deep_in_a_streamed_file_is_located() {
    let dir = tempfile::tempdir().unwrap();
    let path = recorded(dir.path(), "t.ron");
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let last = lines
        .iter()
        .rposition(|l| l.starts_with("        \""))
        .unwrap();
    // After the line's first token.
    let quote = lines[last].find('"').unwrap();
    let at = quote + lines[last][quote..].find(' ').unwrap() + 1;
    let col = at + 1;
    let mut edited: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    edited[last].insert_str(at, "bogus ");
    let bad = dir.path().join("bad.ron");
    std::fs::write(&bad, edited.join("\n") + "\n").unwrap();
    for args in [vec!["trace", "info"], vec!["verify"], vec!["trace", "at"]] {
        let mut a = args.clone();
        a.push(bad.to_str().unwrap());
        if args.contains(&"at") {
            a.push("3");
        }
        let (code, _, err) = clew(&a, b"");
        assert_eq!(code, 2, "{a:?}");
        assert!(
            err.starts_with(&format!(
                "clew: {}:{}:{col}: `bogus` is not an event token",
                bad.display(),
                last + 1
            )),
            "{a:?}: {err}"
        );
    }
    // An event the scenario does not allow is found by reading the file
    // again to its token.
    let mut edited: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    let crossing = |tok: &str| {
        tok.len() > 1
            && tok.starts_with(['e', 't', 'v', 'r'])
            && tok[1..].bytes().all(|b| b.is_ascii_digit())
    };
    let tokens: Vec<String> = edited[last]
        .split(' ')
        .map(|tok| {
            if crossing(tok) {
                format!("{}9", &tok[..1])
            } else {
                tok.to_string()
            }
        })
        .collect();
    edited[last] = tokens.join(" ");
    std::fs::write(&bad, edited.join("\n") + "\n").unwrap();
    let (code, _, err) = clew(&["trace", "at", bad.to_str().unwrap(), "1"], b"");
    assert_eq!(code, 2);
    assert!(
        err.starts_with(&format!("clew: {}:{}:", bad.display(), last + 1))
            && err.contains("contradicts the scenario"),
        "{err}"
    );
}
