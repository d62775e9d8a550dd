//! A movable marker's twins: W's rooms, W's neighbours, doors re-paired.
//!
//! A robot with a movable marker learns which walks from the start end in
//! the same room: it puts the marker down after one and looks for it after
//! the other. So any world W' it cannot tell from W has a bijection of rooms
//! (a room is where the walks to it end) that keeps degrees, and around
//! each room, read from any entry door, the rooms its doors lead to, in
//! order: relative door i of the state a walk reaches leads to the room of
//! the walk one door longer, in both worlds. Numbering the ports of W' so
//! that each port leads to the room W's port leads to, W' differs from W at
//! most in how the doors of two rooms joined by several corridors are
//! paired (k corridors: k! pairings), and in how the loop doors of a room
//! with several self-loops are paired (2k doors: (2k - 1)!! pairings). The
//! marker marks a room, not a door, so it alone cannot see these pairings;
//! walks may. A simple graph has one pairing: no twin. The candidates are
//! few, and each is checked by [`super::pebble`].

use crate::iso::isomorphic;
use crate::world::World;

/// One pairing of a group: (port, port) joins, a port being (room, port).
type Joins = Vec<((usize, usize), (usize, usize))>;

/// One group of doors whose pairing may change: two rooms' doors toward
/// each other (a bijection), or one room's loop doors (a perfect matching).
enum Group {
    Between(Vec<(usize, usize)>, Vec<(usize, usize)>),
    Loops(Vec<(usize, usize)>),
}

/// How the search over re-pairings ended.
pub enum Rejoin {
    Found {
        twin: World,
        candidates: u64,
    },
    /// Every re-pairing was checked; `undecided` ones could not be.
    Exhausted {
        candidates: u64,
    },
    Stopped {
        candidates: u64,
    },
}

/// Whether W has doors whose pairing the marker cannot see.
pub fn has_choices(world: &World) -> bool {
    !groups(world).is_empty()
}

fn groups(world: &World) -> Vec<Group> {
    let mut out = Vec::new();
    let mut seen = std::collections::BTreeMap::<(usize, usize), Vec<(usize, usize)>>::new();
    for (v, p, e) in world.edges() {
        seen.entry((v.min(e.vertex), v.max(e.vertex)))
            .or_default()
            .push(if v <= e.vertex {
                (p, e.port)
            } else {
                (e.port, p)
            });
    }
    for ((u, v), pairs) in seen {
        if pairs.len() < 2 {
            continue;
        }
        if u == v {
            let mut ports: Vec<(usize, usize)> =
                pairs.iter().flat_map(|&(p, q)| [(u, p), (u, q)]).collect();
            ports.sort_unstable();
            out.push(Group::Loops(ports));
        } else {
            let mut a: Vec<(usize, usize)> = pairs.iter().map(|&(p, _)| (u, p)).collect();
            let mut b: Vec<(usize, usize)> = pairs.iter().map(|&(_, q)| (v, q)).collect();
            a.sort_unstable();
            b.sort_unstable();
            out.push(Group::Between(a, b));
        }
    }
    out
}

/// Every pairing of one group, in a fixed order.
fn pairings(group: &Group) -> Vec<Joins> {
    match group {
        Group::Between(a, b) => permutations(b.len())
            .into_iter()
            .map(|perm| a.iter().zip(perm).map(|(&x, j)| (x, b[j])).collect())
            .collect(),
        Group::Loops(ports) => matchings(ports),
    }
}

fn permutations(k: usize) -> Vec<Vec<usize>> {
    if k == 0 {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for rest in permutations(k - 1) {
        for i in 0..k {
            let mut p = rest.clone();
            p.insert(i, k - 1);
            out.push(p);
        }
    }
    out.sort();
    out
}

fn matchings(ports: &[(usize, usize)]) -> Vec<Joins> {
    let Some((&first, rest)) = ports.split_first() else {
        return vec![Vec::new()];
    };
    let mut out = Vec::new();
    for i in 0..rest.len() {
        let mut left = rest.to_vec();
        let partner = left.remove(i);
        for mut m in matchings(&left) {
            m.insert(0, (first, partner));
            out.push(m);
        }
    }
    out
}

/// The number of candidates, saturating.
pub fn count(world: &World) -> u64 {
    groups(world)
        .iter()
        .map(|g| match g {
            Group::Between(a, _) => (1..=a.len() as u64).product::<u64>(),
            Group::Loops(p) => (1..p.len() as u64).step_by(2).product::<u64>(),
        })
        .fold(1u64, |a, b| a.saturating_mul(b))
}

/// Tries the re-pairings in order (W itself among them), at most `bound`;
/// a candidate not isomorphic to W that `accept` takes is a twin.
pub fn search(world: &World, bound: u64, accept: &mut dyn FnMut(&World) -> bool) -> Rejoin {
    let groups = groups(world);
    if count(world) > bound {
        return Rejoin::Stopped { candidates: 0 };
    }
    let choices: Vec<_> = groups.iter().map(pairings).collect();
    let mut pick = vec![0usize; choices.len()];
    let mut candidates = 0;
    loop {
        candidates += 1;
        let mut ports = world.to_ports();
        for (g, &i) in choices.iter().zip(&pick) {
            for &((u, p), (v, q)) in &g[i] {
                ports[u][p] = (v, q);
                ports[v][q] = (u, p);
            }
        }
        let w = World::from_ports(ports, world.start(), world.start_port())
            .expect("a re-pairing is a world");
        if isomorphic(&w, world).is_err() && accept(&w) {
            return Rejoin::Found {
                twin: w,
                candidates,
            };
        }
        // The next choice, odometer style, the last group fastest.
        let mut i = choices.len();
        loop {
            if i == 0 {
                return Rejoin::Exhausted { candidates };
            }
            i -= 1;
            pick[i] += 1;
            if pick[i] < choices[i].len() {
                break;
            }
            pick[i] = 0;
        }
    }
}
