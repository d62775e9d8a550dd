//! Section III: `distinguish` on cycles, lattices and one-vertex rotation
//! changes; every walk it returns is replayed on the robot's body in both
//! worlds, and small worlds are checked against exhaustive walks.

use clew::body::{Body, StringLength};
use clew::distinguish::{Start, Verdict, distinguish, start_doors_alike};
use clew::event::Intent;
use clew::world::{self, World};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::sync::Arc;

/// Degrees the robot's own body senses along `walk` (start included), or
/// fewer if a door is missing: the ground-truth physics, not the library's
/// own simulation.
fn body_senses(world: &World, start: Start, walk: &[usize]) -> Vec<usize> {
    let w = Arc::new(world.with_start(start.vertex, start.port).unwrap());
    let mut body: Body = Body::new(w, StringLength::Epsilon);
    let mut out = vec![body.degree()];
    for &door in walk {
        if door >= body.degree() {
            break;
        }
        body.go(door, Intent::Travel).unwrap();
        out.push(body.degree());
    }
    out
}

/// Checks a Distinguished verdict by replaying the walk in both worlds.
fn assert_walk_distinguishes(a: &World, sa: Start, b: &World, sb: Start, v: &Verdict) {
    let Verdict::Distinguished {
        walk,
        sensed,
        degree_a,
        degree_b,
    } = v
    else {
        panic!("expected a distinguishing walk, got {v:?}");
    };
    let da = body_senses(a, sa, walk);
    let db = body_senses(b, sb, walk);
    assert_eq!(
        da.len(),
        walk.len() + 1,
        "walk {walk:?} is not walkable in A"
    );
    assert_eq!(
        db.len(),
        walk.len() + 1,
        "walk {walk:?} is not walkable in B"
    );
    assert_eq!(&da[..walk.len()], sensed.as_slice());
    assert_eq!(&db[..walk.len()], sensed.as_slice());
    assert_eq!(da[walk.len()], *degree_a);
    assert_eq!(db[walk.len()], *degree_b);
    assert_ne!(degree_a, degree_b);
}

#[test]
fn every_cycle_is_indistinguishable_from_every_other() {
    for n in 3..=12 {
        for m in 3..=12 {
            let a = world::cycle(n).unwrap();
            let b = world::cycle(m).unwrap();
            let v = distinguish(&a, Start::of(&a), &b, Start::of(&b)).unwrap();
            assert!(v.indistinguishable(), "C{n} vs C{m}: {v:?}");
            assert!(
                v.explain().contains("2-door rooms forever"),
                "{}",
                v.explain()
            );
            // The start reference does not matter either.
            let other = Start { vertex: 0, port: 1 };
            assert!(
                distinguish(&a, Start::of(&a), &b, other)
                    .unwrap()
                    .indistinguishable()
            );
        }
    }
}

fn full_lattice(k: usize) -> World {
    world::lattice(k, k, &vec![true; k * k]).unwrap()
}

#[test]
fn symmetric_corners_of_a_full_lattice_are_indistinguishable() {
    for k in 2..=7 {
        let w = full_lattice(k);
        // Corners facing along the boundary clockwise: NW facing east (port
        // 0 of [E, S]), NE facing south (port 0 of [S, W]), SE facing west
        // (port 1 of [N, W]), SW facing north (port 0 of [N, E]). A quarter
        // turn maps each onto the next, and turns keep the clockwise order.
        let corners = [
            Start { vertex: 0, port: 0 },
            Start {
                vertex: k - 1,
                port: 0,
            },
            Start {
                vertex: k * k - 1,
                port: 1,
            },
            Start {
                vertex: k * (k - 1),
                port: 0,
            },
        ];
        for &c in &corners {
            for &d in &corners {
                let v = distinguish(&w, c, &w, d).unwrap();
                assert!(v.indistinguishable(), "k={k} corners {c:?},{d:?}: {v:?}");
                assert_exact(&w, c, &w, d, &v);
            }
        }
        // The centre against itself under a quarter turn (odd k).
        if k % 2 == 1 && k >= 3 {
            let centre = k * k / 2;
            for p in 0..4 {
                let v = distinguish(
                    &w,
                    Start {
                        vertex: centre,
                        port: 0,
                    },
                    &w,
                    Start {
                        vertex: centre,
                        port: p,
                    },
                )
                .unwrap();
                assert!(v.indistinguishable(), "k={k} centre port {p}: {v:?}");
                assert_exact(
                    &w,
                    Start {
                        vertex: centre,
                        port: 0,
                    },
                    &w,
                    Start {
                        vertex: centre,
                        port: p,
                    },
                    &v,
                );
            }
        }
    }
}

