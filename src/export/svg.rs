//! One frame of a run as an SVG picture, written by hand: the world at its
//! drawing positions with S, U, the string, the robot, e and the test path,
//! and a caption (step, the event in words, costs). The colours follow the
//! stepper's palette (`tui::style`): string magenta, e red, test blue,
//! robot green, what is unknown grey. `super::map` draws the robot's own
//! map instead.

use crate::event::Intent;
use crate::replay::{Observer, Timeline, narrate_for, reading};
use std::fmt::Write;

pub(super) const WIDTH: f64 = 800.0;
pub(super) const PICTURE: f64 = 600.0;
pub(super) const CAPTION: f64 = 112.0;
const MARGIN: f64 = 30.0;

pub(super) const STRING: &str = "#c000c0";
pub(super) const EDGE_E: &str = "#d00000";
pub(super) const TEST: &str = "#0050e0";
pub(super) const ROBOT: &str = "#008000";
pub(super) const DIM: &str = "#a0a0a0";
pub(super) const INK: &str = "#303030";

/// What one frame shows.
pub struct Frame<'a> {
    /// "scenario · algorithm", the picture's title.
    pub title: &'a str,
    pub algorithm: &'a str,
    pub timeline: &'a Timeline,
    /// Events applied.
    pub pos: usize,
    /// The state after `pos` events.
    pub obs: &'a Observer,
    /// The state just before the last of them (for the event in words);
    /// `None` rebuilds it from the timeline.
    pub before: Option<&'a Observer>,
    /// Drawing positions of the world's vertices (see `crate::layout`).
    pub positions: &'a [(f64, f64)],
    /// A typical edge length there.
    pub unit: f64,
}

/// Escapes text for XML content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// World coordinates to picture pixels, north up, aspect kept.
pub(super) struct Scale {
    pub(super) k: f64,
    x0: f64,
    y1: f64,
    dx: f64,
    dy: f64,
}

impl Scale {
    pub(super) fn new(pos: &[(f64, f64)], pad: f64) -> Scale {
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in pos {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if x0 > x1 {
            (x0, x1, y0, y1) = (-1.0, 1.0, -1.0, 1.0);
        }
        let (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
        let (w, h) = (WIDTH - 2.0 * MARGIN, PICTURE - 2.0 * MARGIN);
        let k = (w / (x1 - x0).max(1e-9)).min(h / (y1 - y0).max(1e-9));
        // Centre the picture in its box.
        let dx = MARGIN + (w - k * (x1 - x0)) / 2.0;
        let dy = MARGIN + (h - k * (y1 - y0)) / 2.0;
        Scale { x0, y1, k, dx, dy }
    }

    pub(super) fn at(&self, p: (f64, f64)) -> (f64, f64) {
        (
            self.dx + (p.0 - self.x0) * self.k,
            self.dy + (self.y1 - p.1) * self.k,
        )
    }
}

struct Pen<'a> {
    out: String,
    scale: Scale,
    pos: &'a [(f64, f64)],
    /// Radius of a self-loop, in pixels.
    loop_r: f64,
}

impl Pen<'_> {
    /// An edge between world vertices a and b (a self-loop when a == b), a
    /// `<line class="edge …">` so a drawing can be checked outside clew.
    fn edge(&mut self, class: &str, a: usize, b: usize, colour: &str, width: f64, dashed: bool) {
        let dash = if dashed {
            " stroke-dasharray=\"6 5\""
        } else {
            ""
        };
        let (x0, y0) = self.scale.at(self.pos[a]);
        if a == b {
            let r = self.loop_r;
            let _ = writeln!(
                self.out,
                "<path class=\"edge {class}\" d=\"M {x0:.1} {y0:.1} a {r:.1} {r:.1} 0 1 1 0.1 0\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"{width}\"{dash}/>"
            );
            return;
        }
        let (x1, y1) = self.scale.at(self.pos[b]);
        let _ = writeln!(
            self.out,
            "<line class=\"edge {class}\" x1=\"{x0:.1}\" y1=\"{y0:.1}\" x2=\"{x1:.1}\" y2=\"{y1:.1}\" stroke=\"{colour}\" stroke-width=\"{width}\" stroke-linecap=\"round\"{dash}/>"
        );
    }

    fn label(&mut self, v: usize, dx: f64, text: &str, colour: &str) {
        let (x, y) = self.scale.at(self.pos[v]);
        let _ = writeln!(
            self.out,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"14\" font-weight=\"bold\" fill=\"{colour}\">{}</text>",
            x + dx,
            y - 8.0,
            escape(text)
        );
    }
}

