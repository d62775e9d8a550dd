//! The memo against a fresh search, on random histories.

use super::super::map::Door;
use super::super::search::testing::{augment, grow};
use super::*;
use proptest::prelude::*;
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};

/// One history: a map grown from `start`, then for each step one
/// augmentation (now and then two at once, which the memo cannot follow:
/// it must forget), after which some vertices (all, or one in 2, 3 or 4,
/// so that legs wait through several augmentations before they are
/// replayed) ask for their nearest wanted vertex, and the memo must
/// answer as a fresh search does, path and all. Now and then they ask too
/// while the door about to be augmented is taken, as in a tour, where its
/// vertex may have no open door left. Few wanted vertices, changing
/// slowly, so that legs are reused; only vertices with a door not yet
/// explored are wanted, as [`Legs::nearest`] asks. Returns what the memo did.
fn history(
    start: &[(u8, u8, u8)],
    steps: &[((u8, u8, u8), u8, u8)],
    (mut a, b): (u64, u64),
) -> Result<Counts, TestCaseError> {
    let mut map = grow(start);
    let mut legs = Legs::new();
    let (mut memo, mut fresh) = (Search::new(), Search::new());
    for &(step, flip, ask) in steps {
        a ^= 1 << (flip % 64);
        let mut answers = |map: &Map, legs: &mut Legs| {
            let wanted = |v: usize| {
                // Read off the doors, not `Map::unexplored`, which the memo
                // relies on.
                a >> (v % 64) & 1 == 1
                    && b >> (v / 3 % 64) & 1 == 1
                    && map.doors_of(v).iter().any(|d| !matches!(d, Door::To(_)))
            };
            let every = 1 + (ask >> 6) as usize;
            for from in (0..map.n()).filter(|v| (v + ask as usize).is_multiple_of(every)) {
                let expected = fresh
                    .nearest(map, from, wanted)
                    .map(|to| (to, fresh.path(map, from, to).to_vec()));
                let got = legs
                    .nearest(&mut memo, map, from, wanted)
                    .map(|(to, path)| (to, path.to_vec()));
                prop_assert_eq!(got, expected);
            }
            Ok(())
        };
        for k in 0..1 + (flip >> 6 == 3) as usize {
            let open: Vec<Half> = map.u().collect();
            let Some(&e) = open.get(step.0 as usize % open.len().max(1)) else {
                break;
            };
            if k == 0 && ask & 0x20 != 0 {
                map.take(e);
                legs.sync(&map);
                answers(&map, &mut legs)?;
            }
            augment(&mut map, e, step);
        }
        legs.sync(&map);
        answers(&map, &mut legs)?;
    }
    Ok(legs.counts)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn answers_as_a_fresh_search(
        start in prop::collection::vec(any::<(u8, u8, u8)>(), 0..12),
        steps in prop::collection::vec((any::<(u8, u8, u8)>(), any::<u8>(), any::<u8>()), 1..30),
        masks in any::<(u64, u64)>(),
    ) {
        history(&start, &steps, masks)?;
    }
}

/// The histories above reach every way the memo has of answering and
/// of keeping its tables: a proptest whose legs were never given back (by
/// a vertex's newest leg and by its older one), replayed and kept or not,
/// compacted or forgotten, could not fail where those go wrong.
#[test]
fn histories_give_legs_back_compact_and_forget() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let mut byte = || rng.next_u32() as u8;
    let mut total = Counts::default();
    for i in 0..200 {
        let start: Vec<_> = (0..8).map(|_| (byte(), byte(), byte())).collect();
        // Every other history flips only four of the wanted vertices, back
        // and forth, as tours that alternate between two orders do.
        let few = if i % 2 == 0 { 0xff } else { 0xc3 };
        let steps: Vec<_> = (0..40)
            .map(|_| ((byte(), byte(), byte()), byte() & few, byte()))
            .collect();
        let masks = (u64::MAX, u64::from(byte()) << 8 | 0x3f);
        let counts = history(&start, &steps, masks).expect("the memo answers as a search");
        total.hits += counts.hits;
        total.older += counts.older;
        total.replays += counts.replays;
        total.kept += counts.kept;
        total.compactions += counts.compactions;
        // Less the first, when the memo meets its map.
        total.forgets += counts.forgets - 1;
        total.full += counts.full;
    }
    assert!(
        total.hits > total.kept
            && total.older > 0
            && total.kept > 0
            && total.replays > total.kept
            && total.compactions > 0
            && total.forgets > total.full
            && total.full > 0,
        "{total:?}"
    );
}

