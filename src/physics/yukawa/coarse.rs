//! The coarse space of the tree path: exact coarse solves in overlapping
//! blocks of nearby disks (restricted additive Schwarz on the coarse
//! operator), in `O(Nb)` memory.
//!
//! The dense path's second level ([`super::solve`]) solves
//! `A_c = R A P` (each disk's modes 0 and 1, `3 Nb` unknowns) exactly; its LU
//! costs `8 (3 Nb)^2` bytes and `O(Nb^3)` flops. Here the disks are grouped
//! into *blocks*: the largest boxes of the tree holding at most [`BLOCK`]
//! disks (every disk owned by exactly one), each extended by a *halo* of at
//! most as many disks again, the near disks of its own ones
//! ([`super::hierarchy::Hierarchy::near_disks`], in the order met). With
//! `A_e = R_e A P_e` the coarse operator on a block and its halo,
//!
//! ```text
//! B = (I - P R) + sum_b P_b O_b A_e^{-1} R_e,
//! ```
//!
//! `O_b` keeping the block's own disks: each block solves its extended
//! problem exactly and keeps its own part.
//! `A_e[(i,m),(j,m')] = delta + P_m[K-basis m' of disk j on the circle of
//! disk i]`, `P_m` the exact Fourier projection onto mode `m` (`1`,
//! `cos psi`, `sin psi`), in closed form by Graf's theorem
//! ([`Hierarchy::coarse_block`]: one shift ladder a pair instead of `N`
//! basis evaluations), each LU-factored once per solve. (Until issue 12's
//! fourth session the projection was the `N`-point analysis of the basis
//! at the nodes, `sum_k F_i[m,k] (K-basis m' of disk j at node k of disk
//! i)`; the two differ by the aliased modes `+-N`, of relative size
//! `(c_i / d)^(N - 1)` and below, which changes the preconditioner only:
//! GMRES solves the same system to the same tolerance. Measured
//! (callgrind, `bench_step --sizes 200 --modes box --knobs 1e-2
//! --interactions tree --steps 1`, two steps): the assembly 696 M -> 243 M
//! instructions (the LU factors 147 M of it, unchanged), 8 and 16 GMRES
//! iterations unchanged; the 15, 22, 26 iterations below are also those
//! of the closed form.) The coupling beyond the
//! halos is left to GMRES; it decays like `exp(-d/rho)`. Measured
//! (`tests/yukawa_tree.rs`, `rho/c = 4`, knob `1e-2`): 15, 22, 26 iterations
//! at 60, 600, 2 000 disks (without halos 15, 31, 36): growing slowly.
//!
//! Memory: at most `36 BLOCK Nb` values of factors (`18 KB` a disk at
//! `BLOCK = 64`), `6 Nb` pivots, block lists of at most `Nb` blocks and
//! `2 Nb` disks, a stamp per disk.

use alloc::vec::Vec;

use super::basis::SourceDisk;
use super::hierarchy::{Hierarchy, COARSE_SCRATCH};
use crate::buffer::{filled, with_room, zeros, Footprint};
use crate::numerics::solve::{lu_factor, lu_solve};
use crate::numerics::tree::NONE;
use crate::Error;

/// The most disks of a coarse block.
pub const BLOCK: usize = 64;
/// Modes 0, 1 of each disk (real layout indices 0, 1, 2).
const MODES: usize = 3;

