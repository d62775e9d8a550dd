//! Bad scenarios, as a new user writes them: each is refused with one line
//! naming the file, the line and column where known, and what to change.

use clew::scenario::{self, ScenarioError};
use std::path::Path;
use std::process::Command;

fn err(text: &str) -> ScenarioError {
    scenario::parse(text, "t.ron").unwrap_err()
}

/// (text, where, what the message must say)
type Case = (&'static str, Option<(usize, usize)>, &'static str);

const CASES: &[Case] = &[
    ("", None, "the file is empty"),
    ("  \n\t\n", None, "the file is empty"),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3)\0)",
        Some((1, 39)),
        "not a text file",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3)",
        Some((1, 38)),
        "expected `,` or a closing bracket",
    ),
    (
        "Scenario(name: \"x\" world: Cycle(n: 3))",
        Some((1, 20)),
        "expected `,`",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3), colour: 1)",
        Some((1, 41)),
        "unknown field `colour`; the fields here are `name`, `description`, `world`, `start`, `start_port`",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3, m: 1))",
        Some((1, 40)),
        "unknown field `m`",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 2, cols: 2, hole: 0.2))",
        None,
        "unknown field `hole`",
    ),
    (
        "Scenario(name: \"x\", world: Ring(n: 3))",
        Some((1, 28)),
        "unknown world form `Ring`; use Cycle",
    ),
    ("Scenario(world: Cycle(n: 3))", None, "missing field `name`"),
    ("Scenario(name: \"x\")", None, "missing field `world`"),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0), (1.0, 0.0)], edges: [(0, 1), (1, 2)]))",
        Some((1, 74)),
        "world.edges: edge 1 joins vertex 2, but the world has 2 vertices, numbered 0 to 1",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(edges: [(0, -1)], rotation: [[0], [0]]))",
        Some((1, 50)),
        "negative number: indices and sizes must be whole numbers >= 0",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: -3))",
        None,
        "negative number",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3), start: -1)",
        None,
        "negative number",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3.5))",
        None,
        "a fraction where a whole number is expected",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(edges: [(0, 1), (1, 2)], rotation: [[0], [0], [1]]))",
        Some((1, 62)),
        "rotation[1] misses edge 1",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(edges: [(0, 1), (1, 2)], rotation: [[0], [0, 1, 1], [1]]))",
        None,
        "rotation[1] lists edge 1 twice; the edge touches vertex 1 once",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(edges: [(0, 1), (1, 2)], rotation: [[0, 1], [0, 1], [1]]))",
        None,
        "rotation[0] lists edge 1, which does not touch vertex 0",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(edges: [(0, 1)], rotation: [[0], [0, 5]]))",
        None,
        "rotation[1] lists edge 5, but `edges` has 1 edge, numbered 0",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(edges: [(0, 0)], rotation: [[0]]))",
        None,
        "rotation[0] misses edge 0",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0), (1.0, 0.0), (5.0, 5.0)], edges: [(0, 1)]))",
        None,
        "world.edges: the world is not connected: vertex 2 cannot be reached",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3), start: 3)",
        Some((1, 41)),
        "start vertex 3 is out of range: the world has 3 vertices, numbered 0 to 2",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3),\n  start_port: 2)",
        Some((2, 3)),
        "start_port 2 is out of range: the start vertex has degree 2 (use 0 to 1)",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(edges: [], rotation: [[]]), start_port: 1)",
        None,
        "degree 0 (use 0)",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 0, cols: 4))",
        Some((1, 36)),
        "world.rows: `rows` must be at least 1",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 4, cols: 0))",
        None,
        "`cols` must be at least 1",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 0))",
        None,
        "`n` must be at least 1",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 4, cols: 4, holes: 1.0))",
        Some((1, 54)),
        "holes 1 is outside [0, 1)",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 4, cols: 4, holes: -0.1))",
        None,
        "holes -0.1 is outside [0, 1)",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 4, cols: 4, holes: NaN))",
        None,
        "holes NaN is outside [0, 1)",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 1, cols: 1, holes: 0.6))",
        None,
        "deletes 1 of the 1 vertices, leaving none",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 60, cols: 60, holes: 0.5, seed: 0))",
        None,
        "no connected lattice found",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 100000000, cols: 100000000))",
        Some((1, 21)),
        "world: rows × cols 10000000000000000 is too large",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 100000000, cols: 100000000, holes: 0.2))",
        None,
        "too large",
    ),
    (
        "Scenario(name: \"x\", world: Lattice(rows: 18446744073709551615, cols: 18446744073709551615))",
        None,
        "too large",
    ),
    (
        "Scenario(name: \"x\", world: Torus(rows: 100000000, cols: 100000000))",
        None,
        "too large",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 18446744073709551615))",
        None,
        "cycle length 18446744073709551615 is too large",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 18446744073709551616))",
        None,
        "number out of range",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0)], edges: [(0, 1)], rotation: [[0], [0]]))",
        None,
        "positions list 1 points but the world has 2 vertices",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0), (inf, 0.0)], edges: [(0, 1)]))",
        None,
        "position of vertex 1 is not a finite number",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0), (NaN, 0.0)], edges: [(0, 1)], rotation: [[0], [0]]))",
        None,
        "position of vertex 1 is not a finite number",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], edges: [(0, 1), (0, 2), (1, 2)]))",
        None,
        "vertex 0: edges 0 and 1 leave in the same direction, so the clockwise order is ambiguous; give an explicit `rotation`",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0), (1.0, 0.0)], edges: [(0, 1), (0, 1)]))",
        None,
        "ambiguous",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0)], edges: [(0, 0)]))",
        None,
        "edge 0 is a self-loop at vertex 0: positions cannot say where its two ends are",
    ),
    (
        "Scenario(name: \"x\", world: Embedded(positions: [(0.0, 0.0), (0.0, 0.0)], edges: [(0, 1)]))",
        None,
        "same position",
    ),
    (
        "Scenario(name: \"x\",\n world: Embedded(edges: [(0, 1)]))",
        Some((2, 2)),
        "world: an Embedded world needs `positions` or `rotation`",
    ),
    (
        "Scenario(name: \"x\", name: \"y\", world: Cycle(n: 3))",
        None,
        "given twice",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: 3)) Scenario(name: \"y\", world: Cycle(n: 3))",
        None,
        "text after the end",
    ),
    (
        "Scenario(name: \"x\", world: Cycle(n: \"six\"))",
        None,
        "expected a whole number",
    ),
    (
        "{\"name\": \"x\", \"world\": {\"Cycle\": {\"n\": 3}}}",
        Some((1, 1)),
        "expected `Scenario(...)` here; scenario files are RON",
    ),
    (
        "Ring(name: \"x\", world: Cycle(n: 3))",
        None,
        "expected `Scenario(...)`, found `Ring(...)`",
    ),
];

