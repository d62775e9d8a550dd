//! The isomorphism checker (MODEL.md §4): accepts relabelled and rotated
//! twins, rejects a swapped rotation, a moved start, an extra edge; never
//! panics on exchange files, which are validated when loaded.

use clew::exchange::{DoorEnd, Exchange, Vertex};
use clew::iso::{isomorphic, isomorphic_any_reference};
use clew::scenario;
use clew::world::World;
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::path::Path;

fn shipped(name: &str) -> World {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenarios/{name}.ron"));
    (*scenario::load(&path).unwrap().world).clone()
}

const WORLDS: &[&str] = &[
    "office",
    "tree",
    "parallel",
    "self-loop",
    "petersen",
    "one-room",
    "triangle-tail",
    "torus-4x4",
    "holes-10x10",
    "cycle-3",
    "default",
];

fn below(rng: &mut ChaCha8Rng, n: usize) -> usize {
    (rng.next_u64() % n as u64) as usize
}

fn permutation(rng: &mut ChaCha8Rng, n: usize) -> Vec<usize> {
    let mut p: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        p.swap(i, below(rng, i + 1));
    }
    p
}

#[test]
fn accepts_relabelled_and_rotated_twins() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for name in WORLDS {
        let w = shipped(name);
        for _ in 0..20 {
            let mut twin = w.relabelled(&permutation(&mut rng, w.n()));
            for _ in 0..3 {
                let v = below(&mut rng, w.n());
                twin = twin.rotated(v, below(&mut rng, 5));
            }
            assert_eq!(isomorphic(&w, &twin), Ok(()), "{name}");
            assert_eq!(isomorphic(&twin, &w), Ok(()), "{name}");
        }
    }
}

/// Face lengths, sorted: equal for isomorphic rooted embeddings, so when they
/// differ the worlds are certainly not isomorphic.
fn face_lengths(w: &World) -> Vec<usize> {
    let mut seen = vec![false; 2 * w.m()];
    let mut lengths = vec![];
    for v in 0..w.n() {
        for p in 0..w.degree(v) {
            let (mut x, mut q, mut len) = (v, p, 0);
            while !seen[w.port_index(x, q)] {
                seen[w.port_index(x, q)] = true;
                let e = w.end(x, q);
                x = e.vertex;
                q = (e.port + 1) % w.degree(x);
                len += 1;
            }
            if len > 0 {
                lengths.push(len);
            }
        }
    }
    lengths.sort();
    lengths
}

/// `w` with ports a and b of v exchanged (what they lead to, and back).
fn swap_ports(w: &World, v: usize, a: usize, b: usize) -> World {
    let mut ports = w.to_ports();
    let old = ports.clone();
    let moved = |x: usize, p: usize| match (x == v, p) {
        (true, p) if p == a => b,
        (true, p) if p == b => a,
        _ => p,
    };
    for (x, list) in old.iter().enumerate() {
        for (p, &(y, q)) in list.iter().enumerate() {
            ports[x][moved(x, p)] = (y, moved(y, q));
        }
    }
    let start_port = if w.start() == v {
        moved(v, w.start_port())
    } else {
        w.start_port()
    };
    World::from_ports(ports, w.start(), start_port).unwrap()
}

#[test]
fn rejects_a_single_swapped_rotation() {
    let mut certain = 0;
    for name in WORLDS {
        let w = shipped(name);
        for v in (0..w.n()).filter(|&v| w.degree(v) >= 3) {
            let swapped = swap_ports(&w, v, 0, 1);
            // Rotating a twin of the swapped world does not bring it back.
            let twin = swapped.rotated(v, 1);
            if face_lengths(&swapped) != face_lengths(&w) {
                assert!(isomorphic(&w, &swapped).is_err(), "{name} v{v}");
                assert!(isomorphic(&w, &twin).is_err(), "{name} v{v}");
                assert!(!isomorphic_any_reference(&w, &swapped), "{name} v{v}");
                certain += 1;
            }
        }
    }
    assert!(certain >= 50, "{certain}");
    // The lattice centre with N and E exchanged, spelled out.
    let l = shipped("lattice-4x4");
    assert!(isomorphic(&l, &swap_ports(&l, 5, 0, 1)).is_err());
}

