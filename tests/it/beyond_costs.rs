//! The improved twins against the paper's algorithms (issue 7 §1): each map
//! correct, `fixed-epsilon+` never dearer than `fixed-epsilon`, and each
//! twin cheaper in total on the Figure 4 and Figure 5 worlds.
//! `cargo test --test beyond_costs -- --nocapture` prints the tables.

use crate::algo_short_support;

use algo_short_support::world;
use clew::algo::Choice;
use clew::body::NullSink;
use clew::iso::isomorphic;
use clew::run::run;
use clew::scenario::Holes;
use clew::world::{self, World};
use proptest::prelude::*;
use std::sync::Arc;

fn cost(w: &Arc<World>, name: &str, length: Option<u32>) -> u64 {
    let choice = Choice::new(name, length).unwrap();
    let out = run(w, &choice, Some(50_000_000), &mut NullSink);
    assert!(
        out.correct(),
        "{}: {:?} {:?}",
        choice.label(),
        out.halt,
        out.check
    );
    assert_eq!(isomorphic(out.map.as_ref().unwrap(), w.as_ref()), Ok(()));
    out.costs.total()
}

fn full(k: usize) -> Arc<World> {
    Arc::new(world::lattice(k, k, &vec![true; k * k]).unwrap())
}

fn holed(k: usize, seed: u64) -> Arc<World> {
    let holes = Holes::draw(k, k, 0.2, seed).unwrap();
    Arc::new(world::lattice(k, k, holes.present()).unwrap())
}

const TWINS: [(&str, &str); 4] = [
    ("fixed-epsilon", "fixed-epsilon+"),
    ("movable-epsilon", "movable-epsilon+"),
    ("circumference", "circumference+"),
    ("movable-epsilon", "fixed-epsilon*"),
];

/// Sums (paper, improved) over `worlds`, prints a row per k, and checks the
/// improved total is lower.
fn compare(series: &str, sizes: &[(usize, Vec<Arc<World>>)], paper: &str, better: &str) {
    let (mut tp, mut tb) = (0, 0);
    eprintln!("{series}: {paper} vs {better}");
    for (k, worlds) in sizes {
        let p: u64 = worlds.iter().map(|w| cost(w, paper, None)).sum();
        let b: u64 = worlds.iter().map(|w| cost(w, better, None)).sum();
        let count = worlds.len() as f64;
        eprintln!(
            "  k = {k:2}: {:>10.1} {:>10.1}  ratio {:.3}",
            p as f64 / count,
            b as f64 / count,
            b as f64 / p as f64
        );
        tp += p;
        tb += b;
    }
    assert!(tb < tp, "{series}: {better} {tb} >= {paper} {tp}");
}

#[test]
fn twins_cost_less_on_full_lattices() {
    let sizes: Vec<_> = (3..=12).map(|k| (k, vec![full(k)])).collect();
    for (paper, better) in TWINS {
        compare("fig4a full lattices", &sizes, paper, better);
    }
}

#[test]
fn fixed_epsilon_star_beats_movable_epsilon_on_every_full_lattice() {
    for k in 3..=12 {
        let w = full(k);
        let (star, movable) = (
            cost(&w, "fixed-epsilon*", None),
            cost(&w, "movable-epsilon", None),
        );
        assert!(
            star < movable,
            "k = {k}: fixed-epsilon* {star} >= movable-epsilon {movable}"
        );
    }
}

#[test]
fn twins_cost_less_on_lattices_with_holes() {
    let sizes: Vec<_> = (4..=12)
        .step_by(2)
        .map(|k| (k, (0..10).map(|seed| holed(k, seed)).collect()))
        .collect();
    for (paper, better) in TWINS {
        compare("fig4b 20% holes", &sizes, paper, better);
    }
}

#[test]
fn bounded_plus_costs_less_on_figure_5_worlds() {
    let worlds: Vec<_> = (0..6).map(|seed| holed(20, seed)).collect();
    let (mut tp, mut tb) = (0, 0);
    eprintln!("fig5 20x20 20% holes: bounded vs bounded+ vs bounded-unknown");
    for l in [1, 2, 3, 5, 8, 20, 64] {
        let p: u64 = worlds.iter().map(|w| cost(w, "bounded", Some(l))).sum();
        let b: u64 = worlds.iter().map(|w| cost(w, "bounded+", Some(l))).sum();
        let u: u64 = worlds
            .iter()
            .map(|w| cost(w, "bounded-unknown", Some(l)))
            .sum();
        let count = worlds.len() as f64;
        eprintln!(
            "  l = {l:2}: {:>9.1} {:>9.1} {:>9.1}  ratio {:.3}",
            p as f64 / count,
            b as f64 / count,
            u as f64 / count,
            b as f64 / p as f64
        );
        // Not being told l costs nothing but refused goes (module doc).
        assert_eq!(u, p, "l = {l}");
        tp += p;
        tb += b;
    }
    assert!(tb < tp);
}

#[test]
fn fixed_epsilon_plus_is_never_dearer_on_lattices() {
    for k in 2..=9 {
        let w = full(k);
        assert!(cost(&w, "fixed-epsilon+", None) <= cost(&w, "fixed-epsilon", None));
        for seed in 0..5 {
            let w = holed(k.max(3), seed);
            assert!(cost(&w, "fixed-epsilon+", None) <= cost(&w, "fixed-epsilon", None));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn fixed_epsilon_plus_is_never_dearer(w in world(10, 16)) {
        let w = Arc::new(w);
        prop_assert!(cost(&w, "fixed-epsilon+", None) <= cost(&w, "fixed-epsilon", None));
    }

    /// Told or not, the string of l segments crosses the same edges.
    #[test]
    fn not_being_told_l_costs_nothing(w in world(10, 16), l in 1u32..6) {
        let w = Arc::new(w);
        prop_assert_eq!(cost(&w, "bounded-unknown", Some(l)), cost(&w, "bounded", Some(l)));
    }
}
