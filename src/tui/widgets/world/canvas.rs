//! The braille picture, for worlds at any positions (diagonals, wrap-around
//! edges, spring layouts) and for a grid too large to show whole. Lines are
//! painted in dots placed by the pane's own [`Frame`], so they meet the
//! vertex glyphs exactly; parallel edges bend apart and loops grow, so no
//! two edges are drawn on top of one another.

use super::frame::Frame;
use super::scene::{Edge, Kind, P, Part, Scene};
use super::{edge_style, stub_style};
use ratatui::buffer::Buffer;
use ratatui::style::Color;
use ratatui::symbols::Marker;
use ratatui::widgets::Widget;
use ratatui::widgets::canvas::{Canvas, Painter, Shape};

#[derive(Clone, Copy, PartialEq)]
enum Dash {
    Solid,
    /// U: one cell drawn, one left blank.
    Dashed,
    /// Unknown: a dot now and then.
    Dotted,
}

struct Stroke {
    points: Vec<P>,
    color: Color,
    dash: Dash,
    /// Two dots thick (the string).
    heavy: bool,
}

struct Strokes<'a> {
    frame: &'a Frame,
    strokes: Vec<Stroke>,
}

impl Shape for Strokes<'_> {
    fn draw(&self, painter: &mut Painter) {
        let (w, h) = (
            i64::from(self.frame.area.width) * 2,
            i64::from(self.frame.area.height) * 4,
        );
        // Cell c spans dots 2c..2c+1 across and 4c..4c+3 down, so a point
        // is painted in the cell its glyph is printed in (cells round).
        let dot = |p: P| {
            let (x, y) = self.frame.cell(p);
            (
                (x * 2.0 + 1.0).floor() as i64,
                (y * 4.0 + 2.0).floor() as i64,
            )
        };
        for s in &self.strokes {
            for pair in s.points.windows(2) {
                let ((x0, y0), (x1, y1)) = (dot(pair[0]), dot(pair[1]));
                let n = (x1 - x0).abs().max((y1 - y0).abs()).max(1);
                // Lines far outside the pane are not walked dot by dot.
                if n > 8 * (w + h) {
                    continue;
                }
                let flat = (x1 - x0).abs() >= (y1 - y0).abs();
                for i in 0..=n {
                    let x = x0 + (x1 - x0) * i / n;
                    let y = y0 + (y1 - y0) * i / n;
                    let along = if flat {
                        x.div_euclid(2)
                    } else {
                        y.div_euclid(4)
                    };
                    let skip = match s.dash {
                        Dash::Solid => false,
                        Dash::Dashed => along % 2 == 1,
                        Dash::Dotted => along % 3 != 0 || (if flat { x % 2 } else { y % 4 }) != 0,
                    };
                    if skip {
                        continue;
                    }
                    let mut paint = |x: i64, y: i64| {
                        if (0..w).contains(&x) && (0..h).contains(&y) {
                            painter.paint(x as usize, y as usize, s.color);
                        }
                    };
                    paint(x, y);
                    if s.heavy {
                        if flat {
                            paint(x, y + 1);
                        } else {
                            paint(x + 1, y);
                        }
                    }
                }
            }
        }
    }
}

fn lerp(a: P, b: P, f: f64) -> P {
    (a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f)
}

/// The points of an edge: straight, bent away from its parallel twins, or a
/// loop that grows with its index so loops at one vertex nest.
fn curve(a: P, b: P, bundle: (usize, usize), bent: bool, unit: f64) -> Vec<P> {
    let (i, k) = bundle;
    if a == b {
        let r = unit * (0.3 + 0.15 * i as f64);
        let turn = std::f64::consts::TAU * i as f64 / k.max(1) as f64 / 4.0;
        let (c, s) = (turn.cos(), turn.sin());
        let rot = |x: f64, y: f64| (a.0 + x * c - y * s, a.1 + x * s + y * c);
        return (0..=16)
            .map(|j| {
                let t = std::f64::consts::PI * j as f64 / 16.0;
                // A teardrop above the vertex, through the vertex at both ends.
                let (x, y) = (r * 0.8 * (2.0 * t).sin() * 0.5, r * t.sin() * 1.6);
                rot(x, y)
            })
            .collect();
    }
    if k == 1 && !bent {
        return vec![a, b];
    }
    let mut offset = (i as f64 - (k as f64 - 1.0) / 2.0) * 0.3 * unit;
    if bent {
        offset += 0.35 * unit;
    }
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = (dx * dx + dy * dy).sqrt().max(1e-9);
    // The same side for every bundle, whichever end is listed first.
    let sign = if (a.0, a.1) < (b.0, b.1) { 1.0 } else { -1.0 };
    let m = lerp(a, b, 0.5);
    let c = (
        m.0 - dy / len * offset * 2.0 * sign,
        m.1 + dx / len * offset * 2.0 * sign,
    );
    (0..=12)
        .map(|j| {
            let t = j as f64 / 12.0;
            let p = lerp(lerp(a, c, t), lerp(c, b, t), t);
            (p.0, p.1)
        })
        .collect()
}

