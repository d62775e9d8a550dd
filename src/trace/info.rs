//! `clew trace info`: what a trace file holds, without replaying it.

use super::{Stream, TraceError};
use crate::event::Costs;

/// A trace file, summarised.
#[derive(Clone, Debug)]
pub struct Info {
    pub scenario: String,
    pub n: usize,
    pub m: usize,
    /// The algorithm as a user would type it (`bounded --length 3`).
    pub algorithm: String,
    pub max_crossings: Option<u64>,
    pub crossings: Costs,
    pub total: u64,
    pub hypotheses: u64,
    pub correct: bool,
    pub halt: Option<String>,
    pub events: usize,
    pub bytes: u64,
    /// The RON text's size (the file's size unless gzipped).
    pub text_bytes: u64,
    pub gzipped: bool,
    pub format: u32,
    pub clew: String,
}

impl Info {
    /// Reads the trace at `path` through: every event parsed, none kept.
    pub fn read(path: &std::path::Path) -> Result<Info, TraceError> {
        let mut stream = Stream::open(path)?;
        let t = stream.head.clone();
        let at = stream.locator();
        let locate = |e| at.locate(e);
        let scenario = t.scenario().map_err(locate)?;
        let choice = t.choice().map_err(locate)?;
        for e in stream.by_ref() {
            e?;
        }
        Ok(Info {
            scenario: t.scenario.name.clone(),
            n: scenario.world.n(),
            m: scenario.world.m(),
            algorithm: choice.label(),
            max_crossings: t.max_crossings,
            crossings: t.summary.crossings,
            total: t.summary.total,
            hypotheses: t.summary.hypotheses,
            correct: t.summary.correct,
            halt: t.summary.halt.clone(),
            events: stream.given() as usize,
            bytes: stream.disk_bytes(),
            text_bytes: stream.text_bytes(),
            gzipped: stream.gzipped(),
            format: t.format,
            clew: t.clew.clone(),
        })
    }

    /// Bytes on disk per crossing (per event when nothing was crossed).
    pub fn bytes_per_crossing(&self) -> f64 {
        self.bytes as f64 / self.total.max(1) as f64
    }
}

impl std::fmt::Display for Info {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "scenario    {}  (n={} m={})",
            self.scenario, self.n, self.m
        )?;
        write!(f, "algorithm   {}", self.algorithm)?;
        if let Some(max) = self.max_crossings {
            write!(f, "  (at most {max} crossings)")?;
        }
        writeln!(f)?;
        writeln!(
            f,
            "crossings   {}  ({})",
            self.total,
            super::costs_text(&self.crossings)
        )?;
        writeln!(f, "hypotheses  {}", self.hypotheses)?;
        match (&self.halt, self.correct) {
            (_, true) => writeln!(
                f,
                "result      correct: U empty, map isomorphic to the world"
            )?,
            (Some(h), false) => writeln!(f, "result      not correct: {h}")?,
            (None, false) => writeln!(f, "result      not correct")?,
        }
        writeln!(f, "events      {}", self.events)?;
        write!(f, "size        {} bytes", self.bytes)?;
        if self.gzipped {
            write!(f, " gzipped ({} bytes of text)", self.text_bytes)?;
        }
        writeln!(f, ", {:.2} bytes per crossing", self.bytes_per_crossing())?;
        write!(
            f,
            "format      {} (written by clew {})",
            self.format, self.clew
        )
    }
}
