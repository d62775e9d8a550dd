//! The twin search: worlds built from the quotient Q, not by blind
//! enumeration.
//!
//! A twin W' maps onto Q (see [`super::quotient`]): each of its rooms is a
//! rot-orbit of Q (a "kind of room": port p of a room of kind c has class
//! rot^p(c)), and each port of class c is joined to a port of class
//! sigma(c). Every class takes exactly N ports (the fibre), so W' has as
//! many rooms of each kind as W: the rooms are fixed, and only the joins
//! vary. The search builds the joins one by one, from the start outwards:
//! it joins the lowest open port of the rooms reached so far to a port of
//! the class sigma wants, either on a room already reached or on the first
//! room not yet reached of each kind (rooms of one kind not yet reached are
//! interchangeable, and so are their ports of one class, which differ by a
//! turn that keeps every label). So every connected world that maps onto Q
//! is met, up to isomorphism, and W among them. A complete candidate that
//! is not isomorphic to W (as rooted embedded graphs) and that `accept`
//! takes is a twin.
//!
//! The bound counts partial worlds (joins tried); the same bound gives the
//! same answer, so the search is deterministic and its size is stated.

use super::quotient::Quotient;
use crate::iso::isomorphic;
use crate::world::World;

/// The default bound on partial worlds.
pub const BOUND: u64 = 1_000_000;

/// Worlds with more edges than this are not searched (the depth of the
/// search is m).
pub const MAX_EDGES: usize = 10_000;

/// How the search ended.
#[derive(Clone, Debug)]
pub enum Search {
    /// A twin, after `nodes` partial worlds and `leaves` complete ones.
    Found {
        twin: World,
        nodes: u64,
        leaves: u64,
    },
    /// Every world that maps onto Q was met: none is a twin.
    Exhausted { nodes: u64, leaves: u64 },
    /// The bound was reached first.
    Stopped { nodes: u64, leaves: u64 },
    /// Too many edges to search at all.
    TooLarge,
}

/// One room of the twin: its kind (a class; port p has class rot^p) and
/// its degree.
struct Room {
    kind: u32,
    degree: usize,
}

struct State<'q> {
    q: &'q Quotient,
    rooms: Vec<Room>,
    /// First port of each room, in the flattened port list.
    base: Vec<usize>,
    /// Class of each flattened port.
    class: Vec<u32>,
    /// Room of each flattened port.
    room_of: Vec<usize>,
    /// The port joined to each port, or `usize::MAX`.
    mate: Vec<usize>,
    /// Per kind: the range of its rooms, and the first room not yet reached.
    kinds: Vec<(usize, usize)>,
    next: Vec<usize>,
    /// Rooms reached, in the order reached.
    order: Vec<usize>,
    reached: Vec<bool>,
    nodes: u64,
    leaves: u64,
    bound: u64,
}

/// Searches for a twin of `world` (whose quotient is `q`): a world that
/// maps onto Q, is not isomorphic to `world` and passes `accept`.
pub fn search(
    q: &Quotient,
    world: &World,
    bound: u64,
    accept: &mut dyn FnMut(&World) -> bool,
) -> Search {
    if world.m() > MAX_EDGES {
        return Search::TooLarge;
    }
    // The fibre argument says the room counts are whole numbers; if they
    // were not, claim nothing.
    let Some(mut st) = State::new(q, bound) else {
        return Search::Stopped {
            nodes: 0,
            leaves: 0,
        };
    };
    st.reach(0);
    let found = st.grow(0, world, accept);
    let (nodes, leaves) = (st.nodes, st.leaves);
    match found {
        Grown::Twin(twin) => Search::Found {
            twin,
            nodes,
            leaves,
        },
        Grown::Done => Search::Exhausted { nodes, leaves },
        Grown::Bound => Search::Stopped { nodes, leaves },
    }
}

enum Grown {
    Twin(World),
    Done,
    Bound,
}

