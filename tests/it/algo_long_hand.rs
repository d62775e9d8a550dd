//! Hand-worked small cases, counted crossing by crossing.
//!
//! Notation: world vertex `wN`, map vertex `vN`; a crossing letter is E
//! explore, T travel, V validate, R retrace, W rewind.
//!
//! The 4-cycle is `world::cycle(4)`: port 0 of wi leads to w(i+1) (arriving
//! by its port 1), port 1 back to w(i-1); start w0, reference port 0.
//!
//! The triangle with a tail starts at the tail's end w0 (reference port 0):
//!   w0: [p0 -> w1]
//!   w1: [p0 -> w0, p1 -> w2, p2 -> w3]
//!   w2: [p0 -> w1, p1 -> w3]
//!   w3: [p0 -> w2, p1 -> w1]
//! so w1 w2 w3 is the triangle and w0 w1 the tail.

use crate::common;

use clew::event::{Event, Half, Intent};
use clew::world::{self, World};
use common::*;

fn four_cycle() -> World {
    world::cycle(4).unwrap()
}

fn triangle_with_tail() -> World {
    World::from_ports(
        vec![
            vec![(1, 0)],
            vec![(0, 0), (2, 0), (3, 1)],
            vec![(1, 1), (3, 0)],
            vec![(2, 1), (1, 2)],
        ],
        0,
        0,
    )
    .unwrap()
}

/// The run's crossings as letters, and its loop augmentations.
fn trace(world: &World, name: &str, length: Option<u32>) -> (String, Vec<(Half, Half)>) {
    let choice = choice(name, length);
    let (out, events) = record(world, &choice);
    assert_correct(world, &choice, &out);
    let letters = events
        .iter()
        .filter_map(|e| {
            Some(match e.intent()? {
                Intent::Explore => 'E',
                Intent::Travel => 'T',
                Intent::Validate => 'V',
                Intent::Retrace => 'R',
                Intent::Rewind => 'W',
            })
        })
        .collect::<String>();
    assert_eq!(letters.len() as u64, out.costs.total());
    let loops = events
        .iter()
        .filter_map(|e| match e {
            Event::Loop { e, other } => Some((*e, *other)),
            _ => None,
        })
        .collect();
    assert_eq!(events.last(), Some(&Event::Done));
    (letters, loops)
}

fn h(v: usize, door: usize) -> Half {
    Half::new(v, door)
}

// 4-cycle, knots-door, knots-greedy (the same walk here):
//   E w0 -p0-> w1: no knot, new v1      E w1 -p0-> w2: new v2
//   E w2 -p0-> w3: new v3               E w3 -p0-> w0: knot 0 next to p0, entered
//   by p1, so the knot is at relative door 1: entry = map door -1 = 1 of v0.
//   Loop (v3,1)~(v0,1); U is empty, so knots-door does not cross back.  4 = m.
#[test]
fn four_cycle_knots_door_and_greedy() {
    for name in ["knots-door", "knots-greedy"] {
        let (letters, loops) = trace(&four_cycle(), name, None);
        assert_eq!(letters, "EEEE", "{name}");
        assert_eq!(loops, vec![(h(3, 1), h(0, 1))], "{name}");
    }
}

// 4-cycle, knots-vertex: the same four explorations; at w0 (knot 0 = v0,
// entered by p1) the first stringed door clockwise of the entry is relative
// door 1 = p0:
//   V w0 -p0-> w1: knot 1, so z = v1, and the robot stays at w1
//   the only door r of v0 in U is 1, and map door (1 + 1) mod 2 = 0 leads to
//   v1: Loop (v3,1)~(v0,1).  4 + 1 = 5 (the reference's hand count too).
#[test]
fn four_cycle_knots_vertex() {
    let (letters, loops) = trace(&four_cycle(), "knots-vertex", None);
    assert_eq!(letters, "EEEEV");
    assert_eq!(loops, vec![(h(3, 1), h(0, 1))]);
}

// 4-cycle, circumference (and bounded with l >= 4):
//   E w0->w1 new v1, E w1->w2 new v2, E w2->w3 new v3 (stack v0 v1 v2 v3)
//   E w3->w0: the tied end is here. Drop, Visit v3, V back to w3 (no free
//   end), Visit v2, V w3->w2, Visit v1, V w2->w1, Visit v0, V w1->w0: the
//   free end, in by p1 = map door 1. Loop (v3,1)~(v0,1); U empty.  4 + 4 = 8.
#[test]
fn four_cycle_circumference() {
    for (name, length) in [
        ("circumference", None),
        ("bounded", Some(4)),
        ("bounded", Some(9)),
    ] {
        let (letters, loops) = trace(&four_cycle(), name, length);
        assert_eq!(letters, "EEEEVVVV", "{name} {length:?}");
        assert_eq!(loops, vec![(h(3, 1), h(0, 1))]);
    }
}

