//! Checks of `clew mappable`'s answers written apart from the code that
//! finds them: a plain Moore partition refinement over the product states
//! of both worlds (for a fixed marker, (vertex, entry port); for a movable
//! marker, (vertex, entry port, where the marker is)), and every rooted
//! multigraph of a size, enumerated and deduplicated by a canonical form.
#![allow(dead_code)]

use clew::algo::Choice;
use clew::iso::isomorphic;
use clew::mappable::{Answer, Limits, Oracle, Verdict, decide};
use clew::world::World;
use std::collections::{BTreeSet, HashMap};
use std::sync::Arc;

/// A deterministic automaton: per state its label and its successors.
struct Automaton {
    label: Vec<Vec<u32>>,
    next: Vec<Vec<usize>>,
}

/// Moore's algorithm: refine by (label, successor classes) until stable;
/// returns the stable class of every state.
fn moore(a: &Automaton) -> Vec<usize> {
    let mut class: Vec<usize> = {
        let mut ids: HashMap<&Vec<u32>, usize> = HashMap::new();
        a.label
            .iter()
            .map(|l| {
                let k = ids.len();
                *ids.entry(l).or_insert(k)
            })
            .collect()
    };
    loop {
        let mut ids: HashMap<(usize, Vec<usize>), usize> = HashMap::new();
        let next: Vec<usize> = (0..class.len())
            .map(|s| {
                let key = (class[s], a.next[s].iter().map(|&t| class[t]).collect());
                let k = ids.len();
                *ids.entry(key).or_insert(k)
            })
            .collect();
        let before = class.iter().collect::<BTreeSet<_>>().len();
        if ids.len() == before {
            return next;
        }
        class = next;
    }
}

/// (world, vertex, port) states of both worlds, each vertex with a port.
fn ports_of(worlds: [&World; 2]) -> Vec<(usize, usize, usize)> {
    let mut out = Vec::new();
    for (w, world) in worlds.iter().enumerate() {
        for v in 0..world.n() {
            for p in 0..world.degree(v) {
                out.push((w, v, p));
            }
        }
    }
    out
}

/// Whether a robot with a marker fixed at each start (or none) senses the
/// same on every walk of relative doors in A and B from their starts.
pub fn fixed_alike(a: &World, b: &World, marker: bool) -> bool {
    let worlds = [a, b];
    let states = ports_of(worlds);
    let index: HashMap<(usize, usize, usize), usize> =
        states.iter().enumerate().map(|(i, &s)| (s, i)).collect();
    let mut auto = Automaton {
        label: Vec::new(),
        next: Vec::new(),
    };
    for &(w, v, p) in &states {
        let world = worlds[w];
        let d = world.degree(v);
        let marked = marker && v == world.start();
        auto.label.push(vec![d as u32, marked as u32]);
        auto.next.push(
            (0..d)
                .map(|i| {
                    let e = world.end(v, (p + i) % d);
                    index[&(w, e.vertex, e.port)]
                })
                .collect(),
        );
    }
    let class = moore(&auto);
    class[index[&(0, a.start(), a.start_port())]] == class[index[&(1, b.start(), b.start_port())]]
}

/// Whether a robot carrying one marker (put down, picked up, anywhere)
/// senses the same in A and B on every sequence of actions: the pairs of
/// states the same actions reach agree on degree, marker here, carrying.
pub fn movable_alike(a: &World, b: &World) -> bool {
    let worlds = [a, b];
    let mut states = Vec::new();
    for (w, &world) in worlds.iter().enumerate() {
        for v in 0..world.n() {
            for p in 0..world.degree(v) {
                for m in 0..=world.n() {
                    states.push((w, v, p, m));
                }
            }
        }
    }
    let index: HashMap<(usize, usize, usize, usize), usize> =
        states.iter().enumerate().map(|(i, &s)| (s, i)).collect();
    let mut auto = Automaton {
        label: Vec::new(),
        next: Vec::new(),
    };
    for &(w, v, p, m) in &states {
        let world = worlds[w];
        let n = world.n();
        let d = world.degree(v);
        auto.label
            .push(vec![d as u32, (m == v) as u32, (m == n) as u32]);
        let mut next: Vec<usize> = (0..d)
            .map(|i| {
                let e = world.end(v, (p + i) % d);
                index[&(w, e.vertex, e.port, m)]
            })
            .collect();
        // put, then take (each does nothing where it cannot be done)
        next.push(index[&(w, v, p, if m == n { v } else { m })]);
        next.push(index[&(w, v, p, if m == v { n } else { m })]);
        auto.next.push(next);
    }
    let class = moore(&auto);
    let start = |w: usize| {
        let world = worlds[w];
        index[&(w, world.start(), world.start_port(), world.n())]
    };
    class[start(0)] == class[start(1)]
}

