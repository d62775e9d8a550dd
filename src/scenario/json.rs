//! The exchange JSON (`clew scenario export --json`, `clew run --map-out`)
//! read as a scenario, so that an exported world or a finished robot's map
//! can be shown, run and stepped like a RON file. It becomes an `Embedded`
//! spec with an explicit rotation, which is what a trace records.

use super::exchange::Exchange;
use super::{ScenarioError, Spec, WorldSpec, export};
use std::path::Path;

/// Whether `text` is JSON rather than RON: a RON scenario begins with
/// `Scenario(` or `(`, never with a brace.
pub(super) fn looks_like_json(text: &str) -> bool {
    text.trim_start().starts_with('{')
}

/// Any JSON object, read for whether it has `vertices`, holding nothing
/// else of it (a `serde_json::Value` of a large file took gigabytes).
#[derive(serde::Deserialize)]
struct Probe {
    vertices: Option<serde::de::IgnoredAny>,
}

/// The scenario spec of exchange JSON text, named after the file.
pub(super) fn spec(text: &str, origin: &str) -> Result<Spec, ScenarioError> {
    let fail = |at, message: String| ScenarioError {
        origin: origin.to_string(),
        at,
        message,
    };
    let x = Exchange::read(text).map_err(|(at, e)| {
        // Well-formed JSON of another shape is most likely a scenario
        // written as JSON, not a damaged exchange file.
        let other = serde_json::from_str::<Probe>(text).is_ok_and(|p| p.vertices.is_none());
        if other {
            fail(
                Some((1, 1)),
                "expected `Scenario(...)` here; scenario files are RON, e.g. `Scenario(name: \"ring\", world: Cycle(n: 6))`, and JSON is read only in the exchange form (`start`, `start_port`, `vertices`)".into(),
            )
        } else {
            fail(at, e)
        }
    })?;
    for (v, vertex) in x.vertices.iter().enumerate() {
        if let Some(p) = vertex.doors.iter().position(Option::is_none) {
            return Err(fail(
                super::exchange::vertex_at(text, v),
                format!(
                    "vertex {v} door {p} is unexplored (`null`): a world has every door explored; this is a partial map, which cannot be a world"
                ),
            ));
        }
    }
    let doors = &x.vertices;
    let (edges, rotation) = export::edges_and_rotation(
        doors.len(),
        |v| doors[v].doors.len(),
        |v, p| {
            let d = doors[v].doors[p].expect("no door is open");
            (d.to, d.door)
        },
    );
    let name = Path::new(origin).file_stem().map_or_else(
        || "exchange".to_string(),
        |s| s.to_string_lossy().into_owned(),
    );
    Ok(Spec {
        name,
        description: Some(format!("read from the exchange JSON {origin}")),
        world: WorldSpec::Embedded {
            positions: None,
            edges,
            rotation: Some(rotation),
        },
        start: x.start,
        start_port: x.start_port,
    })
}
