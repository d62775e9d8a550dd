//! What clew keeps of a robot's stderr for `--robot-log` and `robot check`:
//! its beginning and its end, at most [`LOG_LIMIT`] bytes in all. A crash
//! says why in its last lines, so when a robot writes more than the limit
//! the middle is left out, not the end.

use std::collections::VecDeque;

/// The most of one run's stderr that is kept.
pub const LOG_LIMIT: usize = 16 << 20;
/// The end kept once the beginning has filled the rest.
const TAIL: usize = 64 << 10;

#[derive(Debug, Default)]
pub struct Kept {
    head: Vec<u8>,
    tail: VecDeque<u8>,
    /// Bytes between the head and the tail that were not kept.
    dropped: u64,
}

impl Kept {
    pub fn push(&mut self, bytes: &[u8]) {
        let room = (LOG_LIMIT - TAIL).saturating_sub(self.head.len());
        let (head, rest) = bytes.split_at(room.min(bytes.len()));
        self.head.extend_from_slice(head);
        self.tail.extend(rest);
        let over = self.tail.len().saturating_sub(TAIL);
        if over > 0 {
            self.tail.drain(..over);
            self.dropped += over as u64;
        }
    }

    /// Everything kept, in order, with a line where the middle was left out.
    pub fn take(&mut self) -> Vec<u8> {
        let mut out = std::mem::take(&mut self.head);
        if self.dropped > 0 {
            if !out.ends_with(b"\n") {
                out.push(b'\n');
            }
            out.extend_from_slice(
                format!(
                    "[clew: {} bytes of the robot's stderr left out here, between the first and the last]\n",
                    self.dropped
                )
                .as_bytes(),
            );
        }
        out.extend(self.tail.drain(..));
        self.dropped = 0;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_log_keeps_its_beginning_and_its_end() {
        let mut k = Kept::default();
        k.push(b"first\n");
        let filler = vec![b'x'; LOG_LIMIT];
        k.push(&filler);
        k.push(b"\nlast line\n");
        let out = k.take();
        assert!(out.len() <= LOG_LIMIT + 200);
        assert!(out.starts_with(b"first\n"));
        assert!(out.ends_with(b"\nlast line\n"));
        let text = String::from_utf8_lossy(&out);
        assert!(text.contains("bytes of the robot's stderr left out here"));
        let mut short = Kept::default();
        short.push(b"only this\n");
        assert_eq!(short.take(), b"only this\n");
    }
}
