//! Two storages for the tables of a body and a map, so one code serves both:
//! [`Plain`] vectors for runs, and [`Shared`] chunks for replay, whose
//! checkpoints must cost what changed between them, not the whole state.
//!
//! A [`Chunks`] clone copies one pointer per chunk and shares the chunks; a
//! write copies only the chunk it lands in, and only while it is shared. A
//! run never pays for that: its tables are `Vec`s, read and written directly.

use std::fmt::Debug;
use std::ops::{Index, IndexMut, Range};
// triomphe's Arc has no weak count, so checking that a chunk is this
// table's alone, on every write, is a plain load rather than std's
// compare-and-swap: that check was a third of a replay's time.
use triomphe::Arc;

/// What may sit in a table: plain values.
pub trait Item: Copy + Debug + PartialEq + Send + Sync + 'static {}

impl<T: Copy + Debug + PartialEq + Send + Sync + 'static> Item for T {}

/// How a body or a map keeps its tables.
pub trait Storage: Clone + Debug + Default + PartialEq + Send + Sync + 'static {
    type Table<T: Item>: Table<T>;
}

/// Vectors: what a run uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Plain;

/// Chunks shared between clones: what a replay's checkpoints use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Shared;

impl Storage for Plain {
    type Table<T: Item> = Vec<T>;
}

impl Storage for Shared {
    type Table<T: Item> = Chunks<T>;
}

/// What clones of a table cost: the pointers a clone copies, and the bytes
/// the table has so far copied or let go while a clone shared them. Those
/// bytes are what its clones hold alone: what a checkpoint costs beyond the
/// state itself.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Footprint {
    pub pieces: usize,
    pub parted: u64,
}

impl std::ops::Add for Footprint {
    type Output = Footprint;
    fn add(self, other: Footprint) -> Footprint {
        Footprint {
            pieces: self.pieces + other.pieces,
            parted: self.parted + other.parted,
        }
    }
}

/// The operations a body and a map need of a table, in `Vec`'s names.
pub trait Table<T: Item>:
    Clone + Debug + Default + Send + Sync + Index<usize, Output = T> + IndexMut<usize>
{
    /// `len` copies of `value`.
    fn filled(value: T, len: usize) -> Self;
    /// Room for `n` without growing, where the storage keeps room.
    fn with_capacity(n: usize) -> Self;
    fn len(&self) -> usize;
    fn get(&self, i: usize) -> Option<&T>;
    fn last(&self) -> Option<&T>;
    fn push(&mut self, value: T);
    fn pop(&mut self) -> Option<T>;
    fn truncate(&mut self, len: usize);
    fn shrink_to_fit(&mut self);
    /// The items at `range`, in order.
    fn range(&self, range: Range<usize>) -> impl DoubleEndedIterator<Item = &T> + Clone + '_;

    /// What a clone copies, and what this table has parted from its clones.
    fn footprint(&self) -> Footprint;

    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn iter(&self) -> impl DoubleEndedIterator<Item = &T> + Clone + '_ {
        self.range(0..self.len())
    }

    fn resize(&mut self, len: usize, value: T) {
        self.truncate(len);
        while self.len() < len {
            self.push(value);
        }
    }

    /// Removes item `i`, putting the last in its place.
    fn swap_remove(&mut self, i: usize) -> T {
        let out = self[i];
        let last = self.pop().expect("an item was there");
        if i < self.len() {
            self[i] = last;
        }
        out
    }
}

impl<T: Item> Table<T> for Vec<T> {
    fn filled(value: T, len: usize) -> Self {
        vec![value; len]
    }
    fn with_capacity(n: usize) -> Self {
        Vec::with_capacity(n)
    }
    fn len(&self) -> usize {
        Vec::len(self)
    }
    fn get(&self, i: usize) -> Option<&T> {
        self.as_slice().get(i)
    }
    fn last(&self) -> Option<&T> {
        self.as_slice().last()
    }
    fn push(&mut self, value: T) {
        Vec::push(self, value)
    }
    fn pop(&mut self) -> Option<T> {
        Vec::pop(self)
    }
    fn truncate(&mut self, len: usize) {
        Vec::truncate(self, len)
    }
    fn shrink_to_fit(&mut self) {
        Vec::shrink_to_fit(self)
    }
    fn range(&self, range: Range<usize>) -> impl DoubleEndedIterator<Item = &T> + Clone + '_ {
        self[range].iter()
    }
    fn resize(&mut self, len: usize, value: T) {
        Vec::resize(self, len, value)
    }
    fn swap_remove(&mut self, i: usize) -> T {
        Vec::swap_remove(self, i)
    }
    /// A clone copies every item and shares none.
    fn footprint(&self) -> Footprint {
        Footprint {
            pieces: 1,
            parted: (self.len() * size_of::<T>()) as u64,
        }
    }
}

