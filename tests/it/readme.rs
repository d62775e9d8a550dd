//! The examples in README.md and docs/guide.md run as shown, so that they
//! cannot go stale (issue 16). The convention, also in docs/testing.md:
//!
//! - A ```` ```console ```` block is a transcript. `$ CMD` is a command; the
//!   lines up to the next `$ ` are what it prints, stdout and stderr together.
//!   The output must match exactly, except that `…` inside a line stands for
//!   any text (wall times, thread counts) and a line that is only `…` stands
//!   for any number of lines. A command must exit 0 unless it ends with the
//!   comment `# exit N`. Blank lines at the end of an output are ignored, so
//!   that a blank line may part one command from the next.
//! - In a ```` ```sh ```` block no output is shown, so each `clew` line must at
//!   least parse: it must not exit 2.
//! - The commands in `SKIPPED` are not run; anything else that is not `clew`
//!   fails the test, so that a new kind of example is a decision.
//!
//! Commands run with `sh -c` (examples use `>`, `|` and globs) in a scratch
//! directory per document, in document order, so a file one example writes is
//! there for the next; the directory links to the repository's `scenarios/`
//! and `tests/` so that paths read as they do from the root, while the files
//! the examples write stay out of the repository.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Interactive commands need a terminal and a person; the cargo lines build
/// or test the project itself. Matched as prefixes of the command line.
const SKIPPED: &[(&str, &str)] = &[
    ("cargo run --release", "opens the stepper"),
    ("clew step ", "the stepper is interactive"),
    ("clew replay ", "the stepper is interactive"),
    ("clew compare ", "compare is interactive"),
    ("cargo test", "the test suite itself"),
    ("CLEW_REGEN=1 cargo test", "rewrites the golden traces"),
];

/// A `clew` line of a ```sh block still running after this long has got past
/// argument parsing (clap refuses bad arguments before any work), so it is
/// stopped there: `clew experiment all` would otherwise run for minutes.
const PARSE_GRACE: Duration = Duration::from_secs(1);

/// A transcript command slower than this is stuck.
const RUN_LIMIT: Duration = Duration::from_secs(120);

#[derive(Debug)]
enum Example {
    /// A console command, its expected output lines and exit code.
    Shown {
        line: usize,
        command: String,
        output: Vec<String>,
        code: i32,
    },
    /// A sh-block command with no output shown.
    Bare { line: usize, command: String },
}

fn skip_reason(command: &str) -> Option<&'static str> {
    let c = command.trim();
    if c == "clew" {
        return Some("the stepper is interactive");
    }
    SKIPPED
        .iter()
        .find(|(prefix, _)| c.starts_with(prefix))
        .map(|&(_, why)| why)
}

/// The `# exit N` comment at the end of a command, else 0.
fn expected_code(command: &str) -> i32 {
    command
        .rsplit_once("# exit ")
        .and_then(|(_, n)| n.trim().parse().ok())
        .unwrap_or(0)
}

fn examples(doc: &str) -> Vec<Example> {
    let mut out = Vec::new();
    let mut fence: Option<&str> = None;
    for (i, line) in doc.lines().enumerate() {
        let n = i + 1;
        match fence {
            None => {
                if let Some(lang) = line.strip_prefix("```") {
                    fence = Some(lang.trim());
                }
            }
            Some(_) if line.starts_with("```") => fence = None,
            Some("console") => {
                if let Some(command) = line.strip_prefix("$ ") {
                    out.push(Example::Shown {
                        line: n,
                        command: command.to_string(),
                        output: Vec::new(),
                        code: expected_code(command),
                    });
                } else if let Some(Example::Shown { output, .. }) = out.last_mut() {
                    output.push(line.to_string());
                } else {
                    panic!("line {n}: a console block must start with `$ `");
                }
            }
            Some("sh") => {
                let command = line.trim();
                if !command.is_empty() && !command.starts_with('#') {
                    out.push(Example::Bare {
                        line: n,
                        command: command.to_string(),
                    });
                }
            }
            Some(_) => {}
        }
    }
    out
}

