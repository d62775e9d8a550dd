//! Exports for teaching: SVG frames of a run (no terminal code here).

pub mod map;
pub mod svg;

use crate::replay::Timeline;

/// Which positions (events applied) an export draws: just after each
/// augmentation, or with `every = Some(n)` the steps 0, n, 2n, … and the
/// last step. Step k is the stepper's: just before crossing k + 1.
pub fn frames(timeline: &Timeline, every: Option<usize>) -> Vec<usize> {
    match every {
        None => timeline
            .events()
            .iter(0..timeline.len())
            .enumerate()
            .filter(|(_, e)| e.is_augmentation())
            .map(|(i, _)| i + 1)
            .collect(),
        Some(n) => {
            let n = n.max(1);
            let total = timeline.crossing_count();
            let step = |k: usize| {
                if k < total {
                    timeline.events_through_crossing(k + 1) - 1
                } else {
                    timeline.len()
                }
            };
            let mut out: Vec<usize> = (0..=total).step_by(n).map(step).collect();
            if !total.is_multiple_of(n) {
                out.push(step(total));
            }
            out
        }
    }
}
