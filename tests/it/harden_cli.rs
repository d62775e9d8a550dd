//! The edges of the process, as issue 12 found them: closed pipes and full
//! disks, unbounded reads, `--force` over things that are not files, hostile
//! names, exit codes, extreme positions, files that are not traces, import
//! names and syncs, stale temporary files, experiment output sets and the
//! trace seed. Each test fails without its fix. (Signals: tests/signals_tmux.rs.)

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_clew");

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn scenario(name: &str) -> String {
    root().join("scenarios").join(name).display().to_string()
}

fn golden() -> String {
    root()
        .join("traces/knots-door-holes-5x5.ron")
        .display()
        .to_string()
}

struct Out {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

fn run_with(args: &[&str], stdout: Stdio, stdin: Stdio) -> Out {
    let out = Command::new(BIN)
        .args(args)
        .stdout(stdout)
        .stdin(stdin)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    Out {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn clew(args: &[&str]) -> Out {
    run_with(args, Stdio::piped(), Stdio::null())
}

fn in_dir(dir: &Path, args: &[&str]) -> Out {
    let out = Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    Out {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Commands that print to stdout, each as a user would run it.
fn printing_commands() -> Vec<Vec<String>> {
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    let default = scenario("default.ron");
    let lattice = scenario("lattice-4x4.ron");
    let g = golden();
    vec![
        s(&["algos"]),
        s(&["scenario", "check", &default]),
        s(&["scenario", "show", &default]),
        s(&["scenario", "export", &default, "--json"]),
        s(&["scenario", "export", &default]),
        s(&["scenario", "gen", "cycle", "5"]),
        s(&["run", &lattice, "--algo", "movable-epsilon"]),
        s(&["run", &lattice, "--algo", "movable-epsilon", "--json"]),
        s(&["trace", "info", &g]),
        s(&["trace", "at", &g, "5"]),
        s(&["verify", &g]),
        s(&["distinguish", &lattice, &lattice]),
    ]
}

#[test]
fn a_closed_pipe_ends_every_command_quietly_with_141() {
    for args in printing_commands() {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        // The reader is gone before clew writes a byte, as in
        // `clew algos | (exec 0<&-; true)` when the shell is quick.
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let out = run_with(&args, Stdio::from(writer), Stdio::null());
        assert_eq!(out.code, Some(141), "{args:?}: {}", out.stderr);
        assert_eq!(
            out.stderr, "",
            "{args:?}: a closed pipe is not worth a message"
        );
    }
}

#[test]
fn a_full_disk_is_one_line_and_exit_1() {
    for args in printing_commands() {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let full = std::fs::File::create("/dev/full").unwrap();
        let out = run_with(&args, Stdio::from(full), Stdio::null());
        assert_eq!(out.code, Some(1), "{args:?}: {}", out.stderr);
        assert_eq!(out.stderr.lines().count(), 1, "{args:?}: {}", out.stderr);
        assert!(
            out.stderr.contains("standard output: cannot write") && !out.stderr.contains("panick"),
            "{args:?}: {}",
            out.stderr
        );
    }
}

#[test]
fn a_long_output_cut_by_head_is_not_a_panic() {
    let out = Command::new("bash")
        .arg("-c")
        .arg(format!(
            "\"{BIN}\" trace at \"{}\" 30 | head -1 >/dev/null; echo \"${{PIPESTATUS[0]}}\"",
            golden()
        ))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    let code = String::from_utf8_lossy(&out.stdout);
    assert!(
        !err.contains("panick") && !err.contains("Broken pipe"),
        "{err}"
    );
    // 0 when clew wrote everything before head closed the pipe, else 141.
    assert!(matches!(code.trim(), "0" | "141"), "exit {code}: {err}");
}

#[test]
fn endless_and_huge_inputs_stop_at_the_limit_with_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let out_dir = out_dir.to_str().unwrap();
    for args in [
        vec!["scenario", "check", "/dev/zero"],
        vec!["trace", "info", "/dev/zero"],
        vec!["scenario", "import", "/dev/zero", "--out", out_dir],
    ] {
        let started = Instant::now();
        let out = clew(&args);
        assert_eq!(out.code, Some(2), "{args:?}: {}", out.stderr);
        assert!(out.stderr.contains("MiB"), "{args:?}: {}", out.stderr);
        assert!(started.elapsed() < Duration::from_secs(30));
    }
    // A 3 GB sparse file is refused after reading the limit, not all of it.
    let sparse = dir.path().join("sparse.ron");
    std::fs::File::create(&sparse)
        .unwrap()
        .set_len(3 << 30)
        .unwrap();
    let started = Instant::now();
    let out = clew(&["scenario", "check", sparse.to_str().unwrap()]);
    assert_eq!(out.code, Some(2), "{}", out.stderr);
    assert!(out.stderr.contains("256 MiB"), "{}", out.stderr);
    assert!(started.elapsed() < Duration::from_secs(10));
}

/// A large scenario whose mistake is found after parsing is located in
/// memory of the order of the file: 5 million edges and no rotation, under
/// a 300 MB address-space limit (the lexer that placed the error once held
/// every token, 1 GB for these 30 MB). The exchange JSON is held to the
/// same limit.
#[test]
fn a_late_error_in_a_large_scenario_is_located_in_bounded_memory() {
    let dir = tempfile::tempdir().unwrap();
    let ron = dir.path().join("big.ron");
    let mut text = String::from("Scenario(name: \"big\", world: Embedded(edges: [");
    text.push_str(&"(0,1),".repeat(5_000_000));
    text.push_str("]))\n");
    std::fs::write(&ron, &text).unwrap();
    let json = dir.path().join("big.json");
    let mut text = String::from("{\"start\": 0, \"start_port\": 0, \"vertices\": [");
    text.push_str(&"{\"doors\": []},".repeat(4_500_000));
    text.push_str("{\"doors\": []}]}\n");
    std::fs::write(&json, &text).unwrap();
    for (file, want) in [
        (
            &ron,
            "big.ron:1:23: world: an Embedded world needs `positions` or `rotation`",
        ),
        (&json, "big.json:1:56000057: more than 4000000 vertices"),
    ] {
        let out = Command::new("sh")
            .arg("-c")
            .arg(format!(
                "ulimit -v 300000 && exec {BIN} scenario show \"$0\""
            ))
            .arg(file)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.contains(want), "{err}");
    }
    // Door ends are capped over the whole file, not per vertex.
    let mut text = String::from("{\"start\": 0, \"start_port\": 0, \"vertices\": [");
    for _ in 0..3 {
        text.push_str("{\"doors\": [");
        text.push_str(&"null,".repeat(3_000_000));
        text.push_str("null]},");
    }
    text.push_str("{\"doors\": []}]}\n");
    std::fs::write(&json, &text).unwrap();
    let out = clew(&["scenario", "show", json.to_str().unwrap()]);
    assert_eq!(out.code, Some(2), "{}", out.stderr);
    assert!(
        out.stderr
            .contains("more than 8000000 doors in all: a world has at most 4000000 edges"),
        "{}",
        out.stderr
    );
}
#[test]
fn pipes_and_dev_stdin_stay_usable_and_directories_are_refused() {
    let text = std::fs::read(scenario("lattice-4x4.ron")).unwrap();
    let mut child = Command::new(BIN)
        .args(["scenario", "check", "/dev/stdin"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child.stdin.take().unwrap().write_all(&text).unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("ok  lattice-4x4"));

    // nauty-geng | nauty-planarg | clew scenario import /dev/stdin
    let dir = tempfile::tempdir().unwrap();
    let pc = std::fs::read(root().join("tests/data/planar4.pc")).unwrap();
    let mut child = Command::new(BIN)
        .args(["scenario", "import", "/dev/stdin", "--out"])
        .arg(dir.path().join("g"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(&pc).unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stderr).contains("clew: /dev/stdin: wrote"));

    for args in [
        vec!["scenario", "check", "/tmp"],
        vec!["scenario", "show", "/tmp"],
        vec!["trace", "info", "/tmp"],
        vec!["verify", "/tmp"],
        vec!["scenario", "import", "/tmp", "--out", "/tmp/never"],
    ] {
        let started = Instant::now();
        let out = clew(&args);
        assert_eq!(out.code, Some(2), "{args:?}: {}", out.stderr);
        assert!(out.stderr.contains("directory"), "{args:?}: {}", out.stderr);
        assert!(started.elapsed() < Duration::from_secs(5));
    }
}

#[test]
fn a_fifo_is_read_as_a_stream_and_an_endless_one_stops_at_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("f.ron");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || {
            std::fs::write(&fifo, std::fs::read(scenario("lattice-4x4.ron")).unwrap()).unwrap();
        })
    };
    let out = clew(&["scenario", "check", fifo.to_str().unwrap()]);
    writer.join().unwrap();
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    let endless = Command::new("sh")
        .arg("-c")
        .arg(format!("yes > '{}' 2>/dev/null", fifo.display()))
        .spawn()
        .unwrap();
    let out = clew(&["trace", "info", fifo.to_str().unwrap()]);
    let _ = endless.wait_with_output();
    assert_eq!(out.code, Some(2), "{}", out.stderr);
    assert!(out.stderr.contains("256 MiB"), "{}", out.stderr);
}

fn lattice_run(out_flag: &str, target: &Path, force: bool) -> Out {
    let mut args = vec![
        "run".to_string(),
        scenario("lattice-4x4.ron"),
        "--algo".into(),
        "knots-door".into(),
        out_flag.into(),
        target.display().to_string(),
    ];
    if force {
        args.push("--force".into());
    }
    clew(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

#[test]
fn force_replaces_regular_files_only() {
    let dir = tempfile::tempdir().unwrap();
    // A FIFO and a directory, with and without --force.
    let fifo = dir.path().join("fifo");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let sub = dir.path().join("sub");
    std::fs::create_dir(&sub).unwrap();
    for target in [&fifo, &sub] {
        for force in [false, true] {
            for flag in ["--trace-out", "--map-out"] {
                let out = lattice_run(flag, target, force);
                assert_eq!(out.code, Some(2), "{target:?} {flag}: {}", out.stderr);
                assert!(out.stdout.is_empty(), "the run started: {}", out.stdout);
            }
        }
    }
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo_like()
    );
    assert!(sub.is_dir());
    // /dev/null is a character device: never replaced, even by root.
    let out = lattice_run("--map-out", Path::new("/dev/null"), true);
    assert_eq!(out.code, Some(2), "{}", out.stderr);
    assert!(out.stderr.contains("character device"), "{}", out.stderr);
    let null = std::fs::metadata("/dev/null").unwrap();
    assert!(!null.is_file());
    // A device made by mknod (as root).
    let dev = dir.path().join("dev");
    if Command::new("mknod")
        .arg(&dev)
        .args(["c", "1", "3"])
        .status()
        .is_ok_and(|s| s.success())
    {
        let out = lattice_run("--trace-out", &dev, true);
        assert_eq!(out.code, Some(2), "{}", out.stderr);
        assert!(!std::fs::metadata(&dev).unwrap().is_file());
    }
    // A regular file is replaced with --force.
    let file = dir.path().join("t.ron");
    std::fs::write(&file, "old").unwrap();
    assert_eq!(lattice_run("--trace-out", &file, false).code, Some(2));
    assert_eq!(lattice_run("--trace-out", &file, true).code, Some(0));
    assert_ne!(std::fs::read_to_string(&file).unwrap(), "old");
}

trait FifoLike {
    fn is_fifo_like(&self) -> bool;
}

impl FifoLike for std::fs::FileType {
    fn is_fifo_like(&self) -> bool {
        use std::os::unix::fs::FileTypeExt;
        self.is_fifo()
    }
}

#[test]
fn a_symlink_is_never_written_through_or_over_in_any_command() {
    let dir = tempfile::tempdir().unwrap();
    let real = dir.path().join("real.ron");
    std::fs::write(&real, "keep").unwrap();
    let link = dir.path().join("link.ron");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let dangling = dir.path().join("dangling.ron");
    std::os::unix::fs::symlink(dir.path().join("nowhere"), &dangling).unwrap();
    let default = scenario("default.ron");
    for target in [&link, &dangling] {
        let t = target.to_str().unwrap();
        for args in [
            vec!["run", &default, "--algo", "knots-door", "--trace-out", t],
            vec!["run", &default, "--algo", "knots-door", "--map-out", t],
            vec!["scenario", "export", &default, "--out", t],
            vec!["scenario", "gen", "cycle", "4", "--out", t],
            vec!["export", &golden(), "--cast", t],
        ] {
            for force in [false, true] {
                let mut args = args.clone();
                if force {
                    args.push("--force");
                }
                let out = clew(&args);
                assert_eq!(out.code, Some(2), "{args:?}: {}", out.stderr);
                assert!(
                    out.stderr.contains("symbolic link") && !out.stderr.contains("already exists"),
                    "{args:?}: {}",
                    out.stderr
                );
            }
        }
    }
    assert_eq!(std::fs::read_to_string(&real).unwrap(), "keep");
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(!dir.path().join("nowhere").exists());
}

#[test]
fn unusable_output_paths_exit_2_before_the_run_with_a_true_message() {
    let dir = tempfile::tempdir().unwrap();
    let default = scenario("default.ron");
    let sys = "/sys/clew-test.ron";
    let slash = format!("{}/", dir.path().join("t.ron").display());
    std::fs::write(dir.path().join("file"), "").unwrap();
    let through_a_file = dir.path().join("file/t.ron").display().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["run", &default, "--algo", "knots-door", "--trace-out", sys],
            "cannot create files in /sys",
        ),
        (
            vec!["run", &default, "--algo", "knots-door", "--map-out", sys],
            "cannot create files in /sys",
        ),
        (
            vec![
                "run",
                &default,
                "--algo",
                "knots-door",
                "--trace-out",
                &slash,
            ],
            "ends in `/`",
        ),
        (
            vec![
                "run",
                &default,
                "--algo",
                "knots-door",
                "--trace-out",
                &through_a_file,
            ],
            "file is not a directory",
        ),
        (
            vec!["scenario", "gen", "cycle", "4", "--out", sys],
            "cannot create files in /sys",
        ),
        (
            vec!["scenario", "export", &default, "--out", &slash],
            "ends in `/`",
        ),
    ];
    for (args, want) in cases {
        let out = clew(&args);
        assert_eq!(out.code, Some(2), "{args:?}: {}", out.stderr);
        assert!(out.stderr.contains(want), "{args:?}: {}", out.stderr);
        assert!(
            out.stdout.is_empty(),
            "{args:?}: ran before refusing: {}",
            out.stdout
        );
    }
    // As a user without root, a read-only directory is refused the same way.
    let ro = dir.path().join("ro");
    std::fs::create_dir(&ro).unwrap();
    std::fs::set_permissions(&ro, std::os::unix::fs::PermissionsExt::from_mode(0o555)).unwrap();
    if std::fs::File::create(ro.join("probe")).is_err() {
        let t = ro.join("t.ron");
        let out = lattice_run("--trace-out", &t, false);
        assert_eq!(out.code, Some(2), "{}", out.stderr);
        assert!(out.stderr.contains("cannot create files"), "{}", out.stderr);
    }
}