// 4-cycle, bounded --length 1:
//   E w0->w1 new v1 (no candidate off the string)
//   W w1->w0 (at length 1; v1 keeps door 1 in U, off the string)
//   E w0 -p1-> w3: no string; candidate v1 off the string: Drop,
//     V back to w0, Visit v1, V w0->w1 (no free end),
//     R w1->w0, R w0->w3, pick up: new v2 = w3
//   W w3->w0 (at length 1)
//   v0 saturated, stack only the tie: untie, T to the nearest candidate
//     (v1 and v2 at 1, v1 is lower) w0->w1, tie
//   E w1->w2: no string; candidate v2: Drop, V back to w1, Visit v2,
//     V w1->w0, V w0->w3 (no free end), R R back to w1, R w1->w2, pick up:
//     new v3 = w2
//   W w2->w1
//   v1 saturated: untie, T to v3 (1 away; v2 is 2 away) w1->w2, tie
//   E w2->w3: no string; candidate v2: Drop, V back to w2, Visit v2,
//     V V V w2->w1->w0->w3: the free end, in by p1 = map door 1 of v2.
//     Loop (v3,1)~(v2,1); U empty.
//   E4 T2 V9 R5 W3 = 23.
#[test]
fn four_cycle_bounded_1() {
    let (letters, loops) = trace(&four_cycle(), "bounded", Some(1));
    assert_eq!(letters, "EWEVVRRWTEVVVRRRWTEVVVV");
    assert_eq!(loops, vec![(h(3, 1), h(2, 1))]);
}

// 4-cycle, bounded --length 2:
//   E w0->w1 new v1, E w1->w2 new v2, W w2->w1 (length 2; v2 off the string
//   with door 1 in U), W w1->w0 (v1 saturated)
//   E w0 -p1-> w3: no string; candidate v2: Drop, V back, Visit v2,
//     V V w0->w1->w2 (no free end), R R back to w0, R w0->w3: new v3
//   E w3->w2: no string; candidate v2: Drop, V back to w3, Visit v2,
//     V V V w3->w0->w1->w2: the free end, in by p0 = map door 1 of v2.
//     Loop (v3,1)~(v2,1).
//   E4 V7 R3 W2 = 16.
#[test]
fn four_cycle_bounded_2() {
    let (letters, loops) = trace(&four_cycle(), "bounded", Some(2));
    assert_eq!(letters, "EEWWEVVVRRREVVVV");
    assert_eq!(loops, vec![(h(3, 1), h(2, 1))]);
}

// 4-cycle, bounded --length 3:
//   E E E to w3 (v3, 3 segments), W w3->w2 (length 3; v3 off the string),
//   W W back to w0 (v2, v1 saturated)
//   E w0 -p1-> w3: no string; candidate v3: Drop, V back, Visit v3,
//     V V V w0->w1->w2->w3: the free end, in by p0 = map door 1 of v3.
//     Loop (v0,1)~(v3,1).
//   E4 V4 W3 = 11.
#[test]
fn four_cycle_bounded_3() {
    let (letters, loops) = trace(&four_cycle(), "bounded", Some(3));
    assert_eq!(letters, "EEEWWWEVVVV");
    assert_eq!(loops, vec![(h(0, 1), h(3, 1))]);
}

// Triangle with a tail, knots-door and knots-greedy:
//   E w0->w1 new v1 (doors: 0 = p0, 1 = p1, 2 = p2)
//   E w1 -p1-> w2 new v2, E w2 -p1-> w3 new v3
//   E w3 -p1-> w1, entered by p2: knot 1 lies next to p0, relative door 1,
//   so the entry is map door -1 = 2 of v1. Loop (v3,1)~(v1,2).  4 = m.
#[test]
fn triangle_with_tail_knots_door_and_greedy() {
    for name in ["knots-door", "knots-greedy"] {
        let (letters, loops) = trace(&triangle_with_tail(), name, None);
        assert_eq!(letters, "EEEE", "{name}");
        assert_eq!(loops, vec![(h(3, 1), h(1, 2))], "{name}");
    }
}

// Triangle with a tail, knots-vertex: the same four explorations; at w1
// (knot 1 = v1, entered by p2) the first stringed door clockwise is relative
// door 1 = p0, the tail:
//   V w1->w0: knot 0, z = v0, and the robot stays at w0
//   v1's only door in U is 2, and (2 + 1) mod 3 = 0 leads to v0.
//   Loop (v3,1)~(v1,2).  4 + 1 = 5 (the reference's hand count too).
#[test]
fn triangle_with_tail_knots_vertex() {
    let (letters, loops) = trace(&triangle_with_tail(), "knots-vertex", None);
    assert_eq!(letters, "EEEEV");
    assert_eq!(loops, vec![(h(3, 1), h(1, 2))]);
}