/// A vector in chunks of about 4 KiB, each shared between clones until one
/// of them writes to it.
#[derive(Debug)]
pub struct Chunks<T> {
    chunks: Vec<Arc<Vec<T>>>,
    len: usize,
    /// Chunks this table has copied, or dropped, while a clone shared them.
    parted: u64,
    /// The one chunk that every whole chunk of a [`Table::filled`] table
    /// starts as: a world-sized table costs one chunk until it is written,
    /// and writing it parts nothing from a clone.
    blank: Option<Arc<Vec<T>>>,
}

impl<T> Clone for Chunks<T> {
    fn clone(&self) -> Self {
        Chunks {
            chunks: self.chunks.clone(),
            len: self.len,
            parted: self.parted,
            blank: self.blank.clone(),
        }
    }
}

impl<T> Default for Chunks<T> {
    fn default() -> Self {
        Chunks {
            chunks: Vec::new(),
            len: 0,
            parted: 0,
            blank: None,
        }
    }
}

impl<T: Item> Chunks<T> {
    /// log2 of the items in a chunk: about 4 KiB of them, and at least 16.
    const SHIFT: u32 = {
        let size = if size_of::<T>() == 0 {
            1
        } else {
            size_of::<T>()
        };
        let per = 4096 / size;
        if per < 16 { 4 } else { per.ilog2() }
    };
    const CHUNK: usize = 1 << Self::SHIFT;
    const MASK: usize = Self::CHUNK - 1;

    /// Whether a clone shares `chunk` (the blank chunk aside): what letting
    /// go of it leaves to the clones alone.
    fn shared(&self, chunk: &Arc<Vec<T>>) -> bool {
        Arc::strong_count(chunk) > 1 && !self.blank.as_ref().is_some_and(|b| Arc::ptr_eq(b, chunk))
    }

    /// Chunk `c`, copied first if another table shares it.
    fn own(&mut self, c: usize) -> &mut Vec<T> {
        if Arc::get_mut(&mut self.chunks[c]).is_none() {
            self.parted += u64::from(self.shared(&self.chunks[c]));
            let mut copy = Vec::with_capacity(Self::CHUNK);
            copy.extend_from_slice(&self.chunks[c]);
            self.chunks[c] = Arc::new(copy);
        }
        Arc::get_mut(&mut self.chunks[c]).expect("the chunk was just made this table's own")
    }
}

/// The items of a [`Chunks`], in order.
pub type Iter<'a, T> = std::iter::FlatMap<
    std::slice::Iter<'a, Arc<Vec<T>>>,
    std::slice::Iter<'a, T>,
    for<'b> fn(&'b Arc<Vec<T>>) -> std::slice::Iter<'b, T>,
>;

/// `Vec`'s reading methods, so that readers need not name [`Table`].
impl<T: Item> Chunks<T> {
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn get(&self, i: usize) -> Option<&T> {
        (i < self.len).then(|| &self[i])
    }

    pub fn last(&self) -> Option<&T> {
        self.len.checked_sub(1).map(|i| &self[i])
    }

    pub fn iter(&self) -> Iter<'_, T> {
        fn items<T>(chunk: &Arc<Vec<T>>) -> std::slice::Iter<'_, T> {
            chunk.as_slice().iter()
        }
        let items: for<'b> fn(&'b Arc<Vec<T>>) -> std::slice::Iter<'b, T> = items;
        self.chunks.iter().flat_map(items)
    }
}

impl<T: Item> PartialEq for Chunks<T> {
    fn eq(&self, other: &Chunks<T>) -> bool {
        self.len == other.len && self.iter().eq(other.iter())
    }
}

impl<'a, T: Item> IntoIterator for &'a Chunks<T> {
    type Item = &'a T;
    type IntoIter = Iter<'a, T>;
    fn into_iter(self) -> Iter<'a, T> {
        self.iter()
    }
}

impl<T: Item> Index<usize> for Chunks<T> {
    type Output = T;
    fn index(&self, i: usize) -> &T {
        assert!(i < self.len, "index {i} out of a table of {}", self.len);
        &self.chunks[i >> Self::SHIFT][i & Self::MASK]
    }
}

impl<T: Item> IndexMut<usize> for Chunks<T> {
    fn index_mut(&mut self, i: usize) -> &mut T {
        assert!(i < self.len, "index {i} out of a table of {}", self.len);
        &mut self.own(i >> Self::SHIFT)[i & Self::MASK]
    }
}

impl<T: Item> Table<T> for Chunks<T> {
    fn filled(value: T, len: usize) -> Self {
        let whole = len >> Self::SHIFT;
        let blank = Arc::new(vec![value; Self::CHUNK]);
        let mut chunks = vec![Arc::clone(&blank); whole];
        if len & Self::MASK != 0 {
            let mut tail = Vec::with_capacity(Self::CHUNK);
            tail.resize(len & Self::MASK, value);
            chunks.push(Arc::new(tail));
        }
        Chunks {
            chunks,
            len,
            parted: 0,
            blank: Some(blank),
        }
    }

