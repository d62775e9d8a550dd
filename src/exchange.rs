//! The JSON exchange form shared by exported worlds and robot maps
//! ([`crate::scenario::exchange`] holds the form itself): made from a
//! world or a map, and read as ports by the isomorphism checker.

pub use crate::scenario::exchange::{DoorEnd, Exchange, Vertex};

use crate::algo::Map;
use crate::iso::Ports;
use crate::world::World;

impl Exchange {
    pub fn from_world(world: &World) -> Exchange {
        Exchange::from_ports(world)
    }

    /// A robot's map: vertex 0 is the start, doors in the robot's numbering.
    pub fn from_map(map: &Map) -> Exchange {
        Exchange::from_ports(map)
    }

    fn from_ports(p: &impl Ports) -> Exchange {
        Exchange {
            start: p.start(),
            start_port: p.start_port(),
            vertices: (0..p.n())
                .map(|v| Vertex {
                    doors: (0..p.degree(v))
                        .map(|i| p.end(v, i).map(|(to, door)| DoorEnd { to, door }))
                        .collect(),
                })
                .collect(),
        }
    }
}

impl Ports for Exchange {
    fn n(&self) -> usize {
        self.vertices.len()
    }
    fn degree(&self, v: usize) -> usize {
        self.vertices.get(v).map_or(0, |x| x.doors.len())
    }
    fn end(&self, v: usize, p: usize) -> Option<(usize, usize)> {
        let d = (*self.vertices.get(v)?.doors.get(p)?)?;
        // Out-of-range ends read as unexplored, so a bad file cannot panic.
        (d.to < self.n() && d.door < self.degree(d.to)).then_some((d.to, d.door))
    }
    fn start(&self) -> usize {
        self.start
    }
    fn start_port(&self) -> usize {
        self.start_port
    }
}
