//! A cell list: the disks sorted into square cells of one side, so that the
//! pairs closer than a range are found in `O(Nb)` (instead of trying all
//! `Nb^2` pairs), exactly.
//!
//! Cell `(p, q)` holds the centres `a` with `p = floor((a_x - o_x) / h)`,
//! `q = floor((a_y - o_y) / h)`, `o` the least coordinates. Two points
//! closer than `range` lie in neighbouring cells (`|dp|, |dq| <= 1`) when
//!
//! ```text
//! h = range (1 + 1e-9) + 16 eps M,   M = max |coordinate| + range,
//! ```
//!
//! the margin covering the rounding of `(a - o) / h` (at most `12 eps M / h`
//! cells). The cells are hashed into `2^k >= 2 Nb` buckets, so the storage
//! is `O(Nb)` however far apart the disks are; a bucket shared by several
//! cells is filtered by each member's own cell, so every disk of the nine
//! cells around a point is visited exactly once, and in increasing index
//! (a merge of the nine buckets, each sorted by index): callers reproduce the
//! order of a loop over all pairs, bit for bit.

use alloc::vec::Vec;
use core::ops::ControlFlow;

use crate::buffer::{self, Footprint};
use crate::Error;

/// The disks sorted into hashed square cells (module doc).
#[derive(Debug)]
pub struct Cells {
    capacity: usize,
    grid: Grid,
    /// Bucket `b` holds `members[start[b] .. start[b + 1]]`.
    start: Vec<u32>,
    members: Vec<u32>,
    cell: Vec<[i64; 2]>,
}

/// The number of buckets for `nb` disks: the least power of two `>= 2 nb`.
fn buckets(nb: usize) -> Option<usize> {
    nb.checked_mul(2)?.checked_next_power_of_two()
}

impl Clone for Cells {
    /// The same cells with the same reserved room ([`buffer::clone_with_room`]).
    fn clone(&self) -> Self {
        Cells {
            capacity: self.capacity,
            grid: self.grid,
            start: buffer::clone_with_room(&self.start),
            members: buffer::clone_with_room(&self.members),
            cell: buffer::clone_with_room(&self.cell),
        }
    }
}

impl Cells {
    /// Room for up to `nb >= 1` disks, reserved here, fallibly.
    pub fn new(nb: usize) -> Result<Cells, Error> {
        if nb == 0 || nb > u32::MAX as usize {
            return Err(Error::NoParticles);
        }
        let b = buckets(nb).ok_or(Error::OutOfMemory { bytes: None })?;
        Ok(Cells {
            capacity: nb,
            grid: Grid::default(),
            start: buffer::with_room(b.checked_add(1))?,
            members: buffer::with_room(Some(nb))?,
            cell: buffer::with_room(Some(nb))?,
        })
    }

    /// What [`Cells::new`] reserves: `2^k + 1` bucket starts (`u32`, `2^k`
    /// the least power of two `>= 2 nb`), `nb` members (`u32`) and `nb` cells
    /// (two `i64`): at most `8 nb + 4 + 4 nb + 16 nb = 28 nb + 4` bytes.
    pub fn footprint(nb: usize) -> Option<Footprint> {
        if nb == 0 || nb > u32::MAX as usize {
            return None;
        }
        Footprint::total([
            Footprint::of::<u32>(buckets(nb)?.checked_add(1)?),
            Footprint::of::<u32>(nb),
            Footprint::of::<[i64; 2]>(nb),
        ])
    }

    /// Sorts the centres `x, y` (finite) into cells for pairs closer than
    /// `range` (finite, `> 0`; module doc). Allocates nothing. Errors: more
    /// centres than reserved (`WorkspaceTooSmall`), lengths that differ, a
    /// range not positive.
    pub fn build(&mut self, x: &[f64], y: &[f64], range: f64) -> Result<(), Error> {
        let n = x.len();
        crate::check::length(n, y.len())?;
        if n > self.capacity {
            return Err(Error::WorkspaceTooSmall {
                needed: n,
                given: self.capacity,
            });
        }
        crate::check::positive("cell range", range)?;
        let fold =
            |v: &[f64], f: fn(f64, f64) -> f64, init: f64| v.iter().fold(init, |m, &a| f(m, a));
        let magnitude =
            fold(x, |m, a| m.max(a.abs()), 0.0).max(fold(y, |m, a| m.max(a.abs()), 0.0));
        let b = buckets(n.max(1))
            .unwrap_or(1)
            .min(self.start.capacity() - 1);
        let grid = Grid {
            side: range * (1.0 + 1e-9) + 16.0 * f64::EPSILON * (magnitude + range),
            origin: [
                fold(x, f64::min, f64::INFINITY),
                fold(y, f64::min, f64::INFINITY),
            ],
            shift: 64 - b.trailing_zeros(),
        };
        self.grid = grid;
        self.cell.clear();
        self.cell
            .extend(x.iter().zip(y).map(|(&a, &c)| grid.cell_of([a, c])));
        self.start.clear();
        self.start.resize(b + 1, 0);
        for &c in &self.cell {
            self.start[grid.bucket(c) + 1] += 1;
        }
        for k in 1..=b {
            self.start[k] += self.start[k - 1];
        }
        self.members.clear();
        self.members.resize(n, 0);
        // Filled in index order through cursors (start[k] moves to the end
        // of bucket k), then the starts shifted back: each bucket sorted.
        for j in 0..n {
            let k = grid.bucket(self.cell[j]);
            self.members[self.start[k] as usize] = j as u32;
            self.start[k] += 1;
        }
        for k in (1..=b).rev() {
            self.start[k] = self.start[k - 1];
        }
        self.start[0] = 0;
        Ok(())
    }

