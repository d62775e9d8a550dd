//! Building and validating worlds from ports, edge lists and rotations.

use super::World;

/// No world may have more vertices or edge ends than this; larger requests are
/// refused before anything is allocated.
pub const MAX_VERTICES: usize = 4_000_000;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BuildError {
    #[error("a world needs at least one vertex")]
    Empty,
    #[error("{what} {got} is too large: at most {max} are supported")]
    TooLarge {
        what: &'static str,
        got: usize,
        max: usize,
    },
    #[error("edge {edge} joins vertex {vertex}, but the world has {}", numbered(*n, "vertex", "vertices"))]
    MissingVertex {
        edge: usize,
        vertex: usize,
        n: usize,
    },
    #[error(
        "port {port} of vertex {vertex} points at {to_vertex}:{to_port}, which does not point back"
    )]
    Asymmetric {
        vertex: usize,
        port: usize,
        to_vertex: usize,
        to_port: usize,
    },
    #[error("the rotation lists {got} vertices but the world has {n}; give one list per vertex")]
    RotationCount { got: usize, n: usize },
    #[error("rotation[{vertex}] lists edge {edge}, which does not touch vertex {vertex}")]
    RotationBorrows { vertex: usize, edge: usize },
    #[error(
        "rotation[{vertex}] lists edge {edge} {}; the edge touches vertex {vertex} {}", times(*got), times(*want)
    )]
    RotationCountOfEdge {
        vertex: usize,
        edge: usize,
        got: usize,
        want: usize,
    },
    #[error(
        "rotation[{vertex}] misses edge {edge}; list every edge at the vertex once (a self-loop twice)"
    )]
    RotationMisses { vertex: usize, edge: usize },
    #[error("rotation[{vertex}] lists edge {edge}, but `edges` has {}", numbered(*m, "edge", "edges"))]
    RotationMissingEdge {
        vertex: usize,
        edge: usize,
        m: usize,
    },
    #[error(
        "positions list {got} points but the world has {n} vertices; give one (x, y) per vertex"
    )]
    PositionCount { got: usize, n: usize },
    #[error("position of vertex {vertex} is not a finite number; use finite coordinates")]
    NonFinite { vertex: usize },
    #[error(
        "position of vertex {vertex} is ({x:e}, {y:e}), beyond ±{MAX_COORD:e}, where distances overflow; scale the positions down (only their directions and ratios matter)"
    )]
    FarOut { vertex: usize, x: f64, y: f64 },
    #[error(
        "vertex {vertex}: edges {a} and {b} leave in the same direction, so the clockwise order is ambiguous; give an explicit `rotation`"
    )]
    Ambiguous { vertex: usize, a: usize, b: usize },
    #[error(
        "vertex {vertex}: edge {edge} joins two vertices at the same position, so it has no direction; give an explicit `rotation`"
    )]
    NoDirection { vertex: usize, edge: usize },
    #[error(
        "the world is not connected: vertex {vertex} cannot be reached from vertex 0; join it with an edge or remove it"
    )]
    Disconnected { vertex: usize },
    #[error(
        "edge {edge} is a self-loop at vertex {vertex}: positions cannot say where its two ends are; give an explicit `rotation`"
    )]
    SelfLoopNeedsRotation { vertex: usize, edge: usize },
    #[error("start vertex {start} is out of range: the world has {}", numbered(*n, "vertex", "vertices"))]
    StartOutOfRange { start: usize, n: usize },
    #[error("start_port {port} is out of range: the start vertex has degree {degree}{}", if *degree <= 1 { " (use 0)".to_string() } else { format!(" (use 0 to {})", degree - 1) })]
    StartPortOutOfRange { port: usize, degree: usize },
    #[error("`{field}` must be at least 1")]
    ZeroSize { field: &'static str },
    #[error(
        "an Embedded world needs `positions` or `rotation` (or both): without either the clockwise order of the doors is unknown"
    )]
    NoEmbedding,
    #[error("holes {got} is outside [0, 1): give the fraction of vertices to delete, e.g. 0.2")]
    HoleFraction { got: f64 },
    #[error(
        "holes {fraction} deletes {k} of the {n} vertices, leaving none; use a smaller fraction"
    )]
    AllDeleted { fraction: f64, k: usize, n: usize },
    #[error(
        "no connected lattice found in {attempts} draws of {k} holes (seed {seed}); use fewer holes, a smaller lattice or another seed"
    )]
    NoConnectedDraw {
        attempts: usize,
        k: usize,
        seed: u64,
    },
}

/// Not `Eq` because of the f64 fields, but no NaN ever reaches them unchecked.
impl Eq for BuildError {}

