//! Random holes in a lattice (MODEL.md §6), from a named generator (ChaCha8)
//! and a sampling rule written here, so a seed means the same world forever.

use crate::world::{BuildError, MAX_VERTICES};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};

/// Which cells of a rows × cols lattice remain.
pub struct Holes {
    present: Vec<bool>,
}

/// A uniform index in 0..n from the stream, by rejection: draws below the
/// largest multiple of n are kept, taken mod n.
pub fn chacha_below(rng: &mut ChaCha8Rng, n: u64) -> u64 {
    let zone = (u64::MAX / n) * n;
    loop {
        let x = rng.next_u64();
        if x < zone {
            return x % n;
        }
    }
}

impl Holes {
    /// Deletes k = round(fraction × n) cells uniformly at random (a partial
    /// Fisher–Yates shuffle: for i in 0..k, swap cell i with a uniform cell in
    /// i..n, each draw by [`chacha_below`]), redrawing from the same stream
    /// until the rest is connected.
    pub fn draw(rows: usize, cols: usize, fraction: f64, seed: u64) -> Result<Holes, BuildError> {
        if !(0.0..1.0).contains(&fraction) {
            return Err(BuildError::HoleFraction { got: fraction });
        }
        let n = rows
            .checked_mul(cols)
            .filter(|&n| n <= MAX_VERTICES)
            .ok_or(BuildError::TooLarge {
                what: "lattice size rows × cols",
                got: rows.saturating_mul(cols),
                max: MAX_VERTICES,
            })?;
        if n == 0 {
            return Err(BuildError::Empty);
        }
        let k = (fraction * n as f64).round() as usize;
        if k == 0 {
            return Ok(Holes {
                present: vec![true; n],
            });
        }
        if k >= n {
            return Err(BuildError::AllDeleted { fraction, k, n });
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let attempts = max_attempts(n);
        let mut cells: Vec<usize> = Vec::with_capacity(n);
        for _ in 0..attempts {
            cells.clear();
            cells.extend(0..n);
            for i in 0..k {
                let j = i + chacha_below(&mut rng, (n - i) as u64) as usize;
                cells.swap(i, j);
            }
            let mut present = vec![true; n];
            for &c in &cells[..k] {
                present[c] = false;
            }
            if connected(rows, cols, &present) {
                return Ok(Holes { present });
            }
        }
        Err(BuildError::NoConnectedDraw { attempts, k, seed })
    }

    pub fn present(&self) -> &[bool] {
        &self.present
    }
}

/// Draws to try before giving up: 10 000, fewer on big lattices so that a
/// hopeless request (large lattices with many holes are almost never
/// connected) fails within about 5 × 10^7 cell visits (about a second) instead
/// of spinning. A larger budget only turns a failure into a world: every draw
/// that succeeded before succeeds the same.
pub fn max_attempts(n: usize) -> usize {
    (50_000_000 / n.max(1)).clamp(4, 10_000)
}

fn connected(rows: usize, cols: usize, present: &[bool]) -> bool {
    let Some(first) = present.iter().position(|&p| p) else {
        return false;
    };
    let mut seen = vec![false; present.len()];
    let mut stack = vec![first];
    seen[first] = true;
    let mut count = 1;
    while let Some(v) = stack.pop() {
        let (r, c) = (v / cols, v % cols);
        let mut visit = |w: usize| {
            if present[w] && !seen[w] {
                seen[w] = true;
                count += 1;
                stack.push(w);
            }
        };
        if r > 0 {
            visit(v - cols);
        }
        if r + 1 < rows {
            visit(v + cols);
        }
        if c > 0 {
            visit(v - 1);
        }
        if c + 1 < cols {
            visit(v + 1);
        }
    }
    count == present.iter().filter(|&&p| p).count()
}
