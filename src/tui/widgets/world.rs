//! The world pane: the world at its positions with what the robot has done on
//! it (ground truth), or S drawn as the robot knows it (Tab).

use crate::algo::Door;
use crate::tui::app::{App, View};
use crate::tui::{layout, style};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;
use ratatui::widgets::canvas::{Canvas, Context, Painter, Shape};

type P = (f64, f64);

/// A straight segment, solid or dashed (dashes mark what is not yet known).
struct Seg {
    a: P,
    b: P,
    color: Color,
    dashed: bool,
}

impl Shape for Seg {
    fn draw(&self, painter: &mut Painter) {
        let (Some((x0, y0)), Some((x1, y1))) = (
            painter.get_point(self.a.0, self.a.1),
            painter.get_point(self.b.0, self.b.1),
        ) else {
            return;
        };
        let (x0, y0, x1, y1) = (x0 as i64, y0 as i64, x1 as i64, y1 as i64);
        let n = (x1 - x0).abs().max((y1 - y0).abs()).max(1);
        let flat = (x1 - x0).abs() >= (y1 - y0).abs();
        for i in 0..=n {
            let x = x0 + (x1 - x0) * i / n;
            let y = y0 + (y1 - y0) * i / n;
            // Dashes aligned to whole braille cells (2 × 4 dots), so every
            // dashed line reads the same: one cell drawn, one left blank.
            if self.dashed && (if flat { x / 2 } else { y / 4 }) % 2 == 1 {
                continue;
            }
            painter.paint(x as usize, y as usize, self.color);
        }
    }
}

/// Many segments in one layer.
struct Segs(Vec<Seg>);

impl Shape for Segs {
    fn draw(&self, painter: &mut Painter) {
        for s in &self.0 {
            s.draw(painter);
        }
    }
}

/// A self-loop as a small triangle above its vertex.
fn self_loop(p: P, unit: f64, color: Color, dashed: bool) -> Vec<Seg> {
    let r = unit * 0.3;
    let a = (p.0 - r, p.1 + r);
    let b = (p.0 + r, p.1 + r);
    vec![
        Seg {
            a: p,
            b: a,
            color,
            dashed,
        },
        Seg {
            a,
            b,
            color,
            dashed,
        },
        Seg {
            a: b,
            b: p,
            color,
            dashed,
        },
    ]
}

fn edge(a: P, b: P, unit: f64, color: Color, dashed: bool) -> Vec<Seg> {
    if a == b {
        self_loop(a, unit, color, dashed)
    } else {
        vec![Seg {
            a,
            b,
            color,
            dashed,
        }]
    }
}

fn toward(a: P, b: P, f: f64) -> P {
    (a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f)
}

/// Labels, drawn after all lines, later ones on top.
struct Label {
    at: P,
    text: &'static str,
    style: Style,
}

/// What one picture holds; both views fill one in.
struct Picture {
    layers: Vec<(Marker, Segs)>,
    labels: Vec<Label>,
    bounds: ([f64; 2], [f64; 2]),
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let (title, picture) = match app.view() {
        View::Truth => ("World · ground truth (Tab: robot's map)", truth(app, area)),
        View::Robot => (
            "World · the robot's map S, its own layout (Tab: ground truth)",
            robot(app, area),
        ),
    };
    let oracle = if app.run.choice.algorithm.pebble {
        vec![
            Span::styled("M", style::bold().fg(style::STRING)),
            Span::raw(" marker "),
        ]
    } else {
        vec![
            Span::styled("█", Style::new().fg(style::STRING)),
            Span::raw(" string T tie * knot "),
        ]
    };
    let mut legend = vec![
        Span::styled(" R", style::bold().fg(style::ROBOT)),
        Span::raw(" robot "),
    ];
    legend.extend(oracle);
    let legend = Line::from(
        [
            legend,
            vec![
                Span::raw("● S ○ unknown ┄ U "),
                Span::styled("e", style::bold().fg(style::EDGE_E)),
                Span::raw(" "),
                Span::styled("h", style::bold().fg(style::TEST)),
                Span::raw(" test "),
            ],
        ]
        .concat(),
    );
    let (xb, yb) = picture.bounds;
    let canvas = Canvas::default()
        .block(super::panel(title).title_bottom(legend))
        .x_bounds(xb)
        .y_bounds(yb)
        .marker(Marker::Braille)
        .paint(|ctx: &mut Context| {
            for (marker, segs) in &picture.layers {
                ctx.marker(*marker);
                ctx.draw(segs);
            }
            for l in &picture.labels {
                ctx.print(l.at.0, l.at.1, Span::styled(l.text, l.style));
            }
        });
    canvas.render(area, buf);
}