/// The block coarse space (module doc).
#[derive(Debug)]
pub struct BlockCoarse {
    /// Per block: first index into `disks`, disk count with the halo, own
    /// disk count, offset of its factors.
    blocks: Vec<[usize; 4]>,
    /// The disks of each block, own ones first, then its halo.
    disks: Vec<u32>,
    /// The block a disk was last listed in, plus one.
    stamp: Vec<u32>,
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
            disks: with_room(nb.checked_mul(2))?,
            stamp: filled(Some(nb), 0)?,
            factors: zeros(nb.checked_mul(4 * MODES * MODES * BLOCK))?,
            pivots: filled(nb.checked_mul(2 * MODES), 0)?,
            work: zeros(Some(2 * MODES * BLOCK + n))?,
        })
    }

    /// The memory of [`BlockCoarse::new`] (module doc).
    pub fn footprint(n: usize, nb: usize) -> Option<Footprint> {
        Footprint::total([
            Footprint::of::<[usize; 4]>(nb),
            Footprint::of::<u32>(nb.checked_mul(2)?),
            Footprint::of::<u32>(nb),
            Footprint::of::<f64>(nb.checked_mul(4 * MODES * MODES * BLOCK)?),
            Footprint::of::<usize>(nb.checked_mul(2 * MODES)?),
            Footprint::of::<f64>(2 * MODES * BLOCK + n),
        ])
    }

    /// Chooses the blocks of the tree of `hierarchy` (after its
    /// [`Hierarchy::prepare`]) with their halos, and fills and factors each
    /// `A_b`.
    pub fn assemble(
        &mut self,
        hierarchy: &Hierarchy,
        sources: &[SourceDisk],
        qz: &[f64],
        rho: f64,
    ) -> Result<(), Error> {
        let tree = hierarchy.tree();
        let boxes = tree.boxes();
        self.blocks.clear();
        self.disks.clear();
        self.stamp.fill(0);
        let mut offset = 0;
        for bx in boxes {
            let parent_large =
                bx.parent == NONE || boxes[bx.parent as usize].count as usize > BLOCK;
            if !(parent_large && (bx.count as usize <= BLOCK || bx.is_leaf())) {
                continue;
            }
            let m = bx.count as usize;
            if m > BLOCK {
                return Err(Error::InvalidParameter {
                    what: "coarse space: more coincident disks in one leaf than a block holds",
                });
            }
            let (first, stamp) = (self.disks.len(), self.blocks.len() as u32 + 1);
            let own = &tree.order()[bx.first as usize..(bx.first + bx.count) as usize];
            for &i in own {
                self.stamp[i as usize] = stamp;
                self.disks.push(i);
            }
            // The halo: near disks of the block's disks, at most as many as
            // its own, in the order met.
            for &i in own {
                for j in hierarchy.near_disks(i as usize) {
                    if self.disks.len() - first < 2 * m && self.stamp[j] != stamp {
                        self.stamp[j] = stamp;
                        self.disks.push(j as u32);
                    }
                }
            }
            let me = self.disks.len() - first;
            self.blocks.push([first, me, m, offset]);
            offset += (MODES * me) * (MODES * me);
        }
        // Each pair's 3 x 3 block in closed form (Graf, modes 0 and 1 only:
        // `Hierarchy::coarse_block`).
        let scratch = &mut self.work[..COARSE_SCRATCH];
        let mut pivot_at = 0;
        for &[first, m, _, offset] in &self.blocks {
            let disks = &self.disks[first..first + m];
            let dim = MODES * m;
            let a = &mut self.factors[offset..offset + dim * dim];
            a.fill(0.0);
            for (bi, &i) in disks.iter().enumerate() {
                for (bj, &j) in disks.iter().enumerate().filter(|&(bj, _)| bj != bi) {
                    let block =
                        hierarchy.coarse_block(sources, qz, rho, i as usize, j as usize, scratch);
                    for (mi, row) in block.iter().enumerate() {
                        let at = (MODES * bi + mi) * dim + MODES * bj;
                        a[at..at + MODES].copy_from_slice(row);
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
    /// on each block's own disks (`3` per disk), from `R y` on the block
    /// and its halo, and then `coeffs` of `B y`.
    pub fn correct(&mut self, n: usize, coeffs: &mut [f64], delta: &mut [f64]) {
        let mut pivot_at = 0;
        for &[first, m, own, offset] in &self.blocks {
            let disks = &self.disks[first..first + m];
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
            for (b, &i) in disks[..own].iter().enumerate() {
                let i = i as usize;
                for mi in 0..MODES {
                    delta[MODES * i + mi] = r[MODES * b + mi] - coeffs[i * n + mi];
                }
            }
        }
        for (c, d) in coeffs.chunks_mut(n).zip(delta.chunks(MODES)) {
            for (cm, dm) in c.iter_mut().zip(d) {
                *cm += dm;
            }
        }
    }
}