#[test]
fn mirror_image_starts_on_a_lattice_are_distinguished() {
    // Facing east at NW vs facing west at NE: a mirror image, which no
    // rotation of the plane produces, so clockwise order tells them apart.
    for k in 3..=7 {
        let w = full_lattice(k);
        let sa = Start { vertex: 0, port: 0 };
        let sb = Start {
            vertex: k - 1,
            port: 1,
        };
        let v = distinguish(&w, sa, &w, sb).unwrap();
        assert_walk_distinguishes(&w, sa, &w, sb, &v);
        assert_exact(&w, sa, &w, sb, &v);
    }
}

#[test]
fn a_corner_and_an_edge_vertex_differ_at_the_start() {
    let w = full_lattice(4);
    let sa = Start { vertex: 0, port: 0 };
    let sb = Start { vertex: 1, port: 0 };
    let v = distinguish(&w, sa, &w, sb).unwrap();
    assert_walk_distinguishes(&w, sa, &w, sb, &v);
    let Verdict::Distinguished { walk, .. } = &v else {
        unreachable!()
    };
    assert!(walk.is_empty());
    assert!(
        v.explain().contains("degree 2 in A and 3 in B"),
        "{}",
        v.explain()
    );
}

/// The same world with ports p and q of vertex v exchanged: the cyclic order
/// at v changes (for degree >= 3), nothing else does.
fn swap_ports(w: &World, v: usize, p: usize, q: usize) -> World {
    let mut ports = w.to_ports();
    let (a, b) = (ports[v][p], ports[v][q]);
    assert!(a.0 != v && b.0 != v, "no self-loops here");
    ports[v][p] = b;
    ports[v][q] = a;
    ports[a.0][a.1] = (v, q);
    ports[b.0][b.1] = (v, p);
    World::from_ports(ports, w.start(), w.start_port()).unwrap()
}

