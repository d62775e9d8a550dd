//! A longer walk through S that tells two doors apart: the shortest on
//! which `wanted` and some other door x both predict what is sensed, and
//! predict differently, so that one of the two is surely refuted. Found by
//! a breadth-first search over the pairs of places the two frames put the
//! robot at (x in order; the shortest walk of all, then the first x).

use super::{Doors, Place};
use std::collections::{HashMap, VecDeque};

impl Doors<'_> {
    /// The shortest telling walk for `wanted` against any other door left.
    pub(super) fn longer(&self, xs: &[usize], wanted: usize) -> Option<Vec<usize>> {
        let mut best: Option<Vec<usize>> = None;
        for &x in xs.iter().filter(|&&x| x != wanted) {
            if let Some(t) = self.split(wanted, x)
                && best.as_ref().is_none_or(|b| t.len() < b.len())
            {
                best = Some(t);
            }
        }
        best
    }

    /// The shortest walk out of `at` (relative doors) on which frames `a`
    /// and `b` both predict what is sensed, and differ, if S has one.
    fn split(&self, a: usize, b: usize) -> Option<Vec<usize>> {
        let start = ((self.at, a), (self.at, b));
        let mut from: HashMap<(Place, Place), ((Place, Place), usize)> = HashMap::new();
        let mut queue = VecDeque::from([start]);
        let trail = |from: &HashMap<_, _>, mut at: (Place, Place), last: usize| {
            let mut doors = vec![last];
            while at != start {
                let &(back, j) = &from[&at];
                doors.push(j);
                at = back;
            }
            doors.reverse();
            doors
        };
        while let Some(pair) = queue.pop_front() {
            let (p, q) = pair;
            // Both frames agree on every degree so far, so p's is q's.
            for j in 0..self.map.degree(p.0) {
                let ((sa, na), (sb, nb)) = (self.step(p, j), self.step(q, j));
                if let (Some(sa), Some(sb)) = (sa, sb)
                    && sa != sb
                {
                    return Some(trail(&from, pair, j));
                }
                if let (Some(na), Some(nb)) = (na, nb) {
                    let next = (na, nb);
                    if next != start && !from.contains_key(&next) {
                        from.insert(next, (pair, j));
                        queue.push_back(next);
                    }
                }
            }
        }
        None
    }
}