/// `…` in a line matches any text; a line that is only `…` any lines.
fn line_matches(want: &str, got: &str) -> bool {
    let parts: Vec<&str> = want.split('…').collect();
    if parts.len() == 1 {
        return want == got;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !got.starts_with(first) || got.len() < first.len() + last.len() || !got.ends_with(last) {
        return false;
    }
    let mut rest = &got[first.len()..got.len() - last.len()];
    for part in &parts[1..parts.len() - 1] {
        match rest.find(part) {
            Some(at) => rest = &rest[at + part.len()..],
            None => return false,
        }
    }
    true
}

fn lines_match(want: &[String], got: &[&str]) -> bool {
    match want.split_first() {
        None => got.is_empty(),
        Some((w, rest)) if w == "…" => (0..=got.len()).any(|k| lines_match(rest, &got[k..])),
        Some((w, rest)) => {
            !got.is_empty() && line_matches(w, got[0]) && lines_match(rest, &got[1..])
        }
    }
}

fn sandbox() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for name in ["scenarios", "tests"] {
        std::os::unix::fs::symlink(root.join(name), dir.path().join(name)).unwrap();
    }
    dir
}

fn shell(dir: &Path, command: &str) -> Command {
    let bin = Path::new(env!("CARGO_BIN_EXE_clew")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut c = Command::new("sh");
    // One pipe for both streams keeps their order as a terminal shows it.
    c.arg("-c")
        .arg(format!("exec 2>&1\n{command}"))
        .current_dir(dir)
        .env("PATH", path)
        .stdin(Stdio::null())
        .stderr(Stdio::null());
    c
}

/// Runs `command`; `limit` ends it early and gives `None` for a command
/// still running then.
fn run(dir: &Path, command: &str, limit: Duration) -> Option<(i32, String)> {
    let mut child = shell(dir, command).stdout(Stdio::piped()).spawn().unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut stdout, &mut s).unwrap();
        s
    });
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return Some((status.code().unwrap_or(-1), reader.join().unwrap()));
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Checks every example of `doc` (named `name` in messages); returns one
/// message per failure and prints what was skipped.
fn check(name: &str, doc: &str) -> Vec<String> {
    let dir = sandbox();
    let mut failures = Vec::new();
    for ex in examples(doc) {
        let (line, command) = match &ex {
            Example::Shown { line, command, .. } | Example::Bare { line, command } => {
                (*line, command.as_str())
            }
        };
        if let Some(why) = skip_reason(command) {
            println!("{name}:{line}: skipped ({why}): {command}");
            if let Example::Shown { output, .. } = &ex
                && !output.is_empty()
            {
                failures.push(format!(
                    "{name}:{line}: `{command}` is skipped, so it must show no output"
                ));
            }
            continue;
        }
        match &ex {
            Example::Shown { output, code, .. } => match run(dir.path(), command, RUN_LIMIT) {
                None => failures.push(format!("{name}:{line}: `{command}` did not end")),
                Some((got_code, got)) => {
                    // A blank line may part one command from the next.
                    let mut want = output.clone();
                    while want.last().is_some_and(|l| l.is_empty()) {
                        want.pop();
                    }
                    let got_lines: Vec<&str> = got.trim_end_matches('\n').lines().collect();
                    if !lines_match(&want, &got_lines) {
                        failures.push(format!(
                            "{name}:{line}: `{command}` prints something else now.\n--- shown:\n{}\n--- printed:\n{got}",
                            output.join("\n")
                        ));
                    }
                    if got_code != *code {
                        failures.push(format!(
                            "{name}:{line}: `{command}` exits {got_code}, the example says {code} (add or fix `# exit N`)"
                        ));
                    }
                }
            },
            Example::Bare { .. } => {
                if !command.starts_with("clew ") {
                    failures.push(format!(
                        "{name}:{line}: `{command}` is not a clew command: add it to SKIPPED with a reason"
                    ));
                    continue;
                }
                // `exec`, so that stopping it stops clew itself, not only sh.
                match run(dir.path(), &format!("exec {command}"), PARSE_GRACE) {
                    Some((2, out)) => failures.push(format!(
                        "{name}:{line}: `{command}` is refused (exit 2):\n{out}"
                    )),
                    Some(_) => {}
                    None => {
                        println!("{name}:{line}: parsed, stopped after {PARSE_GRACE:?}: {command}")
                    }
                }
            }
        }
    }
    failures
}

