//! `clew experiment SERIES --shard I/N` and `clew experiment merge`: the
//! slices of a sweep, joined, give exactly the bytes of the unsharded run;
//! an incomplete or mixed set of slices is refused with exit 2.

use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_clew");

fn clew(dir: &Path, args: &[&str]) -> (i32, String) {
    let out = Command::new(BIN)
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn merged_shards_are_the_unsharded_bytes() {
    for (series, n) in [("all", 3), ("fig5", 2), ("fig4b", 4), ("scaling", 3)] {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let (code, err) = clew(d, &["experiment", series, "--quick", "--out", "whole"]);
        assert_eq!(code, 0, "{err}");
        let mut dirs = Vec::new();
        for i in 1..=n {
            let out = format!("part{i}");
            let shard = format!("{i}/{n}");
            let (code, err) = clew(
                d,
                &[
                    "experiment",
                    series,
                    "--quick",
                    "--shard",
                    &shard,
                    "--out",
                    &out,
                ],
            );
            assert_eq!(code, 0, "{err}");
            let written = files(&d.join(&out));
            assert_eq!(written.len(), 1, "a shard writes only its slice");
            assert_eq!(written[0].0, format!("{series}.shard-{i}-of-{n}.csv"));
            dirs.push(out);
        }
        let mut args = vec!["experiment", "merge"];
        args.extend(dirs.iter().map(String::as_str));
        args.extend(["--out", "merged"]);
        let (code, err) = clew(d, &args);
        assert_eq!(code, 0, "{err}");
        assert!(
            err.contains(&format!("merged from {n} shard files")),
            "{series}: a merge says it merged, not ran: {err}"
        );
        assert_eq!(
            files(&d.join("merged")),
            files(&d.join("whole")),
            "{series}: merged files differ"
        );
    }
}

#[test]
fn slices_are_disjoint_and_together_cover_the_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mut total = 0;
    for i in 1..=3 {
        let shard = format!("{i}/3");
        let out = format!("p{i}");
        assert_eq!(
            clew(
                d,
                &[
                    "experiment",
                    "fig4a",
                    "--quick",
                    "--shard",
                    &shard,
                    "--out",
                    &out
                ]
            )
            .0,
            0
        );
        let text = std::fs::read_to_string(d.join(&out).join(format!("fig4a.shard-{i}-of-3.csv")))
            .unwrap();
        total += text.lines().count() - 2;
    }
    assert_eq!(
        clew(d, &["experiment", "fig4a", "--quick", "--out", "w"]).0,
        0
    );
    let whole = std::fs::read_to_string(d.join("w/fig4a.csv")).unwrap();
    assert_eq!(
        total,
        whole.lines().count() - 1,
        "every run in exactly one slice"
    );
}

#[test]
fn incomplete_or_mixed_slices_are_refused_with_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for i in 1..=2 {
        let shard = format!("{i}/2");
        let out = format!("p{i}");
        assert_eq!(
            clew(
                d,
                &[
                    "experiment",
                    "fig4a",
                    "--quick",
                    "--shard",
                    &shard,
                    "--out",
                    &out
                ]
            )
            .0,
            0
        );
    }
    assert_eq!(
        clew(
            d,
            &[
                "experiment",
                "fig4a",
                "--quick",
                "--seed",
                "9",
                "--shard",
                "1/2",
                "--out",
                "other"
            ]
        )
        .0,
        0
    );
    std::fs::create_dir(d.join("empty")).unwrap();
    let cases: [(&[&str], &str); 6] = [
        (
            &["experiment", "merge", "p1"],
            "shard 2/2 missing: run `clew experiment fig4a --shard 2/2`",
        ),
        (
            &["experiment", "merge", "p1", "p2", "other"],
            "another sweep",
        ),
        (
            &["experiment", "merge", "p1", "p1", "p2"],
            "are both shard 1/2",
        ),
        (&["experiment", "merge"], "needs the directories"),
        (
            &["experiment", "merge", "p1", "p2", "empty"],
            "empty: no shard files here",
        ),
        (&["experiment", "fig4a", "--shard", "0/2"], "give I/N"),
    ];
    for (args, want) in cases {
        let (code, err) = clew(d, args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
    }
    assert!(
        !d.join("results").exists(),
        "a refused merge writes nothing"
    );
}