/// "3 vertices, numbered 0 to 2", "1 edge, numbered 0", "no edges".
fn numbered(k: usize, one: &str, many: &str) -> String {
    match k {
        0 => format!("no {many}"),
        1 => format!("1 {one}, numbered 0"),
        _ => format!("{k} {many}, numbered 0 to {}", k - 1),
    }
}

fn times(k: usize) -> String {
    match k {
        1 => "once".into(),
        2 => "twice".into(),
        _ => format!("{k} times"),
    }
}

pub(super) fn from_ports(
    ports: Vec<Vec<(usize, usize)>>,
    start: usize,
    start_port: usize,
) -> Result<World, BuildError> {
    let total: usize = ports.iter().map(Vec::len).sum();
    check_totals(ports.len(), total)?;
    let mut first = Vec::with_capacity(ports.len() + 1);
    let mut ends = Vec::with_capacity(total);
    first.push(0u32);
    for list in &ports {
        // Out-of-range ends stay out of range (u32::MAX), for from_flat to report.
        let narrow = |x: usize| u32::try_from(x).unwrap_or(u32::MAX);
        ends.extend(list.iter().map(|&(w, q)| (narrow(w), narrow(q))));
        first.push(ends.len() as u32);
    }
    from_flat(first, ends, start, start_port)
}

fn check_totals(n: usize, ends: usize) -> Result<(), BuildError> {
    if n == 0 {
        return Err(BuildError::Empty);
    }
    if n > MAX_VERTICES {
        return Err(BuildError::TooLarge {
            what: "vertex count",
            got: n,
            max: MAX_VERTICES,
        });
    }
    if ends > 2 * MAX_VERTICES {
        return Err(BuildError::TooLarge {
            what: "edge count",
            got: ends / 2,
            max: MAX_VERTICES,
        });
    }
    Ok(())
}

/// Validates and wraps the compact form: `first[v]..first[v + 1]` indexes the
/// ports of v in `ends`. Builders that know their size write this directly,
/// so a big lattice needs no per-vertex lists.
fn from_flat(
    first: Vec<u32>,
    ends: Vec<(u32, u32)>,
    start: usize,
    start_port: usize,
) -> Result<World, BuildError> {
    let n = first.len() - 1;
    let degree = |v: usize| (first[v + 1] - first[v]) as usize;
    for v in 0..n {
        for p in 0..degree(v) {
            let (w, q) = ends[first[v] as usize + p];
            let (w, q) = (w as usize, q as usize);
            let back = (w < n && q < degree(w)).then(|| ends[first[w] as usize + q]);
            if back != Some((v as u32, p as u32)) || (w, q) == (v, p) {
                return Err(BuildError::Asymmetric {
                    vertex: v,
                    port: p,
                    to_vertex: w,
                    to_port: q,
                });
            }
        }
    }
    if start >= n {
        return Err(BuildError::StartOutOfRange { start, n });
    }
    let d = degree(start);
    if (d > 0 && start_port >= d) || (d == 0 && start_port != 0) {
        return Err(BuildError::StartPortOutOfRange {
            port: start_port,
            degree: d,
        });
    }
    let world = World {
        first,
        ends,
        start,
        start_port,
    };
    if let Some(vertex) = unreachable_vertex(&world) {
        return Err(BuildError::Disconnected { vertex });
    }
    Ok(world)
}

/// Collects per-vertex port lists straight into the compact form.
fn flat(
    n: usize,
    ends_hint: usize,
    mut ports_of: impl FnMut(usize, &mut Vec<(u32, u32)>),
) -> (Vec<u32>, Vec<(u32, u32)>) {
    let mut first = Vec::with_capacity(n + 1);
    let mut ends = Vec::with_capacity(ends_hint);
    first.push(0);
    for v in 0..n {
        ports_of(v, &mut ends);
        first.push(ends.len() as u32);
    }
    (first, ends)
}

fn unreachable_vertex(world: &World) -> Option<usize> {
    let mut seen = vec![false; world.n()];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        for p in 0..world.degree(v) {
            let w = world.end(v, p).vertex;
            if !seen[w] {
                seen[w] = true;
                stack.push(w);
            }
        }
    }
    seen.iter().position(|s| !s)
}

