//! The coarse space of the tree path: exact coarse solves in blocks of
//! nearby disks (block Jacobi on the coarse operator), in `O(Nb)` memory.
//!
//! The dense path's second level ([`super::solve`]) solves
//! `A_c = R A P` (each disk's modes 0 and 1, `3 Nb` unknowns) exactly; its LU
//! costs `8 (3 Nb)^2` bytes and `O(Nb^3)` flops. Here the disks are grouped
//! into *blocks*: the largest boxes of the tree holding at most [`BLOCK`]
//! disks (every disk in exactly one), and the correction is
//!
//! ```text
//! B = (I - P R) + P A_b^{-1} R,    A_b = blockdiag_b (R_b A P_b),
//! ```
//!
//! `A_b[(i,m),(j,m')] = delta + sum_k F_i[m,k] K_{m'}-basis of disk j at node k
//! of disk i` for `i, j` in one block (`F_i` the analysis weights of modes 0,
//! 1: `1/N`, `2/N cos`, `2/N sin`), each block LU-factored once per solve.
//! The coupling of the lowest modes of disks in different blocks is left to
//! GMRES: it decays like `exp(-d/rho)`, so for `rho` below the block size the
//! iteration count stays nearly flat as `Nb` grows (measured in
//! `tests/yukawa_tree.rs`); for `rho` much larger than a block it grows.
//!
//! Memory: at most `9 BLOCK Nb` values of factors (`4.6 KB` a disk at
//! `BLOCK = 64`), `3 Nb` pivots, a block list of at most `Nb` entries.

use alloc::vec::Vec;

use super::basis::{basis_values, SourceDisk};
use crate::buffer::{filled, with_room, zeros, Footprint};
use crate::numerics::geometry::Fourier;
use crate::numerics::solve::{lu_factor, lu_solve};
use crate::numerics::tree::{Tree, NONE};
use crate::Error;

/// The most disks of a coarse block.
pub const BLOCK: usize = 64;
/// Modes 0, 1 of each disk (real layout indices 0, 1, 2).
const MODES: usize = 3;

/// The block coarse space (module doc).
#[derive(Debug)]
pub struct BlockCoarse {
    /// Per block: first index into the tree's order, disk count, offset of
    /// its factors.
    blocks: Vec<[usize; 3]>,
    factors: Vec<f64>,
    pivots: Vec<usize>,
    /// One block's right-hand side, and one disk's basis values.
    work: Vec<f64>,
}

impl BlockCoarse {
    /// Storage for `nb` disks of `n` nodes.
    pub fn new(n: usize, nb: usize) -> Result<Self, Error> {
        Ok(BlockCoarse {
            blocks: with_room(Some(nb))?,
            factors: zeros(nb.checked_mul(MODES * MODES * BLOCK))?,
            pivots: filled(nb.checked_mul(MODES), 0)?,
            work: zeros(Some(MODES * BLOCK + n))?,
        })
    }

    /// The memory of [`BlockCoarse::new`] (module doc).
    pub fn footprint(n: usize, nb: usize) -> Option<Footprint> {
        Footprint::total([
            Footprint::of::<[usize; 3]>(nb),
            Footprint::of::<f64>(nb.checked_mul(MODES * MODES * BLOCK)?),
            Footprint::of::<usize>(nb.checked_mul(MODES)?),
            Footprint::of::<f64>(MODES * BLOCK + n),
        ])
    }

    /// Chooses the blocks of `tree` and fills and factors each `A_b`.
    pub fn assemble(
        &mut self,
        tree: &Tree,
        fourier: &Fourier,
        sources: &[SourceDisk],
        qz: &[f64],
        rho: f64,
    ) -> Result<(), Error> {
        let n = fourier.len();
        let h1 = n / 2 + 1;
        let boxes = tree.boxes();
        self.blocks.clear();
        let mut offset = 0;
        for bx in boxes {
            let parent_large =
                bx.parent == NONE || boxes[bx.parent as usize].count as usize > BLOCK;
            if parent_large && (bx.count as usize <= BLOCK || bx.is_leaf()) {
                let m = bx.count as usize;
                if m > BLOCK {
                    return Err(Error::InvalidParameter {
                        what: "coarse space: more coincident disks in one leaf than a block holds",
                    });
                }
                self.blocks.push([bx.first as usize, m, offset]);
                offset += (MODES * m) * (MODES * m);
            }
        }
        let (values, _) = self.work.split_at_mut(n);
        let mut pivot_at = 0;
        for &[first, m, offset] in &self.blocks {
            let disks = &tree.order()[first..first + m];
            let dim = MODES * m;
            let a = &mut self.factors[offset..offset + dim * dim];
            a.fill(0.0);
            for (bi, &i) in disks.iter().enumerate() {
                let s = &sources[i as usize];
                for k in 0..n {
                    let (ck, sk) = fourier.node(k);
                    let weights = [1.0, 2.0 * ck, 2.0 * sk].map(|w| w / n as f64);
                    let px = s.x + s.radius * (s.cos_theta * ck - s.sin_theta * sk);
                    let py = s.y + s.radius * (s.sin_theta * ck + s.cos_theta * sk);
                    for (bj, &j) in disks.iter().enumerate().filter(|&(bj, _)| bj != bi) {
                        let j = j as usize;
                        basis_values(&sources[j], &qz[j * h1..(j + 1) * h1], rho, px, py, values);
                        for (mi, w) in weights.iter().enumerate() {
                            let row = &mut a[(MODES * bi + mi) * dim..(MODES * bi + mi + 1) * dim];
                            for mj in 0..MODES {
                                row[MODES * bj + mj] += w * values[mj];
                            }
                        }
                    }
                }
                for mi in 0..MODES {
                    a[(MODES * bi + mi) * dim + MODES * bi + mi] = 1.0;
                }
            }
            lu_factor(a, dim, &mut self.pivots[pivot_at..pivot_at + dim])?;
            pivot_at += dim;
        }
        Ok(())
    }

    /// The correction of the module doc for the coefficients `coeffs` (`N`
    /// per disk, real layout) of the argument: `delta = A_b^{-1} R y - R y`
    /// (`3` per disk), and `coeffs` of `B y`.
    pub fn correct(&mut self, tree: &Tree, n: usize, coeffs: &mut [f64], delta: &mut [f64]) {
        let mut pivot_at = 0;
        for &[first, m, offset] in &self.blocks {
            let disks = &tree.order()[first..first + m];
            let dim = MODES * m;
            let r = &mut self.work[..dim];
            for (b, &i) in disks.iter().enumerate() {
                let i = i as usize;
                r[MODES * b..MODES * (b + 1)].copy_from_slice(&coeffs[i * n..i * n + MODES]);
            }
            lu_solve(
                &self.factors[offset..offset + dim * dim],
                dim,
                &self.pivots[pivot_at..pivot_at + dim],
                r,
            );
            pivot_at += dim;
            for (b, &i) in disks.iter().enumerate() {
                let i = i as usize;
                for mi in 0..MODES {
                    let d = r[MODES * b + mi] - coeffs[i * n + mi];
                    delta[MODES * i + mi] = d;
                    coeffs[i * n + mi] += d;
                }
            }
        }
    }
}