    fn with_capacity(_: usize) -> Self {
        Chunks::default()
    }

    fn len(&self) -> usize {
        Chunks::len(self)
    }

    fn get(&self, i: usize) -> Option<&T> {
        Chunks::get(self, i)
    }

    fn last(&self) -> Option<&T> {
        Chunks::last(self)
    }

    fn push(&mut self, value: T) {
        if self.len & Self::MASK == 0 {
            self.chunks.push(Arc::new(Vec::with_capacity(Self::CHUNK)));
        }
        let last = self.chunks.len() - 1;
        self.own(last).push(value);
        self.len += 1;
    }

    fn pop(&mut self) -> Option<T> {
        let i = self.len.checked_sub(1)?;
        // A chunk left empty goes without being copied first.
        let value = if i & Self::MASK == 0 {
            let chunk = self.chunks.pop()?;
            self.parted += u64::from(self.shared(&chunk));
            Some(chunk[0])
        } else {
            self.own(i >> Self::SHIFT).pop()
        };
        self.len = i;
        value
    }

    fn truncate(&mut self, len: usize) {
        if len >= self.len {
            return;
        }
        let keep = len.div_ceil(Self::CHUNK);
        self.parted += self.chunks[keep..]
            .iter()
            .filter(|c| self.shared(c))
            .count() as u64;
        self.chunks.truncate(keep);
        if len & Self::MASK != 0 {
            let last = self.chunks.len() - 1;
            self.own(last).truncate(len & Self::MASK);
        }
        self.len = len;
    }

    fn shrink_to_fit(&mut self) {
        self.chunks.shrink_to_fit();
    }

    fn footprint(&self) -> Footprint {
        Footprint {
            pieces: self.chunks.len(),
            parted: self.parted * (Self::CHUNK * size_of::<T>()) as u64,
        }
    }

    fn range(&self, range: Range<usize>) -> impl DoubleEndedIterator<Item = &T> + Clone + '_ {
        assert!(
            range.start <= range.end && range.end <= self.len,
            "range {range:?} out of a table of {}",
            self.len
        );
        let (first, last) = (range.start >> Self::SHIFT, range.end.div_ceil(Self::CHUNK));
        let (start, end) = (range.start, range.end);
        self.chunks[first..last]
            .iter()
            .enumerate()
            .flat_map(move |(k, chunk)| {
                let base = (first + k) << Self::SHIFT;
                let from = start.max(base) - base;
                let to = end.min(base + chunk.len()) - base;
                chunk[from..to].iter()
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]
        /// Chunks answer as a Vec does through any sequence of edits, and a
        /// clone taken along the way keeps what it saw.
        #[test]
        fn chunks_are_a_vec(ops in prop::collection::vec((0u8..7, any::<u16>(), any::<u32>()), 0..400)) {
            let mut vec: Vec<u32> = Vec::new();
            let mut chunks: Chunks<u32> = Chunks::default();
            let mut kept: Vec<(Vec<u32>, Chunks<u32>)> = Vec::new();
            for (op, at, value) in ops {
                let at = at as usize;
                match op {
                    0 | 1 => {
                        for k in 0..(at % 1500) {
                            vec.push(value + k as u32);
                            chunks.push(value + k as u32);
                        }
                    }
                    2 => prop_assert_eq!(Table::pop(&mut vec), chunks.pop()),
                    3 if !vec.is_empty() => {
                        let i = at % vec.len();
                        vec[i] = value;
                        chunks[i] = value;
                    }
                    4 => {
                        let n = at % (vec.len() + 1);
                        Table::truncate(&mut vec, n);
                        chunks.truncate(n);
                    }
                    5 if !vec.is_empty() => {
                        let i = at % vec.len();
                        prop_assert_eq!(Table::swap_remove(&mut vec, i), chunks.swap_remove(i));
                    }
                    6 => kept.push((vec.clone(), chunks.clone())),
                    _ => {}
                }
                prop_assert_eq!(chunks.len(), vec.len());
                prop_assert_eq!(chunks.last(), vec.last());
                let a = (at * 7) % (vec.len() + 1);
                let b = a + (at % (vec.len() + 1 - a));
                prop_assert!(chunks.range(a..b).eq(vec[a..b].iter()));
                prop_assert!(chunks.range(a..b).rev().eq(vec[a..b].iter().rev()));
            }
            for (v, c) in kept {
                prop_assert!(c.iter().eq(v.iter()));
            }
            let filled = Chunks::filled(9u32, vec.len());
            prop_assert!(filled.iter().eq(vec![9u32; vec.len()].iter()));
        }
    }
}