/// Builds a world from an edge list and, per vertex, the clockwise list of the
/// indices of the edges at it (a self-loop's index appears twice).
pub fn from_rotation(
    n: usize,
    edges: &[(usize, usize)],
    rotation: &[Vec<usize>],
    start: usize,
    start_port: usize,
) -> Result<World, BuildError> {
    check_sizes(n, edges)?;
    if rotation.len() != n {
        return Err(BuildError::RotationCount {
            got: rotation.len(),
            n,
        });
    }
    // For each edge, the (vertex, port) of its two ends as the rotation places them.
    let mut placed: Vec<Vec<(usize, usize)>> = vec![Vec::with_capacity(2); edges.len()];
    for (v, list) in rotation.iter().enumerate() {
        for (p, &e) in list.iter().enumerate() {
            let Some(&(a, b)) = edges.get(e) else {
                return Err(BuildError::RotationMissingEdge {
                    vertex: v,
                    edge: e,
                    m: edges.len(),
                });
            };
            let want = usize::from(a == v) + usize::from(b == v);
            if want == 0 {
                return Err(BuildError::RotationBorrows { vertex: v, edge: e });
            }
            placed[e].push((v, p));
            let got = placed[e].iter().filter(|(w, _)| *w == v).count();
            if got > want {
                return Err(BuildError::RotationCountOfEdge {
                    vertex: v,
                    edge: e,
                    got,
                    want,
                });
            }
        }
    }
    for (e, &(a, b)) in edges.iter().enumerate() {
        for v in [a, b] {
            let want = usize::from(a == v) + usize::from(b == v);
            let got = placed[e].iter().filter(|(w, _)| *w == v).count();
            if got < want {
                return Err(BuildError::RotationMisses { vertex: v, edge: e });
            }
        }
    }
    let mut ports: Vec<Vec<(usize, usize)>> =
        rotation.iter().map(|l| vec![(0, 0); l.len()]).collect();
    for ends in &placed {
        let (x, y) = (ends[0], ends[1]);
        ports[x.0][x.1] = y;
        ports[y.0][y.1] = x;
    }
    from_ports(ports, start, start_port)
}

/// The rotation implied by positions: at each vertex, its edges in clockwise
/// order of direction (x east, y north), starting from north inclusive.
pub fn rotation_from_positions(
    positions: &[(f64, f64)],
    edges: &[(usize, usize)],
) -> Result<Vec<Vec<usize>>, BuildError> {
    let n = positions.len();
    check_sizes(n, edges)?;
    check_positions(positions)?;
    let mut at: Vec<Vec<(f64, usize)>> = vec![Vec::new(); n];
    for (e, &(a, b)) in edges.iter().enumerate() {
        if a == b {
            // A self-loop has no direction of its own: positions cannot place it.
            return Err(BuildError::SelfLoopNeedsRotation { vertex: a, edge: e });
        }
        for (v, w) in [(a, b), (b, a)] {
            let (dx, dy) = (
                positions[w].0 - positions[v].0,
                positions[w].1 - positions[v].1,
            );
            if dx == 0.0 && dy == 0.0 {
                return Err(BuildError::NoDirection { vertex: v, edge: e });
            }
            at[v].push((clockwise_from_north(dx, dy), e));
        }
    }
    let mut rotation = Vec::with_capacity(n);
    for (v, mut list) in at.into_iter().enumerate() {
        list.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        for pair in list.windows(2) {
            if pair[0].0 == pair[1].0 {
                return Err(BuildError::Ambiguous {
                    vertex: v,
                    a: pair[0].1,
                    b: pair[1].1,
                });
            }
        }
        rotation.push(list.into_iter().map(|(_, e)| e).collect());
    }
    Ok(rotation)
}

/// The clockwise angle from north, in [0, 2π).
fn clockwise_from_north(dx: f64, dy: f64) -> f64 {
    let angle = dx.atan2(dy);
    if angle < 0.0 {
        angle + std::f64::consts::TAU
    } else {
        angle
    }
}

fn check_sizes(n: usize, edges: &[(usize, usize)]) -> Result<(), BuildError> {
    if n == 0 {
        return Err(BuildError::Empty);
    }
    if n > MAX_VERTICES || edges.len() > MAX_VERTICES {
        return Err(BuildError::TooLarge {
            what: "a world of this many vertices or edges",
            got: n.max(edges.len()),
            max: MAX_VERTICES,
        });
    }
    for (edge, &(a, b)) in edges.iter().enumerate() {
        for vertex in [a, b] {
            if vertex >= n {
                return Err(BuildError::MissingVertex { edge, vertex, n });
            }
        }
    }
    Ok(())
}

/// The cycle C_n: port 0 of vertex i leads to i + 1, port 1 back to i - 1.
pub fn cycle(n: usize) -> Result<World, BuildError> {
    check_count("cycle length", n)?;
    let (first, ends) = flat(n, 2 * n, |i, ends| {
        ends.push((((i + 1) % n) as u32, 1));
        ends.push((((i + n - 1) % n) as u32, 0));
    });
    from_flat(first, ends, 0, 0)
}

