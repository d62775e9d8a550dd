//! What a hypothesis of `fixed-epsilon*` predicts: where each crossing from
//! v_u leads under it, and what the robot senses there.
//!
//! A hypothesis h' = (y, b) puts the robot at map vertex y with its frame's
//! door 0 map door b. Crossing relative door i leads, in S, to the far end
//! (w, j) of map door b + i of y, where the robot senses w's degree and, at
//! v0, the string at relative door -j. These predictions are read for every
//! open hypothesis at every probe and at every step of a refuted walk home,
//! which is where the algorithm's planning goes: [`Arrivals`] keeps, for
//! every door of S, the place beyond it, so that a prediction is one read.

use super::map::{Door, Map};
use super::nav::wrap;
use crate::event::Half;

/// What the robot senses on arrival, packed: the degree above, and below 1 +
/// the door the string points at relative to the door the robot came in by,
/// 0 when there is no string. [`SILENT`] when S predicts nothing.
pub(super) type Seen = u64;

/// No prediction: the door is unexplored in S.
pub(super) const SILENT: Seen = u64::MAX;

/// Whether a prediction allows what was sensed: S predicts nothing, or
/// exactly that.
#[inline]
pub(super) fn fits(predicted: Seen, sensed: Seen) -> bool {
    predicted == SILENT || predicted == sensed
}

pub(super) fn seen(degree: usize, string: Option<usize>) -> Seen {
    // Degrees below 2^32 - 1 (a world's are) keep SILENT unmistakable.
    debug_assert!(degree < u32::MAX as usize);
    (degree as u64) << 32 | string.map_or(0, |s| s as u64 + 1)
}

/// Where a hypothesis puts the robot: at a map vertex, given by where its
/// doors lie and how many it has ([`Map::span`]), and the map door that is
/// the frame's door 0 there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct At {
    start: u32,
    degree: u32,
    door: u32,
}

/// Where the robot is once S stops predicting (no vertex has no doors and
/// is entered).
const NOWHERE: At = At {
    start: 0,
    degree: 0,
    door: 0,
};

/// The robot at map vertex h.v, its frame's door 0 map door h.door: at
/// v_u under the hypothesis h, or entering h.v by door h.door.
pub(super) fn place(map: &Map, h: Half) -> At {
    let (start, degree) = map.span(h.v as usize);
    At {
        start,
        degree,
        door: h.door,
    }
}

/// For every door of S, numbered as [`Map::span`] numbers them, the place
/// beyond it and what is sensed there ([`NOWHERE`] and [`SILENT`] while it
/// is unexplored). S changes only by augmentations, each exploring two
/// doors; the table follows them one by one, and is built again whole if it
/// missed one (slower, never wrong).
#[derive(Debug, Default)]
pub(super) struct Arrivals {
    beyond: Vec<(At, Seen)>,
    /// The edition of S the table holds.
    edition: Option<(u64, u64)>,
}

impl Arrivals {
    /// Up to date with S, built whole unless it already is.
    pub fn sync(&mut self, map: &Map) {
        if self.edition == Some(map.edition()) {
            return;
        }
        self.beyond.clear();
        for v in 0..map.n() {
            self.beyond
                .extend((0..map.degree(v)).map(|t| beyond(map, Half::new(v, t))));
        }
        self.edition = Some(map.edition());
    }

    /// Up to date with S after one augmentation, which explored the doors
    /// `explored`, the two ends of its edge (a new vertex's doors are added
    /// too).
    pub fn follow(&mut self, map: &Map, explored: [Half; 2]) {
        debug_assert_eq!(map.target(explored[0]), Some(explored[1]));
        // One augmentation moves the edition's edit count by 2.
        let before = (map.edition().0, map.edition().1.wrapping_sub(2));
        if self.edition != Some(before) {
            return self.sync(map);
        }
        let last = map.n() - 1;
        let (start, degree) = map.span(last);
        self.beyond
            .resize((start + degree) as usize, (NOWHERE, SILENT));
        for h in explored {
            let (start, _) = map.span(h.v as usize);
            self.beyond[(start + h.door) as usize] = beyond(map, h);
        }
        self.edition = Some(map.edition());
    }

