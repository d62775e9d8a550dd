//! The candidates of a tour (movable-epsilon, marker, the string searches):
//! the vertices of S with a door in U that a rule keeps. A flag per map
//! vertex, kept from tour to tour and cleared where it was set, so that a
//! tour costs its candidates, not |S|: on a hub with many explored leaves a
//! fresh table per augmentation made the run quadratic.

use super::Map;

#[derive(Debug, Default)]
pub struct Candidates {
    left: Vec<bool>,
    listed: Vec<u32>,
}

impl Candidates {
    pub fn new() -> Candidates {
        Candidates::default()
    }

    /// Makes the candidates the vertices with a door in U for which `keep`
    /// holds, and returns how many there are.
    pub fn fill(&mut self, map: &Map, keep: impl Fn(usize) -> bool) -> u32 {
        self.clear();
        if self.left.len() < map.n() {
            self.left.resize(map.n(), false);
        }
        // Without a branch on `keep`: every vertex is written and the kept
        // ones counted. Which vertices a rule keeps follows S, and as a
        // branch it was guessed wrong often enough to make this loop a
        // twentieth of bounded+'s time (bench, 20 x 20, l = 8: 26 -> 28 %
        // of the raw walk, for 0.6 % more instructions).
        let open = map.vertices_with_open();
        self.listed.resize(open.len(), 0);
        let mut kept = 0;
        for &v in open {
            let k = keep(v as usize);
            self.left[v as usize] = k;
            self.listed[kept] = v;
            kept += k as usize;
        }
        self.listed.truncate(kept);
        kept as u32
    }

    /// Whether each map vertex is still a candidate; a tour clears a flag
    /// when it visits the vertex.
    pub fn left(&mut self) -> &mut [bool] {
        &mut self.left
    }

    pub fn is_left(&self, v: usize) -> bool {
        self.left[v]
    }

    /// `v` visited: no longer a candidate.
    pub fn visited(&mut self, v: usize) {
        self.left[v] = false;
    }

    fn clear(&mut self) {
        for &v in &self.listed {
            self.left[v as usize] = false;
        }
        self.listed.clear();
    }
}
