//! Counts for docs/results.md, "What each oracle can map": every rooted
//! multigraph of small sizes, planar embeddings of simple graphs from
//! nauty, random worlds and the Figure 4 lattices; every answer checked by
//! `mappable_support::check` (separate refinement for a "no", every robot
//! of the oracle for a "yes"). Small sizes by default; `CLEW_LARGE=1` for
//! the sizes reported in the docs.

use crate::common;
use crate::mappable_support;

use clew::algo::Choice;
use clew::body::Halt;
use clew::mappable::{Limits, Oracle, Verdict, decide};
use clew::world::World;
use mappable_support::*;
use std::sync::Arc;

const MARKERS: [Oracle; 2] = [Oracle::FixedMarker, Oracle::Marker];

/// The "unknown" answers that are only about robots: no twin exists (the
/// search was complete, or Q minimal), yet no built-in robot finishes.
/// Every "unknown" at these sizes must be one of them: none comes from a
/// search that stopped at its bound.
fn twin_free_unknowns(worlds: &[World], o: Oracle) -> usize {
    let mut count = 0;
    for w in worlds {
        let a = decide(w, o, Limits::default()).unwrap();
        if a.verdict == Verdict::Unknown {
            assert!(a.twin_free, "{o:?} {:?}: {}", w.to_ports(), a.reason);
            if o == Oracle::Marker {
                // The hand-over to fixed-marker cannot help: a fixed marker
                // has a twin there.
                let fixed = decide(w, Oracle::FixedMarker, Limits::default()).unwrap();
                assert_eq!(fixed.verdict, Verdict::No, "{:?}", w.to_ports());
            }
            eprintln!(
                "  unknown, twin-free: {:?} start {} port {}",
                w.to_ports(),
                w.start(),
                w.start_port()
            );
            count += 1;
        }
    }
    count
}

#[test]
fn rooted_multigraphs_counts() {
    let sizes: &[(usize, usize)] = if large() {
        &[
            (1, 1),
            (1, 2),
            (2, 1),
            (2, 2),
            (2, 3),
            (2, 4),
            (3, 2),
            (3, 3),
            (3, 4),
            (4, 3),
            (4, 4),
            (4, 5),
            (4, 6),
            (5, 6),
        ]
    } else {
        &[(1, 1), (1, 2), (2, 2), (2, 3), (3, 3), (3, 4)]
    };
    for &(n, m) in sizes {
        let worlds = rooted_multigraphs(n, m);
        let simple: Vec<World> = worlds
            .iter()
            .filter(|w| !common::has_repeated_neighbour(w))
            .cloned()
            .collect();
        for o in MARKERS {
            let [yes, no, unknown] = tally(&worlds, o);
            eprintln!(
                "multigraphs (n, m) = ({n}, {m}): {} rooted worlds, {o:?}: yes {yes}, no {no}, unknown {unknown}",
                worlds.len()
            );
            assert_eq!(unknown, twin_free_unknowns(&worlds, o), "({n}, {m}) {o:?}");
            // The issue's goal, met: no "unknown" at these sizes.
            assert_eq!(unknown, 0, "({n}, {m}) {o:?}");
        }
        // Dudek et al.: a movable marker maps every simple graph.
        assert_eq!(tally(&simple, Oracle::Marker)[0], simple.len());
    }
}

/// The issue's numbers, to compare: 234 rooted worlds at (3, 4), 22 950
/// at (4, 6).
#[test]
fn rooted_multigraph_enumeration_matches_the_issue() {
    assert_eq!(rooted_multigraphs(3, 4).len(), 234);
    if large() {
        assert_eq!(rooted_multigraphs(4, 6).len(), 22_950);
    }
}

/// Planar embeddings of connected simple graphs (nauty-geng | nauty-planarg
/// -p), rooted at every start state.
fn planar(n: usize) -> Option<Vec<World>> {
    use std::process::{Command, Stdio};
    let geng = Command::new("nauty-geng")
        .args(["-cq", &n.to_string()])
        .stdout(Stdio::piped())
        .spawn()
        .ok()?;
    let out = Command::new("nauty-planarg")
        .args(["-pq"])
        .stdin(geng.stdout?)
        .output()
        .ok()?;
    let graphs = clew::scenario::planar_code::parse(&out.stdout, "planarg").ok()?;
    let mut worlds = Vec::new();
    for g in graphs {
        let spec = g.to_spec("p", "").ok()?;
        let w = spec.build().ok()?.world;
        worlds.push(World::clone(&w));
    }
    Some(worlds)
}

fn rooted_everywhere(worlds: &[World]) -> Vec<World> {
    let mut seen = std::collections::BTreeSet::new();
    let mut out = Vec::new();
    for w in worlds {
        for v in 0..w.n() {
            for p in 0..w.degree(v).max(1) {
                let r = w.with_start(v, p).unwrap();
                if seen.insert(canonical(&r)) {
                    out.push(r);
                }
            }
        }
    }
    out
}

