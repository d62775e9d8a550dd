//! Export: the exchange JSON of hand-written embeddings matches their
//! definition, door by door; the CLI writes it atomically.

use clew::exchange::{DoorEnd, Exchange};
use clew::scenario::{self, Scenario, WorldSpec};
use clew::world;
use std::path::Path;
use std::process::Command;

fn shipped(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenarios/{name}.ron"));
    scenario::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn json(name: &str) -> Exchange {
    let text = Exchange::from_world(&shipped(name).world).to_json();
    Exchange::from_json(&text).unwrap()
}

fn doors(x: &Exchange, v: usize) -> Vec<(usize, usize)> {
    x.vertices[v]
        .doors
        .iter()
        .map(|d| d.map(|d| (d.to, d.door)).unwrap())
        .collect()
}

/// From the spec alone: door p of v leads along edge rotation[v][p] to its
/// other end w, arriving by the door where w's rotation lists that edge (the
/// other listing, for a self-loop).
fn check_against_definition(name: &str) {
    let s = shipped(name);
    let WorldSpec::Embedded {
        positions,
        edges,
        rotation,
    } = &s.spec.world
    else {
        panic!("{name} is hand-made")
    };
    let rotation = match rotation {
        Some(r) => r.clone(),
        None => world::rotation_from_positions(positions.as_ref().unwrap(), edges).unwrap(),
    };
    let x = json(name);
    assert_eq!(x.vertices.len(), rotation.len());
    assert_eq!((x.start, x.start_port), (s.spec.start, s.spec.start_port));
    for (v, list) in rotation.iter().enumerate() {
        assert_eq!(x.vertices[v].doors.len(), list.len(), "{name} v{v}");
        for (p, &e) in list.iter().enumerate() {
            let (a, b) = edges[e];
            let w = if a == v { b } else { a };
            let j = rotation[w]
                .iter()
                .enumerate()
                .position(|(q, &f)| f == e && (w, q) != (v, p))
                .unwrap();
            assert_eq!(
                x.vertices[v].doors[p],
                Some(DoorEnd { to: w, door: j }),
                "{name}: vertex {v} door {p}"
            );
        }
    }
}

#[test]
fn every_hand_made_embedding_matches_its_definition() {
    for name in [
        "office",
        "tree",
        "parallel",
        "self-loop",
        "petersen",
        "one-room",
        "triangle-tail",
    ] {
        check_against_definition(name);
    }
}

#[test]
fn office_doors_follow_the_floor_plan() {
    let x = json("office");
    // Hall mid (2, 0), clockwise from north: office B, hall east, lobby, hall west.
    // Office B's doors are [hall mid (south), office A (west)]; hall east's are
    // [office C (N), kitchen (S), hall mid (W)]; the lobby's [hall mid (N),
    // kitchen (E)]; hall west's [office A (N), hall mid (E)].
    assert_eq!(doors(&x, 2), vec![(5, 0), (3, 2), (0, 0), (1, 1)]);
    assert_eq!(doors(&x, 0), vec![(2, 2), (7, 1)]);
    assert_eq!((x.start, x.start_port), (0, 0));
}

#[test]
fn self_loop_takes_two_doors_of_its_junction() {
    let x = json("self-loop");
    // Junction: loop (NE end), room, entrance, loop (NW end); the loop's two
    // ends lead to each other.
    assert_eq!(doors(&x, 1), vec![(1, 3), (2, 0), (0, 0), (1, 0)]);
    assert_eq!(doors(&x, 0), vec![(1, 2)]);
    assert_eq!(doors(&x, 2), vec![(1, 1)]);
}

#[test]
fn parallel_corridors_arrive_in_reverse_order() {
    let x = json("parallel");
    assert_eq!(doors(&x, 0), vec![(1, 3), (1, 2), (1, 1)]);
    assert_eq!(doors(&x, 1), vec![(2, 0), (0, 2), (0, 1), (0, 0)]);
    assert_eq!(doors(&x, 2), vec![(1, 0)]);
}

#[test]
fn petersen_doors_come_from_the_drawing() {
    let x = json("petersen");
    // Vertex 0 (due north, outer): clockwise from north, 1 (ESE), spoke 5
    // (S), 4 (WSW).
    assert_eq!(doors(&x, 0), vec![(1, 2), (5, 0), (4, 0)]);
    // Inner vertex 5: its spoke north, then pentagram neighbours 7 and 8.
    let to: Vec<usize> = doors(&x, 5).iter().map(|d| d.0).collect();
    assert_eq!(to, vec![0, 7, 8]);
    // The abstract graph is Petersen's: outer cycle, spokes, pentagram.
    for i in 0..5 {
        let mut outer: Vec<usize> = doors(&x, i).iter().map(|d| d.0).collect();
        outer.sort();
        let mut want = vec![(i + 1) % 5, (i + 4) % 5, i + 5];
        want.sort();
        assert_eq!(outer, want);
        let mut inner: Vec<usize> = doors(&x, i + 5).iter().map(|d| d.0).collect();
        inner.sort();
        let mut want = vec![i, 5 + (i + 2) % 5, 5 + (i + 3) % 5];
        want.sort();
        assert_eq!(inner, want);
    }
}

#[test]
fn json_has_the_exact_exchange_form() {
    let text = Exchange::from_world(&shipped("cycle-3").world).to_json();
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    let want = serde_json::json!({
        "start": 0,
        "start_port": 0,
        "vertices": [
            {"doors": [{"to": 1, "door": 1}, {"to": 2, "door": 0}]},
            {"doors": [{"to": 2, "door": 1}, {"to": 0, "door": 0}]},
            {"doors": [{"to": 0, "door": 1}, {"to": 1, "door": 0}]},
        ]
    });
    assert_eq!(value, want);
    let one = Exchange::from_world(&shipped("one-room").world).to_json();
    let value: serde_json::Value = serde_json::from_str(&one).unwrap();
    assert_eq!(
        value,
        serde_json::json!({"start": 0, "start_port": 0, "vertices": [{"doors": []}]})
    );
}

fn clew(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_clew"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn cli_export_prints_writes_and_refuses_to_overwrite() {
    let out = clew(&["scenario", "export", "scenarios/self-loop.ron", "--json"]);
    assert!(out.status.success());
    let x = Exchange::from_json(&String::from_utf8(out.stdout.clone()).unwrap()).unwrap();
    assert_eq!(x, Exchange::from_world(&shipped("self-loop").world));
    // Byte-identical on a second run.
    assert_eq!(
        clew(&["scenario", "export", "scenarios/self-loop.ron", "--json"]).stdout,
        out.stdout
    );

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("l.ron");
    let p = path.to_str().unwrap();
    let first = clew(&[
        "scenario",
        "export",
        "scenarios/lattice-4x4.ron",
        "--out",
        p,
    ]);
    assert!(first.status.success(), "{first:?}");
    let back = scenario::load(&path).unwrap();
    assert_eq!(back.world, shipped("lattice-4x4").world);
    let again = clew(&[
        "scenario",
        "export",
        "scenarios/lattice-4x4.ron",
        "--out",
        p,
    ]);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    let forced = clew(&[
        "scenario",
        "export",
        "scenarios/cycle-3.ron",
        "--out",
        p,
        "--force",
    ]);
    assert!(forced.status.success());
    assert_eq!(scenario::load(&path).unwrap().world.n(), 3);
}

#[test]
fn cli_gen_writes_scenarios_that_check() {
    let out = clew(&[
        "scenario", "gen", "lattice", "10", "10", "--holes", "0.2", "--seed", "1",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let s = scenario::parse(&text, "gen").unwrap();
    assert_eq!(s.world, shipped("holes-10x10").world);
    let out = clew(&["scenario", "gen", "cycle", "0"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("`n` must be at least 1"), "{err}");
    let out = clew(&["scenario", "gen", "lattice", "3", "3", "--holes", "1.5"]);
    assert_eq!(out.status.code(), Some(2));
    let out = clew(&["scenario", "gen", "torus", "2", "3"]);
    assert!(out.status.success());
    // A usage error is exit 2 too.
    assert_eq!(
        clew(&["scenario", "gen", "cycle", "-1"]).status.code(),
        Some(2)
    );
}

#[test]
fn cli_show_summarises() {
    let out = clew(&["scenario", "show", "scenarios/parallel.ron"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for want in [
        "name:        parallel",
        "n = 3 vertices, m = 4 edges",
        "1 of degree 1, 1 of degree 3, 1 of degree 4",
        "start:       vertex 0, port 0 (degree 3)",
        "self-loops:  0",
        "parallel:    2",
        "genus 0",
    ] {
        assert!(text.contains(want), "{want}\n{text}");
    }
}

/// The exchange JSON reads back as a scenario: a world exported with
/// `--json` is the same world, and a finished robot's map is a world on
/// which every algorithm does exactly what it did on the original, and
/// draws the same map again (map vertex 0 the start, in the robot's own
/// numbering, so the robot meets its doors in the same order).
#[test]
fn exchange_json_reads_back_as_the_same_world_and_a_map_as_its_twin() {
    use clew::algo::{ALGORITHMS, Choice};
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    names.sort();
    for path in names {
        let s = scenario::load(&path).unwrap();
        let text = Exchange::from_world(&s.world).to_json();
        let back = scenario::parse(&text, "exported.json").unwrap();
        assert_eq!(back.world, s.world, "{}", path.display());
        assert_eq!(back.spec.name, "exported");
        assert_eq!(Exchange::from_world(&back.world).to_json(), text);
        // The spec a trace records builds the same world again.
        assert_eq!(*back.spec.build().unwrap().world, *s.world);
    }
    let mut twins = 0;
    for name in ["office", "self-loop", "parallel", "holes-10x10"] {
        let world = shipped(name).world;
        for a in ALGORITHMS {
            let choice = Choice::new(a.name, a.takes_length.then_some(4)).unwrap();
            let (first, events) = crate::common::record(&world, &choice);
            if !first.correct() {
                continue;
            }
            let map = first.map.clone().expect("a correct run has a map");
            let text = Exchange::from_map(&map).to_json();
            let twin = scenario::parse(&text, "map.json").unwrap();
            let (again, twin_events) = crate::common::record(&twin.world, &choice);
            assert_eq!(twin_events, events, "{name} {}", a.name);
            assert_eq!(again.costs, first.costs, "{name} {}", a.name);
            assert_eq!(again.map.as_ref(), Some(&map), "{name} {}", a.name);
            twins += 1;
        }
    }
    // Most runs finish (a marker cannot tell parallel doors apart).
    assert!(twins >= 50, "{twins}");
}

/// The exchange's door budget covers one `vertices` list: a vertex read on
/// its own, before or after a whole exchange, has none to run out of.
#[test]
fn a_vertex_reads_alone_before_and_after_an_exchange() {
    use clew::exchange::Vertex;
    let one = r#"{"doors": [null, {"to": 0, "door": 0}]}"#;
    assert!(serde_json::from_str::<Vertex>(one).is_ok());
    let _ = json("office");
    assert!(serde_json::from_str::<Vertex>(one).is_ok());
    assert_eq!(json("office"), json("office"));
}

#[test]
fn cli_reads_exchange_json_and_refuses_a_partial_map_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("office-map.json");
    let map_arg = map.to_str().unwrap();
    let out = clew(&[
        "run",
        "scenarios/office.ron",
        "--algo",
        "knots-door",
        "--map-out",
        map_arg,
    ]);
    assert!(out.status.success());
    let out = clew(&["scenario", "show", map_arg]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.starts_with("name:        office-map\n"), "{text}");
    assert!(text.contains("n = 8 vertices, m = 9 edges"), "{text}");
    let out = clew(&["run", map_arg, "--algo", "knots-door", "--json"]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("\"crossings\":14,"));
    let bad = [
        (
            "partial.json",
            r#"{"start": 0, "start_port": 0, "vertices": [
  {"doors": [{"to": 1, "door": 0}]},
  {"doors": [{"to": 0, "door": 0}, null]}
]}"#,
            "partial.json:3:4: vertex 1 door 1 is unexplored (`null`)",
        ),
        (
            "bad.json",
            r#"{"start": 0, "start_port": 0, "vertices": [
  {"doors": [{"to": 1, "dor": 0}]}
]}"#,
            "bad.json:2:28: unknown field `dor`",
        ),
    ];
    for (name, text, want) in bad {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        for cmd in [
            &["scenario", "show"][..],
            &["run", "--algo", "knots-door"][..],
        ] {
            let mut args = cmd.to_vec();
            args.push(path.to_str().unwrap());
            let out = clew(&args);
            assert_eq!(out.status.code(), Some(2), "{args:?}");
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(err.contains(want) && err.lines().count() == 1, "{err}");
        }
    }
}
