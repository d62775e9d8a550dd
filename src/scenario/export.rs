//! Writing scenarios back as RON: as given, or spelled out as an explicit
//! `Embedded` world (edges and rotation) that rebuilds the very same world.

use super::{Scenario, Spec, WorldSpec};

/// The scenario as an `Embedded` spec with an explicit rotation: edge k joins
/// the k-th port pair in (vertex, port) order, and `rotation[v][p]` is the
/// edge at port p of v. Building it gives a world equal to `scenario.world`,
/// so a generated lattice can be edited by hand.
pub fn embedded_spec(scenario: &Scenario) -> Spec {
    let world = &scenario.world;
    let (edges, rotation) = edges_and_rotation(
        world.n(),
        |v| world.degree(v),
        |v, p| {
            let e = world.end(v, p);
            (e.vertex, e.port)
        },
    );
    Spec {
        name: scenario.spec.name.clone(),
        description: scenario.spec.description.clone(),
        world: WorldSpec::Embedded {
            positions: scenario.positions.clone(),
            edges,
            rotation: Some(rotation),
        },
        start: scenario.world.start(),
        start_port: scenario.world.start_port(),
    }
}

/// Edge k joins the k-th port pair in (vertex, port) order, and
/// `rotation[v][p]` is the edge at port p of v, for `n` vertices whose port
/// p of v leads to `end(v, p)` (a world's, or an exchange's without an open
/// door).
pub(super) fn edges_and_rotation(
    n: usize,
    degree: impl Fn(usize) -> usize,
    end: impl Fn(usize, usize) -> (usize, usize),
) -> (Vec<(usize, usize)>, Vec<Vec<usize>>) {
    let mut edges = Vec::new();
    let mut rotation: Vec<Vec<usize>> = (0..n).map(|v| vec![usize::MAX; degree(v)]).collect();
    for v in 0..n {
        for p in 0..rotation[v].len() {
            if rotation[v][p] != usize::MAX {
                continue;
            }
            let (w, q) = end(v, p);
            rotation[v][p] = edges.len();
            rotation[w][q] = edges.len();
            edges.push((v, w));
        }
    }
    (edges, rotation)
}

/// Pretty RON, with the struct name, ending in a newline; the same spec gives
/// the same bytes.
pub fn to_ron(spec: &Spec) -> String {
    let mut config = ron::ser::PrettyConfig::new()
        .struct_names(true)
        .compact_arrays(true)
        .indentor("    ".to_string());
    // Generated forms fit on one line; an embedding's lists get a line each.
    if !matches!(spec.world, WorldSpec::Embedded { .. }) {
        config = config.depth_limit(1);
    }
    let mut text = ron::ser::to_string_pretty(spec, config).expect("a spec serialises");
    text.push('\n');
    text
}
