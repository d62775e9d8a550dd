//! The module boundaries of docs/ARCHITECTURE.md, checked on the source text.

use std::fs;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out
}

fn code_lines(path: &Path) -> Vec<(usize, String)> {
    fs::read_to_string(path)
        .unwrap()
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with("//"))
        .map(|(i, l)| (i + 1, l.to_string()))
        .collect()
}

/// The perception boundary: algorithm code never names the world or the body.
#[test]
fn algorithms_cannot_reach_ground_truth() {
    let forbidden = [
        "crate::world",
        "World",
        "Body",
        "crate::body::Body",
        "scenario",
    ];
    let mut hits = Vec::new();
    for file in rust_files(Path::new("src/algo")) {
        for (n, line) in code_lines(&file) {
            for word in forbidden {
                if line.contains(word) {
                    hits.push(format!("{}:{n}: {}", file.display(), line.trim()));
                }
            }
        }
    }
    assert!(
        hits.is_empty(),
        "algorithm code names ground truth:\n{}",
        hits.join("\n")
    );
}

/// Nothing below the TUI depends on ratatui.
#[test]
fn only_the_tui_uses_ratatui() {
    let mut hits = Vec::new();
    for file in rust_files(Path::new("src")) {
        if file.starts_with("src/tui") {
            continue;
        }
        for (n, line) in code_lines(&file) {
            if line.contains("ratatui") || line.contains("crossterm") {
                hits.push(format!("{}:{n}", file.display()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "ratatui outside src/tui:\n{}",
        hits.join("\n")
    );
}
