//! From a parsed [`Spec`] to a built world, and from a build error back to the
//! field of the spec it is about.

use super::{Holes, Scenario, Spec, WorldSpec};
use crate::world::{self, BuildError, MAX_VERTICES};
use std::sync::Arc;

pub(super) fn build(spec: &Spec) -> Result<Scenario, BuildError> {
    let (world, positions) = match &spec.world {
        &WorldSpec::Cycle { n } => {
            if n == 0 {
                return Err(BuildError::ZeroSize { field: "n" });
            }
            let w = world::cycle(n)?;
            // Vertex i on a unit circle, 2πi/n clockwise from north.
            let pts = (0..n)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / n as f64;
                    // Rounded so exported files read well; + 0.0 turns −0 into 0.
                    let r = |x: f64| (x * 1e6).round() / 1e6 + 0.0;
                    (r(a.sin()), r(a.cos()))
                })
                .collect();
            (w, Some(pts))
        }
        &WorldSpec::Lattice {
            rows,
            cols,
            holes,
            seed,
        } => {
            check_grid(rows, cols)?;
            world::check_grid_edges(rows, cols, false)?;
            let holes = Holes::draw(rows, cols, holes.unwrap_or(0.0), seed.unwrap_or(0))?;
            let w = world::lattice(rows, cols, holes.present())?;
            (w, Some(grid_points(cols, holes.present())))
        }
        &WorldSpec::Torus { rows, cols } => {
            check_grid(rows, cols)?;
            world::check_grid_edges(rows, cols, true)?;
            let w = world::torus(rows, cols)?;
            (w, Some(grid_points(cols, &vec![true; rows * cols])))
        }
        WorldSpec::Embedded {
            positions,
            edges,
            rotation,
        } => {
            if let Some(p) = positions {
                world::check_positions(p)?;
            }
            let rotation = match (positions, rotation) {
                (_, Some(r)) => {
                    if let Some(p) = positions.as_ref().filter(|p| p.len() != r.len()) {
                        return Err(BuildError::PositionCount {
                            got: p.len(),
                            n: r.len(),
                        });
                    }
                    r.clone()
                }
                (Some(p), None) => world::rotation_from_positions(p, edges)?,
                (None, None) => return Err(BuildError::NoEmbedding),
            };
            let w = world::from_rotation(rotation.len(), edges, &rotation, 0, 0)?;
            (w, positions.clone())
        }
    };
    let world = world.with_start(spec.start, spec.start_port)?;
    Ok(Scenario {
        spec: spec.clone(),
        world: Arc::new(world),
        positions,
    })
}

fn check_grid(rows: usize, cols: usize) -> Result<(), BuildError> {
    if rows == 0 {
        return Err(BuildError::ZeroSize { field: "rows" });
    }
    if cols == 0 {
        return Err(BuildError::ZeroSize { field: "cols" });
    }
    match rows.checked_mul(cols) {
        Some(n) if n <= MAX_VERTICES => Ok(()),
        _ => Err(BuildError::TooLarge {
            what: "rows × cols",
            got: rows.saturating_mul(cols),
            max: MAX_VERTICES,
        }),
    }
}

/// Cell (r, c) drawn at x = c, y = −r (row 0 north), for the cells kept.
fn grid_points(cols: usize, present: &[bool]) -> Vec<(f64, f64)> {
    (0..present.len())
        .filter(|&v| present[v])
        .map(|v| ((v % cols) as f64, 0.0 - (v / cols) as f64))
        .collect()
}

/// The spec field an error is about: `key` to find it in the text, `path` to
/// name it in the message.
pub(super) struct Field {
    pub key: &'static str,
    pub path: String,
}

pub(super) fn field_of(e: &BuildError, spec: &Spec) -> Field {
    use BuildError as B;
    let key: &'static str = match e {
        B::ZeroSize { field } => field,
        B::Empty => match spec.world {
            WorldSpec::Cycle { .. } => "n",
            WorldSpec::Lattice { .. } | WorldSpec::Torus { .. } => "rows",
            WorldSpec::Embedded { .. } => "world",
        },
        B::MissingVertex { .. } | B::Disconnected { .. } => "edges",
        B::RotationCount { .. }
        | B::RotationBorrows { .. }
        | B::RotationCountOfEdge { .. }
        | B::RotationMisses { .. }
        | B::RotationMissingEdge { .. } => "rotation",
        B::PositionCount { .. }
        | B::NonFinite { .. }
        | B::FarOut { .. }
        | B::Ambiguous { .. }
        | B::NoDirection { .. }
        | B::SelfLoopNeedsRotation { .. } => "positions",
        B::StartOutOfRange { .. } => "start",
        B::StartPortOutOfRange { .. } => "start_port",
        B::HoleFraction { .. } | B::AllDeleted { .. } | B::NoConnectedDraw { .. } => "holes",
        B::TooLarge { .. } | B::NoEmbedding | B::Asymmetric { .. } => "world",
    };
    let path = match key {
        "world" | "start" | "start_port" => key.to_string(),
        _ => format!("world.{key}"),
    };
    Field { key, path }
}
