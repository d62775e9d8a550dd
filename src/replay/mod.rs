//! The replay engine: the observer state at any step of a run, live or
//! saved, with fast seeking by checkpoints. No terminal code here.

mod describe;
mod events;
mod narrate;
mod observer;
pub mod pseudocode;
pub mod reading;
mod steps;
mod timeline;

pub use describe::{count, describe};
pub use events::{EventSeq, Events, Prefix};
pub use narrate::{narrate, narrate_for};
pub use observer::{Activity, Contradiction, Hypothesis, Observer, Verdict};
pub use steps::Steps;
pub use timeline::Timeline;