/// The frame as a complete SVG document.
pub fn frame(f: &Frame) -> String {
    let obs = f.obs;
    let world = obs.world();
    let body = obs.body();
    let act = obs.activity();
    let scale = Scale::new(f.positions, f.unit * 0.6);
    let loop_r = (f.unit * scale.k * 0.25).clamp(4.0, 30.0);
    let height = PICTURE + CAPTION;
    let mut pen = Pen {
        out: String::with_capacity(16 * 1024),
        scale,
        pos: f.positions,
        loop_r,
    };
    let _ = writeln!(
        pen.out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{height}\" viewBox=\"0 0 {WIDTH} {height}\" font-family=\"sans-serif\">"
    );
    let _ = writeln!(pen.out, "<title>{}</title>", escape(f.title));
    let _ = writeln!(
        pen.out,
        "<rect x=\"0\" y=\"0\" width=\"{WIDTH}\" height=\"{height}\" fill=\"white\"/>"
    );

    // Edges: explored (in S) solid, in U dashed grey.
    let (explored, known) = obs.explored_on_world();
    for (v, p, end) in world.edges() {
        let seen = explored[world.port_index(v, p)];
        pen.edge(
            if seen { "s" } else { "u" },
            v,
            end.vertex,
            if seen { INK } else { DIM },
            if seen { 2.0 } else { 1.5 },
            !seen,
        );
    }
    // The string under everything the robot does now.
    let string = body.string();
    for s in string.laid() {
        pen.edge("string", s.from().0, s.to().0, STRING, 7.0, false);
    }
    if let Some((v, Some(port))) = string.tied() {
        let end = world.end(v, port);
        let (a, b) = (
            pen.scale.at(f.positions[v]),
            pen.scale.at(f.positions[end.vertex]),
        );
        let tip = (a.0 + (b.0 - a.0) * 0.35, a.1 + (b.1 - a.1) * 0.35);
        let _ = writeln!(
            pen.out,
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{STRING}\" stroke-width=\"7\" stroke-linecap=\"round\"/>",
            a.0, a.1, tip.0, tip.1
        );
    }
    // The test path: walked part solid.
    if let Some(t) = reading::test_path(f.algorithm, f.timeline, f.pos, obs) {
        for (a, b, walked) in reading::test_edges(obs, &t) {
            pen.edge("test", a, b, TEST, 3.5, !walked);
        }
    }
    // The edge e under exploration.
    if let Some(e) = act.e {
        let (w, p) = obs.world_port(e.v as usize, e.door as usize);
        pen.edge("e", w, world.end(w, p).vertex, EDGE_E, 3.5, false);
    }
    // Vertices: in S filled, unknown hollow.
    let r = (f.unit * pen.scale.k * 0.12).clamp(2.5, 9.0);
    for (v, &k) in known.iter().enumerate() {
        let (x, y) = pen.scale.at(f.positions[v]);
        let (fill, stroke) = if k { (INK, INK) } else { ("white", DIM) };
        let _ = writeln!(
            pen.out,
            "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{r:.1}\" fill=\"{fill}\" stroke=\"{stroke}\" stroke-width=\"1.5\"/>"
        );
    }
    for k in string.knots() {
        pen.label(k.vertex, -14.0, "*", STRING);
    }
    if let Some((v, _)) = string.tied() {
        pen.label(v, -22.0, "T", STRING);
    }
    if let Some((v, _)) = string.free_end()
        && !body.holding()
    {
        pen.label(v, 10.0, "F", STRING);
    }
    if let Some(v) = act.visiting {
        pen.label(obs.image()[v as usize].0, 10.0, "?", TEST);
    }
    if let Some(h) = &act.hypothesis {
        pen.label(obs.image()[h.h.v as usize].0, -6.0, "h", TEST);
    }
    // The robot on top.
    let (x, y) = pen.scale.at(f.positions[body.at()]);
    let _ = writeln!(
        pen.out,
        "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{:.1}\" fill=\"none\" stroke=\"{ROBOT}\" stroke-width=\"3\"/>",
        r + 5.0
    );
    pen.label(body.at(), 8.0, "R", ROBOT);

    caption(&mut pen.out, f);
    pen.out.push_str("</svg>\n");
    pen.out
}

/// Four lines under the picture: step and title, the event, the costs, S and U.
pub(super) fn caption(out: &mut String, f: &Frame) {
    let step = f.timeline.crossings_within(f.pos);
    let total = f.timeline.crossing_count();
    let event = match f.pos.checked_sub(1) {
        Some(i) => {
            let event = &f.timeline.event(i);
            match f.before {
                Some(before) => narrate_for(event, before, f.algorithm),
                None => narrate_for(event, &f.timeline.at(i), f.algorithm),
            }
        }
        None => "the start".to_string(),
    };
    let costs = f.obs.body().costs();
    let by: Vec<String> = Intent::ALL
        .iter()
        .map(|&i| format!("{} {}", i.name(), costs.get(i)))
        .collect();
    let map = f.obs.map();
    let lines = [
        format!("{} · step {step} / {total}", f.title),
        event,
        format!("crossings {} ({})", costs.total(), by.join(", ")),
        format!(
            "S {} vertices, {} edges · U {} half-edges",
            map.n(),
            map.m(),
            map.u_len()
        ),
    ];
    let _ = writeln!(
        out,
        "<line x1=\"0\" y1=\"{PICTURE}\" x2=\"{WIDTH}\" y2=\"{PICTURE}\" stroke=\"{DIM}\"/>"
    );
    for (i, text) in lines.iter().enumerate() {
        let weight = if i == 1 { " font-weight=\"bold\"" } else { "" };
        let _ = writeln!(
            out,
            "<text x=\"{MARGIN}\" y=\"{:.0}\" font-size=\"15\"{weight} fill=\"{INK}\">{}</text>",
            PICTURE + 24.0 + 24.0 * i as f64,
            escape(text)
        );
    }
}
