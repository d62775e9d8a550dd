//! The JSON exchange form of a world or a robot's map:
//! `{"start": s, "start_port": p, "vertices": [{"doors": [{"to": w, "door": j}, ...]}, ...]}`.
//! Doors are clockwise; `door` is the port index at the other end; an
//! unexplored door (in a map) is `null`. The form alone, text in and out:
//! it is read as a scenario here ([`super::json`]), and made from worlds
//! and maps in [`crate::exchange`], below the algorithms.

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Exchange {
    pub start: usize,
    pub start_port: usize,
    #[serde(deserialize_with = "super::bounded::vertices")]
    pub vertices: Vec<Vertex>,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vertex {
    #[serde(deserialize_with = "super::bounded::doors")]
    pub doors: Vec<Option<DoorEnd>>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DoorEnd {
    pub to: usize,
    pub door: usize,
}

impl Exchange {
    /// The JSON text, one vertex per line so that a file is readable and
    /// diffs well; the same exchange always gives the same bytes.
    pub fn to_json(&self) -> String {
        use std::fmt::Write;
        let mut out = format!(
            "{{\"start\": {}, \"start_port\": {}, \"vertices\": [",
            self.start, self.start_port
        );
        for (v, vertex) in self.vertices.iter().enumerate() {
            out.push_str(if v == 0 { "\n  " } else { ",\n  " });
            out.push_str("{\"doors\": [");
            for (p, d) in vertex.doors.iter().enumerate() {
                if p > 0 {
                    out.push_str(", ");
                }
                match d {
                    Some(d) => {
                        let _ = write!(out, "{{\"to\": {}, \"door\": {}}}", d.to, d.door);
                    }
                    None => out.push_str("null"),
                }
            }
            out.push_str("]}");
        }
        out.push_str(if self.vertices.is_empty() {
            "]}\n"
        } else {
            "\n]}\n"
        });
        out
    }

    /// Reads and validates exchange JSON: at least one vertex, the start and
    /// start port in range, every door leading to an existing door that leads
    /// back. Unexplored (`null`) doors are allowed, as in maps. The error is
    /// one line, with the line and column for malformed JSON.
    pub fn from_json(text: &str) -> Result<Exchange, String> {
        Exchange::read(text).map_err(|(at, e)| match at {
            Some((line, col)) => format!("{line}:{col}: {e}"),
            None => e,
        })
    }

    /// [`Exchange::from_json`], with the line and column apart from the
    /// message, for a caller that places them itself (a scenario's error).
    pub fn read(text: &str) -> Result<Exchange, (Option<(usize, usize)>, String)> {
        let x: Exchange = serde_json::from_str(text).map_err(|e| {
            let message = e.to_string();
            // serde_json ends its message with the place, given apart here.
            let place = format!(" at line {} column {}", e.line(), e.column());
            let message = message.strip_suffix(&place).unwrap_or(&message);
            // A file over a world's size has the right form: no reminder.
            if message.starts_with("more than ") {
                return (Some((e.line(), e.column())), message.to_string());
            }
            (
                Some((e.line(), e.column())),
                format!(
                    "{message}; the exchange form is {{\"start\": s, \"start_port\": p, \"vertices\": [{{\"doors\": [{{\"to\": w, \"door\": j}}, ...]}}, ...]}}"
                ),
            )
        })?;
        x.check()
            .map_err(|(v, e)| (v.and_then(|v| vertex_at(text, v)), e))?;
        Ok(x)
    }

    /// Checks what [`Exchange::from_json`] promises.
    pub fn validate(&self) -> Result<(), String> {
        self.check().map_err(|(_, e)| e)
    }

    /// [`Exchange::validate`], with the vertex a door error is at.
    fn check(&self) -> Result<(), (Option<usize>, String)> {
        let n = self.vertices.len();
        if n == 0 {
            return Err((
                None,
                "`vertices` is empty; a world or map has at least one vertex".into(),
            ));
        }
        if self.start >= n {
            return Err((
                None,
                format!(
                    "start {} is out of range: there are {n} vertices (0..{n})",
                    self.start
                ),
            ));
        }
        let d0 = self.vertices[self.start].doors.len();
        if (d0 > 0 && self.start_port >= d0) || (d0 == 0 && self.start_port != 0) {
            return Err((
                Some(self.start),
                format!(
                    "start_port {} is out of range: the start vertex has {d0} doors",
                    self.start_port
                ),
            ));
        }
        for (v, vertex) in self.vertices.iter().enumerate() {
            for (p, d) in vertex.doors.iter().enumerate() {
                let Some(d) = d else { continue };
                let Some(back) = self.vertices.get(d.to).and_then(|w| w.doors.get(d.door)) else {
                    return Err((
                        Some(v),
                        format!(
                            "vertex {v} door {p} leads to vertex {} door {}, which does not exist",
                            d.to, d.door
                        ),
                    ));
                };
                if *back != Some(DoorEnd { to: v, door: p }) || (d.to, d.door) == (v, p) {
                    return Err((
                        Some(v),
                        format!(
                            "vertex {v} door {p} leads to vertex {} door {}, which does not lead back",
                            d.to, d.door
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Where vertex `v` is written in exchange JSON text: its `"doors"` key, the
/// v-th in the text (the form has no string but its keys, and `doors` is
/// one vertex's).
pub fn vertex_at(text: &str, v: usize) -> Option<(usize, usize)> {
    let (at, _) = text.match_indices("\"doors\"").nth(v)?;
    Some(crate::ron_text::line_col(text, at))
}
