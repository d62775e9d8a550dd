//! Importing planar_code files: committed samples written by nauty, crafted
//! wide-entry files, broken files, and (when nauty is installed, as in CI)
//! every connected planar graph on 7 vertices.

use clew::iso::isomorphic_any_reference;
use clew::scenario::{self, planar_code};
use clew::world::{self, World};
use std::process::Command;

fn data(name: &str) -> Vec<u8> {
    std::fs::read(format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// Every graph as a built world, through RON text as `clew scenario import`
/// writes it.
fn worlds(bytes: &[u8]) -> Vec<World> {
    planar_code::parse(bytes, "test")
        .unwrap()
        .iter()
        .enumerate()
        .map(|(i, g)| {
            let spec = g.to_spec(&format!("g{i}"), "test").unwrap();
            let text = scenario::to_ron(&spec);
            let s = scenario::parse(&text, "generated").unwrap();
            Arc::try_unwrap(s.world).unwrap()
        })
        .collect()
}

use std::sync::Arc;

#[test]
fn nauty_sample_of_four_vertices() {
    // nauty-geng -cq 4 | nauty-planarg -pq: the six connected graphs on 4 vertices.
    let ws = worlds(&data("planar4.pc"));
    assert_eq!(ws.len(), 6);
    for w in &ws {
        assert_eq!(w.n(), 4);
        // planarg writes plane embeddings: the clockwise lists must give genus 0.
        assert_eq!(w.genus(), 0, "{w:?}");
    }
    let edges: Vec<usize> = ws.iter().map(World::m).collect();
    let mut sorted = edges.clone();
    sorted.sort();
    assert_eq!(sorted, vec![3, 3, 4, 4, 5, 6]);
    // K4 is in there, with every vertex of degree 3.
    assert!(ws.iter().any(|w| w.degree_range() == (3, 3)));
}

#[test]
fn multigraphs_and_loops_pair_into_plane_embeddings() {
    // Written by nauty-planarg -p from multigraphs with loops (sparse6 input).
    let ws = worlds(&data("multi.pc"));
    assert_eq!(ws.len(), 5);
    for w in &ws {
        assert_eq!(w.genus(), 0, "{w:?}");
    }
    // A triple edge between two rooms.
    assert_eq!((ws[0].n(), ws[0].m(), ws[0].parallel_edges()), (2, 3, 2));
    // A junction with a corridor looping back to it.
    assert_eq!((ws[2].n(), ws[2].m(), ws[2].self_loops()), (3, 3, 1));
    let junction = (0..3).find(|&v| ws[2].degree(v) == 4).unwrap();
    let loop_ports: Vec<usize> = (0..4)
        .filter(|&p| ws[2].end(junction, p).vertex == junction)
        .collect();
    assert_eq!(loop_ports.len(), 2);
}

#[test]
fn two_byte_entries_big_and_little_endian() {
    let be = data("cycle300.pc");
    let ws = worlds(&be);
    assert_eq!(ws.len(), 1);
    let c300 = world::cycle(300).unwrap();
    assert!(isomorphic_any_reference(&ws[0], &c300));

    // The same file with `le` in the header and every two-byte entry swapped.
    let body = &be[15..];
    assert_eq!(body[0], 0);
    let mut le = b">>planar_code le<<".to_vec();
    le.push(0);
    for pair in body[1..].chunks(2) {
        le.extend([pair[1], pair[0]]);
    }
    let ws_le = worlds(&le);
    assert_eq!(ws_le, ws);
}

#[test]
fn four_byte_entries() {
    // A triangle in the widest form: 0, then 0 in two bytes, then n in four.
    let mut bytes = b">>planar_code be<<".to_vec();
    bytes.extend([0, 0, 0, 0, 0, 0, 3]);
    for list in [[2u32, 3], [3, 1], [1, 2]] {
        for x in list.into_iter().chain([0]) {
            bytes.extend(x.to_be_bytes());
        }
    }
    let ws = worlds(&bytes);
    assert_eq!(ws.len(), 1);
    assert!(isomorphic_any_reference(&ws[0], &world::cycle(3).unwrap()));
}

fn error(bytes: &[u8]) -> String {
    planar_code::parse(bytes, "f.pc")
        .and_then(|gs| {
            for g in gs {
                g.to_spec("x", "x")
                    .map_err(|message| planar_code::PlanarCodeError {
                        origin: "f.pc".into(),
                        message,
                    })?;
            }
            Ok(())
        })
        .unwrap_err()
        .to_string()
}

#[test]
fn broken_files_get_clear_errors() {
    let h = b">>planar_code<<".to_vec();
    let with = |tail: &[u8]| [h.clone(), tail.to_vec()].concat();
    let cases: Vec<(Vec<u8>, &str)> = vec![
        (
            b"Scenario(name: \"x\")".to_vec(),
            "does not start with the header",
        ),
        (Vec::new(), "does not start with the header"),
        (with(&[3, 2, 3, 0, 1]), "cut short"),
        (with(&[3, 2, 0]), "claims 3 vertices"),
        (
            with(&[2, 3, 0, 1, 0]),
            "lists neighbour 3, but the graph has 2 vertices",
        ),
        (with(&[0, 0, 0, 0, 0, 0, 0]), "0 vertices"),
        (with(&[0, 0]), "no vertex count"),
        (
            with(&[2, 2, 2, 0, 1, 0]),
            "vertex 1 lists 2 2 times but vertex 2 lists 1 1 times",
        ),
        (with(&[1, 1, 0]), "lists itself 1 times"),
        (with(&[0, 0xff, 0xff]), "claims 65535 vertices"),
        (with(&[0, 0, 0, 0xff, 0xff, 0xff, 0xff]), "at most"),
    ];
    for (bytes, want) in cases {
        let got = error(&bytes);
        assert!(got.starts_with("f.pc: "), "{got}");
        assert!(got.contains(want), "{bytes:?}: {got}");
        assert!(!got.contains('\n'), "{got}");
    }
}

#[test]
fn every_truncation_is_an_error_or_fewer_graphs() {
    let full = data("planar4.pc");
    for cut in 0..full.len() {
        match planar_code::parse(&full[..cut], "cut") {
            Ok(gs) => assert!(gs.len() < 6),
            Err(e) => assert!(!e.message.is_empty()),
        }
    }
}

fn have(tool: &str) -> bool {
    Command::new(tool).arg("--help").output().is_ok()
}

#[test]
fn all_connected_planar_graphs_on_seven_vertices_from_nauty() {
    if !have("nauty-geng") || !have("nauty-planarg") {
        eprintln!("note: nauty-geng/nauty-planarg not installed; skipped (CI installs nauty)");
        return;
    }
    let pipeline = |flags: &str| {
        Command::new("sh")
            .arg("-c")
            .arg(format!("nauty-geng -cq 7 | nauty-planarg {flags}"))
            .output()
            .unwrap()
    };
    let out = pipeline("-pq");
    assert!(out.status.success());
    // planarg -u counts without writing: "  646 graphs planar" on stderr.
    let counted = pipeline("-u");
    let report = String::from_utf8_lossy(&counted.stderr);
    let planar: usize = report
        .lines()
        .find(|l| l.contains("graphs planar"))
        .and_then(|l| l.split_whitespace().next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("no count in {report:?}"));
    let ws = worlds(&out.stdout);
    assert_eq!(ws.len(), planar);
    assert_eq!(planar, 646);
    for w in &ws {
        assert_eq!(w.n(), 7);
        assert_eq!(w.genus(), 0);
        assert_eq!(w.self_loops() + w.parallel_edges(), 0);
    }
}

#[test]
fn cli_import_writes_one_file_per_graph_and_refuses_to_overwrite() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("p4");
    let pc = format!("{}/tests/data/planar4.pc", env!("CARGO_MANIFEST_DIR"));
    let clew = env!("CARGO_BIN_EXE_clew");
    let run = |extra: &[&str]| {
        Command::new(clew)
            .args(["scenario", "import", &pc, "--out"])
            .arg(&out)
            .args(extra)
            .output()
            .unwrap()
    };
    let first = run(&[]);
    assert!(first.status.success(), "{first:?}");
    let mut files: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    files.sort();
    assert_eq!(files.len(), 6);
    assert_eq!(files[0], "planar4-0001.ron");
    for f in &files {
        scenario::load(&out.join(f)).unwrap();
    }
    let again = run(&[]);
    assert_eq!(again.status.code(), Some(2));
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(
        err.contains("already exists") && err.contains("--force"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1);
    assert!(run(&["--force"]).status.success());
}