#[test]
fn experiment_checks_every_output_first_and_an_existing_file_is_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let out = clew(&[
        "experiment",
        "fig4a",
        "--quick",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.code, Some(2), "{}", out.stderr);
    assert!(out.stderr.contains("not a directory"), "{}", out.stderr);
    // One unusable file of the set: refused before any run, nothing written,
    // so the rerun does not ask for --force.
    let res = dir.path().join("res");
    std::fs::create_dir_all(res.join("fig4a.md")).unwrap();
    let quick = [
        "experiment",
        "fig4a",
        "--quick",
        "--sizes",
        "3",
        "--out",
        res.to_str().unwrap(),
    ];
    for force in [false, true] {
        let mut args = quick.to_vec();
        if force {
            args.push("--force");
        }
        let out = clew(&args);
        assert_eq!(out.code, Some(2), "{}", out.stderr);
        assert!(out.stderr.contains("fig4a.md"), "{}", out.stderr);
        assert!(!res.join("fig4a.csv").exists(), "a partial set was written");
    }
    std::fs::remove_dir(res.join("fig4a.md")).unwrap();
    let out = clew(&quick);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    for f in ["fig4a.csv", "fig4a.svg", "fig4a.md"] {
        assert!(res.join(f).is_file(), "{f}");
    }
    let out = clew(&quick);
    assert_eq!(out.code, Some(2), "{}", out.stderr);
    assert!(out.stderr.contains("--force"), "{}", out.stderr);
}

