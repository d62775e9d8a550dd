//! The string's physics (MODEL.md §2–3), through `Body` directly: laying,
//! rewinding, the length limit, sensing segments, ends, knots, and the rules
//! of tie, untie, drop and pick up.

use clew::body::{Body, Step, StringLength};
use clew::event::{Event, Intent};
use clew::scenario;
use clew::world::{self, World};
use std::sync::Arc;

fn body(w: World, length: StringLength) -> Body {
    Body::new(Arc::new(w), length)
}

fn self_loop_world() -> World {
    // Junction 1: doors loop (NE), room 2, entrance 0, loop (NW).
    let s = scenario::parse(
        "Scenario(name: \"s\", world: Embedded(edges: [(0, 1), (1, 1), (1, 2)], rotation: [[0], [1, 2, 0, 1], [2]]))",
        "s",
    )
    .unwrap();
    (*s.world).clone()
}

#[test]
fn laying_follows_every_go_and_is_sensed_on_both_ends() {
    let mut b = body(world::cycle(5).unwrap(), StringLength::Unbounded);
    b.tie(None).unwrap();
    assert!(b.holding());
    assert_eq!(b.go(0, Intent::Explore), Ok(Step::Moved));
    assert_eq!(b.go(1, Intent::Explore), Ok(Step::Moved)); // door 1 = onward
    assert_eq!(b.at(), 2);
    assert_eq!(b.string().laid().len(), 2);
    // At vertex 2 (entered by door 0): one segment along door 0.
    assert_eq!(b.string_doors(), vec![(0, 1)]);
    assert_eq!(b.free_end_here(), Some(Some(0)));
    assert_eq!(b.tied_here(), None);
    assert!(b.string_here());
    assert_eq!(b.costs().explore, 2);
    // Going back the way it came with a plain go lays another segment: the
    // door now has two.
    b.go(0, Intent::Travel).unwrap();
    assert_eq!(b.at(), 1);
    assert_eq!(b.string_doors(), vec![(0, 2), (1, 1)]);
}

#[test]
fn rewinding_picks_up_the_last_segment_and_costs_one() {
    let mut b = body(world::cycle(4).unwrap(), StringLength::Unbounded);
    b.tie(None).unwrap();
    b.go(0, Intent::Explore).unwrap();
    b.go(1, Intent::Explore).unwrap();
    let before = b.costs();
    // The door back along the last segment, relative to the entry door.
    assert_eq!(b.rewind(), Ok(0));
    assert_eq!(b.at(), 1);
    assert_eq!(b.string().laid().len(), 1);
    assert_eq!(b.costs().rewind, before.rewind + 1);
    assert_eq!(b.costs().total(), before.total() + 1);
    // Arrived by the segment's own far door: the reference is that port.
    assert_eq!(b.ref_port(), 0);
    assert_eq!(b.free_end_here(), Some(Some(b.door_of(1))));
    b.rewind().unwrap();
    assert_eq!(b.at(), 0);
    assert!(b.string().laid().is_empty());
    assert_eq!(b.string_doors(), vec![]);
    // Nothing left to rewind.
    assert!(b.rewind().is_err());
    assert_eq!(b.at(), 0);
}

#[test]
fn the_length_limit_refuses_without_moving_or_cost() {
    let mut b = body(world::cycle(6).unwrap(), StringLength::Edges(2));
    b.tie(None).unwrap();
    b.go(0, Intent::Explore).unwrap();
    b.go(1, Intent::Explore).unwrap();
    let (at, reference, costs) = (b.at(), b.ref_port(), b.costs());
    assert_eq!(b.go(1, Intent::Explore), Ok(Step::Refused));
    assert_eq!((b.at(), b.ref_port(), b.costs()), (at, reference, costs));
    assert_eq!(b.string().laid().len(), 2);
    // Replaying a refusal checks the world agrees there is no string left.
    assert_eq!(b.apply(&Event::Refused { door: 1 }), Ok(()));
    // After rewinding one segment there is room again.
    b.rewind().unwrap();
    assert_eq!(b.go(1, Intent::Explore), Ok(Step::Moved));
    assert!(b.apply(&Event::Refused { door: 0 }).is_ok());
    b.rewind().unwrap();
    assert!(b.apply(&Event::Refused { door: 0 }).is_err());
    // A dropped end lays nothing, so the limit does not apply.
    b.drop_end().unwrap();
    for _ in 0..5 {
        assert_eq!(b.go(0, Intent::Travel), Ok(Step::Moved));
    }
}

#[test]
fn untied_string_is_carried_without_laying() {
    let mut b = body(world::cycle(3).unwrap(), StringLength::Edges(1));
    for _ in 0..4 {
        assert_eq!(b.go(0, Intent::Travel), Ok(Step::Moved));
    }
    assert!(b.string().laid().is_empty());
    assert!(!b.string_here());
    assert_eq!(b.costs().travel, 4);
}