    /// One predicted crossing: from `at`, through relative door `i`, where
    /// the robot arrives (its new place) and what it senses there;
    /// [`NOWHERE`] and [`SILENT`] when the door is unexplored (or nothing
    /// is predicted any more).
    // Inlined into the loops over the open hypotheses, where the planning
    // time goes.
    #[inline(always)]
    pub fn step(&self, at: At, i: usize) -> (At, Seen) {
        if at.degree == 0 {
            return (NOWHERE, SILENT);
        }
        // The door and i are doors of this vertex: a wrap, not a division.
        self.beyond[at.start as usize + wrap(at.door as usize + i, at.degree as usize)]
    }
}

/// The place beyond door h of S, and what is sensed there.
fn beyond(map: &Map, h: Half) -> (At, Seen) {
    match map.door(h) {
        Door::To(to) => arrival(map, to),
        Door::Open | Door::Taken => (NOWHERE, SILENT),
    }
}

/// The robot entering map vertex w by its door j: where it is, and what it
/// senses (the string points at map door 0 of v0, relative door -j).
fn arrival(map: &Map, to: Half) -> (At, Seen) {
    let next = place(map, to);
    let (dw, j) = (next.degree as usize, to.door as usize);
    (next, seen(dw, (to.v == 0).then(|| (dw - j) % dw)))
}

/// The most predictions a validation works out ahead; past it, each is
/// worked out as it is read (see [`Predictions`]).
const TABLE_MAX: usize = 1 << 18;

/// What the open hypotheses predict through each door of v_u. Every probe
/// starts from v_u, so the choice of probe and the refutations after it read
/// the same predictions: they are worked out once, a row of d per
/// hypothesis (door 0, the way in, is never asked), unless the table would
/// pass its limit (many hypotheses at wide vertices), when each is worked
/// out as it is read.
#[derive(Default)]
pub(super) struct Predictions {
    table: Vec<Seen>,
    d: usize,
    tabled: bool,
}

impl Predictions {
    /// Ready for the hypotheses `open`, all at vertices of degree `d`.
    pub fn fill(&mut self, map: &Map, arrivals: &Arrivals, open: &[Half], d: usize) {
        self.fill_within(map, arrivals, open, d, TABLE_MAX);
    }

    /// [`Predictions::fill`], in a table of at most `max` predictions.
    fn fill_within(&mut self, map: &Map, arrivals: &Arrivals, open: &[Half], d: usize, max: usize) {
        self.d = d;
        self.table.clear();
        self.tabled = open.len().saturating_mul(d) <= max;
        if !self.tabled {
            return;
        }
        self.table.reserve(open.len() * d);
        for &h in open {
            let at = place(map, h);
            self.table.push(SILENT);
            for i in 1..d {
                self.table.push(arrivals.step(at, i).1);
            }
        }
    }

    /// The table, a row of d per hypothesis, if it was worked out.
    pub fn table(&self) -> Option<&[Seen]> {
        self.tabled.then_some(&self.table[..])
    }

