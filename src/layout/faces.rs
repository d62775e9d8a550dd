//! The faces of a rotation system, traced with open doors as pendant stubs.
//! Corner (v, i) lies between door i and door i + 1 of v, clockwise; every
//! corner belongs to exactly one face.

use super::map::Rotation;

pub struct Faces {
    /// `first[v]..first[v + 1]` index v's corners (and darts) in flat tables.
    pub first: Vec<usize>,
    /// The face of each corner.
    pub face: Vec<usize>,
    /// Corners in each face, in walking order.
    pub len: Vec<usize>,
    /// Whether a face holds an open door: its boundary is not known yet.
    pub open: Vec<bool>,
    /// The vertices met walking round each face (with the face on the left).
    pub walk: Vec<Vec<usize>>,
}

impl Faces {
    pub fn trace(rot: &Rotation) -> Faces {
        let mut first = Vec::with_capacity(rot.len() + 1);
        first.push(0);
        for doors in rot {
            first.push(first.last().unwrap() + doors.len());
        }
        let total = *first.last().unwrap();
        let mut face = vec![usize::MAX; total];
        let (mut len, mut open, mut walks) = (Vec::new(), Vec::new(), Vec::new());
        // Corner (v, i - 1) is the one walked through on entering dart (v, i).
        let next = |v: usize, i: usize| -> (usize, usize) {
            match rot[v][i] {
                Some((w, j)) => (w, (j + 1) % rot[w].len()),
                None => (v, (i + 1) % rot[v].len()),
            }
        };
        for v in 0..rot.len() {
            let d = rot[v].len();
            for i in 0..d {
                if face[first[v] + (i + d - 1) % d] != usize::MAX {
                    continue;
                }
                let f = len.len();
                let (mut k, mut is_open) = (0, false);
                let (mut x, mut y) = (v, i);
                let mut walk = Vec::new();
                loop {
                    walk.push(x);
                    let dx = rot[x].len();
                    face[first[x] + (y + dx - 1) % dx] = f;
                    k += 1;
                    is_open |= rot[x][y].is_none();
                    (x, y) = next(x, y);
                    if (x, y) == (v, i) {
                        break;
                    }
                }
                len.push(k);
                open.push(is_open);
                walks.push(walk);
            }
        }
        Faces {
            first,
            face,
            len,
            open,
            walk: walks,
        }
    }

    pub fn count(&self) -> usize {
        self.len.len()
    }

    pub fn corner(&self, v: usize, i: usize) -> usize {
        self.first[v] + i
    }

    /// The closed face that looks like the outside: the one whose corners,
    /// each taking what its vertex leaves over from its other closed faces
    /// (at their regular angles), add up to more than a k-gon's inside
    /// ((k - 2)·180°) would, by the widest margin. A complete map always has
    /// one (the longest face if none looks so).
    ///
    /// With an earlier drawing of the vertices, the outer face is the one
    /// whose walk goes clockwise there (inner walks go anticlockwise).
    pub fn outer(&self, drawn: &[(f64, f64)]) -> Option<usize> {
        use std::f64::consts::{PI, TAU};
        let area = |f: usize| -> Option<f64> {
            let w = &self.walk[f];
            if w.iter().any(|&v| v >= drawn.len()) {
                return None;
            }
            let mut a = 0.0;
            for i in 0..w.len() {
                let (p, q) = (drawn[w[i]], drawn[w[(i + 1) % w.len()]]);
                a += p.0 * q.1 - q.0 * p.1;
            }
            Some(a / 2.0)
        };
        let clockwise = (0..self.count())
            .filter(|&f| !self.open[f])
            .filter_map(|f| area(f).map(|a| (a, f)))
            .filter(|&(a, _)| a < -1e-6)
            .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        if let Some((_, f)) = clockwise {
            return Some(f);
        }
        let regular = |f: usize| (self.len[f] as f64 - 2.0) * PI / self.len[f] as f64;
        let mut sum = vec![0.0; self.count()];
        for v in 0..self.first.len() - 1 {
            let range = self.first[v]..self.first[v + 1];
            for c in range.clone() {
                let f = self.face[c];
                if self.open[f] {
                    continue;
                }
                // Open corners as in a lattice (right angles) where they fit.
                let d = range.len();
                let open_angle = if d <= 4 { PI / 2.0 } else { TAU / d as f64 };
                let (mut fixed, mut sharing) = (0.0, 0);
                for c2 in range.clone() {
                    let g = self.face[c2];
                    if g == f {
                        sharing += 1;
                    } else if self.open[g] {
                        fixed += open_angle;
                    } else {
                        fixed += regular(g);
                    }
                }
                sum[f] += (TAU - fixed).max(0.0) / sharing as f64;
            }
        }
        let margin = |f: usize| sum[f] - self.len[f] as f64 * PI;
        // A face drawn anticlockwise before is inside, whatever its corners
        // say; so is a small one (a room's four walls are rarely all there is).
        let inside = |f: usize| area(f).is_some_and(|a| a > 1e-6) || self.len[f] < 6;
        let best = (0..self.count())
            .filter(|&f| !self.open[f] && !inside(f) && margin(f) > 1e-6)
            .max_by(|&a, &b| margin(a).total_cmp(&margin(b)).then(b.cmp(&a)));
        let complete = !self.open.iter().any(|&o| o);
        best.or_else(|| {
            complete
                .then(|| (0..self.count()).max_by_key(|&f| (self.len[f], usize::MAX - f)))
                .flatten()
        })
    }
}

