//! The robot's stderr over a `clew robot check`: collected world by world,
//! written to `--robot-log` under a header per world, and quoted on a
//! failing world's line where it may say why.

use clew::body::Halt;
use clew::remote::LOG_LIMIT;

/// Each world's stderr under a header, [`LOG_LIMIT`] bytes in all (one
/// run's own log keeps as much).
#[derive(Default)]
pub struct Log {
    text: Vec<u8>,
    /// Worlds whose run wrote to stderr.
    worlds: usize,
    /// The limit was reached: nothing more is kept.
    cut: bool,
}

impl Log {
    /// Adds one world's stderr; returns its last line, if it wrote any.
    pub fn add(
        &mut self,
        name: &str,
        world: &clew::world::World,
        bytes: Vec<u8>,
    ) -> Option<String> {
        let text = String::from_utf8_lossy(&bytes);
        let last = text.lines().rev().find(|l| !l.trim().is_empty())?;
        self.worlds += 1;
        if self.cut {
            return Some(last.trim().to_string());
        }
        let header = format!("== {name} (n={}, m={}) ==\n", world.n(), world.m());
        let newline = !bytes.ends_with(b"\n");
        let body = header.len() + bytes.len() + usize::from(newline);
        if body <= LOG_LIMIT.saturating_sub(self.text.len()) {
            self.text.extend_from_slice(header.as_bytes());
            self.text.extend_from_slice(&bytes);
            if newline {
                self.text.push(b'\n');
            }
        } else {
            // Stops at a world's boundary, so that what is kept is whole.
            self.cut = true;
            let note = format!(
                "== clew: the log stops here: {name} and the worlds after it would pass {} MiB ==\n",
                LOG_LIMIT >> 20
            );
            self.text.extend_from_slice(note.as_bytes());
        }
        Some(last.trim().to_string())
    }

    pub fn text(&self) -> &[u8] {
        &self.text
    }

    pub fn worlds(&self) -> usize {
        self.worlds
    }
}

/// `; its stderr ends: LINE` for a failing world, unless the line only
/// repeats the fault clew told the robot (a client that raises it), which
/// the verdict already shows.
pub fn quote(last: &str, halt: Option<&Halt>) -> String {
    let repeated = matches!(halt, Some(Halt::Fault(why)) if after_label(last) == why.trim());
    if repeated {
        return String::new();
    }
    format!("; its stderr ends: {}", clew::text::echo(last))
}

/// A stderr line without its leading label (`clew_robot.Fault: `,
/// `Error: `).
fn after_label(line: &str) -> &str {
    match line.split_once(": ") {
        Some((label, rest)) if !label.contains(' ') => rest,
        _ => line,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_log_stops_at_a_world_boundary_and_stays_stopped() {
        let world = clew::world::cycle(3).unwrap();
        let mut log = Log::default();
        let big = |c: u8, mib: usize| {
            let mut v = vec![c; mib << 20];
            v.extend_from_slice(b"\nend\n");
            v
        };
        assert_eq!(log.add("a", &world, big(b'a', 10)), Some("end".into()));
        assert_eq!(log.add("b", &world, big(b'b', 10)), Some("end".into()));
        // Small enough to fit after the cut, but kept out: the note says
        // the log stops there.
        assert_eq!(
            log.add("c", &world, b"short\n".to_vec()),
            Some("short".into())
        );
        assert_eq!(log.add("d", &world, Vec::new()), None);
        let text = String::from_utf8_lossy(log.text());
        assert!(text.starts_with("== a (n=3, m=3) ==\naaa"));
        assert!(text.ends_with(
            "end\n== clew: the log stops here: b and the worlds after it would pass 16 MiB ==\n"
        ));
        assert!(!text.contains("short"));
        assert_eq!(log.worlds(), 3);
    }

    #[test]
    fn a_repeated_fault_is_not_quoted_and_anything_else_is() {
        let why = "line 1: the robot broke a rule: door 7 does not exist here";
        let fault = Halt::Fault(why.into());
        assert_eq!(quote(&format!("clew_robot.Fault: {why}"), Some(&fault)), "");
        assert_eq!(quote(why, Some(&fault)), "");
        // A short line that only occurs inside the fault is news.
        assert_eq!(quote("robot", Some(&fault)), "; its stderr ends: robot");
        assert_eq!(
            quote("ZeroDivisionError: division by zero", Some(&fault)),
            "; its stderr ends: ZeroDivisionError: division by zero"
        );
        assert_eq!(quote("x", None), "; its stderr ends: x");
    }
}