#[test]
fn rejects_a_moved_start_unless_the_world_is_symmetric() {
    for name in ["office", "triangle-tail", "holes-10x10", "tree", "parallel"] {
        let w = shipped(name);
        for s in (0..w.n()).filter(|&s| s != w.start()) {
            let moved = w.with_start(s, 0).unwrap();
            assert!(isomorphic(&w, &moved).is_err(), "{name} start {s}");
        }
    }
    // A cycle looks the same from every vertex; the checker must say so.
    let c = shipped("cycle-6");
    for s in 0..6 {
        assert_eq!(isomorphic(&c, &c.with_start(s, 0).unwrap()), Ok(()));
    }
    // Turning the start reference: a different rooted world, unless any
    // reference is allowed.
    let o = shipped("office");
    let turned = o.with_start(o.start(), 1).unwrap();
    assert!(isomorphic(&o, &turned).is_err());
    assert!(isomorphic_any_reference(&o, &turned));
}

#[test]
fn rejects_an_extra_edge() {
    for name in ["office", "cycle-3", "petersen", "one-room", "self-loop"] {
        let w = shipped(name);
        let mut ports = w.to_ports();
        // A new self-loop at the last vertex (any vertex works; this one keeps
        // the start reference valid).
        let v = w.n() - 1;
        let d = ports[v].len();
        ports[v].push((v, d + 1));
        ports[v].push((v, d));
        let extra = World::from_ports(ports, w.start(), w.start_port()).unwrap();
        assert!(isomorphic(&w, &extra).is_err(), "{name}");
        assert!(isomorphic(&extra, &w).is_err(), "{name}");
    }
}

#[test]
fn exchange_round_trips_and_is_isomorphic() {
    for name in WORLDS {
        let w = shipped(name);
        let x = Exchange::from_json(&Exchange::from_world(&w).to_json()).unwrap();
        assert_eq!(isomorphic(&x, &w), Ok(()), "{name}");
        assert_eq!(isomorphic(&w, &x), Ok(()), "{name}");
    }
}

#[test]
fn exchange_from_json_rejects_bad_input_with_one_line() {
    let ok = r#"{"start": 0, "start_port": 0, "vertices": [{"doors": [{"to": 1, "door": 0}]}, {"doors": [{"to": 0, "door": 0}]}]}"#;
    assert!(Exchange::from_json(ok).is_ok());
    let cases = [
        ("", "1:0"),
        ("{", "EOF"),
        ("[1, 2]", "expected"),
        (
            r#"{"start": 0, "start_port": 0, "vertices": []}"#,
            "`vertices` is empty",
        ),
        (
            r#"{"start": 2, "start_port": 0, "vertices": [{"doors": []}]}"#,
            "start 2 is out of range",
        ),
        (
            r#"{"start": 0, "start_port": 1, "vertices": [{"doors": []}]}"#,
            "start_port 1 is out of range",
        ),
        (
            r#"{"start": -1, "start_port": 0, "vertices": [{"doors": []}]}"#,
            "invalid value",
        ),
        (
            r#"{"start": 0, "start_port": 0, "vertices": [{"doors": []}], "extra": 1}"#,
            "unknown field",
        ),
        (
            r#"{"start": 0, "start_port": 0, "vertices": [{"doors": [{"to": 5, "door": 0}]}]}"#,
            "does not exist",
        ),
        (
            r#"{"start": 0, "start_port": 0, "vertices": [{"doors": [{"to": 0, "door": 0}]}]}"#,
            "does not lead back",
        ),
        (
            r#"{"start": 0, "start_port": 0, "vertices": [{"doors": [{"to": 1, "door": 0}]}, {"doors": [null]}]}"#,
            "does not lead back",
        ),
        (
            r#"{"start": 0, "start_port": 0, "vertices": [{"doors": [{"to": 1, "door": 0}, {"to": 1, "door": 0}]}, {"doors": [{"to": 0, "door": 0}]}]}"#,
            "does not lead back",
        ),
    ];
    for (text, want) in cases {
        let e = Exchange::from_json(text).unwrap_err();
        assert!(e.contains(want), "{text}: {e}");
        assert!(!e.contains('\n'), "{e}");
    }
    // A map with an unexplored door is valid exchange, but not a complete map.
    let partial = r#"{"start": 0, "start_port": 0, "vertices": [{"doors": [{"to": 1, "door": 0}, null]}, {"doors": [{"to": 0, "door": 0}]}]}"#;
    let x = Exchange::from_json(partial).unwrap();
    assert_eq!(Exchange::from_json(&x.to_json()), Ok(x.clone()));
    assert!(x.to_json().contains("null"));
    let w = World::from_ports(vec![vec![(1, 0), (1, 1)], vec![(0, 0), (0, 1)]], 0, 0).unwrap();
    assert!(isomorphic(&x, &w).is_err());
}