fn hostile_scenario(dir: &Path) -> PathBuf {
    let p = dir.join("pwned.ron");
    std::fs::write(
        &p,
        r#"Scenario(name: "\u{1b}[2J\u{1b}[31mPWNED", description: "a\u{7}b\u{9b}c", world: Cycle(n: 4))"#,
    )
    .unwrap();
    p
}

#[test]
fn control_characters_in_names_are_shown_not_obeyed() {
    let dir = tempfile::tempdir().unwrap();
    let p = hostile_scenario(dir.path());
    let p = p.to_str().unwrap();
    let trace = dir.path().join("t.ron");
    let t = trace.to_str().unwrap();
    assert_eq!(
        clew(&["run", p, "--algo", "knots-door", "--trace-out", t]).code,
        Some(0)
    );
    for args in [
        vec!["scenario", "check", p],
        vec!["scenario", "show", p],
        vec!["run", p, "--algo", "knots-door"],
        vec!["run", p, "--algo", "knots-door", "--json"],
        vec!["trace", "info", t],
        vec!["trace", "at", t, "2"],
        vec!["verify", t],
        vec!["scenario", "export", p],
        vec!["scenario", "export", p, "--json"],
    ] {
        let out = clew(&args);
        assert_eq!(out.code, Some(0), "{args:?}: {}", out.stderr);
        for bad in ['\u{1b}', '\u{7}', '\u{9b}'] {
            assert!(
                !out.stdout.contains(bad) && !out.stderr.contains(bad),
                "{args:?} printed {bad:?} raw:\n{}",
                out.stdout
            );
        }
        let names_it = !(matches!(args[..2], ["trace", "at"] | ["verify", _])
            || args[1] == "export" && args.contains(&"--json"));
        assert!(
            !names_it || out.stdout.contains("PWNED"),
            "{args:?}: {}",
            out.stdout
        );
    }
    // A file name with a control character, in an error.
    let odd = dir.path().join("a\u{1b}[2Jb.ron");
    let out = clew(&["scenario", "check", odd.to_str().unwrap()]);
    assert_eq!(out.code, Some(2));
    assert!(!out.stderr.contains('\u{1b}'), "{}", out.stderr);
    assert!(out.stderr.contains("a\\u{1b}[2Jb.ron"), "{}", out.stderr);
}