fn bounds(points: impl Iterator<Item = P>, pad: f64) -> ([f64; 2], [f64; 2]) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in points {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        return ([-1.0, 1.0], [-1.0, 1.0]);
    }
    ([x0 - pad, x1 + pad], [y0 - pad, y1 + pad])
}

/// Whether vertex glyphs would cover the pane: then only the robot, the
/// string's ends and the edge e are labelled.
fn dense(n: usize, area: Rect) -> bool {
    let cells =
        usize::from(area.width.saturating_sub(2)) * usize::from(area.height.saturating_sub(2));
    n * 6 > cells
}

fn truth(app: &App, area: Rect) -> Picture {
    let obs = app.observer();
    let world = obs.world();
    let body = obs.body();
    let pos = &app.positions;
    let unit = app.unit;
    // Explored ports, from S placed on the world.
    let (explored, known) = obs.explored_on_world();
    let mut open = Vec::new();
    let mut done = Vec::new();
    for (v, p, end) in world.edges() {
        let seen = explored[world.port_index(v, p)];
        let segs = edge(
            pos[v],
            pos[end.vertex],
            unit,
            if seen { Color::Reset } else { style::DIM },
            !seen,
        );
        if seen {
            done.extend(segs)
        } else {
            open.extend(segs)
        }
    }
    let mut layers = vec![(Marker::Braille, Segs(open)), (Marker::Braille, Segs(done))];
    let mut labels = Vec::new();
    let act = obs.activity();

    // The test path, walked on the world by relative doors: walked part solid.
    if let (Some(h), Some(t)) = (&act.hypothesis, crate::tui::reading::test_path(app)) {
        let (mut at, mut reference) = t.start;
        let mut segs = Vec::new();
        for (i, &door) in t.crossings.iter().enumerate() {
            let d = world.degree(at);
            if door as usize >= d {
                break;
            }
            let end = world.end(at, (reference + door as usize) % d);
            let walked = (i as u32) < h.progress;
            segs.extend(edge(pos[at], pos[end.vertex], unit, style::TEST, !walked));
            at = end.vertex;
            reference = end.port;
        }
        layers.push((Marker::Braille, Segs(segs)));
    }
    // The edge e under exploration.
    if let Some(e) = act.e {
        let (w, p) = obs.world_port(e.v as usize, e.door as usize);
        let end = world.end(w, p);
        let a = pos[w];
        let b = pos[end.vertex];
        layers.push((
            Marker::Braille,
            Segs(edge(a, b, unit, style::EDGE_E, false)),
        ));
        labels.push(Label {
            at: toward(a, b, 0.5),
            text: "e",
            style: style::bold().fg(style::EDGE_E),
        });
    }
    // The string: laid segments, and an ε string's direction.
    let string = body.string();
    let mut segs = Vec::new();
    for s in string.laid() {
        segs.extend(edge(pos[s.from.0], pos[s.to.0], unit, style::STRING, false));
    }
    if let Some((v, Some(port))) = string.tied() {
        let end = world.end(v, port);
        segs.push(Seg {
            a: pos[v],
            b: toward(pos[v], pos[end.vertex], 0.4),
            color: style::STRING,
            dashed: false,
        });
    }
    layers.push((Marker::HalfBlock, Segs(segs)));

    if !dense(world.n(), area) {
        for v in 0..world.n() {
            labels.push(Label {
                at: pos[v],
                text: if known[v] { "●" } else { "○" },
                style: if known[v] { Style::new() } else { style::dim() },
            });
        }
        for k in string.knots() {
            labels.push(Label {
                at: pos[k.vertex],
                text: "*",
                style: style::bold().fg(style::STRING),
            });
        }
    }
    if let Some(v) = act.visiting {
        labels.push(Label {
            at: pos[obs.image()[v as usize].0],
            text: "?",
            style: style::bold().fg(style::TEST),
        });
    }
    if let Some(h) = &act.hypothesis {
        labels.push(Label {
            at: pos[obs.image()[h.h.v as usize].0],
            text: "h",
            style: style::bold().fg(style::TEST),
        });
    }
    if let Some((v, _)) = string.tied() {
        labels.push(Label {
            at: pos[v],
            text: "T",
            style: style::bold().fg(style::STRING),
        });
    }
    if let Some(v) = body.marker() {
        labels.push(Label {
            at: pos[v],
            text: "M",
            style: style::bold().fg(style::STRING),
        });
    }
    if let Some((v, _)) = string.free_end()
        && !body.holding()
    {
        labels.push(Label {
            at: pos[v],
            text: "F",
            style: style::bold().fg(style::STRING),
        });
    }
    labels.push(Label {
        at: pos[body.at()],
        text: "R",
        style: style::bold().fg(style::ROBOT),
    });
    Picture {
        layers,
        labels,
        bounds: bounds(pos.iter().copied(), unit * 0.5),
    }
}

