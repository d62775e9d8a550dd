//! The scenarios shipped in `scenarios/`: all valid, each what its name says,
//! the built-in one available from the library, and the lattice hole rule
//! exactly as docs/guide.md documents it.

use clew::scenario::{self, Scenario, WorldSpec};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::path::Path;

fn shipped(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenarios/{name}.ron"));
    scenario::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn all() -> Vec<(String, Scenario)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .map(|p| {
            let s = scenario::load(&p).unwrap_or_else(|e| panic!("{e}"));
            (p.file_stem().unwrap().to_string_lossy().into_owned(), s)
        })
        .collect();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

#[test]
fn every_shipped_scenario_is_valid_described_and_named_after_its_file() {
    let all = all();
    assert!(all.len() >= 17, "{}", all.len());
    for (stem, s) in &all {
        assert_eq!(&s.spec.name, stem);
        let d = s.spec.description.as_deref().unwrap_or("");
        assert!(
            d.len() > 20,
            "{stem} needs a description saying what it shows"
        );
    }
}

#[test]
fn sizes_are_what_the_names_say() {
    let nm = |name: &str| {
        let s = shipped(name);
        (s.world.n(), s.world.m())
    };
    assert_eq!(nm("cycle-3"), (3, 3));
    assert_eq!(nm("cycle-4"), (4, 4));
    assert_eq!(nm("cycle-6"), (6, 6));
    assert_eq!(nm("lattice-4x4"), (16, 24));
    assert_eq!(nm("lattice-8x8"), (64, 112));
    assert_eq!(nm("lattice-20x20"), (400, 760));
    // 20% of the rooms deleted: round(0.2 × n).
    assert_eq!(nm("holes-10x10").0, 80);
    assert_eq!(nm("holes-20x20").0, 320);
    assert_eq!(nm("torus-4x4"), (16, 32));
    assert_eq!(nm("one-room"), (1, 0));
    assert_eq!(nm("office"), (8, 9));
    assert_eq!(nm("tree"), (8, 7));
    assert_eq!(nm("parallel"), (3, 4));
    assert_eq!(nm("self-loop"), (3, 3));
    assert_eq!(nm("petersen"), (10, 15));
    assert_eq!(nm("triangle-tail"), (5, 5));
    for name in ["holes-10x10", "holes-20x20"] {
        match shipped(name).spec.world {
            WorldSpec::Lattice { holes, seed, .. } => {
                assert_eq!(holes, Some(0.2));
                assert!(seed.is_some(), "{name} records its seed");
            }
            _ => panic!("{name} is a lattice"),
        }
    }
}

#[test]
fn hand_made_embeddings_show_their_kind() {
    assert_eq!(shipped("parallel").world.parallel_edges(), 2);
    assert_eq!(shipped("self-loop").world.self_loops(), 1);
    assert_eq!(shipped("tree").world.genus(), 0);
    assert_eq!(shipped("office").world.genus(), 0);
    assert_eq!(shipped("torus-4x4").world.genus(), 1);
    // Petersen is not planar: no embedding of it has genus 0.
    let p = shipped("petersen");
    assert!(p.world.genus() >= 1);
    assert_eq!(p.world.degree_range(), (3, 3));
    assert!(p.positions.is_some());
    assert_eq!(shipped("triangle-tail").world.start(), 4);
    // The tree is given by rotation only.
    assert!(shipped("tree").positions.is_none());
}

#[test]
fn builtin_is_the_default_file() {
    let b = scenario::builtin();
    let d = shipped("default");
    assert_eq!(b.world, d.world);
    assert_eq!(b.spec, d.spec);
    assert_eq!(b.world.n(), 36 - 7);
}

#[test]
fn explicit_embedding_rebuilds_the_same_world() {
    for (stem, s) in all() {
        let spec = scenario::embedded_spec(&s);
        let text = scenario::to_ron(&spec);
        let back = scenario::parse(&text, &stem).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(back.world, s.world, "{stem}");
        assert_eq!(back.positions, s.positions, "{stem}");
        // Written RON reads back as the same spec, and twice gives the same bytes.
        assert_eq!(scenario::to_ron(&back.spec), text, "{stem}");
        let again = scenario::parse(&scenario::to_ron(&s.spec), &stem).unwrap();
        assert_eq!(again.spec, s.spec, "{stem}");
    }
}

/// The hole rule of docs/guide.md, written again independently of src/scenario/holes.rs.
fn documented_holes(rows: usize, cols: usize, fraction: f64, seed: u64) -> Vec<usize> {
    let n = rows * cols;
    let k = (fraction * n as f64).round() as usize;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // Uniform in 0..m: keep draws below the largest multiple of m, mod m.
    let below = |rng: &mut ChaCha8Rng, m: u64| loop {
        let x = rng.next_u64();
        if x < (u64::MAX / m) * m {
            return (x % m) as usize;
        }
    };
    loop {
        let mut cells: Vec<usize> = (0..n).collect();
        for i in 0..k {
            let j = i + below(&mut rng, (n - i) as u64);
            cells.swap(i, j);
        }
        let mut present = vec![true; n];
        for &c in &cells[..k] {
            present[c] = false;
        }
        let kept: Vec<usize> = (0..n).filter(|&v| present[v]).collect();
        // Connected, by a flood fill over kept 4-neighbours.
        let mut seen = vec![false; n];
        let mut stack = vec![kept[0]];
        seen[kept[0]] = true;
        while let Some(v) = stack.pop() {
            let (r, c) = (v / cols, v % cols);
            let mut near = vec![];
            if r > 0 {
                near.push(v - cols);
            }
            if r + 1 < rows {
                near.push(v + cols);
            }
            if c > 0 {
                near.push(v - 1);
            }
            if c + 1 < cols {
                near.push(v + 1);
            }
            for w in near {
                if present[w] && !seen[w] {
                    seen[w] = true;
                    stack.push(w);
                }
            }
        }
        if kept.iter().all(|&v| seen[v]) {
            return kept;
        }
    }
}

#[test]
fn holes_follow_the_documented_rule() {
    for (rows, cols, f, seed) in [
        (10, 10, 0.2, 1),
        (20, 20, 0.2, 1),
        (6, 6, 0.2, 1),
        (7, 5, 0.3, 99),
    ] {
        let text = format!(
            "Scenario(name: \"h\", world: Lattice(rows: {rows}, cols: {cols}, holes: {f}, seed: {seed}))"
        );
        let s = scenario::parse(&text, "h").unwrap();
        let kept = documented_holes(rows, cols, f, seed);
        let drawn: Vec<usize> = s
            .positions
            .unwrap()
            .iter()
            .map(|&(x, y)| (-y) as usize * cols + x as usize)
            .collect();
        assert_eq!(drawn, kept, "{rows}x{cols} {f} seed {seed}");
        assert_eq!(s.world.n(), kept.len());
    }
}

#[test]
fn lattice_ports_are_north_east_south_west() {
    let s = scenario::parse(
        "Scenario(name: \"l\", world: Lattice(rows: 3, cols: 3))",
        "l",
    )
    .unwrap();
    let w = &s.world;
    // The centre (1, 1) = vertex 4: N is 1, E is 5, S is 7, W is 3.
    let ends: Vec<usize> = (0..4).map(|p| w.end(4, p).vertex).collect();
    assert_eq!(ends, vec![1, 5, 7, 3]);
    // The north-west corner has only E and S, in that order.
    assert_eq!(w.degree(0), 2);
    assert_eq!((w.end(0, 0).vertex, w.end(0, 1).vertex), (1, 3));
}

#[test]
fn positions_order_doors_clockwise_from_north_inclusive() {
    // Centre 0 with neighbours due N, a hair west of N, E, S and W.
    let positions = [
        (0.0, 0.0),
        (0.0, 1.0),
        (-0.001, 1.0),
        (1.0, 0.0),
        (0.0, -1.0),
        (-1.0, 0.0),
    ];
    let edges: Vec<(usize, usize)> = (1..6).map(|w| (0, w)).collect();
    let rotation = clew::world::rotation_from_positions(&positions, &edges).unwrap();
    // Due north first (inclusive), then clockwise: E, S, W, and the edge just
    // west of north last.
    assert_eq!(rotation[0], vec![0, 2, 3, 4, 1]);
}
