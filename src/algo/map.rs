//! The robot's map: the explored subgraph S and the unexplored half-edges U,
//! in the robot's own numbering (MODEL.md §4). Its searches (the order rules
//! of MODEL.md §5) are [`super::search::Search`].

use crate::event::Half;

/// The state of one door of a map vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Door {
    /// In U: never crossed.
    Open,
    /// Taken from U as the edge e under exploration.
    Taken,
    /// Explored: leads to this half-edge.
    To(Half),
}

/// S and U. Map vertex 0 is v0; door 0 of any other vertex is the door by
/// which the robot first entered it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Map {
    /// Every door of S in one table, vertex after vertex: a new vertex costs
    /// no allocation of its own (the knotted runs add one per crossing).
    doors: Vec<Door>,
    /// Vertex v's doors are `doors[first[v]..first[v + 1]]`.
    first: Vec<u32>,
    open: usize,
    edges: usize,
}

impl Map {
    /// S = {v0} with `degree` doors, all in U.
    pub fn new(degree: usize) -> Map {
        Map {
            doors: vec![Door::Open; degree],
            first: vec![0, degree as u32],
            open: degree,
            edges: 0,
        }
    }

    /// |S| vertices.
    pub fn n(&self) -> usize {
        self.first.len() - 1
    }

    /// Explored edges of S.
    pub fn m(&self) -> usize {
        self.edges
    }

    pub fn degree(&self, v: usize) -> usize {
        (self.first[v + 1] - self.first[v]) as usize
    }

    pub fn door(&self, h: Half) -> Door {
        self.doors[self.index(h)]
    }

    /// Where an explored door leads.
    pub fn target(&self, h: Half) -> Option<Half> {
        match self.door(h) {
            Door::To(t) => Some(t),
            _ => None,
        }
    }

    /// |U|.
    pub fn u_len(&self) -> usize {
        self.open
    }

    pub fn u_is_empty(&self) -> bool {
        self.open == 0
    }

    /// U in order of map vertex, then door.
    pub fn u(&self) -> impl Iterator<Item = Half> + '_ {
        (0..self.n()).flat_map(move |v| self.open_doors(v).map(move |d| Half::new(v, d)))
    }

    pub fn open_doors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        self.doors_of(v)
            .iter()
            .enumerate()
            .filter(|(_, d)| **d == Door::Open)
            .map(|(i, _)| i)
    }

    pub fn has_open(&self, v: usize) -> bool {
        self.doors_of(v).contains(&Door::Open)
    }

    /// Removes e from U: it is now the edge under exploration.
    pub fn take(&mut self, e: Half) {
        let i = self.index(e);
        let door = &mut self.doors[i];
        assert_eq!(*door, Door::Open, "take: {e} is not in U");
        *door = Door::Taken;
        self.open -= 1;
    }

    /// Puts e back in U: its crossing was refused (the string ran out).
    pub fn give_back(&mut self, e: Half) {
        let i = self.index(e);
        assert_eq!(self.doors[i], Door::Taken, "give back: {e} was not taken");
        self.doors[i] = Door::Open;
        self.open += 1;
    }

    fn close(&mut self, h: Half, to: Half) {
        let i = self.index(h);
        let door = &mut self.doors[i];
        match *door {
            Door::Open => self.open -= 1,
            Door::Taken => {}
            Door::To(_) => panic!("{h} is already explored"),
        }
        *door = Door::To(to);
    }

    /// Non-loop augmentation: v_u is new, with `degree` doors; its door 0 is the
    /// far end of e. Returns the new vertex.
    pub fn add_vertex(&mut self, e: Half, degree: usize) -> usize {
        assert!(degree >= 1, "a vertex entered by an edge has a door");
        let v = self.n();
        self.doors.resize(self.doors.len() + degree, Door::Open);
        self.first.push(self.doors.len() as u32);
        self.open += degree;
        let far = Half::new(v, 0);
        self.close(far, e);
        self.close(e, far);
        self.edges += 1;
        v
    }

    /// Loop augmentation: e and `other` are the two ends of one edge.
    pub fn join(&mut self, e: Half, other: Half) {
        assert_ne!(e, other, "an edge has two ends");
        self.close(e, other);
        self.close(other, e);
        self.edges += 1;
    }

    /// A map given whole, as a robot program hands it over: `doors[v][i]` is
    /// where door i of vertex v leads (`None`: in U). The caller has checked
    /// that every explored door leads to an existing door that leads back
    /// (`crate::exchange::Exchange::validate`); vertex 0 is the start.
    pub fn from_doors(doors: &[Vec<Option<Half>>]) -> Map {
        let mut map = Map {
            doors: Vec::new(),
            first: vec![0],
            open: 0,
            edges: 0,
        };
        for vertex in doors {
            for d in vertex {
                map.doors.push(match d {
                    Some(h) => Door::To(*h),
                    None => {
                        map.open += 1;
                        Door::Open
                    }
                });
            }
            map.first.push(map.doors.len() as u32);
        }
        let ends = map
            .doors
            .iter()
            .filter(|d| matches!(d, Door::To(_)))
            .count();
        map.edges = ends / 2;
        map
    }

    /// The doors of map vertex `v`, in increasing order.
    pub fn doors_of(&self, v: usize) -> &[Door] {
        &self.doors[self.first[v] as usize..self.first[v + 1] as usize]
    }

    /// S as a plain rotation system for drawing (`crate::layout::map`): a
    /// door in U or under exploration is open.
    pub fn rotation(&self) -> crate::layout::map::Rotation {
        (0..self.n())
            .map(|v| {
                self.doors_of(v)
                    .iter()
                    .map(|d| match d {
                        Door::To(t) => Some((t.v as usize, t.door as usize)),
                        Door::Open | Door::Taken => None,
                    })
                    .collect()
            })
            .collect()
    }

    fn index(&self, h: Half) -> usize {
        assert!(
            (h.door as usize) < self.degree(h.v as usize),
            "{h} is not a door of S"
        );
        self.first[h.v as usize] as usize + h.door as usize
    }
}