// Triangle with a tail, circumference (and bounded with l >= 4):
//   E w0->w1, E w1->w2, E w2->w3: new v1 v2 v3
//   E w3 -p1-> w1: string on p0 and p1 here. Drop, Visit v3, V back to w3,
//   Visit v2, V w3->w2, Visit v1, V w2->w1: the free end, in by p2 = map
//   door 2. Loop (v3,1)~(v1,2).  4 + 3 = 7.
#[test]
fn triangle_with_tail_circumference() {
    for (name, length) in [("circumference", None), ("bounded", Some(4))] {
        let (letters, loops) = trace(&triangle_with_tail(), name, length);
        assert_eq!(letters, "EEEEVVV", "{name} {length:?}");
        assert_eq!(loops, vec![(h(3, 1), h(1, 2))]);
    }
}

// Triangle with a tail, bounded --length 1:
//   E w0->w1 new v1, W w1->w0 (length 1)
//   v0 saturated, stack only the tie: untie, T w0->w1, tie at v1
//   E w1->w2: no string, no candidate off the string (v1 is the tie): new v2
//   W w2->w1 (v2 keeps door 1 in U)
//   E w1 -p2-> w3: no string; candidate v2: Drop, V back, Visit v2,
//     V w1->w2 (no free end), R w2->w1, R w1->w3, pick up: new v3
//   W w3->w1
//   v1 saturated: untie, T to v2 (v2 and v3 both 1 away) w1->w2, tie
//   E w2->w3: no string; candidate v3: Drop, V back, Visit v3,
//     V V w2->w1->w3: the free end, in by p0 = map door 1 of v3.
//     Loop (v2,1)~(v3,1).
//   E4 T2 V5 R2 W3 = 16.
#[test]
fn triangle_with_tail_bounded_1() {
    let (letters, loops) = trace(&triangle_with_tail(), "bounded", Some(1));
    assert_eq!(letters, "EWTEWEVVRRWTEVVV");
    assert_eq!(loops, vec![(h(2, 1), h(3, 1))]);
}

// Triangle with a tail, bounded --length 2:
//   E w0->w1 new v1, E w1->w2 new v2, W w2->w1 (length 2)
//   E w1 -p2-> w3: no string; candidate v2: Drop, V back, Visit v2, V w1->w2,
//     R w2->w1, R w1->w3, pick up: new v3
//   W w3->w1 (length 2), W w1->w0 (v1 saturated)
//   v0 saturated: untie, T T w0->w1->w2 (v2, v3 both 2 away; v2 lower), tie
//   E w2->w3: candidate v3: Drop, V back, Visit v3, V V w2->w1->w3: the free
//     end. Loop (v2,1)~(v3,1).
//   E4 T2 V5 R2 W3 = 16.
#[test]
fn triangle_with_tail_bounded_2() {
    let (letters, loops) = trace(&triangle_with_tail(), "bounded", Some(2));
    assert_eq!(letters, "EEWEVVRRWWTTEVVV");
    assert_eq!(loops, vec![(h(2, 1), h(3, 1))]);
}

// Triangle with a tail, bounded --length 3:
//   E E E to w3 (new v1 v2 v3), W w3->w2 (length 3; v3 keeps door 1 in U),
//   W w2->w1 (v2 saturated)
//   E w1 -p2-> w3: no string; candidate v3: Drop, V back, Visit v3,
//     V V w1->w2->w3: the free end, in by p1 = map door 1 of v3.
//     Loop (v1,2)~(v3,1).
//   E4 V3 W2 = 9.
#[test]
fn triangle_with_tail_bounded_3() {
    let (letters, loops) = trace(&triangle_with_tail(), "bounded", Some(3));
    assert_eq!(letters, "EEEWWEVVV");
    assert_eq!(loops, vec![(h(1, 2), h(3, 1))]);
}

/// The narration of the search back along the string, in order.
#[test]
fn circumference_narrates_its_search() {
    let (_, events) = record(&four_cycle(), &choice("circumference", None));
    let tail: Vec<&Event> = events
        .iter()
        .skip_while(|e| !matches!(e, Event::Drop))
        .collect();
    let visits: Vec<u32> = tail
        .iter()
        .filter_map(|e| match e {
            Event::Visit { v } => Some(*v),
            _ => None,
        })
        .collect();
    assert_eq!(visits, vec![3, 2, 1, 0]);
    assert!(matches!(tail[1], Event::Visit { v: 3 }));
    assert!(matches!(tail[tail.len() - 2], Event::Loop { .. }));
}