/// A vertex as near as the leg's end and numbered lower comes first in
/// the order of §5 once it is wanted: from v0, with v1 and v2 both one
/// door away, the leg to v2 ends when v1 is wanted too.
#[test]
fn a_nearer_vertex_in_the_order_that_becomes_wanted_ends_the_leg() {
    let mut map = Map::new(2);
    // Two doors each, so that they can be wanted (one is still open).
    let u = map.add_vertex(Half::new(0, 0), 2);
    let t = map.add_vertex(Half::new(0, 1), 2);
    let (mut legs, mut search) = (Legs::new(), Search::new());
    let to = |legs: &mut Legs, search: &mut Search, wanted: &dyn Fn(usize) -> bool| {
        legs.nearest(search, &map, 0, wanted).map(|(to, _)| to)
    };
    assert_eq!(to(&mut legs, &mut search, &|v| v == t), Some(t));
    assert_eq!(to(&mut legs, &mut search, &|v| v == t), Some(t));
    assert_eq!(legs.counts.hits, 1);
    assert_eq!(to(&mut legs, &mut search, &|v| v == t || v == u), Some(u));
}

/// On a path a - b - c - d with d wanted, a new vertex beyond d leaves
/// the leg from a alone, and a new edge at b ends it.
#[test]
fn a_leg_is_reused_until_an_augmentation_changes_it() {
    let mut map = Map::new(2);
    let b = map.add_vertex(Half::new(0, 0), 3);
    let c = map.add_vertex(Half::new(b, 1), 2);
    let d = map.add_vertex(Half::new(c, 1), 3);
    let (mut legs, mut search) = (Legs::new(), Search::new());
    let wanted = |v: usize| v == d;
    let ask = |legs: &mut Legs, search: &mut Search, map: &Map| {
        legs.nearest(search, map, 0, wanted)
            .map(|(to, path)| (to, path.len()))
    };
    assert_eq!(ask(&mut legs, &mut search, &map), Some((d, 3)));
    assert_eq!(legs.counts.hits, 0);
    map.add_vertex(Half::new(d, 1), 1);
    assert_eq!(ask(&mut legs, &mut search, &map), Some((d, 3)));
    assert_eq!(
        legs.counts.hits, 1,
        "an augmentation beyond the leg's end keeps it"
    );
    map.join(Half::new(b, 2), Half::new(d, 2));
    assert_eq!(ask(&mut legs, &mut search, &map), Some((d, 2)));
    assert_eq!(
        legs.counts.hits, 1,
        "an augmentation within the leg ends it"
    );
}

/// From v0, p and q one door away and t beyond p, t wanted: an edge
/// between p and q (both at 1) changes no distance and keeps the leg; a
/// leaf hung on v0 is recorded at 1, and once wanted it is the answer.
#[test]
fn a_replayed_leg_is_kept_by_what_changes_no_distance() {
    let mut map = Map::new(3);
    let p = map.add_vertex(Half::new(0, 0), 3);
    let q = map.add_vertex(Half::new(0, 1), 3);
    let t = map.add_vertex(Half::new(p, 1), 2);
    let (mut legs, mut search) = (Legs::new(), Search::new());
    let ask = |legs: &mut Legs, search: &mut Search, map: &Map, wanted: &dyn Fn(usize) -> bool| {
        legs.nearest(search, map, 0, wanted)
            .map(|(to, path)| (to, path.to_vec()))
    };
    let to_t = ask(&mut legs, &mut search, &map, &|v| v == t);
    assert_eq!(
        to_t.as_ref().map(|(to, path)| (*to, path.len())),
        Some((t, 2))
    );
    map.join(Half::new(p, 2), Half::new(q, 1));
    assert_eq!(ask(&mut legs, &mut search, &map, &|v| v == t), to_t);
    assert_eq!((legs.counts.replays, legs.counts.kept), (1, 1));
    let z = map.add_vertex(Half::new(0, 2), 2);
    assert_eq!(ask(&mut legs, &mut search, &map, &|v| v == t), to_t);
    assert_eq!((legs.counts.replays, legs.counts.kept), (2, 2));
    let to_z = ask(&mut legs, &mut search, &map, &|v| v == t || v == z);
    assert_eq!(to_z.map(|(to, _)| to), Some(z));
    assert_eq!(legs.counts.hits, 2, "the leaf, recorded, ends the leg");
}
