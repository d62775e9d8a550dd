//! One frame of a run as the robot's own map S, drawn at the positions of
//! `layout::map::MapLayout` (the stepper's Tab view): explored edges as
//! `<line class="edge s">`, parallel edges and self-loops as
//! `<path class="edge s">`, the doors in U as short dashed stubs, e as a red
//! stub, the robot, the string's tied end and the marker where the robot's
//! map puts them, and the same caption as the world view.

use super::svg::{
    CAPTION, DIM, EDGE_E, Frame, INK, PICTURE, ROBOT, STRING, Scale, WIDTH, caption, escape,
};
use crate::algo::map::Door;
use crate::layout::map::MapLayout;
use std::fmt::Write;

/// The frame as a complete SVG document; `layout` has been updated with
/// every augmentation up to this frame, in order.
pub fn frame(f: &Frame, layout: &MapLayout) -> String {
    let obs = f.obs;
    let map = obs.map();
    // Turned as the stepper turns it, so both show the same drawing.
    let turn = crate::layout::map::square_up(&map.rotation(), &layout.positions()[..map.n()]);
    let pos: Vec<(f64, f64)> = layout.positions()[..map.n()]
        .iter()
        .map(|&p| turn(p))
        .collect();
    let pos = &pos[..];
    let scale = Scale::new(pos, 0.6);
    let at = |p: (f64, f64)| scale.at(p);
    let height = PICTURE + CAPTION;
    let mut out = String::with_capacity(16 * 1024);
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{height}\" viewBox=\"0 0 {WIDTH} {height}\" font-family=\"sans-serif\">"
    );
    let _ = writeln!(out, "<title>{} · the robot's map</title>", escape(f.title));
    let _ = writeln!(
        out,
        "<rect x=\"0\" y=\"0\" width=\"{WIDTH}\" height=\"{height}\" fill=\"white\"/>"
    );
    for v in 0..map.n() {
        let doors: Vec<Door> = map.doors(v).copied().collect();
        for (i, d) in doors.iter().enumerate() {
            let (x0, y0) = at(pos[v]);
            match d {
                Door::To(t) => {
                    let (w, j) = (t.v as usize, t.door as usize);
                    if (v, i) > (w, j) {
                        continue;
                    }
                    let twins = doors
                        .iter()
                        .filter(|x| matches!(x, Door::To(u) if u.v as usize == w))
                        .count();
                    let first = doors
                        .iter()
                        .position(|x| matches!(x, Door::To(u) if u.v as usize == w))
                        == Some(i);
                    if w != v && (twins == 1 || first) {
                        let (x1, y1) = at(pos[w]);
                        let _ = writeln!(
                            out,
                            "<line class=\"edge s\" x1=\"{x0:.1}\" y1=\"{y0:.1}\" x2=\"{x1:.1}\" y2=\"{y1:.1}\" stroke=\"{INK}\" stroke-width=\"2\" stroke-linecap=\"round\"/>"
                        );
                    } else {
                        // Out by one door, back by the other: a curve
                        // through the two doors' stub points.
                        let (a, b) = (at(turn(layout.stub(v, i))), at(turn(layout.stub(w, j))));
                        let (x1, y1) = at(pos[w]);
                        let k = 2.5;
                        let c0 = (x0 + (a.0 - x0) * k, y0 + (a.1 - y0) * k);
                        let c1 = (x1 + (b.0 - x1) * k, y1 + (b.1 - y1) * k);
                        let _ = writeln!(
                            out,
                            "<path class=\"edge s\" d=\"M {x0:.1} {y0:.1} C {:.1} {:.1} {:.1} {:.1} {x1:.1} {y1:.1}\" fill=\"none\" stroke=\"{INK}\" stroke-width=\"2\"/>",
                            c0.0, c0.1, c1.0, c1.1
                        );
                    }
                }
                Door::Open | Door::Taken => {
                    let (x1, y1) = at(turn(layout.stub(v, i)));
                    let (class, colour, extra) = if *d == Door::Taken {
                        ("stub e", EDGE_E, " stroke-width=\"3.5\"")
                    } else {
                        (
                            "stub u",
                            DIM,
                            " stroke-width=\"1.5\" stroke-dasharray=\"4 3\"",
                        )
                    };
                    let _ = writeln!(
                        out,
                        "<line class=\"{class}\" x1=\"{x0:.1}\" y1=\"{y0:.1}\" x2=\"{x1:.1}\" y2=\"{y1:.1}\" stroke=\"{colour}\"{extra}/>"
                    );
                }
            }
        }
    }
    let r = (scale.k * 0.12).clamp(2.5, 9.0);
    for &p in pos {
        let (x, y) = at(p);
        let _ = writeln!(
            out,
            "<circle class=\"vertex\" cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{r:.1}\" fill=\"{INK}\"/>"
        );
    }
    // What the map knows of where things are: the map vertex each stands at.
    let body = obs.body();
    let here = |world: Option<usize>| world.and_then(|w| obs.map_vertex_at(w));
    let mut label = |v: usize, dx: f64, text: &str, colour: &str| {
        let (x, y) = at(pos[v]);
        let _ = writeln!(
            out,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"14\" font-weight=\"bold\" fill=\"{colour}\">{}</text>",
            x + dx,
            y - 8.0,
            escape(text)
        );
    };
    if let Some(v) = here(body.string().tied().map(|t| t.0)) {
        label(v, -22.0, "T", STRING);
    }
    if let Some(v) = here(body.marker()) {
        label(v, -22.0, "M", STRING);
    }
    let robot = here(Some(body.at()));
    if let Some(v) = robot {
        label(v, 8.0, "R", ROBOT);
        let (x, y) = at(pos[v]);
        let _ = writeln!(
            out,
            "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{:.1}\" fill=\"none\" stroke=\"{ROBOT}\" stroke-width=\"3\"/>",
            r + 5.0
        );
    }
    caption(&mut out, f);
    out.push_str("</svg>\n");
    out
}
