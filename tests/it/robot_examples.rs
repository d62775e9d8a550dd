//! The example robot programs against the built-in algorithms: the Python
//! depth-first search with knots makes exactly `knots-door`'s events on every
//! shipped scenario, and a robot's trace replays and verifies.

use clew::algo::Choice;
use clew::event::Event;
use clew::remote::Options;
use clew::run::run;
use std::path::Path;
use std::process::Command;

const DFS: &str = "python3 clients/python/examples/dfs_knots.py";

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn scenarios() -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(root().join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    v.sort();
    assert!(v.len() >= 10, "the shipped scenarios are there");
    v
}

fn robot(command: &str, oracle: &str, length: Option<u32>) -> Choice {
    let command = format!("cd {} && {command}", root().display());
    clew::remote::choice(&command, oracle, length, None, Options::default())
        .unwrap()
        .0
}

#[test]
fn the_python_dfs_robot_makes_knots_doors_events_on_every_shipped_scenario() {
    let dfs = robot(DFS, "knots-door", None);
    let builtin = Choice::new("knots-door", None).unwrap();
    for path in scenarios() {
        let s = clew::scenario::load(&path).unwrap();
        let mut mine: Vec<Event> = Vec::new();
        let mut theirs: Vec<Event> = Vec::new();
        let a = run(&s.world, &dfs, None, &mut mine);
        let b = run(&s.world, &builtin, None, &mut theirs);
        assert!(
            a.correct(),
            "{}: {:?} {:?}",
            path.display(),
            a.halt,
            a.check
        );
        assert_eq!(a.costs, b.costs, "{}", path.display());
        assert_eq!(mine, theirs, "{}: the event streams differ", path.display());
    }
}

