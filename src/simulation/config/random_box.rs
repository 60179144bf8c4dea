//! Random suspension in a box by random sequential addition: each disk's
//! centre is drawn uniformly in `[c, W - c] x [c, H - c]` (so the disk lies in
//! `[0, W] x [0, H]`) and its director uniformly in `[0, 2 pi)`; a draw whose
//! surface gap to an already placed disk is below `min_gap` is rejected and
//! redrawn, at most [`ATTEMPTS_PER_DISK`] times per disk.
//!
//! The placed centres are kept in a uniform grid of square cells of side
//! `h >= min_distance` (and at least `sqrt(A / n)` and `(W + H) / n`, so
//! that there are at most `2 n + 1` cells however large the box), so a draw
//! is tried against the placed disks of its nine surrounding cells only —
//! every placed disk closer than `min_distance` lies there — and the whole
//! configuration costs `O(n)` draws of `O(1)` each (at area fractions below
//! jamming). The accept/reject decision is the same as against every placed
//! disk, so the configuration is the same, bit for bit, as that of the
//! all-pairs loop of earlier versions for the same seed.

use super::rng::Rng;
use super::Configuration;
use crate::buffer::filled;
use crate::check::positive;
use crate::Error;
use alloc::vec::Vec;
use core::f64::consts::PI;

/// Draws allowed for one disk before the packing counts as impossible.
pub const ATTEMPTS_PER_DISK: usize = 10_000;

/// `n` disks of radius `radius` in the box `[0, width] x [0, height]`, every
/// pair at surface gap `>= min_gap > 0`, from the generator seeded with
/// `seed`: the same seed gives the same configuration. Disks are numbered
/// in the order they were placed.
pub fn random_box(
    n: usize,
    width: f64,
    height: f64,
    radius: f64,
    min_gap: f64,
    seed: u64,
) -> Result<Configuration, Error> {
    if n == 0 {
        return Err(Error::NoParticles);
    }
    positive("width", width)?;
    positive("height", height)?;
    positive("radius", radius)?;
    positive("min_gap", min_gap)?;
    let (free_w, free_h) = (width - 2.0 * radius, height - 2.0 * radius);
    if free_w < 0.0 || free_h < 0.0 {
        return Err(Error::InvalidParameter {
            what: "random_box: the box is smaller than one disk",
        });
    }
    let min_distance = 2.0 * radius + min_gap;
    let mut rng = Rng::new(seed);
    let mut c = Configuration::with_room(Some(n))?;
    let mut grid = Grid::new(n, [radius, radius], [free_w, free_h], min_distance)?;
    while c.len() < n {
        let placed = (0..ATTEMPTS_PER_DISK).find_map(|_| {
            let p = [
                radius + free_w * rng.uniform(),
                radius + free_h * rng.uniform(),
            ];
            let clear = grid.clear(p, &c, min_distance);
            let theta = 2.0 * PI * rng.uniform();
            clear.then_some((p, theta))
        });
        let (p, theta) = placed.ok_or(Error::InvalidParameter {
            what: "random_box: cannot place every disk with the required gap (box too small or too crowded)",
        })?;
        grid.insert(p, c.len());
        c.push(p, theta, radius);
    }
    Ok(c)
}

/// The placed centres in square cells (module doc): `head[cell]` is the last
/// disk placed in the cell, `next[j]` the one placed there before `j`.
struct Grid {
    origin: [f64; 2],
    side: f64,
    columns: usize,
    rows: usize,
    head: Vec<u32>,
    next: Vec<u32>,
}

/// The end of a cell's chain.
const END: u32 = u32::MAX;

impl Grid {
    /// Cells over `[origin, origin + size]` for `n` disks kept `distance`
    /// apart. The side has `1e-9` of room (and the rounding of the
    /// coordinates) so that two points closer than `distance` always lie in
    /// neighbouring cells.
    fn new(n: usize, origin: [f64; 2], size: [f64; 2], distance: f64) -> Result<Grid, Error> {
        let count = n as f64;
        let side = distance
            .max(libm::sqrt(size[0] * size[1] / count))
            .max((size[0] + size[1]) / count)
            * (1.0 + 1e-9)
            + 16.0 * f64::EPSILON * (origin[0] + origin[1] + size[0] + size[1]);
        let (columns, rows) = ((size[0] / side) as usize + 1, (size[1] / side) as usize + 1);
        if n >= END as usize {
            return Err(Error::OutOfMemory { bytes: None });
        }
        Ok(Grid {
            origin,
            side,
            columns,
            rows,
            head: filled(columns.checked_mul(rows), END)?,
            next: filled(Some(n), END)?,
        })
    }

    /// The cell (column, row) of `p`.
    fn cell(&self, p: [f64; 2]) -> (usize, usize) {
        let along =
            |v: f64, o: f64, cells: usize| (((v - o) / self.side).max(0.0) as usize).min(cells - 1);
        (
            along(p[0], self.origin[0], self.columns),
            along(p[1], self.origin[1], self.rows),
        )
    }