#[test]
fn echoed_input_is_cut_to_a_readable_length() {
    let dir = tempfile::tempdir().unwrap();
    let long = "A".repeat(1_000_000);
    let files = [
        format!("Scenario(name: \"x\", world: {long}(n: 3))"),
        format!(
            "Scenario(name: \"x\", {}: 3, world: Cycle(n: 3))",
            long.to_lowercase()
        ),
    ];
    for (i, text) in files.iter().enumerate() {
        let p = dir.path().join(format!("{i}.ron"));
        std::fs::write(&p, text).unwrap();
        let out = clew(&["scenario", "check", p.to_str().unwrap()]);
        assert_eq!(out.code, Some(2));
        assert!(out.stderr.len() < 600, "{} bytes", out.stderr.len());
        assert!(out.stderr.contains("more characters"), "{}", out.stderr);
    }
    // The longest argument Linux passes is 128 KiB.
    let long = "q".repeat(100_000);
    let out = clew(&["run", &scenario("default.ron"), "--algo", &long]);
    assert_eq!(out.code, Some(2));
    assert!(out.stderr.len() < 800, "{} bytes", out.stderr.len());
    assert!(out.stderr.contains("choose one of"), "{}", out.stderr);
}

#[test]
fn extreme_positions_are_refused_never_nan() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("far.ron");
    std::fs::write(
        &p,
        "Scenario(name: \"far\", world: Embedded(positions: Some([(1e308, 1e308), (-1e308, -1e308)]), edges: [(0, 1)]))",
    )
    .unwrap();
    let out = clew(&["scenario", "check", p.to_str().unwrap()]);
    assert_eq!(out.code, Some(2), "{}", out.stdout);
    assert!(out.stderr.contains("positions"), "{}", out.stderr);
    // Within the bound, drawings stay finite.
    std::fs::write(
        &p,
        "Scenario(name: \"far\", world: Embedded(positions: Some([(1e9, 1e9), (-1e9, -1e9), (1e9, -1e9)]), edges: [(0, 1), (1, 2), (2, 0)]))",
    )
    .unwrap();
    let t = dir.path().join("t.ron");
    let out = clew(&[
        "run",
        p.to_str().unwrap(),
        "--algo",
        "knots-door",
        "--trace-out",
        t.to_str().unwrap(),
    ]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    let svg = dir.path().join("svg");
    let out = clew(&[
        "export",
        t.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    for f in std::fs::read_dir(&svg).unwrap() {
        let text = std::fs::read_to_string(f.unwrap().path()).unwrap();
        assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
    }
}

#[test]
fn files_that_are_not_traces_are_told_so() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let json = write("a.json", "{\"a\": [1, 2]}");
    let exported = clew(&["scenario", "export", &scenario("default.ron"), "--json"]).stdout;
    let world = write("w.json", &exported);
    let readme = root().join("README.md").display().to_string();
    let cargo = root().join("Cargo.toml").display().to_string();
    let text = write("notes.txt", "just some notes\nand more");
    let cases = [
        (json, "this is JSON"),
        (world, "exchange form"),
        (readme, "Markdown"),
        (cargo, "TOML"),
        (text, "text that begins `just some notes`"),
    ];
    for (file, want) in cases {
        let out = clew(&["trace", "info", &file]);
        assert_eq!(out.code, Some(2));
        assert!(
            out.stderr.contains("not a clew trace") && out.stderr.contains(want),
            "{file}: {}",
            out.stderr
        );
        assert!(!out.stderr.contains("truncated"), "{}", out.stderr);
    }
    let good = std::fs::read_to_string(golden()).unwrap();
    let no_format: String = good
        .lines()
        .filter(|l| !l.trim_start().starts_with("format:"))
        .map(|l| format!("{l}\n"))
        .collect();
    let (head, rest) = good.split_once("    summary:").unwrap();
    let no_summary = format!("{head}{}", &rest[rest.find("    events:").unwrap()..]);
    let cases = [
        (write("nf.ron", &no_format), "no `format` field"),
        (write("ns.ron", &no_summary), "no `summary` field"),
        (
            write("garbage.ron", &format!("{good}garbage")),
            "text follows the end of the trace",
        ),
        (write("cut.ron", &good[..good.len() / 2]), "truncated"),
    ];
    for (file, want) in cases {
        let out = clew(&["verify", &file]);
        assert_eq!(out.code, Some(2));
        assert!(out.stderr.contains(want), "{file}: {}", out.stderr);
    }
    // Without a terminal, replay points at the commands that read traces.
    let out = clew(&["replay", &golden()]);
    assert_eq!(out.code, Some(2));
    assert!(
        out.stderr.contains("trace info") && out.stderr.contains("verify"),
        "{}",
        out.stderr
    );
    assert!(!out.stderr.contains("clew run SCENARIO"), "{}", out.stderr);
}

#[test]
fn a_trace_seed_other_than_none_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let good = std::fs::read_to_string(golden()).unwrap();
    assert!(good.contains("seed: None"));
    let p = dir.path().join("seed.ron");
    std::fs::write(&p, good.replace("seed: None", "seed: Some(3)")).unwrap();
    for cmd in [&["trace", "info"][..], &["verify"]] {
        let mut args = cmd.to_vec();
        args.push(p.to_str().unwrap());
        let out = clew(&args);
        assert_eq!(out.code, Some(2), "{}", out.stdout);
        assert!(out.stderr.contains("seed"), "{}", out.stderr);
    }
}