fn clew(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_clew"))
        .current_dir(root())
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn run_json_of_the_robot_equals_the_builtins_but_for_its_name() {
    for s in [
        "scenarios/office.ron",
        "scenarios/petersen.ron",
        "scenarios/parallel.ron",
    ] {
        let r = clew(&["run", s, "--robot", DFS, "--oracle", "knots-door", "--json"]);
        let b = clew(&["run", s, "--algo", "knots-door", "--json"]);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let r = String::from_utf8(r.stdout).unwrap();
        let b = String::from_utf8(b.stdout).unwrap();
        assert_eq!(r.replace("robot/knots-door", "knots-door"), b);
    }
}

#[test]
fn a_robot_trace_replays_verifies_and_reruns() {
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("t.ron");
    let t = t.to_str().unwrap();
    let out = clew(&[
        "run",
        "scenarios/lattice-4x4.ron",
        "--robot",
        DFS,
        "--oracle",
        "knots-door",
        "--trace-out",
        t,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let file = clew::trace::load(Path::new(t)).unwrap();
    assert_eq!(file.algorithm, "robot/knots-door");
    let timeline = file.timeline().unwrap();
    assert!(timeline.head().activity().done);
    let v = clew(&["verify", t]);
    assert!(v.status.success());
    assert!(String::from_utf8_lossy(&v.stdout).contains("consistent with its scenario"));
    let v = clew(&["verify", t, "--robot", DFS]);
    assert!(v.status.success(), "{}", String::from_utf8_lossy(&v.stderr));
    assert!(String::from_utf8_lossy(&v.stdout).contains("identical"));
    // A different program diverges, and says where.
    let other = "python3 tests/data/robots/fault.py wrong_map";
    let v = clew(&["verify", t, "--robot", other]);
    assert_eq!(v.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&v.stderr).contains("diverged at event"));
}

#[test]
fn narration_is_advisory_a_robot_that_narrates_nonsense_still_replays() {
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("t.ron");
    let t = t.to_str().unwrap();
    let out = clew(&[
        "run",
        "scenarios/cycle-4.ron",
        "--robot",
        "python3 tests/data/robots/liar.py",
        "--oracle",
        "knots-door",
        "--trace-out",
        t,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let trace = clew::trace::load(Path::new(t)).unwrap();
    let note = "a note: with spaces, 100% \"quotes\", ünïcode and a\nnewline";
    assert!(
        trace.events.contains(&Event::Note { text: note.into() }),
        "the note survives the trace"
    );
    let timeline = trace.timeline().unwrap();
    assert!(timeline.head().activity().ignored > 0);
    let at = clew(&["trace", "at", t, "5", "--event"]);
    let text = String::from_utf8_lossy(&at.stdout);
    assert!(
        text.contains(r#"note: a note: with spaces, 100% "quotes", ünïcode and a\nnewline"#),
        "{text}"
    );
}

#[test]
fn the_tutorial_robot_is_in_the_docs_verbatim_and_costs_what_knots_door_costs() {
    let code =
        std::fs::read_to_string(root().join("clients/python/examples/first_robot.py")).unwrap();
    let doc = std::fs::read_to_string(root().join("docs/robots.md")).unwrap();
    assert!(
        doc.contains(&format!("```python\n{code}```")),
        "docs/robots.md shows first_robot.py as it is"
    );
    let first = robot(
        "python3 clients/python/examples/first_robot.py",
        "knots-door",
        None,
    );
    let builtin = Choice::new("knots-door", None).unwrap();
    for path in scenarios() {
        let s = clew::scenario::load(&path).unwrap();
        let a = run(&s.world, &first, None, &mut clew::body::NullSink);
        let b = run(&s.world, &builtin, None, &mut clew::body::NullSink);
        assert!(
            a.correct(),
            "{}: {:?} {:?}",
            path.display(),
            a.halt,
            a.check
        );
        assert_eq!(a.costs, b.costs, "{}", path.display());
    }
}

#[test]
fn the_marker_robot_maps_or_gives_up_and_is_never_wrong() {
    let marker = robot("python3 clients/python/examples/marker.py", "marker", None);
    for name in [
        "office",
        "petersen",
        "lattice-4x4",
        "tree",
        "self-loop",
        "cycle-6",
        "torus-4x4",
        "one-room",
    ] {
        let s = clew::scenario::load(&root().join(format!("scenarios/{name}.ron"))).unwrap();
        let out = run(&s.world, &marker, None, &mut clew::body::NullSink);
        assert!(out.correct(), "{name}: {:?} {:?}", out.halt, out.check);
    }
    // Two doors of one room to one neighbour: a marker cannot tell them apart.
    let s = clew::scenario::load(&root().join("scenarios/parallel.ron")).unwrap();
    let out = run(&s.world, &marker, None, &mut clew::body::NullSink);
    assert!(
        matches!(&out.halt, Some(clew::body::Halt::Cannot(why)) if why.contains("cannot tell them apart")),
        "{:?}",
        out.halt
    );
}

#[test]
fn robot_check_passes_the_dfs_robot_and_fails_a_wrong_one() {
    let ok = clew(&["robot", "check", DFS, "--oracle", "knots-door"]);
    let text = String::from_utf8_lossy(&ok.stdout);
    assert!(ok.status.success(), "{text}");
    assert!(text.contains("relabelled and rotated"));
    assert!(text.contains("two rooms, three parallel doors"));
    assert!(text.contains(" 0 failed"));
    // Two more whole checks: the full sizes only (CI sets CLEW_LARGE).
    if !crate::size::large() {
        return;
    }
    let bad = clew(&[
        "robot",
        "check",
        "python3 tests/data/robots/fault.py wrong_map",
        "--oracle",
        "knots-door",
    ]);
    assert_eq!(bad.status.code(), Some(1));
    let text = String::from_utf8_lossy(&bad.stdout);
    assert!(text.contains("FAIL office (n=8, m=9): WRONG MAP"), "{text}");
    let rule = clew(&[
        "robot",
        "check",
        "python3 tests/data/robots/fault.py bad_door",
        "--oracle",
        "knots-door",
    ]);
    assert_eq!(rule.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&rule.stdout).contains("PROTOCOL OR RULE VIOLATION: line 1"));
}

/// A command the shell cannot run (not found: 127, not executable: 126)
/// fails every world the same way before the robot says anything, so the
/// check stops at the first, as a robot fault (as `clew run` calls it); a
/// robot that runs and then crashes is still checked on every world (the
/// test below).
#[test]
fn robot_check_stops_at_a_command_that_cannot_be_run() {
    let dir = tempfile::tempdir().unwrap();
    let none = dir.path().join("none");
    std::fs::create_dir(&none).unwrap();
    let script = dir.path().join("robot.sh");
    std::fs::write(&script, "#!/bin/sh\necho '{}'\n").unwrap();
    let missing = dir.path().join("no-such-robot");
    for (command, status) in [
        (missing.to_str().unwrap(), "exit status 127"),
        (script.to_str().unwrap(), "exit status 126"),
    ] {
        let out = clew(&[
            "robot",
            "check",
            command,
            "--oracle",
            "knots-door",
            "--scenarios",
            none.to_str().unwrap(),
        ]);
        let (text, err) = (
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr),
        );
        assert_eq!(out.status.code(), Some(3), "{text}{err}");
        let fails: Vec<&str> = text.lines().filter(|l| l.starts_with("FAIL")).collect();
        assert_eq!(fails.len(), 1, "{text}");
        assert!(fails[0].contains(status), "{}", fails[0]);
        assert!(!text.contains(" passed, "), "{text}");
        assert!(
            err.contains("could not be run") && err.contains("the other 17 worlds were not tried"),
            "{err}"
        );
    }
}

/// `robot check` keeps the robot's stderr off the terminal: a failing
/// world's line quotes its last line, `--robot-log` keeps it all under a
/// header per world, and an existing log is not overwritten without
/// `--force`.
#[test]
fn robot_check_collects_the_robots_stderr_world_by_world() {
    let dir = tempfile::tempdir().unwrap();
    // No shipped scenarios: the generated worlds and their twins only.
    let none = dir.path().join("none");
    std::fs::create_dir(&none).unwrap();
    let log = dir.path().join("robot.log");
    let (none, log_arg) = (none.to_str().unwrap(), log.to_str().unwrap());
    let crash = "python3 tests/data/robots/fault.py crash";
    let check = |extra: &[&str]| {
        let mut args = vec![
            "robot",
            "check",
            crash,
            "--oracle",
            "knots-door",
            "--scenarios",
            none,
        ];
        args.extend_from_slice(extra);
        clew(&args)
    };
    let out = check(&[]);
    let (text, err) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert_eq!(out.status.code(), Some(1), "{text}{err}");
    let fails: Vec<&str> = text.lines().filter(|l| l.starts_with("FAIL")).collect();
    assert_eq!(fails.len(), 18, "{text}");
    for line in &fails {
        assert!(
            line.ends_with("; its stderr ends: fault.py: crashing on purpose"),
            "{line}"
        );
    }
    assert!(
        !err.contains("crashing on purpose"),
        "passed through: {err}"
    );
    assert!(
        err.contains("the robot wrote to its stderr in 18 of 18 worlds; --robot-log FILE keeps it"),
        "{err}"
    );

    let out = check(&["--robot-log", log_arg]);
    assert_eq!(out.status.code(), Some(1));
    let kept = std::fs::read_to_string(&log).unwrap();
    assert!(
        kept.starts_with(
            "== cycle 3 (n=3, m=3) ==\nfault.py: crashing on purpose\n== cycle 5 (n=5, m=5) ==\n"
        ),
        "{kept}"
    );
    assert_eq!(kept.matches("crashing on purpose").count(), 18, "{kept}");

    // Kept without --force, refused before any robot runs.
    std::fs::write(&log, "mine").unwrap();
    let out = check(&["--robot-log", log_arg]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("pass --force"));
    assert!(out.stdout.is_empty());
    assert_eq!(std::fs::read_to_string(&log).unwrap(), "mine");
    let out = check(&["--robot-log", log_arg, "--force"]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        std::fs::read_to_string(&log)
            .unwrap()
            .matches("crashing on purpose")
            .count(),
        18
    );

    // A robot that only repeats the fault clew told it is not quoted.
    let out = clew(&["robot", "check", DFS, "--scenarios", none]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("FAIL cycle 3 (n=3, m=3): PROTOCOL OR RULE VIOLATION"),
        "{text}"
    );
    assert!(!text.contains("its stderr ends"), "{text}");
}

#[test]
fn the_rust_example_robot_equals_knots_door() {
    // In the test profile, whose build of clew and its dependencies this
    // test binary already needed: the dev profile rebuilt them all, 4.6 of
    // CI's 21 minutes.
    let built = Command::new(env!("CARGO"))
        .current_dir(root())
        .args(["build", "--example", "rust_robot", "--profile", "test"])
        .status()
        .unwrap();
    assert!(built.success());
    let exe = root().join("target/debug/examples/rust_robot");
    let exe = exe.to_str().unwrap();
    for s in [
        "scenarios/office.ron",
        "scenarios/self-loop.ron",
        "scenarios/holes-10x10.ron",
    ] {
        let r = clew(&["run", s, "--robot", exe, "--oracle", "knots-door", "--json"]);
        let b = clew(&["run", s, "--algo", "knots-door", "--json"]);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let r = String::from_utf8(r.stdout).unwrap();
        assert_eq!(
            r.replace("robot/knots-door", "knots-door"),
            String::from_utf8(b.stdout).unwrap()
        );
    }
}

#[test]
fn a_robot_is_one_more_series_of_figure_4_crossing_for_crossing_its_builtin() {
    use clew::experiment::{self, Config, RobotSeries, Which, quiet};
    let cfg = Config {
        sizes: vec![3, 4, 5],
        graphs: 2,
        algorithms: Some(vec!["knots-door".into()]),
        robot: Some(RobotSeries {
            name: "py-dfs",
            choice: robot(DFS, "knots-door", None),
        }),
        ..Config::quick()
    };
    let report = experiment::run(Which::Fig4b, &cfg, &quiet).unwrap();
    let of = |name: &str| -> Vec<_> {
        report
            .rows
            .iter()
            .filter(|r| r.algorithm == name)
            .map(|r| (r.seed, r.rows, r.costs, r.correct))
            .collect()
    };
    assert_eq!(of("py-dfs").len(), 6);
    assert_eq!(of("py-dfs"), of("knots-door"));
    let md = report
        .files
        .iter()
        .find(|f| f.name.ends_with(".md"))
        .unwrap();
    let md = String::from_utf8(md.bytes.clone()).unwrap();
    assert!(md.contains("| knots-door | py-dfs |"), "{md}");
    let svg = report
        .files
        .iter()
        .find(|f| f.name.ends_with(".svg"))
        .unwrap();
    assert!(String::from_utf8_lossy(&svg.bytes).contains("py-dfs"));
}

#[test]
fn experiment_robot_usage_errors_are_exit_2() {
    for args in [
        vec!["experiment", "fig5", "--quick", "--robot", DFS],
        vec![
            "experiment",
            "fig4a",
            "--quick",
            "--robot",
            DFS,
            "--name",
            "knots-door",
        ],
        vec![
            "experiment",
            "fig4a",
            "--quick",
            "--robot",
            DFS,
            "--name",
            "a,b",
        ],
    ] {
        let out = clew(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
}

/// `robot check` accepts a give-up exactly where `clew mappable` finds a
/// twin: with no oracle, every world with a cycle has one (a 2-fold cover),
/// a tree has none, and neither has a world without edges.
#[test]
fn robot_check_accepts_a_give_up_only_where_mappable_says_no() {
    // Twin searches on 49 worlds, twice: the full sizes only (CI sets CLEW_LARGE).
    if !crate::size::large() {
        return;
    }
    let out = clew(&[
        "robot",
        "check",
        "python3 tests/data/robots/fault.py give_up",
        "--oracle",
        "none",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    let line = |name: &str| {
        text.lines()
            .find(|l| l.contains(&format!(" {name} (")))
            .unwrap_or_else(|| panic!("no line for {name}:\n{text}"))
            .to_string()
    };
    for world in ["cycle-3", "petersen", "torus-4x4"] {
        let l = line(world);
        assert!(
            l.starts_with("ok ") && l.contains("accepted: the world has a twin"),
            "{l}"
        );
    }
    for world in ["tree", "one-room"] {
        let l = line(world);
        assert!(
            l.starts_with("FAIL") && l.contains("GAVE UP") && l.contains("mappable: yes"),
            "{l}"
        );
    }
    // With knots every world can be mapped: a give-up never passes.
    let out = clew(&[
        "robot",
        "check",
        "python3 tests/data/robots/fault.py give_up",
        "--oracle",
        "knots-door",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("accepted"), "{text}");
}

/// A robot carrying a string of l edges is one more series of Figure 5, at
/// every length: here an in-process program that runs the built-in
/// `bounded` through the robot handle, so its rows must equal bounded's.
#[test]
fn a_robot_is_one_more_series_of_figure_5_at_every_length() {
    use clew::algo::{Choice, External, Map, Params, Program};
    use clew::body::{Halt, Robot};
    use clew::experiment::{self, Config, RobotSeries, Which, quiet};
    struct Bounded;
    impl External for Bounded {
        fn run(&self, robot: &mut Robot, params: Params) -> Result<Map, Halt> {
            (clew::algo::named("bounded").unwrap().run)(robot, params)
        }
    }
    let program = Program {
        name: "bounded-in-process".into(),
        runner: Some(std::sync::Arc::new(Bounded)),
    };
    let cfg = Config {
        robot: Some(RobotSeries {
            name: "mine",
            choice: Choice::robot("bounded", Some(1), program).unwrap(),
        }),
        ..Config::quick()
    };
    let report = experiment::run(Which::Fig5, &cfg, &quiet).unwrap();
    let of = |name: &str| -> Vec<_> {
        report
            .rows
            .iter()
            .filter(|r| r.algorithm == name)
            .map(|r| (r.seed, r.length, r.costs, r.correct))
            .collect()
    };
    assert!(!of("mine").is_empty());
    assert_eq!(of("mine"), of("bounded"));
    let md = report.files.iter().find(|f| f.name == "fig5.md").unwrap();
    let md = String::from_utf8(md.bytes.clone()).unwrap();
    assert!(md.contains("| mine mean | se | gave up |"), "{md}");
    let svg = report.files.iter().find(|f| f.name == "fig5.svg").unwrap();
    assert!(String::from_utf8_lossy(&svg.bytes).contains("mine (robot)"));
    // Without a robot Figure 5 is what it was: no robot column.
    let plain = experiment::run(Which::Fig5, &Config::quick(), &quiet).unwrap();
    let md = plain.files.iter().find(|f| f.name == "fig5.md").unwrap();
    assert!(!String::from_utf8_lossy(&md.bytes).contains("gave up |"));
}