    /// True when every placed disk of `c` is at least `distance` from `p`
    /// (those of the nine cells around it: the others are farther).
    fn clear(&self, p: [f64; 2], c: &Configuration, distance: f64) -> bool {
        let (col, row) = self.cell(p);
        let span = |k: usize, cells: usize| k.saturating_sub(1)..=(k + 1).min(cells - 1);
        span(row, self.rows).all(|r| {
            span(col, self.columns).all(|q| {
                let mut j = self.head[r * self.columns + q];
                while j != END {
                    let k = j as usize;
                    if libm::hypot(p[0] - c.x[k], p[1] - c.y[k]) < distance {
                        return false;
                    }
                    j = self.next[k];
                }
                true
            })
        })
    }

    /// Records disk `j` at `p`.
    fn insert(&mut self, p: [f64; 2], j: usize) {
        let (col, row) = self.cell(p);
        let cell = row * self.columns + col;
        self.next[j] = self.head[cell];
        self.head[cell] = j as u32;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_count_too_large_for_memory_is_an_error() {
        assert!(matches!(
            random_box(usize::MAX / 16, 40.0, 30.0, 1.25, 0.5, 7),
            Err(Error::OutOfMemory { .. })
        ));
    }

    #[test]
    fn reproducible_separated_and_inside() {
        let (w, h, r, gap) = (40.0, 30.0, 1.25, 0.5);
        let a = random_box(60, w, h, r, gap, 7).unwrap();
        assert_eq!(a, random_box(60, w, h, r, gap, 7).unwrap());
        assert_ne!(a, random_box(60, w, h, r, gap, 8).unwrap());
        assert_eq!(a.len(), 60);
        let d = a.disks();
        assert!(d.validate().is_ok());
        for i in 0..a.len() {
            assert!(a.x[i] >= r && a.x[i] <= w - r && a.y[i] >= r && a.y[i] <= h - r);
            assert!((0.0..2.0 * PI).contains(&a.theta[i]));
            for j in i + 1..a.len() {
                assert!(d.gap(i, j) >= gap);
            }
        }
    }

    /// The all-pairs random sequential addition of earlier versions: the
    /// reference the grid must reproduce.
    fn all_pairs(n: usize, w: f64, h: f64, radius: f64, min_gap: f64, seed: u64) -> Configuration {
        let (free_w, free_h) = (w - 2.0 * radius, h - 2.0 * radius);
        let min_distance = 2.0 * radius + min_gap;
        let mut rng = Rng::new(seed);
        let mut c = Configuration::default();
        while c.len() < n {
            let placed = (0..ATTEMPTS_PER_DISK).find_map(|_| {
                let p = [
                    radius + free_w * rng.uniform(),
                    radius + free_h * rng.uniform(),
                ];
                let clear =
                    (0..c.len()).all(|j| libm::hypot(p[0] - c.x[j], p[1] - c.y[j]) >= min_distance);
                let theta = 2.0 * PI * rng.uniform();
                clear.then_some((p, theta))
            });
            let (p, theta) = placed.unwrap();
            c.push(p, theta, radius);
        }
        c
    }

    /// The same configurations as the all-pairs loop, bit for bit: dense,
    /// dilute, long and thin boxes, a box one disk wide, gaps from tiny to
    /// wide.
    #[test]
    fn the_grid_places_what_the_all_pairs_loop_placed() {
        for (n, w, h, r, gap, seed) in [
            (60, 40.0, 30.0, 1.25, 0.5, 7),
            (300, 60.0, 60.0, 1.25, 0.05, 1),
            (200, 2_000.0, 1_000.0, 1.25, 0.05, 2),
            (40, 1_000.0, 2.5, 1.25, 0.05, 3),
            (50, 300.0, 6.0, 1.0, 0.01, 4),
            (100, 80.0, 80.0, 1.25, 3.0, 5),
            (1, 2.5, 2.5, 1.25, 0.1, 6),
        ] {
            assert_eq!(
                random_box(n, w, h, r, gap, seed).unwrap(),
                all_pairs(n, w, h, r, gap, seed),
                "n = {n}, {w} x {h}"
            );
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(
            random_box(0, 10.0, 10.0, 1.0, 0.1, 1),
            Err(Error::NoParticles)
        );
        for (w, h, r, g, what) in [
            (0.0, 10.0, 1.0, 0.1, "width"),
            (10.0, -1.0, 1.0, 0.1, "height"),
            (10.0, 10.0, 0.0, 0.1, "radius"),
            (10.0, 10.0, 1.0, 0.0, "min_gap"),
        ] {
            assert_eq!(
                random_box(3, w, h, r, g, 1),
                Err(Error::NonPositive { what, index: 0 })
            );
        }
        assert!(matches!(
            random_box(1, 1.0, 10.0, 1.0, 0.1, 1),
            Err(Error::InvalidParameter { .. })
        ));
        // 5 x 5 box: centres in a 3 x 3 square at distance >= 2.1; at most 5 fit
        // (the best spacing of 6 points in that square is 3 * 0.6009 = 1.80)
        assert!(matches!(
            random_box(10, 5.0, 5.0, 1.0, 0.1, 1),
            Err(Error::InvalidParameter { .. })
        ));
        assert_eq!(
            random_box(2, f64::NAN, 5.0, 1.0, 0.1, 1),
            Err(Error::NonFinite {
                what: "width",
                index: 0
            })
        );
    }
}
