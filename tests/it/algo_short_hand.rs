//! `fixed-epsilon` and `movable-epsilon` on worlds small enough to count by
//! hand, crossing by crossing, against the exact event stream.

use clew::algo::Choice;
use clew::event::{Case, Costs, Event, Half, Intent};
use clew::run::{Outcome, run};
use clew::world::{self, World};
use std::sync::Arc;

fn record(world: &World, algo: &str) -> (Outcome, Vec<Event>) {
    let mut events = Vec::new();
    let out = run(
        &Arc::new(world.clone()),
        &Choice::new(algo, None).unwrap(),
        None,
        &mut events,
    );
    assert!(out.correct(), "{algo}: {:?} {:?}", out.halt, out.check);
    (out, events)
}

fn h(v: usize, door: usize) -> Half {
    Half::new(v, door)
}
fn go(door: u32, intent: Intent) -> Event {
    Event::Go { door, intent }
}
fn test(k: u32, of: u32, hyp: Half, path: &[u32]) -> Event {
    Event::Test {
        k,
        of,
        h: hyp,
        path: path.to_vec(),
    }
}
fn reject(after: u32) -> Event {
    Event::Reject {
        case: Case::WrongEnd,
        after,
    }
}
fn costs(explore: u64, travel: u64, validate: u64, retrace: u64) -> Costs {
    Costs {
        explore,
        travel,
        validate,
        retrace,
        rewind: 0,
    }
}

use Intent::{Explore, Retrace, Validate};

/// The triangle with a tail: world vertex 0 is the tail's end (the start),
/// 1 the vertex joining the tail to the triangle 1-2-3.
///   ports: 0: [0→1:0]   1: [0→0:0, 1→2:0, 2→3:1]
///          2: [0→1:1, 1→3:0]   3: [0→2:1, 1→1:2]
fn triangle_with_tail() -> World {
    world::from_rotation(
        4,
        &[(0, 1), (1, 2), (2, 3), (3, 1)],
        &[vec![0], vec![0, 1, 3], vec![1, 2], vec![2, 3]],
        0,
        0,
    )
    .unwrap()
}

/// fixed-epsilon on the triangle with a tail, 9 crossings:
/// 1. e = (M0, 0) explored to world 1; U holds nothing else, so v_u is new at
///    once: M1 (degree 3, door i = port i).                         explore 1
/// 2. e = (M1, 1) explored to world 2. One hypothesis, (M1, 2): its test path
///    is M1 door 0 to v0, written from door 2: (0 - 2) mod 3 = 1, then the
///    arrival door 0 at v0. The robot crosses door 1 of world 2 to world 3
///    (validate 1), finds no string: case 2 after 1 step, retraces by door 0
///    (retrace 1). M2 = world 2, the robot turned by 1 there.      3 crossings
/// 3. e = (M2, 1): relative door (1 - 1) = 0, to world 3. The same test path
///    [1, 0] takes it to world 1 (validate 1): no string, reject, retrace 1.
///    M3 = world 3.                                                  3 crossings
/// 4. e = (M3, 1) to world 1 (explore 1). Test [1, 0]: door 1 of world 1 is
///    port 0, to world 0 (validate 1), entered by port 0; the string points at
///    relative door 0, so the entry is door 0 counted from the string: the
///    expected arrival door. Confirm: (M3, 1) ~ (M1, 2). U is empty. 2 crossings
#[test]
fn fixed_epsilon_triangle_with_tail() {
    let (out, events) = record(&triangle_with_tail(), "fixed-epsilon");
    let hyp = h(1, 2);
    assert_eq!(
        events,
        vec![
            Event::Tie { door: Some(0) },
            Event::Explore { e: h(0, 0) },
            go(0, Explore),
            Event::NonLoop { degree: 3 },
            Event::Explore { e: h(1, 1) },
            go(1, Explore),
            test(1, 1, hyp, &[1, 0]),
            go(1, Validate),
            reject(1),
            go(0, Retrace),
            Event::NonLoop { degree: 2 },
            Event::Explore { e: h(2, 1) },
            go(0, Explore),
            test(1, 1, hyp, &[1, 0]),
            go(1, Validate),
            reject(1),
            go(0, Retrace),
            Event::NonLoop { degree: 2 },
            Event::Explore { e: h(3, 1) },
            go(0, Explore),
            test(1, 1, hyp, &[1, 0]),
            go(1, Validate),
            Event::Confirm,
            Event::Loop {
                e: h(3, 1),
                other: hyp,
            },
            Event::Done,
        ]
    );
    assert_eq!(out.costs, costs(4, 0, 3, 2));
    assert_eq!(out.hypotheses, 3);
}