fn check_file(path: &str, at_least: usize) {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap();
    let shown = examples(&doc)
        .iter()
        .filter(|e| matches!(e, Example::Shown { .. }))
        .count();
    // A renamed fence would otherwise leave nothing checked.
    assert!(
        shown >= at_least,
        "{path}: only {shown} console examples found"
    );
    let failures = check(path, &doc);
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn the_readme_examples_run_as_shown() {
    check_file("README.md", 6);
}

#[test]
fn the_guide_examples_run_as_shown() {
    check_file("docs/guide.md", 20);
}

/// The README is the front door: what does not fit belongs in docs/.
#[test]
fn the_readme_stays_under_20_kb() {
    let len = std::fs::metadata(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .unwrap()
        .len();
    assert!(
        len <= 20_000,
        "README.md is {len} bytes; move detail to docs/"
    );
}

#[test]
fn a_stale_example_fails() {
    let doc = "```console\n$ clew verify missing.ron    # exit 2\nthe old message\n```\n\
               ```console\n$ clew algos    # exit 3\n…\n```\n\
               ```sh\nclew run --no-such-flag\nmake all\n```\n";
    let failures = check("stale.md", doc);
    assert_eq!(failures.len(), 4, "{failures:#?}");
    assert!(
        failures[0].contains("prints something else"),
        "{}",
        failures[0]
    );
    assert!(
        failures[1].contains("exits 0, the example says 3"),
        "{}",
        failures[1]
    );
    assert!(failures[2].contains("refused (exit 2)"), "{}", failures[2]);
    assert!(
        failures[3].contains("not a clew command"),
        "{}",
        failures[3]
    );
}

#[test]
fn the_ellipsis_stands_for_any_text() {
    let want = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(lines_match(
        &want(&["wall time   …"]),
        &["wall time   0.2 ms"]
    ));
    assert!(lines_match(&want(&["a … b … c"]), &["a 1 b 2 c"]));
    assert!(!lines_match(&want(&["a … b"]), &["a 1 c"]));
    assert!(lines_match(
        &want(&["x", "…", "z"]),
        &["x", "y1", "y2", "z"]
    ));
    assert!(lines_match(&want(&["x", "…", "z"]), &["x", "z"]));
    assert!(!lines_match(&want(&["x", "z"]), &["x", "y", "z"]));
    assert!(!lines_match(&want(&["ab…ba"]), &["aba"]));
    assert_eq!(expected_code("clew x    # exit 2"), 2);
    assert_eq!(expected_code("clew x"), 0);
}

/// GitHub's anchor for a heading: lower case, punctuation dropped, spaces
/// turned into hyphens.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The text of `doc` outside code blocks, where links and headings live.
fn prose(doc: &str) -> Vec<&str> {
    let mut fenced = false;
    doc.lines()
        .filter(|l| {
            if l.starts_with("```") {
                fenced = !fenced;
                return false;
            }
            !fenced
        })
        .collect()
}

/// Moving a section breaks links silently; every relative link and anchor in
/// the README and docs/ must lead somewhere.
#[test]
fn every_link_in_the_readme_and_docs_resolves() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut docs = vec![root.join("README.md")];
    for e in std::fs::read_dir(root.join("docs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "md") {
            docs.push(p);
        }
    }
    let anchors = |path: &Path| -> Vec<String> {
        let text = std::fs::read_to_string(path).unwrap();
        prose(&text)
            .into_iter()
            .filter(|l| l.starts_with('#'))
            .map(|l| anchor(l.trim_start_matches('#')))
            .collect()
    };
    let mut broken = Vec::new();
    for doc in &docs {
        let text = std::fs::read_to_string(doc).unwrap();
        for line in prose(&text) {
            for (i, _) in line.match_indices("](") {
                let rest = &line[i + 2..];
                let Some(end) = rest.find(')') else { continue };
                let link = &rest[..end];
                if link.contains("://") || link.starts_with("mailto:") {
                    continue;
                }
                let (file, frag) = link.split_once('#').unwrap_or((link, ""));
                let target = if file.is_empty() {
                    doc.clone()
                } else {
                    doc.parent().unwrap().join(file)
                };
                if !target.exists() {
                    broken.push(format!("{}: {link}: no such file", doc.display()));
                } else if !frag.is_empty()
                    && target.extension().is_some_and(|x| x == "md")
                    && !anchors(&target).iter().any(|a| a == frag)
                {
                    broken.push(format!("{}: {link}: no such heading", doc.display()));
                }
            }
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}