/// Checks an answer: a "no" carries a twin that the independent
/// refinement finds indistinguishable and `iso` finds different; a "yes"
/// is mapped by every built-in algorithm of the oracle (knots-vertex may
/// stop honestly, MODEL.md §5).
pub fn check(world: &World, oracle: Oracle, answer: &Answer) {
    match answer.verdict {
        Verdict::No => {
            assert!(!answer.twin_free);
            let twin = answer.twin.as_ref().expect("a no carries a twin");
            assert!(
                isomorphic(twin, world).is_err(),
                "{oracle:?}: the twin is isomorphic to {:?}",
                world.to_ports()
            );
            let alike = match oracle {
                Oracle::Nothing => fixed_alike(world, twin, false),
                Oracle::FixedMarker => fixed_alike(world, twin, true),
                Oracle::Marker => movable_alike(world, twin),
                _ => panic!("{oracle:?} has no twins"),
            };
            assert!(
                alike,
                "{oracle:?}: the twin {:?} of {:?} is told apart",
                twin.to_ports(),
                world.to_ports()
            );
            // Written as a scenario, it reads back as the same world.
            let text = clew::mappable::twin_scenario("w", "o", answer).unwrap();
            let back = clew::scenario::parse(&text, "twin.ron").unwrap();
            assert_eq!(back.world.as_ref(), twin);
        }
        Verdict::Yes => {
            assert!(answer.twin.is_none() && answer.twin_free);
            for name in oracle.algorithms() {
                if name.starts_with("bounded") {
                    continue;
                }
                let out = clew::run::run(
                    &Arc::new(world.clone()),
                    &Choice::new(name, None).unwrap(),
                    Some(10_000_000),
                    &mut clew::body::NullSink,
                );
                if name == "knots-vertex" && out.halt.is_some() && out.map.is_none() {
                    continue;
                }
                assert!(
                    out.correct(),
                    "{name} on a yes world {:?} (start {} port {}): {:?} {:?}",
                    world.to_ports(),
                    world.start(),
                    world.start_port(),
                    out.halt,
                    out.check
                );
            }
        }
        Verdict::Unknown => {}
    }
}

/// Decides and checks.
pub fn decide_checked(world: &World, oracle: Oracle) -> Answer {
    let answer = decide(world, oracle, Limits::default()).unwrap();
    check(world, oracle, &answer);
    answer
}

/// A canonical form of a rooted embedded world: vertices numbered in the
/// order a breadth-first search from the start state meets them, ports
/// read from the entry port; equal forms iff rooted isomorphic.
pub fn canonical(world: &World) -> Vec<usize> {
    let n = world.n();
    let mut number = vec![usize::MAX; n];
    let mut offset = vec![0; n];
    let mut order = vec![world.start()];
    number[world.start()] = 0;
    offset[world.start()] = world.start_port();
    let mut code = Vec::new();
    let mut i = 0;
    while i < order.len() {
        let v = order[i];
        let d = world.degree(v);
        code.push(usize::MAX);
        code.push(d);
        for k in 0..d {
            let e = world.end(v, (offset[v] + k) % d);
            if number[e.vertex] == usize::MAX {
                number[e.vertex] = order.len();
                offset[e.vertex] = e.port;
                order.push(e.vertex);
            }
            let dw = world.degree(e.vertex);
            code.push(number[e.vertex]);
            code.push((e.port + dw - offset[e.vertex]) % dw);
        }
        i += 1;
    }
    code
}

/// Every connected rooted embedded multigraph with n vertices and m ≥ 1
/// edges, self-loops and parallel edges included, once each up to rooted
/// isomorphism.
pub fn rooted_multigraphs(n: usize, m: usize) -> Vec<World> {
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    let mut degrees = vec![1; n];
    // Degree sequences: compositions of 2m into n parts ≥ 1.
    fn compositions(left: usize, parts: usize, prefix: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if parts == 1 {
            if left >= 1 {
                prefix.push(left);
                out.push(prefix.clone());
                prefix.pop();
            }
            return;
        }
        for d in 1..left {
            prefix.push(d);
            compositions(left - d, parts - 1, prefix, out);
            prefix.pop();
        }
    }
    let mut seqs = Vec::new();
    compositions(2 * m, n, &mut Vec::new(), &mut seqs);
    for seq in seqs {
        degrees.clone_from(&seq);
        let ports: Vec<(usize, usize)> = (0..n)
            .flat_map(|v| (0..degrees[v]).map(move |p| (v, p)))
            .collect();
        let mut mate = vec![usize::MAX; ports.len()];
        matchings(&ports, &degrees, &mut mate, &mut seen, &mut out);
    }
    out
}

fn matchings(
    ports: &[(usize, usize)],
    degrees: &[usize],
    mate: &mut Vec<usize>,
    seen: &mut BTreeSet<Vec<usize>>,
    out: &mut Vec<World>,
) {
    let Some(x) = mate.iter().position(|&m| m == usize::MAX) else {
        let world: Vec<Vec<(usize, usize)>> = (0..degrees.len())
            .map(|v| {
                (0..degrees[v])
                    .map(|p| {
                        let i = ports.iter().position(|&q| q == (v, p)).unwrap();
                        ports[mate[i]]
                    })
                    .collect()
            })
            .collect();
        let Ok(w) = World::from_ports(world, 0, 0) else {
            return;
        };
        if !connected(&w) {
            return;
        }
        for v in 0..w.n() {
            for p in 0..w.degree(v) {
                let rooted = w.with_start(v, p).unwrap();
                if seen.insert(canonical(&rooted)) {
                    out.push(rooted);
                }
            }
        }
        return;
    };
    for y in x + 1..ports.len() {
        if mate[y] == usize::MAX {
            mate[x] = y;
            mate[y] = x;
            matchings(ports, degrees, mate, seen, out);
            mate[x] = usize::MAX;
            mate[y] = usize::MAX;
        }
    }
}

pub fn connected(w: &World) -> bool {
    let mut seen = vec![false; w.n()];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        for p in 0..w.degree(v) {
            let u = w.end(v, p).vertex;
            if !seen[u] {
                seen[u] = true;
                stack.push(u);
            }
        }
    }
    seen.iter().all(|&s| s)
}

/// How many of `worlds` end in each verdict, as [yes, no, unknown].
pub fn tally(worlds: &[World], oracle: Oracle) -> [usize; 3] {
    let mut t = [0; 3];
    for w in worlds {
        let a = decide_checked(w, oracle);
        t[match a.verdict {
            Verdict::Yes => 0,
            Verdict::No => 1,
            Verdict::Unknown => 2,
        }] += 1;
    }
    t
}

pub use crate::size::large;
