//! What the world pane shows, before it is drawn: vertices with their glyphs
//! and labels, edges with what lies on them. Both views fill one in, and both
//! renderers (the character grid and the braille canvas) draw it, so the two
//! can never disagree about what an edge means.

use crate::algo::Door;
use crate::tui::app::App;
use crate::tui::style;
use ratatui::style::{Color, Style};

pub type P = (f64, f64);

/// What is known of an edge: the base line it is drawn with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// In S: both ends known, the edge explored (solid).
    Explored,
    /// A half-edge of U lies on it (dashed).
    Open,
    /// Neither end is in S (dotted, dim).
    Unknown,
}

/// How much of an edge the string covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    Whole,
    /// The part nearest this end of the edge (an ε string's pointing door).
    Near(usize),
}

#[derive(Clone, Debug)]
pub struct Edge {
    pub a: usize,
    pub b: usize,
    pub kind: Kind,
    pub string: Option<Part>,
    /// On the test path: walked already (true) or still ahead (false).
    pub test: Option<bool>,
    /// The edge e under exploration.
    pub e: bool,
    /// Among the edges joining the same two vertices (or the loops at one
    /// vertex): this one's index and how many there are.
    pub bundle: (usize, usize),
    /// Drawn bent, because a straight line would run through another vertex
    /// (a torus's wrap-around edge along its row).
    pub bent: bool,
}

/// An open door of the robot's map drawn as a short stub toward `to`.
#[derive(Clone, Debug)]
pub struct Stub {
    pub v: usize,
    pub to: P,
    /// The door is e, taken from U.
    pub e: bool,
}