#[test]
fn each_bad_scenario_gets_its_reason() {
    for &(text, at, want) in CASES {
        let e = err(text);
        assert!(
            e.message.contains(want),
            "{text:?}\n  got: {e}\n want: {want}"
        );
        if at.is_some() {
            assert_eq!(e.at, at, "{text:?}: {e}");
        }
        let line = e.to_string();
        assert!(line.starts_with("t.ron"), "{line}");
        assert!(!line.contains('\n'), "{line}");
    }
}

#[test]
fn errors_found_after_parsing_point_at_their_field() {
    let text = "Scenario(\n    name: \"x\",\n    world: Embedded(\n        edges: [(0, 1)],\n        rotation: [[0], []],\n    ),\n)\n";
    let e = err(text);
    assert_eq!(e.at, Some((5, 9)), "{e}");
    assert!(
        e.to_string()
            .starts_with("t.ron:5:9: world.rotation: rotation[1] misses edge 0"),
        "{e}"
    );
}

#[test]
fn good_forms_parse_with_and_without_some() {
    for text in [
        "Scenario(name: \"ring\", description: \"optional\", world: Cycle(n: 6), start: 0, start_port: 0)",
        "Scenario(name: \"ring\", description: Some(\"optional\"), world: Cycle(n: 6))",
        "Scenario(name: \"hall\", world: Lattice(rows: 20, cols: 20, holes: 0.2, seed: 7))",
        "Scenario(name: \"hall\", world: Lattice(rows: 20, cols: 20, holes: Some(0.2), seed: Some(7)))",
        "Scenario(name: \"hall\", world: Lattice(rows: 3, cols: 3, holes: 0, seed: 7))",
        "Scenario(name: \"office\", world: Embedded(positions: Some([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]), edges: [(0, 1), (1, 2), (2, 0)], rotation: Some([[0, 2], [1, 0], [2, 1]])))",
        "Scenario(name: \"office\", world: Embedded(positions: [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)], edges: [(0, 1), (1, 2), (2, 0)]))",
        "Scenario(name: \"t\", world: Torus(rows: 1, cols: 1))",
        "// a comment\nScenario(name: \"r\", /* here */ world: Cycle(n: 1),)\n",
    ] {
        scenario::parse(text, "t.ron").unwrap_or_else(|e| panic!("{text}: {e}"));
    }
}

#[test]
fn load_names_the_file_and_spots_binary_and_planar_code() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/broken");
    let e = scenario::load(&dir.join("binary.ron")).unwrap_err();
    assert!(e.to_string().contains("binary.ron: not a text file"), "{e}");
    let e = scenario::load(&dir.join("planar-code.ron")).unwrap_err();
    assert!(e.message.contains("clew scenario import"), "{e}");
    let e = scenario::load(&dir.join("no-such-file.ron")).unwrap_err();
    assert!(e.message.contains("cannot read the file"), "{e}");
    let e = scenario::load(&dir).unwrap_err();
    assert!(e.message.contains("is a directory"), "{e}");
}

/// Every file in tests/data/broken, through the binary as a user runs it:
/// exit 2, one line naming the file, no panic.
#[test]
fn cli_check_rejects_every_broken_file_with_one_line() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/broken");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let out = Command::new(env!("CARGO_BIN_EXE_clew"))
            .args(["scenario", "check"])
            .arg(&path)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: {stderr}", path.display());
        let lines: Vec<&str> = stderr.lines().collect();
        assert_eq!(lines.len(), 2, "{}: {stderr}", path.display());
        assert!(
            lines[0].starts_with(&path.display().to_string()),
            "{stderr}"
        );
        assert_eq!(lines[1], "clew: 1 of 1 files are bad");
        assert!(!stderr.contains("panicked"));
        assert!(out.stdout.is_empty());
        n += 1;
    }
    assert!(n >= 40, "only {n} broken files");
}