#[test]
fn isomorphic_never_panics_on_unvalidated_exchanges() {
    let w = shipped("cycle-3");
    let bad = [
        Exchange {
            start: 7,
            start_port: 0,
            vertices: vec![Vertex { doors: vec![] }; 3],
        },
        Exchange {
            start: 0,
            start_port: 9,
            vertices: vec![
                Vertex {
                    doors: vec![
                        Some(DoorEnd { to: 1, door: 1 }),
                        Some(DoorEnd { to: 9, door: 0 })
                    ],
                };
                3
            ],
        },
        Exchange {
            start: 0,
            start_port: 0,
            vertices: vec![
                Vertex {
                    doors: vec![
                        Some(DoorEnd { to: 1, door: 5 }),
                        Some(DoorEnd { to: 2, door: 0 }),
                    ],
                },
                Vertex { doors: vec![] },
                Vertex {
                    doors: vec![
                        Some(DoorEnd { to: 0, door: 1 }),
                        Some(DoorEnd { to: 1, door: 0 }),
                    ],
                },
            ],
        },
        Exchange {
            start: 0,
            start_port: 0,
            vertices: vec![],
        },
    ];
    for x in &bad {
        assert!(x.validate().is_err());
        assert!(isomorphic(x, &w).is_err());
        assert!(isomorphic(&w, x).is_err());
        let _ = isomorphic_any_reference(x, &w);
        let _ = isomorphic_any_reference(&w, x);
    }
}

/// A mismatch says whose vertex each number is: the first graph's or the
/// second's, in the names the caller gives (a run says map and world).
#[test]
fn a_mismatch_names_the_graph_of_each_vertex() {
    use clew::iso::{Mismatch, Side};
    // Two rooms joined by two corridors, and a map of it with the second
    // corridor unexplored at both ends.
    let w = World::from_ports(vec![vec![(1, 0), (1, 1)], vec![(0, 0), (0, 1)]], 0, 0).unwrap();
    let partial = r#"{"start": 0, "start_port": 0, "vertices": [{"doors": [{"to": 1, "door": 0}, null]}, {"doors": [{"to": 0, "door": 0}, null]}]}"#;
    let x = Exchange::from_json(partial).unwrap();
    let m = isomorphic(&x, &w).unwrap_err();
    assert_eq!(m, Mismatch::Unexplored(Side::A, 0, 1));
    assert_eq!(
        m.between("map", "world"),
        "door 1 of map vertex 0 is unexplored"
    );
    let m = isomorphic(&w, &x).unwrap_err();
    assert_eq!(m, Mismatch::Unexplored(Side::B, 0, 1));
    assert_eq!(
        m.between("world", "map"),
        "door 1 of map vertex 0 is unexplored"
    );
    assert_eq!(
        Mismatch::Vertices(1, 8).between("map", "world"),
        "the map has 1 vertex, the world 8"
    );
    // A run's wrong map is told as the map against the world.
    let one = r#"{"start": 0, "start_port": 0, "vertices": [{"doors": [null, null]}]}"#;
    let m = isomorphic(&Exchange::from_json(one).unwrap(), &w).unwrap_err();
    assert_eq!(
        clew::run::WrongMap(m).to_string(),
        "the map has 1 vertex, the world 2"
    );
}