/// A planar_code file of `count` stars K1,3 (19 bytes each).
fn stars(count: usize) -> Vec<u8> {
    let mut bytes = b">>planar_code<<".to_vec();
    for _ in 0..count {
        bytes.extend([4, 4, 0, 4, 0, 4, 0, 1, 2, 3, 0]);
    }
    bytes
}

#[test]
fn import_names_are_one_plain_component() {
    let dir = tempfile::tempdir().unwrap();
    let pc = dir.path().join("g.pc");
    std::fs::write(&pc, stars(2)).unwrap();
    let out_dir = dir.path().join("out");
    std::fs::create_dir(&out_dir).unwrap();
    for name in ["../escaped", "", "a/b", ".hidden", "x\u{1b}y"] {
        let out = clew(&[
            "scenario",
            "import",
            pc.to_str().unwrap(),
            "--out",
            out_dir.to_str().unwrap(),
            "--name",
            name,
        ]);
        assert_eq!(out.code, Some(2), "{name:?}: {}", out.stderr);
        assert!(out.stderr.contains("--name"), "{}", out.stderr);
        assert!(!out.stderr.contains('\u{1b}'), "{}", out.stderr);
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
    assert_eq!(std::fs::read_dir(&out_dir).unwrap().count(), 0);
    let out = clew(&[
        "scenario",
        "import",
        pc.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert!(out.stderr.contains("wrote 2 scenarios"), "{}", out.stderr);
    assert!(out.stdout.is_empty(), "{}", out.stdout);
    assert!(out_dir.join("g-0001.ron").is_file());
}

/// Slow by nature (10^5 files, about 10 s here): `cargo test --release
/// --test harden_cli -- --ignored`.
#[test]
#[ignore]
fn import_of_many_graphs_is_fast_and_says_how_many() {
    let dir = tempfile::tempdir().unwrap();
    let pc = dir.path().join("many.pc");
    let n = 100_000;
    std::fs::write(&pc, stars(n)).unwrap();
    let started = Instant::now();
    let out = clew(&[
        "scenario",
        "import",
        pc.to_str().unwrap(),
        "--out",
        dir.path().join("many").to_str().unwrap(),
    ]);
    let took = started.elapsed();
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert!(
        out.stderr.contains("wrote 100000 scenarios"),
        "{}",
        out.stderr
    );
    assert_eq!(
        std::fs::read_dir(dir.path().join("many")).unwrap().count(),
        n
    );
    // One fsync per file took about a minute for this.
    assert!(took < Duration::from_secs(40), "{took:?}");
}

#[test]
fn stale_temporary_files_of_a_killed_write_are_removed_by_the_next() {
    let dir = tempfile::tempdir().unwrap();
    // A pid that no process has: beyond the kernel's pid_max.
    let dead = 4_194_304 + 17;
    let stale = dir.path().join(format!(".c.ron.{dead}.0.tmp"));
    std::fs::write(&stale, vec![0u8; 1 << 16]).unwrap();
    let live = dir
        .path()
        .join(format!(".c.ron.{}.0.tmp", std::process::id()));
    std::fs::write(&live, "in use").unwrap();
    let other = dir.path().join(format!(".other.ron.{dead}.0.tmp"));
    std::fs::write(&other, "not ours to judge").unwrap();
    let out = in_dir(
        dir.path(),
        &["scenario", "gen", "cycle", "4", "--out", "c.ron"],
    );
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert!(!stale.exists(), "the stale temporary file is still there");
    assert!(live.exists(), "a running writer's file was removed");
    assert!(other.exists(), "another target's file was removed");
}

/// One rule for every output, a file or a directory of files: missing
/// directories are made (only once the output is written), and each file
/// written is confirmed on stderr, never on stdout, which stays the data.
#[test]
fn every_output_makes_its_missing_directories_and_says_what_it_wrote() {
    let dir = tempfile::tempdir().unwrap();
    let default = scenario("default.ron");
    let at = |p: &str| dir.path().join(p).display().to_string();
    let trace = at("a/run/t.ron");
    let map = at("b/m.json");
    let out = clew(&[
        "run",
        &default,
        "--algo",
        "knots-door",
        "--trace-out",
        &trace,
        "--map-out",
        &map,
    ]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert!(
        out.stderr
            .contains(&format!("clew: wrote 165 events to {trace} (")),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr
            .contains(&format!("clew: wrote the map to {map} (")),
        "{}",
        out.stderr
    );
    assert!(!out.stdout.contains("wrote"), "{}", out.stdout);
    let generated = at("c/d/cycle.ron");
    let out = clew(&["scenario", "gen", "cycle", "4", "--out", &generated]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert!(
        out.stderr
            .contains(&format!("clew: wrote the scenario to {generated} (")),
        "{}",
        out.stderr
    );
    assert!(out.stdout.is_empty(), "{}", out.stdout);
    let svg = at("e/f/");
    let out = clew(&["export", &trace, "--svg", &svg]);
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    for made in [&trace, &map, &generated] {
        assert!(Path::new(made).is_file(), "{made}");
    }
    assert!(std::fs::read_dir(&svg).unwrap().count() > 0);
    // A run that fails before writing makes nothing.
    let never = at("g/h/t.ron");
    let out = clew(&[
        "run",
        "no/such.ron",
        "--algo",
        "knots-door",
        "--trace-out",
        &never,
    ]);
    assert_eq!(out.code, Some(2));
    assert!(!dir.path().join("g").exists());
}