/// movable-epsilon on the triangle with a tail, 13 crossings:
/// 1. e = (M0, 0) to world 1: no candidate, M1 is new, nothing tied. explore 1
/// 2. e = (M1, 1) to world 2. Candidate M1 (door 2 open): tie at world 2
///    pointing back, cross e back to M1 (validate 1); no string at M1. Back
///    along e (retrace 1), untie: M2 = world 2.                     3 crossings
/// 3. e = (M2, 1) to world 3. Candidate M1: tie, back to M2 (validate 1), on to
///    M1 (validate 1), no string. Return to M2 (retrace 1) and cross e again
///    (retrace 1), untie: M3 = world 3.                              5 crossings
/// 4. e = (M3, 1) to world 1. Tie pointing at port 2, back to M3 (validate 1),
///    to M1 by M2 (validate 2), entered by port 1: the string points at
///    relative door 1, map door 1 + 1 = 2. (M3, 1) ~ (M1, 2).         4 crossings
#[test]
fn movable_epsilon_triangle_with_tail() {
    let (out, events) = record(&triangle_with_tail(), "movable-epsilon");
    let place = h(1, 0);
    assert_eq!(
        events,
        vec![
            Event::Explore { e: h(0, 0) },
            go(0, Explore),
            Event::NonLoop { degree: 3 },
            Event::Explore { e: h(1, 1) },
            go(1, Explore),
            Event::Tie { door: Some(0) },
            go(0, Validate),
            test(1, 1, place, &[]),
            Event::Visit { v: 1 },
            reject(0),
            go(0, Retrace),
            Event::Untie,
            Event::NonLoop { degree: 2 },
            Event::Explore { e: h(2, 1) },
            go(1, Explore),
            Event::Tie { door: Some(0) },
            go(0, Validate),
            test(1, 1, place, &[1]),
            Event::Visit { v: 1 },
            go(1, Validate),
            reject(1),
            go(0, Retrace),
            go(1, Retrace),
            Event::Untie,
            Event::NonLoop { degree: 2 },
            Event::Explore { e: h(3, 1) },
            go(1, Explore),
            Event::Tie { door: Some(0) },
            go(0, Validate),
            test(1, 1, place, &[1, 1]),
            Event::Visit { v: 1 },
            go(1, Validate),
            go(1, Validate),
            Event::Confirm,
            Event::Loop {
                e: h(3, 1),
                other: h(1, 2),
            },
            Event::Untie,
            Event::Done,
        ]
    );
    assert_eq!(out.costs, costs(4, 0, 6, 3));
    assert_eq!(out.hypotheses, 3);
}

/// fixed-epsilon on the 4-cycle, 4 crossings: the only other half-edge of U is
/// always (M0, 1), whose test path has no crossing: `[1]`, "v_u is v0 entered
/// by door 1". At worlds 1, 2, 3 there is no string (case 2 after 0 steps, no
/// retrace) and v_u is new; at world 0 the string points at relative door 1,
/// so the entry is door 1 counted from the string: confirmed.
#[test]
fn fixed_epsilon_four_cycle() {
    let (out, events) = record(&world::cycle(4).unwrap(), "fixed-epsilon");
    let mut want = vec![Event::Tie { door: Some(0) }];
    for (step, door) in [(0, 0), (1, 1), (2, 1), (3, 1)] {
        want.push(Event::Explore { e: h(step, door) });
        want.push(go(door as u32, Explore));
        want.push(test(1, 1, h(0, 1), &[1]));
        if step < 3 {
            want.push(reject(0));
            want.push(Event::NonLoop { degree: 2 });
        }
    }
    want.extend([
        Event::Confirm,
        Event::Loop {
            e: h(3, 1),
            other: h(0, 1),
        },
        Event::Done,
    ]);
    assert_eq!(events, want);
    assert_eq!(out.costs, costs(4, 0, 0, 0));
}

