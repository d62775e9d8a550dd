use clew::algo::Choice;
use clew::body::NullSink;
use clew::run::run;
use clew::world;
use std::sync::Arc;

#[test]
fn knots_door_maps_cycles_and_lattices() {
    for w in [
        world::cycle(1).unwrap(),
        world::cycle(2).unwrap(),
        world::cycle(5).unwrap(),
        world::lattice(4, 4, &[true; 16]).unwrap(),
    ] {
        let w = Arc::new(w);
        let choice = Choice::new("knots-door", None).unwrap();
        let out = run(&w, &choice, None, &mut NullSink);
        assert!(out.correct(), "{:?} {:?}", out.halt, out.check);
        assert!(out.costs.total() <= 2 * w.m() as u64);
    }
}