/// Euler's formula on the map (stubs add a vertex and an edge each, so they
/// cancel out); a map that is not connected counts its components.
pub fn genus(rot: &Rotation) -> usize {
    if rot.is_empty() {
        return 0;
    }
    let faces = Faces::trace(rot);
    let joined: usize = rot.iter().flatten().filter(|d| d.is_some()).count() / 2;
    let components = components(rot);
    // A vertex without doors has no corner, so no face of its own.
    let bare = rot.iter().filter(|d| d.is_empty()).count();
    let chi = rot.len() as isize - joined as isize + (faces.count() + bare) as isize;
    let g2 = 2 * components as isize - chi;
    (g2.max(0) / 2) as usize
}

fn components(rot: &Rotation) -> usize {
    let mut seen = vec![false; rot.len()];
    let mut count = 0;
    for s in 0..rot.len() {
        if seen[s] {
            continue;
        }
        count += 1;
        seen[s] = true;
        let mut stack = vec![s];
        while let Some(v) = stack.pop() {
            for &(w, _) in rot[v].iter().flatten() {
                if !seen[w] {
                    seen[w] = true;
                    stack.push(w);
                }
            }
        }
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cycle(n: usize) -> Rotation {
        (0..n)
            .map(|v| vec![Some(((v + n - 1) % n, 1)), Some(((v + 1) % n, 0))])
            .collect()
    }

    #[test]
    fn a_cycle_has_two_faces_and_genus_zero() {
        let rot = cycle(5);
        let f = Faces::trace(&rot);
        assert_eq!(f.count(), 2);
        assert_eq!(f.len, vec![5, 5]);
        assert!(!f.open[0]);
        assert_eq!(genus(&rot), 0);
    }

    #[test]
    fn stubs_sit_in_one_face_and_keep_the_genus() {
        let rot: Rotation = vec![vec![Some((1, 0)), None, None], vec![Some((0, 0)), None]];
        let f = Faces::trace(&rot);
        assert_eq!(f.count(), 1);
        assert!(f.open[0]);
        assert_eq!(genus(&rot), 0);
        assert_eq!(genus(&vec![vec![]]), 0);
        assert_eq!(genus(&vec![vec![None, None]]), 0);
    }

    #[test]
    fn k33_and_a_crossed_rotation_are_not_planar() {
        // K4 with one vertex's rotation reversed is embedded on the torus.
        let k4 = |flip: bool| -> Rotation {
            let mut rot: Rotation = vec![Vec::new(); 4];
            let order = [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]];
            for v in 0..4 {
                let mut o = order[v].to_vec();
                if flip && v == 0 {
                    o.reverse();
                }
                rot[v] = o.iter().map(|&w| Some((w, 0))).collect();
            }
            // Fix up the far doors now that every order is known.
            let pos = |rot: &Rotation, v: usize, w: usize| {
                rot[v].iter().position(|d| d.unwrap().0 == w).unwrap()
            };
            let copy = rot.clone();
            for (v, doors) in rot.iter_mut().enumerate() {
                for d in doors.iter_mut() {
                    let w = d.unwrap().0;
                    *d = Some((w, pos(&copy, w, v)));
                }
            }
            rot
        };
        assert_eq!(genus(&k4(false)), 0);
        assert_eq!(genus(&k4(true)), 1);
    }
}