fn robot(app: &App, area: Rect) -> Picture {
    let obs = app.observer();
    let map = obs.map();
    let n = map.n();
    let pos = layout::layers(
        n,
        |v| {
            map.doors_of(v)
                .iter()
                .filter_map(|d| match d {
                    Door::To(t) => Some(t.v as usize),
                    _ => None,
                })
                .collect()
        },
        0,
    );
    let unit = 1.0;
    let stub = |v: usize, door: usize| {
        let d = map.degree(v) as f64;
        let angle = std::f64::consts::TAU * door as f64 / d;
        (pos[v].0 + 0.35 * angle.sin(), pos[v].1 + 0.35 * angle.cos())
    };
    let mut open = Vec::new();
    let mut done = Vec::new();
    let act = obs.activity();
    let mut e_segs = Vec::new();
    for v in 0..n {
        for (i, d) in map.doors_of(v).iter().enumerate() {
            match d {
                Door::To(t) if (v, i) <= (t.v as usize, t.door as usize) => {
                    done.extend(edge(pos[v], pos[t.v as usize], unit, Color::Reset, false));
                }
                Door::To(_) => {}
                Door::Open => open.push(Seg {
                    a: pos[v],
                    b: stub(v, i),
                    color: style::DIM,
                    dashed: true,
                }),
                Door::Taken => e_segs.push(Seg {
                    a: pos[v],
                    b: stub(v, i),
                    color: style::EDGE_E,
                    dashed: false,
                }),
            }
        }
    }
    let mut labels = Vec::new();
    if !dense(n, area) {
        for &p in &pos {
            labels.push(Label {
                at: p,
                text: "●",
                style: Style::new(),
            });
        }
    }
    for (v, &(w, _)) in obs.image().iter().enumerate() {
        let here = |u: Option<usize>| u == Some(w);
        for (at, text) in [
            (obs.body().string().tied().map(|t| t.0), "T"),
            (obs.body().marker(), "M"),
        ] {
            if here(at) {
                labels.push(Label {
                    at: pos[v],
                    text,
                    style: style::bold().fg(style::STRING),
                });
            }
        }
    }
    if let Some(v) = act.visiting {
        labels.push(Label {
            at: pos[v as usize],
            text: "?",
            style: style::bold().fg(style::TEST),
        });
    }
    if let Some(h) = &act.hypothesis {
        labels.push(Label {
            at: pos[h.h.v as usize],
            text: "h",
            style: style::bold().fg(style::TEST),
        });
    }
    // Where the robot is, as far as S can say: on a known vertex, or beyond e.
    let here = obs.body().at();
    let beyond_e = crate::tui::reading::lost_beyond_e(app);
    let robot_at = if beyond_e {
        act.e.map(|e| stub(e.v as usize, e.door as usize))
    } else {
        (0..n).find(|&v| obs.image()[v].0 == here).map(|v| pos[v])
    };
    if let Some(p) = robot_at {
        labels.push(Label {
            at: p,
            text: "R",
            style: style::bold().fg(style::ROBOT),
        });
    }
    let bounds = bounds(pos.iter().copied(), 0.6);
    Picture {
        layers: vec![
            (Marker::Braille, Segs(open)),
            (Marker::Braille, Segs(done)),
            (Marker::Braille, Segs(e_segs)),
        ],
        labels,
        bounds,
    }
}
