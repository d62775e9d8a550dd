//! Positions for the robot's map S, the Tab view. S only grows (a vertex is
//! added, or two open doors are joined, at each augmentation), so the layout
//! is computed augmentation by augmentation, each from the one before: a
//! vertex once placed moves little. The chain depends only on the run, never
//! on how the user stepped through it, so a step always looks the same.

use crate::event::Event;
use crate::layout::map::{MapLayout, Rotation, square_up};
use crate::replay::Timeline;
use std::rc::Rc;

type P = (f64, f64);

/// Above this many vertices the chain's per-augmentation positions would
/// take too much memory; the map is then laid out on its own at each call.
const CHAIN_MAX_VERTICES: usize = 1_000;

/// One augmentation's picture: positions and the stub end of every door.
#[derive(Clone, Debug, Default)]
pub struct Placed {
    pub pos: Vec<P>,
    /// `stubs[v][door]`: where an open door's stub ends.
    pub stubs: Vec<Vec<P>>,
}

impl Placed {
    pub fn positions(&self) -> &[P] {
        &self.pos
    }

    pub fn stub(&self, v: usize, door: usize) -> P {
        self.stubs
            .get(v)
            .and_then(|s| s.get(door))
            .copied()
            .unwrap_or_else(|| self.pos.get(v).copied().unwrap_or((0.0, 0.0)))
    }
}

/// The chain of layouts so far.
#[derive(Default)]
pub struct MapView {
    layout: MapLayout,
    rot: Rotation,
    /// The last Explore's e, which the next augmentation joins.
    e: Option<(usize, usize)>,
    /// Events of the timeline read so far.
    read: usize,
    /// `frames[i]`: the picture after i augmentations.
    frames: Vec<Rc<Placed>>,
    /// Beyond the chain: the last picture made another way, and after how
    /// many augmentations.
    other: Option<(usize, Rc<Placed>)>,
    /// The map outgrew the chain.
    too_big: bool,
}

impl MapView {
    /// The picture after `augmentations` augmentations of the timeline's run.
    /// For a map too large for the chain, `otherwise` draws it (once per
    /// augmentation count).
    pub fn placed(
        &mut self,
        timeline: &Timeline,
        augmentations: usize,
        otherwise: impl FnOnce() -> Placed,
    ) -> Rc<Placed> {
        if self.frames.is_empty() {
            let degree = timeline.at(0).map().degree(0);
            self.rot = vec![vec![None; degree]];
            self.push();
        }
        let events = timeline.events();
        while !self.too_big && self.frames.len() <= augmentations && self.read < events.len() {
            match &events.get(self.read) {
                Event::Explore { e } => self.e = Some((e.v as usize, e.door as usize)),
                Event::NonLoop { degree } => {
                    if let Some((v, d)) = self.e.take() {
                        let w = self.rot.len();
                        let mut doors = vec![None; *degree as usize];
                        if let Some(first) = doors.first_mut() {
                            *first = Some((v, d));
                        }
                        self.rot.push(doors);
                        self.rot[v][d] = Some((w, 0));
                    }
                    self.push();
                }
                Event::Loop { e, other } => {
                    let (a, b) = (
                        (e.v as usize, e.door as usize),
                        (other.v as usize, other.door as usize),
                    );
                    self.rot[a.0][a.1] = Some(b);
                    self.rot[b.0][b.1] = Some(a);
                    self.e = None;
                    self.push();
                }
                _ => {}
            }
            self.read += 1;
        }
        if self.too_big {
            return match &self.other {
                Some((at, p)) if *at == augmentations => Rc::clone(p),
                _ => {
                    let p = Rc::new(otherwise());
                    self.other = Some((augmentations, Rc::clone(&p)));
                    p
                }
            };
        }
        let i = augmentations.min(self.frames.len() - 1);
        Rc::clone(&self.frames[i])
    }

    fn push(&mut self) {
        if self.rot.len() > CHAIN_MAX_VERTICES {
            self.too_big = true;
            self.frames = Vec::new();
            return;
        }
        let pos = self.layout.update(&self.rot).to_vec();
        let stubs: Vec<Vec<P>> = self
            .rot
            .iter()
            .enumerate()
            .map(|(v, doors)| (0..doors.len()).map(|d| self.layout.stub(v, d)).collect())
            .collect();
        let turn = square_up(&self.rot, &pos);
        self.frames.push(Rc::new(Placed {
            pos: pos.iter().map(|&p| turn(p)).collect(),
            stubs: stubs
                .iter()
                .map(|s| s.iter().map(|&p| turn(p)).collect())
                .collect(),
        }));
    }
}
