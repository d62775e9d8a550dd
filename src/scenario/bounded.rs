//! Lists of the exchange JSON read with a cap, so that an absurd file is
//! refused as it is read, not after it has been held whole: a world has at
//! most `MAX_VERTICES` vertices and twice as many door ends in all, and
//! 4.5 million empty vertices otherwise took 300 MB before the world's own
//! size check refused them.

use crate::world::MAX_VERTICES;
use serde::de::{Deserialize, Deserializer, Error, SeqAccess, Visitor};
use std::cell::Cell;
use std::marker::PhantomData;

thread_local! {
    /// Door ends the exchange being read may still list: set while its
    /// `vertices` list is read, so one budget covers every vertex's doors;
    /// `None` (a vertex read on its own) is no budget.
    static DOORS_LEFT: Cell<Option<usize>> = const { Cell::new(None) };
}

/// The `vertices` list: at most `MAX_VERTICES`, with `2 × MAX_VERTICES`
/// door ends among them.
pub(super) fn vertices<'de, D, T>(d: D) -> Result<Vec<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    // Restored after, so that nothing outside this list reads its budget.
    let outer = DOORS_LEFT.replace(Some(2 * MAX_VERTICES));
    let read = d.deserialize_seq(Capped {
        take: |taken| taken < MAX_VERTICES,
        too_many: || {
            format!("more than {MAX_VERTICES} vertices: a world has at most {MAX_VERTICES}")
        },
        kind: PhantomData,
    });
    DOORS_LEFT.set(outer);
    read
}

/// A vertex's `doors` list, drawn from the budget of its exchange.
pub(super) fn doors<'de, D, T>(d: D) -> Result<Vec<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    d.deserialize_seq(Capped {
        take: |_| match DOORS_LEFT.get() {
            None => true,
            Some(0) => false,
            Some(n) => {
                DOORS_LEFT.set(Some(n - 1));
                true
            }
        },
        too_many: || {
            format!(
                "more than {} doors in all: a world has at most {MAX_VERTICES} edges",
                2 * MAX_VERTICES
            )
        },
        kind: PhantomData,
    })
}

struct Capped<T, F> {
    /// Whether one more element may be read, `taken` read so far.
    take: F,
    too_many: fn() -> String,
    kind: PhantomData<T>,
}

impl<'de, T: Deserialize<'de>, F: Fn(usize) -> bool> Visitor<'de> for Capped<T, F> {
    type Value = Vec<T>;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a list")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
        let mut out = Vec::new();
        while let Some(x) = seq.next_element()? {
            if !(self.take)(out.len()) {
                return Err(A::Error::custom((self.too_many)()));
            }
            out.push(x);
        }
        Ok(out)
    }
}