fn go(door: u32, intent: Intent) -> Event {
    Event::Go { door, intent }
}

fn explore(v: usize, door: usize) -> Event {
    Event::Explore { e: h(v, door) }
}

/// The whole stream of the triangle with a tail under bounded --length 1
/// (the trace counted above), with every zero-cost event: the re-ties are an
/// Untie, the carried crossings and a Tie; the tour drops the free end,
/// crosses e back, visits, retraces and picks the end up again.
#[test]
fn triangle_with_tail_bounded_1_events() {
    use Intent::*;
    let (_, events) = record(&triangle_with_tail(), &choice("bounded", Some(1)));
    let tie = Event::Tie { door: None };
    let rewind = Event::Rewind { door: 0 };
    let non_loop = |degree| Event::NonLoop { degree };
    let want = vec![
        tie.clone(),
        explore(0, 0),
        go(0, Explore),
        non_loop(3),
        rewind.clone(),
        // v0 is saturated and is the tie: re-tie at v1.
        Event::Untie,
        go(0, Travel),
        tie.clone(),
        explore(1, 1),
        go(1, Explore),
        non_loop(2),
        rewind.clone(),
        // The robot came back into v1 by its door 1, so map door 2 is relative 1.
        explore(1, 2),
        go(1, Explore),
        Event::Drop,
        go(0, Validate),
        Event::Visit { v: 2 },
        go(2, Validate),
        go(0, Retrace),
        go(1, Retrace),
        Event::PickUp,
        non_loop(2),
        rewind,
        Event::Untie,
        go(2, Travel),
        tie,
        explore(2, 1),
        go(1, Explore),
        Event::Drop,
        go(0, Validate),
        Event::Visit { v: 3 },
        go(1, Validate),
        go(1, Validate),
        Event::Loop {
            e: h(2, 1),
            other: h(3, 1),
        },
        Event::Done,
    ];
    assert_eq!(events, want);
}

/// The whole stream of the triangle with a tail under knots-vertex.
#[test]
fn triangle_with_tail_knots_vertex_events() {
    use Intent::*;
    let (_, events) = record(&triangle_with_tail(), &choice("knots-vertex", None));
    let knot = |id| Event::Knot { id, door: None };
    let non_loop = |degree| Event::NonLoop { degree };
    let want = vec![
        Event::Tie { door: None },
        knot(0),
        explore(0, 0),
        go(0, Explore),
        knot(1),
        non_loop(3),
        explore(1, 1),
        go(1, Explore),
        knot(2),
        non_loop(2),
        explore(2, 1),
        go(1, Explore),
        knot(3),
        non_loop(2),
        explore(3, 1),
        go(1, Explore),
        Event::Recognise { v: 1 },
        go(1, Validate),
        Event::Loop {
            e: h(3, 1),
            other: h(1, 2),
        },
        Event::Done,
    ];
    assert_eq!(events, want);
}

/// One room, no corridor: nothing to explore, nothing crossed, and the map
/// is the world. (knots-door once tried to knot next to a door v0 lacks.)
#[test]
fn a_single_vertex() {
    let world = World::from_ports(vec![vec![]], 0, 0).unwrap();
    for (name, length) in [
        ("knots-vertex", None),
        ("knots-door", None),
        ("knots-greedy", None),
        ("circumference", None),
        ("bounded", Some(1)),
    ] {
        let (letters, loops) = trace(&world, name, length);
        assert_eq!(letters, "", "{name}");
        assert!(loops.is_empty());
    }
}

// One room with a self-loop, ports 0 and 1, start reference port 0:
//   knots-door: E p0 -> back in by p1; knot 0 lies next to p0, relative 1:
//     entry = map door -1 = 1. Loop (v0,0)~(v0,1); U empty.        1
//   knots-vertex: E, then the first stringed door clockwise of p1 is p0,
//     e's own other end: V p0 -> in by p1, knot 0 so z = v0, stay;
//     r = 1 fits as (1 + 1) mod 2 = 0 is e's own door a.           2
//   circumference / bounded 1: E, the tied end is here: Drop, V back
//     along the loop, the free end is here, in by p1. Loop; U empty. 2
#[test]
fn a_self_loop() {
    let world = World::from_ports(vec![vec![(0, 1), (0, 0)]], 0, 0).unwrap();
    for (name, length, want) in [
        ("knots-door", None, "E"),
        ("knots-greedy", None, "E"),
        ("knots-vertex", None, "EV"),
        ("circumference", None, "EV"),
        ("bounded", Some(1), "EV"),
    ] {
        let (letters, loops) = trace(&world, name, length);
        assert_eq!(letters, want, "{name}");
        assert_eq!(loops, vec![(h(0, 0), h(0, 1))], "{name}");
    }
}
