//! The observer state as plain text, for `clew trace at` and bug reports.

use super::{Observer, Verdict};
use crate::event::{Costs, Intent};
use std::fmt::Write;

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

/// One line per part of the state, ground truth in world vertex and port
/// numbers, the robot's knowledge in map numbers.
pub fn describe(obs: &Observer) -> String {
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
            let _ = write!(s, "; {} segments laid", laid.len());
            if !laid.is_empty() {
                let path: Vec<String> = std::iter::once(laid[0].from.0)
                    .chain(laid.iter().map(|g| g.to.0))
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
        "S           {} vertices, {} edges; U holds {} half-edges",
        map.n(),
        map.m(),
        map.u_len()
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
        let path: Vec<String> = h.path.iter().map(u32::to_string).collect();
        let _ = write!(
            s,
            "hypothesis  {} of {}: v_u is {}, test path [{}], {} walked",
            h.k,
            h.of,
            h.h,
            path.join(","),
            match h.progress {
                1 => "1 step".to_string(),
                k => format!("{k} steps"),
            }
        );
        let _ = match h.outcome {
            None => writeln!(s),
            Some(Verdict::Confirmed) => writeln!(s, ", confirmed"),
            Some(Verdict::Rejected { case, after }) => {
                writeln!(s, ", rejected after {after} (case {})", case.number())
            }
        };
    }
    if let Some(v) = act.visiting {
        let _ = writeln!(s, "visiting    v{v}");
    }
    let _ = writeln!(s, "crossings   {}", costs(&body.costs()));
    let _ = write!(
        s,
        "so far      {} hypotheses tested, {} augmentations{}",
        act.hypotheses_tested,
        act.augmentations,
        if act.done { ", done" } else { "" }
    );
    s
}