#[derive(Clone, Debug)]
pub struct Vertex {
    pub at: P,
    pub glyph: &'static str,
    pub style: Style,
    /// The map number (drawn `v17`) when the vertex is in S.
    pub number: Option<usize>,
    /// A word the label carries before the number (`h'`, `v_u`), drawn in
    /// the mark's colour.
    pub role: Option<(&'static str, Color)>,
}

pub struct Scene {
    pub vertices: Vec<Vertex>,
    pub edges: Vec<Edge>,
    pub stubs: Vec<Stub>,
    /// Where the robot is drawn, when the view can say.
    pub robot: Option<P>,
    /// A typical edge length, for the sizes of loops and bends.
    pub unit: f64,
    /// The grid the scene lies on, when already known (the world's never
    /// changes, so the stepper works it out once).
    pub grid: Option<Option<(f64, f64)>>,
}

/// Numbers the edges of each bundle: parallel edges between one pair of
/// vertices, or the loops at one vertex, so that each is drawn apart.
/// Maps larger than this are not checked for edges through vertices on
/// every frame (the check is quadratic).
const BENT_CHECK_MAX: usize = 400;

/// For each edge (a, b), whether its straight line passes close to a vertex
/// other than its ends, so that it would read as two edges.
pub fn through_vertex(pos: &[P], edges: &[(usize, usize)], unit: f64) -> Vec<bool> {
    let near = 0.15 * unit;
    edges
        .iter()
        .map(|&(a, b)| {
            if a == b {
                return false;
            }
            let (p, q) = (pos[a], pos[b]);
            let (dx, dy) = (q.0 - p.0, q.1 - p.1);
            let len2 = dx * dx + dy * dy;
            if len2 <= 0.0 {
                return false;
            }
            pos.iter().enumerate().any(|(c, &r)| {
                if c == a || c == b {
                    return false;
                }
                let t = ((r.0 - p.0) * dx + (r.1 - p.1) * dy) / len2;
                if !(0.0..=1.0).contains(&t) {
                    return false;
                }
                let (x, y) = (p.0 + t * dx - r.0, p.1 + t * dy - r.1);
                x * x + y * y < near * near
            })
        })
        .collect()
}

fn mark(vertices: &mut [Vertex], v: usize, glyph: &'static str, color: Color) {
    vertices[v].glyph = glyph;
    vertices[v].style = style::bold().fg(color);
}

fn bundle(edges: &mut [Edge]) {
    let mut order: Vec<usize> = (0..edges.len()).collect();
    let key = |e: &Edge| (e.a.min(e.b), e.a.max(e.b));
    order.sort_by_key(|&i| key(&edges[i]));
    let mut i = 0;
    while i < order.len() {
        let k = key(&edges[order[i]]);
        let j = order[i..]
            .iter()
            .position(|&x| key(&edges[x]) != k)
            .map_or(order.len(), |d| i + d);
        for (n, &x) in order[i..j].iter().enumerate() {
            edges[x].bundle = (n, j - i);
        }
        i = j;
    }
}

/// The world at its positions with what the robot has done on it.
pub fn truth(app: &App) -> Scene {
    let obs = app.observer();
    let world = obs.world();
    let body = obs.body();
    let pos = &app.positions;
    let (explored, known) = obs.explored_on_world();
    let map = obs.map();
    // World ports that are half-edges of U (or e), and map numbers.
    let mut open = vec![false; 2 * world.m()];
    let mut number = vec![None; world.n()];
    for s in 0..map.n() {
        number[obs.image()[s].0] = Some(s);
        for (i, d) in map.doors(s).enumerate() {
            if !matches!(d, Door::To(_)) {
                let (w, p) = obs.world_port(s, i);
                open[world.port_index(w, p)] = true;
            }
        }
    }
    // The edge through each port.
    let mut edge_of = vec![0usize; 2 * world.m()];
    let mut edges = Vec::with_capacity(world.m());
    for (v, p, end) in world.edges() {
        let (i, j) = (
            world.port_index(v, p),
            world.port_index(end.vertex, end.port),
        );
        edge_of[i] = edges.len();
        edge_of[j] = edges.len();
        let kind = if explored[i] || explored[j] {
            Kind::Explored
        } else if open[i] || open[j] {
            Kind::Open
        } else {
            Kind::Unknown
        };
        edges.push(Edge {
            a: v,
            b: end.vertex,
            kind,
            string: None,
            test: None,
            e: false,
            bundle: (0, 1),
            bent: false,
        });
    }
    bundle(&mut edges);
    for (e, &bent) in edges.iter_mut().zip(app.bent_edges()) {
        e.bent = bent;
    }
    let act = obs.activity();
    if let (Some(h), Some(t)) = (&act.hypothesis, crate::tui::reading::test_path(app)) {
        let (mut at, mut reference) = t.start;
        for (i, &door) in t.crossings.iter().enumerate() {
            let d = world.degree(at);
            if door as usize >= d {
                break;
            }
            let p = (reference + door as usize) % d;
            let end = world.end(at, p);
            let walked = (i as u32) < h.progress;
            let e = &mut edges[edge_of[world.port_index(at, p)]];
            e.test = Some(e.test.unwrap_or(false) || walked);
            at = end.vertex;
            reference = end.port;
        }
    }
    if let Some(e) = act.e {
        let (w, p) = obs.world_port(e.v as usize, e.door as usize);
        edges[edge_of[world.port_index(w, p)]].e = true;
    }
    let string = body.string();
    for s in string.laid() {
        edges[edge_of[world.port_index(s.from().0, s.from().1)]].string = Some(Part::Whole);
    }
    if let Some((v, Some(port))) = string.tied() {
        let e = &mut edges[edge_of[world.port_index(v, port)]];
        if e.string.is_none() {
            e.string = Some(Part::Near(v));
        }
    }

    let mut vertices: Vec<Vertex> = (0..world.n())
        .map(|v| Vertex {
            at: pos[v],
            glyph: if known[v] { "●" } else { "○" },
            style: if known[v] { Style::new() } else { style::dim() },
            number: number[v],
            role: None,
        })
        .collect();
    for k in string.knots() {
        mark(&mut vertices, k.vertex, "*", style::STRING);
    }
    if let Some(v) = act.visiting {
        mark(&mut vertices, obs.image()[v as usize].0, "?", style::TEST);
    }
    if let Some((v_u, _)) = act.v_u {
        vertices[v_u].role = Some(("v_u", style::EDGE_E));
    }
    if let Some(h) = &act.hypothesis {
        let v = obs.image()[h.h.v as usize].0;
        mark(&mut vertices, v, "h", style::TEST);
        vertices[v].role = Some(("h'", style::TEST));
    }
    if let Some((v, _)) = string.tied() {
        mark(&mut vertices, v, "T", style::STRING);
    }
    if let Some(v) = body.marker() {
        mark(&mut vertices, v, "M", style::STRING);
    }
    if let Some((v, _)) = string.free_end()
        && !body.holding()
    {
        mark(&mut vertices, v, "F", style::STRING);
    }
    mark(&mut vertices, body.at(), "R", style::ROBOT);
    let mut scene = Scene {
        robot: Some(pos[body.at()]),
        vertices,
        edges,
        stubs: Vec::new(),
        unit: app.unit,
        grid: None,
    };
    scene.grid = Some(app.world_grid(|| super::frame::grid_units(&scene)));
    scene
}

/// S as the robot knows it, at the positions of its own map layout: no
/// ground truth but where the string and the marker are, which the robot
/// senses when it stands there and put there itself.
pub fn robot(app: &App) -> Scene {
    let obs = app.observer();
    let map = obs.map();
    let n = map.n();
    let layout = app.map_layout();
    let pos = layout.positions();
    let act = obs.activity();
    let mut edges = Vec::new();
    let mut stubs = Vec::new();
    for v in 0..n {
        for (i, d) in map.doors(v).enumerate() {
            match d {
                Door::To(t) if (v, i) <= (t.v as usize, t.door as usize) => edges.push(Edge {
                    a: v,
                    b: t.v as usize,
                    kind: Kind::Explored,
                    string: None,
                    test: None,
                    e: false,
                    bundle: (0, 1),
                    bent: false,
                }),
                Door::To(_) => {}
                Door::Open | Door::Taken => stubs.push(Stub {
                    v,
                    to: layout.stub(v, i),
                    e: matches!(d, Door::Taken),
                }),
            }
        }
    }
    bundle(&mut edges);
    if n <= BENT_CHECK_MAX {
        let ends: Vec<(usize, usize)> = edges.iter().map(|e| (e.a, e.b)).collect();
        for (e, bent) in edges.iter_mut().zip(through_vertex(pos, &ends, 1.0)) {
            e.bent = bent;
        }
    }
    let mut vertices: Vec<Vertex> = (0..n)
        .map(|v| Vertex {
            at: pos[v],
            glyph: "●",
            style: Style::new(),
            number: Some(v),
            role: None,
        })
        .collect();
    if let Some(v) = act.visiting {
        mark(&mut vertices, v as usize, "?", style::TEST);
    }
    if let Some(h) = &act.hypothesis {
        mark(&mut vertices, h.h.v as usize, "h", style::TEST);
        vertices[h.h.v as usize].role = Some(("h'", style::TEST));
    }
    let body = obs.body();
    for (v, &(w, _)) in obs.image().iter().enumerate() {
        if body.string().tied().map(|t| t.0) == Some(w) {
            mark(&mut vertices, v, "T", style::STRING);
        }
        if body.marker() == Some(w) {
            mark(&mut vertices, v, "M", style::STRING);
        }
    }
    // Where the robot is, as far as S can say: on a known vertex, or beyond e.
    let here = body.at();
    let robot = if crate::tui::reading::lost_beyond_e(app) {
        act.e.map(|e| layout.stub(e.v as usize, e.door as usize))
    } else {
        obs.map_vertex_at(here).filter(|&v| v < n).map(|v| {
            mark(&mut vertices, v, "R", style::ROBOT);
            pos[v]
        })
    };
    Scene {
        vertices,
        edges,
        stubs,
        robot,
        unit: 1.0,
        grid: None,
    }
}