/// movable-epsilon on the 4-cycle, 20 crossings. World vertex i's port 0
/// leads to i + 1 (arriving by port 1), so every new vertex has door 0 back
/// and door 1 onward. The only candidate is always M0 (its door 1 is open).
/// 1. (M0, 0) to world 1; tie, back to M0 (validate 1): no string. The robot
///    is at v_k already; across e again (retrace 1), untie: M1.     3 crossings
/// 2. (M1, 1) to world 2; tie, back to M1 (validate 1), on to M0 by relative
///    door 1 (validate 1): no string. Back to M1 (retrace 1), across e
///    (retrace 1), untie: M2.                                        5 crossings
/// 3. (M2, 1) to world 3; back to M2 and on to M0 (validate 3), back to M2
///    (retrace 2), across e (retrace 1): M3.                         7 crossings
/// 4. (M3, 1) to world 0, tied pointing at its port 1; back to M3 and on to M0
///    (validate 4), entered by port 0: the string points at relative door 1,
///    map door 1. (M3, 1) ~ (M0, 1).                                 5 crossings
///
/// In all: explore 4, validate 1 + 2 + 3 + 4 = 10, retrace 1 + 2 + 3 = 6.
#[test]
fn movable_epsilon_four_cycle() {
    let (out, events) = record(&world::cycle(4).unwrap(), "movable-epsilon");
    let place = h(0, 0);
    let tie = Event::Tie { door: Some(0) };
    let visit = Event::Visit { v: 0 };
    assert_eq!(
        events,
        vec![
            Event::Explore { e: h(0, 0) },
            go(0, Explore),
            tie.clone(),
            go(0, Validate),
            test(1, 1, place, &[]),
            visit.clone(),
            reject(0),
            go(0, Retrace),
            Event::Untie,
            Event::NonLoop { degree: 2 },
            Event::Explore { e: h(1, 1) },
            go(1, Explore),
            tie.clone(),
            go(0, Validate),
            test(1, 1, place, &[1]),
            visit.clone(),
            go(1, Validate),
            reject(1),
            go(0, Retrace),
            go(1, Retrace),
            Event::Untie,
            Event::NonLoop { degree: 2 },
            Event::Explore { e: h(2, 1) },
            go(1, Explore),
            tie.clone(),
            go(0, Validate),
            test(1, 1, place, &[1, 1]),
            visit.clone(),
            go(1, Validate),
            go(1, Validate),
            reject(2),
            go(0, Retrace),
            go(1, Retrace),
            go(1, Retrace),
            Event::Untie,
            Event::NonLoop { degree: 2 },
            Event::Explore { e: h(3, 1) },
            go(1, Explore),
            tie,
            go(0, Validate),
            test(1, 1, place, &[1, 1, 1]),
            visit,
            go(1, Validate),
            go(1, Validate),
            go(1, Validate),
            Event::Confirm,
            Event::Loop {
                e: h(3, 1),
                other: h(0, 1),
            },
            Event::Untie,
            Event::Done,
        ]
    );
    assert_eq!(out.costs, costs(4, 0, 10, 6));
}

/// The bounds' ordering on lattices: O(m²n) costs more than O(mn).
#[test]
fn fixed_costs_more_than_movable_on_lattices() {
    for k in [4, 6] {
        let w = world::lattice(k, k, &vec![true; k * k]).unwrap();
        let fixed = record(&w, "fixed-epsilon").0.costs.total();
        let movable = record(&w, "movable-epsilon").0.costs.total();
        assert!(fixed > movable, "{k}x{k}: fixed {fixed}, movable {movable}");
    }
}

/// One vertex, no edge: nothing to explore, no crossing, nothing tied.
#[test]
fn a_single_vertex_costs_nothing() {
    let w = World::from_ports(vec![vec![]], 0, 0).unwrap();
    for algo in ["fixed-epsilon", "movable-epsilon"] {
        let (out, events) = record(&w, algo);
        assert_eq!(out.costs.total(), 0);
        assert_eq!(events, [Event::Done]);
    }
}

/// On a lattice every way a fixed-epsilon test can end occurs, including a
/// confirmation whose arrival at v0 is not by the string's own door, and the
/// map still comes out right (`record` checks it).
#[test]
fn fixed_epsilon_meets_every_case() {
    let w = world::lattice(5, 5, &[true; 25]).unwrap();
    let (_, events) = record(&w, "fixed-epsilon");
    let count = |f: &dyn Fn(&Event) -> bool| events.iter().filter(|e| f(e)).count();
    for case in [Case::StringEarly, Case::WrongEnd, Case::NoDoor] {
        let n = count(&|e| matches!(e, Event::Reject { case: c, .. } if *c == case));
        assert!(n > 0, "no {case:?} reject");
    }
    // A confirmed test path of at least one crossing ending at a door other
    // than the string's (arrival door != 0).
    let mut arrivals = Vec::new();
    let mut path = &Vec::new();
    for e in &events {
        match e {
            Event::Test { path: p, .. } => path = p,
            Event::Confirm if path.len() > 1 => arrivals.push(path[path.len() - 1]),
            _ => {}
        }
    }
    assert!(arrivals.iter().any(|&a| a != 0), "{arrivals:?}");
}