#[test]
fn a_self_loop_segment_lies_along_both_its_doors() {
    let mut b = body(self_loop_world(), StringLength::Unbounded);
    b.go(0, Intent::Travel).unwrap(); // entrance -> junction, entered by port 2
    assert_eq!(b.at(), 1);
    assert_eq!(b.ref_port(), 2);
    b.tie(None).unwrap();
    // Relative door 1 is port 3, the loop's NW end; it comes back by port 0.
    b.go(1, Intent::Explore).unwrap();
    assert_eq!((b.at(), b.ref_port()), (1, 0));
    // Relative to the new reference (port 0): the loop's ports 0 and 3 are
    // doors 0 and 3, one segment each; the tied end is here too.
    assert_eq!(b.string_doors(), vec![(0, 1), (3, 1)]);
    assert_eq!(b.tied_here(), Some(None));
    assert_eq!(b.free_end_here(), Some(Some(0)));
    assert_eq!(b.segments(0), 1);
    assert_eq!(b.segments(1), 0);
    // Rewinding crosses the loop back.
    assert_eq!(b.rewind(), Ok(0));
    assert_eq!((b.at(), b.ref_port()), (1, 3));
    assert_eq!(b.string_doors(), vec![]);
}

#[test]
fn an_epsilon_string_is_tied_pointing_at_a_door_and_stays() {
    let mut b = body(
        world::lattice(2, 2, &[true; 4]).unwrap(),
        StringLength::Epsilon,
    );
    // It must point at a door.
    assert!(b.tie(None).is_err());
    assert!(b.tie(Some(5)).is_err());
    b.tie(Some(1)).unwrap();
    assert!(!b.holding());
    assert_eq!(b.tied_here(), Some(Some(1)));
    // An ε string has no free end and lays nothing.
    assert_eq!(b.free_end_here(), None);
    b.go(0, Intent::Explore).unwrap();
    assert!(b.string().laid().is_empty());
    assert_eq!(b.tied_here(), None);
    assert!(!b.string_here());
    assert!(b.untie().is_err(), "the tied end is not here");
    // Coming back by the other corridor turns the frame: the pointing door is
    // reported relative to the new entry door.
    b.go(1, Intent::Travel).unwrap(); // vertex 1 -> 3 (S)
    b.go(1, Intent::Travel).unwrap(); // 3 -> 2 (W), entered by its E port 1
    b.go(1, Intent::Travel).unwrap(); // 2 -> 0 (N: port 0 = relative door 1)
    assert_eq!(b.at(), 0);
    // Entered vertex 0 from the south, its port 1; the string points at port
    // 1 (south) too, which is relative door 0 now.
    assert_eq!(b.ref_port(), 1);
    assert_eq!(b.tied_here(), Some(Some(0)));
    b.untie().unwrap();
    assert!(b.holding());
    assert_eq!(b.tied_here(), None);
    // ε strings cannot be knotted, dropped or picked up.
    assert!(b.knot(None).is_err());
    assert!(b.drop_end().is_err());
    assert!(b.pick_up().is_err());
}

#[test]
fn a_long_string_tied_end_can_point_at_a_door() {
    let mut b = body(world::cycle(3).unwrap(), StringLength::Unbounded);
    b.tie(Some(1)).unwrap();
    assert!(b.holding());
    assert_eq!(b.tied_here(), Some(Some(1)));
    assert_eq!(
        b.free_end_here(),
        Some(None),
        "nothing laid: the free end is at the tie"
    );
    assert!(b.tie(None).is_err(), "already tied");
}

#[test]
fn drop_pick_up_and_untie_rules() {
    let mut b = body(world::cycle(4).unwrap(), StringLength::Unbounded);
    assert!(
        b.drop_end().is_err(),
        "not tied: there is no free end to drop"
    );
    assert!(b.pick_up().is_err());
    assert!(b.untie().is_err(), "not tied");
    b.tie(None).unwrap();
    b.go(0, Intent::Explore).unwrap();
    assert!(b.pick_up().is_err(), "already in hand");
    b.drop_end().unwrap();
    assert!(!b.holding());
    assert!(b.drop_end().is_err(), "dropped already");
    assert_eq!(b.free_end_here(), Some(Some(0)));
    // Walking away lays nothing; the free end stays at vertex 1.
    b.go(0, Intent::Travel).unwrap();
    assert_eq!(b.at(), 0);
    assert_eq!(b.string().laid().len(), 1);
    assert_eq!(b.free_end_here(), None);
    assert!(b.pick_up().is_err(), "the free end is not here");
    assert!(b.rewind().is_err(), "not holding the free end");
    b.go(0, Intent::Travel).unwrap();
    assert_eq!(b.at(), 1);
    b.pick_up().unwrap();
    assert!(b.holding());
    // Untie only where the tied end is, and only once the string is rewound.
    b.rewind().unwrap();
    assert_eq!(b.at(), 0);
    b.untie().unwrap();
    assert!(b.string().tied().is_none());
    // Drop, pick up and untie cost nothing.
    assert_eq!(b.costs().total(), 4);
    // Untie refused while string is still laid out.
    b.tie(None).unwrap();
    b.go(0, Intent::Explore).unwrap();
    b.go(0, Intent::Travel).unwrap();
    assert_eq!((b.at(), b.string().laid().len()), (0, 2));
    assert!(b.untie().is_err());
}