    /// Calls `f(j)` for every disk `j` in the nine cells around `p` — among
    /// them every disk whose centre is closer to `p` than the range — each
    /// once, in increasing `j`, until `f` breaks (which it returns).
    pub fn around<B>(
        &self,
        p: [f64; 2],
        mut f: impl FnMut(usize) -> ControlFlow<B>,
    ) -> ControlFlow<B> {
        let c = self.grid.cell_of(p);
        let mut cells = [[0i64; 2]; 9];
        let mut at = [0usize; 9];
        let mut end = [0usize; 9];
        for (k, (dp, dq)) in (-1..=1)
            .flat_map(|dq| (-1..=1).map(move |dp| (dp, dq)))
            .enumerate()
        {
            cells[k] = [c[0].saturating_add(dp), c[1].saturating_add(dq)];
            let b = self.grid.bucket(cells[k]);
            (at[k], end[k]) = (self.start[b] as usize, self.start[b + 1] as usize);
        }
        loop {
            let mut next: Option<(usize, usize)> = None;
            for k in 0..9 {
                while at[k] < end[k] && self.cell[self.members[at[k]] as usize] != cells[k] {
                    at[k] += 1;
                }
                if at[k] < end[k] {
                    let j = self.members[at[k]] as usize;
                    if next.is_none_or(|(_, m)| j < m) {
                        next = Some((k, j));
                    }
                }
            }
            let Some((k, j)) = next else {
                return ControlFlow::Continue(());
            };
            at[k] += 1;
            f(j)?;
        }
    }

    /// Calls `f(i, j)` for every pair `i < j` of the centres `x, y` the cells
    /// were built from that are closer than the range (and some farther
    /// ones), in lexicographic order — the order of `for i { for j > i }` —
    /// until `f` breaks (which it returns).
    pub fn pairs<B>(
        &self,
        x: &[f64],
        y: &[f64],
        mut f: impl FnMut(usize, usize) -> ControlFlow<B>,
    ) -> ControlFlow<B> {
        for i in 0..x.len() {
            self.around([x[i], y[i]], |j| match j > i {
                true => f(i, j),
                false => ControlFlow::Continue(()),
            })?;
        }
        ControlFlow::Continue(())
    }
}

/// The cells' side, origin and bucket count.
#[derive(Clone, Copy, Debug, Default)]
struct Grid {
    side: f64,
    origin: [f64; 2],
    /// `64 - log2(buckets)`: the bucket is the hash's top bits.
    shift: u32,
}

impl Grid {
    /// The cell of point `p` (saturated far outside the range of `i64`).
    fn cell_of(&self, p: [f64; 2]) -> [i64; 2] {
        let along = |a: f64, o: f64| libm::floor((a - o) / self.side) as i64;
        [along(p[0], self.origin[0]), along(p[1], self.origin[1])]
    }

    /// The bucket of cell `c`: the high bits of a multiplicative
    /// (Fibonacci) hash of its two indices.
    fn bucket(&self, c: [i64; 2]) -> usize {
        let h = (c[0] as u64)
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add(c[1] as u64)
            .wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
        h.checked_shr(self.shift).unwrap_or(0) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::config::rng::Rng;

    /// Every centre closer to a point than the range is visited, each once,
    /// in increasing index, for points anywhere (on and off the centres).
    #[test]
    fn around_visits_every_close_centre_once_in_order() {
        let mut rng = Rng::new(5);
        let n = 500;
        let x: Vec<f64> = (0..n).map(|_| 100.0 * rng.uniform()).collect();
        let y: Vec<f64> = (0..n).map(|_| 30.0 * rng.uniform() - 1e5).collect();
        let mut cells = Cells::new(n).unwrap();
        for range in [0.5, 3.0, 40.0] {
            cells.build(&x, &y, range).unwrap();
            for k in 0..200 {
                let p = match k < n {
                    true if k % 2 == 0 => [x[k], y[k]],
                    _ => [
                        110.0 * rng.uniform() - 5.0,
                        40.0 * rng.uniform() - 1e5 - 5.0,
                    ],
                };
                let mut seen = Vec::new();
                let _ = cells.around(p, |j| -> ControlFlow<()> {
                    seen.push(j);
                    ControlFlow::Continue(())
                });
                assert!(seen.windows(2).all(|w| w[0] < w[1]), "not increasing");
                for j in 0..n {
                    if libm::hypot(x[j] - p[0], y[j] - p[1]) < range {
                        assert!(seen.binary_search(&j).is_ok(), "missed {j}");
                    }
                }
            }
        }
        assert_eq!(
            Cells::footprint(n).unwrap().bytes,
            4 * 1025 + 4 * n + 16 * n
        );
        assert_eq!(
            cells.build(&x, &y[1..], 1.0),
            Err(Error::LengthMismatch {
                expected: n,
                found: n - 1
            })
        );
        assert!(cells.build(&x, &y, 0.0).is_err());
    }
}