#[test]
fn planar_simple_graphs_counts() {
    let top = if large() { 6 } else { 5 };
    for n in 1..=top {
        let Some(graphs) = planar(n) else {
            eprintln!("nauty-geng / nauty-planarg not found: skipped");
            return;
        };
        let worlds = rooted_everywhere(&graphs);
        for o in MARKERS {
            let [yes, no, unknown] = tally(&worlds, o);
            eprintln!(
                "planar n = {n}: {} graphs, {} rooted worlds, {o:?}: yes {yes}, no {no}, unknown {unknown}",
                graphs.len(),
                worlds.len()
            );
            assert_eq!(
                unknown,
                twin_free_unknowns(&worlds, o),
                "planar n = {n} {o:?}"
            );
            assert_eq!(unknown, 0, "planar n = {n} {o:?}");
            if o == Oracle::Marker {
                assert_eq!(no, 0, "a movable marker maps every simple graph");
            }
        }
    }
    if large() {
        // n = 7: every graph, rooted at vertex 0, port 0.
        let Some(graphs) = planar(7) else { return };
        for o in MARKERS {
            let [yes, no, unknown] = tally(&graphs, o);
            eprintln!(
                "planar n = 7: {} graphs at vertex 0 port 0, {o:?}: yes {yes}, no {no}, unknown {unknown}",
                graphs.len()
            );
        }
    }
}

/// Runs of `marker` and `fixed-marker` on random worlds, half multigraphs:
/// how many map, how many stop, and the verdict where they stop. Neither
/// stops on a "yes" world.
#[test]
fn pebble_robots_stop_only_where_no_robot_could_finish() {
    let count: u64 = if large() { 10_000 } else { 600 };
    for name in ["marker", "fixed-marker"] {
        let o = clew::mappable::oracle(name).unwrap();
        let (mut mapped, mut stops) = (0, [0; 3]);
        for seed in 0..count {
            let n = 1 + seed as usize % 25;
            let w = if seed % 2 == 0 {
                common::random_world(seed, n, n)
            } else {
                common::random_simple_world(seed, n, [0, n / 2, 2 * n][seed as usize % 3])
            };
            let out = clew::run::run(
                &Arc::new(w.clone()),
                &Choice::new(name, None).unwrap(),
                Some(50_000_000),
                &mut clew::body::NullSink,
            );
            match out.halt {
                None => {
                    assert!(out.correct(), "{name} seed {seed}: {:?}", out.check);
                    mapped += 1;
                }
                Some(Halt::Cannot(_)) => {
                    let a = decide(&w, o, Limits::default()).unwrap();
                    check(&w, o, &a);
                    assert_ne!(
                        a.verdict,
                        Verdict::Yes,
                        "{name} stops on a yes world, seed {seed}"
                    );
                    stops[(a.verdict == Verdict::Unknown) as usize] += 1;
                }
                Some(h) => panic!("{name} seed {seed}: {h}"),
            }
        }
        eprintln!(
            "{name} on {count} random worlds: {mapped} mapped; stopped on {} \"no\" worlds and {} \"unknown\"",
            stops[0], stops[1]
        );
    }
}

/// The Figure 4 worlds: full k × k lattices and lattices with 20 % holes
/// (seeds 1..=30), the start at the first remaining cell.
#[test]
fn figure_4_worlds() {
    let top = if large() { 20 } else { 6 };
    let graphs = if large() { 30 } else { 3 };
    for o in MARKERS {
        let mut t = [0; 3];
        let mut worlds = 0;
        for k in 3..=top {
            for holes in [None, Some(0.2)] {
                let seeds = if holes.is_some() { graphs } else { 1 };
                for i in 0..seeds {
                    let spec = clew::scenario::Spec {
                        name: "l".into(),
                        description: None,
                        world: clew::scenario::WorldSpec::Lattice {
                            rows: k,
                            cols: k,
                            holes,
                            seed: holes.map(|_| 1 + i as u64),
                        },
                        start: 0,
                        start_port: 0,
                    };
                    let w = World::clone(&spec.build().unwrap().world);
                    let a = decide_checked(&w, o);
                    t[a.verdict as usize] += 1;
                    worlds += 1;
                }
            }
        }
        eprintln!(
            "Figure 4 worlds (k = 3..={top}, {graphs} holed per k): {worlds}, {o:?}: yes {}, no {}, unknown {}",
            t[0], t[1], t[2]
        );
    }
}

/// Completeness, checked by brute force apart from the search: every
/// world a marker cannot tell from W has W's n and m (the fibre argument),
/// so among all rooted worlds of that size, W has a twin (by the separate
/// refinement and `iso`) exactly when `decide` says "no".
#[test]
fn no_twin_is_missed_at_small_sizes() {
    let sizes: &[(usize, usize)] = if large() {
        &[(1, 2), (2, 3), (2, 4), (3, 4), (4, 5)]
    } else {
        &[(1, 2), (2, 3), (2, 4)]
    };
    for &(n, m) in sizes {
        let worlds = rooted_multigraphs(n, m);
        for w in &worlds {
            for o in MARKERS {
                let twin = worlds.iter().any(|x| {
                    clew::iso::isomorphic(x, w).is_err()
                        && match o {
                            Oracle::FixedMarker => fixed_alike(w, x, true),
                            _ => movable_alike(w, x),
                        }
                });
                let a = decide(w, o, Limits::default()).unwrap();
                assert_eq!(
                    twin,
                    a.verdict == Verdict::No,
                    "({n}, {m}) {o:?} {:?} start {} port {}: {}",
                    w.to_ports(),
                    w.start(),
                    w.start_port(),
                    a.reason
                );
            }
        }
        eprintln!(
            "({n}, {m}): {} rooted worlds, every twin found",
            worlds.len()
        );
    }
}