#[test]
fn knots_have_fresh_ids_and_doors_and_stay_where_tied() {
    let mut b = body(world::cycle(5).unwrap(), StringLength::Unbounded);
    assert!(
        b.knot(None).is_err(),
        "a knot is tied in the held, tied string"
    );
    b.tie(None).unwrap();
    assert_eq!(b.knot(None), Ok(0));
    b.go(0, Intent::Explore).unwrap();
    // Next to the entry door (relative door 0 = port 1 here).
    assert_eq!(b.knot(Some(0)), Ok(1));
    assert_eq!(b.knot(Some(1)), Ok(2));
    assert!(b.knot(Some(2)).is_err(), "no door 2 at degree 2");
    assert_eq!(b.knots_here(), vec![(1, Some(0)), (2, Some(1))]);
    b.go(1, Intent::Explore).unwrap();
    assert_eq!(b.knots_here(), vec![]);
    // Coming back from the other side turns the doors of the knots.
    b.go(0, Intent::Travel).unwrap();
    assert_eq!(b.at(), 1);
    // Entered vertex 1 by port 0 now: port 1 is door 1, port 0 is door 0.
    assert_eq!(b.knots_here(), vec![(1, Some(1)), (2, Some(0))]);
    assert_eq!(b.string().knots().len(), 3);

    // Replaying a knot checks its id.
    assert!(b.apply(&Event::Knot { id: 9, door: None }).is_err());
    assert!(b.apply(&Event::Knot { id: 4, door: None }).is_ok());
    // A dropped end cannot be knotted.
    b.drop_end().unwrap();
    assert!(b.knot(None).is_err());
    // Only an unbounded string takes knots.
    let mut short = body(world::cycle(3).unwrap(), StringLength::Edges(3));
    short.tie(None).unwrap();
    assert!(short.knot(None).is_err());
}

#[test]
fn doors_that_do_not_exist_are_refused_and_sense_nothing() {
    let mut b = body(world::cycle(3).unwrap(), StringLength::Unbounded);
    assert!(b.go(2, Intent::Explore).is_err());
    assert_eq!(b.costs().total(), 0);
    b.tie(None).unwrap();
    b.go(0, Intent::Explore).unwrap();
    // Door 2 does not exist at degree 2: no string can lie along it.
    assert_eq!(b.segments(2), 0);
    assert_eq!(b.segments(0), 1);
    // The one-room world: degree 0, every sense is empty, nothing panics.
    let mut one = body(
        world::cycle(1).unwrap().with_start(0, 0).unwrap(),
        StringLength::Unbounded,
    );
    let _ = one.string_doors();
    let w = World::from_ports(vec![vec![]], 0, 0).unwrap();
    let mut lone = body(w, StringLength::Unbounded);
    assert_eq!(lone.degree(), 0);
    assert_eq!(lone.segments(0), 0);
    assert_eq!(lone.string_doors(), vec![]);
    assert!(lone.go(0, Intent::Explore).is_err());
    lone.tie(None).unwrap();
    assert_eq!(lone.knot(None), Ok(0));
    assert_eq!(lone.knots_here(), vec![(0, None)]);
    assert!(lone.knot(Some(0)).is_err());
    assert!(lone.tie(None).is_err());
    lone.untie().unwrap();
    assert!(one.go(0, Intent::Travel).is_ok());
}

#[test]
fn replay_applies_physical_events_and_refuses_contradictions() {
    let mut b = body(world::cycle(4).unwrap(), StringLength::Unbounded);
    for e in [
        Event::Tie { door: None },
        Event::Go {
            door: 0,
            intent: Intent::Explore,
        },
        Event::Knot {
            id: 0,
            door: Some(0),
        },
        Event::Rewind { door: 0 },
        Event::Untie,
    ] {
        b.apply(&e).unwrap_or_else(|m| panic!("{e:?}: {m}"));
    }
    assert_eq!(b.at(), 0);
    assert!(
        b.apply(&Event::Go {
            door: 7,
            intent: Intent::Travel
        })
        .is_err()
    );
    b.apply(&Event::Tie { door: None }).unwrap();
    b.apply(&Event::Go {
        door: 0,
        intent: Intent::Explore,
    })
    .unwrap();
    // The last segment lies along door 0, not 1.
    assert!(b.apply(&Event::Rewind { door: 1 }).is_err());
}

#[test]
fn a_knot_left_behind_is_still_string_here() {
    let mut b = body(world::cycle(3).unwrap(), StringLength::Unbounded);
    b.tie(None).unwrap();
    b.go(0, Intent::Explore).unwrap();
    b.knot(None).unwrap();
    b.rewind().unwrap();
    b.untie().unwrap();
    b.go(0, Intent::Travel).unwrap();
    assert_eq!(b.at(), 1);
    assert_eq!(b.string_doors(), vec![]);
    assert_eq!(b.knots_here(), vec![(0, None)]);
    assert!(b.string_here());
    b.go(0, Intent::Travel).unwrap();
    assert!(!b.string_here());
}
