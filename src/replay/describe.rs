//! The observer state as plain text, for `clew trace at` and bug reports.

use super::Observer;
use crate::event::{Costs, Intent};
use crate::store::{Storage, Table};
use std::fmt::Write;

/// `n` and the noun, singular for one: "1 vertex", "3 vertices".
pub fn count(n: impl Into<u64>, one: &str, many: &str) -> String {
    match n.into() {
        1 => format!("1 {one}"),
        n => format!("{n} {many}"),
    }
}

/// At most this many segments and knots are listed.
const LIST: usize = 12;

fn costs(c: &Costs) -> String {
    let by: Vec<String> = Intent::ALL
        .iter()
        .map(|&i| format!("{} {}", i.name(), c.get(i)))
        .collect();
    format!("{} ({})", c.total(), by.join(", "))
}

fn port(p: Option<usize>) -> String {
    p.map_or("no door".into(), |p| format!("port {p}"))
}

/// One line per part of the state of a run of `algorithm`, ground truth in
/// world vertex and port numbers, the robot's knowledge in map numbers.
pub fn describe<S: Storage>(obs: &Observer<S>, algorithm: &str) -> String {
    let mut s = String::new();
    let body = obs.body();
    let _ = writeln!(
        s,
        "robot       world vertex {} (degree {}), its door 0 is port {}",
        body.at(),
        body.degree(),
        body.ref_port()
    );
    let string = body.string();
    let held = if string.held() { "held" } else { "not held" };
    let _ = match string.tied() {
        None => writeln!(s, "string      not tied ({held})"),
        Some((v, p)) => {
            let _ = write!(s, "string      tied at vertex {v}");
            if p.is_some() {
                let _ = write!(s, " pointing at {}", port(p));
            }
            if let Some((fv, fp)) = string.free_end() {
                let _ = write!(s, "; free end at vertex {fv} by {} ({held})", port(fp));
            }
            let laid = string.laid();
            let _ = write!(
                s,
                "; {} laid",
                count(laid.len() as u64, "segment", "segments")
            );
            if !laid.is_empty() {
                let path: Vec<String> = std::iter::once(laid[0].from().0)
                    .chain(laid.iter().map(|g| g.to().0))
                    .take(LIST + 1)
                    .map(|v| v.to_string())
                    .collect();
                let more = if laid.len() > LIST { " ..." } else { "" };
                let _ = write!(s, ": {}{more}", path.join(" - "));
            }
            writeln!(s)
        }
    };
    if let Some(v) = body.marker() {
        let _ = writeln!(s, "marker      at world vertex {v}");
    }
    let knots = string.knots();
    if !knots.is_empty() {
        let list: Vec<String> = knots
            .iter()
            .take(LIST)
            .map(|k| match k.port {
                Some(p) => format!("#{} at {} by port {p}", k.id, k.vertex),
                None => format!("#{} at {}", k.id, k.vertex),
            })
            .collect();
        let more = if knots.len() > LIST { ", ..." } else { "" };
        let _ = writeln!(s, "knots       {}: {}{more}", knots.len(), list.join(", "));
    }
    let map = obs.map();
    let _ = writeln!(
        s,
        "S           {}, {}; U holds {}",
        count(map.n() as u64, "vertex", "vertices"),
        count(map.m() as u64, "edge", "edges"),
        count(map.u_len() as u64, "half-edge", "half-edges")
    );
    let act = obs.activity();
    if let Some(e) = act.e {
        let _ = write!(s, "e           {e}");
        if let Some((v, p)) = act.v_u {
            let _ = write!(s, ", crossed: v_u is world vertex {v}, entered by port {p}");
        }
        let _ = writeln!(s);
    }
    if let Some(h) = &act.hypothesis {
        // The stepper's Hypothesis panel in the same words.
        let w = super::reading::words(algorithm, h);
        let _ = writeln!(s, "hypothesis  {}", w.claim.concat());
        let _ = writeln!(
            s,
            "            {}, {} of {} walked",
            w.path, w.walked, w.crossings
        );
        let _ = writeln!(s, "            outcome {}", w.outcome);
    }
    if let Some(v) = act.visiting {
        let _ = writeln!(s, "visiting    v{v}");
    }
    let _ = writeln!(s, "crossings   {}", costs(&body.costs()));
    let _ = write!(
        s,
        "so far      {} tested, {}{}",
        count(act.hypotheses_tested, "hypothesis", "hypotheses"),
        count(act.augmentations, "augmentation", "augmentations"),
        if act.done { ", done" } else { "" }
    );
    s
}
