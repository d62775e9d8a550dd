//! clew: how a robot maps an anonymous embedded graph with the help of a string
//! (Wang, Jenkin and Dymond, "Using a string to map the world").
//!
//! Dependencies run one way: `world` → `body` (the perception boundary) →
//! `algo` → `run` → `trace` → `tui` and `cli`. See `docs/ARCHITECTURE.md`.

pub mod algo;
pub mod body;
pub mod distinguish;
pub mod event;
pub mod exchange;
pub mod experiment;
pub mod export;
pub mod fsio;
pub mod iso;
pub mod layout;
pub mod mappable;
pub mod remote;
pub mod replay;
pub mod ron_text;
pub mod run;
pub mod scenario;
pub mod store;
pub mod text;
pub mod trace;
pub mod tui;
pub mod world;
