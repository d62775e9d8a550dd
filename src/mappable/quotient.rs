//! The minimal automaton of a world as a robot with a fixed marker sees it.
//!
//! A robot's experience is fixed by its state (vertex, entry port); with a
//! fixed marker it senses the degree and whether the marker is here. The
//! stable partition of these 2m states ([`Refinement::marked`]) is the
//! minimal automaton Q. Two facts about Q drive the twin search:
//!
//! - Q keeps the world's two local operations. Turning the entry port by
//!   one, (v, p) ↦ (v, p + 1), and crossing, (v, p) ↦ the far end of port p,
//!   both respect the classes (if (v, p) and (v', p') are alike, door i + 1
//!   of one and door i + 1 of the other are alike, and so are their far
//!   ends). So Q has `rot` (a permutation whose orbits are "kinds of room")
//!   and `sigma` (an involution: crossing twice comes back), and the door-i
//!   successor is sigma ∘ rot^i. A world W' whose ports are labelled by
//!   classes so that rot, sigma, degree and mark are kept is
//!   indistinguishable from W from any two states with one label: the
//!   labelling turns every walk in W' into the same walk in Q.
//! - Every class has the same number of states, the fibre N: rot and sigma
//!   are bijections of the states that map a class into one class, and they
//!   are invertible (rot^d = 1, sigma^2 = 1), so they map a class onto a
//!   class of the same size; Q is connected, so all sizes agree. In W the
//!   marked classes hold exactly the d0 states of the start, so N is d0
//!   over the number of marked classes. The same holds in any W' with one
//!   marked vertex that maps onto Q: same N, so W' has W's 2m states, W's
//!   n and W's degree sequence. The search for a twin is finite, and
//!   complete when it runs to its end.

use crate::distinguish::{Mark, Refinement, StartError};
use crate::world::World;

/// Q for a world with m ≥ 1, the marker at the start.
#[derive(Clone, Debug)]
pub struct Quotient {
    /// The class of each state of W, indexed by [`World::port_index`].
    pub class: Vec<u32>,
    /// Per class: the degree sensed.
    pub degree: Vec<usize>,
    /// Per class: whether the marker is sensed.
    pub marked: Vec<bool>,
    /// Per class: the class of the same room entered one port further on.
    pub rot: Vec<u32>,
    /// Per class: the class of the far end (crossing door 0).
    pub sigma: Vec<u32>,
    /// States per class, the same for every class (see the module note).
    pub fibre: usize,
    /// The class of the start state (start vertex, start port).
    pub start: u32,
}

impl Quotient {
    /// Refines W's states with the marker at the start. `None` for a world
    /// with no edge (one room: there is nothing to tell apart).
    pub fn of(world: &World) -> Result<Option<Quotient>, StartError> {
        if world.m() == 0 {
            return Ok(None);
        }
        // The refinement compares two worlds; the second, one bare vertex,
        // costs one state and shares no class with a room that has doors.
        let bare = World::from_ports(vec![vec![]], 0, 0).expect("one vertex is a world");
        let r = Refinement::marked(world, &bare, [Some(Mark::Vertex(world.start())), None])?;
        // Class ids dense over W's states, in order of first appearance.
        let mut dense = vec![u32::MAX; r.classes()];
        let mut next = 0u32;
        let mut class = Vec::with_capacity(2 * world.m());
        for v in 0..world.n() {
            for p in 0..world.degree(v) {
                let c = r.class_of(r.state_at(0, v, p)) as usize;
                if dense[c] == u32::MAX {
                    dense[c] = next;
                    next += 1;
                }
                class.push(dense[c]);
            }
        }
        let k = next as usize;
        let mut q = Quotient {
            degree: vec![0; k],
            marked: vec![false; k],
            rot: vec![0; k],
            sigma: vec![0; k],
            fibre: 0,
            start: class[world.port_index(world.start(), world.start_port())],
            class,
        };
        let mut size = vec![0usize; k];
        for v in 0..world.n() {
            let d = world.degree(v);
            for p in 0..d {
                let c = q.class[world.port_index(v, p)] as usize;
                let end = world.end(v, p);
                size[c] += 1;
                q.degree[c] = d;
                q.marked[c] = v == world.start();
                q.rot[c] = q.class[world.port_index(v, (p + 1) % d)];
                q.sigma[c] = q.class[world.port_index(end.vertex, end.port)];
            }
        }
        q.fibre = size[0];
        debug_assert!(
            size.iter().all(|&s| s == q.fibre),
            "fibres differ: {size:?}"
        );
        Ok(Some(q))
    }

    /// How many classes Q has.
    pub fn classes(&self) -> usize {
        self.degree.len()
    }

    /// Minimal: every state of W is told apart from every other (fibre 1).
    /// Then every world indistinguishable from W covers W, and a cover with
    /// one marked vertex is W: no twin exists.
    pub fn minimal(&self) -> bool {
        self.fibre == 1
    }
}