    /// What hypothesis `open[r]` predicts through entry-relative door `i`.
    #[inline]
    pub fn get(&self, map: &Map, arrivals: &Arrivals, open: &[Half], r: usize, i: usize) -> Seen {
        match self.table() {
            Some(table) => table[r * self.d + i],
            None => arrivals.step(place(map, open[r]), i).1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The place beyond a door, read off S itself.
    fn step_in(map: &Map, at: At, i: usize) -> (At, Seen) {
        if at.degree == 0 {
            return (NOWHERE, SILENT);
        }
        let v = (0..map.n())
            .find(|&v| map.span(v).0 == at.start)
            .expect("a vertex's doors");
        let door = wrap(at.door as usize + i, at.degree as usize);
        match map.door(Half::new(v, door)) {
            Door::To(to) => {
                let (dw, j) = (map.degree(to.v as usize), to.door as usize);
                let (start, _) = map.span(to.v as usize);
                let next = At {
                    start,
                    degree: dw as u32,
                    door: to.door,
                };
                (next, seen(dw, (to.v == 0).then(|| (dw - j) % dw)))
            }
            _ => (NOWHERE, SILENT),
        }
    }

    fn h(v: usize, d: usize) -> Option<Half> {
        Some(Half::new(v, d))
    }

    /// v0, v1 and v2 with 3 doors, v3 with 1; v2 has two doors open.
    fn map() -> Map {
        Map::from_doors(&[
            vec![h(1, 0), h(2, 0), None],
            vec![h(0, 0), h(3, 0), None],
            vec![h(0, 1), None, None],
            vec![h(1, 1)],
        ])
    }

    /// The table answers as the predictions worked out one by one, for
    /// every hypothesis at every door, and both as S itself says.
    #[test]
    fn the_table_answers_as_each_prediction_worked_out() {
        let map = map();
        let mut arrivals = Arrivals::default();
        arrivals.sync(&map);
        let open: Vec<Half> = [(0, 2), (1, 2), (2, 1), (2, 2)]
            .iter()
            .map(|&(v, d)| Half::new(v, d))
            .collect();
        let (mut tabled, mut worked) = (Predictions::default(), Predictions::default());
        tabled.fill_within(&map, &arrivals, &open, 3, usize::MAX);
        worked.fill_within(&map, &arrivals, &open, 3, 0);
        assert!(tabled.table().is_some() && worked.table().is_none());
        let mut said = 0;
        for (r, &h) in open.iter().enumerate() {
            for i in 1..3 {
                let p = tabled.get(&map, &arrivals, &open, r, i);
                assert_eq!(
                    p,
                    worked.get(&map, &arrivals, &open, r, i),
                    "hypothesis {r}, door {i}"
                );
                assert_eq!(
                    p,
                    step_in(&map, place(&map, h), i).1,
                    "hypothesis {r}, door {i}"
                );
                said += usize::from(p != SILENT);
            }
        }
        // Some doors predict, some do not, so both kinds were compared.
        assert_eq!(said, 6);
        // v1's door 2 is open; through door +1 it is v1's door 0, to v0
        // entered by its door 0, where the string points: 3 doors, string
        // at relative door 0.
        assert_eq!(tabled.get(&map, &arrivals, &open, 1, 1), seen(3, Some(0)));
    }

    /// After augmentations followed one by one, and after one it missed,
    /// every step from every place reads as S itself says.
    #[test]
    fn arrivals_follow_augmentations() {
        let mut map = map();
        let mut arrivals = Arrivals::default();
        arrivals.sync(&map);
        let check = |map: &Map, arrivals: &Arrivals| {
            for v in 0..map.n() {
                for b in 0..map.degree(v) {
                    let at = place(map, Half::new(v, b));
                    for i in 0..map.degree(v) {
                        assert_eq!(arrivals.step(at, i), step_in(map, at, i), "v{v} b{b} +{i}");
                        // And one step further, from wherever it led.
                        let (next, _) = step_in(map, at, i);
                        assert_eq!(arrivals.step(next, 1), step_in(map, next, 1));
                    }
                }
            }
        };
        check(&map, &arrivals);
        // A new vertex beyond v2's door 1, then a loop v2.2 ~ v1.2.
        let e = Half::new(2, 1);
        map.take(e);
        let v = map.add_vertex(e, 2);
        arrivals.follow(&map, [e, Half::new(v, 0)]);
        check(&map, &arrivals);
        let (e, other) = (Half::new(2, 2), Half::new(1, 2));
        map.take(e);
        map.join(e, other);
        arrivals.follow(&map, [e, other]);
        check(&map, &arrivals);
        // Two augmentations, the table told of only the last: it rebuilds.
        let e = Half::new(v, 1);
        map.take(e);
        map.add_vertex(e, 1);
        let e = Half::new(0, 2);
        map.take(e);
        let x = map.add_vertex(e, 1);
        arrivals.follow(&map, [e, Half::new(x, 0)]);
        check(&map, &arrivals);
    }
}