/// The stretch of an edge's points nearest one end (an ε string's pointer).
fn near_part(points: &[P], from_a: bool) -> Vec<P> {
    let n = points.len();
    if n == 2 {
        let (a, b) = if from_a {
            (points[0], points[1])
        } else {
            (points[1], points[0])
        };
        return vec![a, lerp(a, b, 0.4)];
    }
    let take = (n * 2 / 5).max(2);
    if from_a {
        points[..take].to_vec()
    } else {
        points[n - take..].to_vec()
    }
}

/// The point where an edge's label goes: its middle.
pub fn middle(scene: &Scene, e: &Edge) -> P {
    let pts = curve(
        scene.vertices[e.a].at,
        scene.vertices[e.b].at,
        e.bundle,
        e.bent,
        scene.unit,
    );
    if pts.len() == 2 {
        return lerp(pts[0], pts[1], 0.5);
    }
    pts[pts.len() / 2]
}

pub fn draw(scene: &Scene, frame: &Frame, buf: &mut Buffer) {
    let mut base = Vec::new();
    let mut over = Vec::new();
    for e in &scene.edges {
        let pts = curve(
            scene.vertices[e.a].at,
            scene.vertices[e.b].at,
            e.bundle,
            e.bent,
            scene.unit,
        );
        let color = edge_style(e).fg.unwrap_or(Color::Reset);
        let dash = match e.kind {
            Kind::Explored => Dash::Solid,
            Kind::Open => Dash::Dashed,
            Kind::Unknown => Dash::Dotted,
        };
        match (e.string, e.test) {
            (Some(Part::Whole), _) => over.push(Stroke {
                points: pts,
                color,
                dash: Dash::Solid,
                heavy: true,
            }),
            (Some(Part::Near(v)), _) => {
                base.push(Stroke {
                    points: pts.clone(),
                    color: if e.e { color } else { Color::Reset },
                    dash,
                    heavy: false,
                });
                over.push(Stroke {
                    points: near_part(&pts, v == e.a),
                    color,
                    dash: Dash::Solid,
                    heavy: true,
                });
            }
            (None, Some(walked)) => over.push(Stroke {
                points: pts,
                color,
                dash: if walked { Dash::Solid } else { Dash::Dashed },
                heavy: false,
            }),
            (None, None) => {
                let stroke = Stroke {
                    points: pts,
                    color,
                    dash: if e.e { Dash::Solid } else { dash },
                    heavy: false,
                };
                if e.e {
                    over.push(stroke)
                } else {
                    base.push(stroke)
                }
            }
        }
    }
    for s in &scene.stubs {
        base.push(Stroke {
            points: vec![scene.vertices[s.v].at, s.to],
            color: stub_style(s).fg.unwrap_or(Color::Reset),
            dash: if s.e { Dash::Solid } else { Dash::Dashed },
            heavy: false,
        });
    }
    // Unknown first, then what is known, then what lies on top of it.
    base.sort_by_key(|s| s.dash != Dash::Dotted);
    let layers = [
        Strokes {
            frame,
            strokes: base,
        },
        Strokes {
            frame,
            strokes: over,
        },
    ];
    Canvas::default()
        .x_bounds([0.0, 1.0])
        .y_bounds([0.0, 1.0])
        .marker(Marker::Braille)
        .paint(|ctx| {
            for l in &layers {
                ctx.draw(l);
                ctx.layer();
            }
        })
        .render(frame.area, buf);
}