#[test]
fn a_different_rotation_at_one_vertex_is_distinguished() {
    // Degrees are all the robot senses, so a change of cyclic order is not
    // always visible (on the 3 × 3 lattice the centre's four neighbours all
    // look alike); each verdict is checked against exhaustive search, and
    // on larger lattices every such change must show.
    let mut checked = 0;
    let mut hidden = 0;
    for k in 3..=6 {
        let w = full_lattice(k);
        for v in 0..w.n() {
            let d = w.degree(v);
            if d < 3 {
                continue;
            }
            for (p, q) in [(0, 1), (1, 2), (0, 2)] {
                let b = swap_ports(&w, v, p, q);
                let s = Start::of(&w);
                let verdict = distinguish(&w, s, &b, s).unwrap();
                assert_exact(&w, s, &b, s, &verdict);
                if verdict.indistinguishable() {
                    hidden += 1;
                    eprintln!("k={k}: swapping ports {p},{q} at vertex {v} is invisible");
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 100);
    assert!(hidden < checked / 10, "{hidden} of {checked} invisible");
}

#[test]
fn renumbering_the_ports_of_a_vertex_is_not_a_difference() {
    // `rotated` turns the port numbering (same cyclic order), a relabelling
    // the robot cannot see.
    let w = full_lattice(5);
    for v in [0, 1, 6, 12] {
        for turn in 1..w.degree(v) {
            let b = w.rotated(v, turn);
            let verdict = distinguish(&w, Start::of(&w), &b, Start::of(&b)).unwrap();
            assert!(
                verdict.indistinguishable(),
                "v={v} turn={turn}: {verdict:?}"
            );
        }
    }
}

#[test]
fn a_lattice_with_holes_against_itself_elsewhere() {
    let spec = clew::scenario::WorldSpec::Lattice {
        rows: 6,
        cols: 6,
        holes: Some(0.2),
        seed: Some(7),
    };
    let sc = clew::scenario::Spec {
        name: "t".into(),
        description: None,
        world: spec,
        start: 0,
        start_port: 0,
    }
    .build()
    .unwrap();
    let w = &sc.world;
    for v in 1..w.n() {
        for p in 0..w.degree(v) {
            let sb = Start { vertex: v, port: p };
            let verdict = distinguish(w, Start::of(w), w, sb).unwrap();
            assert_exact(w, Start::of(w), w, sb, &verdict);
        }
    }
}

#[test]
fn bad_starts_are_errors_not_panics() {
    let w = world::cycle(4).unwrap();
    let e = distinguish(&w, Start { vertex: 9, port: 0 }, &w, Start::of(&w)).unwrap_err();
    assert!(e.to_string().contains("no vertex 9"), "{e}");
    let e = distinguish(&w, Start::of(&w), &w, Start { vertex: 1, port: 5 }).unwrap_err();
    assert!(e.to_string().contains("no port 5"), "{e}");
    let big = world::cycle(600_000).unwrap();
    let e = distinguish(&big, Start::of(&big), &big, Start::of(&big)).unwrap_err();
    assert!(e.to_string().contains("at most"), "{e}");
}

#[test]
fn the_single_vertex_world() {
    let one = world::cycle(1).unwrap();
    let single = World::from_ports(vec![vec![]], 0, 0).unwrap();
    let v = distinguish(&single, Start::of(&single), &single, Start::of(&single)).unwrap();
    assert!(v.indistinguishable());
    let v = distinguish(&single, Start::of(&single), &one, Start::of(&one)).unwrap();
    assert!(!v.indistinguishable());
}

/// A random connected multigraph (self-loops and parallel edges allowed)
/// with degrees 1..=3.
fn random_world(rng: &mut ChaCha8Rng, n: usize) -> World {
    loop {
        let mut ends = Vec::new();
        for v in 0..n {
            let d = 1 + (rng.next_u32() % 3) as usize;
            ends.extend(std::iter::repeat_n(v, d));
        }
        if ends.len() % 2 == 1 {
            ends.push((rng.next_u32() as usize) % n);
        }
        for i in (1..ends.len()).rev() {
            let j = (rng.next_u32() as usize) % (i + 1);
            ends.swap(i, j);
        }
        let mut ports: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
        let mut slot = Vec::new();
        for &v in &ends {
            slot.push((v, ports[v].len()));
            ports[v].push((0, 0));
        }
        for pair in slot.chunks(2) {
            let (a, b) = (pair[0], pair[1]);
            ports[a.0][a.1] = b;
            ports[b.0][b.1] = a;
        }
        if let Ok(w) = World::from_ports(ports, 0, 0) {
            return w;
        }
    }
}

/// The length of the shortest walk that tells the two starts apart, or
/// `None` if none does: breadth-first search over pairs of states (the
/// product of the two worlds), exact because the pairs are finite.
fn brute_force(a: &World, sa: Start, b: &World, sb: Start) -> Option<usize> {
    let mut seen = std::collections::HashSet::new();
    let mut frontier = vec![((sa.vertex, sa.port), (sb.vertex, sb.port))];
    seen.insert(frontier[0]);
    let mut step = 0;
    while !frontier.is_empty() {
        let mut next = Vec::new();
        for &((va, pa), (vb, pb)) in &frontier {
            let d = a.degree(va);
            if d != b.degree(vb) {
                return Some(step);
            }
            for i in 0..d {
                let ea = a.end(va, (pa + i) % d);
                let eb = b.end(vb, (pb + i) % d);
                let pair = ((ea.vertex, ea.port), (eb.vertex, eb.port));
                if seen.insert(pair) {
                    next.push(pair);
                }
            }
        }
        frontier = next;
        step += 1;
    }
    None
}

/// Checks a verdict against the exhaustive search, and replays its walk.
fn assert_exact(a: &World, sa: Start, b: &World, sb: Start, v: &Verdict) {
    match (v, brute_force(a, sa, b, sb)) {
        (Verdict::Indistinguishable { .. }, None) => {}
        (Verdict::Distinguished { walk, .. }, Some(len)) => {
            assert_eq!(walk.len(), len, "not the shortest walk");
            assert_walk_distinguishes(a, sa, b, sb, v);
        }
        (v, brute) => panic!("verdict {v:?} but exhaustive search says {brute:?}"),
    }
}

#[test]
fn agrees_with_exhaustive_walks_on_small_random_worlds() {
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let mut distinguished = 0;
    let mut alike = 0;
    for _ in 0..1000 {
        let n = 1 + (rng.next_u32() % 5) as usize;
        let a = random_world(&mut rng, n);
        let nb = 1 + (rng.next_u32() % 5) as usize;
        let b = random_world(&mut rng, nb);
        let sa = Start::of(&a);
        let sb = Start {
            vertex: 0,
            port: (rng.next_u32() as usize) % b.degree(0).max(1),
        };
        let verdict = distinguish(&a, sa, &b, sb).unwrap();
        assert_exact(&a, sa, &b, sb, &verdict);
        match &verdict {
            Verdict::Indistinguishable { .. } => alike += 1,
            Verdict::Distinguished { .. } => distinguished += 1,
        }
    }
    assert!(distinguished > 200 && alike > 20, "{distinguished} {alike}");
}

/// Whether a robot sensing degrees and a mark on the start vertex can tell
/// start ports p and q apart: a search over pairs of (vertex, entry port)
/// states, independent of the refinement.
fn pebble_tells(w: &World, p: usize, q: usize) -> bool {
    let v0 = w.start();
    let sense = |v: usize| (w.degree(v), v == v0);
    let mut seen = std::collections::HashSet::new();
    let mut todo = vec![((v0, p), (v0, q))];
    while let Some(((a, pa), (b, pb))) = todo.pop() {
        if sense(a) != sense(b) {
            return true;
        }
        if !seen.insert(((a, pa), (b, pb))) {
            continue;
        }
        let d = w.degree(a);
        for door in 0..d {
            let (ea, eb) = (w.end(a, (pa + door) % d), w.end(b, (pb + door) % d));
            todo.push(((ea.vertex, ea.port), (eb.vertex, eb.port)));
        }
    }
    false
}

#[test]
fn counts_the_start_doors_a_pebble_robot_cannot_tell_apart() {
    let load = |name: &str| {
        clew::scenario::load(std::path::Path::new(&format!("scenarios/{name}.ron")))
            .unwrap()
            .world
    };
    assert_eq!(start_doors_alike(&load("torus-4x4")).unwrap(), 4);
    assert_eq!(start_doors_alike(&load("petersen")).unwrap(), 1);
    assert_eq!(start_doors_alike(&full_lattice(5)).unwrap(), 1);
    assert_eq!(start_doors_alike(&world::cycle(6).unwrap()).unwrap(), 2);
    // One vertex with self-loops: every walk comes back to the mark.
    let loops = World::from_ports(vec![vec![(0, 3), (0, 2), (0, 1), (0, 0)]], 0, 0).unwrap();
    assert_eq!(start_doors_alike(&loops).unwrap(), 4);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for name in [
        "office",
        "parallel",
        "self-loop",
        "triangle-tail",
        "tree",
        "one-room",
    ] {
        let w = load(name);
        let d = w.degree(w.start()).max(1);
        let alike = (0..d)
            .filter(|&p| !pebble_tells(&w, w.start_port(), p))
            .count();
        assert_eq!(start_doors_alike(&w).unwrap(), alike, "{name}");
        // Turning the world's numbering at some vertex changes nothing.
        let v = (rng.next_u64() % w.n() as u64) as usize;
        assert_eq!(
            start_doors_alike(&w.rotated(v, 1)).unwrap(),
            alike,
            "{name}"
        );
    }
}
