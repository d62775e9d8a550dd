//! Scenario files (RON): the world, its start, and how to draw it. The
//! exchange JSON that `scenario export --json` and `run --map-out` write is
//! read too ([`json`]).
//!
//! [`parse`] and [`load`] turn text into a built [`Scenario`] or a one-line
//! [`ScenarioError`] naming the file, the line and column where known, and
//! what to change. No input panics, and sizes are checked before anything
//! large is allocated.

mod bounded;
mod build;
pub mod exchange;
mod export;
mod holes;
mod json;
mod locate;
pub mod planar_code;
mod ron_error;

pub use export::{embedded_spec, to_ron};
pub use holes::{Holes, chacha_below, max_attempts};

use crate::world::World;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// A scenario file as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "Scenario")]
pub struct Spec {
    pub name: String,
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        serialize_with = "bare"
    )]
    pub description: Option<String>,
    pub world: WorldSpec,
    #[serde(default, skip_serializing_if = "is_zero")]
    pub start: usize,
    #[serde(default, skip_serializing_if = "is_zero")]
    pub start_port: usize,
}

/// The world forms a scenario may use.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum WorldSpec {
    /// C_n: port 0 of vertex i leads to i + 1, port 1 back to i − 1.
    Cycle { n: usize },
    /// A rows × cols lattice, ports N, E, S, W, with a fraction of vertices
    /// deleted at random under `seed` (MODEL.md §6).
    Lattice {
        rows: usize,
        cols: usize,
        #[serde(
            default,
            skip_serializing_if = "Option::is_none",
            serialize_with = "bare"
        )]
        holes: Option<f64>,
        #[serde(
            default,
            skip_serializing_if = "Option::is_none",
            serialize_with = "bare"
        )]
        seed: Option<u64>,
    },
    /// A rows × cols lattice whose edges wrap around, ports N, E, S, W.
    Torus { rows: usize, cols: usize },
    /// Any embedded multigraph: edges, and positions and/or a rotation.
    Embedded {
        #[serde(
            default,
            skip_serializing_if = "Option::is_none",
            serialize_with = "bare"
        )]
        positions: Option<Vec<(f64, f64)>>,
        edges: Vec<(usize, usize)>,
        #[serde(
            default,
            skip_serializing_if = "Option::is_none",
            serialize_with = "bare"
        )]
        rotation: Option<Vec<Vec<usize>>>,
    },
}

/// Writes `Some(x)` as plain `x`, which IMPLICIT_SOME reads back; `None` is
/// skipped before this is called.
fn bare<S: serde::Serializer, T: Serialize>(v: &Option<T>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(x) => x.serialize(s),
        None => s.serialize_none(),
    }
}

fn is_zero(x: &usize) -> bool {
    *x == 0
}

/// A built scenario: the world, and positions for drawing it when known.
#[derive(Clone, Debug)]
pub struct Scenario {
    pub spec: Spec,
    pub world: Arc<World>,
    /// Drawing positions per world vertex (x east, y north), when the
    /// scenario implies them: lattice cells, cycle points, given positions.
    pub positions: Option<Vec<(f64, f64)>>,
}

/// A scenario that cannot be used, with where and what to change.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{origin}{}: {message}", at.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default())]
pub struct ScenarioError {
    pub origin: String,
    /// Line and column, where known.
    pub at: Option<(usize, usize)>,
    pub message: String,
}

impl Spec {
    /// Builds the world the spec describes.
    pub fn build(&self) -> Result<Scenario, crate::world::BuildError> {
        build::build(self)
    }
}

/// The scenario the stepper opens with no arguments: a 6 × 6 lattice with
/// 20% holes (`scenarios/default.ron`).
pub const BUILTIN: &str = include_str!("../../scenarios/default.ron");

/// [`BUILTIN`], built.
pub fn builtin() -> Scenario {
    parse(BUILTIN, "scenarios/default.ron").expect("the built-in scenario is valid")
}

/// Parses scenario text; `origin` names it in errors (usually the path).
pub fn parse(text: &str, origin: &str) -> Result<Scenario, ScenarioError> {
    let fail = |at, message: String| ScenarioError {
        origin: origin.to_string(),
        at,
        message,
    };
    if text.trim().is_empty() {
        return Err(fail(
            None,
            "the file is empty; a scenario looks like `Scenario(name: \"ring\", world: Cycle(n: 6))`"
                .into(),
        ));
    }
    if let Some(at) = binary_at(text) {
        return Err(fail(
            Some(at),
            "this is not a text file (control bytes); a scenario is RON text".into(),
        ));
    }
    if json::looks_like_json(text) {
        let spec = json::spec(text, origin)?;
        return spec.build().map_err(|e| fail(None, e.to_string()));
    }
    let spec: Spec = ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .from_str(text)
        .map_err(|e| {
            let (line, col) = (e.span.start.line, e.span.start.col);
            fail(
                Some((line, col)),
                ron_error::explain(&e.code, text.split_at(offset_of(text, line, col))),
            )
        })?;
    spec.build().map_err(|e| {
        let field = build::field_of(&e, &spec);
        fail(
            locate::field(text, field.key),
            format!("{}: {e}", field.path),
        )
    })
}

/// The byte offset of a 1-based line and column (in characters).
fn offset_of(text: &str, line: usize, col: usize) -> usize {
    let Some(l) = text.split_inclusive('\n').nth(line.saturating_sub(1)) else {
        return text.len();
    };
    let start = l.as_ptr() as usize - text.as_ptr() as usize;
    start
        + l.char_indices()
            .nth(col.saturating_sub(1))
            .map_or(l.len(), |(i, _)| i)
}

/// Where the first control byte (other than tab, newline, carriage return)
/// is, as line and column.
fn binary_at(text: &str) -> Option<(usize, usize)> {
    let i = text.find(|c: char| c.is_control() && !matches!(c, '\t' | '\n' | '\r'))?;
    let before = &text[..i];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    Some((line, col))
}

/// The largest scenario file read. Even a world of MAX_VERTICES written out
/// by hand is far smaller.
pub const MAX_BYTES: u64 = 256 << 20;

/// Reads and parses a scenario file (or a pipe, such as /dev/stdin).
pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
    let origin = crate::text::path(path);
    let fail = |message: String| ScenarioError {
        origin: origin.clone(),
        at: None,
        message,
    };
    if path.is_dir() {
        return Err(fail("is a directory; give a scenario file (.ron)".into()));
    }
    let bytes = crate::fsio::read_limited(path, MAX_BYTES).map_err(fail)?;
    if bytes.starts_with(planar_code::HEADER_PREFIX) {
        return Err(fail(format!(
            "this is a planar_code file; convert it first with `clew scenario import {origin} --out DIR`"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        fail(format!(
            "not a text file (invalid UTF-8 at byte {}); a scenario is RON text",
            e.utf8_error().valid_up_to()
        ))
    })?;
    parse(&text, &origin)
}