impl<'q> State<'q> {
    /// The rooms of every twin: per rot-orbit of Q, N·t/d rooms (t the
    /// orbit's length, d its degree); the start's kind first, as room 0.
    fn new(q: &'q Quotient, bound: u64) -> Option<State<'q>> {
        let k = q.classes();
        let mut seen = vec![false; k];
        let mut orbits: Vec<(u32, usize)> = Vec::new();
        let starts = std::iter::once(q.start).chain(0..k as u32);
        for c in starts {
            if seen[c as usize] {
                continue;
            }
            let mut t = 0;
            let mut x = c;
            while !seen[x as usize] {
                seen[x as usize] = true;
                t += 1;
                x = q.rot[x as usize];
            }
            orbits.push((c, t));
        }
        let mut rooms = Vec::new();
        let mut kinds = Vec::new();
        for &(c, t) in &orbits {
            let d = q.degree[c as usize];
            if !d.is_multiple_of(t) || !(q.fibre * t).is_multiple_of(d) {
                return None;
            }
            let count = q.fibre * t / d;
            let from = rooms.len();
            for _ in 0..count {
                rooms.push(Room { kind: c, degree: d });
            }
            kinds.push((from, rooms.len()));
        }
        let mut base = Vec::with_capacity(rooms.len() + 1);
        let mut class = Vec::new();
        let mut room_of = Vec::new();
        for (i, room) in rooms.iter().enumerate() {
            base.push(class.len());
            let mut c = room.kind;
            for _ in 0..room.degree {
                class.push(c);
                room_of.push(i);
                c = q.rot[c as usize];
            }
        }
        base.push(class.len());
        let ports = class.len();
        let next = kinds.iter().map(|k| k.0).collect();
        let n = rooms.len();
        Some(State {
            q,
            rooms,
            base,
            class,
            room_of,
            mate: vec![usize::MAX; ports],
            kinds,
            next,
            order: Vec::with_capacity(n),
            reached: vec![false; n],
            nodes: 0,
            leaves: 0,
            bound,
        })
    }

    fn kind_index(&self, room: usize) -> usize {
        self.kinds
            .iter()
            .position(|&(a, b)| (a..b).contains(&room))
            .expect("every room has a kind")
    }

    fn reach(&mut self, room: usize) {
        self.reached[room] = true;
        self.order.push(room);
        let k = self.kind_index(room);
        debug_assert_eq!(self.next[k], room);
        self.next[k] += 1;
    }

    fn unreach(&mut self, room: usize) {
        self.reached[room] = false;
        self.order.pop();
        let k = self.kind_index(room);
        self.next[k] -= 1;
    }

    /// The lowest open port of the rooms reached, scanning from position
    /// `cursor` of `order` (everything before it is joined).
    fn open_port(&self, mut cursor: usize) -> Option<(usize, usize)> {
        while cursor < self.order.len() {
            let r = self.order[cursor];
            if let Some(p) = (self.base[r]..self.base[r + 1]).find(|&p| self.mate[p] == usize::MAX)
            {
                return Some((cursor, p));
            }
            cursor += 1;
        }
        None
    }

    fn grow(
        &mut self,
        cursor: usize,
        world: &World,
        accept: &mut dyn FnMut(&World) -> bool,
    ) -> Grown {
        self.nodes += 1;
        if self.nodes > self.bound {
            return Grown::Bound;
        }
        let Some((cursor, x)) = self.open_port(cursor) else {
            if self.order.len() < self.rooms.len() {
                // The rooms reached are closed off: not connected.
                return Grown::Done;
            }
            self.leaves += 1;
            let twin = self.world();
            if isomorphic(&twin, world).is_err() && accept(&twin) {
                return Grown::Twin(twin);
            }
            return Grown::Done;
        };
        let want = self.q.sigma[self.class[x] as usize];
        // Ports on rooms reached (x itself excluded), then the first room
        // not yet reached of each kind, at its first port of that class.
        let mut partners: Vec<(usize, bool)> = Vec::new();
        for &r in &self.order {
            for p in self.base[r]..self.base[r + 1] {
                if p != x && self.mate[p] == usize::MAX && self.class[p] == want {
                    partners.push((p, false));
                }
            }
        }
        for (k, &(_, end)) in self.kinds.iter().enumerate() {
            let r = self.next[k];
            if r < end {
                let ports = self.base[r]..self.base[r + 1];
                if let Some(p) = ports.clone().find(|&p| self.class[p] == want) {
                    partners.push((p, true));
                }
            }
        }
        for (y, fresh) in partners {
            if fresh {
                self.reach(self.room_of[y]);
            }
            self.mate[x] = y;
            self.mate[y] = x;
            let grown = self.grow(cursor, world, accept);
            self.mate[x] = usize::MAX;
            self.mate[y] = usize::MAX;
            if fresh {
                self.unreach(self.room_of[y]);
            }
            match grown {
                Grown::Done => {}
                other => return other,
            }
        }
        Grown::Done
    }

    /// The complete candidate as a world: room 0 is the start, its port 0
    /// (class `q.start`) the start reference.
    fn world(&self) -> World {
        let ports: Vec<Vec<(usize, usize)>> = (0..self.rooms.len())
            .map(|r| {
                (self.base[r]..self.base[r + 1])
                    .map(|p| {
                        let y = self.mate[p];
                        let u = self.room_of[y];
                        (u, y - self.base[u])
                    })
                    .collect()
            })
            .collect();
        World::from_ports(ports, 0, 0).expect("a complete join is a world")
    }
}