/// A rows × cols lattice with the vertices in `present` kept (row-major,
/// row 0 north), ports clockwise from north; missing neighbours drop out of
/// the rotation. Starts at the first present vertex, port 0.
pub fn lattice(rows: usize, cols: usize, present: &[bool]) -> Result<World, BuildError> {
    let n = rows.saturating_mul(cols);
    check_count("lattice size rows × cols", n)?;
    check_grid_edges(rows, cols, false)?;
    if present.len() != n {
        return Err(BuildError::PositionCount {
            got: present.len(),
            n,
        });
    }
    let mut index = vec![usize::MAX; n];
    let mut count = 0;
    for (v, &keep) in present.iter().enumerate() {
        if keep {
            index[v] = count;
            count += 1;
        }
    }
    if count == 0 {
        return Err(BuildError::Empty);
    }
    let neighbour = |r: usize, c: usize, dir: usize| -> Option<usize> {
        let (nr, nc) = match dir {
            0 => (r.checked_sub(1)?, c),
            1 => (r, c + 1),
            2 => (r + 1, c),
            _ => (r, c.checked_sub(1)?),
        };
        (nr < rows && nc < cols && present[nr * cols + nc]).then_some(nr * cols + nc)
    };
    let kept: Vec<usize> = (0..n).filter(|&v| present[v]).collect();
    let (first, ends) = flat(count, 4 * count, |i, ends| {
        let v = kept[i];
        let (r, c) = (v / cols, v % cols);
        for dir in 0..4 {
            if let Some(w) = neighbour(r, c, dir) {
                // The port at w facing back: count w's present neighbours before
                // the opposite direction.
                let back = (dir + 2) % 4;
                let (wr, wc) = (w / cols, w % cols);
                let q = (0..back)
                    .filter(|&d| neighbour(wr, wc, d).is_some())
                    .count();
                ends.push((index[w] as u32, q as u32));
            }
        }
    });
    from_flat(first, ends, 0, 0)
}

fn check_count(what: &'static str, n: usize) -> Result<(), BuildError> {
    if n == 0 {
        return Err(BuildError::Empty);
    }
    if n > MAX_VERTICES {
        return Err(BuildError::TooLarge {
            what,
            got: n,
            max: MAX_VERTICES,
        });
    }
    Ok(())
}

/// A rows × cols torus: each vertex joined N, E, S, W with wrap-around, ports
/// clockwise from north. One row (or column) makes the N–S (W–E) edge a
/// self-loop; two rows make N and S parallel edges to the same neighbour.
pub fn torus(rows: usize, cols: usize) -> Result<World, BuildError> {
    let n = rows.checked_mul(cols).ok_or(BuildError::TooLarge {
        what: "torus size rows × cols",
        got: usize::MAX,
        max: MAX_VERTICES,
    })?;
    check_count("torus size rows × cols", n)?;
    check_grid_edges(rows, cols, true)?;
    let at = |r: usize, c: usize| ((r % rows) * cols + (c % cols)) as u32;
    let (first, ends) = flat(n, 4 * n, |v, ends| {
        let (r, c) = (v / cols, v % cols);
        // Port d faces direction d; the far end faces the opposite one.
        ends.extend([
            (at(r + rows - 1, c), 2),
            (at(r, c + 1), 3),
            (at(r + 1, c), 0),
            (at(r, c + cols - 1), 1),
        ]);
    });
    from_flat(first, ends, 0, 0)
}

/// A grid's corridors, counted before anything is allocated: a full
/// lattice has rows (cols − 1) + cols (rows − 1), a torus 2 rows cols.
pub fn check_grid_edges(rows: usize, cols: usize, wrap: bool) -> Result<(), BuildError> {
    let m = if wrap {
        rows.saturating_mul(cols).saturating_mul(2)
    } else {
        rows.saturating_mul(cols.saturating_sub(1))
            .saturating_add(cols.saturating_mul(rows.saturating_sub(1)))
    };
    if m > MAX_VERTICES {
        return Err(BuildError::TooLarge {
            what: "edge count",
            got: m,
            max: MAX_VERTICES,
        });
    }
    Ok(())
}

/// The largest coordinate a position may have. Differences and squared
/// lengths of coordinates up to this stay finite and exact enough, so layouts
/// and drawings never meet an infinity or NaN.
pub const MAX_COORD: f64 = 1e9;

/// Refuses positions that are not finite or lie beyond [`MAX_COORD`].
pub fn check_positions(positions: &[(f64, f64)]) -> Result<(), BuildError> {
    for (vertex, &(x, y)) in positions.iter().enumerate() {
        if !x.is_finite() || !y.is_finite() {
            return Err(BuildError::NonFinite { vertex });
        }
        if x.abs() > MAX_COORD || y.abs() > MAX_COORD {
            return Err(BuildError::FarOut { vertex, x, y });
        }
    }
    Ok(())
}
